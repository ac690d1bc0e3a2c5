//! Spec files: loading YAML with positions, `extends:` and file references
//! resolved relative to the file that wrote them, typed deserialization.

pub mod de;
pub mod inputs;
pub mod types;
pub mod yaml;

pub use de::Spanned;
use types::*;
use yaml::{Node, NodeValue};

use crate::error::{Diagnostic, Error, Result, names_hint};
use crate::source::{FileId, MAX_SPEC_BYTES, ReadError, Sources, Span, read_text};
use std::collections::{HashMap, HashSet};
use std::path::{Component, Path, PathBuf};

/// Loads spec files and keeps their sources for diagnostics. It knows
/// every file it read and its hash, and which of them a piece of work (a
/// task's compilation) used; with recorded inputs it reads files from
/// those (by their hashes) instead of the disk.
#[derive(Debug, Default)]
pub struct Loader {
    /// Every file read so far.
    pub sources: Sources,
    nodes: HashMap<PathBuf, (FileId, Node)>,
    texts: HashMap<PathBuf, FileId>,
    /// SHA-256 of every file read.
    hashes: HashMap<PathBuf, String>,
    /// The files each open piece of tracked work has used, innermost last.
    frames: Vec<Vec<PathBuf>>,
    /// Where files come from instead of their paths, when set.
    recorded: Option<inputs::Recorded>,
}

/// A loaded spec: its typed value, its file and its resolved YAML.
#[derive(Clone, Debug)]
pub struct Loaded<T> {
    /// The typed spec.
    pub spec: T,
    /// The file it was loaded from (after `extends:`, the child).
    pub file: FileId,
    /// The merged YAML tree.
    pub node: Node,
}

/// The project's `specs/` directory: the nearest `specs/` with an `envs/`,
/// `formats/` or `tasks/` inside, from the working directory upward (as
/// cargo finds Cargo.toml).
pub fn project_specs() -> Option<PathBuf> {
    let cwd = std::env::current_dir().ok()?;
    cwd.ancestors()
        .map(|a| a.join("specs"))
        .find(|s| {
            ["envs", "formats", "tasks"]
                .iter()
                .any(|k| s.join(k).is_dir())
        })
        .map(|s| match s.strip_prefix(&cwd) {
            // Run from inside specs/ itself: that is `.`, not an empty path.
            Ok(rel) if rel.as_os_str().is_empty() => PathBuf::from("."),
            Ok(rel) => rel.to_path_buf(),
            Err(_) => s,
        })
}

/// Cleans `a/b/../c` into `a/c` without touching the file system.
pub fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                let last = out.components().next_back();
                if matches!(last, Some(Component::Normal(_))) {
                    out.pop();
                } else {
                    out.push("..");
                }
            }
            other => out.push(other),
        }
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

impl Loader {
    /// A loader with nothing loaded.
    pub fn new() -> Loader {
        Loader::default()
    }

    /// A loader that reads the files of a recording: each path from its
    /// recorded copy, and nothing that was not recorded.
    pub fn with_recorded(recorded: inputs::Recorded) -> Loader {
        Loader {
            recorded: Some(recorded),
            ..Loader::default()
        }
    }

    /// Starts tracking the files the next piece of work reads.
    pub fn track(&mut self) {
        self.frames.push(vec![]);
    }

    /// Ends the innermost tracking: the files read since [`Loader::track`]
    /// (each once, in first-read order) with their SHA-256.
    pub fn tracked(&mut self) -> Vec<(PathBuf, String)> {
        let files = self.frames.pop().unwrap_or_default();
        files
            .into_iter()
            .filter_map(|p| self.hashes.get(&p).map(|h| (p, h.clone())))
            .collect()
    }

    /// Counts files as read by every tracked piece of work (a cached
    /// result that used them is reused).
    pub fn touch(&mut self, paths: &[PathBuf]) {
        for frame in &mut self.frames {
            for p in paths {
                if !frame.contains(p) {
                    frame.push(p.clone());
                }
            }
        }
    }

