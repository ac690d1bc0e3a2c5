//! Environments: the vocabulary of an env file, the symbolic world state,
//! scene sampling, and what each backend offers to specs (feedback channels
//! and their fields, functions usable in expressions).

pub mod noise;
pub mod physics;
pub mod picture;
pub mod process;
pub mod scene;
pub mod symbolic;
pub mod tabletop;
pub mod world;

use crate::lang::evaluator::Value;
use crate::spec::types::{ArgType, Backend, EnvSpec, LocationSpec, ObjectKind};
use indexmap::IndexMap;

/// One object the vocabulary can name.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjInfo {
    /// Its name ("red block", "coke").
    pub name: String,
    /// Its kind ("block"), if any.
    pub kind: Option<String>,
    /// Its color, if any.
    pub color: Option<String>,
    /// Its categories (from the object and its kind).
    pub categories: Vec<String>,
    /// Its integer attributes (its kind's, then its own over them).
    pub attributes: Vec<(String, i64)>,
}

/// Everything an env file lets specs name.
#[derive(Clone, Debug)]
pub struct Vocab {
    pub backend: Backend,
    /// Every nameable object, in vocabulary order.
    pub objects: IndexMap<String, std::sync::Arc<ObjInfo>>,
    /// Object kinds.
    pub kinds: IndexMap<String, ObjectKind>,
    pub colors: IndexMap<String, [u8; 3]>,
    pub locations: IndexMap<String, LocationSpec>,
    /// Every category any object has.
    pub categories: Vec<String>,
    /// Every drawer of every location.
    pub drawers: Vec<String>,
    /// Every location tag.
    pub tags: Vec<String>,
    /// Feedback channels and the fields their events carry.
    pub channels: IndexMap<String, Vec<String>>,
    /// The env's own predicates and derived functions (checked by the
    /// compiler, which fills this in).
    pub predicates: Vec<Predicate>,
    /// A symbolic env's declared facts: name -> typed parameters.
    pub facts: IndexMap<String, Vec<(String, crate::spec::types::ArgType)>>,
    /// A symbolic env's bounded integers: name -> typed parameters and range.
    pub numbers: IndexMap<String, NumberDecl>,
    /// The names of the objects' integer attributes (kinds' and objects'), sorted.
    pub attributes: Vec<String>,
    /// A symbolic env's compiled skills, start, rules and channels (the
    /// compiler fills this in).
    pub symbolic: Option<std::sync::Arc<symbolic::Model>>,
}

/// A bounded integer an env file declares.
#[derive(Clone, Debug, PartialEq)]
pub struct NumberDecl {
    /// Parameters, in call order.
    pub params: Vec<(String, crate::spec::types::ArgType)>,
    /// Lowest value (where every value starts).
    pub lo: i64,
    /// Highest value.
    pub hi: i64,
}

/// A predicate or a derived function an env file defines: a named
/// condition (`returns` is `None`) or value with parameters.
#[derive(Clone, Debug)]
pub struct Predicate {
    pub name: String,
    /// Parameters, in call order.
    pub params: Vec<(String, crate::spec::types::ArgType)>,
    /// The definition, over the parameters and the world.
    pub body: crate::lang::expr::Expr,
    /// A function's type (`None`: a predicate, true or false).
    pub returns: Option<Returns>,
}

impl Predicate {
    /// The parameters as a signature's parameter kinds.
    pub fn param_kinds(&self) -> Vec<Param> {
        self.params.iter().map(|(_, t)| Param::of(*t)).collect()
    }

    /// "predicate" or "function", for messages.
    pub fn what(&self) -> &'static str {
        match self.returns {
            None => "predicate",
            Some(_) => "function",
        }
    }

    /// The value of a call from its definition's value: a predicate's
    /// truth, a function's value if it is of the declared type (else the
    /// error says what it gave).
    pub fn result(&self, v: Value) -> Result<Value, String> {
        match &self.returns {
            None => Ok(Value::Bool(v.truthy())),
            Some(r) => r.conform(v),
        }
    }
}

/// What a derived function returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Returns {
    /// One value: an integer (`int`), text (`str`), or a name of the type
    /// (`object`, `location`, ...), which may be none.
    One(crate::spec::types::ArgType),
    /// A list of names of the type (`list(object)`).
    List(crate::spec::types::ArgType),
}

