//! A symbolic env's declarations, checked against its declared state:
//! every skill has an `actions:` entry and every entry a skill; each
//! precondition is a condition over the world and the skill's typed
//! arguments; each effect names things that exist and `add`/`del` only
//! declared facts, with their arity; the start and the disturbance rules
//! likewise; each channel field is an expression over the world. Other
//! backends may not use these sections.

use super::scope::{Scope, Want, check_expr};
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
        let mut model = Model::default();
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
            let effects = a
                .effects
                .iter()
                .filter_map(|e| self.effect(e, &scope, vocab, diags))
                .collect();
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
        model.start = spec
            .start
            .iter()
            .filter_map(|e| self.effect(e, &world, vocab, diags))
            .collect();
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
            let effects: Vec<Effect> = d
                .effects
                .iter()
                .filter_map(|e| self.effect(e, &scope, vocab, diags))
                .collect();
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

    /// Facts have new names and parameters of known types.
    fn check_fact_names(
        &self,
        spec: &EnvSpec,
        node: &Node,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) {
        for name in spec.facts.keys() {
            let clash = WORLD_FUNCTIONS.iter().any(|f| f.name == name)
                || vocab.predicates.iter().any(|p| &p.name == name)
                || kind_functions(vocab).contains(name)
                || is_world_var(vocab, name);
            let ident = name
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            if clash || !ident {
                let span = key_at(node, &["facts", name])
                    .map(|n| n.span)
                    .unwrap_or(node.span);
                diags.push(
                    self.diag(
                        span,
                        if clash {
                            format!("fact `{name}` has the name of a built-in function, a predicate or a world name")
                        } else {
                            format!("fact `{name}` is not a name the expression language can call")
                        },
                    )
                    .with_hint("name facts with letters, digits and `_`, unlike anything built in"),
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
            ("actions", !spec.actions.is_empty()),
            ("start", !spec.start.is_empty()),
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
                diags.push(self.lang_diag_s(s, e.hint("an effect is `hold X`, `put X on|in|at P`, `robot at L`, `add fact(...)`, `del fact(...)` or `when COND: EFFECT`")));
                return None;
            }
        };
        let mut errs = vec![];
        check_effect(&e, scope, vocab, &mut errs);
        if errs.is_empty() {
            check_first_operands(&e, &s.value, &mut vec![], &mut errs);
        }
        let ok = errs.is_empty();
        diags.extend(errs.into_iter().map(|x| self.lang_diag_s(s, x)));
        ok.then_some(e)
    }
}

fn check_effect(e: &Effect, scope: &Scope, vocab: &Vocab, errs: &mut Vec<LangError>) {
    match e {
        Effect::Add(f) | Effect::Del(f) => {
            match vocab.facts.get(&f.name) {
                None => {
                    let valid: Vec<&str> = vocab.facts.keys().map(String::as_str).collect();
                    let what = if matches!(e, Effect::Add(_)) {
                        "add"
                    } else {
                        "del"
                    };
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
/// must be guarded by an enclosing `when first(...) != none:` of the same
/// text, so no effect fails at run time on an empty list. `guards` are the
/// enclosing `when` conditions' `!= none` operands, as written.
fn check_first_operands(
    e: &Effect,
    src: &str,
    guards: &mut Vec<String>,
    errs: &mut Vec<LangError>,
) {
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
            check_first_operands(then, src, guards, errs);
            guards.truncate(n);
        }
        other => {
            for x in effect::operands(other) {
                if matches!(&x.kind, ExprKind::Call(f, _) if f == "first")
                    && !guards.contains(&text(x))
                {
                    let written = src.get(x.span.0..x.span.1).unwrap_or("first(...)");
                    errs.push(
                        LangError::new(
                            "an effect needs a name here, and `first` is none when its list is empty",
                            x.span,
                        )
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
