//! Spec + ASTs -> compiled formats, envs and tasks. Every static check
//! lives here; anything that compiles can run without a spec error.

mod action;
mod flow;
mod format;
mod names;
mod predicates;
mod ranges;
mod scope;
mod symbolic;
mod task;
mod types;

pub use format::CompiledFormat;
pub use task::{CompiledTask, PlanNode};

use crate::env::Vocab;
use crate::error::{Diagnostic, Error, Result, names_hint};
use crate::lang::{LangError, char_offset};
use crate::source::Span;
use crate::spec::types::{
    ArgType, EnvSpec, PlannerSpec, PlannerType, SpecKind, SuiteSpec, VariantSpec,
};
use crate::spec::yaml::{Node, NodeValue};
use crate::spec::{Loaded, Loader, Spanned, json_node, normalize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A loaded env with its vocabulary.
#[derive(Clone, Debug)]
pub struct CompiledEnv {
    /// The spec (with any task overrides merged).
    pub spec: Arc<EnvSpec>,
    /// Its vocabulary.
    pub vocab: Arc<Vocab>,
    /// Where it came from.
    pub path: PathBuf,
}

/// A loaded suite with its tasks resolved to paths.
#[derive(Clone, Debug)]
pub struct CompiledSuite {
    pub spec: SuiteSpec,
    /// Where it came from.
    pub path: PathBuf,
    /// (family, task path) in order.
    pub tasks: Vec<(String, PathBuf)>,
    /// The planner file, if named.
    pub planner: Option<PathBuf>,
}

/// Compiles spec files; caches formats, keeps all sources for diagnostics.
#[derive(Debug, Default)]
pub struct Compiler {
    /// The loader and its sources.
    pub loader: Loader,
    /// Formats compiled so far, with the files each was read from.
    formats: HashMap<PathBuf, (Arc<CompiledFormat>, Vec<PathBuf>)>,
    /// Warnings of everything compiled so far (each once).
    warnings: Vec<Diagnostic>,
}

impl Compiler {
    /// A fresh compiler.
    pub fn new() -> Compiler {
        Compiler::default()
    }

    /// A compiler that reads the files of a recording (see [`Loader::with_recorded`]).
    pub fn with_recorded(inputs: crate::spec::inputs::Recorded) -> Compiler {
        Compiler {
            loader: Loader::with_recorded(inputs),
            ..Compiler::default()
        }
    }

    /// Warnings of what compiled so far.
    pub fn warnings(&self) -> &[Diagnostic] {
        &self.warnings
    }

    pub(crate) fn warn(&mut self, d: Diagnostic) {
        let d = d.warning();
        if !self.warnings.contains(&d) {
            self.warnings.push(d);
        }
    }

    /// A diagnostic at a span.
    pub(crate) fn diag(&self, span: Span, msg: impl Into<String>) -> Diagnostic {
        Diagnostic::at(&self.loader.sources, span, msg)
    }

    /// A diagnostic for an error inside an embedded string.
    pub(crate) fn lang_diag(&self, scalar: Span, value: &str, e: LangError) -> Diagnostic {
        let range = (char_offset(value, e.span.0), char_offset(value, e.span.1));
        let span = self.loader.sources.span_in_scalar(scalar, value, range);
        let d = self.diag(span, e.message);
        match e.hint {
            Some(h) => d.with_hint(h),
            None => d,
        }
    }

    /// Same, for a spanned string.
    pub(crate) fn lang_diag_s(&self, s: &Spanned<String>, e: LangError) -> Diagnostic {
        self.lang_diag(s.span, &s.value, e)
    }

    /// Every name a planner writes and feedback lists (objects, locations,
    /// drawers, colors, kinds, categories) reads back as itself: one line
    /// of plain text (no control characters, no space at either end) and
    /// unlike every other name but for case (names compare without case).
    fn check_vocabulary_names(
        &self,
        spec: &EnvSpec,
        node: &Node,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) {
        let voc = &spec.vocabulary;
        // Each declared name with the YAML path of its key.
        let mut declared: Vec<(&str, &str, [&str; 2])> = vec![];
        for k in voc.colors.keys() {
            declared.push((k, "color", ["vocabulary", "colors"]));
        }
        for k in voc.kinds.keys() {
            declared.push((k, "object kind", ["vocabulary", "kinds"]));
        }
        for k in voc.objects.keys() {
            declared.push((k, "object", ["vocabulary", "objects"]));
        }
        for k in voc.locations.keys() {
            declared.push((k, "location", ["vocabulary", "locations"]));
        }
        let key_span = |path: [&str; 2], name: &str| {
            node_at(node, &path)
                .and_then(|n| match &n.value {
                    crate::spec::yaml::NodeValue::Map(entries) => entries
                        .iter()
                        .find(|(k, _)| k.as_str() == Some(name))
                        .map(|(k, _)| k.span),
                    _ => None,
                })
                .unwrap_or(node.span)
        };
        for (name, what, path) in &declared {
            if let Some(why) = unreadable(name) {
                diags.push(
                    self.diag(key_span(*path, name), format!("the {what} name {name:?} {why}"))
                        .with_hint("a name is written by the planner and shown in feedback on one line: letters, digits, spaces inside, punctuation"),
                );
            }
        }
        // Names the planner writes, compared as the runtime does (no case).
        let mut seen: HashMap<String, &str> = HashMap::new();
        let written = vocab
            .objects
            .keys()
            .map(String::as_str)
            .chain(vocab.locations.keys().map(String::as_str))
            .chain(vocab.drawers.iter().map(String::as_str));
        for name in written {
            if let Some(first) = seen.insert(name.to_lowercase(), name)
                && first != name
            {
                let (span, what) = declared
                    .iter()
                    .find(|(n, _, _)| *n == name)
                    .map(|(n, w, p)| (key_span(*p, n), *w))
                    .unwrap_or((node.span, "name"));
                diags.push(
                    self.diag(
                        span,
                        format!("the names `{name}` ({what}) and `{first}` differ only in case: names compare without case, so the planner could not tell them apart"),
                    )
                    .with_hint("rename one of them"),
                );
            }
        }
    }

    /// A name that becomes a folder of transcripts (`VARIANT/TASK/...`)
    /// must be one path segment: `name` at `at` (or the key `name` of the
    /// map there) is checked.
    pub(crate) fn check_segment_name(
        &self,
        node: &Node,
        at: &[&str],
        what: &str,
        name: &str,
        diags: &mut Vec<Diagnostic>,
    ) {
        let Err(why) = crate::output::check_segment(name) else {
            return;
        };
        let span = node_at(node, at)
            .map(|n| match &n.value {
                crate::spec::yaml::NodeValue::Map(entries) => entries
                    .iter()
                    .find(|(k, _)| k.as_str() == Some(name))
                    .map_or(n.span, |(k, _)| k.span),
                _ => n.span,
            })
            .unwrap_or(node.span);
        diags.push(
            self.diag(
                span,
                format!("the {what} name {name:?} cannot name a folder of transcripts: {why}"),
            )
            .with_hint(format!(
                "transcripts go to OUT/VARIANT/TASK/seed-N.jsonl: give the {what} a name of letters, digits, `_`, `-`, `+` or spaces"
            )),
        );
    }

    /// Loads an env, with a task's `overrides:` node merged in.
    pub fn compile_env(
        &mut self,
        path: &Path,
        from: Option<Span>,
        overrides: Option<&Node>,
    ) -> Result<CompiledEnv> {
        let loaded: Loaded<EnvSpec> = self.loader.load_env_with(path, from, overrides)?;
        let mut diags = vec![];
        self.check_ranges(&loaded.node, ranges::ENV, &mut diags);
        let mut spec = loaded.spec;
        // Relative paths of the command are the business of the file that
        // wrote it (an env extending another keeps its base's command).
        let command_file = node_at(&loaded.node, &["process", "command"])
            .map(|n| normalize(&self.loader.sources.file(n.span.file).path))
            .unwrap_or_else(|| normalize(path));
        spec.source_dir = command_file.parent().map(Path::to_path_buf);
        self.check_process(&spec, &loaded.node, &mut diags);
        let mut vocab = Vocab::new(&spec);
        self.check_vocabulary_names(&spec, &loaded.node, &vocab, &mut diags);
        vocab.predicates = self.predicates(&spec, &loaded.node, &vocab, &mut diags);
        vocab.symbolic = self
            .symbolic_model(&spec, &loaded.node, &vocab, &mut diags)
            .map(Arc::new);
        for (kname, kind) in &spec.vocabulary.kinds {
            if kind.colored && spec.vocabulary.colors.is_empty() {
                let span = node_at(&loaded.node, &["vocabulary", "kinds", kname])
                    .map(|n| n.span)
                    .unwrap_or(loaded.node.span);
                diags.push(
                    self.diag(
                        span,
                        format!("kind `{kname}` is colored but the env has no colors"),
                    )
                    .with_hint("add `colors:` to the vocabulary or set `colored: false`"),
                );
            }
        }
        for (name, o) in &spec.vocabulary.objects {
            if let Some(k) = &o.kind
                && !spec.vocabulary.kinds.contains_key(k)
            {
                let span = node_at(&loaded.node, &["vocabulary", "objects", name, "kind"])
                    .map(|n| n.span)
                    .unwrap_or(loaded.node.span);
                let valid: Vec<&str> = spec.vocabulary.kinds.keys().map(String::as_str).collect();
                diags.push(self.loader.unknown_name(span, "object kind", k, &valid));
            }
            if let Some(c) = &o.color
                && !spec.vocabulary.colors.contains_key(c)
                && !spec.vocabulary.colors.is_empty()
            {
                let span = node_at(&loaded.node, &["vocabulary", "objects", name, "color"])
                    .map(|n| n.span)
                    .unwrap_or(loaded.node.span);
                let valid: Vec<&str> = spec.vocabulary.colors.keys().map(String::as_str).collect();
                diags.push(self.loader.unknown_name(span, "color", c, &valid));
            }
        }
        self.check_skills_implemented(&spec, &loaded.node, &mut diags);
        let skill_names: Vec<&str> = spec.skills.keys().map(String::as_str).collect();
        for (field, rates) in [("failure_rate", &spec.policy.failure_rate)] {
            for (skill, rate) in rates {
                let span = node_at(&loaded.node, &["policy", field, skill])
                    .map(|n| n.span)
                    .unwrap_or(loaded.node.span);
                if skill != "all" && !spec.skills.contains_key(skill) {
                    let mut valid = skill_names.clone();
                    valid.push("all");
                    diags.push(self.loader.unknown_name(span, "skill", skill, &valid));
                }
                if !(0.0..=1.0).contains(rate) {
                    diags.push(
                        self.diag(span, format!("a rate is a probability, found {rate}"))
                            .with_hint("use a number from 0 to 1"),
                    );
                }
            }
        }
        for (i, d) in spec.policy.disturbances.iter().enumerate() {
            let base =
                node_at(&loaded.node, &["policy", "disturbances"]).and_then(|n| match &n.value {
                    crate::spec::yaml::NodeValue::Seq(items) => items.get(i).map(|x| x.span),
                    _ => None,
                });
            let span = base.unwrap_or(loaded.node.span);
            if !(0.0..=1.0).contains(&d.rate) {
                diags.push(
                    self.diag(span, format!("a rate is a probability, found {}", d.rate))
                        .with_hint("use a number from 0 to 1"),
                );
            }
            for s in &d.after {
                if !spec.skills.contains_key(s) {
                    diags.push(self.loader.unknown_name(span, "skill", s, &skill_names));
                }
            }
        }
        if let Some(s) = &spec.perception.success {
            for (name, p) in [
                ("false_positive", s.false_positive),
                ("false_negative", s.false_negative),
            ] {
                if !(0.0..=1.0).contains(&p) {
                    let span = node_at(&loaded.node, &["perception", "success", name])
                        .map(|n| n.span)
                        .unwrap_or(loaded.node.span);
                    diags.push(self.diag(span, format!("`{name}` is a probability, found {p}")));
                }
            }
        }
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        Ok(CompiledEnv {
            spec: Arc::new(spec),
            vocab: Arc::new(vocab),
            path: normalize(path),
        })
    }

    /// Every `./` or `../` argument of a process command names a file that
    /// exists, relative to the file that wrote the command.
    fn check_command_paths(&self, spec: &EnvSpec, node: &Node, diags: &mut Vec<Diagnostic>) {
        let (Some(p), Some(base)) = (&spec.process, &spec.source_dir) else {
            return;
        };
        let args = node_at(node, &["process", "command"]);
        for (i, arg) in p.command.iter().enumerate() {
            let relative = arg.starts_with("./") || arg.starts_with("../");
            if !relative || arg.contains("${") || base.join(arg).exists() {
                continue;
            }
            let span = args
                .and_then(|n| match &n.value {
                    crate::spec::yaml::NodeValue::Seq(items) => items.get(i).map(|x| x.span),
                    _ => None,
                })
                .unwrap_or(node.span);
            diags.push(
                self.diag(
                    span,
                    format!(
                        "the command's `{arg}` does not exist: {} has no such file",
                        base.display()
                    ),
                )
                .with_hint(
                    "a relative path in `process.command` is relative to the file that wrote it",
                ),
            );
        }
    }

    /// A process env names a program and declares its channels; other
    /// backends have neither.
    fn check_process(&self, spec: &EnvSpec, node: &Node, diags: &mut Vec<Diagnostic>) {
        let at = |k: &str| node_at(node, &[k]).map(|n| n.span).unwrap_or(node.span);
        match (spec.backend, &spec.process) {
            (crate::spec::types::Backend::Process, None) => diags.push(
                self.diag(
                    node.span,
                    "a `process` env needs `process: {command: [...]}`",
                )
                .with_hint("see docs/process-env.md"),
            ),
            (crate::spec::types::Backend::Process, Some(p)) => {
                if p.command.is_empty() {
                    diags.push(self.diag(at("process"), "the process env's command is empty"));
                }
                self.check_command_paths(spec, node, diags);
                if !(0.01..=86_400.0).contains(&p.timeout_s) {
                    diags.push(
                        self.diag(
                            at("process"),
                            format!("`timeout_s` is {}, out of range", p.timeout_s),
                        )
                        .with_hint("use a number from 0.01 to 86400 (seconds)"),
                    );
                }
                if spec.channels.is_empty() {
                    diags.push(
                        self.diag(node.span, "a `process` env declares its feedback channels")
                            .with_hint("add `channels: {observation: [text]}` (channel -> fields)"),
                    );
                }
            }
            (_, Some(_)) => diags.push(self.diag(
                at("process"),
                format!(
                    "`process:` is for `backend: process`, not {}",
                    spec.backend.name()
                ),
            )),
            (_, None) if !spec.channels.is_empty() => diags.push(
                self.diag(
                    at("channels"),
                    format!("the {} backend's channels are fixed", spec.backend.name()),
                )
                .with_hint("`channels:` is for `backend: process`"),
            ),
            _ => {}
        }
    }

    /// Every skill the env declares is one its backend implements, with the
    /// arguments the backend reads.
    fn check_skills_implemented(&self, spec: &EnvSpec, node: &Node, diags: &mut Vec<Diagnostic>) {
        if matches!(
            spec.backend,
            crate::spec::types::Backend::Process | crate::spec::types::Backend::Symbolic
        ) {
            return;
        }
        let implemented = crate::env::implemented_skills(spec.backend);
        let names: Vec<&str> = implemented.iter().map(|(n, _)| *n).collect();
        for (skill, args) in &spec.skills {
            let span = key_at(node, &["skills", skill])
                .map(|n| n.span)
                .unwrap_or(node.span);
            let Some((_, wants)) = implemented.iter().find(|(n, _)| n == skill) else {
                diags.push(
                    self.diag(
                        span,
                        format!("the {} backend has no skill `{skill}`", spec.backend.name()),
                    )
                    .with_hint(names_hint(skill, "skills", &names)),
                );
                continue;
            };
            let given: Vec<(&str, ArgType)> =
                args.iter().map(|(k, v)| (k.as_str(), v.ty)).collect();
            // A kind on another backend is refused once, with the symbolic sections.
            if given != *wants {
                let show = |a: &[(&str, ArgType)]| {
                    let parts: Vec<String> = a
                        .iter()
                        .map(|(k, t)| format!("{k}: {}", t.name()))
                        .collect();
                    format!("{{{}}}", parts.join(", "))
                };
                diags.push(
                    self.diag(
                        span,
                        format!(
                            "skill `{skill}` of the {} backend takes {}, not {}",
                            spec.backend.name(),
                            show(wants),
                            show(&given)
                        ),
                    )
                    .with_hint(format!("declare it as `{skill}: {}`", show(wants))),
                );
            }
        }
    }

    /// Loads a planner spec.
    pub fn load_planner(&mut self, path: &Path, from: Option<Span>) -> Result<PlannerSpec> {
        let loaded = self
            .loader
            .load::<PlannerSpec>(path, from, SpecKind::Planner)?;
        let mut diags = vec![];
        self.check_ranges(&loaded.node, ranges::PLANNER, &mut diags);
        if let (Some(file), Some(at)) = (&loaded.spec.file, node_at(&loaded.node, &["file"])) {
            let script = self.loader.resolve(at.span, file);
            if let Err(e) = crate::source::read_text(&script, crate::source::MAX_TRANSCRIPT_BYTES) {
                diags.push(
                    self.diag(
                        at.span,
                        format!("cannot read the script `{}`: {e}", script.display()),
                    )
                    .with_hint("`file:` is relative to the planner file"),
                );
            }
        }
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        Ok(loaded.spec)
    }

    /// The planner a suite variant runs: its `planner:` fields merged over
    /// `base` (the run's planner), each a field that changes a planner of
    /// that type, of its type and in range; `None` when it sets none.
    pub fn variant_planner(
        &self,
        base: &PlannerSpec,
        v: &VariantSpec,
    ) -> Result<Option<PlannerSpec>> {
        let Some(fields) = &v.planner else {
            return Ok(None);
        };
        let written = v.node.as_ref().and_then(|n| n.get("planner"));
        let span = written.map_or(Span::new(crate::source::FileId(0), 0, 0), |n| n.span);
        let child = match written {
            Some(n) => n.clone(),
            None => json_node(&serde_json::Value::Object(fields.clone()), span),
        };
        let allowed = variant_planner_fields(base.planner);
        let type_name = serde_json::to_value(base.planner)
            .ok()
            .and_then(|t| t.as_str().map(str::to_string))
            .unwrap_or_default();
        let mut diags = vec![];
        if let NodeValue::Map(entries) = &child.value {
            for (k, _) in entries {
                let name = k.as_str().unwrap_or_default();
                if allowed.contains(&name) {
                    continue;
                }
                let can = if allowed.is_empty() {
                    format!("a variant can set no field of a `{type_name}` planner")
                } else {
                    format!(
                        "fields a variant can set for a `{type_name}` planner: {}",
                        allowed.join(", ")
                    )
                };
                let is_field = planner_fields().iter().any(|f| f == name);
                let msg = if is_field {
                    format!(
                        "a variant cannot set `{name}` of the planner `{}` (a `{type_name}` planner)",
                        base.name
                    )
                } else {
                    format!("unknown planner field `{name}`")
                };
                let hint = match crate::error::did_you_mean(name, allowed.iter().copied()) {
                    Some(d) if !is_field => format!("{d} ({can})"),
                    _ => can,
                };
                diags.push(self.diag(k.span, msg).with_hint(hint));
            }
        }
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        let base_json = serde_json::to_value(base).map_err(|e| Error::run(e.to_string()))?;
        let merged = crate::spec::merge(json_node(&base_json, span), child);
        let spec: PlannerSpec = crate::spec::de::from_node(&merged)
            .map_err(|e| Error::spec(vec![self.loader.de_diag(e, span)]))?;
        self.check_ranges(&merged, ranges::PLANNER, &mut diags);
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        Ok(Some(spec))
    }

    /// The variant `name` of a suite, for rendering a task as it runs under
    /// it (`render --suite S --variant V`).
    pub fn suite_variant(&mut self, suite: &Path, name: &str) -> Result<VariantSpec> {
        let mut loaded: Loaded<SuiteSpec> = self.loader.load(suite, None, SpecKind::Suite)?;
        keep_variant_nodes(&mut loaded, suite);
        if let Some(v) = loaded.spec.variants.get(name) {
            return Ok(v.clone());
        }
        let names: Vec<&str> = loaded.spec.variants.keys().map(String::as_str).collect();
        let valid = if names.is_empty() {
            "it has none".to_string()
        } else {
            format!("its variants: {}", names.join(", "))
        };
        let hint = crate::error::did_you_mean(name, names.iter().copied())
            .map(|d| format!(" ({d})"))
            .unwrap_or_default();
        Err(Error::input(format!(
            "the suite {} has no variant `{name}`{hint}; {valid}",
            normalize(suite).display()
        )))
    }

    /// Loads a suite and checks that its files exist and are tasks and a planner.
    pub fn compile_suite(&mut self, path: &Path) -> Result<CompiledSuite> {
        let mut loaded: Loaded<SuiteSpec> = self.loader.load(path, None, SpecKind::Suite)?;
        keep_variant_nodes(&mut loaded, path);
        let spec = loaded.spec;
        let mut diags = vec![];
        let mut tasks = vec![];
        // Every task under every variant: a variant may switch on a channel
        // whose flow or kinds do not compile.
        for name in spec.variants.keys() {
            self.check_segment_name(&loaded.node, &["variants"], "variant", name, &mut diags);
        }
        let mut variants: Vec<VariantSpec> = spec.variants.values().cloned().collect();
        if variants.is_empty() {
            variants.push(VariantSpec::default());
        }
        // Task name -> the suite entry that named it: transcripts go to
        // VARIANT/TASK/seed-N.jsonl, so two tasks of one name would overwrite
        // each other's.
        let mut names: HashMap<String, (Span, PathBuf)> = HashMap::new();
        for (family, files) in &spec.families {
            for f in files {
                let p = self.loader.resolve_spanned(f);
                let mut ok = true;
                for (vi, v) in variants.iter().enumerate() {
                    let compiled = self.compile_task_with(&p, Some(f.span), v);
                    if vi == 0
                        && let Ok(t) = &compiled
                    {
                        match names.get(&t.name) {
                            Some((first, first_path)) => {
                                let (line, _) =
                                    self.loader.sources.file(first.file).line_col(first.start);
                                diags.push(
                                    self.diag(
                                        f.span,
                                        format!(
                                            "a second task named `{}`: its transcripts would overwrite those of `{}` (line {line})",
                                            t.name,
                                            first_path.display()
                                        ),
                                    )
                                    .with_hint("every task of a suite needs its own `name:` (transcripts go to VARIANT/TASK/seed-N.jsonl)"),
                                );
                            }
                            None => {
                                names.insert(t.name.clone(), (f.span, p.clone()));
                            }
                        }
                    }
                    if let Err(e) = compiled {
                        ok = false;
                        for d in e.diagnostics() {
                            if !diags.contains(d) {
                                diags.push(d.clone());
                            }
                        }
                        if e.diagnostics().is_empty() {
                            diags.push(self.diag(f.span, e.to_string()));
                        }
                    }
                }
                if ok {
                    tasks.push((family.clone(), p));
                }
            }
        }
        let (planner, base) = match &spec.planner {
            Some(p) => {
                let path = self.loader.resolve_spanned(p);
                let base = match self.load_planner(&path, Some(p.span)) {
                    Ok(b) => Some(b),
                    Err(e) => {
                        diags.extend(e.diagnostics().iter().cloned());
                        None
                    }
                };
                (Some(path), base)
            }
            None => (None, Some(oracle_spec())),
        };
        // A variant's planner fields against the suite's planner (`eval
        // --planner P` checks them against P).
        if let Some(base) = &base {
            for v in spec.variants.values() {
                if let Err(e) = self.variant_planner(base, v) {
                    diags.extend(e.diagnostics().iter().cloned());
                }
            }
        }
        self.check_ranges(&loaded.node, ranges::SUITE, &mut diags);
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        Ok(CompiledSuite {
            spec,
            path: normalize(path),
            tasks,
            planner,
        })
    }

    /// Loads and compiles any spec file; returns its kind.
    pub fn check_file(&mut self, path: &Path) -> Result<SpecKind> {
        let (file, node) = self.loader.node(path, None)?;
        let kind = self.loader.kind_of(file, &node)?;
        match kind {
            SpecKind::Env => {
                self.compile_env(path, None, None)?;
            }
            SpecKind::Format => {
                self.compile_format(path, None)?;
            }
            SpecKind::Task => {
                self.compile_task(path)?;
            }
            SpecKind::Planner => {
                self.load_planner(path, None)?;
            }
            SpecKind::Suite => {
                self.compile_suite(path)?;
            }
        }
        Ok(kind)
    }
}

/// Why a vocabulary name cannot be written and read back on one line, if so.
fn unreadable(name: &str) -> Option<&'static str> {
    if name.trim().is_empty() {
        return Some("is empty");
    }
    if name.chars().any(char::is_control) {
        return Some("holds a control character (a newline, a tab, a NUL, an escape)");
    }
    if name.trim() != name {
        return Some("begins or ends with a space");
    }
    None
}

