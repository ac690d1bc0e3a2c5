//! The episode interpreter: walks a compiled task's graph. At a Plan node it
//! renders the prompt, asks the planner and parses the completion with the
//! node's patterns (an unparseable one becomes an `invalid` event and is
//! re-asked per the format's policy); Act sends the typed action to the
//! environment; Feedback turns the world into events through perception and
//! the format. Every event goes to a [`sink::Sink`] as it is made, and every
//! episode ends with a recorded reason.

mod explain;
pub mod human;
mod plan;
mod scope;
pub mod sink;

use crate::cancel::interrupted;
use crate::compile::CompiledTask;
use crate::env::scene::Scene;
use crate::env::{ActResult, Environment, ObserveContext};
use crate::error::{Error, Result};
use crate::graph::{EndReason, Op};
use crate::lang::evaluator::{self, Value};
use crate::lang::expr::Expr;
use crate::prompt::format::TextBuilder;
use crate::prompt::pattern::Data;
use crate::record::{ACT, Event, FileRef, Header, Outcome, SCHEMA, sha256_hex};
use human::Human;
use indexmap::IndexMap;
use scope::EpisodeScope;
use serde_json::Value as Json;
use sink::Sink;
use std::time::Instant;

/// Makes an episode's environment from its scene.
pub type EnvMaker<'a> = Box<dyn FnOnce(&Scene) -> Box<dyn Environment> + 'a>;

/// One episode in progress. Its text is always the rendering of its visible
/// events, and `node` always indexes the task's graph.
struct Episode<'t> {
    task: &'t CompiledTask,
    scene: Scene,
    env: Box<dyn Environment>,
    instruction: String,
    /// Why the instruction could not be rendered from the start's names
    /// (the episode ends at once, recorded with why).
    instruction_error: Option<String>,
    events: Vec<Event>,
    text: TextBuilder<'t>,
    step: u32,
    node: usize,
    /// The node run before `node` (to tell a loop's re-entry from its iteration).
    prev: Option<usize>,
    /// The goal now (a human may change it).
    goal: Expr,
    /// The goal's source text.
    goal_text: String,
    last_act: Option<ActResult>,
    /// Per node: iterations of the loop it heads.
    loops: Vec<u32>,
    stats: Stats,
}

/// How a run of nodes stopped.
enum Stop {
    /// At a Plan node.
    Plan(usize),
    /// The episode ended.
    End(EndReason, Option<String>),
}

/// What one system node did: go on along edge `next[i]`, or end the episode.
enum Step {
    Next(usize),
    End(EndReason, Option<String>),
}

/// Counters of one episode.
#[derive(Clone, Copy, Debug, Default)]
struct Stats {
    calls: u32,
    cache_hits: u32,
}

