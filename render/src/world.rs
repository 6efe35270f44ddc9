//! The world: the scene's objects converted to [`Node`] trees with materials and
//! interiors, the lights, the camera, and a BVH over the bounded top-level objects.
//! Building it is where unsupported features are found and reported, once each.

use crate::accel::{Accel, AccelKind, BoxTests};
use crate::camera::Camera;
use crate::colour::Rgb;
use crate::fog::Fogs;
use crate::interior::InteriorList;
use crate::light_groups::LightGroups;
use crate::lighting::Light;
use crate::material::{Material, Pieces};
use crate::math::{Aabb, Ray, Vec3};
use crate::noise_patterns::NoiseContext;
use crate::shapes::csg::{Csg, CsgKind};
use crate::shapes::mesh::{Mesh, MeshGeometry};
use crate::shapes::{
    bicubic, blob, boxes, cone, cylinder, disc, height_field, isosurface, julia, ovus, parametric,
    plane, poly, quadric, sphere,
};
use crate::shapes::{lathe, prism, sor, superellipsoid, sweep, text, torus, triangle};
use crate::shapes::{Geometry, Hit, Leaf, Node};
use crate::sky::Sky;
use crate::stats::Stats;
use crate::trace::MIN_ISECT_DEPTH;
use crate::unsupported::{self, Feature};
use lang::ast::{self, CsgOp, Interior, ObjectFlags, Scene, Shape};
use lang::diag::Diagnostic;
use lang::source::Span;
use materials::MaterialTable;
use std::collections::{HashMap, HashSet};
use std::sync::Arc;

mod blockers;
mod materials;
pub use blockers::{Blocker, Reach};

/// A top-level object with the visibility flags that select which rays see it.
#[derive(Clone, Debug)]
pub struct TopObject {
    pub node: Node,
    pub flags: ObjectFlags,
    /// `bounded_by` objects: a ray that neither hits nor starts inside each of them skips
    /// the object (Ray_In_Bound).
    pub bound: Vec<Node>,
    /// The box the BVH uses: the object's, narrowed to its bounding objects'.
    pub bounds: Aabb,
    /// Whether [`World::blockers`] can find its hits in one search.
    origin_independent: bool,
}

impl TopObject {
    fn new(node: Node, flags: ObjectFlags, bound: Vec<Node>) -> TopObject {
        let bounds = bound
            .iter()
            .fold(node.bounds(), |b, n| b.intersection(&n.bounds()));
        TopObject {
            origin_independent: bound.is_empty() && blockers::node_origin_independent(&node),
            node,
            flags,
            bound,
            bounds,
        }
    }

    /// False for an untransformed plane that the ray runs along or away from: unbounded,
    /// it has no box to spare the full test.
    fn may_hit(&self, ray: &Ray) -> bool {
        match &self.node {
            Node::Leaf(l) if l.transform.is_none() => match &l.geom {
                Geometry::Plane(p) => p.may_hit(ray),
                _ => true,
            },
            _ => true,
        }
    }

    /// Ray_In_Bound.
    fn admits<'w>(&'w self, ray: &Ray, stats: &mut Stats, scratch: &mut Vec<Hit<'w>>) -> bool {
        self.bound.iter().all(|b| {
            scratch.clear();
            b.hits(ray, stats, scratch);
            scratch.iter().any(|h| h.t >= MIN_ISECT_DEPTH) || b.inside(ray.origin)
        })
    }
}

/// Scene-wide settings the tracer consults.
#[derive(Clone, Debug)]
pub struct Settings {
    pub max_trace_level: u32,
    pub adc_bailout: f64,
    pub ambient_light: Rgb,
    pub irid_wavelength: Rgb,
    /// `Scene::effective_version` (370, 362, …).
    pub version: u32,
    /// `assumed_gamma` (1 when absent): antialiasing compares colours after decoding it.
    pub working_gamma: f64,
    /// The scene's `noise_generator` (irid turbulence uses it).
    pub noise_generator: u32,
}

