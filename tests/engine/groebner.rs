//! Gröbner bases: known answers (reference bases from data/groebner/,
//! dimensions, membership, elimination), the defining properties of a
//! reduced Gröbner basis, budgets, and differential checks (sugar with the
//! Gebauer–Möller criteria against plain Buchberger; grevlex against lex;
//! malachite against num).

use proptest::prelude::*;
use std::time::{Duration, Instant};
use tetrapair::error::{BudgetKind, Error};
use tetrapair::field::{Field, QMal, QNum, Ring};
use tetrapair::poly::groebner::{
    eliminate, groebner, groebner_with, is_groebner, is_reduced, normal_form, radical_contains, s_polynomial, systems,
    Algorithm, Budget, Ideal, Options, Selection,
};
use tetrapair::poly::print::to_text;
use tetrapair::poly::{Order, Poly, PolyRing};

pub(super) type P<F> = Poly<<F as Ring>::Elem>;

/// A polynomial from `(coefficient, exponents)` pairs.
fn poly<F: Field>(ring: &PolyRing<F>, terms: &[(i64, &[u32])]) -> P<F> {
    let k = ring.coeff();
    ring.from_terms(terms.iter().map(|(c, e)| (e.to_vec(), k.from_i64(*c))).collect()).expect("exponents fit")
}

/// Cyclic-n from the library's benchmark systems.
pub(super) fn cyclic<F: Field>(k: F, n: usize, order: Order) -> (PolyRing<F>, Vec<P<F>>) {
    systems::cyclic(k, n, order).unwrap()
}

/// Katsura-n from the library's benchmark systems.
pub(super) fn katsura<F: Field>(k: F, n: usize, order: Order) -> (PolyRing<F>, Vec<P<F>>) {
    systems::katsura(k, n, order).unwrap()
}

/// The polynomials of a reference file, one a line, comments skipped.
pub(super) fn reference(name: &str) -> Vec<String> {
    let path = format!("{}/data/groebner/{name}.txt", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    assert!(text.starts_with("# "), "{path} has no header");
    assert!(text.contains("SymPy"), "{path} does not name its source");
    text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()).map(String::from).collect()
}

fn texts<F: Field>(ring: &PolyRing<F>, basis: &[P<F>]) -> Vec<String> {
    basis.iter().map(|g| to_text(ring, g)).collect()
}

/// The defining properties of the reduced Gröbner basis `basis` of `gens`.
fn assert_reduced_groebner<F: Field>(ring: &PolyRing<F>, gens: &[P<F>], basis: &[P<F>]) {
    assert!(is_reduced(ring, basis), "not reduced: {:?}", texts(ring, basis));
    for (i, f) in basis.iter().enumerate() {
        for g in &basis[i + 1..] {
            let s = s_polynomial(ring, f, g).unwrap();
            let r = normal_form(ring, &s, basis).unwrap();
            assert!(r.is_zero(), "S({}, {}) leaves {}", to_text(ring, f), to_text(ring, g), to_text(ring, &r));
        }
    }
    for f in gens {
        let r = normal_form(ring, f, basis).unwrap();
        assert!(r.is_zero(), "generator {} leaves {}", to_text(ring, f), to_text(ring, &r));
    }
}

fn check_reference<F: Field>(ring: &PolyRing<F>, gens: &[P<F>], file: &str) -> Vec<String> {
    let t = Instant::now();
    let basis = groebner(ring, gens).unwrap();
    eprintln!("{file}: {} elements in {:?}", basis.len(), t.elapsed());
    assert_reduced_groebner(ring, gens, &basis);
    let got = texts(ring, &basis);
    assert_eq!(got, reference(file), "{file}");
    got
}

#[test]
fn cyclic4_grevlex_matches_reference_on_both_backends() {
    let (r1, g1) = cyclic(QMal, 4, Order::Grevlex);
    let (r2, g2) = cyclic(QNum, 4, Order::Grevlex);
    assert_eq!(check_reference(&r1, &g1, "cyclic4_grevlex"), check_reference(&r2, &g2, "cyclic4_grevlex"));
}

#[test]
fn cyclic4_lex_matches_reference() {
    let (r, g) = cyclic(QMal, 4, Order::Lex);
    check_reference(&r, &g, "cyclic4_lex");
}

