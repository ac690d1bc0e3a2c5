//! Planning on the env's noise-free model: breadth-first search from a world
//! state to one where the goal holds, and writing actions, sub-goals and
//! thoughts as the format's text.

use crate::compile::CompiledTask;
use crate::env::world::{Support, World};
use crate::env::{Action, Environment};
use crate::lang::eval;
use crate::lang::eval::Value;
use crate::lang::expr::Expr;
use crate::lang::expr::ExprKind;
use crate::lang::pattern::SlotType;
use crate::prompt::format::ACTION_KIND;
use crate::prompt::pattern::{Data, render};
use crate::transcript::record::Event;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashSet};

/// Most actions a plan may take.
pub const MAX_DEPTH: usize = 12;
/// Most world states a search may visit.
pub const MAX_STATES: usize = 50_000;

/// Does the goal hold in this world?
pub fn holds(goal: &Expr, world: &World) -> bool {
    let mut w = world.clone();
    eval::eval(goal, &mut w)
        .map(|v| v.truthy())
        .unwrap_or(false)
}

/// A canonical key of a world state.
fn key(w: &World) -> String {
    let mut parts: Vec<String> = w
        .objects
        .iter()
        .map(|o| format!("{}={:?}", o.info.name, o.support))
        .collect();
    parts.sort();
    let mut open = w.open.clone();
    open.sort();
    format!(
        "{:?}|{:?}|{}|{}",
        w.robot,
        w.held,
        parts.join(","),
        open.join(",")
    )
}

/// How far a world is towards the goal, in [0, 1]: conjunctions average,
/// disjunctions and `any` take the best, `all` takes the fraction of items
/// that hold, `stacked` the longest tower's share; anything else is 0 or 1.
pub fn progress(goal: &Expr, world: &World) -> f64 {
    let mut w = world.clone();
    soft(goal, &mut w, &mut vec![])
}

