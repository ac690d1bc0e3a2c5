//! What an expression's value is, found without running it: a condition
//! must be true or false (`goal: "3"` is not a goal), and a text literal
//! compared with a value that names things must name one of them
//! (`held == 'sprit'` can never hold in an env with no sprit).

use super::scope::Scope;
use crate::env::{Param, ValueKind};
use crate::lang::LangError;
use crate::lang::expr::{ArithOp, CmpOp, Expr, ExprKind, Lit};
use crate::lang::pattern::SlotType;
use crate::spec::types::ArgType;
use indexmap::IndexMap;

/// What a name-valued text names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Names {
    Object,
    Location,
    /// An object, a location or a drawer.
    Place,
    Drawer,
    Color,
    Kind,
    Category,
    Skill,
}

/// The type of a value.
#[derive(Clone, Debug, PartialEq)]
pub enum Ty {
    Bool,
    Int,
    Num,
    /// Text, and what it names, if it names things of the env.
    Text(Option<Names>),
    List(Box<Ty>),
    /// Fields in the order they are declared (hints list them so).
    Record(IndexMap<String, Ty>),
    None,
    /// Not known here (a value whose type depends on the run).
    Any,
}

/// A declared type in words, for messages ("a location", "an integer").
pub fn type_words(t: ArgType) -> &'static str {
    match t {
        ArgType::Object => "an object",
        ArgType::Location => "a location",
        ArgType::Place => "a place (an object, location or drawer)",
        ArgType::Drawer => "a drawer",
        ArgType::Color => "a color",
        ArgType::Str => "text",
        ArgType::Int => "an integer",
        ArgType::Action => "an action",
    }
}

/// Whether a value of type `t` may be passed where `want` is declared (or
/// returned where it is): what check knows to be of another type is
/// refused, what it cannot tell (`Any`) is allowed. A name may be none.
pub fn arg_fits(want: ArgType, t: &Ty) -> bool {
    let names = |ok: &[Names]| match t {
        Ty::Any | Ty::None | Ty::Text(None) => true,
        Ty::Text(Some(n)) => ok.contains(n),
        _ => false,
    };
    match want {
        ArgType::Int => matches!(t, Ty::Int | Ty::Any),
        ArgType::Str | ArgType::Action => matches!(t, Ty::Any | Ty::None | Ty::Text(_)),
        ArgType::Object => names(&[Names::Object, Names::Place]),
        ArgType::Location => names(&[Names::Location, Names::Place]),
        ArgType::Place => names(&[Names::Object, Names::Location, Names::Place, Names::Drawer]),
        ArgType::Drawer => names(&[Names::Drawer, Names::Place]),
        ArgType::Color => names(&[Names::Color]),
    }
}

impl Ty {
    /// The type in words, for messages.
    pub fn describe(&self) -> &'static str {
        match self {
            Ty::Bool => "a condition",
            Ty::Int => "an integer",
            Ty::Num => "a number",
            Ty::Text(Some(Names::Object)) => "an object",
            Ty::Text(Some(Names::Location)) => "a location",
            Ty::Text(_) => "text",
            Ty::List(_) => "a list",
            Ty::Record(_) => "a record",
            Ty::None => "none",
            Ty::Any => "a value",
        }
    }

    fn element(&self) -> Ty {
        match self {
            Ty::List(t) => (**t).clone(),
            _ => Ty::Any,
        }
    }
}

/// The type of a pattern slot's value.
pub fn slot_ty(t: &SlotType) -> Ty {
    match t {
        SlotType::Int => Ty::Int,
        SlotType::Bool { .. } => Ty::Bool,
        SlotType::List { .. } => Ty::List(Box::new(Ty::Text(None))),
        SlotType::Named(a) => arg_ty(*a),
        _ => Ty::Text(None),
    }
}

/// The type of a skill argument's value.
pub fn arg_ty(a: ArgType) -> Ty {
    match a {
        ArgType::Object => Ty::Text(Some(Names::Object)),
        ArgType::Location => Ty::Text(Some(Names::Location)),
        ArgType::Place => Ty::Text(Some(Names::Place)),
        ArgType::Drawer => Ty::Text(Some(Names::Drawer)),
        ArgType::Color => Ty::Text(Some(Names::Color)),
        ArgType::Str | ArgType::Action => Ty::Text(None),
        ArgType::Int => Ty::Int,
    }
}

