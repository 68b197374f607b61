//! The generic physical range (issue #12 §4, `mechanism::boxed::range`):
//! on the cube it agrees with the cube's closed-form range
//! (`mechanism::range`, claim C18) on coordinate, in-plane, face-diagonal
//! and body-diagonal axes, on both rational backends; negative controls (a
//! wrong translation is rejected, an axis off the component is rejected);
//! a non-cube box.

use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::boxed::range::{box_range, motion_along, range_along, Rejection};
use tetrapair::mechanism::boxed::{self, BoxSpec};
use tetrapair::mechanism::constraints;
use tetrapair::mechanism::manifold::ManifoldBudget;
use tetrapair::mechanism::range::{range, EndKind};

fn analyse<Q: RationalField>(text: &str, q: Q) -> boxed::BoxAnalysis<Q> {
    boxed::analyse(&BoxSpec::parse(text).unwrap(), q, &ManifoldBudget::default()).unwrap()
}

fn axis(a: &str) -> [String; 3] {
    let v: Vec<String> = a.split(',').map(|s| s.trim().to_string()).collect();
    v.try_into().unwrap()
}

const AXES: [&str; 9] =
    ["0, 0, 1", "1, 0, 0", "0, -2, 0", "1, 2, 0", "0, 1, 3", "-3, 0, 1", "1, 1, 0", "1, 1, 1", "1, -1, 1"];

/// The cube's kinds that the generic engine names by what meets: TV is the
/// type 2 name of a single vertex coincidence.
fn generic_kind(kind: EndKind) -> EndKind {
    match kind {
        EndKind::Tv => EndKind::VertexCoincidence,
        k => k,
    }
}

fn agrees_on_cube<Q: RationalField>(q: Q) {
    let an = analyse("2, 2, 2", q.clone());
    let sys = constraints::derive(q).unwrap();
    for a in AXES {
        let cube = range(&sys, &axis(a)).unwrap();
        let generic = box_range(&an, &axis(a)).unwrap();
        assert_eq!(generic.range.tan_half, cube.tan_half, "{a}");
        assert_eq!(generic.range.ends_at.coincident, cube.ends_at.coincident, "{a}");
        assert_eq!(generic.range.ends_at.kind, generic_kind(cube.ends_at.kind), "{a}");
        assert!((generic.range.theta_max_deg - cube.theta_max_deg).abs() < 1e-9, "{a}");
        assert_eq!(generic.range.physical_just_inside, Some(true), "{a}");
        assert_eq!(generic.range.not_physical_just_outside, Some(true), "{a}");
        assert!(generic.range.end_pose_exact, "{a}");
        assert!(generic.alternatives.is_empty(), "{a}");
    }
}

#[test]
fn cube_range_agrees_with_the_closed_forms_malachite() {
    agrees_on_cube(QMal);
}

#[test]
fn cube_range_agrees_with_the_closed_forms_num() {
    agrees_on_cube(QNum);
}

#[test]
fn cube_families_are_the_components() {
    let an = analyse("2, 2, 2", QMal);
    let f = |a: &str| box_range(&an, &axis(a)).unwrap().range.family;
    assert_eq!(f("0, 0, 1"), "type I yz = type I zx");
    assert_eq!(f("1, 2, 0"), "type I xy");
    assert_eq!(f("1, 1, 1"), "type 3 e=(1,1,1)");
}

#[test]
fn wrong_translation_is_rejected_and_moves_the_end() {
    let an = analyse("2, 2, 2", QMal);
    let k = QMal;
    let i = an.components.iter().position(|c| c.name == "type I xy").unwrap();
    let prime = &an.analysis.cases.components[i].piece.prime;
    let p = &an.components[i].proof;
    let a = [k.from_i64(1), k.from_i64(2), k.from_i64(0)];
    // The derived translation is a motion, and ends where the cube's does.
    let good =
        motion_along(&an.system, (&an.model.ring, &prime.basis), (&p.chart.ring, &p.num, &p.den), &a).unwrap().unwrap();
    let end = range_along(&an.system, &good).unwrap().unwrap().end.unwrap();
    assert_eq!(end.coincident, vec![(2, 1)]);
    // Twice the translation: rejected, a coplanarity condition fails.
    let r = &p.chart.ring;
    let doubled = p.num.clone().map(|n| r.scale(&n, &k.from_i64(2)));
    let bad = motion_along(&an.system, (&an.model.ring, &prime.basis), (r, &doubled, &p.den), &a).unwrap();
    match bad {
        Err(Rejection::ConditionFails { condition, residual }) => {
            assert!(condition.contains('|'), "{condition}");
            assert_ne!(residual, "0");
        }
        other => panic!("a doubled translation must be rejected, got {other:?}"),
    }
    // The zero translation with the same rotations: rejected too.
    let zero = p.num.clone().map(|_| tetrapair::poly::Poly::zero());
    let bad = motion_along(&an.system, (&an.model.ring, &prime.basis), (r, &zero, &p.den), &a).unwrap();
    assert!(matches!(bad, Err(Rejection::ConditionFails { .. })), "{bad:?}");
    // An axis off the plane z = 0 is not on the component.
    let off = [k.from_i64(1), k.from_i64(2), k.from_i64(1)];
    let bad = motion_along(&an.system, (&an.model.ring, &prime.basis), (r, &p.num, &p.den), &off).unwrap();
    assert!(matches!(bad, Err(Rejection::NotOnComponent { .. })), "{bad:?}");
}

