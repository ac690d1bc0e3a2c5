//! The pattern language: AST and parser. Matching and rendering live in
//! `prompt::pattern`.

use super::{LangError, from_pest};
use crate::error::names_hint;
use crate::spec::types::ArgType;
use pest::Parser as _;
use pest::iterators::Pair;

mod parser {
    #[derive(pest_derive::Parser)]
    #[grammar = "../grammar/pattern.pest"]
    pub struct PatternParser;
}
use parser::{PatternParser, Rule};

/// A parsed pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    /// Literal text and slots, in order.
    pub parts: Vec<Part>,
}

/// A piece of a pattern.
#[derive(Clone, Debug, PartialEq)]
pub enum Part {
    /// Literal text.
    Lit(String),
    Slot(Slot),
}

/// A typed hole in a pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct Slot {
    /// Its name (the key in the event's data).
    pub name: String,
    /// Its type.
    pub ty: SlotType,
    /// Byte range of the whole `{...}` in the pattern text.
    pub span: (usize, usize),
}

/// Slot types.
#[derive(Clone, Debug, PartialEq)]
pub enum SlotType {
    /// Any non-empty text on one line (`str`, the default).
    Str,
    /// Text without spaces.
    Word,
    /// An integer.
    Int,
    /// A boolean written as one of two words: `bool(True, False)`.
    Bool {
        /// Text for true.
        yes: String,
        /// Text for false.
        no: String,
    },
    /// One of fixed texts, recorded as written: `"the "|"a "|""`.
    Choice(Vec<String>),
    /// A list joined by `sep`, items optionally quoted: `list(", ", "\"")`.
    List {
        /// Separator.
        sep: String,
        /// Quote around each item.
        quote: Option<String>,
    },
    /// Text naming a thing of the env's vocabulary: `object`, `place`, ...
    Named(ArgType),
}

impl SlotType {
    /// The type as written in a pattern.
    pub fn describe(&self) -> String {
        match self {
            SlotType::Str => "str".into(),
            SlotType::Word => "word".into(),
            SlotType::Int => "int".into(),
            SlotType::Bool { yes, no } => format!("bool({yes}, {no})"),
            SlotType::Choice(c) => c
                .iter()
                .map(|x| format!("{x:?}"))
                .collect::<Vec<_>>()
                .join("|"),
            SlotType::List { sep, quote: None } => format!("list({sep:?})"),
            SlotType::List {
                sep,
                quote: Some(q),
            } => format!("list({sep:?}, {q:?})"),
            SlotType::Named(t) => t.name().into(),
        }
    }
}

/// Slot type names a pattern may use.
pub const TYPE_NAMES: &[&str] = &[
    "str", "word", "int", "bool", "list", "object", "place", "location", "drawer", "color",
    "action",
];

/// The slot name that no pattern may use (events keep their rendered text there).
pub const RESERVED_SLOT: &str = "text";

impl Pattern {
    /// The slots, in order.
    pub fn slots(&self) -> impl Iterator<Item = &Slot> {
        self.parts.iter().filter_map(|p| match p {
            Part::Slot(s) => Some(s),
            Part::Lit(_) => None,
        })
    }

    /// True when the pattern has no slots.
    pub fn is_constant(&self) -> bool {
        self.slots().next().is_none()
    }
}

