//! `tetrapair check`: a researcher's own candidate motion, verified
//! exactly against the twelve derived constraints.
//!
//! The candidate is a rotation (an unnormalised quaternion, or a 3×3
//! matrix whose orthogonality and determinant are checked exactly first)
//! and a translation, each entry an expression in free parameters with
//! `sqrt(n)` allowed. The moved vertices are Q'ᵢ = R·Qᵢ + b; every
//! constraint is cleared of denominators, and its numerator must be the
//! zero polynomial (`proved`); otherwise an exact parameter point where the
//! residual is nonzero is searched (`refuted` with a witness).
//!
//! One square root per check: `sqrt(n)` for one squarefree n > 1 (powers
//! of squares fold, `sqrt(8) = 2*sqrt(2)`); the coefficients then lie in
//! Q(√n), a [`NumberField`] with an exact real embedding.

use super::frames::{edge_pairs, edges, vertex, Frame, EDGE_LENGTH_SQUARED};
use super::poses::field::square_split;
use super::rotation::quaternion_matrix;
use crate::error::{Error, Result};
use crate::field::{Field, NumberField, QMal, QNum, Ring};
use crate::matrix::{det3, Matrix};
use crate::poly::{is_valid_var_name, parse_fraction_with, Order, Poly, PolyRing};
use crate::proof::Verdict;
use serde::Serialize;

/// The rotation of a candidate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RotationInput {
    /// An unnormalised Euler–Rodrigues quaternion (w, x, y, z):
    /// R = M(q)/|q|².
    Quaternion([String; 4]),
    /// A rotation matrix, rows first (R11, R12, …, R33).
    Matrix([String; 9]),
}

/// A candidate motion q' = R q + b (Eq. (2)).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CheckInput {
    /// The rotation.
    pub rotation: RotationInput,
    /// The translation b = (bx, by, bz).
    pub translation: [String; 3],
}

/// Which rational backend carries the coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Backend {
    /// malachite (the default).
    #[default]
    Malachite,
    /// num (the independent second backend).
    Num,
}

/// The outcome of one constraint.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ConstraintOutcome {
    /// `P1P2|Q3Q4` (coplanarity) or `|Q1Q2|` (edge length).
    pub name: String,
    /// Whether its residual vanishes identically.
    pub zero: bool,
}

/// An exact point where a constraint's residual is nonzero.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CheckWitness {
    /// Parameter → exact value, in the order the parameters first appear.
    pub point: Vec<(String, String)>,
    /// The constraint that fails there.
    pub constraint: String,
    /// The residual's exact value there (volume of the tetrahedron, or
    /// squared length minus 8).
    pub value: String,
}

/// The answer of `check`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CheckReport {
    /// `proved` (all twelve residuals vanish identically) or `refuted`.
    pub verdict: Verdict,
    /// The free parameters, in order of first appearance.
    pub parameters: Vec<String>,
    /// The coefficient field (`Q` or `Q(sqrt(n))`).
    pub field: String,
    /// The twelve constraints.
    pub constraints: Vec<ConstraintOutcome>,
    /// A witness when refuted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub witness: Option<CheckWitness>,
}

/// The entries of a candidate, named for error messages.
fn entries(input: &CheckInput) -> Vec<(String, &str)> {
    let mut out = Vec::new();
    match &input.rotation {
        RotationInput::Quaternion(q) => {
            for (n, t) in ["W", "X", "Y", "Z"].iter().zip(q) {
                out.push((format!("quaternion {n}"), t.as_str()));
            }
        }
        RotationInput::Matrix(m) => {
            for (i, t) in m.iter().enumerate() {
                out.push((format!("rotation R{}{}", i / 3 + 1, i % 3 + 1), t.as_str()));
            }
        }
    }
    for (n, t) in ["BX", "BY", "BZ"].iter().zip(&input.translation) {
        out.push((format!("translation {n}"), t.as_str()));
    }
    out
}

