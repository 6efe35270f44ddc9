#[test]
#[ignore]
fn adhoc() {
    let path = std::env::var("POV").unwrap();
    let out = lang::parse_file(std::path::Path::new(&path), &Default::default());
    for d in &out.diagnostics {
        println!("{:?}: {}", d.severity, d.message);
    }
    if std::env::var("NOPRINT").is_err() { println!("{:#?}", out.scene); }
    println!("objects: {}", out.scene.map_or(0, |s| s.objects.len()));
}

#[test]
#[ignore]
fn corpus() {
    let list = std::fs::read_to_string("/tmp/h2pov/list.txt").unwrap();
    let opts = lang::ParseOptions {
        library_paths: vec!["/usr/share/povray-3.7/include".into()],
        parse_timeout: Some(std::time::Duration::from_secs(10)),
        ..Default::default()
    };
    for path in list.lines() {
        let dir = std::path::Path::new(path).parent().unwrap();
        let mut o = opts.clone();
        o.library_paths.insert(0, dir.into());
        let out = lang::parse_file(std::path::Path::new(path), &o);
        let status = if out.scene.is_some() { "OK" } else { "ERR" };
        let last = out
            .diagnostics
            .iter()
            .rev()
            .find(|d| d.severity == lang::diag::Severity::Error);
        let msg = last
            .map(|d| {
                let (f, l, _) = d.span.map_or(("", 0, 0), |s| out.sources.locate(s));
                format!("{f}:{l}: {}", d.message)
            })
            .unwrap_or_default();
        let nobj = out.scene.as_ref().map_or(0, |s| s.objects.len());
        println!("{status}\t{path}\t{nobj}\t{msg}");
        for d in out
            .diagnostics
            .iter()
            .filter(|d| d.severity == lang::diag::Severity::Warning)
        {
            println!("W\t{}", d.message);
        }
    }
}

#[test]
#[ignore]
fn fuzz() {
    let list = std::fs::read_to_string("/tmp/h2pov/list.txt").unwrap();
    let opts = lang::ParseOptions {
        library_paths: vec!["/usr/share/povray-3.7/include".into()],
        parse_timeout: Some(std::time::Duration::from_secs(2)),
        ..Default::default()
    };
    let mut seed: u64 = 12345;
    let mut rnd = move |n: usize| {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 33) as usize) % n.max(1)
    };
    let mut count = 0;
    for path in list.lines().step_by(3) {
        let Ok(text) = std::fs::read_to_string(path) else { continue };
        for _ in 0..8 {
            let mut t: Vec<char> = text.chars().collect();
            for _ in 0..3 {
                let i = rnd(t.len());
                match rnd(3) {
                    0 => { t.truncate(i); }
                    1 => { let j = (i + rnd(40)).min(t.len()); t.drain(i..j); }
                    _ => { let c = ['{', '}', '<', '>', ',', '0', 'x', ' ']; t.insert(i, c[rnd(8)]); }
                }
            }
            let src: String = t.into_iter().collect();
            let _ = lang::parse_str("fuzz.pov", &src, &opts);
            count += 1;
        }
    }
    println!("fuzzed {count}");
}
