//! `monologue merge`: the shards of one run (`eval --shard I/N`, one run
//! directory each) made into one run directory, as a single eval of the
//! whole suite would have written it: the transcripts (their file paths
//! made relative to where they now are), the inputs store, a manifest
//! without a shard, and the summaries counted from the transcripts.
//!
//! The shards must be of one run (the same suite, tasks, planner,
//! variants, seeds, inputs and number of shards), each given once, and
//! together complete: every shard there and every episode of each
//! recorded whole. Missing shards and episodes are named; episodes that
//! ended in an error refuse the merge unless errors are allowed (then
//! they are merged and counted as errors, as a single eval counts them).

use super::manifest::{self, Manifest};
use super::shard::Shard;
use super::{Summary, Tally, summarize_named};
use crate::error::{Error, Result};
use crate::record::{Record, Transcript, relative_path, sha256_hex};
use crate::source::{MAX_SPEC_BYTES, MAX_TRANSCRIPT_BYTES};
use crate::spec::inputs::{STORE, blob};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// Options of a merge.
#[derive(Clone, Debug)]
pub struct MergeOptions {
    /// The merged run directory.
    pub out: PathBuf,
    /// Merge episodes that ended in an error (counted as errors) instead
    /// of refusing.
    pub allow_errors: bool,
}

/// The most missing or errored episodes a message lists by name.
const LIST: usize = 10;

/// One shard directory, read.
struct ShardDir {
    dir: PathBuf,
    manifest: Manifest,
    shard: Shard,
    /// Its summary.json's measured wall time, if it has one.
    wall_s: f64,
    /// Its summary.json's worker threads, if it has one.
    jobs: usize,
}

