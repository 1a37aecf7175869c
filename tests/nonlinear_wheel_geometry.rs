//! The nonlinear model's wheel–rail geometry comes from the vehicle: each
//! wheelset's `r0` is its central rolling radius on the profiles, and the
//! `[contact]` table places wheels and rails (no profile or vehicle constant
//! in the model code).

#[path = "data_common/mod.rs"]
mod data_common;

use railfmu::contact::read::read_profile;
use railfmu::contact::setup::{ContactSetup, WheelSpacing};
use railfmu::contact::{geometry::WheelsetGeometry, profile::ProfileKind};
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput, WheelsetOutput};
use railfmu::vehicle::{self, Assembly, ContactSpec};

fn s1002(spec: ContactSpec) -> ContactSpec {
    ContactSpec { wheel: Some("MBench_S1002_v3.prw".into()), rail: Some("MBench_UIC60_v3.prr".into()), inclination: Some(0.0), ..spec }
}

/// A two-axle vehicle with 0.425 m wheels on the leading and 0.46 m wheels
/// on the trailing wheelset: each table's central rolling radius is its
/// wheelset's r0, and rolling freely at 30 m/s each wheelset spins at
/// V/Ω ≈ r0 (Ω is an output). S1002 on this UIC60 touches at two points near
/// the centre (the contact jumps at ±0.21 mm), which share the load: without
/// a torque the longitudinal creep forces of the two points cancel, so the
/// rolling radius V/Ω lies between the two points' radii — the independent
/// bound checked here — and within 0.05 % of r0.
#[test]
fn each_wheelset_rolls_on_its_own_radius() {
    let mut desc = vehicle::load("wickens-two-axle").unwrap();
    desc.set("r0", 0.425).unwrap();
    let mut asm = Assembly::new(&desc).unwrap();
    // Unequal wheels: the trailing wheelset's radius differs.
    asm.wheelsets[1].r0 = 0.46;
    let spec = s1002(ContactSpec::coned("shen-hedrick-elkins"));
    let m = NonlinearModel::new(&asm, &spec, &data_common::profiles_dir()).unwrap();
    for (k, r0) in [(0, 0.425), (1, 0.46)] {
        let row = m.table_of(k).unwrap().eval(0.0).row;
        let r = 0.5 * (row.r_left + row.r_right);
        assert!((r - r0).abs() < 1e-9, "wheelset {k} ({}): central radius {r} m, r0 {r0} m", asm.wheelsets[k].name);
        assert!((m.reference_radius(k) - r0).abs() < 1e-9);
    }
    assert!(!std::sync::Arc::ptr_eq(m.table_of(0).unwrap(), m.table_of(1).unwrap()), "unequal wheels: a table each");

    // Roll freely from rest at the wrong spin: Ω settles at V/r0 per wheelset.
    let v = 30.0;
    let ws = vec![WheelsetInput::default(); 2];
    let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut x = vec![0.0; m.n_states()];
    for k in 0..2 {
        x[m.spin_index(k)] = 0.5; // rad/s off the rolling spin
    }
    let mut solver = railfmu::dynamics::integrate::Dopri5::new(m.n_states());
    let tol = railfmu::dynamics::integrate::Tolerance { rel: 1e-9, abs: 1e-12 };
    solver.integrate(&mut |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx), 0.0, 2.0, &mut x, tol).unwrap();
    let mut out = vec![WheelsetOutput::default(); 2];
    m.outputs(&x, &inp, &mut out);
    for (k, r0) in [(0, 0.425), (1, 0.46)] {
        let rolling = v / out[k].omega;
        let pair = m.table_of(k).unwrap().eval_points(0.0)[0];
        let (lo, hi) = (pair.tread.r.min(pair.flange.r), pair.tread.r.max(pair.flange.r));
        assert!(pair.flange.gap < 1e-5, "two points at the centre (gap {} m)", pair.flange.gap);
        assert!(rolling > lo - 1e-12 && rolling < hi + 1e-12, "wheelset {k}: V/Ω = {rolling} m outside the points' radii {lo}..{hi} m");
        assert!((rolling / r0 - 1.0).abs() < 5e-4, "wheelset {k}: V/Ω = {rolling} m, r0 = {r0} m");
    }
}

