//! Exact matrices: known answers, algebraic laws (proptest) over QMal, QNum
//! and PolyRing<QMal>, typed errors, and differential checks (malachite vs
//! num; Bareiss vs Gauss vs cofactor; fraction-free rank vs minors).

use crate::common::strategies::small_ratio;
use proptest::prelude::*;
use tetrapair::field::{Field, QMal, QNum, RationalField, Ring};
use tetrapair::matrix::{
    combinations, det, det3, det_bareiss, det_cofactor, det_expand, det_gauss, kernel, minors, rank, rank_domain, rref,
    solve, vec_text, Matrix, Solution, EXPAND_LIMIT,
};
use tetrapair::poly::{Order, Poly, PolyRing};
use tetrapair::Error;

// ---------------------------------------------------------------- helpers

/// A matrix of integers in any ring.
fn ints<R: Ring>(r: &R, rows: &[&[i64]]) -> Matrix<R::Elem> {
    Matrix::from_rows(rows.iter().map(|row| row.iter().map(|&x| r.from_i64(x)).collect()).collect())
        .expect("rectangular")
}

/// A matrix of rationals `n/d` from raw row-major data.
fn ratios<F: Field>(f: &F, rows: usize, cols: usize, data: &[(i64, i64)]) -> Matrix<F::Elem> {
    let v = data.iter().map(|&(n, d)| f.from_ratio(n, d).expect("d > 0")).collect();
    Matrix::from_vec(rows, cols, v).expect("shape")
}

fn is_dimension<T: std::fmt::Debug>(r: tetrapair::Result<T>) -> bool {
    matches!(r, Err(Error::Dimension { .. }))
}

fn poly_ring() -> PolyRing<QMal> {
    PolyRing::new(QMal, &["x", "y", "z"], Order::Grevlex).expect("ring")
}

/// A polynomial of `poly_ring()` from (exponents of x, y, z, coefficient).
fn poly(r: &PolyRing<QMal>, terms: &[(u32, u32, u32, i64)]) -> Poly<malachite_q::Rational> {
    r.from_terms(terms.iter().map(|&(a, b, c, k)| (vec![a, b, c], QMal.from_i64(k))).collect())
        .expect("small exponents")
}

// ------------------------------------------------------------ strategies

/// A rational entry, biased towards small integers so that singular
/// matrices are common.
fn entry() -> impl Strategy<Value = (i64, i64)> {
    prop_oneof![3 => (-2i64..=2).prop_map(|n| (n, 1)), 1 => small_ratio()]
}

/// An `r × c` matrix (0 ≤ r ≤ max_r, 0 ≤ c ≤ max_c) as raw data.
fn raw_matrix(max_r: usize, max_c: usize) -> impl Strategy<Value = (usize, usize, Vec<(i64, i64)>)> {
    (0..=max_r, 0..=max_c).prop_flat_map(|(r, c)| (Just(r), Just(c), proptest::collection::vec(entry(), r * c)))
}

/// Row-major rational entries `(numerator, denominator)`.
type RawEntries = Vec<(i64, i64)>;

/// Two square n×n matrices (0 ≤ n ≤ max_n) as raw data.
fn raw_square_pair(max_n: usize) -> impl Strategy<Value = (usize, RawEntries, RawEntries)> {
    (0..=max_n).prop_flat_map(|n| {
        (Just(n), proptest::collection::vec(entry(), n * n), proptest::collection::vec(entry(), n * n))
    })
}

/// Factors B (m×k) and C (k×n) of a matrix of rank at most k.
type LowRank = (usize, usize, usize, Vec<(i64, i64)>, Vec<(i64, i64)>);
fn raw_low_rank() -> impl Strategy<Value = LowRank> {
    (1usize..=5, 1usize..=5, 0usize..=3).prop_flat_map(|(m, n, k)| {
        (
            Just(m),
            Just(n),
            Just(k),
            proptest::collection::vec(entry(), m * k),
            proptest::collection::vec(entry(), k * n),
        )
    })
}

/// A polynomial in x, y, z of degree ≤ 2 per variable with up to 3 terms.
type RawPoly = Vec<(u32, u32, u32, i64)>;
fn raw_poly() -> impl Strategy<Value = RawPoly> {
    proptest::collection::vec((0u32..=2, 0u32..=1, 0u32..=1, -3i64..=3), 0..=3)
}