    /// Reads a file's text: from the recorded inputs when there are some
    /// (checked against their hash), else from disk; remembers its hash.
    fn fetch(&mut self, path: &Path, from: Option<Span>) -> Result<String> {
        let text = match &self.recorded {
            Some(r) => r
                .read(path)
                .map_err(|why| self.not_recorded(path, from, why))?,
            None => read_text(path, MAX_SPEC_BYTES).map_err(|e| self.missing(path, from, e))?,
        };
        self.hashes.insert(
            path.to_path_buf(),
            crate::spec::inputs::sha256_hex(text.as_bytes()),
        );
        Ok(text)
    }

    fn not_recorded(&self, path: &Path, from: Option<Span>, why: String) -> Error {
        let hint = "a recording is replayed with the files it was recorded with (paths relative to the transcript's directory, or the run directory's copies); pass --specs DIR or --task FILE to replay it against other files";
        match from {
            Some(span) => Error::spec(vec![self.diag(span, why).with_hint(hint)]),
            None => Error::input(format!("{}: {why}\n  = hint: {hint}", path.display())),
        }
    }

    fn diag(&self, span: Span, msg: impl Into<String>) -> Diagnostic {
        Diagnostic::at(&self.sources, span, msg)
    }

    /// Reads a text file (prefixes, templates) and returns its id.
    pub fn read_text(&mut self, path: &Path, from: Option<Span>) -> Result<FileId> {
        let path = normalize(path);
        self.touch(std::slice::from_ref(&path));
        if let Some(&id) = self.texts.get(&path) {
            return Ok(id);
        }
        let text = self.fetch(&path, from)?;
        let id = self.sources.add(path.clone(), text);
        self.texts.insert(path, id);
        Ok(id)
    }

    fn missing(&self, path: &Path, from: Option<Span>, e: ReadError) -> Error {
        match from {
            Some(span) => {
                let hint = match crate::error::missing_file_hint(path) {
                    Some(dym) if e.io_kind() == Some(std::io::ErrorKind::NotFound) => {
                        format!("{dym} (paths are relative to the file that names them)")
                    }
                    _ => "paths are relative to the file that names them".to_string(),
                };
                Error::spec(vec![
                    self.diag(span, format!("cannot read `{}`: {e}", path.display()))
                        .with_hint(hint),
                ])
            }
            None => Error::read(path, &e),
        }
    }

    /// Reads and parses a YAML file, without resolving `extends:`.
    fn raw(&mut self, path: &Path, from: Option<Span>) -> Result<(FileId, Node)> {
        let path = normalize(path);
        self.touch(std::slice::from_ref(&path));
        if let Some(hit) = self.nodes.get(&path) {
            return Ok(hit.clone());
        }
        let text = self.fetch(&path, from)?;
        let id = self.sources.add(path.clone(), text);
        let node = yaml::parse(&self.sources, id).map_err(|d| Error::spec(vec![d]))?;
        if !matches!(node.value, NodeValue::Map(_)) && !node.is_null() {
            return Err(Error::spec(vec![
                self.diag(
                    node.span,
                    format!("a spec file is a map of keys, found {}", node.shape()),
                )
                .with_hint("start with `name: ...`"),
            ]));
        }
        self.nodes.insert(path, (id, node.clone()));
        Ok((id, node))
    }

    /// Parses a YAML file and resolves its `extends:` chain into one tree.
    pub fn node(&mut self, path: &Path, from: Option<Span>) -> Result<(FileId, Node)> {
        let mut chain = vec![];
        let (id, node) = self.node_chain(path, from, &mut chain)?;
        let hint = "`!remove` takes a key out of the file named by `extends:`; check the key's name and nesting";
        self.check_removals(&node, "no file this one extends has", Some(hint))?;
        Ok((id, node))
    }

