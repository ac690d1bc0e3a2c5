//! What a symbolic env's built-in policy and perception add to its world:
//! the built-in disturbances (the held object knocked out of the gripper,
//! an object moved away), the success detector with its false-positive and
//! false-negative rates, and the object detector (exact, or with recall
//! and precision) reporting what is where the robot is.

use super::world::{Support, World};
use super::{Action, ObserveContext};
use crate::spec::types::{DetectorMode, DisturbanceKind, EnvSpec};
use rand::Rng;
use rand::seq::IndexedRandom;
use rand_chacha::ChaCha8Rng;
use serde_json::{Map, Value as Json};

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
            let target = world.resolve_object(a.arg("object")).map(str::to_string);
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
