//! Replaying recorded episodes against the current specs: the planner's
//! recorded completions drive the same flow again, with feedback either from
//! the recording (`--env recorded`: checks prompts and parsers) or from the
//! environment re-run from the recorded seed (`--env live`: also feedback and
//! outcome). The first divergence is reported with a unified diff. Forking
//! replays the first K steps and hands the rest to another planner.

mod compare;
pub mod diff;
mod picture;
mod recorded;

use crate::compile::{CompiledTask, Compiler};
use crate::env::Environment;
use crate::error::{Error, Result};
use crate::planner::{Completion, PlanRequest, Planner, PlannerError};
pub use crate::record::Skipped;
use crate::record::{Event, Outcome, Transcript, resolve_recorded, sha256_hex};
use crate::run::sink::{Memory, Sink};
use crate::spec::Spanned;
use crate::spec::types::{Backend, VariantSpec};
pub use compare::{Divergence, What, compare};
pub use picture::{picture_at, pictures};
pub use recorded::{RecordedEnv, RecordedHuman, RecordedPlanner};
use serde::Serialize;
use serde_json::Value as Json;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Where feedback comes from in a replay.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvMode {
    /// From the recording: checks the prompt format and the parsers.
    Recorded,
    /// From the environment re-run with the recorded seed.
    Live,
}

/// The result of replaying one episode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReplayReport {
    /// The transcript.
    pub path: String,
    /// The environment mode.
    pub env: &'static str,
    /// Nothing differed.
    pub identical: bool,
    /// Events compared.
    pub events: usize,
    /// The first divergence.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub divergence: Option<Divergence>,
}

impl ReplayReport {
    /// The report as text: `identical`, or the divergence and its diff.
    pub fn text(&self) -> String {
        match &self.divergence {
            None => "identical\n".to_string(),
            Some(d) => {
                let at = match (&d.node, &d.kind) {
                    (Some(n), Some(k)) => format!(", node {n} ({k})"),
                    (None, Some(k)) => format!(" ({k})"),
                    _ => String::new(),
                };
                let mut s = format!(
                    "diverged at step {}{at}: {} differs\n{}\n",
                    d.step,
                    d.what.name(),
                    d.message
                );
                if !d.diff.is_empty() {
                    s.push_str(&d.diff);
                    if !d.diff.ends_with('\n') {
                        s.push('\n');
                    }
                }
                s
            }
        }
    }
}

/// Which spec files a recording is replayed against.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Against {
    /// The files it was made from: the run's copies of them, or the files
    /// at their recorded paths while their content is unchanged.
    Recorded,
    /// The spec files as they are now under this folder: each recorded
    /// path's part below its own folder of the same name (`specs/`),
    /// found under this one.
    Specs(PathBuf),
    /// This task file instead of the recorded one.
    Task(PathBuf),
}

impl Against {
    /// What a replay against these files is, in words.
    pub fn describe(&self) -> String {
        match self {
            Against::Recorded => "against the files it was recorded with".into(),
            Against::Specs(d) => format!("against the specs in {} as they are now", d.display()),
            Against::Task(t) => format!("against the task {}", t.display()),
        }
    }

    /// The task is the recorded one (not a stand-in), so a changed task
    /// file or prefix is itself a difference.
    pub fn same_specs(&self) -> bool {
        !matches!(self, Against::Task(_))
    }
}

