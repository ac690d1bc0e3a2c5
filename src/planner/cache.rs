//! A content-addressed response cache in SQLite: key = SHA-256 of the whole
//! request (base URL, model, endpoint, body), value = the response body.
//! Safe for parallel episodes (WAL, one connection per planner, busy timeout)
//! and crash-safe; only valid responses are stored, never errors.

use crate::error::{Error, Result};
use crate::record::sha256_hex;
use rusqlite::{Connection, OptionalExtension, params};
use serde_json::Value as Json;
use std::path::{Path, PathBuf};

/// An open cache.
pub struct Cache {
    conn: Connection,
}

/// The cache file: `$MONOLOGUE_CACHE`, else the user's cache directory.
pub fn default_path() -> PathBuf {
    if let Ok(p) = std::env::var("MONOLOGUE_CACHE")
        && !p.is_empty()
    {
        return PathBuf::from(p);
    }
    let base = std::env::var("XDG_CACHE_HOME")
        .ok()
        .filter(|s| !s.is_empty())
        .map(PathBuf::from)
        .or_else(|| {
            std::env::var("HOME")
                .ok()
                .map(|h| PathBuf::from(h).join(".cache"))
        })
        .unwrap_or_else(|| PathBuf::from(".cache"));
    base.join("monologue").join("responses.sqlite")
}

/// The cache key of a request.
pub fn key(base_url: &str, endpoint: &str, body: &Json) -> String {
    let canonical = serde_json::json!({ "base_url": base_url.trim_end_matches('/'), "endpoint": endpoint, "body": body });
    sha256_hex(canonical.to_string().as_bytes())
}

impl Cache {
    /// Opens (creating) a cache file.
    pub fn open(path: &Path) -> Result<Cache> {
        if let Some(dir) = path.parent()
            && !dir.as_os_str().is_empty()
        {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
        }
        let err = |e: rusqlite::Error| {
            Error::input(format!(
                "the response cache {} cannot be used: {e}; delete the file (it holds only \
                 answers that can be asked again), point MONOLOGUE_CACHE at another file, \
                 or pass --no-cache",
                path.display()
            ))
        };
        let conn = Connection::open(path).map_err(err)?;
        conn.busy_timeout(std::time::Duration::from_secs(30))
            .map_err(err)?;
        conn.pragma_update(None, "journal_mode", "WAL")
            .map_err(err)?;
        conn.pragma_update(None, "synchronous", "NORMAL")
            .map_err(err)?;
        conn.execute(
            "CREATE TABLE IF NOT EXISTS responses (key TEXT PRIMARY KEY, body TEXT NOT NULL)",
            [],
        )
        .map_err(err)?;
        // A file that is a database but not ours, or damaged past its header.
        conn.query_row("SELECT COUNT(*) FROM responses WHERE key = ''", [], |r| {
            r.get::<_, i64>(0)
        })
        .map_err(err)?;
        Ok(Cache { conn })
    }

    /// A stored response body.
    pub fn get(&self, key: &str) -> Option<String> {
        self.conn
            .query_row(
                "SELECT body FROM responses WHERE key = ?1",
                params![key],
                |r| r.get(0),
            )
            .optional()
            .ok()
            .flatten()
    }

    /// Stores a response body (a failure to store is not an error of the episode).
    pub fn put(&self, key: &str, body: &str) -> bool {
        self.conn
            .execute(
                "INSERT OR REPLACE INTO responses (key, body) VALUES (?1, ?2)",
                params![key, body],
            )
            .is_ok()
    }

    /// Number of stored responses.
    pub fn len(&self) -> usize {
        self.conn
            .query_row("SELECT COUNT(*) FROM responses", [], |r| r.get::<_, i64>(0))
            .map(|n| n as usize)
            .unwrap_or(0)
    }

    /// True if nothing is stored.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}
