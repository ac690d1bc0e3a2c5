//! TextWorldExpress through the process protocol, for real: the package's
//! game engine on a JRE, in the venv of `scripts/process-envs.sh install`
//! (`.ci/run` installs both; `eval "$(scripts/process-envs.sh env)"` sets
//! MONOLOGUE_TWX_PYTHON). Without them these tests fail, saying so: they
//! never pass without the games.

use crate::common::{monologue, tmp};

fn twx_python() -> String {
    let p = std::env::var("MONOLOGUE_TWX_PYTHON").unwrap_or_else(|_| {
        panic!(
            "MONOLOGUE_TWX_PYTHON is not set: run scripts/process-envs.sh install, then \
             eval \"$(scripts/process-envs.sh env)\" (needs Java 17: Debian default-jre-headless)"
        )
    });
    assert!(
        std::path::Path::new(&p).exists(),
        "MONOLOGUE_TWX_PYTHON={p} does not exist"
    );
    p
}

#[test]
fn the_expert_solves_both_suites_and_every_episode_replays() {
    twx_python();
    let dir = tmp("twx");
    let out = dir.join("run");
    let o = monologue(&[
        "eval",
        "specs/suites/textworld.yaml",
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for row in summary["families"].as_array().unwrap() {
        assert_eq!(
            row["episodes"],
            50 * if row["family"] == "total" { 2 } else { 1 },
            "{row}"
        );
        assert!(row["rate"].as_f64().unwrap() >= 0.98, "{row}");
    }
    for mode in ["recorded", "live"] {
        let r = monologue(&["replay", out.to_str().unwrap(), "--env", mode]);
        let text = String::from_utf8_lossy(&r.stdout);
        assert_eq!(r.status.code(), Some(0), "{mode}: {text}");
        assert!(
            text.starts_with("200 episodes: 200 identical"),
            "{mode}: {text}"
        );
    }
}

#[test]
fn the_adapters_speak_the_protocol() {
    let py = twx_python();
    for (adapter, args) in [
        (
            "scripts/envs/textworld_express_env.py",
            vec![
                "--game",
                "twc",
                "--game-params",
                "numLocations=1,numItemsToPutAway=2,includeDoors=0,limitInventorySize=0",
                "--seeds",
                "0..4",
            ],
        ),
        (
            "scripts/envs/gym_frozen_lake_env.py",
            vec!["--seeds", "0..2"],
        ),
    ] {
        let o = std::process::Command::new("python3")
            .arg("scripts/envs/protocol_check.py")
            .arg(&py)
            .arg(adapter)
            .args(&args)
            .output()
            .unwrap();
        let said =
            String::from_utf8_lossy(&o.stdout).to_string() + &String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{adapter}: {said}");
        assert!(said.contains("protocol ok"), "{adapter}: {said}");
    }
}

#[test]
fn the_frozen_lake_example_runs_and_replays() {
    twx_python();
    assert!(
        std::env::var("MONOLOGUE_GYM_PYTHON").is_ok(),
        "MONOLOGUE_GYM_PYTHON is not set: eval \"$(scripts/process-envs.sh env)\""
    );
    let dir = tmp("frozen");
    let ep = dir.join("ep.jsonl");
    let check = monologue(&["check", "docs/examples/frozen_lake"]);
    assert_eq!(
        check.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    let run = monologue(&[
        "run",
        "docs/examples/frozen_lake/task.yaml",
        "--out",
        ep.to_str().unwrap(),
    ]);
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    for mode in ["recorded", "live"] {
        let r = monologue(&["replay", ep.to_str().unwrap(), "--env", mode]);
        assert_eq!(String::from_utf8_lossy(&r.stdout), "identical\n", "{mode}");
    }
}
