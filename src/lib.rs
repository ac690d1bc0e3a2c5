//! monologue: compile, run, record, replay and diff closed-loop LLM-planner
//! episodes in the style of Inner Monologue.
//!
//! Pipeline: spec files ([`spec`]) -> embedded languages ([`lang`]) ->
//! compiled formats and tasks ([`compile`], using [`prompt`] for patterns
//! and templates) -> the episode graph ([`graph`]) -> episodes ([`run`],
//! against [`env`]) -> transcripts ([`transcript`]).

pub mod compile;
pub mod env;
pub mod error;
pub mod eval;
pub mod graph;
pub mod lang;
pub mod planner;
pub mod prompt;
pub mod run;
pub mod source;
pub mod spec;
pub mod transcript;

pub use error::{Error, Result};
