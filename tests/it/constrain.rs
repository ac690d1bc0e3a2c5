//! The languages of a planner's next line agree with the format: lines
//! drawn at random from the GBNF grammar (read back from its text by a
//! small GBNF interpreter here), from the regex and from the choice list
//! parse with the task's format into the expected kind and form; every
//! line the format renders for a valid action is accepted by each of them;
//! objects drawn from the JSON Schema render to lines of the form they name.

use monologue::internals::env::Action;
use monologue::internals::prompt::format::Matcher;
use monologue::internals::spec::types::ArgType;
use monologue::{CompiledTask, Compiler, Line, first_line};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use regex::Regex;
use serde_json::{Value as Json, json};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

const SAMPLES: usize = 150;

/// Every shipped task whose env runs in-process (process envs have their
/// own test, which needs their interpreter).
fn tasks() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/tasks");
    let mut out = vec![];
    for family in ["kitchen", "sim", "real"] {
        let mut files: Vec<PathBuf> = std::fs::read_dir(root.join(family))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
            .collect();
        files.sort();
        out.extend(files);
    }
    assert!(out.len() > 10, "found only {} tasks", out.len());
    out
}

/// Which form of the line's kind a text is, by the format's own matcher
/// (`None`: it does not parse as the planned kind).
fn parsed_form(task: &CompiledTask, line: &Line, text: &str) -> Option<usize> {
    let fmt = &task.format.format;
    let body = text.strip_prefix(line.join.as_str())?;
    thread_local! {
        static MATCHERS: std::cell::RefCell<HashMap<String, Matcher>> = Default::default();
    }
    let key = format!("{}|{}|{:?}", task.path.display(), line.kind, line.groups);
    let m = MATCHERS.with(|c| {
        c.borrow_mut()
            .entry(key)
            .or_insert_with(|| fmt.plan_matcher(line.kind, &line.groups).unwrap())
            .clone()
    });
    let (found, _) = m.matches(body)?;
    let first = found.into_iter().find(|m| m.owner == 0)?;
    (first.kind == line.kind).then_some(first.form)
}

/// The form a text was drawn from: the first whose own regex (with the
/// join and the suffixes) matches the whole text, as alternation picks it.
fn expected_form(line: &Line, text: &str) -> Option<usize> {
    thread_local! {
        static CACHE: std::cell::RefCell<HashMap<String, Vec<Regex>>> = Default::default();
    }
    CACHE.with(|c| {
        let mut c = c.borrow_mut();
        let per_form = c.entry(line.regex()).or_insert_with(|| {
            (0..line.forms.len())
                .map(|i| {
                    let mut only = line.clone();
                    only.forms = vec![line.forms[i].clone()];
                    Regex::new(&only.regex()).unwrap()
                })
                .collect()
        });
        per_form.iter().position(|r| r.is_match(text))
    })
}

fn assert_parses(task: &CompiledTask, line: &Line, text: &str, from: &str) {
    let want = expected_form(line, text)
        .unwrap_or_else(|| panic!("{from} produced {text:?}, which no form of the line matches"));
    let got = parsed_form(task, line, text);
    assert_eq!(
        got,
        Some(want),
        "{}: {from} line {text:?} should parse as form `{}`",
        task.path.display(),
        line.forms[want].name
    );
}

#[test]
fn random_lines_of_every_language_parse_as_the_planned_form() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut lines_checked = 0;
    for path in tasks() {
        let task = Compiler::new().compile_task(&path).unwrap();
        for seed in 0..2 {
            let line = first_line(&task, seed).unwrap();
            let grammar = Gbnf::parse(&line.gbnf());
            let regex = Regex::new(&line.regex()).unwrap();
            for _ in 0..SAMPLES {
                let text = grammar.sample(&mut rng);
                assert!(
                    regex.is_match(&text),
                    "{text:?} from the grammar is not matched by the regex"
                );
                assert_parses(&task, &line, &text, "the GBNF grammar");
                lines_checked += 1;
            }
            let body = line.regex();
            let unanchored = &body[1..body.len() - 1];
            let strategy = proptest::string::string_regex(unanchored).unwrap();
            let mut runner = TestRunner::new_with_rng(
                Config::default(),
                TestRng::from_seed(RngAlgorithm::ChaCha, &[seed as u8; 32]),
            );
            for _ in 0..SAMPLES {
                let text = strategy.new_tree(&mut runner).unwrap().current();
                if text.contains('\n') {
                    continue;
                }
                assert!(
                    grammar.accepts(&text),
                    "{text:?} from the regex is refused by the grammar"
                );
                assert_parses(&task, &line, &text, "the regex");
                lines_checked += 1;
            }
            if let Some(choices) = line.choices() {
                for text in &choices {
                    assert!(
                        grammar.accepts(text),
                        "choice {text:?} is refused by the grammar"
                    );
                    assert_parses(&task, &line, text, "the choice list");
                    lines_checked += 1;
                }
            }
        }
    }
    assert!(lines_checked > 5_000, "only {lines_checked} lines checked");
}

