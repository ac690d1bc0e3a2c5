//! The kitchen backend: symbolic mobile manipulation. The robot moves
//! between named locations, finds, picks up, carries and puts down objects,
//! opens and closes drawers. Skills fail at the env's per-skill rates;
//! adversarial disturbances knock objects out of the gripper or move them
//! away; the success detector and the object detector are noisy.

use super::world::{Support, World};
use super::{
    ActResult, Action, EnvError, Environment, ObserveContext, Vocab, resolve_name, stream_rng,
};
use crate::spec::types::{DetectorMode, DisturbanceKind, EnvSpec};
use rand::Rng;
use rand::seq::IndexedRandom;
use rand_chacha::ChaCha8Rng;
use serde_json::{Map, Value as Json};
use std::sync::Arc;

/// Where the robot starts: the first location tagged `person` (the user).
const START_TAG: &str = "person";

/// The kitchen environment of one episode.
pub struct KitchenEnv {
    world: World,
    spec: Arc<EnvSpec>,
    rng: ChaCha8Rng,
    perception_rng: ChaCha8Rng,
}

impl KitchenEnv {
    /// Sets up the scene; objects without a start location go to the first surface.
    pub fn new(
        spec: &Arc<EnvSpec>,
        vocab: Arc<Vocab>,
        scene: &super::scene::Scene,
        seed: u64,
    ) -> KitchenEnv {
        let mut world = scene.world(vocab.clone());
        let surface = vocab
            .locations
            .iter()
            .find(|(_, l)| l.tags.iter().any(|t| t == "surface"))
            .or_else(|| vocab.locations.first())
            .map(|(n, _)| n.clone());
        for o in &mut world.objects {
            if o.support == Support::Table
                && let Some(s) = &surface
            {
                o.support = Support::Location(s.clone());
            }
        }
        world.robot = vocab
            .locations
            .iter()
            .find(|(_, l)| l.tags.iter().any(|t| t == START_TAG))
            .or_else(|| vocab.locations.first())
            .map(|(n, _)| n.clone());
        KitchenEnv {
            world,
            spec: spec.clone(),
            rng: stream_rng(seed, 1),
            perception_rng: stream_rng(seed, 2),
        }
    }

    fn failure_rate(&self, skill: &str) -> f64 {
        let r = &self.spec.policy.failure_rate;
        r.get(skill)
            .or_else(|| r.get("all"))
            .copied()
            .unwrap_or(0.0)
    }
}

/// The drawer a name refers to, and the location it is at.
fn drawer<'a>(w: &'a World, name: &str) -> Option<(&'a str, &'a str)> {
    let all: Vec<(&str, &str)> = w
        .vocab
        .locations
        .iter()
        .flat_map(|(l, spec)| spec.drawers.iter().map(move |d| (d.as_str(), l.as_str())))
        .collect();
    let d = resolve_name(name, all.iter().map(|(d, _)| *d))?;
    all.into_iter().find(|(x, _)| *x == d)
}

fn object<'a>(w: &'a World, name: &str) -> Option<&'a str> {
    resolve_name(name, w.objects.iter().map(|o| o.info.name.as_str()))
}

fn location<'a>(w: &'a World, name: &str) -> Option<&'a str> {
    resolve_name(name, w.vocab.locations.keys().map(String::as_str))
}

fn in_closed_drawer(w: &World, o: &str) -> bool {
    matches!(w.object(o).map(|x| &x.support), Some(Support::Inside(d)) if !w.open.iter().any(|x| x == d))
}

