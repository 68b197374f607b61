//! Timing of the box analysis (issue #12 §7): the whole pipeline
//! (model, factored minors, rank strata, minimal primes, components,
//! proofs) for numeric boxes, and the symbolic box by specialisation.
//! Usage: `cargo run --release --example box_timing -- [--repeat N] [BOX ...]`
//! (default boxes: the cube, 2,2,3, 1,2,3, and the symbolic a,b,c). Prints
//! one line per box: components, certified, seconds (best of N). Wall-clock
//! timing, for BENCHMARKS-style notes, not a test.

use std::time::Instant;
use tetrapair::field::QMal;
use tetrapair::mechanism::boxed::{self, symbolic, BoxSpec};
use tetrapair::mechanism::manifold::ManifoldBudget;

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut repeat = 3;
    if args.first().map(|s| s.as_str()) == Some("--repeat") {
        repeat = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(3);
        args.drain(..2.min(args.len()));
    }
    if args.first().map(|s| s.as_str()) == Some("--singular") {
        // The Singular script of the same ideal: the 4×4 minors of [A|c]
        // (the rank-3 stratum of the case analysis) and minAssGTZ, timed.
        let text = args.get(1).cloned().unwrap_or_else(|| "2, 2, 2".into());
        print!("{}", singular_script(&BoxSpec::parse(&text).expect("a box")));
        return;
    }
    if args.first().map(|s| s.as_str()) == Some("--field") {
        field(&args[1..], repeat);
        return;
    }
    let verbose = args.iter().any(|a| a == "--verbose");
    args.retain(|a| a != "--verbose");
    if args.is_empty() {
        args = ["2, 2, 2", "2, 2, 3", "1, 2, 3", "3/2, 5/7, 11/3", "a, b, c", "1, 1, c"].map(String::from).to_vec();
    }
    let budget = ManifoldBudget::default();
    for text in &args {
        let spec = match BoxSpec::parse(text) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("box_timing: --box {text}: {e}");
                std::process::exit(2);
            }
        };
        let mut best = f64::INFINITY;
        let mut summary = String::new();
        for _ in 0..repeat {
            let t = Instant::now();
            if spec.is_numeric() {
                let an = boxed::analyse(&spec, QMal, &budget).expect("analysis");
                summary = format!(
                    "{} components, minors certified {}, primes certified {}, proved {}",
                    an.components.len(),
                    an.analysis.minors.certified(),
                    an.primes_certified().unwrap_or(false),
                    an.proved()
                );
                if verbose {
                    let r = &an.model.ring;
                    for c in &an.analysis.cases.components {
                        eprintln!("  component {} certified {}", c.piece.prime.to_text(r), c.piece.prime.certified);
                        for h in &c.holes {
                            eprintln!("    hole {} certified {}", h.prime.to_text(r), h.prime.certified);
                        }
                    }
                }
            } else {
                let s = symbolic::analyse(&spec, &budget).expect("symbolic analysis");
                summary = format!(
                    "{} generic components, {} special cases, {} numeric analyses, proved {}",
                    s.components.len(),
                    s.special_cases.len(),
                    s.generic_at.len() + s.special_cases_tried,
                    s.proved()
                );
            }
            best = best.min(t.elapsed().as_secs_f64());
        }
        println!("box {text}: {summary}; seconds={best:.3}");
    }
}

