//! A run directory as the report sees it: its manifest and summary (when
//! it has them), every finished episode, and every file that could not be
//! read whole (listed on the report, never dropped silently).

use crate::error::{Error, Result};
use crate::eval::manifest::{self, Manifest};
use crate::record::{Transcript, transcript_files};
use serde_json::Value as Json;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// One finished episode of a run.
pub struct Episode {
    /// Its transcript's path inside the run (`variant/task/seed-0000.jsonl`).
    pub rel: String,
    /// The transcript's full path.
    pub path: PathBuf,
    pub transcript: Transcript,
    pub family: String,
    pub task: String,
    pub variant: String,
    pub seed: u64,
}

/// A transcript the report could not use, and why.
pub struct Problem {
    /// Inside the run.
    pub path: String,
    pub why: String,
}

/// What a run directory holds.
pub struct Run {
    pub dir: PathBuf,
    pub manifest: Option<Manifest>,
    /// `summary.json`, when the eval finished.
    pub summary: Option<Json>,
    /// Finished episodes, sorted by path.
    pub episodes: Vec<Episode>,
    /// Incomplete and unreadable transcripts.
    pub problems: Vec<Problem>,
    /// Every transcript file found, finished or not.
    pub files: usize,
}

/// Reads a run directory.
pub fn run(dir: &Path) -> Result<Run> {
    if !dir.is_dir() {
        return Err(Error::input(format!(
            "{}: not a directory (give the --out directory of `monologue eval`)",
            dir.display()
        )));
    }
    let manifest = manifest::read(dir)?;
    let summary = read_summary(dir);
    let families = families(summary.as_ref());
    let rel = |p: &Path| {
        p.strip_prefix(dir)
            .unwrap_or(p)
            .to_string_lossy()
            .replace('\\', "/")
    };
    let mut episodes = vec![];
    let mut problems = vec![];
    let files = transcript_files(dir)?;
    let partial = partial_files(dir);
    for p in &partial {
        problems.push(Problem {
            path: rel(p),
            why: "still being written, or cut off (a .partial transcript): the episode did not finish"
                .into(),
        });
    }
    for path in &files {
        let name = rel(path);
        let transcript = match Transcript::read(path) {
            Ok(t) if t.is_complete() => t,
            Ok(_) => {
                problems.push(Problem {
                    path: name,
                    why: "no outcome: the episode did not finish".into(),
                });
                continue;
            }
            Err(e) => {
                problems.push(Problem {
                    path: name,
                    why: e.to_string().trim_start_matches("error: ").to_string(),
                });
                continue;
            }
        };
        let (variant, task) = place(&name, &transcript);
        let family = families
            .get(&task)
            .cloned()
            .unwrap_or_else(|| "-".to_string());
        episodes.push(Episode {
            seed: transcript.header.seed.unwrap_or(0),
            rel: name,
            path: path.clone(),
            transcript,
            family,
            task,
            variant,
        });
    }
    Ok(Run {
        dir: dir.to_path_buf(),
        manifest,
        summary,
        files: files.len() + partial.len(),
        episodes,
        problems,
    })
}

fn read_summary(dir: &Path) -> Option<Json> {
    let p = dir.join("summary.json");
    let text = crate::source::read_text(&p, 64 << 20).ok()?;
    serde_json::from_str(&text).ok()
}

/// Task name -> family, from the summary's rows.
fn families(summary: Option<&Json>) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let rows = summary
        .and_then(|s| s.get("tasks"))
        .and_then(Json::as_array);
    for r in rows.into_iter().flatten() {
        if let (Some(t), Some(f)) = (r["task"].as_str(), r["family"].as_str()) {
            out.insert(t.to_string(), f.to_string());
        }
    }
    out
}

/// An episode's variant and task: the eval's `variant/task/seed.jsonl`
/// layout, else the header's.
fn place(rel: &str, t: &Transcript) -> (String, String) {
    let parts: Vec<&str> = rel.split('/').collect();
    if let [variant, task, _] = parts.as_slice() {
        return (variant.to_string(), task.to_string());
    }
    let variant = t
        .header
        .variant
        .as_ref()
        .and_then(|v| v.get("name"))
        .and_then(Json::as_str)
        .unwrap_or("default")
        .to_string();
    let task = t
        .header
        .task
        .as_ref()
        .and_then(|f| Path::new(&f.path).file_stem())
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| t.header.format.clone());
    (variant, task)
}

/// `*.jsonl.partial` files under a directory.
fn partial_files(dir: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = walkdir::WalkDir::new(dir)
        .sort_by_file_name()
        .into_iter()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_type().is_file())
        .map(|e| e.into_path())
        .filter(|p| p.to_string_lossy().ends_with(".jsonl.partial"))
        .collect();
    out.sort();
    out
}
