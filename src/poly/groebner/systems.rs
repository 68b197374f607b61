//! The classic benchmark systems of Gröbner-basis engines, built once for
//! the tests, the benches and the timing examples.
//!
//! The objects: **cyclic-n** in `x0, …, x(n-1)` — the cyclic sums
//! `Σ_i x_i x_(i+1) ⋯ x_(i+d-1)` (indices mod n) for `d = 1, …, n-1` and
//! `x0 x1 ⋯ x(n-1) - 1`; **katsura-n** in `u0, …, un` —
//! `Σ_{l=-n..n} u_l u_(m-l) - u_m` for `m = 0, …, n-1` and
//! `u0 + 2(u1 + … + un) - 1`, with `u_(-l) = u_l` and `u_l = 0` for
//! `|l| > n`. Generators in that order, each in the ring's canonical form.

use crate::error::Result;
use crate::field::{Field, Ring};
use crate::poly::{Order, Poly, PolyRing};

/// A benchmark system: its ring and its generators.
pub type System<F> = (PolyRing<F>, Vec<Poly<<F as Ring>::Elem>>);

/// Cyclic-n over `k` in the order `order`: the ring `k[x0, …, x(n-1)]` and
/// the `n` generators (see the module documentation). Errors when `n` is
/// beyond the ring's variable limit.
pub fn cyclic<F: Field>(k: F, n: usize, order: Order) -> Result<System<F>> {
    let names: Vec<String> = (0..n).map(|i| format!("x{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let ring = PolyRing::new(k, &refs, order)?;
    let one = ring.coeff().one();
    let mut gens = Vec::with_capacity(n);
    for d in 1..n {
        let terms = (0..n)
            .map(|i| {
                let mut e = vec![0u32; n];
                for j in 0..d {
                    e[(i + j) % n] = 1;
                }
                (e, one.clone())
            })
            .collect();
        gens.push(ring.from_terms(terms)?);
    }
    if n > 0 {
        let last = vec![(vec![1; n], one.clone()), (vec![0; n], ring.coeff().from_i64(-1))];
        gens.push(ring.from_terms(last)?);
    }
    Ok((ring, gens))
}

/// Katsura-n over `k` in the order `order`: the ring `k[u0, …, un]` and the
/// `n + 1` generators (see the module documentation). Errors when `n + 1`
/// is beyond the ring's variable limit.
pub fn katsura<F: Field>(k: F, n: usize, order: Order) -> Result<System<F>> {
    let names: Vec<String> = (0..=n).map(|i| format!("u{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let ring = PolyRing::new(k, &refs, order)?;
    let u = |m: i64| -> Poly<F::Elem> {
        let m = m.unsigned_abs() as usize;
        if m <= n {
            ring.gen(m)
        } else {
            Poly::zero()
        }
    };
    let mut gens = Vec::with_capacity(n + 1);
    for m in 0..n as i64 {
        let mut acc = ring.neg(&u(m));
        for l in -(n as i64)..=n as i64 {
            acc = ring.add(&acc, &ring.mul(&u(l), &u(m - l)));
        }
        gens.push(acc);
    }
    let mut lin = ring.sub(&u(0), &ring.int(1));
    for l in 1..=n as i64 {
        lin = ring.add(&lin, &ring.mul(&ring.int(2), &u(l)));
    }
    gens.push(lin);
    Ok((ring, gens))
}