/// The YAML spec files under the given paths (directories recursively, sorted).
pub fn spec_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(|e| Error::io(dir.display(), e))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(&p, out)?;
            } else if matches!(p.extension().and_then(|e| e.to_str()), Some("yaml" | "yml")) {
                out.push(p);
            }
        }
        Ok(())
    }
    let mut out = vec![];
    for p in paths {
        if p.is_dir() {
            walk(p, &mut out)?;
        } else if p.exists() {
            out.push(p.clone());
        } else {
            let hint = crate::error::missing_file_hint(p)
                .map(|h| format!("; {h}"))
                .unwrap_or_default();
            return Err(Error::input(format!(
                "{}: no such file or directory{hint}",
                p.display()
            )));
        }
    }
    Ok(out)
}

/// What `check` found.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct CheckReport {
    /// Files that compiled.
    pub ok: usize,
    /// Every error, once (a shared file's error is in each file that uses it below).
    pub errors: Vec<Diagnostic>,
    pub warnings: Vec<Diagnostic>,
    /// Each file checked, with its errors.
    pub files: Vec<FileCheck>,
}

/// One file `check` compiled, and what was wrong with it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FileCheck {
    pub path: String,
    pub errors: Vec<Diagnostic>,
}

/// Checks every spec under `paths`.
pub fn check_paths(paths: &[PathBuf]) -> Result<CheckReport> {
    let files = spec_files(paths)?;
    let mut c = Compiler::new();
    let mut report = CheckReport::default();
    for f in &files {
        let errors = match c.check_file(f) {
            Ok(_) => {
                report.ok += 1;
                vec![]
            }
            Err(e) if e.diagnostics().is_empty() => vec![Diagnostic::plain(
                e.to_string().trim_start_matches("error: ").to_string(),
            )],
            Err(e) => e.diagnostics().to_vec(),
        };
        for d in &errors {
            if !report.errors.contains(d) {
                report.errors.push(d.clone());
            }
        }
        report.files.push(FileCheck {
            path: f.display().to_string(),
            errors,
        });
    }
    report.warnings = c.warnings;
    Ok(report)
}

