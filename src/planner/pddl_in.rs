//! PDDL in: a STRIPS domain and problem (with typing, negative
//! preconditions and equality) as a declared env, a task and a format,
//! what `monologue from-pddl` writes.
//!
//! Each predicate becomes a declared fact, each PDDL action a skill whose
//! precondition and effects say the same (deletes before adds, as PDDL
//! applies them), each type a kind, each object and constant a vocabulary
//! object; the problem's init is the task's start and its goal the task's
//! goal. The format's action lines are numbered PDDL plan lines (`3.
//! (stack b1 b2)`), so a plan monologue prints is a plan for the original
//! problem. Names
//! the expression language cannot call, or that are taken by something
//! built in (`on`, `held`, `and`), get a `_` appended; PDDL compares names
//! without case, so every name is read in lower case.
//!
//! The reader is an s-expression reader with a nesting limit (64) on a
//! file read with the spec files' size limit; every error names
//! file:line:column.

use crate::error::{Diagnostic, Error, Result};
use crate::source::{FileId, MAX_SPEC_BYTES, Sources, Span, read_text};
use std::collections::{BTreeMap, HashSet};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Deepest nesting of parentheses read (STRIPS needs about six).
const MAX_DEPTH: usize = 64;

/// The requirements the import understands.
const REQUIREMENTS: [&str; 4] = [":strips", ":typing", ":negative-preconditions", ":equality"];

/// An s-expression: a name, or a list.
#[derive(Clone, Debug)]
enum Sx {
    Name(String, Span),
    List(Vec<Sx>, Span),
}

impl Sx {
    fn span(&self) -> Span {
        match self {
            Sx::Name(_, s) | Sx::List(_, s) => *s,
        }
    }

    fn name(&self) -> Option<&str> {
        match self {
            Sx::Name(n, _) => Some(n),
            Sx::List(..) => None,
        }
    }
}

/// The three files of an imported problem.
#[derive(Clone, Debug)]
pub struct Imported {
    pub env: String,
    pub task: String,
    pub format: String,
    /// Types and predicates renamed on the way (`predicate `on``, `on_`),
    /// for the user.
    pub renamed: Vec<(String, String)>,
}

struct Reader<'a> {
    sources: &'a Sources,
    file: FileId,
}

