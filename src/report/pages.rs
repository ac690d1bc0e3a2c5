//! The pages' contexts, built from a loaded run: what each template shows.

use super::chart;
use super::load::{Episode, Run};
use crate::compile::CompiledTask;
use crate::error::{Error, Result};
use crate::eval::{Row, Tally, row};
use crate::prompt::format::Format;
use crate::record::{ACT, Event, INVALID, Transcript, UNPARSED, prompt_hash};
use crate::replay::diff::{Classes, EpisodeDiff, Flip, RunDiff, diff};
use minijinja::{Environment, Value, context};
use serde::Serialize;
use serde_json::Value as Json;
use std::collections::HashMap;
use std::path::Path;

pub const STYLE: &str = include_str!("templates/style.css");
pub const SCRIPT: &str = include_str!("templates/report.js");

/// The templates, autoescaped (`.html`).
pub fn templates() -> Result<Environment<'static>> {
    let mut env = Environment::new();
    for (name, src) in [
        ("base.html", include_str!("templates/base.html")),
        ("_event.html", include_str!("templates/_event.html")),
        ("index.html", include_str!("templates/index.html")),
        ("episodes.html", include_str!("templates/episodes.html")),
        ("episode.html", include_str!("templates/episode.html")),
        ("diff.html", include_str!("templates/diff.html")),
        (
            "diff_episode.html",
            include_str!("templates/diff_episode.html"),
        ),
    ] {
        env.add_template(name, src)
            .map_err(|e| Error::run(format!("the report template {name}: {e:#}")))?;
    }
    Ok(env)
}

/// What every page's context has.
#[derive(Clone, Serialize)]
pub struct Base {
    pub root: String,
    pub has_diff: bool,
    pub against_name: Option<String>,
    pub generated_by: String,
}

/// Any serializable value as a template value.
fn ser<T: Serialize>(v: T) -> Value {
    Value::from(minijinja::value::Serde(v))
}

impl Base {
    fn value(&self) -> Value {
        ser(self)
    }
}

/// The page of an episode whose transcript is at `rel` in the run.
pub fn episode_path(rel: &str) -> String {
    format!("episodes/{}.html", rel.trim_end_matches(".jsonl"))
}

/// The diff page of an episode at `rel` in both runs.
pub fn diff_path(rel: &str) -> String {
    format!("diff/{}.html", rel.trim_end_matches(".jsonl"))
}

/// A file beside a page: `episodes/v/t/seed-0000.html` + `step-1.png` ->
/// `episodes/v/t/seed-0000/step-1.png`.
pub fn sibling(page: &str, name: &str) -> String {
    format!("{}/{name}", page.trim_end_matches(".html"))
}

