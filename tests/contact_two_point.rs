//! Two-point contact of S1002 on UIC60 (Manchester benchmark profiles, rail
//! file already inclined 1:40): the table's tread and flange-side points and
//! the nonlinear model's sharing of the wheel load between them.

use railfmu::contact::table::Side;
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput, WheelsetOutput};
use railfmu::vehicle::{self, Assembly, ContactSpec};

#[path = "data_common/mod.rs"]
mod data_common;

fn model() -> Option<(Assembly, NonlinearModel)> {
    let dir = &data_common::profiles_dir();
    let mut desc = vehicle::load("wickens-wheelset").unwrap();
    desc.set("ky", 0.0).unwrap();
    let asm = Assembly::new(&desc).unwrap();
    let spec = ContactSpec {
        wheel: Some("MBench_S1002_v3.prw".into()),
        rail: Some("MBench_UIC60_v3.prr".into()),
        inclination: Some(0.0),
        ..ContactSpec::coned("shen-hedrick-elkins")
    };
    let m = NonlinearModel::new(&asm, &spec, dir).unwrap();
    Some((asm, m))
}

/// The left wheel's jump from the tread (δ ≈ 0.13 rad) to the flange root
/// (δ ≈ 0.29 rad) near 4.85 mm, where the two points stay within the Hertz
/// approach of each other over tenths of a millimetre of lateral shift. (The
/// later jump onto the flange flank at 6.25 mm happens within one 0.05 mm
/// table step: its second point exists only between two rows.)
fn flange_jump(m: &NonlinearModel) -> f64 {
    let t = m.table().unwrap();
    t.jumps
        .iter()
        .find(|j| j.side == Side::Left && j.y > 0.0 && j.delta_below < 0.2 && j.delta_above > 0.2)
        .expect("a jump to the flange root")
        .y
}

/// Geometry (Wickens §2.3, Fig 2.6): approaching the jump the flange-side
/// point's vertical gap closes; beyond it the tread point has the gap. To
/// first order, a lateral shift dy with the roll dφ = φ'·dy it brings closes
/// the gap between two points of contact angles δ_f, δ_t (track plane), at
/// radius R and lateral positions a_f, a_t on the axle, at the rate
/// (tan δ_f − tan δ_t)(1 + R·φ') − (a_f − a_t)·φ': the roll moves both
/// contact points sideways by R·dφ and lifts the inner one by (a_t − a_f)·dφ.
/// An independent check of the tabulated gaps (at table nodes).
#[test]
fn table_gaps_close_at_the_jump_at_the_rate_the_contact_angles_give() {
    let Some((_, m)) = model() else { return };
    let t = m.table().unwrap();
    let yj = flange_jump(&m);
    let i_jump = ((yj - t.y0) / t.step).floor() as usize;
    let node = |i: usize| t.y0 + i as f64 * t.step;
    // Past the jump the flange-side point carries, the tread has lifted.
    let after = t.eval_points(node(i_jump + 3))[0];
    assert!(after.flange.gap == 0.0 && after.tread.gap > 0.0, "{after:?}");
    // Before it, the flange-side gap closes: its slope against the rate the
    // contact angles give, on intervals 0.05–0.3 mm before the jump.
    for back in [1, 3, 6] {
        let (a, b) = (t.eval_points(node(i_jump - back - 1))[0], t.eval_points(node(i_jump - back))[0]);
        assert!(a.tread.gap == 0.0 && b.tread.gap == 0.0 && a.flange.gap > b.flange.gap && b.flange.gap > 0.0);
        let rate = (a.flange.gap - b.flange.gap) / t.step;
        let roll = t.eval(0.5 * (node(i_jump - back - 1) + node(i_jump - back))).roll_slope;
        let first_order = |p: &railfmu::contact::table::PointPair| {
            (p.flange.delta.tan() - p.tread.delta.tan()) * (1.0 + p.flange.r * roll) - (p.flange.axle_y - p.tread.axle_y) * roll
        };
        let expected = 0.5 * (first_order(&a) + first_order(&b));
        eprintln!(
            "{:.2} mm before the jump at {:.4} mm: gap {:.4e} m, closing rate {rate:.5}, first order {expected:.5}",
            (yj - node(i_jump - back)) * 1e3,
            yj * 1e3,
            b.flange.gap
        );
        assert!((rate / expected - 1.0).abs() < 1e-3, "closing rate {rate} vs {expected}");
    }
}

