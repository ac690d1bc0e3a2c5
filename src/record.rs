//! The transcript data model: one JSON Lines file per episode, a header,
//! then one typed event per line, then the outcome. A leaf module: every
//! other part of the crate may use it.

use crate::error::{Error, Result};
use crate::spec::inputs::{Recorded, STORE};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value as Json};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};

/// Current transcript schema version.
pub const SCHEMA: u32 = 1;

/// Event kind of an executed action's result (silent; not a format kind).
pub const ACT: &str = "act";
/// Event kind of a completion no pattern matched (holds the line as written).
pub const INVALID: &str = "invalid";
/// Event kind of an imported line no pattern matched (holds the line).
pub const UNPARSED: &str = "unparsed";
/// Event kinds every transcript may hold that no format defines.
pub const RESERVED_KINDS: &[&str] = &[ACT, INVALID, UNPARSED];

/// One line of a transcript file.
// Records are read and written one at a time, and one header per file: the
// size of the largest variant costs nothing worth a box.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Record {
    /// The first line.
    Header(Header),
    Event(Event),
    /// The last line of a finished episode.
    Outcome(Outcome),
}

/// What a transcript is of.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header {
    /// Transcript schema version.
    pub schema: u32,
    /// Version of monologue that wrote it.
    pub monologue: String,
    /// Name of the format its text is in.
    pub format: String,
    /// The task file, when the episode was run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<FileRef>,
    /// The episode's seed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The planner configuration (never a secret).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner: Option<Json>,
    /// Feedback channels that were on.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub feedback: Vec<String>,
    /// The suite variant the task ran under (`name`, `feedback`, `disturbances`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub variant: Option<Json>,
    /// SHA-256 of the few-shot prefix the prompts began with.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prefix_sha256: Option<String>,
    /// The sampled scene.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene: Option<Json>,
    /// What the env reported at the start (a process env's task text and facts).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub facts: Option<Map<String, Json>>,
    /// Where an imported episode came from, and its place in that file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<Source>,
    /// Every spec file the episode was made from (the task, the files it
    /// extends, its env and format, prefixes, templates), relative to the
    /// transcript's directory, with their content hashes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inputs: Vec<FileRef>,
}

/// A file and the SHA-256 of its content.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileRef {
    pub path: String,
    /// Hex SHA-256 of the file's bytes.
    pub sha256: String,
}

/// The framing of an imported episode inside its text file.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Source {
    /// The text file.
    pub path: String,
    /// 0-based index of the episode in the file.
    pub index: usize,
    /// The file's prologue (the format's frame text) came before this episode.
    #[serde(default, skip_serializing_if = "is_false")]
    pub prologue: bool,
    /// Blank lines before the episode's separator (or first line).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub leading_blank: u32,
    /// A separator line came before this episode.
    #[serde(default, skip_serializing_if = "is_false")]
    pub separator: bool,
    /// Blank lines after the episode, when not the format's default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trailing_blank: Option<u32>,
    /// A separator line with no episode after it closed the file.
    #[serde(default, skip_serializing_if = "is_false")]
    pub trailing_separator: bool,
    /// The file ended without a final newline.
    #[serde(default, skip_serializing_if = "is_false")]
    pub no_final_newline: bool,
    /// The file's lines ended with CR LF (read as LF, written back as CR LF).
    #[serde(default, skip_serializing_if = "is_false")]
    pub crlf: bool,
}

fn is_false(b: &bool) -> bool {
    !*b
}
fn is_zero(n: &u32) -> bool {
    *n == 0
}

/// One event of an episode.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Event {
    /// The step (0 before the first action; then one per action line).
    pub step: u32,
    /// Id of the graph node that produced it (absent for imported events).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub node: Option<String>,
    /// The event kind: a format kind, or `act`, `invalid`, `unparsed`.
    pub kind: String,
    /// Which form of the kind (for actions, the skill); absent for single-form kinds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub form: Option<String>,
    /// The typed slot values.
    #[serde(default, skip_serializing_if = "Map::is_empty")]
    pub data: Map<String, Json>,
    /// Blank lines before this event's line, when not the format's default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gap: Option<u32>,
    /// Not shown in the text (a feedback form whose guard did not hold).
    #[serde(default, skip_serializing_if = "is_false")]
    pub silent: bool,
    /// For planner-written events: the raw completion and how it was obtained.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plan: Option<PlanInfo>,
    /// The rendered line(s); export ignores it and renders from the typed fields.
    #[serde(default)]
    pub text: String,
}

