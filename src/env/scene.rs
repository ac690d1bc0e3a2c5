//! Scene sampling: a task's draws, start facts, requirement and instruction
//! slots, evaluated from one seed. Positions are the backend's job.

use super::Vocab;
use super::world::{Support, World};
use crate::lang::LangError;
use crate::lang::evaluator::{self, Scope, Value};
use crate::lang::expr::{Expr, ExprKind};
use indexmap::IndexMap;
use rand::seq::{IndexedRandom, SliceRandom};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::sync::Arc;

/// How many times a scene is redrawn before `require` is declared unsatisfiable.
pub const MAX_ATTEMPTS: u32 = 1000;

/// A task's compiled scene sampler.
#[derive(Clone, Debug, Default)]
pub struct Sampler {
    /// Named draws, in order.
    pub draws: Vec<(String, Expr)>,
    /// Start facts.
    pub start: Vec<Expr>,
    /// Redraw until this holds.
    pub require: Option<Expr>,
    /// Instruction slots, in order.
    pub slots: Vec<(String, Expr)>,
    /// The task's goal, when the scene must not already meet it
    /// (`scene.unsolved`): redraw while it holds in the start's world.
    pub unsolved: Option<Expr>,
}

/// A fact that holds at the start of an episode.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Fact {
    /// `on(a, b)`: a rests on object b, or at location b.
    On(String, String),
    /// `in(a, b)`: a is inside container or drawer b.
    In(String, String),
    /// `at(a, loc)`: a is at a location.
    At(String, String),
    /// A symbolic env's declared fact: name and arguments.
    Holds(String, Vec<String>),
}

/// A sampled scene.
#[derive(Clone, Debug, Serialize)]
pub struct Scene {
    /// Scene objects, in draw order.
    pub objects: Vec<String>,
    /// Start facts.
    pub facts: Vec<Fact>,
    /// Drawn sets and instruction slots.
    pub names: IndexMap<String, Value>,
    /// Draws needed to satisfy `require`.
    pub attempts: u32,
}

/// A sampling failure, located in the expression that caused it.
#[derive(Debug)]
pub struct SampleError {
    /// Which spec field (`draw.blocks`, `start[0]`, `require`, `slots.pick`).
    pub field: String,
    /// What went wrong.
    pub error: LangError,
}

struct SamplerScope<'a> {
    vocab: &'a Vocab,
    rng: &'a mut ChaCha8Rng,
    names: &'a IndexMap<String, Value>,
}

impl Scope for SamplerScope<'_> {
    fn var(&self, name: &str) -> Option<Value> {
        if let Some(v) = self.names.get(name) {
            return Some(v.clone());
        }
        match name {
            "objects" => Some(Value::List(
                self.vocab
                    .objects
                    .keys()
                    .map(|o| Value::Obj(o.clone()))
                    .collect(),
            )),
            "locations" => Some(Value::List(
                self.vocab
                    .locations
                    .keys()
                    .map(|l| Value::Loc(l.clone()))
                    .collect(),
            )),
            "colors" => Some(Value::List(
                self.vocab
                    .colors
                    .keys()
                    .map(|c| Value::Str(c.clone()))
                    .collect(),
            )),
            _ => None,
        }
    }

    fn call(&mut self, name: &str, args: &[Value]) -> Option<Result<Value, String>> {
        let arg_name = |i: usize| {
            args.get(i)
                .and_then(|v| v.as_name())
                .unwrap_or("")
                .to_string()
        };
        Some(match (name, args) {
            ("of_kind", [_]) => {
                let k = arg_name(0);
                Ok(Value::List(
                    self.vocab
                        .objects
                        .values()
                        .filter(|o| o.kind.as_deref() == Some(k.as_str()))
                        .map(|o| Value::Obj(o.name.clone()))
                        .collect(),
                ))
            }
            ("in_category", [_]) => {
                let c = arg_name(0);
                Ok(Value::List(
                    self.vocab
                        .objects
                        .values()
                        .filter(|o| o.categories.contains(&c))
                        .map(|o| Value::Obj(o.name.clone()))
                        .collect(),
                ))
            }
            ("tagged", [_]) => {
                let t = arg_name(0);
                Ok(Value::List(
                    self.vocab
                        .locations
                        .iter()
                        .filter(|(_, l)| l.tags.contains(&t))
                        .map(|(n, _)| Value::Loc(n.clone()))
                        .collect(),
                ))
            }
            ("color", [_]) => Ok(self
                .vocab
                .objects
                .get(&arg_name(0))
                .and_then(|o| o.color.clone())
                .map(Value::Str)
                .unwrap_or(Value::None)),
            ("colors_of", [Value::List(l)]) => Ok(Value::List(
                l.iter()
                    .filter_map(|o| {
                        o.as_name()
                            .and_then(|n| self.vocab.objects.get(n))
                            .and_then(|o| o.color.clone())
                    })
                    .map(Value::Str)
                    .collect(),
            )),
            ("colored", [_, Value::List(colors)]) => {
                let k = arg_name(0);
                Ok(Value::List(
                    colors
                        .iter()
                        .filter_map(|c| c.as_name())
                        .map(|c| format!("{c} {k}"))
                        .filter(|n| self.vocab.objects.contains_key(n))
                        .map(Value::Obj)
                        .collect(),
                ))
            }
            ("choice", [Value::List(l)]) => match l.choose(self.rng) {
                Some(v) => Ok(v.clone()),
                None => Err("choice() from an empty list".into()),
            },
            ("shuffle", [Value::List(l)]) => {
                let mut l = l.clone();
                l.shuffle(self.rng);
                Ok(Value::List(l))
            }
            ("sample", [Value::List(l), Value::Int(n)]) => self.sample(l, *n, *n),
            ("sample", [Value::List(l), Value::Int(lo), Value::Int(hi)]) => {
                self.sample(l, *lo, *hi)
            }
            ("choice" | "shuffle" | "sample", _) => Err(format!(
                "{name}() needs a list first (and counts for sample)"
            )),
            _ => return None,
        })
    }
}

