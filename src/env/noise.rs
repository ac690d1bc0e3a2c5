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
/// gripper, or the action's object moved to another surface (one of
/// [`disturb_options`], drawn uniformly). What happened, if anything did.
pub(super) fn disturb(
    world: &mut World,
    kind: DisturbanceKind,
    a: &Action,
    rng: &mut ChaCha8Rng,
) -> Option<String> {
    let mut options = disturb_options(world, kind, a);
    let (next, says) = match kind {
        DisturbanceKind::DropHeld => options.pop()?,
        DisturbanceKind::MoveObject | DisturbanceKind::KnockObject => options.choose(rng)?.clone(),
    };
    *world = next;
    Some(says)
}

/// Every world a built-in disturbance after `a` can leave, each as likely
/// as the others, with what happened; none when it cannot strike (nothing
/// held, no object to move, nowhere to move it).
pub(super) fn disturb_options(
    world: &World,
    kind: DisturbanceKind,
    a: &Action,
) -> Vec<(World, String)> {
    match kind {
        DisturbanceKind::DropHeld => {
            let mut w = world.clone();
            let Some(h) = w.held.take() else {
                return vec![];
            };
            let here = w.robot.clone().unwrap_or_default();
            if let Some(x) = w.object_mut(&h) {
                x.support = Support::Location(here);
            }
            vec![(w, format!("the {h} was knocked out of the gripper"))]
        }
        DisturbanceKind::MoveObject | DisturbanceKind::KnockObject => {
            let target = world.resolve_object(a.arg("object")).map(str::to_string);
            let Some(o) = target.filter(|o| world.held.as_deref() != Some(o.as_str())) else {
                return vec![];
            };
            let here = world.base_location(&o);
            world
                .vocab
                .locations
                .iter()
                .filter(|(n, l)| Some(*n) != here.as_ref() && l.tags.iter().any(|t| t == "surface"))
                .map(|(to, _)| {
                    let mut w = world.clone();
                    if let Some(x) = w.object_mut(&o) {
                        x.support = Support::Location(to.clone());
                    }
                    (w, format!("the {o} was moved to the {to}"))
                })
                .collect()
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

/// What the object detector reports on `world` when it is exact (no
/// `objects:` detector, or one in `exact` mode): the same as
/// [`scene_feedback`], without drawing; `None` for a noisy one.
pub(super) fn exact_scene(spec: &EnvSpec, world: &World) -> Option<Map<String, Json>> {
    if matches!(&spec.perception.objects, Some(d) if d.mode == DetectorMode::Noisy) {
        return None;
    }
    let mut data = Map::new();
    data.insert("seen".into(), world.at_robot().into());
    Some(data)
}
