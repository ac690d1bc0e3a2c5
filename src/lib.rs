//! monologue: compile, run, record, replay and diff closed-loop LLM-planner
//! episodes in the style of Inner Monologue.

pub mod cancel;
pub mod compile;
pub mod env;
pub mod error;
pub mod eval;
pub mod graph;
pub mod lang;
pub mod planner;
pub mod prompt;
pub mod record;
pub mod replay;
pub mod run;
pub mod source;
pub mod spec;
pub mod transcript;

pub use error::{Error, Result};