/// A relative path as an href: each segment percent-encoded.
fn href(path: &str) -> String {
    path.split('/')
        .map(|seg| {
            seg.bytes()
                .map(|b| match b {
                    // `+` is encoded: in a URL's fragment it would read as a space.
                    b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'.' | b'_' | b'~' | b'-' => {
                        (b as char).to_string()
                    }
                    _ => format!("%{b:02X}"),
                })
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("/")
}

/// The compiled task of every recording of a run, compiled once per task
/// file, variant and inputs, from the files the episodes were made from.
pub struct Tasks {
    by_key: HashMap<String, std::result::Result<CompiledTask, String>>,
}

impl Tasks {
    pub fn compile(run: &Run) -> Tasks {
        let mut tasks = crate::replay::Tasks::new(crate::replay::Against::Recorded);
        for ep in &run.episodes {
            let _ = tasks.of(&ep.transcript, &ep.path);
        }
        Tasks {
            by_key: tasks.into_compiled(),
        }
    }

    fn of(&self, t: &Transcript, at: &Path) -> std::result::Result<&CompiledTask, String> {
        match self.by_key.get(&crate::replay::Tasks::key(t, at)) {
            Some(Ok(task)) => Ok(task),
            Some(Err(e)) => Err(e.clone()),
            None => Err("the task was not compiled".into()),
        }
    }
}

/// The outcome classes of some episodes (one without an outcome counts as
/// nothing: it is listed apart as unfinished).
fn classes(eps: &[&Episode]) -> Classes {
    let mut c = Classes::default();
    for e in eps {
        if let Some(o) = &e.transcript.outcome {
            c.add(o.class());
        }
    }
    c
}

fn pct(x: Option<f64>) -> String {
    x.map(|x| format!("{:.1}", x * 100.0))
        .unwrap_or_else(|| "-".into())
}

fn view_row(r: &Row) -> Value {
    context! {
        family => r.family.clone(),
        task => r.task.clone(),
        variant => r.variant.clone(),
        episodes => r.episodes,
        successes => r.successes,
        failures => r.failures,
        errors => r.errors,
        ran => r.ran(),
        error_reasons => r.error_reasons.iter().map(|(k, v)| format!("{k} {v}")).collect::<Vec<_>>().join(", "),
        rate_pct => pct(r.rate),
        ci_low_pct => pct(r.ci_low),
        ci_high_pct => pct(r.ci_high),
        not_run => r.not_run,
        mean_steps => format!("{:.1}", r.mean_steps),
    }
}

/// Variants and families in the run's order: the manifest's, then as found.
fn orders(run: &Run) -> (Vec<String>, Vec<String>) {
    let mut variants: Vec<String> = vec![];
    let mut families: Vec<String> = vec![];
    if let Some(m) = &run.manifest {
        variants.extend(
            m.variants
                .iter()
                .filter_map(|v| v.get("name").and_then(Json::as_str))
                .map(str::to_string),
        );
        for t in &m.tasks {
            if !families.contains(&t.family) {
                families.push(t.family.clone());
            }
        }
    }
    for ep in &run.episodes {
        if !variants.contains(&ep.variant) {
            variants.push(ep.variant.clone());
        }
        if !families.contains(&ep.family) {
            families.push(ep.family.clone());
        }
    }
    (variants, families)
}

/// Per family and variant (and `total`), from the transcripts themselves.
fn family_rows(run: &Run, variants: &[String], families: &[String]) -> Vec<Row> {
    let seeds = run.manifest.as_ref().map(|m| u64::from(m.seeds));
    let tasks_in = |f: Option<&String>| -> u64 {
        let m = run.manifest.as_ref();
        m.map(|m| {
            m.tasks
                .iter()
                .filter(|t| f.is_none_or(|f| &t.family == f))
                .count() as u64
        })
        .unwrap_or(0)
    };
    let mut out = vec![];
    for f in families.iter().map(Some).chain(std::iter::once(None)) {
        for v in variants {
            let mut t = Tally::default();
            for ep in run
                .episodes
                .iter()
                .filter(|e| &e.variant == v && f.is_none_or(|f| &e.family == f))
            {
                if let Some(o) = &ep.transcript.outcome {
                    t.add(o, false);
                }
            }
            let expected = seeds.map_or(u64::from(t.episodes()), |s| s * tasks_in(f));
            let name = f.map(String::as_str).unwrap_or("total");
            out.push(row(name, "*", v, &t, expected));
        }
    }
    out
}

/// Every episode of the run, counted.
fn totals(run: &Run) -> Option<Row> {
    let mut t = Tally::default();
    for o in run
        .episodes
        .iter()
        .filter_map(|e| e.transcript.outcome.as_ref())
    {
        t.add(o, false);
    }
    (t.episodes() > 0).then(|| row("total", "*", "*", &t, u64::from(t.episodes())))
}

/// Per task and variant, from the transcripts themselves.
fn task_rows(run: &Run) -> Vec<Row> {
    let mut keys: Vec<(String, String, String)> = vec![];
    for e in &run.episodes {
        let k = (e.family.clone(), e.task.clone(), e.variant.clone());
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys.iter()
        .map(|(f, task, v)| {
            let mut t = Tally::default();
            for o in run
                .episodes
                .iter()
                .filter(|e| &e.family == f && &e.task == task && &e.variant == v)
                .filter_map(|e| e.transcript.outcome.as_ref())
            {
                t.add(o, false);
            }
            row(f, task, v, &t, u64::from(t.episodes()))
        })
        .collect()
}

/// Where the transcripts and summary.json disagree, said once: every row
/// of it (per task and per family, each class of outcome) is checked
/// against the transcripts, and every group of transcripts has its row.
fn summary_note(run: &Run, rows: &[Row]) -> Option<String> {
    let Some(summary) = &run.summary else {
        return Some(
            "no summary.json: the eval did not finish; the numbers below are counted from the transcripts found"
                .into(),
        );
    };
    let counts = |r: &Row| [r.episodes, r.successes, r.failures, r.errors];
    let theirs = |t: &Json| {
        ["episodes", "successes", "failures", "errors"]
            .map(|k| t.get(k).and_then(Json::as_u64).map(|n| n as u32))
    };
    let said = |r: &Row, t: Option<&Json>| -> Option<String> {
        let ours = counts(r).map(Some);
        let (what, name) = match r.task.as_str() {
            "*" => ("family", r.family.as_str()),
            t => ("task", t),
        };
        match t {
            Some(t) if theirs(t) == ours => None,
            Some(t) => Some(format!(
                "summary.json disagrees with the transcripts for {what} {name} / {}: it says {} episodes ({} successes, {} failures, {} errors), the transcripts {} ({} successes, {} failures, {} errors); the tables count the transcripts",
                r.variant,
                show(theirs(t)[0]),
                show(theirs(t)[1]),
                show(theirs(t)[2]),
                show(theirs(t)[3]),
                r.episodes,
                r.successes,
                r.failures,
                r.errors
            )),
            None if r.episodes == 0 => None,
            None => Some(format!(
                "summary.json has no row for {what} {name} / {}, which the transcripts have ({} episodes); the tables count the transcripts",
                r.variant, r.episodes
            )),
        }
    };
    let find = |list: &str, r: &Row| -> Option<&Json> {
        summary
            .get(list)
            .and_then(Json::as_array)?
            .iter()
            .find(|t| {
                t["family"].as_str() == Some(&r.family)
                    && t["task"].as_str() == Some(&r.task)
                    && t["variant"].as_str() == Some(&r.variant)
            })
    };
    let tasks = task_rows(run);
    rows.iter()
        .filter_map(|r| said(r, find("families", r)))
        .chain(tasks.iter().filter_map(|r| said(r, find("tasks", r))))
        .next()
        .or_else(|| {
            // A row of summary.json with episodes the transcripts do not have.
            let list = summary.get("tasks").and_then(Json::as_array)?;
            list.iter().find_map(|t| {
                let n = t.get("episodes").and_then(Json::as_u64)?;
                let known = tasks.iter().any(|r| {
                    t["family"].as_str() == Some(&r.family)
                        && t["task"].as_str() == Some(&r.task)
                        && t["variant"].as_str() == Some(&r.variant)
                });
                (n > 0 && !known).then(|| {
                    format!(
                        "summary.json counts {n} episodes of task {} / {} that no transcript here records",
                        t["task"].as_str().unwrap_or("?"),
                        t["variant"].as_str().unwrap_or("?")
                    )
                })
            })
        })
}

fn show(n: Option<u32>) -> String {
    n.map_or("?".into(), |n| n.to_string())
}

fn problems(run: &Run) -> Vec<Value> {
    run.problems
        .iter()
        .map(|p| context! { path => p.path.clone(), why => p.why.clone() })
        .collect()
}

fn manifest_view(run: &Run) -> Value {
    let Some(m) = &run.manifest else {
        return Value::from(());
    };
    let variants: Vec<Value> = m
        .variants
        .iter()
        .map(|v| {
            context! {
                name => v.get("name").and_then(Json::as_str).unwrap_or("default"),
                feedback => ser(v.get("feedback").cloned().unwrap_or(Json::Array(vec![]))),
                disturbances => ser(v.get("disturbances").cloned()),
            }
        })
        .collect();
    let tasks: Vec<Value> = m
        .tasks
        .iter()
        .map(|t| context! { family => t.family.clone(), path => project_path(&run.dir, &t.path) })
        .collect();
    context! {
        suite_name => m.suite_name.clone(),
        suite_path => project_path(&run.dir, &m.suite.path),
        planner_name => m.planner.get("name").and_then(Json::as_str).unwrap_or("?"),
        planner_json => serde_json::to_string_pretty(&m.planner).unwrap_or_default(),
        monologue => m.monologue.clone(),
        seeds => m.seeds,
        variants => variants,
        tasks => tasks,
    }
}

/// A path the manifest recorded (relative to the run directory) as people
/// know it: from the root of the project it is in (the directory holding
/// `specs/`), else as recorded. The report then shows no path of the
/// machine that made it (`../../../home/me/monologue/specs/...`).
fn project_path(run_dir: &Path, recorded: &str) -> String {
    let Ok(file) = std::path::absolute(run_dir.join(recorded)) else {
        return recorded.to_string();
    };
    let file = crate::spec::normalize(&file);
    file.ancestors()
        .skip(1)
        .find(|a| {
            ["envs", "formats", "tasks"]
                .iter()
                .any(|k| a.join("specs").join(k).is_dir())
        })
        .and_then(|root| file.strip_prefix(root).ok())
        .map(|rel| rel.display().to_string())
        .unwrap_or_else(|| recorded.to_string())
}

/// The index: manifest, summary table and chart, task x variant grid.
pub fn index(run: &Run, base: &Base) -> Value {
    let (variants, families) = orders(run);
    let rows = family_rows(run, &variants, &families);
    let mut tasks: Vec<(String, String)> = vec![];
    for ep in &run.episodes {
        let k = (ep.family.clone(), ep.task.clone());
        if !tasks.contains(&k) {
            tasks.push(k);
        }
    }
    let grid_rows: Vec<Value> = tasks
        .iter()
        .map(|(family, task)| {
            let cells: Vec<Value> = variants
                .iter()
                .map(|v| {
                    let eps: Vec<&Episode> = run
                        .episodes
                        .iter()
                        .filter(|e| &e.task == task && &e.variant == v)
                        .collect();
                    let c = classes(&eps);
                    context! {
                        variant => v,
                        successes => c.successes,
                        ran => c.successes + c.failures,
                        errors => c.errors,
                        episodes => eps.len(),
                        rate_pct => pct(c.rate()),
                        href => format!("episodes.html#task={}&variant={}", href(task), href(v)),
                    }
                })
                .collect();
            context! { family => family, task => task, cells => cells }
        })
        .collect();
    let title = run
        .manifest
        .as_ref()
        .map(|m| m.suite_name.clone())
        .unwrap_or_else(|| super::display_name(&run.dir));
    let total = totals(run);
    let total = total.as_ref();
    context! {
        title => title,
        manifest => manifest_view(run),
        summary_note => summary_note(run, &rows),
        families => rows.iter().map(view_row).collect::<Vec<_>>(),
        chart => ser(chart::chart(&rows, &variants)),
        grid => context! { variants => variants, rows => grid_rows },
        problems => problems(run),
        counts => context! {
            episodes => run.episodes.len(),
            transcripts => run.files,
            successes => total.map_or(0, |r| r.successes),
            failures => total.map_or(0, |r| r.failures),
            errors => total.map_or(0, |r| r.errors),
            error_reasons => total.map(|r| r.error_reasons.iter().map(|(k, v)| format!("{k} {v}")).collect::<Vec<_>>().join(", ")),
        },
        ..base.value()
    }
}

fn outcome_name(t: &Transcript) -> &'static str {
    match &t.outcome {
        Some(o) => o.class().name(),
        None => "incomplete",
    }
}

/// Why an episode did not succeed, in a line: the parts of the goal that
/// did not hold, else the end reason's detail, else the last failed
/// action's; empty for a success.
fn why_text(t: &Transcript) -> String {
    let Some(o) = &t.outcome else {
        return "did not finish".into();
    };
    if o.class() == crate::record::OutcomeClass::Success {
        return String::new();
    }
    let missed: Vec<&str> = o
        .goal
        .iter()
        .filter(|p| !p.holds)
        .map(|p| p.part.as_str())
        .collect();
    if o.class() == crate::record::OutcomeClass::Failure && !missed.is_empty() {
        return format!("not: {}", missed.join("; "));
    }
    let detail = o
        .detail
        .clone()
        .or_else(|| last_failure(t))
        .unwrap_or_default();
    match detail.is_empty() {
        true => o.reason.name().to_string(),
        false => format!("{}: {detail}", o.reason.name()),
    }
}

/// The last failed action's detail (and what struck after it), if any.
fn last_failure(t: &Transcript) -> Option<String> {
    t.events
        .iter()
        .rev()
        .filter(|e| e.kind == ACT)
        .find_map(|e| {
            let failed = e.data.get("ok").and_then(Json::as_bool) == Some(false);
            let disturbance = e.data.get("disturbance").and_then(Json::as_str);
            let detail = e.data.get("detail").and_then(Json::as_str);
            match (failed, detail, disturbance) {
                (true, Some(d), _) => Some(d.to_string()),
                (true, None, _) => Some("an action failed".into()),
                (false, _, Some(d)) => Some(d.to_string()),
                _ => None,
            }
        })
}

fn sorted_unique(items: impl Iterator<Item = String>) -> Vec<String> {
    let mut v: Vec<String> = items.collect();
    v.sort();
    v.dedup();
    v
}

/// The episode list.
pub fn episodes(run: &Run, base: &Base) -> Value {
    let rows: Vec<Value> = run
        .episodes
        .iter()
        .map(|e| {
            let o = e.transcript.outcome.as_ref();
            context! {
                href => href(&episode_path(&e.rel)),
                task => e.task.clone(),
                family => e.family.clone(),
                variant => e.variant.clone(),
                seed => e.seed,
                outcome => outcome_name(&e.transcript),
                why => why_text(&e.transcript),
                reason => o.map(|o| o.reason.name()).unwrap_or("incomplete"),
                steps => o.map(|o| o.steps).unwrap_or(0),
                planner_calls => o.map(|o| o.planner_calls).unwrap_or(0),
                wall_ms => format!("{:.1}", o.map(|o| o.wall_ms).unwrap_or(0.0)),
            }
        })
        .collect();
    let eps = &run.episodes;
    context! {
        episodes => rows,
        tasks => sorted_unique(eps.iter().map(|e| e.task.clone())),
        variants => sorted_unique(eps.iter().map(|e| e.variant.clone())),
        reasons => sorted_unique(eps.iter().filter_map(|e| e.transcript.outcome.as_ref()).map(|o| o.reason.name().to_string())),
        outcomes => sorted_unique(eps.iter().map(|e| outcome_name(&e.transcript).to_string())),
        problems => problems(run),
        ..base.value()
    }
}

/// The colour class of an event: by the role its kind plays in the
/// format, else by its name.
fn css_of(kind: &str, fmt: Option<&Format>) -> &'static str {
    match kind {
        INVALID => return "invalid",
        ACT => return "act",
        UNPARSED => return "unparsed",
        _ => {}
    }
    if let Some(f) = fmt {
        let r = &f.roles;
        if f.is(r.action, kind) {
            return "action";
        }
        if f.is(r.instruction, kind) {
            return "instruction";
        }
        if f.is(r.subgoals, kind) {
            return "goal";
        }
        if f.is(r.question, kind) || f.is(r.answer, kind) || f.is(r.interjection, kind) {
            return "human";
        }
    }
    match kind {
        "success" => "success",
        "scene" => "scene",
        "objects" => "objects",
        "human" | "ask" | "answer" | "interjection" => "human",
        "instruction" => "instruction",
        "action" => "action",
        "goal" => "goal",
        k if k.contains("thought") => "thought",
        _ => "other",
    }
}

fn color_of(css: &str) -> &'static str {
    match css {
        "instruction" => "#6a4c93",
        "action" => "#1f5fa8",
        "success" => "#2f7d32",
        "scene" => "#b26a00",
        "objects" => "#8a6d00",
        "human" => "#c2185b",
        "thought" => "#00838f",
        "goal" => "#5d4037",
        "invalid" => "#c62828",
        "act" => "#757575",
        "unparsed" => "#9e9e9e",
        _ => "#607d8b",
    }
}