/// Every line the format writes for an action of the env's skills with the
/// step's values, as SayCan's candidates are made.
fn action_lines(task: &CompiledTask, line: &Line) -> Vec<String> {
    let fmt = &task.format.format;
    let mut out = vec![];
    for (skill, args) in &task.env.spec.skills {
        if !fmt.kinds[line.kind].forms.iter().any(|f| &f.skill == skill) {
            continue;
        }
        let mut combos: Vec<Vec<(String, String)>> = vec![vec![]];
        for (arg, ty) in args {
            let values = line.vocab.values_of(ty).unwrap_or_default();
            if matches!(ty.ty, ArgType::Str | ArgType::Int) {
                combos.clear();
            }
            combos = combos
                .into_iter()
                .flat_map(|c| {
                    values.iter().map(move |v| {
                        let mut c = c.clone();
                        c.push((arg.clone(), v.clone()));
                        c
                    })
                })
                .collect();
        }
        for args in combos {
            let a = Action {
                skill: skill.clone(),
                args: args.into_iter().collect(),
            };
            if let Some(text) = task.action_text(line.kind, &line.groups, &a) {
                out.push(text);
            }
        }
    }
    out
}

#[test]
fn every_line_the_format_writes_for_a_valid_action_is_accepted() {
    let mut checked = 0;
    for path in tasks() {
        let task = Compiler::new().compile_task(&path).unwrap();
        let line = first_line(&task, 0).unwrap();
        if task.format.format.roles.action != Some(line.kind) {
            continue;
        }
        let grammar = Gbnf::parse(&line.gbnf());
        let regex = Regex::new(&line.regex()).unwrap();
        let choices = line.choices();
        let lines = action_lines(&task, &line);
        assert!(!lines.is_empty(), "{}: no action lines", path.display());
        for text in lines {
            assert!(
                regex.is_match(&text),
                "{}: the regex refuses {text:?}",
                path.display()
            );
            assert!(
                grammar.accepts(&text),
                "{}: the grammar refuses {text:?}",
                path.display()
            );
            if let Some(c) = &choices {
                assert!(
                    c.contains(&text),
                    "{}: {text:?} is not a choice",
                    path.display()
                );
            }
            assert!(parsed_form(&task, &line, &text).is_some());
            checked += 1;
        }
    }
    assert!(checked > 500, "only {checked} action lines checked");
}

/// A skill argument typed by a kind (the warehouse's `lift: {pallet:
/// pallet}`) takes only objects of that kind in every language of the
/// line: a crate in the scene is offered to `drive`'s neighbours nowhere,
/// and every pallet in the scene is offered to `lift`.
#[test]
fn an_argument_typed_by_a_kind_offers_only_objects_of_that_kind() {
    let path = Path::new("tests/fixtures/forklift/tasks/clear_dock.yaml");
    let task = Compiler::new().compile_task(path).unwrap();
    for seed in 0..6 {
        let scene = task.scene(seed).unwrap();
        let kind_of = |o: &String| task.env.vocab.objects[o].kind.clone().unwrap();
        let crates: Vec<&String> = scene
            .objects
            .iter()
            .filter(|o| kind_of(o) == "crate")
            .collect();
        let pallets: Vec<&String> = scene
            .objects
            .iter()
            .filter(|o| kind_of(o) == "pallet")
            .collect();
        assert!(
            !crates.is_empty() && !pallets.is_empty(),
            "seed {seed}: {scene:?}"
        );
        let line = first_line(&task, seed).unwrap();
        let gbnf = line.gbnf();
        let regex = Regex::new(&line.regex()).unwrap();
        let grammar = Gbnf::parse(&gbnf);
        let choices = line.choices().unwrap();
        for c in &crates {
            for verb in ["lift", "lower"] {
                let text = format!(" {verb} the {c}");
                assert!(!choices.contains(&text), "seed {seed}: {text:?} offered");
                assert!(
                    !grammar.accepts(&text),
                    "seed {seed}: the grammar takes {text:?}"
                );
                assert!(
                    !regex.is_match(&text),
                    "seed {seed}: the regex takes {text:?}"
                );
            }
            assert!(!gbnf.contains(c.as_str()), "seed {seed}: {c} in\n{gbnf}");
        }
        for p in &pallets {
            let text = format!(" lift the {p}");
            assert!(choices.contains(&text), "seed {seed}: {text:?} not offered");
            assert!(
                grammar.accepts(&text),
                "seed {seed}: the grammar refuses {text:?}"
            );
        }
    }
}

