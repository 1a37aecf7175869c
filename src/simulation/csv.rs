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
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                self.buf.push(b',');
            }
            // Writing into a Vec cannot fail.
            let _ = write!(self.buf, "{v:e}");
        }
        self.buf.push(b'\n');
        out.write_all(&self.buf)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
