//! PDDL out: a declared model's grounded task ([`super::grounded::Task`]) as
//! a PDDL domain and problem, what `monologue pddl` writes and what
//! `planner: pddl` hands an external planner.
//!
//! The task is what the built-in planner searches, so the PDDL means what
//! the planner means: one PDDL action per reachable ground action (no
//! parameters; the skill and its arguments in `actions.json`), the state's
//! variables as predicates (what each object rests on, what the gripper
//! holds, where the robot is, what is open, each declared fact), objects
//! typed by their kind. Preconditions keep negations and disjunctions;
//! effects that happen only in some states are conditional effects, and an
//! effect that would fail in the env (holding a second thing) is a
//! precondition. The derived relations `on` (through towers and containers)
//! and `location_of` are fluents (`above`, `at-loc`) the effects keep true
//! with conditional effects, not `:derived` axioms: unified-planning 1.3's
//! reader (what checks this output) has no axioms, and the update is exact
//! for sequential plans. What PDDL cannot say (an expression the grounded
//! compiler leaves opaque, effects that read what an earlier effect of the
//! same action changed) is an [`Unexpressible`] naming it.

use super::grounded::{Cond, GroundAction, Name, Obj, Op, Src, Sup, Task, Val, VarKind};
use crate::lang::evaluator::Value;
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt::Write;

/// What the writer cannot express, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct Unexpressible(pub String);

impl std::fmt::Display for Unexpressible {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// One PDDL action: its name and the ground action it stands for.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PddlAction {
    pub name: String,
    pub skill: String,
    pub args: indexmap::IndexMap<String, String>,
    /// The ground action's index in the task.
    #[serde(skip)]
    pub index: usize,
}

/// A domain and a problem.
#[derive(Clone, Debug)]
pub struct Pddl {
    pub domain: String,
    pub problem: String,
    /// The PDDL actions, in the domain's order.
    pub actions: Vec<PddlAction>,
}

impl Pddl {
    /// The ground action a PDDL action name stands for (names compared
    /// without case, as PDDL does).
    pub fn action_index(&self, name: &str) -> Option<usize> {
        self.actions
            .iter()
            .find(|a| a.name.eq_ignore_ascii_case(name))
            .map(|a| a.index)
    }

    /// `actions.json`: each PDDL action name with its skill and arguments.
    pub fn actions_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(&self.actions).unwrap_or_default();
        s.push('\n');
        s
    }
}

/// A formula.
#[derive(Clone, Debug, PartialEq)]
enum F {
    True,
    False,
    Atom(String),
    Not(Box<F>),
    And(Vec<F>),
    Or(Vec<F>),
}

fn not(f: F) -> F {
    match f {
        F::True => F::False,
        F::False => F::True,
        F::Not(x) => *x,
        x => F::Not(Box::new(x)),
    }
}

fn and(items: Vec<F>) -> F {
    let mut out = vec![];
    for f in items {
        match f {
            F::True => {}
            F::False => return F::False,
            F::And(xs) => out.extend(xs),
            x => out.push(x),
        }
    }
    match out.len() {
        0 => F::True,
        1 => out.pop().unwrap_or(F::True),
        _ => F::And(out),
    }
}

fn or(items: Vec<F>) -> F {
    let mut out = vec![];
    for f in items {
        match f {
            F::False => {}
            F::True => return F::True,
            F::Or(xs) => out.extend(xs),
            x => out.push(x),
        }
    }
    match out.len() {
        0 => F::False,
        1 => out.pop().unwrap_or(F::False),
        _ => F::Or(out),
    }
}

impl F {
    fn render(&self, out: &mut String) {
        match self {
            F::True => out.push_str("(and)"),
            F::False => out.push_str("(or)"),
            F::Atom(a) => out.push_str(a),
            F::Not(x) => {
                out.push_str("(not ");
                x.render(out);
                out.push(')');
            }
            F::And(xs) | F::Or(xs) => {
                out.push_str(if matches!(self, F::And(_)) {
                    "(and"
                } else {
                    "(or"
                });
                for x in xs {
                    out.push(' ');
                    x.render(out);
                }
                out.push(')');
            }
        }
    }

    fn text(&self) -> String {
        let mut s = String::new();
        self.render(&mut s);
        s
    }

    fn uses_or(&self) -> bool {
        match self {
            F::Or(_) => true,
            F::Not(x) => matches!(**x, F::And(_)) || x.uses_or(),
            F::And(xs) => xs.iter().any(F::uses_or),
            _ => false,
        }
    }

    fn uses_not(&self) -> bool {
        match self {
            F::Not(_) => true,
            F::And(xs) | F::Or(xs) => xs.iter().any(F::uses_not),
            _ => false,
        }
    }
}

/// The pseudo-variable of the derived fluents (`above`, `at-loc`), for the
/// check that effects do not read what an earlier effect changed.
const DERIVED: u32 = u32::MAX;

/// A name as a PDDL identifier: lower case, letters, digits, `-` and `_`,
/// starting with a letter.
fn ident(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        let c = c.to_ascii_lowercase();
        if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
            out.push(c);
        } else if !out.ends_with('-') {
            out.push('-');
        }
    }
    let out = out.trim_matches('-').to_string();
    match out.chars().next() {
        Some(c) if c.is_ascii_alphabetic() => out,
        _ => format!("n-{out}"),
    }
}

/// PDDL's reserved words a type or object may not be called.
const RESERVED: &[&str] = &[
    "object", "either", "number", "name", "item", "location", "other", "and", "or", "not",
];

struct Writer<'a> {
    t: &'a Task,
    /// Each name's PDDL object.
    obj_name: HashMap<Name, String>,
    /// Names things can rest on or in (`above`'s second argument).
    bases: BTreeSet<Name>,
    /// Names `location_of` can give (`at-loc`'s second argument).
    places: BTreeSet<Name>,
    requirements: BTreeSet<&'static str>,
}

