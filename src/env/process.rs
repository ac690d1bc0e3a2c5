//! An external simulator as a child process speaking JSON Lines (the
//! protocol of docs/process-env.md): hello, reset with the episode's seed
//! and parameters, act with the parsed action and its text, close. Each
//! message has a timeout; a crash, a hang, a line that is not a JSON
//! object (or longer than [`MAX_LINE`]), an exit that leaves stdout to a
//! process the program started, or an observation text the transcript
//! cannot show (empty, or with a line break) ends the episode as
//! `env_error` with the tail of the program's stderr (its last
//! [`STDERR_TAIL`] bytes, read in chunks). One process per thread serves
//! its episodes one after the other (an eval worker keeps its process
//! across episodes); a failed one is dropped and the next episode starts
//! another.
//!
//! Each program is a process group of its own, killed whole whenever the
//! program is closed, dropped or fails; on Linux it also gets a
//! parent-death signal, so it dies with monologue. Programs are started
//! from one long-lived thread, since that signal comes when the thread
//! that started a program ends.

use super::world::World;
use super::{ActResult, Action, EnvError, Environment, ObserveContext, Vocab};
use crate::cancel::interrupted;
use crate::lang::evaluator::Value;
use crate::spec::types::{EnvSpec, ProcessSpec};
use serde_json::{Map, Value as Json, json};
use std::cell::RefCell;
use std::collections::{HashMap, VecDeque};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

/// The protocol version this side speaks.
pub const PROTOCOL: u64 = 1;
/// Bytes of stderr kept for messages (the last ones).
const STDERR_TAIL: usize = 8 << 10;
/// Longest line read from the program, bytes.
const MAX_LINE: usize = 16 << 20;
/// How long lines may still come after the program exited, and how long
/// a program that closed its stdout has to exit.
const GRACE: Duration = Duration::from_millis(250);

/// A running program, after a successful hello.
struct Program {
    child: Child,
    stdin: ChildStdin,
    lines: Receiver<Result<String, String>>,
    stderr: Arc<Mutex<Tail>>,
    /// Says when the stderr reader is done (the pipe closed).
    stderr_done: Receiver<()>,
    /// Whether the process group was killed (it is, once).
    ended: bool,
    timeout: Duration,
    /// What hello answered.
    capabilities: Map<String, Json>,
}

/// The last [`STDERR_TAIL`] bytes a program wrote to stderr.
#[derive(Default)]
struct Tail {
    bytes: VecDeque<u8>,
    /// Whether earlier bytes were dropped.
    cut: bool,
}

impl Tail {
    fn push(&mut self, chunk: &[u8]) {
        let chunk = &chunk[chunk.len().saturating_sub(STDERR_TAIL)..];
        let over = (self.bytes.len() + chunk.len()).saturating_sub(STDERR_TAIL);
        if over > 0 {
            self.bytes.drain(..over);
            self.cut = true;
        }
        self.bytes.extend(chunk);
    }

    /// The tail as text: from a line start (or a character boundary) when
    /// cut, invalid UTF-8 and control characters (but newlines and tabs)
    /// replaced, trailing blank space trimmed.
    fn text(&self) -> String {
        let bytes: Vec<u8> = self.bytes.iter().copied().collect();
        let mut from = 0;
        if self.cut {
            // Continuation bytes of a character cut in two.
            from = bytes
                .iter()
                .take(3)
                .take_while(|&&b| b & 0xC0 == 0x80)
                .count();
            // A line cut in two, when a line starts soon after.
            if let Some(i) = bytes[from..].iter().take(1024).position(|&b| b == b'\n')
                && from + i + 1 < bytes.len()
            {
                from += i + 1;
            }
        }
        let text: String = String::from_utf8_lossy(&bytes[from..])
            .chars()
            .map(|c| {
                if c.is_control() && c != '\n' && c != '\t' {
                    '\u{FFFD}'
                } else {
                    c
                }
            })
            .collect();
        let text = text.trim_end();
        if self.cut && !text.is_empty() {
            format!("[...]\n{text}")
        } else {
            text.to_string()
        }
    }
}

