//! Static checks of expressions: every name is defined, every function
//! exists with the right number of arguments, string literals that name
//! vocabulary things (objects, categories, locations, ...) name real ones,
//! and comparisons of an event's `form` use forms the kind has.

use super::scope::Scope;
use crate::env::{Param, Vocab};
use crate::error::names_hint;
use crate::lang::LangError;
use crate::lang::expr::{CmpOp, Expr, ExprKind, Lit};

/// Checks an expression; returns every problem found.
pub(super) fn check(e: &Expr, scope: &Scope) -> Vec<LangError> {
    let mut errs = vec![];
    walk(e, scope, &mut vec![], &mut errs);
    errs
}

fn walk(e: &Expr, scope: &Scope, locals: &mut Vec<String>, errs: &mut Vec<LangError>) {
    match &e.kind {
        ExprKind::Lit(_) => {}
        ExprKind::Var(n)
            if scope.statement_words.contains(&n.as_str())
                && !locals.contains(n)
                && (n == "act" || scope.record_fields(n).is_none()) =>
        {
            errs.push(
                LangError::new(format!("the condition ends without its operand: `{n}` starts the next statement"), e.span)
                    .hint("complete the condition on its own line, e.g. `stop if action.form == \"done\"`"),
            );
        }
        ExprKind::Var(n) => {
            let known = locals.contains(n)
                || scope.has_var(n)
                || scope
                    .funcs
                    .iter()
                    .any(|f| f.name == n && f.params.len() == f.optional)
                || scope
                    .predicates
                    .iter()
                    .any(|p| &p.name == n && p.params.is_empty());
            if !known {
                let mut valid: Vec<&str> = scope.vars.keys().map(String::as_str).collect();
                valid.extend(locals.iter().map(String::as_str));
                errs.push(
                    LangError::new(format!("unknown name `{n}`"), e.span)
                        .hint(names_hint(n, "names", &valid)),
                );
            }
        }
        ExprKind::Field(base, field) => {
            match &base.kind {
                // `act.ok` is the act record, not the `act` statement.
                ExprKind::Var(n) if scope.record_fields(n).is_some() => {}
                _ => walk(base, scope, locals, errs),
            }
            if let ExprKind::Var(n) = &base.kind
                && !locals.contains(n)
                && let Some(valid) = scope.record_fields(n)
                && !valid.contains(&field.as_str())
            {
                errs.push(
                    LangError::new(format!("`{n}` events have no field `{field}`"), e.span)
                        .hint(names_hint(field, "fields", &valid)),
                );
            }
        }
        ExprKind::Index(a, b) => {
            walk(a, scope, locals, errs);
            walk(b, scope, locals, errs);
        }
        ExprKind::Call(name, args) => {
            for a in args {
                walk(a, scope, locals, errs);
            }
            let sig: Option<(usize, usize, Vec<Param>)> =
                if let Some(s) = scope.funcs.iter().find(|f| f.name == name) {
                    Some((
                        s.params.len() - s.optional,
                        s.params.len(),
                        s.params.to_vec(),
                    ))
                } else if scope.kind_funcs.contains(name) {
                    Some((1, 1, vec![Param::Color]))
                } else {
                    scope
                        .predicates
                        .iter()
                        .find(|p| &p.name == name)
                        .map(|p| (p.params.len(), p.params.len(), p.params.clone()))
                };
            match sig {
                None => {
                    let mut valid: Vec<&str> = scope.funcs.iter().map(|f| f.name).collect();
                    valid.extend(scope.kind_funcs.iter().map(String::as_str));
                    valid.extend(scope.predicates.iter().map(|p| p.name.as_str()));
                    errs.push(
                        LangError::new(format!("unknown function `{name}`"), e.span)
                            .hint(names_hint(name, "functions", &valid)),
                    );
                }
                Some((lo, hi, params)) => {
                    if args.len() < lo || args.len() > hi {
                        let n = if lo == hi {
                            format!("{lo}")
                        } else {
                            format!("{lo} to {hi}")
                        };
                        errs.push(LangError::new(
                            format!(
                                "`{name}` takes {n} argument{}, found {}",
                                if hi == 1 { "" } else { "s" },
                                args.len()
                            ),
                            e.span,
                        ));
                    }
                    for (a, p) in args.iter().zip(params) {
                        if let ExprKind::Lit(Lit::Str(s)) = &a.kind {
                            check_literal(s, p, a.span, scope, errs);
                        }
                    }
                }
            }
        }
        ExprKind::List(items) | ExprKind::And(items) | ExprKind::Or(items) => {
            for a in items {
                walk(a, scope, locals, errs);
            }
        }
        ExprKind::Not(a) => walk(a, scope, locals, errs),
        ExprKind::Cmp(op, a, b) => {
            walk(a, scope, locals, errs);
            walk(b, scope, locals, errs);
            if let ExprKind::Field(base, f) = &a.kind
                && f == "form"
                && let ExprKind::Var(k) = &base.kind
                && let Some(forms) = scope.forms.get(k)
            {
                let lits: Vec<&Expr> = match (&b.kind, op) {
                    (ExprKind::Lit(Lit::Str(_)), CmpOp::Eq | CmpOp::Ne) => vec![b],
                    (ExprKind::List(items), CmpOp::In | CmpOp::NotIn) => items.iter().collect(),
                    _ => vec![],
                };
                for l in lits {
                    if let ExprKind::Lit(Lit::Str(s)) = &l.kind
                        && !forms.contains(s)
                    {
                        let valid: Vec<&str> = forms.iter().map(String::as_str).collect();
                        let hint = match valid.is_empty() {
                            true => format!(
                                "`{k}` has a single `pattern:`, so its events record no form (`{k}.form` is none); test a slot instead"
                            ),
                            false => names_hint(s, "forms", &valid),
                        };
                        errs.push(
                            LangError::new(format!("`{k}` has no form `{s}`"), l.span).hint(hint),
                        );
                    }
                }
            }
        }
        ExprKind::Arith(_, a, b) => {
            walk(a, scope, locals, errs);
            walk(b, scope, locals, errs);
        }
        ExprKind::Quant {
            var, domain, body, ..
        }
        | ExprKind::Filter {
            var,
            domain,
            cond: body,
        } => {
            walk(domain, scope, locals, errs);
            locals.push(var.clone());
            walk(body, scope, locals, errs);
            locals.pop();
        }
    }
}

