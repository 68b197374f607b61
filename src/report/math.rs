//! Formulas in the engine's plain text (`w^2 - 3*z^2`,
//! `(-4*x*y^2, 4*x^2*y) / (w^3 + w*x^2)`, `2/3*sqrt(3)`) rendered as
//! mathematics: presentation MathML for report.html and Unicode
//! (superscripts, √, −, ·) for report.md, and prose with the engine's
//! ASCII notation (`sqrt(2)`, `+-90 deg`, `Q1->Q2`) rewritten in Unicode.
//!
//! Grammar: sums and differences of products and quotients of powers of
//! atoms — numbers (`12`, `0.5`), names (`x`, `x3`, `theta`), calls
//! (`sqrt(…)`), parenthesised expressions and tuples `(a, b, c)`; `^`
//! binds tightest, unary minus next. The renderers are total: text that
//! does not parse is shown as text (escaped), never dropped.

use super::svg::escape;

#[derive(Clone, Debug, PartialEq)]
enum Node {
    Num(String),
    Name(String),
    Neg(Box<Node>),
    Sum(Vec<(bool, Node)>),
    Mul(Box<Node>, Box<Node>),
    Div(Box<Node>, Box<Node>),
    Pow(Box<Node>, Box<Node>),
    Call(String, Box<Node>),
    Tuple(Vec<Node>),
    Paren(Box<Node>),
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(String),
    Name(String),
    Op(char),
}

fn lex(s: &str) -> Option<Vec<Tok>> {
    let c: Vec<char> = s.chars().collect();
    let mut i = 0;
    let mut out = Vec::new();
    while i < c.len() {
        let ch = c[i];
        if ch.is_whitespace() {
            i += 1;
        } else if ch.is_ascii_digit() || (ch == '.' && c.get(i + 1).is_some_and(|d| d.is_ascii_digit())) {
            let st = i;
            while i < c.len() && (c[i].is_ascii_digit() || c[i] == '.') {
                i += 1;
            }
            out.push(Tok::Num(c[st..i].iter().collect()));
        } else if ch.is_alphabetic() || ch == '_' {
            let st = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            out.push(Tok::Name(c[st..i].iter().collect()));
        } else if "+-*/^(),".contains(ch) {
            out.push(Tok::Op(ch));
            i += 1;
        } else if ch == '−' {
            out.push(Tok::Op('-'));
            i += 1;
        } else {
            return None;
        }
    }
    Some(out)
}

struct P {
    t: Vec<Tok>,
    i: usize,
}

impl P {
    fn peek(&self) -> Option<&Tok> {
        self.t.get(self.i)
    }
    fn op(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Op(c)) {
            self.i += 1;
            true
        } else {
            false
        }
    }
    fn sum(&mut self) -> Option<Node> {
        let mut terms = Vec::new();
        let neg = self.op('-');
        terms.push((neg, self.product()?));
        loop {
            if self.op('+') {
                terms.push((false, self.product()?));
            } else if self.op('-') {
                terms.push((true, self.product()?));
            } else {
                break;
            }
        }
        Some(if terms.len() == 1 && !terms[0].0 { terms.pop()?.1 } else { Node::Sum(terms) })
    }
    fn product(&mut self) -> Option<Node> {
        let mut acc = self.unary()?;
        loop {
            if self.op('*') {
                acc = Node::Mul(Box::new(acc), Box::new(self.unary()?));
            } else if self.op('/') {
                acc = Node::Div(Box::new(acc), Box::new(self.unary()?));
            } else {
                break;
            }
        }
        Some(acc)
    }
    fn unary(&mut self) -> Option<Node> {
        if self.op('-') {
            return Some(Node::Neg(Box::new(self.unary()?)));
        }
        let base = self.atom()?;
        if self.op('^') {
            let e = if self.op('-') { Node::Neg(Box::new(self.atom()?)) } else { self.atom()? };
            return Some(Node::Pow(Box::new(base), Box::new(e)));
        }
        Some(base)
    }
    fn atom(&mut self) -> Option<Node> {
        match self.peek()?.clone() {
            Tok::Num(n) => {
                self.i += 1;
                Some(Node::Num(n))
            }
            Tok::Name(n) => {
                self.i += 1;
                if self.op('(') {
                    let a = self.sum()?;
                    self.op(')').then_some(Node::Call(n, Box::new(a)))
                } else {
                    Some(Node::Name(n))
                }
            }
            Tok::Op('(') => {
                self.i += 1;
                let mut items = vec![self.sum()?];
                while self.op(',') {
                    items.push(self.sum()?);
                }
                if !self.op(')') {
                    return None;
                }
                Some(if items.len() == 1 { Node::Paren(Box::new(items.pop()?)) } else { Node::Tuple(items) })
            }
            Tok::Op(_) => None,
        }
    }
}

