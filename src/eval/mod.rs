//! Many episodes: every task x variant x seed of a suite on a pool of
//! threads, one transcript per episode, resumable, and summaries (markdown,
//! JSON, CSV) with Wilson 95% intervals. A run directory has an identity
//! (its manifest) and one writer at a time (its lock).

pub mod manifest;
pub mod merge;
pub mod shard;
mod summary;

pub use shard::Shard;
pub use summary::{Row, Summary, Tally, UnitName, row, summarize, summarize_named, wilson};

use crate::cancel::interrupted;
use crate::compile::{CompiledSuite, CompiledTask, Compiler};
use crate::error::{Error, Result};
use crate::planner::PlannerConfig;
use crate::record::{EndReason, FileRef, Outcome, Transcript, sha256_hex};
use crate::run::human::Scripted;
use crate::run::sink::Recorder;
use crate::spec::types::VariantSpec;
use manifest::{DirLock, Manifest, TaskRef};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Instant;

/// The most worker threads an eval runs (`--jobs`).
pub const MAX_JOBS: usize = 1024;

/// The most seeds a suite or `--episodes` may ask for per task and variant.
pub const MAX_SEEDS: u32 = 1_000_000;

/// A compiled task under one variant.
pub struct Unit {
    pub family: String,
    /// Variant name.
    pub variant: String,
    /// The variant's changes.
    pub spec: VariantSpec,
    /// The task with the variant applied.
    pub task: CompiledTask,
    /// The run's planner with the variant's `planner:` fields merged over
    /// it, if it sets any.
    pub planner: Option<PlannerConfig>,
}

impl Unit {
    /// The variant as transcript headers record it.
    pub fn variant_record(&self) -> serde_json::Value {
        variant_record(&self.variant, &self.spec, &self.task)
    }
}

/// A variant as transcript headers record it: name, feedback, disturbances,
/// and those of its other settings it makes: the prefix (`"none"`, or the
/// file's path and hash), the format file's path and hash, the env
/// overrides, env parameters and planner fields as written. Paths are as
/// the loader read them (a header makes them relative to its transcript,
/// a manifest to its run directory).
pub fn variant_record(name: &str, v: &VariantSpec, task: &CompiledTask) -> serde_json::Value {
    use serde_json::Value;
    let mut r = serde_json::json!({
        "name": name,
        "feedback": v.feedback.as_ref().map(|f| f.iter().map(|c| c.value.clone()).collect::<Vec<_>>()),
        "disturbances": v.disturbances,
    });
    let file = |p: &Path| {
        let sha = task
            .inputs
            .iter()
            .find(|(q, _)| q == p)
            .map(|(_, h)| h.clone())
            .unwrap_or_default();
        serde_json::json!({ "path": p.display().to_string(), "sha256": sha })
    };
    let Some(m) = r.as_object_mut() else {
        return r;
    };
    match (&v.prefix, &task.variant_files.prefix) {
        (Some(p), _) if p.value == crate::spec::types::NO_PREFIX => {
            m.insert("prefix".into(), Value::String(p.value.clone()));
        }
        (Some(_), Some(p)) => {
            m.insert("prefix".into(), file(p));
        }
        _ => {}
    }
    if let Some(p) = &task.variant_files.format {
        m.insert("format".into(), file(p));
    }
    let written = |key: &str| {
        v.node
            .as_ref()
            .and_then(|n| n.get(key))
            .and_then(|n| crate::spec::de::from_node::<Value>(n).ok())
    };
    if v.overrides.is_some()
        && let Some(o) = written("overrides")
    {
        m.insert("overrides".into(), o);
    }
    if let Some(p) = &v.env_params {
        m.insert("env_params".into(), Value::Object(p.clone()));
    }
    if let Some(p) = &v.planner {
        m.insert("planner".into(), Value::Object(p.clone()));
    }
    r
}

/// Options of an evaluation.
#[derive(Clone, Debug)]
pub struct EvalOptions {
    /// Output directory.
    pub out: PathBuf,
    /// Worker threads.
    pub jobs: usize,
    /// Seeds per task and variant (default: the suite's).
    pub episodes: Option<u32>,
    pub planner: PlannerConfig,
    /// Show a progress bar.
    pub progress: bool,
    /// Run again the episodes recorded with an error outcome (else kept).
    pub retry_errors: bool,
    /// Resume although inputs changed (recorded in the manifest).
    pub force_resume: bool,
    /// Run only this shard of the episodes (`--shard I/N`).
    pub shard: Option<Shard>,
}

