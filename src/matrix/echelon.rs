//! Row echelon forms and what they decide: rank, kernel, linear systems.
//!
//! Canonical form: the *reduced* row echelon form (RREF) of a matrix over a
//! field is unique. Each nonzero row starts with a 1 (its pivot), pivots move
//! strictly right going down, each pivot column is zero apart from its
//! pivot, and zero rows come last. So two backends that agree on Q print the
//! same RREF byte for byte.
//!
//! The kernel basis is canonical too: one vector per free (non-pivot)
//! column, in increasing column order, with that free variable 1, the other
//! free variables 0, and the pivot variables read off the RREF.
//!
//! Over an integral domain that is not a field (matrices of polynomials)
//! [`rank_domain`] eliminates fraction-free and returns the rank over the
//! fraction field.

use super::Matrix;
use crate::error::{Error, Result};
use crate::field::{Field, Ring};

/// A reduced row echelon form with its pivot columns.
///
/// **Invariant:** `matrix` is in reduced row echelon form and `pivots[i]`
/// is the column of the leading 1 of row `i`, strictly increasing; the rank
/// is `pivots.len()`.
#[derive(Clone, Debug, PartialEq)]
pub struct Rref<E> {
    matrix: Matrix<E>,
    pivots: Vec<usize>,
}

impl<E> Rref<E> {
    /// The reduced matrix (same shape as the input).
    pub fn matrix(&self) -> &Matrix<E> {
        &self.matrix
    }
    /// The pivot columns, increasing; `pivots()[i]` belongs to row `i`.
    pub fn pivots(&self) -> &[usize] {
        &self.pivots
    }
    /// The rank: the number of pivots.
    pub fn rank(&self) -> usize {
        self.pivots.len()
    }
    /// The columns without a pivot, increasing (the free variables).
    pub fn free_columns(&self) -> Vec<usize> {
        (0..self.matrix.ncols()).filter(|c| !self.pivots.contains(c)).collect()
    }
    /// The reduced matrix and the pivot columns.
    pub fn into_parts(self) -> (Matrix<E>, Vec<usize>) {
        (self.matrix, self.pivots)
    }
}

/// The reduced row echelon form of `m` over a field, by Gauss–Jordan
/// elimination (first nonzero entry of a column as pivot, which is exact
/// arithmetic's only concern).
///
/// Panics only if the field fails to invert a nonzero element, which would
/// be a bug in the field implementation.
pub fn rref<F: Field>(field: &F, m: &Matrix<F::Elem>) -> Rref<F::Elem> {
    let mut a = m.clone();
    let (rows, cols) = (a.nrows(), a.ncols());
    let mut pivots = Vec::new();
    let mut r = 0;
    for c in 0..cols {
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).find(|&i| !field.is_zero(&a[(i, c)])) else {
            continue;
        };
        a.swap_rows(p, r);
        let inv = field.inv(&a[(r, c)]).expect("a field inverts its nonzero elements");
        for j in c..cols {
            a[(r, j)] = field.mul(&a[(r, j)], &inv);
        }
        for i in 0..rows {
            if i == r || field.is_zero(&a[(i, c)]) {
                continue;
            }
            let factor = a[(i, c)].clone();
            for j in c..cols {
                let t = field.mul(&factor, &a[(r, j)]);
                a[(i, j)] = field.sub(&a[(i, j)], &t);
            }
        }
        pivots.push(c);
        r += 1;
    }
    Rref { matrix: a, pivots }
}

/// The rank of `m` over a field.
pub fn rank<F: Field>(field: &F, m: &Matrix<F::Elem>) -> usize {
    rref(field, m).rank()
}

/// The kernel vectors read off a reduced matrix: one per free column.
fn kernel_of_rref<F: Field>(field: &F, r: &Rref<F::Elem>, ncols: usize) -> Vec<Vec<F::Elem>> {
    r.free_columns()
        .into_iter()
        .map(|f| {
            let mut v = vec![field.zero(); ncols];
            v[f] = field.one();
            for (i, &p) in r.pivots.iter().enumerate() {
                v[p] = field.neg(&r.matrix[(i, f)]);
            }
            v
        })
        .collect()
}

