//! A declared model grounded for search. The world of one planning call
//! becomes a compact state -- one value per variable: what each object rests
//! on, what the gripper holds, where the robot is, each open-able thing and
//! each fact that can change -- and every skill becomes the ground actions
//! reachable from the start (`ground.rs`), each with a precondition and
//! effects compiled from the model's expressions (`compile.rs`). Successors
//! are a copy of the parent's few hundred bytes with a small delta; the
//! derived relations (`on` through towers, `location_of`, `stacked`,
//! `bottom`) are read off the state as `World` reads them, and whatever the
//! compiler cannot express stays an expression evaluated on a `World` made
//! from the state (exact, only slower). `relaxed.rs` is the delete-relaxation
//! heuristic on the same task, `search.rs` the searches.

mod compile;
mod ground;
pub mod relaxed;
pub mod search;

pub use ground::{BuildError, Limits, build};

use crate::env::world::{Reading, Support, World};
use crate::lang::effect::Rel;
use crate::lang::evaluator::{self, Value};
use crate::lang::expr::Expr;
use std::collections::HashMap;
use std::sync::Arc;

/// An interned name (compared without ASCII case, as the world compares names).
pub type Name = u32;
/// A scene object, by its index in the world's objects.
pub type Obj = u32;

/// Names interned without case.
#[derive(Clone, Debug, Default)]
pub struct Names {
    ids: HashMap<String, Name>,
    text: Vec<String>,
}

impl Names {
    /// The id of a name, interning it (the first spelling is kept).
    pub fn intern(&mut self, s: &str) -> Name {
        let key = s.to_ascii_lowercase();
        if let Some(&id) = self.ids.get(&key) {
            return id;
        }
        let id = self.text.len() as Name;
        self.text.push(s.to_string());
        self.ids.insert(key, id);
        id
    }

    /// The id of a name, if it was interned.
    pub fn get(&self, s: &str) -> Option<Name> {
        self.ids.get(&s.to_ascii_lowercase()).copied()
    }

    /// How many names are interned (ids are `0..len`).
    pub fn len(&self) -> usize {
        self.text.len()
    }

    /// Whether no name is interned.
    pub fn is_empty(&self) -> bool {
        self.text.is_empty()
    }

    /// A name's text.
    pub fn text(&self, n: Name) -> &str {
        &self.text[n as usize]
    }
}

/// What an object rests on, with interned names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sup {
    Table,
    Held,
    Location(Name),
    Object(Name),
    Inside(Name),
}

/// What a state variable is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum VarKind {
    /// What object `Obj` rests on (values: indices into `Task::sups`).
    Sup(Obj),
    /// The held object (0: none, else name + 1).
    Held,
    /// Where the robot is (0: none, else name + 1).
    Robot,
    /// Whether a container or drawer is open (0 or 1).
    Open(Name),
    /// Whether a declared fact holds (0 or 1): name and arguments.
    Fact(String, Vec<Name>),
    /// A declared number's value less the low end of its range: name and
    /// arguments.
    Num(String, Vec<Name>),
}

/// A condition that cannot be evaluated on a state (an opaque expression
/// failed), or an effect that cannot happen in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fails;

/// A condition on a state, compiled from an expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Cond {
    True,
    False,
    /// Variable == value.
    Is(u32, u32),
    /// `on(a, b)` for a `b` that is not a location: `a` rests on or in
    /// `b`, directly or through other objects.
    On(Obj, Name),
    /// `base_location(a) == l`.
    AtLoc(Obj, Name),
    /// `a` is at no location.
    NoLoc(Obj),
    /// `stacked(list)`.
    Stacked(Arc<List>),
    /// `bottom(list)` is item `i` (`None`: no item is).
    Bottom(Arc<List>, Option<usize>),
    /// Two sources have the same value (`location_of(o) == robot`).
    Same(Src, Src),
    Not(Box<Cond>),
    And(Vec<Cond>),
    Or(Vec<Cond>),
    /// What the compiler does not express: the expression, evaluated on a
    /// world made from the state, with these names bound.
    Opaque(Arc<(Expr, Vec<(String, Value)>)>),
}

