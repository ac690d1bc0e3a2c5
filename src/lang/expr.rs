//! The expr language: AST and parser.

use super::{LangError, from_pest};
use pest::Parser as _;
use pest::iterators::Pair;

mod parser {
    #[derive(pest_derive::Parser)]
    #[grammar = "../grammar/expr.pest"]
    pub struct ExprParser;
}
use parser::{ExprParser, Rule};

/// An expression with its byte range in the source string.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    /// What it is.
    pub kind: ExprKind,
    /// Byte range in the string it was parsed from.
    pub span: (usize, usize),
}

/// Expression forms.
#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// A literal.
    Lit(Lit),
    /// A name.
    Var(String),
    /// `e.name`
    Field(Box<Expr>, String),
    /// `e[i]`
    Index(Box<Expr>, Box<Expr>),
    /// `f(args)`
    Call(String, Vec<Expr>),
    /// `[a, b]`
    List(Vec<Expr>),
    /// `not e`
    Not(Box<Expr>),
    /// `a and b and ...`
    And(Vec<Expr>),
    /// `a or b or ...`
    Or(Vec<Expr>),
    /// `a op b`
    Cmp(CmpOp, Box<Expr>, Box<Expr>),
    /// `a + b`, `a - b` (numbers; lists: concatenation and difference)
    Arith(ArithOp, Box<Expr>, Box<Expr>),
    /// `all x in s: p` / `any x in s: p`
    Quant {
        /// True for `all`.
        all: bool,
        /// The bound name.
        var: String,
        /// What it ranges over.
        domain: Box<Expr>,
        /// The predicate.
        body: Box<Expr>,
    },
    /// `[x in s if p]`: the items of `s` for which `p` holds, in order.
    Filter {
        /// The bound name.
        var: String,
        /// The list it ranges over.
        domain: Box<Expr>,
        /// What an item must meet.
        cond: Box<Expr>,
    },
}

/// Literals.
#[derive(Clone, Debug, PartialEq)]
pub enum Lit {
    /// `none`
    None,
    /// `true` / `false`
    Bool(bool),
    /// `42`
    Int(i64),
    /// `0.5`
    Float(f64),
    /// `"text"`
    Str(String),
}

/// Comparison operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CmpOp {
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `in`
    In,
    /// `not in`
    NotIn,
}

/// Arithmetic operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArithOp {
    /// `+`
    Add,
    /// `-`
    Sub,
}

impl Expr {
    /// Calls `f` on this expression and every sub-expression, outermost first.
    pub fn walk<'a>(&'a self, f: &mut impl FnMut(&'a Expr)) {
        f(self);
        match &self.kind {
            ExprKind::Lit(_) | ExprKind::Var(_) => {}
            ExprKind::Field(e, _) | ExprKind::Not(e) => e.walk(f),
            ExprKind::Index(a, b) | ExprKind::Cmp(_, a, b) | ExprKind::Arith(_, a, b) => {
                a.walk(f);
                b.walk(f);
            }
            ExprKind::Call(_, args)
            | ExprKind::List(args)
            | ExprKind::And(args)
            | ExprKind::Or(args) => {
                for a in args {
                    a.walk(f);
                }
            }
            ExprKind::Quant { domain, body, .. }
            | ExprKind::Filter {
                domain, cond: body, ..
            } => {
                domain.walk(f);
                body.walk(f);
            }
        }
    }
}

/// Parses an expression.
pub fn parse(src: &str) -> Result<Expr, LangError> {
    super::check_nesting(src, "the expression")?;
    let mut pairs =
        ExprParser::parse(Rule::expr_main, src).map_err(|e| from_pest(e, src, "expression"))?;
    let main = pairs
        .next()
        .ok_or_else(|| LangError::new("empty expression", (0, 0)))?;
    let inner = main
        .into_inner()
        .next()
        .ok_or_else(|| LangError::new("empty expression", (0, 0)))?;
    build(inner)
}

/// Parses an expression that starts `start` bytes into a larger text;
/// spans (of errors too) are in that text.
pub fn parse_at(src: &str, start: usize) -> Result<Expr, LangError> {
    let mut e = parse(src).map_err(|e| e.shifted(start))?;
    shift(&mut e, start);
    Ok(e)
}

fn shift(e: &mut Expr, by: usize) {
    use ExprKind::*;
    e.span = (e.span.0 + by, e.span.1 + by);
    match &mut e.kind {
        Lit(_) | Var(_) => {}
        Field(a, _) | Not(a) => shift(a, by),
        Index(a, b) | Cmp(_, a, b) | Arith(_, a, b) => {
            shift(a, by);
            shift(b, by);
        }
        Call(_, xs) | List(xs) | And(xs) | Or(xs) => xs.iter_mut().for_each(|x| shift(x, by)),
        Quant { domain, body, .. }
        | Filter {
            domain, cond: body, ..
        } => {
            shift(domain, by);
            shift(body, by);
        }
    }
}

