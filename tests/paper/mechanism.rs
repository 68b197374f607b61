//! The mechanism library: derivation of the constraint system (C01, C02),
//! exact rotations (C08, C09), closed-form motions and derived translations
//! (C10, C11, C12), motion properties (C04–C07) and the negative variants,
//! on both rational backends.

use std::time::Instant;
use tetrapair::field::{Field, QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::constraints::{self, Comparison};
use tetrapair::mechanism::frames::{edge_pairs, vertex, Frame};
use tetrapair::mechanism::labels::{Axis, Plane};
use tetrapair::mechanism::motions::{self, Motion, MotionKind};
use tetrapair::mechanism::paper::{self, eq13_readings};
use tetrapair::mechanism::properties::properties;
use tetrapair::mechanism::rotation;
use tetrapair::mechanism::translation;
use tetrapair::poly::{Poly, PolyRing};

// ---------------------------------------------------------------------
// A throwaway reader for data/eq1_printed.txt (the lead switches this to
// crate::poly::parse once merged): + - * ^, parentheses, integers, names.

struct Reader<'a, Q: RationalField> {
    ring: &'a PolyRing<Q>,
    s: Vec<char>,
    i: usize,
}

impl<Q: RationalField> Reader<'_, Q> {
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i] == ' ' {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<char> {
        self.ws();
        self.s.get(self.i).copied()
    }
    fn expr(&mut self) -> Poly<Q::Elem> {
        let r = self.ring;
        let mut acc = if self.peek() == Some('-') {
            self.i += 1;
            r.neg(&self.term())
        } else {
            self.term()
        };
        while let Some(c) = self.peek() {
            if c == '+' || c == '-' {
                self.i += 1;
                let t = self.term();
                acc = if c == '+' { r.add(&acc, &t) } else { r.sub(&acc, &t) };
            } else {
                break;
            }
        }
        acc
    }
    fn term(&mut self) -> Poly<Q::Elem> {
        let mut acc = self.power();
        while self.peek() == Some('*') {
            self.i += 1;
            acc = self.ring.mul(&acc, &self.power());
        }
        acc
    }
    fn power(&mut self) -> Poly<Q::Elem> {
        let base = self.atom();
        if self.peek() == Some('^') {
            self.i += 1;
            let e = self.number();
            return self.ring.pow(&base, e as u64);
        }
        base
    }
    fn number(&mut self) -> i64 {
        self.ws();
        let st = self.i;
        while self.i < self.s.len() && self.s[self.i].is_ascii_digit() {
            self.i += 1;
        }
        self.s[st..self.i].iter().collect::<String>().parse().expect("a number")
    }
    fn atom(&mut self) -> Poly<Q::Elem> {
        match self.peek().expect("an atom") {
            '(' => {
                self.i += 1;
                let e = self.expr();
                assert_eq!(self.peek(), Some(')'));
                self.i += 1;
                e
            }
            c if c.is_ascii_digit() => self.ring.int(self.number()),
            _ => {
                let st = self.i;
                while self.i < self.s.len() && self.s[self.i].is_ascii_alphanumeric() {
                    self.i += 1;
                }
                let name: String = self.s[st..self.i].iter().collect();
                self.ring.var(&name).expect("a variable of the ring")
            }
        }
    }
}

fn read_printed<Q: RationalField>(ring: &PolyRing<Q>) -> Vec<(String, Poly<Q::Elem>)> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/eq1_printed.txt")).unwrap();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (label, poly) = l.split_once(':').unwrap();
            let mut rd = Reader { ring, s: poly.chars().collect(), i: 0 };
            let p = rd.expr();
            assert_eq!(rd.peek(), None, "trailing input in {l}");
            (label.trim().to_string(), p)
        })
        .collect()
}

fn q(n: i64) -> malachite_q::Rational {
    malachite_q::Rational::from(n)
}

// ---------------------------------------------------------------------
// Frames.

