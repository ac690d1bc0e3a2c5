//! YAML text -> a tree of [`Node`]s, each with the span it came from.
//!
//! Built on saphyr's event parser (it has markers; serde_yaml has none).
//! Anchors and aliases are expanded, up to [`MAX_VALUES`] values in all (so an
//! alias bomb stops at its first alias past the limit); nesting deeper than
//! [`MAX_DEPTH`], duplicate keys and multiple documents are errors.

use crate::error::Diagnostic;
use crate::source::{FileId, ScalarStyle, Sources, Span};
use saphyr_parser::{Event, Parser, ScalarStyle as YamlStyle};
use std::collections::{HashMap, HashSet};

/// Deepest nesting of lists and maps in a spec file.
pub const MAX_DEPTH: usize = 64;
/// Most values (scalars, lists, maps) a spec file may expand to, aliases included.
pub const MAX_VALUES: usize = 200_000;

/// A YAML value with its position.
#[derive(Clone, Debug)]
pub struct Node {
    pub value: NodeValue,
    /// Where it was written.
    pub span: Span,
}

/// The shape of a YAML value.
#[derive(Clone, Debug)]
pub enum NodeValue {
    /// A scalar, as written (type resolution is the deserializer's job).
    Scalar(String),
    /// A sequence.
    Seq(Vec<Node>),
    /// A mapping, in source order.
    Map(Vec<(Node, Node)>),
    /// `!remove`: in a file that extends another, takes the key it is the
    /// value of out of the base.
    Remove,
}

impl Node {
    /// The scalar's text, if this is a scalar.
    pub fn as_str(&self) -> Option<&str> {
        match &self.value {
            NodeValue::Scalar(s) => Some(s),
            _ => None,
        }
    }

    /// The value for a key, if this is a map that has it.
    pub fn get(&self, key: &str) -> Option<&Node> {
        match &self.value {
            NodeValue::Map(entries) => entries
                .iter()
                .find(|(k, _)| k.as_str() == Some(key))
                .map(|(_, v)| v),
            _ => None,
        }
    }

    /// True for a plain scalar that YAML reads as null.
    pub fn is_null(&self) -> bool {
        matches!(&self.value, NodeValue::Scalar(s) if self.span.style == ScalarStyle::Plain && matches!(s.as_str(), "" | "~" | "null" | "Null" | "NULL"))
    }

    /// A short name of the node's shape for messages.
    pub fn shape(&self) -> &'static str {
        match &self.value {
            NodeValue::Scalar(_) if self.is_null() => "nothing",
            NodeValue::Scalar(_) => "a scalar",
            NodeValue::Seq(_) => "a list",
            NodeValue::Map(_) => "a map",
            NodeValue::Remove => "`!remove`",
        }
    }
}

/// Parses one YAML document of a loaded file.
pub fn parse(sources: &Sources, file: FileId) -> Result<Node, Diagnostic> {
    let text = &sources.file(file).text;
    let f = sources.file(file);
    let mut builder = Builder {
        sources,
        file,
        stack: vec![],
        anchors: HashMap::new(),
        root: None,
        docs: 0,
        values: 0,
    };
    let mut parser = Parser::new_from_str(text);
    while let Some(ev) = parser.next_event() {
        match ev {
            Ok((event, span)) => {
                let start = f.byte_of_char(span.start.index());
                let end = f.byte_of_char(span.end.index());
                builder.event(event, Span::new(file, start, end))?;
            }
            Err(e) => {
                let m = e.marker();
                let offset = f.byte_of_char(m.index());
                return Err(Diagnostic::at(
                    sources,
                    Span::new(file, offset, offset),
                    format!("YAML syntax: {}", e.info()),
                )
                .with_hint(
                    "check indentation, colons after keys, and that brackets and quotes are closed",
                ));
            }
        }
    }
    Ok(builder.root.unwrap_or(Node {
        value: NodeValue::Map(vec![]),
        span: Span::new(file, 0, 0),
    }))
}

enum Frame {
    Seq(Vec<Node>, Span, usize),
    Map(
        Vec<(Node, Node)>,
        Option<Node>,
        Span,
        usize,
        HashSet<String>,
    ),
}

struct Builder<'a> {
    sources: &'a Sources,
    file: FileId,
    stack: Vec<Frame>,
    anchors: HashMap<usize, Node>,
    root: Option<Node>,
    docs: usize,
    /// Values made so far, aliases counted at their full size.
    values: usize,
}

/// How many values a node holds, itself included.
fn size(n: &Node) -> usize {
    match &n.value {
        NodeValue::Scalar(_) | NodeValue::Remove => 1,
        NodeValue::Seq(items) => 1 + items.iter().map(size).sum::<usize>(),
        NodeValue::Map(entries) => {
            1 + entries
                .iter()
                .map(|(k, v)| size(k) + size(v))
                .sum::<usize>()
        }
    }
}

