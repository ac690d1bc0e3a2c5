//! The tabletop's physics on rapier3d: a table, 4 cm blocks, bowls and
//! plates (several colliders on one fixed body: a compound sank and tilted),
//! spheres and cylinders. Z is up, metres, 240 Hz. Rapier's math is glam;
//! every conversion from the f64 world of specs happens in this file.

use crate::spec::types::{ObjectKind, Shape};
use rapier3d::parry::query::ShapeCastOptions;
use rapier3d::prelude::*;

/// Simulation rate.
pub const HZ: f32 = 240.0;
/// Solver iterations per step.
pub const SOLVER_ITERATIONS: usize = 1;
/// Most steps a settle may take (2 s).
pub const MAX_SETTLE_STEPS: u32 = 480;
/// Gap left between a released object and what it lands on.
const RELEASE_GAP: f32 = 0.001;
/// Height from which placements are cast down.
const CAST_FROM: f32 = 0.6;
/// Friction of every collider.
const FRICTION: f32 = 0.6;
/// Wall segments of a bowl, rim segments of a plate.
const SEGMENTS: usize = 16;

/// One object of the simulation.
#[derive(Clone, Debug)]
pub struct Body {
    /// The scene object's name.
    pub name: String,
    /// Its rigid body.
    pub handle: RigidBodyHandle,
    /// Its shape.
    pub shape: Shape,
    /// Half extents of its bounding box (x, y, z) in its own frame.
    pub half: [f32; 3],
    /// Fixed to the table.
    pub fixed: bool,
}

/// How a settle ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settle {
    /// Steps simulated.
    pub steps: u32,
    /// Every dynamic body came to rest within the bound.
    pub settled: bool,
}

/// The physical table and what is on it.
pub struct Table {
    /// The rapier world.
    pub world: PhysicsWorld,
    /// Scene objects, in scene order.
    pub bodies: Vec<Body>,
}

fn v(x: f64, y: f64, z: f64) -> Vector {
    Vector::new(x as f32, y as f32, z as f32)
}

fn sleep_fast() -> RigidBodyActivation {
    let mut a = RigidBodyActivation::active();
    a.normalized_linear_threshold = 0.01;
    a.angular_threshold = 0.2;
    a.time_until_sleep = 0.05;
    a
}

impl Default for Table {
    fn default() -> Table {
        Table::new()
    }
}

