//! F4 with multi-modular lifting against Buchberger: known
//! answers (data/groebner), Buchberger on random small ideals (proptest),
//! malachite against num, inputs that trip the modular images (an
//! unlucky prime), and the edge cases (zero ideal, unit ideal).

use crate::common::strategies::{xyz_build as build, xyz_poly as arb_poly};
use proptest::prelude::*;
use tetrapair::field::{Field, QMal, QNum, RationalField};
use tetrapair::poly::groebner::{buchberger, groebner_f4, is_groebner, is_reduced, normal_form};
use tetrapair::poly::print::to_text;
use tetrapair::poly::{parse, Order, Poly, PolyRing};

// The cyclic-n and katsura-n systems and the reference files are the
// Buchberger tests' (one definition in the crate).
use super::groebner::{cyclic, katsura, reference, P};

fn texts<F: Field>(ring: &PolyRing<F>, basis: &[P<F>]) -> Vec<String> {
    basis.iter().map(|g| to_text(ring, g)).collect()
}

/// F4's basis with the defining properties checked directly: reduced, a
/// Gröbner basis (every S-polynomial reduces to zero), containing the
/// inputs; and equal to Buchberger's.
fn f4_fully_checked<F: RationalField>(ring: &PolyRing<F>, gens: &[P<F>]) -> Vec<String> {
    let t = f4_checked(ring, gens);
    let b = groebner_f4(ring, gens).unwrap();
    assert!(is_groebner(ring, &b).unwrap(), "not a Gröbner basis: {:?}", texts(ring, &b));
    t
}

/// F4's basis, checked against Buchberger's (the reduced basis is unique).
fn f4_checked<F: RationalField>(ring: &PolyRing<F>, gens: &[P<F>]) -> Vec<String> {
    let b = groebner_f4(ring, gens).unwrap();
    assert!(is_reduced(ring, &b), "not reduced: {:?}", texts(ring, &b));
    for f in gens {
        assert!(normal_form(ring, f, &b).unwrap().is_zero(), "{} not in the ideal of the basis", to_text(ring, f));
    }
    let reference = buchberger(ring, gens).unwrap();
    assert_eq!(texts(ring, &b), texts(ring, &reference), "F4 and Buchberger differ");
    texts(ring, &b)
}

#[test]
fn cyclic4_and_cyclic5_grevlex_match_the_references_on_both_backends() {
    for (n, file) in [(4, "cyclic4_grevlex"), (5, "cyclic5_grevlex")] {
        let (r1, g1) = cyclic(QMal, n, Order::Grevlex);
        let (r2, g2) = cyclic(QNum, n, Order::Grevlex);
        let a = texts(&r1, &groebner_f4(&r1, &g1).unwrap());
        let b = texts(&r2, &groebner_f4(&r2, &g2).unwrap());
        assert_eq!(a, reference(file), "{file}");
        assert_eq!(a, b, "{file}: malachite and num differ");
    }
}

#[test]
fn katsura4_grevlex_matches_the_reference_and_buchberger() {
    let (r, g) = katsura(QMal, 4, Order::Grevlex);
    assert_eq!(f4_checked(&r, &g), reference("katsura4_grevlex"));
    let (rn, gn) = katsura(QNum, 4, Order::Grevlex);
    assert_eq!(texts(&rn, &groebner_f4(&rn, &gn).unwrap()), reference("katsura4_grevlex"));
}

#[test]
fn lex_inputs_take_a_route_that_gives_the_reference() {
    // Inhomogeneous under lex: homogenized, F4 in lex with h last.
    let (r, g) = cyclic(QMal, 4, Order::Lex);
    assert_eq!(f4_checked(&r, &g), reference("cyclic4_lex"));
    // Homogeneous under lex: the F4 route.
    let r = PolyRing::new(QMal, &["x", "y", "z"], Order::Lex).unwrap();
    let g = vec![
        parse(&r, "x^2 - y*z + 3*z^2").unwrap(),
        parse(&r, "x*y - 2*z^2").unwrap(),
        parse(&r, "y^3 - x*z^2").unwrap(),
    ];
    f4_checked(&r, &g);
}

#[test]
fn an_unlucky_first_prime_does_not_change_the_basis() {
    // Modulo the first prime 2^31 - 1 the ideal (x, x + 1 + p*y) is the
    // unit ideal; over Q it is (x, y + 1/p).
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    let rn = PolyRing::new(QNum, &["x", "y"], Order::Grevlex).unwrap();
    let inputs = ["x", "x + 1 + 2147483647*y"];
    let g: Vec<P<QMal>> = inputs.iter().map(|t| parse(&r, t).unwrap()).collect();
    let gn: Vec<P<QNum>> = inputs.iter().map(|t| parse(&rn, t).unwrap()).collect();
    assert_eq!(f4_fully_checked(&r, &g), vec!["x", "y + 1/2147483647"]);
    assert_eq!(f4_fully_checked(&rn, &gn), vec!["x", "y + 1/2147483647"]);
    // Homogeneous, with the same prime hidden in a coefficient.
    let inputs = ["x^2", "x^2 + 2147483647*x*y + y^2"];
    let g: Vec<P<QMal>> = inputs.iter().map(|t| parse(&r, t).unwrap()).collect();
    let gn: Vec<P<QNum>> = inputs.iter().map(|t| parse(&rn, t).unwrap()).collect();
    assert_eq!(f4_checked(&r, &g), f4_checked(&rn, &gn), "malachite and num differ");
}

