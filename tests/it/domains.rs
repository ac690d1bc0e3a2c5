//! The example domains declared on the symbolic backend (blocksworld,
//! household; the fixtures' warehouse, forklift and counter depot): their specs check clean, the oracle solves every task at
//! seeds 0..19, and every episode replays identically against its
//! recorded feedback and against the env run again.

use crate::common::{planner, record, tmp};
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
    .collect();
    checks_solves_and_replays(name, &files, &tasks(name));
}

/// `files` check clean; the oracle solves each of `tasks` at seeds 0..19,
/// and every episode replays identically, recorded and live.
fn checks_solves_and_replays(name: &str, files: &[PathBuf], tasks: &[PathBuf]) {
    let report = monologue::check_paths(files).unwrap();
    assert!(report.errors.is_empty(), "{:?}", report.errors);
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    let dir = tmp(name);
    let mut c = Compiler::new();
    let cfg = planner(PlannerType::Oracle);
    for path in tasks {
        let task = c.compile_task(path).unwrap();
        for seed in 0..20 {
            let out = dir.join(format!("{}-{seed}.jsonl", task.name));
            let t = record(&task, seed, &cfg, &out);
            let o = t.outcome.as_ref().unwrap();
            assert!(o.success, "{} seed {seed}: {o:?}", path.display());
            let again =
                task_of(&t, &out, &monologue::internals::replay::Against::Recorded).unwrap();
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

/// The warehouse of `tests/fixtures/warehouse/`, declared with filters: a
/// capacity (`count([...]) < 2` in a predicate a precondition calls), the
/// front pallet (`first([...])`), a rule whose condition counts, a channel
/// of filtered lists and a count, and goals over them.
#[test]
fn a_warehouse_declared_with_filters_checks_solves_and_replays() {
    let dir = Path::new("tests/fixtures/warehouse");
    let tasks = [
        dir.join("fill_the_shelves.yaml"),
        dir.join("red_in_front.yaml"),
    ];
    let mut files = vec![
        dir.join("warehouse.yaml"),
        dir.join("warehouse_format.yaml"),
    ];
    files.extend(tasks.iter().cloned());
    checks_solves_and_replays("warehouse", &files, &tasks);
}

/// The warehouse's channel renders the filters' lists and counts as the
/// world has them: every line's count of shelves with room agrees with its
/// lists, a pallet that slid off a full shelf (the rule fails the action)
/// is gone from that shelf's list on the next line, and every episode ends
/// with two pallets on each shelf.
#[test]
fn the_warehouse_channel_shows_what_the_filters_select() {
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("tests/fixtures/warehouse/fill_the_shelves.yaml"))
        .unwrap();
    let dir = tmp("warehouse-channel");
    let cfg = planner(PlannerType::Oracle);
    let mut slid = 0;
    for seed in 0..20 {
        let t = record(&task, seed, &cfg, &dir.join(format!("{seed}.jsonl")));
        assert!(t.outcome.as_ref().unwrap().success, "seed {seed}");
        let mut lines = vec![];
        let mut pending: Option<(String, String)> = None;
        for e in &t.events {
            let d = &e.data;
            if e.kind == "act"
                && let Some(why) = d.get("disturbance").and_then(|v| v.as_str())
                && let Some((pallet, shelf)) = why.split_once(" slid off the shelf ")
            {
                assert_eq!(d["ok"], false, "seed {seed}: {d:?}");
                pending = Some((
                    pallet.trim_start_matches("the ").to_string(),
                    shelf.to_string(),
                ));
                slid += 1;
            }
            if e.kind != "shelves" {
                continue;
            }
            let items = |k: &str| -> Vec<String> {
                d[k].as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_str().unwrap().to_string())
                    .collect()
            };
            let (a, b) = (items("a"), items("b"));
            let free = d["free"].as_i64().unwrap();
            assert_eq!(
                free,
                (a.len() < 2) as i64 + (b.len() < 2) as i64,
                "seed {seed}: {d:?}"
            );
            if let Some((pallet, shelf)) = pending.take() {
                let list = if shelf == "a" { &a } else { &b };
                assert!(
                    !list.contains(&pallet),
                    "seed {seed}: {pallet} still on {shelf}: {d:?}"
                );
                assert_eq!(list.len(), 1, "seed {seed}: {d:?}");
            }
            lines.push((a, b, free));
        }
        let (a, b, free) = lines.last().unwrap();
        let mut all: Vec<&String> = a.iter().chain(b).collect();
        all.sort();
        all.dedup();
        assert_eq!(
            (a.len(), b.len(), *free, all.len()),
            (2, 2, 0, 4),
            "seed {seed}"
        );
    }
    assert!(slid > 0, "no pallet slid off a full shelf in 20 seeds");
}

/// The forklift warehouse of `tests/fixtures/forklift/`: skill arguments
/// typed by the kind `pallet`, and shelves drawn from the locations tagged
/// `shelf`.
#[test]
fn a_forklift_with_typed_arguments_checks_solves_and_replays() {
    let root = Path::new("tests/fixtures/forklift");
    let tasks: Vec<PathBuf> = ["shelve_pallet.yaml", "clear_dock.yaml"]
        .iter()
        .map(|f| root.join("tasks").join(f))
        .collect();
    let files: Vec<PathBuf> = [
        "warehouse.yaml",
        "warehouse_format.yaml",
        "warehouse_suite.yaml",
    ]
    .iter()
    .map(|f| root.join(f))
    .chain(tasks.iter().cloned())
    .collect();
    checks_solves_and_replays("forklift", &files, &tasks);
}

/// The depot of `tests/fixtures/counter/`, declared with bounded numbers:
/// a battery each drive spends and `recharge` fills, a load per shelf (a
/// capacity as a counter), a count of pallets shelved in the goal, and a
/// channel of numbers.
#[test]
fn a_depot_with_bounded_numbers_checks_solves_and_replays() {
    let root = Path::new("tests/fixtures/counter");
    let tasks = [root.join("shelve_three.yaml")];
    let mut files = vec![root.join("depot.yaml"), root.join("depot_format.yaml")];
    files.extend(tasks.iter().cloned());
    checks_solves_and_replays("counter", &files, &tasks);
}

/// The depot's `battery` channel shows the numbers as the world has them:
/// the charge never leaves 0..3, each drive that worked spends one and a
/// recharge fills it, `moved` counts the lowers that worked, and the free
/// places go down with it; every episode ends with three shelved.
#[test]
fn the_depot_battery_line_follows_its_numbers() {
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/counter/shelve_three.yaml"))
        .unwrap();
    let dir = tmp("counter-battery");
    let cfg = planner(PlannerType::Oracle);
    let mut recharges = 0;
    for seed in 0..20 {
        let t = record(&task, seed, &cfg, &dir.join(format!("{seed}.jsonl")));
        assert!(t.outcome.as_ref().unwrap().success, "seed {seed}");
        let (mut charge, mut moved, mut skill, mut ok) = (3, 0, String::new(), false);
        for e in &t.events {
            let d = &e.data;
            if e.kind == "act" {
                skill = d["skill"].as_str().unwrap_or("").to_string();
                ok = d["ok"] == true;
            }
            if e.kind != "battery" {
                continue;
            }
            let (c, m, room) = (
                d["charge"].as_i64().unwrap(),
                d["moved"].as_i64().unwrap(),
                d["room"].as_i64().unwrap(),
            );
            assert!((0..=3).contains(&c), "seed {seed}: {d:?}");
            let want = match (skill.as_str(), ok) {
                ("drive", true) => charge - 1,
                ("recharge", true) => 3,
                _ => charge,
            };
            recharges += usize::from(skill == "recharge");
            assert_eq!(c, want, "seed {seed} after {skill}: {d:?}");
            assert_eq!(
                m,
                moved + i64::from(skill == "lower" && ok),
                "seed {seed}: {d:?}"
            );
            assert_eq!(room, 4 - m, "seed {seed}: {d:?}");
            (charge, moved) = (c, m);
        }
        assert_eq!(moved, 3, "seed {seed}");
    }
    assert!(recharges >= 20, "only {recharges} recharges in 20 episodes");
}

/// A `set` is checked to keep its number in range where it runs: a
/// disturbance rule that drains the battery checks clean when its `when`
/// (or a `when ...:` around the effect) keeps the charge above 0, and is
/// refused without one; a number set out of its range at run time is
/// refused with the reason, the world unchanged.
#[test]
fn a_set_checks_clean_only_when_its_guard_bounds_it() {
    let dir = tmp("number-guards");
    let env = std::fs::canonicalize("tests/fixtures/counter/depot.yaml").unwrap();
    let write = |name: &str, rule: &str| {
        let path = dir.join(name);
        std::fs::write(
            &path,
            format!(
                "kind: env\nextends: {}\nname: guarded\npolicy:\n  disturbances:\n    - after: [lift]\n      rate: 0.1\n{rule}      says: the battery ran down\n",
                env.display()
            ),
        )
        .unwrap();
        monologue::check_paths(&[path]).unwrap()
    };
    let drain = "[\"set charge to charge - 1\"]";
    let ok = write(
        "when.yaml",
        &format!("      when: \"charge >= 1\"\n      effects: {drain}\n"),
    );
    assert!(ok.errors.is_empty(), "{:?}", ok.errors);
    let ok = write(
        "inner.yaml",
        "      effects: [\"when 0 < charge: set charge to charge - 1\"]\n",
    );
    assert!(ok.errors.is_empty(), "{:?}", ok.errors);
    let bad = write("bare.yaml", &format!("      effects: {drain}\n"));
    assert_eq!(bad.errors.len(), 1, "{:?}", bad.errors);
    assert!(
        bad.errors[0]
            .to_string()
            .contains("`charge - 1` can be -1 here"),
        "{}",
        bad.errors[0]
    );
    // A guard on another number bounds nothing here.
    let bad = write(
        "other.yaml",
        &format!("      when: \"moved > 0\"\n      effects: {drain}\n"),
    );
    assert_eq!(bad.errors.len(), 1, "{:?}", bad.errors);

    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/counter/shelve_three.yaml"))
        .unwrap();
    let scene = task.scene(0).unwrap();
    let (mut world, broken) =
        monologue::internals::env::symbolic::start_world(&task.env.vocab, &scene);
    assert!(broken.is_none());
    assert_eq!(world.number("charge", &[]), Some(3));
    let why = world.set_number("charge", vec![], 4).unwrap_err();
    assert_eq!(why, "charge cannot be 4: its range is 0..3");
    let why = world
        .set_number("load", vec!["shelf a".into()], -1)
        .unwrap_err();
    assert_eq!(why, "load(shelf a) cannot be -1: its range is 0..2");
    assert_eq!(world.number("charge", &[]), Some(3));
    assert_eq!(world.number("load", &["shelf a"]), Some(0));
    world.set_number("load", vec!["shelf a".into()], 2).unwrap();
    assert_eq!(world.number("load", &["SHELF A"]), Some(2));
}

/// The aisles of `tests/fixtures/aisles/`, declared with derived
/// functions: `aisle_of(s)` (a location, from a fact) in preconditions, an
/// effect and the goal, `free(s)` (an integer, from the pallets on a
/// shelf) in a precondition, a `set` and the goal, `stock(a)` (a list) and
/// `room` (no parameters) in a channel.
#[test]
fn aisles_declared_with_derived_functions_check_solve_and_replay() {
    let root = Path::new("tests/fixtures/aisles");
    let tasks = [
        root.join("fill_aisle.yaml"),
        root.join("fill_aisle_plain.yaml"),
    ];
    let mut files = vec![
        root.join("aisles.yaml"),
        root.join("aisles_plain.yaml"),
        root.join("aisles_format.yaml"),
    ];
    files.extend(tasks.iter().cloned());
    checks_solves_and_replays("aisles", &files, &tasks);
}

/// The aisles' `stock` line shows the derived functions as the world has
/// them: `room` goes down by one with each lower that worked (and never
/// otherwise), `left` is what the shelf just lowered onto has left (set
/// from `free(shelf) - 1`), `here` lists the pallets of the aisle the
/// forklift is in (none at the dock) and grows by the pallet lowered;
/// each episode ends with the drawn aisle's shelves full.
#[test]
fn the_aisles_stock_line_follows_the_derived_functions() {
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/aisles/fill_aisle.yaml"))
        .unwrap();
    let dir = tmp("aisles-stock");
    let cfg = planner(PlannerType::Oracle);
    let mut aisles = std::collections::BTreeSet::new();
    let mut failed_lowers = 0;
    for seed in 0..20 {
        let t = record(&task, seed, &cfg, &dir.join(format!("{seed}.jsonl")));
        assert!(t.outcome.as_ref().unwrap().success, "seed {seed}");
        let (mut room, mut here, mut lowered) = (6, vec![], 0);
        let mut last: Option<(String, bool, String, Vec<String>)> = None;
        let mut filled: std::collections::HashMap<String, i64> = Default::default();
        for e in &t.events {
            let d = &e.data;
            if e.kind == "act" {
                let arg = |k: &str| d.get(k).and_then(|v| v.as_str()).unwrap_or("").to_string();
                last = Some((
                    arg("skill"),
                    d["ok"] == true,
                    arg("shelf"),
                    vec![arg("pallet")],
                ));
            }
            if e.kind != "stock" {
                continue;
            }
            let (form, ok, shelf, pallet) = last.clone().unwrap();
            let r = d["room"].as_i64().unwrap();
            let h: Vec<String> = d["here"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_str().unwrap().to_string())
                .collect();
            let lower = form == "lower" && ok;
            failed_lowers += usize::from(form == "lower" && !ok);
            assert_eq!(
                r,
                room - i64::from(lower),
                "seed {seed} after {form}: {d:?}"
            );
            if lower {
                let n = filled.entry(shelf.clone()).or_default();
                *n += 1;
                assert_eq!(d["left"].as_i64().unwrap(), 2 - *n, "seed {seed}: {d:?}");
                let mut want = here.clone();
                want.extend(pallet);
                want.sort();
                let mut got = h.clone();
                got.sort();
                assert_eq!(got, want, "seed {seed} after lowering: {d:?}");
                lowered += 1;
            }
            if form == "back" && ok {
                assert!(
                    h.is_empty(),
                    "seed {seed}: nothing is stored at the dock: {d:?}"
                );
            }
            (room, here) = (r, h);
        }
        let aisle = t
            .events
            .iter()
            .find(|e| e.kind == "instruction")
            .and_then(|e| e.data["instruction"].as_str())
            .and_then(|i| i.strip_prefix("fill the shelves of "))
            .unwrap_or("")
            .to_string();
        let want = if aisle == "aisle 1" { 2 } else { 4 };
        assert_eq!((lowered, room), (want, 6 - want), "seed {seed} ({aisle})");
        aisles.insert(aisle);
    }
    assert_eq!(
        aisles.len(),
        2,
        "the draws should give both aisles: {aisles:?}"
    );
    assert!(failed_lowers > 0, "no lower failed in 20 seeds");
}

/// `text_feedback`, whose belief is filtered by the `stock` line (the
/// derived functions rendered on each world it keeps), fills the aisle at
/// every seed, as the oracle does.
#[test]
fn text_feedback_fills_the_aisle_reading_the_stock_line() {
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/aisles/fill_aisle.yaml"))
        .unwrap();
    let cfg = planner(PlannerType::TextFeedback);
    for seed in 0..10 {
        let (o, _) = crate::common::run(&task, seed, &cfg);
        assert!(o.success, "seed {seed}: {o:?}");
    }
}

/// A derived function's value is checked against its `returns:` when it
/// is made: an item of a mixed list (a type `check` cannot tell) that is
/// none where an integer is declared is an error naming the function when
/// the world evaluates it; `check` refuses none written plainly.
#[test]
fn a_function_value_of_another_type_is_an_error_when_made() {
    use monologue::internals::lang::evaluator::Value;
    let dir = tmp("function-returns");
    let env = std::fs::canonicalize("tests/fixtures/aisles/aisles.yaml").unwrap();
    let write = |name: &str, def: &str| {
        let path = dir.join(name);
        std::fs::write(
            &path,
            format!(
                "kind: env\nextends: {}\nname: mixed\nfunctions:\n  odd:\n    params: {{s: location}}\n    returns: int\n    def: \"{def}\"\n",
                env.display()
            ),
        )
        .unwrap();
        path
    };
    let plain = write("plain.yaml", "none");
    let report = monologue::check_paths(&[plain]).unwrap();
    assert_eq!(report.errors.len(), 1, "{:?}", report.errors);
    assert!(
        report.errors[0]
            .to_string()
            .contains("function `odd` returns an integer, but its definition gives none"),
        "{}",
        report.errors[0]
    );
    let mixed = write("mixed.yaml", "[1, none, 1][free(s)]");
    let report = monologue::check_paths(std::slice::from_ref(&mixed)).unwrap();
    assert!(report.errors.is_empty(), "{:?}", report.errors);
    let mut c = Compiler::new();
    let compiled = c.compile_env(&mixed, None, None).unwrap();
    let task = c
        .compile_task(Path::new("tests/fixtures/aisles/fill_aisle.yaml"))
        .unwrap();
    let scene = task.scene(0).unwrap();
    let vocab = std::sync::Arc::new(compiled.vocab.clone());
    let (world, broken) = monologue::internals::env::symbolic::start_world(&vocab, &scene);
    assert!(broken.is_none());
    let shelf = |n: &str| [Value::Loc(n.into())];
    // Every shelf is empty at the start: `[1, none, 1][2]` is 1.
    assert_eq!(
        world.call_pure("odd", &shelf("shelf a")),
        Some(Ok(Value::Int(1)))
    );
    let mut full = world.clone();
    let pallet = full.objects[0].info.name.clone();
    full.object_mut(&pallet).unwrap().support =
        monologue::internals::env::world::Support::Location("shelf a".into());
    assert_eq!(
        full.call_pure("odd", &shelf("shelf a")),
        Some(Err(
            "in function `odd`: it gives none, but it returns an integer".to_string()
        ))
    );
}

/// The Tower of Hanoi of `tests/fixtures/counter/`: the size order is an
/// integer attribute (a kind's default, each object's own over it) that a
/// precondition compares (`size(disc) < size(onto)`); the oracle moves the
/// four-disc tower (15 moves when no move fails).
#[test]
fn a_hanoi_with_numeric_attributes_checks_solves_and_replays() {
    let root = Path::new("tests/fixtures/counter");
    let tasks = [root.join("move_tower.yaml")];
    let mut files = vec![root.join("hanoi.yaml"), root.join("hanoi_format.yaml")];
    files.extend(tasks.iter().cloned());
    checks_solves_and_replays("hanoi", &files, &tasks);
}

/// An attribute reads as `size(d)` and as `d.size`: an object's own value
/// over its kind's, `none` for what has none (a peg), comparable as
/// integers; a move onto a smaller disc fails with the skill's reason.
#[test]
fn attributes_read_as_functions_and_fields() {
    use monologue::internals::env::world::Reading;
    use monologue::internals::env::{Action, open};
    use monologue::internals::lang::evaluator::{Value, eval};
    use monologue::internals::lang::expr::parse;
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/counter/move_tower.yaml"))
        .unwrap();
    let scene = task.scene(0).unwrap();
    let env = open(
        &task.env.spec,
        task.env.vocab.clone(),
        &scene,
        0,
        &Default::default(),
    );
    let ev = |w: &monologue::internals::env::world::World, src: &str| {
        eval(&parse(src).unwrap(), &mut Reading(w)).unwrap()
    };
    let w = env.world().clone();
    assert_eq!(ev(&w, "size('tiny disc')"), Value::Int(1));
    assert_eq!(ev(&w, "size('huge disc')"), Value::Int(4));
    assert_eq!(ev(&w, "count([d in discs if d.size > 2])"), Value::Int(2));
    assert_eq!(
        ev(&w, "first(discs).size == size(first(discs))"),
        Value::Bool(true)
    );
    assert_eq!(ev(&w, "size('left peg')"), Value::None);
    assert_eq!(
        ev(&w, "size('small disc') < size('large disc')"),
        Value::Bool(true)
    );
    let action = |disc: &str, onto: &str| Action {
        skill: "move".into(),
        args: [("disc", disc), ("onto", onto)]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect(),
    };
    let moved = env.model(&w, &action("tiny disc", "middle peg")).unwrap();
    let why = env
        .model(&moved, &action("small disc", "tiny disc"))
        .unwrap_err()
        .to_string();
    assert!(
        why.contains("the small disc cannot go onto the tiny disc"),
        "{why}"
    );
    assert!(
        env.model(&moved, &action("small disc", "right peg"))
            .is_ok()
    );
}

/// A sampled location is a place, not a scene object: `shelves` draws two
/// distinct shelves, the pallet starts on the first and the goal names
/// the second; across seeds every shelf is drawn.
#[test]
fn a_draw_of_tagged_locations_names_places() {
    let task = Compiler::new()
        .compile_task(Path::new(
            "tests/fixtures/forklift/tasks/shelve_pallet.yaml",
        ))
        .unwrap();
    let mut drawn = std::collections::BTreeSet::new();
    for seed in 0..20 {
        let scene = task.scene(seed).unwrap();
        let shelves = scene.names["shelves"].to_json();
        let shelves: Vec<&str> = shelves
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap())
            .collect();
        assert_eq!(shelves.len(), 2, "seed {seed}: {shelves:?}");
        assert_ne!(shelves[0], shelves[1]);
        for s in &shelves {
            assert!(
                task.env.vocab.locations[*s]
                    .tags
                    .contains(&"shelf".to_string())
            );
            assert!(
                !scene.objects.iter().any(|o| o == s),
                "seed {seed}: {s} became an object"
            );
            drawn.insert(s.to_string());
        }
        assert_eq!(scene.names["shelf"].to_json(), shelves[1], "seed {seed}");
    }
    assert_eq!(drawn.len(), 4, "{drawn:?}");
}