fn soft(e: &Expr, w: &mut World, locals: &mut Vec<(String, Value)>) -> f64 {
    let crisp = |e: &Expr, w: &mut World, locals: &Vec<(String, Value)>| -> f64 {
        eval::eval_with(e, w, locals)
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
            let Ok(Value::List(items)) = eval::eval_with(domain, w, locals) else {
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
            let Ok(Value::List(items)) = eval::eval_with(&args[0], w, locals) else {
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

/// A short action sequence from `start` to a world where `goal` holds, and
/// the world it ends in: weighted A* with the goal's [`progress`] as the
/// heuristic (shortest first among equally promising states).
pub fn plan(model: &dyn Environment, start: &World, goal: &Expr) -> Option<(Vec<Action>, World)> {
    if holds(goal, start) {
        return Some((vec![], start.clone()));
    }
    // The heuristic counts the moves still to make, roughly one per object.
    let scale = start.objects.len().max(1) as f64;
    let h = |w: &World| (1.0 - progress(goal, w)) * scale;
    // (world, how it was reached: parent and action, depth)
    type SearchNode = (World, Option<(usize, Action)>, usize);
    let mut nodes: Vec<SearchNode> = vec![(start.clone(), None, 0)];
    let mut seen: HashSet<String> = HashSet::new();
    seen.insert(key(start));
    let mut frontier: BinaryHeap<Reverse<(i64, usize)>> = BinaryHeap::new();
    frontier.push(Reverse(((h(start) * 1000.0) as i64, 0)));
    while let Some(Reverse((_, idx))) = frontier.pop() {
        let depth = nodes[idx].2;
        if depth >= MAX_DEPTH {
            continue;
        }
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
                return Some((path, nodes[child].0.clone()));
            }
            if nodes.len() > MAX_STATES {
                return None;
            }
            frontier.push(Reverse(((f * 1000.0) as i64, child)));
        }
    }
    None
}

/// The skill that ends an episode: an argument-less `done` or `stop`.
pub fn terminal_skill(task: &CompiledTask) -> Option<&str> {
    task.env
        .spec
        .skills
        .iter()
        .find(|(n, args)| args.is_empty() && matches!(n.as_str(), "done" | "stop"))
        .map(|(n, _)| n.as_str())
}

/// Writes an action as the planner's part of an action line (join + body +
/// constant suffixes such as " and continue").
pub fn action_text(
    task: &CompiledTask,
    kind: usize,
    suffixes: &[(Vec<usize>, bool)],
    a: &Action,
) -> Option<String> {
    let fmt = &task.format.format;
    let k = &fmt.kinds[kind];
    let mut body = None;
    for f in k.forms.iter().filter(|f| f.skill == a.skill) {
        let free: Vec<&str> = f
            .pattern
            .slots()
            .filter(|s| !matches!(s.ty, SlotType::Choice(_)))
            .map(|s| s.name.as_str())
            .collect();
        if free.len() == a.args.len() && free.iter().all(|s| a.args.contains_key(*s)) {
            let data: Data = a
                .args
                .iter()
                .map(|(k, v)| (k.clone(), v.clone().into()))
                .collect();
            if let Ok(t) = render(&f.pattern, &data) {
                body = Some(t);
                break;
            }
        }
    }
    let mut text = format!("{}{}", k.join, body?);
    if Some(a.skill.as_str()) == terminal_skill(task) {
        return Some(text);
    }
    for (kinds, _optional) in suffixes {
        if let Some(t) = kinds.iter().find_map(|&s| {
            fmt.kinds[s]
                .forms
                .iter()
                .find(|f| f.pattern.is_constant())
                .and_then(|f| render(&f.pattern, &Data::new()).ok())
        }) {
            text.push_str(&t);
        }
    }
    Some(text)
}

/// The action an action event stands for.
pub fn action_of(task: &CompiledTask, ev: &Event) -> Option<Action> {
    let fmt = &task.format.format;
    let k = &fmt.kinds[fmt.kind(&ev.kind)?];
    let form = match &ev.form {
        Some(f) => k.forms.iter().find(|x| &x.name == f)?,
        None => k.forms.first()?,
    };
    let args = task.env.spec.skills.get(&form.skill)?;
    Some(Action::from_data(&form.skill, args.keys(), &ev.data))
}

/// Sub-goal sentences for the supports that changed between two worlds.
pub fn goal_sentences(task: &CompiledTask, start: &World, end: &World) -> Vec<String> {
    let fmt = &task.format.format;
    end.objects
        .iter()
        .filter(|o| start.object(&o.info.name).map(|s| &s.support) != Some(&o.support))
        .filter_map(|o| match &o.support {
            Support::Object(b) => fmt.relation_sentence("on", &o.info.name, b, true),
            Support::Inside(b) => fmt.relation_sentence("in", &o.info.name, b, true),
            Support::Location(l) => fmt.relation_sentence("on", &o.info.name, l, false),
            _ => None,
        })
        .collect()
}

/// Text for a non-action planned kind (a goal list or a thought), given the
/// world the planner believes in, the goal and the planned end state.
pub fn other_text(
    task: &CompiledTask,
    kind: usize,
    belief: &World,
    goal: &Expr,
    start: &World,
    model: &dyn Environment,
) -> String {
    let fmt = &task.format.format;
    let k = &fmt.kinds[kind];
    let planned = plan(model, belief, goal).map(|(_, end)| end);
    for f in &k.forms {
        let slots: Vec<_> = f.pattern.slots().collect();
        let text = match slots.as_slice() {
            // A list slot: the goal as sub-goal sentences.
            [s] if matches!(s.ty, SlotType::List { .. }) => {
                let end = planned.clone().unwrap_or_else(|| belief.clone());
                let mut data = Data::new();
                data.insert(s.name.clone(), goal_sentences(task, start, &end).into());
                render(&f.pattern, &data).ok()
            }
            // A constant form (`None.`): when the goal holds.
            [] if holds(goal, belief) => render(&f.pattern, &Data::new()).ok(),
            [] => None,
            // Free text: what is still to do.
            [s] if !holds(goal, belief) => {
                let end = planned.clone().unwrap_or_else(|| belief.clone());
                let todo: Vec<String> = goal_sentences(task, belief, &end)
                    .iter()
                    .map(|g| g.replacen(" is ", " is not ", 1))
                    .collect();
                let mut data = Data::new();
                data.insert(
                    s.name.clone(),
                    if todo.is_empty() {
                        "The goal is not reached yet.".to_string()
                    } else {
                        todo.join(" ")
                    }
                    .into(),
                );
                render(&f.pattern, &data).ok()
            }
            _ => None,
        };
        if let Some(t) = text {
            return format!("{}{}", k.join, t);
        }
    }
    String::new()
}

/// The next line a planner believing in `belief` writes for `kind`.
pub fn next_text(
    task: &CompiledTask,
    kind: usize,
    suffixes: &[(Vec<usize>, bool)],
    model: &dyn Environment,
    belief: &World,
    goal: &Expr,
    start: &World,
) -> String {
    if task.format.format.kinds[kind].name != ACTION_KIND {
        return other_text(task, kind, belief, goal, start, model);
    }
    let next = plan(model, belief, goal).and_then(|(p, _)| p.into_iter().next());
    let action = match next {
        Some(a) => a,
        None => Action::new(terminal_skill(task).unwrap_or("done"), &[]),
    };
    action_text(task, kind, suffixes, &action).unwrap_or_default()
}