impl Table {
    /// An empty table: a fixed slab whose top is z = 0, larger than the workspace.
    pub fn new() -> Table {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, 0.0, -9.81);
        world.integration_parameters.dt = 1.0 / HZ;
        // One solver iteration with rapier's stabilization pass: resting stacks
        // hold (see the tests below) at about half the cost of the default four.
        world.integration_parameters.num_solver_iterations = SOLVER_ITERATIONS;
        world.insert(
            RigidBodyBuilder::fixed().translation(Vector::new(0.0, -0.5, -0.05)),
            ColliderBuilder::cuboid(0.6, 0.6, 0.05).friction(FRICTION),
        );
        Table {
            world,
            bodies: vec![],
        }
    }

    /// Adds an object of a kind, its bottom centre at `(x, y, z)`.
    pub fn add(&mut self, name: &str, kind: &ObjectKind, x: f64, y: f64, z: f64) -> usize {
        let shape = kind.shape.unwrap_or(Shape::Box);
        let s = |i: usize, d: f64| kind.size.get(i).copied().unwrap_or(d) as f32;
        let (half, colliders): ([f32; 3], Vec<ColliderBuilder>) = match shape {
            Shape::Box => {
                let h = [
                    s(0, 0.04) / 2.0,
                    s(1, s(0, 0.04) as f64) / 2.0,
                    s(2, s(0, 0.04) as f64) / 2.0,
                ];
                (
                    h,
                    vec![
                        ColliderBuilder::cuboid(h[0], h[1], h[2])
                            .translation(Vector::new(0.0, 0.0, h[2])),
                    ],
                )
            }
            Shape::Sphere => {
                let r = s(0, 0.05) / 2.0;
                (
                    [r, r, r],
                    vec![ColliderBuilder::ball(r).translation(Vector::new(0.0, 0.0, r))],
                )
            }
            Shape::Cylinder => {
                let (r, hh) = (s(0, 0.05) / 2.0, s(1, 0.1) / 2.0);
                let upright = ColliderBuilder::cylinder(hh, r)
                    .rotation(Vector::new(std::f32::consts::FRAC_PI_2, 0.0, 0.0))
                    .translation(Vector::new(0.0, 0.0, hh));
                ([r, r, hh], vec![upright])
            }
            Shape::Bowl => {
                let (r, h) = (s(0, 0.12) / 2.0, s(1, 0.05));
                ([r, r, h / 2.0], container(r, h, 0.004, 0.35, 0.75))
            }
            Shape::Plate => {
                let (r, h) = (s(0, 0.2) / 2.0, s(1, 0.02));
                ([r, r, h / 2.0], container(r, h, 0.003, 0.9, 0.9))
            }
        };
        let fixed = kind.fixed;
        // Rolling resistance, which rapier does not model: damp the spin of round things.
        let spin_damping = match shape {
            Shape::Sphere | Shape::Cylinder => 8.0,
            _ => 0.5,
        };
        let builder = if fixed {
            RigidBodyBuilder::fixed()
        } else {
            RigidBodyBuilder::dynamic()
                .angular_damping(spin_damping)
                .linear_damping(0.1)
        };
        let mut body = builder.translation(v(x, y, z)).build();
        *body.activation_mut() = sleep_fast();
        let handle = self.world.insert_body(body);
        let n = colliders.len().max(1) as f32;
        let mass = kind.mass.unwrap_or(0.05) as f32;
        for c in colliders {
            let c = if fixed { c } else { c.mass(mass / n) };
            self.world
                .insert_collider(c.friction(FRICTION).restitution(0.0), Some(handle));
        }
        self.bodies.push(Body {
            name: name.to_string(),
            handle,
            shape,
            half,
            fixed,
        });
        self.bodies.len() - 1
    }

    /// The body of an object.
    pub fn body(&self, i: usize) -> &RigidBody {
        &self.world.bodies[self.bodies[i].handle]
    }

    /// Bottom-centre position of an object (its body origin).
    pub fn position(&self, i: usize) -> [f64; 3] {
        let t = self.body(i).translation();
        [t.x as f64, t.y as f64, t.z as f64]
    }

    /// How far an object's up axis leans from vertical, in radians.
    pub fn tilt(&self, i: usize) -> f64 {
        let up = self.body(i).rotation() * Vector::Z;
        (up.z.clamp(-1.0, 1.0) as f64).acos()
    }

    /// The heading of an object about the vertical, in radians.
    pub fn yaw(&self, i: usize) -> f64 {
        let x = self.body(i).rotation() * Vector::X;
        (x.y as f64).atan2(x.x as f64)
    }

    /// Simulates until every dynamic body sleeps, at most `max_steps` steps.
    /// Scene queries see the final poses afterwards.
    pub fn settle(&mut self, max_steps: u32) -> Settle {
        let mut result = Settle {
            steps: max_steps,
            settled: false,
        };
        for step in 1..=max_steps {
            self.world.step();
            let resting = self
                .world
                .bodies
                .iter()
                .all(|(_, b)| !b.is_dynamic() || !b.is_enabled() || b.is_sleeping());
            if resting {
                result = Settle {
                    steps: step,
                    settled: true,
                };
                break;
            }
        }
        // Scene queries (casts, camera rays) see the final poses. (Not after a
        // teleport: that would consume the changes the next step must see.)
        self.world.detect_collisions(&(), &());
        result
    }

    /// The height at which object `i`, held upright above `(x, y)`, first
    /// touches something when lowered ("lower until contact"), as the z of its
    /// bottom. Casts its own shape down, ignoring itself.
    pub fn contact_height(&self, i: usize, x: f64, y: f64) -> f64 {
        let b = &self.bodies[i];
        let body = self.body(i);
        let start = Pose::from_parts(
            v(x, y, CAST_FROM as f64),
            Rotation::from_rotation_z(self.yaw(i) as f32),
        );
        let mut lowest = 0.0f64;
        let mut hit_any = false;
        for &ch in body.colliders() {
            let c = &self.world.colliders[ch];
            let local = c.position_wrt_parent().copied().unwrap_or(Pose::IDENTITY);
            let from = start * local;
            let filter = QueryFilter::default().exclude_rigid_body(b.handle);
            let opts = ShapeCastOptions {
                max_time_of_impact: CAST_FROM + 1.0,
                ..ShapeCastOptions::default()
            };
            if let Some((_, hit)) =
                self.world
                    .cast_shape(&from, Vector::new(0.0, 0.0, -1.0), c.shape(), opts, filter)
            {
                let z = (CAST_FROM - hit.time_of_impact) as f64;
                lowest = if hit_any { lowest.max(z) } else { z };
                hit_any = true;
            }
        }
        if hit_any { lowest.max(0.0) } else { 0.0 }
    }

    /// Takes object `i` out of the simulation until it is next teleported:
    /// disabled, and far below the table so no query meets it.
    pub fn park(&mut self, i: usize) {
        let h = self.bodies[i].handle;
        let b = &mut self.world.bodies[h];
        b.set_position(
            Pose::from_translation(Vector::new(0.0, 0.0, -10.0 - i as f32)),
            false,
        );
        b.set_enabled(false);
    }

    /// Puts object `i` upright with its bottom at `(x, y, z)`, at rest, awake.
    pub fn teleport(&mut self, i: usize, x: f64, y: f64, z: f64) {
        let yaw = self.yaw(i) as f32;
        let h = self.bodies[i].handle;
        let b = &mut self.world.bodies[h];
        b.set_enabled(true);
        b.set_position(
            Pose::from_parts(v(x, y, z), Rotation::from_rotation_z(yaw)),
            true,
        );
        b.set_linvel(Vector::ZERO, true);
        b.set_angvel(Vector::ZERO, true);
        b.wake_up(true);
    }

    /// Lowers object `i` over `(x, y)` until contact and releases it there.
    pub fn release_over(&mut self, i: usize, x: f64, y: f64) {
        let z = self.contact_height(i, x, y) + RELEASE_GAP as f64;
        self.teleport(i, x, y, z);
        // Only the released object is woken; what it touches wakes on contact.
    }

    /// The first object a ray from `from` towards `to` hits, and where, or None (the table).
    pub fn first_hit(&self, from: [f64; 3], to: [f64; 3]) -> Option<(usize, [f64; 3])> {
        let d = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-9);
        let dir = v(d[0] / len, d[1] / len, d[2] / len);
        let ray = Ray::new(v(from[0], from[1], from[2]), dir);
        let (ch, toi) =
            self.world
                .cast_ray(&ray, (len + 0.01) as f32, true, QueryFilter::default())?;
        let parent = self.world.colliders[ch].parent()?;
        let i = self.bodies.iter().position(|b| b.handle == parent)?;
        let p = ray.point_at(toi);
        Some((i, [p.x as f64, p.y as f64, p.z as f64]))
    }
}

