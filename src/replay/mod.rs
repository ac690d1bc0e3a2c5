//! Replaying recorded episodes against the current specs: the planner's
//! recorded completions drive the same flow again, with feedback either from
//! the recording (`--env recorded`: checks prompts and parsers) or from the
//! environment re-run from the recorded seed (`--env live`: also feedback and
//! outcome). The first divergence is reported with a unified diff. Forking
//! replays the first K steps and hands the rest to another planner.

pub mod diff;
mod picture;

use crate::compile::{CompiledTask, Compiler};
use crate::env::world::World;
use crate::env::{ActResult, Action, Environment, ObserveContext};
use crate::error::{Error, Result};
use crate::planner::{Completion, PlanRequest, Planner, PlannerError};
use crate::prompt::format::{Format, TextBuilder};
use crate::record::{ACT, Event, INVALID, Outcome, Transcript};
use crate::run::human::{Human, Remark};
use crate::run::sink::{Memory, Sink};
use crate::spec::Spanned;
use crate::spec::types::VariantSpec;
pub use picture::picture_at;
use serde::Serialize;
use serde_json::{Map, Value as Json};
use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};

/// Where feedback comes from in a replay.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvMode {
    /// From the recording: checks the prompt format and the parsers.
    Recorded,
    /// From the environment re-run with the recorded seed.
    Live,
}

/// What diverged first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum What {
    /// The text the planner saw (a line's rendering, the prefix, the template).
    Prompt,
    /// A completion parsed into a different event.
    Parse,
    /// The environment or a human gave different feedback.
    Feedback,
    /// The episode went through a different sequence of nodes.
    Flow,
    /// It ended differently.
    Outcome,
}

impl What {
    /// The name as printed.
    pub fn name(self) -> &'static str {
        match self {
            What::Prompt => "prompt",
            What::Parse => "parse",
            What::Feedback => "feedback",
            What::Flow => "flow",
            What::Outcome => "outcome",
        }
    }
}

/// The first place a replay differs from its recording.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Divergence {
    /// The step.
    pub step: u32,
    /// The graph node (recorded).
    pub node: Option<String>,
    /// The event kind (recorded).
    pub kind: Option<String>,
    /// What diverged.
    pub what: What,
    /// In words.
    pub message: String,
    /// A unified diff, recorded (-) against replayed (+).
    pub diff: String,
}

/// The result of replaying one episode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Report {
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

impl Report {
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

/// Completions from a recording, in order.
pub struct RecordedPlanner {
    completions: VecDeque<String>,
}

impl RecordedPlanner {
    /// The completions of a recording's planner-written events.
    pub fn new(t: &Transcript) -> RecordedPlanner {
        RecordedPlanner::until_step(t, u32::MAX)
    }

    /// The completions of the planner-written events up to step `k`.
    pub fn until_step(t: &Transcript, k: u32) -> RecordedPlanner {
        RecordedPlanner {
            completions: t
                .events
                .iter()
                .filter(|e| e.step <= k)
                .filter_map(|e| e.plan.as_ref().map(|p| p.completion.clone()))
                .collect(),
        }
    }

