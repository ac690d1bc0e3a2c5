//! The symbolic world state shared by every backend: which objects are in
//! the scene, what rests on or in what, where the robot is and what it holds.
//! The kitchen runs on it directly; the tabletop derives it from physics.

use super::{ObjInfo, Vocab};
use crate::lang::evaluator::{Scope, Value};
use indexmap::IndexMap;
use serde::Serialize;
use std::collections::HashMap;
use std::sync::Arc;

/// What an object rests on.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case", tag = "on", content = "name")]
pub enum Support {
    /// The table or floor, nowhere in particular.
    Table,
    /// A named location.
    Location(String),
    /// On top of another object.
    Object(String),
    /// Inside a container or drawer.
    Inside(String),
    /// In the robot's gripper.
    Held,
}

/// An object in the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Placed {
    /// Vocabulary facts about it (shared: worlds are cloned at every search step).
    pub info: Arc<ObjInfo>,
    /// What it rests on.
    pub support: Support,
}

/// The world state.
#[derive(Clone, Debug)]
pub struct World {
    /// The env's vocabulary.
    pub vocab: Arc<Vocab>,
    /// Scene objects, in scene order.
    pub objects: Vec<Placed>,
    /// The object in the gripper.
    pub held: Option<String>,
    /// Where the robot is (kitchen).
    pub robot: Option<String>,
    /// Open drawers.
    pub open: Vec<String>,
    /// Task names: drawn sets and instruction slots.
    pub names: IndexMap<String, Value>,
    /// A symbolic env's declared facts that hold, sorted: (name, arguments).
    pub facts: Vec<(String, Vec<String>)>,
    /// A symbolic env's declared numbers that are not at the low end of
    /// their range, sorted: (name, arguments, value).
    pub numbers: Vec<(String, Vec<String>, i64)>,
    /// Where each object was in `objects` when the world was made (names
    /// lowercased): a hint `object` checks before it trusts it, so a world
    /// whose objects were since removed or added stays correct.
    at: Arc<HashMap<String, usize>>,
}

impl World {
    /// A world with these objects, all on the table.
    pub fn new(vocab: Arc<Vocab>, objects: &[String]) -> World {
        let objects = objects
            .iter()
            .filter_map(|n| vocab.objects.get(n))
            .map(|info| Placed {
                info: info.clone(),
                support: Support::Table,
            })
            .collect::<Vec<Placed>>();
        let mut at = HashMap::with_capacity(objects.len());
        for (i, o) in objects.iter().enumerate() {
            // The first of names equal but for case, as a scan finds.
            at.entry(o.info.name.to_ascii_lowercase()).or_insert(i);
        }
        World {
            vocab,
            objects,
            at: Arc::new(at),
            held: None,
            robot: None,
            open: vec![],
            names: IndexMap::new(),
            facts: vec![],
            numbers: vec![],
        }
    }

    /// Whether a declared fact holds (names compared without case).
    pub fn fact(&self, name: &str, args: &[&str]) -> bool {
        self.facts.iter().any(|(n, a)| {
            n == name
                && a.len() == args.len()
                && a.iter().zip(args).all(|(x, y)| x.eq_ignore_ascii_case(y))
        })
    }

    /// Makes a declared fact hold or not.
    pub fn set_fact(&mut self, name: &str, args: Vec<String>, holds: bool) {
        let same = |(n, a): &(String, Vec<String>)| {
            n == name
                && a.len() == args.len()
                && a.iter().zip(&args).all(|(x, y)| x.eq_ignore_ascii_case(y))
        };
        self.facts.retain(|f| !same(f));
        if holds {
            // Kept sorted by inserting in place (a push and a sort per fact
            // made an env's 5,000 start facts take a second).
            let fact = (name.to_string(), args);
            let at = self.facts.binary_search(&fact).unwrap_or_else(|i| i);
            self.facts.insert(at, fact);
        }
    }

