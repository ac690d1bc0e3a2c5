//! A real model in the loop: SmolLM2-135M on the local llama-cpp-python
//! server (`scripts/local-llm.sh start`). Opt-in and slow: the tests are
//! `#[ignore]`d with the reason, and run with
//! `eval "$(scripts/local-llm.sh env)"; cargo test --release --test it real_llm:: -- --ignored`
//! (which sets `MONOLOGUE_LLM_URL` and the two below). Run without a server
//! they fail, saying so; they never pass without one.
//!
//! One kitchen and one sim task, generating and scoring: the transcripts are
//! valid, replay `identical` with recorded and live feedback, and a second run
//! is served from the response cache with no request. With
//! `MONOLOGUE_LLM_PYTHON` and `MONOLOGUE_LLM_MODEL` also set, SayCan scores
//! are checked against log-likelihoods computed with the llama_cpp Python API
//! directly (scripts/reference_scores.py).

use crate::common::{record, tmp};

use monologue::internals::compile::Compiler;
use monologue::internals::planner::{PlannerConfig, PlannerOptions};
use monologue::internals::record::EndReason;
use monologue::internals::replay::diff::diff;
use monologue::internals::replay::{EnvMode, replay};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The server decodes one request at a time and its logits depend slightly
/// on what it decoded before: the tests take turns.
static SERVER: std::sync::Mutex<()> = std::sync::Mutex::new(());

const NEEDS_SERVER: &str = "needs the local LLM server: eval \"$(scripts/local-llm.sh env)\" then cargo test --release --test it real_llm:: -- --ignored";

fn server() -> String {
    std::env::var("MONOLOGUE_LLM_URL")
        .ok()
        .filter(|u| !u.is_empty())
        .unwrap_or_else(|| panic!("MONOLOGUE_LLM_URL is not set: {NEEDS_SERVER}"))
}

fn planner(c: &mut Compiler, file: &str, url: &str, cache: &Path) -> PlannerConfig {
    let spec = c.load_planner(Path::new(file), None).unwrap();
    let options = PlannerOptions {
        base_url: Some(url.to_string()),
        cache_path: Some(cache.to_path_buf()),
        ..PlannerOptions::default()
    };
    PlannerConfig::new(spec, Some(PathBuf::from(file)), options)
}

const TASKS: [(&str, u64); 2] = [
    ("tests/fixtures/real_llm/kitchen_soda.yaml", 0),
    ("tests/fixtures/real_llm/sim_pick_place.yaml", 0),
];

#[test]
#[ignore = "needs the local LLM server: eval \"$(scripts/local-llm.sh env)\" then cargo test --release --test it real_llm:: -- --ignored"]
fn a_real_model_runs_replays_and_is_cached() {
    let url = server();
    let _turn = SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tmp("loop");
    let cache = dir.join("responses.sqlite");
    let mut c = Compiler::new();
    for (path, seed) in TASKS {
        let task = c.compile_task(Path::new(path)).unwrap();
        for file in [
            "specs/planners/smollm2_completions.yaml",
            "specs/planners/smollm2_saycan.yaml",
        ] {
            let cfg = planner(&mut c, file, &url, &cache);
            let what = format!("{path} with {file}");
            let first = record(&task, seed, &cfg, &dir.join("first.jsonl"));
            let o = first.outcome.as_ref().expect("finished");
            assert!(
                !matches!(o.reason, EndReason::PlannerError | EndReason::EnvError),
                "{what}: {o:?}"
            );
            assert!(o.planner_calls > 0 && o.cache_hits == 0, "{what}: {o:?}");
            let plans: Vec<_> = first
                .events
                .iter()
                .filter_map(|e| e.plan.as_ref())
                .collect();
            assert!(!plans.is_empty(), "{what}");
            for p in &plans {
                assert!(p.prompt_hash.starts_with("blake3:"), "{what}");
                if cfg.spec.scoring {
                    let table = p.scores.as_ref().and_then(|s| s.as_array()).unwrap();
                    assert!(table.len() > 10, "{what}: {} candidates", table.len());
                    assert!(table.iter().all(|r| r["logprob"].as_f64().unwrap() < 0.0));
                }
            }
            for mode in [EnvMode::Recorded, EnvMode::Live] {
                let r = replay(&task, &first, mode, "first.jsonl", true).unwrap();
                assert!(r.identical, "{what} {mode:?}:\n{}", r.text());
            }
            // The second run asks the cache, not the server.
            let again = record(&task, seed, &cfg, &dir.join("again.jsonl"));
            let o2 = again.outcome.as_ref().unwrap();
            assert_eq!(
                (o2.planner_calls, o2.cache_hits),
                (0, o.planner_calls),
                "{what}: {o2:?}"
            );
            assert!(
                diff(&first, &again).same,
                "{what}:\n{}",
                diff(&first, &again).text()
            );
        }
    }
}