impl Returns {
    /// The types a function may return, as written.
    pub const WRITTEN: &[&str] = &[
        "int",
        "str",
        "object",
        "location",
        "place",
        "drawer",
        "color",
        "list(object)",
        "list(location)",
        "list(place)",
        "list(drawer)",
        "list(color)",
    ];

    /// A `returns:` as written (`int`, `location`, `list(object)`).
    pub fn parse(s: &str) -> Option<Returns> {
        let s = s.trim();
        let name = |n: &str| {
            [
                ArgType::Int,
                ArgType::Str,
                ArgType::Object,
                ArgType::Location,
                ArgType::Place,
                ArgType::Drawer,
                ArgType::Color,
            ]
            .into_iter()
            .find(|t| t.name() == n.trim())
        };
        match s.strip_prefix("list(").and_then(|r| r.strip_suffix(')')) {
            Some(inner) => name(inner)
                .filter(|t| !matches!(t, ArgType::Int | ArgType::Str))
                .map(Returns::List),
            None => name(s).map(Returns::One),
        }
    }

    /// The type in words ("an integer", "a location", "a list of objects").
    pub fn describe(self) -> String {
        match self {
            Returns::One(ArgType::Int) => "an integer".into(),
            Returns::One(ArgType::Str) => "text".into(),
            Returns::One(t) => format!("{} {} (or none)", article(t.name()), t.name()),
            Returns::List(t) => format!("a list of {}s", t.name()),
        }
    }

    /// Whether a value of this type may be none (a name: none when there
    /// is no such thing, as `location_of(o)` is).
    pub fn may_be_none(self) -> bool {
        !matches!(self, Returns::One(ArgType::Int) | Returns::List(_))
    }

    /// The value if it is of this type, else what it is instead.
    pub fn conform(self, v: Value) -> Result<Value, String> {
        let ok = match (self, &v) {
            (Returns::One(ArgType::Int), Value::Int(_)) => true,
            (Returns::One(ArgType::Int), _) => false,
            (Returns::One(_), Value::None | Value::Str(_) | Value::Obj(_) | Value::Loc(_)) => true,
            (Returns::List(_), Value::List(_)) => true,
            _ => false,
        };
        match ok {
            true => Ok(v),
            false => Err(format!(
                "it gives {}, but it returns {}",
                v.type_name(),
                self.describe()
            )),
        }
    }
}

fn article(w: &str) -> &'static str {
    if w.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