    /// A declared number's value (the low end of its range unless set;
    /// `None`: no number of that name and arity).
    pub fn number(&self, name: &str, args: &[&str]) -> Option<i64> {
        let decl = self.vocab.numbers.get(name)?;
        if decl.params.len() != args.len() {
            return None;
        }
        Some(
            self.numbers
                .iter()
                .find(|(n, a, _)| {
                    n == name && a.iter().zip(args).all(|(x, y)| x.eq_ignore_ascii_case(y))
                })
                .map_or(decl.lo, |(_, _, v)| *v),
        )
    }

    /// Sets a declared number; a value outside its range is refused with
    /// the reason (the world is then unchanged).
    pub fn set_number(&mut self, name: &str, args: Vec<String>, value: i64) -> Result<(), String> {
        let Some(decl) = self.vocab.numbers.get(name) else {
            return Err(format!("there is no number `{name}`"));
        };
        let shown = || {
            if args.is_empty() {
                name.to_string()
            } else {
                format!("{name}({})", args.join(", "))
            }
        };
        if value < decl.lo || value > decl.hi {
            return Err(format!(
                "{} cannot be {value}: its range is {}..{}",
                shown(),
                decl.lo,
                decl.hi
            ));
        }
        let lo = decl.lo;
        self.numbers.retain(|(n, a, _)| {
            !(n == name
                && a.len() == args.len()
                && a.iter().zip(&args).all(|(x, y)| x.eq_ignore_ascii_case(y)))
        });
        if value != lo {
            self.numbers.push((name.to_string(), args, value));
            self.numbers.sort();
        }
        Ok(())
    }

    /// A scene object by name (case-insensitive).
    pub fn object(&self, name: &str) -> Option<&Placed> {
        let i = self.position(name)?;
        self.objects.get(i)
    }

    /// A scene object by name, mutably.
    pub fn object_mut(&mut self, name: &str) -> Option<&mut Placed> {
        let i = self.position(name)?;
        self.objects.get_mut(i)
    }

    /// Where the object is in `objects`: the hint from when the world was
    /// made if it still names it, else a scan (a kitchen of 6,000 objects
    /// asks for each object's location at every step).
    fn position(&self, name: &str) -> Option<usize> {
        let hint = if name.bytes().any(|b| b.is_ascii_uppercase()) {
            self.at.get(&name.to_ascii_lowercase())
        } else {
            self.at.get(name)
        };
        if let Some(&i) = hint
            && self
                .objects
                .get(i)
                .is_some_and(|o| o.info.name.eq_ignore_ascii_case(name))
        {
            return Some(i);
        }
        self.objects
            .iter()
            .position(|o| o.info.name.eq_ignore_ascii_case(name))
    }

    /// True if the name is a vocabulary location.
    pub fn is_location(&self, name: &str) -> bool {
        self.vocab
            .locations
            .keys()
            .any(|l| l.eq_ignore_ascii_case(name))
    }

    /// Objects resting directly on or in `name`.
    pub fn above(&self, name: &str) -> impl Iterator<Item = &Placed> {
        let name = name.to_string();
        self.objects.iter().filter(move |o| match &o.support {
            Support::Object(b) | Support::Inside(b) => b.eq_ignore_ascii_case(&name),
            _ => false,
        })
    }

    /// The location an object ultimately rests at (following what it is on).
    pub fn base_location(&self, name: &str) -> Option<String> {
        let mut cur = self.object(name)?;
        for _ in 0..=self.objects.len() {
            match &cur.support {
                Support::Location(l) => return Some(l.clone()),
                Support::Object(b) | Support::Inside(b) => match self.object(b) {
                    Some(o) => cur = o,
                    None => return self.drawer_location(b),
                },
                Support::Held => return self.robot.clone(),
                Support::Table => return None,
            }
        }
        None
    }

