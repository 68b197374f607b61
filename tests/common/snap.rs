//! The one snapshot helper: every insta snapshot of tetrapair lives in
//! `snapshots/` at the top of the repository, named by the caller.

/// Assert that `text` matches the snapshot `name` in `snapshots/`.
#[macro_export]
macro_rules! assert_snap {
    ($name:expr, $text:expr) => {{
        let mut settings = insta::Settings::clone_current();
        settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
        settings.set_prepend_module_to_snapshot(false);
        settings.set_omit_expression(true);
        settings.bind(|| insta::assert_snapshot!($name, $text));
    }};
}
