//! The delete relaxation of a task as an AND/OR graph, and the heuristics
//! computed on it from a state: `hadd` (the cost of a condition is the sum
//! of its parts' costs, of a choice the cheapest option), `hmax` (the
//! largest part: admissible, for optimal search) and `hFF` (the number of
//! actions in the relaxed plan read back from `hadd`'s best supporters),
//! with the relaxed plan's actions that apply now as preferred operators.
//!
//! Conditions are pushed to negation normal form on the way in: `held !=
//! x` is "held is one of the other values", and the derived relations have
//! positive definitions both ways (`on(a, b)`: a's supports lead to `b`;
//! its negation: they lead to something else), so nothing negative is left
//! for the relaxation to guess at. What the graph cannot see (an opaque
//! expression, `stacked` over more than a dozen objects) counts as free.
//!
//! Nodes with the same children (`clear(p)` in each action that needs it)
//! form groups that count their children once; a group reaches its
//! members in the order they would have been reached alone, so the
//! relaxed plan, whose ties depend on that order, is the same.

use super::compile::{and, not, or};
use super::{Cond, List, Name, Obj, Sup, Task};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::Arc;

/// A cost no relaxed plan reaches.
pub const INF: u32 = u32::MAX;
const NONE: u32 = u32::MAX;
/// Largest domain whose `v != x` is one disjunction of the other values;
/// past it, `v != x` reads two shared chains (below). With 30 blocks each
/// `clear(p)` in 930 preconditions has 58 such conditions over 31 values:
/// 117,000 edges spelled out, 67,000 with chains, and an evaluation
/// twice as fast.
const CHAIN_FROM: usize = 8;
/// Largest `stacked` list the graph spells out.
const MAX_STACKED: usize = 12;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    And,
    Or,
    /// An effect of an action: all of its children, plus the action's cost.
    Effect(u32),
}

/// Which heuristic to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Heuristic {
    /// hFF (with preferred operators), from hadd's supporters.
    Ff,
    /// hmax (admissible).
    Max,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Derived {
    Reach(Obj, Name),
    NotReach(Obj, Name),
    BaseLoc(Obj, Name),
    NoLoc(Obj),
}

/// The relaxed task, and scratch space for evaluating it.
pub struct Graph {
    child_start: Vec<u32>,
    children: Vec<u32>,
    parent_start: Vec<u32>,
    parents: Vec<u32>,
    /// Per variable: (value, node) of its atoms.
    atoms: Vec<Vec<(u32, u32)>>,
    /// Nodes true before anything (conjunctions of nothing).
    leaves: Vec<u32>,
    goal: u32,
    /// Per action: its precondition's node.
    pre: Vec<u32>,
    /// Every node as an evaluation starts: no cost yet, all children unmet.
    fresh: Vec<Cell>,
    cells: Vec<Cell>,
    best: Vec<u32>,
    /// Per effect node: its action's skill and how many conditions it
    /// needs (its precondition's and guard's parts); `(NONE, 0)` for the
    /// other nodes. Of two equally cheap supporters that are one skill on
    /// different arguments, the one needing fewer conditions is best: a
    /// held block goes to the table (no `clear(place)`), not onto a block
    /// the relaxed plan must still pick up. Between different skills the
    /// first reached stays, so the declared kitchen keeps its plans.
    rank: Vec<(u32, u32)>,
    marked: Vec<bool>,
    in_plan: Vec<bool>,
    queue: Queue,
    /// The first group node (groups are numbered after the nodes).
    first_group: u32,
    groups: Groups,
    /// Members of a group reached in the current parent list, waiting for
    /// their places in it: (place, member), the nearest last.
    pending: Vec<(u32, u32)>,
}

/// `And` nodes with the same children, reached as one (see `group`).
#[derive(Default)]
struct Groups {
    /// Per group: the range of its members in `members`.
    ranges: Vec<(u32, u32)>,
    members: Vec<u32>,
    /// Per entry of the parent lists: its place in the list without groups.
    place: Vec<u32>,
    /// Per group entry of the parent lists: the range in `places` of the
    /// places its members but the first have in the list without groups.
    spread: HashMap<u32, (u32, u32)>,
    places: Vec<u32>,
}

/// What an evaluation reads and writes of a node, side by side: the loop
/// over a node's parents touches one record per parent, not four arrays
/// (a kitchen of 6,000 objects has half a million nodes).
#[derive(Clone, Copy, Debug)]
struct Cell {
    cost: u32,
    /// Children not reached yet (of an `And` or an effect).
    unsat: u32,
    /// The sum (hadd) or largest (hmax) of the reached children's costs.
    acc: u32,
    /// `OR`, `AND`, or the action of an effect.
    tag: u32,
}

