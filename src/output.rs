//! Where monologue writes, and how: only where the user pointed, never
//! through or over a symlink, never replacing a device or a FIFO, and
//! never leaving a half-written file under the final name.
//!
//! A file is written whole to a fresh temporary file beside it (created
//! exclusively, so nothing planted there is followed) and renamed over the
//! target. A target that is a symlink, a directory or a socket is refused;
//! a device or FIFO the user named (`--out /dev/null`) is written through,
//! never replaced. Directories made inside an output directory are checked
//! not to be links, so nothing written below it can land outside it.

use crate::error::{Error, Result};
use std::io::Write;
use std::path::{Component, Path, PathBuf};

/// What is at a path we are about to write.
enum Target {
    /// Nothing yet.
    Missing,
    /// A regular file: replaced whole.
    File,
    /// A device or FIFO the user named: written through.
    Stream,
}

fn target(path: &Path, streams: bool) -> Result<Target> {
    let meta = match std::fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Target::Missing),
        Err(e) => return Err(Error::io(path.display(), e)),
    };
    let ft = meta.file_type();
    if ft.is_symlink() {
        return Err(Error::input(format!(
            "{} is a symbolic link: monologue does not write through or over links; name the file it points to",
            path.display()
        )));
    }
    if ft.is_file() {
        return Ok(Target::File);
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if streams && (ft.is_char_device() || ft.is_block_device() || ft.is_fifo()) {
            return Ok(Target::Stream);
        }
    }
    let _ = streams;
    Err(Error::input(format!(
        "{} is not a regular file (a directory, device, FIFO or socket): monologue will not replace it",
        path.display()
    )))
}

/// Writes a file the program owns (in a run directory, a snapshot
/// folder, a report): whole, by rename; a link or anything but a regular
/// file at the path is refused.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    match target(path, false)? {
        Target::Missing | Target::File => replace(path, bytes),
        Target::Stream => unreachable_stream(path),
    }
}

/// Writes a file the user named on the command line: a device or FIFO
/// is written through (`--out /dev/null`), a link is refused, a regular
/// file is replaced whole.
pub fn write_output(path: &Path, bytes: &[u8]) -> Result<()> {
    match target(path, true)? {
        Target::Missing | Target::File => replace(path, bytes),
        Target::Stream => {
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(|e| Error::io(path.display(), e))?;
            f.write_all(bytes)
                .and_then(|_| f.flush())
                .map_err(|e| Error::io(path.display(), e))
        }
    }
}

/// True if the user-named path is a device or FIFO to be written through
/// (a link or another non-file is an error).
pub fn is_stream(path: &Path) -> Result<bool> {
    Ok(matches!(target(path, true)?, Target::Stream))
}

/// Fails if `path` exists and is not a regular file (a link, device, ...):
/// what a writer checks before it opens a temporary file to rename there.
pub fn check_replaceable(path: &Path) -> Result<()> {
    match target(path, false)? {
        Target::Missing | Target::File => Ok(()),
        Target::Stream => unreachable_stream(path),
    }
}

fn unreachable_stream(path: &Path) -> Result<()> {
    Err(Error::input(format!(
        "{} is a device or FIFO: not written",
        path.display()
    )))
}

/// A fresh temporary file beside `path`, created exclusively.
pub fn temp_beside(path: &Path) -> Result<(PathBuf, std::fs::File)> {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "out".into());
    let pid = std::process::id();
    for n in 0..1000u32 {
        let tmp_name = format!(".{name}.{pid}.{n}.tmp");
        let tmp = match dir {
            Some(d) => d.join(&tmp_name),
            None => PathBuf::from(&tmp_name),
        };
        match std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)
        {
            Ok(f) => return Ok((tmp, f)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(Error::io(tmp.display(), e)),
        }
    }
    Err(Error::io(
        path.display(),
        std::io::Error::other("no free temporary file name beside it"),
    ))
}

fn replace(path: &Path, bytes: &[u8]) -> Result<()> {
    let (tmp, mut f) = temp_beside(path)?;
    let written = f.write_all(bytes).and_then(|_| f.flush());
    drop(f);
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::io(tmp.display(), e));
    }
    // Checked again just before the rename: nothing put a link there since.
    if let Err(e) = check_replaceable(path) {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(path.display(), e)
    })
}

/// Makes `dir` (and the directories between) inside `root`, which must be
/// an ancestor of it: every part below `root` must be a real directory,
/// not a link, so nothing written below `dir` leaves `root`. `root`
/// itself is the user's and may be anything that is a directory.
pub fn create_dir_within(root: &Path, dir: &Path) -> Result<()> {
    std::fs::create_dir_all(root).map_err(|e| Error::io(root.display(), e))?;
    let rel = dir.strip_prefix(root).map_err(|_| {
        Error::run(format!(
            "{} is not inside {}",
            dir.display(),
            root.display()
        ))
    })?;
    let mut at = root.to_path_buf();
    for c in rel.components() {
        match c {
            Component::Normal(part) => at.push(part),
            Component::CurDir => continue,
            _ => {
                return Err(Error::input(format!(
                    "{} would leave {}",
                    dir.display(),
                    root.display()
                )));
            }
        }
        match std::fs::symlink_metadata(&at) {
            Ok(m) if m.file_type().is_dir() => {}
            Ok(_) => {
                return Err(Error::input(format!(
                    "{} is not a directory (a link or a file): monologue writes only into real directories inside {}",
                    at.display(),
                    root.display()
                )));
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                match std::fs::create_dir(&at) {
                    Ok(()) => {}
                    Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                        // Made by another worker since: checked again.
                        let m = std::fs::symlink_metadata(&at)
                            .map_err(|e| Error::io(at.display(), e))?;
                        if !m.file_type().is_dir() {
                            return Err(Error::input(format!(
                                "{} is not a directory",
                                at.display()
                            )));
                        }
                    }
                    Err(e) => return Err(Error::io(at.display(), e)),
                }
            }
            Err(e) => return Err(Error::io(at.display(), e)),
        }
    }
    Ok(())
}

/// One path segment a name from a spec may become (a task or variant
/// name in `VARIANT/TASK/seed-N.jsonl`): not empty, not `.` or `..`, no
/// separator, no control character, at most 100 bytes. Else why not.
pub fn check_segment(name: &str) -> std::result::Result<(), String> {
    if name.is_empty() {
        return Err("it is empty".into());
    }
    if name == "." || name == ".." {
        return Err(format!("`{name}` names a directory, not a file"));
    }
    if let Some(c) = name.chars().find(|c| matches!(c, '/' | '\\')) {
        return Err(format!("it holds `{c}`, a path separator"));
    }
    if name.chars().any(char::is_control) {
        return Err("it holds a control character (a newline, a NUL, an escape)".into());
    }
    if name.len() > 100 {
        return Err(format!("it is {} bytes long (at most 100)", name.len()));
    }
    Ok(())
}