#[test]
fn objects_of_the_json_schema_render_to_lines_of_their_form() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for path in tasks() {
        let task = Compiler::new().compile_task(&path).unwrap();
        let line = first_line(&task, 1).unwrap();
        let schema = line.json_schema();
        let branches = schema["properties"]["line"]["anyOf"].as_array().unwrap();
        assert_eq!(branches.len(), line.forms.len());
        for (i, branch) in branches.iter().enumerate() {
            for _ in 0..40 {
                let object = json!({"line": sample_json(branch, &mut rng)});
                let text = line.render_json(&task, &object).unwrap_or_else(|e| {
                    panic!("{}: {object} does not render: {e}", path.display())
                });
                assert!(
                    Regex::new(&line.regex()).unwrap().is_match(&text),
                    "{text:?}"
                );
                let got = parsed_form(&task, &line, &text).map(|f| &line.forms[f].name);
                let named = branch["properties"]["form"]["const"].as_str().unwrap();
                assert_eq!(named, line.forms[i].name);
                // The first form that parses it may be an earlier, more
                // general one only if that one's language covers the text.
                let want = expected_form(&line, &text).map(|f| &line.forms[f].name);
                assert_eq!(got, want, "{}: {text:?} from {object}", path.display());
            }
        }
        assert!(
            line.render_json(&task, &json!({"line": {"form": "no such form"}}))
                .is_err()
        );
        assert!(
            line.render_json(&task, &json!(["not", "an", "object"]))
                .is_err()
        );
    }
}

/// A value of a JSON Schema of the kinds `json_schema` writes.
fn sample_json(s: &Json, rng: &mut ChaCha8Rng) -> Json {
    if let Some(c) = s.get("const") {
        return c.clone();
    }
    if let Some(e) = s.get("enum").and_then(Json::as_array) {
        return e[rng.random_range(0..e.len())].clone();
    }
    match s["type"].as_str() {
        Some("object") => {
            let mut o = serde_json::Map::new();
            for (k, v) in s["properties"].as_object().unwrap() {
                o.insert(k.clone(), sample_json(v, rng));
            }
            Json::Object(o)
        }
        Some("boolean") => rng.random_bool(0.5).into(),
        Some("integer") => rng.random_range(-50..500).into(),
        Some("array") => (0..rng.random_range(1..4))
            .map(|_| sample_json(&s["items"], rng))
            .collect(),
        Some("string") => match s["pattern"].as_str() {
            Some(p) => from_regex(&p[1..p.len() - 1], rng).into(),
            None => random_text(rng).into(),
        },
        other => panic!("unexpected schema type {other:?} in {s}"),
    }
}

fn random_text(rng: &mut ChaCha8Rng) -> String {
    let alphabet = ['a', 'b', ' ', 'z', '.', 'é', '7'];
    let n = rng.random_range(1..8);
    (0..n)
        .map(|_| alphabet[rng.random_range(0..alphabet.len())])
        .collect()
}

/// A string matching a regex (without its anchors).
fn from_regex(re: &str, rng: &mut ChaCha8Rng) -> String {
    let strategy = proptest::string::string_regex(re).unwrap();
    let mut seed = [0u8; 32];
    rng.fill(&mut seed);
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &seed),
    );
    loop {
        let s = strategy.new_tree(&mut runner).unwrap().current();
        if !s.contains('\n') {
            return s;
        }
    }
}

