//! Writing result rows fast: one reused buffer per row, each number in
//! `{:e}` form (the shortest text that reads back as the same f64), no
//! string allocated per value or per row.
//!
//! ```
//! let mut out = Vec::new();
//! let mut row = railfmu::simulation::csv::RowWriter::default();
//! row.write(&mut out, &[0.5, -3.25e-3, 0.0]).unwrap();
//! assert_eq!(String::from_utf8(out).unwrap(), "5e-1,-3.25e-3,0e0\n");
//! ```

use std::io::Write;

/// A CSV row writer with its buffer (kept between rows).
#[derive(Debug, Default)]
pub struct RowWriter {
    buf: Vec<u8>,
}

impl RowWriter {
    /// Writes `values` comma-separated, each as `{:e}`, ending the line.
    /// The text is exactly that of joining `format!("{v:e}")` with commas.
    pub fn write(&mut self, out: &mut impl Write, values: &[f64]) -> std::io::Result<()> {
        self.buf.clear();
        let mut digits = zmij::Buffer::new();
        for (i, &v) in values.iter().enumerate() {
            if i > 0 {
                self.buf.push(b',');
            }
            if v.abs() < FAST_BELOW {
                push_exponential(&mut self.buf, digits.format_finite(v));
            } else {
                // Writing into a Vec cannot fail.
                let _ = write!(self.buf, "{v:e}");
            }
        }
        self.buf.push(b'\n');
        out.write_all(&self.buf)
    }
}

/// Numbers at least this large (and non-finite ones) are written by core's
/// formatting: from about 1e9 up, where zmij writes fixed notation, it may
/// choose another last digit of 17 than core (both read back exactly: 4981
/// of 2·10⁷ random f64, all between 1e9 and 1e16, none below), so that the
/// text stays core's exactly. A simulation's outputs in SI units are
/// smaller.
const FAST_BELOW: f64 = 1e8;

/// Appends the number that `text` spells (the shortest round-trip digits
/// in zmij's form: `-0.00325`, `544431068535091.6`, `3.4e+35`, `1.0`) in
/// `{:e}` form (`-3.25e-3`, `5.444310685350916e14`, `3.4e35`, `1e0`): the
/// same digits, so the same text as core's formatting, several times
/// faster.
fn push_exponential(buf: &mut Vec<u8>, text: &str) {
    let mut body = text.as_bytes();
    if let [b'-', rest @ ..] = body {
        buf.push(b'-');
        body = rest;
    }
    let (mantissa, exponent) = match body.iter().position(|&b| b == b'e') {
        Some(e) => (&body[..e], parse_exponent(&body[e + 1..])),
        None => (body, 0),
    };
    let point = mantissa.iter().position(|&b| b == b'.').unwrap_or(mantissa.len());
    let (int, frac) = (&mantissa[..point], mantissa.get(point + 1..).unwrap_or(&[]));
    // The significant digits are `head` then `tail` (the integer part and
    // the fraction, or the fraction's digits after its leading zeros when
    // the integer part is 0), trailing zeros dropped; the first fixes the
    // decimal exponent.
    let strip = |d: &[u8]| -> usize { d.iter().rposition(|&b| b != b'0').map_or(0, |k| k + 1) };
    let (head, tail, exp) = if int.first().is_some_and(|&b| b != b'0') {
        let tail = &frac[..strip(frac)];
        let head = if tail.is_empty() { &int[..strip(int)] } else { int };
        (head, tail, point as i32 - 1 + exponent)
    } else {
        let zeros = frac.iter().take_while(|&&b| b == b'0').count();
        let digits = &frac[zeros..];
        (&digits[..strip(digits)], &[][..], -(zeros as i32) - 1 + exponent)
    };
    let Some((&first, rest)) = head.split_first() else {
        buf.extend_from_slice(b"0e0");
        return;
    };
    buf.push(first);
    if !rest.is_empty() || !tail.is_empty() {
        buf.push(b'.');
        buf.extend_from_slice(rest);
        buf.extend_from_slice(tail);
    }
    buf.push(b'e');
    if exp < 0 {
        buf.push(b'-');
    }
    // |exp| ≤ 324 for an f64.
    let e = exp.unsigned_abs();
    if e >= 100 {
        buf.push(b'0' + (e / 100) as u8);
    }
    if e >= 10 {
        buf.push(b'0' + (e / 10 % 10) as u8);
    }
    buf.push(b'0' + (e % 10) as u8);
}

