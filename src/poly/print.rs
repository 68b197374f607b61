//! Canonical plain text and LaTeX of polynomials.
//!
//! Text: terms in the ring's order, `-3/2*x^2*y + x - 1`; a coefficient that
//! is not a single signed number is parenthesised, `(2*a + 1)*x`. The same
//! polynomial always prints to the same bytes, and [`super::parse`] reads
//! the text back to the same polynomial.

use super::mono::Mono;
use super::ring::{Poly, PolyRing};
use crate::field::Ring;

fn join_terms(parts: Vec<String>) -> String {
    let mut out = String::new();
    for (i, t) in parts.into_iter().enumerate() {
        if i == 0 {
            out.push_str(&t);
        } else if let Some(rest) = t.strip_prefix('-') {
            out.push_str(" - ");
            out.push_str(rest);
        } else {
            out.push_str(" + ");
            out.push_str(&t);
        }
    }
    out
}

fn mono_text<R: Ring>(ring: &PolyRing<R>, m: Mono) -> Vec<String> {
    (0..ring.nvars())
        .filter_map(|i| match ring.exp(m, i) {
            0 => None,
            1 => Some(ring.vars()[i].clone()),
            e => Some(format!("{}^{}", ring.vars()[i], e)),
        })
        .collect()
}

/// Canonical plain text of `p`.
pub fn to_text<R: Ring>(ring: &PolyRing<R>, p: &Poly<R::Elem>) -> String {
    if p.is_zero() {
        return "0".to_string();
    }
    let k = ring.coeff();
    let parts = p
        .terms()
        .iter()
        .map(|(m, c)| {
            let vars = mono_text(ring, *m);
            if vars.is_empty() {
                let s = k.fmt_elem(c);
                return if k.is_atomic(c) { s } else { format!("({s})") };
            }
            let v = vars.join("*");
            if k.is_one(c) {
                v
            } else if k.is_one(&k.neg(c)) {
                format!("-{v}")
            } else if k.is_atomic(c) {
                format!("{}*{v}", k.fmt_elem(c))
            } else {
                format!("({})*{v}", k.fmt_elem(c))
            }
        })
        .collect();
    join_terms(parts)
}

/// LaTeX of a variable name: `x12` becomes `x_{12}`, `theta` stays.
pub fn latex_var(name: &str) -> String {
    let split = name.find(|c: char| c.is_ascii_digit()).filter(|&i| i > 0);
    match split {
        Some(i) if name[i..].bytes().all(|b| b.is_ascii_digit()) => format!("{}_{{{}}}", &name[..i], &name[i..]),
        _ => name.replace('_', "\\_"),
    }
}

/// LaTeX of `p`.
pub fn to_latex<R: Ring>(ring: &PolyRing<R>, p: &Poly<R::Elem>) -> String {
    if p.is_zero() {
        return "0".to_string();
    }
    let k = ring.coeff();
    let parts = p
        .terms()
        .iter()
        .map(|(m, c)| {
            let vars: Vec<String> = (0..ring.nvars())
                .filter_map(|i| match ring.exp(*m, i) {
                    0 => None,
                    1 => Some(latex_var(&ring.vars()[i])),
                    e => Some(format!("{}^{{{}}}", latex_var(&ring.vars()[i]), e)),
                })
                .collect();
            let cl = k.fmt_latex(c);
            if vars.is_empty() {
                return if k.is_atomic(c) { cl } else { format!("\\left({cl}\\right)") };
            }
            let v = vars.join(" ");
            if k.is_one(c) {
                v
            } else if k.is_one(&k.neg(c)) {
                format!("-{v}")
            } else if k.is_atomic(c) {
                format!("{cl} {v}")
            } else {
                format!("\\left({cl}\\right) {v}")
            }
        })
        .collect();
    join_terms(parts)
}
