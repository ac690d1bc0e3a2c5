//! A planner that knows only what an LLM in the loop would know: the scene
//! at the start (the prompt's opening lines), the instruction's meaning (the
//! task's goal), and every feedback line the prompt shows since. It plans on
//! a *belief* of the world with the env's noise-free model and follows the
//! paper's protocol: with success feedback it re-tries failed actions, with
//! scene feedback it redoes what the scene says is undone, and without
//! feedback it assumes every action worked. It stops when it believes the
//! goal holds.
//!
//! Its first belief is the true world less the objects the prompt's opening
//! scene line does not name (a block hidden under another is unknown until
//! a scene line shows it; it then rests where the block moved off it was
//! thought to rest). After the first call it never reads the true world: the
//! belief changes only through the actions it chose and the feedback it was
//! shown.
//!
//! When the prompt shows a channel the env declares (an expression over the
//! state), the belief is a weighted set of worlds (`TextFeedback::track`):
//! each action takes every world to the outcomes the env enumerates for it
//! (`Environment::outcomes`), and each line drops the worlds whose reading of
//! its channel (`Environment::reading`) the format renders differently. It
//! plans on the likeliest world where the goal does not hold yet. Process
//! envs have no model to plan on: it refuses them with [`NO_MODEL`].

use super::lines::next_text;
use super::search::{PlanCache, holds};
use super::{Completion, PlanRequest, Planner, PlannerError};
use crate::env::world::{Placed, Support, World};
use crate::env::{Action, SubGoal};
use crate::graph::Op;
use crate::lang::evaluator::Value;
use crate::prompt::pattern::{Data, render};
use crate::record::ACT;
use crate::record::Event;
use crate::spec::types::{Backend, SearchSpec};
use indexmap::IndexMap;

/// Why `text_feedback` does not play a process env.
pub const NO_MODEL: &str = "text_feedback plans on the env's model, and a process env has none \
(its state is the program's, and its valid actions do not say what they do), so there is no \
prompt-only baseline for it: use the env's expert (`--planner specs/planners/oracle.yaml`) or \
an LLM planner";

/// Most worlds the belief keeps (the likeliest, when more are consistent).
pub const MAX_WORLDS: usize = 64;

/// The least probability a world of the belief keeps (of all it keeps).
pub const MIN_WEIGHT: f64 = 1e-4;

/// The text-feedback planner.
#[derive(Default)]
pub struct TextFeedback {
    cache: PlanCache,
    belief: Option<World>,
    start: Option<World>,
    seen: usize,
    /// With a declared channel in the prompt: every world the lines read so
    /// far are consistent with, and how likely it is, likeliest first (the
    /// belief is the first).
    worlds: Option<Vec<(World, f64)>>,
    /// Objects of the scene the prompt has not shown yet (hidden under
    /// others when it opened), with the task's names as the goal meant them.
    unseen: Vec<Placed>,
    names: IndexMap<String, Value>,
}

/// The objects a scene line names (the tabletop's `objects` line: visible
/// and occluded), if it is one.
fn shown(e: &Event) -> Option<Vec<String>> {
    let visible = e.data.get("visible")?;
    let mut seen = names(Some(visible));
    seen.extend(names(e.data.get("occluded")));
    Some(seen)
}

/// The objects the prompt's opening scene line names, if it opens with one.
fn opening_objects(events: &[Event]) -> Option<Vec<String>> {
    events
        .iter()
        .take_while(|e| e.kind != ACT)
        .filter(|e| is_visible(e))
        .find_map(shown)
}

/// The world without the objects the planner has not seen: what rested on
/// one rests where it did; the task's lists name only the objects seen.
fn forget(world: &mut World, unseen: &[Placed]) {
    for gone in unseen {
        let name = &gone.info.name;
        world.objects.retain(|o| &o.info.name != name);
        for o in &mut world.objects {
            if matches!(&o.support, Support::Object(b) | Support::Inside(b) if b == name) {
                o.support = gone.support.clone();
            }
        }
    }
    let hidden = |v: &Value| matches!(v, Value::Obj(n) if unseen.iter().any(|u| &u.info.name == n));
    for v in world.names.values_mut() {
        if let Value::List(items) = v {
            items.retain(|x| !hidden(x));
        }
    }
}