fn check_literal(
    s: &str,
    p: Param,
    span: (usize, usize),
    scope: &Scope,
    errs: &mut Vec<LangError>,
) {
    let v = scope.vocab;
    let (what, valid): (&str, Vec<&str>) = match p {
        Param::Any => return,
        Param::Kind => ("object kind", v.kinds.keys().map(String::as_str).collect()),
        Param::Category => (
            "category",
            v.categories.iter().map(String::as_str).collect(),
        ),
        Param::Location => ("location", v.locations.keys().map(String::as_str).collect()),
        Param::Object => ("object", v.objects.keys().map(String::as_str).collect()),
        Param::Place => (
            "object, location or drawer",
            v.objects
                .keys()
                .chain(v.locations.keys())
                .chain(v.drawers.iter())
                .map(String::as_str)
                .collect(),
        ),
        Param::Drawer => ("drawer", v.drawers.iter().map(String::as_str).collect()),
        Param::Color => ("color", v.colors.keys().map(String::as_str).collect()),
        Param::Tag => ("location tag", v.tags.iter().map(String::as_str).collect()),
    };
    if !valid.iter().any(|x| x.eq_ignore_ascii_case(s)) {
        let shown: Vec<&str> = if valid.len() > 24 {
            vec![]
        } else {
            valid.clone()
        };
        let hint = match crate::error::did_you_mean(s, valid.iter().copied()) {
            Some(d) if shown.is_empty() => d,
            _ => names_hint(s, "names", &shown),
        };
        let article = if what.starts_with(['a', 'e', 'i', 'o', 'u']) {
            "an"
        } else {
            "a"
        };
        errs.push(
            LangError::new(format!("`{s}` is not {article} {what} of this env"), span).hint(hint),
        );
    }
}

/// String literals inside list literals of a scene draw must name vocabulary objects.
pub fn check_drawn_literals(e: &Expr, vocab: &Vocab) -> Vec<LangError> {
    let mut errs = vec![];
    e.walk(&mut |x| {
        if let ExprKind::List(items) = &x.kind {
            for i in items {
                if let ExprKind::Lit(Lit::Str(s)) = &i.kind
                    && !vocab.objects.contains_key(s)
                {
                    let valid: Vec<&str> = vocab.objects.keys().map(String::as_str).collect();
                    let hint = match crate::error::did_you_mean(s, valid.iter().copied()) {
                        Some(d) => d,
                        None if valid.len() <= 24 => names_hint(s, "objects", &valid),
                        None => "draws list objects of the env's vocabulary".into(),
                    };
                    errs.push(
                        LangError::new(format!("`{s}` is not an object of this env"), i.span)
                            .hint(hint),
                    );
                }
            }
        }
    });
    errs
}

/// `sample(list, n)` and `sample(list, min, max)` with literal counts:
/// `0 <= min <= max`.
pub fn check_sample_counts(e: &Expr) -> Vec<LangError> {
    let mut errs = vec![];
    e.walk(&mut |x| {
        if let ExprKind::Call(name, args) = &x.kind
            && name == "sample"
        {
            let lit = |i: usize| match args.get(i).map(|a| &a.kind) {
                Some(ExprKind::Lit(Lit::Int(n))) => Some(*n),
                _ => None,
            };
            let (lo, hi) = match args.len() {
                2 => (lit(1), lit(1)),
                _ => (lit(1), lit(2)),
            };
            let bad = match (lo, hi) {
                (Some(l), _) if l < 0 => Some(format!("sample() of {l} items")),
                (Some(l), Some(h)) if h < l => Some(format!("sample() of {l} to {h} items")),
                _ => None,
            };
            if let Some(msg) = bad {
                errs.push(
                    LangError::new(msg, x.span).hint(
                        "write sample(list, n) or sample(list, min, max) with 0 <= min <= max",
                    ),
                );
            }
        }
    });
    errs
}

/// True if the expression only reads `channels.*` and literals (so it folds at compile time).
pub fn is_constant(e: &Expr) -> bool {
    let mut ok = true;
    e.walk(&mut |x| match &x.kind {
        ExprKind::Var(n) if n != "channels" => ok = false,
        ExprKind::Call(..)
        | ExprKind::Quant { .. }
        | ExprKind::Filter { .. }
        | ExprKind::Index(..) => ok = false,
        _ => {}
    });
    ok
}
