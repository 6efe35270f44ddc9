//! The `povrs` argument list: POV-Ray switches, INI options and INI files exactly as
//! `povray` takes them, the plain form (`scene.pov -o out.png -W 640 -H 480`, `--width`, …)
//! and the `check` subcommand.
//!
//! The plain short options are all spellings POV-Ray rejects (`-W` without a number is no
//! POV-Ray switch), so taking the next argument as their value changes no POV-Ray command.

use super::collect::Collector;
use super::ini::split_key;
use super::options::{MessageFormat, Opt, Progress, Settings, Value};
use crate::accel::AccelKind;
use std::path::PathBuf;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Render,
    /// `povrs check scene.pov`: parse only.
    Check,
    /// `povrs explain scene.pov --pixel X,Y`: print one pixel's ray tree.
    Explain,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    Run(Mode),
    Help,
    Version,
}

/// What the arguments asked for. Warnings are kept even when `command` is an error.
#[derive(Debug)]
pub struct Parsed {
    pub command: Result<Command, String>,
    pub settings: Settings,
    pub warnings: Vec<String>,
}

pub fn parse_args(args: &[String]) -> Parsed {
    let mut c = Collector::default();
    let command = walk(&mut c, args);
    Parsed {
        command,
        settings: c.settings,
        warnings: c.warnings,
    }
}

