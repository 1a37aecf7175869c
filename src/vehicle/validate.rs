//! The one validation of a vehicle, for every command, the exporter and
//! the FMU ([`super::Description::assemble`]): besides the format checks of
//! [`Assembly::new`] it bounds the counts of wheelsets, bodies, elements,
//! parameters and table points (before anything is built from them) and the
//! physical range of every resolved number (the constants of
//! [`crate::limits`]). Inside these ranges the linear matrices are finite at
//! every speed the FMU and the commands accept, so an analysis cannot meet a
//! NaN from the vehicle's numbers.

use super::assembly::{Body, Wheelset};
use super::{Assembly, Description, VehicleError};
use crate::limits::{self, check_count, check_range};

/// Counts, [`Assembly::new`], then the ranges: the vehicle reduced to
/// numbers, or the first field that is out of bounds.
pub(super) fn vehicle(desc: &Description) -> Result<Assembly, VehicleError> {
    counts(desc)?;
    let asm = Assembly::new(desc)?;
    ranges(desc, &asm)?;
    Ok(asm)
}

/// The physical ranges of `asm`, built from `desc` (the entries of
/// `asm.wheelsets`, `asm.bodies` and `asm.elements` follow those of the
/// file; the field paths are those [`Assembly::new`] uses).
pub(super) fn ranges(desc: &Description, asm: &Assembly) -> Result<(), VehicleError> {
    for (i, w) in asm.wheelsets.iter().enumerate() {
        wheelset(w, |name| format!("wheelset[{i}] '{}'.{name}", w.name))?;
    }
    for (i, b) in asm.bodies.iter().enumerate() {
        body(b, |name| format!("body[{i}] '{}'.{name}", b.name))?;
    }
    for (i, (e, el)) in desc.element.iter().zip(&asm.elements).enumerate() {
        element(e, el, &asm.params, |name| format!("element[{i}] '{}'.{name}", e.name))?;
    }
    if let Some(c) = &desc.contact {
        in_range("contact.mu", c.mu, limits::MIN_MU, limits::MAX_MU, "")?;
        if let Some(h) = c.load_height {
            in_range("contact.load_height", h, f64::MIN_POSITIVE, limits::MAX_LOAD_HEIGHT, "m")?;
        }
    }
    speeds(desc)
}

