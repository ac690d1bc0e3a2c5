//! The lines built-in planners write: the next action of a plan found by
//! search, the sub-goal list of the planned end state, and the thought of
//! what is still to do, each rendered in the task's format.

use super::GiveUp;
use super::search::{PlanCache, holds};
use crate::compile::CompiledTask;
use crate::env::world::{Support, World};
use crate::env::{Action, Environment};
use crate::lang::expr::Expr;
use crate::lang::pattern::SlotType;
use crate::prompt::pattern::{Data, render};

/// Sub-goal sentences for the supports that changed between two worlds
/// (with `negated`, each saying it does not hold yet).
pub fn goal_sentences(
    task: &CompiledTask,
    start: &World,
    end: &World,
    negated: bool,
) -> Vec<String> {
    let fmt = &task.format.format;
    end.objects
        .iter()
        .filter(|o| start.object(&o.info.name).map(|s| &s.support) != Some(&o.support))
        .filter_map(|o| {
            let a = o.info.name.as_str();
            match &o.support {
                Support::Object(b) => fmt.relation_sentence("on", (a, b), true, negated),
                Support::Inside(b) => fmt.relation_sentence("in", (a, b), true, negated),
                Support::Location(l) => fmt.relation_sentence("on", (a, l), false, negated),
                _ => None,
            }
        })
        .collect()
}

/// The plan the cache follows from `belief` (searched for only when the
/// cache has none from there) and the world it ends in.
fn planned(
    model: &dyn Environment,
    belief: &World,
    goal: &Expr,
    cache: &mut PlanCache,
) -> Result<(Vec<Action>, World), GiveUp> {
    cache.next(model, belief, goal)?;
    let actions = cache.rest();
    let mut end = belief.clone();
    for a in &actions {
        match model.model(&end, a) {
            Ok(next) => end = next,
            Err(_) => break,
        }
    }
    Ok((actions, end))
}

/// Text for a non-action planned kind (a goal list or a thought), given the
/// world the planner believes in, the goal and the plan the cache follows
/// (the one the next action line will come from; a give-up when no plan
/// reaches the goal). A thought names the sub-goals the plan still has to
/// make true; when the format has no sentence for them (a location without
/// a relation pattern, a declared fact), it names the plan's next actions.
pub fn other_text(
    req: &super::PlanRequest,
    belief: &World,
    start: &World,
    cache: &mut PlanCache,
) -> Result<String, GiveUp> {
    let (task, kind, model, goal) = (req.task, req.kind, req.env, req.goal);
    let fmt = &task.format.format;
    let k = &fmt.kinds[kind];
    let (actions, end) = planned(model, belief, goal, cache)?;
    let planned = Some(end);
    for f in &k.forms {
        let slots: Vec<_> = f.pattern.slots().collect();
        let text = match slots.as_slice() {
            // A list slot: the goal as sub-goal sentences.
            [s] if matches!(s.ty, SlotType::List { .. }) => {
                let end = planned.clone().unwrap_or_else(|| belief.clone());
                let mut data = Data::new();
                data.insert(
                    s.name.clone(),
                    goal_sentences(task, start, &end, false).into(),
                );
                render(&f.pattern, &data).ok()
            }
            // A constant form (`None.`): when the goal holds.
            [] if holds(goal, belief)? => render(&f.pattern, &Data::new()).ok(),
            [] => None,
            // Free text: what is still to do.
            [s] if !holds(goal, belief)? => {
                let end = planned.clone().unwrap_or_else(|| belief.clone());
                let mut todo = goal_sentences(task, belief, &end, true);
                if todo.is_empty()
                    && let Some(act) = fmt.roles.action
                {
                    todo = actions
                        .iter()
                        .filter_map(|a| task.action_text(act, &[], a))
                        .map(|t| t.trim().to_string())
                        .filter(|t| !t.is_empty())
                        .collect();
                }
                let mut data = Data::new();
                data.insert(
                    s.name.clone(),
                    if todo.is_empty() {
                        fmt.text.pending.clone()
                    } else {
                        todo.join(&fmt.text.join)
                    }
                    .into(),
                );
                render(&f.pattern, &data).ok()
            }
            _ => None,
        };
        if let Some(t) = text {
            return Ok(format!("{}{}", k.join, t));
        }
    }
    Ok(String::new())
}

/// The next line a planner believing in `belief` writes for the kind
/// `req` asks for (`start`: the world it believed in at the start): the
/// done form once the goal holds in the belief, a give-up when no plan
/// reaches it.
pub fn next_text(
    req: &super::PlanRequest,
    belief: &World,
    start: &World,
    cache: &mut PlanCache,
) -> Result<String, GiveUp> {
    let (task, kind, model, goal) = (req.task, req.kind, req.env, req.goal);
    if task.format.format.roles.action != Some(kind) {
        return other_text(req, belief, start, cache);
    }
    let action = match cache.next(model, belief, goal)? {
        Some(a) => a,
        None => Action::new(
            task.terminal_skill()
                .unwrap_or(crate::env::TERMINAL_SKILLS[0]),
            &[],
        ),
    };
    Ok(task
        .action_text(kind, req.suffixes, &action)
        .unwrap_or_default())
}
