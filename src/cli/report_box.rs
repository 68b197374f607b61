//! `tetrapair report --box "A, B, C" --out DIR`: the report of a box
//! ([`crate::report::boxed`]: components, derived translations, the
//! singular poses with the ranges from BP, and a comparison with the
//! cube), written as report.md, report.json and report.html; and
//! `report --mechanism FILE` (or `--parallelepiped`) for a mechanism that
//! is not a box, the same report without the comparison (issue #23
//! item 5).

use super::limit::numeric_box;
use super::{check_writable_dir, Format, Output};
use crate::field::QMal;
use crate::mechanism::boxed::{self, BoxSpec};
use crate::mechanism::manifold::ManifoldBudget;
use crate::report::boxed::{build, build_mechanism, write, BoxReport};

/// Write the report of the box `text` under `out` (`cmd` names the
/// command in messages). Exit 0 when every component is proved, 1 when a
/// component's proof fails, 2 on bad input or a failed write.
pub fn run(cmd: &str, text: &str, dir: &std::path::Path, format: Format) -> Output {
    let fail = |msg: String| Output::error(cmd, &msg, format);
    let spec = match numeric_box(Some(text)) {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    if let Err(e) = check_writable_dir(dir) {
        return fail(e);
    }
    let budget = ManifoldBudget::default();
    let report = boxed::analyse(&spec, QMal, &budget).and_then(|an| {
        let cube = boxed::analyse(&BoxSpec::cube(), QMal, &budget)?;
        let failed = an.failed();
        Ok((build(&an, &cube)?, failed))
    });
    let (report, failed) = match report {
        Ok(r) => r,
        Err(e) => return fail(e.to_string()),
    };
    finish(cmd, &report, failed, dir, format)
}

/// Write the report of the mechanism `m` (named `label`), which is not a
/// box, under `dir`; exit codes as [`run`].
pub fn run_mechanism(
    cmd: &str,
    label: &str,
    m: &crate::mechanism::Mechanism,
    dir: &std::path::Path,
    format: Format,
) -> Output {
    let fail = |msg: String| Output::error(cmd, &format!("{label}: {msg}"), format);
    if let Err(e) = check_writable_dir(dir) {
        return Output::error(cmd, &e, format);
    }
    let report = boxed::analyse_mechanism(m, QMal, &ManifoldBudget::default()).and_then(|an| {
        let failed = an.failed();
        Ok((build_mechanism(&an, label)?, failed))
    });
    match report {
        Ok((report, failed)) => finish(cmd, &report, failed, dir, format),
        Err(e) => fail(e.to_string()),
    }
}

/// Write `report` under `dir` and say what was written: exit 1 when a
/// component's proof failed, 2 when a write failed.
fn finish(cmd: &str, report: &BoxReport, failed: bool, dir: &std::path::Path, format: Format) -> Output {
    let paths = match write(report, dir) {
        Ok(p) => p,
        Err(e) => return Output::error(cmd, &e.to_string(), format),
    };
    let code = if failed { 1 } else { 0 };
    let written: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
    let stdout = match (format, &report.mechanism) {
        (Format::Json, None) => super::json_text(&serde_json::json!({
            "box": report.box_,
            "verdict": report.verdict,
            "written": written,
        })),
        (Format::Json, Some(m)) => super::json_text(&serde_json::json!({
            "mechanism": m.name,
            "verdict": report.verdict,
            "written": written,
        })),
        (Format::Text, _) => {
            let what = match &report.mechanism {
                Some(m) => format!("mechanism {}", m.name),
                None => format!("box {}", report.box_.join(" x ")),
            };
            let mut s = format!("{what}: verdict {}\n", report.verdict);
            for p in &written {
                s += &format!("wrote {p}\n");
            }
            s
        }
    };
    Output::new(stdout, code)
}
