//! Humans in the loop: a person at the terminal, or a script in the task file
//! (answers in order, remarks at given steps).

use crate::error::{Error, Result};
use crate::spec::types::HumanSpec;
use std::io::{BufRead, Write};

/// An unprompted remark.
#[derive(Clone, Debug, PartialEq)]
pub struct Remark {
    /// What the human says.
    pub say: String,
    /// Index of the task interjection whose goal now applies, if it sets one.
    pub goal: Option<usize>,
}

/// A human that answers questions and may interject.
pub trait Human: Send {
    /// The answer to the planner's question.
    fn answer(&mut self, question: &str) -> Result<String>;
    /// A remark after the action of `step`, if any.
    fn remark(&mut self, step: u32) -> Result<Option<Remark>>;
    /// Called when an episode starts.
    fn reset(&mut self) {}
}

/// Said when a scripted human has no answers left and the task names none.
pub const DEFAULT_ANSWER: &str = "Yes.";

/// A human scripted by the task file.
#[derive(Clone, Debug, Default)]
pub struct Scripted {
    spec: HumanSpec,
    next: usize,
}

impl Scripted {
    /// A script from the task's `human:`.
    pub fn new(spec: &HumanSpec) -> Scripted {
        Scripted {
            spec: spec.clone(),
            next: 0,
        }
    }
}

impl Human for Scripted {
    fn answer(&mut self, _question: &str) -> Result<String> {
        let a = self
            .spec
            .answers
            .get(self.next)
            .cloned()
            .or_else(|| self.spec.default_answer.clone())
            .unwrap_or_else(|| DEFAULT_ANSWER.to_string());
        self.next += 1;
        Ok(a)
    }

    fn remark(&mut self, step: u32) -> Result<Option<Remark>> {
        Ok(self
            .spec
            .interjections
            .iter()
            .enumerate()
            .find(|(_, i)| i.at_step == step)
            .map(|(k, i)| Remark {
                say: i.say.clone(),
                goal: i.goal.as_ref().map(|_| k),
            }))
    }

    fn reset(&mut self) {
        self.next = 0;
    }
}

/// The person at the terminal: questions and a chance to interject go to stderr, answers come from stdin.
#[derive(Clone, Debug, Default)]
pub struct Terminal;

fn read_line(prompt: &str) -> Result<String> {
    let mut err = std::io::stderr();
    let _ = write!(err, "{prompt}");
    let _ = err.flush();
    let mut line = String::new();
    let n = std::io::stdin()
        .lock()
        .read_line(&mut line)
        .map_err(|e| Error::io("stdin", e))?;
    if n == 0 {
        return Err(Error::input("stdin closed while waiting for the human"));
    }
    Ok(line.trim_end_matches(['\n', '\r']).to_string())
}

impl Human for Terminal {
    fn answer(&mut self, question: &str) -> Result<String> {
        read_line(&format!("\n[robot asks] {question}\nHuman: "))
    }

    fn remark(&mut self, step: u32) -> Result<Option<Remark>> {
        let said = read_line(&format!(
            "\n[after step {step}] anything to add? (Enter for nothing) Human: "
        ))?;
        Ok((!said.trim().is_empty()).then_some(Remark {
            say: said,
            goal: None,
        }))
    }
}
