//! A compiled format: its event kinds and patterns, the regexes that parse
//! lines and completions, and the layout rules (inline events, blank lines,
//! continued lines) that turn events into text and back.

use super::pattern::{Data, RegexBuilder, render};
use crate::lang::expr::Expr;
use crate::lang::pattern::Pattern;
use crate::record::{ACT, Event, INVALID, UNPARSED};
use regex::Regex;

/// The kind whose events `act` executes and that counts steps, unless the
/// format names another.
pub const ACTION_KIND: &str = "action";

/// The kinds that play a part the interpreter and the built-in planners
/// rely on, by role rather than by name.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Roles {
    /// The kind `act` executes and whose lines count steps (`action`).
    pub action: Option<usize>,
    /// The kind `say` fills with the task's instruction (`instruction`).
    pub instruction: Option<usize>,
    /// The kind whose list slot holds the planner's sub-goal sentences
    /// (`goal`); scene feedback reports which of them hold.
    pub subgoals: Option<usize>,
    /// The kind whose free-text form says what is still to do (`thought`).
    pub thought: Option<usize>,
    /// The action kind's form that ends the episode (default: none named;
    /// the env's `done` or `stop` skill).
    pub done: Option<usize>,
    /// The kind whose `question` slot `ask human` answers (`ask`).
    pub question: Option<usize>,
    /// The kind `ask human` writes its answer as (`answer`).
    pub answer: Option<usize>,
    /// The kind `listen human` writes a remark as (`interjection`).
    pub interjection: Option<usize>,
}

impl Roles {
    /// Each role taken by the kind of its conventional name, if there is one.
    pub fn by_name(kinds: &[Kind]) -> Roles {
        let find = |n: &str| kinds.iter().position(|k| k.name == n);
        Roles {
            action: find(ACTION_KIND),
            instruction: find("instruction"),
            subgoals: find("goal"),
            thought: find("thought"),
            done: None,
            question: find("ask"),
            answer: find("answer"),
            interjection: find("interjection"),
        }
    }
}

/// What a relation without a `negated:` pattern negates: its first ` is `
/// becomes ` is not `.
const IS: &str = " is ";

/// A sentence with its first ` is ` made ` is not `, or `None` when it has
/// no ` is `.
fn negate_is(sentence: &str) -> Option<String> {
    sentence
        .contains(IS)
        .then(|| sentence.replacen(IS, " is not ", 1))
}

/// One form (alternative pattern) of a kind.
#[derive(Clone, Debug)]
pub struct Form {
    /// The form's name (for actions, usually the skill).
    pub name: String,
    pub pattern: Pattern,
    /// Guard used when the system picks a form to render.
    pub when: Option<Expr>,
    /// For actions: the skill this form expresses.
    pub skill: String,
}

/// One event kind.
#[derive(Clone, Debug)]
pub struct Kind {
    /// The kind's name.
    pub name: String,
    /// For planner-written kinds: the text before the planner's part.
    pub cue: Option<Pattern>,
    /// Text between cue and planner's part.
    pub join: String,
    /// Alternatives, tried in order.
    pub forms: Vec<Form>,
    /// Declared with a single `pattern:` (events then record no `form`).
    pub single: bool,
    /// Layout of its text.
    pub layout: Layout,
}

/// How an event's text sits among lines.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Layout {
    /// Appended to the current line.
    pub inline: bool,
    /// The next event continues this one's last line.
    pub continues: bool,
    /// Blank lines before.
    pub blank_before: u32,
    /// Blank lines after.
    pub blank_after: u32,
}

/// Which alternative of a compiled regex matched.
#[derive(Clone, Debug)]
struct Marker {
    group: String,
    owner: usize,
    kind: usize,
    form: usize,
}

/// A compiled regex that recognises one or more events.
#[derive(Clone, Debug)]
pub struct Matcher {
    regex: Regex,
    builder: RegexBuilder,
    markers: Vec<Marker>,
}

