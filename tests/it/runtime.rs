//! Running episodes: the oracle solves every kitchen task, feedback beats no
//! feedback under disturbances, episodes are deterministic, evals resume,
//! humans answer and interject, and the CLI's exit codes mean what they say.

use crate::common;

use crate::common::{monologue, run, tmp};

use monologue::internals::compile::Compiler;
use monologue::internals::graph::EndReason;
use monologue::internals::planner::PlannerConfig;
use monologue::internals::record::{Record, Transcript};
use monologue::internals::run::sink::Memory;
use monologue::internals::spec::types::{PlannerType, VariantSpec};
use std::path::{Path, PathBuf};
use std::process::Command;

fn kitchen_tasks() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir("specs/tasks/kitchen")
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    v.sort();
    v
}

#[test]
fn the_oracle_solves_every_kitchen_task_at_every_seed_without_disturbances() {
    let mut c = Compiler::new();
    let off = VariantSpec {
        feedback: None,
        disturbances: Some(false),
        ..VariantSpec::default()
    };
    let oracle = PlannerConfig::oracle();
    for path in kitchen_tasks() {
        let task = c.compile_task_with(&path, None, &off).unwrap();
        for seed in 0..12 {
            let (o, m) = run(&task, seed, &oracle);
            assert!(
                o.success,
                "{} seed {seed}: {:?} {:?}\n{}",
                path.display(),
                o.reason,
                o.detail,
                m.text
            );
            assert_eq!(o.reason, EndReason::Stop);
        }
    }
}

