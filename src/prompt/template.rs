//! Template checks beyond what minijinja checks when it compiles: names a
//! template uses but does not define, filters and tests that do not exist,
//! and macros that call themselves. minijinja finds each of these only while
//! rendering, which for a task's instruction is the start of every episode.
//!
//! The walk uses minijinja's parser (`unstable_machinery`; the version is
//! pinned in Cargo.lock).

use minijinja::machinery::ast::{CallArg, Expr, Macro, Stmt};
use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;

/// Something wrong in a template, at a byte range of its source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    pub message: String,
    pub range: Range<usize>,
    /// What would be valid, when there is something to say.
    pub hint: Option<String>,
}

/// What a template uses: filters and tests by name (with where), and the
/// names each macro calls.
#[derive(Default)]
struct Uses {
    filters: Vec<(String, Range<usize>)>,
    tests: Vec<(String, Range<usize>)>,
    /// Macro name -> (where it is defined, names called in its body).
    macros: BTreeMap<String, (Range<usize>, BTreeSet<String>)>,
}

/// The problems of a template that parses (syntax errors are minijinja's to report).
pub fn problems(src: &str) -> Vec<Problem> {
    let Ok(ast) = minijinja::machinery::parse(src, "template", Default::default()) else {
        return vec![];
    };
    let mut uses = Uses::default();
    stmt(&ast, &mut uses, None);
    let env = super::template_env();
    let mut out = vec![];
    for (name, range) in &uses.filters {
        if !exists(
            &env,
            &format!("{{{{ none | {name} }}}}"),
            minijinja::ErrorKind::UnknownFilter,
        ) {
            out.push(Problem {
                message: format!("unknown template filter `{name}`"),
                range: range.clone(),
                hint: Some(
                    "see minijinja's built-in filters (upper, lower, join, length, ...)".into(),
                ),
            });
        }
    }
    for (name, range) in &uses.tests {
        if !exists(
            &env,
            &format!("{{{{ none is {name} }}}}"),
            minijinja::ErrorKind::UnknownTest,
        ) {
            out.push(Problem {
                message: format!("unknown template test `{name}`"),
                range: range.clone(),
                hint: Some("see minijinja's built-in tests (defined, none, string, ...)".into()),
            });
        }
    }
    for (name, (range, _)) in &uses.macros {
        if calls_itself(name, &uses.macros) {
            out.push(Problem {
                message: format!("macro `{name}` calls itself"),
                range: range.clone(),
                hint: Some("a recursive macro can recurse until rendering fails; write it without recursion".into()),
            });
        }
    }
    out
}

/// Whether a filter or test exists: rendering a probe fails with `unknown` if not.
fn exists(
    env: &minijinja::Environment<'static>,
    probe: &str,
    unknown: minijinja::ErrorKind,
) -> bool {
    match env.render_str(probe, ()) {
        Ok(_) => true,
        Err(e) => e.kind() != unknown,
    }
}

/// True if `name` reaches itself through the macros it calls.
fn calls_itself(name: &str, macros: &BTreeMap<String, (Range<usize>, BTreeSet<String>)>) -> bool {
    let mut seen = BTreeSet::new();
    let mut todo: Vec<&str> = macros
        .get(name)
        .map(|(_, c)| c.iter().map(String::as_str).collect())
        .unwrap_or_default();
    while let Some(m) = todo.pop() {
        if m == name {
            return true;
        }
        if seen.insert(m.to_string())
            && let Some((_, calls)) = macros.get(m)
        {
            todo.extend(calls.iter().map(String::as_str));
        }
    }
    false
}

fn range(s: minijinja::machinery::Span) -> Range<usize> {
    s.start_offset as usize..s.end_offset as usize
}

fn stmts(body: &[Stmt], u: &mut Uses, in_macro: Option<&str>) {
    for s in body {
        stmt(s, u, in_macro);
    }
}

fn define(m: &Macro, span: Range<usize>, u: &mut Uses) {
    u.macros
        .entry(m.name.to_string())
        .or_insert_with(|| (span, BTreeSet::new()));
    for e in m.args.iter().chain(&m.defaults) {
        expr(e, u, Some(m.name));
    }
    stmts(&m.body, u, Some(m.name));
}