/// One recognised event.
#[derive(Clone, Debug, PartialEq)]
pub struct Matched {
    /// Which part of the matcher it filled (0: the main kind; then suffix groups).
    pub owner: usize,
    /// Kind index.
    pub kind: usize,
    /// Form index.
    pub form: usize,
    /// Slot values.
    pub data: Data,
}

/// A match at the start of some text: the event, and how far its text and the
/// rest of its line reach.
#[derive(Clone, Debug)]
pub struct LineMatch {
    /// The event.
    pub matched: Matched,
    /// Bytes of the event's own text.
    pub len: usize,
    /// Bytes of the inline events after it on the same line.
    pub tail: usize,
}

impl Matcher {
    fn new(re: &str, builder: RegexBuilder, markers: Vec<Marker>) -> Result<Matcher, String> {
        let regex = regex::RegexBuilder::new(re)
            .size_limit(64 << 20)
            .build()
            .map_err(|e| format!("patterns too complex to compile: {e}"))?;
        Ok(Matcher {
            regex,
            builder,
            markers,
        })
    }

    /// Matches at the start of `text`; returns the events found, by owner.
    pub fn matches<'t>(&self, text: &'t str) -> Option<(Vec<Matched>, regex::Captures<'t>)> {
        let caps = self.regex.captures(text)?;
        let found = self
            .markers
            .iter()
            .filter(|m| caps.name(&m.group).is_some())
            .map(|m| Matched {
                owner: m.owner,
                kind: m.kind,
                form: m.form,
                data: self.builder.extract(&caps, m.owner),
            })
            .collect();
        Some((found, caps))
    }
}

/// A compiled format.
#[derive(Clone, Debug)]
pub struct Format {
    /// The format's name.
    pub name: String,
    /// Event kinds in declaration (= parsing) order.
    pub kinds: Vec<Kind>,
    /// Text that opens a file once.
    pub prologue: Option<String>,
    /// Line before each episode.
    pub separator: Option<String>,
    /// Kind whose line starts a new episode.
    pub episode_start: Option<usize>,
    /// Stop sequences.
    pub stop: Vec<String>,
    /// The few-shot prefix text.
    pub prefix: String,
    /// The prompt template (minijinja).
    pub prompt: String,
    /// The template compiled once (rendering it is on every step's path).
    templates: minijinja::Environment<'static>,
    /// Re-asks after an invalid completion.
    pub invalid_retries: u32,
    /// Kind fed back after an invalid completion.
    pub invalid_feedback: Option<usize>,
    /// Sub-goal sentence patterns, tried in order.
    pub relations: Vec<Relation>,
    /// Which kinds play the parts the interpreter and planners rely on.
    pub roles: Roles,
    /// How the built-in planners write their sentences.
    pub text: TextStyle,
    relation_matchers: Vec<Matcher>,
    line: Vec<(usize, Matcher)>,
    inline: Vec<(usize, Matcher)>,
}

const PROMPT_TEMPLATE: &str = "prompt";

/// The default prompt template.
pub const DEFAULT_PROMPT: &str = "{{ prefix }}{{ separator }}{{ history }}{{ cue }}";

/// Everything but the matchers, to build a [`Format`] from.
#[derive(Clone, Debug, Default)]
pub struct FormatParts {
    /// See [`Format::name`].
    pub name: String,
    /// See [`Format::kinds`].
    pub kinds: Vec<Kind>,
    /// See [`Format::prologue`].
    pub prologue: Option<String>,
    /// See [`Format::separator`].
    pub separator: Option<String>,
    /// See [`Format::episode_start`].
    pub episode_start: Option<usize>,
    /// See [`Format::stop`].
    pub stop: Vec<String>,
    /// See [`Format::prefix`].
    pub prefix: String,
    /// See [`Format::prompt`].
    pub prompt: String,
    /// See [`Format::invalid_retries`].
    pub invalid_retries: u32,
    /// See [`Format::invalid_feedback`].
    pub invalid_feedback: Option<usize>,
    /// See [`Format::relations`].
    pub relations: Vec<Relation>,
    /// See [`Format::roles`].
    pub roles: Roles,
    /// See [`Format::text`].
    pub text: TextStyle,
}

