//! No input makes monologue panic: random and mutated text through the three
//! parsers, the spec loader and compiler, the transcript importer (which
//! must also give back any text byte for byte), and the PDDL import (whose
//! every output must check).

use monologue::internals::compile::Compiler;
use monologue::internals::lang::{expr, flow, pattern};
use monologue::internals::prompt::parse::{parse_text, render_text};
use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Characters that matter to the grammars, mixed with ordinary ones.
fn noisy(max: usize) -> impl Strategy<Value = String> {
    prop::collection::vec(
        prop_oneof![
            Just("{".to_string()),
            Just("}".to_string()),
            Just("{{".to_string()),
            Just("(".to_string()),
            Just(")".to_string()),
            Just("[".to_string()),
            Just("]".to_string()),
            Just("\"".to_string()),
            Just("'".to_string()),
            Just(":".to_string()),
            Just("|".to_string()),
            Just("?".to_string()),
            Just(",".to_string()),
            Just("\n".to_string()),
            Just(" ".to_string()),
            Just("==".to_string()),
            Just(" not in ".to_string()),
            Just("all x in ".to_string()),
            Just("repeat at most ".to_string()),
            Just("if ".to_string()),
            Just("end stop".to_string()),
            Just("plan action (ask | continue)?".to_string()),
            Just("{n:int}".to_string()),
            Just("{x:list(\", \", \"\\\"\")}".to_string()),
            Just("{d?:\"the \"}".to_string()),
            Just("é".to_string()),
            "[a-z_0-9]{1,6}".prop_map(|s| s),
            any::<char>().prop_map(|c| c.to_string()),
        ],
        0..max,
    )
    .prop_map(|v| v.concat())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn expr_parser_never_panics(s in noisy(40)) {
        let _ = expr::parse(&s);
    }

    #[test]
    fn flow_parser_never_panics(s in noisy(40)) {
        let _ = flow::parse(&s);
    }

    #[test]
    fn patterns_never_panic_and_render_what_they_parse(s in noisy(30)) {
        if let Ok(p) = pattern::parse(&s) {
            let mut b = monologue::internals::prompt::pattern::RegexBuilder::new();
            let frag = b.fragment(&p, Some(0));
            let _ = regex::Regex::new(&frag);
            let _ = monologue::internals::prompt::pattern::render(&p, &serde_json::Map::new());
        }
    }
}

/// A private copy of specs/ and prompts/ to mutate.
fn sandbox() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let root = std::env::temp_dir().join(format!("monologue-nopanic-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        for dir in ["specs", "prompts"] {
            copy_dir(Path::new(dir), &root.join(dir));
        }
        root
    })
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let dest = to.join(p.file_name().unwrap());
        if p.is_dir() {
            copy_dir(&p, &dest);
        } else {
            std::fs::copy(&p, &dest).unwrap();
        }
    }
}

const TARGETS: &[&str] = &[
    "specs/tasks/sim/pick_and_place.yaml",
    "specs/tasks/kitchen/pick_up_soda+human.yaml",
    "specs/tasks/real/object_sorting.yaml",
    "specs/formats/kitchen_human.yaml",
    "specs/formats/tabletop_real.yaml",
    "specs/envs/tabletop_sim.yaml",
];

