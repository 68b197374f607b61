//! Certificates for claim C03: scripts for SymPy and for Singular that
//! rebuild the frames, the coplanarity rows and [A|c] from the geometry in
//! that system's own terms, and recheck the toolkit's results embedded in
//! them: the rows (up to a nonzero constant), the 15 minors and their
//! factorisations, the gcd, and each step of the case analysis. Each check
//! prints `OK <what>` or `FAIL <what>`; the last line is `ALL OK` or
//! `CERTIFICATE FAILED`. The SymPy script exits with status 1 on a
//! mismatch; Singular cannot set an exit status from a script, so its
//! verdict is the last line.
//!
//! What each system checks of the case analysis: SymPy — every prime's
//! reduced Gröbner basis, I_{r+1}([A|c]) ⊆ P, I_r(A) ⊄ P, each hole ⊇ P +
//! I_r(A), and the exact ranks at every sample point (soundness); Singular —
//! additionally completeness: `minAssGTZ` (primdec.lib) of I_4([A|c])
//! equals the toolkit's level-3 primes, and at lower levels any prime on
//! one side only contains n2 (no real rotation). Canonical form: the text
//! is a pure function of the toolkit's results (snapshotted).

use super::minors::FactoredMinors;
use super::strata::{CaseAnalysis, Reality};
use super::LinearModel;
use crate::field::{RationalField, Ring};
use crate::poly::groebner::decompose::Prime;
use crate::poly::Poly;

/// The target system of a certificate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum System {
    /// SymPy (Python 3).
    Sympy,
    /// Singular (with primdec.lib).
    Singular,
}

impl System {
    /// From a command-line name (`sympy`, `singular`).
    pub fn from_name(s: &str) -> Option<System> {
        match s {
            "sympy" => Some(System::Sympy),
            "singular" => Some(System::Singular),
            _ => None,
        }
    }
}

fn py<Q: RationalField>(model: &LinearModel<Q>, p: &Poly<Q::Elem>) -> String {
    model.ring.fmt_elem(p).replace('^', "**")
}

fn py_list<Q: RationalField>(model: &LinearModel<Q>, ps: &[Poly<Q::Elem>]) -> String {
    format!("[{}]", ps.iter().map(|p| format!("S('{}')", py(model, p))).collect::<Vec<_>>().join(", "))
}

/// One minor: row set (1-based), content, factors (text, exponent).
type MinorData = (Vec<usize>, String, Vec<(String, u32)>);
/// A sample point: coordinates, (minimal polynomial, approximation) of `a`, ranks.
type PointData = (Vec<String>, Option<(String, f64)>, (usize, usize));
/// A hole: basis, then its sample point as in [`PointData`].
type HoleData = (Vec<String>, Vec<String>, Option<(String, f64)>, (usize, usize));

/// The embedded toolkit results common to both scripts.
struct Data {
    rows: Vec<[String; 4]>,
    /// (row set 1-based, content, factors (text, exponent)).
    minors: Vec<MinorData>,
    gcd: String,
    /// (rank, basis, sample point, field (minpoly text, approx), holes (basis, point, field)).
    components: Vec<Comp>,
    levels: Vec<(usize, Vec<Vec<String>>)>,
}

struct Comp {
    rank: usize,
    basis: Vec<String>,
    point: Vec<String>,
    field: Option<(String, f64)>,
    ranks: (usize, usize),
    holes: Vec<HoleData>,
}

