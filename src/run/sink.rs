//! Where a running episode's records go: a JSONL file written and flushed
//! record by record (a crash loses at most the record in flight) under a
//! `.partial` name, renamed to its own name once the outcome is written, and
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

/// Writes a transcript file, flushing every record. Until the outcome is
/// written the file is `NAME.partial`, so a file under its own name is
/// always a whole episode. A device or FIFO named as the transcript is
/// written through; a link at either name is refused, never followed.
pub struct Recorder {
    file: std::io::BufWriter<std::fs::File>,
    path: PathBuf,
    /// The name written until the outcome (`None`: a device written through).
    partial: Option<PathBuf>,
    live: bool,
    /// The first failure to print the live text (not a closed pipe).
    stdout_error: Option<std::io::Error>,
}

/// The name a transcript has while its episode runs.
pub fn partial_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".partial");
    path.with_file_name(name)
}

impl Recorder {
    /// Starts a transcript file (`path` once the episode ends); `live` also
    /// prints the text to stdout.
    pub fn create(path: &Path, live: bool) -> Result<Recorder> {
        if let Some(dir) = path.parent()
            && !dir.as_os_str().is_empty()
        {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
        }
        let (f, partial) = if crate::output::is_stream(path)? {
            let f = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(|e| Error::io(path.display(), e))?;
            (f, None)
        } else {
            let partial = partial_path(path);
            // A partial file left by a killed run is started again; a link
            // or anything but a file there is refused.
            crate::output::check_replaceable(&partial)?;
            if partial.exists() {
                std::fs::remove_file(&partial).map_err(|e| Error::io(partial.display(), e))?;
            }
            let f = std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&partial)
                .map_err(|e| Error::io(partial.display(), e))?;
            (f, Some(partial))
        };
        Ok(Recorder {
            file: std::io::BufWriter::new(f),
            path: path.to_path_buf(),
            partial,
            live,
            stdout_error: None,
        })
    }

    /// Printing the live text failed (a full disk, not a closed pipe), and how.
    pub fn stdout_error(&self) -> Option<&std::io::Error> {
        self.stdout_error.as_ref()
    }

    fn print(&mut self, text: &[u8]) {
        let mut out = std::io::stdout().lock();
        if let Err(e) = out.write_all(text).and_then(|_| out.flush())
            && e.kind() != std::io::ErrorKind::BrokenPipe
            && self.stdout_error.is_none()
        {
            self.stdout_error = Some(e);
        }
    }

    fn write(&mut self, r: &Record) -> Result<()> {
        let at = self.partial.as_ref().unwrap_or(&self.path);
        write_record(&mut self.file, r)
            .and_then(|_| self.file.flush())
            .map_err(|e| Error::io(at.display(), e))
    }
}

impl Sink for Recorder {
    /// The header, with the paths of the task and the inputs made relative
    /// to the transcript's directory, so a replay finds them from any
    /// working directory (and in a run directory moved elsewhere).
    fn header(&mut self, h: &Header) -> Result<()> {
        let mut h = h.clone();
        if let Some(dir) = self.path.parent() {
            let files = h.task.iter_mut().chain(h.inputs.iter_mut());
            for f in files {
                f.path = crate::record::relative_path(Path::new(&f.path), dir);
            }
            if let Some(v) = h.variant.as_mut() {
                crate::record::rebase_variant(v, |p| {
                    crate::record::relative_path(Path::new(p), dir)
                });
            }
        }
        self.write(&Record::Header(h))
    }

    fn event(&mut self, ev: &Event, text: &str) -> Result<()> {
        self.write(&Record::Event(ev.clone()))?;
        if self.live && !text.is_empty() {
            self.print(text.as_bytes());
        }
        Ok(())
    }

    fn outcome(&mut self, o: &Outcome) -> Result<()> {
        if self.live {
            self.print(b"\n");
        }
        self.write(&Record::Outcome(o.clone()))?;
        let Some(partial) = &self.partial else {
            return Ok(());
        };
        // Flushed, not synced: a killed process loses nothing (the page cache
        // holds it); only a power cut could leave the renamed file short.
        crate::output::check_replaceable(&self.path)?;
        std::fs::rename(partial, &self.path).map_err(|e| Error::io(self.path.display(), e))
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
