//! One plan from a task's start, what `monologue plan` prints: the scene of
//! a seed, the env opened on it, one search towards the task's goal with a
//! planner file's `search:` settings, the plan as the format's action lines
//! and what the search took.

use super::search::{PlanStats, plan_stats};
use crate::compile::CompiledTask;
use crate::error::{Error, Result};
use crate::spec::types::{SearchMode, SearchSpec};
use serde::Serialize;

/// One step of a plan.
#[derive(Clone, Debug, Serialize)]
pub struct PlanStep {
    pub skill: String,
    pub args: indexmap::IndexMap<String, String>,
    /// The action as the format writes it.
    pub line: String,
}

/// A plan from a task's start, or why the search gave up.
#[derive(Clone, Debug, Serialize)]
pub struct PlanReport {
    pub task: String,
    pub seed: u64,
    pub mode: SearchMode,
    pub solved: bool,
    pub length: usize,
    pub plan: Vec<PlanStep>,
    /// The give-up, as the episode would record it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gave_up: Option<String>,
    pub stats: PlanStats,
}

/// Plans once from the start of a task's scene at `seed`.
pub fn plan_task(task: &CompiledTask, seed: u64, search: &SearchSpec) -> Result<PlanReport> {
    let sc = task.scene(seed)?;
    let env = task.open_env(&sc, seed);
    if let Some(e) = env.failure() {
        return Err(Error::run(format!("{}: {e}", task.path.display())));
    }
    let world = env.world().clone();
    let (found, stats) = plan_stats(
        env.as_ref(),
        &world,
        &task.goal,
        search,
        &mut Default::default(),
    );
    let kind = task.format.format.roles.action;
    let (plan, gave_up) = match found {
        Ok((actions, _)) => (
            actions
                .into_iter()
                .map(|a| PlanStep {
                    line: kind
                        .and_then(|k| task.action_text(k, &[], &a))
                        .map(|l| l.trim().to_string())
                        .unwrap_or_default(),
                    skill: a.skill,
                    args: a.args,
                })
                .collect(),
            None,
        ),
        Err(g) => (vec![], Some(g.to_string())),
    };
    Ok(PlanReport {
        task: task.name.clone(),
        seed,
        mode: search.mode,
        solved: gave_up.is_none(),
        length: plan.len(),
        plan,
        gave_up,
        stats,
    })
}
