//! Task specs -> [`CompiledTask`]: env and format loaded and checked against
//! each other, the scene sampler, instruction, goal and flow checked, the
//! flow lowered into the episode graph with a completion matcher per Plan node.

use super::flow::Lowerer;
use super::format::find_word;
use super::names;
use super::scope::{Scope, Want, check_expr};
use super::types::{Names, Ty};
use super::{CompiledEnv, CompiledFormat, Compiler};
use crate::env::Vocab;
use crate::env::scene::{Sampler, fact_shape_ok};
use crate::env::{HUMAN_CHANNEL, channels};
use crate::error::{Diagnostic, Error, Result, names_hint};
use crate::graph::{Graph, Op};
use crate::lang::LangError;
use crate::lang::expr::{self, Expr};
use crate::lang::flow;
use crate::lang::pattern::{Part, SlotType};
use crate::prompt::format::Matcher;
use crate::record::sha256_hex;
use crate::source::{FileId, Span};
use crate::spec::types::{ArgType, HumanSpec, SpecKind, TaskSpec, VariantSpec};
use crate::spec::yaml::{Node, NodeValue};
use crate::spec::{Spanned, de, normalize};
use indexmap::IndexMap;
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
    pub env: CompiledEnv,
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
    /// Per node of `graph`: the completion matcher of Plan nodes.
    pub(crate) plans: Vec<Option<PlanNode>>,
    /// The scripted human.
    pub human: HumanSpec,
    /// Per interjection: the goal it switches to.
    pub interjection_goals: Vec<Option<Expr>>,
    /// Reset parameters for a process env.
    pub env_params: serde_json::Map<String, serde_json::Value>,
    /// Every file it was compiled from, with its SHA-256, in first-read order.
    pub inputs: Vec<(PathBuf, String)>,
}

impl CompiledTask {
    /// The scene of seed `seed`, or an error naming the task and the draw
    /// that failed.
    pub fn scene(&self, seed: u64) -> Result<crate::env::scene::Scene> {
        crate::env::scene::sample(&self.sampler, &self.env.vocab, seed).map_err(|e| {
            Error::run(format!(
                "{}: sampling the scene ({}) failed: {}",
                self.path.display(),
                e.field,
                e.error.message
            ))
        })
    }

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

    /// Compiles a task with a suite variant's changes (feedback channels,
    /// disturbances on or off), noting every file it reads.
    pub fn compile_task_with(
        &mut self,
        path: &Path,
        from: Option<Span>,
        variant: &VariantSpec,
    ) -> Result<CompiledTask> {
        self.loader.track();
        let task = self.compile_task_untracked(path, from, variant);
        let inputs = self.loader.tracked();
        let mut task = task?;
        task.inputs = inputs;
        Ok(task)
    }

