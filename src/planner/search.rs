//! Planning on the env's noise-free model. An env that declares its model
//! (a symbolic env, the tabletop) is grounded and searched with a heuristic
//! planner ([`super::grounded`]); any other is searched on its worlds with
//! weighted A* guided by how much of the goal a state satisfies. Both stop
//! at the planner file's budget (`search:`), and a search that ends without
//! a plan says why ([`GiveUp`]).

use super::grounded::{self, BuildError};
use super::{GiveUp, GiveUpReason};
use crate::env::world::{Reading, Support, World};
use crate::env::{Action, Environment};
use crate::lang::evaluator;
use crate::lang::evaluator::Value;
use crate::lang::expr::Expr;
use crate::lang::expr::ExprKind;
use crate::spec::types::{SearchMode, SearchSpec};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashSet};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Does the goal hold in this world? A goal that cannot be evaluated is
/// not a give-up but a failure of the planner, with the evaluator's message
/// (never read as "not yet").
pub fn holds(goal: &Expr, world: &World) -> Result<bool, GiveUp> {
    evaluator::eval(goal, &mut Reading(world))
        .map(|v| v.truthy())
        .map_err(|e| GiveUp {
            why: GiveUpReason::Failed(format!("the goal cannot be evaluated: {}", e.message)),
            expanded: 0,
            depth: 0,
            ms: 0.0,
        })
}

/// A canonical key of a world state: a hash of what rests on what, where
/// the robot is, what it holds, which drawers are open, which declared
/// facts hold and the declared numbers' values (64 bits: among a million
/// states, a collision is about 1 in 4 x 10^7).
pub(super) fn key(w: &World) -> u64 {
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
    if !w.numbers.is_empty() {
        w.numbers.hash(&mut h);
    }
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
    /// How searches go.
    pub search: SearchSpec,
    /// The grounded task of the last search, for the next.
    pub grounded: Grounded,
    /// Plans from an external planner instead (`type: pddl`).
    pub external: Option<super::pddl::External>,
}

/// A grounded task kept between the searches of an episode: the next
/// search from a world it covers (same scene, goal and model; values the
/// first start could reach) skips grounding and building the heuristic.
#[derive(Default)]
pub struct Grounded {
    entry: Option<GroundedEntry>,
}

struct GroundedEntry {
    /// The model it was grounded from (held, so the pointer stays its own)
    /// and the goal and skills.
    model: Arc<crate::env::symbolic::Model>,
    key: String,
    task: grounded::Task,
    graph: grounded::relaxed::Graph,
}

impl Clone for Grounded {
    /// A copy starts empty (a task is one episode's).
    fn clone(&self) -> Grounded {
        Grounded::default()
    }
}

impl std::fmt::Debug for Grounded {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.entry.as_ref().map_or(0, |e| e.task.actions.len());
        write!(f, "Grounded({n} actions)")
    }
}

impl PlanCache {
    /// An empty cache whose searches follow `search`.
    pub fn new(search: &SearchSpec) -> PlanCache {
        PlanCache {
            search: search.clone(),
            ..PlanCache::default()
        }
    }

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
        let actions = match &self.external {
            Some(ext) => {
                let actions = ext.plan(model, world, goal)?;
                if replay(model, world, &actions, goal).is_none() {
                    return Err(GiveUp {
                        why: GiveUpReason::Failed(
                            "the external planner's plan does not reach the goal on the env's model"
                                .into(),
                        ),
                        expanded: 0,
                        depth: actions.len(),
                        ms: 0.0,
                    });
                }
                actions
            }
            None => {
                plan_stats(model, world, goal, &self.search, &mut self.grounded)
                    .0?
                    .0
            }
        };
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

impl PlanCache {
    /// The actions of the plan still to do from the world of the last
    /// [`PlanCache::next`] (none when the goal held there).
    pub fn rest(&self) -> Vec<Action> {
        self.steps.iter().map(|(_, a)| a.clone()).collect()
    }
}

/// What a search may spend, from the planner file's numbers.
struct Limits {
    started: Instant,
    deadline: Option<Instant>,
    states: usize,
    bytes: usize,
}

impl Limits {
    fn new(spec: &SearchSpec) -> Limits {
        let started = Instant::now();
        Limits {
            started,
            deadline: Duration::try_from_secs_f64(spec.budget_s)
                .ok()
                .and_then(|d| started.checked_add(d)),
            states: usize::try_from(spec.budget_states).unwrap_or(usize::MAX),
            bytes: (spec.budget_mb.max(1.0) * 1024.0 * 1024.0) as usize,
        }
    }