    fn drawer_location(&self, drawer: &str) -> Option<String> {
        self.vocab
            .locations
            .iter()
            .find(|(_, l)| l.drawers.iter().any(|d| d.eq_ignore_ascii_case(drawer)))
            .map(|(n, _)| n.clone())
    }

    /// `a` rests on or in `b` (an object, drawer or location), directly or on
    /// top of other things that do: a block on a block in a bowl is in the bowl.
    pub fn on(&self, a: &str, b: &str) -> bool {
        if self.is_location(b) {
            return self
                .base_location(a)
                .is_some_and(|l| l.eq_ignore_ascii_case(b));
        }
        let mut cur = a.to_string();
        for _ in 0..=self.objects.len() {
            let Some(o) = self.object(&cur) else {
                return false;
            };
            match &o.support {
                Support::Object(x) | Support::Inside(x) if x.eq_ignore_ascii_case(b) => {
                    return true;
                }
                Support::Object(x) | Support::Inside(x) => cur = x.clone(),
                _ => return false,
            }
        }
        false
    }

    /// The objects form a single tower (each on the next), in any order.
    pub fn stacked(&self, names: &[String]) -> bool {
        if names.len() < 2 {
            return !names.is_empty();
        }
        let in_set = |n: &str| names.iter().any(|m| m.eq_ignore_ascii_case(n));
        let mut bottoms = 0;
        for n in names {
            match self.object(n).map(|o| &o.support) {
                Some(Support::Object(b)) if in_set(b) => {}
                Some(_) => bottoms += 1,
                None => return false,
            }
        }
        // Exactly one bottom and no object carrying two of the set makes one chain.
        bottoms == 1
            && names
                .iter()
                .all(|n| self.above(n).filter(|o| in_set(&o.info.name)).count() <= 1)
    }

    /// The lowest of a set of objects (one not resting on another of the set).
    pub fn bottom(&self, names: &[String]) -> Option<String> {
        let in_set = |n: &str| names.iter().any(|m| m.eq_ignore_ascii_case(n));
        names
            .iter()
            .find(|n| !matches!(self.object(n).map(|o| &o.support), Some(Support::Object(b)) if in_set(b)))
            .cloned()
    }

    /// Scene objects of a kind.
    pub fn of_kind(&self, kind: &str) -> Vec<Value> {
        self.objects
            .iter()
            .filter(|o| o.info.kind.as_deref() == Some(kind))
            .map(|o| Value::Obj(o.info.name.clone()))
            .collect()
    }

    /// Names of objects that a top-down camera sees: not covered by a block-like object.
    pub fn uncovered(&self) -> Vec<String> {
        self.objects
            .iter()
            .filter(|o| o.support != Support::Held)
            .filter(|o| {
                let container = o
                    .info
                    .kind
                    .as_ref()
                    .and_then(|k| self.vocab.kinds.get(k))
                    .and_then(|k| k.shape)
                    .is_some_and(|s| {
                        matches!(
                            s,
                            crate::spec::types::Shape::Bowl | crate::spec::types::Shape::Plate
                        )
                    });
                container || self.above(&o.info.name).next().is_none()
            })
            .map(|o| o.info.name.clone())
            .collect()
    }

    /// Objects at the robot's location, not the one it holds and not inside closed drawers (kitchen scene feedback).
    pub fn at_robot(&self) -> Vec<String> {
        let Some(here) = &self.robot else {
            return vec![];
        };
        self.objects
            .iter()
            .filter(|o| o.support != Support::Held)
            .filter(|o| !matches!(&o.support, Support::Inside(d) if !self.open.contains(d)))
            .filter(|o| {
                self.base_location(&o.info.name)
                    .is_some_and(|l| l.eq_ignore_ascii_case(here))
            })
            .map(|o| o.info.name.clone())
            .collect()
    }
}

fn names_of(v: &Value) -> Option<Vec<String>> {
    v.as_list().map(|l| {
        l.iter()
            .filter_map(|x| x.as_name().map(str::to_string))
            .collect()
    })
}

