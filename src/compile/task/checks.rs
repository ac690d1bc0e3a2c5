//! The checks of a task against its env and format: feedback channels,
//! names that read back through the format's lines, the instruction
//! template, `when` guards, the terminal action the flow must handle,
//! sub-goal relations, and actions against the env's skills.

use crate::compile::scope::{Scope, Want, check_expr};
use crate::compile::{CompiledEnv, CompiledFormat, Compiler};
use crate::env::{HUMAN_CHANNEL, channels};
use crate::error::{Diagnostic, names_hint};
use crate::graph::{Graph, Op};
use crate::lang::LangError;
use crate::lang::pattern::{Part, SlotType};
use crate::spec::types::{ArgType, TaskSpec};

impl Compiler {
    /// The feedback channels that are on: each one the backend has, once.
    pub(super) fn feedback_channels(
        &self,
        spec: &TaskSpec,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) -> Vec<String> {
        let mut valid: Vec<&str> = channels(&env.vocab);
        valid.push(HUMAN_CHANNEL);
        let mut feedback: Vec<String> = vec![];
        for ch in &spec.feedback {
            if !valid.contains(&ch.value.as_str()) {
                diags.push(self.loader.unknown_name(
                    ch.span,
                    "feedback channel",
                    &ch.value,
                    &valid,
                ));
            } else if feedback.contains(&ch.value) {
                diags.push(self.diag(ch.span, format!("channel `{}` is listed twice", ch.value)));
            } else {
                feedback.push(ch.value.clone());
            }
        }
        feedback
    }

    /// Every name of the env reads back in the format's lines: none holds
    /// the separator of a list slot (`salt, pepper` would come back as two
    /// names) or the text an inline kind begins with (`[success: no` would
    /// end the line's action early).
    pub(super) fn check_names_read_back(
        &self,
        spec: &TaskSpec,
        format: &CompiledFormat,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) {
        let fmt = &format.format;
        let mut seps: Vec<(String, String, &str)> = vec![];
        let mut marks: Vec<(String, String)> = vec![];
        for k in &fmt.kinds {
            for f in &k.forms {
                for slot in f.pattern.slots() {
                    if let SlotType::List { sep, .. } = &slot.ty
                        && !sep.trim().is_empty()
                    {
                        seps.push((k.name.clone(), slot.name.clone(), sep.as_str()));
                    }
                }
                if k.layout.inline
                    && let Some(Part::Lit(lit)) = f.pattern.parts.first()
                {
                    let lit = lit.trim();
                    if !lit.is_empty() {
                        marks.push((k.name.clone(), lit.to_string()));
                    }
                }
            }
        }
        if seps.is_empty() && marks.is_empty() {
            return;
        }
        let v = &env.vocab;
        let names = v
            .objects
            .keys()
            .chain(v.locations.keys())
            .chain(v.drawers.iter())
            .chain(v.colors.keys());
        let mut found = 0;
        for name in names {
            let why = seps
                .iter()
                .find(|(_, _, sep)| name.contains(*sep))
                .map(|(k, slot, sep)| {
                    format!("holds {sep:?}, the separator of the list `{slot}` of `{k}`: a list of names would read it back as more than one")
                })
                .or_else(|| {
                    marks.iter().find(|(_, m)| name.contains(m.as_str())).map(|(k, m)| {
                        format!("holds {m:?}, which begins the inline `{k}` feedback: a line would read back cut there")
                    })
                });
            if let Some(why) = why {
                found += 1;
                if found <= 5 {
                    diags.push(
                        self.diag(spec.env.span, format!("the env names {name:?}, which {why}"))
                            .with_hint("rename it in the env's vocabulary, or give the format another separator"),
                    );
                }
            }
        }
    }

    /// The instruction template uses only the task's draws and slots, and
    /// filters, tests and macros that exist and end.
    pub(super) fn check_instruction(
        &self,
        spec: &TaskSpec,
        names: &[String],
        diags: &mut Vec<Diagnostic>,
    ) {
        let known: Vec<&str> = names.iter().map(String::as_str).collect();
        self.check_template_vars(&spec.instruction, &known, "slots", diags);
    }

    /// Forms' `when` guards see the fields of their kind's events (every
    /// form's slots: a constant form's guard reads the same event data) and
    /// the flow scope, and are conditions.
    pub(super) fn check_guards(
        &self,
        format: &CompiledFormat,
        scope: &Scope,
        diags: &mut Vec<Diagnostic>,
    ) {
        for (ki, k) in format.format.kinds.iter().enumerate() {
            for (fi, f) in k.forms.iter().enumerate() {
                if let (Some(w), Some(src)) = (&f.when, &format.form_source(ki, fi).when) {
                    let guard = scope.guard(k, fi);
                    for err in check_expr(w, &guard, Want::Condition("`when`")) {
                        diags.push(self.lang_diag_s(src, err));
                    }
                }
            }
        }
    }

