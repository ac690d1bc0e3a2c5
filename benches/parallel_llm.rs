//! Parallel episodes overlap their waiting: an eval against a loopback
//! OpenAI-compatible server that answers after 200 ms, with --jobs 1 and
//! --jobs 16. Prints wall times; run with `cargo bench --bench parallel_llm`.

#[path = "../tests/common/server.rs"]
mod server;

use monologue::internals::compile::Compiler;
use monologue::internals::planner::{PlannerConfig, PlannerOptions};
use monologue::internals::spec::types::PlannerType;
use server::{Reply, Server};
use std::path::Path;
use std::time::{Duration, Instant};

fn main() {
    // Each episode: " done." at once, so one request per episode.
    let server = Server::start(
        vec![],
        Some(Reply::Stall(
            Duration::from_millis(200),
            Box::new(Reply::Text(" done.".into())),
        )),
    );
    let mut comp = Compiler::new();
    let suite = comp
        .compile_suite(Path::new("specs/suites/kitchen_paper.yaml"))
        .unwrap();
    let units = monologue::internals::eval::units(&mut comp, &suite).unwrap();
    let mut planner = PlannerConfig::oracle();
    planner.spec.name = "loopback-200ms".into();
    planner.spec.planner = PlannerType::Openai;
    planner.spec.base_url = Some(server.base_url.clone());
    planner.spec.model = Some("m".into());
    planner.options = PlannerOptions {
        no_cache: true,
        ..PlannerOptions::default()
    };
    let episodes = 1; // 48 units x 1 seed = 48 episodes, 48 requests
    for jobs in [1usize, 16] {
        let dir =
            std::env::temp_dir().join(format!("monologue-bench-llm-{}-{jobs}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let opts = monologue::internals::eval::EvalOptions {
            out: dir.clone(),
            jobs,
            episodes: Some(episodes),
            planner: planner.clone(),
            progress: false,
            retry_errors: false,
            force_resume: false,
            shard: None,
        };
        let before = server.requests();
        let t = Instant::now();
        let done = monologue::internals::eval::run(&units, suite.spec.seeds, &opts).unwrap();
        let wall = t.elapsed();
        println!(
            "parallel_llm: {} episodes, {} requests at 200 ms, --jobs {jobs:>2}: {:.2} s wall ({:.1} episodes/s)",
            done.finished(),
            server.requests() - before,
            wall.as_secs_f64(),
            done.finished() as f64 / wall.as_secs_f64()
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