/// The variant a transcript's header records, as a suite would give it:
/// its files where `against` reads them (the recorded paths are relative
/// to the transcript's directory), its overrides, env parameters and
/// planner fields as recorded.
fn recorded_variant(t: &Transcript, at: &Path, against: &Against) -> VariantSpec {
    let v = t.header.variant.as_ref();
    let span = crate::source::Span::new(crate::source::FileId(0), 0, 0);
    let dir = at.parent().unwrap_or(Path::new(""));
    let file = |key: &str| -> Option<Spanned<String>> {
        let x = v?.get(key)?;
        if let Some(word) = x.as_str() {
            return Some(Spanned::new(span, word.to_string()));
        }
        let p = crate::spec::normalize(&dir.join(x.get("path")?.as_str()?));
        let p = match against {
            Against::Specs(specs) => reroot(&p, specs).unwrap_or(p),
            _ => p,
        };
        Some(Spanned::new(span, p.display().to_string()))
    };
    // Overrides, env parameters and planner fields as a node, as the suite
    // wrote them (positions aside).
    let written: serde_json::Map<String, serde_json::Value> =
        ["overrides", "env_params", "planner"]
            .iter()
            .filter_map(|k| Some((k.to_string(), v?.get(*k)?.clone())))
            .collect();
    let node = crate::spec::json_node(&serde_json::Value::Object(written), span);
    VariantSpec {
        feedback: v
            .and_then(|v| v.get("feedback"))
            .and_then(|f| f.as_array())
            .map(|a| {
                a.iter()
                    .filter_map(|c| c.as_str())
                    .map(|c| Spanned::new(span, c.to_string()))
                    .collect()
            }),
        disturbances: v
            .and_then(|v| v.get("disturbances"))
            .and_then(|d| d.as_bool()),
        prefix: file("prefix"),
        format: file("format"),
        overrides: node
            .get("overrides")
            .and_then(|n| crate::spec::de::from_node(n).ok()),
        env_params: v
            .and_then(|v| v.get("env_params"))
            .and_then(|p| p.as_object())
            .cloned(),
        planner: v
            .and_then(|v| v.get("planner"))
            .and_then(|p| p.as_object())
            .cloned(),
        node: Some(node),
        written_in: None,
    }
}

/// The task of a recording at `at`, compiled now with its recorded variant,
/// from the files `against` says.
pub fn task_of(t: &Transcript, at: &Path, against: &Against) -> Result<CompiledTask> {
    let (mut c, path) = task_source(t, at, against)?;
    c.compile_task_with(&path, None, &recorded_variant(t, at, against))
}

/// The compiler (its loader reading the right files) and the task path to
/// compile for a recording.
fn task_source(t: &Transcript, at: &Path, against: &Against) -> Result<(Compiler, PathBuf)> {
    let recorded = || {
        t.header.task.as_ref().ok_or_else(|| {
            Error::input(
                "the transcript names no task (imported transcripts cannot be replayed); pass --task",
            )
        })
    };
    match against {
        Against::Task(p) => Ok((Compiler::new(), p.clone())),
        Against::Specs(dir) => {
            let task = recorded()?;
            let (path, _) = resolve_recorded(&task.path, Some(at));
            let now = reroot(&path, dir).ok_or_else(|| {
                Error::input(format!(
                    "the recorded task `{}` is not under a folder named `{}`, so it has no place in {}; pass --task FILE",
                    path.display(),
                    dir.file_name().map(|n| n.to_string_lossy()).unwrap_or_default(),
                    dir.display()
                ))
            })?;
            Ok((Compiler::new(), now))
        }
        Against::Recorded => {
            let task = recorded()?;
            if let Some(inputs) = crate::record::recorded_inputs(at, &t.header) {
                let dir = at.parent().unwrap_or(Path::new(""));
                let path = crate::spec::normalize(&dir.join(&task.path));
                return Ok((Compiler::with_recorded(inputs), path));
            }
            // Made by an older version: only the task file has a hash.
            let path = recorded_task_path(t, Some(at))?;
            let text = crate::source::read_text(&path, crate::source::MAX_SPEC_BYTES)
                .map_err(|e| Error::read(&path, &e))?;
            let now = sha256_hex(text.as_bytes());
            if now != task.sha256 {
                return Err(Error::input(format!(
                    "the task file {} changed since the recording (sha256 {} -> {}) and the transcript names no copy of it; \
                     replay against the files as they are now with --specs DIR or --task FILE",
                    path.display(),
                    crate::spec::inputs::short(&task.sha256),
                    crate::spec::inputs::short(&now)
                )));
            }
            Ok((Compiler::new(), path))
        }
    }
}

