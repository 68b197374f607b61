//! Claim C03 (the rotational manifold): known answers (the factored
//! minors, the component list), laws of the prime decomposition
//! (proptest), differential checks (malachite vs num byte-identical; the
//! certified factorer vs the elementary one), negative controls, the proof
//! binary and the JSON plumbing of `verify`.

use proptest::prelude::*;
use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::constraints;
use tetrapair::mechanism::manifold::strata::{case_analysis, CaseAnalysis};
use tetrapair::mechanism::manifold::{components, linear_model, minors, trial_factorer, with_factorer, LinearModel};
use tetrapair::poly::groebner::decompose::{contains_all, minimal_primes, trial_factor};
use tetrapair::poly::groebner::Options;
use tetrapair::poly::{Order, Poly, PolyRing};
use tetrapair::proof::family::{run_family, VerifyReport};
use tetrapair::proof::registry;

fn analysis<Q: RationalField>(coeff: Q) -> (LinearModel<Q>, CaseAnalysis<Q::Elem>) {
    let model = linear_model(coeff).unwrap();
    let ca = with_factorer(|f| case_analysis(&model, f, &Options::default())).unwrap();
    (model, ca)
}

/// The case analysis as canonical text: per component rank, basis, point, ranks, holes.
fn analysis_text<Q: RationalField>(model: &LinearModel<Q>, ca: &CaseAnalysis<Q::Elem>) -> String {
    let r = &model.ring;
    let mut out = String::new();
    for c in &ca.components {
        out.push_str(&format!(
            "rank {} {} dim {} {}\n",
            c.rank,
            c.piece.prime.to_text(r),
            c.piece.prime.dimension,
            c.piece.reality_text()
        ));
        for h in &c.holes {
            out.push_str(&format!("  hole {} {}\n", h.prime.to_text(r), h.reality_text()));
        }
    }
    for (rank, d) in &ca.discarded {
        out.push_str(&format!("discarded rank {rank} {}\n", d.prime.to_text(r)));
    }
    out
}

#[test]
fn factored_minors_known_answer() {
    let model = linear_model(QMal).unwrap();
    let fm = with_factorer(|f| minors::factored_minors(&model, f)).unwrap();
    assert_eq!(fm.minors.len(), 15);
    assert!(fm.certified());
    assert_eq!(fm.gcd_factors.to_text(&model.ring), "1 * (w^2 + x^2 + y^2 + z^2) * (x) * (y) * (z)");
    for m in &fm.minors {
        assert_eq!(m.factors.expand(&model.ring), m.value);
    }
    assert_snap!("manifold_minors", fm.to_text(&model));
}

#[test]
fn case_analysis_known_answer() {
    let (model, ca) = analysis(QMal);
    assert!(ca.certified);
    // Seven rank-3 components (3 planes, 4 diagonals), three rank-1 (CBP).
    assert_eq!(ca.components.iter().filter(|c| c.rank == 3).count(), 7);
    assert_eq!(ca.components.iter().filter(|c| c.rank == 1).count(), 3);
    assert_snap!("manifold_case_analysis", analysis_text(&model, &ca));
}

#[test]
fn discarded_pieces_contain_n2_and_an_unknown_one_is_caught() {
    use tetrapair::mechanism::manifold::strata::Reality;
    let (model, mut ca) = analysis(QMal);
    // Every discarded prime (none at the cube) contains n2, checked here
    // by normal forms too.
    let r = &model.ring;
    let n2 = (0..4).fold(r.zero(), |s, i| r.add(&s, &r.mul(&r.gen(i), &r.gen(i))));
    for (_, p) in &ca.discarded {
        assert!(contains_all(r, &p.prime.basis, std::slice::from_ref(&n2)).unwrap());
    }
    assert!(ca.discarded_only_origin());
    assert!(ca.reality_unknown().is_empty());
    assert!(ca.reality_decided(&model).unwrap());
    // A piece labelled as containing n2 keeps the label's predicate, but
    // the recheck of `reality_decided` finds n2 is not in it (negative
    // control: a tampered label is rejected).
    let mut tampered = ca.clone();
    let mut piece = ca.components[0].piece.clone();
    piece.reality = Reality::OnlyOrigin;
    tampered.discarded.push((3, piece));
    assert!(tampered.discarded_only_origin());
    assert!(!tampered.reality_decided(&model).unwrap());
    // Negative control: a kept component whose reality is not decided is
    // not a proved list, and the predicates (C03's obligation) fail.
    ca.components[0].piece.reality = Reality::Undecided;
    assert_eq!(ca.reality_unknown().len(), 1);
    assert!(!ca.reality_decided(&model).unwrap());
}

