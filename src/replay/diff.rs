//! Comparing two episodes, or two runs. Episodes are aligned by node id (or
//! kind), step and what the planner wrote, with a longest-common-subsequence
//! alignment, so an inserted retry or a missing step re-synchronises instead
//! of shifting everything after it.

use crate::error::Result;
use crate::prompt::format::ACTION_KIND;
use crate::record::{ACT, INVALID, transcript_files};
use crate::record::{Event, Header, Outcome, OutcomeClass, Transcript};
use serde::Serialize;
use similar::{Algorithm, DiffOp, capture_diff_slices};
use std::collections::BTreeMap;
use std::path::Path;

/// One difference between aligned events.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Change {
    /// Step in A.
    pub step: u32,
    /// Step in B (differs from A's after an inserted or missing step).
    pub step_b: u32,
    /// Node id or kind.
    pub at: String,
    /// What changed: `prompt`, `action`, `feedback`, `success`, or `text`.
    pub what: String,
    /// In A.
    pub a: String,
    /// In B.
    pub b: String,
    /// Place in the alignment (orders changes and gaps).
    #[serde(skip)]
    pos: usize,
}

impl Change {
    /// `7`, or `7 (B: 6)` when the two sides number it differently.
    fn steps(&self) -> String {
        if self.step == self.step_b {
            self.step.to_string()
        } else {
            format!("{} (B: {})", self.step, self.step_b)
        }
    }
}

/// Events one side has and the other does not.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Gap {
    /// Which side has them: `a` or `b`.
    pub side: String,
    /// Their step.
    pub step: u32,
    /// Their lines.
    pub lines: Vec<String>,
    /// Place in the alignment.
    #[serde(skip)]
    pos: usize,
}

/// The difference of two episodes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EpisodeDiff {
    /// Nothing differs.
    pub same: bool,
    /// Changes, in order.
    pub changes: Vec<Change>,
    /// Events only one side has.
    pub gaps: Vec<Gap>,
    /// Events aligned.
    pub aligned: usize,
    /// Header fields that differ (`field: A -> B`); they do not make the
    /// episodes different by themselves.
    pub header: Vec<String>,
    /// Outcome of A, B.
    pub outcomes: (Option<OutcomeSummary>, Option<OutcomeSummary>),
}

/// The parts of an outcome a diff shows.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OutcomeSummary {
    pub success: bool,
    /// Success, failure or error.
    pub class: OutcomeClass,
    /// End reason.
    pub reason: String,
    pub steps: u32,
}

impl From<&Outcome> for OutcomeSummary {
    fn from(o: &Outcome) -> Self {
        OutcomeSummary {
            success: o.success,
            class: o.class(),
            reason: o.reason.name().into(),
            steps: o.steps,
        }
    }
}

/// The data of an event without the runtime's step counter, which shifts
/// whenever a step is inserted before it.
fn content(e: &Event) -> serde_json::Map<String, serde_json::Value> {
    let mut d = e.data.clone();
    d.remove("step");
    d
}

/// The alignment key: where the event comes from, its kind and form, and
/// for what the planner wrote, the completion. Feedback content is left out:
/// it is compared once events are aligned, and keeping it out of the key
/// keeps the alignment near-linear when much of the feedback changed.
fn key(e: &Event) -> String {
    let at = e.node.as_deref().unwrap_or(&e.kind);
    let said = match &e.plan {
        Some(p) => p.completion.as_str(),
        None if e.kind == INVALID || e.kind == ACTION_KIND => "(planned)",
        None => "",
    };
    format!(
        "{at}|{}|{}|{said}|{}",
        e.kind,
        e.form.as_deref().unwrap_or(""),
        e.silent
    )
}

/// What a changed event is, for the report: what the planner wrote (or, in
/// an imported transcript, a line of the conventional action kind), an act,
/// success feedback, other feedback.
fn what(e: &Event) -> &'static str {
    match e.kind.as_str() {
        _ if e.plan.is_some() => "action",
        INVALID | ACTION_KIND => "action",
        ACT => "act",
        "success" => "success",
        _ => "feedback",
    }
}

