//! Expressions and effects compiled against a task: the model's
//! preconditions, goals and effects with the action's arguments bound
//! become conditions on a state ([`Cond`]), values ([`Val`]) and effects
//! ([`Op`]). It is a partial evaluator with the evaluator's semantics:
//! what the state cannot change (the vocabulary, the task's names, facts no
//! effect touches, and anything no effect of the model changes at all) is
//! computed now; what it can becomes atoms (`held == 'coke'`: one
//! variable's value), derived relations (`on`, `location_of`, `stacked`,
//! `bottom`), or a few cases. Quantifiers expand over their (fixed) lists,
//! predicates are inlined. An error the evaluator would raise in every
//! state is [`Val::Error`] (a precondition or goal with one is false); an
//! expression this cannot express (an error in some states only, a list
//! that changes) is left to the evaluator as [`Cond::Opaque`].

use super::{Cond, List, Name, Obj, Op, Src, Sup, Task, Val, VarKind};
use crate::env::symbolic::free_names;
use crate::env::world::World;
use crate::lang::effect::Effect;
use crate::lang::evaluator::{Value, builtin, combine, compare};
use crate::lang::expr::{CmpOp, Expr, ExprKind, Lit};
use std::collections::{HashMap, HashSet};
use std::sync::Arc;

/// Most cases one split of arguments may produce before the expression is
/// left to the evaluator.
const MAX_CASES: usize = 100_000;
/// Deepest nesting of predicate calls (the compiler refuses recursion; this
/// is a guard).
const MAX_INLINE: usize = 64;
/// Most items of a filter `[x in xs if c]` whose condition the state
/// decides (the list is one case per combination of them).
const MAX_FILTER_OPEN: usize = 10;

/// What no effect of the model changes.
#[derive(Clone, Debug, Default)]
pub struct Rigid {
    pub supports: bool,
    pub held: bool,
    pub robot: bool,
    pub open: bool,
    /// Declared facts some effect adds or deletes.
    pub fluent_facts: HashSet<String>,
    /// Declared numbers some effect sets.
    pub fluent_numbers: HashSet<String>,
}

impl Rigid {
    /// What the effects of these actions change.
    pub fn of<'a>(effects: impl IntoIterator<Item = &'a Effect>) -> Rigid {
        let mut r = Rigid {
            supports: true,
            held: true,
            robot: true,
            open: true,
            fluent_facts: HashSet::new(),
            fluent_numbers: HashSet::new(),
        };
        fn walk(e: &Effect, r: &mut Rigid) {
            match e {
                Effect::Hold(_) | Effect::Put { .. } => {
                    r.supports = false;
                    r.held = false;
                }
                Effect::RobotAt(_) => r.robot = false,
                Effect::Open(..) => r.open = false,
                Effect::Add(f) | Effect::Del(f) => {
                    r.fluent_facts.insert(f.name.clone());
                }
                Effect::Set(f, _) => {
                    r.fluent_numbers.insert(f.name.clone());
                }
                Effect::When(_, then) => walk(then, r),
            }
        }
        for e in effects {
            walk(e, &mut r);
        }
        r
    }
}

/// The expression cannot be compiled (the caller leaves it to the evaluator).
#[derive(Debug)]
pub struct Unsup;

type Locals = Vec<(String, Val)>;

/// Compiles expressions against a task.
pub struct Compiler<'a> {
    pub t: &'a mut Task,
    /// The start world: vocabulary, task names, what no effect changes.
    pub w: &'a World,
    pub rigid: &'a Rigid,
    depth: usize,
    /// Predicate calls with fixed arguments, compiled once.
    memo: HashMap<(String, Vec<String>), Val>,
}

/// A condition from a boolean value.
fn bool_val(c: Cond) -> Val {
    match c {
        Cond::True => Val::Static(Value::Bool(true)),
        Cond::False => Val::Static(Value::Bool(false)),
        c => Val::Bool(c),
    }
}

/// `a and b and ...`, folded.
pub fn and(items: Vec<Cond>) -> Cond {
    let mut out = vec![];
    for c in items {
        match c {
            Cond::True => {}
            Cond::False => return Cond::False,
            Cond::And(xs) => out.extend(xs),
            c => out.push(c),
        }
    }
    match out.len() {
        0 => Cond::True,
        1 => out.pop().unwrap_or(Cond::True),
        _ => Cond::And(out),
    }
}