/// Every field of a planner file, read off its schema (no list to keep
/// beside the struct).
pub fn planner_fields() -> &'static [String] {
    static FIELDS: std::sync::LazyLock<Vec<String>> = std::sync::LazyLock::new(|| {
        let schema = schemars::schema_for!(PlannerSpec);
        schema
            .get("properties")
            .and_then(|p| p.as_object())
            .map(|m| m.keys().cloned().collect())
            .unwrap_or_default()
    });
    &FIELDS
}

/// The fields of a planner file a suite variant may set for a planner
/// type: the ones that change what that planner does in an episode (not
/// its name or type, nor a run's `max_parallel`, nor a path).
pub fn variant_planner_fields(t: PlannerType) -> &'static [&'static str] {
    match t {
        PlannerType::Openai => &[
            "base_url",
            "model",
            "mode",
            "scoring",
            "temperature",
            "max_tokens",
            "api_key_env",
            "timeout_s",
            "attempts",
            "backoff_ms",
            "score_max_tokens",
            "constrain",
            "constrain_field",
            "schema_style",
            "system",
            "messages",
        ],
        PlannerType::Oracle | PlannerType::TextFeedback => &["search"],
        PlannerType::Pddl => &["search", "command", "timeout_s"],
        PlannerType::Scripted => &["completions"],
        PlannerType::Recorded => &[],
    }
}

