//! Replay and diff: every shipped task replays identically from its
//! recording, with recorded and with live feedback; a changed line pattern is
//! found at the first step it affects; a changed noise parameter shows up as
//! the first feedback that differs; forks continue with another planner; runs
//! are replayed and diffed as wholes; the output is snapshot-tested.

use crate::common::{bin, planner, record, tmp};

use monologue::internals::compile::Compiler;
use monologue::internals::record::Transcript;
use monologue::internals::replay::diff::{diff, diff_runs};
use monologue::internals::replay::{Against, EnvMode, What, fork, replay, replay_dir, task_of};
use monologue::internals::run::sink::Recorder;
use monologue::internals::spec::types::PlannerType;
use std::path::{Path, PathBuf};

/// Every task file shipped under specs/tasks, relative to the package root.
fn shipped_tasks() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = walk(Path::new("specs/tasks"));
    v.sort();
    assert!(v.len() >= 40, "found {} task files", v.len());
    v
}

fn walk(d: &Path) -> Vec<PathBuf> {
    let mut out = vec![];
    for e in std::fs::read_dir(d).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else if p.extension().is_some_and(|x| x == "yaml") {
            out.push(p);
        }
    }
    out
}

#[test]
fn every_shipped_task_replays_identically_at_seeds_0_to_2() {
    let dir = tmp("shipped");
    let mut c = Compiler::new();
    let mut checked = 0;
    for path in shipped_tasks() {
        let task = c.compile_task(&path).unwrap();
        for kind in [PlannerType::Oracle, PlannerType::TextFeedback] {
            let cfg = planner(kind);
            for seed in 0..3 {
                let out = dir.join(format!("{}-{kind:?}-{seed}.jsonl", task.name));
                let t = record(&task, seed, &cfg, &out);
                // The task is found again from the header, as the CLI does.
                let again = task_of(&t, &out, &Against::Recorded).unwrap();
                for mode in [EnvMode::Recorded, EnvMode::Live] {
                    let r = replay(&again, &t, mode, "x", true).unwrap();
                    assert!(
                        r.identical,
                        "{} {kind:?} seed {seed} {mode:?}:\n{}",
                        path.display(),
                        r.text()
                    );
                    assert_eq!(r.events, t.events.len());
                }
                checked += 1;
            }
        }
    }
    assert!(checked >= 240, "{checked} episodes");
}

/// The first step whose text shows a scene with two or more objects.
fn first_scene_list(t: &Transcript) -> u32 {
    t.events
        .iter()
        .find(|e| e.kind == "scene" && !e.silent && e.text.contains(", "))
        .map(|e| e.step)
        .expect("a scene line with a list")
}

#[test]
fn a_changed_line_pattern_is_reported_at_the_first_step_it_affects() {
    let dir = tmp("pattern");
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda.yaml"))
        .unwrap();
    let new = c
        .compile_task(Path::new(
            "tests/fixtures/replay/pick_up_soda_semicolons.yaml",
        ))
        .unwrap();
    let cfg = planner(PlannerType::TextFeedback);
    let mut hit = 0;
    for seed in 0..6 {
        let t = record(&task, seed, &cfg, &dir.join(format!("seed-{seed}.jsonl")));
        let shown = t
            .events
            .iter()
            .any(|e| e.kind == "scene" && !e.silent && e.text.contains(", "));
        for mode in [EnvMode::Recorded, EnvMode::Live] {
            let r = replay(&new, &t, mode, "x", false).unwrap();
            if !shown {
                assert!(
                    r.identical,
                    "seed {seed}: nothing the edit changes was shown"
                );
                continue;
            }
            hit += 1;
            let d = r.divergence.as_ref().expect("diverged");
            assert_eq!(d.what, What::Prompt, "seed {seed}: {}", r.text());
            assert_eq!(d.step, first_scene_list(&t), "seed {seed}: {}", r.text());
            assert_eq!(d.kind.as_deref(), Some("scene"));
            let line = t
                .events
                .iter()
                .find(|e| e.kind == "scene" && e.text.contains(", "))
                .unwrap()
                .text
                .clone();
            assert!(d.diff.contains(&line), "{}", d.diff);
            assert!(d.diff.contains(&line.replace(", ", "; ")), "{}", d.diff);
        }
    }
    assert!(hit >= 4, "only {hit} replays showed the edit");
}