fn event_views(events: &[Event], fmt: Option<&Format>) -> Vec<Value> {
    events
        .iter()
        .map(|e| {
            let css = css_of(&e.kind, fmt);
            let plan = e.plan.as_ref().map(|p| {
                context! {
                    completion => p.completion.clone(),
                    latency_ms => format!("{:.1}", p.latency_ms),
                    cached => p.cached,
                    attempts => p.attempts,
                }
            });
            // Feedback or an action result that says no (`[success: no]`,
            // `ok: false`) is not tinted as the success kind is.
            let says_no = matches!(css, "success" | "act")
                && e.data.values().any(|v| v == &Json::Bool(false));
            context! {
                step => e.step,
                kind => e.kind.clone(),
                form => e.form.clone(),
                text => e.text.clone(),
                css => css,
                says_no => says_no,
                color => color_of(css),
                silent => e.silent,
                plan => plan,
                data => serde_json::to_string(&e.data).unwrap_or_default(),
            }
        })
        .collect()
}

/// Requests, latency and invalid lines per step.
fn steps(events: &[Event], pictures: &HashMap<u32, String>) -> Vec<Value> {
    let last = events.iter().map(|e| e.step).max().unwrap_or(0);
    (0..=last)
        .map(|step| {
            let at: Vec<&Event> = events.iter().filter(|e| e.step == step).collect();
            let requests: u32 = at
                .iter()
                .filter_map(|e| e.plan.as_ref())
                .filter(|p| !p.cached)
                .map(|p| p.attempts.unwrap_or(1))
                .sum();
            let latency: f64 = at
                .iter()
                .filter_map(|e| e.plan.as_ref())
                .map(|p| p.latency_ms)
                .sum();
            context! {
                step => step,
                picture => pictures.get(&step),
                requests => requests,
                latency_ms => format!("{:.1}", latency + 0.0),
                invalid => at.iter().filter(|e| e.kind == INVALID).count(),
            }
        })
        .collect()
}

