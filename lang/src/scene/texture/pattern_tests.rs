//! Tests of the pattern grammar: pattern keywords and options, warps in order, maps.

use crate::ast::{
    Crackle, Fractal, FractalKind, MappingWarp, Normal, NormalMap, Pattern, Pavement, Pigment,
    Warp, Wave,
};
use crate::math::Vec3;

fn pigment(body: &str) -> Pigment {
    let src = format!("sphere {{ 0, 1 pigment {{ {body} }} }}");
    super::super::test_scene(&src).objects[0].texture[0]
        .pigment
        .clone()
}

fn normal(body: &str) -> Normal {
    let src = format!("sphere {{ 0, 1 normal {{ {body} }} }}");
    let s = super::super::test_scene(&src);
    s.objects[0].texture[0].normal.clone().expect("a normal")
}

use crate::scene::test_error as error;

#[test]
fn simple_patterns_are_typed() {
    for (kw, want) in [
        ("bozo", Pattern::Bozo),
        ("granite", Pattern::Granite),
        ("leopard", Pattern::Leopard),
        ("onion", Pattern::Onion),
        ("wrinkles", Pattern::Wrinkles),
    ] {
        let got = pigment(kw).pattern;
        assert_eq!(format!("{got:?}"), format!("{want:?}"));
    }
}

#[test]
fn pattern_defaults_follow_povray() {
    let pg = pigment("marble");
    assert_eq!(pg.modifiers.wave, Wave::Triangle);
    let pg = pigment("spiral2 5");
    assert!(matches!(pg.pattern, Pattern::Spiral2 { arms: 5 }));
    assert_eq!(pg.modifiers.wave, Wave::Triangle);
    let pg = pigment("agate");
    assert!(matches!(pg.pattern, Pattern::Agate { turb_scale } if turb_scale == 1.0));
    assert_eq!(
        pg.modifiers.turbulence.expect("agate's turbulence").octaves,
        6
    );
    let pg = pigment("quilted control0 0.3");
    assert!(matches!(pg.pattern, Pattern::Quilted { control0, control1 }
        if control0 == 0.3 && control1 == 1.0));
    assert_eq!(pg.modifiers.frequency, 0.0);
    assert_eq!(pigment("square").list.len(), 4);
    assert_eq!(pigment("cubic").list.len(), 6);
}

#[test]
fn crackle_and_fractal_options() {
    let pg = pigment("crackle form <1, 0, 0> metric 1 offset 0.5 solid");
    let want = Crackle {
        form: Vec3::X,
        metric: 1.0,
        offset: 0.5,
        solid: true,
    };
    assert!(matches!(pg.pattern, Pattern::Crackle(c) if c == want));
    let pg = pigment("julia <0.35, 0.28>, 40 exponent 3 exterior 2, 0.5 interior 1, 2");
    let want = Fractal {
        kind: FractalKind::Julia { c: [0.35, 0.28] },
        iterations: 40,
        exponent: 3,
        exterior: (2, 0.5),
        interior: (1, 2.0),
    };
    assert!(matches!(pg.pattern, Pattern::Fractal(f) if f == want));
    let pg = pigment("magnet 2 mandel 20");
    let magnet = FractalKind::Magnet {
        formula: 2,
        julia: None,
    };
    assert!(matches!(pg.pattern, Pattern::Fractal(f) if f.kind == magnet && f.iterations == 20));
}

#[test]
fn pavement_is_checked_and_reduced() {
    let pg = pigment("pavement number_of_sides 4 number_of_tiles 3 pattern 2 form 5 exterior 4");
    let want = Pavement {
        sides: 4,
        tiles: 3,
        pattern: 2,
        exterior: 1,
        interior: 0,
        form: 1,
    };
    assert!(matches!(pg.pattern, Pattern::Pavement(p) if p == want));
    let msg = error("sphere { 0, 1 pigment { pavement number_of_sides 5 } }");
    assert_eq!(msg, "number_of_sides of pavement must be 3, 4 or 6.");
    let msg = error("sphere { 0, 1 pigment { pavement number_of_tiles 2 pattern 2 } }");
    assert!(
        msg.starts_with("pattern value for pavement is out of range"),
        "{msg}"
    );
}

#[test]
fn options_with_the_wrong_pattern_are_errors() {
    let msg = error("sphere { 0, 1 pigment { bozo solid } }");
    assert_eq!(
        msg,
        "Keyword 'solid' can only be used in a crackle statement."
    );
    let msg = error("sphere { 0, 1 pigment { granite mortar 0.2 } }");
    assert_eq!(msg, "Keyword 'mortar' cannot be used with non-brick.");
    let msg = error("sphere { 0, 1 pigment { facets } }");
    assert_eq!(
        msg,
        "Keyword 'facets' can only be used in a normal statement."
    );
    let msg = error("sphere { 0, 1 pigment { bozo noise_generator 4 } }");
    assert_eq!(msg, "Value for noise_generator must be 0, 1, 2, or 3.");
    let msg = error("sphere { 0, 1 pigment { tiling 28 } }");
    assert_eq!(msg, "Tiling number must be between 1 and 27.");
}