/// A list of names as `stacked` and `bottom` read it.
#[derive(Clone, Debug, PartialEq)]
pub struct List {
    /// The items as written.
    pub items: Vec<String>,
    /// Their ids.
    pub names: Vec<Name>,
    /// The scene object each names, if any.
    pub objs: Vec<Option<Obj>>,
}

/// Where a value comes from in a state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Src {
    Held,
    Robot,
    /// `location_of(o)`.
    LocationOf(Obj),
}

/// A value during compilation: known, read from the state, one of a few
/// cases (each with the condition under which it is the value; exactly one
/// holds), a condition, or an error whatever the state.
#[derive(Clone, Debug, PartialEq)]
pub enum Val {
    Static(Value),
    Src(Src),
    Cases(Vec<(Value, Cond)>),
    Bool(Cond),
    Error,
}

/// One effect, compiled.
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    Hold(Val),
    Put(Val, Rel, Val),
    RobotAt(Val),
    Open(Val, bool),
    Fact(String, Vec<Val>, bool),
    /// `set n(args) to value`.
    Num(String, Vec<Val>, Val),
    When(Cond, Box<Op>),
    /// An effect that fails in every state (its condition cannot be evaluated).
    Fail,
}

/// A ground action.
#[derive(Clone, Debug)]
pub struct GroundAction {
    /// The skill.
    pub skill: String,
    /// Argument name -> the name of its value.
    pub args: Vec<(String, String)>,
    /// The precondition's conjuncts.
    pub pre: Vec<Cond>,
    /// The effects, applied in order.
    pub ops: Vec<Op>,
    /// For the heuristic: what the effects can make true, each under a
    /// condition on the state before the action.
    pub adds: Vec<(Cond, Vec<(u32, u32)>)>,
}

/// A grounded planning task.
pub struct Task {
    pub names: Names,
    /// Scene objects, in the world's order: their names.
    pub objects: Vec<Name>,
    obj_of: HashMap<Name, Obj>,
    /// Vocabulary locations.
    locations: Vec<Name>,
    is_location: Vec<bool>,
    /// Drawer -> the (first) location that has it.
    drawer_location: HashMap<Name, Name>,
    /// Every name `location_of` can give.
    pub location_universe: Vec<Name>,
    /// What the gripper can hold, where the robot can be (sorted).
    pub held_names: Vec<Name>,
    pub robot_names: Vec<Name>,
    /// Interned support values.
    pub sups: Vec<Sup>,
    sup_id: HashMap<Sup, u32>,
    pub vars: Vec<VarKind>,
    var_of: HashMap<VarKind, u32>,
    pub actions: Vec<GroundAction>,
    /// The goal's conjuncts.
    pub goal: Vec<Cond>,
    /// The values each variable can take (the start's and what the ground
    /// actions can set).
    pub domains: Vec<Vec<u32>>,
    /// The start state.
    pub start: Vec<u32>,
    /// The relaxed plan ranks equally cheap supporters across skills (the
    /// env's `planning: {ties: across_skills}`).
    pub ties_across_skills: bool,
    /// The world the state came from (what opaque expressions are read on).
    world: World,
    /// What no effect of the model changes.
    rigid: compile::Rigid,
}

impl std::hash::Hash for VarKind {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        std::mem::discriminant(self).hash(h);
        match self {
            VarKind::Sup(o) => o.hash(h),
            VarKind::Open(n) => n.hash(h),
            VarKind::Fact(f, a) | VarKind::Num(f, a) => (f, a).hash(h),
            VarKind::Held | VarKind::Robot => {}
        }
    }
}

/// The conjunction of conditions, simplified as the compiler does.
pub fn and_conds(items: Vec<Cond>) -> Cond {
    compile::and(items)
}

/// The held-object variable of a task with `n` objects.
pub const fn held_var(n: usize) -> u32 {
    n as u32
}

