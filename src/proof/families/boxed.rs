//! Proof family `boxed`: the claims B01–B04 of `data/BOX_CLAIMS.md` about
//! the box generalisation of Makai and Tarnai (arXiv 1807.01548), decided
//! by the box analysis of [`crate::mechanism::boxed`] (issue #12).
//!
//! Only the abstract of the paper was available to us; the claims are the
//! abstract's statements and the reading of the paper, and
//! BOX_CLAIMS.md says which is which. The family is generic over the
//! rational field ([`run_in`]); [`run`] uses malachite.

use crate::error::Result;
use crate::field::{QMal, RationalField};
use crate::mechanism::boxed::{self, symbolic, BoxSpec};
use crate::mechanism::constraints;
use crate::mechanism::manifold::{self, ManifoldBudget};
use crate::proof::family::{FamilyOutcome, Formula};
use crate::proof::verdict::{decide, ClaimResult, Exactness, Fact, Obligation, Verdict};
use std::time::Instant;

/// The perturbable inputs (for the mutation tests).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// The box standing for "any box" in B01 (a symbolic one).
    pub symbolic: String,
    /// The numeric boxes analysed beside it.
    pub numeric: Vec<String>,
    /// The number of cube components B02 compares with (C03's ten).
    pub cube_components: usize,
}

impl Input {
    /// The inputs of BOX_CLAIMS.md.
    pub fn paper() -> Self {
        Input {
            symbolic: "a, b, c".into(),
            numeric: vec!["1, 2, 3".into(), "2, 2, 3".into(), "1, 1, 2".into()],
            cube_components: 10,
        }
    }
}

/// The family on the paper's inputs, over malachite.
pub fn run() -> Result<FamilyOutcome> {
    run_in(QMal, &Input::paper())
}