    /// Refuses a `!remove` left after merging: its key was not in the base
    /// (`base_has`: how to say so).
    fn check_removals(&self, node: &Node, base_has: &str, hint: Option<&str>) -> Result<()> {
        let Some((key, span)) = unmatched_removal(node) else {
            return Ok(());
        };
        let d = match key.as_str() {
            "-" => self
                .diag(
                    span,
                    "`!remove` in a list removes nothing: lists are replaced whole",
                )
                .with_hint("write the list as it should be; `!remove` takes a key out of a map"),
            _ => {
                let d = self.diag(
                    span,
                    format!("`{key}: !remove` removes nothing: {base_has} `{key}` here"),
                );
                match hint {
                    Some(h) => d.with_hint(h),
                    None => d,
                }
            }
        };
        Err(Error::spec(vec![d]))
    }

    fn node_chain(
        &mut self,
        path: &Path,
        from: Option<Span>,
        chain: &mut Vec<PathBuf>,
    ) -> Result<(FileId, Node)> {
        let path = normalize(path);
        if let Some(pos) = chain.iter().position(|p| *p == path) {
            let cycle = chain[pos..]
                .iter()
                .chain(std::iter::once(&path))
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(" -> ");
            let span = from.unwrap_or(Span::new(FileId(0), 0, 0));
            return Err(Error::spec(vec![
                self.diag(span, format!("`extends:` makes a cycle: {cycle}"))
                    .with_hint("a file cannot extend itself, directly or through others"),
            ]));
        }
        chain.push(path.clone());
        let (id, node) = self.raw(&path, from)?;
        let result = match node.get("extends") {
            Some(ext) => {
                let Some(rel) = ext.as_str() else {
                    return Err(Error::spec(vec![self.diag(
                        ext.span,
                        format!("`extends:` takes a file path, found {}", ext.shape()),
                    )]));
                };
                let parent_path = self.resolve(ext.span, rel);
                let span = ext.span;
                let (_, parent) = self.node_chain(&parent_path, Some(span), chain)?;
                (id, merge(parent, remove_key(node, "extends")))
            }
            None => (id, node),
        };
        chain.pop();
        Ok(result)
    }

    /// Resolves a path written in a file relative to that file's directory.
    pub fn resolve(&self, span: Span, rel: &str) -> PathBuf {
        let base = self
            .sources
            .file(span.file)
            .path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default();
        normalize(&base.join(rel))
    }

    /// Resolves a spanned path.
    pub fn resolve_spanned(&self, s: &Spanned<String>) -> PathBuf {
        self.resolve(s.span, &s.value)
    }

    /// Determines the kind of a spec from its `kind:` key or its directory.
    pub fn kind_of(&self, id: FileId, node: &Node) -> Result<SpecKind> {
        if let Some(k) = node.get("kind") {
            return de::from_node::<SpecKind>(k)
                .map_err(|e| Error::spec(vec![self.de_diag(e, k.span)]));
        }
        let path = &self.sources.file(id).path;
        for comp in path.components().rev().skip(1) {
            if let Component::Normal(dir) = comp {
                for kind in SpecKind::ALL {
                    if dir.to_str() == Some(kind.dir()) {
                        return Ok(kind);
                    }
                }
            }
        }
        let kinds: Vec<&str> = SpecKind::ALL.iter().map(|k| k.name()).collect();
        Err(Error::spec(vec![
            self.diag(node.span, "cannot tell what kind of spec this is")
                .with_hint(format!("add `kind: ...` ({}) or put the file under specs/envs, formats, tasks, planners or suites", kinds.join(", "))),
        ]))
    }

    /// Turns a deserialization error into a diagnostic.
    pub fn de_diag(&self, e: de::DeError, fallback: Span) -> Diagnostic {
        let d = self.diag(e.span.unwrap_or(fallback), e.message);
        match e.hint {
            Some(h) => d.with_hint(h),
            None => d,
        }
    }