impl Task {
    /// A task over a world's objects and vocabulary, with no actions yet.
    fn new(world: &World) -> Task {
        let mut names = Names::default();
        let objects: Vec<Name> = world
            .objects
            .iter()
            .map(|o| names.intern(&o.info.name))
            .collect();
        let mut obj_of = HashMap::new();
        for (i, n) in objects.iter().enumerate() {
            obj_of.entry(*n).or_insert(i as Obj);
        }
        let locations: Vec<Name> = world
            .vocab
            .locations
            .keys()
            .map(|l| names.intern(l))
            .collect();
        let mut drawer_location = HashMap::new();
        for (l, spec) in &world.vocab.locations {
            let lid = names.intern(l);
            for d in &spec.drawers {
                let did = names.intern(d);
                drawer_location.entry(did).or_insert(lid);
            }
        }
        let mut t = Task {
            names,
            objects,
            obj_of,
            locations,
            is_location: vec![],
            drawer_location,
            location_universe: vec![],
            held_names: vec![],
            robot_names: vec![],
            sups: vec![],
            sup_id: HashMap::new(),
            vars: vec![],
            var_of: HashMap::new(),
            actions: vec![],
            goal: vec![],
            domains: vec![],
            start: vec![],
            ties_across_skills: false,
            world: world.clone(),
            rigid: compile::Rigid::default(),
        };
        for i in 0..t.objects.len() {
            t.var(VarKind::Sup(i as Obj));
        }
        t.var(VarKind::Held);
        t.var(VarKind::Robot);
        t.sup(Sup::Held);
        // Every name location_of can give: the vocabulary's locations, the
        // start's other places and where the robot starts.
        let mut universe = t.locations.clone();
        let odd: Vec<String> = world
            .objects
            .iter()
            .filter_map(|o| match &o.support {
                Support::Location(l) => Some(l.clone()),
                _ => None,
            })
            .chain(world.robot.clone())
            .collect();
        for l in odd {
            let id = t.names.intern(&l);
            if !universe.contains(&id) {
                universe.push(id);
            }
        }
        t.location_universe = universe;
        let mut held: Vec<Name> = t.objects.clone();
        held.extend(world.held.as_ref().map(|h| t.names.intern(h)));
        held.sort_unstable();
        held.dedup();
        t.held_names = held;
        let mut robot: Vec<Name> = t.locations.clone();
        robot.extend(world.robot.as_ref().map(|r| t.names.intern(r)));
        robot.sort_unstable();
        robot.dedup();
        t.robot_names = robot;
        t.refresh_locations();
        t
    }

    /// The cases of a source's value: each value with its condition.
    pub fn src_cases(&self, s: Src) -> Vec<(Value, Cond)> {
        let text = |n: Name| self.names.text(n).to_string();
        match s {
            Src::Held => std::iter::once((Value::None, Cond::Is(self.held(), 0)))
                .chain(
                    self.held_names
                        .iter()
                        .map(|&n| (Value::Obj(text(n)), Cond::Is(self.held(), n + 1))),
                )
                .collect(),
            Src::Robot => std::iter::once((Value::None, Cond::Is(self.robot(), 0)))
                .chain(
                    self.robot_names
                        .iter()
                        .map(|&n| (Value::Loc(text(n)), Cond::Is(self.robot(), n + 1))),
                )
                .collect(),
            Src::LocationOf(o) => std::iter::once((Value::None, Cond::NoLoc(o)))
                .chain(
                    self.location_universe
                        .iter()
                        .map(|&l| (Value::Loc(text(l)), Cond::AtLoc(o, l))),
                )
                .collect(),
        }
    }

    /// How many cases a source has.
    pub fn src_count(&self, s: Src) -> usize {
        1 + match s {
            Src::Held => self.held_names.len(),
            Src::Robot => self.robot_names.len(),
            Src::LocationOf(_) => self.location_universe.len(),
        }
    }

