//! The physics tabletop end to end: settles stay within their bound, nothing
//! sinks, the same seed gives the same episode bit for bit, the oracle solves
//! every task without noise, feedback raises success as in the paper's
//! table 1, and hidden objects are reported when revealed.

use crate::common::run;

use monologue::internals::compile::{CompiledTask, Compiler};
use monologue::internals::env::{Action, Environment};
use monologue::internals::planner::PlannerConfig;
use monologue::internals::record::Record;
use monologue::internals::run::sink::Memory;
use monologue::internals::spec::types::{PlannerType, VariantSpec};
use std::path::{Path, PathBuf};

fn sim_tasks() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir("specs/tasks/sim")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| !p.to_string_lossy().contains('+'))
        .collect();
    v.sort();
    v
}

/// The env with no noise, failures or disturbances.
fn noiseless(c: &mut Compiler, path: &Path) -> CompiledTask {
    let task = c
        .compile_task_with(
            path,
            None,
            &VariantSpec {
                feedback: None,
                disturbances: Some(false),
                ..VariantSpec::default()
            },
        )
        .unwrap();
    let mut env = (*task.env.spec).clone();
    env.policy.pick_noise = None;
    env.policy.failure_rate.clear();
    let mut t = task;
    t.env.spec = std::sync::Arc::new(env);
    t
}

#[test]
fn the_oracle_solves_every_sim_and_real_task_without_noise() {
    let mut c = Compiler::new();
    let mut paths = sim_tasks();
    paths.push("specs/tasks/real/block_stacking.yaml".into());
    paths.push("specs/tasks/real/object_sorting.yaml".into());
    for path in paths {
        let task = noiseless(&mut c, &path);
        for seed in 0..6 {
            let (o, m) = run(&task, seed, &PlannerConfig::oracle());
            assert!(
                o.success,
                "{} seed {seed}: {:?} {:?}\n{}",
                path.display(),
                o.reason,
                o.detail,
                m.text
            );
        }
    }
}

#[test]
fn the_same_seed_gives_the_same_episode_bit_for_bit() {
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("specs/tasks/sim/stack_blocks+scene.yaml"))
        .unwrap();
    let mut cfg = PlannerConfig::oracle();
    cfg.spec.planner = PlannerType::TextFeedback;
    let events = |m: &Memory| -> Vec<String> {
        m.records
            .iter()
            .filter_map(|r| match r {
                Record::Event(e) => {
                    let mut e = e.clone();
                    if let Some(p) = &mut e.plan {
                        p.latency_ms = 0.0;
                    }
                    Some(serde_json::to_string(&e).unwrap())
                }
                _ => None,
            })
            .collect()
    };
    for seed in 0..4 {
        let (_, a) = run(&task, seed, &cfg);
        let (_, b) = run(&task, seed, &cfg);
        assert_eq!(events(&a), events(&b), "seed {seed}");
    }
    // And the physics itself: the poses after the same actions are identical floats.
    let scene =
        monologue::internals::env::scene::sample(&task.sampler, &task.env.vocab, 3).unwrap();
    let poses = || {
        let mut env = monologue::internals::env::tabletop::PhysicsTabletop::new(
            &task.env.spec,
            task.env.vocab.clone(),
            &scene,
            3,
        );
        let names: Vec<String> = env
            .world()
            .objects
            .iter()
            .map(|o| o.info.name.clone())
            .collect();
        let blocks: Vec<&String> = names.iter().filter(|n| n.ends_with("block")).collect();
        if blocks.len() >= 2 {
            env.execute(&Action::new(
                "pick_place",
                &[("pick", blocks[1]), ("place", blocks[0])],
            ))
            .unwrap();
        }
        (0..names.len())
            .map(|i| env.table().position(i))
            .collect::<Vec<_>>()
    };
    assert_eq!(poses(), poses());
}

#[test]
fn settles_end_within_their_bound_and_nothing_sinks() {
    let mut c = Compiler::new();
    for path in sim_tasks().iter().take(4) {
        let task = c.compile_task(path).unwrap();
        for seed in 0..5 {
            let scene =
                monologue::internals::env::scene::sample(&task.sampler, &task.env.vocab, seed)
                    .unwrap();
            let mut env = monologue::internals::env::tabletop::PhysicsTabletop::new(
                &task.env.spec,
                task.env.vocab.clone(),
                &scene,
                seed,
            );
            let names: Vec<String> = env
                .world()
                .objects
                .iter()
                .map(|o| o.info.name.clone())
                .collect();
            let blocks: Vec<String> = names
                .iter()
                .filter(|n| n.ends_with("block"))
                .cloned()
                .collect();
            for (k, b) in blocks.iter().enumerate() {
                let target = names.get(k + 1).cloned().unwrap_or_else(|| "middle".into());
                let r = env
                    .execute(&Action::new(
                        "pick_place",
                        &[("pick", b), ("place", &target)],
                    ))
                    .unwrap();
                assert!(
                    r.detail.as_deref() != Some("the scene did not come to rest"),
                    "{} seed {seed}: settle bound hit",
                    path.display()
                );
                for (i, name) in names.iter().enumerate() {
                    let z = env.table().position(i)[2];
                    assert!(z > -0.002, "{name} sank to {z}");
                }
            }
        }
    }
}

#[test]
fn feedback_raises_success_as_in_table_1() {
    let mut c = Compiler::new();
    let suite = c
        .compile_suite(Path::new("specs/suites/sim_paper.yaml"))
        .unwrap();
    let dir = std::env::temp_dir().join(format!("monologue-sim-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut planner = PlannerConfig::oracle();
    planner.spec.planner = PlannerType::TextFeedback;
    planner.spec.name = "text_feedback".into();
    let opts = monologue::internals::eval::EvalOptions {
        out: dir.clone(),
        jobs: 2,
        episodes: Some(12),
        planner,
        progress: false,
        retry_errors: false,
        force_resume: false,
        shard: None,
    };
    let s = monologue::internals::eval::eval_suite(&mut c, &suite, &opts).unwrap();
    let total = |v: &str| {
        s.families
            .iter()
            .find(|r| r.family == "total" && r.variant == v)
            .unwrap()
            .rate
            .unwrap()
    };
    assert!(
        total("object+success") > total("object") + 0.1,
        "{} vs {}",
        total("object+success"),
        total("object")
    );
    assert!(total("object+scene") > total("object") + 0.1);
    let md = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(md.contains("| family | object | object+success | object+scene |"));
    assert!(md.contains("| stack_on_location |"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_hidden_block_is_reported_once_revealed() {
    let mut c = Compiler::new();
    let task = noiseless(&mut c, Path::new("specs/tasks/real/block_stacking.yaml"));
    let (o, m) = run(&task, 0, &PlannerConfig::oracle());
    assert!(o.success);
    let objects: Vec<(Vec<String>, Vec<String>)> = m
        .records
        .iter()
        .filter_map(|r| match r {
            Record::Event(e) if e.kind == "objects" => Some((
                serde_json::from_value(e.data["visible"].clone()).unwrap(),
                serde_json::from_value(e.data["occluded"].clone()).unwrap(),
            )),
            _ => None,
        })
        .collect();
    // Three blocks, two stacked: only two are seen at first.
    assert_eq!(objects[0].0.len(), 2, "{objects:?}");
    assert!(objects[0].1.is_empty());
    // After stacking, what is under the top block is occluded, not forgotten.
    let last = objects.last().unwrap();
    assert_eq!(last.0.len(), 1, "{objects:?}");
    assert!(!last.1.is_empty(), "{objects:?}");
}
