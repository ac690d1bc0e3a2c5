//! The serde types of the five spec file kinds: env, format, task, planner,
//! suite. Every struct denies unknown keys; strings that hold an embedded
//! language or a file reference are [`Spanned`] so later stages can point at them.

use super::de::Spanned;
use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use std::fmt;

/// Which kind of spec a file is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SpecKind {
    /// An environment backend with its vocabulary and models.
    Env,
    /// A feedback/prompt format.
    Format,
    Task,
    /// A planner configuration.
    Planner,
    /// An evaluation suite.
    Suite,
}

impl SpecKind {
    /// All kinds, in display order.
    pub const ALL: [SpecKind; 5] = [
        SpecKind::Env,
        SpecKind::Format,
        SpecKind::Task,
        SpecKind::Planner,
        SpecKind::Suite,
    ];

    /// The kind's name as written in files.
    pub fn name(self) -> &'static str {
        match self {
            SpecKind::Env => "env",
            SpecKind::Format => "format",
            SpecKind::Task => "task",
            SpecKind::Planner => "planner",
            SpecKind::Suite => "suite",
        }
    }

    /// The conventional directory under specs/ for this kind.
    pub fn dir(self) -> &'static str {
        match self {
            SpecKind::Env => "envs",
            SpecKind::Format => "formats",
            SpecKind::Task => "tasks",
            SpecKind::Planner => "planners",
            SpecKind::Suite => "suites",
        }
    }
}

// ---------------------------------------------------------------- env

/// An environment: backend, vocabulary, skills, policy and perception models.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EnvSpec {
    /// Always `env` (optional when the file is under `envs/`).
    pub kind: Option<SpecKind>,
    /// The environment's name.
    pub name: String,
    /// Free text.
    pub description: Option<String>,
    /// Which simulator runs it.
    pub backend: Backend,
    /// Length unit of every number in the file (only metres are supported).
    #[serde(default)]
    pub units: Units,
    /// Names the planner and the tasks may use.
    #[serde(default)]
    pub vocabulary: VocabularySpec,
    /// The workspace (tabletop).
    pub workspace: Option<Workspace>,
    /// Skills: name -> typed arguments (a type, or on a symbolic env a
    /// kind of the vocabulary: `{pallet: pallet}` takes only pallets).
    pub skills: IndexMap<String, IndexMap<String, SkillArg>>,
    /// Predicates of this env, usable wherever world functions are (goals,
    /// flow conditions, a symbolic env's preconditions): name -> typed
    /// parameters and a definition over the world.
    #[serde(default)]
    pub predicates: IndexMap<String, PredicateSpec>,
    /// Functions derived from the world, usable wherever world functions
    /// are: name -> typed parameters, what they return (`int`, `str`, a
    /// name type such as `location`, or `list(object)`) and a definition
    /// (`aisle_of: {params: {s: location}, returns: location, def:
    /// "first([a in tagged('aisle') if in_aisle(s, a)])"}`).
    #[serde(default)]
    pub functions: IndexMap<String, FunctionSpec>,
    /// A symbolic env's facts beyond the built-in world (what rests on or
    /// in what, `held`, `robot`): name -> typed parameters. True or false
    /// for each combination of arguments; readable as functions.
    #[serde(default)]
    pub facts: IndexMap<String, IndexMap<String, ArgType>>,
    /// A symbolic env's bounded integers: name -> typed parameters and a
    /// range (`lifts_done: {range: [0, 3]}`, `load: {params: {s: location},
    /// range: [0, 2]}`). One integer per combination of arguments, read as
    /// a function (`load(s)`), changed by `set load(s) to load(s) + 1`;
    /// each starts at the low end of its range.
    #[serde(default)]
    pub numbers: IndexMap<String, NumberSpec>,
    /// A symbolic env's start of every episode, as effects (`robot at hall`,
    /// `add locked(front door)`), before the task's start facts.
    #[serde(default)]
    pub start: Vec<Spanned<String>>,
    /// What each skill of a symbolic env does: its precondition and effects.
    #[serde(default)]
    pub actions: IndexMap<String, ActionSpec>,
    /// How actions go wrong.
    #[serde(default)]
    pub policy: Policy,
    /// What feedback the robot gets and how noisy it is.
    #[serde(default)]
    pub perception: Perception,
    /// The program of a `process` env, and how to talk to it.
    pub process: Option<ProcessSpec>,
    /// A `process` env's feedback channels: channel -> the fields its events carry.
    #[serde(default)]
    pub channels: IndexMap<String, Vec<String>>,
    /// How the built-in planner searches a symbolic env's model.
    #[serde(default)]
    pub planning: PlanningSpec,
    /// The directory of the file this env was loaded from (relative program paths).
    #[serde(skip)]
    pub source_dir: Option<std::path::PathBuf>,
}

/// How the built-in planner searches a symbolic env's model.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlanningSpec {
    /// Which of two equally cheap ways to reach a fact the heuristic's
    /// relaxed plan takes.
    #[serde(default)]
    pub ties: Ties,
}

/// Ties between equally cheap supporters in the relaxed plan.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Ties {
    /// Among the groundings of one skill, the one needing fewest
    /// conditions; between skills, the first reached.
    #[default]
    PerSkill,
    /// The one needing fewest conditions, whatever its skill (for domains
    /// written action by action, as PDDL's `put-down` and `stack`).
    AcrossSkills,
}