/// The family on `input` over the rational field `coeff`.
pub fn run_in<Q: RationalField>(coeff: Q, input: &Input) -> Result<FamilyOutcome> {
    let budget = ManifoldBudget::default();
    let mut claims = Vec::new();
    let mut formulas = Vec::new();

    // B01: finite motions for every box: the three type I planes, proved
    // as identities in the half-sizes, pass through BP.
    let start = Instant::now();
    let spec = BoxSpec::parse(&input.symbolic).map_err(|e| crate::error::Error::Unsupported { what: e.to_string() })?;
    let f = symbolic::formulas(&spec, &budget)?;
    let mut obligations = Vec::new();
    let mut planes = 0;
    for (name, p) in &f {
        obligations.push(Obligation::check(
            format!(
                "{name}: {}, {}: all twelve residual numerators are the zero polynomial in the parameters and a1, a2, a3",
                p.quaternion_text(),
                p.translation_text()
            ),
            p.holds(),
        ));
        if name.starts_with("type I") && p.holds() {
            planes += 1;
            formulas.push(Formula {
                name: format!("box translation on {name} (half-sizes a1, a2, a3)"),
                text: p.translation_text(),
                latex: p.translation_latex(),
            });
        }
    }
    obligations.push(Obligation::count("type I planes of rotations proved for every box", 3, planes));
    // Negative control: the xy translation with a1 and a3 swapped (a1 and
    // a2 would be a symmetry of it).
    if let Some((_, xy)) = f.iter().find(|(n, _)| n == "type I xy") {
        let r = &xy.chart.ring;
        let n = r.nvars();
        let sw: Vec<_> = (0..n)
            .map(|i| match i {
                _ if i == n - 3 => r.gen(n - 1),
                _ if i == n - 1 => r.gen(n - 3),
                _ => r.gen(i),
            })
            .collect();
        let bad: [_; 3] = std::array::from_fn(|i| r.substitute(&xy.num[i], r, &sw).expect("same ring"));
        let res = boxed::proofs::residuals_on(&xy.chart, &bad, &xy.den)?;
        obligations.push(Obligation::check(
            "negative control: the xy translation with a1 and a3 swapped leaves a nonzero residual",
            res.iter().any(|(_, p)| !p.is_zero()),
        ));
    }
    let ok = obligations.iter().all(|o| o.checked());
    claims.push(ClaimResult::new(
        "B01",
        decide(Some(ok), false),
        "identities in the box's half-sizes",
        Exactness::Exact,
        start.elapsed().as_secs_f64(),
        "Every box is movable: the rotations about axes in each principal plane, with the derived translation (a rational function of the rotation and of a1, a2, a3), satisfy all twelve conditions identically in the sizes; each plane passes through BP (2 degrees of freedom).",
        obligations,
    ));

    // B02: the cube is the special case.
    let start = Instant::now();
    let cube = boxed::analyse(&BoxSpec::cube(), coeff.clone(), &budget)?;
    let model = manifold::linear_model(coeff.clone())?;
    let sys = constraints::derive(coeff.clone())?;
    let c03 = manifold::analyse(&model, &sys, &budget)?;
    let same_names = cube.components.iter().map(|c| &c.name).eq(c03.components.iter().map(|c| &c.name));
    let obligations = vec![
        Obligation::count("components of the box 2 × 2 × 2", input.cube_components, cube.components.len()),
        Obligation::check(
            "the box 2 × 2 × 2 has the minors, case analysis and component names of C03's cube",
            same_names && cube.analysis.minors == c03.minors && cube.analysis.cases == c03.cases,
        ),
        Obligation::check("every component of the box 2 × 2 × 2 is proved", cube.proved()),
    ];
    let ok = obligations.iter().all(|o| o.checked());
    claims.push(ClaimResult::new(
        "B02",
        decide(Some(ok), false),
        "the box pipeline at a = b = c",
        Exactness::Exact,
        start.elapsed().as_secs_f64(),
        "The cube (the authors' earlier work, the paper's C03) is the box with equal sizes: the box pipeline reproduces its ten components exactly.",
        obligations,
    ));

    // B03: all finite motions determined. Ours: computed; theirs: unknown
    // to us (only the abstract was found), so the comparison is open.
    let start = Instant::now();
    let mut facts = Vec::new();
    let mut obligations = Vec::new();
    let mut conics = 0;
    for b in &input.numeric {
        let spec = BoxSpec::parse(b).map_err(|e| crate::error::Error::Unsupported { what: e.to_string() })?;
        let an = boxed::analyse(&spec, coeff.clone(), &budget)?;
        conics += an.components.iter().filter(|c| c.short.as_ref().is_some_and(|s| s.holds)).count();
        obligations.push(Obligation::check(
            format!("box {b}: every component proved, minors and primes certified"),
            an.proved(),
        ));
        facts.push(Fact::new(
            format!("components of the box {b}"),
            an.components.iter().map(|c| format!("{} (dim {})", c.name, c.dimension)).collect::<Vec<_>>().join("; "),
        ));
    }
    let s = symbolic::analyse(&spec, &budget)?;
    obligations.push(Obligation::check("symbolic box: the specialisations agree and every proof holds", s.proved()));
    facts.push(Fact::new("generic components (by specialisation)", s.components.len()));
    for sc in &s.special_cases {
        facts.push(Fact::new(format!("special case {}", sc.condition.join(", ")), sc.components.join("; ")));
    }
    facts.push(Fact::new("conic components with a proved rational parameterisation and short b(q)", conics));
    let reason = format!(
        "Makai and Tarnai state that they determine all finite motions; their list was not available to compare (only the abstract was found). Computed, every component proved at the numeric boxes ({}): a generic box has 6 components (the three type I planes and the three half-turn translation planes); a box with a square face gets two more 1-dimensional components (rotations about axes in the two diagonal planes of that face, on a conic, not through BP), rationally parameterised through a rational point when there is one (2 × 2 × 3: (w, y, z) = (3, ∓2, 3)) with a short translation b(q); the cube gets the four body-diagonal lines instead. The symbolic list is by specialisation at {} random boxes; completeness over Q(a, b, c) is not proved.",
        input.numeric.join("; "),
        s.generic_at.len()
    );
    claims.push(
        ClaimResult::new(
            "B03",
            decide(None, false),
            "box pipeline at numeric boxes; symbolic by specialisation",
            Exactness::Exact,
            start.elapsed().as_secs_f64(),
            reason,
            obligations,
        )
        .with_facts(facts),
    );

    // B04: the three further generalisations of the abstract: not attempted.
    claims.push(ClaimResult::open(
        "B04",
        "the abstract's three further generalisations of the cube (with examples of finite motions) are not stated in the text available to us; not attempted",
    ));
    Ok(FamilyOutcome::new("boxed", claims, formulas))
}

