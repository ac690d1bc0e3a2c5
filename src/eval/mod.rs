//! Many episodes: every task x variant x seed of a suite on a pool of
//! threads, one transcript per episode, resumable, and summaries (markdown,
//! JSON, CSV) with Wilson 95% intervals.

use crate::compile::{CompiledSuite, CompiledTask, Compiler};
use crate::error::{Error, Result};
use crate::graph::EndReason;
use crate::planner::PlannerConfig;
use crate::record::{Outcome, Transcript};
use crate::run::human::Scripted;
use crate::run::sink::Recorder;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

/// One episode to run.
#[derive(Clone, Debug)]
pub struct Job {
    /// The task's family in the suite.
    pub family: String,
    /// Index into the compiled (task, variant) list.
    pub unit: usize,
    pub seed: u64,
    /// Its transcript.
    pub path: PathBuf,
}

/// A compiled task under one variant.
pub struct Unit {
    pub family: String,
    /// Variant name.
    pub variant: String,
    /// The variant's changes.
    pub spec: crate::spec::types::VariantSpec,
    /// The task with the variant applied.
    pub task: CompiledTask,
}

impl Unit {
    /// The variant as transcript headers record it.
    pub fn variant_record(&self) -> serde_json::Value {
        variant_record(&self.variant, &self.spec)
    }
}

/// A variant as transcript headers record it: name, feedback, disturbances.
pub fn variant_record(name: &str, v: &crate::spec::types::VariantSpec) -> serde_json::Value {
    serde_json::json!({
        "name": name,
        "feedback": v.feedback.as_ref().map(|f| f.iter().map(|c| c.value.clone()).collect::<Vec<_>>()),
        "disturbances": v.disturbances,
    })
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
}

/// The result of one episode.
#[derive(Clone, Debug)]
pub struct Done {
    /// Which unit.
    pub unit: usize,
    /// How it ended.
    pub outcome: Outcome,
    /// Run now (false: found recorded whole and skipped).
    pub ran: bool,
}

