//! Parsing the canonical text of [`super::print`] (and hand-written
//! formulas in the same syntax) into polynomials and rational functions
//! over a field.
//!
//! Grammar, loosest binding first:
//!
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*          left-associative
//! unary   := ('-' | '+')* power                  so -x^2 is -(x^2)
//! power   := atom ('^' exponent)?
//! exponent:= integer ('^' integer)*              right-associative: x^2^3 = x^8
//! atom    := number | name '(' text ')' | name | '(' expr ')'
//! number  := digits ('.' digits)? | '.' digits
//! ```
//!
//! Integers have any number of digits ([`Field::from_decimal_str`]); a
//! decimal `12.5` is the exact rational 125/10 (the lexer reads it as one
//! literal); `3/2` is a division. Variables must be variables of the ring
//! ([`Error::UnknownVariable`] otherwise). Exponents are non-negative
//! integer literals: `x^-1` and `x^(2)` are rejected (write `1/x` in a
//! rational function). Implicit multiplication (`2x`, `x y`, `x(y)`) is an
//! error; so is any character outside the syntax. Whitespace is ignored.
//!
//! Errors are [`Error::Parse`] with the 1-based column (in characters) of
//! the offending character (`len + 1` for the end of input) and a short
//! phrase of what was expected; exponent overflow is
//! [`Error::ExponentOverflow`], a zero divisor [`Error::DivisionByZero`].
//! The parser never panics: parentheses nest at most [`MAX_DEPTH`] deep,
//! and powers go through [`pow_checked`].
//!
//! A hook for named constants ([`ConstFn`]) lets number fields read
//! `sqrt(2)` or the name of a generator: see [`parse_with`]. Parsing runs
//! in two passes: the text becomes an [`Expr`] (syntax only), which a
//! front end may inspect for its names and `sqrt(n)` radicands before it
//! evaluates the tree in the ring it chose. A call `name(…)` is always a
//! call, so a variable named `sqrt` does not shadow `sqrt(2)`.

use super::ratfun::{exact_quotient, pow_checked, Frac, RatFunc, RatFuncField};
use super::ring::{Poly, PolyRing};
use crate::error::{Error, Result};
use crate::field::{Field, RationalField, Ring};

/// The deepest nesting of parentheses the parser accepts (a guard for its
/// recursion).
pub const MAX_DEPTH: usize = 100;

/// The named-constant hook of [`parse_with`] and [`parse_ratfun_with`].
///
/// It is called with `(name, Some(arg))` for `name(arg)` and with
/// `(name, None)` for a bare `name`, whenever `name` is not a variable of
/// the ring; `arg` is the raw text between the matching parentheses. It
/// returns `None` when it does not know the name (the parser then reports
/// [`Error::Parse`] at the name for a call, [`Error::UnknownVariable`] for
/// a bare name), `Some(Ok(c))` for the constant `c`, or `Some(Err(e))` to
/// fail; an [`Error::Parse`] whose `at` counts columns within `arg` is
/// shifted to the column in the whole text.
pub type ConstFn<'a, E> = dyn Fn(&str, Option<&str>) -> Option<Result<E>> + 'a;

/// Parse a polynomial of `ring`. A division by a nonzero constant is
/// fine; by a non-constant polynomial it is an [`Error::Parse`] at the
/// divisor (use [`parse_ratfun`]); by zero, [`Error::DivisionByZero`].
pub fn parse<F: Field>(ring: &PolyRing<F>, text: &str) -> Result<Poly<F::Elem>> {
    parse_with(ring, text, &|_, _| None)
}

/// [`parse`] with a hook for named constants (see [`ConstFn`]).
pub fn parse_with<F: Field>(ring: &PolyRing<F>, text: &str, consts: &ConstFn<'_, F::Elem>) -> Result<Poly<F::Elem>> {
    Expr::parse(text)?.eval_with(ring, consts)
}

/// Parse a rational function over `ring`; `1/(x - x)` is
/// [`Error::DivisionByZero`].
pub fn parse_ratfun<F: RationalField>(ring: &PolyRing<F>, text: &str) -> Result<RatFunc<F::Elem>> {
    parse_ratfun_with(ring, text, &|_, _| None)
}

/// [`parse_ratfun`] with a hook for named constants (see [`ConstFn`]).
pub fn parse_ratfun_with<F: RationalField>(
    ring: &PolyRing<F>,
    text: &str,
    consts: &ConstFn<'_, F::Elem>,
) -> Result<RatFunc<F::Elem>> {
    let expr = Expr::parse(text)?;
    let field = RatFuncField::new(ring.clone());
    Eval { ring, sem: RatSem { field: &field }, consts }.eval(&expr)
}

