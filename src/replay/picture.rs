//! The table of a recorded tabletop episode, drawn: the scene sampled from
//! the recorded seed, the recorded actions executed again on the physics
//! table up to a step, then the picture.

use crate::compile::CompiledTask;
use crate::env::tabletop::PhysicsTabletop;
use crate::env::{Action, Environment, scene};
use crate::error::{Error, Result};
use crate::record::{ACT, Transcript};
use crate::spec::types::Backend;

/// A picture of a tabletop task's table at the start, or after `step` of a
/// recorded episode (its actions re-executed from the same seed).
pub fn picture_at(
    task: &CompiledTask,
    seed: u64,
    recorded: Option<&Transcript>,
    step: Option<u32>,
) -> Result<Vec<u8>> {
    if task.env.vocab.backend != Backend::Tabletop {
        return Err(Error::input(format!(
            "{}: pictures are of tabletop tasks; this one is {}",
            task.path.display(),
            task.env.vocab.backend.name()
        )));
    }
    let scene = scene::sample(&task.sampler, &task.env.vocab, seed).map_err(|e| {
        Error::run(format!(
            "sampling the scene ({}): {}",
            e.field, e.error.message
        ))
    })?;
    let mut env = PhysicsTabletop::new(&task.env.spec, task.env.vocab.clone(), &scene, seed);
    let upto = step.unwrap_or(0);
    if let Some(t) = recorded {
        check_same_task(task, t)?;
        let steps = t.events.iter().map(|e| e.step).max().unwrap_or(0);
        if upto > steps {
            return Err(Error::input(format!(
                "the episode has {steps} step{}; --step {upto} is past its end",
                if steps == 1 { "" } else { "s" }
            )));
        }
        for ev in t.events.iter().filter(|e| e.kind == ACT && e.step <= upto) {
            let skill = ev.data.get("skill").and_then(|s| s.as_str()).unwrap_or("");
            let names = task
                .env
                .spec
                .skills
                .get(skill)
                .into_iter()
                .flat_map(|a| a.keys());
            let action = Action::from_data(skill, names, &ev.data);
            env.execute(&action)
                .map_err(|e| Error::run(e.to_string()))?;
        }
    }
    let title = match recorded {
        Some(_) => format!("{}  seed {seed}  after step {upto}", task.name),
        None => format!("{}  seed {seed}", task.name),
    };
    env.picture(&title)
}

/// The table at the start and after every step of a recorded episode, in
/// one re-execution: `(0, start)`, then `(k, after step k)`.
pub fn pictures(
    task: &CompiledTask,
    seed: u64,
    recorded: &Transcript,
) -> Result<Vec<(u32, Vec<u8>)>> {
    if task.env.vocab.backend != Backend::Tabletop {
        return Ok(vec![]);
    }
    check_same_task(task, recorded)?;
    let scene = scene::sample(&task.sampler, &task.env.vocab, seed).map_err(|e| {
        Error::run(format!(
            "sampling the scene ({}): {}",
            e.field, e.error.message
        ))
    })?;
    let mut env = PhysicsTabletop::new(&task.env.spec, task.env.vocab.clone(), &scene, seed);
    let mut out = vec![(0, env.picture(&format!("{}  seed {seed}", task.name))?)];
    for ev in recorded.events.iter().filter(|e| e.kind == ACT) {
        let skill = ev.data.get("skill").and_then(|s| s.as_str()).unwrap_or("");
        let names = task
            .env
            .spec
            .skills
            .get(skill)
            .into_iter()
            .flat_map(|a| a.keys());
        let action = Action::from_data(skill, names, &ev.data);
        env.execute(&action)
            .map_err(|e| Error::run(e.to_string()))?;
        let title = format!("{}  seed {seed}  after step {}", task.name, ev.step);
        out.push((ev.step, env.picture(&title)?));
    }
    Ok(out)
}

/// The transcript is of this task: the same file content, or a file of the
/// same name (an edited version of it).
fn check_same_task(task: &CompiledTask, t: &Transcript) -> Result<()> {
    let Some(f) = &t.header.task else {
        return Ok(());
    };
    let recorded_name = std::path::Path::new(&f.path).file_name();
    if f.sha256 == task.sha256 || recorded_name == task.path.file_name() {
        return Ok(());
    }
    Err(Error::input(format!(
        "the transcript is of {}, not {}",
        f.path,
        task.path.display()
    )))
}