fn walk(c: &mut Collector, args: &[String]) -> Result<Command, String> {
    let (mode, mut rest) = match args.split_first() {
        Some((first, rest)) if first == "check" => (Mode::Check, rest),
        Some((first, rest)) if first == "explain" => (Mode::Explain, rest),
        _ => (Mode::Render, args),
    };
    while let Some((arg, tail)) = rest.split_first() {
        rest = tail;
        if arg == "--" {
            for name in rest {
                c.bare(name)?;
            }
            break;
        }
        if arg == "--help" || arg == "-?" || (arg == "-h" && !starts_with_number(rest)) {
            return Ok(Command::Help);
        }
        if arg == "--version" {
            return Ok(Command::Version);
        }
        if let Some((plain, inline)) = plain_option(arg) {
            let value = match inline {
                Some(v) => v,
                None => {
                    let (v, tail) = rest
                        .split_first()
                        .ok_or_else(|| format!("'{arg}' needs a value"))?;
                    rest = tail;
                    v.as_str()
                }
            };
            apply_plain(c, plain, arg, value)?;
        } else if let Some(long) = arg.strip_prefix("--") {
            c.warnings
                .push(format!("unknown option '--{long}'; ignored"));
        } else if let Some(sw) = arg.strip_prefix(['+', '-']).filter(|s| !s.is_empty()) {
            c.switch(arg.as_bytes()[0] as char, sw)?;
        } else if let Some((key, value)) = split_key(arg) {
            c.option(key, &[value])?;
        } else {
            c.bare(arg)?;
        }
    }
    Ok(Command::Run(mode))
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Plain {
    Set(Opt),
    MessageFormat,
    Accel,
    StatsJson,
    Progress,
    Pixel,
}

/// A plain-form option and its value when written `--name=value`.
fn plain_option(arg: &str) -> Option<(Plain, Option<&str>)> {
    if let Some(long) = arg.strip_prefix("--") {
        let (name, inline) = match long.split_once('=') {
            Some((n, v)) => (n, Some(v)),
            None => (long, None),
        };
        let plain = match name {
            "output" => Plain::Set(Opt::OutputFile),
            "width" => Plain::Set(Opt::Width),
            "height" => Plain::Set(Opt::Height),
            "threads" => Plain::Set(Opt::WorkThreads),
            "library-path" => Plain::Set(Opt::LibraryPath),
            "parse-timeout" => Plain::Set(Opt::ParseTimeout),
            "message-format" => Plain::MessageFormat,
            "accel" => Plain::Accel,
            "stats-json" => Plain::StatsJson,
            "progress" => Plain::Progress,
            "pixel" => Plain::Pixel,
            _ => return None,
        };
        return Some((plain, inline));
    }
    let opt = match arg {
        "-o" | "-O" => Opt::OutputFile,
        "-w" | "-W" => Opt::Width,
        "-h" | "-H" => Opt::Height,
        "-t" | "-T" => Opt::WorkThreads,
        "-L" => Opt::LibraryPath,
        _ => return None,
    };
    Some((Plain::Set(opt), None))
}

fn apply_plain(c: &mut Collector, plain: Plain, name: &str, value: &str) -> Result<(), String> {
    let s = &mut c.settings;
    match plain {
        Plain::Set(opt) => return c.apply(opt, name, Value::Text(value)),
        Plain::MessageFormat => {
            s.message_format = match value {
                "rustc" | "human" => MessageFormat::Rustc,
                "pov" | "povray" => MessageFormat::Pov,
                _ => return Err(one_of("--message-format", "'rustc' or 'pov'", value)),
            }
        }
        Plain::Accel => {
            s.accel = AccelKind::from_name(value)
                .ok_or_else(|| one_of("--accel", "'none', 'grid' or 'bvh'", value))?
        }
        Plain::StatsJson if value.is_empty() => return Err("--stats-json needs a file".into()),
        Plain::StatsJson => s.stats_json = Some(PathBuf::from(value)),
        Plain::Progress => {
            s.progress = match value {
                "auto" => Progress::Auto,
                "json" => Progress::Json,
                "none" => Progress::None,
                _ => return Err(one_of("--progress", "'auto', 'json' or 'none'", value)),
            }
        }
        Plain::Pixel => s.pixel = Some(parse_pixel(value)?),
    }
    Ok(())
}

fn one_of(option: &str, choices: &str, value: &str) -> String {
    format!("{option} must be {choices}, not '{value}'")
}

/// `X,Y`: two whole numbers.
fn parse_pixel(value: &str) -> Result<(u32, u32), String> {
    let coord = |t: &str| t.trim().parse::<u32>().ok();
    value
        .split_once(',')
        .and_then(|(x, y)| Some((coord(x)?, coord(y)?)))
        .ok_or_else(|| format!("--pixel expects X,Y (two whole numbers), not '{value}'"))
}

fn starts_with_number(rest: &[String]) -> bool {
    rest.first().is_some_and(|a| a.parse::<i64>().is_ok())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn parse(args: &[&str]) -> Parsed {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        parse_args(&args)
    }

    fn settings(args: &[&str]) -> Settings {
        let p = parse(args);
        assert_eq!(p.command, Ok(Command::Run(Mode::Render)), "{args:?}");
        p.settings
    }

    #[test]
    fn povray_form() {
        let s = settings(&[
            "+Iscene.pov",
            "+Oout",
            "+W640",
            "+H480",
            "+A0.3",
            "+WT2",
            "-D",
            "-V",
        ]);
        assert_eq!(s.input.as_deref(), Some("scene.pov"));
        assert_eq!(s.output.as_deref(), Some("out"));
        assert_eq!((s.width, s.height, s.threads), (640, 480, Some(2)));
        assert!(s.antialias);
        assert_eq!(s.aa_threshold, 0.3);
    }

    #[test]
    fn plain_form() {
        let s = settings(&[
            "scene.pov",
            "-o",
            "out.png",
            "-W",
            "640",
            "-H",
            "480",
            "-t",
            "3",
        ]);
        assert_eq!(s.input.as_deref(), Some("scene.pov"));
        assert_eq!(s.output.as_deref(), Some("out.png"));
        assert_eq!((s.width, s.height, s.threads), (640, 480, Some(3)));
        let s = settings(&[
            "--width",
            "20",
            "--height=10",
            "--output=a.png",
            "--threads",
            "1",
            "x.pov",
        ]);
        assert_eq!((s.width, s.height, s.threads), (20, 10, Some(1)));
        assert_eq!(s.output.as_deref(), Some("a.png"));
        assert_eq!(settings(&["-h", "48", "s.pov"]).height, 48);
        assert_eq!(
            settings(&["--parse-timeout=2.5", "s.pov"]).parse_timeout,
            Some(2.5)
        );
        assert!(parse(&["--parse-timeout", "0", "s.pov"]).command.is_err());
    }

    #[test]
    fn ini_options_and_declares_on_the_command_line() {
        let s = settings(&["Declare=Foo=2", "Width=99", "s.pov", "-L", "inc"]);
        assert_eq!(s.declares, vec![("Foo".to_string(), 2.0)]);
        assert_eq!(s.width, 99);
        assert_eq!(s.library_paths, vec![Path::new("inc")]);
    }

    #[test]
    fn check_help_version_and_message_format() {
        assert_eq!(
            parse(&["check", "s.pov"]).command,
            Ok(Command::Run(Mode::Check))
        );
        assert_eq!(parse(&["--help"]).command, Ok(Command::Help));
        assert_eq!(parse(&["-h"]).command, Ok(Command::Help));
        assert_eq!(parse(&["--version"]).command, Ok(Command::Version));
        let s = settings(&["--message-format", "pov", "s.pov"]);
        assert_eq!(s.message_format, MessageFormat::Pov);
        assert!(parse(&["--message-format=json"]).command.is_err());
    }

    #[test]
    fn missing_values_and_unknowns() {
        assert!(parse(&["s.pov", "-o"]).command.is_err());
        assert!(parse(&["-W", "wide"]).command.is_err());
        let p = parse(&["--frobnicate", "+Q2", "s.pov"]);
        assert!(p.command.is_ok());
        assert_eq!(p.warnings.len(), 2, "{:?}", p.warnings);
    }

    #[test]
    fn povrs_only_options() {
        let p = parse(&["explain", "s.pov", "--pixel", "3, 4", "--accel=grid"]);
        assert_eq!(p.command, Ok(Command::Run(Mode::Explain)));
        assert_eq!(p.settings.pixel, Some((3, 4)));
        assert_eq!(p.settings.accel, AccelKind::Grid);
        let s = settings(&["s.pov", "--stats-json", "st.json", "--progress", "json"]);
        assert_eq!(s.stats_json.as_deref(), Some(Path::new("st.json")));
        assert_eq!(s.progress, Progress::Json);
        for bad in [
            &["--pixel", "3"][..],
            &["--pixel=-1,2"],
            &["--accel", "kd"],
            &["--progress=bar"],
            &["--stats-json="],
        ] {
            assert!(parse(bad).command.is_err(), "{bad:?}");
        }
    }

    #[test]
    fn names_after_double_dash_are_scenes() {
        assert_eq!(
            settings(&["--", "-odd.pov"]).input.as_deref(),
            Some("-odd.pov")
        );
    }
}
