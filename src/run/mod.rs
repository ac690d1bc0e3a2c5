//! The episode interpreter: walks a compiled task's graph. At a Plan node it
//! renders the prompt, asks the planner and parses the completion with the
//! node's patterns (an unparseable one becomes an `invalid` event and is
//! re-asked per the format's policy); Act sends the typed action to the
//! environment; Feedback turns the world into events through perception and
//! the format. Every event goes to a [`sink::Sink`] as it is made, and every
//! episode ends with a recorded reason.

pub mod human;
pub mod sink;

use crate::cancel::interrupted;
use crate::compile::CompiledTask;
use crate::env::scene::{self, Scene};
use crate::env::{ActResult, Environment, ObserveContext};
use crate::error::{Error, Result};
use crate::graph::{EndReason, Op};
use crate::lang::evaluator::{self, Scope, Value};
use crate::lang::expr::Expr;
use crate::lang::pattern::SlotType;
use crate::planner::{Completion, PlanRequest, Planner};
use crate::prompt::format::{ACTION_KIND, TextBuilder};
use crate::prompt::pattern::Data;
use crate::record::{ACT, Event, FileRef, Header, INVALID, Outcome, PlanInfo, SCHEMA, prompt_hash};
use human::Human;
use indexmap::IndexMap;
use serde_json::Value as Json;
use sink::Sink;
use std::time::Instant;

/// One episode in progress.
pub struct Episode<'t> {
    /// The task.
    pub task: &'t CompiledTask,
    /// The seed.
    pub seed: u64,
    /// The sampled scene.
    pub scene: Scene,
    /// The environment.
    pub env: Box<dyn Environment>,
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
    /// The goal now (a human may change it).
    pub goal: Expr,
    last_act: Option<ActResult>,
    loops: Vec<u32>,
    prev: Option<usize>,
}

/// Makes an episode's environment from its scene.
pub type EnvMaker<'a> = Box<dyn FnOnce(&Scene) -> Box<dyn Environment> + 'a>;

/// How a run of nodes stopped.
enum Stop {
    /// At a Plan node.
    Plan(usize),
    /// The episode ended.
    End(EndReason, Option<String>),
}