impl Reader<'_> {
    fn err(&self, span: Span, msg: impl Into<String>) -> Diagnostic {
        Diagnostic::at(self.sources, span, msg)
    }

    /// The file's top-level expressions.
    fn read(&self) -> std::result::Result<Vec<Sx>, Diagnostic> {
        let text = &self.sources.file(self.file).text;
        let span = |a: usize, b: usize| Span::new(self.file, a, b);
        let mut stack: Vec<(Vec<Sx>, usize)> = vec![(vec![], 0)];
        let bytes = text.as_bytes();
        let mut i = 0;
        while i < bytes.len() {
            match bytes[i] {
                b';' => {
                    while i < bytes.len() && bytes[i] != b'\n' {
                        i += 1;
                    }
                }
                b'(' => {
                    if stack.len() > MAX_DEPTH {
                        return Err(self
                            .err(
                                span(i, i + 1),
                                format!("nested deeper than {MAX_DEPTH} lists"),
                            )
                            .with_hint("a STRIPS domain needs a handful of levels"));
                    }
                    stack.push((vec![], i));
                    i += 1;
                }
                b')' => {
                    let Some((items, start)) = stack.pop().filter(|_| !stack.is_empty()) else {
                        return Err(self.err(span(i, i + 1), "`)` closes nothing"));
                    };
                    if let Some(top) = stack.last_mut() {
                        top.0.push(Sx::List(items, span(start, i + 1)));
                    }
                    i += 1;
                }
                c if c.is_ascii_whitespace() => i += 1,
                _ => {
                    let start = i;
                    while i < bytes.len()
                        && !bytes[i].is_ascii_whitespace()
                        && !matches!(bytes[i], b'(' | b')' | b';')
                    {
                        i += 1;
                    }
                    let word = text[start..i].to_ascii_lowercase();
                    if !is_token(&word) {
                        return Err(self
                            .err(span(start, i), format!("`{}` is not a PDDL name", &text[start..i]))
                            .with_hint("a name is a letter, then letters, digits, `-` and `_` (`?x` a variable, `:key` a keyword)"));
                    }
                    if let Some(top) = stack.last_mut() {
                        top.0.push(Sx::Name(word, span(start, i)));
                    }
                }
            }
        }
        if stack.len() > 1 {
            let (_, start) = stack[stack.len() - 1];
            return Err(self.err(span(start, start + 1), "`(` is not closed"));
        }
        Ok(stack.pop().map(|s| s.0).unwrap_or_default())
    }

    /// `(define (KIND NAME) SECTION...)`: the name and the sections.
    fn define<'s>(
        &self,
        top: &'s [Sx],
        kind: &str,
    ) -> std::result::Result<(String, &'s [Sx]), Diagnostic> {
        let whole = Span::new(self.file, 0, 0);
        let [Sx::List(items, span)] = top else {
            let at = top.get(1).map(Sx::span).unwrap_or(whole);
            return Err(self.err(at, format!("expected one `(define ({kind} NAME) ...)`")));
        };
        match items.as_slice() {
            [Sx::Name(d, _), Sx::List(head, hs), rest @ ..] if d == "define" => {
                match head.as_slice() {
                    [Sx::Name(k, _), Sx::Name(n, _)] if k == kind => Ok((n.clone(), rest)),
                    _ => Err(self.err(*hs, format!("expected `({kind} NAME)`"))),
                }
            }
            _ => Err(self.err(*span, format!("expected `(define ({kind} NAME) ...)`"))),
        }
    }

    /// A section `(:KEY ...)`: its key and its items.
    fn section<'s>(&self, s: &'s Sx) -> std::result::Result<(&'s str, &'s [Sx]), Diagnostic> {
        if let Sx::List(items, _) = s
            && let Some(Sx::Name(k, _)) = items.first()
            && k.starts_with(':')
        {
            return Ok((k, &items[1..]));
        }
        Err(self.err(s.span(), "expected a section such as `(:predicates ...)`"))
    }

    /// A typed list `a b - t c` as (name, type) pairs (`object` when
    /// untyped); `vars`: the names are `?x`.
    fn typed(
        &self,
        items: &[Sx],
        vars: bool,
    ) -> std::result::Result<Vec<(String, String, Span)>, Diagnostic> {
        let out = self.typed_list(items, vars)?;
        if vars {
            for (i, (n, _, sp)) in out.iter().enumerate() {
                if out[..i].iter().any(|(m, _, _)| m == n) {
                    return Err(self.err(*sp, format!("`?{n}` is declared twice")));
                }
            }
        }
        Ok(out)
    }

    fn typed_list(
        &self,
        items: &[Sx],
        vars: bool,
    ) -> std::result::Result<Vec<(String, String, Span)>, Diagnostic> {
        let mut out = vec![];
        let mut pending: Vec<(String, Span)> = vec![];
        let mut i = 0;
        while i < items.len() {
            let Sx::Name(n, sp) = &items[i] else {
                return Err(self.err(
                    items[i].span(),
                    "expected a name (`either` types are not supported)",
                ));
            };
            if n == "-" {
                let Some(Sx::Name(t, _)) = items.get(i + 1) else {
                    let at = items.get(i + 1).map(Sx::span).unwrap_or(*sp);
                    return Err(self.err(
                        at,
                        "expected a type name after `-` (`either` is not supported)",
                    ));
                };
                out.extend(pending.drain(..).map(|(n, s)| (n, t.clone(), s)));
                i += 2;
                continue;
            }
            if vars != n.starts_with('?') {
                let want = if vars { "a variable `?x`" } else { "a name" };
                return Err(self.err(*sp, format!("expected {want}")));
            }
            pending.push((n.trim_start_matches('?').to_string(), *sp));
            i += 1;
        }
        out.extend(
            pending
                .into_iter()
                .map(|(n, s)| (n, "object".to_string(), s)),
        );
        Ok(out)
    }
}

/// A PDDL name (`b1`, `?x`, `:strips`), `-`, `=`, or what numeric PDDL
/// has (read so that it can be refused by name).
fn is_token(w: &str) -> bool {
    let body = w
        .strip_prefix('?')
        .or_else(|| w.strip_prefix(':'))
        .unwrap_or(w);
    let name = body.starts_with(|c: char| c.is_ascii_alphabetic())
        && body
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
    let number = !w.is_empty() && w.chars().all(|c| c.is_ascii_digit() || c == '.');
    name || number || matches!(w, "-" | "=" | "<" | ">" | "<=" | ">=" | "+" | "*" | "/")
}