/// What a run of a suite did.
#[derive(Clone, Debug, Default)]
pub struct Ran {
    /// Per unit, in unit order.
    pub tallies: Vec<Tally>,
    /// Episodes recorded before with an error outcome, kept as they were.
    pub errors_kept: usize,
    /// Episodes recorded before with an error outcome, run again.
    pub retried: usize,
}

impl Ran {
    /// Episodes that finished (recorded now or before).
    pub fn finished(&self) -> usize {
        self.tallies.iter().map(|t| t.episodes() as usize).sum()
    }
}

/// Compiles every task of a suite under every variant, each variant's
/// planner fields merged over the run's `planner`.
pub fn units(
    c: &mut Compiler,
    suite: &CompiledSuite,
    planner: &PlannerConfig,
) -> Result<Vec<Unit>> {
    let variants: Vec<(String, VariantSpec)> = if suite.spec.variants.is_empty() {
        vec![("default".into(), Default::default())]
    } else {
        suite
            .spec
            .variants
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect()
    };
    let mut planners = vec![];
    for (_, v) in &variants {
        let spec = c.variant_planner(&planner.spec, v)?;
        planners.push(spec.map(|spec| PlannerConfig {
            spec,
            ..planner.clone()
        }));
    }
    let mut out = vec![];
    for (family, path) in &suite.tasks {
        for ((vname, v), p) in variants.iter().zip(&planners) {
            let task = c.compile_task_with(path, None, v)?;
            out.push(Unit {
                family: family.clone(),
                variant: vname.clone(),
                spec: v.clone(),
                task,
                planner: p.clone(),
            });
        }
    }
    Ok(out)
}

/// The transcript path of an episode.
pub fn episode_path(out: &Path, unit: &Unit, seed: u64) -> PathBuf {
    out.join(&unit.variant)
        .join(&unit.task.name)
        .join(format!("seed-{seed:04}.jsonl"))
}

/// What an episode's transcript says about running it.
enum Found {
    /// Nothing whole of this task and seed: run it.
    Nothing,
    /// Recorded whole: kept.
    Whole(Outcome),
    /// Recorded with an error outcome, and errors are retried: run again.
    Error,
}

/// What is recorded at `path` for this task and seed: a whole episode
/// (an outcome that is not `interrupted`), or one to retry.
fn recorded(path: &Path, task: &CompiledTask, seed: u64, retry_errors: bool) -> Found {
    let Ok(t) = Transcript::read(path) else {
        return Found::Nothing;
    };
    let same_task = t
        .header
        .task
        .as_ref()
        .is_some_and(|f| f.sha256 == task.sha256);
    match t.outcome {
        Some(o) if same_task && t.header.seed == Some(seed) => {
            if o.reason == EndReason::Interrupted {
                Found::Nothing
            } else if retry_errors && o.reason.is_error() {
                Found::Error
            } else {
                Found::Whole(o)
            }
        }
        _ => Found::Nothing,
    }
}

/// Seeds per task and variant, checked.
fn seeds_of(suite_seeds: u32, opts: &EvalOptions) -> Result<u32> {
    let seeds = opts.episodes.unwrap_or(suite_seeds);
    if seeds == 0 || seeds > MAX_SEEDS {
        return Err(Error::input(format!(
            "{seeds} seeds per task and variant: use 1 to {MAX_SEEDS}"
        )));
    }
    Ok(seeds)
}