/// Parse a quotient of polynomials over any field (number fields
/// included), as an unreduced [`Frac`] with a nonzero
/// denominator: the fraction is folded only where that is free (a
/// constant denominator, or one that divides the numerator exactly). Used
/// where [`parse_ratfun`]'s rational normal form is not available.
/// `1/(x - x)` is [`Error::DivisionByZero`].
pub fn parse_fraction_with<F: Field>(
    ring: &PolyRing<F>,
    text: &str,
    consts: &ConstFn<'_, F::Elem>,
) -> Result<Frac<F::Elem>> {
    Expr::parse(text)?.eval_fraction_with(ring, consts)
}

/// What the parser builds: the operations of polynomials or of rational
/// functions, with the errors each allows.
trait Sem<F: Field> {
    type V;
    fn constant(&self, c: F::Elem) -> Self::V;
    fn var(&self, i: usize) -> Self::V;
    /// The signed sum of `parts` (`true` marks a subtracted part), all at
    /// once so that a long sum costs one sort, not one merge per term.
    fn sum(&self, parts: Vec<(bool, Self::V)>) -> Result<Self::V>;
    fn neg(&self, a: &Self::V) -> Self::V;
    fn mul(&self, a: &Self::V, b: &Self::V) -> Result<Self::V>;
    /// `a / b`; `at` is the column of the divisor.
    fn div(&self, a: &Self::V, b: &Self::V, at: usize) -> Result<Self::V>;
    fn pow(&self, a: &Self::V, e: u64) -> Result<Self::V>;
    /// Whether `a` is 0, 1 or -1 (so that any power is known by parity).
    fn is_trivial(&self, a: &Self::V) -> bool;
}

struct PolySem<'a, F: Field> {
    ring: &'a PolyRing<F>,
}

impl<F: Field> Sem<F> for PolySem<'_, F> {
    type V = Poly<F::Elem>;
    fn constant(&self, c: F::Elem) -> Self::V {
        self.ring.constant(c)
    }
    fn var(&self, i: usize) -> Self::V {
        self.ring.gen(i)
    }
    fn sum(&self, parts: Vec<(bool, Self::V)>) -> Result<Self::V> {
        if parts.len() == 1 && !parts[0].0 {
            return Ok(parts.into_iter().next().expect("one part").1);
        }
        let k = self.ring.coeff();
        let terms = parts
            .into_iter()
            .flat_map(|(negative, p)| p.terms.into_iter().map(move |(m, c)| (m, if negative { k.neg(&c) } else { c })))
            .collect();
        Ok(self.ring.from_packed(terms))
    }
    fn neg(&self, a: &Self::V) -> Self::V {
        self.ring.neg(a)
    }
    fn mul(&self, a: &Self::V, b: &Self::V) -> Result<Self::V> {
        self.ring.try_mul(a, b)
    }
    fn div(&self, a: &Self::V, b: &Self::V, at: usize) -> Result<Self::V> {
        match self.ring.as_constant(b) {
            Some(c) => Ok(self.ring.scale(a, &self.ring.coeff().inv(&c)?)),
            None => Err(Error::Parse { at, expected: "a constant divisor".to_string() }),
        }
    }
    fn pow(&self, a: &Self::V, e: u64) -> Result<Self::V> {
        pow_checked(self.ring, a, e)
    }
    fn is_trivial(&self, a: &Self::V) -> bool {
        let k = self.ring.coeff();
        self.ring.as_constant(a).is_some_and(|c| k.is_zero(&c) || k.is_one(&c) || k.is_one(&k.neg(&c)))
    }
}

struct RatSem<'a, F: RationalField> {
    field: &'a RatFuncField<F>,
}

impl<F: RationalField> Sem<F> for RatSem<'_, F> {
    type V = RatFunc<F::Elem>;
    fn constant(&self, c: F::Elem) -> Self::V {
        self.field.constant(c)
    }
    fn var(&self, i: usize) -> Self::V {
        self.field.from_poly(self.field.ring().gen(i))
    }
    fn sum(&self, parts: Vec<(bool, Self::V)>) -> Result<Self::V> {
        let mut parts = parts.into_iter();
        let (negative, first) = parts.next().expect("a sum has a part");
        let mut acc = if negative { self.field.neg(&first) } else { first };
        for (negative, p) in parts {
            acc = if negative { self.field.try_sub(&acc, &p)? } else { self.field.try_add(&acc, &p)? };
        }
        Ok(acc)
    }
    fn neg(&self, a: &Self::V) -> Self::V {
        self.field.neg(a)
    }
    fn mul(&self, a: &Self::V, b: &Self::V) -> Result<Self::V> {
        self.field.try_mul(a, b)
    }
    fn div(&self, a: &Self::V, b: &Self::V, _at: usize) -> Result<Self::V> {
        self.field.div(a, b)
    }
    fn pow(&self, a: &Self::V, e: u64) -> Result<Self::V> {
        let r = self.field.ring();
        self.field.frac(pow_checked(r, a.numerator(), e)?, pow_checked(r, a.denominator(), e)?)
    }
    fn is_trivial(&self, a: &Self::V) -> bool {
        let r = self.field.ring();
        r.is_one(a.denominator()) && PolySem { ring: r }.is_trivial(a.numerator())
    }
}

