//! Results that never lie: errors are counted apart from failures (and
//! make `eval` exit 3), errored episodes can be run again, a search that
//! gives up says so, a resume with changed inputs is refused, a run
//! directory replays and reports wherever it is copied, and a replay
//! compares the outcome.

use crate::common::server::{Reply, Server};
use crate::common::{bin, monologue, tmp};
use monologue::internals::record::{EndReason, Transcript};
use serde_json::Value as Json;
use std::path::Path;

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string()
}

fn summary(dir: &Path) -> Json {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// The `total` row of a summary for a variant.
fn total<'a>(s: &'a Json, variant: &str) -> &'a Json {
    s["families"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["family"] == "total" && r["variant"] == variant)
        .unwrap()
}

/// A loopback port nothing listens on.
fn closed_port() -> u16 {
    let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    l.local_addr().unwrap().port()
}

#[test]
fn a_server_that_is_down_gives_errors_not_failures_and_retry_errors_completes_the_run() {
    let dir = tmp("results-down");
    let out = dir.join("run");
    let down = format!("http://127.0.0.1:{}/v1", closed_port());
    let eval = |base: &str, extra: &[&str]| {
        let mut args = vec![
            "eval",
            "tests/fixtures/results/suite_llm.yaml",
            "--out",
            out.to_str().unwrap(),
            "--jobs",
            "2",
            "--no-cache",
            "--base-url",
            base,
        ];
        args.extend(extra);
        monologue(&args)
    };
    let o = eval(&down, &[]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let s = summary(&out);
    let t = total(&s, "plain");
    assert_eq!(
        (&t["successes"], &t["failures"], &t["errors"]),
        (&0.into(), &0.into(), &4.into()),
        "{t}"
    );
    assert_eq!(t["error_reasons"]["planner_error"], 4);
    assert!(t["rate"].is_null(), "no episode ran: no rate, {t}");
    let md = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(
        md.contains("**4 episodes ended in an error** (planner_error 4)"),
        "{md}"
    );
    assert!(md.contains("| total | - (4 errors) |"), "{md}");
    // The report's index says so in a banner.
    let site = dir.join("site");
    let r = monologue(&[
        "report",
        out.to_str().unwrap(),
        "--out",
        site.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", stderr(&r));
    let index = std::fs::read_to_string(site.join("index.html")).unwrap();
    assert!(index.contains("id=\"error-banner\""), "no error banner");
    assert!(index.contains("4 episodes ended in an error"));

    // A plain resume keeps them and says how to run them again.
    let again = eval(&down, &[]);
    assert_eq!(again.status.code(), Some(3));
    assert!(stdout(&again).contains("(0 run now)"), "{}", stdout(&again));
    assert!(
        stderr(&again).contains("kept 4 episodes recorded with an error outcome")
            && stderr(&again).contains("--retry-errors"),
        "{}",
        stderr(&again)
    );

    // With a server up, --retry-errors runs exactly those four.
    let server = Server::start(vec![], Some(Reply::Text(" done.".into())));
    let retried = eval(&server.base_url, &["--retry-errors"]);
    assert_eq!(retried.status.code(), Some(0), "{}", stderr(&retried));
    assert!(
        stdout(&retried).contains("(4 run now)"),
        "{}",
        stdout(&retried)
    );
    assert!(server.requests() >= 4);
    let s = summary(&out);
    let t = total(&s, "plain");
    assert_eq!(t["errors"], 0, "{t}");
    assert_eq!(
        t["successes"].as_u64().unwrap() + t["failures"].as_u64().unwrap(),
        4
    );
    let manifest: Json =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["retries"][0]["errors"], 4, "{manifest}");
    // --allow-errors exits 0 with errors.
    let dir2 = dir.join("allowed");
    let allowed = monologue(&[
        "eval",
        "tests/fixtures/results/suite_llm.yaml",
        "--out",
        dir2.to_str().unwrap(),
        "--no-cache",
        "--base-url",
        &down,
        "--allow-errors",
    ]);
    assert_eq!(allowed.status.code(), Some(0), "{}", stderr(&allowed));
}

#[test]
fn a_search_that_finds_no_plan_gives_up_and_says_so() {
    let dir = tmp("results-give-up");
    let path = dir.join("ep.jsonl");
    let o = monologue(&[
        "run",
        "tests/fixtures/results/unreachable.yaml",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(3),
        "an error, not a failure: {}",
        stderr(&o)
    );
    let t = Transcript::read(&path).unwrap();
    let out = t.outcome.unwrap();
    assert_eq!(out.reason, EndReason::PlannerGaveUp);
    let detail = out.detail.unwrap();
    assert!(detail.contains("the search gave up"), "{detail}");
    assert!(detail.contains("states expanded"), "{detail}");
    // It never wrote the done form.
    assert!(
        t.events.iter().all(|e| e.form.as_deref() != Some("done")),
        "{:?}",
        t.events
    );
    // And a replay gives up the same way.
    let r = monologue(&["replay", path.to_str().unwrap()]);
    assert_eq!(stdout(&r), "identical\n", "{}", stderr(&r));
}

#[test]
fn a_replay_compares_the_outcome() {
    let dir = tmp("results-outcome");
    let path = dir.join("ep.jsonl");
    let o = monologue(&[
        "run",
        "specs/tasks/blocksworld/stack_three.yaml",
        "--seed",
        "1",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("\"type\":\"outcome\",\"success\":true"));
    let edited = text.replace(
        "\"type\":\"outcome\",\"success\":true",
        "\"type\":\"outcome\",\"success\":false",
    );
    std::fs::write(&path, edited).unwrap();
    for env in ["recorded", "live"] {
        let r = monologue(&["replay", path.to_str().unwrap(), "--env", env]);
        assert_eq!(r.status.code(), Some(1), "{env}: {}", stdout(&r));
        let said = stdout(&r);
        assert!(said.contains("outcome differs"), "{env}: {said}");
        assert!(
            said.contains("recorded failure after") && said.contains("replayed success after"),
            "{env}: {said}"
        );
    }
}

/// The project's specs and prompts copied into `dir`, to change freely.
fn project_copy(dir: &Path) {
    for part in ["specs", "prompts"] {
        let from = Path::new(env!("CARGO_MANIFEST_DIR")).join(part);
        for e in walkdir::WalkDir::new(&from) {
            let e = e.unwrap();
            let to = dir.join(part).join(e.path().strip_prefix(&from).unwrap());
            if e.file_type().is_dir() {
                std::fs::create_dir_all(&to).unwrap();
            } else {
                std::fs::copy(e.path(), &to).unwrap();
            }
        }
    }
}

#[test]
fn a_resume_with_changed_inputs_is_refused_naming_the_file_and_the_field() {
    let dir = tmp("results-inputs");
    project_copy(&dir);
    let eval = |extra: &[&str]| {
        bin()
            .current_dir(&dir)
            .args([
                "eval",
                "specs/suites/blocksworld.yaml",
                "--out",
                "runs/bw",
                "--episodes",
                "2",
            ])
            .args(extra)
            .output()
            .unwrap()
    };
    let first = eval(&[]);
    assert_eq!(first.status.code(), Some(0), "{}", stderr(&first));
    let env = dir.join("specs/envs/blocksworld.yaml");
    let text = std::fs::read_to_string(&env).unwrap();
    std::fs::write(&env, text.replace("{pick_up: 0.1}", "{pick_up: 1.0}")).unwrap();
    let refused = eval(&[]);
    assert_eq!(refused.status.code(), Some(2));
    let why = stderr(&refused);
    assert!(
        why.contains(
            "specs/envs/blocksworld.yaml changed (policy.failure_rate.pick_up: 0.1 -> 1.0)"
        ),
        "{why}"
    );
    assert!(why.contains("--force-resume"), "{why}");
    let forced = eval(&["--force-resume"]);
    assert_eq!(forced.status.code(), Some(0), "{}", stderr(&forced));
    let manifest = std::fs::read_to_string(dir.join("runs/bw/manifest.json")).unwrap();
    assert!(
        manifest.contains("policy.failure_rate.pick_up: 0.1 -> 1.0"),
        "{manifest}"
    );
    let md = std::fs::read_to_string(dir.join("runs/bw/summary.md")).unwrap();
    assert!(md.contains("Resumed with changed inputs"), "{md}");
    // A file the extends chain or the format reads counts too: the prefix.
    let prefix = dir.join("prompts/blocksworld.txt");
    let p = std::fs::read_to_string(&prefix).unwrap();
    std::fs::write(&prefix, p + "\n").unwrap();
    let again = eval(&[]);
    assert_eq!(again.status.code(), Some(2));
    assert!(
        stderr(&again).contains("prompts/blocksworld.txt changed"),
        "{}",
        stderr(&again)
    );
}

#[test]
fn a_copied_run_replays_and_reports_with_no_project() {
    let dir = tmp("results-travel");
    let run = dir.join("made/sim");
    let o = monologue(&[
        "eval",
        "specs/suites/sim_paper.yaml",
        "--out",
        run.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // Copied to a directory outside the project, replayed from one with no specs/.
    let elsewhere = dir.join("colleague/has/it");
    std::fs::create_dir_all(&elsewhere).unwrap();
    let copy = elsewhere.join("sim");
    let cp = std::process::Command::new("cp")
        .args(["-r", run.to_str().unwrap(), copy.to_str().unwrap()])
        .status()
        .unwrap();
    assert!(cp.success());
    let r = bin()
        .current_dir(&elsewhere)
        .args(["replay", "sim"])
        .output()
        .unwrap();
    assert_eq!(
        stdout(&r),
        "1200 episodes: 1200 identical, 0 diverged\n",
        "{}",
        stderr(&r)
    );
    assert!(stderr(&r).contains("against the files it was recorded with"));

    // Its report (a smaller run: the pictures of 1,200 would be slow) shows
    // every last prompt, checked against the recorded hash.
    let kitchen = dir.join("made/kitchen");
    let o = monologue(&[
        "eval",
        "specs/suites/kitchen_paper.yaml",
        "--out",
        kitchen.to_str().unwrap(),
        "--episodes",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let kcopy = elsewhere.join("kitchen");
    std::fs::rename(&kitchen, &kcopy).unwrap();
    let site = elsewhere.join("site");
    let rep = bin()
        .current_dir(&elsewhere)
        .args(["report", "kitchen", "--out", "site"])
        .output()
        .unwrap();
    assert!(rep.status.success(), "{}", stderr(&rep));
    let pages: Vec<_> = walkdir::WalkDir::new(site.join("episodes"))
        .into_iter()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().extension().is_some_and(|x| x == "html"))
        .collect();
    assert_eq!(pages.len(), 48);
    for p in pages {
        let html = std::fs::read_to_string(p.path()).unwrap();
        assert!(
            html.contains("matches the recorded prompt hash"),
            "{}",
            p.path().display()
        );
    }
}
