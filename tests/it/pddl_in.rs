//! PDDL in (`monologue from-pddl`): STRIPS domains and problems become a
//! declared env, a task and a format that check; the plan monologue finds
//! for them is valid for the original PDDL (unified-planning says so), and
//! what the import cannot read is an error at file:line:column.

use super::grounded::{monologue_cmd, planning_tools, validate};
use std::path::{Path, PathBuf};

pub(crate) const BLOCKS_DOMAIN: &str = "(define (domain blocksworld)
  (:requirements :strips)
  (:predicates (clear ?x) (ontable ?x) (handempty) (holding ?x) (on ?x ?y))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
";

pub(crate) const BLOCKS_PROBLEM: &str =
    "; instance 1 of the 8-block set of benches/planning_compare.py
(define (problem bw8) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8)
  (:init (handempty) (ontable b5) (on b3 b5) (on b7 b3) (ontable b1) (on b2 b1)
         (on b8 b7) (on b4 b2) (ontable b6) (clear b8) (clear b4) (clear b6))
  (:goal (and (on b1 b8) (on b6 b1) (on b3 b6) (on b5 b3) (on b4 b5))))
";

/// Types under a type that has no objects of its own, constants, a
/// negative precondition and `=`: the broken truck cannot drive, and no
/// truck drives from a place to itself (there is a road from `a` to `a`).
pub(crate) const DELIVERY_DOMAIN: &str = "(define (domain delivery)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types truck package - thing place)
  (:constants depot - place)
  (:predicates (at ?x - thing ?p - place) (in ?p - package ?t - truck)
               (road ?a ?b - place) (broken ?t - truck))
  (:action drive :parameters (?t - truck ?from ?to - place)
    :precondition (and (at ?t ?from) (road ?from ?to) (not (= ?from ?to)) (not (broken ?t)))
    :effect (and (not (at ?t ?from)) (at ?t ?to)))
  (:action load :parameters (?p - package ?t - truck ?l - place)
    :precondition (and (at ?p ?l) (at ?t ?l))
    :effect (and (not (at ?p ?l)) (in ?p ?t)))
  (:action unload :parameters (?p - package ?t - truck ?l - place)
    :precondition (and (in ?p ?t) (at ?t ?l))
    :effect (and (at ?p ?l) (not (in ?p ?t)))))
";

pub(crate) const DELIVERY_PROBLEM: &str = "(define (problem two-parcels) (:domain delivery)
  (:objects t1 t2 - truck p1 p2 - package a b c - place)
  (:init (at t1 depot) (at t2 a) (broken t2) (at p1 a) (at p2 b)
         (road depot a) (road a b) (road b c) (road c depot) (road a a))
  (:goal (and (at p1 c) (at p2 depot) (not (in p1 t1)))))
";

/// Names the expression language has (`held`, `kind`, `and`), an action
/// named `done` (the skill that ends an episode), an object named `done`,
/// a name with `-` and upper case.
const ODD_DOMAIN: &str = "(define (domain Odd)
  (:requirements :strips :typing)
  (:types kind held - object)
  (:predicates (done ?x) (AND-THEN ?x - kind) (held ?x) (p))
  (:action done :parameters (?held - held ?and - kind)
    :precondition (and (held ?held) (p))
    :effect (and (done ?and) (not (p)))))
";

const ODD_PROBLEM: &str = "(define (problem odd1) (:domain odd)
  (:objects thing - kind done - held objects - kind)
  (:init (held done) (p))
  (:goal (and (done thing))))
";

/// Instance 0 of benches/planning_compare.py's 20-block set.
const BW20_PROBLEM: &str = "(define (problem bw20) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12 b13 b14 b15 b16 b17 b18 b19 b20)
  (:init (handempty) (ontable b20) (ontable b14) (on b1 b14) (ontable b11) (on b16 b20) (ontable b17) (on b9 b11) (on b18 b1) (on b3 b17) (on b8 b16) (ontable b10) (on b13 b18) (on b7 b8) (on b2 b9) (on b19 b3) (on b4 b19) (on b6 b7) (on b5 b10) (on b12 b6) (ontable b15) (clear b12) (clear b13) (clear b15) (clear b2) (clear b4) (clear b5))
  (:goal (and (on b19 b9) (on b15 b6) (on b8 b19) (on b14 b8) (on b4 b14) (on b17 b20) (on b11 b4) (on b18 b7) (on b10 b11) (on b16 b10) (on b2 b16) (on b12 b17) (on b1 b18) (on b13 b12) (on b3 b13))))