const OR: u32 = u32::MAX;
const AND: u32 = u32::MAX - 1;
/// A group of nodes with the same children, reached as one (see `group`).
const GROUP: u32 = u32::MAX - 2;

impl Cell {
    fn effect(&self) -> Option<u32> {
        (self.tag < GROUP).then_some(self.tag)
    }

    /// One more child of an `And`, an effect or a group reached at cost
    /// `c` (summed for hadd, the largest for hmax): true when it was the
    /// last one missing.
    fn count(&mut self, c: u32, sum: bool) -> bool {
        if self.unsat == 0 {
            return false;
        }
        self.unsat -= 1;
        self.acc = if sum {
            self.acc.saturating_add(c)
        } else {
            self.acc.max(c)
        };
        self.unsat == 0
    }
}

/// Dijkstra's queue for small integer costs: a bucket per cost, and a heap
/// for costs past the buckets (costs come out in order, as Dijkstra needs).
#[derive(Default)]
struct Queue {
    buckets: Vec<Vec<u32>>,
    /// The lowest bucket that may hold something.
    cur: usize,
    /// The highest bucket used since the last clear.
    top: usize,
    /// The buckets pushed to since the last clear.
    used: Vec<u32>,
    heap: BinaryHeap<Reverse<(u32, u32)>>,
}

const BUCKETS: usize = 1 << 14;

impl Queue {
    fn clear(&mut self) {
        for &i in &self.used {
            self.buckets[i as usize].clear();
        }
        self.used.clear();
        self.cur = 0;
        self.top = 0;
        self.heap.clear();
    }

    fn push(&mut self, c: u32, n: u32) {
        let i = c as usize;
        if i < BUCKETS {
            if i >= self.buckets.len() {
                self.buckets.resize_with(i + 1, Vec::new);
            }
            if self.buckets[i].is_empty() {
                self.used.push(i as u32);
            }
            self.buckets[i].push(n);
            self.top = self.top.max(i);
            self.cur = self.cur.min(i);
        } else {
            self.heap.push(Reverse((c, n)));
        }
    }

    fn pop(&mut self) -> Option<(u32, u32)> {
        while self.cur <= self.top && self.cur < self.buckets.len() {
            if let Some(n) = self.buckets[self.cur].pop() {
                return Some((self.cur as u32, n));
            }
            self.cur += 1;
        }
        self.heap.pop().map(|Reverse(x)| x)
    }
}

/// A variable's sorted values, and the prefix and suffix disjunctions of
/// their atoms.
type Chain = (Vec<u32>, Vec<u32>, Vec<u32>);

struct Builder<'t> {
    t: &'t Task,
    kind: Vec<Kind>,
    kids: Vec<Vec<u32>>,
    atom: HashMap<(u32, u32), u32>,
    noteq: HashMap<(u32, u32), u32>,
    derived: HashMap<Derived, u32>,
    pending: Vec<(Derived, u32)>,
    yes: u32,
    no: u32,
    /// Per variable with a large domain: its atoms as prefix and suffix
    /// disjunctions (`v != x` is the prefix before x or the suffix after
    /// it: two edges, not one per other value; the gripper's variable over
    /// 6,000 objects would otherwise make `held != x` quadratic).
    chains: HashMap<u32, Chain>,
}

