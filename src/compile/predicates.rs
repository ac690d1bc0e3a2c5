//! An env's own predicates and derived functions: each name is new (no
//! built-in, fact, number or predicate is hidden), each definition parses,
//! names only what the world, its parameters and the other predicates and
//! functions offer, a predicate's is a condition and a function's is of
//! its `returns:` type, and none calls itself, directly or through others
//! (so evaluating one always ends).

use super::scope::{PredicateSig, Scope, Want, check_expr, returns_ty};
use super::types::{Ty, arg_fits};
use super::{Compiler, node_at};
use crate::env::{
    BUILTIN_FUNCTIONS, Predicate, Returns, Vocab, WORLD_FUNCTIONS, is_world_var, kind_functions,
};
use crate::error::Diagnostic;
use crate::lang::LangError;
use crate::lang::expr::{self, Expr, ExprKind};
use crate::spec::Spanned;
use crate::spec::types::ArgType;
use crate::spec::types::EnvSpec;
use crate::spec::yaml::{Node, NodeValue};
use indexmap::IndexMap;

/// Words the expression language reserves.
const RESERVED: &[&str] = &[
    "and", "or", "not", "in", "all", "any", "true", "false", "none",
];

/// One definition as written: a predicate's or a function's.
struct Def<'s> {
    name: &'s str,
    /// `predicates` or `functions`.
    section: &'static str,
    params: &'s IndexMap<String, ArgType>,
    def: &'s Spanned<String>,
    /// A function's `returns:` as written.
    returns: Option<&'s Spanned<String>>,
}

