//! Planners: what writes the next line. `openai` (any OpenAI-compatible
//! server, generating or SayCan-style scoring), `oracle` (reads the world and
//! the goal), `text_feedback` (sees only what the prompt shows), `scripted`.

pub mod cache;
mod chat;
pub mod grounded;
pub mod lines;
pub mod once;
pub mod openai;
pub mod oracle;
pub mod pddl;
pub mod pddl_in;
pub mod scripted;
pub mod search;
pub mod text_feedback;

use crate::compile::CompiledTask;
use crate::env::Environment;
use crate::error::{Error, Result};
use crate::lang::expr::Expr;
use crate::record::Event;
use crate::spec::types::{PlannerSpec, PlannerType};
pub use chat::turns as chat_turns;
use serde_json::Value as Json;
use std::path::{Path, PathBuf};

/// What a planner is asked at a Plan node.
pub struct PlanRequest<'a> {
    /// The prompt, ending with the cue.
    pub prompt: &'a str,
    /// Stop sequences.
    pub stop: &'a [String],
    pub task: &'a CompiledTask,
    /// The kind to write.
    pub kind: usize,
    /// Inline kinds that may follow, per group.
    pub suffixes: &'a [(Vec<usize>, bool)],
    /// The environment (the oracle reads its world; every planner may use its noise-free model).
    pub env: &'a dyn Environment,
    /// The goal now.
    pub goal: &'a Expr,
    /// The episode's events so far.
    pub events: &'a [Event],
}

/// A planner's answer.
#[derive(Clone, Debug, Default)]
pub struct Completion {
    /// The raw completion.
    pub text: String,
    /// Requests it took.
    pub attempts: u32,
    /// Requests that were answered (not counting cache hits).
    pub calls: u32,
    /// Requests served from the response cache (a scored step makes one
    /// request per candidate).
    pub cache_hits: u32,
    /// Scores of candidate lines, for scoring planners.
    pub scores: Option<Json>,
}

impl Completion {
    /// Served wholly from the response cache (or a recording): no request
    /// was answered for it.
    pub fn cached(&self) -> bool {
        self.cache_hits > 0 && self.calls == 0
    }
}

/// Why a planner gave no line: the episode ends as `planner_error` (or
/// `interrupted`) with this reason.
#[derive(Clone, Debug, PartialEq)]
pub enum PlannerError {
    /// The user interrupted while the planner was waiting.
    Interrupted,
    /// A request failed for good: after every attempt, or with a client error.
    Request {
        /// The endpoint.
        url: String,
        /// What went wrong.
        message: String,
    },
    /// The server answered, but not something a planner can use (and why).
    Server(String),
    /// A script or a recording has no more lines.
    Exhausted(String),
    /// The planner cannot do what the step needs (score without scoring, no candidates).
    Unsupported(String),
    /// A built-in planner's search found no plan: the episode ends as
    /// `planner_gave_up`, never as a done line.
    GaveUp(GiveUp),
}

/// Why a search ended without a plan, and how far it got.
#[derive(Clone, Debug, PartialEq)]
pub struct GiveUp {
    /// What stopped it.
    pub why: GiveUpReason,
    /// States expanded.
    pub expanded: usize,
    /// The deepest state reached (actions from the start).
    pub depth: usize,
    /// Time spent searching, milliseconds.
    pub ms: f64,
}

/// What stopped a search.
#[derive(Clone, Debug, PartialEq)]
pub enum GiveUpReason {
    /// The budget of states ran out.
    States(usize),
    /// The time budget ran out (seconds).
    Time(f64),
    /// Every reachable state was searched: no plan exists from here.
    NoPlan,
    /// The memory budget ran out (megabytes).
    Memory(f64),
    /// Grounding the model made more actions than the budget allows.
    Grounding(usize),
    /// A recorded give-up played back: its detail as recorded.
    Recorded(String),
    /// An external planner (`type: pddl`) ended without a plan: what it said.
    External(String),
    /// An external planner failed (crashed, unreadable plan): not a give-up
    /// but a planner error, with the message.
    Failed(String),
}

