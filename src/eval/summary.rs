//! Summaries of a run: per task and variant, and per family and variant,
//! the success rate with its Wilson 95% interval, end reasons, steps, planner
//! calls; as markdown, JSON and CSV.

use super::{EvalOptions, Shard, Unit};
use crate::error::{Error, Result};
use crate::record::{Outcome, OutcomeClass};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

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
    /// Episodes with an outcome: successes + failures + errors.
    pub episodes: u32,
    /// Episodes that ran and reached the goal.
    pub successes: u32,
    /// Episodes that ran and did not reach it.
    pub failures: u32,
    /// Episodes that ended in an error (planner, env or spec error, a
    /// planner that gave up, interrupted): in no rate.
    pub errors: u32,
    /// Success rate over the episodes that ran (successes + failures);
    /// none when none ran.
    pub rate: Option<f64>,
    /// Wilson 95% interval, low.
    pub ci_low: Option<f64>,
    /// Wilson 95% interval, high.
    pub ci_high: Option<f64>,
    /// Mean steps of the episodes that ran.
    pub mean_steps: f64,
    /// End reasons and their counts (every class).
    pub reasons: BTreeMap<String, u32>,
    /// The end reasons of the errors and their counts.
    pub error_reasons: BTreeMap<String, u32>,
    /// Episodes of the group with no outcome (never started, or killed).
    pub not_run: u32,
    pub planner_calls: u32,
    /// Planner calls served from the cache.
    pub cache_hits: u32,
    /// Summed episode wall time, seconds.
    pub wall_s: f64,
}

impl Row {
    /// Episodes that ran to an end of their own: what the rate is over.
    pub fn ran(&self) -> u32 {
        self.successes + self.failures
    }
}

/// What the finished episodes of a group came to.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    pub successes: u32,
    pub failures: u32,
    /// Episodes that ended in an error (interrupted ones too).
    pub errors: u32,
    /// Steps of the episodes that ran, summed.
    pub steps: u64,
    /// End reasons and their counts.
    pub reasons: BTreeMap<String, u32>,
    /// End reasons of the errors and their counts.
    pub error_reasons: BTreeMap<String, u32>,
    pub planner_calls: u32,
    pub cache_hits: u32,
    /// Episode wall time, summed, milliseconds.
    pub wall_ms: f64,
    /// Episodes run now (the rest were found recorded whole).
    pub ran: u32,
}

impl Tally {
    /// Counts one episode's outcome.
    pub fn add(&mut self, o: &Outcome, ran: bool) {
        self.ran += u32::from(ran);
        let reason = o.reason.name().to_string();
        match o.class() {
            OutcomeClass::Success => self.successes += 1,
            OutcomeClass::Failure => self.failures += 1,
            OutcomeClass::Error => {
                self.errors += 1;
                *self.error_reasons.entry(reason.clone()).or_insert(0) += 1;
            }
        }
        if o.class() != OutcomeClass::Error {
            self.steps += u64::from(o.steps);
        }
        *self.reasons.entry(reason).or_insert(0) += 1;
        self.planner_calls += o.planner_calls;
        self.cache_hits += o.cache_hits;
        self.wall_ms += o.wall_ms;
    }

    /// Episodes with an outcome.
    pub fn episodes(&self) -> u32 {
        self.successes + self.failures + self.errors
    }

    /// Adds another group's counts.
    pub fn merge(&mut self, t: &Tally) {
        self.successes += t.successes;
        self.failures += t.failures;
        self.errors += t.errors;
        self.steps += t.steps;
        for (k, v) in &t.reasons {
            *self.reasons.entry(k.clone()).or_insert(0) += v;
        }
        for (k, v) in &t.error_reasons {
            *self.error_reasons.entry(k.clone()).or_insert(0) += v;
        }
        self.planner_calls += t.planner_calls;
        self.cache_hits += t.cache_hits;
        self.wall_ms += t.wall_ms;
        self.ran += t.ran;
    }
}

