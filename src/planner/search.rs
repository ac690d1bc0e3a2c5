//! Planning on the env's noise-free model: weighted A* from a world state to
//! one where the goal holds, guided by how much of the goal a state satisfies.

use super::{GiveUp, GiveUpReason};
use crate::env::world::{Reading, Support, World};
use crate::env::{Action, Environment};
use crate::lang::evaluator;
use crate::lang::evaluator::Value;
use crate::lang::expr::Expr;
use crate::lang::expr::ExprKind;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashSet};
use std::time::Instant;

/// Most actions a plan may take.
pub const MAX_DEPTH: usize = 30;
/// Most world states a search may visit.
pub const MAX_STATES: usize = 50_000;

/// Does the goal hold in this world?
pub fn holds(goal: &Expr, world: &World) -> bool {
    evaluator::eval(goal, &mut Reading(world))
        .map(|v| v.truthy())
        .unwrap_or(false)
}

/// A canonical key of a world state: a hash of what rests on what, where
/// the robot is, what it holds, which drawers are open and which declared
/// facts hold (64 bits: among
/// the at most 50,000 states of a search, a collision is about 1 in 10^10).
fn key(w: &World) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut parts: Vec<(&str, &Support)> = w
        .objects
        .iter()
        .map(|o| (o.info.name.as_str(), &o.support))
        .collect();
    parts.sort();
    let mut open: Vec<&String> = w.open.iter().collect();
    open.sort();
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (&w.robot, &w.held, parts, open, &w.facts).hash(&mut h);
    h.finish()
}

/// How far a world is towards the goal, in [0, 1]: conjunctions average,
/// disjunctions and `any` take the best, `all` takes the fraction of items
/// that hold, `stacked` the longest tower's share; anything else is 0 or 1.
pub fn progress(goal: &Expr, world: &World) -> f64 {
    soft(goal, world, &mut vec![])
}

fn soft(e: &Expr, w: &World, locals: &mut Vec<(String, Value)>) -> f64 {
    let crisp = |e: &Expr, w: &World, locals: &Vec<(String, Value)>| -> f64 {
        evaluator::eval_with(e, &mut Reading(w), locals)
            .map(|v| if v.truthy() { 1.0 } else { 0.0 })
            .unwrap_or(0.0)
    };
    match &e.kind {
        ExprKind::And(items) => {
            items.iter().map(|x| soft(x, w, locals)).sum::<f64>() / items.len().max(1) as f64
        }
        ExprKind::Or(items) => items.iter().map(|x| soft(x, w, locals)).fold(0.0, f64::max),
        ExprKind::Quant {
            all,
            var,
            domain,
            body,
        } => {
            let Ok(Value::List(items)) = evaluator::eval_with(domain, &mut Reading(w), locals)
            else {
                return 0.0;
            };
            if items.is_empty() {
                return if *all { 1.0 } else { 0.0 };
            }
            let mut scores = vec![];
            for item in items {
                locals.push((var.clone(), item));
                scores.push(soft(body, w, locals));
                locals.pop();
            }
            if *all {
                scores.iter().sum::<f64>() / scores.len() as f64
            } else {
                scores.iter().copied().fold(0.0, f64::max)
            }
        }
        ExprKind::Call(f, args) if f == "stacked" && args.len() == 1 => {
            let Ok(Value::List(items)) = evaluator::eval_with(&args[0], &mut Reading(w), locals)
            else {
                return 0.0;
            };
            let names: Vec<String> = items
                .iter()
                .filter_map(|v| v.as_name().map(str::to_string))
                .collect();
            if names.len() < 2 {
                return crisp(e, w, locals);
            }
            let longest = names
                .iter()
                .map(|n| tower_height(w, n, &names))
                .max()
                .unwrap_or(1);
            (longest - 1) as f64 / (names.len() - 1) as f64
        }
        _ => crisp(e, w, locals),
    }
}

/// How many of `set` stand in a chain from `name` downwards.
fn tower_height(w: &World, name: &str, set: &[String]) -> usize {
    let mut h = 1;
    let mut cur = name.to_string();
    for _ in 0..set.len() {
        match w.object(&cur).map(|o| o.support.clone()) {
            Some(Support::Object(b)) if set.iter().any(|s| s.eq_ignore_ascii_case(&b)) => {
                h += 1;
                cur = b;
            }
            _ => break,
        }
    }
    h
}