impl<'t> Episode<'t> {
    /// Samples the scene, opens the env and sets up the episode at the graph's entry.
    pub fn new(task: &'t CompiledTask, seed: u64) -> Result<Episode<'t>> {
        Episode::with_env(task, seed, None)
    }

    /// Like [`Episode::new`], with the environment made by `make_env` from the
    /// scene instead of the task's backend (replays use a recorded one).
    pub fn with_env(
        task: &'t CompiledTask,
        seed: u64,
        make_env: Option<EnvMaker<'_>>,
    ) -> Result<Episode<'t>> {
        let scene = scene::sample(&task.sampler, &task.env.vocab, seed).map_err(|e| {
            Error::run(format!(
                "{}: sampling the scene ({}) failed: {}",
                task.path.display(),
                e.field,
                e.error.message
            ))
        })?;
        let env = match make_env {
            Some(make) => make(&scene),
            None => crate::env::open(&task.env.spec, task.env.vocab.clone(), &scene, seed),
        };
        let ctx: IndexMap<String, minijinja::Value> = scene
            .names
            .iter()
            .map(|(k, v)| (k.clone(), to_jinja(v)))
            .collect();
        let instruction = task
            .render_instruction(minijinja::Value::from(minijinja::value::Serde(&ctx)))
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
            env,
            instruction,
            events: vec![],
            text: TextBuilder::new(&task.format.format),
            step: 0,
            node: 0,
            goal: task.goal.clone(),
            last_act: None,
            loops: vec![0; task.graph.nodes.len()],
            prev: None,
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
    pub fn eval(&mut self, e: &Expr) -> Result<Value> {
        evaluator::eval(e, &mut self.scope())
            .map_err(|err| Error::run(format!("evaluating a condition: {}", err.message)))
    }

    /// Does the goal hold now?
    pub fn goal_holds(&mut self) -> bool {
        let goal = self.goal.clone();
        evaluator::eval(&goal, self.env.world_mut())
            .map(|v| v.truthy())
            .unwrap_or(false)
    }

    /// Renders an event, appends it, and passes it to the sink with the text it added.
    pub fn record(&mut self, mut ev: Event, sink: &mut dyn Sink) -> Result<()> {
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

    fn event(&self, kind: &str) -> Event {
        Event {
            step: self.step,
            node: Some(self.task.graph.nodes[self.node].id.clone()),
            kind: kind.to_string(),
            ..Event::default()
        }
    }

    /// The event of a system-rendered kind, with the first form whose guard holds (none: silent).
    pub fn system_event(&mut self, kind: usize, data: Data) -> Result<Event> {
        let k = &self.task.format.format.kinds[kind];
        let mut form = None;
        for (i, f) in k.forms.iter().enumerate() {
            let ok = match &f.when {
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
            if ok {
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

    /// The planner's sub-goals, parsed with the format's relation patterns.
    fn goals(&self) -> Vec<(String, String, String, String)> {
        let fmt = &self.task.format.format;
        let Some(ev) = self.events.iter().rev().find(|e| e.kind == "goal") else {
            return vec![];
        };
        ev.data
            .values()
            .filter_map(|v| v.as_array())
            .flatten()
            .filter_map(|s| s.as_str())
            .filter_map(|s| {
                fmt.parse_relation(s)
                    .map(|(p, a, b)| (s.to_string(), p, a, b))
            })
            .collect()
    }

    /// Runs system nodes until a Plan node or the end.
    fn advance(&mut self, human: &mut dyn Human, sink: &mut dyn Sink) -> Result<Stop> {
        let graph = &self.task.graph;
        loop {
            if interrupted() {
                return Ok(Stop::End(
                    EndReason::Interrupted,
                    Some("interrupted by the user".into()),
                ));
            }
            let i = self.node;
            let node = &graph.nodes[i];
            let from = self.prev;
            match &node.op {
                Op::Plan { .. } => return Ok(Stop::Plan(i)),
                Op::End { reason } => return Ok(Stop::End(*reason, None)),
                Op::Say { kind } => {
                    let mut data = Data::new();
                    if self.task.format.format.kinds[*kind].name == "instruction" {
                        data.insert("instruction".into(), self.instruction.clone().into());
                    }
                    let ev = self.system_event(*kind, data)?;
                    self.record(ev, sink)?;
                }
                Op::Feedback { channel, kind } => {
                    let ctx = ObserveContext {
                        last: self.last_act.clone(),
                        goals: self.goals(),
                    };
                    let data = match self.env.observe(channel, &ctx) {
                        Ok(d) => d,
                        Err(e) => return Ok(Stop::End(EndReason::EnvError, Some(e))),
                    };
                    let ev = self.system_event(*kind, data)?;
                    self.record(ev, sink)?;
                }
                Op::Act => {
                    let planned = self
                        .events
                        .iter()
                        .rev()
                        .take_while(|e| e.step == self.step)
                        .find(|e| e.kind == ACTION_KIND);
                    let Some(action) = planned.and_then(|e| self.task.action_of(e)) else {
                        return Ok(Stop::End(
                            EndReason::EnvError,
                            Some(format!("`act` at step {} has no planned action", self.step)),
                        ));
                    };
                    let result = match self.env.execute(&action) {
                        Ok(r) => r,
                        Err(e) => return Ok(Stop::End(EndReason::EnvError, Some(e))),
                    };
                    let mut ev = self.event(ACT);
                    ev.silent = true;
                    ev.data.insert("skill".into(), action.skill.clone().into());
                    for (k, v) in &action.args {
                        ev.data.insert(k.clone(), v.clone().into());
                    }
                    if let Ok(serde_json::Value::Object(r)) = serde_json::to_value(&result) {
                        ev.data.extend(r);
                    }
                    self.last_act = Some(result);
                    self.record(ev, sink)?;
                }
                Op::AskHuman { kind } => {
                    let question = self
                        .events
                        .iter()
                        .rev()
                        .find(|e| e.kind == "ask")
                        .and_then(|e| e.data.get("question"))
                        .and_then(|q| q.as_str())
                        .unwrap_or("")
                        .to_string();
                    let answer = human.answer(&question)?;
                    let mut data = Data::new();
                    data.insert("answer".into(), answer.into());
                    let ev = self.system_event(*kind, data)?;
                    self.record(ev, sink)?;
                }
                Op::ListenHuman { kind } => {
                    if let Some(r) = human.remark(self.step)? {
                        if let Some(g) = r
                            .goal
                            .and_then(|g| self.task.interjection_goals.get(g))
                            .and_then(|g| g.clone())
                        {
                            self.goal = g;
                        }
                        let mut data = Data::new();
                        data.insert("utterance".into(), r.say.into());
                        let ev = self.system_event(*kind, data)?;
                        self.record(ev, sink)?;
                    }
                }
                Op::Branch { cond, .. } => {
                    let v = match self.eval(cond) {
                        Ok(v) => v,
                        Err(e) => return Ok(Stop::End(EndReason::EnvError, Some(e.to_string()))),
                    };
                    self.prev = Some(i);
                    self.node = node.next[if v.truthy() { 0 } else { 1 }];
                    continue;
                }
                Op::Loop { bound } => {
                    // A back edge comes from a later node (node ids follow flow order).
                    if from.is_none_or(|p| p < i) {
                        self.loops[i] = 0;
                    }
                    self.loops[i] += 1;
                    if self.is_outer_loop(i) && self.loops[i] <= *bound {
                        self.step = self.loops[i];
                    }
                    self.prev = Some(i);
                    self.node = node.next[if self.loops[i] <= *bound { 0 } else { 1 }];
                    continue;
                }
            }
            self.prev = Some(i);
            self.node = node.next[0];
        }
    }

    fn is_outer_loop(&self, i: usize) -> bool {
        !self.task.graph.nodes[..i]
            .iter()
            .any(|n| matches!(n.op, Op::Loop { .. }))
    }

    /// The cue of a Plan node's kind now, and the cue's slot values.
    fn cue(&self, kind: usize) -> Result<(String, Data)> {
        let fmt = &self.task.format.format;
        let k = &fmt.kinds[kind];
        let mut data = Data::new();
        if let Some(cue) = &k.cue {
            for s in cue.slots() {
                match &s.ty {
                    SlotType::Choice(alts) => data.insert(
                        s.name.clone(),
                        alts.first().cloned().unwrap_or_default().into(),
                    ),
                    _ => data.insert(s.name.clone(), self.step.max(1).into()),
                };
            }
        }
        Ok((fmt.cue_text(kind, &data).map_err(Error::run)?, data))
    }

    /// The prompt for the Plan node `node`: prefix, the episode so far, and the cue.
    pub fn prompt(&self, node: usize) -> Result<String> {
        let Op::Plan { kind, .. } = &self.task.graph.nodes[node].op else {
            return Err(Error::run("prompt() needs a Plan node"));
        };
        let fmt = &self.task.format.format;
        let k = &fmt.kinds[*kind];
        let (cue_text, _) = self.cue(*kind)?;
        let cue = format!("{}{}", self.text.join_for(k.layout, None), cue_text);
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
            step => self.step,
            format => fmt.name.as_str(),
        };
        fmt.render_prompt(ctx)
            .map_err(|e| Error::run(format!("rendering the prompt: {e}")))
    }

    /// SayCan candidates for an action kind: every form with every argument the scene offers.
    fn candidates(&self, kind: usize) -> Vec<(crate::env::Action, String)> {
        let task = self.task;
        let w = self.env.world();
        let fmt = &task.format.format;
        let mut out: Vec<(crate::env::Action, String)> = vec![];
        let objects: Vec<String> = w.objects.iter().map(|o| o.info.name.clone()).collect();
        let locations: Vec<String> = w.vocab.locations.keys().cloned().collect();
        for (skill, args) in &task.env.spec.skills {
            if !fmt.kinds[kind].forms.iter().any(|f| &f.skill == skill) {
                continue;
            }
            let mut combos: Vec<Vec<(String, String)>> = vec![vec![]];
            for (arg, ty) in args {
                use crate::spec::types::ArgType;
                let values: Vec<String> = match ty {
                    ArgType::Object => objects.clone(),
                    ArgType::Location => locations.clone(),
                    ArgType::Place => objects.iter().chain(&locations).cloned().collect(),
                    ArgType::Drawer => w.vocab.drawers.clone(),
                    ArgType::Color => w.vocab.colors.keys().cloned().collect(),
                    ArgType::Str | ArgType::Int => vec![],
                };
                combos = combos
                    .into_iter()
                    .flat_map(|c| {
                        values.iter().map(move |v| {
                            let mut c2 = c.clone();
                            c2.push((arg.clone(), v.clone()));
                            c2
                        })
                    })
                    .collect();
            }
            for c in combos {
                if c.windows(2).any(|p| p[0].1 == p[1].1) {
                    continue;
                }
                let a = crate::env::Action {
                    skill: skill.clone(),
                    args: c.into_iter().collect(),
                };
                if let Some(t) = task.action_text(kind, &[], &a) {
                    out.push((a, t));
                }
            }
        }
        out
    }

    /// Asks the planner (generating or scoring) for a Plan node's line.
    fn ask(
        &mut self,
        planner: &mut dyn Planner,
        node: usize,
        prompt: &str,
    ) -> std::result::Result<Completion, String> {
        let Op::Plan { kind, suffixes } = &self.task.graph.nodes[node].op else {
            return Err("not a Plan node".into());
        };
        let kind = *kind;
        let task = self.task;
        let scoring = planner.scoring() && task.format.format.kinds[kind].name == ACTION_KIND;
        let candidates = if scoring {
            self.candidates(kind)
        } else {
            vec![]
        };
        let req = PlanRequest {
            prompt,
            stop: &task.format.format.stop,
            task,
            kind,
            suffixes,
            env: self.env.as_ref(),
            goal: &self.goal,
            events: &self.events,
        };
        if !scoring {
            return planner.complete(&req).map_err(|e| e.0);
        }
        if candidates.is_empty() {
            return Err("no candidate actions to score".into());
        }
        let options: Vec<String> = candidates.iter().map(|(_, t)| t.clone()).collect();
        let (scores, mut c) = planner.score(&req, &options).map_err(|e| e.0)?;
        let mut best = 0;
        let mut table = vec![];
        let mut best_total = f64::NEG_INFINITY;
        for (i, ((a, t), lp)) in candidates.iter().zip(&scores).enumerate() {
            let aff = self.env.affordance(a);
            let total = if aff > 0.0 {
                lp + aff.ln()
            } else {
                f64::NEG_INFINITY
            };
            if total > best_total {
                best_total = total;
                best = i;
            }
            table.push(serde_json::json!({ "option": t, "logprob": lp, "affordance": aff }));
        }
        c.text = options[best].clone();
        c.scores = Some(Json::Array(table));
        Ok(c)
    }

    /// Runs a Plan node: asks, parses, records; returns how the episode goes on.
    fn plan(
        &mut self,
        node: usize,
        planner: &mut dyn Planner,
        sink: &mut dyn Sink,
        stats: &mut Stats,
    ) -> Result<Option<(EndReason, Option<String>)>> {
        let Op::Plan { kind, .. } = &self.task.graph.nodes[node].op else {
            return Ok(Some((EndReason::EnvError, Some("not a Plan node".into()))));
        };
        let kind = *kind;
        let task: &'t CompiledTask = self.task;
        let fmt = &task.format.format;
        let Some(matcher) = task
            .plans
            .get(node)
            .and_then(|p| p.as_ref())
            .map(|p| &p.matcher)
        else {
            return Ok(Some((
                EndReason::EnvError,
                Some("Plan node without a matcher".into()),
            )));
        };
        let mut retries = 0;
        loop {
            if interrupted() {
                return Ok(Some((
                    EndReason::Interrupted,
                    Some("interrupted by the user".into()),
                )));
            }
            let prompt = self.prompt(node)?;
            let started = Instant::now();
            let completion = match self.ask(planner, node, &prompt) {
                Ok(c) => c,
                Err(e) if interrupted() => return Ok(Some((EndReason::Interrupted, Some(e)))),
                Err(e) => return Ok(Some((EndReason::PlannerError, Some(e)))),
            };
            stats.calls += completion.calls.max(u32::from(!completion.cached()));
            stats.cache_hits += completion.cache_hits;
            let info = PlanInfo {
                completion: completion.text.clone(),
                prompt_hash: prompt_hash(&prompt),
                latency_ms: started.elapsed().as_secs_f64() * 1000.0,
                cached: completion.cached(),
                attempts: Some(completion.attempts),
                scores: completion.scores.clone(),
            };
            let line = completion
                .text
                .split('\n')
                .next()
                .unwrap_or("")
                .trim()
                .to_string();
            let (cue_text, cue_data) = self.cue(kind)?;
            match matcher.matches(&line) {
                Some((found, _)) => {
                    for m in found {
                        let k = &fmt.kinds[m.kind];
                        let mut ev = self.event(&k.name);
                        ev.form = if k.single {
                            None
                        } else {
                            Some(k.forms[m.form].name.clone())
                        };
                        if m.owner == 0 {
                            ev.data = cue_data.clone();
                            ev.plan = Some(info.clone());
                        }
                        ev.data.extend(m.data);
                        self.record(ev, sink)?;
                    }
                    return Ok(None);
                }
                None => {
                    let mut ev = self.event(INVALID);
                    let join = &fmt.kinds[kind].join;
                    ev.data
                        .insert("line".into(), format!("{cue_text}{join}{line}").into());
                    ev.data
                        .insert("as".into(), fmt.kinds[kind].name.clone().into());
                    ev.plan = Some(info);
                    self.record(ev, sink)?;
                    if let Some(fk) = fmt.invalid_feedback {
                        let ev = self.system_event(fk, Data::new())?;
                        self.record(ev, sink)?;
                    }
                    if retries >= fmt.invalid_retries {
                        return Ok(Some((
                            EndReason::Invalid,
                            Some(format!(
                                "no pattern of `{}` matches {line:?}",
                                fmt.kinds[kind].name
                            )),
                        )));
                    }
                    retries += 1;
                }
            }
        }
    }
}

/// Counters of one episode.
#[derive(Clone, Copy, Debug, Default)]
struct Stats {
    calls: u32,
    cache_hits: u32,
}

fn ends_with_line(text: &str, line: &str) -> bool {
    text.strip_suffix('\n')
        .is_some_and(|t| t == line || t.ends_with(&format!("\n{line}")))
}

/// Converts a value for templates (objects and locations become their names).
pub fn to_jinja(v: &Value) -> minijinja::Value {
    minijinja::Value::from(minijinja::value::Serde(v.to_json()))
}

/// The header of a run transcript.
pub fn header(task: &CompiledTask, seed: u64, planner: Json, scene: &Scene) -> Header {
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
        prefix_sha256: Some(crate::record::sha256_hex(
            task.format.format.prefix.as_bytes(),
        )),
        scene: serde_json::to_value(scene).ok(),
        source: None,
    }
}

/// Runs one episode, passing every record to `sink` as it is made.
pub fn run_episode(
    task: &CompiledTask,
    seed: u64,
    planner: &mut dyn Planner,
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
    planner: &mut dyn Planner,
    human: &mut dyn Human,
    sink: &mut dyn Sink,
    setup: Setup<'_>,
) -> Result<Outcome> {
    let started = Instant::now();
    let mut ep = Episode::with_env(task, seed, setup.env)?;
    planner.reset();
    human.reset();
    let mut h = header(task, seed, setup.planner_record, &ep.scene);
    h.variant = setup.variant;
    sink.header(&h)?;
    let mut stats = Stats::default();
    let (reason, detail) = loop {
        match ep.advance(human, sink)? {
            Stop::End(r, d) => break (r, d),
            Stop::Plan(node) => {
                if let Some(end) = ep.plan(node, planner, sink, &mut stats)? {
                    break end;
                }
                ep.prev = Some(node);
                ep.node = task.graph.nodes[node].next[0];
            }
        }
    };
    let success = ep.goal_holds();
    let outcome = Outcome {
        success,
        reward: if success { 1.0 } else { 0.0 },
        steps: ep.step,
        reason,
        detail,
        planner_calls: stats.calls,
        cache_hits: stats.cache_hits,
        wall_ms: started.elapsed().as_secs_f64() * 1000.0,
    };
    sink.outcome(&outcome)?;
    Ok(outcome)
}

/// The exact prompt of the first planning step of a task at a seed.
pub fn first_prompt(task: &CompiledTask, seed: u64) -> Result<String> {
    let mut ep = Episode::new(task, seed)?;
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

/// The expression scope of a running episode.
pub struct EpisodeScope<'a> {
    /// The world.
    pub world: &'a mut crate::env::world::World,
    /// Events so far.
    pub events: &'a [Event],
    /// The current step.
    pub step: u32,
    /// The task.
    pub task: &'a CompiledTask,
    /// The goal now.
    pub goal: &'a Expr,
}

impl EpisodeScope<'_> {
    /// The last event of `kind` in the current step.
    fn this_step(&self, kind: &str) -> Option<&Event> {
        self.events
            .iter()
            .rev()
            .take_while(|e| e.step == self.step)
            .find(|e| e.kind == kind)
    }

    /// The skill an action event's form expresses.
    fn skill(&self, ev: &Event) -> Value {
        let fmt = &self.task.format.format;
        fmt.kind(ACTION_KIND)
            .and_then(|k| {
                fmt.kinds[k]
                    .forms
                    .iter()
                    .find(|f| Some(&f.name) == ev.form.as_ref())
            })
            .map(|f| Value::Str(f.skill.clone()))
            .unwrap_or(Value::None)
    }

    fn event_record(&self, kind: &str) -> Option<Value> {
        let ev = self.this_step(kind)?;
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
            r.insert("skill".into(), self.skill(ev));
        }
        Some(Value::Record(r))
    }
}

impl Scope for EpisodeScope<'_> {
    fn field(&self, name: &str, field: &str) -> Option<Value> {
        let fmt = &self.task.format.format;
        if fmt.kind(name).is_none() && name != ACT {
            return None;
        }
        let Some(ev) = self.this_step(name) else {
            return Some(Value::None);
        };
        Some(match field {
            "form" => ev.form.clone().map(Value::Str).unwrap_or(Value::None),
            "step" => Value::Int(ev.step as i64),
            "skill" if name == ACTION_KIND => self.skill(ev),
            other => ev
                .data
                .get(other)
                .map(Value::from_json)
                .unwrap_or(Value::None),
        })
    }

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
        if self.task.format.format.kind(name).is_some() || name == ACT {
            return Some(self.event_record(name).unwrap_or(Value::None));
        }
        self.world.var(name)
    }

    fn call(&mut self, name: &str, args: &[Value]) -> Option<Result<Value, String>> {
        if name == "goal" && args.is_empty() {
            return Some(evaluator::eval(self.goal, self.world).map_err(|e| e.message));
        }
        self.world.call(name, args)
    }
}
