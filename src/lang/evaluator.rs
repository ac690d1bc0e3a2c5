//! Evaluates expr-language ASTs against a [`Scope`] that supplies names and
//! functions (the world state, the episode, the scene sampler).

use super::LangError;
use super::expr::{ArithOp, CmpOp, Expr, ExprKind, Lit};
use indexmap::IndexMap;
use serde::{Serialize, Serializer};
use std::fmt;

/// A run-time value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Nothing (a missing event, no held object).
    None,
    /// A boolean.
    Bool(bool),
    /// An integer.
    Int(i64),
    /// A number.
    Float(f64),
    /// Text.
    Str(String),
    /// An object, by name.
    Obj(String),
    /// A location, by name.
    Loc(String),
    List(Vec<Value>),
    /// A record (an event's fields).
    Record(IndexMap<String, Value>),
}

impl Value {
    /// Truthiness: none, false, 0, "" and [] are false.
    pub fn truthy(&self) -> bool {
        match self {
            Value::None => false,
            Value::Bool(b) => *b,
            Value::Int(i) => *i != 0,
            Value::Float(f) => *f != 0.0,
            Value::Str(s) => !s.is_empty(),
            Value::List(l) => !l.is_empty(),
            Value::Obj(_) | Value::Loc(_) | Value::Record(_) => true,
        }
    }

    /// The name of an object, location or text value.
    pub fn as_name(&self) -> Option<&str> {
        match self {
            Value::Str(s) | Value::Obj(s) | Value::Loc(s) => Some(s),
            _ => None,
        }
    }

    /// The items of a list.
    pub fn as_list(&self) -> Option<&[Value]> {
        match self {
            Value::List(l) => Some(l),
            _ => None,
        }
    }

    /// A short name of the value's type for messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::None => "none",
            Value::Bool(_) => "a boolean",
            Value::Int(_) => "an integer",
            Value::Float(_) => "a number",
            Value::Str(_) => "text",
            Value::Obj(_) => "an object",
            Value::Loc(_) => "a location",
            Value::List(_) => "a list",
            Value::Record(_) => "a record",
        }
    }

    /// Converts to JSON (objects and locations become their names).
    pub fn to_json(&self) -> serde_json::Value {
        match self {
            Value::None => serde_json::Value::Null,
            Value::Bool(b) => (*b).into(),
            Value::Int(i) => (*i).into(),
            Value::Float(f) => serde_json::Number::from_f64(*f)
                .map(Into::into)
                .unwrap_or(serde_json::Value::Null),
            Value::Str(s) | Value::Obj(s) | Value::Loc(s) => s.clone().into(),
            Value::List(l) => l.iter().map(Value::to_json).collect::<Vec<_>>().into(),
            Value::Record(r) => r
                .iter()
                .map(|(k, v)| (k.clone(), v.to_json()))
                .collect::<serde_json::Map<_, _>>()
                .into(),
        }
    }

    /// Converts from JSON (strings stay text).
    pub fn from_json(v: &serde_json::Value) -> Value {
        match v {
            serde_json::Value::Null => Value::None,
            serde_json::Value::Bool(b) => Value::Bool(*b),
            serde_json::Value::Number(n) => n
                .as_i64()
                .map(Value::Int)
                .unwrap_or(Value::Float(n.as_f64().unwrap_or(0.0))),
            serde_json::Value::String(s) => Value::Str(s.clone()),
            serde_json::Value::Array(a) => Value::List(a.iter().map(Value::from_json).collect()),
            serde_json::Value::Object(o) => Value::Record(
                o.iter()
                    .map(|(k, v)| (k.clone(), Value::from_json(v)))
                    .collect(),
            ),
        }
    }

    /// Equality as `==` decides: numbers by value, names without case.
    pub fn same(&self, other: &Value) -> bool {
        match (self, other) {
            (Value::Int(a), Value::Float(b)) | (Value::Float(b), Value::Int(a)) => {
                (*a as f64) == *b
            }
            _ => match (self.as_name(), other.as_name()) {
                (Some(a), Some(b)) => a.eq_ignore_ascii_case(b),
                _ => self == other,
            },
        }
    }

    /// An integer or a number as a float.
    pub fn number(&self) -> Option<f64> {
        match self {
            Value::Int(i) => Some(*i as f64),
            Value::Float(f) => Some(*f),
            _ => None,
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::None => f.write_str("none"),
            Value::Bool(b) => write!(f, "{b}"),
            Value::Int(i) => write!(f, "{i}"),
            Value::Float(x) => write!(f, "{x}"),
            Value::Str(s) | Value::Obj(s) | Value::Loc(s) => f.write_str(s),
            Value::List(l) => {
                let items: Vec<String> = l.iter().map(|v| v.to_string()).collect();
                write!(f, "[{}]", items.join(", "))
            }
            Value::Record(_) => f.write_str(&self.to_json().to_string()),
        }
    }
}

