//! A symbolic env's declarations, checked against its declared state:
//! every skill has an `actions:` entry and every entry a skill; each
//! precondition is a condition over the world and the skill's typed
//! arguments; each effect names things that exist and `add`/`del` only
//! declared facts, with their arity; the start and the disturbance rules
//! likewise; each channel field is an expression over the world. Other
//! backends may not use these sections.

use super::scope::{Scope, Want, check_expr};
use super::types::{Names, Ty};
use super::{Compiler, key_at, node_at};
use crate::env::symbolic::{ActionModel, Model, holes};
use crate::env::{Vocab, WORLD_FUNCTIONS, is_world_var, kind_functions};
use crate::error::{Diagnostic, names_hint};
use crate::lang::LangError;
use crate::lang::effect::{self, Effect};
use crate::lang::expr::{CmpOp, Expr, ExprKind, Lit};
use crate::source::Span;
use crate::spec::Spanned;
use crate::spec::types::{ActionSpec, ArgType, Backend, EnvSpec, SkillArg};
use crate::spec::yaml::Node;
use std::collections::HashMap;

/// Most values one number's range may have (the grounded planner gives
/// each number one variable with one value per integer of its range).
pub const MAX_NUMBER_RANGE: i64 = 1000;

impl Compiler {
    /// A skill's `fails` reasons: conditions checked as preconditions are,
    /// and every `{name}` hole an argument, `held` or `robot`.
    fn fail_cases(
        &self,
        skill: &str,
        a: &ActionSpec,
        node: &Node,
        params: &[(String, ArgType)],
        scope: &Scope<'_>,
        diags: &mut Vec<Diagnostic>,
    ) -> Vec<(Option<Expr>, String)> {
        let written = node_at(node, &["actions", skill, "fails"])
            .map(|n| n.span)
            .unwrap_or(node.span);
        let mut names: Vec<&str> = params.iter().map(|(p, _)| p.as_str()).collect();
        names.extend(["held", "robot"]);
        let mut out = vec![];
        for case in &a.fails.0 {
            let when = case
                .when
                .as_ref()
                .and_then(|c| self.condition(c, scope, "a `fails` condition", diags));
            let span = if case.whole { written } else { case.says.span };
            let what = "`fails` names nothing this skill knows";
            self.check_holes(&case.says.value, span, &names, what, diags);
            out.push((when, case.says.value.clone()));
        }
        out
    }

    /// Every `{name}` hole of a text the env says is one of `names`
    /// (`what` ends the message: "`{x}` in ...").
    fn check_holes(
        &self,
        text: &str,
        span: Span,
        names: &[&str],
        what: &str,
        diags: &mut Vec<Diagnostic>,
    ) {
        for hole in holes(text) {
            if !names.contains(&hole.as_str()) {
                diags.push(
                    self.diag(span, format!("`{{{hole}}}` in {what}"))
                        .with_hint(names_hint(&hole, "names", names)),
                );
            }
        }
    }

