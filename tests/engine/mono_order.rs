//! The monomial orders of packed monomials against a naive reference on
//! exponent vectors: lex, grevlex and the block order, for every width of
//! the packing (1 to 9 variables, so fields of 128/n bits, some with unused
//! low bits), including exponents at the top of a field.

use proptest::prelude::*;
use std::cmp::Ordering;
use tetrapair::field::QMal;
use tetrapair::poly::{Order, PolyRing};

/// Grevlex on exponent vectors: total degree, then the smaller exponent of
/// the last differing variable wins.
fn grevlex(a: &[u32], b: &[u32]) -> Ordering {
    let (da, db) = (a.iter().map(|&e| e as u64).sum::<u64>(), b.iter().map(|&e| e as u64).sum::<u64>());
    da.cmp(&db).then_with(|| a.iter().zip(b).rev().find(|(x, y)| x != y).map_or(Ordering::Equal, |(x, y)| y.cmp(x)))
}

fn reference(order: Order, a: &[u32], b: &[u32]) -> Ordering {
    match order {
        Order::Lex => a.cmp(b),
        Order::Grevlex => grevlex(a, b),
        Order::Block { first } => {
            let k = (first as usize).min(a.len());
            grevlex(&a[..k], &b[..k]).then_with(|| grevlex(&a[k..], &b[k..]))
        }
    }
}

/// Two exponent vectors of `n` variables below `2^bits`, often equal in
/// most places (so that the last differing variable varies).
fn pair() -> impl Strategy<Value = (Vec<u32>, Vec<u32>)> {
    (1usize..=9).prop_flat_map(|n| {
        let max = if n >= 4 { (1u64 << (128 / n as u32).min(32)) - 1 } else { u32::MAX as u64 } as u32;
        let exp = prop_oneof![0..=3u32, Just(max), (max / 2)..=max];
        (proptest::collection::vec(exp.clone(), n), proptest::collection::vec(exp, n), any::<u16>()).prop_map(
            |(a, mut b, keep)| {
                for (i, (x, y)) in a.iter().zip(b.iter_mut()).enumerate() {
                    if keep >> (i % 16) & 1 == 1 {
                        *y = *x;
                    }
                }
                (a, b)
            },
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn packed_orders_match_reference((a, b) in pair()) {
        let n = a.len();
        let names: Vec<String> = (0..n).map(|i| format!("x{i}")).collect();
        let vars: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        let mut orders = vec![Order::Lex, Order::Grevlex];
        orders.extend((0..=n as u8).map(|first| Order::Block { first }));
        for order in orders {
            let r = PolyRing::new(QMal, &vars, order).expect("valid variables");
            let (ma, mb) = (r.mono(&a).expect("in range"), r.mono(&b).expect("in range"));
            prop_assert_eq!(r.cmp_mono(ma, mb), reference(order, &a, &b), "{:?} {:?} {:?}", order, a, b);
            prop_assert_eq!(r.cmp_mono(mb, ma), reference(order, &b, &a), "{:?} {:?} {:?}", order, b, a);
        }
    }
}