impl Builder<'_> {
    fn add(&mut self, kind: Kind, kids: Vec<u32>) -> u32 {
        self.kind.push(kind);
        self.kids.push(kids);
        (self.kind.len() - 1) as u32
    }

    fn atom(&mut self, v: u32, x: u32) -> u32 {
        if let Some(&n) = self.atom.get(&(v, x)) {
            return n;
        }
        let n = self.add(Kind::Or, vec![]);
        self.atom.insert((v, x), n);
        n
    }

    fn and(&mut self, kids: Vec<u32>) -> u32 {
        let kids: Vec<u32> = kids.into_iter().filter(|k| *k != self.yes).collect();
        if kids.contains(&self.no) {
            return self.no;
        }
        match kids.as_slice() {
            [] => self.yes,
            [k] => *k,
            _ => self.add(Kind::And, kids),
        }
    }

    fn or(&mut self, kids: Vec<u32>) -> u32 {
        let kids: Vec<u32> = kids.into_iter().filter(|k| *k != self.no).collect();
        if kids.contains(&self.yes) {
            return self.yes;
        }
        match kids.as_slice() {
            [] => self.no,
            [k] => *k,
            _ => self.add(Kind::Or, kids),
        }
    }

    /// `v != x`: one of v's other values.
    fn not_eq(&mut self, v: u32, x: u32) -> u32 {
        let t = self.t;
        let dom = &t.domains[v as usize];
        if dom.len() <= CHAIN_FROM {
            let kids = dom
                .iter()
                .filter(|y| **y != x)
                .map(|&y| self.atom(v, y))
                .collect();
            return self.or(kids);
        }
        if !self.chains.contains_key(&v) {
            let mut values = dom.clone();
            values.sort_unstable();
            let atoms: Vec<u32> = values.iter().map(|&y| self.atom(v, y)).collect();
            let mut prefix = Vec::with_capacity(atoms.len());
            for (i, &a) in atoms.iter().enumerate() {
                let p = if i == 0 {
                    a
                } else {
                    self.add(Kind::Or, vec![prefix[i - 1], a])
                };
                prefix.push(p);
            }
            let mut suffix = vec![0; atoms.len()];
            for i in (0..atoms.len()).rev() {
                suffix[i] = if i + 1 == atoms.len() {
                    atoms[i]
                } else {
                    self.add(Kind::Or, vec![suffix[i + 1], atoms[i]])
                };
            }
            self.chains.insert(v, (values, prefix, suffix));
        }
        let (values, prefix, suffix) = &self.chains[&v];
        let kids = match values.binary_search(&x) {
            Ok(k) => {
                let mut kids = vec![];
                if k > 0 {
                    kids.push(prefix[k - 1]);
                }
                if k + 1 < values.len() {
                    kids.push(suffix[k + 1]);
                }
                kids
            }
            Err(_) => vec![*prefix.last().unwrap_or(&self.no)],
        };
        self.or(kids)
    }

    fn derived(&mut self, d: Derived) -> u32 {
        if let Some(&n) = self.derived.get(&d) {
            return n;
        }
        let n = self.add(Kind::Or, vec![]);
        self.derived.insert(d, n);
        self.pending.push((d, n));
        n
    }

    /// The node of a condition (`pos` false: of its negation).
    fn node(&mut self, c: &Cond, pos: bool) -> u32 {
        let t = self.t;
        match c {
            Cond::True => {
                if pos {
                    self.yes
                } else {
                    self.no
                }
            }
            Cond::False => {
                if pos {
                    self.no
                } else {
                    self.yes
                }
            }
            Cond::Is(v, x) if pos => self.atom(*v, *x),
            Cond::Is(v, x) => {
                if let Some(&n) = self.noteq.get(&(*v, *x)) {
                    return n;
                }
                let n = self.not_eq(*v, *x);
                self.noteq.insert((*v, *x), n);
                n
            }
            Cond::On(a, b) if pos => self.derived(Derived::Reach(*a, *b)),
            Cond::On(a, b) => self.derived(Derived::NotReach(*a, *b)),
            Cond::AtLoc(a, l) if pos => self.derived(Derived::BaseLoc(*a, *l)),
            Cond::AtLoc(a, l) => {
                let mut kids = vec![self.derived(Derived::NoLoc(*a))];
                for &m in &t.location_universe {
                    if m != *l {
                        kids.push(self.derived(Derived::BaseLoc(*a, m)));
                    }
                }
                self.or(kids)
            }
            Cond::NoLoc(a) if pos => self.derived(Derived::NoLoc(*a)),
            Cond::NoLoc(a) => {
                let kids = t
                    .location_universe
                    .iter()
                    .map(|&m| self.derived(Derived::BaseLoc(*a, m)))
                    .collect();
                self.or(kids)
            }
            Cond::Stacked(l) => {
                let f = stacked(t, l);
                self.node(&f, pos)
            }
            Cond::Bottom(l, i) => {
                let f = bottom(t, l, *i);
                self.node(&f, pos)
            }
            Cond::Same(a, b) => {
                let f = t.same_cases(*a, *b);
                self.node(&f, pos)
            }
            Cond::Not(c) => self.node(c, !pos),
            Cond::And(items) if pos => {
                let kids = self.conjuncts(items);
                self.and(kids)
            }
            Cond::And(items) | Cond::Or(items) => {
                let conj = matches!(c, Cond::And(_)) == pos;
                let kids = items.iter().map(|c| self.node(c, pos)).collect();
                if conj { self.and(kids) } else { self.or(kids) }
            }
            Cond::Opaque(_) => self.yes,
        }
    }

    /// The nodes of a conjunction's parts; a `stacked(l)` beside a
    /// `bottom(l) == l[i]` is spelled out with that bottom.
    fn conjuncts(&mut self, items: &[Cond]) -> Vec<u32> {
        let t = self.t;
        items
            .iter()
            .map(|c| {
                let Cond::Stacked(l) = c else {
                    return self.node(c, true);
                };
                let bottom = items.iter().find_map(|d| match d {
                    Cond::Bottom(m, Some(i)) if Arc::ptr_eq(l, m) || **l == **m => Some(*i),
                    _ => None,
                });
                match bottom {
                    Some(i) => {
                        let f = stacked_on(t, l, Some(i));
                        self.node(&f, true)
                    }
                    None => self.node(c, true),
                }
            })
            .collect()
    }

    /// Fills in the derived relations' definitions.
    fn drain(&mut self) {
        while let Some((d, n)) = self.pending.pop() {
            let t = self.t;
            let a = match d {
                Derived::Reach(a, _)
                | Derived::NotReach(a, _)
                | Derived::BaseLoc(a, _)
                | Derived::NoLoc(a) => a,
            };
            let mut kids = vec![];
            for &sv in &t.domains[a as usize] {
                let here = self.atom(a, sv);
                let s = t.sups[sv as usize];
                let next = match s {
                    Sup::Object(x) | Sup::Inside(x) => t.obj(x).filter(|c| *c != a),
                    _ => None,
                };
                let kid = match (d, s) {
                    (Derived::Reach(_, b), Sup::Object(x) | Sup::Inside(x)) if x == b => Some(here),
                    (Derived::NotReach(_, b), Sup::Object(x) | Sup::Inside(x)) if x == b => None,
                    (Derived::Reach(_, b), _) => next.map(|c| {
                        let r = self.derived(Derived::Reach(c, b));
                        self.and(vec![here, r])
                    }),
                    (Derived::NotReach(_, b), _) => match next {
                        Some(c) => {
                            let r = self.derived(Derived::NotReach(c, b));
                            Some(self.and(vec![here, r]))
                        }
                        None => Some(here),
                    },
                    (Derived::BaseLoc(_, l), Sup::Location(x)) => (x == l).then_some(here),
                    (Derived::NoLoc(_), Sup::Location(_)) => None,
                    (Derived::BaseLoc(_, _), Sup::Table) => None,
                    (Derived::NoLoc(_), Sup::Table) => Some(here),
                    (Derived::BaseLoc(_, l), Sup::Held) => {
                        let r = self.atom(t.robot(), l + 1);
                        Some(self.and(vec![here, r]))
                    }
                    (Derived::NoLoc(_), Sup::Held) => {
                        let r = self.atom(t.robot(), 0);
                        Some(self.and(vec![here, r]))
                    }
                    (Derived::BaseLoc(_, l), Sup::Object(x) | Sup::Inside(x)) => match next {
                        Some(c) => {
                            let r = self.derived(Derived::BaseLoc(c, l));
                            Some(self.and(vec![here, r]))
                        }
                        None => (t.obj(x).is_none() && t.drawer_location.get(&x) == Some(&l))
                            .then_some(here),
                    },
                    (Derived::NoLoc(_), Sup::Object(x) | Sup::Inside(x)) => match next {
                        Some(c) => {
                            let r = self.derived(Derived::NoLoc(c));
                            Some(self.and(vec![here, r]))
                        }
                        None => (t.obj(x).is_none() && !t.drawer_location.contains_key(&x))
                            .then_some(here),
                    },
                };
                kids.extend(kid);
            }
            self.kids[n as usize] = kids;
        }
    }
}

