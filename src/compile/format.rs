//! Format specs -> [`Format`]: kinds and patterns parsed and checked, the
//! prompt template checked, and the few-shot prefix parsed with the format
//! itself (a prefix the format cannot read is an error in the prefix file).

use super::{Compiler, key_at, node_at};
use crate::error::{Diagnostic, Error, Result, names_hint};
use crate::lang::LangError;
use crate::lang::pattern::{Pattern, SlotType};
use crate::lang::{expr, flow, pattern};
use crate::prompt::format::{
    DEFAULT_PROMPT, Form, Format, FormatParts, Kind, Layout, Relation, Roles, TextStyle,
};
use crate::prompt::parse::parse_text;
use crate::record::RESERVED_KINDS;
use crate::source::{FileId, Span};
use crate::spec::types::{FormSpec, FormatSpec, KindSpec, SpecKind};
use crate::spec::yaml::Node;
use crate::spec::{Loaded, Spanned, normalize};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Where a pattern string was written, for pointing into it later.
#[derive(Clone, Debug)]
pub struct PatternSource {
    /// The scalar's span.
    pub span: Span,
    /// The pattern text.
    pub text: String,
}

/// A compiled format with what later checks need to point at its source.
#[derive(Clone, Debug)]
pub struct CompiledFormat {
    pub format: Format,
    /// Its file.
    pub path: PathBuf,
    /// Its default flow.
    pub flow: Option<Spanned<String>>,
    /// Per kind, in the format's order: where its parts were written.
    sources: Vec<KindSource>,
    /// Per relation: where its predicate is written.
    pub relation_spans: Vec<Span>,
    /// The few-shot prefix file, if any.
    pub prefix_file: Option<FileId>,
}

impl CompiledFormat {
    /// Where a kind's parts were written.
    pub fn kind_source(&self, kind: usize) -> &KindSource {
        &self.sources[kind]
    }

    /// Where a kind's form was written.
    pub fn form_source(&self, kind: usize, form: usize) -> &FormSource {
        &self.sources[kind].forms[form]
    }
}

/// Where a kind's parts were written, for the diagnostics of later checks.
#[derive(Clone, Debug)]
pub struct KindSource {
    /// The cue's source, if it has one.
    pub cue: Option<PatternSource>,
    /// Per form, in the kind's order.
    pub forms: Vec<FormSource>,
}

/// Where a form's parts were written.
#[derive(Clone, Debug)]
pub struct FormSource {
    /// The pattern's source.
    pub pattern: PatternSource,
    /// The `when` guard's source, if it has one.
    pub when: Option<Spanned<String>>,
}

/// Variables a prompt template may use.
pub const PROMPT_VARS: &[&str] = &[
    "prefix",
    "separator",
    "history",
    "cue",
    "instruction",
    "step",
    "format",
];

fn is_ident(s: &str) -> bool {
    let mut c = s.chars();
    c.next()
        .is_some_and(|f| f.is_ascii_alphabetic() || f == '_')
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}

/// A kind compiled, with where its parts were written.
struct KindOut {
    kind: Kind,
    source: KindSource,
}

/// A pattern that is one free slot (text, a word, a name, a list): it
/// reads any line.
fn matches_anything(p: &crate::lang::pattern::Pattern) -> bool {
    use crate::lang::pattern::{Part, SlotType};
    matches!(
        p.parts.as_slice(),
        [Part::Slot(s)] if matches!(s.ty, SlotType::Str | SlotType::Named(_) | SlotType::List { quote: None, .. })
    )
}

impl Compiler {
    /// Compiles a format file (cached by path).
    pub fn compile_format(
        &mut self,
        path: &Path,
        from: Option<Span>,
    ) -> Result<Arc<CompiledFormat>> {
        let key = normalize(path);
        if let Some((f, files)) = self.formats.get(&key) {
            let (f, files) = (f.clone(), files.clone());
            self.loader.touch(&files);
            return Ok(f);
        }
        self.loader.track();
        let compiled = self.compile_format_untracked(path, from);
        let files: Vec<PathBuf> = self.loader.tracked().into_iter().map(|(p, _)| p).collect();
        let compiled = compiled?;
        self.loader.touch(&files);
        self.formats.insert(key, (compiled.clone(), files));
        Ok(compiled)
    }