struct FracSem<'a, F: Field> {
    ring: &'a PolyRing<F>,
}

impl<F: Field> FracSem<'_, F> {
    /// Fold a fraction where that is free: a constant denominator into the
    /// numerator, an exact quotient into a polynomial.
    fn fold(&self, n: Poly<F::Elem>, d: Poly<F::Elem>) -> Result<Frac<F::Elem>> {
        let r = self.ring;
        if d.is_zero() {
            return Err(Error::DivisionByZero);
        }
        if let Some(c) = r.as_constant(&d) {
            return Ok(Frac::from_poly(r, r.scale(&n, &r.coeff().inv(&c)?)));
        }
        if let Some(q) = exact_quotient(r, &n, &d) {
            return Ok(Frac::from_poly(r, q));
        }
        Ok(Frac::new(n, d))
    }
}

impl<F: Field> Sem<F> for FracSem<'_, F> {
    type V = Frac<F::Elem>;
    fn constant(&self, c: F::Elem) -> Self::V {
        Frac::from_poly(self.ring, self.ring.constant(c))
    }
    fn var(&self, i: usize) -> Self::V {
        Frac::from_poly(self.ring, self.ring.gen(i))
    }
    fn sum(&self, parts: Vec<(bool, Self::V)>) -> Result<Self::V> {
        let r = self.ring;
        let mut acc: Option<Self::V> = None;
        for (negative, Frac { num: n, den: d }) in parts {
            let n = if negative { r.neg(&n) } else { n };
            acc = Some(match acc {
                None => Frac::new(n, d),
                Some(a) if a.den == d => Frac::new(r.add(&a.num, &n), d),
                Some(a) => {
                    let num = r.add(&r.try_mul(&a.num, &d)?, &r.try_mul(&n, &a.den)?);
                    Frac::new(num, r.try_mul(&a.den, &d)?)
                }
            });
        }
        let Frac { num, den } = acc.expect("a sum has a part");
        self.fold(num, den)
    }
    fn neg(&self, a: &Self::V) -> Self::V {
        Frac::new(self.ring.neg(&a.num), a.den.clone())
    }
    fn mul(&self, a: &Self::V, b: &Self::V) -> Result<Self::V> {
        let r = self.ring;
        self.fold(r.try_mul(&a.num, &b.num)?, r.try_mul(&a.den, &b.den)?)
    }
    fn div(&self, a: &Self::V, b: &Self::V, _at: usize) -> Result<Self::V> {
        let r = self.ring;
        if b.num.is_zero() {
            return Err(Error::DivisionByZero);
        }
        self.fold(r.try_mul(&a.num, &b.den)?, r.try_mul(&a.den, &b.num)?)
    }
    fn pow(&self, a: &Self::V, e: u64) -> Result<Self::V> {
        let r = self.ring;
        Ok(Frac::new(pow_checked(r, &a.num, e)?, pow_checked(r, &a.den, e)?))
    }
    fn is_trivial(&self, a: &Self::V) -> bool {
        self.ring.is_one(&a.den) && PolySem { ring: self.ring }.is_trivial(&a.num)
    }
}

