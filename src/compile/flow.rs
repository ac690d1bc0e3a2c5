//! Flow ASTs -> the episode graph, with the structural checks: kinds and
//! channels exist, slots are bound, loops are bounded, no statement is
//! unreachable, every path ends. Conditions that only read `channels.*` are
//! folded, so a variant with a channel off has no node for it.

use super::scope::{Scope, Want, check_expr};
use super::{CompiledEnv, CompiledFormat, Compiler};
use crate::env::{HUMAN_CHANNEL, channel_fields, channels};
use crate::error::{Diagnostic, names_hint};
use crate::graph::{EndReason, Graph, Node, Op};
use crate::lang::LangError;
use crate::lang::evaluator::{self, Value};
use crate::lang::expr::Expr;
use crate::lang::flow::{Bound, Name, Stmt, StmtKind, SuffixGroup};
use crate::lang::pattern::SlotType;
use crate::prompt::format::ACTION_KIND;
use crate::source::{ScalarMap, Span};
use crate::spec::Spanned;

type Hole = (usize, usize);

pub(super) struct Lowerer<'a> {
    pub c: &'a Compiler,
    pub fmt: &'a CompiledFormat,
    pub env: &'a CompiledEnv,
    pub feedback: &'a [String],
    pub max_steps: u32,
    pub src: &'a Spanned<String>,
    /// Where each byte of the flow's text is in its file.
    pub map: ScalarMap,
    pub scope: &'a Scope<'a>,
    pub graph: Graph,
    pub diags: Vec<Diagnostic>,
    /// Bounds of the loops around the statement being lowered.
    pub loops: Vec<u32>,
}

/// The most times nested loops may run their innermost body.
pub const MAX_LOOP_RUNS: u64 = 1_000_000;

struct Channels<'a>(&'a [String], &'a [String]);