fn span(p: &Pair<Rule>) -> (usize, usize) {
    (p.as_span().start(), p.as_span().end())
}

fn first(p: Pair<Rule>) -> Result<Pair<Rule>, LangError> {
    let s = span(&p);
    p.into_inner()
        .next()
        .ok_or_else(|| LangError::new("malformed expression", s))
}

fn build(p: Pair<Rule>) -> Result<Expr, LangError> {
    let s = span(&p);
    let mk = |kind| Ok(Expr { kind, span: s });
    match p.as_rule() {
        Rule::expr => build(first(p)?),
        Rule::or_expr | Rule::and_expr => {
            let is_or = p.as_rule() == Rule::or_expr;
            let mut items: Vec<Expr> = p
                .into_inner()
                .filter(|q| !matches!(q.as_rule(), Rule::kw_or | Rule::kw_and))
                .map(build)
                .collect::<Result<_, _>>()?;
            if items.len() == 1
                && let Some(only) = items.pop()
            {
                return Ok(only);
            }
            mk(if is_or {
                ExprKind::Or(items)
            } else {
                ExprKind::And(items)
            })
        }
        Rule::not_expr => {
            let mut it = p.into_inner();
            let a = it
                .next()
                .ok_or_else(|| LangError::new("malformed expression", s))?;
            if a.as_rule() == Rule::not_op {
                let e = build(
                    it.next()
                        .ok_or_else(|| LangError::new("`not` needs an operand", s))?,
                )?;
                mk(ExprKind::Not(Box::new(e)))
            } else {
                build(a)
            }
        }
        Rule::cmp_expr => {
            let mut it = p.into_inner();
            let a = build(
                it.next()
                    .ok_or_else(|| LangError::new("malformed expression", s))?,
            )?;
            match (it.next(), it.next()) {
                (Some(op), Some(b)) => {
                    let op = match op
                        .as_str()
                        .split_whitespace()
                        .collect::<Vec<_>>()
                        .join(" ")
                        .as_str()
                    {
                        "==" => CmpOp::Eq,
                        "!=" => CmpOp::Ne,
                        "<" => CmpOp::Lt,
                        "<=" => CmpOp::Le,
                        ">" => CmpOp::Gt,
                        ">=" => CmpOp::Ge,
                        "in" => CmpOp::In,
                        _ => CmpOp::NotIn,
                    };
                    mk(ExprKind::Cmp(op, Box::new(a), Box::new(build(b)?)))
                }
                _ => Ok(a),
            }
        }
        Rule::sum => {
            let mut it = p.into_inner();
            let mut acc = build(
                it.next()
                    .ok_or_else(|| LangError::new("malformed expression", s))?,
            )?;
            while let (Some(op), Some(b)) = (it.next(), it.next()) {
                let b = build(b)?;
                let op = if op.as_str() == "+" {
                    ArithOp::Add
                } else {
                    ArithOp::Sub
                };
                let sp = (acc.span.0, b.span.1);
                acc = Expr {
                    kind: ExprKind::Arith(op, Box::new(acc), Box::new(b)),
                    span: sp,
                };
            }
            Ok(acc)
        }
        Rule::postfix => {
            let mut it = p.into_inner();
            let mut acc = build(
                it.next()
                    .ok_or_else(|| LangError::new("malformed expression", s))?,
            )?;
            for q in it {
                let qs = span(&q);
                let sp = (acc.span.0, qs.1);
                acc = match q.as_rule() {
                    Rule::field => Expr {
                        kind: ExprKind::Field(Box::new(acc), first(q)?.as_str().to_string()),
                        span: sp,
                    },
                    _ => Expr {
                        kind: ExprKind::Index(Box::new(acc), Box::new(build(first(q)?)?)),
                        span: sp,
                    },
                };
            }
            Ok(acc)
        }
        Rule::quantifier => {
            let mut it = p.into_inner();
            let kw = it
                .next()
                .ok_or_else(|| LangError::new("malformed quantifier", s))?;
            let var = it
                .next()
                .ok_or_else(|| LangError::new("malformed quantifier", s))?;
            let _in = it.next();
            let domain = build(
                it.next()
                    .ok_or_else(|| LangError::new("malformed quantifier", s))?,
            )?;
            let body = build(
                it.next()
                    .ok_or_else(|| LangError::new("malformed quantifier", s))?,
            )?;
            mk(ExprKind::Quant {
                all: kw.as_str() == "all",
                var: var.as_str().to_string(),
                domain: Box::new(domain),
                body: Box::new(body),
            })
        }
        Rule::filter => {
            let mut it = p
                .into_inner()
                .filter(|q| !matches!(q.as_rule(), Rule::kw_in | Rule::kw_if));
            let bad = || LangError::new("malformed filter", s);
            let var = it.next().ok_or_else(bad)?.as_str().to_string();
            let domain = build(it.next().ok_or_else(bad)?)?;
            let cond = build(it.next().ok_or_else(bad)?)?;
            mk(ExprKind::Filter {
                var,
                domain: Box::new(domain),
                cond: Box::new(cond),
            })
        }
        Rule::call => {
            let mut it = p.into_inner();
            let name = it
                .next()
                .ok_or_else(|| LangError::new("malformed call", s))?
                .as_str()
                .to_string();
            let args = it.map(build).collect::<Result<_, _>>()?;
            mk(ExprKind::Call(name, args))
        }
        Rule::list => mk(ExprKind::List(
            p.into_inner().map(build).collect::<Result<_, _>>()?,
        )),
        Rule::var => mk(ExprKind::Var(p.as_str().to_string())),
        Rule::int => match p.as_str().parse::<i64>() {
            Ok(i) => mk(ExprKind::Lit(Lit::Int(i))),
            Err(_) => Err(LangError::new("integer out of range", s)),
        },
        Rule::float => match p.as_str().parse::<f64>() {
            Ok(f) => mk(ExprKind::Lit(Lit::Float(f))),
            Err(_) => Err(LangError::new("bad number", s)),
        },
        Rule::string => {
            let raw = first(p)?.as_str();
            mk(ExprKind::Lit(Lit::Str(unescape(raw))))
        }
        Rule::kw_true => mk(ExprKind::Lit(Lit::Bool(true))),
        Rule::kw_false => mk(ExprKind::Lit(Lit::Bool(false))),
        Rule::kw_none => mk(ExprKind::Lit(Lit::None)),
        _ => Err(LangError::new("unexpected syntax in expression", s)),
    }
}