#[test]
#[ignore = "needs the local LLM server: eval \"$(scripts/local-llm.sh env)\" then cargo test --release --test it real_llm:: -- --ignored"]
fn saycan_scores_match_the_models_own_log_likelihoods() {
    let url = server();
    let (Ok(python), Ok(model)) = (
        std::env::var("MONOLOGUE_LLM_PYTHON"),
        std::env::var("MONOLOGUE_LLM_MODEL"),
    ) else {
        eprintln!("skipped: MONOLOGUE_LLM_PYTHON and MONOLOGUE_LLM_MODEL are not set");
        return;
    };
    let _turn = SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tmp("scores");
    let mut c = Compiler::new();
    let cfg = planner(
        &mut c,
        "specs/planners/smollm2_saycan.yaml",
        &url,
        &dir.join("responses.sqlite"),
    );
    let mut cases = vec![];
    let mut ours = vec![];
    for (path, seed) in TASKS {
        let task = c.compile_task(Path::new(path)).unwrap();
        let t = record(&task, seed, &cfg, &dir.join("scored.jsonl"));
        // The first step's prompt, and the scores monologue gave its candidates.
        let prompt = monologue::internals::run::first_prompt(&task, seed).unwrap();
        let plan = t.events.iter().find_map(|e| e.plan.as_ref()).unwrap();
        assert_eq!(
            plan.prompt_hash,
            monologue::internals::record::prompt_hash(&prompt)
        );
        let table = plan.scores.as_ref().unwrap().as_array().unwrap();
        let mut rows: Vec<(String, f64)> = table
            .iter()
            .map(|r| {
                let option = r["option"].as_str().unwrap().to_string();
                (option, r["logprob"].as_f64().unwrap())
            })
            .collect();
        rows.sort_by(|a, b| b.1.total_cmp(&a.1));
        // The two best, one from the middle and the worst.
        let picked = [0, 1, rows.len() / 2, rows.len() - 1].map(|i| rows[i].clone());
        cases.push(serde_json::json!({
            "prompt": prompt,
            "options": picked.iter().map(|r| r.0.clone()).collect::<Vec<_>>(),
        }));
        ours.push(picked.map(|r| r.1));
    }
    let mut child = Command::new(&python)
        .args(["scripts/reference_scores.py", "--model", &model])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    serde_json::to_writer(
        child.stdin.take().unwrap(),
        &serde_json::json!({ "cases": cases }),
    )
    .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    let reference: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for (case, (mine, theirs)) in ours
        .iter()
        .zip(reference["scores"].as_array().unwrap())
        .enumerate()
    {
        let theirs: Vec<f64> = theirs
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        eprintln!("case {case}: monologue {mine:?}, llama_cpp {theirs:?}");
        // The server decodes the option after its cached prompt, the
        // reference decodes prompt and option in one batch; quantized kernels
        // round differently by batch shape (measured: up to 0.5 nats on a
        // 27-nat option), so values agree to a few percent...
        let tolerance = |b: f64| 0.05 * b.abs() + 0.05;
        for (a, b) in mine.iter().zip(&theirs) {
            assert!((a - b).abs() <= tolerance(*b), "case {case}: {a} vs {b}");
        }
        // ...and every pair of options further apart than that is ranked alike.
        for i in 0..theirs.len() {
            for j in 0..theirs.len() {
                if theirs[i] - theirs[j] > tolerance(theirs[i]) + tolerance(theirs[j]) {
                    assert!(mine[i] > mine[j], "case {case}: options {i} and {j}");
                }
            }
        }
    }
}