impl SamplerScope<'_> {
    fn sample(&mut self, l: &[Value], lo: i64, hi: i64) -> Result<Value, String> {
        if lo < 0 || hi < lo {
            return Err(format!("sample() needs 0 <= min <= max, got {lo}, {hi}"));
        }
        if lo as usize > l.len() {
            return Err(format!("cannot sample {lo} from a list of {}", l.len()));
        }
        let hi = (hi as usize).min(l.len());
        let n = self.rng.random_range(lo as usize..=hi);
        Ok(Value::List(
            l.choose_multiple(self.rng, n).cloned().collect(),
        ))
    }
}

/// Draws a scene from a seed.
pub fn sample(sampler: &Sampler, vocab: &Arc<Vocab>, seed: u64) -> Result<Scene, SampleError> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for attempt in 1..=MAX_ATTEMPTS {
        let mut names: IndexMap<String, Value> = IndexMap::new();
        let mut objects: Vec<String> = vec![];
        // The objects drawn so far, for `objects` without a scan per item
        // (a draw of 6,000 made that quadratic).
        let mut drawn: std::collections::HashSet<String> = std::collections::HashSet::new();
        for (name, expr) in &sampler.draws {
            let v = {
                let mut scope = SamplerScope {
                    vocab,
                    rng: &mut rng,
                    names: &names,
                };
                evaluator::eval(expr, &mut scope).map_err(|error| SampleError {
                    field: format!("scene.draw.{name}"),
                    error,
                })?
            };
            let list = match &v {
                Value::List(l) => l.clone(),
                Value::Obj(_) | Value::Loc(_) => vec![v.clone()],
                other => {
                    return Err(SampleError {
                        field: format!("scene.draw.{name}"),
                        error: LangError::new(
                            format!(
                                "a draw gives objects or locations, this gives {}",
                                other.type_name()
                            ),
                            expr.span,
                        ),
                    });
                }
            };
            let list: Vec<Value> = list
                .into_iter()
                .map(|v| match v {
                    Value::Str(s) if vocab.objects.contains_key(&s) => Value::Obj(s),
                    Value::Str(s) if vocab.locations.contains_key(&s) => Value::Loc(s),
                    other => other,
                })
                .collect();
            for item in &list {
                match item {
                    Value::Obj(o) if !drawn.contains(o) => {
                        drawn.insert(o.clone());
                        objects.push(o.clone());
                    }
                    // Locations are always there: a draw of them names
                    // places and puts nothing in the scene.
                    Value::Obj(_) | Value::Loc(_) => {}
                    other => {
                        return Err(SampleError {
                            field: format!("scene.draw.{name}"),
                            error: LangError::new(
                                format!(
                                    "a draw gives objects or locations, this list holds {}",
                                    other.type_name()
                                ),
                                expr.span,
                            ),
                        });
                    }
                }
            }
            names.insert(name.clone(), Value::List(list));
        }
        let mut facts = Start::default();
        for (i, expr) in sampler.start.iter().enumerate() {
            let mut scope = SamplerScope {
                vocab,
                rng: &mut rng,
                names: &names,
            };
            apply_fact(expr, &mut scope, &mut vec![], &mut facts).map_err(|error| SampleError {
                field: format!("scene.start[{i}]"),
                error,
            })?;
        }
        let Start { facts, conditions } = facts;
        if let Some(name) = undrawn(vocab, &objects, &facts) {
            let at = facts_of(&sampler.start, &name);
            return Err(SampleError {
                field: at.0,
                error: LangError::new(
                    format!(
                        "the start places `{name}`, which no draw puts in the scene (it would not be there)"
                    ),
                    at.1,
                ),
            });
        }
        if let Some(cycle) = support_cycle(vocab, &facts) {
            return Err(SampleError {
                field: "scene.start".into(),
                error: LangError::new(
                    format!(
                        "the start rests objects on each other in a circle ({}): nothing can rest on what rests on it",
                        cycle.join(" on ")
                    ),
                    sampler.start.first().map(|e| e.span).unwrap_or((0, 0)),
                ),
            });
        }
        if !conditions.is_empty() && !holds_at_start(vocab, &objects, &facts, &conditions) {
            continue;
        }
        if let Some(req) = &sampler.require {
            let mut scope = SamplerScope {
                vocab,
                rng: &mut rng,
                names: &names,
            };
            let ok = evaluator::eval(req, &mut scope).map_err(|error| SampleError {
                field: "scene.require".into(),
                error,
            })?;
            if !ok.truthy() {
                continue;
            }
        }
        for (name, expr) in &sampler.slots {
            let v = {
                let mut scope = SamplerScope {
                    vocab,
                    rng: &mut rng,
                    names: &names,
                };
                evaluator::eval(expr, &mut scope).map_err(|error| SampleError {
                    field: format!("slots.{name}"),
                    error,
                })?
            };
            names.insert(name.clone(), v);
        }
        let scene = Scene {
            objects,
            facts,
            names,
            attempts: attempt,
        };
        if let Some(goal) = &sampler.unsolved
            && solved_at_start(vocab, &scene, goal)
        {
            continue;
        }
        return Ok(scene);
    }
    let (field, what, span) = match (&sampler.require, &sampler.unsolved) {
        (None, Some(g)) => ("goal", "an unsolved goal (`scene.unsolved`)", g.span),
        (Some(r), Some(_)) => (
            "scene.require",
            "`require`, the start's conditions and an unsolved goal (`scene.unsolved`)",
            r.span,
        ),
        (r, None) => (
            "scene.require",
            "`require` and the start's conditions",
            r.as_ref().map(|r| r.span).unwrap_or((0, 0)),
        ),
    };
    Err(SampleError {
        field: field.into(),
        error: LangError::new(
            format!("no scene satisfied {what} in {MAX_ATTEMPTS} draws"),
            span,
        ),
    })
}