fn raw_poly_square(max_n: usize) -> impl Strategy<Value = (usize, Vec<RawPoly>, Vec<RawPoly>)> {
    (0..=max_n).prop_flat_map(|n| {
        (Just(n), proptest::collection::vec(raw_poly(), n * n), proptest::collection::vec(raw_poly(), n * n))
    })
}

fn poly_matrix(r: &PolyRing<QMal>, n: usize, cols: usize, data: &[RawPoly]) -> Matrix<Poly<malachite_q::Rational>> {
    Matrix::from_vec(n, cols, data.iter().map(|t| poly(r, t)).collect()).expect("shape")
}

// ------------------------------------------------------------ law suites

/// Determinant laws over any integral domain: multiplicativity, transpose
/// invariance, Bareiss = closed formula/dispatch = cofactor, det(I) = 1.
fn det_laws<R: Ring>(r: &R, a: &Matrix<R::Elem>, b: &Matrix<R::Elem>) {
    let ctx = || format!("A =\n{}\nB =\n{}", a.to_text(r), b.to_text(r));
    let da = det_bareiss(r, a).expect("square");
    let db = det_bareiss(r, b).expect("square");
    let ab = a.mul(r, b).expect("same size");
    assert_eq!(det_bareiss(r, &ab).expect("square"), r.mul(&da, &db), "det(AB) = det A det B; {}", ctx());
    assert_eq!(det_bareiss(r, &a.transpose()).expect("square"), da, "det(Aᵀ) = det A; {}", ctx());
    assert_eq!(det_cofactor(r, a).expect("square"), da, "cofactor = Bareiss; {}", ctx());
    assert_eq!(det_expand(r, a).expect("square"), da, "memoised expansion = Bareiss; {}", ctx());
    assert_eq!(det(r, a).expect("square"), da, "det = Bareiss; {}", ctx());
    assert_eq!(det_bareiss(r, &Matrix::identity(r, a.nrows())).expect("square"), r.one(), "det I = 1");
    // Swapping two rows flips the sign.
    if a.nrows() >= 2 {
        let mut order: Vec<usize> = (0..a.nrows()).collect();
        order.swap(0, 1);
        let all: Vec<usize> = (0..a.ncols()).collect();
        let swapped = a.submatrix(&order, &all).expect("in range");
        assert_eq!(det_bareiss(r, &swapped).expect("square"), r.neg(&da), "row swap negates; {}", ctx());
    }
}

/// Matrix-ring laws: associativity and distributivity of the product,
/// (AB)ᵀ = BᵀAᵀ, A·I = A.
fn matrix_ring_laws<R: Ring>(r: &R, a: &Matrix<R::Elem>, b: &Matrix<R::Elem>) {
    let ab = a.mul(r, b).expect("square");
    assert!(ab.is_valid() && ab.transpose().is_valid(), "products keep the shape invariant");
    assert_eq!(ab.mul(r, a).unwrap(), a.mul(r, &b.mul(r, a).unwrap()).unwrap(), "(AB)A = A(BA)");
    assert_eq!(
        a.mul(r, &a.add(r, b).unwrap()).unwrap(),
        a.mul(r, a).unwrap().add(r, &ab).unwrap(),
        "A(A + B) = AA + AB"
    );
    assert_eq!(ab.transpose(), b.transpose().mul(r, &a.transpose()).unwrap(), "(AB)ᵀ = BᵀAᵀ");
    assert_eq!(a.mul(r, &Matrix::identity(r, a.ncols())).unwrap(), *a, "AI = A");
    assert!(a.sub(r, a).unwrap().is_zero(r), "A - A = 0");
    let two = r.from_i64(2);
    assert_eq!(a.scale(r, &two), a.add(r, a).unwrap(), "2A = A + A");
}

