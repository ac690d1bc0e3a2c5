//! The flow language: AST and parser. Conditions are parsed with the expr
//! parser (the flow grammar includes expr.pest for recognition only).

use super::expr::{self, Expr};
use super::{LangError, from_pest};
use pest::Parser as _;
use pest::iterators::Pair;

mod parser {
    #[derive(pest_derive::Parser)]
    #[grammar = "../grammar/expr.pest"]
    #[grammar = "../grammar/flow.pest"]
    pub struct FlowParser;
}
use parser::{FlowParser, Rule};

/// A name with its byte range.
#[derive(Clone, Debug, PartialEq)]
pub struct Name {
    pub name: String,
    /// Byte range in the flow text.
    pub span: (usize, usize),
}

/// A flow statement.
#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    /// What it does.
    pub kind: StmtKind,
    /// Byte range in the flow text.
    pub span: (usize, usize),
}

/// A group of inline kinds the planner may write after the main kind.
#[derive(Clone, Debug, PartialEq)]
pub struct SuffixGroup {
    /// Alternatives.
    pub kinds: Vec<Name>,
    /// The group may be absent.
    pub optional: bool,
}

/// A loop bound.
#[derive(Clone, Debug, PartialEq)]
pub enum Bound {
    /// `at most 20`
    Count(u32),
    /// `at most max_steps`
    Name(Name),
}

/// Statement forms.
#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    /// `say KIND`: the system writes an event (instruction, constant lines).
    Say(Name),
    /// `plan KIND (A | B)?`: ask the planner for a line.
    Plan {
        /// The line kind the planner writes.
        kind: Name,
        /// Inline kinds that may follow on the same line.
        suffixes: Vec<SuffixGroup>,
    },
    /// `act`: execute the last planned action.
    Act,
    /// `feedback CHANNEL`: perception turns the world into an event.
    Feedback(Name),
    /// `ask human`: the human answers the planner's question.
    AskHuman,
    /// `listen human`: the human may interject.
    ListenHuman,
    /// `repeat [at most N] { ... }`
    Repeat {
        /// The bound (an unbounded loop is rejected by the compiler).
        bound: Option<Bound>,
        body: Vec<Stmt>,
    },
    /// `while COND [at most N] { ... }`
    While {
        /// Loop condition.
        cond: Expr,
        bound: Option<Bound>,
        body: Vec<Stmt>,
    },
    /// `if COND { ... } else { ... }`
    If {
        /// Condition.
        cond: Expr,
        /// Then branch.
        then: Vec<Stmt>,
        /// Else branch (empty when absent).
        els: Vec<Stmt>,
    },
    /// `end REASON [if COND]`; `stop if COND` is `end stop if COND`.
    End {
        /// The end reason.
        reason: Name,
        /// Condition, when conditional.
        cond: Option<Expr>,
    },
}

/// Words that begin statements.
pub const STATEMENT_WORDS: &[&str] = &[
    "say", "plan", "act", "feedback", "ask", "listen", "repeat", "while", "if", "stop", "end",
];

/// Parses a flow.
pub fn parse(src: &str) -> Result<Vec<Stmt>, LangError> {
    super::check_nesting(src, "the flow")?;
    let mut pairs = FlowParser::parse(Rule::flow, src)
        .map_err(|e| unknown_statement(from_pest(e, src, "flow"), src))?;
    let flow = pairs
        .next()
        .ok_or_else(|| LangError::new("empty flow", (0, 0)))?;
    flow.into_inner()
        .filter(|p| p.as_rule() != Rule::EOI)
        .map(|p| stmt(p, src))
        .collect()
}

/// A word at the start of a line that is no statement gets a clearer message.
fn unknown_statement(e: LangError, src: &str) -> LangError {
    let at = e.span.0.min(src.len());
    let line_start = src[..at].rfind('\n').map(|i| i + 1).unwrap_or(0);
    let before = src[line_start..at].trim_start_matches([' ', '\t', '{', '}']);
    let word: String = src[at..]
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    if before.trim().is_empty()
        && !word.is_empty()
        && !STATEMENT_WORDS.contains(&word.as_str())
        && word.chars().next().is_some_and(char::is_alphabetic)
    {
        return LangError::new(format!("unknown statement `{word}`"), (at, at + word.len())).hint(
            crate::error::names_hint(&word, "statements", STATEMENT_WORDS),
        );
    }
    e
}

fn span(p: &Pair<Rule>) -> (usize, usize) {
    (p.as_span().start(), p.as_span().end())
}

fn name(p: Pair<Rule>) -> Name {
    Name {
        name: p.as_str().to_string(),
        span: span(&p),
    }
}

fn cond(p: Pair<Rule>) -> Result<Expr, LangError> {
    expr::parse_at(p.as_str(), p.as_span().start())
}

