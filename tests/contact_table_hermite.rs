//! The contact table's cubic Hermite interpolation, on tables of known
//! functions (an independent check: the functions are evaluated exactly
//! between the rows).

use railfmu::contact::hertz::HertzShape;
use railfmu::contact::kalker::{CreepCoefficients, KalkerAtPoisson};
use railfmu::contact::table::{ContactPoint, ContactTable, PointPair, TableRow};

const STEP: f64 = 1e-4;
const HALF: usize = 50;

/// A row whose every field is `f(y)` shifted per field, so that a wrong
/// field mapping in the interpolation shows up.
fn row(y: f64, f: &dyn Fn(f64) -> f64) -> TableRow {
    let v = |k: f64| f(y) + k;
    let shape = |k: f64| HertzShape { m_x: v(k), m_y: v(k + 0.1), curvature_sum: v(k + 0.2), approach_factor: v(k + 0.3) };
    TableRow {
        y,
        r_left: v(1.0),
        r_right: v(2.0),
        delta_left: v(3.0),
        delta_right: v(4.0),
        delta_wheel_left: v(5.0),
        delta_wheel_right: v(6.0),
        roll: v(7.0),
        z: v(8.0),
        curvature_wheel_left: v(9.0),
        curvature_rail_left: v(10.0),
        curvature_wheel_right: v(11.0),
        curvature_rail_right: v(12.0),
        wheel_y_left: v(13.0),
        rail_y_left: v(14.0),
        wheel_y_right: v(15.0),
        rail_y_right: v(16.0),
        axle_y_left: v(17.0),
        axle_y_right: v(18.0),
        hertz_left: shape(19.0),
        hertz_right: shape(20.0),
    }
}

fn point(g: f64) -> ContactPoint {
    ContactPoint {
        gap: g,
        r: 0.46 + g,
        delta: 0.03 + g,
        axle_y: 0.75,
        wheel_y: g,
        delta_wheel: 0.03,
        curvature_wheel: 1.0,
        curvature_rail: 3.0,
        hertz: HertzShape { m_x: 1.0, m_y: 1.0, curvature_sum: 2.0, approach_factor: 0.75 },
    }
}

fn table(f: &dyn Fn(f64) -> f64, gap: &dyn Fn(f64) -> f64) -> ContactTable {
    let ys: Vec<f64> = (0..=2 * HALF).map(|i| (i as f64 - HALF as f64) * STEP).collect();
    let rows = ys.iter().map(|&y| row(y, f)).collect();
    let points = ys.iter().map(|&y| [PointPair { tread: point(0.0), flange: point(gap(y)) }; 2]).collect();
    ContactTable::from_parts(ys[0], STEP, rows, Vec::new(), 0.46, points)
}

fn zero(_: f64) -> f64 {
    0.0
}

#[test]
fn rows_are_reproduced_and_linear_data_stays_linear() {
    let t = table(&|y| 3.0 * y - 0.2, &zero);
    for r in &t.rows {
        let s = t.eval(r.y);
        assert_eq!(s.row.r_left, r.r_left);
        assert_eq!(s.row.hertz_right.approach_factor, r.hertz_right.approach_factor);
    }
    for i in 0..t.rows.len() - 1 {
        for frac in [0.1, 0.5, 0.77] {
            let y = t.rows[i].y + frac * STEP;
            let s = t.eval(y);
            // Every field: 3y − 0.2 + its shift (1 + 0.1·…), exactly up to rounding.
            assert!((s.row.r_left - (3.0 * y - 0.2 + 1.0)).abs() < 1e-14, "{y}");
            assert!((s.row.hertz_left.m_y - (3.0 * y - 0.2 + 19.1)).abs() < 1e-13, "{y}");
            assert!((s.row.axle_y_right - (3.0 * y - 0.2 + 18.0)).abs() < 1e-13, "{y}");
            assert!((s.roll_slope - 3.0).abs() < 1e-9 && (s.delta_r_slope).abs() < 1e-9);
        }
    }
}

