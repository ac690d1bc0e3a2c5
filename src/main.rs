//! The `monologue` command line. Parsing arguments and printing only; the
//! work is in the library.

use clap::{Parser, Subcommand, ValueEnum};
use monologue::{
    Against, Compiler, Difference, EndReason, EnvMode, Error, EvalOptions, Human, OutcomeClass,
    PlannerConfig, PlannerOptions, Recorder, ReportOptions, Result, ScriptedHuman, SnapMode,
    SnapOptions, SpecKind, TerminalHuman, Transcript, VariantSpec, check_paths, eval_suite,
    first_line, first_prompt, interrupted, picture_at, run_episode, write_report,
};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// `print!` that fails on a write error (a full disk: exit 2) but not on a
/// closed pipe (`monologue ... | head` is not an error).
macro_rules! out {
    ($($t:tt)*) => {
        emit(format_args!($($t)*))?
    };
}

/// `println!`, as [`out!`].
macro_rules! outln {
    ($($t:tt)*) => {
        emit(format_args!("{}\n", format_args!($($t)*)))?
    };
}

/// Writes to stdout and flushes, so a failure is seen here, not lost at exit.
fn emit(args: std::fmt::Arguments) -> Result<()> {
    use std::io::Write as _;
    let mut stdout = std::io::stdout().lock();
    match stdout.write_fmt(args).and_then(|_| stdout.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::io("stdout", e)),
        _ => Ok(()),
    }
}

#[derive(Parser)]
#[command(
    name = "monologue",
    version,
    about = "Compile, run, record, replay and diff closed-loop LLM-planner episodes (Inner Monologue style)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Print only results, warnings and errors: no progress bar, no notes.
    #[arg(long, short, global = true)]
    quiet: bool,
    /// Colour diffs and diagnostics: auto (on a terminal, unless NO_COLOR
    /// is set), always or never.
    #[arg(long, value_enum, default_value_t = style::When::Auto, global = true)]
    color: style::When,
}

/// How the CLI prints: quiet or not, coloured or not (set once, at start).
mod style {
    use std::io::IsTerminal;
    use std::sync::OnceLock;

    #[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
    pub enum When {
        Auto,
        Always,
        Never,
    }

    struct Style {
        quiet: bool,
        color: When,
    }

    static STYLE: OnceLock<Style> = OnceLock::new();

    pub fn set(quiet: bool, color: When) {
        let _ = STYLE.set(Style { quiet, color });
    }

    pub fn quiet() -> bool {
        STYLE.get().is_some_and(|s| s.quiet)
    }

    /// Colour for a stream: `always`, or `auto` on a terminal without
    /// NO_COLOR set (to anything non-empty).
    fn color(terminal: bool) -> bool {
        match STYLE.get().map_or(When::Auto, |s| s.color) {
            When::Always => true,
            When::Never => false,
            When::Auto => terminal && std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty()),
        }
    }

    const RED: &str = "\x1b[31m";
    const GREEN: &str = "\x1b[32m";
    const YELLOW: &str = "\x1b[33m";
    const CYAN: &str = "\x1b[36m";
    const BOLD_RED: &str = "\x1b[1;31m";
    const RESET: &str = "\x1b[0m";

    fn paint_lines(text: &str, pick: impl Fn(&str) -> Option<&'static str>) -> String {
        let mut out = String::with_capacity(text.len());
        for line in text.split_inclusive('\n') {
            let (body, end) = match line.strip_suffix('\n') {
                Some(b) => (b, "\n"),
                None => (line, ""),
            };
            match pick(body) {
                Some(c) => out.push_str(&format!("{c}{body}{RESET}{end}")),
                None => out.push_str(line),
            }
        }
        out
    }

    /// A result for stdout, its diff lines coloured (added green, removed
    /// red, hunk heads cyan) when stdout takes colour.
    pub fn result(text: &str) -> String {
        if !color(std::io::stdout().is_terminal()) {
            return text.to_string();
        }
        paint_lines(text, diff_color)
    }

    fn diff_color(line: &str) -> Option<&'static str> {
        if line.starts_with("@@") {
            Some(CYAN)
        } else if line.starts_with('+') && !line.starts_with("+++") {
            Some(GREEN)
        } else if line.starts_with('-') && !line.starts_with("---") {
            Some(RED)
        } else {
            None
        }
    }

    /// A message for stderr: `error:` lines red, `warning:` yellow, diff
    /// lines as in [`result`], when stderr takes colour.
    pub fn message(text: &str) -> String {
        if !color(std::io::stderr().is_terminal()) {
            return text.to_string();
        }
        paint_lines(text, |l| {
            if l.starts_with("error") || l.contains(": error: ") {
                Some(BOLD_RED)
            } else if l.contains("warning: ") {
                Some(YELLOW)
            } else {
                diff_color(l)
            }
        })
    }
}

/// One key from stdin, without Enter on a terminal (newlines and spaces
/// are skipped); `None` at the end of input.
fn read_key() -> std::io::Result<Option<u8>> {
    use std::io::Read;
    #[cfg(unix)]
    let saved = raw_terminal();
    let mut stdin = std::io::stdin().lock();
    let mut b = [0u8; 1];
    let key = loop {
        match stdin.read(&mut b) {
            Ok(0) => break Ok(None),
            Ok(_) if b[0].is_ascii_whitespace() => continue,
            Ok(_) => break Ok(Some(b[0])),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => break Err(e),
        }
    };
    #[cfg(unix)]
    if let Some(old) = saved {
        // SAFETY: restores the settings read from this same descriptor.
        unsafe {
            libc::tcsetattr(0, libc::TCSANOW, &old);
        }
    }
    key
}

