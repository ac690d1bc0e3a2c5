//! Comparing two episodes, or two runs. Episodes are aligned by node id (or
//! kind), step and what the planner wrote, with a longest-common-subsequence
//! alignment, so an inserted retry or a missing step re-synchronises instead
//! of shifting everything after it.

use super::record::{Event, Outcome, Transcript};
use super::replay::all_transcripts;
use crate::error::Result;
use serde::Serialize;
use similar::{Algorithm, DiffOp, capture_diff_slices};
use std::collections::BTreeMap;
use std::path::Path;

/// One difference between aligned events.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Change {
    /// Step in A.
    pub step: u32,
    /// Node id or kind.
    pub at: String,
    /// What changed: `prompt`, `action`, `feedback`, `success`, or `text`.
    pub what: String,
    /// In A.
    pub a: String,
    /// In B.
    pub b: String,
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
    /// Outcome of A, B.
    pub outcomes: (Option<OutcomeSummary>, Option<OutcomeSummary>),
}

/// The parts of an outcome a diff shows.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OutcomeSummary {
    /// Success.
    pub success: bool,
    /// End reason.
    pub reason: String,
    /// Steps.
    pub steps: u32,
}

impl From<&Outcome> for OutcomeSummary {
    fn from(o: &Outcome) -> Self {
        OutcomeSummary {
            success: o.success,
            reason: o.reason.name().into(),
            steps: o.steps,
        }
    }
}

fn visible(t: &Transcript) -> Vec<&Event> {
    t.events.iter().filter(|e| e.kind != "act").collect()
}

/// The alignment key: where the event comes from and, for what the planner
/// wrote, what it wrote (so a repeated action is an insertion, not a change).
fn key(e: &Event) -> String {
    let at = e.node.clone().unwrap_or_else(|| e.kind.clone());
    match &e.plan {
        Some(p) => format!("{at}|{}|{}", e.kind, p.completion.trim()),
        None => format!("{at}|{}", e.kind),
    }
}

fn what(e: &Event) -> &'static str {
    match e.kind.as_str() {
        "success" => "success",
        "action" | "invalid" => "action",
        _ if e.plan.is_some() => "action",
        _ => "feedback",
    }
}

fn line(e: &Event) -> String {
    if e.text.is_empty() {
        format!("({} {})", e.kind, serde_json::Value::Object(e.data.clone()))
    } else {
        e.text.clone()
    }
}

/// Compares two events aligned with each other.
fn compare(a: &Event, b: &Event, out: &mut Vec<Change>) {
    let at = a.node.clone().unwrap_or_else(|| a.kind.clone());
    if let (Some(pa), Some(pb)) = (&a.plan, &b.plan)
        && pa.prompt_hash != pb.prompt_hash
    {
        out.push(Change {
            step: a.step,
            at: at.clone(),
            what: "prompt".into(),
            a: pa.prompt_hash.clone(),
            b: pb.prompt_hash.clone(),
        });
    }
    if a.form != b.form || a.data != b.data || a.silent != b.silent || a.text != b.text {
        out.push(Change {
            step: a.step,
            at,
            what: what(a).into(),
            a: line(a),
            b: line(b),
        });
    }
}

/// Diffs two episodes.
pub fn diff(a: &Transcript, b: &Transcript) -> EpisodeDiff {
    let (ea, eb) = (visible(a), visible(b));
    let (ka, kb): (Vec<String>, Vec<String>) = (
        ea.iter().map(|e| key(e)).collect(),
        eb.iter().map(|e| key(e)).collect(),
    );
    let mut changes = vec![];
    let mut gaps = vec![];
    let mut aligned = 0;
    let gap = |side: &str, events: &[&Event], gaps: &mut Vec<Gap>| {
        let mut by_step: BTreeMap<u32, Vec<String>> = BTreeMap::new();
        for e in events {
            by_step.entry(e.step).or_default().push(line(e));
        }
        for (step, lines) in by_step {
            gaps.push(Gap {
                side: side.into(),
                step,
                lines,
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
                    compare(ea[old_index + k], eb[new_index + k], &mut changes);
                }
                aligned += len;
            }
            DiffOp::Delete {
                old_index, old_len, ..
            } => gap("a", &ea[old_index..old_index + old_len], &mut gaps),
            DiffOp::Insert {
                new_index, new_len, ..
            } => gap("b", &eb[new_index..new_index + new_len], &mut gaps),
            DiffOp::Replace {
                old_index,
                old_len,
                new_index,
                new_len,
            } => {
                let both = old_len.min(new_len);
                for k in 0..both {
                    compare(ea[old_index + k], eb[new_index + k], &mut changes);
                }
                aligned += both;
                gap("a", &ea[old_index + both..old_index + old_len], &mut gaps);
                gap("b", &eb[new_index + both..new_index + new_len], &mut gaps);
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
        outcomes,
    }
}

fn outcome_text(o: &Option<OutcomeSummary>) -> String {
    match o {
        Some(o) => format!(
            "{} ({}, {} steps)",
            if o.success { "success" } else { "failure" },
            o.reason,
            o.steps
        ),
        None => "unfinished".into(),
    }
}

impl EpisodeDiff {
    /// The diff as text, step by step, then a summary.
    pub fn text(&self) -> String {
        if self.same {
            return "same\n".into();
        }
        let mut rows: Vec<(u32, String)> = vec![];
        for c in &self.changes {
            rows.push((
                c.step,
                format!(
                    "step {} {}: {} changed\n  - {}\n  + {}\n",
                    c.step, c.at, c.what, c.a, c.b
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
            rows.push((g.step, s));
        }
        rows.sort_by_key(|r| r.0);
        let mut s: String = rows.into_iter().map(|r| r.1).collect();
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
            (
                c.step,
                format!(
                    "step {} {}: {} {:?} -> {:?}",
                    c.step, c.at, c.what, c.a, c.b
                ),
            )
        });
        let g = self.gaps.first().map(|g| {
            (
                g.step,
                format!(
                    "step {}: only in {}: {:?}",
                    g.step,
                    g.side.to_uppercase(),
                    g.lines.first().cloned().unwrap_or_default()
                ),
            )
        });
        match (c, g) {
            (Some(c), Some(g)) => Some(if c.0 <= g.0 { c.1 } else { g.1 }),
            (Some(c), None) => Some(c.1),
            (None, Some(g)) => Some(g.1),
            (None, None) => None,
        }
    }
}

/// Per task and variant, the success of two runs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunRow {
    /// Task.
    pub task: String,
    /// Variant.
    pub variant: String,
    /// Episodes in both runs.
    pub episodes: usize,
    /// Success rate in A.
    pub rate_a: f64,
    /// Success rate in B.
    pub rate_b: f64,
}

/// An episode whose outcome flipped.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Flip {
    /// Its path inside the runs.
    pub episode: String,
    /// Succeeded in A.
    pub success_a: bool,
    /// Succeeded in B.
    pub success_b: bool,
    /// Its first difference.
    pub first: String,
}

/// The difference of two eval runs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunDiff {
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
}