/// What a skill of a symbolic env does.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ActionSpec {
    /// When it can run: a condition over the world and the skill's
    /// arguments (always, when absent). Also its SayCan affordance.
    pub pre: Option<Spanned<String>>,
    /// What it changes, in order (the effect language).
    #[serde(default)]
    pub effects: Vec<Spanned<String>>,
    /// Why it fails when `pre` does not hold (the act's detail): a text,
    /// or a list of `{when, says}` tried in order; `{name}` in a text is an
    /// argument's value, `{held}` or `{robot}`.
    #[serde(default)]
    pub fails: Fails,
}

/// The reasons a symbolic skill gives when its precondition does not hold.
#[derive(Clone, Debug, Default)]
pub struct Fails(pub Vec<FailCase>);

/// One reason: what it says, and when it applies (always, when absent).
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FailCase {
    /// A condition over the world and the skill's arguments.
    pub when: Option<Spanned<String>>,
    /// The act's detail; `{name}` is an argument's value, `{held}` or `{robot}`.
    pub says: Spanned<String>,
    /// Written as the whole `fails:` text (its span is then not its own).
    #[serde(skip)]
    pub whole: bool,
}

impl JsonSchema for Fails {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Fails".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let case = g.subschema_for::<FailCase>();
        schemars::json_schema!({
            "description": "Why the skill fails: a text, or a list of {when, says} tried in order.",
            "anyOf": [ { "type": "string" }, { "type": "array", "items": case } ]
        })
    }
}

impl<'de> Deserialize<'de> for Fails {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Fails;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a text, or a list of `{when, says}`")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Fails, E> {
                Ok(Fails(vec![FailCase {
                    when: None,
                    says: Spanned {
                        value: v.to_string(),
                        span: crate::source::Span::new(crate::source::FileId(0), 0, 0),
                    },
                    whole: true,
                }]))
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Fails, A::Error> {
                let mut cases = vec![];
                while let Some(c) = seq.next_element::<FailCase>()? {
                    cases.push(c);
                }
                Ok(Fails(cases))
            }
        }
        d.deserialize_any(V)
    }
}

/// A bounded integer of a symbolic env (one per combination of arguments).
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct NumberSpec {
    /// Parameters, in call order: name -> type (objects, locations, ...).
    #[serde(default)]
    pub params: IndexMap<String, ArgType>,
    /// The lowest and highest value, both included; every value starts at
    /// the lowest.
    pub range: Spanned<[i64; 2]>,
    /// What it counts, for docs.
    pub doc: Option<String>,
}

/// A predicate defined in an env file.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PredicateSpec {
    /// Parameters, in call order: name -> type.
    #[serde(default)]
    pub params: IndexMap<String, ArgType>,
    /// What it means: a condition in the expression language, over the
    /// parameters and the world (`not any o in objects: on(o, x)`).
    pub def: Spanned<String>,
    /// What it says, for docs and hints.
    pub doc: Option<String>,
}

/// A function an env file derives from the world: a value, not a condition.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FunctionSpec {
    /// Parameters, in call order: name -> type.
    #[serde(default)]
    pub params: IndexMap<String, ArgType>,
    /// What it gives: `int`, `str`, `object`, `location`, `place`,
    /// `drawer`, `color` (a name, or none), or `list(T)` of a name type.
    pub returns: Spanned<String>,
    /// What it is: an expression over the parameters and the world whose
    /// value is of the `returns` type (`2 - count([p in pallets if on(p, s)])`).
    pub def: Spanned<String>,
    /// What it says, for docs and hints.
    pub doc: Option<String>,
}

/// An external simulator run as a child process (see docs/process-env.md).
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ProcessSpec {
    /// The program and its arguments; `${NAME}` / `${NAME:-default}` come
    /// from the environment; relative paths are relative to the env file.
    pub command: Vec<String>,
    /// Most seconds one message may take.
    #[serde(default = "default_process_timeout")]
    pub timeout_s: f64,
    /// Sent with every reset (a task's `env_params` are added to them).
    #[serde(default)]
    pub params: serde_json::Map<String, serde_json::Value>,
}

fn default_process_timeout() -> f64 {
    30.0
}

/// Environment backends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Backend {
    /// Physics tabletop (rapier3d).
    Tabletop,
    /// An external program speaking the process protocol.
    Process,
    /// Declared in the env file: facts, skills with preconditions and
    /// effects, disturbance rules, perception channels as expressions.
    Symbolic,
}

impl Backend {
    /// The backend's name as written in files.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Tabletop => "tabletop",
            Backend::Process => "process",
            Backend::Symbolic => "symbolic",
        }
    }
}

/// Length units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Units {
    /// Metres.
    #[default]
    M,
}

/// The names of things in an environment.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "Vocabulary")]
pub struct VocabularySpec {
    /// Color name -> RGB (0-255).
    #[serde(default)]
    pub colors: IndexMap<String, [u8; 3]>,
    /// Object kinds; a colored kind makes one object per color ("red block").
    #[serde(default)]
    pub kinds: IndexMap<String, ObjectKind>,
    /// Individually named objects ("apple", "coke").
    #[serde(default)]
    pub objects: IndexMap<String, NamedObject>,
    /// Named locations.
    #[serde(default)]
    pub locations: IndexMap<String, LocationSpec>,
}

