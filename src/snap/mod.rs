//! Snapshot tests of a spec folder: for every task (and every task x
//! variant of every suite), the first prompt at each seed, the episode
//! graph, and the text of a whole episode at each seed with the oracle, one
//! insta-format `.snap` file per task and artefact. Comparing them with the
//! accepted ones shows every prompt a change to a pattern, a prefix, an
//! env's noise or a template touched; new and changed results go to
//! `.snap.new` beside the accepted ones until accepted or rejected.
//!
//! The project's own snapshots of the shipped specs are made and checked by
//! this module (tests/it/snapshots.rs calls [`run`]).

mod file;

pub use file::{Found, SnapFile};

use crate::compile::{CompiledTask, Compiler, spec_files};
use crate::error::{Error, Result};
use crate::planner::PlannerConfig;
use crate::record::relative_path;
use crate::run::human::Scripted;
use crate::run::sink::Memory;
use crate::spec::types::{Backend, SpecKind, VariantSpec};
use serde::Serialize;
use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;
use std::path::{Path, PathBuf};

/// What a snapshot is of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Artefact {
    /// The first prompt of each seed (what `render` prints).
    Prompt,
    /// The compiled episode graph (DOT).
    Graph,
    /// The whole episode of each seed with the oracle.
    Episode,
}

impl Artefact {
    const ALL: [Artefact; 3] = [Artefact::Prompt, Artefact::Graph, Artefact::Episode];

    pub fn name(self) -> &'static str {
        match self {
            Artefact::Prompt => "prompt",
            Artefact::Graph => "graph",
            Artefact::Episode => "episode",
        }
    }
}

/// A task as snap sees it: a task file, maybe under a suite's variant.
#[derive(Clone, Debug)]
struct Target {
    /// File-name stem of its snapshots (`tasks__kitchen__pick_up_soda`, with
    /// `~suite.variant` for a variant).
    key: String,
    /// In words, for reports (`pick_up_soda`, `pick_up_soda under kitchen_paper/saycan`).
    label: String,
    path: PathBuf,
    variant: VariantSpec,
    /// The spec file it comes from: the task's, or the suite's.
    origin: PathBuf,
    /// For a suite's variant: the variant's name.
    under: Option<String>,
}

/// One snapshot made now.
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// Its file name, without `.snap`.
    pub name: String,
    /// The task (and variant) in words.
    pub task: String,
    pub artefact: Artefact,
    pub file: SnapFile,
}

/// How snap treats differences.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Compare only; write nothing.
    Check,
    /// Write new and changed results as `.snap.new` (the default outside CI).
    Pending,
    /// Accept every new and changed result (and pending `.snap.new`).
    Accept,
    /// Write `.snap.new`, then ask, one by one.
    Review,
}

/// Options of a snap run.
#[derive(Clone, Debug)]
pub struct SnapOptions {
    pub seeds: Range<u64>,
    /// Where the snapshots are (default: `snapshots/` beside the specs).
    pub dir: Option<PathBuf>,
    pub mode: Mode,
    /// Remove snapshots of tasks that no longer exist.
    pub prune: bool,
}

/// A snapshot that differs from the accepted one.
#[derive(Clone, Debug, Serialize)]
pub struct Difference {
    /// The snapshot file.
    pub path: String,
    pub task: String,
    pub artefact: Artefact,
    /// The seeds whose section differs (all, for a new snapshot).
    pub seeds: Vec<u64>,
    /// True if there was no accepted snapshot.
    pub new: bool,
    /// A unified diff, accepted (-) against now (+).
    pub diff: String,
}

/// What a snap run found.
#[derive(Clone, Debug, Default, Serialize)]
pub struct SnapReport {
    /// Where the snapshots are.
    pub dir: String,
    /// Snapshots that match.
    pub same: usize,
    /// Their files.
    #[serde(skip)]
    pub same_files: Vec<String>,
    /// New or changed, not accepted.
    pub different: Vec<Difference>,
    /// Snapshot files of tasks that no longer exist (removed with `--prune`).
    pub orphaned: Vec<String>,
    /// Files that could not be read or specs that do not compile, and why.
    pub problems: Vec<(String, String)>,
    /// Snapshots accepted now.
    pub accepted: usize,
    /// Snapshot files removed now.
    pub pruned: usize,
    /// Broken snapshot files (empty, cut off, unreadable as snapshots)
    /// written again now (counted in `accepted` too).
    pub repaired: usize,
}

impl SnapReport {
    /// Everything matched, nothing is orphaned, nothing failed.
    pub fn clean(&self) -> bool {
        self.different.is_empty() && self.orphaned.is_empty() && self.problems.is_empty()
    }