/// The env refuses an argument of the wrong kind as a failed action (no
/// panic, the world unchanged), and its successors, which planners
/// search, never lift a crate.
#[test]
fn the_env_refuses_an_argument_of_the_wrong_kind() {
    use monologue::internals::env::{Action, open};
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/forklift/tasks/clear_dock.yaml"))
        .unwrap();
    for seed in 0..6 {
        let scene = task.scene(seed).unwrap();
        let kind_of = |o: &String| task.env.vocab.objects[o].kind.clone().unwrap();
        let crate_ = scene
            .objects
            .iter()
            .find(|o| kind_of(o) == "crate")
            .unwrap();
        let mut env = open(
            &task.env.spec,
            task.env.vocab.clone(),
            &scene,
            seed,
            &Default::default(),
        );
        let lifts: Vec<String> = env
            .successors(env.world())
            .into_iter()
            .filter(|(a, _)| a.skill == "lift")
            .map(|(a, _)| a.args["pallet"].clone())
            .collect();
        assert!(!lifts.is_empty(), "seed {seed}");
        assert!(
            lifts.iter().all(|p| kind_of(p) == "pallet"),
            "seed {seed}: {lifts:?}"
        );
        let before = format!("{:?}", env.world().objects);
        let a = Action {
            skill: "lift".into(),
            args: [("pallet".to_string(), crate_.clone())]
                .into_iter()
                .collect(),
        };
        let r = env.execute(&a).unwrap();
        assert!(!r.ok, "seed {seed}: lifting the {crate_} worked");
        assert_eq!(
            r.detail.as_deref(),
            Some(
                format!("the {crate_} is not a pallet: lift takes a pallet as its pallet").as_str()
            )
        );
        assert_eq!(format!("{:?}", env.world().objects), before);
    }
}

