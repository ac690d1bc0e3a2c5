//! Searches on a grounded task. Satisficing: greedy best-first search with
//! lazy evaluation and preferred operators on hFF and on the count of
//! unmet goal conjuncts (LAMA's first search, the count for its landmarks)
//! finds a plan, action elimination drops the steps it does not need,
//! weighted A* (weights 2, then 1) looks for a shorter one within a few
//! hundred heuristic evaluations, and plan neighbourhood graph search for
//! a shorter path among the states near the plan's, without heuristic
//! evaluations; each within a budget tied to the first search's
//! evaluations, so the plan returned depends only on the task. Optimal: A*
//! on hmax. States are rows of one array, found again through a hash table
//! of their indices; a successor is its parent's row with an action's few
//! changes.

use super::Task;
use super::relaxed::{Graph, Heuristic, INF};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};
use std::time::Instant;

/// What a search may spend.
#[derive(Clone, Copy, Debug)]
pub struct Budget {
    /// Most distinct states.
    pub states: usize,
    /// When to stop.
    pub deadline: Option<Instant>,
    /// Most bytes the search's own tables may hold.
    pub bytes: usize,
}

/// Why a search stopped without a plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    States,
    Time,
    Memory,
    /// Every reachable state was seen.
    Exhausted,
}

/// How far a search got.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stats {
    pub expanded: usize,
    pub states: usize,
    pub depth: usize,
    pub evaluations: usize,
    /// The first plan's length, and the evaluations that found it.
    pub first_length: Option<usize>,
    pub first_evaluations: Option<usize>,
    /// Nodes of the relaxed graph.
    pub graph_nodes: usize,
}

/// The states seen, each stored once.
struct Registry {
    stride: usize,
    data: Vec<u32>,
    hashes: Vec<u64>,
    table: Vec<u32>,
}

const EMPTY: u32 = u32::MAX;

fn hash(s: &[u32]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &x in s {
        h = (h ^ u64::from(x)).wrapping_mul(0x0000_0100_0000_01b3);
        h ^= h >> 29;
    }
    h
}

impl Registry {
    fn new(stride: usize) -> Registry {
        Registry {
            stride,
            data: vec![],
            hashes: vec![],
            table: vec![EMPTY; 1024],
        }
    }

    fn len(&self) -> usize {
        self.hashes.len()
    }

    fn get(&self, id: u32) -> &[u32] {
        let i = id as usize * self.stride;
        &self.data[i..i + self.stride]
    }

    fn bytes(&self) -> usize {
        self.data.capacity() * 4 + self.hashes.capacity() * 8 + self.table.len() * 4
    }

    /// The state's id, and whether it is new.
    fn insert(&mut self, s: &[u32]) -> (u32, bool) {
        let h = hash(s);
        let mask = self.table.len() - 1;
        let mut i = (h as usize) & mask;
        loop {
            let id = self.table[i];
            if id == EMPTY {
                break;
            }
            if self.hashes[id as usize] == h && self.get(id) == s {
                return (id, false);
            }
            i = (i + 1) & mask;
        }
        let id = self.hashes.len() as u32;
        self.table[i] = id;
        self.hashes.push(h);
        self.data.extend_from_slice(s);
        if self.hashes.len() * 2 > self.table.len() {
            self.grow();
        }
        (id, true)
    }

    fn grow(&mut self) {
        let size = self.table.len() * 2;
        let mut table = vec![EMPTY; size];
        let mask = size - 1;
        for (id, &h) in self.hashes.iter().enumerate() {
            let mut i = (h as usize) & mask;
            while table[i] != EMPTY {
                i = (i + 1) & mask;
            }
            table[i] = id as u32;
        }
        self.table = table;
    }
}

/// The actions worth testing in a state: those with an atom their
/// precondition needs, filed under it, and those without one.
struct Index {
    by_atom: HashMap<(u32, u32), Vec<u32>>,
    always: Vec<u32>,
}

impl Index {
    fn new(t: &Task) -> Index {
        let mut by_atom: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
        let mut always = vec![];
        for (i, a) in t.actions.iter().enumerate() {
            let key = a.pre.iter().find_map(|c| match c {
                super::Cond::Is(v, x) => Some((*v, *x)),
                super::Cond::And(xs) => xs.iter().find_map(|c| match c {
                    super::Cond::Is(v, x) => Some((*v, *x)),
                    _ => None,
                }),
                _ => None,
            });
            match key {
                Some(k) => by_atom.entry(k).or_default().push(i as u32),
                None => always.push(i as u32),
            }
        }
        Index { by_atom, always }
    }