/// Runs every unit at seeds `0..seeds` (`opts.episodes` or `suite_seeds`),
/// skipping episodes recorded whole. Work is handed out by index, so a
/// million-episode suite allocates nothing per episode up front.
pub fn run(units: &[Unit], suite_seeds: u32, opts: &EvalOptions) -> Result<Ran> {
    let seeds = seeds_of(suite_seeds, opts)?;
    let all = units.len() as u64 * u64::from(seeds);
    // The j-th episode this eval runs is episode `nth(j)` of the whole run.
    let (total, nth): (u64, Box<dyn Fn(u64) -> u64 + Sync>) = match opts.shard {
        Some(s) => (s.count_in(0, all), Box::new(move |j| s.episode(j))),
        None => (all, Box::new(|j| j)),
    };
    let bar = progress_bar(opts.progress, total);
    let next = AtomicU64::new(0);
    let stop = AtomicBool::new(false);
    let tallies: Mutex<Vec<Tally>> = Mutex::new(vec![Tally::default(); units.len()]);
    let failure: Mutex<Option<Error>> = Mutex::new(None);
    let (errors_kept, retried) = (AtomicU64::new(0), AtomicU64::new(0));
    let record = opts.planner.record();
    // What each unit's transcripts record as its planner.
    let records: Vec<serde_json::Value> = units
        .iter()
        .map(|u| {
            u.planner
                .as_ref()
                .map_or_else(|| record.clone(), PlannerConfig::record)
        })
        .collect();
    let workers = opts
        .planner
        .workers(opts.jobs.min(MAX_JOBS))
        .min(total.max(1) as usize);
    let started_workers = AtomicU64::new(0);
    let spawn_error: Mutex<Option<std::io::Error>> = Mutex::new(None);
    let fail = |e: Error| {
        stop.store(true, Ordering::SeqCst);
        if let Ok(mut f) = failure.lock() {
            f.get_or_insert(e);
        }
    };
    std::thread::scope(|s| {
        for _ in 0..workers {
            // A thread the system will not give (a memory limit) leaves
            // the work to the workers that started.
            let spawned = std::thread::Builder::new().spawn_scoped(s, || {
                // A worker's process envs are closed when it is done.
                let _close = CloseIdle;
                let mut planner = match opts.planner.open() {
                    Ok(p) => p,
                    Err(e) => return fail(e),
                };
                // Variants with planner fields of their own: one planner
                // each, opened when first needed.
                let mut own: HashMap<&str, Box<dyn crate::planner::Planner>> = HashMap::new();
                loop {
                    if stop.load(Ordering::SeqCst) || interrupted() {
                        return;
                    }
                    let j = next.fetch_add(1, Ordering::SeqCst);
                    if j >= total {
                        return;
                    }
                    let k = nth(j);
                    let (i, seed) = ((k / u64::from(seeds)) as usize, k % u64::from(seeds));
                    let unit = &units[i];
                    let path = episode_path(&opts.out, unit, seed);
                    let result = match recorded(&path, &unit.task, seed, opts.retry_errors) {
                        Found::Whole(outcome) => {
                            if outcome.reason.is_error() {
                                errors_kept.fetch_add(1, Ordering::SeqCst);
                            }
                            Ok((outcome, false))
                        }
                        found => {
                            if matches!(found, Found::Error) {
                                retried.fetch_add(1, Ordering::SeqCst);
                            }
                            let p = match &unit.planner {
                                None => Ok((planner.as_mut(), &record)),
                                Some(config) => match own.entry(unit.variant.as_str()) {
                                    std::collections::hash_map::Entry::Occupied(e) => {
                                        Ok(e.into_mut())
                                    }
                                    std::collections::hash_map::Entry::Vacant(e) => {
                                        config.open().map(|p| e.insert(p))
                                    }
                                }
                                .map(|p| (p.as_mut(), &records[i])),
                            };
                            p.and_then(|(p, record)| {
                                run_one(unit, seed, &opts.out, &path, p, record)
                            })
                            .map(|o| (o, true))
                        }
                    };
                    match result {
                        Ok((outcome, ran)) => {
                            if let Ok(mut t) = tallies.lock() {
                                t[i].add(&outcome, ran);
                            }
                            bar.inc(1);
                        }
                        Err(e) => {
                            return fail(Error::run(format!(
                                "{}: {}",
                                path.display(),
                                e.message()
                            )));
                        }
                    }
                }
            });
            match spawned {
                Ok(_) => {
                    started_workers.fetch_add(1, Ordering::SeqCst);
                }
                Err(e) => {
                    if let Ok(mut slot) = spawn_error.lock() {
                        slot.get_or_insert(e);
                    }
                    break;
                }
            }
        }
    });
    bar.finish_and_clear();
    if let Some(e) = failure.into_inner().ok().flatten() {
        return Err(e);
    }
    if started_workers.into_inner() == 0 {
        let why = spawn_error
            .into_inner()
            .ok()
            .flatten()
            .map_or("no reason given".to_string(), |e| e.to_string());
        return Err(Error::run(format!(
            "could not start a worker thread ({why}); try fewer --jobs"
        )));
    }
    let tallies = tallies
        .into_inner()
        .map_err(|_| Error::run("a worker panicked"))?;
    Ok(Ran {
        tallies,
        errors_kept: errors_kept.into_inner() as usize,
        retried: retried.into_inner() as usize,
    })
}

/// Closes the worker thread's idle process envs when dropped.
struct CloseIdle;

impl Drop for CloseIdle {
    fn drop(&mut self) {
        crate::env::process::close_idle();
    }
}

/// One episode into its transcript file.
fn run_one(
    unit: &Unit,
    seed: u64,
    out: &Path,
    path: &Path,
    planner: &mut dyn crate::planner::Planner,
    record: &serde_json::Value,
) -> Result<Outcome> {
    if let Some(dir) = path.parent() {
        crate::output::create_dir_within(out, dir)?;
    }
    let mut rec = Recorder::create(path, false)?;
    let mut human = Scripted::new(&unit.task.human);
    let setup = crate::run::Setup {
        planner_record: record.clone(),
        variant: Some(unit.variant_record()),
        env: None,
    };
    crate::run::run_episode_with(&unit.task, seed, planner, &mut human, &mut rec, setup)
}