/// Puts a terminal stdin in non-canonical mode without echo (keys arrive
/// one at a time); the settings to restore, or `None` if not a terminal.
#[cfg(unix)]
fn raw_terminal() -> Option<libc::termios> {
    // SAFETY: termios is plain data; tcgetattr fills it or fails, and the
    // descriptor is this process's stdin.
    unsafe {
        if libc::isatty(0) != 1 {
            return None;
        }
        let mut old: libc::termios = std::mem::zeroed();
        if libc::tcgetattr(0, &mut old) != 0 {
            return None;
        }
        let mut raw = old;
        raw.c_lflag &= !(libc::ICANON | libc::ECHO);
        raw.c_cc[libc::VMIN] = 1;
        raw.c_cc[libc::VTIME] = 0;
        if libc::tcsetattr(0, libc::TCSANOW, &raw) != 0 {
            return None;
        }
        Some(old)
    }
}

/// `eprintln!` of a note (what was done, where it went), silent with `--quiet`.
macro_rules! note {
    ($($t:tt)*) => {
        if !style::quiet() {
            eprintln!("{}", style::message(&format!($($t)*)));
        }
    };
}

/// `eprintln!` of a warning or error, coloured as [`style::message`].
macro_rules! warn {
    ($($t:tt)*) => {
        eprintln!("{}", style::message(&format!($($t)*)))
    };
}