/// A world read without being changed, as an expression scope (a search
/// evaluates its goal on thousands of states; none needs a copy).
pub struct Reading<'a>(pub &'a World);

impl Scope for Reading<'_> {
    fn var(&self, name: &str) -> Option<Value> {
        self.0.var(name)
    }
    fn call(&mut self, name: &str, args: &[Value]) -> Option<Result<Value, String>> {
        self.0.call_pure(name, args)
    }
}

impl Scope for World {
    fn var(&self, name: &str) -> Option<Value> {
        World::var(self, name)
    }
    fn call(&mut self, name: &str, args: &[Value]) -> Option<Result<Value, String>> {
        self.call_pure(name, args)
    }
}

impl World {
    /// The shape of an object's kind, if it has one.
    pub fn shape(&self, name: &str) -> Option<crate::spec::types::Shape> {
        let o = self.vocab.objects.get(name)?;
        self.vocab.kinds.get(o.kind.as_ref()?)?.shape
    }

    /// True for bowls and plates: things go in or on them (and what is in
    /// or on them can be seen), and they are not picked.
    pub fn is_container(&self, name: &str) -> bool {
        use crate::spec::types::Shape;
        matches!(self.shape(name), Some(Shape::Bowl | Shape::Plate))
    }

    /// The value of a name of the world's scope.
    pub fn var(&self, name: &str) -> Option<Value> {
        if let Some(v) = self.names.get(name) {
            return Some(v.clone());
        }
        match name {
            "objects" => Some(Value::List(
                self.objects
                    .iter()
                    .map(|o| Value::Obj(o.info.name.clone()))
                    .collect(),
            )),
            "locations" => Some(Value::List(
                self.vocab
                    .locations
                    .keys()
                    .map(|l| Value::Loc(l.clone()))
                    .collect(),
            )),
            "held" => Some(self.held.clone().map(Value::Obj).unwrap_or(Value::None)),
            "robot" => Some(self.robot.clone().map(Value::Loc).unwrap_or(Value::None)),
            _ => self
                .vocab
                .kinds
                .keys()
                .find(|k| Vocab::plural(k) == name)
                .map(|k| Value::List(self.of_kind(k))),
        }
    }

    /// The scene object a name the planner wrote refers to (see
    /// [`resolve_name`](super::resolve_name)).
    pub fn resolve_object(&self, name: &str) -> Option<&str> {
        super::resolve_name(name, self.objects.iter().map(|o| o.info.name.as_str()))
    }

    /// A sub-goal sentence's relation `pred(a, b)` holds: `on`, `in`, `at`
    /// or a predicate of the env (false when it cannot be evaluated).
    pub fn relation_holds(&self, pred: &str, a: &str, b: &str) -> bool {
        let arg = |n: &str| match self.is_location(n) {
            true => Value::Loc(n.to_string()),
            false => Value::Obj(n.to_string()),
        };
        match pred {
            "at" => self
                .base_location(a)
                .is_some_and(|l| l.eq_ignore_ascii_case(b)),
            "on" | "in" => self.on(a, b),
            _ => matches!(self.call_pure(pred, &[arg(a), arg(b)]), Some(Ok(v)) if v.truthy()),
        }
    }