/// A term of a formula: a parameter or a constant.
#[derive(Clone, Debug)]
enum Term {
    Var(String),
    Const(String),
}

/// A precondition or goal.
#[derive(Clone, Debug)]
enum Gd {
    And(Vec<Gd>),
    Not(Box<Gd>),
    Atom(String, Vec<Term>),
    Eq(Term, Term),
}

struct Action {
    name: String,
    params: Vec<(String, String)>,
    pre: Gd,
    /// (add, predicate, arguments), deletes first.
    effects: Vec<(bool, String, Vec<Term>)>,
}

struct Domain {
    name: String,
    /// Type -> its parent.
    types: BTreeMap<String, String>,
    constants: Vec<(String, String)>,
    /// Predicate -> its parameters' names.
    predicates: BTreeMap<String, Vec<String>>,
    actions: Vec<Action>,
}

/// What a formula may name: the parameters in scope (`None`: a goal, which
/// names objects only) and the known objects.
struct Scope<'a> {
    params: Option<&'a [(String, String)]>,
    objects: &'a HashSet<String>,
    predicates: &'a BTreeMap<String, Vec<String>>,
    equality: bool,
}

impl Reader<'_> {
    fn term(&self, s: &Sx, scope: &Scope) -> std::result::Result<Term, Diagnostic> {
        let Sx::Name(n, sp) = s else {
            return Err(self.err(
                s.span(),
                "expected a parameter or an object (functions are not supported)",
            ));
        };
        if let Some(v) = n.strip_prefix('?') {
            return match scope.params {
                Some(ps) if ps.iter().any(|(p, _)| p == v) => Ok(Term::Var(v.to_string())),
                _ => Err(self.err(*sp, format!("`{n}` is not a parameter here"))),
            };
        }
        if !scope.objects.contains(n) {
            return Err(self.err(*sp, format!("`{n}` is not an object or a constant")));
        }
        Ok(Term::Const(n.clone()))
    }

    fn atom(&self, items: &[Sx], span: Span, scope: &Scope) -> std::result::Result<Gd, Diagnostic> {
        let Some(Sx::Name(p, psp)) = items.first() else {
            return Err(self.err(span, "expected `(PREDICATE ARGS...)`"));
        };
        if p == "=" {
            if !scope.equality {
                return Err(self.err(*psp, "`=` needs `:equality` in the domain's requirements"));
            }
            let [_, a, b] = items else {
                return Err(self.err(span, "`=` takes two terms"));
            };
            return Ok(Gd::Eq(self.term(a, scope)?, self.term(b, scope)?));
        }
        let Some(params) = scope.predicates.get(p) else {
            let hint = crate::error::did_you_mean(p, scope.predicates.keys().map(String::as_str));
            return Err(self
                .err(*psp, format!("`{p}` is not a predicate of the domain"))
                .with_hint(hint.unwrap_or_default()));
        };
        if params.len() != items.len() - 1 {
            return Err(self.err(
                span,
                format!(
                    "`{p}` takes {} argument{}, not {}",
                    params.len(),
                    if params.len() == 1 { "" } else { "s" },
                    items.len() - 1
                ),
            ));
        }
        let args = items[1..]
            .iter()
            .map(|a| self.term(a, scope))
            .collect::<std::result::Result<_, _>>()?;
        Ok(Gd::Atom(p.clone(), args))
    }

    /// A precondition or goal: `and`, `not`, atoms and `=`.
    fn gd(&self, s: &Sx, scope: &Scope) -> std::result::Result<Gd, Diagnostic> {
        let Sx::List(items, span) = s else {
            return Err(self.err(s.span(), "expected a formula in parentheses"));
        };
        match items.first().and_then(Sx::name) {
            None if items.is_empty() => Ok(Gd::And(vec![])),
            Some("and") => Ok(Gd::And(
                items[1..]
                    .iter()
                    .map(|x| self.gd(x, scope))
                    .collect::<std::result::Result<_, _>>()?,
            )),
            Some("not") => match &items[1..] {
                [x] => Ok(Gd::Not(Box::new(self.gd(x, scope)?))),
                _ => Err(self.err(*span, "`not` takes one formula")),
            },
            Some(k @ ("or" | "imply" | "exists" | "forall" | "when" | "<" | ">" | "<=" | ">=")) => {
                Err(self
                    .err(
                        items[0].span(),
                        format!("`{k}` is not supported by the import"),
                    )
                    .with_hint(
                        "the import reads STRIPS with typing, negative preconditions and equality",
                    ))
            }
            _ => self.atom(items, *span, scope),
        }
    }

    /// An effect: a conjunction of atoms and negated atoms.
    fn effects(
        &self,
        s: &Sx,
        scope: &Scope,
        out: &mut Vec<(bool, String, Vec<Term>)>,
    ) -> std::result::Result<(), Diagnostic> {
        let Sx::List(items, span) = s else {
            return Err(self.err(s.span(), "expected an effect in parentheses"));
        };
        match items.first().and_then(Sx::name) {
            None if items.is_empty() => Ok(()),
            Some("and") => items[1..]
                .iter()
                .try_for_each(|x| self.effects(x, scope, out)),
            Some("not") => match &items[1..] {
                [Sx::List(a, asp)] => match self.atom(a, *asp, scope)? {
                    Gd::Atom(p, args) => {
                        out.push((false, p, args));
                        Ok(())
                    }
                    _ => Err(self.err(*asp, "an effect changes a predicate, not `=`")),
                },
                _ => Err(self.err(*span, "`not` in an effect takes one atom")),
            },
            Some(
                k @ ("when" | "forall" | "increase" | "decrease" | "assign" | "scale-up"
                | "scale-down"),
            ) => Err(self
                .err(
                    items[0].span(),
                    format!("`{k}` effects are not supported by the import"),
                )
                .with_hint("the import reads STRIPS effects: atoms and `(not ATOM)`")),
            _ => match self.atom(items, *span, scope)? {
                Gd::Atom(p, args) => {
                    out.push((true, p, args));
                    Ok(())
                }
                _ => Err(self.err(*span, "an effect changes a predicate, not `=`")),
            },
        }
    }

    fn domain(&self) -> std::result::Result<Domain, Diagnostic> {
        let top = self.read()?;
        let (name, sections) = self.define(&top, "domain")?;
        let mut d = Domain {
            name,
            types: BTreeMap::new(),
            constants: vec![],
            predicates: BTreeMap::new(),
            actions: vec![],
        };
        let mut equality = false;
        let mut action_sx = vec![];
        for s in sections {
            let (key, items) = self.section(s)?;
            match key {
                ":requirements" => {
                    for r in items {
                        let Sx::Name(n, sp) = r else {
                            return Err(
                                self.err(r.span(), "expected a requirement such as `:strips`")
                            );
                        };
                        if !REQUIREMENTS.contains(&n.as_str()) {
                            return Err(self
                                .err(*sp, format!("`{n}` is not supported by the import"))
                                .with_hint(format!("supported: {}", REQUIREMENTS.join(", "))));
                        }
                        equality |= n == ":equality";
                    }
                }
                ":types" => {
                    for (t, parent, _) in self.typed(items, false)? {
                        d.types.insert(t, parent);
                    }
                }
                ":constants" => {
                    d.constants = self
                        .typed(items, false)?
                        .into_iter()
                        .map(|(n, t, _)| (n, t))
                        .collect();
                }
                ":predicates" => {
                    for p in items {
                        let Sx::List(xs, sp) = p else {
                            return Err(self.err(p.span(), "expected `(NAME ?x ...)`"));
                        };
                        let Some(Sx::Name(n, _)) = xs.first() else {
                            return Err(self.err(*sp, "expected `(NAME ?x ...)`"));
                        };
                        let params = self.typed(&xs[1..], true)?;
                        if d.predicates
                            .insert(n.clone(), params.into_iter().map(|p| p.0).collect())
                            .is_some()
                        {
                            return Err(self.err(*sp, format!("predicate `{n}` is declared twice")));
                        }
                    }
                }
                ":action" => action_sx.push((items, s.span())),
                other => {
                    return Err(self
                        .err(s.span(), format!("`{other}` is not supported by the import"))
                        .with_hint("the import reads :requirements, :types, :constants, :predicates and :action"));
                }
            }
        }
        let constants: HashSet<String> = d.constants.iter().map(|c| c.0.clone()).collect();
        for (items, span) in action_sx {
            let a = self.action(items, span, &d, &constants, equality)?;
            if d.actions.iter().any(|b| b.name == a.name) {
                return Err(self.err(span, format!("action `{}` is declared twice", a.name)));
            }
            d.actions.push(a);
        }
        Ok(d)
    }

    fn action(
        &self,
        items: &[Sx],
        span: Span,
        d: &Domain,
        constants: &HashSet<String>,
        equality: bool,
    ) -> std::result::Result<Action, Diagnostic> {
        let Some(Sx::Name(name, _)) = items.first() else {
            return Err(self.err(span, "expected `(:action NAME :parameters (...) ...)`"));
        };
        let mut params = vec![];
        let mut pre = Gd::And(vec![]);
        let mut effects = vec![];
        let mut rest = &items[1..];
        let mut pre_sx = None;
        let mut eff_sx = None;
        while let [Sx::Name(k, ksp), v, tail @ ..] = rest {
            match k.as_str() {
                ":parameters" => {
                    let Sx::List(xs, _) = v else {
                        return Err(self.err(v.span(), "expected `(?x ?y ...)`"));
                    };
                    params = self
                        .typed(xs, true)?
                        .into_iter()
                        .map(|(n, t, _)| (n, t))
                        .collect();
                }
                ":precondition" => pre_sx = Some(v),
                ":effect" => eff_sx = Some(v),
                _ => {
                    return Err(self.err(
                        *ksp,
                        format!("`{k}` is not a part of an action the import reads"),
                    ));
                }
            }
            rest = tail;
        }
        if let Some(x) = rest.first() {
            return Err(self.err(
                x.span(),
                "expected `:parameters`, `:precondition` or `:effect` and its value",
            ));
        }
        for (_, t) in &params {
            self.known_type(t, d, span)?;
        }
        let scope = Scope {
            params: Some(&params),
            objects: constants,
            predicates: &d.predicates,
            equality,
        };
        if let Some(p) = pre_sx {
            pre = self.gd(p, &scope)?;
        }
        if let Some(e) = eff_sx {
            self.effects(e, &scope, &mut effects)?;
        }
        effects.sort_by_key(|e| e.0);
        Ok(Action {
            name: name.clone(),
            params,
            pre,
            effects,
        })
    }

    fn known_type(&self, t: &str, d: &Domain, at: Span) -> std::result::Result<(), Diagnostic> {
        if t == "object" || d.types.contains_key(t) || d.types.values().any(|p| p == t) {
            Ok(())
        } else {
            Err(self.err(at, format!("type `{t}` is not declared in `:types`")))
        }
    }
}

