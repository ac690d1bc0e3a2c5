//! A task's scene: the sampler's draws, start facts, requirement and
//! slots checked in their scopes, and seed 0's scene drawn at check time.

use crate::compile::names;
use crate::compile::scope::{Scope, Want};
use crate::compile::types::{Names, Ty};
use crate::compile::{Compiler, key_at};
use crate::env::Vocab;
use crate::env::scene::{Sampler, fact_shape_ok};
use crate::error::Diagnostic;
use crate::lang::LangError;
use crate::lang::expr::Expr;
use crate::spec::types::{Backend, TaskSpec};
use crate::spec::yaml::Node;
use indexmap::IndexMap;

impl Compiler {
    /// The goal the scene must not meet at the start (`scene.unsolved`),
    /// where the start has a world to read it in.
    pub(super) fn unsolved(
        &self,
        spec: &TaskSpec,
        node: &Node,
        vocab: &Vocab,
        goal: Option<&Expr>,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Expr> {
        if !spec.scene.unsolved {
            return None;
        }
        if vocab.backend == Backend::Process {
            diags.push(
                self.diag(key_at(node, &["scene", "unsolved"]).map_or(spec.goal.span, |k| k.span), "`scene.unsolved` needs a start whose world the goal can be read in, and a process env's goal reads what the env reports after an answer")
                    .with_hint("leave `unsolved` out for a process env (its game decides its start)"),
            );
            return None;
        }
        goal.cloned()
    }

    /// The scene sampler (draws, start facts, requirement, slots), the
    /// names it defines for the instruction, goal and flow, and their types.
    pub(super) fn sampler(
        &self,
        spec: &TaskSpec,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) -> (Sampler, Vec<String>, IndexMap<String, Ty>) {
        let mut sampler = Sampler::default();
        let mut scope = Scope::sampler(vocab);
        let mut defined: IndexMap<String, Ty> = IndexMap::new();
        for (name, s) in &spec.scene.draw {
            // A draw of locations names places; any other draw, objects.
            let mut ty = Ty::List(Box::new(Ty::Text(Some(Names::Object))));
            if let Some(e) = self.checked_expr(s, &scope, Want::Value, diags) {
                let loc = Ty::Text(Some(Names::Location));
                let drawn = match scope.infer(&e, &mut vec![]) {
                    Ty::List(item) => *item,
                    one => one,
                };
                if drawn == loc {
                    ty = Ty::List(Box::new(loc));
                }
                for err in names::check_drawn_literals(&e, vocab)
                    .into_iter()
                    .chain(names::check_sample_counts(&e))
                {
                    diags.push(self.lang_diag_s(s, err));
                }
                sampler.draws.push((name.clone(), e));
            }
            scope = scope.with(name, ty.clone());
            defined.insert(name.clone(), ty);
        }
        // An env predicate in `start` is a condition the start must meet.
        let facts = scope.start_facts();
        for s in &spec.scene.start {
            if let Some(e) = self.checked_expr(s, &facts, Want::Value, diags) {
                if fact_shape_ok(&e, vocab) {
                    sampler.start.push(e);
                } else {
                    diags.push(self.lang_diag_s(s, LangError::new("not a start fact", e.span).hint("a start fact is on(a, b), in(a, b), at(a, location), a fact or predicate of the env, `and` of facts, or `all x in s: fact`")));
                }
            }
        }
        if let Some(r) = &spec.scene.require {
            sampler.require = self.checked_expr(r, &scope, Want::Condition("`require`"), diags);
        }
        for (name, s) in &spec.slots {
            let mut ty = Ty::Any;
            if let Some(e) = self.checked_expr(s, &scope, Want::Value, diags) {
                for err in names::check_sample_counts(&e) {
                    diags.push(self.lang_diag_s(s, err));
                }
                ty = scope.infer(&e, &mut vec![]);
                sampler.slots.push((name.clone(), e));
            }
            scope = scope.with(name, ty.clone());
            defined.insert(name.clone(), ty);
        }
        let names = spec
            .scene
            .draw
            .keys()
            .chain(spec.slots.keys())
            .cloned()
            .collect();
        (sampler, names, defined)
    }

    /// The scene of seed 0 can be made: a start that rests objects in a
    /// circle, or a `require` no draw meets, is refused here rather than
    /// at run time (other seeds may still fail; those episodes end as
    /// `spec_error`).
    pub(super) fn first_scene(
        &self,
        spec: &TaskSpec,
        sampler: &Sampler,
        vocab: &std::sync::Arc<Vocab>,
        diags: &mut Vec<Diagnostic>,
    ) {
        if sampler.draws.is_empty() && sampler.start.is_empty() && sampler.require.is_none() {
            return;
        }
        let Err(e) = crate::env::scene::sample(sampler, vocab, 0) else {
            return;
        };
        let at = if let Some(i) = e
            .field
            .strip_prefix("scene.start[")
            .and_then(|r| r.trim_end_matches(']').parse::<usize>().ok())
        {
            spec.scene.start.get(i)
        } else if e.field == "scene.start" {
            spec.scene.start.first()
        } else if e.field == "scene.require" {
            spec.scene.require.as_ref()
        } else if e.field == "goal" {
            Some(&spec.goal)
        } else if let Some(d) = e.field.strip_prefix("scene.draw.") {
            spec.scene.draw.get(d)
        } else if let Some(d) = e.field.strip_prefix("slots.") {
            spec.slots.get(d)
        } else {
            None
        };
        let msg = format!("the scene of seed 0 cannot be made: {}", e.error.message);
        match at {
            Some(s) => diags.push(
                self.lang_diag_s(s, LangError::new(msg, e.error.span))
                    .with_hint("a check draws seed 0's scene; every seed's must be possible"),
            ),
            None => diags.push(self.diag(spec.goal.span, msg)),
        }
    }
}