impl Builder<'_> {
    fn event(&mut self, event: Event<'_>, span: Span) -> Result<(), Diagnostic> {
        match event {
            Event::DocumentStart(_) => {
                self.docs += 1;
                if self.docs > 1 {
                    return Err(Diagnostic::at(
                        self.sources,
                        span,
                        "a spec file holds one YAML document",
                    )
                    .with_hint("remove the second `---` or split the file"));
                }
            }
            Event::Scalar(value, style, anchor, tag) => {
                let mut span = span;
                span.style = match style {
                    YamlStyle::Plain => ScalarStyle::Plain,
                    YamlStyle::SingleQuoted => ScalarStyle::SingleQuoted,
                    YamlStyle::DoubleQuoted => ScalarStyle::DoubleQuoted,
                    YamlStyle::Literal => ScalarStyle::Literal,
                    YamlStyle::Folded => ScalarStyle::Folded,
                };
                self.count(1, span)?;
                let removes = tag
                    .as_ref()
                    .is_some_and(|t| t.handle == "!" && t.suffix == "remove");
                if removes && !value.is_empty() {
                    return Err(Diagnostic::at(
                        self.sources,
                        span,
                        "`!remove` stands alone: it takes the key out of the base file",
                    )
                    .with_hint("write `KEY: !remove`"));
                }
                let node = Node {
                    value: if removes {
                        NodeValue::Remove
                    } else {
                        NodeValue::Scalar(value.into_owned())
                    },
                    span,
                };
                self.push(node, anchor)?;
            }
            Event::SequenceStart(anchor, _) => {
                self.enter(span)?;
                self.stack.push(Frame::Seq(vec![], span, anchor))
            }
            Event::MappingStart(anchor, _) => {
                self.enter(span)?;
                self.stack
                    .push(Frame::Map(vec![], None, span, anchor, HashSet::new()))
            }
            Event::SequenceEnd => {
                if let Some(Frame::Seq(items, span, anchor)) = self.stack.pop() {
                    let span = items
                        .first()
                        .map(|n| Span::new(self.file, span.start.min(n.span.start), span.end))
                        .unwrap_or(span);
                    self.push(
                        Node {
                            value: NodeValue::Seq(items),
                            span,
                        },
                        anchor,
                    )?;
                }
            }
            Event::MappingEnd => {
                if let Some(Frame::Map(entries, _, span, anchor, _)) = self.stack.pop() {
                    // Block mappings get an empty span from the parser: point at the first key.
                    let span = match entries.first() {
                        Some((k, _)) if span.start == span.end || k.span.start < span.start => {
                            Span::new(self.file, k.span.start, k.span.end)
                        }
                        _ => span,
                    };
                    self.push(
                        Node {
                            value: NodeValue::Map(entries),
                            span,
                        },
                        anchor,
                    )?;
                }
            }
            Event::Alias(id) => {
                let node = self.anchors.get(&id).cloned().ok_or_else(|| {
                    Diagnostic::at(self.sources, span, "alias to an unknown anchor")
                })?;
                self.count(size(&node), span)?;
                let node = Node { span, ..node };
                self.push(node, 0)?;
            }
            _ => {}
        }
        Ok(())
    }

    /// One more level of nesting, within [`MAX_DEPTH`].
    fn enter(&mut self, span: Span) -> Result<(), Diagnostic> {
        if self.stack.len() >= MAX_DEPTH {
            return Err(Diagnostic::at(
                self.sources,
                span,
                format!("lists and maps nest deeper than {MAX_DEPTH} levels here"),
            )
            .with_hint("spec files are shallow; flatten this value"));
        }
        self.count(1, span)
    }

    /// `n` more values, within [`MAX_VALUES`].
    fn count(&mut self, n: usize, span: Span) -> Result<(), Diagnostic> {
        self.values = self.values.saturating_add(n);
        if self.values > MAX_VALUES {
            return Err(Diagnostic::at(
                self.sources,
                span,
                format!("this file expands to more than {MAX_VALUES} values"),
            )
            .with_hint("aliases (`*name`) copy what their anchor holds; an alias of aliases grows exponentially"));
        }
        Ok(())
    }

    fn push(&mut self, node: Node, anchor: usize) -> Result<(), Diagnostic> {
        if anchor != 0 {
            self.anchors.insert(anchor, node.clone());
        }
        match self.stack.last_mut() {
            None => self.root = Some(node),
            Some(Frame::Seq(items, _, _)) => items.push(node),
            Some(Frame::Map(entries, pending, _, _, keys)) => match pending.take() {
                None => {
                    if let Some(key) = node.as_str()
                        && !keys.insert(key.to_string())
                        && let Some((first, _)) =
                            entries.iter().find(|(k, _)| k.as_str() == Some(key))
                    {
                        let (line, _) = self.sources.file(self.file).line_col(first.span.start);
                        return Err(Diagnostic::at(
                            self.sources,
                            node.span,
                            format!("duplicate key `{key}`"),
                        )
                        .with_hint(format!("`{key}` is already set on line {line}")));
                    }
                    *pending = Some(node);
                }
                Some(key) => entries.push((key, node)),
            },
        }
        Ok(())
    }
}
