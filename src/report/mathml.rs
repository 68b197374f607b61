//! A small converter from the LaTeX subset the engine emits to
//! presentation MathML, so that report.html shows formulas without any
//! script or web font.
//!
//! Subset: groups `{…}`, `\frac{a}{b}`, `\sqrt{a}`, superscripts `^` and
//! subscripts `_` (single tokens or groups, also combined), `\left(` /
//! `\right)`, spacing `\;` `\,` `\:` `\quad`, `\cdot`, `\times`, `\pm`,
//! `\sum`, `\prod`, Greek letters and the functions sin, cos, tan, atan;
//! digits become `<mn>`, letters `<mi>`, everything else `<mo>`. Every
//! character is escaped; an unknown command is shown as text, never passed
//! through, and unbalanced braces close at the end of input (the converter
//! is total: it never fails).

use crate::report::svg::escape;

/// The MathML `<math>` element (display block) for a LaTeX formula.
pub fn to_mathml(latex: &str) -> String {
    let chars: Vec<char> = latex.chars().collect();
    let mut p = Parser { s: chars, i: 0 };
    let body = p.seq(false);
    format!("<math display=\"block\"><mrow>{body}</mrow></math>")
}

struct Parser {
    s: Vec<char>,
    i: usize,
}

fn greek(name: &str) -> Option<char> {
    Some(match name {
        "alpha" => 'α',
        "beta" => 'β',
        "gamma" => 'γ',
        "delta" => 'δ',
        "theta" => 'θ',
        "lambda" => 'λ',
        "mu" => 'μ',
        "pi" => 'π',
        "sigma" => 'σ',
        "phi" => 'φ',
        "omega" => 'ω',
        _ => return None,
    })
}

impl Parser {
    fn peek(&self) -> Option<char> {
        self.s.get(self.i).copied()
    }

    /// A sequence of atoms up to a closing brace (when `in_group`) or the end.
    fn seq(&mut self, in_group: bool) -> String {
        let mut out = String::new();
        while let Some(c) = self.peek() {
            if c == '}' {
                self.i += 1;
                if in_group {
                    return out;
                }
                out.push_str("<mo>}</mo>");
                continue;
            }
            let Some(atom) = self.atom() else { continue };
            out.push_str(&self.scripts(atom));
        }
        out
    }

    /// Attach any `^`/`_` scripts following `base`.
    fn scripts(&mut self, base: String) -> String {
        let (mut sub, mut sup) = (None, None);
        loop {
            match self.peek() {
                Some('^') if sup.is_none() => {
                    self.i += 1;
                    sup = Some(self.arg());
                }
                Some('_') if sub.is_none() => {
                    self.i += 1;
                    sub = Some(self.arg());
                }
                _ => break,
            }
        }
        match (sub, sup) {
            (None, None) => base,
            (Some(b), None) => format!("<msub>{base}{b}</msub>"),
            (None, Some(p)) => format!("<msup>{base}{p}</msup>"),
            (Some(b), Some(p)) => format!("<msubsup>{base}{b}{p}</msubsup>"),
        }
    }

    /// One argument: a group or a single atom, wrapped in `<mrow>`.
    fn arg(&mut self) -> String {
        while self.peek() == Some(' ') {
            self.i += 1;
        }
        let inner = match self.peek() {
            None => String::new(),
            Some('{') => {
                self.i += 1;
                self.seq(true)
            }
            Some(_) => self.atom().unwrap_or_default(),
        };
        format!("<mrow>{inner}</mrow>")
    }

    /// One atom, or `None` for whitespace.
    fn atom(&mut self) -> Option<String> {
        let c = self.peek()?;
        self.i += 1;
        Some(match c {
            ' ' | '\t' | '\n' => return None,
            '{' => format!("<mrow>{}</mrow>", self.seq(true)),
            '\\' => self.command(),
            '0'..='9' | '.' => {
                let mut n = c.to_string();
                while let Some(d) = self.peek().filter(|d| d.is_ascii_digit() || *d == '.') {
                    n.push(d);
                    self.i += 1;
                }
                format!("<mn>{}</mn>", escape(&n))
            }
            c if c.is_alphabetic() => format!("<mi>{}</mi>", escape(&c.to_string())),
            '-' => "<mo>−</mo>".to_string(),
            '*' => "<mo>·</mo>".to_string(),
            '^' | '_' => {
                // A script with no base: attach to an empty row.
                self.i -= 1;
                return Some(self.scripts("<mrow></mrow>".to_string()));
            }
            c => format!("<mo>{}</mo>", escape(&c.to_string())),
        })
    }

    fn command(&mut self) -> String {
        let mut name = String::new();
        while let Some(c) = self.peek().filter(|c| c.is_ascii_alphabetic()) {
            name.push(c);
            self.i += 1;
        }
        if name.is_empty() {
            let Some(c) = self.peek() else { return "<mo>\\</mo>".to_string() };
            self.i += 1;
            return match c {
                ';' | ':' | ',' | ' ' => "<mspace width=\"0.3em\"></mspace>".to_string(),
                c => format!("<mo>{}</mo>", escape(&c.to_string())),
            };
        }
        match name.as_str() {
            "frac" => {
                let a = self.arg();
                let b = self.arg();
                format!("<mfrac>{a}{b}</mfrac>")
            }
            "sqrt" => format!("<msqrt>{}</msqrt>", self.arg()),
            "left" | "right" => {
                let d = match self.peek() {
                    Some('\\') => {
                        self.i += 1;
                        let c = self.peek();
                        self.i += usize::from(c.is_some());
                        c
                    }
                    Some(c) => {
                        self.i += 1;
                        Some(c)
                    }
                    None => None,
                };
                match d {
                    Some('.') | None => String::new(),
                    Some(c) => format!("<mo>{}</mo>", escape(&c.to_string())),
                }
            }
            "quad" => "<mspace width=\"1em\"></mspace>".to_string(),
            "cdot" => "<mo>·</mo>".to_string(),
            "times" => "<mo>×</mo>".to_string(),
            "pm" => "<mo>±</mo>".to_string(),
            "sum" => "<mo>∑</mo>".to_string(),
            "prod" => "<mo>∏</mo>".to_string(),
            "le" | "leq" => "<mo>≤</mo>".to_string(),
            "ge" | "geq" => "<mo>≥</mo>".to_string(),
            "ne" | "neq" => "<mo>≠</mo>".to_string(),
            "sin" | "cos" | "tan" | "atan" | "arctan" => format!("<mi>{name}</mi>"),
            n => match greek(n) {
                Some(g) => format!("<mi>{g}</mi>"),
                None => format!("<mtext>\\{}</mtext>", escape(n)),
            },
        }
    }
}