/// The rest of the last plan found, to follow while the world comes out as
/// planned: each step is the world key it starts from and its action. A
/// failed action, a disturbance or a new goal leaves a world or goal the
/// plan did not foresee, and the next search starts afresh.
#[derive(Clone, Debug, Default)]
pub struct PlanCache {
    goal: String,
    steps: Vec<(u64, Action)>,
}

impl PlanCache {
    /// The next action towards `goal` from `world`: the cached plan's, if
    /// the world is where it expected to be, else a new plan's; `None` when
    /// the goal holds already, an error when no plan was found.
    pub fn next(
        &mut self,
        model: &dyn Environment,
        world: &World,
        goal: &Expr,
    ) -> Result<Option<Action>, GiveUp> {
        let goal_key = format!("{goal:?}");
        let here = key(world);
        if self.goal == goal_key
            && let Some(i) = self.steps.iter().position(|(k, _)| *k == here)
        {
            self.steps.drain(..i);
            return Ok(self.steps.first().map(|(_, a)| a.clone()));
        }
        self.goal = goal_key;
        self.steps.clear();
        let (actions, _) = plan(model, world, goal)?;
        let mut w = world.clone();
        for a in actions {
            let k = key(&w);
            let Ok(next) = model.model(&w, &a) else { break };
            self.steps.push((k, a));
            w = next;
        }
        Ok(self.steps.first().map(|(_, a)| a.clone()))
    }
}

/// A short action sequence from `start` to a world where `goal` holds, and
/// the world it ends in: weighted A* with the goal's [`progress`] as the
/// heuristic (shortest first among equally promising states). Without a
/// plan, says why the search gave up.
pub fn plan(
    model: &dyn Environment,
    start: &World,
    goal: &Expr,
) -> Result<(Vec<Action>, World), GiveUp> {
    let started = Instant::now();
    if holds(goal, start) {
        return Ok((vec![], start.clone()));
    }
    // The heuristic counts the moves still to make, roughly one per object.
    let scale = start.objects.len().max(1) as f64;
    let h = |w: &World| (1.0 - progress(goal, w)) * scale;
    // (world, how it was reached: parent and action, depth)
    type SearchNode = (World, Option<(usize, Action)>, usize);
    let mut nodes: Vec<SearchNode> = vec![(start.clone(), None, 0)];
    let mut seen: HashSet<u64> = HashSet::new();
    seen.insert(key(start));
    let mut frontier: BinaryHeap<Reverse<(i64, usize)>> = BinaryHeap::new();
    frontier.push(Reverse(((h(start) * 1000.0) as i64, 0)));
    let (mut expanded, mut deepest, mut cut) = (0, 0, false);
    let give_up = |why, expanded, depth| GiveUp {
        why,
        expanded,
        depth,
        ms: started.elapsed().as_secs_f64() * 1000.0,
    };
    while let Some(Reverse((_, idx))) = frontier.pop() {
        let depth = nodes[idx].2;
        deepest = deepest.max(depth);
        if depth >= MAX_DEPTH {
            cut = true;
            continue;
        }
        expanded += 1;
        let successors = model.successors(&nodes[idx].0);
        for (a, n) in successors {
            if !seen.insert(key(&n)) {
                continue;
            }
            let done = holds(goal, &n);
            let f = (depth + 1) as f64 + 2.0 * h(&n);
            nodes.push((n, Some((idx, a)), depth + 1));
            let child = nodes.len() - 1;
            if done {
                let mut path = vec![];
                let mut cur = child;
                while let Some((parent, action)) = nodes[cur].1.clone() {
                    path.push(action);
                    cur = parent;
                }
                path.reverse();
                return Ok((path, nodes[child].0.clone()));
            }
            if nodes.len() > MAX_STATES {
                return Err(give_up(GiveUpReason::States(MAX_STATES), expanded, deepest));
            }
            frontier.push(Reverse(((f * 1000.0) as i64, child)));
        }
    }
    let why = if cut {
        GiveUpReason::Depth(MAX_DEPTH)
    } else {
        GiveUpReason::NoPlan
    };
    Err(give_up(why, expanded, deepest))
}
