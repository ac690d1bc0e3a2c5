//! Source files and positions: every span a user can be pointed at lives here.
//!
//! Spans are byte ranges into one loaded file. Embedded languages (flow,
//! patterns, expressions) live inside YAML scalars; [`Sources::locate_in_scalar`]
//! maps an offset inside a scalar's decoded value back to the file.

use std::path::{Path, PathBuf};

/// Index of a file in [`Sources`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FileId(pub u32);

/// How a YAML scalar was written; needed to map offsets inside its value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ScalarStyle {
    /// Not a scalar, or a plain scalar.
    #[default]
    Plain,
    /// `'...'`
    SingleQuoted,
    /// `"..."`
    DoubleQuoted,
    /// `|` block.
    Literal,
    /// `>` block.
    Folded,
}

/// A byte range in one source file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Span {
    pub file: FileId,
    /// Byte offset of the first byte.
    pub start: usize,
    /// Byte offset one past the last byte.
    pub end: usize,
    /// The scalar style of the node the span covers.
    pub style: ScalarStyle,
}

impl Span {
    /// A span covering `start..end` of `file`.
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span {
            file,
            start,
            end,
            style: ScalarStyle::Plain,
        }
    }
}

/// One loaded file.
#[derive(Debug)]
pub struct SourceFile {
    /// The path as the user should see it.
    pub path: PathBuf,
    /// The file's text.
    pub text: String,
    line_starts: Vec<usize>,
    ascii: bool,
    /// Byte offset of every character, for files that are not ASCII.
    char_starts: Vec<usize>,
}

impl SourceFile {
    fn new(path: PathBuf, text: String) -> SourceFile {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        let ascii = text.is_ascii();
        let char_starts = if ascii {
            vec![]
        } else {
            text.char_indices().map(|(b, _)| b).collect()
        };
        SourceFile {
            ascii,
            char_starts,
            path,
            text,
            line_starts,
        }
    }

    /// 1-based line and 1-based column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        let start = self.line_starts[line];
        let col = self.text[start..floor_char(&self.text, offset)]
            .chars()
            .count();
        (line + 1, col + 1)
    }

    /// The text of a 1-based line, without its newline.
    pub fn line_text(&self, line: usize) -> &str {
        let start = self
            .line_starts
            .get(line - 1)
            .copied()
            .unwrap_or(self.text.len());
        let end = self
            .line_starts
            .get(line)
            .map(|e| e - 1)
            .unwrap_or(self.text.len());
        self.text[start..end.max(start)].trim_end_matches('\r')
    }

    /// Byte offset of a character index.
    pub fn byte_of_char(&self, char_index: usize) -> usize {
        if self.ascii {
            return char_index.min(self.text.len());
        }
        self.char_starts
            .get(char_index)
            .copied()
            .unwrap_or(self.text.len())
    }
}