/// An open container: a floor reaching `base` times the radius and a ring of
/// wall segments leaning out by `lean` radians up to the full radius.
fn container(r: f32, h: f32, wall: f32, lean: f32, base: f32) -> Vec<ColliderBuilder> {
    let mut out = vec![
        // A square floor under the ring of walls (its corners hide under them):
        // box-box contacts cost a fraction of box-cylinder ones.
        ColliderBuilder::cuboid(r * base, r * base, wall).translation(Vector::new(0.0, 0.0, wall)),
    ];
    let seg_half = std::f32::consts::PI * r / SEGMENTS as f32 * 1.15;
    let wall_h = h / lean.cos().max(0.2) / 2.0;
    for k in 0..SEGMENTS {
        let theta = k as f32 / SEGMENTS as f32 * std::f32::consts::TAU;
        let radius = r * base + r * (1.0 - base) * 0.5;
        let rot = Rotation::from_rotation_z(theta) * Rotation::from_rotation_y(lean);
        let pos = Pose::from_parts(
            Vector::new(radius * theta.cos(), radius * theta.sin(), h / 2.0),
            rot,
        );
        out.push(ColliderBuilder::cuboid(wall, seg_half, wall_h).position(pos));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kind(shape: Shape, size: &[f64], fixed: bool) -> ObjectKind {
        ObjectKind {
            colored: true,
            shape: Some(shape),
            size: size.to_vec(),
            mass: Some(0.01),
            fixed,
            categories: vec![],
            attributes: Default::default(),
        }
    }

    fn block() -> ObjectKind {
        kind(Shape::Box, &[0.04, 0.04, 0.04], false)
    }

    #[test]
    fn a_block_on_a_block_stays_at_1cm_and_falls_at_3cm() {
        for (offset, stays) in [(0.01, true), (0.03, false)] {
            let mut t = Table::new();
            let a = t.add("a", &block(), 0.0, -0.5, 0.0);
            let b = t.add("b", &block(), 0.3, -0.3, 0.0);
            t.settle(MAX_SETTLE_STEPS);
            t.release_over(b, offset, -0.5);
            let s = t.settle(MAX_SETTLE_STEPS);
            assert!(s.settled);
            let (pa, pb) = (t.position(a), t.position(b));
            let on_top = pb[2] > pa[2] + 0.03;
            assert_eq!(on_top, stays, "offset {offset}: b at {pb:?}, a at {pa:?}");
        }
    }

    #[test]
    fn a_block_dropped_into_a_bowl_stays_inside() {
        let mut t = Table::new();
        let bowl = t.add(
            "bowl",
            &kind(Shape::Bowl, &[0.12, 0.05], true),
            0.1,
            -0.5,
            0.0,
        );
        let b = t.add("b", &block(), -0.1, -0.5, 0.0);
        t.settle(MAX_SETTLE_STEPS);
        t.release_over(b, 0.1 + 0.02, -0.5);
        assert!(t.settle(MAX_SETTLE_STEPS).settled);
        let (pb, pw) = (t.position(b), t.position(bowl));
        let d = ((pb[0] - pw[0]).powi(2) + (pb[1] - pw[1]).powi(2)).sqrt();
        assert!(d < 0.05, "block {d:.3} m from the bowl's centre");
        assert!(pb[2] > -0.001 && pb[2] < 0.03, "block at height {}", pb[2]);
    }

    #[test]
    fn a_four_block_tower_stands_and_nothing_sinks() {
        let mut t = Table::new();
        let ids: Vec<usize> = (0..4)
            .map(|k| t.add(&format!("b{k}"), &block(), -0.2 + 0.1 * k as f64, -0.3, 0.0))
            .collect();
        t.settle(MAX_SETTLE_STEPS);
        for k in 1..4 {
            let p = t.position(ids[0]);
            t.release_over(ids[k], p[0], p[1]);
            assert!(
                t.settle(MAX_SETTLE_STEPS).settled,
                "block {k} did not settle"
            );
        }
        for (k, &i) in ids.iter().enumerate() {
            let p = t.position(i);
            assert!(
                (p[2] - 0.04 * k as f64).abs() < 0.004,
                "block {k} at z {}",
                p[2]
            );
            assert!(t.tilt(i) < 0.05);
        }
    }

    #[test]
    fn a_bowl_rests_level() {
        let mut t = Table::new();
        let bowl = t.add(
            "bowl",
            &kind(Shape::Bowl, &[0.12, 0.05], false),
            0.0,
            -0.5,
            0.01,
        );
        assert!(t.settle(MAX_SETTLE_STEPS).settled);
        assert!(
            t.position(bowl)[2] > -0.001,
            "the bowl sank: {}",
            t.position(bowl)[2]
        );
        assert!(t.tilt(bowl) < 0.02, "the bowl tilted {} rad", t.tilt(bowl));
    }
}
