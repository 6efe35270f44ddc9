//! `--accel`, `--stats-json` and `--progress`: choices that change how a render runs and
//! what it reports, never the image.

mod cli_support;
use cli_support::{Scratch, TINY_SCENE};

const SPHERES: &str = "#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
plane { y, -1 pigment { rgb 0.8 } }
#for (I, 0, 8)
  sphere { <mod(I, 3) * 2 - 2, 0, div(I, 3) * 2>, 0.8 pigment { rgb <1, I / 8, 0> }
           finish { reflection 0.3 } }
#end
";

/// The number after `"key": ` in `json`.
fn field(json: &str, key: &str) -> u64 {
    let pat = format!("\"{key}\": ");
    let at = json
        .find(&pat)
        .unwrap_or_else(|| panic!("no {key} in {json}"))
        + pat.len();
    let digits: String = json[at..]
        .chars()
        .take_while(char::is_ascii_digit)
        .collect();
    digits.parse().unwrap()
}

#[test]
fn every_accel_gives_the_same_image_and_rays() {
    let s = Scratch::new("accel");
    s.write("spheres.pov", SPHERES);
    let mut images = Vec::new();
    let mut jsons = Vec::new();
    for accel in ["none", "grid", "bvh"] {
        let out = format!("{accel}.png");
        let stats = format!("{accel}.json");
        let run = s.povrs(&[
            "spheres.pov",
            "+W32",
            "+H24",
            "-o",
            &out,
            "--accel",
            accel,
            "--stats-json",
            &stats,
        ]);
        assert_eq!(run.code, Some(0), "{run:?}");
        images.push(std::fs::read(s.path(&out)).unwrap());
        jsons.push(std::fs::read_to_string(s.path(&stats)).unwrap());
    }
    assert!(images.iter().all(|i| *i == images[0]), "images differ");
    for json in &jsons {
        assert!(json.starts_with('{') && json.ends_with("}\n"), "{json}");
        assert_eq!(field(json, "pixels"), 32 * 24, "{json}");
        assert_eq!(field(json, "primary"), 32 * 24, "{json}");
        for key in ["reflected", "shadow", "total"] {
            assert_eq!(field(json, key), field(&jsons[0], key), "{key}: {json}");
        }
        assert!(field(json, "hits") > 0, "{json}");
    }
    // Without a structure every sphere is tested for every ray.
    let sphere_tests = |j: &str| field(&j[j.find("\"Sphere\"").unwrap()..], "tests");
    assert!(
        sphere_tests(&jsons[0]) > sphere_tests(&jsons[2]),
        "{jsons:?}"
    );
    assert_eq!(
        s.files().len(),
        7,
        "no temporary files are left: {:?}",
        s.files()
    );
}

#[test]
fn bad_accel_and_unwritable_stats_fail_without_an_image() {
    let s = Scratch::new("stats-fail");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["tiny.pov", "+W8", "+H8", "--accel", "kdtree"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(run.stderr.contains("--accel must be"), "{}", run.stderr);
    let run = s.povrs(&["tiny.pov", "+W8", "+H8", "--stats-json", "missing/st.json"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(run.stderr.contains("missing/st.json"), "{}", run.stderr);
    assert_eq!(s.files(), ["tiny.pov"]);
}

#[test]
fn json_progress_counts_rows_or_blocks() {
    let s = Scratch::new("progress");
    s.write("tiny.pov", TINY_SCENE);
    // 40 rows, or with antialiasing 2x2 render blocks of 32 pixels.
    for (aa, total) in [(None, 40), (Some("+A"), 4)] {
        let mut args = vec!["tiny.pov", "+W40", "+H40", "--progress", "json"];
        args.extend(aa);
        let run = s.povrs(&args);
        assert_eq!(run.code, Some(0), "{run:?}");
        let lines: Vec<&str> = run.stderr.lines().collect();
        assert_eq!(lines.len(), total, "{aa:?}: {}", run.stderr);
        for (i, line) in lines.iter().enumerate() {
            let want = format!(
                "{{\"event\": \"progress\", \"done\": {}, \"total\": {total}}}",
                i + 1
            );
            assert_eq!(*line, want);
        }
    }
    // stderr is a pipe here, so the default shows no bar.
    let run = s.povrs(&["tiny.pov", "+W40", "+H20"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert!(run.stderr.is_empty(), "{}", run.stderr);
}

#[test]
fn a_terminal_gets_a_bar() {
    // `script` gives povrs a terminal for stderr; without it there is nothing to test.
    let Some(script) = which("script") else {
        eprintln!("no 'script' command; skipped");
        return;
    };
    let s = Scratch::new("progress-bar");
    s.write("tiny.pov", TINY_SCENE);
    let command = format!("{} tiny.pov +W40 +H40 -F", env!("CARGO_BIN_EXE_povrs"));
    let out = std::process::Command::new(script)
        .args(["-qec", &command, "/dev/null"])
        .current_dir(&s.dir)
        .output()
        .expect("run script");
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.starts_with("\r[#-"), "{text:?}");
    assert!(
        text.contains(&format!("\r[{}] 100%", "#".repeat(40))),
        "{text:?}"
    );
    let run = s.povrs(&["tiny.pov", "+W40", "+H40", "-F", "--progress", "none"]);
    assert!(run.stderr.is_empty(), "{}", run.stderr);
}

fn which(name: &str) -> Option<std::path::PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|dir| dir.join(name))
        .find(|p| p.is_file())
}
