//! Grounding with reachability: the actions that can happen in some state
//! reachable from the start, found as a fixpoint of the delete relaxation
//! (what can become true only grows). Each skill's arguments are bound one
//! at a time, and each conjunct of its precondition is tested as soon as
//! the arguments it reads are bound, against what can be true by then: a
//! binding that can never hold is cut before the next argument is bound,
//! so five object arguments over 45 objects do not mean 45^5 candidates.

use super::compile::{Compiler, Rigid, Unsup, and};
use super::{Cond, GroundAction, Name, Obj, Op, Sup, Task, Val, VarKind};
use crate::env::symbolic::arg_values;
use crate::env::symbolic::{Model, free_names};
use crate::env::world::World;
use crate::lang::evaluator::Value;
use crate::lang::expr::{Expr, ExprKind};
use crate::planner::{GiveUp, GiveUpReason};
use crate::spec::types::SkillArg;
use std::collections::{HashMap, HashSet};
use std::time::Instant;

/// Why no task was built.
#[derive(Debug)]
pub enum BuildError {
    /// The model uses something the grounded planner cannot express (the
    /// caller searches on the model's worlds instead).
    Unsupported(String),
    /// The budget ran out while grounding.
    GaveUp(GiveUp),
}

/// What grounding may spend.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Most ground actions.
    pub actions: usize,
    pub deadline: Option<Instant>,
    pub started: Instant,
}

/// What can be true: per variable, the values reached so far.
pub(super) struct Reached {
    pub domains: Vec<Vec<u32>>,
    has: HashSet<(u32, u32)>,
    /// Variables from here on were made after the start: a fact or an
    /// open-able thing the start does not name, false at the start.
    late: u32,
}

impl Reached {
    fn add(&mut self, v: u32, x: u32) -> bool {
        if v >= self.late && self.domains.get(v as usize).is_none_or(Vec::is_empty) {
            self.has.insert((v, 0));
            if self.domains.len() <= v as usize {
                self.domains.resize(v as usize + 1, vec![]);
            }
            self.domains[v as usize].push(0);
        }
        if !self.has.insert((v, x)) {
            return false;
        }
        if self.domains.len() <= v as usize {
            self.domains.resize(v as usize + 1, vec![]);
        }
        self.domains[v as usize].push(x);
        true
    }

    fn contains(&self, v: u32, x: u32) -> bool {
        self.has.contains(&(v, x)) || (x == 0 && self.values(v) == [0])
    }

    fn values(&self, v: u32) -> &[u32] {
        match self.domains.get(v as usize) {
            Some(d) if !d.is_empty() => d,
            _ => &[0],
        }
    }
}

/// Whether a condition (or, with `pos` false, its negation) can hold given
/// what can be true: an over-approximation (derived relations' negations,
/// towers and opaque expressions count as possible).
pub(super) fn possible(t: &Task, r: &Reached, c: &Cond, pos: bool) -> bool {
    match c {
        Cond::True => pos,
        Cond::False => !pos,
        Cond::Is(v, x) => {
            if pos {
                r.contains(*v, *x)
            } else {
                r.values(*v).iter().any(|y| y != x)
            }
        }
        Cond::On(a, b) => {
            !pos || chain(
                t,
                r,
                *a,
                |s| matches!(s, Sup::Object(x) | Sup::Inside(x) if x == *b),
            )
        }
        Cond::AtLoc(a, l) => {
            !pos || chain(t, r, *a, |s| match s {
                Sup::Location(x) => x == *l,
                Sup::Object(x) | Sup::Inside(x) => {
                    t.obj(x).is_none() && t.drawer_location.get(&x) == Some(l)
                }
                Sup::Held => r.contains(t.robot(), l + 1),
                Sup::Table => false,
            })
        }
        Cond::Same(a, b) => possible(t, r, &t.same_cases(*a, *b), pos),
        Cond::NoLoc(_) | Cond::Stacked(_) | Cond::Bottom(..) | Cond::Opaque(_) => true,
        Cond::Not(c) => possible(t, r, c, !pos),
        Cond::And(items) => {
            if pos {
                items.iter().all(|c| possible(t, r, c, true))
            } else {
                items.iter().any(|c| possible(t, r, c, false))
            }
        }
        Cond::Or(items) => {
            if pos {
                items.iter().any(|c| possible(t, r, c, true))
            } else {
                items.iter().all(|c| possible(t, r, c, false))
            }
        }
    }
}