#[test]
fn component_list_known_answer() {
    let (model, ca) = analysis(QMal);
    let sys = constraints::derive(QMal).unwrap();
    let comps = components::components(&model, &sys, &ca).unwrap();
    assert_eq!(comps.len(), 10);
    assert_eq!(comps.iter().filter(|c| !c.closed_form).count(), 3);
    assert_snap!("manifold_components", serde_json::to_string_pretty(&comps).unwrap());
}

#[test]
fn malachite_and_num_agree_byte_for_byte() {
    let (m1, c1) = analysis(QMal);
    let (m2, c2) = analysis(QNum);
    assert_eq!(analysis_text(&m1, &c1), analysis_text(&m2, &c2));
    let f1 = with_factorer(|f| minors::factored_minors(&m1, f)).unwrap();
    let f2 = with_factorer(|f| minors::factored_minors(&m2, f)).unwrap();
    assert_eq!(f1.to_text(&m1), f2.to_text(&m2));
}

#[test]
fn elementary_factorer_gives_the_same_components() {
    let (model, ca) = analysis(QMal);
    let tf = trial_factorer::<QMal>();
    let ca2 = case_analysis(&model, &tf, &Options::default()).unwrap();
    let bases = |c: &CaseAnalysis<_>| c.components.iter().map(|c| c.piece.prime.basis.clone()).collect::<Vec<_>>();
    assert_eq!(bases(&ca), bases(&ca2));
}

#[test]
fn negative_control_flipped_sign_changes_the_conclusion() {
    let (model, ca) = analysis(QMal);
    let bad = model.with_flipped_c(0);
    let ca_bad = with_factorer(|f| case_analysis(&bad, f, &Options::default())).unwrap();
    assert_ne!(analysis_text(&model, &ca), analysis_text(&bad, &ca_bad));
    let (ba, bac) = tetrapair::proof::families::manifold::ranks_at(&bad, &[1, 2, 3, 0]).unwrap();
    assert!(ba < bac, "the flipped system must reject the type I xy point: {ba} {bac}");
    let (ga, gac) = tetrapair::proof::families::manifold::ranks_at(&model, &[1, 2, 3, 0]).unwrap();
    assert_eq!((ga, gac), (3, 3));
}

#[test]
fn negative_control_axis_123_has_no_translation() {
    let model = linear_model(QMal).unwrap();
    let (a, ac) = tetrapair::proof::families::manifold::ranks_at(&model, &[1, 1, 2, 3]).unwrap();
    assert_eq!((a, ac), (3, 4));
}