/// `a or b or ...`, folded.
pub fn or(items: Vec<Cond>) -> Cond {
    let mut out = vec![];
    for c in items {
        match c {
            Cond::False => {}
            Cond::True => return Cond::True,
            Cond::Or(xs) => out.extend(xs),
            c => out.push(c),
        }
    }
    match out.len() {
        0 => Cond::False,
        1 => out.pop().unwrap_or(Cond::False),
        _ => Cond::Or(out),
    }
}

/// `not c`, folded.
pub fn not(c: Cond) -> Cond {
    match c {
        Cond::True => Cond::False,
        Cond::False => Cond::True,
        Cond::Not(x) => *x,
        c => Cond::Not(Box::new(c)),
    }
}

/// A stable key of a fixed value (for memoizing predicate calls).
fn key(v: &Value) -> Option<String> {
    Some(match v {
        Value::None => "n".into(),
        Value::Bool(b) => format!("b{b}"),
        Value::Int(i) => format!("i{i}"),
        Value::Str(s) => format!("s{}", s.to_ascii_lowercase()),
        Value::Obj(s) => format!("o{}", s.to_ascii_lowercase()),
        Value::Loc(s) => format!("l{}", s.to_ascii_lowercase()),
        _ => return None,
    })
}

/// The names of a list's items (`World`'s `names_of`).
fn names_of(v: &Value) -> Option<Vec<String>> {
    v.as_list().map(|l| {
        l.iter()
            .filter_map(|x| x.as_name().map(str::to_string))
            .collect()
    })
}

