use lang::diag::{render_diagnostics, Style};
#[test]
#[ignore]
fn adhoc() {
    let dir = "/usr/share/povray-3.7/include";
    let opts = lang::ParseOptions {
        library_paths: vec![dir.into()],
        ..Default::default()
    };
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".inc"))
        .collect();
    names.sort();
    for n in names {
        let src = format!("#version 3.7;\n#include \"{n}\"\n");
        let e = lang::expand_str("main.pov", &src, &opts);
        let d: Vec<_> = e
            .diagnostics
            .iter()
            .filter(|d| d.severity == lang::diag::Severity::Error)
            .cloned()
            .collect();
        let w = e.diagnostics.len() - d.len();
        println!("== {n}: {} tokens, {w} warnings", e.tokens.len());
        if !d.is_empty() {
            println!("{}", render_diagnostics(&d, &e.sources, Style::PovRay));
        }
    }
}
#[test]
#[ignore]
fn adhoc_file() {
    let path = std::env::var("POVFILE").unwrap();
    let opts = lang::ParseOptions {
        library_paths: vec!["/usr/share/povray-3.7/include".into()],
        ..Default::default()
    };
    let e = lang::expand_file(std::path::Path::new(&path), &opts);
    print!("{}", e.debug_output);
    println!(
        "{}",
        render_diagnostics(&e.diagnostics, &e.sources, Style::PovRay)
    );
}
#[test]
#[ignore]
fn adhoc_scenes() {
    let root = std::env::var("SCENES").unwrap();
    let mut files = Vec::new();
    let mut stack = vec![std::path::PathBuf::from(root)];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p)
            } else if p.extension().is_some_and(|x| x == "pov") {
                files.push(p)
            }
        }
    }
    files.sort();
    for f in files {
        let opts = lang::ParseOptions {
            library_paths: vec![
                f.parent().unwrap().to_path_buf(),
                "/usr/share/povray-3.7/include".into(),
            ],
            image_width: 160,
            image_height: 120,
            parse_timeout: Some(std::time::Duration::from_secs(10)),
            ..Default::default()
        };
        let t = std::time::Instant::now();
        let out =
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| lang::parse_file(&f, &opts)));
        let ms = t.elapsed().as_millis();
        match out {
            Err(_) => println!("PANIC {}", f.display()),
            Ok(o) => {
                let errs: Vec<_> = o
                    .diagnostics
                    .iter()
                    .filter(|d| d.severity == lang::diag::Severity::Error)
                    .cloned()
                    .collect();
                for w in o
                    .diagnostics
                    .iter()
                    .filter(|d| d.severity == lang::diag::Severity::Warning)
                {
                    println!("WARN {}", w.message);
                }
                if errs.is_empty() {
                    println!("OK {ms}ms {}", f.display());
                } else {
                    println!(
                        "ERR {ms}ms {} :: {}",
                        f.display(),
                        render_diagnostics(&errs, &o.sources, Style::PovRay).replace('\n', " ")
                    );
                }
            }
        }
    }
}
#[test]
#[ignore]
fn adhoc_parse() {
    let path = std::env::var("POVFILE").unwrap();
    let opts = lang::ParseOptions {
        library_paths: vec![
            std::path::Path::new(&path).parent().unwrap().to_path_buf(),
            "/usr/share/povray-3.7/include".into(),
        ],
        ..Default::default()
    };
    let e = lang::parse_file(std::path::Path::new(&path), &opts);
    println!(
        "{}",
        render_diagnostics(&e.diagnostics, &e.sources, Style::PovRay)
    );
}
