//! Patterns as both renderers and parsers: a pattern compiles to a regex
//! fragment whose capture groups fill the slots, and renders slot values back
//! to the same text. Every slot type renders exactly the text it matched.

use crate::lang::pattern::{Part, Pattern, SlotType};
use serde_json::{Map, Value as Json};

/// Event data: slot name -> value.
pub type Data = Map<String, Json>;

/// A capture group of a compiled regex and the slot it fills.
#[derive(Clone, Debug)]
pub struct Group {
    /// The regex group name.
    pub name: String,
    /// Which event of the match the slot belongs to (caller-defined).
    pub owner: usize,
    /// The slot name.
    pub slot: String,
    /// The slot type.
    pub ty: SlotType,
}

/// Builds regex fragments with uniquely named groups.
#[derive(Clone, Debug, Default)]
pub struct RegexBuilder {
    /// Groups named so far.
    pub groups: Vec<Group>,
    markers: usize,
}

impl RegexBuilder {
    /// A fresh builder.
    pub fn new() -> RegexBuilder {
        RegexBuilder::default()
    }

    /// A regex fragment for `p`; with `owner`, its slots are captured for that owner.
    pub fn fragment(&mut self, p: &Pattern, owner: Option<usize>) -> String {
        let mut re = String::new();
        for part in &p.parts {
            match part {
                Part::Lit(l) => re.push_str(&regex::escape(l)),
                Part::Slot(s) => {
                    let inner = slot_regex(&s.ty);
                    match owner {
                        Some(o) => {
                            let name = format!("g{}", self.groups.len());
                            re.push_str(&format!("(?P<{name}>{inner})"));
                            self.groups.push(Group {
                                name,
                                owner: o,
                                slot: s.name.clone(),
                                ty: s.ty.clone(),
                            });
                        }
                        None => re.push_str(&format!("(?:{inner})")),
                    }
                }
            }
        }
        re
    }

    /// A fresh group name for marking which alternative matched.
    pub fn marker(&mut self) -> String {
        self.markers += 1;
        format!("m{}", self.markers)
    }

    /// Reads the slots of `owner` out of a match.
    pub fn extract(&self, caps: &regex::Captures<'_>, owner: usize) -> Data {
        let mut data = Data::new();
        for g in self.groups.iter().filter(|g| g.owner == owner) {
            if let Some(m) = caps.name(&g.name) {
                data.insert(g.slot.clone(), parse_slot(&g.ty, m.as_str()));
            }
        }
        data
    }
}

fn slot_regex(ty: &SlotType) -> String {
    match ty {
        SlotType::Str | SlotType::Named(_) => r"[^\n]+?".into(),
        SlotType::Word => r"[^\s]+?".into(),
        // At most 18 digits: every such number is an i64, so a number too
        // large to record leaves its line unparsed (kept as written).
        SlotType::Int => "0|-?[1-9][0-9]{0,17}".into(),
        SlotType::Bool { yes, no } => format!("{}|{}", regex::escape(yes), regex::escape(no)),
        SlotType::Choice(alts) => alts
            .iter()
            .map(|a| regex::escape(a))
            .collect::<Vec<_>>()
            .join("|"),
        SlotType::List { quote: None, .. } => r"[^\n]*?".into(),
        SlotType::List {
            sep,
            quote: Some(q),
        } => {
            let q = regex::escape(q);
            let item = format!(r"{q}[^\n{q}]*{q}");
            format!("(?:{item}(?:{}{item})*)?", regex::escape(sep))
        }
    }
}

fn parse_slot(ty: &SlotType, s: &str) -> Json {
    match ty {
        SlotType::Int => s
            .parse::<i64>()
            .map(Json::from)
            .unwrap_or_else(|_| Json::from(s)),
        SlotType::Bool { yes, .. } => Json::Bool(s == yes),
        SlotType::List { sep, quote } => split_list(s, sep, quote.as_deref())
            .into_iter()
            .map(Json::from)
            .collect::<Vec<_>>()
            .into(),
        _ => Json::from(s),
    }
}

/// Splits a rendered list back into items.
pub fn split_list(s: &str, sep: &str, quote: Option<&str>) -> Vec<String> {
    if s.is_empty() {
        return vec![];
    }
    match quote {
        None => s.split(sep).map(str::to_string).collect(),
        Some(q) => {
            let inner = s
                .strip_prefix(q)
                .and_then(|t| t.strip_suffix(q))
                .unwrap_or(s);
            inner
                .split(&format!("{q}{sep}{q}"))
                .map(str::to_string)
                .collect()
        }
    }
}

/// Renders a pattern from slot values. Choices default to their first text.
pub fn render(p: &Pattern, data: &Data) -> Result<String, String> {
    let mut out = String::new();
    for (i, part) in p.parts.iter().enumerate() {
        match part {
            Part::Lit(l) => out.push_str(l),
            Part::Slot(s) => {
                let v = data.get(&s.name);
                match (&s.ty, v) {
                    (SlotType::Choice(alts), None | Some(Json::Null)) => {
                        let agreed = article(alts, &p.parts[i + 1..], data);
                        out.push_str(agreed.or(alts.first().map(String::as_str)).unwrap_or(""))
                    }
                    (_, None | Some(Json::Null)) => {
                        return Err(format!("slot `{}` has no value", s.name));
                    }
                    (ty, Some(v)) => out.push_str(
                        &render_slot(ty, v).map_err(|e| format!("slot `{}`: {e}", s.name))?,
                    ),
                }
            }
        }
    }
    Ok(out)
}

