//! Exact rotations: the unnormalised Euler–Rodrigues quaternion (w, x, y, z)
//! gives R = M(w, x, y, z)/n2 with n2 = w² + x² + y² + z², the right-handed
//! rotation by θ about (x, y, z)/|(x, y, z)| where w = cos(θ/2) and
//! (x, y, z) = sin(θ/2)·axis up to a common factor. So
//! cos θ = (w² − |v|²)/n2, sin θ·axis = 2wv/n2, (1 − cos θ)·axis axisᵀ = 2vvᵀ/n2
//! and tan(θ/2) = |v|/w.
//!
//! Canonical form: a [`Rotation`] is the pair (M, n2) with polynomial
//! entries; nothing is divided. The printed matrices of the paper,
//! Eq. (10) (type I) and Eq. (17) (type 3), are written here as functions
//! of (cos θ, sin θ, axis) in [`QuadExt`] and compared entry by entry.

use super::quadext::{QuadExt, QuadWitness};
use super::{det3, identity, mat_mul, transpose, Identity, Mat3};
use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::poly::{Frac, Order, Poly, PolyRing};

/// R = m / n2: the matrix numerator and the common denominator.
#[derive(Clone, Debug, PartialEq)]
pub struct Rotation<E> {
    /// The numerator matrix M.
    pub m: Mat3<E>,
    /// The denominator n2 (nonzero polynomial).
    pub n2: Poly<E>,
}

/// The formula that turns a quaternion into a rotation matrix: the
/// Euler–Rodrigues matrix (what every command uses), or the same matrix with
/// the sign of the `w` term of one off-diagonal entry flipped — a faulty
/// model, which the mutation tests run the proof families on to see that a
/// wrong model fails obligations (and changes verdicts) without a panic
/// (issue #24 section 1). A [`Mechanism`](super::linkage::Mechanism)
/// carries its model.
///
/// **Invariant:** a flipped entry is off the diagonal (row ≠ column, both
/// below 3); [`RotationModel::flipped`] checks it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RotationModel {
    /// The off-diagonal entry (row, column) whose `w` term has its sign
    /// flipped, if any.
    flip: Option<(usize, usize)>,
}

impl RotationModel {
    /// The Euler–Rodrigues matrix M(w, x, y, z).
    pub const EULER_RODRIGUES: RotationModel = RotationModel { flip: None };

    /// The Euler–Rodrigues matrix with the sign of the `w` term of the
    /// entry (`row`, `col`) (0-based) flipped; `None` unless the entry is
    /// off the diagonal of a 3 × 3 matrix.
    pub fn flipped(row: usize, col: usize) -> Option<RotationModel> {
        (row < 3 && col < 3 && row != col).then_some(RotationModel { flip: Some((row, col)) })
    }

    /// Whether this is the Euler–Rodrigues matrix (no entry flipped).
    pub fn is_euler_rodrigues(&self) -> bool {
        self.flip.is_none()
    }

    /// The flipped entry (row, column), if any.
    pub fn flipped_entry(&self) -> Option<(usize, usize)> {
        self.flip
    }

