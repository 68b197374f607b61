//! The topology graph (every edge checked exactly, negative controls), the
//! complete real motions, the exact root comparison they rest on, the
//! physical range about an axis, and the actuator parameters of claim C21
//! (known answers, a law, and malachite against num).

use proptest::prelude::*;
use std::cmp::Ordering;
use std::sync::OnceLock;
use tetrapair::field::biquad::Biquad;
use tetrapair::field::real::real_roots;
use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::actuation::{actuators, edges_meet_at_bp, parameters, rate_matrix};
use tetrapair::mechanism::constraints;
use tetrapair::mechanism::frames::{vertex, Frame};
use tetrapair::mechanism::labels::{Axis, PoseId, Target, Turn};
use tetrapair::mechanism::motions::MotionKind;
use tetrapair::mechanism::poses::catalog::{self, Catalog};
use tetrapair::mechanism::range::range;
use tetrapair::mechanism::topology::{self, eval::cmp_root, full, EdgeSpec};
use tetrapair::proof::families::topology::topology_data;
use tetrapair::proof::Verdict;

fn cat() -> &'static Catalog<QMal> {
    static C: OnceLock<Catalog<QMal>> = OnceLock::new();
    C.get_or_init(|| catalog::catalog(QMal).unwrap())
}

#[test]
fn every_edge_of_the_graph_checks_exactly() {
    let sys = constraints::derive(QMal).unwrap();
    let (g, _) = topology::graph(&sys, cat()).unwrap();
    assert!(g.all_checked(), "{:?}", g.edges.iter().find(|e| !e.checked));
    // 61 catalog poses and 12 translated CBPs; 3·5 type 1, 12 type 2, 16
    // type 3, 12 translations and 24 type 2 from the CBPs.
    assert_eq!(g.nodes.len(), cat().distinct().count() + 12);
    assert_eq!(g.edges.len(), 15 + 12 + 16 + 12 + 24);
    assert_eq!(g.components().len(), 1);
    let broken: Vec<_> = g.edges.iter().filter(|e| !e.continuous).map(|e| (e.from.as_str(), e.to.as_str())).collect();
    assert_eq!(broken.len(), 8);
    assert!(broken.iter().all(|(a, b)| a.starts_with("TF") && b.starts_with("RBP")));
}

#[test]
fn a_wrong_angle_or_a_wrong_target_is_rejected_with_the_differing_vertex() {
    let sys = constraints::derive(QMal).unwrap();
    let (g, fams) = topology::graph(&sys, cat()).unwrap();
    let f = &cat().field;
    let bp = (f.int(1), f.int(0));
    // Type 3 about (1,1,1) at 60 deg reaches TF (1,1,1), not TF (1,1,-1).
    let wrong_target = EdgeSpec {
        family: &fams.type3[0],
        from: PoseId::BP,
        from_param: bp.clone(),
        to: PoseId::from_bp(Target::Tf([1, 1, -1])),
        param: (f.int(1), f.ratio(1, 3)),
    };
    let e = topology::check_edge(cat(), &g.extra, &wrong_target).unwrap();
    assert!(!e.checked);
    let (what, got, want) = e.mismatch.unwrap();
    assert!(what.starts_with('Q') && got != want);
    // Type 1 about x at 45 deg is no CP.
    let t45 = f.k().sub(&f.sqrt_int(2).unwrap(), &f.int(1));
    let wrong_angle = EdgeSpec {
        family: &fams.type1[0],
        from: PoseId::BP,
        from_param: bp.clone(),
        to: PoseId::from_bp(Target::Cp(Axis::X, Turn::Plus)),
        param: (f.int(1), t45),
    };
    assert!(!topology::check_edge(cat(), &g.extra, &wrong_angle).unwrap().checked);
    // The right edge checks.
    let right = EdgeSpec {
        family: &fams.type1[0],
        from: PoseId::BP,
        from_param: bp,
        to: PoseId::from_bp(Target::Cp(Axis::X, Turn::Plus)),
        param: (f.int(1), f.int(1)),
    };
    assert!(topology::check_edge(cat(), &g.extra, &right).unwrap().checked);
    // An unknown pose is an error, not a pass.
    let unknown = EdgeSpec {
        family: &fams.type1[0],
        from: PoseId::BP,
        from_param: (f.int(1), f.int(0)),
        to: PoseId::other("XX"),
        param: (f.int(1), f.int(1)),
    };
    assert!(topology::check_edge(cat(), &g.extra, &unknown).is_err());
}

