//! The one snapshot helper: every insta snapshot of tetrapair lives in
//! `snapshots/` at the top of the repository, named by the caller.
//!
//! Each assertion also records its name under `$TETRAPAIR_SNAPSHOTS_USED`
//! (one empty file per name) when that variable is set, so that CI can
//! reject snapshot files no test refers to without needing `cargo-insta`
//! (`.ci/unreferenced-snapshots`).

/// Record that the snapshot `name` was asserted (see the module docs).
pub fn record_use(name: &str) {
    if let Some(dir) = std::env::var_os("TETRAPAIR_SNAPSHOTS_USED") {
        let dir = std::path::PathBuf::from(dir);
        std::fs::create_dir_all(&dir).expect("create the snapshot-use directory");
        std::fs::write(dir.join(format!("{name}.snap")), b"").expect("record a snapshot use");
    }
}

/// Assert that `text` matches the snapshot `name` in `snapshots/`.
#[macro_export]
macro_rules! assert_snap {
    ($name:expr, $text:expr) => {{
        $crate::common::snap::record_use(&$name);
        let mut settings = insta::Settings::clone_current();
        settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
        settings.set_prepend_module_to_snapshot(false);
        settings.set_omit_expression(true);
        settings.bind(|| insta::assert_snapshot!($name, $text));
    }};
}
