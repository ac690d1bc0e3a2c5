//! The symbolic backend: an env declared in its file. Skills have typed
//! arguments, a precondition (an expression) and effects (the effect
//! language) on the shared world — what rests on or in what, what the
//! robot holds, where it is — and on the env's declared facts. Skills fail
//! at the env's rates; disturbances are the built-in ones or rules (after
//! which skills, how often, when, what changes); feedback channels are the
//! success detector, the objects where the robot is, and the env's own
//! channels, each field an expression over the world.

use super::noise::{disturb, disturb_options, exact_scene, scene_feedback, success_feedback};
use super::world::{Reading, Support, World};
use super::{
    ActResult, Action, EnvError, Environment, ObserveContext, Outcome, Vocab, resolve_name,
    stream_rng,
};
use crate::lang::effect::{Effect, Rel};
use crate::lang::evaluator::{self, Value};
use crate::lang::expr::{Expr, ExprKind};
use crate::spec::types::{Affordance, ArgType, EnvSpec, SkillArg};
use indexmap::IndexMap;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Map, Value as Json};
use std::sync::Arc;

/// Most groundings of one skill a planner's search considers per state.
pub const MAX_GROUNDINGS: usize = 20_000;

/// A symbolic env's compiled declarations.
#[derive(Clone, Debug, Default)]
pub struct Model {
    /// Skill -> what it does.
    pub actions: IndexMap<String, ActionModel>,
    /// The env's start, applied before the task's start facts.
    pub start: Vec<Effect>,
    /// Disturbance rules: index into the env's `disturbances`, condition, effects.
    pub rules: Vec<(usize, Option<Expr>, Vec<Effect>)>,
    /// Channel -> field -> expression.
    pub channels: IndexMap<String, Vec<(String, Expr)>>,
    /// The relaxed plan ranks equally cheap supporters across skills
    /// (`planning: {ties: across_skills}`).
    pub ties_across_skills: bool,
}

/// One skill of a symbolic env.
#[derive(Clone, Debug)]
pub struct ActionModel {
    /// Typed arguments, in order (an object argument may be of a kind).
    pub params: Vec<(String, SkillArg)>,
    /// When it can run.
    pub pre: Option<Expr>,
    pub effects: Vec<Effect>,
    /// Why it cannot run, when `pre` does not hold: the first reason whose
    /// condition holds (a text with `{name}` holes).
    pub fails: Vec<(Option<Expr>, String)>,
    /// The precondition's conjuncts, each with how many arguments must be
    /// bound before it can be tested (planners prune groundings early).
    parts: Vec<(usize, Expr)>,
}

impl ActionModel {
    /// A skill's model; its precondition is split for grounding.
    pub fn new(
        params: Vec<(String, SkillArg)>,
        pre: Option<Expr>,
        effects: Vec<Effect>,
        fails: Vec<(Option<Expr>, String)>,
    ) -> ActionModel {
        let conjuncts: Vec<Expr> = match pre.as_ref().map(|p| &p.kind) {
            Some(ExprKind::And(items)) => items.clone(),
            Some(_) => pre.iter().cloned().collect(),
            None => vec![],
        };
        let parts = conjuncts
            .into_iter()
            .map(|c| {
                let mut names = vec![];
                free_names(&c, &mut vec![], &mut names);
                let ready = params
                    .iter()
                    .rposition(|(p, _)| names.contains(p))
                    .map_or(0, |i| i + 1);
                (ready, c)
            })
            .collect();
        ActionModel {
            params,
            pre,
            effects,
            fails,
            parts,
        }
    }
}

/// The names an expression reads that no quantifier inside it binds.
pub fn free_names(e: &Expr, bound: &mut Vec<String>, out: &mut Vec<String>) {
    match &e.kind {
        ExprKind::Var(n) if !bound.contains(n) => out.push(n.clone()),
        ExprKind::Var(_) | ExprKind::Lit(_) => {}
        ExprKind::Field(a, _) | ExprKind::Not(a) => free_names(a, bound, out),
        ExprKind::Index(a, b) | ExprKind::Cmp(_, a, b) | ExprKind::Arith(_, a, b) => {
            free_names(a, bound, out);
            free_names(b, bound, out);
        }
        ExprKind::Call(_, xs) | ExprKind::List(xs) | ExprKind::And(xs) | ExprKind::Or(xs) => {
            xs.iter().for_each(|x| free_names(x, bound, out))
        }
        ExprKind::Quant {
            var, domain, body, ..
        }
        | ExprKind::Filter {
            var,
            domain,
            cond: body,
        } => {
            free_names(domain, bound, out);
            bound.push(var.clone());
            free_names(body, bound, out);
            bound.pop();
        }
    }
}