/// A basis of the right null space `{x : m x = 0}` over a field, in the
/// canonical form of the module documentation: one vector (of length
/// `m.ncols()`) per free column, increasing, with that free variable 1.
/// The number of vectors is the nullity, `ncols − rank`.
pub fn kernel<F: Field>(field: &F, m: &Matrix<F::Elem>) -> Vec<Vec<F::Elem>> {
    kernel_of_rref(field, &rref(field, m), m.ncols())
}

/// The solution set of a linear system `A x = b`.
#[derive(Clone, Debug, PartialEq)]
pub enum Solution<E> {
    /// Exactly one solution (the columns of `A` are independent).
    Unique(Vec<E>),
    /// No solution: `rank [A | b] > rank A`.
    Inconsistent,
    /// Infinitely many solutions: `particular + span(kernel)`.
    Underdetermined {
        /// The rank of `A` (less than the number of unknowns).
        rank: usize,
        /// The solution with every free variable 0.
        particular: Vec<E>,
        /// The canonical kernel basis of `A` (see [`kernel`]).
        kernel: Vec<Vec<E>>,
    },
}

/// Solve `a x = b` over a field by reducing the augmented matrix `[a | b]`.
/// [`Error::Dimension`] unless `b.len() == a.nrows()`.
pub fn solve<F: Field>(field: &F, a: &Matrix<F::Elem>, b: &[F::Elem]) -> Result<Solution<F::Elem>> {
    let (rows, n) = (a.nrows(), a.ncols());
    if b.len() != rows {
        return Err(Error::Dimension {
            op: "solve",
            expected: format!("a right-hand side of length {rows}"),
            got: format!("length {}", b.len()),
        });
    }
    let aug = Matrix::from_fn(rows, n + 1, |i, j| if j < n { a[(i, j)].clone() } else { b[i].clone() });
    let red = rref(field, &aug);
    if red.pivots.last() == Some(&n) {
        return Ok(Solution::Inconsistent);
    }
    let mut x = vec![field.zero(); n];
    for (i, &p) in red.pivots.iter().enumerate() {
        x[p] = red.matrix[(i, n)].clone();
    }
    let rank = red.rank();
    if rank == n {
        return Ok(Solution::Unique(x));
    }
    // The pivots of [A | b] without the last column are the pivots of A,
    // and the reduced A is the left block; drop column n for the kernel.
    let red_a = Rref {
        matrix: red.matrix.submatrix(&(0..rows).collect::<Vec<_>>(), &(0..n).collect::<Vec<_>>())?,
        pivots: red.pivots,
    };
    let kernel = kernel_of_rref(field, &red_a, n);
    Ok(Solution::Underdetermined { rank, particular: x, kernel })
}

/// The rank of `m` over the fraction field of an integral domain, by
/// fraction-free (Bareiss) elimination: no inverses are needed, so this
/// works for matrices of polynomials, where the rank is the generic rank.
///
/// With pivot `a_rc` and previous pivot `p`, each entry below and right
/// becomes `(a_rc a_ij − a_ic a_rj) / p`, an exact division (the entries are
/// minors of the input); columns without a pivot are skipped.
/// [`Error::NotDivisible`] if a division fails, which happens only when the
/// ring is not an integral domain.
pub fn rank_domain<R: Ring>(ring: &R, m: &Matrix<R::Elem>) -> Result<usize> {
    let mut a = m.clone();
    let (rows, cols) = (a.nrows(), a.ncols());
    let mut prev = ring.one();
    let mut r = 0;
    for c in 0..cols {
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).find(|&i| !ring.is_zero(&a[(i, c)])) else {
            continue;
        };
        a.swap_rows(p, r);
        for i in r + 1..rows {
            for j in c + 1..cols {
                let t = ring.sub(&ring.mul(&a[(r, c)], &a[(i, j)]), &ring.mul(&a[(i, c)], &a[(r, j)]));
                a[(i, j)] =
                    if ring.is_one(&prev) { t } else { ring.exact_div(&t, &prev).ok_or(Error::NotDivisible)? };
            }
            a[(i, c)] = ring.zero();
        }
        prev = a[(r, c)].clone();
        r += 1;
    }
    Ok(r)
}