/// A sub-goal sentence pattern and the world predicate it states.
#[derive(Clone, Debug)]
pub struct Relation {
    /// `on`, `in`, `at`, or a predicate of the env with two parameters.
    pub predicate: String,
    /// The sentence, slots `a` and `b`.
    pub pattern: Pattern,
    /// The sentence saying it does not hold yet (same slots), if declared.
    pub negated: Option<Pattern>,
}

impl Relation {
    /// The planners can say that it does not hold yet: it declares
    /// `negated:`, or its sentence has an ` is ` to negate.
    pub fn negatable(&self) -> bool {
        use crate::lang::pattern::Part;
        self.negated.is_some()
            || self
                .pattern
                .parts
                .iter()
                .any(|p| matches!(p, Part::Lit(l) if l.contains(IS)))
    }
}

/// The conventions of the sentences the built-in planners write.
#[derive(Clone, Debug)]
pub struct TextStyle {
    /// Between the remaining sub-goals of a thought.
    pub join: String,
    /// The thought when the goal is not reached and no sub-goal can be named.
    pub pending: String,
    /// Capitalise the first letter of a sub-goal sentence.
    pub capitalize: bool,
}

impl Default for TextStyle {
    fn default() -> TextStyle {
        TextStyle {
            join: " ".into(),
            pending: "The goal is not reached yet.".into(),
            capitalize: true,
        }
    }
}

impl Format {
    /// Builds the parsing regexes.
    pub fn new(p: FormatParts) -> Result<Format, String> {
        let mut f = Format {
            name: p.name,
            kinds: p.kinds,
            prologue: p.prologue,
            separator: p.separator,
            episode_start: p.episode_start,
            stop: p.stop,
            prefix: p.prefix,
            templates: {
                let mut env = super::template_env();
                env.add_template_owned(PROMPT_TEMPLATE, p.prompt.clone())
                    .map_err(|e| format!("prompt template: {e}"))?;
                env
            },
            prompt: p.prompt,
            invalid_retries: p.invalid_retries,
            invalid_feedback: p.invalid_feedback,
            relation_matchers: vec![],
            relations: p.relations,
            roles: p.roles,
            text: p.text,
            line: vec![],
            inline: vec![],
        };
        for r in &f.relations {
            let mut b = RegexBuilder::new();
            let re = format!("^(?:{})$", b.fragment(&r.pattern, Some(0)));
            f.relation_matchers.push(Matcher::new(&re, b, vec![])?);
        }
        let mut probe = RegexBuilder::new();
        let inl: Vec<String> = f
            .kinds
            .iter()
            .filter(|k| k.layout.inline)
            .flat_map(|k| {
                k.forms
                    .iter()
                    .map(|form| probe.fragment(&form.pattern, None))
                    .collect::<Vec<_>>()
            })
            .collect();
        let tail = if inl.is_empty() {
            "(?P<tail>)".to_string()
        } else {
            format!("(?P<tail>(?:{})*)", inl.join("|"))
        };
        for (ki, k) in f.kinds.iter().enumerate() {
            let mut b = RegexBuilder::new();
            let mut markers = vec![];
            let mut re = String::from("^(?P<ev>");
            if let Some(cue) = &k.cue {
                re.push_str(&b.fragment(cue, Some(0)));
                re.push_str(&regex::escape(&k.join));
            }
            re.push_str(&alternatives(&mut b, &mut markers, k, ki, 0));
            re.push(')');
            if k.layout.continues {
                re.push_str("(?P<tail>)");
            } else {
                re.push_str(&tail);
                re.push_str(r"(?:\n|\z)");
            }
            let m = Matcher::new(&re, b, markers)?;
            if k.layout.inline {
                f.inline.push((ki, m));
            } else {
                f.line.push((ki, m));
            }
        }
        Ok(f)
    }

