//! Planning on the env's noise-free model: breadth-first search from a world
//! state to one where the goal holds, and writing actions, sub-goals and
//! thoughts as the format's text.

use crate::compile::CompiledTask;
use crate::env::world::{Support, World};
use crate::env::{Action, Environment};
use crate::lang::eval;
use crate::lang::expr::Expr;
use crate::lang::pattern::SlotType;
use crate::prompt::format::ACTION_KIND;
use crate::prompt::pattern::{Data, render};
use crate::transcript::record::Event;
use std::collections::{HashSet, VecDeque};

/// Most actions a plan may take.
pub const MAX_DEPTH: usize = 12;
/// Most world states a search may visit.
pub const MAX_STATES: usize = 200_000;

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

/// The shortest action sequence from `start` to a world where `goal` holds,
/// with the world it ends in.
pub fn plan(model: &dyn Environment, start: &World, goal: &Expr) -> Option<(Vec<Action>, World)> {
    if holds(goal, start) {
        return Some((vec![], start.clone()));
    }
    let mut seen: HashSet<String> = HashSet::new();
    seen.insert(key(start));
    let mut queue: VecDeque<(World, Vec<Action>)> = VecDeque::new();
    queue.push_back((start.clone(), vec![]));
    while let Some((w, path)) = queue.pop_front() {
        if path.len() >= MAX_DEPTH {
            continue;
        }
        for (a, n) in model.successors(&w) {
            if !seen.insert(key(&n)) {
                continue;
            }
            let mut p = path.clone();
            p.push(a);
            if holds(goal, &n) {
                return Some((p, n));
            }
            if seen.len() > MAX_STATES {
                return None;
            }
            queue.push_back((n, p));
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
    Some(Action {
        skill: form.skill.clone(),
        args: args
            .keys()
            .map(|a| {
                (
                    a.clone(),
                    ev.data
                        .get(a)
                        .and_then(|v| v.as_str())
                        .unwrap_or("")
                        .to_string(),
                )
            })
            .collect(),
    })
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