/// Resolves `\"`, `\\`, `\n`, `\t` escapes.
pub fn unescape(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    let mut chars = raw.chars();
    while let Some(c) = chars.next() {
        if c == '\\' {
            match chars.next() {
                Some('n') => out.push('\n'),
                Some('t') => out.push('\t'),
                Some(other) => out.push(other),
                None => out.push('\\'),
            }
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_quantifier_and_calls() {
        let e = parse("all b in blocks: on(b, bowl(color(b)))").unwrap();
        assert!(matches!(e.kind, ExprKind::Quant { all: true, .. }));
    }

    #[test]
    fn precedence_not_and_or() {
        let e = parse("not a and b or c").unwrap();
        let ExprKind::Or(items) = e.kind else {
            panic!("not or")
        };
        assert!(matches!(items[0].kind, ExprKind::And(_)));
    }

    #[test]
    fn not_in_and_fields() {
        let e = parse("action.form not in [\"done\", 'stop']").unwrap();
        assert!(matches!(e.kind, ExprKind::Cmp(CmpOp::NotIn, _, _)));
    }

    #[test]
    fn filters_and_plain_lists() {
        let e = parse("count([p in pallets if on(p, s)]) < 2").unwrap();
        let ExprKind::Cmp(CmpOp::Lt, a, _) = e.kind else {
            panic!("not a comparison")
        };
        let ExprKind::Call(f, args) = a.kind else {
            panic!("not a call")
        };
        assert_eq!(f, "count");
        let ExprKind::Filter { var, domain, cond } = &args[0].kind else {
            panic!("not a filter: {:?}", args[0])
        };
        assert_eq!(var, "p");
        assert!(matches!(&domain.kind, ExprKind::Var(n) if n == "pallets"));
        assert!(matches!(&cond.kind, ExprKind::Call(n, _) if n == "on"));
        // Without `if` it is a list of one membership test.
        let e = parse("[p in pallets]").unwrap();
        assert!(matches!(&e.kind, ExprKind::List(items) if items.len() == 1));
        // A name that starts with `if` is a name.
        let e = parse("[p in pallets if iffy]").unwrap();
        assert!(
            matches!(&e.kind, ExprKind::Filter { cond, .. } if matches!(&cond.kind, ExprKind::Var(n) if n == "iffy"))
        );
        assert!(parse("[p in pallets if]").is_err());
    }

    #[test]
    fn error_has_position() {
        let e = parse("on(a, ").unwrap_err();
        assert_eq!(e.span.0, 6);
        assert!(e.message.contains("expected"), "{}", e.message);
    }
}