    /// The matrix M(w, x, y, z) of this model and n2 = w² + x² + y² + z²
    /// of a quaternion whose components are elements of `ring`.
    pub fn matrix<R: Ring>(&self, ring: &R, q: &[R::Elem; 4]) -> ([[R::Elem; 3]; 3], R::Elem) {
        let [w, x, y, z] = q;
        let sq = |a: &R::Elem| ring.mul(a, a);
        let (ww, xx, yy, zz) = (sq(w), sq(x), sq(y), sq(z));
        let two = ring.from_i64(2);
        let sign = |i: usize, j: usize, plus: bool| plus != (self.flip == Some((i, j)));
        let tw = |a: &R::Elem, b: &R::Elem, c: &R::Elem, d: &R::Elem, plus: bool| {
            let p = ring.mul(a, b);
            let q = ring.mul(c, d);
            ring.mul(&two, &if plus { ring.add(&p, &q) } else { ring.sub(&p, &q) })
        };
        let m = [
            [
                ring.sub(&ring.add(&ww, &xx), &ring.add(&yy, &zz)),
                tw(x, y, w, z, sign(0, 1, false)),
                tw(x, z, w, y, sign(0, 2, true)),
            ],
            [
                tw(x, y, w, z, sign(1, 0, true)),
                ring.sub(&ring.add(&ww, &yy), &ring.add(&xx, &zz)),
                tw(y, z, w, x, sign(1, 2, false)),
            ],
            [
                tw(x, z, w, y, sign(2, 0, false)),
                tw(y, z, w, x, sign(2, 1, true)),
                ring.sub(&ring.add(&ww, &zz), &ring.add(&xx, &yy)),
            ],
        ];
        let n2 = ring.add(&ring.add(&ww, &xx), &ring.add(&yy, &zz));
        (m, n2)
    }

    /// The rotation of this model of a quaternion given by polynomials of
    /// `ring`.
    pub fn rotation<Q: RationalField>(&self, ring: &PolyRing<Q>, q: &[Poly<Q::Elem>; 4]) -> Rotation<Q::Elem> {
        let (m, n2) = self.matrix(ring, q);
        Rotation { m, n2 }
    }
}

/// The Euler–Rodrigues matrix M(w, x, y, z) and n2 of a quaternion whose
/// components are polynomials of `ring` ([`RotationModel::EULER_RODRIGUES`]).
pub fn quaternion_matrix<R: Ring>(ring: &R, q: &[R::Elem; 4]) -> ([[R::Elem; 3]; 3], R::Elem) {
    RotationModel::EULER_RODRIGUES.matrix(ring, q)
}

/// The rotation of a quaternion given by polynomials of `ring`.
pub fn rotation<Q: RationalField>(ring: &PolyRing<Q>, q: &[Poly<Q::Elem>; 4]) -> Rotation<Q::Elem> {
    RotationModel::EULER_RODRIGUES.rotation(ring, q)
}

/// The first nonzero entry of a list (or zero): one residual for a
/// componentwise identity.
pub(crate) fn first_nonzero<E: Clone>(items: impl IntoIterator<Item = Poly<E>>) -> Poly<E> {
    items.into_iter().find(|p| !p.is_zero()).unwrap_or_else(Poly::zero)
}

/// The identities MᵀM = n2²·I and det M = n2³ of a rotation (proved for
/// the general quaternion by [`quaternion_identities`]).
pub fn orthogonality<Q: RationalField>(ring: &PolyRing<Q>, rot: &Rotation<Q::Elem>) -> Vec<Identity<Q::Elem>> {
    let mtm = mat_mul(ring, &transpose(&rot.m), &rot.m);
    let n4 = ring.mul(&rot.n2, &rot.n2);
    let entries = (0..3).flat_map(|i| {
        let mtm = &mtm;
        let n4 = &n4;
        (0..3).map(move |j| if i == j { ring.sub(&mtm[i][j], n4) } else { mtm[i][j].clone() })
    });
    let r1 = first_nonzero(entries.collect::<Vec<_>>());
    let r2 = ring.sub(&det3(ring, &rot.m), &ring.mul(&n4, &rot.n2));
    vec![identity(ring, "M^T M = n2^2 I", r1, &ring.one()), identity(ring, "det M = n2^3", r2, &ring.one())]
}

/// A parameter ring, a quaternion in it and its rotation.
pub type General<Q> = (PolyRing<Q>, [Poly<<Q as Ring>::Elem>; 4], Rotation<<Q as Ring>::Elem>);

/// A quadratic extension, the trigonometric atoms in it and the rotation.
pub type TrigSetting<Q> = (QuadExt<Q>, Trig<<Q as Ring>::Elem>, Rotation<<Q as Ring>::Elem>);