    fn compile_format_untracked(
        &mut self,
        path: &Path,
        from: Option<Span>,
    ) -> Result<Arc<CompiledFormat>> {
        let loaded: Loaded<FormatSpec> = self.loader.load(path, from, SpecKind::Format)?;
        let (spec, root) = (&loaded.spec, &loaded.node);
        let mut diags: Vec<Diagnostic> = vec![];
        let kinds: Vec<KindOut> = spec
            .kinds
            .iter()
            .map(|(name, ks)| self.format_kind(name, ks, root, &mut diags))
            .collect();
        let episode_start = self.episode_start(spec, &mut diags);
        let invalid_feedback = spec
            .invalid
            .as_ref()
            .and_then(|i| i.feedback.as_ref())
            .and_then(|s| self.kind_named(spec, s, &mut diags));
        self.check_framing(spec, &mut diags);
        let prompt = self.prompt_template(spec, &mut diags);
        if let Some(f) = &spec.flow
            && let Err(e) = flow::parse(&f.value)
        {
            diags.push(self.lang_diag_s(f, e));
        }
        let relations = self.relations(spec, &mut diags);
        let kind_list: Vec<Kind> = kinds.iter().map(|k| k.kind.clone()).collect();
        let roles = self.roles(spec, &kind_list, &relations, &mut diags);
        let text = self.text_style(spec, &mut diags);
        let prefix_file = self.prefix_file(spec, &mut diags);
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        let prefix = prefix_file
            .map(|id| self.loader.sources.file(id).text.clone())
            .unwrap_or_default();
        let parts = FormatParts {
            name: spec.name.clone(),
            roles,
            text,
            kinds: kind_list,
            prologue: spec.prologue.as_ref().map(|p| p.value.clone()),
            separator: spec.separator.as_ref().map(|s| s.value.clone()),
            episode_start,
            stop: spec.stop.clone(),
            prefix: prefix.clone(),
            prompt,
            invalid_retries: spec.invalid.as_ref().map(|i| i.retries).unwrap_or(0),
            invalid_feedback,
            relations,
        };
        let format = Format::new(parts).map_err(|e| {
            let span = node_at(root, &["kinds"])
                .map(|n| n.span)
                .unwrap_or(root.span);
            Error::spec(vec![self.diag(span, e)])
        })?;
        if let Some(id) = prefix_file {
            self.check_prefix_parses(&format, id)?;
        }
        let mut compiled = CompiledFormat {
            format,
            path: normalize(path),
            flow: spec.flow.clone(),
            sources: vec![],
            relation_spans: spec.relations.iter().map(|r| r.predicate.span).collect(),
            prefix_file,
        };
        for k in kinds {
            compiled.sources.push(k.source);
        }
        Ok(Arc::new(compiled))
    }

    /// One kind: its name, forms, cue and layout, checked.
    fn format_kind(
        &self,
        name: &str,
        ks: &Spanned<KindSpec>,
        root: &Node,
        diags: &mut Vec<Diagnostic>,
    ) -> KindOut {
        let name_span = key_at(root, &["kinds", name])
            .map(|k| k.span)
            .unwrap_or(ks.span);
        self.check_kind_name(name, name_span, diags);
        self.check_kind_patterns(name, ks, name_span, diags);
        let (forms, form_sources) = self.forms(name, ks, diags);
        let cue = ks
            .cue
            .as_ref()
            .and_then(|c| match pattern::parse(&c.value) {
                Ok(p) => Some(p),
                Err(e) => {
                    diags.push(self.lang_diag_s(c, e));
                    None
                }
            });
        self.check_kind_layout(name, ks, name_span, diags);
        KindOut {
            kind: Kind {
                name: name.to_string(),
                cue,
                join: ks.join.clone().unwrap_or_else(|| " ".into()),
                forms,
                single: ks.pattern.is_some(),
                layout: Layout {
                    inline: ks.inline,
                    continues: ks.continues,
                    blank_before: ks.blank_before,
                    blank_after: ks.blank_after,
                },
            },
            source: KindSource {
                cue: ks.cue.as_ref().map(|c| PatternSource {
                    span: c.span,
                    text: c.value.clone(),
                }),
                forms: form_sources,
            },
        }
    }

