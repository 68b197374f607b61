//! The `tetrapair` command line: `verify` (the default) runs every proof
//! family and prints the verdict table.

use clap::{Parser, Subcommand};

/// `println!` that ignores a closed stdout (a pipe into `head`).
macro_rules! outln {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout().lock(), $($t)*);
    }};
}
use std::process::ExitCode;
use tetrapair::proof::registry;
use tetrapair::report::console::{run_and_print, Format, VerifyOptions};

/// Exact verification of the equilateral tetrahedral mechanism
/// (Zsombor-Murray & Hyder, 1992).
///
/// Without a subcommand, runs `verify`: every proof family, then the
/// verdict table of claims C01–C21 (proved, corrected, refuted, open).
/// Exit status: 0 when every obligation checked, 1 when one failed, 2 on
/// bad input.
#[derive(Parser, Debug)]
#[command(version, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    cmd: Option<Cmd>,
}

#[derive(Subcommand, Debug)]
enum Cmd {
    /// Run every proof family and print the verdict table.
    ///
    /// Each family prints one progress line on stderr as it finishes. The
    /// table lists every claim of CLAIMS.md; a claim no family decides yet
    /// is `open` with the reason "not yet implemented".
    Verify(VerifyArgs),
    /// List the proof families and the claims each decides.
    Families,
    /// Print (or write with --out) the C03 certificate script for SymPy or
    /// Singular: it rebuilds the model independently and rechecks the
    /// minors, factorisations and case analysis, printing OK per step.
    Certificate(CertificateArgs),
    /// Verify a candidate motion of your own, exactly.
    ///
    /// Give the rotation as an unnormalised quaternion (--quaternion "W, X,
    /// Y, Z", R = M(q)/|q|^2) or as a matrix (--rotation "R11, R12, ..., R33",
    /// checked first: R^T R = I and det R = 1 identically), and the
    /// translation b (--translation "BX, BY, BZ"). Entries are expressions
    /// in free parameters (any names) in the engine's syntax: + - * / ^,
    /// parentheses, rationals, and sqrt(n) for a positive integer n (one
    /// squarefree radicand per check). Example, Chen's type I motion in the
    /// xy plane:
    ///
    ///   tetrapair check --quaternion "w, x, y, 0"
    ///     --translation "-4*x*y^2/(w*(w^2+x^2+y^2)), 4*x^2*y/(w*(w^2+x^2+y^2)), -4*x*y/(w^2+x^2+y^2)"
    ///
    /// The answer is `proved` (all twelve residuals vanish identically) or
    /// `refuted` with an exact parameter point, the failing constraint and
    /// its exact value. Exit status: 0 proved, 1 refuted, 2 bad input.
    Check(CheckArgs),
    /// Run every proof family, print the verdict table, and write the report
    /// bundle: report.md, report.json, report.html (self-contained, MathML
    /// formulas, inline SVG) and figures/*.svg under --out (default `report`).
    Report(VerifyArgs),
    /// Print the exact catalog of singular poses: BP, CBP, CP, TV, TF, RBP.
    ///
    /// Each distinct pose with its quaternion (unnormalised), translation b,
    /// coincident vertex pairs (Qi=Pj) and whether it is physical (every
    /// paired edge meets its partner inside both closed segments).
    Poses(PosesArgs),
    /// The exact pose for an axis and an angle (type 1, I, 2 or 3 by the axis).
    ///
    /// Example: tetrapair pose --axis "1, 1, 1" --angle 60 (a TF).
    /// Exit status: 0 on success, 2 on bad input (an axis in no principal
    /// plane and on no body diagonal is bad input).
    Pose(PosesArgs),
    /// The physical angle range from BP about an axis (Eq. (5), C18).
    ///
    /// Example: tetrapair limit --axis "0, 1, 2" (type I: tan(theta/2) =
    /// sqrt(5)/4). Components are exact expressions (1, sqrt(2), 1/2) or
    /// decimals. Exit status 2 on bad input (an axis on no family is bad input).
    Limit(LimitArgs),
    /// The topology graph of the singular poses: nodes, checked motion
    /// edges, components (`--format dot` for graphviz).
    Topology(TopologyArgs),
}

#[derive(clap::Args, Debug)]
struct LimitArgs {
    /// The rotation axis "AX, AY, AZ".
    #[arg(long, allow_hyphen_values = true)]
    axis: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum GraphFormat {
    Text,
    Json,
    Dot,
}

#[derive(clap::Args, Debug)]
struct TopologyArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = GraphFormat::Text)]
    format: GraphFormat,
}