/// Identifiers of `text` that are not followed by `(` (parameters), and
/// the arguments of `sqrt(...)` calls.
fn scan(text: &str) -> (Vec<String>, Vec<String>) {
    let cs: Vec<char> = text.chars().collect();
    let (mut names, mut sqrts) = (Vec::new(), Vec::new());
    let mut i = 0;
    while i < cs.len() {
        if cs[i].is_ascii_alphabetic() || cs[i] == '_' {
            let start = i;
            while i < cs.len() && (cs[i].is_ascii_alphanumeric() || cs[i] == '_') {
                i += 1;
            }
            let name: String = cs[start..i].iter().collect();
            let mut j = i;
            while j < cs.len() && cs[j].is_whitespace() {
                j += 1;
            }
            if j < cs.len() && cs[j] == '(' {
                if name == "sqrt" {
                    let close = cs[j..].iter().position(|&c| c == ')').map(|p| j + p).unwrap_or(cs.len());
                    sqrts.push(cs[(j + 1).min(close)..close].iter().collect::<String>().trim().to_string());
                }
            } else if !names.contains(&name) {
                names.push(name);
            }
        } else if cs[i].is_ascii_digit() {
            // Skip whole numbers so that `2x` is left to the parser's error.
            while i < cs.len() && cs[i].is_ascii_alphanumeric() {
                i += 1;
            }
        } else {
            i += 1;
        }
    }
    (names, sqrts)
}

/// Parse the argument of `sqrt(...)`: a positive integer literal.
fn sqrt_arg(arg: &str) -> Result<u64> {
    let t = arg.trim();
    match t.parse::<u64>() {
        Ok(n) if n > 0 && n < (1 << 40) && t.bytes().all(|b| b.is_ascii_digit()) => Ok(n),
        _ => Err(Error::Parse { at: 1, expected: "a positive integer (below 2^40) inside sqrt(...)".into() }),
    }
}

/// Verify a candidate motion exactly. Bad input (a syntax error, an
/// unsupported construct, a division by zero at every point, an improper
/// rotation) is an `Err`; a candidate that fails is `Ok` with verdict
/// `refuted` and a witness.
pub fn check(input: &CheckInput, backend: Backend) -> Result<CheckReport> {
    let ents = entries(input);
    let mut params: Vec<String> = Vec::new();
    let mut radicands: Vec<u64> = Vec::new();
    for (what, text) in &ents {
        let (names, sqrts) = scan(text);
        for n in names {
            if !is_valid_var_name(&n) {
                return Err(Error::Entry { entry: what.clone(), error: Box::new(Error::UnknownVariable { name: n }) });
            }
            if !params.contains(&n) {
                params.push(n);
            }
        }
        for s in sqrts {
            let n = sqrt_arg(&s).map_err(|e| Error::Entry { entry: what.clone(), error: Box::new(e) })?;
            let (_, k) = square_split(n);
            if k > 1 && !radicands.contains(&k) {
                radicands.push(k);
            }
        }
    }
    if radicands.len() > 1 {
        return Err(Error::Unsupported {
            what: format!(
                "more than one square root in one check (sqrt({}) and sqrt({})); one squarefree radicand per check",
                radicands[0], radicands[1]
            ),
        });
    }
    let names: Vec<&str> = params.iter().map(|s| s.as_str()).collect();
    match (radicands.first(), backend) {
        (None, Backend::Malachite) => run(QMal, &names, &ents, input, "Q".into(), None),
        (None, Backend::Num) => run(QNum, &names, &ents, input, "Q".into(), None),
        (Some(&k), Backend::Malachite) => {
            let f = NumberField::sqrt(QMal, k as i64)?;
            let g = f.gen();
            run(f, &names, &ents, input, format!("Q(sqrt({k}))"), Some((k, g)))
        }
        (Some(&k), Backend::Num) => {
            let f = NumberField::sqrt(QNum, k as i64)?;
            let g = f.gen();
            run(f, &names, &ents, input, format!("Q(sqrt({k}))"), Some((k, g)))
        }
    }
}

type Frac<E> = crate::poly::parse::FracPair<E>;

/// Numerators over one common denominator.
type Common<E> = (Vec<Poly<E>>, Poly<E>);

