//! Task specs -> [`CompiledTask`]: env and format loaded and checked against
//! each other, the scene sampler, instruction, goal and flow checked, the
//! flow lowered into the episode graph with a completion matcher per Plan node.
//! This file is the order of the steps; `sampler.rs` checks the scene,
//! `checks.rs` holds the checks of a task against its env and format.

mod checks;
mod prefix;
mod sampler;

use crate::compile::flow::Lowerer;
use crate::compile::scope::{Scope, Want};
use crate::compile::{CompiledEnv, CompiledFormat, Compiler};
use crate::env::scene::Sampler;
use crate::error::{Diagnostic, Error, Result};
use crate::graph::{Graph, Op};
use crate::lang::expr::Expr;
use crate::lang::flow;
use crate::prompt::format::Matcher;
use crate::record::sha256_hex;
use crate::source::{FileId, Span};
use crate::spec::types::{Backend, HumanSpec, NO_PREFIX, SpecKind, TaskSpec, VariantSpec};
use crate::spec::yaml::Node;
use crate::spec::{Spanned, de, normalize};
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
    /// The files a suite variant put in place of the task's.
    pub variant_files: VariantFiles,
}

/// The files a suite variant put in place of the task's, as read.
#[derive(Clone, Debug, Default)]
pub struct VariantFiles {
    /// The format file (`format:`).
    pub format: Option<PathBuf>,
    /// The few-shot prefix file (`prefix:`, not `none`).
    pub prefix: Option<PathBuf>,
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