#[test]
fn non_cube_box_ranges() {
    let an = analyse("2, 3, 4", QMal);
    for a in ["0, 0, 1", "1, 0, 0", "1, 2, 0", "0, 1, 1", "1, 1, 0"] {
        let r = box_range(&an, &axis(a)).unwrap();
        assert!(r.range.theta_max_deg > 0.0 && r.range.theta_max_deg <= 180.0, "{a}: {r:?}");
        assert_eq!(r.range.physical_just_inside, Some(true), "{a}");
        assert_eq!(r.range.not_physical_just_outside, Some(true), "{a}");
    }
    // The body diagonal is on no component through BP of this box.
    let e = box_range(&an, &axis("1, 1, 1")).unwrap_err().to_string();
    assert!(e.contains("type I yz") && e.contains("no component through BP"), "{e}");
}

/// The cube's catalog through the box path: every BP, CBP, CP, TV and TF
/// pose of `poses::catalog` reached from BP is in the box catalog with the
/// same quaternion (up to scale: q/w, or q itself at a half-turn), the
/// same b, the same coincidences and the same physicality; and every box
/// pose is one of them.
#[test]
fn cube_catalog_agrees_with_the_cube_classes() {
    use tetrapair::field::Field;
    use tetrapair::mechanism::boxed::poses::box_catalog;
    use tetrapair::mechanism::poses::catalog::catalog;
    use tetrapair::mechanism::poses::PoseClass;
    let an = analyse("2, 2, 2", QMal);
    let boxc = box_catalog(&an).unwrap();
    let cube = catalog(QMal).unwrap();
    let f = &cube.field;
    let sys = constraints::derive(QMal).unwrap();
    let mut matched = 0;
    for e in cube.distinct() {
        let p = &e.pose;
        let class = p.class;
        if !matches!(class, PoseClass::Bp | PoseClass::Cbp | PoseClass::Cp | PoseClass::Tv | PoseClass::Tf)
            || p.origin != tetrapair::mechanism::labels::Origin::Bp
        {
            continue;
        }
        // q normalised by w (w ≠ 0), else as built.
        let w = &p.quaternion[0];
        let qn: Vec<String> = if f.is_zero(w) {
            p.quaternion.iter().map(|x| f.text(x)).collect()
        } else {
            p.quaternion.iter().map(|x| f.text(&f.div(x, w).unwrap())).collect()
        };
        let b: Vec<String> = p.b.iter().map(|x| f.text(x)).collect();
        let a = p.analyse(f, &sys);
        let hit = boxc.poses.iter().find(|bp| bp.quaternion.as_ref() == Some(&qn) && bp.b.as_ref() == Some(&b));
        let bp = hit.unwrap_or_else(|| panic!("{} (q/w = {qn:?}, b = {b:?}) is not in the box catalog", p.name));
        assert_eq!(bp.coincident, a.coincident_names(), "{}", p.name);
        assert_eq!(bp.physical, Some(a.physical()), "{}", p.name);
        assert_eq!(bp.constraints_satisfied, Some(true), "{}", p.name);
        let want = match class {
            PoseClass::Bp => "BP",
            PoseClass::Cbp => "half-turn",
            _ => "range end",
        };
        assert_eq!(bp.class, want, "{}", p.name);
        let kind = match class {
            PoseClass::Cp => "CP",
            PoseClass::Tf => "TF",
            PoseClass::Tv => "vertex coincidence",
            _ => "",
        };
        assert_eq!(bp.kind, kind, "{}", p.name);
        matched += 1;
    }
    // BP, 3 CBP, 6 CP, 12 TV, 8 TF: all 30, and nothing else.
    assert_eq!(matched, 30);
    assert_eq!(boxc.poses.len(), 30);
    assert!(boxc.not_fixed_axis.is_empty());
}

