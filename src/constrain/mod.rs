//! The language of the next line a planner may write, from what the format
//! and the env already know: the plan kind's forms, their slot types, and
//! the vocabulary of this step (the scene's objects, the env's locations,
//! drawers and colors, a process env's valid actions). The same language
//! is given in the forms servers accept for constrained decoding: a GBNF
//! grammar (llama.cpp), a regular expression (vLLM, SGLang), the finite
//! list of lines (guided choice; also SayCan's candidates), and a JSON
//! Schema (structured outputs) whose objects render back to the line.

mod gbnf;

pub use gbnf::to_gbnf;

use crate::compile::CompiledTask;
use crate::env::Environment;
use crate::lang::pattern::{Part, Pattern, SlotType};
use crate::prompt::pattern::{Data, render};
use crate::spec::types::{ArgType, SkillArg};
use serde_json::{Value as Json, json};

/// The most lines [`Line::choices`] lists.
pub const MAX_CHOICES: usize = 5_000;

/// A language of text, as a tree.
#[derive(Clone, Debug, PartialEq)]
pub enum Lang {
    /// This exact text.
    Lit(String),
    /// One of these.
    Alt(Vec<Lang>),
    /// These in order.
    Seq(Vec<Lang>),
    /// This or nothing.
    Opt(Box<Lang>),
    /// Any text on one line (at least one character); `no_space`: no blanks either.
    Text { no_space: bool },
    /// An integer.
    Int,
    /// A list slot's text: items joined by `sep`, each in `quote` if it
    /// has one (then an item holds no quote); empty for no items.
    List { sep: String, quote: Option<String> },
}

/// One form of the planned kind, with its slots' values.
#[derive(Clone, Debug)]
pub struct FormLang {
    /// The form's name.
    pub name: String,
    /// Per slot of the pattern: its name, type, and the values it takes
    /// now (`None`: free text or a number).
    pub slots: Vec<(String, SlotType, Option<Vec<String>>)>,
    /// The form's text.
    pub lang: Lang,
}

/// What a planner may write at a Plan node: the join, one of the kind's
/// forms, then the suffix groups (inline kinds such as " and continue").
#[derive(Clone, Debug)]
pub struct Line {
    /// The planned kind (an index into the format's kinds).
    pub kind: usize,
    /// The Plan node's suffix groups: inline kinds, and whether optional.
    pub groups: Vec<(Vec<usize>, bool)>,
    /// The text between the cue and the form (`" "`).
    pub join: String,
    pub forms: Vec<FormLang>,
    /// Per suffix group: its alternatives (the inline kinds' forms), and
    /// whether it may be left out.
    pub suffixes: Vec<(Vec<Lang>, bool)>,
    /// The vocabulary the slots' values came from.
    pub vocab: StepNames,
}

/// The values a slot of a pattern takes now, or `None` for free text;
/// `kind`: the kind the skill's argument written there is typed by.
fn slot_values(
    ty: &SlotType,
    kind: Option<&str>,
    vocab: &StepNames,
) -> (Lang, Option<Vec<String>>) {
    let alts = |v: &[String]| {
        (
            Lang::Alt(v.iter().cloned().map(Lang::Lit).collect()),
            Some(v.to_vec()),
        )
    };
    match ty {
        SlotType::Choice(c) => alts(c),
        SlotType::Bool { yes, no } => alts(&[yes.clone(), no.clone()]),
        SlotType::Int => (Lang::Int, None),
        SlotType::Str => (Lang::Text { no_space: false }, None),
        SlotType::Word => (Lang::Text { no_space: true }, None),
        SlotType::List { sep, quote } => (
            Lang::List {
                sep: sep.clone(),
                quote: quote.clone(),
            },
            None,
        ),
        SlotType::Named(a) => match vocab.values_of(&SkillArg {
            ty: *a,
            kind: kind.map(str::to_string),
        }) {
            Some(v) if !v.is_empty() => alts(&v),
            _ => (Lang::Text { no_space: false }, None),
        },
    }
}

