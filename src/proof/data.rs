//! Structured results of the proof families other than verdicts, as typed
//! values: the components of C03's admissible set, the numeric sampling
//! cross-check, the topology graph. `verify --format json` writes each
//! present field as a top-level key; the report writers read the fields.
//!
//! Canonical form: each field is serialized with its object keys sorted
//! (through [`serde_json::Value`], whose maps are ordered), so the JSON is
//! deterministic and independent of the order in which struct fields are
//! declared.
//!
//! **Invariant:** a key is produced by one family only: setting a field
//! twice, or merging two outcomes that both carry it, is
//! [`Error::DuplicateData`], never an overwrite.

use crate::error::{Error, Result};
use crate::field::RationalField;
use crate::mechanism::manifold::components::Component;
use crate::mechanism::manifold::sampling::SamplingReport;
use crate::mechanism::topology::{full, Graph};
use serde::{Serialize, Serializer};

/// Serialize `v` with its object keys sorted (see the module doc).
fn sorted<T: Serialize, S: Serializer>(v: &T, s: S) -> std::result::Result<S::Ok, S::Error> {
    use serde::ser::Error as _;
    serde_json::to_value(v).map_err(S::Error::custom)?.serialize(s)
}

/// The structured results of one family (or, merged, of a whole run).
#[derive(Clone, Debug, Default, Serialize)]
pub struct FamilyData {
    /// The components of {(R, b)} found for C03 (family
    /// `rotational-manifold`), key `components`.
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sorted")]
    components: Option<Vec<Component>>,
    /// The numeric sampling cross-check of C03, key `sampling`.
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sorted")]
    sampling: Option<SamplingReport>,
    /// The topology graph with its complete motions (family `topology`),
    /// key `topology`.
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sorted")]
    topology: Option<TopologyData>,
    /// The exact hull of the TF configuration (family `convexity`, C22),
    /// key `convexity`.
    #[serde(skip_serializing_if = "Option::is_none", serialize_with = "sorted")]
    convexity: Option<crate::proof::families::convexity::ConvexityData>,
}

/// Set `slot` to `v`, or fail if it is already set.
fn set<T>(slot: &mut Option<T>, key: &'static str, v: T) -> Result<()> {
    if slot.is_some() {
        return Err(Error::DuplicateData { key });
    }
    *slot = Some(v);
    Ok(())
}

impl FamilyData {
    /// The components of C03's admissible set.
    pub fn components(&self) -> Option<&[Component]> {
        self.components.as_deref()
    }
    /// The sampling cross-check of C03.
    pub fn sampling(&self) -> Option<&SamplingReport> {
        self.sampling.as_ref()
    }
    /// The topology graph.
    pub fn topology(&self) -> Option<&TopologyData> {
        self.topology.as_ref()
    }
    /// Set the components ([`Error::DuplicateData`] if already set).
    pub fn set_components(&mut self, v: Vec<Component>) -> Result<()> {
        set(&mut self.components, "components", v)
    }
    /// Set the sampling report ([`Error::DuplicateData`] if already set).
    pub fn set_sampling(&mut self, v: SamplingReport) -> Result<()> {
        set(&mut self.sampling, "sampling", v)
    }
    /// Set the topology ([`Error::DuplicateData`] if already set).
    pub fn set_topology(&mut self, v: TopologyData) -> Result<()> {
        set(&mut self.topology, "topology", v)
    }
    /// The hull of the TF configuration (C22), if the family ran.
    pub fn convexity(&self) -> Option<&crate::proof::families::convexity::ConvexityData> {
        self.convexity.as_ref()
    }
    /// Set the C22 hull data ([`Error::DuplicateData`] if already set).
    pub fn set_convexity(&mut self, v: crate::proof::families::convexity::ConvexityData) -> Result<()> {
        set(&mut self.convexity, "convexity", v)
    }
    /// Whether no field is set.
    pub fn is_empty(&self) -> bool {
        self.components.is_none() && self.sampling.is_none() && self.topology.is_none() && self.convexity.is_none()
    }
    /// Move every field of `other` into `self`; a field set in both is
    /// [`Error::DuplicateData`] (keys are unique across families).
    pub fn merge(&mut self, other: FamilyData) -> Result<()> {
        let FamilyData { components, sampling, topology, convexity } = other;
        if let Some(v) = convexity {
            self.set_convexity(v)?;
        }
        if let Some(v) = components {
            self.set_components(v)?;
        }
        if let Some(v) = sampling {
            self.set_sampling(v)?;
        }
        if let Some(v) = topology {
            self.set_topology(v)?;
        }
        Ok(())
    }
}

/// One node of the topology graph: a pose of the catalog or a translated
/// CBP.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TopologyNode {
    /// Its class (`BP`, `CBP`, `CP`, `TV`, `TF`, `RBP`, `pose`).
    pub class: String,
    /// The pose's name.
    pub name: String,
}

