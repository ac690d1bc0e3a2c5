//! The one table of what an expression may name, with each name's type:
//! the names (world state, draws, slots, flow names, event kinds), the
//! functions (signatures from env, each with what it returns), the env's
//! predicates and facts. One constructor per context (sampler, start facts,
//! world, predicate bodies, flow, `when` guards) and one check,
//! [`check_expr`], that every compiler pass calls: the names first, then,
//! when they are all known, the types.

use super::CompiledFormat;
use super::names;
use super::types::{Names, Ty, arg_ty, kind_ty, slot_ty};
use crate::env::{
    BUILTIN_FUNCTIONS, FACT_FUNCTIONS, HUMAN_CHANNEL, Param, Predicate, Returns, SAMPLER_FUNCTIONS,
    Signature, Vocab, WORLD_FUNCTIONS, channels, kind_functions, world_vars,
};
use crate::error::Diagnostic;
use crate::lang::LangError;
use crate::lang::expr::{self, Expr};
use crate::lang::flow::STATEMENT_WORDS;
use crate::record::ACT;
use crate::spec::Spanned;
use crate::spec::types::ArgType;
use indexmap::IndexMap;
use std::collections::HashMap;

/// A predicate, derived function, declared fact, number or attribute as
/// the checker sees it: a name, the kinds of its parameters and the type
/// of its value.
#[derive(Clone, Debug)]
pub struct PredicateSig {
    pub name: String,
    pub params: Vec<Param>,
    /// What a call gives: `Bool` for predicates and facts, `Int` for
    /// numbers and attributes, a function's declared type.
    pub returns: Ty,
    /// The declared parameter types of an env's own predicate or function,
    /// against which the argument types are checked.
    pub typed_args: Option<Vec<ArgType>>,
}

impl PredicateSig {
    /// The signature of a defined predicate or function.
    pub fn of(p: &Predicate) -> PredicateSig {
        PredicateSig {
            name: p.name.clone(),
            params: p.param_kinds(),
            returns: p.returns.map_or(Ty::Bool, returns_ty),
            typed_args: Some(p.params.iter().map(|(_, t)| *t).collect()),
        }
    }

    /// The signature of a predicate or fact with these typed parameters.
    pub fn typed(name: &str, params: impl IntoIterator<Item = ArgType>) -> PredicateSig {
        PredicateSig {
            name: name.to_string(),
            params: params.into_iter().map(Param::of).collect(),
            returns: Ty::Bool,
            typed_args: None,
        }
    }
}

/// The type of a derived function's value.
pub fn returns_ty(r: Returns) -> Ty {
    match r {
        Returns::One(t) => arg_ty(t),
        Returns::List(t) => Ty::List(Box::new(arg_ty(t))),
    }
}

/// What an expression may refer to, and the type of each thing.
#[derive(Clone, Debug)]
pub struct Scope<'a> {
    /// Every name with its type, in the order hints list them.
    pub(super) vars: IndexMap<String, Ty>,
    /// Functions (the builtins last).
    pub(super) funcs: Vec<Signature>,
    /// Colored kinds usable as `kind(color)` functions.
    pub(super) kind_funcs: Vec<String>,
    /// Names whose fields are checked (event kinds, `act`): their fields
    /// are those of their `Ty::Record`.
    pub(super) records: Vec<String>,
    /// Forms of record kinds, for checking `x.form == "..."`.
    pub(super) forms: HashMap<String, Vec<String>>,
    /// The vocabulary, for checking literal names.
    pub(super) vocab: &'a Vocab,
    /// The env's skills, for `skill` literals.
    pub(super) skills: Vec<String>,
    /// Words that start flow statements: a bare one in a condition means the
    /// condition ran into the next statement.
    pub(super) statement_words: &'static [&'static str],
    /// The env's predicates and declared facts.
    pub(super) predicates: Vec<PredicateSig>,
}

/// What a checked expression must be.
#[derive(Clone, Copy, Debug)]
pub enum Want<'w> {
    /// Any value.
    Value,
    /// True or false; the words name it in messages ("the goal").
    Condition(&'w str),
}

/// Checks an expression in a scope: every name and function is known, with
/// the right arguments and literals; then (if so) its type is what is
/// wanted. Returns every problem found.
pub fn check_expr(e: &Expr, scope: &Scope, want: Want) -> Vec<LangError> {
    let mut errs = names::check(e, scope);
    if errs.is_empty() {
        match want {
            Want::Condition(what) => scope.condition(e, what, &mut errs),
            Want::Value => {
                scope.infer(e, &mut errs);
            }
        }
    }
    errs
}