impl Serialize for Value {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_json().serialize(s)
    }
}

/// Names and functions an expression can use.
pub trait Scope {
    /// The value of a name, or `None` if the scope does not know it.
    fn var(&self, name: &str) -> Option<Value>;
    /// Calls a function; `None` if the scope does not know it.
    fn call(&mut self, name: &str, args: &[Value]) -> Option<Result<Value, String>>;
    /// `name.field` without building the whole record of `name`; `None` if
    /// the scope has no shortcut for it.
    fn field(&self, name: &str, field: &str) -> Option<Value> {
        let _ = (name, field);
        None
    }
}

/// Evaluates an expression.
pub fn eval(e: &Expr, scope: &mut dyn Scope) -> Result<Value, LangError> {
    Evaluator {
        scope,
        outer: &[],
        locals: vec![],
    }
    .eval(e)
}

/// Evaluates an expression with extra local names bound (innermost last).
pub fn eval_with(
    e: &Expr,
    scope: &mut dyn Scope,
    locals: &[(String, Value)],
) -> Result<Value, LangError> {
    Evaluator {
        scope,
        outer: locals,
        locals: vec![],
    }
    .eval(e)
}

struct Evaluator<'a> {
    scope: &'a mut dyn Scope,
    /// Names bound by the caller (innermost last), borrowed.
    outer: &'a [(String, Value)],
    /// Names bound by quantifiers inside the expression (innermost last).
    locals: Vec<(String, Value)>,
}

impl Evaluator<'_> {
    /// A bound name's value: quantifiers' first, then the caller's.
    fn local(&self, name: &str) -> Option<&Value> {
        self.locals
            .iter()
            .rev()
            .chain(self.outer.iter().rev())
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
    }
}