/// The planner a suite without `planner:` runs: the oracle, as a planner
/// file with only its name and type would give it.
pub fn oracle_spec() -> PlannerSpec {
    PlannerSpec {
        kind: None,
        name: "oracle".into(),
        description: None,
        planner: PlannerType::Oracle,
        base_url: None,
        model: None,
        mode: Default::default(),
        scoring: false,
        temperature: 0.0,
        max_tokens: 64,
        api_key_env: None,
        timeout_s: 60.0,
        attempts: 5,
        backoff_ms: 500,
        constrain: Default::default(),
        constrain_field: None,
        schema_style: Default::default(),
        system: None,
        messages: Default::default(),
        completions: vec![],
        file: None,
        score_max_tokens: 0,
        max_parallel: None,
        search: Default::default(),
        command: vec![],
    }
}

/// Each variant of a suite keeps its node (for merging its `overrides`,
/// `env_params` and `planner` with their positions).
fn keep_variant_nodes(loaded: &mut Loaded<SuiteSpec>, suite: &Path) {
    for (name, v) in loaded.spec.variants.iter_mut() {
        v.node = node_at(&loaded.node, &["variants", name]).cloned();
        v.written_in = Some(normalize(suite));
    }
}

/// The node at a path of map keys.
pub(crate) fn node_at<'a>(node: &'a Node, path: &[&str]) -> Option<&'a Node> {
    let mut cur = node;
    for k in path {
        cur = cur.get(k)?;
    }
    Some(cur)
}

/// The key node of the last element of a path of map keys.
pub(crate) fn key_at<'a>(node: &'a Node, path: &[&str]) -> Option<&'a Node> {
    let (last, init) = path.split_last()?;
    let parent = node_at(node, init)?;
    match &parent.value {
        crate::spec::yaml::NodeValue::Map(entries) => entries
            .iter()
            .find(|(k, _)| k.as_str() == Some(last))
            .map(|(k, _)| k),
        _ => None,
    }
}