impl<'a> Scope<'a> {
    fn empty(vocab: &'a Vocab, funcs: &[Signature]) -> Scope<'a> {
        Scope {
            vars: IndexMap::new(),
            funcs: funcs.iter().chain(BUILTIN_FUNCTIONS).copied().collect(),
            kind_funcs: vec![],
            records: vec![],
            forms: HashMap::new(),
            vocab,
            skills: vec![],
            statement_words: &[],
            predicates: vec![],
        }
    }

    /// What a scene sampler's draws, slots and `require` see.
    pub fn sampler(vocab: &'a Vocab) -> Scope<'a> {
        let mut s = Scope::empty(vocab, SAMPLER_FUNCTIONS);
        let list = |n| Ty::List(Box::new(Ty::Text(Some(n))));
        s.vars.insert("objects".into(), list(Names::Object));
        s.vars.insert("locations".into(), list(Names::Location));
        s.vars.insert("colors".into(), list(Names::Color));
        s
    }

    /// What start facts see: the sampler's names, the placing functions,
    /// the declared facts and the env's predicates (conditions the start
    /// must meet).
    pub fn start_facts(&self) -> Scope<'a> {
        let mut s = self.clone();
        let builtins = s.funcs.len() - BUILTIN_FUNCTIONS.len();
        s.funcs
            .splice(builtins..builtins, FACT_FUNCTIONS.iter().copied());
        s.predicates = fact_sigs(self.vocab);
        // Predicates only: a start fact is a condition, not a value.
        s.predicates.extend(
            self.vocab
                .predicates
                .iter()
                .filter(|p| p.returns.is_none())
                .map(PredicateSig::of),
        );
        s
    }

    /// What goals, preconditions, effects and channels see: the world's
    /// names and functions, the env's predicates and facts.
    pub fn world(vocab: &'a Vocab, skills: Vec<String>) -> Scope<'a> {
        let mut s = Scope::empty(vocab, WORLD_FUNCTIONS);
        for (name, kind) in world_vars(vocab) {
            s.vars.insert(name, kind_ty(kind, &[]));
        }
        s.kind_funcs = kind_functions(vocab);
        s.skills = skills;
        s.predicates = vocab.predicates.iter().map(PredicateSig::of).collect();
        s.add_function_names();
        s.predicates.extend(fact_sigs(vocab));
        for name in &vocab.attributes {
            let mut sig = PredicateSig::typed(name, [ArgType::Object]);
            sig.returns = Ty::Int;
            s.predicates.push(sig);
        }
        for (name, d) in &vocab.numbers {
            let mut sig = PredicateSig::typed(name, d.params.iter().map(|(_, t)| *t));
            sig.returns = Ty::Int;
            s.predicates.push(sig);
            if d.params.is_empty() {
                s.vars.insert(name.clone(), Ty::Int);
            }
        }
        s
    }

    /// Each derived function of no parameters as a name of its type (it
    /// is read bare, as a number of no parameters is).
    pub(super) fn add_function_names(&mut self) {
        let bare: Vec<(String, Ty)> = self
            .predicates
            .iter()
            .filter(|p| p.params.is_empty() && p.returns != Ty::Bool)
            .map(|p| (p.name.clone(), p.returns.clone()))
            .collect();
        for (name, ty) in bare {
            self.vars.entry(name).or_insert(ty);
        }
    }

    /// This scope with one more name (a later one of the same name wins).
    pub fn with(mut self, name: &str, ty: Ty) -> Scope<'a> {
        self.vars.insert(name.to_string(), ty);
        self
    }

    /// This scope with typed parameters as names.
    pub fn with_params(self, params: &[(String, ArgType)]) -> Scope<'a> {
        params.iter().fold(self, |s, (p, t)| s.with(p, arg_ty(*t)))
    }

    /// Whether a name is one of this scope's.
    pub fn has_var(&self, name: &str) -> bool {
        self.vars.contains_key(name)
    }

