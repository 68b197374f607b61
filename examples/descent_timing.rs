//! The boxes (√2, √2, 1), (1, √2, √2), (√2, 1, √2) by Galois descent
//! (issue #12, B03): the analysis of each box and its wall-clock time
//! (release; a measurement, not a test). Run:
//! `cargo run --release --example descent_timing [-- --text]`.

use std::time::Instant;
use tetrapair::field::{QMal, QNum};
use tetrapair::mechanism::boxed::descent::analyse_sqrt2_box;
use tetrapair::mechanism::manifold::ManifoldBudget;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = std::env::args().any(|a| a == "--text");
    let budget = ManifoldBudget::default();
    let mut total = 0.0;
    for axis in [2, 0, 1] {
        let t = Instant::now();
        let a = analyse_sqrt2_box(axis, QMal, &budget)?;
        let secs = t.elapsed().as_secs_f64();
        total += secs;
        println!("axis {axis}: {secs:.3} s (QMal): {}", a.summary());
        if text {
            println!("{}", a.text());
        }
    }
    println!("total (QMal): {total:.3} s");
    let t = Instant::now();
    let a = analyse_sqrt2_box(2, QNum, &budget)?;
    println!(
        "axis 2 (QNum): {} components, every obligation holds: {}, {:.3} s",
        a.components.len(),
        a.proved(),
        t.elapsed().as_secs_f64()
    );
    Ok(())
}