/// An episode's page and the pictures it shows (file name, PNG).
pub fn episode(
    run: &Run,
    i: usize,
    tasks: &Tasks,
    base: &Base,
    draw: bool,
) -> (Value, Vec<(String, Vec<u8>)>) {
    let ep = &run.episodes[i];
    let t = &ep.transcript;
    let task = tasks.of(t, &ep.path);
    let fmt = task.as_ref().ok().map(|t| &t.format.format);
    let mut drawn = vec![];
    let mut picture_of = HashMap::new();
    let mut notes = vec![];
    let (prefix, tail, check) = match &task {
        Ok(task) => last_prompt(task, t),
        Err(e) => (
            String::new(),
            String::new(),
            Some(format!("differs: the task does not compile now ({e})")),
        ),
    };
    if let Ok(task) = &task
        && !draw
        && task.env.vocab.backend == crate::spec::types::Backend::Tabletop
    {
        notes.push(
            "no pictures of this episode: `monologue report --pictures all` draws every episode's"
                .to_string(),
        );
    }
    if let Ok(task) = &task
        && draw
    {
        match crate::replay::pictures(task, ep.seed, t) {
            Ok(pics) => {
                for (step, png) in pics {
                    // Beside the page: `seed-0000.html` and `seed-0000/step-1.png`.
                    let name = format!("step-{step}.png");
                    let page = episode_path(&ep.rel);
                    let stem = page
                        .rsplit('/')
                        .next()
                        .unwrap_or("")
                        .trim_end_matches(".html");
                    picture_of.insert(step, href(&format!("{stem}/{name}")));
                    drawn.push((name, png));
                }
            }
            Err(e) => notes.push(format!("no pictures: {e}")),
        }
    }
    let neighbour = |j: Option<usize>| {
        j.and_then(|j| run.episodes.get(j))
            .map(|e| format!("{}{}", base.root, href(&episode_path(&e.rel))))
    };
    let o = t.outcome.as_ref();
    let outcome = o.map(|o| {
        let parts: Vec<Value> = o
            .goal
            .iter()
            .map(|p| context! { part => p.part.clone(), holds => p.holds })
            .collect();
        context! {
            success => o.success,
            class => o.class().name(),
            reason => o.reason.name(),
            detail => o.detail.clone(),
            goal_parts => parts,
            last_failure => last_failure(t),
            steps => o.steps,
            planner_calls => o.planner_calls,
            cache_hits => o.cache_hits,
            wall_ms => format!("{:.1}", o.wall_ms),
        }
    });
    let planner_name = t
        .header
        .planner
        .as_ref()
        .and_then(|p| p.get("name"))
        .and_then(Json::as_str)
        .unwrap_or("?");
    let ctx = context! {
        task => ep.task.clone(),
        family => ep.family.clone(),
        variant => ep.variant.clone(),
        seed => ep.seed,
        planner_name => planner_name,
        path => ep.rel.clone(),
        outcome => outcome,
        goal => task.as_ref().ok().map(|t| t.goal_text.clone()),
        prefix_lines => prefix.lines().count(),
        prefix => prefix,
        prompt_tail => tail,
        prompt_check => check,
        notes => notes,
        events => event_views(&t.events, fmt),
        steps => steps(&t.events, &picture_of),
        prev => neighbour(i.checked_sub(1)),
        next => neighbour(Some(i + 1)),
        episodes_href => format!("{}episodes.html", base.root),
        ..base.value()
    };
    (ctx, drawn)
}

