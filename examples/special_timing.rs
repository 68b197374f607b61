//! Timing of B03's special conditions (issue #12): the analysis over
//! Q(a1, a2, a3) without special cases, then each special condition that
//! is a rational curve of sizes analysed on its parameterisation over
//! Q(t, s) in homogeneous form, alone (depth 0: its own conditions listed, not analysed), in
//! wall seconds. Run with `cargo run --release --example special_timing`.

use tetrapair::field::{QMal, Ring};
use tetrapair::mechanism::boxed::function_field::{self, ParamBox};
use tetrapair::mechanism::boxed::BoxSpec;
use tetrapair::mechanism::manifold::ManifoldBudget;

fn main() {
    let opts = ManifoldBudget::default().groebner();
    let bx = ParamBox::of_spec(&BoxSpec::parse("a, b, c").expect("a box"));
    let t = std::time::Instant::now();
    let field = function_field::analyse_with(&bx, QMal, &opts, 0).expect("the analysis");
    println!("generic analysis: {:.2} s", t.elapsed().as_secs_f64());
    let t = std::time::Instant::now();
    assert!(function_field::model_is_homogeneous(QMal).expect("the model"));
    println!("model_is_homogeneous: {:.3} s", t.elapsed().as_secs_f64());
    // Without an argument only the parameterisations (cheap); with one,
    // the box a(t : s) over Q(t, s) of the conditions whose text contains it.
    let only = std::env::args().nth(1);
    for c in &field.conditions {
        let t = std::time::Instant::now();
        let Some(p) = function_field::rational_curve(&field.ring, c).expect("a parameterisation") else {
            continue;
        };
        let name = field.ring.fmt_elem(c);
        println!(
            "{name} = 0: a(t) = ({}), holds {}, {:.3} s",
            p.texts().join(", "),
            p.holds(),
            t.elapsed().as_secs_f64()
        );
        if only.as_deref().is_none_or(|o| !name.contains(o)) {
            continue;
        }
        let mal = tetrapair::poly::PolyRing::new(
            QMal,
            &["w", "x", "y", "z", "t"],
            tetrapair::poly::Order::Block { first: 4 },
        )
        .expect("a ring");
        // The homogeneous form (t : s), as the analysis runs it.
        let sub = bx.on_curve(&mal, &p.images).and_then(|b| b.homogenised()).expect("the curve box");
        let t = std::time::Instant::now();
        match function_field::analyse_with(&sub, QMal, &opts, 0) {
            Ok(an) => {
                println!(
                    "  over Q(t, s): {:.2} s, {} decompositions, complete {}, {} components, conditions {:?}, set aside {}",
                    t.elapsed().as_secs_f64(),
                    an.decompositions.len(),
                    an.complete(),
                    an.components.len(),
                    an.conditions.iter().map(|g| an.ring.fmt_elem(g)).collect::<Vec<_>>(),
                    an.no_admissible_root.len()
                );
                for d in &an.decompositions {
                    println!(
                        "    {} {}: {:.2} + {:.2} s, {} primes",
                        d.what,
                        d.level,
                        d.seconds.0,
                        d.seconds.1,
                        d.primes.len()
                    );
                }
            }
            Err(e) => println!("  over Q(t, s): error after {:.2} s: {e}", t.elapsed().as_secs_f64()),
        }
    }
}