/// The whole check over one coefficient field `F` (Q or Q(√k) whose
/// generator is `root.1`).
fn run<F: Field>(
    field: F,
    names: &[&str],
    ents: &[(String, &str)],
    input: &CheckInput,
    field_name: String,
    root: Option<(u64, F::Elem)>,
) -> Result<CheckReport> {
    let ring = PolyRing::new(field, names, Order::Grevlex)?;
    let k = ring.coeff().clone();
    let hook = |name: &str, arg: Option<&str>| -> Option<Result<F::Elem>> {
        if name != "sqrt" {
            return None;
        }
        let arg = arg?;
        Some(sqrt_arg(arg).map(|n| {
            let (m, sq) = square_split(n);
            let m = k.from_i64(m as i64);
            match (&root, sq) {
                (_, 1) => m,
                (Some((r, g)), s) if *r == s => k.mul(&m, g),
                _ => unreachable!("radicands were collected before parsing"),
            }
        }))
    };
    let mut fr: Vec<Frac<F::Elem>> = Vec::new();
    for (what, text) in ents {
        let f = parse_fraction_with(&ring, text, &hook)
            .map_err(|e| Error::Entry { entry: what.clone(), error: Box::new(e) })?;
        fr.push(f);
    }
    let (rot, trans) = fr.split_at(fr.len() - 3);
    // The rotation as N / d with N a polynomial matrix.
    let (rn, rd) = match &input.rotation {
        RotationInput::Quaternion(_) => {
            let (q, _) = common(&ring, rot)?;
            let q: [Poly<F::Elem>; 4] = q.try_into().expect("four entries");
            let (m, n2) = quaternion_matrix(&ring, &q);
            if n2.is_zero() {
                return Err(Error::ImproperRotation { what: "the quaternion vanishes identically".into() });
            }
            (m, n2)
        }
        RotationInput::Matrix(_) => {
            let (nums, d) = common(&ring, rot)?;
            let m: [[Poly<F::Elem>; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| nums[3 * i + j].clone()));
            check_orthogonal(&ring, &m, &d)?;
            (m, d)
        }
    };
    let (bn, bd) = common(&ring, trans)?;
    let den = ring.try_mul(&rd, &bd)?;
    // Moved vertices N_i / den with N_i = rn·Q_i·bd + rd·bn.
    let moved: Vec<[Poly<F::Elem>; 3]> = (1..=4)
        .map(|i| {
            let v = vertex(Frame::Q, i);
            let mut out = Vec::with_capacity(3);
            for r in 0..3 {
                let mut acc = Poly::zero();
                for (c, &vc) in v.iter().enumerate() {
                    acc = ring.add(&acc, &ring.scale(&rn[r][c], &ring.coeff().from_i64(vc)));
                }
                out.push(ring.add(&ring.try_mul(&acc, &bd)?, &ring.try_mul(&rd, &bn[r])?));
            }
            Ok(out.try_into().expect("three coordinates"))
        })
        .collect::<Result<_>>()?;
    let mut residuals: Vec<(String, Poly<F::Elem>)> = Vec::new();
    for pair in edge_pairs() {
        let (pr, ps) = (vertex(Frame::P, pair.r), vertex(Frame::P, pair.s));
        let col = |q: &[Poly<F::Elem>; 3]| -> Result<Vec<Poly<F::Elem>>> {
            (0..3).map(|c| Ok(ring.sub(&q[c], &ring.scale(&den, &ring.coeff().from_i64(pr[c]))))).collect()
        };
        let a: Vec<Poly<F::Elem>> = (0..3).map(|c| ring.int(ps[c] - pr[c])).collect();
        let (t, u) = (col(&moved[pair.t - 1])?, col(&moved[pair.u - 1])?);
        let m = Matrix::from_fn(3, 3, |r, c| [&a, &t, &u][c][r].clone());
        residuals.push((pair.name(), det3(&ring, &m)?));
    }
    for (t, u) in edges() {
        let mut acc = ring.neg(&ring.scale(&ring.try_mul(&den, &den)?, &ring.coeff().from_i64(EDGE_LENGTH_SQUARED)));
        for (a, b) in moved[t - 1].iter().zip(&moved[u - 1]) {
            let d = ring.sub(a, b);
            acc = ring.add(&acc, &ring.try_mul(&d, &d)?);
        }
        residuals.push((format!("|Q{t}Q{u}|"), acc));
    }
    let constraints: Vec<ConstraintOutcome> =
        residuals.iter().map(|(n, r)| ConstraintOutcome { name: n.clone(), zero: r.is_zero() }).collect();
    let all_zero = constraints.iter().all(|c| c.zero);
    let witness = if all_zero {
        None
    } else {
        let dens: Vec<&Poly<F::Elem>> = fr.iter().map(|f| &f.1).chain([&den]).collect();
        Some(find_witness(&ring, names, &residuals, &dens, &den)?)
    };
    Ok(CheckReport {
        verdict: if all_zero { Verdict::Proved } else { Verdict::Refuted },
        parameters: names.iter().map(|s| s.to_string()).collect(),
        field: field_name,
        constraints,
        witness,
    })
}