/// The objects an action names (its arguments that are objects of the belief).
fn touched(belief: &World, action: &Action) -> Vec<String> {
    action
        .args
        .values()
        .filter_map(|v| belief.resolve_object(v))
        .map(str::to_string)
        .collect()
}

/// Whether the robot would see an object where it is: at its location, not
/// held, not shut inside a closed container.
fn in_view(w: &World, name: &str) -> bool {
    let Some(here) = w.robot.as_deref() else {
        return false;
    };
    let shut_away = matches!(
        w.object(name).map(|o| &o.support),
        Some(Support::Inside(c)) if !w.open.iter().any(|d| d.eq_ignore_ascii_case(c))
    );
    w.held.as_deref() != Some(name) && !shut_away && w.base_location(name).as_deref() == Some(here)
}

/// Whether the model moves an object (to another support, or into the hand).
fn moves(before: &World, after: &World, name: &str) -> bool {
    let held = |w: &World| w.held.as_deref() == Some(name);
    let support = |w: &World| w.object(name).map(|o| o.support.clone());
    held(before) != held(after) || support(before) != support(after)
}

/// The objects the model's outcome covers that were not covered before:
/// something comes to rest on them and they are not containers (what is in
/// a bowl or on a plate is seen, and so is the bowl).
fn covered(before: &World, after: &World) -> Vec<String> {
    let under = |w: &World| -> Vec<String> {
        w.objects
            .iter()
            .filter_map(|o| match &o.support {
                Support::Object(b) if !w.is_container(b) => Some(b.clone()),
                _ => None,
            })
            .collect()
    };
    let was = under(before);
    under(after)
        .into_iter()
        .filter(|b| !was.contains(b))
        .collect()
}

fn is_visible(e: &Event) -> bool {
    !e.silent && e.kind != ACT
}

fn names(v: Option<&serde_json::Value>) -> Vec<String> {
    v.and_then(|x| x.as_array())
        .map(|a| {
            a.iter()
                .filter_map(|s| s.as_str())
                .map(|s| s.to_lowercase())
                .collect()
        })
        .unwrap_or_default()
}

impl TextFeedback {
    /// A planner whose searches follow the planner file's `search:`.
    pub fn new(search: &SearchSpec) -> TextFeedback {
        TextFeedback {
            cache: PlanCache::new(search),
            ..TextFeedback::default()
        }
    }