/// Parse a whole expression (a top-level tuple without parentheses, as
/// `a, b`, is accepted too).
fn parse(s: &str) -> Option<Node> {
    let mut p = P { t: lex(s)?, i: 0 };
    let mut items = vec![p.sum()?];
    while p.op(',') {
        items.push(p.sum()?);
    }
    (p.i == p.t.len()).then(|| if items.len() == 1 { items.remove(0) } else { Node::Tuple(items) })
}

fn greek(n: &str) -> Option<&'static str> {
    Some(match n {
        "alpha" => "α",
        "beta" => "β",
        "gamma" => "γ",
        "delta" => "δ",
        "theta" => "θ",
        "lambda" => "λ",
        "mu" => "μ",
        "pi" => "π",
        "phi" => "φ",
        _ => return None,
    })
}

/// A name split into letters and a trailing index (`x3` → `x`, `3`).
fn split_index(n: &str) -> (&str, &str) {
    let cut = n.find(|c: char| c.is_ascii_digit()).filter(|&i| i > 0).unwrap_or(n.len());
    (&n[..cut], &n[cut..])
}

// ---- MathML ----

fn mi(n: &str) -> String {
    if let Some(g) = greek(n) {
        return format!("<mi>{g}</mi>");
    }
    let (base, idx) = split_index(n);
    if idx.is_empty() {
        format!("<mi>{}</mi>", escape(n))
    } else {
        format!("<msub><mi>{}</mi><mn>{}</mn></msub>", escape(base), escape(idx))
    }
}

fn needs_paren_in_product(n: &Node) -> bool {
    matches!(n, Node::Sum(_) | Node::Neg(_))
}

fn starts_with_number(n: &Node) -> bool {
    match n {
        Node::Num(_) => true,
        Node::Pow(b, _) | Node::Mul(b, _) | Node::Div(b, _) => starts_with_number(b),
        _ => false,
    }
}

fn ml(n: &Node) -> String {
    match n {
        Node::Num(s) => format!("<mn>{}</mn>", escape(s)),
        Node::Name(s) => mi(s),
        Node::Neg(a) => {
            let inner = if matches!(**a, Node::Sum(_)) { paren_ml(a) } else { ml(a) };
            format!("<mo>−</mo>{inner}")
        }
        Node::Sum(terms) => {
            let mut o = String::new();
            for (k, (neg, t)) in terms.iter().enumerate() {
                if *neg {
                    o.push_str("<mo>−</mo>");
                } else if k > 0 {
                    o.push_str("<mo>+</mo>");
                }
                o.push_str(&ml(t));
            }
            format!("<mrow>{o}</mrow>")
        }
        Node::Mul(a, b) => {
            let fa = if needs_paren_in_product(a) { paren_ml(a) } else { ml(a) };
            let fb = if needs_paren_in_product(b) { paren_ml(b) } else { ml(b) };
            // A visible dot between two numbers; juxtaposition otherwise.
            let dot =
                if starts_with_number(b) || matches!(**a, Node::Div(..)) { "<mo>·</mo>" } else { "<mo>&#x2062;</mo>" };
            format!("<mrow>{fa}{dot}{fb}</mrow>")
        }
        Node::Div(a, b) => format!("<mfrac>{}{}</mfrac>", unparen_ml(a), unparen_ml(b)),
        Node::Pow(a, e) => {
            let base = if matches!(**a, Node::Name(_) | Node::Num(_) | Node::Paren(_) | Node::Tuple(_) | Node::Call(..))
            {
                ml(a)
            } else {
                paren_ml(a)
            };
            format!("<msup>{base}{}</msup>", unparen_ml(e))
        }
        Node::Call(f, a) if f == "sqrt" => format!("<msqrt>{}</msqrt>", unparen_ml(a)),
        Node::Call(f, a) => format!("<mrow><mi>{}</mi><mo>(</mo>{}<mo>)</mo></mrow>", escape(f), unparen_ml(a)),
        Node::Paren(a) => paren_ml(a),
        Node::Tuple(items) => {
            let inner: Vec<String> = items.iter().map(ml).collect();
            format!("<mrow><mo>(</mo>{}<mo>)</mo></mrow>", inner.join("<mo>,</mo>"))
        }
    }
}