#[test]
fn warps_keep_their_order_with_transforms_between() {
    let pg = pigment(
        "bozo turbulence 0.5 scale 2 warp { repeat x*3 flip y } rotate 90*y \
         warp { turbulence <1, 0, 0> octaves 3 } warp { cylindrical } translate z",
    );
    let w = &pg.modifiers.warps;
    assert_eq!(w.len(), 5, "{w:?}");
    assert!(matches!(&w[0], Warp::Transform(t) if t.point(Vec3::X) == Vec3::new(2.0, 0.0, 0.0)));
    assert!(matches!(&w[1], Warp::Repeat { axis: 0, width, flip, .. }
        if *width == 3.0 && *flip == Vec3::new(1.0, -1.0, 1.0)));
    assert!(matches!(&w[2], Warp::Transform(_)));
    assert!(matches!(&w[3], Warp::Turbulence(t) if t.octaves == 3 && t.amount == Vec3::X));
    assert!(matches!(
        &w[4],
        Warp::Mapping {
            kind: MappingWarp::Cylindrical,
            ..
        }
    ));
    // The transforms after the last warp stay in the pigment's own transform.
    assert_eq!(pg.transform.point(Vec3::ZERO), Vec3::Z);
    // Classic turbulence is kept apart: POV-Ray applies it innermost.
    assert_eq!(
        pg.modifiers.turbulence.expect("classic").amount,
        Vec3::splat(0.5)
    );
}

#[test]
fn black_hole_repeat_keeps_the_hole_in_its_cell() {
    let pg = pigment("bozo warp { black_hole <0, 0, 0>, 0.5 repeat <0.2, 0, 0> }");
    let Warp::BlackHole(bh) = &pg.modifiers.warps[0] else {
        panic!("not a black hole");
    };
    assert_eq!(bh.center.x, 0.5);
    assert_eq!(bh.repeat.expect("repeat").x, 1.0);
}

#[test]
fn normal_maps_and_normal_options() {
    let n = normal("bumps 0.4 noise_generator 3 accuracy 0.01");
    assert!(matches!(n.pattern, Pattern::Bumps));
    assert_eq!(
        (n.amount, n.modifiers.noise_generator, n.accuracy),
        (0.4, 3, 0.01)
    );
    let n = normal("gradient x normal_map { [0 bumps 0.5] [1 dents 0.2 scale 2] }");
    let NormalMap::Normals(map) = &n.map else {
        panic!("no normal map");
    };
    assert!(matches!(map[1].1.pattern, Pattern::Dents) && map[1].1.amount == 0.2);
    let n = normal("facets size 0.3 coords 1");
    assert!(matches!(n.pattern, Pattern::Facets { size, coords, .. }
        if size == 0.3 && coords == 1.0));
    let n = normal("wood slope_map { [0 <0, 1>] [1 <1, 0>] }");
    assert!(matches!(&n.map, NormalMap::Slopes(s) if s[1] == (1.0, [1.0, 0.0])));
    let msg = error("sphere { 0, 1 pigment { bozo slope_map { [0 <0, 1>] } } }");
    assert_eq!(
        msg,
        "Keyword 'slope_map' can only be used in a normal statement."
    );
}

#[test]
fn declared_pigment_maps_can_be_reused() {
    let src = "#declare M = pigment_map { [0 rgb 1] [1 bozo] }\n\
               sphere { 0, 1 pigment { spotted pigment_map { M } } }";
    let s = super::super::test_scene(src);
    assert_eq!(s.objects[0].texture[0].pigment.map.len(), 2);
}

#[test]
fn patterned_textures_keep_their_pattern_and_entries() {
    let src = "#declare T = texture { pigment { rgb x } }\n\
               sphere { 0, 1 texture { bozo turbulence 0.3 \
                 texture_map { [0 T] [1 pigment { rgb y } finish { phong 1 }] } scale 2 } }";
    let s = super::super::test_scene(src);
    let tp = s.objects[0].texture[0]
        .pattern
        .as_ref()
        .expect("a patterned texture");
    assert!(matches!(tp.pattern, Pattern::Bozo));
    assert_eq!(tp.map.len(), 2);
    assert_eq!(tp.map[1].1[0].finish.phong, 1.0);
    assert!(tp.modifiers.turbulence.is_some());
    assert_eq!(tp.transform.point(Vec3::X), Vec3::new(2.0, 0.0, 0.0));
    let s = super::super::test_scene(
        "sphere { 0, 1 texture { checker texture { T0 } } }"
            .replace("T0", "pigment { rgb z }")
            .as_str(),
    );
    let tp = s.objects[0].texture[0].pattern.as_ref().expect("checker");
    assert_eq!(tp.list.len(), 2, "the missing entry is the default texture");
    let msg = error("sphere { 0, 1 texture { bozo } }");
    assert_eq!(msg, "Patterned texture must have texture_map.");
    let msg = error("sphere { 0, 1 pigment { bozo texture_map { [0 pigment { rgb 1 }] } } }");
    assert_eq!(
        msg,
        "Keyword 'texture_map' can only be used in a texture statement."
    );
}