thread_local! {
    /// This thread's programs, by command line, waiting for their next episode.
    static IDLE: RefCell<HashMap<String, Program>> = RefCell::new(HashMap::new());
}

/// A program's command in a process group of its own (so that it and
/// whatever it starts are ended together) that, on Linux, is killed when
/// monologue dies (the parent-death signal).
fn own_group(cmd: &mut Command) {
    #[cfg(unix)]
    {
        use std::os::unix::process::CommandExt;
        cmd.process_group(0);
        #[cfg(target_os = "linux")]
        {
            let parent = std::process::id() as libc::pid_t;
            // SAFETY: between fork and exec the closure only calls prctl and
            // getppid (async-signal-safe) and allocates nothing.
            unsafe {
                cmd.pre_exec(move || {
                    let kill = libc::SIGKILL as libc::c_ulong;
                    if libc::prctl(libc::PR_SET_PDEATHSIG, kill, 0, 0, 0) != 0 {
                        return Err(std::io::Error::last_os_error());
                    }
                    // monologue died before the signal was set.
                    if libc::getppid() != parent {
                        return Err(std::io::Error::from_raw_os_error(libc::ESRCH));
                    }
                    Ok(())
                });
            }
        }
    }
    #[cfg(not(unix))]
    let _ = cmd;
}

/// A spawn request for the spawner thread and where its answer goes.
type SpawnJob = (Command, std::sync::mpsc::Sender<std::io::Result<Child>>);

/// Starts a command from one thread that lives as long as monologue.
/// Linux sends the parent-death signal when the *thread* that started a
/// program ends, not the process: started from an eval worker (a scoped
/// thread that ends after its episodes) a program would be killed with
/// its worker, and one handed to another thread could die under it.
fn spawn(cmd: Command) -> std::io::Result<Child> {
    static SPAWNER: OnceLock<Option<std::sync::mpsc::Sender<SpawnJob>>> = OnceLock::new();
    let spawner = SPAWNER.get_or_init(|| {
        let (tx, rx) = std::sync::mpsc::channel::<SpawnJob>();
        std::thread::Builder::new()
            .name("monologue-spawner".into())
            .spawn(move || {
                for (mut cmd, reply) in rx {
                    let _ = reply.send(cmd.spawn());
                }
            })
            .ok()
            .map(|_| tx)
    });
    let Some(spawner) = spawner else {
        // No thread could be started: from this one (the signal then
        // comes when this thread ends).
        let mut cmd = cmd;
        return cmd.spawn();
    };
    let (tx, rx) = std::sync::mpsc::channel();
    if let Err(std::sync::mpsc::SendError((mut cmd, _))) = spawner.send((cmd, tx)) {
        return cmd.spawn();
    }
    rx.recv().unwrap_or_else(|_| {
        Err(std::io::Error::other(
            "the thread that starts programs is gone",
        ))
    })
}