/// A ReAct-style format with its own kind names (`plan` carries the
/// sub-goals, `think` is the thought, `do` the action) and relations that
/// say "sits on top of": declared roles and text conventions make the
/// built-in planners write its style and the scene channel track its
/// sub-goals.
#[test]
fn a_format_with_its_own_roles_and_phrasing() {
    let path = Path::new("tests/fixtures/react/stack.yaml");
    let report = monologue::check_paths(&[path.to_path_buf()]).unwrap();
    assert!(report.errors.is_empty(), "{:?}", report.errors);
    let dir = tmp("react");
    let mut c = Compiler::new();
    let task = c.compile_task(path).unwrap();
    let mut articles = 0;
    for kind in [PlannerType::Oracle, PlannerType::TextFeedback] {
        let cfg = planner(kind);
        for seed in 0..10 {
            let out = dir.join(format!("{kind:?}-{seed}.jsonl"));
            let t = record(&task, seed, &cfg, &out);
            assert!(t.outcome.as_ref().unwrap().success, "{kind:?} {seed}");
            let of = |k: &'static str| t.events.iter().filter(move |e| e.kind == k);
            let steps = of("plan").next().unwrap().data["steps"]
                .as_array()
                .unwrap()
                .len();
            assert_eq!(steps, 2, "{kind:?} {seed}: {:?}", t.events);
            // Every thought before the end names what is not done yet, negated.
            for e in of("think").filter(|e| e.form.as_deref() == Some("todo")) {
                let left = e.data["left"].as_str().unwrap();
                assert!(left.contains("does not sit on top of"), "{left}");
                assert!(!left.contains(" sits on top of"), "{left}");
            }
            // The scene line reports the sub-goals done: never empty after a
            // placement that succeeded, complete at the end.
            let scenes: Vec<usize> = of("scene")
                .map(|e| e.data["done"].as_array().unwrap().len())
                .collect();
            assert!(scenes.iter().all(|n| *n > 0), "{kind:?} {seed}: {scenes:?}");
            assert_eq!(scenes.last(), Some(&2), "{kind:?} {seed}");
            // "a" or "an" as the picked object's name begins.
            for e in of("do").filter(|e| e.form.as_deref() == Some("pick_place")) {
                let pick = e.data["pick"].as_str().unwrap();
                let want = if pick.starts_with(['a', 'e', 'i', 'o', 'u']) {
                    "an"
                } else {
                    "a"
                };
                assert!(
                    e.text.contains(&format!("move {want} {pick} ")),
                    "{}",
                    e.text
                );
                articles += usize::from(want == "an");
            }
        }
    }
    assert!(articles > 0, "no object starting with a vowel was moved");
}