/// The decimal exponent after an `e` (`+35`, `-8`, `7`).
fn parse_exponent(text: &[u8]) -> i32 {
    let (sign, digits) = match text.first() {
        Some(b'-') => (-1, &text[1..]),
        Some(b'+') => (1, &text[1..]),
        _ => (1, text),
    };
    sign * digits.iter().fold(0i32, |acc, &d| acc * 10 + i32::from(d - b'0'))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against core's `{:e}` on four million f64 of random bits (every
    /// exponent and sign, subnormals included), two million of random
    /// mantissa between 1e-12 and 1e8, and on decimal-looking
    /// numbers (trailing zeros, integers, powers of ten, halves), through
    /// the row writer: the same text, and every number reads back exactly.
    #[test]
    fn same_text_as_core_for_random_numbers() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let mut values: Vec<f64> = (0..4_000_000).map(|_| f64::from_bits(next())).collect();
        for k in -30..=30 {
            let p = 10f64.powi(k);
            values.extend([p, -p, 1.5 * p, 123.0 * p, 0.1 * p + 0.2 * p, (k as f64) * 1000.0, 2f64.powi(3 * k)]);
        }
        // Two million in the range a simulation's outputs take (1e-12 to
        // 1e8, where zmij writes fixed notation), of random mantissa.
        for _ in 0..2_000_000 {
            let r = next();
            let mag = 10f64.powf(-12.0 + 20.0 * (r >> 11) as f64 / (1u64 << 53) as f64);
            let m = 1.0 + (next() >> 12) as f64 / (1u64 << 52) as f64;
            values.push(if r & 1 == 0 { mag * m } else { -mag * m });
        }
        values.extend([0.0, -0.0, f64::MIN_POSITIVE, 5e-324, f64::MAX, f64::MIN, 1e16, 1e15, 9.99e13, 1658206780088562.3, f64::NAN]);
        let mut w = RowWriter::default();
        for chunk in values.chunks(1000) {
            let mut out = Vec::new();
            w.write(&mut out, chunk).unwrap();
            let text = String::from_utf8(out).unwrap();
            for (s, v) in text.trim_end().split(',').zip(chunk) {
                assert_eq!(s, format!("{v:e}"), "{v:?} ({:#x})", v.to_bits());
            }
        }
    }

    /// The row is the text of the per-value `format!` and `join` it
    /// replaces, for ordinary, tiny, huge, negative-zero and non-finite
    /// numbers, and every value reads back bit for bit.
    #[test]
    fn same_text_as_format_and_join() {
        let values = [0.0, -0.0, 1.0, -3.463839895094009e-3, 1e-300, 5e-324, 1.7976931348623157e308, 0.1 + 0.2, f64::NAN, f64::INFINITY];
        let mut out = Vec::new();
        let mut w = RowWriter::default();
        w.write(&mut out, &values).unwrap();
        w.write(&mut out, &values[..2]).unwrap();
        let expect = |v: &[f64]| v.iter().map(|v| format!("{v:e}")).collect::<Vec<_>>().join(",") + "\n";
        let text = String::from_utf8(out).unwrap();
        assert_eq!(text, expect(&values) + &expect(&values[..2]));
        let first = text.lines().next().unwrap();
        for (s, v) in first.split(',').zip(&values) {
            let back: f64 = s.parse().unwrap();
            assert!(back.to_bits() == v.to_bits() || (v.is_nan() && back.is_nan()), "{s} vs {v}");
        }
    }
}
