//! The front ends of the `tetrapair` command line: argument checks, text
//! and JSON rendering, exit statuses. One file per command; `main.rs`
//! only parses the arguments (clap) and dispatches here.
//!
//! The layers below ([`crate::mechanism`], [`crate::proof`]) return typed
//! values; only this module turns them into text or JSON.
//!
//! **Invariant:** every command renders its whole standard output into an
//! [`Output`] first; [`Output::emit`] writes it, so a failed write is exit
//! status 2 with a message, and a closed pipe (`| head`) ends quietly.
//! Exit statuses: 0 ok/proved, 1 refuted/failed, 2 bad input or budget
//! exceeded.

pub mod certificate;
pub mod check;
pub mod components;
pub mod factor;
pub mod families;
pub mod groebner;
pub mod limit;
pub mod mechanism_file;
pub mod pose;
pub mod poses;
pub mod report_box;
pub mod sweep;
pub mod topology;
pub mod verify;

use std::io::Write;

/// Output format of the commands that have one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Human-readable text.
    #[default]
    Text,
    /// One JSON object.
    Json,
}

/// What a command produced: its standard output, its closing messages on
/// standard error, and its exit status.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Output {
    /// The text for standard output.
    pub stdout: String,
    /// Messages for standard error (progress lines are written as they
    /// happen, not kept here).
    pub stderr: String,
    /// The exit status (0, 1 or 2).
    pub code: u8,
}

impl Output {
    /// Output `stdout` with status `code`.
    pub fn new(stdout: String, code: u8) -> Self {
        Output { stdout, stderr: String::new(), code }
    }

    /// A failure of `cmd` (`tetrapair check`, `groebner`): `msg` on
    /// standard error, also as `{"error": msg}` on standard output in JSON
    /// mode; status 2.
    pub fn error(cmd: &str, msg: &str, format: Format) -> Self {
        let stdout = match format {
            Format::Json => format!("{}\n", serde_json::json!({ "error": msg })),
            Format::Text => String::new(),
        };
        Output { stdout, stderr: format!("{cmd}: {msg}\n"), code: 2 }
    }

    /// Write the output (standard output, then the messages on standard
    /// error) and return the exit status: a closed pipe ends quietly with
    /// the command's status; any other failed write to standard output is
    /// status 2 with a message.
    pub fn emit(&self) -> u8 {
        let mut out = std::io::stdout().lock();
        let code = match out.write_all(self.stdout.as_bytes()).and_then(|()| out.flush()) {
            Ok(()) => self.code,
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => self.code,
            Err(e) => {
                warn(&format!("tetrapair: cannot write to standard output: {e}"));
                2
            }
        };
        let _ = std::io::stderr().lock().write_all(self.stderr.as_bytes());
        code
    }
}

/// Run `f` on a worker thread and wait at most `seconds` for its answer:
/// `None` when the time is up (the worker is abandoned; the command then
/// exits, which ends it). This is how `--time-limit` bounds a step that
/// checks no clock itself, such as the expansion of a parsed power.
pub fn within_seconds<T: Send + 'static>(seconds: u64, f: impl FnOnce() -> T + Send + 'static) -> Option<T> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(seconds)).ok()
}

/// The lines of `input` (split at `\n`, a final `\r` dropped), each
/// checked to be UTF-8: the error names the first bad line (1-based).
pub fn utf8_lines(input: &[u8]) -> Result<Vec<&str>, String> {
    let mut bytes: Vec<&[u8]> = input.split(|&b| b == b'\n').collect();
    if bytes.last().is_some_and(|l| l.is_empty()) {
        bytes.pop();
    }
    bytes
        .into_iter()
        .enumerate()
        .map(|(i, l)| {
            let l = l.strip_suffix(b"\r").unwrap_or(l);
            std::str::from_utf8(l).map_err(|e| format!("line {}: not UTF-8 text ({e})", i + 1))
        })
        .collect()
}

/// A line on standard error; a failure to write it is ignored (there is
/// nowhere left to report it).
pub fn warn(msg: &str) {
    let _ = writeln!(std::io::stderr().lock(), "{msg}");
}

/// Split a comma-separated list at top-level commas (not inside
/// parentheses). An unbalanced parenthesis is an error naming its column,
/// so that `"(w,x,y,0"` is not miscounted as one entry.
pub fn split_list(what: &str, text: &str) -> Result<Vec<String>, String> {
    let (mut out, mut cur, mut depth, mut open_at) = (Vec::new(), String::new(), 0usize, Vec::new());
    for (i, c) in text.chars().enumerate() {
        match c {
            '(' => {
                depth += 1;
                open_at.push(i + 1);
            }
            ')' if depth == 0 => return Err(format!("{what}: unbalanced `)` at column {}", i + 1)),
            ')' => {
                depth -= 1;
                open_at.pop();
            }
            _ => {}
        }
        if c == ',' && depth == 0 {
            out.push(cur.trim().to_string());
            cur.clear();
        } else {
            cur.push(c);
        }
    }
    if let Some(at) = open_at.first() {
        return Err(format!("{what}: unbalanced `(` at column {at} (no matching `)`)"));
    }
    out.push(cur.trim().to_string());
    Ok(out)
}

/// [`split_list`] into exactly `N` entries.
pub fn list<const N: usize>(what: &str, text: &str) -> Result<[String; N], String> {
    let v = split_list(what, text)?;
    let n = v.len();
    v.try_into().map_err(|_| format!("{what} needs {N} comma-separated entries, got {n}"))
}

/// Pretty JSON of a serializable value, with a final newline; object keys
/// sorted (through [`serde_json::Value`]), so that the output does not
/// depend on the order of a struct's fields.
pub fn json_text<T: serde::Serialize>(value: &T) -> String {
    let v = serde_json::to_value(value).expect("plain data serializes");
    format!("{}\n", serde_json::to_string_pretty(&v).expect("a JSON value serializes"))
}

/// A comma-separated list, or `none` when empty (so that no line of the
/// text output ends in an empty field).
pub fn joined_or_none(items: &[String]) -> String {
    if items.is_empty() {
        "none".to_string()
    } else {
        items.join(", ")
    }
}

/// Check that `path` can be written (its directory exists and a file can
/// be created there) before any long computation; the error names the
/// path.
pub fn check_writable_file(path: &std::path::Path) -> Result<(), String> {
    let exists = path.exists();
    match std::fs::OpenOptions::new().append(true).create(true).open(path) {
        Ok(_) => {
            if !exists {
                let _ = std::fs::remove_file(path);
            }
            Ok(())
        }
        Err(e) => Err(format!("cannot write {}: {e}", path.display())),
    }
}

/// Check that `dir` is, or can be made, a writable directory (created if
/// missing) before any long computation.
pub fn check_writable_dir(dir: &std::path::Path) -> Result<(), String> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("cannot write {}: cannot create the directory: {e}", dir.display()))?;
    let probe = dir.join(format!(".tetrapair-write-test-{}", std::process::id()));
    match std::fs::write(&probe, b"") {
        Ok(()) => {
            let _ = std::fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => Err(format!("cannot write into {}: {e}", dir.display())),
    }
}
