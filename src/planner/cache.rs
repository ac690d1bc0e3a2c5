//! A content-addressed response cache in SQLite: key = SHA-256 of the whole
//! request (base URL, model, endpoint, body), value = the response body.
//! Safe for parallel episodes (WAL, one connection per planner, busy timeout)
//! and crash-safe; only valid responses are stored, never errors.

use crate::error::{Error, Result};
use crate::record::sha256_hex;
use rusqlite::{Connection, OptionalExtension, params};
use serde_json::Value as Json;
use std::path::{Path, PathBuf};

/// SQLite's "database is locked" or "busy".
fn busy(e: &rusqlite::Error) -> bool {
    matches!(
        e.sqlite_error_code(),
        Some(rusqlite::ErrorCode::DatabaseBusy | rusqlite::ErrorCode::DatabaseLocked)
    )
}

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
        // Episodes open the cache at once (`--jobs 8` on a new file): the
        // switch to WAL can report "database is locked" without waiting on
        // the busy timeout, so a busy open is tried again, for as long.
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(30);
        let conn = loop {
            match Self::connect(path) {
                Err(e) if busy(&e) && std::time::Instant::now() < deadline => {
                    std::thread::sleep(std::time::Duration::from_millis(20));
                }
                r => break r.map_err(err)?,
            }
        };
        Ok(Cache { conn })
    }

    fn connect(path: &Path) -> rusqlite::Result<Connection> {
        let conn = Connection::open(path)?;
        conn.busy_timeout(std::time::Duration::from_secs(30))?;
        conn.pragma_update(None, "journal_mode", "WAL")?;
        conn.pragma_update(None, "synchronous", "NORMAL")?;
        conn.execute(
            "CREATE TABLE IF NOT EXISTS responses (key TEXT PRIMARY KEY, body TEXT NOT NULL)",
            [],
        )?;
        // A file that is a database but not ours, or damaged past its header.
        conn.query_row("SELECT COUNT(*) FROM responses WHERE key = ''", [], |r| {
            r.get::<_, i64>(0)
        })?;
        Ok(conn)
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

#[cfg(test)]
mod tests {
    use super::Cache;

    /// Sixteen episodes opening one new cache file at the same moment all
    /// get it (the switch to WAL used to answer some with "database is
    /// locked", which ended a `--jobs 8` eval).
    #[test]
    fn episodes_opening_a_new_cache_at_once_all_get_it() {
        let dir = std::env::temp_dir().join(format!("monologue-cache-{}", std::process::id()));
        for round in 0..10 {
            let path = dir.join(format!("round-{round}.sqlite"));
            let barrier = std::sync::Barrier::new(16);
            std::thread::scope(|s| {
                let handles: Vec<_> = (0..16)
                    .map(|_| {
                        s.spawn(|| {
                            barrier.wait();
                            Cache::open(&path).map(|c| c.put("k", "v"))
                        })
                    })
                    .collect();
                for h in handles {
                    match h.join() {
                        Ok(Ok(stored)) => assert!(stored),
                        Ok(Err(e)) => panic!("round {round}: {e}"),
                        Err(_) => panic!("round {round}: a thread panicked"),
                    }
                }
            });
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