impl Vocab {
    /// Builds the vocabulary of an env.
    pub fn new(env: &EnvSpec) -> Vocab {
        let v = &env.vocabulary;
        let mut objects = IndexMap::new();
        for (kname, kind) in &v.kinds {
            if kind.colored {
                for color in v.colors.keys() {
                    let name = format!("{color} {kname}");
                    objects.insert(
                        name.clone(),
                        std::sync::Arc::new(ObjInfo {
                            name,
                            kind: Some(kname.clone()),
                            color: Some(color.clone()),
                            categories: kind.categories.clone(),
                            attributes: kind
                                .attributes
                                .iter()
                                .map(|(k, x)| (k.clone(), *x))
                                .collect(),
                        }),
                    );
                }
            }
        }
        for (name, o) in &v.objects {
            let mut categories = o.categories.clone();
            if let Some(k) = o.kind.as_ref().and_then(|k| v.kinds.get(k)) {
                for c in &k.categories {
                    if !categories.contains(c) {
                        categories.push(c.clone());
                    }
                }
            }
            let mut attributes: Vec<(String, i64)> = o
                .kind
                .as_ref()
                .and_then(|k| v.kinds.get(k))
                .map(|k| k.attributes.iter().map(|(a, x)| (a.clone(), *x)).collect())
                .unwrap_or_default();
            for (a, x) in &o.attributes {
                match attributes.iter_mut().find(|(b, _)| b == a) {
                    Some(slot) => slot.1 = *x,
                    None => attributes.push((a.clone(), *x)),
                }
            }
            objects.insert(
                name.clone(),
                std::sync::Arc::new(ObjInfo {
                    name: name.clone(),
                    kind: o.kind.clone(),
                    color: o.color.clone(),
                    categories,
                    attributes,
                }),
            );
        }
        let mut categories: Vec<String> = vec![];
        for o in objects.values() {
            for c in &o.categories {
                if !categories.contains(c) {
                    categories.push(c.clone());
                }
            }
        }
        let drawers = v
            .locations
            .values()
            .flat_map(|l| l.drawers.iter().cloned())
            .collect();
        let mut tags: Vec<String> = vec![];
        for l in v.locations.values() {
            for t in &l.tags {
                if !tags.contains(t) {
                    tags.push(t.clone());
                }
            }
        }
        let channels = backend_channels(env, &v.kinds);
        Vocab {
            channels,
            predicates: vec![],
            facts: env
                .facts
                .iter()
                .map(|(n, p)| (n.clone(), p.iter().map(|(k, t)| (k.clone(), *t)).collect()))
                .collect(),
            attributes: {
                let mut a: Vec<String> = v
                    .kinds
                    .values()
                    .flat_map(|k| k.attributes.keys())
                    .chain(v.objects.values().flat_map(|o| o.attributes.keys()))
                    .cloned()
                    .collect();
                a.sort();
                a.dedup();
                a
            },
            numbers: env
                .numbers
                .iter()
                .map(|(n, d)| {
                    (
                        n.clone(),
                        NumberDecl {
                            params: d.params.iter().map(|(k, t)| (k.clone(), *t)).collect(),
                            lo: d.range.value[0],
                            hi: d.range.value[1],
                        },
                    )
                })
                .collect(),
            symbolic: None,
            backend: env.backend,
            objects,
            kinds: v.kinds.clone(),
            colors: v.colors.clone(),
            locations: v.locations.clone(),
            categories,
            drawers,
            tags,
        }
    }

    /// The env's predicate (a condition, not a function) of this name
    /// taking `arity` arguments.
    pub fn predicate(&self, name: &str, arity: usize) -> Option<&Predicate> {
        self.defined(name, arity).filter(|p| p.returns.is_none())
    }

    /// The env's predicate or derived function of this name taking
    /// `arity` arguments (what evaluating a call runs).
    pub fn defined(&self, name: &str, arity: usize) -> Option<&Predicate> {
        self.predicates
            .iter()
            .find(|p| p.name == name && p.params.len() == arity)
    }

    /// The plural set name for objects of a kind ("blocks" for "block").
    pub fn plural(kind: &str) -> String {
        if kind.ends_with('s') || kind.ends_with("sh") || kind.ends_with("ch") {
            format!("{kind}es")
        } else {
            format!("{kind}s")
        }
    }
}

/// What a function argument must name, for checking string literals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// Anything.
    Any,
    /// An object kind.
    Kind,
    Category,
    /// A location (or, where `Place`, an object).
    Location,
    /// An object or a location.
    Place,
    Object,
    Drawer,
    Color,
    /// A location tag.
    Tag,
}

/// What a function returns or a world name holds, for the type checker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueKind {
    /// True or false.
    Bool,
    Int,
    /// A number (integer or not).
    Num,
    /// Text that names nothing in particular.
    Text,
    /// A name of what the parameter kind names (an object, a color, ...).
    Name(Param),
    /// A list of such names.
    Names(Param),
    /// A value of the first argument's type (`sample`, `shuffle`).
    FirstArg,
    /// An item of the first argument's list (`choice`).
    ItemOfFirstArg,
}

impl Param {
    /// What a typed parameter's literals must name.
    pub fn of(t: ArgType) -> Param {
        match t {
            ArgType::Object => Param::Object,
            ArgType::Location => Param::Location,
            ArgType::Place => Param::Place,
            ArgType::Drawer => Param::Drawer,
            ArgType::Color => Param::Color,
            ArgType::Str | ArgType::Int | ArgType::Action => Param::Any,
        }
    }
}

/// A function signature: name, parameters, how many are optional, what it
/// returns. Each one has an implementation (the world's, the sampler's or
/// the evaluator's builtins) and an entry in docs/language.md; the tests
/// hold both to this table.
#[derive(Clone, Copy, Debug)]
pub struct Signature {
    /// Function name.
    pub name: &'static str,
    /// Parameter kinds.
    pub params: &'static [Param],
    /// How many trailing parameters may be left out.
    pub optional: usize,
    /// What it returns.
    pub returns: ValueKind,
    /// What it does (for hints and docs).
    pub doc: &'static str,
}

