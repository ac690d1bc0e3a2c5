//! The identity of an eval directory: `manifest.json`, written before the
//! first episode (the suite and its hash, every task file's hash, the
//! planner and its hash, the variants, the seeds, the version), and `.lock`,
//! held for as long as an eval writes there. Resuming into a directory made
//! with anything different is refused, and so is a second eval at once.

use crate::error::{Error, Result};
use crate::record::{FileRef, relative_path, sha256_hex};
use crate::source::MAX_SPEC_BYTES;
use crate::spec::inputs::{STORE, blob, first_change, short};
use serde::{Deserialize, Serialize};
use serde_json::Value as Json;
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

pub use crate::record::MANIFEST;
/// The file an eval holds an exclusive lock on while it writes.
pub const LOCK: &str = ".lock";
/// Version of the manifest's layout (2: the inputs and their store).
pub const MANIFEST_SCHEMA: u32 = 2;

/// What an eval directory was made with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub schema: u32,
    /// Version of monologue that made it.
    pub monologue: String,
    /// The suite's name.
    pub suite_name: String,
    /// The suite file (path relative to the directory) and its hash.
    pub suite: FileRef,
    /// Every task file of the suite, in order (paths relative to the directory).
    pub tasks: Vec<TaskRef>,
    /// The planner as transcript headers record it.
    pub planner: Json,
    /// SHA-256 of the planner record without its file path.
    pub planner_sha256: String,
    /// The variants as transcript headers record them, in suite order.
    pub variants: Vec<Json>,
    /// Seeds 0..N per task and variant.
    pub seeds: u32,
    /// Every file the run's episodes depend on (the suite, the planner
    /// file, and each task's files), relative to the run directory, with
    /// content hashes; a copy of each is in `inputs/`, named by its hash.
    #[serde(default)]
    pub inputs: Vec<FileRef>,
    /// Resumes that went on with changed inputs (`--force-resume`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub forced: Vec<Forced>,
    /// Runs that re-ran the errored episodes (`--retry-errors`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub retries: Vec<Retry>,
    /// The shard of the run this directory holds (`eval --shard I/N`);
    /// none for a whole run (a single eval, or a merge of shards).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<ShardRecord>,
}

/// A shard in a manifest: which one, and the run's units by name in
/// single-eval order (what `merge` needs to find each episode's owner
/// without compiling the suite).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShardRecord {
    pub index: u32,
    pub count: u32,
    pub units: Vec<super::UnitName>,
}

impl ShardRecord {
    pub fn shard(&self) -> super::Shard {
        super::Shard {
            index: self.index,
            count: self.count,
        }
    }
}

/// A resume that went on although inputs had changed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Forced {
    /// What had changed, in words (file and field).
    pub changes: Vec<String>,
}

/// A `--retry-errors` run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Retry {
    /// Episodes with an error outcome it found recorded and ran again.
    pub errors: usize,
}

/// A task of a suite in a manifest.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskRef {
    pub family: String,
    /// The task file, relative to the run directory.
    pub path: String,
    /// Hex SHA-256 of its bytes.
    pub sha256: String,
}

