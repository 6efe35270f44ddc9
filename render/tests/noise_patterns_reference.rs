//! The noise-based patterns and the warps against values printed by real POV-Ray
//! 3.7.0.10 through pattern functions (see the header of `data/patterns_reference.txt`).
//! Each pattern is parsed by the scene grammar, so the warp order, defaults (marble's
//! triangle wave, agate's turbulence) and per-pattern `noise_generator` are checked too.

use lang::ast::{Pigment, Wave};
use lang::math::Vec3;
use render::noise_patterns::{self, cycloidal, triangle_wave, NoiseContext};
use render::warp::pattern_point;

const DATA: &str = include_str!("data/patterns_reference.txt");
const TOLERANCE: f64 = 1e-6;

/// The pigment body each name of the data file stands for (as in patterns_reference.pov).
fn body(name: &str, g: &str) -> String {
    let pattern = match name {
        "agate_t" => "agate agate_turb 0.7 turbulence 0.4 octaves 4 omega 0.6 lambda 2.5",
        "marble_t" => "marble turbulence 0.8",
        "wood_t" => "wood turbulence <0.1, 0.05, 0> octaves 3",
        "spiral1_t" => "spiral1 5 turbulence 0.3",
        "spiral2" => "spiral2 3",
        "bozo_t" => "bozo turbulence <0.6, 0.3, 0.9> octaves 4 omega 0.6 lambda 2.5",
        "bozo_w" => {
            "bozo warp { turbulence 0.5 octaves 2 } scale 2 warp { turbulence <0, 1, 0> lambda 3 }"
        }
        "crackle_s" => "crackle solid",
        "crackle_f" => "crackle form <0.3, -0.5, 0.9> offset 0.2",
        "crackle_m1" => "crackle metric 1 form <-0.5, 1, 0>",
        "crackle_m3" => "crackle metric 3 offset 0.1",
        "w_repeat" => "bozo warp { repeat x*0.7 offset <0.1, 0.2, 0.3> flip <1, 0, 1> }",
        "w_bh" => "bozo warp { black_hole <0.5, 0, 0.2>, 1.3 strength 1.5 falloff 1.7 }",
        "w_bh_rep" => "bozo warp { black_hole <0, 0, 0>, 0.4 repeat <1, 1, 1> inverse }",
        "w_bh_unc" => {
            "bozo warp { black_hole <0, 0, 0>, 0.4 repeat <1, 0, 1> turbulence <0.2, 0, 0.3> }"
        }
        "w_cyl" => "bozo warp { cylindrical }",
        "w_cyl_o" => "bozo warp { cylindrical orientation y dist_exp 1 }",
        "w_sph" => "bozo warp { spherical dist_exp 0.5 }",
        "w_tor" => "bozo warp { toroidal major_radius 1.5 orientation x }",
        "w_planar" => "bozo warp { planar x, 0.3 }",
        "w_cubic" => "bozo warp { cubic }",
        "ripples_f" => "ripples frequency 3 phase 0.2",
        "waves_f" => "waves frequency 0.5 phase 0.4",
        plain => plain,
    };
    format!("{pattern} noise_generator {g}")
}

fn parse(body: &str) -> Pigment {
    let src = format!("sphere {{ 0, 1 pigment {{ {body} }} }}");
    let out = lang::parse_str("t.pov", &src, &Default::default());
    let scene = out
        .scene
        .unwrap_or_else(|| panic!("{src}: {:?}", out.diagnostics));
    scene.objects[0].texture[0].pigment.clone()
}

/// The end of POV-Ray's `Evaluate_TPat`: frequency and phase (kept in single precision),
/// then the wave shape.
fn shaped(raw: f64, pg: &Pigment) -> f64 {
    let m = &pg.modifiers;
    let (frequency, phase) = (m.frequency as f32 as f64, m.phase as f32 as f64);
    let mut v = raw;
    if frequency != 0.0 {
        v = (v * frequency + phase) % 1.00001;
    }
    if v < 0.0 {
        v -= v.floor();
    }
    match m.wave {
        Wave::Ramp => v,
        Wave::Sine => (1.0 + cycloidal(v)) * 0.5,
        Wave::Triangle => triangle_wave(v),
        Wave::Scallop => cycloidal(v * 0.5).abs(),
        Wave::Cubic => v * v * (3.0 - 2.0 * v),
        Wave::Poly(e) => v.powf(e),
    }
}

fn evaluate(pg: &Pigment, p: Vec3, ctx: &NoiseContext) -> f64 {
    let skip = noise_patterns::handles_turbulence(&pg.pattern);
    let q = pattern_point(pg.transform.inv_point(p), &pg.modifiers, skip);
    let raw = noise_patterns::value(&pg.pattern, q, &pg.modifiers, ctx).expect("a noise pattern");
    shaped(raw, pg)
}

#[test]
fn noise_patterns_match_povray() {
    let ctx = NoiseContext::new(2, 10);
    let mut cache: Option<(String, Pigment)> = None;
    let (mut compared, mut worst, mut worst_at) = (0, 0.0f64, String::new());
    for line in DATA.lines().filter(|l| !l.starts_with('#')) {
        let w: Vec<&str> = line.split_whitespace().collect();
        let key = format!("{} {}", w[0], w[1]);
        if cache.as_ref().map(|(k, _)| k) != Some(&key) {
            cache = Some((key.clone(), parse(&body(w[0], w[1]))));
        }
        let pg = &cache.as_ref().expect("parsed").1;
        let n: Vec<f64> = w[2..]
            .iter()
            .map(|s| s.parse().expect("a number"))
            .collect();
        let ours = evaluate(pg, Vec3::new(n[0], n[1], n[2]), &ctx);
        compared += 1;
        let d = (ours - n[3]).abs();
        if d > worst || d.is_nan() {
            (worst, worst_at) = (d, format!("{line} (ours {ours})"));
        }
    }
    println!("patterns: {compared} values, max |diff| {worst:e} at {worst_at}");
    assert!(compared >= 9000);
    assert!(worst <= TOLERANCE, "differs by {worst} at {worst_at}");
}