/// Whether some chain of supports that can be true, from `a`, meets `hit`.
fn chain(t: &Task, r: &Reached, a: Obj, hit: impl Fn(Sup) -> bool) -> bool {
    let mut stack = vec![a];
    let mut seen = HashSet::from([a]);
    while let Some(o) = stack.pop() {
        for &v in r.values(o) {
            let s = t.sups[v as usize];
            if hit(s) {
                return true;
            }
            if let Sup::Object(x) | Sup::Inside(x) = s
                && let Some(c) = t.obj(x)
                && seen.insert(c)
            {
                stack.push(c);
            }
        }
    }
    false
}

/// What an effect can make true, each under its condition.
pub(super) fn adds(
    c: &mut Compiler,
    op: &Op,
    guard: Cond,
    out: &mut Vec<(Cond, Vec<(u32, u32)>)>,
) -> Result<(), Unsup> {
    let held = c.t.held();
    let names = |c: &mut Compiler, v: &Val| -> Vec<(Name, Cond)> {
        c.cases(v)
            .into_iter()
            .filter_map(|(x, cond)| x.as_name().map(|n| (n.to_string(), cond)))
            .collect::<Vec<_>>()
            .into_iter()
            .map(|(n, cond)| (c.t.intern(&n), cond))
            .collect()
    };
    // Every combination of the arguments' names, each under the guard and
    // the conditions that give those names (at most 100,000).
    let arg_combos =
        |c: &mut Compiler, args: &[Val], guard: Cond| -> Result<Vec<(Vec<Name>, Cond)>, Unsup> {
            let mut combos: Vec<(Vec<Name>, Cond)> = vec![(vec![], guard)];
            for a in args {
                let cases = names(c, a);
                let mut next = vec![];
                for (ids, g) in &combos {
                    for (n, cond) in &cases {
                        let mut ids = ids.clone();
                        ids.push(*n);
                        next.push((ids, and(vec![g.clone(), cond.clone()])));
                    }
                }
                if next.len() > 100_000 {
                    return Err(Unsup);
                }
                combos = next;
            }
            Ok(combos)
        };
    match op {
        Op::Hold(x) => {
            for (n, cond) in names(c, x) {
                if let Some(o) = c.t.obj(n) {
                    let h = c.t.sup(Sup::Held);
                    let canon = c.t.objects[o as usize];
                    out.push((
                        and(vec![guard.clone(), cond]),
                        vec![(o, h), (held, canon + 1)],
                    ));
                }
            }
        }
        Op::Put(what, rel, place) => {
            let places = names(c, place);
            for (n, cond) in names(c, what) {
                let Some(o) = c.t.obj(n) else { continue };
                for (p, pc) in &places {
                    let Some(sup) = c.t.put_support(*rel, *p) else {
                        continue;
                    };
                    let s = c.t.sup(sup);
                    let g = and(vec![guard.clone(), cond.clone(), pc.clone()]);
                    out.push((g.clone(), vec![(o, s)]));
                    out.push((and(vec![g, Cond::Is(held, n + 1)]), vec![(held, 0)]));
                }
            }
        }
        Op::RobotAt(l) => {
            let robot = c.t.robot();
            for (n, cond) in names(c, l) {
                if c.t.is_location(n) {
                    out.push((and(vec![guard.clone(), cond]), vec![(robot, n + 1)]));
                }
            }
        }
        Op::Open(x, open) => {
            for (n, cond) in names(c, x) {
                let v = c.t.var(VarKind::Open(n));
                out.push((and(vec![guard.clone(), cond]), vec![(v, u32::from(*open))]));
            }
        }
        Op::Fact(f, args, add) => {
            let combos = arg_combos(c, args, guard)?;
            for (ids, g) in combos {
                let v = c.t.var(VarKind::Fact(f.clone(), ids));
                out.push((g, vec![(v, u32::from(*add))]));
            }
        }
        Op::Num(f, args, value) => {
            let combos = arg_combos(c, args, guard)?;
            let values: Vec<(u32, Cond)> = c
                .cases(value)
                .into_iter()
                .filter_map(|(x, cond)| match x {
                    Value::Int(x) => c.t.number_index(f, x).map(|i| (i, cond)),
                    _ => None,
                })
                .collect();
            if combos.len().saturating_mul(values.len()) > 100_000 {
                return Err(Unsup);
            }
            for (ids, g) in combos {
                let v = c.t.var(VarKind::Num(f.clone(), ids));
                for (i, cond) in &values {
                    out.push((and(vec![g.clone(), cond.clone()]), vec![(v, *i)]));
                }
            }
        }
        Op::When(cond, then) => adds(c, then, and(vec![guard, cond.clone()]), out)?,
        Op::Fail => {}
    }
    Ok(())
}