fn data<Q: RationalField>(model: &LinearModel<Q>, fm: &FactoredMinors<Q::Elem>, ca: &CaseAnalysis<Q::Elem>) -> Data {
    let r = &model.ring;
    let k = r.coeff();
    let t = |p: &Poly<Q::Elem>| r.fmt_elem(p);
    let basis = |p: &Prime<Q::Elem>| p.basis.iter().map(t).collect::<Vec<_>>();
    let point = |re: &Reality<Q::Elem>| -> PointData {
        match re {
            Reality::Point(pt) => {
                let field = pt.field.as_ref().map(|f| {
                    // "a: <poly in t> = 0, a ≈ v"
                    let poly = f.trim_start_matches("a: ").split(" = 0").next().unwrap_or("").to_string();
                    let approx = pt.approx.iter().zip(&pt.coords).find(|(_, c)| c.as_str() == "a").map(|(v, _)| *v);
                    let a = approx
                        .unwrap_or_else(|| f.rsplit('≈').next().and_then(|v| v.trim().parse().ok()).unwrap_or(0.0));
                    (poly, a)
                });
                (pt.coords.clone(), field, (pt.rank_a, pt.rank_ac))
            }
            _ => (Vec::new(), None, (0, 0)),
        }
    };
    Data {
        rows: model.rows.iter().map(|row| [t(&row.a[0]), t(&row.a[1]), t(&row.a[2]), t(&row.c)]).collect(),
        minors: fm
            .minors
            .iter()
            .map(|m| {
                (
                    m.rows.iter().map(|i| i + 1).collect(),
                    k.fmt_elem(&m.factors.content),
                    m.factors.factors.iter().map(|(f, e)| (t(f), *e)).collect(),
                )
            })
            .collect(),
        gcd: t(&fm.gcd),
        components: ca
            .components
            .iter()
            .map(|c| {
                let (pt, field, ranks) = point(&c.piece.reality);
                Comp {
                    rank: c.rank,
                    basis: basis(&c.piece.prime),
                    point: pt,
                    field,
                    ranks,
                    holes: c
                        .holes
                        .iter()
                        .map(|h| {
                            let (p, f, rk) = point(&h.reality);
                            (basis(&h.prime), p, f, rk)
                        })
                        .collect(),
                }
            })
            .collect(),
        levels: ca.levels.iter().map(|(r, ps)| (*r, ps.iter().map(basis).collect())).collect(),
    }
}

/// The certificate script for `system`.
pub fn certificate<Q: RationalField>(
    system: System,
    model: &LinearModel<Q>,
    fm: &FactoredMinors<Q::Elem>,
    ca: &CaseAnalysis<Q::Elem>,
) -> String {
    let d = data(model, fm, ca);
    match system {
        System::Sympy => sympy(model, &d),
        System::Singular => singular(&d),
    }
}

fn pys(s: &str) -> String {
    format!("S('{}')", s.replace('^', "**"))
}

fn sympy<Q: RationalField>(model: &LinearModel<Q>, d: &Data) -> String {
    let _ = py_list::<Q>;
    let mut s = String::new();
    s.push_str(SYMPY_HEAD);
    s.push_str("# The toolkit's rows [a1, a2, a3, c] (A·b = c), edge pairs in lexicographic order.\nTOOL_ROWS = [\n");
    for row in &d.rows {
        s.push_str(&format!("    [{}],\n", row.iter().map(|e| pys(e)).collect::<Vec<_>>().join(", ")));
    }
    s.push_str("]\n# The toolkit's factored minors: (rows, content, [(factor, exponent)]).\nTOOL_MINORS = [\n");
    for (rows, content, fs) in &d.minors {
        let fl: Vec<String> = fs.iter().map(|(f, e)| format!("({}, {e})", pys(f))).collect();
        s.push_str(&format!("    ({rows:?}, Rational('{content}'), [{}]),\n", fl.join(", ")));
    }
    s.push_str(&format!("]\nTOOL_GCD = {}\n", pys(&d.gcd)));
    s.push_str("# Components: (rank, prime basis, sample point, (minpoly of a, a approx) or None, (rank A, rank [A|c]), holes).\nTOOL_COMPONENTS = [\n");
    let pt = |p: &[String]| format!("[{}]", p.iter().map(|c| format!("'{c}'")).collect::<Vec<_>>().join(", "));
    let fld = |f: &Option<(String, f64)>| match f {
        Some((p, a)) => format!("('{}', {a:.12})", p.replace('^', "**")),
        None => "None".into(),
    };
    for c in &d.components {
        let holes: Vec<String> = c
            .holes
            .iter()
            .map(|(b, p, f, rk)| {
                format!(
                    "([{}], {}, {}, {rk:?})",
                    b.iter().map(|g| pys(g)).collect::<Vec<_>>().join(", "),
                    pt(p),
                    fld(f)
                )
            })
            .collect();
        s.push_str(&format!(
            "    ({}, [{}], {}, {}, {:?}, [{}]),\n",
            c.rank,
            c.basis.iter().map(|g| pys(g)).collect::<Vec<_>>().join(", "),
            pt(&c.point),
            fld(&c.field),
            c.ranks,
            holes.join(", ")
        ));
    }
    s.push_str("]\n");
    let _ = model;
    s.push_str(SYMPY_BODY);
    s
}

const SYMPY_HEAD: &str = r#"#!/usr/bin/env python3
# Certificate for claim C03 (tetrapair): recheck with SymPy, independently of the
# toolkit, the linear model A(q) b = c(q), the 15 4x4 minors of [A|c], their
# factorisations and gcd, and the case analysis by rank. Prints OK/FAIL per step.
import itertools, sys
from sympy import S, Matrix, Rational, symbols, expand, factor_list, gcd_list, groebner, Poly, real_roots, simplify, sqrt