/// One checked edge of the topology graph (see
/// [`crate::mechanism::topology::Edge`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TopologyEdge {
    /// The target's angle along the motion, degrees (display, rounded).
    pub angle_deg: f64,
    /// The axis (or translation) direction.
    pub axis: [i64; 3],
    /// Whether the edge checked exactly.
    pub checked: bool,
    /// Whether the translation stays finite from source to target.
    pub continuous: bool,
    /// The source pose.
    pub from: String,
    /// The source's angle along the motion, degrees (display, rounded to
    /// 1e-6).
    pub from_angle_deg: f64,
    /// `type1`, `type2`, `type3` or `translation`.
    pub motion: String,
    /// The motion family's origin (BP or a CBP).
    pub origin: String,
    /// tan(θ/2) of the target, exact text.
    pub tan_half: String,
    /// The target pose.
    pub to: String,
}

/// A candidate motion that does not exist, with the reason.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TopologyAbsent {
    /// The candidate's name.
    pub name: String,
    /// Why it does not exist.
    pub reason: String,
}

/// A pose on a complete real motion.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CirclePose {
    /// Its angle along the motion, degrees (display, rounded to 1e-6).
    pub angle_deg: f64,
    /// The real branch it lies on.
    pub branch: usize,
    /// The pose's name.
    pub name: String,
}

/// One complete real motion (see [`crate::mechanism::topology::full`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TopologyCircle {
    /// The axis direction.
    pub axis: [i64; 3],
    /// The axis as text, `(1,1,1)`.
    pub axis_name: String,
    /// The number of real branches.
    pub branches: usize,
    /// The motion type (`type1`, …).
    pub kind: String,
    /// `type3 about (1,1,1) from BP`.
    pub motion: String,
    /// The origin pose.
    pub origin: String,
    /// Whether θ = 180° is a pole.
    pub pole_at_180: bool,
    /// The angles of the finite poles (display).
    pub poles_deg: Vec<f64>,
    /// The catalog poses on it.
    pub poses: Vec<CirclePose>,
}

/// The topology graph of the singular poses with its complete real
/// motions: the value of key `topology`. The fields of the topology types
/// are declared in alphabetical order, so that serializing them directly
/// (`tetrapair topology --format json`) gives the same sorted keys.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TopologyData {
    /// Candidate motions that do not exist.
    pub absent: Vec<TopologyAbsent>,
    /// The complete real type 1, 2, 3 motions.
    pub circles: Vec<TopologyCircle>,
    /// The connected components of the graph, by node name.
    pub components: Vec<Vec<String>>,
    /// The checked motions between them.
    pub edges: Vec<TopologyEdge>,
    /// The poses.
    pub nodes: Vec<TopologyNode>,
    /// The components of the complete real motions, by node name.
    pub real_components: Vec<Vec<String>>,
}

impl TopologyData {
    /// The data of `graph` and its complete motions `circles`.
    pub fn new<Q: RationalField>(graph: &Graph<Q>, circles: &[full::Circle]) -> Self {
        use crate::mechanism::topology::round;
        let names: Vec<String> = graph.nodes.iter().map(|n| n.name.clone()).collect();
        TopologyData {
            nodes: graph
                .nodes
                .iter()
                .map(|n| TopologyNode { name: n.name.clone(), class: n.class.to_string() })
                .collect(),
            edges: graph
                .edges
                .iter()
                .map(|e| TopologyEdge {
                    from: e.from.clone(),
                    to: e.to.clone(),
                    motion: e.motion.to_string(),
                    axis: e.axis,
                    origin: e.origin.name(),
                    from_angle_deg: round(e.from_angle_deg),
                    angle_deg: round(e.angle_deg),
                    tan_half: e.tan_half.clone(),
                    checked: e.checked,
                    continuous: e.continuous,
                })
                .collect(),
            components: graph.components(),
            absent: graph
                .absent
                .iter()
                .map(|(name, reason)| TopologyAbsent { name: name.clone(), reason: reason.clone() })
                .collect(),
            circles: circles
                .iter()
                .map(|c| TopologyCircle {
                    motion: c.label.clone(),
                    kind: c.kind.name().to_string(),
                    axis: c.axis,
                    axis_name: crate::mechanism::poses::catalog::vec_name(&c.axis),
                    origin: c.origin.to_string(),
                    poles_deg: c.poles_deg.clone(),
                    pole_at_180: c.pole_at_180,
                    branches: c.branches,
                    poses: c
                        .poses
                        .iter()
                        .map(|p| CirclePose { name: p.name.clone(), angle_deg: round(p.angle_deg), branch: p.branch })
                        .collect(),
                })
                .collect(),
            real_components: full::real_components(&names, circles),
        }
    }
}