fn progress_bar(show: bool, total: u64) -> indicatif::ProgressBar {
    let bar = if show {
        indicatif::ProgressBar::new(total)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} episodes, {elapsed} elapsed, eta {eta} {msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

/// What a run directory of this suite, these units and this planner holds.
pub fn manifest_of(
    suite: &CompiledSuite,
    units: &[Unit],
    opts: &EvalOptions,
    seeds: u32,
) -> Result<Manifest> {
    let out = &opts.out;
    let tasks = suite
        .tasks
        .iter()
        .map(|(family, path)| {
            let f = manifest::file_ref(path, out)?;
            Ok(TaskRef {
                family: family.clone(),
                path: f.path,
                sha256: f.sha256,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let mut variants: Vec<serde_json::Value> = vec![];
    for u in units {
        let mut v = u.variant_record();
        crate::record::rebase_variant(&mut v, |p| crate::record::relative_path(Path::new(p), out));
        if !variants.contains(&v) {
            variants.push(v);
        }
    }
    let planner = opts.planner.record();
    let inputs = inputs_of(suite, units, opts)?
        .iter()
        .map(|(p, h)| FileRef {
            path: crate::record::relative_path(p, out),
            sha256: h.clone(),
        })
        .collect();
    Ok(Manifest {
        schema: manifest::MANIFEST_SCHEMA,
        monologue: env!("CARGO_PKG_VERSION").to_string(),
        suite_name: suite.spec.name.clone(),
        suite: manifest::file_ref(&suite.path, out)?,
        tasks,
        planner_sha256: manifest::planner_hash(&planner),
        planner,
        variants,
        seeds,
        inputs,
        forced: vec![],
        retries: vec![],
        shard: opts.shard.map(|s| manifest::ShardRecord {
            index: s.index,
            count: s.count,
            units: units
                .iter()
                .map(|u| UnitName {
                    family: u.family.clone(),
                    task: u.task.name.clone(),
                    variant: u.variant.clone(),
                })
                .collect(),
        }),
    })
}

/// Every file a run depends on, once, with its hash: the suite, the
/// planner file and the script it names, then each task's files.
pub fn inputs_of(
    suite: &CompiledSuite,
    units: &[Unit],
    opts: &EvalOptions,
) -> Result<Vec<(PathBuf, String)>> {
    let mut files: Vec<(PathBuf, String)> = vec![];
    let mut add = |p: PathBuf, h: String| {
        if !files.iter().any(|(q, _)| *q == p) {
            files.push((p, h));
        }
    };
    let mut own = vec![suite.path.clone()];
    if let Some(p) = &opts.planner.path {
        own.push(crate::spec::normalize(p));
        if let Some(f) = &opts.planner.spec.file {
            own.push(crate::planner::relative_to(Some(p), f));
        }
    }
    for p in own {
        let text = crate::source::read_text(&p, crate::source::MAX_TRANSCRIPT_BYTES)
            .map_err(|e| Error::read(&p, &e))?;
        add(p, sha256_hex(text.as_bytes()));
    }
    for u in units {
        for (p, h) in &u.task.inputs {
            add(p.clone(), h.clone());
        }
    }
    Ok(files)
}

/// Compiles, runs and summarizes a suite into `opts.out`: takes the
/// directory's lock, writes (or checks) its manifest, runs what is not
/// recorded whole, writes the summaries.
pub fn eval_suite(c: &mut Compiler, suite: &CompiledSuite, opts: &EvalOptions) -> Result<Summary> {
    let seeds = seeds_of(suite.spec.seeds, opts)?;
    let units = units(c, suite, &opts.planner)?;
    let _lock = DirLock::take(&opts.out)?;
    let mut manifest = manifest::claim(
        &opts.out,
        &manifest_of(suite, &units, opts, seeds)?,
        opts.force_resume,
    )?;
    manifest::store_inputs(&opts.out, &inputs_of(suite, &units, opts)?)?;
    let started = Instant::now();
    let ran = run(&units, suite.spec.seeds, opts)?;
    if opts.retry_errors {
        manifest::record_retry(&opts.out, &mut manifest, ran.retried)?;
    }
    let mut summary = summarize(
        &suite.spec.name,
        &units,
        &ran.tallies,
        seeds,
        opts,
        started.elapsed().as_secs_f64(),
        ran.errors_kept,
    );
    summary.forced = manifest
        .forced
        .iter()
        .flat_map(|f| f.changes.clone())
        .collect();
    summary.write(&opts.out)?;
    Ok(summary)
}
