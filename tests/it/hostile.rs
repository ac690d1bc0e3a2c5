//! Hostile inputs, round three (issue 20): outputs never leave `--out` or
//! replace a link or device, a transcript cannot make replay or report show
//! another file, predicates that chain or fan out stay bounded and honest,
//! an episode that cannot start is recorded and the eval goes on, thread and
//! file-size limits are clear errors, names and numbers read back, an
//! inherited command runs from the file that wrote it, and every reproducer
//! ends plainly under a memory limit. (What `check` now refuses is in
//! tests/bad/, with snapshots; hostile process envs are in tests/it/process.rs.)

use crate::common::{bin, tmp};
use std::os::unix::fs::FileTypeExt;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::Output;

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string()
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Every file under `dir`, recursively.
fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out = vec![];
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out
}

/// The binary run by `sh` under `ulimit LIMIT` (a shell builtin), with a
/// home directory and response cache in `home`.
fn under_ulimit(limit: &str, args: &[&str], home: &Path) -> Output {
    let exe = env!("CARGO_BIN_EXE_monologue");
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    let script = format!("ulimit {limit}; exec '{exe}' {}", quoted.join(" "));
    std::process::Command::new("sh")
        .args(["-c", &script])
        .env("HOME", home)
        .env("MONOLOGUE_CACHE", home.join("responses.sqlite"))
        .output()
        .unwrap()
}

const KITCHEN_TASK: &str = "tests/fixtures/tasks/kitchen_coke.yaml";

