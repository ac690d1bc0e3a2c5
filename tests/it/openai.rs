//! The OpenAI-compatible planner against a real HTTP server on loopback that
//! injects faults: every episode recovers or ends with the right recorded
//! reason, transcripts stay valid JSON, and the API key is written nowhere.

use crate::common::{run, tmp};

use crate::common::server::{Reply, Server};
use monologue::internals::compile::{CompiledTask, Compiler};
use monologue::internals::graph::EndReason;
use monologue::internals::planner::{PlannerConfig, PlannerOptions};
use monologue::internals::record::{Record, Transcript};
use monologue::internals::run::human::Scripted;
use monologue::internals::run::sink::{Memory, Recorder};
use monologue::internals::spec::types::{ApiMode, PlannerType};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn task() -> CompiledTask {
    Compiler::new()
        .compile_task(Path::new("tests/fixtures/tasks/kitchen_coke.yaml"))
        .unwrap()
}

fn config(base: &str, cache: Option<PathBuf>) -> PlannerConfig {
    let mut c = PlannerConfig::oracle();
    c.spec.name = "loopback".into();
    c.spec.planner = PlannerType::Openai;
    c.spec.base_url = Some(base.into());
    c.spec.model = Some("test-model".into());
    c.spec.timeout_s = 0.4;
    c.spec.attempts = 8;
    c.spec.backoff_ms = 5;
    c.spec.api_key_env = Some("MONOLOGUE_TEST_NO_SUCH_KEY".into());
    c.options = PlannerOptions {
        no_cache: cache.is_none(),
        cache_path: cache,
        ..PlannerOptions::default()
    };
    c
}

fn plans(m: &Memory) -> Vec<monologue::internals::record::Event> {
    m.records
        .iter()
        .filter_map(|r| match r {
            Record::Event(e) if e.plan.is_some() => Some(e.clone()),
            _ => None,
        })
        .collect()
}

#[test]
fn recovers_from_each_fault_in_turn() {
    let server = Server::start(
        vec![
            Reply::Status(429, Some("1".into())),
            Reply::Status(500, None),
            Reply::Stall(
                Duration::from_secs(2),
                Box::new(Reply::Text(" too late".into())),
            ),
            Reply::Drop,
            Reply::Truncated,
            Reply::Json(serde_json::json!({"choices": []})),
            Reply::Text(" find a coke".into()),
            Reply::Text(" pick up the coke".into()),
            Reply::Text(" done.".into()),
        ],
        None,
    );
    let t = task();
    let started = Instant::now();
    let (o, m) = run(&t, 0, &config(&server.base_url, None));
    assert!(
        started.elapsed() >= Duration::from_secs(1),
        "Retry-After was not honoured"
    );
    assert_eq!(o.reason, EndReason::Stop, "{:?}", o.detail);
    assert!(o.success);
    let p = plans(&m);
    assert_eq!(p[0].plan.as_ref().unwrap().attempts, Some(7));
    assert_eq!(p[0].form.as_deref(), Some("find"));
    assert_eq!(server.requests(), 9);
    assert!(m.text.ends_with("Human: pick up the coke\nRobot: 1. find a coke[scene: coke, sprite, apple]\n2. pick up the coke[scene: sprite, apple]\n3. done."), "{}", m.text);
}

#[test]
fn gives_up_after_its_attempts_as_planner_error() {
    let server = Server::start(vec![], Some(Reply::Status(503, None)));
    let t = task();
    let mut cfg = config(&server.base_url, None);
    cfg.spec.attempts = 3;
    let (o, _) = run(&t, 0, &cfg);
    assert_eq!(o.reason, EndReason::PlannerError);
    assert!(
        o.detail
            .as_ref()
            .unwrap()
            .contains("gave up after 3 attempts"),
        "{:?}",
        o.detail
    );
    assert!(o.detail.as_ref().unwrap().contains("HTTP 503"));
    assert_eq!(server.requests(), 3);
}