fn stmt(s: &Stmt, u: &mut Uses, m: Option<&str>) {
    match s {
        Stmt::Template(t) => stmts(&t.children, u, m),
        Stmt::EmitExpr(e) => expr(&e.expr, u, m),
        Stmt::EmitRaw(_) => {}
        Stmt::ForLoop(f) => {
            expr(&f.iter, u, m);
            if let Some(x) = &f.filter_expr {
                expr(x, u, m);
            }
            stmts(&f.body, u, m);
            stmts(&f.else_body, u, m);
        }
        Stmt::IfCond(i) => {
            expr(&i.expr, u, m);
            stmts(&i.true_body, u, m);
            stmts(&i.false_body, u, m);
        }
        Stmt::WithBlock(w) => {
            for (_, v) in &w.assignments {
                expr(v, u, m);
            }
            stmts(&w.body, u, m);
        }
        Stmt::Set(x) => expr(&x.expr, u, m),
        Stmt::SetBlock(x) => {
            if let Some(f) = &x.filter {
                expr(f, u, m);
            }
            stmts(&x.body, u, m);
        }
        Stmt::AutoEscape(a) => stmts(&a.body, u, m),
        Stmt::FilterBlock(f) => {
            expr(&f.filter, u, m);
            stmts(&f.body, u, m);
        }
        Stmt::Block(b) => stmts(&b.body, u, m),
        Stmt::Import(_) | Stmt::FromImport(_) | Stmt::Extends(_) | Stmt::Include(_) => {}
        Stmt::Macro(x) => define(x, range(x.span()), u),
        Stmt::CallBlock(c) => {
            call(&c.call.expr, &c.call.args, u, m);
            define(&c.macro_decl, range(c.macro_decl.span()), u);
        }
        Stmt::Do(d) => call(&d.call.expr, &d.call.args, u, m),
    }
}

fn call(callee: &Expr, args: &[CallArg], u: &mut Uses, m: Option<&str>) {
    if let (Expr::Var(v), Some(caller)) = (callee, m)
        && let Some((_, calls)) = u.macros.get_mut(caller)
    {
        calls.insert(v.id.to_string());
    }
    expr(callee, u, m);
    for a in args {
        match a {
            CallArg::Pos(e)
            | CallArg::Kwarg(_, e)
            | CallArg::PosSplat(e)
            | CallArg::KwargSplat(e) => expr(e, u, m),
        }
    }
}

fn expr(e: &Expr, u: &mut Uses, m: Option<&str>) {
    match e {
        Expr::Var(_) | Expr::Const(_) => {}
        Expr::Slice(s) => {
            expr(&s.expr, u, m);
            for x in [&s.start, &s.stop, &s.step].into_iter().flatten() {
                expr(x, u, m);
            }
        }
        Expr::UnaryOp(x) => expr(&x.expr, u, m),
        Expr::BinOp(x) => {
            expr(&x.left, u, m);
            expr(&x.right, u, m);
        }
        Expr::Compare(x) => {
            expr(&x.expr, u, m);
            for op in &x.ops {
                expr(&op.expr, u, m);
            }
        }
        Expr::IfExpr(x) => {
            expr(&x.test_expr, u, m);
            expr(&x.true_expr, u, m);
            if let Some(f) = &x.false_expr {
                expr(f, u, m);
            }
        }
        Expr::Filter(f) => {
            u.filters.push((f.name.to_string(), range(f.span())));
            if let Some(x) = &f.expr {
                expr(x, u, m);
            }
            for a in &f.args {
                call_arg(a, u, m);
            }
        }
        Expr::Test(t) => {
            u.tests.push((t.name.to_string(), range(t.span())));
            expr(&t.expr, u, m);
            for a in &t.args {
                call_arg(a, u, m);
            }
        }
        Expr::GetAttr(g) => expr(&g.expr, u, m),
        Expr::GetItem(g) => {
            expr(&g.expr, u, m);
            expr(&g.subscript_expr, u, m);
        }
        Expr::Call(c) => call(&c.expr, &c.args, u, m),
        Expr::List(l) => l.items.iter().for_each(|x| expr(x, u, m)),
        Expr::Tuple(t) => t.items.iter().for_each(|x| expr(x, u, m)),
        Expr::Map(x) => x.keys.iter().chain(&x.values).for_each(|v| expr(v, u, m)),
    }
}

fn call_arg(a: &CallArg, u: &mut Uses, m: Option<&str>) {
    match a {
        CallArg::Pos(e) | CallArg::Kwarg(_, e) | CallArg::PosSplat(e) | CallArg::KwargSplat(e) => {
            expr(e, u, m)
        }
    }
}
