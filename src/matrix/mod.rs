//! Exact matrices over any ring of the engine: Q on either backend, number
//! fields, and polynomial rings themselves.
//!
//! A [`Matrix`] is plain data (row-major entries); the ring object passed to
//! each operation carries the arithmetic, as everywhere in tetrapair.
//! Canonical text: one row per line, each row `[a, b, c]` with the entries in
//! the ring's canonical text ([`Ring::fmt_elem`]); rows separated by `\n`, no
//! trailing newline. So equal matrices print to equal bytes.
//!
//! Procedures live one concern per file: [`det`](mod@det) (fraction-free Bareiss,
//! Gauss over a field, cofactor expansion plain and memoised), [`echelon`] (reduced row echelon
//! form, rank, kernel, linear systems, fraction-free rank over a domain) and
//! [`minors`](mod@minors) (all k×k minors with their index sets), and
//! [`resultant`](mod@resultant) (Sylvester matrices and resultants of
//! polynomials).
//!
//! For example (the test `module_example_det_and_rank` of
//! `tests/engine/matrix.rs` runs it):
//!
//! ```text
//! use tetrapair::field::{QMal, Ring};
//! use tetrapair::matrix::{det, rank, Matrix};
//!
//! let q = QMal;
//! let m = Matrix::from_rows(vec![
//!     vec![q.from_i64(1), q.from_i64(2), q.from_i64(3)],
//!     vec![q.from_i64(4), q.from_i64(5), q.from_i64(6)],
//!     vec![q.from_i64(7), q.from_i64(8), q.from_i64(10)],
//! ])
//! .unwrap();
//! assert_eq!(q.fmt_elem(&det(&q, &m).unwrap()), "-3");
//! assert_eq!(rank(&q, &m), 3);
//! ```

pub mod det;
pub mod echelon;
pub mod minors;
pub mod resultant;

pub use det::{det, det3, det_bareiss, det_cofactor, det_expand, det_gauss, EXPAND_LIMIT};
pub use echelon::{kernel, rank, rank_domain, rref, solve, Rref, Solution};
pub use minors::{combinations, minors, Minor};
pub use resultant::{resultant, sylvester};

use crate::error::{Error, Result};
use crate::field::Ring;

/// A dense `rows × cols` matrix with entries of type `E`, stored row-major.
///
/// **Invariant:** `data.len() == rows * cols` (checked by
/// [`Matrix::is_valid`]); every constructor enforces it.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrix<E> {
    rows: usize,
    cols: usize,
    data: Vec<E>,
}

fn dim_err(op: &'static str, expected: String, got: String) -> Error {
    Error::Dimension { op, expected, got }
}

impl<E> Matrix<E> {
    /// The matrix whose rows are `rows`. An empty list gives the 0×0 matrix.
    /// Rows of different lengths give [`Error::Dimension`].
    pub fn from_rows(rows: Vec<Vec<E>>) -> Result<Self> {
        let r = rows.len();
        let c = rows.first().map_or(0, Vec::len);
        if let Some((i, bad)) = rows.iter().enumerate().find(|(_, row)| row.len() != c) {
            return Err(dim_err(
                "from_rows",
                format!("every row of length {c}"),
                format!("row {i} of length {}", bad.len()),
            ));
        }
        let data = rows.into_iter().flatten().collect();
        Ok(Matrix { rows: r, cols: c, data })
    }

    /// The `rows × cols` matrix with the given row-major entries;
    /// [`Error::Dimension`] unless `data.len() == rows * cols`.
    pub fn from_vec(rows: usize, cols: usize, data: Vec<E>) -> Result<Self> {
        if rows.checked_mul(cols) != Some(data.len()) {
            return Err(dim_err("from_vec", format!("{rows}x{cols} entries"), format!("{}", data.len())));
        }
        Ok(Matrix { rows, cols, data })
    }