fn paren_ml(n: &Node) -> String {
    let inner = if let Node::Paren(a) = n { ml(a) } else { ml(n) };
    format!("<mrow><mo>(</mo>{inner}<mo>)</mo></mrow>")
}

fn unparen_ml(n: &Node) -> String {
    match n {
        Node::Paren(a) => ml(a),
        n => ml(n),
    }
}

/// The inline MathML of an expression in the engine's plain text; text
/// that does not parse becomes `<mtext>` (escaped).
pub fn inline_mathml(text: &str) -> String {
    let body = match parse(text) {
        Some(n) => unparen_ml(&n),
        None => format!("<mtext>{}</mtext>", escape(text)),
    };
    format!("<math display=\"inline\"><mrow>{body}</mrow></math>")
}

// ---- Unicode ----

fn superscript(s: &str) -> Option<String> {
    s.chars()
        .map(|c| {
            Some(match c {
                '0' => '⁰',
                '1' => '¹',
                '2' => '²',
                '3' => '³',
                '4' => '⁴',
                '5' => '⁵',
                '6' => '⁶',
                '7' => '⁷',
                '8' => '⁸',
                '9' => '⁹',
                '-' => '⁻',
                _ => return None,
            })
        })
        .collect()
}

fn subscript(s: &str) -> String {
    s.chars().map(|c| char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c)).collect()
}

/// A name in Unicode: Greek letters by name, a trailing index as a
/// subscript (`x3` → `x₃`).
fn uni_name(n: &str) -> String {
    if let Some(g) = greek(n) {
        return g.to_string();
    }
    let (base, idx) = split_index(n);
    if idx.chars().all(|c| c.is_ascii_digit()) {
        format!("{base}{}", subscript(idx))
    } else {
        n.to_string()
    }
}

fn uni(n: &Node) -> String {
    match n {
        Node::Num(s) => s.clone(),
        Node::Name(s) => uni_name(s),
        Node::Neg(a) => {
            let inner = if matches!(**a, Node::Sum(_)) { format!("({})", uni(a)) } else { uni(a) };
            format!("−{inner}")
        }
        Node::Sum(terms) => {
            let mut o = String::new();
            for (k, (neg, t)) in terms.iter().enumerate() {
                match (k, neg) {
                    (0, true) => o.push('−'),
                    (0, false) => {}
                    (_, true) => o.push_str(" − "),
                    (_, false) => o.push_str(" + "),
                }
                o.push_str(&uni(t));
            }
            o
        }
        Node::Mul(a, b) => {
            let fa = if needs_paren_in_product(a) { format!("({})", uni(a)) } else { uni(a) };
            let fb = if needs_paren_in_product(b) { format!("({})", uni(b)) } else { uni(b) };
            let dot = starts_with_number(b)
                || matches!(**a, Node::Div(..) | Node::Call(..))
                || matches!(**b, Node::Name(ref s) if split_index(s).0.len() > 1 && greek(s).is_none());
            if dot {
                format!("{fa}·{fb}")
            } else {
                format!("{fa}{fb}")
            }
        }
        Node::Div(a, b) => {
            let fa = if matches!(**a, Node::Sum(_) | Node::Neg(_)) { format!("({})", uni(a)) } else { uni(a) };
            let fb = if matches!(**b, Node::Name(_) | Node::Num(_) | Node::Paren(_) | Node::Tuple(_) | Node::Call(..)) {
                uni(b)
            } else {
                format!("({})", uni(b))
            };
            format!("{fa}/{fb}")
        }
        Node::Pow(a, e) => {
            let base = if matches!(**a, Node::Name(_) | Node::Num(_) | Node::Paren(_) | Node::Tuple(_) | Node::Call(..))
            {
                uni(a)
            } else {
                format!("({})", uni(a))
            };
            let exp = uni(e);
            match superscript(&exp.replace('−', "-")) {
                Some(s) => format!("{base}{s}"),
                None => format!("{base}^({exp})"),
            }
        }
        Node::Call(f, a) if f == "sqrt" => match **a {
            Node::Num(_) | Node::Name(_) => format!("√{}", uni(a)),
            _ => format!("√({})", uni(unparen(a))),
        },
        Node::Call(f, a) => format!("{f}({})", uni(unparen(a))),
        Node::Paren(a) => format!("({})", uni(a)),
        Node::Tuple(items) => format!("({})", items.iter().map(uni).collect::<Vec<_>>().join(", ")),
    }
}