    fn compile_task_untracked(
        &mut self,
        path: &Path,
        from: Option<Span>,
        variant: &VariantSpec,
    ) -> Result<CompiledTask> {
        let (file, node, spec) = self.load_task(path, from, variant)?;
        let fpath = self.loader.resolve_spanned(&spec.format);
        let format = self.compile_format(&fpath, Some(spec.format.span))?;
        let epath = self.loader.resolve_spanned(&spec.env);
        let env = self.compile_env(&epath, Some(spec.env.span), node.get("overrides"))?;
        let sha256 = sha256_hex(self.loader.sources.file(file).text.as_bytes());
        let mut diags: Vec<Diagnostic> = vec![];

        let feedback = self.feedback_channels(&spec, &env, &mut diags);
        self.check_segment_name(&node, &["name"], "task", &spec.name, &mut diags);
        self.check_ranges(&node, super::ranges::TASK, &mut diags);
        self.check_actions(&format, &env, &mut diags);
        self.check_names_read_back(&spec, &format, &env, &mut diags);
        self.check_relations(&format, &env, &mut diags);
        let vocab = env.vocab.clone();
        let (sampler, task_names, task_types) = self.sampler(&spec, &vocab, &mut diags);
        if diags.is_empty() {
            self.first_scene(&spec, &sampler, &vocab, &mut diags);
        }
        let mut template_names = task_names.clone();
        if vocab.backend == crate::spec::types::Backend::Process {
            template_names.push("env_task".into());
        }
        self.check_instruction(&spec, &template_names, &mut diags);
        let skills: Vec<String> = env.spec.skills.keys().cloned().collect();
        let world_scope = task_types
            .into_iter()
            .fold(Scope::world(&vocab, skills), |s, (n, t)| s.with(&n, t));
        let goal = self.checked_expr(
            &spec.goal,
            &world_scope,
            Want::Condition("the goal"),
            &mut diags,
        );
        let interjection_goals: Vec<Option<Expr>> = spec
            .human
            .iter()
            .flat_map(|h| h.interjections.iter())
            .map(|i| {
                i.goal.as_ref().and_then(|g| {
                    self.checked_expr(g, &world_scope, Want::Condition("the goal"), &mut diags)
                })
            })
            .collect();
        let flow_scope = world_scope.flow(&format);
        self.check_guards(&format, &flow_scope, &mut diags);
        let graph = self.lower_flow(
            &spec,
            &node,
            &format,
            &env,
            &feedback,
            &flow_scope,
            &mut diags,
        );
        if !diags.is_empty() {
            return Err(Error::spec(diags));
        }
        self.warn_unhandled_stop(&format, &env, &graph);
        let plans = self.plan_matchers(&format, &graph)?;
        let Some(goal) = goal else {
            return Err(Error::spec(vec![
                self.diag(spec.goal.span, "the goal did not compile"),
            ]));
        };
        let templates = self.instruction_template(&spec)?;
        Ok(CompiledTask {
            name: spec.name.clone(),
            path: normalize(path),
            sha256,
            env,
            format,
            feedback,
            sampler,
            instruction: spec.instruction.value.clone(),
            templates,
            goal,
            goal_text: spec.goal.value.clone(),
            max_steps: spec.max_steps,
            graph,
            plans,
            human: spec.human.clone().unwrap_or_default(),
            interjection_goals,
            env_params: spec.env_params.clone(),
            inputs: vec![],
        })
    }

    /// The task's YAML with the variant applied, deserialized.
    fn load_task(
        &mut self,
        path: &Path,
        from: Option<Span>,
        variant: &VariantSpec,
    ) -> Result<(FileId, Node, TaskSpec)> {
        let (file, node) = self.loader.node(path, from)?;
        let node = apply_variant(node, variant);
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
        Ok((file, node, spec))
    }

    /// The feedback channels that are on: each one the backend has, once.
    fn feedback_channels(
        &self,
        spec: &TaskSpec,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) -> Vec<String> {
        let mut valid: Vec<&str> = channels(&env.vocab);
        valid.push(HUMAN_CHANNEL);
        let mut feedback: Vec<String> = vec![];
        for ch in &spec.feedback {
            if !valid.contains(&ch.value.as_str()) {
                diags.push(self.loader.unknown_name(
                    ch.span,
                    "feedback channel",
                    &ch.value,
                    &valid,
                ));
            } else if feedback.contains(&ch.value) {
                diags.push(self.diag(ch.span, format!("channel `{}` is listed twice", ch.value)));
            } else {
                feedback.push(ch.value.clone());
            }
        }
        feedback
    }

