//! The three embedded languages, each a pest grammar in grammar/ parsed into
//! a typed AST: [`flow`] (episode control flow), [`pattern`] (line formats that
//! render and parse), [`expr`] (predicates and values), plus [`evaluator`], the
//! expression evaluator. Pest types stay inside this module.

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
