//! The episode interpreter: walks a compiled task's graph, rendering prompts,
//! producing events and keeping the world state.

use crate::compile::CompiledTask;
use crate::env::scene::{self, Scene};
use crate::env::world::{Memory, World, object_fields};
use crate::error::{Error, Result};
use crate::graph::Op;
use crate::lang::eval::{self, Scope, Value};
use crate::prompt::format::{ACTION_KIND, TextBuilder};
use crate::prompt::pattern::Data;
use crate::transcript::record::Event;
use indexmap::IndexMap;

/// One episode in progress.
pub struct Episode<'t> {
    /// The task.
    pub task: &'t CompiledTask,
    /// The seed.
    pub seed: u64,
    /// The sampled scene.
    pub scene: Scene,
    /// The world state.
    pub world: World,
    /// The rendered instruction.
    pub instruction: String,
    /// Events so far.
    pub events: Vec<Event>,
    /// The episode's text so far.
    pub text: TextBuilder<'t>,
    /// The current step.
    pub step: u32,
    /// The node to run next.
    pub node: usize,
    memory: Memory,
    loops: Vec<u32>,
    prev: Option<usize>,
}

impl<'t> Episode<'t> {
    /// Samples the scene and sets up the episode at the graph's entry.
    pub fn new(task: &'t CompiledTask, seed: u64) -> Result<Episode<'t>> {
        let scene = scene::sample(&task.sampler, &task.env.vocab, seed).map_err(|e| {
            Error::run(format!(
                "{}: sampling the scene ({}) failed: {}",
                task.path.display(),
                e.field,
                e.error.message
            ))
        })?;
        let world = scene.world(task.env.vocab.clone());
        let ctx: IndexMap<String, minijinja::Value> = scene
            .names
            .iter()
            .map(|(k, v)| (k.clone(), to_jinja(v)))
            .collect();
        let instruction = crate::prompt::render_template(
            &task.instruction,
            minijinja::Value::from(minijinja::value::Serde(&ctx)),
        )
        .map_err(|e| {
            Error::run(format!(
                "{}: rendering the instruction failed: {e}",
                task.path.display()
            ))
        })?;
        Ok(Episode {
            task,
            seed,
            scene,
            world,
            instruction,
            events: vec![],
            text: TextBuilder::new(&task.format.format),
            step: 0,
            node: 0,
            memory: Memory::default(),
            loops: vec![0; task.graph.nodes.len()],
            prev: None,
        })
    }

    /// Evaluates an expression in the episode's scope.
    pub fn eval(&mut self, e: &crate::lang::expr::Expr) -> Result<Value> {
        let mut scope = EpisodeScope {
            world: &mut self.world,
            events: &self.events,
            step: self.step,
            task: self.task,
        };
        eval::eval(e, &mut scope).map_err(|err| {
            Error::run(format!(
                "evaluating `{}`: {}",
                snippet(e, self.task),
                err.message
            ))
        })
    }

    /// Appends an event and its text.
    pub fn record(&mut self, mut ev: Event) -> Result<()> {
        let fmt = &self.task.format.format;
        ev.text = fmt.event_text(&ev).map_err(Error::run)?;
        self.text.push(&ev).map_err(Error::run)?;
        self.events.push(ev);
        Ok(())
    }

    /// Builds the event of a system-rendered kind, choosing the first form whose guard holds.
    pub fn system_event(&mut self, kind: usize, data: Data) -> Result<Event> {
        let k = &self.task.format.format.kinds[kind];
        let mut form = None;
        for (i, f) in k.forms.iter().enumerate() {
            let ok = match &f.when {
                None => true,
                Some(w) => {
                    let mut scope = EpisodeScope {
                        world: &mut self.world,
                        events: &self.events,
                        step: self.step,
                        task: self.task,
                    };
                    let locals: Vec<(String, Value)> = data
                        .iter()
                        .map(|(k, v)| (k.clone(), Value::from_json(v)))
                        .collect();
                    eval::eval_with(w, &mut scope, &locals)
                        .map_err(|e| {
                            Error::run(format!("kind `{}`: `when`: {}", k.name, e.message))
                        })?
                        .truthy()
                }
            };
            if ok {
                form = Some(i);
                break;
            }
        }
        Ok(Event {
            step: self.step,
            node: Some(self.task.graph.nodes[self.node].id.clone()),
            kind: k.name.clone(),
            form: match form {
                Some(i) if !k.single => Some(k.forms[i].name.clone()),
                _ => None,
            },
            silent: form.is_none(),
            data,
            ..Event::default()
        })
    }

    /// Perception: the fields of a feedback event on a channel now.
    pub fn observe(&mut self, channel: &str) -> Result<Data> {
        let mut data = Data::new();
        match (self.task.env.vocab.backend, channel) {
            (crate::spec::types::Backend::Tabletop, "objects") => {
                let (visible, occluded) = self.memory.observe(self.world.uncovered());
                data = object_fields(&self.world, &visible, &occluded);
            }
            (crate::spec::types::Backend::Kitchen, "scene") => {
                data.insert("seen".into(), self.world.at_robot().into());
            }
            (_, "scene") => {
                data.insert("done".into(), Vec::<String>::new().into());
            }
            (_, other) => {
                return Err(Error::run(format!(
                    "channel `{other}` needs an executed action (the runtime that executes actions comes with `monologue run`)"
                )));
            }
        }
        Ok(data)
    }

    /// Runs system nodes until a Plan node (returned) or the end (None).
    pub fn advance_to_plan(&mut self) -> Result<Option<usize>> {
        let graph = &self.task.graph;
        loop {
            let i = self.node;
            let node = &graph.nodes[i];
            let from = self.prev;
            self.prev = Some(i);
            match &node.op {
                Op::Plan { .. } => {
                    self.prev = from;
                    return Ok(Some(i));
                }
                Op::End { .. } => return Ok(None),
                Op::Say { kind } => {
                    let mut data = Data::new();
                    if self.task.format.format.kinds[*kind].name == "instruction" {
                        data.insert("instruction".into(), self.instruction.clone().into());
                    }
                    let ev = self.system_event(*kind, data)?;
                    self.record(ev)?;
                    self.node = node.next[0];
                }
                Op::Feedback { channel, kind } => {
                    let data = self.observe(channel)?;
                    let ev = self.system_event(*kind, data)?;
                    self.record(ev)?;
                    self.node = node.next[0];
                }
                Op::Branch { cond, .. } => {
                    let v = self.eval(cond)?;
                    self.node = node.next[if v.truthy() { 0 } else { 1 }];
                }
                Op::Loop { bound } => {
                    // A back edge comes from a later node (node ids follow flow order).
                    if from.is_none_or(|p| p < i) {
                        self.loops[i] = 0;
                    }
                    self.loops[i] += 1;
                    if self.is_outer_loop(i) {
                        self.step = self.loops[i].min(*bound);
                    }
                    self.node = node.next[if self.loops[i] <= *bound { 0 } else { 1 }];
                }
                Op::Act | Op::AskHuman { .. } | Op::ListenHuman { .. } => {
                    return Err(Error::run(format!(
                        "node {} ({}) needs the runtime (monologue run)",
                        node.id, node.label
                    )));
                }
            }
        }
    }

    fn is_outer_loop(&self, i: usize) -> bool {
        !self.task.graph.nodes[..i]
            .iter()
            .any(|n| matches!(n.op, Op::Loop { .. }))
    }

    /// The prompt for the Plan node `node`: prefix, the episode so far, and the cue.
    pub fn prompt(&self, node: usize) -> Result<String> {
        let Op::Plan { kind, .. } = &self.task.graph.nodes[node].op else {
            return Err(Error::run("prompt() needs a Plan node"));
        };
        let fmt = &self.task.format.format;
        let k = &fmt.kinds[*kind];
        let step = if k.name == ACTION_KIND {
            self.step.max(1)
        } else {
            self.step
        };
        let mut data = Data::new();
        data.insert("step".into(), step.into());
        let cue = format!(
            "{}{}",
            self.text.join_for(k.layout, None),
            fmt.cue_text(*kind, &data).map_err(Error::run)?
        );
        let separator = match &fmt.separator {
            Some(sep) if !ends_with_line(&fmt.prefix, sep) => format!("{sep}\n"),
            _ => String::new(),
        };
        let ctx = minijinja::context! {
            prefix => fmt.prefix.as_str(),
            separator => separator,
            history => self.text.text.as_str(),
            cue => cue,
            instruction => self.instruction.as_str(),
            step => step,
            format => fmt.name.as_str(),
        };
        crate::prompt::render_template(&fmt.prompt, ctx)
            .map_err(|e| Error::run(format!("rendering the prompt: {e}")))
    }
}

fn ends_with_line(text: &str, line: &str) -> bool {
    text.strip_suffix('\n')
        .is_some_and(|t| t == line || t.ends_with(&format!("\n{line}")))
}

fn snippet(e: &crate::lang::expr::Expr, task: &CompiledTask) -> String {
    let _ = task;
    format!("{:?}", e.kind).chars().take(60).collect()
}

/// Converts a value for templates (objects and locations become their names).
pub fn to_jinja(v: &Value) -> minijinja::Value {
    minijinja::Value::from(minijinja::value::Serde(v.to_json()))
}

/// The expression scope of a running episode.
pub struct EpisodeScope<'a> {
    /// The world.
    pub world: &'a mut World,
    /// Events so far.
    pub events: &'a [Event],
    /// The current step.
    pub step: u32,
    /// The task.
    pub task: &'a CompiledTask,
}