/// Field laws of elimination on any (rectangular) matrix: RREF shape,
/// rank + nullity = n, A k = 0, fraction-free rank = rank, Gauss = Bareiss.
fn echelon_laws<F: Field>(f: &F, a: &Matrix<F::Elem>) {
    let ctx = || format!("A =\n{}", a.to_text(f));
    let red = rref(f, a);
    let rk = red.rank();
    assert!(red.matrix().is_valid(), "RREF keeps the shape invariant; {}", ctx());
    assert_eq!((red.matrix().nrows(), red.matrix().ncols()), (a.nrows(), a.ncols()), "RREF keeps the shape");
    assert!(red.pivots().windows(2).all(|w| w[0] < w[1]), "pivots increase; {}", ctx());
    for (i, &p) in red.pivots().iter().enumerate() {
        assert!(f.is_one(&red.matrix()[(i, p)]), "pivot is 1; {}", ctx());
        for k in 0..a.nrows() {
            assert!(k == i || f.is_zero(&red.matrix()[(k, p)]), "pivot column clean; {}", ctx());
        }
        for j in 0..p {
            assert!(f.is_zero(&red.matrix()[(i, j)]), "zeros before pivot; {}", ctx());
        }
    }
    for i in rk..a.nrows() {
        assert!(red.matrix().row(i).unwrap().iter().all(|x| f.is_zero(x)), "zero rows last; {}", ctx());
    }
    assert_eq!(rref(f, red.matrix()), red, "RREF is idempotent; {}", ctx());
    let ker = kernel(f, a);
    assert_eq!(rk + ker.len(), a.ncols(), "rank + nullity = n; {}", ctx());
    for k in &ker {
        let ak = a.mul_vec(f, k).unwrap();
        assert!(ak.iter().all(|x| f.is_zero(x)), "A k = 0 for k = {}; {}", vec_text(f, k), ctx());
    }
    assert_eq!(rank_domain(f, a).unwrap(), rk, "fraction-free rank = rank; {}", ctx());
    assert_eq!(rank(f, &a.transpose()), rk, "row rank = column rank; {}", ctx());
    if a.is_square() {
        let g = det_gauss(f, a).unwrap();
        assert_eq!(g, det_bareiss(f, a).unwrap(), "Gauss = Bareiss; {}", ctx());
        assert_eq!(f.is_zero(&g), rk < a.nrows(), "det = 0 iff singular; {}", ctx());
    }
}

/// What `solve` promises, checked against the definition.
fn solve_laws<F: Field>(f: &F, a: &Matrix<F::Elem>, b: &[F::Elem]) {
    let ctx = || format!("A =\n{}\nb = {}", a.to_text(f), vec_text(f, b));
    let n = a.ncols();
    let aug = Matrix::from_fn(a.nrows(), n + 1, |i, j| if j < n { a[(i, j)].clone() } else { b[i].clone() });
    match solve(f, a, b).expect("dimensions fit") {
        Solution::Unique(x) => {
            assert_eq!(a.mul_vec(f, &x).unwrap(), b, "A x = b; {}", ctx());
            assert_eq!(rank(f, a), n, "unique means full column rank; {}", ctx());
        }
        Solution::Inconsistent => {
            assert!(rank(f, &aug) > rank(f, a), "rank [A|b] > rank A; {}", ctx());
        }
        Solution::Underdetermined { rank: rk, particular, kernel: ker } => {
            assert_eq!(a.mul_vec(f, &particular).unwrap(), b, "A x0 = b; {}", ctx());
            assert_eq!(rk, rank(f, a), "reported rank; {}", ctx());
            assert!(rk < n, "underdetermined means free variables; {}", ctx());
            assert_eq!(ker, kernel(f, a), "kernel is the canonical kernel; {}", ctx());
            // x0 + k solves too.
            for k in &ker {
                let x: Vec<_> = particular.iter().zip(k).map(|(p, q)| f.add(p, q)).collect();
                assert_eq!(a.mul_vec(f, &x).unwrap(), b, "A (x0 + k) = b; {}", ctx());
            }
        }
    }
}

/// The largest k such that some k×k minor is nonzero.
fn rank_by_minors<R: Ring>(r: &R, a: &Matrix<R::Elem>) -> usize {
    (0..=a.nrows().min(a.ncols()))
        .rev()
        .find(|&k| minors(r, a, k).unwrap().iter().any(|m| !r.is_zero(m.value())))
        .expect("the 0x0 minor is 1")
}

// ---------------------------------------------------------- known answers

