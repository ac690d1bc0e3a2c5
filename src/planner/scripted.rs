//! Completions from a list or a file, in order.

use super::{Completion, PlanRequest, Planner, PlannerError, relative_to};
use crate::error::{Error, Result};
use crate::source::{MAX_TRANSCRIPT_BYTES, read_text};
use crate::spec::types::PlannerSpec;
use std::path::Path;

/// The scripted planner.
pub struct Scripted {
    lines: Vec<String>,
    next: usize,
}

impl Scripted {
    /// Reads the planner's `completions:` and `file:`.
    pub fn new(spec: &PlannerSpec, path: Option<&Path>) -> Result<Scripted> {
        let mut lines = spec.completions.clone();
        if let Some(f) = &spec.file {
            let p = relative_to(path, f);
            let text = read_text(&p, MAX_TRANSCRIPT_BYTES).map_err(|e| Error::read(&p, &e))?;
            lines.extend(text.lines().map(str::to_string));
        }
        Ok(Scripted { lines, next: 0 })
    }
}

impl Planner for Scripted {
    fn complete(&mut self, _req: &PlanRequest) -> std::result::Result<Completion, PlannerError> {
        let Some(line) = self.lines.get(self.next) else {
            return Err(PlannerError::Exhausted(format!(
                "the script has no completion {} (it has {})",
                self.next + 1,
                self.lines.len()
            )));
        };
        self.next += 1;
        Ok(Completion {
            text: line.clone(),
            attempts: 1,
            calls: 1,
            ..Completion::default()
        })
    }

    fn reset(&mut self) {
        self.next = 0;
    }
}