/// `KEY: !remove` in a file that extends another takes the key out of the
/// base: an env narrowed to four colors and no corners.
#[test]
fn extends_removes_keys_marked_remove() {
    let path = Path::new("tests/fixtures/extends/four_colors.yaml");
    let report = monologue::check_paths(&[path.to_path_buf()]).unwrap();
    assert!(report.errors.is_empty(), "{:?}", report.errors);
    let env = Compiler::new().compile_env(path, None, None).unwrap();
    let colors: Vec<&str> = env.vocab.colors.keys().map(String::as_str).collect();
    assert_eq!(colors, ["blue", "red", "green", "gray"]);
    assert_eq!(env.vocab.locations.len(), 5);
    assert!(env.vocab.locations.keys().all(|l| !l.contains("corner")));
    let predicates: Vec<&str> = env
        .vocab
        .predicates
        .iter()
        .map(|p| p.name.as_str())
        .collect();
    assert_eq!(predicates, ["clear"]);
    // Objects are made from the colors left: no yellow block.
    assert!(env.vocab.objects.contains_key("red block"));
    assert!(!env.vocab.objects.contains_key("yellow block"));
}

/// The declared kitchen (`specs/envs/kitchen.yaml`, on the symbolic backend)
/// keeps the hand-written kitchen's rules: reach, a full gripper, drawers
/// at the near counter, put-down into an open drawer, and failure details
/// that name the objects.
#[test]
fn the_declared_kitchen_keeps_the_kitchen_rules() {
    use monologue::internals::env::scene::{Fact, Scene};
    use monologue::internals::env::{Action, open};
    let env = Compiler::new()
        .compile_env(Path::new("specs/envs/kitchen.yaml"), None, None)
        .unwrap();
    let mut spec = (*env.spec).clone();
    spec.policy.failure_rate.clear();
    spec.policy.disturbances.clear();
    let scene = Scene {
        objects: vec!["coke".into(), "sponge".into()],
        facts: vec![
            Fact::At("coke".into(), "table".into()),
            Fact::At("sponge".into(), "far counter".into()),
        ],
        names: Default::default(),
        attempts: 1,
    };
    let mut k = open(
        &std::sync::Arc::new(spec),
        env.vocab.clone(),
        &scene,
        0,
        &Default::default(),
    );
    let mut act =
        |skill: &str, args: &[(&str, &str)]| k.execute(&Action::new(skill, args)).unwrap();
    let r = act("pick_up", &[("object", "coke")]);
    assert_eq!(r.detail.as_deref(), Some("the coke is not within reach"));
    assert!(act("find", &[("object", "coke")]).ok);
    assert!(act("pick_up", &[("object", "the coke")]).ok);
    let r = act("pick_up", &[("object", "sponge")]);
    assert_eq!(
        r.detail.as_deref(),
        Some("the gripper already holds the coke")
    );
    assert!(act("go_to", &[("location", "near counter")]).ok);
    let r = act("open", &[("drawer", "top drawer")]);
    assert_eq!(r.detail.as_deref(), Some("the gripper is full"));
    assert!(act("put_down", &[("object", "coke")]).ok);
    assert!(act("open", &[("drawer", "top drawer")]).ok);
    assert!(act("pick_up", &[("object", "coke")]).ok);
    assert!(act("put_down", &[("object", "coke")]).ok);
    assert!(act("close", &[("drawer", "top drawer")]).ok);
    let r = act("find", &[("object", "coke")]);
    assert_eq!(r.detail.as_deref(), Some("the coke is in a closed drawer"));
    let r = act("go_to", &[("location", "counter")]);
    assert_eq!(
        r.detail.as_deref(),
        Some("there is no place called counter")
    );
    assert!(act("go_to", &[("location", "trash")]).ok);
    assert!(
        k.world().on("coke", "top drawer"),
        "put down at an open drawer goes in it"
    );
    assert_eq!(k.world().robot.as_deref(), Some("trash can"));
}