    /// What flow conditions see: this (world) scope, the episode's names,
    /// the channels, and each kind as a record of its slots (the action
    /// kind also has `skill`), and the `act` record.
    pub fn flow(&self, format: &CompiledFormat) -> Scope<'a> {
        let fmt = &format.format;
        let mut s = self
            .clone()
            .with("step", Ty::Int)
            .with("max_steps", Ty::Int)
            .with("channels", Ty::Record(self.channels()))
            .with("goal", Ty::Bool);
        for (ki, k) in fmt.kinds.iter().enumerate() {
            let mut fields: IndexMap<String, Ty> = IndexMap::new();
            fields.insert("form".into(), Ty::Text(None));
            fields.insert("step".into(), Ty::Int);
            if fmt.roles.action == Some(ki) {
                fields.insert("skill".into(), Ty::Text(Some(Names::Skill)));
            }
            for p in k.cue.iter().chain(k.forms.iter().map(|f| &f.pattern)) {
                for slot in p.slots() {
                    fields
                        .entry(slot.name.clone())
                        .or_insert_with(|| slot_ty(&slot.ty));
                }
            }
            s = s.with(&k.name, Ty::Record(fields));
            s.records.push(k.name.clone());
            // A kind of a single `pattern:` records no form: no name
            // compares equal to its `form` (it is `none`).
            let forms = match k.single {
                true => vec![],
                false => k.forms.iter().map(|f| f.name.clone()).collect(),
            };
            s.forms.insert(k.name.clone(), forms);
        }
        let act = [
            ("ok", Ty::Bool),
            ("skill", Ty::Text(Some(Names::Skill))),
            ("detail", Ty::Text(None)),
            ("step", Ty::Int),
        ];
        let act = act.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
        s = s.with(ACT, Ty::Record(act));
        s.records.push(ACT.into());
        s.statement_words = STATEMENT_WORDS;
        s
    }

    /// The channels as a record of whether each is on.
    fn channels(&self) -> IndexMap<String, Ty> {
        let mut c: IndexMap<String, Ty> = channels(self.vocab)
            .iter()
            .map(|c| (c.to_string(), Ty::Bool))
            .collect();
        c.insert(HUMAN_CHANNEL.into(), Ty::Bool);
        c
    }

    /// What a form's `when` guard sees: this (flow) scope and the fields of
    /// the kind's events (every form's slots: a constant form's guard reads
    /// the same event data), the form's own slots' types first.
    pub fn guard(&self, kind: &crate::prompt::format::Kind, form: usize) -> Scope<'a> {
        let mut s = self.clone();
        let own = kind.forms[form].pattern.slots();
        let others = kind.forms.iter().flat_map(|g| g.pattern.slots());
        for slot in own {
            s.vars.insert(slot.name.clone(), slot_ty(&slot.ty));
        }
        for slot in others {
            s.vars
                .entry(slot.name.clone())
                .or_insert_with(|| slot_ty(&slot.ty));
        }
        s
    }

    /// The fields of a record name whose fields are checked.
    pub(super) fn record_fields(&self, name: &str) -> Option<Vec<&str>> {
        if !self.records.iter().any(|r| r == name) {
            return None;
        }
        match self.vars.get(name) {
            Some(Ty::Record(f)) => Some(f.keys().map(String::as_str).collect()),
            _ => Some(vec![]),
        }
    }

    /// The type of a call of `name` with arguments of these types.
    pub(super) fn call_ty(&self, name: &str, args: &[Ty]) -> Ty {
        if let Some(p) = self.predicates.iter().find(|p| p.name == name) {
            return p.returns.clone();
        }
        if let Some(f) = self.funcs.iter().find(|f| f.name == name) {
            return kind_ty(f.returns, args);
        }
        if self.kind_funcs.iter().any(|k| k == name) {
            return Ty::Text(Some(Names::Object));
        }
        Ty::Any
    }
}

/// The declared facts as predicates (true or false of their parameters).
fn fact_sigs(vocab: &Vocab) -> Vec<PredicateSig> {
    vocab
        .facts
        .iter()
        .map(|(name, params)| PredicateSig::typed(name, params.iter().map(|(_, t)| *t)))
        .collect()
}

impl super::Compiler {
    /// An expression parsed and checked in a scope (with diagnostics for
    /// what is wrong); `None` only if it does not parse.
    pub(super) fn checked_expr(
        &self,
        s: &Spanned<String>,
        scope: &Scope,
        want: Want,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Expr> {
        match expr::parse(&s.value) {
            Ok(e) => {
                for err in check_expr(&e, scope, want) {
                    diags.push(self.lang_diag_s(s, err));
                }
                Some(e)
            }
            Err(e) => {
                diags.push(self.lang_diag_s(s, e));
                None
            }
        }
    }
}
