//! Proof family `boxed`: the claims B01–B04 of `data/BOX_CLAIMS.md` about
//! the box generalisation of Makai and Tarnai (arXiv 1807.01548), decided
//! by the box analysis of [`crate::mechanism::boxed`] (issue #12).
//!
//! Only the abstract of the paper was available to us; the claims are the
//! abstract's statements and the reading of the paper, and
//! BOX_CLAIMS.md says which is which. The family is generic over the
//! rational field ([`run_in`]); [`run`] uses malachite.

use crate::error::Result;
use crate::field::{QMal, RationalField, Ring};
use crate::mechanism::boxed::function_field::{self, ParamBox};
use crate::mechanism::boxed::{self, symbolic, BoxSpec};
use crate::mechanism::constraints;
use crate::mechanism::labels::Plane;
use crate::mechanism::linkage::Mechanism;
use crate::mechanism::manifold::components::{ComponentId, FamilyId};
use crate::mechanism::manifold::{self, ManifoldBudget};
use crate::poly::{Order, PolyRing};
use crate::proof::family::{FamilyOutcome, Formula};
use crate::proof::side::SideClaims;
use crate::proof::verdict::{decide, ClaimResult, Exactness, Fact, Obligation};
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
    /// The mechanism B02 runs the box pipeline on as the box 2 × 2 × 2
    /// (the cube; another box only in the mutation tests).
    pub cube: Mechanism,
    /// How deep B03 analyses special cases over their function fields
    /// ([`function_field::MAX_CASE_DEPTH`]; smaller only to save time in
    /// mutation tests, which then leave B03 open).
    pub case_depth: usize,
    /// Whether B03 analyses the special conditions that are rational
    /// curves of sizes over their function fields Q(t) (the paper's input;
    /// off only to save time in tests, which then leave B03 open).
    pub curves: bool,
    /// The claims to decide (`B01` …); empty: all. A claim left out is not
    /// computed (B03's analysis over Q(a) is most of the cost) and not
    /// reported.
    pub only: Vec<String>,
}

/// The box claims' identifiers, in order.
pub const CLAIM_IDS: [&str; 4] = ["B01", "B02", "B03", "B04"];

impl Input {
    /// The inputs of BOX_CLAIMS.md.
    pub fn paper() -> Self {
        Input {
            symbolic: "a, b, c".into(),
            numeric: vec!["1, 2, 3".into(), "2, 2, 3".into(), "1, 1, 2".into()],
            cube_components: 10,
            cube: Mechanism::cube(),
            case_depth: function_field::MAX_CASE_DEPTH,
            curves: true,
            only: Vec::new(),
        }
    }
    /// Whether the claim `id` is to be decided.
    pub fn wants(&self, id: &str) -> bool {
        self.only.is_empty() || self.only.iter().any(|c| c == id)
    }
}

/// The family on the paper's inputs, over malachite.
pub fn run() -> Result<FamilyOutcome> {
    run_in(QMal, &Input::paper())
}

