//! The grounded planning core against the envs' own models: on every
//! shipped task with a declared model, from the start of several seeds and
//! along seeded random walks, the grounded task's successors are exactly
//! the env's (`Environment::successors`), action for action and world for
//! world, and its goal test is the goal's.

use monologue::internals::compile::{CompiledTask, Compiler};
use monologue::internals::env::world::{Support, World};
use monologue::internals::env::{self, Action, scene};
use monologue::internals::planner::grounded;
use monologue::internals::planner::search::holds;
use rand::{Rng, SeedableRng};
use std::path::{Path, PathBuf};
use std::time::Instant;

fn shipped_tasks() -> Vec<PathBuf> {
    let mut out = vec![];
    for dir in ["kitchen", "household", "blocksworld", "sim", "real"] {
        let mut v: Vec<PathBuf> = std::fs::read_dir(Path::new("specs/tasks").join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
            .collect();
        v.sort();
        out.extend(v);
    }
    out.push(PathBuf::from("benches/tasks/three_sodas_in_trash.yaml"));
    out
}

/// What a world says, names folded: supports, gripper, robot, open things, facts.
fn digest(w: &World) -> String {
    let sup = |s: &Support| match s {
        Support::Table => "table".to_string(),
        Support::Held => "held".to_string(),
        Support::Location(l) => format!("at {}", l.to_lowercase()),
        Support::Object(o) => format!("on {}", o.to_lowercase()),
        Support::Inside(o) => format!("in {}", o.to_lowercase()),
    };
    let mut parts: Vec<String> = w
        .objects
        .iter()
        .map(|o| format!("{}: {}", o.info.name.to_lowercase(), sup(&o.support)))
        .collect();
    parts.push(format!(
        "held {:?}",
        w.held.as_ref().map(|h| h.to_lowercase())
    ));
    parts.push(format!(
        "robot {:?}",
        w.robot.as_ref().map(|h| h.to_lowercase())
    ));
    let mut open: Vec<String> = w.open.iter().map(|o| o.to_lowercase()).collect();
    open.sort();
    parts.push(format!("open {open:?}"));
    let mut facts: Vec<String> = w
        .facts
        .iter()
        .map(|(f, a)| format!("{f}({})", a.join(", ").to_lowercase()))
        .collect();
    facts.sort();
    parts.push(format!("facts {facts:?}"));
    parts.join("; ")
}

fn key(a: &Action) -> String {
    let mut args: Vec<String> = a
        .args
        .iter()
        .map(|(k, v)| format!("{k}={}", v.to_lowercase()))
        .collect();
    args.sort();
    format!("{}({})", a.skill, args.join(", "))
}

fn limits() -> grounded::Limits {
    grounded::Limits {
        actions: 1_000_000,
        deadline: None,
        started: Instant::now(),
    }
}

fn walk(task: &CompiledTask, seed: u64, steps: usize) {
    let scene = scene::sample(&task.sampler, &task.env.vocab, seed).unwrap();
    let env = env::open(
        &task.env.spec,
        task.env.vocab.clone(),
        &scene,
        seed,
        &task.env_params,
    );
    let start = env.world().clone();
    let d = env.declared().expect("a declared model");
    let t = grounded::build(&d.model, &d.skills, &start, &task.goal, limits()).unwrap();
    assert_eq!(digest(&t.world(&t.start)), digest(&start));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut s, mut w) = (t.start.clone(), start.clone());
    for step in 0..steps {
        let at = || format!("{} seed {seed} step {step}", task.name);
        assert_eq!(t.goal_holds(&s), holds(&task.goal, &w), "goal, {}", at());
        let mut mine: Vec<(String, Vec<u32>)> = t
            .actions
            .iter()
            .enumerate()
            .filter_map(|(i, a)| t.successor(a, &s).map(|n| (key(&t.action(i)), n)))
            .collect();
        let mut theirs: Vec<(String, World)> = env
            .successors(&w)
            .into_iter()
            .map(|(a, n)| (key(&a), n))
            .collect();
        mine.sort_by(|a, b| a.0.cmp(&b.0));
        theirs.sort_by(|a, b| a.0.cmp(&b.0));
        let names = |v: &[String]| v.join("\n");
        assert_eq!(
            names(&mine.iter().map(|x| x.0.clone()).collect::<Vec<_>>()),
            names(&theirs.iter().map(|x| x.0.clone()).collect::<Vec<_>>()),
            "successors, {}",
            at()
        );
        for ((a, n), (_, m)) in mine.iter().zip(&theirs) {
            assert_eq!(digest(&t.world(n)), digest(m), "{a}, {}", at());
        }
        if mine.is_empty() {
            break;
        }
        let i = rng.random_range(0..mine.len());
        s = mine[i].1.clone();
        w = theirs[i].1.clone();
    }
}

#[test]
fn grounded_successors_are_the_envs() {
    let mut c = Compiler::new();
    for path in shipped_tasks() {
        let task = c.compile_task(&path).unwrap();
        for seed in 0..4 {
            walk(&task, seed, 25);
        }
    }
}
