//! GBNF, the grammar language of llama.cpp: `root ::= ...`, double-quoted
//! literals, character classes, `|`, `( )`, `?`, `*`, `+`. Alternatives of
//! three or more literals (a slot's values) become named rules, shared
//! where two slots take the same values, so the grammar stays readable.

use super::Lang;
use std::fmt::Write;

/// The GBNF grammar of a language; its `root` rule is the language.
pub fn to_gbnf(l: &Lang) -> String {
    let mut rules = Rules::default();
    let root = rules.expr(l);
    let mut out = format!("root ::= {root}\n");
    for (name, body) in &rules.named {
        let _ = writeln!(out, "{name} ::= {body}");
    }
    if rules.int {
        out.push_str("int ::= \"0\" | \"-\"? [1-9] [0-9]*\n");
    }
    out
}

#[derive(Default)]
struct Rules {
    /// Named rules, in the order first used: name, body.
    named: Vec<(String, String)>,
    int: bool,
}

impl Rules {
    fn expr(&mut self, l: &Lang) -> String {
        match l {
            Lang::Lit(s) if s.is_empty() => "\"\"".into(),
            Lang::Lit(s) => literal(s),
            Lang::Alt(items) if items.len() >= 3 && items.iter().all(|i| matches!(i, Lang::Lit(_))) => {
                let body = items.iter().map(|i| self.expr(i)).collect::<Vec<_>>().join(" | ");
                self.named_rule(body)
            }
            Lang::Alt(items) if items.is_empty() => "[^\\x00-\\U0010FFFF]".into(),
            Lang::Alt(items) => {
                let alts: Vec<String> = items.iter().map(|i| self.expr(i)).collect();
                format!("( {} )", alts.join(" | "))
            }
            Lang::Seq(items) => {
                let parts: Vec<String> = items
                    .iter()
                    .filter(|i| !matches!(i, Lang::Lit(s) if s.is_empty()))
                    .map(|i| self.expr(i))
                    .collect();
                if parts.is_empty() { "\"\"".into() } else { parts.join(" ") }
            }
            Lang::Opt(x) => format!("( {} )?", self.expr(x)),
            Lang::Text { no_space: false } => "[^\\n]+".into(),
            // Unicode's White_Space, as the regex `\s` the format matches with.
            Lang::Text { no_space: true } => "[^\\x09-\\x0D\\x20\\x85\\xA0\\u1680\\u2000-\\u200A\\u2028\\u2029\\u202F\\u205F\\u3000]+".into(),
            Lang::Int => {
                self.int = true;
                "int".into()
            }
            Lang::List { quote: None, .. } => "[^\\n]*".into(),
            Lang::List {
                sep,
                quote: Some(q),
            } => {
                let item = format!("{} {} {}", literal(q), class_without(q), literal(q));
                format!("( {item} ( {} {item} )* )?", literal(sep))
            }
        }
    }

    /// The name of a rule with this body (a new one unless already made).
    fn named_rule(&mut self, body: String) -> String {
        if let Some((name, _)) = self.named.iter().find(|(_, b)| *b == body) {
            return name.clone();
        }
        let name = format!("values{}", self.named.len() + 1);
        self.named.push((name.clone(), body));
        name
    }
}

/// Any run of characters on one line except those of `q`.
fn class_without(q: &str) -> String {
    let mut class = String::from("[^\\n");
    for c in q.chars() {
        match c {
            '\\' | ']' | '^' | '-' | '[' => {
                class.push('\\');
                class.push(c);
            }
            c if (c as u32) < 0x20 => {
                let _ = write!(class, "\\x{:02X}", c as u32);
            }
            c => class.push(c),
        }
    }
    class.push_str("]*");
    class
}

/// A GBNF string literal.
fn literal(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 || c as u32 == 0x7f => {
                let _ = write!(out, "\\x{:02X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_are_escaped_and_value_lists_named_once() {
        let vals = Lang::Alt(vec![
            Lang::Lit("a".into()),
            Lang::Lit("b\"".into()),
            Lang::Lit("c\\".into()),
        ]);
        let l = Lang::Seq(vec![
            Lang::Lit(" put ".into()),
            vals.clone(),
            Lang::Lit(" on ".into()),
            vals,
            Lang::Int,
        ]);
        let g = to_gbnf(&l);
        assert_eq!(
            g,
            "root ::= \" put \" values1 \" on \" values1 int\nvalues1 ::= \"a\" | \"b\\\"\" | \"c\\\\\"\nint ::= \"0\" | \"-\"? [1-9] [0-9]*\n"
        );
    }
}