#[test]
fn a_changed_noise_parameter_makes_live_replay_report_the_first_feedback_that_differs() {
    let dir = tmp("noise");
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda.yaml"))
        .unwrap();
    // A success detector that is wrong nine times in ten instead of one.
    let noisy = c
        .compile_task(Path::new("tests/fixtures/replay/pick_up_soda_noisy.yaml"))
        .unwrap();
    let cfg = planner(PlannerType::TextFeedback);
    let mut diverged = 0;
    for seed in 0..10 {
        let t = record(&task, seed, &cfg, &dir.join(format!("seed-{seed}.jsonl")));
        // The prompts and parsers did not change: recorded feedback replays.
        assert!(
            replay(&noisy, &t, EnvMode::Recorded, "x", false)
                .unwrap()
                .identical
        );
        let r = replay(&noisy, &t, EnvMode::Live, "x", false).unwrap();
        // The same planner on the noisy task, from scratch: its first
        // difference from the recording is where the live replay diverges.
        let fresh = record(&noisy, seed, &cfg, &dir.join(format!("noisy-{seed}.jsonl")));
        let d = diff(&t, &fresh);
        match &r.divergence {
            None => assert!(d.same, "seed {seed}: replay identical, diff:\n{}", d.text()),
            Some(div) => {
                diverged += 1;
                assert_eq!(div.what, What::Feedback, "seed {seed}: {}", r.text());
                let first = d
                    .changes
                    .iter()
                    .filter(|c| c.what != "act")
                    .map(|c| c.step)
                    .chain(d.gaps.iter().map(|g| g.step))
                    .min()
                    .unwrap();
                assert_eq!(div.step, first, "seed {seed}: {}\n{}", r.text(), d.text());
                assert!(div.diff.contains("--- recorded"), "{}", div.diff);
            }
        }
    }
    assert!(diverged >= 3, "only {diverged} of 10 episodes diverged");
}

#[test]
fn a_fork_replays_the_first_steps_and_continues_with_another_planner() {
    let dir = tmp("fork");
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda.yaml"))
        .unwrap();
    let t = record(
        &task,
        1,
        &planner(PlannerType::TextFeedback),
        &dir.join("a.jsonl"),
    );
    let steps = t.outcome.as_ref().unwrap().steps;
    assert!(steps >= 3);
    let oracle = planner(PlannerType::Oracle);
    for k in [0, 1, steps - 1] {
        let out = dir.join(format!("fork-{k}.jsonl"));
        let mut p = oracle.open().unwrap();
        let mut rec = Recorder::create(&out, false).unwrap();
        fork(&task, &t, k, p.as_mut(), oracle.record(), &mut rec).unwrap();
        let f = Transcript::read(&out).unwrap();
        // The first K steps are the recording's, event for event.
        let head = |x: &Transcript| -> Vec<_> {
            x.events
                .iter()
                .filter(|e| e.step <= k)
                .map(|e| (e.kind.clone(), e.data.clone(), e.text.clone()))
                .collect()
        };
        assert_eq!(head(&f), head(&t), "fork at {k}");
        assert_eq!(
            f.header.planner.as_ref().unwrap()["fork"]["at_step"],
            serde_json::json!(k)
        );
        assert!(
            f.outcome.unwrap().success,
            "the oracle finishes from step {k}"
        );
    }
}

#[test]
fn diff_resynchronises_after_an_inserted_step() {
    let dir = tmp("diff");
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda.yaml"))
        .unwrap();
    let t = record(
        &task,
        1,
        &planner(PlannerType::TextFeedback),
        &dir.join("a.jsonl"),
    );
    assert!(diff(&t, &t).same);
    // Drop one whole step from the middle: the rest aligns again.
    let mut short = t.clone();
    let drop = 2;
    short.events.retain(|e| e.step != drop);
    for e in &mut short.events {
        if e.step > drop {
            e.step -= 1;
        }
    }
    let d = diff(&t, &short);
    assert!(!d.same);
    assert!(d.changes.is_empty(), "{}", d.text());
    assert_eq!(d.gaps.len(), 1, "{}", d.text());
    assert_eq!((d.gaps[0].side.as_str(), d.gaps[0].step), ("a", drop));
    assert_eq!(d.aligned, short.events.len());
}

/// Two small eval runs of a kitchen suite: text_feedback and oracle.
fn two_runs(dir: &Path, suite: &str) -> (PathBuf, PathBuf) {
    let mut c = Compiler::new();
    let suite = c.compile_suite(Path::new(suite)).unwrap();
    let out = |name: &str, kind| {
        let opts = monologue::internals::eval::EvalOptions {
            out: dir.join(name),
            jobs: 2,
            episodes: Some(4),
            planner: planner(kind),
            progress: false,
            retry_errors: false,
            force_resume: false,
            shard: None,
        };
        monologue::internals::eval::eval_suite(&mut Compiler::new(), &suite, &opts).unwrap();
        dir.join(name)
    };
    (
        out("a", PlannerType::TextFeedback),
        out("b", PlannerType::Oracle),
    )
}