#[test]
fn frames_and_pairs() {
    let names: Vec<String> = edge_pairs().iter().map(|p| p.name()).collect();
    assert_eq!(names, ["P1P2|Q3Q4", "P1P3|Q2Q4", "P1P4|Q2Q3", "P2P3|Q1Q4", "P2P4|Q1Q3", "P3P4|Q1Q2"]);
    assert_eq!(vertex(Frame::Q, 4), [-1, -1, -1]);
    for i in 1..=4 {
        let p = vertex(Frame::P, i);
        // Every vertex is a cube corner; P on the corners with coordinate
        // product 1, Q on those with product -1.
        assert!(p.iter().all(|c| c.abs() == 1));
        assert_eq!(p.iter().product::<i64>(), 1);
        assert_eq!(vertex(Frame::Q, i).iter().product::<i64>(), -1);
    }
}

// ---------------------------------------------------------------------
// C01, C02.

fn c01<Q: RationalField>(k: Q) -> Vec<String> {
    let sys = constraints::derive(k).unwrap();
    let printed = read_printed(&sys.ring);
    let out = constraints::match_printed(&sys, &printed);
    out.iter()
        .map(|m| match &m.comparison {
            Comparison::Proportional { factor } => {
                format!("{} ~ {} factor {}", m.label, m.derived.clone().unwrap(), sys.ring.coeff().fmt_elem(factor))
            }
            Comparison::Differs { difference } => {
                format!("{} differs: {}", m.label, sys.ring.fmt_elem(difference))
            }
        })
        .collect()
}

#[test]
fn c01_printed_coplanarity_equations() {
    let a = c01(QMal);
    assert_eq!(a, c01(QNum));
    assert_eq!(
        a,
        [
            "1a ~ P3P4|Q1Q2 coplanar factor 2",
            "1b ~ P1P4|Q2Q3 coplanar factor 2",
            "1c ~ P2P4|Q1Q3 coplanar factor -2",
            "1d ~ P2P3|Q1Q4 coplanar factor -2",
            "1e ~ P1P3|Q2Q4 coplanar factor 2",
            "1f ~ P1P2|Q3Q4 coplanar factor -2",
        ]
    );
}

#[test]
fn c01_perturbed_printed_equation_differs() {
    let sys = constraints::derive(QMal).unwrap();
    let r = &sys.ring;
    let mut printed = read_printed(r);
    // (1a) with the constant 1 of (z1 - 1) replaced by 2: subtract (x2 - y2).
    let x2y2 = r.sub(&r.var("x2").unwrap(), &r.var("y2").unwrap());
    printed[0].1 = r.sub(&printed[0].1, &x2y2);
    let out = constraints::match_printed(&sys, &printed);
    match &out[0].comparison {
        Comparison::Differs { difference } => assert!(!difference.is_zero()),
        c => panic!("perturbed (1a) should differ, got {c:?}"),
    }
    assert!(out[1..].iter().all(|m| matches!(m.comparison, Comparison::Proportional { .. })));
    assert_eq!(constraints::compare_up_to_constant(r, &sys.coplanarity[5].poly, &printed[0].1), None);
}

#[test]
fn c02_twelve_equations_vanish_at_bp() {
    for scaled in [false, true] {
        let sys = if scaled { constraints::derive_scaled(QMal).unwrap() } else { constraints::derive(QMal).unwrap() };
        let bp = constraints::check_basic_position(&sys).unwrap();
        assert_eq!((bp.equations, bp.unknowns), (12, 12));
        assert!(bp.holds(), "{:?}", bp.checks);
    }
    let sys = constraints::derive(QNum).unwrap();
    assert!(constraints::check_basic_position(&sys).unwrap().holds());
}

#[test]
fn negative_swapped_q_labels_fail_at_bp() {
    let (sys, point) = constraints::derive_with_q_labels(QMal, [2, 1, 3, 4]).unwrap();
    let vals: Vec<_> = sys.all().map(|c| sys.ring.eval(&c.poly, &point).unwrap()).collect();
    let bad: Vec<_> =
        sys.all().zip(&vals).filter(|(_, v)| **v != q(0)).map(|(c, v)| format!("{}={}", c.name, v)).collect();
    assert!(!bad.is_empty());
    // Lengths are symmetric under relabelling; only coplanarity fails.
    assert!(bad.iter().all(|b| b.contains("coplanar")), "{bad:?}");
}

// ---------------------------------------------------------------------
// Rotations, C08, C09.

#[test]
fn quaternion_matrix_identities() {
    for id in rotation::quaternion_identities(QMal).unwrap() {
        assert!(id.holds(), "{}", id.name);
    }
    assert!(rotation::quaternion_identities(QNum).unwrap().iter().all(|i| i.holds()));
}