#[test]
fn client_errors_are_not_retried() {
    let server = Server::start(vec![], Some(Reply::Status(401, None)));
    let (o, _) = run(&task(), 0, &config(&server.base_url, None));
    assert_eq!(o.reason, EndReason::PlannerError);
    assert_eq!(server.requests(), 1);
}

#[test]
fn a_completion_no_pattern_matches_is_recorded_invalid_and_re_asked() {
    let server = Server::start(vec![], Some(Reply::Text(" dance around the table".into())));
    let t = task();
    let (o, m) = run(&t, 0, &config(&server.base_url, None));
    assert_eq!(o.reason, EndReason::Invalid);
    let invalid: Vec<_> = plans(&m)
        .into_iter()
        .filter(|e| e.kind == "invalid")
        .collect();
    assert_eq!(invalid.len() as u32, t.format.format.invalid_retries + 1);
    assert_eq!(invalid[0].data["line"], "1. dance around the table");
    // The re-asked prompts show the invalid line.
    let last = server.seen.lock().unwrap().last().unwrap().body["prompt"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(
        last.ends_with("Robot: 1. dance around the table\n1. dance around the table\n1."),
        "{last}"
    );
}

#[test]
fn recovers_after_an_invalid_completion() {
    let server = Server::start(
        vec![
            Reply::Text(" hmm".into()),
            Reply::Text(" find a coke".into()),
            Reply::Text(" pick up the coke".into()),
            Reply::Text(" done.".into()),
        ],
        None,
    );
    let (o, _) = run(&task(), 0, &config(&server.base_url, None));
    assert_eq!(o.reason, EndReason::Stop);
    assert!(o.success);
}

#[test]
fn a_completion_that_runs_past_a_stop_string_is_cut_there() {
    // A server that ignores stop strings, and a model that writes the env's
    // feedback itself: the feedback is the env's to give.
    let server = Server::start(
        vec![
            Reply::Text(" find a coke[success: yes][scene: coke]".into()),
            Reply::Text(" pick up the coke\n2. done.".into()),
            Reply::Text(" done.".into()),
        ],
        None,
    );
    let (o, m) = run(&task(), 0, &config(&server.base_url, None));
    assert!(o.success, "{:?}", o.detail);
    let plans = plans(&m);
    assert_eq!(plans[0].plan.as_ref().unwrap().completion, " find a coke");
    assert_eq!(
        plans[1].plan.as_ref().unwrap().completion,
        " pick up the coke"
    );
}

#[test]
fn completions_request_has_prompt_stop_and_model() {
    let server = Server::start(vec![Reply::Text(" done.".into())], None);
    let t = task();
    run(&t, 0, &config(&server.base_url, None));
    let seen = server.seen.lock().unwrap();
    assert_eq!(seen[0].path, "/v1/completions");
    assert_eq!(seen[0].body["model"], "test-model");
    assert_eq!(
        seen[0].body["stop"],
        serde_json::json!(["\n", "[success:", "[scene:"])
    );
    assert!(
        seen[0].body["prompt"]
            .as_str()
            .unwrap()
            .ends_with("Human: pick up the coke\nRobot: 1.")
    );
    assert!(seen[0].auth.is_none());
}

#[test]
fn chat_mode_takes_the_first_line_of_the_reply_as_the_rest_of_the_line() {
    let server = Server::start(
        vec![
            Reply::Text("find a coke\nand more text".into()),
            // Chat models repeat the start of the line they finish.
            Reply::Text("2. pick up the coke".into()),
            Reply::Text("done.".into()),
        ],
        None,
    );
    let mut cfg = config(&server.base_url, None);
    cfg.spec.mode = ApiMode::Chat;
    let (o, _) = run(&task(), 0, &cfg);
    assert!(o.success, "{:?}", o.detail);
    let seen = server.seen.lock().unwrap();
    assert_eq!(seen[0].path, "/v1/chat/completions");
    assert_eq!(seen[0].body["messages"][1]["role"], "user");
}

#[test]
fn scoring_ranks_candidates_by_logprob_times_affordance() {
    let table = vec![
        (" find a coke".to_string(), -1.0),
        (" find a sprite".to_string(), -0.5),
        (" pick up the coke".to_string(), -0.2),
        (" done.".to_string(), -3.0),
    ];
    let server = Server::start(vec![], Some(Reply::Scores(table)));
    let mut cfg = config(&server.base_url, None);
    cfg.spec.scoring = true;
    let (_, m) = run(&task(), 0, &cfg);
    let first = &plans(&m)[0];
    let scores = first
        .plan
        .as_ref()
        .unwrap()
        .scores
        .as_ref()
        .unwrap()
        .as_array()
        .unwrap()
        .clone();
    assert!(scores.len() > 10, "candidates: {}", scores.len());
    // The best logprob wins: "pick up the coke" (-0.2) over "find a sprite" (-0.5).
    assert_eq!(first.form.as_deref(), Some("pick_up"));
    let seen = server.seen.lock().unwrap();
    assert_eq!(seen[0].body["echo"], true);
    assert_eq!(seen[0].body["logprobs"], 1);
    assert_eq!(seen[0].body["max_tokens"], 0);
}

/// SayCan scores only well-typed candidates: on the warehouse, whose
/// `lift` and `lower` take a pallet, no candidate names the crate in the
/// scene, and the best-scored lift of the pallet is chosen.
#[test]
fn scoring_offers_only_candidates_of_the_arguments_kinds() {
    let task = Compiler::new()
        .compile_task(Path::new("tests/fixtures/forklift/tasks/clear_dock.yaml"))
        .unwrap();
    let scene = task.scene(0).unwrap();
    let kind_of = |o: &String| task.env.vocab.objects[o].kind.clone();
    let crates: Vec<String> = scene
        .objects
        .iter()
        .filter(|o| kind_of(o).as_deref() == Some("crate"))
        .cloned()
        .collect();
    let pallet = scene
        .objects
        .iter()
        .find(|o| kind_of(o).as_deref() == Some("pallet"))
        .unwrap()
        .clone();
    assert!(!crates.is_empty(), "{scene:?}");
    let table = vec![(format!(" lift the {pallet}"), -0.1)];
    let server = Server::start(vec![], Some(Reply::Scores(table)));
    let mut cfg = config(&server.base_url, None);
    cfg.spec.scoring = true;
    let (_, m) = run(&task, 0, &cfg);
    let first = &plans(&m)[0];
    let scores = first
        .plan
        .as_ref()
        .unwrap()
        .scores
        .as_ref()
        .unwrap()
        .to_string();
    assert!(scores.contains(&format!("lift the {pallet}")), "{scores}");
    assert!(scores.contains("drive to the dock"), "{scores}");
    for c in &crates {
        assert!(!scores.contains(c.as_str()), "{c} is a candidate: {scores}");
    }
    assert_eq!(first.form.as_deref(), Some("lift"));
}

#[test]
fn a_cached_rerun_makes_no_request() {
    let dir = tmp("cache");
    let cache = dir.join("responses.sqlite");
    let server = Server::start(
        vec![
            Reply::Text(" find a coke".into()),
            Reply::Text(" pick up the coke".into()),
            Reply::Text(" done.".into()),
        ],
        Some(Reply::Status(500, None)),
    );
    let t = task();
    let (o1, _) = run(&t, 0, &config(&server.base_url, Some(cache.clone())));
    assert!(o1.success);
    assert_eq!((o1.planner_calls, o1.cache_hits), (3, 0));
    let before = server.requests();
    let (o2, m2) = run(&t, 0, &config(&server.base_url, Some(cache.clone())));
    assert_eq!(server.requests(), before, "the re-run made requests");
    assert!(o2.success);
    assert_eq!((o2.planner_calls, o2.cache_hits), (0, 3));
    assert!(plans(&m2).iter().all(|e| e.plan.as_ref().unwrap().cached));
    // Errors are never cached: a fresh cache with a failing server stores nothing.
    let failing = Server::start(vec![], Some(Reply::Status(500, None)));
    let cache2 = dir.join("errors.sqlite");
    let mut cfg = config(&failing.base_url, Some(cache2.clone()));
    cfg.spec.attempts = 2;
    run(&t, 0, &cfg);
    assert!(
        monologue::internals::planner::cache::Cache::open(&cache2)
            .unwrap()
            .is_empty()
    );
}

#[test]
fn the_api_key_is_sent_but_written_nowhere() {
    let key = "sk-test-7f3a9c1e-do-not-leak";
    let dir = tmp("key");
    let server = Server::start(
        vec![
            Reply::Text(" find a coke".into()),
            Reply::Text(" pick up the coke".into()),
            Reply::Text(" done.".into()),
        ],
        None,
    );
    let planner = dir.join("planner.yaml");
    std::fs::write(
        &planner,
        format!("kind: planner\nname: keyed\ntype: openai\nbase_url: {}\nmodel: m\napi_key_env: MONOLOGUE_TEST_KEY\nbackoff_ms: 5\n", server.base_url),
    )
    .unwrap();
    let out = dir.join("episode.jsonl");
    let cache = dir.join("cache.sqlite");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_monologue"))
        .args([
            "run",
            "tests/fixtures/tasks/kitchen_coke.yaml",
            "--planner",
            planner.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .env("MONOLOGUE_TEST_KEY", key)
        .env("MONOLOGUE_CACHE", &cache)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        server.seen.lock().unwrap()[0].auth.as_deref(),
        Some(format!("Bearer {key}").as_str())
    );
    for (what, bytes) in [
        ("transcript", std::fs::read(&out).unwrap()),
        ("cache", std::fs::read(&cache).unwrap()),
        ("stdout", o.stdout.clone()),
        ("stderr", o.stderr.clone()),
    ] {
        assert!(
            !String::from_utf8_lossy(&bytes).contains(key),
            "the key is in the {what}"
        );
    }
    for f in std::fs::read_dir("snapshots").unwrap() {
        assert!(
            !std::fs::read_to_string(f.unwrap().path())
                .unwrap()
                .contains(key)
        );
    }
    // Every line of the transcript is valid JSON, and it reads back.
    for line in std::fs::read_to_string(&out).unwrap().lines() {
        serde_json::from_str::<serde_json::Value>(line).unwrap();
    }
    let t = Transcript::read(&out).unwrap();
    assert_eq!(t.outcome.unwrap().reason, EndReason::Stop);
    assert_eq!(
        t.header.planner.unwrap()["base_url"],
        server.base_url.as_str()
    );
}

#[test]
fn transcripts_of_failed_episodes_are_valid_json_line_by_line() {
    let dir = tmp("faults");
    let server = Server::start(
        vec![Reply::Truncated, Reply::Drop],
        Some(Reply::Status(500, None)),
    );
    let mut cfg = config(&server.base_url, None);
    cfg.spec.attempts = 3;
    let path = dir.join("e.jsonl");
    let t = task();
    let mut rec = Recorder::create(&path, false).unwrap();
    let mut planner = cfg.open().unwrap();
    let o = monologue::internals::run::run_episode(
        &t,
        0,
        planner.as_mut(),
        cfg.record(),
        &mut Scripted::new(&t.human),
        &mut rec,
    )
    .unwrap();
    assert_eq!(o.reason, EndReason::PlannerError);
    let body = std::fs::read_to_string(&path).unwrap();
    for line in body.lines() {
        serde_json::from_str::<serde_json::Value>(line).unwrap();
    }
    assert!(body.lines().last().unwrap().contains("\"planner_error\""));
}