impl Scope<'_> {
    /// The type of an expression; literal problems go to `errs`.
    pub fn infer(&self, e: &Expr, errs: &mut Vec<LangError>) -> Ty {
        let mut locals = vec![];
        self.ty(e, &mut locals, errs)
    }

    /// Checks that an expression is a condition (`what` names it in
    /// messages). An event kind alone is one: whether this step has such an
    /// event (`if ask { ask human }`).
    pub fn condition(&self, e: &Expr, what: &str, errs: &mut Vec<LangError>) {
        let t = self.infer(e, errs);
        if !matches!(t, Ty::Bool | Ty::Any | Ty::Record(_)) {
            errs.push(
                LangError::new(
                    format!("{what} must be true or false, but this is {}", t.describe()),
                    e.span,
                )
                .hint(match t {
                    Ty::List(_) => "compare it: `len(x) > 0`, or test each item with `all` / `any`",
                    Ty::Text(_) | Ty::None => "compare it: `held != none`, `x == 'coke'`",
                    _ => "compare it with `==`, `<`, ...",
                }),
            );
        }
    }

    fn ty(&self, e: &Expr, locals: &mut Vec<(String, Ty)>, errs: &mut Vec<LangError>) -> Ty {
        match &e.kind {
            ExprKind::Lit(Lit::None) => Ty::None,
            ExprKind::Lit(Lit::Bool(_)) => Ty::Bool,
            ExprKind::Lit(Lit::Int(_)) => Ty::Int,
            ExprKind::Lit(Lit::Float(_)) => Ty::Num,
            ExprKind::Lit(Lit::Str(_)) => Ty::Text(None),
            ExprKind::Var(n) => locals
                .iter()
                .rev()
                .find(|(l, _)| l == n)
                .map(|(_, t)| t.clone())
                .or_else(|| self.vars.get(n).cloned())
                .unwrap_or(Ty::Any),
            ExprKind::Field(base, f) => match self.ty(base, locals, errs) {
                Ty::Record(fields) => fields.get(f).cloned().unwrap_or(Ty::Any),
                _ => Ty::Any,
            },
            ExprKind::Index(base, i) => {
                self.ty(i, locals, errs);
                self.ty(base, locals, errs).element()
            }
            ExprKind::Call(name, args) => {
                let tys: Vec<Ty> = args.iter().map(|a| self.ty(a, locals, errs)).collect();
                if matches!(name.as_str(), "count" | "first")
                    && let ([a], [t]) = (args.as_slice(), tys.as_slice())
                    && !matches!(t, Ty::List(_) | Ty::Any)
                {
                    errs.push(
                        LangError::new(
                            format!("`{name}` takes a list, but this is {}", t.describe()),
                            a.span,
                        )
                        .hint("give it a list: a kind's plural (`pallets`), a list `[a, b]` or a filter `[p in pallets if on(p, s)]`"),
                    );
                }
                if let Some(p) = self.predicates.iter().find(|p| &p.name == name)
                    && let Some(want) = &p.typed_args
                {
                    for ((a, t), w) in args.iter().zip(&tys).zip(want) {
                        if !arg_fits(*w, t) {
                            errs.push(
                                LangError::new(
                                    format!(
                                        "`{name}` takes {} here, but this is {}",
                                        type_words(*w),
                                        t.describe()
                                    ),
                                    a.span,
                                )
                                .hint(format!(
                                    "pass {}: a parameter, a skill argument or a literal of that type, or an expression that gives one",
                                    type_words(*w)
                                )),
                            );
                        }
                    }
                }
                self.call_ty(name, &tys)
            }
            ExprKind::List(items) => {
                let tys: Vec<Ty> = items.iter().map(|a| self.ty(a, locals, errs)).collect();
                let first = tys.first().cloned().unwrap_or(Ty::Any);
                Ty::List(Box::new(if tys.iter().all(|t| *t == first) {
                    first
                } else {
                    Ty::Any
                }))
            }
            ExprKind::Not(a) => {
                self.ty(a, locals, errs);
                Ty::Bool
            }
            ExprKind::And(items) | ExprKind::Or(items) => {
                for a in items {
                    self.ty(a, locals, errs);
                }
                Ty::Bool
            }
            ExprKind::Cmp(op, a, b) => {
                let (ta, tb) = (self.ty(a, locals, errs), self.ty(b, locals, errs));
                self.check_literals(*op, (a, &ta), (b, &tb), errs);
                let number = |t: &Ty| matches!(t, Ty::Int | Ty::Num | Ty::Any);
                if matches!(op, CmpOp::Lt | CmpOp::Le | CmpOp::Gt | CmpOp::Ge)
                    && !(number(&ta) && number(&tb))
                {
                    let bad = if number(&ta) { b } else { a };
                    errs.push(
                        LangError::new(
                            format!(
                                "cannot order {} and {}: `<`, `<=`, `>`, `>=` compare numbers",
                                ta.describe(),
                                tb.describe()
                            ),
                            bad.span,
                        )
                        .hint("compare counts or integers, e.g. `count([p in pallets if on(p, s)]) < 2`; test names with `==` / `!=`"),
                    );
                }
                Ty::Bool
            }
            ExprKind::Arith(op, a, b) => {
                let (ta, tb) = (self.ty(a, locals, errs), self.ty(b, locals, errs));
                let number = |t: &Ty| matches!(t, Ty::Int | Ty::Num | Ty::Any);
                match (op, &ta, &tb) {
                    (ArithOp::Add, Ty::List(_), Ty::List(_) | Ty::Any)
                    | (ArithOp::Sub, Ty::List(_), _) => ta,
                    (_, Ty::Int, Ty::Int) => Ty::Int,
                    (_, Ty::Any, _)
                        if !matches!(tb, Ty::Bool | Ty::Text(_) | Ty::Record(_) | Ty::None) =>
                    {
                        Ty::Any
                    }
                    _ if number(&ta) && number(&tb) => Ty::Num,
                    _ => {
                        let (verb, with) = match op {
                            ArithOp::Add => ("add", "to"),
                            ArithOp::Sub => ("subtract", "from"),
                        };
                        errs.push(
                            LangError::new(
                                format!("cannot {verb} {} {with} {}", tb.describe(), ta.describe()),
                                e.span,
                            )
                            .hint("`+` and `-` take two numbers, a list and a list (`+`), or a list and what to take out of it (`-`)"),
                        );
                        Ty::Any
                    }
                }
            }
            ExprKind::Quant {
                var, domain, body, ..
            } => {
                let d = self.ty(domain, locals, errs).element();
                locals.push((var.clone(), d));
                self.condition_in(body, "the body of `all` / `any`", locals, errs);
                locals.pop();
                Ty::Bool
            }
            ExprKind::Filter { var, domain, cond } => {
                let td = self.ty(domain, locals, errs);
                if !matches!(td, Ty::List(_) | Ty::Any) {
                    errs.push(
                        LangError::new(
                            format!(
                                "`[{var} in ... if ...]` ranges over a list, but this is {}",
                                td.describe()
                            ),
                            domain.span,
                        )
                        .hint("range over a kind's plural (`pallets`), `objects`, `tagged('shelf')` or a list `[a, b]`"),
                    );
                }
                let d = td.element();
                locals.push((var.clone(), d.clone()));
                self.condition_in(cond, "the condition of a filter", locals, errs);
                locals.pop();
                Ty::List(Box::new(d))
            }
        }
    }

    fn condition_in(
        &self,
        e: &Expr,
        what: &str,
        locals: &mut Vec<(String, Ty)>,
        errs: &mut Vec<LangError>,
    ) {
        let t = self.ty(e, locals, errs);
        if !matches!(t, Ty::Bool | Ty::Any) {
            errs.push(
                LangError::new(
                    format!("{what} must be true or false, but this is {}", t.describe()),
                    e.span,
                )
                .hint("compare it: `color(b) == 'red'`, `kind(o) != 'bowl'`, `len(xs) > 0`"),
            );
        }
    }

    /// Text literals on one side of `==`, `!=`, `in` must be names of what
    /// the other side names.
    fn check_literals(
        &self,
        op: CmpOp,
        (a, ta): (&Expr, &Ty),
        (b, tb): (&Expr, &Ty),
        errs: &mut Vec<LangError>,
    ) {
        let named = |t: &Ty| match t {
            Ty::Text(Some(n)) => Some(*n),
            _ => None,
        };
        let lits = |e: &Expr| -> Vec<Literal> {
            match &e.kind {
                ExprKind::Lit(Lit::Str(s)) => vec![(s.clone(), e.span)],
                _ => vec![],
            }
        };
        let list_lits = |e: &Expr| -> Vec<Literal> {
            match &e.kind {
                ExprKind::List(items) => items
                    .iter()
                    .filter_map(|i| match &i.kind {
                        ExprKind::Lit(Lit::Str(s)) => Some((s.clone(), i.span)),
                        _ => None,
                    })
                    .collect(),
                _ => vec![],
            }
        };
        let pairs: Vec<(Names, Vec<Literal>)> = match op {
            CmpOp::Eq | CmpOp::Ne => {
                let mut v = vec![];
                if let Some(n) = named(tb) {
                    v.push((n, lits(a)));
                }
                if let Some(n) = named(ta) {
                    v.push((n, lits(b)));
                }
                v
            }
            CmpOp::In | CmpOp::NotIn => {
                let mut v = vec![];
                if let Some(n) = named(ta) {
                    v.push((n, list_lits(b)));
                }
                if let Some(n) = named(&tb.element()) {
                    v.push((n, lits(a)));
                }
                v
            }
            _ => vec![],
        };
        for (names, lits) in pairs {
            for (s, span) in lits {
                if let Some(e) = self.unknown(names, &s, span) {
                    errs.push(e);
                }
            }
        }
    }

    /// The error for a literal that names nothing of its kind in the env.
    fn unknown(&self, names: Names, s: &str, span: (usize, usize)) -> Option<LangError> {
        let v = self.vocab;
        let (what, valid): (&str, Vec<&str>) = match names {
            Names::Object => ("object", v.objects.keys().map(String::as_str).collect()),
            Names::Location => ("location", v.locations.keys().map(String::as_str).collect()),
            Names::Place => (
                "object, location or drawer",
                v.objects
                    .keys()
                    .chain(v.locations.keys())
                    .chain(v.drawers.iter())
                    .map(String::as_str)
                    .collect(),
            ),
            Names::Drawer => ("drawer", v.drawers.iter().map(String::as_str).collect()),
            Names::Color => ("color", v.colors.keys().map(String::as_str).collect()),
            Names::Kind => ("object kind", v.kinds.keys().map(String::as_str).collect()),
            Names::Category => (
                "category",
                v.categories.iter().map(String::as_str).collect(),
            ),
            Names::Skill => ("skill", self.skills.iter().map(String::as_str).collect()),
        };
        if valid.is_empty() || valid.iter().any(|x| x.eq_ignore_ascii_case(s)) {
            return None;
        }
        let hint = match crate::error::did_you_mean(s, valid.iter().copied()) {
            Some(d) => d,
            None if valid.len() <= 24 => crate::error::names_hint(s, &format!("{what}s"), &valid),
            None => format!("it can never equal an {what} of this env"),
        };
        Some(
            LangError::new(
                format!("`{s}` is not {} {what} of this env", article(what)),
                span,
            )
            .hint(hint),
        )
    }
}