    /// Loads a typed spec, checking that the file is of the expected kind.
    pub fn load<T: for<'de> serde::Deserialize<'de>>(
        &mut self,
        path: &Path,
        from: Option<Span>,
        want: SpecKind,
    ) -> Result<Loaded<T>> {
        let (file, node) = self.node(path, from)?;
        let kind = self.kind_of(file, &node)?;
        if kind != want {
            let span = from.unwrap_or(node.span);
            return Err(Error::spec(vec![self.diag(
                span,
                format!(
                    "`{}` is a {} spec, expected a {} spec",
                    normalize(path).display(),
                    kind.name(),
                    want.name()
                ),
            )]));
        }
        let spec =
            de::from_node::<T>(&node).map_err(|e| Error::spec(vec![self.de_diag(e, node.span)]))?;
        Ok(Loaded { spec, file, node })
    }

    /// Loads an env spec with a task's `overrides:` merged over its policy and perception.
    pub fn load_env_with(
        &mut self,
        path: &Path,
        from: Option<Span>,
        overrides: Option<&Node>,
    ) -> Result<Loaded<EnvSpec>> {
        let (file, node) = self.node(path, from)?;
        let kind = self.kind_of(file, &node)?;
        if kind != SpecKind::Env {
            return Err(Error::spec(vec![self.diag(
                from.unwrap_or(node.span),
                format!(
                    "`{}` is a {} spec, expected an env spec",
                    normalize(path).display(),
                    kind.name()
                ),
            )]));
        }
        let node = match overrides {
            Some(o) => merge(node, o.clone()),
            None => node,
        };
        self.check_removals(&node, "the env has no", None)?;
        let spec = de::from_node::<EnvSpec>(&node)
            .map_err(|e| Error::spec(vec![self.de_diag(e, node.span)]))?;
        Ok(Loaded { spec, file, node })
    }

    /// A diagnostic for a name that is not one of `valid`.
    pub fn unknown_name(&self, span: Span, what: &str, name: &str, valid: &[&str]) -> Diagnostic {
        self.diag(span, format!("unknown {what} `{name}`"))
            .with_hint(names_hint(name, &format!("{what}s"), valid))
    }
}

fn remove_key(node: Node, key: &str) -> Node {
    match node.value {
        NodeValue::Map(entries) => Node {
            value: NodeValue::Map(
                entries
                    .into_iter()
                    .filter(|(k, _)| k.as_str() != Some(key))
                    .collect(),
            ),
            span: node.span,
        },
        _ => node,
    }
}

/// Deep-merges `child` over `base`: maps merge key by key, anything else is replaced.
pub fn merge(base: Node, child: Node) -> Node {
    match (base.value, child.value) {
        (NodeValue::Map(mut b), NodeValue::Map(c)) => {
            let mut removed: HashSet<usize> = HashSet::new();
            let mut at: HashMap<String, usize> = b
                .iter()
                .enumerate()
                .filter_map(|(i, (k, _))| k.as_str().map(|s| (s.to_string(), i)))
                .collect();
            for (k, v) in c {
                match k.as_str().and_then(|s| at.get(s)).copied() {
                    Some(i) if matches!(v.value, NodeValue::Remove) => {
                        // Dropped below, so that `at`'s indices stay valid.
                        removed.insert(i);
                    }
                    Some(i) => {
                        let old = std::mem::replace(&mut b[i].1, placeholder(v.span));
                        b[i] = (k, merge(old, v));
                    }
                    None => {
                        if let Some(s) = k.as_str() {
                            at.insert(s.to_string(), b.len());
                        }
                        b.push((k, v));
                    }
                }
            }
            if !removed.is_empty() {
                b = b
                    .into_iter()
                    .enumerate()
                    .filter(|(i, _)| !removed.contains(i))
                    .map(|(_, e)| e)
                    .collect();
            }
            Node {
                value: NodeValue::Map(b),
                span: child.span,
            }
        }
        (_, value) => Node {
            value,
            span: child.span,
        },
    }
}