    /// A symbolic env's compiled model; for other backends, errors for any
    /// symbolic section they use.
    pub(super) fn symbolic_model(
        &self,
        spec: &EnvSpec,
        node: &Node,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Model> {
        if spec.backend != Backend::Symbolic {
            self.refuse_symbolic_sections(spec, node, diags);
            return None;
        }
        let mut model = Model {
            ties_across_skills: spec.planning.ties == crate::spec::types::Ties::AcrossSkills,
            ..Model::default()
        };
        self.check_fact_names(spec, node, vocab, diags);
        let skill_names: Vec<&str> = spec.skills.keys().map(String::as_str).collect();
        for (skill, args) in &spec.skills {
            if !spec.actions.contains_key(skill) && !crate::env::is_terminal_skill(skill) {
                let span = key_at(node, &["skills", skill])
                    .map(|n| n.span)
                    .unwrap_or(node.span);
                diags.push(
                    self.diag(span, format!("skill `{skill}` has no declaration: a symbolic env says what each skill does"))
                        .with_hint(format!("add `actions: {{{skill}: {{pre: \"...\", effects: [\"...\"]}}}}`")),
                );
            }
            self.check_arg_kinds(skill, args, node, vocab, diags);
        }
        for (skill, a) in &spec.actions {
            let Some(args) = spec.skills.get(skill) else {
                let span = key_at(node, &["actions", skill])
                    .map(|n| n.span)
                    .unwrap_or(node.span);
                diags.push(
                    self.diag(
                        span,
                        format!("`actions` declares `{skill}`, which is not a skill of this env"),
                    )
                    .with_hint(names_hint(skill, "skills", &skill_names)),
                );
                continue;
            };
            let params: Vec<(String, ArgType)> =
                args.iter().map(|(k, t)| (k.clone(), t.ty)).collect();
            let scope = world_scope(vocab, spec).with_params(&params);
            let pre = a
                .pre
                .as_ref()
                .and_then(|p| self.condition(p, &scope, "a precondition", diags));
            let effects = self.effects(&a.effects, &scope, vocab, pre.as_ref(), diags);
            let fails = self.fail_cases(skill, a, node, &params, &scope, diags);
            model.actions.insert(
                skill.clone(),
                ActionModel::new(
                    args.iter().map(|(k, t)| (k.clone(), t.clone())).collect(),
                    pre,
                    effects,
                    fails,
                ),
            );
        }
        let world = world_scope(vocab, spec);
        model.start = self.effects(&spec.start, &world, vocab, None, diags);
        for (i, d) in spec.policy.disturbances.iter().enumerate() {
            if d.event.is_some() {
                continue;
            }
            // A rule sees the arguments every skill it follows has.
            let after: Vec<&String> = if d.after.is_empty() {
                spec.skills.keys().collect()
            } else {
                d.after.iter().collect()
            };
            let mut common: Vec<(String, ArgType)> = vec![];
            if let Some(first) = after.first().and_then(|s| spec.skills.get(*s)) {
                for (k, t) in first {
                    if after
                        .iter()
                        .all(|s| spec.skills.get(*s).is_some_and(|a| a.get(k) == Some(t)))
                    {
                        common.push((k.clone(), t.ty));
                    }
                }
            }
            let scope = world_scope(vocab, spec).with_params(&common);
            if let Some(says) = &d.says {
                let mut names: Vec<&str> = common.iter().map(|(p, _)| p.as_str()).collect();
                names.extend(["held", "robot"]);
                let what = "a rule's `says` names nothing the rule knows (only the arguments every skill in `after` has, `held` and `robot`)";
                self.check_holes(&says.value, says.span, &names, what, diags);
            }
            let when = d
                .when
                .as_ref()
                .and_then(|w| self.condition(w, &scope, "a rule's `when`", diags));
            let effects = self.effects(&d.effects, &scope, vocab, when.as_ref(), diags);
            if d.effects.is_empty() {
                let span = node_at(node, &["policy", "disturbances"])
                    .map(|n| n.span)
                    .unwrap_or(node.span);
                diags.push(
                    self.diag(span, "a disturbance needs an `event` (drop_held, move_object, knock_object) or `effects`")
                        .with_hint("a rule: `{after: [go_to], rate: 0.1, when: \"...\", effects: [\"...\"], says: \"...\"}`"),
                );
            }
            model.rules.push((i, when, effects));
        }
        for (channel, fields) in &spec.perception.channels {
            if matches!(channel.as_str(), "success" | "scene" | "human") {
                let span = key_at(node, &["perception", "channels", channel])
                    .map(|n| n.span)
                    .unwrap_or(node.span);
                diags.push(self.diag(
                    span,
                    format!("channel `{channel}` is built in: name yours differently"),
                ));
                continue;
            }
            let mut out = vec![];
            for (field, e) in fields {
                if let Some(x) = self.value(e, &world, diags) {
                    out.push((field.clone(), x));
                }
            }
            model.channels.insert(channel.clone(), out);
        }
        Some(model)
    }

    /// Facts and numbers have new names and parameters that name things
    /// (a fact is true or false of names; an integer is a number's value,
    /// not a fact's argument); a number's range is a range.
    fn check_fact_names(
        &self,
        spec: &EnvSpec,
        node: &Node,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) {
        let naming = [
            ArgType::Object,
            ArgType::Location,
            ArgType::Place,
            ArgType::Drawer,
            ArgType::Color,
        ];
        let params = spec
            .facts
            .iter()
            .map(|(n, p)| ("facts", n, p))
            .chain(spec.numbers.iter().map(|(n, d)| ("numbers", n, &d.params)));
        for (section, name, ps) in params {
            for (param, t) in ps {
                if naming.contains(t) {
                    continue;
                }
                let span = node_at(node, &[section, name, param])
                    .or_else(|| node_at(node, &[section, name, "params", param]))
                    .map(|n| n.span)
                    .unwrap_or(node.span);
                let what = if section == "facts" { "fact" } else { "number" };
                diags.push(
                    self.diag(
                        span,
                        format!(
                            "parameter `{param}` of {what} `{name}` is typed `{}`: {what} parameters name things (object, location, place, drawer, color)",
                            t.name()
                        ),
                    )
                    .with_hint(if t == &ArgType::Int {
                        format!("an integer that changes is a number: `numbers: {{{name}: {{range: [0, 10]}}}}`, read as `{name}`, changed by `set {name} to {name} + 1`")
                    } else {
                        "type it object, location, place, drawer or color".to_string()
                    }),
                );
            }
        }
        for (name, d) in &spec.numbers {
            let [lo, hi] = d.range.value;
            if lo > hi || hi - lo > MAX_NUMBER_RANGE {
                diags.push(
                    self.diag(
                        d.range.span,
                        format!(
                            "number `{name}` has the range {lo}..{hi}: it needs a low end at most its high end, and at most {} values",
                            MAX_NUMBER_RANGE + 1
                        ),
                    )
                    .with_hint("write `range: [LOW, HIGH]`, e.g. `range: [0, 10]`"),
                );
            }
        }
        let names = spec
            .facts
            .keys()
            .map(|n| ("fact", "facts", n))
            .chain(spec.numbers.keys().map(|n| ("number", "numbers", n)))
            .chain(
                vocab
                    .attributes
                    .iter()
                    .map(|n| ("attribute", "attributes", n)),
            );
        for (what, section, name) in names {
            let clash = WORLD_FUNCTIONS.iter().any(|f| f.name == name)
                || vocab.predicates.iter().any(|p| &p.name == name)
                || kind_functions(vocab).contains(name)
                || is_world_var(vocab, name)
                || (what != "fact" && vocab.facts.contains_key(name))
                || (what == "attribute" && vocab.numbers.contains_key(name));
            let ident = name
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            if clash || !ident {
                let span = if what == "attribute" {
                    attribute_at(spec, node, name)
                } else {
                    key_at(node, &[section, name]).map(|n| n.span)
                }
                .unwrap_or(node.span);
                diags.push(
                    self.diag(
                        span,
                        if clash {
                            format!("{what} `{name}` has the name of a built-in function, a predicate, a fact or a world name")
                        } else {
                            format!("{what} `{name}` is not a name the expression language can call")
                        },
                    )
                    .with_hint(format!("name {section} with letters, digits and `_`, unlike anything built in")),
                );
            }
        }
    }

    /// Symbolic sections in an env of another backend.
    /// Every kind a skill argument is typed by is a kind of the vocabulary.
    fn check_arg_kinds(
        &self,
        skill: &str,
        args: &indexmap::IndexMap<String, SkillArg>,
        node: &Node,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) {
        for (arg, t) in args {
            let Some(kind) = &t.kind else { continue };
            if vocab.kinds.contains_key(kind) {
                continue;
            }
            let span = node_at(node, &["skills", skill, arg])
                .map(|n| n.span)
                .unwrap_or(node.span);
            let mut valid: Vec<&str> = SkillArg::TYPES.iter().map(|t| t.name()).collect();
            valid.extend(vocab.kinds.keys().map(String::as_str));
            diags.push(
                self.diag(
                    span,
                    format!(
                        "argument `{arg}` of skill `{skill}` is typed `{kind}`, which is neither an argument type nor a kind of the vocabulary"
                    ),
                )
                .with_hint(names_hint(kind, "types and kinds", &valid)),
            );
        }
    }

    fn refuse_symbolic_sections(&self, spec: &EnvSpec, node: &Node, diags: &mut Vec<Diagnostic>) {
        let used = [
            ("facts", !spec.facts.is_empty()),
            ("numbers", !spec.numbers.is_empty()),
            ("actions", !spec.actions.is_empty()),
            ("start", !spec.start.is_empty()),
            ("planning", key_at(node, &["planning"]).is_some()),
        ];
        for (key, is_used) in used {
            if is_used {
                let span = key_at(node, &[key]).map(|n| n.span).unwrap_or(node.span);
                diags.push(
                    self.diag(
                        span,
                        format!(
                            "`{key}` is for symbolic envs; this one's backend is {}",
                            spec.backend.name()
                        ),
                    )
                    .with_hint("set `backend: symbolic` to declare the env's state and skills"),
                );
            }
        }
        let v = &spec.vocabulary;
        if let Some(a) = v
            .kinds
            .values()
            .flat_map(|k| k.attributes.keys())
            .chain(v.objects.values().flat_map(|o| o.attributes.keys()))
            .next()
        {
            diags.push(
                self.diag(
                    attribute_at(spec, node, a).unwrap_or(node.span),
                    format!(
                        "attributes (`{a}`) are for symbolic envs; this one's backend is {}",
                        spec.backend.name()
                    ),
                )
                .with_hint("set `backend: symbolic` to declare the env's state and skills"),
            );
        }
        for (skill, args) in &spec.skills {
            for (arg, t) in args {
                let Some(kind) = &t.kind else { continue };
                let span = node_at(node, &["skills", skill, arg])
                    .map(|n| n.span)
                    .unwrap_or(node.span);
                let valid: Vec<&str> = SkillArg::TYPES.iter().map(|t| t.name()).collect();
                diags.push(
                    self.diag(
                        span,
                        format!(
                            "argument `{arg}` of skill `{skill}` is typed `{kind}`: arguments typed by a kind are for symbolic envs; this one's backend is {}",
                            spec.backend.name()
                        ),
                    )
                    .with_hint(names_hint(kind, "argument types", &valid)),
                );
            }
        }
        if !spec.perception.channels.is_empty() {
            let span = key_at(node, &["perception", "channels"])
                .map(|n| n.span)
                .unwrap_or(node.span);
            diags.push(self.diag(
                span,
                format!(
                    "declared channels are for symbolic envs; the {} backend has its own",
                    spec.backend.name()
                ),
            ));
        }
        for d in &spec.policy.disturbances {
            if d.event.is_none() || d.when.is_some() || !d.effects.is_empty() {
                let span = node_at(node, &["policy", "disturbances"])
                    .map(|n| n.span)
                    .unwrap_or(node.span);
                diags.push(
                    self.diag(span, format!("disturbance rules (`when`, `effects`) are for symbolic envs; the {} backend takes an `event`", spec.backend.name()))
                        .with_hint("use `event: drop_held`, `move_object` or `knock_object`"),
                );
            }
        }
    }

    /// An expression parsed and checked; `None` (and diagnostics) if it
    /// does not parse or check.
    fn checked(
        &self,
        s: &Spanned<String>,
        scope: &Scope,
        want: Want,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Expr> {
        let before = diags.len();
        let e = self.checked_expr(s, scope, want, diags)?;
        (diags.len() == before).then_some(e)
    }

    fn condition(
        &self,
        s: &Spanned<String>,
        scope: &Scope,
        what: &str,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Expr> {
        self.checked(s, scope, Want::Condition(what), diags)
    }

    fn value(
        &self,
        s: &Spanned<String>,
        scope: &Scope,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Expr> {
        self.checked(s, scope, Want::Value, diags)
    }

    /// A list of effects, parsed and checked; `guard` is the condition
    /// that holds when they start (a precondition, a rule's `when`), which
    /// may bound what a `set` writes.
    fn effects(
        &self,
        list: &[Spanned<String>],
        scope: &Scope,
        vocab: &Vocab,
        guard: Option<&Expr>,
        diags: &mut Vec<Diagnostic>,
    ) -> Vec<Effect> {
        let mut bounds = Bounds {
            derived: vocab.predicates.iter().map(|p| p.name.clone()).collect(),
            ..Bounds::default()
        };
        if let Some(g) = guard {
            bounds.add(g);
        }
        let mut out = vec![];
        for s in list {
            let before = diags.len();
            let Some(e) = self.effect(s, scope, vocab, diags) else {
                bounds.changed(None);
                continue;
            };
            if diags.len() == before {
                let mut errs = vec![];
                check_set_bounds(&e, &s.value, vocab, &mut bounds, &mut errs);
                diags.extend(errs.into_iter().map(|x| self.lang_diag_s(s, x)));
            }
            out.push(e);
        }
        out
    }

    /// An effect, parsed and checked.
    fn effect(
        &self,
        s: &Spanned<String>,
        scope: &Scope,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Effect> {
        let e = match effect::parse(&s.value) {
            Ok(e) => e,
            Err(e) => {
                diags.push(self.lang_diag_s(s, e.hint("an effect is `hold X`, `put X on|in|at P`, `robot at L`, `add fact(...)`, `del fact(...)`, `set number to VALUE` or `when COND: EFFECT`")));
                return None;
            }
        };
        let mut errs = vec![];
        check_effect(&e, scope, vocab, &mut errs);
        if errs.is_empty() {
            check_first_operands(&e, &s.value, vocab, &mut vec![], &mut errs);
        }
        let ok = errs.is_empty();
        diags.extend(errs.into_iter().map(|x| self.lang_diag_s(s, x)));
        ok.then_some(e)
    }
}

fn check_effect(e: &Effect, scope: &Scope, vocab: &Vocab, errs: &mut Vec<LangError>) {
    match e {
        Effect::Add(f) | Effect::Del(f) => {
            let what = if matches!(e, Effect::Add(_)) {
                "add"
            } else {
                "del"
            };
            match vocab.facts.get(&f.name) {
                None if vocab.numbers.contains_key(&f.name) => {
                    errs.push(
                        LangError::new(
                            format!("`{what}` names `{}`, which is a number, not a fact", f.name),
                            f.span,
                        )
                        .hint(format!("give it a value: `set {} to ...`", f.name)),
                    );
                }
                None => {
                    let valid: Vec<&str> = vocab.facts.keys().map(String::as_str).collect();
                    errs.push(
                        LangError::new(
                            format!("`{what}` names `{}`, which is not a declared fact", f.name),
                            f.span,
                        )
                        .hint(if valid.is_empty() {
                            "declare it under `facts:` (name -> typed parameters)".to_string()
                        } else {
                            names_hint(&f.name, "facts", &valid)
                        }),
                    );
                }
                Some(params) if params.len() != f.args.len() => errs.push(LangError::new(
                    format!(
                        "fact `{}` takes {} argument{}, found {}",
                        f.name,
                        params.len(),
                        if params.len() == 1 { "" } else { "s" },
                        f.args.len()
                    ),
                    f.span,
                )),
                Some(_) => {}
            }
            for a in &f.args {
                errs.extend(check_expr(a, scope, Want::Value));
            }
        }
        Effect::Set(f, value) => {
            match vocab.numbers.get(&f.name) {
                None => {
                    let valid: Vec<&str> = vocab.numbers.keys().map(String::as_str).collect();
                    errs.push(
                        LangError::new(
                            format!("`set` names `{}`, which is not a declared number", f.name),
                            f.span,
                        )
                        .hint(if vocab.facts.contains_key(&f.name) {
                            format!("`{}` is a fact (true or false): `add` or `del` it", f.name)
                        } else if valid.is_empty() {
                            "declare it under `numbers:` (name -> `{range: [LOW, HIGH]}`)"
                                .to_string()
                        } else {
                            names_hint(&f.name, "numbers", &valid)
                        }),
                    );
                }
                Some(d) if d.params.len() != f.args.len() => errs.push(LangError::new(
                    format!(
                        "number `{}` takes {} argument{}, found {}",
                        f.name,
                        d.params.len(),
                        if d.params.len() == 1 { "" } else { "s" },
                        f.args.len()
                    ),
                    f.span,
                )),
                Some(_) => {}
            }
            for a in &f.args {
                errs.extend(check_expr(a, scope, Want::Value));
            }
            let found = check_expr(value, scope, Want::Value);
            if found.is_empty() {
                let t = scope.infer(value, &mut vec![]);
                if t != Ty::Int {
                    errs.push(
                        LangError::new(
                            format!(
                                "`set {}` needs an integer, but this is {}",
                                f.name,
                                ty_words(&t)
                            ),
                            value.span,
                        )
                        .hint("a number's value is built from integers, numbers, `count(...)` and `+` / `-`"),
                    );
                }
            }
            errs.extend(found);
        }
        Effect::When(c, then) => {
            errs.extend(check_expr(c, scope, Want::Condition("an effect's `when`")));
            check_effect(then, scope, vocab, errs);
        }
        other => {
            for x in effect::operands(other) {
                errs.extend(check_expr(x, scope, Want::Value));
            }
        }
    }
}

/// An effect needs names: a `first(...)` operand (none for an empty list)
/// or a call of a derived function whose value may be none (one that
/// returns a name) must be guarded by an enclosing `when X != none:` of
/// the same text, so no effect fails at run time on a missing name.
/// `guards` are the enclosing `when` conditions' `!= none` operands, as
/// written.
fn check_first_operands(
    e: &Effect,
    src: &str,
    vocab: &Vocab,
    guards: &mut Vec<String>,
    errs: &mut Vec<LangError>,
) {
    // The function an operand calls whose value may be none, and why.
    let maybe_none = |x: &Expr| -> Option<String> {
        let (f, arity) = match &x.kind {
            ExprKind::Call(f, args) => (f, args.len()),
            ExprKind::Field(_, f) => (f, 1),
            ExprKind::Var(f) => (f, 0),
            _ => return None,
        };
        if f == "first" && arity == 1 {
            return Some("`first` is none when its list is empty".into());
        }
        let r = vocab.defined(f, arity)?.returns?;
        r.may_be_none().then(|| {
            format!(
                "function `{f}` returns {}, which is none when there is no such thing",
                r.describe()
            )
        })
    };
    let text = |x: &Expr| -> String {
        src.get(x.span.0..x.span.1)
            .unwrap_or("")
            .split_whitespace()
            .collect()
    };
    match e {
        Effect::When(c, then) => {
            let conjuncts: Vec<&Expr> = match &c.kind {
                ExprKind::And(items) => items.iter().collect(),
                _ => vec![c],
            };
            let n = guards.len();
            for k in conjuncts {
                if let ExprKind::Cmp(CmpOp::Ne, a, b) = &k.kind {
                    match (&a.kind, &b.kind) {
                        (_, ExprKind::Lit(Lit::None)) => guards.push(text(a)),
                        (ExprKind::Lit(Lit::None), _) => guards.push(text(b)),
                        _ => {}
                    }
                }
            }
            check_first_operands(then, src, vocab, guards, errs);
            guards.truncate(n);
        }
        other => {
            for x in effect::operands(other) {
                if let Some(why) = maybe_none(x)
                    && !guards.contains(&text(x))
                {
                    let written = src.get(x.span.0..x.span.1).unwrap_or("first(...)");
                    errs.push(
                        LangError::new(format!("an effect needs a name here, and {why}"), x.span)
                        .hint(format!(
                            "guard it: `when {written} != none: ...`, or bind a skill argument with `{written}` in the precondition"
                        )),
                    );
                }
            }
        }
    }
}

/// What a symbolic env's expressions see: the world, its predicates and
/// facts (arguments are added per skill or rule).
fn world_scope<'v>(vocab: &'v Vocab, spec: &EnvSpec) -> Scope<'v> {
    Scope::world(vocab, spec.skills.keys().cloned().collect())
}

/// Where an attribute is first written (a kind's, else an object's).
fn attribute_at(spec: &EnvSpec, node: &Node, name: &str) -> Option<Span> {
    let v = &spec.vocabulary;
    v.kinds
        .iter()
        .find(|(_, k)| k.attributes.contains_key(name))
        .and_then(|(k, _)| key_at(node, &["vocabulary", "kinds", k, "attributes", name]))
        .or_else(|| {
            v.objects
                .iter()
                .find(|(_, o)| o.attributes.contains_key(name))
                .and_then(|(o, _)| key_at(node, &["vocabulary", "objects", o, "attributes", name]))
        })
        .map(|n| n.span)
}

/// An integer's type in words, for messages.
fn ty_words(t: &Ty) -> &'static str {
    match t {
        Ty::Bool => "a condition",
        Ty::Int => "an integer",
        Ty::Num => "a number that need not be whole",
        Ty::Text(Some(Names::Object)) => "an object",
        Ty::Text(Some(Names::Location)) => "a location",
        Ty::Text(_) => "a name or text",
        Ty::List(_) => "a list",
        Ty::Record(_) => "a record",
        Ty::None => "none",
        Ty::Any => "a value whose type check cannot know",
    }
}

/// What the conditions that hold before an effect say about integer
/// expressions: the expression's canonical text -> the lowest and highest
/// value it can have (`None`: unbounded that way).
#[derive(Default)]
struct Bounds {
    known: Vec<(String, Option<i64>, Option<i64>)>,
    /// The env's predicates and derived functions: a guard that calls one
    /// may read any number, so any `set` ends it.
    derived: Vec<String>,
}

impl Bounds {
    /// Adds what a condition's conjuncts `X < k`, `X <= k`, `X > k`,
    /// `X >= k`, `X == k` (or `k < X`, ...) say about `X`.
    fn add(&mut self, c: &Expr) {
        match &c.kind {
            ExprKind::And(items) => items.iter().for_each(|i| self.add(i)),
            ExprKind::Cmp(op, a, b) => {
                let (x, k, op) = match (&a.kind, &b.kind) {
                    (_, ExprKind::Lit(Lit::Int(k))) => (a, *k, *op),
                    (ExprKind::Lit(Lit::Int(k)), _) => (
                        b,
                        *k,
                        match op {
                            CmpOp::Lt => CmpOp::Gt,
                            CmpOp::Le => CmpOp::Ge,
                            CmpOp::Gt => CmpOp::Lt,
                            CmpOp::Ge => CmpOp::Le,
                            o => *o,
                        },
                    ),
                    _ => return,
                };
                let (lo, hi) = match op {
                    CmpOp::Lt => (None, k.checked_sub(1)),
                    CmpOp::Le => (None, Some(k)),
                    CmpOp::Gt => (k.checked_add(1), None),
                    CmpOp::Ge => (Some(k), None),
                    CmpOp::Eq => (Some(k), Some(k)),
                    _ => return,
                };
                if let Some(text) = canon(x) {
                    self.known.push((text, lo, hi));
                }
            }
            _ => {}
        }
    }

    /// An effect changed the state: what it may have changed is no longer
    /// bounded (`Some(n)`: only the number `n` changed; `None`: anything).
    fn changed(&mut self, number: Option<&str>) {
        match number {
            None => self.known.clear(),
            Some(n) => {
                let derived = &self.derived;
                self.known
                    .retain(|(t, _, _)| !mentions(t, n) && !derived.iter().any(|d| mentions(t, d)))
            }
        }
    }

    /// The bounds of an expression's canonical text.
    fn of(&self, text: &str) -> (Option<i64>, Option<i64>) {
        let mut out: (Option<i64>, Option<i64>) = (None, None);
        for (t, lo, hi) in &self.known {
            if t == text {
                out.0 = out.0.max(*lo);
                out.1 = match (out.1, hi) {
                    (Some(a), Some(b)) => Some(a.min(*b)),
                    (a, b) => a.or(*b),
                };
            }
        }
        out
    }
}

/// Whether a canonical text names `n` (as a whole identifier).
fn mentions(text: &str, n: &str) -> bool {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .any(|w| w == n)
}

/// An integer expression's canonical text (names, calls, fields and
/// literals; `None` for anything else), so a guard and an effect written
/// differently (spaces, quotes) still match.
fn canon(e: &Expr) -> Option<String> {
    Some(match &e.kind {
        ExprKind::Var(n) => n.clone(),
        ExprKind::Lit(Lit::Int(i)) => i.to_string(),
        ExprKind::Lit(Lit::Str(s)) => format!("'{}'", s.to_ascii_lowercase()),
        ExprKind::Lit(Lit::None) => "none".into(),
        ExprKind::Field(b, f) => format!("{}.{f}", canon(b)?),
        ExprKind::Call(n, args) => format!(
            "{n}({})",
            args.iter()
                .map(canon)
                .collect::<Option<Vec<_>>>()?
                .join(",")
        ),
        _ => return None,
    })
}

/// The lowest and highest value an integer expression can have, given
/// what `bounds` knows and the declared numbers' ranges.
fn interval(e: &Expr, vocab: &Vocab, bounds: &Bounds) -> (Option<i64>, Option<i64>) {
    interval_in(e, vocab, bounds, &mut HashMap::new())
}

/// A range: the lowest and highest value (`None`: unbounded that way).
type Range = (Option<i64>, Option<i64>);

/// [`interval`], with the ranges of the derived functions' definitions
/// found so far (each function's once; one being found is unbounded, so
/// a recursive definition `check` refuses elsewhere still ends).
fn interval_in(
    e: &Expr,
    vocab: &Vocab,
    bounds: &Bounds,
    functions: &mut HashMap<String, Range>,
) -> Range {
    use crate::lang::expr::ArithOp;
    match &e.kind {
        ExprKind::Lit(Lit::Int(k)) => (Some(*k), Some(*k)),
        ExprKind::Arith(op, a, b) => {
            let (x, y) = (
                interval_in(a, vocab, bounds, functions),
                interval_in(b, vocab, bounds, functions),
            );
            let f = |p: Option<i64>, q: Option<i64>, add: bool| match (p, q) {
                (Some(p), Some(q)) => {
                    if add {
                        p.checked_add(q)
                    } else {
                        p.checked_sub(q)
                    }
                }
                _ => None,
            };
            match op {
                ArithOp::Add => (f(x.0, y.0, true), f(x.1, y.1, true)),
                ArithOp::Sub => (f(x.0, y.1, false), f(x.1, y.0, false)),
            }
        }
        _ => {
            let declared = match &e.kind {
                ExprKind::Var(n) if vocab.numbers.contains_key(n) => vocab
                    .numbers
                    .get(n)
                    .filter(|d| d.params.is_empty())
                    .map(|d| (Some(d.lo), Some(d.hi))),
                ExprKind::Call(n, args)
                    if matches!(n.as_str(), "count" | "len") && args.len() == 1 =>
                {
                    Some((Some(0), None))
                }
                ExprKind::Call(n, args) if vocab.numbers.contains_key(n) => vocab
                    .numbers
                    .get(n)
                    .filter(|d| d.params.len() == args.len())
                    .map(|d| (Some(d.lo), Some(d.hi))),
                // A derived integer: its definition's range, wherever it
                // is called (what holds where it is called bounds it below).
                ExprKind::Call(n, args) => function_range(n, args.len(), vocab, functions),
                ExprKind::Var(n) => function_range(n, 0, vocab, functions),
                _ => None,
            }
            .unwrap_or((None, None));
            let guarded = canon(e).map_or((None, None), |t| bounds.of(&t));
            (
                declared.0.max(guarded.0),
                match (declared.1, guarded.1) {
                    (Some(a), Some(b)) => Some(a.min(b)),
                    (a, b) => a.or(b),
                },
            )
        }
    }
}

/// The range of a derived integer function's definition, if `n` is one.
fn function_range(
    n: &str,
    arity: usize,
    vocab: &Vocab,
    functions: &mut HashMap<String, Range>,
) -> Option<Range> {
    let f = vocab
        .defined(n, arity)
        .filter(|p| p.returns == Some(crate::env::Returns::One(ArgType::Int)))?;
    if let Some(r) = functions.get(n) {
        return Some(*r);
    }
    functions.insert(n.to_string(), (None, None));
    let r = interval_in(&f.body, vocab, &Bounds::default(), functions);
    functions.insert(n.to_string(), r);
    Some(r)
}

/// The guard that keeps `X + k` (`X - k`) within `lo..hi`, for a hint.
fn guard_for(value: &Expr, src: &str, lo: i64, hi: i64, below: bool) -> Option<String> {
    use crate::lang::expr::ArithOp;
    let ExprKind::Arith(op, a, b) = &value.kind else {
        return None;
    };
    let ExprKind::Lit(Lit::Int(k)) = b.kind else {
        return None;
    };
    let x = src.get(a.span.0..a.span.1)?;
    let up = (*op == ArithOp::Add) == (k >= 0);
    let k = k.checked_abs()?;
    Some(match (up, below) {
        (true, false) if k == 1 => format!("{x} < {hi}"),
        (true, false) => format!("{x} <= {}", hi.checked_sub(k)?),
        (false, true) if k == 1 => format!("{x} > {lo}"),
        (false, true) => format!("{x} >= {}", lo.checked_add(k)?),
        _ => return None,
    })
}

/// The one number an effect changes (`None`: it may change anything).
fn changed_number(e: &Effect) -> Option<&str> {
    match e {
        Effect::Set(f, _) => Some(&f.name),
        Effect::When(_, then) => changed_number(then),
        _ => None,
    }
}

/// Every `set` keeps its number within its range in every state the
/// effect can run in: the value's bounds (literals, numbers' ranges, and
/// what the precondition or an enclosing `when` says) lie in the range.
/// `bounds` is what holds before the effect; the effect updates it.
fn check_set_bounds(
    e: &Effect,
    src: &str,
    vocab: &Vocab,
    bounds: &mut Bounds,
    errs: &mut Vec<LangError>,
) {
    match e {
        Effect::When(c, then) => {
            let outer = bounds.known.clone();
            bounds.add(c);
            check_set_bounds(then, src, vocab, bounds, errs);
            // The `when`'s own bounds end with it; what the inner effect
            // changed is no longer bounded.
            bounds.known = outer;
            bounds.changed(changed_number(then));
        }
        Effect::Set(f, value) => {
            if let Some(d) = vocab.numbers.get(&f.name).filter(|d| d.lo <= d.hi) {
                let (lo, hi) = interval(value, vocab, bounds);
                let written = src.get(value.span.0..value.span.1).unwrap_or("the value");
                let target = src
                    .get(f.span.0..value.span.0)
                    .map(|t| t.trim_end().trim_end_matches("to").trim_end())
                    .filter(|t| !t.is_empty())
                    .unwrap_or(f.name.as_str());
                let below = lo.is_none_or(|x| x < d.lo);
                let above = hi.is_none_or(|x| x > d.hi);
                if below || above {
                    let reach = match (below, above, lo, hi) {
                        (true, _, Some(x), _) => format!("can be {x}"),
                        (false, true, _, Some(x)) => format!("can be {x}"),
                        (true, _, None, _) => "has no lowest value check can see".to_string(),
                        _ => "has no highest value check can see".to_string(),
                    };
                    errs.push(
                        LangError::new(
                            format!(
                                "`set {target}` may leave its range {}..{}: `{written}` {reach} here",
                                d.lo, d.hi
                            ),
                            value.span,
                        )
                        .hint(format!(
                            "bound it where the effect runs: {} in the precondition (or the rule's `when`, or a `when ...:` around the effect) keeps `{written}` within {}..{}; a precondition bounds only the effects before any other change",
                            guard_for(value, src, d.lo, d.hi, below)
                                .map_or_else(|| "a comparison with an integer".to_string(), |g| format!("`{g}`")),
                            d.lo,
                            d.hi
                        )),
                    );
                }
            }
            bounds.changed(Some(&f.name));
        }
        _ => bounds.changed(None),
    }
}