    /// No recorded completion is left.
    pub fn is_empty(&self) -> bool {
        self.completions.is_empty()
    }
}

impl Planner for RecordedPlanner {
    fn complete(&mut self, _req: &PlanRequest) -> std::result::Result<Completion, PlannerError> {
        match self.completions.pop_front() {
            Some(text) => Ok(Completion {
                text,
                attempts: 1,
                cache_hits: 1,
                ..Completion::default()
            }),
            None => Err(PlannerError("the recording has no more completions".into())),
        }
    }
}

/// Feedback and action results from a recording.
pub struct RecordedEnv {
    world: World,
    feedback: HashMap<String, VecDeque<Map<String, Json>>>,
    acts: VecDeque<ActResult>,
}

impl RecordedEnv {
    /// The env of a recording, starting from the scene's world.
    pub fn new(t: &Transcript, world: World) -> RecordedEnv {
        let mut feedback: HashMap<String, VecDeque<Map<String, Json>>> = HashMap::new();
        let mut acts = VecDeque::new();
        for e in &t.events {
            if e.kind == ACT {
                // Unknown fields (the skill and its arguments) are ignored.
                let r = serde_json::from_value(Json::Object(e.data.clone()));
                acts.push_back(r.unwrap_or_default());
            } else if e.plan.is_none() {
                feedback
                    .entry(e.kind.clone())
                    .or_default()
                    .push_back(e.data.clone());
            }
        }
        RecordedEnv {
            world,
            feedback,
            acts,
        }
    }
}

impl Environment for RecordedEnv {
    fn world(&self) -> &World {
        &self.world
    }
    fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }
    fn execute(&mut self, _a: &Action) -> std::result::Result<ActResult, String> {
        self.acts
            .pop_front()
            .ok_or_else(|| "the recording has no more actions".to_string())
    }
    fn observe(
        &mut self,
        channel: &str,
        _ctx: &ObserveContext,
    ) -> std::result::Result<Map<String, Json>, String> {
        self.feedback
            .get_mut(channel)
            .and_then(VecDeque::pop_front)
            .ok_or_else(|| format!("the recording has no more `{channel}` feedback"))
    }
    fn successors(&self, _w: &World) -> Vec<(Action, World)> {
        vec![]
    }
    fn model(&self, w: &World, _a: &Action) -> std::result::Result<World, String> {
        Ok(w.clone())
    }
    fn affordance(&self, _a: &Action) -> f64 {
        1.0
    }
}

/// A human answering and interjecting as recorded.
pub struct RecordedHuman {
    answers: VecDeque<String>,
    remarks: HashMap<u32, VecDeque<String>>,
    goals: HashMap<u32, usize>,
}

impl RecordedHuman {
    /// The human of a recording; interjection goals come from the task's script.
    pub fn new(t: &Transcript, task: &CompiledTask) -> RecordedHuman {
        let mut remarks: HashMap<u32, VecDeque<String>> = HashMap::new();
        for e in t.events.iter().filter(|e| e.kind == "interjection") {
            if let Some(u) = e.data.get("utterance").and_then(|v| v.as_str()) {
                remarks.entry(e.step).or_default().push_back(u.to_string());
            }
        }
        RecordedHuman {
            answers: t
                .events
                .iter()
                .filter(|e| e.kind == "answer")
                .filter_map(|e| {
                    e.data
                        .get("answer")
                        .and_then(|v| v.as_str())
                        .map(str::to_string)
                })
                .collect(),
            remarks,
            goals: task
                .human
                .interjections
                .iter()
                .enumerate()
                .filter(|(_, i)| i.goal.is_some())
                .map(|(k, i)| (i.at_step, k))
                .collect(),
        }
    }
}

impl Human for RecordedHuman {
    fn answer(&mut self, _q: &str) -> Result<String> {
        Ok(self.answers.pop_front().unwrap_or_default())
    }
    fn remark(&mut self, step: u32) -> Result<Option<Remark>> {
        Ok(self
            .remarks
            .get_mut(&step)
            .and_then(VecDeque::pop_front)
            .map(|say| Remark {
                say,
                goal: self.goals.get(&step).copied(),
            }))
    }
}

/// The task of a recording, compiled now (with `task` instead, if given, and its recorded variant).
pub fn task_of(c: &mut Compiler, t: &Transcript, task: Option<&Path>) -> Result<CompiledTask> {
    let path = match task {
        Some(p) => p.to_path_buf(),
        None => PathBuf::from(&t.header.task.as_ref().ok_or_else(|| Error::input("the transcript names no task (imported transcripts cannot be replayed); pass --task"))?.path),
    };
    let v = t.header.variant.as_ref();
    let span = crate::source::Span::new(crate::source::FileId(0), 0, 0);
    let variant = VariantSpec {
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
    };
    c.compile_task_with(&path, None, &variant)
}

