//! `monologue snap` on a user's own spec folder (a copy of the kitchen
//! specs in a temp dir): accept then check, a pattern change names exactly
//! the snapshots and lines it touches, a noise change shows only in
//! episodes, review through a pseudo-terminal, broken snapshots and specs,
//! pruning.

use crate::common::{bin, tmp};
use std::path::{Path, PathBuf};
use std::process::Output;

const TASKS: [&str; 4] = [
    "pick_up_soda.yaml",
    "throw_away_soda.yaml",
    "leave_top_drawer_open.yaml",
    "spilled_coke.yaml",
];

/// A spec folder of four kitchen tasks, with its env, format and prefix.
fn project(name: &str) -> PathBuf {
    let dir = tmp(name);
    for (from, to) in [
        ("specs/envs/kitchen.yaml", "specs/envs/kitchen.yaml"),
        ("specs/formats/kitchen.yaml", "specs/formats/kitchen.yaml"),
        ("prompts/kitchen.txt", "prompts/kitchen.txt"),
    ] {
        copy(Path::new(from), &dir.join(to));
    }
    for t in TASKS {
        copy(
            &Path::new("specs/tasks/kitchen").join(t),
            &dir.join("specs/tasks/kitchen").join(t),
        );
    }
    dir
}

fn copy(from: &Path, to: &Path) {
    std::fs::create_dir_all(to.parent().unwrap()).unwrap();
    std::fs::copy(from, to).unwrap();
}

fn snap(dir: &Path, args: &[&str]) -> Output {
    bin()
        .arg("snap")
        .args(args)
        .current_dir(dir)
        .env_remove("CI")
        .output()
        .unwrap()
}

fn out(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string() + &String::from_utf8_lossy(&o.stderr)
}

fn edit(path: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.contains(from), "{from:?} not in {}", path.display());
    std::fs::write(path, text.replacen(from, to, 1)).unwrap();
}

/// The snapshot files a report names as changed.
fn changed(report: &str) -> Vec<String> {
    let mut v: Vec<String> = report
        .lines()
        .filter(|l| l.starts_with("changed "))
        .map(|l| {
            l.split('(')
                .next_back()
                .unwrap()
                .trim_end_matches(')')
                .to_string()
        })
        .map(|p| {
            Path::new(&p)
                .file_name()
                .unwrap()
                .to_string_lossy()
                .to_string()
        })
        .collect();
    v.sort();
    v
}

#[test]
fn accept_then_check_is_clean() {
    let dir = project("snap-clean");
    let first = snap(&dir, &["--check"]);
    assert_eq!(first.status.code(), Some(1), "{}", out(&first));
    assert!(out(&first).contains("12 new"), "{}", out(&first));
    let accept = snap(&dir, &["--accept"]);
    assert_eq!(accept.status.code(), Some(0), "{}", out(&accept));
    assert_eq!(
        std::fs::read_dir(dir.join("snapshots")).unwrap().count(),
        12
    );
    let check = snap(&dir, &["--check"]);
    assert_eq!(check.status.code(), Some(0), "{}", out(&check));
    assert!(out(&check).contains("12 same"), "{}", out(&check));
    // `CI` set means --check: nothing is written.
    let ci = bin()
        .arg("snap")
        .current_dir(&dir)
        .env("CI", "true")
        .output()
        .unwrap();
    assert_eq!(ci.status.code(), Some(0), "{}", out(&ci));
    // The files are insta snapshots.
    let one =
        std::fs::read_to_string(dir.join("snapshots/tasks__kitchen__pick_up_soda@prompt.snap"))
            .unwrap();
    assert!(one.starts_with("---\nsource: monologue snap\nexpression: first prompt, seeds 0..2\ninput_file: specs/tasks/kitchen/pick_up_soda.yaml\n---\n=== seed 0 ===\n"), "{one}");
}