impl Program {
    fn start(spec: &ProcessSpec, base: &Path, key: &str) -> Result<Program, EnvError> {
        let argv: Vec<String> = spec.command.iter().map(|a| expand(a, base)).collect();
        let (exe, args) = argv
            .split_first()
            .ok_or_else(|| EnvError::Backend("the process env has an empty command".into()))?;
        let mut cmd = Command::new(exe);
        cmd.args(args)
            .current_dir(if base.as_os_str().is_empty() {
                Path::new(".")
            } else {
                base
            })
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        own_group(&mut cmd);
        let mut child =
            spawn(cmd).map_err(|e| EnvError::Backend(format!("cannot start `{key}`: {e}")))?;
        let (stdin, stdout, stderr) =
            match (child.stdin.take(), child.stdout.take(), child.stderr.take()) {
                (Some(i), Some(o), Some(e)) => (i, o, e),
                _ => {
                    kill_group(&mut child);
                    let _ = child.wait();
                    return Err(EnvError::Backend(format!(
                        "`{key}`: no pipes to the process"
                    )));
                }
            };
        // Room for one line: a program that writes more than it is asked
        // for waits (its pipe fills) instead of filling monologue's memory.
        let (tx, lines) = std::sync::mpsc::sync_channel(1);
        std::thread::spawn(move || {
            let mut r = BufReader::new(stdout);
            loop {
                let mut buf = Vec::new();
                let got = read_line_capped(&mut r, &mut buf);
                let msg = match got {
                    Ok(0) => break,
                    Ok(_) => {
                        String::from_utf8(buf).map_err(|_| "a line that is not UTF-8".to_string())
                    }
                    Err(e) => Err(e),
                };
                let stop = msg.is_err();
                if tx.send(msg).is_err() || stop {
                    break;
                }
            }
        });
        let tail = Arc::new(Mutex::new(Tail::default()));
        let sink = tail.clone();
        let (done, stderr_done) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut stderr = stderr;
            let mut chunk = [0u8; 4096];
            loop {
                match stderr.read(&mut chunk) {
                    Ok(0) => break,
                    Ok(n) => {
                        if let Ok(mut t) = sink.lock() {
                            t.push(&chunk[..n]);
                        }
                    }
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                    Err(_) => break,
                }
            }
            let _ = done.send(());
        });
        let mut p = Program {
            child,
            stdin,
            lines,
            stderr: tail,
            stderr_done,
            ended: false,
            timeout: Duration::try_from_secs_f64(spec.timeout_s.clamp(0.01, 86_400.0))
                .unwrap_or(Duration::from_secs(30)),
            capabilities: Map::new(),
        };
        let hello = p.ask(
            json!({"op": "hello", "protocol": PROTOCOL, "monologue": env!("CARGO_PKG_VERSION")}),
            "hello",
        )?;
        if hello.get("protocol").and_then(Json::as_u64) != Some(PROTOCOL) {
            return Err(p.fail(format!(
                "`{key}` speaks protocol {}, not {PROTOCOL}",
                hello
                    .get("protocol")
                    .map(|v| v.to_string())
                    .unwrap_or("(none)".into())
            )));
        }
        p.capabilities = hello;
        Ok(p)
    }

    /// Sends a request and reads its answer (the same `op`), within the timeout.
    fn ask(&mut self, req: Json, op: &str) -> Result<Map<String, Json>, EnvError> {
        let line = req.to_string() + "\n";
        if let Err(e) = self
            .stdin
            .write_all(line.as_bytes())
            .and_then(|_| self.stdin.flush())
        {
            return Err(self.fail(format!("writing `{op}` to the process failed: {e}")));
        }
        let until = Instant::now() + self.timeout;
        // When the program was first seen to have exited.
        let mut exited: Option<Instant> = None;
        let text = loop {
            if interrupted() {
                return Err(self.fail("interrupted by the user".into()));
            }
            let left = until.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Err(self.fail(format!(
                    "no answer to `{op}` within {:.1} s",
                    self.timeout.as_secs_f64()
                )));
            }
            if exited.is_none() && self.has_exited() {
                exited = Some(Instant::now());
            }
            if exited.is_some_and(|t| t.elapsed() >= GRACE) {
                // Its stdout is still open: something it started holds it.
                let status = self.status();
                return Err(self.fail(format!(
                    "the process exited ({status}) but a process it started still holds its stdout; \
                     no answer to `{op}` can come (a program must answer itself, and exit only after `close`)"
                )));
            }
            match self.lines.recv_timeout(left.min(Duration::from_millis(50))) {
                Ok(Ok(t)) if t.trim().is_empty() => continue,
                Ok(Ok(t)) => break t,
                Ok(Err(why)) => return Err(self.fail(format!("the process wrote {why}"))),
                Err(RecvTimeoutError::Timeout) => continue,
                Err(RecvTimeoutError::Disconnected) => {
                    // Its stdout is closed; it is exiting, or it closed it.
                    let until = Instant::now() + GRACE;
                    while !self.has_exited() && Instant::now() < until {
                        std::thread::sleep(Duration::from_millis(5));
                    }
                    if !self.has_exited() {
                        return Err(self.fail(format!(
                            "the process closed its stdout before answering `{op}`"
                        )));
                    }
                    let status = self.status();
                    return Err(self.fail(format!(
                        "the process ended ({status}) before answering `{op}`"
                    )));
                }
            }
        };
        let answer: Map<String, Json> = match serde_json::from_str::<Json>(&text) {
            Ok(Json::Object(m)) => m,
            _ => {
                let shown: String = text.chars().take(200).collect();
                return Err(self.fail(format!(
                    "the process answered `{op}` with a line that is not a JSON object: {shown:?}"
                )));
            }
        };
        match answer.get("op").and_then(Json::as_str) {
            Some(o) if o == op => Ok(answer),
            Some("error") => {
                let msg = answer
                    .get("message")
                    .and_then(Json::as_str)
                    .unwrap_or("(no message)");
                Err(EnvError::Backend(format!("the process says: {msg}")))
            }
            other => Err(self.fail(format!("the process answered `{op}` with op {other:?}"))),
        }
    }

    /// Whether the program itself has exited. On Linux it is not reaped
    /// (its pid, the group's id, stays taken until [`Program::end`]).
    fn has_exited(&mut self) -> bool {
        #[cfg(target_os = "linux")]
        {
            let pid: libc::id_t = self.child.id();
            // SAFETY: waitid fills `info`, a plain C struct zeroed here.
            let mut info: libc::siginfo_t = unsafe { std::mem::zeroed() };
            let flags = libc::WEXITED | libc::WNOHANG | libc::WNOWAIT;
            let r = unsafe { libc::waitid(libc::P_PID, pid, &mut info, flags) };
            // SAFETY: for a child that exited, waitid set si_pid.
            r == 0 && unsafe { info.si_pid() } != 0
        }
        #[cfg(not(target_os = "linux"))]
        {
            matches!(self.child.try_wait(), Ok(Some(_)))
        }
    }

    /// The program's exit status, once it exited (it is reaped, and the
    /// rest of its group ended).
    fn status(&mut self) -> String {
        self.end()
            .map(|s| s.to_string())
            .unwrap_or_else(|| "status unknown".into())
    }

    /// Ends the program and everything in its process group, and reaps it.
    fn end(&mut self) -> Option<std::process::ExitStatus> {
        if !self.ended {
            self.ended = true;
            kill_group(&mut self.child);
        }
        self.child.wait().ok()
    }

    /// An error with the tail of the program's stderr; the program is ended.
    fn fail(&mut self, why: String) -> EnvError {
        self.end();
        // Its stderr closes when the group is gone (unless a process that
        // left the group holds it): what it wrote last is then all read.
        let _ = self.stderr_done.recv_timeout(Duration::from_millis(500));
        let tail = self.stderr.lock().map(|t| t.text()).unwrap_or_default();
        if tail.is_empty() {
            EnvError::Backend(why)
        } else {
            EnvError::Backend(format!("{why}; its stderr ended with:\n{tail}"))
        }
    }

    fn close(mut self) {
        // Drop ends what has not exited by the deadline.
        let _ = self.stdin.write_all(b"{\"op\":\"close\"}\n");
        let _ = self.stdin.flush();
        let until = Instant::now() + Duration::from_secs(1);
        while Instant::now() < until && !self.has_exited() {
            std::thread::sleep(Duration::from_millis(10));
        }
    }
}

