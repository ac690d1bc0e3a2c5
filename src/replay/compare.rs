//! A replay's events against the recording's: the first event where they
//! differ, what differs there (the path, the prompt, a line's rendering, a
//! parse, feedback, the end), in words and as a unified diff.

use crate::prompt::format::{Format, TextBuilder};
use crate::record::{ACT, Event, INVALID, Outcome, Transcript, sha256_hex};
use serde::Serialize;

/// What diverged first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum What {
    /// The text the planner saw (a line's rendering, the prefix, the template).
    Prompt,
    /// A completion parsed into a different event.
    Parse,
    /// The environment or a human gave different feedback.
    Feedback,
    /// The episode went through a different sequence of nodes.
    Flow,
    /// It ended differently.
    Outcome,
    /// The events are the same, but the task file or the prefix is not the recorded one.
    Spec,
}

impl What {
    /// The name as printed.
    pub fn name(self) -> &'static str {
        match self {
            What::Prompt => "prompt",
            What::Parse => "parse",
            What::Feedback => "feedback",
            What::Flow => "flow",
            What::Outcome => "outcome",
            What::Spec => "spec",
        }
    }
}

/// The first place a replay differs from its recording.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Divergence {
    pub step: u32,
    /// The graph node (recorded).
    pub node: Option<String>,
    /// The event kind (recorded).
    pub kind: Option<String>,
    /// What diverged.
    pub what: What,
    /// In words.
    pub message: String,
    /// A unified diff, recorded (-) against replayed (+).
    pub diff: String,
}

/// The episode text of events as they were rendered (their `text` fields), laid out by `fmt`.
fn history(fmt: &Format, events: &[Event]) -> String {
    let mut tb = TextBuilder::new(fmt);
    for e in events.iter().filter(|e| !e.silent && e.kind != ACT) {
        tb.push_text(fmt.event_layout(e), &e.text, e.gap);
    }
    tb.text + "\n"
}

fn unified(a: &str, b: &str) -> String {
    similar::TextDiff::from_lines(a, b)
        .unified_diff()
        .context_radius(3)
        .header("recorded", "replayed")
        .to_string()
}

fn json_lines(v: &impl Serialize) -> String {
    serde_json::to_string_pretty(v).unwrap_or_default() + "\n"
}

/// Compares a replay's events and outcome with the recording's.
pub fn compare(
    fmt: &Format,
    recorded: &Transcript,
    replayed: &[Event],
    outcome: Option<&Outcome>,
    prefix_now: &str,
) -> Option<Divergence> {
    let c = Comparison {
        fmt,
        recorded,
        replayed,
        prefix_now,
    };
    let n = recorded.events.len().max(replayed.len());
    (0..n)
        .find_map(|i| c.event(i))
        .or_else(|| outcome_divergence(recorded.outcome.as_ref(), outcome))
}

/// One recording and its replay, compared event by event.
struct Comparison<'a> {
    fmt: &'a Format,
    recorded: &'a Transcript,
    replayed: &'a [Event],
    prefix_now: &'a str,
}