struct Problem {
    name: String,
    objects: Vec<(String, String)>,
    init: Vec<(String, Vec<String>)>,
    goal: Gd,
}

impl Reader<'_> {
    fn problem(&self, d: &Domain) -> std::result::Result<Problem, Diagnostic> {
        let top = self.read()?;
        let (name, sections) = self.define(&top, "problem")?;
        let mut objects = d.constants.clone();
        let mut init_sx: &[Sx] = &[];
        let mut goal_sx = None;
        for s in sections {
            let (key, items) = self.section(s)?;
            match key {
                ":domain" => match items {
                    [Sx::Name(n, sp)] if *n != d.name => {
                        return Err(self.err(
                            *sp,
                            format!(
                                "the problem is for domain `{n}`, the domain file is `{}`",
                                d.name
                            ),
                        ));
                    }
                    [Sx::Name(..)] => {}
                    _ => return Err(self.err(s.span(), "expected `(:domain NAME)`")),
                },
                ":requirements" => {}
                ":objects" => {
                    for (n, t, sp) in self.typed(items, false)? {
                        self.known_type(&t, d, sp)?;
                        if objects.iter().any(|o| o.0 == n) {
                            return Err(self.err(sp, format!("object `{n}` is declared twice")));
                        }
                        objects.push((n, t));
                    }
                }
                ":init" => init_sx = items,
                ":goal" => match items {
                    [g] => goal_sx = Some(g),
                    _ => return Err(self.err(s.span(), "expected `(:goal FORMULA)`")),
                },
                other => {
                    return Err(self
                        .err(
                            s.span(),
                            format!("`{other}` is not supported by the import"),
                        )
                        .with_hint("the import reads :domain, :objects, :init and :goal"));
                }
            }
        }
        let names: HashSet<String> = objects.iter().map(|o| o.0.clone()).collect();
        let scope = Scope {
            params: None,
            objects: &names,
            predicates: &d.predicates,
            equality: true,
        };
        let mut init = vec![];
        for a in init_sx {
            let Sx::List(xs, sp) = a else {
                return Err(self.err(a.span(), "expected an atom `(PREDICATE OBJECTS...)`"));
            };
            match self.atom(xs, *sp, &scope)? {
                Gd::Atom(p, args) => init.push((
                    p,
                    args.into_iter()
                        .map(|t| match t {
                            Term::Const(c) | Term::Var(c) => c,
                        })
                        .collect(),
                )),
                _ => return Err(self.err(*sp, "the start lists atoms only (`=` is implied)")),
            }
        }
        let Some(g) = goal_sx else {
            return Err(self.err(
                Span::new(self.file, 0, 0),
                "the problem has no `(:goal ...)`",
            ));
        };
        let goal = self.gd(g, &scope)?;
        Ok(Problem {
            name,
            objects,
            init,
            goal,
        })
    }
}