w, x, y, z, b1, b2, b3, t = symbols('w x y z b1 b2 b3 t')
V = (w, x, y, z)
FAILED = []
def check(name, ok):
    print(('OK ' if ok else 'FAIL ') + name)
    if not ok:
        FAILED.append(name)

"#;

const SYMPY_BODY: &str = r#"
# 1. The geometry: cube of edge 2, P on alternate corners, Q = -P (BP).
P = [Matrix(v) for v in [(1, -1, -1), (-1, 1, -1), (-1, -1, 1), (1, 1, 1)]]
Q = [-p for p in P]
n2 = w**2 + x**2 + y**2 + z**2
M = Matrix([[w*w + x*x - y*y - z*z, 2*(x*y - w*z), 2*(x*z + w*y)],
            [2*(x*y + w*z), w*w + y*y - x*x - z*z, 2*(y*z - w*x)],
            [2*(x*z - w*y), 2*(y*z + w*x), w*w + z*z - x*x - y*y]])
B = Matrix([b1, b2, b3])
pairs = [(r, s, tt, u) for r in range(1, 5) for s in range(r + 1, 5) for tt in range(1, 5) for u in range(tt + 1, 5)
         if r + s + tt + u == 10 and len({r, s, tt, u}) == 4]
rows = []
for (r, s, tt, u) in pairs:
    # n2 * Q' = M Q + n2 b; lines PrPs and Q'tQ'u coplanar.
    Pr, Ps = P[r - 1], P[s - 1]
    d = expand(Matrix.hstack(n2 * (Ps - Pr), M * Q[tt - 1] + n2 * B - n2 * Pr, M * Q[u - 1] + n2 * B - n2 * Pr).det(method='berkowitz'))
    rows.append([expand(d.diff(v)) for v in (b1, b2, b3)] + [expand(-d.subs({b1: 0, b2: 0, b3: 0}))])
for i, (mine, tool) in enumerate(zip(rows, TOOL_ROWS)):
    # Proportional by a nonzero factor free of b: all 2x2 cross products vanish.
    ok = any(e != 0 for e in tool) and all(expand(mine[j] * tool[k] - mine[k] * tool[j]) == 0 for j in range(4) for k in range(4))
    check('row %d proportional to the independent derivation' % (i + 1), ok)
AC = Matrix(TOOL_ROWS)
A = AC[:, :3]

# 2. The minors, their factorisations (irreducible factors) and the gcd.
minors = []
for (rs, content, fs) in TOOL_MINORS:
    m = expand(AC.extract([i - 1 for i in rs], [0, 1, 2, 3]).det(method='berkowitz'))
    minors.append(m)
    prod = content
    for f, e in fs:
        prod = prod * f**e
    irreducible = all(len(factor_list(f)[1]) == 1 and factor_list(f)[1][0][1] == 1 for f, e in fs)
    check('minor rows %s = its factorisation, factors irreducible' % (rs,), expand(prod - m) == 0 and irreducible)
g = gcd_list(minors)
check('gcd of the minors = %s (up to a constant)' % TOOL_GCD, simplify(g / TOOL_GCD).is_number)

# 3. The case analysis.
def minor_ideal(m, k):
    out = []
    for rs in itertools.combinations(range(m.rows), k):
        for cs in itertools.combinations(range(m.cols), k):
            v = expand(m.extract(list(rs), list(cs)).det(method='berkowitz'))
            if v != 0:
                out.append(v)
    return out if k > 0 else [S(1)]
def in_ideal(G, f):
    return G.reduce(f)[1] == 0
def value(c, fld):
    if fld is None:
        return Rational(c)
    mp, approx = fld
    a = [r for r in real_roots(Poly(S(mp), t)) if abs(float(r) - approx) < 1e-6][0]
    return S(c.replace('a', '(%s)' % a))
def ranks_at(pt, fld):
    sub = {v: value(c, fld) for v, c in zip(V, pt)}
    if fld is None:
        return (A.subs(sub).rank(), AC.subs(sub).rank())
    return (A.subs(sub).applyfunc(simplify).rank(simplify=True), AC.subs(sub).applyfunc(simplify).rank(simplify=True))
