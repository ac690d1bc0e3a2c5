//! The oracle's planning per episode on goals with several targets: the
//! kitchen's three sodas into the trash (benches/tasks/) and the household's
//! twelve-step fetch behind a locked door (specs/tasks/household/). Before
//! criterion's own measurement it prints the median and 95th percentile of
//! whole oracle episodes over seeds 0..99 (criterion reports means).

use criterion::{Criterion, criterion_group, criterion_main};
use monologue::internals::compile::{CompiledTask, Compiler};
use monologue::internals::planner::PlannerConfig;
use monologue::internals::run::human::Scripted;
use monologue::internals::run::sink::Memory;
use std::path::Path;
use std::time::Instant;

const TASKS: [&str; 3] = [
    "benches/tasks/three_sodas_in_trash.yaml",
    "specs/tasks/household/fetch_the_apple.yaml",
    "specs/tasks/household/box_the_toys.yaml",
];

fn episode(task: &CompiledTask, seed: u64) -> u32 {
    let cfg = PlannerConfig::oracle();
    let mut planner = cfg.open().unwrap();
    let mut sink = Memory::default();
    let o = monologue::internals::run::run_episode(
        task,
        seed,
        planner.as_mut(),
        cfg.record(),
        &mut Scripted::new(&task.human),
        &mut sink,
    )
    .unwrap();
    assert!(o.success, "{} seed {seed}: {o:?}", task.name);
    o.steps
}

fn percentiles() {
    println!("oracle episodes, seeds 0..99: median, p95, max (ms); mean steps");
    for path in TASKS {
        let task = Compiler::new().compile_task(Path::new(path)).unwrap();
        let mut ms = vec![];
        let mut steps = 0;
        for seed in 0..100 {
            let t = Instant::now();
            steps += episode(&task, seed);
            ms.push(t.elapsed().as_secs_f64() * 1000.0);
        }
        ms.sort_by(f64::total_cmp);
        println!(
            "  {:<24} {:>7.2} {:>7.2} {:>7.2}   {:.1}",
            task.name,
            ms[49],
            ms[94],
            ms[99],
            steps as f64 / 100.0
        );
    }
}

fn bench(c: &mut Criterion) {
    percentiles();
    for path in TASKS {
        let task = Compiler::new().compile_task(Path::new(path)).unwrap();
        let mut seed = 0;
        c.bench_function(
            &format!("oracle episode, {} (seeds cycle 0..19)", task.name),
            |b| {
                b.iter(|| {
                    seed = (seed + 1) % 20;
                    episode(&task, seed)
                })
            },
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