    /// An expression parsed and checked in a scope (with diagnostics for
    /// what is wrong); `None` only if it does not parse.
    fn checked_expr(
        &self,
        s: &Spanned<String>,
        scope: &Scope,
        want: Want,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Expr> {
        match expr::parse(&s.value) {
            Ok(e) => {
                for err in check_expr(&e, scope, want) {
                    diags.push(self.lang_diag_s(s, err));
                }
                Some(e)
            }
            Err(e) => {
                diags.push(self.lang_diag_s(s, e));
                None
            }
        }
    }

    /// The scene sampler (draws, start facts, requirement, slots), the
    /// names it defines for the instruction, goal and flow, and their types.
    fn sampler(
        &self,
        spec: &TaskSpec,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) -> (Sampler, Vec<String>, IndexMap<String, Ty>) {
        let mut sampler = Sampler::default();
        let mut scope = Scope::sampler(vocab);
        let mut defined: IndexMap<String, Ty> = IndexMap::new();
        for (name, s) in &spec.scene.draw {
            if let Some(e) = self.checked_expr(s, &scope, Want::Value, diags) {
                for err in names::check_drawn_literals(&e, vocab)
                    .into_iter()
                    .chain(names::check_sample_counts(&e))
                {
                    diags.push(self.lang_diag_s(s, err));
                }
                sampler.draws.push((name.clone(), e));
            }
            let ty = Ty::List(Box::new(Ty::Text(Some(Names::Object))));
            scope = scope.with(name, ty.clone());
            defined.insert(name.clone(), ty);
        }
        // An env predicate in `start` is a condition the start must meet.
        let facts = scope.start_facts();
        for s in &spec.scene.start {
            if let Some(e) = self.checked_expr(s, &facts, Want::Value, diags) {
                if fact_shape_ok(&e, vocab) {
                    sampler.start.push(e);
                } else {
                    diags.push(self.lang_diag_s(s, LangError::new("not a start fact", e.span).hint("a start fact is on(a, b), in(a, b), at(a, location), a fact or predicate of the env, `and` of facts, or `all x in s: fact`")));
                }
            }
        }
        if let Some(r) = &spec.scene.require {
            sampler.require = self.checked_expr(r, &scope, Want::Condition("`require`"), diags);
        }
        for (name, s) in &spec.slots {
            let mut ty = Ty::Any;
            if let Some(e) = self.checked_expr(s, &scope, Want::Value, diags) {
                for err in names::check_sample_counts(&e) {
                    diags.push(self.lang_diag_s(s, err));
                }
                ty = scope.infer(&e, &mut vec![]);
                sampler.slots.push((name.clone(), e));
            }
            scope = scope.with(name, ty.clone());
            defined.insert(name.clone(), ty);
        }
        let names = spec
            .scene
            .draw
            .keys()
            .chain(spec.slots.keys())
            .cloned()
            .collect();
        (sampler, names, defined)
    }

    /// Every name of the env reads back in the format's lines: none holds
    /// the separator of a list slot (`salt, pepper` would come back as two
    /// names) or the text an inline kind begins with (`[success: no` would
    /// end the line's action early).
    fn check_names_read_back(
        &self,
        spec: &TaskSpec,
        format: &CompiledFormat,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) {
        let fmt = &format.format;
        let mut seps: Vec<(String, String, &str)> = vec![];
        let mut marks: Vec<(String, String)> = vec![];
        for k in &fmt.kinds {
            for f in &k.forms {
                for slot in f.pattern.slots() {
                    if let SlotType::List { sep, .. } = &slot.ty
                        && !sep.trim().is_empty()
                    {
                        seps.push((k.name.clone(), slot.name.clone(), sep.as_str()));
                    }
                }
                if k.layout.inline
                    && let Some(Part::Lit(lit)) = f.pattern.parts.first()
                {
                    let lit = lit.trim();
                    if !lit.is_empty() {
                        marks.push((k.name.clone(), lit.to_string()));
                    }
                }
            }
        }
        if seps.is_empty() && marks.is_empty() {
            return;
        }
        let v = &env.vocab;
        let names = v
            .objects
            .keys()
            .chain(v.locations.keys())
            .chain(v.drawers.iter())
            .chain(v.colors.keys());
        let mut found = 0;
        for name in names {
            let why = seps
                .iter()
                .find(|(_, _, sep)| name.contains(*sep))
                .map(|(k, slot, sep)| {
                    format!("holds {sep:?}, the separator of the list `{slot}` of `{k}`: a list of names would read it back as more than one")
                })
                .or_else(|| {
                    marks.iter().find(|(_, m)| name.contains(m.as_str())).map(|(k, m)| {
                        format!("holds {m:?}, which begins the inline `{k}` feedback: a line would read back cut there")
                    })
                });
            if let Some(why) = why {
                found += 1;
                if found <= 5 {
                    diags.push(
                        self.diag(spec.env.span, format!("the env names {name:?}, which {why}"))
                            .with_hint("rename it in the env's vocabulary, or give the format another separator"),
                    );
                }
            }
        }
    }

    /// The scene of seed 0 can be made: a start that rests objects in a
    /// circle, or a `require` no draw meets, is refused here rather than
    /// at run time (other seeds may still fail; those episodes end as
    /// `spec_error`).
    fn first_scene(
        &self,
        spec: &TaskSpec,
        sampler: &Sampler,
        vocab: &std::sync::Arc<Vocab>,
        diags: &mut Vec<Diagnostic>,
    ) {
        if sampler.draws.is_empty() && sampler.start.is_empty() && sampler.require.is_none() {
            return;
        }
        let Err(e) = crate::env::scene::sample(sampler, vocab, 0) else {
            return;
        };
        let at = if let Some(i) = e
            .field
            .strip_prefix("scene.start[")
            .and_then(|r| r.trim_end_matches(']').parse::<usize>().ok())
        {
            spec.scene.start.get(i)
        } else if e.field == "scene.start" {
            spec.scene.start.first()
        } else if e.field == "scene.require" {
            spec.scene.require.as_ref()
        } else if let Some(d) = e.field.strip_prefix("scene.draw.") {
            spec.scene.draw.get(d)
        } else if let Some(d) = e.field.strip_prefix("slots.") {
            spec.slots.get(d)
        } else {
            None
        };
        let msg = format!("the scene of seed 0 cannot be made: {}", e.error.message);
        match at {
            Some(s) => diags.push(
                self.lang_diag_s(s, LangError::new(msg, e.error.span))
                    .with_hint("a check draws seed 0's scene; every seed's must be possible"),
            ),
            None => diags.push(self.diag(spec.goal.span, msg)),
        }
    }

    /// The instruction template uses only the task's draws and slots, and
    /// filters, tests and macros that exist and end.
    fn check_instruction(&self, spec: &TaskSpec, names: &[String], diags: &mut Vec<Diagnostic>) {
        let instruction = &spec.instruction;
        self.check_template(instruction, diags);
        match crate::prompt::template_variables(&instruction.value) {
            Ok(vars) => {
                for v in vars.iter().filter(|v| !names.contains(v)) {
                    let at = find_word(&instruction.value, v).unwrap_or(0);
                    let valid: Vec<&str> = names.iter().map(String::as_str).collect();
                    let e = LangError::new(
                        format!("undefined template variable `{v}`"),
                        (at, at + v.len()),
                    )
                    .hint(names_hint(v, "slots", &valid));
                    diags.push(self.lang_diag_s(instruction, e));
                }
            }
            Err((msg, range)) => {
                let r = range.map(|r| (r.start, r.end)).unwrap_or((0, 0));
                let e = LangError::new(format!("template syntax: {msg}"), r);
                diags.push(self.lang_diag_s(instruction, e));
            }
        }
    }

    /// The instruction template, compiled once.
    fn instruction_template(&self, spec: &TaskSpec) -> Result<minijinja::Environment<'static>> {
        let mut env = crate::prompt::template_env();
        env.add_template_owned("instruction", spec.instruction.value.clone())
            .map_err(|e| {
                Error::spec(vec![
                    self.diag(spec.instruction.span, format!("instruction template: {e}")),
                ])
            })?;
        Ok(env)
    }