/// Is this expression a valid start fact? (checked at compile time)
pub fn fact_shape_ok(e: &Expr, vocab: &Vocab) -> bool {
    match &e.kind {
        ExprKind::Call(f, args) => {
            (matches!(f.as_str(), "on" | "in" | "at") && args.len() == 2)
                || vocab.facts.get(f).is_some_and(|p| p.len() == args.len())
                || vocab.predicate(f, args.len()).is_some()
        }
        // A fact or predicate of no parameters, named bare.
        ExprKind::Var(n) => {
            vocab.facts.get(n).is_some_and(|p| p.is_empty()) || vocab.predicate(n, 0).is_some()
        }
        ExprKind::And(items) => items.iter().all(|i| fact_shape_ok(i, vocab)),
        ExprKind::Quant {
            all: true, body, ..
        } => fact_shape_ok(body, vocab),
        _ => false,
    }
}

/// What a task's `start` list makes: facts to set, and predicates of the
/// env the start must satisfy (the scene is redrawn until they hold).
#[derive(Default)]
struct Start {
    facts: Vec<Fact>,
    conditions: Vec<(String, Vec<Value>)>,
}

/// Every start condition holds in the world the start makes (a symbolic
/// env's own start effects first).
fn holds_at_start(
    vocab: &Arc<Vocab>,
    objects: &[String],
    facts: &[Fact],
    conditions: &[(String, Vec<Value>)],
) -> bool {
    let scene = Scene {
        objects: objects.to_vec(),
        facts: facts.to_vec(),
        names: IndexMap::new(),
        attempts: 0,
    };
    let (world, _) = super::symbolic::start_world(vocab, &scene);
    conditions
        .iter()
        .all(|(p, args)| matches!(world.call_pure(p, args), Some(Ok(v)) if v.truthy()))
}

