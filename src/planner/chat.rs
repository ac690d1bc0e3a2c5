//! How a prompt becomes chat messages: the planner file's system message,
//! then either the whole prompt as one user message or the transcript laid
//! out as turns (the planner's own lines as the assistant's, everything
//! else as the user's), ending with the user turn that holds the cue.

use super::PlanRequest;
use crate::compile::CompiledTask;
use crate::spec::types::{MessageLayout, PlannerSpec};
use serde_json::{Value as Json, json};

/// The system message when the planner file sets none.
pub const DEFAULT_SYSTEM: &str = "You continue a transcript of a robot planner. Reply with the text that comes next on the current line only.";

/// The request's `messages`.
pub fn messages(spec: &PlannerSpec, req: &PlanRequest) -> Vec<Json> {
    let mut out = vec![];
    let system = spec.system.as_deref().unwrap_or(DEFAULT_SYSTEM);
    if !system.is_empty() {
        out.push(json!({"role": "system", "content": system}));
    }
    match spec.messages {
        MessageLayout::Single => out.push(json!({"role": "user", "content": req.prompt})),
        MessageLayout::Turns => out.extend(
            turns(req.task, req.prompt)
                .into_iter()
                .map(|(role, content)| json!({"role": role, "content": content})),
        ),
    }
    out
}

/// The prompt as alternating turns. A line is the planner's when the
/// format parses it as a kind with a cue and the line starts with that
/// cue: the cue stays with the user's turn, the rest of the line is the
/// assistant's. The user turns and the assistant turns, joined, are the
/// prompt again, up to the newlines after the assistant's lines.
pub fn turns(task: &CompiledTask, prompt: &str) -> Vec<(&'static str, String)> {
    let fmt = &task.format.format;
    let mut out = vec![];
    let mut user = String::new();
    for line in prompt.split_inclusive('\n') {
        let body = line.strip_suffix('\n').unwrap_or(line);
        let split = fmt.match_line(body).and_then(|m| {
            fmt.kinds[m.matched.kind].cue.as_ref()?;
            let cue = fmt.cue_text(m.matched.kind, &m.matched.data).ok()?;
            let rest = body.strip_prefix(cue.as_str())?;
            (!rest.trim().is_empty()).then(|| (cue.len(), rest.trim().to_string()))
        });
        match split {
            Some((cue_len, said)) => {
                user.push_str(&body[..cue_len]);
                let said_before = std::mem::take(&mut user);
                out.push(("user", said_before.trim_start_matches('\n').to_string()));
                out.push(("assistant", said));
            }
            None => user.push_str(line),
        }
    }
    let user = user.trim_start_matches('\n').to_string();
    if !user.is_empty() || out.is_empty() {
        out.push(("user", user));
    }
    out
}
