//! The normal-only perturbations against renders by real POV-Ray 3.7.0.10 (see the header
//! of `data/normals_reference.txt`): the plane y = 0 seen from above through an
//! orthographic camera, white and purely diffuse under one parallel light, so each linear
//! 16-bit pixel is `max(0, N·L)` for the perturbed normal at that pixel's point.

use lang::ast::Normal;
use lang::math::Vec3;
use render::noise_normals::perturb;
use render::noise_patterns::NoiseContext;

const DATA: &str = include_str!("data/normals_reference.txt");

/// The `normal {}` of each pattern number in normals_reference.pov.
const NORMALS: [&str; 7] = [
    "bumps 0.6",
    "dents 1.5",
    "wrinkles 0.4",
    "ripples 0.5 frequency 2",
    "waves 0.7 frequency 3 phase 0.1",
    "quilted 0.8 control0 0.3 control1 0.9",
    "facets coords 0.5 size 0.3",
];
const LIGHTS: [Vec3; 3] = [
    Vec3::new(1.0, 3.0, 0.0),
    Vec3::new(0.0, 1.0, 0.0),
    Vec3::new(0.0, 3.0, -1.0),
];
/// Half a unit of 16-bit quantisation, plus a little for single-precision colours.
const TOLERANCE: f64 = 0.75 / 65535.0;

fn parse(body: &str) -> Normal {
    let src = format!("plane {{ y, 0 normal {{ {body} }} }}");
    let out = lang::parse_str("t.pov", &src, &Default::default());
    let scene = out
        .scene
        .unwrap_or_else(|| panic!("{src}: {:?}", out.diagnostics));
    scene.objects[0].texture[0]
        .normal
        .clone()
        .expect("a normal")
}

/// What POV-Ray's pixel (i, j) of a w × h render shows.
fn expected(n: &Normal, light: Vec3, i: usize, j: usize, w: usize, h: usize) -> f64 {
    let x = 6.0 * ((i as f64 + 0.5) / w as f64 - 0.5);
    let z = 6.0 * (0.5 - (j as f64 + 0.5) / h as f64);
    let ctx = NoiseContext::new(2, 10);
    let p = Vec3::new(x, 0.0, z);
    let np = perturb(&n.pattern, p, Vec3::Y, n.amount, &n.modifiers, &ctx).expect("normal-only");
    np.normalize().dot(light.normalize()).max(0.0)
}

#[test]
fn normal_perturbations_match_povray_renders() {
    let mut lines = DATA.lines().filter(|l| !l.starts_with('#'));
    let (mut compared, mut worst, mut worst_at) = (0, 0.0f64, String::new());
    while let Some(head) = lines.next() {
        let f: Vec<usize> = head[2..]
            .split(' ')
            .map(|v| v.parse().expect("a count"))
            .collect();
        let (pattern, light, w, h) = (f[0], f[1], f[2], f[3]);
        let n = parse(NORMALS[pattern - 1]);
        for j in 0..h {
            let row = lines.next().expect("a pixel row");
            for (i, px) in row.split(' ').enumerate() {
                let pov = px.parse::<f64>().expect("a pixel") / 65535.0;
                let ours = expected(&n, LIGHTS[light - 1], i, j, w, h);
                compared += 1;
                let d = (ours - pov).abs();
                if d > worst || d.is_nan() {
                    (worst, worst_at) = (
                        d,
                        format!(
                            "{} light {light} pixel ({i}, {j}): ours {ours}, POV-Ray {pov}",
                            NORMALS[pattern - 1]
                        ),
                    );
                }
            }
        }
    }
    println!("normals: {compared} pixels, max |diff| {worst:e} at {worst_at}");
    assert!(compared >= 20_000);
    assert!(worst <= TOLERANCE, "differs by {worst} at {worst_at}");
}
