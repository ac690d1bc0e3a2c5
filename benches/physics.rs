//! Criterion benchmarks of the tabletop physics: one pick-and-place from
//! release to settled (a block into a bowl, and onto a block), and a whole
//! sim episode.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use monologue::internals::compile::Compiler;
use monologue::internals::env::physics::{MAX_SETTLE_STEPS, Table};
use monologue::internals::planner::PlannerConfig;
use monologue::internals::run::human::Scripted;
use monologue::internals::run::sink::Memory;
use monologue::internals::spec::types::{ObjectKind, PlannerType};
use std::path::Path;

/// The block and bowl kinds of the shipped sim env (4 cm, 10 g; 12 x 5 cm, fixed).
fn sim_kinds() -> (ObjectKind, ObjectKind) {
    let env = Compiler::new()
        .compile_env(Path::new("specs/envs/tabletop_sim.yaml"), None, None)
        .unwrap();
    (
        env.vocab.kinds["block"].clone(),
        env.vocab.kinds["bowl"].clone(),
    )
}

fn scene() -> (Table, usize, usize, usize) {
    let (block, bowl) = sim_kinds();
    let mut t = Table::new();
    let w = t.add("bowl", &bowl, 0.1, -0.5, 0.0);
    let b = t.add("block", &block, -0.1, -0.5, 0.0);
    let base = t.add("base", &block, -0.2, -0.35, 0.0);
    t.add("other", &block, 0.15, -0.3, 0.0);
    t.settle(MAX_SETTLE_STEPS);
    (t, w, b, base)
}

fn pick_place(c: &mut Criterion) {
    c.bench_function(
        "pick-and-place into a bowl, release to settled (240 Hz)",
        |b| {
            b.iter_batched(
                scene,
                |(mut t, w, blk, _)| {
                    let p = t.position(w);
                    t.release_over(blk, p[0], p[1]);
                    assert!(t.settle(MAX_SETTLE_STEPS).settled);
                },
                BatchSize::SmallInput,
            )
        },
    );
    c.bench_function(
        "pick-and-place onto a block, release to settled (240 Hz)",
        |b| {
            b.iter_batched(
                scene,
                |(mut t, _, blk, base)| {
                    let p = t.position(base);
                    t.release_over(blk, p[0] + 0.005, p[1]);
                    assert!(t.settle(MAX_SETTLE_STEPS).settled);
                },
                BatchSize::SmallInput,
            )
        },
    );
}

fn episode(c: &mut Criterion) {
    let task = Compiler::new()
        .compile_task(Path::new("specs/tasks/sim/stack_blocks+scene.yaml"))
        .unwrap();
    let mut cfg = PlannerConfig::oracle();
    cfg.spec.planner = PlannerType::TextFeedback;
    let record = cfg.record();
    let mut planner = cfg.open().unwrap();
    c.bench_function(
        "sim episode (stack_blocks+scene, text_feedback, physics)",
        |b| {
            b.iter(|| {
                let mut sink = Memory::default();
                monologue::internals::run::run_episode(
                    &task,
                    2,
                    planner.as_mut(),
                    record.clone(),
                    &mut Scripted::new(&task.human),
                    &mut sink,
                )
                .unwrap()
            })
        },
    );
}

criterion_group!(benches, pick_place, episode);
criterion_main!(benches);