/// An event as one shows it: its text, or for an event not shown in the
/// text (a silent feedback form, an act), its kind and data.
fn line(e: &Event) -> String {
    if e.text.is_empty() || e.silent {
        format!(
            "({}, not shown: {})",
            e.kind,
            serde_json::Value::Object(e.data.clone())
        )
    } else {
        e.text.clone()
    }
}

/// For each event, a hash of the episode text shown before it: two aligned
/// prompts that differ while these agree differ outside the episode lines.
fn text_before(events: &[&Event]) -> Vec<blake3::Hash> {
    let mut h = blake3::Hasher::new();
    events
        .iter()
        .map(|e| {
            let before = h.finalize();
            if !e.silent {
                h.update(e.text.as_bytes());
                h.update(b"\n");
            }
            before
        })
        .collect()
}

/// Why two prompts aligned with each other differ, when no earlier change
/// already explains it.
struct PromptContext<'a> {
    /// The few-shot prefixes differ: (A's, B's) SHA-256.
    prefix: Option<(&'a str, &'a str)>,
    /// Episode text before each event, per side.
    before: (Vec<blake3::Hash>, Vec<blake3::Hash>),
}

fn short(sha: &str) -> String {
    format!("prefix sha256 {}", sha.get(..12).unwrap_or(sha))
}

/// Compares two events aligned with each other (at indices `i`, `j`).
fn compare(
    a: &Event,
    b: &Event,
    (i, j): (usize, usize),
    cx: &mut PromptContext,
    out: &mut Vec<Change>,
    pos: usize,
) {
    let at = a.node.clone().unwrap_or_else(|| a.kind.clone());
    if a.kind != b.kind || a.node != b.node {
        let place = |e: &Event| format!("{} at {}", e.kind, e.node.as_deref().unwrap_or("-"));
        out.push(Change {
            step: a.step,
            step_b: b.step,
            at: at.clone(),
            what: "event".into(),
            a: place(a),
            b: place(b),
            pos,
        });
        return;
    }
    if let (Some(pa), Some(pb)) = (&a.plan, &b.plan)
        && pa.prompt_hash != pb.prompt_hash
    {
        // A prompt differs because the prefix differs (said once), because
        // earlier episode text differs (already reported), or because the
        // frame around the episode lines differs (said here).
        let why = if let Some((x, y)) = cx.prefix.take() {
            Some((short(x), short(y)))
        } else if cx.before.0[i] == cx.before.1[j] {
            Some((
                "(frame outside the episode lines)".into(),
                "(changed)".into(),
            ))
        } else {
            None
        };
        if let Some((x, y)) = why {
            out.push(Change {
                step: a.step,
                step_b: b.step,
                at: at.clone(),
                what: "prompt".into(),
                a: x,
                b: y,
                pos,
            });
        }
    }
    // The same content rendered differently is a change of text, unless
    // only the step number moved.
    let what = if a.form != b.form || content(a) != content(b) || a.silent != b.silent {
        what(a)
    } else if a.text != b.text && a.step == b.step {
        "text"
    } else {
        return;
    };
    out.push(Change {
        step: a.step,
        step_b: b.step,
        at,
        what: what.into(),
        a: line(a),
        b: line(b),
        pos,
    });
}