/// Kills a program's process group (the program and all it started that
/// stayed in it), before the program is reaped so that the group's id is
/// still its own.
fn kill_group(child: &mut Child) {
    #[cfg(unix)]
    if let Ok(pgid) = libc::pid_t::try_from(child.id()) {
        // SAFETY: a plain system call; the group is the child's own (setpgid at spawn).
        unsafe {
            libc::killpg(pgid, libc::SIGKILL);
        }
    }
    let _ = child.kill();
}

impl Drop for Program {
    fn drop(&mut self) {
        self.end();
    }
}

/// Each channel the env file declares is one the program observes, with
/// at least the declared fields.
fn check_channels(
    hello: &Map<String, Json>,
    declared: &indexmap::IndexMap<String, Vec<String>>,
    key: &str,
) -> Result<(), String> {
    let offered = hello.get("channels").and_then(Json::as_object);
    for (ch, fields) in declared {
        let Some(have) = offered.and_then(|o| o.get(ch)).and_then(Json::as_array) else {
            return Err(format!(
                "`{key}` does not observe the channel `{ch}` its env file declares"
            ));
        };
        for f in fields {
            if !have.iter().any(|h| h.as_str() == Some(f)) {
                return Err(format!("`{key}`'s channel `{ch}` has no field `{f}`"));
            }
        }
    }
    Ok(())
}