fn unparen(n: &Node) -> &Node {
    match n {
        Node::Paren(a) => a,
        n => n,
    }
}

/// An expression in the engine's plain text, in Unicode (`w² − 3z²`);
/// text that does not parse is returned unchanged.
pub fn unicode(text: &str) -> String {
    match parse(text) {
        Some(n) => uni(unparen(&n)),
        None => text.to_string(),
    }
}

/// Prose with the engine's ASCII notation in Unicode: `sqrt(3)` → `√3`,
/// `sqrt(…)` → `√(…)`, `+-` → `±`, `N deg` → `N°`, `pi` → `π`, `theta` →
/// `θ`, `lambda` → `λ`, `mu` → `μ`, `->` → `→`, `!=` → `≠`, `^2` → `²`,
/// `a*b` → `a·b`, ` - ` → ` − `, `x` between numbers → `×`.
pub fn prose(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut o = String::with_capacity(text.len());
    let mut i = 0;
    let word_at = |i: usize, w: &str| -> bool {
        let wc: Vec<char> = w.chars().collect();
        c.len() >= i + wc.len()
            && c[i..i + wc.len()] == wc[..]
            && (i == 0 || !c[i - 1].is_alphabetic())
            && c.get(i + wc.len()).is_none_or(|n| !n.is_alphabetic())
    };
    while i < c.len() {
        let ch = c[i];
        if word_at(i, "sqrt") && c.get(i + 4) == Some(&'(') {
            // Find the matching parenthesis.
            let mut depth = 0;
            let mut j = i + 4;
            while j < c.len() {
                match c[j] {
                    '(' => depth += 1,
                    ')' => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    _ => {}
                }
                j += 1;
            }
            if j < c.len() {
                let inner: String = c[i + 5..j].iter().collect();
                let inner = prose(&inner);
                if inner.chars().all(|x| x.is_alphanumeric()) {
                    o.push('√');
                    o.push_str(&inner);
                } else {
                    o.push_str(&format!("√({inner})"));
                }
                i = j + 1;
                continue;
            }
        }
        let mut replaced = false;
        for (w, g) in [("theta", "θ"), ("pi", "π"), ("lambda", "λ"), ("mu", "μ")] {
            // `2pi/3`: a Greek name may follow a digit.
            let after_digit = i > 0 && c[i - 1].is_ascii_digit();
            let wc: Vec<char> = w.chars().collect();
            if word_at(i, w)
                || (after_digit
                    && c.len() >= i + wc.len()
                    && c[i..i + wc.len()] == wc[..]
                    && c.get(i + wc.len()).is_none_or(|n| !n.is_alphabetic()))
            {
                o.push_str(g);
                i += wc.len();
                replaced = true;
                break;
            }
        }
        if replaced {
            continue;
        }
        match ch {
            '+' if c.get(i + 1) == Some(&'-') => {
                o.push('±');
                i += 2;
            }
            '-' if c.get(i + 1) == Some(&'>') => {
                o.push('→');
                i += 2;
            }
            '!' if c.get(i + 1) == Some(&'=') => {
                o.push('≠');
                i += 2;
            }
            '^' => {
                let mut j = i + 1;
                while j < c.len() && c[j].is_ascii_digit() {
                    j += 1;
                }
                let digits: String = c[i + 1..j].iter().collect();
                match superscript(&digits).filter(|_| !digits.is_empty()) {
                    Some(s) => {
                        o.push_str(&s);
                        i = j;
                    }
                    None => {
                        o.push('^');
                        i += 1;
                    }
                }
            }
            // `b*(θ)` is a name (b star), kept; `p*sqrt(3)`, `2*x` are products.
            '*' if i > 0 && !c[i - 1].is_whitespace() && c.get(i + 1).is_some_and(|n| n.is_alphanumeric()) => {
                o.push('·');
                i += 1;
            }
            '-' if i > 0 && c[i - 1] == ' ' && c.get(i + 1) == Some(&' ') => {
                o.push('−');
                i += 1;
            }
            '-' if (i == 0 || matches!(c[i - 1], ' ' | '(' | '[' | ',' | '='))
                && c.get(i + 1).is_some_and(|n| n.is_alphanumeric()) =>
            {
                o.push('−');
                i += 1;
            }
            'x' if i >= 2
                && c[i - 1] == ' '
                && c[i - 2].is_ascii_digit()
                && c.get(i + 1) == Some(&' ')
                && c.get(i + 2).is_some_and(|n| n.is_ascii_digit() || *n == 'P' || *n == 'Q') =>
            {
                o.push('×');
                i += 1;
            }
            ' ' if text[..].chars().nth(i + 1) == Some('d')
                && word_at(i + 1, "deg")
                && i > 0
                && c[i - 1].is_ascii_digit() =>
            {
                o.push('°');
                i += 4;
            }
            _ => {
                o.push(ch);
                i += 1;
            }
        }
    }
    o
}