/// Diffs two episodes.
pub fn diff(a: &Transcript, b: &Transcript) -> EpisodeDiff {
    let (ea, eb): (Vec<&Event>, Vec<&Event>) =
        (a.events.iter().collect(), b.events.iter().collect());
    let (ka, kb): (Vec<String>, Vec<String>) = (
        ea.iter().map(|e| key(e)).collect(),
        eb.iter().map(|e| key(e)).collect(),
    );
    let mut cx = PromptContext {
        prefix: match (&a.header.prefix_sha256, &b.header.prefix_sha256) {
            (Some(x), Some(y)) if x != y => Some((x.as_str(), y.as_str())),
            _ => None,
        },
        before: (text_before(&ea), text_before(&eb)),
    };
    let mut changes = vec![];
    let mut gaps = vec![];
    let mut aligned = 0;
    let gap = |side: &str, events: &[&Event], gaps: &mut Vec<Gap>, pos: usize| {
        let mut by_step: BTreeMap<u32, Vec<String>> = BTreeMap::new();
        for e in events {
            by_step.entry(e.step).or_default().push(line(e));
        }
        for (step, lines) in by_step {
            gaps.push(Gap {
                side: side.into(),
                step,
                lines,
                pos,
            });
        }
    };
    for op in capture_diff_slices(Algorithm::Myers, &ka, &kb) {
        match op {
            DiffOp::Equal {
                old_index,
                new_index,
                len,
            } => {
                for k in 0..len {
                    let (i, j) = (old_index + k, new_index + k);
                    let pos = changes.len() + gaps.len();
                    compare(ea[i], eb[j], (i, j), &mut cx, &mut changes, pos);
                }
                aligned += len;
            }
            DiffOp::Delete {
                old_index, old_len, ..
            } => {
                let pos = changes.len() + gaps.len();
                gap("a", &ea[old_index..old_index + old_len], &mut gaps, pos)
            }
            DiffOp::Insert {
                new_index, new_len, ..
            } => {
                let pos = changes.len() + gaps.len();
                gap("b", &eb[new_index..new_index + new_len], &mut gaps, pos)
            }
            DiffOp::Replace {
                old_index,
                old_len,
                new_index,
                new_len,
            } => {
                let both = old_len.min(new_len);
                for k in 0..both {
                    let (i, j) = (old_index + k, new_index + k);
                    let pos = changes.len() + gaps.len();
                    compare(ea[i], eb[j], (i, j), &mut cx, &mut changes, pos);
                }
                aligned += both;
                let pos = changes.len() + gaps.len();
                gap(
                    "a",
                    &ea[old_index + both..old_index + old_len],
                    &mut gaps,
                    pos,
                );
                let pos = changes.len() + gaps.len();
                gap(
                    "b",
                    &eb[new_index + both..new_index + new_len],
                    &mut gaps,
                    pos,
                );
            }
        }
    }
    let outcomes = (
        a.outcome.as_ref().map(OutcomeSummary::from),
        b.outcome.as_ref().map(OutcomeSummary::from),
    );
    let same = changes.is_empty() && gaps.is_empty() && outcomes.0 == outcomes.1;
    EpisodeDiff {
        same,
        changes,
        gaps,
        aligned,
        header: header_changes(&a.header, &b.header),
        outcomes,
    }
}

/// The header fields that say what ran: format, task, seed, planner, variant.
fn header_changes(a: &Header, b: &Header) -> Vec<String> {
    let show = |v: Option<&serde_json::Value>| match v {
        Some(serde_json::Value::String(s)) => s.clone(),
        Some(v) => v.to_string(),
        None => "none".into(),
    };
    // Objects are compared key by key: `planner.name: oracle -> scripted`.
    let fields =
        |name: &str, x: &Option<serde_json::Value>, y: &Option<serde_json::Value>| match (x, y) {
            (Some(serde_json::Value::Object(x)), Some(serde_json::Value::Object(y))) => {
                let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
                keys.into_iter()
                    .map(|k| (format!("{name}.{k}"), show(x.get(k)), show(y.get(k))))
                    .collect::<Vec<_>>()
            }
            _ => vec![(name.to_string(), show(x.as_ref()), show(y.as_ref()))],
        };
    // A task is its content: the same file recorded from two places is no
    // change. Shown by file name, since recorded paths are relative to each
    // transcript's own directory.
    let task = |h: &Header| {
        h.task
            .as_ref()
            .map(|t| {
                let name = std::path::Path::new(&t.path)
                    .file_name()
                    .map(|n| n.to_string_lossy().to_string())
                    .unwrap_or_else(|| t.path.clone());
                format!(
                    "{name} (sha256 {})",
                    t.sha256.get(..12).unwrap_or(&t.sha256)
                )
            })
            .unwrap_or_else(|| "none".into())
    };
    let seed = |h: &Header| {
        h.seed
            .map(|s| s.to_string())
            .unwrap_or_else(|| "none".into())
    };
    let mut all = vec![
        ("format".to_string(), a.format.clone(), b.format.clone()),
        ("task".to_string(), task(a), task(b)),
        ("seed".to_string(), seed(a), seed(b)),
    ];
    if is_fork(&a.planner) || is_fork(&b.planner) {
        let (pa, pb) = (planner_summary(&a.planner), planner_summary(&b.planner));
        all.push(("planner".to_string(), pa, pb));
    } else {
        all.extend(fields("planner", &a.planner, &b.planner));
    }
    all.extend(fields("variant", &a.variant, &b.variant));
    all.into_iter()
        .filter(|(_, x, y)| x != y)
        .map(|(f, x, y)| format!("{f}: {x} -> {y}"))
        .collect()
}