/// Merges `shards` into `opts.out`; the merged run's summary.
pub fn merge(shards: &[PathBuf], opts: &MergeOptions) -> Result<Summary> {
    if shards.is_empty() {
        return Err(Error::input(
            "merge: name the shard directories (`eval --shard I/N --out DIR`, one each)",
        ));
    }
    let dirs = shards
        .iter()
        .map(|d| read_shard(d))
        .collect::<Result<Vec<_>>>()?;
    check_out(&opts.out, shards)?;
    let first = &dirs[0];
    let Some(rec) = first.manifest.shard.clone() else {
        return Err(Error::run("a shard without its record"));
    };
    for d in &dirs[1..] {
        same_run(first, d)?;
    }
    // Each shard once, all of them there.
    let count = first.shard.count;
    let mut by_index: Vec<Option<&ShardDir>> = vec![None; count as usize];
    for d in &dirs {
        let slot = &mut by_index[d.shard.index as usize];
        if let Some(other) = slot {
            return Err(Error::input(format!(
                "shard {} is given twice: {} and {}",
                d.shard,
                other.dir.display(),
                d.dir.display()
            )));
        }
        *slot = Some(d);
    }
    let seeds = u64::from(first.manifest.seeds);
    let units = &rec.units;
    for u in units {
        for name in [&u.task, &u.variant] {
            crate::output::check_segment(name).map_err(|why| {
                Error::input(format!(
                    "{}: the unit name `{name}` in its manifest {why}",
                    first.dir.display()
                ))
            })?;
        }
    }
    let all = units.len() as u64 * seeds;
    let absent: Vec<u32> = (0..count)
        .filter(|&i| by_index[i as usize].is_none())
        .collect();
    if !absent.is_empty() {
        let episodes: u64 = absent
            .iter()
            .map(|&i| Shard { index: i, count }.count_in(0, all))
            .sum();
        let list: Vec<String> = absent.iter().map(|i| format!("{i}/{count}")).collect();
        return Err(Error::input(format!(
            "the run has {count} shards and these are not given: {} ({episodes} episodes); \
             run `monologue eval` of the suite ({}) with --shard {} (one --out each) and merge them all",
            list.join(", "),
            first.manifest.suite_name,
            list.join(", --shard "),
        )));
    }
    let n_variants = first.manifest.variants.len().max(1);
    // Every episode of every shard, recorded whole; the strays named.
    let mut tallies = vec![Tally::default(); units.len()];
    let mut missing: Vec<String> = vec![];
    let mut errored: Vec<String> = vec![];
    let mut copies: Vec<(PathBuf, PathBuf)> = vec![];
    for d in &dirs {
        let mut own: BTreeSet<PathBuf> = BTreeSet::new();
        for j in 0..d.shard.count_in(0, all) {
            let k = d.shard.episode(j);
            let (i, seed) = ((k / seeds) as usize, k % seeds);
            let u = &units[i];
            let rel = Path::new(&u.variant)
                .join(&u.task)
                .join(format!("seed-{seed:04}.jsonl"));
            let path = d.dir.join(&rel);
            own.insert(crate::spec::normalize(&path));
            let task_sha = d
                .manifest
                .tasks
                .get(i / n_variants)
                .map(|t| t.sha256.as_str());
            let name = format!("{} (shard {})", path.display(), d.shard);
            let t = match Transcript::read(&path) {
                Ok(t) => t,
                Err(_) if !path.exists() => {
                    missing.push(format!("{name}: not run"));
                    continue;
                }
                Err(e) => {
                    missing.push(format!("{name}: unreadable ({})", e.message()));
                    continue;
                }
            };
            let theirs = t.header.task.as_ref().map(|f| f.sha256.as_str());
            if t.header.seed != Some(seed) || theirs != task_sha {
                missing.push(format!(
                    "{name}: another episode (seed or task file differ from the manifest's)"
                ));
                continue;
            }
            match t.outcome {
                None => missing.push(format!("{name}: did not finish")),
                Some(o) if o.reason == crate::record::EndReason::Interrupted => {
                    missing.push(format!("{name}: interrupted"))
                }
                Some(o) => {
                    if o.reason.is_error() {
                        errored.push(format!("{name}: {}", o.reason.name()));
                    }
                    tallies[i].add(&o, true);
                    copies.push((path, opts.out.join(&rel)));
                }
            }
        }
        for f in crate::record::transcript_files(&d.dir)? {
            if !own.contains(&crate::spec::normalize(&f)) {
                return Err(Error::input(format!(
                    "{} holds {}, which is not an episode of shard {}: the shards are not disjoint \
                     (or another run was written into it); merge only directories `eval --shard` wrote",
                    d.dir.display(),
                    f.display(),
                    d.shard
                )));
            }
        }
    }
    if !missing.is_empty() {
        return Err(Error::input(format!(
            "{} episodes of the run are not recorded whole: {}; run the same `eval --shard` \
             into those shard directories again to finish them, then merge",
            missing.len(),
            listed(&missing)
        )));
    }
    if !errored.is_empty() && !opts.allow_errors {
        return Err(Error::input(format!(
            "{} episodes ended in an error: {}; run their shards again with `eval --shard I/N \
             --retry-errors`, or merge them as errors with --allow-errors",
            errored.len(),
            listed(&errored)
        )));
    }
    // The merged manifest: the run's, whole, its paths seen from --out.
    let out = &opts.out;
    let _lock = manifest::DirLock::take(out)?;
    let mut merged = first.manifest.clone();
    merged.shard = None;
    let moved = |p: &str| relative_path(&crate::spec::normalize(&first.dir.join(p)), out);
    merged.suite.path = moved(&merged.suite.path);
    for t in &mut merged.tasks {
        t.path = moved(&t.path);
    }
    for f in &mut merged.inputs {
        f.path = moved(&f.path);
    }
    for v in &mut merged.variants {
        crate::record::rebase_variant(v, moved);
    }
    merged.forced = vec![];
    merged.retries = vec![];
    for d in &dirs {
        for f in &d.manifest.forced {
            if !merged.forced.contains(f) {
                merged.forced.push(f.clone());
            }
        }
        merged.retries.extend(d.manifest.retries.iter().cloned());
    }
    manifest::claim(out, &merged, false)?;
    store_inputs(out, &merged, &dirs)?;
    for (from, to) in &copies {
        copy_transcript(out, from, to)?;
    }
    let names = units.clone();
    let expected = vec![seeds; units.len()];
    let mut summary = summarize_named(
        &merged.suite_name,
        &names,
        &expected,
        &tallies,
        merged.planner.clone(),
        dirs.iter().map(|d| d.jobs).sum(),
        dirs.iter().map(|d| d.wall_s).fold(0.0, f64::max),
    );
    summary.forced = merged
        .forced
        .iter()
        .flat_map(|f| f.changes.clone())
        .collect();
    summary.write(out)?;
    Ok(summary)
}

fn listed(items: &[String]) -> String {
    let mut s = items
        .iter()
        .take(LIST)
        .cloned()
        .collect::<Vec<_>>()
        .join(", ");
    if items.len() > LIST {
        s.push_str(&format!(" and {} more", items.len() - LIST));
    }
    s
}

fn read_shard(dir: &Path) -> Result<ShardDir> {
    let Some(m) = manifest::read(dir)? else {
        return Err(Error::input(format!(
            "{} is not a run directory (no {}): give the --out of each `eval --shard`",
            dir.display(),
            manifest::MANIFEST
        )));
    };
    let Some(rec) = &m.shard else {
        return Err(Error::input(format!(
            "{} is a whole run, not a shard (its eval had no --shard): there is nothing to merge it with",
            dir.display()
        )));
    };
    let shard = Shard::new(u64::from(rec.index), u64::from(rec.count))?;
    let (mut wall_s, mut jobs) = (0.0, 1);
    let at = dir.join("summary.json");
    if let Ok(text) = crate::source::read_text(&at, MAX_TRANSCRIPT_BYTES)
        && let Ok(v) = serde_json::from_str::<serde_json::Value>(&text)
    {
        wall_s = v["wall_s"].as_f64().unwrap_or(0.0).max(0.0);
        jobs = v["jobs"].as_u64().unwrap_or(1).clamp(1, 1 << 20) as usize;
    }
    Ok(ShardDir {
        dir: dir.to_path_buf(),
        manifest: m,
        shard,
        wall_s,
        jobs,
    })
}

