//! Sharded evals (`eval --shard`) and `monologue merge`: shards of a
//! shipped suite merged are the single eval of it (transcripts and
//! summary.json equal but for measured times); the job-array paths by
//! their environment variables; merges refused; and a real one-node Slurm
//! (its daemons, config, state and logs all in a temp dir) running an
//! array of four shards of sim_paper.

use crate::common::{bin, tmp};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

const SUITE: &str = "specs/suites/sim_paper.yaml";

/// The job-array variables of the environment the tests run in: removed,
/// so that only what a test sets is seen.
const ARRAY_VARS: [&str; 5] = [
    "SLURM_ARRAY_TASK_ID",
    "SLURM_ARRAY_TASK_COUNT",
    "SLURM_ARRAY_TASK_MIN",
    "SLURM_ARRAY_TASK_MAX",
    "JOB_COMPLETION_INDEX",
];

fn clean() -> Command {
    let mut c = bin();
    for v in ARRAY_VARS {
        c.env_remove(v);
    }
    c
}

fn run(c: &mut Command, args: &[&str]) -> Output {
    c.args(args).output().expect("run monologue")
}

fn ok(o: &Output) -> String {
    assert!(
        o.status.success(),
        "exit {:?}\nstdout: {}\nstderr: {}",
        o.status.code(),
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).to_string()
}

/// The error of a failed command (its stderr), checked to be a user error.
fn refused(o: &Output) -> String {
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(2), "expected a refusal: {err}");
    err
}

fn eval(out: &Path, episodes: &str, shard: Option<&str>, jobs: &str) -> Output {
    let mut args = vec![
        "eval",
        SUITE,
        "--episodes",
        episodes,
        "--jobs",
        jobs,
        "-q",
        "--out",
    ];
    let o = out.to_str().unwrap();
    args.push(o);
    if let Some(s) = shard {
        args.extend(["--shard", s]);
    }
    run(&mut clean(), &args)
}

fn merge(out: &Path, shards: &[PathBuf], extra: &[&str]) -> Output {
    let mut c = clean();
    c.arg("merge").arg("-q").args(extra).arg("--out").arg(out);
    c.args(shards);
    c.output().expect("run monologue")
}

/// A JSON value without what is measured: latencies and wall times, and
/// the worker threads (a machine's, not the run's).
fn strip(v: &mut Value) {
    match v {
        Value::Object(o) => {
            for k in ["latency_ms", "wall_ms", "wall_s", "jobs"] {
                o.remove(k);
            }
            o.values_mut().for_each(strip);
        }
        Value::Array(a) => a.iter_mut().for_each(strip),
        _ => {}
    }
}

fn json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap()
}

/// Every transcript of a run, by its path in the run, as stripped records.
fn transcripts(dir: &Path) -> BTreeMap<PathBuf, Vec<Value>> {
    let mut out = BTreeMap::new();
    for f in monologue::internals::record::transcript_files(dir).unwrap() {
        let rel = f.strip_prefix(dir).unwrap().to_path_buf();
        let records = std::fs::read_to_string(&f)
            .unwrap()
            .lines()
            .map(|l| {
                let mut v: Value = serde_json::from_str(l).unwrap();
                strip(&mut v);
                v
            })
            .collect();
        out.insert(rel, records);
    }
    out
}

/// `merged` is the run `single` is, in everything but measured times.
fn assert_same_run(single: &Path, merged: &Path) {
    let (a, b) = (transcripts(single), transcripts(merged));
    assert!(!a.is_empty());
    assert_eq!(
        a.keys().collect::<Vec<_>>(),
        b.keys().collect::<Vec<_>>(),
        "the same episodes"
    );
    for (k, v) in &a {
        if let Some((x, y)) = v.iter().zip(&b[k]).find(|(x, y)| x != y) {
            panic!("{} differs:\n{x}\n{y}", k.display());
        }
        assert_eq!(v.len(), b[k].len(), "{} differs in length", k.display());
    }
    let (mut sa, mut sb) = (
        json(&single.join("summary.json")),
        json(&merged.join("summary.json")),
    );
    strip(&mut sa);
    strip(&mut sb);
    assert_eq!(sa, sb, "summary.json");
    assert_eq!(
        std::fs::read_to_string(single.join("manifest.json")).unwrap(),
        std::fs::read_to_string(merged.join("manifest.json")).unwrap(),
        "manifest.json"
    );
}