/// A fork's header records `{"fork": {"at_step", "planner"}}`.
fn is_fork(p: &Option<serde_json::Value>) -> bool {
    p.as_ref().is_some_and(|p| p.get("fork").is_some())
}

/// A planner in one phrase: its name, or the fork and the planner it handed over to.
fn planner_summary(p: &Option<serde_json::Value>) -> String {
    let name = |v: &serde_json::Value| {
        v.get("name")
            .and_then(|n| n.as_str())
            .unwrap_or("?")
            .to_string()
    };
    match p {
        None => "none".into(),
        Some(v) => match v.get("fork") {
            Some(f) => format!(
                "the recording up to step {}, then {}",
                f.get("at_step").map(|s| s.to_string()).unwrap_or_default(),
                f.get("planner").map(name).unwrap_or_else(|| "?".into())
            ),
            None => name(v),
        },
    }
}

fn outcome_text(o: &Option<OutcomeSummary>) -> String {
    match o {
        Some(o) => format!("{} ({}, {} steps)", o.class.name(), o.reason, o.steps),
        None => "unfinished".into(),
    }
}

impl EpisodeDiff {
    /// The diff as text, step by step, then a summary.
    pub fn text(&self) -> String {
        let mut head: String = self
            .header
            .iter()
            .map(|h| format!("header {h}\n"))
            .collect();
        if self.same {
            head.push_str("same\n");
            return head;
        }
        let mut rows: Vec<(usize, String)> = vec![];
        for c in &self.changes {
            rows.push((
                c.pos,
                format!(
                    "step {} {}: {} changed\n  - {}\n  + {}\n",
                    c.steps(),
                    c.at,
                    c.what,
                    c.a.replace('\n', "\n    "),
                    c.b.replace('\n', "\n    ")
                ),
            ));
        }
        for g in &self.gaps {
            let mut s = format!("step {}: only in {}\n", g.step, g.side.to_uppercase());
            for l in &g.lines {
                s.push_str(&format!(
                    "  {} {}\n",
                    if g.side == "a" { "-" } else { "+" },
                    l.replace('\n', "\n    ")
                ));
            }
            rows.push((g.pos, s));
        }
        rows.sort_by_key(|r| r.0);
        let mut s = head;
        s.extend(rows.into_iter().map(|r| r.1));
        let only_a: usize = self
            .gaps
            .iter()
            .filter(|g| g.side == "a")
            .map(|g| g.lines.len())
            .sum();
        let only_b: usize = self
            .gaps
            .iter()
            .filter(|g| g.side == "b")
            .map(|g| g.lines.len())
            .sum();
        s.push_str(&format!(
            "summary: {} events aligned, {} changed, {} only in A, {} only in B; outcome {} -> {}\n",
            self.aligned,
            self.changes.len(),
            only_a,
            only_b,
            outcome_text(&self.outcomes.0),
            outcome_text(&self.outcomes.1)
        ));
        s
    }