/// One effect on one variable, under a condition on the state before the
/// action.
struct Assign {
    cond: F,
    var: u32,
    val: u32,
}

/// One of the action's effects, compiled.
struct Effect {
    assigns: Vec<Assign>,
    /// Literal effects on the derived fluents, each under its condition.
    derived: Vec<(F, String, bool)>,
    /// When the action cannot happen because of this effect.
    fails: Vec<F>,
    /// The guard of a `when` effect (`True` for others).
    guard: Cond,
    reads: BTreeSet<u32>,
    writes: BTreeSet<u32>,
}

impl Default for Effect {
    fn default() -> Effect {
        Effect {
            assigns: vec![],
            derived: vec![],
            fails: vec![],
            guard: Cond::True,
            reads: BTreeSet::new(),
            writes: BTreeSet::new(),
        }
    }
}

impl<'a> Writer<'a> {
    fn new(t: &'a Task) -> Writer<'a> {
        let mut bases = BTreeSet::new();
        let mut places = BTreeSet::new();
        for s in &t.sups {
            match *s {
                Sup::Object(n) | Sup::Inside(n) => {
                    bases.insert(n);
                    if t.obj(n).is_none()
                        && let Some(l) = t.drawer_location(n)
                    {
                        places.insert(l);
                    }
                }
                Sup::Location(l) => {
                    places.insert(l);
                }
                _ => {}
            }
        }
        places.extend(t.location_universe.iter().copied());
        places.extend(t.robot_names.iter().copied());
        let mut obj_name = HashMap::new();
        let mut used: BTreeSet<String> = BTreeSet::new();
        let all: Vec<Name> = (0..names_len(t)).collect();
        for n in all {
            let mut id = ident(t.names.text(n));
            if RESERVED.contains(&id.as_str()) {
                id = format!("n-{id}");
            }
            let mut unique = id.clone();
            let mut k = 2;
            while used.contains(&unique) {
                unique = format!("{id}-{k}");
                k += 1;
            }
            used.insert(unique.clone());
            obj_name.insert(n, unique);
        }
        Writer {
            t,
            obj_name,
            bases,
            places,
            requirements: BTreeSet::from([":strips", ":typing"]),
        }
    }

    fn n(&self, n: Name) -> &str {
        self.obj_name.get(&n).map_or("?", String::as_str)
    }

    fn obj(&self, o: Obj) -> &str {
        self.n(self.t.objects[o as usize])
    }

    fn above(&self, a: Obj, b: Name) -> F {
        if self.bases.contains(&b) {
            F::Atom(format!("(above {} {})", self.obj(a), self.n(b)))
        } else {
            F::False
        }
    }

    fn at_loc(&self, a: Obj, l: Name) -> F {
        if self.places.contains(&l) {
            F::Atom(format!("(at-loc {} {})", self.obj(a), self.n(l)))
        } else {
            F::False
        }
    }

    /// Variable `v` has value `x`.
    fn is(&self, v: u32, x: u32) -> F {
        let t = self.t;
        match &t.vars[v as usize] {
            VarKind::Sup(o) => {
                let o = self.obj(*o);
                F::Atom(match t.sups[x as usize] {
                    Sup::Table => format!("(sup-table {o})"),
                    Sup::Held => format!("(sup-held {o})"),
                    Sup::Location(l) => format!("(sup-at {o} {})", self.n(l)),
                    Sup::Object(b) => format!("(sup-on {o} {})", self.n(b)),
                    Sup::Inside(b) => format!("(sup-in {o} {})", self.n(b)),
                })
            }
            VarKind::Held => F::Atom(match x {
                0 => "(handempty)".into(),
                x => format!("(holding {})", self.n(x - 1)),
            }),
            VarKind::Robot => F::Atom(match x {
                0 => "(robot-nowhere)".into(),
                x => format!("(robot-at {})", self.n(x - 1)),
            }),
            VarKind::Open(n) => {
                let a = F::Atom(format!("(open {})", self.n(*n)));
                if x == 0 { not(a) } else { a }
            }
            VarKind::Fact(f, args) => {
                let mut a = format!("(fact-{}", ident(f));
                for x in args {
                    a.push(' ');
                    a.push_str(self.n(*x));
                }
                a.push(')');
                let a = F::Atom(a);
                if x == 0 { not(a) } else { a }
            }
            // `from_task` refuses tasks with numbers before writing anything.
            VarKind::Num(..) => F::False,
        }
    }

    /// Whether variable `v` is two-valued (open, facts): one atom.
    fn binary(&self, v: u32) -> bool {
        matches!(
            self.t.vars[v as usize],
            VarKind::Open(_) | VarKind::Fact(..)
        )
    }

    fn cond(&mut self, c: &Cond) -> Result<F, Unexpressible> {
        let t = self.t;
        Ok(match c {
            Cond::True => F::True,
            Cond::False => F::False,
            Cond::Is(v, x) => {
                if !self.binary(*v) && !t.domains[*v as usize].contains(x) {
                    F::False
                } else {
                    self.is(*v, *x)
                }
            }
            Cond::On(a, b) => self.above(*a, *b),
            Cond::AtLoc(a, l) => self.at_loc(*a, *l),
            Cond::NoLoc(a) => {
                let at: Vec<F> = self.places.iter().map(|&l| self.at_loc(*a, l)).collect();
                not(or(at))
            }
            Cond::Stacked(l) => {
                if l.items.len() < 2 {
                    return Ok(if l.items.is_empty() {
                        F::False
                    } else {
                        F::True
                    });
                }
                let Some(objs) = l.objs.iter().copied().collect::<Option<Vec<Obj>>>() else {
                    return Ok(F::False);
                };
                // Item j rests directly on another item.
                let rests: Vec<F> = objs
                    .iter()
                    .map(|&o| self.rests_on_any(o, &l.names))
                    .collect();
                let one_bottom = or((0..objs.len())
                    .map(|j| {
                        let mut parts = vec![not(rests[j].clone())];
                        parts.extend(
                            (0..objs.len())
                                .filter(|&k| k != j)
                                .map(|k| rests[k].clone()),
                        );
                        and(parts)
                    })
                    .collect());
                // No item has two of the list's objects directly on or in it.
                let members: Vec<Obj> = (0..t.objects.len() as Obj)
                    .filter(|&o| l.names.contains(&t.objects[o as usize]))
                    .collect();
                let mut at_most_one = vec![];
                for &n in &l.names {
                    for (i, &x) in members.iter().enumerate() {
                        for &y in &members[i + 1..] {
                            at_most_one
                                .push(not(and(vec![self.directly(x, n), self.directly(y, n)])));
                        }
                    }
                }
                let mut parts = vec![one_bottom];
                parts.extend(at_most_one);
                and(parts)
            }
            Cond::Bottom(l, i) => {
                let rests = |w: &Self, k: usize| match l.objs[k] {
                    Some(o) => w.rests_on_any(o, &l.names),
                    None => F::False,
                };
                match i {
                    Some(i) => {
                        let mut parts: Vec<F> = (0..*i).map(|k| rests(self, k)).collect();
                        parts.push(not(rests(self, *i)));
                        and(parts)
                    }
                    None => and((0..l.objs.len()).map(|k| rests(self, k)).collect()),
                }
            }
            Cond::Same(a, b) => {
                let c = t.same_cases(*a, *b);
                self.cond(&c)?
            }
            Cond::Not(c) => not(self.cond(c)?),
            Cond::And(xs) => and(xs.iter().map(|x| self.cond(x)).collect::<Result<_, _>>()?),
            Cond::Or(xs) => or(xs.iter().map(|x| self.cond(x)).collect::<Result<_, _>>()?),
            Cond::Opaque(x) => {
                return Err(Unexpressible(format!(
                    "an expression the grounded planner evaluates on whole worlds (characters {}..{} of its text): {:?}",
                    x.0.span.0, x.0.span.1, x.0.kind
                )));
            }
        })
    }

    /// Object `o` rests directly on one of `names` (`sup-on`).
    fn rests_on_any(&self, o: Obj, names: &[Name]) -> F {
        let v = o;
        or(names
            .iter()
            .filter_map(|&b| self.t.sup_of(Sup::Object(b)))
            .filter(|x| self.t.domains[v as usize].contains(x))
            .map(|x| self.is(v, x))
            .collect())
    }

    /// Object `o` rests directly on or in `n`.
    fn directly(&self, o: Obj, n: Name) -> F {
        or([Sup::Object(n), Sup::Inside(n)]
            .into_iter()
            .filter_map(|s| self.t.sup_of(s))
            .filter(|x| self.t.domains[o as usize].contains(x))
            .map(|x| self.is(o, x))
            .collect())
    }

    /// The variables a condition reads.
    fn reads(&self, c: &Cond, out: &mut BTreeSet<u32>) {
        let t = self.t;
        match c {
            Cond::True | Cond::False | Cond::Opaque(_) => {}
            Cond::Is(v, _) => {
                out.insert(*v);
            }
            Cond::On(..) | Cond::AtLoc(..) | Cond::NoLoc(_) => {
                out.insert(DERIVED);
            }
            Cond::Stacked(_) | Cond::Bottom(..) => out.extend(0..t.objects.len() as u32),
            Cond::Same(a, b) => {
                for s in [a, b] {
                    match s {
                        Src::Held => out.insert(t.held()),
                        Src::Robot => out.insert(t.robot()),
                        Src::LocationOf(_) => out.insert(DERIVED),
                    };
                }
            }
            Cond::Not(c) => self.reads(c, out),
            Cond::And(xs) | Cond::Or(xs) => xs.iter().for_each(|x| self.reads(x, out)),
        }
    }

    /// The cases of an effect operand: each name (`None`: not a name, the
    /// effect fails) with its condition.
    fn cases(&self, v: &Val) -> Vec<(Option<Name>, Cond)> {
        let name = |x: &Value| x.as_name().and_then(|n| self.t.names.get(n));
        match v {
            Val::Static(x) => vec![(name(x), Cond::True)],
            Val::Src(s) => self
                .t
                .src_cases(*s)
                .into_iter()
                .map(|(x, c)| (name(&x), c))
                .collect(),
            Val::Cases(cs) => cs.iter().map(|(x, c)| (name(x), c.clone())).collect(),
            Val::Bool(_) | Val::Error => vec![(None, Cond::True)],
        }
    }

    /// One effect (with its guard from enclosing `when`s) compiled.
    fn effect(&mut self, op: &Op, guard: Cond, e: &mut Effect) -> Result<(), Unexpressible> {
        let t = self.t;
        let held = t.held();
        self.reads(&guard, &mut e.reads);
        let g = self.cond(&guard)?;
        match op {
            Op::When(c, then) => {
                let guard = super::grounded::and_conds(vec![guard, c.clone()]);
                return self.effect(then, guard, e);
            }
            Op::Fail => e.fails.push(g),
            Op::Num(f, _, _) => {
                return Err(Unexpressible(format!(
                    "`set {f}`: numbers have no PDDL here"
                )));
            }
            Op::Hold(x) => {
                for (n, c) in self.cases(x) {
                    self.reads(&c, &mut e.reads);
                    let c = and(vec![g.clone(), self.cond(&c)?]);
                    let (Some(n), Some(h)) = (n, t.sup_of(Sup::Held)) else {
                        e.fails.push(c);
                        continue;
                    };
                    let Some(o) = t.obj(n) else {
                        e.fails.push(c);
                        continue;
                    };
                    e.reads.insert(held);
                    let canon = t.objects[o as usize];
                    e.fails.push(and(vec![
                        c.clone(),
                        not(self.is(held, 0)),
                        not(self.is(held, canon + 1)),
                    ]));
                    self.set_support(e, &c, o, h);
                    e.assigns.push(Assign {
                        cond: c,
                        var: held,
                        val: canon + 1,
                    });
                }
            }
            Op::Put(what, rel, place) => {
                let places = self.cases(place);
                for (n, c) in self.cases(what) {
                    self.reads(&c, &mut e.reads);
                    let c = and(vec![g.clone(), self.cond(&c)?]);
                    for (p, pc) in &places {
                        self.reads(pc, &mut e.reads);
                        let c = and(vec![c.clone(), self.cond(pc)?]);
                        let found = n.zip(*p).and_then(|(n, p)| {
                            let o = t.obj(n)?;
                            let sup = t.put_support(*rel, p)?;
                            Some((n, o, t.sup_of(sup)?))
                        });
                        let Some((n, o, s)) = found else {
                            e.fails.push(c);
                            continue;
                        };
                        e.reads.insert(held);
                        e.assigns.push(Assign {
                            cond: and(vec![c.clone(), self.is(held, n + 1)]),
                            var: held,
                            val: 0,
                        });
                        self.set_support(e, &c, o, s);
                    }
                }
            }
            Op::RobotAt(l) => {
                let robot = t.robot();
                for (n, c) in self.cases(l) {
                    self.reads(&c, &mut e.reads);
                    let c = and(vec![g.clone(), self.cond(&c)?]);
                    match n {
                        Some(n) if t.is_location(n) => {
                            e.assigns.push(Assign {
                                cond: c.clone(),
                                var: robot,
                                val: n + 1,
                            });
                            self.robot_moves(e, &c, n);
                        }
                        _ => e.fails.push(c),
                    }
                }
            }
            Op::Open(x, open) => {
                for (n, c) in self.cases(x) {
                    self.reads(&c, &mut e.reads);
                    let c = and(vec![g.clone(), self.cond(&c)?]);
                    match n.and_then(|n| t.var_of(&VarKind::Open(n))) {
                        Some(v) => e.assigns.push(Assign {
                            cond: c,
                            var: v,
                            val: u32::from(*open),
                        }),
                        None => e.fails.push(c),
                    }
                }
            }
            Op::Fact(f, args, add) => {
                let mut combos: Vec<(Option<Vec<Name>>, F)> = vec![(Some(vec![]), g.clone())];
                for a in args {
                    let mut next = vec![];
                    for (n, c) in self.cases(a) {
                        self.reads(&c, &mut e.reads);
                        let cf = self.cond(&c)?;
                        for (ids, g) in &combos {
                            let ids = ids.clone().zip(n).map(|(mut ids, n)| {
                                ids.push(n);
                                ids
                            });
                            next.push((ids, and(vec![g.clone(), cf.clone()])));
                        }
                    }
                    combos = next;
                }
                for (ids, c) in combos {
                    match ids.and_then(|ids| t.var_of(&VarKind::Fact(f.clone(), ids))) {
                        Some(v) => e.assigns.push(Assign {
                            cond: c,
                            var: v,
                            val: u32::from(*add),
                        }),
                        None => e.fails.push(c),
                    }
                }
            }
        }
        Ok(())
    }

    /// Object `o` comes to rest on support value `s` under `c`: the
    /// variable, and `above`/`at-loc` of `o` and of whatever rests on it.
    fn set_support(&mut self, e: &mut Effect, c: &F, o: Obj, s: u32) {
        let t = self.t;
        e.assigns.push(Assign {
            cond: c.clone(),
            var: o,
            val: s,
        });
        e.reads.insert(DERIVED);
        let on = t.objects[o as usize];
        let new = t.sups[s as usize];
        for a in 0..t.objects.len() as Obj {
            let reach = if a == o { F::True } else { self.above(a, on) };
            if reach == F::False {
                continue;
            }
            let when = and(vec![c.clone(), reach]);
            for &b in &self.bases {
                if b == t.objects[a as usize] {
                    continue;
                }
                let direct = match new {
                    Sup::Object(x) | Sup::Inside(x) if x == b => F::True,
                    Sup::Object(x) | Sup::Inside(x) => match t.obj(x) {
                        Some(xo) => self.above(xo, b),
                        None => F::False,
                    },
                    _ => F::False,
                };
                let kept = if a == o {
                    F::False
                } else if b == on {
                    F::True
                } else {
                    match t.obj(b) {
                        Some(bo) => and(vec![self.above(a, b), self.above(bo, on)]),
                        None => F::False,
                    }
                };
                let holds = or(vec![kept, direct]);
                let atom = format!("(above {} {})", self.obj(a), self.n(b));
                e.derived
                    .push((and(vec![when.clone(), holds.clone()]), atom.clone(), true));
                e.derived
                    .push((and(vec![when.clone(), not(holds)]), atom, false));
            }
            for &l in &self.places {
                let holds = match new {
                    Sup::Location(x) => {
                        if x == l {
                            F::True
                        } else {
                            F::False
                        }
                    }
                    Sup::Object(x) | Sup::Inside(x) => match t.obj(x) {
                        Some(xo) => self.at_loc(xo, l),
                        None => {
                            if t.drawer_location(x) == Some(l) {
                                F::True
                            } else {
                                F::False
                            }
                        }
                    },
                    Sup::Held => {
                        e.reads.insert(t.robot());
                        F::Atom(format!("(robot-at {})", self.n(l)))
                    }
                    Sup::Table => F::False,
                };
                let atom = format!("(at-loc {} {})", self.obj(a), self.n(l));
                e.derived
                    .push((and(vec![when.clone(), holds.clone()]), atom.clone(), true));
                e.derived
                    .push((and(vec![when.clone(), not(holds)]), atom, false));
            }
        }
        e.writes.insert(DERIVED);
    }

    /// The robot goes to `l` under `c`: whatever is held, and what rests on
    /// it, is at `l` now.
    fn robot_moves(&mut self, e: &mut Effect, c: &F, l: Name) {
        let t = self.t;
        let Some(h) = t.sup_of(Sup::Held) else { return };
        e.reads.insert(DERIVED);
        e.reads.extend(0..t.objects.len() as u32);
        let held_atom = |o: Obj| -> F {
            if t.domains[o as usize].contains(&h) {
                self.is(o, h)
            } else {
                F::False
            }
        };
        for a in 0..t.objects.len() as Obj {
            let mut carried = vec![held_atom(a)];
            for x in 0..t.objects.len() as Obj {
                if x != a {
                    carried.push(and(vec![
                        held_atom(x),
                        self.above(a, t.objects[x as usize]),
                    ]));
                }
            }
            let carried = or(carried);
            if carried == F::False {
                continue;
            }
            let when = and(vec![c.clone(), carried]);
            for &p in &self.places {
                let atom = format!("(at-loc {} {})", self.obj(a), self.n(p));
                e.derived.push((when.clone(), atom, p == l));
            }
        }
        e.writes.insert(DERIVED);
    }

    /// The PDDL of one ground action's precondition and effects (`None`:
    /// it can never happen).
    fn action(&mut self, a: &GroundAction) -> Result<Option<(F, String)>, Unexpressible> {
        let t = self.t;
        let pre = and(a
            .pre
            .iter()
            .map(|c| self.cond(c))
            .collect::<Result<Vec<_>, _>>()?);
        if pre == F::False {
            return Ok(None);
        }
        let mut effects: Vec<Effect> = vec![];
        for op in &a.ops {
            let mut e = Effect::default();
            let guard = match op {
                Op::When(c, _) => c.clone(),
                _ => Cond::True,
            };
            self.effect(op, Cond::True, &mut e)?;
            e.guard = guard;
            for x in &e.assigns {
                e.writes.insert(x.var);
                if matches!(t.vars[x.var as usize], VarKind::Robot) {
                    e.writes.insert(DERIVED);
                }
            }
            effects.push(e);
        }
        // PDDL applies an action's effects at once, the env one after the
        // other: refuse an effect that reads or writes what an earlier one
        // may have changed (unless their guards exclude each other).
        for j in 0..effects.len() {
            for i in 0..j {
                let (ei, ej) = (&effects[i], &effects[j]);
                let clash = ei
                    .writes
                    .iter()
                    .any(|v| ej.reads.contains(v) || ej.writes.contains(v));
                if clash && !exclusive(&ei.guard, &ej.guard) {
                    return Err(Unexpressible(format!(
                        "skill {}: effect {} depends on what effect {} changes (the env applies them in order; PDDL applies an action's effects at once)",
                        a.skill,
                        j + 1,
                        i + 1
                    )));
                }
            }
        }
        let fails = or(effects.iter().flat_map(|e| e.fails.clone()).collect());
        let pre = and(vec![pre, not(fails)]);
        if pre == F::False {
            return Ok(None);
        }
        let mut eff = String::from("(and");
        for e in &effects {
            for x in &e.assigns {
                if x.cond == F::False {
                    continue;
                }
                let mut lits: Vec<String> = vec![];
                if self.binary(x.var) {
                    let atom = self.is(x.var, 1).text();
                    lits.push(if x.val == 1 {
                        atom
                    } else {
                        format!("(not {atom})")
                    });
                } else {
                    lits.push(self.is(x.var, x.val).text());
                    for &y in &t.domains[x.var as usize] {
                        if y != x.val {
                            lits.push(format!("(not {})", self.is(x.var, y).text()));
                        }
                    }
                }
                self.push_effect(&mut eff, &x.cond, &lits);
            }
            for (c, atom, add) in &e.derived {
                if *c == F::False {
                    continue;
                }
                let lit = if *add {
                    atom.clone()
                } else {
                    format!("(not {atom})")
                };
                self.push_effect(&mut eff, c, &[lit]);
            }
        }
        eff.push(')');
        Ok(Some((pre, eff)))
    }

    fn push_effect(&mut self, out: &mut String, cond: &F, lits: &[String]) {
        out.push_str("\n      ");
        let body = if lits.len() == 1 {
            lits[0].clone()
        } else {
            format!("(and {})", lits.join(" "))
        };
        if *cond == F::True {
            out.push_str(&body);
        } else {
            self.note(cond);
            self.requirements.insert(":conditional-effects");
            let _ = write!(out, "(when {} {body})", cond.text());
        }
    }

    /// Notes the requirements a condition needs.
    fn note(&mut self, f: &F) {
        if f.uses_not() {
            self.requirements.insert(":negative-preconditions");
        }
        if f.uses_or() {
            self.requirements.insert(":disjunctive-preconditions");
        }
    }
}

fn names_len(t: &Task) -> u32 {
    t.names.len() as u32
}

/// The top-level conjuncts of a condition.
fn conjuncts(c: &Cond) -> Vec<&Cond> {
    match c {
        Cond::And(xs) => xs.iter().flat_map(conjuncts).collect(),
        c => vec![c],
    }
}

/// Whether `c` is false wherever all of `lits` hold (a syntactic check).
fn contradicts(lits: &[&Cond], c: &Cond) -> bool {
    match c {
        Cond::False => true,
        Cond::Is(v, p) => lits.iter().any(|l| match l {
            Cond::Is(w, q) => w == v && q != p,
            Cond::Not(x) => **x == *c,
            _ => false,
        }),
        Cond::Not(x) => {
            let inner = conjuncts(x);
            inner.iter().all(|i| lits.contains(i))
        }
        Cond::And(xs) => xs.iter().any(|x| contradicts(lits, x)),
        Cond::Or(xs) => xs.iter().all(|x| contradicts(lits, x)),
        c => lits.iter().any(|l| matches!(l, Cond::Not(x) if **x == *c)),
    }
}

/// Whether two guards can never hold together (a syntactic check).
fn exclusive(a: &Cond, b: &Cond) -> bool {
    let (la, lb) = (conjuncts(a), conjuncts(b));
    lb.iter().any(|c| contradicts(&la, c)) || la.iter().any(|c| contradicts(&lb, c))
}

/// The PDDL of a grounded task: domain `name`, problem `name-problem`.
pub fn from_task(t: &Task, name: &str) -> Result<Pddl, Unexpressible> {
    let mut numbers: Vec<&str> = t
        .vars
        .iter()
        .filter_map(|v| match v {
            VarKind::Num(f, _) => Some(f.as_str()),
            _ => None,
        })
        .collect();
    numbers.sort_unstable();
    numbers.dedup();
    if !numbers.is_empty() {
        return Err(Unexpressible(format!(
            "the env's numbers that effects `set` ({}) have no PDDL here: this writer emits no numeric fluents (`:numeric-fluents`); plan with the built-in planner (`monologue plan`, the oracle) instead",
            numbers
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let mut w = Writer::new(t);
    let dname = ident(name);
    // Actions.
    let mut actions = vec![];
    let mut bodies = vec![];
    let mut used: BTreeSet<String> = BTreeSet::new();
    for (i, a) in t.actions.iter().enumerate() {
        let Some((pre, eff)) = w.action(a).map_err(|e| {
            Unexpressible(format!(
                "skill {} ({}): {}",
                a.skill,
                a.args
                    .iter()
                    .map(|(k, v)| format!("{k}={v}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                e.0
            ))
        })?
        else {
            continue;
        };
        w.note(&pre);
        let mut id = ident(&a.skill);
        for (_, v) in &a.args {
            id.push('_');
            id.push_str(&ident(v));
        }
        let mut unique = id.clone();
        let mut k = 2;
        while used.contains(&unique) {
            unique = format!("{id}-{k}");
            k += 1;
        }
        used.insert(unique.clone());
        bodies.push(format!(
            "  (:action {unique}\n    :parameters ()\n    :precondition {}\n    :effect {})\n",
            pre.text(),
            eff
        ));
        actions.push(PddlAction {
            name: unique,
            skill: a.skill.clone(),
            args: a.args.iter().cloned().collect(),
            index: i,
        });
    }
    let goal = and(t
        .goal
        .iter()
        .map(|c| w.cond(c))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| Unexpressible(format!("the goal: {}", e.0)))?);
    w.note(&goal);
    // Types: scene objects by kind, locations, other names.
    let mut kinds: BTreeMap<Name, String> = BTreeMap::new();
    for o in &t.world_objects() {
        let (n, kind) = o;
        let k = match kind {
            Some(k) => {
                let k = ident(k);
                if RESERVED.contains(&k.as_str()) {
                    format!("kind-{k}")
                } else {
                    k
                }
            }
            None => "item".to_string(),
        };
        kinds.entry(*n).or_insert(k);
    }
    let mut type_of: BTreeMap<String, Vec<&str>> = BTreeMap::new();
    for n in 0..names_len(t) {
        let ty = match kinds.get(&n) {
            Some(k) => k.clone(),
            None if t.is_location(n) => "location".into(),
            None => "other".into(),
        };
        type_of.entry(ty).or_default().push(w.n(n));
    }
    let kind_types: BTreeSet<&String> = kinds.values().filter(|k| *k != "item").collect();
    let mut domain = String::new();
    let _ = writeln!(
        domain,
        ";; Written by monologue {} from the declared model (one action per reachable ground action;\n;; actions.json maps each to its skill and arguments).",
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(domain, "(define (domain {dname})");
    let reqs: Vec<&str> = w.requirements.iter().copied().collect();
    let _ = writeln!(domain, "  (:requirements {})", reqs.join(" "));
    let mut types = String::from("  (:types item location other - name");
    for k in &kind_types {
        let _ = write!(types, " {k}");
    }
    if !kind_types.is_empty() {
        types.push_str(" - item");
    }
    types.push(')');
    let _ = writeln!(domain, "{types}");
    let mut preds = vec![
        "(sup-table ?o - item)".to_string(),
        "(sup-held ?o - item)".into(),
        "(sup-at ?o - item ?p - name)".into(),
        "(sup-on ?o - item ?p - name)".into(),
        "(sup-in ?o - item ?p - name)".into(),
        "(above ?o - item ?p - name)".into(),
        "(at-loc ?o - item ?p - name)".into(),
        "(handempty)".into(),
        "(holding ?o - name)".into(),
        "(robot-nowhere)".into(),
        "(robot-at ?l - name)".into(),
        "(open ?x - name)".into(),
    ];
    let mut facts: BTreeMap<String, usize> = BTreeMap::new();
    for v in &t.vars {
        if let VarKind::Fact(f, args) = v {
            facts.insert(ident(f), args.len());
        }
    }
    for (f, n) in &facts {
        let params: String = (0..*n).map(|i| format!(" ?a{i} - name")).collect();
        preds.push(format!("(fact-{f}{params})"));
    }
    // Ground actions name objects, so every object is a constant.
    domain.push_str("  (:constants");
    for (ty, objs) in &type_of {
        let _ = write!(domain, "\n    {} - {ty}", objs.join(" "));
    }
    domain.push_str(")\n");
    let _ = writeln!(domain, "  (:predicates\n    {})", preds.join("\n    "));
    for b in bodies {
        domain.push_str(&b);
    }
    domain.push_str(")\n");
    // Problem.
    let mut problem = String::new();
    let _ = writeln!(problem, "(define (problem {dname}-problem)");
    let _ = writeln!(problem, "  (:domain {dname})");
    problem.push_str("  (:init");
    let s = &t.start;
    let mut init: Vec<String> = vec![];
    for (v, &x) in s.iter().enumerate() {
        let v = v as u32;
        if self::is_true(&w, v, x) {
            init.push(w.is(v, if w.binary(v) { 1 } else { x }).text());
        }
    }
    for a in 0..t.objects.len() as Obj {
        for &b in &w.bases {
            if b != t.objects[a as usize] && t.on(s, a, b) {
                init.push(w.above(a, b).text());
            }
        }
        if let Some(l) = t.base_location(s, a)
            && w.places.contains(&l)
        {
            init.push(w.at_loc(a, l).text());
        }
    }
    for i in init {
        let _ = write!(problem, "\n    {i}");
    }
    let _ = writeln!(problem, ")\n  (:goal {}))", goal.text());
    Ok(Pddl {
        domain,
        problem,
        actions,
    })
}

/// Whether value `x` of variable `v` is an atom that holds (a false
/// two-valued variable is no atom).
fn is_true(w: &Writer, v: u32, x: u32) -> bool {
    !w.binary(v) || x == 1
}

/// The PDDL of a world's grounded task towards `goal` on a declared env
/// (`Err`: the env declares no model, or grounding failed).
pub fn from_world(
    env: &dyn crate::env::Environment,
    world: &crate::env::world::World,
    goal: &crate::lang::expr::Expr,
    name: &str,
) -> Result<Pddl, Unexpressible> {
    let Some(d) = env.declared() else {
        return Err(Unexpressible(
            "the env declares no model (PDDL is written for `backend: symbolic` envs and the tabletop's pick-and-place model)".into(),
        ));
    };
    let limits = super::grounded::Limits {
        actions: 1_000_000,
        deadline: None,
        started: std::time::Instant::now(),
    };
    let t = super::grounded::build(&d.model, &d.skills, world, goal, limits).map_err(|e| {
        Unexpressible(match e {
            super::grounded::BuildError::Unsupported(why) => {
                format!("the grounded planner cannot ground this model: {why}")
            }
            super::grounded::BuildError::GaveUp(g) => format!("grounding gave up: {g}"),
        })
    })?;
    from_task(&t, name)
}

/// Whether grounding shows the goal unreachable (the give-up it makes).
fn grounding_gives_up(
    env: &dyn crate::env::Environment,
    world: &crate::env::world::World,
    goal: &crate::lang::expr::Expr,
) -> Option<super::GiveUp> {
    let d = env.declared()?;
    let limits = super::grounded::Limits {
        actions: 1_000_000,
        deadline: None,
        started: std::time::Instant::now(),
    };
    match super::grounded::build(&d.model, &d.skills, world, goal, limits) {
        Err(super::grounded::BuildError::GaveUp(g)) => Some(g),
        _ => None,
    }
}

/// The PDDL of a task's start at `seed` and its goal.
pub fn for_task(task: &crate::compile::CompiledTask, seed: u64) -> crate::error::Result<Pddl> {
    use crate::error::Error;
    let sc = task.scene(seed)?;
    let env = task.open_env(&sc, seed);
    if let Some(e) = env.failure() {
        return Err(Error::run(format!("{}: {e}", task.path.display())));
    }
    let world = env.world().clone();
    from_world(env.as_ref(), &world, &task.goal, &task.name).map_err(|e| {
        Error::input(format!(
            "{}: cannot write PDDL for task {} at seed {seed}: {e}",
            task.path.display(),
            task.name
        ))
    })
}

/// Writes `domain.pddl`, `problem.pddl` and `actions.json` into `out`
/// (made if missing); the paths written.
pub fn write(pddl: &Pddl, out: &std::path::Path) -> crate::error::Result<Vec<std::path::PathBuf>> {
    crate::output::create_dir_within(out, out)?;
    let files = [
        ("domain.pddl", pddl.domain.clone()),
        ("problem.pddl", pddl.problem.clone()),
        ("actions.json", pddl.actions_json()),
    ];
    let mut written = vec![];
    for (name, text) in files {
        let p = out.join(name);
        crate::output::write_file(&p, text.as_bytes())?;
        written.push(p);
    }
    Ok(written)
}

/// An external planner (`type: pddl`): the command template and its time limit.
#[derive(Clone, Debug)]
pub struct External {
    pub command: Vec<String>,
    pub timeout_s: f64,
}

/// The last 8 KiB of a process's output, for messages.
fn tail(bytes: &[u8]) -> String {
    let start = bytes.len().saturating_sub(8 * 1024);
    String::from_utf8_lossy(&bytes[start..]).trim().to_string()
}

/// A fresh temporary directory for one planning call.
fn call_dir() -> std::io::Result<std::path::PathBuf> {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    let base = std::env::temp_dir();
    loop {
        let d = base.join(format!(
            "monologue-pddl-{}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
        match std::fs::create_dir(&d) {
            Ok(()) => return Ok(d),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
}

impl External {
    /// A plan from the external planner for `goal` from `world`: the PDDL
    /// written to a temporary directory, the command run there, its plan
    /// read back as the env's actions. No plan (the planner says there is
    /// none, or it ran out of time) is a give-up; anything else that goes
    /// wrong is a `Failed` give-up the oracle reports as a planner error.
    pub fn plan(
        &self,
        env: &dyn crate::env::Environment,
        world: &crate::env::world::World,
        goal: &crate::lang::expr::Expr,
    ) -> Result<Vec<crate::env::Action>, super::GiveUp> {
        use super::{GiveUp, GiveUpReason};
        let started = std::time::Instant::now();
        let ms = |s: std::time::Instant| s.elapsed().as_secs_f64() * 1000.0;
        let failed = |why: String| GiveUp {
            why: GiveUpReason::Failed(why),
            expanded: 0,
            depth: 0,
            ms: ms(started),
        };
        if super::search::holds(goal, world)? {
            return Ok(vec![]);
        }
        let pddl = from_world(env, world, goal, "monologue").map_err(|e| {
            grounding_gives_up(env, world, goal)
                .unwrap_or_else(|| failed(format!("cannot write the model as PDDL: {e}")))
        })?;
        let dir = call_dir().map_err(|e| failed(format!("temporary directory: {e}")))?;
        let r = self.run_in(&dir, &pddl, started);
        let _ = std::fs::remove_dir_all(&dir);
        r
    }

    fn run_in(
        &self,
        dir: &std::path::Path,
        pddl: &Pddl,
        started: std::time::Instant,
    ) -> Result<Vec<crate::env::Action>, super::GiveUp> {
        use super::{GiveUp, GiveUpReason};
        use std::os::unix::process::CommandExt;
        let ms = || started.elapsed().as_secs_f64() * 1000.0;
        let give_up = |why: GiveUpReason| GiveUp {
            why,
            expanded: 0,
            depth: 0,
            ms: ms(),
        };
        let failed = |why: String| give_up(GiveUpReason::Failed(why));
        let (domain, problem, plan) = (
            dir.join("domain.pddl"),
            dir.join("problem.pddl"),
            dir.join("plan"),
        );
        for (p, text) in [(&domain, &pddl.domain), (&problem, &pddl.problem)] {
            crate::output::write_file(p, text.as_bytes())
                .map_err(|e| failed(format!("writing the PDDL: {e}")))?;
        }
        let mut args = vec![];
        for a in &self.command {
            args.push(expand(a, &domain, &problem, &plan).map_err(&failed)?);
        }
        let Some((program, rest)) = args.split_first() else {
            return Err(failed("`command:` is empty".into()));
        };
        let out_path = dir.join("stdout");
        let err_path = dir.join("stderr");
        let open = |p: &std::path::Path| {
            std::fs::File::create(p).map_err(|e| failed(format!("{}: {e}", p.display())))
        };
        let mut child = std::process::Command::new(program)
            .args(rest)
            .current_dir(dir)
            .stdin(std::process::Stdio::null())
            .stdout(open(&out_path)?)
            .stderr(open(&err_path)?)
            .process_group(0)
            .spawn()
            .map_err(|e| failed(format!("cannot start the external planner {program}: {e}")))?;
        let pid = child.id() as i32;
        let kill = |child: &mut std::process::Child| {
            // The whole group: Fast Downward's driver starts the search as a child.
            // SAFETY: killpg on the group this call started; no memory is touched.
            unsafe {
                libc::killpg(pid, libc::SIGKILL);
            }
            let _ = child.wait();
        };
        let deadline = std::time::Duration::try_from_secs_f64(self.timeout_s.max(0.0))
            .ok()
            .and_then(|d| started.checked_add(d));
        let status = loop {
            match child.try_wait() {
                Ok(Some(st)) => break st,
                Ok(None) => {}
                Err(e) => {
                    kill(&mut child);
                    return Err(failed(format!("waiting for the external planner: {e}")));
                }
            }
            if crate::cancel::interrupted() {
                kill(&mut child);
                return Err(failed("interrupted by the user".into()));
            }
            if deadline.is_some_and(|d| std::time::Instant::now() > d) {
                kill(&mut child);
                return Err(give_up(GiveUpReason::Time(self.timeout_s)));
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        };
        // (The group may hold children that outlived the driver.)
        // SAFETY: as above.
        unsafe {
            libc::killpg(pid, libc::SIGKILL);
        }
        let stdout = std::fs::read(&out_path).unwrap_or_default();
        let stderr = std::fs::read(&err_path).unwrap_or_default();
        let said = || {
            let e = tail(&stderr);
            if e.is_empty() { tail(&stdout) } else { e }
        };
        let text = match std::fs::read_to_string(&plan) {
            Ok(t) => t,
            Err(_) => {
                // Fast Downward: 10-12 mean no plan exists or none was found.
                return Err(match status.code() {
                    Some(0 | 10 | 11 | 12) => give_up(GiveUpReason::External(format!(
                        "it exited with {status} and wrote no plan{}",
                        match status.code() {
                            Some(11) => " (it proved the task unsolvable)",
                            _ => "",
                        }
                    ))),
                    _ => failed(format!(
                        "the external planner {program} failed ({status}): {}",
                        said()
                    )),
                });
            }
        };
        if !status.success() {
            return Err(failed(format!(
                "the external planner {program} failed ({status}): {}",
                said()
            )));
        }
        let mut actions = vec![];
        for line in text.lines() {
            let line = line.trim();
            if line.is_empty() || line.starts_with(';') {
                continue;
            }
            let name = line
                .trim_start_matches('(')
                .trim_end_matches(')')
                .split_whitespace()
                .next()
                .unwrap_or("");
            let Some(a) = pddl
                .actions
                .iter()
                .find(|a| a.name.eq_ignore_ascii_case(name))
            else {
                return Err(failed(format!(
                    "the external planner's plan names an action the domain does not have: {line}"
                )));
            };
            actions.push(crate::env::Action {
                skill: a.skill.clone(),
                args: a.args.clone(),
            });
        }
        Ok(actions)
    }
}

/// A command argument with `{domain}`, `{problem}`, `{plan}` and
/// `{env:NAME}` filled in.
fn expand(
    arg: &str,
    domain: &std::path::Path,
    problem: &std::path::Path,
    plan: &std::path::Path,
) -> Result<String, String> {
    let mut out = String::new();
    let mut rest = arg;
    while let Some(i) = rest.find('{') {
        out.push_str(&rest[..i]);
        let Some(j) = rest[i..].find('}') else {
            return Err(format!("`command:` argument {arg:?}: a `{{` without `}}`"));
        };
        let key = &rest[i + 1..i + j];
        match key {
            "domain" => out.push_str(&domain.display().to_string()),
            "problem" => out.push_str(&problem.display().to_string()),
            "plan" => out.push_str(&plan.display().to_string()),
            k if k.starts_with("env:") => match std::env::var(&k[4..]) {
                Ok(v) => out.push_str(&v),
                Err(_) => {
                    return Err(format!(
                        "`command:` argument {arg:?}: the environment variable {} is not set",
                        &k[4..]
                    ));
                }
            },
            k => {
                return Err(format!(
                    "`command:` argument {arg:?}: unknown placeholder {{{k}}} (known: {{domain}}, {{problem}}, {{plan}}, {{env:NAME}})"
                ));
            }
        }
        rest = &rest[i + j + 1..];
    }
    out.push_str(rest);
    Ok(out)
}