/// The noise-free effect of an action, or why it cannot happen.
pub fn apply(w: &World, a: &Action) -> Result<World, EnvError> {
    let mut n = w.clone();
    let here = w.robot.clone().unwrap_or_default();
    match a.skill.as_str() {
        "find" => {
            let Some(o) = object(w, a.arg("object")) else {
                return Err(EnvError::Inapplicable(format!(
                    "there is no {} here",
                    a.arg("object")
                )));
            };
            if w.held.as_deref() == Some(o) {
                return Ok(n);
            }
            if in_closed_drawer(w, o) {
                return Err(EnvError::Inapplicable(format!(
                    "the {o} is in a closed drawer"
                )));
            }
            n.robot = w.base_location(o);
        }
        "pick_up" => {
            let Some(o) = object(w, a.arg("object")) else {
                return Err(EnvError::Inapplicable(format!(
                    "there is no {} here",
                    a.arg("object")
                )));
            };
            match &w.held {
                Some(h) if h == o => return Ok(n),
                Some(h) => {
                    return Err(EnvError::Inapplicable(format!(
                        "the gripper already holds the {h}"
                    )));
                }
                None => {}
            }
            if in_closed_drawer(w, o) || w.base_location(o).as_deref() != Some(here.as_str()) {
                return Err(EnvError::Inapplicable(format!(
                    "the {o} is not within reach"
                )));
            }
            n.held = Some(o.to_string());
            if let Some(x) = n.object_mut(o) {
                x.support = Support::Held;
            }
        }
        "go_to" => {
            let Some(l) = location(w, a.arg("location")) else {
                return Err(EnvError::Inapplicable(format!(
                    "there is no place called {}",
                    a.arg("location")
                )));
            };
            n.robot = Some(l.to_string());
        }
        "put_down" => {
            let Some(h) = w.held.clone() else {
                return Err(EnvError::Inapplicable("the gripper is empty".into()));
            };
            if object(w, a.arg("object")) != Some(h.as_str()) {
                return Err(EnvError::Inapplicable(format!(
                    "the gripper holds the {h}, not the {}",
                    a.arg("object")
                )));
            }
            let open_here = w
                .vocab
                .locations
                .get(&here)
                .and_then(|l| l.drawers.iter().find(|d| w.open.contains(d)))
                .cloned();
            n.held = None;
            if let Some(x) = n.object_mut(&h) {
                x.support = match open_here {
                    Some(d) => Support::Inside(d),
                    None => Support::Location(here),
                };
            }
        }
        "bring" => {
            if w.held.is_none() {
                return Err(EnvError::Inapplicable("the gripper is empty".into()));
            }
            n.robot = w
                .vocab
                .locations
                .iter()
                .find(|(_, l)| l.tags.iter().any(|t| t == START_TAG))
                .map(|(l, _)| l.clone());
        }
        "open" | "close" => {
            let Some((d, at)) = drawer(w, a.arg("drawer")) else {
                return Err(EnvError::Inapplicable(format!(
                    "there is no {}",
                    a.arg("drawer")
                )));
            };
            if at != here {
                return Err(EnvError::Inapplicable(format!(
                    "the {d} is not within reach"
                )));
            }
            if w.held.is_some() {
                return Err(EnvError::Inapplicable("the gripper is full".into()));
            }
            let d = d.to_string();
            n.open.retain(|x| *x != d);
            if a.skill == "open" {
                n.open.push(d);
            }
        }
        "done" | "stop" => {}
        other => return Err(EnvError::UnknownSkill(other.to_string())),
    }
    Ok(n)
}

impl Environment for KitchenEnv {
    fn world(&self) -> &World {
        &self.world
    }

    fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    fn execute(&mut self, a: &Action) -> Result<ActResult, EnvError> {
        let next = match apply(&self.world, a) {
            Ok(n) => n,
            Err(why) => {
                return Ok(ActResult {
                    ok: false,
                    detail: Some(why.to_string()),
                    disturbance: None,
                    facts: Default::default(),
                });
            }
        };
        if self.rng.random::<f64>() < self.failure_rate(&a.skill) {
            return Ok(ActResult {
                ok: false,
                detail: Some(format!("the {} skill failed", a.skill)),
                disturbance: None,
                facts: Default::default(),
            });
        }
        self.world = next;
        let mut result = ActResult {
            ok: true,
            detail: None,
            disturbance: None,
            facts: Default::default(),
        };
        for d in self.spec.policy.disturbances.clone() {
            if !(d.after.is_empty() || d.after.contains(&a.skill))
                || self.rng.random::<f64>() >= d.rate
            {
                continue;
            }
            if let Some(kind) = d.event
                && let Some(what) = disturb(&mut self.world, kind, a, &mut self.rng)
            {
                result.ok = false;
                result.disturbance = Some(what);
            }
        }
        Ok(result)
    }

