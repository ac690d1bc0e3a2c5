//! Format specs -> [`Format`]: kinds and patterns parsed and checked, the
//! prompt template checked, and the few-shot prefix parsed with the format
//! itself (a prefix the format cannot read is an error in the prefix file).

use super::{Compiler, key_at, node_at};
use crate::error::{Diagnostic, Error, Result, names_hint};
use crate::lang::{expr, flow, pattern};
use crate::prompt::format::{DEFAULT_PROMPT, Form, Format, FormatParts, Kind, Layout, Roles};
use crate::prompt::parse::parse_text;
use crate::record::RESERVED_KINDS;
use crate::source::Span;
use crate::spec::types::{FormSpec, FormatSpec, SpecKind};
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
    /// The format.
    pub format: Format,
    /// Its file.
    pub path: PathBuf,
    /// Its default flow.
    pub flow: Option<Spanned<String>>,
    /// Per kind: the span of its name.
    pub kind_spans: Vec<Span>,
    /// Per kind: the cue's source, if any.
    pub cue_sources: Vec<Option<PatternSource>>,
    /// Per kind, per form: the pattern's source.
    pub form_sources: Vec<Vec<PatternSource>>,
    /// Per kind, per form: the guard's source.
    pub when_sources: Vec<Vec<Option<Spanned<String>>>>,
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