#[test]
fn outputs_go_through_devices_and_fifos_and_never_over_links() {
    let dir = tmp("hostile-out");
    // A symlink named as --out is refused; the link and its target stay.
    std::fs::write(dir.join("target.txt"), "keep").unwrap();
    std::os::unix::fs::symlink("target.txt", dir.join("link.jsonl")).unwrap();
    let o = run(&["run", KITCHEN_TASK, "--out", s(&dir.join("link.jsonl"))]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("symbolic link"), "{}", stderr(&o));
    assert!(
        std::fs::symlink_metadata(dir.join("link.jsonl"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("target.txt")).unwrap(),
        "keep"
    );
    // A FIFO is written through: its reader gets the whole transcript.
    let fifo = dir.join("fifo.jsonl");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    let o = run(&["run", KITCHEN_TASK, "--out", s(&fifo)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let got = reader.join().unwrap();
    assert!(got.starts_with("{\"type\":\"header\""), "{got}");
    assert!(got.contains("\"type\":\"outcome\""), "{got}");
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
    // A device is written through and stays a device.
    let o = run(&["run", KITCHEN_TASK, "--out", "/dev/null"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device()
    );
    // A link planted inside an eval's --out, where a transcript will go,
    // is refused; nothing is written outside --out.
    let out = dir.join("eval");
    let outside = dir.join("outside.jsonl");
    std::fs::write(&outside, "mine").unwrap();
    let o = run(&[
        "eval",
        "tests/fixtures/suite_small.yaml",
        "--out",
        s(&out),
        "--jobs",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let victim = files(&out)
        .into_iter()
        .find(|p| p.extension().is_some_and(|e| e == "jsonl"))
        .unwrap();
    std::fs::remove_file(&victim).unwrap();
    std::os::unix::fs::symlink(&outside, &victim).unwrap();
    let o = run(&[
        "eval",
        "tests/fixtures/suite_small.yaml",
        "--out",
        s(&out),
        "--jobs",
        "1",
    ]);
    assert_ne!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&outside).unwrap(), "mine");
}

#[test]
fn a_transcript_naming_another_file_never_shows_it() {
    let dir = tmp("hostile-secret");
    let run_dir = dir.join("run");
    std::fs::create_dir_all(&run_dir).unwrap();
    let good = dir.join("good.jsonl");
    let o = run(&["run", KITCHEN_TASK, "--out", s(&good)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // The secret sits where the transcript says its task and inputs are.
    std::fs::write(
        run_dir.join("secrets.txt"),
        "SECRET-TOKEN-4242\nkind: task\n",
    )
    .unwrap();
    let text = std::fs::read_to_string(&good).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut header: serde_json::Value = serde_json::from_str(&lines[0]).unwrap();
    header["task"]["path"] = "secrets.txt".into();
    header["inputs"][0]["path"] = "secrets.txt".into();
    lines[0] = header.to_string();
    let evil = run_dir.join("evil.jsonl");
    std::fs::write(&evil, lines.join("\n") + "\n").unwrap();
    let o = run(&["replay", s(&evil)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("other content"), "{}", stderr(&o));
    assert!(!(stdout(&o) + &stderr(&o)).contains("SECRET"));
    let report = dir.join("report");
    let o = run(&["report", s(&run_dir), "--out", s(&report)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!(stdout(&o) + &stderr(&o)).contains("SECRET"));
    let written = files(&report);
    assert!(written.len() > 2, "{written:?}");
    for f in written {
        let bytes = std::fs::read(&f).unwrap();
        assert!(
            !String::from_utf8_lossy(&bytes).contains("SECRET"),
            "{}",
            f.display()
        );
    }
}

/// An env extending the kitchen with `preds` (name, definition over `o`)
/// and a task on it whose goal is `goal`; returns the task file.
fn predicate_task(dir: &Path, name: &str, preds: &[(String, String)], goal: &str) -> PathBuf {
    let root = std::env::current_dir().unwrap();
    let mut env = format!(
        "kind: env\nextends: {}\nname: {name}\npredicates:\n",
        root.join("specs/envs/kitchen.yaml").display()
    );
    for (p, def) in preds {
        env.push_str(&format!(
            "  {p}:\n    params: {{o: object}}\n    def: \"{def}\"\n"
        ));
    }
    std::fs::write(dir.join(format!("{name}_env.yaml")), env).unwrap();
    let task = dir.join(format!("{name}.yaml"));
    std::fs::write(
        &task,
        format!(
            "kind: task\nextends: {}\nname: {name}\nenv: {name}_env.yaml\ngoal: \"{goal}\"\n",
            root.join(KITCHEN_TASK).display()
        ),
    )
    .unwrap();
    task
}

fn chain(n: usize) -> Vec<(String, String)> {
    (0..n)
        .map(|i| {
            let def = if i + 1 < n {
                format!("c{}(o)", i + 1)
            } else {
                "held == o".into()
            };
            (format!("c{i}"), def)
        })
        .collect()
}

#[test]
fn predicates_that_chain_or_fan_out_stay_bounded_and_honest() {
    let dir = tmp("hostile-predicates");
    // 800 chained predicates: check answers at once (the recursion check
    // is linear) and refuses the chain, deeper than evaluation may nest.
    let deep = predicate_task(&dir, "deep", &chain(800), "c0('coke')");
    let o = run(&["check", s(&deep)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("chain of 800 predicate calls"),
        "{}",
        stderr(&o)
    );
    // 250 of them are accepted, and the episode reaches its goal.
    let long = predicate_task(&dir, "long", &chain(250), "c0('coke')");
    let out = dir.join("long.jsonl");
    let o = run(&["run", s(&long), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("success after 3 steps"),
        "{}",
        stderr(&o)
    );
    // Fanning out 2^23 ways evaluates each call once.
    let fan: Vec<(String, String)> = (0..24)
        .map(|i| {
            let def = if i < 23 {
                format!("f{0}(o) or f{0}(o)", i + 1)
            } else {
                "held == o".into()
            };
            (format!("f{i}"), def)
        })
        .collect();
    let fan = predicate_task(&dir, "fan", &fan, "f0('coke')");
    let o = run(&["run", s(&fan), "--out", s(&dir.join("fan.jsonl"))]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("success after 3 steps"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn an_episode_that_cannot_start_is_recorded_and_the_eval_goes_on() {
    let dir = tmp("hostile-starts");
    let out = dir.join("out");
    let xml = dir.join("eval.xml");
    let o = run(&[
        "eval",
        "tests/fixtures/hostile/suite.yaml",
        "--out",
        s(&out),
        "--jobs",
        "1",
        "--junit",
        s(&xml),
    ]);
    // The env answers `task: 42`: those two episodes are errors (exit 3),
    // the other task's two still run and succeed.
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let text = summary.to_string();
    assert!(text.contains("env_error"), "{text}");
    let outcomes: Vec<serde_json::Value> = files(&out)
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "jsonl"))
        .map(|p| {
            let t = std::fs::read_to_string(&p).unwrap();
            serde_json::from_str(t.lines().last().unwrap()).unwrap()
        })
        .collect();
    assert_eq!(outcomes.len(), 4, "{outcomes:?}");
    let errors: Vec<_> = outcomes
        .iter()
        .filter(|o| o["reason"] == "env_error")
        .collect();
    assert_eq!(errors.len(), 2, "{outcomes:?}");
    for e in errors {
        let detail = e["detail"].as_str().unwrap_or("");
        assert!(detail.contains("instruction"), "{detail}");
    }
    assert_eq!(
        outcomes.iter().filter(|o| o["success"] == true).count(),
        2,
        "{outcomes:?}"
    );
    // JUnit shows the errors as errors, not failures.
    let xml = std::fs::read_to_string(&xml).unwrap();
    assert!(
        xml.contains("<testsuites name=\"monologue eval\" tests=\"4\" skipped=\"0\" failures=\"0\" errors=\"2\">"),
        "{xml}"
    );
}

#[test]
fn thread_and_file_size_limits_are_clear_errors() {
    let dir = tmp("hostile-limits");
    let o = run(&[
        "eval",
        "tests/fixtures/suite_small.yaml",
        "--out",
        s(&dir.join("j")),
        "--jobs",
        "10000",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("1 to 1024"), "{}", stderr(&o));
    // Under `ulimit -f`, the write that crosses it fails with a message
    // (SIGXFSZ would kill the process silently).
    let f = dir.join("f").display().to_string();
    let o = under_ulimit(
        "-f 4",
        &[
            "eval",
            "tests/fixtures/suite_small.yaml",
            "--out",
            &f,
            "--jobs",
            "1",
        ],
        &dir.join("home"),
    );
    assert_eq!(o.status.signal(), None, "{}", stderr(&o));
    assert!(
        matches!(o.status.code(), Some(1 | 2)),
        "{:?} {}",
        o.status,
        stderr(&o)
    );
    assert!(stderr(&o).contains("File too large"), "{}", stderr(&o));
}

#[test]
fn names_and_numbers_read_back_or_stay_as_written() {
    let dir = tmp("hostile-import");
    // A CRLF file: no `\r` in what is read, and export gives the same bytes.
    let crlf = dir.join("crlf.txt");
    std::fs::write(
        &crlf,
        "Human: hold the snickers\r\nRobot: 1. pick up the snickers[success: no]\r\n2. done.\r\n",
    )
    .unwrap();
    let o = run(&[
        "import",
        "--format",
        "kitchen",
        "--out",
        s(&dir.join("a")),
        s(&crlf),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let t = files(&dir.join("a")).pop().unwrap();
    let recorded = std::fs::read_to_string(&t).unwrap();
    assert!(!recorded.contains("\\r"), "{recorded}");
    assert!(recorded.contains("\"object\":\"snickers\""), "{recorded}");
    let o = run(&["export", "--format", "kitchen", s(&t)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), std::fs::read_to_string(&crlf).unwrap());
    // A step number too large to record is not a step: the line is kept as
    // written (with a warning), and export gives it back.
    let big = dir.join("big.txt");
    let text = "Human: hold the snickers\nRobot: 99999999999999999999999. pick up the snickers[success: no]\n2. done.\n";
    std::fs::write(&big, text).unwrap();
    let o = run(&[
        "import",
        "--format",
        "kitchen",
        "--out",
        s(&dir.join("b")),
        s(&big),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("big.txt:2: warning"), "{}", stderr(&o));
    let t = files(&dir.join("b")).pop().unwrap();
    let recorded = std::fs::read_to_string(&t).unwrap();
    assert!(recorded.contains("\"kind\":\"unparsed\""), "{recorded}");
    let o = run(&["export", "--format", "kitchen", s(&t)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), text);
}

#[test]
fn an_inherited_command_runs_from_the_file_that_wrote_it() {
    let dir = tmp("hostile-extends");
    let o = run(&["check", "tests/fixtures/hostile/extends/task.yaml"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let o = run(&[
        "run",
        "tests/fixtures/hostile/extends/task.yaml",
        "--out",
        s(&dir.join("t.jsonl")),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("guess_elsewhere: success"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn every_reproducer_ends_plainly_under_a_memory_limit() {
    let dir = tmp("hostile-ulimit");
    let deep = predicate_task(&dir, "deep", &chain(800), "c0('coke')");
    let out = |n: &str| dir.join(n).display().to_string();
    let cases: Vec<(Vec<String>, &[i32])> = vec![
        (vec!["check".into(), "tests/bad".into()], &[2]),
        (vec!["check".into(), s(&deep).into()], &[2]),
        (
            vec![
                "eval".into(),
                "tests/fixtures/suite_small.yaml".into(),
                "--out".into(),
                out("e"),
                "--jobs".into(),
                "1024".into(),
            ],
            &[0],
        ),
        (
            vec![
                "eval".into(),
                "tests/fixtures/hostile/suite.yaml".into(),
                "--out".into(),
                out("h"),
                "--jobs".into(),
                "2".into(),
            ],
            &[3],
        ),
        (
            vec![
                "import".into(),
                "--format".into(),
                "kitchen".into(),
                "--out".into(),
                out("i"),
                "/dev/zero".into(),
            ],
            &[2],
        ),
    ];
    for (args, codes) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = under_ulimit("-v 2000000", &args, &dir.join("home"));
        let err = stderr(&o);
        assert_eq!(o.status.signal(), None, "{args:?}: {err}");
        assert!(
            o.status.code().is_some_and(|c| codes.contains(&c)),
            "{args:?}: {:?} {err}",
            o.status
        );
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}