/// The family on `input` over the backend's rational field: [`run_in`]
/// compiled once in the library for both backends, so that a caller (the
/// binary, a test) does not compile the box claims' analyses again.
pub fn run_on(backend: crate::proof::Backend, input: &Input) -> Result<FamilyOutcome> {
    match backend {
        crate::proof::Backend::Malachite => run_in(QMal, input),
        crate::proof::Backend::Num => run_in(crate::field::QNum, input),
    }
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
    for (id, name, p) in &f {
        obligations.push(Obligation::check(
            format!(
                "{name}: {}, {}: all twelve residual numerators are the zero polynomial in the parameters and a1, a2, a3",
                p.quaternion_text(),
                p.translation_text()
            ),
            p.holds(),
        ));
        if matches!(id, ComponentId::Family(FamilyId::TypeI(_))) && p.holds() {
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
    if let Some((_, _, xy)) = f.iter().find(|(id, _, _)| *id == ComponentId::Family(FamilyId::TypeI(Plane::Xy))) {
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
    let model = manifold::linear_model(coeff.clone())?;
    let sys = constraints::derive(coeff.clone())?;
    let c03 = manifold::analyse(&model, &sys, &budget)?;
    // A box pipeline that breaks on its input (a faulty mechanism) fails
    // B02's obligations, naming the error, rather than the family.
    let result = boxed::analyse_mechanism(&input.cube, coeff.clone(), &budget).map(|mut an| {
        an.spec = Some(BoxSpec::cube());
        an
    });
    let completed = result.is_ok();
    let obligations = match result {
        Ok(cube) => {
            let same_names = cube.components.iter().map(|c| &c.name).eq(c03.components.iter().map(|c| &c.name));
            vec![
                Obligation::count("components of the box 2 × 2 × 2", input.cube_components, cube.components.len()),
                Obligation::check(
                    "the box 2 × 2 × 2 has the minors, case analysis and component names of C03's cube",
                    same_names && cube.analysis.minors == c03.minors && cube.analysis.cases == c03.cases,
                ),
                Obligation::check("every component of the box 2 × 2 × 2 is proved", cube.proved()),
            ]
        }
        Err(e) => {
            vec![Obligation::check(format!("the box pipeline runs on the box 2 × 2 × 2 ({e})"), completed)]
        }
    };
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

    // B03: all finite motions determined: the case analysis over the
    // function field Q(a1, a2, a3), proved complete, its special cases
    // derived and analysed; cross-checked at the numeric boxes.
    if input.wants("B03") {
        let start = Instant::now();
        let mut facts = Vec::new();
        let mut obligations = Vec::new();
        let opts = budget.groebner();
        let bx = ParamBox::of_spec(&spec);
        let field = function_field::analyse_with_curves(&bx, coeff.clone(), &opts, input.case_depth, input.curves)?;
        obligations.push(Obligation::check(
        format!(
            "over Q(a1, a2, a3): each of the {} decompositions of the case analysis is complete (every prime contains its generators; every product of one generator per prime lies in the radical, Rabinowitsch over Q(a))",
            field.decompositions.len()
        ),
        field.complete(),
    ));
        obligations.push(Obligation::check(
        "the linear model is homogeneous in the half-sizes: at h = l*a every row's A is l^2 times and its c l^3 times the row at a, identically (so ranks and rotations depend on the sizes up to scale only; a curve of sizes is one parameter t)",
        function_field::model_is_homogeneous(coeff.clone())?,
    ));
        special_curves(&field, &opts, &mut obligations, &mut facts)?;
        let mut conics = 0;
        let target = PolyRing::new(coeff.clone(), &["w", "x", "y", "z"], Order::Grevlex)?;
        let k = coeff.clone();
        for b in &input.numeric {
            let spec = BoxSpec::parse(b).map_err(|e| crate::error::Error::Unsupported { what: e.to_string() })?;
            let an = boxed::analyse(&spec, coeff.clone(), &budget)?;
            conics += an.components.iter().filter(|c| c.short.as_ref().is_some_and(|s| s.holds())).count();
            obligations.push(Obligation::check(
                format!("box {b}: every component proved, minors and primes certified"),
                an.proved(),
            ));
            facts.push(Fact::new(
                format!("components of the box {b}"),
                an.components
                    .iter()
                    .map(|c| format!("{} (dim {})", c.name, c.dimension))
                    .collect::<Vec<_>>()
                    .join("; "),
            ));
            let half = an.mechanism.box_half_sizes().ok_or_else(|| crate::error::Error::Unsupported {
                what: "the box family on a mechanism that is not a box".into(),
            })?;
            let at: Vec<Q::Elem> = half.iter().map(|h| k.from_rational(h)).collect();
            let numeric: Vec<_> =
                an.analysis.cases.components.iter().map(|c| (c.rank, c.piece.prime.basis.clone())).collect();
            match field.covering(&at)? {
                Some((cover, vals)) => {
                    let (all, extra) = cover.cross_check(&target, &vals, &numeric, &opts)?;
                    obligations.push(Obligation::check(
                    format!(
                        "box {b}: every numeric component is the specialisation of a component over the function field of half-sizes ({})",
                        cover.box_.half_texts().join(", ")
                    ),
                    all,
                ));
                    if !extra.is_empty() {
                        facts.push(Fact::new(
                            format!("box {b}: components over the function field the numeric pipeline does not list"),
                            extra.join("; "),
                        ));
                    }
                }
                None => facts.push(Fact::new(format!("box {b}"), "on a special case not analysed")),
            }
        }
        // Negative controls: a decomposition with a prime dropped, or with a
        // prime replaced by one that does not contain the generators, is
        // rejected by the completeness proof.
        if let Some(d) = field.decompositions.iter().find(|d| d.primes.len() > 1) {
            let ring = &field.ring;
            let params = crate::poly::groebner::decompose::Params { nx: 4 };
            let mut sink = Vec::new();
            let dropped = function_field::completeness(ring, params, &d.gens, &d.primes[1..], &opts, &mut sink)?;
            obligations.push(Obligation::check(
            format!(
                "negative control: the first decomposition without its prime {} is not complete (the radical membership fails)",
                d.primes[0].to_text(ring)
            ),
            !dropped.radical,
        ));
            let mut wrong = d.primes.clone();
            let x = ring.gen(1);
            let y = ring.gen(2);
            wrong[0].basis = vec![ring.sub(&x, &y)];
            let perturbed = function_field::completeness(ring, params, &d.gens, &wrong, &opts, &mut sink)?;
            obligations.push(Obligation::check(
            format!("negative control: the first decomposition with {} replaced by [x - y] is rejected (x - y does not contain the generators)", d.primes[0].to_text(ring)),
            !perturbed.contains,
        ));
        }
        facts.push(Fact::new("components over Q(a1, a2, a3)", field.components_text()));
        facts.push(Fact::new("every prime over Q(a1, a2, a3) certified", field.certified));
        facts.push(Fact::new(
            "special conditions (irreducible factors in Q[a] that may vanish at positive sizes)",
            field.conditions.iter().map(|p| format!("{} = 0", field.ring.fmt_elem(p))).collect::<Vec<_>>().join("; "),
        ));
        facts.push(Fact::new(
            "factors set aside (no zero at positive sizes)",
            field.excluded.iter().map(|p| field.ring.fmt_elem(p)).collect::<Vec<_>>().join("; "),
        ));
        facts.push(Fact::new("boxes analysed over their function fields (generic and special cases)", field.boxes()));
        let points_covered = special_points(&field, coeff.clone(), &budget, &mut obligations, &mut facts)?;
        let missing = field.missing();
        facts.push(Fact::new(
            "what stands in the way of completeness for every box",
            if missing.is_empty() { "nothing".to_string() } else { missing.join("; ") },
        ));
        facts.push(Fact::new("conic components with a proved rational parameterisation and short b(q)", conics));
        let ok = obligations.iter().all(|o| o.checked());
        let proved = ok && (field.proved() || (field.proved_except_points() && points_covered));
        let reason = if proved {
            format!(
                "Computed over Q(a1, a2, a3) and proved complete, every special case analysed (the square faces, the cube, the three quartics over their function fields Q(t), and the three single boxes (sqrt2, sqrt2, 1), (1, sqrt2, sqrt2), (sqrt2, 1, sqrt2) over Q(sqrt2)): the list of components is complete for every box. The generic box has {} components; on the quartics 1/a_i^2 = 1/a_j^2 + 1/a_k^2 four more (single rotations with a line of translations).",
                field.components.len()
            )
        } else {
            format!(
            "Computed over Q(a1, a2, a3), not by specialisation: the generic box has {} components, every decomposition proved complete over the function field; among them a 1-dimensional rank-3 component on two quadrics (not through BP; a curve of genus 1 of rotations) which the numeric pipeline lists and proves at 1 × 2 × 3 (real: an exact point in a biquadratic field; by normal forms modulo its two quadrics; until commit 6eb774a (2026-12-17) the numeric case analysis discarded it as \"no real point found\"); at a square face a1 = a2 it becomes the two conics x = ±y, and at the cube the four body-diagonal lines. Not proved for every box: {}. Makai and Tarnai's list was not available to compare.",
            field.components.len(),
            missing.join("; ")
        )
        };
        claims.push(
            ClaimResult::new(
                "B03",
                decide(if proved { Some(true) } else { None }, false),
                "case analysis over Q(a1, a2, a3), proved complete; cross-checked at numeric boxes",
                Exactness::Exact,
                start.elapsed().as_secs_f64(),
                reason,
                obligations,
            )
            .with_facts(facts),
        );
    }

    // B04: the three further generalisations of the abstract: not attempted.
    claims.push(ClaimResult::open(
        "B04",
        "the abstract's three further generalisations of the cube (with examples of finite motions) are not stated in the text available to us; not attempted",
    ));
    claims.retain(|c| input.wants(c.id()));
    Ok(FamilyOutcome::new("boxed", claims, formulas))
}

/// The special points of B03's analysis (conditions left at boxes with two
/// parameters: finitely many boxes up to scale each, [`FieldAnalysis::special_points`])
/// matched by their ideals of size ratios against the single boxes
/// (√2, √2, 1), (1, √2, √2), (√2, 1, √2); facts for each, and whether
/// every one is such a box whose analysis is proved. A negative control:
/// the box (√3, √3, 1) matches none.
///
/// [`FieldAnalysis::special_points`]: function_field::FieldAnalysis::special_points
fn special_points<Q: RationalField>(
    field: &function_field::FieldAnalysis<Q>,
    coeff: Q,
    budget: &ManifoldBudget,
    obligations: &mut Vec<Obligation>,
    facts: &mut Vec<Fact>,
) -> Result<bool> {
    let names = function_field::SQRT2_BOXES;
    let sb = function_field::special_boxes(field, coeff, budget)?;
    for (p, hit) in &sb.points {
        facts.push(Fact::new(
            format!("special point {} = 0 at half-sizes ({})", p.condition, p.at.join(", ")),
            format!(
                "size ratios a1/a3, a2/a3 with ideal [{}]: {}",
                p.ratios.join(", "),
                match hit {
                    Some(i) => format!("the box {} up to scale", names[*i]),
                    None => "not one of the boxes analysed over Q(sqrt2)".to_string(),
                }
            ),
        ));
    }
    obligations.push(Obligation::check(
        format!(
            "negative control: the box (sqrt3, sqrt3, 1) (size ratios [{}]) is none of the {} special points",
            sb.control.join(", "),
            sb.points.len()
        ),
        sb.control_holds(),
    ));
    // Each of the three boxes as a mechanism over K = Q(√2)
    // (boxed::over_field): the case analysis by rank over K, a translation
    // over K on every kept component, proved.
    for (axis, (_, an)) in sb.boxes.iter().enumerate() {
        let name = names[axis];
        let unproved: Vec<String> =
            an.components.iter().filter(|c| !c.proved()).map(|c| format!("{}: {}", c.name, c.proof_text())).collect();
        obligations.push(Obligation::check(
            format!(
                "the box {name} over K = Q(sqrt2): every one of its {} components proved (the translation derived over K by Cramer's rule, the twelve residuals zero modulo its prime, which holds s^2 - 2){}",
                an.cases.components.len(),
                if unproved.is_empty() { String::new() } else { format!("; not proved: {}", unproved.join("; ")) }
            ),
            an.components_proved(),
        ));
        obligations.push(Obligation::check(
            format!("the box {name}: every kept prime and hole certified prime over K"),
            an.cases.certified,
        ));
        obligations.push(Obligation::check(
            format!(
                "the box {name}: reality decided (an exact real point at s = +sqrt2 on every kept component; n2 in the prime or a checked certificate on each of the {} discarded pieces)",
                an.cases.discarded.len()
            ),
            an.cases.reality_decided(&an.model)?,
        ));
        facts.push(Fact::new(
            format!("components of the box {name}"),
            an.components
                .iter()
                .map(|c| {
                    format!(
                        "{} (dim {} = {} + {}, rank {}{})",
                        c.name,
                        c.dimension,
                        c.rotation_dimension,
                        c.translation_dimension,
                        c.rank,
                        if c.through_bp { ", through BP" } else { "" }
                    )
                })
                .collect::<Vec<_>>()
                .join("; "),
        ));
        facts.push(Fact::new(
            format!("the box {name} is a special point of the analysis over Q(a)"),
            sb.points.iter().any(|(_, h)| *h == Some(axis)),
        ));
    }
    Ok(sb.covered())
}

/// The special conditions of `field` (recursively) analysed on a rational
/// parameterisation ([`function_field::CurveCase`]): their obligations
/// (the parameterisation lies on the condition, is birational onto a
/// smooth conic, every decomposition over Q(t) complete), facts, and two
/// negative controls (a perturbed parameterisation leaves a nonzero
/// value at an integer t; a decomposition over Q(t) with a prime dropped
/// is not complete).
fn special_curves<Q: RationalField>(
    field: &function_field::FieldAnalysis<Q>,
    opts: &crate::poly::groebner::Options,
    obligations: &mut Vec<Obligation>,
    facts: &mut Vec<Fact>,
) -> Result<()> {
    let mut controlled = false;
    for (case, f) in field.cases.iter().zip(&field.conditions) {
        let Some(cc) = &case.curve else {
            if let Some(sub) = &case.analysis {
                special_curves(sub, opts, obligations, facts)?;
            }
            continue;
        };
        let p = &cc.param;
        let cond = &case.condition;
        let shape = if p.inverse {
            "a conic in the inverse sizes c_i = 1/a_i, a = (c2*c3, c1*c3, c1*c2)"
        } else {
            "a conic in the sizes"
        };
        let k = p.ring.coeff();
        obligations.push(Obligation::check(
            format!(
                "{cond} = 0 ({shape}): a(t) = ({}) lies on it (f(a(t)) is the zero polynomial)",
                p.texts().join(", ")
            ),
            p.on_condition,
        ));
        obligations.push(Obligation::check(
            format!(
                "{cond} = 0: the conic is smooth (Gram determinant nonzero) and t -> a(t), through its rational point ({}), is birational (t = gamma/beta identically)",
                p.point.iter().map(|v| k.fmt_elem(v)).collect::<Vec<_>>().join(", ")
            ),
            p.rank3 && p.birational,
        ));
        facts.push(Fact::new(format!("{cond} = 0: admissible t (all sizes of one sign)"), cc.admissible.clone()));
        facts.push(Fact::new(
            format!("{cond} = 0: t = oo"),
            if cc.infinity_admissible {
                format!("admissible, analysed over Q, proved: {}", cc.at_infinity.as_ref().is_some_and(|a| a.proved()))
            } else {
                "not admissible (a size zero or of the other sign)".to_string()
            },
        ));
        if !controlled {
            // Negative control: a1(t) + 1 instead of a1(t).
            let ring = &field.ring;
            let tr = &p.ring;
            let mut subs: Vec<_> = (0..4).map(|i| tr.gen(i)).collect();
            subs.extend(p.images.iter().cloned());
            subs[4] = tr.add(&subs[4], &tr.one());
            let r = ring.substitute(f, tr, &subs)?;
            let witness = (0..=10i64).find_map(|t| {
                let v = tr.eval(&r, &[k.zero(), k.zero(), k.zero(), k.zero(), k.from_i64(t)]).ok()?;
                (!k.is_zero(&v)).then(|| format!("t = {t}: f = {}", k.fmt_elem(&v)))
            });
            obligations.push(Obligation::check(
                format!(
                    "negative control: the wrong parameterisation (a1(t) + 1, a2(t), a3(t)) of {cond} = 0 is rejected, counterexample {}",
                    witness.as_deref().unwrap_or("none found")
                ),
                !r.is_zero() && witness.is_some(),
            ));
        }
        let Some(an) = &cc.analysis else {
            facts.push(Fact::new(
                format!("{cond} = 0: the box a(t) over Q(t)"),
                "not analysed (curves off in the input)",
            ));
            controlled = true;
            continue;
        };
        obligations.push(Obligation::check(
            format!(
                "{cond} = 0: each of the {} decompositions over Q(t) of the box a(t) is complete",
                an.decompositions.len()
            ),
            an.complete(),
        ));
        facts.push(Fact::new(format!("{cond} = 0: components over Q(t)"), an.components_text()));
        facts.push(Fact::new(
            format!("{cond} = 0: conditions in t set aside (no admissible real root, exact root count)"),
            an.no_admissible_root.iter().map(|g| an.ring.fmt_elem(g)).collect::<Vec<_>>().join("; "),
        ));
        facts.push(Fact::new(
            format!("{cond} = 0: conditions in t with an admissible root"),
            an.cases
                .iter()
                .map(|c| match &c.analysis {
                    Some(a) => format!(
                        "{} = 0 (the box ({}) analysed over Q, proved: {})",
                        c.condition,
                        a.box_.half_texts().join(", "),
                        a.proved()
                    ),
                    None => format!("{} = 0 ({})", c.condition, c.not_analysed.as_deref().unwrap_or("not analysed")),
                })
                .collect::<Vec<_>>()
                .join("; "),
        ));
        if controlled {
            continue;
        }
        controlled = true;
        // Negative control 2: a decomposition over Q(t) with a prime dropped.
        if let Some(d) = an.decompositions.iter().find(|d| d.primes.len() > 1) {
            let params = crate::poly::groebner::decompose::Params { nx: 4 };
            let mut sink = Vec::new();
            let dropped = function_field::completeness(&an.ring, params, &d.gens, &d.primes[1..], opts, &mut sink)?;
            obligations.push(Obligation::check(
                format!(
                    "negative control: a decomposition over Q(t) on {cond} = 0 without its prime {} is not complete",
                    d.primes[0].to_text(&an.ring)
                ),
                !dropped.radical,
            ));
        }
    }
    Ok(())
}

/// The statements of B01–B04 (data/BOX_CLAIMS.md), for the text report.
pub const STATEMENTS: [(&str, &str); 4] = [
    ("B01", "the bar structure has finite motions for every rectangular box"),
    ("B02", "the cube is the special case of equal sizes (C03's ten components)"),
    ("B03", "all finite motions of the box mechanism are determined"),
    ("B04", "three further generalisations of the cube, with examples of finite motions"),
];

/// The binary `box-claims`: its command line, text and JSON
/// ([`crate::proof::side`], shared with the other side claims).
pub const CLAIMS: SideClaims = SideClaims {
    binary: "box-claims",
    about: "Decide the box claims B01-B04 of data/BOX_CLAIMS.md (Makai and Tarnai).",
    heading: "box claims (data/BOX_CLAIMS.md; Makai and Tarnai, arXiv 1807.01548), family boxed",
    family: "boxed",
    noun: "box claims",
    statements: &STATEMENTS,
    claim_help: "B03 (the case analysis over Q(a1, a2, a3)) takes most of the time.",
};

/// The whole `main` of the proof binary `box-claims` on its arguments
/// ([`SideClaims::main`]): exit status 0 when every obligation checked
/// (open claims included), 1 when one failed, 2 on a bad argument or an
/// internal error.
pub fn main_with_args(args: &[String]) -> i32 {
    CLAIMS.main(args, &|backend, only| run_on(backend, &Input { only, ..Input::paper() }))
}
