//! `povrs explain`: the ray tree of one pixel. [`explain`] traces the pixel's centre ray
//! with a [`Recorder`] attached to the tracer, which notes every ray (kind, origin,
//! direction, level, weight), what it hit (shape, source span, distance, normal), the ior
//! change of refracted rays, each term's contribution to the colour and why recursion
//! stopped. The terms of a ray add up to its colour: a ray through fog lists the fog as
//! its last term and the terms before it as seen through the fog. Without a recorder the
//! tracer does none of this work.

use crate::colour::Rgb;
use crate::fog::FogEffect;
use crate::math::{Ray, Vec3};
use crate::shapes::Hit;
use crate::stats::RayKind;
use crate::trace::{RayState, TraceColour, Tracer};
use crate::world::World;
use crate::RenderOptions;
use lang::ast::Scene;
use lang::source::{SourceMap, Span};
use std::fmt;

/// The rays traced for one pixel.
#[derive(Clone, Debug)]
pub struct RayTree {
    pub x: u32,
    pub y: u32,
    /// The camera ray and everything it spawned; `None` when the pixel is outside the
    /// image or the camera has no ray for it (outside a fisheye's circle, for example).
    pub root: Option<RayNode>,
    /// The pixel colour in linear working space (before output gamma).
    pub colour: TraceColour,
}

/// One traced ray.
#[derive(Clone, Debug)]
pub struct RayNode {
    pub kind: RayKind,
    pub origin: Vec3,
    pub direction: Vec3,
    /// Trace level of the surface that spawned the ray (0 for the camera ray).
    pub level: u32,
    /// ADC weight.
    pub weight: f64,
    /// For a refracted ray: the media on both sides of the surface it crossed.
    pub crossing: Option<Crossing>,
    pub hit: Option<HitInfo>,
    /// Contributions to this ray's colour, in the order they were added.
    pub terms: Vec<Term>,
    /// What the fogs on this ray's segment let through, when there are fogs: the terms
    /// before the [`TermKind::Fog`] one are already multiplied by it.
    pub fog: Option<Rgb>,
    pub children: Vec<RayNode>,
    pub end: End,
    pub colour: TraceColour,
}

/// What a ray hit.
#[derive(Clone, Debug)]
pub struct HitInfo {
    /// The primitive's keyword (`sphere`, `box`, …).
    pub shape: &'static str,
    /// Where the object was written, if known.
    pub span: Option<Span>,
    pub distance: f64,
    pub point: Vec3,
    /// Geometric normal, turned towards the incoming ray.
    pub normal: Vec3,
    /// Whether the ray met the surface from its inside.
    pub from_inside: bool,
}

impl HitInfo {
    pub(crate) fn of(h: &Hit, ray: &Ray) -> HitInfo {
        let (normal, from_inside) = h.facing_normal(ray.dir);
        HitInfo {
            shape: h.leaf.geom.keyword(),
            span: h.leaf.span,
            distance: h.t,
            point: h.point,
            normal,
            from_inside,
        }
    }
}

/// The ior change at a surface a refracted ray went through.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    /// `true` when the ray enters the object's interior, `false` when it leaves it.
    pub entering: bool,
    pub ior_from: f64,
    pub ior_to: f64,
}

/// One contribution to a ray's colour. For a blended texture map (several textures
/// averaged at one point) each texture's terms are listed before the averaging.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Term {
    pub kind: TermKind,
    /// What the term added, after the filtering of the texture layers above it.
    pub colour: Rgb,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TermKind {
    /// Ambient and emission of texture layer `layer` (0 = top).
    Ambient { layer: usize },
    /// Diffuse and highlights of light `light` (index in the scene) on layer `layer`.
    Light {
        layer: usize,
        light: usize,
        outcome: LightOutcome,
    },
    /// The transmitted (refracted or passed-through) child ray.
    Transmitted,
    /// The reflected child ray of layer `layer`.
    Reflected { layer: usize },
    /// The background or sky colour of a ray that hit nothing.
    Background,
    /// The colour the fogs add along the ray (all fogs of the scene together).
    Fog,
}