#[test]
fn known_determinants() {
    let q = QMal;
    let m = ints(&q, &[&[1, 2, 3], &[4, 5, 6], &[7, 8, 10]]);
    for d in
        [det(&q, &m), det3(&q, &m), det_bareiss(&q, &m), det_gauss(&q, &m), det_cofactor(&q, &m), det_expand(&q, &m)]
    {
        assert_eq!(q.fmt_elem(&d.unwrap()), "-3");
    }
    // The 0x0 determinant is the empty product.
    let empty: Matrix<malachite_q::Rational> = Matrix::from_rows(vec![]).unwrap();
    assert_eq!(det_bareiss(&q, &empty).unwrap(), q.one());
    assert_eq!(det_gauss(&q, &empty).unwrap(), q.one());
    assert_eq!(det_cofactor(&q, &empty).unwrap(), q.one());
    assert_eq!(det(&q, &empty).unwrap(), q.one());
    // A zero first pivot forces a row swap; the sign must follow.
    let p = ints(&q, &[&[0, 1, 0, 0], &[1, 0, 0, 0], &[0, 0, 0, 1], &[0, 0, 1, 0]]);
    assert_eq!(det_bareiss(&q, &p).unwrap(), q.one());
    let p3 = ints(&q, &[&[0, 0, 1, 0], &[1, 0, 0, 0], &[0, 1, 0, 0], &[0, 0, 0, 2]]);
    assert_eq!(q.fmt_elem(&det_bareiss(&q, &p3).unwrap()), "2");
    assert_eq!(q.fmt_elem(&det_gauss(&q, &p3).unwrap()), "2");
    // Hilbert matrix of order 4: det = 1/6048000.
    let h = Matrix::from_fn(4, 4, |i, j| q.from_ratio(1, (i + j + 1) as i64).unwrap());
    assert_eq!(q.fmt_elem(&det_bareiss(&q, &h).unwrap()), "1/6048000");
    assert_eq!(q.fmt_elem(&det_gauss(&q, &h).unwrap()), "1/6048000");
}

#[test]
fn canonical_text() {
    let q = QMal;
    let m = Matrix::from_rows(vec![vec![q.from_i64(1), q.from_ratio(-1, 2).unwrap()], vec![q.zero(), q.from_i64(30)]])
        .unwrap();
    assert_eq!(m.to_text(&q), "[1, -1/2]\n[0, 30]");
    assert_eq!(m.transpose().to_text(&q), "[1, 0]\n[-1/2, 30]");
    let r = poly_ring();
    let pm = Matrix::from_rows(vec![vec![r.var("x").unwrap(), r.add(&r.var("y").unwrap(), &r.int(1))]]).unwrap();
    assert_eq!(pm.to_text(&r), "[x, y + 1]");
    let wide: Matrix<malachite_q::Rational> = Matrix::from_rows(vec![vec![], vec![]]).unwrap();
    assert_eq!((wide.nrows(), wide.ncols()), (2, 0));
    assert_eq!(wide.to_text(&q), "[]\n[]");
    assert_eq!(Matrix::<malachite_q::Rational>::from_rows(vec![]).unwrap().to_text(&q), "");
}

#[test]
fn accessors_and_shapes() {
    let q = QMal;
    let m = ints(&q, &[&[1, 2, 3], &[4, 5, 6]]);
    assert!(m.is_valid());
    assert_eq!(m.get(1, 2), Some(&q.from_i64(6)));
    assert_eq!(m.get(2, 0), None);
    assert_eq!(m.get(0, 3), None);
    assert_eq!(m.row(1).unwrap(), &[q.from_i64(4), q.from_i64(5), q.from_i64(6)][..]);
    assert!(m.row(2).is_none());
    assert_eq!(m.col(1), Some(vec![q.from_i64(2), q.from_i64(5)]));
    assert_eq!(m.rows().count(), 2);
    let s = m.submatrix(&[1, 0], &[2, 0]).unwrap();
    assert_eq!(s.to_text(&q), "[6, 4]\n[3, 1]");
    assert_eq!(m.mul_vec(&q, &[q.one(), q.one(), q.one()]).unwrap(), vec![q.from_i64(6), q.from_i64(15)]);
    let mt = m.mul(&q, &m.transpose()).unwrap();
    assert_eq!(mt.to_text(&q), "[14, 32]\n[32, 77]");
    assert_eq!(m.map(|x| QNum.from_rational(x)).to_text(&QNum), m.to_text(&q));
    assert_eq!(m.clone().into_rows().len(), 2);
    assert_eq!(Matrix::from_vec(2, 3, m.as_slice().to_vec()).unwrap(), m);
    assert_eq!(Matrix::<malachite_q::Rational>::zeros(&q, 2, 3).to_text(&q), "[0, 0, 0]\n[0, 0, 0]");
    assert_eq!(Matrix::column(vec![q.one(), q.zero()]).to_text(&q), "[1]\n[0]");
}

