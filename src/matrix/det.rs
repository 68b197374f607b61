//! Determinants of square matrices, four ways.
//!
//! - [`det_bareiss`]: fraction-free elimination (Bareiss 1968) over any
//!   integral domain, dividing exactly with [`Ring::exact_div`]; no
//!   fractions, so it serves matrices of polynomials.
//! - [`det_gauss`]: Gaussian elimination with division, over a field.
//! - [`det_cofactor`]: Laplace expansion along the first row, the naive
//!   reference the others are tested against.
//! - [`det_expand`]: Laplace expansion with every minor computed once
//!   (n·2ⁿ⁻¹ products, no division), the fastest method for small
//!   matrices of polynomials, where exact division is the expensive step.
//!
//! [`det`] is the everyday entry point: closed formulas for n ≤ 3,
//! [`det_expand`] for n ≤ 6, Bareiss beyond. (Measured with the basic
//! polynomial arithmetic, test profile: a dense 5×5 matrix of quadratics in
//! 5 variables takes about 25 ms by expansion and 2.3 s by Bareiss, the
//! 5×5 Vandermonde matrix 0.15 ms against 10 ms; over Q at 6×6 the two are
//! within a factor of 2.)
//!
//! Every function returns [`Error::Dimension`] for a non-square matrix, and
//! the determinant of the 0×0 matrix is 1 (the empty product).

use super::Matrix;
use crate::error::{Error, Result};
use crate::field::{Field, Ring};

fn check_square<E>(m: &Matrix<E>, op: &'static str) -> Result<usize> {
    if !m.is_square() {
        return Err(Error::Dimension {
            op,
            expected: "a square matrix".to_string(),
            got: format!("a {}x{} matrix", m.nrows(), m.ncols()),
        });
    }
    Ok(m.nrows())
}

/// The index of the first row `>= from` whose entry in column `col` is
/// nonzero.
fn find_pivot<R: Ring>(ring: &R, m: &Matrix<R::Elem>, from: usize, col: usize) -> Option<usize> {
    (from..m.nrows()).find(|&i| !ring.is_zero(&m[(i, col)]))
}

/// The largest size for which [`det`] uses [`det_expand`].
const EXPAND_MAX: usize = 6;

/// The largest size [`det_expand`] accepts (its table has 2ⁿ entries).
pub const EXPAND_LIMIT: usize = 20;

/// The determinant: the closed formula for n ≤ 3, division-free
/// [`det_expand`] for n ≤ 6, [`det_bareiss`] for larger n.
/// [`Error::Dimension`] for a non-square matrix.
pub fn det<R: Ring>(ring: &R, m: &Matrix<R::Elem>) -> Result<R::Elem> {
    match check_square(m, "det")? {
        0 => Ok(ring.one()),
        1 => Ok(m[(0, 0)].clone()),
        2 => Ok(ring.sub(&ring.mul(&m[(0, 0)], &m[(1, 1)]), &ring.mul(&m[(0, 1)], &m[(1, 0)]))),
        3 => det3(ring, m),
        n if n <= EXPAND_MAX => det_expand(ring, m),
        _ => det_bareiss(ring, m),
    }
}

/// The determinant of a 3×3 matrix by the rule of Sarrus, written as a
/// first-row expansion with three 2×2 minors (9 multiplications and no
/// division). [`Error::Dimension`] unless the matrix is 3×3.
pub fn det3<R: Ring>(ring: &R, m: &Matrix<R::Elem>) -> Result<R::Elem> {
    if m.nrows() != 3 || m.ncols() != 3 {
        return Err(Error::Dimension {
            op: "det3",
            expected: "a 3x3 matrix".to_string(),
            got: format!("a {}x{} matrix", m.nrows(), m.ncols()),
        });
    }
    let a = |i: usize, j: usize| &m[(i, j)];
    let minor = |j: usize, k: usize| ring.sub(&ring.mul(a(1, j), a(2, k)), &ring.mul(a(1, k), a(2, j)));
    let mut acc = ring.mul(a(0, 0), &minor(1, 2));
    acc = ring.sub(&acc, &ring.mul(a(0, 1), &minor(0, 2)));
    ring.mul_add_assign(&mut acc, a(0, 2), &minor(0, 1));
    Ok(acc)
}

/// The determinant by fraction-free Bareiss elimination, over any integral
/// domain (Q, number fields, polynomial rings over them).
///
/// Step k replaces each entry below and right of the pivot by
/// `(a_kk a_ij − a_ik a_kj) / p`, where `p` is the previous pivot (1 at the
/// start); by Sylvester's identity the quotient is exact and every entry
/// stays a minor of the input, so no fractions and no coefficient blow-up
/// beyond the size of the minors. A zero pivot is replaced by swapping in a
/// later row with a nonzero entry in that column, flipping the sign; if none
/// exists the determinant is 0.
///
/// Errors: [`Error::Dimension`] for a non-square matrix;
/// [`Error::NotDivisible`] if an exact division fails, which happens only
/// when the ring is not an integral domain. Over a polynomial ring the
/// intermediate products have up to twice the degree of the final minors;
/// [`crate::poly::PolyRing`] multiplication panics if that overflows its
/// packed exponents (far beyond the sizes used in tetrapair).
pub fn det_bareiss<R: Ring>(ring: &R, m: &Matrix<R::Elem>) -> Result<R::Elem> {
    let n = check_square(m, "det_bareiss")?;
    if n == 0 {
        return Ok(ring.one());
    }
    let mut a = m.clone();
    let mut negate = false;
    let mut prev = ring.one();
    for k in 0..n - 1 {
        let Some(p) = find_pivot(ring, &a, k, k) else {
            return Ok(ring.zero());
        };
        if p != k {
            a.swap_rows(p, k);
            negate = !negate;
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let t = ring.sub(&ring.mul(&a[(k, k)], &a[(i, j)]), &ring.mul(&a[(i, k)], &a[(k, j)]));
                a[(i, j)] =
                    if ring.is_one(&prev) { t } else { ring.exact_div(&t, &prev).ok_or(Error::NotDivisible)? };
            }
            a[(i, k)] = ring.zero();
        }
        prev = a[(k, k)].clone();
    }
    let d = a[(n - 1, n - 1)].clone();
    Ok(if negate { ring.neg(&d) } else { d })
}

