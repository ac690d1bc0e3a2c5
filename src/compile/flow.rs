//! Flow ASTs -> the episode graph, with the structural checks: kinds and
//! channels exist, slots are bound, loops are bounded, no statement is
//! unreachable, every path ends. Conditions that only read `channels.*` are
//! folded, so a variant with a channel off has no node for it.

use super::names::{self, NameScope};
use super::{CompiledEnv, CompiledFormat, Compiler};
use crate::env::{HUMAN_CHANNEL, channel_fields, channels};
use crate::error::{Diagnostic, names_hint};
use crate::graph::{EndReason, Graph, Node, Op};
use crate::lang::LangError;
use crate::lang::evaluator::{self, Scope, Value};
use crate::lang::expr::Expr;
use crate::lang::flow::{Bound, Name, Stmt, StmtKind};
use crate::lang::pattern::SlotType;
use crate::prompt::format::ACTION_KIND;
use crate::source::Span;
use crate::spec::Spanned;

type Hole = (usize, usize);

pub(super) struct Lowerer<'a> {
    pub c: &'a Compiler,
    pub fmt: &'a CompiledFormat,
    pub env: &'a CompiledEnv,
    pub feedback: &'a [String],
    pub max_steps: u32,
    pub src: &'a Spanned<String>,
    pub scope: &'a NameScope<'a>,
    pub graph: Graph,
    pub diags: Vec<Diagnostic>,
}

struct Channels<'a>(&'a [String], &'a [&'static str]);

impl Scope for Channels<'_> {
    fn var(&self, name: &str) -> Option<Value> {
        (name == "channels").then(|| {
            Value::Record(
                self.1
                    .iter()
                    .map(|c| (c.to_string(), Value::Bool(self.0.iter().any(|f| f == c))))
                    .collect(),
            )
        })
    }
    fn call(&mut self, _: &str, _: &[Value]) -> Option<Result<Value, String>> {
        None
    }
}

