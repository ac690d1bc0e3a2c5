//! The effect language: what a skill of a symbolic env (or a disturbance
//! rule) changes. One effect per string; operands are expressions.

use super::expr::{self, Expr, ExprKind};
use super::{LangError, from_pest};
use pest::Parser as _;
use pest::iterators::Pair;

mod parser {
    #[derive(pest_derive::Parser)]
    #[grammar = "../grammar/expr.pest"]
    #[grammar = "../grammar/effect.pest"]
    pub struct EffectParser;
}
use parser::{EffectParser, Rule};

/// Where `put` places an object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rel {
    /// On an object, or at a location.
    On,
    /// Inside a container or drawer (at a location, for a location).
    In,
    /// At a location.
    At,
}

/// One effect.
#[derive(Clone, Debug, PartialEq)]
pub enum Effect {
    /// `hold X`: X goes to the gripper.
    Hold(Expr),
    /// `put X on|in|at P`.
    Put { what: Expr, rel: Rel, place: Expr },
    /// `robot at L`.
    RobotAt(Expr),
    /// `open X` / `close X`: a container or drawer (what `open(x)` reads).
    Open(Expr, bool),
    /// `add f(args)`: a declared fact becomes true.
    Add(Fact),
    /// `del f(args)`: ... false.
    Del(Fact),
    /// `set n(args) to VALUE`: a declared number takes the value (an
    /// integer within its range).
    Set(Fact, Expr),
    /// `when COND: EFFECT`.
    When(Expr, Box<Effect>),
}

/// A fact an effect names: its name (with its byte range) and arguments.
#[derive(Clone, Debug, PartialEq)]
pub struct Fact {
    pub name: String,
    pub span: (usize, usize),
    pub args: Vec<Expr>,
}

/// The effect forms, for messages and docs.
pub const EFFECT_WORDS: &[&str] = &[
    "hold", "put", "robot", "open", "close", "add", "del", "set", "when",
];

/// Parses one effect.
pub fn parse(src: &str) -> Result<Effect, LangError> {
    super::check_nesting(src, "the effect")?;
    let mut pairs =
        EffectParser::parse(Rule::effect_main, src).map_err(|e| from_pest(e, src, "effect"))?;
    let main = pairs
        .next()
        .ok_or_else(|| LangError::new("empty effect", (0, 0)))?;
    let e = main
        .into_inner()
        .next()
        .ok_or_else(|| LangError::new("empty effect", (0, 0)))?;
    effect(e)
}

fn span(p: &Pair<Rule>) -> (usize, usize) {
    (p.as_span().start(), p.as_span().end())
}

fn operand(p: Pair<Rule>) -> Result<Expr, LangError> {
    expr::parse_at(p.as_str(), p.as_span().start())
}

fn effect(p: Pair<Rule>) -> Result<Effect, LangError> {
    let s = span(&p);
    let inner = p
        .into_inner()
        .next()
        .ok_or_else(|| LangError::new("malformed effect", s))?;
    let rule = inner.as_rule();
    let parts: Vec<Pair<Rule>> = inner
        .into_inner()
        .filter(|q| {
            !matches!(
                q.as_rule(),
                Rule::kw_when
                    | Rule::kw_hold
                    | Rule::kw_put
                    | Rule::kw_robot
                    | Rule::kw_open
                    | Rule::kw_close
                    | Rule::kw_add
                    | Rule::kw_del
                    | Rule::kw_set
                    | Rule::kw_to
                    | Rule::kw_at_e
            )
        })
        .collect();
    let bad = || LangError::new("malformed effect", s);
    Ok(match (rule, parts.as_slice()) {
        (Rule::hold_eff, [x]) => Effect::Hold(operand(x.clone())?),
        (Rule::put_eff, [x, rel, p]) => Effect::Put {
            what: operand(x.clone())?,
            rel: match rel.as_str() {
                "on" => Rel::On,
                "in" => Rel::In,
                _ => Rel::At,
            },
            place: operand(p.clone())?,
        },
        (Rule::robot_eff, [l]) => Effect::RobotAt(operand(l.clone())?),
        (Rule::open_eff, [x]) => Effect::Open(operand(x.clone())?, true),
        (Rule::close_eff, [x]) => Effect::Open(operand(x.clone())?, false),
        (Rule::add_eff, [c]) => Effect::Add(fact(c.clone())?),
        (Rule::del_eff, [c]) => Effect::Del(fact(c.clone())?),
        (Rule::set_eff, [t, v]) => Effect::Set(target(t.clone())?, operand(v.clone())?),
        (Rule::when_eff, [c, e]) => Effect::When(operand(c.clone())?, Box::new(effect(e.clone())?)),
        _ => return Err(bad()),
    })
}

