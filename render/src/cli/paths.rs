//! Where files come from and go: the scene file (`.pov` added when there is no extension,
//! searched in the library path too), the output path (POV-Ray's default name in the
//! current directory, `.png` added when missing) and the include search path when none
//! was given.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};

/// The POV-Ray 3.7 include files on this machine (Debian's `povray-includes`).
pub const SYSTEM_INCLUDE: &str = "/usr/share/povray-3.7/include";

/// The scene file for `raw` (`scene` → `scene.pov` unless only `scene` exists), looked up
/// like POV-Ray: in the current directory, then, for a relative name, in each of `library`.
/// `Err` holds the name that was expected in the current directory.
pub fn locate_scene(raw: &str, library: &[PathBuf]) -> Result<PathBuf, PathBuf> {
    let given = PathBuf::from(raw);
    let candidates = match given.extension() {
        Some(_) => vec![given],
        None => vec![PathBuf::from(format!("{raw}.pov")), given],
    };
    search(&candidates, library).ok_or_else(|| candidates[0].clone())
}

/// The first of `candidates` that is a file in the current directory, else (relative ones)
/// in the first of `library` that has one. POV-Ray finds scenes and INI files this way.
pub fn search(candidates: &[PathBuf], library: &[PathBuf]) -> Option<PathBuf> {
    let in_library = library.iter().flat_map(|dir| {
        candidates
            .iter()
            .filter(|c| c.is_relative())
            .map(move |c| dir.join(c))
    });
    candidates
        .iter()
        .cloned()
        .chain(in_library)
        .find(|p| p.is_file())
}

/// The image file for `scene` given `+O`/`Output_File_Name` (`raw`); never the scene
/// itself.
pub fn output_path(raw: Option<&str>, scene: &Path) -> Result<PathBuf, String> {
    let default_name = || {
        let stem = scene
            .file_stem()
            .map_or("povrs".into(), |s| s.to_string_lossy());
        PathBuf::from(format!("{stem}.png"))
    };
    let path = match raw {
        None => default_name(),
        Some("-") => {
            return Err(
                "writing the image to standard output (+O-) is not supported; give a file name"
                    .into(),
            )
        }
        Some(r) if r.ends_with('/') || Path::new(r).is_dir() => Path::new(r).join(default_name()),
        Some(r) if Path::new(r).extension().is_none() => PathBuf::from(format!("{r}.png")),
        Some(r) => PathBuf::from(r),
    };
    if same_file(&path, scene) {
        return Err(format!(
            "the image would overwrite the scene file '{}'",
            scene.display()
        ));
    }
    Ok(path)
}

fn same_file(a: &Path, b: &Path) -> bool {
    matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y)
}

/// The include search path: the `+L` paths when any were given, else the scene's folder,
/// then `POVRAY_INCLUDE` (`env`, a `:`-separated list), then `system` if it exists.
pub fn library_paths(
    explicit: &[PathBuf],
    scene: &Path,
    env: Option<&OsStr>,
    system: &Path,
) -> Vec<PathBuf> {
    if !explicit.is_empty() {
        return explicit.to_vec();
    }
    let scene_dir = match scene.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let mut paths = vec![scene_dir];
    paths.extend(
        env.into_iter()
            .flat_map(std::env::split_paths)
            .filter(|p| !p.as_os_str().is_empty()),
    );
    if system.is_dir() {
        paths.push(system.to_path_buf());
    }
    paths
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scenes_get_pov_extension_and_are_searched_in_the_library() {
        let dir = std::env::temp_dir().join(format!("povrs-scene-lib-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("in_lib.pov"), "").unwrap();
        std::fs::write(dir.join("bare"), "").unwrap();
        let lib = [PathBuf::from("/no/such/dir"), dir.clone()];
        assert_eq!(locate_scene("in_lib", &lib), Ok(dir.join("in_lib.pov")));
        assert_eq!(locate_scene("bare", &lib), Ok(dir.join("bare")));
        let absolute = dir.join("in_lib").display().to_string();
        assert_eq!(locate_scene(&absolute, &[]), Ok(dir.join("in_lib.pov")));
        assert_eq!(
            locate_scene("missing", &lib),
            Err(PathBuf::from("missing.pov"))
        );
        assert_eq!(locate_scene("a.inc", &[]), Err(PathBuf::from("a.inc")));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn output_defaults_to_scene_name_in_current_directory() {
        let scene = Path::new("/some/dir/my.scene.pov");
        assert_eq!(output_path(None, scene).unwrap(), Path::new("my.scene.png"));
        assert_eq!(
            output_path(Some("out"), scene).unwrap(),
            Path::new("out.png")
        );
        assert_eq!(
            output_path(Some("out.png"), scene).unwrap(),
            Path::new("out.png")
        );
        assert_eq!(
            output_path(Some("imgs/"), scene).unwrap(),
            Path::new("imgs/my.scene.png")
        );
        let tmp = std::env::temp_dir();
        assert_eq!(
            output_path(tmp.to_str(), scene).unwrap(),
            tmp.join("my.scene.png")
        );
        assert!(output_path(Some("-"), scene)
            .unwrap_err()
            .contains("standard output"));
    }

    #[test]
    fn output_never_overwrites_the_scene() {
        let scene = std::env::temp_dir().join(format!("povrs-paths-{}.pov", std::process::id()));
        std::fs::write(&scene, "").unwrap();
        let result = output_path(scene.to_str(), &scene);
        std::fs::remove_file(&scene).unwrap();
        assert!(result.unwrap_err().contains("overwrite"));
    }

    #[test]
    fn library_defaults() {
        let scene = Path::new("scenes/a.pov");
        let explicit = [PathBuf::from("/x")];
        assert_eq!(
            library_paths(&explicit, scene, None, Path::new("/")),
            explicit.to_vec()
        );
        let env = OsStr::new("/e1:/e2");
        let paths = library_paths(&[], scene, Some(env), Path::new("/"));
        let expect: Vec<PathBuf> = ["scenes", "/e1", "/e2", "/"]
            .iter()
            .map(PathBuf::from)
            .collect();
        assert_eq!(paths, expect);
        let paths = library_paths(&[], Path::new("a.pov"), None, Path::new("/no/such/dir"));
        assert_eq!(paths, vec![PathBuf::from(".")]);
    }
}