#[test]
fn a_pattern_change_names_exactly_what_it_touches() {
    let dir = project("snap-pattern");
    assert_eq!(snap(&dir, &["--accept"]).status.code(), Some(0));
    // The oracle writes a choice's first text: "find a coke" becomes "find the coke".
    edit(
        &dir.join("specs/formats/kitchen.yaml"),
        r#"find {det:"a "|"an "|"the "|""}"#,
        r#"find {det:"the "|"a "|"an "|""}"#,
    );
    let check = snap(&dir, &["--check"]);
    assert_eq!(check.status.code(), Some(1), "{}", out(&check));
    let report = out(&check);
    // Exactly the episodes that `find` something; prompts and graphs are the same.
    let mut expected: Vec<String> = vec![];
    for t in TASKS {
        let stem = t.trim_end_matches(".yaml");
        let snapfile = std::fs::read_to_string(
            dir.join(format!("snapshots/tasks__kitchen__{stem}@episode.snap")),
        )
        .unwrap();
        if snapfile.contains(". find a ") {
            expected.push(format!("tasks__kitchen__{stem}@episode.snap"));
        }
    }
    assert!(!expected.is_empty());
    expected.sort();
    assert_eq!(changed(&report), expected, "{report}");
    assert!(report.contains("-Robot: 1. find a "), "{report}");
    assert!(report.contains("+Robot: 1. find the "), "{report}");
    assert!(
        !report.contains("@prompt") && !report.contains("@graph"),
        "{report}"
    );
    // --check wrote nothing; the default writes .snap.new next to them.
    assert!(
        !std::fs::read_dir(dir.join("snapshots")).unwrap().any(|e| e
            .unwrap()
            .path()
            .to_string_lossy()
            .ends_with(".new"))
    );
    let pending = snap(&dir, &[]);
    assert_eq!(pending.status.code(), Some(1));
    let news = std::fs::read_dir(dir.join("snapshots"))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .to_string_lossy()
                .ends_with(".snap.new")
        })
        .count();
    assert_eq!(news, expected.len());
}

#[test]
fn a_noise_change_shows_in_episodes_only() {
    let dir = project("snap-noise");
    assert_eq!(snap(&dir, &["--accept"]).status.code(), Some(0));
    edit(
        &dir.join("specs/envs/kitchen.yaml"),
        "failure_rate: {pick_up: 0.15, find: 0.05, put_down: 0.05}",
        "failure_rate: {pick_up: 0.6, find: 0.5, put_down: 0.5}",
    );
    let check = snap(&dir, &["--check"]);
    assert_eq!(check.status.code(), Some(1), "{}", out(&check));
    let touched = changed(&out(&check));
    assert!(!touched.is_empty(), "{}", out(&check));
    assert!(
        touched.iter().all(|f| f.ends_with("@episode.snap")),
        "{touched:?}"
    );
}

#[test]
fn review_through_a_terminal_accepts_one_and_rejects_one() {
    let dir = project("snap-review");
    assert_eq!(snap(&dir, &["--accept"]).status.code(), Some(0));
    let before = |n: &str| std::fs::read_to_string(dir.join("snapshots").join(n)).unwrap();
    let (soda, coke) = (
        "tasks__kitchen__pick_up_soda@prompt.snap",
        "tasks__kitchen__spilled_coke@prompt.snap",
    );
    let (soda0, coke0) = (before(soda), before(coke));
    // Two prompts change: their instructions.
    edit(
        &dir.join("specs/tasks/kitchen/pick_up_soda.yaml"),
        "instruction: \"pick up a soda\"",
        "instruction: \"pick up a soda please\"",
    );
    edit(
        &dir.join("specs/tasks/kitchen/spilled_coke.yaml"),
        "instruction: \"",
        "instruction: \"oops, ",
    );
    // `script` gives the command a pseudo-terminal; the answers come through it.
    let exe = env!("CARGO_BIN_EXE_monologue");
    let mut child = std::process::Command::new("script")
        .args([
            "-q",
            "-e",
            "-c",
            &format!("{exe} snap --review specs"),
            "/dev/null",
        ])
        .current_dir(&dir)
        .env_remove("CI")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    // Pending snapshots come in name order: pick_up_soda's episode (skip)
    // and prompt (accept), spilled_coke's episode (skip) and prompt (reject).
    let mut stdin = child.stdin.take().unwrap();
    stdin.write_all(b"s\na\ns\nr\n").unwrap();
    drop(stdin);
    let o = child.wait_with_output().unwrap();
    let shown = out(&o);
    assert!(
        shown.contains(
            "accept (a), reject (r), skip (s), accept all (A), reject all (R), quit (q)?"
        ),
        "{shown}"
    );
    let soda_now = before(soda);
    assert_ne!(
        soda_now, soda0,
        "the accepted snapshot was not written\n{shown}"
    );
    assert!(soda_now.contains("pick up a soda please"));
    assert_eq!(
        before(coke),
        coke0,
        "the rejected snapshot changed\n{shown}"
    );
    assert!(!dir.join("snapshots").join(format!("{soda}.new")).exists());
    assert!(!dir.join("snapshots").join(format!("{coke}.new")).exists());
}