impl GiveUp {
    /// A recorded give-up (its detail), for replays.
    pub fn recorded(detail: &str) -> GiveUp {
        GiveUp {
            why: GiveUpReason::Recorded(detail.to_string()),
            expanded: 0,
            depth: 0,
            ms: 0.0,
        }
    }
}

impl From<GiveUp> for PlannerError {
    /// A search that ended without a plan: a give-up, except when the
    /// planner itself failed ([`GiveUpReason::Failed`]), which is an error.
    fn from(g: GiveUp) -> PlannerError {
        match g.why {
            GiveUpReason::Failed(why) => PlannerError::Server(why),
            _ => PlannerError::GaveUp(g),
        }
    }
}

impl std::fmt::Display for GiveUp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let why = match &self.why {
            GiveUpReason::Recorded(detail) => return f.write_str(detail),
            GiveUpReason::States(n) => format!("its budget of {n} states ran out"),
            GiveUpReason::Time(s) => format!("its time budget of {s} s ran out"),
            GiveUpReason::NoPlan => "no plan reaches the goal from this state".to_string(),
            GiveUpReason::Memory(mb) => format!("its memory budget of {mb} MB ran out"),
            GiveUpReason::Grounding(n) => {
                format!("grounding the model made more than {n} actions")
            }
            GiveUpReason::External(why) => {
                return write!(
                    f,
                    "the external planner found no plan: {why} ({:.1} ms)",
                    self.ms
                );
            }
            GiveUpReason::Failed(why) => return f.write_str(why),
        };
        write!(
            f,
            "the search gave up: {why} ({} states expanded, depth {}, {:.1} ms)",
            self.expanded, self.depth, self.ms
        )
    }
}

impl std::fmt::Display for PlannerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlannerError::Interrupted => f.write_str("interrupted by the user"),
            PlannerError::Request { url, message } => write!(f, "{url}: {message}"),
            PlannerError::Server(why)
            | PlannerError::Exhausted(why)
            | PlannerError::Unsupported(why) => f.write_str(why),
            PlannerError::GaveUp(g) => g.fmt(f),
        }
    }
}

impl std::error::Error for PlannerError {}

/// Something that writes the next line of an episode.
pub trait Planner: Send {
    /// The next completion for a prompt.
    fn complete(&mut self, req: &PlanRequest) -> std::result::Result<Completion, PlannerError>;
    /// Log-likelihoods of candidate continuations (scoring planners only).
    fn score(
        &mut self,
        req: &PlanRequest,
        options: &[String],
    ) -> std::result::Result<(Vec<f64>, Completion), PlannerError> {
        let _ = (req, options);
        Err(PlannerError::Unsupported(
            "this planner does not score candidates".into(),
        ))
    }
    /// True if the interpreter should rank candidates with [`Planner::score`].
    fn scoring(&self) -> bool {
        false
    }
    /// Called when an episode starts (planners keep per-episode state).
    fn reset(&mut self) {}
}

/// Command-line changes to a planner file.
#[derive(Clone, Debug, Default)]
pub struct PlannerOptions {
    /// `--base-url`.
    pub base_url: Option<String>,
    /// `--model`.
    pub model: Option<String>,
    /// `--no-cache`.
    pub no_cache: bool,
    /// The response cache file (default: `$MONOLOGUE_CACHE` or the user's cache directory).
    pub cache_path: Option<PathBuf>,
}

/// A planner spec with command-line and environment overrides applied.
#[derive(Clone, Debug)]
pub struct PlannerConfig {
    /// The effective spec (base URL and model resolved).
    pub spec: PlannerSpec,
    /// The file it came from, if any.
    pub path: Option<PathBuf>,
    pub options: PlannerOptions,
}

impl PlannerConfig {
    /// The built-in default: the oracle.
    pub fn oracle() -> PlannerConfig {
        PlannerConfig {
            spec: crate::compile::oracle_spec(),
            path: None,
            options: PlannerOptions::default(),
        }
    }