/// The statements of B01–B04 (data/BOX_CLAIMS.md), for the text report.
pub const STATEMENTS: [(&str, &str); 4] = [
    ("B01", "the bar structure has finite motions for every rectangular box"),
    ("B02", "the cube is the special case of equal sizes (C03's ten components)"),
    ("B03", "all finite motions of the box mechanism are determined"),
    ("B04", "three further generalisations of the cube, with examples of finite motions"),
];

/// The text report of the family: one block per claim (verdict, method,
/// finding, obligations, facts) and a summary line; wall times unless
/// `timings` is false.
pub fn text(o: &FamilyOutcome, timings: bool) -> String {
    let mut out = String::from("box claims (data/BOX_CLAIMS.md; Makai and Tarnai, arXiv 1807.01548), family boxed\n\n");
    for c in &o.claims {
        let statement = STATEMENTS.iter().find(|(id, _)| *id == c.id()).map(|(_, s)| *s).unwrap_or("");
        out += &format!("{}  {}: {statement}\n", c.id(), c.verdict());
        out += &format!("  method: {}", c.method());
        if timings {
            out += &format!(" ({:.2} s)", c.seconds());
        }
        out += &format!("\n  finding: {}\n", c.finding());
        for ob in c.obligations() {
            out += &format!("  [{}] {}\n", if ob.checked() { "ok" } else { "FAILED" }, ob.statement());
        }
        for f in c.facts() {
            out += &format!("  fact: {}: {}\n", f.statement(), f.value());
        }
        out += "\n";
    }
    let count = |v: Verdict| o.claims.iter().filter(|c| c.verdict() == v).count();
    let (n, failed) = o.obligation_counts();
    out += &format!(
        "{} box claims: {} proved, {} corrected, {} refuted, {} open; {n} obligations, {failed} failed\n",
        o.claims.len(),
        count(Verdict::Proved),
        count(Verdict::Corrected),
        count(Verdict::Refuted),
        count(Verdict::Open)
    );
    out
}

/// The JSON report: `{"family": "boxed", "claims": [...]}` (the claims as
/// `verify --format json` writes its own), untimed when `timings` is false.
pub fn json(o: &FamilyOutcome, timings: bool) -> serde_json::Value {
    let claims: Vec<ClaimResult> =
        o.claims.iter().map(|c| if timings { c.clone() } else { c.clone().untimed() }).collect();
    serde_json::json!({ "family": "boxed", "claims": claims })
}

/// The whole `main` of the proof binary `box-claims` on its arguments
/// (`--format text|json`, `--backend malachite|num`, `--no-timings`,
/// `--quiet`): exit status 0 when every obligation checked (open claims
/// included), 1 when one failed, 2 on a bad argument or an internal error.
pub fn main_with_args(args: &[String]) -> i32 {
    let mut json_out = false;
    let mut num = false;
    let mut timings = true;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let (key, inline) = match a.split_once('=') {
            Some((k, v)) => (k, Some(v.to_string())),
            None => (a.as_str(), None),
        };
        let mut value = || inline.clone().or_else(|| it.next().cloned());
        match key {
            "--format" => match value().as_deref() {
                Some("json") => json_out = true,
                Some("text") => json_out = false,
                v => return usage(&format!("--format: expected text or json, got {v:?}")),
            },
            "--backend" => match value().as_deref() {
                Some("malachite") => num = false,
                Some("num") => num = true,
                v => return usage(&format!("--backend: expected malachite or num, got {v:?}")),
            },
            "--no-timings" => timings = false,
            "--quiet" => {}
            "-h" | "--help" => {
                println!("box-claims: decide the box claims B01-B04 of data/BOX_CLAIMS.md\n\nOptions: --format text|json, --backend malachite|num, --no-timings, --quiet");
                return 0;
            }
            other => return usage(&format!("unknown argument `{other}`")),
        }
    }
    let outcome = if num { run_in(crate::field::QNum, &Input::paper()) } else { run_in(QMal, &Input::paper()) };
    let o = match outcome {
        Ok(o) => o,
        Err(e) => {
            eprintln!("box-claims: internal error: {e}");
            return 2;
        }
    };
    if json_out {
        println!("{}", serde_json::to_string_pretty(&json(&o, timings)).expect("plain data serializes"));
    } else {
        print!("{}", text(&o, timings));
    }
    let (_, failed) = o.obligation_counts();
    if failed == 0 {
        0
    } else {
        1
    }
}

fn usage(msg: &str) -> i32 {
    eprintln!("box-claims: {msg}");
    2
}
