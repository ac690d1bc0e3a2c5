//! Plan nodes: the prompt (prefix, the episode so far, the cue), the
//! planner's answer (generated, or the best of the SayCan candidates), and
//! the completion parsed into events, or recorded as `invalid` and re-asked.

use super::{Episode, Stats};
use crate::cancel::interrupted;
use crate::constrain::StepNames;
use crate::env::Action;
use crate::error::{Error, Result};
use crate::graph::{EndReason, Op};
use crate::lang::pattern::SlotType;
use crate::planner::{Completion, PlanRequest, Planner, PlannerError};
use crate::prompt::format::Matcher;
use crate::prompt::pattern::Data;
use crate::record::{INVALID, PlanInfo, prompt_hash};
use crate::run::sink::Sink;
use crate::spec::types::SkillArg;
use serde_json::Value as Json;
use std::time::Instant;

/// How an episode ends at a Plan node, if it does.
type End = Option<(EndReason, Option<String>)>;

impl Episode<'_> {
    /// The cue of a Plan node's kind now, and the cue's slot values.
    fn cue(&self, kind: usize) -> Result<(String, Data)> {
        let fmt = &self.task.format.format;
        let mut data = Data::new();
        if let Some(cue) = &fmt.kinds[kind].cue {
            for s in cue.slots() {
                let value = match &s.ty {
                    SlotType::Choice(alts) => alts.first().cloned().unwrap_or_default().into(),
                    _ => self.step.max(1).into(),
                };
                data.insert(s.name.clone(), value);
            }
        }
        Ok((fmt.cue_text(kind, &data).map_err(Error::run)?, data))
    }

    /// The prompt for the Plan node `node`: prefix, the episode so far, and the cue.
    pub(super) fn prompt(&self, node: usize) -> Result<String> {
        let Op::Plan { kind, .. } = &self.task.graph.nodes[node].op else {
            return Err(Error::run("prompt() needs a Plan node"));
        };
        let fmt = &self.task.format.format;
        let (cue_text, _) = self.cue(*kind)?;
        let cue = format!(
            "{}{cue_text}",
            self.text.join_for(fmt.kinds[*kind].layout, None)
        );
        let separator = match &fmt.separator {
            Some(sep) if !ends_with_line(&fmt.prefix, sep) => format!("{sep}\n"),
            _ => String::new(),
        };
        // The episode's first line keeps its kind's blank lines after a
        // prefix (between two lines of the episode, the builder adds them).
        let first = self.text.first_layout().unwrap_or(fmt.kinds[*kind].layout);
        let lead = if fmt.prefix.is_empty() || first.inline {
            String::new()
        } else {
            "\n".repeat(first.blank_before as usize)
        };
        let ctx = minijinja::context! {
            prefix => fmt.prefix.as_str(),
            separator => separator,
            history => format!("{lead}{}", self.text.text),
            cue => cue,
            instruction => self.instruction.as_str(),
            step => self.step,
            format => fmt.name.as_str(),
        };
        fmt.render_prompt(ctx)
            .map_err(|e| Error::run(format!("rendering the prompt: {e}")))
    }

    /// SayCan candidates for an action kind: every form with every argument the scene offers.
    fn candidates(&self, kind: usize) -> Vec<(Action, String)> {
        let task = self.task;
        let fmt = &task.format.format;
        let vocab = StepNames::now(self.env.as_ref());
        let values = |arg: &SkillArg| vocab.values_of(arg).unwrap_or_default();
        let mut out = vec![];
        for (skill, args) in &task.env.spec.skills {
            if !fmt.kinds[kind].forms.iter().any(|f| &f.skill == skill) {
                continue;
            }
            let mut combos: Vec<Vec<(String, String)>> = vec![vec![]];
            for (arg, ty) in args {
                let vals = values(ty);
                combos = combos
                    .into_iter()
                    .flat_map(|c| {
                        vals.iter().map(move |v| {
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
                let a = Action {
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
    ) -> std::result::Result<Completion, PlannerError> {
        let Op::Plan { kind, suffixes } = &self.task.graph.nodes[node].op else {
            return Err(PlannerError::Unsupported("not a Plan node".into()));
        };
        let kind = *kind;
        let task = self.task;
        let fmt = &task.format.format;
        let scoring = planner.scoring() && fmt.roles.action == Some(kind);
        let req = PlanRequest {
            prompt,
            stop: &fmt.stop,
            task,
            kind,
            suffixes,
            env: self.env.as_ref(),
            goal: &self.goal,
            events: &self.events,
        };
        if !scoring {
            return planner.complete(&req);
        }
        let candidates = self.candidates(kind);
        if candidates.is_empty() {
            return Err(PlannerError::Unsupported(
                "no candidate actions to score".into(),
            ));
        }
        let options: Vec<String> = candidates.iter().map(|(_, t)| t.clone()).collect();
        let (scores, mut c) = planner.score(&req, &options)?;
        let mut best = 0;
        let mut best_total = f64::NEG_INFINITY;
        let mut table = vec![];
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

    /// Runs a Plan node: asks, parses, records; returns how the episode ends, if it does.
    pub(super) fn plan(
        &mut self,
        node: usize,
        planner: &mut dyn Planner,
        sink: &mut dyn Sink,
    ) -> Result<End> {
        let task = self.task;
        let Op::Plan { kind, .. } = &task.graph.nodes[node].op else {
            return Ok(Some((EndReason::EnvError, Some("not a Plan node".into()))));
        };
        let Some(matcher) = task.plans.get(node).and_then(|p| p.as_ref()) else {
            let why = Some("Plan node without a matcher".into());
            return Ok(Some((EndReason::EnvError, why)));
        };
        let mut retries = 0;
        loop {
            if interrupted() {
                let why = Some("interrupted by the user".into());
                return Ok(Some((EndReason::Interrupted, why)));
            }
            let prompt = self.prompt(node)?;
            let started = Instant::now();
            let completion = match self.ask(planner, node, &prompt) {
                Ok(c) => c,
                Err(e) if e == PlannerError::Interrupted || interrupted() => {
                    return Ok(Some((EndReason::Interrupted, Some(e.to_string()))));
                }
                Err(e @ PlannerError::GaveUp(_)) => {
                    return Ok(Some((EndReason::PlannerGaveUp, Some(e.to_string()))));
                }
                Err(e) => return Ok(Some((EndReason::PlannerError, Some(e.to_string())))),
            };
            self.stats.count(&completion);
            let info = PlanInfo {
                completion: completion.text.clone(),
                prompt_hash: prompt_hash(&prompt),
                latency_ms: started.elapsed().as_secs_f64() * 1000.0,
                cached: completion.cached(),
                attempts: Some(completion.attempts),
                scores: completion.scores.clone(),
            };
            let line = first_line(&completion.text);
            if self.parsed(&matcher.matcher, &line, &info, *kind, sink)? {
                return Ok(None);
            }
            self.invalid(&line, info, *kind, sink)?;
            let fmt = &task.format.format;
            if retries >= fmt.invalid_retries {
                let why = format!("no pattern of `{}` matches {line:?}", fmt.kinds[*kind].name);
                return Ok(Some((EndReason::Invalid, Some(why))));
            }
            retries += 1;
        }
    }

    /// Records the events a line parses into; false if no pattern matches it.
    fn parsed(
        &mut self,
        matcher: &Matcher,
        line: &str,
        info: &PlanInfo,
        kind: usize,
        sink: &mut dyn Sink,
    ) -> Result<bool> {
        let Some((found, _)) = matcher.matches(line) else {
            return Ok(false);
        };
        let (_, cue_data) = self.cue(kind)?;
        let fmt = &self.task.format.format;
        for m in found {
            let k = &fmt.kinds[m.kind];
            let mut ev = self.event(&k.name);
            ev.form = (!k.single).then(|| k.forms[m.form].name.clone());
            if m.owner == 0 {
                ev.data = cue_data.clone();
                ev.plan = Some(info.clone());
            }
            ev.data.extend(m.data);
            self.record(ev, sink)?;
        }
        Ok(true)
    }

    /// Records a line no pattern matches, and the format's invalid-feedback event.
    fn invalid(
        &mut self,
        line: &str,
        info: PlanInfo,
        kind: usize,
        sink: &mut dyn Sink,
    ) -> Result<()> {
        let (cue_text, _) = self.cue(kind)?;
        let fmt = &self.task.format.format;
        let mut ev = self.event(INVALID);
        let join = &fmt.kinds[kind].join;
        ev.data
            .insert("line".into(), format!("{cue_text}{join}{line}").into());
        ev.data
            .insert("as".into(), fmt.kinds[kind].name.clone().into());
        ev.plan = Some(info);
        self.record(ev, sink)?;
        if let Some(fk) = fmt.invalid_feedback {
            self.say_event(fk, Data::new(), sink)?;
        }
        Ok(())
    }
}

impl Stats {
    /// Counts a completion's requests and cache hits.
    fn count(&mut self, c: &Completion) {
        self.calls += c.calls.max(u32::from(!c.cached()));
        self.cache_hits += c.cache_hits;
    }
}

/// The first line of a completion, trimmed: what the patterns parse.
fn first_line(text: &str) -> String {
    text.split('\n').next().unwrap_or("").trim().to_string()
}

fn ends_with_line(text: &str, line: &str) -> bool {
    text.strip_suffix('\n')
        .is_some_and(|t| t == line || t.ends_with(&format!("\n{line}")))
}