/// The names a step offers, per argument type.
#[derive(Clone, Debug, Default)]
pub struct StepNames {
    pub objects: Vec<String>,
    /// The kind of each object of `objects` that has one.
    pub kinds: std::collections::HashMap<String, String>,
    pub locations: Vec<String>,
    pub drawers: Vec<String>,
    pub colors: Vec<String>,
    /// A process env's valid actions now.
    pub actions: Option<Vec<String>>,
}

impl StepNames {
    /// The vocabulary of this step: the world's objects (the scene, not the
    /// whole vocabulary), the env's locations, drawers and colors, and the
    /// valid actions of an env that lists them.
    pub fn now(env: &dyn Environment) -> StepNames {
        let w = env.world();
        StepNames {
            objects: w.objects.iter().map(|o| o.info.name.clone()).collect(),
            kinds: w
                .objects
                .iter()
                .filter_map(|o| Some((o.info.name.clone(), o.info.kind.clone()?)))
                .collect(),
            locations: w.vocab.locations.keys().cloned().collect(),
            drawers: w.vocab.drawers.clone(),
            colors: w.vocab.colors.keys().cloned().collect(),
            actions: env.valid_actions(),
        }
    }

    /// The values an argument of type `a` takes now (`None`: free text,
    /// or an env that does not list its actions). SayCan's candidates
    /// come from here too.
    pub fn values(&self, a: ArgType) -> Option<Vec<String>> {
        Some(match a {
            ArgType::Object => self.objects.clone(),
            ArgType::Location => self.locations.clone(),
            ArgType::Place => self
                .objects
                .iter()
                .chain(&self.locations)
                .cloned()
                .collect(),
            ArgType::Drawer => self.drawers.clone(),
            ArgType::Color => self.colors.clone(),
            ArgType::Action => self.actions.clone()?,
            ArgType::Str | ArgType::Int => return None,
        })
    }

    /// The values a skill's argument takes now: [`StepNames::values`] of
    /// its type, only the objects of its kind if it has one.
    pub fn values_of(&self, arg: &SkillArg) -> Option<Vec<String>> {
        let all = self.values(arg.ty)?;
        let Some(kind) = &arg.kind else {
            return Some(all);
        };
        let of_kind = |o: &String| self.kinds.get(o) == Some(kind);
        Some(
            all.into_iter()
                .filter(|v| of_kind(v) || !self.objects.contains(v))
                .collect(),
        )
    }
}

type Slots = Vec<(String, SlotType, Option<Vec<String>>)>;

/// A pattern's language; `args`: the typed arguments of the skill the
/// form writes (a slot for an argument typed by a kind takes only objects
/// of that kind).
fn pattern_lang(
    p: &Pattern,
    args: Option<&indexmap::IndexMap<String, SkillArg>>,
    vocab: &StepNames,
) -> (Lang, Slots) {
    let mut seq = vec![];
    let mut slots = vec![];
    for part in &p.parts {
        match part {
            Part::Lit(l) => seq.push(Lang::Lit(l.clone())),
            Part::Slot(s) => {
                let kind = args
                    .and_then(|a| a.get(&s.name))
                    .and_then(|a| a.kind.as_deref());
                let (l, values) = slot_values(&s.ty, kind, vocab);
                seq.push(l);
                slots.push((s.name.clone(), s.ty.clone(), values));
            }
        }
    }
    (Lang::Seq(seq), slots)
}

