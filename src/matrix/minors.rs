//! Minors: the determinants of all k×k submatrices of an m×n matrix.
//!
//! Canonical order: a [`Minor`] is named by its row set and its column set,
//! each a strictly increasing list of indices; the list of all minors is
//! sorted lexicographically by row set, then by column set. There are
//! C(m, k) · C(n, k) of them. The rank of a matrix over a domain is the
//! largest k with a nonzero k×k minor, and the vanishing of all minors of a
//! given size is how singular configurations are stated.

use super::det::det;
use super::Matrix;
use crate::error::Result;
use crate::field::Ring;

/// One k×k minor: the determinant of the submatrix on `rows` × `cols`.
///
/// **Invariant:** `rows` and `cols` are strictly increasing, of equal length.
#[derive(Clone, Debug, PartialEq)]
pub struct Minor<E> {
    rows: Vec<usize>,
    cols: Vec<usize>,
    value: E,
}

impl<E> Minor<E> {
    /// The row indices, increasing.
    pub fn rows(&self) -> &[usize] {
        &self.rows
    }
    /// The column indices, increasing.
    pub fn cols(&self) -> &[usize] {
        &self.cols
    }
    /// The determinant of the submatrix.
    pub fn value(&self) -> &E {
        &self.value
    }
    /// The determinant, consuming the minor.
    pub fn into_value(self) -> E {
        self.value
    }
}

/// All k-element subsets of `0..n`, each increasing, in lexicographic
/// order; C(n, k) of them (none when k > n, one empty subset when k = 0).
pub fn combinations(n: usize, k: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    if k > n {
        return out;
    }
    let mut c: Vec<usize> = (0..k).collect();
    loop {
        out.push(c.clone());
        // Find the rightmost index that can still move right.
        let Some(i) = (0..k).rev().find(|&i| c[i] < n - k + i) else {
            return out;
        };
        c[i] += 1;
        for j in i + 1..k {
            c[j] = c[j - 1] + 1;
        }
    }
}

/// All k×k minors of `m`, in the canonical order of the module
/// documentation, each computed by [`det`] (closed formulas up to 3×3,
/// division-free memoised expansion up to 6×6, fraction-free Bareiss
/// elimination beyond).
///
/// For `k > min(nrows, ncols)` there is no k×k submatrix and the result is
/// `Ok` of an empty list (so "all k×k minors vanish" holds vacuously, as in
/// the rank criterion). For `k = 0` the result is the single empty minor 1.
/// Errors are those of [`det`]: [`crate::Error::NotDivisible`] only over a
/// ring that is not an integral domain.
pub fn minors<R: Ring>(ring: &R, m: &Matrix<R::Elem>, k: usize) -> Result<Vec<Minor<R::Elem>>> {
    let row_sets = combinations(m.nrows(), k);
    let col_sets = combinations(m.ncols(), k);
    let mut out = Vec::with_capacity(row_sets.len() * col_sets.len());
    for rows in &row_sets {
        for cols in &col_sets {
            let sub = m.submatrix(rows, cols)?;
            out.push(Minor { rows: rows.clone(), cols: cols.clone(), value: det(ring, &sub)? });
        }
    }
    Ok(out)
}
