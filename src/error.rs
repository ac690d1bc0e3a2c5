//! The crate's one error type and its diagnostics.
//!
//! A [`Diagnostic`] is resolved when it is made (path, line, column, the
//! source line), so an [`Error`] carries no borrowed state and prints the same
//! everywhere: `path:line:col: error: message`, the line, a caret, a hint.

use crate::source::{Sources, Span};
use std::fmt;

/// How bad a diagnostic is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// The spec cannot run.
    #[default]
    Error,
    /// The spec runs, but likely not as meant.
    Warning,
}

/// A located, human-readable problem in user input.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Diagnostic {
    pub severity: Severity,
    /// Where it is, if it has a place in a file.
    pub location: Option<Box<Location>>,
    /// What is wrong.
    pub message: String,
    /// What would be valid, or how to fix it.
    pub hint: Option<String>,
}

/// A resolved position in a file.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Location {
    /// Path as shown to the user.
    pub path: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub col: usize,
    pub source_line: String,
    /// Width of the caret, in characters (at least 1).
    pub width: usize,
}

impl Diagnostic {
    /// A diagnostic at a span of a loaded file.
    pub fn at(sources: &Sources, span: Span, message: impl Into<String>) -> Diagnostic {
        let file = sources.file(span.file);
        let (line, col) = file.line_col(span.start);
        let source_line = file.line_text(line).to_string();
        let (end_line, end_col) = file.line_col(span.end);
        let line_len = source_line.chars().count();
        let width = if end_line == line && end_col > col {
            end_col - col
        } else {
            line_len.saturating_sub(col - 1).max(1)
        };
        Diagnostic {
            severity: Severity::Error,
            location: Some(Box::new(Location {
                path: file.path.display().to_string(),
                line,
                col,
                source_line,
                width: width.max(1),
            })),
            message: message.into(),
            hint: None,
        }
    }

    /// A diagnostic with no position (a missing file, a bad argument).
    pub fn plain(message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            location: None,
            message: message.into(),
            hint: None,
        }
    }

    /// The same diagnostic as a warning.
    pub fn warning(mut self) -> Diagnostic {
        self.severity = Severity::Warning;
        self
    }

    /// Adds a hint.
    pub fn with_hint(mut self, hint: impl Into<String>) -> Diagnostic {
        let hint = hint.into();
        if !hint.is_empty() {
            self.hint = Some(hint);
        }
        self
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let level = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        match &self.location {
            Some(loc) => {
                writeln!(
                    f,
                    "{}:{}:{}: {level}: {}",
                    loc.path, loc.line, loc.col, self.message
                )?;
                let num = loc.line.to_string();
                let pad = " ".repeat(num.len());
                writeln!(f, "{num} | {}", loc.source_line)?;
                write!(
                    f,
                    "{pad} | {}{}",
                    " ".repeat(loc.col - 1),
                    "^".repeat(loc.width)
                )?;
            }
            None => write!(f, "{level}: {}", self.message)?,
        }
        if let Some(hint) = &self.hint {
            write!(f, "\n  = hint: {hint}")?;
        }
        Ok(())
    }
}

/// What kind of failure an [`Error`] is; decides the exit code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// A spec file is wrong (exit 2).
    Spec,
    /// A command-line argument, input file or transcript is wrong (exit 2).
    Input,
    /// Reading or writing a file failed (exit 2).
    Io,
    /// An episode or run failed for a reason that is not the user's input (exit 1).
    Run,
}

/// The crate's error: a kind, a summary and any located diagnostics.
#[derive(Debug)]
pub struct Error {
    kind: ErrorKind,
    message: String,
    diagnostics: Vec<Diagnostic>,
}

impl Error {
    /// Spec errors, one or more.
    pub fn spec(diagnostics: Vec<Diagnostic>) -> Error {
        let n = diagnostics.len();
        Error {
            kind: ErrorKind::Spec,
            message: format!("{n} error{} in spec files", if n == 1 { "" } else { "s" }),
            diagnostics,
        }
    }

    /// A bad argument or input.
    pub fn input(message: impl Into<String>) -> Error {
        Error {
            kind: ErrorKind::Input,
            message: message.into(),
            diagnostics: vec![],
        }
    }

    /// An I/O failure on a path.
    pub fn io(path: impl fmt::Display, err: std::io::Error) -> Error {
        Error {
            kind: ErrorKind::Io,
            message: format!("{path}: {err}"),
            diagnostics: vec![],
        }
    }

    /// A file that could not be read, with a did-you-mean when it is missing
    /// and its directory holds a file of a similar name.
    pub fn read(path: &std::path::Path, err: &crate::source::ReadError) -> Error {
        let mut message = format!("{}: {err}", path.display());
        if err.io_kind() == Some(std::io::ErrorKind::NotFound)
            && let Some(hint) = missing_file_hint(path)
        {
            message.push_str("; ");
            message.push_str(&hint);
        }
        Error {
            kind: ErrorKind::Io,
            message,
            diagnostics: vec![],
        }
    }

    /// A run-time failure.
    pub fn run(message: impl Into<String>) -> Error {
        Error {
            kind: ErrorKind::Run,
            message: message.into(),
            diagnostics: vec![],
        }
    }

    /// The kind of failure.
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// The summary, without the `error: ` of its display.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The located diagnostics, if any.
    pub fn diagnostics(&self) -> &[Diagnostic] {
        &self.diagnostics
    }

    /// The process exit code for this error.
    pub fn exit_code(&self) -> i32 {
        match self.kind {
            ErrorKind::Run => 1,
            _ => 2,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.diagnostics.is_empty() {
            return write!(f, "error: {}", self.message);
        }
        for (i, d) in self.diagnostics.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            writeln!(f, "{d}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Error {}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// "did you mean `x`?" for a misspelt name, from the valid names.
pub fn did_you_mean<'a>(name: &str, valid: impl IntoIterator<Item = &'a str>) -> Option<String> {
    let mut best: Option<(f64, &str)> = None;
    for v in valid {
        let score = strsim::jaro_winkler(name, v);
        if score > 0.75 && best.is_none_or(|(s, _)| score > s) {
            best = Some((score, v));
        }
    }
    best.map(|(_, v)| format!("did you mean `{v}`?"))
}

/// "did you mean `x.yaml`?" for a path that does not exist, from the names
/// in its directory (or the nearest directory that exists).
pub fn missing_file_hint(path: &std::path::Path) -> Option<String> {
    let name = path.file_name()?.to_str()?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => std::path::Path::new("."),
    };
    let entries: Vec<String> = std::fs::read_dir(dir)
        .ok()?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .collect();
    did_you_mean(name, entries.iter().map(String::as_str))
}

/// A hint listing what is valid, with a did-you-mean first when one is close.
pub fn names_hint(name: &str, what: &str, valid: &[&str]) -> String {
    let mut unique: Vec<&str> = vec![];
    for v in valid {
        if !unique.contains(v) {
            unique.push(v);
        }
    }
    let valid = &unique;
    let list = valid
        .iter()
        .map(|v| format!("`{v}`"))
        .collect::<Vec<_>>()
        .join(", ");
    match did_you_mean(name, valid.iter().copied()) {
        Some(dym) if !list.is_empty() => format!("{dym} valid {what}: {list}"),
        Some(dym) => dym,
        None if list.is_empty() => format!("there are no {what} here"),
        None => format!("valid {what}: {list}"),
    }
}
