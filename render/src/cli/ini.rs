//! INI files, read the way POV-Ray reads them: `Key=Value` options (one per line, values
//! optionally quoted, several separated by commas), command-line switches (several per
//! line), bare names, `;` and `#` comments. Options under a `[section]` header are skipped
//! unless that section was asked for with `file.ini[section]`.

use super::collect::Collector;
use super::options::Opt;
use super::paths;
use super::table::ini_key;
use std::path::PathBuf;

/// `file.ini[Section]` → (`file.ini`, `Some("Section")`).
pub fn split_section(spec: &str) -> (&str, Option<&str>) {
    match spec.find('[') {
        Some(i) if spec.ends_with(']') => (&spec[..i], Some(&spec[i + 1..spec.len() - 1])),
        _ => (spec, None),
    }
}

/// INI files nested deeper than this are refused.
const MAX_DEPTH: usize = 16;

/// Finds, reads and applies an INI file.
pub fn read(c: &mut Collector, spec: &str) -> Result<(), String> {
    let (name, section) = split_section(spec);
    // The name as given, then with `.ini` added.
    let candidates = [PathBuf::from(name), PathBuf::from(format!("{name}.ini"))];
    let path = paths::search(&candidates, &c.settings.library_paths)
        .ok_or_else(|| format!("cannot open INI file '{name}'"))?;
    let text = std::fs::read(&path)
        .map_err(|e| format!("cannot read INI file '{}': {e}", path.display()))?;
    let identity = path.canonicalize().unwrap_or_else(|_| path.clone());
    if c.ini_stack.contains(&identity) {
        return Err(format!("INI file '{}' includes itself", path.display()));
    }
    if c.ini_stack.len() >= MAX_DEPTH {
        return Err(format!("INI files nested more than {MAX_DEPTH} deep"));
    }
    c.ini_stack.push(identity);
    let result = read_text(
        c,
        &String::from_utf8_lossy(&text),
        &path.display().to_string(),
        section,
    );
    c.ini_stack.pop();
    result
}

/// Applies the text of an INI file; `file` names it in messages.
pub fn read_text(
    c: &mut Collector,
    text: &str,
    file: &str,
    section: Option<&str>,
) -> Result<(), String> {
    let mut active = true;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if let Some(rest) = line.strip_prefix('[') {
            let name = rest.split(']').next().unwrap_or("").trim();
            active = section.is_some_and(|s| s.eq_ignore_ascii_case(name));
            continue;
        }
        if !active {
            continue;
        }
        let first_new_warning = c.warnings.len();
        let result = read_line(c, line);
        for w in &mut c.warnings[first_new_warning..] {
            *w = format!("{file}:{}: {w}", n + 1);
        }
        result.map_err(|e| format!("{file}:{}: {e}", n + 1))?;
    }
    Ok(())
}

fn read_line(c: &mut Collector, line: &str) -> Result<(), String> {
    let mut rest = line;
    loop {
        rest = rest.trim_start();
        let Some(first) = rest.chars().next() else {
            return Ok(());
        };
        match first {
            ';' | '#' => return Ok(()),
            '+' | '-' => {
                let (word, tail) = take_word(&rest[1..]);
                c.switch(first, &word)?;
                rest = tail;
            }
            _ => {
                if let Some((key, value)) = split_key(rest) {
                    if ini_key(key) == Some(Opt::ShellCommand) {
                        return c.option(key, &[value.trim()]);
                    }
                    // One option per line; whatever follows its values is ignored.
                    let values = value_list(key, value)?;
                    let values: Vec<&str> = values.iter().map(String::as_str).collect();
                    return c.option(key, &values);
                }
                let (word, tail) = take_word(rest);
                c.bare(&word)?;
                rest = tail;
            }
        }
    }
}

/// `Key = rest` when `s` starts with an option key followed by `=`.
pub fn split_key(s: &str) -> Option<(&str, &str)> {
    let end = s
        .find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_'))
        .unwrap_or(s.len());
    let (key, tail) = s.split_at(end);
    let value = tail.trim_start().strip_prefix('=')?;
    (!key.is_empty()).then_some((key, value))
}

/// Values after `Key=`: each quoted or up to whitespace or a comma.
fn value_list(key: &str, mut rest: &str) -> Result<Vec<String>, String> {
    let mut values = Vec::new();
    loop {
        rest = rest.trim_start();
        let (value, tail) = match rest.chars().next() {
            Some(q @ ('"' | '\'')) => {
                let body = &rest[1..];
                let end = body
                    .find(q)
                    .ok_or_else(|| format!("unterminated quote in '{key}'"))?;
                (body[..end].to_string(), &body[end + 1..])
            }
            _ => {
                let end = rest
                    .find(|ch: char| ch.is_whitespace() || ch == ',')
                    .unwrap_or(rest.len());
                (rest[..end].to_string(), &rest[end..])
            }
        };
        values.push(value);
        rest = tail.trim_start();
        match rest.strip_prefix(',') {
            Some(more) => rest = more,
            None => return Ok(values),
        }
    }
}