#[test]
fn closed_loop_feedback_beats_feedback_off_under_disturbances() {
    let mut c = Compiler::new();
    let suite = c
        .compile_suite(Path::new("specs/suites/kitchen_paper.yaml"))
        .unwrap();
    let dir = tmp("feedback");
    let mut planner = PlannerConfig::oracle();
    planner.spec.planner = PlannerType::TextFeedback;
    planner.spec.name = "text_feedback".into();
    let opts = monologue::internals::eval::EvalOptions {
        out: dir.clone(),
        jobs: 2,
        episodes: Some(8),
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
    let (off, success, object) = (
        total("saycan+disturbed"),
        total("im_success+disturbed"),
        total("im_object_success+disturbed"),
    );
    assert!(success > off + 0.2, "success {success} vs off {off}");
    assert!(object > off + 0.2, "object+success {object} vs off {off}");
    assert!(total("im_success") > total("saycan"));
    for f in ["summary.md", "summary.json", "summary.csv"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let md = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(md.contains("| total |"));
    let csv = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    assert!(
        csv.starts_with(
            "family,task,variant,episodes,successes,failures,errors,rate,ci_low,ci_high"
        )
    );
    assert_eq!(csv.lines().count(), 1 + 8 * 6 + 4 * 6);
}

#[test]
fn the_same_seed_gives_the_same_episode() {
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("specs/tasks/kitchen/spilled_coke.yaml"))
        .unwrap();
    let mut planner = PlannerConfig::oracle();
    planner.spec.planner = PlannerType::TextFeedback;
    let strip = |m: &Memory| -> Vec<Record> {
        m.records
            .iter()
            .cloned()
            .map(|mut r| {
                match &mut r {
                    Record::Event(e) => {
                        if let Some(p) = &mut e.plan {
                            p.latency_ms = 0.0;
                        }
                    }
                    Record::Outcome(o) => o.wall_ms = 0.0,
                    Record::Header(_) => {}
                }
                r
            })
            .collect()
    };
    for seed in 0..5 {
        let (a, ma) = run(&task, seed, &planner);
        let (b, mb) = run(&task, seed, &planner);
        assert_eq!(ma.text, mb.text);
        assert_eq!(strip(&ma), strip(&mb));
        assert_eq!((a.success, a.steps), (b.success, b.steps));
    }
}

/// An eval of a suite with the oracle, 2 jobs, into `dir`.
fn oracle_eval(suite: &str, dir: &Path) -> monologue::internals::eval::Summary {
    let mut c = Compiler::new();
    let suite = c.compile_suite(Path::new(suite)).unwrap();
    let opts = monologue::internals::eval::EvalOptions {
        out: dir.to_path_buf(),
        jobs: 2,
        episodes: None,
        planner: PlannerConfig::oracle(),
        progress: false,
        retry_errors: false,
        force_resume: false,
        shard: None,
    };
    monologue::internals::eval::eval_suite(&mut c, &suite, &opts).unwrap()
}

#[test]
fn eval_resumes_skipping_episodes_recorded_whole() {
    let dir = tmp("resume");
    let run_eval = || oracle_eval("tests/fixtures/suite_small.yaml", &dir);
    let first = run_eval();
    assert_eq!(first.ran, 6);
    let again = run_eval();
    assert_eq!(again.ran, 0);
    // Delete one transcript, cut the outcome off another: both run again.
    let a = dir.join("plain/pick_up_soda/seed-0001.jsonl");
    std::fs::remove_file(&a).unwrap();
    let b = dir.join("plain/leave_top_drawer_open/seed-0002.jsonl");
    let body = std::fs::read_to_string(&b).unwrap();
    let cut: Vec<&str> = body.lines().collect();
    std::fs::write(&b, cut[..cut.len() - 1].join("\n") + "\n").unwrap();
    let third = run_eval();
    assert_eq!(third.ran, 2);
    assert!(Transcript::read(&b).unwrap().outcome.is_some());
    assert_eq!(third.tasks.iter().map(|r| r.successes).sum::<u32>(), 6);
}

#[test]
fn a_spec_failing_on_an_episodes_values_ends_that_episode_only() {
    // The format's guard reads blocks[3]; scenes have one to three blocks.
    let dir = tmp("spec_error");
    let report = oracle_eval("tests/fixtures/spec_error/suite.yaml", &dir);
    assert_eq!(report.ran, 6);
    let row = |task: &str| report.tasks.iter().find(|r| r.task == task).unwrap();
    assert_eq!(row("fourth_block").reasons.get("spec_error"), Some(&3));
    assert_eq!(row("pick_up_soda").successes, 3);
    let t = Transcript::read(&dir.join("plain/fourth_block/seed-0000.jsonl")).unwrap();
    let o = t.outcome.unwrap();
    assert!(!o.success);
    let why = o.detail.unwrap();
    assert!(
        why.contains("`when`") && why.contains("out of range"),
        "{why}"
    );
}

#[test]
fn humans_answer_and_interject_and_can_change_the_goal() {
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("tests/fixtures/tasks/kitchen_interjection.yaml"))
        .unwrap();
    let (o, m) = run(&task, 0, &PlannerConfig::oracle());
    assert!(o.success, "{:?}\n{}", o.detail, m.text);
    assert!(m.text.contains("2. pick up the coke and continue, Human: Actually, can you bring me an energy bar instead?\n"), "{}", m.text);
    assert!(m.text.contains("energy bar"));
    let inter = m.records.iter().find_map(|r| match r {
        Record::Event(e) if e.kind == "interjection" => Some(e.clone()),
        _ => None,
    });
    assert_eq!(inter.unwrap().step, 2);
}

#[test]
fn a_scripted_planner_reads_its_file() {
    let mut c = Compiler::new();
    let task = c
        .compile_task(Path::new("tests/fixtures/tasks/kitchen_coke.yaml"))
        .unwrap();
    let spec = c
        .load_planner(Path::new("tests/fixtures/give_up_planner.yaml"), None)
        .unwrap();
    let cfg = PlannerConfig::new(
        spec,
        Some(PathBuf::from("tests/fixtures/give_up_planner.yaml")),
        Default::default(),
    );
    let (o, m) = run(&task, 0, &cfg);
    assert_eq!(o.reason, EndReason::Stop);
    assert!(!o.success);
    assert!(m.text.ends_with("Robot: 1. done."));
}

