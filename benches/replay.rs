//! Criterion benchmarks of replay and diff over whole runs: 1,008 recorded
//! episodes (528 kitchen, 480 simulated tabletop) replayed with feedback from
//! the recording, and two such runs (text_feedback vs oracle) diffed.

use criterion::{Criterion, criterion_group, criterion_main};
use monologue::internals::compile::Compiler;
use monologue::internals::planner::PlannerConfig;
use monologue::internals::replay::{EnvMode, replay_dir};
use monologue::internals::spec::types::PlannerType;
use std::path::{Path, PathBuf};

/// Runs kitchen_paper (11 seeds) and sim_paper (20 seeds) into `out`.
fn record_run(out: &Path, planner: PlannerType) {
    let mut config = PlannerConfig::oracle();
    config.spec.planner = planner;
    for (suite, seeds, sub) in [
        ("specs/suites/kitchen_paper.yaml", 11, "kitchen"),
        ("specs/suites/sim_paper.yaml", 20, "sim"),
    ] {
        let mut c = Compiler::new();
        let s = c.compile_suite(Path::new(suite)).unwrap();
        let opts = monologue::internals::eval::EvalOptions {
            out: out.join(sub),
            jobs: 2,
            episodes: Some(seeds),
            planner: config.clone(),
            progress: false,
            retry_errors: false,
            force_resume: false,
            shard: None,
        };
        monologue::internals::eval::eval_suite(&mut c, &s, &opts).unwrap();
    }
}

fn runs() -> (PathBuf, PathBuf) {
    let root = std::env::temp_dir().join(format!("monologue-bench-replay-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let (a, b) = (root.join("a"), root.join("b"));
    record_run(&a, PlannerType::TextFeedback);
    record_run(&b, PlannerType::Oracle);
    (a, b)
}

fn replay_and_diff(c: &mut Criterion) {
    let (a, b) = runs();
    let mut g = c.benchmark_group("replay");
    g.sample_size(10);
    g.bench_function(
        "replay 1,008 episodes (kitchen + sim), --env recorded",
        |bench| {
            bench.iter(|| {
                let r = replay_dir(&a, EnvMode::Recorded, &monologue::Against::Recorded).unwrap();
                assert_eq!((r.episodes, r.identical), (1008, 1008));
            })
        },
    );
    g.bench_function(
        "replay 1,008 episodes (kitchen + sim), --env live",
        |bench| {
            bench.iter(|| {
                let r = replay_dir(&a, EnvMode::Live, &monologue::Against::Recorded).unwrap();
                assert_eq!((r.episodes, r.identical), (1008, 1008));
            })
        },
    );
    g.bench_function(
        "diff two 1,008-episode runs (text_feedback vs oracle)",
        |bench| {
            bench.iter(|| {
                let d = monologue::internals::replay::diff::diff_runs(&a, &b).unwrap();
                assert!(!d.same);
            })
        },
    );
    g.finish();
    if let Some(root) = a.parent() {
        let _ = std::fs::remove_dir_all(root);
    }
}

criterion_group!(benches, replay_and_diff);
criterion_main!(benches);