/// Item `i` of a list rests on no item of it (a missing object counts as
/// a bottom, as `World::bottom` has it).
fn is_bottom(t: &Task, l: &List, i: usize) -> Cond {
    let Some(o) = l.objs[i] else {
        return Cond::True;
    };
    not(or(l
        .names
        .iter()
        .filter_map(|&y| t.sup_of(Sup::Object(y)))
        .map(|sv| Cond::Is(o, sv))
        .collect()))
}

/// `stacked(list)` spelled out on the supports: exactly one bottom, and
/// nothing of the list carries two of it.
fn stacked(t: &Task, l: &List) -> Cond {
    stacked_on(t, l, None)
}

/// `stacked(list)`, with `Some(i)`: where item `i` is the bottom (what
/// `stacked(l) and bottom(l) == l[i]` says). Exactly one bottom is then
/// that one, rather than a choice the relaxation could take the cheapest
/// way: for `[x, y]` with `y` at the bottom, "y on x" would otherwise
/// satisfy the stack and "x on y" the bottom, both in one relaxed plan.
fn stacked_on(t: &Task, l: &List, bottom: Option<usize>) -> Cond {
    let n = l.items.len();
    if n < 2 {
        return if n == 1 { Cond::True } else { Cond::False };
    }
    if l.objs.iter().any(Option::is_none) {
        return Cond::False;
    }
    if n > MAX_STACKED {
        return Cond::True;
    }
    let bots: Vec<Cond> = (0..n).map(|i| is_bottom(t, l, i)).collect();
    let one = or((0..n)
        .filter(|i| bottom.is_none_or(|b| b == *i))
        .map(|i| {
            let mut parts = vec![bots[i].clone()];
            parts.extend((0..n).filter(|j| *j != i).map(|j| not(bots[j].clone())));
            and(parts)
        })
        .collect());
    let carry = |y: Name, x: usize| -> Cond {
        let Some(o) = l.objs[x] else {
            return Cond::False;
        };
        or([Sup::Object(y), Sup::Inside(y)]
            .iter()
            .filter_map(|s| t.sup_of(*s))
            .map(|sv| Cond::Is(o, sv))
            .collect())
    };
    let mut none_two = vec![];
    for &y in &l.names {
        for a in 0..n {
            for b in a + 1..n {
                none_two.push(not(and(vec![carry(y, a), carry(y, b)])));
            }
        }
    }
    and(vec![one, and(none_two)])
}