#[test]
fn scene_noise_generator_follows_the_version_until_set() {
    let g = |src: &str| super::super::test_scene(src).global.noise_generator;
    let obj = "sphere { 0, 1 pigment { bozo } }";
    assert_eq!(g(&format!("#version 3.1;\n{obj}")), 1);
    assert_eq!(g(&format!("#version 3.7;\n{obj}")), 2);
    assert_eq!(g(obj), 2);
    let explicit = format!("global_settings {{ noise_generator 2 }}\n#version 3.1;\n{obj}");
    assert_eq!(g(&explicit), 2);
}

#[test]
fn list_normals_become_an_indexed_normal_map() {
    let n = normal("checker normal { bumps 0.3 } normal { dents 0.2 } scale 2");
    let NormalMap::Normals(map) = &n.map else {
        panic!("no list");
    };
    assert_eq!(map.len(), 2);
    assert_eq!((map[0].0, map[1].0), (0.0, 1.0));
    assert!(matches!(map[1].1.pattern, Pattern::Dents) && map[1].1.amount == 0.2);
    let n = normal("hexagon normal { bumps }");
    assert!(matches!(&n.map, NormalMap::Normals(m) if m.len() == 3 && m[2].1.amount == 0.0));
    assert!(matches!(normal("checker 0.4").map, NormalMap::None));
}

#[test]
fn default_bump_size_reaches_normal_map_entries() {
    let src = "#default { normal { bump_size 1.5 } }
        sphere { 0, 1 normal { gradient x normal_map { [0.3 marble] [0.7 bumps 0.2] } } }";
    let s = super::super::test_scene(src);
    let n = s.objects[0].texture[0].normal.clone().expect("a normal");
    let NormalMap::Normals(entries) = &n.map else {
        panic!("a normal map: {:?}", n.map);
    };
    assert_eq!(entries[0].1.amount, 1.5);
    assert_eq!(entries[1].1.amount, 0.2);
}

#[test]
fn average_and_pigment_pattern_are_typed() {
    let p = pigment("average pigment_map { [1 rgb 1] [2 rgb 0] }");
    assert!(matches!(p.pattern, Pattern::Average));
    assert_eq!(p.map.len(), 2);
    let p =
        pigment("pigment_pattern { checker rgb 0.2 rgb 0.8 } color_map { [0 rgb 0] [1 rgb 1] }");
    let Pattern::PigmentPattern(inner) = &p.pattern else {
        panic!("{:?}", p.pattern);
    };
    assert!(matches!(inner.pattern, Pattern::Checker));
    assert_eq!(inner.list.len(), 2);
}

#[test]
fn function_density_slope_and_object_patterns_are_typed() {
    let pg = pigment("function { x * 2 + y }");
    let Pattern::Function(f) = &pg.pattern else {
        panic!("{:?}", pg.pattern);
    };
    assert_eq!(f.eval(&[0.25, 0.5, 0.0], &mut Vec::new()), 1.0);
    // Without the renderer's pattern evaluator a pattern body cannot be evaluated: the
    // pattern stays unsupported, its modifiers skipped.
    let pg = pigment("function { pattern { bozo } } color_map { [0 rgb 0] [1 rgb 1] }");
    assert!(matches!(pg.pattern, Pattern::Unsupported { .. }));

    let pg = pigment("slope { <0, 2, 0>, 0.2, 0.6 altitude <0, 0, 2>, 1, 3 }");
    let Pattern::Slope(s) = pg.pattern else {
        panic!("{:?}", pg.pattern);
    };
    assert_eq!((s.direction, s.altitude), (Vec3::Y, Vec3::Z));
    assert_eq!((s.slope_len, s.altitude_len), (0.5, 0.5));
    assert!((s.slope_range.0 - 0.2).abs() < 1e-12 && (s.slope_range.1 - 0.4).abs() < 1e-12);
    assert_eq!(s.altitude_range, (1.0, 2.0));
    let Pattern::Slope(s) = pigment("slope { point_at <1, 2, 3> }").pattern else {
        panic!("slope");
    };
    assert!(s.point_at && s.slope_len == 1.0 && s.direction == Vec3::new(1.0, 2.0, 3.0));

    let pg = pigment("object { sphere { 0, 1 } rgb 1 }");
    assert!(matches!(pg.pattern, Pattern::Object(_)));
    assert_eq!(pg.list.len(), 2);
}

