//! Proptest strategies as plain bounded functions, and fixed edge cases.

use proptest::prelude::*;
use tetrapair::field::Field;
use tetrapair::poly::{Poly, PolyRing};

/// Decimal text of an integer of up to `digits` digits, possibly negative.
pub fn big_int_text(digits: usize) -> impl Strategy<Value = String> {
    (any::<bool>(), proptest::collection::vec(0u8..10, 1..=digits)).prop_map(|(neg, ds)| {
        let body: String = ds.iter().map(|d| char::from(b'0' + d)).collect();
        let body = body.trim_start_matches('0');
        let body = if body.is_empty() { "0" } else { body };
        if neg && body != "0" {
            format!("-{body}")
        } else {
            body.to_string()
        }
    })
}

/// Small rationals `n/d` as pairs with `d > 0`.
pub fn small_ratio() -> impl Strategy<Value = (i64, i64)> {
    (-50i64..=50, 1i64..=12)
}

/// Up to four small rational coordinates (of an element of a degree-4
/// field over Q, in the basis the suite chooses; missing ones are zero).
pub fn small_coords4() -> impl Strategy<Value = Vec<(i64, i64)>> {
    proptest::collection::vec(small_ratio(), 0..=4)
}

/// The fixed edge cases every law suite runs on: 0, ±1, ±1/2, and
/// numerators with hundreds of digits.
pub fn edge_ratios() -> Vec<(String, String)> {
    let big = "1".to_string() + &"7".repeat(210);
    vec![
        ("0".into(), "1".into()),
        ("1".into(), "1".into()),
        ("-1".into(), "1".into()),
        ("1".into(), "2".into()),
        ("-1".into(), "2".into()),
        (big.clone(), "1".into()),
        (format!("-{big}"), "3".into()),
        ("5".into(), big),
    ]
}

/// [`edge_ratios`] as rationals of the backend `q`.
pub fn edge_rationals<Q: tetrapair::field::RationalField>(q: &Q) -> Vec<Q::Elem> {
    edge_ratios()
        .iter()
        .map(|(n, d)| q.div(&q.from_decimal_str(n).unwrap(), &q.from_decimal_str(d).unwrap()).unwrap())
        .collect()
}

/// The terms of a random polynomial in x, y, z: ((a, b, c), n, d) is the
/// term (n/d)·x^a y^b z^c.
pub type XyzSpec = Vec<((u32, u32, u32), i64, i64)>;

/// A random polynomial in x, y, z: one to four terms with exponents below
/// (3, 3, 2), coefficients n/d with n in -5..=5 and d in 1..=3.
pub fn xyz_poly() -> impl Strategy<Value = XyzSpec> {
    proptest::collection::vec(((0u32..3, 0u32..3, 0u32..2), -5i64..=5, 1i64..=3), 1..=4)
}

/// The polynomial of `spec` (see [`xyz_poly`]) in a ring whose first three
/// variables are x, y, z.
pub fn xyz_build<F: Field>(ring: &PolyRing<F>, spec: &[((u32, u32, u32), i64, i64)]) -> Poly<F::Elem> {
    let k = ring.coeff();
    let terms = spec.iter().map(|&((a, b, c), n, d)| (vec![a, b, c], k.from_ratio(n, d).unwrap())).collect();
    ring.from_terms(terms).unwrap()
}