/// Refuses `v` outside `[lo, hi]` (or non-finite), naming `field`.
pub(super) fn in_range(field: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<f64, VehicleError> {
    check_range(v, lo, hi, unit).map_err(|m| VehicleError::field(field, m))
}

/// Refuses `|v| > max`, naming `field`.
pub(super) fn magnitude(field: &str, v: f64, max: f64, unit: &str) -> Result<f64, VehicleError> {
    in_range(field, v, -max, max, unit)
}

/// The counts of the file's tables, before anything is built from them.
pub(super) fn counts(desc: &Description) -> Result<(), VehicleError> {
    let count =
        |field: &str, n: usize, limit: usize, constant: &str| check_count(n, limit, constant).map_err(|m| VehicleError::field(field, m));
    count("wheelset", desc.wheelset.len(), limits::MAX_WHEELSETS, "MAX_WHEELSETS")?;
    count("body", desc.body.len(), limits::MAX_BODIES, "MAX_BODIES")?;
    count("element", desc.element.len(), limits::MAX_ELEMENTS, "MAX_ELEMENTS")?;
    for (i, e) in desc.element.iter().enumerate() {
        for (table, name) in [(&e.force_table, "force_table"), (&e.damping_table, "damping_table")] {
            if let Some(t) = table {
                count(&format!("element[{i}] '{}'.{name}", e.name), t.len(), limits::MAX_TABLE_POINTS, "MAX_TABLE_POINTS")?;
            }
        }
    }
    Ok(())
}

/// The default speed and the solver's switching speed (after their own
/// checks of sign and finiteness).
pub(super) fn speeds(desc: &Description) -> Result<(), VehicleError> {
    in_range("speed", desc.speed, limits::MIN_SPEED, limits::MAX_SPEED, "m/s")?;
    in_range("solver.stiff_below", desc.solver.stiff_below, 0.0, limits::MAX_SPEED, "m/s")?;
    Ok(())
}

/// The numbers of a resolved wheelset; `f` gives the field path of a field.
pub(super) fn wheelset(w: &Wheelset, f: impl Fn(&str) -> String) -> Result<(), VehicleError> {
    use limits::*;
    in_range(&f("mass"), w.mass, MIN_MASS, MAX_MASS, "kg")?;
    in_range(&f("yaw_inertia"), w.yaw_inertia, MIN_INERTIA, MAX_INERTIA, "kg.m2")?;
    in_range(&f("spin_inertia"), w.spin_inertia, 0.0, MAX_INERTIA, "kg.m2")?;
    in_range(&f("r0"), w.r0, MIN_WHEEL_DIMENSION, MAX_WHEEL_DIMENSION, "m")?;
    in_range(&f("l"), w.l, MIN_WHEEL_DIMENSION, MAX_WHEEL_DIMENSION, "m")?;
    magnitude(&f("x"), w.x, MAX_LENGTH, "m")?;
    magnitude(&f("lambda"), w.lambda, MAX_CONICITY, "")?;
    magnitude(&f("epsilon"), w.epsilon, MAX_CONICITY, "")?;
    magnitude(&f("delta0"), w.delta0, MAX_CONTACT_ANGLE, "rad")?;
    in_range(&f("W"), w.axle_load, 0.0, MAX_AXLE_LOAD, "N")?;
    in_range(&f("f11"), w.f11, 0.0, MAX_CREEP_COEFFICIENT, "N")?;
    in_range(&f("f22"), w.f22, 0.0, MAX_CREEP_COEFFICIENT, "N")?;
    magnitude(&f("f23"), w.f23, MAX_CREEP_COEFFICIENT, "N.m")?;
    in_range(&f("f33"), w.f33, 0.0, MAX_CREEP_COEFFICIENT, "N.m2")?;
    let arm = w.l - w.r0 * w.delta0;
    if arm < MIN_WHEEL_DIMENSION {
        return Err(VehicleError::field(
            f("delta0"),
            format!("l − r0·δ0 = {arm:e} m: must be ≥ {MIN_WHEEL_DIMENSION} m (limits::MIN_WHEEL_DIMENSION)"),
        ));
    }
    Ok(())
}

/// The numbers of a resolved body: the inertia of a freedom it has must lie
/// in the physical range, that of a freedom it lacks may be 0.
pub(super) fn body(b: &Body, f: impl Fn(&str) -> String) -> Result<(), VehicleError> {
    use limits::*;
    let lo = |has: bool, min: f64| if has { min } else { 0.0 };
    in_range(&f("mass"), b.mass, lo(b.iy.is_some(), MIN_MASS), MAX_MASS, "kg")?;
    in_range(&f("roll_inertia"), b.roll_inertia, lo(b.iphi.is_some(), MIN_INERTIA), MAX_INERTIA, "kg.m2")?;
    in_range(&f("yaw_inertia"), b.yaw_inertia, lo(b.ipsi.is_some(), MIN_INERTIA), MAX_INERTIA, "kg.m2")?;
    magnitude(&f("x"), b.x, MAX_LENGTH, "m")?;
    Ok(())
}

/// The numbers of a resolved element: stiffness, damping, the bump stop,
/// the tables, and the geometry it was built from (positions and heights
/// within ±[`limits::MAX_LENGTH`], a row's coefficients likewise, its
/// curvature term within ±MAX_LENGTH²).
fn element(e: &super::ElementSpec, el: &super::Element, params: &super::Params, f: impl Fn(&str) -> String) -> Result<(), VehicleError> {
    use limits::*;
    // A destabilising stiffness (a preload's roll stiffness −W·h) only where the element declares it.
    let lo = if e.allow_negative { -MAX_STIFFNESS } else { 0.0 };
    in_range(&f("stiffness"), el.stiffness, lo, MAX_STIFFNESS, "N/m")?;
    in_range(&f("damping"), el.damping, 0.0, MAX_DAMPING, "N.s/m")?;
    if let Some(ks) = el.series_stiffness {
        in_range(&f("series_stiffness"), ks, 0.0, MAX_STIFFNESS, "N/m")?;
    }
    if let Some((c, k)) = el.nonlinear.as_ref().and_then(|n| n.stop) {
        in_range(&f("clearance"), c, 0.0, MAX_LENGTH, "m")?;
        in_range(&f("stop_stiffness"), k, 0.0, MAX_STIFFNESS, "N/m")?;
    }
    for (t, spring, name) in [(&e.force_table, true, "force_table"), (&e.damping_table, false, "damping_table")] {
        if let Some(t) = t {
            table(t, spring, &f(name))?;
        }
    }
    for (v, name) in [(&e.x, "x"), (&e.za, "za"), (&e.zb, "zb")] {
        if let Some(v) = v {
            let field = f(name);
            magnitude(&field, params.eval(v, &field)?, MAX_LENGTH, "m")?;
        }
    }
    for (cname, v) in e.coefficients.iter().flatten() {
        let field = f(&format!("coefficients.\"{cname}\""));
        magnitude(&field, params.eval(v, &field)?, MAX_LENGTH, "")?;
    }
    if let Some(v) = &e.curvature {
        let field = f("curvature");
        magnitude(&field, params.eval(v, &field)?, MAX_LENGTH * MAX_LENGTH, "m2")?;
    }
    Ok(())
}

/// A `force_table` (`spring`) or `damping_table`: points and the slope of
/// every segment within the stiffness or damping range.
pub(super) fn table(points: &[[f64; 2]], spring: bool, field: &str) -> Result<(), VehicleError> {
    use limits::*;
    let (max_slope, constant, unit) = if spring { (MAX_STIFFNESS, "MAX_STIFFNESS", "N/m") } else { (MAX_DAMPING, "MAX_DAMPING", "N.s/m") };
    for (k, p) in points.iter().enumerate() {
        magnitude(&format!("{field}[{k}][0]"), p[0], MAX_LENGTH, "")?;
        magnitude(&format!("{field}[{k}][1]"), p[1], MAX_TABLE_FORCE, "N")?;
    }
    for (k, w) in points.windows(2).enumerate() {
        let slope = (w[1][1] - w[0][1]) / (w[1][0] - w[0][0]);
        if slope.is_nan() || slope.abs() > max_slope {
            return Err(VehicleError::field(
                field,
                format!(
                    "the slope between points {k} and {} is {slope:e} {unit}: allowed |slope| ≤ {max_slope:e} (limits::{constant})",
                    k + 1
                ),
            ));
        }
    }
    Ok(())
}