/// How a planner produced a line.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanInfo {
    /// The planner's raw output.
    pub completion: String,
    /// Hash of the prompt it saw (`blake3:` and hex).
    pub prompt_hash: String,
    /// Wall time of the request, milliseconds.
    #[serde(default)]
    pub latency_ms: f64,
    /// Served from the response cache.
    #[serde(default, skip_serializing_if = "is_false")]
    pub cached: bool,
    /// Attempts the request took.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attempts: Option<u32>,
    /// Candidate scores, for scoring planners.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scores: Option<Json>,
}

/// How an episode ended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Outcome {
    /// The goal predicate held at the end.
    pub success: bool,
    /// Reward (1.0 for success, else 0.0).
    pub reward: f64,
    /// Steps taken.
    pub steps: u32,
    /// Why it ended.
    pub reason: EndReason,
    /// Details (an error message).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
    /// Planner calls made.
    #[serde(default)]
    pub planner_calls: u32,
    /// Planner calls served from the cache.
    #[serde(default)]
    pub cache_hits: u32,
    /// Wall time of the episode, milliseconds.
    #[serde(default)]
    pub wall_ms: f64,
    /// The goal's parts at the end (each conjunct, each item of an
    /// `all`), and whether each held: why a failure failed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub goal: Vec<GoalPart>,
}

/// A part of the goal and whether it held at the end.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalPart {
    /// The part as written (with the item it is about).
    pub part: String,
    pub holds: bool,
}

/// A whole transcript in memory.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Transcript {
    pub header: Header,
    /// The events, in order.
    pub events: Vec<Event>,
    /// The outcome, if the episode finished.
    pub outcome: Option<Outcome>,
}

impl Transcript {
    /// Reads a JSON Lines transcript (a regular file of bounded size).
    pub fn read(path: &Path) -> Result<Transcript> {
        let text = crate::source::read_text(path, crate::source::MAX_TRANSCRIPT_BYTES)
            .map_err(|e| Error::read(path, &e))?;
        Transcript::read_from(text.as_bytes(), &path.display().to_string())
    }

    /// True if the episode finished (its outcome was written).
    pub fn is_complete(&self) -> bool {
        self.outcome.is_some()
    }

    /// Reads a transcript from any reader; `name` is used in messages.
    pub fn read_from(r: impl BufRead, name: &str) -> Result<Transcript> {
        let mut t = Transcript::default();
        let mut have_header = false;
        for (i, line) in r.lines().enumerate() {
            let line = line.map_err(|e| Error::io(name, e))?;
            if line.trim().is_empty() {
                continue;
            }
            let rec: Record = serde_json::from_str(&line).map_err(|e| {
                Error::input(format!("{name}:{}: not a transcript record: {e}", i + 1))
            })?;
            match rec {
                Record::Header(h) if !have_header => {
                    if h.schema > SCHEMA {
                        return Err(Error::input(format!(
                            "{name}: transcript schema {} is newer than this monologue ({SCHEMA})",
                            h.schema
                        )));
                    }
                    t.header = h;
                    have_header = true;
                }
                Record::Header(_) => {
                    return Err(Error::input(format!("{name}:{}: a second header", i + 1)));
                }
                _ if !have_header => {
                    return Err(Error::input(format!(
                        "{name}:{}: the first line must be the header",
                        i + 1
                    )));
                }
                _ if t.outcome.is_some() => {
                    return Err(Error::input(format!(
                        "{name}:{}: a record after the outcome (the outcome is the last line)",
                        i + 1
                    )));
                }
                Record::Event(e) => t.events.push(e),
                Record::Outcome(o) => t.outcome = Some(o),
            }
        }
        if !have_header {
            return Err(Error::input(format!("{name}: empty transcript")));
        }
        Ok(t)
    }

    /// Writes the transcript as JSON Lines.
    pub fn write(&self, path: &Path) -> Result<()> {
        let mut out = Vec::new();
        self.write_to(&mut out)
            .map_err(|e| Error::io(path.display(), e))?;
        crate::output::write_file(path, &out)
    }