#[derive(clap::Args, Debug)]
struct PosesArgs {
    /// The rotation axis "AX, AY, AZ" (rational; `pose` only).
    #[arg(long, allow_hyphen_values = true)]
    axis: Option<String>,
    /// The angle in degrees (exact: 0, 30, 45, 60, 90, 120, 135, 150, 180, negatives).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "tan_half")]
    angle: Option<String>,
    /// tan(theta/2) as an exact expression, e.g. "sqrt(3)/3".
    #[arg(long, allow_hyphen_values = true)]
    tan_half: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

#[derive(clap::Args, Debug)]
struct CheckArgs {
    /// The rotation as an unnormalised quaternion "W, X, Y, Z".
    #[arg(long, conflicts_with = "rotation", required_unless_present = "rotation", allow_hyphen_values = true)]
    quaternion: Option<String>,
    /// The rotation as a matrix "R11, R12, R13, R21, ..., R33" (rows first).
    #[arg(long, allow_hyphen_values = true)]
    rotation: Option<String>,
    /// The translation "BX, BY, BZ".
    #[arg(long, allow_hyphen_values = true)]
    translation: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Rational backend for the arithmetic.
    #[arg(long, value_enum, default_value_t = BackendArg::Malachite)]
    backend: BackendArg,
}

#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum BackendArg {
    Malachite,
    Num,
}

#[derive(clap::Args, Debug, Default)]
struct VerifyArgs {
    /// Output format: a text table with findings, or one JSON object.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// No progress lines.
    #[arg(long)]
    quiet: bool,
    /// Also fail (exit 1) when a claim is still open.
    #[arg(long)]
    strict: bool,
    /// Omit timings (deterministic output).
    #[arg(long)]
    no_timings: bool,
    /// Only the families deciding these claims (e.g. `--claim C05`).
    #[arg(long = "claim", value_name = "ID")]
    claims: Vec<String>,
    /// Also write the report bundle (report.md, report.json, report.html,
    /// figures/) into this directory.
    #[arg(long, value_name = "DIR")]
    out: Option<std::path::PathBuf>,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let code = match cli.cmd {
        None => verify(VerifyArgs::default()),
        Some(Cmd::Verify(a)) => verify(a),
        Some(Cmd::Check(a)) => check(a),
        Some(Cmd::Report(mut a)) => {
            a.out.get_or_insert_with(|| "report".into());
            verify(a)
        }
        Some(Cmd::Poses(a)) => poses(a, false),
        Some(Cmd::Pose(a)) => poses(a, true),
        Some(Cmd::Certificate(a)) => certificate(a),
        Some(Cmd::Limit(a)) => limit(a),
        Some(Cmd::Topology(a)) => topology(a),
        Some(Cmd::Families) => {
            for f in registry::families() {
                outln!("{:<20} {:<24} {}", f.name, f.claims.join(","), f.description);
            }
            0
        }
    };
    ExitCode::from(code as u8)
}

fn verify(a: VerifyArgs) -> i32 {
    let mut families = registry::families();
    if !a.claims.is_empty() {
        let mut ids = Vec::new();
        for c in &a.claims {
            match tetrapair::proof::claim(c) {
                Ok(cl) => ids.push(cl.id),
                Err(e) => {
                    eprintln!("tetrapair: {e}");
                    return 2;
                }
            }
        }
        families.retain(|f| f.claims.iter().any(|c| ids.iter().any(|i| i == c)));
    }
    let opts = VerifyOptions { format: a.format, quiet: a.quiet, strict: a.strict, no_timings: a.no_timings };
    let (report, code) = run_and_print(&families, &opts);
    match &a.out {
        Some(dir) => write_bundle(&report, dir, !a.no_timings, code),
        None => code,
    }
}

/// Write the report bundle into `dir`; exit status `code`, or 2 when a file
/// cannot be written.
fn write_bundle(report: &tetrapair::proof::VerifyReport, dir: &std::path::Path, timings: bool, code: i32) -> i32 {
    match tetrapair::report::bundle::write(report, dir, timings) {
        Ok(paths) => {
            eprintln!("wrote {} files under {}", paths.len(), dir.display());
            code
        }
        Err(e) => {
            eprintln!("tetrapair report: {e}");
            2
        }
    }
}

/// Split a comma-separated list at top-level commas (not inside
/// parentheses).
fn split_list(text: &str) -> Vec<String> {
    let (mut out, mut cur, mut depth) = (Vec::new(), String::new(), 0i32);
    for c in text.chars() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ => {}
        }
        if c == ',' && depth == 0 {
            out.push(cur.trim().to_string());
            cur.clear();
        } else {
            cur.push(c);
        }
    }
    out.push(cur.trim().to_string());
    out
}

fn list<const N: usize>(what: &str, text: &str) -> Result<[String; N], String> {
    let v = split_list(text);
    let n = v.len();
    v.try_into().map_err(|_| format!("{what} needs {N} comma-separated entries, got {n}"))
}