/// Where the recorded task file is now, or an error saying where it was looked for.
fn recorded_task_path(t: &Transcript, at: Option<&Path>) -> Result<PathBuf> {
    let Some(task) = &t.header.task else {
        return Err(Error::input(
            "the transcript names no task (imported transcripts cannot be replayed); pass --task",
        ));
    };
    let (path, tried) = resolve_recorded(&task.path, at);
    if path.is_file() {
        return Ok(path);
    }
    let places: Vec<String> = tried.iter().map(|p| p.display().to_string()).collect();
    Err(Error::input(format!(
        "the recorded task `{}` is not at {} (the header's path is relative to the transcript's directory); pass --task FILE",
        task.path,
        if places.is_empty() {
            path.display().to_string()
        } else {
            places.join(" nor at ")
        }
    )))
}

/// `recorded` moved under `specs`: its part below the last folder of the
/// same name as `specs`.
fn reroot(recorded: &Path, specs: &Path) -> Option<PathBuf> {
    let marker = specs.file_name()?;
    let parts: Vec<_> = recorded.components().collect();
    let at = parts
        .iter()
        .rposition(|c| matches!(c, std::path::Component::Normal(n) if *n == marker))?;
    let mut out = specs.to_path_buf();
    for c in &parts[at + 1..] {
        out.push(c);
    }
    Some(out)
}

/// The compiled task of every recording of a directory, compiled once per
/// task file, variant and set of inputs.
pub struct Tasks {
    against: Against,
    /// One compiler per set of recorded inputs (a run has one, or one per
    /// forced resume).
    compilers: HashMap<String, Compiler>,
    by_key: HashMap<String, std::result::Result<CompiledTask, String>>,
}

impl Tasks {
    /// Compiles from the files `against` says.
    pub fn new(against: Against) -> Tasks {
        Tasks {
            against,
            compilers: HashMap::new(),
            by_key: HashMap::new(),
        }
    }

    /// What tells two recordings' tasks apart: the task, where it was
    /// recorded from, the variant and the inputs.
    pub fn key(t: &Transcript, at: &Path) -> String {
        let inputs: Vec<&str> = t.header.inputs.iter().map(|f| f.sha256.as_str()).collect();
        format!(
            "{:?}|{:?}|{:?}|{}",
            t.header.task.as_ref().map(|x| (&x.path, &x.sha256)),
            at.parent(),
            t.header.variant,
            inputs.join(",")
        )
    }

    /// Every task compiled so far, by [`Tasks::key`].
    pub fn into_compiled(self) -> HashMap<String, std::result::Result<CompiledTask, String>> {
        self.by_key
    }

    /// The task of the recording at `at`, or why it cannot be compiled.
    pub fn of(&mut self, t: &Transcript, at: &Path) -> std::result::Result<&CompiledTask, String> {
        let inputs: Vec<&str> = t.header.inputs.iter().map(|f| f.sha256.as_str()).collect();
        let inputs = inputs.join(",");
        let key = Tasks::key(t, at);
        if !self.by_key.contains_key(&key) {
            let compiled = task_source(t, at, &self.against).and_then(|(fresh, path)| {
                // The recorded inputs are read relative to each transcript;
                // the current files are one set.
                let set = match self.against {
                    Against::Recorded => format!("{inputs}|{:?}", at.parent()),
                    _ => String::new(),
                };
                let c = self.compilers.entry(set).or_insert(fresh);
                c.compile_task_with(&path, None, &recorded_variant(t, at, &self.against))
            });
            let compiled = compiled.map_err(|e| {
                e.to_string()
                    .trim_start_matches("error: ")
                    .trim()
                    .to_string()
            });
            self.by_key.insert(key.clone(), compiled);
        }
        match self.by_key.get(&key) {
            Some(Ok(task)) => Ok(task),
            Some(Err(e)) => Err(e.clone()),
            None => Err("the task was not compiled".into()),
        }
    }
}

