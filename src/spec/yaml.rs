//! YAML text -> a tree of [`Node`]s, each with the span it came from.
//!
//! Built on saphyr's event parser (it has markers; serde_yaml has none).
//! Anchors and aliases are expanded; duplicate keys and multiple documents
//! are errors.

use crate::error::Diagnostic;
use crate::source::{FileId, ScalarStyle, Sources, Span};
use saphyr_parser::{Event, Parser, ScalarStyle as YamlStyle};
use std::collections::HashMap;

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
    Map(Vec<(Node, Node)>, Option<Node>, Span, usize),
}

struct Builder<'a> {
    sources: &'a Sources,
    file: FileId,
    stack: Vec<Frame>,
    anchors: HashMap<usize, Node>,
    root: Option<Node>,
    docs: usize,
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
            Event::Scalar(value, style, anchor, _tag) => {
                let mut span = span;
                span.style = match style {
                    YamlStyle::Plain => ScalarStyle::Plain,
                    YamlStyle::SingleQuoted => ScalarStyle::SingleQuoted,
                    YamlStyle::DoubleQuoted => ScalarStyle::DoubleQuoted,
                    YamlStyle::Literal => ScalarStyle::Literal,
                    YamlStyle::Folded => ScalarStyle::Folded,
                };
                let node = Node {
                    value: NodeValue::Scalar(value.into_owned()),
                    span,
                };
                self.push(node, anchor)?;
            }
            Event::SequenceStart(anchor, _) => self.stack.push(Frame::Seq(vec![], span, anchor)),
            Event::MappingStart(anchor, _) => {
                self.stack.push(Frame::Map(vec![], None, span, anchor))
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
                if let Some(Frame::Map(entries, _, span, anchor)) = self.stack.pop() {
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
                let node = Node { span, ..node };
                self.push(node, 0)?;
            }
            _ => {}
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
            Some(Frame::Map(entries, pending, _, _)) => match pending.take() {
                None => {
                    if let Some(key) = node.as_str()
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