impl Line {
    /// The line a Plan node of `kind` (with these suffix groups) may take now.
    pub fn of(
        task: &CompiledTask,
        kind: usize,
        suffixes: &[(Vec<usize>, bool)],
        vocab: &StepNames,
    ) -> Line {
        let fmt = &task.format.format;
        let k = &fmt.kinds[kind];
        let forms = k
            .forms
            .iter()
            .map(|f| {
                let args = task.env.spec.skills.get(&f.skill);
                let (lang, slots) = pattern_lang(&f.pattern, args, vocab);
                FormLang {
                    name: f.name.clone(),
                    slots,
                    lang,
                }
            })
            .collect();
        let groups = suffixes;
        let suffixes: Vec<(Vec<Lang>, bool)> = suffixes
            .iter()
            .map(|(kinds, optional)| {
                let forms: Vec<Lang> = kinds
                    .iter()
                    .flat_map(|&s| fmt.kinds[s].forms.iter())
                    .map(|f| pattern_lang(&f.pattern, task.env.spec.skills.get(&f.skill), vocab).0)
                    .collect();
                (forms, *optional)
            })
            .filter(|(forms, _)| !forms.is_empty())
            .collect();
        Line {
            kind,
            groups: groups.to_vec(),
            vocab: vocab.clone(),
            join: k.join.clone(),
            forms,
            suffixes,
        }
    }

    /// The whole line as one language.
    pub fn lang(&self) -> Lang {
        let mut seq = vec![Lang::Lit(self.join.clone())];
        seq.push(Lang::Alt(
            self.forms.iter().map(|f| f.lang.clone()).collect(),
        ));
        for (forms, optional) in &self.suffixes {
            let alt = Lang::Alt(forms.clone());
            seq.push(if *optional {
                Lang::Opt(Box::new(alt))
            } else {
                alt
            });
        }
        Lang::Seq(seq)
    }

    /// A regular expression matching exactly the lines (anchored).
    pub fn regex(&self) -> String {
        format!("^{}$", regex_of(&self.lang()))
    }

    /// The GBNF grammar of the lines (`root` is the line).
    pub fn gbnf(&self) -> String {
        to_gbnf(&self.lang())
    }

    /// Every line, when there are at most [`MAX_CHOICES`] and none has free text.
    pub fn choices(&self) -> Option<Vec<String>> {
        expand(&self.lang(), MAX_CHOICES)
    }

    /// A JSON Schema of the lines as objects: `{"line": {...}}` where
    /// `form` names the form, one property per slot (an enum where the
    /// values are known), `then0`, `then1`... the suffix texts. [`Line::render_json`] makes the line of such an object.
    pub fn json_schema(&self) -> Json {
        let branches: Vec<Json> = self
            .forms
            .iter()
            .map(|f| {
                let mut props = serde_json::Map::new();
                props.insert("form".into(), json!({"const": f.name}));
                let mut required = vec![json!("form")];
                for (name, ty, values) in &f.slots {
                    let p = slot_schema(ty, values.as_deref());
                    props.insert(name.clone(), p);
                    required.push(json!(name));
                }
                for (i, (forms, optional)) in self.suffixes.iter().enumerate() {
                    let p = match expand(&Lang::Alt(forms.clone()), MAX_CHOICES) {
                        Some(texts) => {
                            let mut v: Vec<Json> = texts.iter().map(|t| json!(t)).collect();
                            if *optional {
                                v.push(json!(""));
                            }
                            json!({"type": "string", "enum": v})
                        }
                        None => {
                            let alt = regex_of(&Lang::Alt(forms.clone()));
                            let q = if *optional { "?" } else { "" };
                            json!({"type": "string", "pattern": format!("^(?:{alt}){q}$")})
                        }
                    };
                    props.insert(format!("then{i}"), p);
                    required.push(json!(format!("then{i}")));
                }
                json!({"type": "object", "properties": props, "required": required, "additionalProperties": false})
            })
            .collect();
        // Structured-output APIs want an object at the root.
        json!({
            "type": "object",
            "properties": {"line": {"anyOf": branches}},
            "required": ["line"],
            "additionalProperties": false,
        })
    }

