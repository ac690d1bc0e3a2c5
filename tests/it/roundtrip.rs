//! Import then export reproduces transcripts byte for byte, from the typed
//! events alone; imported events are typed.

use monologue::internals::compile::Compiler;
use monologue::internals::prompt::format::Format;
use monologue::internals::prompt::parse::{parse_text, render_text};
use monologue::internals::record::Transcript;
use serde_json::{Value, json};
use std::path::Path;

const CASES: &[(&str, &str)] = &[
    (
        "tests/fixtures/listings/listing1_sim_tabletop.txt",
        "tabletop_sim",
    ),
    (
        "tests/fixtures/listings/listing2_real_tabletop.txt",
        "tabletop_real",
    ),
    ("tests/fixtures/listings/listing3_kitchen.txt", "kitchen"),
    (
        "tests/fixtures/listings/listing4_kitchen_human.txt",
        "kitchen_human",
    ),
    (
        "tests/fixtures/transcripts/kitchen_variations.txt",
        "kitchen",
    ),
    (
        "tests/fixtures/transcripts/kitchen_human_variations.txt",
        "kitchen_human",
    ),
    (
        "tests/fixtures/transcripts/tabletop_sim_variations.txt",
        "tabletop_sim",
    ),
    (
        "tests/fixtures/transcripts/tabletop_real_variations.txt",
        "tabletop_real",
    ),
];

fn format(name: &str) -> Format {
    let mut c = Compiler::new();
    c.compile_format(Path::new(&format!("specs/formats/{name}.yaml")), None)
        .unwrap()
        .format
        .clone()
}