    /// A world function (none of them changes the world).
    pub fn call_pure(&self, name: &str, args: &[Value]) -> Option<Result<Value, String>> {
        let n = |i: usize| args.get(i).and_then(|v| v.as_name()).unwrap_or("");
        Some(Ok(match (name, args.len()) {
            ("on" | "in", 2) => Value::Bool(self.on(n(0), n(1))),
            ("at", 2) => Value::Bool(
                self.base_location(n(0))
                    .is_some_and(|l| l.eq_ignore_ascii_case(n(1))),
            ),
            ("stacked", 1) => match names_of(&args[0]) {
                Some(list) => Value::Bool(self.stacked(&list)),
                None => {
                    return Some(Err(format!(
                        "stacked() needs a list, found {}",
                        args[0].type_name()
                    )));
                }
            },
            ("bottom", 1) => match names_of(&args[0]) {
                Some(list) => self.bottom(&list).map(Value::Obj).unwrap_or(Value::None),
                None => {
                    return Some(Err(format!(
                        "bottom() needs a list, found {}",
                        args[0].type_name()
                    )));
                }
            },
            ("is", 2) => Value::Bool(
                self.vocab
                    .objects
                    .get(n(0))
                    .is_some_and(|o| o.categories.iter().any(|c| c.eq_ignore_ascii_case(n(1)))),
            ),
            ("color", 1) => self
                .vocab
                .objects
                .get(n(0))
                .and_then(|o| o.color.clone())
                .map(Value::Str)
                .unwrap_or(Value::None),
            ("kind", 1) => self
                .vocab
                .objects
                .get(n(0))
                .and_then(|o| o.kind.clone())
                .map(Value::Str)
                .unwrap_or(Value::None),
            ("location_of", 1) => self
                .base_location(n(0))
                .map(Value::Loc)
                .unwrap_or(Value::None),
            ("open", 1) => Value::Bool(self.open.iter().any(|d| d.eq_ignore_ascii_case(n(0)))),
            ("tagged", 1) => Value::List(
                self.vocab
                    .locations
                    .iter()
                    .filter(|(_, l)| l.tags.iter().any(|t| t == n(0)))
                    .map(|(k, _)| Value::Loc(k.clone()))
                    .collect(),
            ),
            (kind, 1) if self.vocab.kinds.get(kind).is_some_and(|k| k.colored) => {
                let obj = format!("{} {kind}", n(0));
                if self.vocab.objects.contains_key(&obj) {
                    Value::Obj(obj)
                } else {
                    Value::None
                }
            }
            (a, 1) if self.vocab.attributes.iter().any(|x| x == a) => self
                .vocab
                .objects
                .get(n(0))
                .and_then(|o| o.attributes.iter().find(|(b, _)| b == a))
                .map_or(Value::None, |(_, x)| Value::Int(*x)),
            (f, n)
                if self
                    .vocab
                    .numbers
                    .get(f)
                    .is_some_and(|d| d.params.len() == n) =>
            {
                let names: Vec<&str> = args.iter().map(|a| a.as_name().unwrap_or("")).collect();
                self.number(f, &names).map_or(Value::None, Value::Int)
            }
            (f, n) if self.vocab.facts.get(f).is_some_and(|p| p.len() == n) => {
                let names: Vec<&str> = args.iter().map(|a| a.as_name().unwrap_or("")).collect();
                Value::Bool(self.fact(f, &names))
            }
            _ => return self.predicate(name, args),
        }))
    }

    /// An env-defined predicate or derived function, evaluated on this
    /// world with its parameters bound (`None`: none of that name and
    /// arity); a function's value must be of its declared type.
    /// Within one outermost call, each predicate and arguments is
    /// evaluated once (predicates that fan out into the same calls stay
    /// linear), at most [`MAX_PREDICATE_CALLS`] calls are made and at
    /// most [`MAX_PREDICATE_DEPTH`] are open at once.
    fn predicate(&self, name: &str, args: &[Value]) -> Option<Result<Value, String>> {
        let p = self.vocab.defined(name, args.len())?;
        let key = format!("{name}{args:?}");
        let entered = PREDICATE_CALLS.with_borrow_mut(|c| c.enter(&key, name));
        if let Some(known) = entered {
            return Some(known);
        }
        let locals: Vec<(String, Value)> = p
            .params
            .iter()
            .map(|(n, _)| n.clone())
            .zip(args.iter().cloned())
            .collect();
        let v = crate::lang::evaluator::eval_with(&p.body, &mut Reading(self), &locals)
            .map_err(|e| e.message)
            .and_then(|v| p.result(v))
            .map_err(|e| format!("in {} `{name}`: {e}", p.what()));
        PREDICATE_CALLS.with_borrow_mut(|c| c.leave(key, &v));
        Some(v)
    }
}