impl EpisodeScope<'_> {
    fn event_record(&self, kind: &str) -> Option<Value> {
        let ev = self
            .events
            .iter()
            .rev()
            .take_while(|e| e.step == self.step)
            .find(|e| e.kind == kind)?;
        let mut r: IndexMap<String, Value> = ev
            .data
            .iter()
            .map(|(k, v)| (k.clone(), Value::from_json(v)))
            .collect();
        r.insert(
            "form".into(),
            ev.form.clone().map(Value::Str).unwrap_or(Value::None),
        );
        r.insert("step".into(), Value::Int(ev.step as i64));
        if kind == ACTION_KIND {
            let fmt = &self.task.format.format;
            let skill = fmt
                .kind(kind)
                .and_then(|k| {
                    fmt.kinds[k]
                        .forms
                        .iter()
                        .find(|f| Some(&f.name) == ev.form.as_ref())
                })
                .map(|f| Value::Str(f.skill.clone()))
                .unwrap_or(Value::None);
            r.insert("skill".into(), skill);
        }
        Some(Value::Record(r))
    }
}

impl Scope for EpisodeScope<'_> {
    fn var(&self, name: &str) -> Option<Value> {
        match name {
            "step" => return Some(Value::Int(self.step as i64)),
            "max_steps" => return Some(Value::Int(self.task.max_steps as i64)),
            "channels" => {
                let mut r = IndexMap::new();
                for c in crate::env::channels(self.task.env.vocab.backend) {
                    r.insert(
                        c.to_string(),
                        Value::Bool(self.task.feedback.iter().any(|f| f == c)),
                    );
                }
                r.insert(
                    "human".into(),
                    Value::Bool(self.task.feedback.iter().any(|f| f == "human")),
                );
                return Some(Value::Record(r));
            }
            _ => {}
        }
        if self.task.format.format.kind(name).is_some() || name == "act" {
            return Some(self.event_record(name).unwrap_or(Value::None));
        }
        self.world.var(name)
    }

    fn call(&mut self, name: &str, args: &[Value]) -> Option<Result<Value, String>> {
        if name == "goal" && args.is_empty() {
            let goal = self.task.goal.clone();
            return Some(eval::eval(&goal, self.world).map_err(|e| e.message));
        }
        self.world.call(name, args)
    }
}

/// The exact prompt of the first planning step of a task at a seed.
pub fn first_prompt(task: &CompiledTask, seed: u64) -> Result<String> {
    let mut ep = Episode::new(task, seed)?;
    match ep.advance_to_plan()? {
        Some(node) => ep.prompt(node),
        None => Err(Error::input(format!(
            "{}: the flow ends before the planner is asked anything",
            task.path.display()
        ))),
    }
}