/// A sub-goal sentence may state an env's own relation (`tops`, defined in
/// the env file): the scene line reports it exactly when it holds.
#[test]
fn scene_feedback_reports_an_env_defined_relation() {
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/react/tops.yaml"))
        .unwrap();
    let mut cfg = planner(PlannerType::Scripted);
    cfg.spec.completions = [
        " the red block is the top of the blue block; the blue block sits on top of the green block",
        " move a blue block onto the green block",
        " the red block is not the top of the blue block yet",
        " move a red block onto the blue block",
        " Nothing is left.",
    ]
    .map(String::from)
    .to_vec();
    let t = record(&task, 0, &cfg, &tmp("tops").join("tops.jsonl"));
    let done: Vec<Vec<String>> = t
        .events
        .iter()
        .filter(|e| e.kind == "scene")
        .map(|e| serde_json::from_value(e.data["done"].clone()).unwrap())
        .collect();
    let tops = "the red block is the top of the blue block".to_string();
    let under = "the blue block sits on top of the green block".to_string();
    assert_eq!(done, vec![vec![under.clone()], vec![tops, under]]);
    assert!(t.outcome.unwrap().success);
}

/// An env predicate in a task's `start` is a condition on the start: the
/// scene is redrawn until it holds (`within_reach('ball')`: in the robot's
/// room, though the ball is placed in a random one).
#[test]
fn a_start_condition_redraws_the_scene_until_it_holds() {
    use monologue::internals::env::scene::sample;
    use monologue::internals::env::symbolic::start_world;
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/start/within_reach.yaml"))
        .unwrap();
    let mut redrawn = 0;
    for seed in 0..20 {
        let scene = sample(&task.sampler, &task.env.vocab, seed).unwrap();
        let (world, broken) = start_world(&task.env.vocab, &scene);
        assert!(broken.is_none());
        assert_eq!(
            world.base_location("ball").as_deref(),
            Some("hall"),
            "seed {seed}"
        );
        redrawn += usize::from(scene.attempts > 1);
    }
    assert!(redrawn >= 10, "only {redrawn} of 20 scenes needed a redraw");
}