fn fact(p: Pair<Rule>) -> Result<Fact, LangError> {
    let s = span(&p);
    let e = operand(p)?;
    match e.kind {
        ExprKind::Call(name, args) => Ok(Fact {
            span: (s.0, s.0 + name.len()),
            name,
            args,
        }),
        _ => Err(LangError::new(
            "`add` and `del` take a fact: name(arguments)",
            s,
        )),
    }
}

/// The number a `set` names: `name` or `name(arguments)`.
fn target(p: Pair<Rule>) -> Result<Fact, LangError> {
    let s = span(&p);
    let e = operand(p)?;
    match e.kind {
        ExprKind::Call(name, args) => Ok(Fact {
            span: (s.0, s.0 + name.len()),
            name,
            args,
        }),
        ExprKind::Var(name) => Ok(Fact {
            span: (s.0, s.0 + name.len()),
            name,
            args: vec![],
        }),
        _ => Err(LangError::new(
            "`set` takes a number: name or name(arguments), then `to` and its value",
            s,
        )),
    }
}

/// Every expression an effect evaluates, for name and type checks.
pub fn operands(e: &Effect) -> Vec<&Expr> {
    match e {
        Effect::Hold(x) | Effect::RobotAt(x) | Effect::Open(x, _) => vec![x],
        Effect::Put { what, place, .. } => vec![what, place],
        Effect::Add(f) | Effect::Del(f) => f.args.iter().collect(),
        Effect::Set(f, v) => f.args.iter().chain(std::iter::once(v)).collect(),
        Effect::When(c, e) => {
            let mut v = vec![c];
            v.extend(operands(e));
            v
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_form_parses() {
        assert!(matches!(parse("hold object").unwrap(), Effect::Hold(_)));
        assert!(matches!(
            parse("put held on place").unwrap(),
            Effect::Put { rel: Rel::On, .. }
        ));
        assert!(matches!(
            parse("put x in bowl(color(x))").unwrap(),
            Effect::Put { rel: Rel::In, .. }
        ));
        assert!(matches!(
            parse("robot at location").unwrap(),
            Effect::RobotAt(_)
        ));
        assert!(matches!(parse("open box").unwrap(), Effect::Open(_, true)));
        assert!(matches!(
            parse("close the_box").unwrap(),
            Effect::Open(_, false)
        ));
        match parse("add locked(front_door, hall)").unwrap() {
            Effect::Add(f) => {
                assert_eq!(f.name, "locked");
                assert_eq!(f.args.len(), 2);
                assert_eq!(f.span, (4, 10));
            }
            other => panic!("{other:?}"),
        }
        match parse("when any b in blocks: on(b, x): del clear(x)").unwrap() {
            Effect::When(c, e) => {
                assert!(matches!(c.kind, ExprKind::Quant { .. }));
                assert!(matches!(*e, Effect::Del(_)));
            }
            other => panic!("{other:?}"),
        }
        match parse("set load(robot) to load(robot) + 1").unwrap() {
            Effect::Set(f, v) => {
                assert_eq!(f.name, "load");
                assert_eq!(f.span, (4, 8));
                assert_eq!(f.args.len(), 1);
                assert!(matches!(v.kind, ExprKind::Arith(..)));
            }
            other => panic!("{other:?}"),
        }
        match parse("when lifts < 3: set lifts to lifts + 1").unwrap() {
            Effect::When(_, e) => match *e {
                Effect::Set(f, _) => assert!(f.args.is_empty() && f.name == "lifts"),
                other => panic!("{other:?}"),
            },
            other => panic!("{other:?}"),
        }
        assert!(parse("set 3 to 4").is_err());
        let e = parse("put held sideways robot").unwrap_err();
        assert!(e.message.contains("expected"), "{e:?}");
        assert!(parse("add 3").is_err());
    }
}