/// `bottom(list)` is item `i` (or, for `None`, no item).
fn bottom(t: &Task, l: &List, i: Option<usize>) -> Cond {
    let n = l.items.len();
    match i {
        Some(i) => {
            let mut parts = vec![is_bottom(t, l, i)];
            parts.extend((0..i).map(|j| not(is_bottom(t, l, j))));
            and(parts)
        }
        None => and((0..n).map(|j| not(is_bottom(t, l, j))).collect()),
    }
}

impl Graph {
    /// The relaxed graph of a task.
    pub fn new(t: &Task) -> Graph {
        Graph::build(t, true)
    }

    /// The relaxed graph without groups, each node reached through its
    /// own children: what `new` must evaluate to, to the last tie.
    pub fn ungrouped(t: &Task) -> Graph {
        Graph::build(t, false)
    }

    /// Groups in the graph (nodes reached as one).
    pub fn groups(&self) -> usize {
        self.groups.ranges.len()
    }

    fn build(t: &Task, share: bool) -> Graph {
        let mut b = Builder {
            t,
            kind: vec![],
            kids: vec![],
            atom: HashMap::new(),
            noteq: HashMap::new(),
            derived: HashMap::new(),
            pending: vec![],
            yes: 0,
            no: 1,
            chains: HashMap::new(),
        };
        b.add(Kind::And, vec![]);
        b.add(Kind::Or, vec![]);
        let mut pre = vec![];
        let mut effects: Vec<(u32, Vec<(u32, u32)>)> = vec![];
        for (i, a) in t.actions.iter().enumerate() {
            let kids = b.conjuncts(&a.pre);
            let p = b.and(kids);
            pre.push(p);
            for (g, atoms) in &a.adds {
                let gn = b.node(g, true);
                let e = b.add(Kind::Effect(i as u32), vec![p, gn]);
                effects.push((e, atoms.clone()));
            }
        }
        let kids = b.conjuncts(&t.goal);
        let goal = b.and(kids);
        b.drain();
        for (e, atoms) in effects {
            for (v, x) in atoms {
                let n = b.atom(v, x);
                b.kids[n as usize].push(e);
            }
        }
        let n = b.kind.len();
        let mut child_start = Vec::with_capacity(n + 1);
        let mut children = vec![];
        let mut counts = vec![0u32; n];
        for k in &b.kids {
            child_start.push(children.len() as u32);
            for &c in k {
                children.push(c);
                counts[c as usize] += 1;
            }
        }
        child_start.push(children.len() as u32);
        let mut parent_start = Vec::with_capacity(n + 1);
        let mut acc = 0u32;
        for c in &counts {
            parent_start.push(acc);
            acc += c;
        }
        parent_start.push(acc);
        let mut fill = parent_start.clone();
        let mut parents = vec![0u32; acc as usize];
        for (p, k) in b.kids.iter().enumerate() {
            for &c in k {
                parents[fill[c as usize] as usize] = p as u32;
                fill[c as usize] += 1;
            }
        }
        let (groups, parent_start, parents) = if share {
            group(&b.kind, &b.kids, &parent_start, &parents)
        } else {
            (Groups::default(), parent_start, parents)
        };
        let mut atoms: Vec<Vec<(u32, u32)>> = vec![vec![]; t.vars.len()];
        for (&(v, x), &node) in &b.atom {
            if let Some(list) = atoms.get_mut(v as usize) {
                list.push((x, node));
            }
        }
        for list in &mut atoms {
            list.sort_unstable();
        }
        let leaves = (0..n as u32)
            .filter(|&i| b.kind[i as usize] != Kind::Or && b.kids[i as usize].is_empty())
            .collect();
        let parts = |k: u32| -> u32 {
            match b.kind[k as usize] {
                _ if k == b.yes => 0,
                Kind::And => b.kids[k as usize].len() as u32,
                _ => 1,
            }
        };
        let mut skills: HashMap<&str, u32> = HashMap::new();
        let mut rank: Vec<(u32, u32)> = (0..n)
            .map(|i| match b.kind[i] {
                Kind::Effect(a) => {
                    let next = skills.len() as u32;
                    let skill = *skills
                        .entry(t.actions[a as usize].skill.as_str())
                        .or_insert(next);
                    // One class for all skills when the env ranks across them.
                    let skill = if t.ties_across_skills { 0 } else { skill };
                    (skill, b.kids[i].iter().map(|&k| parts(k)).sum())
                }
                _ => (NONE, 0),
            })
            .collect();
        let mut fresh = b
            .kind
            .iter()
            .zip(&b.kids)
            .map(|(k, kids)| Cell {
                cost: INF,
                unsat: kids.len() as u32,
                acc: 0,
                tag: match k {
                    Kind::Or => OR,
                    Kind::And => AND,
                    Kind::Effect(a) => *a,
                },
            })
            .collect::<Vec<_>>();
        for &(from, _) in &groups.ranges {
            let first = groups.members[from as usize] as usize;
            fresh.push(Cell {
                tag: GROUP,
                ..fresh[first]
            });
            rank.push((NONE, 0));
        }
        let n = fresh.len();
        Graph {
            child_start,
            children,
            parent_start,
            parents,
            atoms,
            leaves,
            goal,
            pre,
            cells: fresh.clone(),
            fresh,
            best: vec![NONE; n],
            rank,
            marked: vec![false; n],
            in_plan: vec![false; t.actions.len()],
            queue: Queue::default(),
            first_group: b.kind.len() as u32,
            groups,
            pending: vec![],
        }
    }