/// Replays one recorded episode. With `same_specs`, the task is the recorded
/// one (not a `--task` stand-in), so a changed task file or few-shot prefix
/// is itself a difference even when every event comes out the same.
pub fn replay(
    task: &CompiledTask,
    recorded: &Transcript,
    mode: EnvMode,
    path: &str,
    same_specs: bool,
) -> Result<ReplayReport> {
    let seed = recorded
        .header
        .seed
        .ok_or_else(|| Error::input(format!("{path}: the transcript has no seed")))?;
    if !recorded.is_complete() {
        return Err(Error::input(format!(
            "{path}: the transcript has no outcome (the episode did not finish); there is nothing whole to replay"
        )));
    }
    let (events, outcome) = run_again(task, recorded, mode, seed)?;
    let fmt = &task.format.format;
    let mut divergence = compare(fmt, recorded, &events, Some(&outcome), &fmt.prefix)
        .or_else(|| same_specs.then(|| spec_change(task, recorded)).flatten());
    if let Some(d) = divergence.as_mut()
        && mode == EnvMode::Live
        && d.what == What::Feedback
        && task.env.spec.backend == Backend::Process
    {
        d.message.push_str(
            "\nhint: a process env must answer the same seed and the same actions the same way \
             (docs/process-env.md); this one answered differently now than when it was recorded",
        );
    }
    Ok(ReplayReport {
        path: path.to_string(),
        env: if mode == EnvMode::Live {
            "live"
        } else {
            "recorded"
        },
        identical: divergence.is_none(),
        events: recorded.events.len(),
        divergence,
    })
}

/// The recording's completions (and, in recorded mode, its feedback) through
/// the interpreter again: the events and outcome it makes now.
fn run_again(
    task: &CompiledTask,
    recorded: &Transcript,
    mode: EnvMode,
    seed: u64,
) -> Result<(Vec<Event>, Outcome)> {
    let mut planner = RecordedPlanner::new(recorded);
    let mut human = RecordedHuman::new(recorded, task);
    let mut sink = Memory::default();
    let env: Option<crate::run::EnvMaker> = match mode {
        // The feedback as recorded; the world from a live env stepped
        // alongside (not a process env's: its program may be gone).
        EnvMode::Recorded => Some(Box::new(move |scene: &crate::env::scene::Scene| {
            let env = if task.env.spec.backend == Backend::Process {
                RecordedEnv::new(recorded, scene.world(task.env.vocab.clone()))
            } else {
                let live = task.open_env(scene, seed);
                RecordedEnv::with_shadow(recorded, live)
            };
            Box::new(env) as Box<dyn Environment>
        })),
        EnvMode::Live => None,
    };
    let setup = crate::run::Setup {
        planner_record: Json::Null,
        variant: None,
        env,
    };
    let outcome =
        crate::run::run_episode_with(task, seed, &mut planner, &mut human, &mut sink, setup)?;
    let events = sink
        .records
        .into_iter()
        .filter_map(|r| match r {
            crate::record::Record::Event(e) => Some(e),
            _ => None,
        })
        .collect();
    Ok((events, outcome))
}