#[test]
fn broken_snapshots_and_specs_are_reported_and_the_rest_checked() {
    let dir = project("snap-broken");
    assert_eq!(snap(&dir, &["--accept"]).status.code(), Some(0));
    std::fs::write(
        dir.join("snapshots/tasks__kitchen__pick_up_soda@graph.snap"),
        "---\nsource: monologue snap\nno closing line\n",
    )
    .unwrap();
    edit(
        &dir.join("specs/tasks/kitchen/spilled_coke.yaml"),
        "max_steps:",
        "max_stepz:",
    );
    let check = snap(&dir, &["--check"]);
    assert_eq!(check.status.code(), Some(2), "{}", out(&check));
    let report = out(&check);
    assert!(
        report.contains("pick_up_soda@graph.snap: not a snapshot file"),
        "{report}"
    );
    assert!(report.contains("spilled_coke.yaml: "), "{report}");
    // The other snapshots were still compared.
    assert!(report.contains("8 same"), "{report}");
    assert!(
        !report.contains("orphaned: "),
        "a failing task's snapshots are not orphans\n{report}"
    );
}

#[test]
fn snapshots_of_removed_tasks_are_orphans_and_pruned() {
    let dir = project("snap-prune");
    assert_eq!(snap(&dir, &["--accept"]).status.code(), Some(0));
    std::fs::remove_file(dir.join("specs/tasks/kitchen/spilled_coke.yaml")).unwrap();
    let check = snap(&dir, &["--check"]);
    assert_eq!(check.status.code(), Some(1), "{}", out(&check));
    assert_eq!(
        out(&check).matches("orphaned: ").count(),
        3,
        "{}",
        out(&check)
    );
    let prune = snap(&dir, &["--prune"]);
    assert_eq!(prune.status.code(), Some(0), "{}", out(&prune));
    assert!(out(&prune).contains("3 pruned"), "{}", out(&prune));
    assert_eq!(snap(&dir, &["--check"]).status.code(), Some(0));
}

#[test]
fn broken_snapshots_are_reported_and_accept_writes_them_again() {
    let dir = project("snap-repair");
    assert_eq!(snap(&dir, &["--accept"]).status.code(), Some(0));
    let snaps = dir.join("snapshots");
    // What an accept killed while writing leaves: an empty file, a cut one.
    let empty = snaps.join("tasks__kitchen__pick_up_soda@episode.snap");
    let cut = snaps.join("tasks__kitchen__spilled_coke@prompt.snap");
    std::fs::write(&empty, "").unwrap();
    let whole = std::fs::read_to_string(&cut).unwrap();
    std::fs::write(&cut, &whole[..20]).unwrap();
    let check = snap(&dir, &["--check"]);
    assert_eq!(check.status.code(), Some(2), "{}", out(&check));
    let report = out(&check);
    assert!(
        report.contains("pick_up_soda@episode.snap: a broken snapshot: the file is empty (a write that was cut off?) (`--accept` writes it again)"),
        "{report}"
    );
    assert!(
        report.contains("spilled_coke@prompt.snap: not a snapshot file: its header is not closed by a `---` line (`--accept` writes it again)"),
        "{report}"
    );
    assert!(report.contains("10 same"), "{report}");
    assert_eq!(
        std::fs::metadata(&empty).unwrap().len(),
        0,
        "--check writes nothing"
    );
    let accept = snap(&dir, &["--accept"]);
    assert_eq!(accept.status.code(), Some(0), "{}", out(&accept));
    assert!(
        out(&accept).contains("2 accepted (2 of them broken before)"),
        "{}",
        out(&accept)
    );
    assert_eq!(std::fs::read_to_string(&cut).unwrap(), whole);
    let check = snap(&dir, &["--check"]);
    assert_eq!(check.status.code(), Some(0), "{}", out(&check));
    assert!(out(&check).contains("12 same"), "{}", out(&check));
}