/// `first` of an empty list is none, and an effect needs a name: `check`
/// refuses a `first(...)` operand (tests/bad/effect_first_unguarded.yaml)
/// unless a `when` around the effect says it is not none.
#[test]
fn a_first_operand_guarded_by_its_when_checks_clean() {
    let dir = tmp("first-guarded");
    let env = std::fs::canonicalize("tests/fixtures/warehouse/warehouse.yaml").unwrap();
    let write = |name: &str, effect: &str| {
        let path = dir.join(name);
        std::fs::write(
            &path,
            format!(
                "kind: env\nextends: {}\nname: guarded\npolicy:\n  disturbances:\n    - after: [drive]\n      rate: 0.1\n      effects: [\"{effect}\"]\n      says: a pallet fell off\n",
                env.display()
            ),
        )
        .unwrap();
        monologue::check_paths(&[path]).unwrap()
    };
    let first = "first([p in pallets if stored(p, 'shelf a')])";
    let ok = write(
        "guarded.yaml",
        &format!("when robot == 'dock' and {first} != none: put {first} at 'dock'"),
    );
    assert!(ok.errors.is_empty(), "{:?}", ok.errors);
    let bad = write(
        "other.yaml",
        &format!(
            "when first([p in pallets if stored(p, 'shelf b')]) != none: put {first} at 'dock'"
        ),
    );
    assert_eq!(bad.errors.len(), 1, "{:?}", bad.errors);
}

