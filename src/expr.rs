//! Arithmetic expressions over named parameters.
//!
//! A vehicle file may write any number as an expression of its named
//! parameters, e.g. `x = "2*hstar"` or `h2 = "2*hstar - h1"`, so that
//! `--set hstar=4` moves everything that depends on it. The grammar is
//! the usual one: numbers (`1.2e6`), names (`ky1`, `f_11`), `+ - * / ^`,
//! unary minus and parentheses.
//!
//! ```
//! use railfmu::expr::Expr;
//! let e = Expr::parse("2*hstar - h1").unwrap();
//! let v = e.eval(&|name| match name { "hstar" => Some(4.125), "h1" => Some(3.0), _ => None }).unwrap();
//! assert_eq!(v, 5.25);
//! ```

use std::fmt;

/// A parsed expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    /// A literal number.
    Num(f64),
    /// A named parameter.
    Name(String),
    /// `-e`.
    Neg(Box<Expr>),
    /// A binary operation `l op r`.
    Bin(Box<Expr>, Op, Box<Expr>),
}

/// Binary operators.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Op {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^`
    Pow,
}

/// Why an expression could not be read or evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExprError {
    /// The text is not a valid expression.
    #[error("cannot read expression '{text}': {reason} at character {pos}")]
    Syntax {
        /// The expression text.
        text: String,
        /// What was wrong.
        reason: String,
        /// 0-based character position.
        pos: usize,
    },
    /// The expression names a parameter that does not exist.
    #[error("unknown parameter '{0}'")]
    UnknownName(String),
    /// The result is NaN or infinite (e.g. a division by zero).
    #[error("expression does not give a finite number")]
    NotFinite,
}

impl Expr {
    /// Parses `text`.
    pub fn parse(text: &str) -> Result<Expr, ExprError> {
        let mut p = Parser { s: text.as_bytes(), pos: 0, text };
        let e = p.sum()?;
        p.skip_ws();
        if p.pos != p.s.len() {
            return Err(p.err("unexpected character"));
        }
        Ok(e)
    }

    /// Evaluates with `lookup` giving the value of each name.
    pub fn eval(&self, lookup: &dyn Fn(&str) -> Option<f64>) -> Result<f64, ExprError> {
        let v = match self {
            Expr::Num(v) => *v,
            Expr::Name(n) => lookup(n).ok_or_else(|| ExprError::UnknownName(n.clone()))?,
            Expr::Neg(e) => -e.eval(lookup)?,
            Expr::Bin(l, op, r) => {
                let (a, b) = (l.eval(lookup)?, r.eval(lookup)?);
                match op {
                    Op::Add => a + b,
                    Op::Sub => a - b,
                    Op::Mul => a * b,
                    Op::Div => a / b,
                    Op::Pow => a.powf(b),
                }
            }
        };
        if v.is_finite() { Ok(v) } else { Err(ExprError::NotFinite) }
    }

    /// The names this expression refers to, in order of appearance.
    pub fn names(&self) -> Vec<&str> {
        let mut out = Vec::new();
        self.collect(&mut out);
        out
    }

    fn collect<'a>(&'a self, out: &mut Vec<&'a str>) {
        match self {
            Expr::Num(_) => {}
            Expr::Name(n) => out.push(n),
            Expr::Neg(e) => e.collect(out),
            Expr::Bin(l, _, r) => {
                l.collect(out);
                r.collect(out);
            }
        }
    }
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Expr::Num(v) => write!(f, "{v}"),
            Expr::Name(n) => write!(f, "{n}"),
            Expr::Neg(e) => write!(f, "-({e})"),
            Expr::Bin(l, op, r) => {
                let c = match op {
                    Op::Add => '+',
                    Op::Sub => '-',
                    Op::Mul => '*',
                    Op::Div => '/',
                    Op::Pow => '^',
                };
                write!(f, "({l} {c} {r})")
            }
        }
    }
}

struct Parser<'a> {
    s: &'a [u8],
    pos: usize,
    text: &'a str,
}