/// Names the expression language has already (keywords, built-in
/// functions, the world's names).
fn taken_names() -> HashSet<String> {
    let words = [
        "and",
        "or",
        "not",
        "in",
        "all",
        "any",
        "true",
        "false",
        "none",
        "when",
        "hold",
        "put",
        "robot",
        "open",
        "close",
        "add",
        "del",
        "set",
        "on",
        "at",
        "to",
        "held",
        "objects",
        "locations",
    ];
    words
        .iter()
        .map(|w| w.to_string())
        .chain(
            crate::env::WORLD_FUNCTIONS
                .iter()
                .map(|f| f.name.to_string()),
        )
        .collect()
}

/// Turns PDDL names into identifiers, each distinct and none taken.
struct Namer {
    taken: HashSet<String>,
    renamed: Vec<(String, String)>,
}

impl Namer {
    /// `what`: what the name is, for the list of renamings (`None`: not
    /// listed).
    fn ident(&mut self, what: Option<&str>, pddl: &str) -> String {
        let mut s: String = pddl
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '_' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        if !s.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
            s.insert_str(0, "p_");
        }
        while self.taken.contains(&s) {
            s.push('_');
        }
        self.taken.insert(s.clone());
        if let Some(what) = what
            && s != pddl
        {
            self.renamed.push((format!("{what} `{pddl}`"), s.clone()));
        }
        s
    }
}

