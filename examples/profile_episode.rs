//! Runs many scripted kitchen episodes, for profiling the episode loop:
//! `valgrind --tool=callgrind target/release/examples/profile_episode`.

use monologue::internals::compile::Compiler;
use monologue::internals::planner::PlannerConfig;
use monologue::internals::run::human::Scripted;
use monologue::internals::run::sink::Memory;
use monologue::internals::spec::types::PlannerType;
use std::path::Path;

fn main() {
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/tasks/kitchen_coke.yaml"))
        .expect("task");
    let mut cfg = PlannerConfig::oracle();
    cfg.spec.planner = PlannerType::Scripted;
    cfg.spec.completions = vec![
        " find a coke".into(),
        " pick up the coke".into(),
        " done.".into(),
    ];
    let mut planner = cfg.open().expect("planner");
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(2000);
    let t = std::time::Instant::now();
    for _ in 0..n {
        let mut sink = Memory::default();
        monologue::internals::run::run_episode(
            &task,
            0,
            planner.as_mut(),
            cfg.record(),
            &mut Scripted::new(&task.human),
            &mut sink,
        )
        .expect("episode");
    }
    println!("{n} episodes in {:.3} s", t.elapsed().as_secs_f64());
}