    fn check_kind_name(&self, name: &str, span: Span, diags: &mut Vec<Diagnostic>) {
        if RESERVED_KINDS.contains(&name) {
            diags.push(
                self.diag(span, format!("`{name}` is a reserved event kind"))
                    .with_hint(format!(
                        "reserved kinds: {}; pick another name",
                        RESERVED_KINDS.join(", ")
                    )),
            );
        } else if !is_ident(name) {
            diags.push(
                self.diag(span, format!("kind name `{name}` is not a plain name"))
                    .with_hint("use letters, digits and `_` (flows refer to kinds by name)"),
            );
        }
    }

    /// A kind has a pattern or forms, not both.
    fn check_kind_patterns(
        &self,
        name: &str,
        ks: &Spanned<KindSpec>,
        name_span: Span,
        diags: &mut Vec<Diagnostic>,
    ) {
        match (&ks.pattern, ks.forms.is_empty()) {
            (Some(_), false) => diags.push(
                self.diag(
                    ks.span,
                    format!("kind `{name}` has both `pattern` and `forms`"),
                )
                .with_hint("use `pattern` for one form, `forms` for several"),
            ),
            (None, true) => diags.push(
                self.diag(name_span, format!("kind `{name}` has no pattern"))
                    .with_hint("add `pattern: ...` or `forms: {name: pattern, ...}`"),
            ),
            _ => {}
        }
    }

    /// Inline kinds have no cue and do not continue; `join` needs a cue.
    fn check_kind_layout(
        &self,
        name: &str,
        ks: &Spanned<KindSpec>,
        name_span: Span,
        diags: &mut Vec<Diagnostic>,
    ) {
        if ks.inline && ks.cue.is_some() {
            diags.push(self.diag(name_span, format!("inline kind `{name}` cannot have a cue")).with_hint("a cue starts a line the planner continues; inline kinds follow another event"));
        }
        if ks.inline && ks.continues {
            diags.push(self.diag(
                name_span,
                format!("kind `{name}` cannot be both `inline` and `continues`"),
            ));
        }
        if ks.join.is_some() && ks.cue.is_none() {
            diags.push(
                self.diag(name_span, format!("kind `{name}` has `join` but no `cue`"))
                    .with_hint("`join` is the text between a cue and the planner's part"),
            );
        }
    }

    /// The forms of a kind (a single `pattern:` is the form `default`),
    /// with their pattern and guard sources.
    #[allow(clippy::type_complexity)]
    fn forms(
        &self,
        name: &str,
        ks: &Spanned<KindSpec>,
        diags: &mut Vec<Diagnostic>,
    ) -> (Vec<Form>, Vec<FormSource>) {
        let mut entries: Vec<(String, FormSpec)> = vec![];
        if let Some(p) = &ks.pattern {
            let single = FormSpec {
                pattern: p.value.clone(),
                pattern_span: Some(p.span),
                when: None,
                skill: None,
            };
            entries.push(("default".into(), single));
        }
        for (fname, f) in &ks.forms {
            let mut f2 = f.value.clone();
            f2.pattern_span = Some(f.pattern_span.unwrap_or(f.span));
            entries.push((fname.clone(), f2));
        }
        let (mut forms, mut sources) = (vec![], vec![]);
        for (fname, form_spec) in entries {
            let FormSpec {
                pattern: text,
                pattern_span,
                when,
                skill,
            } = form_spec;
            let span = pattern_span.unwrap_or(ks.span);
            let pat = match pattern::parse(&text) {
                Ok(p) => p,
                Err(e) => {
                    diags.push(self.lang_diag(span, &text, e));
                    continue;
                }
            };
            if ks.inline && pat.parts.is_empty() {
                diags.push(
                    self.diag(span, format!("inline kind `{name}` has an empty pattern"))
                        .with_hint("an inline event must write some text"),
                );
            }
            let when_expr = when.as_ref().and_then(|w| match expr::parse(&w.value) {
                Ok(e) => Some(e),
                Err(e) => {
                    diags.push(self.lang_diag_s(w, e));
                    None
                }
            });
            forms.push(Form {
                skill: skill.unwrap_or_else(|| fname.clone()),
                name: fname,
                pattern: pat,
                when: when_expr,
            });
            let pattern = PatternSource { span, text };
            sources.push(FormSource { pattern, when });
        }
        let patterns: Vec<PatternSource> = sources.iter().map(|s| s.pattern.clone()).collect();
        self.check_shadowed(name, &forms, &patterns, diags);
        (forms, sources)
    }