fn quote(s: &str) -> String {
    format!("'{s}'")
}

/// A YAML double-quoted scalar.
fn yq(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_default()
}

/// Reads a domain and a problem file and writes them as an env, a task
/// and a format.
pub fn import(domain: &Path, problem: &Path) -> Result<Imported> {
    let mut sources = Sources::new();
    let mut load = |p: &Path| -> Result<FileId> {
        let text = read_text(p, MAX_SPEC_BYTES).map_err(|e| Error::read(p, &e))?;
        Ok(sources.add(p.to_path_buf(), text))
    };
    let (df, pf) = (load(domain)?, load(problem)?);
    let d = Reader {
        sources: &sources,
        file: df,
    }
    .domain()
    .map_err(|e| Error::spec(vec![e]))?;
    let p = Reader {
        sources: &sources,
        file: pf,
    }
    .problem(&d)
    .map_err(|e| Error::spec(vec![e]))?;
    Ok(write_specs(&d, &p))
}

fn write_specs(d: &Domain, p: &Problem) -> Imported {
    let mut namer = Namer {
        taken: taken_names(),
        renamed: vec![],
    };
    // Kinds: the types objects have; `object` is `thing`.
    let mut kinds: BTreeMap<String, String> = BTreeMap::new();
    for (_, t) in &p.objects {
        if !kinds.contains_key(t) {
            let k = if t == "object" {
                namer.ident(None, "thing")
            } else {
                namer.ident(Some("type"), t)
            };
            namer.taken.insert(crate::env::Vocab::plural(&k));
            kinds.insert(t.clone(), k);
        }
    }
    let facts: BTreeMap<&String, String> = d
        .predicates
        .keys()
        .map(|n| (n, namer.ident(Some("predicate"), n)))
        .collect();
    // The types each type covers (itself and below).
    let below = |t: &str| -> Vec<&String> {
        kinds
            .keys()
            .filter(|k| {
                let mut cur = k.as_str();
                for _ in 0..=d.types.len() {
                    if cur == t {
                        return true;
                    }
                    match d.types.get(cur) {
                        Some(parent) => cur = parent,
                        None => return false,
                    }
                }
                false
            })
            .collect()
    };
    // Skills are named as the PDDL actions, but for `done`, the skill that
    // ends an episode (the form's text keeps the PDDL name).
    let stop = "done";
    let skills: Vec<String> = {
        let mut taken: HashSet<String> = HashSet::from([stop.to_string()]);
        d.actions
            .iter()
            .map(|a| {
                let mut s = a.name.clone();
                while taken.contains(&s) {
                    s.push('_');
                }
                taken.insert(s.clone());
                s
            })
            .collect()
    };

    let mut env = String::new();
    let _ = writeln!(
        env,
        "# Imported from PDDL by `monologue from-pddl`: domain `{}`, problem `{}`.",
        d.name, p.name
    );
    let _ = writeln!(
        env,
        "kind: env\nname: {}\ndescription: {}\nbackend: symbolic\n\
         # PDDL's actions are skills of their own (`put-down`, `stack`).\n\
         planning: {{ties: across_skills}}",
        yq(&d.name),
        yq(&format!("PDDL domain {}", d.name))
    );
    let _ = writeln!(env, "vocabulary:\n  kinds:");
    for k in kinds.values() {
        let _ = writeln!(env, "    {k}: {{}}");
    }
    let _ = writeln!(env, "  objects:");
    for (o, t) in &p.objects {
        let _ = writeln!(env, "    {}: {{kind: {}}}", yq(o), kinds[t]);
    }
    let _ = writeln!(env, "facts:");
    for (n, ps) in &d.predicates {
        let mut local = Namer {
            taken: namer.taken.clone(),
            renamed: vec![],
        };
        let names: Vec<String> = ps.iter().map(|x| local.ident(None, x)).collect();
        let _ = writeln!(
            env,
            "  {}: {{{}}}",
            facts[n],
            names
                .iter()
                .map(|x| format!("{x}: object"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let _ = writeln!(env, "skills:");
    let mut skill_params = vec![];
    for (a, skill) in d.actions.iter().zip(&skills) {
        let mut local = Namer {
            taken: namer.taken.clone(),
            renamed: vec![],
        };
        let ps: Vec<(String, String)> = a
            .params
            .iter()
            .map(|(v, _)| (v.clone(), local.ident(None, v)))
            .collect();
        let _ = writeln!(
            env,
            "  {}: {{{}}}",
            yq(skill),
            ps.iter()
                .map(|(_, x)| format!("{x}: object"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        skill_params.push(ps);
    }
    let _ = writeln!(env, "  {stop}: {{}}\nactions:");
    for ((a, ps), skill) in d.actions.iter().zip(&skill_params).zip(&skills) {
        let term = |t: &Term| match t {
            Term::Var(v) => ps
                .iter()
                .find(|(x, _)| x == v)
                .map(|p| p.1.clone())
                .unwrap_or_default(),
            Term::Const(c) => quote(c),
        };
        let mut conds: Vec<String> = vec![];
        for ((_, t), (_, x)) in a.params.iter().zip(ps) {
            if t != "object" {
                let alts: Vec<String> = below(t)
                    .iter()
                    .map(|k| format!("kind({x}) == {}", quote(&kinds[*k])))
                    .collect();
                conds.push(match alts.len() {
                    0 => "false".to_string(),
                    1 => alts[0].clone(),
                    _ => format!("({})", alts.join(" or ")),
                });
            }
        }
        let pre = expr(&a.pre, &facts, &term);
        if pre != "true" {
            conds.push(pre);
        }
        let pre = if conds.is_empty() {
            "true".to_string()
        } else {
            conds.join(" and ")
        };
        let effects: Vec<String> = a
            .effects
            .iter()
            .map(|(add, f, args)| {
                let args: Vec<String> = args.iter().map(&term).collect();
                yq(&format!(
                    "{} {}({})",
                    if *add { "add" } else { "del" },
                    facts[f],
                    args.join(", ")
                ))
            })
            .collect();
        let _ = writeln!(
            env,
            "  {}:\n    pre: {}\n    effects: [{}]",
            yq(skill),
            yq(&pre),
            effects.join(", ")
        );
    }

    let const_term = |t: &Term| match t {
        Term::Var(v) | Term::Const(v) => quote(v),
    };
    let mut task = String::new();
    let _ = writeln!(
        task,
        "# Imported from PDDL by `monologue from-pddl`: problem `{}` of domain `{}`.",
        p.name, d.name
    );
    let _ = writeln!(
        task,
        "kind: task\nname: {}\nenv: env.yaml\nformat: format.yaml\nscene:\n  draw:",
        yq(&p.name)
    );
    for k in kinds.values() {
        let _ = writeln!(
            task,
            "    {}: {}",
            crate::env::Vocab::plural(k),
            yq(&format!("of_kind('{k}')"))
        );
    }
    if !p.init.is_empty() {
        let _ = writeln!(task, "  start:");
    }
    for (f, args) in &p.init {
        let args: Vec<String> = args.iter().map(|a| quote(a)).collect();
        let _ = writeln!(
            task,
            "    - {}",
            yq(&format!("{}({})", facts[f], args.join(", ")))
        );
    }
    let _ = writeln!(
        task,
        "instruction: {}\ngoal: {}\nmax_steps: 1000",
        yq(&format!("solve the PDDL problem {}", p.name)),
        yq(&expr(&p.goal, &facts, &const_term))
    );

    let mut format = String::new();
    let _ = writeln!(
        format,
        "# Imported from PDDL by `monologue from-pddl`: PDDL plan lines."
    );
    let _ = writeln!(
        format,
        "kind: format\nname: {}\ndescription: {}\nepisode_start: instruction\nstop: [\"\\n\"]\nkinds:\n  instruction:\n    pattern: \"Goal: {{instruction}}\\n\"\n    continues: true\n  action:\n    cue: '{{step:int}}.'\n    forms:",
        yq(&d.name),
        yq(&format!("PDDL plan lines of domain {}", d.name))
    );
    for ((a, ps), skill) in d.actions.iter().zip(&skill_params).zip(&skills) {
        let slots: String = ps.iter().map(|(_, x)| format!(" {{{x}:object}}")).collect();
        let _ = writeln!(
            format,
            "      {}: {}",
            yq(skill),
            yq(&format!("({}{slots})", a.name))
        );
    }
    let _ = writeln!(
        format,
        "      {stop}: {}\nflow: |\n  say instruction\n  repeat at most max_steps {{\n    plan action\n    stop if action.form == \"{stop}\"\n    act\n  }}\n  end max_steps",
        yq("done.")
    );
    Imported {
        env,
        task,
        format,
        renamed: namer.renamed,
    }
}

/// A formula in the expression language.
fn expr(g: &Gd, facts: &BTreeMap<&String, String>, term: &dyn Fn(&Term) -> String) -> String {
    match g {
        Gd::And(xs) if xs.is_empty() => "true".to_string(),
        Gd::And(xs) => xs
            .iter()
            .map(|x| match x {
                Gd::And(ys) if ys.len() > 1 => format!("({})", expr(x, facts, term)),
                _ => expr(x, facts, term),
            })
            .collect::<Vec<_>>()
            .join(" and "),
        Gd::Not(x) => match x.as_ref() {
            Gd::Eq(a, b) => format!("{} != {}", term(a), term(b)),
            Gd::Atom(..) => format!("not {}", expr(x, facts, term)),
            _ => format!("not ({})", expr(x, facts, term)),
        },
        Gd::Atom(p, args) => format!(
            "{}({})",
            facts[p],
            args.iter().map(term).collect::<Vec<_>>().join(", ")
        ),
        Gd::Eq(a, b) => format!("{} == {}", term(a), term(b)),
    }
}

/// Writes the three files into `out` (made if missing): env.yaml,
/// task.yaml, format.yaml.
pub fn write(i: &Imported, out: &Path) -> Result<Vec<PathBuf>> {
    crate::output::create_dir_within(out, out)?;
    let mut written = vec![];
    for (name, text) in [
        ("env.yaml", &i.env),
        ("task.yaml", &i.task),
        ("format.yaml", &i.format),
    ] {
        let p = out.join(name);
        crate::output::write_file(&p, text.as_bytes())?;
        written.push(p);
    }
    Ok(written)
}