/// The prompts the planner saw in a recorded episode, in order, made
/// again by replaying it against its recorded feedback.
pub fn prompts(task: &CompiledTask, recorded: &Transcript) -> Result<Vec<String>> {
    struct Capturing<'t> {
        inner: RecordedPlanner,
        prompts: &'t mut Vec<String>,
    }
    impl Planner for Capturing<'_> {
        fn complete(&mut self, req: &PlanRequest) -> std::result::Result<Completion, PlannerError> {
            self.prompts.push(req.prompt.to_string());
            self.inner.complete(req)
        }
    }
    let seed = recorded
        .header
        .seed
        .ok_or_else(|| Error::input("the transcript has no seed"))?;
    let mut prompts = vec![];
    let mut planner = Capturing {
        inner: RecordedPlanner::new(recorded),
        prompts: &mut prompts,
    };
    let mut human = RecordedHuman::new(recorded, task);
    let mut sink = Memory::default();
    let vocab = task.env.vocab.clone();
    let setup = crate::run::Setup {
        planner_record: Json::Null,
        variant: None,
        env: Some(Box::new(move |scene: &crate::env::scene::Scene| {
            Box::new(RecordedEnv::new(recorded, scene.world(vocab))) as Box<dyn Environment>
        })),
    };
    crate::run::run_episode_with(task, seed, &mut planner, &mut human, &mut sink, setup)?;
    Ok(prompts)
}

/// The task file or the few-shot prefix is not the one recorded.
fn spec_change(task: &CompiledTask, recorded: &Transcript) -> Option<Divergence> {
    let short = |h: &str| h.chars().take(12).collect::<String>();
    let h = &recorded.header;
    let mut changes = vec![];
    if let Some(f) = &h.task
        && f.sha256 != task.sha256
    {
        changes.push(format!(
            "the task file {} changed since the recording (sha256 {} -> {})",
            task.path.display(),
            short(&f.sha256),
            short(&task.sha256)
        ));
    }
    let prefix_now = sha256_hex(task.format.format.prefix.as_bytes());
    if let Some(p) = &h.prefix_sha256
        && *p != prefix_now
    {
        changes.push(format!(
            "the few-shot prefix changed since the recording (sha256 {} -> {})",
            short(p),
            short(&prefix_now)
        ));
    }
    if changes.is_empty() {
        return None;
    }
    Some(Divergence {
        step: 0,
        node: None,
        kind: None,
        what: What::Spec,
        message: format!(
            "every event replays the same, but {}",
            changes.join(", and ")
        ),
        diff: String::new(),
    })
}

/// Replays the first `k` steps of an episode with its recorded completions and
/// continues live from there with `planner`; the new episode goes to `sink`.
pub fn fork(
    task: &CompiledTask,
    recorded: &Transcript,
    k: u32,
    planner: &mut dyn Planner,
    planner_record: Json,
    sink: &mut dyn Sink,
) -> Result<Outcome> {
    let seed = recorded
        .header
        .seed
        .ok_or_else(|| Error::input("the transcript has no seed"))?;
    let mut forked = Fork {
        recorded: RecordedPlanner::until_step(recorded, k),
        then: planner,
    };
    let mut human = crate::run::human::Scripted::new(&task.human);
    let setup = crate::run::Setup {
        planner_record: serde_json::json!({ "fork": { "at_step": k, "planner": planner_record } }),
        variant: recorded.header.variant.clone(),
        env: None,
    };
    crate::run::run_episode_with(task, seed, &mut forked, &mut human, sink, setup)
}

/// The recorded completions first, then another planner.
struct Fork<'a> {
    recorded: RecordedPlanner,
    then: &'a mut dyn Planner,
}

impl Planner for Fork<'_> {
    fn complete(&mut self, req: &PlanRequest) -> std::result::Result<Completion, PlannerError> {
        if self.recorded.is_empty() {
            self.then.complete(req)
        } else {
            self.recorded.complete(req)
        }
    }
    fn score(
        &mut self,
        req: &PlanRequest,
        options: &[String],
    ) -> std::result::Result<(Vec<f64>, Completion), PlannerError> {
        self.then.score(req, options)
    }
    fn scoring(&self) -> bool {
        self.recorded.is_empty() && self.then.scoring()
    }
    fn reset(&mut self) {
        self.then.reset();
    }
}