    /// Applies overrides: `--base-url` over `OPENAI_BASE_URL` over the file; `--model` over the file.
    pub fn new(
        mut spec: PlannerSpec,
        path: Option<PathBuf>,
        options: PlannerOptions,
    ) -> PlannerConfig {
        if let Some(u) = options.base_url.clone().or_else(|| {
            std::env::var("OPENAI_BASE_URL")
                .ok()
                .filter(|s| !s.is_empty())
        }) {
            spec.base_url = Some(u);
        }
        if let Some(m) = &options.model {
            spec.model = Some(m.clone());
        }
        PlannerConfig {
            spec,
            path,
            options,
        }
    }

    /// The configuration as recorded in transcript headers (never a secret:
    /// credentials written into the base URL are left out).
    pub fn record(&self) -> Json {
        let mut v = serde_json::to_value(&self.spec).unwrap_or(Json::Null);
        if let Some(o) = v.as_object_mut() {
            o.remove("completions");
            if let Some(url) = &self.spec.base_url {
                let urls = base_urls(url);
                let shown = if urls.len() > 1 {
                    let urls: Vec<String> = urls.iter().map(|u| without_credentials(u)).collect();
                    urls.join(",")
                } else {
                    without_credentials(url)
                };
                o.insert("base_url".into(), shown.into());
            }
            if let Some(p) = &self.path {
                o.insert("path".into(), p.display().to_string().into());
            }
        }
        v
    }

    /// How many episodes may run at once with `jobs` asked for.
    pub fn workers(&self, jobs: usize) -> usize {
        let cap = self
            .spec
            .max_parallel
            .map_or(usize::MAX, |n| n.max(1) as usize);
        jobs.max(1).min(cap)
    }

    /// Opens a planner for one worker (each holds its own HTTP client and cache connection).
    pub fn open(&self) -> Result<Box<dyn Planner>> {
        Ok(match self.spec.planner {
            PlannerType::Oracle => Box::new(oracle::Oracle::new(&self.spec.search)),
            PlannerType::Pddl => {
                if self.spec.command.is_empty() {
                    return Err(Error::input(format!(
                        "planner {}: `type: pddl` needs `command:`, the external planner's program and arguments (docs/pddl.md)",
                        self.spec.name
                    )));
                }
                Box::new(oracle::Oracle::external(
                    &self.spec.search,
                    pddl::External {
                        command: self.spec.command.clone(),
                        timeout_s: self.spec.timeout_s,
                    },
                ))
            }
            PlannerType::TextFeedback => {
                Box::new(text_feedback::TextFeedback::new(&self.spec.search))
            }
            PlannerType::Scripted => {
                Box::new(scripted::Scripted::new(&self.spec, self.path.as_deref())?)
            }
            PlannerType::Openai => Box::new(openai::OpenAi::new(&self.spec, &self.options)?),
            PlannerType::Recorded => {
                return Err(Error::input(
                    "a `recorded` planner replays a transcript: use `monologue replay`",
                ));
            }
        })
    }
}

/// A URL without the `user:password@` part it may carry.
/// The base URLs of a `base_url` text: one, or replicas separated by
/// commas (blanks around them dropped).
pub fn base_urls(text: &str) -> Vec<String> {
    text.split(',')
        .map(|u| u.trim().to_string())
        .filter(|u| !u.is_empty())
        .collect()
}

pub fn without_credentials(url: &str) -> String {
    let Some((scheme, rest)) = url.split_once("://") else {
        return url.to_string();
    };
    let host_end = rest.find('/').unwrap_or(rest.len());
    match rest[..host_end].rfind('@') {
        Some(at) => format!("{scheme}://{}", &rest[at + 1..]),
        None => url.to_string(),
    }
}

/// Resolves a path written in a planner file relative to that file.
pub fn relative_to(planner_path: Option<&Path>, p: &str) -> PathBuf {
    match planner_path.and_then(Path::parent) {
        Some(dir) => crate::spec::normalize(&dir.join(p)),
        None => PathBuf::from(p),
    }
}