/// `text_feedback` believes what every line it has read allows: on the
/// warehouse with only the `shelves` line after each step (no success
/// line), a pallet that slid off a shelf just filled shows only in that
/// line's lists. With the channel on, the planner drops the worlds where
/// the pallet stayed, fetches it from the dock again and every episode
/// succeeds; with the channel off, the same seeds play the same steps up
/// to the slide, and the planner, believing the pallet on the shelf,
/// finishes with the goal undone.
#[test]
fn text_feedback_recovers_from_a_slide_only_a_declared_channel_shows() {
    use monologue::internals::source::{FileId, Span};
    use monologue::internals::spec::de::Spanned;
    use monologue::internals::spec::types::VariantSpec;
    let path = Path::new("tests/fixtures/warehouse/fill_the_shelves.yaml");
    let compile = |feedback: &[&str]| {
        let variant = VariantSpec {
            feedback: Some(
                feedback
                    .iter()
                    .map(|c| Spanned::new(Span::new(FileId(0), 0, 0), c.to_string()))
                    .collect(),
            ),
            ..VariantSpec::default()
        };
        Compiler::new()
            .compile_task_with(path, None, &variant)
            .unwrap()
    };
    let (with, without) = (compile(&["shelves"]), compile(&[]));
    let cfg = planner(PlannerType::TextFeedback);
    let dir = tmp("belief-slide");
    // The acts up to and including the first that did not go as planned.
    let first_surprise = |t: &monologue::internals::record::Transcript| -> Vec<String> {
        let mut acts = vec![];
        for e in t.events.iter().filter(|e| e.kind == "act") {
            acts.push(format!("{:?}", e.data));
            if e.data["ok"] == false {
                break;
            }
        }
        acts
    };
    let mut recovered = 0;
    for seed in 0..20 {
        let on = record(&with, seed, &cfg, &dir.join(format!("on-{seed}.jsonl")));
        let o = on.outcome.as_ref().unwrap();
        assert!(o.success, "seed {seed}, with the channel: {o:?}");
        assert!(on.events.iter().all(|e| e.kind != "success"));
        let acts = first_surprise(&on);
        let slid = acts
            .last()
            .is_some_and(|a| a.contains("slid off the shelf"));
        if !slid {
            continue;
        }
        let off = record(&without, seed, &cfg, &dir.join(format!("off-{seed}.jsonl")));
        assert_eq!(
            first_surprise(&off),
            acts,
            "seed {seed}: the same steps up to the slide"
        );
        let o = off.outcome.as_ref().unwrap();
        assert!(!o.success, "seed {seed}, without the channel: {o:?}");
        recovered += 1;
    }
    assert!(
        recovered >= 3,
        "only {recovered} seeds of 0..20 had a slide as the first surprise"
    );
}