/// The few-shot prefix, the rest of the last prompt the planner saw, and
/// whether that prompt is the one recorded (by its hash).
fn last_prompt(task: &CompiledTask, t: &Transcript) -> (String, String, Option<String>) {
    let prefix = task.format.format.prefix.clone();
    let recorded = t.events.iter().rev().find_map(|e| e.plan.as_ref());
    let prompts = match crate::replay::prompts(task, t) {
        Ok(p) => p,
        Err(e) => {
            return (
                prefix,
                String::new(),
                Some(format!("differs: the prompts cannot be made again ({e})")),
            );
        }
    };
    let Some(last) = prompts.last() else {
        return (
            prefix,
            String::new(),
            Some("the planner was not asked anything".into()),
        );
    };
    let check = recorded.map(|p| {
        if p.prompt_hash == prompt_hash(last) {
            "matches the recorded prompt hash".to_string()
        } else {
            "differs from the recorded prompt (the specs changed since the run): shown as the specs make it now".to_string()
        }
    });
    let tail = last
        .strip_prefix(prefix.as_str())
        .unwrap_or(last)
        .to_string();
    (prefix, tail, check)
}

/// The change per task and variant, and the flipped episodes.
pub fn run_diff(run: &Run, other: &Run, d: &RunDiff, base: &Base) -> Value {
    let count = |r: &Run, task: &str, variant: &str| -> Classes {
        let eps: Vec<&Episode> = r
            .episodes
            .iter()
            .filter(|e| e.task == task && e.variant == variant)
            .collect();
        classes(&eps)
    };
    let rows: Vec<Value> = d
        .rows
        .iter()
        .map(|r| {
            let (a, b) = (count(run, &r.task, &r.variant), count(other, &r.task, &r.variant));
            let change = r.change();
            context! {
                task => r.task.clone(),
                variant => r.variant.clone(),
                a_successes => a.successes, a_ran => a.successes + a.failures, a_errors => a.errors,
                a_rate_pct => pct(a.rate()),
                b_successes => b.successes, b_ran => b.successes + b.failures, b_errors => b.errors,
                b_rate_pct => pct(b.rate()),
                delta_pct => change.map(|c| format!("{:+.1}", c * 100.0)).unwrap_or_else(|| "-".into()),
                delta_sign => change.map(|c| if c > 0.0 { "up" } else if c < 0.0 { "down" } else { "same" }).unwrap_or("same"),
            }
        })
        .collect();
    let flips: Vec<Value> = d
        .flipped
        .iter()
        .map(|f| {
            let (variant, task, seed) = split_rel(&f.episode);
            context! {
                task => task, variant => variant, seed => seed,
                from => f.a.name(),
                to => f.b.name(),
                href => href(&diff_path(&f.episode)),
                first => f.first.clone(),
            }
        })
        .collect();
    let manifest_note = match (&run.manifest, &other.manifest) {
        (Some(a), Some(b)) => a
            .difference(b)
            .map(|(field, x, y)| format!("{field}: {x} -> {y}")),
        _ => Some("one of the runs has no manifest.json".into()),
    };
    let in_a = |u: &String| run.dir.join(u).exists();
    context! {
        run_dir => run.dir.display().to_string(),
        against_dir => other.dir.display().to_string(),
        manifest_note => manifest_note,
        rows => rows,
        flips => flips,
        only_a => d.unmatched.iter().filter(|u| in_a(u)).cloned().collect::<Vec<_>>(),
        only_b => d.unmatched.iter().filter(|u| !in_a(u)).cloned().collect::<Vec<_>>(),
        ..base.value()
    }
}

