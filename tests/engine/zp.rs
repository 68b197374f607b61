//! The prime field Z/p of the modular algorithms (`poly::zp`): Miller–Rabin
//! and the prime sources against trial division and known answers,
//! Barrett's reduction against `u128` division at every bit length from 33
//! to 62, the field laws and the dense univariate operations, and
//! Cantor–Zassenhaus factors multiplying back.

use tetrapair::field::Ring;
use tetrapair::poly::zp::*;
use tetrapair::rng::SplitMix64;

/// `a^e mod p` by squaring (Fermat's little theorem in the tests).
fn powm(k: &Zp, mut a: u64, mut e: u64) -> u64 {
    let mut r = 1 % k.modulus();
    while e > 0 {
        if e & 1 == 1 {
            r = k.mulm(r, a);
        }
        a = k.mulm(a, a);
        e >>= 1;
    }
    r
}

#[test]
fn primes_known_answers() {
    let first: Vec<u64> = primes_below(1 << 62).take(3).collect();
    assert_eq!(first, [(1 << 62) - 57, (1 << 62) - 87, (1 << 62) - 117]);
    assert!(is_prime((1 << 61) - 1));
    // Carmichael numbers and a strong pseudoprime to base 2 are composite.
    for n in [561u64, 1105, 1729, 2047, 3215031751, (1 << 62) - 1, 41 * 43, 1681] {
        assert!(!is_prime(n), "{n}");
    }
    let small: Vec<u64> = (0..30).filter(|&n| is_prime(n)).collect();
    assert_eq!(small, [2, 3, 5, 7, 11, 13, 17, 19, 23, 29]);
    let odd: Vec<u64> = odd_primes().take(5).collect();
    assert_eq!(odd, [3, 5, 7, 11, 13]);
    // Miller–Rabin agrees with trial division below 10^5.
    let trial = |n: u64| n >= 2 && (2..).take_while(|d| d * d <= n).all(|d| !n.is_multiple_of(d));
    for n in 0..100_000 {
        assert_eq!(is_prime(n), trial(n), "{n}");
    }
}

#[test]
fn barrett_reduction_matches_u128_division() {
    // Primes of every bit length from 33 to 62 bits, and the cached
    // prefix of primes_below continuing into the uncached tail.
    let below: Vec<u64> = primes_below(1 << 62).take(20).collect();
    let direct: Vec<u64> = (2..1u64 << 62).rev().filter(|&n| is_prime(n)).take(20).collect();
    assert_eq!(below, direct);
    let mut rng = SplitMix64::new(13);
    for bits in 33..=62u32 {
        let p = primes_below(1 << bits).next().expect("a prime");
        let z = Zp::new(p);
        let mut edge = vec![0, 1, 2, p - 1, p - 2, p / 2, p / 2 + 1];
        edge.extend((0..200).map(|_| rng.next_u64() % p));
        for &a in &edge {
            for &b in edge.iter().take(12) {
                assert_eq!(z.mulm(a, b), ((a as u128 * b as u128) % p as u128) as u64, "{a} * {b} mod {p}");
                let mut acc = b;
                z.mul_add_assign(&mut acc, &a, &(p - 1));
                assert_eq!(acc, ((b as u128 + a as u128 * (p - 1) as u128) % p as u128) as u64);
            }
        }
    }
}

#[test]
fn field_laws_and_univariate_known_answers() {
    for p in [101, (1 << 31) - 1, (1 << 62) - 57] {
        let k = Zp::new(p);
        for a in [1, 2, 3, p - 1, p / 2, 123456789 % p] {
            assert_eq!(k.mulm(a, k.invm(a)), 1, "inverse of {a} mod {p}");
            assert_eq!(k.addm(a, k.neg(&a)), 0);
            assert_eq!(powm(&k, a, p - 1), 1, "Fermat for {a} mod {p}");
            assert_eq!(k.mulm(a, p - 1), p - a, "-a mod {p}");
        }
        assert_eq!(k.from_i64(-1), p - 1);
        // (t - 1)(t + 2) and (t - 1)(t + 3)(t - 3): gcd t - 1.
        let a = mul(&k, &[p - 1, 1], &[2, 1]);
        let b = mul(&k, &mul(&k, &[p - 1, 1], &[3, 1]), &[p - 3, 1]);
        assert_eq!(gcd(&k, &a, &b), vec![p - 1, 1]);
        assert_eq!(gcd(&k, &mul(&k, &a, &[7]), &[]), monic(&k, &a));
        assert_eq!(div_exact(&k, &a, &[p - 1, 1]), vec![2, 1]);
        assert_eq!(eval(&k, &a, 1), 0);
        assert_eq!(gcd(&k, &[5], &a), vec![1]);
        let (g, s, t) = ext_gcd(&k, &a, &b);
        assert_eq!(sub(&k, &mul(&k, &s, &a), &sub(&k, &[], &mul(&k, &t, &b))), g);
    }
}

#[test]
fn factors_multiply_back() {
    let z = Zp::new(101);
    // (x+1)(x+2)(x^2+3)(x^3+x+1) mod 101, built by multiplication.
    let parts: Vec<Vec<u64>> = vec![vec![1, 1], vec![2, 1], vec![3, 0, 1], vec![1, 1, 0, 1]];
    let f = parts.iter().fold(vec![1], |acc, g| mul(&z, &acc, g));
    let fs = factor_squarefree(&z, &f);
    assert_eq!(fs.iter().fold(vec![1], |acc, g| mul(&z, &acc, g)), f);
    for g in &fs {
        let dd = distinct_degree(&z, g);
        assert_eq!(dd.len(), 1);
        assert_eq!(dd[0].1, g.len() - 1, "{g:?} irreducible");
    }
}