    /// Forms' `when` guards see the fields of their kind's events (every
    /// form's slots: a constant form's guard reads the same event data) and
    /// the flow scope, and are conditions.
    fn check_guards(&self, format: &CompiledFormat, scope: &Scope, diags: &mut Vec<Diagnostic>) {
        for (ki, k) in format.format.kinds.iter().enumerate() {
            for (fi, f) in k.forms.iter().enumerate() {
                if let (Some(w), Some(src)) = (&f.when, &format.when_sources[ki][fi]) {
                    let guard = scope.guard(k, fi);
                    for err in check_expr(w, &guard, Want::Condition("`when`")) {
                        diags.push(self.lang_diag_s(src, err));
                    }
                }
            }
        }
    }

    /// The flow (the task's, else the format's) lowered into the episode graph.
    fn lower_flow(
        &self,
        spec: &TaskSpec,
        node: &Node,
        format: &CompiledFormat,
        env: &CompiledEnv,
        feedback: &[String],
        scope: &Scope,
        diags: &mut Vec<Diagnostic>,
    ) -> Graph {
        let Some(src) = spec.flow.as_ref().or(format.flow.as_ref()) else {
            diags.push(
                self.diag(
                    node.span,
                    "this task has no flow, and its format gives none",
                )
                .with_hint("add `flow: |` with the episode's statements"),
            );
            return Graph::default();
        };
        let stmts = match flow::parse(&src.value) {
            Err(e) => {
                diags.push(self.lang_diag_s(src, e));
                return Graph::default();
            }
            Ok(stmts) if stmts.is_empty() => {
                diags.push(
                    self.diag(src.span, "the flow is empty")
                        .with_hint("a flow needs at least `say instruction` and an `end`"),
                );
                return Graph::default();
            }
            Ok(stmts) => stmts,
        };
        let mut l = Lowerer {
            c: self,
            fmt: format,
            env,
            feedback,
            max_steps: spec.max_steps.max(1),
            src,
            map: self.loader.sources.scalar_map(src.span, &src.value),
            scope,
            graph: Graph::default(),
            diags: vec![],
            loops: vec![],
        };
        l.lower(&stmts);
        diags.extend(l.diags);
        l.graph
    }