    /// The actions whose precondition holds in `s`, in order.
    fn applicable(&self, t: &Task, s: &[u32], out: &mut Vec<u32>) {
        out.clear();
        out.extend(
            self.always
                .iter()
                .copied()
                .filter(|&a| t.all_hold(&t.actions[a as usize].pre, s)),
        );
        for (v, &x) in s.iter().enumerate() {
            if let Some(list) = self.by_atom.get(&(v as u32, x)) {
                out.extend(
                    list.iter()
                        .copied()
                        .filter(|&a| t.all_hold(&t.actions[a as usize].pre, s)),
                );
            }
        }
        out.sort_unstable();
    }
}

/// A search over one task: the states it has seen, their heuristic values.
pub struct Searcher<'t> {
    t: &'t Task,
    start: Vec<u32>,
    goal_parts: Vec<super::Cond>,
    graph: &'t mut Graph,
    index: Index,
    reg: Registry,
    h: Vec<u32>,
    budget: Budget,
    pub stats: Stats,
    scratch: Vec<u32>,
    preferred: Vec<u32>,
    ticks: usize,
}

const UNKNOWN: u32 = u32::MAX - 1;
const NO_PARENT: (u32, u32) = (u32::MAX, u32::MAX);

impl<'t> Searcher<'t> {
    /// A search on a task from a state (`graph`: the task's relaxed graph).
    pub fn new(t: &'t Task, start: &[u32], graph: &'t mut Graph, budget: Budget) -> Searcher<'t> {
        let mut reg = Registry::new(start.len());
        reg.insert(start);
        fn flatten(c: &super::Cond, out: &mut Vec<super::Cond>) {
            match c {
                super::Cond::And(xs) => xs.iter().for_each(|x| flatten(x, out)),
                c => out.push(c.clone()),
            }
        }
        let mut goal_parts = vec![];
        t.goal.iter().for_each(|c| flatten(c, &mut goal_parts));
        Searcher {
            graph,
            index: Index::new(t),
            goal_parts,
            start: start.to_vec(),
            t,
            reg,
            h: vec![UNKNOWN],
            budget,
            stats: Stats::default(),
            scratch: vec![],
            preferred: vec![],
            ticks: 0,
        }
    }

    fn check(&mut self, open: usize) -> Result<(), Stop> {
        self.stats.states = self.reg.len();
        if self.reg.len() > self.budget.states {
            return Err(Stop::States);
        }
        self.ticks += 1;
        if self.ticks.is_multiple_of(64) {
            if let Some(d) = self.budget.deadline
                && Instant::now() > d
            {
                return Err(Stop::Time);
            }
            let bytes = self.reg.bytes() + self.graph.bytes() + open * 24 + self.h.capacity() * 12;
            if bytes > self.budget.bytes {
                return Err(Stop::Memory);
            }
        }
        Ok(())
    }

    fn insert(&mut self, s: &[u32]) -> (u32, bool) {
        let r = self.reg.insert(s);
        if r.1 {
            self.h.push(UNKNOWN);
        }
        r
    }

    /// The heuristic value of a state (cached), and its preferred operators.
    fn evaluate(&mut self, id: u32, h: Heuristic) -> u32 {
        let s = self.reg.get(id).to_vec();
        self.stats.evaluations += 1;
        let v = self.graph.eval(&s, h, &mut self.preferred);
        self.h[id as usize] = v;
        v
    }

    /// How many of the goal's conjuncts (`and`s and `all`s flattened) do
    /// not hold.
    fn unmet(&self, s: &[u32]) -> u64 {
        self.goal_parts
            .iter()
            .filter(|c| self.t.holds(c, s) != Ok(true))
            .count() as u64
    }

    fn cached(&mut self, id: u32, h: Heuristic) -> u32 {
        match self.h[id as usize] {
            UNKNOWN => self.evaluate(id, h),
            v => v,
        }
    }

    fn path(parents: &HashMap<u32, (u32, u32)>, mut id: u32) -> Vec<u32> {
        let mut out = vec![];
        while let Some(&(p, a)) = parents.get(&id) {
            if (p, a) == NO_PARENT {
                break;
            }
            out.push(a);
            id = p;
        }
        out.reverse();
        out
    }

    /// Greedy best-first search, lazy, with preferred operators, on hFF
    /// and on the count of unmet goal conjuncts (LAMA's first search, the
    /// count standing in for its landmark count).
    pub fn gbfs(&mut self) -> Result<Vec<u32>, Stop> {
        let t = self.t;
        if t.goal_holds(&self.start) {
            return Ok(vec![]);
        }
        let mut parents: HashMap<u32, (u32, u32)> = HashMap::from([(0, NO_PARENT)]);
        let mut depth: HashMap<u32, usize> = HashMap::from([(0, 0)]);
        // (key, sequence, parent, action). Four queues, taken in turn:
        // every successor and the preferred ones by their parent's hFF (it
        // is evaluated when taken out), first in first out among equals;
        // every successor and the preferred ones by their own count of
        // unmet goal conjuncts (cheap, so counted at once), then the
        // parent's hFF. The count sees what the relaxation cannot (a move
        // that undoes a conjunct). When either value reaches a new best,
        // the preferred queues get 1,000 turns ahead.
        type Entry = Reverse<(u64, u64, u32, u32)>;
        const PREFERRED: [bool; 4] = [false, true, false, true];
        let mut open: [BinaryHeap<Entry>; 4] = Default::default();
        let mut priority = [0i64; 4];
        let mut seq = 0u64;
        let mut best = self.evaluate(0, Heuristic::Ff);
        let mut best_unmet = self.unmet(&self.start);
        let mut push_successors =
            |this: &mut Self, id: u32, h: u32, open: &mut [BinaryHeap<Entry>; 4]| {
                this.stats.expanded += 1;
                let s = this.reg.get(id).to_vec();
                let mut apps = std::mem::take(&mut this.scratch);
                this.index.applicable(t, &s, &mut apps);
                let h = u64::from(h);
                for &a in &apps {
                    let unmet = match t.after(&t.actions[a as usize], &s) {
                        Some(child) => this.unmet(&child),
                        None => u64::from(u32::MAX),
                    };
                    let preferred = this.preferred.binary_search(&a).is_ok();
                    let keys = [h << 32, h << 32, (unmet << 32) | h, (unmet << 32) | h];
                    for (q, key) in keys.into_iter().enumerate() {
                        if preferred || !PREFERRED[q] {
                            open[q].push(Reverse((key, seq, id, a)));
                            seq += 1;
                        }
                    }
                }
                this.scratch = apps;
            };
        push_successors(self, 0, best, &mut open);
        loop {
            // The queue with the fewest turns; a preferred one on a tie.
            let Some(q) = (0..4)
                .filter(|&q| !open[q].is_empty())
                .min_by_key(|&q| (priority[q], !PREFERRED[q]))
            else {
                return Err(Stop::Exhausted);
            };
            priority[q] += 1;
            let Some(Reverse((_, _, p, a))) = open[q].pop() else {
                continue;
            };
            let Some(child) = t.after(&t.actions[a as usize], self.reg.get(p)) else {
                continue;
            };
            let (id, new) = self.insert(&child);
            if !new {
                continue;
            }
            parents.insert(id, (p, a));
            let d = depth.get(&p).copied().unwrap_or(0) + 1;
            depth.insert(id, d);
            self.stats.depth = self.stats.depth.max(d);
            self.check(open.iter().map(BinaryHeap::len).sum())?;
            if t.goal_holds(&child) {
                return Ok(Self::path(&parents, id));
            }
            let h = self.evaluate(id, Heuristic::Ff);
            let unmet = self.unmet(&child);
            if h < best || unmet < best_unmet {
                best = best.min(h);
                best_unmet = best_unmet.min(unmet);
                for q in (0..4).filter(|&q| PREFERRED[q]) {
                    priority[q] -= 1000;
                }
            }
            push_successors(self, id, h, &mut open);
        }
    }

    /// Weighted A* (f = g + w h) for a plan shorter than `bound`, within
    /// `limit` heuristic evaluations; `Ok(None)`: there is none within this
    /// search. With `optimal` the goal
    /// is tested when a state is expanded (A* with an admissible h finds a
    /// shortest plan); otherwise when it is generated, and a state that
    /// could only end a plan as long as the bound is not evaluated.
    pub fn wastar(
        &mut self,
        w: u32,
        bound: usize,
        h: Heuristic,
        limit: usize,
        optimal: bool,
    ) -> Result<Option<Vec<u32>>, Stop> {
        let t = self.t;
        let mut g: HashMap<u32, u32> = HashMap::from([(0, 0)]);
        let mut parents: HashMap<u32, (u32, u32)> = HashMap::from([(0, NO_PARENT)]);
        // (f, h, sequence, state, g)
        type Entry = Reverse<(u64, u32, u64, u32, u32)>;
        let mut open: BinaryHeap<Entry> = BinaryHeap::new();
        if t.goal_holds(&self.start) {
            return Ok(Some(vec![]));
        }
        let h0 = self.cached(0, h);
        if h0 == INF {
            return Ok(None);
        }
        let mut seq = 0u64;
        open.push(Reverse((u64::from(w) * u64::from(h0), h0, seq, 0, 0)));
        let mut apps = vec![];
        let started = self.stats.evaluations;
        while let Some(Reverse((_, _, _, id, gid))) = open.pop() {
            if g.get(&id) != Some(&gid) {
                continue;
            }
            let s = self.reg.get(id).to_vec();
            if optimal && t.goal_holds(&s) {
                return Ok(Some(Self::path(&parents, id)));
            }
            if gid as usize + 1 >= bound {
                continue;
            }
            self.stats.expanded += 1;
            self.index.applicable(t, &s, &mut apps);
            if id == 0 && apps.len() > limit {
                // The evaluations left could not cover even the start's
                // successors (a kitchen of 6,000 objects has 6,000 of them,
                // at 0.1 s an evaluation): stop before spending them.
                return Err(Stop::States);
            }
            for &a in &apps {
                let Some(child) = t.after(&t.actions[a as usize], &s) else {
                    continue;
                };
                let (cid, _) = self.insert(&child);
                self.check(open.len())?;
                if self.stats.evaluations - started > limit {
                    return Err(Stop::States);
                }
                let ng = gid + 1;
                if g.get(&cid).is_some_and(|&old| old <= ng) {
                    continue;
                }
                g.insert(cid, ng);
                parents.insert(cid, (id, a));
                self.stats.depth = self.stats.depth.max(ng as usize);
                if !optimal {
                    if t.goal_holds(&child) {
                        return Ok(Some(Self::path(&parents, cid)));
                    }
                    if ng as usize + 1 >= bound {
                        continue;
                    }
                }
                let hc = self.cached(cid, h);
                if hc == INF {
                    continue;
                }
                seq += 1;
                let f = u64::from(ng) + u64::from(w) * u64::from(hc);
                open.push(Reverse((f, hc, seq, cid, ng)));
            }
        }
        Ok(None)
    }

    /// A plan shorter than `plan` through the states near it, if one
    /// turns up within `limit` generated states (plan neighbourhood graph
    /// search, Nakhost and Müller 2010): a breadth-first search from all
    /// of the plan's states at once, then a shortest path from the start
    /// to a goal state over the transitions it saw. The neighbourhood
    /// doubles while no shorter plan turns up. No heuristic evaluations,
    /// so it stays cheap where an evaluation is dear (30 blocks).
    pub fn neighbourhood(&mut self, mut plan: Vec<u32>, limit: usize) -> Vec<u32> {
        let mut size = 256usize;
        let mut spent = 0usize;
        while plan.len() > 1 && spent < limit {
            let n = size.min(limit - spent);
            let (found, generated) = self.around(&plan, n);
            spent += generated;
            match found {
                Some(p) if p.len() < plan.len() => plan = eliminate(self.t, &self.start, p),
                Some(_) if generated < n => break,
                None => break,
                Some(_) => size *= 2,
            }
        }
        plan
    }

    /// One round of [`Self::neighbourhood`] with at most `n` generated
    /// states: a shortest plan through them (`None`: the deadline or the
    /// memory budget stopped it), and how many it generated.
    fn around(&mut self, plan: &[u32], n: usize) -> (Option<Vec<u32>>, usize) {
        let t = self.t;
        let mut reg = Registry::new(self.start.len());
        let mut s = self.start.clone();
        reg.insert(&s);
        for &a in plan {
            match t.successor(&t.actions[a as usize], &s) {
                Some(next) => s = next,
                None => return (None, 0),
            }
            reg.insert(&s);
        }
        // Expanded states are 0..offsets.len()-1, in the order they were
        // found (breadth first from the plan's states); their transitions
        // are edges[offsets[i]..offsets[i + 1]].
        let mut offsets = vec![0usize];
        let mut edges: Vec<(u32, u32)> = vec![];
        let mut apps = vec![];
        let mut generated = 0usize;
        let mut next = 0usize;
        while next < reg.len() && generated < n {
            if next % 64 == 63
                && (self.budget.deadline.is_some_and(|d| Instant::now() > d)
                    || reg.bytes() + edges.capacity() * 8 > self.budget.bytes / 2)
            {
                return (None, generated);
            }
            let s = reg.get(next as u32).to_vec();
            self.index.applicable(t, &s, &mut apps);
            for &a in &apps {
                let Some(child) = t.after(&t.actions[a as usize], &s) else {
                    continue;
                };
                generated += 1;
                edges.push((a, reg.insert(&child).0));
            }
            offsets.push(edges.len());
            next += 1;
        }
        self.stats.expanded += next;
        // Breadth first from the start over what was seen.
        let mut parent = vec![NO_PARENT; reg.len()];
        let mut queue = std::collections::VecDeque::from([0u32]);
        parent[0] = (0, u32::MAX);
        while let Some(u) = queue.pop_front() {
            if t.goal_holds(reg.get(u)) {
                let mut out = vec![];
                let mut v = u;
                while v != 0 {
                    let (p, a) = parent[v as usize];
                    out.push(a);
                    v = p;
                }
                out.reverse();
                return (Some(out), generated);
            }
            let u = u as usize;
            if u + 1 >= offsets.len() {
                continue;
            }
            for &(a, v) in &edges[offsets[u]..offsets[u + 1]] {
                if parent[v as usize] == NO_PARENT {
                    parent[v as usize] = (u as u32, a);
                    queue.push_back(v);
                }
            }
        }
        (Some(plan.to_vec()), generated)
    }
}

