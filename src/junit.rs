//! JUnit XML for CI systems (`--junit FILE`): `check` as one test case per
//! spec file, `snap` as one per snapshot, `eval` as one per episode. A
//! failed episode is a `<failure>`, an error episode an `<error>`, so a CI
//! page shows the three classes apart, as the summary does.

use crate::compile::CheckReport;
use crate::error::{Error, Result};
use crate::record::{OutcomeClass, Transcript};
use crate::snap::SnapReport;
use quick_junit::{NonSuccessKind, Report, TestCase, TestCaseStatus, TestSuite};
use std::path::Path;
use std::time::Duration;

fn xml(report: &Report) -> Result<String> {
    report
        .to_string()
        .map_err(|e| Error::run(format!("writing JUnit XML: {e}")))
}

fn failing(kind: NonSuccessKind, message: &str, description: &str) -> TestCaseStatus {
    let mut status = TestCaseStatus::non_success(kind);
    status.set_message(message);
    status.set_description(description);
    status
}

/// `check`: a test case per spec file, failed with its diagnostics.
pub fn of_check(report: &CheckReport) -> Result<String> {
    let mut suite = TestSuite::new("check");
    for f in &report.files {
        let status = if f.errors.is_empty() {
            TestCaseStatus::success()
        } else {
            let text: Vec<String> = f.errors.iter().map(|d| d.to_string()).collect();
            let first = f.errors[0].message.clone();
            failing(NonSuccessKind::Failure, &first, &text.join("\n\n"))
        };
        let mut case = TestCase::new(f.path.as_str(), status);
        case.set_classname("check");
        suite.add_test_case(case);
    }
    let mut r = Report::new("monologue check");
    r.add_test_suite(suite);
    xml(&r)
}

/// `snap`: a test case per snapshot; a difference or an orphan is a
/// failure, a file that could not be read or a spec that did not compile
/// an error.
pub fn of_snap(report: &SnapReport) -> Result<String> {
    let mut suite = TestSuite::new("snap");
    let mut add = |name: &str, status: TestCaseStatus| {
        let mut case = TestCase::new(name, status);
        case.set_classname("snap");
        suite.add_test_case(case);
    };
    for f in &report.same_files {
        add(f, TestCaseStatus::success());
    }
    for d in &report.different {
        let what = if d.new { "new" } else { "changed" };
        let message = format!("{what}: {} ({})", d.task, d.artefact.name());
        add(&d.path, failing(NonSuccessKind::Failure, &message, &d.diff));
    }
    for o in &report.orphaned {
        add(
            o,
            failing(
                NonSuccessKind::Failure,
                "orphaned: its task no longer exists",
                "",
            ),
        );
    }
    for (p, why) in &report.problems {
        add(p, failing(NonSuccessKind::Error, why, why));
    }
    let mut r = Report::new("monologue snap");
    r.add_test_suite(suite);
    xml(&r)
}

/// `eval`: a test suite per variant, a test case per episode recorded in
/// the run directory `dir` (class name the task, name the seed).
pub fn of_run(dir: &Path) -> Result<String> {
    let mut suites: Vec<TestSuite> = vec![];
    for f in crate::record::transcript_files(dir)? {
        let rel = f.strip_prefix(dir).unwrap_or(&f);
        let parts: Vec<String> = rel
            .iter()
            .map(|c| c.to_string_lossy().into_owned())
            .collect();
        // OUT/VARIANT/TASK/seed-N.jsonl
        let (variant, task) = match parts.as_slice() {
            [v, t, _] => (v.clone(), t.clone()),
            _ => ("run".to_string(), String::new()),
        };
        let name = rel.display().to_string();
        let (status, ms) = match Transcript::read(&f) {
            Err(e) => (
                failing(
                    NonSuccessKind::Error,
                    "unreadable transcript",
                    &e.to_string(),
                ),
                0.0,
            ),
            Ok(t) => match &t.outcome {
                None => (
                    failing(
                        NonSuccessKind::Error,
                        "no outcome: the episode did not finish",
                        "",
                    ),
                    0.0,
                ),
                Some(o) => {
                    let why = format!(
                        "{} after {} steps ({})",
                        o.class().name(),
                        o.steps,
                        o.reason.name()
                    );
                    let detail = o.detail.clone().unwrap_or_default();
                    let status = match o.class() {
                        OutcomeClass::Success => TestCaseStatus::success(),
                        OutcomeClass::Failure => failing(NonSuccessKind::Failure, &why, &detail),
                        OutcomeClass::Error => failing(NonSuccessKind::Error, &why, &detail),
                    };
                    (status, o.wall_ms)
                }
            },
        };
        let mut case = TestCase::new(name, status);
        case.set_classname(task);
        case.set_time(Duration::from_secs_f64((ms / 1000.0).max(0.0)));
        match suites.iter_mut().find(|s| s.name.as_str() == variant) {
            Some(s) => {
                s.add_test_case(case);
            }
            None => {
                let mut s = TestSuite::new(variant);
                s.add_test_case(case);
                suites.push(s);
            }
        };
    }
    let mut r = Report::new("monologue eval");
    r.add_test_suites(suites);
    xml(&r)
}