    /// Writes the transcript to any writer.
    pub fn write_to(&self, w: &mut impl Write) -> std::io::Result<()> {
        write_record(w, &Record::Header(self.header.clone()))?;
        for e in &self.events {
            write_record(w, &Record::Event(e.clone()))?;
        }
        if let Some(o) = &self.outcome {
            write_record(w, &Record::Outcome(o.clone()))?;
        }
        Ok(())
    }
}

/// The transcripts (`*.jsonl`) under a directory, recursively, sorted by
/// path; or the one file given.
pub fn transcript_files(dir: &Path) -> Result<Vec<PathBuf>> {
    if dir.is_file() {
        return Ok(vec![dir.to_path_buf()]);
    }
    let mut files = vec![];
    for entry in walkdir::WalkDir::new(dir).sort_by_file_name() {
        let entry = entry.map_err(|e| {
            let at = e.path().unwrap_or(dir).display().to_string();
            Error::io(at, std::io::Error::other(e))
        })?;
        let p = entry.path();
        if entry.file_type().is_file() && p.extension().and_then(|e| e.to_str()) == Some("jsonl") {
            files.push(p.to_path_buf());
        }
    }
    Ok(files)
}

/// The paths of a variant record's files, each changed by `f` (made
/// relative to a transcript's or a run's directory).
pub fn rebase_variant(record: &mut serde_json::Value, f: impl Fn(&str) -> String) {
    for key in ["prefix", "format"] {
        if let Some(serde_json::Value::String(p)) =
            record.get_mut(key).and_then(|x| x.get_mut("path"))
        {
            *p = f(p);
        }
    }
}

/// `target` as a path relative to `dir` (both taken from the working
/// directory when relative): what a header records so that the file is found
/// from the transcript's own directory. Falls back to the absolute path.
pub fn relative_path(target: &Path, dir: &Path) -> String {
    let (Ok(t), Ok(d)) = (std::path::absolute(target), std::path::absolute(dir)) else {
        return target.display().to_string();
    };
    let (t, d) = (crate::spec::normalize(&t), crate::spec::normalize(&d));
    let common = t
        .components()
        .zip(d.components())
        .take_while(|(a, b)| a == b)
        .count();
    if common == 0 {
        return t.display().to_string();
    }
    let mut rel = PathBuf::new();
    for _ in d.components().skip(common) {
        rel.push("..");
    }
    for c in t.components().skip(common) {
        rel.push(c);
    }
    rel.display().to_string()
}

/// Where a header's task file is: relative to the transcript's directory
/// (what this version records), else relative to the working directory (what
/// older versions recorded), else as written. The second value lists where
/// it was looked for, for the error when it is in none of them.
pub fn resolve_recorded(path: &str, transcript: Option<&Path>) -> (PathBuf, Vec<PathBuf>) {
    let written = Path::new(path);
    let mut tried = vec![];
    if written.is_relative()
        && let Some(dir) = transcript.and_then(Path::parent)
    {
        let p = crate::spec::normalize(&dir.join(written));
        if p.is_file() {
            return (p, tried);
        }
        tried.push(p);
    }
    // Older versions recorded the path as given on the command line.
    let legacy = !written.starts_with("..");
    let p = crate::spec::normalize(written);
    if (legacy && p.is_file()) || tried.is_empty() {
        return (p, tried);
    }
    if legacy {
        tried.push(p.clone());
    }
    (p, tried)
}

/// A transcript a directory command left out, and why.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Skipped {
    /// The file.
    pub path: String,
    /// Why.
    pub reason: String,
}

/// Writes one record as a JSON line.
pub fn write_record(w: &mut impl Write, rec: &Record) -> std::io::Result<()> {
    serde_json::to_writer(&mut *w, rec)?;
    w.write_all(b"\n")
}

/// `blake3:` and the hex BLAKE3 hash of a prompt (fast: it runs at every step).
pub fn prompt_hash(text: &str) -> String {
    format!("blake3:{}", blake3::hash(text.as_bytes()).to_hex())
}

pub use crate::spec::inputs::sha256_hex;

/// The file that names what a run directory holds (see `eval::manifest`).
pub const MANIFEST: &str = "manifest.json";

