//! Tidy tests that keep the architecture true: every import in `src/`
//! points down the layer order declared once in ARCHITECTURE.md, the crate
//! root declares exactly the modules of that order, and the code map names
//! every source file (and only files that exist).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const DOC: &str = "ARCHITECTURE.md";

/// The layer order: the first line of ARCHITECTURE.md that is only
/// backticked module names joined by `<`.
fn layers(doc: &str) -> Vec<String> {
    doc.lines()
        .map(str::trim)
        .find(|l| l.starts_with('`') && l.contains("` < `"))
        .map(|l| {
            l.split('<')
                .map(|m| m.trim().trim_matches('`').to_string())
                .collect()
        })
        .unwrap_or_default()
}

/// Every `.rs` file under `src/`, relative to it, sorted.
fn sources(dir: &Path) -> Vec<PathBuf> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<PathBuf>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(base, &p, out);
            } else if p.extension().is_some_and(|e| e == "rs") {
                out.push(p.strip_prefix(base).unwrap().to_path_buf());
            }
        }
    }
    let mut out = vec![];
    walk(dir, dir, &mut out);
    out
}

/// The module path of a source file: `compile/flow.rs` -> [compile, flow].
fn module_path(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|c| c.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|l| l == "mod") {
        parts.pop();
    }
    parts
}

/// Source text without comments and string literals (so a path in a doc
/// comment or a message is not an import).
fn code_only(src: &str) -> String {
    let mut out = String::with_capacity(src.len());
    let b = src.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                i += 2;
                while i + 1 < b.len() && !(b[i] == b'*' && b[i + 1] == b'/') {
                    if b[i] == b'\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
                i += 2;
            }
            b'"' => {
                out.push('"');
                i += 1;
                while i < b.len() && b[i] != b'"' {
                    if b[i] == b'\\' {
                        i += 1;
                    }
                    if i < b.len() && b[i] == b'\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
                out.push('"');
                i += 1;
            }
            b'\'' if b.get(i + 2) == Some(&b'\'') => {
                out.push_str("' '");
                i += 3;
            }
            // Non-ASCII bytes (in comments or strings) become spaces: the
            // scan below walks bytes and slices at any of them.
            c => {
                out.push(if c.is_ascii() { c as char } else { ' ' });
                i += 1;
            }
        }
    }
    out
}