#[test]
fn shards_merge_into_the_single_eval() {
    let t = tmp("shards");
    let single = t.join("single");
    ok(&eval(&single, "4", None, "2"));
    // The shards one level deeper than the merged run: the transcripts'
    // relative file paths must be made again.
    let shards: Vec<PathBuf> = (0..3)
        .map(|i| t.join("shards").join(i.to_string()))
        .collect();
    let mut sizes = vec![];
    for (i, s) in shards.iter().enumerate() {
        ok(&eval(
            s,
            "4",
            Some(&format!("{i}/3")),
            if i == 1 { "2" } else { "1" },
        ));
        let m = json(&s.join("manifest.json"));
        assert_eq!(m["shard"]["index"], i);
        assert_eq!(m["shard"]["count"], 3);
        let sum = json(&s.join("summary.json"));
        assert_eq!(sum["shard"], serde_json::json!({"index": i, "count": 3}));
        assert_eq!(sum["not_run"], 0, "a shard expects only its own episodes");
        sizes.push(transcripts(s).len());
    }
    let total = transcripts(&single).len();
    assert_eq!(sizes.iter().sum::<usize>(), total);
    assert!(
        sizes.iter().max().unwrap() - sizes.iter().min().unwrap() <= 1,
        "{sizes:?}"
    );
    // Each shard has some of every task (the assignment interleaves).
    for s in &shards {
        let families: std::collections::BTreeSet<_> = transcripts(s)
            .keys()
            .map(|p| p.components().nth(1).unwrap().as_os_str().to_owned())
            .collect();
        assert!(families.len() > 1, "{families:?}");
    }

    let merged = t.join("merged");
    let out = ok(&merge(&merged, &shards, &[]));
    assert!(out.contains(&format!("{total} episodes")), "{out}");
    assert_same_run(&single, &merged);
    // The merged run's threads are the shards' together (1 + 2 + 1).
    assert_eq!(json(&merged.join("summary.json"))["jobs"], 4);
    assert!(merged.join("inputs").read_dir().unwrap().next().is_some());

    // report and replay work on the merged run.
    let site = t.join("site");
    ok(&run(
        &mut clean(),
        &[
            "report",
            merged.to_str().unwrap(),
            "--pictures",
            "none",
            "-q",
            "--out",
            site.to_str().unwrap(),
        ],
    ));
    assert!(site.join("index.html").is_file());
    let episode = merged.join("object/blocks_in_bowl/seed-0001.jsonl");
    let replayed = ok(&run(&mut clean(), &["replay", episode.to_str().unwrap()]));
    assert!(replayed.contains("identical"), "{replayed}");

    // Merging again into the merged run makes the same run.
    ok(&merge(&merged, &shards, &[]));
    assert_same_run(&single, &merged);

    // A shard resumes only as itself.
    let again = ok(&eval(&shards[0], "4", Some("0/3"), "1"));
    assert!(again.contains("(0 run now)"), "{again}");
    let err = refused(&eval(&shards[0], "4", Some("1/3"), "1"));
    assert!(
        err.contains("shard 0/3") && err.contains("shard 1/3"),
        "{err}"
    );
    let err = refused(&eval(&shards[0], "4", None, "1"));
    assert!(err.contains("whole run"), "{err}");
    let err = refused(&eval(&single, "4", Some("0/3"), "1"));
    assert!(err.contains("shard 0/3"), "{err}");
    // Nor is a merge written into or around a shard.
    let err = refused(&merge(&shards[0].join("m"), &shards, &[]));
    assert!(err.contains("one inside the other"), "{err}");
    let _ = std::fs::remove_dir_all(&t);
}