/// A kind of object.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObjectKind {
    /// One object of this kind per vocabulary color, named "{color} {kind}".
    #[serde(default)]
    pub colored: bool,
    /// Collision shape.
    pub shape: Option<Shape>,
    /// Size in metres: [x, y, z] for a box; [diameter, height] for bowls,
    /// plates, cylinders; [diameter] for spheres.
    #[serde(default)]
    pub size: Vec<f64>,
    /// Mass in kg.
    pub mass: Option<f64>,
    /// Fixed to the table (does not move when hit).
    #[serde(default)]
    pub fixed: bool,
    /// Categories every object of this kind belongs to.
    #[serde(default)]
    pub categories: Vec<String>,
    /// Integer attributes every object of this kind has (an object's own
    /// `attributes` override them): name -> value, read as `name(o)` or
    /// `o.name`.
    #[serde(default)]
    pub attributes: IndexMap<String, i64>,
}

/// Collision shapes of tabletop objects.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// A cuboid.
    Box,
    /// An open bowl (several colliders on one body).
    Bowl,
    /// A flat plate with a low rim.
    Plate,
    Sphere,
    /// An upright cylinder.
    Cylinder,
}

/// An individually named object.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct NamedObject {
    /// Its kind, if it has one (physical shape comes from the kind).
    pub kind: Option<String>,
    /// Its color, for pictures.
    pub color: Option<String>,
    /// Categories ("soda", "snack", "caffeinated", ...).
    #[serde(default)]
    pub categories: Vec<String>,
    /// Integer attributes (`size: 3`), over its kind's: name -> value,
    /// read as `size(o)` or `o.size`.
    #[serde(default)]
    pub attributes: IndexMap<String, i64>,
}

/// A named location.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LocationSpec {
    /// Table coordinates (x, y) in metres (tabletop).
    pub xy: Option<[f64; 2]>,
    /// Tags such as `corner`, `side`, `counter`.
    #[serde(default)]
    pub tags: Vec<String>,
    /// Drawers at this location (kitchen), e.g. `top drawer`.
    #[serde(default)]
    pub drawers: Vec<String>,
}

/// The tabletop workspace.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Workspace {
    /// x range of the table top, metres.
    pub x: [f64; 2],
    /// y range of the table top, metres.
    pub y: [f64; 2],
    /// Spawn margin from the edges, metres.
    #[serde(default)]
    pub margin: f64,
    /// Minimum distance between objects at start, metres.
    #[serde(default)]
    pub min_distance: f64,
    /// Height objects are spawned at, metres.
    #[serde(default)]
    pub spawn_z: f64,
}

/// Types of skill arguments and pattern slots that name things.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ArgType {
    /// An object name.
    Object,
    /// A location name.
    Location,
    /// An object or a location.
    Place,
    /// A drawer name.
    Drawer,
    /// A color name.
    Color,
    /// Free text.
    Str,
    /// An integer.
    Int,
    /// A line the env offers now (one of its valid actions).
    Action,
}

impl ArgType {
    /// The type's name as written in files and patterns.
    pub fn name(self) -> &'static str {
        match self {
            ArgType::Object => "object",
            ArgType::Location => "location",
            ArgType::Place => "place",
            ArgType::Drawer => "drawer",
            ArgType::Color => "color",
            ArgType::Str => "str",
            ArgType::Int => "int",
            ArgType::Action => "action",
        }
    }
}

/// A skill argument's declared type: an [`ArgType`], or the name of a
/// kind of the vocabulary (an object of that kind; `kind` is then set and
/// `ty` is `object`). Which kinds exist is checked by the compiler.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SkillArg {
    /// What the argument names.
    pub ty: ArgType,
    /// The kind its object must be of, if declared with one.
    pub kind: Option<String>,
}

impl SkillArg {
    /// An argument of a type, of no particular kind.
    pub fn of(ty: ArgType) -> SkillArg {
        SkillArg { ty, kind: None }
    }

    /// The type as written in files (the kind's name for a kind).
    pub fn name(&self) -> &str {
        self.kind.as_deref().unwrap_or(self.ty.name())
    }

    /// The type names written without a kind.
    pub const TYPES: [ArgType; 8] = [
        ArgType::Object,
        ArgType::Location,
        ArgType::Place,
        ArgType::Drawer,
        ArgType::Color,
        ArgType::Str,
        ArgType::Int,
        ArgType::Action,
    ];
}

impl JsonSchema for SkillArg {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "SkillArg".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "description": "An argument type (object, location, place, drawer, color, str, int, action), or a kind of the vocabulary (an object of that kind).",
            "type": "string"
        })
    }
}

impl<'de> Deserialize<'de> for SkillArg {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        Ok(
            match SkillArg::TYPES.into_iter().find(|t| t.name() == name) {
                Some(ty) => SkillArg::of(ty),
                None => SkillArg {
                    ty: ArgType::Object,
                    kind: Some(name),
                },
            },
        )
    }
}

