//! Parses small scenes with `lang::parse_file` and renders them, checking pixel values
//! POV-Ray 3.7 produces for the same text.

use lang::ParseOptions;
use render::output::{OutputGamma, PngOptions};
use render::{render, RenderOptions};
use std::path::PathBuf;

fn scene_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("povrs-render-pov-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn render_text(name: &str, text: &str, w: u32, h: u32) -> (render::RenderResult, OutputGamma) {
    let out = lang::parse_file(&scene_file(name, text), &ParseOptions::default());
    let scene = out
        .scene
        .unwrap_or_else(|| panic!("parse failed: {:?}", out.diagnostics));
    let opts = RenderOptions {
        width: w,
        height: h,
        threads: 2,
        ..RenderOptions::default()
    };
    (render(&scene, &opts), OutputGamma::for_scene(&scene))
}

fn byte(v: f32, g: OutputGamma) -> u32 {
    render::output::gamma::quantise(g.encode(v as f64), 255)
}

#[test]
fn flat_grey_is_188_with_version_and_128_without() {
    let body = "camera { orthographic location <0,0,-10> right x*16 up y*8 direction z }
                plane { -z, 0 pigment { rgb 0.5 } finish { ambient 1 diffuse 0 } }";
    let (r, g) = render_text("g37.pov", &format!("#version 3.7;\n{body}"), 4, 2);
    assert_eq!(byte(r.image.get(0, 0).r, g), 188);
    let (r, g) = render_text("g36.pov", body, 4, 2);
    assert_eq!(byte(r.image.get(0, 0).r, g), 128);
}

#[test]
fn lit_sphere_on_a_plane_casts_a_shadow() {
    let text = "#version 3.7; global_settings { assumed_gamma 1 }
        camera { location <0, 2, -6> look_at <0, 0.8, 0> }
        light_source { <0, 10, 10> rgb 1 }
        plane { y, 0 pigment { checker rgb 1 rgb 1 } }
        sphere { <0, 1, 0>, 1 pigment { rgb <1,0,0> } finish { phong 1 } }";
    let (r, _) = render_text("lit.pov", text, 64, 48);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    // The light is behind the sphere, so its shadow falls towards the camera: somewhere
    // below the sphere in the centre column the plane shows only ambient 0.1.
    let darkest = (36..48)
        .map(|y| r.image.get(32, y).r)
        .fold(f32::MAX, f32::min);
    assert!((darkest - 0.1).abs() < 1e-6, "{darkest}");
    // The sphere in the middle of the image is red.
    let mid = r.image.get(32, 20);
    assert!(mid.r >= 0.1 && mid.g == 0.0, "{mid:?}");
    assert!(r.stats.shadow_rays > 0 && r.stats.primary_rays == 64 * 48);
}

#[test]
fn png_is_written_atomically_next_to_the_target() {
    let text = "#version 3.7; camera { location -z } sphere { 0, 0.5 pigment { rgb 1 } }";
    let (r, g) = render_text("png.pov", text, 8, 6);
    let path = scene_file("out.png", "");
    let png = PngOptions {
        gamma: g,
        bits: 16,
        alpha: true,
    };
    render::output::write_png(&r.image, &path, &png).unwrap();
    let dir = path.parent().unwrap();
    let leftovers: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty());
    assert!(std::fs::metadata(&path).unwrap().len() > 0);
}

#[test]
fn coincident_surfaces_show_the_object_declared_first() {
    // A grid of box pairs, each written red first and blue second, many enough for a
    // bounding tree; every pixel on a box top must be red, as POV-Ray draws it.
    let text = "camera { orthographic location <0, 10, 0> look_at 0 right x*8 up z*8 }
        #declare X = -3.5; #while (X < 4)
          #declare Z = -3.5; #while (Z < 4)
            box { <X - 0.4, -1, Z - 0.4>, <X + 0.4, 0, Z + 0.4>
                  pigment { rgb x } finish { ambient 1 diffuse 0 } }
            box { <X - 0.4, -1, Z - 0.4>, <X + 0.4, 0, Z + 0.4>
                  pigment { rgb z } finish { ambient 1 diffuse 0 } }
          #declare Z = Z + 1; #end
        #declare X = X + 1; #end";
    let (r, _) = render_text("coincident.pov", text, 64, 64);
    let blue = (0..64)
        .flat_map(|y| (0..64).map(move |x| (x, y)))
        .filter(|&(x, y)| r.image.get(x, y).b > 0.5)
        .count();
    let red = (0..64)
        .flat_map(|y| (0..64).map(move |x| (x, y)))
        .filter(|&(x, y)| r.image.get(x, y).r > 0.5)
        .count();
    assert_eq!(blue, 0);
    assert!(red > 64 * 64 / 2, "{red} red pixels");
}