impl Manifest {
    /// The first field (in the order above) in which `self` and `other`
    /// differ, as `(field, this value, that value)`. Paths are not identity:
    /// the same files seen from another directory are the same run.
    pub fn difference(&self, other: &Manifest) -> Option<(String, String, String)> {
        let d = |f: &str, a: String, b: String| Some((f.to_string(), a, b));
        if self.monologue != other.monologue {
            return d(
                "monologue version",
                self.monologue.clone(),
                other.monologue.clone(),
            );
        }
        if self.suite.sha256 != other.suite.sha256 || self.suite_name != other.suite_name {
            return d(
                "suite",
                format!("{} (sha256 {})", self.suite_name, short(&self.suite.sha256)),
                format!(
                    "{} (sha256 {})",
                    other.suite_name,
                    short(&other.suite.sha256)
                ),
            );
        }
        if self.tasks.len() != other.tasks.len() {
            return d(
                "tasks",
                format!("{} tasks", self.tasks.len()),
                format!("{} tasks", other.tasks.len()),
            );
        }
        for (a, b) in self.tasks.iter().zip(&other.tasks) {
            if a.sha256 != b.sha256 || a.family != b.family {
                return d(
                    &format!("task {}", file_name(&a.path)),
                    format!("sha256 {}", short(&a.sha256)),
                    format!("sha256 {}", short(&b.sha256)),
                );
            }
        }
        if self.planner_sha256 != other.planner_sha256 {
            return d(
                "planner",
                planner_name(&self.planner),
                planner_name(&other.planner),
            );
        }
        if self.variants != other.variants {
            let names = |v: &[Json]| {
                v.iter()
                    .map(|x| x["name"].as_str().unwrap_or("?").to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            return d("variants", names(&self.variants), names(&other.variants));
        }
        if self.seeds != other.seeds {
            return d("seeds", self.seeds.to_string(), other.seeds.to_string());
        }
        let shard = |m: &Manifest| match &m.shard {
            Some(s) => format!("shard {}", s.shard()),
            None => "the whole run (no --shard)".to_string(),
        };
        if self.shard.as_ref().map(ShardRecord::shard)
            != other.shard.as_ref().map(ShardRecord::shard)
        {
            return d("shard", shard(self), shard(other));
        }
        None
    }

    /// The inputs of `self` that `other` has with other content or not at
    /// all, and those only `other` has: `(path, hash here, hash there)`.
    /// Files are matched by content first: the same files seen from
    /// another directory are the same inputs.
    pub fn input_changes(&self, other: &Manifest) -> Vec<(String, Option<String>, Option<String>)> {
        let theirs: std::collections::HashSet<&str> =
            other.inputs.iter().map(|f| f.sha256.as_str()).collect();
        let ours: std::collections::HashSet<&str> =
            self.inputs.iter().map(|f| f.sha256.as_str()).collect();
        let mut out = vec![];
        for f in self
            .inputs
            .iter()
            .filter(|f| !theirs.contains(f.sha256.as_str()))
        {
            let now = other.inputs.iter().find(|g| g.path == f.path);
            out.push((
                f.path.clone(),
                Some(f.sha256.clone()),
                now.map(|g| g.sha256.clone()),
            ));
        }
        for g in other
            .inputs
            .iter()
            .filter(|g| !ours.contains(g.sha256.as_str()))
        {
            if !self.inputs.iter().any(|f| f.path == g.path) {
                out.push((g.path.clone(), None, Some(g.sha256.clone())));
            }
        }
        out
    }
}

fn file_name(p: &str) -> String {
    Path::new(p)
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| p.to_string())
}

fn planner_name(p: &Json) -> String {
    let name = p["name"].as_str().unwrap_or("?");
    let model = p["model"]
        .as_str()
        .map(|m| format!(", model {m}"))
        .unwrap_or_default();
    format!("{name} ({}{model})", p["type"].as_str().unwrap_or("?"))
}

/// The hash of a planner record, without where its file was and which
/// server answered (the model is the planner; a resume may go to another
/// server of it, as a retry of errors after a server came back does).
pub fn planner_hash(record: &Json) -> String {
    let mut r = record.clone();
    if let Some(o) = r.as_object_mut() {
        o.remove("path");
        o.remove("base_url");
    }
    sha256_hex(r.to_string().as_bytes())
}

/// A file's reference as a manifest records it: the path relative to the
/// run directory, and its content hash.
pub fn file_ref(path: &Path, out: &Path) -> Result<FileRef> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path.display(), e))?;
    Ok(FileRef {
        path: relative_path(path, out),
        sha256: sha256_hex(&bytes),
    })
}

/// Reads a directory's manifest, if it has one.
pub fn read(out: &Path) -> Result<Option<Manifest>> {
    let path = out.join(MANIFEST);
    if !path.exists() {
        return Ok(None);
    }
    let text = crate::source::read_text(&path, crate::source::MAX_SPEC_BYTES)
        .map_err(|e| Error::read(&path, &e))?;
    serde_json::from_str(&text)
        .map(Some)
        .map_err(|e| Error::input(format!("{}: not a run manifest: {e}", path.display())))
}

/// Makes `out` a run directory of `manifest`: writes the manifest into an
/// empty or new directory, or checks that the one there is the same run
/// (with `force`, changed inputs are let through and recorded). Returns
/// the manifest now in force.
pub fn claim(out: &Path, manifest: &Manifest, force: bool) -> Result<Manifest> {
    match read(out)? {
        Some(existing) => {
            if let Some((field, was, now)) = existing.difference(manifest) {
                return Err(Error::input(format!(
                    "{} holds another run: its {field} is {was}, this eval's is {now}; \
                     resume only with the same suite, tasks, planner, variants, seeds and shard, \
                     or write this one to a new --out",
                    out.display()
                )));
            }
            let changes = describe_changes(out, &existing, manifest);
            if changes.is_empty() {
                let mut kept = manifest.clone();
                kept.forced = existing.forced;
                kept.retries = existing.retries;
                kept.inputs = existing.inputs;
                return Ok(kept);
            }
            if !force {
                return Err(Error::input(format!(
                    "{} was run with other inputs: {}; its episodes and this eval's would mix in one summary. \
                     Write this eval to a new --out, or resume anyway with --force-resume (recorded in the manifest)",
                    out.display(),
                    changes.join("; ")
                )));
            }
            let mut next = manifest.clone();
            next.retries = existing.retries;
            next.forced = existing.forced;
            next.forced.push(Forced { changes });
            write(out, &next)?;
            Ok(next)
        }
        None if has_transcripts(out) => Err(Error::input(format!(
            "{} holds transcripts but no {MANIFEST} (not an eval of this version, or not an eval); \
             write this eval to a new --out",
            out.display()
        ))),
        None => {
            write(out, manifest)?;
            Ok(manifest.clone())
        }
    }
}

