//! The singular poses of Section 3 and Section 4.4, exactly: a pose is a
//! rigid motion (R, b) of the frame Q, R = M(q)/|q|² for an unnormalised
//! quaternion q with entries in K = Q(√m, √n) ([`Biquad`]), and b the
//! translation (from the derived closed forms of
//! [`crate::mechanism::motions`], or solved from the six coplanarity
//! conditions, which are linear in b).
//!
//! Canonical form of a [`Pose`]: the quaternion as built (never
//! normalised), b and the moved vertices Q'ᵢ = R·Qᵢ + b as canonical field
//! elements; two poses are the same pose when their labelled vertex tuples
//! (Q'1, …, Q'4) are equal exactly. The catalog ([`catalog`]) lists BP,
//! CBP, CP, TV, TF and RBP by the paper's definitions; [`geometry`] decides
//! constraints, coincidences and edge contacts for each.

pub mod axis;
pub mod catalog;
pub mod geometry;

use crate::error::Result;
use crate::field::biquad::{Biquad, Elem};
use crate::field::{RationalField, Ring};
use crate::mechanism::constraints::ConstraintSystem;
use crate::mechanism::labels::{Origin, PoseId};
use crate::mechanism::rotation::RotationModel;
use geometry::{analyse, moved, rotation_matrix_in, Analysis, Point};
use serde::{Serialize, Serializer};

/// The paper's names of singular poses (Section 3). Serialized as its
/// abbreviation ([`PoseClass::name`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PoseClass {
    /// The basic position: a stella octangula, every edge bisected.
    Bp,
    /// A counter-basic position: type 1 by 180° from BP (claim C14).
    Cbp,
    /// A coincident position: type 1 by ±90° from BP or a CBP (claim C13).
    Cp,
    /// A terminal vertex singularity: type 2 to tan θ = √2 (claim C15).
    Tv,
    /// A terminal face singularity: type 3 to ±60° (claim C16).
    Tf,
    /// A rotated basic position: type 3 continued to 2π/3 (claim C19).
    Rbp,
    /// Any other pose (from `tetrapair pose`).
    General,
}

impl PoseClass {
    /// The paper's abbreviation (`BP`, `CBP`, …; `pose` for [`PoseClass::General`]).
    pub fn name(&self) -> &'static str {
        match self {
            PoseClass::Bp => "BP",
            PoseClass::Cbp => "CBP",
            PoseClass::Cp => "CP",
            PoseClass::Tv => "TV",
            PoseClass::Tf => "TF",
            PoseClass::Rbp => "RBP",
            PoseClass::General => "pose",
        }
    }
}

impl std::fmt::Display for PoseClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for PoseClass {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// Where the translation of a pose comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum BSource {
    /// A derived closed form (type 1: b = 0; type I/2: the xy form and its
    /// cyclic images; type 3: 4s²/(3s² − 1)·(ey ez, ez ex, ex ey)).
    ClosedForm,
    /// Solved from the six coplanarity conditions (linear in b).
    Solved,
}

/// One exact pose of the frame Q.
#[derive(Clone, Debug)]
pub struct Pose<Q: RationalField> {
    /// Its identity; its text is a stable name such as `CP x+90` or
    /// `TF (1,1,1) @CBP x`.
    pub name: PoseId,
    /// The paper's class.
    pub class: PoseClass,
    /// BP or the CBP the rotation starts from.
    pub origin: Origin,
    /// The unnormalised quaternion (w, x, y, z) of the total rotation.
    pub quaternion: [Elem<Q>; 4],
    /// The rotation matrix R = M(q)/|q|².
    pub rotation: [Point<Q>; 3],
    /// The translation b.
    pub b: Point<Q>,
    /// Where b comes from.
    pub b_source: BSource,
    /// The moved vertices Q'1..Q'4.
    pub vertices: [Point<Q>; 4],
}

impl<Q: RationalField> Pose<Q> {
    /// The pose (q, b): R = M(q)/|q|², Q'ᵢ = R·Qᵢ + b. Errors on q = 0.
    pub fn new(
        f: &Biquad<Q>,
        name: PoseId,
        class: PoseClass,
        origin: Origin,
        quaternion: [Elem<Q>; 4],
        b: Point<Q>,
        b_source: BSource,
    ) -> Result<Self> {
        Self::new_in(RotationModel::EULER_RODRIGUES, f, name, class, origin, quaternion, b, b_source)
    }
    /// [`Pose::new`] with R = M(q)/|q|² of the rotation model `model`.
    #[allow(clippy::too_many_arguments)]
    pub fn new_in(
        model: RotationModel,
        f: &Biquad<Q>,
        name: PoseId,
        class: PoseClass,
        origin: Origin,
        quaternion: [Elem<Q>; 4],
        b: Point<Q>,
        b_source: BSource,
    ) -> Result<Self> {
        let rotation = rotation_matrix_in(model, f, &quaternion)?;
        let vertices = moved(f, &rotation, &b);
        Ok(Pose { name, class, origin, quaternion, rotation, b, b_source, vertices })
    }
    /// The exact analysis: constraints, coincidences, edge contacts.
    pub fn analyse(&self, f: &Biquad<Q>, sys: &ConstraintSystem<Q>) -> Analysis<Elem<Q>> {
        analyse(f, sys, &self.vertices)
    }
    /// Whether all twelve derived constraints vanish exactly here.
    pub fn satisfies(&self, f: &Biquad<Q>, sys: &ConstraintSystem<Q>) -> bool {
        geometry::constraint_values(f, sys, &self.vertices).iter().all(|(_, v)| f.is_zero(v))
    }
    /// |b|², the squared distance between the frame centroids (both
    /// centroids are the origin in BP, and R fixes the origin).
    pub fn centroid_distance_squared(&self, f: &Biquad<Q>) -> Elem<Q> {
        crate::mechanism::dot3(f, &self.b, &self.b)
    }
}