impl Evaluator<'_> {
    fn eval(&mut self, e: &Expr) -> Result<Value, LangError> {
        let err = |m: String| LangError::new(m, e.span);
        Ok(match &e.kind {
            ExprKind::Lit(l) => match l {
                Lit::None => Value::None,
                Lit::Bool(b) => Value::Bool(*b),
                Lit::Int(i) => Value::Int(*i),
                Lit::Float(f) => Value::Float(*f),
                Lit::Str(s) => Value::Str(s.clone()),
            },
            ExprKind::Var(name) => {
                if let Some(v) = self.local(name) {
                    v.clone()
                } else if let Some(v) = self.scope.var(name) {
                    v
                } else if let Some(r) = self.scope.call(name, &[]) {
                    r.map_err(err)?
                } else {
                    return Err(err(format!("unknown name `{name}`")));
                }
            }
            ExprKind::Field(base, field) => {
                let shortcut = match &base.kind {
                    ExprKind::Var(n) if self.local(n).is_none() => self.scope.field(n, field),
                    _ => None,
                };
                match shortcut {
                    Some(v) => v,
                    None => match self.eval(base)? {
                        Value::Record(r) => r.get(field).cloned().unwrap_or(Value::None),
                        Value::None => Value::None,
                        other => match self.scope.call(field, std::slice::from_ref(&other)) {
                            Some(r) => r.map_err(err)?,
                            None => {
                                return Err(err(format!(
                                    "{} has no field `{field}`",
                                    other.type_name()
                                )));
                            }
                        },
                    },
                }
            }
            ExprKind::Index(base, idx) => {
                let b = self.eval(base)?;
                let i = self.eval(idx)?;
                match (&b, &i) {
                    (Value::List(l), Value::Int(i)) => {
                        let n = l.len() as i64;
                        let k = if *i < 0 { n + i } else { *i };
                        if k < 0 || k >= n {
                            return Err(err(format!(
                                "index {i} is out of range for a list of {n}"
                            )));
                        }
                        l[k as usize].clone()
                    }
                    _ => {
                        return Err(err(format!(
                            "cannot index {} with {}",
                            b.type_name(),
                            i.type_name()
                        )));
                    }
                }
            }
            ExprKind::Call(name, args) => {
                let vals = args
                    .iter()
                    .map(|a| self.eval(a))
                    .collect::<Result<Vec<_>, _>>()?;
                match builtin(name, &vals) {
                    Some(r) => r.map_err(err)?,
                    None => match self.scope.call(name, &vals) {
                        Some(r) => r.map_err(err)?,
                        None => return Err(err(format!("unknown function `{name}`"))),
                    },
                }
            }
            ExprKind::List(items) => Value::List(
                items
                    .iter()
                    .map(|a| self.eval(a))
                    .collect::<Result<_, _>>()?,
            ),
            ExprKind::Not(a) => Value::Bool(!self.eval(a)?.truthy()),
            ExprKind::And(items) => {
                for a in items {
                    if !self.eval(a)?.truthy() {
                        return Ok(Value::Bool(false));
                    }
                }
                Value::Bool(true)
            }
            ExprKind::Or(items) => {
                for a in items {
                    if self.eval(a)?.truthy() {
                        return Ok(Value::Bool(true));
                    }
                }
                Value::Bool(false)
            }
            ExprKind::Cmp(op, a, b) => {
                let x = self.eval(a)?;
                let y = self.eval(b)?;
                Value::Bool(compare(*op, &x, &y).map_err(err)?)
            }
            ExprKind::Arith(op, a, b) => {
                let x = self.eval(a)?;
                let y = self.eval(b)?;
                combine(*op, &x, &y).map_err(err)?
            }
            ExprKind::Quant {
                all,
                var,
                domain,
                body,
            } => {
                let d = self.eval(domain)?;
                let Value::List(items) = d else {
                    return Err(err(format!(
                        "`{}` needs a list to range over, found {}",
                        if *all { "all" } else { "any" },
                        d.type_name()
                    )));
                };
                for item in items {
                    self.locals.push((var.clone(), item));
                    let r = self.eval(body);
                    self.locals.pop();
                    if r?.truthy() != *all {
                        return Ok(Value::Bool(!*all));
                    }
                }
                Value::Bool(*all)
            }
            ExprKind::Filter { var, domain, cond } => {
                let d = self.eval(domain)?;
                let Value::List(items) = d else {
                    return Err(err(format!(
                        "`[{var} in ... if ...]` needs a list to range over, found {}",
                        d.type_name()
                    )));
                };
                let mut kept = vec![];
                for item in items {
                    self.locals.push((var.clone(), item));
                    let r = self.eval(cond);
                    let item = self.locals.pop().map(|(_, v)| v);
                    if r?.truthy()
                        && let Some(item) = item
                    {
                        kept.push(item);
                    }
                }
                Value::List(kept)
            }
        })
    }
}

/// A comparison of two values, as `a op b` decides it.
pub fn compare(op: CmpOp, x: &Value, y: &Value) -> Result<bool, String> {
    Ok(match op {
        CmpOp::Eq => x.same(y),
        CmpOp::Ne => !x.same(y),
        CmpOp::In | CmpOp::NotIn => {
            let found = match y {
                Value::List(l) => l.iter().any(|v| v.same(x)),
                Value::Str(s) => x.as_name().is_some_and(|n| s.contains(n)),
                Value::None => false,
                other => {
                    return Err(format!(
                        "`in` needs a list on the right, found {}",
                        other.type_name()
                    ));
                }
            };
            found == (op == CmpOp::In)
        }
        _ => {
            let (Some(p), Some(q)) = (x.number(), y.number()) else {
                return Err(format!(
                    "cannot order {} and {}",
                    x.type_name(),
                    y.type_name()
                ));
            };
            match op {
                CmpOp::Lt => p < q,
                CmpOp::Le => p <= q,
                CmpOp::Gt => p > q,
                _ => p >= q,
            }
        }
    })
}

/// `a + b` or `a - b` on two values.
pub fn combine(op: ArithOp, x: &Value, y: &Value) -> Result<Value, String> {
    Ok(match (op, x, y) {
        (ArithOp::Add, Value::List(p), Value::List(q)) => {
            Value::List(p.iter().chain(q).cloned().collect())
        }
        (ArithOp::Sub, Value::List(p), Value::List(q)) => Value::List(
            p.iter()
                .filter(|v| !q.iter().any(|w| w.same(v)))
                .cloned()
                .collect(),
        ),
        (ArithOp::Sub, Value::List(p), other) => {
            Value::List(p.iter().filter(|v| !v.same(other)).cloned().collect())
        }
        (_, Value::Int(p), Value::Int(q)) => Value::Int(if op == ArithOp::Add {
            p.saturating_add(*q)
        } else {
            p.saturating_sub(*q)
        }),
        _ => match (x.number(), y.number()) {
            (Some(p), Some(q)) => Value::Float(if op == ArithOp::Add { p + q } else { p - q }),
            _ => {
                return Err(format!(
                    "cannot combine {} and {}",
                    x.type_name(),
                    y.type_name()
                ));
            }
        },
    })
}