IDEALS = {}
for (rank, basis, pt, fld, rk, holes) in TOOL_COMPONENTS:
    if rank not in IDEALS:
        IDEALS[rank] = (minor_ideal(AC, rank + 1), minor_ideal(A, rank))
    iac, ia = IDEALS[rank]
    G = groebner(basis, *V, order='grevlex')
    name = 'component %s (rank %d)' % (basis, rank)
    check(name + ': toolkit basis is the reduced Groebner basis', sorted(map(str, G.exprs)) == sorted(map(str, [Poly(b, *V).monic().as_expr() for b in basis])))
    check(name + ': contains I_%d([A|c])' % (rank + 1), all(in_ideal(G, f) for f in iac))
    check(name + ': does not contain I_%d(A)' % rank, rank == 0 or not all(in_ideal(G, f) for f in ia))
    check(name + ': ranks at the sample point %s are %s' % (pt, rk), ranks_at(pt, fld) == tuple(rk))
    for (hb, hpt, hfld, hrk) in holes:
        H = groebner(hb, *V, order='grevlex')
        check(name + ': hole %s contains the component and I_%d(A)' % (hb, rank), all(in_ideal(H, f) for f in basis + ia))
        check(name + ': hole %s: ranks at %s are %s' % (hb, hpt, hrk), ranks_at(hpt, hfld) == tuple(hrk))

print('ALL OK' if not FAILED else 'CERTIFICATE FAILED')
sys.exit(1 if FAILED else 0)
"#;

fn sing_list(v: &[String]) -> String {
    if v.is_empty() {
        "0".into()
    } else {
        v.join(", ")
    }
}

fn singular(d: &Data) -> String {
    let mut s = String::new();
    s.push_str(SINGULAR_HEAD);
    s.push_str("// The toolkit's rows [a1, a2, a3, c].\nmatrix TAC[6][4] =\n");
    let rows: Vec<String> = d.rows.iter().map(|r| format!("  {}", r.join(", "))).collect();
    s.push_str(&rows.join(",\n"));
    s.push_str(";\n");
    s.push_str(SINGULAR_ROWS);
    s.push_str("// The toolkit's factored minors.\n");
    for (i, (rows, content, fs)) in d.minors.iter().enumerate() {
        let prod: Vec<String> = fs.iter().map(|(f, e)| format!("({f})^{e}")).collect();
        s.push_str(&format!(
            "m = det(submat(TAC, intvec({}), intvec(1,2,3,4)));\npr = ({content}) * {};\nfl = factorize(m);\ncheck(\"minor {} = its factorisation, {} irreducible factors\", (m - pr == 0) && (size(fl[1]) - 1 == {}));\nmins[{}] = m;\n",
            rows.iter().map(|r| r.to_string()).collect::<Vec<_>>().join(","),
            prod.join(" * "),
            i + 1,
            fs.len(),
            fs.len(),
            i + 1
        ));
    }
    s.push_str(&format!("poly g = gcd(mins[1], mins[2]);\nfor (i = 3; i <= 15; i++) {{ g = gcd(g, mins[i]); }}\npoly tg = {};\ncheck(\"gcd of the minors\", (g - tg == 0) || (g + tg == 0) || (leadcoef(g) * tg - leadcoef(tg) * g == 0));\n", d.gcd));
    // Levels: compare minAssGTZ with the toolkit's primes.
    for (r, primes) in &d.levels {
        s.push_str(&format!("// Level rank A = {r}: the primes of I_{}([A|c]).\nlist T{r};\n", r + 1));
        for (i, b) in primes.iter().enumerate() {
            s.push_str(&format!("T{r}[{}] = std(ideal({}));\n", i + 1, sing_list(b)));
        }
        s.push_str(&format!(
            "ideal I{r} = minor(TAC, {});\nlist L{r} = minAssGTZ(I{r});\ncompare(\"level {r}\", T{r}, L{r}, {});\n",
            r + 1,
            if *r == 3 { 1 } else { 0 }
        ));
    }
    s.push_str(SINGULAR_TAIL);
    s
}

const SINGULAR_HEAD: &str = r#"// Certificate for claim C03 (tetrapair): recheck with Singular, independently of
// the toolkit, the linear model A(q) b = c(q), the 15 4x4 minors of [A|c], their
// factorisations and gcd, and the case analysis (minAssGTZ of primdec.lib).
// Prints OK/FAIL per step; the last line is ALL OK or CERTIFICATE FAILED.
LIB "primdec.lib";
option(redSB);
int fail = 0;
proc check(string name, int ok)
{
  if (ok) { print("OK " + name); } else { print("FAIL " + name); fail = 1; }
}
ring R = 0, (w, x, y, z, b1, b2, b3), dp;
poly n2 = w^2 + x^2 + y^2 + z^2;
matrix M[3][3] = w^2+x^2-y^2-z^2, 2*(x*y-w*z), 2*(x*z+w*y),
                 2*(x*y+w*z), w^2+y^2-x^2-z^2, 2*(y*z-w*x),
                 2*(x*z-w*y), 2*(y*z+w*x), w^2+z^2-x^2-y^2;