#[test]
fn run_prints_the_listing_text_and_exits_by_outcome() {
    let dir = tmp("cli");
    let out = dir.join("soda.jsonl");
    let o = monologue(&[
        "run",
        "specs/tasks/kitchen/pick_up_soda.yaml",
        "--seed",
        "4",
        "--out",
        out.to_str().unwrap(),
        "--no-disturbances",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(
        text.starts_with("Human: pick up a soda\nRobot: 1. "),
        "{text}"
    );
    let t = Transcript::read(&out).unwrap();
    assert_eq!(t.header.seed, Some(4));
    // The task's path is recorded relative to the transcript's directory.
    let recorded = &t.header.task.as_ref().unwrap().path;
    let (found, _) = monologue::internals::record::resolve_recorded(recorded, Some(&out));
    assert_eq!(
        std::fs::canonicalize(found).unwrap(),
        std::fs::canonicalize("specs/tasks/kitchen/pick_up_soda.yaml").unwrap(),
        "{recorded}"
    );
    assert_eq!(t.header.task.as_ref().unwrap().sha256.len(), 64);
    assert_eq!(t.header.planner.as_ref().unwrap()["type"], "oracle");
    // The JSONL renders back to the text that was printed.
    let fmt = Compiler::new()
        .compile_format(Path::new("specs/formats/kitchen.yaml"), None)
        .unwrap();
    assert_eq!(
        monologue::internals::transcript::export(&fmt.format, &out)
            .unwrap()
            .text,
        text
    );
    let failed = monologue(&[
        "run",
        "tests/fixtures/tasks/kitchen_coke.yaml",
        "--planner",
        "tests/fixtures/give_up_planner.yaml",
        "--out",
        dir.join("f.jsonl").to_str().unwrap(),
    ]);
    assert_eq!(failed.status.code(), Some(1));
    let bad = monologue(&[
        "run",
        "tests/bad/unknown_key_task.yaml",
        "--out",
        dir.join("bad.jsonl").to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2));
    let no_url = monologue(&[
        "run",
        "tests/fixtures/tasks/kitchen_coke.yaml",
        "--planner",
        "specs/planners/openai_chat.yaml",
        "--base-url",
        "",
        "--out",
        dir.join("no_url.jsonl").to_str().unwrap(),
    ]);
    assert!(no_url.status.code() != Some(0));
}

#[test]
fn ctrl_c_records_an_interrupted_outcome() {
    let server = common::server::Server::start(
        vec![],
        Some(common::server::Reply::Stall(
            std::time::Duration::from_secs(30),
            Box::new(common::server::Reply::Text(" done.".into())),
        )),
    );
    let dir = tmp("sigint");
    let planner = dir.join("p.yaml");
    std::fs::write(
        &planner,
        format!(
            "kind: planner\nname: slow\ntype: openai\nbase_url: {}\nmodel: m\ntimeout_s: 60\n",
            server.base_url
        ),
    )
    .unwrap();
    let out = dir.join("e.jsonl");
    let mut child = Command::new(env!("CARGO_BIN_EXE_monologue"))
        .args([
            "run",
            "tests/fixtures/tasks/kitchen_coke.yaml",
            "--planner",
            planner.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--no-cache",
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    while server.requests() == 0 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    let t = Transcript::read(&out).unwrap();
    assert_eq!(t.outcome.unwrap().reason, EndReason::Interrupted);
}

#[test]
fn a_human_at_the_terminal_can_interject() {
    use std::io::Write;
    let dir = tmp("terminal");
    let out = dir.join("t.jsonl");
    let mut child = Command::new(env!("CARGO_BIN_EXE_monologue"))
        .args([
            "run",
            "tests/fixtures/tasks/kitchen_interjection.yaml",
            "--human",
            "terminal",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Nothing after step 1; a remark after step 2; nothing after.
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"\nplease hurry\n\n\n\n\n\n\n")
        .unwrap();
    let o = child.wait_with_output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains(", Human: please hurry\n"),
        "{text}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("anything to add?"));
    let t = Transcript::read(&out).unwrap();
    assert!(
        t.events
            .iter()
            .any(|e| e.kind == "interjection" && e.data["utterance"] == "please hurry")
    );
}

/// `ask human` and `listen human` write the kinds that play the `answer`
/// and `interjection` roles, whatever their names (`roles:`).
#[test]
fn ask_and_listen_follow_the_roles() {
    let dir = common::tmp("roles-renamed");
    let out = dir.join("r.jsonl");
    let o = common::monologue(&[
        "run",
        "tests/fixtures/roles/reply_task.yaml",
        "--planner",
        "tests/fixtures/roles/asking_planner.yaml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        o.status.code().is_some_and(|c| c <= 1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let t = monologue::Transcript::read(&out).unwrap();
    let kinds: Vec<&str> = t.events.iter().map(|e| e.kind.as_str()).collect();
    assert!(kinds.contains(&"reply"), "{kinds:?}");
    assert!(kinds.contains(&"remark"), "{kinds:?}");
    let text = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(
        text.contains("which drawer? Human: Yes, the top one., Human: the coke is on the counter"),
        "{text}"
    );
}

/// Runs a task of `tests/fixtures/renamed_skills/` at a seed with a shipped
/// planner; asserts exit 0 and returns the transcript and the printed text.
fn run_lab(task: &str, planner: &str, seed: u64, dir: &Path) -> (Transcript, String) {
    let out = dir.join(format!("{task}-{seed}.jsonl"));
    let o = monologue(&[
        "run",
        &format!("tests/fixtures/renamed_skills/{task}.yaml"),
        "--planner",
        &format!("specs/planners/{planner}.yaml"),
        "--seed",
        &seed.to_string(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{task} seed {seed}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let t = Transcript::read(&out).unwrap();
    (t, String::from_utf8_lossy(&o.stdout).to_string())
}

/// `text_feedback` knows what an action does from the env's declared
/// effects, not from skill names: on a domain whose skills are named like
/// no shipped env's, a grasp the scene shows failed (the vial is still
/// there) is tried again, and every episode succeeds.
#[test]
fn text_feedback_recovers_on_a_domain_with_its_own_skill_names() {
    let dir = tmp("renamed-skills");
    let mut retried = 0;
    for seed in 0..8 {
        let (t, text) = run_lab("vial_to_bench", "text_feedback", seed, &dir);
        let outcome = t.outcome.as_ref().unwrap();
        assert!(outcome.success, "seed {seed}: {outcome:?}\n{text}");
        let acts: Vec<(&str, bool)> = t
            .events
            .iter()
            .filter(|e| e.kind == "act")
            .map(|e| {
                let skill = e.data["skill"].as_str().unwrap_or("");
                (skill, e.data["ok"].as_bool().unwrap_or(true))
            })
            .collect();
        for w in acts.windows(2) {
            if w[0] == ("grasp", false) {
                assert_eq!(w[1].0, "grasp", "seed {seed}: {acts:?}");
                retried += 1;
            }
        }
    }
    assert!(
        retried > 0,
        "no seed of 0..8 failed a grasp: the test shows nothing"
    );
}

/// A disturbance rule with `fails: true` fails the action it follows, and
/// its `says:` names what it moved (`{item}`, `{robot}`); `text_feedback`
/// sees the vial still there and grasps again.
#[test]
fn a_failing_rule_says_what_slipped_and_the_planner_retries() {
    let dir = tmp("slippery-lab");
    let mut slipped = 0;
    for seed in 0..8 {
        let (t, text) = run_lab("vial_slips", "text_feedback", seed, &dir);
        assert!(t.outcome.as_ref().unwrap().success, "seed {seed}\n{text}");
        for e in t.events.iter().filter(|e| e.kind == "act") {
            if let Some(d) = e.data.get("disturbance").and_then(|d| d.as_str()) {
                assert_eq!(d, "the vial slipped from the gripper at the freezer");
                assert_eq!(
                    e.data["ok"], false,
                    "a rule with `fails: true` fails the act"
                );
                slipped += 1;
            }
        }
    }
    assert!(
        slipped > 0,
        "no seed of 0..8 slipped: the test shows nothing"
    );
}

/// `scene.unsolved` redraws a scene whose goal already holds at the start:
/// the oracle finishes at once on a third of the seeds without it, on none
/// with it.
#[test]
fn an_unsolved_scene_never_starts_at_its_goal() {
    let dir = tmp("unsolved");
    let first_steps = |task: &str| -> usize {
        (0..12)
            .filter(|seed| {
                let (t, _) = run_lab(task, "oracle", *seed, &dir);
                !t.events.iter().any(|e| e.kind == "act")
            })
            .count()
    };
    assert!(
        first_steps("vial_anywhere") > 0,
        "no seed starts solved: the test shows nothing"
    );
    assert_eq!(first_steps("vial_anywhere_unsolved"), 0);
}
