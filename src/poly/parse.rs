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
//! atom    := integer | variable | name '(' text ')' | name | '(' expr ')'
//! ```
//!
//! Integers have any number of digits ([`Field::from_decimal_str`]); `3/2`
//! is a division. Variables must be variables of the ring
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
//! `sqrt(2)` or the name of a generator: see [`parse_with`].

use super::ratfun::{exact_quotient, pow_checked, RatFunc, RatFuncField};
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
    Parser::new(text, ring, PolySem { ring }, consts).run()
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
    let field = RatFuncField::new(ring.clone());
    Parser::new(text, ring, RatSem { field: &field }, consts).run()
}

/// Parse a quotient of polynomials over any field (number fields
/// included), as an unreduced pair `(numerator, denominator)` with a
/// nonzero denominator: the fraction is folded only where that is free (a
/// constant denominator, or one that divides the numerator exactly). Used
/// where [`parse_ratfun`]'s rational normal form is not available.
/// `1/(x - x)` is [`Error::DivisionByZero`].
pub fn parse_fraction_with<F: Field>(
    ring: &PolyRing<F>,
    text: &str,
    consts: &ConstFn<'_, F::Elem>,
) -> Result<FracPair<F::Elem>> {
    Parser::new(text, ring, FracSem { ring }, consts).run()
}

/// A fraction as an unreduced (numerator, denominator) pair.
pub type FracPair<E> = (Poly<E>, Poly<E>);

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
    fn fold(&self, n: Poly<F::Elem>, d: Poly<F::Elem>) -> Result<FracPair<F::Elem>> {
        let r = self.ring;
        if d.is_zero() {
            return Err(Error::DivisionByZero);
        }
        if let Some(c) = r.as_constant(&d) {
            return Ok((r.scale(&n, &r.coeff().inv(&c)?), r.one()));
        }
        if let Some(q) = exact_quotient(r, &n, &d) {
            return Ok((q, r.one()));
        }
        Ok((n, d))
    }
}

impl<F: Field> Sem<F> for FracSem<'_, F> {
    type V = FracPair<F::Elem>;
    fn constant(&self, c: F::Elem) -> Self::V {
        (self.ring.constant(c), self.ring.one())
    }
    fn var(&self, i: usize) -> Self::V {
        (self.ring.gen(i), self.ring.one())
    }
    fn sum(&self, parts: Vec<(bool, Self::V)>) -> Result<Self::V> {
        let r = self.ring;
        let mut acc: Option<Self::V> = None;
        for (negative, (n, d)) in parts {
            let n = if negative { r.neg(&n) } else { n };
            acc = Some(match acc {
                None => (n, d),
                Some((an, ad)) if ad == d => (r.add(&an, &n), d),
                Some((an, ad)) => {
                    let num = r.add(&r.try_mul(&an, &d)?, &r.try_mul(&n, &ad)?);
                    (num, r.try_mul(&ad, &d)?)
                }
            });
        }
        let (n, d) = acc.expect("a sum has a part");
        self.fold(n, d)
    }
    fn neg(&self, a: &Self::V) -> Self::V {
        (self.ring.neg(&a.0), a.1.clone())
    }
    fn mul(&self, a: &Self::V, b: &Self::V) -> Result<Self::V> {
        let r = self.ring;
        self.fold(r.try_mul(&a.0, &b.0)?, r.try_mul(&a.1, &b.1)?)
    }
    fn div(&self, a: &Self::V, b: &Self::V, _at: usize) -> Result<Self::V> {
        let r = self.ring;
        if b.0.is_zero() {
            return Err(Error::DivisionByZero);
        }
        self.fold(r.try_mul(&a.0, &b.1)?, r.try_mul(&a.1, &b.0)?)
    }
    fn pow(&self, a: &Self::V, e: u64) -> Result<Self::V> {
        let r = self.ring;
        Ok((pow_checked(r, &a.0, e)?, pow_checked(r, &a.1, e)?))
    }
    fn is_trivial(&self, a: &Self::V) -> bool {
        self.ring.is_one(&a.1) && PolySem { ring: self.ring }.is_trivial(&a.0)
    }
}

/// A token of the input.
#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(String),
    Ident(String),
    Op(char),
    LParen,
    RParen,
    End,
    /// A character outside the syntax.
    Bad,
}

struct Parser<'a, F: Field, S: Sem<F>> {
    chars: Vec<char>,
    pos: usize,
    depth: usize,
    ring: &'a PolyRing<F>,
    sem: S,
    consts: &'a ConstFn<'a, F::Elem>,
}

