//! The JSON form of a verify run. Schema (version 1):
//! `{"schema": 1, "claims": [{"id", "verdict", "method", "exactness",
//! "seconds", "finding", "obligations": [{"statement", "checked",
//! "witness"?}]}], "formulas": [{"name", "text", "latex"}], "families":
//! [{"name", "seconds", "obligations", "failed"}]}`.

use crate::proof::VerifyReport;
use serde::Serialize;

/// The schema version of the JSON output.
pub const SCHEMA_VERSION: u32 = 1;

#[derive(Serialize)]
struct Versioned<'a> {
    schema: u32,
    #[serde(flatten)]
    report: &'a VerifyReport,
}

/// The report as pretty JSON.
pub fn to_json(r: &VerifyReport) -> String {
    serde_json::to_string_pretty(&Versioned { schema: SCHEMA_VERSION, report: r })
        .expect("report types serialize without error")
}

/// The report as JSON with every `seconds` field set to zero (for
/// snapshots).
pub fn to_json_untimed(r: &VerifyReport) -> String {
    let mut r = r.clone();
    for c in &mut r.claims {
        c.seconds = 0.0;
    }
    for f in &mut r.families {
        f.seconds = 0.0;
    }
    to_json(&r)
}