    /// The visible events since the last call (the planner has now seen them).
    fn unseen<'r>(&mut self, req: &PlanRequest<'r>) -> Vec<&'r Event> {
        let new = req.events[self.seen.min(req.events.len())..]
            .iter()
            .filter(|e| is_visible(e))
            .collect();
        self.seen = req.events.len();
        new
    }

    /// Updates the belief with the events the planner has not seen yet.
    fn update(&mut self, req: &PlanRequest) {
        let Some(mut belief) = self.belief.take() else {
            return;
        };
        let new = self.unseen(req);
        let fmt = &req.task.format.format;
        // The planner's own sub-goal list, if it wrote one.
        let goals: Vec<SubGoal> = fmt
            .subgoals(req.events)
            .into_iter()
            .map(|g| SubGoal {
                a: g.a.to_lowercase(),
                b: g.b.to_lowercase(),
                ..g
            })
            .collect();
        let mut i = 0;
        while i < new.len() {
            let ev = new[i];
            i += 1;
            if !fmt.is(fmt.roles.action, &ev.kind) {
                continue;
            }
            let feedback: Vec<&Event> = new[i..]
                .iter()
                .take_while(|e| !fmt.is(fmt.roles.action, &e.kind))
                .copied()
                .collect();
            let Some(action) = req.task.action_of(ev) else {
                continue;
            };
            let Ok(after) = req.env.model(&belief, &action) else {
                continue;
            };
            let touched = touched(&belief, &action);
            let mut ok = true;
            let mut scene_says: Option<bool> = None;
            let told_success = feedback.iter().any(|f| f.kind == "success");
            for f in &feedback {
                match f.kind.as_str() {
                    "success" => ok &= f.data.get("ok").and_then(|v| v.as_bool()).unwrap_or(true),
                    "scene" if f.data.contains_key("seen") => {
                        // What is at the robot's location settles each
                        // object the action was to bring into view or
                        // take out of it (found, picked up, put down).
                        let seen = names(f.data.get("seen"));
                        for o in &touched {
                            let (was, will) = (in_view(&belief, o), in_view(&after, o));
                            if was != will {
                                let agrees = seen.contains(&o.to_lowercase()) == will;
                                scene_says = Some(scene_says.unwrap_or(true) && agrees);
                            }
                        }
                    }
                    // Visible objects: what the action should have covered must
                    // not be seen (unless a success line said how it went: a
                    // block set down off-centre leaves the one below in view).
                    "objects" if f.data.contains_key("visible") && !told_success => {
                        let visible = names(f.data.get("visible"));
                        if covered(&belief, &after)
                            .iter()
                            .any(|c| visible.contains(&c.to_lowercase()))
                        {
                            scene_says = Some(false);
                        }
                    }
                    "scene" if f.data.contains_key("done") => {
                        let done = names(f.data.get("done"));
                        for g in &goals {
                            let (rel, a, b) = (&g.relation, &g.a, &g.b);
                            let reported = done.contains(&g.sentence.to_lowercase());
                            if after.relation_holds(rel, a, b)
                                && !belief.relation_holds(rel, a, b)
                                && !reported
                            {
                                ok = false;
                            }
                            // A sub-goal that was done and is no longer: its object was moved.
                            if !reported
                                && belief.relation_holds(rel, a, b)
                                && let Some(o) = belief.object_mut(a)
                            {
                                o.support = Support::Table;
                            }
                        }
                    }
                    _ => {}
                }
            }
            if let Some(s) = scene_says {
                ok = s;
            }
            // Where the object the action moves was thought to rest.
            let moved_from = touched
                .iter()
                .filter(|o| moves(&belief, &after, o))
                .find_map(|o| belief.object(o))
                .map(|o| o.support.clone());
            if ok && let Ok(after) = req.env.model(&belief, &action) {
                belief = after;
            }
            // An object the scene line shows for the first time was under
            // what was just moved: it rests where that was thought to rest.
            if let Some(seen) = feedback.iter().find_map(|f| shown(f)) {
                self.reveal(&mut belief, &seen, moved_from.unwrap_or(Support::Table));
            }
            // Scene feedback says what is at the robot's location now.
            if let Some(seen) = feedback
                .iter()
                .rev()
                .find(|f| f.kind == "scene" && f.data.contains_key("seen"))
            {
                relocate(&mut belief, &names(seen.data.get("seen")));
            }
        }
        self.belief = Some(belief);
    }
}

impl TextFeedback {
    /// Adds the unseen objects now `shown` to the belief, resting on `on`.
    fn reveal(&mut self, belief: &mut World, shown: &[String], on: Support) {
        let (now, still): (Vec<Placed>, Vec<Placed>) = std::mem::take(&mut self.unseen)
            .into_iter()
            .partition(|u| shown.contains(&u.info.name.to_lowercase()));
        self.unseen = still;
        if now.is_empty() {
            return;
        }
        for mut o in now {
            o.support = on.clone();
            belief.objects.push(o);
        }
        belief.names = self.names.clone();
        forget(belief, &self.unseen);
    }
}

/// Where the belief puts an object that is not where it was thought to be:
/// no known location, but `find` will get the robot to it.
pub const UNKNOWN_PLACE: &str = "(somewhere)";

