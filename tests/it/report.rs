//! `monologue report` opened in a real browser: headless Chromium (Debian's
//! `chromium`; `.ci/run` installs it) loads the pages from disk, runs their
//! script, and the DOM it dumps is checked against the run's own files: the
//! summary table equals summary.json, every transcript has its link, a
//! filter given in the URL hides exactly the other rows, an episode page
//! shows its feedback events with their kinds and the table after each
//! step. At 400 CSS pixels (an iframe of a harness page: a headless
//! window is at least 500 wide) no page scrolls sideways; the chart's
//! labels do not overlap, with long names too; a picture links to the full
//! picture; the search box filters the episode list as one types and a
//! click on a header sorts it. Screenshots at 1400 and 400 px of the index
//! and a tabletop episode go to target/report-screenshots/
//! (`scripts/screenshots` copies them to docs/report/ for the README).

use crate::common::{monologue, tmp};
use scraper::{Html, Selector};
use serde_json::Value as Json;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The Chromium binary: `$MONOLOGUE_CHROMIUM`, else the first on PATH.
fn chromium() -> PathBuf {
    if let Ok(p) = std::env::var("MONOLOGUE_CHROMIUM")
        && !p.is_empty()
    {
        return PathBuf::from(p);
    }
    for name in [
        "chromium",
        "chromium-browser",
        "google-chrome",
        "google-chrome-stable",
    ] {
        for dir in std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default()) {
            let p = dir.join(name);
            if p.is_file() {
                return p;
            }
        }
    }
    panic!(
        "no Chromium on PATH: install Debian's `chromium` (apt-get install chromium; .ci/run does) or set MONOLOGUE_CHROMIUM"
    );
}

/// Headless Chromium on a page of the site, no network, a throwaway profile.
fn browser(profile: &Path) -> Command {
    let mut c = Command::new(chromium());
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-extensions",
        "--disable-sync",
        "--no-first-run",
        "--hide-scrollbars",
        "--mute-audio",
    ])
    .arg(format!("--user-data-dir={}", profile.display()));
    c
}

fn url(page: &Path, fragment: &str) -> String {
    format!(
        "file://{}{fragment}",
        page.canonicalize().unwrap().display()
    )
}

/// The DOM after the page's scripts ran.
fn dom(profile: &Path, page: &Path, fragment: &str) -> Html {
    let out = browser(profile)
        .arg("--dump-dom")
        .arg(url(page, fragment))
        .output()
        .expect("start chromium");
    assert!(
        out.status.success(),
        "chromium failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        html.contains("</html>"),
        "no DOM from chromium: {html:.300}"
    );
    Html::parse_document(&html)
}

/// A page of the site inside a harness page: an iframe exactly `width` CSS
/// pixels wide (headless Chromium's window is at least 500), and a script
/// that, once the page and its own scripts have loaded, runs `script` (a
/// function body of `w`, the page's window, and `d`, its document) and
/// writes what it returns as JSON into the harness' DOM.
fn harness(
    profile: &Path,
    page: &Path,
    fragment: &str,
    width: u32,
    height: u32,
    script: &str,
) -> PathBuf {
    static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let file = profile.parent().unwrap().join(format!("harness-{n}.html"));
    let html = format!(
        r#"<!DOCTYPE html><html><head><meta charset="utf-8"><style>html, body {{ margin: 0; overflow: hidden; }} iframe {{ border: 0; display: block; }}</style></head><body>
<iframe id="page" src="{src}" width="{width}" height="{height}"></iframe>
<script>
document.getElementById("page").addEventListener("load", function () {{
  var w = this.contentWindow, d = this.contentDocument, out;
  try {{ out = (function (w, d) {{ {script} }})(w, d); }} catch (e) {{ out = {{ probe_error: String((e && e.stack) || e) }}; }}
  var pre = document.createElement("pre");
  pre.id = "probe-result";
  pre.textContent = JSON.stringify(out === undefined ? null : out);
  document.body.appendChild(pre);
}});
</script></body></html>"#,
        src = url(page, fragment),
    );
    std::fs::write(&file, html).unwrap();
    file
}

