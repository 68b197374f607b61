//! The multivariate factoriser's lifting, through [`factor`]: the
//! recombination of lifted image factors (pairs of them, and with a
//! nonconstant leading coefficient), the squarefree decomposition by
//! lifting (against Yun's algorithm with gcds), its modular first try and
//! the exact check behind it, and the roots of powers.
//!
//! Each input is chosen so that the factoriser's own evaluation points (small
//! integers) force the path named: where that depends on the point, the test
//! asserts the property of the images at every candidate point first.

use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::poly::factor::{factor, factor_univariate, squarefree, Factorization};
use tetrapair::poly::{parse, Order, Poly, PolyRing};

type P<Q> = Poly<<Q as Ring>::Elem>;

/// The factors of `f` as sorted `(text, multiplicity)` pairs, after
/// checking that they multiply back to `f` and are claimed irreducible.
fn factor_texts<Q: RationalField>(r: &PolyRing<Q>, f: &P<Q>) -> Vec<(String, u32)> {
    let fs: Factorization<Q::Elem> = factor(r, f).unwrap();
    assert!(fs.irreducible);
    assert_eq!(fs.expand(r), *f, "the factors multiply back to {}", r.fmt_elem(f));
    let mut v: Vec<(String, u32)> = fs.factors.iter().map(|(g, e)| (r.fmt_elem(g), *e)).collect();
    v.sort();
    v
}

/// `want` as sorted `(text, multiplicity)` pairs of primitive parts.
fn texts<Q: RationalField>(r: &PolyRing<Q>, want: &[(&P<Q>, u32)]) -> Vec<(String, u32)> {
    let mut v: Vec<(String, u32)> = want.iter().map(|(g, e)| (r.fmt_elem(&r.primitive_part(g)), *e)).collect();
    v.sort();
    v
}

/// The image `f(x, a)` of `f` in the ring Q[x, y] at `y = a`, as a dense
/// univariate polynomial in `x`.
fn image_at_y<Q: RationalField>(r: &PolyRing<Q>, f: &P<Q>, a: i64) -> Vec<Q::Elem> {
    let k = r.coeff();
    let point = [k.zero(), k.from_i64(a)];
    let cs = r.coefficients_in(f, 0);
    let n = cs.last().map_or(0, |(e, _)| *e as usize);
    let mut out = vec![k.zero(); n + 1];
    for (e, c) in &cs {
        out[*e as usize] = r.eval(c, &point).unwrap();
    }
    out
}

/// The number of irreducible factors over Q of a squarefree univariate `p`
/// (asserted squarefree).
fn count_factors<Q: RationalField>(k: &Q, p: &[Q::Elem]) -> usize {
    let (_, fs) = factor_univariate(k, p).unwrap();
    assert!(fs.iter().all(|(_, e)| *e == 1), "a squarefree image");
    fs.len()
}

/// Two quartics irreducible over Q(y), the minimal polynomials of √A + √B:
/// g1 with A = y² + 3, B = 2y² + 1 and g2 with A = y² + 8, B = 3y² + 1
/// (no A, B or AB a square in Q(y)). At y = 0 the B are squares and at
/// y = ±1 the A are, so every image at y ∈ {−1, 0, 1}, the factoriser's
/// first points, splits into two or more factors: the product's image into
/// four or more, and only pairs (or larger sets) of the lifted image
/// factors are true factors. A recombination that stopped at single image
/// factors would return g1·g2 as irreducible.
#[test]
fn factor_recombines_pairs_of_image_factors() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    let g1 = parse(&r, "x^4 - 2*(3*y^2 + 4)*x^2 + (y^2 - 2)^2").unwrap();
    let g2 = parse(&r, "x^4 - 2*(4*y^2 + 9)*x^2 + (2*y^2 - 7)^2").unwrap();
    let f = r.mul(&g1, &g2);
    for a in [-1, 0, 1] {
        assert!(count_factors(&QMal, &image_at_y(&r, &g1, a)) >= 2, "g1 splits at y = {a}");
        assert!(count_factors(&QMal, &image_at_y(&r, &g2, a)) >= 2, "g2 splits at y = {a}");
        assert!(count_factors(&QMal, &image_at_y(&r, &f, a)) >= 4, "f splits at y = {a}");
    }
    assert_eq!(factor_texts(&r, &f), texts(&r, &[(&g1, 1), (&g2, 1)]));
    // Negative control: each quartic alone stays irreducible although
    // its images split (no pair of its image factors is a true factor).
    assert_eq!(factor_texts(&r, &g1), texts(&r, &[(&g1, 1)]));
    assert_eq!(factor_texts(&r, &g2), texts(&r, &[(&g2, 1)]));
    // The num backend finds the same factors.
    let rn = PolyRing::new(QNum, &["x", "y"], Order::Grevlex).unwrap();
    let fnum = parse(&rn, &r.fmt_elem(&f)).unwrap();
    assert_eq!(factor_texts(&rn, &fnum), factor_texts(&r, &f));
}