impl<'t> Episode<'t> {
    /// Samples the scene, opens the env (the task's backend unless `make_env`
    /// makes another, as replays do) and sets up at the graph's entry.
    fn new(
        task: &'t CompiledTask,
        seed: u64,
        make_env: Option<EnvMaker<'_>>,
    ) -> Result<Episode<'t>> {
        let scene = task.scene(seed)?;
        let env = match make_env {
            Some(make) => make(&scene),
            None => task.open_env(&scene, seed),
        };
        // An env that could not start, or a start the instruction cannot be
        // made from, still makes an episode: it ends at once.
        let (instruction, instruction_error) = match env.failure() {
            Some(_) => (String::new(), None),
            None => match render_instruction(task, &env.world().names) {
                Ok(text) => (text, None),
                Err(e) => (String::new(), Some(e.message().to_string())),
            },
        };
        Ok(Episode {
            task,
            scene,
            env,
            instruction,
            instruction_error,
            events: vec![],
            text: TextBuilder::new(&task.format.format),
            step: 0,
            node: 0,
            prev: None,
            goal: task.goal.clone(),
            goal_text: task.goal_text.clone(),
            last_act: None,
            loops: vec![0; task.graph.nodes.len()],
            stats: Stats::default(),
        })
    }

    fn scope(&mut self) -> EpisodeScope<'_> {
        EpisodeScope {
            world: self.env.world_mut(),
            events: &self.events,
            step: self.step,
            task: self.task,
            goal: &self.goal,
        }
    }

    /// Evaluates an expression in the episode's scope.
    fn eval(&mut self, e: &Expr) -> Result<Value> {
        evaluator::eval(e, &mut self.scope())
            .map_err(|err| Error::run(format!("evaluating a condition: {}", err.message)))
    }

    /// Does the goal hold now? An evaluation that fails (a predicate past
    /// its bounds) is the spec's error, never a false goal.
    fn goal_holds(&mut self) -> std::result::Result<bool, String> {
        let goal = self.goal.clone();
        evaluator::eval(&goal, self.env.world_mut())
            .map(|v| v.truthy())
            .map_err(|e| format!("evaluating the goal: {}", e.message))
    }

    /// Renders an event, appends it, and passes it to the sink with the text it added.
    fn record(&mut self, mut ev: Event, sink: &mut dyn Sink) -> Result<()> {
        let fmt = &self.task.format.format;
        ev.text = fmt.event_text(&ev).map_err(Error::run)?;
        let before = self.text.text.len();
        if !ev.silent && ev.kind != ACT {
            self.text.push_text(fmt.event_layout(&ev), &ev.text, ev.gap);
        }
        sink.event(&ev, &self.text.text[before..])?;
        self.events.push(ev);
        Ok(())
    }

    /// A new event of `kind` at the current step and node.
    fn event(&self, kind: &str) -> Event {
        Event {
            step: self.step,
            node: Some(self.task.graph.nodes[self.node].id.clone()),
            kind: kind.to_string(),
            ..Event::default()
        }
    }

    /// The event of a system-rendered kind, with the first form whose guard holds (none: silent).
    fn system_event(&mut self, kind: usize, data: Data) -> Result<Event> {
        let k = &self.task.format.format.kinds[kind];
        let mut form = None;
        for (i, f) in k.forms.iter().enumerate() {
            let holds = match &f.when {
                None => true,
                Some(w) => {
                    let locals: Vec<(String, Value)> = data
                        .iter()
                        .map(|(k, v)| (k.clone(), Value::from_json(v)))
                        .collect();
                    evaluator::eval_with(w, &mut self.scope(), &locals)
                        .map_err(|e| {
                            Error::run(format!("kind `{}`: `when`: {}", k.name, e.message))
                        })?
                        .truthy()
                }
            };
            if holds {
                form = Some(i);
                break;
            }
        }
        let mut ev = self.event(&k.name);
        ev.form = match form {
            Some(i) if !k.single => Some(k.forms[i].name.clone()),
            _ => None,
        };
        ev.silent = form.is_none();
        ev.data = data;
        Ok(ev)
    }

    /// Records a system event of `kind` with `data`.
    fn say_event(&mut self, kind: usize, data: Data, sink: &mut dyn Sink) -> Result<()> {
        let ev = self.system_event(kind, data)?;
        self.record(ev, sink)
    }

    /// The planner's sub-goals, parsed with the format's relation patterns.
    fn goals(&self) -> Vec<crate::env::SubGoal> {
        self.task.format.format.subgoals(&self.events)
    }

    /// Runs system nodes until a Plan node or the end.
    fn advance(&mut self, human: &mut dyn Human, sink: &mut dyn Sink) -> Result<Stop> {
        loop {
            if interrupted() {
                let why = Some("interrupted by the user".into());
                return Ok(Stop::End(EndReason::Interrupted, why));
            }
            let i = self.node;
            let step = match &self.task.graph.nodes[i].op {
                Op::Plan { .. } => return Ok(Stop::Plan(i)),
                Op::End { reason } => return Ok(Stop::End(*reason, None)),
                Op::Say { kind } => self.say(*kind, sink)?,
                Op::Feedback { channel, kind } => self.feedback(channel, *kind, sink)?,
                Op::Act => self.act(sink)?,
                Op::AskHuman { kind } => self.ask_human(*kind, human, sink)?,
                Op::ListenHuman { kind } => self.listen_human(*kind, human, sink)?,
                Op::Branch { cond, .. } => self.branch(&cond.clone()),
                Op::Loop { bound } => self.loop_head(i, *bound),
            };
            match step {
                Step::Next(edge) => self.go(edge),
                Step::End(reason, detail) => return Ok(Stop::End(reason, detail)),
            }
        }
    }

    /// Moves along edge `edge` of the current node.
    fn go(&mut self, edge: usize) {
        let i = self.node;
        self.prev = Some(i);
        self.node = self.task.graph.nodes[i].next[edge];
    }

    /// `say KIND`: the instruction kind gets the instruction, others nothing.
    fn say(&mut self, kind: usize, sink: &mut dyn Sink) -> Result<Step> {
        let mut data = Data::new();
        if self.task.format.format.roles.instruction == Some(kind) {
            data.insert("instruction".into(), self.instruction.clone().into());
        }
        self.say_event(kind, data, sink)?;
        Ok(Step::Next(0))
    }

    /// `feedback CHANNEL`: what perception reports now.
    fn feedback(&mut self, channel: &str, kind: usize, sink: &mut dyn Sink) -> Result<Step> {
        let ctx = ObserveContext {
            last: self.last_act.clone(),
            goals: self.goals(),
        };
        match self.env.observe(channel, &ctx) {
            Ok(data) => {
                self.say_event(kind, data, sink)?;
                Ok(Step::Next(0))
            }
            Err(e) => Ok(Step::End(EndReason::EnvError, Some(e.to_string()))),
        }
    }

    /// `act`: executes this step's planned action and records what it did.
    fn act(&mut self, sink: &mut dyn Sink) -> Result<Step> {
        let fmt = &self.task.format.format;
        let planned = self
            .events
            .iter()
            .rev()
            .take_while(|e| e.step == self.step)
            .find(|e| fmt.is(fmt.roles.action, &e.kind));
        let Some(action) = planned.and_then(|e| self.task.action_of(e)) else {
            let why = format!("`act` at step {} has no planned action", self.step);
            return Ok(Step::End(EndReason::EnvError, Some(why)));
        };
        let result = match self.env.execute(&action) {
            Ok(r) => r,
            Err(e) => return Ok(Step::End(EndReason::EnvError, Some(e.to_string()))),
        };
        let mut ev = self.event(ACT);
        ev.silent = true;
        ev.data.insert("skill".into(), action.skill.clone().into());
        for (k, v) in &action.args {
            ev.data.insert(k.clone(), v.clone().into());
        }
        if let Ok(Json::Object(r)) = serde_json::to_value(&result) {
            ev.data.extend(r);
        }
        self.last_act = Some(result);
        self.record(ev, sink)?;
        Ok(Step::Next(0))
    }

    /// `ask human`: the human answers the last question the planner asked.
    fn ask_human(
        &mut self,
        kind: usize,
        human: &mut dyn Human,
        sink: &mut dyn Sink,
    ) -> Result<Step> {
        let fmt = &self.task.format.format;
        let question = self
            .events
            .iter()
            .rev()
            .find(|e| fmt.is(fmt.roles.question, &e.kind))
            .and_then(|e| e.data.get("question"))
            .and_then(|q| q.as_str())
            .unwrap_or("")
            .to_string();
        let answer = human.answer(&question)?;
        let mut data = Data::new();
        data.insert("answer".into(), answer.into());
        self.say_event(kind, data, sink)?;
        Ok(Step::Next(0))
    }

    /// `listen human`: the human may remark, and may change the goal.
    fn listen_human(
        &mut self,
        kind: usize,
        human: &mut dyn Human,
        sink: &mut dyn Sink,
    ) -> Result<Step> {
        if let Some(r) = human.remark(self.step)? {
            if let Some((g, text)) = r.goal.and_then(|k| {
                let g = self.task.interjection_goals.get(k)?.clone()?;
                let text = self.task.human.interjections.get(k)?.goal.as_ref()?;
                Some((g, text.value.clone()))
            }) {
                self.goal = g;
                self.goal_text = text;
            }
            let mut data = Data::new();
            data.insert("utterance".into(), r.say.into());
            self.say_event(kind, data, sink)?;
        }
        Ok(Step::Next(0))
    }

    /// A two-way branch on a condition.
    fn branch(&mut self, cond: &Expr) -> Step {
        match self.eval(cond) {
            Ok(v) => Step::Next(if v.truthy() { 0 } else { 1 }),
            Err(e) => Step::End(EndReason::SpecError, Some(e.message().to_string())),
        }
    }

    /// A counted loop head: into the body while under the bound. The
    /// outermost loop's iteration is the step.
    fn loop_head(&mut self, i: usize, bound: u32) -> Step {
        // A back edge comes from a later node (node ids follow flow order).
        if self.prev.is_none_or(|p| p < i) {
            self.loops[i] = 0;
        }
        self.loops[i] += 1;
        let within = self.loops[i] <= bound;
        if within && self.is_outer_loop(i) {
            self.step = self.loops[i];
        }
        Step::Next(if within { 0 } else { 1 })
    }

    fn is_outer_loop(&self, i: usize) -> bool {
        !self.task.graph.nodes[..i]
            .iter()
            .any(|n| matches!(n.op, Op::Loop { .. }))
    }
}