impl Lowerer<'_> {
    fn span(&self, range: (usize, usize)) -> Span {
        let v = &self.src.value;
        let r = (
            crate::lang::char_offset(v, range.0),
            crate::lang::char_offset(v, range.1),
        );
        self.c.loader.sources.span_in_scalar(self.src.span, v, r)
    }

    fn err(&mut self, range: (usize, usize), msg: impl Into<String>, hint: impl Into<String>) {
        let d = self.c.diag(self.span(range), msg).with_hint(hint);
        self.diags.push(d);
    }

    fn node(&mut self, op: Op, outs: usize, range: (usize, usize), label: String) -> usize {
        let i = self.graph.nodes.len();
        let span = self.span(range);
        self.graph.nodes.push(Node {
            id: format!("n{i}"),
            op,
            next: vec![usize::MAX; outs],
            span,
            label,
        });
        i
    }

    fn patch(&mut self, holes: &[Hole], to: usize) {
        for &(n, slot) in holes {
            self.graph.nodes[n].next[slot] = to;
        }
    }

    fn all_channels(&self) -> Vec<&'static str> {
        let mut v: Vec<&'static str> = channels(self.env.vocab.backend).to_vec();
        v.push(HUMAN_CHANNEL);
        v
    }

    fn kind(&mut self, n: &Name, why: &str) -> Option<usize> {
        match self.fmt.format.kind(&n.name) {
            Some(k) => Some(k),
            None => {
                let valid = self.fmt.format.kind_names();
                let hint = names_hint(&n.name, "kinds", &valid);
                self.err(
                    n.span,
                    format!(
                        "{why} `{}` events, but format `{}` has no `{}` kind",
                        n.name, self.fmt.format.name, n.name
                    ),
                    hint,
                );
                None
            }
        }
    }

    /// Every slot of the kind's forms must be provided by the producer, or be a choice.
    fn check_bound(&mut self, kind: usize, provided: &[&str], producer: &str, at: (usize, usize)) {
        let k = &self.fmt.format.kinds[kind];
        for (fi, form) in k.forms.iter().enumerate() {
            for slot in form.pattern.slots() {
                if matches!(slot.ty, SlotType::Choice(_)) || provided.contains(&slot.name.as_str())
                {
                    continue;
                }
                let src = &self.fmt.form_sources[kind][fi];
                let given = if provided.is_empty() {
                    "nothing".to_string()
                } else {
                    provided
                        .iter()
                        .map(|p| format!("`{p}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                let file = self.c.loader.sources.file(self.src.span.file);
                let (line, _) = file.line_col(self.span(at).start);
                let e = LangError::new(
                    format!("slot `{}` of kind `{}` is never bound", slot.name, k.name),
                    slot.span,
                )
                .hint(format!(
                    "`{producer}` ({}:{line}) gives {given}; {}",
                    file.path.display(),
                    names_hint(&slot.name, "fields", provided)
                ));
                self.diags.push(self.c.lang_diag(src.span, &src.text, e));
            }
        }
    }

    fn check_expr(&mut self, e: &Expr) {
        for err in names::check(e, self.scope) {
            let d = self.c.lang_diag_s(self.src, err);
            self.diags.push(d);
        }
    }

    /// Lowers a block; returns its entry and the edges that leave it.
    pub fn block(&mut self, stmts: &[Stmt]) -> Option<(usize, Vec<Hole>)> {
        let mut entry: Option<usize> = None;
        let mut holes: Vec<Hole> = vec![];
        let mut ended: Option<(usize, usize)> = None;
        for s in stmts {
            if let Some(end) = ended {
                let (line, _) = self
                    .c
                    .loader
                    .sources
                    .file(self.src.span.file)
                    .line_col(self.span(end).start);
                self.err(s.span, "this statement is unreachable", format!("every path before it ends (line {line}); move it before the `end` or remove it"));
                break;
            }
            let Some((e, out)) = self.stmt(s) else {
                continue;
            };
            match entry {
                None => entry = Some(e),
                Some(_) => self.patch(&holes.clone(), e),
            }
            holes = out;
            if holes.is_empty() {
                ended = Some(s.span);
            }
        }
        entry.map(|e| (e, holes))
    }

    fn bound(&mut self, b: &Option<Bound>, at: (usize, usize), what: &str) -> Option<u32> {
        match b {
            None => {
                self.err(
                    at,
                    format!("`{what}` loop has no bound"),
                    "every loop needs one: write `repeat at most N { ... }` or `at most max_steps`",
                );
                None
            }
            Some(Bound::Count(0)) => {
                self.err(
                    at,
                    "a loop bound of 0 never runs its body",
                    "use a bound of at least 1",
                );
                None
            }
            Some(Bound::Count(n)) => Some(*n),
            Some(Bound::Name(n)) if n.name == "max_steps" => Some(self.max_steps),
            Some(Bound::Name(n)) => {
                self.err(
                    n.span,
                    format!("unknown loop bound `{}`", n.name),
                    "write a number or `max_steps`",
                );
                None
            }
        }
    }

    fn stmt(&mut self, s: &Stmt) -> Option<(usize, Vec<Hole>)> {
        let text = |r: (usize, usize)| {
            self.src.value[r.0..r.1]
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
        };
        match &s.kind {
            StmtKind::Say(n) => {
                let k = self.kind(n, "the flow says")?;
                let provided: &[&str] = if n.name == "instruction" {
                    &["instruction"]
                } else {
                    &[]
                };
                self.check_bound(k, provided, &format!("say {}", n.name), s.span);
                let i = self.node(Op::Say { kind: k }, 1, s.span, format!("say {}", n.name));
                Some((i, vec![(i, 0)]))
            }
            StmtKind::Feedback(ch) => {
                let Some(fields) = channel_fields(&self.env.vocab, &ch.name) else {
                    let valid = channels(self.env.vocab.backend);
                    self.err(
                        ch.span,
                        format!(
                            "the {} backend has no feedback channel `{}`",
                            self.env.vocab.backend.name(),
                            ch.name
                        ),
                        names_hint(&ch.name, "channels", valid),
                    );
                    return None;
                };
                let fields: Vec<&str> = fields.iter().map(String::as_str).collect();
                if !self.feedback.contains(&ch.name) {
                    return None;
                }
                let k = self.kind(ch, "the flow gives feedback as")?;
                self.check_bound(k, &fields, &format!("feedback {}", ch.name), s.span);
                let i = self.node(
                    Op::Feedback {
                        channel: ch.name.clone(),
                        kind: k,
                    },
                    1,
                    s.span,
                    format!("feedback {}", ch.name),
                );
                Some((i, vec![(i, 0)]))
            }
            StmtKind::AskHuman | StmtKind::ListenHuman => {
                if !self.feedback.iter().any(|f| f == HUMAN_CHANNEL) {
                    return None;
                }
                let ask = matches!(s.kind, StmtKind::AskHuman);
                let (kname, field) = if ask {
                    ("answer", "answer")
                } else {
                    ("interjection", "utterance")
                };
                let n = Name {
                    name: kname.into(),
                    span: s.span,
                };
                let k = self.kind(
                    &n,
                    if ask {
                        "`ask human` writes"
                    } else {
                        "`listen human` writes"
                    },
                )?;
                self.check_bound(
                    k,
                    &[field],
                    if ask { "ask human" } else { "listen human" },
                    s.span,
                );
                let op = if ask {
                    Op::AskHuman { kind: k }
                } else {
                    Op::ListenHuman { kind: k }
                };
                let i = self.node(
                    op,
                    1,
                    s.span,
                    if ask {
                        "ask human".into()
                    } else {
                        "listen human".into()
                    },
                );
                Some((i, vec![(i, 0)]))
            }
            StmtKind::Plan { kind, suffixes } => {
                let k = self.kind(kind, "the flow plans")?;
                let kd = &self.fmt.format.kinds[k];
                if kd.cue.is_none() {
                    self.err(
                        kind.span,
                        format!(
                            "kind `{}` has no `cue`, so the planner cannot write it",
                            kind.name
                        ),
                        "give the kind a `cue:` (the text the planner continues)",
                    );
                }
                if kd.layout.inline {
                    self.err(
                        kind.span,
                        format!("kind `{}` is inline; a plan starts a line", kind.name),
                        "plan a line kind, and put inline kinds in `( ... )` after it",
                    );
                }
                if let Some(src) = self.fmt.cue_sources[k].clone()
                    && let Some(cue) = &kd.cue
                {
                    for slot in cue.slots() {
                        if slot.name != "step" && !matches!(slot.ty, SlotType::Choice(_)) {
                            let e = LangError::new(
                                format!("cue slot `{}` is never bound", slot.name),
                                slot.span,
                            )
                            .hint("a cue may use `{step:int}` (the step number) and choices");
                            self.diags.push(self.c.lang_diag(src.span, &src.text, e));
                        }
                    }
                }
                let mut groups = vec![];
                for g in suffixes {
                    let mut ks = vec![];
                    for n in &g.kinds {
                        if let Some(sk) = self.kind(n, "the flow plans") {
                            if !self.fmt.format.kinds[sk].layout.inline {
                                self.err(
                                    n.span,
                                    format!(
                                        "`{}` follows a planned line, so it must be an inline kind",
                                        n.name
                                    ),
                                    "set `inline: true` on the kind",
                                );
                            }
                            ks.push(sk);
                        }
                    }
                    groups.push((ks, g.optional));
                }
                let label = text(s.span);
                let i = self.node(
                    Op::Plan {
                        kind: k,
                        suffixes: groups,
                    },
                    1,
                    s.span,
                    label,
                );
                Some((i, vec![(i, 0)]))
            }
            StmtKind::Act => {
                if self.fmt.format.kind(ACTION_KIND).is_none() {
                    self.err(s.span, format!("`act` executes `{ACTION_KIND}` events, but format `{}` has no `{ACTION_KIND}` kind", self.fmt.format.name), "add an `action` kind with one form per skill");
                }
                let i = self.node(Op::Act, 1, s.span, "act".into());
                Some((i, vec![(i, 0)]))
            }
            StmtKind::If { cond, then, els } => {
                self.check_expr(cond);
                if names::is_constant(cond) {
                    let all = self.all_channels();
                    let mut scope = Channels(self.feedback, &all);
                    return match evaluator::eval(cond, &mut scope) {
                        Ok(v) => self.block(if v.truthy() { then } else { els }),
                        Err(e) => {
                            let d = self.c.lang_diag_s(self.src, e);
                            self.diags.push(d);
                            None
                        }
                    };
                }
                let label = format!("if {}", text(cond.span));
                let b = self.node(
                    Op::Branch {
                        cond: cond.clone(),
                        text: text(cond.span),
                    },
                    2,
                    s.span,
                    label,
                );
                let mut out = vec![];
                for (slot, body) in [(0usize, then), (1, els)] {
                    match self.block(body) {
                        Some((e, h)) => {
                            self.graph.nodes[b].next[slot] = e;
                            out.extend(h);
                        }
                        None => out.push((b, slot)),
                    }
                }
                Some((b, out))
            }
            StmtKind::Repeat { bound, body } => {
                let n = self.bound(bound, s.span, "repeat")?;
                let l = self.node(
                    Op::Loop { bound: n },
                    2,
                    s.span,
                    format!("repeat at most {n}"),
                );
                match self.block(body) {
                    Some((e, h)) => {
                        self.graph.nodes[l].next[0] = e;
                        self.patch(&h, l);
                    }
                    None => {
                        self.err(
                            s.span,
                            "this loop has an empty body",
                            "put statements inside `{ ... }`",
                        );
                        return None;
                    }
                }
                Some((l, vec![(l, 1)]))
            }
            StmtKind::While { cond, bound, body } => {
                self.check_expr(cond);
                let n = self.bound(bound, s.span, "while")?;
                let l = self.node(Op::Loop { bound: n }, 2, s.span, format!("at most {n}"));
                let b = self.node(
                    Op::Branch {
                        cond: cond.clone(),
                        text: text(cond.span),
                    },
                    2,
                    cond.span,
                    format!("while {}", text(cond.span)),
                );
                self.graph.nodes[l].next[0] = b;
                match self.block(body) {
                    Some((e, h)) => {
                        self.graph.nodes[b].next[0] = e;
                        self.patch(&h, l);
                    }
                    None => {
                        self.err(
                            s.span,
                            "this loop has an empty body",
                            "put statements inside `{ ... }`",
                        );
                        return None;
                    }
                }
                Some((l, vec![(l, 1), (b, 1)]))
            }
            StmtKind::End { reason, cond } => {
                let Some(r) = EndReason::FLOW
                    .iter()
                    .copied()
                    .find(|r| r.name() == reason.name)
                else {
                    let valid: Vec<&str> = EndReason::FLOW.iter().map(|r| r.name()).collect();
                    self.err(
                        reason.span,
                        format!("`{}` is not an end reason a flow can give", reason.name),
                        names_hint(&reason.name, "reasons", &valid),
                    );
                    return None;
                };
                match cond {
                    None => {
                        let e = self.node(
                            Op::End { reason: r },
                            0,
                            s.span,
                            format!("end {}", r.name()),
                        );
                        Some((e, vec![]))
                    }
                    Some(c) => {
                        self.check_expr(c);
                        let b = self.node(
                            Op::Branch {
                                cond: c.clone(),
                                text: text(c.span),
                            },
                            2,
                            s.span,
                            format!("if {}", text(c.span)),
                        );
                        let e = self.node(
                            Op::End { reason: r },
                            0,
                            s.span,
                            format!("end {}", r.name()),
                        );
                        self.graph.nodes[b].next[0] = e;
                        Some((b, vec![(b, 1)]))
                    }
                }
            }
        }
    }
}
