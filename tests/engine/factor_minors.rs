//! The 15 maximal minors of the translation system `[A | c]` factor as
//! SymPy 1.14 says (data/factor/minors_sympy.txt): same irreducible factors
//! up to sign, same multiplicities, same content up to sign.

use tetrapair::field::{QMal, Ring};
use tetrapair::matrix::{minors, Matrix};
use tetrapair::mechanism::{constraints, rotation, translation};
use tetrapair::poly::factor::factor;
use tetrapair::poly::{parse, Poly, PolyRing};

type P = Poly<malachite_q::Rational>;

/// The 15 minors, computed by the engine.
fn engine_minors() -> (PolyRing<QMal>, Vec<P>) {
    let sys = constraints::derive(QMal).unwrap();
    let (ring, _q, rot) = rotation::general(QMal).unwrap();
    let rows = translation::linear_system(&sys, &ring, &rot, None).unwrap();
    let m = Matrix::from_fn(6, 4, |i, j| if j < 3 { rows[i].a[j].clone() } else { rows[i].c.clone() });
    let ms = minors(&ring, &m, 4).unwrap();
    (ring, ms.into_iter().map(|mi| mi.value().clone()).collect())
}

/// Split a SymPy product `c*f1*(f2)**e…` at top-level `*` into its factor
/// texts with exponents.
fn sympy_factors(line: &str) -> Vec<(String, u32)> {
    let mut parts = Vec::new();
    let (mut depth, mut cur) = (0, String::new());
    let chars: Vec<char> = line.replace("**", "^").chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ => {}
        }
        if c == '*' && depth == 0 {
            parts.push(std::mem::take(&mut cur));
        } else {
            cur.push(c);
        }
        i += 1;
    }
    parts.push(cur);
    parts
        .into_iter()
        .map(|p| match p.rsplit_once('^') {
            Some((b, e)) if !p.ends_with(')') => (b.to_string(), e.parse().unwrap()),
            _ => (p, 1),
        })
        .collect()
}

#[test]
fn minors_factor_as_sympy_says() {
    let (ring, ms) = engine_minors();
    let data = include_str!("../../data/factor/minors_sympy.txt");
    let lines: Vec<&str> = data.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 15);
    assert_eq!(ms.len(), 15);
    let k = ring.coeff();
    for (m, line) in ms.iter().zip(&lines) {
        // The data itself: SymPy's product is the engine's minor.
        let sym = parse(&ring, &line.replace("**", "^")).unwrap();
        assert_eq!(&sym, m, "{line}");
        let f = factor(&ring, m).unwrap();
        assert!(f.irreducible);
        assert_eq!(&f.expand(&ring), m);
        let mut want: Vec<(String, u32)> = Vec::new();
        let mut want_content = k.one();
        for (text, e) in sympy_factors(line) {
            let p = parse(&ring, &text).unwrap();
            if ring.is_constant(&p) {
                want_content = k.mul(&want_content, &ring.as_constant(&p).unwrap());
            } else {
                want.push((ring.fmt_elem(&ring.primitive_part(&p)), e));
            }
        }
        let mut got: Vec<(String, u32)> = f.factors.iter().map(|(g, e)| (ring.fmt_elem(g), *e)).collect();
        want.sort();
        got.sort();
        assert_eq!(got, want, "{line}");
        let abs = |c: &malachite_q::Rational| if *c < 0 { -c.clone() } else { c.clone() };
        assert_eq!(abs(&f.content), abs(&want_content), "{line}");
    }
}

/// The rows `[A | c]` before any cancellation: the raw differences of the
/// coplanarity residuals (`constraints::residuals_of`) with and without a
/// unit translation `n2·e_k`, as `translation::linear_system` forms them
/// before it cancels `n2` and contents.
fn uncancelled_minors() -> (PolyRing<QMal>, Vec<P>) {
    use tetrapair::mechanism::frames::{vertex, Frame};
    let sys = constraints::derive(QMal).unwrap();
    let (ring, _q, rot) = rotation::general(QMal).unwrap();
    let base: Vec<[P; 3]> = (1..=4)
        .map(|i| {
            let v = vertex(Frame::Q, i);
            std::array::from_fn(|r| {
                (0..3).fold(Poly::zero(), |acc, c| ring.add(&acc, &ring.mul(&rot.m[r][c], &ring.int(v[c]))))
            })
        })
        .collect();
    let with_b = |k: Option<usize>| {
        let pts: [[P; 3]; 4] = std::array::from_fn(|i| {
            let mut p = base[i].clone();
            if let Some(k) = k {
                p[k] = ring.add(&p[k], &rot.n2);
            }
            p
        });
        constraints::residuals_of(&sys, &sys.coplanarity, &ring, &pts, &rot.n2, None).unwrap()
    };
    let r0 = with_b(None);
    let rk = [with_b(Some(0)), with_b(Some(1)), with_b(Some(2))];
    let m = Matrix::from_fn(6, 4, |i, j| if j < 3 { ring.sub(&rk[j][i], &r0[i]) } else { ring.neg(&r0[i]) });
    let ms = minors(&ring, &m, 4).unwrap();
    (ring, ms.into_iter().map(|mi| mi.value().clone()).collect())
}

#[test]
fn uncancelled_minors_contain_the_cancelled_factors() {
    let (ring, ms) = engine_minors();
    let (ring2, big) = uncancelled_minors();
    assert_eq!(ring.vars(), ring2.vars());
    let n2 = parse(&ring, "w^2 + x^2 + y^2 + z^2").unwrap();
    for (m, b) in ms.iter().zip(&big) {
        assert_eq!(ring.degree(b), Some(16));
        let fb = factor(&ring, b).unwrap();
        let fm = factor(&ring, m).unwrap();
        // Every irreducible factor of the cancelled minor divides the
        // uncancelled one at least as often.
        for (g, e) in &fm.factors {
            let eb = fb.factors.iter().find(|(h, _)| h == g).map(|(_, e)| *e).unwrap_or(0);
            assert!(eb >= *e, "{} in {}", ring.fmt_elem(g), fb.to_text(&ring));
        }
        // The uncancelled system carries n2 four more times.
        let en2 = |f: &tetrapair::poly::factor::Factorization<_>| f.factors.iter().find(|(h, _)| *h == n2).unwrap().1;
        assert_eq!(en2(&fb), en2(&fm) + 4);
    }
}