/// The task's instruction rendered with the world's names: the scene's
/// draws and slots, and what the env said at the start (`env_task`).
fn render_instruction(task: &CompiledTask, names: &IndexMap<String, Value>) -> Result<String> {
    let ctx: IndexMap<String, minijinja::Value> = names
        .iter()
        .map(|(k, v)| (k.clone(), to_jinja(v)))
        .collect();
    task.render_instruction(minijinja::Value::from(minijinja::value::Serde(&ctx)))
        .map_err(|e| {
            Error::run(format!(
                "{}: rendering the instruction failed: {e}",
                task.path.display()
            ))
        })
}

/// Converts a value for templates (objects and locations become their names).
pub fn to_jinja(v: &Value) -> minijinja::Value {
    minijinja::Value::from(minijinja::value::Serde(v.to_json()))
}

/// The outcome of an episode that ended before its first step.
fn unstarted(reason: EndReason, why: &str, started: Instant) -> Outcome {
    Outcome {
        success: false,
        reward: 0.0,
        steps: 0,
        reason,
        detail: Some(why.to_string()),
        planner_calls: 0,
        cache_hits: 0,
        wall_ms: started.elapsed().as_secs_f64() * 1000.0,
        goal: vec![],
    }
}

/// The header of a run transcript (no scene when none could be drawn).
pub fn header(task: &CompiledTask, seed: u64, planner: Json, scene: Option<&Scene>) -> Header {
    Header {
        schema: SCHEMA,
        monologue: env!("CARGO_PKG_VERSION").to_string(),
        format: task.format.format.name.clone(),
        task: Some(FileRef {
            path: task.path.display().to_string(),
            sha256: task.sha256.clone(),
        }),
        seed: Some(seed),
        planner: Some(planner),
        feedback: task.feedback.clone(),
        variant: None,
        prefix_sha256: Some(sha256_hex(task.format.format.prefix.as_bytes())),
        scene: scene.and_then(|s| serde_json::to_value(s).ok()),
        facts: None,
        source: None,
        inputs: task
            .inputs
            .iter()
            .map(|(p, h)| FileRef {
                path: p.display().to_string(),
                sha256: h.clone(),
            })
            .collect(),
    }
}