#[test]
fn vandermonde_polynomial() {
    // det [x_i^j] = prod_{i<j} (x_j - x_i), exactly, in Q[a, b, c, d].
    let r = PolyRing::new(QMal, &["a", "b", "c", "d"], Order::Grevlex).unwrap();
    let xs: Vec<_> = (0..4).map(|i| r.gen(i)).collect();
    let v = Matrix::from_fn(4, 4, |i, j| r.pow(&xs[i], j as u64));
    let mut expected = r.one();
    for i in 0..4 {
        for j in i + 1..4 {
            expected = r.mul(&expected, &r.sub(&xs[j], &xs[i]));
        }
    }
    assert_eq!(det_bareiss(&r, &v).unwrap(), expected);
    assert_eq!(det_cofactor(&r, &v).unwrap(), expected);
    assert_eq!(det_expand(&r, &v).unwrap(), expected);
    assert_eq!(det(&r, &v).unwrap(), expected);
    assert_eq!(det_bareiss(&r, &v.transpose()).unwrap(), expected);
    assert!(r.is_valid(&det_bareiss(&r, &v).unwrap()));
    assert_eq!(r.degree(&expected), Some(6));
    assert_eq!(rank_domain(&r, &v).unwrap(), 4);
    // Two equal nodes: rank drops to 3 and the determinant vanishes.
    let w = Matrix::from_fn(4, 4, |i, j| r.pow(&xs[i.min(2)], j as u64));
    assert!(r.is_zero(&det_bareiss(&r, &w).unwrap()));
    assert_eq!(rank_domain(&r, &w).unwrap(), 3);
}

#[test]
fn vandermonde_integers() {
    let q = QNum;
    let nodes = [1i64, 2, 3, 5, 7, -4];
    let v = Matrix::from_fn(6, 6, |i, j| q.pow(&q.from_i64(nodes[i]), j as u64));
    let mut expected = 1i64;
    for i in 0..6 {
        for j in i + 1..6 {
            expected *= nodes[j] - nodes[i];
        }
    }
    assert_eq!(det_bareiss(&q, &v).unwrap(), q.from_i64(expected));
    assert_eq!(det_gauss(&q, &v).unwrap(), q.from_i64(expected));
    assert_eq!(det_cofactor(&q, &v).unwrap(), q.from_i64(expected));
    assert_eq!(
        det(&QMal, &v.map(|x| QMal.from_decimal_str(&q.fmt_elem(x)).unwrap())).unwrap(),
        QMal.from_i64(expected)
    );
}

#[test]
fn rank_deficient_example() {
    let q = QMal;
    // Row 3 = row 1 + row 2.
    let m = ints(&q, &[&[1, 2, 0, -1], &[0, 1, 1, 2], &[1, 3, 1, 1]]);
    let red = rref(&q, &m);
    assert_eq!(red.pivots(), &[0, 1]);
    assert_eq!(red.free_columns(), vec![2, 3]);
    assert_eq!(red.matrix().to_text(&q), "[1, 0, -2, -5]\n[0, 1, 1, 2]\n[0, 0, 0, 0]");
    assert_eq!(rank(&q, &m), 2);
    assert_eq!(rank_domain(&q, &m).unwrap(), 2);
    let ker = kernel(&q, &m);
    let texts: Vec<String> = ker.iter().map(|k| vec_text(&q, k)).collect();
    assert_eq!(texts, vec!["[2, -1, 1, 0]", "[5, -2, 0, 1]"]);
    // Consistent right-hand side: b = column sums of rows.
    let b = vec![q.from_i64(1), q.from_i64(2), q.from_i64(3)];
    match solve(&q, &m, &b).unwrap() {
        Solution::Underdetermined { rank, particular, kernel } => {
            assert_eq!(rank, 2);
            assert_eq!(vec_text(&q, &particular), "[-3, 2, 0, 0]");
            assert_eq!(kernel, ker);
        }
        other => panic!("expected underdetermined, got {other:?}"),
    }
    let bad = vec![q.from_i64(1), q.from_i64(2), q.from_i64(4)];
    assert_eq!(solve(&q, &m, &bad).unwrap(), Solution::Inconsistent);
    // A square invertible system.
    let a = ints(&q, &[&[2, 1], &[1, 3]]);
    let x = solve(&q, &a, &[q.from_i64(3), q.from_i64(5)]).unwrap();
    assert_eq!(x, Solution::Unique(vec![q.from_ratio(4, 5).unwrap(), q.from_ratio(7, 5).unwrap()]));
    // Matrices of polynomials: [[x, y], [x^2, x*y]] has rank 1.
    let r = poly_ring();
    let pm = Matrix::from_rows(vec![
        vec![poly(&r, &[(1, 0, 0, 1)]), poly(&r, &[(0, 1, 0, 1)])],
        vec![poly(&r, &[(2, 0, 0, 1)]), poly(&r, &[(1, 1, 0, 1)])],
    ])
    .unwrap();
    assert_eq!(rank_domain(&r, &pm).unwrap(), 1);
    assert!(r.is_zero(&det_bareiss(&r, &pm).unwrap()));
}