#[derive(Debug)]
pub struct World {
    pub objects: Vec<TopObject>,
    accel: Accel,
    /// Indices into `objects` of the objects the acceleration structure does not hold.
    unbounded: Vec<u32>,
    bvh_items: Vec<u32>,
    pub materials: Vec<Material>,
    /// What each material lets through to shadow rays, when that is the same everywhere.
    pub shadow_filters: Vec<Option<Rgb>>,
    pub interiors: Vec<Interior>,
    pub lights: Vec<Light>,
    /// The lights of light groups; they light only the leaves whose set names them.
    pub group_lights: Vec<Light>,
    /// Light sets of light groups: indices into `group_lights`, innermost group first.
    /// Set 0 is empty (objects in no light group).
    pub light_sets: Vec<Vec<u32>>,
    /// Whether each interior (by id) belongs to a `hollow` object: fog only acts on rays
    /// that are inside hollow objects only.
    pub hollow: Vec<bool>,
    pub fogs: Fogs,
    pub camera: Camera,
    pub sky: Sky,
    pub settings: Settings,
    /// Interiors containing the camera, outermost first.
    pub camera_interiors: Vec<u32>,
}

/// Which rays an intersection query is for (§12.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Visibility {
    /// Primary rays and rays that descend from them through refraction only.
    Image,
    /// Rays that passed through a reflection.
    Reflection,
    /// Shadow rays.
    Shadow,
}

impl Visibility {
    fn sees(self, f: &ObjectFlags) -> bool {
        match self {
            Visibility::Image => !f.no_image,
            Visibility::Reflection => !f.no_reflection,
            Visibility::Shadow => !f.no_shadow,
        }
    }
}

/// Collects diagnostics, each message at each location once.
#[derive(Default)]
pub struct Warnings {
    seen: HashSet<(String, Option<Span>)>,
    pub list: Vec<Diagnostic>,
}

impl Warnings {
    pub fn add(&mut self, d: Diagnostic) {
        if self.seen.insert((d.message.clone(), d.span)) {
            self.list.push(d);
        }
    }
    /// Adds `ds`, giving those without a location the span `at`.
    fn absorb(&mut self, ds: Vec<Diagnostic>, at: Option<Span>) {
        for mut d in ds {
            d.span = d.span.or(at);
            self.add(d);
        }
    }
}

/// What a CSG child inherits from its parent.
#[derive(Clone, Copy)]
struct Inherit<'a> {
    texture: &'a [ast::Texture],
    interior_texture: Option<&'a [ast::Texture]>,
    interior: Option<u32>,
    material: Option<u32>,
    /// The light set of the innermost enclosing light group (0: none).
    light_set: u32,
}

struct Builder<'s> {
    materials: MaterialTable<'s>,
    interiors: Vec<Interior>,
    hollow: Vec<bool>,
    groups: LightGroups,
    warnings: Warnings,
    /// Off for geometry-only builds (parse-time queries): every leaf gets material 0.
    shade: bool,
    /// The scene's noise generator and wave sources, shared by every pattern.
    noise: Arc<NoiseContext>,
    /// Each mesh's triangles and BVH, built once and shared by the copies of the mesh
    /// (keyed by the address of the AST's shared arrays).
    meshes: HashMap<usize, Arc<MeshGeometry>>,
    /// Where fonts are looked for after the current directory.
    library_paths: Vec<std::path::PathBuf>,
}

impl World {
    pub fn build(scene: &Scene, width: u32, height: u32) -> (World, Vec<Diagnostic>) {
        World::build_with(scene, width, height, AccelKind::default())
    }

    /// [`World::build`] with the given acceleration structure.
    pub fn build_with(
        scene: &Scene,
        width: u32,
        height: u32,
        accel: AccelKind,
    ) -> (World, Vec<Diagnostic>) {
        World::build_with_paths(scene, width, height, accel, Vec::new())
    }

