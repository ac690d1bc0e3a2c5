//! The embedded languages, each a pest grammar in grammar/ parsed into
//! a typed AST: [`flow`] (episode control flow), [`pattern`] (line formats that
//! render and parse), [`expr`] (predicates and values), [`effect`] (what a
//! symbolic env's skill changes), plus [`evaluator`], the expression evaluator. Pest types stay inside this module.

pub mod effect;
pub mod evaluator;
pub mod expr;
pub mod flow;
pub mod pattern;

use pest::RuleType;

/// A syntax or semantic error inside one embedded string.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LangError {
    /// What is wrong.
    pub message: String,
    /// What would be valid.
    pub hint: Option<String>,
    /// Byte range inside the embedded string.
    pub span: (usize, usize),
}

impl LangError {
    /// An error over a byte range.
    pub fn new(message: impl Into<String>, span: (usize, usize)) -> LangError {
        LangError {
            message: message.into(),
            hint: None,
            span,
        }
    }

    /// Adds a hint.
    pub fn hint(mut self, hint: impl Into<String>) -> LangError {
        self.hint = Some(hint.into());
        self
    }

    /// Shifts the span by `offset` bytes (for a string parsed inside another).
    pub fn shifted(mut self, offset: usize) -> LangError {
        self.span = (self.span.0 + offset, self.span.1 + offset);
        self
    }
}

/// Converts a pest error into a [`LangError`] with readable expectations.
pub(crate) fn from_pest<R: RuleType>(
    e: pest::error::Error<R>,
    src: &str,
    language: &str,
) -> LangError {
    use pest::error::{ErrorVariant, InputLocation};
    let (start, end) = match e.location {
        InputLocation::Pos(p) => (p, p),
        InputLocation::Span(s) => s,
    };
    let found = match src[start.min(src.len())..].chars().next() {
        None => "the end of the text".to_string(),
        Some('\n') => "the end of the line".to_string(),
        Some(c) => {
            let word: String = src[start..]
                .chars()
                .take_while(|ch| !ch.is_whitespace())
                .take(if c.is_alphanumeric() || c == '_' {
                    20
                } else {
                    1
                })
                .collect();
            format!("`{word}`")
        }
    };
    let width = match src[start.min(src.len())..].chars().next() {
        Some(c) if c.is_alphanumeric() => src[start..]
            .char_indices()
            .find(|(_, ch)| !(ch.is_alphanumeric() || *ch == '_'))
            .map(|(i, _)| i)
            .unwrap_or(src.len() - start),
        Some(c) => c.len_utf8(),
        None => 0,
    };
    let expected = match &e.variant {
        ErrorVariant::ParsingError { positives, .. } => {
            let mut names: Vec<String> = positives
                .iter()
                .filter_map(|r| describe_rule(&format!("{r:?}")))
                .map(str::to_string)
                .collect();
            names.dedup();
            let mut seen = std::collections::HashSet::new();
            names.retain(|n| seen.insert(n.clone()));
            names
        }
        ErrorVariant::CustomError { message } => vec![message.clone()],
    };
    let message = if expected.is_empty() {
        format!("{language} syntax: unexpected {found}")
    } else {
        format!(
            "{language} syntax: expected {}, found {found}",
            join_or(&expected)
        )
    };
    LangError::new(message, (start, end.max(start + width).min(src.len())))
}

fn join_or(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [a] => a.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

fn describe_rule(name: &str) -> Option<&'static str> {
    Some(match name {
        "expr" | "or_expr" | "and_expr" | "not_expr" | "cmp_expr" | "sum" | "postfix"
        | "expr_main" => "an expression",
        "quantifier" | "call" | "list" | "var" | "literal" => "an expression",
        "ident" | "slot_name" => "a name",
        "cmp_op" | "op_not_in" | "add_op" => "an operator",
        "kw_and" | "kw_or" => "`and` or `or`",
        "kw_in" => "`in`",
        "field" => "`.field`",
        "index" => "`[index]`",
        "int" | "bound_int" => "a number",
        "float" => "a number",
        "string" => "a string",
        "EOI" => "the end of the text",
        "stmt" | "say_stmt" | "plan_stmt" | "act_stmt" | "feedback_stmt" | "ask_stmt"
        | "listen_stmt" | "repeat_stmt" | "while_stmt" | "if_stmt" | "stop_stmt" | "end_stmt" => {
            "a statement (say, plan, act, feedback, ask, listen, repeat, while, if, stop, end)"
        }
        "kw_human" => "`human`",
        "kw_most" => "`most`",
        "kw_at" => "`at most N`",
        "bound" => "`at most N`",
        "block" => "`{`",
        "plan_suffix" => "`(kind | kind)`",
        "kw_else" => "`else`",
        "kw_if" => "`if`",
        "slot" => "a slot `{name:type}`",
        "literal_text" => "text",
        "lbrace" | "rbrace" => "`{{` or `}}`",
        "opt_mark" => "`?`",
        "slot_type" | "type_call" | "choice" => {
            "a slot type (str, word, int, bool(T, F), list(\", \"), object, place, location, ...) or \"choices\""
        }
        "quoted" => "a quoted string",
        "bare" => "an argument",
        _ => return None,
    })
}

