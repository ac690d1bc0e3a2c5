//! Where a running episode's records go: a JSONL file written and flushed
//! record by record (a crash loses at most the record in flight), and
//! optionally the episode's text printed live as it grows.

use crate::error::{Error, Result};
use crate::record::{Event, Header, Outcome, Record, write_record};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Receives an episode's records as they are made.
pub trait Sink {
    /// The header, first.
    fn header(&mut self, h: &Header) -> Result<()>;
    /// An event and the text it added to the episode.
    fn event(&mut self, ev: &Event, text: &str) -> Result<()>;
    /// The outcome, last.
    fn outcome(&mut self, o: &Outcome) -> Result<()>;
}

/// Writes a transcript file, flushing every record.
pub struct Recorder {
    file: std::io::BufWriter<std::fs::File>,
    path: PathBuf,
    live: bool,
}

impl Recorder {
    /// Creates (truncating) a transcript file; `live` also prints the text to stdout.
    pub fn create(path: &Path, live: bool) -> Result<Recorder> {
        if let Some(dir) = path.parent()
            && !dir.as_os_str().is_empty()
        {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
        }
        let f = std::fs::File::create(path).map_err(|e| Error::io(path.display(), e))?;
        Ok(Recorder {
            file: std::io::BufWriter::new(f),
            path: path.to_path_buf(),
            live,
        })
    }

    fn write(&mut self, r: &Record) -> Result<()> {
        write_record(&mut self.file, r)
            .and_then(|_| self.file.flush())
            .map_err(|e| Error::io(self.path.display(), e))
    }
}

impl Sink for Recorder {
    fn header(&mut self, h: &Header) -> Result<()> {
        self.write(&Record::Header(h.clone()))
    }

    fn event(&mut self, ev: &Event, text: &str) -> Result<()> {
        self.write(&Record::Event(ev.clone()))?;
        if self.live && !text.is_empty() {
            let mut out = std::io::stdout().lock();
            let _ = out.write_all(text.as_bytes());
            let _ = out.flush();
        }
        Ok(())
    }

    fn outcome(&mut self, o: &Outcome) -> Result<()> {
        if self.live {
            let mut out = std::io::stdout().lock();
            let _ = out.write_all(b"\n");
            let _ = out.flush();
        }
        self.write(&Record::Outcome(o.clone()))
    }
}

/// Keeps records in memory (tests, benchmarks).
#[derive(Clone, Debug, Default)]
pub struct Memory {
    /// Records so far.
    pub records: Vec<Record>,
    /// The episode's text.
    pub text: String,
}

impl Sink for Memory {
    fn header(&mut self, h: &Header) -> Result<()> {
        self.records.push(Record::Header(h.clone()));
        Ok(())
    }
    fn event(&mut self, ev: &Event, text: &str) -> Result<()> {
        self.records.push(Record::Event(ev.clone()));
        self.text.push_str(text);
        Ok(())
    }
    fn outcome(&mut self, o: &Outcome) -> Result<()> {
        self.records.push(Record::Outcome(o.clone()));
        Ok(())
    }
}