#[test]
fn new_pattern_errors_follow_povray() {
    let msg = error("sphere { 0, 1 pigment { slope { point_at <1, 0, 0> altitude y } } }");
    assert!(
        msg.contains("'altitude' cannot be used with 'point_at'"),
        "{msg}"
    );
    let msg = error("sphere { 0, 1 pigment { slope <0, 0, 0> } }");
    assert!(msg.contains("Zero length"), "{msg}");
    let msg = error("sphere { 0, 1 pigment { density_file df3 \"no-such.df3\" } }");
    assert!(msg.contains("Cannot read media density file"), "{msg}");
    let msg = error("sphere { 0, 1 pigment { bozo interpolate 1 } }");
    assert!(msg.contains("non-density_file"), "{msg}");
    let msg = error("sphere { 0, 1 pigment { object { rgb 1 } } }");
    assert!(
        msg.contains("object or object identifier expected"),
        "{msg}"
    );
}

#[test]
fn function_pattern_of_a_pigment_function_stays_unsupported() {
    let src = "#declare F = function { pigment { rgb 1 } }\n\
               sphere { 0, 1 pigment { function { pow(F(x, y, z).x, 2) } } }";
    let pattern = &super::super::test_scene(src).objects[0].texture[0]
        .pigment
        .pattern;
    assert!(
        matches!(pattern, Pattern::Unsupported { .. }),
        "{pattern:?}"
    );
}

#[test]
fn uv_mapping_keeps_textures_out_of_the_object_transforms() {
    let s = super::super::test_scene(
        "sphere { 0, 1 uv_mapping pigment { checker } translate 3*x }\n\
         sphere { 0, 1 pigment { checker } translate 3*x }",
    );
    assert!(s.objects[0].flags.uv_mapping && !s.objects[1].flags.uv_mapping);
    assert!(s.objects[0].texture[0].pigment.transform.is_identity());
    assert!(!s.objects[1].texture[0].pigment.transform.is_identity());
    let msg = error("sphere { 0, 1 pigment { checker } uv_mapping }");
    assert!(
        msg.contains("uv_mapping must be specified before texture"),
        "{msg}"
    );
}

#[test]
fn tiles_is_a_checker_whose_first_tile_is_the_second_entry() {
    let s = super::super::test_scene(
        "#declare A = texture { pigment { rgb x } }
         #declare B = texture { pigment { rgb y } }
         plane { y, 0 texture { tiles { texture { A } tile2 texture { B } texture { A } } scale 3 } }",
    );
    let tp = s.objects[0].texture[0]
        .pattern
        .as_ref()
        .expect("a texture pattern");
    assert!(matches!(tp.pattern, Pattern::Checker));
    assert_eq!(
        (tp.list[0].len(), tp.list[1].len()),
        (2, 1),
        "tile2 has two layers"
    );
    assert!(!tp.transform.is_identity());
    let msg = error("plane { y, 0 texture { tiles { tile2 texture { pigment { rgb 1 } } } } }");
    assert!(msg.contains("First texture missing from tiles"), "{msg}");
}

#[test]
fn uv_mapping_in_a_block_wraps_the_rest_of_it() {
    use crate::ast::PigmentEntry;
    let pg = pigment("uv_mapping spiral2 8 color_map { [0 rgb 0] [1 rgb 1] } scale 0.2");
    assert!(matches!(pg.pattern, Pattern::UvMapping));
    let Some(PigmentEntry::Pigment(inner)) = pg.list.first() else {
        panic!("no inner pigment: {pg:?}");
    };
    assert!(matches!(inner.pattern, Pattern::Spiral2 { arms: 8 }));
    assert_eq!(inner.map.len(), 2);
    assert!(!inner.transform.is_identity() && pg.transform.is_identity());

    let n = normal("uv_mapping bumps 0.7 scale 0.1");
    assert!(matches!(n.pattern, Pattern::UvMapping));
    let NormalMap::Normals(entries) = &n.map else {
        panic!("no inner normal: {n:?}");
    };
    assert!(matches!(entries[0].1.pattern, Pattern::Bumps));
    assert!((entries[0].1.amount - 0.7).abs() < 1e-12);

    let s = super::super::test_scene(
        "sphere { 0, 1 texture { uv_mapping pigment { checker } finish { ambient 1 } } }",
    );
    let tp = s.objects[0].texture[0].pattern.as_ref().expect("a pattern");
    assert!(matches!(tp.pattern, Pattern::UvMapping));
    assert!(matches!(tp.list[0][0].pigment.pattern, Pattern::Checker));
}