    /// The `rows × cols` matrix with entry `f(i, j)` at row `i`, column `j`.
    pub fn from_fn(rows: usize, cols: usize, mut f: impl FnMut(usize, usize) -> E) -> Self {
        let mut data = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            for j in 0..cols {
                data.push(f(i, j));
            }
        }
        Matrix { rows, cols, data }
    }

    /// A column vector (an `n × 1` matrix).
    pub fn column(v: Vec<E>) -> Self {
        Matrix { rows: v.len(), cols: 1, data: v }
    }

    /// Whether the invariant `data.len() == rows * cols` holds.
    pub fn is_valid(&self) -> bool {
        self.rows.checked_mul(self.cols) == Some(self.data.len())
    }

    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn ncols(&self) -> usize {
        self.cols
    }

    /// Whether the matrix is square.
    pub fn is_square(&self) -> bool {
        self.rows == self.cols
    }

    /// The entry at row `i`, column `j`, or `None` out of range.
    pub fn get(&self, i: usize, j: usize) -> Option<&E> {
        (i < self.rows && j < self.cols).then(|| &self.data[i * self.cols + j])
    }

    /// Row `i` as a slice, or `None` out of range.
    pub fn row(&self, i: usize) -> Option<&[E]> {
        (i < self.rows).then(|| &self.data[i * self.cols..(i + 1) * self.cols])
    }

    /// Iterate over the rows as slices.
    pub fn rows(&self) -> impl Iterator<Item = &[E]> {
        (0..self.rows).map(move |i| &self.data[i * self.cols..(i + 1) * self.cols])
    }

    /// The entries in row-major order.
    pub fn as_slice(&self) -> &[E] {
        &self.data
    }

    /// The rows as vectors (consumes the matrix).
    pub fn into_rows(self) -> Vec<Vec<E>> {
        let (r, c) = (self.rows, self.cols);
        let mut it = self.data.into_iter();
        (0..r).map(|_| it.by_ref().take(c).collect()).collect()
    }

    /// Column `j` as a vector, or `None` out of range.
    pub fn col(&self, j: usize) -> Option<Vec<E>>
    where
        E: Clone,
    {
        (j < self.cols).then(|| (0..self.rows).map(|i| self[(i, j)].clone()).collect())
    }

    /// The transpose.
    pub fn transpose(&self) -> Self
    where
        E: Clone,
    {
        Matrix::from_fn(self.cols, self.rows, |i, j| self[(j, i)].clone())
    }

    /// The entrywise image under `f` (for example a change of backend or a
    /// substitution into polynomial entries).
    pub fn map<F>(&self, f: impl FnMut(&E) -> F) -> Matrix<F> {
        Matrix { rows: self.rows, cols: self.cols, data: self.data.iter().map(f).collect() }
    }

    /// The submatrix on the given rows and columns (in the order given,
    /// repeats allowed); [`Error::Dimension`] for an index out of range.
    pub fn submatrix(&self, rows: &[usize], cols: &[usize]) -> Result<Self>
    where
        E: Clone,
    {
        if let Some(&i) = rows.iter().find(|&&i| i >= self.rows) {
            return Err(dim_err("submatrix", format!("row indices below {}", self.rows), format!("row {i}")));
        }
        if let Some(&j) = cols.iter().find(|&&j| j >= self.cols) {
            return Err(dim_err("submatrix", format!("column indices below {}", self.cols), format!("column {j}")));
        }
        Ok(Matrix::from_fn(rows.len(), cols.len(), |a, b| self[(rows[a], cols[b])].clone()))
    }

    /// Swap rows `a` and `b` (both in range; a caller bug otherwise).
    pub(crate) fn swap_rows(&mut self, a: usize, b: usize) {
        if a != b {
            for j in 0..self.cols {
                self.data.swap(a * self.cols + j, b * self.cols + j);
            }
        }
    }

    fn shape(&self) -> String {
        format!("{}x{}", self.rows, self.cols)
    }
}

/// `m[(i, j)]`: the entry at row `i`, column `j`. Panics out of range (a
/// caller bug; use [`Matrix::get`] for a checked lookup).
impl<E> std::ops::Index<(usize, usize)> for Matrix<E> {
    type Output = E;
    fn index(&self, (i, j): (usize, usize)) -> &E {
        assert!(i < self.rows && j < self.cols, "index ({i}, {j}) out of range for a {} matrix", self.shape());
        &self.data[i * self.cols + j]
    }
}

/// Mutable entry access; panics out of range (a caller bug).
impl<E> std::ops::IndexMut<(usize, usize)> for Matrix<E> {
    fn index_mut(&mut self, (i, j): (usize, usize)) -> &mut E {
        assert!(i < self.rows && j < self.cols, "index ({i}, {j}) out of range for a {} matrix", self.shape());
        &mut self.data[i * self.cols + j]
    }
}

impl<E: Clone> Matrix<E> {
    /// The `rows × cols` zero matrix of `ring`.
    pub fn zeros<R: Ring<Elem = E>>(ring: &R, rows: usize, cols: usize) -> Self {
        Matrix { rows, cols, data: vec![ring.zero(); rows * cols] }
    }