#[test]
fn c08_eq10_is_the_right_handed_rotation() {
    let (k, t, rot) = rotation::xy_trig(QMal).unwrap();
    let ok = rotation::compare_matrix(&k, "Eq10", &rotation::eq10(&k, &t), &rot).unwrap();
    assert_eq!(ok.len(), 9);
    assert!(ok.iter().all(|i| i.holds()), "{ok:?}");
    // The transpose (rotation by -θ) is refuted, with a witness at a point
    // where D = x^2 + y^2 is a square of a rational.
    let bad = rotation::compare_matrix(&k, "Eq10^T", &rotation::eq10_transposed(&k, &t), &rot).unwrap();
    let failing: Vec<_> = bad.iter().filter(|i| !i.holds()).collect();
    assert_eq!(failing.len(), 4, "the four sin θ entries");
    for f in failing {
        let w = f.witness.as_ref().expect("a witness");
        assert!(w.rational_part != q(0) || w.sqrt_part != q(0));
    }
    let (kn, tn, rotn) = rotation::xy_trig(QNum).unwrap();
    assert!(rotation::compare_matrix(&kn, "Eq10", &rotation::eq10(&kn, &tn), &rotn).unwrap().iter().all(|i| i.holds()));
}

#[test]
fn c11_eq17_is_the_rotation_for_every_body_diagonal() {
    for e in motions::body_diagonals() {
        let (k, t, rot) = rotation::type3_trig(QMal, e).unwrap();
        let ids = rotation::compare_matrix(&k, "Eq17", &rotation::eq17(&k, &t), &rot).unwrap();
        assert!(ids.iter().all(|i| i.holds()), "{e:?}");
    }
}

#[test]
fn c09_t_maps_xy_to_yz_and_zx() {
    let sys = constraints::derive(QMal).unwrap();
    let (xy, _) = motions::type_i(&sys, Plane::Xy).unwrap();
    let mut planes = Vec::new();
    for k in 1..=3 {
        let m = motions::conjugate(&xy, k);
        assert!(motions::prove(&sys, &m).unwrap().holds(), "T{k}");
        planes.push(motions::plane_of(&m.ring, &m.rotation).unwrap());
    }
    assert_eq!(planes, [Plane::Yz, Plane::Zx, Plane::Xy]);
    // Negative: conjugated rotation with the untransformed b fails.
    let m = motions::conjugate(&xy, 1);
    let bad = m.with_translation("T1 R T1^T, b not transformed", xy.b_num.clone(), xy.b_den.clone());
    let proof = motions::prove(&sys, &bad).unwrap();
    assert!(!proof.holds());
    assert!(proof.failures().all(|f| f.witness.is_some()));
}

// ---------------------------------------------------------------------
// Translations, C10 (Eq. 13), C04, C11 (Eq. 18), C12.

fn vec_text<Q: RationalField>(r: &PolyRing<Q>, num: &[Poly<Q::Elem>; 3], den: &Poly<Q::Elem>) -> String {
    format!("({}, {}, {}) / ({})", r.fmt_elem(&num[0]), r.fmt_elem(&num[1]), r.fmt_elem(&num[2]), r.fmt_elem(den))
}

fn derived_texts<Q: RationalField>(k: Q) -> Vec<String> {
    let sys = constraints::derive(k).unwrap();
    let mut out = Vec::new();
    for plane in Plane::ALL {
        let (m, t) = motions::type_i(&sys, plane).unwrap();
        assert!(
            t.consistent() && t.lowest_terms,
            "{plane}: {} {:?} {}",
            m.ring.fmt_elem(&t.det),
            t.subsystem,
            vec_text(&m.ring, &t.num, &t.den)
        );
        out.push(format!("{}: b = {}", m.name, vec_text(&m.ring, &t.num, &t.den)));
    }
    for e in motions::body_diagonals() {
        let (m, t) = motions::type_3(&sys, e).unwrap();
        assert!(t.consistent() && t.lowest_terms);
        out.push(format!("{}: b = {}", m.name, vec_text(&m.ring, &t.num, &t.den)));
    }
    out
}

