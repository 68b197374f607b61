//! The typed labels of the mechanism: axes, planes, origins and pose
//! identities, and their texts (the paper's short names, in `Display` and
//! in JSON).

use tetrapair::mechanism::labels::{Axis, Origin, Plane, PoseId, Target, Turn};

#[test]
fn planes_and_axes_agree() {
    for p in Plane::ALL {
        let (i, j) = p.axes();
        let k = p.normal();
        assert!(i != j && j != k && k != i, "{p}");
        assert_eq!(Plane::with_normal(k), p);
        assert_eq!(Plane::parse(p.name()), Some(p));
    }
    assert_eq!(Plane::parse("xx"), None);
    assert_eq!(Origin::Cbp(Axis::Y).to_string(), "CBP y");
    assert_eq!(serde_json::to_string(&Origin::Bp).unwrap(), "\"BP\"");
    // Pose identities print as the catalog names.
    let cbp_x = Origin::Cbp(Axis::X);
    assert_eq!(PoseId::BP.to_string(), "BP");
    assert_eq!(PoseId::from_bp(Target::Cbp(Axis::Y)).to_string(), "CBP y");
    assert_eq!(PoseId::from_bp(Target::Cp(Axis::X, Turn::Minus)).to_string(), "CP x-90");
    assert_eq!(PoseId::new(Target::Tf([1, -1, 1]), cbp_x).to_string(), "TF (1,-1,1) @CBP x");
    assert_eq!(PoseId::new(Target::Tv([1, 1, 0]), cbp_x).reached_by("type2"), "type2 (1,1,0) @CBP x");
    assert_eq!(PoseId::from_bp(Target::Rbp([1, 1, 1])).reached_by("type3"), "type3 (1,1,1)");
    assert_eq!(PoseId::from_bp(Target::Translated(Axis::X, "0,0,-4".into())).to_string(), "CBP x +(0,0,-4)");
    assert_eq!(serde_json::to_string(&PoseId::from_bp(Target::Tv([0, 1, -1]))).unwrap(), "\"TV (0,1,-1)\"");
}
