//! Numbers in spec files within what the runtime can use: a timeout of
//! 1e300 seconds, a negative noise or a billion seeds pass serde's types and
//! would panic, hang or exhaust memory later. Each range is declared once,
//! by the path of keys that leads to it (`*`: any key or list item).

use super::Compiler;
use crate::error::Diagnostic;
use crate::spec::yaml::{Node, NodeValue};

/// A numeric field and the values it may take.
pub(super) struct Range {
    pub path: &'static [&'static str],
    pub low: f64,
    pub high: f64,
    /// The unit, for the message.
    pub unit: &'static str,
}

const fn r(path: &'static [&'static str], low: f64, high: f64, unit: &'static str) -> Range {
    Range {
        path,
        low,
        high,
        unit,
    }
}

/// Planner files.
pub(super) const PLANNER: &[Range] = &[
    r(&["timeout_s"], 0.001, 86_400.0, "seconds"),
    r(&["backoff_ms"], 0.0, 600_000.0, "milliseconds"),
    r(&["attempts"], 1.0, 100.0, "attempts"),
    r(&["max_tokens"], 1.0, 1_000_000.0, "tokens"),
    r(&["score_max_tokens"], 0.0, 16.0, "tokens"),
    r(&["temperature"], 0.0, 2.0, ""),
    r(&["max_parallel"], 1.0, 1024.0, "episodes at once"),
    r(&["search", "budget_states"], 1.0, 1e9, "states"),
    r(&["search", "budget_s"], 0.001, 86_400.0, "seconds"),
    r(&["search", "budget_mb"], 1.0, 65_536.0, "megabytes"),
];

/// Env files (and a task's overrides merged into them).
pub(super) const ENV: &[Range] = &[
    r(&["policy", "pick_noise", "sigma"], 0.0, 0.5, "metres"),
    r(&["policy", "pick_noise", "cap"], 0.0, 10.0, "sigmas"),
    r(
        &["perception", "objects", "precision"],
        0.0,
        1.0,
        "a probability",
    ),
    r(
        &["perception", "objects", "recall"],
        0.0,
        1.0,
        "a probability",
    ),
    r(
        &["perception", "objects", "position_sigma"],
        0.0,
        0.5,
        "metres",
    ),
    r(
        &["perception", "success", "xy_threshold"],
        0.0,
        1.0,
        "metres",
    ),
    r(&["workspace", "x", "*"], -10.0, 10.0, "metres"),
    r(&["workspace", "y", "*"], -10.0, 10.0, "metres"),
    r(&["workspace", "margin"], 0.0, 1.0, "metres"),
    r(&["workspace", "min_distance"], 0.0, 1.0, "metres"),
    r(&["workspace", "spawn_z"], 0.0, 1.0, "metres"),
    r(
        &["vocabulary", "kinds", "*", "size", "*"],
        0.001,
        1.0,
        "metres",
    ),
    r(&["vocabulary", "kinds", "*", "mass"], 0.001, 100.0, "kg"),
    r(
        &["vocabulary", "locations", "*", "xy", "*"],
        -10.0,
        10.0,
        "metres",
    ),
];

/// Task files.
pub(super) const TASK: &[Range] = &[r(&["max_steps"], 1.0, 10_000.0, "steps")];

/// Suite files.
pub(super) const SUITE: &[Range] = &[r(&["seeds"], 1.0, 1_000_000.0, "seeds")];

impl Compiler {
    /// A diagnostic for every number under `root` outside its range.
    pub(super) fn check_ranges(&self, root: &Node, ranges: &[Range], diags: &mut Vec<Diagnostic>) {
        for range in ranges {
            let mut found = vec![];
            collect(root, range.path, &mut found);
            for (name, node) in found {
                let Some(text) = node.as_str() else { continue };
                let Ok(v) = text.trim().parse::<f64>() else {
                    continue; // not a number: the type check says so
                };
                if v.is_finite() && v >= range.low && v <= range.high {
                    continue;
                }
                let unit = if range.unit.is_empty() {
                    String::new()
                } else {
                    format!(" ({})", range.unit)
                };
                diags.push(
                    self.diag(node.span, format!("`{name}` is {text}, out of range"))
                        .with_hint(format!(
                            "use a number from {} to {}{unit}",
                            range.low, range.high
                        )),
                );
            }
        }
    }
}

/// The nodes at a path of keys (`*`: every key or item), with the last key's name.
fn collect<'a>(node: &'a Node, path: &[&'static str], out: &mut Vec<(String, &'a Node)>) {
    let Some((first, rest)) = path.split_first() else {
        return;
    };
    let children: Vec<(String, &Node)> = match (&node.value, *first) {
        (NodeValue::Map(entries), "*") => entries
            .iter()
            .map(|(k, v)| (k.as_str().unwrap_or("").to_string(), v))
            .collect(),
        (NodeValue::Seq(items), "*") => items.iter().map(|v| (String::new(), v)).collect(),
        (NodeValue::Map(_), key) => node
            .get(key)
            .map(|v| vec![(key.to_string(), v)])
            .unwrap_or_default(),
        _ => vec![],
    };
    for (name, child) in children {
        if rest.is_empty() {
            let shown = if name.is_empty() {
                path_name(path)
            } else {
                name
            };
            out.push((shown, child));
        } else {
            collect(child, rest, out);
        }
    }
}

fn path_name(path: &[&str]) -> String {
    path.iter()
        .rev()
        .find(|p| **p != "*")
        .map(|p| p.to_string())
        .unwrap_or_default()
}