const fn sig(
    name: &'static str,
    params: &'static [Param],
    optional: usize,
    returns: ValueKind,
    doc: &'static str,
) -> Signature {
    Signature {
        name,
        params,
        optional,
        returns,
        doc,
    }
}

/// Functions every scope has (the evaluator implements them).
pub const BUILTIN_FUNCTIONS: &[Signature] = &[
    sig(
        "len",
        &[Param::Any],
        0,
        ValueKind::Int,
        "the number of items of a list (or characters of a text)",
    ),
    sig(
        "count",
        &[Param::Any],
        0,
        ValueKind::Int,
        "the number of items of a list, e.g. of a filter `[x in xs if ...]`",
    ),
    sig(
        "first",
        &[Param::Any],
        0,
        ValueKind::ItemOfFirstArg,
        "the first item of a list, or none if it is empty",
    ),
    sig(
        "distinct",
        &[Param::Any],
        0,
        ValueKind::Bool,
        "no item of the list is there twice",
    ),
    sig(
        "name",
        &[Param::Any],
        0,
        ValueKind::Text,
        "an object's or location's name as text",
    ),
];

/// Functions of the scene sampler (draws, start facts, requirements, slots).
pub const SAMPLER_FUNCTIONS: &[Signature] = &[
    sig(
        "of_kind",
        &[Param::Kind],
        0,
        ValueKind::Names(Param::Object),
        "every vocabulary object of a kind",
    ),
    sig(
        "in_category",
        &[Param::Category],
        0,
        ValueKind::Names(Param::Object),
        "every vocabulary object in a category",
    ),
    sig(
        "tagged",
        &[Param::Tag],
        0,
        ValueKind::Names(Param::Location),
        "every location with a tag",
    ),
    sig(
        "sample",
        &[Param::Any, Param::Any, Param::Any],
        1,
        ValueKind::FirstArg,
        "sample(list, n) or sample(list, min, max): distinct random items",
    ),
    sig(
        "choice",
        &[Param::Any],
        0,
        ValueKind::ItemOfFirstArg,
        "one random item",
    ),
    sig(
        "shuffle",
        &[Param::Any],
        0,
        ValueKind::FirstArg,
        "the items in random order",
    ),
    sig(
        "color",
        &[Param::Object],
        0,
        ValueKind::Name(Param::Color),
        "an object's color",
    ),
    sig(
        "colors_of",
        &[Param::Any],
        0,
        ValueKind::Names(Param::Color),
        "the colors of a list of objects",
    ),
    sig(
        "colored",
        &[Param::Kind, Param::Any],
        0,
        ValueKind::Names(Param::Object),
        "the objects of a kind in the given colors",
    ),
];

/// Functions only start facts may use (they place things; they test nothing).
pub const FACT_FUNCTIONS: &[Signature] = &[
    sig(
        "on",
        &[Param::Object, Param::Place],
        0,
        ValueKind::Bool,
        "start fact: a on b",
    ),
    sig(
        "in",
        &[Param::Object, Param::Place],
        0,
        ValueKind::Bool,
        "start fact: a in b",
    ),
    sig(
        "at",
        &[Param::Object, Param::Place],
        0,
        ValueKind::Bool,
        "start fact: a at a location",
    ),
];