/// How the low-level policy goes wrong.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Policy {
    /// Planar pick/place noise.
    pub pick_noise: Option<PickNoise>,
    /// Probability that a skill fails outright, per skill name (`all` for every skill).
    #[serde(default)]
    pub failure_rate: IndexMap<String, f64>,
    /// Test-time disturbances.
    #[serde(default)]
    pub disturbances: Vec<Disturbance>,
    /// A symbolic env's SayCan affordance of an action (default
    /// `preconditions`).
    pub affordance: Option<Affordance>,
}

/// How a symbolic env scores an action's affordance for SayCan.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Affordance {
    /// 1 when its precondition holds now, else 0 (`done` 0.2).
    #[default]
    Preconditions,
    /// 1 when every object it names is in the scene, else 0 (`done` 0.2): the
    /// paper's ("1 if its objects are detected").
    Objects,
}

/// Planar noise: offset magnitude ~ N(0, sigma), angle uniform, magnitude capped.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PickNoise {
    /// Standard deviation of the offset magnitude, metres.
    pub sigma: f64,
    /// Cap on the offset, in multiples of sigma.
    #[serde(default = "default_cap")]
    pub cap: f64,
}

fn default_cap() -> f64 {
    1.5
}

/// A disturbance an adversary applies.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Disturbance {
    /// What happens: a built-in disturbance, or (absent) the rule's `effects`.
    pub event: Option<DisturbanceKind>,
    /// A rule's condition, over the world and the triggering skill's
    /// arguments (symbolic envs).
    pub when: Option<Spanned<String>>,
    /// A rule's effects (symbolic envs).
    #[serde(default)]
    pub effects: Vec<Spanned<String>>,
    /// What the act's detail says when the rule fires; `{name}` is an
    /// argument's value, `{held}` or `{robot}`.
    pub says: Option<Spanned<String>>,
    /// A rule that fires fails the action (success feedback says so), as
    /// the built-in events do.
    #[serde(default)]
    pub fails: bool,
    /// Probability per eligible action.
    pub rate: f64,
    /// Only after these skills (all skills when empty).
    #[serde(default)]
    pub after: Vec<String>,
}

/// Kinds of disturbance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum DisturbanceKind {
    /// The held object is knocked out of the gripper.
    DropHeld,
    /// An object is moved somewhere else.
    MoveObject,
    /// An object is knocked over or off what it stands on.
    KnockObject,
}

/// Perception models.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Perception {
    /// The success detector.
    pub success: Option<SuccessDetector>,
    /// The object detector.
    pub objects: Option<ObjectDetector>,
    /// A symbolic env's own feedback channels: channel -> field -> an
    /// expression over the world (what each feedback event reports).
    #[serde(default)]
    pub channels: IndexMap<String, IndexMap<String, Spanned<String>>>,
}

/// Success detector.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SuccessDetector {
    /// Planar distance under which a placement counts, metres.
    pub xy_threshold: Option<f64>,
    /// Measure the distance from the detected (noisy) centre rather than ground truth.
    #[serde(default)]
    pub detected: bool,
    /// The placed object must end higher than an object it is placed on.
    #[serde(default)]
    pub require_higher: bool,
    /// Probability of reporting success on a failure.
    #[serde(default)]
    pub false_positive: f64,
    /// Probability of reporting failure on a success.
    #[serde(default)]
    pub false_negative: f64,
}

/// Object detector.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObjectDetector {
    /// Ground truth or a noisy detector.
    pub mode: DetectorMode,
    /// Precision of a noisy detector (fraction of reported objects that exist).
    pub precision: Option<f64>,
    /// Recall of a noisy detector (fraction of present objects reported).
    pub recall: Option<f64>,
    /// Hide objects a top-down camera cannot see.
    #[serde(default)]
    pub occlusion: bool,
    /// Standard deviation of detected centres, metres.
    #[serde(default)]
    pub position_sigma: f64,
}

/// Object detector modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum DetectorMode {
    /// Exactly what is there.
    GroundTruth,
    /// Misses and hallucinations at the given precision and recall.
    Noisy,
}

// ---------------------------------------------------------------- format

/// A format: how an episode becomes text and text becomes events.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FormatSpec {
    /// Always `format` (optional when the file is under `formats/`).
    pub kind: Option<SpecKind>,
    /// Another format file this one varies.
    pub extends: Option<String>,
    /// The format's name.
    pub name: String,
    /// Free text.
    pub description: Option<String>,
    /// Few-shot prefix: a text file in this format (path relative to this file).
    pub prefix: Option<Spanned<String>>,
    /// Text that opens a transcript file once (e.g. a greeting).
    pub prologue: Option<Spanned<String>>,
    /// A line written before each episode.
    pub separator: Option<Spanned<String>>,
    /// The event kind whose line begins a new episode (when there is no separator).
    pub episode_start: Option<Spanned<String>>,
    /// Stop sequences for completions.
    #[serde(default)]
    pub stop: Vec<String>,
    /// Prompt template (minijinja); variables: prefix, history, cue, instruction, step.
    pub prompt: Option<Spanned<String>>,
    /// The default episode flow for tasks in this format.
    pub flow: Option<Spanned<String>>,
    /// What to do with a completion no pattern matches.
    pub invalid: Option<InvalidPolicy>,
    /// Event kinds, in the order they are tried when parsing.
    pub kinds: IndexMap<String, Spanned<KindSpec>>,
    /// Sentence patterns for sub-goals ("Red block is in the blue bowl."), tried in order.
    #[serde(default)]
    pub relations: Vec<RelationSpec>,
    /// Which kinds play the parts the interpreter, the scene channel and the
    /// built-in planners rely on (default: the kind of the conventional name).
    #[serde(default)]
    pub roles: RolesSpec,
    /// How the built-in planners write their sentences.
    #[serde(default)]
    pub text: TextSpec,
}