#[test]
fn proof_binary_output() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotational-manifold"))
        .args(["--no-timings", "--quiet"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(out.status.code(), Some(0), "{text}");
    assert_snap!("proof_rotational_manifold", text);
}

#[test]
fn verify_json_has_components_and_sampling_at_top_level() {
    let fam = registry::family("rotational-manifold").unwrap();
    let outcome = run_family(&fam);
    assert!(outcome.all_checked());
    let report = VerifyReport::assemble(&[outcome]).unwrap();
    let v = serde_json::to_value(&report).unwrap();
    assert!(v["components"].is_array());
    assert_eq!(v["sampling"]["tried"], 10_000);
    assert_eq!(v["sampling"]["unclassified"], 0);
    assert_eq!(v["sampling"]["exactness"], "numeric");
    let c03 = v["claims"].as_array().unwrap().iter().find(|c| c["id"] == "C03").unwrap();
    assert_eq!(c03["verdict"], "proved");
}

fn ring() -> PolyRing<QMal> {
    PolyRing::new(QMal, &["a", "b", "c"], Order::Grevlex).unwrap()
}

fn linear(r: &PolyRing<QMal>, c: &[i64; 3]) -> Poly<malachite_q::Rational> {
    (0..3).fold(Poly::zero(), |acc, i| r.add(&acc, &r.scale(&r.gen(i), &QMal.from_i64(c[i]))))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// V(l1·l2) = V(l1) ∪ V(l2) for two nonzero linear forms: the primes
    /// are the two lines (one if proportional), each containing the ideal.
    #[test]
    fn product_of_linear_forms_splits(c1 in prop::array::uniform3(-3i64..=3), c2 in prop::array::uniform3(-3i64..=3)) {
        prop_assume!(c1.iter().any(|&v| v != 0) && c2.iter().any(|&v| v != 0));
        let r = ring();
        let (l1, l2) = (linear(&r, &c1), linear(&r, &c2));
        let f = r.mul(&l1, &l2);
        let tf = |ring: &PolyRing<QMal>, p: &Poly<malachite_q::Rational>| trial_factor(ring, p);
        let fz = |ring: &PolyRing<QMal>, p: &Poly<malachite_q::Rational>| tetrapair::poly::factor::factor(ring, p);
        let dec = minimal_primes(&r, std::slice::from_ref(&f), &fz, &Options::default()).unwrap();
        // The elementary factorer splits products of {-1, 0, 1} forms too.
        if c1.iter().chain(&c2).all(|v| v.abs() <= 1) {
            let dec2 = minimal_primes(&r, std::slice::from_ref(&f), &tf, &Options::default()).unwrap();
            prop_assert_eq!(&dec, &dec2);
        }
        let proportional = r.is_constant(&tetrapair::poly::gcd::gcd(&r, &l1, &l2));
        prop_assert_eq!(dec.primes.len(), if proportional { 2 } else { 1 });
        for p in &dec.primes {
            prop_assert!(p.certified);
            prop_assert!(contains_all(&r, &p.basis, std::slice::from_ref(&f)).unwrap());
            prop_assert_eq!(p.dimension, 2);
        }
    }

    /// Adding a generator the ideal already contains does not change the
    /// decomposition (idempotence of the radical).
    #[test]
    fn redundant_generator_is_harmless(c1 in prop::array::uniform3(-2i64..=2), c2 in prop::array::uniform3(-2i64..=2)) {
        prop_assume!(c1.iter().any(|&v| v != 0) && c2.iter().any(|&v| v != 0));
        let r = ring();
        let (l1, l2) = (linear(&r, &c1), linear(&r, &c2));
        let f = r.mul(&l1, &l2);
        let g = r.mul(&f, &r.gen(0));
        let fz = |ring: &PolyRing<QMal>, p: &Poly<malachite_q::Rational>| tetrapair::poly::factor::factor(ring, p);
        let a = minimal_primes(&r, std::slice::from_ref(&f), &fz, &Options::default()).unwrap();
        let b = minimal_primes(&r, &[f.clone(), g], &fz, &Options::default()).unwrap();
        prop_assert_eq!(a, b);
    }
}

/// Issue #11 §3 item 12: a fault in the model fails fast. The rotation
/// with the sign of its entry (3, 2) flipped (no rotation at all) goes
/// through the same budgeted computation; it must end — with an error that
/// names the step where a budget ran out, or with a result that differs
/// from the cube's (ten components) — instead of running for minutes.
#[test]
fn perturbed_rotation_fails_fast_with_a_named_step() {
    use tetrapair::error::Error;
    use tetrapair::mechanism::manifold::{analyse, linear_model_of, ManifoldBudget};
    use tetrapair::mechanism::rotation;
    let sys = constraints::derive(QMal).unwrap();
    let (ring, _, mut rot) = rotation::general(QMal).unwrap();
    rot.m[2][1] = ring.neg(&rot.m[2][1]);
    let model = linear_model_of(&sys, ring, &rot).unwrap();
    let budget = ManifoldBudget { factor_ms: 2_000, groebner_ms: 2_000 };
    match analyse(&model, &sys, &budget) {
        Err(Error::Step { step, error }) => {
            eprintln!("perturbed rotation: {step} failed: {error}");
            assert!(["factored minors", "case analysis", "components"].contains(&step), "{step}: {error}");
        }
        Err(e) => panic!("an error without its step: {e}"),
        Ok(a) => {
            eprintln!("perturbed rotation: {} components", a.components.len());
            let cube = linear_model(QMal).unwrap();
            let good = analyse(&cube, &sys, &ManifoldBudget::default()).unwrap();
            assert_ne!(a.components, good.components, "the perturbed model reproduces the cube's components");
        }
    }
}

/// The budgeted analysis of the paper's cube is the unbudgeted one.
#[test]
fn budgeted_analysis_of_the_cube_is_the_known_one() {
    use tetrapair::mechanism::manifold::{analyse, ManifoldBudget};
    let sys = constraints::derive(QMal).unwrap();
    let (model, ca) = analysis(QMal);
    let a = analyse(&model, &sys, &ManifoldBudget::default()).unwrap();
    assert_eq!(a.cases, ca);
    assert_eq!(a.components, components::components(&model, &sys, &ca).unwrap());
    assert_eq!(a.components.len(), 10);
}