#[test]
fn cyclic5_grevlex_matches_reference_on_both_backends() {
    let (r1, g1) = cyclic(QMal, 5, Order::Grevlex);
    let (r2, g2) = cyclic(QNum, 5, Order::Grevlex);
    assert_eq!(check_reference(&r1, &g1, "cyclic5_grevlex"), check_reference(&r2, &g2, "cyclic5_grevlex"));
}

#[test]
fn katsura4_grevlex_matches_reference() {
    let (r, g) = katsura(QMal, 4, Order::Grevlex);
    check_reference(&r, &g, "katsura4_grevlex");
}

#[test]
fn cyclic4_dimension_and_katsura4_degree() {
    // Cyclic-4 has a positive-dimensional component (two curves of
    // solutions); katsura-4 has 2^4 = 16 solutions counted with multiplicity.
    let (r, g) = cyclic(QMal, 4, Order::Grevlex);
    let i = Ideal::new(&r, &g).unwrap();
    assert_eq!(i.dimension(), Some(1));
    assert_eq!(i.vector_space_dimension(), None);
    let (r, g) = katsura(QMal, 4, Order::Grevlex);
    let i = Ideal::new(&r, &g).unwrap();
    assert_eq!(i.dimension(), Some(0));
    assert_eq!(i.vector_space_dimension(), Some(16));
    let (r, g) = cyclic(QMal, 5, Order::Grevlex);
    let i = Ideal::new(&r, &g).unwrap();
    assert_eq!(i.dimension(), Some(0));
    assert_eq!(i.vector_space_dimension(), Some(70));
}

fn xy<F: Field>(k: F) -> PolyRing<F> {
    PolyRing::new(k, &["x", "y"], Order::Grevlex).unwrap()
}

#[test]
fn circle_and_line_has_two_points() {
    let r = xy(QMal);
    let gens = [poly(&r, &[(1, &[2, 0]), (1, &[0, 2]), (-1, &[0, 0])]), poly(&r, &[(1, &[1, 0]), (-1, &[0, 1])])];
    let i = Ideal::new(&r, &gens).unwrap();
    assert!(i.is_valid());
    assert_eq!(texts(&r, i.basis()), ["y^2 - 1/2", "x - y"]);
    assert_eq!(i.dimension(), Some(0));
    assert_eq!(i.vector_space_dimension(), Some(2));
    assert_eq!(i.standard_monomials().unwrap(), vec![r.mono(&[0, 0]).unwrap(), r.mono(&[0, 1]).unwrap()]);
}

#[test]
fn dimensions_of_simple_ideals() {
    let r = xy(QMal);
    let xy_ = Ideal::new(&r, &[poly(&r, &[(1, &[1, 1])])]).unwrap();
    assert_eq!(xy_.dimension(), Some(1));
    assert_eq!(xy_.vector_space_dimension(), None);
    let unit = Ideal::new(&r, &[poly(&r, &[(1, &[1, 0])]), poly(&r, &[(1, &[1, 0]), (1, &[0, 0])])]).unwrap();
    assert!(unit.is_unit());
    assert_eq!(texts(&r, unit.basis()), ["1"]);
    assert_eq!(unit.dimension(), None);
    assert_eq!(unit.vector_space_dimension(), Some(0));
    let zero = Ideal::new(&r, &[Poly::zero()]).unwrap();
    assert!(zero.basis().is_empty());
    assert_eq!(zero.dimension(), Some(2));
    let point = Ideal::new(&r, &[r.gen(0), r.gen(1)]).unwrap();
    assert_eq!(point.vector_space_dimension(), Some(1));
    // (x^2, y^3): the fat point of multiplicity 6.
    let fat = Ideal::new(&r, &[poly(&r, &[(1, &[2, 0])]), poly(&r, &[(1, &[0, 3])])]).unwrap();
    assert_eq!(fat.vector_space_dimension(), Some(6));
}