    /// As [`World::build_with`], finding fonts in `library_paths` too.
    pub fn build_with_paths(
        scene: &Scene,
        width: u32,
        height: u32,
        accel: AccelKind,
        library_paths: Vec<std::path::PathBuf>,
    ) -> (World, Vec<Diagnostic>) {
        let mut b = Builder {
            library_paths,
            materials: MaterialTable::new(),
            interiors: vec![Interior::default()],
            hollow: vec![false],
            groups: LightGroups::default(),
            warnings: Warnings::default(),
            shade: true,
            noise: Arc::new(NoiseContext::new(
                scene.global.noise_generator,
                scene.global.number_of_waves,
            )),
            meshes: HashMap::new(),
        };
        b.materials
            .push(Material::compile(&[], None, &b.noise, &mut Vec::new()));
        let mut cam_warnings = Vec::new();
        let camera = Camera::new(&scene.camera, width, height, &mut cam_warnings);
        b.warnings.absorb(cam_warnings, scene.camera.span);
        let root = Inherit {
            texture: &[],
            interior_texture: None,
            interior: None,
            material: None,
            light_set: 0,
        };
        let mut objects = Vec::new();
        for o in &scene.objects {
            b.top_level(o, root, o.flags, &mut objects);
        }
        let lights = scene.lights.iter().map(|l| b.light(l)).collect();
        b.warnings.absorb(unsupported::scene_warnings(scene), None);
        let mut sky_warnings = Vec::new();
        let sky = Sky::new(scene, &mut sky_warnings);
        b.warnings.absorb(sky_warnings, None);
        let (bounded, unbounded): (Vec<u32>, Vec<u32>) =
            (0..objects.len() as u32).partition(|&i| !objects[i as usize].bounds.is_unbounded());
        let boxes: Vec<_> = bounded
            .iter()
            .map(|&i| objects[i as usize].bounds)
            .collect();
        let camera_interiors = objects
            .iter()
            .filter_map(|o| {
                o.node
                    .leaf_containing(camera.location())
                    .map(|l| l.interior)
            })
            .collect();
        let g = &scene.global;
        let materials = b.materials.finish(&b.noise, &mut b.warnings);
        let world = World {
            accel: Accel::build(accel, &boxes),
            bvh_items: bounded,
            unbounded,
            objects,
            shadow_filters: materials
                .iter()
                .map(crate::shadow::constant_filter)
                .collect(),
            materials,
            interiors: b.interiors,
            lights,
            group_lights: b.groups.lights,
            light_sets: b.groups.sets,
            hollow: b.hollow,
            fogs: Fogs::new(&scene.atmosphere.fogs, scene.global.noise_generator),
            camera,
            settings: Settings {
                max_trace_level: g.max_trace_level.clamp(1, 256),
                adc_bailout: g.adc_bailout,
                ambient_light: Rgb::of(&g.ambient_light),
                irid_wavelength: Rgb::of(&g.irid_wavelength),
                version: scene.effective_version(),
                working_gamma: g.assumed_gamma.unwrap_or(1.0),
                noise_generator: g.noise_generator,
            },
            sky,
            camera_interiors,
        };
        (world, b.warnings.list)
    }

    /// Whether a ray inside `interiors` is in hollow objects only (POV-Ray's hollow ray),
    /// so that fog acts on it.
    /// Warnings that only the render itself can show (an isosurface's `max_gradient`
    /// against the gradients its rays found), once per message and object.
    pub fn render_warnings(&self) -> Vec<Diagnostic> {
        let mut w = Warnings::default();
        for obj in &self.objects {
            obj.node.for_each_leaf(&mut |leaf| {
                if let Geometry::Isosurface(iso) = &leaf.geom {
                    if let Some(m) = iso.gradient_warning() {
                        w.add(Diagnostic::warning(m, leaf.span));
                    }
                }
            });
        }
        w.list
    }

    pub fn is_hollow(&self, interiors: &InteriorList) -> bool {
        interiors.ids().iter().all(|&id| self.hollow[id as usize])
    }

    /// The texture at a hit, seen from the front or the `back`: the hit's material, or
    /// for a blob with textured components the blend of theirs (`Determine_Textures`).
    pub fn pieces<'w>(&'w self, hit: &Hit<'w>, back: bool) -> Pieces<'w> {
        let leaf = hit.leaf;
        let own = &self.materials[hit.material as usize];
        let at = hit.texture_point();
        if own.uses_uv || matches!(leaf.geom, Geometry::Blob(_)) {
            // Block-level uv_mapping items read it (cheap for blobs, which have no uv).
            crate::surface_patterns::set_uv(crate::uv_mapping::uv_point(hit));
        }
        let Geometry::Blob(b) = &leaf.geom else {
            return own.pieces(at, back);
        };
        let Some(ids) = b.component_materials() else {
            return own.pieces(at, back);
        };
        let local = leaf
            .transform
            .as_ref()
            .map_or(hit.point, |t| t.inv_point(hit.point));
        let mut out = Pieces::default();
        b.texture_weights(local, |c, w| {
            self.materials[ids[c as usize] as usize].add_pieces(at, back, w, &mut out);
        });
        if out.as_slice().is_empty() {
            return own.pieces(at, back);
        }
        out
    }