/// A text literal and where it is.
type Literal = (String, (usize, usize));

fn article(w: &str) -> &'static str {
    if w.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

/// The type of a name-valued thing of this kind.
pub fn names_ty(p: Param) -> Option<Names> {
    Some(match p {
        Param::Object => Names::Object,
        Param::Location => Names::Location,
        Param::Place => Names::Place,
        Param::Drawer => Names::Drawer,
        Param::Color => Names::Color,
        Param::Kind => Names::Kind,
        Param::Category => Names::Category,
        Param::Tag | Param::Any => return None,
    })
}

/// The type of a value of this kind (`args`: the call's argument types,
/// for what depends on them).
pub fn kind_ty(k: ValueKind, args: &[Ty]) -> Ty {
    let first = args.first().cloned().unwrap_or(Ty::Any);
    match k {
        ValueKind::Bool => Ty::Bool,
        ValueKind::Int => Ty::Int,
        ValueKind::Num => Ty::Num,
        ValueKind::Text => Ty::Text(None),
        ValueKind::Name(p) => Ty::Text(names_ty(p)),
        ValueKind::Names(p) => Ty::List(Box::new(Ty::Text(names_ty(p)))),
        ValueKind::FirstArg => first,
        ValueKind::ItemOfFirstArg => first.element(),
    }
}