    /// The planner can write the terminal action (`done`), but no condition
    /// of the flow names it: the episode would go on to its step bound.
    fn warn_unhandled_stop(&mut self, format: &CompiledFormat, env: &CompiledEnv, graph: &Graph) {
        let fmt = &format.format;
        let Some(action) = fmt.roles.action else {
            return;
        };
        let Some(skill) = super::action::terminal_skill(fmt, &env.spec) else {
            return;
        };
        let forms: Vec<&str> = fmt.kinds[action]
            .forms
            .iter()
            .filter(|f| f.skill == skill)
            .map(|f| f.name.as_str())
            .collect();
        let Some(plan) = graph
            .nodes
            .iter()
            .find(|n| matches!(&n.op, Op::Plan { kind, .. } if *kind == action))
        else {
            return;
        };
        if forms.is_empty() {
            return;
        }
        let mut named = false;
        for n in &graph.nodes {
            if let Op::Branch { cond, .. } = &n.op {
                cond.walk(&mut |e| {
                    if let crate::lang::expr::ExprKind::Lit(crate::lang::expr::Lit::Str(s)) =
                        &e.kind
                        && (forms.contains(&s.as_str()) || *s == skill)
                    {
                        named = true;
                    }
                });
            }
        }
        if !named {
            let d = self
                .diag(
                    plan.span,
                    format!(
                        "the planner can write `{skill}` (form `{}`), but no condition of the flow ends the episode on it",
                        forms[0]
                    ),
                )
                .with_hint(format!(
                    "after the plan, add `stop if {}.form == \"{}\"`; without it the episode runs to its step bound",
                    fmt.kinds[action].name, forms[0]
                ));
            self.warn(d);
        }
    }

    /// A completion matcher for every Plan node.
    fn plan_matchers(
        &self,
        format: &CompiledFormat,
        graph: &Graph,
    ) -> Result<Vec<Option<PlanNode>>> {
        let mut plans: Vec<Option<PlanNode>> = vec![None; graph.nodes.len()];
        for (i, n) in graph.nodes.iter().enumerate() {
            if let Op::Plan { kind, suffixes } = &n.op {
                let matcher = format
                    .format
                    .plan_matcher(*kind, suffixes)
                    .map_err(|e| Error::spec(vec![self.diag(n.span, e)]))?;
                plans[i] = Some(PlanNode { matcher });
            }
        }
        Ok(plans)
    }

    /// Each relation's predicate is `on`, `in`, `at` or a predicate of the
    /// env with two parameters (the scene channel evaluates it).
    fn check_relations(
        &self,
        format: &CompiledFormat,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) {
        let builtin = ["on", "in", "at"];
        for (r, span) in format.format.relations.iter().zip(&format.relation_spans) {
            let name = r.predicate.as_str();
            if builtin.contains(&name) {
                continue;
            }
            match env.vocab.predicates.iter().find(|p| p.name == name) {
                Some(p) if p.params.len() == 2 => {}
                Some(p) => diags.push(
                    self.diag(
                        *span,
                        format!(
                            "relation `{name}` relates `a` and `b`, but env `{}` defines it with {} parameter(s)",
                            env.spec.name,
                            p.params.len()
                        ),
                    )
                    .with_hint("a relation's predicate takes two parameters"),
                ),
                None => {
                    let mut valid: Vec<&str> = builtin.to_vec();
                    valid.extend(env.vocab.predicates.iter().filter(|p| p.params.len() == 2).map(|p| p.name.as_str()));
                    diags.push(
                        self.diag(
                            *span,
                            format!("unknown relation predicate `{name}` for env `{}`", env.spec.name),
                        )
                        .with_hint(names_hint(name, "relation predicates", &valid)),
                    );
                }
            }
        }
    }

    /// The format's action forms must express the env's skills with their arguments.
    fn check_actions(
        &self,
        format: &CompiledFormat,
        env: &CompiledEnv,
        diags: &mut Vec<Diagnostic>,
    ) {
        let Some(ai) = format.format.roles.action else {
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