/// Why an observation's fields cannot be shown, if they cannot: a text
/// becomes part of a line of the transcript, which must parse back into
/// the same text, so it is not empty (nothing would be there to read
/// back) and holds no line break.
fn unshowable(channel: &str, fields: &Map<String, Json>) -> Option<String> {
    for (name, v) in fields {
        let Json::String(text) = v else { continue };
        if text.is_empty() {
            return Some(format!(
                "the process's `{channel}` observation has an empty `{name}`: a text field must \
                 hold some text, which the transcript shows and reads back; for nothing, send \
                 words that say so (\"nothing\", \"You see nothing special.\"; docs/process-env.md)"
            ));
        }
        if text.contains(['\n', '\r']) {
            return Some(format!(
                "the process's `{channel}` observation's `{name}` holds a line break: a text \
                 field is one line of the transcript; join its lines with spaces (docs/process-env.md)"
            ));
        }
    }
    None
}

/// Reads one line of at most [`MAX_LINE`] bytes (without its newline).
fn read_line_capped(r: &mut impl BufRead, buf: &mut Vec<u8>) -> Result<usize, String> {
    loop {
        let chunk = r
            .fill_buf()
            .map_err(|e| format!("an unreadable line: {e}"))?;
        if chunk.is_empty() {
            return Ok(buf.len());
        }
        match chunk.iter().position(|&b| b == b'\n') {
            Some(i) => {
                buf.extend_from_slice(&chunk[..i]);
                r.consume(i + 1);
                return Ok(buf.len() + 1);
            }
            None => {
                let n = chunk.len();
                buf.extend_from_slice(chunk);
                r.consume(n);
                if buf.len() > MAX_LINE {
                    return Err(format!(
                        "a line longer than {} MiB to stdout (an answer is one JSON object on one line)",
                        MAX_LINE >> 20
                    ));
                }
            }
        }
    }
}

/// `${NAME}` and `${NAME:-default}` from the environment; a relative path
/// (one that names an existing file next to the env file) made absolute.
fn expand(arg: &str, base: &Path) -> String {
    let mut out = String::new();
    let mut rest = arg;
    while let Some(i) = rest.find("${") {
        out.push_str(&rest[..i]);
        let Some(j) = rest[i..].find('}') else {
            out.push_str(&rest[i..]);
            rest = "";
            break;
        };
        let inner = &rest[i + 2..i + j];
        let (name, default) = match inner.split_once(":-") {
            Some((n, d)) => (n, Some(d)),
            None => (inner, None),
        };
        let v = std::env::var(name).ok().filter(|v| !v.is_empty());
        out.push_str(&v.or(default.map(str::to_string)).unwrap_or_default());
        rest = &rest[i + j + 1..];
    }
    out.push_str(rest);
    let p = Path::new(&out);
    if p.is_relative()
        && (out.starts_with("./") || out.starts_with("../") || base.join(p).is_file())
    {
        let joined = std::path::absolute(base.join(p)).unwrap_or_else(|_| base.join(p));
        return crate::spec::normalize(&joined).display().to_string();
    }
    out
}

/// The command line of a process env, for keying and messages.
pub fn command_key(spec: &ProcessSpec, base: &Path) -> String {
    spec.command
        .iter()
        .map(|a| expand(a, base))
        .collect::<Vec<_>>()
        .join(" ")
}