/// `b` is a shard of `a`'s run, or why not.
fn same_run(a: &ShardDir, b: &ShardDir) -> Result<()> {
    let (mut ma, mut mb) = (a.manifest.clone(), b.manifest.clone());
    let (ra, rb) = (ma.shard.take(), mb.shard.take());
    let not = |what: String| {
        Err(Error::input(format!(
            "{} and {} are not shards of one run: {what}",
            a.dir.display(),
            b.dir.display()
        )))
    };
    if let Some((field, x, y)) = ma.difference(&mb) {
        return not(format!("the {field} is {x} in the one, {y} in the other"));
    }
    if a.shard.count != b.shard.count {
        return not(format!(
            "the one is shard {}, the other {} (cut into other numbers of shards)",
            a.shard, b.shard
        ));
    }
    if ra.map(|r| r.units) != rb.map(|r| r.units) {
        return not("their units (tasks x variants by name) differ".to_string());
    }
    let changes = ma.input_changes(&mb);
    if !changes.is_empty() {
        let words: Vec<String> = changes
            .iter()
            .map(|(p, x, y)| match (x, y) {
                (Some(_), Some(_)) => format!("{p} differs"),
                (Some(_), None) => format!("{p} only in the one"),
                _ => format!("{p} only in the other"),
            })
            .collect();
        return not(format!(
            "they were run with other inputs ({})",
            words.join(", ")
        ));
    }
    Ok(())
}

/// `out` is not one of the shards, nor inside one, nor around one.
fn check_out(out: &Path, shards: &[PathBuf]) -> Result<()> {
    let abs = |p: &Path| crate::spec::normalize(&std::path::absolute(p).unwrap_or(p.into()));
    let o = abs(out);
    for s in shards {
        let s = abs(s);
        if o.starts_with(&s) || s.starts_with(&o) {
            return Err(Error::input(format!(
                "--out {} and the shard {} are one inside the other; merge into a directory of its own",
                out.display(),
                s.display()
            )));
        }
    }
    Ok(())
}

/// The run's inputs, copied from the shards' stores (each checked by its hash).
fn store_inputs(out: &Path, m: &Manifest, dirs: &[ShardDir]) -> Result<()> {
    let store = out.join(STORE);
    crate::output::create_dir_within(out, &store)?;
    for f in &m.inputs {
        let found = dirs.iter().find_map(|d| {
            let text =
                crate::source::read_text(&blob(&d.dir.join(STORE), &f.sha256), MAX_SPEC_BYTES)
                    .ok()?;
            (sha256_hex(text.as_bytes()) == f.sha256).then_some(text)
        });
        let Some(text) = found else {
            return Err(Error::input(format!(
                "no shard holds a copy of {} (sha256 {}) in its {STORE}/; run its eval again",
                f.path, f.sha256
            )));
        };
        crate::output::write_file(&blob(&store, &f.sha256), text.as_bytes())?;
    }
    Ok(())
}

/// Copies a transcript, its header's file paths made relative to its new
/// directory (what an eval writing there records); the rest byte for byte.
fn copy_transcript(out: &Path, from: &Path, to: &Path) -> Result<()> {
    let text =
        crate::source::read_text(from, MAX_TRANSCRIPT_BYTES).map_err(|e| Error::read(from, &e))?;
    let (first, rest) = text.split_at(text.find('\n').map_or(text.len(), |i| i + 1));
    let line = first.trim_end_matches('\n');
    let bad = |why: &str| Error::input(format!("{}: {why}", from.display()));
    let Ok(Record::Header(h)) = serde_json::from_str::<Record>(line) else {
        return Err(bad("its first line is not a transcript header"));
    };
    let (src, dst) = match (from.parent(), to.parent()) {
        (Some(s), Some(d)) => (s, d),
        _ => return Err(bad("has no directory")),
    };
    let mut want = h.clone();
    let mut line = line.to_string();
    for f in want.task.iter_mut().chain(want.inputs.iter_mut()) {
        let moved = relative_path(&crate::spec::normalize(&src.join(&f.path)), dst);
        if moved != f.path {
            let json = |s: &str| serde_json::to_string(s).unwrap_or_default();
            line = line.replace(
                &format!("\"path\":{}", json(&f.path)),
                &format!("\"path\":{}", json(&moved)),
            );
            f.path = moved;
        }
    }
    // A variant's files are among the inputs (the same path), so the
    // edit above moved them too.
    if let Some(v) = want.variant.as_mut() {
        crate::record::rebase_variant(v, |p| {
            relative_path(&crate::spec::normalize(&src.join(p)), dst)
        });
    }
    // The edit changed the paths and nothing else, or it is not made.
    match serde_json::from_str::<Record>(&line) {
        Ok(Record::Header(got)) if got == want => {}
        _ => {
            return Err(bad(
                "its header's paths could not be rewritten in place; merge into a directory \
                 beside the shards (the same depth from the specs)",
            ));
        }
    }
    crate::output::create_dir_within(out, dst)?;
    let mut body = line;
    if first.ends_with('\n') {
        body.push('\n');
    }
    body.push_str(rest);
    crate::output::write_file(to, body.as_bytes())
}