impl evaluator::Scope for Channels<'_> {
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
        self.map.span(range)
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

    fn all_channels(&self) -> Vec<String> {
        let mut v: Vec<String> = channels(&self.env.vocab)
            .iter()
            .map(|s| s.to_string())
            .collect();
        v.push(HUMAN_CHANNEL.to_string());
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
                let src = &self.fmt.form_source(kind, fi).pattern;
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

    /// A flow condition: names known, and true or false.
    fn check_expr(&mut self, e: &Expr) {
        for err in check_expr(e, self.scope, Want::Condition("a condition")) {
            let d = self.c.lang_diag_s(self.src, err);
            self.diags.push(d);
        }
    }

    /// Lowers a whole flow, then checks that every path ends and every
    /// statement is reachable.
    pub fn lower(&mut self, stmts: &[Stmt]) {
        match self.block(stmts) {
            Some((_, holes)) if !holes.is_empty() && self.diags.is_empty() => {
                let last = stmts.last().map(|s| s.span).unwrap_or((0, 0));
                let e = LangError::new(
                    "the flow can reach its end without an `end` statement",
                    last,
                )
                .hint("finish every path with `end max_steps`, `end stop` or `end goal_reached`");
                let d = self.c.lang_diag_s(self.src, e);
                self.diags.push(d);
            }
            None if self.diags.is_empty() => {
                let d = self
                    .c
                    .diag(
                        self.src.span,
                        "every statement of this flow was switched off by its feedback channels",
                    )
                    .with_hint("check the task's `feedback:` list");
                self.diags.push(d);
            }
            _ => {}
        }
        let reach = self.graph.reachable();
        if let Some(i) = reach.iter().position(|r| !r)
            && self.diags.is_empty()
        {
            let d = self
                .c
                .diag(self.graph.nodes[i].span, "this statement is unreachable")
                .with_hint("no path from the start of the flow gets here");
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

    /// Lowers one statement; returns its entry and the edges that leave it
    /// (`None` when it lowers to nothing: a channel that is off, an error).
    fn stmt(&mut self, s: &Stmt) -> Option<(usize, Vec<Hole>)> {
        match &s.kind {
            StmtKind::Say(n) => self.say(n, s.span),
            StmtKind::Feedback(ch) => self.feedback(ch, s.span),
            StmtKind::AskHuman => self.human(true, s.span),
            StmtKind::ListenHuman => self.human(false, s.span),
            StmtKind::Plan { kind, suffixes } => self.plan(kind, suffixes, s.span),
            StmtKind::Act => {
                if self.fmt.format.roles.action.is_none() {
                    self.err(s.span, format!("`act` executes `{ACTION_KIND}` events, but format `{}` has no `{ACTION_KIND}` kind", self.fmt.format.name), "add an `action` kind with one form per skill");
                }
                Some(self.simple(Op::Act, s.span, "act".into()))
            }
            StmtKind::If { cond, then, els } => self.if_(cond, then, els, s.span),
            StmtKind::Repeat { bound, body } => {
                let n = self.bound(bound, s.span, "repeat")?;
                let l = self.node(
                    Op::Loop { bound: n },
                    2,
                    s.span,
                    format!("repeat at most {n}"),
                );
                self.nested_loop(n, s.span, |this| this.loop_body(l, l, 0, body, s.span))?;
                Some((l, vec![(l, 1)]))
            }
            StmtKind::While { cond, bound, body } => {
                self.check_expr(cond);
                let n = self.bound(bound, s.span, "while")?;
                let l = self.node(Op::Loop { bound: n }, 2, s.span, format!("at most {n}"));
                let b = self.branch(cond, cond.span, format!("while {}", self.text(cond.span)));
                self.graph.nodes[l].next[0] = b;
                self.nested_loop(n, s.span, |this| this.loop_body(l, b, 0, body, s.span))?;
                Some((l, vec![(l, 1), (b, 1)]))
            }
            StmtKind::End { reason, cond } => self.end(reason, cond.as_ref(), s.span),
        }
    }

    /// A statement's source text, whitespace collapsed (for labels).
    fn text(&self, r: (usize, usize)) -> String {
        self.src.value[r.0..r.1]
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// A node with one way out.
    fn simple(&mut self, op: Op, at: (usize, usize), label: String) -> (usize, Vec<Hole>) {
        let i = self.node(op, 1, at, label);
        (i, vec![(i, 0)])
    }

    /// A branch node on `cond`.
    fn branch(&mut self, cond: &Expr, at: (usize, usize), label: String) -> usize {
        let op = Op::Branch {
            cond: cond.clone(),
            text: self.text(cond.span),
        };
        self.node(op, 2, at, label)
    }

    /// Lowers a loop's body inside the loops around it; the product of
    /// their bounds, what the body may run in all, stays within
    /// [`MAX_LOOP_RUNS`].
    fn nested_loop(
        &mut self,
        bound: u32,
        at: (usize, usize),
        body: impl FnOnce(&mut Self) -> Option<()>,
    ) -> Option<()> {
        let runs = self
            .loops
            .iter()
            .fold(u64::from(bound), |p, &b| p.saturating_mul(u64::from(b)));
        if runs > MAX_LOOP_RUNS {
            let bounds: Vec<String> = self
                .loops
                .iter()
                .chain([&bound])
                .map(|b| b.to_string())
                .collect();
            self.err(
                at,
                format!(
                    "these nested loops may run their body {runs} times ({})",
                    bounds.join(" x ")
                ),
                format!("nested bounds multiply; keep their product at most {MAX_LOOP_RUNS}"),
            );
            return None;
        }
        self.loops.push(bound);
        let r = body(self);
        self.loops.pop();
        r
    }

    /// A loop's body, entered from `from.next[edge]` and running back to the head `head`.
    fn loop_body(
        &mut self,
        head: usize,
        from: usize,
        edge: usize,
        body: &[Stmt],
        at: (usize, usize),
    ) -> Option<()> {
        let Some((entry, holes)) = self.block(body) else {
            self.err(
                at,
                "this loop has an empty body",
                "put statements inside `{ ... }`",
            );
            return None;
        };
        self.graph.nodes[from].next[edge] = entry;
        self.patch(&holes, head);
        Some(())
    }

    fn say(&mut self, n: &Name, at: (usize, usize)) -> Option<(usize, Vec<Hole>)> {
        let k = self.kind(n, "the flow says")?;
        let provided: &[&str] = if self.fmt.format.roles.instruction == Some(k) {
            &["instruction"]
        } else {
            &[]
        };
        self.check_bound(k, provided, &format!("say {}", n.name), at);
        Some(self.simple(Op::Say { kind: k }, at, format!("say {}", n.name)))
    }

    fn feedback(&mut self, ch: &Name, at: (usize, usize)) -> Option<(usize, Vec<Hole>)> {
        let Some(fields) = channel_fields(&self.env.vocab, &ch.name) else {
            let valid = channels(&self.env.vocab);
            self.err(
                ch.span,
                format!(
                    "the {} backend has no feedback channel `{}`",
                    self.env.vocab.backend.name(),
                    ch.name
                ),
                names_hint(&ch.name, "channels", &valid),
            );
            return None;
        };
        let fields: Vec<&str> = fields.iter().map(String::as_str).collect();
        if !self.feedback.contains(&ch.name) {
            return None;
        }
        let k = self.kind(ch, "the flow gives feedback as")?;
        self.check_bound(k, &fields, &format!("feedback {}", ch.name), at);
        let op = Op::Feedback {
            channel: ch.name.clone(),
            kind: k,
        };
        Some(self.simple(op, at, format!("feedback {}", ch.name)))
    }

    /// `ask human` (`ask`: true) or `listen human`.
    fn human(&mut self, ask: bool, at: (usize, usize)) -> Option<(usize, Vec<Hole>)> {
        if !self.feedback.iter().any(|f| f == HUMAN_CHANNEL) {
            return None;
        }
        // The kind playing the role (`roles:`, else the conventional name).
        let roles = &self.fmt.format.roles;
        let (stmt, role, kind, field) = if ask {
            ("ask human", "answer", roles.answer, "answer")
        } else {
            (
                "listen human",
                "interjection",
                roles.interjection,
                "utterance",
            )
        };
        let Some(k) = kind else {
            self.err(
                at,
                format!(
                    "`{stmt}` writes the `{role}` role's kind, and format `{}` has none",
                    self.fmt.format.name
                ),
                format!(
                    "add a kind named `{role}`, or name the kind with `roles: {{{role}: KIND}}`"
                ),
            );
            return None;
        };
        self.check_bound(k, &[field], stmt, at);
        let op = if ask {
            Op::AskHuman { kind: k }
        } else {
            Op::ListenHuman { kind: k }
        };
        Some(self.simple(op, at, stmt.into()))
    }

    fn plan(
        &mut self,
        kind: &Name,
        suffixes: &[SuffixGroup],
        at: (usize, usize),
    ) -> Option<(usize, Vec<Hole>)> {
        let k = self.kind(kind, "the flow plans")?;
        self.check_plannable(k, kind);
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
        let op = Op::Plan {
            kind: k,
            suffixes: groups,
        };
        let label = self.text(at);
        Some(self.simple(op, at, label))
    }

    /// A planned kind has a cue that binds only the step, and starts a line.
    fn check_plannable(&mut self, k: usize, kind: &Name) {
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
        let kd = &self.fmt.format.kinds[k];
        if let Some(src) = self.fmt.kind_source(k).cue.clone()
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
    }

    /// `if`: folded when it only reads `channels.*`, else a branch.
    fn if_(
        &mut self,
        cond: &Expr,
        then: &[Stmt],
        els: &[Stmt],
        at: (usize, usize),
    ) -> Option<(usize, Vec<Hole>)> {
        self.check_expr(cond);
        if super::names::is_constant(cond) {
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
        let b = self.branch(cond, at, format!("if {}", self.text(cond.span)));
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

    /// `end REASON` and `end REASON if COND` (`stop if` is the latter).
    fn end(
        &mut self,
        reason: &Name,
        cond: Option<&Expr>,
        at: (usize, usize),
    ) -> Option<(usize, Vec<Hole>)> {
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
        let label = format!("end {}", r.name());
        let Some(c) = cond else {
            let e = self.node(Op::End { reason: r }, 0, at, label);
            return Some((e, vec![]));
        };
        self.check_expr(c);
        let b = self.branch(c, at, format!("if {}", self.text(c.span)));
        let e = self.node(Op::End { reason: r }, 0, at, label);
        self.graph.nodes[b].next[0] = e;
        Some((b, vec![(b, 1)]))
    }
}