    /// The report as text: a section per difference with its diff.
    pub fn text(&self) -> String {
        let mut s = String::new();
        for d in &self.different {
            let seeds = if d.seeds.is_empty() {
                String::new()
            } else {
                let list: Vec<String> = d.seeds.iter().map(|x| x.to_string()).collect();
                format!(
                    ", seed{} {}",
                    if list.len() == 1 { "" } else { "s" },
                    list.join(", ")
                )
            };
            s.push_str(&format!(
                "{} {}: {}{seeds} ({})\n",
                if d.new { "new" } else { "changed" },
                d.task,
                d.artefact.name(),
                d.path
            ));
            s.push_str(&d.diff);
            if !d.diff.ends_with('\n') {
                s.push('\n');
            }
        }
        for o in &self.orphaned {
            s.push_str(&format!(
                "orphaned: {o} (its task no longer exists; --prune removes it)\n"
            ));
        }
        for (p, why) in &self.problems {
            // Messages about a file often start with its path already.
            let why = why.strip_prefix(&format!("{p}: ")).unwrap_or(why);
            s.push_str(&format!("error: {p}: {why}\n"));
        }
        let changed = self.different.iter().filter(|d| !d.new).count();
        s.push_str(&format!(
            "{} snapshots: {} same, {} changed, {} new, {} orphaned",
            self.same + self.different.len() + self.accepted,
            self.same,
            changed,
            self.different.len() - changed,
            self.orphaned.len()
        ));
        if self.accepted > 0 {
            s.push_str(&format!(", {} accepted", self.accepted));
        }
        if self.repaired > 0 {
            s.push_str(&format!(" ({} of them broken before)", self.repaired));
        }
        if self.pruned > 0 {
            s.push_str(&format!(", {} pruned", self.pruned));
        }
        if !self.problems.is_empty() {
            s.push_str(&format!(", {} errors", self.problems.len()));
        }
        s.push_str(&format!(" ({})\n", self.dir));
        s
    }
}

/// The default snapshot directory: `snapshots/` beside the `specs/` folder
/// the paths are in (or beside the first path).
pub fn default_dir(paths: &[PathBuf]) -> PathBuf {
    let first = paths
        .first()
        .cloned()
        .unwrap_or_else(|| PathBuf::from("specs"));
    let root = specs_root(&first);
    let dir = root
        .parent()
        .map(|p| p.join("snapshots"))
        .unwrap_or_else(|| PathBuf::from("snapshots"));
    match std::env::current_dir() {
        Ok(cwd) => dir.strip_prefix(&cwd).map(Path::to_path_buf).unwrap_or(dir),
        Err(_) => dir,
    }
}

fn absolute(p: &Path) -> PathBuf {
    crate::spec::normalize(&std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()))
}

/// The `specs` folder a path is in, or the path's own folder.
fn specs_root(p: &Path) -> PathBuf {
    let p = absolute(p);
    p.ancestors()
        .find(|a| a.file_name().is_some_and(|n| n == "specs"))
        .map(Path::to_path_buf)
        .unwrap_or_else(|| {
            if p.is_dir() {
                p.clone()
            } else {
                p.parent().map(Path::to_path_buf).unwrap_or_default()
            }
        })
}

/// Finds the tasks under `paths`: every task file, and every task of every
/// suite under each of the suite's variants.
fn targets(
    c: &mut Compiler,
    paths: &[PathBuf],
    problems: &mut Vec<(String, String)>,
) -> Result<Vec<Target>> {
    let root = specs_root(
        paths
            .first()
            .map(PathBuf::as_path)
            .unwrap_or(Path::new("specs")),
    );
    let key_of = |p: &Path| snapshot_key(&root, p);
    let mut out = vec![];
    for f in spec_files(paths)? {
        let kind = c
            .loader
            .node(&f, None)
            .and_then(|(id, node)| c.loader.kind_of(id, &node));
        match kind {
            Ok(SpecKind::Task) => {
                let name = f
                    .file_stem()
                    .map(|s| s.to_string_lossy().to_string())
                    .unwrap_or_default();
                out.push(Target {
                    key: key_of(&f),
                    label: name,
                    path: f.clone(),
                    variant: VariantSpec::default(),
                    origin: f,
                    under: None,
                });
            }
            Ok(SpecKind::Suite) => match c.compile_suite(&f) {
                Ok(s) => {
                    for (_, task) in &s.tasks {
                        for (vname, v) in &s.spec.variants {
                            let name = task
                                .file_stem()
                                .map(|s| s.to_string_lossy().to_string())
                                .unwrap_or_default();
                            out.push(Target {
                                key: format!("{}~{}.{vname}", key_of(task), s.spec.name),
                                label: format!("{name} under {}/{vname}", s.spec.name),
                                path: task.clone(),
                                variant: v.clone(),
                                origin: f.clone(),
                                under: Some(vname.clone()),
                            });
                        }
                    }
                }
                Err(e) => problems.push((f.display().to_string(), first_line(&e))),
            },
            Ok(_) => {}
            Err(e) => problems.push((f.display().to_string(), first_line(&e))),
        }
    }
    Ok(out)
}