    /// A source's value equals a fixed value, as a condition.
    pub fn src_eq(&self, s: Src, y: &Value) -> Cond {
        let name = y.as_name().and_then(|n| self.names.get(n));
        match (s, y) {
            (Src::Held, Value::None) => Cond::Is(self.held(), 0),
            (Src::Robot, Value::None) => Cond::Is(self.robot(), 0),
            (Src::LocationOf(o), Value::None) => Cond::NoLoc(o),
            (Src::Held, _) => match name {
                Some(n) if self.held_names.binary_search(&n).is_ok() => {
                    Cond::Is(self.held(), n + 1)
                }
                _ => Cond::False,
            },
            (Src::Robot, _) => match name {
                Some(n) if self.robot_names.binary_search(&n).is_ok() => {
                    Cond::Is(self.robot(), n + 1)
                }
                _ => Cond::False,
            },
            (Src::LocationOf(o), _) => match name {
                Some(n) if self.location_universe.contains(&n) => Cond::AtLoc(o, n),
                _ => Cond::False,
            },
        }
    }

    /// `Same(a, b)` spelled out over the cases of the smaller source.
    pub fn same_cases(&self, a: Src, b: Src) -> Cond {
        let (a, b) = if self.src_count(a) <= self.src_count(b) {
            (a, b)
        } else {
            (b, a)
        };
        compile::or(
            self.src_cases(a)
                .into_iter()
                .map(|(x, c)| compile::and(vec![c, self.src_eq(b, &x)]))
                .collect(),
        )
    }

    fn refresh_locations(&mut self) {
        self.is_location = vec![false; self.names.text.len()];
        for &l in &self.locations {
            self.is_location[l as usize] = true;
        }
    }

    /// Interns a name (keeping the location table in step).
    fn intern(&mut self, s: &str) -> Name {
        let n = self.names.intern(s);
        if n as usize >= self.is_location.len() {
            self.is_location.resize(n as usize + 1, false);
        }
        n
    }

    /// True if the name is a vocabulary location.
    pub fn is_location(&self, n: Name) -> bool {
        self.is_location.get(n as usize).copied().unwrap_or(false)
    }

    /// Each scene object's name and kind.
    pub fn world_objects(&self) -> Vec<(Name, Option<String>)> {
        self.objects
            .iter()
            .zip(&self.world.objects)
            .map(|(&n, o)| (n, o.info.kind.clone()))
            .collect()
    }

    /// The location a drawer (a name that is not a scene object) is at.
    pub fn drawer_location(&self, n: Name) -> Option<Name> {
        self.drawer_location.get(&n).copied()
    }

    /// The scene object a name names.
    pub fn obj(&self, n: Name) -> Option<Obj> {
        self.obj_of.get(&n).copied()
    }

    /// The held-object variable.
    pub fn held(&self) -> u32 {
        held_var(self.objects.len())
    }

    /// The robot's variable.
    pub fn robot(&self) -> u32 {
        self.held() + 1
    }

    /// The id of a support value, interning it.
    fn sup(&mut self, s: Sup) -> u32 {
        if let Some(&id) = self.sup_id.get(&s) {
            return id;
        }
        let id = self.sups.len() as u32;
        self.sups.push(s);
        self.sup_id.insert(s, id);
        id
    }

    /// The id of a support value, if interned.
    pub fn sup_of(&self, s: Sup) -> Option<u32> {
        self.sup_id.get(&s).copied()
    }

    /// The id of a variable, interning it.
    fn var(&mut self, v: VarKind) -> u32 {
        if let Some(&id) = self.var_of.get(&v) {
            return id;
        }
        let id = self.vars.len() as u32;
        self.vars.push(v.clone());
        self.var_of.insert(v, id);
        id
    }

    /// The id of a variable, if interned.
    pub fn var_of(&self, v: &VarKind) -> Option<u32> {
        self.var_of.get(v).copied()
    }