/// The first `KEY: !remove` left after merging (its key had nothing to remove).
fn unmatched_removal(node: &Node) -> Option<(String, Span)> {
    match &node.value {
        NodeValue::Map(entries) => entries.iter().find_map(|(k, v)| match v.value {
            NodeValue::Remove => Some((k.as_str().unwrap_or("?").to_string(), v.span)),
            _ => unmatched_removal(v),
        }),
        NodeValue::Seq(items) => items.iter().find_map(|v| match v.value {
            NodeValue::Remove => Some(("-".to_string(), v.span)),
            _ => unmatched_removal(v),
        }),
        _ => None,
    }
}

fn placeholder(span: Span) -> Node {
    Node {
        value: NodeValue::Scalar(String::new()),
        span,
    }
}

/// The JSON Schema of one kind of spec file, or of any spec file.
pub fn schema(kind: Option<SpecKind>) -> serde_json::Value {
    use schemars::SchemaGenerator;
    use serde_json::{Value, json};
    let mut g = SchemaGenerator::default();
    let kinds = match kind {
        Some(k) => vec![k],
        None => SpecKind::ALL.to_vec(),
    };
    let refs: Vec<Value> = kinds
        .iter()
        .map(|k| {
            let r = match k {
                SpecKind::Env => g.subschema_for::<EnvSpec>(),
                SpecKind::Format => g.subschema_for::<FormatSpec>(),
                SpecKind::Task => g.subschema_for::<TaskSpec>(),
                SpecKind::Planner => g.subschema_for::<PlannerSpec>(),
                SpecKind::Suite => g.subschema_for::<SuiteSpec>(),
            };
            serde_json::to_value(r).unwrap_or_default()
        })
        .collect();
    let mut defs: serde_json::Map<String, Value> = g.take_definitions(true).into_iter().collect();
    let roots: Vec<String> = refs
        .iter()
        .filter_map(|r| r["$ref"].as_str())
        .filter_map(|r| r.rsplit('/').next())
        .map(str::to_string)
        .collect();
    let partial: Vec<(String, Value)> = defs
        .iter()
        .map(|(k, v)| {
            let mut p = partial_schema(v);
            // Every kind of file may extend another (the loader reads it).
            if roots.contains(k)
                && let Some(props) = p["properties"].as_object_mut()
            {
                props.entry("extends").or_insert(json!({
                    "description": "Another file of this kind that this one varies.",
                    "type": "string",
                }));
            }
            (format!("{k}{PARTIAL}"), p)
        })
        .collect();
    defs.extend(partial);
    // A file with `extends:` is a partial file: every key is optional, at
    // every depth, and any value may be `!remove` (null to a YAML reader).
    let branches: Vec<Value> = refs
        .iter()
        .map(|r| {
            json!({
                "if": { "type": "object", "required": ["extends"] },
                "then": partial_schema(r),
                "else": r,
            })
        })
        .collect();
    let mut root = json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": match kind {
            Some(k) => format!("monologue {} spec file", k.name()),
            None => "monologue spec file (env, format, task, planner or suite)".into(),
        },
    });
    match <[Value; 1]>::try_from(branches) {
        Ok([one]) => {
            if let (Some(r), Some(b)) = (root.as_object_mut(), one.as_object()) {
                r.extend(b.clone());
            }
        }
        Err(many) => root["anyOf"] = Value::Array(many),
    }
    root["$defs"] = Value::Object(defs);
    root
}

/// The name suffix of a definition's partial form.
const PARTIAL: &str = ".partial";