    fn observe(
        &mut self,
        channel: &str,
        ctx: &ObserveContext,
    ) -> Result<Map<String, Json>, EnvError> {
        match channel {
            "success" => Ok(success_feedback(&self.spec, ctx, &mut self.perception_rng)),
            "scene" => Ok(scene_feedback(
                &self.spec,
                &self.world,
                &mut self.perception_rng,
            )),
            other => Err(EnvError::UnknownChannel(other.to_string())),
        }
    }

    fn successors(&self, w: &World) -> Vec<(Action, World)> {
        let mut actions: Vec<Action> = vec![];
        for o in &w.objects {
            actions.push(Action::new("find", &[("object", &o.info.name)]));
            actions.push(Action::new("pick_up", &[("object", &o.info.name)]));
        }
        for l in w.vocab.locations.keys() {
            actions.push(Action::new("go_to", &[("location", l)]));
        }
        if let Some(h) = &w.held {
            actions.push(Action::new("put_down", &[("object", h)]));
            actions.push(Action::new("bring", &[]));
        }
        for d in &w.vocab.drawers {
            actions.push(Action::new("open", &[("drawer", d)]));
            actions.push(Action::new("close", &[("drawer", d)]));
        }
        actions
            .into_iter()
            .filter(|a| self.spec.skills.contains_key(&a.skill))
            .filter_map(|a| apply(w, &a).ok().map(|n| (a, n)))
            .collect()
    }

    fn model(&self, w: &World, a: &Action) -> Result<World, EnvError> {
        apply(w, a)
    }

    fn affordance(&self, a: &Action) -> f64 {
        match a.skill.as_str() {
            "done" | "stop" => 0.2,
            _ => {
                let objects_known = a
                    .args
                    .iter()
                    .filter(|(k, _)| k.as_str() == "object")
                    .all(|(_, v)| object(&self.world, v).is_some());
                if objects_known { 1.0 } else { 0.0 }
            }
        }
    }
}

/// A built-in disturbance after `a`: the held object knocked out of the
/// gripper, or the action's object moved to another surface. What
/// happened, if anything did.
pub(super) fn disturb(
    world: &mut World,
    kind: DisturbanceKind,
    a: &Action,
    rng: &mut ChaCha8Rng,
) -> Option<String> {
    match kind {
        DisturbanceKind::DropHeld => {
            let h = world.held.take()?;
            let here = world.robot.clone().unwrap_or_default();
            if let Some(x) = world.object_mut(&h) {
                x.support = Support::Location(here);
            }
            Some(format!("the {h} was knocked out of the gripper"))
        }
        DisturbanceKind::MoveObject | DisturbanceKind::KnockObject => {
            let target = object(world, a.arg("object")).map(str::to_string);
            let o = target.filter(|o| world.held.as_deref() != Some(o.as_str()))?;
            let here = world.base_location(&o);
            let elsewhere: Vec<String> = world
                .vocab
                .locations
                .iter()
                .filter(|(n, l)| Some(*n) != here.as_ref() && l.tags.iter().any(|t| t == "surface"))
                .map(|(n, _)| n.clone())
                .collect();
            let to = elsewhere.choose(rng).cloned()?;
            if let Some(x) = world.object_mut(&o) {
                x.support = Support::Location(to.clone());
            }
            Some(format!("the {o} was moved to the {to}"))
        }
    }
}

/// The success detector's report of the last act: the truth, flipped at
/// the detector's false-positive and false-negative rates.
pub(super) fn success_feedback(
    spec: &EnvSpec,
    ctx: &ObserveContext,
    rng: &mut ChaCha8Rng,
) -> Map<String, Json> {
    let truth = ctx.last.as_ref().is_some_and(|r| r.ok);
    let (fp, fneg) = spec
        .perception
        .success
        .as_ref()
        .map(|s| (s.false_positive, s.false_negative))
        .unwrap_or((0.0, 0.0));
    let flip = rng.random::<f64>() < if truth { fneg } else { fp };
    let mut data = Map::new();
    data.insert("ok".into(), Json::Bool(truth != flip));
    data
}