/// The `[contact]` placement reaches the contact search: a wider
/// back-to-back (flange back moved outwards by 2 mm each side) shifts the
/// table exactly as the contact module placed the same way does, and the
/// flange-back coordinate of the profile moves the wheels the other way by
/// the same amount (back_to_back/2 − flange_back is the tape-circle offset).
#[test]
fn contact_fields_place_the_profiles() {
    let asm = Assembly::new(&vehicle::load("wickens-wheelset").unwrap()).unwrap();
    let r0 = asm.wheelsets[0].r0;
    let dir = data_common::profiles_dir();
    let base = s1002(ContactSpec::coned("linear"));
    let wide = ContactSpec { back_to_back: base.back_to_back + 0.004, ..base.clone() };
    let moved = ContactSpec { flange_back: base.flange_back - 0.002, ..base.clone() };
    let t_wide = NonlinearModel::new(&asm, &wide, &dir).unwrap().table().unwrap().clone();
    let t_moved = NonlinearModel::new(&asm, &moved, &dir).unwrap().table().unwrap().clone();
    // Independent: the contact module with the same placement, its tape
    // radius chosen to give r0 at the centre.
    let wheel = read_profile(&data_common::profile("MBench_S1002_v3.prw"), Some(ProfileKind::Wheel)).unwrap();
    let rail = read_profile(&data_common::profile("MBench_UIC60_v3.prr"), Some(ProfileKind::Rail)).unwrap();
    let setup = |r: f64| ContactSetup {
        rail_rotation: 0.0,
        wheel_spacing: WheelSpacing::BackToBack { distance: 1.364, flange_back_y: -0.070 },
        nominal_radius: r,
        ..ContactSetup::default()
    };
    let c0 = WheelsetGeometry::symmetric(&wheel, &rail, &setup(r0)).unwrap().solve(0.0).unwrap();
    let above = 0.5 * (c0.left.rolling_radius + c0.right.rolling_radius) - r0;
    let g = WheelsetGeometry::symmetric(&wheel, &rail, &setup(r0 - above)).unwrap();
    for y in [-0.006, -0.002, 0.0, 0.003, 0.0071] {
        let c = g.solve(y).unwrap();
        for t in [&t_wide, &t_moved] {
            let row = t.eval(y).row;
            assert!((row.r_left - c.left.rolling_radius).abs() < 1e-6 && (row.delta_right - c.right.contact_angle).abs() < 1e-5, "y = {y}");
        }
    }
    // And it differs from the standard placement (the fields are not ignored).
    let t_std = NonlinearModel::new(&asm, &base, &dir).unwrap().table().unwrap().clone();
    assert!((t_std.eval(0.0).row.axle_y_left - t_wide.eval(0.0).row.axle_y_left).abs() > 1e-4);
}

/// A field out of range is named.
#[test]
fn bad_placement_names_the_field() {
    let asm = Assembly::new(&vehicle::load("wickens-wheelset").unwrap()).unwrap();
    let dir = data_common::profiles_dir();
    for (spec, name) in [
        (ContactSpec { gauge: 0.1, ..s1002(ContactSpec::coned("linear")) }, "contact.gauge"),
        (ContactSpec { gauge_depth: 0.2, ..s1002(ContactSpec::coned("linear")) }, "contact.gauge_depth"),
        (ContactSpec { table_step: 0.0, ..s1002(ContactSpec::coned("linear")) }, "contact.table_step"),
        (ContactSpec { table_ymax: 0.5, ..s1002(ContactSpec::coned("linear")) }, "contact.table_ymax"),
    ] {
        let e = NonlinearModel::new(&asm, &spec, &dir).unwrap_err().to_string();
        assert!(e.starts_with(name), "{name}: {e}");
    }
}