/// Parses a pattern.
pub fn parse(src: &str) -> Result<Pattern, LangError> {
    let mut pairs = PatternParser::parse(Rule::pattern, src).map_err(|e| {
        let mut err = from_pest(e, src, "pattern");
        if src[err.span.0.min(src.len())..].starts_with('}') {
            err.message = "pattern syntax: a `}` with no `{` before it".into();
            err = err.hint("write `}}` for a literal brace");
        } else if err.message.contains("found the end of the text") && src.contains('{') {
            let open = src.rfind('{').unwrap_or(0);
            err = LangError::new(
                "pattern syntax: this slot is not closed with `}`",
                (open, src.len()),
            )
            .hint("close it as `{name:type}`; write `{{` for a literal brace");
        }
        err
    })?;
    let top = pairs
        .next()
        .ok_or_else(|| LangError::new("empty pattern", (0, 0)))?;
    let mut parts: Vec<Part> = vec![];
    let mut seen: Vec<String> = vec![];
    for p in top.into_inner() {
        let lit = match p.as_rule() {
            Rule::lbrace => Some("{".to_string()),
            Rule::rbrace => Some("}".to_string()),
            Rule::literal => Some(p.as_str().to_string()),
            Rule::slot => {
                let slot = slot(p)?;
                if slot.name == RESERVED_SLOT {
                    return Err(
                        LangError::new("a slot cannot be called `text`", slot.span).hint(
                            "`text` is reserved for an event's rendered line; pick another name",
                        ),
                    );
                }
                if seen.contains(&slot.name) {
                    return Err(LangError::new(
                        format!("slot `{}` appears twice", slot.name),
                        slot.span,
                    )
                    .hint("give each slot of a pattern its own name"));
                }
                if let Some(Part::Slot(prev)) = parts.last()
                    && !matches!(
                        prev.ty,
                        SlotType::Choice(_) | SlotType::Int | SlotType::Bool { .. }
                    )
                    && !matches!(
                        slot.ty,
                        SlotType::Choice(_) | SlotType::Int | SlotType::Bool { .. }
                    )
                {
                    return Err(LangError::new(
                        format!(
                            "slots `{}` and `{}` touch, so text between them cannot be split",
                            prev.name, slot.name
                        ),
                        slot.span,
                    )
                    .hint("put literal text between two free-text slots"));
                }
                seen.push(slot.name.clone());
                parts.push(Part::Slot(slot));
                None
            }
            _ => None,
        };
        if let Some(l) = lit {
            match parts.last_mut() {
                Some(Part::Lit(prev)) => prev.push_str(&l),
                _ => parts.push(Part::Lit(l)),
            }
        }
    }
    Ok(Pattern { parts })
}

fn span(p: &Pair<Rule>) -> (usize, usize) {
    (p.as_span().start(), p.as_span().end())
}

fn quoted(p: Pair<Rule>) -> String {
    super::expr::unescape(p.into_inner().next().map(|q| q.as_str()).unwrap_or(""))
}

fn slot(p: Pair<Rule>) -> Result<Slot, LangError> {
    let s = span(&p);
    let mut name = String::new();
    let mut optional = false;
    let mut ty = SlotType::Str;
    let mut explicit = false;
    for q in p.into_inner() {
        match q.as_rule() {
            Rule::slot_name => name = q.as_str().to_string(),
            Rule::opt_mark => optional = true,
            Rule::slot_type => {
                explicit = true;
                ty = slot_type(q)?;
            }
            _ => {}
        }
    }
    if optional {
        match &mut ty {
            SlotType::Choice(c) => {
                if !c.iter().any(String::is_empty) {
                    c.push(String::new());
                }
            }
            _ if !explicit => {
                return Err(
                    LangError::new(format!("optional slot `{name}` needs its text"), s).hint(
                        format!("write `{{{name}?:\"the \"}}`: the text, or nothing"),
                    ),
                );
            }
            _ => {
                return Err(LangError::new(
                    format!(
                        "only a choice can be optional, `{name}` is {}",
                        ty.describe()
                    ),
                    s,
                )
                .hint(format!(
                    "write `{{{name}?:\"text\"}}` or `{{{name}:\"a\"|\"b\"|\"\"}}`"
                )));
            }
        }
    }
    Ok(Slot { name, ty, span: s })
}

