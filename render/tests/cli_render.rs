//! Valid scenes through `povrs`: every way of naming the scene, the output and the size
//! ends in a PNG of the requested size (or none with `-F`).

mod cli_support;
use cli_support::{pixel, png_header, Scratch, TINY_SCENE};

#[test]
fn povray_switches_render_the_requested_size() {
    let s = Scratch::new("switches");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["+Itiny.pov", "+Oout.png", "+W32", "+H24", "-D", "-V"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(png_header(&s.path("out.png")), (32, 24, 8, 2));
    assert_eq!(s.files(), ["out.png", "tiny.pov"]);
    assert!(run.stdout.is_empty(), "stdout stays empty: {}", run.stdout);
}

#[test]
fn default_output_name_and_extensions() {
    let s = Scratch::new("defaults");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["+Itiny", "+W8", "+H6"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(png_header(&s.path("tiny.png")).0, 8);
    let run = s.povrs(&["tiny.pov", "+Onamed", "+W8", "+H6"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(png_header(&s.path("named.png")).1, 6);
}

#[test]
fn plain_form_renders() {
    let s = Scratch::new("plain");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["tiny.pov", "-o", "p.png", "-W", "20", "-H", "10", "-t", "2"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(png_header(&s.path("p.png")), (20, 10, 8, 2));
    let run = s.povrs(&[
        "--width=12",
        "--height",
        "9",
        "--output",
        "q.png",
        "tiny.pov",
    ]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(png_header(&s.path("q.png")).0, 12);
}

#[test]
fn ini_file_settings_render() {
    let s = Scratch::new("ini");
    s.write("tiny.pov", TINY_SCENE);
    s.write(
        "render.ini",
        "; test settings\nInput_File_Name=tiny.pov\nOutput_File_Name=fromini\nWidth=16\n\
         Height=12\nAntialias=on\nAntialias_Threshold=0.3\n[Big]\nWidth=4000\n",
    );
    let run = s.povrs(&["render.ini"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(png_header(&s.path("fromini.png")), (16, 12, 8, 2));
}

#[test]
fn output_format_switches() {
    let s = Scratch::new("formats");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["tiny.pov", "+W8", "+H8", "+FN16", "+UA", "+Odeep"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(png_header(&s.path("deep.png")), (8, 8, 16, 6));
    let run = s.povrs(&["tiny.pov", "+W8", "+H8", "-F"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(s.files(), ["deep.png", "tiny.pov"], "-F writes no file");
}

#[test]
fn unknown_switches_warn_but_render() {
    let s = Scratch::new("unknown");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["tiny.pov", "+W8", "+H8", "+Zzz", "Declare=Unused=1"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert!(
        run.stderr.contains("warning: unknown switch '+Zzz'"),
        "{}",
        run.stderr
    );
    assert_eq!(png_header(&s.path("tiny.png")).0, 8);
}

#[test]
fn verbose_prints_statistics() {
    let s = Scratch::new("verbose");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["tiny.pov", "+W8", "+H8", "+V", "+WT1"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert!(run.stderr.contains("Rendered 8x8"), "{}", run.stderr);
    assert!(run.stderr.contains("Primary rays"), "{}", run.stderr);
}

#[test]
fn file_gamma_chooses_the_output_curve() {
    // A mid-grey background everywhere: sRGB by default, a power law with File_Gamma
    // (values checked against POV-Ray 3.7, semantics brief §3.1).
    let s = Scratch::new("gamma");
    s.write(
        "grey.pov",
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n\
         camera { location <0, 0, -4> look_at <0, 0, 0> }\nbackground { rgb 0.5 }\n",
    );
    for (extra, byte) in [
        (None, 188),
        (Some("File_Gamma=1.0"), 128),
        (Some("File_Gamma=2.2"), 186),
    ] {
        let mut args = vec!["grey.pov", "+W4", "+H4", "+Ogrey.png"];
        args.extend(extra);
        let run = s.povrs(&args);
        assert_eq!(run.code, Some(0), "{run:?}");
        assert_eq!(pixel(&s.path("grey.png"), 0, 0), [byte; 3], "{extra:?}");
    }
}

#[test]
fn include_path_defaults_and_switches() {
    // The scene's own folder is searched without +L, POVRAY_INCLUDE next, +L replaces both.
    let s = Scratch::new("libpath");
    std::fs::create_dir_all(s.path("scenes")).unwrap();
    std::fs::create_dir_all(s.path("shared")).unwrap();
    s.write("scenes/local.inc", "#declare Local = 1;\n");
    s.write("shared/shared.inc", "#declare Shared = 1;\n");
    let body = TINY_SCENE.replace("#version 3.7;", "#version 3.7;\n#include \"local.inc\"");
    s.write("scenes/a.pov", &body);
    let run = s.povrs(&["check", "scenes/a.pov"]);
    assert_eq!(run.code, Some(0), "scene folder is searched: {run:?}");
    let body = TINY_SCENE.replace("#version 3.7;", "#version 3.7;\n#include \"shared.inc\"");
    s.write("scenes/b.pov", &body);
    assert_eq!(s.povrs(&["check", "scenes/b.pov"]).code, Some(1));
    let shared = s.path("shared");
    let run = s.povrs_with_include(&["check", "scenes/b.pov"], Some(&shared));
    assert_eq!(run.code, Some(0), "POVRAY_INCLUDE is searched: {run:?}");
    let run = s.povrs(&["check", "+Lshared", "scenes/b.pov"]);
    assert_eq!(run.code, Some(0), "+L is searched: {run:?}");
}

#[test]
fn command_line_values_reach_the_scene() {
    // Each check fails the parse with its own message if the value did not arrive.
    let s = Scratch::new("values");
    s.write(
        "values.pov",
        "#if (Size != 2) #error \"Declare\" #end\n\
         #if (clock != 0.25 | !clock_on) #error \"clock\" #end\n\
         #if (image_width != 8 | image_height != 6) #error \"size\" #end\n\
         #if (version != 3.5) #error \"version\" #end\n\
         sphere { 0, 1 }\n",
    );
    let run = s.povrs(&[
        "check",
        "values.pov",
        "Declare=Size=2",
        "+K0.25",
        "+W8",
        "+H6",
        "+MV3.5",
    ]);
    assert_eq!(run.code, Some(0), "{run:?}");
    s.write(
        "v.ini",
        "Declare=Size=2\nClock=0.25\nWidth=8\nHeight=6\nVersion=3.5\n",
    );
    let run = s.povrs(&["check", "v.ini", "values.pov"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    let run = s.povrs(&["check", "values.pov", "+K0.25", "+W8", "+H6", "+MV3.5"]);
    assert_eq!(
        run.code,
        Some(1),
        "the test scene must notice a missing value: {run:?}"
    );
    assert!(run.stderr.contains("Declare"), "{}", run.stderr);
}

#[test]
fn partial_render_rows() {
    // +SR0.5: only the lower half is traced; the rest stays black.
    let s = Scratch::new("partial");
    s.write(
        "white.pov",
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n\
         camera { location <0, 0, -4> look_at <0, 0, 0> }\nbackground { rgb 1 }\n",
    );
    let run = s.povrs(&["white.pov", "+W8", "+H8", "+SR0.5"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(
        png_header(&s.path("white.png")).1,
        8,
        "the image keeps its full size"
    );
    assert_eq!(pixel(&s.path("white.png"), 0, 3), [0; 3]);
    assert_eq!(pixel(&s.path("white.png"), 0, 4), [255; 3]);
    // Like POV-Ray: a start after the end renders nothing, a bound outside is an error.
    let run = s.povrs(&["white.pov", "+W8", "+H8", "+SR6", "+ER2"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert_eq!(pixel(&s.path("white.png"), 0, 7), [0; 3]);
    let run = s.povrs(&["white.pov", "+W8", "+H8", "+ER9"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(run.stderr.contains("invalid end row"), "{}", run.stderr);
}

#[test]
fn unwritable_output_is_an_error() {
    let s = Scratch::new("unwritable");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["tiny.pov", "+W8", "+H8", "+Ono/such/dir/out.png"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(
        run.stderr.contains("cannot write 'no/such/dir/out.png'"),
        "{}",
        run.stderr
    );
    assert_eq!(s.files(), ["tiny.pov"]);
}

#[test]
fn object_queries_work_at_parse_time() {
    // The command line installs the renderer's geometry for min_extent and inside.
    let s = Scratch::new("queries");
    s.write(
        "q.pov",
        "#version 3.7;\n#declare S = sphere { <1, 2, 3>, 1 }\n\
         #declare Lo = min_extent(S);\n\
         #if (Lo.x != 0 | Lo.y != 1 | Lo.z != 2) #error \"min_extent\" #end\n\
         #if (!inside(S, <1, 2, 3>)) #error \"inside\" #end\n\
         sphere { 0, 1 }\n",
    );
    let run = s.povrs(&["check", "q.pov"]);
    assert_eq!(run.code, Some(0), "{run:?}");
}
