//! The tabletop: pick-and-place on rapier3d physics ([`PhysicsTabletop`]),
//! and the symbolic model of the same skill ([`apply`]) that planners search
//! on. After every action the symbolic world is derived from the poses with
//! the paper's rule, so goals, planners and perception see what physics did.

use super::physics::{MAX_SETTLE_STEPS, Table};
use super::world::{Memory, Support, World, object_fields};
use super::{
    ActResult, Action, EnvError, Environment, ObserveContext, Vocab, resolve_name, stream_rng,
};
use crate::spec::types::{DetectorMode, DisturbanceKind, EnvSpec, Shape};
use nalgebra::{Isometry3, Perspective3, Point3, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde_json::{Map, Value as Json};
use std::sync::Arc;

/// The shape of an object's kind.
pub fn shape(w: &World, name: &str) -> Option<Shape> {
    w.shape(name)
}

/// True for bowls and plates: things go in or on them and they are not picked.
pub fn is_container(w: &World, name: &str) -> bool {
    w.is_container(name)
}

pub(crate) fn is_fixed(w: &World, name: &str) -> bool {
    w.vocab
        .objects
        .get(name)
        .and_then(|o| o.kind.as_ref())
        .and_then(|k| w.vocab.kinds.get(k))
        .is_some_and(|k| k.fixed)
}

/// The top of the stack resting on `name` (itself if nothing is on it).
pub(crate) fn top_of(w: &World, name: &str) -> String {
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
pub fn apply(w: &World, a: &Action) -> Result<World, EnvError> {
    match a.skill.as_str() {
        s if super::is_terminal_skill(s) => Ok(w.clone()),
        "pick_place" => {
            let Some(pick) = w.resolve_object(a.arg("pick")) else {
                return Err(EnvError::Inapplicable(format!(
                    "there is no {} on the table",
                    a.arg("pick")
                )));
            };
            if is_fixed(w, pick) || is_container(w, pick) {
                return Err(EnvError::Inapplicable(format!(
                    "the {pick} cannot be picked up"
                )));
            }
            if let Some(o) = w.above(pick).next() {
                return Err(EnvError::Inapplicable(format!(
                    "the {pick} is under the {}",
                    o.info.name
                )));
            }
            let place = a.arg("place");
            let support = if let Some(obj) = w.resolve_object(place) {
                if obj == pick {
                    return Err(EnvError::Inapplicable(format!(
                        "the {pick} cannot be placed on itself"
                    )));
                }
                if is_container(w, obj) {
                    Support::Inside(obj.to_string())
                } else if matches!(shape(w, obj), Some(Shape::Sphere | Shape::Cylinder)) {
                    return Err(EnvError::Inapplicable(format!(
                        "nothing stays on the {obj}"
                    )));
                } else {
                    let top = top_of(w, obj);
                    if top == pick {
                        return Err(EnvError::Inapplicable(format!(
                            "the {pick} cannot be placed on itself"
                        )));
                    }
                    Support::Object(top)
                }
            } else if let Some(l) =
                resolve_name(place, w.vocab.locations.keys().map(String::as_str))
            {
                Support::Location(l.to_string())
            } else {
                return Err(EnvError::Inapplicable(format!(
                    "there is no {place} on the table"
                )));
            };
            let mut n = w.clone();
            if let Some(x) = n.object_mut(pick) {
                x.support = support;
            }
            Ok(n)
        }
        other => Err(EnvError::UnknownSkill(other.to_string())),
    }
}

/// Successors of the symbolic model: every uncovered movable object onto every
/// visible place.
pub fn successors(w: &World) -> Vec<(Action, World)> {
    let mut out = vec![];
    // Containers first, then locations, then other objects: among equal plans the direct one wins.
    let containers = w
        .objects
        .iter()
        .filter(|o| is_container(w, &o.info.name))
        .map(|o| o.info.name.clone());
    let others = w
        .objects
        .iter()
        .filter(|o| !is_container(w, &o.info.name))
        .map(|o| o.info.name.clone());
    let places: Vec<String> = containers
        .chain(w.vocab.locations.keys().cloned())
        .chain(others)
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

/// Pick-and-place as declarations ([`apply`] and [`successors`] in the
/// language of symbolic envs), for planners that ground a model: the pick
/// is movable and nothing rests on it; the place is not the pick, not round,
/// and a container, a location or an object nothing rests on; a container
/// takes it in, anything else on top. (`apply` puts it on the top of the
/// stack on the place; with nothing on the place that is the place itself.)
pub fn declared_model(vocab: &Vocab) -> Option<super::symbolic::Model> {
    use super::symbolic::{ActionModel, Model};
    use crate::spec::types::{ArgType, SkillArg};
    let kind = |name: &str| {
        vocab
            .objects
            .get(name)
            .and_then(|o| o.kind.as_ref())
            .and_then(|k| vocab.kinds.get(k))
    };
    let list = |keep: &dyn Fn(&str) -> bool| -> String {
        let items: Vec<String> = vocab
            .objects
            .keys()
            .filter(|n| keep(n))
            .map(|n| format!("'{}'", n.replace('\\', "\\\\").replace('\'', "\\'")))
            .collect();
        format!("[{}]", items.join(", "))
    };
    let container =
        |n: &str| kind(n).is_some_and(|k| matches!(k.shape, Some(Shape::Bowl | Shape::Plate)));
    let containers = list(&container);
    let unpickable = list(&|n: &str| container(n) || kind(n).is_some_and(|k| k.fixed));
    let round = list(&|n: &str| {
        kind(n).is_some_and(|k| matches!(k.shape, Some(Shape::Sphere | Shape::Cylinder)))
    });
    let pre = format!(
        "not (pick in {unpickable}) and not (any o in objects: on(o, pick)) and place != pick \
         and not (place in {round}) and (place in {containers} or place in locations \
         or not (any o in objects: on(o, place)))"
    );
    let pre = crate::lang::expr::parse(&pre).ok()?;
    let effects = [
        format!("when place in {containers}: put pick in place"),
        format!("when not (place in {containers}): put pick on place"),
    ]
    .iter()
    .map(|e| crate::lang::effect::parse(e).ok())
    .collect::<Option<Vec<_>>>()?;
    let mut m = Model::default();
    m.actions.insert(
        "pick_place".into(),
        ActionModel::new(
            vec![
                ("pick".into(), SkillArg::of(ArgType::Object)),
                ("place".into(), SkillArg::of(ArgType::Place)),
            ],
            Some(pre),
            effects,
            vec![],
        ),
    );
    Some(m)
}

/// A place is at a named location if it is this close to it (x-y), metres.
pub const LOCATION_RADIUS: f64 = 0.08;
/// The paper's success rule: within this x-y distance of what it is on, metres.
pub const ON_RADIUS: f64 = 0.04;
/// How high the top-down camera is above the table centre, metres.
const CAMERA_HEIGHT: f64 = 1.0;
/// Fraction of an object's top that must be seen for it to count as visible.
const VISIBLE_FRACTION: f64 = 0.5;
/// Spacing of objects spread in one container at the start, metres.
const CLUTTER_SPACING: f64 = 0.052;

/// The top-down camera: a pinhole above the table centre looking down.
#[derive(Clone, Debug)]
pub struct Camera {
    /// World-from-camera pose.
    pub pose: Isometry3<f64>,
    pub projection: Perspective3<f64>,
}

impl Camera {
    /// The camera above a table centre.
    pub fn above(centre: [f64; 2]) -> Camera {
        let eye = Point3::new(centre[0], centre[1], CAMERA_HEIGHT);
        let target = Point3::new(centre[0], centre[1], 0.0);
        let pose = Isometry3::face_towards(&eye, &target, &Vector3::y());
        Camera {
            pose,
            projection: Perspective3::new(1.0, 60f64.to_radians(), 0.05, 5.0),
        }
    }

    /// The camera's centre in world coordinates.
    pub fn eye(&self) -> [f64; 3] {
        let t = self.pose.translation.vector;
        [t.x, t.y, t.z]
    }

    /// Normalized device coordinates of a world point, if it is in view.
    pub fn project(&self, p: [f64; 3]) -> Option<[f64; 2]> {
        let in_camera = self
            .pose
            .inverse_transform_point(&Point3::new(p[0], p[1], p[2]));
        // nalgebra's camera looks along -z after `face_towards`; flip into view space.
        let view = Point3::new(in_camera.x, in_camera.y, -in_camera.z);
        let ndc = self.projection.project_point(&view);
        (ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0).then_some([ndc.x, ndc.y])
    }
}

struct LastPlace {
    pick: usize,
    /// Where the place was meant to be (x, y), without noise.
    intended: [f64; 2],
    /// The object placed on, if any.
    target: Option<usize>,
}

/// The physics tabletop of one episode.
pub struct PhysicsTabletop {
    table: Table,
    world: World,
    spec: Arc<EnvSpec>,
    rng: ChaCha8Rng,
    perception_rng: ChaCha8Rng,
    memory: Memory,
    camera: Camera,
    last: Option<LastPlace>,
    /// Pick-and-place as declarations, for planners.
    declared: Option<Arc<super::symbolic::Model>>,
}

impl PhysicsTabletop {
    /// Builds the scene: free objects at seeded positions at least
    /// `min_distance` apart inside the margins; start facts as placements.
    pub fn new(
        spec: &Arc<EnvSpec>,
        vocab: Arc<Vocab>,
        scene: &super::scene::Scene,
        seed: u64,
    ) -> PhysicsTabletop {
        let world = scene.world(vocab.clone());
        let rng = stream_rng(seed, 1);
        let mut table = Table::new();
        let ws = spec.workspace.clone();
        let (xr, yr, margin, min_d) = match &ws {
            Some(w) => (w.x, w.y, w.margin, w.min_distance),
            None => ([-0.3, 0.3], [-0.8, -0.2], 0.1, 0.15),
        };
        let centre = [(xr[0] + xr[1]) / 2.0, (yr[0] + yr[1]) / 2.0];
        // Placed footprints: (x, y, radius). Objects keep `min_distance` between
        // centres, and never less than their footprints need.
        let mut placed: Vec<[f64; 3]> = vec![];
        let mut spawn_rng = stream_rng(seed, 4);
        let mut free_spot = |placed: &mut Vec<[f64; 3]>, radius: f64| -> [f64; 2] {
            let slack = |p: &[f64; 2]| {
                placed
                    .iter()
                    .map(|q| {
                        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt()
                            - min_d.max(radius + q[2] + 0.01)
                    })
                    .fold(f64::INFINITY, f64::min)
            };
            let mut best = ([centre[0], centre[1]], f64::NEG_INFINITY);
            for _ in 0..1000 {
                let p = [
                    spawn_rng.random_range(xr[0] + margin..=xr[1] - margin),
                    spawn_rng.random_range(yr[0] + margin..=yr[1] - margin),
                ];
                let s = slack(&p);
                if s > best.1 {
                    best = (p, s);
                }
                if s >= 0.0 {
                    break;
                }
            }
            placed.push([best.0[0], best.0[1], radius]);
            best.0
        };
        let kind_of = |name: &str| {
            vocab
                .objects
                .get(name)
                .and_then(|o| o.kind.as_ref())
                .and_then(|k| vocab.kinds.get(k))
                .cloned()
                .unwrap_or_else(|| crate::spec::types::ObjectKind {
                    colored: false,
                    shape: Some(Shape::Box),
                    size: vec![0.04, 0.04, 0.04],
                    mass: Some(0.05),
                    fixed: false,
                    categories: vec![],
                    attributes: Default::default(),
                })
        };
        // Free objects first (supports of start facts are free), fixed ones on the table.
        let stacked: Vec<&str> = world
            .objects
            .iter()
            .filter(|o| matches!(o.support, Support::Object(_) | Support::Inside(_)))
            .map(|o| o.info.name.as_str())
            .collect();
        for o in &world.objects {
            let k = kind_of(&o.info.name);
            let (x, y) = match &o.support {
                Support::Location(l) => vocab
                    .locations
                    .get(l)
                    .and_then(|l| l.xy)
                    .map(|p| (p[0], p[1]))
                    .unwrap_or((centre[0], centre[1])),
                _ if stacked.contains(&o.info.name.as_str()) => (centre[0], centre[1]),
                _ => {
                    let s = &k.size;
                    let radius = match k.shape {
                        Some(Shape::Box) | None => {
                            s.first().copied().unwrap_or(0.04) * std::f64::consts::FRAC_1_SQRT_2
                        }
                        _ => s.first().copied().unwrap_or(0.05) / 2.0,
                    };
                    let p = free_spot(&mut placed, radius);
                    (p[0], p[1])
                }
            };
            let i = table.add(&o.info.name, &k, x, y, 0.0);
            if stacked.contains(&o.info.name.as_str()) {
                table.park(i);
            }
        }
        table.settle(MAX_SETTLE_STEPS);
        // Start facts: objects on or in others, several in one container spread on a small grid.
        let mut per_support: Vec<(String, usize)> = vec![];
        for (i, o) in world.objects.iter().enumerate() {
            let (Support::Object(b) | Support::Inside(b)) = &o.support else {
                continue;
            };
            let Some(j) = world.objects.iter().position(|x| &x.info.name == b) else {
                continue;
            };
            let n = per_support.iter().filter(|(s, _)| s == b).count();
            per_support.push((b.clone(), i));
            let c = table.position(j);
            // The first in the middle, then rings of six.
            let (dx, dy) = if is_container(&world, b) && n > 0 {
                let ring = (n - 1) / 6 + 1;
                let a = ((n - 1) % 6) as f64 * std::f64::consts::TAU / 6.0 + ring as f64 * 0.5;
                (
                    CLUTTER_SPACING * ring as f64 * a.cos(),
                    CLUTTER_SPACING * ring as f64 * a.sin(),
                )
            } else {
                (0.0, 0.0)
            };
            table.release_over(i, c[0] + dx, c[1] + dy);
            table.settle(MAX_SETTLE_STEPS);
        }
        let mut env = PhysicsTabletop {
            table,
            world,
            spec: spec.clone(),
            rng,
            perception_rng: stream_rng(seed, 2),
            memory: Memory::default(),
            camera: Camera::above(centre),
            last: None,
            declared: declared_model(&vocab).map(Arc::new),
        };
        env.derive_world();
        env
    }

    /// The physical table.
    pub fn table(&self) -> &Table {
        &self.table
    }

    /// A top-down PNG of the table now.
    pub fn picture(&self, title: &str) -> crate::error::Result<Vec<u8>> {
        super::picture::render(&self.table, &self.world, title)
    }

    fn index(&self, name: &str) -> Option<usize> {
        let n = self.world.resolve_object(name)?;
        self.table.bodies.iter().position(|b| b.name == n)
    }

    /// Recomputes what rests on what from the poses (the paper's rule: within
    /// 4 cm in x-y of something lower; containers by their radius; otherwise
    /// at a named location if within its radius).
    fn derive_world(&mut self) {
        let n = self.table.bodies.len();
        let pos: Vec<[f64; 3]> = (0..n).map(|i| self.table.position(i)).collect();
        let locations: Vec<(String, [f64; 2])> = self
            .world
            .vocab
            .locations
            .iter()
            .filter_map(|(k, l)| l.xy.map(|p| (k.clone(), p)))
            .collect();
        for i in 0..n {
            let b = &self.table.bodies[i];
            let mut support = Support::Table;
            if !b.fixed {
                let mut best: Option<(usize, f64)> = None;
                for j in 0..n {
                    if j == i {
                        continue;
                    }
                    let other = &self.table.bodies[j];
                    let d =
                        ((pos[i][0] - pos[j][0]).powi(2) + (pos[i][1] - pos[j][1]).powi(2)).sqrt();
                    let container = matches!(other.shape, Shape::Bowl | Shape::Plate);
                    let reach = if container {
                        other.half[0] as f64 * 0.9
                    } else {
                        ON_RADIUS
                    };
                    // In a container: within its rim and not above it by more than an object's
                    // height (fruit resting on fruit in a plate is on the plate).
                    let above = if container {
                        pos[i][2] > pos[j][2] - 0.005
                            && pos[i][2] < pos[j][2] + 2.0 * other.half[2] as f64 + 0.05
                    } else {
                        pos[i][2] > pos[j][2] + other.half[2] as f64
                    };
                    if d < reach && above && best.is_none_or(|(_, z)| pos[j][2] > z) {
                        best = Some((j, pos[j][2]));
                    }
                }
                if let Some((j, _)) = best {
                    let name = self.table.bodies[j].name.clone();
                    support = if matches!(self.table.bodies[j].shape, Shape::Bowl | Shape::Plate) {
                        Support::Inside(name)
                    } else {
                        Support::Object(name)
                    };
                }
            }
            if support == Support::Table
                && let Some((l, _)) = locations
                    .iter()
                    .map(|(l, p)| {
                        (
                            l,
                            ((pos[i][0] - p[0]).powi(2) + (pos[i][1] - p[1]).powi(2)).sqrt(),
                        )
                    })
                    .filter(|(_, d)| *d < LOCATION_RADIUS)
                    .min_by(|a, b| a.1.total_cmp(&b.1))
            {
                support = Support::Location(l.clone());
            }
            let name = self.table.bodies[i].name.clone();
            if let Some(o) = self.world.object_mut(&name) {
                o.support = support;
            }
        }
    }

    /// Objects a top-down camera sees (enough of their top is the first thing a ray meets).
    fn camera_visible(&self) -> Vec<String> {
        let eye = self.camera.eye();
        let mut out = vec![];
        for (i, b) in self.table.bodies.iter().enumerate() {
            let p = self.table.position(i);
            let (hx, hy) = (b.half[0] as f64 * 0.5, b.half[1] as f64 * 0.5);
            let top = p[2] + 2.0 * b.half[2] as f64;
            let yaw = self.table.yaw(i);
            let (c, s) = (yaw.cos(), yaw.sin());
            let samples = [(0.0, 0.0), (hx, hy), (-hx, hy), (hx, -hy), (-hx, -hy)];
            let mut seen = 0;
            let mut total = 0;
            for (dx, dy) in samples {
                let q = [p[0] + c * dx - s * dy, p[1] + s * dx + c * dy, top];
                if self.camera.project(q).is_none() {
                    continue;
                }
                total += 1;
                // The camera ray through this point of the object's footprint, down to the table.
                let t = (eye[2] + 0.01) / (eye[2] - q[2]).max(1e-6);
                let end = [
                    eye[0] + (q[0] - eye[0]) * t,
                    eye[1] + (q[1] - eye[1]) * t,
                    -0.01,
                ];
                if self
                    .table
                    .first_hit(eye, end)
                    .is_some_and(|(hit, _)| hit == i)
                {
                    seen += 1;
                }
            }
            if total > 0 && seen as f64 / total as f64 >= VISIBLE_FRACTION {
                out.push(b.name.clone());
            }
        }
        out
    }

    fn noise_offset(&mut self) -> [f64; 2] {
        let Some(n) = self.spec.policy.pick_noise.clone() else {
            return [0.0, 0.0];
        };
        if n.sigma <= 0.0 {
            return [0.0, 0.0];
        }
        let mag = Normal::new(0.0, n.sigma)
            .map(|d| d.sample(&mut self.rng).abs())
            .unwrap_or(0.0)
            .min(n.cap * n.sigma);
        let angle = self.rng.random_range(0.0..std::f64::consts::TAU);
        [mag * angle.cos(), mag * angle.sin()]
    }

    /// Where in container `j` to put object `pick`: its centre, else the spot
    /// on rings of [`CLUTTER_SPACING`] farthest from what is already in it.
    fn free_spot_in(&self, j: usize, pick: usize) -> [f64; 2] {
        let c = self.table.position(j);
        let reach =
            self.table.bodies[j].half[0] as f64 * 0.9 - self.table.bodies[pick].half[0] as f64;
        let inside: Vec<[f64; 3]> = (0..self.table.bodies.len())
            .filter(|&k| k != j && k != pick)
            .map(|k| self.table.position(k))
            .filter(|p| {
                ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)).sqrt()
                    < self.table.bodies[j].half[0] as f64
            })
            .collect();
        // Room for the placement noise between neighbours.
        let cap = self
            .spec
            .policy
            .pick_noise
            .as_ref()
            .map(|n| n.sigma * n.cap)
            .unwrap_or(0.0);
        let spacing =
            CLUTTER_SPACING.max(2.0 * self.table.bodies[pick].half[0] as f64 + cap + 0.005);
        let mut candidates = vec![[c[0], c[1]]];
        for ring in 1..=2 {
            let r = spacing * ring as f64;
            if r > reach + 0.005 {
                break;
            }
            for k in 0..6 * ring {
                let a = k as f64 * std::f64::consts::TAU / (6 * ring) as f64;
                candidates.push([c[0] + r * a.cos(), c[1] + r * a.sin()]);
            }
        }
        let clearance = |p: &[f64; 2]| {
            inside
                .iter()
                .map(|q| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt())
                .fold(f64::INFINITY, f64::min)
        };
        candidates
            .iter()
            .find(|p| clearance(p) >= spacing)
            .copied()
            .unwrap_or_else(|| {
                candidates
                    .iter()
                    .copied()
                    .max_by(|a, b| clearance(a).total_cmp(&clearance(b)))
                    .unwrap_or([c[0], c[1]])
            })
    }

    /// A free spot on the table away from every object (for disturbances).
    fn free_spot(&mut self, avoid: usize) -> [f64; 2] {
        let ws = self.spec.workspace.clone();
        let (xr, yr, m) =
            ws.map(|w| (w.x, w.y, w.margin))
                .unwrap_or(([-0.3, 0.3], [-0.8, -0.2], 0.1));
        let mut best = ([0.0, -0.5], -1.0);
        for _ in 0..200 {
            let p = [
                self.rng.random_range(xr[0] + m..=xr[1] - m),
                self.rng.random_range(yr[0] + m..=yr[1] - m),
            ];
            let d = (0..self.table.bodies.len())
                .filter(|&j| j != avoid)
                .map(|j| {
                    let q = self.table.position(j);
                    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt()
                })
                .fold(f64::INFINITY, f64::min);
            if d > best.1 {
                best = (p, d);
            }
            if d > 0.1 {
                break;
            }
        }
        best.0
    }
}

impl Environment for PhysicsTabletop {
    fn world(&self) -> &World {
        &self.world
    }

    fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    fn execute(&mut self, a: &Action) -> Result<ActResult, EnvError> {
        if a.skill != "pick_place" {
            return Ok(ActResult {
                ok: true,
                detail: None,
                disturbance: None,
                facts: Default::default(),
            });
        }
        if let Err(why) = apply(&self.world, a) {
            self.last = None;
            return Ok(ActResult {
                ok: false,
                detail: Some(why.to_string()),
                disturbance: None,
                facts: Default::default(),
            });
        }
        let rate = self
            .spec
            .policy
            .failure_rate
            .get(&a.skill)
            .or_else(|| self.spec.policy.failure_rate.get("all"))
            .copied()
            .unwrap_or(0.0);
        if self.rng.random::<f64>() < rate {
            self.last = None;
            return Ok(ActResult {
                ok: false,
                detail: Some("the suction grasp failed".into()),
                disturbance: None,
                facts: Default::default(),
            });
        }
        let Some(pick) = self.index(a.arg("pick")) else {
            return Ok(ActResult {
                ok: false,
                detail: Some(format!("there is no {}", a.arg("pick"))),
                disturbance: None,
                facts: Default::default(),
            });
        };
        // Where the place is: a named location, or the top of the stack on the target object.
        let (intended, target) = match self
            .world
            .resolve_object(a.arg("place"))
            .map(str::to_string)
        {
            Some(obj) => {
                let top = if is_container(&self.world, &obj) {
                    obj.clone()
                } else {
                    top_of(&self.world, &obj)
                };
                let j = self
                    .index(&top)
                    .ok_or_else(|| EnvError::Backend("the target vanished".into()))?;
                let p = self.table.position(j);
                ([p[0], p[1]], Some(j))
            }
            None => {
                let l = resolve_name(
                    a.arg("place"),
                    self.world.vocab.locations.keys().map(String::as_str),
                )
                .ok_or_else(|| EnvError::Inapplicable("no such place".into()))?;
                let xy = self
                    .world
                    .vocab
                    .locations
                    .get(l)
                    .and_then(|l| l.xy)
                    .ok_or_else(|| EnvError::Backend(format!("the {l} has no coordinates")))?;
                (xy, None)
            }
        };
        let aim = match target {
            Some(j) if matches!(self.table.bodies[j].shape, Shape::Bowl | Shape::Plate) => {
                self.free_spot_in(j, pick)
            }
            _ => intended,
        };
        let off = self.noise_offset();
        self.table
            .release_over(pick, aim[0] + off[0], aim[1] + off[1]);
        let s = self.table.settle(MAX_SETTLE_STEPS);
        let mut result = ActResult {
            ok: true,
            detail: (!s.settled).then(|| "the scene did not come to rest".to_string()),
            disturbance: None,
            facts: Default::default(),
        };
        for d in self.spec.policy.disturbances.clone() {
            if !(d.after.is_empty() || d.after.contains(&a.skill))
                || self.rng.random::<f64>() >= d.rate
            {
                continue;
            }
            if matches!(
                d.event,
                Some(
                    DisturbanceKind::KnockObject
                        | DisturbanceKind::MoveObject
                        | DisturbanceKind::DropHeld
                )
            ) {
                let spot = self.free_spot(pick);
                self.table.teleport(pick, spot[0], spot[1], 0.001);
                self.table.settle(MAX_SETTLE_STEPS);
                result.disturbance = Some(format!(
                    "the {} was knocked away",
                    self.table.bodies[pick].name
                ));
            }
        }
        self.derive_world();
        let pick_name = self.table.bodies[pick].name.clone();
        result.ok = match target {
            Some(j) => {
                let t = self.table.bodies[j].name.clone();
                self.world.on(&pick_name, &t) || self.world.on(&pick_name, a.arg("place"))
            }
            None => self
                .world
                .base_location(&pick_name)
                .is_some_and(|l| l.eq_ignore_ascii_case(a.arg("place"))),
        };
        self.last = Some(LastPlace {
            pick,
            intended,
            target,
        });
        Ok(result)
    }

    fn observe(
        &mut self,
        channel: &str,
        ctx: &ObserveContext,
    ) -> Result<Map<String, Json>, EnvError> {
        let det = self.spec.perception.objects.clone();
        match channel {
            "objects" => {
                let mut visible: Vec<String> = match &det {
                    Some(d) if d.occlusion => self.camera_visible(),
                    _ => self.table.bodies.iter().map(|b| b.name.clone()).collect(),
                };
                if let Some(d) = &det
                    && d.mode == DetectorMode::Noisy
                {
                    let recall = d.recall.unwrap_or(1.0);
                    visible.retain(|_| self.perception_rng.random::<f64>() < recall);
                    // Hallucinations: (1 - precision) / precision per true detection, of
                    // vocabulary objects that are not on the table.
                    let precision = d.precision.unwrap_or(1.0).max(1e-6);
                    let fp_rate = ((1.0 - precision) / precision).min(1.0);
                    let absent: Vec<String> = self
                        .world
                        .vocab
                        .objects
                        .keys()
                        .filter(|o| self.world.object(o).is_none())
                        .cloned()
                        .collect();
                    for _ in 0..visible.len() {
                        if self.perception_rng.random::<f64>() < fp_rate
                            && let Some(h) =
                                absent.get(self.perception_rng.random_range(0..absent.len().max(1)))
                            && !visible.contains(h)
                        {
                            visible.push(h.clone());
                        }
                    }
                }
                let (visible, occluded) = self.memory.observe(visible);
                Ok(object_fields(&self.world, &visible, &occluded))
            }
            "success" => {
                let sd = self.spec.perception.success.clone();
                let truth = ctx.last.as_ref().is_some_and(|r| r.ok);
                let Some(last) = &self.last else {
                    let mut data = Map::new();
                    data.insert("ok".into(), Json::Bool(false));
                    return Ok(data);
                };
                let mut detected = truth;
                if let Some(sd) = &sd {
                    let p = self.table.position(last.pick);
                    let sigma = if sd.detected {
                        det.as_ref().map(|d| d.position_sigma).unwrap_or(0.0)
                    } else {
                        0.0
                    };
                    let noise = |r: &mut ChaCha8Rng| {
                        Normal::new(0.0, sigma.max(1e-12))
                            .map(|d| d.sample(r))
                            .unwrap_or(0.0)
                    };
                    let (dx, dy) = (
                        p[0] + noise(&mut self.perception_rng) - last.intended[0],
                        p[1] + noise(&mut self.perception_rng) - last.intended[1],
                    );
                    let near = (dx * dx + dy * dy).sqrt() < sd.xy_threshold.unwrap_or(ON_RADIUS);
                    let higher = match (sd.require_higher, last.target) {
                        (true, Some(j))
                            if !is_container(&self.world, &self.table.bodies[j].name) =>
                        {
                            p[2] > self.table.position(j)[2] + 0.01
                        }
                        _ => true,
                    };
                    detected = near && higher;
                    let flip = self.perception_rng.random::<f64>()
                        < if detected {
                            sd.false_negative
                        } else {
                            sd.false_positive
                        };
                    detected ^= flip;
                }
                let mut data = Map::new();
                data.insert("ok".into(), Json::Bool(detected));
                Ok(data)
            }
            "scene" => {
                let done: Vec<String> = ctx
                    .goals
                    .iter()
                    .filter(|g| self.world.relation_holds(&g.relation, &g.a, &g.b))
                    .map(|g| g.sentence.clone())
                    .collect();
                let mut data = Map::new();
                data.insert("done".into(), done.into());
                Ok(data)
            }
            other => Err(EnvError::UnknownChannel(other.to_string())),
        }
    }

    fn successors(&self, w: &World) -> Vec<(Action, World)> {
        successors(w)
    }

    fn model(&self, w: &World, a: &Action) -> Result<World, EnvError> {
        apply(w, a)
    }

    fn declared(&self) -> Option<super::Declared> {
        Some(super::Declared {
            model: self.declared.clone()?,
            skills: self
                .spec
                .skills
                .keys()
                .filter(|s| s.as_str() == "pick_place")
                .cloned()
                .collect(),
        })
    }

    fn affordance(&self, a: &Action) -> f64 {
        match a.skill.as_str() {
            s if super::is_terminal_skill(s) => super::TERMINAL_AFFORDANCE,
            _ => {
                let known = |v: &str| {
                    self.world.resolve_object(v).is_some()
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