fn first_line(e: &Error) -> String {
    e.to_string()
        .trim_start_matches("error: ")
        .lines()
        .next()
        .unwrap_or("")
        .to_string()
}

/// The snapshots of one task now.
fn snapshots_of(
    c: &mut Compiler,
    t: &Target,
    seeds: &Range<u64>,
    base: &Path,
) -> Result<Vec<Snapshot>> {
    let task = c.compile_task_with(&t.path, None, &t.variant)?;
    let input = relative_path(&t.origin, base);
    let of = match &t.under {
        Some(v) => format!(" of {} under variant {v}", relative_path(&t.path, base)),
        None => String::new(),
    };
    let shown = |r: &Range<u64>| format!("seeds {}..{}", r.start, r.end.saturating_sub(1));
    let mut out = vec![];
    for artefact in Artefact::ALL {
        let (expression, content) = match artefact {
            Artefact::Prompt => {
                let mut s = String::new();
                for seed in seeds.clone() {
                    s.push_str(&section(seed, &crate::run::first_prompt(&task, seed)?));
                }
                (format!("first prompt{of}, {}", shown(seeds)), s)
            }
            Artefact::Graph => (format!("episode graph{of}"), task.graph.to_dot(&task.name)),
            Artefact::Episode => {
                // A process env's program may not answer the same way
                // twice: its episodes are made twice, and must agree.
                let twice = task.env.spec.backend == Backend::Process;
                let mut s = String::new();
                for seed in seeds.clone() {
                    let text = episode_text(&task, seed)?;
                    if twice {
                        let again = episode_text(&task, seed)?;
                        if let Some(why) = first_difference(&text, &again) {
                            return Err(Error::run(format!(
                                "not reproducible: its process env gave another oracle episode at seed {seed} when run again ({why}); \
                                 a process env must answer the same seed and the same actions the same way (docs/process-env.md), \
                                 so no snapshot of it is written"
                            )));
                        }
                    }
                    s.push_str(&section(seed, &text));
                }
                (format!("episode with the oracle{of}, {}", shown(seeds)), s)
            }
        };
        out.push(Snapshot {
            name: format!("{}@{}", t.key, artefact.name()),
            task: t.label.clone(),
            artefact,
            file: SnapFile {
                expression,
                input_file: input.clone(),
                content,
            },
        });
    }
    Ok(out)
}

/// Where two texts first differ, in words: the line and both versions.
fn first_difference(a: &str, b: &str) -> Option<String> {
    if a == b {
        return None;
    }
    let short = |l: Option<&str>| match l {
        None => "(no line)".to_string(),
        Some(l) if l.chars().count() > 120 => {
            format!("{:?}...", l.chars().take(120).collect::<String>())
        }
        Some(l) => format!("{l:?}"),
    };
    let (mut la, mut lb) = (a.lines(), b.lines());
    let mut n = 0;
    loop {
        n += 1;
        let (x, y) = (la.next(), lb.next());
        if x != y || (x.is_none() && y.is_none()) {
            return Some(format!("line {n} was {}, then {}", short(x), short(y)));
        }
    }
}

/// The marker line that opens a seed's part of a snapshot.
fn section(seed: u64, text: &str) -> String {
    let mut s = format!("=== seed {seed} ===\n{text}");
    if !s.ends_with('\n') {
        s.push('\n');
    }
    s
}

/// An episode's text with the oracle, and how it ended.
fn episode_text(task: &CompiledTask, seed: u64) -> Result<String> {
    let cfg = PlannerConfig::oracle();
    let mut planner = cfg.open()?;
    let mut sink = Memory::default();
    let mut human = Scripted::new(&task.human);
    let o = crate::run::run_episode(
        task,
        seed,
        planner.as_mut(),
        cfg.record(),
        &mut human,
        &mut sink,
    )?;
    Ok(format!(
        "{}\n(end: {} after {} steps, {})\n",
        sink.text,
        if o.success { "success" } else { "failure" },
        o.steps,
        o.reason.name()
    ))
}

