//! What of the goal holds at the end of an episode: each conjunct of the
//! goal, and each item of an `all` over a list, true or false. Recorded in
//! the outcome, so a failure says which part was missed.

use crate::lang::evaluator::{self, Scope, Value};
use crate::lang::expr::{Expr, ExprKind};
use crate::record::GoalPart;

/// The most parts recorded (a goal over thousands of items says how many
/// more there were in the last).
const MAX_PARTS: usize = 64;

/// The parts of `goal` (whose source is `text`) and whether each holds.
pub fn goal_parts(goal: &Expr, text: &str, scope: &mut dyn Scope) -> Vec<GoalPart> {
    let mut out = vec![];
    parts(goal, text, scope, &mut vec![], &mut out);
    if out.len() > MAX_PARTS {
        let more = out.len() - MAX_PARTS + 1;
        let held = out[MAX_PARTS - 1..].iter().filter(|p| p.holds).count();
        out.truncate(MAX_PARTS - 1);
        out.push(GoalPart {
            part: format!("... {more} more parts ({held} hold)"),
            holds: held == more,
        });
    }
    out
}

fn source<'a>(e: &Expr, text: &'a str) -> &'a str {
    text.get(e.span.0..e.span.1).unwrap_or("?").trim()
}

fn parts(
    e: &Expr,
    text: &str,
    scope: &mut dyn Scope,
    locals: &mut Vec<(String, Value)>,
    out: &mut Vec<GoalPart>,
) {
    match &e.kind {
        ExprKind::And(items) => {
            for x in items {
                parts(x, text, scope, locals, out);
            }
        }
        ExprKind::Quant {
            all: true,
            var,
            domain,
            body,
        } => {
            let Ok(Value::List(items)) = evaluator::eval_with(domain, scope, locals) else {
                return crisp(e, text, scope, locals, out);
            };
            for item in items {
                let shown = match item.as_name() {
                    Some(n) => n.to_string(),
                    None => format!("{item:?}"),
                };
                locals.push((var.clone(), item));
                let holds = holds(body, scope, locals);
                locals.pop();
                out.push(GoalPart {
                    part: format!("{} (for {var} = {shown})", source(body, text)),
                    holds,
                });
            }
        }
        _ => crisp(e, text, scope, locals, out),
    }
}

fn holds(e: &Expr, scope: &mut dyn Scope, locals: &[(String, Value)]) -> bool {
    evaluator::eval_with(e, scope, locals)
        .map(|v| v.truthy())
        .unwrap_or(false)
}

fn crisp(
    e: &Expr,
    text: &str,
    scope: &mut dyn Scope,
    locals: &[(String, Value)],
    out: &mut Vec<GoalPart>,
) {
    out.push(GoalPart {
        part: source(e, text).to_string(),
        holds: holds(e, scope, locals),
    });
}