    /// The interiors containing `p`, in scene order (InitRayContainerState).
    pub fn interiors_at(&self, p: Vec3) -> InteriorList {
        let mut list = InteriorList::default();
        for id in containing(&self.objects, p) {
            list.push(id);
        }
        list
    }

    /// The nearest hit with distance in `[min_t, max_t)` among objects visible to `vis`.
    /// `scratch` is reused between calls so that tracing does not allocate.
    pub fn closest<'w>(
        &'w self,
        ray: &Ray,
        min_t: f64,
        max_t: f64,
        vis: Visibility,
        stats: &mut Stats,
        scratch: &mut Vec<Hit<'w>>,
    ) -> Option<Hit<'w>> {
        let mut best = Nearest::new(min_t, max_t);
        let mut test = |index: u32, best: &mut Nearest<'w>| -> f64 {
            let obj = &self.objects[index as usize];
            if vis.sees(&obj.flags) && obj.admits(ray, stats, scratch) {
                let limit = best.limit();
                let direct = match &obj.node {
                    Node::Leaf(l) => l.nearest_direct(ray, min_t, limit, stats),
                    Node::Csg(_) => None,
                };
                let found = match direct {
                    Some(found) => found,
                    None => obj.node.nearest(ray, min_t, limit, stats, scratch),
                };
                if let Some(h) = found {
                    best.offer(index, std::slice::from_ref(&h));
                }
            }
            best.limit()
        };
        for &i in &self.unbounded {
            if self.objects[i as usize].may_hit(ray) {
                test(i, &mut best);
            }
        }
        let mut boxes = BoxTests::default();
        let mut visited = 0u64;
        let limit = best.limit();
        self.accel.traverse(ray, limit, &mut boxes, |item, _| {
            visited += 1;
            test(self.bvh_items[item as usize], &mut best)
        });
        stats.count_boxes(boxes, self.bvh_items.len() as u64, visited);
        best.hit
    }
}

/// The nearest hit so far in `World::closest`. At exactly equal depth the object declared
/// first wins, as in POV-Ray: coincident surfaces (a sphere written twice with two
/// textures) show the first one whatever order the bounding tree tests them in.
struct Nearest<'w> {
    hit: Option<Hit<'w>>,
    /// Scene index of the object `hit` is on.
    index: u32,
    min_t: f64,
    max_t: f64,
}

impl<'w> Nearest<'w> {
    fn new(min_t: f64, max_t: f64) -> Self {
        Nearest {
            hit: None,
            index: u32::MAX,
            min_t,
            max_t,
        }
    }