    /// Nodes in the graph.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// True for a graph of nothing.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Bytes the graph holds.
    pub fn bytes(&self) -> usize {
        let g = &self.groups;
        self.cells.len() * (16 * 2 + 4 * 3 + 8 + 1)
            + (self.children.len() + self.parents.len()) * 4
            + (g.members.len() + g.place.len() + g.places.len()) * 4
            + g.spread.len() * 16
    }

    fn kids(&self, n: u32) -> &[u32] {
        &self.children
            [self.child_start[n as usize] as usize..self.child_start[n as usize + 1] as usize]
    }

    /// A group's child reached at cost `c`, through entry `i` of its parent
    /// list: counted once for all members; with the last child, each
    /// member gets the group's cost and is pushed at its own place.
    fn reach_group(&mut self, g: u32, i: u32, c: u32, sum: bool) {
        let cell = &mut self.cells[g as usize];
        if !cell.count(c, sum) || cell.acc >= cell.cost {
            return;
        }
        let total = cell.acc;
        cell.cost = total;
        let gr = &self.groups;
        let (from, to) = gr.ranges[(g - self.first_group) as usize];
        let members = &gr.members[from as usize..to as usize];
        for &m in members {
            self.cells[m as usize].cost = total;
        }
        self.queue.push(total, members[0]);
        if let Some(&(a, b)) = gr.spread.get(&i) {
            let places = &gr.places[a as usize..b as usize];
            // Places ascend along a group, and `pending` descends: two
            // runs, which the stable sort merges in one pass.
            self.pending.extend(
                places
                    .iter()
                    .copied()
                    .zip(members[1..].iter().copied())
                    .rev(),
            );
            self.pending.sort_by_key(|x| Reverse(x.0));
        }
    }

    /// Pushes the waiting members whose places come before `place`.
    fn flush(&mut self, place: u32) {
        while let Some(&(at, m)) = self.pending.last()
            && at < place
        {
            self.pending.pop();
            self.queue.push(self.cells[m as usize].cost, m);
        }
    }