#[derive(Subcommand)]
enum Command {
    /// Load and compile spec files; report every error with its position.
    Check {
        /// Spec files or directories (default: specs/).
        paths: Vec<PathBuf>,
        /// Print the report as JSON (every file, its errors, the warnings).
        #[arg(long)]
        json: bool,
        /// Also write JUnit XML to FILE: a test case per spec file.
        #[arg(long, value_name = "FILE")]
        junit: Option<PathBuf>,
    },
    /// Print the exact prompt the planner sees at the first planning step.
    Render {
        /// The task file.
        task: PathBuf,
        /// Scene seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// The suite whose variant to render the task under (with --variant).
        #[arg(long, requires = "variant", value_name = "FILE")]
        suite: Option<PathBuf>,
        /// The task as it runs under this variant of --suite: its feedback
        /// channels, and the few-shot prefix without the channels it turns off.
        #[arg(long, requires = "suite", value_name = "NAME")]
        variant: Option<String>,
    },
    /// The language of the planner's first line, as constrained decoding takes it.
    Grammar {
        /// The task file.
        task: PathBuf,
        /// Scene seed (the vocabulary is the world's at the first Plan node).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Which form.
        #[arg(long = "as", value_enum, default_value_t = GrammarAs::Gbnf)]
        form: GrammarAs,
    },
    /// Run one episode, print its text as it grows and record it as JSONL.
    Run {
        /// The task file.
        task: PathBuf,
        /// The planner file (default: the oracle).
        #[arg(long)]
        planner: Option<PathBuf>,
        /// Scene and noise seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Transcript file (default: runs/TASK/seed-N.jsonl).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        llm: LlmArgs,
        /// Who answers the planner's questions.
        #[arg(long, value_enum, default_value_t = HumanArg::Scripted)]
        human: HumanArg,
        /// Turn the env's adversarial disturbances off.
        #[arg(long)]
        no_disturbances: bool,
    },
    /// Run every task x variant x seed of a suite and summarize.
    Eval {
        /// The suite file.
        suite: PathBuf,
        /// Output directory (transcripts and summary.md/json/csv).
        #[arg(long)]
        out: PathBuf,
        /// Seeds per task and variant (default: the suite's).
        #[arg(long)]
        episodes: Option<u32>,
        /// Worker threads, 1 to 1024 (default: the number of cores).
        #[arg(long, value_parser = jobs_arg)]
        jobs: Option<usize>,
        /// The planner file (default: the suite's, else the oracle).
        #[arg(long)]
        planner: Option<PathBuf>,
        /// Also write the HTML report, to OUT/report.
        #[arg(long)]
        report: bool,
        #[command(flatten)]
        resume: ResumeArgs,
        #[command(flatten)]
        llm: LlmArgs,
        /// Also write JUnit XML to FILE: a test case per episode of the run
        /// (failures as failures, errors as errors).
        #[arg(long, value_name = "FILE")]
        junit: Option<PathBuf>,
        /// Run only shard I of N (from 0) of the episodes, for a job array:
        /// I/N, `auto` (a Slurm array: $SLURM_ARRAY_TASK_ID of
        /// $SLURM_ARRAY_TASK_COUNT) or `auto/N` (a Kubernetes Indexed Job:
        /// $JOB_COMPLETION_INDEX of N completions). `monologue merge` joins
        /// the shards into one run (docs/cluster.md).
        #[arg(long, value_name = "I/N")]
        shard: Option<String>,
    },
    /// Join the shards of one run (`eval --shard`) into one run directory,
    /// as a single eval of the suite would have written it.
    Merge {
        /// The shard directories (each an `eval --shard I/N --out`).
        shards: Vec<PathBuf>,
        /// The merged run directory.
        #[arg(long)]
        out: PathBuf,
        /// Merge episodes that ended in an error, counted as errors (else
        /// the merge is refused and names them).
        #[arg(long)]
        allow_errors: bool,
    },
    /// A run as a static HTML site: summary, episodes, episode pages, and a comparison with another run.
    Report {
        /// The run directory (`eval --out`).
        run: PathBuf,
        /// Another run directory to compare with.
        #[arg(long)]
        against: Option<PathBuf>,
        /// Where the site goes (open OUT/index.html).
        #[arg(long)]
        out: PathBuf,
        /// Worker threads, 1 to 1024 (default: the number of cores).
        #[arg(long, value_parser = jobs_arg)]
        jobs: Option<usize>,
        /// Which episodes get a picture of the table after each step
        /// (drawing them is most of a tabletop report's time and size).
        #[arg(long, value_enum, default_value_t = PicturesArg::Failures)]
        pictures: PicturesArg,
    },
    /// Draw the table of a tabletop task from above, at the start or at a step of a transcript.
    Scene {
        /// The task file.
        task: PathBuf,
        /// Scene seed (a transcript's own seed wins).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Show the table after this step of the transcript.
        #[arg(long, requires = "transcript")]
        step: Option<u32>,
        /// A recorded episode of the task.
        #[arg(long)]
        transcript: Option<PathBuf>,
        /// The PNG file to write.
        #[arg(long)]
        png: PathBuf,
    },
    /// Re-run recorded episodes against the current specs and report the first divergence.
    Replay {
        /// A transcript, or a directory of them (an eval run).
        episode: PathBuf,
        /// Feedback from the recording, or from the environment re-run with the recorded seed.
        #[arg(long, value_enum, default_value_t = EnvArg::Recorded)]
        env: EnvArg,
        /// Replay against this task file instead of the recorded one.
        #[arg(long, conflicts_with = "specs")]
        task: Option<PathBuf>,
        /// Replay against the spec files under DIR as they are now (each recorded path's part below its folder named like DIR), not the files the episodes were recorded with.
        #[arg(long, value_name = "DIR")]
        specs: Option<PathBuf>,
        /// Replay the first K steps, then continue live with --planner.
        #[arg(long, requires_all = ["planner", "out"])]
        fork_at: Option<u32>,
        /// The planner to continue a fork with.
        #[arg(long)]
        planner: Option<PathBuf>,
        /// Where the forked episode goes.
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        llm: LlmArgs,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Compare two episodes step by step, or two eval runs task by task.
    Diff {
        /// A transcript or a run directory.
        a: PathBuf,
        /// A transcript or a run directory.
        b: PathBuf,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Plan once from a task's start on the env's model and print the plan
    /// (the format's action lines) and what the search took; exits 1 when
    /// the search gives up.
    Plan {
        /// The task file.
        task: PathBuf,
        /// Scene seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// A planner file whose `search:` to use (default: the built-in search).
        #[arg(long)]
        planner: Option<PathBuf>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Write a declared env and a task's start and goal as PDDL
    /// (domain.pddl, problem.pddl, and actions.json mapping each PDDL
    /// action to its skill and arguments) into a directory.
    Pddl {
        /// The task file.
        task: PathBuf,
        /// Scene seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// The directory to write into (made if missing).
        #[arg(long)]
        out: PathBuf,
    },
    /// Read a STRIPS domain and problem (typing, negative preconditions,
    /// equality) and write them as a declared env, a task and a format
    /// whose action lines are PDDL plan lines (env.yaml, task.yaml,
    /// format.yaml) into a directory.
    FromPddl {
        /// The domain file.
        domain: PathBuf,
        /// The problem file.
        problem: PathBuf,
        /// The directory to write into (made if missing).
        #[arg(long)]
        out: PathBuf,
    },
    /// Print a task's compiled episode graph.
    Graph {
        /// The task file.
        task: PathBuf,
        /// Output format.
        #[arg(long, value_enum, default_value_t = GraphFormat::Dot)]
        format: GraphFormat,
    },
    /// Parse a plain-text transcript into one JSONL transcript per episode.
    Import {
        /// The format (a format file, or a name under specs/formats/).
        #[arg(long)]
        format: String,
        /// The text file.
        input: PathBuf,
        /// Directory for the transcripts.
        #[arg(long)]
        out: PathBuf,
        /// Fail if any line matches no pattern (default: keep it as an `unparsed` event).
        #[arg(long, conflicts_with = "lenient")]
        strict: bool,
        /// Import even when most lines match no pattern (default: that is an error).
        #[arg(long)]
        lenient: bool,
    },
    /// Render transcripts back to text on stdout.
    Export {
        /// The format (a format file, or a name under specs/formats/).
        #[arg(long)]
        format: String,
        /// A directory of transcripts, or one transcript.
        dir: PathBuf,
    },
    /// Snapshot tests of a spec folder: first prompts, graphs and oracle episodes of every task.
    Snap {
        /// Spec files or directories (default: the project's specs/).
        paths: Vec<PathBuf>,
        /// Seeds of the prompt and episode snapshots, as A..B (B included).
        #[arg(long, default_value = "0..2", value_parser = seed_range)]
        seeds: std::ops::Range<u64>,
        /// The snapshot folder (default: snapshots/ beside the specs).
        #[arg(long)]
        dir: Option<PathBuf>,
        /// Compare only, write nothing; exit 1 on any difference (the default when CI is set, but not to `0`, `false` or empty).
        #[arg(long, conflicts_with_all = ["accept", "review"])]
        check: bool,
        /// Accept every new and changed snapshot.
        #[arg(long, conflicts_with = "review")]
        accept: bool,
        /// Go through the new and changed snapshots one by one.
        #[arg(long)]
        review: bool,
        /// Remove snapshots of tasks that no longer exist.
        #[arg(long)]
        prune: bool,
        /// Print JSON.
        #[arg(long)]
        json: bool,
        /// Also write JUnit XML to FILE: a test case per snapshot.
        #[arg(long, value_name = "FILE")]
        junit: Option<PathBuf>,
    },
    /// Print the JSON Schema of spec files (for editor completion and checking).
    Schema {
        /// Only this kind of spec.
        #[arg(value_enum)]
        kind: Option<KindArg>,
    },
    /// Print a shell completion script (e.g. `monologue completions bash > ~/.local/share/bash-completion/completions/monologue`).
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the man page, in roff (`monologue man > monologue.1; man ./monologue.1`).
    Man,
}

/// Which episodes of a report get pictures.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum PicturesArg {
    /// Every episode.
    All,
    /// Failures and errors only.
    Failures,
    /// None.
    None,
}

impl From<PicturesArg> for monologue::Pictures {
    fn from(p: PicturesArg) -> Self {
        match p {
            PicturesArg::All => monologue::Pictures::All,
            PicturesArg::Failures => monologue::Pictures::Failures,
            PicturesArg::None => monologue::Pictures::None,
        }
    }
}

/// Options of LLM planners.
#[derive(clap::Args, Clone, Debug)]
struct LlmArgs {
    /// Base URL of an OpenAI-compatible server (overrides OPENAI_BASE_URL
    /// and the planner file); repeated or separated by commas, replicas of
    /// one model, each request to the least busy.
    #[arg(long, value_name = "URL")]
    base_url: Vec<String>,
    /// Model name (overrides the planner file).
    #[arg(long)]
    model: Option<String>,
    /// Do not read or write the response cache.
    #[arg(long)]
    no_cache: bool,
}

impl LlmArgs {
    fn options(&self) -> PlannerOptions {
        PlannerOptions {
            base_url: (!self.base_url.is_empty()).then(|| self.base_url.join(",")),
            model: self.model.clone(),
            no_cache: self.no_cache,
            cache_path: None,
        }
    }
}

/// Forms of `monologue grammar`.
#[derive(Clone, Copy, ValueEnum)]
enum GrammarAs {
    /// A GBNF grammar (llama.cpp `grammar`).
    Gbnf,
    /// An anchored regular expression (guided regex).
    Regex,
    /// Every line, one per line (guided choice), when finite.
    Choices,
    /// A JSON Schema of the line as an object (structured outputs).
    JsonSchema,
}

#[derive(Clone, Copy, ValueEnum)]
enum HumanArg {
    /// Answers and remarks from the task file.
    Scripted,
    /// The person at this terminal.
    Terminal,
}

#[derive(Clone, Copy, ValueEnum)]
enum EnvArg {
    /// Feedback as recorded: checks prompts and parsers.
    Recorded,
    /// The environment re-run from the recorded seed: also feedback and outcome.
    Live,
}

#[derive(Clone, Copy, ValueEnum)]
enum GraphFormat {
    Dot,
    Mermaid,
}

#[derive(Clone, Copy, ValueEnum)]
enum KindArg {
    Env,
    Format,
    Task,
    Planner,
    Suite,
}

impl From<KindArg> for SpecKind {
    fn from(k: KindArg) -> SpecKind {
        match k {
            KindArg::Env => SpecKind::Env,
            KindArg::Format => SpecKind::Format,
            KindArg::Task => SpecKind::Task,
            KindArg::Planner => SpecKind::Planner,
            KindArg::Suite => SpecKind::Suite,
        }
    }
}

fn main() -> ExitCode {
    ignore_file_size_signal();
    let cli = Cli::parse();
    style::set(cli.quiet, cli.color);
    let result = run(cli.command);
    // This thread's process envs (run, replay --env live): closed, with
    // whatever they started, before monologue exits.
    monologue::close_processes();
    match result {
        Ok(code) => code,
        Err(e) => {
            warn!("{}", e.to_string().trim_end());
            ExitCode::from(e.exit_code() as u8)
        }
    }
}

/// A file-size limit (`ulimit -f`) makes a write fail with "File too
/// large", reported like any write error, instead of killing the process
/// with SIGXFSZ and no message.
fn ignore_file_size_signal() {
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to SIG_IGN at startup, before
    // any thread exists, has no preconditions.
    unsafe {
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
}

fn planner_config(c: &mut Compiler, path: Option<&Path>, llm: &LlmArgs) -> Result<PlannerConfig> {
    match path {
        Some(p) => {
            let spec = c.load_planner(p, None)?;
            Ok(PlannerConfig::new(
                spec,
                Some(p.to_path_buf()),
                llm.options(),
            ))
        }
        None => Ok(PlannerConfig {
            options: llm.options(),
            ..PlannerConfig::oracle()
        }),
    }
}

/// Prints a report as pretty JSON (`--json`) or as its text.
fn print_report(json: bool, report: &impl serde::Serialize, text: String) -> Result<()> {
    if json {
        let body = serde_json::to_string_pretty(report).map_err(|e| Error::run(e.to_string()))?;
        outln!("{body}");
    } else {
        out!("{}", style::result(&text));
    }
    Ok(())
}

/// Exit 0 when a check held (identical, same, succeeded), else 1.
fn verdict(held: bool) -> ExitCode {
    if held {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// Running in CI: `CI` is set to anything but empty, `0` or `false`
/// (insta's rule).
fn in_ci() -> bool {
    std::env::var("CI")
        .is_ok_and(|v| !matches!(v.trim().to_ascii_lowercase().as_str(), "" | "0" | "false"))
}

fn on_ctrl_c() {
    let _ = ctrlc::set_handler(monologue::interrupt);
}

/// A format given as a file, or by name: `specs/formats/NAME.yaml` of the
/// project (found from the working directory upward).
fn format_path(arg: &str) -> Result<PathBuf> {
    let p = Path::new(arg);
    if p.is_file() || arg.ends_with(".yaml") || arg.ends_with(".yml") || arg.contains('/') {
        return Ok(p.to_path_buf());
    }
    let Some(specs) = monologue::project_specs() else {
        return Err(Error::input(format!(
            "no format file `{arg}`, and no specs/ directory here or above to find it by name"
        )));
    };
    Ok(specs.join("formats").join(format!("{arg}.yaml")))
}

fn run(cmd: Command) -> Result<ExitCode> {
    match cmd {
        Command::Check { paths, json, junit } => check(paths, json, junit.as_deref()),
        Command::Completions { shell } => {
            use clap::CommandFactory;
            let mut buf = vec![];
            clap_complete::generate(shell, &mut Cli::command(), "monologue", &mut buf);
            out!("{}", String::from_utf8_lossy(&buf));
            Ok(ExitCode::SUCCESS)
        }
        Command::Man => {
            use clap::CommandFactory;
            let mut buf = vec![];
            clap_mangen::Man::new(Cli::command())
                .render(&mut buf)
                .map_err(|e| Error::io("the man page", e))?;
            out!("{}", String::from_utf8_lossy(&buf));
            Ok(ExitCode::SUCCESS)
        }
        Command::Render {
            task,
            seed,
            suite,
            variant,
        } => render(&task, seed, suite.as_deref().zip(variant.as_deref())),
        Command::Grammar { task, seed, form } => grammar(&task, seed, form),
        Command::Run {
            task,
            planner,
            seed,
            out,
            llm,
            human,
            no_disturbances,
        } => run_one(
            &task,
            planner.as_deref(),
            seed,
            out,
            &llm,
            human,
            no_disturbances,
        ),
        Command::Eval {
            suite,
            out,
            episodes,
            jobs,
            planner,
            report,
            resume,
            llm,
            junit,
            shard,
        } => {
            let shard = shard
                .map(|s| monologue::parse_shard(&s, &|k| std::env::var(k).ok()))
                .transpose()?;
            eval(
                &suite,
                out,
                episodes,
                jobs,
                planner,
                report,
                resume,
                &llm,
                junit.as_deref(),
                shard,
            )
        }
        Command::Merge {
            shards,
            out,
            allow_errors,
        } => merge(&shards, out, allow_errors),
        Command::Report {
            run,
            against,
            out,
            jobs,
            pictures,
        } => report(run, against, out, jobs, pictures.into()),
        Command::Scene {
            task,
            seed,
            step,
            transcript,
            png,
        } => scene(&task, seed, step, transcript.as_deref(), &png),
        Command::Replay {
            episode,
            env,
            task,
            specs,
            fork_at,
            planner,
            out,
            llm,
            json,
        } => {
            let against = match (task, specs) {
                (Some(t), _) => Against::Task(t),
                (None, Some(d)) => Against::Specs(d),
                (None, None) => Against::Recorded,
            };
            match (fork_at, out) {
                (Some(k), Some(out)) => fork(&episode, &against, k, planner.as_deref(), &out, &llm),
                _ => replay(&episode, env, &against, json),
            }
        }
        Command::Diff { a, b, json } => diff(&a, &b, json),
        Command::Plan {
            task,
            seed,
            planner,
            json,
        } => plan(&task, seed, planner.as_deref(), json),
        Command::Pddl { task, seed, out } => pddl(&task, seed, &out),
        Command::FromPddl {
            domain,
            problem,
            out,
        } => from_pddl(&domain, &problem, &out),
        Command::Graph { task, format } => graph(&task, format),
        Command::Import {
            format,
            input,
            out,
            strict,
            lenient,
        } => import(&format, &input, &out, strict, lenient),
        Command::Export { format, dir } => export(&format, &dir),
        Command::Snap {
            paths,
            seeds,
            dir,
            check,
            accept,
            review,
            prune,
            json,
            junit,
        } => {
            let mode = if check || (!accept && !review && in_ci()) {
                SnapMode::Check
            } else if accept {
                SnapMode::Accept
            } else if review {
                SnapMode::Review
            } else {
                SnapMode::Pending
            };
            snap(paths, seeds, dir, mode, prune, json, junit.as_deref())
        }
        Command::Schema { kind } => schema(kind),
    }
}

fn check(paths: Vec<PathBuf>, json: bool, junit: Option<&Path>) -> Result<ExitCode> {
    let paths = if paths.is_empty() {
        vec![monologue::project_specs().ok_or_else(|| {
            Error::input(
                "no specs/ directory here or above; name the spec files or directories to check",
            )
        })?]
    } else {
        paths
    };
    let report = check_paths(&paths)?;
    if let Some(file) = junit {
        monologue::write_output(file, monologue::junit_of_check(&report)?.as_bytes())?;
    }
    if json {
        print_report(true, &report, String::new())?;
        return Ok(if report.errors.is_empty() {
            ExitCode::SUCCESS
        } else {
            ExitCode::from(2)
        });
    }
    for d in report.warnings.iter().chain(&report.errors) {
        warn!("{d}\n");
    }
    let plural = |n: usize, what: &str| format!("{n} {what}{}", if n == 1 { "" } else { "s" });
    let mut summary = format!("{} specs ok", report.ok);
    if !report.errors.is_empty() {
        summary.push_str(&format!(", {}", plural(report.errors.len(), "error")));
    }
    if !report.warnings.is_empty() {
        summary.push_str(&format!(", {}", plural(report.warnings.len(), "warning")));
    }
    if report.errors.is_empty() {
        outln!("{summary}");
        Ok(ExitCode::SUCCESS)
    } else {
        warn!("{summary}");
        Ok(ExitCode::from(2))
    }
}

fn render(task: &Path, seed: u64, variant: Option<(&Path, &str)>) -> Result<ExitCode> {
    let mut c = Compiler::new();
    let variant = match variant {
        Some((suite, name)) => c.suite_variant(suite, name)?,
        None => VariantSpec::default(),
    };
    let t = c.compile_task_with(task, None, &variant)?;
    out!("{}", first_prompt(&t, seed)?);
    Ok(ExitCode::SUCCESS)
}

fn grammar(task: &Path, seed: u64, form: GrammarAs) -> Result<ExitCode> {
    let t = Compiler::new().compile_task(task)?;
    let line = first_line(&t, seed)?;
    let text = match form {
        GrammarAs::Gbnf => line.gbnf(),
        GrammarAs::Regex => format!("{}\n", line.regex()),
        GrammarAs::JsonSchema => json_text(&line.json_schema()),
        GrammarAs::Choices => match line.choices() {
            Some(lines) => json_text(&lines.into()),
            None => {
                return Err(Error::input(format!(
                    "{}: the first line has free text or more than {} alternatives; it has no finite list (use --as gbnf or regex)",
                    task.display(),
                    monologue::MAX_CHOICES
                )));
            }
        },
    };
    out!("{text}");
    Ok(ExitCode::SUCCESS)
}

fn plan(task: &Path, seed: u64, planner: Option<&Path>, json: bool) -> Result<ExitCode> {
    let mut c = Compiler::new();
    let t = c.compile_task(task)?;
    let search = match planner {
        Some(p) => c.load_planner(p, None)?.search,
        None => Default::default(),
    };
    let r = monologue::plan_task(&t, seed, &search)?;
    if json {
        out!(
            "{}",
            json_text(&serde_json::to_value(&r).unwrap_or_default())
        );
    } else {
        for (i, s) in r.plan.iter().enumerate() {
            outln!("{}. {}", i + 1, s.line);
        }
        let st = &r.stats;
        let how = match &r.gave_up {
            Some(why) => why.clone(),
            None => format!("{} actions", r.length),
        };
        outln!(
            "plan: {how}; {} search: {} ground actions, {} variables; {:.2} ms grounding, {:.2} ms search; {} states, {} expanded, {} evaluations",
            st.planner,
            st.ground_actions,
            st.variables,
            st.ground_ms,
            st.search_ms,
            st.states,
            st.expanded,
            st.evaluations
        );
    }
    Ok(if r.solved {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn pddl(task: &Path, seed: u64, out: &Path) -> Result<ExitCode> {
    let mut c = Compiler::new();
    let t = c.compile_task(task)?;
    let p = monologue::pddl_for_task(&t, seed)?;
    for f in monologue::write_pddl(&p, out)? {
        outln!("wrote {}", f.display());
    }
    outln!("{} PDDL actions", p.actions.len());
    Ok(ExitCode::SUCCESS)
}

fn from_pddl(domain: &Path, problem: &Path, out: &Path) -> Result<ExitCode> {
    let imported = monologue::import_pddl(domain, problem)?;
    let files = monologue::write_imported(&imported, out)?;
    // What was written must check: an error here is the import's, not the
    // user's, and the diagnostics point into the written files.
    Compiler::new().compile_task(&out.join("task.yaml"))?;
    for f in files {
        outln!("wrote {}", f.display());
    }
    for (from, to) in &imported.renamed {
        outln!("{from} is `{to}`");
    }
    Ok(ExitCode::SUCCESS)
}

fn json_text(v: &serde_json::Value) -> String {
    format!("{}\n", serde_json::to_string_pretty(v).unwrap_or_default())
}

fn run_one(
    task: &Path,
    planner: Option<&Path>,
    seed: u64,
    out: Option<PathBuf>,
    llm: &LlmArgs,
    human: HumanArg,
    no_disturbances: bool,
) -> Result<ExitCode> {
    let mut c = Compiler::new();
    let variant = VariantSpec {
        disturbances: no_disturbances.then_some(false),
        ..VariantSpec::default()
    };
    let t = c.compile_task_with(task, None, &variant)?;
    let config = planner_config(&mut c, planner, llm)?;
    let mut p = config.open()?;
    let out = out.unwrap_or_else(|| {
        PathBuf::from("runs")
            .join(&t.name)
            .join(format!("seed-{seed:04}.jsonl"))
    });
    let mut rec = Recorder::create(&out, true)?;
    let mut h: Box<dyn Human> = match human {
        HumanArg::Scripted => Box::new(ScriptedHuman::new(&t.human)),
        HumanArg::Terminal => Box::new(TerminalHuman),
    };
    on_ctrl_c();
    let o = run_episode(&t, seed, p.as_mut(), config.record(), h.as_mut(), &mut rec)?;
    if let Some(e) = rec.stdout_error() {
        return Err(Error::io(
            format!("stdout (the episode was recorded in {})", out.display()),
            std::io::Error::new(e.kind(), e.to_string()),
        ));
    }
    note!(
        "{}: {} after {} steps ({}{}); {} planner calls, {} cached -> {}",
        t.name,
        o.class().name(),
        o.steps,
        o.reason.name(),
        o.detail
            .as_ref()
            .map(|d| format!(": {d}"))
            .unwrap_or_default(),
        o.planner_calls,
        o.cache_hits,
        out.display()
    );
    Ok(match (o.class(), o.reason) {
        (_, EndReason::Interrupted) => ExitCode::from(130),
        (OutcomeClass::Success, _) => ExitCode::SUCCESS,
        (OutcomeClass::Failure, _) => ExitCode::from(1),
        (OutcomeClass::Error, _) => ExitCode::from(EXIT_ERRORS),
    })
}

#[allow(clippy::too_many_arguments)]
fn eval(
    suite: &Path,
    out: PathBuf,
    episodes: Option<u32>,
    jobs: Option<usize>,
    planner: Option<PathBuf>,
    with_report: bool,
    resume: ResumeArgs,
    llm: &LlmArgs,
    junit: Option<&Path>,
    shard: Option<monologue::Shard>,
) -> Result<ExitCode> {
    let mut c = Compiler::new();
    let s = c.compile_suite(suite)?;
    let planner_path = planner.or_else(|| s.planner.clone());
    let config = planner_config(&mut c, planner_path.as_deref(), llm)?;
    let jobs = jobs.unwrap_or_else(cores);
    let opts = EvalOptions {
        out: out.clone(),
        jobs,
        episodes,
        planner: config,
        progress: !style::quiet(),
        retry_errors: resume.retry_errors,
        force_resume: resume.force_resume,
        shard,
    };
    on_ctrl_c();
    let summary = eval_suite(&mut c, &s, &opts)?;
    out!("{}", summary.markdown());
    note!("summaries in {}/summary.md, .json, .csv", out.display());
    if summary.errors_kept > 0 && !resume.retry_errors {
        warn!(
            "kept {} episodes recorded with an error outcome; to run them again: monologue eval {} --out {} --retry-errors",
            summary.errors_kept,
            suite.display(),
            out.display()
        );
    }
    if with_report && !interrupted() {
        report(
            out.clone(),
            None,
            out.join("report"),
            Some(jobs),
            monologue::Pictures::Failures,
        )?;
    }
    if let Some(file) = junit {
        monologue::write_output(file, monologue::junit_of_run(&out)?.as_bytes())?;
        note!("JUnit XML in {}", file.display());
    }
    Ok(if interrupted() {
        ExitCode::from(130)
    } else if summary.errors > 0 && !resume.allow_errors {
        warn!(
            "{} episodes ended in an error (exit {EXIT_ERRORS}; --allow-errors exits 0)",
            summary.errors
        );
        ExitCode::from(EXIT_ERRORS)
    } else {
        ExitCode::SUCCESS
    })
}

fn merge(shards: &[PathBuf], out: PathBuf, allow_errors: bool) -> Result<ExitCode> {
    let opts = monologue::MergeOptions {
        out: out.clone(),
        allow_errors,
    };
    let summary = monologue::merge_shards(shards, &opts)?;
    out!("{}", summary.markdown());
    note!(
        "{} shards merged into {}; summaries in {}/summary.md, .json, .csv",
        shards.len(),
        out.display(),
        out.display()
    );
    if summary.errors > 0 {
        warn!(
            "{} episodes of the merged run ended in an error (merged as errors: --allow-errors)",
            summary.errors
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// The exit code of `run` and `eval` when an episode ended in an error.
const EXIT_ERRORS: u8 = 3;

/// How an eval treats episodes already recorded, and errors.
#[derive(clap::Args, Debug, Clone, Copy)]
struct ResumeArgs {
    /// Run again the episodes recorded with an error outcome (same seeds); keep every other transcript.
    #[arg(long)]
    retry_errors: bool,
    /// Exit 0 even when episodes ended in an error (else exit 3).
    #[arg(long)]
    allow_errors: bool,
    /// Resume although input files changed since the run began (recorded in its manifest).
    #[arg(long)]
    force_resume: bool,
}

/// `--jobs`: 1 to 1024 worker threads.
fn jobs_arg(s: &str) -> std::result::Result<usize, String> {
    let n: usize = s
        .parse()
        .map_err(|_| format!("`{s}` is not a number of threads"))?;
    if (1..=monologue::MAX_JOBS).contains(&n) {
        Ok(n)
    } else {
        Err(format!("use 1 to {} worker threads", monologue::MAX_JOBS))
    }
}

fn cores() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

fn report(
    run: PathBuf,
    against: Option<PathBuf>,
    out: PathBuf,
    jobs: Option<usize>,
    pictures: monologue::Pictures,
) -> Result<ExitCode> {
    let started = std::time::Instant::now();
    let stats = write_report(&ReportOptions {
        run,
        against,
        out: out.clone(),
        jobs: jobs.unwrap_or_else(cores),
        pictures,
    })?;
    note!(
        "report: {} episodes, {} pictures, {} problem files{} in {:.1} s -> {}",
        stats.episodes,
        stats.pictures,
        stats.problems,
        if stats.flipped > 0 {
            format!(", {} flipped", stats.flipped)
        } else {
            String::new()
        },
        started.elapsed().as_secs_f64(),
        out.join("index.html").display()
    );
    Ok(ExitCode::SUCCESS)
}

fn scene(
    task: &Path,
    seed: u64,
    step: Option<u32>,
    transcript: Option<&Path>,
    png: &Path,
) -> Result<ExitCode> {
    let t = Compiler::new().compile_task(task)?;
    let recorded = transcript.map(Transcript::read).transpose()?;
    let seed = recorded
        .as_ref()
        .and_then(|r| r.header.seed)
        .unwrap_or(seed);
    let bytes = picture_at(&t, seed, recorded.as_ref(), step)?;
    monologue::write_output(png, &bytes)?;
    outln!("{}", png.display());
    Ok(ExitCode::SUCCESS)
}

fn replay(episode: &Path, env: EnvArg, against: &Against, json: bool) -> Result<ExitCode> {
    let mode = match env {
        EnvArg::Recorded => EnvMode::Recorded,
        EnvArg::Live => EnvMode::Live,
    };
    note!("replaying {} {}", episode.display(), against.describe());
    if episode.is_dir() {
        let r = monologue::replay_dir(episode, mode, against)?;
        print_report(json, &r, r.text())?;
        return Ok(verdict(r.all_identical()));
    }
    let recorded = Transcript::read(episode)?;
    let t = monologue::task_of(&recorded, episode, against)?;
    let shown = episode.display().to_string();
    let r = monologue::replay(&t, &recorded, mode, &shown, against.same_specs())?;
    print_report(json, &r, r.text())?;
    Ok(verdict(r.identical))
}

fn fork(
    episode: &Path,
    against: &Against,
    k: u32,
    planner: Option<&Path>,
    out: &Path,
    llm: &LlmArgs,
) -> Result<ExitCode> {
    let recorded = Transcript::read(episode)?;
    let mut c = Compiler::new();
    let t = monologue::task_of(&recorded, episode, against)?;
    let config = planner_config(&mut c, planner, llm)?;
    let mut p = config.open()?;
    let mut rec = Recorder::create(out, true)?;
    on_ctrl_c();
    let o = monologue::fork(&t, &recorded, k, p.as_mut(), config.record(), &mut rec)?;
    note!(
        "forked at step {k}: {} after {} steps ({}) -> {}",
        o.class().name(),
        o.steps,
        o.reason.name(),
        out.display()
    );
    Ok(verdict(o.success))
}

fn diff(a: &Path, b: &Path, json: bool) -> Result<ExitCode> {
    for p in [a, b] {
        if std::fs::symlink_metadata(p).is_err() {
            return Err(Error::input(format!(
                "{}: no such file or directory (diff compares two transcripts or two run directories)",
                p.display()
            )));
        }
    }
    if a.is_dir() != b.is_dir() {
        let kind = |p: &Path| if p.is_dir() { "directory" } else { "file" };
        return Err(Error::input(format!(
            "diff compares two transcripts or two run directories, not a {} and a {}",
            kind(a),
            kind(b),
        )));
    }
    let same = if a.is_dir() {
        let d = monologue::diff_runs(a, b)?;
        print_report(json, &d, d.text())?;
        d.same
    } else {
        let (ta, tb) = (Transcript::read(a)?, Transcript::read(b)?);
        let d = monologue::diff(&ta, &tb);
        print_report(json, &d, d.text())?;
        d.same
    };
    Ok(verdict(same))
}

fn graph(task: &Path, format: GraphFormat) -> Result<ExitCode> {
    let t = Compiler::new().compile_task(task)?;
    match format {
        GraphFormat::Dot => out!("{}", t.graph.to_dot(&t.name)),
        GraphFormat::Mermaid => out!("{}", t.graph.to_mermaid()),
    }
    Ok(ExitCode::SUCCESS)
}

fn import(format: &str, input: &Path, out: &Path, strict: bool, lenient: bool) -> Result<ExitCode> {
    let f = Compiler::new().compile_format(&format_path(format)?, None)?;
    let report = monologue::import(&f.format, input, out, lenient)?;
    const SHOWN: usize = 20;
    for line in report.unparsed.iter().take(SHOWN) {
        warn!(
            "{}:{line}: warning: no pattern of format `{}` matches this line; kept as an `unparsed` event",
            input.display(),
            f.format.name
        );
    }
    if report.unparsed.len() > SHOWN {
        warn!(
            "{}: warning: {} more lines match no pattern",
            input.display(),
            report.unparsed.len() - SHOWN
        );
    }
    outln!(
        "{} episode{} -> {}",
        report.files.len(),
        if report.files.len() == 1 { "" } else { "s" },
        out.display()
    );
    if strict && !report.unparsed.is_empty() {
        return Err(Error::input(format!(
            "{} line(s) matched no pattern (--strict)",
            report.unparsed.len()
        )));
    }
    Ok(ExitCode::SUCCESS)
}

fn export(format: &str, dir: &Path) -> Result<ExitCode> {
    let f = Compiler::new().compile_format(&format_path(format)?, None)?;
    let exported = monologue::export(&f.format, dir)?;
    out!("{}", exported.text);
    for k in &exported.skipped {
        warn!("skipped {}: {}", k.path, k.reason);
    }
    Ok(verdict(exported.skipped.is_empty()))
}

/// `A..B`, both included, as the range `A..B+1`.
fn seed_range(s: &str) -> std::result::Result<std::ops::Range<u64>, String> {
    let (a, b) = s.split_once("..").ok_or("write seeds as A..B, e.g. 0..2")?;
    let (a, b): (u64, u64) = (
        a.trim()
            .parse()
            .map_err(|_| format!("`{a}` is not a seed"))?,
        b.trim()
            .parse()
            .map_err(|_| format!("`{b}` is not a seed"))?,
    );
    if b < a || b - a >= 1000 {
        return Err("seeds A..B with A <= B and at most 1000 seeds".into());
    }
    Ok(a..b + 1)
}

fn snap(
    paths: Vec<PathBuf>,
    seeds: std::ops::Range<u64>,
    dir: Option<PathBuf>,
    mode: SnapMode,
    prune: bool,
    json: bool,
    junit: Option<&Path>,
) -> Result<ExitCode> {
    let paths = if paths.is_empty() {
        vec![monologue::project_specs().ok_or_else(|| {
            Error::input("no specs/ directory here or above; name the spec folders to snapshot")
        })?]
    } else {
        paths
    };
    let opts = SnapOptions {
        seeds,
        dir,
        mode,
        prune,
    };
    // After "accept all", "reject all" or "quit", the rest get that answer.
    let mut rest: Option<char> = None;
    let mut ask = |d: &Difference| -> Result<char> {
        use std::io::Write;
        if let Some(answer) = rest {
            return Ok(answer);
        }
        let mut err = std::io::stderr().lock();
        let _ = writeln!(
            err,
            "\n{} {}: {} ({})\n{}",
            if d.new { "new" } else { "changed" },
            d.task,
            d.artefact.name(),
            d.path,
            style::message(&d.diff)
        );
        loop {
            let _ = write!(
                err,
                "accept (a), reject (r), skip (s), accept all (A), reject all (R), quit (q)? "
            );
            let _ = err.flush();
            let key = read_key().map_err(|e| Error::io("stdin", e))?;
            let _ = writeln!(err, "{}", key.map(char::from).unwrap_or(' '));
            match key {
                None => return Ok('s'),
                Some(b'a') => return Ok('a'),
                Some(b'r') => return Ok('r'),
                Some(b's') => return Ok('s'),
                Some(b'A') => {
                    rest = Some('a');
                    return Ok('a');
                }
                Some(b'R') => {
                    rest = Some('r');
                    return Ok('r');
                }
                Some(b'q') => {
                    rest = Some('s');
                    return Ok('s');
                }
                _ => {}
            }
        }
    };
    let report = monologue::snap(&paths, &opts, &mut ask)?;
    if let Some(file) = junit {
        monologue::write_output(file, monologue::junit_of_snap(&report)?.as_bytes())?;
    }
    let text = if mode == SnapMode::Review {
        report
            .text()
            .lines()
            .filter(|l| !l.starts_with(['-', '+', ' ', '@']))
            .map(|l| format!("{l}\n"))
            .collect()
    } else {
        report.text()
    };
    print_report(json, &report, text)?;
    Ok(if !report.problems.is_empty() {
        ExitCode::from(2)
    } else if report.clean() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn schema(kind: Option<KindArg>) -> Result<ExitCode> {
    let schema = monologue::schema(kind.map(SpecKind::from));
    print_report(true, &schema, String::new())?;
    Ok(ExitCode::SUCCESS)
}
