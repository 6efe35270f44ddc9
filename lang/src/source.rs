//! Source files and locations: every token and diagnostic points back into a `SourceMap`.

use std::path::PathBuf;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FileId(pub u32);

/// The text of a scene or include file: its bytes when they are UTF-8 (nearly every file:
/// a copy of a million-triangle mesh would cost a tenth of its parse), else with each bad
/// sequence replaced.
pub fn decode(bytes: Vec<u8>) -> String {
    String::from_utf8(bytes).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
}

/// A byte range in one file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

#[derive(Debug)]
pub struct SourceFile {
    /// The name as it was opened (what POV-Ray prints in `File '…' line N`).
    pub name: String,
    pub path: PathBuf,
    pub text: String,
    line_starts: Vec<u32>,
    /// Whether `text` was freed by [`SourceMap::unload_large`].
    unloaded: bool,
}

impl SourceFile {
    pub fn new(name: String, path: PathBuf, text: String) -> SourceFile {
        let mut line_starts = vec![0];
        // `match_indices` of one ASCII character searches with memchr.
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i as u32 + 1));
        SourceFile {
            name,
            path,
            text,
            line_starts,
            unloaded: false,
        }
    }

    /// 1-based line and column (column counted in characters) of a byte offset.
    pub fn line_col(&self, offset: u32) -> (u32, u32) {
        let line = self.line_starts.partition_point(|&s| s <= offset) - 1;
        let start = self.line_starts[line] as usize;
        // Without the text (unloaded), the column counts bytes.
        let end = match self.unloaded {
            true => offset as usize,
            false => (offset as usize).min(self.text.len()),
        };
        let col = self
            .text
            .get(start..end)
            .map_or(end.saturating_sub(start), |s| s.chars().count());
        (line as u32 + 1, col as u32 + 1)
    }

    /// The text of a 1-based line, without its line break.
    pub fn line_text(&self, line: u32) -> &str {
        let i = (line as usize)
            .saturating_sub(1)
            .min(self.line_starts.len() - 1);
        let start = self.line_starts[i] as usize;
        let end = self
            .line_starts
            .get(i + 1)
            .map_or(self.text.len(), |&e| e as usize);
        self.text
            .get(start..end)
            .unwrap_or("")
            .trim_end_matches(['\n', '\r'])
    }
}

/// All files read while parsing one scene, indexed by `FileId`.
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn add(&mut self, file: SourceFile) -> FileId {
        self.files.push(file);
        FileId(self.files.len() as u32 - 1)
    }
    pub fn get(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }
    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }
    /// Frees the text of files longer than `limit` bytes (a generated million-triangle
    /// mesh is 34 MB) while their line table stays, so a render does not hold the scene
    /// text next to the geometry built from it. [`SourceMap::reload`] reads it again.
    pub fn unload_large(&mut self, limit: usize) {
        for f in self.files.iter_mut().filter(|f| f.text.len() > limit) {
            f.text = String::new();
            f.unloaded = true;
        }
    }

    /// Reads back from disk what [`SourceMap::unload_large`] freed, for messages that
    /// quote the source. A file that cannot be read stays empty: its messages keep
    /// their line numbers and lose the quoted line.
    pub fn reload(&mut self) {
        for f in self.files.iter_mut().filter(|f| f.unloaded) {
            if let Ok(text) = std::fs::read_to_string(&f.path) {
                f.text = text;
                f.unloaded = false;
            }
        }
    }

    /// `(file name, line, column)` of a span's start.
    pub fn locate(&self, span: Span) -> (&str, u32, u32) {
        let f = self.get(span.file);
        let (l, c) = f.line_col(span.start);
        (&f.name, l, c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based() {
        let f = SourceFile::new("a.pov".into(), "a.pov".into(), "ab\ncd\n".into());
        assert_eq!(f.line_col(0), (1, 1));
        assert_eq!(f.line_col(4), (2, 2));
        assert_eq!(f.line_text(2), "cd");
    }

    #[test]
    fn unloaded_text_keeps_lines_and_comes_back() {
        let path = std::env::temp_dir().join(format!("povrs-unload-{}.pov", std::process::id()));
        std::fs::write(&path, "ab\ncdef\n").unwrap();
        let mut map = SourceMap::default();
        let id = map.add(SourceFile::new(
            "a.pov".into(),
            path.clone(),
            "ab\ncdef\n".into(),
        ));
        map.unload_large(4);
        assert_eq!(map.get(id).text, "");
        assert_eq!(map.get(id).line_col(5).0, 2);
        assert_eq!(map.get(id).line_text(2), "");
        map.reload();
        assert_eq!(map.get(id).line_text(2), "cdef");
        std::fs::remove_file(path).unwrap();
    }
}