#[test]
fn membership_known_answers() {
    let r = xy(QMal);
    let x_minus_y = poly(&r, &[(1, &[1, 0]), (-1, &[0, 1])]);
    let i = Ideal::new(&r, std::slice::from_ref(&x_minus_y)).unwrap();
    assert!(i.contains(&poly(&r, &[(1, &[2, 0]), (-1, &[0, 2])])).unwrap());
    assert!(!i.contains(&poly(&r, &[(1, &[2, 0]), (1, &[0, 2])])).unwrap());
    assert!(i.contains(&Poly::zero()).unwrap());
    let sq = Ideal::new(&r, &[poly(&r, &[(1, &[2, 0])])]).unwrap();
    assert!(!sq.contains(&r.gen(0)).unwrap());
    assert_eq!(to_text(&r, &sq.normal_form(&poly(&r, &[(3, &[3, 0]), (1, &[1, 1])])).unwrap()), "x*y");
}

#[test]
fn radical_membership_known_answers() {
    let r = xy(QMal);
    let o = Options::default();
    let x2 = poly(&r, &[(1, &[2, 0])]);
    assert!(radical_contains(&r, std::slice::from_ref(&x2), &r.gen(0), &o).unwrap());
    assert!(!radical_contains(&r, std::slice::from_ref(&x2), &r.gen(1), &o).unwrap());
    // x + y is nilpotent modulo (x^2, y^3) but not in it.
    let gens = [x2.clone(), poly(&r, &[(1, &[0, 3])])];
    let s = poly(&r, &[(1, &[1, 0]), (1, &[0, 1])]);
    assert!(radical_contains(&r, &gens, &s, &o).unwrap());
    assert!(!Ideal::new(&r, &gens).unwrap().contains(&s).unwrap());
    // (x*y) is radical: x is not in it.
    assert!(!radical_contains(&r, &[poly(&r, &[(1, &[1, 1])])], &r.gen(0), &o).unwrap());
    assert!(radical_contains(&r, &[poly(&r, &[(1, &[1, 1])])], &Poly::zero(), &o).unwrap());
}

#[test]
fn eliminating_t_gives_the_cuspidal_cubic() {
    {
        let k = QMal;
        let r = PolyRing::new(k, &["x", "y", "t"], Order::Grevlex).unwrap();
        let gens = [poly(&r, &[(1, &[1, 0, 0]), (-1, &[0, 0, 2])]), poly(&r, &[(1, &[0, 1, 0]), (-1, &[0, 0, 3])])];
        let e = eliminate(&r, &gens, &["t"], &Options::default()).unwrap();
        assert_eq!(e.ring().vars(), ["x", "y"]);
        assert_eq!(texts(e.ring(), e.basis()), ["x^3 - y^2"]);
        assert!(e.is_valid());
    }
    let r = PolyRing::new(QNum, &["t", "x", "y"], Order::Lex).unwrap();
    let gens = [poly(&r, &[(1, &[0, 1, 0]), (-1, &[2, 0, 0])]), poly(&r, &[(1, &[0, 0, 1]), (-1, &[3, 0, 0])])];
    let e = eliminate(&r, &gens, &["t"], &Options::default()).unwrap();
    assert_eq!(texts(e.ring(), e.basis()), ["x^3 - y^2"]);
    assert_eq!(
        eliminate(&r, &gens, &["s"], &Options::default()).unwrap_err(),
        Error::UnknownVariable { name: "s".into() }
    );
    assert_eq!(
        eliminate(&r, &gens, &["t", "t"], &Options::default()).unwrap_err(),
        Error::DuplicateVariable { name: "t".into() }
    );
}

#[test]
fn block_order_is_an_elimination_order() {
    let r = PolyRing::new(QMal, &["t", "x", "y"], Order::Block { first: 1 }).unwrap();
    let m = |e: &[u32]| r.mono(e).unwrap();
    use std::cmp::Ordering::*;
    assert_eq!(r.cmp_mono(m(&[1, 0, 0]), m(&[0, 9, 9])), Greater);
    assert_eq!(r.cmp_mono(m(&[1, 2, 0]), m(&[1, 0, 1])), Greater);
    assert_eq!(r.cmp_mono(m(&[0, 1, 1]), m(&[0, 0, 2])), Greater);
    assert_eq!(r.cmp_mono(m(&[0, 1, 1]), m(&[0, 1, 1])), Equal);
}