/// The determinant by Gaussian elimination with division, over a field:
/// the product of the pivots, with a sign flip per row swap.
/// [`Error::Dimension`] for a non-square matrix.
pub fn det_gauss<F: Field>(field: &F, m: &Matrix<F::Elem>) -> Result<F::Elem> {
    let n = check_square(m, "det_gauss")?;
    let mut a = m.clone();
    let mut d = field.one();
    for k in 0..n {
        let Some(p) = find_pivot(field, &a, k, k) else {
            return Ok(field.zero());
        };
        if p != k {
            a.swap_rows(p, k);
            d = field.neg(&d);
        }
        let pivot = a[(k, k)].clone();
        d = field.mul(&d, &pivot);
        let inv = field.inv(&pivot)?;
        for i in k + 1..n {
            if field.is_zero(&a[(i, k)]) {
                continue;
            }
            let factor = field.mul(&a[(i, k)], &inv);
            for j in k + 1..n {
                let t = field.mul(&factor, &a[(k, j)]);
                a[(i, j)] = field.sub(&a[(i, j)], &t);
            }
            a[(i, k)] = field.zero();
        }
    }
    Ok(d)
}

/// The determinant by Laplace (cofactor) expansion along the first row.
///
/// This is the naive reference implementation: it costs about n!
/// multiplications, so it is meant for n ≤ 6 or so (tests use n ≤ 4); it
/// accepts any n but becomes impractically slow quickly. Zero entries of
/// the expanded row are skipped. [`Error::Dimension`] for a non-square
/// matrix.
pub fn det_cofactor<R: Ring>(ring: &R, m: &Matrix<R::Elem>) -> Result<R::Elem> {
    let n = check_square(m, "det_cofactor")?;
    let cols: Vec<usize> = (0..n).collect();
    Ok(laplace(ring, m, 0, &cols))
}

/// The determinant of the submatrix of rows `row..` and the columns `cols`
/// (in order), expanded along its first row.
fn laplace<R: Ring>(ring: &R, m: &Matrix<R::Elem>, row: usize, cols: &[usize]) -> R::Elem {
    match cols.len() {
        0 => return ring.one(),
        1 => return m[(row, cols[0])].clone(),
        _ => {}
    }
    let mut acc = ring.zero();
    for (pos, &c) in cols.iter().enumerate() {
        let a = &m[(row, c)];
        if ring.is_zero(a) {
            continue;
        }
        let rest: Vec<usize> = cols.iter().copied().filter(|&x| x != c).collect();
        let sub = laplace(ring, m, row + 1, &rest);
        let term = ring.mul(a, &sub);
        acc = if pos % 2 == 0 { ring.add(&acc, &term) } else { ring.sub(&acc, &term) };
    }
    acc
}

/// The determinant by Laplace expansion with memoised minors, over any
/// commutative ring (no division at all).
///
/// Expanding along rows from the bottom, the minor on the last `s` rows and
/// a column set `S` (|S| = s) is `Σ_{j ∈ S} ± a_{n−s, j} · minor(S \ {j})`;
/// each of the 2ⁿ column sets is computed once, for n·2ⁿ⁻¹ products in all.
/// [`Error::Dimension`] for a non-square matrix;
/// [`Error::Unsupported`] for n > [`EXPAND_LIMIT`] (the table would not fit).
pub fn det_expand<R: Ring>(ring: &R, m: &Matrix<R::Elem>) -> Result<R::Elem> {
    let n = check_square(m, "det_expand")?;
    if n > EXPAND_LIMIT {
        return Err(Error::Unsupported { what: format!("det_expand of a {n}x{n} matrix (at most {EXPAND_LIMIT})") });
    }
    // table[S] = det of rows n-|S|.. and columns S (bit j of S = column j).
    let mut table: Vec<R::Elem> = Vec::with_capacity(1 << n);
    table.push(ring.one());
    for set in 1usize..1 << n {
        let row = n - set.count_ones() as usize;
        let mut acc = ring.zero();
        let mut pos = 0;
        for j in 0..n {
            if set & (1 << j) == 0 {
                continue;
            }
            let a = &m[(row, j)];
            let sub = &table[set & !(1 << j)];
            if !ring.is_zero(a) && !ring.is_zero(sub) {
                let term = ring.mul(a, sub);
                acc = if pos % 2 == 0 { ring.add(&acc, &term) } else { ring.sub(&acc, &term) };
            }
            pos += 1;
        }
        table.push(acc);
    }
    Ok(table.pop().expect("the full column set"))
}