const NEEDS_GEMMA: &str = "needs both local LLM servers: eval \"$(scripts/local-llm.sh env)\"; scripts/local-llm.sh start --model gemma3; eval \"$(scripts/local-llm.sh env --model gemma3)\"";

/// Constrained planners write only lines the format parses: no `invalid`
/// event in any episode, with SmolLM2 and Gemma 3, a grammar and a JSON
/// Schema, on a kitchen and a sim task.
#[test]
#[ignore = "needs both local LLM servers: scripts/local-llm.sh start [--model gemma3], eval their env, cargo test --release --test it real_llm:: -- --ignored"]
fn constrained_lines_always_parse() {
    let smol = server();
    let gemma = std::env::var("MONOLOGUE_GEMMA_URL")
        .ok()
        .filter(|u| !u.is_empty())
        .unwrap_or_else(|| panic!("MONOLOGUE_GEMMA_URL is not set: {NEEDS_GEMMA}"));
    let _turn = SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tmp("constrained");
    let cache = dir.join("responses.sqlite");
    let mut c = Compiler::new();
    for (path, seed) in TASKS {
        let task = c.compile_task(Path::new(path)).unwrap();
        for (file, url) in [
            ("specs/planners/smollm2_grammar.yaml", &smol),
            ("specs/planners/gemma3_grammar.yaml", &gemma),
            ("specs/planners/gemma3_chat.yaml", &gemma),
        ] {
            let cfg = planner(&mut c, file, url, &cache);
            let t = record(&task, seed, &cfg, &dir.join("episode.jsonl"));
            let what = format!("{path} with {file}");
            let o = t.outcome.as_ref().expect("finished");
            assert!(
                !matches!(
                    o.reason,
                    EndReason::PlannerError | EndReason::EnvError | EndReason::Invalid
                ),
                "{what}: {o:?}"
            );
            let invalid = t.events.iter().filter(|e| e.kind == "invalid").count();
            assert_eq!(invalid, 0, "{what}: {invalid} invalid events");
            assert!(o.planner_calls > 0, "{what}: {o:?}");
        }
    }
}

/// Every shipped task's first-line grammar loads in llama.cpp's own GBNF
/// parser (`LlamaGrammar.from_string`, which refuses what the server would).
#[test]
#[ignore = "needs the local LLM server's Python: eval \"$(scripts/local-llm.sh env)\" then cargo test --release --test it real_llm:: -- --ignored"]
fn every_grammar_loads_in_llama_cpp() {
    let python = std::env::var("MONOLOGUE_LLM_PYTHON")
        .unwrap_or_else(|_| panic!("MONOLOGUE_LLM_PYTHON is not set: {NEEDS_SERVER}"));
    let mut grammars = vec![];
    for entry in walk("specs/tasks") {
        if entry.to_string_lossy().contains("textworld") {
            continue;
        }
        let task = Compiler::new().compile_task(&entry).unwrap();
        let line = monologue::first_line(&task, 0).unwrap();
        grammars.push(serde_json::json!({"path": entry, "gbnf": line.gbnf()}));
    }
    assert!(grammars.len() > 10);
    let script = r#"
import json, sys
from llama_cpp import LlamaGrammar
bad = []
for g in json.load(sys.stdin):
    try:
        LlamaGrammar.from_string(g["gbnf"], verbose=False)
    except Exception as e:
        bad.append(f"{g['path']}: {e}")
print("\n".join(bad))
sys.exit(1 if bad else 0)
"#;
    let mut child = Command::new(&python)
        .args(["-c", script])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    serde_json::to_writer(child.stdin.take().unwrap(), &grammars).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "grammars llama.cpp refuses:\n{}",
        String::from_utf8_lossy(&out.stdout)
    );
}

fn walk(dir: &str) -> Vec<PathBuf> {
    let mut out = vec![];
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(walk(p.to_str().unwrap()));
        } else if p.extension().is_some_and(|x| x == "yaml") {
            out.push(p);
        }
    }
    out.sort();
    out
}
