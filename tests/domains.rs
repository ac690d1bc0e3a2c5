//! The example domains declared on the symbolic backend (blocksworld,
//! household): their specs check clean, the oracle solves every task at
//! seeds 0..19, and every episode replays identically against its
//! recorded feedback and against the env run again.

mod common;

use common::{planner, record, tmp};
use monologue::internals::compile::Compiler;
use monologue::internals::replay::{EnvMode, replay, task_of};
use monologue::internals::spec::types::PlannerType;
use std::path::{Path, PathBuf};

fn tasks(domain: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(Path::new("specs/tasks").join(domain))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    v.sort();
    assert!(v.len() >= 3, "{domain}: {v:?}");
    v
}

fn domain(name: &str) {
    let files: Vec<PathBuf> = [
        format!("specs/envs/{name}.yaml"),
        format!("specs/formats/{name}.yaml"),
        format!("specs/suites/{name}.yaml"),
    ]
    .into_iter()
    .map(PathBuf::from)
    .chain(tasks(name))
    .collect();
    let report = monologue::check_paths(&files).unwrap();
    assert!(report.errors.is_empty(), "{:?}", report.errors);
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    let dir = tmp(name);
    let mut c = Compiler::new();
    let cfg = planner(PlannerType::Oracle);
    for path in tasks(name) {
        let task = c.compile_task(&path).unwrap();
        for seed in 0..20 {
            let out = dir.join(format!("{}-{seed}.jsonl", task.name));
            let t = record(&task, seed, &cfg, &out);
            let o = t.outcome.as_ref().unwrap();
            assert!(o.success, "{} seed {seed}: {o:?}", path.display());
            let again = task_of(&mut c, &t, Some(&out), None).unwrap();
            for mode in [EnvMode::Recorded, EnvMode::Live] {
                let r = replay(&again, &t, mode, "x", true).unwrap();
                assert!(
                    r.identical,
                    "{} seed {seed} {mode:?}:\n{}",
                    path.display(),
                    r.text()
                );
            }
        }
    }
}

#[test]
fn blocksworld_checks_solves_and_replays() {
    domain("blocksworld");
}

#[test]
fn household_checks_solves_and_replays() {
    domain("household");
}