/// A parsed expression: the syntax tree of the grammar above, before any
/// name is resolved. Parsing once and then asking the tree which names and
/// calls it holds ([`Expr::names`], [`Expr::calls`],
/// [`Expr::sqrt_radicands`]) lets a front end choose the ring and the
/// coefficient field (Q or Q(√n)) before it evaluates ([`Expr::eval_with`]
/// and friends), instead of scanning the text by hand.
///
/// Columns are 1-based, in characters, as in [`Error::Parse`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Expr {
    /// A non-negative literal: integer digits and, for a decimal `12.5`,
    /// the digits after the point (empty for an integer). Exact: `12.5`
    /// is 125/10.
    Num {
        /// The digits before the point.
        int: String,
        /// The digits after the point.
        frac: String,
        /// Column of the first digit.
        at: usize,
    },
    /// A bare name: a variable of the ring or a named constant.
    Name {
        /// The name.
        name: String,
        /// Column of its first character.
        at: usize,
    },
    /// `name(arg)`: a call of a named function, with the raw argument text.
    Call {
        /// The function name.
        name: String,
        /// The raw text between the matching parentheses.
        arg: String,
        /// Column of the name.
        at: usize,
        /// Column of the opening parenthesis.
        open: usize,
    },
    /// A signed sum (`true` marks a subtracted part).
    Sum(Vec<(bool, Expr)>),
    /// A left-associative chain of products and quotients: the first
    /// factor, then `(is_division, operand, column of the operand)`.
    Product(Box<Expr>, Vec<(bool, Expr, usize)>),
    /// A negation.
    Neg(Box<Expr>),
    /// A base and its exponent tower `d1 ^ d2 ^ …` (decimal literals with
    /// their columns), right-associative.
    Pow(Box<Expr>, Vec<(String, usize)>),
}

/// One call `name(arg)` found in an expression (see [`Expr::calls`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Call<'a> {
    /// The function name.
    pub name: &'a str,
    /// The raw argument text.
    pub arg: &'a str,
    /// Column of the name.
    pub at: usize,
    /// Column of the first character of the argument.
    pub arg_at: usize,
}

/// The largest radicand [`Expr::sqrt_radicands`] accepts (exclusive; for
/// `sqrt(p/q)` the bound is on p·q).
pub const MAX_RADICAND: u64 = 1 << 40;

/// The argument of a call `sqrt(a)` as `(p, q)` with a = p/q: a positive
/// integer literal n gives (n, 1), a fraction `p/q` of positive integer
/// literals (digits only, spaces around `/` allowed) gives (p, q); `None`
/// when a is neither or p·q is not below [`MAX_RADICAND`]. Then
/// √a = √(p·q)/q: every front end evaluates a root as the root of the
/// integer p·q over q, so `sqrt(1/2)` is √2/2 in Q(√2).
pub fn sqrt_argument(arg: &str) -> Option<(u64, u64)> {
    let int = |t: &str| -> Option<u64> {
        let t = t.trim();
        (!t.is_empty() && t.bytes().all(|b| b.is_ascii_digit())).then(|| t.parse().ok()).flatten()
    };
    let (p, q) = match arg.split_once('/') {
        Some((p, q)) => (int(p)?, int(q)?),
        None => (int(arg)?, 1),
    };
    (p > 0 && q > 0 && p.checked_mul(q)? < MAX_RADICAND).then_some((p, q))
}

impl Expr {
    /// Parse `text` into a syntax tree. Errors: [`Error::Parse`] for
    /// anything outside the grammar (with its column), nesting deeper than
    /// [`MAX_DEPTH`].
    pub fn parse(text: &str) -> Result<Expr> {
        let mut p = Lexer { chars: text.chars().collect(), pos: 0, depth: 0 };
        let parsed = p.expr().and_then(|e| {
            let (tok, col, _) = p.peek();
            if tok != Tok::End {
                return perr(col, "an operator or end of input");
            }
            Ok(e)
        });
        parsed.map_err(|e| scientific_hint(&p.chars, e))
    }

    /// Every part of the tree, depth first, left to right.
    fn visit<'a>(&'a self, f: &mut dyn FnMut(&'a Expr)) {
        f(self);
        match self {
            Expr::Num { .. } | Expr::Name { .. } | Expr::Call { .. } => {}
            Expr::Sum(parts) => parts.iter().for_each(|(_, e)| e.visit(f)),
            Expr::Product(first, rest) => {
                first.visit(f);
                rest.iter().for_each(|(_, e, _)| e.visit(f));
            }
            Expr::Neg(e) | Expr::Pow(e, _) => e.visit(f),
        }
    }

    /// The bare names (not calls), in order of first appearance, each once.
    pub fn names(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        self.visit(&mut |e| {
            if let Expr::Name { name, .. } = e {
                if !out.contains(name) {
                    out.push(name.clone());
                }
            }
        });
        out
    }