/// Runs one episode, passing every record to `sink` as it is made.
pub fn run_episode(
    task: &CompiledTask,
    seed: u64,
    planner: &mut dyn crate::planner::Planner,
    planner_record: Json,
    human: &mut dyn Human,
    sink: &mut dyn Sink,
) -> Result<Outcome> {
    let setup = Setup {
        planner_record,
        variant: None,
        env: None,
    };
    run_episode_with(task, seed, planner, human, sink, setup)
}

/// What an episode records about how it was run, and an optional environment.
pub struct Setup<'a> {
    /// The planner configuration for the header.
    pub planner_record: Json,
    /// The suite variant, for the header.
    pub variant: Option<Json>,
    /// Makes the environment (default: the task's backend).
    pub env: Option<EnvMaker<'a>>,
}

/// [`run_episode`] with a [`Setup`].
pub fn run_episode_with(
    task: &CompiledTask,
    seed: u64,
    planner: &mut dyn crate::planner::Planner,
    human: &mut dyn Human,
    sink: &mut dyn Sink,
    setup: Setup<'_>,
) -> Result<Outcome> {
    let started = Instant::now();
    let mut ep = match Episode::new(task, seed, setup.env) {
        Ok(ep) => ep,
        // No start could be made (a scene no draw satisfies): the episode
        // is recorded as a spec error with why, and the run goes on.
        Err(e) if e.kind() == crate::error::ErrorKind::Run => {
            let mut h = header(task, seed, setup.planner_record, None);
            h.variant = setup.variant;
            sink.header(&h)?;
            let o = unstarted(EndReason::SpecError, e.message(), started);
            sink.outcome(&o)?;
            return Ok(o);
        }
        Err(e) => return Err(e),
    };
    planner.reset();
    human.reset();
    let mut h = header(task, seed, setup.planner_record, Some(&ep.scene));
    h.variant = setup.variant;
    let facts = ep.env.start_facts();
    h.facts = (!facts.is_empty()).then_some(facts);
    sink.header(&h)?;
    let (reason, detail) = loop {
        if let Some(e) = ep.env.failure() {
            break (EndReason::EnvError, Some(e.to_string()));
        }
        if let Some(why) = ep.instruction_error.take() {
            // From a process env's start, it is the env's answer that could
            // not fill the instruction; else the task's own names.
            let reason = match task.env.vocab.backend {
                crate::spec::types::Backend::Process => EndReason::EnvError,
                _ => EndReason::SpecError,
            };
            break (reason, Some(why));
        }
        // A spec's expression or template failing on this episode's values
        // ends the episode (recorded, with why); failing to record ends the run.
        match spec_failure(ep.advance(human, sink))? {
            Err(why) => break (EndReason::SpecError, Some(why)),
            Ok(Stop::End(r, d)) => break (r, d),
            Ok(Stop::Plan(node)) => match spec_failure(ep.plan(node, planner, sink))? {
                Err(why) => break (EndReason::SpecError, Some(why)),
                Ok(Some(end)) => break end,
                Ok(None) => ep.go(0),
            },
        }
    };
    let (success, reason, detail) = match ep.goal_holds() {
        Ok(success) => (success, reason, detail),
        Err(why) if !reason.is_error() => (false, EndReason::SpecError, Some(why)),
        Err(_) => (false, reason, detail),
    };
    let goal = explain::goal_parts(&ep.goal, &ep.goal_text, ep.env.world_mut());
    let outcome = Outcome {
        success,
        reward: if success { 1.0 } else { 0.0 },
        steps: ep.step,
        reason,
        detail,
        planner_calls: ep.stats.calls,
        cache_hits: ep.stats.cache_hits,
        wall_ms: started.elapsed().as_secs_f64() * 1000.0,
        goal,
    };
    sink.outcome(&outcome)?;
    Ok(outcome)
}