/// Whether a light reached the point, and if not why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightOutcome {
    Lit,
    /// The light gives nothing here (outside a spotlight's cone, faded out, black).
    OutOfReach,
    /// The surface faces away from the light (and has no `diffuse` back side).
    FacingAway,
    /// Objects between the point and the light block it completely.
    Shadowed,
}

/// Why a ray's recursion ended.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum End {
    /// It hit a surface, which was shaded (children, if any, are its reflections and
    /// refractions).
    #[default]
    Shaded,
    /// Total internal reflection at this surface: the light was reflected instead.
    TotalInternalReflection,
    /// Nothing hit: the background or sky colour.
    Escaped,
    /// `max_trace_level` reached: black.
    MaxTraceLevel,
    /// The ray's weight fell below `adc_bailout`: black.
    AdcBailout,
}

/// Collects the ray tree while the tracer runs; rays in progress are on a stack.
#[derive(Default, Debug)]
pub struct Recorder {
    stack: Vec<RayNode>,
    pending_crossing: Option<Crossing>,
    done: Option<RayNode>,
}

impl Recorder {
    pub(crate) fn begin(&mut self, kind: RayKind, ray: &Ray, st: &RayState) {
        self.stack.push(RayNode {
            kind,
            origin: ray.origin,
            direction: ray.dir,
            level: st.level,
            weight: st.weight,
            crossing: self.pending_crossing.take(),
            hit: None,
            terms: Vec::new(),
            fog: None,
            children: Vec::new(),
            end: End::Shaded,
            colour: TraceColour::default(),
        });
    }

    pub(crate) fn end(&mut self, colour: TraceColour) {
        let Some(mut node) = self.stack.pop() else {
            return;
        };
        node.colour = colour;
        match self.stack.last_mut() {
            Some(parent) => parent.children.push(node),
            None => self.done = Some(node),
        }
    }

    fn current(&mut self) -> Option<&mut RayNode> {
        self.stack.last_mut()
    }

    pub(crate) fn stop(&mut self, end: End) {
        if let Some(n) = self.current() {
            n.end = end;
        }
    }

    pub(crate) fn hit(&mut self, info: HitInfo) {
        if let Some(n) = self.current() {
            n.hit = Some(info);
        }
    }

    pub(crate) fn term(&mut self, kind: TermKind, colour: Rgb) {
        if let Some(n) = self.current() {
            n.terms.push(Term { kind, colour });
        }
    }

    /// The ray hit nothing and takes the background colour `bg`.
    pub(crate) fn escaped(&mut self, bg: Rgb) {
        self.stop(End::Escaped);
        self.term(TermKind::Background, bg);
    }

    /// The ray's colour so far is seen through `fog`.
    pub(crate) fn fog(&mut self, fog: FogEffect) {
        if let Some(n) = self.current() {
            for t in &mut n.terms {
                t.colour *= fog.through;
            }
            n.fog = Some(fog.through);
            n.terms.push(Term {
                kind: TermKind::Fog,
                colour: fog.added,
            });
        }
    }

    /// The next ray begun is a refracted ray crossing this surface.
    pub(crate) fn crossing(&mut self, c: Crossing) {
        self.pending_crossing = Some(c);
    }
}

/// Traces the centre ray of pixel (`x`, `y`) of `scene` rendered with `opts` and returns
/// its ray tree. Antialiasing samples are not included: this is the ray a render without
/// `+A` shoots.
pub fn explain(scene: &Scene, opts: &RenderOptions, x: u32, y: u32) -> RayTree {
    let (world, _warnings) = World::build_with(scene, opts.width, opts.height, opts.accel);
    explain_in(&world, opts, x, y)
}