#[test]
fn whole_runs_replay_and_diff() {
    let dir = tmp("runs");
    let (a, b) = two_runs(&dir, "tests/fixtures/replay/suite.yaml");
    for mode in [EnvMode::Recorded, EnvMode::Live] {
        let r = replay_dir(&a, mode, &Against::Recorded).unwrap();
        assert!(r.episodes >= 8);
        assert_eq!(r.identical, r.episodes, "{}", r.text());
    }
    let same = diff_runs(&a, &a).unwrap();
    assert!(same.same && same.flipped.is_empty() && same.different == 0);
    let d = diff_runs(&a, &b).unwrap();
    let total: usize = d.rows.iter().map(|r| r.episodes).sum();
    assert_eq!(total, r_count(&a));
    // Every flip is an episode whose two transcripts disagree on success.
    for f in &d.flipped {
        let ta = Transcript::read(&a.join(&f.episode)).unwrap();
        let tb = Transcript::read(&b.join(&f.episode)).unwrap();
        assert_eq!(ta.outcome.unwrap().class(), f.a);
        assert_eq!(tb.outcome.unwrap().class(), f.b);
        assert_ne!(f.a, f.b);
    }
    // A run whose task no longer replays is grouped by where it diverges.
    // (Copies sit as deep as the originals: task paths are recorded
    // relative to the transcript's directory.)
    let broken = dir.join("broken");
    let deep = broken.join("variant/task");
    std::fs::create_dir_all(&deep).unwrap();
    let one = monologue::internals::record::transcript_files(&a).unwrap()[0].clone();
    let mut t = Transcript::read(&one).unwrap();
    let first_plan = t.events.iter_mut().find(|e| e.plan.is_some()).unwrap();
    first_plan.plan.as_mut().unwrap().prompt_hash = "blake3:00".into();
    t.write(&deep.join("x.jsonl")).unwrap();
    std::fs::copy(&one, deep.join("y.jsonl")).unwrap();
    let r = replay_dir(&broken, EnvMode::Recorded, &Against::Recorded).unwrap();
    assert_eq!((r.episodes, r.identical), (2, 1));
    assert_eq!(r.groups.len(), 1);
    assert_eq!(
        (r.groups[0].what.as_str(), r.groups[0].count),
        ("prompt", 1)
    );
}

fn r_count(dir: &Path) -> usize {
    monologue::internals::record::transcript_files(dir)
        .unwrap()
        .len()
}

