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

/// What a world says, names folded: supports, gripper, robot, open things, facts, numbers.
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
    if !w.numbers.is_empty() {
        let mut numbers: Vec<String> = w
            .numbers
            .iter()
            .map(|(f, a, x)| format!("{f}({}) = {x}", a.join(", ").to_lowercase()))
            .collect();
        numbers.sort();
        parts.push(format!("numbers {numbers:?}"));
    }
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

/// A task's env at `seed`, and the grounded task from its start.
fn ground(task: &CompiledTask, seed: u64) -> (Box<dyn env::Environment>, grounded::Task) {
    let scene = scene::sample(&task.sampler, &task.env.vocab, seed).unwrap();
    let env = task.open_env(&scene, seed);
    let d = env.declared().expect("a declared model");
    let t = grounded::build(&d.model, &d.skills, env.world(), &task.goal, limits()).unwrap();
    (env, t)
}

fn walk(task: &CompiledTask, seed: u64, steps: usize) {
    let (env, t) = ground(task, seed);
    let start = env.world().clone();
    assert_eq!(digest(&t.world(&t.start)), digest(&start));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut s, mut w) = (t.start.clone(), start.clone());
    for step in 0..steps {
        let at = || format!("{} seed {seed} step {step}", task.name);
        assert_eq!(
            Ok(t.goal_holds(&s)),
            holds(&task.goal, &w),
            "goal, {}",
            at()
        );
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

/// A goal the evaluator cannot read is a planner failure with its message,
/// not a give-up and not "not yet" (a symbolic env and the tabletop).
#[test]
fn a_goal_that_cannot_be_evaluated_is_a_failure_not_a_give_up() {
    use monologue::internals::lang::expr;
    use monologue::internals::planner::GiveUpReason;
    use monologue::internals::planner::search::plan;
    use monologue::internals::spec::types::SearchSpec;
    let mut c = Compiler::new();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for rel in [
        "specs/tasks/blocksworld/stack_three.yaml",
        "specs/tasks/sim/stack_blocks.yaml",
    ] {
        let task = c.compile_task(&root.join(rel)).unwrap();
        let scene = scene::sample(&task.sampler, &task.env.vocab, 0).unwrap();
        let env = task.open_env(&scene, 0);
        // `len` of a number fails whatever the state.
        let goal = expr::parse("len(3) > 0").unwrap();
        let err = plan(env.as_ref(), env.world(), &goal, &SearchSpec::default()).unwrap_err();
        match &err.why {
            GiveUpReason::Failed(why) => {
                assert!(
                    why.starts_with("the goal cannot be evaluated: "),
                    "{rel}: {why}"
                )
            }
            other => panic!("{rel}: {other:?}"),
        }
    }
}

/// The depot of `tests/fixtures/counter/` (bounded numbers: a battery, a
/// load per shelf, a count of pallets shelved): the grounded task's
/// successors are the env's, numbers included, along random walks long
/// enough to drain the battery and fill the shelves; its start state is
/// the start world (`charge` set to 3 by the env's start). The same for
/// the Tower of Hanoi beside it, whose size order is an attribute, and for
/// the aisles, declared with derived functions.
#[test]
fn grounded_successors_are_the_envs_with_numbers() {
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/counter/shelve_three.yaml"))
        .unwrap();
    for seed in 0..8 {
        walk(&task, seed, 40);
    }
    let (_, t) = ground(&task, 0);
    assert_eq!(
        t.world(&t.start).numbers,
        vec![("charge".to_string(), vec![], 3)]
    );
    // The Tower of Hanoi's `size(disc) < size(onto)`: an attribute, a
    // constant the grounding compiles away.
    let hanoi = Compiler::new()
        .compile_task(Path::new("tests/fixtures/counter/move_tower.yaml"))
        .unwrap();
    for seed in 0..4 {
        walk(&hanoi, seed, 40);
    }
    // The aisles of `tests/fixtures/aisles/`: derived functions (a location
    // from a fact, an integer from the pallets on a shelf) in
    // preconditions, a `when`-guarded `robot at aisle_of(shelf)` and a
    // `set left to free(shelf) - 1`, and the goal.
    let aisles = Compiler::new()
        .compile_task(Path::new("tests/fixtures/aisles/fill_aisle.yaml"))
        .unwrap();
    for seed in 0..8 {
        walk(&aisles, seed, 40);
    }
}

// ------------------------------------------------------------------ PDDL out

/// The planning venv's python and Fast Downward (`scripts/process-envs.sh`);
/// missing, the test fails saying how to make them.
pub(crate) fn planning_tools() -> (PathBuf, PathBuf) {
    let get = |var: &str| -> PathBuf {
        let p = std::env::var_os(var).map(PathBuf::from).unwrap_or_else(|| {
            panic!(
                "{var} is not set: run scripts/process-envs.sh install, then \
                 eval \"$(scripts/process-envs.sh env)\" (or scripts/test, which does both)"
            )
        });
        assert!(
            p.exists(),
            "{var}={} does not exist: run scripts/process-envs.sh install",
            p.display()
        );
        p
    };
    (
        get("MONOLOGUE_PLANNING_PYTHON"),
        get("MONOLOGUE_FAST_DOWNWARD"),
    )
}

pub(crate) fn monologue_cmd(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_monologue"))
        .args(args)
        .output()
        .unwrap()
}

/// unified-planning's verdict on plans (`scripts/pddl_validate.py`, one
/// parse): each plan's status (`VALID`, `INVALID`), or the parse error.
pub(crate) fn validate(python: &Path, dir: &Path, plans: &[&Path]) -> Result<Vec<String>, String> {
    let out = std::process::Command::new(python)
        .arg("scripts/pddl_validate.py")
        .arg(dir.join("domain.pddl"))
        .arg(dir.join("problem.pddl"))
        .args(plans)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    if out.status.code() == Some(2) || text.lines().count() != plans.len() {
        return Err(format!("{text}{}", String::from_utf8_lossy(&out.stderr)));
    }
    Ok(text
        .lines()
        .map(|l| l.rsplit(": ").next().unwrap_or("").to_string())
        .collect())
}

/// For a shipped task of each declared env: `monologue pddl` writes a
/// domain and problem unified-planning parses; the plan monologue's own
/// planner finds (`monologue plan`) is valid for it and the same plan less
/// its last step is not; Fast Downward (lama-first) finds a plan for it
/// that unified-planning also finds valid.
#[test]
fn pddl_out_validates_with_unified_planning_and_fast_downward() {
    let (python, fd) = planning_tools();
    let tasks = [
        "specs/tasks/blocksworld/reverse_tower.yaml",
        "specs/tasks/household/fetch_the_apple.yaml",
        "specs/tasks/kitchen/coke_in_top_drawer.yaml",
        "specs/tasks/sim/stack_blocks.yaml",
        // Derived functions (`aisle_of`, `free`) in preconditions, an
        // effect and the goal.
        "tests/fixtures/aisles/fill_aisle_plain.yaml",
    ];
    let root = std::env::temp_dir().join(format!("monologue-pddl-{}", std::process::id()));
    for task in tasks {
        let name = Path::new(task)
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .to_string();
        let dir = root.join(&name);
        let out = monologue_cmd(&["pddl", task, "--seed", "1", "--out", dir.to_str().unwrap()]);
        assert!(
            out.status.success(),
            "{task}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let domain = std::fs::read_to_string(dir.join("domain.pddl")).unwrap();
        assert!(domain.contains(":conditional-effects"), "{task}: {domain}");
        let actions: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("actions.json")).unwrap())
                .unwrap();
        let actions = actions.as_array().unwrap();
        // monologue's own plan, as PDDL action names.
        let out = monologue_cmd(&["plan", task, "--seed", "1", "--json"]);
        assert!(
            out.status.success(),
            "{task}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let steps = report["plan"].as_array().unwrap();
        assert!(!steps.is_empty(), "{task}: the goal holds at the start");
        let names: Vec<String> = steps
            .iter()
            .map(|s| {
                let a = actions
                    .iter()
                    .find(|a| a["skill"] == s["skill"] && a["args"] == s["args"])
                    .unwrap_or_else(|| panic!("{task}: no PDDL action for step {s}"));
                format!("({})", a["name"].as_str().unwrap())
            })
            .collect();
        let plan = dir.join("monologue.plan");
        std::fs::write(&plan, names.join("\n")).unwrap();
        let short = dir.join("short.plan");
        std::fs::write(&short, names[..names.len() - 1].join("\n")).unwrap();
        // Fast Downward.
        let fd_plan = dir.join("fd.plan");
        let out = std::process::Command::new(&python)
            .arg(&fd)
            .arg("--plan-file")
            .arg(&fd_plan)
            .args(["--alias", "lama-first"])
            .arg(dir.join("domain.pddl"))
            .arg(dir.join("problem.pddl"))
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{task}: Fast Downward: {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        let verdicts = validate(&python, &dir, &[&plan, &short, &fd_plan])
            .unwrap_or_else(|e| panic!("{task}: unified-planning cannot read the PDDL: {e}"));
        assert_eq!(
            verdicts,
            ["VALID", "INVALID", "VALID"],
            "{task}: monologue's plan, it less its last step, Fast Downward's plan"
        );
    }
    let _ = std::fs::remove_dir_all(&root);
}

/// An env without a declared model: a clear error and a non-zero exit,
/// and nothing written.
#[test]
fn pddl_out_refuses_an_env_without_a_model() {
    // (The textworld env starts its process from the same venv.)
    let _ = planning_tools();
    let dir = std::env::temp_dir().join(format!("monologue-pddl-none-{}", std::process::id()));
    let out = monologue_cmd(&[
        "pddl",
        "specs/tasks/textworld/twc.yaml",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("the env declares no model"), "{err}");
    assert!(!dir.join("domain.pddl").exists());
}

/// Numbers that effects `set` have no PDDL here: `monologue pddl` exits
/// 2 naming them, and writes nothing (no wrong PDDL without the numbers).
#[test]
fn pddl_out_refuses_numbers_it_cannot_express() {
    let dir = std::env::temp_dir().join(format!("monologue-pddl-numbers-{}", std::process::id()));
    let out = monologue_cmd(&[
        "pddl",
        "tests/fixtures/counter/shelve_three.yaml",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("numbers that effects `set` (`charge`, `load`, `moved`) have no PDDL"),
        "{err}"
    );
    assert!(!dir.join("domain.pddl").exists());
}

/// `type: pddl` with the real Fast Downward as the oracle's planner: the
/// blocksworld, household and kitchen tasks succeed at two seeds each
/// (the envs' failures and disturbances on: after an unexpected outcome
/// the planner is called again from the world as it is), and a goal no plan
/// reaches ends the episode as `planner_gave_up`, saying the external
/// planner found none; a command that fails ends it as `planner_error`
/// with the command's stderr.
#[test]
fn pddl_planner_runs_fast_downward() {
    let _ = planning_tools();
    let tasks = [
        "specs/tasks/blocksworld/reverse_tower.yaml",
        "specs/tasks/blocksworld/unstack_all.yaml",
        "specs/tasks/household/fetch_the_apple.yaml",
        "specs/tasks/kitchen/coke_in_top_drawer.yaml",
    ];
    let root = std::env::temp_dir().join(format!("monologue-pddl-run-{}", std::process::id()));
    std::fs::create_dir_all(&root).unwrap();
    let run = |task: &str, seed: &str| {
        let out_file = root.join(format!("ep-{seed}.jsonl"));
        let out = monologue_cmd(&[
            "run",
            task,
            "--planner",
            "specs/planners/fast_downward.yaml",
            "--seed",
            seed,
            "--out",
            out_file.to_str().unwrap(),
        ]);
        let record = std::fs::read_to_string(&out_file).unwrap_or_default();
        (out, record)
    };
    for task in tasks {
        for seed in ["0", "3"] {
            let (out, record) = run(task, seed);
            assert!(
                out.status.success(),
                "{task} seed {seed}: {}{}",
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
            let last = record.lines().last().unwrap_or("");
            assert!(last.contains("\"success\""), "{task} seed {seed}: {last}");
        }
    }
    // No plan: the cellar is behind a door whose key is not in the scene.
    let cwd = std::env::current_dir().unwrap();
    let task = std::fs::read_to_string("specs/tasks/household/fetch_the_apple.yaml")
        .unwrap()
        .replace(
            "env: ../../envs/household.yaml",
            &format!("env: {}", cwd.join("specs/envs/household.yaml").display()),
        )
        .replace(
            "format: ../../formats/household.yaml",
            &format!(
                "format: {}",
                cwd.join("specs/formats/household.yaml").display()
            ),
        )
        .replace(
            "goal: \"at('apple', 'kitchen') and held == none\"",
            "goal: \"at('apple', 'cellar') and held == none\"",
        );
    assert!(task.contains("'cellar') and held"), "{task}");
    let path = root.join("stuck.yaml");
    std::fs::write(&path, task).unwrap();
    let (out, record) = run(path.to_str().unwrap(), "0");
    assert!(!out.status.success());
    let last = record.lines().last().unwrap_or("");
    assert!(last.contains("planner_gave_up"), "{last}");
    assert!(
        last.contains("the external planner found no plan"),
        "{last}"
    );
    // A command that fails: planner_error with what it wrote to stderr.
    let planner = root.join("failing.yaml");
    std::fs::write(
        &planner,
        "kind: planner\nname: failing\ntype: pddl\ncommand: [/bin/sh, -c, 'echo boom >&2; exit 3']\n",
    )
    .unwrap();
    let out_file = root.join("failing.jsonl");
    let out = monologue_cmd(&[
        "run",
        "specs/tasks/blocksworld/stack_three.yaml",
        "--planner",
        planner.to_str().unwrap(),
        "--out",
        out_file.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    let record = std::fs::read_to_string(&out_file).unwrap();
    let last = record.lines().last().unwrap_or("");
    assert!(
        last.contains("planner_error") && last.contains("exit status: 3): boom"),
        "{last}"
    );
    let _ = std::fs::remove_dir_all(&root);
}

/// `monologue plan --json` on the shipped blocksworld's model over `n`
/// named blocks, from `start` to `goal` (pairs: block, what it rests on).
fn plan_blocks(n: usize, start: &[(&str, &str)], goal: &[(&str, &str)]) -> serde_json::Value {
    let dir = write_blocks(n, start, goal, "plan");
    let out = monologue_cmd(&["plan", dir.join("task.yaml").to_str().unwrap(), "--json"]);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["solved"], true, "{v}");
    v
}

/// A temp dir with `env.yaml` (the shipped blocksworld's model over `n`
/// named blocks) and `task.yaml` (from `start` to `goal`).
fn write_blocks(n: usize, start: &[(&str, &str)], goal: &[(&str, &str)], tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("monologue-bw{n}-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let blocks: String = (1..=n)
        .map(|i| format!("    b{i}: {{kind: block}}\n"))
        .collect();
    let env = format!(
        "kind: env\nname: blocksworld_bench\ndescription: named blocks\n\
         backend: symbolic\nvocabulary:\n  kinds:\n    block: {{}}\n  objects:\n{blocks}\
         \x20 locations:\n    table: {{tags: [surface]}}\npredicates:\n  clear:\n\
         \x20   params: {{x: object}}\n    def: \"not any o in objects: on(o, x)\"\n\
         \x20 directly_on:\n    params: {{x: object, y: object}}\n\
         \x20   def: \"stacked([x, y]) and bottom([x, y]) == y\"\nskills:\n\
         \x20 pick_up: {{object: object}}\n  put_on: {{object: object, place: place}}\n\
         \x20 done: {{}}\nactions:\n  pick_up:\n    pre: \"held == none and clear(object)\"\n\
         \x20   effects: [\"hold object\"]\n  put_on:\n\
         \x20   pre: \"held == object and place != object and (place == 'table' or clear(place))\"\n\
         \x20   effects: [\"put object on place\"]\n"
    );
    let format = Path::new("specs/formats/blocksworld.yaml")
        .canonicalize()
        .unwrap();
    let task = format!(
        "kind: task\nname: bw{n}\nenv: env.yaml\nformat: {}\nscene:\n  draw:\n\
         \x20   blocks: \"of_kind('block')\"\n  start:\n{}instruction: build the towers\n\
         goal: \"{}\"\nmax_steps: 1000\n",
        format.display(),
        start
            .iter()
            .map(|(a, b)| format!("    - \"on('{a}', '{b}')\"\n"))
            .collect::<String>(),
        goal.iter()
            .map(|(a, b)| format!("directly_on('{a}', '{b}')"))
            .collect::<Vec<_>>()
            .join(" and "),
    );
    std::fs::write(dir.join("env.yaml"), env).unwrap();
    std::fs::write(dir.join("task.yaml"), task).unwrap();
    dir
}

/// Along seeded random walks, the relaxed graph with groups (nodes with
/// the same children counted once) gives what the graph without them
/// gives: the same hFF, the same preferred operators, the same hmax.
/// Which of two equally cheap supporters the relaxed plan takes depends on
/// the order nodes are reached in; the groups keep that order, so no plan
/// changes. The shipped tasks, and twelve blocks, where the 13 actions
/// that need `clear(p)` each make a group.
fn graphs_agree(task: &CompiledTask, seed: u64, steps: usize) -> usize {
    use grounded::relaxed::{Graph, Heuristic};
    let (_, t) = ground(task, seed);
    let (mut grouped, mut plain) = (Graph::new(&t), Graph::ungrouped(&t));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut s = t.start.clone();
    let (mut p, mut q) = (vec![], vec![]);
    for step in 0..steps {
        for h in [Heuristic::Ff, Heuristic::Max] {
            let a = grouped.eval(&s, h, &mut p);
            let b = plain.eval(&s, h, &mut q);
            let at = format!("{} seed {seed} step {step} {h:?}", task.name);
            assert_eq!(a, b, "value, {at}");
            assert_eq!(p, q, "preferred, {at}");
        }
        let next: Vec<Vec<u32>> = t
            .actions
            .iter()
            .filter_map(|a| t.successor(a, &s))
            .collect();
        if next.is_empty() {
            break;
        }
        s = next[rng.random_range(0..next.len())].clone();
    }
    grouped.groups()
}

#[test]
fn grouped_relaxed_graph_evaluates_as_the_ungrouped() {
    let mut c = Compiler::new();
    for path in shipped_tasks() {
        let task = c.compile_task(&path).unwrap();
        for seed in 0..3 {
            graphs_agree(&task, seed, 20);
        }
    }
    let start: Vec<(String, String)> = (1..=12)
        .map(|i| {
            (
                format!("b{i}"),
                if i % 3 == 1 {
                    "table".into()
                } else {
                    format!("b{}", i - 1)
                },
            )
        })
        .collect();
    let goal: Vec<(String, String)> = (2..=12)
        .map(|i| (format!("b{}", i - 1), format!("b{i}")))
        .collect();
    fn pairs(v: &[(String, String)]) -> Vec<(&str, &str)> {
        v.iter().map(|(a, b)| (a.as_str(), b.as_str())).collect()
    }
    let dir = write_blocks(12, &pairs(&start), &pairs(&goal), "groups");
    let task = c.compile_task(&dir.join("task.yaml")).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let groups = graphs_agree(&task, 0, 60);
    assert!(groups >= 12, "{groups} groups");
}

/// Sixteen blocks (instance 0 of `benches/planning_compare.py`'s 16-block
/// set): the first search finds a plan in a couple of hundred evaluations
/// (Fast Downward's lama-first evaluates 81 states). When the relaxed plan
/// put a held block onto another block, which the plan must still pick
/// up, rather than on the table (equally cheap relaxed), it took 21,946.
#[test]
fn sixteen_blocks_take_hundreds_of_evaluations_not_thousands() {
    let start = [
        ("b4", "table"),
        ("b2", "table"),
        ("b10", "b2"),
        ("b6", "b10"),
        ("b9", "b6"),
        ("b7", "b4"),
        ("b16", "b7"),
        ("b5", "table"),
        ("b3", "b9"),
        ("b12", "b3"),
        ("b11", "b5"),
        ("b1", "b11"),
        ("b13", "b16"),
        ("b15", "b13"),
        ("b14", "table"),
        ("b8", "b14"),
    ];
    let goal = [
        ("b11", "b13"),
        ("b9", "b11"),
        ("b4", "b9"),
        ("b1", "b15"),
        ("b7", "b16"),
        ("b6", "b4"),
        ("b3", "b7"),
        ("b2", "b1"),
        ("b10", "b12"),
        ("b14", "b6"),
        ("b8", "b14"),
    ];
    let v = plan_blocks(16, &start, &goal);
    let first = v["stats"]["first_evaluations"].as_u64().unwrap();
    assert!(first < 500, "{first} evaluations: {v}");
    assert!(v["stats"]["first_length"].as_u64().unwrap() < 100, "{v}");
    assert!(v["length"].as_u64().unwrap() <= 50, "{v}");
}

/// Twenty blocks (instance 3 of the 20-block set), whose goal is nearly
/// met in a trap: breaking ties in the hFF queues by the count of unmet
/// goal conjuncts led the first search deep into it (6,819 evaluations,
/// and a 30-block instance unsolved in 10 s). The count has queues of its
/// own now, as LAMA's landmark count does, and the hFF queues are first in
/// first out among equals: 204 (Fast Downward: 397).
#[test]
fn twenty_blocks_escape_a_nearly_met_goal() {
    let start = [
        ("b14", "table"),
        ("b1", "b14"),
        ("b16", "table"),
        ("b7", "b16"),
        ("b17", "table"),
        ("b11", "b1"),
        ("b3", "b7"),
        ("b13", "table"),
        ("b6", "b3"),
        ("b5", "b6"),
        ("b20", "table"),
        ("b2", "b11"),
        ("b15", "b5"),
        ("b18", "b15"),
        ("b19", "b13"),
        ("b10", "b20"),
        ("b8", "table"),
        ("b12", "b18"),
        ("b4", "b12"),
        ("b9", "b8"),
    ];
    let goal = [
        ("b18", "b17"),
        ("b15", "b7"),
        ("b3", "b18"),
        ("b4", "b16"),
        ("b6", "b4"),
        ("b9", "b3"),
        ("b1", "b9"),
        ("b10", "b14"),
        ("b2", "b15"),
        ("b19", "b6"),
        ("b11", "b2"),
        ("b20", "b1"),
        ("b12", "b19"),
        ("b13", "b20"),
        ("b8", "b10"),
        ("b5", "b12"),
    ];
    let v = plan_blocks(20, &start, &goal);
    let first = v["stats"]["first_evaluations"].as_u64().unwrap();
    assert!(first < 1_000, "{first} evaluations: {v}");
    assert!(v["length"].as_u64().unwrap() <= 80, "{v}");
}

/// Plan neighbourhood graph search, given room to see every state near a
/// long plan (five blocks: the whole state space), returns a shortest plan
/// (the length optimal A* finds), valid from the start; with no room it
/// returns the plan as it was.
#[test]
fn plan_neighbourhood_search_finds_a_shortest_plan_around_a_long_one() {
    use grounded::relaxed::Graph;
    use grounded::search::{Budget, Mode, Searcher, solve};
    let start = [
        ("b1", "table"),
        ("b2", "b1"),
        ("b3", "b2"),
        ("b4", "table"),
        ("b5", "b4"),
    ];
    let goal = [("b3", "b4"), ("b1", "b3"), ("b5", "b2")];
    let dir = write_blocks(5, &start, &goal, "pngs");
    let task = Compiler::new()
        .compile_task(&dir.join("task.yaml"))
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let (_, t) = ground(&task, 0);
    let budget = Budget {
        states: 1_000_000,
        deadline: None,
        bytes: 1 << 30,
    };
    let mut graph = Graph::new(&t);
    let shortest = solve(&t, &t.start, &mut graph, Mode::Optimal, budget)
        .0
        .unwrap()
        .len();
    // A seeded random walk of 40 steps, then a plan from where it ends.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut s = t.start.clone();
    let mut long = vec![];
    for _ in 0..40 {
        let next: Vec<(u32, Vec<u32>)> = (0..t.actions.len() as u32)
            .filter_map(|a| t.successor(&t.actions[a as usize], &s).map(|n| (a, n)))
            .collect();
        let (a, n) = next[rng.random_range(0..next.len())].clone();
        long.push(a);
        s = n;
    }
    let rest = Searcher::new(&t, &s, &mut graph, budget).gbfs().unwrap();
    long.extend(rest);
    assert!(long.len() > shortest + 10, "{} vs {shortest}", long.len());
    let mut searcher = Searcher::new(&t, &t.start, &mut graph, budget);
    assert_eq!(searcher.neighbourhood(long.clone(), 0), long);
    let found = searcher.neighbourhood(long.clone(), 1_000_000);
    assert_eq!(found.len(), shortest, "{found:?}");
    let mut s = t.start.clone();
    for &a in &found {
        s = t.successor(&t.actions[a as usize], &s).expect("applicable");
    }
    assert!(t.goal_holds(&s));
}