    /// The line a JSON object of [`Line::json_schema`] stands for.
    pub fn render_json(&self, task: &CompiledTask, v: &Json) -> Result<String, String> {
        let o = v
            .get("line")
            .and_then(Json::as_object)
            .ok_or("not an object with a `line` object")?;
        let name = o.get("form").and_then(Json::as_str).ok_or("no `form`")?;
        let k = &task.format.format.kinds[self.kind];
        let form = k
            .forms
            .iter()
            .find(|f| f.name == name)
            .ok_or_else(|| format!("no form `{name}`"))?;
        let data: Data = o
            .iter()
            .filter(|(key, _)| *key != "form" && !key.starts_with("then"))
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect();
        let mut line = format!("{}{}", self.join, render(&form.pattern, &data)?);
        for i in 0..self.suffixes.len() {
            if let Some(t) = o.get(&format!("then{i}")).and_then(Json::as_str) {
                line.push_str(t);
            }
        }
        Ok(line)
    }
}

/// The JSON Schema of one slot's value, as `render` takes it.
fn slot_schema(ty: &SlotType, values: Option<&[String]>) -> Json {
    let line = json!({"type": "string", "minLength": 1, "pattern": "^[^\\n]+$"});
    match (ty, values) {
        (SlotType::Bool { .. }, _) => json!({"type": "boolean"}),
        (SlotType::Int, _) => json!({"type": "integer"}),
        (SlotType::List { quote: None, .. }, _) => json!({"type": "array", "items": line}),
        (SlotType::List { quote: Some(q), .. }, _) => {
            let item = format!("^[^\\n{}]*$", regex::escape(q));
            json!({"type": "array", "items": {"type": "string", "pattern": item}})
        }
        (SlotType::Word, None) => json!({"type": "string", "pattern": "^[^\\s]+$"}),
        (_, Some(v)) => json!({"type": "string", "enum": v}),
        (_, None) => line,
    }
}

/// A regex fragment for a language.
fn regex_of(l: &Lang) -> String {
    match l {
        Lang::Lit(s) => regex::escape(s),
        Lang::Alt(items) => format!(
            "(?:{})",
            items.iter().map(regex_of).collect::<Vec<_>>().join("|")
        ),
        Lang::Seq(items) => items.iter().map(regex_of).collect(),
        Lang::Opt(x) => format!("(?:{})?", regex_of(x)),
        Lang::Text { no_space: false } => r"[^\n]+".into(),
        Lang::Text { no_space: true } => r"[^\s]+".into(),
        Lang::Int => "(?:0|-?[1-9][0-9]{0,17})".into(),
        Lang::List { quote: None, .. } => r"[^\n]*".into(),
        Lang::List {
            sep,
            quote: Some(q),
        } => {
            let q = regex::escape(q);
            let item = format!(r"{q}[^\n{q}]*{q}");
            format!("(?:{item}(?:{}{item})*)?", regex::escape(sep))
        }
    }
}

/// Every string of a finite language, or `None` past `cap` or for free text.
fn expand(l: &Lang, cap: usize) -> Option<Vec<String>> {
    Some(match l {
        Lang::Lit(s) => vec![s.clone()],
        Lang::Alt(items) => {
            let mut out = vec![];
            for i in items {
                out.extend(expand(i, cap)?);
                if out.len() > cap {
                    return None;
                }
            }
            out
        }
        Lang::Seq(items) => {
            let mut out = vec![String::new()];
            for i in items {
                let tails = expand(i, cap)?;
                if out.len().saturating_mul(tails.len()) > cap {
                    return None;
                }
                out = out
                    .iter()
                    .flat_map(|h| tails.iter().map(move |t| format!("{h}{t}")))
                    .collect();
            }
            out
        }
        Lang::Opt(x) => {
            let mut v = vec![String::new()];
            v.extend(expand(x, cap)?);
            v
        }
        Lang::Text { .. } | Lang::Int | Lang::List { .. } => return None,
    })
}