#[test]
fn box_catalog_of_a_non_cube_box() {
    use tetrapair::mechanism::boxed::poses::box_catalog;
    let an = analyse("2, 3, 4", QMal);
    let c = box_catalog(&an).unwrap();
    assert_eq!(c.poses[0].name, "BP");
    assert_eq!(c.poses[0].physical, Some(true));
    let half: Vec<&str> = c.poses.iter().filter(|p| p.class == "half-turn").map(|p| p.name.as_str()).collect();
    assert_eq!(half, ["half-turn z", "half-turn y", "half-turn x"]);
    for p in c.poses.iter().filter(|p| p.class == "half-turn") {
        assert_eq!(p.translation_dimension, 2);
        assert_eq!(p.constraints_satisfied, Some(true), "{}", p.name);
    }
    // Every range end is on a plane through BP, built exactly, physical,
    // with a contact at a segment end; no CP (no rotation maps this box's
    // frames onto each other) and no TF (no type 3 line).
    let ends: Vec<_> = c.poses.iter().filter(|p| p.class == "range end").collect();
    assert!(ends.len() >= 12, "{}", ends.len());
    for p in &ends {
        assert!(p.component.starts_with("type I "), "{}", p.component);
        assert_eq!(p.physical, Some(true), "{}", p.name);
        assert_eq!(p.constraints_satisfied, Some(true), "{}", p.name);
        assert!(!p.at_endpoint.is_empty(), "{}", p.name);
        assert!(p.kind != "CP" && p.kind != "TF", "{}", p.name);
    }
    // About z the rectangle 2 x 3 turns until Q3 reaches P2 (tan = 2/3).
    let z = ends.iter().find(|p| p.axis.as_deref() == Some(&["0".to_string(), "0".into(), "1".into()][..])).unwrap();
    assert_eq!(z.tan_half.as_deref(), Some("2/3"));
    assert_eq!(z.coincident, ["Q3=P2", "Q4=P1"]);
}

#[test]
fn box_report_markdown_snapshot_and_formats() {
    use tetrapair::report::boxed::{build, html, json, markdown};
    let an = analyse("2, 3, 4", QMal);
    let cube = analyse("2, 2, 2", QMal);
    let r = build(&an, &cube).unwrap();
    assert_eq!(r.verdict, "proved");
    assert_eq!(r.components_only_on_cube.as_ref().map(Vec::len), Some(4), "{:?}", r.components_only_on_cube);
    // The box's curve of rotations on two quadrics (real at 2 × 3 × 4),
    // which the cube does not have.
    assert_eq!(r.components_only_on_box.as_ref().map(Vec::len), Some(1), "{:?}", r.components_only_on_box);
    let md = markdown(&r);
    assert_snap!("box_report_2x3x4_md", md);
    let v: serde_json::Value = serde_json::from_str(&json(&r)).unwrap();
    assert_eq!(v["box"], serde_json::json!(["2", "3", "4"]));
    assert_eq!(v["components"][2]["translation"], "b = (-26*x*y^2, 26*x^2*y, -26*w*x*y) / (3*w^3 + 3*w*x^2 + 3*w*y^2)");
    assert!(v["components"][2]["translation_latex"].as_str().unwrap().starts_with("b = \\frac{1}{3 w^{3}"));
    let h = html(&r);
    assert!(h.starts_with("<!DOCTYPE html>") && h.contains("<math") && h.ends_with("</html>\n"));
    // The cube compared with itself: every pose agrees.
    let rc = build(&cube, &cube).unwrap();
    let comparison = rc.comparison.as_ref().unwrap();
    assert!(!comparison.is_empty() && comparison.iter().all(|c| c.box_ == c.cube), "{comparison:?}");
}

/// An end whose τ has degree 3 over Q lies in no field Q(√m, √n): the
/// exact description names the minimal polynomial and an isolating
/// interval; a quadratic τ is field text.
#[test]
fn tan_half_outside_biquadratic_fields_is_described() {
    use tetrapair::field::real::real_roots;
    use tetrapair::mechanism::boxed::range::{tan_half_text, ExactEnd};
    let k = QMal;
    let end = |p: Vec<i64>| {
        let p: Vec<_> = p.into_iter().map(|c| k.from_i64(c)).collect();
        let tau = real_roots(&k, &p).unwrap().pop().unwrap();
        ExactEnd {
            tau,
            minimal_polynomial: p,
            coincident: vec![],
            q_vertices: 4,
            at_endpoint: vec![],
            parallel: vec![],
            before: (k.zero(), true),
            after: (k.one(), false),
        }
    };
    let (text, exact) = tan_half_text(&k, &end(vec![-2, 0, 0, 1]), &k.from_i64(2));
    assert!(!exact);
    assert!(text.starts_with("sqrt(2)*t, t the root of t^3 - 2 in ["), "{text}");
    // t² − 2 = 0, τ = √2, |a|² = 3: tan(θ/2) = √6.
    let (text, exact) = tan_half_text(&k, &end(vec![-2, 0, 1]), &k.from_i64(3));
    assert!(exact);
    assert_eq!(text, "sqrt(6)");
}

