//! The episode graph: the compiled flow as nodes with ids and explicit
//! edges. The interpreter runs it, `graph` draws it, static checks walk it,
//! and replays align on its node ids.

use crate::lang::expr::Expr;
pub use crate::record::EndReason;
use crate::source::Span;
use std::fmt::Write;

/// What a node does.
#[derive(Clone, Debug)]
pub enum Op {
    /// The system writes an event of a format kind.
    Say {
        /// Format kind index.
        kind: usize,
    },
    /// The planner writes a line.
    Plan {
        /// Format kind index of the line.
        kind: usize,
        /// Inline kinds that may follow, per group, and whether the group is optional.
        suffixes: Vec<(Vec<usize>, bool)>,
    },
    /// Execute the last action.
    Act,
    /// Perception writes a feedback event.
    Feedback {
        channel: String,
        /// Format kind index.
        kind: usize,
    },
    /// The human answers the last question.
    AskHuman {
        /// Format kind index of the answer.
        kind: usize,
    },
    /// The human may interject.
    ListenHuman {
        /// Format kind index of the interjection.
        kind: usize,
    },
    /// Two-way branch: `next[0]` if the condition holds, else `next[1]`.
    Branch {
        /// The condition.
        cond: Expr,
        /// Its source text.
        text: String,
    },
    /// Counted loop head: `next[0]` into the body while under the bound, else `next[1]`.
    Loop {
        /// Maximum iterations.
        bound: u32,
    },
    /// The episode ends.
    End {
        /// Why.
        reason: EndReason,
    },
}

/// A graph node.
#[derive(Clone, Debug)]
pub struct Node {
    /// Stable id (`n0`, `n1`, ... in flow order).
    pub id: String,
    /// What it does.
    pub op: Op,
    /// Successors (see [`Op`] for their meaning).
    pub next: Vec<usize>,
    /// The flow statement it came from.
    pub span: Span,
    /// A short label for drawings.
    pub label: String,
}

/// The compiled episode graph; node 0 is the entry.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    /// Nodes; edges are indices into this list, so only the compiler adds them.
    pub(crate) nodes: Vec<Node>,
}

impl Graph {
    /// The nodes, in flow order; node 0 is the entry.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// Indices of nodes reachable from the entry.
    pub fn reachable(&self) -> Vec<bool> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack = vec![0usize];
        while let Some(n) = stack.pop() {
            if n >= self.nodes.len() || seen[n] {
                continue;
            }
            seen[n] = true;
            stack.extend(self.nodes[n].next.iter().copied());
        }
        seen
    }

    fn edge_label(&self, n: usize, i: usize) -> Option<&'static str> {
        match (&self.nodes[n].op, i) {
            (Op::Branch { .. }, 0) => Some("yes"),
            (Op::Branch { .. }, _) => Some("no"),
            (Op::Loop { .. }, 0) => Some("body"),
            (Op::Loop { .. }, _) => Some("done"),
            _ => None,
        }
    }

    /// Graphviz DOT.
    pub fn to_dot(&self, name: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "digraph {:?} {{", name);
        let _ = writeln!(s, "  node [fontname=\"Helvetica\"];");
        for n in &self.nodes {
            let shape = match n.op {
                Op::Branch { .. } => "diamond",
                Op::Loop { .. } => "hexagon",
                Op::End { .. } => "doublecircle",
                Op::Plan { .. } => "box, style=bold",
                _ => "box",
            };
            let _ = writeln!(
                s,
                "  {} [label={:?}, shape={shape}];",
                n.id,
                format!("{}: {}", n.id, n.label)
            );
        }
        for (i, n) in self.nodes.iter().enumerate() {
            for (j, &t) in n.next.iter().enumerate() {
                match self.edge_label(i, j) {
                    Some(l) => {
                        let _ = writeln!(s, "  {} -> {} [label={l:?}];", n.id, self.nodes[t].id);
                    }
                    None => {
                        let _ = writeln!(s, "  {} -> {};", n.id, self.nodes[t].id);
                    }
                }
            }
        }
        s.push_str("}\n");
        s
    }

    /// Mermaid flowchart.
    pub fn to_mermaid(&self) -> String {
        let mut s = String::from("flowchart TD\n");
        for n in &self.nodes {
            let label = format!("{}: {}", n.id, n.label).replace('"', "#quot;");
            let _ = match n.op {
                Op::Branch { .. } => writeln!(s, "  {}{{\"{label}\"}}", n.id),
                Op::Loop { .. } => writeln!(s, "  {}{{{{\"{label}\"}}}}", n.id),
                Op::End { .. } => writeln!(s, "  {}((\"{label}\"))", n.id),
                _ => writeln!(s, "  {}[\"{label}\"]", n.id),
            };
        }
        for (i, n) in self.nodes.iter().enumerate() {
            for (j, &t) in n.next.iter().enumerate() {
                let _ = match self.edge_label(i, j) {
                    Some(l) => writeln!(s, "  {} -->|{l}| {}", n.id, self.nodes[t].id),
                    None => writeln!(s, "  {} --> {}", n.id, self.nodes[t].id),
                };
            }
        }
        s
    }
}