    /// A world's state (interning what it names).
    fn state_of(&mut self, w: &World) -> Vec<u32> {
        let mut s = vec![0; self.vars.len()];
        for (i, o) in w.objects.iter().enumerate().take(self.objects.len()) {
            let sup = self.support(&o.support);
            s[i] = self.sup(sup);
        }
        let held = self.held() as usize;
        s[held] = w.held.as_ref().map_or(0, |h| self.intern(h) + 1);
        let robot = self.robot() as usize;
        s[robot] = w.robot.as_ref().map_or(0, |r| self.intern(r) + 1);
        for x in w.open.clone() {
            let n = self.intern(&x);
            let v = self.var(VarKind::Open(n)) as usize;
            if v >= s.len() {
                s.resize(v + 1, 0);
            }
            s[v] = 1;
        }
        for (f, args) in w.facts.clone() {
            let args = args.iter().map(|a| self.intern(a)).collect();
            let v = self.var(VarKind::Fact(f, args)) as usize;
            if v >= s.len() {
                s.resize(v + 1, 0);
            }
            s[v] = 1;
        }
        for (f, args, x) in w.numbers.clone() {
            let Some(lo) = self.world.vocab.numbers.get(&f).map(|d| d.lo) else {
                continue;
            };
            let args = args.iter().map(|a| self.intern(a)).collect();
            let v = self.var(VarKind::Num(f, args)) as usize;
            if v >= s.len() {
                s.resize(v + 1, 0);
            }
            s[v] = u32::try_from(x - lo).unwrap_or(0);
        }
        s
    }

    /// The low end of a declared number's range.
    pub fn number_lo(&self, name: &str) -> Option<i64> {
        self.world.vocab.numbers.get(name).map(|d| d.lo)
    }

    /// A declared number's value as a state value (`None`: outside its range).
    pub fn number_index(&self, name: &str, x: i64) -> Option<u32> {
        let d = self.world.vocab.numbers.get(name)?;
        (d.lo..=d.hi)
            .contains(&x)
            .then(|| u32::try_from(x - d.lo).ok())
            .flatten()
    }

    fn support(&mut self, s: &Support) -> Sup {
        match s {
            Support::Table => Sup::Table,
            Support::Held => Sup::Held,
            Support::Location(l) => Sup::Location(self.intern(l)),
            Support::Object(o) => Sup::Object(self.intern(o)),
            Support::Inside(o) => Sup::Inside(self.intern(o)),
        }
    }

    /// The world a state stands for (the start's, with the state's supports,
    /// gripper, robot, open things and facts).
    pub fn world(&self, s: &[u32]) -> World {
        let mut w = self.world.clone();
        let text = |n: Name| self.names.text(n).to_string();
        for (i, o) in w.objects.iter_mut().enumerate() {
            o.support = match self.sups[s[i] as usize] {
                Sup::Table => Support::Table,
                Sup::Held => Support::Held,
                Sup::Location(l) => Support::Location(text(l)),
                Sup::Object(x) => Support::Object(text(x)),
                Sup::Inside(x) => Support::Inside(text(x)),
            };
        }
        let name = |v: u32| (v > 0).then(|| text(v - 1));
        w.held = name(s[self.held() as usize]);
        w.robot = name(s[self.robot() as usize]);
        w.open.clear();
        w.facts.clear();
        w.numbers.clear();
        for (v, kind) in self.vars.iter().enumerate() {
            if let VarKind::Num(f, args) = kind {
                let x = s.get(v).copied().unwrap_or(0);
                if x != 0
                    && let Some(lo) = self.number_lo(f)
                {
                    w.numbers.push((
                        f.clone(),
                        args.iter().map(|a| text(*a)).collect(),
                        lo + i64::from(x),
                    ));
                }
                continue;
            }
            if s.get(v) != Some(&1) {
                continue;
            }
            match kind {
                VarKind::Open(n) => w.open.push(text(*n)),
                VarKind::Fact(f, args) => w
                    .facts
                    .push((f.clone(), args.iter().map(|a| text(*a)).collect())),
                _ => {}
            }
        }
        w.open.sort();
        w.facts.sort();
        w.numbers.sort();
        w
    }

    // ------------------------------------------------------------ reading

    /// The location an object ultimately rests at (`World::base_location`).
    pub fn base_location(&self, s: &[u32], o: Obj) -> Option<Name> {
        let mut cur = o;
        for _ in 0..=self.objects.len() {
            match self.sups[s[cur as usize] as usize] {
                Sup::Location(l) => return Some(l),
                Sup::Object(b) | Sup::Inside(b) => match self.obj(b) {
                    Some(c) => cur = c,
                    None => return self.drawer_location.get(&b).copied(),
                },
                Sup::Held => {
                    let r = s[self.robot() as usize];
                    return (r > 0).then(|| r - 1);
                }
                Sup::Table => return None,
            }
        }
        None
    }