#[test]
fn minors_of_6x4() {
    let q = QMal;
    let m = Matrix::from_fn(6, 4, |i, j| q.from_i64(((i * 7 + j * j * 3 + i * j) % 11) as i64 - 5));
    let ms = minors(&q, &m, 4).unwrap();
    assert_eq!(ms.len(), 15);
    let row_sets: Vec<Vec<usize>> = ms.iter().map(|x| x.rows().to_vec()).collect();
    assert_eq!(row_sets, combinations(6, 4));
    for x in &ms {
        assert_eq!(x.cols(), &[0, 1, 2, 3]);
        let sub = m.submatrix(x.rows(), x.cols()).unwrap();
        assert_eq!(*x.value(), det_cofactor(&q, &sub).unwrap());
    }
    // 2x2 minors: C(6,2) C(4,2) = 90, sorted rows then cols.
    let m2 = minors(&q, &m, 2).unwrap();
    assert_eq!(m2.len(), 90);
    let keys: Vec<(Vec<usize>, Vec<usize>)> = m2.iter().map(|x| (x.rows().to_vec(), x.cols().to_vec())).collect();
    let mut sorted = keys.clone();
    sorted.sort();
    assert_eq!(keys, sorted);
    assert_eq!(keys[0], (vec![0, 1], vec![0, 1]));
    assert_eq!(keys[1], (vec![0, 1], vec![0, 2]));
    // Beyond min(m, n): no minors; k = 0: the single empty minor 1.
    assert!(minors(&q, &m, 5).unwrap().is_empty());
    let m0 = minors(&q, &m, 0).unwrap();
    assert_eq!(m0.len(), 1);
    assert_eq!(m0[0].clone().into_value(), q.one());
    assert_eq!(combinations(5, 0), vec![Vec::<usize>::new()]);
    assert!(combinations(2, 3).is_empty());
    assert_eq!(combinations(4, 2).len(), 6);
    assert_eq!(combinations(10, 3).len(), 120);
}

// ------------------------------------------------------------------ errors

#[test]
fn typed_errors() {
    let q = QMal;
    let rect = ints(&q, &[&[1, 2, 3], &[4, 5, 6]]);
    assert!(is_dimension(det(&q, &rect)));
    assert!(is_dimension(det3(&q, &rect)));
    assert!(is_dimension(det3(&q, &Matrix::identity(&q, 2))));
    assert!(is_dimension(det_bareiss(&q, &rect)));
    assert!(is_dimension(det_gauss(&q, &rect)));
    assert!(is_dimension(det_cofactor(&q, &rect)));
    assert!(is_dimension(det_expand(&q, &rect)));
    let big = Matrix::<malachite_q::Rational>::zeros(&q, EXPAND_LIMIT + 1, EXPAND_LIMIT + 1);
    assert!(matches!(det_expand(&q, &big), Err(Error::Unsupported { .. })));
    assert_eq!(det(&q, &big).unwrap(), q.zero());
    let ragged = Matrix::from_rows(vec![vec![q.one(), q.one()], vec![q.one()]]);
    assert!(is_dimension(ragged));
    assert!(is_dimension(Matrix::from_vec(2, 2, vec![q.one(); 3])));
    assert!(is_dimension(rect.mul(&q, &rect)));
    assert!(rect.mul(&q, &rect.transpose()).is_ok());
    assert!(is_dimension(rect.add(&q, &rect.transpose())));
    assert!(is_dimension(rect.sub(&q, &rect.transpose())));
    assert!(is_dimension(rect.mul_vec(&q, &[q.one(), q.one()])));
    assert!(is_dimension(solve(&q, &rect, &[q.one()])));
    assert!(is_dimension(rect.submatrix(&[2], &[0])));
    assert!(is_dimension(rect.submatrix(&[0], &[3])));
    let r = poly_ring();
    assert!(is_dimension(det_bareiss(&r, &Matrix::zeros(&r, 1, 2))));
    match rect.mul(&q, &rect) {
        Err(Error::Dimension { op, .. }) => assert_eq!(op, "matrix mul"),
        other => panic!("expected a dimension error, got {other:?}"),
    }
}