    /// The calls `name(arg)`, left to right (the argument text is not
    /// searched for further calls).
    pub fn calls(&self) -> Vec<Call<'_>> {
        let mut out = Vec::new();
        self.visit(&mut |e| {
            if let Expr::Call { name, arg, at, open } = e {
                out.push(Call { name, arg, at: *at, arg_at: open + 1 });
            }
        });
        out
    }

    /// The radicands of the calls `sqrt(a)`, left to right, under the one
    /// rule every command uses ([`sqrt_argument`]): a is a positive
    /// integer literal n, or a fraction p/q of positive integer literals,
    /// with n (or p·q) below [`MAX_RADICAND`]; the radicand reported is n
    /// (or p·q, since √(p/q) = √(p·q)/q lies in the same field). A call of
    /// any other function is an [`Error::Parse`] at its name; a bad
    /// radicand one at its argument.
    pub fn sqrt_radicands(&self) -> Result<Vec<u64>> {
        let mut out = Vec::new();
        for c in self.calls() {
            if c.name != "sqrt" {
                return perr(c.at, "a variable or sqrt(n)");
            }
            let lead = c.arg.chars().take_while(|ch| ch.is_whitespace()).count();
            match sqrt_argument(c.arg) {
                Some((p, q)) => out.push(p * q),
                None => return perr(
                    c.arg_at + lead,
                    "a positive integer or a fraction p/q of positive integers (n or p*q below 2^40) inside sqrt(...)",
                ),
            }
        }
        Ok(out)
    }

    /// Upper bounds `(numerator, denominator)` of the total degrees of
    /// the expression as a fraction, with every bare name counted as a
    /// variable (degree 1) and every call as a constant; saturating. Cheap
    /// (no arithmetic on polynomials), so a front end can refuse an input
    /// such as `(x + 1)^100000` before expanding it.
    pub fn degree_bound(&self) -> (u64, u64) {
        match self {
            Expr::Num { .. } | Expr::Call { .. } => (0, 0),
            Expr::Name { .. } => (1, 0),
            Expr::Sum(parts) => parts.iter().map(|(_, e)| e.degree_bound()).fold((0, 0), |(an, ad), (bn, bd)| {
                (an.saturating_add(bd).max(bn.saturating_add(ad)), ad.saturating_add(bd))
            }),
            Expr::Product(first, rest) => rest.iter().fold(first.degree_bound(), |(an, ad), (div, e, _)| {
                let (bn, bd) = e.degree_bound();
                if *div {
                    (an.saturating_add(bd), ad.saturating_add(bn))
                } else {
                    (an.saturating_add(bn), ad.saturating_add(bd))
                }
            }),
            Expr::Neg(e) => e.degree_bound(),
            Expr::Pow(base, tower) => {
                let (n, d) = base.degree_bound();
                let digits: Vec<String> = tower.iter().map(|(d, _)| d.clone()).collect();
                let e = fold_tower(&digits).0.unwrap_or(u64::MAX);
                (n.saturating_mul(e), d.saturating_mul(e))
            }
        }
    }

    /// An upper bound of the number of terms of the expression expanded
    /// as a polynomial in `nvars` variables (bare names; calls and numbers
    /// are constants), saturating: a sum adds, a product multiplies, a
    /// power of a t-term base to the e is at most C(t + e − 1, e), and
    /// nothing exceeds the monomials of its degree bound, C(nvars + d,
    /// nvars). Cheap, so that `(x + y + z)^2000` is refused before its
    /// expansion.
    pub fn term_bound(&self, nvars: u64) -> u64 {
        let cap = |e: &Expr, t: u64| t.min(binomial(nvars.saturating_add(e.degree_bound().0), nvars));
        match self {
            Expr::Num { .. } | Expr::Call { .. } | Expr::Name { .. } => 1,
            Expr::Sum(parts) => {
                let t = parts.iter().fold(0u64, |acc, (_, e)| acc.saturating_add(e.term_bound(nvars)));
                cap(self, t)
            }
            Expr::Product(first, rest) => {
                let t =
                    rest.iter().fold(first.term_bound(nvars), |acc, (_, e, _)| acc.saturating_mul(e.term_bound(nvars)));
                cap(self, t)
            }
            Expr::Neg(e) => e.term_bound(nvars),
            Expr::Pow(base, tower) => {
                let t = base.term_bound(nvars);
                let digits: Vec<String> = tower.iter().map(|(d, _)| d.clone()).collect();
                // A tower of 2^64 or more is left to the evaluator, which
                // refuses it by name.
                let Some(e) = fold_tower(&digits).0 else { return t };
                if t <= 1 || e <= 1 {
                    return if e == 0 { 1 } else { t };
                }
                cap(self, binomial(t.saturating_add(e - 1), e))
            }
        }
    }

    /// Upper bounds `(numerator, denominator)` of the bit lengths of the
    /// expression's value as a rational number, with names and calls
    /// counted as 1 bit (so the bound is meant for constant expressions);
    /// saturating. Cheap (no arithmetic on numbers), so a front end can
    /// refuse an input such as `(10^1000)^100000` before evaluating it: a
    /// literal of n digits has at most ⌈n·log2 10⌉ bits, a sum adds a bit
    /// per part to the largest cross product, a product adds the bits, a
    /// power multiplies them.
    pub fn bit_bound(&self) -> (u64, u64) {
        let digit_bits = |n: usize| (n as u64).saturating_mul(3322).div_ceil(1000).max(1);
        match self {
            Expr::Num { int, frac, .. } => {
                let num = digit_bits(int.len() + frac.len());
                (num, if frac.is_empty() { 1 } else { digit_bits(frac.len() + 1) })
            }
            Expr::Name { .. } | Expr::Call { .. } => (1, 1),
            Expr::Sum(parts) => {
                let bounds: Vec<(u64, u64)> = parts.iter().map(|(_, e)| e.bit_bound()).collect();
                let den = bounds.iter().fold(0u64, |acc, b| acc.saturating_add(b.1));
                let widest = bounds.iter().map(|b| b.0.saturating_add(den - b.1)).max().unwrap_or(0);
                (widest.saturating_add(bounds.len() as u64), den)
            }
            Expr::Product(first, rest) => rest.iter().fold(first.bit_bound(), |(an, ad), (div, e, _)| {
                let (bn, bd) = e.bit_bound();
                if *div {
                    (an.saturating_add(bd), ad.saturating_add(bn))
                } else {
                    (an.saturating_add(bn), ad.saturating_add(bd))
                }
            }),
            Expr::Neg(e) => e.bit_bound(),
            Expr::Pow(base, tower) => {
                let (n, d) = base.bit_bound();
                let digits: Vec<String> = tower.iter().map(|(d, _)| d.clone()).collect();
                let e = fold_tower(&digits).0.unwrap_or(u64::MAX);
                (n.saturating_mul(e), d.saturating_mul(e))
            }
        }
    }

    /// Evaluate as a polynomial of `ring` (see [`parse_with`]).
    pub fn eval_with<F: Field>(&self, ring: &PolyRing<F>, consts: &ConstFn<'_, F::Elem>) -> Result<Poly<F::Elem>> {
        Eval { ring, sem: PolySem { ring }, consts }.eval(self)
    }

    /// Evaluate as an unreduced fraction over `ring` (see
    /// [`parse_fraction_with`]).
    pub fn eval_fraction_with<F: Field>(
        &self,
        ring: &PolyRing<F>,
        consts: &ConstFn<'_, F::Elem>,
    ) -> Result<Frac<F::Elem>> {
        Eval { ring, sem: FracSem { ring }, consts }.eval(self)
    }
}