/// `variant/task/seed-0003.jsonl` -> (variant, task, 3).
fn split_rel(rel: &str) -> (String, String, u64) {
    let parts: Vec<&str> = rel.split('/').collect();
    let seed = parts
        .last()
        .and_then(|f| {
            f.trim_start_matches("seed-")
                .trim_end_matches(".jsonl")
                .parse()
                .ok()
        })
        .unwrap_or(0);
    match parts.as_slice() {
        [v, t, _] => (v.to_string(), t.to_string(), seed),
        _ => ("default".into(), rel.to_string(), seed),
    }
}

/// First step at which two episodes differ.
fn first_step(d: &EpisodeDiff) -> u32 {
    let c = d.changes.iter().map(|c| c.step);
    let g = d.gaps.iter().map(|g| g.step);
    c.chain(g).min().unwrap_or(0)
}

/// A flipped episode's two runs side by side from their first difference.
pub fn episode_diff(run: &Run, other: &Run, f: &Flip, tasks: &Tasks, base: &Base) -> Result<Value> {
    let read = |r: &Run| Transcript::read(&r.dir.join(&f.episode));
    let (a, b) = (read(run)?, read(other)?);
    let d = diff(&a, &b);
    let from = first_step(&d);
    let fmt_a = tasks
        .of(&a, &run.dir.join(&f.episode))
        .ok()
        .map(|t| &t.format.format);
    let since = |t: &Transcript| -> Vec<Event> {
        t.events
            .iter()
            .filter(|e| e.step >= from)
            .cloned()
            .collect()
    };
    let (variant, task, seed) = split_rel(&f.episode);
    Ok(context! {
        task => task, variant => variant, seed => seed,
        first => f.first.clone(),
        diff_text => d.text(),
        a_label => super::display_name(&run.dir),
        b_label => super::display_name(&other.dir),
        from_step => from,
        a_events => event_views(&since(&a), fmt_a),
        b_events => event_views(&since(&b), fmt_a),
        ..base.value()
    })
}