#[test]
fn empty_systems() {
    let q = QMal;
    // No unknowns: b = 0 is uniquely solved by the empty vector.
    let a = Matrix::<malachite_q::Rational>::zeros(&q, 2, 0);
    assert_eq!(solve(&q, &a, &[q.zero(), q.zero()]).unwrap(), Solution::Unique(vec![]));
    assert_eq!(solve(&q, &a, &[q.zero(), q.one()]).unwrap(), Solution::Inconsistent);
    // No equations: everything is free.
    let z = Matrix::<malachite_q::Rational>::zeros(&q, 0, 2);
    assert_eq!(rank(&q, &z), 0);
    assert_eq!(kernel(&q, &z).len(), 2);
    assert!(matches!(solve(&q, &z, &[]).unwrap(), Solution::Underdetermined { rank: 0, .. }));
}

// -------------------------------------------------------------------- laws

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn det_laws_rational((n, a, b) in raw_square_pair(4)) {
        det_laws(&QMal, &ratios(&QMal, n, n, &a), &ratios(&QMal, n, n, &b));
        det_laws(&QNum, &ratios(&QNum, n, n, &a), &ratios(&QNum, n, n, &b));
        matrix_ring_laws(&QMal, &ratios(&QMal, n, n, &a), &ratios(&QMal, n, n, &b));
    }

    #[test]
    fn det_methods_agree_5_to_8(
        n in 5usize..=8,
        a in proptest::collection::vec(entry(), 64),
    ) {
        let q = QMal;
        let m = ratios(&q, n, n, &a[..n * n]);
        let d = det_gauss(&q, &m).unwrap();
        prop_assert_eq!(&det_bareiss(&q, &m).unwrap(), &d);
        prop_assert_eq!(&det_expand(&q, &m).unwrap(), &d);
        prop_assert_eq!(&det(&q, &m).unwrap(), &d);
    }

    #[test]
    fn echelon_laws_rational((r, c, a) in raw_matrix(5, 5)) {
        echelon_laws(&QMal, &ratios(&QMal, r, c, &a));
        echelon_laws(&QNum, &ratios(&QNum, r, c, &a));
    }

    #[test]
    fn echelon_laws_low_rank((m, n, k, b, c) in raw_low_rank()) {
        let q = QMal;
        let a = ratios(&q, m, k, &b).mul(&q, &ratios(&q, k, n, &c)).unwrap();
        prop_assert!(rank(&q, &a) <= k);
        echelon_laws(&q, &a);
        prop_assert_eq!(rank_by_minors(&q, &a), rank(&q, &a));
    }

    #[test]
    fn solve_laws_rational((r, c, a) in raw_matrix(4, 4), rhs in proptest::collection::vec(entry(), 4)) {
        let b: Vec<_> = rhs[..r].iter().map(|&(n, d)| QMal.from_ratio(n, d).unwrap()).collect();
        solve_laws(&QMal, &ratios(&QMal, r, c, &a), &b);
        let bn: Vec<_> = rhs[..r].iter().map(|&(n, d)| QNum.from_ratio(n, d).unwrap()).collect();
        solve_laws(&QNum, &ratios(&QNum, r, c, &a), &bn);
    }

    #[test]
    fn solve_consistent_by_construction((r, c, a) in raw_matrix(4, 4), xs in proptest::collection::vec(entry(), 4)) {
        // b = A x is always solvable.
        let q = QMal;
        let a = ratios(&q, r, c, &a);
        let x: Vec<_> = xs[..c].iter().map(|&(n, d)| q.from_ratio(n, d).unwrap()).collect();
        let b = a.mul_vec(&q, &x).unwrap();
        prop_assert!(solve(&q, &a, &b).unwrap() != Solution::Inconsistent);
        solve_laws(&q, &a, &b);
    }

    #[test]
    fn minors_agree_with_cofactor((r, c, a) in raw_matrix(4, 5), k in 0usize..=4) {
        let q = QMal;
        let a = ratios(&q, r, c, &a);
        let ms = minors(&q, &a, k).unwrap();
        let expect = combinations(r, k).len() * combinations(c, k).len();
        prop_assert_eq!(ms.len(), expect);
        for m in &ms {
            let sub = a.submatrix(m.rows(), m.cols()).unwrap();
            prop_assert_eq!(m.value(), &det_cofactor(&q, &sub).unwrap());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn det_laws_polynomial((n, a, b) in raw_poly_square(3)) {
        let r = poly_ring();
        det_laws(&r, &poly_matrix(&r, n, n, &a), &poly_matrix(&r, n, n, &b));
        matrix_ring_laws(&r, &poly_matrix(&r, n, n, &a), &poly_matrix(&r, n, n, &b));
    }

    #[test]
    fn cofactor_bareiss_polynomial_4x4(a in proptest::collection::vec(raw_poly(), 16)) {
        let r = poly_ring();
        let m = poly_matrix(&r, 4, 4, &a);
        let d = det_bareiss(&r, &m).unwrap();
        prop_assert!(r.is_valid(&d));
        prop_assert_eq!(&d, &det_cofactor(&r, &m).unwrap());
        prop_assert_eq!(&d, &det_expand(&r, &m).unwrap());
        prop_assert_eq!(&d, &det_bareiss(&r, &m.transpose()).unwrap());
    }

    #[test]
    fn rank_domain_polynomial(
        (m, n, k) in (1usize..=4, 1usize..=4, 0usize..=3),
        b in proptest::collection::vec(raw_poly(), 12),
        c in proptest::collection::vec(raw_poly(), 12),
    ) {
        // A = B C with B m×k, C k×n has rank ≤ k; the fraction-free rank is
        // the largest size of a nonzero minor.
        let r = poly_ring();
        let a = poly_matrix(&r, m, k, &b[..m * k]).mul(&r, &poly_matrix(&r, k, n, &c[..k * n])).unwrap();
        let rk = rank_domain(&r, &a).unwrap();
        prop_assert!(rk <= k);
        prop_assert_eq!(rk, rank_by_minors(&r, &a));
    }
}

// ------------------------------------------------------------ differential

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn malachite_and_num_agree((r, c, a) in raw_matrix(5, 5)) {
        let am = ratios(&QMal, r, c, &a);
        let an = ratios(&QNum, r, c, &a);
        prop_assert_eq!(am.to_text(&QMal), an.to_text(&QNum));
        prop_assert_eq!(rref(&QMal, &am).matrix().to_text(&QMal), rref(&QNum, &an).matrix().to_text(&QNum));
        prop_assert_eq!(rref(&QMal, &am).pivots().to_vec(), rref(&QNum, &an).pivots().to_vec());
        let km: Vec<String> = kernel(&QMal, &am).iter().map(|k| vec_text(&QMal, k)).collect();
        let kn: Vec<String> = kernel(&QNum, &an).iter().map(|k| vec_text(&QNum, k)).collect();
        prop_assert_eq!(km, kn);
        if r == c {
            prop_assert_eq!(QMal.fmt_elem(&det_bareiss(&QMal, &am).unwrap()), QNum.fmt_elem(&det_bareiss(&QNum, &an).unwrap()));
            prop_assert_eq!(QMal.fmt_elem(&det_gauss(&QMal, &am).unwrap()), QNum.fmt_elem(&det_gauss(&QNum, &an).unwrap()));
        }
    }
}

/// The example of the `matrix` module's documentation, as written there.
#[test]
fn module_example_det_and_rank() {
    let q = QMal;
    let m = Matrix::from_rows(vec![
        vec![q.from_i64(1), q.from_i64(2), q.from_i64(3)],
        vec![q.from_i64(4), q.from_i64(5), q.from_i64(6)],
        vec![q.from_i64(7), q.from_i64(8), q.from_i64(10)],
    ])
    .unwrap();
    assert_eq!(q.fmt_elem(&det(&q, &m).unwrap()), "-3");
    assert_eq!(rank(&q, &m), 3);
}