/// A summary row of a group of episodes, of which `expected` were to run.
pub fn row(family: &str, task: &str, variant: &str, t: &Tally, expected: u64) -> Row {
    let (n, k) = (t.successes + t.failures, t.successes);
    let (lo, hi) = wilson(k, n);
    Row {
        family: family.into(),
        task: task.into(),
        variant: variant.into(),
        episodes: t.episodes(),
        successes: k,
        failures: t.failures,
        errors: t.errors,
        rate: (n > 0).then(|| k as f64 / n as f64),
        ci_low: (n > 0).then_some(lo),
        ci_high: (n > 0).then_some(hi),
        mean_steps: if n == 0 {
            0.0
        } else {
            t.steps as f64 / n as f64
        },
        reasons: t.reasons.clone(),
        error_reasons: t.error_reasons.clone(),
        not_run: expected
            .saturating_sub(u64::from(t.episodes()))
            .min(u64::from(u32::MAX)) as u32,
        planner_calls: t.planner_calls,
        cache_hits: t.cache_hits,
        wall_s: t.wall_ms / 1000.0,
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
    /// Episodes with no outcome (not started, or killed): in no count.
    pub not_run: usize,
    /// Episodes that ended in an error: in no rate.
    pub errors: usize,
    /// Error episodes found recorded and kept (not run again) by this run.
    pub errors_kept: usize,
    /// Input changes resumes went on with (`--force-resume`): the episodes
    /// of this run were not all made from the same files.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub forced: Vec<String>,
    /// The shard of the run these episodes are (`eval --shard`); a merged
    /// run has none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
    /// Variants, in suite order.
    pub variants: Vec<String>,
    /// Per task and variant.
    pub tasks: Vec<Row>,
    /// Per family and variant (and `total`).
    pub families: Vec<Row>,
}

/// A unit of a run by name: what a summary row is of.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitName {
    pub family: String,
    pub task: String,
    pub variant: String,
}

/// Builds the summary of a run from the tally of each unit (`tallies[i]`
/// for `units[i]`), `seeds` episodes each expected (of a shard, the
/// shard's share of them).
pub fn summarize(
    suite: &str,
    units: &[Unit],
    tallies: &[Tally],
    seeds: u32,
    opts: &EvalOptions,
    wall_s: f64,
    errors_kept: usize,
) -> Summary {
    let names: Vec<UnitName> = units
        .iter()
        .map(|u| UnitName {
            family: u.family.clone(),
            task: u.task.name.clone(),
            variant: u.variant.clone(),
        })
        .collect();
    let seeds = u64::from(seeds);
    let expected: Vec<u64> = (0..units.len() as u64)
        .map(|i| match opts.shard {
            Some(s) => s.count_in(i * seeds, (i + 1) * seeds),
            None => seeds,
        })
        .collect();
    let mut summary = summarize_named(
        suite,
        &names,
        &expected,
        tallies,
        opts.planner.record(),
        opts.planner.workers(opts.jobs),
        wall_s,
    );
    summary.errors_kept = errors_kept;
    summary.shard = opts.shard;
    summary
}

/// The summary of the units `names`, of which `expected[i]` episodes each
/// were to run and `tallies[i]` finished; `jobs` and `wall_s` as measured.
pub fn summarize_named(
    suite: &str,
    names: &[UnitName],
    expected: &[u64],
    tallies: &[Tally],
    planner: serde_json::Value,
    jobs: usize,
    wall_s: f64,
) -> Summary {
    let mut variants: Vec<String> = vec![];
    let mut families: Vec<String> = vec![];
    for u in names {
        if !variants.contains(&u.variant) {
            variants.push(u.variant.clone());
        }
        if !families.contains(&u.family) {
            families.push(u.family.clone());
        }
    }
    let empty = Tally::default();
    let tally = |i: usize| tallies.get(i).unwrap_or(&empty);
    let expect = |i: usize| expected.get(i).copied().unwrap_or(0);
    let tasks: Vec<Row> = names
        .iter()
        .enumerate()
        .map(|(i, u)| row(&u.family, &u.task, &u.variant, tally(i), expect(i)))
        .collect();
    let mut fam_rows = vec![];
    for f in families.iter().map(Some).chain(std::iter::once(None)) {
        for v in &variants {
            let mut t = Tally::default();
            let mut n = 0u64;
            for (i, u) in names.iter().enumerate() {
                if u.variant == *v && f.is_none_or(|f| u.family == *f) {
                    t.merge(tally(i));
                    n += expect(i);
                }
            }
            fam_rows.push(row(f.map(String::as_str).unwrap_or("total"), "*", v, &t, n));
        }
    }
    let ran = tallies.iter().map(|t| t.ran as usize).sum();
    let not_run = tasks.iter().map(|r| r.not_run as usize).sum();
    let errors = tasks.iter().map(|r| r.errors as usize).sum();
    Summary {
        suite: suite.into(),
        planner,
        jobs,
        wall_s,
        ran,
        not_run,
        errors,
        errors_kept: 0,
        forced: vec![],
        shard: None,
        variants,
        tasks,
        families: fam_rows,
    }
}

/// A rate cell: the rate and its interval over the episodes that ran, and
/// the errors beside it.
fn pct(r: &Row) -> String {
    let rate = match (r.rate, r.ci_low, r.ci_high) {
        (Some(p), Some(lo), Some(hi)) => {
            format!("{:.1}% [{:.0}-{:.0}]", p * 100.0, lo * 100.0, hi * 100.0)
        }
        _ => "-".to_string(),
    };
    match r.errors {
        0 => rate,
        1 => format!("{rate} (1 error)"),
        n => format!("{rate} ({n} errors)"),
    }
}