/// Objects believed here but not seen are somewhere else. (Seen objects are
/// not moved here: after a failed move the robot may not be where the belief
/// has it, and the scene is of where it really is.)
fn relocate(belief: &mut World, seen: &[String]) {
    let names: Vec<String> = belief.objects.iter().map(|o| o.info.name.clone()).collect();
    for name in names {
        let is_seen = seen.contains(&name.to_lowercase());
        // Held, or inside a closed container, it could not be seen anyway.
        let believed_here = in_view(belief, &name);
        let Some(o) = belief.object_mut(&name) else {
            continue;
        };
        if believed_here && !is_seen {
            o.support = Support::Location(UNKNOWN_PLACE.into());
        }
    }
}

impl Planner for TextFeedback {
    fn complete(&mut self, req: &PlanRequest) -> Result<Completion, PlannerError> {
        if req.task.env.spec.backend == Backend::Process {
            return Err(PlannerError::Unsupported(NO_MODEL.into()));
        }
        if self.belief.is_none() {
            let mut belief = req.env.world().clone();
            if let Some(seen) = opening_objects(req.events) {
                self.unseen = belief
                    .objects
                    .iter()
                    .filter(|o| !seen.contains(&o.info.name.to_lowercase()))
                    .cloned()
                    .collect();
                self.names = belief.names.clone();
                forget(&mut belief, &self.unseen);
            }
            self.start = Some(belief.clone());
            if tracks(req) {
                // Lines before the first action filter the start too.
                self.worlds = Some(vec![(belief.clone(), 1.0)]);
                self.belief = Some(belief);
                self.track(req);
            } else {
                self.belief = Some(belief);
                self.seen = req.events.len();
            }
        } else if self.worlds.is_some() {
            self.track(req);
        } else {
            self.update(req);
        }
        let (Some(belief), Some(start)) = (&self.belief, &self.start) else {
            return Err(PlannerError::Unsupported("no belief".into()));
        };
        // Its plan holds while what it believes comes out as planned.
        let text = next_text(req, belief, start, &mut self.cache).map_err(PlannerError::from)?;
        Ok(Completion {
            text,
            attempts: 1,
            calls: 1,
            ..Completion::default()
        })
    }

    fn reset(&mut self) {
        *self = TextFeedback::new(&self.cache.search);
    }
}

/// Whether the planner keeps a set of worlds: the prompt shows a channel the
/// env declares as an expression over the state.
fn tracks(req: &PlanRequest) -> bool {
    let Some(d) = req.env.declared() else {
        return false;
    };
    req.task
        .feedback
        .iter()
        .any(|c| d.model.channels.contains_key(c))
}

/// The channel whose `feedback` node wrote an event.
fn channel_of<'a>(req: &'a PlanRequest, e: &Event) -> Option<&'a str> {
    let id = e.node.as_deref()?;
    req.task
        .graph
        .nodes
        .iter()
        .find(|n| n.id == id)
        .and_then(|n| match &n.op {
            Op::Feedback { channel, .. } => Some(channel.as_str()),
            _ => None,
        })
}

/// Whether some form of the event's kind renders `data` as the line the
/// event shows (the event's own form rendering its own data).
fn shows(req: &PlanRequest, e: &Event, data: &Data) -> bool {
    let fmt = &req.task.format.format;
    let Some(kind) = fmt.kind(&e.kind).map(|k| &fmt.kinds[k]) else {
        return true;
    };
    let own = kind
        .forms
        .iter()
        .find(|f| e.form.as_deref().is_none_or(|n| n == f.name))
        .and_then(|f| render(&f.pattern, &e.data).ok());
    let Some(line) = own else {
        return true;
    };
    kind.forms
        .iter()
        .any(|f| render(&f.pattern, data).ok().as_deref() == Some(line.as_str()))
}

