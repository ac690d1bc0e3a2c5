//! Plain-text transcripts (like the paper's listings) in and out: import
//! parses a text file in a format into one JSONL record file per episode;
//! export renders record files back to text from their typed events alone.

use crate::error::{Error, Result};
use crate::prompt::format::Format;
use crate::prompt::parse::{parse_text, render_text};
use crate::record::{self, Header, Skipped, Source, Transcript, transcript_files};
use crate::source::{MAX_TRANSCRIPT_BYTES, read_text};
use std::path::{Path, PathBuf};

/// What an import wrote.
#[derive(Clone, Debug, Default)]
pub struct ImportReport {
    /// The transcripts written, in order.
    pub files: Vec<PathBuf>,
    /// Lines no pattern matched (kept as `unparsed` events), 1-based.
    pub unparsed: Vec<usize>,
}

/// Parses a text file in `fmt` and writes one transcript per episode into
/// `out`. When most of its lines match no pattern, the text is not in this
/// format and nothing is written, unless `lenient`.
pub fn import(fmt: &Format, input: &Path, out: &Path, lenient: bool) -> Result<ImportReport> {
    let text = read_text(input, MAX_TRANSCRIPT_BYTES).map_err(|e| Error::read(input, &e))?;
    // Lines that all end with CR LF are read as LF and written back as they
    // were; a file that mixes the two keeps its CRs in the lines.
    let crlf = text.contains("\r\n") && text.matches('\n').count() == text.matches("\r\n").count();
    let text = if crlf {
        text.replace("\r\n", "\n")
    } else {
        text
    };
    let parsed = parse_text(fmt, &text);
    let lines = text.lines().filter(|l| !l.trim().is_empty()).count();
    if !lenient && lines > 0 && parsed.unparsed.len() * 2 > lines {
        return Err(Error::run(format!(
            "{}: {} of its {lines} lines match no pattern of format `{}`; is it in another \
             format? (--lenient imports it anyway, each such line as an `unparsed` event)",
            input.display(),
            parsed.unparsed.len(),
            fmt.name
        )));
    }
    std::fs::create_dir_all(out).map_err(|e| Error::io(out.display(), e))?;
    let stem = input
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("episode");
    let mut report = ImportReport {
        unparsed: parsed.unparsed.clone(),
        ..ImportReport::default()
    };
    for ep in parsed.episodes {
        let mut source = ep.source;
        source.path = input.display().to_string();
        source.crlf = crlf;
        let t = Transcript {
            header: Header {
                schema: record::SCHEMA,
                monologue: env!("CARGO_PKG_VERSION").to_string(),
                format: fmt.name.clone(),
                source: Some(source.clone()),
                ..Header::default()
            },
            events: ep.events,
            outcome: None,
        };
        let path = out.join(format!("{stem}-{:03}.jsonl", source.index + 1));
        t.write(&path)?;
        report.files.push(path);
    }
    Ok(report)
}

/// What an export rendered, and what it left out.
#[derive(Clone, Debug, Default)]
pub struct Exported {
    /// The text.
    pub text: String,
    /// Files that could not be rendered (unreadable, another format, an
    /// episode that did not finish), and why.
    pub skipped: Vec<Skipped>,
}

/// Renders the transcripts in `dir` back to text. Episodes imported from the
/// same file are rendered together, in their original order, with that
/// file's framing; other episodes get the format's default framing. Files
/// that cannot be rendered are skipped and listed; with one transcript
/// given, it is an error.
pub fn export(fmt: &Format, dir: &Path) -> Result<Exported> {
    let files = transcript_files(dir)?;
    if files.is_empty() {
        return Err(Error::input(format!(
            "{}: no transcripts (*.jsonl) here",
            dir.display()
        )));
    }
    // Episodes grouped by the text file they were imported from (None: run transcripts, one group each).
    type Group = (Option<String>, Vec<(Transcript, Source)>);
    let mut groups: Vec<Group> = vec![];
    let mut skipped = vec![];
    for f in &files {
        let t = match readable(fmt, f) {
            Ok(t) => t,
            Err(e) if dir.is_file() => return Err(e),
            Err(e) => {
                skipped.push(Skipped {
                    path: f.display().to_string(),
                    reason: e.to_string().trim_start_matches("error: ").to_string(),
                });
                continue;
            }
        };
        let source = t.header.source.clone().unwrap_or(Source {
            separator: fmt.separator.is_some(),
            ..Source::default()
        });
        let key = t.header.source.as_ref().map(|s| s.path.clone());
        match groups.iter_mut().find(|(k, _)| k.is_some() && *k == key) {
            Some((_, items)) => items.push((t, source)),
            None => groups.push((key, vec![(t, source)])),
        }
    }
    if groups.is_empty()
        && let Some(first) = skipped.first()
    {
        return Err(Error::input(format!(
            "no transcript under {} can be exported: {} ({} file{} skipped)",
            dir.display(),
            first.reason,
            skipped.len(),
            if skipped.len() == 1 { "" } else { "s" }
        )));
    }
    let mut out = String::new();
    for (_, mut items) in groups {
        items.sort_by_key(|(_, s)| s.index);
        let eps: Vec<(&[record::Event], &Source)> = items
            .iter()
            .map(|(t, s)| (t.events.as_slice(), s))
            .collect();
        let text = render_text(fmt, &eps).map_err(Error::input)?;
        if items.first().is_some_and(|(_, s)| s.crlf) {
            out.push_str(&text.replace('\n', "\r\n"));
        } else {
            out.push_str(&text);
        }
    }
    Ok(Exported { text: out, skipped })
}

/// A transcript export can render: readable, in this format, and (for a run
/// transcript) finished.
fn readable(fmt: &Format, f: &Path) -> Result<Transcript> {
    let t = Transcript::read(f)?;
    if t.header.format != fmt.name {
        return Err(Error::input(format!(
            "{}: transcript is in format `{}`, not `{}`",
            f.display(),
            t.header.format,
            fmt.name
        )));
    }
    if t.header.task.is_some() && !t.is_complete() {
        return Err(Error::input(format!(
            "{}: no outcome: the episode did not finish",
            f.display()
        )));
    }
    Ok(t)
}