/// A builtin function's value (`None`: no builtin of that name takes these arguments).
pub fn builtin(name: &str, args: &[Value]) -> Option<Result<Value, String>> {
    Some(match (name, args) {
        ("len", [Value::List(l)]) => Ok(Value::Int(l.len() as i64)),
        ("len", [Value::Str(s)]) => Ok(Value::Int(s.chars().count() as i64)),
        ("len", [other]) => Err(format!("len() needs a list, found {}", other.type_name())),
        ("count", [Value::List(l)]) => Ok(Value::Int(l.len() as i64)),
        ("count", [other]) => Err(format!("count() needs a list, found {}", other.type_name())),
        // The first item, or none for an empty list (as `held` is none
        // when nothing is held): never an error for a list.
        ("first", [Value::List(l)]) => Ok(l.first().cloned().unwrap_or(Value::None)),
        ("first", [other]) => Err(format!("first() needs a list, found {}", other.type_name())),
        ("distinct", [Value::List(l)]) => Ok(Value::Bool(
            l.iter()
                .enumerate()
                .all(|(i, a)| l[..i].iter().all(|b| !a.same(b))),
        )),
        ("distinct", [other]) => Err(format!(
            "distinct() needs a list, found {}",
            other.type_name()
        )),
        ("name", [v]) => match v.as_name() {
            Some(n) => Ok(Value::Str(n.to_string())),
            None => Err(format!(
                "name() needs an object or a location, found {}",
                v.type_name()
            )),
        },
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::expr::parse;

    struct S;
    impl Scope for S {
        fn var(&self, name: &str) -> Option<Value> {
            match name {
                "blocks" => Some(Value::List(vec![
                    Value::Obj("red block".into()),
                    Value::Obj("blue block".into()),
                ])),
                "held" => Some(Value::Obj("coke".into())),
                _ => None,
            }
        }
        fn call(&mut self, name: &str, args: &[Value]) -> Option<Result<Value, String>> {
            match name {
                "red" => Some(Ok(Value::Bool(args[0].as_name() == Some("red block")))),
                _ => None,
            }
        }
    }

    fn ev(src: &str) -> Value {
        eval(&parse(src).unwrap(), &mut S).unwrap()
    }

    #[test]
    fn quantifiers_and_membership() {
        assert_eq!(ev("any b in blocks: red(b)"), Value::Bool(true));
        assert_eq!(ev("all b in blocks: red(b)"), Value::Bool(false));
        assert_eq!(ev("held in [\"coke\", \"tea\"]"), Value::Bool(true));
        assert_eq!(ev("len(blocks - [blocks[0]])"), Value::Int(1));
    }

    #[test]
    fn filters_count_and_first() {
        assert_eq!(
            ev("[b in blocks if red(b)]"),
            Value::List(vec![Value::Obj("red block".into())])
        );
        assert_eq!(ev("count([b in blocks if not red(b)])"), Value::Int(1));
        assert_eq!(ev("count([b in blocks if red(b)]) < 2"), Value::Bool(true));
        assert_eq!(
            ev("first([b in blocks if not red(b)])"),
            Value::Obj("blue block".into())
        );
        assert_eq!(ev("first([b in blocks if false])"), Value::None);
        assert_eq!(ev("first([])"), Value::None);
        // The bound name is the filter's own: outside, `b` is unknown again.
        let e = eval(&parse("[b in blocks if red(b)] + [b]").unwrap(), &mut S).unwrap_err();
        assert!(e.message.contains("`b`"), "{}", e.message);
        let e = eval(&parse("[b in held if true]").unwrap(), &mut S).unwrap_err();
        assert!(e.message.contains("needs a list"), "{}", e.message);
        let e = eval(&parse("count(held)").unwrap(), &mut S).unwrap_err();
        assert!(e.message.contains("count() needs a list"), "{}", e.message);
    }

    #[test]
    fn unknown_name_is_an_error_not_a_panic() {
        let e = eval(&parse("nope + 1").unwrap(), &mut S).unwrap_err();
        assert!(e.message.contains("nope"));
    }
}
