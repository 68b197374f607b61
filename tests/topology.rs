//! Topology graph, complete motions and actuation (claim C21).

use tetrapair::field::{QMal, Ring};
use tetrapair::mechanism::constraints;
use tetrapair::mechanism::motions::MotionKind;
use tetrapair::mechanism::poses::catalog::face_diagonals;
use tetrapair::mechanism::topology::MotionFamily;

#[test]
fn scratch() {
    let sys = constraints::derive(QMal).unwrap();
    for c in 0..3 {
        for v in face_diagonals() {
            let Ok(fam) = MotionFamily::from_cbp(&sys, MotionKind::Type2, v, c) else {
                println!("{c} {v:?} none");
                continue;
            };
            let r = &fam.motion.ring;
            println!(
                "{c} {v:?} b = {:?} / {}",
                fam.motion.b_num.iter().map(|p| r.fmt_elem(p)).collect::<Vec<_>>(),
                r.fmt_elem(&fam.motion.b_den)
            );
        }
    }
}