    /// The sub-goals of the last sub-goal event among `events`; sentences
    /// no relation pattern reads are left out.
    pub fn subgoals(&self, events: &[Event]) -> Vec<crate::env::SubGoal> {
        let Some(ev) = events
            .iter()
            .rev()
            .find(|e| self.is(self.roles.subgoals, &e.kind))
        else {
            return vec![];
        };
        ev.data
            .values()
            .filter_map(|v| v.as_array())
            .flatten()
            .filter_map(|s| s.as_str())
            .filter_map(|s| {
                self.parse_relation(s)
                    .map(|(relation, a, b)| crate::env::SubGoal {
                        sentence: s.to_string(),
                        relation,
                        a,
                        b,
                    })
            })
            .collect()
    }

    /// Parses a sub-goal sentence: (predicate, a, b).
    pub fn parse_relation(&self, sentence: &str) -> Option<(String, String, String)> {
        for (r, m) in self.relations.iter().zip(&self.relation_matchers) {
            if let Some(caps) = m.regex.captures(sentence.trim()) {
                let data = m.builder.extract(&caps, 0);
                let get = |k: &str| {
                    data.get(k)
                        .and_then(|v| v.as_str())
                        .unwrap_or("")
                        .to_string()
                };
                return Some((r.predicate.clone(), get("a"), get("b")));
            }
        }
        None
    }

    /// Writes a sub-goal sentence for `predicate(a, b)`, or with `negated`
    /// the sentence that it does not hold yet; `b_is_object` picks between
    /// patterns whose `b` is an object or a place.
    pub fn relation_sentence(
        &self,
        predicate: &str,
        (a, b): (&str, &str),
        b_is_object: bool,
        negated: bool,
    ) -> Option<String> {
        use crate::lang::pattern::SlotType;
        use crate::spec::types::ArgType;
        let fits = |p: &Pattern| {
            p.slots().nth(1).is_some_and(|s| match &s.ty {
                SlotType::Named(ArgType::Object) => b_is_object,
                SlotType::Named(ArgType::Place | ArgType::Location) => !b_is_object,
                _ => true,
            })
        };
        let r = self
            .relations
            .iter()
            .find(|r| r.predicate == predicate && fits(&r.pattern))?;
        let mut data = Data::new();
        let a = match a.chars().next() {
            Some(first) if self.text.capitalize => {
                format!("{}{}", first.to_uppercase(), &a[first.len_utf8()..])
            }
            _ => a.to_string(),
        };
        data.insert("a".into(), a.into());
        data.insert("b".into(), b.to_string().into());
        match (&r.negated, negated) {
            (_, false) => render(&r.pattern, &data).ok(),
            (Some(n), true) => render(n, &data).ok(),
            (None, true) => negate_is(&render(&r.pattern, &data).ok()?),
        }
    }

    /// Renders the prompt template.
    pub fn render_prompt(&self, ctx: minijinja::Value) -> Result<String, String> {
        self.templates
            .get_template(PROMPT_TEMPLATE)
            .and_then(|t| t.render(ctx))
            .map_err(|e| e.to_string())
    }

    /// True if `kind` (an event's kind name) is the kind playing `role`.
    pub fn is(&self, role: Option<usize>, kind: &str) -> bool {
        role.is_some_and(|r| self.kinds[r].name == kind)
    }

    /// A kind by name.
    pub fn kind(&self, name: &str) -> Option<usize> {
        self.kinds.iter().position(|k| k.name == name)
    }

    /// Names of all kinds.
    pub fn kind_names(&self) -> Vec<&str> {
        self.kinds.iter().map(|k| k.name.as_str()).collect()
    }