/// The floating-point search for physical poses on the components not
/// through BP (`mechanism::boxed::physical`, labelled a search in the
/// report): the square face's conics at 2 × 2 × 3 have physical poses, the
/// generic box's curve on two quadrics at 1 × 2 × 3 none among 2000
/// (every pair of edges still coplanar there). A control: on the type I
/// plane z = 0 (through BP) the search finds physical poses, and a wrong
/// component (a quadric off the configuration space) gives no pose at all.
#[test]
fn physical_search_on_components_not_through_bp() {
    use tetrapair::mechanism::boxed::physical::{search, FloatFrames, FloatPoly};
    use tetrapair::report::boxed::build;
    let cube = analyse("2, 2, 2", QMal);
    let rows = |text: &str| {
        let r = build(&analyse(text, QMal), &cube).unwrap();
        r.components.into_iter().filter_map(|c| c.physical_search.map(|s| (c.name, s))).collect::<Vec<_>>()
    };
    let conics = rows("2, 2, 3");
    assert_eq!(conics.len(), 2, "{conics:?}");
    assert!(conics.iter().all(|(_, s)| s.physical > 0 && s.best_margin.unwrap() > 0.0), "{conics:?}");
    let curve = rows("1, 2, 3");
    assert_eq!(curve.len(), 1, "{curve:?}");
    let s = &curve[0].1;
    assert!(s.on_component > 1000 && s.physical == 0 && s.best_margin.unwrap() < -0.5, "{s:?}");
    assert!(s.text().starts_with("floating-point search (not a proof): 0 physical of"));
    // Controls.
    let z: FloatPoly = vec![([0, 0, 0, 1], 1.0)];
    let half = FloatFrames::of_box([0.5, 1.0, 1.5]);
    let plane = search(&half, std::slice::from_ref(&z), 500, 1);
    assert!(plane.physical > 0 && plane.best_margin.unwrap() > 0.4, "{plane:?}");
    // The same box as a mechanism (its vertices and pairs, issue #23): the
    // same poses found.
    let r = malachite_q::Rational::from;
    let m = tetrapair::mechanism::Mechanism::boxed(r(1), r(2), r(3)).unwrap();
    let as_mechanism = search(&FloatFrames::of_mechanism(&m), &[z], 500, 1);
    assert_eq!((as_mechanism.on_component, as_mechanism.physical), (plane.on_component, plane.physical));
    assert_eq!(as_mechanism.best_margin, plane.best_margin);
    // The rotation q = (1, 1, 2, 3) admits no translation (C03's example).
    let line = |k: u32, c: f64| -> FloatPoly {
        let mut e = [0; 4];
        e[k as usize] = 1;
        vec![(e, 1.0), ([1, 0, 0, 0], -c)]
    };
    let none = search(&half, &[line(1, 1.0), line(2, 2.0), line(3, 3.0)], 200, 1);
    assert_eq!((none.on_component, none.physical, none.best_margin), (0, 0, None), "{none:?}");
}

/// The report of a mechanism that is not a box (issue #23 item 5): the
/// cube with five of its six pairs, its Markdown read as a snapshot (ten
/// components, each proved by eleven residuals, the catalog, no comparison
/// with the cube), and the same bytes on both backends.
#[test]
fn mechanism_report_snapshot_and_backends() {
    use tetrapair::report::boxed::{build_mechanism, json, markdown};
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/cube_five_pairs.json");
    let file = tetrapair::cli::mechanism_file::load(path).unwrap();
    let name = file.name.clone().unwrap();
    let budget = ManifoldBudget::default();
    let mal = boxed::analyse_mechanism(&file.mechanism, QMal, &budget).unwrap();
    let r = build_mechanism(&mal, &name).unwrap();
    assert_eq!(r.verdict, "proved");
    assert!(r.comparison.is_none() && r.box_.is_empty());
    let md = markdown(&r);
    assert!(md.contains("all eleven residual numerators"), "{md}");
    assert_snap!("mechanism_report_five_pairs_md", md);
    let num = boxed::analyse_mechanism(&file.mechanism, QNum, &budget).unwrap();
    let rn = build_mechanism(&num, &name).unwrap();
    assert_eq!(markdown(&rn), md);
    assert_eq!(json(&rn), json(&r));
}
