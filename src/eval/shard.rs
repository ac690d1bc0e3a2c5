//! Shards of a run: the I-th of N disjoint slices of a suite's
//! task x variant x seed episodes, for job arrays (Slurm, Kubernetes
//! Indexed Jobs) that run one eval per machine and merge them after.
//!
//! Episodes are numbered in the order a single eval hands them out
//! (unit by unit, seed by seed: `k = unit * seeds + seed`), and episode
//! `k` belongs to shard `k mod N`. The assignment depends only on the
//! suite's units, the seeds and N, so every machine computes the same
//! slices; shards differ in size by at most one episode, and each gets
//! every task and variant in turn (no shard is all of the slow task).

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// The most shards a run may be cut into.
pub const MAX_SHARDS: u32 = 100_000;

/// One shard of a run: `index` of `count`, 0-based.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shard {
    pub index: u32,
    pub count: u32,
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl Shard {
    /// A shard, checked: `count` 1 to [`MAX_SHARDS`], `index` below it.
    pub fn new(index: u64, count: u64) -> Result<Shard> {
        if count == 0 || count > u64::from(MAX_SHARDS) {
            return Err(Error::input(format!(
                "{count} shards: use 1 to {MAX_SHARDS}"
            )));
        }
        if index >= count {
            return Err(Error::input(format!(
                "shard {index} of {count}: shards are numbered from 0, so use 0 to {}",
                count - 1
            )));
        }
        Ok(Shard {
            index: index as u32,
            count: count as u32,
        })
    }

    /// Whether episode `k` (in single-eval order) is this shard's.
    pub fn owns(&self, k: u64) -> bool {
        k % u64::from(self.count) == u64::from(self.index)
    }

    /// How many of the episodes `lo..hi` are this shard's.
    pub fn count_in(&self, lo: u64, hi: u64) -> u64 {
        let below = |x: u64| {
            let i = u64::from(self.index);
            if x <= i {
                0
            } else {
                (x - i - 1) / u64::from(self.count) + 1
            }
        };
        below(hi).saturating_sub(below(lo))
    }

    /// This shard's `j`-th episode (in single-eval order).
    pub fn episode(&self, j: u64) -> u64 {
        u64::from(self.index) + j * u64::from(self.count)
    }
}