#[test]
fn smooth_monotone_data_is_interpolated_better_than_linearly() {
    // f(y) = 1e-3·exp(400 y) + 0.01 y: monotone and convex, as most contact
    // functions are between jumps. Linear interpolation's midpoint error is
    // h²/8·f″ (exactly, to first order); the Hermite interpolant with
    // harmonic-mean slopes is second-order accurate in the slopes, so its
    // error must be far smaller. (At the extrema of oscillating data the
    // limiter flattens the slopes and the error is about linear's: the
    // table's fields are monotone between jumps.)
    let f = |y: f64| 1e-3 * (400.0 * y).exp() + 0.01 * y;
    let t = table(&f, &zero);
    let (mut worst, mut worst_linear) = (0.0_f64, 0.0_f64);
    for i in 1..t.rows.len() - 2 {
        let (a, b) = (&t.rows[i], &t.rows[i + 1]);
        let y = 0.5 * (a.y + b.y);
        let exact = f(y) + 7.0;
        worst = worst.max((t.eval(y).row.roll - exact).abs() / (1e-3 * 400.0 * 400.0 * (400.0 * y).exp()));
        worst_linear = worst_linear.max((0.5 * (a.roll + b.roll) - exact).abs() / (1e-3 * 400.0 * 400.0 * (400.0 * y).exp()));
    }
    // Both relative to f″(y): linear gives h²/8 = 1.25e-9.
    assert!((worst_linear - STEP * STEP / 8.0).abs() < 0.02 * STEP * STEP / 8.0, "linear {worst_linear:e}");
    assert!(worst < 0.1 * worst_linear, "Hermite {worst:e} against linear {worst_linear:e} (relative to f″)");
}

#[test]
fn the_interpolant_is_continuously_differentiable_at_the_rows() {
    let f = |y: f64| 1e-3 * (2000.0 * y).sin() + 5.0 * y * y;
    let t = table(&f, &zero);
    for i in 2..t.rows.len() - 2 {
        let y = t.rows[i].y;
        let (left, right) = (t.eval(y - 1e-10 * STEP), t.eval(y + 1e-10 * STEP));
        let scale = left.roll_slope.abs().max(1e-3);
        assert!(
            (left.roll_slope - right.roll_slope).abs() < 1e-6 * scale,
            "slope jumps at row {i}: {} vs {}",
            left.roll_slope,
            right.roll_slope
        );
        // The returned slope is the derivative of the interpolated value.
        let eps = 1e-3 * STEP;
        let fd = (t.eval(y + 0.3 * STEP + eps).row.roll - t.eval(y + 0.3 * STEP - eps).row.roll) / (2.0 * eps);
        let s = t.eval(y + 0.3 * STEP).roll_slope;
        assert!((fd - s).abs() < 1e-5 * s.abs().max(1.0), "row {i}: finite difference {fd} against {s}");
    }
}

#[test]
fn a_jump_is_smeared_without_overshoot() {
    // A jump of the contact between rows (as at a two-point contact) and a
    // gap that closes to zero: nothing may leave the range of the rows on
    // either side, and the gap never dips below zero.
    let step = |y: f64| if y < 0.35 * STEP { 0.0 } else { 4e-3 };
    let gap = |y: f64| (y - 10.0 * STEP).max(0.0) * 2.0 + if y < -20.0 * STEP { 1e-2 } else { 0.0 };
    let t = table(&step, &gap);
    for k in 0..=20_000 {
        let y = -(HALF as f64) * STEP + k as f64 * (2.0 * HALF as f64 * STEP) / 20_000.0;
        let s = t.eval(y);
        assert!(s.row.r_left >= 1.0 - 1e-15 && s.row.r_left <= 1.004 + 1e-15, "y = {y}: {}", s.row.r_left);
        let p = t.eval_points(y);
        assert!(p[0].flange.gap >= 0.0 && p[1].flange.gap <= 1e-2 + 1e-12, "y = {y}: gap {}", p[0].flange.gap);
        assert_eq!(p[0].tread.gap, 0.0);
    }
    // Monotone through the jump.
    let mut last = f64::NEG_INFINITY;
    for k in 0..=1000 {
        let y = -STEP + k as f64 * 2.0 * STEP / 1000.0;
        let r = t.eval(y).row.r_left;
        assert!(r >= last - 1e-15, "not monotone at {y}"); // rounding where two rows are equal
        last = r;
    }
}