impl<'a> Compiler<'a> {
    pub fn new(t: &'a mut Task, w: &'a World, rigid: &'a Rigid) -> Compiler<'a> {
        Compiler {
            t,
            w,
            rigid,
            depth: 0,
            memo: HashMap::new(),
        }
    }

    /// A condition at the top of a precondition or goal: an error is false,
    /// what cannot be compiled is evaluated as written.
    pub fn top(&mut self, e: &Expr, statics: &[(String, Value)]) -> Cond {
        let mut locals: Locals = statics
            .iter()
            .map(|(n, v)| (n.clone(), Val::Static(v.clone())))
            .collect();
        match self.val(e, &mut locals) {
            Ok(Val::Error) => Cond::False,
            Ok(v) => self.truth(v),
            Err(Unsup) => Cond::Opaque(Arc::new((e.clone(), statics.to_vec()))),
        }
    }

    /// A `when` condition: `None` when evaluating it fails in every state
    /// (the action then fails).
    fn when(&mut self, e: &Expr, statics: &[(String, Value)]) -> Option<Cond> {
        let mut locals: Locals = statics
            .iter()
            .map(|(n, v)| (n.clone(), Val::Static(v.clone())))
            .collect();
        match self.val(e, &mut locals) {
            Ok(Val::Error) => None,
            Ok(v) => Some(self.truth(v)),
            Err(Unsup) => Some(Cond::Opaque(Arc::new((e.clone(), statics.to_vec())))),
        }
    }

    /// An effect with the action's arguments bound.
    pub fn op(&mut self, e: &Effect, statics: &[(String, Value)]) -> Result<Op, Unsup> {
        let operand = |c: &mut Self, x: &Expr| -> Result<Val, Unsup> {
            let mut locals: Locals = statics
                .iter()
                .map(|(n, v)| (n.clone(), Val::Static(v.clone())))
                .collect();
            c.val(x, &mut locals)
        };
        Ok(match e {
            Effect::Hold(x) => Op::Hold(operand(self, x)?),
            Effect::Put { what, rel, place } => {
                Op::Put(operand(self, what)?, *rel, operand(self, place)?)
            }
            Effect::RobotAt(l) => Op::RobotAt(operand(self, l)?),
            Effect::Open(x, open) => Op::Open(operand(self, x)?, *open),
            Effect::Add(f) | Effect::Del(f) => Op::Fact(
                f.name.clone(),
                f.args
                    .iter()
                    .map(|a| operand(self, a))
                    .collect::<Result<_, _>>()?,
                matches!(e, Effect::Add(_)),
            ),
            Effect::Set(f, value) => Op::Num(
                f.name.clone(),
                f.args
                    .iter()
                    .map(|a| operand(self, a))
                    .collect::<Result<_, _>>()?,
                operand(self, value)?,
            ),
            Effect::When(c, then) => match self.when(c, statics) {
                None => Op::Fail,
                Some(c) => Op::When(c, Box::new(self.op(then, statics)?)),
            },
        })
    }

    // ------------------------------------------------------------ values

    /// The truth of a value as a condition (an error is false).
    fn truth(&self, v: Val) -> Cond {
        match v {
            Val::Static(x) => {
                if x.truthy() {
                    Cond::True
                } else {
                    Cond::False
                }
            }
            Val::Bool(c) => c,
            Val::Cases(cases) => or(cases
                .into_iter()
                .filter(|(x, _)| x.truthy())
                .map(|(_, c)| c)
                .collect()),
            Val::Src(s) => not(self.src_eq(s, &Value::None)),
            Val::Error => Cond::False,
        }
    }

    /// The cases of a value (an error has none).
    pub fn cases(&self, v: &Val) -> Vec<(Value, Cond)> {
        match v {
            Val::Static(x) => vec![(x.clone(), Cond::True)],
            Val::Cases(c) => c.clone(),
            Val::Bool(c) => vec![
                (Value::Bool(true), c.clone()),
                (Value::Bool(false), not(c.clone())),
            ],
            Val::Error => vec![],
            Val::Src(src) => self.t.src_cases(*src),
        }
    }

    fn case_count(&self, v: &Val) -> usize {
        match v {
            Val::Static(_) => 1,
            Val::Cases(c) => c.len(),
            Val::Bool(_) => 2,
            Val::Error => 0,
            Val::Src(src) => self.t.src_count(*src),
        }
    }

    fn src_eq(&self, s: Src, y: &Value) -> Cond {
        self.t.src_eq(s, y)
    }

    /// `a == b` as a condition.
    fn eq(&self, a: &Val, b: &Val) -> Cond {
        match (a, b) {
            (Val::Static(x), Val::Static(y)) => {
                if x.same(y) {
                    Cond::True
                } else {
                    Cond::False
                }
            }
            (Val::Src(s), Val::Static(y)) | (Val::Static(y), Val::Src(s)) => self.src_eq(*s, y),
            (Val::Src(s), Val::Src(r)) if s == r => Cond::True,
            (Val::Src(s), Val::Src(r)) => Cond::Same(*s, *r),
            (Val::Src(s), other) | (other, Val::Src(s)) => {
                // Expand the side with fewer cases.
                let (s, other) = if self.case_count(other) <= self.case_count(&Val::Src(*s)) {
                    (*s, other.clone())
                } else {
                    match other {
                        Val::Src(r) => (*r, Val::Src(*s)),
                        o => (*s, o.clone()),
                    }
                };
                or(self
                    .cases(&other)
                    .into_iter()
                    .map(|(x, c)| and(vec![c, self.src_eq(s, &x)]))
                    .collect())
            }
            _ => {
                let ys = self.cases(b);
                let mut out = vec![];
                for (x, c) in self.cases(a) {
                    for (y, d) in &ys {
                        if x.same(y) {
                            out.push(and(vec![c.clone(), d.clone()]));
                        }
                    }
                }
                or(out)
            }
        }
    }

    /// `f` over the cases of the arguments, merged.
    fn map(
        &mut self,
        args: &[Val],
        mut f: impl FnMut(&mut Self, &[Value]) -> Result<Val, Unsup>,
    ) -> Result<Val, Unsup> {
        if args.contains(&Val::Error) {
            return Ok(Val::Error);
        }
        if let Some(fixed) = args
            .iter()
            .map(|a| match a {
                Val::Static(x) => Some(x.clone()),
                _ => None,
            })
            .collect::<Option<Vec<Value>>>()
        {
            return f(self, &fixed);
        }
        let total = args
            .iter()
            .map(|a| self.case_count(a))
            .try_fold(1usize, |n, k| n.checked_mul(k))
            .unwrap_or(usize::MAX);
        if total > MAX_CASES {
            return Err(Unsup);
        }
        let mut combos: Vec<(Vec<Value>, Cond)> = vec![(vec![], Cond::True)];
        for a in args {
            let cs = self.cases(a);
            let mut next = vec![];
            for (vals, c) in &combos {
                for (x, d) in &cs {
                    let both = and(vec![c.clone(), d.clone()]);
                    if both == Cond::False {
                        continue;
                    }
                    let mut v = vals.clone();
                    v.push(x.clone());
                    next.push((v, both));
                }
            }
            combos = next;
        }
        let mut parts = vec![];
        for (vals, c) in combos {
            parts.push((c, f(self, &vals)?));
        }
        self.merge(parts)
    }

    /// One value from its values under exclusive conditions.
    fn merge(&self, parts: Vec<(Cond, Val)>) -> Result<Val, Unsup> {
        let parts: Vec<(Cond, Val)> = parts
            .into_iter()
            .filter(|(c, _)| *c != Cond::False)
            .collect();
        let errors = parts.iter().filter(|(_, v)| *v == Val::Error).count();
        if errors > 0 {
            return if errors == parts.len() {
                Ok(Val::Error)
            } else {
                Err(Unsup)
            };
        }
        let boolean = |v: &Val| matches!(v, Val::Bool(_) | Val::Static(Value::Bool(_)));
        if parts.iter().all(|(_, v)| boolean(v)) {
            return Ok(bool_val(or(parts
                .into_iter()
                .map(|(c, v)| and(vec![c, self.truth(v)]))
                .collect())));
        }
        let mut cases: Vec<(Value, Vec<Cond>)> = vec![];
        for (c, v) in parts {
            for (x, d) in self.cases(&v) {
                let both = and(vec![c.clone(), d]);
                if both == Cond::False {
                    continue;
                }
                match cases.iter_mut().find(|(y, _)| *y == x) {
                    Some((_, cs)) => cs.push(both),
                    None => cases.push((x, vec![both])),
                }
            }
        }
        let cases: Vec<(Value, Cond)> = cases.into_iter().map(|(x, cs)| (x, or(cs))).collect();
        if let [(x, Cond::True)] = cases.as_slice() {
            return Ok(Val::Static(x.clone()));
        }
        Ok(Val::Cases(cases))
    }

    fn world_var(&self, name: &str) -> Option<Val> {
        if let Some(v) = self.w.names.get(name) {
            return Some(Val::Static(v.clone()));
        }
        match name {
            "held" if !self.rigid.held => Some(Val::Src(Src::Held)),
            "robot" if !self.rigid.robot => Some(Val::Src(Src::Robot)),
            _ => self.w.var(name).map(Val::Static),
        }
    }

    /// Compiles an expression.
    pub fn val(&mut self, e: &Expr, l: &mut Locals) -> Result<Val, Unsup> {
        Ok(match &e.kind {
            ExprKind::Lit(lit) => Val::Static(match lit {
                Lit::None => Value::None,
                Lit::Bool(b) => Value::Bool(*b),
                Lit::Int(i) => Value::Int(*i),
                Lit::Float(f) => Value::Float(*f),
                Lit::Str(s) => Value::Str(s.clone()),
            }),
            ExprKind::Var(name) => {
                if let Some((_, v)) = l.iter().rev().find(|(n, _)| n == name) {
                    v.clone()
                } else if let Some(v) = self.world_var(name) {
                    v
                } else {
                    self.call(name, &[])?
                }
            }
            ExprKind::Field(base, field) => {
                let b = self.val(base, l)?;
                let field = field.clone();
                self.map(&[b], |c, v| match &v[0] {
                    Value::Record(r) => {
                        Ok(Val::Static(r.get(&field).cloned().unwrap_or(Value::None)))
                    }
                    Value::None => Ok(Val::Static(Value::None)),
                    other => c.call(&field, &[Val::Static(other.clone())]),
                })?
            }
            ExprKind::Index(base, idx) => {
                let b = self.val(base, l)?;
                if b == Val::Error {
                    return Ok(Val::Error);
                }
                let i = self.val(idx, l)?;
                self.map(&[b, i], |_, v| {
                    Ok(match (&v[0], &v[1]) {
                        (Value::List(items), Value::Int(i)) => {
                            let n = items.len() as i64;
                            let k = if *i < 0 { n + i } else { *i };
                            if k < 0 || k >= n {
                                Val::Error
                            } else {
                                Val::Static(items[k as usize].clone())
                            }
                        }
                        _ => Val::Error,
                    })
                })?
            }
            ExprKind::Call(name, args) => {
                let mut vals = vec![];
                for a in args {
                    let v = self.val(a, l)?;
                    if v == Val::Error {
                        return Ok(Val::Error);
                    }
                    vals.push(v);
                }
                self.call(name, &vals)?
            }
            ExprKind::List(items) => {
                let mut out = vec![];
                for x in items {
                    match self.val(x, l)? {
                        Val::Static(v) => out.push(v),
                        Val::Error => return Ok(Val::Error),
                        _ => return Err(Unsup),
                    }
                }
                Val::Static(Value::List(out))
            }
            ExprKind::Not(a) => match self.val(a, l)? {
                Val::Error => Val::Error,
                v => bool_val(not(self.truth(v))),
            },
            ExprKind::And(items) => self.junction(items, l, true)?,
            ExprKind::Or(items) => self.junction(items, l, false)?,
            ExprKind::Cmp(op, a, b) => {
                let x = self.val(a, l)?;
                if x == Val::Error {
                    return Ok(Val::Error);
                }
                let y = self.val(b, l)?;
                if y == Val::Error {
                    return Ok(Val::Error);
                }
                self.cmp(*op, x, y)?
            }
            ExprKind::Arith(op, a, b) => {
                let x = self.val(a, l)?;
                if x == Val::Error {
                    return Ok(Val::Error);
                }
                let y = self.val(b, l)?;
                let op = *op;
                self.map(&[x, y], |_, v| {
                    Ok(match combine(op, &v[0], &v[1]) {
                        Ok(r) => Val::Static(r),
                        Err(_) => Val::Error,
                    })
                })?
            }
            ExprKind::Quant {
                all,
                var,
                domain,
                body,
            } => {
                let items = match self.val(domain, l)? {
                    Val::Static(Value::List(items)) => items,
                    Val::Static(_) | Val::Error => return Ok(Val::Error),
                    _ => return Err(Unsup),
                };
                if let Some(c) = self.direct(*all, var, &items, body, l)? {
                    return Ok(bool_val(c));
                }
                let mut acc = vec![];
                for item in items {
                    l.push((var.clone(), Val::Static(item)));
                    let r = self.val(body, l);
                    l.pop();
                    match r? {
                        Val::Error if acc.is_empty() => return Ok(Val::Error),
                        Val::Error => return Err(Unsup),
                        v => match self.truth(v) {
                            Cond::True if *all => {}
                            Cond::False if !*all => {}
                            Cond::False => return Ok(bool_val(Cond::False)),
                            Cond::True => return Ok(bool_val(Cond::True)),
                            c => acc.push(c),
                        },
                    }
                }
                bool_val(if *all { and(acc) } else { or(acc) })
            }
            ExprKind::Filter { var, domain, cond } => {
                let items = match self.val(domain, l)? {
                    Val::Static(Value::List(items)) => items,
                    Val::Static(_) | Val::Error => return Ok(Val::Error),
                    _ => return Err(Unsup),
                };
                // The evaluator tests every item: an error in one is an
                // error of the whole list.
                let mut parts: Vec<(Value, Cond)> = vec![];
                for item in items {
                    l.push((var.clone(), Val::Static(item.clone())));
                    let r = self.val(cond, l);
                    l.pop();
                    match r? {
                        Val::Error => return Ok(Val::Error),
                        v => parts.push((item, self.truth(v))),
                    }
                }
                self.filtered(parts)?
            }
        })
    }

    /// The list of the items whose conditions hold: one case per
    /// combination of the conditions the state decides (at most
    /// 2^`MAX_FILTER_OPEN`; past that the evaluator decides).
    fn filtered(&self, parts: Vec<(Value, Cond)>) -> Result<Val, Unsup> {
        let open: Vec<usize> = (0..parts.len())
            .filter(|&i| !matches!(parts[i].1, Cond::True | Cond::False))
            .collect();
        if open.len() > MAX_FILTER_OPEN {
            return Err(Unsup);
        }
        let mut cases: Vec<(Value, Vec<Cond>)> = vec![];
        for mask in 0u32..(1u32 << open.len()) {
            let mut conds = vec![];
            let mut kept = vec![];
            for (i, (item, c)) in parts.iter().enumerate() {
                let keep = match open.iter().position(|&j| j == i) {
                    None => *c == Cond::True,
                    Some(bit) => {
                        let keep = mask & (1 << bit) != 0;
                        conds.push(if keep { c.clone() } else { not(c.clone()) });
                        keep
                    }
                };
                if keep {
                    kept.push(item.clone());
                }
            }
            let c = and(conds);
            if c == Cond::False {
                continue;
            }
            let v = Value::List(kept);
            match cases.iter_mut().find(|(x, _)| *x == v) {
                Some((_, cs)) => cs.push(c),
                None => cases.push((v, vec![c])),
            }
        }
        let cases: Vec<(Value, Cond)> = cases.into_iter().map(|(x, cs)| (x, or(cs))).collect();
        Ok(match cases.as_slice() {
            [(x, Cond::True)] => Val::Static(x.clone()),
            _ => Val::Cases(cases),
        })
    }

    /// `and` / `or`, left to right as the evaluator short-circuits.
    fn junction(&mut self, items: &[Expr], l: &mut Locals, all: bool) -> Result<Val, Unsup> {
        let mut acc = vec![];
        for x in items {
            match self.val(x, l)? {
                Val::Error if acc.is_empty() => return Ok(Val::Error),
                Val::Error => return Err(Unsup),
                v => match self.truth(v) {
                    Cond::True if all => {}
                    Cond::False if !all => {}
                    Cond::False => return Ok(bool_val(Cond::False)),
                    Cond::True => return Ok(bool_val(Cond::True)),
                    c => acc.push(c),
                },
            }
        }
        Ok(bool_val(if all { and(acc) } else { or(acc) }))
    }

    /// `any o in objects: on(o, x)` and `any o in objects: on(x, o)` (and
    /// their `all ... not` forms) over every object of the scene: something
    /// rests on `x` through a tower only if something rests on it directly,
    /// and `x` rests on some object only if it rests on one directly. The
    /// direct form reads one or two variables instead of following towers.
    fn direct(
        &mut self,
        all: bool,
        var: &str,
        items: &[Value],
        body: &Expr,
        l: &mut Locals,
    ) -> Result<Option<Cond>, Unsup> {
        if self.rigid.supports {
            return Ok(None);
        }
        let (negated, call) = match &body.kind {
            ExprKind::Not(inner) if all => (true, inner.as_ref()),
            _ if !all => (false, body),
            _ => return Ok(None),
        };
        let ExprKind::Call(f, args) = &call.kind else {
            return Ok(None);
        };
        if !matches!(f.as_str(), "on" | "in") || args.len() != 2 {
            return Ok(None);
        }
        let mentions = |e: &Expr| {
            let mut names = vec![];
            free_names(e, &mut vec![], &mut names);
            names.iter().any(|n| n == var)
        };
        let is_var = |e: &Expr| matches!(&e.kind, ExprKind::Var(n) if n == var);
        // The list must be the scene's objects.
        let mut ids: Vec<Name> = vec![];
        for it in items {
            match it {
                Value::Obj(n) => match self.t.names.get(n) {
                    Some(id) => ids.push(id),
                    None => return Ok(None),
                },
                _ => return Ok(None),
            }
        }
        ids.sort_unstable();
        ids.dedup();
        let mut objs = self.t.objects.clone();
        objs.sort_unstable();
        objs.dedup();
        if ids != objs {
            return Ok(None);
        }
        let direct = |t: &mut Task, o: Obj, x: Name| -> Cond {
            let a = t.sup(Sup::Object(x));
            let b = t.sup(Sup::Inside(x));
            or(vec![Cond::Is(o, a), Cond::Is(o, b)])
        };
        let c = if is_var(&args[0]) && !mentions(&args[1]) {
            // Something rests on x.
            let x = match self.val(&args[1], l)? {
                Val::Static(v) => v,
                _ => return Ok(None),
            };
            let xn = x.as_name().unwrap_or("");
            let xid = self.t.intern(xn);
            if self.t.is_location(xid) {
                return Ok(None);
            }
            let n = self.t.objects.len() as Obj;
            or((0..n).map(|o| direct(self.t, o, xid)).collect())
        } else if is_var(&args[1]) && !mentions(&args[0]) {
            // x rests on some object.
            let x = match self.val(&args[0], l)? {
                Val::Static(v) => v,
                _ => return Ok(None),
            };
            let xid = self.t.intern(x.as_name().unwrap_or(""));
            match self.t.obj(xid) {
                None => Cond::False,
                Some(o) => {
                    let targets = self.t.objects.clone();
                    or(targets.into_iter().map(|y| direct(self.t, o, y)).collect())
                }
            }
        } else {
            return Ok(None);
        };
        Ok(Some(if negated { not(c) } else { c }))
    }

    fn cmp(&mut self, op: CmpOp, x: Val, y: Val) -> Result<Val, Unsup> {
        match op {
            CmpOp::Eq | CmpOp::Ne if !matches!((&x, &y), (Val::Static(_), Val::Static(_))) => {
                let c = self.eq(&x, &y);
                Ok(bool_val(if op == CmpOp::Eq { c } else { not(c) }))
            }
            CmpOp::In | CmpOp::NotIn => {
                let c = match &y {
                    Val::Static(Value::List(items)) if !matches!(x, Val::Static(_)) => or(items
                        .iter()
                        .map(|it| self.eq(&x, &Val::Static(it.clone())))
                        .collect()),
                    _ => {
                        return self.map(&[x, y], |_, v| {
                            Ok(match compare(op, &v[0], &v[1]) {
                                Ok(b) => Val::Static(Value::Bool(b)),
                                Err(_) => Val::Error,
                            })
                        });
                    }
                };
                Ok(bool_val(if op == CmpOp::In { c } else { not(c) }))
            }
            _ => self.map(&[x, y], |_, v| {
                Ok(match compare(op, &v[0], &v[1]) {
                    Ok(b) => Val::Static(Value::Bool(b)),
                    Err(_) => Val::Error,
                })
            }),
        }
    }

    /// A function call, as the evaluator makes it: builtins, then the world's
    /// functions, facts and predicates.
    fn call(&mut self, name: &str, args: &[Val]) -> Result<Val, Unsup> {
        if args.len() == 1 && matches!(name, "len" | "count" | "first" | "distinct" | "name") {
            let name = name.to_string();
            return self.map(args, |_, v| {
                Ok(match builtin(&name, v) {
                    Some(Ok(r)) => Val::Static(r),
                    _ => Val::Error,
                })
            });
        }
        let w = self.w;
        let vocab = &w.vocab;
        let state_free = |c: &Self| c.rigid.supports && c.rigid.robot;
        let on_like = matches!(name, "on" | "in") && args.len() == 2;
        let fact = vocab.facts.get(name).is_some_and(|p| p.len() == args.len());
        let number = vocab
            .numbers
            .get(name)
            .filter(|d| d.params.len() == args.len());
        match (name, args.len()) {
            _ if number.is_some() => {
                let fluent = self.rigid.fluent_numbers.contains(name);
                let (lo, hi) = number.map_or((0, 0), |d| (d.lo, d.hi));
                self.map(args, |c, v| {
                    if !fluent {
                        return Ok(Val::Static(match w.call_pure(name, v) {
                            Some(Ok(r)) => r,
                            _ => return Ok(Val::Error),
                        }));
                    }
                    let ids = v
                        .iter()
                        .map(|a| c.t.intern(a.as_name().unwrap_or("")))
                        .collect();
                    let var = c.t.var(VarKind::Num(name.to_string(), ids));
                    Ok(Val::Cases(
                        (lo..=hi)
                            .zip(0u32..)
                            .map(|(x, i)| (Value::Int(x), Cond::Is(var, i)))
                            .collect(),
                    ))
                })
            }
            _ if on_like => self.map(args, |c, v| {
                let (a, b) = (v[0].as_name().unwrap_or(""), v[1].as_name().unwrap_or(""));
                if state_free(c) {
                    return Ok(Val::Static(Value::Bool(w.on(a, b))));
                }
                let bid = c.t.intern(b);
                if c.t.is_location(bid) {
                    return Ok(bool_val(c.at_loc(a, bid)));
                }
                let aid = c.t.intern(a);
                Ok(bool_val(match c.t.obj(aid) {
                    Some(o) => Cond::On(o, bid),
                    None => Cond::False,
                }))
            }),
            ("at", 2) => self.map(args, |c, v| {
                let (a, b) = (v[0].as_name().unwrap_or(""), v[1].as_name().unwrap_or(""));
                if state_free(c) {
                    return Ok(Val::Static(Value::Bool(
                        w.base_location(a)
                            .is_some_and(|l| l.eq_ignore_ascii_case(b)),
                    )));
                }
                let bid = c.t.intern(b);
                Ok(bool_val(c.at_loc(a, bid)))
            }),
            ("stacked", 1) | ("bottom", 1) => {
                let stacked = name == "stacked";
                self.map(args, |c, v| {
                    let Some(items) = names_of(&v[0]) else {
                        return Ok(Val::Error);
                    };
                    if c.rigid.supports {
                        return Ok(Val::Static(match w.call_pure(name, &v[..1]) {
                            Some(Ok(r)) => r,
                            _ => return Ok(Val::Error),
                        }));
                    }
                    let list = Arc::new(c.list(items));
                    if stacked {
                        return Ok(bool_val(Cond::Stacked(list)));
                    }
                    let mut cases: Vec<(Value, Cond)> = list
                        .items
                        .iter()
                        .enumerate()
                        .map(|(i, n)| (Value::Obj(n.clone()), Cond::Bottom(list.clone(), Some(i))))
                        .collect();
                    cases.push((Value::None, Cond::Bottom(list.clone(), None)));
                    // Items of the same name are one case.
                    let mut merged: Vec<(Value, Cond)> = vec![];
                    for (x, c) in cases {
                        match merged.iter_mut().find(|(y, _)| *y == x) {
                            Some((_, d)) => *d = or(vec![d.clone(), c]),
                            None => merged.push((x, c)),
                        }
                    }
                    Ok(Val::Cases(merged))
                })
            }
            ("location_of", 1) => self.map(args, |c, v| {
                let a = v[0].as_name().unwrap_or("");
                if state_free(c) {
                    return Ok(Val::Static(
                        w.base_location(a).map(Value::Loc).unwrap_or(Value::None),
                    ));
                }
                let aid = c.t.intern(a);
                Ok(match c.t.obj(aid) {
                    Some(o) => Val::Src(Src::LocationOf(o)),
                    None => Val::Static(Value::None),
                })
            }),
            ("open", 1) => self.map(args, |c, v| {
                if c.rigid.open {
                    return Ok(Val::Static(match w.call_pure("open", v) {
                        Some(Ok(r)) => r,
                        _ => Value::Bool(false),
                    }));
                }
                let x = c.t.intern(v[0].as_name().unwrap_or(""));
                let var = c.t.var(VarKind::Open(x));
                Ok(bool_val(Cond::Is(var, 1)))
            }),
            (a, 1) if vocab.attributes.iter().any(|x| x == a) => self.map(args, |_, v| {
                Ok(match w.call_pure(name, v) {
                    Some(Ok(r)) => Val::Static(r),
                    _ => Val::Error,
                })
            }),
            ("is", 2) | ("color", 1) | ("kind", 1) | ("tagged", 1) => self.map(args, |_, v| {
                Ok(match w.call_pure(name, v) {
                    Some(Ok(r)) => Val::Static(r),
                    _ => Val::Error,
                })
            }),
            (kind, 1) if vocab.kinds.get(kind).is_some_and(|k| k.colored) => {
                self.map(args, |_, v| {
                    Ok(match w.call_pure(name, v) {
                        Some(Ok(r)) => Val::Static(r),
                        _ => Val::Error,
                    })
                })
            }
            _ if fact => {
                let fluent = self.rigid.fluent_facts.contains(name);
                self.map(args, |c, v| {
                    if !fluent {
                        return Ok(Val::Static(match w.call_pure(name, v) {
                            Some(Ok(r)) => r,
                            _ => Value::Bool(false),
                        }));
                    }
                    let ids = v
                        .iter()
                        .map(|a| c.t.intern(a.as_name().unwrap_or("")))
                        .collect();
                    let var = c.t.var(VarKind::Fact(name.to_string(), ids));
                    Ok(bool_val(Cond::Is(var, 1)))
                })
            }
            _ => match vocab.defined(name, args.len()) {
                Some(p) => {
                    let memo_key = args
                        .iter()
                        .map(|a| match a {
                            Val::Static(v) => key(v),
                            _ => None,
                        })
                        .collect::<Option<Vec<String>>>()
                        .map(|k| (name.to_string(), k));
                    if let Some(k) = &memo_key
                        && let Some(v) = self.memo.get(k)
                    {
                        return Ok(v.clone());
                    }
                    if self.depth >= MAX_INLINE {
                        return Err(Unsup);
                    }
                    let mut pl: Locals = p
                        .params
                        .iter()
                        .map(|(n, _)| n.clone())
                        .zip(args.iter().cloned())
                        .collect();
                    self.depth += 1;
                    let r = self.val(&p.body, &mut pl);
                    self.depth -= 1;
                    let v = match (r?, p.returns) {
                        (Val::Error, _) => Val::Error,
                        (v, None) => bool_val(self.truth(v)),
                        // A state's name (the robot's place, ...) is a
                        // name or none, which every name type allows.
                        (v @ Val::Src(_), Some(ret)) if ret.may_be_none() => v,
                        // A function's value, each case of the declared
                        // type, as the world checks it.
                        (v, Some(ret)) => self.map(&[v], |_, x| {
                            Ok(match ret.conform(x[0].clone()) {
                                Ok(x) => Val::Static(x),
                                Err(_) => Val::Error,
                            })
                        })?,
                    };
                    if let Some(k) = memo_key {
                        self.memo.insert(k, v.clone());
                    }
                    Ok(v)
                }
                None => Ok(Val::Error),
            },
        }
    }

    /// `base_location(a) == l` as a condition.
    fn at_loc(&mut self, a: &str, l: Name) -> Cond {
        let aid = self.t.intern(a);
        match self.t.obj(aid) {
            Some(o) if self.t.location_universe.contains(&l) => Cond::AtLoc(o, l),
            _ => Cond::False,
        }
    }

    fn list(&mut self, items: Vec<String>) -> List {
        let names: Vec<Name> = items.iter().map(|n| self.t.intern(n)).collect();
        let objs = names.iter().map(|n| self.t.obj(*n)).collect();
        List { items, names, objs }
    }
}
