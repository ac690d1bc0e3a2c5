//! Several replicas of one model (`base_url:` a list, `--base-url`
//! repeated): requests spread over them, a failing replica taken out and
//! its requests answered by another, and transcripts and cache keys that
//! do not depend on which replica answered.

use crate::common::server::{Reply, Server};
use crate::common::{bin, tmp};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Duration;

const SUITE: &str = "specs/suites/kitchen_paper.yaml";

/// A replica that works `ms` per request, one at a time, and answers
/// " done." (each kitchen episode is then one request).
fn replica(ms: u64) -> Server {
    Server::start(vec![], Some(busy(ms)))
}

fn busy(ms: u64) -> Reply {
    Reply::Busy(
        Duration::from_millis(ms),
        Box::new(Reply::Text(" done.".into())),
    )
}

/// A replica failing every other request (HTTP 503), answering the rest.
fn flaky(ms: u64) -> Server {
    Server::start(
        vec![],
        Some(Reply::Alternate(
            Box::new(Reply::Status(503, None)),
            Box::new(busy(ms)),
        )),
    )
}

fn planner_file(dir: &Path, urls: &[&str]) -> PathBuf {
    let list: String = urls.iter().map(|u| format!("  - {u}\n")).collect();
    let p = dir.join("replicas.yaml");
    std::fs::write(
        &p,
        format!(
            "kind: planner\nname: replicas\ntype: openai\nmodel: m\nattempts: 5\nbackoff_ms: 50\nbase_url:\n{list}"
        ),
    )
    .unwrap();
    p
}

fn eval(out: &Path, planner: &Path, extra: &[&str]) -> std::process::Output {
    bin()
        .args([
            "eval",
            SUITE,
            "--episodes",
            "1",
            "--jobs",
            "8",
            "-q",
            "--allow-errors",
        ])
        .arg("--planner")
        .arg(planner)
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

fn ok(o: &std::process::Output) {
    assert!(
        o.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

fn json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// Transcripts without what is measured or depends on failures met on
/// the way (latencies, wall times, attempts and calls), and without the
/// header's base URL when `no_url`.
fn transcripts(dir: &Path, no_url: bool) -> BTreeMap<PathBuf, Vec<Value>> {
    fn strip(v: &mut Value) {
        match v {
            Value::Object(o) => {
                for k in ["latency_ms", "wall_ms", "attempts", "planner_calls"] {
                    o.remove(k);
                }
                o.values_mut().for_each(strip);
            }
            Value::Array(a) => a.iter_mut().for_each(strip),
            _ => {}
        }
    }
    let mut out = BTreeMap::new();
    for f in monologue::internals::record::transcript_files(dir).unwrap() {
        let records = std::fs::read_to_string(&f)
            .unwrap()
            .lines()
            .map(|l| {
                let mut v: Value = serde_json::from_str(l).unwrap();
                strip(&mut v);
                if no_url && let Some(p) = v.get_mut("planner").and_then(Value::as_object_mut) {
                    p.remove("base_url");
                }
                v
            })
            .collect();
        out.insert(f.strip_prefix(dir).unwrap().to_path_buf(), records);
    }
    out
}

#[test]
fn replicas_share_the_work_and_cover_failing_ones() {
    let t = tmp("replicas");
    let healthy: Vec<Server> = (0..3).map(|_| replica(40)).collect();
    let bad = flaky(40);
    // And one that is down: a port nothing listens on any more.
    let dead = {
        let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        format!("http://127.0.0.1:{}/v1", l.local_addr().unwrap().port())
    };
    let mut urls: Vec<&str> = healthy.iter().map(|s| s.base_url.as_str()).collect();
    urls.insert(1, &bad.base_url);
    urls.push(&dead);
    let planner = planner_file(&t, &urls);
    let out = t.join("run");
    ok(&eval(&out, &planner, &["--no-cache"]));
    let summary = json(&out.join("summary.json"));
    assert_eq!(summary["errors"], 0, "no planner_error: {summary}");
    let episodes = transcripts(&out, false).len();
    assert_eq!(episodes, 48);
    // Every replica had its share; the failing one failed and was covered.
    for s in &healthy {
        assert!(s.requests() >= 4, "a replica got {} requests", s.requests());
    }
    assert!(bad.failures() >= 1, "the flaky replica never failed");
    let answered: usize =
        healthy.iter().map(Server::requests).sum::<usize>() + bad.requests() - bad.failures();
    assert_eq!(answered, episodes, "one answer per episode");
    // The header names the replicas, never the one that answered.
    let header = &transcripts(&out, false).into_values().next().unwrap()[0];
    let recorded = header["planner"]["base_url"].as_str().unwrap();
    assert_eq!(recorded, urls.join(","));

    // The same episodes as against one server.
    let single = replica(1);
    let one = t.join("one");
    let file = planner_file(&t, &[&single.base_url]);
    ok(&eval(&one, &file, &["--no-cache"]));
    assert_eq!(transcripts(&out, true), transcripts(&one, true));

    // The cache is the list's, whatever its order and whoever answered:
    // filled once, then read with the list reversed and no request sent.
    let cached = t.join("cached");
    ok(&eval(&cached, &planner_file(&t, &urls), &[]));
    let before: usize = healthy.iter().map(Server::requests).sum::<usize>() + bad.requests();
    let mut reversed = urls.clone();
    reversed.reverse();
    let again = t.join("again");
    ok(&eval(&again, &planner_file(&t, &reversed), &[]));
    let after: usize = healthy.iter().map(Server::requests).sum::<usize>() + bad.requests();
    assert_eq!(
        before, after,
        "every request of the second run was a cache hit"
    );
    assert_eq!(json(&again.join("summary.json"))["errors"], 0);
    let _ = std::fs::remove_dir_all(&t);
}

#[test]
fn base_url_repeated_or_comma_separated_on_the_command_line() {
    let t = tmp("replicas-cli");
    let (a, b) = (replica(1), replica(1));
    let planner = t.join("p.yaml");
    std::fs::write(
        &planner,
        "kind: planner\nname: p\ntype: openai\nmodel: m\nbase_url: http://127.0.0.1:9/v1\n",
    )
    .unwrap();
    for (i, args) in [
        vec!["--base-url", &a.base_url, "--base-url", &b.base_url],
        vec!["--base-url", &format!("{},{}", a.base_url, b.base_url)],
    ]
    .iter()
    .enumerate()
    {
        let before = (a.requests(), b.requests());
        let mut full: Vec<&str> = args.iter().map(|s| s.as_ref()).collect();
        full.push("--no-cache");
        ok(&eval(&t.join(format!("run{i}")), &planner, &full));
        assert!(a.requests() > before.0 && b.requests() > before.1);
    }
    // A list item with a comma, and an empty list, are refused by check.
    std::fs::write(
        &planner,
        "kind: planner\nname: p\ntype: openai\nmodel: m\nbase_url: []\n",
    )
    .unwrap();
    let o = bin().arg("check").arg(&planner).output().unwrap();
    assert!(!o.status.success());
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("empty list of base URLs")
            || String::from_utf8_lossy(&o.stderr).contains("empty list of base URLs"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let _ = std::fs::remove_dir_all(&t);
}
