//! Arithmetic expressions over named parameters.
//!
//! A vehicle file may write any number as an expression of its named
//! parameters, e.g. `x = "2*hstar"` or `h2 = "2*hstar - h1"`, so that
//! `--set hstar=4` moves everything that depends on it. The grammar is
//! the usual one: numbers (`1.2e6`), names (`ky1`, `f_11`), `+ - * / ^`,
//! unary minus and parentheses.
//!
//! The nesting is bounded by [`MAX_EXPRESSION_DEPTH`] (parentheses, signs,
//! powers and the operands of a chain of `+ - * /` each count one level), so
//! that neither reading nor evaluating an expression can exhaust the stack.
//!
//! ```
//! use railfmu::expr::Expr;
//! let e = Expr::parse("2*hstar - h1").unwrap();
//! let v = e.eval(&|name| match name { "hstar" => Some(4.125), "h1" => Some(3.0), _ => None }).unwrap();
//! assert_eq!(v, 5.25);
//! ```

use crate::limits::MAX_EXPRESSION_DEPTH;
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
    /// The expression nests deeper than [`MAX_EXPRESSION_DEPTH`] levels.
    #[error(
        "expression nested deeper than {limit} levels at character {pos} (limits::MAX_EXPRESSION_DEPTH: each parenthesis, sign, power and each operand of a chain of + - * / is one level)"
    )]
    TooDeep {
        /// The limit, [`MAX_EXPRESSION_DEPTH`].
        limit: usize,
        /// 0-based character position where the limit was passed.
        pos: usize,
    },
    /// The result is NaN or infinite (e.g. a division by zero).
    #[error("expression does not give a finite number")]
    NotFinite,
}

impl Expr {
    /// Parses `text`.
    pub fn parse(text: &str) -> Result<Expr, ExprError> {
        let mut p = Parser { s: text.as_bytes(), pos: 0, text, nesting: 0 };
        let (e, _) = p.sum()?;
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

/// The longest expression text quoted in a syntax error, characters.
const QUOTE_CHARS: usize = 200;

/// A recursive-descent parser. Every function returns the node with the
/// depth of its tree; `nesting` counts the parser's own recursion
/// (parentheses, signs, powers). Both stay within [`MAX_EXPRESSION_DEPTH`].
struct Parser<'a> {
    s: &'a [u8],
    pos: usize,
    text: &'a str,
    nesting: usize,
}

/// A parsed node and the depth of its tree (1 for a leaf).
type Node = (Expr, usize);

impl Parser<'_> {
    fn err(&self, reason: &str) -> ExprError {
        let text = match self.text.char_indices().nth(QUOTE_CHARS) {
            Some((cut, _)) => format!("{}…", &self.text[..cut]),
            None => self.text.to_string(),
        };
        ExprError::Syntax { text, reason: reason.to_string(), pos: self.pos }
    }

    fn too_deep(&self) -> ExprError {
        ExprError::TooDeep { limit: MAX_EXPRESSION_DEPTH, pos: self.pos }
    }

    /// One level deeper in the parser's recursion.
    fn enter(&mut self) -> Result<(), ExprError> {
        self.nesting += 1;
        if self.nesting > MAX_EXPRESSION_DEPTH { Err(self.too_deep()) } else { Ok(()) }
    }

    fn leave(&mut self) {
        self.nesting -= 1;
    }