/// The episode text of events as they were rendered (their `text` fields), laid out by `fmt`.
fn history(fmt: &Format, events: &[Event]) -> String {
    let mut tb = TextBuilder::new(fmt);
    for e in events.iter().filter(|e| !e.silent && e.kind != ACT) {
        tb.push_text(fmt.event_layout(e), &e.text, e.gap);
    }
    tb.text + "\n"
}

fn unified(a: &str, b: &str) -> String {
    similar::TextDiff::from_lines(a, b)
        .unified_diff()
        .context_radius(3)
        .header("recorded", "replayed")
        .to_string()
}

fn json_lines(v: &impl Serialize) -> String {
    serde_json::to_string_pretty(v).unwrap_or_default() + "\n"
}

/// Compares a replay's events and outcome with the recording's.
pub fn compare(
    fmt: &Format,
    recorded: &Transcript,
    replayed: &[Event],
    outcome: Option<&Outcome>,
    mode: EnvMode,
    prefix_now: &str,
) -> Option<Divergence> {
    let rec = &recorded.events;
    let n = rec.len().max(replayed.len());
    let diverge = |i: usize, what: What, message: String, diff: String| {
        let e = rec.get(i).or_else(|| replayed.get(i));
        Some(Divergence {
            step: e.map(|e| e.step).unwrap_or(0),
            node: e.and_then(|e| e.node.clone()),
            kind: e.map(|e| e.kind.clone()),
            what,
            message,
            diff,
        })
    };
    let texts = |i: usize| {
        unified(
            &history(fmt, &rec[..(i + 1).min(rec.len())]),
            &history(fmt, &replayed[..(i + 1).min(replayed.len())]),
        )
    };
    for i in 0..n {
        let (a, b) = match (rec.get(i), replayed.get(i)) {
            (Some(a), Some(b)) => (a, b),
            (Some(a), None) => {
                return diverge(
                    i,
                    What::Flow,
                    format!(
                        "the replay ended before recorded event {} ({})",
                        i + 1,
                        a.kind
                    ),
                    texts(i),
                );
            }
            (None, Some(b)) => {
                return diverge(
                    i,
                    What::Flow,
                    format!(
                        "the replay went on with a `{}` event the recording does not have",
                        b.kind
                    ),
                    texts(i),
                );
            }
            (None, None) => break,
        };
        if a.kind != b.kind || a.node != b.node || a.step != b.step {
            return diverge(
                i,
                What::Flow,
                format!(
                    "recorded `{}` at {:?} step {}, replayed `{}` at {:?} step {}",
                    a.kind, a.node, a.step, b.kind, b.node, b.step
                ),
                texts(i),
            );
        }
        if let (Some(pa), Some(pb)) = (&a.plan, &b.plan)
            && pa.prompt_hash != pb.prompt_hash
        {
            let hist = texts(i.saturating_sub(1));
            let prefix_changed = recorded
                .header
                .prefix_sha256
                .as_deref()
                .is_some_and(|h| h != crate::record::sha256_hex(prefix_now.as_bytes()));
            let why = if prefix_changed {
                "the few-shot prefix changed since the recording".to_string()
            } else if hist.lines().count() > 2 {
                "the episode text before this step renders differently".to_string()
            } else {
                "the prompt template or the cue changed".to_string()
            };
            return diverge(
                i,
                What::Prompt,
                format!("the planner would see a different prompt: {why}"),
                hist,
            );
        }
        if a.text != b.text && a.data == b.data && a.form == b.form {
            return diverge(
                i,
                What::Prompt,
                "the same event renders differently now (a line pattern changed)".into(),
                texts(i),
            );
        }
        if a.form != b.form || a.data != b.data || a.silent != b.silent {
            let what = if a.plan.is_some() || a.kind == INVALID {
                What::Parse
            } else {
                What::Feedback
            };
            let typed = |e: &Event| serde_json::json!({ "kind": e.kind, "form": e.form, "data": e.data, "silent": e.silent });
            let (ja, jb) = (typed(a), typed(b));
            let message = match what {
                What::Parse => format!(
                    "the completion {:?} parses differently",
                    a.plan.as_ref().map(|p| p.completion.as_str()).unwrap_or("")
                ),
                _ => format!("`{}` feedback differs", a.kind),
            };
            let diff = if a.text != b.text {
                texts(i)
            } else {
                unified(&json_lines(&ja), &json_lines(&jb))
            };
            return diverge(i, what, message, diff);
        }
    }
    if let (Some(a), Some(b)) = (&recorded.outcome, outcome) {
        let differs = a.reason != b.reason
            || a.steps != b.steps
            || (mode == EnvMode::Live && a.success != b.success);
        if differs {
            let show = |o: &Outcome| {
                format!(
                    "success: {}\nreason: {}\nsteps: {}\n",
                    o.success,
                    o.reason.name(),
                    o.steps
                )
            };
            return Some(Divergence {
                step: b.steps,
                node: None,
                kind: None,
                what: What::Outcome,
                message: format!(
                    "recorded {} after {} steps ({}), replayed {} after {} steps ({})",
                    if a.success { "success" } else { "failure" },
                    a.steps,
                    a.reason.name(),
                    if b.success { "success" } else { "failure" },
                    b.steps,
                    b.reason.name()
                ),
                diff: unified(&show(a), &show(b)),
            });
        }
    }
    None
}