fn apply_fact(
    e: &Expr,
    scope: &mut SamplerScope,
    locals: &mut Vec<(String, Value)>,
    start: &mut Start,
) -> Result<(), LangError> {
    let out = &mut start.facts;
    match &e.kind {
        ExprKind::Var(n) if scope.vocab.predicate(n, 0).is_some() => {
            start.conditions.push((n.clone(), vec![]));
            Ok(())
        }
        ExprKind::Var(n) if scope.vocab.facts.get(n).is_some_and(|p| p.is_empty()) => {
            out.push(Fact::Holds(n.clone(), vec![]));
            Ok(())
        }
        ExprKind::Call(f, args) if scope.vocab.predicate(f, args.len()).is_some() => {
            let values = args
                .iter()
                .map(|a| evaluator::eval_with(a, scope, locals))
                .collect::<Result<Vec<_>, _>>()?;
            start.conditions.push((f.clone(), values));
            Ok(())
        }
        ExprKind::Call(f, args) if scope.vocab.facts.contains_key(f) => {
            let mut names = vec![];
            for a in args {
                let v = evaluator::eval_with(a, scope, locals)?;
                let Some(n) = v.as_name() else {
                    return Err(LangError::new(
                        "a fact's arguments are named things",
                        a.span,
                    ));
                };
                names.push(n.to_string());
            }
            out.push(Fact::Holds(f.clone(), names));
            Ok(())
        }
        ExprKind::Call(f, args) if args.len() == 2 => {
            let a = evaluator::eval_with(&args[0], scope, locals)?;
            let b = evaluator::eval_with(&args[1], scope, locals)?;
            let (Some(a), Some(b)) = (a.as_name(), b.as_name()) else {
                return Err(LangError::new(
                    "a start fact relates two named things",
                    e.span,
                ));
            };
            let (a, b) = (a.to_string(), b.to_string());
            out.push(match f.as_str() {
                "on" => Fact::On(a, b),
                "in" => Fact::In(a, b),
                _ => Fact::At(a, b),
            });
            Ok(())
        }
        ExprKind::And(items) => items
            .iter()
            .try_for_each(|i| apply_fact(i, scope, locals, start)),
        ExprKind::Quant {
            var, domain, body, ..
        } => {
            let d = evaluator::eval_with(domain, scope, locals)?;
            let Value::List(items) = d else {
                return Err(LangError::new("`all` needs a list", domain.span));
            };
            for item in items {
                locals.push((var.clone(), item));
                let r = apply_fact(body, scope, locals, start);
                locals.pop();
                r?;
            }
            Ok(())
        }
        _ => Err(LangError::new(
            "a start fact is on(a, b), in(a, b), at(a, location), `and`, or `all x in s: ...`",
            e.span,
        )),
    }
}

/// An object a start fact places (or rests something on) that the draws
/// did not put in the scene.
fn undrawn(vocab: &Vocab, objects: &[String], facts: &[Fact]) -> Option<String> {
    let drawn: std::collections::HashSet<&str> = objects.iter().map(String::as_str).collect();
    let missing = |n: &String| vocab.objects.contains_key(n) && !drawn.contains(n.as_str());
    facts.iter().find_map(|f| match f {
        Fact::On(a, b) | Fact::In(a, b) | Fact::At(a, b) => {
            [a, b].into_iter().find(|n| missing(n)).cloned()
        }
        Fact::Holds(_, args) => args.iter().find(|n| missing(n)).cloned(),
    })
}

