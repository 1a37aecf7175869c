//! The decay (or growth) rate and frequency of a sampled free response, for
//! the tests that compare a time response with an eigenvalue.
#![allow(dead_code)] // each test crate uses part of it

/// Decay rate σ (1/s, positive when it grows) and angular frequency ω
/// (rad/s) of a sampled oscillation dominated by one mode, from its upward
/// zero crossings and a least-squares line through the logarithms of its
/// interpolated extrema.
pub fn fit_decay(t: &[f64], y: &[f64]) -> (f64, f64) {
    let mut zeros = Vec::new();
    let mut peaks = Vec::new();
    for i in 1..y.len() - 1 {
        if y[i - 1] < 0.0 && y[i] >= 0.0 {
            zeros.push(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
        }
        let (a, b, c) = (y[i - 1].abs(), y[i].abs(), y[i + 1].abs());
        if b > a && b >= c {
            // Parabola through the three samples.
            let d = (a - c) / (2.0 * (a - 2.0 * b + c));
            let h = t[i] - t[i - 1];
            peaks.push((t[i] + d * h, b - 0.25 * (a - c) * d));
        }
    }
    let period = (zeros[zeros.len() - 1] - zeros[0]) / (zeros.len() - 1) as f64;
    // Least-squares slope of ln|peak| against time.
    let n = peaks.len() as f64;
    let (st, sl) = peaks.iter().fold((0.0, 0.0), |(a, b), (tt, p)| (a + tt, b + p.ln()));
    let (mt, ml) = (st / n, sl / n);
    let (num, den) = peaks.iter().fold((0.0, 0.0), |(a, b), (tt, p)| (a + (tt - mt) * (p.ln() - ml), b + (tt - mt).powi(2)));
    (num / den, 2.0 * std::f64::consts::PI / period)
}