    /// The heuristic's value in a state (`INF`: the goal is out of reach
    /// even relaxed); with `Ff`, the preferred operators go to `preferred`.
    pub fn eval(&mut self, s: &[u32], h: Heuristic, preferred: &mut Vec<u32>) -> u32 {
        preferred.clear();
        let sum = h == Heuristic::Ff;
        self.cells.copy_from_slice(&self.fresh);
        self.best.fill(NONE);
        self.queue.clear();
        self.pending.clear();
        for (v, list) in self.atoms.iter().enumerate() {
            if let Some(&x) = s.get(v)
                && let Ok(i) = list.binary_search_by_key(&x, |(y, _)| *y)
            {
                let n = list[i].1;
                self.cells[n as usize].cost = 0;
                self.queue.push(0, n);
            }
        }
        for &n in &self.leaves {
            let cell = &mut self.cells[n as usize];
            let c = u32::from(cell.effect().is_some());
            cell.cost = c;
            self.queue.push(c, n);
        }
        while let Some((c, n)) = self.queue.pop() {
            if c > self.cells[n as usize].cost {
                continue;
            }
            if n == self.goal {
                break;
            }
            let (from, to) = (
                self.parent_start[n as usize] as usize,
                self.parent_start[n as usize + 1] as usize,
            );
            for i in from..to {
                if let Some(&(at, _)) = self.pending.last()
                    && at < self.groups.place[i]
                {
                    self.flush(self.groups.place[i]);
                }
                let p = self.parents[i];
                let cell = &mut self.cells[p as usize];
                if cell.tag == GROUP {
                    self.reach_group(p, i as u32, c, sum);
                    continue;
                }
                if cell.tag == OR {
                    if c < cell.cost {
                        cell.cost = c;
                        self.best[p as usize] = n;
                        self.queue.push(c, p);
                    } else if c == cell.cost
                        && let Some(&old) = self.rank.get(self.best[p as usize] as usize)
                    {
                        let new = self.rank[n as usize];
                        if new.0 != NONE && new.0 == old.0 && new.1 < old.1 {
                            self.best[p as usize] = n;
                        }
                    }
                    continue;
                }
                if cell.count(c, sum) {
                    let extra = u32::from(cell.effect().is_some());
                    let total = cell.acc.saturating_add(extra);
                    if total < cell.cost {
                        cell.cost = total;
                        self.queue.push(total, p);
                    }
                }
            }
            self.flush(u32::MAX);
        }
        let g = self.cells[self.goal as usize].cost;
        if g == INF || !sum {
            return g;
        }
        // The relaxed plan: back from the goal along best supporters.
        self.marked.fill(false);
        self.in_plan.fill(false);
        let mut plan = vec![];
        let mut stack = vec![self.goal];
        while let Some(n) = stack.pop() {
            if std::mem::replace(&mut self.marked[n as usize], true) {
                continue;
            }
            match self.cells[n as usize].effect() {
                None if self.cells[n as usize].tag == OR => {
                    let mut b = self.best[n as usize];
                    if b == NONE {
                        continue;
                    }
                    // Among supporters as cheap as the best, one the relaxed
                    // plan has already (fewer actions for the same cost).
                    let c = self.cells[n as usize].cost;
                    if let Some(&k) = self.kids(n).iter().find(|&&k| {
                        self.cells[k as usize].cost == c
                            && (self.marked[k as usize]
                                || self.cells[k as usize]
                                    .effect()
                                    .is_some_and(|a| self.in_plan[a as usize]))
                    }) {
                        b = k;
                    }
                    stack.push(b);
                }
                effect => {
                    if let Some(a) = effect
                        && !std::mem::replace(&mut self.in_plan[a as usize], true)
                    {
                        plan.push(a);
                    }
                    stack.extend(self.kids(n).iter().rev());
                }
            }
        }
        for &a in &plan {
            if self.cells[self.pre[a as usize] as usize].cost == 0 {
                preferred.push(a);
            }
        }
        preferred.sort_unstable();
        plan.len() as u32
    }
}

