//! Criterion benchmarks of the pipeline's hot paths: compiling a task,
//! rendering a first prompt, parsing a transcript, one episode step with a
//! scripted planner (no real planner: the interpreter's own overhead), and
//! eval throughput.

use criterion::{Criterion, criterion_group, criterion_main};
use monologue::internals::compile::Compiler;
use monologue::internals::planner::PlannerConfig;
use monologue::internals::run::human::Scripted;
use monologue::internals::run::sink::Memory;
use monologue::internals::spec::types::{PlannerType, VariantSpec};
use std::hint::black_box;
use std::path::Path;

fn compile(c: &mut Criterion) {
    c.bench_function("compile task (kitchen pick_up_soda+human, cold)", |b| {
        b.iter(|| {
            Compiler::new()
                .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda+human.yaml"))
                .unwrap()
        })
    });
    let task = Compiler::new()
        .compile_task(Path::new("specs/tasks/sim/pick_and_place+scene.yaml"))
        .unwrap();
    c.bench_function("render first prompt (sim pick_and_place+scene)", |b| {
        b.iter(|| monologue::internals::run::first_prompt(black_box(&task), 7).unwrap())
    });
    let fmt = Compiler::new()
        .compile_format(Path::new("specs/formats/kitchen.yaml"), None)
        .unwrap();
    let text = std::fs::read_to_string("prompts/kitchen.txt").unwrap();
    c.bench_function("parse listing 3 (kitchen, 5 episodes)", |b| {
        b.iter(|| monologue::internals::prompt::parse::parse_text(&fmt.format, black_box(&text)))
    });
}

fn episode(c: &mut Criterion) {
    let mut comp = Compiler::new();
    let task = comp
        .compile_task(Path::new("tests/fixtures/tasks/kitchen_coke.yaml"))
        .unwrap();
    let mut cfg = PlannerConfig::oracle();
    cfg.spec.planner = PlannerType::Scripted;
    cfg.spec.completions = vec![
        " find a coke".into(),
        " pick up the coke".into(),
        " done.".into(),
    ];
    let mut planner = cfg.open().unwrap();
    let record = cfg.record();
    // 3 steps: 2 acting steps and a stop.
    c.bench_function("kitchen episode, 3 steps, scripted planner", |b| {
        b.iter(|| {
            let mut sink = Memory::default();
            let o = monologue::internals::run::run_episode(
                &task,
                0,
                planner.as_mut(),
                record.clone(),
                &mut Scripted::new(&task.human),
                &mut sink,
            )
            .unwrap();
            assert!(o.success);
            o
        })
    });
    let off = VariantSpec {
        feedback: None,
        disturbances: Some(false),
        ..VariantSpec::default()
    };
    let soda = comp
        .compile_task_with(
            Path::new("specs/tasks/kitchen/pick_up_soda.yaml"),
            None,
            &off,
        )
        .unwrap();
    let oracle = PlannerConfig::oracle();
    let mut op = oracle.open().unwrap();
    c.bench_function("kitchen episode, oracle planner (search per step)", |b| {
        b.iter(|| {
            let mut sink = Memory::default();
            monologue::internals::run::run_episode(
                &soda,
                3,
                op.as_mut(),
                oracle.record(),
                &mut Scripted::new(&soda.human),
                &mut sink,
            )
            .unwrap()
        })
    });
}

fn eval_throughput(c: &mut Criterion) {
    let mut comp = Compiler::new();
    let suite = comp
        .compile_suite(Path::new("specs/suites/kitchen_paper.yaml"))
        .unwrap();
    let units =
        monologue::internals::eval::units(&mut comp, &suite, &PlannerConfig::oracle()).unwrap();
    let mut planner = PlannerConfig::oracle();
    planner.spec.planner = PlannerType::TextFeedback;
    let mut g = c.benchmark_group("eval");
    g.sample_size(10);
    g.bench_function(
        "kitchen_paper, 240 episodes (5 seeds), text_feedback, 2 jobs",
        |b| {
            b.iter(|| {
                let dir = std::env::temp_dir()
                    .join(format!("monologue-bench-eval-{}", std::process::id()));
                let _ = std::fs::remove_dir_all(&dir);
                let opts = monologue::internals::eval::EvalOptions {
                    out: dir.clone(),
                    jobs: 2,
                    episodes: Some(5),
                    planner: planner.clone(),
                    progress: false,
                    retry_errors: false,
                    force_resume: false,
                    shard: None,
                };
                let done =
                    monologue::internals::eval::run(&units, suite.spec.seeds, &opts).unwrap();
                assert_eq!(done.finished(), 240);
                let _ = std::fs::remove_dir_all(&dir);
            })
        },
    );
    g.finish();
}

criterion_group!(benches, compile, episode, eval_throughput);
criterion_main!(benches);
