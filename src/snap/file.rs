//! Snapshot files in insta's `.snap` format: a metadata header between
//! `---` lines (`source`, `expression`, `input_file`), then the content, so
//! they read well in a diff and `cargo insta review` understands them.

use crate::error::{Error, Result};
use std::path::Path;

/// Written as `source:` so that snap knows its own files among others.
pub const SOURCE: &str = "monologue snap";

/// What a `.snap` file holds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Found {
    /// A snapshot of ours.
    Ours(SnapFile),
    /// A `.snap` of another tool (insta's own).
    Other,
    /// Nothing that can be read as a snapshot, and why.
    Broken(String),
}

/// One snapshot file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SnapFile {
    /// What it is of, in words (`first prompt, seeds 0..2`).
    pub expression: String,
    /// The spec it was made from, relative to the snapshot directory's parent.
    pub input_file: String,
    pub content: String,
}

impl SnapFile {
    /// The file's text.
    pub fn render(&self) -> String {
        let mut s = String::from("---\n");
        s.push_str(&format!("source: {SOURCE}\n"));
        s.push_str(&format!("expression: {}\n", yaml_scalar(&self.expression)));
        s.push_str(&format!("input_file: {}\n", yaml_scalar(&self.input_file)));
        s.push_str("---\n");
        s.push_str(&self.content);
        if !self.content.ends_with('\n') {
            s.push('\n');
        }
        s
    }

    /// Reads a `.snap` file: one of ours, another tool's, or broken (empty,
    /// cut off, not text, too large, not a snapshot: what `--accept` writes
    /// again). An error for a file that cannot be read at all.
    pub fn load(path: &Path) -> Result<Found> {
        use crate::source::ReadError;
        match crate::source::read_text(path, crate::source::MAX_TRANSCRIPT_BYTES) {
            Ok(text) if text.is_empty() => Ok(Found::Broken(
                "a broken snapshot: the file is empty (a write that was cut off?)".into(),
            )),
            Ok(text) => Ok(match SnapFile::parse(&text) {
                Ok(Some(f)) => Found::Ours(f),
                Ok(None) => Found::Other,
                Err(why) => Found::Broken(format!("not a snapshot file: {why}")),
            }),
            Err(e @ (ReadError::NotText | ReadError::TooLarge(_))) => {
                Ok(Found::Broken(format!("a broken snapshot: {e}")))
            }
            Err(e) => Err(Error::read(path, &e)),
        }
    }

    /// Parses a snapshot's text: its header, then its content.
    pub fn parse(text: &str) -> std::result::Result<Option<SnapFile>, String> {
        let rest = text
            .strip_prefix("---\n")
            .ok_or("it does not start with a `---` line")?;
        let end = rest
            .find("\n---\n")
            .ok_or("its header is not closed by a `---` line")?;
        let (header, body) = (&rest[..end], &rest[end + 5..]);
        let mut source = None;
        let mut expression = None;
        let mut input_file = None;
        for line in header.lines() {
            let Some((k, v)) = line.split_once(':') else {
                return Err(format!("header line {line:?} is not `key: value`"));
            };
            let v = unquote(v.trim());
            match k.trim() {
                "source" => source = Some(v),
                "expression" => expression = Some(v),
                "input_file" => input_file = Some(v),
                _ => {}
            }
        }
        if source.as_deref() != Some(SOURCE) {
            return Ok(None);
        }
        Ok(Some(SnapFile {
            expression: expression.ok_or("its header has no `expression`")?,
            input_file: input_file.ok_or("its header has no `input_file`")?,
            content: body.to_string(),
        }))
    }
}

fn yaml_scalar(s: &str) -> String {
    if s.chars()
        .all(|c| c.is_alphanumeric() || " _-./+,()".contains(c))
        && !s.is_empty()
    {
        s.to_string()
    } else {
        serde_json::to_string(s).unwrap_or_default()
    }
}

fn unquote(v: &str) -> String {
    if v.starts_with('"') {
        serde_json::from_str(v).unwrap_or_else(|_| v.to_string())
    } else {
        v.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_snap_file_round_trips() {
        let f = SnapFile {
            expression: "first prompt, seeds 0..2".into(),
            input_file: "specs/tasks/kitchen/pick_up_soda.yaml".into(),
            content: "Human: pick up a soda\n---\nnot a header\n".into(),
        };
        assert_eq!(SnapFile::parse(&f.render()).unwrap(), Some(f));
        let insta = "---\nsource: tests/it/snapshots.rs\nexpression: x\n---\nbody\n";
        assert_eq!(SnapFile::parse(insta).unwrap(), None);
        assert!(SnapFile::parse("no header").is_err());
    }
}
