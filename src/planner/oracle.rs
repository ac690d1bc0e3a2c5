//! The oracle: reads the true world state and the goal, plans on the env's
//! noise-free model, and writes the next correct line. After a failure the
//! world shows it, so it simply plans again (re-trying failed actions).

use super::lines::next_text;
use super::{Completion, PlanRequest, Planner, PlannerError};

/// The oracle planner.
pub struct Oracle;

impl Planner for Oracle {
    fn complete(&mut self, req: &PlanRequest) -> Result<Completion, PlannerError> {
        let world = req.env.world();
        let start = req.env.world();
        let text = next_text(
            req.task,
            req.kind,
            req.suffixes,
            req.env,
            world,
            req.goal,
            start,
        );
        Ok(Completion {
            text,
            attempts: 1,
            calls: 1,
            ..Completion::default()
        })
    }
}
