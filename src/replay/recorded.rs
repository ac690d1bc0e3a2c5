//! Stand-ins that play a recording back: its completions as a planner, its
//! answers and remarks as a human, its act results and observations as an
//! environment.

use crate::compile::CompiledTask;
use crate::env::world::World;
use crate::env::{ActResult, Action, EnvError, Environment, ObserveContext};
use crate::error::Result;
use crate::lang::evaluator::Value;
use crate::planner::{Completion, GiveUp, PlanRequest, Planner, PlannerError};
use crate::record::{ACT, EndReason, Transcript};
use crate::run::human::{Human, Remark};
use serde_json::{Map, Value as Json};
use std::collections::{HashMap, VecDeque};

/// Completions from a recording, in order; after the last, the way the
/// recorded planner ended (a give-up is given up again).
pub struct RecordedPlanner {
    completions: VecDeque<String>,
    /// The recorded give-up's detail, when the episode ended in one.
    gave_up: Option<String>,
}

impl RecordedPlanner {
    /// The completions of a recording's planner-written events.
    pub fn new(t: &Transcript) -> RecordedPlanner {
        RecordedPlanner::until_step(t, u32::MAX)
    }

    /// The completions of the planner-written events up to step `k`.
    pub fn until_step(t: &Transcript, k: u32) -> RecordedPlanner {
        RecordedPlanner {
            completions: t
                .events
                .iter()
                .filter(|e| e.step <= k)
                .filter_map(|e| e.plan.as_ref().map(|p| p.completion.clone()))
                .collect(),
            gave_up: t
                .outcome
                .as_ref()
                .filter(|o| o.reason == EndReason::PlannerGaveUp && k == u32::MAX)
                .map(|o| o.detail.clone().unwrap_or_default()),
        }
    }

    /// No recorded completion is left.
    pub fn is_empty(&self) -> bool {
        self.completions.is_empty()
    }
}

impl Planner for RecordedPlanner {
    fn complete(&mut self, _req: &PlanRequest) -> std::result::Result<Completion, PlannerError> {
        match self.completions.pop_front() {
            Some(text) => Ok(Completion {
                text,
                attempts: 1,
                cache_hits: 1,
                ..Completion::default()
            }),
            None => match &self.gave_up {
                Some(detail) => Err(PlannerError::GaveUp(GiveUp::recorded(detail))),
                None => Err(PlannerError::Exhausted(
                    "the recording has no more completions".into(),
                )),
            },
        }
    }
}

/// Feedback and action results from a recording. The world the goal and
/// the flow read is a live env's (the shadow), stepped with the same
/// actions from the same seed, when there is one: so a recorded replay
/// recomputes the outcome; without one (a process env, whose program may
/// be gone) it is the start world with the facts the recording reported.
pub struct RecordedEnv {
    world: World,
    shadow: Option<Box<dyn Environment>>,
    /// What the env reported at the start (a process env's task text).
    start: Map<String, Json>,
    feedback: HashMap<String, VecDeque<Map<String, Json>>>,
    acts: VecDeque<ActResult>,
}

impl RecordedEnv {
    /// The env of a recording, starting from the scene's world and what
    /// the env reported at the start.
    pub fn new(t: &Transcript, mut world: World) -> RecordedEnv {
        for (k, v) in t.header.facts.iter().flatten() {
            world.names.insert(k.clone(), Value::from_json(v));
        }
        let mut feedback: HashMap<String, VecDeque<Map<String, Json>>> = HashMap::new();
        let mut acts = VecDeque::new();
        for e in &t.events {
            if e.kind == ACT {
                // Unknown fields (the skill and its arguments) are ignored.
                let r = serde_json::from_value(Json::Object(e.data.clone()));
                acts.push_back(r.unwrap_or_default());
            } else if e.plan.is_none() {
                feedback
                    .entry(e.kind.clone())
                    .or_default()
                    .push_back(e.data.clone());
            }
        }
        RecordedEnv {
            world,
            shadow: None,
            start: t.header.facts.clone().unwrap_or_default(),
            feedback,
            acts,
        }
    }
}

impl RecordedEnv {
    /// The same, with a live env stepped alongside for the world.
    pub fn with_shadow(t: &Transcript, shadow: Box<dyn Environment>) -> RecordedEnv {
        let mut env = RecordedEnv::new(t, shadow.world().clone());
        env.shadow = Some(shadow);
        env
    }
}

impl Environment for RecordedEnv {
    fn world(&self) -> &World {
        match &self.shadow {
            Some(s) => s.world(),
            None => &self.world,
        }
    }
    fn world_mut(&mut self) -> &mut World {
        match &mut self.shadow {
            Some(s) => s.world_mut(),
            None => &mut self.world,
        }
    }
    fn execute(&mut self, a: &Action) -> std::result::Result<ActResult, EnvError> {
        let r = self
            .acts
            .pop_front()
            .ok_or_else(|| EnvError::Exhausted("the recording has no more actions".into()))?;
        if let Some(s) = &mut self.shadow {
            s.execute(a)?;
        }
        for (k, v) in &r.facts {
            self.world_mut()
                .names
                .insert(k.clone(), Value::from_json(v));
        }
        Ok(r)
    }
    fn observe(
        &mut self,
        channel: &str,
        _ctx: &ObserveContext,
    ) -> std::result::Result<Map<String, Json>, EnvError> {
        self.feedback
            .get_mut(channel)
            .and_then(VecDeque::pop_front)
            .ok_or_else(|| {
                EnvError::Exhausted(format!("the recording has no more `{channel}` feedback"))
            })
    }
    fn successors(&self, _w: &World) -> Vec<(Action, World)> {
        vec![]
    }
    fn model(&self, w: &World, _a: &Action) -> std::result::Result<World, EnvError> {
        Ok(w.clone())
    }
    fn affordance(&self, _a: &Action) -> f64 {
        1.0
    }
    fn start_facts(&self) -> Map<String, Json> {
        self.start.clone()
    }
}

/// A human answering and interjecting as recorded.
pub struct RecordedHuman {
    answers: VecDeque<String>,
    remarks: HashMap<u32, VecDeque<String>>,
    goals: HashMap<u32, usize>,
}

impl RecordedHuman {
    /// The human of a recording; interjection goals come from the task's script.
    pub fn new(t: &Transcript, task: &CompiledTask) -> RecordedHuman {
        let mut remarks: HashMap<u32, VecDeque<String>> = HashMap::new();
        for e in t.events.iter().filter(|e| e.kind == "interjection") {
            if let Some(u) = e.data.get("utterance").and_then(|v| v.as_str()) {
                remarks.entry(e.step).or_default().push_back(u.to_string());
            }
        }
        RecordedHuman {
            answers: t
                .events
                .iter()
                .filter(|e| e.kind == "answer")
                .filter_map(|e| {
                    e.data
                        .get("answer")
                        .and_then(|v| v.as_str())
                        .map(str::to_string)
                })
                .collect(),
            remarks,
            goals: task
                .human
                .interjections
                .iter()
                .enumerate()
                .filter(|(_, i)| i.goal.is_some())
                .map(|(k, i)| (i.at_step, k))
                .collect(),
        }
    }
}

impl Human for RecordedHuman {
    fn answer(&mut self, _q: &str) -> Result<String> {
        Ok(self.answers.pop_front().unwrap_or_default())
    }
    fn remark(&mut self, step: u32) -> Result<Option<Remark>> {
        Ok(self
            .remarks
            .get_mut(&step)
            .and_then(VecDeque::pop_front)
            .map(|say| Remark {
                say,
                goal: self.goals.get(&step).copied(),
            }))
    }
}