#[test]
fn cli_exit_codes() {
    let dir = tmp("cli");
    let ep = dir.join("ep.jsonl");
    let run = bin()
        .args([
            "run",
            "specs/tasks/kitchen/pick_up_soda.yaml",
            "--seed",
            "1",
            "--out",
        ])
        .arg(&ep)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    for env in ["recorded", "live"] {
        let r = bin()
            .arg("replay")
            .arg(&ep)
            .args(["--env", env])
            .output()
            .unwrap();
        assert_eq!(
            r.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&r.stderr)
        );
        assert_eq!(String::from_utf8_lossy(&r.stdout), "identical\n");
    }
    let r = bin()
        .arg("replay")
        .arg(&ep)
        .args(["--env", "live", "--json", "--task"])
        .arg("tests/fixtures/replay/pick_up_soda_noisy.yaml")
        .output()
        .unwrap();
    let json: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(json["identical"], serde_json::json!(false));
    assert_eq!(r.status.code(), Some(1));
    assert_eq!(json["divergence"]["what"], "feedback");
    assert_eq!(json["divergence"]["step"], 1);
    // Bad input: not a transcript, a missing file, a file against a directory.
    let junk = dir.join("junk.jsonl");
    std::fs::write(&junk, "{\"type\": \"nonsense\"}\n").unwrap();
    for args in [
        vec!["replay".to_string(), junk.display().to_string()],
        vec![
            "replay".into(),
            dir.join("missing.jsonl").display().to_string(),
        ],
        vec![
            "diff".into(),
            ep.display().to_string(),
            dir.display().to_string(),
        ],
    ] {
        let r = bin().args(&args).output().unwrap();
        assert_eq!(r.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(err.contains("error"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    let same = bin().arg("diff").arg(&ep).arg(&ep).output().unwrap();
    assert_eq!(same.status.code(), Some(0));
    assert_eq!(String::from_utf8_lossy(&same.stdout), "same\n");
    let other = dir.join("other.jsonl");
    bin()
        .args([
            "run",
            "specs/tasks/kitchen/pick_up_soda.yaml",
            "--seed",
            "2",
            "--out",
        ])
        .arg(&other)
        .output()
        .unwrap();
    let d = bin().arg("diff").arg(&ep).arg(&other).output().unwrap();
    assert_eq!(d.status.code(), Some(1));
    // Forking needs a planner and an output file.
    let f = bin()
        .arg("replay")
        .arg(&ep)
        .args(["--fork-at", "1"])
        .output()
        .unwrap();
    assert_eq!(f.status.code(), Some(2));
    let forked = dir.join("forked.jsonl");
    let f = bin()
        .arg("replay")
        .arg(&ep)
        .args([
            "--fork-at",
            "1",
            "--planner",
            "specs/planners/oracle.yaml",
            "--out",
        ])
        .arg(&forked)
        .output()
        .unwrap();
    assert_eq!(
        f.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&f.stderr)
    );
    assert!(Transcript::read(&forked).unwrap().outcome.unwrap().success);
}

fn snapshot_settings() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path("../../snapshots");
    s.set_prepend_module_to_snapshot(false);
    s
}

fn json(v: &impl serde::Serialize) -> String {
    serde_json::to_string_pretty(v).unwrap()
}

#[test]
fn snapshots_of_replay_and_diff_output() {
    let dir = tmp("snapshots");
    let mut c = Compiler::new();
    let path = "specs/tasks/kitchen/pick_up_soda.yaml";
    let task = c.compile_task(Path::new(path)).unwrap();
    let t = record(
        &task,
        1,
        &planner(PlannerType::TextFeedback),
        &dir.join("a.jsonl"),
    );
    let pattern = c
        .compile_task(Path::new(
            "tests/fixtures/replay/pick_up_soda_semicolons.yaml",
        ))
        .unwrap();
    let noisy = c
        .compile_task(Path::new("tests/fixtures/replay/pick_up_soda_noisy.yaml"))
        .unwrap();
    let by_pattern = replay(&pattern, &t, EnvMode::Recorded, "episode.jsonl", false).unwrap();
    let by_noise = replay(&noisy, &t, EnvMode::Live, "episode.jsonl", false).unwrap();
    assert!(!by_pattern.identical, "{}", by_pattern.text());
    assert!(!by_noise.identical, "{}", by_noise.text());
    // The same planner on the noisy task from scratch.
    let b = record(
        &noisy,
        1,
        &planner(PlannerType::TextFeedback),
        &dir.join("b.jsonl"),
    );
    let episodes = diff(&t, &b);
    assert!(!episodes.same);
    let runs_dir = tmp("snapshots-runs");
    let (ra, rb) = two_runs(&runs_dir, "tests/fixtures/replay/suite.yaml");
    let mut runs = diff_runs(&ra, &rb).unwrap();
    assert!(!runs.flipped.is_empty());
    assert_eq!(
        (runs.a.as_str(), runs.b.as_str()),
        (ra.to_str().unwrap(), rb.to_str().unwrap())
    );
    // The runs' temp directories, as the machine would not make them again.
    (runs.a, runs.b) = ("runs/a".into(), "runs/b".into());
    snapshot_settings().bind(|| {
        insta::assert_snapshot!("replay_pattern_text", by_pattern.text());
        insta::assert_snapshot!("replay_pattern_json", json(&by_pattern));
        insta::assert_snapshot!("replay_noise_text", by_noise.text());
        insta::assert_snapshot!("replay_noise_json", json(&by_noise));
        insta::assert_snapshot!("diff_episode_text", episodes.text());
        insta::assert_snapshot!("diff_episode_json", json(&episodes));
        insta::assert_snapshot!("diff_runs_text", runs.text());
        insta::assert_snapshot!("diff_runs_json", json(&runs));
    });
}

#[test]
fn recorded_real_model_episodes_replay_without_a_server() {
    // SmolLM2-135M episodes recorded against the local llama-cpp-python
    // server (tests/fixtures/real_llm/README.md); no server runs here.
    let files =
        monologue::internals::record::transcript_files(Path::new("tests/fixtures/real_llm"))
            .unwrap();
    assert!(files.len() >= 2, "{files:?}");
    for f in files {
        let t = Transcript::read(&f).unwrap();
        assert_eq!(t.header.planner.as_ref().unwrap()["type"], "openai");
        let task = task_of(&t, &f, &Against::Recorded).unwrap();
        for mode in [EnvMode::Recorded, EnvMode::Live] {
            let r = replay(&task, &t, mode, "x", true).unwrap();
            assert!(r.identical, "{} {mode:?}:\n{}", f.display(), r.text());
        }
    }
}