/// The kind (or form) playing each role, when not the conventional name.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RolesSpec {
    /// The kind `act` executes and whose lines count steps (default `action`).
    pub action: Option<Spanned<String>>,
    /// The kind `say` fills with the instruction (default `instruction`).
    pub instruction: Option<Spanned<String>>,
    /// The kind whose list slot holds the planner's sub-goal sentences; the
    /// scene channel reports which of them hold (default `goal`).
    pub subgoals: Option<Spanned<String>>,
    /// The kind whose free-text form says what is still to do (default `thought`).
    pub thought: Option<Spanned<String>>,
    /// The action form that ends the episode (default: the form of the env's
    /// `done` or `stop` skill).
    pub done: Option<Spanned<String>>,
    /// The kind whose `question` slot `ask human` answers (default `ask`).
    pub question: Option<Spanned<String>>,
    /// The kind `ask human` writes its answer as (default `answer`).
    pub answer: Option<Spanned<String>>,
    /// The kind `listen human` writes a remark as (default `interjection`).
    pub interjection: Option<Spanned<String>>,
}

/// The conventions of the sentences the built-in planners write.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TextSpec {
    /// Between the remaining sub-goals of a thought (default one space).
    pub join: Option<String>,
    /// The thought when the goal is not reached and no sub-goal can be
    /// named (default "The goal is not reached yet.").
    pub pending: Option<Spanned<String>>,
    /// Capitalise the first letter of a sub-goal sentence (default true).
    pub capitalize: Option<bool>,
}

/// A sub-goal sentence pattern and the world predicate it states.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RelationSpec {
    /// The predicate over slots `a` and `b`: `on`, `in`, `at`, or one of
    /// the env's predicates with two parameters.
    pub predicate: Spanned<String>,
    /// The sentence pattern, with slots `a` and `b`.
    pub pattern: Spanned<String>,
    /// The sentence stating that the relation does not hold yet, with the
    /// same slots (default: the pattern with ` is ` made ` is not `).
    pub negated: Option<Spanned<String>>,
}

/// Handling of unparseable completions.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InvalidPolicy {
    /// How many times to re-ask before the episode ends as `invalid`.
    #[serde(default)]
    pub retries: u32,
    /// The event kind fed back after an invalid completion.
    pub feedback: Option<Spanned<String>>,
}

/// One event kind of a format.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct KindSpec {
    /// For kinds the planner writes: the text rendered before the planner's part.
    pub cue: Option<Spanned<String>>,
    /// Text between the cue and the planner's part (default one space).
    pub join: Option<String>,
    /// The kind's pattern, when it has a single form.
    pub pattern: Option<Spanned<String>>,
    /// Named alternative patterns, tried in order (for actions: one per skill).
    #[serde(default)]
    pub forms: IndexMap<String, Spanned<FormSpec>>,
    /// Written at the end of the current line instead of on its own line.
    #[serde(default)]
    pub inline: bool,
    /// The next event continues this event's last line.
    #[serde(default)]
    pub continues: bool,
    /// Blank lines before the event's line.
    #[serde(default)]
    pub blank_before: u32,
    /// Blank lines after the event's line.
    #[serde(default)]
    pub blank_after: u32,
}

/// One form of an event kind: a pattern, optionally guarded.
#[derive(Clone, Debug)]
pub struct FormSpec {
    pub pattern: String,
    /// Where the pattern is, when written as `pattern:` inside a map.
    pub pattern_span: Option<crate::source::Span>,
    /// When the system renders this kind, use this form only if the predicate holds.
    pub when: Option<Spanned<String>>,
    /// For action kinds, the skill this form expresses (default: the form's name).
    pub skill: Option<String>,
}

impl JsonSchema for FormSpec {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "FormSpec".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "description": "A pattern, or a map with the pattern and an optional guard and skill.",
            "anyOf": [
                { "type": "string" },
                {
                    "type": "object",
                    "additionalProperties": false,
                    "required": ["pattern"],
                    "properties": {
                        "pattern": { "type": "string", "description": "The pattern." },
                        "when": { "type": "string", "description": "When the system renders this kind, use this form only if the predicate holds." },
                        "skill": { "type": "string", "description": "For action kinds, the skill this form expresses (default: the form's name)." }
                    }
                }
            ]
        })
    }
}

