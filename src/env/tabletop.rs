//! The tabletop backend's symbolic model: what rests on or in what, with the
//! pick-and-place skill's preconditions and effects. It is the planning model
//! of the oracle and runs episodes where no physics is needed.

use super::world::{Memory, Support, World, object_fields};
use super::{ActResult, Action, Environment, ObserveContext, Vocab, resolve_name, stream_rng};
use crate::spec::types::{DisturbanceKind, EnvSpec, Shape};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Map, Value as Json};
use std::sync::Arc;

/// The symbolic tabletop of one episode.
pub struct SymbolicTabletop {
    world: World,
    spec: Arc<EnvSpec>,
    rng: ChaCha8Rng,
    perception_rng: ChaCha8Rng,
    memory: Memory,
}

impl SymbolicTabletop {
    /// Sets up the scene.
    pub fn new(
        spec: &Arc<EnvSpec>,
        vocab: Arc<Vocab>,
        scene: &super::scene::Scene,
        seed: u64,
    ) -> SymbolicTabletop {
        SymbolicTabletop {
            world: scene.world(vocab),
            spec: spec.clone(),
            rng: stream_rng(seed, 1),
            perception_rng: stream_rng(seed, 2),
            memory: Memory::default(),
        }
    }
}

/// The shape of an object's kind.
pub fn shape(w: &World, name: &str) -> Option<Shape> {
    let o = w.vocab.objects.get(name)?;
    w.vocab.kinds.get(o.kind.as_ref()?)?.shape
}

/// True for bowls and plates: things go in or on them and they are not picked.
pub fn is_container(w: &World, name: &str) -> bool {
    matches!(shape(w, name), Some(Shape::Bowl | Shape::Plate))
}

fn is_fixed(w: &World, name: &str) -> bool {
    w.vocab
        .objects
        .get(name)
        .and_then(|o| o.kind.as_ref())
        .and_then(|k| w.vocab.kinds.get(k))
        .is_some_and(|k| k.fixed)
}

fn object<'a>(w: &'a World, name: &str) -> Option<&'a str> {
    resolve_name(name, w.objects.iter().map(|o| o.info.name.as_str()))
}

/// The top of the stack resting on `name` (itself if nothing is on it).
fn top_of(w: &World, name: &str) -> String {
    let mut cur = name.to_string();
    for _ in 0..=w.objects.len() {
        if is_container(w, &cur) {
            break;
        }
        let next = w
            .above(&cur)
            .find(|o| matches!(o.support, Support::Object(_)))
            .map(|o| o.info.name.clone());
        match next {
            Some(n) => cur = n,
            None => break,
        }
    }
    cur
}

/// The noise-free effect of pick-and-place, or why it cannot happen.
pub fn apply(w: &World, a: &Action) -> Result<World, String> {
    match a.skill.as_str() {
        "done" | "stop" => Ok(w.clone()),
        "pick_place" => {
            let Some(pick) = object(w, a.arg("pick")) else {
                return Err(format!("there is no {} on the table", a.arg("pick")));
            };
            if is_fixed(w, pick) || is_container(w, pick) {
                return Err(format!("the {pick} cannot be picked up"));
            }
            if let Some(o) = w.above(pick).next() {
                return Err(format!("the {pick} is under the {}", o.info.name));
            }
            let place = a.arg("place");
            let support = if let Some(obj) = object(w, place) {
                if obj == pick {
                    return Err(format!("the {pick} cannot be placed on itself"));
                }
                if is_container(w, obj) {
                    Support::Inside(obj.to_string())
                } else {
                    let top = top_of(w, obj);
                    if top == pick {
                        return Err(format!("the {pick} cannot be placed on itself"));
                    }
                    Support::Object(top)
                }
            } else if let Some(l) =
                resolve_name(place, w.vocab.locations.keys().map(String::as_str))
            {
                Support::Location(l.to_string())
            } else {
                return Err(format!("there is no {place} on the table"));
            };
            let mut n = w.clone();
            if let Some(x) = n.object_mut(pick) {
                x.support = support;
            }
            Ok(n)
        }
        other => Err(format!("the robot has no skill `{other}`")),
    }
}

impl Environment for SymbolicTabletop {
    fn world(&self) -> &World {
        &self.world
    }

    fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    fn execute(&mut self, a: &Action) -> Result<ActResult, String> {
        let next = match apply(&self.world, a) {
            Ok(n) => n,
            Err(why) => {
                return Ok(ActResult {
                    ok: false,
                    detail: Some(why),
                    disturbance: None,
                });
            }
        };
        let rate = self
            .spec
            .policy
            .failure_rate
            .get(&a.skill)
            .or_else(|| self.spec.policy.failure_rate.get("all"))
            .copied()
            .unwrap_or(0.0);
        if self.rng.random::<f64>() < rate {
            return Ok(ActResult {
                ok: false,
                detail: Some(format!("the {} skill failed", a.skill)),
                disturbance: None,
            });
        }
        self.world = next;
        let mut result = ActResult {
            ok: true,
            detail: None,
            disturbance: None,
        };
        for d in self.spec.policy.disturbances.clone() {
            if !(d.after.is_empty() || d.after.contains(&a.skill))
                || self.rng.random::<f64>() >= d.rate
            {
                continue;
            }
            if matches!(
                d.event,
                DisturbanceKind::KnockObject | DisturbanceKind::MoveObject
            ) && let Some(p) = object(&self.world, a.arg("pick")).map(str::to_string)
                && self.world.above(&p).next().is_none()
            {
                if let Some(x) = self.world.object_mut(&p) {
                    x.support = Support::Table;
                }
                result.ok = false;
                result.disturbance = Some(format!("the {p} was knocked off"));
            }
        }
        Ok(result)
    }

    fn observe(
        &mut self,
        channel: &str,
        ctx: &ObserveContext,
    ) -> Result<Map<String, Json>, String> {
        match channel {
            "objects" => {
                let (visible, occluded) = self.memory.observe(self.world.uncovered());
                Ok(object_fields(&self.world, &visible, &occluded))
            }
            "success" => {
                let truth = ctx.last.as_ref().is_some_and(|r| r.ok);
                let (fp, fneg) = self
                    .spec
                    .perception
                    .success
                    .as_ref()
                    .map(|s| (s.false_positive, s.false_negative))
                    .unwrap_or((0.0, 0.0));
                let flip = self.perception_rng.random::<f64>() < if truth { fneg } else { fp };
                let mut data = Map::new();
                data.insert("ok".into(), Json::Bool(truth != flip));
                Ok(data)
            }
            "scene" => {
                let done: Vec<String> = ctx
                    .goals
                    .iter()
                    .filter(|(_, pred, a, b)| match pred.as_str() {
                        "at" => self
                            .world
                            .base_location(a)
                            .is_some_and(|l| l.eq_ignore_ascii_case(b)),
                        _ => self.world.on(a, b),
                    })
                    .map(|(s, ..)| s.clone())
                    .collect();
                let mut data = Map::new();
                data.insert("done".into(), done.into());
                Ok(data)
            }
            other => Err(format!("the tabletop has no feedback channel `{other}`")),
        }
    }

    fn successors(&self, w: &World) -> Vec<(Action, World)> {
        let mut out = vec![];
        let places: Vec<String> = w
            .objects
            .iter()
            .map(|o| o.info.name.clone())
            .chain(w.vocab.locations.keys().cloned())
            .collect();
        for p in &w.objects {
            if is_container(w, &p.info.name)
                || is_fixed(w, &p.info.name)
                || w.above(&p.info.name).next().is_some()
            {
                continue;
            }
            for q in &places {
                // Place only on what the camera sees: a covered object is not a target.
                if !is_container(w, q) && w.above(q).next().is_some() {
                    continue;
                }
                let a = Action::new("pick_place", &[("pick", &p.info.name), ("place", q)]);
                if let Ok(n) = apply(w, &a) {
                    out.push((a, n));
                }
            }
        }
        out
    }

    fn model(&self, w: &World, a: &Action) -> Result<World, String> {
        apply(w, a)
    }

    fn affordance(&self, a: &Action) -> f64 {
        match a.skill.as_str() {
            "done" | "stop" => 0.2,
            _ => {
                let known = |v: &str| {
                    object(&self.world, v).is_some()
                        || resolve_name(v, self.world.vocab.locations.keys().map(String::as_str))
                            .is_some()
                };
                if a.args.values().all(|v| known(v)) {
                    1.0
                } else {
                    0.0
                }
            }
        }
    }
}