/// `eval_levers` (what the nonlinear model's right-hand side reads) gives
/// exactly `eval`'s roll slope, axle positions and range flag, at rows,
/// between them, at a jump and outside the table on both sides.
#[test]
fn the_levers_are_evals_numbers_bit_for_bit() {
    let jump = |y: f64| if y < 1.3e-3 { (3e2 * y).sin() * 1e-3 } else { 2e-3 + y * y };
    for f in [&(|y: f64| (3e2 * y).sin() * 1e-3) as &dyn Fn(f64) -> f64, &jump] {
        let t = table(f, &zero);
        let mut checked = 0;
        for k in -700..=700 {
            let y = k as f64 * 0.937e-5;
            let (full, lean) = (t.eval(y), t.eval_levers(y));
            assert_eq!(lean.roll_slope.to_bits(), full.roll_slope.to_bits(), "roll slope at {y}");
            assert_eq!(lean.axle_y[0].to_bits(), full.row.axle_y_left.to_bits(), "left at {y}");
            assert_eq!(lean.axle_y[1].to_bits(), full.row.axle_y_right.to_bits(), "right at {y}");
            assert_eq!(lean.in_range, full.in_range, "range at {y}");
            checked += usize::from(!full.in_range);
        }
        assert!(checked > 100, "points outside the table were checked");
    }
}

/// `lean_points` (the points as the nonlinear model's right-hand side reads
/// them): gap, radius, angle, lever and Hertz shape are `eval_points`'
/// bit for bit; sin δ and cos δ, interpolated as fields of their own, are
/// a unit vector, equal to sin and cos of the row's δ at the rows, within
/// the interpolation's error of the exact sin and cos of a smooth δ(y)
/// between them, and monotone between the two angles across a jump of δ.
#[test]
fn the_lean_points_are_the_points_with_their_sine_and_cosine() {
    let smooth = |y: f64| 0.2 + 0.1 * (3e2 * y).sin(); // δ = 0.03 + gap in `point`
    let jump = |y: f64| if y < 1.3e-3 { 0.02 } else { 1.05 };
    for (k, gap) in [&smooth as &dyn Fn(f64) -> f64, &jump].into_iter().enumerate() {
        let t = table(&zero, gap);
        let lean_points = t.lean_points(&creep);
        let (mut worst, mut worst_delta): (f64, f64) = (0.0, 0.0);
        for i in -700..=700 {
            let y = i as f64 * 0.937e-5;
            let (full, lean) = (t.eval_points(y), lean_points.eval(y));
            for (f, l) in full.iter().flat_map(|p| [p.tread, p.flange]).zip(lean.iter().flat_map(|p| [p.tread, p.flange])) {
                for (a, b, what) in [(l.gap, f.gap, "gap"), (l.r, f.r, "r"), (l.delta, f.delta, "delta"), (l.axle_y, f.axle_y, "axle_y")] {
                    assert_eq!(a.to_bits(), b.to_bits(), "{what} at {y}");
                }
                assert_eq!(l.hertz, f.hertz, "Hertz shape at {y}");
                assert!((l.sin_delta.hypot(l.cos_delta) - 1.0).abs() < 1e-15, "unit vector at {y}");
                if k == 0 {
                    // δ(y) exactly: 0.03 + the gap function.
                    let d = 0.03 + gap(y.clamp(-(HALF as f64) * STEP, HALF as f64 * STEP));
                    let d = if f.gap == 0.0 { 0.03 } else { d };
                    worst = worst.max((l.sin_delta - d.sin()).abs()).max((l.cos_delta - d.cos()).abs());
                    worst_delta = worst_delta.max((f.delta - d).abs());
                } else {
                    // Between the rows' angles (0.03 + the gap: 0.05 and 1.08 rad for the flange point, 0.03 for the tread), never beyond them.
                    assert!(l.sin_delta >= 0.03_f64.sin() - 1e-15 && l.sin_delta <= 1.08_f64.sin() + 1e-15, "{y}: {}", l.sin_delta);
                }
            }
        }
        for j in 0..=2 * HALF {
            let y = (j as f64 - HALF as f64) * STEP;
            for (l, f) in lean_points.eval(y).iter().zip(t.eval_points(y).iter()) {
                assert!((l.flange.sin_delta - f.flange.delta.sin()).abs() <= 2e-16, "row {j}");
                assert!((l.flange.cos_delta - f.flange.delta.cos()).abs() <= 2e-16, "row {j}");
            }
        }
        if k == 0 {
            // sin and cos have slopes of at most 1 in δ: interpolated as
            // fields they may be no worse than the interpolated δ itself
            // (whose limited slopes flatten the extrema: ≈ h²·δ''/8 there).
            assert!(worst > 0.0 && worst <= 1.1 * worst_delta, "sin/cos {worst} against δ {worst_delta}");
            assert!(worst_delta < 2e-5, "δ {worst_delta}");
        }
    }
}