#[test]
fn accept_replaces_a_snapshot_whole_never_in_place() {
    let dir = project("snap-rename");
    assert_eq!(snap(&dir, &["--accept"]).status.code(), Some(0));
    let file = dir.join("snapshots/tasks__kitchen__pick_up_soda@prompt.snap");
    let before = std::fs::read_to_string(&file).unwrap();
    // A reader holding the old file (here: a second name for it) sees
    // the old snapshot whole, not one rewritten under it.
    let reader = dir.join("held.snap");
    std::fs::hard_link(&file, &reader).unwrap();
    edit(
        &dir.join("specs/tasks/kitchen/pick_up_soda.yaml"),
        "instruction: \"pick up a soda\"",
        "instruction: \"pick up a soda, please\"",
    );
    let accept = snap(&dir, &["--accept"]);
    assert_eq!(accept.status.code(), Some(0), "{}", out(&accept));
    assert_ne!(
        std::fs::read_to_string(&file).unwrap(),
        before,
        "{}",
        out(&accept)
    );
    assert_eq!(std::fs::read_to_string(&reader).unwrap(), before);
    // No temporary file is left beside the snapshots.
    let names: Vec<String> = std::fs::read_dir(dir.join("snapshots"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    assert!(names.iter().all(|n| n.ends_with(".snap")), "{names:?}");
}

#[test]
fn ci_false_is_not_ci_and_junit_lists_every_snapshot() {
    let dir = project("snap-ci");
    let pending = |dir: &Path| {
        std::fs::read_dir(dir.join("snapshots"))
            .map(|d| {
                d.flatten()
                    .filter(|e| e.file_name().to_string_lossy().ends_with(".snap.new"))
                    .count()
            })
            .unwrap_or(0)
    };
    // CI set to true: compare only, nothing written.
    let o = bin()
        .arg("snap")
        .current_dir(&dir)
        .env("CI", "true")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", out(&o));
    assert_eq!(pending(&dir), 0);
    // CI=false, CI=0 and an empty CI are not CI (insta's rule): pending
    // snapshots are written.
    for v in ["false", "0", ""] {
        let _ = std::fs::remove_dir_all(dir.join("snapshots"));
        let o = bin()
            .arg("snap")
            .current_dir(&dir)
            .env("CI", v)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1), "CI={v:?}: {}", out(&o));
        assert_eq!(pending(&dir), 12, "CI={v:?}: {}", out(&o));
    }
    // Accepting counts what it accepted in the total.
    let o = snap(&dir, &["--accept"]);
    assert!(
        out(&o).contains("12 snapshots: 0 same, 0 changed, 0 new, 0 orphaned, 12 accepted"),
        "{}",
        out(&o)
    );
    // JUnit: one passing case per snapshot; a changed one fails with its diff.
    edit(
        &dir.join("specs/tasks/kitchen/pick_up_soda.yaml"),
        "instruction: \"pick up a soda\"",
        "instruction: \"pick up a soda please\"",
    );
    let xml = dir.join("snap.xml");
    let o = snap(&dir, &["--check", "--junit", xml.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", out(&o));
    let xml = std::fs::read_to_string(&xml).unwrap();
    assert!(xml.contains("<testsuites name=\"monologue snap\" tests=\"12\" skipped=\"0\" failures=\"2\" errors=\"0\">"), "{xml}");
    assert!(xml.contains("pick up a soda please"), "{xml}");
}
