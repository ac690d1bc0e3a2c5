//! Actions as text and text as actions: what an action line says in a
//! task's format (the planner's part of the line, with the constant inline
//! suffixes a plan node expects) and which action a recorded action event
//! stands for. Built-in planners, SayCan candidates and the interpreter all
//! go through these, so there is one mapping between skills and lines.

use super::CompiledTask;
use crate::env::Action;
use crate::lang::pattern::SlotType;
use crate::prompt::format::Format;
use crate::prompt::pattern::{Data, render};
use crate::record::Event;
use crate::spec::types::EnvSpec;

/// The skill that ends an episode: that of the format's done form
/// (`roles: {done: FORM}`), else the env's argument-less `done` or `stop`.
pub(crate) fn terminal_skill<'a>(fmt: &'a Format, env: &'a EnvSpec) -> Option<&'a str> {
    if let (Some(a), Some(d)) = (fmt.roles.action, fmt.roles.done) {
        return Some(fmt.kinds[a].forms[d].skill.as_str());
    }
    env.skills
        .iter()
        .find(|(n, args)| args.is_empty() && crate::env::is_terminal_skill(n))
        .map(|(n, _)| n.as_str())
}

impl CompiledTask {
    /// The skill that ends an episode (see [`terminal_skill`]).
    pub fn terminal_skill(&self) -> Option<&str> {
        terminal_skill(&self.format.format, &self.env.spec)
    }

    /// Writes an action as the planner's part of a line of `kind` (join +
    /// body + the constant forms of the suffix groups, such as " and continue").
    pub fn action_text(
        &self,
        kind: usize,
        suffixes: &[(Vec<usize>, bool)],
        a: &Action,
    ) -> Option<String> {
        let fmt = &self.format.format;
        let k = &fmt.kinds[kind];
        let body = k
            .forms
            .iter()
            .filter(|f| f.skill == a.skill)
            .find_map(|f| render_args(&f.pattern, a))?;
        let mut text = format!("{}{body}", k.join);
        if Some(a.skill.as_str()) == self.terminal_skill() {
            return Some(text);
        }
        for (kinds, _optional) in suffixes {
            if let Some(t) = kinds.iter().find_map(|&s| {
                fmt.kinds[s]
                    .forms
                    .iter()
                    .find(|f| f.pattern.is_constant())
                    .and_then(|f| render(&f.pattern, &Data::new()).ok())
            }) {
                text.push_str(&t);
            }
        }
        Some(text)
    }

    /// The action an action event stands for.
    pub fn action_of(&self, ev: &Event) -> Option<Action> {
        let fmt = &self.format.format;
        let k = &fmt.kinds[fmt.kind(&ev.kind)?];
        let form = match &ev.form {
            Some(f) => k.forms.iter().find(|x| &x.name == f)?,
            None => k.forms.first()?,
        };
        let args = self.env.spec.skills.get(&form.skill)?;
        Some(Action::from_data(&form.skill, args.keys(), &ev.data))
    }
}

/// A form's pattern rendered with an action's arguments, when its free slots
/// are exactly those arguments.
fn render_args(pattern: &crate::lang::pattern::Pattern, a: &Action) -> Option<String> {
    let free: Vec<&str> = pattern
        .slots()
        .filter(|s| !matches!(s.ty, SlotType::Choice(_)))
        .map(|s| s.name.as_str())
        .collect();
    if free.len() != a.args.len() || !free.iter().all(|s| a.args.contains_key(*s)) {
        return None;
    }
    let data: Data = a
        .args
        .iter()
        .map(|(k, v)| (k.clone(), v.clone().into()))
        .collect();
    render(pattern, &data).ok()
}