/// Kalker's coefficients at ν = 0.25 of a shape, as the model looks them up.
fn creep(h: &HertzShape) -> CreepCoefficients {
    KalkerAtPoisson::new(0.25).unwrap().coefficients(h.m_x, h.m_y).unwrap()
}

/// The lean points carry Kalker's coefficients of their Hertz shape: at
/// the rows the table's look-up (to the last digit) for the row's a/b, between rows
/// within the interpolation's error of the look-up for the interpolated
/// shape (a/b running from 0.3 to 1.5 over the table, across Kalker's
/// a/b = 1 and eleven of its rows).
#[test]
fn the_lean_points_carry_kalkers_coefficients_of_their_shape() {
    let ys: Vec<f64> = (0..=2 * HALF).map(|i| (i as f64 - HALF as f64) * STEP).collect();
    let shaped = |y: f64| ContactPoint {
        hertz: HertzShape { m_x: 0.9 + 120.0 * y, m_y: 1.0, curvature_sum: 2.0, approach_factor: 0.75 },
        ..point(0.0)
    };
    let rows = ys.iter().map(|&y| row(y, &zero)).collect();
    let points = ys.iter().map(|&y| [PointPair { tread: shaped(y), flange: shaped(y) }; 2]).collect();
    let t = ContactTable::from_parts(ys[0], STEP, rows, Vec::new(), 0.46, points);
    let lean = t.lean_points(&creep);
    for &y in &ys {
        let (l, f) = (lean.eval(y)[0].tread, t.eval_points(y)[0].tread);
        // (y of a row lands on it to rounding: the last digit may move.)
        let c = creep(&f.hertz);
        for (a, b) in [(l.creep.c11, c.c11), (l.creep.c22, c.c22), (l.creep.c23, c.c23), (l.creep.c33, c.c33)] {
            assert!(((a - b) / b).abs() < 1e-14, "row at {y}: {a} against {b}");
        }
    }
    let mut diffs = Vec::new();
    for i in -5000..=5000 {
        let y = i as f64 * 0.999e-6;
        let (l, f) = (lean.eval(y)[1].flange, t.eval_points(y)[1].flange);
        let exact = creep(&f.hertz);
        let d = [(l.creep.c11, exact.c11), (l.creep.c22, exact.c22), (l.creep.c23, exact.c23), (l.creep.c33, exact.c33)]
            .iter()
            .fold(0.0_f64, |m, (a, b)| m.max(((a - b) / b).abs()));
        diffs.push(d);
    }
    diffs.sort_by(f64::total_cmp);
    let (p90, worst) = (diffs[diffs.len() * 9 / 10], diffs[diffs.len() - 1]);
    eprintln!("relative difference: 90 % below {p90:e}, worst {worst:e}");
    // Kalker's table is linear in a/b between its rows 0.1 apart (8.3 of
    // this table's rows; beyond a/b = 1 linear in 2 − b/a, so curved in y):
    // the cubic through the looked-up rows rounds its corners off. Measured
    // 0.21 % at worst and 0.011 % for 90 % of the points; a first-order
    // table of a/b steps of 0.1 is not more precise than that itself.
    assert!(worst > 0.0 && worst < 5e-3, "worst relative difference {worst}");
    assert!(p90 < 2e-4, "90 % of the differences below {p90}");
}