fn bound(p: Pair<Rule>) -> Result<Bound, LangError> {
    let s = span(&p);
    let v = p
        .into_inner()
        .find(|q| matches!(q.as_rule(), Rule::bound_int | Rule::ident))
        .ok_or_else(|| LangError::new("malformed bound", s))?;
    match v.as_rule() {
        Rule::bound_int => v
            .as_str()
            .parse::<u32>()
            .map(Bound::Count)
            .map_err(|_| LangError::new("loop bound too large", span(&v))),
        _ => Ok(Bound::Name(name(v))),
    }
}

fn block(p: Pair<Rule>, src: &str) -> Result<Vec<Stmt>, LangError> {
    p.into_inner().map(|q| stmt(q, src)).collect()
}

fn stmt(p: Pair<Rule>, src: &str) -> Result<Stmt, LangError> {
    let s = span(&p);
    let rule = p.as_rule();
    let mut it = p.into_inner().peekable();
    let bad = || LangError::new("malformed statement", s);
    let kind = match rule {
        Rule::say_stmt => {
            it.next();
            StmtKind::Say(name(it.next().ok_or_else(bad)?))
        }
        Rule::feedback_stmt => {
            it.next();
            StmtKind::Feedback(name(it.next().ok_or_else(bad)?))
        }
        Rule::plan_stmt => {
            it.next();
            let kind = name(it.next().ok_or_else(bad)?);
            let suffixes = it
                .map(|g| {
                    let mut kinds = vec![];
                    let mut optional = false;
                    for q in g.into_inner() {
                        match q.as_rule() {
                            Rule::ident => kinds.push(name(q)),
                            _ => optional = true,
                        }
                    }
                    SuffixGroup { kinds, optional }
                })
                .collect();
            StmtKind::Plan { kind, suffixes }
        }
        Rule::act_stmt => StmtKind::Act,
        Rule::ask_stmt => StmtKind::AskHuman,
        Rule::listen_stmt => StmtKind::ListenHuman,
        Rule::repeat_stmt => {
            it.next();
            let mut b = None;
            if it.peek().map(|q| q.as_rule()) == Some(Rule::bound) {
                b = Some(bound(it.next().ok_or_else(bad)?)?);
            }
            StmtKind::Repeat {
                bound: b,
                body: block(it.next().ok_or_else(bad)?, src)?,
            }
        }
        Rule::while_stmt => {
            it.next();
            let c = cond(it.next().ok_or_else(bad)?)?;
            let mut b = None;
            if it.peek().map(|q| q.as_rule()) == Some(Rule::bound) {
                b = Some(bound(it.next().ok_or_else(bad)?)?);
            }
            StmtKind::While {
                cond: c,
                bound: b,
                body: block(it.next().ok_or_else(bad)?, src)?,
            }
        }
        Rule::if_stmt => {
            it.next();
            let c = cond(it.next().ok_or_else(bad)?)?;
            let then = block(it.next().ok_or_else(bad)?, src)?;
            let mut els = vec![];
            if it.next().is_some() {
                let e = it.next().ok_or_else(bad)?;
                els = match e.as_rule() {
                    Rule::if_stmt => vec![stmt(e, src)?],
                    _ => block(e, src)?,
                };
            }
            StmtKind::If { cond: c, then, els }
        }
        Rule::stop_stmt => {
            let kw = it.next().ok_or_else(bad)?;
            it.next();
            StmtKind::End {
                reason: Name {
                    name: "stop".into(),
                    span: span(&kw),
                },
                cond: Some(cond(it.next().ok_or_else(bad)?)?),
            }
        }
        Rule::end_stmt => {
            it.next();
            let reason = name(it.next().ok_or_else(bad)?);
            let c = match (it.next(), it.next()) {
                (Some(_), Some(e)) => Some(cond(e)?),
                _ => None,
            };
            StmtKind::End { reason, cond: c }
        }
        _ => return Err(bad()),
    };
    Ok(Stmt { kind, span: s })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_kitchen_flow() {
        let f = parse(
            "say instruction\nrepeat at most max_steps {\n  plan action (continue | ask)?\n  stop if action.form == \"done\"\n  if ask { ask human }\n  act\n}\nend max_steps\n",
        )
        .unwrap();
        assert_eq!(f.len(), 3);
        let StmtKind::Repeat {
            body,
            bound: Some(Bound::Name(n)),
        } = &f[1].kind
        else {
            panic!()
        };
        assert_eq!(n.name, "max_steps");
        assert!(
            matches!(&body[0].kind, StmtKind::Plan { suffixes, .. } if suffixes[0].optional && suffixes[0].kinds.len() == 2)
        );
        assert!(matches!(&body[1].kind, StmtKind::End { cond: Some(_), .. }));
    }

    #[test]
    fn condition_spans_are_in_flow_coordinates() {
        let f = parse("stop if not x").unwrap();
        let StmtKind::End { cond: Some(c), .. } = &f[0].kind else {
            panic!()
        };
        assert_eq!(c.span, (8, 13));
    }

    #[test]
    fn syntax_error_points_at_token() {
        let e = parse("say instruction\nrepaet { act }").unwrap_err();
        assert_eq!(e.span.0, 16);
    }
}
