//! Differential tests of the two bignum backends end to end: gcd,
//! factorisation, Gröbner bases and prime decomposition run on malachite
//! (`QMal`, integers `malachite_nz::Integer`) and on num (`QNum`, integers
//! `num_bigint::BigInt`), each on its own arithmetic all the way down
//! (modular images, Hensel lifting, Chinese remaindering), and must print
//! byte-identical results on a table of cases, including the 15 maximal
//! minors of the translation system `[A | c]`.
//!
//! A source scan keeps it that way: no algorithm module of `src/poly` or
//! `src/matrix` names a backend crate.

use tetrapair::field::{BigInteger, QMal, QNum, RationalField, Ring};
use tetrapair::matrix::{minors, Matrix};
use tetrapair::mechanism::{constraints, rotation, translation};
use tetrapair::poly::factor::{factor, factor_univariate};
use tetrapair::poly::gcd::gcd;
use tetrapair::poly::groebner::decompose::minimal_primes;
use tetrapair::poly::groebner::{groebner, Options};
use tetrapair::poly::{dense, parse, Order, PolyRing};

/// Polynomials to factor (variables w, x, y, z): squarefree and not,
/// contents, monomial factors, large coefficients, splitting images.
const FACTOR_CASES: &[&str] = &[
    "x^2 - 1",
    "6*x^4 - 6",
    "-4*x^3*y + 4*x*y^3",
    "(x + 1)^5 * (x - 2)^3 * x^2",
    "x^8 - 98*x^4 + 1",
    "x^4 + 1",
    "(x^2 + y^2 - 1) * (x - y)^2 * (w*z - 3)",
    "(x^4 - 2*(y + 2)*x^2 + (y - 2)^2) * (x^4 - 2*(y + 3)*x^2 + (y - 3)^2)",
    "(y*x^2 - 3*y - 1) * ((y + 1)*x + y^2 + 2)",
    "(123456789012345678901*x^3 - 98765432109876543210*y + 1) * (x*y*z - 31415926535897932384626)",
    "(w^2 + x^2 + y^2 + z^2 - 1)^2 * (w - x) * (y + z)",
    "x^6*y^6 - 1",
    "(3*x^2*y - 5*z + 7/2) * (x - 2*y^3 + z/3)",
];

/// Pairs for the gcd (variables w, x, y, z).
const GCD_CASES: &[(&str, &str)] = &[
    ("x^2 - 1", "x^3 - 1"),
    ("(x + y)^3 * (x - z)", "(x + y)^2 * (y - z)^4"),
    (
        "(123456789123456789*x*y - 987654321987654321)^2 * (w + 1)",
        "(123456789123456789*x*y - 987654321987654321) * (w - 1)",
    ),
    ("(w*x*y*z + 1)^3", "(w*x*y*z + 1)^2 * (w + x + y + z)"),
    ("(x^5 + 3*x^2*y - 17*z^4)^2 * (y + 2)", "(x^5 + 3*x^2*y - 17*z^4) * (y - 2)^3"),
    ("6*x^2 - 6", "4*x + 4"),
];

/// Ideals for Gröbner bases and decompositions (variables w, x, y, z).
const IDEAL_CASES: &[&[&str]] = &[
    &["x^2 + y^2 - 1", "x - y"],
    &["x*y", "x*z", "y*z"],
    &["x^2 - y*z", "y^2 - x*z", "z^2 - x*y"],
    &["(x - 1)*(y - 2)", "(x - 3)*(z + 1)", "w^2 - 2"],
    &["w^2 + x^2 + y^2 + z^2 - 1", "w*x - y*z", "w - x"],
];

/// The ring of the table, over `k`.
fn ring<Q: RationalField>(k: Q, order: Order) -> PolyRing<Q> {
    PolyRing::new(k, &["w", "x", "y", "z"], order).unwrap()
}

/// The factorisation of every case, one line each.
fn factor_lines<Q: RationalField>(k: Q) -> Vec<String> {
    let r = ring(k, Order::Grevlex);
    FACTOR_CASES
        .iter()
        .map(|s| {
            let p = parse(&r, s).unwrap();
            let f = factor(&r, &p).unwrap();
            assert!(f.irreducible);
            assert_eq!(f.expand(&r), p, "{s}");
            format!("{s} = {}", f.to_text(&r))
        })
        .collect()
}

/// The gcd of every pair, one line each.
fn gcd_lines<Q: RationalField>(k: Q) -> Vec<String> {
    let r = ring(k, Order::Grevlex);
    GCD_CASES
        .iter()
        .map(|(a, b)| {
            let (pa, pb) = (parse(&r, a).unwrap(), parse(&r, b).unwrap());
            format!("gcd({a}, {b}) = {}", r.fmt_elem(&gcd(&r, &pa, &pb)))
        })
        .collect()
}