impl Compiler {
    /// Compiles a format file (cached by path).
    pub fn compile_format(
        &mut self,
        path: &Path,
        from: Option<Span>,
    ) -> Result<Arc<CompiledFormat>> {
        let key = normalize(path);
        if let Some(f) = self.formats.get(&key) {
            return Ok(f.clone());
        }
        let loaded: Loaded<FormatSpec> = self.loader.load(path, from, SpecKind::Format)?;
        let spec = &loaded.spec;
        let root = &loaded.node;
        let mut diags: Vec<Diagnostic> = vec![];
        let mut kinds = vec![];
        let mut kind_spans = vec![];
        let mut cue_sources = vec![];
        let mut form_sources = vec![];
        let mut when_sources = vec![];
        for (name, ks) in &spec.kinds {
            let name_span = key_at(root, &["kinds", name])
                .map(|k| k.span)
                .unwrap_or(ks.span);
            if RESERVED_KINDS.contains(&name.as_str()) {
                diags.push(
                    self.diag(name_span, format!("`{name}` is a reserved event kind"))
                        .with_hint(format!(
                            "reserved kinds: {}; pick another name",
                            RESERVED_KINDS.join(", ")
                        )),
                );
            } else if !is_ident(name) {
                diags.push(
                    self.diag(name_span, format!("kind name `{name}` is not a plain name"))
                        .with_hint("use letters, digits and `_` (flows refer to kinds by name)"),
                );
            }
            let mut forms = vec![];
            let mut fsrc = vec![];
            let mut wsrc = vec![];
            let single = ks.pattern.is_some();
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
                let when_expr = match &when {
                    Some(w) => match expr::parse(&w.value) {
                        Ok(e) => Some(e),
                        Err(e) => {
                            diags.push(self.lang_diag_s(w, e));
                            None
                        }
                    },
                    None => None,
                };
                forms.push(Form {
                    skill: skill.unwrap_or_else(|| fname.clone()),
                    name: fname,
                    pattern: pat,
                    when: when_expr,
                });
                fsrc.push(super::format::PatternSource { span, text });
                wsrc.push(when);
            }
            let cue = match &ks.cue {
                Some(c) => match pattern::parse(&c.value) {
                    Ok(p) => Some(p),
                    Err(e) => {
                        diags.push(self.lang_diag_s(c, e));
                        None
                    }
                },
                None => None,
            };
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
            cue_sources.push(ks.cue.as_ref().map(|c| PatternSource {
                span: c.span,
                text: c.value.clone(),
            }));
            kinds.push(Kind {
                name: name.clone(),
                cue,
                join: ks.join.clone().unwrap_or_else(|| " ".into()),
                forms,
                single,
                layout: Layout {
                    inline: ks.inline,
                    continues: ks.continues,
                    blank_before: ks.blank_before,
                    blank_after: ks.blank_after,
                },
            });
            kind_spans.push(name_span);
            form_sources.push(fsrc);
            when_sources.push(wsrc);
        }
        let kind_names: Vec<&str> = spec.kinds.keys().map(String::as_str).collect();
        let find_kind =
            |s: &Spanned<String>, diags: &mut Vec<Diagnostic>, this: &Compiler| -> Option<usize> {
                match spec.kinds.get_index_of(s.value.as_str()) {
                    Some(i) => Some(i),
                    None => {
                        diags.push(this.loader.unknown_name(
                            s.span,
                            "event kind",
                            &s.value,
                            &kind_names,
                        ));
                        None
                    }
                }
            };
        let episode_start = spec
            .episode_start
            .as_ref()
            .and_then(|s| find_kind(s, &mut diags, self));
        if let Some(i) = episode_start
            && spec.kinds[i].inline
        {
            let s = spec
                .episode_start
                .as_ref()
                .map(|s| s.span)
                .unwrap_or(root.span);
            diags.push(
                self.diag(s, "an inline kind cannot start an episode")
                    .with_hint("episodes start with a line"),
            );
        }
        let invalid_feedback = spec
            .invalid
            .as_ref()
            .and_then(|i| i.feedback.as_ref())
            .and_then(|s| find_kind(s, &mut diags, self));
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
        let prompt =
            match &spec.prompt {
                Some(t) => {
                    match crate::prompt::template_variables(&t.value) {
                        Ok(vars) => {
                            for v in vars {
                                if !PROMPT_VARS.contains(&v.as_str()) {
                                    let at = find_word(&t.value, &v).unwrap_or(0);
                                    diags.push(
                                        self.lang_diag_s(
                                            t,
                                            crate::lang::LangError::new(
                                                format!("undefined template variable `{v}`"),
                                                (at, at + v.len()),
                                            )
                                            .hint(names_hint(&v, "variables", PROMPT_VARS)),
                                        ),
                                    );
                                }
                            }
                        }
                        Err((msg, range)) => {
                            let r = range.map(|r| (r.start, r.end)).unwrap_or((0, 0));
                            diags.push(self.lang_diag_s(
                                t,
                                crate::lang::LangError::new(format!("template syntax: {msg}"), r),
                            ));
                        }
                    }
                    t.value.clone()
                }
                None => DEFAULT_PROMPT.to_string(),
            };
        if let Some(f) = &spec.flow
            && let Err(e) = flow::parse(&f.value)
        {
            diags.push(self.lang_diag_s(f, e));
        }
        let mut relations = vec![];
        for r in &spec.relations {
            let preds = ["on", "in", "at"];
            if !preds.contains(&r.predicate.value.as_str()) {
                diags.push(self.loader.unknown_name(
                    r.predicate.span,
                    "relation predicate",
                    &r.predicate.value,
                    &preds,
                ));
            }
            match pattern::parse(&r.pattern.value) {
                Ok(p) => {
                    let names: Vec<&str> = p.slots().map(|s| s.name.as_str()).collect();
                    if names != ["a", "b"] {
                        diags.push(
                            self.diag(
                                r.pattern.span,
                                "a relation pattern has the slots `a` and `b`, in that order",
                            )
                            .with_hint("e.g. '{a:object} is in the {b:object}.'"),
                        );
                    }
                    relations.push((r.predicate.value.clone(), p));
                }
                Err(e) => diags.push(self.lang_diag_s(&r.pattern, e)),
            }
        }
        let prefix_file = match &spec.prefix {
            Some(p) => {
                let path = self.loader.resolve_spanned(p);
                match self.loader.read_text(&path, Some(p.span)) {
                    Ok(id) => Some(id),
                    Err(e) => {
                        diags.extend(e.diagnostics().iter().cloned());
                        None
                    }
                }
            }
            None => None,
        };
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        let prefix = prefix_file
            .map(|id| self.loader.sources.file(id).text.clone())
            .unwrap_or_default();
        let roles = Roles::by_name(&kinds);
        let parts = FormatParts {
            name: spec.name.clone(),
            kinds,
            prologue: spec.prologue.as_ref().map(|p| p.value.clone()),
            separator: spec.separator.as_ref().map(|s| s.value.clone()),
            episode_start,
            stop: spec.stop.clone(),
            prefix: prefix.clone(),
            prompt,
            invalid_retries: spec.invalid.as_ref().map(|i| i.retries).unwrap_or(0),
            invalid_feedback,
            roles,
            relations,
        };
        let format = Format::new(parts).map_err(|e| {
            let span = node_at(root, &["kinds"])
                .map(|n| n.span)
                .unwrap_or(root.span);
            Error::spec(vec![self.diag(span, e)])
        })?;
        if let Some(id) = prefix_file {
            let parsed = parse_text(&format, &prefix);
            let file = self.loader.sources.file(id);
            let mut diags = vec![];
            for line in parsed.unparsed {
                let start: usize = file
                    .text
                    .split_inclusive('\n')
                    .take(line - 1)
                    .map(str::len)
                    .sum();
                let len = file.line_text(line).len();
                diags.push(
                    self.diag(
                        Span::new(id, start, start + len),
                        format!(
                            "this line of the few-shot prefix matches no pattern of format `{}`",
                            spec.name
                        ),
                    )
                    .with_hint(format!(
                        "the prefix must be a transcript in its own format; kinds tried: {}",
                        kind_names.join(", ")
                    )),
                );
            }
            if !diags.is_empty() {
                return Err(Error::spec(diags));
            }
        }
        let compiled = Arc::new(CompiledFormat {
            format,
            path: key.clone(),
            flow: spec.flow.clone(),
            kind_spans,
            cue_sources,
            form_sources,
            when_sources,
        });
        self.formats.insert(key, compiled.clone());
        Ok(compiled)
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
