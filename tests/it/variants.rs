//! Suite variants as prompt and experimental conditions: a variant's own
//! few-shot prefix (a file, or none), format, env overrides and planner
//! fields, on `tests/fixtures/variant_fields/`: what `render --variant`
//! shows, what an eval runs and records, and that the recordings replay.

use crate::common::{monologue, tmp};
use monologue::internals::compile::Compiler;
use monologue::internals::eval::{EvalOptions, eval_suite};
use monologue::internals::planner::PlannerConfig;
use monologue::internals::record::{EndReason, Transcript, transcript_files};
use monologue::internals::replay::{Against, EnvMode, replay_dir};
use std::path::{Path, PathBuf};

const SUITE: &str = "tests/fixtures/variant_fields/suite.yaml";
const TASK: &str = "specs/tasks/kitchen/pick_up_soda.yaml";

fn render(variant: &str) -> String {
    let o = monologue(&["render", TASK, "--suite", SUITE, "--variant", variant]);
    assert!(
        o.status.success(),
        "{variant}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

#[test]
fn render_shows_each_variants_prefix_and_format() {
    let kitchen = std::fs::read_to_string("prompts/kitchen.txt").unwrap();
    let own = render("as_written");
    assert!(own.starts_with(&kitchen), "{own}");
    // `prefix: none`: no examples at all (nor the greeting the prefix
    // opens with), the episode's opening lines first.
    assert_eq!(render("no_examples"), "Human: pick up a soda\nRobot: 1.");
    assert!(own.ends_with("\nHuman: pick up a soda\nRobot: 1."), "{own}");
    // A prefix file: as written, not the kitchen's.
    let brief = std::fs::read_to_string("tests/fixtures/variant_fields/brief_prefix.txt").unwrap();
    let examples = render("own_examples");
    assert!(examples.starts_with(&brief), "{examples}");
    assert!(!examples.contains("water bottle"), "{examples}");
    // Another format: its prologue and its prefix.
    let terse = render("terse_format");
    let terse_prefix =
        std::fs::read_to_string("tests/fixtures/variant_fields/terse_prefix.txt").unwrap();
    assert!(terse.starts_with(&terse_prefix), "{terse}");
    assert!(!terse.contains("Hi there"), "{terse}");
    // Overrides and planner fields leave the first prompt as it is.
    assert_eq!(render("blind_detector"), own);
    assert_eq!(render("tiny_budget"), own);
}

fn header_variant(t: &Transcript) -> serde_json::Value {
    t.header.variant.clone().unwrap()
}

fn eval_into(out: &Path) {
    let mut c = Compiler::new();
    let suite = c.compile_suite(Path::new(SUITE)).unwrap();
    let planner = c
        .load_planner(Path::new("specs/planners/text_feedback.yaml"), None)
        .unwrap();
    let opts = EvalOptions {
        out: out.to_path_buf(),
        jobs: 2,
        episodes: None,
        planner: PlannerConfig::new(
            planner,
            Some(PathBuf::from("specs/planners/text_feedback.yaml")),
            Default::default(),
        ),
        progress: false,
        retry_errors: false,
        force_resume: false,
        shard: None,
    };
    eval_suite(&mut c, &suite, &opts).unwrap();
}

#[test]
fn an_eval_runs_and_records_each_variants_settings_and_replays_them() {
    let dir = tmp("variant-fields");
    let out = dir.join("run");
    eval_into(&out);
    let read = |v: &str, seed: u32| {
        Transcript::read(
            &out.join(v)
                .join("pick_up_soda")
                .join(format!("seed-{seed:04}.jsonl")),
        )
        .unwrap()
    };
    // The prefix: none, or the file with its hash; the format with its hash.
    let t = read("no_examples", 0);
    assert_eq!(header_variant(&t)["prefix"], "none");
    assert_eq!(
        t.header.prefix_sha256.as_deref(),
        Some(monologue::internals::record::sha256_hex(b"").as_str())
    );
    let t = read("own_examples", 0);
    let v = header_variant(&t);
    let brief = std::fs::read("tests/fixtures/variant_fields/brief_prefix.txt").unwrap();
    assert_eq!(
        v["prefix"]["sha256"],
        monologue::internals::record::sha256_hex(&brief)
    );
    // Header paths are relative to the transcript, as the inputs' are.
    let at = out.join("own_examples/pick_up_soda");
    let p = at.join(v["prefix"]["path"].as_str().unwrap());
    assert_eq!(std::fs::read(p).unwrap(), brief);
    assert!(
        t.header
            .inputs
            .iter()
            .any(|f| f.path == v["prefix"]["path"]),
        "{:?}",
        t.header.inputs
    );
    let t = read("terse_format", 0);
    assert_eq!(t.header.format, "kitchen_terse");
    assert!(
        header_variant(&t)["format"]["path"]
            .as_str()
            .unwrap()
            .ends_with("kitchen_terse.yaml")
    );
    // Overrides: recorded as written, and they change the episode: a
    // success detector that always says no makes text_feedback retry.
    let t = read("blind_detector", 0);
    assert_eq!(
        header_variant(&t)["overrides"]["perception"]["success"]["false_negative"],
        1.0
    );
    let says_no = |t: &Transcript| {
        t.events
            .iter()
            .filter(|e| e.kind == "success" && e.data.get("ok") == Some(&serde_json::json!(false)))
            .count()
    };
    let plain = read("as_written", 0);
    assert!(
        says_no(&t) > says_no(&plain),
        "{} vs {}",
        says_no(&t),
        says_no(&plain)
    );
    // Planner fields: the header's planner is the one the episode ran, and
    // a budget of one state is not enough to plan.
    for seed in 0..2 {
        let t = read("tiny_budget", seed);
        let planner = t.header.planner.clone().unwrap();
        assert_eq!(planner["search"]["budget_states"], 1, "{planner}");
        assert_eq!(header_variant(&t)["planner"]["search"]["budget_states"], 1);
        assert_eq!(t.outcome.unwrap().reason, EndReason::PlannerGaveUp);
        let plain = read("as_written", seed);
        assert!(plain.header.planner.unwrap().get("search").is_none());
        assert!(plain.outcome.unwrap().success);
    }
    // The manifest lists the variants the same way, paths from the run.
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    let own = manifest["variants"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["name"] == "own_examples")
        .unwrap();
    assert_eq!(
        std::fs::read(out.join(own["prefix"]["path"].as_str().unwrap())).unwrap(),
        brief
    );
    // Every recording replays to the same events, from the run's copies.
    let n = transcript_files(&out).unwrap().len();
    assert_eq!(n, 12);
    for mode in [EnvMode::Recorded, EnvMode::Live] {
        let r = replay_dir(&out, mode, &Against::Recorded).unwrap();
        assert_eq!(r.episodes, n, "{}", r.text());
        assert_eq!(r.identical, n, "{}", r.text());
    }
    // A copy of the run elsewhere replays alone (the files from inputs/).
    let moved = dir.join("elsewhere/deeper/run");
    copy_dir(&out, &moved);
    let r = replay_dir(&moved, EnvMode::Recorded, &Against::Recorded).unwrap();
    assert_eq!(r.identical, n, "{}", r.text());
    // A resume with the same suite runs nothing again.
    eval_into(&out);
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dst = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &dst);
        } else {
            std::fs::copy(e.path(), dst).unwrap();
        }
    }
}

