//! The all-or-nothing writer of every output file
//! (`tetrapair::report::files`): a write that fails part way (a full disk,
//! simulated by a writer that fails after N bytes) leaves no partial file,
//! no temporary, and the previous files as they were.

use std::io::Write;
use std::path::{Path, PathBuf};
use tetrapair::report::files::{temporary_name, write_all, write_all_with};

/// A writer that accepts `left` more bytes in all, then fails as a full
/// disk does (the budget is shared by every file it opens).
struct FullDisk {
    inner: std::fs::File,
    left: std::rc::Rc<std::cell::Cell<usize>>,
}

impl Write for FullDisk {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let left = self.left.get();
        if left == 0 {
            return Err(std::io::Error::new(std::io::ErrorKind::StorageFull, "simulated full disk"));
        }
        let n = buf.len().min(left);
        self.inner.write_all(&buf[..n])?;
        self.left.set(left - n);
        Ok(n)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tetrapair-files-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("a scratch directory");
    d
}

/// Every file under `dir`, relative, sorted (temporaries included).
fn listing(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("readable") {
            let p = e.expect("an entry").path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p.strip_prefix(dir).expect("under dir").display().to_string());
            }
        }
    }
    out.sort();
    out
}

fn bundle() -> Vec<(String, String)> {
    vec![
        ("report.md".to_string(), "m".repeat(5000)),
        ("report.json".to_string(), "j".repeat(5000)),
        ("figures/a.svg".to_string(), "s".repeat(5000)),
    ]
}

#[test]
fn a_complete_write_leaves_every_file_and_no_temporary() {
    let dir = scratch("complete");
    let paths = write_all(&dir, &bundle()).expect("written");
    assert_eq!(paths.len(), 3);
    assert_eq!(listing(&dir), vec!["figures/a.svg", "report.json", "report.md"]);
    assert_eq!(std::fs::read_to_string(dir.join("report.json")).expect("read"), "j".repeat(5000));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_write_failing_part_way_leaves_nothing_half_written() {
    // Fail in the first file, in the middle of the second, in the third:
    // each time the error names the file, and the directory holds exactly
    // the old files with their old contents.
    for budget in [0, 100, 7000, 14_999] {
        let dir = scratch(&format!("fail{budget}"));
        std::fs::write(dir.join("report.md"), "old report").expect("an old report");
        let left = std::rc::Rc::new(std::cell::Cell::new(budget));
        let mut open = |p: &Path| -> std::io::Result<Box<dyn Write>> {
            Ok(Box::new(FullDisk { inner: std::fs::File::create(p)?, left: left.clone() }))
        };
        let err = write_all_with(&dir, &bundle(), &mut open).expect_err("the disk is full");
        let msg = err.to_string();
        assert!(msg.starts_with("cannot write "), "{msg}");
        assert_eq!(listing(&dir), vec!["report.md"], "budget {budget}: only the old file is left");
        assert_eq!(std::fs::read_to_string(dir.join("report.md")).expect("read"), "old report");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn the_temporary_is_in_the_same_directory() {
    // A rename within one directory never crosses file systems.
    let t = temporary_name(Path::new("/some/dir/report.json"));
    assert_eq!(t.parent(), Some(Path::new("/some/dir")));
    assert_ne!(t.file_name(), Path::new("report.json").file_name());
}