#[test]
fn c10_derived_translation_eq13() {
    let a = derived_texts(QMal);
    assert_eq!(a, derived_texts(QNum), "backends agree byte for byte");
    assert_eq!(a[0], "type I xy: b = (-4*x*y^2, 4*x^2*y, -4*w*x*y) / (w^3 + w*x^2 + w*y^2)");
    for l in &a {
        println!("{l}");
    }
}

#[test]
fn c10_eq13_reading_from_eq14_eq15() {
    let sys = constraints::derive(QMal).unwrap();
    let (m, t) = motions::type_i(&sys, Plane::Xy).unwrap();
    let p = paper::eq14_15(QMal).unwrap();
    let r = &p.ring;
    // M and N in quaternion terms, derived from the printed trig formulas.
    assert_eq!(format!("{} / ({})", r.fmt_elem(&p.m.num), r.fmt_elem(&p.m.den)), "4*x*y / (w^2 + x^2 + y^2)");
    assert_eq!(
        format!("{} / ({})", r.fmt_elem(&p.n_ti.num), r.fmt_elem(&p.n_ti.den)),
        "4*x^2*y / (w^3 + w*x^2 + w*y^2)"
    );
    assert_eq!(
        format!("{} / ({})", r.fmt_elem(&p.n_tj.num), r.fmt_elem(&p.n_tj.den)),
        "4*x*y^2 / (w^3 + w*x^2 + w*y^2)"
    );
    let mut matching = Vec::new();
    for reading in eq13_readings() {
        let b = p.reading(&reading);
        let diff = paper::difference(r, &b, &t.num, &t.den);
        let motion = m.with_translation(reading.name(), b.num.clone(), b.den.clone());
        let proof = motions::prove(&sys, &motion).unwrap();
        if diff.iter().all(|d| d.is_zero()) {
            assert!(proof.holds());
            matching.push(reading.name());
        } else {
            assert!(!proof.holds(), "{}", reading.name());
            assert!(proof.failures().all(|f| f.witness.is_some()));
        }
    }
    assert_eq!(matching, ["b = (-N*thj, N*thi, -M)"]);
}

#[test]
fn c10_all_type_i_families_satisfy_all_twelve() {
    let sys = constraints::derive(QMal).unwrap();
    for plane in Plane::ALL {
        let (m, _) = motions::type_i(&sys, plane).unwrap();
        let proof = motions::prove(&sys, &m).unwrap();
        assert_eq!(proof.checks.len(), 12);
        assert!(proof.holds(), "{plane}");
    }
    // The yz and zx translations are T_k of the xy one (Eq. (8)).
    let (xy, _) = motions::type_i(&sys, Plane::Xy).unwrap();
    for (plane, k) in [(Plane::Yz, 1), (Plane::Zx, 2)] {
        let (m, _) = motions::type_i(&sys, plane).unwrap();
        let c = motions::conjugate(&xy, k);
        let rv = paper::RatVec { num: c.b_num.clone(), den: c.b_den.clone() };
        assert!(paper::difference(&m.ring, &rv, &m.b_num, &m.b_den).iter().all(|d| d.is_zero()), "{plane}");
        assert_eq!(m.rotation.m, c.rotation.m, "{plane}: T_k R T_k^T");
    }
}

#[test]
fn c04_type1_and_type2_families() {
    let sys = constraints::derive(QMal).unwrap();
    for axis in Axis::ALL {
        let (m, t) = motions::type_1(&sys, axis).unwrap();
        assert!(t.num.iter().all(|b| b.is_zero()), "b vanishes for type 1");
        assert!(motions::prove(&sys, &m).unwrap().holds());
    }
    for plane in Plane::ALL {
        for sign in [1, -1] {
            let (m, _) = motions::type_2(&sys, plane, sign).unwrap();
            assert!(motions::prove(&sys, &m).unwrap().holds(), "{}", m.name);
        }
    }
}

