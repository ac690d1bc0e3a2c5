//! Recorded inputs: the files an episode was made from, each known by its
//! path (as it was when the episode ran) and the SHA-256 of its content,
//! and where copies of them may be found now (a run's content-addressed
//! store, or the path itself). A [`Recorded`] set is what a loader reads
//! from when it replays a recording: a file is read only when its content
//! hash matches, and a file the recording does not name is not read.

use crate::source::{MAX_SPEC_BYTES, read_text};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The folder of a run directory that holds its inputs, by content hash.
pub const STORE: &str = "inputs";

/// Hex SHA-256 of some bytes.
pub fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    let digest = Sha256::digest(bytes);
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

/// The copy of a file with this content hash in a store.
pub fn blob(store: &Path, sha256: &str) -> PathBuf {
    store.join(sha256)
}

/// A hex SHA-256, as a store names its copies (and nothing else: a hash
/// written in a transcript never becomes a path outside the store).
pub fn is_sha256(s: &str) -> bool {
    s.len() == 64
        && s.bytes()
            .all(|b| b.is_ascii_hexdigit() && !b.is_ascii_uppercase())
}

/// One recorded file: its hash, and where copies of it may be.
#[derive(Clone, Debug)]
struct Entry {
    sha256: String,
    /// Tried in order: the store's copy first, then the path itself.
    places: Vec<PathBuf>,
}

/// The files of a recording, by the paths the loader will ask for.
#[derive(Clone, Debug, Default)]
pub struct Recorded {
    files: HashMap<PathBuf, Entry>,
}

impl Recorded {
    /// An empty set.
    pub fn new() -> Recorded {
        Recorded::default()
    }

    /// Adds a file: its path as the loader will ask for it, its hash, and
    /// where copies may be (tried in order).
    pub fn add(&mut self, path: PathBuf, sha256: String, places: Vec<PathBuf>) {
        self.files
            .insert(super::normalize(&path), Entry { sha256, places });
    }

    /// True if no file is recorded.
    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }

    /// The text of a recorded file, from the first place whose content has
    /// the recorded hash; else why not.
    pub fn read(&self, path: &Path) -> Result<String, String> {
        let path = super::normalize(path);
        let Some(e) = self.files.get(&path) else {
            return Err(format!(
                "`{}` is not among the files the recording was made from",
                path.display()
            ));
        };
        let mut tried = vec![];
        for p in &e.places {
            match read_text(p, MAX_SPEC_BYTES) {
                Ok(text) if sha256_hex(text.as_bytes()) == e.sha256 => return Ok(text),
                Ok(text) => tried.push(format!(
                    "{} has other content (sha256 {})",
                    p.display(),
                    short(&sha256_hex(text.as_bytes()))
                )),
                Err(err) => tried.push(format!("{}: {err}", p.display())),
            }
        }
        Err(format!(
            "no copy of `{}` with the recorded content (sha256 {}): {}",
            path.display(),
            short(&e.sha256),
            tried.join("; ")
        ))
    }
}

/// The first 12 hex digits of a hash, as messages show it.
pub fn short(h: &str) -> &str {
    h.get(..12).unwrap_or(h)
}

/// Where two versions of a spec file first differ, in words: the key path
/// of the first value that changed (`policy.failure_rate.pick_up: 0 -> 1`)
/// when both are YAML, else the first line that changed.
pub fn first_change(old: &str, new: &str) -> String {
    use super::yaml;
    let mut sources = crate::source::Sources::new();
    let a = sources.add("old", old.to_string());
    let b = sources.add("new", new.to_string());
    if let (Ok(x), Ok(y)) = (yaml::parse(&sources, a), yaml::parse(&sources, b))
        && let Some(d) = node_change(&x, &y, &mut vec![])
    {
        return d;
    }
    let (mut la, mut lb) = (old.lines(), new.lines());
    for n in 1.. {
        match (la.next(), lb.next()) {
            (Some(x), Some(y)) if x == y => continue,
            (None, None) => return "only in layout".into(),
            (x, y) => {
                return format!(
                    "line {n}: {} -> {}",
                    x.map_or("(none)".to_string(), |l| format!("`{}`", clip(l))),
                    y.map_or("(none)".to_string(), |l| format!("`{}`", clip(l)))
                );
            }
        }
    }
    String::new()
}

fn clip(s: &str) -> String {
    let s = s.trim();
    match s.char_indices().nth(60) {
        Some((i, _)) => format!("{}...", &s[..i]),
        None => s.to_string(),
    }
}

fn node_change(
    a: &super::yaml::Node,
    b: &super::yaml::Node,
    at: &mut Vec<String>,
) -> Option<String> {
    use super::yaml::NodeValue as V;
    let here = |at: &[String]| {
        if at.is_empty() {
            "the file".to_string()
        } else {
            at.join(".")
        }
    };
    let show = |n: &super::yaml::Node| match &n.value {
        V::Scalar(s) => clip(s),
        V::Remove => "!remove".into(),
        _ => format!("a {}", n.shape()),
    };
    match (&a.value, &b.value) {
        (V::Map(x), V::Map(y)) => {
            for (k, v) in x {
                let key = k.as_str().unwrap_or("?").to_string();
                match y.iter().find(|(k2, _)| k2.as_str() == k.as_str()) {
                    Some((_, v2)) => {
                        at.push(key);
                        let d = node_change(v, v2, at);
                        at.pop();
                        if d.is_some() {
                            return d;
                        }
                    }
                    None => {
                        at.push(key);
                        let d = format!("{}: removed", here(at));
                        at.pop();
                        return Some(d);
                    }
                }
            }
            y.iter()
                .find(|(k, _)| !x.iter().any(|(k2, _)| k2.as_str() == k.as_str()))
                .map(|(k, v)| {
                    at.push(k.as_str().unwrap_or("?").to_string());
                    let d = format!("{}: added ({})", here(at), show(v));
                    at.pop();
                    d
                })
        }
        (V::Seq(x), V::Seq(y)) => {
            for (i, (u, v)) in x.iter().zip(y).enumerate() {
                at.push(i.to_string());
                let d = node_change(u, v, at);
                at.pop();
                if d.is_some() {
                    return d;
                }
            }
            (x.len() != y.len()).then(|| format!("{}: {} items -> {}", here(at), x.len(), y.len()))
        }
        (V::Scalar(x), V::Scalar(y)) if x == y => None,
        (V::Remove, V::Remove) => None,
        _ => Some(format!("{}: {} -> {}", here(at), show(a), show(b))),
    }
}