/// The objects the robot sees where it is (`seen`): exact, or with the
/// object detector's recall and precision.
pub(super) fn scene_feedback(
    spec: &EnvSpec,
    world: &World,
    rng: &mut ChaCha8Rng,
) -> Map<String, Json> {
    let present = world.at_robot();
    let mut seen: Vec<String> = vec![];
    match &spec.perception.objects {
        Some(d) if d.mode == DetectorMode::Noisy => {
            let recall = d.recall.unwrap_or(1.0);
            let precision = d.precision.unwrap_or(1.0).max(1e-6);
            for o in &present {
                if rng.random::<f64>() < recall {
                    seen.push(o.clone());
                }
            }
            // Expected false positives per true one: (1 - p) / p.
            let fp_rate = ((1.0 - precision) / precision).min(1.0);
            let absent: Vec<String> = world
                .vocab
                .objects
                .keys()
                .filter(|o| !present.contains(o))
                .cloned()
                .collect();
            for _ in 0..seen.len().max(1) {
                if rng.random::<f64>() < fp_rate
                    && let Some(h) = absent.choose(rng)
                    && !seen.contains(h)
                {
                    seen.push(h.clone());
                }
            }
        }
        _ => seen = present,
    }
    let mut data = Map::new();
    data.insert("seen".into(), seen.into());
    data
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::scene::{Fact, Scene};

    fn env() -> KitchenEnv {
        let mut loader = crate::spec::Loader::new();
        let loaded = loader
            .load_env_with(std::path::Path::new("specs/envs/kitchen.yaml"), None, None)
            .unwrap();
        let mut spec = loaded.spec;
        let vocab = Arc::new(Vocab::new(&spec));
        let scene = Scene {
            objects: vec!["coke".into(), "sponge".into()],
            facts: vec![
                Fact::At("coke".into(), "table".into()),
                Fact::At("sponge".into(), "far counter".into()),
            ],
            names: Default::default(),
            attempts: 1,
        };
        spec.policy.failure_rate.clear();
        spec.policy.disturbances.clear();
        KitchenEnv::new(&Arc::new(spec), vocab, &scene, 0)
    }

    #[test]
    fn skills_have_preconditions() {
        let mut k = env();
        assert_eq!(k.world.robot.as_deref(), Some("user"));
        let r = k
            .execute(&Action::new("pick_up", &[("object", "coke")]))
            .unwrap();
        assert!(!r.ok, "picked up out of reach");
        assert!(
            k.execute(&Action::new("find", &[("object", "coke")]))
                .unwrap()
                .ok
        );
        assert_eq!(k.world.robot.as_deref(), Some("table"));
        assert!(
            k.execute(&Action::new("pick_up", &[("object", "the coke")]))
                .unwrap()
                .ok
        );
        assert_eq!(k.world.held.as_deref(), Some("coke"));
        assert!(
            k.execute(&Action::new("go_to", &[("location", "near counter")]))
                .unwrap()
                .ok
        );
        assert!(
            !k.execute(&Action::new("open", &[("drawer", "top drawer")]))
                .unwrap()
                .ok,
            "opened with a full gripper"
        );
        assert!(
            k.execute(&Action::new("put_down", &[("object", "coke")]))
                .unwrap()
                .ok
        );
        assert!(
            k.execute(&Action::new("open", &[("drawer", "top drawer")]))
                .unwrap()
                .ok
        );
        assert!(
            k.execute(&Action::new("pick_up", &[("object", "coke")]))
                .unwrap()
                .ok
        );
        assert!(
            k.execute(&Action::new("put_down", &[("object", "coke")]))
                .unwrap()
                .ok
        );
        assert!(
            k.world.on("coke", "top drawer"),
            "put down at an open drawer goes in it"
        );
    }

    #[test]
    fn ambiguous_names_do_not_resolve() {
        let k = env();
        assert_eq!(location(&k.world, "counter"), None);
        assert_eq!(location(&k.world, "trash"), Some("trash can"));
    }
}
