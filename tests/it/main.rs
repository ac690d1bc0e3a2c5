//! The integration tests, one test binary (one link of the crate and its
//! dependencies instead of one per file). Run one file's tests with
//! `scripts/test --test it NAME::` (for example `hostile::`).

mod architecture;
mod cli;
mod common;
mod constrain;
mod domains;
mod grounded;
mod hostile;
mod no_panic;
mod openai;
mod pddl_in;
mod process;
mod real_llm;
mod replay;
mod replicas;
mod report;
mod results;
mod roundtrip;
mod runtime;
mod schema;
mod shard;
mod snap;
mod snapshots;
mod tabletop;
mod textworld;
mod trust;
mod variants;