/// The ring Q[w, x, y, z] of a general quaternion and its rotation.
pub fn general<Q: RationalField>(coeff: Q) -> Result<General<Q>> {
    general_in(coeff, RotationModel::EULER_RODRIGUES)
}

/// The ring Q[w, x, y, z] of a general quaternion and its rotation under
/// `model`.
pub fn general_in<Q: RationalField>(coeff: Q, model: RotationModel) -> Result<General<Q>> {
    let ring = PolyRing::new(coeff, &["w", "x", "y", "z"], Order::Grevlex)?;
    let q: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| ring.gen(i));
    let rot = model.rotation(&ring, &q);
    Ok((ring, q, rot))
}

/// For the general quaternion: MᵀM = n2² I, det M = n2³, and the
/// Rodrigues form M = (w² − |v|²) I + 2w [v]ₓ + 2 v vᵀ (so R is the
/// right-handed rotation with cos θ = (w² − |v|²)/n2, sin θ = 2w|v|/n2).
pub fn quaternion_identities<Q: RationalField>(coeff: Q) -> Result<Vec<Identity<Q::Elem>>> {
    quaternion_identities_in(coeff, RotationModel::EULER_RODRIGUES)
}

/// [`quaternion_identities`] for the rotation of `model` (they fail for a
/// flipped entry).
pub fn quaternion_identities_in<Q: RationalField>(coeff: Q, model: RotationModel) -> Result<Vec<Identity<Q::Elem>>> {
    let (ring, q, rot) = general_in(coeff, model)?;
    let mut out = orthogonality(&ring, &rot);
    let [w, x, y, z] = &q;
    let v = [x.clone(), y.clone(), z.clone()];
    let vv = ring.add(&ring.add(&ring.mul(x, x), &ring.mul(y, y)), &ring.mul(z, z));
    let c = ring.sub(&ring.mul(w, w), &vv);
    let two_w = ring.mul(&ring.int(2), w);
    let cross = [
        [ring.zero(), ring.neg(z), y.clone()],
        [z.clone(), ring.zero(), ring.neg(x)],
        [ring.neg(y), x.clone(), ring.zero()],
    ];
    let mut diffs = Vec::new();
    for i in 0..3 {
        for j in 0..3 {
            let mut e = ring.mul(&ring.mul(&ring.int(2), &v[i]), &v[j]);
            e = ring.add(&e, &ring.mul(&two_w, &cross[i][j]));
            if i == j {
                e = ring.add(&e, &c);
            }
            diffs.push(ring.sub(&rot.m[i][j], &e));
        }
    }
    out.push(identity(&ring, "M = (w^2 - |v|^2) I + 2w[v]x + 2 v v^T", first_nonzero(diffs), &ring.one()));
    Ok(out)
}

/// The trigonometric atoms of a rotation, as elements of a [`QuadExt`].
#[derive(Clone, Debug)]
pub struct Trig<E> {
    /// cos θ.
    pub cos: Frac<E>,
    /// sin θ.
    pub sin: Frac<E>,
    /// The unit axis θ/θ.
    pub axis: [Frac<E>; 3],
}

/// The printed Eq. (10) with (11), L = 1 − cos θ, as a function of
/// cos θ, sin θ and the axis components ai = θi/θ, aj = θj/θ.
pub fn eq10<Q: RationalField>(k: &QuadExt<Q>, t: &Trig<Q::Elem>) -> [[Frac<Q::Elem>; 3]; 3] {
    let (c, s, ai, aj) = (&t.cos, &t.sin, &t.axis[0], &t.axis[1]);
    let l = k.sub(&k.int(1), c);
    let lij = k.mul(&l, &k.mul(ai, aj));
    [
        [k.add(&k.mul(&l, &k.mul(ai, ai)), c), lij.clone(), k.mul(aj, s)],
        [lij, k.add(&k.mul(&l, &k.mul(aj, aj)), c), k.neg(&k.mul(ai, s))],
        [k.neg(&k.mul(aj, s)), k.mul(ai, s), c.clone()],
    ]
}