/// Replays one recorded episode.
pub fn replay(
    task: &CompiledTask,
    recorded: &Transcript,
    mode: EnvMode,
    path: &str,
) -> Result<Report> {
    let seed = recorded
        .header
        .seed
        .ok_or_else(|| Error::input(format!("{path}: the transcript has no seed")))?;
    let mut planner = RecordedPlanner::new(recorded);
    let mut human = RecordedHuman::new(recorded, task);
    let mut sink = Memory::default();
    let env: Option<crate::run::EnvMaker> = match mode {
        EnvMode::Recorded => {
            let vocab = task.env.vocab.clone();
            Some(Box::new(move |scene: &crate::env::scene::Scene| {
                Box::new(RecordedEnv::new(recorded, scene.world(vocab))) as Box<dyn Environment>
            }))
        }
        EnvMode::Live => None,
    };
    let setup = crate::run::Setup {
        planner_record: Json::Null,
        variant: None,
        env,
    };
    let outcome =
        crate::run::run_episode_with(task, seed, &mut planner, &mut human, &mut sink, setup)?;
    let events: Vec<Event> = sink
        .records
        .into_iter()
        .filter_map(|r| match r {
            crate::record::Record::Event(e) => Some(e),
            _ => None,
        })
        .collect();
    let divergence = compare(
        &task.format.format,
        recorded,
        &events,
        Some(&outcome),
        mode,
        &task.format.format.prefix,
    );
    Ok(Report {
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
    pub diverged: Vec<Report>,
}

impl RunReport {
    /// The report as text.
    pub fn text(&self) -> String {
        let mut s = format!(
            "{} episodes: {} identical, {} diverged\n",
            self.episodes,
            self.identical,
            self.episodes - self.identical
        );
        for g in &self.groups {
            s.push_str(&format!(
                "  {:>5}  {} at `{}`  (e.g. {})\n",
                g.count, g.what, g.kind, g.example
            ));
        }
        s
    }
}

/// Replays every transcript under a directory (tasks compiled once each).
pub fn replay_dir(dir: &Path, mode: EnvMode, task: Option<&Path>) -> Result<RunReport> {
    let files = crate::record::transcript_files(dir)?;
    let mut c = Compiler::new();
    let mut tasks: HashMap<String, CompiledTask> = HashMap::new();
    let mut reports = vec![];
    for f in &files {
        let t = Transcript::read(f)?;
        let key = format!(
            "{:?}|{:?}",
            t.header.task.as_ref().map(|x| &x.path),
            t.header.variant
        );
        if !tasks.contains_key(&key) {
            tasks.insert(key.clone(), task_of(&mut c, &t, task)?);
        }
        let ct = &tasks[&key];
        reports.push(replay(ct, &t, mode, &f.display().to_string())?);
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
    })
}