    /// No form is hidden by an earlier one: a line is read by the first
    /// form that matches it, so a form after one that matches any text, or
    /// a fixed text an earlier form matches, could never be read.
    fn check_shadowed(
        &self,
        kind: &str,
        forms: &[Form],
        sources: &[PatternSource],
        diags: &mut Vec<Diagnostic>,
    ) {
        let full = |p: &crate::lang::pattern::Pattern| {
            let frag = crate::prompt::pattern::RegexBuilder::new().fragment(p, None);
            regex::Regex::new(&format!("^(?:{frag})$")).ok()
        };
        let regexes: Vec<Option<regex::Regex>> = forms.iter().map(|f| full(&f.pattern)).collect();
        for j in 1..forms.len() {
            let later = &forms[j];
            let text = later
                .pattern
                .is_constant()
                .then(|| crate::prompt::pattern::render(&later.pattern, &Default::default()).ok())
                .flatten();
            let hides = (0..j).find(|&i| {
                let earlier = &forms[i];
                match &text {
                    Some(t) => regexes[i].as_ref().is_some_and(|r| r.is_match(t)),
                    None => matches_anything(&earlier.pattern),
                }
            });
            let Some(i) = hides else { continue };
            let what = match &text {
                Some(t) => format!(
                    "its text {t:?} is read by the earlier form `{}`",
                    forms[i].name
                ),
                None => format!("the earlier form `{}` reads any text", forms[i].name),
            };
            diags.push(
                self.diag(
                    sources[j].span,
                    format!(
                        "form `{}` of `{kind}` can never be read: {what}",
                        later.name
                    ),
                )
                .with_hint(format!(
                    "a line is read by the first form that matches it: put `{}` before `{}`",
                    later.name, forms[i].name
                )),
            );
        }
    }