/// A process env running one episode.
pub struct ProcessEnv {
    world: World,
    program: Option<Program>,
    key: String,
    /// Why the episode cannot go on, if it cannot.
    broken: Option<EnvError>,
    observations: Map<String, Json>,
    valid: Option<Vec<String>>,
    expert: Option<String>,
    start: Map<String, Json>,
}

impl ProcessEnv {
    /// Takes this thread's idle program for the command (or starts one) and
    /// resets it with the seed and parameters. A failure is kept and every
    /// call then says so (the episode ends as `env_error`).
    pub fn open(
        spec: &Arc<EnvSpec>,
        vocab: Arc<Vocab>,
        scene: &super::scene::Scene,
        seed: u64,
        task_params: &Map<String, Json>,
    ) -> ProcessEnv {
        let world = scene.world(vocab);
        let mut env = ProcessEnv {
            world,
            program: None,
            key: String::new(),
            broken: None,
            observations: Map::new(),
            valid: None,
            expert: None,
            start: Map::new(),
        };
        let Some(ps) = &spec.process else {
            env.broken = Some(EnvError::Backend("a process env needs `process:`".into()));
            return env;
        };
        let base = spec.source_dir.clone().unwrap_or_default();
        env.key = command_key(ps, &base);
        let idle = IDLE.with(|m| m.borrow_mut().remove(&env.key));
        let program = match idle {
            Some(p) => Ok(p),
            None => Program::start(ps, &base, &env.key),
        };
        let mut params = ps.params.clone();
        params.extend(task_params.clone());
        let program = program.and_then(|mut p| {
            check_channels(&p.capabilities, &spec.channels, &env.key).map_err(|e| p.fail(e))?;
            Ok(p)
        });
        match program {
            Ok(mut p) => match p.ask(
                json!({"op": "reset", "seed": seed, "params": params}),
                "reset",
            ) {
                Ok(answer) => {
                    env.program = Some(p);
                    env.take(&answer);
                    if let Some(task) = answer.get("task").and_then(Json::as_str) {
                        env.world
                            .names
                            .insert("env_task".into(), Value::Str(task.to_string()));
                        env.start.insert("env_task".into(), task.into());
                    }
                    for k in ["done", "success", "score", "reward"] {
                        if let Some(v) = env.world.names.get(k) {
                            env.start.insert(k.into(), v.to_json());
                        }
                    }
                }
                Err(e) => env.broken = Some(e),
            },
            Err(e) => env.broken = Some(e),
        }
        env
    }

    /// Keeps what an answer says: observations, valid actions, the expert's
    /// next action, and the facts goals read.
    fn take(&mut self, answer: &Map<String, Json>) -> Map<String, Json> {
        if let Some(Json::Object(o)) = answer.get("observations") {
            for (k, v) in o {
                self.observations.insert(k.clone(), v.clone());
            }
        }
        self.valid = answer
            .get("valid_actions")
            .and_then(Json::as_array)
            .map(|a| {
                a.iter()
                    .filter_map(|x| x.as_str().map(str::to_string))
                    .collect()
            });
        self.expert = answer
            .get("expert")
            .and_then(Json::as_str)
            .map(str::to_string);
        let mut facts = Map::new();
        for k in ["done", "success", "score", "reward"] {
            let v = answer.get(k).cloned().unwrap_or(match k {
                "done" | "success" => Json::Bool(false),
                _ => json!(0.0),
            });
            self.world.names.insert(k.into(), Value::from_json(&v));
            facts.insert(k.into(), v);
        }
        facts
    }

    fn program(&mut self) -> Result<&mut Program, EnvError> {
        if let Some(e) = &self.broken {
            return Err(e.clone());
        }
        self.program
            .as_mut()
            .ok_or_else(|| EnvError::Backend("the process is gone".into()))
    }
}

impl Drop for ProcessEnv {
    /// A healthy program goes back to this thread for the next episode.
    fn drop(&mut self) {
        if let Some(p) = self.program.take() {
            if self.broken.is_some() {
                drop(p);
                return;
            }
            let key = self.key.clone();
            IDLE.with(|m| {
                if let Some(old) = m.borrow_mut().insert(key, p) {
                    old.close();
                }
            });
        }
    }
}