/// A thought comes from the plan the next action line follows, not from a
/// search of its own: on the warehouse (no relation sentences for the
/// shelves) each thought lists the plan's actions, the first of them the
/// action line written next, and the last thought says nothing is left.
#[test]
fn text_feedback_thinks_the_plan_it_follows() {
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/warehouse/think_the_shelves.yaml"))
        .unwrap();
    let cfg = planner(PlannerType::TextFeedback);
    let dir = tmp("belief-think");
    for seed in 0..5 {
        let t = record(&task, seed, &cfg, &dir.join(format!("{seed}.jsonl")));
        assert!(t.outcome.as_ref().unwrap().success, "seed {seed}");
        let planned: Vec<&monologue::Event> = t
            .events
            .iter()
            .filter(|e| e.kind == "thought" || e.kind == "action")
            .collect();
        for w in planned.windows(2) {
            if w[0].kind != "thought" || w[1].form.as_deref() == Some("finish") {
                continue;
            }
            let thought = w[0].data["thought"].as_str().unwrap();
            let next = w[1].text.split_once(". ").unwrap().1.trim();
            assert!(
                thought.starts_with(next),
                "seed {seed}: {thought:?} then {next:?}"
            );
        }
        let last = planned.iter().rev().find(|e| e.kind == "thought").unwrap();
        assert_eq!(last.form.as_deref(), Some("none"), "seed {seed}");
    }
}