    /// The index of the kind a format field names.
    fn kind_named(
        &self,
        spec: &FormatSpec,
        s: &Spanned<String>,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<usize> {
        let found = spec.kinds.get_index_of(s.value.as_str());
        if found.is_none() {
            let names: Vec<&str> = spec.kinds.keys().map(String::as_str).collect();
            diags.push(
                self.loader
                    .unknown_name(s.span, "event kind", &s.value, &names),
            );
        }
        found
    }

    /// `episode_start:` names a line kind.
    fn episode_start(&self, spec: &FormatSpec, diags: &mut Vec<Diagnostic>) -> Option<usize> {
        let start = spec.episode_start.as_ref()?;
        let i = self.kind_named(spec, start, diags)?;
        if spec.kinds[i].inline {
            diags.push(
                self.diag(start.span, "an inline kind cannot start an episode")
                    .with_hint("episodes start with a line"),
            );
        }
        Some(i)
    }

    /// The separator is one line; the prologue ends with a line break.
    fn check_framing(&self, spec: &FormatSpec, diags: &mut Vec<Diagnostic>) {
        if let Some(sep) = &spec.separator
            && (sep.value.is_empty() || sep.value.contains('\n'))
        {
            diags.push(
                self.diag(sep.span, "a separator is one non-empty line")
                    .with_hint("e.g. `separator: \"=====\"`"),
            );
        }
        if let Some(p) = &spec.prologue
            && !p.value.ends_with('\n')
        {
            diags.push(
                self.diag(p.span, "a prologue must end with a line break")
                    .with_hint("write it as a `|` block, or end the string with \\n"),
            );
        }
    }

    /// The prompt template, which may use only the prompt variables.
    fn prompt_template(&self, spec: &FormatSpec, diags: &mut Vec<Diagnostic>) -> String {
        let Some(t) = &spec.prompt else {
            return DEFAULT_PROMPT.to_string();
        };
        self.check_template_vars(t, PROMPT_VARS, "variables", diags);
        t.value.clone()
    }

    /// Sub-goal sentence patterns: a predicate and slots `a` and `b`.
    fn relations(&self, spec: &FormatSpec, diags: &mut Vec<Diagnostic>) -> Vec<Relation> {
        let mut relations = vec![];
        for r in &spec.relations {
            // `on`, `in`, `at`, or an env's predicate of two parameters
            // (checked with the env, by the task).
            if !is_ident(&r.predicate.value) {
                diags.push(
                    self.diag(r.predicate.span, "a relation's predicate is a name")
                        .with_hint("`on`, `in`, `at`, or a predicate the env defines"),
                );
            }
            let pattern = self.relation_pattern(&r.pattern, diags);
            let negated = r
                .negated
                .as_ref()
                .and_then(|n| self.relation_pattern(n, diags));
            if let Some(pattern) = pattern {
                relations.push(Relation {
                    predicate: r.predicate.value.clone(),
                    pattern,
                    negated,
                });
            }
        }
        relations
    }

    /// A relation's sentence pattern: slots `a` and `b`, in that order.
    fn relation_pattern(
        &self,
        s: &Spanned<String>,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Pattern> {
        match pattern::parse(&s.value) {
            Ok(p) => {
                let names: Vec<&str> = p.slots().map(|s| s.name.as_str()).collect();
                if names != ["a", "b"] {
                    diags.push(
                        self.diag(
                            s.span,
                            "a relation pattern has the slots `a` and `b`, in that order",
                        )
                        .with_hint("e.g. '{a:object} is in the {b:object}.'"),
                    );
                }
                Some(p)
            }
            Err(e) => {
                diags.push(self.lang_diag_s(s, e));
                None
            }
        }
    }

    /// The kinds playing each role: those `roles:` names, else the kinds of
    /// the conventional names; checked against what each role needs.
    fn roles(
        &self,
        spec: &FormatSpec,
        kinds: &[Kind],
        relations: &[Relation],
        diags: &mut Vec<Diagnostic>,
    ) -> Roles {
        let mut roles = Roles::by_name(kinds);
        let r = &spec.roles;
        let declared = [
            (&r.action, &mut roles.action),
            (&r.instruction, &mut roles.instruction),
            (&r.subgoals, &mut roles.subgoals),
            (&r.thought, &mut roles.thought),
            (&r.question, &mut roles.question),
            (&r.answer, &mut roles.answer),
            (&r.interjection, &mut roles.interjection),
        ];
        for (name, slot) in declared {
            if let Some(n) = name {
                *slot = self.kind_named(spec, n, diags);
            }
        }
        let has_slot = |k: usize, list: bool| {
            kinds[k].forms.iter().any(|f| {
                let slots: Vec<_> = f.pattern.slots().collect();
                matches!(slots.as_slice(), [s] if matches!(s.ty, SlotType::List { .. }) == list
                    && (list || matches!(s.ty, SlotType::Str)))
            })
        };
        let span_of = |n: &Option<Spanned<String>>, fallback: &str| {
            n.as_ref()
                .map(|n| n.span)
                .or_else(|| spec.kinds.get(fallback).map(|k| k.span))
        };
        if let Some(k) = roles.subgoals
            && !has_slot(k, true)
            && let Some(span) = span_of(&r.subgoals, "goal")
        {
            diags.push(
                self.diag(
                    span,
                    format!(
                        "the sub-goal kind `{}` has no form with one list slot",
                        kinds[k].name
                    ),
                )
                .with_hint("e.g. `pattern: 'Goal state is [{goals:list(\", \")}]'`"),
            );
        }
        if roles.subgoals.is_none() && r.subgoals.is_none() && !relations.is_empty() {
            let span = spec.relations[0].pattern.span;
            diags.push(
                self.diag(span, "relations state sub-goals, but no kind carries them")
                    .with_hint("name the kind in `roles: {subgoals: KIND}` (by default the kind named `goal`)"),
            );
        }
        if let Some(k) = roles.thought
            && has_slot(k, false)
        {
            for (rel, rs) in relations.iter().zip(&spec.relations) {
                if !rel.negatable() {
                    diags.push(
                        self.diag(rs.pattern.span, format!("the thought `{}` says which sub-goals do not hold yet, but this relation has no ` is ` to negate", kinds[k].name))
                            .with_hint("add `negated:` with the sentence that it does not hold yet, e.g. '{a:object} is not yet on top of {b:object}.'"),
                    );
                }
            }
        }
        roles.done = r.done.as_ref().and_then(|d| {
            let action = roles.action?;
            let names: Vec<&str> = kinds[action].forms.iter().map(|f| f.name.as_str()).collect();
            let found = names.iter().position(|n| *n == d.value);
            if found.is_none() {
                diags.push(self.loader.unknown_name(d.span, "action form", &d.value, &names));
            } else if let Some(i) = found && kinds[action].forms[i].pattern.slots().next().is_some() {
                diags.push(self.diag(d.span, format!("the done form `{}` has slots; the form that ends an episode is constant text", d.value)).with_hint("e.g. `done: 'done.'`"));
            }
            found
        });
        roles
    }

    /// The text conventions of planner-written sentences.
    fn text_style(&self, spec: &FormatSpec, diags: &mut Vec<Diagnostic>) -> TextStyle {
        let mut t = TextStyle::default();
        if let Some(j) = &spec.text.join {
            t.join = j.clone();
        }
        if let Some(p) = &spec.text.pending {
            if p.value.trim().is_empty() || p.value.contains('\n') {
                diags.push(
                    self.diag(p.span, "`pending` is one non-empty line")
                        .with_hint("e.g. `pending: The goal is not reached yet.`"),
                );
            }
            t.pending = p.value.clone();
        }
        if let Some(c) = spec.text.capitalize {
            t.capitalize = c;
        }
        t
    }

    /// The few-shot prefix file, read.
    fn prefix_file(&mut self, spec: &FormatSpec, diags: &mut Vec<Diagnostic>) -> Option<FileId> {
        let p = spec.prefix.as_ref()?;
        let path = self.loader.resolve_spanned(p);
        match self.loader.read_text(&path, Some(p.span)) {
            Ok(id) => Some(id),
            Err(e) => {
                diags.extend(e.diagnostics().iter().cloned());
                None
            }
        }
    }

    /// Every line of the prefix parses in the format it is the prefix of.
    pub(super) fn check_prefix_parses(&self, format: &Format, id: FileId) -> Result<()> {
        let file = self.loader.sources.file(id);
        let parsed = parse_text(format, &file.text);
        let kind_names: Vec<&str> = format.kinds.iter().map(|k| k.name.as_str()).collect();
        let diags: Vec<Diagnostic> = parsed
            .unparsed
            .iter()
            .map(|&line| {
                let start: usize = file
                    .text
                    .split_inclusive('\n')
                    .take(line - 1)
                    .map(str::len)
                    .sum();
                let len = file.line_text(line).len();
                self.diag(
                    Span::new(id, start, start + len),
                    format!(
                        "this line of the few-shot prefix matches no pattern of format `{}`",
                        format.name
                    ),
                )
                .with_hint(format!(
                    "the prefix must be a transcript in its own format; kinds tried: {}",
                    kind_names.join(", ")
                ))
            })
            .collect();
        if diags.is_empty() {
            Ok(())
        } else {
            Err(Error::spec(diags))
        }
    }
}

impl Compiler {
    /// Unknown filters and tests, and recursive macros, of a template.
    /// A template's syntax and filters (as `check_template`), and every
    /// variable it reads one of `known` (`noun` names them in hints).
    pub(super) fn check_template_vars(
        &self,
        t: &Spanned<String>,
        known: &[&str],
        noun: &str,
        diags: &mut Vec<Diagnostic>,
    ) {
        self.check_template(t, diags);
        match crate::prompt::template_variables(&t.value) {
            Ok(vars) => {
                for v in vars.iter().filter(|v| !known.contains(&v.as_str())) {
                    let at = find_word(&t.value, v).unwrap_or(0);
                    let e = LangError::new(
                        format!("undefined template variable `{v}`"),
                        (at, at + v.len()),
                    )
                    .hint(names_hint(v, noun, known));
                    diags.push(self.lang_diag_s(t, e));
                }
            }
            Err((msg, range)) => {
                let r = range.map(|r| (r.start, r.end)).unwrap_or((0, 0));
                let e = LangError::new(format!("template syntax: {msg}"), r);
                diags.push(self.lang_diag_s(t, e));
            }
        }
    }

    pub(super) fn check_template(&self, t: &Spanned<String>, diags: &mut Vec<Diagnostic>) {
        for p in crate::prompt::template::problems(&t.value) {
            let mut e = LangError::new(p.message, (p.range.start, p.range.end));
            if let Some(h) = p.hint {
                e = e.hint(h);
            }
            diags.push(self.lang_diag_s(t, e));
        }
    }
}

/// Byte offset of `word` as a whole word in `s`.
pub(crate) fn find_word(s: &str, word: &str) -> Option<usize> {
    let is_id = |c: char| c.is_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(i) = s[from..].find(word) {
        let at = from + i;
        let before = s[..at].chars().next_back().is_some_and(is_id);
        let after = s[at + word.len()..].chars().next().is_some_and(is_id);
        if !before && !after {
            return Some(at);
        }
        from = at + word.len();
    }
    None
}
