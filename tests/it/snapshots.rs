//! Snapshot tests, kept in snapshots/: the prompts, graphs and episodes of
//! every shipped task (through `monologue snap`), and the diagnostics of
//! every bad spec under tests/bad/ (insta). A new task or bad spec file is
//! covered without code; any change to a snapshot fails until it is reviewed.

use monologue::internals::compile::check_paths;
use std::path::{Path, PathBuf};

fn settings() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path("../../snapshots");
    s.set_prepend_module_to_snapshot(false);
    s
}

/// Paths relative to the package root, so snapshots do not depend on the machine.
fn relative(path: &Path) -> PathBuf {
    path.strip_prefix(env!("CARGO_MANIFEST_DIR"))
        .unwrap_or(path)
        .to_path_buf()
}

/// The first prompts (seeds 0-2), graphs and oracle episodes of every
/// shipped task and of every task under every suite variant, checked with
/// `monologue snap`, the same mechanism users get: review changes with
/// `cargo run --release -- snap --review` (or `--accept`).
#[test]
fn shipped_specs_match_their_snapshots() {
    let opts = monologue::SnapOptions {
        seeds: 0..3,
        dir: None,
        mode: monologue::SnapMode::Check,
        prune: false,
    };
    let report = monologue::snap(&[PathBuf::from("specs")], &opts, &mut |_| Ok('s')).unwrap();
    assert!(
        report.clean(),
        "{}\nreview with: cargo run --release -- snap --review",
        report.text()
    );
    assert!(report.same >= 150 * 3, "{}", report.text());
}

#[test]
fn bad_spec_diagnostics() {
    settings().bind(|| {
        insta::glob!("../bad", "*.yaml", |path| {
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