#[test]
fn budgets_stop_the_computation_with_a_typed_error() {
    let (r, g) = cyclic(QMal, 5, Order::Grevlex);
    let run = |b: Budget| groebner_with(&r, &g, &Options::with_budget(b));
    assert_eq!(
        run(Budget::unlimited().with_max_pairs(3)),
        Err(Error::BudgetExceeded { what: BudgetKind::Pairs, limit: 3 })
    );
    assert_eq!(
        run(Budget::unlimited().with_max_basis(4)),
        Err(Error::BudgetExceeded { what: BudgetKind::BasisSize, limit: 4 })
    );
    assert_eq!(
        run(Budget::unlimited().with_max_terms(5)),
        Err(Error::BudgetExceeded { what: BudgetKind::Terms, limit: 5 })
    );
    assert_eq!(
        run(Budget::unlimited().with_time_limit(Duration::ZERO)),
        Err(Error::BudgetExceeded { what: BudgetKind::Time, limit: 0 })
    );
    // The budget reaches radical membership and elimination too.
    let o = Options::with_budget(Budget::unlimited().with_max_pairs(0));
    assert!(matches!(radical_contains(&r, &g, &r.gen(0), &o), Err(Error::BudgetExceeded { .. })));
    assert!(matches!(eliminate(&r, &g, &["x0"], &o), Err(Error::BudgetExceeded { .. })));
}