/// Compiles every task of a suite under every variant.
pub fn units(c: &mut Compiler, suite: &CompiledSuite) -> Result<Vec<Unit>> {
    let variants: Vec<(String, crate::spec::types::VariantSpec)> = if suite.spec.variants.is_empty()
    {
        vec![("default".into(), Default::default())]
    } else {
        suite
            .spec
            .variants
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect()
    };
    let mut out = vec![];
    for (family, path) in &suite.tasks {
        for (vname, v) in &variants {
            let task = c.compile_task_with(path, None, v)?;
            out.push(Unit {
                family: family.clone(),
                variant: vname.clone(),
                spec: v.clone(),
                task,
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

/// A transcript recorded whole (with an outcome that is not `interrupted`), if there is one.
fn recorded_whole(path: &Path, task: &CompiledTask, seed: u64) -> Option<Outcome> {
    let t = Transcript::read(path).ok()?;
    let same_task = t
        .header
        .task
        .as_ref()
        .is_some_and(|f| f.sha256 == task.sha256);
    let o = t.outcome?;
    (same_task && t.header.seed == Some(seed) && o.reason != EndReason::Interrupted).then_some(o)
}

/// Runs a suite; returns every episode's result.
pub fn run(units: &[Unit], seeds: u32, opts: &EvalOptions) -> Result<Vec<Done>> {
    let mut jobs = vec![];
    for (i, u) in units.iter().enumerate() {
        for seed in 0..opts.episodes.unwrap_or(seeds) as u64 {
            jobs.push(Job {
                family: u.family.clone(),
                unit: i,
                seed,
                path: episode_path(&opts.out, u, seed),
            });
        }
    }
    let bar = if opts.progress {
        indicatif::ProgressBar::new(jobs.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} episodes, {elapsed} elapsed, eta {eta} {msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let done: Mutex<Vec<Done>> = Mutex::new(vec![]);
    let failure: Mutex<Option<Error>> = Mutex::new(None);
    let record = opts.planner.record();
    let workers = opts.planner.workers(opts.jobs).min(jobs.len().max(1));
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| {
                let mut planner = match opts.planner.open() {
                    Ok(p) => p,
                    Err(e) => {
                        stop.store(true, Ordering::SeqCst);
                        failure.lock().map(|mut f| f.get_or_insert(e).kind()).ok();
                        return;
                    }
                };
                loop {
                    if stop.load(Ordering::SeqCst) || crate::cancel::interrupted() {
                        return;
                    }
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    let Some(job) = jobs.get(k) else { return };
                    let unit = &units[job.unit];
                    let result = match recorded_whole(&job.path, &unit.task, job.seed) {
                        Some(outcome) => Ok(Done {
                            unit: job.unit,
                            outcome,
                            ran: false,
                        }),
                        None => Recorder::create(&job.path, false).and_then(|mut rec| {
                            let mut human = Scripted::new(&unit.task.human);
                            let setup = crate::run::Setup {
                                planner_record: record.clone(),
                                variant: Some(unit.variant_record()),
                                env: None,
                            };
                            crate::run::run_episode_with(
                                &unit.task,
                                job.seed,
                                planner.as_mut(),
                                &mut human,
                                &mut rec,
                                setup,
                            )
                            .map(|outcome| Done {
                                unit: job.unit,
                                outcome,
                                ran: true,
                            })
                        }),
                    };
                    match result {
                        Ok(d) => {
                            if let Ok(mut v) = done.lock() {
                                v.push(d);
                            }
                            bar.inc(1);
                        }
                        Err(e) => {
                            stop.store(true, Ordering::SeqCst);
                            if let Ok(mut f) = failure.lock() {
                                f.get_or_insert(Error::run(format!("{}: {e}", job.path.display())));
                            }
                            return;
                        }
                    }
                }
            });
        }
    });
    bar.finish_and_clear();
    if let Some(e) = failure.into_inner().ok().flatten() {
        return Err(e);
    }
    let mut v = done
        .into_inner()
        .map_err(|_| Error::run("a worker panicked"))?;
    v.sort_by_key(|d| d.unit);
    Ok(v)
}

/// The Wilson score interval for k successes in n trials (95%).
pub fn wilson(k: u32, n: u32) -> (f64, f64) {
    if n == 0 {
        return (0.0, 0.0);
    }
    let z = 1.959_963_984_540_054_f64;
    let n = n as f64;
    let p = k as f64 / n;
    let denom = 1.0 + z * z / n;
    let centre = (p + z * z / (2.0 * n)) / denom;
    let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / denom;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// One row of a summary: a group of episodes.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub family: String,
    /// Task (`*` for a family total).
    pub task: String,
    pub variant: String,
    pub episodes: u32,
    /// Successful episodes.
    pub successes: u32,
    /// Success rate.
    pub rate: f64,
    /// Wilson 95% interval, low.
    pub ci_low: f64,
    /// Wilson 95% interval, high.
    pub ci_high: f64,
    pub mean_steps: f64,
    /// End reasons and their counts.
    pub reasons: BTreeMap<String, u32>,
    pub planner_calls: u32,
    /// Planner calls served from the cache.
    pub cache_hits: u32,
    /// Summed episode wall time, seconds.
    pub wall_s: f64,
}

fn row(family: &str, task: &str, variant: &str, outcomes: &[&Outcome]) -> Row {
    let n = outcomes.len() as u32;
    let k = outcomes.iter().filter(|o| o.success).count() as u32;
    let (lo, hi) = wilson(k, n);
    let mut reasons = BTreeMap::new();
    for o in outcomes {
        *reasons.entry(o.reason.name().to_string()).or_insert(0) += 1;
    }
    Row {
        family: family.into(),
        task: task.into(),
        variant: variant.into(),
        episodes: n,
        successes: k,
        rate: if n == 0 { 0.0 } else { k as f64 / n as f64 },
        ci_low: lo,
        ci_high: hi,
        mean_steps: if n == 0 {
            0.0
        } else {
            outcomes.iter().map(|o| o.steps as f64).sum::<f64>() / n as f64
        },
        reasons,
        planner_calls: outcomes.iter().map(|o| o.planner_calls).sum(),
        cache_hits: outcomes.iter().map(|o| o.cache_hits).sum(),
        wall_s: outcomes.iter().map(|o| o.wall_ms).sum::<f64>() / 1000.0,
    }
}

/// A suite's summary.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// Suite name.
    pub suite: String,
    /// Planner configuration.
    pub planner: serde_json::Value,
    /// Worker threads.
    pub jobs: usize,
    /// Wall time of the whole evaluation, seconds.
    pub wall_s: f64,
    /// Episodes run now (the rest were recorded already).
    pub ran: usize,
    /// Variants, in suite order.
    pub variants: Vec<String>,
    /// Per task and variant.
    pub tasks: Vec<Row>,
    /// Per family and variant (and `total`).
    pub families: Vec<Row>,
}

/// Builds the summary of a run.
pub fn summarize(
    suite: &str,
    units: &[Unit],
    done: &[Done],
    opts: &EvalOptions,
    wall_s: f64,
) -> Summary {
    let mut variants: Vec<String> = vec![];
    let mut families: Vec<String> = vec![];
    for u in units {
        if !variants.contains(&u.variant) {
            variants.push(u.variant.clone());
        }
        if !families.contains(&u.family) {
            families.push(u.family.clone());
        }
    }
    let mut tasks = vec![];
    for (i, u) in units.iter().enumerate() {
        let os: Vec<&Outcome> = done
            .iter()
            .filter(|d| d.unit == i)
            .map(|d| &d.outcome)
            .collect();
        tasks.push(row(&u.family, &u.task.name, &u.variant, &os));
    }
    let mut fam_rows = vec![];
    for f in families.iter().map(Some).chain(std::iter::once(None)) {
        for v in &variants {
            let os: Vec<&Outcome> = done
                .iter()
                .filter(|d| {
                    units[d.unit].variant == *v && f.is_none_or(|f| units[d.unit].family == *f)
                })
                .map(|d| &d.outcome)
                .collect();
            fam_rows.push(row(f.map(String::as_str).unwrap_or("total"), "*", v, &os));
        }
    }
    Summary {
        suite: suite.into(),
        planner: opts.planner.record(),
        jobs: opts.planner.workers(opts.jobs),
        wall_s,
        ran: done.iter().filter(|d| d.ran).count(),
        variants,
        tasks,
        families: fam_rows,
    }
}

fn pct(r: &Row) -> String {
    if r.episodes == 0 {
        return "-".into();
    }
    format!(
        "{:.1}% [{:.0}-{:.0}]",
        r.rate * 100.0,
        r.ci_low * 100.0,
        r.ci_high * 100.0
    )
}

impl Summary {
    /// The summary as markdown.
    pub fn markdown(&self) -> String {
        let mut s = format!("# {}\n\n", self.suite);
        let planner = self
            .planner
            .get("name")
            .and_then(|n| n.as_str())
            .unwrap_or("?");
        let n: u32 = self.tasks.iter().map(|r| r.episodes).sum();
        s.push_str(&format!(
            "planner `{planner}`, {n} episodes ({} run now), {} jobs, {:.1} s wall time\n\n",
            self.ran, self.jobs, self.wall_s
        ));
        s.push_str("## Success rate by family (Wilson 95% interval)\n\n| family |");
        for v in &self.variants {
            s.push_str(&format!(" {v} |"));
        }
        s.push_str("\n|---|");
        s.push_str(&"---|".repeat(self.variants.len()));
        s.push('\n');
        let mut fams: Vec<&str> = vec![];
        for r in &self.families {
            if !fams.contains(&r.family.as_str()) {
                fams.push(&r.family);
            }
        }
        for f in fams {
            s.push_str(&format!("| {f} |"));
            for v in &self.variants {
                let cell = self
                    .families
                    .iter()
                    .find(|r| r.family == f && &r.variant == v)
                    .map(pct)
                    .unwrap_or_default();
                s.push_str(&format!(" {cell} |"));
            }
            s.push('\n');
        }
        s.push_str("\n## By task\n\n| family | task | variant | episodes | success | 95% CI | mean steps | end reasons | planner calls | cache hits | wall s |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
        for r in &self.tasks {
            let reasons: Vec<String> = r.reasons.iter().map(|(k, v)| format!("{k} {v}")).collect();
            s.push_str(&format!(
                "| {} | {} | {} | {} | {:.1}% | {:.0}-{:.0}% | {:.1} | {} | {} | {} | {:.2} |\n",
                r.family,
                r.task,
                r.variant,
                r.episodes,
                r.rate * 100.0,
                r.ci_low * 100.0,
                r.ci_high * 100.0,
                r.mean_steps,
                reasons.join(", "),
                r.planner_calls,
                r.cache_hits,
                r.wall_s
            ));
        }
        s
    }

    /// The per-task rows as CSV.
    pub fn csv(&self) -> String {
        let mut s = String::from(
            "family,task,variant,episodes,successes,rate,ci_low,ci_high,mean_steps,reasons,planner_calls,cache_hits,wall_s\n",
        );
        for r in self.tasks.iter().chain(&self.families) {
            let reasons: Vec<String> = r.reasons.iter().map(|(k, v)| format!("{k}={v}")).collect();
            s.push_str(&format!(
                "{},{},{},{},{},{:.4},{:.4},{:.4},{:.3},{},{},{},{:.3}\n",
                csv_field(&r.family),
                csv_field(&r.task),
                csv_field(&r.variant),
                r.episodes,
                r.successes,
                r.rate,
                r.ci_low,
                r.ci_high,
                r.mean_steps,
                csv_field(&reasons.join(";")),
                r.planner_calls,
                r.cache_hits,
                r.wall_s
            ));
        }
        s
    }

    /// Writes summary.md, summary.json and summary.csv into `dir`.
    pub fn write(&self, dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
        let w = |name: &str, body: String| {
            let p = dir.join(name);
            std::fs::write(&p, body).map_err(|e| Error::io(p.display(), e))
        };
        w("summary.md", self.markdown())?;
        w(
            "summary.json",
            serde_json::to_string_pretty(self).map_err(|e| Error::run(e.to_string()))? + "\n",
        )?;
        w("summary.csv", self.csv())
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Compiles, runs and summarizes a suite; writes the summaries into the output directory.
pub fn eval_suite(c: &mut Compiler, suite: &CompiledSuite, opts: &EvalOptions) -> Result<Summary> {
    let units = units(c, suite)?;
    let started = Instant::now();
    let done = run(&units, suite.spec.seeds, opts)?;
    let summary = summarize(
        &suite.spec.name,
        &units,
        &done,
        opts,
        started.elapsed().as_secs_f64(),
    );
    summary.write(&opts.out)?;
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::wilson;

    #[test]
    fn wilson_matches_known_values() {
        let (lo, hi) = wilson(8, 10);
        assert!(
            (lo - 0.4902).abs() < 1e-3 && (hi - 0.9433).abs() < 1e-3,
            "{lo} {hi}"
        );
        assert_eq!(wilson(0, 0), (0.0, 0.0));
        let (lo, hi) = wilson(10, 10);
        assert!(lo > 0.69 && hi > 0.9999, "{lo} {hi}");
    }
}