/// A deliberately wrong Eq. (10): the transpose (sin θ terms with flipped
/// signs), which must be refuted.
pub fn eq10_transposed<Q: RationalField>(k: &QuadExt<Q>, t: &Trig<Q::Elem>) -> [[Frac<Q::Elem>; 3]; 3] {
    transpose(&eq10(k, t))
}

/// The printed Eq. (17) (as read): L f fᵀ + cos θ I + sin θ [f]ₓ.
pub fn eq17<Q: RationalField>(k: &QuadExt<Q>, t: &Trig<Q::Elem>) -> [[Frac<Q::Elem>; 3]; 3] {
    let (c, s, f) = (&t.cos, &t.sin, &t.axis);
    let l = k.sub(&k.int(1), c);
    let fs: [Frac<Q::Elem>; 3] = std::array::from_fn(|i| k.mul(&f[i], s));
    let cross = [
        [None, Some((2, false)), Some((1, true))],
        [Some((2, true)), None, Some((0, false))],
        [Some((1, false)), Some((0, true)), None],
    ];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut e = k.mul(&l, &k.mul(&f[i], &f[j]));
            if i == j {
                e = k.add(&e, c);
            }
            match cross[i][j] {
                Some((a, true)) => k.add(&e, &fs[a]),
                Some((a, false)) => k.sub(&e, &fs[a]),
                None => e,
            }
        })
    })
}

/// One identity in a quadratic extension: residual and, when nonzero, a
/// witness.
#[derive(Clone, Debug, PartialEq)]
pub struct QuadIdentity<E> {
    /// What the identity says.
    pub name: String,
    /// The residual (zero when the identity holds).
    pub residual: Frac<E>,
    /// A point where the residual is nonzero.
    pub witness: Option<QuadWitness>,
}

impl<E> QuadIdentity<E> {
    /// Whether the identity holds.
    pub fn holds(&self) -> bool {
        self.residual.num.is_zero()
    }
}

/// Compare a printed matrix with M/n2 entry by entry.
pub fn compare_matrix<Q: RationalField>(
    k: &QuadExt<Q>,
    name: &str,
    printed: &[[Frac<Q::Elem>; 3]; 3],
    rot: &Rotation<Q::Elem>,
) -> Result<Vec<QuadIdentity<Q::Elem>>> {
    let mut out = Vec::new();
    for (i, (prow, mrow)) in printed.iter().zip(&rot.m).enumerate() {
        for (j, (pe, me)) in prow.iter().zip(mrow).enumerate() {
            let exact = k.frac(me.clone(), rot.n2.clone())?;
            let residual = k.sub(pe, &exact);
            let witness = k.witness(&residual);
            out.push(QuadIdentity {
                name: format!("{name}[{}][{}] = M[{}][{}]/n2", i + 1, j + 1, i + 1, j + 1),
                residual,
                witness,
            });
        }
    }
    Ok(out)
}

/// The setting of claim C08: the ring Q[r, w, x, y] with r² = x² + y², the
/// quaternion (w, x, y, 0), and cos θ = (w² − r²)/n2, sin θ = 2wr/n2,
/// axis (x/r, y/r, 0).
pub fn xy_trig<Q: RationalField>(coeff: Q) -> Result<TrigSetting<Q>> {
    xy_trig_in(coeff, RotationModel::EULER_RODRIGUES)
}

