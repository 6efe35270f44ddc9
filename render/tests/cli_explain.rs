//! `povrs explain`: one pixel's ray tree on stdout, whose colour is the pixel a render
//! with the same switches writes.

mod cli_support;
use cli_support::{pixel, Scratch, TINY_SCENE};

const GLASS: &str = include_str!("data/explain_glass.pov");
const FOG: &str = include_str!("data/explain_fog.pov");
const SIZE: [&str; 2] = ["+W80", "+H60"];

/// The linear colour on the tree's first line, `pixel X,Y: colour rgb <r, g, b> ...`.
fn tree_colour(stdout: &str) -> [f64; 3] {
    let first = stdout.lines().next().unwrap_or("");
    let inner = first
        .split_once("rgb <")
        .and_then(|(_, rest)| rest.split_once('>'))
        .unwrap_or_else(|| panic!("no colour in '{first}'"))
        .0;
    let v: Vec<f64> = inner
        .split(',')
        .map(|c| c.trim().parse().unwrap())
        .collect();
    [v[0], v[1], v[2]]
}

#[test]
fn the_tree_of_a_prism_pixel_shows_every_kind_of_ray() {
    let s = Scratch::new("explain-tree");
    s.write("glass.pov", GLASS);
    let run = s.povrs(&["explain", "glass.pov", SIZE[0], SIZE[1], "--pixel", "17,27"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    let out = &run.stdout;
    assert!(out.starts_with("pixel 17,27: colour rgb <"), "{out}");
    for part in [
        "  camera ray from <",
        "reflected ray from",
        "refracted ray from",
        "entering: ior 1 -> 1.5",
        "leaving: ior 1.5 -> 1",
        "(shaded; total internal reflection)",
        "hit box at glass.pov:20:3",
        "hit plane at glass.pov:11:1",
    ] {
        assert!(out.contains(part), "no '{part}' in:\n{out}");
    }
    assert_eq!(s.files(), ["glass.pov"], "explain writes no image");
}

#[test]
fn the_tree_colour_is_the_rendered_pixel() {
    tree_matches_render(
        "explain-colour",
        GLASS,
        &[(17, 27), (30, 25), (60, 35), (2, 2)],
    );
}

#[test]
fn foggy_pixels_list_the_fog_and_match_the_render() {
    tree_matches_render("explain-fog", FOG, &[(40, 30), (44, 26), (10, 55), (3, 3)]);
    let s = Scratch::new("explain-fog-term");
    s.write("glass.pov", FOG);
    let run = s.povrs(&["explain", "glass.pov", SIZE[0], SIZE[1], "--pixel", "40,30"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    for part in [
        "+ fog (the terms above are seen through it",
        "+ background: ",
        "refracted ray from",
    ] {
        assert!(run.stdout.contains(part), "no '{part}' in:\n{}", run.stdout);
    }
}

/// Renders `scene` and checks that the tree of each pixel has the rendered colour.
fn tree_matches_render(name: &str, scene: &str, pixels: &[(u32, usize)]) {
    let s = Scratch::new(name);
    s.write("glass.pov", scene);
    // File_Gamma=1.0 with assumed_gamma 1 writes the linear colours the tree shows.
    let args = [
        SIZE[0],
        SIZE[1],
        "glass.pov",
        "File_Gamma=1.0",
        "+Oglass.png",
    ];
    let run = s.povrs(&args);
    assert_eq!(run.code, Some(0), "{run:?}");
    for &(x, y) in pixels {
        let at = format!("{x},{y}");
        let mut explain = vec!["explain", "--pixel", &at];
        explain.extend(args);
        let run = s.povrs(&explain);
        assert_eq!(run.code, Some(0), "{run:?}");
        let tree = tree_colour(&run.stdout);
        let png = pixel(&s.path("glass.png"), x as usize, y);
        for c in 0..3 {
            let rendered = f64::from(png[c]) / 255.0;
            assert!(
                (tree[c].clamp(0.0, 1.0) - rendered).abs() <= 1.0 / 255.0,
                "pixel {at} channel {c}: tree {tree:?}, image {png:?}"
            );
        }
    }
}

#[test]
fn explain_needs_a_pixel_inside_the_image() {
    let s = Scratch::new("explain-usage");
    s.write("tiny.pov", TINY_SCENE);
    for (args, message) in [
        (&["explain", "tiny.pov"][..], "needs --pixel X,Y"),
        (
            &["explain", "tiny.pov", "+W8", "+H8", "--pixel", "8,0"],
            "outside the 8x8 image",
        ),
        (
            &["explain", "tiny.pov", "--pixel", "one,two"],
            "--pixel expects X,Y",
        ),
    ] {
        let run = s.povrs(args);
        assert_eq!(run.code, Some(1), "{args:?}: {run:?}");
        assert!(run.stderr.contains(message), "{args:?}: {}", run.stderr);
        assert!(run.stdout.is_empty(), "{args:?}: {}", run.stdout);
    }
    let run = s.povrs(&["explain", "tiny.pov", "+W8", "+H8", "--pixel", "7,7"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert!(run.stderr.is_empty(), "{}", run.stderr);
    let run = s.povrs(&["explain", "tiny.pov", "+W8", "+H8", "+A", "--pixel", "7,7"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert!(
        run.stderr.contains("warning: explain traces only"),
        "{}",
        run.stderr
    );
    assert_eq!(s.files(), ["tiny.pov"]);
}
