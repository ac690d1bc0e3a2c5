//! The oracle's planning per episode on goals with several targets: the
//! kitchen's three sodas into the trash (benches/tasks/) and the household's
//! twelve-step fetch behind a locked door (specs/tasks/household/). Before
//! criterion's own measurement it prints the median and 95th percentile of
//! whole oracle episodes over seeds 0..99 (criterion reports means), and
//! one oracle episode of the kitchen grown to 1,000, 2,000 and 6,000 objects
//! (generated into a temporary directory: the shipped kitchen plus `item N`
//! objects, three sodas to the trash among all the others) with its time and
//! the process's peak RSS so far.

use criterion::{Criterion, criterion_group, criterion_main};
use monologue::internals::compile::{CompiledTask, Compiler};
use monologue::internals::planner::PlannerConfig;
use monologue::internals::run::human::Scripted;
use monologue::internals::run::sink::Memory;
use std::path::Path;
use std::time::Instant;

const TASKS: [&str; 3] = [
    "benches/tasks/three_sodas_in_trash.yaml",
    "specs/tasks/household/fetch_the_apple.yaml",
    "specs/tasks/household/box_the_toys.yaml",
];

fn episode(task: &CompiledTask, seed: u64) -> u32 {
    let cfg = PlannerConfig::oracle();
    let mut planner = cfg.open().unwrap();
    let mut sink = Memory::default();
    let o = monologue::internals::run::run_episode(
        task,
        seed,
        planner.as_mut(),
        cfg.record(),
        &mut Scripted::new(&task.human),
        &mut sink,
    )
    .unwrap();
    assert!(o.success, "{} seed {seed}: {o:?}", task.name);
    o.steps
}

fn percentiles() {
    println!("oracle episodes, seeds 0..99: median, p95, max (ms); mean steps");
    for path in TASKS {
        let task = Compiler::new().compile_task(Path::new(path)).unwrap();
        let mut ms = vec![];
        let mut steps = 0;
        for seed in 0..100 {
            let t = Instant::now();
            steps += episode(&task, seed);
            ms.push(t.elapsed().as_secs_f64() * 1000.0);
        }
        ms.sort_by(f64::total_cmp);
        println!(
            "  {:<24} {:>7.2} {:>7.2} {:>7.2}   {:.1}",
            task.name,
            ms[49],
            ms[94],
            ms[99],
            steps as f64 / 100.0
        );
    }
}

/// The shipped kitchen with `n` more objects, and the three sodas' task
/// over all of them, written under `dir`; the task file.
fn big_kitchen(dir: &Path, n: usize) -> std::path::PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let env = std::fs::read_to_string(root.join("specs/envs/kitchen.yaml")).unwrap();
    let anchor = "    sponge: {categories: [cleaning]}\n";
    assert!(
        env.contains(anchor),
        "specs/envs/kitchen.yaml changed: update the bench"
    );
    let extra: String = (0..n)
        .map(|i| format!("    item {i}: {{categories: [thing]}}\n"))
        .collect();
    let env = env.replace(anchor, &format!("{anchor}{extra}"));
    let d = dir.join(format!("kitchen{n}"));
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("env.yaml"), env).unwrap();
    let format = root.join("specs/formats/kitchen.yaml");
    let task = format!(
        "kind: task\nname: three_sodas_{n}\nenv: env.yaml\nformat: {}\n\
         feedback: [success, scene]\noverrides:\n  policy:\n    failure_rate: {{}}\n    disturbances: []\n\
         scene:\n  draw:\n    sodas: \"sample(in_category('soda'), 3)\"\n\
         \x20   others: \"sample(objects - in_category('soda'), {n})\"\n\
         \x20 start:\n    - \"all o in sodas: at(o, 'table')\"\n\
         \x20   - \"all o in others: at(o, choice(['far counter', 'near counter']))\"\n\
         instruction: \"put all the sodas on the table in the trash\"\n\
         goal: \"all o in sodas: at(o, 'trash can')\"\nmax_steps: 30\n",
        format.display()
    );
    let path = d.join("task.yaml");
    std::fs::write(&path, task).unwrap();
    path
}

fn peak_rss_mb() -> f64 {
    // SAFETY: getrusage only writes the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) };
    u.ru_maxrss as f64 / 1024.0
}

fn scaling() {
    let dir = std::env::temp_dir().join(format!("monologue-planning-{}", std::process::id()));
    println!("oracle episode, three sodas to the trash in a kitchen of N more objects");
    for n in [1_000, 2_000, 6_000] {
        let path = big_kitchen(&dir, n);
        let task = Compiler::new().compile_task(&path).unwrap();
        let t = Instant::now();
        let steps = episode(&task, 0);
        println!(
            "  {n:>5} objects: {:>8.2} s, {steps} steps, peak RSS so far {:.0} MB",
            t.elapsed().as_secs_f64(),
            peak_rss_mb()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

fn bench(c: &mut Criterion) {
    percentiles();
    if std::env::var_os("MONOLOGUE_BENCH_NO_SCALING").is_none() {
        scaling();
    }
    for path in TASKS {
        let task = Compiler::new().compile_task(Path::new(path)).unwrap();
        let mut seed = 0;
        c.bench_function(
            &format!("oracle episode, {} (seeds cycle 0..19)", task.name),
            |b| {
                b.iter(|| {
                    seed = (seed + 1) % 20;
                    episode(&task, seed)
                })
            },
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
