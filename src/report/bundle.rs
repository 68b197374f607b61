//! The report bundle written by `tetrapair report --out DIR`: `report.md`,
//! `report.json`, `report.html` and `figures/*.svg`, all rendered from one
//! verify run.
//!
//! Canonical form: files named as above; with timings off every byte is a
//! function of the code and the data files alone.

use super::svg::{all_figures, Figure};
use super::{errata, html, json, markdown};
use crate::error::Result;
use crate::proof::VerifyReport;
use std::path::{Path, PathBuf};

/// Every file of the bundle, rendered in memory: (relative path, contents).
pub fn render(r: &VerifyReport, timings: bool) -> Result<Vec<(String, String)>> {
    let figures: Vec<Figure> = all_figures(r)?;
    let errata = errata::errata(r);
    let view = super::view::view_data()?;
    let mut files = vec![
        ("report.md".to_string(), markdown::render(r, &errata, &figures, timings)),
        ("report.json".to_string(), json::report_json(r, &errata, &figures, timings) + "\n"),
        ("report.html".to_string(), html::render(r, &errata, &figures, &view, timings)),
    ];
    for f in &figures {
        files.push((format!("figures/{}", f.name), f.svg.clone()));
    }
    Ok(files)
}

/// Render and write the bundle under `dir` (created if missing), all or
/// nothing ([`super::files::write_all`]: no file is left half written);
/// returns the paths written.
pub fn write(r: &VerifyReport, dir: &Path, timings: bool) -> Result<Vec<PathBuf>> {
    super::files::write_all(dir, &render(r, timings)?)
}