    /// `l op r` with its depth, refused beyond the limit.
    fn binary(&self, (l, dl): Node, op: Op, (r, dr): Node) -> Result<Node, ExprError> {
        let depth = 1 + dl.max(dr);
        if depth > MAX_EXPRESSION_DEPTH {
            return Err(self.too_deep());
        }
        Ok((Expr::Bin(Box::new(l), op, Box::new(r)), depth))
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
    fn sum(&mut self) -> Result<Node, ExprError> {
        let mut e = self.product()?;
        while let Some(c @ (b'+' | b'-')) = self.peek() {
            self.pos += 1;
            let r = self.product()?;
            let op = if c == b'+' { Op::Add } else { Op::Sub };
            e = self.binary(e, op, r)?;
        }
        Ok(e)
    }

    // product := unary (('*'|'/') unary)*
    fn product(&mut self) -> Result<Node, ExprError> {
        let mut e = self.unary()?;
        while let Some(c @ (b'*' | b'/')) = self.peek() {
            self.pos += 1;
            let r = self.unary()?;
            let op = if c == b'*' { Op::Mul } else { Op::Div };
            e = self.binary(e, op, r)?;
        }
        Ok(e)
    }

    // unary := '-' unary | '+' unary | power
    fn unary(&mut self) -> Result<Node, ExprError> {
        match self.peek() {
            Some(c @ (b'-' | b'+')) => {
                self.pos += 1;
                self.enter()?;
                let (e, d) = self.unary()?;
                self.leave();
                if c == b'+' {
                    return Ok((e, d));
                }
                if d + 1 > MAX_EXPRESSION_DEPTH {
                    return Err(self.too_deep());
                }
                Ok((Expr::Neg(Box::new(e)), d + 1))
            }
            _ => self.power(),
        }
    }

    // power := atom ('^' unary)?   (right associative)
    fn power(&mut self) -> Result<Node, ExprError> {
        let base = self.atom()?;
        if self.peek() == Some(b'^') {
            self.pos += 1;
            self.enter()?;
            let exp = self.unary()?;
            self.leave();
            return self.binary(base, Op::Pow, exp);
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Node, ExprError> {
        match self.peek() {
            Some(b'(') => {
                self.pos += 1;
                self.enter()?;
                let e = self.sum()?;
                self.leave();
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
                t.parse::<f64>().map(|v| (Expr::Num(v), 1)).map_err(|_| {
                    self.pos = start;
                    self.err("malformed number")
                })
            }
            Some(c) if c.is_ascii_alphabetic() || c == b'_' => {
                let start = self.pos;
                while self.pos < self.s.len() && (self.s[self.pos].is_ascii_alphanumeric() || self.s[self.pos] == b'_') {
                    self.pos += 1;
                }
                Ok((Expr::Name(self.text[start..self.pos].to_string()), 1))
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

    /// The limit is exact: 256 levels read (and give the value counted by
    /// hand), 257 are refused with the limit named; 30 000 parentheses (the
    /// input that used to overflow the stack) are refused just as quickly.
    #[test]
    fn nesting_is_bounded_at_the_limit() {
        let parens = |n: usize| format!("{}a{}", "(".repeat(n), ")".repeat(n));
        // n parentheses nest n levels below the sum at the top.
        assert_eq!(ev(&parens(MAX_EXPRESSION_DEPTH)), 2.0);
        assert!(matches!(Expr::parse(&parens(MAX_EXPRESSION_DEPTH + 1)), Err(ExprError::TooDeep { limit: 256, .. })));
        assert!(matches!(Expr::parse(&parens(30_000)), Err(ExprError::TooDeep { .. })));
        // A chain of n operands is a tree n deep: 256 ones sum to 256.
        let sum = |n: usize| vec!["1"; n].join(" + ");
        assert_eq!(ev(&sum(MAX_EXPRESSION_DEPTH)), 256.0);
        assert!(matches!(Expr::parse(&sum(MAX_EXPRESSION_DEPTH + 1)), Err(ExprError::TooDeep { .. })));
        assert!(matches!(Expr::parse(&sum(200_000)), Err(ExprError::TooDeep { .. })));
        // Signs and powers nest too: (−1)^k by hand.
        assert_eq!(ev(&format!("{}a", "-".repeat(MAX_EXPRESSION_DEPTH - 1))), -2.0);
        assert!(matches!(Expr::parse(&"-".repeat(100_000)), Err(ExprError::TooDeep { .. })));
        assert!(matches!(Expr::parse(&vec!["1"; 100_000].join("^")), Err(ExprError::TooDeep { .. })));
        let msg = Expr::parse(&parens(300)).unwrap_err().to_string();
        assert!(msg.contains("nested deeper than 256 levels"), "{msg}");
    }

    /// A syntax error quotes at most the first 200 characters of the text.
    #[test]
    fn long_texts_are_quoted_shortened() {
        let text = format!("{} +", "1 + ".repeat(100));
        match Expr::parse(&text) {
            Err(ExprError::Syntax { text: quoted, .. }) => assert_eq!(quoted.chars().count(), QUOTE_CHARS + 1),
            other => panic!("{other:?}"),
        }
    }
}