/// The seeds whose sections differ between two contents.
fn seeds_differing(a: &str, b: &str) -> Vec<u64> {
    let parts = |s: &str| -> Vec<(u64, String)> {
        let mut out: Vec<(u64, String)> = vec![];
        for line in s.split_inclusive('\n') {
            if let Some(n) = line
                .strip_prefix("=== seed ")
                .and_then(|r| r.trim_end().strip_suffix(" ==="))
                .and_then(|n| n.parse().ok())
            {
                out.push((n, String::new()));
            } else if let Some(last) = out.last_mut() {
                last.1.push_str(line);
            }
        }
        out
    };
    let (pa, pb) = (parts(a), parts(b));
    let seeds: BTreeSet<u64> = pa.iter().chain(&pb).map(|(s, _)| *s).collect();
    seeds
        .into_iter()
        .filter(|s| {
            pa.iter().find(|(x, _)| x == s).map(|p| &p.1)
                != pb.iter().find(|(x, _)| x == s).map(|p| &p.1)
        })
        .collect()
}

fn unified(a: &str, b: &str) -> String {
    similar::TextDiff::from_lines(a, b)
        .unified_diff()
        .context_radius(3)
        .header("accepted", "now")
        .to_string()
}

/// The file-name stem of a task's snapshots: its path under the specs
/// root, `/` as `__`, without the extension.
fn snapshot_key(root: &Path, p: &Path) -> String {
    let abs = crate::spec::normalize(&std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()));
    let rel = abs.strip_prefix(root).unwrap_or(&abs).with_extension("");
    // Names only: a task outside the root (a suite's `../` task) keeps its
    // whole path in the name, never a `/` that would put the snapshot
    // outside the snapshot folder.
    rel.components()
        .filter(|c| matches!(c, std::path::Component::Normal(_)))
        .map(|c| c.as_os_str().to_string_lossy().to_string())
        .collect::<Vec<_>>()
        .join("__")
}

/// Makes the snapshots of every task under `paths` and compares them with
/// the accepted ones, then writes, accepts, asks or prunes per `opts`.
/// `review` answers a pending snapshot in review mode: `'a'`ccept,
/// `'r'`eject or `'s'`kip.
pub fn run(
    paths: &[PathBuf],
    opts: &SnapOptions,
    review: &mut dyn FnMut(&Difference) -> Result<char>,
) -> Result<SnapReport> {
    let dir = opts.dir.clone().unwrap_or_else(|| default_dir(paths));
    let base = dir.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut report = SnapReport {
        dir: dir.display().to_string(),
        ..SnapReport::default()
    };
    let mut c = Compiler::new();
    let targets = targets(&mut c, paths, &mut report.problems)?;
    let made = make_all(&targets, &opts.seeds, &base, &mut report.problems);
    let made_names: BTreeSet<String> = made.iter().map(|s| s.name.clone()).collect();
    let in_scope = |input: &str| {
        let p = absolute(&base.join(input));
        paths.iter().any(|q| p.starts_with(absolute(q)))
    };
    // Existing snapshot files of ours: orphans, and the broken ones.
    let mut found: BTreeMap<PathBuf, Found> = BTreeMap::new();
    let mut broken: BTreeMap<PathBuf, String> = BTreeMap::new();
    for (name, path) in existing(&dir)? {
        match SnapFile::load(&path) {
            Ok(Found::Ours(f)) if !made_names.contains(&name) && in_scope(&f.input_file) => {
                // A task that failed now is not gone: its snapshots (also
                // those made under a suite's variants) are not orphans.
                let root = specs_root(
                    paths
                        .first()
                        .map(PathBuf::as_path)
                        .unwrap_or(Path::new("specs")),
                );
                let failing = report.problems.iter().any(|(p, _)| {
                    let key = snapshot_key(&root, Path::new(p));
                    absolute(Path::new(p)) == absolute(&base.join(&f.input_file))
                        || name.starts_with(&format!("{key}~"))
                        || name.starts_with(&format!("{key}@"))
                });
                if !failing {
                    report.orphaned.push(path.display().to_string());
                }
            }
            Ok(Found::Broken(why)) => {
                broken.insert(path.clone(), why);
            }
            Ok(f) => {
                found.insert(path.clone(), f);
            }
            Err(e) => report
                .problems
                .push((path.display().to_string(), first_line(&e))),
        }
    }
    for s in &made {
        let path = dir.join(format!("{}.snap", s.name));
        let shown = path.display().to_string();
        // A broken snapshot is one to write again: --accept repairs it;
        // until then it is a problem.
        let broken_why = broken.remove(&path);
        let old = match found.get(&path) {
            Some(Found::Ours(f)) => Some(f),
            Some(_) => {
                report
                    .problems
                    .push((shown, "a .snap file of another tool has this name".into()));
                continue;
            }
            None if broken_why.is_none() && report.problems.iter().any(|(p, _)| p == &shown) => {
                continue;
            }
            None => None,
        };
        let pending = pending_path(&path);
        if old == Some(&s.file) {
            report.same += 1;
            report.same_files.push(shown.clone());
            if opts.mode != Mode::Check && pending.exists() {
                let _ = std::fs::remove_file(&pending);
            }
            continue;
        }
        let old_content = old.map(|f| f.content.as_str()).unwrap_or("");
        let d = Difference {
            path: shown.clone(),
            task: s.task.clone(),
            artefact: s.artefact,
            seeds: seeds_differing(old_content, &s.file.content),
            new: old.is_none(),
            diff: unified(old_content, &s.file.content),
        };
        let accepted = match opts.mode {
            Mode::Check => false,
            Mode::Pending => {
                write(&pending, &s.file)?;
                false
            }
            Mode::Accept => true,
            Mode::Review => {
                write(&pending, &s.file)?;
                match review(&d)? {
                    'a' => true,
                    'r' => {
                        let _ = std::fs::remove_file(&pending);
                        false
                    }
                    _ => false,
                }
            }
        };
        if accepted {
            write(&path, &s.file)?;
            let _ = std::fs::remove_file(&pending);
            report.accepted += 1;
            if broken_why.is_some() {
                report.repaired += 1;
            }
        } else if let Some(why) = broken_why {
            report
                .problems
                .push((shown, format!("{why} (`--accept` writes it again)")));
        } else {
            report.different.push(d);
        }
    }
    // Broken files of no snapshot made now.
    for (path, why) in broken {
        report.problems.push((path.display().to_string(), why));
    }
    if opts.prune {
        for o in std::mem::take(&mut report.orphaned) {
            std::fs::remove_file(&o).map_err(|e| Error::io(&o, e))?;
            let _ = std::fs::remove_file(pending_path(Path::new(&o)));
            report.pruned += 1;
        }
    }
    Ok(report)
}