    /// The planner can write the terminal action (`done`), but no condition
    /// of the flow names it: the episode would go on to its step bound.
    pub(super) fn warn_unhandled_stop(
        &mut self,
        format: &CompiledFormat,
        env: &CompiledEnv,
        graph: &Graph,
    ) {
        let fmt = &format.format;
        let Some(action) = fmt.roles.action else {
            return;
        };
        let Some(skill) = crate::compile::action::terminal_skill(fmt, &env.spec) else {
            return;
        };
        let forms: Vec<&str> = fmt.kinds[action]
            .forms
            .iter()
            .filter(|f| f.skill == skill)
            .map(|f| f.name.as_str())
            .collect();
        let Some(plan) = graph
            .nodes
            .iter()
            .find(|n| matches!(&n.op, Op::Plan { kind, .. } if *kind == action))
        else {
            return;
        };
        if forms.is_empty() {
            return;
        }
        let mut named = false;
        for n in &graph.nodes {
            if let Op::Branch { cond, .. } = &n.op {
                cond.walk(&mut |e| {
                    if let crate::lang::expr::ExprKind::Lit(crate::lang::expr::Lit::Str(s)) =
                        &e.kind
                        && (forms.contains(&s.as_str()) || *s == skill)
                    {
                        named = true;
                    }
                });
            }
        }
        if !named {
            let d = self
                .diag(
                    plan.span,
                    format!(
                        "the planner can write `{skill}` (form `{}`), but no condition of the flow ends the episode on it",
                        forms[0]
                    ),
                )
                .with_hint(format!(
                    "after the plan, add `stop if {}.form == \"{}\"`; without it the episode runs to its step bound",
                    fmt.kinds[action].name, forms[0]
                ));
            self.warn(d);
        }
    }

    /// Each relation's predicate is `on`, `in`, `at` or a predicate of the
    /// env with two parameters (the scene channel evaluates it).
    pub(super) fn check_relations(
        &self,
        format: &CompiledFormat,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) {
        let builtin = ["on", "in", "at"];
        for (r, span) in format.format.relations.iter().zip(&format.relation_spans) {
            let name = r.predicate.as_str();
            if builtin.contains(&name) {
                continue;
            }
            match env.vocab.predicates.iter().find(|p| p.name == name && p.returns.is_none()) {
                Some(p) if p.params.len() == 2 => {}
                Some(p) => diags.push(
                    self.diag(
                        *span,
                        format!(
                            "relation `{name}` relates `a` and `b`, but env `{}` defines it with {} parameter(s)",
                            env.spec.name,
                            p.params.len()
                        ),
                    )
                    .with_hint("a relation's predicate takes two parameters"),
                ),
                None => {
                    let mut valid: Vec<&str> = builtin.to_vec();
                    valid.extend(env.vocab.predicates.iter().filter(|p| p.params.len() == 2 && p.returns.is_none()).map(|p| p.name.as_str()));
                    diags.push(
                        self.diag(
                            *span,
                            format!("unknown relation predicate `{name}` for env `{}`", env.spec.name),
                        )
                        .with_hint(names_hint(name, "relation predicates", &valid)),
                    );
                }
            }
        }
    }