/// The most predicate calls one outermost predicate call may make.
pub const MAX_PREDICATE_CALLS: u64 = 1_000_000;
/// The most predicate calls open at once (a check refuses recursion; this
/// bounds what a definition nests).
pub const MAX_PREDICATE_DEPTH: usize = 256;

thread_local! {
    static PREDICATE_CALLS: std::cell::RefCell<PredicateCalls> = Default::default();
}

/// The predicate calls of the outermost call in progress on this thread:
/// what each gave (the world does not change while it runs), how many were
/// made, how deep they are.
#[derive(Default)]
struct PredicateCalls {
    depth: usize,
    calls: u64,
    known: std::collections::HashMap<String, Result<Value, String>>,
}

impl PredicateCalls {
    /// Starts a call: `Some` when its value is known already or a bound is
    /// reached, else `None` (evaluate it, then [`PredicateCalls::leave`]).
    fn enter(&mut self, key: &str, name: &str) -> Option<Result<Value, String>> {
        if let Some(v) = self.known.get(key) {
            return Some(v.clone());
        }
        self.calls += 1;
        if self.calls > MAX_PREDICATE_CALLS {
            return Some(Err(format!(
                "predicate `{name}` needs more than {MAX_PREDICATE_CALLS} predicate calls to evaluate"
            )));
        }
        if self.depth >= MAX_PREDICATE_DEPTH {
            return Some(Err(format!(
                "predicate `{name}` nests more than {MAX_PREDICATE_DEPTH} predicate calls"
            )));
        }
        self.depth += 1;
        None
    }

    fn leave(&mut self, key: String, v: &Result<Value, String>) {
        self.depth = self.depth.saturating_sub(1);
        if self.depth == 0 {
            self.known.clear();
            self.calls = 0;
        } else {
            self.known.insert(key, v.clone());
        }
    }
}

/// What a perception model remembers between observations.
#[derive(Clone, Debug, Default)]
pub struct Memory {
    /// Every object reported so far, in first-seen order.
    pub seen: Vec<String>,
}

impl Memory {
    /// Records a detection and returns (visible, occluded): occluded objects
    /// were seen before and are not visible now.
    pub fn observe(&mut self, visible: Vec<String>) -> (Vec<String>, Vec<String>) {
        for v in &visible {
            if !self.seen.contains(v) {
                self.seen.push(v.clone());
            }
        }
        let occluded = self
            .seen
            .iter()
            .filter(|s| !visible.contains(s))
            .cloned()
            .collect();
        (visible, occluded)
    }
}

/// Fields of a tabletop `objects` event from a list of visible objects.
pub fn object_fields(
    world: &World,
    visible: &[String],
    occluded: &[String],
) -> serde_json::Map<String, serde_json::Value> {
    let mut data = serde_json::Map::new();
    data.insert(
        "objects".into(),
        visible
            .iter()
            .chain(occluded)
            .cloned()
            .collect::<Vec<_>>()
            .into(),
    );
    data.insert("visible".into(), visible.to_vec().into());
    data.insert("occluded".into(), occluded.to_vec().into());
    for (kind, spec) in &world.vocab.kinds {
        let of_kind: Vec<&ObjInfo> = visible
            .iter()
            .filter_map(|v| world.vocab.objects.get(v).map(|o| o.as_ref()))
            .filter(|o| o.kind.as_deref() == Some(kind))
            .collect();
        let items: Vec<String> = if spec.colored {
            of_kind.iter().filter_map(|o| o.color.clone()).collect()
        } else {
            of_kind.iter().map(|o| o.name.clone()).collect()
        };
        data.insert(Vocab::plural(kind), items.into());
    }
    data
}
