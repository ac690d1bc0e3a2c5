//! `monologue report`: a run directory as a static site to open from disk
//! (no server, no network): the summary with Wilson intervals as a table
//! and a chart, a task x variant grid, the episode list with filters, one
//! page per episode (the last prompt, events coloured by kind, requests per
//! step, the table after each step for tabletop tasks), and with
//! `--against` the change per task and variant and the flipped episodes
//! side by side. Templates are minijinja's, autoescaped.

mod chart;
mod load;
mod pages;

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// What to report.
#[derive(Clone, Debug)]
pub struct ReportOptions {
    /// The run directory (`monologue eval --out`).
    pub run: PathBuf,
    /// Another run to compare with.
    pub against: Option<PathBuf>,
    /// Where the site goes.
    pub out: PathBuf,
    /// Worker threads for episode pages and pictures.
    pub jobs: usize,
    /// Which episodes get a picture of the table after each step.
    pub pictures: Pictures,
}

/// Which episodes of a report get pictures (drawing them is most of a
/// tabletop report's time and size).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Pictures {
    /// Every episode.
    All,
    /// Episodes that did not succeed (failures and errors).
    #[default]
    Failures,
    /// None.
    None,
}

/// What a report came to.
#[derive(Clone, Debug, Default)]
pub struct ReportStats {
    /// Episode pages written.
    pub episodes: usize,
    /// Pictures drawn.
    pub pictures: usize,
    /// Transcripts listed as incomplete or unreadable.
    pub problems: usize,
    /// Episodes whose outcome flipped against the other run.
    pub flipped: usize,
}

/// Writes the report of a run.
pub fn write_report(opts: &ReportOptions) -> Result<ReportStats> {
    let run = load::run(&opts.run)?;
    let against = match &opts.against {
        Some(dir) => Some(load::run(dir)?),
        None => None,
    };
    if opts.out.starts_with(&opts.run) && opts.out != opts.run.join("report") {
        return Err(Error::input(format!(
            "{}: the report cannot go inside the run directory (except as its `report/` folder)",
            opts.out.display()
        )));
    }
    let env = pages::templates()?;
    let site = Site {
        out: opts.out.clone(),
        env,
        has_diff: against.is_some(),
        against_name: against.as_ref().map(|a| display_name(&a.dir)),
    };
    site.dir("assets")?;
    site.file("assets/style.css", pages::STYLE.as_bytes())?;
    site.file("assets/report.js", pages::SCRIPT.as_bytes())?;
    let tasks = pages::Tasks::compile(&run);
    site.page(
        "index.html",
        "index.html",
        pages::index(&run, &site.base("")),
    )?;
    site.page(
        "episodes.html",
        "episodes.html",
        pages::episodes(&run, &site.base("")),
    )?;
    let pictures = AtomicUsize::new(0);
    each(opts.jobs, run.episodes.len(), |i| {
        let ep = &run.episodes[i];
        let page = pages::episode_path(&ep.rel);
        let base = site.base(&page);
        let draw = match opts.pictures {
            Pictures::All => true,
            Pictures::Failures => ep
                .transcript
                .outcome
                .as_ref()
                .is_none_or(|o| o.class() != crate::record::OutcomeClass::Success),
            Pictures::None => false,
        };
        let (ctx, drawn) = pages::episode(&run, i, &tasks, &base, draw);
        for (name, png) in &drawn {
            site.file(&pages::sibling(&page, name), png)?;
        }
        pictures.fetch_add(drawn.len(), Ordering::Relaxed);
        site.page(&page, "episode.html", ctx)
    })?;
    let mut flipped = 0;
    if let Some(other) = &against {
        let diff = crate::replay::diff::diff_runs(&run.dir, &other.dir)?;
        flipped = diff.flipped.len();
        site.page(
            "diff.html",
            "diff.html",
            pages::run_diff(&run, other, &diff, &site.base("diff.html")),
        )?;
        each(opts.jobs, diff.flipped.len(), |i| {
            let f = &diff.flipped[i];
            let page = pages::diff_path(&f.episode);
            let ctx = pages::episode_diff(&run, other, f, &tasks, &site.base(&page))?;
            site.page(&page, "diff_episode.html", ctx)
        })?;
    }
    Ok(ReportStats {
        episodes: run.episodes.len(),
        pictures: pictures.into_inner(),
        problems: run.problems.len(),
        flipped,
    })
}

/// The last component of a directory, for headings.
fn display_name(dir: &Path) -> String {
    dir.file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| dir.display().to_string())
}

/// Runs `f(0..n)` on `jobs` threads, work handed out by index; the first
/// error wins.
fn each(jobs: usize, n: usize, f: impl Fn(usize) -> Result<()> + Sync) -> Result<()> {
    let next = AtomicUsize::new(0);
    let failed = std::sync::Mutex::new(None);
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, 64).min(n.max(1)) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= n {
                        break;
                    }
                    if let Err(e) = f(i) {
                        next.store(n, Ordering::Relaxed);
                        let mut slot = failed.lock().unwrap_or_else(|p| p.into_inner());
                        slot.get_or_insert(e);
                        break;
                    }
                }
            });
        }
    });
    match failed.into_inner().unwrap_or_else(|p| p.into_inner()) {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// The site being written.
struct Site {
    out: PathBuf,
    env: minijinja::Environment<'static>,
    has_diff: bool,
    against_name: Option<String>,
}

impl Site {
    /// What every page's context starts with, for a page at `page`.
    fn base(&self, page: &str) -> pages::Base {
        pages::Base {
            root: "../".repeat(page.matches('/').count()),
            has_diff: self.has_diff,
            against_name: self.against_name.clone(),
            generated_by: format!("monologue {}", env!("CARGO_PKG_VERSION")),
        }
    }

    fn dir(&self, rel: &str) -> Result<()> {
        crate::output::create_dir_within(&self.out, &self.out.join(rel))
    }

    /// Writes a file of the site (inside `--out`: real directories, no
    /// link followed or replaced).
    fn file(&self, rel: &str, bytes: &[u8]) -> Result<()> {
        let p = self.out.join(rel);
        if let Some(parent) = p.parent() {
            crate::output::create_dir_within(&self.out, parent)?;
        }
        crate::output::write_file(&p, bytes)
    }

    fn page(&self, rel: &str, template: &str, ctx: minijinja::Value) -> Result<()> {
        let html = self
            .env
            .get_template(template)
            .and_then(|t| t.render(ctx))
            .map_err(|e| Error::run(format!("rendering {rel}: {e:#}")))?;
        self.file(rel, html.as_bytes())
    }
}