/// Every snapshot of every target, made on as many threads as there are
/// cores (each with its own compiler); a task that does not compile is a
/// problem and the others go on.
fn make_all(
    targets: &[Target],
    seeds: &Range<u64>,
    base: &Path,
    problems: &mut Vec<(String, String)>,
) -> Vec<Snapshot> {
    let workers = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
        .min(targets.len().max(1));
    let chunks: Vec<Vec<&Target>> = (0..workers)
        .map(|w| targets.iter().skip(w).step_by(workers).collect())
        .collect();
    let results: Vec<(Vec<Snapshot>, Problems)> = std::thread::scope(|s| {
        let handles: Vec<_> = chunks
            .iter()
            .map(|chunk| {
                s.spawn(move || {
                    let mut c = Compiler::new();
                    let mut made = vec![];
                    let mut bad = vec![];
                    for t in chunk {
                        match snapshots_of(&mut c, t, seeds, base) {
                            Ok(v) => made.extend(v),
                            Err(e) => bad.push((t.path.display().to_string(), first_line(&e))),
                        }
                    }
                    (made, bad)
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_default())
            .collect()
    });
    let mut made = vec![];
    for (m, b) in results {
        made.extend(m);
        for p in b {
            if !problems.contains(&p) {
                problems.push(p);
            }
        }
    }
    made.sort_by(|a, b| a.name.cmp(&b.name));
    made
}

/// Files or specs that failed, and why.
type Problems = Vec<(String, String)>;

fn pending_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".new");
    path.with_file_name(name)
}

/// Writes a snapshot whole, by rename: a reader (or an accept cut off)
/// never sees a part of one.
fn write(path: &Path, f: &SnapFile) -> Result<()> {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| Error::io(d.display(), e))?;
    }
    crate::output::write_file(path, f.render().as_bytes())
}

/// The `.snap` files of a directory: (name without `.snap`, path).
fn existing(dir: &Path) -> Result<Vec<(String, PathBuf)>> {
    if !dir.is_dir() {
        return Ok(vec![]);
    }
    let mut out = vec![];
    for e in std::fs::read_dir(dir).map_err(|e| Error::io(dir.display(), e))? {
        let p = e.map_err(|e| Error::io(dir.display(), e))?.path();
        if let Some(name) = p
            .file_name()
            .and_then(|n| n.to_str())
            .and_then(|n| n.strip_suffix(".snap"))
        {
            out.push((name.to_string(), p.clone()));
        }
    }
    out.sort();
    Ok(out)
}