#[test]
fn complete_motions_type_3_breaks_at_90_degrees_and_rbp_is_cut_off() {
    let sys = constraints::derive(QMal).unwrap();
    let (g, fams) = topology::graph(&sys, cat()).unwrap();
    let circles = full::circles(cat(), &g.extra, &fams).unwrap();
    assert_eq!(circles.len(), 3 + 6 + 4 + 12);
    let t3 = circles.iter().find(|c| c.label == "type3 about (1,1,1) from BP").unwrap();
    assert_eq!(t3.poles_deg, vec![-90.0, 90.0]);
    assert_eq!(t3.branches, 2);
    let branch = |n: &str| t3.poses.iter().find(|p| p.name == n).unwrap().branch;
    assert_eq!(branch("BP"), branch("TF (1,1,1)"));
    assert_eq!(branch("RBP (1,1,1)"), branch("RBP (-1,-1,-1)"));
    assert_ne!(branch("BP"), branch("RBP (1,1,1)"));
    let t1 = circles.iter().find(|c| c.label == "type1 about (1,0,0) from BP").unwrap();
    assert!(t1.poles_deg.is_empty() && !t1.pole_at_180 && t1.poses.len() == 4);
    let t2 = circles.iter().find(|c| c.label == "type2 about (1,1,0) from BP").unwrap();
    assert!(t2.pole_at_180 && t2.branches == 1);
    let names: Vec<String> = g.nodes.iter().map(|n| n.name.clone()).collect();
    let real = full::real_components(&names, &circles);
    assert_eq!(real.len(), 5);
    assert!(real[1..].iter().all(|c| c.len() == 2 && c.iter().all(|n| n.starts_with("RBP"))));
}

#[test]
fn the_family_data_and_checks() {
    let (_, data, checks) = topology_data(cat()).unwrap();
    let json = serde_json::to_value(&data).unwrap();
    assert!(checks.iter().all(|o| o.checked()));
    let neg = checks.last().unwrap();
    assert!(neg.statement().starts_with("negative control") && neg.witness().is_some());
    for key in ["nodes", "edges", "components", "circles", "real_components", "absent"] {
        assert!(json.get(key).is_some(), "{key}");
    }
    let e = &json["edges"][0];
    for key in ["from", "to", "motion", "axis", "angle_deg", "checked"] {
        assert!(e.get(key).is_some(), "{key}");
    }
}

#[test]
fn root_comparison_known_answers() {
    let f = Biquad::standard(QMal).unwrap();
    let q = QMal;
    // x^2 - 3: roots -sqrt(3), sqrt(3).
    let roots = real_roots(&q, &[q.from_i64(-3), q.zero(), q.one()]).unwrap();
    let s3 = f.sqrt_int(3).unwrap();
    assert_eq!(cmp_root(&f, &roots[1], &s3), Ordering::Equal);
    assert_eq!(cmp_root(&f, &roots[0], &f.k().neg(&s3)), Ordering::Equal);
    assert_eq!(cmp_root(&f, &roots[1], &f.int(2)), Ordering::Less);
    assert_eq!(cmp_root(&f, &roots[1], &f.sqrt_int(2).unwrap()), Ordering::Greater);
    // sqrt(2) + 1/3 > sqrt(3) (1.7475 > 1.7320).
    let x = f.k().add(&f.sqrt_int(2).unwrap(), &f.ratio(1, 3));
    assert_eq!(cmp_root(&f, &roots[1], &x), Ordering::Less);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The interval comparison of a root with x = a + b·sqrt(2) agrees
    /// with the exact order in the number field.
    #[test]
    fn root_comparison_agrees_with_the_field_order(a in -40i64..40, b in -20i64..20, d in 1i64..9) {
        let f = Biquad::standard(QMal).unwrap();
        let q = QMal;
        let roots = real_roots(&q, &[q.from_i64(-3), q.zero(), q.one()]).unwrap();
        let x = f.k().add(&f.ratio(a, d), &f.k().mul(&f.ratio(b, d), &f.sqrt_int(2).unwrap()));
        let s3 = f.sqrt_int(3).unwrap();
        prop_assert_eq!(cmp_root(&f, &roots[1], &x), f.cmp(&s3, &x));
        prop_assert_eq!(cmp_root(&f, &roots[0], &x), f.cmp(&f.k().neg(&s3), &x));
    }
}