/// An episode step's result, with a run-time failure of the spec (a
/// `Run` error) as `Ok(Err(why))`; other errors (recording) stay errors.
fn spec_failure<T>(r: Result<T>) -> Result<std::result::Result<T, String>> {
    match r {
        Ok(v) => Ok(Ok(v)),
        Err(e) if e.kind() == crate::error::ErrorKind::Run => Ok(Err(e.message().to_string())),
        Err(e) => Err(e),
    }
}

/// The language of the planner's first line in an episode of `task` at
/// `seed`: the Plan node's kind and suffixes, with the vocabulary of the
/// world at that point (what a constrained planner sends with its request).
pub fn first_line(task: &CompiledTask, seed: u64) -> Result<crate::constrain::Line> {
    let mut ep = Episode::new(task, seed, None)?;
    if let Some(e) = ep.env.failure() {
        return Err(Error::run(format!(
            "{}: the env did not start: {e}",
            task.path.display()
        )));
    }
    let mut sink = sink::Memory::default();
    let mut human = human::Scripted::new(&task.human);
    match ep.advance(&mut human, &mut sink)? {
        Stop::Plan(node) => match &task.graph.nodes[node].op {
            crate::graph::Op::Plan { kind, suffixes } => {
                let vocab = crate::constrain::StepNames::now(ep.env.as_ref());
                Ok(crate::constrain::Line::of(task, *kind, suffixes, &vocab))
            }
            _ => Err(Error::run(
                "the episode stopped at a node that is not a Plan node",
            )),
        },
        Stop::End(..) => Err(Error::input(format!(
            "{}: the flow ends before the planner is asked anything",
            task.path.display()
        ))),
    }
}

/// The exact prompt of the first planning step of a task at a seed.
pub fn first_prompt(task: &CompiledTask, seed: u64) -> Result<String> {
    let mut ep = Episode::new(task, seed, None)?;
    if let Some(e) = ep.env.failure() {
        return Err(Error::run(format!(
            "{}: the env did not start: {e}",
            task.path.display()
        )));
    }
    let mut sink = sink::Memory::default();
    let mut human = human::Scripted::new(&task.human);
    match ep.advance(&mut human, &mut sink)? {
        Stop::Plan(node) => ep.prompt(node),
        Stop::End(..) => Err(Error::input(format!(
            "{}: the flow ends before the planner is asked anything",
            task.path.display()
        ))),
    }
}