/// A token of the input.
#[derive(Clone, Debug, PartialEq)]
enum Tok {
    /// Digits, with at most one decimal point between digits.
    Num(String),
    Ident(String),
    Op(char),
    LParen,
    RParen,
    End,
    /// A character outside the syntax.
    Bad,
}

/// The syntax pass: characters to an [`Expr`].
struct Lexer {
    chars: Vec<char>,
    pos: usize,
    depth: usize,
}

fn perr<T>(at: usize, expected: &str) -> Result<T> {
    Err(Error::Parse { at, expected: expected.to_string() })
}

impl Lexer {
    /// The next token, its 1-based column and the index just after it,
    /// without consuming it.
    fn peek(&self) -> (Tok, usize, usize) {
        let mut i = self.pos;
        while i < self.chars.len() && self.chars[i].is_whitespace() {
            i += 1;
        }
        let col = i + 1;
        let Some(&c) = self.chars.get(i) else {
            return (Tok::End, col, i);
        };
        let run = |from: usize, pred: fn(char) -> bool| {
            let mut j = from;
            while j < self.chars.len() && pred(self.chars[j]) {
                j += 1;
            }
            j
        };
        let digit_at = |j: usize| self.chars.get(j).is_some_and(|c| c.is_ascii_digit());
        match c {
            '0'..='9' => {
                let mut j = run(i, |c| c.is_ascii_digit());
                // A decimal point between digits: `12.5` (exact, 125/10).
                if self.chars.get(j) == Some(&'.') && digit_at(j + 1) {
                    j = run(j + 1, |c| c.is_ascii_digit());
                }
                (Tok::Num(self.chars[i..j].iter().collect()), col, j)
            }
            '.' if digit_at(i + 1) => {
                let j = run(i + 1, |c| c.is_ascii_digit());
                (Tok::Num(self.chars[i..j].iter().collect()), col, j)
            }
            c if c.is_ascii_alphabetic() || c == '_' => {
                let j = run(i, |c| c.is_ascii_alphanumeric() || c == '_');
                (Tok::Ident(self.chars[i..j].iter().collect()), col, j)
            }
            '+' | '-' | '*' | '/' | '^' => (Tok::Op(c), col, i + 1),
            '(' => (Tok::LParen, col, i + 1),
            ')' => (Tok::RParen, col, i + 1),
            _ => (Tok::Bad, col, i + 1),
        }
    }