/// The symbolic env of one episode.
pub struct SymbolicEnv {
    world: World,
    spec: Arc<EnvSpec>,
    model: Arc<Model>,
    rng: ChaCha8Rng,
    perception_rng: ChaCha8Rng,
    /// Why the env cannot run (its start could not be applied).
    broken: Option<String>,
}

impl SymbolicEnv {
    /// The env's start, then the scene's facts; objects placed nowhere go
    /// to the first location tagged `surface` (else the first location).
    pub fn new(
        spec: &Arc<EnvSpec>,
        vocab: Arc<Vocab>,
        scene: &super::scene::Scene,
        seed: u64,
    ) -> SymbolicEnv {
        let model = vocab.symbolic.clone().unwrap_or_default();
        let (mut world, broken) = start_world(&vocab, scene);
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
        SymbolicEnv {
            world,
            spec: spec.clone(),
            model,
            rng: stream_rng(seed, 1),
            perception_rng: stream_rng(seed, 2),
            broken,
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

/// The world a symbolic env's episode starts in: its own `start` effects,
/// then the scene's facts; and why the start could not be applied, if so.
pub fn start_world(vocab: &Arc<Vocab>, scene: &super::scene::Scene) -> (World, Option<String>) {
    let model = vocab.symbolic.clone().unwrap_or_default();
    let mut broken = None;
    let world = scene.world_after(vocab.clone(), |w| {
        for e in &model.start {
            if let Err(why) = apply(w, e, &[]) {
                broken.get_or_insert(why.to_string());
            }
        }
    });
    (world, broken)
}

/// A skill's arguments as the planner wrote them, resolved to the world's
/// names and bound by parameter name; or what does not name anything.
fn bind(w: &World, m: &ActionModel, a: &Action) -> Result<Vec<(String, Value)>, EnvError> {
    let mut out = vec![];
    for (name, arg) in &m.params {
        let ty = &arg.ty;
        let given = a.arg(name);
        let objects = || w.objects.iter().map(|o| o.info.name.as_str());
        let locations = || w.vocab.locations.keys().map(String::as_str);
        let value = match ty {
            ArgType::Object => resolve_name(given, objects()).map(|n| Value::Obj(n.to_string())),
            ArgType::Location => {
                resolve_name(given, locations()).map(|n| Value::Loc(n.to_string()))
            }
            ArgType::Place => resolve_name(given, objects())
                .map(|n| Value::Obj(n.to_string()))
                .or_else(|| resolve_name(given, locations()).map(|n| Value::Loc(n.to_string()))),
            ArgType::Drawer => resolve_name(given, w.vocab.drawers.iter().map(String::as_str))
                .map(|n| Value::Str(n.to_string())),
            ArgType::Color => resolve_name(given, w.vocab.colors.keys().map(String::as_str))
                .map(|n| Value::Str(n.to_string())),
            ArgType::Int => given.trim().parse().ok().map(Value::Int),
            ArgType::Str | ArgType::Action => Some(Value::Str(given.to_string())),
        };
        let Some(v) = value else {
            return Err(EnvError::Inapplicable(match ty {
                ArgType::Location => format!("there is no place called {given}"),
                ArgType::Drawer => format!("there is no {given}"),
                _ => format!("there is no {given} here"),
            }));
        };
        if let (Some(kind), Value::Obj(o)) = (&arg.kind, &v)
            && !of_kind(w, o, kind)
        {
            return Err(EnvError::Inapplicable(format!(
                "the {o} is not a {kind}: {} takes a {kind} as its {name}",
                a.skill
            )));
        }
        out.push((name.clone(), v));
    }
    Ok(out)
}

fn truthy(e: &Expr, w: &World, locals: &[(String, Value)]) -> Result<bool, EnvError> {
    evaluator::eval_with(e, &mut Reading(w), locals)
        .map(|v| v.truthy())
        .map_err(|e| EnvError::Inapplicable(format!("evaluating a condition: {}", e.message)))
}

fn name_of(e: &Expr, w: &World, locals: &[(String, Value)]) -> Result<String, EnvError> {
    let v = evaluator::eval_with(e, &mut Reading(w), locals)
        .map_err(|e| EnvError::Inapplicable(format!("evaluating an effect: {}", e.message)))?;
    v.as_name().map(str::to_string).ok_or_else(|| {
        EnvError::Inapplicable(format!(
            "an effect needs a name here, found {}",
            v.type_name()
        ))
    })
}

/// Applies one effect to the world.
fn apply(w: &mut World, e: &Effect, locals: &[(String, Value)]) -> Result<(), EnvError> {
    match e {
        Effect::Hold(x) => {
            let o = name_of(x, w, locals)?;
            if let Some(h) = &w.held
                && !h.eq_ignore_ascii_case(&o)
            {
                return Err(EnvError::Inapplicable(format!(
                    "the gripper already holds the {h}"
                )));
            }
            let Some(obj) = w.object_mut(&o) else {
                return Err(EnvError::Inapplicable(format!("there is no {o} here")));
            };
            obj.support = Support::Held;
            let name = obj.info.name.clone();
            w.held = Some(name);
        }
        Effect::Put { what, rel, place } => {
            let o = name_of(what, w, locals)?;
            let p = name_of(place, w, locals)?;
            let at_location = w.is_location(&p);
            let support = match rel {
                _ if at_location => Support::Location(p.clone()),
                Rel::At => return Err(EnvError::Inapplicable(format!("{p} is not a location"))),
                Rel::On => Support::Object(p.clone()),
                Rel::In => Support::Inside(p.clone()),
            };
            if w.held
                .as_deref()
                .is_some_and(|h| h.eq_ignore_ascii_case(&o))
            {
                w.held = None;
            }
            let Some(obj) = w.object_mut(&o) else {
                return Err(EnvError::Inapplicable(format!("there is no {o} here")));
            };
            obj.support = support;
        }
        Effect::RobotAt(l) => {
            let l = name_of(l, w, locals)?;
            if !w.is_location(&l) {
                return Err(EnvError::Inapplicable(format!("{l} is not a location")));
            }
            w.robot = Some(l);
        }
        Effect::Open(x, open) => {
            let x = name_of(x, w, locals)?;
            w.open.retain(|d| !d.eq_ignore_ascii_case(&x));
            if *open {
                w.open.push(x);
                w.open.sort();
            }
        }
        Effect::Add(f) | Effect::Del(f) => {
            let args = f
                .args
                .iter()
                .map(|a| name_of(a, w, locals))
                .collect::<Result<Vec<_>, _>>()?;
            w.set_fact(&f.name, args, matches!(e, Effect::Add(_)));
        }
        Effect::Set(f, value) => {
            let args = f
                .args
                .iter()
                .map(|a| name_of(a, w, locals))
                .collect::<Result<Vec<_>, _>>()?;
            let v = evaluator::eval_with(value, &mut Reading(w), locals).map_err(|e| {
                EnvError::Inapplicable(format!("evaluating an effect: {}", e.message))
            })?;
            let Value::Int(v) = v else {
                return Err(EnvError::Inapplicable(format!(
                    "`set {}` needs an integer, found {}",
                    f.name,
                    v.type_name()
                )));
            };
            w.set_number(&f.name, args, v)
                .map_err(EnvError::Inapplicable)?;
        }
        Effect::When(c, then) => {
            if truthy(c, w, locals)? {
                apply(w, then, locals)?;
            }
        }
    }
    Ok(())
}

/// The world after a skill with these arguments, if its precondition holds.
fn step(w: &World, m: &ActionModel, locals: &[(String, Value)]) -> Result<World, EnvError> {
    if let Some(pre) = &m.pre
        && !truthy(pre, w, locals)?
    {
        return Err(EnvError::Inapplicable(why_not(w, m, locals)));
    }
    let mut n = w.clone();
    for e in &m.effects {
        apply(&mut n, e, locals)?;
    }
    Ok(n)
}

/// The reason a skill gives when its precondition does not hold: its first
/// `fails` case whose condition holds, with `{name}` holes filled by the
/// arguments, `held` and `robot`.
fn why_not(w: &World, m: &ActionModel, locals: &[(String, Value)]) -> String {
    let Some((_, says)) = m.fails.iter().find(|(when, _)| {
        when.as_ref()
            .is_none_or(|c| truthy(c, w, locals).unwrap_or(false))
    }) else {
        return "its precondition does not hold now".into();
    };
    fill(says, |name| hole(w, locals, name))
}

/// The value of a `{name}` hole in a text an env says: an argument's value,
/// `held` or `robot`.
fn hole(w: &World, locals: &[(String, Value)], name: &str) -> Option<String> {
    match name {
        "held" => Some(w.held.clone().unwrap_or_else(|| "nothing".into())),
        "robot" => Some(w.robot.clone().unwrap_or_else(|| "nowhere".into())),
        _ => locals.iter().find(|(n, _)| n == name).map(|(_, v)| {
            v.as_name()
                .map_or_else(|| v.to_json().to_string(), str::to_string)
        }),
    }
}

/// `text` with each `{name}` replaced by `value(name)` (left as written
/// when it has none).
fn fill(text: &str, mut value: impl FnMut(&str) -> Option<String>) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        let after = &rest[open + 1..];
        let Some(close) = after.find('}') else { break };
        out.push_str(&rest[..open]);
        match value(&after[..close]) {
            Some(v) => out.push_str(&v),
            None => out.push_str(&rest[open..open + close + 2]),
        }
        rest = &after[close + 1..];
    }
    out.push_str(rest);
    out
}

/// The `{name}` holes of a text.
pub fn holes(text: &str) -> Vec<String> {
    let mut out = vec![];
    fill(text, |name| {
        out.push(name.to_string());
        None
    });
    out
}

/// Every binding of a skill's arguments whose precondition holds in `w`,
/// each conjunct tested as soon as the arguments it reads are bound.
fn ground(
    w: &World,
    m: &ActionModel,
    bound: &mut Vec<(String, Value)>,
    out: &mut Vec<Vec<(String, Value)>>,
) {
    let ready = |n: usize| m.parts.iter().filter(move |(r, _)| *r == n);
    if bound.is_empty() && !ready(0).all(|(_, c)| truthy(c, w, bound).unwrap_or(false)) {
        return;
    }
    let Some((name, t)) = m.params.get(bound.len()) else {
        out.push(bound.clone());
        return;
    };
    for v in arg_values(w, t) {
        if out.len() >= MAX_GROUNDINGS {
            return;
        }
        bound.push((name.clone(), v));
        if ready(bound.len()).all(|(_, c)| truthy(c, w, bound).unwrap_or(false)) {
            ground(w, m, bound, out);
        }
        bound.pop();
    }
}

/// The terminal skills, which change nothing.
fn terminal(skill: &str) -> bool {
    super::is_terminal_skill(skill)
}

impl SymbolicEnv {
    /// The noise-free effect of an action.
    fn model_step(&self, w: &World, a: &Action) -> Result<World, EnvError> {
        let Some(m) = self.model.actions.get(&a.skill) else {
            return if terminal(&a.skill) {
                Ok(w.clone())
            } else {
                Err(EnvError::UnknownSkill(a.skill.clone()))
            };
        };
        let locals = bind(w, m, a)?;
        step(w, m, &locals)
    }
}

impl SymbolicEnv {
    /// A declared channel's fields on `w` (`None`: no such channel).
    fn declared_reading(
        &self,
        w: &World,
        channel: &str,
    ) -> Option<Result<Map<String, Json>, EnvError>> {
        let fields = self.model.channels.get(channel)?;
        let mut data = Map::new();
        for (field, e) in fields {
            match evaluator::eval(e, &mut Reading(w)) {
                Ok(v) => {
                    data.insert(field.clone(), v.to_json());
                }
                Err(e) => {
                    return Some(Err(EnvError::Backend(format!(
                        "channel `{channel}`, field `{field}`: {}",
                        e.message
                    ))));
                }
            }
        }
        Some(Ok(data))
    }
}

/// Whether the world's object `o` is of `kind`.
fn of_kind(w: &World, o: &str, kind: &str) -> bool {
    w.vocab
        .objects
        .get(o)
        .is_some_and(|i| i.kind.as_deref() == Some(kind))
}

/// Every value an argument can take in `w` (for an argument of a kind,
/// only the objects of that kind). Planners ground skills over these.
pub fn arg_values(w: &World, arg: &SkillArg) -> Vec<Value> {
    let objects = || {
        w.objects
            .iter()
            .filter(|o| arg.kind.is_none() || o.info.kind == arg.kind)
            .map(|o| Value::Obj(o.info.name.clone()))
    };
    let locations = || w.vocab.locations.keys().map(|l| Value::Loc(l.clone()));
    match arg.ty {
        ArgType::Object => objects().collect(),
        ArgType::Location => locations().collect(),
        ArgType::Place => objects().chain(locations()).collect(),
        ArgType::Drawer => w
            .vocab
            .drawers
            .iter()
            .map(|d| Value::Str(d.clone()))
            .collect(),
        ArgType::Color => w
            .vocab
            .colors
            .keys()
            .map(|c| Value::Str(c.clone()))
            .collect(),
        ArgType::Str | ArgType::Int | ArgType::Action => vec![],
    }
}

impl Environment for SymbolicEnv {
    fn world(&self) -> &World {
        &self.world
    }

    fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    fn execute(&mut self, a: &Action) -> Result<ActResult, EnvError> {
        let failed = |why: String| ActResult {
            ok: false,
            detail: Some(why),
            disturbance: None,
            facts: Default::default(),
        };
        let next = match self.model_step(&self.world, a) {
            Ok(n) => n,
            Err(EnvError::UnknownSkill(s)) => return Err(EnvError::UnknownSkill(s)),
            Err(why) => return Ok(failed(why.to_string())),
        };
        if self.rng.random::<f64>() < self.failure_rate(&a.skill) {
            return Ok(failed(format!("the {} skill failed", a.skill)));
        }
        self.world = next;
        let mut result = ActResult {
            ok: true,
            detail: None,
            disturbance: None,
            facts: Default::default(),
        };
        let locals = self
            .model
            .actions
            .get(&a.skill)
            .and_then(|m| bind(&self.world, m, a).ok())
            .unwrap_or_default();
        for (i, d) in self.spec.policy.disturbances.clone().iter().enumerate() {
            if !(d.after.is_empty() || d.after.contains(&a.skill))
                || self.rng.random::<f64>() >= d.rate
            {
                continue;
            }
            if let Some(kind) = d.event {
                if let Some(what) = disturb(&mut self.world, kind, a, &mut self.rng) {
                    result.ok = false;
                    result.disturbance = Some(what);
                }
                continue;
            }
            let Some((_, when, effects)) = self.model.rules.iter().find(|(j, _, _)| *j == i) else {
                continue;
            };
            if let Some(c) = when
                && !truthy(c, &self.world, &locals).unwrap_or(false)
            {
                continue;
            }
            let mut n = self.world.clone();
            if effects.iter().all(|e| apply(&mut n, e, &locals).is_ok()) {
                // `{name}` holes read the world before the rule changed it
                // (`{held}` is what slipped).
                let says = d.says.as_ref().map_or_else(
                    || "something changed".to_string(),
                    |s| fill(&s.value, |name| hole(&self.world, &locals, name)),
                );
                self.world = n;
                result.disturbance = Some(says);
                if d.fails {
                    result.ok = false;
                }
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
            other => self
                .declared_reading(&self.world, other)
                .unwrap_or_else(|| Err(EnvError::UnknownChannel(other.to_string()))),
        }
    }

    fn reading(&self, w: &World, channel: &str) -> Option<Result<Map<String, Json>, EnvError>> {
        match channel {
            "success" => None,
            "scene" => exact_scene(&self.spec, w).map(Ok),
            other => self.declared_reading(w, other),
        }
    }

    fn outcomes(&self, w: &World, a: &Action) -> Option<Vec<Outcome>> {
        let next = match self.model_step(w, a) {
            Ok(n) => n,
            Err(EnvError::UnknownSkill(_)) => return None,
            Err(_) => {
                return Some(vec![Outcome {
                    world: w.clone(),
                    p: 1.0,
                    ok: false,
                }]);
            }
        };
        let fail = self.failure_rate(&a.skill).clamp(0.0, 1.0);
        let locals = self
            .model
            .actions
            .get(&a.skill)
            .and_then(|m| bind(&next, m, a).ok())
            .unwrap_or_default();
        let mut branches = vec![Outcome {
            world: next,
            p: 1.0 - fail,
            ok: true,
        }];
        // Each disturbance, in `execute`'s order, on each branch so far.
        for (i, d) in self.spec.policy.disturbances.iter().enumerate() {
            let rate = d.rate.clamp(0.0, 1.0);
            if !(d.after.is_empty() || d.after.contains(&a.skill)) || rate == 0.0 {
                continue;
            }
            let mut split = vec![];
            for b in branches {
                let strikes: Vec<(World, bool)> = match d.event {
                    Some(kind) => disturb_options(&b.world, kind, a)
                        .into_iter()
                        .map(|(w, _)| (w, true))
                        .collect(),
                    None => self
                        .model
                        .rules
                        .iter()
                        .find(|(j, _, _)| *j == i)
                        .filter(|(_, when, _)| {
                            when.as_ref()
                                .is_none_or(|c| truthy(c, &b.world, &locals).unwrap_or(false))
                        })
                        .and_then(|(_, _, effects)| {
                            let mut n = b.world.clone();
                            effects
                                .iter()
                                .all(|e| apply(&mut n, e, &locals).is_ok())
                                .then_some((n, d.fails))
                        })
                        .into_iter()
                        .collect(),
                };
                if strikes.is_empty() {
                    split.push(b);
                    continue;
                }
                let each = b.p * rate / strikes.len() as f64;
                if rate < 1.0 {
                    split.push(Outcome {
                        p: b.p * (1.0 - rate),
                        ..b.clone()
                    });
                }
                for (world, fails) in strikes {
                    split.push(Outcome {
                        world,
                        p: each,
                        ok: b.ok && !fails,
                    });
                }
            }
            branches = split;
        }
        if fail > 0.0 {
            branches.push(Outcome {
                world: w.clone(),
                p: fail,
                ok: false,
            });
        }
        branches.retain(|o| o.p > 0.0);
        Some(branches)
    }

    fn successors(&self, w: &World) -> Vec<(Action, World)> {
        let mut out = vec![];
        for (skill, m) in &self.model.actions {
            if !self.spec.skills.contains_key(skill) {
                continue;
            }
            let mut groundings = vec![];
            ground(w, m, &mut vec![], &mut groundings);
            for locals in groundings {
                let mut n = w.clone();
                if m.effects.iter().all(|e| apply(&mut n, e, &locals).is_ok()) {
                    let args: IndexMap<String, String> = locals
                        .iter()
                        .map(|(k, v)| (k.clone(), v.as_name().unwrap_or("").to_string()))
                        .collect();
                    out.push((
                        Action {
                            skill: skill.clone(),
                            args,
                        },
                        n,
                    ));
                }
            }
        }
        out
    }

    fn model(&self, w: &World, a: &Action) -> Result<World, EnvError> {
        self.model_step(w, a)
    }

    fn declared(&self) -> Option<super::Declared> {
        Some(super::Declared {
            model: self.model.clone(),
            skills: self.spec.skills.keys().cloned().collect(),
        })
    }

    fn affordance(&self, a: &Action) -> f64 {
        if terminal(&a.skill) {
            return super::TERMINAL_AFFORDANCE;
        }
        let affordable = match self.spec.policy.affordance.unwrap_or_default() {
            Affordance::Preconditions => self.model_step(&self.world, a).is_ok(),
            Affordance::Objects => self.model.actions.get(&a.skill).is_some_and(|m| {
                m.params
                    .iter()
                    .filter(|(_, t)| t.ty == ArgType::Object)
                    .all(|(p, t)| {
                        self.world.resolve_object(a.arg(p)).is_some_and(|o| {
                            t.kind.as_ref().is_none_or(|k| of_kind(&self.world, o, k))
                        })
                    })
            }),
        };
        if affordable { 1.0 } else { 0.0 }
    }

    fn failure(&self) -> Option<EnvError> {
        self.broken
            .as_ref()
            .map(|why| EnvError::Backend(format!("the env's start cannot be applied: {why}")))
    }
}
