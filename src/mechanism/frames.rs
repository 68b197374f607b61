//! The two frames in the basic position BP (EQUATIONS.md, "Frames"): the
//! conceptual cube CC of edge p = 2 centred at the origin, the fixed frame P
//! and the movable frame Q on alternate corners (a stella octangula), and
//! the six paired edges.
//!
//! Canonical form: vertices indexed 1..=4, coordinates small integers;
//! edge pairs listed in lexicographic order of (r, s), each named
//! `PrPs|QtQu` with r < s, t < u, {r, s, t, u} = {1, 2, 3, 4}.

/// The edge length p of the conceptual cube (normalised, Section 4.1).
pub const CUBE_EDGE: i64 = 2;

/// The squared tetrahedral edge length in BP: a face diagonal, (2√2)² = 8.
pub const EDGE_LENGTH_SQUARED: i64 = 8;

/// The fixed frame P in BP: P1 = (1,−1,−1), P2 = (−1,1,−1), P3 = (−1,−1,1),
/// P4 = (1,1,1) (the labelling for which Eqs. (1a)–(1f) come out as printed).
pub const P: [[i64; 3]; 4] = [[1, -1, -1], [-1, 1, -1], [-1, -1, 1], [1, 1, 1]];

/// One of the two frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Frame {
    /// The fixed frame.
    P,
    /// The movable frame.
    Q,
}

/// The vertex `index` (1..=4) of `frame` in BP, exact integer coordinates;
/// Qi = −Pi. Panics if `index` is not in 1..=4 (a caller bug).
pub fn vertex(frame: Frame, index: usize) -> [i64; 3] {
    assert!((1..=4).contains(&index), "vertex index {index} not in 1..=4");
    let p = P[index - 1];
    match frame {
        Frame::P => p,
        Frame::Q => [-p[0], -p[1], -p[2]],
    }
}

/// A paired edge PrPs|QtQu: r < s, t < u, r + s + t + u = 10 (so that
/// {r, s, t, u} = {1, 2, 3, 4}, Section 4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct EdgePair {
    /// First P vertex.
    pub r: usize,
    /// Second P vertex.
    pub s: usize,
    /// First Q vertex.
    pub t: usize,
    /// Second Q vertex.
    pub u: usize,
}

impl EdgePair {
    /// The name `PrPs|QtQu`.
    pub fn name(&self) -> String {
        format!("P{}P{}|Q{}Q{}", self.r, self.s, self.t, self.u)
    }
}

/// The six edge pairs, enumerated from the pairing rule (not typed in):
/// every r < s, t < u in 1..=4 with r + s + t + u = 10 and all four distinct.
pub fn edge_pairs() -> Vec<EdgePair> {
    let mut out = Vec::new();
    for r in 1..=4 {
        for s in r + 1..=4 {
            for t in 1..=4 {
                for u in t + 1..=4 {
                    let distinct = [r, s, t, u].iter().collect::<std::collections::BTreeSet<_>>().len() == 4;
                    if r + s + t + u == 10 && distinct {
                        out.push(EdgePair { r, s, t, u });
                    }
                }
            }
        }
    }
    out
}

/// The six edges QtQu (t < u) of one frame, for the edge-length conditions
/// (1g)–(1l).
pub fn edges() -> Vec<(usize, usize)> {
    (1..=4).flat_map(|t| (t + 1..=4).map(move |u| (t, u))).collect()
}