/// Byte offset -> char offset in `s`.
pub fn char_offset(s: &str, byte: usize) -> usize {
    let mut b = byte.min(s.len());
    while !s.is_char_boundary(b) {
        b -= 1;
    }
    s[..b].chars().count()
}

/// How deeply an expression or a flow may nest: brackets, blocks, prefix
/// operators (`not`), quantifiers, `else if` chains and operator chains
/// (`a + b + ...`, `x.f.g...`) each count a level. The parsers, the
/// evaluator and the checks recurse once per level.
pub const MAX_NESTING: usize = 32;

/// Words that start a flow statement (a new statement ends the nesting of
/// the one before it at the same level).
const STATEMENT_STARTS: &[&str] = &[
    "say", "plan", "act", "feedback", "ask", "listen", "repeat", "while", "stop", "end",
];

/// Nesting opened at one bracket level.
#[derive(Default)]
struct Level {
    /// `not`s since the last binary operator.
    prefix: usize,
    /// `+`/`-` since the last comparison or logical operator.
    arith: usize,
    /// `.field` and `[i]` in the current postfix chain.
    postfix: usize,
    /// Quantifiers since the level opened (their bodies run to its end).
    quant: usize,
    /// `else if`s in the current statement.
    elif: usize,
}

impl Level {
    fn depth(&self) -> usize {
        1 + self.prefix + self.arith + self.postfix + self.quant + self.elif
    }
    fn binary(&mut self) {
        self.prefix = 0;
        self.arith = 0;
    }
    fn statement(&mut self) {
        *self = Level::default();
    }
}

/// Refuses text that nests deeper than [`MAX_NESTING`], at the token that
/// goes one level too deep, before a recursive parser sees it.
pub(crate) fn check_nesting(src: &str, language: &str) -> Result<(), LangError> {
    let mut levels: Vec<Level> = vec![Level::default()];
    let too_deep = |at: usize, width: usize| {
        LangError::new(
            format!("{language} nests deeper than {MAX_NESTING} levels"),
            (at, (at + width).min(src.len())),
        )
        .hint("split it into smaller parts (named draws, sub-goals, shorter flows)")
    };
    let b = src.as_bytes();
    let mut i = 0;
    let mut after_else = false;
    while i < b.len() {
        let c = b[i];
        let start = i;
        let mut postfix = false;
        match c {
            b'"' | b'\'' => {
                i += 1;
                while i < b.len() && b[i] != c && b[i] != b'\n' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i += 1;
                continue;
            }
            b'#' => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'(' | b'[' | b'{' => {
                // `x[i]` is a postfix step of `x`, and its index a level.
                if c == b'['
                    && i > 0
                    && (b[i - 1].is_ascii_alphanumeric() || matches!(b[i - 1], b'_' | b')' | b']'))
                    && let Some(l) = levels.last_mut()
                {
                    l.postfix += 1;
                }
                levels.push(Level::default());
                postfix = c == b'[';
            }
            b')' | b']' | b'}' => {
                if levels.len() > 1 {
                    levels.pop();
                }
                postfix = true;
            }
            b',' => levels.last_mut().into_iter().for_each(Level::statement),
            b'=' | b'<' | b'>' | b'!' => levels.last_mut().into_iter().for_each(Level::binary),
            b'+' | b'-' => levels.last_mut().into_iter().for_each(|l| l.arith += 1),
            b'.' => {
                if let Some(l) = levels.last_mut() {
                    l.postfix += 1;
                }
                postfix = true;
            }
            c if c.is_ascii_alphabetic() || c == b'_' => {
                while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                    i += 1;
                }
                let word = &src[start..i];
                if let Some(l) = levels.last_mut() {
                    match word {
                        "not" => l.prefix += 1,
                        "and" | "or" | "in" => l.binary(),
                        "all" | "any" => l.quant += 1,
                        "if" if after_else => l.elif += 1,
                        w if w == "if" || STATEMENT_STARTS.contains(&w) => l.statement(),
                        _ => {}
                    }
                }
                after_else = word == "else";
                if levels.iter().map(Level::depth).sum::<usize>() > MAX_NESTING {
                    return Err(too_deep(start, i - start));
                }
                // A name may be followed by its postfix chain.
                continue;
            }
            _ => {}
        }
        if !postfix
            && !c.is_ascii_whitespace()
            && let Some(l) = levels.last_mut()
        {
            l.postfix = 0;
        }
        if c.is_ascii_whitespace()
            && let Some(l) = levels.last_mut()
        {
            l.postfix = 0;
        }
        if !c.is_ascii_whitespace() {
            after_else = false;
        }
        if levels.iter().map(Level::depth).sum::<usize>() > MAX_NESTING {
            return Err(too_deep(start, 1));
        }
        i += 1;
    }
    Ok(())
}