/// [`explain`] with a world already built.
pub fn explain_in(world: &World, opts: &RenderOptions, x: u32, y: u32) -> RayTree {
    let mut tr = Tracer::new(world);
    tr.recorder = Some(Box::default());
    let inside = x < opts.width && y < opts.height;
    let ray = inside
        .then(|| world.camera.ray(x as f64 + 0.5, y as f64 + 0.5))
        .flatten();
    let colour = match ray {
        Some(ray) => tr.primary(&ray, opts.output_alpha),
        None => TraceColour {
            rgb: Rgb::BLACK,
            t: 1.0,
        },
    };
    let root = tr.recorder.take().and_then(|r| r.done);
    RayTree { x, y, root, colour }
}

impl RayTree {
    /// Shows spans as `file:line:col` from `sources`.
    pub fn with_sources<'a>(&'a self, sources: &'a SourceMap) -> impl fmt::Display + 'a {
        Shown {
            tree: self,
            sources: Some(sources),
        }
    }
}

impl fmt::Display for RayTree {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        Shown {
            tree: self,
            sources: None,
        }
        .fmt(f)
    }
}

struct Shown<'a> {
    tree: &'a RayTree,
    sources: Option<&'a SourceMap>,
}

impl fmt::Display for Shown<'_> {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let t = self.tree;
        writeln!(f, "pixel {},{}: colour {}", t.x, t.y, colour(t.colour))?;
        match &t.root {
            Some(root) => self.node(f, root, 1),
            None => writeln!(
                f,
                "  no camera ray: the pixel is outside the image or the camera's view"
            ),
        }
    }
}

fn vec(v: Vec3) -> String {
    format!("<{:.4}, {:.4}, {:.4}>", v.x, v.y, v.z)
}

fn rgb(c: Rgb) -> String {
    format!("rgb <{:.4}, {:.4}, {:.4}>", c.r, c.g, c.b)
}

fn colour(c: TraceColour) -> String {
    format!("{} transmit {:.4}", rgb(c.rgb), c.t)
}