    /// The `n × n` identity matrix of `ring`.
    pub fn identity<R: Ring<Elem = E>>(ring: &R, n: usize) -> Self {
        Matrix::from_fn(n, n, |i, j| if i == j { ring.one() } else { ring.zero() })
    }

    /// Whether every entry is zero in `ring`.
    pub fn is_zero<R: Ring<Elem = E>>(&self, ring: &R) -> bool {
        self.data.iter().all(|a| ring.is_zero(a))
    }

    fn same_shape(&self, other: &Self, op: &'static str) -> Result<()> {
        if self.rows != other.rows || self.cols != other.cols {
            return Err(dim_err(op, format!("a {} matrix", self.shape()), format!("a {} matrix", other.shape())));
        }
        Ok(())
    }

    /// `self + other`; [`Error::Dimension`] unless the shapes agree.
    pub fn add<R: Ring<Elem = E>>(&self, ring: &R, other: &Self) -> Result<Self> {
        self.same_shape(other, "matrix add")?;
        let data = self.data.iter().zip(&other.data).map(|(a, b)| ring.add(a, b)).collect();
        Ok(Matrix { rows: self.rows, cols: self.cols, data })
    }

    /// `self - other`; [`Error::Dimension`] unless the shapes agree.
    pub fn sub<R: Ring<Elem = E>>(&self, ring: &R, other: &Self) -> Result<Self> {
        self.same_shape(other, "matrix sub")?;
        let data = self.data.iter().zip(&other.data).map(|(a, b)| ring.sub(a, b)).collect();
        Ok(Matrix { rows: self.rows, cols: self.cols, data })
    }

    /// `-self`.
    pub fn neg<R: Ring<Elem = E>>(&self, ring: &R) -> Self {
        self.map(|a| ring.neg(a))
    }

    /// The product `self · other`; [`Error::Dimension`] unless
    /// `self.ncols() == other.nrows()`.
    pub fn mul<R: Ring<Elem = E>>(&self, ring: &R, other: &Self) -> Result<Self> {
        if self.cols != other.rows {
            return Err(dim_err(
                "matrix mul",
                format!("a right factor with {} rows", self.cols),
                format!("a {} matrix", other.shape()),
            ));
        }
        let mut out = Matrix::zeros(ring, self.rows, other.cols);
        for i in 0..self.rows {
            for k in 0..self.cols {
                let a = &self[(i, k)];
                if ring.is_zero(a) {
                    continue;
                }
                for j in 0..other.cols {
                    let b = &other[(k, j)];
                    if !ring.is_zero(b) {
                        ring.mul_add_assign(&mut out[(i, j)], a, b);
                    }
                }
            }
        }
        Ok(out)
    }

    /// `c · self`, every entry multiplied by the scalar `c`.
    pub fn scale<R: Ring<Elem = E>>(&self, ring: &R, c: &E) -> Self {
        self.map(|a| ring.mul(c, a))
    }

    /// The matrix-vector product `self · v`; [`Error::Dimension`] unless
    /// `v.len() == self.ncols()`.
    pub fn mul_vec<R: Ring<Elem = E>>(&self, ring: &R, v: &[E]) -> Result<Vec<E>> {
        if v.len() != self.cols {
            return Err(dim_err("mul_vec", format!("a vector of length {}", self.cols), format!("length {}", v.len())));
        }
        Ok(self
            .rows()
            .map(|row| {
                let mut acc = ring.zero();
                for (a, b) in row.iter().zip(v) {
                    ring.mul_add_assign(&mut acc, a, b);
                }
                acc
            })
            .collect())
    }

    /// The canonical text: one row per line, `[a, b, c]`, entries in the
    /// ring's canonical text (see the module documentation). The 0×0
    /// matrix prints as the empty string; a row of length 0 as `[]`.
    pub fn to_text<R: Ring<Elem = E>>(&self, ring: &R) -> String {
        self.rows().map(|row| vec_text(ring, row)).collect::<Vec<_>>().join("\n")
    }
}

/// The canonical text of a vector, `[a, b, c]`, as one row of a matrix.
pub fn vec_text<R: Ring>(ring: &R, v: &[R::Elem]) -> String {
    let entries: Vec<String> = v.iter().map(|a| ring.fmt_elem(a)).collect();
    format!("[{}]", entries.join(", "))
}