/// [`xy_trig`] with the rotation of `model`.
pub fn xy_trig_in<Q: RationalField>(coeff: Q, model: RotationModel) -> Result<TrigSetting<Q>> {
    let ring = PolyRing::new(coeff, &["r", "w", "x", "y"], Order::Lex)?;
    let (r, w, x, y) = (ring.gen(0), ring.gen(1), ring.gen(2), ring.gen(3));
    let d = ring.add(&ring.mul(&x, &x), &ring.mul(&y, &y));
    let rot = model.rotation(&ring, &[w.clone(), x.clone(), y.clone(), ring.zero()]);
    let candidates = vec![d.clone(), rot.n2.clone(), w.clone(), x.clone(), y.clone(), ring.int(2)];
    let k = QuadExt { ring: ring.clone(), d: d.clone(), candidates };
    let ww = ring.mul(&w, &w);
    let rr = ring.mul(&r, &r);
    let cos = k.frac(ring.sub(&ww, &rr), rot.n2.clone())?;
    let sin = k.frac(ring.mul(&ring.int(2), &ring.mul(&w, &r)), rot.n2.clone())?;
    // x/r = x·r/D.
    let ai = k.frac(ring.mul(&x, &r), d.clone())?;
    let aj = k.frac(ring.mul(&y, &r), d.clone())?;
    let zero = k.int(0);
    Ok((k, Trig { cos, sin, axis: [ai, aj, zero] }, rot))
}

/// The setting of type 3 (Eqs. (16)–(19)) for a body diagonal e ∈ {±1}³:
/// the ring Q[r, s] with r² = 3, the quaternion (1, s·e), f = e/√3 = e·r/3,
/// cos θ = (1 − 3s²)/(1 + 3s²), sin θ = 2√3 s/(1 + 3s²) (tan(θ/2) = √3·s).
pub fn type3_trig<Q: RationalField>(coeff: Q, e: [i64; 3]) -> Result<TrigSetting<Q>> {
    type3_trig_in(coeff, e, RotationModel::EULER_RODRIGUES)
}

/// [`type3_trig`] with the rotation of `model`.
pub fn type3_trig_in<Q: RationalField>(coeff: Q, e: [i64; 3], model: RotationModel) -> Result<TrigSetting<Q>> {
    let ring = PolyRing::new(coeff, &["r", "s"], Order::Lex)?;
    let (r, s) = (ring.gen(0), ring.gen(1));
    let q = [
        ring.one(),
        ring.scale(&s, &ring.coeff().from_i64(e[0])),
        ring.scale(&s, &ring.coeff().from_i64(e[1])),
        ring.scale(&s, &ring.coeff().from_i64(e[2])),
    ];
    let rot = model.rotation(&ring, &q);
    let three_ss = ring.mul(&ring.int(3), &ring.mul(&s, &s));
    let candidates = vec![rot.n2.clone(), s.clone(), ring.sub(&ring.int(1), &three_ss)];
    let k = QuadExt { ring: ring.clone(), d: ring.int(3), candidates };
    let cos = k.frac(ring.sub(&ring.int(1), &three_ss), rot.n2.clone())?;
    let sin = k.frac(ring.mul(&ring.int(2), &ring.mul(&r, &s)), rot.n2.clone())?;
    let axis = std::array::from_fn(|i| {
        k.frac(ring.scale(&r, &ring.coeff().from_i64(e[i])), ring.int(3)).expect("3 is nonzero")
    });
    Ok((k, Trig { cos, sin, axis }, rot))
}

/// The permutation matrices of Eq. (12): T = [[0,0,1],[1,0,0],[0,1,0]],
/// T1 = T, T2 = Tᵀ, T3 = I (so T³ = I). Panics if `k` is not 1, 2 or 3.
pub fn t_matrix(k: usize) -> [[i64; 3]; 3] {
    let t = [[0, 0, 1], [1, 0, 0], [0, 1, 0]];
    match k {
        1 => t,
        2 => transpose(&t),
        3 => [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
        _ => panic!("T_k is defined for k = 1, 2, 3, not {k}"),
    }
}

/// An integer matrix as a matrix of constant polynomials.
pub fn int_matrix<Q: RationalField>(ring: &PolyRing<Q>, t: &[[i64; 3]; 3]) -> Mat3<Q::Elem> {
    std::array::from_fn(|i| std::array::from_fn(|j| ring.int(t[i][j])))
}