/// A schema with nothing required at any depth, every property and map
/// value also allowed to be null (`!remove`), references to the partial
/// forms of definitions.
fn partial_schema(v: &serde_json::Value) -> serde_json::Value {
    use serde_json::{Value, json};
    let or_null = |s: Value| json!({ "anyOf": [s, { "type": "null" }] });
    match v {
        Value::Object(m) => {
            let mut out = serde_json::Map::new();
            for (k, x) in m {
                match k.as_str() {
                    "required" => {}
                    "$ref" => {
                        let r = x.as_str().unwrap_or_default();
                        out.insert(k.clone(), Value::String(format!("{r}{PARTIAL}")));
                    }
                    "properties" => {
                        let props = x
                            .as_object()
                            .map(|p| {
                                p.iter()
                                    .map(|(name, s)| (name.clone(), or_null(partial_schema(s))))
                                    .collect()
                            })
                            .unwrap_or_default();
                        out.insert(k.clone(), Value::Object(props));
                    }
                    "additionalProperties" if x.is_object() => {
                        out.insert(k.clone(), or_null(partial_schema(x)));
                    }
                    _ => {
                        out.insert(k.clone(), partial_schema(x));
                    }
                }
            }
            Value::Object(out)
        }
        Value::Array(items) => Value::Array(items.iter().map(partial_schema).collect()),
        other => other.clone(),
    }
}

/// A JSON value as a YAML node: strings quoted, so they stay strings.
pub fn json_node(v: &serde_json::Value, span: Span) -> Node {
    use serde_json::Value;
    let scalar = |s: String, style| Node {
        value: NodeValue::Scalar(s),
        span: Span { style, ..span },
    };
    match v {
        Value::Null => scalar("null".into(), crate::source::ScalarStyle::Plain),
        Value::Bool(b) => scalar(b.to_string(), crate::source::ScalarStyle::Plain),
        Value::Number(n) => scalar(n.to_string(), crate::source::ScalarStyle::Plain),
        Value::String(s) => scalar(s.clone(), crate::source::ScalarStyle::DoubleQuoted),
        Value::Array(items) => Node {
            value: NodeValue::Seq(items.iter().map(|x| json_node(x, span)).collect()),
            span,
        },
        Value::Object(m) => Node {
            value: NodeValue::Map(
                m.iter()
                    .map(|(k, x)| {
                        (
                            scalar(k.clone(), crate::source::ScalarStyle::Plain),
                            json_node(x, span),
                        )
                    })
                    .collect(),
            ),
            span,
        },
    }
}

/// Merges a suite variant's changes into a task's YAML: `feedback:` replaced,
/// `overrides:` and `env_params:` merged over the task's, and with
/// `disturbances: false` the env's disturbances cleared (whatever the
/// overrides say).
pub fn apply_variant(node: Node, v: &VariantSpec) -> Node {
    let span = node.span;
    let scalar = |s: &str, span| Node {
        value: NodeValue::Scalar(s.to_string()),
        span,
    };
    let mut entries: Vec<(Node, Node)> = vec![];
    // As written in the suite (positions and all), or as a recording kept them.
    for key in ["overrides", "env_params"] {
        if let Some(n) = v.node.as_ref().and_then(|n| n.get(key)) {
            entries.push((scalar(key, n.span), n.clone()));
        }
    }
    if let Some(fb) = &v.feedback {
        let items = fb.iter().map(|c| scalar(&c.value, c.span)).collect();
        entries.push((
            scalar("feedback", span),
            Node {
                value: NodeValue::Seq(items),
                span,
            },
        ));
    }
    if v.disturbances == Some(false) {
        let empty = Node {
            value: NodeValue::Seq(vec![]),
            span,
        };
        let policy = Node {
            value: NodeValue::Map(vec![(scalar("disturbances", span), empty)]),
            span,
        };
        let overrides = Node {
            value: NodeValue::Map(vec![(scalar("policy", span), policy)]),
            span,
        };
        entries.push((scalar("overrides", span), overrides));
    }
    if entries.is_empty() {
        return node;
    }
    merge(
        node,
        Node {
            value: NodeValue::Map(entries),
            span,
        },
    )
}
