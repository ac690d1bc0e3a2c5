//! Parallel episodes overlap their waiting: an eval against a loopback
//! OpenAI-compatible server that answers after 200 ms, with --jobs 1 and
//! --jobs 16; then replicas: 1, 2 and 4 servers that each work 200 ms per
//! request one at a time (a server with room for one request), and 4 of
//! which one fails every other request. Prints wall times; run with
//! `cargo bench --bench parallel_llm`.

#[path = "../tests/it/common/server.rs"]
mod server;

use monologue::internals::compile::Compiler;
use monologue::internals::eval::Unit;
use monologue::internals::planner::{PlannerConfig, PlannerOptions};
use monologue::internals::spec::types::PlannerType;
use server::{Reply, Server};
use std::path::Path;
use std::time::{Duration, Instant};

fn done_after(ms: u64, one_at_a_time: bool) -> Reply {
    let text = Box::new(Reply::Text(" done.".into()));
    if one_at_a_time {
        Reply::Busy(Duration::from_millis(ms), text)
    } else {
        Reply::Stall(Duration::from_millis(ms), text)
    }
}

fn planner(urls: &[&str]) -> PlannerConfig {
    let mut planner = PlannerConfig::oracle();
    planner.spec.name = "loopback-200ms".into();
    planner.spec.planner = PlannerType::Openai;
    planner.spec.base_url = Some(urls.join(","));
    planner.spec.model = Some("m".into());
    planner.spec.backoff_ms = 50;
    planner.options = PlannerOptions {
        no_cache: true,
        ..PlannerOptions::default()
    };
    planner
}

/// Runs the units once each; (episodes, errors, wall seconds).
fn eval(units: &[Unit], seeds: u32, planner: &PlannerConfig, jobs: usize) -> (usize, u32, f64) {
    let dir =
        std::env::temp_dir().join(format!("monologue-bench-llm-{}-{jobs}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let opts = monologue::internals::eval::EvalOptions {
        out: dir.clone(),
        jobs,
        episodes: Some(1), // 48 units x 1 seed = 48 episodes, 48 requests
        planner: planner.clone(),
        progress: false,
        retry_errors: false,
        force_resume: false,
        shard: None,
    };
    let t = Instant::now();
    let done = monologue::internals::eval::run(units, seeds, &opts).unwrap();
    let wall = t.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&dir);
    let errors = done.tallies.iter().map(|t| t.errors).sum();
    (done.finished(), errors, wall)
}

fn main() {
    let mut comp = Compiler::new();
    let suite = comp
        .compile_suite(Path::new("specs/suites/kitchen_paper.yaml"))
        .unwrap();
    let units =
        monologue::internals::eval::units(&mut comp, &suite, &PlannerConfig::oracle()).unwrap();
    let seeds = suite.spec.seeds;

    // Each episode: " done." at once, so one request per episode.
    let server = Server::start(vec![], Some(done_after(200, false)));
    for jobs in [1usize, 16] {
        let before = server.requests();
        let (n, _, wall) = eval(&units, seeds, &planner(&[&server.base_url]), jobs);
        println!(
            "parallel_llm: {n} episodes, {} requests at 200 ms, --jobs {jobs:>2}: {wall:.2} s wall ({:.1} episodes/s)",
            server.requests() - before,
            n as f64 / wall
        );
    }

    // Replicas that serve one request at a time, with --jobs 16.
    let replicas: Vec<Server> = (0..4)
        .map(|_| Server::start(vec![], Some(done_after(200, true))))
        .collect();
    let flaky = Server::start(
        vec![],
        Some(Reply::Alternate(
            Box::new(Reply::Status(503, None)),
            Box::new(done_after(200, true)),
        )),
    );
    let urls: Vec<&str> = replicas.iter().map(|s| s.base_url.as_str()).collect();
    let mut single = None;
    for k in [1usize, 2, 4] {
        let (n, errors, wall) = eval(&units, seeds, &planner(&urls[..k]), 16);
        let base = *single.get_or_insert(wall);
        println!(
            "parallel_llm: {n} episodes, {k} replica(s) of 200 ms one at a time, --jobs 16: {wall:.2} s wall ({:.1} episodes/s, {:.2}x one replica, {errors} errors)",
            n as f64 / wall,
            base / wall
        );
    }
    let mixed = [urls[0], urls[1], urls[2], flaky.base_url.as_str()];
    let (n, errors, wall) = eval(&units, seeds, &planner(&mixed), 16);
    println!(
        "parallel_llm: {n} episodes, 4 replicas of 200 ms, one failing every other request ({} of its {} failed), --jobs 16: {wall:.2} s wall ({:.1} episodes/s, {:.2}x one replica, {errors} errors)",
        flaky.failures(),
        flaky.requests(),
        n as f64 / wall,
        single.unwrap_or(wall) / wall
    );
}
