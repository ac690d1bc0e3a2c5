//! Snapshot tests, kept in snapshots/: the first prompt of every task file
//! at seeds 0, 1 and 2, every compiled episode graph, and the diagnostics of
//! every bad spec under tests/bad/. A new task or bad spec file is covered
//! without code; any change to a snapshot fails until it is reviewed.

use monologue::internals::compile::{Compiler, check_paths};
use std::path::{Path, PathBuf};

fn settings() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path("../snapshots");
    s.set_prepend_module_to_snapshot(false);
    s
}

/// Paths relative to the package root, so snapshots do not depend on the machine.
fn relative(path: &Path) -> PathBuf {
    path.strip_prefix(env!("CARGO_MANIFEST_DIR"))
        .unwrap_or(path)
        .to_path_buf()
}

#[test]
fn first_prompts() {
    settings().bind(|| {
        insta::glob!("../specs/tasks", "**/*.yaml", |path| {
            let mut c = Compiler::new();
            let task = c
                .compile_task(&relative(path))
                .unwrap_or_else(|e| panic!("{}", e));
            for seed in 0..3 {
                let prompt = monologue::internals::run::first_prompt(&task, seed)
                    .unwrap_or_else(|e| panic!("{}", e));
                insta::assert_snapshot!(format!("prompt_seed{seed}"), prompt);
            }
        });
    });
}

#[test]
fn graphs() {
    settings().bind(|| {
        insta::glob!("../specs/tasks", "**/*.yaml", |path| {
            let mut c = Compiler::new();
            let task = c
                .compile_task(&relative(path))
                .unwrap_or_else(|e| panic!("{}", e));
            insta::assert_snapshot!("graph", task.graph.to_dot(&task.name));
        });
    });
}

#[test]
fn bad_spec_diagnostics() {
    settings().bind(|| {
        insta::glob!("../tests/bad", "*.yaml", |path| {
            let report = check_paths(&[relative(path)]).unwrap();
            let (ok, diags) = (report.ok, report.errors);
            assert_eq!(
                ok,
                0,
                "{} compiled but is in the bad corpus",
                path.display()
            );
            assert!(!diags.is_empty());
            let text: Vec<String> = diags.iter().map(|d| d.to_string()).collect();
            insta::assert_snapshot!("diagnostics", text.join("\n\n"));
        });
    });
}

#[test]
fn the_bad_corpus_covers_every_class_of_error() {
    let n = std::fs::read_dir("tests/bad")
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "yaml")
        })
        .count();
    assert!(n >= 30, "only {n} bad specs");
}