fn perr<T>(at: usize, expected: &str) -> Result<T> {
    Err(Error::Parse { at, expected: expected.to_string() })
}

impl<'a, F: Field, S: Sem<F>> Parser<'a, F, S> {
    fn new(text: &str, ring: &'a PolyRing<F>, sem: S, consts: &'a ConstFn<'a, F::Elem>) -> Self {
        Parser { chars: text.chars().collect(), pos: 0, depth: 0, ring, sem, consts }
    }

    fn run(mut self) -> Result<S::V> {
        let v = self.expr()?;
        let (tok, col, _) = self.peek();
        if tok != Tok::End {
            return perr(col, "an operator or end of input");
        }
        Ok(v)
    }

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
        let run = |pred: fn(char) -> bool| {
            let mut j = i;
            while j < self.chars.len() && pred(self.chars[j]) {
                j += 1;
            }
            j
        };
        match c {
            '0'..='9' => {
                let j = run(|c| c.is_ascii_digit());
                (Tok::Num(self.chars[i..j].iter().collect()), col, j)
            }
            c if c.is_ascii_alphabetic() || c == '_' => {
                let j = run(|c| c.is_ascii_alphanumeric() || c == '_');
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

    fn expr(&mut self) -> Result<S::V> {
        let mut parts = vec![(false, self.term()?)];
        while let Some(op @ ('+' | '-')) = self.peek_op() {
            self.next();
            parts.push((op == '-', self.term()?));
        }
        self.sem.sum(parts)
    }

    fn term(&mut self) -> Result<S::V> {
        let mut v = self.unary()?;
        while let Some(op @ ('*' | '/')) = self.peek_op() {
            self.next();
            let at = self.peek().1;
            let t = self.unary()?;
            v = if op == '*' { self.sem.mul(&v, &t)? } else { self.sem.div(&v, &t, at)? };
        }
        Ok(v)
    }

    fn unary(&mut self) -> Result<S::V> {
        let mut negative = false;
        while let Some(op @ ('+' | '-')) = self.peek_op() {
            self.next();
            negative ^= op == '-';
        }
        let v = self.power()?;
        Ok(if negative { self.sem.neg(&v) } else { v })
    }

    fn power(&mut self) -> Result<S::V> {
        let base = self.atom()?;
        if self.peek_op() != Some('^') {
            return Ok(base);
        }
        // The exponent tower i1 ^ i2 ^ ... ^ in, folded from the right.
        let mut tower = Vec::new();
        loop {
            self.next();
            match self.next() {
                (Tok::Num(d), _) => tower.push(d),
                (_, col) => return perr(col, "a non-negative integer exponent"),
            }
            if self.peek_op() != Some('^') {
                break;
            }
        }
        let (value, odd) = fold_tower(&tower);
        match value {
            Some(e) => self.sem.pow(&base, e),
            // Beyond u64: only 0, 1 and -1 have such powers.
            None if self.sem.is_trivial(&base) => self.sem.pow(&base, if odd { 1 } else { 2 }),
            None => self.sem.pow(&base, u64::MAX),
        }
    }

    fn atom(&mut self) -> Result<S::V> {
        let (tok, col) = self.next();
        match tok {
            Tok::Num(d) => match self.ring.coeff().from_decimal_str(&d) {
                Some(c) => Ok(self.sem.constant(c)),
                None => perr(col, "a number"),
            },
            Tok::Ident(name) => {
                if let Some(i) = self.ring.var_index(&name) {
                    return Ok(self.sem.var(i));
                }
                if self.peek().0 == Tok::LParen {
                    let (_, open) = self.next();
                    let arg = self.call_argument()?;
                    match (self.consts)(&name, Some(arg.as_str())) {
                        None => perr(col, "a variable of the ring or a known function"),
                        Some(Ok(c)) => Ok(self.sem.constant(c)),
                        Some(Err(Error::Parse { at, expected })) => Err(Error::Parse { at: at + open, expected }),
                        Some(Err(e)) => Err(e),
                    }
                } else {
                    match (self.consts)(&name, None) {
                        None => Err(Error::UnknownVariable { name }),
                        Some(r) => r.map(|c| self.sem.constant(c)),
                    }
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

/// The value of a tower `d1 ^ d2 ^ … ^ dn` of decimal literals, folded
/// from the right: `(Some(v), _)` when it fits in `u64`, `(None, odd)`
/// beyond, with `odd` its parity (the tower is then at least 2^64).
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