#[test]
fn physical_range_known_answers() {
    let sys = constraints::derive(QMal).unwrap();
    let ax = |s: [&str; 3]| s.map(String::from);
    let r = range(&sys, &ax(["1", "0", "0"])).unwrap();
    assert_eq!((r.family, r.tan_half.as_str(), r.ends_at.kind.name()), (MotionKind::Type1, "1", "CP"));
    assert_eq!(r.ends_at.coincident.len(), 4);
    let r = range(&sys, &ax(["1", "1", "0"])).unwrap();
    assert_eq!(
        (r.family, r.tan_half.as_str(), r.ends_at.kind.name()),
        (MotionKind::Type2, "1/2*sqrt(6) - 1/2*sqrt(2)", "TV")
    );
    assert_eq!(r.ends_at.coincident, vec!["Q2=P1"]);
    let r = range(&sys, &ax(["0", "1", "2"])).unwrap();
    assert_eq!((r.family, r.tan_half.as_str()), (MotionKind::TypeI, "1/4*sqrt(5)"));
    assert_eq!((r.physical_just_inside, r.not_physical_just_outside), (Some(true), Some(true)));
    let r = range(&sys, &ax(["1", "1", "1"])).unwrap();
    assert_eq!((r.family, r.tan_half.as_str(), r.ends_at.kind.name()), (MotionKind::Type3, "1/3*sqrt(3)", "TF"));
    assert_eq!(r.ends_at.coincident.len(), 3);
    assert!((r.theta_max_deg - 60.0).abs() < 1e-9);
    // Decimals are exact rationals.
    let r = range(&sys, &ax(["0.5", "0.5", "0"])).unwrap();
    assert_eq!(r.tan_half, "1/2*sqrt(6) - 1/2*sqrt(2)");
    for bad in [["1", "2", "3"], ["abc", "0", "0"], ["0", "0", "0"]] {
        assert!(range(&sys, &ax(bad)).is_err(), "{bad:?}");
    }
}

/// The actuator parameters at BP, over a rational backend, as text.
fn bp_text<Q: RationalField>(q: Q) -> String {
    let pts: [[Q::Elem; 3]; 4] = std::array::from_fn(|i| vertex(Frame::Q, i + 1).map(|c| q.from_i64(c)));
    let one = q.one();
    let params = parameters(&q, &pts, &one);
    let l = rate_matrix(&q, &pts, &one).unwrap();
    let mut s = String::new();
    for (a, b) in &params {
        s.push_str(&format!("{} ", q.fmt_elem(&q.div(a, b).unwrap())));
    }
    s.push_str(&l.to_text(&q));
    s
}

#[test]
fn actuator_parameters_at_bp_are_one_half_and_backends_agree() {
    let t = bp_text(QMal);
    assert!(t.starts_with(&"1/2 ".repeat(12)), "{t}");
    assert_eq!(t, bp_text(QNum));
}

#[test]
fn edges_meet_exactly_when_they_share_a_vertex_or_are_paired() {
    let acts = actuators();
    let meets = |a: usize, b: usize| edges_meet_at_bp(&acts[a], &acts[b]);
    // Every P edge meets four other P edges (sharing a vertex), its pair's Q edge, itself.
    for (a, act) in acts.iter().enumerate() {
        let n = (0..12).filter(|&b| b != a && meets(a, b)).count();
        assert_eq!(n, 5, "{}", act.name());
    }
}

#[test]
fn c21_is_decided_with_every_obligation_checked() {
    let c = tetrapair::proof::families::actuation::c21(&tetrapair::proof::families::actuation::Input::paper()).unwrap();
    assert_eq!(c.verdict(), Verdict::Proved);
    assert!(c.all_checked());
    let negatives: Vec<_> = c.obligations().iter().filter(|o| o.statement().contains("negative control")).collect();
    assert!(negatives.len() >= 3);
    assert!(negatives.iter().all(|o| o.witness().is_some()));
    assert!(c.finding().contains("Definitions"));
}

/// The mirrored family (t -> -t) against the family about -a derived from
/// scratch: the same moved vertices at sample parameters (fast vs naive).
#[test]
fn mirrored_families_agree_with_derived_ones() {
    use tetrapair::mechanism::motions::MotionKind;
    use tetrapair::mechanism::topology::{eval::vertices_at, MotionFamily};
    let sys = constraints::derive(QMal).unwrap();
    let f = &cat().field;
    let pairs = [
        (MotionFamily::type_3(&sys, [1, 1, 1]).unwrap(), MotionFamily::type_3(&sys, [-1, -1, -1]).unwrap()),
        (
            MotionFamily::from_cbp(&sys, MotionKind::Type2, [1, 1, 0], Axis::X).unwrap(),
            MotionFamily::from_cbp(&sys, MotionKind::Type2, [-1, -1, 0], Axis::X).unwrap(),
        ),
    ];
    for (fam, derived) in pairs {
        let mirror = fam.mirror().unwrap();
        assert_eq!(mirror.axis, derived.axis);
        for (w, t) in [(1, 2), (2, 1), (3, -1), (1, 5)] {
            let p = mirror.point(f, &f.int(w), &f.ratio(t, 3)).unwrap();
            let a = vertices_at(f, &mirror.motion, &p).unwrap();
            let b = vertices_at(f, &derived.motion, &p).unwrap();
            assert_eq!(a, b, "{} at ({w}, {t}/3)", derived.label());
        }
    }
}