/// The lift of F4's modular bases (Chinese remaindering and rational
/// reconstruction, on each backend's own integers): bases whose
/// coefficients are small fractions (−5/3, −22/15, 12345/6788, −1/10^6)
/// and one beyond what one or two primes below 2^31 determine
/// (3000000001/1000000007, about 2^62 squared in the bound), where the
/// first candidates reconstruct to wrong small fractions. Every candidate
/// is accepted only after the exact check (reduced, homogeneous with the
/// images' leading monomials, the inputs reduce to zero, every surviving
/// pair reduces to zero): the basis is Buchberger's on both backends.
#[test]
fn f4_lifts_fractions_that_need_several_primes_on_both_backends() {
    let r = PolyRing::new(QMal, &["x", "y", "z"], Order::Grevlex).unwrap();
    let rn = PolyRing::new(QNum, &["x", "y", "z"], Order::Grevlex).unwrap();
    let systems: [&[&str]; 3] = [
        &["x + 5/3*y", "y^2 - 22/15*x*z + 12345/6788*z^2"],
        &["x^2 - 1/1000000*y*z", "y^2 - 12345/6788*x*z", "x*y - 22/15*z^2"],
        &["x^2 - 3000000001/1000000007*y*z", "y^2 + 22/15*x*z", "x*z - 5/3*y^2 + z^2"],
    ];
    for inputs in systems {
        let g: Vec<P<QMal>> = inputs.iter().map(|t| parse(&r, t).unwrap()).collect();
        let gn: Vec<P<QNum>> = inputs.iter().map(|t| parse(&rn, t).unwrap()).collect();
        let t = f4_fully_checked(&r, &g);
        assert_eq!(f4_fully_checked(&rn, &gn), t, "malachite and num differ on {inputs:?}");
    }
    // The first system's basis is known: the quadric with x eliminated
    // by x = −5/3 y, and the linear form (leading monomials descending).
    let g: Vec<P<QMal>> = systems[0].iter().map(|t| parse(&r, t).unwrap()).collect();
    assert_eq!(f4_checked(&r, &g), ["y^2 + 22/9*y*z + 12345/6788*z^2", "x + 5/3*y"]);
}

#[test]
fn zero_and_unit_ideals() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    assert!(groebner_f4(&r, &[]).unwrap().is_empty());
    assert!(groebner_f4(&r, &[Poly::zero()]).unwrap().is_empty());
    let g = vec![parse(&r, "x*y - 1").unwrap(), parse(&r, "x").unwrap()];
    assert_eq!(texts(&r, &groebner_f4(&r, &g).unwrap()), vec!["1"]);
    let g = vec![parse(&r, "3").unwrap()];
    assert_eq!(texts(&r, &groebner_f4(&r, &g).unwrap()), vec!["1"]);
}

/// Homogeneous cubics in x, y, z: term `i` of a spec `(a, c)` is
/// `c·x^a y^(3-a)` for even `i`, `c·x^a y^(2-a) z` for odd `i`.
fn homogeneous<F: Field>(ring: &PolyRing<F>, specs: &[Vec<(u32, i64)>]) -> Vec<P<F>> {
    let k = ring.coeff();
    specs
        .iter()
        .map(|s| {
            let terms = s
                .iter()
                .enumerate()
                .map(|(i, &(a, c))| {
                    let zc = (i as u32) % 2;
                    (vec![a, 3 - a - zc, zc], k.from_i64(c))
                })
                .collect();
            ring.from_terms(terms).unwrap()
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

    /// F4 and Buchberger give the same reduced basis (grevlex: the
    /// homogenized F4 route), and malachite and num the same text.
    #[test]
    fn f4_equals_buchberger_on_random_ideals(specs in prop::collection::vec(arb_poly(), 1..=3)) {
        let order = Order::Grevlex;
        let r = PolyRing::new(QMal, &["x", "y", "z"], order).unwrap();
        let gens: Vec<P<QMal>> = specs.iter().map(|s| build(&r, s)).collect();
        let a = f4_checked(&r, &gens);
        let rn = PolyRing::new(QNum, &["x", "y", "z"], order).unwrap();
        let gn: Vec<P<QNum>> = specs.iter().map(|s| build(&rn, s)).collect();
        prop_assert_eq!(a, texts(&rn, &groebner_f4(&rn, &gn).unwrap()));
    }

    /// The same for homogeneous inputs (the direct F4 route under any order),
    /// on both backends.
    #[test]
    fn f4_equals_buchberger_on_random_homogeneous_ideals(
        specs in prop::collection::vec(prop::collection::vec((0u32..=2, -4i64..=4), 1..=4), 1..=3),
        lex in any::<bool>(),
    ) {
        let order = if lex { Order::Lex } else { Order::Grevlex };
        let r = PolyRing::new(QMal, &["x", "y", "z"], order).unwrap();
        let rn = PolyRing::new(QNum, &["x", "y", "z"], order).unwrap();
        let a = f4_fully_checked(&r, &homogeneous(&r, &specs));
        prop_assert_eq!(a, f4_fully_checked(&rn, &homogeneous(&rn, &specs)));
    }
}
