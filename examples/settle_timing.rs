//! Times the end of a pick-and-place: a block carried above a bowl is lowered
//! until contact (one shape cast), released, and the table settles. For
//! BENCHMARKS.md and benches/pybullet_compare.py.
//! `cargo run --release --example settle_timing [N]` prints medians in microseconds.

use monologue::internals::compile::Compiler;
use monologue::internals::env::physics::{MAX_SETTLE_STEPS, Table};
use monologue::internals::spec::types::ObjectKind;
use std::path::Path;

/// The block and bowl kinds of the shipped sim env (4 cm, 10 g; 12 x 5 cm, fixed).
fn sim_kinds() -> (ObjectKind, ObjectKind) {
    let env = Compiler::new()
        .compile_env(Path::new("specs/envs/tabletop_sim.yaml"), None, None)
        .unwrap();
    (
        env.vocab.kinds["block"].clone(),
        env.vocab.kinds["bowl"].clone(),
    )
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(200);
    let (block, bowl) = sim_kinds();
    let mut times = vec![];
    let mut settles = vec![];
    let mut steps = vec![];
    for k in 0..n {
        let mut t = Table::new();
        let w = t.add("bowl", &bowl, 0.1, -0.5, 0.0);
        let b = t.add("block", &block, -0.1, -0.5, 0.0);
        let _ = t.add("other", &block, -0.2, -0.35, 0.0);
        let _ = t.add("third", &block, 0.15, -0.3, 0.0);
        t.settle(MAX_SETTLE_STEPS);
        let p = t.position(w);
        let off = (k % 5) as f64 * 0.003;
        let start = std::time::Instant::now();
        t.release_over(b, p[0] + off, p[1]);
        let released = std::time::Instant::now();
        let s = t.settle(MAX_SETTLE_STEPS);
        times.push(start.elapsed().as_secs_f64() * 1e6);
        settles.push(released.elapsed().as_secs_f64() * 1e6);
        steps.push(s.steps);
    }
    times.sort_by(|a, b| a.total_cmp(b));
    settles.sort_by(|a, b| a.total_cmp(b));
    steps.sort();
    println!(
        "lowered-and-settled: median {:.0} us, p90 {:.0} us; release-to-settled: median {:.0} us, median {} steps at 240 Hz ({} runs)",
        times[n / 2],
        times[n * 9 / 10],
        settles[n / 2],
        steps[n / 2],
        n
    );
}