/// The start fact that names `name` (its field and span), for the error.
fn facts_of(start: &[Expr], name: &str) -> (String, (usize, usize)) {
    for (i, e) in start.iter().enumerate() {
        let mut found = None;
        e.walk(&mut |x| {
            if let ExprKind::Lit(crate::lang::expr::Lit::Str(s)) = &x.kind
                && s == name
                && found.is_none()
            {
                found = Some(x.span);
            }
        });
        if let Some(span) = found {
            return (format!("scene.start[{i}]"), span);
        }
    }
    let span = start.first().map(|e| e.span).unwrap_or((0, 0));
    ("scene.start".into(), span)
}

/// Whether the goal already holds in the world the scene starts as (for a
/// symbolic env, after its own `start:` effects; on the tabletop, as the
/// facts place things, before physics settles them). A goal that cannot be
/// evaluated there counts as not solved.
fn solved_at_start(vocab: &Arc<Vocab>, scene: &Scene, goal: &Expr) -> bool {
    let (world, _) = super::symbolic::start_world(vocab, scene);
    evaluator::eval(goal, &mut super::world::Reading(&world)).is_ok_and(|v| v.truthy())
}

/// Objects the start facts rest on each other in a circle (`a on b`, `b on
/// a`), as `[a, b, a]`, if any: each object rests where its last fact puts it.
fn support_cycle(vocab: &Vocab, facts: &[Fact]) -> Option<Vec<String>> {
    let mut on: IndexMap<&str, &str> = IndexMap::new();
    for f in facts {
        match f {
            Fact::On(a, b) | Fact::In(a, b) | Fact::At(a, b) => {
                if vocab.objects.contains_key(b.as_str()) {
                    on.insert(a, b);
                } else {
                    on.shift_remove(a.as_str());
                }
            }
            Fact::Holds(..) => {}
        }
    }
    // Each chain is walked once: an object reached before from another
    // start is known to end (linear in the number of facts).
    let mut ends: std::collections::HashSet<&str> = std::collections::HashSet::new();
    for start in on.keys() {
        let mut path = vec![*start];
        let mut at = *start;
        while let Some(next) = on.get(at) {
            if ends.contains(next) {
                break;
            }
            if let Some(i) = path.iter().position(|p| p == next) {
                let mut circle: Vec<String> = path[i..].iter().map(|s| s.to_string()).collect();
                circle.push(next.to_string());
                return Some(circle);
            }
            path.push(next);
            at = next;
        }
        ends.extend(path);
    }
    None
}

impl Scene {
    /// The world this scene starts in.
    pub fn world(&self, vocab: Arc<Vocab>) -> World {
        self.world_after(vocab, |_| {})
    }

    /// The world this scene starts in, `first` applied before its start
    /// facts (a symbolic env's own start).
    pub fn world_after(&self, vocab: Arc<Vocab>, first: impl FnOnce(&mut World)) -> World {
        let mut w = World::new(vocab, &self.objects);
        first(&mut w);
        for f in &self.facts {
            if let Fact::Holds(name, args) = f {
                w.set_fact(name, args.clone(), true);
                continue;
            }
            let (a, support) = match f {
                Fact::On(a, b) | Fact::At(a, b) if w.is_location(b) => {
                    (a, Support::Location(b.clone()))
                }
                Fact::On(a, b) | Fact::At(a, b) => (a, Support::Object(b.clone())),
                Fact::In(a, b) if w.is_location(b) => (a, Support::Location(b.clone())),
                Fact::In(a, b) => (a, Support::Inside(b.clone())),
                Fact::Holds(..) => continue,
            };
            if let Some(o) = w.object_mut(a) {
                o.support = support;
            }
        }
        w.names = self.names.clone();
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::SAMPLER_FUNCTIONS;
    use crate::env::tests::{arg_lists, empty_vocab};

    #[test]
    fn every_sampler_function_has_an_implementation() {
        let vocab = empty_vocab();
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let names = IndexMap::new();
        let mut scope = SamplerScope {
            vocab: &vocab,
            rng: &mut rng,
            names: &names,
        };
        for s in SAMPLER_FUNCTIONS {
            let found = arg_lists(s).iter().any(|a| scope.call(s.name, a).is_some());
            assert!(found, "`{}` has no implementation in the sampler", s.name);
        }
        assert!(scope.call("no_such", &[Value::Int(1)]).is_none());
    }
}