/// Functions over the world state (goals, flow conditions, `when` guards).
pub const WORLD_FUNCTIONS: &[Signature] = &[
    sig(
        "on",
        &[Param::Object, Param::Place],
        0,
        ValueKind::Bool,
        "a rests on b (the paper's success rule)",
    ),
    sig(
        "in",
        &[Param::Object, Param::Place],
        0,
        ValueKind::Bool,
        "a is in b (a bowl, a drawer)",
    ),
    sig(
        "at",
        &[Param::Object, Param::Place],
        0,
        ValueKind::Bool,
        "a is at a location",
    ),
    sig(
        "stacked",
        &[Param::Any],
        0,
        ValueKind::Bool,
        "the objects form one tower",
    ),
    sig(
        "is",
        &[Param::Object, Param::Category],
        0,
        ValueKind::Bool,
        "an object is in a category",
    ),
    sig(
        "color",
        &[Param::Object],
        0,
        ValueKind::Name(Param::Color),
        "an object's color",
    ),
    sig(
        "kind",
        &[Param::Object],
        0,
        ValueKind::Name(Param::Kind),
        "an object's kind",
    ),
    sig(
        "tagged",
        &[Param::Tag],
        0,
        ValueKind::Names(Param::Location),
        "every location with a tag",
    ),
    sig(
        "open",
        &[Param::Drawer],
        0,
        ValueKind::Bool,
        "a drawer is open",
    ),
    sig(
        "bottom",
        &[Param::Any],
        0,
        ValueKind::Name(Param::Object),
        "the lowest object of a tower",
    ),
    sig(
        "location_of",
        &[Param::Object],
        0,
        ValueKind::Name(Param::Location),
        "the named location an object is at, or none",
    ),
];

/// What a process env reports after every answer, readable in goals and
/// conditions (`goal: "success"`, `stop if done`), and the task text it gives.
pub const PROCESS_FACTS: &[(&str, ValueKind)] = &[
    ("success", ValueKind::Bool),
    ("done", ValueKind::Bool),
    ("score", ValueKind::Num),
    ("reward", ValueKind::Num),
    ("env_task", ValueKind::Text),
];

/// Names of the world state every backend offers, with what each holds.
/// (`World::var` gives their values.)
pub fn world_vars(vocab: &Vocab) -> Vec<(String, ValueKind)> {
    let mut v = vec![
        ("objects".to_string(), ValueKind::Names(Param::Object)),
        ("locations".to_string(), ValueKind::Names(Param::Location)),
        ("held".to_string(), ValueKind::Name(Param::Object)),
        ("robot".to_string(), ValueKind::Name(Param::Location)),
    ];
    if vocab.backend == Backend::Process {
        v.extend(PROCESS_FACTS.iter().map(|(s, k)| (s.to_string(), *k)));
    }
    for k in vocab.kinds.keys() {
        v.push((Vocab::plural(k), ValueKind::Names(Param::Object)));
    }
    v
}

/// Whether the world offers a name.
pub fn is_world_var(vocab: &Vocab, name: &str) -> bool {
    world_vars(vocab).iter().any(|(v, _)| v == name)
}

/// Per-kind functions: `bowl(color)` is the bowl of that color.
pub fn kind_functions(vocab: &Vocab) -> Vec<String> {
    vocab
        .kinds
        .iter()
        .filter(|(_, k)| k.colored)
        .map(|(n, _)| n.clone())
        .collect()
}

/// The feedback channels of an env and their fields: fixed for the built-in
/// backends (the tabletop's `objects` also has one list per kind), declared
/// for a process env.
fn backend_channels(
    env: &EnvSpec,
    kinds: &IndexMap<String, ObjectKind>,
) -> IndexMap<String, Vec<String>> {
    let fixed = |v: &[(&str, &[&str])]| -> IndexMap<String, Vec<String>> {
        v.iter()
            .map(|(c, f)| (c.to_string(), f.iter().map(|s| s.to_string()).collect()))
            .collect()
    };
    match env.backend {
        Backend::Tabletop => {
            let mut c = fixed(&[
                ("objects", &["objects", "visible", "occluded"]),
                ("success", &["ok"]),
                ("scene", &["done"]),
            ]);
            if let Some(o) = c.get_mut("objects") {
                o.extend(kinds.keys().map(|k| Vocab::plural(k)));
            }
            c
        }
        Backend::Process => env.channels.clone(),
        Backend::Symbolic => {
            let mut c = fixed(&[("success", &["ok"]), ("scene", &["seen"])]);
            for (name, fields) in &env.perception.channels {
                c.insert(name.clone(), fields.keys().cloned().collect());
            }
            c
        }
    }
}

/// The feedback channels of an env, in order.
pub fn channels(vocab: &Vocab) -> Vec<&str> {
    vocab.channels.keys().map(String::as_str).collect()
}

/// The fields a channel's events carry.
pub fn channel_fields(vocab: &Vocab, channel: &str) -> Option<Vec<String>> {
    vocab.channels.get(channel).cloned()
}

