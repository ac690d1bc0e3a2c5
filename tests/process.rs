//! Process envs (docs/process-env.md) with a small fake simulator
//! (tests/fixtures/process/fake_env.py): the oracle plays the env's expert,
//! one process serves a worker's episodes, a process that crashes, hangs,
//! writes garbage or reports an error ends only its episode, and recorded
//! episodes replay without the program.

mod common;

use common::{monologue, tmp};
use monologue::internals::compile::Compiler;
use monologue::internals::planner::PlannerConfig;
use monologue::internals::record::{EndReason, Transcript};
use monologue::internals::replay::{EnvMode, replay};
use std::path::Path;

fn copy_fixtures(to: &Path) {
    for f in std::fs::read_dir("tests/fixtures/process").unwrap() {
        let f = f.unwrap().path();
        std::fs::copy(&f, to.join(f.file_name().unwrap())).unwrap();
    }
}

#[test]
fn the_oracle_plays_the_experts_line_and_replays() {
    let dir = tmp("process-oracle");
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("tests/fixtures/process/guess.yaml"))
        .unwrap();
    for seed in 0..5 {
        let path = dir.join(format!("g{seed}.jsonl"));
        let t = common::record(&task, seed, &PlannerConfig::oracle(), &path);
        let o = t.outcome.as_ref().unwrap();
        assert!(o.success, "seed {seed}: {o:?}");
        assert!(o.steps <= 2, "the expert needs at most two guesses: {o:?}");
        // The header keeps what the env said at the start; acts keep its facts.
        assert_eq!(
            t.header.facts.as_ref().unwrap()["env_task"],
            "Guess the digit."
        );
        assert!(
            t.events
                .iter()
                .any(|e| e.kind == "act" && e.data.contains_key("facts"))
        );
        for mode in [EnvMode::Recorded, EnvMode::Live] {
            let r = replay(&task, &t, mode, "x", true).unwrap();
            assert!(r.identical, "seed {seed} {mode:?}: {}", r.text());
        }
    }
    monologue::close_processes();
}

#[test]
fn a_recorded_replay_needs_no_program() {
    let dir = tmp("process-norun");
    copy_fixtures(&dir);
    let task_path = dir.join("guess.yaml");
    let task = Compiler::new().compile_task(&task_path).unwrap();
    let path = dir.join("ep.jsonl");
    common::record(&task, 3, &PlannerConfig::oracle(), &path);
    monologue::close_processes();
    // Without the program, a recorded replay is still identical; a live one cannot run.
    std::fs::remove_file(dir.join("fake_env.py")).unwrap();
    let r = monologue(&["replay", path.to_str().unwrap()]);
    assert_eq!(
        r.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
    assert_eq!(String::from_utf8_lossy(&r.stdout), "identical\n");
    let live = monologue(&["replay", path.to_str().unwrap(), "--env", "live"]);
    assert_eq!(live.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&live.stdout).contains("diverged"));
}

#[test]
fn a_failing_process_ends_its_episode_and_the_eval_goes_on() {
    let dir = tmp("process-faults");
    let out = dir.join("run");
    let o = monologue(&[
        "eval",
        "tests/fixtures/process/suite.yaml",
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    // Episodes ended in an error: exit 3, and the errors are in no rate.
    assert_eq!(
        o.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for row in summary["tasks"].as_array().unwrap() {
        let task = row["task"].as_str().unwrap();
        let reasons = &row["reasons"];
        if task == "guess" {
            assert_eq!(row["successes"], 3, "{row}");
        } else {
            // The fault strikes at seed 1 only; seeds 0 and 2 run on a fresh process.
            assert_eq!(reasons["env_error"], 1, "{task}: {row}");
            assert_eq!(row["successes"], 2, "{task}: {row}");
            assert_eq!(
                (&row["errors"], &row["failures"]),
                (&1.into(), &0.into()),
                "{task}: {row}"
            );
            assert_eq!(row["rate"], 1.0, "the error is not a failure: {row}");
        }
    }
    let detail = |task: &str| {
        let t = Transcript::read(&out.join(format!("default/{task}/seed-0001.jsonl"))).unwrap();
        let o = t.outcome.unwrap();
        assert_eq!(o.reason, EndReason::EnvError, "{task}");
        o.detail.unwrap()
    };
    let crash = detail("guess_crash");
    assert!(crash.contains("ended (exit status: 3)"), "{crash}");
    assert!(
        crash.contains("about to misbehave: crash"),
        "stderr tail: {crash}"
    );
    assert!(detail("guess_hang").contains("no answer to `act` within 2.0 s"));
    assert!(detail("guess_garbage").contains("not a JSON object"));
    assert!(detail("guess_error").contains("the simulator broke"));
}

#[test]
fn process_env_files_are_checked() {
    let dir = tmp("process-check");
    let bad = dir.join("bad.yaml");
    std::fs::write(
        &bad,
        "kind: env\nname: bad\nbackend: process\nskills:\n  command: {command: action}\n",
    )
    .unwrap();
    let o = monologue(&["check", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("needs `process:"));
    let chans = dir.join("chans.yaml");
    std::fs::write(
        &chans,
        "kind: env\nname: c\nbackend: tabletop\nchannels: {x: [y]}\nskills: {done: {}}\n",
    )
    .unwrap();
    let o = monologue(&["check", chans.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("channels are fixed"));
}
