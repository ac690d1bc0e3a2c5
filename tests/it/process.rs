//! Process envs (docs/process-env.md) with a small fake simulator
//! (tests/fixtures/process/fake_env.py): the oracle plays the env's expert,
//! one process serves a worker's episodes, a process that crashes, hangs,
//! writes garbage or reports an error ends only its episode, and recorded
//! episodes replay without the program.

use crate::common;

use crate::common::{monologue, tmp};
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

/// `text_feedback` plans on an env's model, and a process env has none: it
/// says so and the episode ends as a planner error, never with a `done`
/// line written at once.
#[test]
fn text_feedback_refuses_a_process_env_with_a_reason() {
    let dir = tmp("process-text-feedback");
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/process/guess.yaml"))
        .unwrap();
    let cfg = common::planner(monologue::internals::spec::types::PlannerType::TextFeedback);
    let t = common::record(&task, 0, &cfg, &dir.join("g0.jsonl"));
    let o = t.outcome.as_ref().unwrap();
    assert_eq!(o.reason, EndReason::PlannerError, "{o:?}");
    assert!(
        o.detail
            .as_deref()
            .is_some_and(|d| d.contains("process env has none") && d.contains("oracle")),
        "{o:?}"
    );
    assert!(t.events.iter().all(|e| e.kind != "act"), "{:?}", t.events);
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

/// A run of the binary: its exit code, its peak memory (KiB) and how long
/// it took.
#[cfg(target_os = "linux")]
fn run_measured(args: &[&str]) -> (Option<i32>, i64, std::time::Duration) {
    let started = std::time::Instant::now();
    // Reaped by wait4, which also gives its rusage.
    #[allow(clippy::zombie_processes)]
    let child = common::bin()
        .args(args)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let pid = child.id() as libc::pid_t;
    let mut status = 0;
    // SAFETY: wait4 fills a zeroed rusage for our own child.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(r, pid);
    let code = libc::WIFEXITED(status).then(|| libc::WEXITSTATUS(status));
    (code, usage.ru_maxrss, started.elapsed())
}

/// The outcome's detail of an episode that ended in an env error.
fn env_error(path: &Path) -> String {
    let t = Transcript::read(path).unwrap();
    let o = t.outcome.unwrap();
    assert_eq!(o.reason, EndReason::EnvError, "{o:?}");
    o.detail.unwrap()
}

#[cfg(target_os = "linux")]
#[test]
fn stderr_without_newlines_is_kept_as_a_bounded_tail() {
    let dir = tmp("process-stderr-flood");
    let out = dir.join("ep.jsonl");
    let (code, rss_kib, _) = run_measured(&[
        "run",
        "tests/fixtures/process/guess_stderr_flood.yaml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(3), "an env error");
    // Two seconds of a flood of about a gigabyte a second, kept in 8 KiB.
    assert!(rss_kib < 200 << 10, "peak memory {rss_kib} KiB");
    let detail = env_error(&out);
    assert!(
        detail.starts_with("no answer to `act` within 2.0 s; its stderr ended with:\n[...]\n"),
        "{}",
        &detail[..detail.len().min(300)]
    );
    let tail = detail.rsplit("[...]\n").next().unwrap();
    assert!(
        tail.len() <= 8 << 10 && tail.len() > 4 << 10,
        "{}",
        tail.len()
    );
    // Cut on a character's boundary: two-byte characters, whole.
    assert!(tail.chars().all(|c| c == 'é'), "{:?}", &tail[..40]);
}

#[cfg(target_os = "linux")]
#[test]
fn a_line_without_end_on_stdout_is_cut_off() {
    let dir = tmp("process-long-line");
    let out = dir.join("ep.jsonl");
    let (code, rss_kib, took) = run_measured(&[
        "run",
        "tests/fixtures/process/guess_long_line.yaml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(3), "an env error");
    // A gigabyte written, at most a line of 16 MiB read (and one more in the pipe).
    assert!(rss_kib < 200 << 10, "peak memory {rss_kib} KiB");
    assert!(took.as_secs() < 10, "{took:?}");
    let detail = env_error(&out);
    assert!(
        detail.starts_with(
            "the process wrote a line longer than 16 MiB to stdout (an answer is one JSON object on one line)"
        ),
        "{}",
        &detail[..detail.len().min(300)]
    );
}

/// The state of a process and its process group, or `None` when there is
/// no such process.
#[cfg(target_os = "linux")]
fn proc_stat(pid: u32) -> Option<(char, u32)> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    let mut f = s[s.rfind(')')? + 1..].split_whitespace();
    let state = f.next()?.chars().next()?;
    let _ppid = f.next()?;
    Some((state, f.next()?.parse().ok()?))
}

/// Whether a process runs (a zombie does not: it waits to be reaped).
#[cfg(target_os = "linux")]
fn running(pid: u32) -> bool {
    proc_stat(pid).is_some_and(|(s, _)| s != 'Z' && s != 'X')
}

/// The running processes of a process group.
#[cfg(target_os = "linux")]
fn group(pgid: u32) -> Vec<u32> {
    std::fs::read_dir("/proc")
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().to_str()?.parse::<u32>().ok())
        .filter(|&pid| running(pid) && proc_stat(pid).is_some_and(|(_, g)| g == pgid))
        .collect()
}

/// Waits up to `secs` seconds for `alive` to be empty; what is left.
#[cfg(target_os = "linux")]
fn left_after(secs: u64, alive: impl Fn() -> Vec<u32>) -> Vec<u32> {
    let until = std::time::Instant::now() + std::time::Duration::from_secs(secs);
    loop {
        let left = alive();
        if left.is_empty() || std::time::Instant::now() > until {
            return left;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// Kills what a test started and left running (so a failing test leaves nothing).
#[cfg(target_os = "linux")]
fn kill_left(pids: &[u32]) {
    for &pid in pids {
        if running(pid) {
            // SAFETY: a plain system call on a process this test started.
            unsafe { libc::kill(pid as libc::pid_t, libc::SIGKILL) };
        }
    }
}

#[cfg(target_os = "linux")]
#[test]
fn a_program_that_exits_leaving_its_stdout_to_a_child_is_reported_at_once() {
    let dir = tmp("process-fork");
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/process/guess_fork.yaml"))
        .unwrap();
    let started = std::time::Instant::now();
    let out = dir.join("ep.jsonl");
    common::record(&task, 0, &PlannerConfig::oracle(), &out);
    let took = started.elapsed();
    let detail = env_error(&out);
    // "started PID in group PGID", from the program's stderr.
    let (child, pgid) = {
        let at = detail.find("\nstarted ").expect(&detail) + 1;
        let mut w = detail[at..].split_whitespace();
        let child: u32 = w.nth(1).unwrap().parse().unwrap();
        let pgid: u32 = w.nth(2).unwrap().parse().unwrap();
        (child, pgid)
    };
    let left = left_after(3, || group(pgid));
    kill_left(&[child]);
    assert!(
        detail.starts_with(
            "the process exited (exit status: 0) but a process it started still holds its stdout"
        ),
        "{detail}"
    );
    // The timeout is 30 s: it was not waited for.
    assert!(took.as_secs() < 10, "{took:?}");
    assert!(left.is_empty(), "still running in group {pgid}: {left:?}");
    assert!(!running(child));
}

/// A copy of the fixtures with a task of the fake game that marks its
/// processes in `DIR/pids` (and `params`, more reset params, as YAML).
#[cfg(target_os = "linux")]
fn marked_task(dir: &Path, env: &str, params: &str) -> (std::path::PathBuf, std::path::PathBuf) {
    copy_fixtures(dir);
    let pids = dir.join("pids");
    std::fs::create_dir_all(&pids).unwrap();
    let task = dir.join("marked.yaml");
    std::fs::write(
        &task,
        format!(
            "kind: task\nextends: guess.yaml\nname: marked\nenv: {env}\nenv_params: {{pid_dir: {}, {params}}}\n",
            serde_json::to_string(pids.to_str().unwrap()).unwrap()
        ),
    )
    .unwrap();
    (task, pids)
}

/// The pids marked in a pid dir with a suffix (`""`, `.hang`, `.helper`).
#[cfg(target_os = "linux")]
fn marked(pids: &Path, suffix: &str) -> Vec<u32> {
    std::fs::read_dir(pids)
        .unwrap()
        .filter_map(|e| {
            let name = e.ok()?.file_name().to_str()?.to_string();
            let pid = name.strip_suffix(suffix)?;
            pid.parse().ok()
        })
        .collect()
}

#[cfg(target_os = "linux")]
#[test]
fn what_a_program_started_ends_with_it() {
    let dir = tmp("process-helper");
    let (task_path, pids) = marked_task(&dir, "env.yaml", "helper: true");
    let task = Compiler::new().compile_task(&task_path).unwrap();
    let t = common::record(&task, 0, &PlannerConfig::oracle(), &dir.join("ep.jsonl"));
    assert!(t.outcome.unwrap().success);
    let helpers = marked(&pids, ".helper");
    assert_eq!(helpers.len(), 1);
    assert!(running(helpers[0]), "the helper runs during the episode");
    // The worker is done: its program is closed, and its group ended.
    monologue::close_processes();
    let left = left_after(3, || {
        helpers.iter().copied().filter(|&p| running(p)).collect()
    });
    kill_left(&helpers);
    assert!(left.is_empty(), "a program's helper outlived it: {left:?}");
}

#[cfg(target_os = "linux")]
#[test]
fn env_processes_die_with_a_killed_eval() {
    let dir = tmp("process-kill9");
    // Each episode's program hangs in its first act (the timeout is 30 s).
    let (_, pids) = marked_task(&dir, "env_slow.yaml", "fault: hang");
    std::fs::write(
        dir.join("hang_suite.yaml"),
        "kind: suite\nname: hang\nfamilies:\n  hang: [marked.yaml]\nseeds: 2\n",
    )
    .unwrap();
    let mut eval = common::bin()
        .args(["eval", "hang_suite.yaml", "--out", "run", "--jobs", "2"])
        .current_dir(&dir)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Both workers' programs are in their act.
    let until = std::time::Instant::now() + std::time::Duration::from_secs(20);
    while marked(&pids, ".hang").len() < 2 && std::time::Instant::now() < until {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let programs = marked(&pids, ".hang");
    let _ = eval.kill(); // SIGKILL: monologue ends nothing itself
    let _ = eval.wait();
    let left = left_after(5, || {
        programs.iter().copied().filter(|&p| running(p)).collect()
    });
    kill_left(&programs);
    assert_eq!(
        programs.len(),
        2,
        "both workers' programs started: {programs:?}"
    );
    assert!(
        left.is_empty(),
        "env processes outlived monologue: {left:?}"
    );
}

#[test]
fn an_empty_text_in_an_observation_is_an_env_error() {
    let dir = tmp("process-empty");
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/process/guess_empty.yaml"))
        .unwrap();
    let out = dir.join("ep.jsonl");
    common::record(&task, 0, &PlannerConfig::oracle(), &out);
    let detail = env_error(&out);
    assert!(
        detail.starts_with("the process's `observation` observation has an empty `message`"),
        "{detail}"
    );
    assert!(
        detail.contains("for nothing, send words that say so"),
        "{detail}"
    );
    monologue::close_processes();
}

#[test]
fn an_env_that_answers_differently_is_not_snapshotted() {
    let dir = tmp("process-noise-snap");
    copy_fixtures(&dir);
    let snaps = dir.join("snaps");
    let snap = |mode: &str| {
        common::bin()
            .args(["snap", "guess.yaml", "guess_noise.yaml", mode, "--dir"])
            .arg(&snaps)
            .current_dir(&dir)
            .env_remove("CI")
            .output()
            .unwrap()
    };
    let o = snap("--accept");
    let text = String::from_utf8_lossy(&o.stdout).to_string() + &String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{text}");
    assert!(
        text.contains("guess_noise.yaml: not reproducible: its process env gave another oracle episode at seed 0 when run again (line 2 was"),
        "{text}"
    );
    assert!(
        text.contains("(noise "),
        "the first difference is shown: {text}"
    );
    // The reproducible task's snapshots are written, the other's not.
    let mut files: Vec<String> = std::fs::read_dir(&snaps)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    files.sort();
    assert_eq!(
        files,
        [
            "guess@episode.snap",
            "guess@graph.snap",
            "guess@prompt.snap"
        ],
        "{text}"
    );
    let check = snap("--check");
    assert_eq!(check.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&check.stdout).contains("3 same"));
}

#[test]
fn a_live_replay_of_an_env_that_answers_differently_says_why() {
    let dir = tmp("process-noise-replay");
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/process/guess_noise.yaml"))
        .unwrap();
    let path = dir.join("ep.jsonl");
    common::record(&task, 0, &PlannerConfig::oracle(), &path);
    monologue::close_processes();
    let o = monologue(&["replay", path.to_str().unwrap(), "--env", "live"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "{text}");
    assert!(text.contains(": feedback differs\n"), "{text}");
    assert!(
        text.contains(
            "hint: a process env must answer the same seed and the same actions the same way"
        ),
        "{text}"
    );
    // A recorded replay needs no program, and is identical.
    let r = monologue(&["replay", path.to_str().unwrap()]);
    assert_eq!(String::from_utf8_lossy(&r.stdout), "identical\n");
}