fn tmpdir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("monologue-roundtrip-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Deletes every `text` field of every event in the JSONL files of a directory.
fn strip_text(dir: &Path) {
    for f in monologue::internals::record::transcript_files(dir).unwrap() {
        let body = std::fs::read_to_string(&f).unwrap();
        let mut out = String::new();
        for line in body.lines() {
            let mut v: Value = serde_json::from_str(line).unwrap();
            if let Some(o) = v.as_object_mut() {
                o.remove("text");
            }
            out.push_str(&v.to_string());
            out.push('\n');
        }
        std::fs::write(&f, out).unwrap();
    }
}

#[test]
fn import_export_is_byte_for_byte_even_without_text_fields() {
    for (i, (file, fmt)) in CASES.iter().enumerate() {
        let f = format(fmt);
        let dir = tmpdir(&format!("{i}"));
        let report =
            monologue::internals::transcript::import(&f, Path::new(file), &dir, false).unwrap();
        assert!(!report.files.is_empty(), "{file}: no episodes");
        let original = std::fs::read_to_string(file).unwrap();
        assert_eq!(
            monologue::internals::transcript::export(&f, &dir)
                .unwrap()
                .text,
            original,
            "{file}: export differs"
        );
        for t in &report.files {
            let t = Transcript::read(t).unwrap();
            for e in &t.events {
                assert_eq!(
                    f.event_text(e).unwrap(),
                    e.text,
                    "{file}: recorded text differs from rendering"
                );
            }
        }
        strip_text(&dir);
        assert_eq!(
            monologue::internals::transcript::export(&f, &dir)
                .unwrap()
                .text,
            original,
            "{file}: export without `text` differs"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn the_listings_parse_with_no_unparsed_line() {
    for (file, fmt) in &CASES[..4] {
        let parsed = parse_text(&format(fmt), &std::fs::read_to_string(file).unwrap());
        assert!(
            parsed.unparsed.is_empty(),
            "{file}: lines {:?} unparsed",
            parsed.unparsed
        );
    }
}

#[test]
fn the_prompt_prefixes_are_the_listings() {
    for (file, fmt) in &CASES[..4] {
        assert_eq!(
            std::fs::read_to_string(file).unwrap(),
            format(fmt).prefix,
            "prompts/ prefix for {fmt} is not the listing"
        );
    }
}

fn events(file: &str, fmt: &str) -> Vec<Vec<Value>> {
    let parsed = parse_text(&format(fmt), &std::fs::read_to_string(file).unwrap());
    parsed
        .episodes
        .iter()
        .map(|ep| {
            ep.events
                .iter()
                .map(|e| serde_json::to_value(e).unwrap())
                .collect()
        })
        .collect()
}

fn typed(e: &Value) -> Value {
    let mut e = e.clone();
    e.as_object_mut().unwrap().remove("text");
    e
}

#[test]
fn listing2_events_are_typed() {
    let eps = events(CASES[1].0, "tabletop_real");
    assert_eq!(eps.len(), 3);
    let ep = &eps[0];
    assert_eq!(
        typed(&ep[0]),
        json!({"step": 0, "kind": "instruction", "data": {"instruction": "Move all blocks to the top left corner"}})
    );
    assert_eq!(
        typed(&ep[1]),
        json!({"step": 0, "kind": "objects", "data": {"visible": ["cyan block", "yellow block", "brown block"], "occluded": []}})
    );
    assert_eq!(
        typed(&ep[2]),
        json!({"step": 1, "kind": "action", "form": "pick_place", "data": {"pick": "cyan block", "place": "top left corner"}})
    );
    assert_eq!(
        typed(&ep[3]),
        json!({"step": 1, "kind": "success", "data": {"ok": true}})
    );
    assert_eq!(ep[6]["data"]["ok"], json!(false));
    let last = ep.len() - 1;
    assert_eq!(ep[last - 1]["form"], json!("stop"));
    assert_eq!(ep[last]["kind"], json!("stopped"));
    assert_eq!(
        eps[0][ep.len() - 3]["data"]["occluded"],
        json!(["cyan block", "yellow block"])
    );
}

#[test]
fn kitchen_steps_carry_number_skill_object_and_inline_feedback() {
    let eps = events(CASES[2].0, "kitchen");
    assert_eq!(eps.len(), 5);
    let ep = &eps[0];
    assert_eq!(
        typed(&ep[0]),
        json!({"step": 0, "kind": "instruction", "data": {"instruction": "hold the snickers"}})
    );
    assert_eq!(
        typed(&ep[1]),
        json!({"step": 1, "kind": "action", "form": "pick_up", "data": {"step": 1, "det": "the ", "object": "snickers"}})
    );
    assert_eq!(
        typed(&ep[2]),
        json!({"step": 1, "kind": "success", "form": "failed", "data": {"ok": false}})
    );
    assert_eq!(
        typed(&ep[3]),
        json!({"step": 1, "kind": "scene", "data": {"seen": ["snickers"]}})
    );
    // Repeated step numbers are kept as written.
    assert_eq!(ep[4]["data"]["step"], json!(2));
    assert_eq!(ep[5]["data"]["step"], json!(2));
    assert_eq!(ep[5]["form"], json!("done"));
    // `go to microwave` and `go to the microwave` record their article.
    let water = &eps[2];
    let go: Vec<&Value> = water
        .iter()
        .filter(|e| e["form"] == json!("go_to"))
        .collect();
    assert_eq!(
        go[0]["data"],
        json!({"step": 5, "det": "", "location": "microwave"})
    );
    assert_eq!(
        go[1]["data"],
        json!({"step": 9, "det": "the ", "location": "microwave"})
    );
    let scene = water.iter().find(|e| e["kind"] == json!("scene")).unwrap();
    assert_eq!(scene["data"]["seen"], json!(["water", "microwave"]));
}

#[test]
fn kitchen_human_records_continue_ask_answer_and_interjections() {
    let eps = events(CASES[3].0, "kitchen_human");
    let ep = &eps[0];
    assert_eq!(ep[1]["form"], json!("pick_up"));
    assert_eq!(ep[2]["kind"], json!("ask"));
    assert!(
        ep[2]["data"]["question"]
            .as_str()
            .unwrap()
            .ends_with("was I successful at picking it up?")
    );
    assert_eq!(
        typed(&ep[3]),
        json!({"step": 1, "kind": "answer", "data": {"answer": "Yes, you were successful"}})
    );
    assert_eq!(eps[1][2]["kind"], json!("continue"));
    let drink = &eps[2];
    let inter = drink
        .iter()
        .find(|e| e["kind"] == json!("interjection"))
        .unwrap();
    assert_eq!(
        inter["data"]["utterance"],
        json!("Actually, can you also bring me an energy bar?")
    );
    assert_eq!(inter["step"], json!(4));
    let put = drink
        .iter()
        .find(|e| e["data"]["object"] == json!("tea") && e["form"] == json!("put_down"))
        .unwrap();
    assert_eq!(put["data"]["det"], json!(""));
}

#[test]
fn render_text_of_parsed_text_is_identity_for_odd_layouts() {
    let f = format("tabletop_sim");
    for text in [
        "",
        "=====\n",
        "\n\n=====\nScene: There is a red block.\n",
        "=====\nScene: There is a red block.\n\n\n\nHuman: Stack all the blocks.",
        "Human: no separator before me\n=====\n=====\nScene: There is a red block.\n",
        "garbage line\n=====\nRobot action: Done.\n\n",
    ] {
        let parsed = parse_text(&f, text);
        let eps: Vec<_> = parsed
            .episodes
            .iter()
            .map(|e| (e.events.as_slice(), &e.source))
            .collect();
        assert_eq!(
            render_text(&f, &eps).unwrap(),
            text,
            "layout lost for {text:?}"
        );
    }
}