    /// Matches a line event at the start of `text`.
    pub fn match_line(&self, text: &str) -> Option<LineMatch> {
        self.first_match(&self.line, text)
    }

    /// Matches an inline event at the start of `text`.
    pub fn match_inline(&self, text: &str) -> Option<LineMatch> {
        self.first_match(&self.inline, text)
    }

    fn first_match(&self, matchers: &[(usize, Matcher)], text: &str) -> Option<LineMatch> {
        for (_, m) in matchers {
            if let Some((found, caps)) = m.matches(text)
                && let Some(matched) = found.into_iter().next()
            {
                let len = caps.name("ev").map(|g| g.end()).unwrap_or(0);
                let tail = caps.name("tail").map(|g| g.len()).unwrap_or(0);
                return Some(LineMatch { matched, len, tail });
            }
        }
        None
    }

    /// A matcher for a planner completion: the body of `kind` followed by the
    /// suffix groups (inline kinds) in order.
    pub fn plan_matcher(
        &self,
        kind: usize,
        suffixes: &[(Vec<usize>, bool)],
    ) -> Result<Matcher, String> {
        let mut b = RegexBuilder::new();
        let mut markers = vec![];
        let mut re = String::from("^");
        re.push_str(&alternatives(
            &mut b,
            &mut markers,
            &self.kinds[kind],
            kind,
            0,
        ));
        for (gi, (kinds, optional)) in suffixes.iter().enumerate() {
            let alts: Vec<String> = kinds
                .iter()
                .map(|&k| alternatives(&mut b, &mut markers, &self.kinds[k], k, gi + 1))
                .collect();
            re.push_str(&format!("(?:{})", alts.join("|")));
            if *optional {
                re.push('?');
            }
        }
        re.push('$');
        Matcher::new(&re, b, markers)
    }

    /// The layout of an event's kind (reserved kinds are plain lines).
    pub fn layout(&self, kind: &str) -> Layout {
        self.kind(kind)
            .map(|k| self.kinds[k].layout)
            .unwrap_or_default()
    }

    /// The layout of an event: its kind's, or for an `invalid` event that of
    /// the kind it stands in for (recorded in its `as` field).
    pub fn event_layout(&self, ev: &Event) -> Layout {
        match (ev.kind.as_str(), ev.data.get("as").and_then(|k| k.as_str())) {
            (INVALID, Some(k)) => self.layout(k),
            _ => self.layout(&ev.kind),
        }
    }