    fn ms(&self) -> f64 {
        self.started.elapsed().as_secs_f64() * 1000.0
    }
}

/// What one planning call did, for `monologue plan` and the benchmarks.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct PlanStats {
    /// `grounded` (the declared model, grounded) or `worlds` (the env's
    /// successors).
    pub planner: &'static str,
    /// Ground actions and state variables of the grounded task.
    pub ground_actions: usize,
    pub variables: usize,
    /// Time to ground, and to search, milliseconds.
    pub ground_ms: f64,
    pub search_ms: f64,
    /// Distinct states seen, states expanded, heuristic evaluations.
    pub states: usize,
    pub expanded: usize,
    pub evaluations: usize,
    /// The first plan's length (before it was shortened), and the
    /// heuristic evaluations that found it.
    pub first_length: Option<usize>,
    pub first_evaluations: Option<usize>,
    /// Nodes of the relaxed graph.
    pub graph_nodes: usize,
}

/// A short action sequence from `start` to a world where `goal` holds, and
/// the world it ends in; without a plan, why the search gave up.
pub fn plan(
    model: &dyn Environment,
    start: &World,
    goal: &Expr,
    spec: &SearchSpec,
) -> Result<(Vec<Action>, World), GiveUp> {
    plan_stats(model, start, goal, spec, &mut Grounded::default()).0
}

/// [`plan`], and what it took; `kept` holds the grounded task between calls.
pub fn plan_stats(
    model: &dyn Environment,
    start: &World,
    goal: &Expr,
    spec: &SearchSpec,
    kept: &mut Grounded,
) -> (Result<(Vec<Action>, World), GiveUp>, PlanStats) {
    let limits = Limits::new(spec);
    let mut st = PlanStats::default();
    match holds(goal, start) {
        Ok(false) => {}
        Ok(true) => {
            st.planner = "none";
            return (Ok((vec![], start.clone())), st);
        }
        Err(e) => return (Err(e), st),
    }
    if let Some(d) = model.declared() {
        let ground = grounded::Limits {
            // A ground action takes a few hundred bytes; a quarter of the
            // memory budget for them.
            actions: (limits.bytes / 4 / 512).max(1_000),
            deadline: limits.deadline,
            started: limits.started,
        };
        let key = format!("{goal:?} {:?}", d.skills);
        let reused = kept
            .entry
            .take()
            .filter(|e| Arc::ptr_eq(&e.model, &d.model) && e.key == key)
            .and_then(|e| e.task.state_for(start).map(|s| (e, s)));
        let built = match reused {
            Some(x) => Ok(x),
            None => grounded::build(&d.model, &d.skills, start, goal, ground).map(|task| {
                let graph = grounded::relaxed::Graph::new(&task);
                let s = task.start.clone();
                (
                    GroundedEntry {
                        model: d.model.clone(),
                        key,
                        task,
                        graph,
                    },
                    s,
                )
            }),
        };
        match built {
            Ok((mut entry, state)) => {
                st.planner = "grounded";
                st.ground_actions = entry.task.actions.len();
                st.variables = entry.task.vars.len();
                st.ground_ms = limits.ms();
                let budget = grounded::search::Budget {
                    states: limits.states,
                    deadline: limits.deadline,
                    bytes: limits.bytes,
                };
                let mode = match spec.mode {
                    SearchMode::Satisficing => grounded::search::Mode::Satisficing,
                    SearchMode::Optimal => grounded::search::Mode::Optimal,
                };
                let (found, stats) =
                    grounded::search::solve(&entry.task, &state, &mut entry.graph, mode, budget);
                st.search_ms = limits.ms() - st.ground_ms;
                st.states = stats.states;
                st.expanded = stats.expanded;
                st.evaluations = stats.evaluations;
                st.first_length = stats.first_length;
                st.first_evaluations = stats.first_evaluations;
                st.graph_nodes = stats.graph_nodes;
                let task = &entry.task;
                let outcome = match found {
                    Ok(steps) => {
                        let actions: Vec<Action> =
                            steps.iter().map(|&i| task.action(i as usize)).collect();
                        // (None: the grounded model disagrees with the env's;
                        // search on the env's worlds instead.)
                        replay(model, start, &actions, goal).map(|end| Ok((actions, end)))
                    }
                    Err(stop) => {
                        use grounded::search::Stop;
                        Some(Err(GiveUp {
                            why: match stop {
                                Stop::States => GiveUpReason::States(limits.states),
                                Stop::Time => GiveUpReason::Time(spec.budget_s),
                                Stop::Memory => GiveUpReason::Memory(spec.budget_mb),
                                Stop::Exhausted => GiveUpReason::NoPlan,
                            },
                            expanded: stats.expanded,
                            depth: stats.depth,
                            ms: limits.ms(),
                        }))
                    }
                };
                kept.entry = Some(entry);
                if let Some(r) = outcome {
                    return (r, st);
                }
            }
            Err(BuildError::GaveUp(g)) => return (Err(g), st),
            Err(BuildError::Unsupported(_)) => {}
        }
    }
    st.planner = "worlds";
    let r = search_worlds(model, start, goal, &limits, &mut st);
    st.search_ms = limits.ms() - st.ground_ms;
    (r, st)
}