    fn next(&mut self) -> (Tok, usize) {
        let (t, col, end) = self.peek();
        self.pos = end;
        (t, col)
    }

    fn peek_op(&self) -> Option<char> {
        match self.peek().0 {
            Tok::Op(c) => Some(c),
            _ => None,
        }
    }

    fn expr(&mut self) -> Result<Expr> {
        let mut parts = vec![(false, self.term()?)];
        while let Some(op @ ('+' | '-')) = self.peek_op() {
            self.next();
            parts.push((op == '-', self.term()?));
        }
        Ok(if parts.len() == 1 && !parts[0].0 { parts.pop().expect("one part").1 } else { Expr::Sum(parts) })
    }

    fn term(&mut self) -> Result<Expr> {
        let first = self.unary()?;
        let mut rest = Vec::new();
        while let Some(op @ ('*' | '/')) = self.peek_op() {
            self.next();
            let at = self.peek().1;
            rest.push((op == '/', self.unary()?, at));
        }
        Ok(if rest.is_empty() { first } else { Expr::Product(Box::new(first), rest) })
    }

    fn unary(&mut self) -> Result<Expr> {
        let mut negative = false;
        while let Some(op @ ('+' | '-')) = self.peek_op() {
            self.next();
            negative ^= op == '-';
        }
        let v = self.power()?;
        Ok(if negative { Expr::Neg(Box::new(v)) } else { v })
    }

    fn power(&mut self) -> Result<Expr> {
        let base = self.atom()?;
        if self.peek_op() != Some('^') {
            return Ok(base);
        }
        let mut tower = Vec::new();
        loop {
            self.next();
            match self.next() {
                (Tok::Num(d), col) if !d.contains('.') => tower.push((d, col)),
                (_, col) => return perr(col, "a non-negative integer exponent"),
            }
            if self.peek_op() != Some('^') {
                break;
            }
        }
        Ok(Expr::Pow(Box::new(base), tower))
    }

    fn atom(&mut self) -> Result<Expr> {
        let (tok, col) = self.next();
        match tok {
            Tok::Num(d) => {
                let (int, frac) = d.split_once('.').unwrap_or((&d, ""));
                Ok(Expr::Num { int: int.to_string(), frac: frac.to_string(), at: col })
            }
            Tok::Ident(name) => {
                if self.peek().0 == Tok::LParen {
                    let (_, open) = self.next();
                    let arg = self.call_argument()?;
                    Ok(Expr::Call { name, arg, at: col, open })
                } else {
                    Ok(Expr::Name { name, at: col })
                }
            }
            Tok::LParen => {
                if self.depth >= MAX_DEPTH {
                    return perr(col, &format!("at most {MAX_DEPTH} nested parentheses"));
                }
                self.depth += 1;
                let v = self.expr()?;
                self.depth -= 1;
                match self.next() {
                    (Tok::RParen, _) => Ok(v),
                    (_, col) => perr(col, "an operator or `)`"),
                }
            }
            _ => perr(col, "an operand"),
        }
    }

    /// The raw text up to the `)` matching the `(` just consumed.
    fn call_argument(&mut self) -> Result<String> {
        let start = self.pos;
        let mut depth = 1usize;
        for j in start..self.chars.len() {
            match self.chars[j] {
                '(' => depth += 1,
                ')' => {
                    depth -= 1;
                    if depth == 0 {
                        self.pos = j + 1;
                        return Ok(self.chars[start..j].iter().collect());
                    }
                }
                _ => {}
            }
        }
        perr(self.chars.len() + 1, "`)`")
    }
}

/// The evaluation pass: an [`Expr`] to a value of `S`, names resolved in
/// `ring` first, then by the hook.
struct Eval<'a, F: Field, S: Sem<F>> {
    ring: &'a PolyRing<F>,
    sem: S,
    consts: &'a ConstFn<'a, F::Elem>,
}