/// The model shares the load (docs/EQUATIONS.md §6, Hertz): through the two-point band
/// the flange side's share of Q rises monotonically and continuously from 0
/// to 1 and the two points' vertical loads add up to Q (the normal force is
/// their sum at each point's contact angle) (scanned up to 0.1 mm
/// before the next jump, onto the flange flank, where the points change).
#[test]
fn load_moves_onto_the_flange_through_two_point_contact() {
    let Some((asm, m)) = model() else { return };
    let yj = flange_jump(&m);
    let ws = [WheelsetInput::default()];
    let inp = Inputs { speed: 30.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let q = 0.5 * asm.wheelsets[0].axle_load;
    let mut x = vec![0.0; m.n_states()];
    let mut out = [WheelsetOutput::default()];
    let t_pts = m.table().unwrap();
    let lean = t_pts.lean_points(&|_| Default::default());
    let next = m.table().unwrap().jumps.iter().find(|j| j.side == Side::Left && j.y > yj + 1e-4).expect("the jump onto the flange flank").y;
    let (mut last_share, mut band) = (0.0, (f64::NAN, f64::NAN));
    let end = ((next - 1e-4 - yj) / 1e-6) as i32;
    for i in -500..=end {
        let y = yj + i as f64 * 1e-6;
        x[0] = y;
        m.outputs(&x, &inp, &mut out);
        let l = out[0].left;
        let share = l.flange_load / l.q;
        assert!(share >= last_share - 1e-12, "flange share falls at y = {y}: {share} < {last_share}");
        assert!(share - last_share < 0.05, "flange share jumps at y = {y}: {last_share} → {share}");
        assert!((-1e-12..=1.0 + 1e-12).contains(&share));
        if share > 1e-6 && band.0.is_nan() {
            band.0 = y;
        }
        if share < 1.0 - 1e-6 {
            band.1 = y;
        }
        last_share = share;
        // The vertical loads of the two points add up to Q: with the flange
        // side's share carried at its angle, the rest at the tread's.
        // (cos δ as the model reads it: interpolated with the table's points.)
        let pts = lean.eval(y)[0];
        let expected_normal = l.flange_load / pts.flange.cos_delta + (l.q - l.flange_load) / pts.tread.cos_delta;
        assert!((l.normal - expected_normal).abs() < 1e-12 * l.normal, "N {} vs {expected_normal} at y = {y}", l.normal);
        assert!((l.q - q).abs() < 1e-9 * q);
    }
    assert!(last_share > 1.0 - 1e-9, "the flange side carries all before the next jump at {next}: {last_share}");
    eprintln!("two-point band {:.4}–{:.4} mm (jump {:.4} mm)", band.0 * 1e3, band.1 * 1e3, yj * 1e3);
    assert!(band.0 < yj && band.1 > yj, "the band straddles the jump");
}

/// Statics of rigid two-point contact (Wickens §2.3): without friction a
/// wheelset pushed by F rests where the normal forces' lateral components
/// balance it, F = Q_t tan δ_t + Q_f tan δ_f − Q_R tan δ_R (the right wheel
/// on one point); with Q_t + Q_f = Q_R = Q the flange side's share is then
/// s = (F/Q + tan δ_R − tan δ_t)/(tan δ_f − tan δ_t), whatever the compliance. A push
/// between Q·tan δ_t and Q·tan δ_f therefore finds a two-point equilibrium
/// with that share (a single contact would have to sit on the jump).
#[test]
fn pushed_wheelset_rests_in_two_point_contact_with_the_static_share() {
    let Some((asm, m)) = model() else { return };
    let yj = flange_jump(&m);
    let t = m.table().unwrap();
    let [p, right] = t.eval_points(yj);
    let p_right = right.tread;
    let ws = [WheelsetInput::default()];
    let inp = Inputs { speed: 30.0, mu: 0.0, wheelsets: &ws, actuators: &[] };
    let q = 0.5 * asm.wheelsets[0].axle_load;
    let n = m.n_coords();
    let mut dx = vec![0.0; m.n_states()];
    for frac in [0.25, 0.5, 0.75] {
        let push = q * (p.tread.delta.tan() + frac * (p.flange.delta.tan() - p.tread.delta.tan()) - p_right.delta.tan());
        let resid = |y: f64, dx: &mut Vec<f64>| {
            let mut x = vec![0.0; m.n_states()];
            x[0] = y;
            m.rhs(&x, &inp, dx);
            dx[n] * asm.wheelsets[0].mass + push
        };
        // Bisect on the band around the jump (the contact force rises through it).
        let (mut lo, mut hi) = (yj - 0.5e-3, yj + 1.0e-3);
        assert!(resid(lo, &mut dx) > 0.0 && resid(hi, &mut dx) < 0.0);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if resid(mid, &mut dx) > 0.0 { lo = mid } else { hi = mid }
        }
        let mut x = vec![0.0; m.n_states()];
        x[0] = 0.5 * (lo + hi);
        let mut out = [WheelsetOutput::default()];
        m.outputs(&x, &inp, &mut out);
        let pts = t.eval_points(x[0])[0];
        let (tt, tf) = (pts.tread.delta.tan(), pts.flange.delta.tan());
        let share = out[0].left.flange_load / out[0].left.q;
        let expected = (push / q + out[0].right.delta.tan() - tt) / (tf - tt);
        eprintln!("push {:.3}·Q: y = {:.5} mm, flange share {share:.4}, statics {expected:.4}", push / q, x[0] * 1e3);
        assert!(share > 0.05 && share < 0.95);
        assert!((share - expected).abs() < 2e-3, "share {share} vs statics {expected}");
    }
}