impl RunDiff {
    /// The diff as text.
    pub fn text(&self) -> String {
        let mut s = String::from(
            "| task | variant | episodes | A | B | change |\n|---|---|---|---|---|---|\n",
        );
        for r in &self.rows {
            s.push_str(&format!(
                "| {} | {} | {} | {:.1}% | {:.1}% | {:+.1} |\n",
                r.task,
                r.variant,
                r.episodes,
                r.rate_a * 100.0,
                r.rate_b * 100.0,
                (r.rate_b - r.rate_a) * 100.0
            ));
        }
        s.push_str(&format!(
            "\n{} episodes differ; {} flipped outcome\n",
            self.different,
            self.flipped.len()
        ));
        for f in &self.flipped {
            s.push_str(&format!(
                "  {}: {} -> {}; first: {}\n",
                f.episode, f.success_a, f.success_b, f.first
            ));
        }
        for u in &self.unmatched {
            s.push_str(&format!("  only in one run: {u}\n"));
        }
        s
    }
}

/// Diffs two directories of transcripts, matched by their paths inside them.
pub fn diff_runs(a: &Path, b: &Path) -> Result<RunDiff> {
    let rel = |root: &Path, p: &Path| p.strip_prefix(root).unwrap_or(p).display().to_string();
    let fa: BTreeMap<String, std::path::PathBuf> = all_transcripts(a)?
        .into_iter()
        .map(|p| (rel(a, &p), p))
        .collect();
    let fb: BTreeMap<String, std::path::PathBuf> = all_transcripts(b)?
        .into_iter()
        .map(|p| (rel(b, &p), p))
        .collect();
    let mut groups: BTreeMap<(String, String), (usize, usize, usize)> = BTreeMap::new();
    let mut flipped = vec![];
    let mut different = 0;
    let mut unmatched: Vec<String> = fa
        .keys()
        .filter(|k| !fb.contains_key(*k))
        .chain(fb.keys().filter(|k| !fa.contains_key(*k)))
        .cloned()
        .collect();
    unmatched.sort();
    for (name, pa) in &fa {
        let Some(pb) = fb.get(name) else { continue };
        let (ta, tb) = (Transcript::read(pa)?, Transcript::read(pb)?);
        let task = ta
            .header
            .task
            .as_ref()
            .map(|t| t.path.clone())
            .unwrap_or_else(|| ta.header.format.clone());
        let variant = ta
            .header
            .variant
            .as_ref()
            .and_then(|v| v.get("name"))
            .and_then(|n| n.as_str())
            .unwrap_or("default")
            .to_string();
        let (sa, sb) = (
            ta.outcome.as_ref().is_some_and(|o| o.success),
            tb.outcome.as_ref().is_some_and(|o| o.success),
        );
        let g = groups.entry((task, variant)).or_default();
        g.0 += 1;
        g.1 += usize::from(sa);
        g.2 += usize::from(sb);
        let d = diff(&ta, &tb);
        if !d.same {
            different += 1;
        }
        if sa != sb {
            flipped.push(Flip {
                episode: name.clone(),
                success_a: sa,
                success_b: sb,
                first: d.first().unwrap_or_else(|| "the outcome".into()),
            });
        }
    }
    let rows: Vec<RunRow> = groups
        .into_iter()
        .map(|((task, variant), (n, ka, kb))| RunRow {
            task,
            variant,
            episodes: n,
            rate_a: ka as f64 / n.max(1) as f64,
            rate_b: kb as f64 / n.max(1) as f64,
        })
        .collect();
    Ok(RunDiff {
        same: different == 0 && unmatched.is_empty(),
        rows,
        flipped,
        different,
        unmatched,
    })
}