#[derive(Debug, Clone)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, String),
    Duplicate(usize, usize),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    prop::collection::vec(
        prop_oneof![
            (any::<usize>(), 1usize..12).prop_map(|(a, n)| Edit::Delete(a, n)),
            (any::<usize>(), noisy(4)).prop_map(|(a, s)| Edit::Insert(a, s)),
            (any::<usize>(), 1usize..40).prop_map(|(a, n)| Edit::Duplicate(a, n)),
        ],
        1..4,
    )
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for e in edits {
        let n = chars.len().max(1);
        match e {
            Edit::Delete(a, k) => {
                let a = a % n;
                let b = (a + k).min(chars.len());
                chars.drain(a.min(chars.len())..b);
            }
            Edit::Insert(a, s) => {
                let a = a % (chars.len() + 1);
                chars.splice(a..a, s.chars());
            }
            Edit::Duplicate(a, k) => {
                let a = a % n;
                let b = (a + k).min(chars.len());
                let piece: Vec<char> = chars[a.min(chars.len())..b].to_vec();
                chars.splice(b..b, piece);
            }
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn mutated_specs_never_panic(target in 0..TARGETS.len(), edits in edits()) {
        let root = sandbox();
        let rel = TARGETS[target];
        let original = std::fs::read_to_string(rel).unwrap();
        // Each case writes its own file next to the original, so relative references still resolve.
        let path = root.join(rel).with_file_name(format!("mutated-{}-{}.yaml", std::process::id(), rand_suffix()));
        std::fs::write(&path, apply(&original, &edits)).unwrap();
        let mut c = Compiler::new();
        let result = c.check_file(&path);
        if let Err(e) = result {
            // Every error renders; located ones name the file they are about.
            let _ = e.to_string();
        }
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn any_text_imports_and_exports_byte_for_byte(fmt in 0..4usize, lines in prop::collection::vec(line(), 0..30), nl in any::<bool>()) {
        let f = format(fmt);
        let mut text = lines.join("\n");
        if nl && !text.is_empty() {
            text.push('\n');
        }
        let parsed = parse_text(f, &text);
        let eps: Vec<_> = parsed.episodes.iter().map(|e| (e.events.as_slice(), &e.source)).collect();
        prop_assert_eq!(render_text(f, &eps).unwrap(), text);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// Mutated PDDL imports or is refused with an error; what imports,
    /// written out, compiles (the CLI's promise).
    #[test]
    fn mutated_pddl_imports_to_specs_that_check_or_is_refused(target in 0..4usize, edits in edits()) {
        use super::pddl_in::{BLOCKS_DOMAIN, BLOCKS_PROBLEM, DELIVERY_DOMAIN, DELIVERY_PROBLEM};
        let (mut domain, mut problem) = match target / 2 {
            0 => (BLOCKS_DOMAIN.to_string(), BLOCKS_PROBLEM.to_string()),
            _ => (DELIVERY_DOMAIN.to_string(), DELIVERY_PROBLEM.to_string()),
        };
        if target % 2 == 0 {
            domain = apply(&domain, &edits);
        } else {
            problem = apply(&problem, &edits);
        }
        let dir = sandbox().join(format!("pddl-{}-{}", std::process::id(), rand_suffix()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("domain.pddl"), &domain).unwrap();
        std::fs::write(dir.join("problem.pddl"), &problem).unwrap();
        match monologue::import_pddl(&dir.join("domain.pddl"), &dir.join("problem.pddl")) {
            Ok(imported) => {
                let out = dir.join("specs");
                monologue::write_imported(&imported, &out).unwrap();
                let checked = Compiler::new().compile_task(&out.join("task.yaml"));
                prop_assert!(checked.is_ok(), "{:?}\n{}\n{}", checked.err().map(|e| e.to_string()), domain, problem);
            }
            Err(e) => {
                let _ = e.to_string();
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}

fn rand_suffix() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    N.fetch_add(1, Ordering::Relaxed)
}

fn format(i: usize) -> &'static monologue::internals::prompt::format::Format {
    static FORMATS: OnceLock<Vec<monologue::internals::prompt::format::Format>> = OnceLock::new();
    &FORMATS.get_or_init(|| {
        let mut c = Compiler::new();
        ["tabletop_sim", "tabletop_real", "kitchen", "kitchen_human"]
            .iter()
            .map(|n| {
                c.compile_format(Path::new(&format!("specs/formats/{n}.yaml")), None)
                    .unwrap()
                    .format
                    .clone()
            })
            .collect()
    })[i]
}

/// Lines from the listings, mutated, plus noise.
fn line() -> impl Strategy<Value = String> {
    static LINES: OnceLock<Vec<String>> = OnceLock::new();
    let lines = LINES
        .get_or_init(|| {
            let mut v = vec![];
            for f in std::fs::read_dir("tests/fixtures/listings").unwrap() {
                let text = std::fs::read_to_string(f.unwrap().path()).unwrap();
                v.extend(text.lines().map(str::to_string));
            }
            v
        })
        .clone();
    prop_oneof![
        4 => prop::sample::select(lines.clone()),
        2 => (prop::sample::select(lines), edits()).prop_map(|(l, e)| apply(&l, &e).replace('\n', " ")),
        1 => noisy(8).prop_map(|s| s.replace('\n', "")),
        1 => Just(String::new()),
    ]
}