    /// The task's env on a scene of seed `seed`, with the task's env
    /// parameters (an env that cannot start says so in `failure()`).
    pub fn open_env(
        &self,
        scene: &crate::env::scene::Scene,
        seed: u64,
    ) -> Box<dyn crate::env::Environment> {
        crate::env::open(
            &self.env.spec,
            self.env.vocab.clone(),
            scene,
            seed,
            &self.env_params,
        )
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
        let mut variant_files = VariantFiles::default();
        let format = match &variant.format {
            Some(f) => {
                let p = self.variant_file(variant, f);
                variant_files.format = Some(p.clone());
                self.compile_format(&p, self.variant_span(variant, f))?
            }
            None => {
                let fpath = self.loader.resolve_spanned(&spec.format);
                self.compile_format(&fpath, Some(spec.format.span))?
            }
        };
        let format = self.variant_prefix_file(format, variant, &mut variant_files)?;
        let epath = self.loader.resolve_spanned(&spec.env);
        let env = self.compile_env(&epath, Some(spec.env.span), node.get("overrides"))?;
        let sha256 = sha256_hex(self.loader.sources.file(file).text.as_bytes());
        let mut diags: Vec<Diagnostic> = vec![];
        self.check_variant_env_params(variant, &env, &node, &mut diags);

        let feedback = self.feedback_channels(&spec, &env, &mut diags);
        self.check_segment_name(&node, &["name"], "task", &spec.name, &mut diags);
        self.check_ranges(&node, crate::compile::ranges::TASK, &mut diags);
        self.check_actions(&format, &env, &mut diags);
        self.check_prefix_kinds(&format, &env, &mut diags);
        self.check_names_read_back(&spec, &format, &env, &mut diags);
        self.check_relations(&format, &env, &mut diags);
        let vocab = env.vocab.clone();
        let (mut sampler, task_names, task_types) = self.sampler(&spec, &vocab, &mut diags);
        let sampler_ok = diags.is_empty();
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
        sampler.unsolved = self.unsolved(&spec, &node, &vocab, goal.as_ref(), &mut diags);
        if sampler_ok {
            self.first_scene(&spec, &sampler, &vocab, &mut diags);
        }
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
        let graph = match self.flow_statements(&spec, &node, &format, &mut diags) {
            None => Graph::default(),
            Some((src, stmts)) => {
                let mut l = Lowerer {
                    c: self,
                    fmt: &format,
                    env: &env,
                    feedback: &feedback,
                    max_steps: spec.max_steps.max(1),
                    src,
                    map: self.loader.sources.scalar_map(src.span, &src.value),
                    scope: &flow_scope,
                    graph: Graph::default(),
                    diags: vec![],
                    loops: vec![],
                };
                l.lower(&stmts);
                diags.extend(l.diags);
                l.graph
            }
        };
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
        let format = self.variant_prefix(format, &env, &feedback, variant)?;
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
            variant_files,
        })
    }

    /// A variant's file path: relative to the suite that wrote it, or as
    /// a recording gives it.
    fn variant_file(&self, variant: &VariantSpec, f: &Spanned<String>) -> PathBuf {
        match &variant.written_in {
            Some(suite) => {
                let dir = suite.parent().unwrap_or(Path::new(""));
                normalize(&dir.join(&f.value))
            }
            None => normalize(Path::new(&f.value)),
        }
    }

    /// Where the variant wrote a path, when this compiler read that suite
    /// (a variant handed to another compiler, or a recording's, has no
    /// place here to point at).
    fn variant_span(&self, variant: &VariantSpec, f: &Spanned<String>) -> Option<Span> {
        let suite = variant.written_in.as_ref()?;
        self.loader
            .sources
            .get(f.span.file)
            .filter(|file| file.path == *suite)
            .map(|_| f.span)
    }

    /// The format with the variant's `prefix:` in place of its own: a file
    /// that must parse in the format, or `none`.
    fn variant_prefix_file(
        &mut self,
        format: Arc<CompiledFormat>,
        variant: &VariantSpec,
        files: &mut VariantFiles,
    ) -> Result<Arc<CompiledFormat>> {
        let Some(p) = &variant.prefix else {
            return Ok(format);
        };
        let mut f = (*format).clone();
        if p.value == NO_PREFIX {
            f.format.prefix = String::new();
            f.prefix_file = None;
            return Ok(Arc::new(f));
        }
        let path = self.variant_file(variant, p);
        let id = self
            .loader
            .read_text(&path, self.variant_span(variant, p))?;
        files.prefix = Some(path);
        self.check_prefix_parses(&f.format, id)?;
        f.format.prefix = self.loader.sources.file(id).text.clone();
        f.prefix_file = Some(id);
        Ok(Arc::new(f))
    }

    /// A variant's `env_params` are reset parameters of a process env: any
    /// other env has none.
    fn check_variant_env_params(
        &self,
        variant: &VariantSpec,
        env: &CompiledEnv,
        task: &Node,
        diags: &mut Vec<Diagnostic>,
    ) {
        if variant.env_params.is_none() || env.vocab.backend == Backend::Process {
            return;
        }
        let span = variant
            .node
            .as_ref()
            .and_then(|n| crate::compile::key_at(n, &["env_params"]))
            .filter(|k| self.loader.sources.get(k.span.file).is_some())
            .map_or(task.span, |k| k.span);
        diags.push(
            self.diag(
                span,
                format!(
                    "`env_params` are the reset parameters of a process env; the env `{}` is a {} env and has none",
                    env.spec.name,
                    env.spec.backend.name()
                ),
            )
            .with_hint(
                "a variant changes a symbolic or tabletop env's rates and noise with `overrides: {policy: ..., perception: ...}`",
            ),
        );
    }

    /// The format with the prefix a variant's feedback shows
    /// ([`prefix::for_feedback`]); a task file's own feedback keeps the
    /// prefix as written.
    fn variant_prefix(
        &self,
        format: Arc<CompiledFormat>,
        env: &CompiledEnv,
        feedback: &[String],
        variant: &VariantSpec,
    ) -> Result<Arc<CompiledFormat>> {
        let Some(channels) = &variant.feedback else {
            return Ok(format);
        };
        if variant.prefix.is_some() {
            // The variant's own prefix, as written.
            return Ok(format);
        }
        let text = prefix::for_feedback(&format.format, &env.vocab, feedback).map_err(|e| {
            let what = format!(
                "the few-shot prefix of {} without the channels this variant turns off does not render: {e}",
                format.path.display()
            );
            match channels.first() {
                Some(c) => Error::spec(vec![self.diag(c.span, what)]),
                None => Error::input(what),
            }
        })?;
        if text == format.format.prefix {
            return Ok(format);
        }
        let mut f = (*format).clone();
        f.format.prefix = text;
        Ok(Arc::new(f))
    }

    /// The task's YAML with the variant applied, deserialized.
    fn load_task(
        &mut self,
        path: &Path,
        from: Option<Span>,
        variant: &VariantSpec,
    ) -> Result<(FileId, Node, TaskSpec)> {
        let (file, node) = self.loader.node(path, from)?;
        let node = crate::spec::apply_variant(node, variant);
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

    /// The flow's source (the task's, else the format's) and its
    /// statements, parsed; `None` with a diagnostic if there are none.
    fn flow_statements<'s>(
        &self,
        spec: &'s TaskSpec,
        node: &Node,
        format: &'s CompiledFormat,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<(&'s Spanned<String>, Vec<flow::Stmt>)> {
        let Some(src) = spec.flow.as_ref().or(format.flow.as_ref()) else {
            diags.push(
                self.diag(
                    node.span,
                    "this task has no flow, and its format gives none",
                )
                .with_hint("add `flow: |` with the episode's statements"),
            );
            return None;
        };
        match flow::parse(&src.value) {
            Err(e) => {
                diags.push(self.lang_diag_s(src, e));
                None
            }
            Ok(stmts) if stmts.is_empty() => {
                diags.push(
                    self.diag(src.span, "the flow is empty")
                        .with_hint("a flow needs at least `say instruction` and an `end`"),
                );
                None
            }
            Ok(stmts) => Some((src, stmts)),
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
}