    /// Takes the nearest of object `index`'s hits if it beats the best so far.
    fn offer(&mut self, index: u32, hits: &[Hit<'w>]) {
        let bound = self.hit.map_or(self.max_t, |h| h.t);
        let mut own: Option<&Hit<'w>> = None;
        for h in hits {
            if h.t >= self.min_t && h.t <= bound && own.is_none_or(|o| h.t < o.t) {
                own = Some(h);
            }
        }
        let Some(h) = own else { return };
        if h.t < bound || (self.hit.is_some() && index < self.index) {
            self.hit = Some(*h);
            self.index = index;
        }
    }

    /// The distance limit for box tests: the best depth widened by a few ulps, because
    /// a box's own hit (a division) and its bounding box's entry (a multiplication by
    /// the inverse direction) may round apart, and a tie must still be tested.
    fn limit(&self) -> f64 {
        self.hit.map_or(self.max_t, |h| h.t + h.t.abs() * 1e-12)
    }
}

/// The geometry of one object on its own (no materials; warnings discarded), for
/// parse-time queries.
pub fn object_node(obj: &ast::Object) -> Option<Node> {
    let mut b = Builder {
        materials: MaterialTable::new(),
        interiors: vec![Interior::default()],
        hollow: vec![false],
        groups: LightGroups::default(),
        warnings: Warnings::default(),
        shade: false,
        noise: Arc::new(NoiseContext::new(2, 0)),
        meshes: HashMap::new(),
        // Parse-time queries do not know the command line's paths: POV-Ray's own fonts.
        library_paths: vec!["/usr/share/povray-3.7/include".into()],
    };
    let root = Inherit {
        texture: &[],
        interior_texture: None,
        interior: None,
        material: Some(0),
        light_set: 0,
    };
    b.node(obj, root)
}

/// A light ready for shading, with the warnings it calls for.
fn world_light(warnings: &mut Warnings, l: &ast::Light) -> Light {
    if l.area.as_ref().is_some_and(|a| a.jitter) {
        warnings.add(unsupported::warning(Feature::AreaLightJitter, l.span));
    }
    Light::new(l)
}

/// Visibility flags of a split union's child: its own plus the union's.
fn merge_flags(parent: ObjectFlags, child: ObjectFlags) -> ObjectFlags {
    ObjectFlags {
        no_shadow: parent.no_shadow || child.no_shadow,
        no_image: parent.no_image || child.no_image,
        no_reflection: parent.no_reflection || child.no_reflection,
        no_radiosity: parent.no_radiosity || child.no_radiosity,
        ..child
    }
}

/// Interior ids of the objects containing `p`.
fn containing(objects: &[TopObject], p: Vec3) -> impl Iterator<Item = u32> + '_ {
    objects
        .iter()
        .filter_map(move |o| o.node.leaf_containing(p).map(|l| l.interior))
}

impl<'s> Builder<'s> {
    fn light(&mut self, l: &ast::Light) -> Light {
        world_light(&mut self.warnings, l)
    }

    fn interior_for(&mut self, obj: &'s ast::Object, parent: Option<u32>) -> u32 {
        match parent {
            // A child that declares nothing shares its parent's interior (POV-Ray's
            // Post_Process shares the pointer). The interpreter may already have copied the
            // parent's interior into the child, so an equal value counts as shared too:
            // the identity matters for the ray's interior list.
            Some(id)
                if obj.interior == Interior::default()
                    || obj.interior == self.interiors[id as usize] =>
            {
                id
            }
            _ => {
                if obj.interior.dispersion != 1.0 {
                    self.warnings
                        .add(unsupported::warning(Feature::Dispersion, obj.span));
                }
                self.interiors.push(obj.interior);
                self.hollow.push(obj.flags.hollow);
                self.interiors.len() as u32 - 1
            }
        }
    }

    fn material_for(&mut self, obj: &'s ast::Object, inh: Inherit<'s>) -> u32 {
        if !self.shade {
            return 0;
        }
        if obj.texture.is_empty() && obj.interior_texture.is_none() {
            if let Some(m) = inh.material {
                return m;
            }
        }
        let texture = if obj.texture.is_empty() {
            inh.texture
        } else {
            &obj.texture[..]
        };
        let inner = obj.interior_texture.as_deref().or(inh.interior_texture);
        // Texture warnings keep their own location (if the AST has one) rather than the
        // object's: a declared texture used by many objects is reported once.
        self.materials
            .defer(texture, inner, self.warnings.list.len())
    }