    /// Renders an event's text from its typed fields.
    pub fn event_text(&self, ev: &Event) -> Result<String, String> {
        if ev.silent {
            return Ok(String::new());
        }
        match ev.kind.as_str() {
            ACT => return Ok(String::new()),
            UNPARSED | INVALID => {
                return ev
                    .data
                    .get("line")
                    .and_then(|l| l.as_str())
                    .map(str::to_string)
                    .ok_or_else(|| format!("a `{}` event needs its `line`", ev.kind));
            }
            _ => {}
        }
        let k = self
            .kind(&ev.kind)
            .map(|i| &self.kinds[i])
            .ok_or_else(|| format!("format {} has no event kind `{}`", self.name, ev.kind))?;
        let form = match &ev.form {
            Some(f) => k
                .forms
                .iter()
                .find(|x| &x.name == f)
                .ok_or_else(|| format!("kind `{}` has no form `{f}`", k.name))?,
            None if k.single => &k.forms[0],
            None => {
                return Err(format!(
                    "a `{}` event needs a `form` (one of {})",
                    k.name,
                    k.forms
                        .iter()
                        .map(|f| f.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
            }
        };
        let mut s = String::new();
        if let Some(cue) = &k.cue {
            s.push_str(&render(cue, &ev.data)?);
            s.push_str(&k.join);
        }
        s.push_str(&render(&form.pattern, &ev.data)?);
        Ok(s)
    }

    /// Renders the cue of a planner kind for the given data (e.g. the step number).
    pub fn cue_text(&self, kind: usize, data: &Data) -> Result<String, String> {
        match &self.kinds[kind].cue {
            Some(c) => render(c, data),
            None => Ok(String::new()),
        }
    }
}

fn alternatives(
    b: &mut RegexBuilder,
    markers: &mut Vec<Marker>,
    k: &Kind,
    ki: usize,
    owner: usize,
) -> String {
    let alts: Vec<String> = k
        .forms
        .iter()
        .enumerate()
        .map(|(fi, form)| {
            let group = b.marker();
            markers.push(Marker {
                group: group.clone(),
                owner,
                kind: ki,
                form: fi,
            });
            format!("(?P<{group}>{})", b.fragment(&form.pattern, Some(owner)))
        })
        .collect();
    format!("(?:{})", alts.join("|"))
}

/// Builds episode text event by event, applying the format's layout.
#[derive(Clone, Debug)]
pub struct TextBuilder<'f> {
    fmt: &'f Format,
    /// The text so far (no trailing newline): the rendering of what was pushed.
    pub(crate) text: String,
    owner: Option<Layout>,
    cont: bool,
    /// The layout of the first event pushed.
    first: Option<Layout>,
}

impl<'f> TextBuilder<'f> {
    /// The text so far (no trailing newline).
    pub fn text(&self) -> &str {
        &self.text
    }

    /// An empty episode.
    pub fn new(fmt: &'f Format) -> TextBuilder<'f> {
        TextBuilder {
            fmt,
            text: String::new(),
            owner: None,
            cont: false,
            first: None,
        }
    }

    /// The layout of the episode's first event (none pushed yet: `None`).
    pub fn first_layout(&self) -> Option<Layout> {
        self.first
    }

    /// What goes before a new event of this layout (newlines and blank lines).
    pub fn join_for(&self, layout: Layout, gap: Option<u32>) -> String {
        if layout.inline || self.cont {
            return String::new();
        }
        match self.owner {
            None => "\n".repeat(gap.unwrap_or(0) as usize),
            Some(o) => "\n".repeat(1 + gap.unwrap_or(o.blank_after + layout.blank_before) as usize),
        }
    }

    /// The default blank lines before an event of this layout here.
    pub fn default_gap(&self, layout: Layout) -> u32 {
        match self.owner {
            None => 0,
            Some(o) => o.blank_after + layout.blank_before,
        }
    }

    /// Appends already-rendered text with a layout.
    pub fn push_text(&mut self, layout: Layout, text: &str, gap: Option<u32>) {
        let j = self.join_for(layout, gap);
        self.first.get_or_insert(layout);
        self.text.push_str(&j);
        self.text.push_str(text);
        if !layout.inline {
            self.owner = Some(layout);
        }
        self.cont = layout.continues && !layout.inline;
    }

    /// Appends an event (silent and non-text events add nothing).
    pub fn push(&mut self, ev: &Event) -> Result<(), String> {
        if ev.silent || ev.kind == ACT {
            return Ok(());
        }
        let t = self.fmt.event_text(ev)?;
        self.push_text(self.fmt.event_layout(ev), &t, ev.gap);
        Ok(())
    }

    /// True when nothing has been written.
    pub fn is_empty(&self) -> bool {
        self.owner.is_none()
    }

    /// The default blank lines after the last line.
    pub fn default_trailing(&self) -> u32 {
        self.owner.map(|o| o.blank_after).unwrap_or(0)
    }

    /// The episode's end: a newline and the trailing blank lines.
    pub fn end(&self, trailing: Option<u32>) -> String {
        if self.owner.is_none() {
            return "\n".repeat(trailing.unwrap_or(0) as usize);
        }
        "\n".repeat(1 + trailing.unwrap_or(self.default_trailing()) as usize)
    }
}
