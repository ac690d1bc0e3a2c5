//! The `monologue` command line. Parsing arguments and printing only; the
//! work is in the library.

use clap::{Parser, Subcommand, ValueEnum};
use monologue::compile::{Compiler, check_paths};
use monologue::error::{Error, Result};
use monologue::spec::types::SpecKind;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "monologue",
    version,
    about = "Compile, run, record, replay and diff closed-loop LLM-planner episodes (Inner Monologue style)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Load and compile spec files; report every error with its position.
    Check {
        /// Spec files or directories (default: specs/).
        paths: Vec<PathBuf>,
    },
    /// Print the exact prompt the planner sees at the first planning step.
    Render {
        /// The task file.
        task: PathBuf,
        /// Scene seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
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
        #[arg(long)]
        strict: bool,
    },
    /// Render transcripts back to text on stdout.
    Export {
        /// The format (a format file, or a name under specs/formats/).
        #[arg(long)]
        format: String,
        /// A directory of transcripts, or one transcript.
        dir: PathBuf,
    },
    /// Print the JSON Schema of spec files (for editor completion and checking).
    Schema {
        /// Only this kind of spec.
        #[arg(value_enum)]
        kind: Option<KindArg>,
    },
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
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("{}", e.to_string().trim_end());
            ExitCode::from(e.exit_code() as u8)
        }
    }
}

fn format_path(arg: &str) -> PathBuf {
    let p = Path::new(arg);
    if p.exists() || arg.ends_with(".yaml") || arg.ends_with(".yml") || arg.contains('/') {
        p.to_path_buf()
    } else {
        Path::new("specs/formats").join(format!("{arg}.yaml"))
    }
}

fn run(cmd: Command) -> Result<ExitCode> {
    match cmd {
        Command::Check { paths } => {
            let paths = if paths.is_empty() {
                vec![PathBuf::from("specs")]
            } else {
                paths
            };
            let (ok, diags) = check_paths(&paths)?;
            if diags.is_empty() {
                println!("{ok} specs ok");
                return Ok(ExitCode::SUCCESS);
            }
            for d in &diags {
                eprintln!("{d}\n");
            }
            eprintln!(
                "{ok} specs ok, {} error{}",
                diags.len(),
                if diags.len() == 1 { "" } else { "s" }
            );
            Ok(ExitCode::from(2))
        }
        Command::Render { task, seed } => {
            let mut c = Compiler::new();
            let t = c.compile_task(&task)?;
            print!("{}", monologue::run::first_prompt(&t, seed)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Graph { task, format } => {
            let mut c = Compiler::new();
            let t = c.compile_task(&task)?;
            match format {
                GraphFormat::Dot => print!("{}", t.graph.to_dot(&t.name)),
                GraphFormat::Mermaid => print!("{}", t.graph.to_mermaid()),
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Import {
            format,
            input,
            out,
            strict,
        } => {
            let mut c = Compiler::new();
            let f = c.compile_format(&format_path(&format), None)?;
            let report = monologue::transcript::import(&f.format, &input, &out)?;
            for line in &report.unparsed {
                eprintln!(
                    "{}:{line}: warning: no pattern of format `{}` matches this line; kept as an `unparsed` event",
                    input.display(),
                    f.format.name
                );
            }
            println!(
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
        Command::Export { format, dir } => {
            let mut c = Compiler::new();
            let f = c.compile_format(&format_path(&format), None)?;
            print!("{}", monologue::transcript::export(&f.format, &dir)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Schema { kind } => {
            let schema = monologue::spec::schema(kind.map(SpecKind::from));
            println!(
                "{}",
                serde_json::to_string_pretty(&schema).map_err(|e| Error::run(e.to_string()))?
            );
            Ok(ExitCode::SUCCESS)
        }
    }
}