fn floor_char(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// All files loaded in one session, addressed by [`FileId`].
#[derive(Debug, Default)]
pub struct Sources {
    files: Vec<SourceFile>,
}

impl Sources {
    /// An empty set of sources.
    pub fn new() -> Sources {
        Sources::default()
    }

    /// Adds a file's text and returns its id.
    pub fn add(&mut self, path: impl Into<PathBuf>, text: String) -> FileId {
        let id = FileId(self.files.len() as u32);
        self.files.push(SourceFile::new(path.into(), text));
        id
    }

    /// The id of an already loaded file with this path.
    pub fn find(&self, path: &Path) -> Option<FileId> {
        self.files
            .iter()
            .position(|f| f.path == path)
            .map(|i| FileId(i as u32))
    }

    /// A loaded file.
    pub fn file(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    /// A loaded file, if `id` is one of these sources'.
    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(id.0 as usize)
    }

    /// The span in the file of the characters `range` (char offsets) of a
    /// scalar's decoded value, where `scalar` is the scalar's span.
    pub fn span_in_scalar(&self, scalar: Span, value: &str, range: (usize, usize)) -> Span {
        let start = self.locate_in_scalar(scalar, value, range.0);
        let end = if range.1 > range.0 {
            self.locate_in_scalar(scalar, value, range.1 - 1) + 1
        } else {
            start
        };
        let text = &self.file(scalar.file).text;
        Span::new(scalar.file, start, floor_char(text, end.max(start)))
    }

    /// Byte offset in the file of the character `offset` (a char index) of
    /// a scalar's decoded value. Walks source and value side by side,
    /// skipping quotes, escapes, indentation and folded line breaks.
    pub fn locate_in_scalar(&self, scalar: Span, value: &str, offset: usize) -> usize {
        let mut found = None;
        self.walk_scalar(scalar, value, |i, at| {
            if i == offset {
                found = Some(at);
                false
            } else {
                true
            }
        });
        found.unwrap_or(self.file(scalar.file).text.len())
    }

    /// Where every byte of a scalar's decoded value is in the file, computed
    /// once (pointing at many places of one long scalar stays linear).
    pub fn scalar_map(&self, scalar: Span, value: &str) -> ScalarMap {
        let mut by_char = Vec::with_capacity(value.len() + 1);
        self.walk_scalar(scalar, value, |_, at| {
            by_char.push(at);
            true
        });
        let end = by_char.last().copied().unwrap_or(scalar.end);
        let mut by_byte = vec![end; value.len() + 1];
        for (ci, (start, ch)) in value.char_indices().enumerate() {
            let at = by_char.get(ci).copied().unwrap_or(end);
            by_byte[start..start + ch.len_utf8()].fill(at);
        }
        ScalarMap {
            file: scalar.file,
            by_byte,
            text_len: self.file(scalar.file).text.len(),
        }
    }

    /// Calls `visit(char index, file byte offset)` for each character of a
    /// scalar's decoded value and once more for its end, until it says stop.
    fn walk_scalar(&self, scalar: Span, value: &str, mut visit: impl FnMut(usize, usize) -> bool) {
        let text = &self.file(scalar.file).text;
        let src: Vec<(usize, char)> = text[scalar.start.min(text.len())..]
            .char_indices()
            .map(|(b, c)| (b + scalar.start, c))
            .collect();
        let (_, col) = self.file(scalar.file).line_col(scalar.start);
        let indent = col - 1;
        let mut s = 0usize;
        let quoted = matches!(
            scalar.style,
            ScalarStyle::SingleQuoted | ScalarStyle::DoubleQuoted
        );
        if quoted {
            s += 1;
        }
        let at = |s: usize| src.get(s).map(|p| p.1);
        let byte = |s: usize| src.get(s).map(|p| p.0).unwrap_or(text.len());
        for (i, c) in value.chars().enumerate() {
            if !visit(i, byte(s)) {
                return;
            }
            match (scalar.style, at(s)) {
                (ScalarStyle::DoubleQuoted, Some('\\')) => {
                    s += match at(s + 1) {
                        Some('x') => 4,
                        Some('u') => 6,
                        Some('U') => 10,
                        _ => 2,
                    };
                    continue;
                }
                (ScalarStyle::SingleQuoted, Some('\'')) if at(s + 1) == Some('\'') => {
                    s += 2;
                    continue;
                }
                _ => {}
            }
            if at(s) == Some(c) {
                s += 1;
                if c == '\n' {
                    s = skip_indent(&src, s, scalar.style, indent);
                }
            } else if (c == ' ' || c == '\n') && at(s) == Some('\n') {
                s = skip_indent(&src, s + 1, scalar.style, indent);
            } else {
                // Unexpected: skip source whitespace until the character shows up.
                let mut t = s;
                while matches!(at(t), Some(' ' | '\t' | '\n')) && at(t) != Some(c) {
                    t += 1;
                }
                s = if at(t) == Some(c) { t + 1 } else { s + 1 };
            }
        }
        visit(value.chars().count(), byte(s));
    }
}

/// Where each byte of one scalar's decoded value is in its file.
#[derive(Clone, Debug)]
pub struct ScalarMap {
    file: FileId,
    by_byte: Vec<usize>,
    text_len: usize,
}

impl ScalarMap {
    /// The file span of the value's byte range `range`.
    pub fn span(&self, range: (usize, usize)) -> Span {
        let at = |b: usize| {
            self.by_byte
                .get(b.min(self.by_byte.len().saturating_sub(1)))
                .copied()
                .unwrap_or(self.text_len)
        };
        let start = at(range.0);
        let end = if range.1 > range.0 {
            // One past the last character's first byte.
            at(range.1 - 1) + 1
        } else {
            start
        };
        Span::new(self.file, start, end.max(start).min(self.text_len))
    }
}

fn skip_indent(src: &[(usize, char)], mut s: usize, style: ScalarStyle, indent: usize) -> usize {
    match style {
        ScalarStyle::Literal | ScalarStyle::Folded => {
            let mut n = 0;
            while n < indent && src.get(s).map(|p| p.1) == Some(' ') {
                s += 1;
                n += 1;
            }
        }
        _ => {
            while matches!(src.get(s).map(|p| p.1), Some(' ' | '\t')) {
                s += 1;
            }
        }
    }
    s
}

/// Largest spec, prefix or template file read, bytes.
pub const MAX_SPEC_BYTES: u64 = 8 << 20;
/// Largest transcript (JSONL or plain text) read, bytes.
pub const MAX_TRANSCRIPT_BYTES: u64 = 512 << 20;

/// Why a file could not be read as text.
#[derive(Debug)]
pub enum ReadError {
    /// The operating system said no (missing, permissions, ...).
    Io(std::io::Error),
    /// A device, pipe or directory: it may never end.
    NotAFile,
    /// Larger than the limit, which is given.
    TooLarge(u64),
    /// Not UTF-8.
    NotText,
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReadError::Io(e) => write!(f, "{e}"),
            ReadError::NotAFile => {
                f.write_str("not a regular file (a device, a pipe or a directory)")
            }
            ReadError::TooLarge(limit) => write!(f, "larger than {} MiB", limit >> 20),
            ReadError::NotText => f.write_str("not UTF-8 text"),
        }
    }
}

impl ReadError {
    /// The underlying I/O error kind, if it is one.
    pub fn io_kind(&self) -> Option<std::io::ErrorKind> {
        match self {
            ReadError::Io(e) => Some(e.kind()),
            _ => None,
        }
    }
}

/// Reads a regular file of at most `limit` bytes as UTF-8 text. Devices
/// (`/dev/zero`, `/dev/urandom`), pipes and directories are refused before
/// a byte is read, and a file that grows past the limit is cut off.
pub fn read_text(path: &Path, limit: u64) -> Result<String, ReadError> {
    use std::io::Read;
    let meta = std::fs::metadata(path).map_err(ReadError::Io)?;
    if !meta.is_file() {
        return Err(ReadError::NotAFile);
    }
    if meta.len() > limit {
        return Err(ReadError::TooLarge(limit));
    }
    let f = std::fs::File::open(path).map_err(ReadError::Io)?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    f.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooLarge(limit));
    }
    String::from_utf8(bytes).map_err(|_| ReadError::NotText)
}