impl Shown<'_> {
    fn span(&self, span: Option<Span>) -> String {
        match (span, self.sources) {
            (Some(s), Some(map)) => {
                let (name, line, col) = map.locate(s);
                format!(" at {name}:{line}:{col}")
            }
            (Some(s), None) => format!(" at bytes {}..{} of file {:?}", s.start, s.end, s.file),
            (None, _) => String::new(),
        }
    }

    fn node(&self, f: &mut fmt::Formatter, n: &RayNode, depth: usize) -> fmt::Result {
        let pad = "  ".repeat(depth);
        let kind = match n.kind {
            RayKind::Primary => "camera",
            RayKind::Reflected => "reflected",
            RayKind::Refracted => "refracted",
            RayKind::Shadow => "shadow",
        };
        writeln!(
            f,
            "{pad}{kind} ray from {} dir {} (level {}, weight {:.4})",
            vec(n.origin),
            vec(n.direction),
            n.level,
            n.weight
        )?;
        if let Some(c) = n.crossing {
            let way = if c.entering { "entering" } else { "leaving" };
            writeln!(f, "{pad}  {way}: ior {} -> {}", c.ior_from, c.ior_to)?;
        }
        if let Some(h) = &n.hit {
            let side = if h.from_inside { " (from inside)" } else { "" };
            writeln!(
                f,
                "{pad}  hit {}{} at distance {:.6}{side}: point {} normal {}",
                h.shape,
                self.span(h.span),
                h.distance,
                vec(h.point),
                vec(h.normal)
            )?;
        }
        for t in &n.terms {
            let what = match t.kind {
                TermKind::Ambient { layer } => format!("ambient+emission (layer {layer})"),
                TermKind::Light {
                    layer,
                    light,
                    outcome,
                } => {
                    let why = match outcome {
                        LightOutcome::Lit => "lit",
                        LightOutcome::OutOfReach => "out of its reach",
                        LightOutcome::FacingAway => "surface faces away",
                        LightOutcome::Shadowed => "in shadow",
                    };
                    format!("light {light} (layer {layer}, {why})")
                }
                TermKind::Transmitted => "transmitted".to_string(),
                TermKind::Reflected { layer } => format!("reflected (layer {layer})"),
                TermKind::Background => "background".to_string(),
                TermKind::Fog => match n.fog {
                    Some(through) => format!(
                        "fog (the terms above are seen through it, x {})",
                        rgb(through)
                    ),
                    None => "fog".to_string(),
                },
            };
            writeln!(f, "{pad}  + {what}: {}", rgb(t.colour))?;
        }
        for c in &n.children {
            self.node(f, c, depth + 1)?;
        }
        let end = match n.end {
            End::Shaded => "shaded",
            End::TotalInternalReflection => "shaded; total internal reflection",
            End::Escaped => "escaped to the background",
            End::MaxTraceLevel => "stopped: max_trace_level reached",
            End::AdcBailout => "stopped: weight below adc_bailout",
        };
        writeln!(f, "{pad}  = {} ({end})", colour(n.colour))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(text: &str) -> Scene {
        let out = lang::parse_str("explain.pov", text, &lang::ParseOptions::default());
        out.scene.expect("scene parses")
    }

    fn opts() -> RenderOptions {
        RenderOptions {
            width: 40,
            height: 30,
            ..RenderOptions::default()
        }
    }

    const GLASS: &str = "#version 3.7; global_settings { assumed_gamma 1 max_trace_level 5 }
        camera { location <0, 0, -4> look_at 0 }
        light_source { <3, 5, -5> rgb 1 }
        background { rgb <0, 0, 1> }
        sphere { 0, 1 pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 }
                 interior { ior 1.5 } }";

    #[test]
    fn a_glass_ball_shows_entering_and_leaving_rays() {
        let s = scene(GLASS);
        let tree = explain(&s, &opts(), 20, 15);
        let root = tree.root.as_ref().expect("camera ray");
        assert_eq!(root.kind, RayKind::Primary);
        let hit = root.hit.as_ref().expect("the ball is hit");
        assert_eq!(hit.shape, "sphere");
        assert!((hit.distance - 3.0).abs() < 1e-2, "{}", hit.distance);
        assert!(hit.span.is_some());
        let inside = root
            .children
            .iter()
            .find(|c| c.kind == RayKind::Refracted)
            .expect("refracted child");
        assert_eq!(
            inside.crossing,
            Some(Crossing {
                entering: true,
                ior_from: 1.0,
                ior_to: 1.5
            })
        );
        let out = inside
            .children
            .iter()
            .find(|c| c.kind == RayKind::Refracted)
            .expect("ray leaving the ball");
        assert_eq!(out.crossing.map(|c| c.entering), Some(false));
        assert!(root.children.iter().any(|c| c.kind == RayKind::Reflected));
        // The tree's colour is the pixel's colour of a real render.
        let img = crate::render(&s, &opts()).image;
        let p = img.get(20, 15);
        assert!((tree.colour.rgb.r - p.r as f64).abs() < 1e-6);
        assert!((tree.colour.rgb.b - p.b as f64).abs() < 1e-6);
    }

    #[test]
    fn terms_add_up_to_the_colour_and_misses_escape() {
        let s = scene(GLASS);
        let tree = explain(&s, &opts(), 20, 15);
        let root = tree.root.unwrap();
        let sum = root.terms.iter().fold(Rgb::BLACK, |a, t| a + t.colour);
        assert!((sum.r - root.colour.rgb.r).abs() < 1e-9, "{sum:?}");
        assert!(
            explain(&s, &opts(), 40, 0).root.is_none(),
            "x = width is outside"
        );
        let corner = explain(&s, &opts(), 0, 0).root.unwrap();
        assert_eq!(corner.end, End::Escaped);
        assert!(corner.hit.is_none());
        let text = explain(&s, &opts(), 20, 15).to_string();
        assert!(text.contains("hit sphere") && text.contains("entering: ior 1 -> 1.5"));
    }

    /// Checks that every ray's terms add up to its colour, and returns how many rays
    /// listed a fog term.
    fn terms_add_up(n: &RayNode) -> usize {
        let sum = n.terms.iter().fold(Rgb::BLACK, |a, t| a + t.colour);
        let c = n.colour.rgb;
        let off = (sum.r - c.r)
            .abs()
            .max((sum.g - c.g).abs())
            .max((sum.b - c.b).abs());
        assert!(off < 1e-9, "{:?} ray: terms {sum:?}, colour {c:?}", n.kind);
        let fogged = n.terms.iter().any(|t| t.kind == TermKind::Fog);
        assert_eq!(fogged, n.fog.is_some());
        n.children.iter().map(terms_add_up).sum::<usize>() + usize::from(fogged)
    }

    #[test]
    fn fog_is_a_term_so_foggy_glass_adds_up() {
        let text = "#version 3.7; global_settings { assumed_gamma 1 max_trace_level 6 }
            camera { location <0, 1, -5> look_at <0, 0, 0> }
            light_source { <3, 5, -5> rgb 1 }
            background { rgb <0.1, 0.2, 0.6> }
            fog { distance 8 rgb <0.8, 0.7, 0.6> }
            fog { fog_type 2 distance 3 fog_offset 0 fog_alt 0.5 rgbf <0.5, 0.6, 0.9, 0.3> }
            plane { y, -1 pigment { checker rgb 1, rgb <0.3, 0, 0> } finish { reflection 0.2 } }
            sphere { 0, 1 pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 }
                     interior { ior 1.5 } }";
        let s = scene(text);
        let img = crate::render(&s, &opts()).image;
        for (x, y) in [(20, 15), (22, 13), (5, 28), (2, 2)] {
            let tree = explain(&s, &opts(), x, y);
            let root = tree.root.as_ref().unwrap();
            let fogged = terms_add_up(root);
            assert!(fogged >= 1, "pixel {x},{y}: no fog term");
            let p = img.get(x, y);
            let c = tree.colour.rgb;
            for (a, b) in [(c.r, p.r), (c.g, p.g), (c.b, p.b)] {
                assert!((a - b as f64).abs() < 1e-6, "pixel {x},{y}: {c:?} vs {p:?}");
            }
        }
        let ball = explain(&s, &opts(), 20, 15).root.unwrap();
        assert!(ball.children.iter().any(|c| c.kind == RayKind::Refracted));
        assert!(ball.children.iter().any(|c| c.kind == RayKind::Reflected));
        let shown = explain(&s, &opts(), 20, 15).to_string();
        assert!(
            shown.contains("+ fog (the terms above are seen through it"),
            "{shown}"
        );
    }

    #[test]
    fn a_shadowed_floor_says_so() {
        let text = "#version 3.7; camera { location <0, 1, -4> look_at <0, 0, 0> }
            light_source { <0, 10, 0> rgb 1 }
            plane { y, -1 pigment { rgb 1 } } sphere { 0, 0.5 pigment { rgb 1 } }";
        let s = scene(text);
        // Straight below the centre of the image, past the ball, the floor is in its shadow.
        let floor = |y| explain(&s, &opts(), 20, y).root.unwrap();
        let outcome = |n: &RayNode| {
            n.terms.iter().find_map(|t| match t.kind {
                TermKind::Light { outcome, .. } => Some(outcome),
                _ => None,
            })
        };
        let shadowed = (16..30).any(|y| outcome(&floor(y)) == Some(LightOutcome::Shadowed));
        assert!(shadowed, "no floor pixel in the ball's shadow");
        assert_eq!(outcome(&floor(29)), Some(LightOutcome::Lit));
    }

    #[test]
    fn the_level_limit_is_reported() {
        let mirrors = "#version 3.7; global_settings { max_trace_level 3 }
            camera { location <0, 0, 0> look_at <1, 0, 0> }
            plane { x, 1 finish { reflection 1 } } plane { x, -1 finish { reflection 1 } }";
        let tree = explain(&scene(mirrors), &opts(), 20, 15);
        let mut n = tree.root.as_ref().unwrap();
        while let Some(c) = n.children.first() {
            n = c;
        }
        assert_eq!(n.end, End::MaxTraceLevel);
        assert_eq!(n.level, 3);
    }
}