fn eq18_outcomes<Q: RationalField>(k: Q) -> Vec<String> {
    let sys = constraints::derive(k.clone()).unwrap();
    let mut out = Vec::new();
    for e in motions::body_diagonals() {
        let (m, t) = motions::type_3(&sys, e).unwrap();
        assert!(motions::prove(&sys, &m).unwrap().holds());
        let (ring, b18) = paper::eq18(k.clone(), e).unwrap();
        let same = paper::difference(&ring, &b18, &t.num, &t.den).iter().all(|d| d.is_zero());
        let neg = paper::RatVec { num: b18.num.clone().map(|p| ring.neg(&p)), den: b18.den.clone() };
        let opposite = paper::difference(&ring, &neg, &t.num, &t.den).iter().all(|d| d.is_zero());
        let literal = motions::prove(&sys, &m.with_translation("Eq. (18)", b18.num.clone(), b18.den.clone())).unwrap();
        assert_eq!(literal.holds(), same);
        if !same {
            let w = literal.failures().next().unwrap().witness.clone().unwrap();
            assert!(w.numerator != q(0) && w.denominator != q(0));
        }
        out.push(format!("{:?}: printed {} / negated {}", e, same, opposite));
    }
    out
}

#[test]
fn c11_eq18_per_direction() {
    let a = eq18_outcomes(QMal);
    assert_eq!(a, eq18_outcomes(QNum));
    // Eq. (18) as read holds exactly when ex*ey*ez = -1; otherwise the sign is flipped:
    // b = -ex*ey*ez * 2 L e / (3 cos θ).
    for (e, line) in motions::body_diagonals().iter().zip(&a) {
        let holds = e.iter().product::<i64>() == -1;
        assert_eq!(line, &format!("{:?}: printed {} / negated {}", e, holds, !holds));
    }
}

#[test]
fn c12_translation_scales_with_the_frame() {
    let sys = constraints::derive_scaled(QMal).unwrap();
    let unscaled = constraints::derive(QMal).unwrap();
    let (xy, t) = motions::type_i(&unscaled, Plane::Xy).unwrap();
    let ring = motions::param_ring(QMal, &["w", "x", "y", "sc"]).unwrap();
    let emb = |p: &Poly<_>| xy.ring.substitute(p, &ring, &[ring.gen(0), ring.gen(1), ring.gen(2)]).unwrap();
    let sc = ring.gen(3);
    let rot = rotation::rotation(&ring, &[ring.gen(0), ring.gen(1), ring.gen(2), ring.zero()]);
    let derived = translation::derive(&sys, &ring, &rot, Some(&sc)).unwrap();
    assert!(derived.consistent());
    // b(sc) = sc * b*.
    let bstar = paper::RatVec { num: t.num.clone().map(|p| ring.mul(&sc, &emb(&p))), den: emb(&t.den) };
    assert!(paper::difference(&ring, &bstar, &derived.num, &derived.den).iter().all(|d| d.is_zero()));
    let motion = Motion {
        name: "type I xy scaled".into(),
        kind: MotionKind::TypeI,
        ring: ring.clone(),
        quaternion: None,
        rotation: rot.clone(),
        b_num: t.num.clone().map(|p| emb(&p)),
        b_den: emb(&t.den),
        scale: Some(sc.clone()),
    };
    assert!(motions::prove(&sys, &motion).unwrap().holds());
    // Negative: scaled frames with the unscaled b* (net translation b*:
    // b = b*/sc, which the motion multiplies by sc) fail, with sc != 1.
    let wrong = Motion { name: "scaled frames, b unscaled".into(), b_den: ring.mul(&sc, &emb(&t.den)), ..motion };
    let proof = motions::prove(&sys, &wrong).unwrap();
    assert!(!proof.holds());
    for f in proof.failures() {
        let w = f.witness.as_ref().unwrap();
        assert_ne!(w.point[3].1, q(1), "the witness has sc != 1");
    }
}

// ---------------------------------------------------------------------
// Properties, C04–C07.

fn summary<Q: RationalField>(m: &Motion<Q>) -> String {
    let p = properties(m);
    format!(
        "{}: bisected {:?} P-bisected {:?} Q-bisected {:?} orthogonal {:?} centroids {} parallel {}",
        m.name,
        p.bisected_pairs(),
        p.p_bisected_pairs(),
        p.q_bisected_pairs(),
        p.orthogonal_pairs(),
        p.centroids_coincide.holds(),
        p.b_parallel_axis.holds()
    )
}

#[test]
fn c04_c05_type1_properties() {
    let sys = constraints::derive(QMal).unwrap();
    let (m, _) = motions::type_1(&sys, Axis::X).unwrap();
    let p = properties(&m);
    assert_eq!(p.bisected_pairs(), ["P1P4|Q2Q3", "P2P3|Q1Q4"]);
    assert!(p.orthogonal_pairs().is_empty());
    assert!(p.pairs.iter().all(|pp| pp.orthogonal.witness.is_some()), "non-orthogonality witnessed");
    assert!(p.centroids_coincide.holds());
}