/// The plan with the steps it does not need taken out: greedily, each step
/// with the later steps that no longer apply without it, while the rest
/// still reaches the goal (action elimination).
fn eliminate(t: &Task, start: &[u32], mut plan: Vec<u32>) -> Vec<u32> {
    let mut i = 0;
    while i < plan.len() {
        let mut s = start.to_vec();
        for &a in &plan[..i] {
            match t.successor(&t.actions[a as usize], &s) {
                Some(n) => s = n,
                None => return plan,
            }
        }
        let mut kept: Vec<u32> = plan[..i].to_vec();
        for &a in &plan[i + 1..] {
            if let Some(n) = t.successor(&t.actions[a as usize], &s) {
                s = n;
                kept.push(a);
            }
        }
        if kept.len() < plan.len() && t.goal_holds(&s) {
            plan = kept;
        } else {
            i += 1;
        }
    }
    plan
}

/// How to search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// A plan fast, then shorter ones within a budget tied to the first
    /// search's effort.
    Satisficing,
    /// A shortest plan (A* on hmax).
    Optimal,
}

/// A plan from `start` (indices into the task's actions), or why there is
/// none; `graph` is the task's relaxed graph.
pub fn solve(
    t: &Task,
    start: &[u32],
    graph: &mut Graph,
    mode: Mode,
    budget: Budget,
) -> (Result<Vec<u32>, Stop>, Stats) {
    let mut s = Searcher::new(t, start, graph, budget);
    s.stats.graph_nodes = s.graph.len();
    let r = match mode {
        Mode::Optimal => match s.wastar(1, usize::MAX, Heuristic::Max, usize::MAX, true) {
            Ok(Some(p)) => Ok(p),
            Ok(None) => Err(Stop::Exhausted),
            Err(e) => Err(e),
        },
        Mode::Satisficing => match s.gbfs() {
            Err(e) => Err(e),
            Ok(plan) => {
                s.stats.first_length = Some(plan.len());
                s.stats.first_evaluations = Some(s.stats.evaluations);
                let mut plan = eliminate(t, start, plan);
                let first = s.stats.evaluations;
                // Shorter plans: weighted A* within four times the
                // heuristic evaluations the first search made, at least
                // 64 and at most 300 (past 20 blocks it finds nothing
                // shorter in four times and that failure was most of the
                // time), stopping at the budget; then the plan's
                // neighbourhood, within about what the first search cost:
                // per evaluation, a state generated for each 32 nodes of
                // the relaxed graph (at 30 blocks, 32 variables, an
                // evaluation takes 20 ns a node and a generated state
                // 0.7 us), or for each n nodes with n > 32 variables (a
                // state is copied and hashed whole: a kitchen of 6,000
                // objects has 6,000), at most 200,000 in all (about 30 MB
                // at 30 blocks).
                let limit = (first * 4).clamp(64, 300);
                for w in [2, 1] {
                    if plan.len() <= 1 {
                        break;
                    }
                    let left = limit.saturating_sub(s.stats.evaluations - first);
                    match s.wastar(w, plan.len(), Heuristic::Ff, left, false) {
                        Ok(Some(p)) if p.len() < plan.len() => plan = eliminate(t, start, p),
                        Ok(_) => {}
                        Err(_) => break,
                    }
                }
                let room = (first * s.graph.len() / start.len().max(32)).min(200_000);
                let plan = s.neighbourhood(plan, room);
                Ok(plan)
            }
        },
    };
    (r, s.stats)
}
