//! The `monologue` binary: exit codes, output shapes, help on every subcommand.

use crate::common;

use crate::common::{bin, monologue, tmp};

use std::process::Output;

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn count_yaml(dir: &std::path::Path) -> usize {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .map(|p| {
            if p.is_dir() {
                count_yaml(&p)
            } else {
                usize::from(p.extension().is_some_and(|x| x == "yaml"))
            }
        })
        .sum()
}

#[test]
fn check_passes_on_the_shipped_specs() {
    let o = monologue(&["check"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o).trim(),
        format!("{} specs ok", count_yaml(std::path::Path::new("specs")))
    );
}

#[test]
fn check_reports_position_caret_and_hint_and_exits_2() {
    let o = monologue(&["check", "tests/bad/unknown_key_task.yaml", "specs/envs"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    let mut lines = err.lines();
    assert_eq!(
        lines.next(),
        Some("tests/bad/unknown_key_task.yaml:3:1: error: unknown key `instructions`")
    );
    assert_eq!(
        lines.next(),
        Some("3 | instructions: \"Stack all the blocks.\"")
    );
    assert_eq!(lines.next(), Some("  | ^^^^^^^^^^^^"));
    assert!(
        lines
            .next()
            .unwrap()
            .contains("did you mean `instruction`?")
    );
    let envs = std::fs::read_dir("specs/envs").unwrap().count();
    assert!(
        err.trim_end()
            .ends_with(&format!("{envs} specs ok, 1 error")),
        "{err}"
    );
}

#[test]
fn check_of_a_missing_path_is_bad_input() {
    let o = monologue(&["check", "no/such/dir"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no/such/dir"));
}

#[test]
fn render_prints_prefix_opening_and_cue() {
    let o = monologue(&[
        "render",
        "specs/tasks/kitchen/pick_up_soda.yaml",
        "--seed",
        "3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.starts_with("Robot: Hi there, I'm a robot operating in an office kitchen.\n"));
    assert!(out.ends_with("Human: pick up a soda\nRobot: 1."), "{out}");
    let sim = stdout(&monologue(&[
        "render",
        "specs/tasks/sim/stack_blocks+scene.yaml",
    ]));
    assert!(
        sim.ends_with("Human: Stack all the blocks.\nRobot thought:"),
        "{sim}"
    );
}

#[test]
fn render_under_a_variant_shows_the_prefix_with_only_its_feedback() {
    let task = "specs/tasks/kitchen/pick_up_soda.yaml";
    let suite = "specs/suites/kitchen_paper.yaml";
    let under = |v: &str| {
        let o = monologue(&["render", task, "--suite", suite, "--variant", v]);
        assert!(o.status.success(), "{v}: {}", stderr(&o));
        stdout(&o)
    };
    let prefix = std::fs::read_to_string("prompts/kitchen.txt").unwrap();
    // The task's own feedback (success and scene): the prefix as written.
    let own = stdout(&monologue(&["render", task]));
    assert!(own.starts_with(&prefix), "{own}");
    assert_eq!(under("im_object_success"), own);
    // No feedback: no feedback line in the examples, every other line kept.
    let none = under("saycan");
    assert!(
        !none.contains("[success:") && !none.contains("[scene:"),
        "{none}"
    );
    let stripped: String = prefix
        .lines()
        .map(|l| l.find('[').map_or(l, |i| &l[..i]))
        .collect::<Vec<_>>()
        .join("\n");
    assert!(none.starts_with(&stripped), "{none}");
    // Success only: success lines stay, scene lines go.
    let success = under("im_success+disturbed");
    assert!(
        success.contains("[success: no]") && !success.contains("[scene:"),
        "{success}"
    );
    // A misspelt variant names the valid ones; --variant needs --suite.
    let o = monologue(&["render", task, "--suite", suite, "--variant", "im_succes"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("did you mean `im_success`?"),
        "{}",
        stderr(&o)
    );
    let o = monologue(&["render", task, "--variant", "saycan"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn render_of_a_missing_task_is_bad_input() {
    let o = monologue(&["render", "specs/tasks/nope.yaml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("specs/tasks/nope.yaml"));
}

#[test]
fn graph_in_dot_and_mermaid() {
    let dot = stdout(&monologue(&[
        "graph",
        "specs/tasks/real/block_stacking.yaml",
    ]));
    assert!(dot.starts_with("digraph \"block_stacking\" {"));
    let mm = monologue(&[
        "graph",
        "specs/tasks/kitchen/pick_up_soda+human.yaml",
        "--format",
        "mermaid",
    ]);
    assert!(mm.status.success());
    let mm = stdout(&mm);
    assert!(mm.starts_with("flowchart TD\n"));
    assert!(mm.contains("plan action (continue | ask)?"));
}

#[test]
fn import_then_export_on_the_command_line() {
    let dir = std::env::temp_dir().join(format!("monologue-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let input = "tests/fixtures/listings/listing3_kitchen.txt";
    let o = monologue(&[
        "import",
        "--format",
        "kitchen",
        input,
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o).lines().next().unwrap(),
        format!("5 episodes -> {}", dir.display())
    );
    let e = monologue(&[
        "export",
        "--format",
        "specs/formats/kitchen.yaml",
        dir.to_str().unwrap(),
    ]);
    assert!(e.status.success(), "{}", stderr(&e));
    assert_eq!(stdout(&e), std::fs::read_to_string(input).unwrap());
    let wrong = monologue(&["export", "--format", "tabletop_sim", dir.to_str().unwrap()]);
    assert_eq!(wrong.status.code(), Some(2));
    assert!(stderr(&wrong).contains("not `tabletop_sim`"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn strict_import_fails_on_unparsed_lines() {
    let dir = std::env::temp_dir().join(format!("monologue-cli-strict-{}", std::process::id()));
    let o = monologue(&[
        "import",
        "--strict",
        "--format",
        "kitchen",
        "tests/fixtures/transcripts/kitchen_variations.txt",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("kitchen_variations.txt:15: warning"),
        "{}",
        stderr(&o)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn schema_is_json_for_all_kinds_and_one() {
    let all: serde_json::Value = serde_json::from_str(&stdout(&monologue(&["schema"]))).unwrap();
    assert_eq!(all["anyOf"].as_array().unwrap().len(), 5);
    let task: serde_json::Value =
        serde_json::from_str(&stdout(&monologue(&["schema", "task"]))).unwrap();
    let full = &task["$defs"]["TaskSpec"];
    assert!(full["properties"]["flow"].is_object());
    assert_eq!(full["additionalProperties"], serde_json::json!(false));
    assert_eq!(task["else"]["$ref"], "#/$defs/TaskSpec");
}

#[test]
fn every_subcommand_has_help() {
    for sub in ["check", "render", "graph", "import", "export", "schema"] {
        let o = monologue(&[sub, "--help"]);
        assert!(o.status.success(), "{sub} --help failed");
        assert!(stdout(&o).contains("Usage: monologue"), "{sub}");
    }
    assert!(monologue(&["--help"]).status.success());
}

/// The README's test command on a machine without Java, Chromium and Slurm, and
/// without the rights to install them: it stops at once, before any build,
/// with the one command to run.
#[test]
fn scripts_test_stops_at_once_with_the_install_command_when_it_cannot_install() {
    let dir = common::tmp("scripts-test");
    let bin = dir.join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    // Only what the script needs to get that far: no java, chromium,
    // apt-get or sudo on PATH.
    for tool in ["bash", "env", "sed", "head", "id", "dirname", "cargo"] {
        let found = std::env::split_paths(&std::env::var_os("PATH").unwrap())
            .map(|d| d.join(tool))
            .find(|p| p.is_file())
            .unwrap_or_else(|| panic!("{tool} not on PATH"));
        std::os::unix::fs::symlink(found, bin.join(tool)).unwrap();
    }
    let started = std::time::Instant::now();
    let o = std::process::Command::new(bin.join("bash"))
        .arg("scripts/test")
        .arg("--setup-only")
        .env_clear()
        .env("PATH", &bin)
        .env("HOME", &dir)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let said = stderr(&o);
    assert!(
        said.contains("missing: default-jre-headless chromium fonts-dejavu-core slurm-wlm munge"),
        "{said}"
    );
    assert!(
        said.contains("sudo apt-get install --no-install-recommends default-jre-headless chromium fonts-dejavu-core slurm-wlm munge"),
        "{said}"
    );
    assert!(started.elapsed().as_secs() < 10, "not at once");
    // With them all on PATH (stand-ins), it goes past them to the venv.
    std::fs::write(
        bin.join("java"),
        "#!/bin/sh\necho 'openjdk version \"17.0.2\" 2022-01-18' >&2\n",
    )
    .unwrap();
    for f in ["chromium", "slurmctld", "slurmd", "munged"] {
        std::fs::write(bin.join(f), "#!/bin/sh\n").unwrap();
    }
    for f in ["java", "chromium", "slurmctld", "slurmd", "munged"] {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(bin.join(f), std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let o = std::process::Command::new(bin.join("bash"))
        .arg("scripts/test")
        .arg("--setup-only")
        .env_clear()
        .env("PATH", &bin)
        .env("HOME", &dir)
        .env("MONOLOGUE_VENV_DIR", dir.join("no-python-here"))
        .output()
        .unwrap();
    assert!(!stderr(&o).contains("missing:"), "{}", stderr(&o));
}

#[test]
fn completions_and_man_page_come_from_the_cli() {
    let o = monologue(&["completions", "bash"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let dir = tmp("completions");
    let script = dir.join("monologue.bash");
    std::fs::write(&script, &o.stdout).unwrap();
    // Sourced in bash, it completes subcommands: `monologue re<TAB>`.
    let probe = format!(
        "source '{}'; COMP_WORDS=(monologue re); COMP_CWORD=1; _monologue monologue re monologue; printf '%s\\n' \"${{COMPREPLY[@]}}\"",
        script.display()
    );
    let b = std::process::Command::new("bash")
        .args(["-c", &probe])
        .output()
        .unwrap();
    let words = stdout(&b);
    for w in ["render", "replay", "report"] {
        assert!(
            words.lines().any(|l| l == w),
            "{w} not offered: {words}{}",
            stderr(&b)
        );
    }
    let o = monologue(&["man"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let page = dir.join("monologue.1");
    std::fs::write(&page, &o.stdout).unwrap();
    let m = std::process::Command::new("man")
        .arg(&page)
        .env("MANPAGER", "cat")
        .env("MANWIDTH", "80")
        .output()
        .unwrap();
    assert!(m.status.success(), "{}", stderr(&m));
    let text = stdout(&m);
    assert!(
        text.contains("NAME") && text.contains("monologue"),
        "{text}"
    );
    assert!(text.contains("eval"), "{text}");
}

#[test]
fn check_speaks_json_and_junit_and_works_from_inside_specs() {
    let dir = tmp("check-formats");
    let xml = dir.join("check.xml");
    let o = monologue(&[
        "check",
        "--json",
        "--junit",
        xml.to_str().unwrap(),
        "specs/tasks/kitchen/pick_up_soda.yaml",
        "tests/bad/vocab_name_case.yaml",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(report["ok"], 1, "{report}");
    assert_eq!(report["files"].as_array().unwrap().len(), 2, "{report}");
    let e = &report["files"][1]["errors"][0];
    assert_eq!(e["location"]["line"], 8, "{report}");
    assert!(
        e["message"]
            .as_str()
            .unwrap()
            .contains("differ only in case"),
        "{report}"
    );
    let xml = std::fs::read_to_string(&xml).unwrap();
    assert!(
        xml.contains("tests=\"2\" skipped=\"0\" failures=\"1\" errors=\"0\""),
        "{xml}"
    );
    assert!(
        xml.contains("<testcase name=\"tests/bad/vocab_name_case.yaml\" classname=\"check\">"),
        "{xml}"
    );
    // From inside specs/ the default is `.`, not an empty path.
    let o = bin().arg("check").current_dir("specs").output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("specs ok"), "{}", stdout(&o));
}

#[test]
fn quiet_color_and_plain_messages() {
    let dir = tmp("quiet-color");
    let t = dir.join("a.jsonl");
    let o = monologue(&[
        "run",
        "tests/fixtures/tasks/kitchen_coke.yaml",
        "--out",
        t.to_str().unwrap(),
    ]);
    assert!(
        stderr(&o).contains("kitchen_coke: success"),
        "{}",
        stderr(&o)
    );
    let o = monologue(&[
        "--quiet",
        "run",
        "tests/fixtures/tasks/kitchen_coke.yaml",
        "--out",
        t.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).is_empty(), "{}", stderr(&o));
    assert!(stdout(&o).contains("pick up the coke"), "{}", stdout(&o));
    // Colour: never when not a terminal (auto), always when asked, never with --color never.
    let o = monologue(&["check", "tests/bad/vocab_name_case.yaml"]);
    assert!(!stderr(&o).contains('\x1b'), "{}", stderr(&o));
    let o = monologue(&[
        "--color",
        "always",
        "check",
        "tests/bad/vocab_name_case.yaml",
    ]);
    assert!(stderr(&o).contains("\x1b[1;31m"), "{}", stderr(&o));
    let o = bin()
        .args(["--color", "auto", "check", "tests/bad/vocab_name_case.yaml"])
        .env("NO_COLOR", "1")
        .output()
        .unwrap();
    assert!(!stderr(&o).contains('\x1b'), "{}", stderr(&o));
    // A path that does not exist is said so.
    let o = monologue(&["diff", "/no/such/run", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("/no/such/run: no such file or directory"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn report_pictures_all_failures_or_none() {
    let dir = tmp("report-pictures");
    let run = dir.join("run");
    std::fs::create_dir_all(&run).unwrap();
    let o = monologue(&[
        "run",
        "specs/tasks/sim/blocks_in_bowl.yaml",
        "--out",
        run.join("seed-0.jsonl").to_str().unwrap(),
    ]);
    assert!(stderr(&o).contains("success"), "{}", stderr(&o));
    let pictures = |which: &str| {
        let site = dir.join(format!("site-{which}"));
        let o = monologue(&[
            "report",
            run.to_str().unwrap(),
            "--out",
            site.to_str().unwrap(),
            "--pictures",
            which,
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let said = stderr(&o);
        let n: usize = said
            .split(" pictures")
            .next()
            .and_then(|s| s.rsplit(' ').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("{said}"));
        n
    };
    assert!(pictures("all") > 1);
    // The one episode succeeded: no pictures for failures only, nor for none.
    assert_eq!(pictures("failures"), 0);
    assert_eq!(pictures("none"), 0);
}
