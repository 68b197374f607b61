//! The box's components with no rational chart, proved over the function
//! field Q(a) (issue #12 §3): the curve of rotations on two quadrics of
//! the generic box, its derived translation, negative controls and the
//! specialisation at a numeric box.

use tetrapair::field::QMal;
use tetrapair::mechanism::boxed::curve::{prove_on_field, FieldCurve};
use tetrapair::mechanism::boxed::function_field::{analyse_with, ParamBox};
use tetrapair::mechanism::boxed::BoxSpec;
use tetrapair::mechanism::manifold::ManifoldBudget;

#[test]
fn generic_curve_proved_over_the_function_field() {
    let opts = ManifoldBudget::default().groebner();
    let bx = ParamBox::of_spec(&BoxSpec::parse("a, b, c").unwrap());
    let t = std::time::Instant::now();
    let f = analyse_with(&bx, QMal, &opts, 0).unwrap();
    eprintln!("analysis {:?}", t.elapsed());
    let c = f.components.iter().find(|c| c.rank == 3 && c.prime.basis.len() == 2).unwrap();
    let curve =
        FieldCurve { ring: f.ring.clone(), basis: c.prime.basis.clone(), half: bx.half_polys(&f.ring), rank: c.rank };
    let t = std::time::Instant::now();
    let p = prove_on_field(&curve).unwrap();
    eprintln!("proof {:?}", t.elapsed());
    eprintln!("{}", p.minor_text());
    eprintln!("{}", p.translation_text());
    eprintln!("{:?}", p.counterexample());
    assert!(p.holds());
}