fn check(a: CheckArgs) -> i32 {
    use tetrapair::mechanism::check::{check, Backend, CheckInput, RotationInput};
    let json = a.format == Format::Json;
    let fail = |msg: String| {
        eprintln!("tetrapair check: {msg}");
        if json {
            outln!("{}", serde_json::json!({ "error": msg }));
        }
        2
    };
    let rotation = match (&a.quaternion, &a.rotation) {
        (Some(q), _) => match list::<4>("--quaternion", q) {
            Ok(v) => RotationInput::Quaternion(v),
            Err(e) => return fail(e),
        },
        (None, Some(r)) => match list::<9>("--rotation", r) {
            Ok(v) => RotationInput::Matrix(v),
            Err(e) => return fail(e),
        },
        (None, None) => return fail("give --quaternion or --rotation".into()),
    };
    let translation = match list::<3>("--translation", &a.translation) {
        Ok(v) => v,
        Err(e) => return fail(e),
    };
    let backend = match a.backend {
        BackendArg::Malachite => Backend::Malachite,
        BackendArg::Num => Backend::Num,
    };
    let report = match check(&CheckInput { rotation, translation }, backend) {
        Ok(r) => r,
        Err(e) => return fail(e.to_string()),
    };
    if json {
        let mut obj = serde_json::json!({
            "verdict": report.verdict,
            "field": report.field,
            "parameters": report.parameters,
            "constraints": report.constraints,
        });
        if let Some(w) = &report.witness {
            let point: serde_json::Map<String, serde_json::Value> =
                w.point.iter().map(|(k, v)| (k.clone(), serde_json::Value::String(v.clone()))).collect();
            obj["witness"] = serde_json::json!({ "point": point, "constraint": w.constraint, "value": w.value });
        }
        outln!("{}", serde_json::to_string_pretty(&obj).expect("serializable"));
    } else {
        outln!("verdict: {}", report.verdict);
        outln!("field: {}; parameters: {}", report.field, report.parameters.join(", "));
        for c in &report.constraints {
            outln!("  {:<12} {}", c.name, if c.zero { "vanishes identically" } else { "NONZERO" });
        }
        if let Some(w) = &report.witness {
            let pt: Vec<String> = w.point.iter().map(|(k, v)| format!("{k} = {v}")).collect();
            outln!("witness: at {} the residual of {} is {}", pt.join(", "), w.constraint, w.value);
        }
    }
    match report.verdict {
        tetrapair::proof::Verdict::Proved => 0,
        _ => 1,
    }
}

/// `tetrapair poses` (the catalog) and `tetrapair pose` (one axis and angle).
fn poses(a: PosesArgs, single: bool) -> i32 {
    use tetrapair::mechanism::poses::{axis, catalog};
    let json = a.format == Format::Json;
    let cmd = if single { "pose" } else { "poses" };
    let fail = |msg: String| {
        eprintln!("tetrapair {cmd}: {msg}");
        if json {
            outln!("{}", serde_json::json!({ "error": msg }));
        }
        2
    };
    let value = if single {
        let Some(ax) = &a.axis else { return fail("give --axis \"AX, AY, AZ\"".into()) };
        let ax = match list::<3>("--axis", ax) {
            Ok(v) => v,
            Err(e) => return fail(e),
        };
        let angle = match (&a.angle, &a.tan_half) {
            (Some(d), _) => axis::AngleInput::Degrees(d.clone()),
            (None, Some(t)) => axis::AngleInput::TanHalf(t.clone()),
            (None, None) => return fail("give --angle DEG or --tan-half EXPR".into()),
        };
        match axis::pose_for(&ax, &angle).and_then(|(f, p, fam)| axis::pose_json(&f, &p, fam)) {
            Ok(v) => v,
            Err(e) => return fail(e.to_string()),
        }
    } else {
        if a.axis.is_some() || a.angle.is_some() || a.tan_half.is_some() {
            return fail("--axis, --angle and --tan-half belong to `tetrapair pose`".into());
        }
        match catalog::catalog(tetrapair::field::QMal) {
            Ok(c) => axis::catalog_json(&c),
            Err(e) => return fail(e.to_string()),
        }
    };
    if json {
        outln!("{}", serde_json::to_string_pretty(&value).expect("serializable"));
        return 0;
    }
    let s = |v: &serde_json::Value| {
        v.as_array()
            .map(|a| a.iter().map(|x| x.as_str().unwrap_or("").to_string()).collect::<Vec<_>>().join(", "))
            .unwrap_or_default()
    };
    if single {
        outln!("family: {}; field: {}", value["family"].as_str().unwrap_or(""), value["field"].as_str().unwrap_or(""));
        outln!("quaternion: ({})", s(&value["quaternion"]));
        outln!("b: ({})", s(&value["b"]));
        for v in value["vertices"].as_array().into_iter().flatten() {
            outln!("{}' = ({})  ~ ({})", v["name"].as_str().unwrap_or(""), s(&v["exact"]), s(&v["decimal"]));
        }
        for p in value["pairs"].as_array().into_iter().flatten() {
            outln!(
                "  {:<12} {:<18} lambda = {}, mu = {}",
                p["pair"].as_str().unwrap_or(""),
                p["meet"].as_str().unwrap_or(""),
                p["lambda"].as_str().unwrap_or("-"),
                p["mu"].as_str().unwrap_or("-")
            );
        }
        outln!("coincident: {}", s(&value["coincident"]));
        outln!("constraints satisfied: {}; physical: {}", value["constraints_satisfied"], value["physical"]);
    } else {
        for p in value["poses"].as_array().into_iter().flatten() {
            outln!(
                "{:<22} {:<4} q = ({}); b = ({}); {}; physical: {}",
                p["name"].as_str().unwrap_or(""),
                p["class"].as_str().unwrap_or(""),
                s(&p["quaternion"]),
                s(&p["b"]),
                s(&p["coincident"]),
                p["physical"]
            );
        }
    }
    0
}