#[test]
fn eval_checks_a_variants_planner_fields_against_the_planner_it_runs() {
    // The suite's planner is text_feedback; with --planner the oracle's
    // search is still a field a variant can set, a scripted planner's not.
    let dir = tmp("variant-planner");
    let o = monologue(&[
        "eval",
        SUITE,
        "--planner",
        "specs/planners/scripted_example.yaml",
        "--out",
        dir.join("run").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("a variant cannot set `search` of the planner")
            && err.contains("variant_fields/suite.yaml:27:"),
        "{err}"
    );
}

#[test]
fn snap_snapshots_each_variants_prompt() {
    let dir = tmp("variant-snap");
    let opts = monologue::SnapOptions {
        seeds: 0..1,
        dir: Some(dir.clone()),
        mode: monologue::SnapMode::Accept,
        prune: false,
    };
    let report = monologue::snap(&[PathBuf::from(SUITE)], &opts, &mut |_| Ok('s')).unwrap();
    assert!(report.problems.is_empty(), "{}", report.text());
    let prompt = |variant: &str| {
        let name = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .find(|n| n.ends_with(&format!("~variant_fields.{variant}@prompt.snap")))
            .unwrap_or_else(|| panic!("no prompt snapshot of {variant}"));
        std::fs::read_to_string(dir.join(name)).unwrap()
    };
    assert!(prompt("as_written").contains("hold the snickers"));
    assert!(!prompt("no_examples").contains("hold the snickers"));
    let own = prompt("own_examples");
    assert!(
        own.contains("Robot: 1. pick up the snickers\n2. done."),
        "{own}"
    );
    assert!(!own.contains("water bottle"), "{own}");
    assert!(prompt("terse_format").contains("Robot: I am a kitchen robot."));
}

#[test]
fn shards_of_a_variant_run_merge_and_the_merge_replays() {
    // The variants' prefix and format paths are rewritten with the inputs'.
    let dir = tmp("variant-merge");
    let shard = |i: u32| {
        let out = dir.join(format!("s{i}"));
        let o = monologue(&[
            "eval",
            SUITE,
            "--shard",
            &format!("{i}/2"),
            "--out",
            out.to_str().unwrap(),
        ]);
        // tiny_budget's episodes end as planner_gave_up: exit 3.
        assert_eq!(o.status.code(), Some(3), "{o:?}");
        out
    };
    let (a, b) = (shard(0), shard(1));
    let all = dir.join("merged/deeper");
    let o = monologue(&[
        "merge",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--out",
        all.to_str().unwrap(),
        "--allow-errors",
    ]);
    assert!(o.status.success(), "{o:?}");
    let t = Transcript::read(&all.join("own_examples/pick_up_soda/seed-0001.jsonl")).unwrap();
    let p = header_variant(&t)["prefix"]["path"]
        .as_str()
        .unwrap()
        .to_string();
    let brief = std::fs::read("tests/fixtures/variant_fields/brief_prefix.txt").unwrap();
    assert_eq!(
        std::fs::read(all.join("own_examples/pick_up_soda").join(p)).unwrap(),
        brief
    );
    let r = replay_dir(&all, EnvMode::Recorded, &Against::Recorded).unwrap();
    assert_eq!((r.episodes, r.identical), (12, 12), "{}", r.text());
}

/// The fields a variant may set, per planner type, are fields of a planner
/// file (read off `PlannerSpec`'s schema), and the schema has the fields
/// every planner file names (a renamed field would fail here, not in a
/// user's suite).
#[test]
fn variant_planner_fields_are_planner_fields() {
    use monologue::internals::compile::{planner_fields, variant_planner_fields};
    use monologue::internals::spec::types::PlannerType;
    let all = planner_fields();
    for f in [
        "kind",
        "name",
        "type",
        "model",
        "search",
        "command",
        "completions",
    ] {
        assert!(all.iter().any(|x| x == f), "{f} not in {all:?}");
    }
    for t in [
        PlannerType::Openai,
        PlannerType::Oracle,
        PlannerType::Scripted,
        PlannerType::Recorded,
        PlannerType::TextFeedback,
        PlannerType::Pddl,
    ] {
        for f in variant_planner_fields(t) {
            assert!(
                all.iter().any(|x| x == f),
                "{t:?}: `{f}` is not a planner field"
            );
        }
    }
}