impl<F: Field, S: Sem<F>> Eval<'_, F, S> {
    fn eval(&self, e: &Expr) -> Result<S::V> {
        match e {
            Expr::Num { int, frac, at } => {
                let k = self.ring.coeff();
                let digits = format!("{int}{frac}");
                let Some(mut c) = k.from_decimal_str(&digits) else { return perr(*at, "a number") };
                if !frac.is_empty() {
                    let scale = k.from_decimal_str(&format!("1{}", "0".repeat(frac.len())));
                    let Some(scale) = scale else { return perr(*at, "a number") };
                    c = k.div(&c, &scale)?;
                }
                Ok(self.sem.constant(c))
            }
            Expr::Name { name, .. } => match self.ring.var_index(name) {
                Some(i) => Ok(self.sem.var(i)),
                None => match (self.consts)(name, None) {
                    None => Err(Error::UnknownVariable { name: name.clone() }),
                    Some(r) => r.map(|c| self.sem.constant(c)),
                },
            },
            Expr::Call { name, arg, at, open } => match (self.consts)(name, Some(arg.as_str())) {
                // `x(y)` with `x` a variable: implicit multiplication.
                None if self.ring.var_index(name).is_some() => perr(*open, "an operator or end of input"),
                None => perr(*at, "a variable of the ring or a known function"),
                Some(Ok(c)) => Ok(self.sem.constant(c)),
                Some(Err(Error::Parse { at, expected })) => Err(Error::Parse { at: at + open, expected }),
                Some(Err(e)) => Err(e),
            },
            Expr::Sum(parts) => {
                let vals = parts.iter().map(|(neg, p)| Ok((*neg, self.eval(p)?))).collect::<Result<Vec<_>>>()?;
                self.sem.sum(vals)
            }
            Expr::Product(first, rest) => {
                let mut v = self.eval(first)?;
                for (div, operand, at) in rest {
                    let t = self.eval(operand)?;
                    v = if *div { self.sem.div(&v, &t, *at)? } else { self.sem.mul(&v, &t)? };
                }
                Ok(v)
            }
            Expr::Neg(inner) => Ok(self.sem.neg(&self.eval(inner)?)),
            Expr::Pow(base, tower) => {
                let base = self.eval(base)?;
                let digits: Vec<String> = tower.iter().map(|(d, _)| d.clone()).collect();
                let (value, odd) = fold_tower(&digits);
                match value {
                    Some(e) => self.sem.pow(&base, e),
                    // Beyond u64: only 0, 1 and -1 have such powers.
                    None if self.sem.is_trivial(&base) => self.sem.pow(&base, if odd { 1 } else { 2 }),
                    None => self.sem.pow(&base, u64::MAX),
                }
            }
        }
    }
}

/// The value of a tower `d1 ^ d2 ^ … ^ dn` of decimal literals, folded
/// from the right: `(Some(v), _)` when it fits in `u64`, `(None, odd)`
/// beyond, with `odd` its parity (the tower is then at least 2^64).
/// The binomial coefficient C(n, k), saturating at `u64::MAX`.
fn binomial(n: u64, k: u64) -> u64 {
    if k > n {
        return 0;
    }
    let k = k.min(n - k);
    let mut acc: u128 = 1;
    for i in 0..k {
        // Exact: C(n, i)·(n − i) = C(n, i + 1)·(i + 1).
        acc = acc * u128::from(n - i) / u128::from(i + 1);
        if acc > u128::from(u64::MAX) {
            return u64::MAX;
        }
    }
    acc as u64
}

/// A parse error at the `e` of a number in scientific notation (`1e30`,
/// `2.5E-3`) says that the notation is not accepted and what to write.
fn scientific_hint(chars: &[char], e: Error) -> Error {
    if let Error::Parse { at, .. } = &e {
        let i = at.saturating_sub(1);
        let is_e = chars.get(i).is_some_and(|c| *c == 'e' || *c == 'E');
        let after_digit = i > 0 && chars[i - 1].is_ascii_digit();
        let digit = |j: usize| chars.get(j).is_some_and(|c| c.is_ascii_digit());
        let exponent = digit(i + 1) || (chars.get(i + 1).is_some_and(|c| *c == '+' || *c == '-') && digit(i + 2));
        if is_e && after_digit && exponent {
            return Error::Parse {
                at: *at,
                expected:
                    "an operator (scientific notation such as 1e30 is not accepted: write 10^30, or 25/10^4 for 2.5e-3)"
                        .to_string(),
            };
        }
    }
    e
}

fn fold_tower(tower: &[String]) -> (Option<u64>, bool) {
    let lit = |d: &String| (d.parse::<u64>().ok(), d.ends_with(['1', '3', '5', '7', '9']));
    let (mut value, mut odd) = lit(tower.last().expect("a tower has a literal"));
    for d in tower.iter().rev().skip(1) {
        let (b, b_odd) = lit(d);
        (value, odd) = match (b, value) {
            (_, Some(0)) => (Some(1), true),
            (Some(0), _) => (Some(0), false),
            (Some(1), _) => (Some(1), true),
            (Some(b), Some(e)) => (u32::try_from(e).ok().and_then(|e| b.checked_pow(e)), b_odd),
            _ => (None, b_odd),
        };
    }
    (value, odd)
}