/// A whitespace-delimited word; quotes inside it group spaces and are removed.
fn take_word(s: &str) -> (String, &str) {
    let mut word = String::new();
    let mut quote = None;
    for (i, ch) in s.char_indices() {
        match quote {
            Some(q) if ch == q => quote = None,
            Some(_) => word.push(ch),
            None if ch == '"' || ch == '\'' => quote = Some(ch),
            None if ch.is_whitespace() => return (word, &s[i..]),
            None => word.push(ch),
        }
    }
    (word, "")
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn read_str(text: &str, section: Option<&str>) -> Result<Collector, String> {
        let mut c = Collector::default();
        read_text(&mut c, text, "t.ini", section).map(|()| c)
    }

    #[test]
    fn options_comments_and_booleans() {
        let c = read_str(
            "; a comment\n# another\nInput_File_Name=scene.pov\nOutput_File_Name = \"out dir/x.png\"\n\
             Width=320 ; trailing comment\nheight=240\nAntialias=On\nAntialias_Threshold=0.1\n\
             Antialias_Depth=2\nOutput_Alpha=yes\nVerbose=false\nDisplay=Off\nWork_Threads=3\n",
            None,
        )
        .unwrap();
        let s = &c.settings;
        assert_eq!(s.input.as_deref(), Some("scene.pov"));
        assert_eq!(s.output.as_deref(), Some("out dir/x.png"));
        assert_eq!((s.width, s.height), (320, 240));
        assert!(s.antialias && s.output_alpha && !s.verbose);
        assert_eq!((s.aa_threshold, s.aa_depth, s.threads), (0.1, 2, Some(3)));
        assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    }

    #[test]
    fn library_paths_and_declares_accumulate() {
        let c = read_str(
            "Library_Path=/a\nLibrary_Path=\"/b c\", /d\nDeclare=Foo=1.5\nDeclare=Bar=-2\n",
            None,
        )
        .unwrap();
        let paths: Vec<&Path> = c
            .settings
            .library_paths
            .iter()
            .map(PathBuf::as_path)
            .collect();
        assert_eq!(paths, [Path::new("/a"), Path::new("/b c"), Path::new("/d")]);
        assert_eq!(
            c.settings.declares,
            vec![("Foo".into(), 1.5), ("Bar".into(), -2.0)]
        );
    }

    #[test]
    fn switches_on_ini_lines() {
        let c = read_str("+W64 +H48 -A ; comment\n+L\"/x y\"\n", None).unwrap();
        assert_eq!((c.settings.width, c.settings.height), (64, 48));
        assert_eq!(c.settings.library_paths, vec![PathBuf::from("/x y")]);
    }

    #[test]
    fn sections_are_skipped_unless_asked_for() {
        let text = "Width=10\n[Big]\nWidth=1000\n[Small]\nWidth=20\n";
        assert_eq!(read_str(text, None).unwrap().settings.width, 10);
        assert_eq!(read_str(text, Some("big")).unwrap().settings.width, 1000);
        assert_eq!(read_str(text, Some("Small")).unwrap().settings.width, 20);
    }

    #[test]
    fn errors_and_warnings_carry_file_and_line() {
        let err = read_str("Width=64\nHeight=tall\n", None).unwrap_err();
        assert!(err.starts_with("t.ini:2: "), "{err}");
        let c = read_str("\nNo_Such_Key=1\n", None).unwrap();
        assert_eq!(
            c.warnings,
            vec!["t.ini:2: unknown option 'No_Such_Key'; ignored"]
        );
        assert!(read_str("Width=\n", None)
            .unwrap_err()
            .contains("has no value"));
        read_str("All_File=\n", None).expect("empty values are fine where they mean nothing");
        let c = read_str("Output_File_Name=x\nOutput_File_Name=\n", None).unwrap();
        assert_eq!(c.settings.output, None, "an empty name means the default");
        assert!(read_str("Input_File_Name=\"open\n", None).is_err());
    }

    #[test]
    fn shell_commands_take_the_raw_line_and_are_not_run() {
        let c = read_str(
            "Pre_Frame_Command=\nPre_Scene_Command=exists %s.flc ;; skip\n",
            None,
        )
        .unwrap();
        assert_eq!(c.warnings.len(), 1, "{:?}", c.warnings);
        assert!(c.warnings[0].contains("t.ini:2: "), "{:?}", c.warnings);
    }

    #[test]
    fn section_specs_split() {
        assert_eq!(split_section("a.ini[Low]"), ("a.ini", Some("Low")));
        assert_eq!(split_section("a.ini"), ("a.ini", None));
    }

    #[test]
    fn ini_files_are_found_with_or_without_extension() {
        let dir = std::env::temp_dir().join(format!("povrs-ini-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("low.ini"), "Width=33\nInclude_Ini=more.ini\n").unwrap();
        std::fs::write(dir.join("more.ini"), "Height=44\n").unwrap();
        let mut c = Collector::default();
        c.settings.library_paths.push(dir.clone());
        c.read_ini("low").unwrap();
        assert_eq!((c.settings.width, c.settings.height), (33, 44));
        std::fs::write(dir.join("loop.ini"), "Include_Ini=loop.ini\n").unwrap();
        let err = c.read_ini("loop.ini").unwrap_err();
        assert!(err.contains("includes itself"), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