/// Each changed input in words: the file, and the first key (or line)
/// that differs, read from the run's copy of the old version.
fn describe_changes(out: &Path, was: &Manifest, now: &Manifest) -> Vec<String> {
    let store = out.join(STORE);
    was.input_changes(now)
        .into_iter()
        .map(|(rel, old, new)| (crate::spec::normalize(&out.join(&rel)), old, new))
        .map(|(at, old, new)| (at.display().to_string(), at, old, new))
        .map(|(path, at, old, new)| match (old, new) {
            (Some(old), Some(new)) => {
                let before = crate::source::read_text(&blob(&store, &old), MAX_SPEC_BYTES);
                let after = crate::source::read_text(&at, MAX_SPEC_BYTES);
                match (before, after) {
                    (Ok(b), Ok(a)) => format!("{path} changed ({})", first_change(&b, &a)),
                    _ => format!("{path} changed (sha256 {} -> {})", short(&old), short(&new)),
                }
            }
            (Some(_), None) => format!("{path} is no longer used"),
            (None, _) => format!("{path} is new"),
        })
        .collect()
}

/// Copies each input into the run's store (`inputs/`, by content hash),
/// unless a copy with that content is there; refuses a store entry that
/// is not a regular file.
pub fn store_inputs(out: &Path, files: &[(PathBuf, String)]) -> Result<()> {
    let store = out.join(STORE);
    crate::output::create_dir_within(out, &store)?;
    for (path, sha) in files {
        let at = blob(&store, sha);
        if let Ok(text) = crate::source::read_text(&at, MAX_SPEC_BYTES)
            && sha256_hex(text.as_bytes()) == *sha
        {
            continue;
        }
        let text =
            crate::source::read_text(path, MAX_SPEC_BYTES).map_err(|e| Error::read(path, &e))?;
        if sha256_hex(text.as_bytes()) != *sha {
            return Err(Error::input(format!(
                "{} changed while the eval started (sha256 {} when compiled, {} now); run it again",
                path.display(),
                short(sha),
                short(&sha256_hex(text.as_bytes()))
            )));
        }
        crate::output::write_file(&at, text.as_bytes())?;
    }
    Ok(())
}

/// Records a `--retry-errors` run in the manifest.
pub fn record_retry(out: &Path, manifest: &mut Manifest, errors: usize) -> Result<()> {
    manifest.retries.push(Retry { errors });
    write(out, manifest)
}

fn has_transcripts(out: &Path) -> bool {
    crate::record::transcript_files(out).is_ok_and(|f| !f.is_empty())
}

fn write(out: &Path, manifest: &Manifest) -> Result<()> {
    let body = serde_json::to_string_pretty(manifest).map_err(|e| Error::run(e.to_string()))?;
    crate::output::write_file(&out.join(MANIFEST), (body + "\n").as_bytes())
}

/// An exclusive hold on a run directory, released when dropped.
#[derive(Debug)]
pub struct DirLock {
    _file: std::fs::File,
    path: PathBuf,
}

impl DirLock {
    /// Takes the directory's lock, or says which process holds it.
    pub fn take(out: &Path) -> Result<DirLock> {
        std::fs::create_dir_all(out).map_err(|e| Error::io(out.display(), e))?;
        let path = out.join(LOCK);
        let mut file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(|e| Error::io(path.display(), e))?;
        match file.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                let mut holder = String::new();
                let _ = file.read_to_string(&mut holder);
                let holder = holder.trim();
                let who = if holder.is_empty() {
                    "another process".to_string()
                } else {
                    format!("another eval (pid {holder})")
                };
                return Err(Error::input(format!(
                    "{who} is writing to {}; wait for it to finish, or use another --out",
                    out.display()
                )));
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(Error::io(path.display(), e)),
        }
        let pid = std::process::id().to_string();
        file.set_len(0)
            .and_then(|_| file.rewind())
            .and_then(|_| file.write_all(pid.as_bytes()))
            .and_then(|_| file.flush())
            .map_err(|e| Error::io(path.display(), e))?;
        Ok(DirLock { _file: file, path })
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}