    /// The first difference, in one line.
    pub fn first(&self) -> Option<String> {
        let c = self.changes.first().map(|c| {
            let text = format!("step {} {}: {} {} -> {}", c.steps(), c.at, c.what, c.a, c.b);
            (c.pos, text)
        });
        let g = self.gaps.first().map(|g| {
            let line = g.lines.first().cloned().unwrap_or_default();
            let text = format!(
                "step {}: only in {}: {}",
                g.step,
                g.side.to_uppercase(),
                line
            );
            (g.pos, text)
        });
        match (c, g) {
            (Some(c), Some(g)) => Some(if c.0 <= g.0 { c.1 } else { g.1 }),
            (c, g) => c.or(g).map(|x| x.1),
        }
    }
}

/// Per task and variant, the outcomes of two runs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunRow {
    pub task: String,
    pub variant: String,
    /// Episodes in both runs.
    pub episodes: usize,
    /// Outcomes in A.
    pub a: Classes,
    /// Outcomes in B.
    pub b: Classes,
}

impl RunRow {
    /// B's rate minus A's, when both have episodes that ran.
    pub fn change(&self) -> Option<f64> {
        Some(self.b.rate()? - self.a.rate()?)
    }
}

/// How many episodes of a group ended in each class.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Classes {
    pub successes: usize,
    pub failures: usize,
    pub errors: usize,
}

impl Classes {
    /// Counts one outcome.
    pub fn add(&mut self, c: OutcomeClass) {
        match c {
            OutcomeClass::Success => self.successes += 1,
            OutcomeClass::Failure => self.failures += 1,
            OutcomeClass::Error => self.errors += 1,
        }
    }

    /// The success rate over the episodes that ran (not the errors).
    pub fn rate(&self) -> Option<f64> {
        let n = self.successes + self.failures;
        (n > 0).then(|| self.successes as f64 / n as f64)
    }

    /// `75.0%`, with the errors beside it.
    pub fn cell(&self) -> String {
        let rate = self
            .rate()
            .map(|r| format!("{:.1}%", r * 100.0))
            .unwrap_or_else(|| "-".into());
        match self.errors {
            0 => rate,
            n => format!("{rate} ({n} errors)"),
        }
    }
}

/// An episode whose outcome class changed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Flip {
    /// Its path inside the runs.
    pub episode: String,
    /// Its class in A.
    pub a: OutcomeClass,
    /// Its class in B.
    pub b: OutcomeClass,
    /// Its first difference.
    pub first: String,
}

/// The difference of two eval runs: A is the first named, B the second;
/// every change is B's number minus A's.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunDiff {
    /// Run A's directory.
    pub a: String,
    /// Run B's directory.
    pub b: String,
    /// Nothing differs.
    pub same: bool,
    /// Per task and variant.
    pub rows: Vec<RunRow>,
    /// Episodes whose outcome flipped.
    pub flipped: Vec<Flip>,
    /// Episodes that differ in any way.
    pub different: usize,
    /// Episodes only one run has.
    pub unmatched: Vec<String>,
    /// Files that could not be compared (incomplete or unreadable), and why.
    pub skipped: Vec<crate::replay::Skipped>,
}

impl RunDiff {
    /// The diff as text.
    pub fn text(&self) -> String {
        let mut s = format!(
            "A: {}\nB: {}\nrates are over the episodes that ran (errors apart); change = B - A, in points\n\n",
            self.a, self.b
        );
        s.push_str("| task | variant | episodes | A | B | change |\n|---|---|---|---|---|---|\n");
        for r in &self.rows {
            s.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} |\n",
                r.task,
                r.variant,
                r.episodes,
                r.a.cell(),
                r.b.cell(),
                r.change()
                    .map(|c| format!("{:+.1}", c * 100.0))
                    .unwrap_or_else(|| "-".into())
            ));
        }
        s.push_str(&format!(
            "\n{} episodes differ; {} changed outcome\n",
            self.different,
            self.flipped.len()
        ));
        for f in &self.flipped {
            s.push_str(&format!(
                "  {}: {} in A -> {} in B; first: {}\n",
                f.episode,
                f.a.name(),
                f.b.name(),
                f.first
            ));
        }
        for u in &self.unmatched {
            s.push_str(&format!("  only in one run: {u}\n"));
        }
        for k in &self.skipped {
            s.push_str(&format!("  skipped {}: {}\n", k.path, k.reason));
        }
        s
    }
}

