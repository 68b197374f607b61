//! The equilateral tetrahedral mechanism: frames and labels, the derived
//! constraint system, exact rotations, Chen's closed-form motions, the
//! derived translations and the properties of each motion.
//!
//! Data flows one way: [`frames`] (exact geometry) → [`constraints`]
//! (twelve polynomials derived from the geometry) → [`rotation`] and
//! [`translation`] (the rigid motion q' = R q + b) → [`motions`] (families
//! substituted, residual numerators) → [`properties`] (bisection,
//! orthogonality, centroids along each motion).
//!
//! Canonical form of every result: polynomials of [`crate::poly`] in their
//! canonical form, so that two backends print byte-identical text.

pub mod actuation;
pub mod boxed;
pub mod check;
pub mod constraints;
pub mod field_mechanism;
pub mod file;
pub mod frames;
pub mod labels;
pub mod limit;
pub mod linkage;
pub mod manifold;
pub mod memo;
pub mod mobility;
pub mod motions;
pub mod paper;
pub mod poses;
pub mod properties;
pub mod quadext;
pub mod range;
pub mod rotation;
pub mod topology;
pub mod translation;

pub use linkage::Mechanism;

use crate::field::{RationalField, Ring};
use crate::poly::{Poly, PolyRing};
use malachite_q::Rational;

/// A vector of three polynomials (a point or direction with polynomial
/// coordinates).
pub type Vec3<E> = [Poly<E>; 3];

/// A 3×3 matrix of polynomials, rows first.
pub type Mat3<E> = [[Poly<E>; 3]; 3];

/// An exact point where a polynomial that should vanish does not: the
/// values of the parameters, and the values of the residual's numerator
/// and denominator there (the denominator is nonzero, so the residual
/// itself, `numerator / denominator`, is nonzero).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Witness {
    /// Parameter name and value, in the ring's variable order.
    pub point: Vec<(String, Rational)>,
    /// The value of the residual numerator (nonzero).
    pub numerator: Rational,
    /// The value of the denominator that was cleared (nonzero).
    pub denominator: Rational,
}

impl Witness {
    /// The value of the residual itself, `numerator / denominator`.
    pub fn value(&self) -> Rational {
        &self.numerator / &self.denominator
    }
}

/// The outcome of one polynomial identity: its name, the residual
/// numerator (zero when the identity holds) and, when it fails, an exact
/// witness point.
#[derive(Clone, Debug, PartialEq)]
pub struct Identity<E> {
    /// What the identity says (for example `P1P2|Q3Q4 coplanar`).
    pub name: String,
    /// The residual numerator after clearing denominators.
    pub residual: Poly<E>,
    /// A point where the residual is nonzero, when it is not the zero
    /// polynomial and a point was found among small rationals.
    pub witness: Option<Witness>,
}

impl<E> Identity<E> {
    /// Whether the identity holds (the residual is the zero polynomial).
    pub fn holds(&self) -> bool {
        self.residual.is_zero()
    }
}

/// Build an [`Identity`] from a residual numerator, searching a witness
/// (avoiding zeros of `den`) when it is nonzero.
pub fn identity<Q: RationalField>(
    ring: &PolyRing<Q>,
    name: impl Into<String>,
    residual: Poly<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Identity<Q::Elem> {
    let witness = if residual.is_zero() { None } else { find_witness(ring, &residual, den) };
    Identity { name: name.into(), residual, witness }
}

/// Small rationals tried, in order, for every coordinate of a witness.
const SAMPLE: [(i64, i64); 9] = [(1, 1), (2, 1), (-1, 1), (1, 2), (3, 1), (-2, 1), (1, 3), (5, 1), (-1, 2)];

/// A point of small rationals (each coordinate from a fixed list) where
/// `p` is nonzero and `den` is nonzero; `None` if the grid has none (the
/// grid is searched in a fixed order, so the witness is deterministic).
pub fn find_witness<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, den: &Poly<Q::Elem>) -> Option<Witness> {
    let k = ring.coeff();
    let n = ring.nvars();
    let vals: Vec<Q::Elem> = SAMPLE.iter().map(|&(a, b)| k.from_ratio(a, b).expect("nonzero denominator")).collect();
    let total = (vals.len() as u64).checked_pow(n as u32)?.min(200_000);
    for mut idx in 0..total {
        let mut point = Vec::with_capacity(n);
        for _ in 0..n {
            point.push(vals[(idx % vals.len() as u64) as usize].clone());
            idx /= vals.len() as u64;
        }
        let d = ring.eval(den, &point).ok()?;
        if k.is_zero(&d) {
            continue;
        }
        let v = ring.eval(p, &point).ok()?;
        if !k.is_zero(&v) {
            return Some(Witness {
                point: ring.vars().iter().cloned().zip(point.iter().map(|c| k.to_rational(c))).collect(),
                numerator: k.to_rational(&v),
                denominator: k.to_rational(&d),
            });
        }
    }
    None
}