matrix Pm[4][3] = 1,-1,-1, -1,1,-1, -1,-1,1, 1,1,1;
matrix B[3][1] = b1, b2, b3;
// Edge pairs PrPs|QtQu: r < s, t < u, {r,s,t,u} = {1,2,3,4}, lexicographic.
matrix MY[6][4];
int r; int s; int tt; int u; int k = 0; int i; int j;
for (r = 1; r <= 4; r++) { for (s = r + 1; s <= 4; s++) { for (tt = 1; tt <= 4; tt++) { for (u = tt + 1; u <= 4; u++) {
  if ((r + s + tt + u == 10) && (r != tt) && (r != u) && (s != tt) && (s != u)) {
    k++;
    matrix D[3][3];
    for (i = 1; i <= 3; i++) {
      D[i, 1] = n2 * (Pm[s, i] - Pm[r, i]);
      poly qt = 0; poly qu = 0;
      for (j = 1; j <= 3; j++) { qt = qt - M[i, j] * Pm[tt, j]; qu = qu - M[i, j] * Pm[u, j]; }
      D[i, 2] = qt + n2 * B[i, 1] - n2 * Pm[r, i];
      D[i, 3] = qu + n2 * B[i, 1] - n2 * Pm[r, i];
      kill qt; kill qu;
    }
    poly dd = det(D);
    MY[k, 1] = diff(dd, b1); MY[k, 2] = diff(dd, b2); MY[k, 3] = diff(dd, b3);
    MY[k, 4] = -subst(dd, b1, 0, b2, 0, b3, 0);
    kill D; kill dd;
  }
}}}}
ring S = 0, (w, x, y, z), dp;
option(redSB);
matrix MYS[6][4] = imap(R, MY);
"#;

const SINGULAR_ROWS: &str = r#"for (i = 1; i <= 6; i++) {
  int prop = 1;
  for (j = 1; j <= 4; j++) { for (k = 1; k <= 4; k++) { if (MYS[i, j] * TAC[i, k] - MYS[i, k] * TAC[i, j] != 0) { prop = 0; } } }
  check("row " + string(i) + " proportional to the independent derivation", prop);
  kill prop;
}
poly m; poly pr; list fl; list mins;
poly n2s = w^2 + x^2 + y^2 + z^2;
// Same prime: mutual containment of standard bases.
proc same(ideal a, ideal b)
{
  return ((size(reduce(a, std(b))) == 0) && (size(reduce(b, std(a))) == 0));
}
proc compare(string name, list T, list L, int exact)
{
  int a; int b; int found; int ok = 1;
  for (a = 1; a <= size(L); a++) {
    found = 0;
    for (b = 1; b <= size(T); b++) { if (same(L[a], T[b])) { found = 1; } }
    if (!found && (exact || reduce(n2s, std(L[a])) != 0)) { ok = 0; print("  only in Singular: " + string(L[a])); }
  }
  for (b = 1; b <= size(T); b++) {
    found = 0;
    for (a = 1; a <= size(L); a++) { if (same(L[a], T[b])) { found = 1; } }
    if (!found && (exact || reduce(n2s, std(T[b])) != 0)) { ok = 0; print("  only in the toolkit: " + string(T[b])); }
  }
  check(name + ": minAssGTZ agrees with the toolkit (primes without real rotation aside)", ok);
}
"#;

const SINGULAR_TAIL: &str = r#"if (fail) { print("CERTIFICATE FAILED"); } else { print("ALL OK"); }
quit;
"#;

/// The certificate script for `system`, computed from scratch (the linear
/// model over malachite rationals, the factored minors, the case analysis).
pub fn certificate_text(system: System) -> crate::error::Result<String> {
    let model = super::linear_model(crate::field::QMal)?;
    let fm = super::with_factorer(|f| super::minors::factored_minors(&model, f))?;
    let ca =
        super::with_factorer(|f| super::strata::case_analysis(&model, f, &crate::poly::groebner::Options::default()))?;
    Ok(certificate(system, &model, &fm, &ca))
}
