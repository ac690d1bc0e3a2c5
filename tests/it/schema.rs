//! `monologue schema` as an editor would use it: every shipped spec file
//! validates against the schema of its kind, files with `extends:` (and
//! `!remove`) as partial files, and the schema still refuses what `check`
//! refuses for shape: unknown keys, wrong types, a missing required key in a
//! file that extends nothing.

use monologue::internals::source::Sources;
use monologue::internals::spec::de::from_node;
use monologue::internals::spec::types::SpecKind;
use monologue::internals::spec::yaml::{Node, NodeValue, parse};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// A YAML file as the JSON a YAML-reading editor sees (`!remove` is null).
fn json_of(path: &Path) -> Value {
    let mut sources = Sources::new();
    let id = sources.add(path, std::fs::read_to_string(path).unwrap());
    let node = parse(&sources, id).unwrap();
    to_json(&node)
}

fn to_json(n: &Node) -> Value {
    match &n.value {
        NodeValue::Remove => Value::Null,
        NodeValue::Seq(items) => Value::Array(items.iter().map(to_json).collect()),
        NodeValue::Map(entries) => Value::Object(
            entries
                .iter()
                .map(|(k, v)| (k.as_str().unwrap_or_default().to_string(), to_json(v)))
                .collect(),
        ),
        NodeValue::Scalar(_) => from_node::<Value>(n).unwrap(),
    }
}

fn validator(kind: &str) -> jsonschema::Validator {
    let kind = SpecKind::ALL
        .into_iter()
        .find(|k| k.name() == kind)
        .unwrap();
    let schema = monologue::internals::spec::schema(Some(kind));
    jsonschema::validator_for(&schema).unwrap()
}

fn yaml_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            yaml_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "yaml") {
            out.push(p);
        }
    }
}

#[test]
fn every_shipped_spec_validates_against_its_kind() {
    let mut files = vec![];
    yaml_files(Path::new("specs"), &mut files);
    yaml_files(Path::new("tests/fixtures/react"), &mut files);
    yaml_files(Path::new("tests/fixtures/extends"), &mut files);
    files.sort();
    let (mut partial, mut whole) = (0, 0);
    for f in &files {
        let kind = f.components().find_map(|c| match c.as_os_str().to_str() {
            Some("envs") => Some("env"),
            Some("formats") => Some("format"),
            Some("tasks") => Some("task"),
            Some("planners") => Some("planner"),
            Some("suites") => Some("suite"),
            _ => None,
        });
        let doc = json_of(f);
        let kind = doc["kind"]
            .as_str()
            .or(kind)
            .unwrap_or_else(|| panic!("{}", f.display()));
        let v = validator(kind);
        let errors: Vec<String> = v
            .iter_errors(&doc)
            .map(|e| format!("{} at {}", e, e.instance_path()))
            .collect();
        assert!(errors.is_empty(), "{}: {errors:#?}", f.display());
        if doc.get("extends").is_some() {
            partial += 1;
        } else {
            whole += 1;
        }
    }
    assert!(
        partial >= 20 && whole >= 30,
        "partial {partial}, whole {whole}"
    );
}

#[test]
fn partial_files_may_leave_out_what_their_base_has_but_not_misspell_it() {
    let task = validator("task");
    // Extending: only the changed keys, at any depth.
    let variant = json!({"extends": "./base.yaml", "name": "v", "scene": {"draw": {"blocks": "sample(of_kind('block'), 2)"}}});
    assert!(task.is_valid(&variant));
    assert!(task.is_valid(&json!({"extends": "./base.yaml"})));
    // Not extending: the required keys are required.
    assert!(!task.is_valid(&json!({"name": "v"})));
    // Either way, unknown keys and wrong types are refused.
    assert!(!task.is_valid(&json!({"extends": "./base.yaml", "gaol": "x"})));
    assert!(!task.is_valid(&json!({"extends": "./base.yaml", "max_steps": "many"})));
    let env = validator("env");
    // `!remove` (null) takes a key out of the base.
    let narrowed =
        json!({"extends": "./tabletop_sim.yaml", "vocabulary": {"colors": {"pink": null}}});
    assert!(env.is_valid(&narrowed));
    assert!(!env.is_valid(&json!({"name": "e", "vocabulary": {"colors": {"pink": null}}})));
}