/// Arguments of `certificate`.
#[derive(clap::Args, Debug)]
struct CertificateArgs {
    /// The target system: sympy or singular.
    #[arg(long)]
    system: String,
    /// Write the script to this file instead of stdout.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

/// `certificate`: the C03 certificate script (exit 2 on a bad system name).
fn certificate(a: CertificateArgs) -> i32 {
    use tetrapair::mechanism::manifold::certificate::{certificate_text, System};
    let Some(system) = System::from_name(&a.system) else {
        eprintln!("error: --system must be sympy or singular, not {:?}", a.system);
        return 2;
    };
    let text = match certificate_text(system) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    match a.out {
        Some(path) => match std::fs::write(&path, text) {
            Ok(()) => 0,
            Err(e) => {
                eprintln!("error: writing {}: {e}", path.display());
                1
            }
        },
        None => {
            outln!("{text}");
            0
        }
    }
}

/// `tetrapair limit --axis`: the physical range from BP about an axis.
fn limit(a: LimitArgs) -> i32 {
    let json = a.format == Format::Json;
    let fail = |msg: String| {
        eprintln!("tetrapair limit: {msg}");
        if json {
            outln!("{}", serde_json::json!({ "error": msg }));
        }
        2
    };
    let ax = match list::<3>("--axis", &a.axis) {
        Ok(v) => v,
        Err(e) => return fail(e),
    };
    let sys = match tetrapair::mechanism::constraints::derive(tetrapair::field::QMal) {
        Ok(s) => s,
        Err(e) => return fail(e.to_string()),
    };
    let r = match tetrapair::mechanism::range::range(&sys, &ax) {
        Ok(r) => r,
        Err(e) => return fail(e.to_string()),
    };
    if json {
        outln!("{}", serde_json::to_string_pretty(&r.to_json()).expect("serializable"));
    } else {
        outln!("family: {}; axis: ({})", r.family, r.axis.join(", "));
        outln!("theta_max = {:.6} deg, tan(theta/2) = {}", r.theta_max_deg, r.tan_half);
        outln!("ends at: {} ({})", r.kind, r.coincident.join(", "));
    }
    0
}

/// `tetrapair topology`: the graph of singular poses.
fn topology(a: TopologyArgs) -> i32 {
    let built = tetrapair::mechanism::poses::catalog::catalog(tetrapair::field::QMal)
        .and_then(|c| tetrapair::proof::families::topology::topology_data(&c));
    let (graph, value, _) = match built {
        Ok(x) => x,
        Err(e) => {
            eprintln!("tetrapair topology: {e}");
            return 2;
        }
    };
    match a.format {
        GraphFormat::Json => outln!("{}", serde_json::to_string_pretty(&value).expect("serializable")),
        GraphFormat::Dot => outln!("{}", graph.to_dot().trim_end()),
        GraphFormat::Text => {
            for e in &graph.edges {
                let mark = if e.checked { "checked" } else { "FAILED" };
                let cont = if e.continuous { "" } else { " (passes a pole)" };
                outln!(
                    "{:<18} -> {:<22} {:<28} {}{}",
                    e.from,
                    e.to,
                    tetrapair::mechanism::topology::edge_label(e),
                    mark,
                    cont
                );
            }
            for (i, c) in graph.components().iter().enumerate() {
                outln!("component {}: {} poses", i + 1, c.len());
            }
            for (i, c) in value.real_components.iter().enumerate() {
                let names: Vec<&str> = c.iter().map(String::as_str).collect();
                let shown = if names.len() > 4 { format!("{} poses", names.len()) } else { names.join(", ") };
                outln!("real component {} (complete real motions, poles removed): {}", i + 1, shown);
            }
        }
    }
    if graph.all_checked() {
        0
    } else {
        1
    }
}