/// Episodes that diverged the same way: the same `what` at the same kind.
#[derive(Clone, Debug, Serialize)]
pub struct Group {
    /// What diverged (`prompt`, `parse`, `feedback`, `flow`, `outcome`).
    pub what: String,
    /// The event kind it diverged at (`end` for the outcome).
    pub kind: String,
    /// How many episodes.
    pub count: usize,
    /// One of them.
    pub example: String,
}

/// Divergences of a directory of transcripts, grouped.
#[derive(Clone, Debug, Serialize)]
pub struct RunReport {
    /// Transcripts replayed.
    pub episodes: usize,
    /// Identical ones.
    pub identical: usize,
    /// Diverged, by what and where, largest group first.
    pub groups: Vec<Group>,
    /// Every divergent episode.
    pub diverged: Vec<ReplayReport>,
    /// Files that could not be replayed (incomplete, unreadable, no task), and why.
    pub skipped: Vec<Skipped>,
}

impl RunReport {
    /// The report as text.
    pub fn text(&self) -> String {
        let mut s = format!(
            "{} episodes: {} identical, {} diverged",
            self.episodes,
            self.identical,
            self.episodes - self.identical
        );
        if !self.skipped.is_empty() {
            s.push_str(&format!(", {} skipped", self.skipped.len()));
        }
        s.push('\n');
        for g in &self.groups {
            s.push_str(&format!(
                "  {:>5}  {} at `{}`  (e.g. {})\n",
                g.count, g.what, g.kind, g.example
            ));
        }
        for k in &self.skipped {
            s.push_str(&format!("  skipped {}: {}\n", k.path, k.reason));
        }
        s
    }

    /// Every episode replayed identical and none was left out.
    pub fn all_identical(&self) -> bool {
        self.identical == self.episodes && self.skipped.is_empty()
    }
}

/// Replays every transcript under a directory against the files `against`
/// says (tasks compiled once per task file, variant and inputs). Files
/// that cannot be replayed are skipped and listed; `.partial` files
/// (episodes still running, or killed) are not transcripts.
pub fn replay_dir(dir: &Path, mode: EnvMode, against: &Against) -> Result<RunReport> {
    let files = crate::record::transcript_files(dir)?;
    let mut tasks = Tasks::new(against.clone());
    let mut reports = vec![];
    let mut skipped = vec![];
    for f in &files {
        let shown = f.display().to_string();
        let skip = |reason: String| Skipped {
            path: shown.clone(),
            reason,
        };
        let t = match Transcript::read(f) {
            Ok(t) if t.is_complete() => t,
            Ok(_) => {
                skipped.push(skip("no outcome: the episode did not finish".into()));
                continue;
            }
            Err(e) => {
                skipped.push(skip(
                    e.to_string().trim_start_matches("error: ").to_string(),
                ));
                continue;
            }
        };
        match tasks.of(&t, f) {
            Ok(ct) => reports.push(replay(ct, &t, mode, &shown, against.same_specs())?),
            Err(why) => skipped.push(skip(why)),
        }
    }
    let mut groups: Vec<Group> = vec![];
    for r in reports.iter().filter(|r| !r.identical) {
        let Some(d) = &r.divergence else { continue };
        let what = d.what.name().to_string();
        let kind = d.kind.clone().unwrap_or_else(|| "end".into());
        match groups.iter_mut().find(|g| g.what == what && g.kind == kind) {
            Some(g) => g.count += 1,
            None => groups.push(Group {
                what,
                kind,
                count: 1,
                example: r.path.clone(),
            }),
        }
    }
    groups.sort_by(|a, b| b.count.cmp(&a.count).then(a.what.cmp(&b.what)));
    Ok(RunReport {
        episodes: reports.len(),
        identical: reports.iter().filter(|r| r.identical).count(),
        groups,
        diverged: reports.into_iter().filter(|r| !r.identical).collect(),
        skipped,
    })
}