/// The world after a plan, if every step applies and the goal then holds.
fn replay(model: &dyn Environment, start: &World, plan: &[Action], goal: &Expr) -> Option<World> {
    let mut w = start.clone();
    for a in plan {
        w = model.model(&w, a).ok()?;
    }
    holds(goal, &w).ok()?.then_some(w)
}

/// Weighted A* on the env's worlds with the goal's [`progress`] as the
/// heuristic (shortest first among equally promising states), for envs
/// without a declared model.
fn search_worlds(
    model: &dyn Environment,
    start: &World,
    goal: &Expr,
    limits: &Limits,
    st: &mut PlanStats,
) -> Result<(Vec<Action>, World), GiveUp> {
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
    let (mut expanded, mut deepest) = (0, 0);
    let give_up = |why, expanded, depth| GiveUp {
        why,
        expanded,
        depth,
        ms: limits.ms(),
    };
    while let Some(Reverse((_, idx))) = frontier.pop() {
        let depth = nodes[idx].2;
        deepest = deepest.max(depth);
        expanded += 1;
        st.expanded = expanded;
        st.states = nodes.len();
        if expanded % 64 == 0 && limits.deadline.is_some_and(|d| Instant::now() > d) {
            let secs = limits
                .deadline
                .map(|d| d.saturating_duration_since(limits.started).as_secs_f64())
                .unwrap_or(0.0);
            return Err(give_up(GiveUpReason::Time(secs), expanded, deepest));
        }
        let successors = model.successors(&nodes[idx].0);
        for (a, n) in successors {
            if !seen.insert(key(&n)) {
                continue;
            }
            let done = holds(goal, &n)?;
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
            if nodes.len() > limits.states {
                return Err(give_up(
                    GiveUpReason::States(limits.states),
                    expanded,
                    deepest,
                ));
            }
            // A world is about its objects' supports and some bookkeeping.
            if nodes.len() * (start.objects.len() * 48 + 256) > limits.bytes {
                let mb = limits.bytes as f64 / (1024.0 * 1024.0);
                return Err(give_up(GiveUpReason::Memory(mb.round()), expanded, deepest));
            }
            frontier.push(Reverse(((f * 1000.0) as i64, child)));
        }
    }
    Err(give_up(GiveUpReason::NoPlan, expanded, deepest))
}