#[test]
fn c06_type2_properties() {
    let sys = constraints::derive(QMal).unwrap();
    let (m, _) = motions::type_2(&sys, Plane::Xy, 1).unwrap();
    let p = properties(&m);
    assert_eq!(p.orthogonal_pairs(), ["P1P2|Q3Q4", "P3P4|Q1Q2"]);
    assert!(p.bisected_pairs().is_empty());
    assert_eq!(p.q_bisected_pairs(), ["P1P2|Q3Q4"], "Q3Q4 stays bisected");
    assert_eq!(p.p_bisected_pairs(), ["P3P4|Q1Q2"], "P3P4 stays bisected");
    assert!(!p.centroids_coincide.holds());
    assert!(p.centroids_coincide.witness.is_some());
}

#[test]
fn c07_type3_properties() {
    let sys = constraints::derive(QMal).unwrap();
    for e in motions::body_diagonals() {
        let (m, _) = motions::type_3(&sys, e).unwrap();
        let p = properties(&m);
        assert!(p.orthogonal_pairs().is_empty() && p.p_bisected_pairs().is_empty() && p.q_bisected_pairs().is_empty());
        assert!(!p.centroids_coincide.holds());
        assert!(p.b_parallel_axis.holds(), "{e:?}");
    }
}

#[test]
fn properties_agree_across_backends() {
    let run = |k: &dyn Fn() -> Vec<String>| k();
    let mal = run(&|| {
        let sys = constraints::derive(QMal).unwrap();
        let mut v = vec![
            summary(&motions::type_i(&sys, Plane::Xy).unwrap().0),
            summary(&motions::type_1(&sys, Axis::Z).unwrap().0),
        ];
        v.push(summary(&motions::type_2(&sys, Plane::Zx, -1).unwrap().0));
        v.push(summary(&motions::type_3(&sys, [1, -1, 1]).unwrap().0));
        v
    });
    let num = run(&|| {
        let sys = constraints::derive(QNum).unwrap();
        let mut v = vec![
            summary(&motions::type_i(&sys, Plane::Xy).unwrap().0),
            summary(&motions::type_1(&sys, Axis::Z).unwrap().0),
        ];
        v.push(summary(&motions::type_2(&sys, Plane::Zx, -1).unwrap().0));
        v.push(summary(&motions::type_3(&sys, [1, -1, 1]).unwrap().0));
        v
    });
    assert_eq!(mal, num);
    for l in &mal {
        println!("{l}");
    }
}

// ---------------------------------------------------------------------
// Negative variants.

#[test]
fn negative_flipped_sign_of_b() {
    let sys = constraints::derive(QMal).unwrap();
    let (m, _) = motions::type_i(&sys, Plane::Xy).unwrap();
    for i in 0..3 {
        let mut b = m.b_num.clone();
        b[i] = m.ring.neg(&b[i]);
        let v = m.with_translation(format!("b{} flipped", i + 1), b, m.b_den.clone());
        let proof = motions::prove(&sys, &v).unwrap();
        assert!(!proof.holds());
        let w = proof.failures().next().unwrap().witness.clone().unwrap();
        assert!(w.numerator != q(0));
    }
}

#[test]
fn negative_perturbed_coefficient_of_b() {
    let sys = constraints::derive(QNum).unwrap();
    let (m, _) = motions::type_i(&sys, Plane::Xy).unwrap();
    let mut b = m.b_num.clone();
    // -4*w*x*y -> -5*w*x*y.
    b[2] = m.ring.scale(&b[2], &m.ring.coeff().from_ratio(5, 4).unwrap());
    let proof = motions::prove(&sys, &m.with_translation("b3 perturbed", b, m.b_den.clone())).unwrap();
    assert!(!proof.holds());
    assert!(proof.failures().all(|f| f.witness.is_some()));
}