/// The skills a backend implements, with the arguments it reads.
pub fn implemented_skills(
    backend: Backend,
) -> &'static [(&'static str, &'static [(&'static str, ArgType)])] {
    use ArgType::*;
    match backend {
        Backend::Tabletop => &[
            ("pick_place", &[("pick", Object), ("place", Place)]),
            ("done", &[]),
            ("stop", &[]),
        ],
        // A process env implements the skills its file declares, a
        // symbolic env those its `actions:` define.
        Backend::Process | Backend::Symbolic => &[],
    }
}

/// The skills that end an episode by their name when they take no
/// arguments (a format's `roles: {done: FORM}` names another); they change
/// nothing in the world.
pub const TERMINAL_SKILLS: &[&str] = &["done", "stop"];

/// Whether a skill ends the episode by its name (see [`TERMINAL_SKILLS`]).
pub fn is_terminal_skill(skill: &str) -> bool {
    TERMINAL_SKILLS.contains(&skill)
}

/// The SayCan affordance of ending the episode, in every backend: low, so
/// that ending wins only when no other action is feasible.
pub const TERMINAL_AFFORDANCE: f64 = 0.2;

/// The channel that `ask human` and `listen human` need.
pub const HUMAN_CHANNEL: &str = "human";

/// A declared model and the skills the env offers of it.
#[derive(Clone, Debug)]
pub struct Declared {
    pub model: std::sync::Arc<symbolic::Model>,
    /// The skills planners may use (those of the model the env's file lists).
    pub skills: Vec<String>,
}

/// A typed action: a skill and its arguments, as the planner wrote them.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Action {
    pub skill: String,
    /// Argument name -> value (object, location or drawer name).
    pub args: IndexMap<String, String>,
}

impl Action {
    /// An action with named arguments.
    pub fn new(skill: &str, args: &[(&str, &str)]) -> Action {
        Action {
            skill: skill.to_string(),
            args: args
                .iter()
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect(),
        }
    }

    /// An action whose arguments `names` are read from an event's data
    /// (missing or non-string values are empty).
    pub fn from_data<'a>(
        skill: &str,
        names: impl IntoIterator<Item = &'a String>,
        data: &serde_json::Map<String, serde_json::Value>,
    ) -> Action {
        Action {
            skill: skill.to_string(),
            args: names
                .into_iter()
                .map(|a| {
                    let v = data.get(a).and_then(|v| v.as_str()).unwrap_or("");
                    (a.clone(), v.to_string())
                })
                .collect(),
        }
    }

    /// An argument's value.
    pub fn arg(&self, name: &str) -> &str {
        self.args.get(name).map(String::as_str).unwrap_or("")
    }
}

/// What executing an action did; recorded in the `act` event's data, next
/// to the skill and its arguments.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ActResult {
    /// The action's effect holds afterwards (ground truth).
    #[serde(default)]
    pub ok: bool,
    /// Why it failed, or what happened.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
    /// An adversarial disturbance that struck after the action.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub disturbance: Option<String>,
    /// What the env reports after the action (a process env: `done`,
    /// `success`, `score`, `reward`); recorded, and restored on replay.
    #[serde(default, skip_serializing_if = "serde_json::Map::is_empty")]
    pub facts: serde_json::Map<String, serde_json::Value>,
}

/// Why an environment could not do what it was asked. An action that
/// fails is not an error but an [`ActResult`] with `ok: false`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EnvError {
    /// The backend has no skill of this name.
    UnknownSkill(String),
    /// The backend has no feedback channel of this name.
    UnknownChannel(String),
    /// The action cannot happen in this state (a precondition), and why.
    Inapplicable(String),
    /// A recording has nothing more of this to give.
    Exhausted(String),
    /// The backend itself failed (a lost body, a crashed process), and how.
    Backend(String),
}

impl std::fmt::Display for EnvError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EnvError::UnknownSkill(s) => write!(f, "the robot has no skill `{s}`"),
            EnvError::UnknownChannel(c) => write!(f, "this env has no feedback channel `{c}`"),
            EnvError::Inapplicable(why) | EnvError::Exhausted(why) | EnvError::Backend(why) => {
                f.write_str(why)
            }
        }
    }
}

impl std::error::Error for EnvError {}