impl Comparison<'_> {
    /// The divergence at event `i`, if the two differ there.
    fn event(&self, i: usize) -> Option<Divergence> {
        let (a, b) = match (self.recorded.events.get(i), self.replayed.get(i)) {
            (Some(a), Some(b)) => (a, b),
            (Some(a), None) => {
                let why = format!(
                    "the replay ended before recorded event {} ({})",
                    i + 1,
                    a.kind
                );
                return self.diverge(i, What::Flow, why, self.texts(i));
            }
            (None, Some(b)) => {
                let why = format!(
                    "the replay went on with a `{}` event the recording does not have",
                    b.kind
                );
                return self.diverge(i, What::Flow, why, self.texts(i));
            }
            (None, None) => return None,
        };
        self.flow(i, a, b)
            .or_else(|| self.prompt(i, a, b))
            .or_else(|| self.rendering(i, a, b))
            .or_else(|| self.content(i, a, b))
    }

    fn diverge(&self, i: usize, what: What, message: String, diff: String) -> Option<Divergence> {
        let e = self.recorded.events.get(i).or_else(|| self.replayed.get(i));
        Some(Divergence {
            step: e.map(|e| e.step).unwrap_or(0),
            node: e.and_then(|e| e.node.clone()),
            kind: e.map(|e| e.kind.clone()),
            what,
            message,
            diff,
        })
    }

    /// The episode texts up to event `i`, recorded against replayed.
    fn texts(&self, i: usize) -> String {
        let (rec, rep) = (&self.recorded.events, self.replayed);
        unified(
            &history(self.fmt, &rec[..(i + 1).min(rec.len())]),
            &history(self.fmt, &rep[..(i + 1).min(rep.len())]),
        )
    }

    /// A different kind, node or step: the episode took another path.
    fn flow(&self, i: usize, a: &Event, b: &Event) -> Option<Divergence> {
        if a.kind == b.kind && a.node == b.node && a.step == b.step {
            return None;
        }
        let why = format!(
            "recorded `{}` at {:?} step {}, replayed `{}` at {:?} step {}",
            a.kind, a.node, a.step, b.kind, b.node, b.step
        );
        self.diverge(i, What::Flow, why, self.texts(i))
    }

    /// The planner would have seen another prompt, and why.
    fn prompt(&self, i: usize, a: &Event, b: &Event) -> Option<Divergence> {
        let (pa, pb) = (a.plan.as_ref()?, b.plan.as_ref()?);
        if pa.prompt_hash == pb.prompt_hash {
            return None;
        }
        let hist = self.texts(i.saturating_sub(1));
        let prefix_changed = self
            .recorded
            .header
            .prefix_sha256
            .as_deref()
            .is_some_and(|h| h != sha256_hex(self.prefix_now.as_bytes()));
        let why = if prefix_changed {
            "the few-shot prefix changed since the recording"
        } else if hist.lines().count() > 2 {
            "the episode text before this step renders differently"
        } else {
            "the prompt template or the cue changed"
        };
        let message = format!("the planner would see a different prompt: {why}");
        self.diverge(i, What::Prompt, message, hist)
    }

    /// The same typed event renders to other text: a pattern changed.
    fn rendering(&self, i: usize, a: &Event, b: &Event) -> Option<Divergence> {
        if a.text == b.text || a.data != b.data || a.form != b.form {
            return None;
        }
        let why = "the same event renders differently now (a line pattern changed)";
        self.diverge(i, What::Prompt, why.into(), self.texts(i))
    }

    /// Other typed content: a completion parsed differently, or other feedback.
    fn content(&self, i: usize, a: &Event, b: &Event) -> Option<Divergence> {
        if a.form == b.form && a.data == b.data && a.silent == b.silent {
            return None;
        }
        let parse = a.plan.is_some() || a.kind == INVALID;
        let (what, message) = if parse {
            let completion = a.plan.as_ref().map(|p| p.completion.as_str()).unwrap_or("");
            (
                What::Parse,
                format!("the completion {completion:?} parses differently"),
            )
        } else {
            (What::Feedback, format!("`{}` feedback differs", a.kind))
        };
        let diff = if a.text != b.text {
            self.texts(i)
        } else {
            let typed = |e: &Event| serde_json::json!({ "kind": e.kind, "form": e.form, "data": e.data, "silent": e.silent });
            unified(&json_lines(&typed(a)), &json_lines(&typed(b)))
        };
        self.diverge(i, what, message, diff)
    }
}

/// A different end: reason or steps (and, with live feedback, success).
/// The outcomes differ in success, end reason or steps (in either mode: a
/// recorded replay recomputes the world, see `RecordedEnv`).
fn outcome_divergence(
    recorded: Option<&Outcome>,
    replayed: Option<&Outcome>,
) -> Option<Divergence> {
    let (a, b) = (recorded?, replayed?);
    let differs = a.reason != b.reason || a.steps != b.steps || a.success != b.success;
    if !differs {
        return None;
    }
    let show = |o: &Outcome| {
        format!(
            "success: {}\nreason: {}\nsteps: {}\n",
            o.success,
            o.reason.name(),
            o.steps
        )
    };
    let said = |o: &Outcome| {
        format!(
            "{} after {} steps ({})",
            o.class().name(),
            o.steps,
            o.reason.name()
        )
    };
    Some(Divergence {
        step: b.steps,
        node: None,
        kind: None,
        what: What::Outcome,
        message: format!("recorded {}, replayed {}", said(a), said(b)),
        diff: unified(&show(a), &show(b)),
    })
}
