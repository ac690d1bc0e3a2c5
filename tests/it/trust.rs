//! Runs and inputs you can trust: eval directories with an identity and one
//! writer, transcripts that are whole or named `.partial`, replay from any
//! directory, bounded work on hostile input, honest verdicts and exit codes,
//! pictures whose labels do not collide. (The bad-spec corpus in tests/bad/
//! covers the new `check` errors, with snapshots.)

use crate::common;

use crate::common::{bin, monologue, record, tmp};
use monologue::internals::compile::Compiler;
use monologue::internals::eval::manifest::DirLock;
use monologue::internals::planner::PlannerConfig;
use monologue::internals::record::{Outcome, Transcript};
use monologue::internals::run::sink::{Recorder, Sink, partial_path};
use monologue::internals::spec::types::PlannerType;
use std::path::{Path, PathBuf};
use std::process::Output;

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string()
}

/// The paper's kitchen listing imported into `dir`: a directory of kitchen transcripts.
fn kitchen_transcripts(dir: &Path) -> PathBuf {
    let out = dir.join("listing");
    let o = monologue(&[
        "import",
        "--format",
        "kitchen",
        "prompts/kitchen.txt",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    out
}

fn eval(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "eval",
        "tests/fixtures/suite_small.yaml",
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ];
    args.extend_from_slice(extra);
    monologue(&args)
}

#[test]
fn eval_refuses_to_resume_another_run() {
    let dir = tmp("identity");
    let out = dir.join("run");
    let first = eval(&out, &[]);
    assert_eq!(first.status.code(), Some(0), "{}", stderr(&first));
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(manifest.contains("\"planner_sha256\""), "{manifest}");
    // The same eval again resumes (nothing to run).
    let again = eval(&out, &[]);
    assert_eq!(again.status.code(), Some(0), "{}", stderr(&again));
    assert!(stdout(&again).contains("(0 run now)"), "{}", stdout(&again));
    // Another planner, other seeds: refused, naming what differs.
    let other = eval(&out, &["--planner", "specs/planners/text_feedback.yaml"]);
    assert_eq!(other.status.code(), Some(2));
    assert!(
        stderr(&other).contains("its planner is oracle"),
        "{}",
        stderr(&other)
    );
    assert!(stderr(&other).contains("new --out"), "{}", stderr(&other));
    let seeds = eval(&out, &["--episodes", "5"]);
    assert_eq!(seeds.status.code(), Some(2));
    assert!(
        stderr(&seeds).contains("its seeds is 3"),
        "{}",
        stderr(&seeds)
    );
}

#[test]
fn a_second_eval_into_a_locked_directory_is_refused() {
    let dir = tmp("lock");
    let out = dir.join("run");
    let _held = DirLock::take(&out).unwrap();
    let second = eval(&out, &[]);
    assert_eq!(second.status.code(), Some(2));
    let pid = std::process::id().to_string();
    assert!(stderr(&second).contains(&pid), "{}", stderr(&second));
    assert!(!out.join("manifest.json").exists());
}

#[test]
fn a_transcript_is_partial_until_its_outcome() {
    let dir = tmp("partial");
    let path = dir.join("ep.jsonl");
    let mut rec = Recorder::create(&path, false).unwrap();
    let mut c = Compiler::new();
    let t = c
        .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda.yaml"))
        .unwrap();
    let scene = monologue::internals::env::scene::sample(&t.sampler, &t.env.vocab, 0).unwrap();
    rec.header(&monologue::internals::run::header(
        &t,
        0,
        serde_json::Value::Null,
        Some(&scene),
    ))
    .unwrap();
    assert!(partial_path(&path).exists());
    assert!(
        !path.exists(),
        "a transcript without an outcome stands in the run"
    );
    let o = Outcome {
        success: false,
        reward: 0.0,
        steps: 0,
        reason: monologue::internals::record::EndReason::Stop,
        detail: None,
        planner_calls: 0,
        cache_hits: 0,
        wall_ms: 0.0,
        goal: vec![],
    };
    rec.outcome(&o).unwrap();
    assert!(path.exists() && !partial_path(&path).exists());
    assert!(Transcript::read(&path).unwrap().is_complete());
}

#[test]
fn directory_commands_skip_and_list_what_they_cannot_read() {
    let dir = tmp("skip");
    let out = dir.join("run");
    assert_eq!(eval(&out, &[]).status.code(), Some(0));
    // One transcript cut before its outcome, one that is not JSON.
    let cut = out.join("plain/pick_up_soda/seed-0001.jsonl");
    let body = std::fs::read_to_string(&cut).unwrap();
    let lines: Vec<&str> = body.lines().collect();
    std::fs::write(&cut, lines[..lines.len() - 1].join("\n") + "\n").unwrap();
    std::fs::write(out.join("plain/garbage.jsonl"), "not json\n").unwrap();
    let r = monologue(&["replay", out.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(1), "{}", stderr(&r));
    let text = stdout(&r);
    assert!(
        text.contains("5 identical, 0 diverged, 2 skipped"),
        "{text}"
    );
    assert!(text.contains("seed-0001.jsonl: no outcome"), "{text}");
    let d = monologue(&["diff", out.to_str().unwrap(), out.to_str().unwrap()]);
    assert_eq!(d.status.code(), Some(1));
    assert!(stdout(&d).contains("skipped"), "{}", stdout(&d));
    let e = monologue(&["export", "--format", "kitchen", out.to_str().unwrap()]);
    assert_eq!(e.status.code(), Some(1));
    assert!(stderr(&e).contains("skipped"), "{}", stderr(&e));
    assert!(!stdout(&e).is_empty());
}

#[test]
fn an_interrupted_episode_is_an_error_not_a_failure() {
    use monologue::internals::eval::{Tally, summarize, units};
    let mut c = Compiler::new();
    let suite = c
        .compile_suite(Path::new("tests/fixtures/suite_small.yaml"))
        .unwrap();
    let units = units(&mut c, &suite, &PlannerConfig::oracle()).unwrap();
    let outcome = |reason, success| Outcome {
        success,
        reward: 0.0,
        steps: 1,
        reason,
        detail: None,
        planner_calls: 1,
        cache_hits: 0,
        wall_ms: 1.0,
        goal: vec![],
    };
    let mut tallies = vec![Tally::default(); units.len()];
    use monologue::internals::record::EndReason;
    tallies[0].add(&outcome(EndReason::Stop, true), true);
    tallies[0].add(&outcome(EndReason::Interrupted, false), true);
    let opts = monologue::internals::eval::EvalOptions {
        out: PathBuf::from("unused"),
        jobs: 1,
        episodes: None,
        planner: PlannerConfig::oracle(),
        progress: false,
        retry_errors: false,
        force_resume: false,
        shard: None,
    };
    let s = summarize("small", &units, &tallies, 3, &opts, 0.0, 0);
    let row = &s.tasks[0];
    assert_eq!(
        (row.episodes, row.successes, row.failures, row.errors),
        (2, 1, 0, 1)
    );
    assert_eq!(row.rate, Some(1.0), "the interrupted episode is in no rate");
    assert_eq!(row.error_reasons["interrupted"], 1);
    assert_eq!(row.not_run, 1, "the unstarted seed");
    let md = s.markdown();
    assert!(md.contains("1 episodes ended in an error"), "{md}");
    assert!(md.contains("did not run"), "{md}");
}

#[test]
fn replay_finds_the_task_from_any_directory() {
    let dir = tmp("anywhere");
    let sub = dir.join("deep/er");
    std::fs::create_dir_all(&sub).unwrap();
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda.yaml"))
        .unwrap();
    let mut cfg = PlannerConfig::oracle();
    cfg.spec.planner = PlannerType::TextFeedback;
    record(&task, 3, &cfg, &sub.join("ep.jsonl"));
    let r = bin()
        .args(["replay", "ep.jsonl"])
        .current_dir(&sub)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    assert_eq!(stdout(&r), "identical\n");
    // Moved away from its task, it says where it looked.
    let away = sub.join("further/away");
    std::fs::create_dir_all(&away).unwrap();
    std::fs::copy(sub.join("ep.jsonl"), away.join("moved.jsonl")).unwrap();
    let lost = bin()
        .args(["replay", "moved.jsonl"])
        .current_dir(&away)
        .output()
        .unwrap();
    assert_eq!(lost.status.code(), Some(2));
    assert!(
        stderr(&lost).contains("relative to the transcript"),
        "{}",
        stderr(&lost)
    );
    assert!(stderr(&lost).contains("--task"), "{}", stderr(&lost));
}

#[test]
fn specs_are_found_upward_and_missing_files_get_a_did_you_mean() {
    let here = std::env::current_dir().unwrap();
    let check = bin()
        .arg("check")
        .current_dir(here.join("specs/tasks/kitchen"))
        .output()
        .unwrap();
    assert_eq!(check.status.code(), Some(0), "{}", stderr(&check));
    assert!(stdout(&check).ends_with("specs ok\n"), "{}", stdout(&check));
    let listing = kitchen_transcripts(&tmp("upward"));
    let export = bin()
        .args(["export", "--format", "kitchen"])
        .arg(&listing)
        .current_dir(here.join("specs/tasks"))
        .output()
        .unwrap();
    assert_eq!(export.status.code(), Some(0), "{}", stderr(&export));
    let typo = monologue(&["render", "specs/tasks/kitchen/pick_up_sodas.yaml"]);
    assert_eq!(typo.status.code(), Some(2));
    assert!(
        stderr(&typo).contains("did you mean `pick_up_soda.yaml`?"),
        "{}",
        stderr(&typo)
    );
    let planner = monologue(&[
        "run",
        "specs/tasks/kitchen/pick_up_soda.yaml",
        "--planner",
        "specs/planners/text_feedbak.yaml",
    ]);
    assert_eq!(planner.status.code(), Some(2));
    assert!(
        stderr(&planner).contains("did you mean `text_feedback.yaml`?"),
        "{}",
        stderr(&planner)
    );
}

/// Compiles a spec file on a thread with half the stack eval's workers get
/// (1 of 2 MiB): nothing a user writes may need a deep one.
fn check_on_small_stack(path: PathBuf) -> monologue::internals::compile::CheckReport {
    std::thread::Builder::new()
        .stack_size(1 << 20)
        .spawn(move || monologue::internals::compile::check_paths(&[path]).unwrap())
        .unwrap()
        .join()
        .expect("checking panicked or overflowed")
}

#[test]
fn hostile_nesting_is_an_error_on_a_small_stack() {
    for f in [
        "expr_too_deep",
        "expr_too_many_nots",
        "flow_too_deep",
        "yaml_too_deep",
        "yaml_alias_bomb",
    ] {
        let r = check_on_small_stack(PathBuf::from(format!("tests/bad/{f}.yaml")));
        assert_eq!(r.ok, 0, "{f}");
        assert!(
            r.errors[0].message.contains("deeper than") || r.errors[0].message.contains("expands"),
            "{f}: {}",
            r.errors[0]
        );
    }
    // Just inside the limit (32 levels: the goal, `len(`, 29 brackets,
    // `on(`): compiles, and the goal evaluates, on the small stack.
    let dir = tmp("nesting");
    let deepest = format!("{}on(pick, place){}", "[".repeat(29), "]".repeat(29));
    let task = dir.join("deep.yaml");
    std::fs::write(
        &task,
        format!(
            "extends: {}/tests/bad/support/good_task.yaml\nname: deep\ngoal: \"len({deepest}) == 1 and {}on(pick, place)\"\n",
            std::env::current_dir().unwrap().display(),
            "not not ".repeat(14)
        ),
    )
    .unwrap();
    let r = check_on_small_stack(task.clone());
    assert_eq!(r.ok, 1, "{:?}", r.errors);
    let run = std::thread::Builder::new()
        .stack_size(1 << 20)
        .spawn(move || {
            let t = Compiler::new().compile_task(&task).unwrap();
            common::run(&t, 0, &PlannerConfig::oracle()).0
        })
        .unwrap()
        .join()
        .expect("running panicked or overflowed");
    assert!(run.success, "{run:?}");
}

#[test]
fn devices_and_unbounded_inputs_are_refused() {
    for (args, needle) in [
        (
            vec!["import", "--format", "kitchen", "/dev/zero", "--out"],
            "not a regular file",
        ),
        (vec!["replay", "/dev/zero"], "not a regular file"),
        (vec!["check", "/dev/null"], "not a regular file"),
    ] {
        let dir = tmp("devices");
        let mut a: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        if a.last().map(String::as_str) == Some("--out") {
            a.push(dir.join("x").display().to_string());
        }
        let o = bin().args(&a).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{a:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{a:?}: {}", stderr(&o));
    }
}

#[test]
fn huge_counts_are_refused_before_any_work() {
    let dir = tmp("counts");
    let o = eval(&dir.join("run"), &["--episodes", "10000000"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("1 to 1000000"), "{}", stderr(&o));
    let p = monologue(&[
        "run",
        "specs/tasks/kitchen/pick_up_soda.yaml",
        "--planner",
        "tests/bad/planner_timeout_range.yaml",
        "--out",
        dir.join("x.jsonl").to_str().unwrap(),
    ]);
    assert_eq!(p.status.code(), Some(2), "{}", stderr(&p));
    assert!(
        stderr(&p).contains("`timeout_s` is 1e300"),
        "{}",
        stderr(&p)
    );
    assert!(stderr(&p).contains("`backoff_ms`"), "{}", stderr(&p));
}

#[test]
fn large_inputs_stay_linear() {
    let dir = tmp("large");
    // 40k YAML keys.
    let env = dir.join("keys.yaml");
    let mut s = String::from("kind: env\nname: k\nbackend: symbolic\nvocabulary:\n  objects:\n");
    for i in 0..40_000 {
        s.push_str(&format!("    o{i}: {{}}\n"));
    }
    s.push_str("skills: {}\n");
    std::fs::write(&env, s).unwrap();
    let r = monologue::internals::compile::check_paths(&[env]).unwrap();
    assert_eq!((r.ok, r.errors.len()), (1, 0), "{:?}", r.errors);
    // 8k flow statements.
    let flow = dir.join("flow.yaml");
    let mut s = format!(
        "extends: {}/tests/bad/support/good_task.yaml\nname: long\nflow: |\n",
        std::env::current_dir().unwrap().display()
    );
    for _ in 0..8_000 {
        s.push_str("  say instruction\n");
    }
    s.push_str("  end stop\n");
    std::fs::write(&flow, s).unwrap();
    let t = Compiler::new().compile_task(&flow).unwrap();
    assert_eq!(t.graph.nodes().len(), 8_001);
    // 40k unparsed lines, imported leniently.
    let text = dir.join("junk.txt");
    let lines: String = (0..40_000).map(|i| format!("junk line {i}\n")).collect();
    std::fs::write(&text, &lines).unwrap();
    let fmt = Compiler::new()
        .compile_format(Path::new("specs/formats/kitchen.yaml"), None)
        .unwrap();
    let rep = monologue::internals::transcript::import(&fmt.format, &text, &dir.join("imp"), true)
        .unwrap();
    assert_eq!(rep.unparsed.len(), 40_000);
    assert_eq!(rep.unparsed[39_999], 40_000);
    // A 300k-event episode with a tenth of its feedback changed.
    let task = Compiler::new()
        .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda.yaml"))
        .unwrap();
    let base = record(&task, 1, &PlannerConfig::oracle(), &dir.join("base.jsonl"));
    let mut a = base.clone();
    a.events.clear();
    let mut step = 0;
    while a.events.len() < 300_000 {
        for e in &base.events {
            let mut e = e.clone();
            e.step += step;
            a.events.push(e);
        }
        step += 20;
    }
    let mut b = a.clone();
    for (i, e) in b.events.iter_mut().enumerate() {
        if i % 10 == 3 {
            e.data.insert("x".into(), serde_json::json!(i));
        }
    }
    let d = monologue::internals::replay::diff::diff(&a, &b);
    assert_eq!(d.aligned, a.events.len());
    assert_eq!(d.changes.len(), a.events.len().div_ceil(10));
}

#[test]
fn verdicts_are_honest() {
    let dir = tmp("verdicts");
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("specs/tasks/kitchen/pick_up_soda.yaml"))
        .unwrap();
    let path = dir.join("ep.jsonl");
    let t = record(&task, 2, &PlannerConfig::oracle(), &path);
    // A changed kind or node is a difference.
    let mut other = t.clone();
    let i = other
        .events
        .iter()
        .position(|e| e.kind == "success")
        .unwrap();
    other.events[i].node = Some("n99".into());
    let d = monologue::internals::replay::diff::diff(&t, &other);
    assert!(!d.same, "a changed node diffs as the same");
    // An incomplete transcript is bad input, not identical.
    let body = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = body.lines().collect();
    let cut = dir.join("cut.jsonl");
    std::fs::write(&cut, lines[..lines.len() - 1].join("\n") + "\n").unwrap();
    let r = monologue(&["replay", cut.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2), "{}", stdout(&r));
    assert!(stderr(&r).contains("no outcome"), "{}", stderr(&r));
    // A second outcome is bad input.
    let twice = dir.join("twice.jsonl");
    std::fs::write(&twice, format!("{body}{}\n", lines[lines.len() - 1])).unwrap();
    let r = monologue(&["replay", twice.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr(&r).contains("after the outcome"), "{}", stderr(&r));
    // A task whose content changed since the recording is a difference.
    let mut wrong = t.clone();
    if let Some(f) = wrong.header.task.as_mut() {
        f.sha256 = "0".repeat(64);
    }
    let changed = dir.join("changed.jsonl");
    wrong.write(&changed).unwrap();
    let r = monologue(&["replay", changed.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(1), "{}", stdout(&r));
    assert!(stdout(&r).contains("spec differs"), "{}", stdout(&r));
    assert!(stdout(&r).contains("task file"), "{}", stdout(&r));
}

#[test]
fn outputs_fail_loudly_and_secrets_stay_out() {
    let dir = tmp("outputs");
    let listing = kitchen_transcripts(&dir);
    // A full disk is an error; a closed pipe is not.
    let full = bin()
        .args(["export", "--format", "kitchen"])
        .arg(&listing)
        .stdout(std::fs::File::create("/dev/full").unwrap())
        .output()
        .unwrap();
    assert_eq!(full.status.code(), Some(2), "{}", stderr(&full));
    assert!(stderr(&full).contains("No space left"), "{}", stderr(&full));
    let mut child = bin()
        .args(["export", "--format", "kitchen"])
        .arg(&listing)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let closed = child.wait_with_output().unwrap();
    assert!(stderr(&closed).is_empty(), "{}", stderr(&closed));
    // A corrupt response cache says what to do.
    let cache = dir.join("cache.sqlite");
    std::fs::write(&cache, "this is not a database, it only has a .sqlite name").unwrap();
    let server = common::server::Server::start(vec![], None);
    let o = bin()
        .args(["run", "tests/fixtures/tasks/kitchen_coke.yaml", "--planner"])
        .arg("specs/planners/openai_completions.yaml")
        .args(["--base-url", &server.base_url, "--out"])
        .arg(dir.join("c.jsonl"))
        .env("MONOLOGUE_CACHE", &cache)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("delete the file"), "{}", stderr(&o));
    // Credentials in a base URL are not written.
    let with_creds = server.base_url.replace("http://", "http://alice:hunter2@");
    let o = bin()
        .args(["run", "tests/fixtures/tasks/kitchen_coke.yaml", "--planner"])
        .arg("tests/fixtures/give_up_planner.yaml")
        .args(["--base-url", &with_creds, "--no-cache", "--out"])
        .arg(dir.join("creds.jsonl"))
        .output()
        .unwrap();
    let written = std::fs::read_to_string(dir.join("creds.jsonl")).unwrap_or_default()
        + &stderr(&o)
        + &stdout(&o);
    assert!(written.contains("127.0.0.1"), "{written}");
    assert!(!written.contains("hunter2"), "{written}");
}

#[test]
fn wrong_formats_past_ends_and_forks_are_reported_plainly() {
    let dir = tmp("plain");
    let wrong = monologue(&[
        "import",
        "--format",
        "kitchen",
        "tests/fixtures/listings/listing1_sim_tabletop.txt",
        "--out",
        dir.join("imp").to_str().unwrap(),
    ]);
    assert_eq!(wrong.status.code(), Some(1), "{}", stderr(&wrong));
    assert_eq!(stderr(&wrong).lines().count(), 1, "{}", stderr(&wrong));
    assert!(stderr(&wrong).contains("--lenient"));
    assert!(!dir.join("imp").exists(), "nothing is written");
    let lenient = monologue(&[
        "import",
        "--lenient",
        "--format",
        "kitchen",
        "tests/fixtures/listings/listing1_sim_tabletop.txt",
        "--out",
        dir.join("imp").to_str().unwrap(),
    ]);
    assert_eq!(lenient.status.code(), Some(0), "{}", stderr(&lenient));
    // --step past the end of the episode.
    let task = "specs/tasks/sim/pick_and_place.yaml";
    let t = Compiler::new().compile_task(Path::new(task)).unwrap();
    let ep = dir.join("ep.jsonl");
    record(&t, 0, &PlannerConfig::oracle(), &ep);
    let past = monologue(&[
        "scene",
        task,
        "--transcript",
        ep.to_str().unwrap(),
        "--step",
        "99",
        "--png",
        dir.join("x.png").to_str().unwrap(),
    ]);
    assert_eq!(past.status.code(), Some(2));
    assert!(stderr(&past).contains("past its end"), "{}", stderr(&past));
    // A fork's diff against its origin: one planner line.
    let fork = dir.join("fork.jsonl");
    let f = monologue(&[
        "replay",
        ep.to_str().unwrap(),
        "--fork-at",
        "1",
        "--planner",
        "specs/planners/text_feedback.yaml",
        "--out",
        fork.to_str().unwrap(),
    ]);
    assert!(f.status.code().is_some(), "{}", stderr(&f));
    let d = monologue(&["diff", ep.to_str().unwrap(), fork.to_str().unwrap()]);
    let shown = stdout(&d);
    let planner_lines: Vec<&str> = shown.lines().filter(|l| l.contains("planner")).collect();
    assert_eq!(planner_lines.len(), 1, "{shown}");
    assert!(
        planner_lines[0].contains("then text_feedback"),
        "{planner_lines:?}"
    );
}

#[test]
fn a_terminal_action_no_condition_handles_is_a_warning() {
    let dir = tmp("warn");
    let task = dir.join("no_stop.yaml");
    std::fs::write(
        &task,
        format!(
            "extends: {}/tests/bad/support/good_task.yaml\nname: no_stop\nflow: |\n  say instruction\n  repeat at most max_steps {{\n    plan action\n    act\n  }}\n  end max_steps\n",
            std::env::current_dir().unwrap().display()
        ),
    )
    .unwrap();
    let o = bin().arg("check").arg(&task).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("warning: the planner can write `done`"),
        "{}",
        stderr(&o)
    );
    assert!(
        stdout(&o).contains("1 specs ok, 1 warning"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn scene_labels_never_overlap_or_leave_the_picture() {
    use monologue::internals::env::Environment;
    use monologue::internals::env::picture::{labels, place};
    use monologue::internals::env::tabletop::PhysicsTabletop;
    let mut c = Compiler::new();
    for task in [
        "specs/tasks/real/object_sorting.yaml",
        "specs/tasks/sim/matching_bowls.yaml",
        "specs/tasks/real/block_stacking.yaml",
    ] {
        let t = c.compile_task(Path::new(task)).unwrap();
        for seed in 0..12 {
            let scene =
                monologue::internals::env::scene::sample(&t.sampler, &t.env.vocab, seed).unwrap();
            let env = PhysicsTabletop::new(&t.env.spec, t.env.vocab.clone(), &scene, seed);
            let ls = labels(env.table(), env.world());
            let at = place(&ls, 720.0, 748.0);
            let rects: Vec<[f32; 4]> = ls
                .iter()
                .zip(&at)
                .map(|(l, p)| {
                    [
                        p.0,
                        p.1,
                        p.0 + 8.0 * l.text.chars().count() as f32,
                        p.1 + 8.0,
                    ]
                })
                .collect();
            for (i, a) in rects.iter().enumerate() {
                assert!(
                    a[0] >= 0.0 && a[1] >= 28.0 && a[2] <= 720.0 && a[3] <= 748.0,
                    "{task} seed {seed}: `{}` is cut off at {a:?}",
                    ls[i].text
                );
                for (j, b) in rects.iter().enumerate().skip(i + 1) {
                    let apart = a[2] <= b[0] || b[2] <= a[0] || a[3] <= b[1] || b[3] <= a[1];
                    assert!(
                        apart,
                        "{task} seed {seed}: `{}` overlaps `{}`",
                        ls[i].text, ls[j].text
                    );
                }
            }
        }
    }
}
