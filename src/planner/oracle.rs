//! The oracle: reads the true world state and the goal, plans on the env's
//! noise-free model, and writes the next correct line. After a failure the
//! world shows it, so it simply plans again (re-trying failed actions). An
//! env that knows a solution (a process env's expert) is followed instead.

use super::lines::next_text;
use super::search::PlanCache;
use super::{Completion, PlanRequest, Planner, PlannerError};
use crate::env::Action;
use crate::spec::types::{ArgType, SearchSpec};

/// The oracle planner (it follows its last plan while the world goes as planned).
#[derive(Default)]
pub struct Oracle {
    cache: PlanCache,
}

impl Oracle {
    /// An oracle whose plans come from an external planner (`type: pddl`).
    pub fn external(search: &SearchSpec, ext: super::pddl::External) -> Oracle {
        let mut cache = PlanCache::new(search);
        cache.external = Some(ext);
        Oracle { cache }
    }

    /// An oracle whose searches follow the planner file's `search:`.
    pub fn new(search: &SearchSpec) -> Oracle {
        Oracle {
            cache: PlanCache::new(search),
        }
    }
}

impl Planner for Oracle {
    fn complete(&mut self, req: &PlanRequest) -> Result<Completion, PlannerError> {
        let text = match expert_line(req) {
            Some(t) => t,
            None => {
                let world = req.env.world();
                next_text(req, world, world, &mut self.cache).map_err(PlannerError::from)?
            }
        };
        Ok(Completion {
            text,
            attempts: 1,
            calls: 1,
            ..Completion::default()
        })
    }
}

/// The env's expert action as a line of the action kind: the free-text
/// skill (one argument of type `action`) with the expert's words.
fn expert_line(req: &PlanRequest) -> Option<String> {
    if req.task.format.format.roles.action != Some(req.kind) {
        return None;
    }
    let expert = req.env.expert()?;
    let (skill, arg) = req.task.env.spec.skills.iter().find_map(|(s, args)| {
        let mut it = args.iter();
        match (it.next(), it.next()) {
            (Some((a, t)), None) if t.ty == ArgType::Action => Some((s.as_str(), a.as_str())),
            _ => None,
        }
    })?;
    req.task.action_text(
        req.kind,
        req.suffixes,
        &Action::new(skill, &[(arg, &expert)]),
    )
}