/// The groups of a graph: `And` nodes with the same children in the same
/// order, such as `clear(p)` in each of the 30 actions that put a block on
/// `p` at 30 blocks. A group counts its children once for all its members
/// and is reached as each member would have been alone: the same cost,
/// each member pushed at its own place in the parent list that completes
/// it, so that ties fall as in the graph without groups
/// (`Graph::ungrouped`). In a child's parent list a member stands as one
/// run of entries (`k` of them for a child `k` times among the children:
/// a node's parents are listed node by node); the group's entry replaces
/// the first member's run, the other runs go. A candidate whose members'
/// runs are not in that shape, in the members' order, stays apart.
/// Returns the groups and the new parent lists (the groups, numbered after
/// the nodes, have none).
fn group(
    kind: &[Kind],
    kids: &[Vec<u32>],
    parent_start: &[u32],
    parents: &[u32],
) -> (Groups, Vec<u32>, Vec<u32>) {
    let found = same_children(kind, kids);
    if found.is_empty() {
        return (Groups::default(), parent_start.to_vec(), parents.to_vec());
    }
    // Per node: its candidate and its place among the members, if any.
    let mut cand: Vec<Option<(usize, usize)>> = vec![None; kind.len()];
    // The children of candidates, each once.
    let mut children = vec![];
    let mut is_child = vec![false; kind.len()];
    for (g, ms) in found.iter().enumerate() {
        for (j, &m) in ms.iter().enumerate() {
            cand[m as usize] = Some((g, j));
        }
        for &c in &kids[ms[0] as usize] {
            if !std::mem::replace(&mut is_child[c as usize], true) {
                children.push(c as usize);
            }
        }
    }
    let parents_of = |c: usize| &parents[parent_start[c] as usize..parent_start[c + 1] as usize];
    // One pass over each child's parents: which candidates have their
    // members' runs in order, and where each run starts.
    let mut valid = vec![true; found.len()];
    let mut starts: HashMap<(usize, usize), Vec<u32>> = HashMap::new();
    // Per candidate: (the child it was last met in, its count k of that
    // child, member now, entries of its run so far, last place).
    let mut seen = vec![(usize::MAX, 0, 0, 0, 0); found.len()];
    let mut met = vec![];
    for &c in &children {
        met.clear();
        for (i, &p) in parents_of(c).iter().enumerate() {
            let Some((g, j)) = cand[p as usize] else {
                continue;
            };
            let st = &mut seen[g];
            if st.0 != c {
                let k = kids[found[g][0] as usize]
                    .iter()
                    .filter(|&&x| x as usize == c);
                *st = (c, k.count(), usize::MAX, 0, 0);
                met.push(g);
            }
            let k = st.1;
            if st.2 == usize::MAX && j == 0 || st.2 != usize::MAX && st.2 + 1 == j && st.3 == k {
                (st.2, st.3, st.4) = (j, 1, i);
                starts.entry((g, c)).or_default().push(i as u32);
            } else if st.2 == j && st.3 < k && st.4 + 1 == i {
                st.3 += 1;
                st.4 = i;
            } else {
                valid[g] = false;
            }
        }
        for &g in &met {
            let (_, k, j, n, _) = seen[g];
            if j.wrapping_add(1) != found[g].len() || n != k {
                valid[g] = false;
            }
        }
    }
    let base = kind.len() as u32;
    let mut gr = Groups::default();
    // Per candidate kept: its group's node.
    let mut node = vec![NONE; found.len()];
    for (g, ms) in found.iter().enumerate().filter(|(g, _)| valid[*g]) {
        node[g] = base + gr.ranges.len() as u32;
        let from = gr.members.len() as u32;
        gr.members.extend_from_slice(ms);
        gr.ranges.push((from, gr.members.len() as u32));
    }
    let mut new_start = Vec::with_capacity(parent_start.len() + gr.ranges.len());
    let mut new_parents = Vec::with_capacity(parents.len());
    for c in 0..kind.len() {
        new_start.push(new_parents.len() as u32);
        let list = parents_of(c);
        if !is_child[c] {
            new_parents.extend_from_slice(list);
            gr.place.extend(0..list.len() as u32);
            continue;
        }
        for (i, &p) in list.iter().enumerate() {
            match cand[p as usize] {
                Some((g, j)) if node[g] != NONE => {
                    if j == 0 {
                        let at = &starts[&(g, c)][1..];
                        let from = gr.places.len() as u32;
                        gr.places.extend_from_slice(at);
                        gr.spread
                            .insert(new_parents.len() as u32, (from, gr.places.len() as u32));
                        gr.place.push(i as u32);
                        new_parents.push(node[g]);
                    }
                }
                _ => {
                    gr.place.push(i as u32);
                    new_parents.push(p);
                }
            }
        }
    }
    for _ in 0..=gr.ranges.len() {
        new_start.push(new_parents.len() as u32);
    }
    (gr, new_start, new_parents)
}

/// The `And` nodes with the same children in the same order, in sets of
/// two or more, each in node order.
fn same_children(kind: &[Kind], kids: &[Vec<u32>]) -> Vec<Vec<u32>> {
    // Nodes by a hash of their children (FxHash's step); equal hashes are
    // told apart by their children, along a chain of first nodes.
    let key = |ks: &[u32]| {
        ks.iter().fold(ks.len() as u64, |h, &k| {
            (h.rotate_left(5) ^ u64::from(k)).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95)
        })
    };
    let ands = kind.iter().filter(|k| **k == Kind::And).count();
    let mut by_key: HashMap<u64, usize, BuildHasherDefault<Hashed>> =
        HashMap::with_capacity_and_hasher(ands, BuildHasherDefault::default());
    // Per set: its first node, the others, the next set of the same hash.
    let mut sets: Vec<(u32, Vec<u32>, usize)> = Vec::with_capacity(ands);
    for (i, (k, ks)) in kind.iter().zip(kids).enumerate() {
        if *k != Kind::And || ks.is_empty() {
            continue;
        }
        let new = sets.len();
        let mut g = *by_key.entry(key(ks)).or_insert(new);
        if g == new {
            sets.push((i as u32, vec![], usize::MAX));
            continue;
        }
        loop {
            if kids[sets[g].0 as usize] == *ks {
                sets[g].1.push(i as u32);
                break;
            }
            if sets[g].2 == usize::MAX {
                sets[g].2 = sets.len();
                sets.push((i as u32, vec![], usize::MAX));
                break;
            }
            g = sets[g].2;
        }
    }
    sets.into_iter()
        .filter(|s| !s.1.is_empty())
        .map(|(first, more, _)| {
            let mut ms = vec![first];
            ms.extend(more);
            ms
        })
        .collect()
}

/// A hasher for keys that are hashes already: the key itself.
#[derive(Default)]
struct Hashed(u64);

impl Hasher for Hashed {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 << 8) | u64::from(b);
        }
    }

    fn write_u64(&mut self, n: u64) {
        self.0 = n;
    }
}