#[test]
fn chat_turns_give_the_planners_lines_to_the_assistant() {
    let task = Compiler::new()
        .compile_task(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/tasks/kitchen/pick_up_soda.yaml"),
        )
        .unwrap();
    let prompt = monologue::first_prompt(&task, 0).unwrap();
    let turns = monologue::internals::planner::chat_turns(&task, &prompt);
    let assistant: Vec<&String> = turns
        .iter()
        .filter(|(r, _)| *r == "assistant")
        .map(|(_, c)| c)
        .collect();
    assert!(assistant.len() >= 5, "{turns:?}");
    assert!(
        assistant
            .iter()
            .all(|c| !c.contains('\n') && !c.starts_with(' ')),
        "{assistant:?}"
    );
    // Roles alternate, the first and the last are the user's, and the last ends with the cue.
    for w in turns.windows(2) {
        assert_ne!(w[0].0, w[1].0, "{turns:?}");
    }
    assert_eq!(turns.first().unwrap().0, "user");
    let (role, last) = turns.last().unwrap();
    assert_eq!(*role, "user");
    assert!(prompt.ends_with(last.as_str()), "{last:?}");
    // Everything said is in the prompt, in order.
    let mut at = 0;
    for (_, c) in &turns {
        let found = prompt[at..]
            .find(c.as_str())
            .unwrap_or_else(|| panic!("{c:?} not in the prompt after {at}"));
        at += found + c.len();
    }
}

/// A GBNF grammar of the subset `to_gbnf` writes: rules, literals, classes,
/// groups, `|`, `?`, `*`, `+`.
struct Gbnf {
    rules: HashMap<String, Node>,
}

#[derive(Clone, Debug)]
enum Node {
    Lit(String),
    Class {
        negated: bool,
        ranges: Vec<(char, char)>,
    },
    Ref(String),
    Seq(Vec<Node>),
    Alt(Vec<Node>),
    Repeat(Box<Node>, usize, Option<usize>),
}

impl Gbnf {
    fn parse(text: &str) -> Gbnf {
        let mut rules = HashMap::new();
        for l in text.lines().filter(|l| !l.trim().is_empty()) {
            let (name, body) = l
                .split_once(" ::= ")
                .unwrap_or_else(|| panic!("not a rule: {l}"));
            let chars: Vec<char> = body.chars().collect();
            let mut p = 0;
            let node = alt(&chars, &mut p);
            assert_eq!(p, chars.len(), "trailing text in {l}");
            rules.insert(name.to_string(), node);
        }
        assert!(rules.contains_key("root"), "no root rule in\n{text}");
        Gbnf { rules }
    }

    fn sample(&self, rng: &mut ChaCha8Rng) -> String {
        let mut out = String::new();
        self.generate(&self.rules["root"], rng, &mut out);
        out
    }

    fn generate(&self, n: &Node, rng: &mut ChaCha8Rng, out: &mut String) {
        match n {
            Node::Lit(s) => out.push_str(s),
            Node::Class {
                negated: false,
                ranges,
            } => {
                let (a, b) = ranges[rng.random_range(0..ranges.len())];
                out.push(char::from_u32(rng.random_range(a as u32..=b as u32)).unwrap_or(a));
            }
            Node::Class {
                negated: true,
                ranges,
            } => {
                let pool = ['a', 'Z', ' ', '.', '0', 'é', '\t', '-'];
                let ok: Vec<char> = pool
                    .into_iter()
                    .filter(|c| !ranges.iter().any(|(a, b)| a <= c && c <= b))
                    .collect();
                out.push(ok[rng.random_range(0..ok.len())]);
            }
            Node::Ref(r) => self.generate(&self.rules[r], rng, out),
            Node::Seq(items) => items.iter().for_each(|i| self.generate(i, rng, out)),
            Node::Alt(items) => self.generate(&items[rng.random_range(0..items.len())], rng, out),
            Node::Repeat(x, min, max) => {
                let n = rng.random_range(*min..=max.unwrap_or(min + 5));
                (0..n).for_each(|_| self.generate(x, rng, out));
            }
        }
    }

    fn accepts(&self, text: &str) -> bool {
        let chars: Vec<char> = text.chars().collect();
        self.ends(&self.rules["root"], &chars, 0)
            .contains(&chars.len())
    }