impl<'de> Deserialize<'de> for FormSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = FormSpec;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a pattern, or a map with `pattern` and optional `when` and `skill`")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<FormSpec, E> {
                Ok(FormSpec {
                    pattern: v.to_string(),
                    pattern_span: None,
                    when: None,
                    skill: None,
                })
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<FormSpec, A::Error> {
                const FIELDS: &[&str] = &["pattern", "when", "skill"];
                let mut pattern: Option<Spanned<String>> = None;
                let mut when = None;
                let mut skill = None;
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "pattern" => pattern = Some(map.next_value()?),
                        "when" => when = Some(map.next_value()?),
                        "skill" => skill = Some(map.next_value()?),
                        other => return Err(de::Error::unknown_field(other, FIELDS)),
                    }
                }
                let pattern = pattern.ok_or_else(|| de::Error::missing_field("pattern"))?;
                Ok(FormSpec {
                    pattern: pattern.value,
                    pattern_span: Some(pattern.span),
                    when,
                    skill,
                })
            }
        }
        d.deserialize_any(V)
    }
}

// ---------------------------------------------------------------- task

/// A task: env + format + scene sampler + instruction + goal + flow.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TaskSpec {
    /// Always `task` (optional when the file is under `tasks/`).
    pub kind: Option<SpecKind>,
    /// Another task file this one varies (keys here override it).
    pub extends: Option<String>,
    /// The task's name.
    pub name: String,
    /// Free text.
    pub description: Option<String>,
    /// The env file.
    pub env: Spanned<String>,
    /// The format file.
    pub format: Spanned<String>,
    /// Feedback channels that are on: objects, success, scene, human.
    #[serde(default)]
    pub feedback: Vec<Spanned<String>>,
    /// Changes to the env's policy and perception for this task.
    pub overrides: Option<EnvOverrides>,
    /// How a scene is drawn from the seed.
    #[serde(default)]
    pub scene: SceneSpec,
    /// Instruction slots: name -> expression (may use `choice`, `sample`).
    #[serde(default)]
    pub slots: IndexMap<String, Spanned<String>>,
    /// The instruction, a minijinja template over the slots.
    pub instruction: Spanned<String>,
    /// The goal predicate (expr language).
    pub goal: Spanned<String>,
    /// Bound on planning steps.
    pub max_steps: u32,
    /// The episode flow (defaults to the format's).
    pub flow: Option<Spanned<String>>,
    /// A scripted human for this task.
    pub human: Option<HumanSpec>,
    /// Reset parameters for a `process` env, added to the env file's.
    #[serde(default)]
    pub env_params: serde_json::Map<String, serde_json::Value>,
}

/// Changes a task makes to its env.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EnvOverrides {
    /// Replaces parts of the env's policy.
    pub policy: Option<Policy>,
    /// Replaces parts of the env's perception.
    pub perception: Option<Perception>,
}

/// The scene sampler.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// Named draws, in order: name -> expression giving a list of objects.
    #[serde(default)]
    pub draw: IndexMap<String, Spanned<String>>,
    /// Facts that hold at the start: `on(a, b)`, `at(a, loc)`, `all x in s: ...`.
    #[serde(default)]
    pub start: Vec<Spanned<String>>,
    /// Redraw until this holds.
    pub require: Option<Spanned<String>>,
    /// Redraw until the task's goal does not hold at the start, so that no
    /// episode is solved before its first step.
    #[serde(default)]
    pub unsolved: bool,
}

/// A scripted human.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HumanSpec {
    /// Answers to the robot's questions, in order.
    #[serde(default)]
    pub answers: Vec<String>,
    /// Said when the answers run out.
    pub default_answer: Option<String>,
    /// Unprompted remarks at given steps.
    #[serde(default)]
    pub interjections: Vec<Interjection>,
}

/// A scheduled remark of a scripted human.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Interjection {
    /// The step (1-based) after whose action the human speaks.
    pub at_step: u32,
    /// What the human says.
    pub say: String,
    /// The instruction becomes this from then on (for the goal).
    pub goal: Option<Spanned<String>>,
}

// ---------------------------------------------------------------- planner

/// What `base_url:` may be written as (for the schema).
#[derive(JsonSchema)]
#[serde(untagged)]
#[allow(dead_code)]
enum UrlOrUrls {
    /// One URL, or several separated by commas.
    One(String),
    /// Several replicas of one model.
    Many(Vec<String>),
}

/// `base_url:` as one text: a URL, URLs separated by commas, or a list of
/// them (joined by commas).
fn one_or_many_urls<'de, D: Deserializer<'de>>(d: D) -> Result<Option<String>, D::Error> {
    struct V;
    impl<'de> Visitor<'de> for V {
        type Value = Option<String>;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("a base URL, or a list of base URLs (replicas of one model)")
        }
        fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
            Ok(Some(v.to_string()))
        }
        fn visit_unit<E: de::Error>(self) -> Result<Self::Value, E> {
            Ok(None)
        }
        fn visit_none<E: de::Error>(self) -> Result<Self::Value, E> {
            Ok(None)
        }
        fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
            let mut urls = vec![];
            while let Some(u) = seq.next_element::<String>()? {
                if u.contains(',') {
                    return Err(de::Error::custom(format!(
                        "`{u}`: one URL per list item (a comma separates replicas)"
                    )));
                }
                urls.push(u);
            }
            if urls.is_empty() {
                return Err(de::Error::custom("an empty list of base URLs"));
            }
            Ok(Some(urls.join(",")))
        }
    }
    d.deserialize_any(V)
}