/// Whether a condition may read one of the `written` variables (an opaque
/// expression may read anything; the derived relations read the supports,
/// the gripper and the robot). Linear in the condition, not in the scene.
fn reads_any(c: &Cond, written: &HashSet<u32>, n_objects: usize) -> bool {
    match c {
        Cond::True | Cond::False => false,
        Cond::Is(v, _) => written.contains(v),
        Cond::On(..)
        | Cond::AtLoc(..)
        | Cond::NoLoc(_)
        | Cond::Stacked(_)
        | Cond::Bottom(..)
        | Cond::Same(..) => written.iter().any(|v| *v <= n_objects as u32 + 1),
        Cond::Not(c) => reads_any(c, written, n_objects),
        Cond::And(xs) | Cond::Or(xs) => xs.iter().any(|c| reads_any(c, written, n_objects)),
        Cond::Opaque(_) => true,
    }
}

/// One skill to ground.
struct Schema<'m> {
    skill: &'m str,
    params: Vec<(String, SkillArg)>,
    values: Vec<Vec<Value>>,
    /// Precondition conjuncts, each with how many arguments it needs bound.
    conj: Vec<(usize, Expr)>,
    effects: &'m [crate::lang::effect::Effect],
}

/// A precondition's conjuncts: `and` at the top splits.
fn conjuncts(e: &Expr, out: &mut Vec<Expr>) {
    match &e.kind {
        ExprKind::And(items) => items.iter().for_each(|x| conjuncts(x, out)),
        _ => out.push(e.clone()),
    }
}

/// The deadline passed while grounding.
struct OutOfTime;