/// What `script` returns on `page` shown `width` CSS pixels wide (see
/// `harness`).
fn probe(profile: &Path, page: &Path, fragment: &str, width: u32, script: &str) -> Json {
    let file = harness(profile, page, fragment, width, 900, script);
    let out = browser(profile)
        .arg("--allow-file-access-from-files")
        .arg(format!("--window-size={},900", width.max(500) + 20))
        .arg("--dump-dom")
        .arg(url(&file, ""))
        .output()
        .expect("start chromium");
    assert!(
        out.status.success(),
        "chromium failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = Html::parse_document(&String::from_utf8_lossy(&out.stdout));
    let result = html
        .select(&sel("#probe-result"))
        .next()
        .unwrap_or_else(|| panic!("the probe of {} wrote nothing", page.display()));
    let v: Json = serde_json::from_str(&text(result)).unwrap();
    if let Some(e) = v.get("probe_error") {
        panic!("the probe of {} failed: {e}", page.display());
    }
    v
}

/// A screenshot of the top `height` pixels of `page` laid out `width` CSS
/// pixels wide.
fn screenshot(profile: &Path, page: &Path, to: &Path, width: u32, height: u32) {
    let file = harness(profile, page, "", width, height, "return null;");
    let window = width.max(500);
    let out = browser(profile)
        .arg("--allow-file-access-from-files")
        .arg(format!("--window-size={window},{height}"))
        .arg(format!("--screenshot={}", to.display()))
        .arg(url(&file, ""))
        .output()
        .expect("start chromium");
    assert!(
        out.status.success() && to.is_file(),
        "no screenshot: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The window is wider than a narrow page: keep the page's part.
    let shot = tiny_skia::Pixmap::load_png(to).unwrap();
    let page_part = shot
        .clone_rect(tiny_skia::IntRect::from_xywh(0, 0, width, height).unwrap())
        .unwrap_or_else(|| panic!("a {}x{} screenshot", shot.width(), shot.height()));
    // Opaque: saved as RGB, compressed hard (a third of Chromium's size).
    let rgb: Vec<u8> = page_part
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let file = std::io::BufWriter::new(std::fs::File::create(to).unwrap());
    let mut enc = png::Encoder::new(file, width, height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Best);
    enc.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    enc.write_header().unwrap().write_image_data(&rgb).unwrap();
}

fn sel(s: &str) -> Selector {
    Selector::parse(s).unwrap()
}

fn text(e: scraper::ElementRef) -> String {
    e.text().collect::<String>().trim().to_string()
}

fn eval(suite: &str, out: &Path, extra: &[&str]) {
    let mut args = vec!["eval", suite, "--out", out.to_str().unwrap(), "--jobs", "2"];
    args.extend(extra);
    let o = monologue(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn report(run: &Path, out: &Path, against: Option<&Path>) {
    let mut args = vec![
        "report",
        run.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--pictures",
        "all",
    ];
    if let Some(a) = against {
        args.extend(["--against", a.to_str().unwrap()]);
    }
    let o = monologue(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn transcripts(dir: &Path) -> usize {
    walkdir::WalkDir::new(dir)
        .into_iter()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().extension().is_some_and(|x| x == "jsonl"))
        .count()
}

#[test]
fn the_report_shows_the_run_in_a_browser() {
    let dir = tmp("report");
    let profile = dir.join("profile");
    let run = dir.join("sim");
    eval("specs/suites/sim_paper.yaml", &run, &["--episodes", "2"]);
    let site = dir.join("site");
    report(&run, &site, None);

    // The summary table is summary.json's families, number for number.
    let summary: Json =
        serde_json::from_str(&std::fs::read_to_string(run.join("summary.json")).unwrap()).unwrap();
    let index = dom(&profile, &site.join("index.html"), "");
    let rows: Vec<_> = index.select(&sel("#summary tr.summary-row")).collect();
    let families = summary["families"].as_array().unwrap();
    assert_eq!(rows.len(), families.len());
    for (tr, f) in rows.iter().zip(families) {
        let cell = |c: &str| text(tr.select(&sel(&format!("td.{c}"))).next().unwrap());
        assert_eq!(cell("family"), f["family"].as_str().unwrap());
        assert_eq!(cell("variant"), f["variant"].as_str().unwrap());
        assert_eq!(cell("successes"), f["successes"].to_string());
        assert_eq!(cell("failures"), f["failures"].to_string());
        assert_eq!(cell("errors"), f["errors"].to_string());
        assert_eq!(
            cell("rate"),
            format!("{:.1}%", f["rate"].as_f64().unwrap() * 100.0)
        );
        assert_eq!(
            cell("ci"),
            format!(
                "{:.1}–{:.1}",
                f["ci_low"].as_f64().unwrap() * 100.0,
                f["ci_high"].as_f64().unwrap() * 100.0
            )
        );
    }
    // The chart has a bar and an error bar per row.
    assert_eq!(
        index.select(&sel("#chart rect.bar")).count(),
        families.len()
    );
    assert_eq!(index.select(&sel("#chart .err")).count(), families.len());
    assert!(
        index.select(&sel(".warning")).next().is_none(),
        "a warning on a clean run"
    );

    // One link per transcript.
    let n = transcripts(&run);
    let list = dom(&profile, &site.join("episodes.html"), "");
    assert_eq!(list.select(&sel("a.episode-link")).count(), n);
    assert_eq!(
        text(list.select(&sel("#shown-count")).next().unwrap()),
        n.to_string()
    );

    // A filter in the URL hides exactly the rows that do not match it.
    let failures = list
        .select(&sel("tr.episode"))
        .filter(|r| r.value().attr("data-outcome") == Some("failure"))
        .count();
    assert!(
        failures > 0 && failures < n,
        "{failures} of {n} failed: the filter would show nothing"
    );
    let filtered = dom(&profile, &site.join("episodes.html"), "#outcome=failure");
    let (shown, hidden): (Vec<_>, Vec<_>) = filtered
        .select(&sel("tr.episode"))
        .partition(|r| r.value().attr("hidden").is_none());
    assert_eq!(shown.len(), failures);
    assert!(
        shown
            .iter()
            .all(|r| r.value().attr("data-outcome") == Some("failure"))
    );
    assert!(
        hidden
            .iter()
            .all(|r| r.value().attr("data-outcome") != Some("failure"))
    );
    assert_eq!(
        text(filtered.select(&sel("#shown-count")).next().unwrap()),
        failures.to_string()
    );
    let two = dom(
        &profile,
        &site.join("episodes.html"),
        "#outcome=success&task=stack_blocks&variant=object%2Bsuccess",
    );
    let shown: Vec<_> = two
        .select(&sel("tr.episode"))
        .filter(|r| r.value().attr("hidden").is_none())
        .collect();
    assert!(!shown.is_empty());
    assert!(shown.iter().all(|r| {
        let a = |k: &str| r.value().attr(k).unwrap_or("");
        a("data-outcome") == "success"
            && a("data-task") == "stack_blocks"
            && a("data-variant") == "object+success"
    }));

    // An episode page: feedback events with their kinds, the last prompt,
    // and the table after every step.
    let page = site.join("episodes/object+success/stack_blocks/seed-0000.html");
    let ep = dom(&profile, &page, "");
    let kinds: Vec<String> = ep
        .select(&sel("#events li.event"))
        .map(|e| e.value().attr("data-kind").unwrap().to_string())
        .collect();
    let t = monologue::Transcript::read(&run.join("object+success/stack_blocks/seed-0000.jsonl"))
        .unwrap();
    let recorded: Vec<String> = t.events.iter().map(|e| e.kind.clone()).collect();
    assert_eq!(kinds, recorded);
    for feedback in ["success", "objects"] {
        let li = ep
            .select(&sel(&format!("#events li.event[data-kind=\"{feedback}\"]")))
            .next()
            .unwrap_or_else(|| panic!("no {feedback} event on the page: {kinds:?}"));
        assert!(
            li.value()
                .classes()
                .any(|c| c == format!("kind-{feedback}")),
            "{feedback}: {:?}",
            li.value()
        );
    }
    assert!(text(ep.select(&sel("#last-prompt")).next().unwrap()).ends_with("Robot action:"));
    let steps = t.events.iter().filter(|e| e.kind == "act").count();
    assert_eq!(ep.select(&sel("#pictures img")).count(), steps + 1);
    for img in ep.select(&sel("#pictures img")) {
        let src = img.value().attr("src").unwrap();
        assert!(page.parent().unwrap().join(src).is_file(), "{src}");
    }

    // Each picture is a thumbnail that links to the full picture.
    for img in ep.select(&sel("#pictures a.full-picture > img")) {
        let a = scraper::ElementRef::wrap(img.parent().unwrap()).unwrap();
        let href = a.value().attr("href").unwrap();
        assert_eq!(Some(href), img.value().attr("src"));
        assert!(
            page.parent().unwrap().join(percent_decode(href)).is_file(),
            "{href}"
        );
    }
    assert_eq!(
        ep.select(&sel("#pictures a.full-picture > img")).count(),
        steps + 1
    );
    let sizes = probe(
        &profile,
        &page,
        "",
        1400,
        "return Array.prototype.map.call(d.querySelectorAll('#pictures img'), function (i) {
           return [i.naturalWidth, i.getBoundingClientRect().width, i.parentNode.href]; });",
    );
    let sizes = sizes.as_array().unwrap();
    assert_eq!(sizes.len(), steps + 1);
    for s in sizes {
        let (natural, shown) = (s[0].as_f64().unwrap(), s[1].as_f64().unwrap());
        assert!(
            natural > 1.5 * shown && shown > 100.0,
            "{s}: not a thumbnail"
        );
        let full = s[2].as_str().unwrap().strip_prefix("file://").unwrap();
        assert!(Path::new(&percent_decode(full)).is_file(), "{s}");
    }
}

#[test]
fn broken_transcripts_are_listed_and_the_rest_reported() {
    let dir = tmp("report-broken");
    let profile = dir.join("profile");
    let run = dir.join("kitchen");
    eval(
        "specs/suites/kitchen_paper.yaml",
        &run,
        &["--episodes", "1"],
    );
    let n = transcripts(&run);
    let files: Vec<PathBuf> = walkdir::WalkDir::new(&run)
        .sort_by_file_name()
        .into_iter()
        .filter_map(|e| e.ok())
        .map(|e| e.into_path())
        .filter(|p| p.extension().is_some_and(|x| x == "jsonl"))
        .collect();
    // No outcome, not JSON, and a .partial left by a killed eval.
    let cut = std::fs::read_to_string(&files[0]).unwrap();
    let without_outcome: Vec<&str> = cut
        .lines()
        .filter(|l| !l.contains("\"type\":\"outcome\""))
        .collect();
    std::fs::write(&files[0], without_outcome.join("\n") + "\n").unwrap();
    std::fs::write(&files[1], "this is not a transcript\n").unwrap();
    std::fs::write(run.join("stray.jsonl.partial"), "{\"type\":\"header\"").unwrap();
    let site = dir.join("site");
    report(&run, &site, None);
    let index = dom(&profile, &site.join("index.html"), "");
    let problems: Vec<String> = index
        .select(&sel("#problems li.problem"))
        .map(text)
        .collect();
    assert_eq!(problems.len(), 3, "{problems:?}");
    let rel = |p: &Path| p.strip_prefix(&run).unwrap().display().to_string();
    assert!(
        problems
            .iter()
            .any(|p| p.starts_with(&rel(&files[0])) && p.contains("no outcome")),
        "{problems:?}"
    );
    assert!(
        problems.iter().any(|p| p.starts_with(&rel(&files[1]))),
        "{problems:?}"
    );
    assert!(
        problems.iter().any(|p| p.contains("stray.jsonl.partial")),
        "{problems:?}"
    );
    // The summary on disk was written before the damage: the report says
    // the counts disagree and counts the transcripts.
    let warning = text(index.select(&sel(".warning")).next().expect("a warning"));
    assert!(warning.contains("disagrees"), "{warning}");
    let list = dom(&profile, &site.join("episodes.html"), "");
    assert_eq!(list.select(&sel("a.episode-link")).count(), n - 2);
}

#[test]
fn against_another_run_the_flipped_episodes_are_side_by_side() {
    let dir = tmp("report-against");
    let profile = dir.join("profile");
    let (a, b) = (dir.join("a"), dir.join("b"));
    eval("specs/suites/kitchen_paper.yaml", &a, &["--episodes", "1"]);
    eval(
        "specs/suites/kitchen_paper.yaml",
        &b,
        &["--episodes", "1", "--planner", "specs/planners/oracle.yaml"],
    );
    let site = dir.join("site");
    report(&a, &site, Some(&b));
    let d = monologue::diff_runs(&a, &b).unwrap();
    assert!(
        !d.flipped.is_empty(),
        "the two planners should differ somewhere"
    );
    let page = dom(&profile, &site.join("diff.html"), "");
    let flips: Vec<_> = page.select(&sel("#flips tr.flip")).collect();
    assert_eq!(flips.len(), d.flipped.len());
    assert_eq!(
        page.select(&sel("#diff-summary tr.diff-row")).count(),
        d.rows.len()
    );
    let first = &d.flipped[0];
    let side = site.join(format!(
        "diff/{}.html",
        first.episode.trim_end_matches(".jsonl")
    ));
    let side = dom(&profile, &side, "");
    assert!(side.select(&sel("#side-a li.event")).next().is_some());
    assert!(side.select(&sel("#side-b li.event")).next().is_some());
    assert!(text(side.select(&sel("#diff-text")).next().unwrap()).len() > 10);
}

#[test]
fn every_link_of_the_grid_shows_the_episodes_it_promises() {
    let dir = tmp("report-links");
    let profile = dir.join("profile");
    let run = dir.join("sim");
    // Variant names with `+` (object+success): the link must keep it.
    eval("specs/suites/sim_paper.yaml", &run, &["--episodes", "2"]);
    let site = dir.join("site");
    report(&run, &site, None);
    let index = dom(&profile, &site.join("index.html"), "");
    let cells: Vec<_> = index.select(&sel("#grid td.cell")).collect();
    assert_eq!(cells.len(), 8 * 3);
    let rows: Vec<_> = index.select(&sel("#grid tbody tr")).collect();
    let mut followed = 0;
    for tr in rows {
        let task = text(tr.select(&sel("td")).nth(1).unwrap());
        for td in tr.select(&sel("td.cell")) {
            let variant = td.value().attr("data-variant").unwrap().to_string();
            let a = td.select(&sel("a")).next().unwrap();
            let href = a.value().attr("href").unwrap();
            let (page, fragment) = href.split_once('#').unwrap();
            let list = dom(&profile, &site.join(page), &format!("#{fragment}"));
            let shown: Vec<_> = list
                .select(&sel("tr.episode"))
                .filter(|r| r.value().attr("hidden").is_none())
                .collect();
            // 2 seeds of each task and variant.
            assert_eq!(shown.len(), 2, "{href}: {task} / {variant}");
            assert!(shown.iter().all(|r| {
                r.value().attr("data-task") == Some(task.as_str())
                    && r.value().attr("data-variant") == Some(variant.as_str())
            }));
            let promised = text(a);
            let successes = shown
                .iter()
                .filter(|r| r.value().attr("data-outcome") == Some("success"))
                .count();
            assert!(
                promised.starts_with(&format!("{successes}/")),
                "{href}: {promised}"
            );
            followed += 1;
        }
    }
    assert_eq!(followed, 24);
    // Every episode link of the list names a page that exists.
    let list = dom(&profile, &site.join("episodes.html"), "");
    for a in list.select(&sel("a.episode-link")) {
        let href = a.value().attr("href").unwrap();
        let file = site.join(percent_decode(href));
        assert!(file.is_file(), "{href}");
    }
}

/// `%2B` -> `+` (what a browser does with a file URL's path).
fn percent_decode(s: &str) -> String {
    let mut out = vec![];
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%'
            && i + 2 < b.len()
            && let Ok(v) = u8::from_str_radix(&s[i + 1..i + 3], 16)
        {
            out.push(v);
            i += 3;
            continue;
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8(out).unwrap()
}

#[test]
fn the_comparison_names_which_run_is_which_and_the_change_is_b_minus_a() {
    let dir = tmp("report-ab");
    let profile = dir.join("profile");
    // A: a planner that stops at once (0%); B: the oracle (100%).
    let (a, b) = (dir.join("a"), dir.join("b"));
    eval(
        "tests/fixtures/suite_small.yaml",
        &a,
        &["--planner", "tests/fixtures/give_up_planner.yaml"],
    );
    eval(
        "tests/fixtures/suite_small.yaml",
        &b,
        &["--planner", "specs/planners/oracle.yaml"],
    );
    let site = dir.join("site");
    report(&a, &site, Some(&b));
    let page = dom(&profile, &site.join("diff.html"), "");
    let which = text(page.select(&sel("#which")).next().unwrap());
    assert!(
        which.starts_with(&format!("A (this run): {}", a.display())),
        "{which}"
    );
    assert!(
        which.contains(&format!("B (the other run): {}", b.display())),
        "{which}"
    );
    let rows: Vec<_> = page.select(&sel("#diff-summary tr.diff-row")).collect();
    assert_eq!(rows.len(), 2);
    for tr in rows {
        let cell = |c: &str| text(tr.select(&sel(&format!("td.{c}"))).next().unwrap());
        assert_eq!(cell("a-rate"), "0.0%");
        assert_eq!(cell("b-rate"), "100.0%");
        let delta = tr.select(&sel("td.delta")).next().unwrap();
        assert_eq!(text(delta), "+100.0");
        assert!(delta.value().classes().any(|c| c == "delta-up"));
    }
    let flips: Vec<_> = page.select(&sel("#flips tr.flip")).collect();
    assert_eq!(flips.len(), 6);
    for f in flips {
        let outcomes: Vec<String> = f.select(&sel("td.outcome")).map(text).collect();
        assert_eq!(outcomes, ["failure", "success"]);
    }
    // The same in the CLI's diff.
    let d = monologue(&["diff", a.to_str().unwrap(), b.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&d.stdout).to_string();
    assert!(
        said.starts_with(&format!("A: {}\nB: {}\n", a.display(), b.display())),
        "{said}"
    );
    assert!(said.contains("| 0.0% | 100.0% | +100.0 |"), "{said}");
}

#[test]
fn a_failed_episode_says_why_and_feedback_that_says_no_is_not_green() {
    let dir = tmp("report-why");
    let profile = dir.join("profile");
    let run = dir.join("bw");
    eval("specs/suites/blocksworld.yaml", &run, &["--episodes", "4"]);
    let site = dir.join("site");
    report(&run, &site, None);
    let list = dom(&profile, &site.join("episodes.html"), "#outcome=failure");
    let failed: Vec<_> = list
        .select(&sel("tr.episode"))
        .filter(|r| r.value().attr("hidden").is_none())
        .collect();
    assert!(!failed.is_empty(), "no failure to explain");
    for r in &failed {
        let why = text(r.select(&sel("td.why")).next().unwrap());
        assert!(why.starts_with("not: ") || !why.is_empty(), "{why}");
    }
    let href = failed[0]
        .select(&sel("a.episode-link"))
        .next()
        .unwrap()
        .value()
        .attr("href")
        .unwrap()
        .to_string();
    let page = dom(&profile, &site.join(percent_decode(&href)), "");
    let parts: Vec<_> = page.select(&sel("#goal li.goal-part")).collect();
    assert!(!parts.is_empty());
    assert!(
        parts
            .iter()
            .any(|p| p.value().classes().any(|c| c == "missed")),
        "a failure with every part of its goal holding"
    );
    // A success-feedback event that says no is marked, not tinted green.
    let all = dom(&profile, &site.join("episodes.html"), "");
    let mut saw_no = false;
    for a in all.select(&sel("a.episode-link")) {
        let p = dom(
            &profile,
            &site.join(percent_decode(a.value().attr("href").unwrap())),
            "",
        );
        for li in p.select(&sel("#events li.event.kind-success")) {
            let says_no = li.value().classes().any(|c| c == "says-no");
            let data = text(li);
            let no = data.contains("[success: no]") || data.contains("false");
            assert_eq!(says_no, no, "{data}");
            saw_no |= says_no;
        }
        if saw_no {
            break;
        }
    }
    assert!(saw_no, "no success feedback said no in 24 episodes");
}

/// Whether the page scrolls sideways, and each scroll box's widths.
const WIDTHS: &str = "return {
  inner: w.innerWidth,
  page: d.scrollingElement.scrollWidth,
  boxes: Array.prototype.map.call(d.querySelectorAll('.scroll'), function (b) {
    return [b.scrollWidth, b.clientWidth]; })
};";

#[test]
fn at_400_px_the_page_never_scrolls_sideways_and_a_wide_table_scrolls_in_its_box() {
    let dir = tmp("report-narrow");
    let profile = dir.join("profile");
    let run = dir.join("sim");
    eval("specs/suites/sim_paper.yaml", &run, &["--episodes", "2"]);
    let site = dir.join("site");
    report(&run, &site, None);
    let episode = site.join("episodes/object/stack_blocks/seed-0000.html");
    for page in [site.join("index.html"), site.join("episodes.html"), episode] {
        let name = page.strip_prefix(&site).unwrap().display().to_string();
        let narrow = probe(&profile, &page, "", 400, WIDTHS);
        assert_eq!(narrow["inner"], 400, "{name}: {narrow}");
        assert!(
            narrow["page"].as_f64().unwrap() <= narrow["inner"].as_f64().unwrap(),
            "{name} scrolls sideways at 400 px: {narrow}"
        );
        // The tables are wider than 400 px: they scroll inside their box.
        let boxes = narrow["boxes"].as_array().unwrap();
        assert!(!boxes.is_empty(), "{name}: no table");
        if name != "episodes/object/stack_blocks/seed-0000.html" {
            assert!(
                boxes
                    .iter()
                    .any(|b| b[0].as_f64().unwrap() > b[1].as_f64().unwrap()),
                "{name}: no table is wider than 400 px, so this test shows nothing: {narrow}"
            );
        }
        // At 1400 px nothing scrolls, not even inside a box.
        let wide = probe(&profile, &page, "", 1400, WIDTHS);
        assert_eq!(wide["inner"], 1400, "{name}: {wide}");
        assert!(
            wide["page"].as_f64().unwrap() <= wide["inner"].as_f64().unwrap(),
            "{name}: {wide}"
        );
        for b in wide["boxes"].as_array().unwrap() {
            assert!(
                b[0].as_f64().unwrap() <= b[1].as_f64().unwrap(),
                "{name}: {wide}"
            );
        }
    }
}

/// The boxes of the chart's labels and bars, and of the chart itself.
const CHART_BOXES: &str = "var box = function (e) { var r = e.getBoundingClientRect();
  return [r.left, r.top, r.right, r.bottom]; };
return {
  chart: box(d.getElementById('chart')),
  labels: Array.prototype.map.call(d.querySelectorAll('#chart text'), function (t) {
    return { text: t.textContent, lines: t.querySelectorAll('tspan').length, box: box(t) }; }),
  bars: Array.prototype.map.call(d.querySelectorAll('#chart rect.bar'), box)
};";

fn intersect(a: &Json, b: &Json) -> bool {
    let f = |v: &Json, i: usize| v[i].as_f64().unwrap();
    f(a, 0) < f(b, 2) && f(b, 0) < f(a, 2) && f(a, 1) < f(b, 3) && f(b, 1) < f(a, 3)
}

fn inside(a: &Json, outer: &Json) -> bool {
    let f = |v: &Json, i: usize| v[i].as_f64().unwrap();
    let e = 0.5;
    f(a, 0) >= f(outer, 0) - e
        && f(a, 1) >= f(outer, 1) - e
        && f(a, 2) <= f(outer, 2) + e
        && f(a, 3) <= f(outer, 3) + e
}

#[test]
fn chart_labels_never_overlap_even_with_long_names() {
    let dir = tmp("report-chart");
    let profile = dir.join("profile");
    let run = dir.join("long");
    eval("tests/fixtures/suite_long_names.yaml", &run, &[]);
    let site = dir.join("site");
    report(&run, &site, None);
    let sim = dir.join("sim");
    eval("specs/suites/sim_paper.yaml", &sim, &["--episodes", "1"]);
    let sim_site = dir.join("sim-site");
    report(&sim, &sim_site, None);
    for (index, families, variants) in [
        (site.join("index.html"), 4, 4),
        (sim_site.join("index.html"), 9, 3),
    ] {
        for width in [1400, 400] {
            let got = probe(&profile, &index, "", width, CHART_BOXES);
            let labels = got["labels"].as_array().unwrap();
            let bars = got["bars"].as_array().unwrap();
            assert_eq!(bars.len(), families * variants, "{got}");
            // 5 ticks, a heading per family, a name and a rate per bar.
            assert_eq!(labels.len(), 5 + families + 2 * bars.len(), "{got}");
            for (i, a) in labels.iter().enumerate() {
                assert!(
                    inside(&a["box"], &got["chart"]),
                    "at {width} px, {a} is not inside the chart {}",
                    got["chart"]
                );
                for b in &labels[i + 1..] {
                    assert!(
                        !intersect(&a["box"], &b["box"]),
                        "at {width} px, {a} overlaps {b}"
                    );
                }
                for bar in bars {
                    assert!(
                        !intersect(&a["box"], bar),
                        "at {width} px, {a} overlaps the bar {bar}"
                    );
                }
            }
            if families == 4 {
                // The long names were wrapped, not cut.
                assert!(
                    labels.iter().any(|l| l["lines"].as_u64() > Some(1)),
                    "{got}"
                );
                let all: String = labels.iter().map(|l| l["text"].as_str().unwrap()).collect();
                for name in [
                    "manipulation_of_the_objects_on_the_kitchen_counter_by_a_mobile_robot_with_one_arm",
                    "im_success_feedback_with_adversarial_disturbances_switched_on",
                    "WWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWW",
                ] {
                    assert!(all.contains(name), "{name} is not whole in the chart");
                }
            }
        }
    }
}

/// The episode list as the script leaves it after `steps` (JS statements
/// on `d`; `type(text)` types into the search box, `click(header)` clicks
/// a column's header): each row shown, in order, as [task, seed, outcome,
/// steps], with the counts above the table.
fn after(profile: &Path, page: &Path, steps: &str) -> Json {
    let script = format!(
        "var type = function (text) {{
           var s = d.getElementById('search'); s.focus(); s.value = '';
           for (var i = 0; i < text.length; i++) {{
             s.value += text[i];
             s.dispatchEvent(new w.InputEvent('input', {{ bubbles: true, data: text[i], inputType: 'insertText' }}));
           }}
         }};
         var click = function (name) {{
           var th = Array.prototype.find.call(d.querySelectorAll('#episodes thead th'),
             function (th) {{ return th.textContent.trim() === name; }});
           th.querySelector('button').click();
           return th.getAttribute('aria-sort');
         }};
         var sorted = [];
         {steps}
         return {{
           sorted: sorted,
           shown: d.getElementById('shown-count').textContent,
           hash: w.location.hash,
           rows: Array.prototype.filter.call(d.querySelectorAll('tr.episode'), function (r) {{ return !r.hidden; }})
             .map(function (r) {{ return [r.cells[0].textContent.trim(), +r.cells[2].getAttribute('data-sort'),
               r.cells[3].textContent.trim(), +r.cells[6].textContent]; }})
         }};"
    );
    probe(profile, page, "", 1400, &script)
}

#[test]
fn the_episode_list_searches_as_you_type_and_sorts_by_a_clicked_header() {
    let dir = tmp("report-search");
    let profile = dir.join("profile");
    let run = dir.join("sim");
    eval("specs/suites/sim_paper.yaml", &run, &["--episodes", "2"]);
    let site = dir.join("site");
    report(&run, &site, None);
    let list = site.join("episodes.html");
    let all = after(&profile, &list, "");
    let rows = all["rows"].as_array().unwrap();
    assert_eq!(rows.len(), transcripts(&run));

    // One word: the rows that have it, and only those.
    let got = after(&profile, &list, "type('matching_bowls');");
    let shown = got["rows"].as_array().unwrap();
    assert_eq!(shown.len(), 6, "{got}");
    assert!(shown.iter().all(|r| r[0] == "matching_bowls"), "{got}");
    assert_eq!(got["shown"], "6");
    assert_eq!(got["hash"], "#q=matching_bowls");
    // Every word must be in the row, in any case and any order.
    let got = after(&profile, &list, "type('FAILURE   stack_blocks');");
    let shown = got["rows"].as_array().unwrap();
    let expected = rows
        .iter()
        .filter(|r| r[0] == "stack_blocks" && r[2] == "failure")
        .count();
    assert!(expected > 0 && shown.len() == expected, "{got}");
    assert!(
        shown
            .iter()
            .all(|r| r[0] == "stack_blocks" && r[2] == "failure")
    );
    // A word in the why column, and a search nothing has.
    let got = after(&profile, &list, "type('stacked(blocks)');");
    assert!(
        got["rows"]
            .as_array()
            .unwrap()
            .iter()
            .all(|r| r[2] == "failure"),
        "{got}"
    );
    let got = after(&profile, &list, "type('no such episode');");
    assert_eq!(got["rows"].as_array().unwrap().len(), 0, "{got}");
    assert_eq!(got["shown"], "0");
    // The search from a link.
    let linked = dom(&profile, &list, "#q=matching_bowls");
    let shown = linked
        .select(&sel("tr.episode"))
        .filter(|r| r.value().attr("hidden").is_none())
        .count();
    assert_eq!(shown, 6);

    // A click on a header sorts by it, a second click the other way.
    let steps = |got: &Json| -> Vec<u64> {
        got["rows"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r[3].as_u64().unwrap())
            .collect()
    };
    let got = after(&profile, &list, "sorted.push(click('steps'));");
    assert_eq!(got["sorted"][0], "ascending");
    let up = steps(&got);
    assert!(up.windows(2).all(|p| p[0] <= p[1]), "{up:?}");
    assert!(up.first() < up.last(), "every episode took {up:?} steps");
    let got = after(
        &profile,
        &list,
        "click('steps'); sorted.push(click('steps'));",
    );
    assert_eq!(got["sorted"][0], "descending");
    let down = steps(&got);
    assert!(down.windows(2).all(|p| p[0] >= p[1]), "{down:?}");
    // Text as text, numbers as numbers (seed 10 after seed 9), and a sort
    // keeps the search.
    let got = after(
        &profile,
        &list,
        "click('seed'); sorted.push(click('task'));",
    );
    let tasks: Vec<&str> = got["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r[0].as_str().unwrap())
        .collect();
    let mut expected = tasks.clone();
    expected.sort();
    assert_eq!(tasks, expected);
    let got = after(&profile, &list, "type('pick_and_place'); click('seed');");
    let seeds: Vec<u64> = got["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r[1].as_u64().unwrap())
        .collect();
    assert_eq!(seeds, [0, 0, 0, 1, 1, 1], "{got}");
}

#[test]
fn the_readme_screenshots_at_1400_and_400_px_show_no_path_of_this_machine() {
    let dir = tmp("report-shots");
    let profile = dir.join("profile");
    let run = dir.join("sim");
    eval("specs/suites/sim_paper.yaml", &run, &["--episodes", "2"]);
    let site = dir.join("site");
    // The report as a user makes it: pictures of the failures only.
    let o = monologue(&[
        "report",
        run.to_str().unwrap(),
        "--out",
        site.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let index = site.join("index.html");
    let episode = site.join("episodes/object/stack_blocks/seed-0000.html");
    let project = Path::new(env!("CARGO_MANIFEST_DIR"))
        .canonicalize()
        .unwrap();
    // The temp and project directories, also as a relative path would
    // name them (`../../work/monologue/specs/...`), and the home directory.
    let mut machine: Vec<String> = [dir.clone(), dir.canonicalize().unwrap(), project]
        .iter()
        .map(|p| p.display().to_string().trim_start_matches('/').to_string())
        .collect();
    if let Some(home) = std::env::var_os("HOME").filter(|h| h.len() > 1) {
        machine.push(format!("{}/", home.to_string_lossy()));
    }
    for page in [&index, &episode] {
        let seen = text(dom(&profile, page, "").select(&sel("body")).next().unwrap());
        for path in &machine {
            assert!(
                !seen.contains(path.as_str()),
                "{} shows {path}",
                page.display()
            );
        }
    }
    let shots = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/report-screenshots");
    std::fs::create_dir_all(&shots).unwrap();
    for (page, name, width, height) in [
        (&index, "index-1400.png", 1400, 1200),
        (&index, "index-400.png", 400, 1400),
        (&episode, "episode-1400.png", 1400, 1500),
        (&episode, "episode-400.png", 400, 1400),
    ] {
        let png = shots.join(name);
        screenshot(&profile, page, &png, width, height);
        let shot = tiny_skia::Pixmap::load_png(&png).unwrap();
        assert_eq!((shot.width(), shot.height()), (width, height), "{name}");
    }
}