#[test]
fn job_array_indexes_from_the_environment() {
    let t = tmp("indexed");
    let single = t.join("single");
    ok(&eval(&single, "2", None, "1"));
    let dirs: Vec<PathBuf> = (0..3).map(|i| t.join(format!("shard-{i}"))).collect();
    let args = |d: &Path, shard: &str| {
        vec![
            "eval".to_string(),
            SUITE.into(),
            "--episodes".into(),
            "2".into(),
            "--jobs".into(),
            "1".into(),
            "-q".into(),
            "--shard".into(),
            shard.into(),
            "--out".into(),
            d.display().to_string(),
        ]
    };
    // Kubernetes Indexed Jobs: $JOB_COMPLETION_INDEX of --shard auto/N.
    for i in [0, 2] {
        let o = clean()
            .env("JOB_COMPLETION_INDEX", i.to_string())
            .args(args(&dirs[i], "auto/3"))
            .output()
            .unwrap();
        ok(&o);
        assert_eq!(json(&dirs[i].join("manifest.json"))["shard"]["index"], i);
    }
    // A Slurm array of ids 5-7: task 6 is shard 1 of 3.
    let o = clean()
        .envs([
            ("SLURM_ARRAY_TASK_ID", "6"),
            ("SLURM_ARRAY_TASK_MIN", "5"),
            ("SLURM_ARRAY_TASK_MAX", "7"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
        ])
        .args(args(&dirs[1], "auto"))
        .output()
        .unwrap();
    ok(&o);
    let m = json(&dirs[1].join("manifest.json"));
    assert_eq!(
        (m["shard"]["index"].as_u64(), m["shard"]["count"].as_u64()),
        (Some(1), Some(3))
    );
    let merged = t.join("merged");
    ok(&merge(&merged, &dirs, &[]));
    assert_same_run(&single, &merged);

    // What the environment does not say is asked for.
    let k8s = |index: &str, shard: &str| {
        let d = t.join("refused");
        clean()
            .env("JOB_COMPLETION_INDEX", index)
            .args(args(&d, shard))
            .output()
            .unwrap()
    };
    let err = refused(&k8s("1", "auto"));
    assert!(err.contains("--shard auto/N"), "{err}");
    let err = refused(&k8s("3", "auto/3"));
    assert!(err.contains("0 to 2"), "{err}");
    let err = refused(&k8s("x", "auto/3"));
    assert!(err.contains("JOB_COMPLETION_INDEX is `x`"), "{err}");
    let err = refused(
        &clean()
            .args(args(&t.join("refused"), "auto/3"))
            .output()
            .unwrap(),
    );
    assert!(err.contains("--shard I/3"), "{err}");
    let stepped = clean()
        .envs([
            ("SLURM_ARRAY_TASK_ID", "2"),
            ("SLURM_ARRAY_TASK_MIN", "0"),
            ("SLURM_ARRAY_TASK_MAX", "4"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
        ])
        .args(args(&t.join("refused"), "auto"))
        .output()
        .unwrap();
    let err = refused(&stepped);
    assert!(err.contains("not contiguous"), "{err}");
    assert!(!t.join("refused").exists(), "nothing written when refused");
    let _ = std::fs::remove_dir_all(&t);
}

#[test]
fn merge_refuses_what_is_not_one_whole_run() {
    let t = tmp("refuse");
    let a: Vec<PathBuf> = (0..2).map(|i| t.join(format!("a{i}"))).collect();
    for (i, d) in a.iter().enumerate() {
        ok(&eval(d, "2", Some(&format!("{i}/2")), "1"));
    }
    let out = t.join("merged");
    // Another run: other seeds.
    let b1 = t.join("b1");
    ok(&eval(&b1, "3", Some("1/2"), "1"));
    let err = refused(&merge(&out, &[a[0].clone(), b1.clone()], &[]));
    assert!(
        err.contains("not shards of one run") && err.contains("seeds"),
        "{err}"
    );
    // Cut into another number of shards.
    let c1 = t.join("c1");
    ok(&eval(&c1, "2", Some("1/3"), "1"));
    let err = refused(&merge(&out, &[a[0].clone(), c1], &[]));
    assert!(err.contains("0/2") && err.contains("1/3"), "{err}");
    // A gap.
    let err = refused(&merge(&out, &a[..1], &[]));
    assert!(
        err.contains("not given: 1/2") && err.contains("--shard 1/2"),
        "{err}"
    );
    // A whole run is not a shard.
    let whole = t.join("whole");
    ok(&eval(&whole, "1", None, "1"));
    let err = refused(&merge(&out, &[whole], &[]));
    assert!(err.contains("not a shard"), "{err}");
    // Not disjoint: an episode of shard 0 in shard 1's directory.
    let files = transcripts(&a[0]);
    let stray = files.keys().next().unwrap();
    let at = a[1].join(stray);
    std::fs::create_dir_all(at.parent().unwrap()).unwrap();
    std::fs::copy(a[0].join(stray), &at).unwrap();
    let err = refused(&merge(&out, &a, &[]));
    assert!(
        err.contains("not disjoint") && err.contains("shard 1/2"),
        "{err}"
    );
    std::fs::remove_file(&at).unwrap();
    // An episode that ended in an error: named, and merged only when allowed.
    let victim = a[1].join(transcripts(&a[1]).keys().next().unwrap());
    let text = std::fs::read_to_string(&victim).unwrap();
    let (head, last) = text.trim_end().rsplit_once('\n').unwrap();
    let mut outcome: Value = serde_json::from_str(last).unwrap();
    outcome["reason"] = "planner_error".into();
    outcome["success"] = false.into();
    std::fs::write(&victim, format!("{head}\n{outcome}\n")).unwrap();
    let err = refused(&merge(&out, &a, &[]));
    assert!(
        err.contains("1 episodes ended in an error")
            && err.contains(&victim.display().to_string())
            && err.contains("--allow-errors"),
        "{err}"
    );
    assert!(!out.exists(), "a refused merge writes nothing");
    ok(&merge(&out, &a, &["--allow-errors"]));
    let s = json(&out.join("summary.json"));
    assert_eq!(s["errors"], 1);
    let merged_victim = out.join(victim.strip_prefix(&a[1]).unwrap());
    let outcome_line = std::fs::read_to_string(&merged_victim).unwrap();
    assert!(outcome_line.contains("\"reason\":\"planner_error\""));
    // A missing episode is named.
    std::fs::remove_file(&victim).unwrap();
    let err = refused(&merge(&t.join("merged2"), &a, &[]));
    assert!(
        err.contains(&victim.display().to_string()) && err.contains("not run"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&t);
}

/// A one-node Slurm whose every file is in `dir`: munged on its own
/// socket and key, slurmctld and slurmd on free ports with their state,
/// spool, pid files and logs there. Stopped when dropped (a failing test
/// too): the job cancelled, the daemons sent SIGTERM, then SIGKILL.
struct Slurm {
    dir: PathBuf,
    job: Option<String>,
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("0.0.0.0:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

fn tool(name: &str) -> bool {
    Command::new("sh")
        .arg("-c")
        .arg(format!("command -v {name}"))
        .output()
        .is_ok_and(|o| o.status.success())
}

fn sh(cmd: &mut Command) -> Output {
    cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"))
}

impl Slurm {
    fn conf(&self) -> PathBuf {
        self.dir.join("slurm.conf")
    }

    fn command(&self, name: &str) -> Command {
        let mut c = Command::new(name);
        c.env("SLURM_CONF", self.conf());
        c
    }

    fn logs(&self) -> String {
        let mut s = String::new();
        for f in ["log/slurmctld.log", "log/slurmd.log", "munge/munged.log"] {
            let text = std::fs::read_to_string(self.dir.join(f)).unwrap_or_default();
            let tail: Vec<&str> = text.lines().rev().take(15).collect();
            s.push_str(&format!("--- {f}\n"));
            for l in tail.into_iter().rev() {
                s.push_str(l);
                s.push('\n');
            }
        }
        s
    }

    fn start(dir: &Path) -> Slurm {
        use std::os::unix::fs::PermissionsExt;
        for t in ["munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo"] {
            assert!(
                tool(t),
                "`{t}` is not on PATH: install Debian's slurm-wlm and munge (scripts/test does, as root or with sudo)"
            );
        }
        let s = Slurm {
            dir: dir.to_path_buf(),
            job: None,
        };
        // munged wants every directory above its socket searchable by all.
        std::fs::set_permissions(dir, std::fs::Permissions::from_mode(0o711)).unwrap();
        let munge = dir.join("munge");
        for d in ["munge", "state", "spool", "log", "shards"] {
            std::fs::create_dir_all(dir.join(d)).unwrap();
        }
        std::fs::set_permissions(&munge, std::fs::Permissions::from_mode(0o755)).unwrap();
        let key = munge.join("munge.key");
        let mut bytes = vec![0u8; 1024];
        use std::io::Read;
        std::fs::File::open("/dev/urandom")
            .unwrap()
            .read_exact(&mut bytes)
            .unwrap();
        std::fs::write(&key, &bytes).unwrap();
        std::fs::set_permissions(&key, std::fs::Permissions::from_mode(0o600)).unwrap();
        let socket = munge.join("munge.socket");
        let o = sh(Command::new("munged")
            .arg(format!("--socket={}", socket.display()))
            .arg(format!("--key-file={}", key.display()))
            .arg(format!("--pid-file={}", munge.join("munged.pid").display()))
            .arg(format!("--log-file={}", munge.join("munged.log").display()))
            .arg(format!(
                "--seed-file={}",
                munge.join("munged.seed").display()
            )));
        assert!(
            o.status.success(),
            "munged: {}\n{}",
            String::from_utf8_lossy(&o.stderr),
            s.logs()
        );
        let host = String::from_utf8(sh(Command::new("hostname").arg("-s")).stdout)
            .unwrap()
            .trim()
            .to_string();
        let user = String::from_utf8(sh(Command::new("id").arg("-un")).stdout)
            .unwrap()
            .trim()
            .to_string();
        let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
        let d = dir.display();
        let conf = format!(
            "ClusterName=monologuetest
SlurmctldHost={host}
SlurmctldPort={ctld}
SlurmdPort={slurmd}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={socket}
SlurmUser={user}
SlurmdUser={user}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName={host} CPUs={cpus} State=UNKNOWN
PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP
",
            ctld = free_port(),
            slurmd = free_port(),
            socket = socket.display(),
        );
        std::fs::write(s.conf(), conf).unwrap();
        for daemon in ["slurmctld", "slurmd"] {
            let o = sh(s.command(daemon).arg("-f").arg(s.conf()));
            assert!(
                o.status.success(),
                "{daemon}: {}\n{}",
                String::from_utf8_lossy(&o.stderr),
                s.logs()
            );
        }
        let start = Instant::now();
        loop {
            let o = sh(s.command("sinfo").args(["-h", "-o", "%T"]));
            let state = String::from_utf8_lossy(&o.stdout).trim().to_string();
            if state == "idle" {
                break;
            }
            assert!(
                start.elapsed() < Duration::from_secs(90),
                "the node is `{state}`, not idle, after 90 s: {}\n{}",
                String::from_utf8_lossy(&o.stderr),
                s.logs()
            );
            std::thread::sleep(Duration::from_millis(300));
        }
        s
    }
}

impl Drop for Slurm {
    fn drop(&mut self) {
        if let Some(job) = &self.job {
            let _ = self.command("scancel").arg(job).output();
        }
        let pid = |f: &str| -> Option<i32> {
            std::fs::read_to_string(self.dir.join(f))
                .ok()?
                .trim()
                .parse()
                .ok()
        };
        let pids: Vec<i32> = ["slurmd.pid", "slurmctld.pid", "munge/munged.pid"]
            .iter()
            .filter_map(|f| pid(f))
            .filter(|&p| p > 1)
            .collect();
        for &p in &pids {
            // SAFETY: signals to the daemons this test started, by the pid each wrote.
            unsafe { libc::kill(p, libc::SIGTERM) };
        }
        let start = Instant::now();
        // SAFETY: signal 0 only asks whether the process is there.
        let alive = |p: i32| unsafe { libc::kill(p, 0) } == 0;
        while pids.iter().any(|&p| alive(p)) && start.elapsed() < Duration::from_secs(10) {
            std::thread::sleep(Duration::from_millis(100));
        }
        for &p in pids.iter().filter(|&&p| alive(p)) {
            // SAFETY: as above.
            unsafe { libc::kill(p, libc::SIGKILL) };
        }
    }
}

#[test]
fn a_slurm_array_of_four_shards_merges_into_the_single_eval() {
    let t = tmp("slurm");
    let mut slurm = Slurm::start(&t);
    let shards = t.join("shards");
    let script = t.join("job.sh");
    std::fs::write(
        &script,
        "#!/bin/sh\n\
         # One shard of the suite per array task (docs/cluster.md).\n\
         exec \"$MONOLOGUE\" eval \"$SUITE\" --shard auto --jobs 1 -q --out \"$SHARDS/$SLURM_ARRAY_TASK_ID\"\n",
    )
    .unwrap();
    let home = std::env::temp_dir().join(format!("monologue-test-{}-home", std::process::id()));
    let o = sh(slurm
        .command("sbatch")
        .args(["--parsable", "--array=0-3"])
        .arg("-o")
        .arg(t.join("slurm-%A_%a.out"))
        // The same working directory and suite path as the single eval: the
        // planner's path is recorded as the suite names it.
        .arg("-D")
        .arg(std::env::current_dir().unwrap())
        .arg(&script)
        .env("MONOLOGUE", env!("CARGO_BIN_EXE_monologue"))
        .env("SUITE", SUITE)
        .env("SHARDS", &shards)
        .env("HOME", &home)
        .env("XDG_CACHE_HOME", home.join(".cache"))
        .env("MONOLOGUE_CACHE", home.join("responses.sqlite")));
    assert!(
        o.status.success(),
        "sbatch: {}\n{}",
        String::from_utf8_lossy(&o.stderr),
        slurm.logs()
    );
    let job = String::from_utf8_lossy(&o.stdout).trim().to_string();
    slurm.job = Some(job.clone());
    // The single eval meanwhile, on this machine.
    let single = t.join("single");
    ok(&run(
        &mut clean(),
        &[
            "eval",
            SUITE,
            "--jobs",
            "2",
            "-q",
            "--out",
            single.to_str().unwrap(),
        ],
    ));
    let start = Instant::now();
    loop {
        let o = sh(slurm.command("squeue").args(["-h", "-j", &job]));
        if String::from_utf8_lossy(&o.stdout).trim().is_empty() {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(600),
            "the array job {job} did not finish in 600 s\n{}",
            slurm.logs()
        );
        std::thread::sleep(Duration::from_millis(500));
    }
    slurm.job = None;
    let dirs: Vec<PathBuf> = (0..4).map(|i| shards.join(i.to_string())).collect();
    for (i, d) in dirs.iter().enumerate() {
        let log =
            std::fs::read_to_string(t.join(format!("slurm-{job}_{i}.out"))).unwrap_or_default();
        assert!(
            d.join("summary.json").is_file(),
            "array task {i} wrote no summary; its output:\n{log}\n{}",
            slurm.logs()
        );
        let m = json(&d.join("manifest.json"));
        assert_eq!(m["shard"]["index"], i, "{log}");
        assert_eq!(m["shard"]["count"], 4, "{log}");
    }
    let merged = t.join("merged");
    ok(&merge(&merged, &dirs, &[]));
    assert_eq!(
        transcripts(&merged).len(),
        1200,
        "sim_paper is 1,200 episodes"
    );
    assert_same_run(&single, &merged);
    drop(slurm);
    let _ = std::fs::remove_dir_all(&t);
}