/// The grounded task of a model from a world, towards a goal.
pub fn build(
    model: &Model,
    skills: &[String],
    world: &World,
    goal: &Expr,
    limits: Limits,
) -> Result<Task, BuildError> {
    let mut t = Task::new(world);
    t.ties_across_skills = model.ties_across_skills;
    let offered: Vec<(&String, &crate::env::symbolic::ActionModel)> = model
        .actions
        .iter()
        .filter(|(s, _)| skills.contains(s))
        .collect();
    let rigid = Rigid::of(offered.iter().flat_map(|(_, m)| m.effects.iter()));
    let start = t.state_of(world);
    let mut reached = Reached {
        domains: vec![],
        has: HashSet::new(),
        late: start.len() as u32,
    };
    for (v, x) in start.iter().enumerate() {
        reached.add(v as u32, *x);
    }
    let mut c = Compiler::new(&mut t, world, &rigid);
    let mut goal_parts = vec![];
    conjuncts(goal, &mut goal_parts);
    let goal: Vec<Cond> = goal_parts.iter().map(|g| c.top(g, &[])).collect();

    let schemas: Vec<Schema> = offered
        .iter()
        .map(|(skill, m)| {
            let mut parts = vec![];
            if let Some(p) = &m.pre {
                conjuncts(p, &mut parts);
            }
            let conj = parts
                .into_iter()
                .map(|p| {
                    let mut names = vec![];
                    free_names(&p, &mut vec![], &mut names);
                    let ready = m
                        .params
                        .iter()
                        .rposition(|(n, _)| names.contains(n))
                        .map_or(0, |i| i + 1);
                    (ready, p)
                })
                .collect();
            Schema {
                skill,
                params: m.params.clone(),
                values: m.params.iter().map(|(_, a)| arg_values(world, a)).collect(),
                conj,
                effects: &m.effects,
            }
        })
        .collect();
    // Names of argument values, interned so effects can name them.
    for s in &schemas {
        for vs in &s.values {
            for v in vs {
                if let Some(n) = v.as_name() {
                    c.t.intern(n);
                }
            }
        }
    }

    // (schema, conjunct, bound argument indices) -> the conjunct compiled.
    let mut memo: HashMap<(usize, usize, Vec<u32>), Cond> = HashMap::new();
    let mut found: HashMap<(usize, Vec<u32>), usize> = HashMap::new();
    let mut actions: Vec<(usize, Vec<u32>, GroundAction)> = vec![];
    // Per action, which of its adds have been applied for good.
    let mut applied: Vec<Vec<bool>> = vec![];
    let give_up = |why: GiveUpReason| {
        BuildError::GaveUp(GiveUp {
            why,
            expanded: 0,
            depth: 0,
            ms: limits.started.elapsed().as_secs_f64() * 1000.0,
        })
    };
    loop {
        // Bindings whose conjuncts can all hold by now.
        for (si, s) in schemas.iter().enumerate() {
            let mut out = vec![];
            enumerate(
                &mut c,
                &reached,
                s,
                si,
                &mut vec![],
                &mut memo,
                &mut out,
                &limits,
            )
            .map_err(|OutOfTime| give_up(GiveUpReason::Time(budget_s(&limits))))?;
            for binding in out {
                if found.contains_key(&(si, binding.clone())) {
                    continue;
                }
                let statics: Vec<(String, Value)> = s
                    .params
                    .iter()
                    .enumerate()
                    .map(|(k, (n, _))| (n.clone(), s.values[k][binding[k] as usize].clone()))
                    .collect();
                let pre: Vec<Cond> = s
                    .conj
                    .iter()
                    .enumerate()
                    .map(|(j, (ready, _))| {
                        memo.get(&(si, j, binding[..*ready].to_vec()))
                            .cloned()
                            .unwrap_or(Cond::True)
                    })
                    .filter(|c| *c != Cond::True)
                    .collect();
                let mut ops = vec![];
                for e in s.effects {
                    ops.push(c.op(e, &statics).map_err(|Unsup| {
                        BuildError::Unsupported(format!(
                            "an effect of `{}` the grounded planner cannot express",
                            s.skill
                        ))
                    })?);
                }
                // What each effect can make true; a condition that reads what
                // an earlier effect of the action wrote is taken as possible.
                let mut add_list = vec![];
                let mut written: HashSet<u32> = HashSet::new();
                for op in &ops {
                    let mut mine = vec![];
                    adds(&mut c, op, Cond::True, &mut mine).map_err(|Unsup| {
                        BuildError::Unsupported(format!(
                            "an effect of `{}` has too many cases",
                            s.skill
                        ))
                    })?;
                    for (g, _) in &mut mine {
                        if reads_any(g, &written, c.t.objects.len()) {
                            *g = Cond::True;
                        }
                    }
                    for (_, atoms) in &mine {
                        written.extend(atoms.iter().map(|(v, _)| *v));
                    }
                    add_list.extend(mine);
                }
                let args = s
                    .params
                    .iter()
                    .zip(&statics)
                    .map(|((n, _), (_, v))| (n.clone(), v.as_name().unwrap_or("").to_string()))
                    .collect();
                found.insert((si, binding.clone()), actions.len());
                applied.push(vec![false; add_list.len()]);
                actions.push((
                    si,
                    binding,
                    GroundAction {
                        skill: s.skill.to_string(),
                        args,
                        pre,
                        ops,
                        adds: add_list,
                    },
                ));
                if actions.len() > limits.actions {
                    return Err(give_up(GiveUpReason::Grounding(limits.actions)));
                }
            }
        }
        // What the actions can make true now.
        let mut changed = false;
        for (i, (_, _, a)) in actions.iter().enumerate() {
            for (k, (g, atoms)) in a.adds.iter().enumerate() {
                if applied[i][k] || !possible(c.t, &reached, g, true) {
                    continue;
                }
                applied[i][k] = true;
                for &(v, x) in atoms {
                    changed |= reached.add(v, x);
                }
            }
        }
        if !changed {
            break;
        }
    }
    // Variables made after the start are false there.
    let start = c.t.state_of(world);
    drop(c);
    for (v, x) in start.iter().enumerate() {
        reached.add(v as u32, *x);
    }
    actions.sort_by(|a, b| (a.0, &a.1).cmp(&(b.0, &b.1)));
    t.actions = actions.into_iter().map(|(_, _, a)| a).collect();
    t.goal = goal;
    let mut domains = reached.domains;
    domains.resize(t.vars.len(), vec![]);
    for (v, d) in domains.iter_mut().enumerate() {
        if d.is_empty() {
            d.push(start.get(v).copied().unwrap_or(0));
        }
    }
    t.domains = domains;
    t.start = start;
    t.rigid = rigid;
    Ok(t)
}