fn slot_type(p: Pair<Rule>) -> Result<SlotType, LangError> {
    let s = span(&p);
    let inner = p
        .into_inner()
        .next()
        .ok_or_else(|| LangError::new("missing slot type", s))?;
    match inner.as_rule() {
        Rule::choice => {
            let alts: Vec<String> = inner.into_inner().map(quoted).collect();
            Ok(SlotType::Choice(alts))
        }
        _ => {
            let mut it = inner.into_inner();
            let tname = it
                .next()
                .ok_or_else(|| LangError::new("missing slot type", s))?;
            let tspan = span(&tname);
            let args: Vec<(String, (usize, usize))> = it
                .map(|a| {
                    let sp = span(&a);
                    let v = match a.as_rule() {
                        Rule::quoted => quoted(a),
                        _ => a.as_str().to_string(),
                    };
                    (v, sp)
                })
                .collect();
            let nargs = |want: &[usize], usage: &str| -> Result<(), LangError> {
                if want.contains(&args.len()) {
                    Ok(())
                } else {
                    Err(
                        LangError::new(format!("`{}` takes {}", tname.as_str(), usage), s)
                            .hint(format!("write {usage}")),
                    )
                }
            };
            let ty = match tname.as_str() {
                "str" => SlotType::Str,
                "word" => SlotType::Word,
                "int" => SlotType::Int,
                "bool" => {
                    nargs(
                        &[2],
                        "`bool(TRUE_TEXT, FALSE_TEXT)`, e.g. `bool(True, False)`",
                    )?;
                    if args[0].0 == args[1].0 || args[0].0.is_empty() || args[1].0.is_empty() {
                        return Err(LangError::new(
                            "the two words of a bool must differ and not be empty",
                            s,
                        ));
                    }
                    SlotType::Bool {
                        yes: args[0].0.clone(),
                        no: args[1].0.clone(),
                    }
                }
                "list" => {
                    nargs(
                        &[1, 2],
                        "`list(\", \")` or `list(\", \", \"\\\"\")` (separator, then quote)",
                    )?;
                    if args[0].0.is_empty() {
                        return Err(LangError::new(
                            "a list separator cannot be empty",
                            args[0].1,
                        ));
                    }
                    SlotType::List {
                        sep: args[0].0.clone(),
                        quote: args.get(1).map(|a| a.0.clone()).filter(|q| !q.is_empty()),
                    }
                }
                "object" => SlotType::Named(ArgType::Object),
                "place" => SlotType::Named(ArgType::Place),
                "location" => SlotType::Named(ArgType::Location),
                "drawer" => SlotType::Named(ArgType::Drawer),
                "color" => SlotType::Named(ArgType::Color),
                "action" => SlotType::Named(ArgType::Action),
                other => {
                    return Err(
                        LangError::new(format!("unknown slot type `{other}`"), tspan)
                            .hint(names_hint(other, "slot types", TYPE_NAMES)),
                    );
                }
            };
            if !matches!(ty, SlotType::Bool { .. } | SlotType::List { .. }) && !args.is_empty() {
                return Err(LangError::new(
                    format!("`{}` takes no arguments", tname.as_str()),
                    s,
                ));
            }
            Ok(ty)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_kitchen_pattern() {
        let p = parse("pick up {det:\"the \"|\"a \"|\"\"}{object:object}").unwrap();
        assert_eq!(p.parts.len(), 3);
        let Part::Slot(s) = &p.parts[1] else { panic!() };
        assert_eq!(
            s.ty,
            SlotType::Choice(vec!["the ".into(), "a ".into(), "".into()])
        );
    }

    #[test]
    fn literal_brackets_and_braces() {
        let p = parse("[success: {ok:bool(yes, no)}] {{x}}").unwrap();
        assert_eq!(p.parts[0], Part::Lit("[success: ".into()));
        assert_eq!(p.parts[2], Part::Lit("] {x}".into()));
    }

    #[test]
    fn optional_shorthand() {
        let p = parse("go to {det?:\"the \"}{location:location}").unwrap();
        let Part::Slot(s) = &p.parts[1] else { panic!() };
        assert_eq!(s.ty, SlotType::Choice(vec!["the ".into(), "".into()]));
    }

    #[test]
    fn rejects_text_slot_and_unknown_type() {
        assert!(parse("{text}").unwrap_err().message.contains("text"));
        let e = parse("{a:objct}").unwrap_err();
        assert!(e.hint.unwrap().contains("object"));
    }
}