/// The reduced Gröbner basis (lex and grevlex) and the minimal primes of
/// every ideal, one line each.
fn ideal_lines<Q: RationalField>(k: Q) -> Vec<String> {
    let mut out = Vec::new();
    for order in [Order::Grevlex, Order::Lex] {
        let r = ring(k.clone(), order);
        for gens in IDEAL_CASES {
            let g: Vec<_> = gens.iter().map(|s| parse(&r, s).unwrap()).collect();
            let basis: Vec<String> = groebner(&r, &g).unwrap().iter().map(|b| r.fmt_elem(b)).collect();
            out.push(format!("{order:?} {gens:?}: [{}]", basis.join(", ")));
            let factorer = |r: &PolyRing<Q>, p: &_| factor(r, p);
            let dec = minimal_primes(&r, &g, &factorer, &Options::default()).unwrap();
            let primes: Vec<String> =
                dec.primes.iter().map(|p| format!("{} dim {} {}", p.to_text(&r), p.dimension, p.certified)).collect();
            out.push(format!("{order:?} primes {gens:?}: {}", primes.join("; ")));
        }
    }
    out
}

/// The 15 maximal minors of `[A | c]`, computed on the backend, and their
/// factorisations.
fn minor_lines<Q: RationalField>(k: Q) -> Vec<String> {
    let sys = constraints::derive(k.clone()).unwrap();
    let (ring, _q, rot) = rotation::general(k).unwrap();
    let rows = translation::linear_system(&sys, &ring, &rot, None).unwrap();
    let m = Matrix::from_fn(6, 4, |i, j| if j < 3 { rows[i].a[j].clone() } else { rows[i].c.clone() });
    let ms = minors(&ring, &m, 4).unwrap();
    assert_eq!(ms.len(), 15);
    ms.iter()
        .map(|mi| {
            let f = factor(&ring, mi.value()).unwrap();
            assert_eq!(&f.expand(&ring), mi.value());
            f.to_text(&ring)
        })
        .collect()
}

/// Univariate factorisations with large coefficients (Zassenhaus with
/// Hensel lifting far past one word), as text.
fn univariate_lines<Q: RationalField>(k: Q) -> Vec<String> {
    let cases: &[&[i64]] = &[
        &[-1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1],
        &[1, 0, -98, 0, 1],
        &[i64::MAX, -3, 0, 7, i64::MIN + 1, 5],
        &[-2, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -4],
    ];
    cases
        .iter()
        .map(|c| {
            let p = dense::from_i64s(&k, c);
            let (content, fs) = factor_univariate(&k, &p).unwrap();
            let fs: Vec<String> = fs.iter().map(|(f, e)| format!("{}^{e}", dense::to_text(&k, f, "t"))).collect();
            format!("{} {}", k.fmt_elem(&content), fs.join(" "))
        })
        .collect()
}

#[test]
fn factor_is_byte_identical_on_both_backends() {
    let (a, b) = (factor_lines(QMal), factor_lines(QNum));
    assert_eq!(a, b);
    // Known answers: the table is not trivially equal (both empty or both wrong).
    assert_eq!(a[0], "x^2 - 1 = 1 * (x + 1) * (x - 1)");
    assert_eq!(a[5], "x^4 + 1 = 1 * (x^4 + 1)");
}

#[test]
fn univariate_factor_is_byte_identical_on_both_backends() {
    let (a, b) = (univariate_lines(QMal), univariate_lines(QNum));
    assert_eq!(a, b);
    // (t^2 + 1)^2 - 100 t^2.
    assert_eq!(a[1], "1 t^2 - 10*t + 1^1 t^2 + 10*t + 1^1");
}

#[test]
fn gcd_is_byte_identical_on_both_backends() {
    let (a, b) = (gcd_lines(QMal), gcd_lines(QNum));
    assert_eq!(a, b);
    assert_eq!(a[0], "gcd(x^2 - 1, x^3 - 1) = x - 1");
    assert_eq!(a[5], "gcd(6*x^2 - 6, 4*x + 4) = x + 1");
}

#[test]
fn groebner_and_decomposition_are_byte_identical_on_both_backends() {
    let (a, b) = (ideal_lines(QMal), ideal_lines(QNum));
    assert_eq!(a.len(), 4 * IDEAL_CASES.len());
    assert_eq!(a, b);
}