    /// `a` rests on or in `b` (not a location), directly or through others.
    pub fn on(&self, s: &[u32], a: Obj, b: Name) -> bool {
        let mut cur = a;
        for _ in 0..=self.objects.len() {
            match self.sups[s[cur as usize] as usize] {
                Sup::Object(x) | Sup::Inside(x) if x == b => return true,
                Sup::Object(x) | Sup::Inside(x) => match self.obj(x) {
                    Some(c) => cur = c,
                    None => return false,
                },
                _ => return false,
            }
        }
        false
    }

    fn in_list(l: &List, n: Name) -> bool {
        l.names.contains(&n)
    }

    /// `World::stacked`.
    pub fn stacked(&self, s: &[u32], l: &List) -> bool {
        if l.items.len() < 2 {
            return !l.items.is_empty();
        }
        let mut bottoms = 0;
        for o in &l.objs {
            let Some(o) = o else { return false };
            match self.sups[s[*o as usize] as usize] {
                Sup::Object(b) if Self::in_list(l, b) => {}
                _ => bottoms += 1,
            }
        }
        if bottoms != 1 {
            return false;
        }
        // No item has two of the list's objects on or in it (each object
        // counted once, however often it is listed).
        let under = |o: Obj| match self.sups[s[o as usize] as usize] {
            Sup::Object(b) | Sup::Inside(b) if Self::in_list(l, b) => Some(b),
            _ => None,
        };
        let objs = || l.objs.iter().flatten().copied();
        objs().enumerate().all(|(i, o)| {
            under(o).is_none_or(|b| !objs().take(i).any(|p| p != o && under(p) == Some(b)))
        })
    }

    /// `World::bottom`: the index of the first item not resting on another.
    pub fn bottom(&self, s: &[u32], l: &List) -> Option<usize> {
        l.objs.iter().position(|o| match o {
            Some(o) => !matches!(self.sups[s[*o as usize] as usize],
                Sup::Object(b) if Self::in_list(l, b)),
            None => true,
        })
    }

    /// Whether a condition holds (`Err`: an opaque expression failed).
    pub fn holds(&self, c: &Cond, s: &[u32]) -> Result<bool, Fails> {
        Ok(match c {
            Cond::True => true,
            Cond::False => false,
            Cond::Is(v, x) => s[*v as usize] == *x,
            Cond::On(a, b) => self.on(s, *a, *b),
            Cond::AtLoc(a, l) => self.base_location(s, *a) == Some(*l),
            Cond::NoLoc(a) => self.base_location(s, *a).is_none(),
            Cond::Stacked(l) => self.stacked(s, l),
            Cond::Bottom(l, i) => self.bottom(s, l) == *i,
            Cond::Same(a, b) => self.read(*a, s).same(&self.read(*b, s)),
            Cond::Not(c) => !self.holds(c, s)?,
            Cond::And(items) => {
                for c in items {
                    if !self.holds(c, s)? {
                        return Ok(false);
                    }
                }
                true
            }
            Cond::Or(items) => {
                for c in items {
                    if self.holds(c, s)? {
                        return Ok(true);
                    }
                }
                false
            }
            Cond::Opaque(x) => {
                let w = self.world(s);
                evaluator::eval_with(&x.0, &mut Reading(&w), &x.1)
                    .map_err(|_| Fails)?
                    .truthy()
            }
        })
    }

    /// Whether every conjunct holds (an error counts as false).
    pub fn all_hold(&self, cs: &[Cond], s: &[u32]) -> bool {
        cs.iter().all(|c| self.holds(c, s) == Ok(true))
    }