/// A planner configuration.
#[derive(Clone, Debug, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlannerSpec {
    /// Always `planner` (optional when the file is under `planners/`).
    #[serde(skip_serializing)]
    pub kind: Option<SpecKind>,
    /// The planner's name.
    pub name: String,
    /// Free text.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Which planner.
    #[serde(rename = "type")]
    pub planner: PlannerType,
    /// OpenAI-compatible base URL (`.../v1`), or several replicas of one
    /// model: a list, or URLs separated by commas (kept as one
    /// comma-separated text; requests go to the least busy replica).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "one_or_many_urls"
    )]
    #[schemars(with = "Option<UrlOrUrls>")]
    pub base_url: Option<String>,
    /// Model name.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// Completions or chat.
    #[serde(default)]
    pub mode: ApiMode,
    /// Rank candidate lines by log-likelihood instead of generating.
    #[serde(default)]
    pub scoring: bool,
    /// Sampling temperature.
    #[serde(default)]
    pub temperature: f64,
    /// Maximum tokens per completion.
    #[serde(default = "default_max_tokens")]
    pub max_tokens: u32,
    /// Environment variable holding the API key.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub api_key_env: Option<String>,
    /// Request timeout, seconds.
    #[serde(default = "default_timeout")]
    pub timeout_s: f64,
    /// Attempts per request before the episode ends as planner_error.
    #[serde(default = "default_attempts")]
    pub attempts: u32,
    /// First retry delay, milliseconds (doubled per attempt, with jitter).
    #[serde(default = "default_backoff")]
    pub backoff_ms: u64,
    /// `max_tokens` of scoring requests (OpenAI: 0; llama.cpp servers need 1).
    #[serde(default)]
    pub score_max_tokens: u32,
    /// Most episodes `eval` runs against this planner at once, whatever
    /// `--jobs` says (a server that decodes one request at a time and whose
    /// results depend on the order it saw them in wants 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_parallel: Option<u32>,
    /// Constrained decoding: the language of the next line (from the
    /// format's forms and the env's vocabulary now) sent with each request.
    #[serde(default, skip_serializing_if = "Constrain::is_none")]
    pub constrain: Constrain,
    /// The request field the constraint goes in, for servers that spell it
    /// differently. Default: `grammar` (llama.cpp), `guided_regex`,
    /// `guided_choice` (vLLM), `response_format` (OpenAI's JSON Schema
    /// wrapper; any other field gets the bare schema, e.g. Ollama's `format`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub constrain_field: Option<String>,
    /// How a JSON Schema is wrapped in `response_format`: OpenAI's
    /// `{"type": "json_schema", "json_schema": {...}}` or llama-cpp-python's
    /// `{"type": "json_object", "schema": ...}`.
    #[serde(default, skip_serializing_if = "SchemaStyle::is_openai")]
    pub schema_style: SchemaStyle,
    /// Chat mode: the system message (`""` sends none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub system: Option<String>,
    /// Chat mode: how the prompt becomes messages.
    #[serde(default, skip_serializing_if = "MessageLayout::is_single")]
    pub messages: MessageLayout,
    /// Scripted completions, in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub completions: Vec<String>,
    /// Scripted completions from a file, one per line (relative to this file).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// How the built-in planners (`oracle`, `text_feedback`) search: the
    /// mode and the budget of one search.
    #[serde(default, skip_serializing_if = "SearchSpec::is_default")]
    pub search: SearchSpec,
    /// `type: pddl`: the external planner's command, program first. In each
    /// argument `{domain}`, `{problem}` and `{plan}` are the files of this
    /// planning call and `{env:NAME}` the environment variable NAME; it
    /// runs in the call's temporary directory for at most `timeout_s`
    /// seconds and writes its plan to `{plan}` (docs/pddl.md).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub command: Vec<String>,
}

/// The built-in planners' search on the env's model.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SearchSpec {
    /// `satisficing` (default): a plan fast, then shorter ones within a
    /// further budget tied to the first search's effort; `optimal`: a
    /// shortest plan (A*), for demonstrations.
    #[serde(default)]
    pub mode: SearchMode,
    /// Most distinct states one search may visit; past it the episode
    /// ends as `planner_gave_up`.
    #[serde(default = "default_budget_states")]
    pub budget_states: u64,
    /// Most seconds one search may take (a plan found by then is kept;
    /// without one the episode ends as `planner_gave_up`). A budget that
    /// runs out makes the result depend on the machine's speed.
    #[serde(default = "default_budget_s")]
    pub budget_s: f64,
    /// Most megabytes one search's tables may hold.
    #[serde(default = "default_budget_mb")]
    pub budget_mb: f64,
}

impl Default for SearchSpec {
    fn default() -> SearchSpec {
        SearchSpec {
            mode: SearchMode::default(),
            budget_states: default_budget_states(),
            budget_s: default_budget_s(),
            budget_mb: default_budget_mb(),
        }
    }
}

impl SearchSpec {
    /// The default search.
    pub fn is_default(&self) -> bool {
        *self == SearchSpec::default()
    }
}

fn default_budget_states() -> u64 {
    1_000_000
}
fn default_budget_s() -> f64 {
    60.0
}
fn default_budget_mb() -> f64 {
    1024.0
}

/// What a search looks for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SearchMode {
    /// Greedy best-first search on hFF, then weighted A* to shorten the plan.
    #[default]
    Satisficing,
    /// A* on hmax: a shortest plan.
    Optimal,
}