/// `--shard`: `I/N` (0-based), `auto` (a Slurm array task:
/// `$SLURM_ARRAY_TASK_ID` less `$SLURM_ARRAY_TASK_MIN` of
/// `$SLURM_ARRAY_TASK_COUNT`), or `auto/N` (a Kubernetes Indexed Job:
/// `$JOB_COMPLETION_INDEX` of N, the Job's `completions`; else Slurm's
/// index, which must then be of N). `env` looks a variable up.
pub fn parse(arg: &str, env: &dyn Fn(&str) -> Option<String>) -> Result<Shard> {
    let arg = arg.trim();
    let number = |what: &str, s: &str| -> Result<u64> {
        s.trim().parse::<u64>().map_err(|_| {
            Error::input(format!(
                "--shard {arg}: {what} `{s}` is not a number (use I/N, auto or auto/N)"
            ))
        })
    };
    let var = |name: &str| -> Result<Option<u64>> {
        match env(name) {
            None => Ok(None),
            Some(v) if v.trim().is_empty() => Ok(None),
            Some(v) => v.trim().parse::<u64>().map(Some).map_err(|_| {
                Error::input(format!("--shard {arg}: ${name} is `{v}`, not a number"))
            }),
        }
    };
    let slurm = || -> Result<Option<(u64, u64)>> {
        let Some(id) = var("SLURM_ARRAY_TASK_ID")? else {
            return Ok(None);
        };
        let Some(count) = var("SLURM_ARRAY_TASK_COUNT")? else {
            return Err(Error::input(format!(
                "--shard {arg}: $SLURM_ARRAY_TASK_ID is set but $SLURM_ARRAY_TASK_COUNT is not"
            )));
        };
        let min = var("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
        let max = var("SLURM_ARRAY_TASK_MAX")?;
        let contiguous = id >= min && max.is_none_or(|m| m >= min && m - min + 1 == count);
        if !contiguous || id - min >= count {
            return Err(Error::input(format!(
                "--shard {arg}: the Slurm array is not contiguous (task {id} of {count}, \
                 ids {min} to {}); submit it as --array=0-{} (a step cuts the suite wrong)",
                max.map_or("?".to_string(), |m| m.to_string()),
                count.saturating_sub(1)
            )));
        }
        Ok(Some((id - min, count)))
    };
    if arg == "auto" {
        return match slurm()? {
            Some((i, n)) => Shard::new(i, n),
            None if env("JOB_COMPLETION_INDEX").is_some() => Err(Error::input(
                "--shard auto: $JOB_COMPLETION_INDEX is set (a Kubernetes Indexed Job) but it does \
                 not say how many shards there are; give the Job's completions: --shard auto/N",
            )),
            None => Err(Error::input(
                "--shard auto: neither $SLURM_ARRAY_TASK_ID (a Slurm array) nor \
                 $JOB_COMPLETION_INDEX (a Kubernetes Indexed Job, with --shard auto/N) is set; \
                 outside a job array give the shard as --shard I/N",
            )),
        };
    }
    if let Some(n) = arg.strip_prefix("auto/") {
        let n = number("the count", n)?;
        if let Some(i) = var("JOB_COMPLETION_INDEX")? {
            return Shard::new(i, n);
        }
        return match slurm()? {
            Some((i, m)) if m == n => Shard::new(i, n),
            Some((_, m)) => Err(Error::input(format!(
                "--shard {arg}: the Slurm array has {m} tasks, not {n}"
            ))),
            None => Err(Error::input(format!(
                "--shard {arg}: neither $JOB_COMPLETION_INDEX (a Kubernetes Indexed Job) nor \
                 $SLURM_ARRAY_TASK_ID (a Slurm array) is set; outside a job array give the \
                 shard as --shard I/{n}"
            ))),
        };
    }
    let Some((i, n)) = arg.split_once('/') else {
        return Err(Error::input(format!(
            "--shard {arg}: use I/N (shard I of N, from 0), auto (a Slurm array) or auto/N \
             (a Kubernetes Indexed Job of N completions)"
        )));
    };
    Shard::new(number("the index", i)?, number("the count", n)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env_of(vars: &[(&str, &str)]) -> impl Fn(&str) -> Option<String> {
        let vars: Vec<(String, String)> = vars
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        move |k| vars.iter().find(|(n, _)| n == k).map(|(_, v)| v.clone())
    }

    #[test]
    fn shards_partition_and_balance() {
        for n in 1..9u32 {
            for total in [0u64, 1, 7, 24, 100] {
                let mut seen = vec![0u32; total as usize];
                let mut sizes = vec![];
                for i in 0..n {
                    let s = Shard::new(u64::from(i), u64::from(n)).unwrap();
                    let size = s.count_in(0, total);
                    sizes.push(size);
                    for j in 0..size {
                        let k = s.episode(j);
                        assert!(k < total && s.owns(k));
                        seen[k as usize] += 1;
                    }
                    // Counting in pieces (unit by unit) adds up.
                    let pieces: u64 = (0..total).map(|k| s.count_in(k, k + 1)).sum();
                    assert_eq!(pieces, size);
                }
                assert!(seen.iter().all(|&c| c == 1), "n {n} total {total}");
                let (lo, hi) = (sizes.iter().min().unwrap(), sizes.iter().max().unwrap());
                assert!(hi - lo <= 1, "{sizes:?}");
            }
        }
    }

    #[test]
    fn parses_the_forms() {
        let none = env_of(&[]);
        assert_eq!(parse("1/4", &none).unwrap(), Shard { index: 1, count: 4 });
        for bad in ["4/4", "0/0", "x/4", "1", "auto", "auto/4", "-1/4"] {
            assert!(parse(bad, &none).is_err(), "{bad}");
        }
        let slurm = env_of(&[
            ("SLURM_ARRAY_TASK_ID", "7"),
            ("SLURM_ARRAY_TASK_MIN", "5"),
            ("SLURM_ARRAY_TASK_MAX", "8"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ]);
        assert_eq!(parse("auto", &slurm).unwrap(), Shard { index: 2, count: 4 });
        assert!(parse("auto/3", &slurm).is_err());
        let stepped = env_of(&[
            ("SLURM_ARRAY_TASK_ID", "4"),
            ("SLURM_ARRAY_TASK_MIN", "0"),
            ("SLURM_ARRAY_TASK_MAX", "6"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ]);
        assert!(parse("auto", &stepped).is_err());
        let k8s = env_of(&[("JOB_COMPLETION_INDEX", "3")]);
        assert_eq!(parse("auto/5", &k8s).unwrap(), Shard { index: 3, count: 5 });
        assert!(parse("auto/3", &k8s).is_err());
        assert!(parse("auto", &k8s).is_err());
    }
}