";

fn temp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("monologue-pddl-in-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// Writes `domain.pddl` and `problem.pddl` into `dir` and runs
/// `monologue from-pddl domain.pddl problem.pddl --out specs` there.
fn import(dir: &Path, domain: &str, problem: &str) -> std::process::Output {
    std::fs::write(dir.join("domain.pddl"), domain).unwrap();
    std::fs::write(dir.join("problem.pddl"), problem).unwrap();
    std::process::Command::new(env!("CARGO_BIN_EXE_monologue"))
        .args(["from-pddl", "domain.pddl", "problem.pddl", "--out", "specs"])
        .current_dir(dir)
        .output()
        .unwrap()
}

/// `monologue check`, then `monologue plan`, on `dir/specs/task.yaml`: the
/// plan's lines with their numbers taken off.
fn plan_lines(dir: &Path) -> Vec<String> {
    let task = dir.join("specs").join("task.yaml");
    let out = monologue_cmd(&["check", task.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let out = monologue_cmd(&["plan", task.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_once(". (").map(|(_, rest)| format!("({rest}")))
        .collect()
}

/// [`import`], then [`plan_lines`].
fn import_and_plan(dir: &Path, domain: &str, problem: &str) -> Vec<String> {
    let out = import(dir, domain, problem);
    assert!(out.status.success(), "{}", stderr(&out));
    plan_lines(dir)
}

/// The plan monologue finds on the imported task is valid for the original
/// domain and problem, and the same plan less its last step is not, and it
/// is within 1.5 times the shortest (18 and 8 steps, from `search:
/// optimal`); for blocksworld (8 blocks; `on` is renamed, a built-in name)
/// and for a typed domain with constants, a negative precondition and `=`.
#[test]
fn pddl_in_plans_are_valid_for_the_original_pddl() {
    let (python, _) = planning_tools();
    for (tag, domain, problem, shortest) in [
        ("blocks", BLOCKS_DOMAIN, BLOCKS_PROBLEM, 18),
        ("delivery", DELIVERY_DOMAIN, DELIVERY_PROBLEM, 8),
    ] {
        let dir = temp(tag);
        let plan = import_and_plan(&dir, domain, problem);
        assert!(plan.len() >= shortest, "{tag}: {plan:?}");
        assert!(plan.len() <= shortest * 3 / 2, "{tag}: {plan:?}");
        let full = dir.join("monologue.plan");
        std::fs::write(&full, plan.join("\n")).unwrap();
        let short = dir.join("short.plan");
        std::fs::write(&short, plan[..plan.len() - 1].join("\n")).unwrap();
        let verdicts = validate(&python, &dir, &[&full, &short])
            .unwrap_or_else(|e| panic!("{tag}: unified-planning: {e}"));
        assert_eq!(verdicts, ["VALID", "INVALID"], "{tag}: {plan:?}");
        if tag == "delivery" {
            // The broken truck never moves.
            assert!(plan.iter().all(|s| !s.contains(" t2")), "{plan:?}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// Twenty blocks (instance 0 of benches/planning_compare.py's set) through
/// the import: the imported env ranks equally cheap supporters across
/// skills (`planning: {ties: across_skills}`), so the relaxed plan puts a
/// held block down rather than stacking it where it must move again: 680
/// evaluations; with the default between skills (the first reached:
/// `stack`) the search did not finish in 85,000 evaluations (10 s).
#[test]
fn pddl_in_twenty_blocks_take_hundreds_of_evaluations() {
    let dir = temp("bw20");
    let out = import(&dir, BLOCKS_DOMAIN, BW20_PROBLEM);
    assert!(out.status.success(), "{}", stderr(&out));
    let specs = dir.join("specs");
    let env = std::fs::read_to_string(specs.join("env.yaml")).unwrap();
    assert!(env.contains("planning: {ties: across_skills}"), "{env}");
    let out = monologue_cmd(&["plan", specs.join("task.yaml").to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let evals = v["stats"]["evaluations"].as_u64().unwrap();
    assert!(evals < 2_000, "{evals} evaluations: {v}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Names the language has are renamed and said so; the plan's line keeps
/// the PDDL names (unified-planning itself refuses this domain: a type and
/// a predicate share the name `held`).
#[test]
fn pddl_in_renames_what_the_language_has() {
    let dir = temp("odd");
    let out = import(&dir, ODD_DOMAIN, ODD_PROBLEM);
    assert!(out.status.success(), "{}", stderr(&out));
    let said = String::from_utf8_lossy(&out.stdout);
    for line in [
        "type `kind` is `kind_`",
        "type `held` is `held_`",
        "predicate `and-then` is `and_then`",
        "predicate `held` is `held__`",
    ] {
        assert!(said.contains(line), "{said}");
    }
    assert_eq!(plan_lines(&dir), ["(done done thing)"]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// What the import cannot read: an error naming file:line:column with the
/// line and a caret, exit 2, and nothing written.
#[test]
fn pddl_in_refuses_what_it_cannot_read() {
    let deep = format!("{}{}", "(".repeat(10_000), ")".repeat(10_000));
    let cases: Vec<(&str, String, &str, &str)> = vec![
        (
            "or",
            BLOCKS_DOMAIN.replace(
                ":precondition (holding ?x)",
                ":precondition (or (holding ?x) (clear ?x))",
            ),
            "domain.pddl:8:20: error: `or` is not supported by the import",
            "8 |     :precondition (or (holding ?x) (clear ?x))\n  |                    ^^",
        ),
        (
            "unknown",
            BLOCKS_DOMAIN.replace(
                "(and (clear ?x) (ontable ?x) (handempty))",
                "(and (clear ?x) (on-table ?x) (handempty))",
            ),
            "domain.pddl:5:36: error: `on-table` is not a predicate of the domain",
            "did you mean `ontable`?",
        ),
        (
            "requirement",
            BLOCKS_DOMAIN.replace(
                "(:requirements :strips)",
                "(:requirements :durative-actions)",
            ),
            "domain.pddl:2:18: error: `:durative-actions` is not supported by the import",
            "supported: :strips, :typing, :negative-preconditions, :equality",
        ),
        (
            "arity",
            BLOCKS_DOMAIN.replace(
                "(holding ?x)))\n  (:action put-down",
                "(holding ?x ?x)))\n  (:action put-down",
            ),
            "domain.pddl:6:72: error: `holding` takes 1 argument, not 2",
            "",
        ),
        (
            "twice",
            BLOCKS_DOMAIN.replace(
                "(:action put-down :parameters (?x)",
                "(:action put-down :parameters (?x ?x)",
            ),
            "domain.pddl:7:37: error: `?x` is declared twice",
            "",
        ),
        (
            "name",
            BLOCKS_DOMAIN.replace("(:action stack", "(:action st'ack"),
            "domain.pddl:10:12: error: `st'ack` is not a PDDL name",
            "a name is a letter, then letters, digits, `-` and `_`",
        ),
        (
            "deep",
            deep,
            "domain.pddl:1:65: error: nested deeper than 64 lists",
            "",
        ),
        (
            "unclosed",
            BLOCKS_DOMAIN.trim_end().trim_end_matches(')').to_string(),
            "domain.pddl:15:82: error: `(` is not closed",
            "",
        ),
    ];
    for (tag, domain, message, more) in cases {
        let dir = temp(tag);
        let out = import(&dir, &domain, BLOCKS_PROBLEM);
        let specs = dir.join("specs");
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{tag}: {err}");
        assert!(err.contains(message), "{tag}: {err}");
        assert!(err.contains(more), "{tag}: {err}");
        assert!(!specs.join("env.yaml").exists(), "{tag}");
        let _ = std::fs::remove_dir_all(&dir);
    }
    // A device is refused before a byte is read.
    let out = monologue_cmd(&[
        "from-pddl",
        "/dev/zero",
        "/dev/zero",
        "--out",
        "/nonexistent/x",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("/dev/zero"), "{}", stderr(&out));
}