#[test]
fn exponent_overflow_is_an_error() {
    // 32 variables leave 4 bits (exponents up to 15) per variable.
    let names: Vec<String> = (0..32).map(|i| format!("v{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let r = PolyRing::new(QMal, &refs, Order::Grevlex).unwrap();
    // f = v0^15 + v1^2 and g = v0*v1^14: the S-polynomial needs v1^14 * f,
    // whose term v1^16 does not fit.
    let mut e1 = vec![0u32; 32];
    e1[0] = 15;
    let mut e2 = vec![0u32; 32];
    e2[1] = 2;
    let mut e3 = vec![0u32; 32];
    e3[0] = 1;
    e3[1] = 14;
    let f = r.from_terms(vec![(e1, QMal.one()), (e2, QMal.one())]).unwrap();
    let g = r.from_terms(vec![(e3, QMal.one())]).unwrap();
    assert!(matches!(groebner(&r, &[f, g]), Err(Error::ExponentOverflow { .. })));
}

/// Random polynomials in 3 variables: up to 3 terms, exponents up to 2,
/// small integer coefficients.
fn small_poly() -> impl Strategy<Value = Vec<(i64, [u32; 3])>> {
    proptest::collection::vec((-3i64..=3, [0u32..=2, 0u32..=2, 0u32..=2]), 1..=3)
}

fn build<F: Field>(k: F, order: Order, gens: &[Vec<(i64, [u32; 3])>]) -> (PolyRing<F>, Vec<P<F>>) {
    let r = PolyRing::new(k, &["x", "y", "z"], order).unwrap();
    let ps = gens
        .iter()
        .map(|g| r.from_terms(g.iter().map(|(c, e)| (e.to_vec(), r.coeff().from_i64(*c))).collect()).unwrap())
        .collect();
    (r, ps)
}

/// The pair budget of the lex side of `random_ideals_have_sound_reduced_bases`.
const LEX_PAIRS: u64 = 200;
/// The time budget of the same (a bound on the test, never an assertion on speed).
const LEX_TIME: Duration = Duration::from_secs(2);

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn random_ideals_have_sound_reduced_bases(gens in proptest::collection::vec(small_poly(), 1..=3)) {
        let (r, g) = build(QMal, Order::Grevlex, &gens);
        let basis = groebner(&r, &g).unwrap();
        assert_reduced_groebner(&r, &g, &basis);
        prop_assert!(is_groebner(&r, &basis).unwrap());
        // The reduced basis is unique: plain Buchberger (normal selection, no
        // criteria) must find the same one.
        let plain = Options { algorithm: Algorithm::Buchberger, selection: Selection::Normal, criteria: false, budget: Budget::unlimited() };
        let basis2 = groebner_with(&r, &g, &plain).unwrap();
        prop_assert_eq!(texts(&r, &basis), texts(&r, &basis2));
        // Same ideal in another order: each grevlex element reduces to zero
        // modulo the lex basis of the generators, and conversely. A lex basis
        // of a random ideal can be far larger than its grevlex basis (one
        // seeded case ran over 5 minutes), so the lex side runs under a pair
        // budget (pairs and time); when that budget is exceeded only the cross-order checks
        // are left out, every grevlex check above has run.
        let lex = r.with_order(Order::Lex);
        let gl: Vec<_> = g.iter().map(|p| lex.convert(p)).collect();
        let bounded = Options { budget: Budget { max_pairs: Some(LEX_PAIRS), time_limit: Some(LEX_TIME), ..Budget::unlimited() }, ..Options::default() };
        // Malachite and num take the same steps and print the same bytes.
        let (rn, gn) = build(QNum, Order::Grevlex, &gens);
        prop_assert_eq!(texts(&r, &basis), texts(&rn, &groebner(&rn, &gn).unwrap()));
        match groebner_with(&lex, &gl, &bounded) {
            Ok(lb) => {
                for b in &basis {
                    prop_assert!(normal_form(&lex, &lex.convert(b), &lb).unwrap().is_zero());
                }
                for b in &lb {
                    prop_assert!(normal_form(&r, &r.convert(b), &basis).unwrap().is_zero());
                }
                // The dimension does not depend on the order.
                let (i1, i2) = (Ideal::new(&r, &g).unwrap(), Ideal::with_options(&lex, &gl, &bounded).unwrap());
                prop_assert_eq!(i1.dimension(), i2.dimension());
                prop_assert_eq!(i1.vector_space_dimension(), i2.vector_space_dimension());
            }
            Err(Error::BudgetExceeded { .. }) => {}
            Err(e) => prop_assert!(false, "lex basis failed: {e}"),
        }
    }

    #[test]
    fn products_of_generators_are_members(gens in proptest::collection::vec(small_poly(), 1..=2), m in small_poly()) {
        let (r, g) = build(QMal, Order::Grevlex, &gens);
        let i = Ideal::new(&r, &g).unwrap();
        let (_, mm) = build(QMal, Order::Grevlex, &[m]);
        let f = r.mul(&mm[0], &g[0]);
        prop_assert!(i.contains(&f).unwrap());
        // f^2 is in I, so f is in the radical.
        prop_assert!(radical_contains(&r, &g, &f, &Options::default()).unwrap());
    }
}

/// Saturation by a variable (Bayer's method, grevlex with the variable
/// last): (x·y, x·z) : x^∞ = (y, z), (x²·y, y²) : x^∞ = (y), and a variety
/// inside z = 0 saturates to the unit ideal; an inhomogeneous generator
/// and a variable out of range are refused.
#[test]
fn bayer_saturation() {
    use tetrapair::poly::groebner::saturate::saturate_by_var;
    let r = PolyRing::new(QMal, &["x", "y", "z"], Order::Grevlex).unwrap();
    let p = |s: &str| tetrapair::poly::parse(&r, s).unwrap();
    let o = Options::default();
    assert_eq!(saturate_by_var(&r, &[p("x*y"), p("x*z")], 0, &o).unwrap(), vec![p("y"), p("z")]);
    assert_eq!(saturate_by_var(&r, &[p("x^2*y"), p("y^2")], 0, &o).unwrap(), vec![p("y")]);
    // V(xy − z², yz) is two lines inside z = 0: the saturation is the
    // unit ideal (y ∈ I : z, then z² ∈ I : z^∞).
    assert_eq!(saturate_by_var(&r, &[p("x*y - z^2"), p("z*y")], 2, &o).unwrap(), vec![p("1")]);
    assert!(saturate_by_var(&r, &[p("x*y - 1")], 0, &o).is_err());
    assert!(saturate_by_var(&r, &[p("x*y")], 3, &o).is_err());
}

/// The library's benchmark systems are the textbook ones: cyclic-3 and
/// katsura-1 written out.
#[test]
fn cyclic3_and_katsura1_are_the_textbook_systems() {
    let (r, g) = cyclic(QMal, 3, Order::Grevlex);
    let t: Vec<String> = g.iter().map(|p| to_text(&r, p)).collect();
    assert_eq!(t, ["x0 + x1 + x2", "x0*x1 + x0*x2 + x1*x2", "x0*x1*x2 - 1"]);
    let (r, g) = katsura(QMal, 1, Order::Grevlex);
    let t: Vec<String> = g.iter().map(|p| to_text(&r, p)).collect();
    assert_eq!(t, ["u0^2 + 2*u1^2 - u0", "u0 + 2*u1 - 1"]);
}
