//! Writing output files so that nothing is left half written: every file
//! goes to a temporary name in its own directory (`.NAME.tetrapair-tmp-PID`)
//! and is renamed over its final name only once every file of the set is
//! complete; on any failure the temporaries already written are removed,
//! so a full disk leaves the previous files (or none) and never a
//! truncated one. One function for every writer: the report bundle of the
//! cube ([`super::bundle::write`]), the box report
//! ([`super::boxed::write`]) and `tetrapair certificate --out`.
//!
//! The writes go through a seam ([`write_all_with`]) so that a test can
//! make them fail after a given number of bytes, as a full disk does.

use crate::error::{Error, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Opens a file for writing (the seam of [`write_all_with`]; the default
/// is [`std::fs::File::create`]).
pub type Opener<'a> = dyn FnMut(&Path) -> std::io::Result<Box<dyn Write>> + 'a;

/// The temporary name of `path` in the same directory, so that the final
/// rename stays within one file system.
pub fn temporary_name(path: &Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.tetrapair-tmp-{}", std::process::id()))
}

fn io_error(p: &Path, e: &std::io::Error) -> Error {
    Error::Io { path: p.display().to_string(), kind: e.kind() }
}

/// Write every `(relative path, contents)` of `files` under `dir` (the
/// directory and the parents of each file created if missing), all or
/// nothing: see the module documentation. Returns the final paths.
pub fn write_all(dir: &Path, files: &[(String, String)]) -> Result<Vec<PathBuf>> {
    write_all_with(dir, files, &mut |p: &Path| {
        std::fs::File::create(p).map(|f| Box::new(std::io::BufWriter::new(f)) as Box<dyn Write>)
    })
}

/// [`write_all`] with the files opened by `open` (a test's failing
/// writer).
pub fn write_all_with(dir: &Path, files: &[(String, String)], open: &mut Opener<'_>) -> Result<Vec<PathBuf>> {
    let mut written: Vec<(PathBuf, PathBuf)> = Vec::new();
    let cleanup = |written: &[(PathBuf, PathBuf)]| {
        for (tmp, _) in written {
            let _ = std::fs::remove_file(tmp);
        }
    };
    for (name, text) in files {
        let path = dir.join(name);
        if let Some(parent) = path.parent() {
            if let Err(e) = std::fs::create_dir_all(parent) {
                cleanup(&written);
                return Err(io_error(parent, &e));
            }
        }
        let tmp = temporary_name(&path);
        let result = open(&tmp).and_then(|mut w| {
            w.write_all(text.as_bytes())?;
            w.flush()
        });
        // Recorded before the check, so that a partial temporary is
        // removed too.
        written.push((tmp, path.clone()));
        if let Err(e) = result {
            cleanup(&written);
            return Err(io_error(&path, &e));
        }
    }
    for (i, (tmp, path)) in written.iter().enumerate() {
        if let Err(e) = std::fs::rename(tmp, path) {
            cleanup(&written[i..]);
            return Err(io_error(path, &e));
        }
    }
    Ok(written.into_iter().map(|(_, p)| p).collect())
}

/// Write one file at `path`, all or nothing ([`write_all`] of one file in
/// its directory).
pub fn write_one(path: &Path, text: &str) -> Result<()> {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| Error::Io { path: path.display().to_string(), kind: std::io::ErrorKind::InvalidInput })?;
    write_all(dir, &[(name, text.to_string())]).map(|_| ())
}