/// The run directory a transcript belongs to: the nearest directory above
/// it (at most a few levels) with a manifest and a store of inputs.
pub fn run_dir_of(transcript: &Path) -> Option<PathBuf> {
    transcript
        .parent()?
        .ancestors()
        .take(6)
        .find(|d| d.join(MANIFEST).is_file() && d.join(STORE).is_dir())
        .map(Path::to_path_buf)
}

/// The files a recording was made from, as a loader reads them back: each
/// at its recorded path (relative to the transcript's directory), from the
/// run's store of inputs when the transcript is in a run directory, else
/// from the path itself, and only with the recorded content. `None` for a
/// transcript that names no inputs (made by an older version).
pub fn recorded_inputs(transcript: &Path, header: &Header) -> Option<Recorded> {
    if header.inputs.is_empty() {
        return None;
    }
    let dir = transcript.parent().unwrap_or(Path::new(""));
    let store = run_dir_of(transcript).map(|d| d.join(STORE));
    let mut r = Recorded::new();
    for f in &header.inputs {
        let at = crate::spec::normalize(&dir.join(&f.path));
        let mut places = vec![];
        if let Some(s) = &store
            && crate::spec::inputs::is_sha256(&f.sha256)
        {
            places.push(crate::spec::inputs::blob(s, &f.sha256));
        }
        places.push(at.clone());
        r.add(at, f.sha256.clone(), places);
    }
    Some(r)
}

/// Why an episode ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EndReason {
    /// The planner (or a flow condition) stopped.
    Stop,
    /// The goal was reached (a flow `end goal_reached`).
    GoalReached,
    /// The step bound ran out.
    MaxSteps,
    /// The planner kept writing lines no pattern matches.
    Invalid,
    /// The planner failed (server errors after all attempts).
    PlannerError,
    /// A built-in planner's search ended without a plan (its budget ran
    /// out, or no plan exists); the detail gives the reason and the numbers.
    PlannerGaveUp,
    /// The environment failed.
    EnvError,
    /// Something the spec computes failed at run time (a guard, a condition
    /// or a render on this episode's values); the detail says what.
    SpecError,
    /// The user interrupted the run.
    Interrupted,
}

/// The three classes of outcome every count keeps apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutcomeClass {
    /// The episode ran and the goal holds at its end.
    Success,
    /// The episode ran and the goal does not hold at its end (the planner
    /// stopped, the steps ran out, or it kept writing invalid lines).
    Failure,
    /// The episode did not run to an end of its own: the planner, the env
    /// or the spec failed, a built-in planner gave up, or the user
    /// interrupted. Never counted in a success rate.
    Error,
}

impl OutcomeClass {
    /// The class as written.
    pub fn name(self) -> &'static str {
        match self {
            OutcomeClass::Success => "success",
            OutcomeClass::Failure => "failure",
            OutcomeClass::Error => "error",
        }
    }
}

impl Outcome {
    /// Success, failure or error: an error end reason is an error whatever
    /// the goal says.
    pub fn class(&self) -> OutcomeClass {
        if self.reason.is_error() {
            OutcomeClass::Error
        } else if self.success {
            OutcomeClass::Success
        } else {
            OutcomeClass::Failure
        }
    }
}

impl EndReason {
    /// True for the reasons that end an episode in the error class: what
    /// ended it was not the planner's play but a failure (or the user).
    pub fn is_error(self) -> bool {
        matches!(
            self,
            EndReason::PlannerError
                | EndReason::PlannerGaveUp
                | EndReason::EnvError
                | EndReason::SpecError
                | EndReason::Interrupted
        )
    }

    /// Reasons a flow's `end` statement may name.
    pub const FLOW: [EndReason; 3] = [EndReason::Stop, EndReason::GoalReached, EndReason::MaxSteps];

    /// The reason as written.
    pub fn name(self) -> &'static str {
        match self {
            EndReason::Stop => "stop",
            EndReason::GoalReached => "goal_reached",
            EndReason::MaxSteps => "max_steps",
            EndReason::Invalid => "invalid",
            EndReason::PlannerError => "planner_error",
            EndReason::PlannerGaveUp => "planner_gave_up",
            EndReason::EnvError => "env_error",
            EndReason::SpecError => "spec_error",
            EndReason::Interrupted => "interrupted",
        }
    }
}