/// `planner_error 3, env_error 1`.
fn counts(m: &BTreeMap<String, u32>, sep: &str) -> String {
    m.iter()
        .map(|(k, v)| format!("{k}{sep}{v}"))
        .collect::<Vec<_>>()
        .join(if sep == "=" { ";" } else { ", " })
}

impl Summary {
    /// The summary as markdown.
    pub fn markdown(&self) -> String {
        let mut s = format!("# {}\n\n", self.suite);
        if let Some(sh) = self.shard {
            s.push_str(&format!(
                "Shard {sh} of the run (`eval --shard`): its share of the episodes only; `monologue merge` makes the whole run of all {} shards.\n\n",
                sh.count
            ));
        }
        let planner = self
            .planner
            .get("name")
            .and_then(|n| n.as_str())
            .unwrap_or("?");
        let n: u32 = self.tasks.iter().map(|r| r.episodes).sum();
        let (ok, failed): (u32, u32) = self
            .tasks
            .iter()
            .fold((0, 0), |(a, b), r| (a + r.successes, b + r.failures));
        s.push_str(&format!(
            "planner `{planner}`, {n} episodes ({} run now): {ok} successes, {failed} failures, {} errors; {} jobs, {:.1} s wall time\n\n",
            self.ran, self.errors, self.jobs, self.wall_s
        ));
        s.push_str("Rates are over the episodes that ran to an end (success or failure). Errors (a planner, env or spec error, a planner that gave up, an interrupt) are counted apart and in no rate.\n\n");
        if self.errors > 0 {
            let mut by = BTreeMap::new();
            for r in &self.tasks {
                for (k, v) in &r.error_reasons {
                    *by.entry(k.clone()).or_insert(0) += v;
                }
            }
            s.push_str(&format!(
                "**{} episodes ended in an error** ({}){}: run the same eval with `--retry-errors` to run them again.\n\n",
                self.errors,
                counts(&by, " "),
                if self.errors_kept > 0 {
                    format!(", {} of them recorded before and kept", self.errors_kept)
                } else {
                    String::new()
                }
            ));
        }
        if !self.forced.is_empty() {
            s.push_str(&format!(
                "**Resumed with changed inputs** (`--force-resume`): {}. Episodes recorded before and after the change are counted together.\n\n",
                self.forced.join("; ")
            ));
        }
        if self.not_run > 0 {
            s.push_str(&format!(
                "**{} episodes did not run** (not started, or killed): run the same eval again to resume.\n\n",
                self.not_run
            ));
        }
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
        s.push_str("\n## By task\n\n| family | task | variant | episodes | successes | failures | errors | success | 95% CI | mean steps | end reasons | planner calls | cache hits | wall s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for r in &self.tasks {
            let (rate, ci) = match (r.rate, r.ci_low, r.ci_high) {
                (Some(p), Some(lo), Some(hi)) => (
                    format!("{:.1}%", p * 100.0),
                    format!("{:.0}-{:.0}%", lo * 100.0, hi * 100.0),
                ),
                _ => ("-".to_string(), "-".to_string()),
            };
            s.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {} | {rate} | {ci} | {:.1} | {} | {} | {} | {:.2} |\n",
                r.family,
                r.task,
                r.variant,
                r.episodes,
                r.successes,
                r.failures,
                r.errors,
                r.mean_steps,
                counts(&r.reasons, " "),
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
            "family,task,variant,episodes,successes,failures,errors,rate,ci_low,ci_high,mean_steps,reasons,error_reasons,planner_calls,cache_hits,wall_s,not_run\n",
        );
        for r in self.tasks.iter().chain(&self.families) {
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{:.3},{},{},{},{},{:.3},{}\n",
                csv_field(&r.family),
                csv_field(&r.task),
                csv_field(&r.variant),
                r.episodes,
                r.successes,
                r.failures,
                r.errors,
                num4(r.rate),
                num4(r.ci_low),
                num4(r.ci_high),
                r.mean_steps,
                csv_field(&counts(&r.reasons, "=")),
                csv_field(&counts(&r.error_reasons, "=")),
                r.planner_calls,
                r.cache_hits,
                r.wall_s,
                r.not_run
            ));
        }
        s
    }

    /// Writes summary.md, summary.json and summary.csv into `dir`.
    pub fn write(&self, dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
        let w =
            |name: &str, body: String| crate::output::write_file(&dir.join(name), body.as_bytes());
        w("summary.md", self.markdown())?;
        w(
            "summary.json",
            serde_json::to_string_pretty(self).map_err(|e| Error::run(e.to_string()))? + "\n",
        )?;
        w("summary.csv", self.csv())
    }
}

/// A rate for CSV: four decimals, or empty when there is none.
fn num4(x: Option<f64>) -> String {
    x.map(|x| format!("{x:.4}")).unwrap_or_default()
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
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