fn budget_s(l: &Limits) -> f64 {
    l.deadline
        .map(|d| d.saturating_duration_since(l.started).as_secs_f64())
        .unwrap_or(0.0)
}

/// Every binding of a schema whose conjuncts can hold, each conjunct tested
/// when its arguments are bound (`Err`: out of time).
#[allow(clippy::too_many_arguments)]
fn enumerate(
    c: &mut Compiler,
    r: &Reached,
    s: &Schema,
    si: usize,
    binding: &mut Vec<u32>,
    memo: &mut HashMap<(usize, usize, Vec<u32>), Cond>,
    out: &mut Vec<Vec<u32>>,
    limits: &Limits,
) -> Result<(), OutOfTime> {
    let k = binding.len();
    for (j, (ready, e)) in s.conj.iter().enumerate() {
        if *ready != k {
            continue;
        }
        let key = (si, j, binding.clone());
        // Each round of the fixpoint asks again: the compiled conjunct is
        // read in place, not copied.
        let can = match memo.get(&key) {
            Some(cond) => possible(c.t, r, cond, true),
            None => {
                let statics: Vec<(String, Value)> = s
                    .params
                    .iter()
                    .take(k)
                    .enumerate()
                    .map(|(i, (n, _))| (n.clone(), s.values[i][binding[i] as usize].clone()))
                    .collect();
                let cond = c.top(e, &statics);
                let can = possible(c.t, r, &cond, true);
                memo.insert(key, cond);
                can
            }
        };
        if !can {
            return Ok(());
        }
    }
    if k == s.params.len() {
        out.push(binding.clone());
        return Ok(());
    }
    if let Some(d) = limits.deadline
        && Instant::now() > d
    {
        return Err(OutOfTime);
    }
    for i in 0..s.values[k].len() {
        binding.push(i as u32);
        let r2 = enumerate(c, r, s, si, binding, memo, out, limits);
        binding.pop();
        r2?;
    }
    Ok(())
}