    /// A value in a state.
    fn value(&self, v: &Val, s: &[u32]) -> Result<Value, Fails> {
        Ok(match v {
            Val::Static(x) => x.clone(),
            Val::Src(src) => self.read(*src, s),
            Val::Cases(cases) => {
                for (x, c) in cases {
                    if self.holds(c, s)? {
                        return Ok(x.clone());
                    }
                }
                return Err(Fails);
            }
            Val::Bool(c) => Value::Bool(self.holds(c, s)?),
            Val::Error => return Err(Fails),
        })
    }

    fn read(&self, src: Src, s: &[u32]) -> Value {
        let name = |v: u32| self.names.text(v - 1).to_string();
        match src {
            Src::Held => match s[self.held() as usize] {
                0 => Value::None,
                v => Value::Obj(name(v)),
            },
            Src::Robot => match s[self.robot() as usize] {
                0 => Value::None,
                v => Value::Loc(name(v)),
            },
            Src::LocationOf(o) => match self.base_location(s, o) {
                Some(l) => Value::Loc(self.names.text(l).to_string()),
                None => Value::None,
            },
        }
    }

    /// An effect operand's name (an error when it is not a name).
    fn name(&self, v: &Val, s: &[u32]) -> Result<Name, Fails> {
        let x = self.value(v, s)?;
        let n = x.as_name().ok_or(Fails)?;
        self.names.get(n).ok_or(Fails)
    }

    /// Applies one effect (`Err`: the action cannot happen, as `apply`
    /// fails in the env).
    pub fn apply(&self, op: &Op, s: &mut [u32]) -> Result<(), Fails> {
        let held = self.held() as usize;
        match op {
            Op::Hold(x) => {
                let o = self.name(x, s)?;
                if s[held] != 0 && s[held] != o + 1 {
                    return Err(Fails);
                }
                let obj = self.obj(o).ok_or(Fails)?;
                s[obj as usize] = self.sup_of(Sup::Held).ok_or(Fails)?;
                s[held] = self.objects[obj as usize] + 1;
            }
            Op::Put(what, rel, place) => {
                let o = self.name(what, s)?;
                let p = self.name(place, s)?;
                let sup = self.put_support(*rel, p).ok_or(Fails)?;
                if s[held] == o + 1 {
                    s[held] = 0;
                }
                let obj = self.obj(o).ok_or(Fails)?;
                s[obj as usize] = self.sup_of(sup).ok_or(Fails)?;
            }
            Op::RobotAt(l) => {
                let l = self.name(l, s)?;
                if !self.is_location(l) {
                    return Err(Fails);
                }
                s[self.robot() as usize] = l + 1;
            }
            Op::Open(x, open) => {
                let x = self.name(x, s)?;
                let v = self.var_of(&VarKind::Open(x)).ok_or(Fails)?;
                s[v as usize] = u32::from(*open);
            }
            Op::Fact(f, args, add) => {
                let args = args
                    .iter()
                    .map(|a| self.name(a, s))
                    .collect::<Result<Vec<_>, _>>()?;
                let v = self.var_of(&VarKind::Fact(f.clone(), args)).ok_or(Fails)?;
                s[v as usize] = u32::from(*add);
            }
            Op::Num(f, args, value) => {
                let args = args
                    .iter()
                    .map(|a| self.name(a, s))
                    .collect::<Result<Vec<_>, _>>()?;
                let Value::Int(x) = self.value(value, s)? else {
                    return Err(Fails);
                };
                let x = self.number_index(f, x).ok_or(Fails)?;
                let v = self.var_of(&VarKind::Num(f.clone(), args)).ok_or(Fails)?;
                s[v as usize] = x;
            }
            Op::When(c, then) => {
                if self.holds(c, s)? {
                    self.apply(then, s)?;
                }
            }
            Op::Fail => return Err(Fails),
        }
        Ok(())
    }

    /// Where `put X rel P` puts X (`None`: `at` a place that is not a location).
    pub fn put_support(&self, rel: Rel, p: Name) -> Option<Sup> {
        Some(match rel {
            _ if self.is_location(p) => Sup::Location(p),
            Rel::At => return None,
            Rel::On => Sup::Object(p),
            Rel::In => Sup::Inside(p),
        })
    }

