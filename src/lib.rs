//! monologue: compile, run, record, replay and diff closed-loop LLM-planner
//! episodes in the style of Inner Monologue.
//!
//! The public API is what the `monologue` CLI is made of: compile specs
//! ([`Compiler`]), run an episode ([`run_episode`]) or a suite
//! ([`eval_suite`]) with a [`Planner`], record it ([`Recorder`]), read it back
//! ([`Transcript`]), replay and diff it ([`replay()`], [`diff()`]). The
//! modules are private; `internals` (behind the feature of that name) is
//! for this crate's own tests and benches and is not a stable interface.

mod cancel;
mod compile;
mod constrain;
mod env;
mod error;
mod eval;
mod graph;
mod junit;
mod lang;
mod output;
mod planner;
mod prompt;
mod record;
mod replay;
mod report;
mod run;
mod snap;
mod source;
mod spec;
mod transcript;

pub use cancel::{interrupt, interrupted};
pub use compile::{CheckReport, CompiledSuite, CompiledTask, Compiler, check_paths};
pub use constrain::{Line, MAX_CHOICES, StepNames};
pub use env::process::close_idle as close_processes;
pub use env::{ActResult, Action, EnvError};
pub use error::{Diagnostic, Error, ErrorKind, Result, Severity};
pub use eval::merge::{MergeOptions, merge as merge_shards};
pub use eval::shard::parse as parse_shard;
pub use eval::{EvalOptions, MAX_JOBS, Shard, Summary, eval_suite};
pub use junit::{of_check as junit_of_check, of_run as junit_of_run, of_snap as junit_of_snap};
pub use output::write_output;
pub use planner::once::{PlanReport, plan_task};
pub use planner::pddl::{Pddl, for_task as pddl_for_task, write as write_pddl};
pub use planner::pddl_in::{Imported, import as import_pddl, write as write_imported};
pub use planner::{Completion, PlanRequest, Planner, PlannerConfig, PlannerError, PlannerOptions};
pub use record::{EndReason, Event, Header, Outcome, OutcomeClass, Transcript};
pub use replay::diff::{EpisodeDiff, RunDiff, diff, diff_runs};
pub use replay::{
    Against, EnvMode, ReplayReport, RunReport, fork, picture_at, replay, replay_dir, task_of,
};
pub use report::{Pictures, ReportOptions, ReportStats, write_report};
pub use run::human::{Human, Scripted as ScriptedHuman, Terminal as TerminalHuman};
pub use run::sink::{Memory, Recorder, Sink};
pub use run::{Setup, first_line, first_prompt, run_episode, run_episode_with};
pub use snap::{Artefact, Difference, Mode as SnapMode, SnapOptions, SnapReport, run as snap};
pub use spec::types::{SpecKind, VariantSpec};
pub use spec::{project_specs, schema};
pub use transcript::{Exported, ImportReport, export, import};

/// The crate's modules, for its own tests and benches: an explicit list,
/// behind the default feature `internals` (on by default so that the binary
/// and the tests share one build of the library). Not a stable interface.
#[cfg(feature = "internals")]
#[doc(hidden)]
pub mod internals {
    /// See the crate's `compile` module.
    pub mod compile {
        pub use crate::compile::*;
    }
    /// See the crate's `env` module.
    pub mod env {
        pub use crate::env::*;
    }
    /// See the crate's `eval` module.
    pub mod eval {
        pub use crate::eval::*;
    }
    /// See the crate's `graph` module.
    pub mod graph {
        pub use crate::graph::*;
    }
    /// See the crate's `lang` module.
    pub mod lang {
        pub use crate::lang::*;
    }
    /// See the crate's `planner` module.
    pub mod planner {
        pub use crate::planner::*;
    }
    /// See the crate's `prompt` module.
    pub mod prompt {
        pub use crate::prompt::*;
    }
    /// See the crate's `record` module.
    pub mod record {
        pub use crate::record::*;
    }
    /// See the crate's `replay` module.
    pub mod replay {
        pub use crate::replay::*;
    }
    /// See the crate's `run` module.
    pub mod run {
        pub use crate::run::*;
    }
    /// See the crate's `source` module.
    pub mod source {
        pub use crate::source::*;
    }
    /// See the crate's `spec` module.
    pub mod spec {
        pub use crate::spec::*;
    }
    /// See the crate's `transcript` module.
    pub mod transcript {
        pub use crate::transcript::*;
    }
}