#[test]
fn minors_of_the_translation_system_factor_identically_on_both_backends() {
    assert_eq!(minor_lines(QMal), minor_lines(QNum));
}

/// The integer types agree with each other on the operations the
/// algorithms use, on a table of edge cases (zero, ±1, word boundaries,
/// large values).
#[test]
fn integer_backends_agree_operation_by_operation() {
    type M = <QMal as RationalField>::Int;
    type N = <QNum as RationalField>::Int;
    let vals = [
        "0",
        "1",
        "-1",
        "2",
        "-7",
        "4294967296",
        "18446744073709551615",
        "-18446744073709551616",
        "9223372036854775807",
        "-9223372036854775808",
        "340282366920938463463374607431768211457",
        "-123456789012345678901234567890123456789",
    ];
    let ms: Vec<M> = vals.iter().map(|s| M::parse(s).unwrap()).collect();
    let ns: Vec<N> = vals.iter().map(|s| N::parse(s).unwrap()).collect();
    let same = |x: &M, y: &N, what: &str| assert_eq!(x.to_string(), y.to_string(), "{what}");
    for (i, (a, an)) in ms.iter().zip(&ns).enumerate() {
        same(a, an, "parse/print");
        same(&a.abs(), &an.abs(), "abs");
        same(&a.neg(), &an.neg(), "neg");
        assert_eq!(BigInteger::sign(a), BigInteger::sign(an));
        assert_eq!(a.bits(), an.bits(), "bits of {a}");
        assert_eq!(a.to_i64(), an.to_i64());
        for p in [3u64, 101, (1 << 31) - 1, (1 << 62) - 57] {
            assert_eq!(a.mod_u64(p), an.mod_u64(p), "{a} mod {p}");
        }
        if !a.is_negative() {
            same(&a.floor_sqrt(), &an.floor_sqrt(), "sqrt");
            same(&a.shr(3), &an.shr(3), "shr");
        }
        same(&a.shl(70), &an.shl(70), "shl");
        for (j, (b, bn)) in ms.iter().zip(&ns).enumerate() {
            let what = format!("{a} op {b}");
            same(&a.add(b), &an.add(bn), &what);
            same(&a.sub(b), &an.sub(bn), &what);
            same(&a.mul(b), &an.mul(bn), &what);
            same(&a.gcd(b), &an.gcd(bn), &what);
            assert_eq!(a.cmp(b), an.cmp(bn), "{what}");
            assert_eq!(a.divisible_by(b), an.divisible_by(bn), "{what}");
            let mut acc = a.clone();
            acc.add_mul_assign(a, b);
            acc.sub_mul_assign(b, b);
            let mut accn = an.clone();
            accn.add_mul_assign(an, bn);
            accn.sub_mul_assign(bn, bn);
            same(&acc, &accn, &what);
            if !b.is_zero() {
                same(&a.mul(b).div_exact(b), an, &what);
            }
            if BigInteger::sign(b) == std::cmp::Ordering::Greater {
                same(&a.modulo(b), &an.modulo(bn), &what);
                if b.bits() > 1 {
                    match (a.mod_inverse(b), an.mod_inverse(bn)) {
                        (Some(x), Some(y)) => {
                            same(&x, &y, &what);
                            assert_eq!(a.mul(&x).modulo(b), M::one(), "{what}");
                        }
                        (None, None) => assert!(!a.gcd(b).to_string().eq("1"), "{what}"),
                        other => panic!("{what}: {other:?}"),
                    }
                }
            }
            let _ = (i, j);
        }
    }
}

/// No algorithm module names a bignum crate: only the two backend files
/// of `src/field` do.
#[test]
fn algorithms_do_not_name_a_backend() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut offenders = Vec::new();
    let mut stack = vec![root.join("poly"), root.join("matrix")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).unwrap();
                for (n, line) in text.lines().enumerate() {
                    if ["malachite", "num_bigint", "num_rational", "num_integer", "num_traits", "QMal", "QNum"]
                        .iter()
                        .any(|w| line.contains(w))
                        && !line.trim_start().starts_with("//")
                        && !is_test_region(&text, n)
                    {
                        offenders.push(format!("{}:{}: {line}", path.display(), n + 1));
                    }
                }
            }
        }
    }
    assert!(offenders.is_empty(), "backend names in algorithm code:\n{}", offenders.join("\n"));
}

/// Whether line `n` lies in the `#[cfg(test)]` module at the end of a file
/// (unit tests may pick a backend).
fn is_test_region(text: &str, n: usize) -> bool {
    text.lines().take(n).any(|l| l.trim() == "#[cfg(test)]")
}
