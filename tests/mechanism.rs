//! The mechanism library: derivation of the constraint system (C01, C02),
//! exact rotations (C08, C09), closed-form motions and derived translations
//! (C10, C11, C12), motion properties (C04–C07) and the negative variants,
//! on both rational backends.

use std::time::Instant;
use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::constraints::{self, Comparison};
use tetrapair::mechanism::frames::{edge_pairs, vertex, Frame};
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
        // Every vertex is a cube corner; P has an even number of minus signs... or odd.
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
            Comparison::Proportional { factor } => format!("{} ~ {} factor {}", m.label, m.derived.clone().unwrap(), sys.ring.coeff().fmt_elem(factor)),
            Comparison::Differs { difference } => format!("{} differs: {}", m.label, sys.ring.fmt_elem(difference)),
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
        let (neq, nunk, checks) = constraints::check_basic_position(&sys).unwrap();
        assert_eq!((neq, nunk), (12, 12));
        assert!(checks.iter().all(|c| c.holds()), "{checks:?}");
    }
    let sys = constraints::derive(QNum).unwrap();
    assert!(constraints::check_basic_position(&sys).unwrap().2.iter().all(|c| c.holds()));
}

#[test]
fn negative_swapped_q_labels_fail_at_bp() {
    let (sys, point) = constraints::derive_with_q_labels(QMal, [2, 1, 3, 4]).unwrap();
    let vals: Vec<_> = sys.all().map(|c| sys.ring.eval(&c.poly, &point).unwrap()).collect();
    let bad: Vec<_> = sys.all().zip(&vals).filter(|(_, v)| **v != q(0)).map(|(c, v)| format!("{}={}", c.name, v)).collect();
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
    let (xy, _) = motions::type_i(&sys, "xy").unwrap();
    let mut planes = Vec::new();
    for k in 1..=3 {
        let m = motions::conjugate(&xy, k);
        assert!(motions::prove(&sys, &m).unwrap().holds(), "T{k}");
        planes.push(motions::plane_of(&m.ring, &m.rotation).unwrap());
    }
    assert_eq!(planes, ["yz", "zx", "xy"]);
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
    for plane in ["xy", "yz", "zx"] {
        let (m, t) = motions::type_i(&sys, plane).unwrap();
        assert!(t.consistent() && t.lowest_terms, "{plane}");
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