#[test]
fn negative_swapped_q_labels_break_the_motion() {
    let sys = constraints::derive(QMal).unwrap();
    let (m, _) = motions::type_i(&sys, Plane::Xy).unwrap();
    // The closed form applied with the labels Q1 and Q2 exchanged.
    let (mut pts, den) = m.moved();
    pts.swap(0, 1);
    let res = constraints::residuals(&sys, &m.ring, &pts, &den, None).unwrap();
    let failing: Vec<_> = res.iter().enumerate().filter(|(_, p)| !p.is_zero()).map(|(i, _)| i).collect();
    assert!(!failing.is_empty() && failing.iter().all(|&i| i < 6), "only coplanarity fails: {failing:?}");
    let w = tetrapair::mechanism::find_witness(&m.ring, &res[failing[0]], &den).unwrap();
    assert!(w.numerator != q(0) && w.denominator != q(0));
}

// ---------------------------------------------------------------------
// Timing of the whole set of proofs (both backends report the same text).

#[test]
fn all_proofs_timed() {
    let start = Instant::now();
    let sys = constraints::derive(QMal).unwrap();
    let mut n = 0;
    for plane in Plane::ALL {
        assert!(motions::prove(&sys, &motions::type_i(&sys, plane).unwrap().0).unwrap().holds());
        n += 1;
        for sign in [1, -1] {
            assert!(motions::prove(&sys, &motions::type_2(&sys, plane, sign).unwrap().0).unwrap().holds());
            n += 1;
        }
    }
    for axis in Axis::ALL {
        assert!(motions::prove(&sys, &motions::type_1(&sys, axis).unwrap().0).unwrap().holds());
        n += 1;
    }
    for e in motions::body_diagonals() {
        assert!(motions::prove(&sys, &motions::type_3(&sys, e).unwrap().0).unwrap().holds());
        n += 1;
    }
    println!("{n} motion families derived and proved in {:?}", start.elapsed());
}

// ---------------------------------------------------------------------
// Laws: at random rational parameters, the moved vertices evaluated
// pointwise satisfy the twelve conditions evaluated pointwise (evaluation
// agrees with the symbolic substitution), on both backends.

use proptest::prelude::*;

fn pointwise<Q: RationalField>(k: Q, w: i64, x: i64, y: i64) -> Vec<String> {
    let sys = constraints::derive(k.clone()).unwrap();
    let (m, _) = motions::type_i(&sys, Plane::Xy).unwrap();
    let pt = [k.from_i64(w), k.from_i64(x), k.from_i64(y)];
    let (pts, den) = m.moved();
    let d = m.ring.eval(&den, &pt).unwrap();
    let coords: Vec<Q::Elem> =
        pts.iter().flat_map(|v| v.iter().map(|c| k.div(&m.ring.eval(c, &pt).unwrap(), &d).unwrap())).collect();
    sys.all().map(|c| k.fmt_elem(&sys.ring.eval(&c.poly, &coords).unwrap())).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    #[test]
    fn type_i_pointwise(w in 1i64..50, x in -50i64..50, y in -50i64..50) {
        let a = pointwise(QMal, w, x, y);
        prop_assert_eq!(&a, &pointwise(QNum, w, x, y));
        prop_assert!(a.iter().all(|v| v == "0"), "{:?}", a);
    }
}

// ---------------------------------------------------------------------
// Any mechanism of two rigid frames (issue #23): the value, its
// derivation, and the one pipeline over Q.

mod any_mechanism {
    use malachite_q::Rational;
    use tetrapair::field::{QMal, QNum, RationalField, Ring};
    use tetrapair::mechanism::boxed::{analyse_mechanism, proofs::residuals_on};
    use tetrapair::mechanism::constraints;
    use tetrapair::mechanism::linkage::{Defect, RatPoint};
    use tetrapair::mechanism::manifold::ManifoldBudget;
    use tetrapair::mechanism::Mechanism;

    fn r(n: i64, d: i64) -> Rational {
        Rational::from_signeds(n, d)
    }

    /// Both frames of `m` placed by the rotation of the quaternion `s` and
    /// the translation `d` (exact rationals).
    fn placed(m: &Mechanism, s: [i64; 4], d: [Rational; 3]) -> Mechanism {
        let [w, x, y, z] = s;
        let n2 = w * w + x * x + y * y + z * z;
        let rm = [
            [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z],
        ];
        let mv = |v: &RatPoint| -> RatPoint {
            std::array::from_fn(|i| (0..3).map(|j| r(rm[i][j], n2) * &v[j]).sum::<Rational>() + &d[i])
        };
        let p = (1..=m.p_count()).map(|i| mv(m.p(i))).collect();
        let q = (1..=m.q_count()).map(|i| mv(m.q(i))).collect();
        Mechanism::new(p, q, m.edge_pairs().to_vec()).expect("a placement keeps every pair coplanar")
    }