    /// Every position a match of `n` starting at `at` can end at.
    fn ends(&self, n: &Node, s: &[char], at: usize) -> Vec<usize> {
        let mut out = match n {
            Node::Lit(l) => {
                let l: Vec<char> = l.chars().collect();
                if s[at..].starts_with(&l) {
                    vec![at + l.len()]
                } else {
                    vec![]
                }
            }
            Node::Class { negated, ranges } => match s.get(at) {
                Some(c) if ranges.iter().any(|(a, b)| a <= c && c <= b) != *negated => vec![at + 1],
                _ => vec![],
            },
            Node::Ref(r) => self.ends(&self.rules[r], s, at),
            Node::Seq(items) => items.iter().fold(vec![at], |starts, i| {
                starts.iter().flat_map(|&p| self.ends(i, s, p)).collect()
            }),
            Node::Alt(items) => items.iter().flat_map(|i| self.ends(i, s, at)).collect(),
            Node::Repeat(x, min, max) => {
                let mut out = if *min == 0 { vec![at] } else { vec![] };
                let mut frontier = vec![at];
                for count in 1..=max.unwrap_or(s.len() + 1) {
                    frontier = frontier
                        .iter()
                        .flat_map(|&p| self.ends(x, s, p))
                        .filter(|&e| e > at)
                        .collect();
                    frontier.sort_unstable();
                    frontier.dedup();
                    if frontier.is_empty() {
                        break;
                    }
                    if count >= *min {
                        out.extend(&frontier);
                    }
                }
                out
            }
        };
        out.sort_unstable();
        out.dedup();
        out
    }
}

fn skip_ws(c: &[char], p: &mut usize) {
    while *p < c.len() && c[*p] == ' ' {
        *p += 1;
    }
}

fn alt(c: &[char], p: &mut usize) -> Node {
    let mut alts = vec![seq(c, p)];
    loop {
        skip_ws(c, p);
        if *p < c.len() && c[*p] == '|' {
            *p += 1;
            alts.push(seq(c, p));
        } else {
            break;
        }
    }
    if alts.len() == 1 {
        alts.pop().unwrap()
    } else {
        Node::Alt(alts)
    }
}

fn seq(c: &[char], p: &mut usize) -> Node {
    let mut items = vec![];
    loop {
        skip_ws(c, p);
        if *p >= c.len() || c[*p] == '|' || c[*p] == ')' {
            break;
        }
        let mut item = match c[*p] {
            '"' => Node::Lit(quoted(c, p)),
            '[' => class(c, p),
            '(' => {
                *p += 1;
                let inner = alt(c, p);
                skip_ws(c, p);
                assert_eq!(c.get(*p), Some(&')'));
                *p += 1;
                inner
            }
            _ => {
                let start = *p;
                while *p < c.len() && (c[*p].is_ascii_alphanumeric() || c[*p] == '-') {
                    *p += 1;
                }
                assert!(*p > start, "unexpected {:?} at {}", c[*p], *p);
                Node::Ref(c[start..*p].iter().collect())
            }
        };
        while *p < c.len() && matches!(c[*p], '?' | '*' | '+') {
            let (min, max) = match c[*p] {
                '?' => (0, Some(1)),
                '*' => (0, None),
                _ => (1, None),
            };
            item = Node::Repeat(Box::new(item), min, max);
            *p += 1;
        }
        items.push(item);
    }
    if items.len() == 1 {
        items.pop().unwrap()
    } else {
        Node::Seq(items)
    }
}

fn escaped(c: &[char], p: &mut usize) -> char {
    if c[*p] != '\\' {
        *p += 1;
        return c[*p - 1];
    }
    *p += 2;
    match c[*p - 1] {
        'n' => '\n',
        'r' => '\r',
        't' => '\t',
        x @ ('x' | 'u' | 'U') => {
            let n = match x {
                'x' => 2,
                'u' => 4,
                _ => 8,
            };
            let hex: String = c[*p..*p + n].iter().collect();
            *p += n;
            char::from_u32(u32::from_str_radix(&hex, 16).unwrap()).unwrap()
        }
        other => other,
    }
}

fn quoted(c: &[char], p: &mut usize) -> String {
    *p += 1;
    let mut s = String::new();
    while c[*p] != '"' {
        s.push(escaped(c, p));
    }
    *p += 1;
    s
}

fn class(c: &[char], p: &mut usize) -> Node {
    *p += 1;
    let negated = c[*p] == '^';
    if negated {
        *p += 1;
    }
    let mut ranges = vec![];
    while c[*p] != ']' {
        let a = escaped(c, p);
        let b = if c[*p] == '-' && c[*p + 1] != ']' {
            *p += 1;
            escaped(c, p)
        } else {
            a
        };
        ranges.push((a, b));
    }
    *p += 1;
    Node::Class { negated, ranges }
}