/// What perception may need besides the world: the last action's result and
/// the planner's sub-goals (parsed with the format's relation patterns).
#[derive(Clone, Debug, Default)]
pub struct ObserveContext {
    /// The last executed action's result.
    pub last: Option<ActResult>,
    /// The planner's sub-goals.
    pub goals: Vec<SubGoal>,
}

/// A sub-goal sentence the planner wrote, read with a format's relation
/// patterns: `relation(a, b)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SubGoal {
    /// The sentence as written.
    pub sentence: String,
    /// `on`, `in`, `at`, or an env predicate of two parameters.
    pub relation: String,
    pub a: String,
    pub b: String,
}

/// One way an action could come out: the world it leaves, how likely that
/// is under the env's policy, and whether the act reports success.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub world: world::World,
    pub p: f64,
    pub ok: bool,
}

/// An environment backend running one episode.
pub trait Environment: Send {
    /// The world state.
    fn world(&self) -> &world::World;
    /// The world state, for evaluating predicates.
    fn world_mut(&mut self) -> &mut world::World;
    /// Executes an action; failures are results, not errors.
    fn execute(&mut self, action: &Action) -> Result<ActResult, EnvError>;
    /// The fields of a feedback event on `channel` now.
    fn observe(
        &mut self,
        channel: &str,
        ctx: &ObserveContext,
    ) -> Result<serde_json::Map<String, serde_json::Value>, EnvError>;
    /// Noise-free successors of a world state, for planning.
    fn successors(&self, world: &world::World) -> Vec<(Action, world::World)>;
    /// The noise-free effect of an action on a world state, or why it cannot happen.
    fn model(&self, world: &world::World, action: &Action) -> Result<world::World, EnvError>;
    /// SayCan-style affordance of an action now (1: feasible, 0: not).
    fn affordance(&self, action: &Action) -> f64;
    /// The model of the skills as declarations a planner can ground (a
    /// symbolic env's `actions:`, the tabletop's pick-and-place), when the
    /// env has one; it must agree with [`Environment::model`].
    fn declared(&self) -> Option<Declared> {
        None
    }
    /// Every way executing `action` on `world` could come out under the
    /// env's policy (its failure rate, then each disturbance that may
    /// follow, in the order `execute` draws them), each with its
    /// probability; `None` when the env cannot enumerate them. A planner
    /// that keeps a belief over worlds advances it with these.
    fn outcomes(&self, _world: &world::World, _action: &Action) -> Option<Vec<Outcome>> {
        None
    }
    /// The fields `observe(channel)` would report if the world were
    /// `world`, for the channels that are a function of the state (a
    /// symbolic env's declared channels, its exact object detector); `None`
    /// for the others (success, a noisy detector, an external program's).
    fn reading(
        &self,
        _world: &world::World,
        _channel: &str,
    ) -> Option<Result<serde_json::Map<String, serde_json::Value>, EnvError>> {
        None
    }
    /// The actions possible now, when the env lists them (a process env's
    /// valid actions, as lines).
    fn valid_actions(&self) -> Option<Vec<String>> {
        None
    }
    /// The next action of a solution from here, when the env knows one.
    fn expert(&self) -> Option<String> {
        None
    }
    /// Why the env cannot run the episode at all (a program that would not
    /// start or reset); the episode then ends as `env_error` at once.
    fn failure(&self) -> Option<EnvError> {
        None
    }
    /// What the env reported when the episode started (recorded in the
    /// header, so a recorded replay starts from it).
    fn start_facts(&self) -> serde_json::Map<String, serde_json::Value> {
        serde_json::Map::new()
    }
}

/// Opens the environment of a task for one episode (`params`: a task's
/// reset parameters for a process env).
pub fn open(
    env: &std::sync::Arc<crate::spec::types::EnvSpec>,
    vocab: std::sync::Arc<Vocab>,
    scene: &scene::Scene,
    seed: u64,
    params: &serde_json::Map<String, serde_json::Value>,
) -> Box<dyn Environment> {
    match env.backend {
        Backend::Tabletop => Box::new(tabletop::PhysicsTabletop::new(env, vocab, scene, seed)),
        Backend::Process => Box::new(process::ProcessEnv::open(env, vocab, scene, seed, params)),
        Backend::Symbolic => Box::new(symbolic::SymbolicEnv::new(env, vocab, scene, seed)),
    }
}