/// The parts of a text with `$…$` formulas: (is a formula, text). With an
/// odd number of `$` the whole text is prose.
fn spans(text: &str) -> Vec<(bool, &str)> {
    if text.matches('$').count() % 2 == 1 {
        return vec![(false, text)];
    }
    text.split('$').enumerate().filter(|(_, s)| !s.is_empty()).map(|(i, s)| (i % 2 == 1, s)).collect()
}

/// A text with `$…$` formulas for Markdown: prose in Unicode
/// ([`prose`]), formulas in Unicode ([`unicode`]).
pub fn markdown_inline(text: &str) -> String {
    spans(text).into_iter().map(|(m, s)| if m { unicode(s) } else { prose(s) }).collect()
}

/// A text with `$…$` formulas for HTML: prose in Unicode, escaped;
/// formulas as inline MathML ([`inline_mathml`]).
pub fn html_inline(text: &str) -> String {
    spans(text).into_iter().map(|(m, s)| if m { inline_mathml(s) } else { escape(&prose(s)) }).collect()
}

/// A text with `$…$` formulas as plain text: the formulas in Unicode, the
/// prose unchanged (for the console).
pub fn plain(text: &str) -> String {
    spans(text).into_iter().map(|(m, s)| if m { unicode(s) } else { s.to_string() }).collect()
}

/// A count as an English word up to twenty, else digits ("twelve"
/// residual numerators for a tetrahedral mechanism with six pairs).
pub fn count_word(n: usize) -> String {
    const WORDS: [&str; 21] = [
        "zero",
        "one",
        "two",
        "three",
        "four",
        "five",
        "six",
        "seven",
        "eight",
        "nine",
        "ten",
        "eleven",
        "twelve",
        "thirteen",
        "fourteen",
        "fifteen",
        "sixteen",
        "seventeen",
        "eighteen",
        "nineteen",
        "twenty",
    ];
    WORDS.get(n).map_or_else(|| n.to_string(), |w| w.to_string())
}