/// The top-level modules a file refers to through `crate::` and `super::`
/// paths (grouped imports included), with the line of each reference.
fn references(rel: &Path, src: &str) -> Vec<(String, usize)> {
    let here = module_path(rel);
    let code = code_only(src);
    let line_of = |at: usize| code[..at].matches('\n').count() + 1;
    let mut out = vec![];
    // Depths at which inline `mod name {` blocks opened: each adds a level for `super::`.
    let mut inline: Vec<usize> = vec![];
    let mut depth = 0usize;
    let mut i = 0;
    let b = code.as_bytes();
    while i < b.len() {
        let rest = &code[i..];
        let boundary = i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if boundary && (rest.starts_with("mod ") || rest.starts_with("pub mod ")) {
            let head: &str = rest.split(['{', ';']).next().unwrap_or("");
            if rest[head.len()..].starts_with('{') {
                inline.push(depth);
            }
        }
        if boundary && (rest.starts_with("crate::") || rest.starts_with("super::")) {
            let (targets, used) = resolve(rest, &here, inline.len());
            for t in targets {
                out.push((t, line_of(i)));
            }
            i += used.max(1);
            continue;
        }
        match b[i] {
            b'{' => depth += 1,
            b'}' => {
                depth = depth.saturating_sub(1);
                if inline.last() == Some(&depth) {
                    inline.pop();
                }
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// The top-level modules a path starting with `crate::` or `super::` names
/// (several for a group `crate::{a::x, b::y}`), other than the file's own,
/// and how many bytes of the path were read.
fn resolve(path: &str, here: &[String], inline: usize) -> (Vec<String>, usize) {
    let mut module: Vec<String> = here.to_vec();
    module.extend((0..inline).map(|_| String::from("(inline)")));
    let mut used = 0;
    if path.starts_with("crate::") {
        module.clear();
        used = "crate::".len();
    }
    while path[used..].starts_with("super::") {
        module.pop();
        used += "super::".len();
    }
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    let firsts: Vec<String> = if path[used..].starts_with('{') {
        // Top-level items of the group: each name after `{` or a `,` at depth 1.
        let mut names = vec![];
        let mut d = 0;
        let mut start = true;
        for (k, c) in path[used..].char_indices() {
            match c {
                '{' => {
                    d += 1;
                    start = d == 1;
                    continue;
                }
                '}' => {
                    d -= 1;
                    if d == 0 {
                        used += k + 1;
                        break;
                    }
                }
                ',' if d == 1 => {
                    start = true;
                    continue;
                }
                c if c.is_whitespace() => continue,
                _ => {}
            }
            if start && d == 1 {
                names.push(ident(&path[used + k..]));
            }
            start = false;
        }
        names
    } else {
        let f = ident(&path[used..]);
        used += f.len();
        vec![f]
    };
    let targets = firsts
        .into_iter()
        .filter(|f| !f.is_empty() && f != "self")
        .map(|f| module.first().cloned().unwrap_or(f))
        .filter(|t| here.first() != Some(t))
        .collect();
    (targets, used)
}

/// Imports that run against the layer order: (file, line, from, to).
fn back_imports(src_dir: &Path, order: &[String]) -> Vec<String> {
    let rank: BTreeMap<&str, usize> = order
        .iter()
        .enumerate()
        .map(|(i, m)| (m.as_str(), i))
        .collect();
    let mut bad = vec![];
    for rel in sources(src_dir) {
        let here = module_path(&rel);
        let Some(top) = here.first() else { continue };
        if top == "lib" || top == "main" {
            continue;
        }
        let text = std::fs::read_to_string(src_dir.join(&rel)).unwrap();
        bad.extend(check_file(&rel, &text, &rank));
    }
    bad
}

fn check_file(rel: &Path, text: &str, rank: &BTreeMap<&str, usize>) -> Vec<String> {
    let here = module_path(rel);
    let top = here[0].as_str();
    let mut bad = vec![];
    let Some(&mine) = rank.get(top) else {
        return vec![format!(
            "{}: module `{top}` is not in the layer order",
            rel.display()
        )];
    };
    for (target, line) in references(rel, text) {
        match rank.get(target.as_str()) {
            Some(&theirs) if theirs < mine => {}
            Some(_) => bad.push(format!(
                "src/{}:{line}: `{top}` imports `{target}`, which comes after it in the layer order",
                rel.display()
            )),
            None => bad.push(format!(
                "src/{}:{line}: `{top}` refers to `{target}`, which is not a module of the layer order",
                rel.display()
            )),
        }
    }
    bad
}

#[test]
fn imports_point_down_the_layer_order() {
    let doc = std::fs::read_to_string(DOC).unwrap();
    let order = layers(&doc);
    assert!(
        order.len() >= 10,
        "no layer order found in {DOC}: {order:?}"
    );
    let bad = back_imports(Path::new("src"), &order);
    assert!(
        bad.is_empty(),
        "imports against the layer order in {DOC}:\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_layer_order_is_the_crate_root() {
    let doc = std::fs::read_to_string(DOC).unwrap();
    let order: BTreeSet<String> = layers(&doc).into_iter().collect();
    let lib = std::fs::read_to_string("src/lib.rs").unwrap();
    let declared: BTreeSet<String> = code_only(&lib)
        .lines()
        .filter_map(|l| {
            let t = l.trim();
            let t = t.strip_prefix("pub ").unwrap_or(t);
            t.strip_prefix("mod ")?
                .strip_suffix(';')
                .map(|m| m.trim().to_string())
        })
        .collect();
    assert_eq!(
        declared, order,
        "src/lib.rs declares other modules than the layer order in {DOC}"
    );
}

/// The code map: backticked `src/...` paths, and inside a bullet about a
/// directory, the backticked file names (or paths below it) of its
/// sub-bullets and text.
fn code_map(doc: &str) -> (BTreeSet<String>, Vec<String>) {
    let section: String = doc
        .split("\n## ")
        .find(|s| s.starts_with("Code map"))
        .unwrap_or("")
        .to_string();
    let mut named = BTreeSet::new();
    let mut missing = vec![];
    let mut dir = String::new();
    for line in section.lines() {
        let top_bullet = line.starts_with("- ");
        let ticks: Vec<&str> = line.split('`').skip(1).step_by(2).collect();
        if top_bullet {
            dir = ticks
                .first()
                .filter(|t| t.starts_with("src/") && t.ends_with('/'))
                .map(|t| t.to_string())
                .unwrap_or_default();
        } else if !line.starts_with(' ') {
            dir.clear();
        }
        for t in ticks {
            let path = if t.starts_with("src/") {
                t.to_string()
            } else if t.ends_with(".rs") && !dir.is_empty() {
                format!("{dir}{t}")
            } else {
                continue;
            };
            if !Path::new(&path).exists() {
                missing.push(path.clone());
            }
            named.insert(path.trim_end_matches('/').to_string());
        }
    }
    (named, missing)
}

#[test]
fn the_code_map_names_every_source_file() {
    let doc = std::fs::read_to_string(DOC).unwrap();
    let (named, missing) = code_map(&doc);
    assert!(
        missing.is_empty(),
        "{DOC} names files that do not exist: {missing:?}"
    );
    let unnamed: Vec<String> = sources(Path::new("src"))
        .into_iter()
        .map(|p| format!("src/{}", p.display()))
        .filter(|p| !named.contains(p))
        .collect();
    assert!(
        unnamed.is_empty(),
        "{DOC}'s code map does not name: {unnamed:?}"
    );
}

#[test]
fn a_back_import_is_caught() {
    let order: Vec<String> = ["error", "env", "compile", "replay"]
        .map(String::from)
        .to_vec();
    let rank: BTreeMap<&str, usize> = order
        .iter()
        .enumerate()
        .map(|(i, m)| (m.as_str(), i))
        .collect();
    let fine = "use crate::error::Result;\nuse super::world::World;\n// crate::replay in a comment\nlet s = \"crate::replay\";\n";
    assert!(check_file(Path::new("env/kitchen.rs"), fine, &rank).is_empty());
    let back = "use crate::error::Result;\nfn f() { crate::compile::Compiler::new(); }\n";
    let grouped = "use crate::{\n    error::Result,\n    replay::{diff, fork},\n};\n";
    let found = check_file(Path::new("env/kitchen.rs"), grouped, &rank);
    assert_eq!(found.len(), 1, "{found:?}");
    let found = check_file(Path::new("env/kitchen.rs"), back, &rank);
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].contains("src/env/kitchen.rs:2"), "{found:?}");
    // `super::` out of a top-level module's mod.rs is the crate root.
    let up = "use super::replay::diff;\n";
    assert_eq!(check_file(Path::new("env/mod.rs"), up, &rank).len(), 1);
    // ... and inside an inline test module, it is the file's own module.
    let tests = "#[cfg(test)]\nmod tests {\n    use super::*;\n    use super::super::super::compile::X;\n    use super::super::world::World;\n}\n";
    assert_eq!(
        check_file(Path::new("env/kitchen.rs"), tests, &rank).len(),
        1
    );
}

/// The names docs/language.md gives an entry (a `### \`name...\`` heading),
/// or a bullet of its operator list (`- \`op\`: ...`).
fn documented(doc: &str) -> (Vec<String>, Vec<String>) {
    let mut headings = vec![];
    let mut bullets = vec![];
    for line in doc.lines() {
        if let Some(rest) = line.strip_prefix("### `") {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            headings.push(name);
        } else if let Some((op, _)) = line.strip_prefix("- `").and_then(|r| r.split_once("`:")) {
            bullets.push(op.to_string());
        }
    }
    (headings, bullets)
}

#[test]
fn the_language_reference_has_every_builtin() {
    use monologue::internals::env::{
        BUILTIN_FUNCTIONS, FACT_FUNCTIONS, SAMPLER_FUNCTIONS, WORLD_FUNCTIONS,
    };
    use monologue::internals::lang::effect::EFFECT_WORDS;
    use monologue::internals::lang::flow::STATEMENT_WORDS;
    use monologue::internals::lang::pattern::TYPE_NAMES;
    let doc = std::fs::read_to_string("docs/language.md").unwrap();
    let (headings, bullets) = documented(&doc);
    let mut missing = vec![];
    let names = STATEMENT_WORDS
        .iter()
        .copied()
        .chain(WORLD_FUNCTIONS.iter().map(|f| f.name))
        .chain(SAMPLER_FUNCTIONS.iter().map(|f| f.name))
        .chain(FACT_FUNCTIONS.iter().map(|f| f.name))
        .chain(BUILTIN_FUNCTIONS.iter().map(|f| f.name))
        .chain(TYPE_NAMES.iter().copied())
        .chain(
            EFFECT_WORDS
                .iter()
                .copied()
                .filter(|w| *w != "close" && *w != "del"),
        );
    for n in names {
        if !headings.iter().any(|h| h == n) {
            missing.push(format!("`{n}` (a ### heading)"));
        }
    }
    // Every operator of the expression grammar: its comparison and sum
    // operators and its keywords.
    let grammar = std::fs::read_to_string("grammar/expr.pest").unwrap();
    let mut ops: Vec<String> = vec![];
    for line in grammar.lines() {
        let line = line.trim();
        if line.starts_with("cmp_op") || line.starts_with("add_op") {
            ops.extend(line.split('"').skip(1).step_by(2).map(str::to_string));
        }
    }
    ops.extend(["and", "or", "not", "in", "not in"].map(String::from));
    for op in ops {
        if !bullets.contains(&op) {
            missing.push(format!("operator `{op}` (a `- \\`{op}\\`:` bullet)"));
        }
    }
    for q in ["all", "any"] {
        if !bullets.iter().any(|b| b.starts_with(&format!("{q} "))) {
            missing.push(format!("quantifier `{q}`"));
        }
    }
    assert!(
        missing.is_empty(),
        "docs/language.md has no entry for: {}",
        missing.join(", ")
    );
}