impl Parser<'_> {
    fn err(&self, reason: &str) -> ExprError {
        ExprError::Syntax { text: self.text.to_string(), reason: reason.to_string(), pos: self.pos }
    }

    fn skip_ws(&mut self) {
        while self.pos < self.s.len() && self.s[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip_ws();
        self.s.get(self.pos).copied()
    }

    // sum := product (('+'|'-') product)*
    fn sum(&mut self) -> Result<Expr, ExprError> {
        let mut e = self.product()?;
        while let Some(c @ (b'+' | b'-')) = self.peek() {
            self.pos += 1;
            let r = self.product()?;
            let op = if c == b'+' { Op::Add } else { Op::Sub };
            e = Expr::Bin(Box::new(e), op, Box::new(r));
        }
        Ok(e)
    }

    // product := unary (('*'|'/') unary)*
    fn product(&mut self) -> Result<Expr, ExprError> {
        let mut e = self.unary()?;
        while let Some(c @ (b'*' | b'/')) = self.peek() {
            self.pos += 1;
            let r = self.unary()?;
            let op = if c == b'*' { Op::Mul } else { Op::Div };
            e = Expr::Bin(Box::new(e), op, Box::new(r));
        }
        Ok(e)
    }

    // unary := '-' unary | '+' unary | power
    fn unary(&mut self) -> Result<Expr, ExprError> {
        match self.peek() {
            Some(b'-') => {
                self.pos += 1;
                Ok(Expr::Neg(Box::new(self.unary()?)))
            }
            Some(b'+') => {
                self.pos += 1;
                self.unary()
            }
            _ => self.power(),
        }
    }

    // power := atom ('^' unary)?   (right associative)
    fn power(&mut self) -> Result<Expr, ExprError> {
        let base = self.atom()?;
        if self.peek() == Some(b'^') {
            self.pos += 1;
            let exp = self.unary()?;
            return Ok(Expr::Bin(Box::new(base), Op::Pow, Box::new(exp)));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Expr, ExprError> {
        match self.peek() {
            Some(b'(') => {
                self.pos += 1;
                let e = self.sum()?;
                if self.peek() != Some(b')') {
                    return Err(self.err("expected ')'"));
                }
                self.pos += 1;
                Ok(e)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => {
                let start = self.pos;
                while self.pos < self.s.len() {
                    let c = self.s[self.pos];
                    let exp_sign = (c == b'+' || c == b'-') && self.pos > start && matches!(self.s[self.pos - 1], b'e' | b'E');
                    if c.is_ascii_digit() || c == b'.' || c == b'e' || c == b'E' || exp_sign {
                        self.pos += 1;
                    } else {
                        break;
                    }
                }
                let t = &self.text[start..self.pos];
                t.parse::<f64>().map(Expr::Num).map_err(|_| {
                    self.pos = start;
                    self.err("malformed number")
                })
            }
            Some(c) if c.is_ascii_alphabetic() || c == b'_' => {
                let start = self.pos;
                while self.pos < self.s.len() && (self.s[self.pos].is_ascii_alphanumeric() || self.s[self.pos] == b'_') {
                    self.pos += 1;
                }
                Ok(Expr::Name(self.text[start..self.pos].to_string()))
            }
            Some(_) => Err(self.err("expected a number, a name or '('")),
            None => Err(self.err("unexpected end")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(s: &str) -> f64 {
        Expr::parse(s).unwrap().eval(&|n| (n == "a").then_some(2.0)).unwrap()
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(ev("1 + 2*3"), 7.0);
        assert_eq!(ev("(1 + 2)*3"), 9.0);
        assert_eq!(ev("8/4/2"), 1.0);
        assert_eq!(ev("2^3^2"), 512.0);
        assert_eq!(ev("-a^2"), -4.0);
        assert_eq!(ev("1.5e3 - 2E-1"), 1499.8);
        assert_eq!(ev("a*-3"), -6.0);
    }

    #[test]
    fn errors_name_the_problem() {
        assert!(matches!(Expr::parse("2*"), Err(ExprError::Syntax { .. })));
        assert!(matches!(Expr::parse("(1"), Err(ExprError::Syntax { .. })));
        assert!(matches!(Expr::parse("1 2"), Err(ExprError::Syntax { pos: 2, .. })));
        let e = Expr::parse("b + 1").unwrap();
        assert_eq!(e.eval(&|_| None), Err(ExprError::UnknownName("b".into())));
        assert_eq!(Expr::parse("1/0").unwrap().eval(&|_| None), Err(ExprError::NotFinite));
        assert_eq!(Expr::parse("a*b + a").unwrap().names(), vec!["a", "b", "a"]);
    }
}