/// Bring fractions to one denominator: numerators nᵢ·(d/dᵢ) over the
/// product d of the distinct denominators.
fn common<F: Field>(ring: &PolyRing<F>, fr: &[Frac<F::Elem>]) -> Result<Common<F::Elem>> {
    let mut distinct: Vec<&Poly<F::Elem>> = Vec::new();
    for (_, d) in fr {
        if !ring.is_one(d) && !distinct.contains(&d) {
            distinct.push(d);
        }
    }
    let mut den = ring.one();
    for d in &distinct {
        den = ring.try_mul(&den, d)?;
    }
    let nums = fr
        .iter()
        .map(|(n, d)| {
            let cof = ring.exact_div(&den, d).expect("d divides the product of the denominators");
            ring.try_mul(n, &cof)
        })
        .collect::<Result<_>>()?;
    Ok((nums, den))
}

/// A rotation matrix N/d must satisfy NᵀN = d²·I and det N = d³ exactly.
fn check_orthogonal<F: Field>(ring: &PolyRing<F>, m: &[[Poly<F::Elem>; 3]; 3], d: &Poly<F::Elem>) -> Result<()> {
    let d2 = ring.try_mul(d, d)?;
    for i in 0..3 {
        for j in i..3 {
            let mut acc = if i == j { ring.neg(&d2) } else { Poly::zero() };
            for r in m {
                acc = ring.add(&acc, &ring.try_mul(&r[i], &r[j])?);
            }
            if !acc.is_zero() {
                return Err(Error::ImproperRotation {
                    what: format!("(R^T R)[{}][{}] is not {} identically", i + 1, j + 1, if i == j { 1 } else { 0 }),
                });
            }
        }
    }
    let mat = Matrix::from_fn(3, 3, |i, j| m[i][j].clone());
    let det = det3(ring, &mat)?;
    if det != ring.try_mul(&d2, d)? {
        return Err(Error::ImproperRotation { what: "det R is not 1 identically (a reflection?)".into() });
    }
    Ok(())
}

/// Small rationals tried for each parameter, in order.
const SAMPLE: [(i64, i64); 10] = [(1, 1), (2, 1), (-1, 1), (1, 2), (3, 1), (-2, 1), (1, 3), (5, 1), (-1, 2), (7, 3)];

/// The first point of a fixed grid where no denominator vanishes and some
/// residual does not; the value reported is the residual numerator over
/// `den²`.
fn find_witness<F: Field>(
    ring: &PolyRing<F>,
    names: &[&str],
    residuals: &[(String, Poly<F::Elem>)],
    dens: &[&Poly<F::Elem>],
    den: &Poly<F::Elem>,
) -> Result<CheckWitness> {
    let k = ring.coeff();
    let vals: Vec<F::Elem> = SAMPLE.iter().map(|&(a, b)| k.from_ratio(a, b)).collect::<Result<_>>()?;
    let n = names.len();
    let total = (vals.len() as u64).checked_pow(n as u32).unwrap_or(u64::MAX).min(100_000);
    for mut idx in 0..total {
        let point: Vec<F::Elem> = (0..n)
            .map(|_| {
                let v = vals[(idx % vals.len() as u64) as usize].clone();
                idx /= vals.len() as u64;
                v
            })
            .collect();
        let mut ok = true;
        for d in dens {
            if k.is_zero(&ring.eval(d, &point)?) {
                ok = false;
                break;
            }
        }
        if !ok {
            continue;
        }
        for (name, r) in residuals {
            let v = ring.eval(r, &point)?;
            if !k.is_zero(&v) {
                let dv = ring.eval(den, &point)?;
                let value = k.div(&v, &k.mul(&dv, &dv))?;
                return Ok(CheckWitness {
                    point: names.iter().zip(&point).map(|(n, p)| (n.to_string(), k.fmt_elem(p))).collect(),
                    constraint: name.clone(),
                    value: k.fmt_elem(&value),
                });
            }
        }
    }
    Err(Error::NoWitness)
}