    /// The state after an action, if its precondition holds and its
    /// effects apply.
    pub fn successor(&self, a: &GroundAction, s: &[u32]) -> Option<Vec<u32>> {
        if !self.all_hold(&a.pre, s) {
            return None;
        }
        self.after(a, s)
    }

    /// The state after an action's effects, its precondition taken as
    /// holding (the searches test it through their index); `None` when an
    /// effect cannot happen.
    pub fn after(&self, a: &GroundAction, s: &[u32]) -> Option<Vec<u32>> {
        let mut n = s.to_vec();
        for op in &a.ops {
            self.apply(op, &mut n).ok()?;
        }
        Some(n)
    }

    /// The state of another world of the same scene, if this task covers
    /// it: the same objects and task names, what no effect changes as at
    /// the start, and every value one the start could reach (then every
    /// plan from it is among this task's).
    pub fn state_for(&self, w: &World) -> Option<Vec<u32>> {
        let start = &self.world;
        if !Arc::ptr_eq(&w.vocab, &start.vocab)
            || w.objects.len() != self.objects.len()
            || w.names != start.names
        {
            return None;
        }
        let r = &self.rigid;
        let same_supports =
            w.objects.iter().zip(&start.objects).all(|(a, b)| {
                a.info.name == b.info.name && (!r.supports || a.support == b.support)
            });
        let rigid_facts = |x: &World| -> Vec<(String, Vec<String>)> {
            x.facts
                .iter()
                .filter(|(f, _)| !r.fluent_facts.contains(f))
                .cloned()
                .collect()
        };
        let rigid_numbers = |x: &World| -> Vec<(String, Vec<String>, i64)> {
            x.numbers
                .iter()
                .filter(|(f, _, _)| !r.fluent_numbers.contains(f))
                .cloned()
                .collect()
        };
        if !same_supports
            || rigid_numbers(w) != rigid_numbers(start)
            || (r.held && w.held != start.held)
            || (r.robot && w.robot != start.robot)
            || (r.open && w.open != start.open)
            || rigid_facts(w) != rigid_facts(start)
        {
            return None;
        }
        let name = |n: &str| self.names.get(n);
        let mut s = vec![0u32; self.vars.len()];
        for (i, o) in w.objects.iter().enumerate() {
            let sup = match &o.support {
                Support::Table => Sup::Table,
                Support::Held => Sup::Held,
                Support::Location(l) => Sup::Location(name(l)?),
                Support::Object(x) => Sup::Object(name(x)?),
                Support::Inside(x) => Sup::Inside(name(x)?),
            };
            s[i] = self.sup_of(sup)?;
        }
        let held = self.held() as usize;
        s[held] = match &w.held {
            Some(h) => name(h)? + 1,
            None => 0,
        };
        let robot = self.robot() as usize;
        s[robot] = match &w.robot {
            Some(x) => name(x)? + 1,
            None => 0,
        };
        for x in &w.open {
            s[self.var_of(&VarKind::Open(name(x)?))? as usize] = 1;
        }
        for (f, args) in &w.facts {
            if !r.fluent_facts.contains(f) {
                continue;
            }
            let args = args.iter().map(|a| name(a)).collect::<Option<Vec<_>>>()?;
            s[self.var_of(&VarKind::Fact(f.clone(), args))? as usize] = 1;
        }
        for (f, args, x) in &w.numbers {
            if !r.fluent_numbers.contains(f) {
                continue;
            }
            let args = args.iter().map(|a| name(a)).collect::<Option<Vec<_>>>()?;
            s[self.var_of(&VarKind::Num(f.clone(), args))? as usize] = self.number_index(f, *x)?;
        }
        s.iter()
            .zip(&self.domains)
            .all(|(x, d)| d.contains(x))
            .then_some(s)
    }

    /// Ground action `i` as the env's action.
    pub fn action(&self, i: usize) -> crate::env::Action {
        let a = &self.actions[i];
        crate::env::Action {
            skill: a.skill.clone(),
            args: a.args.iter().cloned().collect(),
        }
    }

    /// Whether the goal holds in a state.
    pub fn goal_holds(&self, s: &[u32]) -> bool {
        self.all_hold(&self.goal, s)
    }
}