/// The Singular script: [A|c] from the independent derivation
/// `boxed::geometry::linear_rows` (half-sizes as ring parameters a1, a2, a3
/// for a symbolic box, so the minors live over Q(a1, a2, a3)), its 4×4
/// minors, and `minAssGTZ` with the elapsed time.
fn singular_script(spec: &BoxSpec) -> String {
    use tetrapair::field::{QMal, RationalField, Ring};
    use tetrapair::mechanism::boxed::{geometry, Size};
    use tetrapair::poly::{Order, PolyRing};
    let names = ["w", "x", "y", "z", "a1", "a2", "a3"];
    let r = PolyRing::new(QMal, &names, Order::Grevlex).expect("ring");
    let k = QMal;
    let half: [_; 3] = std::array::from_fn(|i| match &spec.sizes()[i] {
        Size::Number(v) => r.constant(k.from_rational(&(v / malachite_q::Rational::from(2)))),
        Size::Name(_) => r.gen(4 + i),
    });
    let q = [r.gen(0), r.gen(1), r.gen(2), r.gen(3)];
    let rows = geometry::linear_rows(&r, &half, &q);
    let mut entries = Vec::new();
    for (a, c) in &rows {
        for e in a.iter().chain(std::iter::once(c)) {
            entries.push(r.fmt_elem(e));
        }
    }
    let ring = if spec.is_numeric() {
        "ring R = 0, (w, x, y, z), dp;".to_string()
    } else {
        "ring R = (0, a1, a2, a3), (w, x, y, z), dp;".to_string()
    };
    format!(
        "LIB \"primdec.lib\";\n{ring}\nmatrix M[6][4] = {};\nideal I = minor(M, 4);\nint t0 = rtimer;\nsystem(\"--ticks-per-sec\", 1000);\nt0 = rtimer;\nlist L = minAssGTZ(I);\nint t1 = rtimer;\nprint(\"components: \" + string(size(L)));\nprint(\"milliseconds: \" + string(t1 - t0));\nquit;\n",
        entries.join(", ")
    )
}

/// `--field BOX…`: the analysis over the function field of the sizes
/// (`boxed::function_field`), best of `repeat`, with its components,
/// conditions and special cases (recursively).
fn field(boxes: &[String], repeat: usize) {
    let depth: usize =
        std::env::var("FIELD_DEPTH").ok().and_then(|d| d.parse().ok()).unwrap_or(function_field::MAX_CASE_DEPTH);
    use tetrapair::field::Ring;
    use tetrapair::mechanism::boxed::function_field::{self, FieldAnalysis, ParamBox};
    fn show(a: &FieldAnalysis<QMal>, indent: &str) {
        println!(
            "{indent}half-sizes ({}): {} components, complete {}, certified {}, {} decompositions",
            a.box_.half_texts().join(", "),
            a.components.len(),
            a.complete(),
            a.certified,
            a.decompositions.len()
        );
        for c in &a.components {
            println!(
                "{indent}  rank {} dim {} bp {} certified {} {}",
                c.rank,
                c.prime.dimension,
                c.through_bp,
                c.prime.certified,
                c.prime.to_text(&a.ring)
            );
            for h in &c.holes {
                println!("{indent}    hole certified {} {}", h.certified, h.to_text(&a.ring));
            }
        }
        for d in &a.decompositions {
            println!(
                "{indent}  decomposition level {} {}: {} primes, {:?}, seconds {:.3} + {:.3}",
                d.level,
                d.what,
                d.primes.len(),
                d.completeness,
                d.seconds.0,
                d.seconds.1
            );
        }
        println!(
            "{indent}  excluded: {}",
            a.excluded.iter().map(|p| a.ring.fmt_elem(p)).collect::<Vec<_>>().join("; ")
        );
        for c in &a.cases {
            println!(
                "{indent}  case {} = 0{}",
                c.condition,
                c.not_analysed.as_ref().map(|n| format!(": {n}")).unwrap_or_default()
            );
            if let Some(s) = &c.analysis {
                show(s, &format!("{indent}    "));
            }
        }
    }
    let budget = ManifoldBudget::default();
    for text in boxes {
        let spec = BoxSpec::parse(text).expect("a box");
        let bx = ParamBox::of_spec(&spec);
        let mut best = f64::INFINITY;
        let mut last = None;
        for _ in 0..repeat {
            let t = Instant::now();
            let a = function_field::analyse_with(&bx, QMal, &budget.groebner(), depth).expect("analysis");
            best = best.min(t.elapsed().as_secs_f64());
            last = Some(a);
        }
        let a = last.expect("repeat >= 1");
        show(&a, "");
        println!("box {text} over Q(a): proved {}, {} boxes analysed; seconds={best:.3}", a.proved(), a.boxes());
        for m in a.missing() {
            println!("  missing: {m}");
        }
    }
}