    fn rotated_cube() -> Mechanism {
        placed(&Mechanism::cube(), [1, 2, 2, 0], [r(1, 2), r(-3, 1), r(2, 3)])
    }

    #[test]
    fn the_derivation_reads_the_value() {
        fn at<Q: RationalField>(k: Q) {
            let m = rotated_cube();
            assert!(m.is_valid() && !m.is_box());
            let sys = constraints::derive_for(&m, k.clone()).unwrap();
            assert_eq!((sys.coplanarity.len(), sys.lengths.len()), (6, 6));
            assert!(constraints::check_basic_position(&sys).unwrap().holds());
            // A wrong start point (Q1 and Q2 swapped) fails.
            let kk = sys.ring.coeff();
            let pt: Vec<Q::Elem> = [2, 1, 3, 4]
                .iter()
                .flat_map(|&i| m.q(i).iter().map(|c| kk.from_rational(c)).collect::<Vec<_>>())
                .collect();
            assert!(!constraints::check_point(&sys, &pt).unwrap().holds());
            // Five pairs: five coplanarity conditions, the six lengths.
            let five = Mechanism::cube().with_pairs(&[0, 1, 2, 3, 4]).unwrap();
            let sys5 = constraints::derive_for(&five, k).unwrap();
            assert_eq!((sys5.coplanarity.len(), sys5.lengths.len()), (5, 6));
        }
        at(QMal);
        at(QNum);
    }

    #[test]
    fn a_placed_cube_has_the_cube_s_components_proved() {
        let budget = ManifoldBudget::default();
        let cube = analyse_mechanism(&Mechanism::cube(), QMal, &budget).unwrap();
        let m = rotated_cube();
        let an = analyse_mechanism(&m, QMal, &budget).unwrap();
        assert!(an.spec.is_none());
        assert!(an.proved(), "every component proved, every prime certified");
        let shapes = |a: &tetrapair::mechanism::boxed::BoxAnalysis<QMal>| {
            let mut s: Vec<_> = a.components.iter().map(|c| c.shape.clone()).collect();
            s.sort();
            s
        };
        assert_eq!(an.components.len(), 10);
        assert_eq!(shapes(&an), shapes(&cube));
        // The same on num, byte for byte.
        let num = analyse_mechanism(&m, QNum, &budget).unwrap();
        let texts = |rs: Vec<Vec<String>>| rs;
        assert_eq!(
            texts(an.components.iter().map(|c| c.rotations.clone()).collect()),
            texts(num.components.iter().map(|c| c.rotations.clone()).collect())
        );
        // Negative control: a wrong translation (first coordinate negated)
        // on a component with a unique translation is rejected.
        let c = an.components.iter().find(|c| c.translation_dimension == 0).unwrap();
        let p = &c.proof;
        let mut num_bad = p.num.clone();
        num_bad[0] = p.chart.ring.neg(&num_bad[0]);
        assert!(residuals_on(&p.chart, &p.num, &p.den).unwrap().iter().all(|(_, f)| f.is_zero()));
        assert!(residuals_on(&p.chart, &num_bad, &p.den).unwrap().iter().any(|(_, f)| !f.is_zero()));
    }

    #[test]
    fn parallelepipeds_and_their_defects() {
        let pt = |v: [i64; 3]| -> RatPoint { v.map(Rational::from) };
        let b = Mechanism::parallelepiped(&pt([2, 0, 0]), &pt([0, 2, 0]), &pt([0, 0, 2])).unwrap();
        assert_eq!(b, Mechanism::cube());
        let prism = Mechanism::parallelepiped(&pt([2, 0, 0]), &pt([0, 2, 0]), &pt([1, 0, 2])).unwrap();
        assert!(prism.is_valid() && !prism.is_box());
        assert_eq!(prism.edge_pairs().len(), 6);
        let flat = Mechanism::parallelepiped(&pt([1, 0, 0]), &pt([0, 1, 0]), &pt([1, -1, 0]));
        assert_eq!(flat, Err(vec![Defect::FlatParallelepiped]));
    }
}
