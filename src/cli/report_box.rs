//! `tetrapair report --box "A, B, C" --out DIR`: the report of a box
//! ([`crate::report::boxed`]: components, derived translations, the
//! singular poses with the ranges from BP, and a comparison with the
//! cube), written as report.md, report.json and report.html.

use super::limit::numeric_box;
use super::{check_writable_dir, Format, Output};
use crate::field::QMal;
use crate::mechanism::boxed::{self, BoxSpec};
use crate::mechanism::manifold::ManifoldBudget;
use crate::report::boxed::{build, write};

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
    let paths = match write(&report, dir) {
        Ok(p) => p,
        Err(e) => return fail(e.to_string()),
    };
    let code = if failed { 1 } else { 0 };
    let stdout = match format {
        Format::Json => super::json_text(&serde_json::json!({
            "box": report.box_,
            "verdict": report.verdict,
            "written": paths.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
        })),
        Format::Text => {
            let mut s = format!("box {}: verdict {}\n", report.box_.join(" x "), report.verdict);
            for p in &paths {
                s += &format!("wrote {}\n", p.display());
            }
            s
        }
    };
    Output::new(stdout, code)
}
