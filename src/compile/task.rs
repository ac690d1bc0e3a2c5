//! Task specs -> [`CompiledTask`]: env and format loaded and checked against
//! each other, the scene sampler, instruction, goal and flow checked, the
//! flow lowered into the episode graph with a completion matcher per Plan node.

use super::flow::Lowerer;
use super::format::find_word;
use super::names::{self, NameScope};
use super::{CompiledEnv, CompiledFormat, Compiler, node_at};
use crate::env::scene::{Sampler, fact_shape_ok};
use crate::env::{
    HUMAN_CHANNEL, SAMPLER_FUNCTIONS, WORLD_FUNCTIONS, channels, kind_functions, world_vars,
};
use crate::error::{Diagnostic, Error, Result, names_hint};
use crate::graph::{Graph, Op};
use crate::lang::LangError;
use crate::lang::expr::{self, Expr};
use crate::lang::flow;
use crate::lang::pattern::SlotType;
use crate::prompt::format::{ACTION_KIND, Matcher};
use crate::record::{ACT, sha256_hex};
use crate::source::Span;
use crate::spec::types::{ArgType, HumanSpec, SpecKind, TaskSpec, VariantSpec};
use crate::spec::yaml::{Node, NodeValue};
use crate::spec::{Spanned, de, normalize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The completion parser of one Plan node.
#[derive(Clone, Debug)]
pub struct PlanNode {
    /// Parses the planner's line (main kind + suffix groups).
    pub matcher: Matcher,
}

/// A task ready to run.
#[derive(Clone, Debug)]
pub struct CompiledTask {
    /// The task's name.
    pub name: String,
    /// Its file.
    pub path: PathBuf,
    /// SHA-256 of the task file's bytes.
    pub sha256: String,
    /// The env.
    pub env: CompiledEnv,
    /// The format.
    pub format: Arc<CompiledFormat>,
    /// Feedback channels that are on.
    pub feedback: Vec<String>,
    /// The scene sampler.
    pub sampler: Sampler,
    /// The instruction template.
    pub instruction: String,
    /// The instruction template, compiled once.
    templates: minijinja::Environment<'static>,
    /// The goal predicate.
    pub goal: Expr,
    /// The goal's source text.
    pub goal_text: String,
    /// Step bound.
    pub max_steps: u32,
    /// The episode graph.
    pub graph: Graph,
    /// Per node: the completion matcher of Plan nodes.
    pub plans: Vec<Option<PlanNode>>,
    /// The scripted human.
    pub human: HumanSpec,
    /// Per interjection: the goal it switches to.
    pub interjection_goals: Vec<Option<Expr>>,
}

impl CompiledTask {
    /// Renders the instruction from the scene's names.
    pub fn render_instruction(&self, ctx: minijinja::Value) -> std::result::Result<String, String> {
        self.templates
            .get_template("instruction")
            .and_then(|t| t.render(ctx))
            .map_err(|e| e.to_string())
    }
}

impl Compiler {
    /// Compiles a task file.
    pub fn compile_task(&mut self, path: &Path) -> Result<CompiledTask> {
        self.compile_task_from(path, None)
    }

    /// Compiles a task file named at `from` (for messages).
    pub fn compile_task_from(&mut self, path: &Path, from: Option<Span>) -> Result<CompiledTask> {
        self.compile_task_with(path, from, &VariantSpec::default())
    }

    /// Compiles a task with a suite variant's changes (feedback channels, disturbances on or off).
    pub fn compile_task_with(
        &mut self,
        path: &Path,
        from: Option<Span>,
        variant: &VariantSpec,
    ) -> Result<CompiledTask> {
        let (file, mut node) = self.loader.node(path, from)?;
        node = apply_variant(node, variant);
        let kind = self.loader.kind_of(file, &node)?;
        if kind != SpecKind::Task {
            return Err(Error::spec(vec![self.diag(
                from.unwrap_or(node.span),
                format!(
                    "`{}` is a {} spec, expected a task",
                    normalize(path).display(),
                    kind.name()
                ),
            )]));
        }
        let spec: TaskSpec = de::from_node(&node)
            .map_err(|e| Error::spec(vec![self.loader.de_diag(e, node.span)]))?;
        let fpath = self.loader.resolve_spanned(&spec.format);
        let format = self.compile_format(&fpath, Some(spec.format.span))?;
        let epath = self.loader.resolve_spanned(&spec.env);
        let env = self.compile_env(&epath, Some(spec.env.span), node.get("overrides"))?;
        let sha256 = sha256_hex(self.loader.sources.file(file).text.as_bytes());
        let mut diags: Vec<Diagnostic> = vec![];

        // Feedback channels.
        let mut valid_channels: Vec<&str> = channels(env.vocab.backend).to_vec();
        valid_channels.push(HUMAN_CHANNEL);
        let mut feedback: Vec<String> = vec![];
        for ch in &spec.feedback {
            if !valid_channels.contains(&ch.value.as_str()) {
                diags.push(self.loader.unknown_name(
                    ch.span,
                    "feedback channel",
                    &ch.value,
                    &valid_channels,
                ));
            } else if feedback.contains(&ch.value) {
                diags.push(self.diag(ch.span, format!("channel `{}` is listed twice", ch.value)));
            } else {
                feedback.push(ch.value.clone());
            }
        }
        if spec.max_steps == 0 {
            let span = node_at(&node, &["max_steps"])
                .map(|n| n.span)
                .unwrap_or(node.span);
            diags.push(self.diag(span, "`max_steps` must be at least 1"));
        }
        self.check_actions(&format, &env, &mut diags);

        // Scene sampler and slots.
        let vocab = env.vocab.clone();
        let mut sampler = Sampler::default();
        let mut sampler_scope = NameScope {
            vars: vec!["objects".into(), "locations".into(), "colors".into()],
            funcs: SAMPLER_FUNCTIONS.to_vec(),
            vocab: Some(&vocab),
            ..NameScope::default()
        };
        let parse_checked = |this: &Compiler,
                             s: &Spanned<String>,
                             scope: &NameScope,
                             diags: &mut Vec<Diagnostic>|
         -> Option<Expr> {
            match expr::parse(&s.value) {
                Ok(e) => {
                    for err in names::check(&e, scope) {
                        diags.push(this.lang_diag_s(s, err));
                    }
                    Some(e)
                }
                Err(e) => {
                    diags.push(this.lang_diag_s(s, e));
                    None
                }
            }
        };
        for (name, s) in &spec.scene.draw {
            if let Some(e) = parse_checked(self, s, &sampler_scope, &mut diags) {
                for err in names::check_drawn_literals(&e, &vocab) {
                    diags.push(self.lang_diag_s(s, err));
                }
                sampler.draws.push((name.clone(), e));
            }
            sampler_scope.vars.push(name.clone());
        }
        for s in &spec.scene.start {
            if let Some(e) = parse_checked(self, s, &sampler_scope, &mut diags) {
                if fact_shape_ok(&e) {
                    sampler.start.push(e);
                } else {
                    diags.push(self.lang_diag_s(s, LangError::new("not a start fact", e.span).hint("a start fact is on(a, b), in(a, b), at(a, location), `and` of facts, or `all x in s: fact`")));
                }
            }
        }
        if let Some(r) = &spec.scene.require {
            sampler.require = parse_checked(self, r, &sampler_scope, &mut diags);
        }
        for (name, s) in &spec.slots {
            if let Some(e) = parse_checked(self, s, &sampler_scope, &mut diags) {
                sampler.slots.push((name.clone(), e));
            }
            sampler_scope.vars.push(name.clone());
        }
        let task_names: Vec<String> = spec
            .scene
            .draw
            .keys()
            .chain(spec.slots.keys())
            .cloned()
            .collect();

        // Instruction template.
        match crate::prompt::template_variables(&spec.instruction.value) {
            Ok(vars) => {
                for v in vars {
                    if !task_names.contains(&v) {
                        let at = find_word(&spec.instruction.value, &v).unwrap_or(0);
                        let valid: Vec<&str> = task_names.iter().map(String::as_str).collect();
                        diags.push(
                            self.lang_diag_s(
                                &spec.instruction,
                                LangError::new(
                                    format!("undefined template variable `{v}`"),
                                    (at, at + v.len()),
                                )
                                .hint(names_hint(&v, "slots", &valid)),
                            ),
                        );
                    }
                }
            }
            Err((msg, range)) => {
                let r = range.map(|r| (r.start, r.end)).unwrap_or((0, 0));
                diags.push(self.lang_diag_s(
                    &spec.instruction,
                    LangError::new(format!("template syntax: {msg}"), r),
                ));
            }
        }

        // Goal (world scope).
        let mut world_scope = NameScope {
            vars: world_vars(&vocab),
            funcs: WORLD_FUNCTIONS.to_vec(),
            kind_funcs: kind_functions(&vocab),
            vocab: Some(&vocab),
            ..NameScope::default()
        };
        world_scope.vars.extend(task_names.iter().cloned());
        let goal = parse_checked(self, &spec.goal, &world_scope, &mut diags);
        let interjection_goals: Vec<Option<Expr>> = spec
            .human
            .iter()
            .flat_map(|h| h.interjections.iter())
            .map(|i| {
                i.goal
                    .as_ref()
                    .and_then(|g| parse_checked(self, g, &world_scope, &mut diags))
            })
            .collect();

        // Flow scope: world + events + episode names.
        let mut flow_scope = world_scope.clone();
        flow_scope
            .vars
            .extend(["step", "max_steps", "channels", "goal"].map(String::from));
        let fmtd = &format.format;
        let mut records: HashMap<String, Vec<String>> = HashMap::new();
        let mut forms: HashMap<String, Vec<String>> = HashMap::new();
        for k in &fmtd.kinds {
            let mut fields: Vec<String> = vec!["form".into(), "step".into()];
            if k.name == ACTION_KIND {
                fields.push("skill".into());
            }
            for p in k.cue.iter().chain(k.forms.iter().map(|f| &f.pattern)) {
                for s in p.slots() {
                    if !fields.contains(&s.name) {
                        fields.push(s.name.clone());
                    }
                }
            }
            flow_scope.vars.push(k.name.clone());
            records.insert(k.name.clone(), fields);
            forms.insert(
                k.name.clone(),
                k.forms.iter().map(|f| f.name.clone()).collect(),
            );
        }
        records.insert(
            ACT.into(),
            vec!["ok".into(), "skill".into(), "detail".into(), "step".into()],
        );
        flow_scope.vars.push(ACT.into());
        flow_scope.records = records;
        flow_scope.statement_words = flow::STATEMENT_WORDS;
        flow_scope.forms = forms;

        // `when` guards of forms see the form's slots and the flow scope.
        for (ki, k) in fmtd.kinds.iter().enumerate() {
            for (fi, f) in k.forms.iter().enumerate() {
                if let (Some(w), Some(src)) = (&f.when, &format.when_sources[ki][fi]) {
                    let mut s = flow_scope.clone();
                    s.vars.extend(f.pattern.slots().map(|x| x.name.clone()));
                    for err in names::check(w, &s) {
                        diags.push(self.lang_diag_s(src, err));
                    }
                }
            }
        }

        // Flow.
        let flow_src = match spec.flow.clone().or_else(|| format.flow.clone()) {
            Some(f) => Some(f),
            None => {
                diags.push(
                    self.diag(
                        node.span,
                        "this task has no flow, and its format gives none",
                    )
                    .with_hint("add `flow: |` with the episode's statements"),
                );
                None
            }
        };
        let mut graph = Graph::default();
        if let Some(src) = &flow_src {
            match flow::parse(&src.value) {
                Err(e) => diags.push(self.lang_diag_s(src, e)),
                Ok(stmts) if stmts.is_empty() => diags.push(
                    self.diag(src.span, "the flow is empty")
                        .with_hint("a flow needs at least `say instruction` and an `end`"),
                ),
                Ok(stmts) => {
                    let mut l = Lowerer {
                        c: self,
                        fmt: &format,
                        env: &env,
                        feedback: &feedback,
                        max_steps: spec.max_steps.max(1),
                        src,
                        scope: &flow_scope,
                        graph: Graph::default(),
                        diags: vec![],
                    };
                    match l.block(&stmts) {
                        Some((_, holes)) if !holes.is_empty() && l.diags.is_empty() => {
                            let last = stmts.last().map(|s| s.span).unwrap_or((0, 0));
                            let d = self
                                .lang_diag_s(src, LangError::new("the flow can reach its end without an `end` statement", last).hint("finish every path with `end max_steps`, `end stop` or `end goal_reached`"));
                            l.diags.push(d);
                        }
                        None if l.diags.is_empty() => l.diags.push(self.diag(src.span, "every statement of this flow was switched off by its feedback channels").with_hint("check the task's `feedback:` list")),
                        _ => {}
                    }
                    let reach = l.graph.reachable();
                    for (i, r) in reach.iter().enumerate() {
                        if !r && l.diags.is_empty() {
                            let span = l.graph.nodes[i].span;
                            l.diags.push(
                                self.diag(span, "this statement is unreachable")
                                    .with_hint("no path from the start of the flow gets here"),
                            );
                        }
                    }
                    diags.extend(l.diags);
                    graph = l.graph;
                }
            }
        }
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        let mut plans: Vec<Option<PlanNode>> = vec![None; graph.nodes.len()];
        for (i, n) in graph.nodes.iter().enumerate() {
            if let Op::Plan { kind, suffixes } = &n.op {
                let matcher = fmtd
                    .plan_matcher(*kind, suffixes)
                    .map_err(|e| Error::spec(vec![self.diag(n.span, e)]))?;
                plans[i] = Some(PlanNode { matcher });
            }
        }
        let Some(goal) = goal else {
            return Err(Error::spec(vec![
                self.diag(spec.goal.span, "the goal did not compile"),
            ]));
        };
        Ok(CompiledTask {
            name: spec.name.clone(),
            path: normalize(path),
            sha256,
            env,
            format: format.clone(),
            feedback,
            sampler,
            instruction: spec.instruction.value.clone(),
            templates: {
                let mut env = crate::prompt::template_env();
                env.add_template_owned("instruction", spec.instruction.value.clone())
                    .map_err(|e| {
                        Error::spec(vec![
                            self.diag(spec.instruction.span, format!("instruction template: {e}")),
                        ])
                    })?;
                env
            },
            goal,
            goal_text: spec.goal.value.clone(),
            max_steps: spec.max_steps,
            graph,
            plans,
            human: spec.human.clone().unwrap_or_default(),
            interjection_goals,
        })
    }

    /// The format's action forms must express the env's skills with their arguments.
    fn check_actions(
        &self,
        format: &CompiledFormat,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) {
        let Some(ai) = format.format.kind(ACTION_KIND) else {
            return;
        };
        let skills: Vec<&str> = env.spec.skills.keys().map(String::as_str).collect();
        for (fi, form) in format.format.kinds[ai].forms.iter().enumerate() {
            let src = &format.form_sources[ai][fi];
            let Some(args) = env.spec.skills.get(&form.skill) else {
                let d = self
                    .diag(
                        src.span,
                        format!(
                            "action form `{}` is for skill `{}`, which env `{}` does not have",
                            form.name, form.skill, env.spec.name
                        ),
                    )
                    .with_hint(names_hint(&form.skill, "skills", &skills));
                diags.push(d);
                continue;
            };
            let slots: Vec<_> = form
                .pattern
                .slots()
                .filter(|s| !matches!(s.ty, SlotType::Choice(_)))
                .collect();
            for (arg, ty) in args {
                if !slots.iter().any(|s| &s.name == arg) {
                    let d = self
                        .diag(
                            src.span,
                            format!(
                                "action form `{}` does not write argument `{arg}` of skill `{}`",
                                form.name, form.skill
                            ),
                        )
                        .with_hint(format!("add a slot `{{{arg}:{}}}`", ty.name()));
                    diags.push(d);
                }
            }
            for s in &slots {
                match args.get(&s.name) {
                    None => {
                        let valid: Vec<&str> = args.keys().map(String::as_str).collect();
                        let e = LangError::new(
                            format!(
                                "slot `{}` is not an argument of skill `{}`",
                                s.name, form.skill
                            ),
                            s.span,
                        )
                        .hint(names_hint(&s.name, "arguments", &valid));
                        diags.push(self.lang_diag(src.span, &src.text, e));
                    }
                    Some(want) => {
                        let ok = match (&s.ty, want) {
                            (SlotType::Str | SlotType::Word, _) => true,
                            (SlotType::Int, ArgType::Int) => true,
                            (SlotType::Named(t), w) => {
                                t == w
                                    || *w == ArgType::Str
                                    || (*w == ArgType::Place
                                        && matches!(t, ArgType::Object | ArgType::Location))
                            }
                            _ => false,
                        };
                        if !ok {
                            let e = LangError::new(
                                format!(
                                    "slot `{}` is {} but skill `{}` takes {}",
                                    s.name,
                                    s.ty.describe(),
                                    form.skill,
                                    want.name()
                                ),
                                s.span,
                            )
                            .hint(format!(
                                "write `{{{}:{}}}`",
                                s.name,
                                want.name()
                            ));
                            diags.push(self.lang_diag(src.span, &src.text, e));
                        }
                    }
                }
            }
        }
    }
}

/// Merges a suite variant's changes into a task's YAML: `feedback:` replaced,
/// and with `disturbances: false` the env's disturbances cleared.
fn apply_variant(node: Node, v: &VariantSpec) -> Node {
    let span = node.span;
    let scalar = |s: &str, span| Node {
        value: NodeValue::Scalar(s.to_string()),
        span,
    };
    let mut entries: Vec<(Node, Node)> = vec![];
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
    crate::spec::merge(
        node,
        Node {
            value: NodeValue::Map(entries),
            span,
        },
    )
}