/// A seeded RNG for one stream of an episode (0: scene, 1: env, 2: perception, 3: planner).
pub fn stream_rng(seed: u64, stream: u64) -> rand_chacha::ChaCha8Rng {
    use rand::SeedableRng;
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(stream);
    r
}

/// Resolves a name the planner wrote to one of `names` (case-insensitive;
/// a unique whole-word match of a shorter phrase also counts).
pub fn resolve_name<'a>(
    written: &str,
    names: impl IntoIterator<Item = &'a str> + Clone,
) -> Option<&'a str> {
    let mut w = written.trim().trim_end_matches('.').to_lowercase();
    for article in ["the ", "a ", "an "] {
        if let Some(rest) = w.strip_prefix(article) {
            w = rest.to_string();
            break;
        }
    }
    if let Some(n) = names.clone().into_iter().find(|n| n.to_lowercase() == w) {
        return Some(n);
    }
    let words: Vec<&str> = w.split_whitespace().collect();
    if words.is_empty() {
        return None;
    }
    let mut hits = names.into_iter().filter(|n| {
        let nl = n.to_lowercase();
        let nw: Vec<&str> = nl.split_whitespace().collect();
        nw.windows(words.len()).any(|win| win == words.as_slice())
    });
    let first = hits.next()?;
    if hits.next().is_some() {
        None
    } else {
        Some(first)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::lang::evaluator::{Value, builtin};

    /// An env with nothing in it.
    pub(crate) fn empty_vocab() -> Vocab {
        Vocab {
            backend: Backend::Symbolic,
            objects: IndexMap::new(),
            kinds: IndexMap::new(),
            colors: IndexMap::new(),
            locations: IndexMap::new(),
            categories: vec![],
            drawers: vec![],
            tags: vec![],
            channels: IndexMap::new(),
            predicates: vec![],
            facts: IndexMap::new(),
            numbers: IndexMap::new(),
            attributes: vec![],
            symbolic: None,
        }
    }

    /// Every list of arguments of an allowed count, each argument one
    /// value of every type: a function with an implementation takes at
    /// least one of them.
    pub(crate) fn arg_lists(sig: &Signature) -> Vec<Vec<Value>> {
        let one = [
            Value::Obj("a".into()),
            Value::Str("red".into()),
            Value::Int(1),
            Value::List(vec![]),
        ];
        let mut out = vec![];
        for n in sig.params.len() - sig.optional..=sig.params.len() {
            let mut lists: Vec<Vec<Value>> = vec![vec![]];
            for _ in 0..n {
                lists = lists
                    .into_iter()
                    .flat_map(|l| {
                        one.iter().map(move |v| {
                            let mut l = l.clone();
                            l.push(v.clone());
                            l
                        })
                    })
                    .collect();
            }
            out.extend(lists);
        }
        out
    }

    #[test]
    fn every_world_and_fact_function_has_an_implementation() {
        let world = world::World::new(std::sync::Arc::new(empty_vocab()), &[]);
        let implemented = |s: &Signature| {
            arg_lists(s)
                .iter()
                .any(|a| world.call_pure(s.name, a).is_some())
        };
        for s in WORLD_FUNCTIONS.iter().chain(FACT_FUNCTIONS) {
            assert!(
                implemented(s),
                "`{}` has no implementation in World",
                s.name
            );
        }
        let none = sig("no_such", &[Param::Any], 0, ValueKind::Bool, "");
        assert!(!implemented(&none));
    }

    #[test]
    fn every_world_name_has_a_value() {
        let vocab = empty_vocab();
        let world = world::World::new(std::sync::Arc::new(empty_vocab()), &[]);
        for (name, _) in world_vars(&vocab) {
            assert!(
                world.var(&name).is_some(),
                "the world gives `{name}` no value"
            );
        }
        assert!(world.var("no_such").is_none());
    }

    #[test]
    fn every_builtin_has_an_implementation() {
        for s in BUILTIN_FUNCTIONS {
            let found = arg_lists(s).iter().any(|a| builtin(s.name, a).is_some());
            assert!(found, "`{}` has no implementation in the evaluator", s.name);
        }
    }
}