    /// What the children of CSG `obj` inherit, with `obj`'s interior and material ids.
    fn child_inherit(&mut self, obj: &'s ast::Object, inh: Inherit<'s>) -> Inherit<'s> {
        let interior = self.interior_for(obj, inh.interior);
        let material = self.material_for(obj, inh);
        Inherit {
            texture: if obj.texture.is_empty() {
                inh.texture
            } else {
                &obj.texture[..]
            },
            interior_texture: obj.interior_texture.as_deref().or(inh.interior_texture),
            interior: Some(interior),
            material: Some(material),
            light_set: {
                let warnings = &mut self.warnings;
                let light = |l: &ast::Light| world_light(warnings, l);
                self.groups.set_for(obj, inh.light_set, light)
            },
        }
    }

    /// Adds `obj` to the top level. Unclipped unions are replaced by their children
    /// (POV-Ray's `Split_Unions`): a union's surfaces and inside are exactly its
    /// children's, and each child then gets its own place in the BVH and its own
    /// visibility flags (merged with the union's).
    fn top_level(
        &mut self,
        obj: &'s ast::Object,
        inh: Inherit<'s>,
        flags: ObjectFlags,
        out: &mut Vec<TopObject>,
    ) {
        if let Shape::Csg {
            op: CsgOp::Union,
            children,
        } = &obj.shape
        {
            if obj.clipped_by.is_empty() && obj.bounded_by.is_empty() && !obj.flags.inverse {
                let child_inh = self.child_inherit(obj, inh);
                for c in children {
                    self.top_level(c, child_inh, merge_flags(flags, c.flags), out);
                }
                return;
            }
        }
        if let Some(node) = self.node(obj, inh) {
            let root = Inherit {
                texture: &[],
                interior_texture: None,
                interior: None,
                material: Some(0),
                light_set: 0,
            };
            let bound = obj
                .bounded_by
                .iter()
                .filter_map(|b| self.node(b, root))
                .collect();
            out.push(TopObject::new(node, flags, bound));
        }
    }

    fn node(&mut self, obj: &'s ast::Object, inh: Inherit<'s>) -> Option<Node> {
        let geom = match &obj.shape {
            Shape::Csg { op, children } => {
                let child_inh = self.child_inherit(obj, inh);
                let mut kids: Vec<Node> = children
                    .iter()
                    .filter_map(|c| self.node(c, child_inh))
                    .collect();
                mark_csg_children(&mut kids);
                if kids.is_empty() {
                    return None;
                }
                let kind = match op {
                    CsgOp::Union => CsgKind::Union,
                    CsgOp::Merge => CsgKind::Merge,
                    CsgOp::Intersection | CsgOp::Difference => CsgKind::Intersection,
                };
                return Some(self.finish_node(Node::Csg(Csg::new(kind, kids)), obj));
            }
            Shape::Unsupported { keyword } => {
                self.warnings
                    .add(unsupported::warning(Feature::Object(keyword), obj.span));
                return None;
            }
            Shape::Isosurface(iso) => match &iso.function {
                Some(f) => {
                    Geometry::Isosurface(Box::new(isosurface::Isosurface::new(iso, f.clone())))
                }
                None => {
                    let feature = Feature::ShapeFunction("isosurface");
                    self.warnings.add(unsupported::warning(feature, obj.span));
                    return None;
                }
            },
            Shape::JuliaFractal(j) => match julia::Julia::new(j) {
                Some(g) => Geometry::JuliaFractal(Box::new(g)),
                None => {
                    let feature = Feature::Object("julia_fractal");
                    self.warnings.add(unsupported::warning(feature, obj.span));
                    return None;
                }
            },
            Shape::Text(t) => match text::Text::load(t, &self.library_paths) {
                Ok(g) => Geometry::Text(Box::new(g)),
                Err(message) => {
                    self.warnings.add(Diagnostic::warning(message, obj.span));
                    return None;
                }
            },
            Shape::Parametric(p) => match p.functions.clone() {
                [Some(x), Some(y), Some(z)] => {
                    Geometry::Parametric(Box::new(parametric::Parametric::new(p, [x, y, z])))
                }
                _ => {
                    let feature = Feature::ShapeFunction("parametric");
                    self.warnings.add(unsupported::warning(feature, obj.span));
                    return None;
                }
            },
            s if unsupported::parse_only_shape(s).is_some() => {
                let keyword = unsupported::parse_only_shape(s).unwrap_or_default();
                self.warnings
                    .add(unsupported::warning(Feature::Object(keyword), obj.span));
                return None;
            }
            // Moved to `Scene::lights` by the interpreter.
            Shape::Light(_) => return None,
            Shape::Mesh(mesh) => self.mesh(mesh, obj, inh),
            // POV-Ray moves its control points instead of keeping a transform.
            Shape::BicubicPatch(b) => {
                let points = b.points.map(|row| row.map(|p| obj.transform.point(p)));
                Geometry::BicubicPatch(Box::new(bicubic::BicubicPatch::new(b, points)))
            }
            Shape::HeightField(hf) => self.height_field(hf, obj)?,
            other => primitive(other)?,
        };
        let interior = self.interior_for(obj, inh.interior);
        let mut material = self.material_for(obj, inh);
        let mut geom = geom;
        if let (Geometry::Blob(g), Shape::Blob(b)) = (&mut geom, &obj.shape) {
            material = self.blob_materials(g, b, material);
        }
        let in_world = match &mut geom {
            Geometry::BicubicPatch(_) => true,
            Geometry::Box(b) => b.absorb(&obj.transform),
            _ => false,
        };
        let transform = (!obj.transform.is_identity() && !in_world).then_some(obj.transform);
        let mut leaf = Leaf::new(geom, transform, material, interior);
        leaf.double_illuminate = obj.flags.double_illuminate;
        leaf.light_set = inh.light_set;
        leaf.no_global_lights = obj.flags.no_global_lights;
        leaf.uv_mapping = obj.flags.uv_mapping;
        leaf.span = obj.span;
        Some(self.finish_node(Node::Leaf(Box::new(leaf)), obj))
    }

    /// A mesh's shared geometry, with world materials for its face textures.
    fn mesh(&mut self, mesh: &ast::Mesh, obj: &'s ast::Object, inh: Inherit<'s>) -> Geometry {
        let key = Arc::as_ptr(&mesh.data) as usize;
        let geometry = self
            .meshes
            .entry(key)
            .or_insert_with(|| Arc::new(MeshGeometry::new(mesh.data.clone())))
            .clone();
        let inner = obj.interior_texture.as_deref().or(inh.interior_texture);
        let materials = mesh
            .textures
            .iter()
            .map(|t| {
                if !self.shade {
                    return 0;
                }
                let mut ws = Vec::new();
                let m = Material::compile(std::slice::from_ref(t), inner, &self.noise, &mut ws);
                self.warnings.absorb(ws, None);
                self.materials.push(m)
            })
            .collect();
        Geometry::Mesh(Mesh::new(geometry, mesh.inside_vector, materials).with_uv(mesh.uv.clone()))
    }

    /// Gives a blob with textured components a material per component (the blob's own for
    /// the others); returns the blob's material id, made non-opaque when a component's
    /// texture lets light through.
    fn blob_materials(&mut self, g: &mut blob::Blob, b: &ast::Blob, own: u32) -> u32 {
        if !self.shade || !b.multi_textured() {
            return own;
        }
        let mut opaque = self.materials.get(own, &self.noise).opaque;
        let ids = b
            .components
            .iter()
            .map(|c| {
                if c.texture.is_empty() {
                    return own;
                }
                let mut ws = Vec::new();
                let m = Material::compile(&c.texture, None, &self.noise, &mut ws);
                self.warnings.absorb(ws, None);
                opaque &= m.opaque;
                self.materials.push(m)
            })
            .collect();
        g.set_component_materials(ids);
        let own_material = self.materials.get(own, &self.noise);
        if opaque || !own_material.opaque {
            return own;
        }
        let mut m = own_material.clone();
        m.opaque = false;
        self.materials.push(m)
    }

    /// A height field's grid, read from its image; `None` (warned) when it cannot be.
    fn height_field(&mut self, hf: &ast::HeightField, obj: &ast::Object) -> Option<Geometry> {
        // The function of a `function W, H { }` height field sees the scene's noise.
        let ctx = lang::function::Context {
            noise_generator: self.noise.scene_generator,
        };
        let made = crate::image::load_in(&hf.source, &ctx).and_then(|img| {
            height_field::HeightField::new(&img, hf.smooth, hf.water_level, hf.hierarchy)
        });
        match made {
            Ok(g) => Some(Geometry::HeightField(Box::new(g))),
            Err(e) => {
                let msg = format!("height_field left out: {e}");
                self.warnings.add(Diagnostic::warning(msg, obj.span));
                None
            }
        }
    }

    /// Applies `inverse` and `clipped_by`.
    fn finish_node(&mut self, node: Node, obj: &'s ast::Object) -> Node {
        let node = if obj.flags.inverse {
            node.invert()
        } else {
            node
        };
        let root = Inherit {
            texture: &[],
            interior_texture: None,
            interior: None,
            material: Some(0),
            light_set: 0,
        };
        let clips: Vec<Node> = obj
            .clipped_by
            .iter()
            .filter_map(|c| self.node(c, root))
            .collect();
        node.clip(clips)
    }
}