/// Closes this thread's idle programs (an eval worker calls it when done).
pub fn close_idle() {
    let all: Vec<Program> = IDLE.with(|m| m.borrow_mut().drain().map(|(_, p)| p).collect());
    for p in all {
        p.close();
    }
}

impl Environment for ProcessEnv {
    fn world(&self) -> &World {
        &self.world
    }

    fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    fn execute(&mut self, a: &Action) -> Result<ActResult, EnvError> {
        let text = a.args.values().cloned().collect::<Vec<_>>().join(" ");
        let req = json!({"op": "act", "action": {"skill": a.skill, "args": a.args, "text": text}});
        let answer = match self.program()?.ask(req, "act") {
            Ok(a) => a,
            Err(e) => {
                self.broken = Some(e.clone());
                return Err(e);
            }
        };
        let facts = self.take(&answer);
        Ok(ActResult {
            ok: answer.get("ok").and_then(Json::as_bool).unwrap_or(true),
            detail: answer
                .get("detail")
                .and_then(Json::as_str)
                .map(str::to_string),
            disturbance: None,
            facts,
        })
    }

    fn observe(
        &mut self,
        channel: &str,
        _ctx: &ObserveContext,
    ) -> Result<Map<String, Json>, EnvError> {
        self.program()?;
        match self.observations.get(channel) {
            Some(Json::Object(fields)) => {
                // The episode ends; the program stays fit for the next one.
                if let Some(why) = unshowable(channel, fields) {
                    return Err(EnvError::Backend(why));
                }
                Ok(fields.clone())
            }
            Some(other) => Err(EnvError::Backend(format!(
                "the process's `{channel}` observation is {other}, not an object of fields"
            ))),
            None => Err(EnvError::Backend(format!(
                "the process gave no `{channel}` observation"
            ))),
        }
    }

    fn successors(&self, _w: &World) -> Vec<(Action, World)> {
        vec![]
    }

    fn model(&self, w: &World, _a: &Action) -> Result<World, EnvError> {
        Ok(w.clone())
    }

    fn affordance(&self, a: &Action) -> f64 {
        match &self.valid {
            Some(v) if a.args.values().any(|x| v.contains(x)) => 1.0,
            Some(_) => 0.0,
            None => 1.0,
        }
    }

    fn valid_actions(&self) -> Option<Vec<String>> {
        self.valid.clone()
    }

    fn expert(&self) -> Option<String> {
        self.expert.clone()
    }

    fn start_facts(&self) -> Map<String, Json> {
        self.start.clone()
    }

    fn failure(&self) -> Option<EnvError> {
        self.broken.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stderr_tail_is_bounded_and_cut_where_text_can_start() {
        let mut t = Tail::default();
        t.push(b"first line\n");
        t.push(b"\x1b[31mred\x1b[0m\n");
        assert_eq!(t.text(), "first line\n\u{FFFD}[31mred\u{FFFD}[0m");
        // Three-byte characters without end: kept whole, the last 8 KiB.
        let mut t = Tail::default();
        for _ in 0..10_000 {
            t.push("€€€€€€€".as_bytes());
        }
        assert_eq!(t.bytes.len(), STDERR_TAIL);
        let text = t.text();
        let body = text
            .strip_prefix("[...]\n")
            .unwrap_or_else(|| panic!("{text:.40}"));
        assert!(body.chars().all(|c| c == '€'), "{body:.40}");
        assert!(body.len() > STDERR_TAIL - 3);
        t.push(b"\nlast words\n");
        assert!(t.text().ends_with("\nlast words"));
        // A line cut in two is left out when a whole one starts soon after.
        let mut t = Tail::default();
        t.push(b"a partial line\n");
        t.push(&[b'y'; STDERR_TAIL - 12]);
        assert_eq!(t.text(), format!("[...]\n{}", "y".repeat(STDERR_TAIL - 12)));
    }
}
