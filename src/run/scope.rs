//! What expressions see during an episode: this step's events as records
//! (`action.form`, `success.ok`, `act.ok`), the episode's names (`step`,
//! `max_steps`, `channels`, `goal()`), and the world.

use crate::compile::CompiledTask;
use crate::env::world::World;
use crate::lang::evaluator::{self, Scope, Value};
use crate::lang::expr::Expr;
use crate::record::{ACT, Event};
use indexmap::IndexMap;

/// The expression scope of a running episode.
pub(super) struct EpisodeScope<'a> {
    pub world: &'a mut World,
    pub events: &'a [Event],
    pub step: u32,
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

    fn is_action(&self, kind: &str) -> bool {
        let fmt = &self.task.format.format;
        fmt.is(fmt.roles.action, kind)
    }

    /// The skill an action event's form expresses.
    fn skill(&self, ev: &Event) -> Value {
        let fmt = &self.task.format.format;
        fmt.roles
            .action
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
        if self.is_action(kind) {
            r.insert("skill".into(), self.skill(ev));
        }
        Some(Value::Record(r))
    }

    fn channels(&self) -> Value {
        let mut r = IndexMap::new();
        for c in crate::env::channels(&self.task.env.vocab) {
            r.insert(
                c.to_string(),
                Value::Bool(self.task.feedback.iter().any(|f| f == c)),
            );
        }
        r.insert(
            crate::env::HUMAN_CHANNEL.into(),
            Value::Bool(
                self.task
                    .feedback
                    .iter()
                    .any(|f| f == crate::env::HUMAN_CHANNEL),
            ),
        );
        Value::Record(r)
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
            "skill" if self.is_action(name) => self.skill(ev),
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
            "channels" => return Some(self.channels()),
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