/// A nonconstant leading coefficient in the main variable (the leading
/// coefficient trick): f = g·h with lc_x f = y(y + 1), which vanishes at
/// y = 0 and y = −1, so that among the first points only y = 1 is good,
/// and there g's image x² − 4 splits: three image factors for two true
/// factors, one of which is a pair.
#[test]
fn factor_recombines_with_a_nonconstant_leading_coefficient() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    let g = parse(&r, "y*x^2 - 3*y - 1").unwrap();
    let h = parse(&r, "(y + 1)*x + y^2 + 2").unwrap();
    let f = r.mul(&g, &h);
    assert_eq!(count_factors(&QMal, &image_at_y(&r, &f, 1)), 3);
    for a in [-1, 0] {
        assert!(QMal.is_zero(&image_at_y(&r, &f, a)[3]), "lc_x f vanishes at y = {a}");
    }
    assert_eq!(factor_texts(&r, &f), texts(&r, &[(&g, 1), (&h, 1)]));
    let f2 = r.mul(&f, &h);
    assert_eq!(factor_texts(&r, &f2), texts(&r, &[(&g, 1), (&h, 2)]));
}

/// The squarefree decomposition by lifting (inputs in several variables
/// with a repeated factor: a fifth power times a squarefree part, the
/// shape of the uncancelled minors, and a content in the main variable)
/// agrees with Yun's algorithm with gcds ([`squarefree`]): the factors of
/// each multiplicity multiply to Yun's part of that multiplicity. The last
/// input has no variable with a constant leading coefficient after the
/// content, so the lifting does not apply and Yun's algorithm runs inside
/// [`factor`]: the answer is the same.
#[test]
fn factor_multiplicities_agree_with_yun() {
    let r = PolyRing::new(QMal, &["w", "x", "y", "z"], Order::Grevlex).unwrap();
    for s in [
        "(w^2 + x^2 + y^2 + z^2)^5*(x^2 - w*y + w*z - y*z)",
        "(w^2 + x^2 + y^2 + z^2)^5*(x^2 - w*y + w*z - y*z)*(y + z)",
        "(x^2 + y*z + 1)^3*(x + w)^2*(x - y + 2)",
        "(x*y + 1)^2*(x*z + y)",
    ] {
        let p = parse(&r, s).unwrap();
        let got = factor(&r, &p).unwrap();
        assert_eq!(got.expand(&r), p, "{s}");
        let yun = squarefree(&r, &p).unwrap();
        let top = yun.factors.iter().map(|(_, e)| *e).max().unwrap();
        for e in 1..=top.max(5) {
            let prod = |fs: &[(P<QMal>, u32)]| {
                r.primitive_part(&fs.iter().filter(|(_, m)| *m == e).fold(r.one(), |acc, (g, _)| r.mul(&acc, g)))
            };
            assert_eq!(prod(&got.factors), prod(&yun.factors), "{s}, multiplicity {e}");
        }
    }
}

/// The lifting of the squarefree decomposition runs first modulo a prime
/// near 2^62 and checks its candidates exactly. With small coefficients
/// the modular candidates are the true parts; with a coefficient beyond
/// 2^61 (10^30) they are wrong, the check rejects them, and the lifting
/// over Q gives the right parts. A check that let a wrong candidate through
/// would end in a wrong answer or a failed product check here.
#[test]
fn factor_of_a_cube_with_coefficients_beyond_the_modular_prime() {
    for big in ["1000", "1000000000000000000000000000000"] {
        let r = PolyRing::new(QMal, &["x", "y", "z"], Order::Grevlex).unwrap();
        let a = parse(&r, &format!("x^2 + {big}*y*z + 7*y - 3")).unwrap();
        let b = parse(&r, "x + 5*y - z^2 + 2").unwrap();
        let g = r.mul(&r.pow(&a, 3), &b);
        assert_eq!(factor_texts(&r, &g), texts(&r, &[(&a, 3), (&b, 1)]), "coefficient {big}");
        let rn = PolyRing::new(QNum, &["x", "y", "z"], Order::Grevlex).unwrap();
        let gn = parse(&rn, &r.fmt_elem(&g)).unwrap();
        assert_eq!(factor_texts(&rn, &gn), factor_texts(&r, &g), "coefficient {big}, num");
    }
}

/// Powers: the decomposition by lifting takes the e-th root of a lifted
/// factor (Miller's recurrence) and checks it; a power h^e comes back as
/// h with multiplicity e, and a product of a power with a non-power
/// (whose root candidate would not check) keeps both.
#[test]
fn factor_takes_the_roots_of_powers() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    let h = parse(&r, "x^2 + 3*x*y - y^2 + 2").unwrap();
    for e in 1..=4u32 {
        assert_eq!(factor_texts(&r, &r.pow(&h, e as u64)), texts(&r, &[(&h, e)]), "h^{e}");
    }
    let g = parse(&r, "x^2 + y").unwrap();
    let p = r.mul(&r.pow(&h, 2), &g);
    assert_eq!(factor_texts(&r, &p), texts(&r, &[(&g, 1), (&h, 2)]));
    let c = parse(&r, "x^3 + y").unwrap();
    let p = r.mul(&r.pow(&c, 3), &r.pow(&h, 2));
    assert_eq!(factor_texts(&r, &p), texts(&r, &[(&h, 2), (&c, 3)]));
}