/// The determinant of a 3×3 array over any ring: [`crate::matrix::det3`]
/// (the explicit formula) on the array as a [`crate::matrix::Matrix`].
pub(crate) fn det3<R: Ring>(k: &R, m: &[[R::Elem; 3]; 3]) -> R::Elem {
    let mat = crate::matrix::Matrix::from_fn(3, 3, |r, c| m[r][c].clone());
    crate::matrix::det3(k, &mat).expect("a 3×3 array is a 3×3 matrix")
}

/// The determinant of the matrix with columns `a`, `b`, `c`.
pub(crate) fn det_cols<R: Ring>(k: &R, a: &[R::Elem; 3], b: &[R::Elem; 3], c: &[R::Elem; 3]) -> R::Elem {
    let m = [
        [a[0].clone(), b[0].clone(), c[0].clone()],
        [a[1].clone(), b[1].clone(), c[1].clone()],
        [a[2].clone(), b[2].clone(), c[2].clone()],
    ];
    det3(k, &m)
}

/// `a - b` componentwise.
pub(crate) fn sub3<R: Ring>(k: &R, a: &[R::Elem; 3], b: &[R::Elem; 3]) -> [R::Elem; 3] {
    [k.sub(&a[0], &b[0]), k.sub(&a[1], &b[1]), k.sub(&a[2], &b[2])]
}

/// `a + b` componentwise.
pub(crate) fn add3<R: Ring>(k: &R, a: &[R::Elem; 3], b: &[R::Elem; 3]) -> [R::Elem; 3] {
    [k.add(&a[0], &b[0]), k.add(&a[1], &b[1]), k.add(&a[2], &b[2])]
}

/// `c * a` componentwise.
pub(crate) fn scale3<R: Ring>(k: &R, c: &R::Elem, a: &[R::Elem; 3]) -> [R::Elem; 3] {
    [k.mul(c, &a[0]), k.mul(c, &a[1]), k.mul(c, &a[2])]
}

/// The dot product.
pub(crate) fn dot3<R: Ring>(k: &R, a: &[R::Elem; 3], b: &[R::Elem; 3]) -> R::Elem {
    let mut acc = k.mul(&a[0], &b[0]);
    k.mul_add_assign(&mut acc, &a[1], &b[1]);
    k.mul_add_assign(&mut acc, &a[2], &b[2]);
    acc
}

/// The cross product.
pub(crate) fn cross3<R: Ring>(k: &R, a: &[R::Elem; 3], b: &[R::Elem; 3]) -> [R::Elem; 3] {
    let c = |i: usize, j: usize| k.sub(&k.mul(&a[i], &b[j]), &k.mul(&a[j], &b[i]));
    [c(1, 2), c(2, 0), c(0, 1)]
}

/// The product of a 3×3 matrix and a vector.
pub(crate) fn mat_vec<R: Ring>(k: &R, m: &[[R::Elem; 3]; 3], v: &[R::Elem; 3]) -> [R::Elem; 3] {
    [dot3(k, &m[0], v), dot3(k, &m[1], v), dot3(k, &m[2], v)]
}

/// The product of two 3×3 matrices.
pub(crate) fn mat_mul<R: Ring>(k: &R, a: &[[R::Elem; 3]; 3], b: &[[R::Elem; 3]; 3]) -> [[R::Elem; 3]; 3] {
    let col = |j: usize| [b[0][j].clone(), b[1][j].clone(), b[2][j].clone()];
    let cols = [col(0), col(1), col(2)];
    std::array::from_fn(|i| std::array::from_fn(|j| dot3(k, &a[i], &cols[j])))
}

/// The transpose of a 3×3 matrix.
pub(crate) fn transpose<E: Clone>(m: &[[E; 3]; 3]) -> [[E; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[j][i].clone()))
}
