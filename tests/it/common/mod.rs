//! Shared test helpers: temporary directories, running an episode into
//! memory or a transcript file, planner configurations, the binary.

#![allow(dead_code)]

pub mod server;

use monologue::internals::compile::CompiledTask;
use monologue::internals::planner::PlannerConfig;
use monologue::internals::record::{Outcome, Transcript};
use monologue::internals::run::human::Scripted;
use monologue::internals::run::sink::{Memory, Recorder};
use monologue::internals::spec::types::PlannerType;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh, empty directory for this test process.
pub fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("monologue-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The built-in planner of a type, with the oracle's settings otherwise.
pub fn planner(kind: PlannerType) -> PlannerConfig {
    let mut cfg = PlannerConfig::oracle();
    cfg.spec.planner = kind;
    cfg
}

/// Runs one episode (the task's scripted human) into memory.
pub fn run(task: &CompiledTask, seed: u64, cfg: &PlannerConfig) -> (Outcome, Memory) {
    let mut sink = Memory::default();
    let o = run_into(task, seed, cfg, &mut sink);
    (o, sink)
}

/// Runs one episode into a transcript file and reads it back.
pub fn record(task: &CompiledTask, seed: u64, cfg: &PlannerConfig, out: &Path) -> Transcript {
    let mut rec = Recorder::create(out, false).unwrap();
    run_into(task, seed, cfg, &mut rec);
    Transcript::read(out).unwrap()
}

fn run_into(
    task: &CompiledTask,
    seed: u64,
    cfg: &PlannerConfig,
    sink: &mut dyn monologue::internals::run::sink::Sink,
) -> Outcome {
    let mut p = cfg.open().unwrap();
    monologue::internals::run::run_episode(
        task,
        seed,
        p.as_mut(),
        cfg.record(),
        &mut Scripted::new(&task.human),
        sink,
    )
    .unwrap()
}

/// The `monologue` binary, with a home directory and response cache of its
/// own in the temp dir: no test writes into the real home directory.
pub fn bin() -> Command {
    let home = std::env::temp_dir().join(format!("monologue-test-{}-home", std::process::id()));
    let mut c = Command::new(env!("CARGO_BIN_EXE_monologue"));
    c.env("HOME", &home)
        .env("XDG_CACHE_HOME", home.join(".cache"))
        .env("MONOLOGUE_CACHE", home.join("responses.sqlite"));
    c
}

/// Runs the binary with `args`.
pub fn monologue(args: &[&str]) -> Output {
    bin().args(args).output().expect("run monologue")
}