impl Compiler {
    /// The env's predicates and derived functions, checked; problems go
    /// to `diags`.
    pub(super) fn predicates(
        &self,
        spec: &EnvSpec,
        node: &Node,
        vocab: &Vocab,
        diags: &mut Vec<Diagnostic>,
    ) -> Vec<Predicate> {
        let mut out = vec![];
        // The key's own span (`clear:`), else the map's.
        let key_span = |section: &str, name: &str| {
            let keys = node_at(node, &[section]).and_then(|n| match &n.value {
                NodeValue::Map(entries) => entries
                    .iter()
                    .find(|(k, _)| matches!(&k.value, NodeValue::Scalar(s) if s == name))
                    .map(|(k, _)| k.span),
                _ => None,
            });
            keys.unwrap_or(node.span)
        };
        let defs: Vec<Def> = spec
            .predicates
            .iter()
            .map(|(name, p)| Def {
                name,
                section: "predicates",
                params: &p.params,
                def: &p.def,
                returns: None,
            })
            .chain(spec.functions.iter().map(|(name, f)| Def {
                name,
                section: "functions",
                params: &f.params,
                def: &f.def,
                returns: Some(&f.returns),
            }))
            .collect();
        // What each function returns (an unknown type is reported below;
        // its calls are then typed as any value).
        let returns: Vec<Option<Returns>> = defs
            .iter()
            .map(|d| d.returns.map(|r| Returns::parse(&r.value)))
            .map(|r| r.map(|r| r.unwrap_or(Returns::One(ArgType::Str))))
            .collect();
        // Every predicate and function may call every other (cycles are
        // refused below).
        let mut scope = Scope::world(vocab, spec.skills.keys().cloned().collect());
        let declared = defs.iter().map(|d| {
            let mut sig = PredicateSig::typed(d.name, d.params.values().copied());
            if let Some(w) = d.returns {
                sig.returns = Returns::parse(&w.value).map_or(Ty::Any, returns_ty);
            }
            sig.typed_args = Some(d.params.values().copied().collect());
            sig
        });
        let facts = std::mem::take(&mut scope.predicates);
        scope.predicates = declared.chain(facts).collect();
        scope.add_function_names();
        let mut defs_kept: Vec<&Def> = vec![];
        for (d, ret) in defs.iter().zip(&returns) {
            let what = if d.returns.is_some() {
                "function"
            } else {
                "predicate"
            };
            let name = d.name;
            let clash = (d.section == "functions" && spec.predicates.contains_key(name))
                .then(|| format!("has the name of the predicate `{name}`"));
            if let Some(why) = bad_name(name, vocab).or(clash) {
                diags.push(
                    self.diag(key_span(d.section, name), format!("{what} `{name}` {why}"))
                        .with_hint(match what {
                            "function" => "name it with letters, digits and `_`, unlike any built-in function or predicate",
                            _ => "name it with letters, digits and `_`, unlike any built-in function",
                        }),
                );
                continue;
            }
            for param in d.params.keys() {
                if scope.has_var(param) {
                    diags.push(self.diag(
                        key_span(d.section, name),
                        format!(
                            "parameter `{param}` of `{name}` hides the world's `{param}`: rename it"
                        ),
                    ));
                }
            }
            if let Some(r) = d.returns
                && Returns::parse(&r.value).is_none()
            {
                let hint = match r.value.trim() {
                    "bool" => {
                        "a true-or-false definition is a predicate: declare it under `predicates:`"
                            .to_string()
                    }
                    _ => format!(
                        "a function returns one of {}",
                        Returns::WRITTEN
                            .iter()
                            .map(|w| format!("`{w}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                };
                diags.push(
                    self.diag(r.span, format!("function `{name}` returns `{}`, which is not a type a function can return", r.value))
                        .with_hint(hint),
                );
            }
            let params: Vec<(String, _)> = d.params.iter().map(|(n, t)| (n.clone(), *t)).collect();
            let scope = scope.clone().with_params(&params);
            let body = match expr::parse(&d.def.value) {
                Ok(e) => e,
                Err(e) => {
                    diags.push(self.lang_diag_s(d.def, e));
                    continue;
                }
            };
            let errs = match ret {
                None => check_expr(&body, &scope, Want::Condition("a predicate's definition")),
                Some(_) => check_expr(&body, &scope, Want::Value),
            };
            let typed = errs.is_empty();
            for e in errs {
                diags.push(self.lang_diag_s(d.def, e));
            }
            if let (Some(r), Some(written), true) = (ret, d.returns, typed)
                && Returns::parse(&written.value).is_some()
            {
                let t = scope.infer(&body, &mut vec![]);
                if !returns_fit(*r, &t) {
                    let hint = match t {
                        Ty::Bool => "a true-or-false definition is a predicate: declare it under `predicates:`".to_string(),
                        _ => format!("make `def` give {}, or say what it gives in `returns:`", r.describe()),
                    };
                    diags.push(
                        self.lang_diag_s(
                            d.def,
                            LangError::new(
                                format!(
                                    "function `{name}` returns {}, but its definition gives {}",
                                    r.describe(),
                                    t.describe()
                                ),
                                body.span,
                            )
                            .hint(hint),
                        ),
                    );
                }
            }
            defs_kept.push(d);
            out.push(Predicate {
                name: name.to_string(),
                params,
                body,
                returns: *ret,
            });
        }
        let graph = call_graph(&out);
        let cyclic = cycles(&out, &graph);
        for (p, d) in out.iter().zip(&defs_kept) {
            if let Some(path) = cyclic.get(&p.name) {
                let what = p.what();
                diags.push(
                    self.diag(
                        d.def.span,
                        format!(
                            "{what} `{}` calls itself ({}): {}",
                            p.name,
                            path.join(" -> "),
                            match what {
                                "function" => "functions and predicates cannot recurse",
                                _ => "predicates cannot recurse",
                            }
                        ),
                    )
                    .with_hint(match what {
                        "function" => "say it with a filter, `count` or `first` over a list, or define the bounded cases one by one",
                        _ => "say it with `all` / `any` over a list, or define the bounded cases one by one",
                    }),
                );
            }
        }
        if cyclic.is_empty() {
            let limit = crate::env::world::MAX_PREDICATE_DEPTH;
            if let Some(chain) = deepest_chain(&out, &graph).filter(|c| c.len() > limit) {
                let at = out.iter().position(|p| p.name == chain[0]).unwrap_or(0);
                let def = defs_kept[at].def;
                diags.push(
                    self.diag(
                        def.span,
                        format!(
                            "{} `{}` opens a chain of {} predicate calls ({} -> ... -> {}): at most {limit} may be open at once",
                            out[at].what(),
                            chain[0],
                            chain.len(),
                            chain[0],
                            chain[chain.len() - 1]
                        ),
                    )
                    .with_hint("define the deep predicates directly, without going through the chain"),
                );
            }
        }
        out
    }
}

/// Whether a definition of type `t` gives what `r` says (what check cannot
/// tell is allowed; the world checks the value when it is made).
fn returns_fit(r: Returns, t: &Ty) -> bool {
    match (r, t) {
        (_, Ty::Any) => true,
        (Returns::One(a), t) => arg_fits(a, t),
        (Returns::List(a), Ty::List(item)) => {
            matches!(**item, Ty::Any) || (!matches!(**item, Ty::None) && arg_fits(a, item))
        }
        _ => false,
    }
}

/// The longest chain of calls among predicates that do not recurse: the
/// most calls that can be open at once while one is evaluated.
fn deepest_chain(all: &[Predicate], edges: &[Vec<usize>]) -> Option<Vec<String>> {
    // Longest chain from each predicate (itself included) and its next
    // link, filled in post-order by an explicit stack (no recursion).
    let mut best: Vec<Option<(usize, Option<usize>)>> = vec![None; all.len()];
    for root in 0..all.len() {
        let mut stack = vec![(root, false)];
        while let Some((at, children_done)) = stack.pop() {
            if best[at].is_some() {
                continue;
            }
            if children_done {
                let next = edges[at]
                    .iter()
                    .filter_map(|&to| best[to].map(|(len, _)| (len, to)))
                    .max_by_key(|&(len, _)| len);
                best[at] = Some((1 + next.map_or(0, |(len, _)| len), next.map(|(_, to)| to)));
            } else {
                stack.push((at, true));
                stack.extend(
                    edges[at]
                        .iter()
                        .filter(|&&to| best[to].is_none())
                        .map(|&to| (to, false)),
                );
            }
        }
    }
    let start = (0..all.len()).max_by_key(|&i| best[i].map_or(0, |(len, _)| len))?;
    let mut chain = vec![all[start].name.clone()];
    let mut at = start;
    while let Some((_, Some(next))) = best[at] {
        chain.push(all[next].name.clone());
        at = next;
    }
    Some(chain)
}

/// Why a predicate name cannot be used, if it cannot.
fn bad_name(name: &str, vocab: &Vocab) -> Option<String> {
    let ident = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !ident {
        return Some("is not a name the expression language can call".into());
    }
    if RESERVED.contains(&name) {
        return Some("is a word of the expression language".into());
    }
    if WORLD_FUNCTIONS
        .iter()
        .chain(BUILTIN_FUNCTIONS)
        .any(|f| f.name == name)
    {
        return Some(format!("would hide the built-in function `{name}`"));
    }
    if vocab.facts.contains_key(name) {
        return Some(format!("has the name of the declared fact `{name}`"));
    }
    if vocab.numbers.contains_key(name) {
        return Some(format!("has the name of the declared number `{name}`"));
    }
    if vocab.attributes.iter().any(|a| a == name) {
        return Some(format!("has the name of the objects' attribute `{name}`"));
    }
    if kind_functions(vocab).iter().any(|k| k == name) || is_world_var(vocab, name) {
        return Some(format!("would hide the world's `{name}`"));
    }
    None
}

/// The predicates an expression calls.
fn calls<'a>(e: &'a Expr, out: &mut Vec<&'a str>) {
    match &e.kind {
        ExprKind::Call(n, args) => {
            out.push(n);
            args.iter().for_each(|a| calls(a, out));
        }
        ExprKind::Var(n) => out.push(n),
        ExprKind::Lit(_) => {}
        // `x.name` may call `name(x)`.
        ExprKind::Field(b, n) => {
            out.push(n);
            calls(b, out);
        }
        ExprKind::Not(b) => calls(b, out),
        ExprKind::Index(a, b) | ExprKind::Cmp(_, a, b) | ExprKind::Arith(_, a, b) => {
            calls(a, out);
            calls(b, out);
        }
        ExprKind::List(items) | ExprKind::And(items) | ExprKind::Or(items) => {
            items.iter().for_each(|i| calls(i, out))
        }
        ExprKind::Quant { domain, body, .. }
        | ExprKind::Filter {
            domain, cond: body, ..
        } => {
            calls(domain, out);
            calls(body, out);
        }
    }
}

/// The call graph: for each predicate, the indices of the predicates its
/// definition calls (each once, in order).
fn call_graph(all: &[Predicate]) -> Vec<Vec<usize>> {
    let index: std::collections::HashMap<&str, usize> = all
        .iter()
        .enumerate()
        .map(|(i, p)| (p.name.as_str(), i))
        .collect();
    all.iter()
        .map(|p| {
            let mut names = vec![];
            calls(&p.body, &mut names);
            let mut to: Vec<usize> = names.iter().filter_map(|n| index.get(n).copied()).collect();
            to.sort_unstable();
            to.dedup();
            to
        })
        .collect()
}

/// Every predicate on a cycle of calls, with one such cycle (`a -> b ->
/// a`): one depth-first walk of the call graph, linear in its size.
fn cycles(
    all: &[Predicate],
    edges: &[Vec<usize>],
) -> std::collections::HashMap<String, Vec<String>> {
    use std::collections::HashMap;
    // 0: unseen, 1: on the current path, 2: done.
    let mut state = vec![0u8; all.len()];
    let mut found: HashMap<String, Vec<String>> = HashMap::new();
    for root in 0..all.len() {
        if state[root] != 0 {
            continue;
        }
        // (node, next edge to follow); the path is the stack's nodes.
        let mut stack: Vec<(usize, usize)> = vec![(root, 0)];
        state[root] = 1;
        while let Some(&mut (at, ref mut next)) = stack.last_mut() {
            if let Some(&to) = edges[at].get(*next) {
                *next += 1;
                match state[to] {
                    0 => {
                        state[to] = 1;
                        stack.push((to, 0));
                    }
                    1 => {
                        // A back edge: the path from `to` to here, and back.
                        let from = stack.iter().position(|(n, _)| *n == to).unwrap_or(0);
                        let mut path: Vec<String> = stack[from..]
                            .iter()
                            .map(|(n, _)| all[*n].name.clone())
                            .collect();
                        path.push(all[to].name.clone());
                        for (n, _) in &stack[from..] {
                            found.entry(all[*n].name.clone()).or_insert_with(|| {
                                // The cycle as seen from this predicate.
                                let k = path.iter().position(|x| *x == all[*n].name).unwrap_or(0);
                                let mut p: Vec<String> = path[k..path.len() - 1].to_vec();
                                p.extend_from_slice(&path[..k]);
                                p.push(all[*n].name.clone());
                                p
                            });
                        }
                    }
                    _ => {}
                }
            } else {
                state[at] = 2;
                stack.pop();
            }
        }
    }
    found
}
