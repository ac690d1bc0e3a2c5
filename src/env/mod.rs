//! Environments: the vocabulary of an env file, the symbolic world state,
//! scene sampling, and what each backend offers to specs (feedback channels
//! and their fields, functions usable in expressions).

pub mod scene;
pub mod world;

use crate::spec::types::{Backend, EnvSpec, LocationSpec, ObjectKind};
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
}

/// Everything an env file lets specs name.
#[derive(Clone, Debug)]
pub struct Vocab {
    /// The backend.
    pub backend: Backend,
    /// Every nameable object, in vocabulary order.
    pub objects: IndexMap<String, ObjInfo>,
    /// Object kinds.
    pub kinds: IndexMap<String, ObjectKind>,
    /// Colors.
    pub colors: IndexMap<String, [u8; 3]>,
    /// Locations.
    pub locations: IndexMap<String, LocationSpec>,
    /// Every category any object has.
    pub categories: Vec<String>,
    /// Every drawer of every location.
    pub drawers: Vec<String>,
    /// Every location tag.
    pub tags: Vec<String>,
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
                        ObjInfo {
                            name,
                            kind: Some(kname.clone()),
                            color: Some(color.clone()),
                            categories: kind.categories.clone(),
                        },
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
            objects.insert(
                name.clone(),
                ObjInfo {
                    name: name.clone(),
                    kind: o.kind.clone(),
                    color: o.color.clone(),
                    categories,
                },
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
        Vocab {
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
    /// A category.
    Category,
    /// A location (or, where `Place`, an object).
    Location,
    /// An object or a location.
    Place,
    /// An object.
    Object,
    /// A drawer.
    Drawer,
    /// A color.
    Color,
    /// A location tag.
    Tag,
}

/// A function signature: name, parameters, how many are optional.
#[derive(Clone, Copy, Debug)]
pub struct Signature {
    /// Function name.
    pub name: &'static str,
    /// Parameter kinds.
    pub params: &'static [Param],
    /// How many trailing parameters may be left out.
    pub optional: usize,
    /// What it does (for hints and docs).
    pub doc: &'static str,
}

const fn sig(
    name: &'static str,
    params: &'static [Param],
    optional: usize,
    doc: &'static str,
) -> Signature {
    Signature {
        name,
        params,
        optional,
        doc,
    }
}

/// Functions of the scene sampler (draws, start facts, requirements, slots).
pub const SAMPLER_FUNCTIONS: &[Signature] = &[
    sig(
        "of_kind",
        &[Param::Kind],
        0,
        "every vocabulary object of a kind",
    ),
    sig(
        "in_category",
        &[Param::Category],
        0,
        "every vocabulary object in a category",
    ),
    sig("tagged", &[Param::Tag], 0, "every location with a tag"),
    sig(
        "sample",
        &[Param::Any, Param::Any, Param::Any],
        1,
        "sample(list, n) or sample(list, min, max): distinct random items",
    ),
    sig("choice", &[Param::Any], 0, "one random item"),
    sig("shuffle", &[Param::Any], 0, "the items in random order"),
    sig("color", &[Param::Object], 0, "an object's color"),
    sig(
        "colors_of",
        &[Param::Any],
        0,
        "the colors of a list of objects",
    ),
    sig(
        "colored",
        &[Param::Kind, Param::Any],
        0,
        "the objects of a kind in the given colors",
    ),
    sig(
        "on",
        &[Param::Object, Param::Place],
        0,
        "start fact: a on b",
    ),
    sig(
        "in",
        &[Param::Object, Param::Place],
        0,
        "start fact: a in b",
    ),
    sig(
        "at",
        &[Param::Object, Param::Place],
        0,
        "start fact: a at a location",
    ),
];

/// Functions over the world state (goals, flow conditions, `when` guards).
pub const WORLD_FUNCTIONS: &[Signature] = &[
    sig(
        "on",
        &[Param::Object, Param::Place],
        0,
        "a rests on b (the paper's success rule)",
    ),
    sig(
        "in",
        &[Param::Object, Param::Place],
        0,
        "a is in b (a bowl, a drawer)",
    ),
    sig(
        "at",
        &[Param::Object, Param::Place],
        0,
        "a is at a location",
    ),
    sig("stacked", &[Param::Any], 0, "the objects form one tower"),
    sig(
        "is",
        &[Param::Object, Param::Category],
        0,
        "an object is in a category",
    ),
    sig("color", &[Param::Object], 0, "an object's color"),
    sig("kind", &[Param::Object], 0, "an object's kind"),
    sig("tagged", &[Param::Tag], 0, "every location with a tag"),
    sig("open", &[Param::Drawer], 0, "a drawer is open"),
    sig("bottom", &[Param::Any], 0, "the lowest object of a tower"),
    sig(
        "location_of",
        &[Param::Object],
        0,
        "the named location an object is at, or none",
    ),
];

/// Names of the world state every backend offers.
pub fn world_vars(vocab: &Vocab) -> Vec<String> {
    let mut v = vec![
        "objects".to_string(),
        "locations".to_string(),
        "held".to_string(),
        "robot".to_string(),
    ];
    for k in vocab.kinds.keys() {
        v.push(Vocab::plural(k));
    }
    v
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

/// Feedback channels of a backend.
pub fn channels(backend: Backend) -> &'static [&'static str] {
    match backend {
        Backend::Tabletop => &["objects", "success", "scene"],
        Backend::Kitchen => &["success", "scene"],
    }
}

/// The fields a channel's events carry (tabletop `objects` also has one list per kind).
pub fn channel_fields(vocab: &Vocab, channel: &str) -> Option<Vec<String>> {
    let fixed: &[&str] = match (vocab.backend, channel) {
        (Backend::Tabletop, "objects") => &["objects", "visible", "occluded"],
        (_, "success") => &["ok"],
        (Backend::Tabletop, "scene") => &["done"],
        (Backend::Kitchen, "scene") => &["seen"],
        _ => return None,
    };
    let mut v: Vec<String> = fixed.iter().map(|s| s.to_string()).collect();
    if channel == "objects" {
        v.extend(vocab.kinds.keys().map(|k| Vocab::plural(k)));
    }
    Some(v)
}

/// The channel that `ask human` and `listen human` need.
pub const HUMAN_CHANNEL: &str = "human";