    /// Every action line of the few-shot prefix passes each skill argument
    /// typed by a kind an object of that kind.
    pub(super) fn check_prefix_kinds(
        &self,
        format: &CompiledFormat,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) {
        let (Some(id), Some(ai)) = (format.prefix_file, format.format.roles.action) else {
            return;
        };
        let fmt = &format.format;
        let text = &self.loader.sources.file(id).text;
        let parsed = crate::prompt::parse::parse_text(fmt, text);
        let mut from = 0;
        for ev in parsed.episodes.iter().flat_map(|e| &e.events) {
            let line = text[from..].find(&ev.text).map(|i| from + i);
            if let Some(at) = line {
                from = at + ev.text.len();
            }
            if fmt.kind(&ev.kind) != Some(ai) {
                continue;
            }
            let forms = &fmt.kinds[ai].forms;
            let form = match &ev.form {
                Some(f) => forms.iter().find(|x| &x.name == f),
                None => forms.first(),
            };
            let Some(args) = form.and_then(|f| env.spec.skills.get(&f.skill)) else {
                continue;
            };
            for (arg, t) in args {
                let (Some(kind), Some(given)) =
                    (&t.kind, ev.data.get(arg).and_then(|v| v.as_str()))
                else {
                    continue;
                };
                let objects = env.vocab.objects.values();
                let named = crate::env::resolve_name(given, objects.map(|o| o.name.as_str()));
                let is = named.and_then(|n| env.vocab.objects[n].kind.as_deref());
                if is == Some(kind.as_str()) {
                    continue;
                }
                let skill = form.map_or("", |f| f.skill.as_str());
                let valid: Vec<&str> = env
                    .vocab
                    .objects
                    .values()
                    .filter(|o| o.kind.as_deref() == Some(kind.as_str()))
                    .map(|o| o.name.as_str())
                    .collect();
                let what = match (named, is) {
                    (Some(_), Some(k)) => format!("a {k}"),
                    (Some(_), None) => "an object of no kind".to_string(),
                    (None, _) => "no object of this env".to_string(),
                };
                let span = match line {
                    Some(at) => {
                        let off = ev.text.find(given).unwrap_or(0);
                        let end = if off == 0 && !ev.text.starts_with(given) {
                            ev.text.len()
                        } else {
                            off + given.len()
                        };
                        crate::source::Span::new(id, at + off, at + end)
                    }
                    None => crate::source::Span::new(id, 0, 0),
                };
                diags.push(
                    self.diag(
                        span,
                        format!(
                            "this prefix line passes `{given}` as argument `{arg}` of skill `{skill}`, which takes a {kind}; `{given}` is {what}"
                        ),
                    )
                    .with_hint(format!("objects of kind {kind}: {}", valid.join(", "))),
                );
            }
        }
    }

    /// The format's action forms must express the env's skills with their arguments.
    pub(super) fn check_actions(
        &self,
        format: &CompiledFormat,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) {
        let Some(ai) = format.format.roles.action else {
            return;
        };
        let skills: Vec<&str> = env.spec.skills.keys().map(String::as_str).collect();
        for (fi, form) in format.format.kinds[ai].forms.iter().enumerate() {
            let src = &format.form_source(ai, fi).pattern;
            let Some(args) = env.spec.skills.get(&form.skill) else {
                let d = self
                    .diag(
                        src.span,
                        format!(
                            "action form `{}` is for skill `{}`, which env `{}` does not have",
                            form.name, form.skill, env.spec.name
                        ),
                    )
                    .with_hint(names_hint(&form.skill, "skills", &skills));
                diags.push(d);
                continue;
            };
            let slots: Vec<_> = form
                .pattern
                .slots()
                .filter(|s| !matches!(s.ty, SlotType::Choice(_)))
                .collect();
            for (arg, ty) in args {
                if !slots.iter().any(|s| &s.name == arg) {
                    let d = self
                        .diag(
                            src.span,
                            format!(
                                "action form `{}` does not write argument `{arg}` of skill `{}`",
                                form.name, form.skill
                            ),
                        )
                        .with_hint(format!("add a slot `{{{arg}:{}}}`", ty.ty.name()));
                    diags.push(d);
                }
            }
            for s in &slots {
                match args.get(&s.name) {
                    None => {
                        let valid: Vec<&str> = args.keys().map(String::as_str).collect();
                        let e = LangError::new(
                            format!(
                                "slot `{}` is not an argument of skill `{}`",
                                s.name, form.skill
                            ),
                            s.span,
                        )
                        .hint(names_hint(&s.name, "arguments", &valid));
                        diags.push(self.lang_diag(src.span, &src.text, e));
                    }
                    Some(want) => {
                        let ok = match (&s.ty, &want.ty) {
                            (SlotType::Str | SlotType::Word, _) => true,
                            (SlotType::Int, ArgType::Int) => true,
                            (SlotType::Named(t), w) => {
                                t == w
                                    || *w == ArgType::Str
                                    || (*w == ArgType::Place
                                        && matches!(t, ArgType::Object | ArgType::Location))
                            }
                            _ => false,
                        };
                        if !ok {
                            let e = LangError::new(
                                format!(
                                    "slot `{}` is {} but skill `{}` takes {}",
                                    s.name,
                                    s.ty.describe(),
                                    form.skill,
                                    want.name()
                                ),
                                s.span,
                            )
                            .hint(format!(
                                "write `{{{}:{}}}`",
                                s.name,
                                want.ty.name()
                            ));
                            diags.push(self.lang_diag(src.span, &src.text, e));
                        }
                    }
                }
            }
        }
    }
}