/// Tells the shapes that, as POV-Ray's, stop at their first hit outside CSG that they
/// are CSG children (every hit counts there).
fn mark_csg_children(kids: &mut [Node]) {
    for k in kids {
        match k {
            Node::Leaf(l) => {
                if let Geometry::JuliaFractal(j) = &mut l.geom {
                    j.keep_all_hits();
                }
            }
            Node::Csg(c) => mark_csg_children(&mut c.children),
        }
    }
}

/// The geometry of a non-CSG shape; `None` for degenerate triangles.
fn primitive(shape: &Shape) -> Option<Geometry> {
    Some(match *shape {
        Shape::Sphere { center, radius } => Geometry::Sphere(sphere::Sphere {
            centre: center,
            radius,
        }),
        Shape::Plane { normal, distance } => Geometry::Plane(plane::Plane {
            normal: normal.normalize(),
            distance,
        }),
        Shape::Box { min, max } => Geometry::Box(boxes::BoxShape {
            min: min.min(max),
            max: min.max(max),
        }),
        Shape::Cylinder {
            base,
            cap,
            radius,
            open,
        } => Geometry::Cylinder(cylinder::Cylinder::new(base, cap, radius, open)),
        Shape::Cone {
            base,
            base_radius,
            cap,
            cap_radius,
            open,
        } => {
            if (base_radius - cap_radius).abs() < 1e-10 {
                Geometry::Cylinder(cylinder::Cylinder::new(base, cap, base_radius, open))
            } else {
                Geometry::Cone(cone::Cone::new(base, base_radius, cap, cap_radius, open))
            }
        }
        Shape::Torus { major, minor, .. } => Geometry::Torus(torus::Torus { major, minor }),
        Shape::Quadric { a, b, c, d } => Geometry::Quadric(quadric::Quadric {
            squares: a,
            mixed: b,
            linear: c,
            constant: d,
        }),
        Shape::Poly {
            order,
            ref coefficients,
            sturm,
        } => Geometry::Poly(poly::Poly::new(
            order as usize,
            coefficients.clone(),
            sturm,
        )?),
        Shape::Disc {
            center,
            normal,
            radius,
            hole_radius,
        } => Geometry::Disc(disc::Disc::new(center, normal, radius, hole_radius)),
        Shape::Triangle { a, b, c } => Geometry::Triangle(triangle::Triangle::new(a, b, c)?),
        Shape::SmoothTriangle {
            a,
            na,
            b,
            nb,
            c,
            nc,
        } => Geometry::SmoothTriangle(triangle::SmoothTriangle::new([a, b, c], [na, nb, nc])?),
        Shape::Lathe(ref l) => Geometry::Lathe(lathe::Lathe::new(l)?),
        Shape::Sor(ref s) => Geometry::Sor(sor::Sor::new(s)?),
        Shape::Prism(ref s) => Geometry::Prism(prism::Prism::new(s)?),
        Shape::Superellipsoid { e, n } => {
            Geometry::Superellipsoid(superellipsoid::Superellipsoid::new(e, n))
        }
        Shape::Blob(ref b) => Geometry::Blob(Box::new(blob::Blob::new(b)?)),
        Shape::Isosurface(_)
        | Shape::Parametric(_)
        | Shape::JuliaFractal(_)
        | Shape::BicubicPatch(_)
        | Shape::Text(_) => return None,
        Shape::SphereSweep(ref s) => Geometry::SphereSweep(Box::new(sweep::SphereSweep::new(s)?)),
        Shape::Ovus {
            bottom_radius,
            top_radius,
        } => Geometry::Ovus(ovus::Ovus::new(bottom_radius, top_radius)),
        Shape::Csg { .. }
        | Shape::Light(_)
        | Shape::Mesh(_)
        | Shape::HeightField(_)
        | Shape::Unsupported { .. } => return None,
    })
}