impl TextFeedback {
    /// Advances the set of worlds over the events not seen yet: each action
    /// the planner wrote takes every world to each outcome the env's policy
    /// could give it (it worked, it failed, a disturbance followed), and
    /// each feedback line keeps only the outcomes it is consistent with: a
    /// success line weighs them by the detector's error rates, a line of a
    /// channel that is a function of the state (`Environment::reading`, the
    /// env's own evaluation of it) drops every world whose reading the
    /// format renders differently.
    fn track(&mut self, req: &PlanRequest) {
        let Some(mut worlds) = self.worlds.take() else {
            return;
        };
        let new = self.unseen(req);
        let fmt = &req.task.format.format;
        let (fp, fneg) = req
            .task
            .env
            .spec
            .perception
            .success
            .as_ref()
            .map_or((0.0, 0.0), |s| (s.false_positive, s.false_negative));
        // Each candidate: its world, its weight, whether its act reported
        // success (none before the first action).
        let mut cands: Vec<(World, f64, Option<bool>)> =
            worlds.drain(..).map(|(w, p)| (w, p, None)).collect();
        for ev in new {
            if fmt.is(fmt.roles.action, &ev.kind) {
                let Some(action) = req.task.action_of(ev) else {
                    continue;
                };
                let mut next = vec![];
                for (w, p, _) in cands {
                    match req.env.outcomes(&w, &action) {
                        Some(outcomes) => next
                            .extend(outcomes.into_iter().map(|o| (o.world, p * o.p, Some(o.ok)))),
                        None => match req.env.model(&w, &action) {
                            Ok(n) => next.push((n, p, Some(true))),
                            Err(_) => next.push((w, p, Some(false))),
                        },
                    }
                }
                cands = merge(next);
                continue;
            }
            let Some(channel) = channel_of(req, ev) else {
                continue;
            };
            let before = cands.clone();
            if channel == "success" {
                let said = ev.data.get("ok").and_then(|v| v.as_bool());
                for (_, p, ok) in &mut cands {
                    if let (Some(said), Some(ok)) = (said, *ok) {
                        *p *= match (ok, said) {
                            (true, true) => 1.0 - fneg,
                            (true, false) => fneg,
                            (false, true) => fp,
                            (false, false) => 1.0 - fp,
                        };
                    }
                }
            } else {
                for (w, p, _) in &mut cands {
                    if let Some(Ok(data)) = req.env.reading(w, channel)
                        && !shows(req, ev, &data)
                    {
                        *p = 0.0;
                    }
                }
            }
            cands.retain(|(_, p, _)| *p > 0.0);
            // A line no world explains (the model is not the env's): the
            // belief stays as it was before the line.
            if cands.is_empty() {
                cands = before;
            }
        }
        let mut worlds: Vec<(World, f64)> =
            merge(cands.into_iter().map(|(w, p, _)| (w, p, None)).collect())
                .into_iter()
                .map(|(w, p, _)| (w, p))
                .collect();
        worlds.sort_by(|a, b| b.1.total_cmp(&a.1));
        worlds.truncate(MAX_WORLDS);
        let total: f64 = worlds.iter().map(|(_, p)| p).sum();
        if total > 0.0 {
            for (_, p) in &mut worlds {
                *p /= total;
            }
        }
        // Worlds far less likely than the rest are let go.
        worlds.retain(|(_, p)| *p >= MIN_WEIGHT);
        // The belief: the likeliest world where the goal does not hold yet,
        // if any (so the done form comes only when the goal holds in every
        // world the lines allow), else the likeliest.
        if let Some((w, _)) = worlds
            .iter()
            .find(|(w, _)| !matches!(holds(req.goal, w), Ok(true)))
            .or(worlds.first())
        {
            self.belief = Some(w.clone());
        }
        self.worlds = Some(worlds);
    }
}

/// Candidates that are one world merged (weights added; the first one's
/// report of success kept), in the order they first came.
fn merge(cands: Vec<(World, f64, Option<bool>)>) -> Vec<(World, f64, Option<bool>)> {
    let mut out: Vec<(World, f64, Option<bool>)> = vec![];
    let mut keys: Vec<(u64, Option<bool>)> = vec![];
    for (w, p, ok) in cands {
        let k = (super::search::key(&w), ok);
        match keys.iter().position(|x| *x == k) {
            Some(i) => out[i].1 += p,
            None => {
                keys.push(k);
                out.push((w, p, ok));
            }
        }
    }
    out
}