/// A run's transcript, read whole, or why it cannot be compared.
fn read_whole(path: &Path) -> std::result::Result<Transcript, String> {
    match Transcript::read(path) {
        Ok(t) if t.is_complete() => Ok(t),
        Ok(_) => Err("no outcome: the episode did not finish".into()),
        Err(e) => Err(e.to_string().trim_start_matches("error: ").to_string()),
    }
}

/// Diffs two directories of transcripts, matched by their paths inside them.
pub fn diff_runs(a: &Path, b: &Path) -> Result<RunDiff> {
    let rel = |root: &Path, p: &Path| p.strip_prefix(root).unwrap_or(p).display().to_string();
    let fa: BTreeMap<String, std::path::PathBuf> = transcript_files(a)?
        .into_iter()
        .map(|p| (rel(a, &p), p))
        .collect();
    let fb: BTreeMap<String, std::path::PathBuf> = transcript_files(b)?
        .into_iter()
        .map(|p| (rel(b, &p), p))
        .collect();
    let mut groups: BTreeMap<(String, String), (usize, Classes, Classes)> = BTreeMap::new();
    let mut flipped = vec![];
    let mut different = 0;
    let mut unmatched: Vec<String> = fa
        .keys()
        .filter(|k| !fb.contains_key(*k))
        .chain(fb.keys().filter(|k| !fa.contains_key(*k)))
        .cloned()
        .collect();
    unmatched.sort();
    let mut skipped = vec![];
    for (name, pa) in &fa {
        let Some(pb) = fb.get(name) else { continue };
        let (ta, tb) = match (read_whole(pa), read_whole(pb)) {
            (Ok(ta), Ok(tb)) => (ta, tb),
            (ra, rb) => {
                for (p, r) in [(pa, ra), (pb, rb)] {
                    if let Err(reason) = r {
                        skipped.push(crate::replay::Skipped {
                            path: p.display().to_string(),
                            reason,
                        });
                    }
                }
                continue;
            }
        };
        let task = ta
            .header
            .task
            .as_ref()
            .and_then(|t| Path::new(&t.path).file_stem())
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| ta.header.format.clone());
        let variant = ta
            .header
            .variant
            .as_ref()
            .and_then(|v| v.get("name"))
            .and_then(|n| n.as_str())
            .unwrap_or("default")
            .to_string();
        let class = |t: &Transcript| {
            t.outcome
                .as_ref()
                .map_or(OutcomeClass::Error, Outcome::class)
        };
        let (sa, sb) = (class(&ta), class(&tb));
        let g = groups.entry((task, variant)).or_default();
        g.0 += 1;
        g.1.add(sa);
        g.2.add(sb);
        let d = diff(&ta, &tb);
        if !d.same {
            different += 1;
        }
        if sa != sb {
            flipped.push(Flip {
                episode: name.clone(),
                a: sa,
                b: sb,
                first: d.first().unwrap_or_else(|| "the outcome".into()),
            });
        }
    }
    let rows: Vec<RunRow> = groups
        .into_iter()
        .map(|((task, variant), (n, a, b))| RunRow {
            task,
            variant,
            episodes: n,
            a,
            b,
        })
        .collect();
    Ok(RunDiff {
        a: a.display().to_string(),
        b: b.display().to_string(),
        same: different == 0 && unmatched.is_empty() && skipped.is_empty(),
        rows,
        flipped,
        different,
        unmatched,
        skipped,
    })
}