fn default_backoff() -> u64 {
    500
}

fn default_max_tokens() -> u32 {
    64
}
fn default_timeout() -> f64 {
    60.0
}
fn default_attempts() -> u32 {
    5
}

/// Planner types.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PlannerType {
    /// Any OpenAI-compatible HTTP server.
    Openai,
    /// Reads the world state and the goal; the offline default.
    Oracle,
    /// Completions from a list, in order.
    Scripted,
    /// Completions from a recorded transcript.
    Recorded,
    /// Sees only the prompt text and follows the paper's feedback protocol.
    TextFeedback,
    /// The oracle with an external classical planner (`command:`) on the
    /// model written as PDDL.
    Pddl,
}

/// What constrains a generated line (see `monologue grammar`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Constrain {
    /// Free generation; the line is parsed afterwards.
    #[default]
    None,
    /// A GBNF grammar (llama.cpp, llama-cpp-python).
    Grammar,
    /// A regular expression (vLLM, SGLang guided regex).
    Regex,
    /// The list of every line (guided choice), when it is finite.
    Choice,
    /// A JSON Schema of the line as an object (structured outputs); the
    /// line is rendered from the object the server returns.
    JsonSchema,
}

impl Constrain {
    /// No constraint.
    pub fn is_none(&self) -> bool {
        *self == Constrain::None
    }

    /// The request field it goes in by default.
    pub fn default_field(&self) -> &'static str {
        match self {
            Constrain::None => "",
            Constrain::Grammar => "grammar",
            Constrain::Regex => "guided_regex",
            Constrain::Choice => "guided_choice",
            Constrain::JsonSchema => "response_format",
        }
    }
}

/// How `response_format` carries a JSON Schema.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SchemaStyle {
    /// `{"type": "json_schema", "json_schema": {"name", "strict", "schema"}}`.
    #[default]
    Openai,
    /// `{"type": "json_object", "schema": ...}` (llama-cpp-python).
    LlamaCpp,
}

impl SchemaStyle {
    /// The default style.
    pub fn is_openai(&self) -> bool {
        *self == SchemaStyle::Openai
    }
}

/// How a chat planner lays the prompt out into messages.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MessageLayout {
    /// The whole prompt as one user message.
    #[default]
    Single,
    /// The planner's own lines (few-shot and this episode's) as assistant
    /// turns, everything between them as user turns, ending with the cue.
    Turns,
}

impl MessageLayout {
    /// The default layout.
    pub fn is_single(&self) -> bool {
        *self == MessageLayout::Single
    }
}

/// OpenAI API modes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ApiMode {
    /// `/v1/completions`: the prompt is continued.
    #[default]
    Completions,
    /// `/v1/chat/completions`: the prompt is sent as messages.
    Chat,
}

// ---------------------------------------------------------------- suite

/// An evaluation suite: tasks x variants x seeds.
#[derive(Clone, Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SuiteSpec {
    /// Always `suite` (optional when the file is under `suites/`).
    pub kind: Option<SpecKind>,
    /// The suite's name.
    pub name: String,
    /// Free text.
    pub description: Option<String>,
    /// Task files grouped into families: family -> task files.
    pub families: IndexMap<String, Vec<Spanned<String>>>,
    /// Variants: name -> changes applied to every task.
    #[serde(default)]
    pub variants: IndexMap<String, VariantSpec>,
    /// Episodes (seeds 0..N) per task and variant.
    pub seeds: u32,
    /// The planner file (default: the oracle).
    pub planner: Option<Spanned<String>>,
}

/// Changes a suite variant makes to each task.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VariantSpec {
    /// Replaces the task's feedback channels.
    pub feedback: Option<Vec<Spanned<String>>>,
    /// Turns the env's disturbances on or off.
    pub disturbances: Option<bool>,
    /// The few-shot prefix: a text file (relative to the suite) in place of
    /// the format's, or `none` for no examples. Without it the format's
    /// prefix is shown as the variant's feedback leaves it.
    pub prefix: Option<Spanned<String>>,
    /// A format file (relative to the suite) in place of the task's.
    pub format: Option<Spanned<String>>,
    /// The env's policy and perception changed, merged over the task's
    /// `overrides:` (failure rates, detector noise, disturbance rates).
    pub overrides: Option<EnvOverrides>,
    /// Reset parameters of a process env, merged over the task's `env_params`.
    pub env_params: Option<serde_json::Map<String, serde_json::Value>>,
    /// Fields of the planner file merged over the run's planner
    /// (`temperature`, `model`, `max_tokens`, `search: {budget_states}` ...).
    pub planner: Option<serde_json::Map<String, serde_json::Value>>,
    /// The variant as written (its position in the suite), for merging
    /// `overrides`, `env_params` and `planner` with positions.
    #[serde(skip)]
    #[schemars(skip)]
    pub node: Option<crate::spec::yaml::Node>,
    /// The suite file that wrote it: `prefix` and `format` are relative to
    /// its directory (whichever compiler reads them). `None`: they are
    /// paths as the loader reads them (a recording's variant).
    #[serde(skip)]
    #[schemars(skip)]
    pub written_in: Option<std::path::PathBuf>,
}

/// The word a variant's `prefix:` takes for no few-shot examples.
pub const NO_PREFIX: &str = "none";