/// For an unfilled choice between `a` and `an` (`{art:"a"|"an"}`), the
/// article that agrees with the word after it: `an` before a vowel letter
/// ("an apple"), `a` otherwise ("a banana"). `None` for other choices, or
/// when what follows is not known.
fn article<'a>(alts: &'a [String], rest: &[Part], data: &Data) -> Option<&'a str> {
    let pick = |w: &str| alts.iter().find(|a| a.as_str() == w).map(String::as_str);
    let (a, an) = (pick("a")?, pick("an")?);
    if alts.len() != 2 {
        return None;
    }
    let mut next = String::new();
    for part in rest {
        match part {
            Part::Lit(l) => next.push_str(l),
            Part::Slot(s) => match data.get(&s.name) {
                Some(Json::String(v)) => next.push_str(v),
                _ => return None,
            },
        }
        if !next.trim_start().is_empty() {
            break;
        }
    }
    let first = next.trim_start().chars().next()?;
    Some(if "aeiouAEIOU".contains(first) { an } else { a })
}

fn render_slot(ty: &SlotType, v: &Json) -> Result<String, String> {
    let text = |v: &Json| -> Result<String, String> {
        match v {
            Json::String(s) if s.contains('\n') => Err("text cannot contain a line break".into()),
            Json::String(s) => Ok(s.clone()),
            Json::Number(n) => Ok(n.to_string()),
            other => Err(format!("expected text, found {other}")),
        }
    };
    match ty {
        SlotType::Str | SlotType::Word | SlotType::Named(_) => {
            let s = text(v)?;
            if s.is_empty() {
                return Err("expected non-empty text".into());
            }
            // What is written must read back as the same value.
            if matches!(ty, SlotType::Word) && s.contains(char::is_whitespace) {
                return Err(format!("a `word` slot holds one word, not {s:?}"));
            }
            Ok(s)
        }
        SlotType::Int => v
            .as_i64()
            .map(|i| i.to_string())
            .ok_or_else(|| format!("expected an integer, found {v}")),
        SlotType::Bool { yes, no } => match v {
            Json::Bool(true) => Ok(yes.clone()),
            Json::Bool(false) => Ok(no.clone()),
            other => Err(format!("expected true or false, found {other}")),
        },
        SlotType::Choice(alts) => {
            let s = text(v)?;
            if alts.contains(&s) {
                Ok(s)
            } else {
                Err(format!(
                    "{s:?} is not one of {}",
                    alts.iter()
                        .map(|a| format!("{a:?}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            }
        }
        SlotType::List { sep, quote } => {
            let items = v
                .as_array()
                .ok_or_else(|| format!("expected a list, found {v}"))?;
            let q = quote.as_deref().unwrap_or("");
            let parts = items
                .iter()
                .map(|i| text(i).map(|s| format!("{q}{s}{q}")))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(parts.join(sep))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::pattern::parse;

    fn roundtrip(pat: &str, line: &str) -> Data {
        let p = parse(pat).unwrap();
        let mut b = RegexBuilder::new();
        let re = regex::Regex::new(&format!("^(?:{})$", b.fragment(&p, Some(0)))).unwrap();
        let caps = re
            .captures(line)
            .unwrap_or_else(|| panic!("{pat} does not match {line}"));
        let data = b.extract(&caps, 0);
        assert_eq!(render(&p, &data).unwrap(), line);
        data
    }

    #[test]
    fn a_word_slot_renders_one_word_only() {
        let p = parse("go to {room:word}").unwrap();
        let mut d = Data::new();
        d.insert("room".into(), "hall".into());
        assert_eq!(render(&p, &d).unwrap(), "go to hall");
        d.insert("room".into(), "living room".into());
        assert!(render(&p, &d).unwrap_err().contains("one word"));
    }

    #[test]
    fn articles_agree_with_the_word_after_them() {
        let p = parse(r#"find {art:"a"|"an"} {o:object}"#).unwrap();
        let mut d = Data::new();
        d.insert("o".into(), "apple".into());
        assert_eq!(render(&p, &d).unwrap(), "find an apple");
        d.insert("o".into(), "banana".into());
        assert_eq!(render(&p, &d).unwrap(), "find a banana");
        // A written article stays as written.
        d.insert("art".into(), "a".into());
        d.insert("o".into(), "apple".into());
        assert_eq!(render(&p, &d).unwrap(), "find a apple");
    }

    #[test]
    fn quoted_lists_round_trip() {
        let d = roundtrip(
            "Scene: Visible objects are [{visible:list(\", \", \"\\\"\")}]",
            "Scene: Visible objects are [\"cyan block\", \"yellow block\"]",
        );
        assert_eq!(
            d["visible"],
            serde_json::json!(["cyan block", "yellow block"])
        );
        let d = roundtrip(
            "Scene: Occluded objects are [{o:list(\", \", \"\\\"\")}]",
            "Scene: Occluded objects are []",
        );
        assert_eq!(d["o"], serde_json::json!([]));
    }

    #[test]
    fn choices_record_the_variant() {
        let d = roundtrip(
            "go to {det:\"the \"|\"\"}{location:location}",
            "go to microwave",
        );
        assert_eq!(d["det"], "");
        let d = roundtrip(
            "go to {det:\"the \"|\"\"}{location:location}",
            "go to the microwave",
        );
        assert_eq!(d["det"], "the ");
    }

    #[test]
    fn bools_and_ints() {
        let d = roundtrip(
            "{n:int}. [success: {ok:bool(yes, no)}]",
            "12. [success: no]",
        );
        assert_eq!(d["n"], 12);
        assert_eq!(d["ok"], false);
    }
}
