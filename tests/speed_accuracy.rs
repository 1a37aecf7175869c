//! Issue 14.6: the speed-ups keep the answers. The code as it runs (one
//! integrator carried across 1 ms communication points, its step size kept,
//! tolerance 1e-6 with the simulation's absolute part 1e-3 of it and the
//! wheelset spins' scaled by V/r0, the lean right-hand side) is compared
//! with a reference of the same equations at tolerance 1e-9, every state's
//! absolute part 1e-12 (no scaling), whose integrator is restarted at every
//! communication point (its step size chosen afresh each time, as a plain
//! host loop would):
//!
//! * hunting limit cycles (the three-axle vehicle's on the coned wheel, the
//!   coach's on S1002/UIC60, the default tolerance of `railfmu hunting`):
//!   amplitude and frequency within 0.5 %;
//! * steady curving on the S1002/UIC60 profiles: the wheelsets' lateral
//!   displacements and yaw angles within 0.1 %.
//!
//! The reference is an independent calculation in the sense that matters
//! here: its error is three orders of magnitude smaller, and nothing of the
//! step-size carrying is in it.

use std::path::Path;

use railfmu::dynamics::integrate::{Dopri5, Tolerance};
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput};
use railfmu::vehicle::{self, Assembly, ContactSpec};

/// Communication step, s.
const H: f64 = 1e-3;

/// The subject: tolerance 1e-6 as `Simulation` sets it (abs = 1e-3·rel),
/// one integrator for the whole run.
const FAST: Tolerance = Tolerance { rel: 1e-6, abs: 1e-9 };
/// The reference: tolerance 1e-9, abs 1e-12.
const REFERENCE: Tolerance = Tolerance { rel: 1e-9, abs: 1e-12 };

/// Runs `m` from `x` for `t_end` seconds in 1 ms calls and hands every
/// communication point's state to `sample`. With `restart` the integrator
/// forgets its step size before each call (the reference); without, it runs
/// as the simulation does, the spins' absolute tolerance scaled by the model.
fn run(m: &NonlinearModel, inp: &Inputs, x: &mut [f64], t_end: f64, tol: Tolerance, restart: bool, mut sample: impl FnMut(f64, &[f64])) {
    let mut solver = Dopri5::new(m.n_states());
    if !restart {
        let mut scale = vec![1.0; m.n_states()];
        m.abs_tolerance_scales(inp.speed, &mut scale);
        solver.set_abs_scale(&scale);
    }
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, inp, dx);
    let steps = (t_end / H).round() as usize;
    for k in 0..steps {
        let t0 = k as f64 * H;
        if restart {
            solver.restart();
        }
        solver.integrate(&mut rhs, t0, t0 + H, x, tol).unwrap();
        assert!(x.iter().all(|v| v.is_finite()), "finite state at t = {} s", t0 + H);
        sample(t0 + H, x);
    }
}

/// Amplitude (half peak-to-peak) and frequency (upward zero crossings,
/// linearly interpolated) of state `i` over the last `window` seconds, from
/// `x_i = start` with every other state 0.
fn cycle(m: &NonlinearModel, inp: &Inputs, (i, start): (usize, f64), t_end: f64, window: f64, tol: Tolerance, restart: bool) -> (f64, f64) {
    let mut x = vec![0.0; m.n_states()];
    x[i] = start;
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    let mut zeros = Vec::new();
    let mut prev = x[i];
    run(m, inp, &mut x, t_end, tol, restart, |t, x| {
        if t > t_end - window {
            lo = lo.min(x[i]);
            hi = hi.max(x[i]);
            if prev < 0.0 && x[i] >= 0.0 {
                zeros.push(t - H + H * (-prev) / (x[i] - prev));
            }
        }
        prev = x[i];
    });
    assert!(zeros.len() >= 3, "an oscillation over the last {window} s: {} upward crossings", zeros.len());
    let f = (zeros.len() - 1) as f64 / (zeros[zeros.len() - 1] - zeros[0]);
    (0.5 * (hi - lo), f)
}

/// The three-axle vehicle with h1 = 3 m on the coned wheel with a 7 mm
/// flange clearance and a 20 MN/m flange spring, linear (Kalker) creep, at
/// 178 m/s: above its linear bifurcation speed (≈ 166.7 m/s, docs/EQUATIONS.md §7) the
/// steering mode grows into a flange-bounded limit cycle of about 6.9 mm at
/// 7.7 Hz (tests/nonlinear_limit_cycle.rs).
#[test]
fn limit_cycle_amplitude_and_frequency_within_half_a_percent() {
    let mut desc = vehicle::load("wickens-three-axle").unwrap();
    desc.set("h1", 3.0).unwrap();
    let asm = Assembly::new(&desc).unwrap();
    let spec = ContactSpec { flange_stiffness: 20e6, ..ContactSpec::coned("linear") };
    let m = NonlinearModel::new(&asm, &spec, Path::new(".")).unwrap();
    let ws = vec![WheelsetInput::default(); asm.wheelsets.len()];
    let inp = Inputs { speed: 178.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    // A limit cycle, not decay or divergence (the flange bounds it, 5–10 mm).
    cycles_agree("three-axle at 178 m/s", &m, &inp, (0, 1e-3), 10.0, (5e-3, 10e-3));
}

/// The cycle of the running code against the reference's from the same
/// start: the reference's amplitude within `expected` (m), the running
/// code's amplitude and frequency within 0.5 % of it.
fn cycles_agree(label: &str, m: &NonlinearModel, inp: &Inputs, start: (usize, f64), t_end: f64, expected: (f64, f64)) {
    let (a_fast, f_fast) = cycle(m, inp, start, t_end, 1.0, FAST, false);
    let (a_ref, f_ref) = cycle(m, inp, start, t_end, 1.0, REFERENCE, true);
    eprintln!(
        "{label}: tol 1e-6 carried {:.4} mm at {f_fast:.4} Hz; tol 1e-9 restarted {:.4} mm at {f_ref:.4} Hz",
        a_fast * 1e3,
        a_ref * 1e3
    );
    assert!(a_ref > expected.0 && a_ref < expected.1, "{label}: the reference's cycle {a_ref} m, expected {expected:?}");
    assert!((a_fast - a_ref).abs() <= 0.005 * a_ref, "{label}: amplitude {a_fast} m vs reference {a_ref} m");
    assert!((f_fast - f_ref).abs() <= 0.005 * f_ref, "{label}: frequency {f_fast} Hz vs reference {f_ref} Hz");
}

/// The Manchester coach on S1002/UIC60 with Shen–Hedrick–Elkins creep at
/// 64 m/s, started with the leading wheelset at 3 mm: above its nonlinear
/// critical speed (55.1 m/s, tests/python/test_nonlinear_coach.py) the
/// leading bogie settles on a limit cycle of about 1.9 mm at 5.5 Hz
/// (`railfmu hunting`'s diagram in BENCHMARKS.md: 1.865 mm, 5.516 Hz).
/// Wheelset spins in the error norm scaled as the simulation scales them.
#[test]
fn coach_limit_cycle_on_profiles_within_half_a_percent() {
    let (asm, m) = coach_on_profiles(64.0);
    let ws = vec![WheelsetInput::default(); asm.wheelsets.len()];
    let inp = Inputs { speed: 64.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    cycles_agree("coach at 64 m/s", &m, &inp, (asm.wheelsets[0].iy, 3e-3), 8.0, (1.5e-3, 2.3e-3));
}

/// The Manchester coach with S1002/UIC60 and Shen–Hedrick–Elkins at `speed`.
fn coach_on_profiles(speed: f64) -> (Assembly, NonlinearModel) {
    let mut d = vehicle::load("manchester-coach").unwrap();
    d.speed = speed;
    let profiles = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    let contact = format!(
        "\n[contact]\nmodel = \"nonlinear\"\nwheel = \"{}\"\nrail = \"{}\"\ncreep_law = \"shen-hedrick-elkins\"\n",
        profiles.join("MBench_S1002_v3.prw").display(),
        profiles.join("MBench_UIC60_v3.prr").display()
    );
    let desc = vehicle::Description::from_toml(&(d.to_toml() + &contact), "manchester-coach-nonlinear").unwrap();
    let asm = Assembly::new(&desc).unwrap();
    let m = NonlinearModel::new(&asm, desc.contact.as_ref().unwrap(), Path::new(".")).unwrap();
    (asm, m)
}

/// The Manchester coach on S1002/UIC60 with Shen–Hedrick–Elkins creep at
/// 30 m/s in a 1200 m curve without cant (unbalanced 0.75 m/s²): run from
/// the centred state until steady; every wheelset's y and ψ at 6 s.
#[test]
fn curve_steady_state_within_a_tenth_of_a_percent() {
    let (asm, m) = coach_on_profiles(30.0);
    let ws = vec![WheelsetInput { kappa: 1.0 / 1200.0, ..Default::default() }; asm.wheelsets.len()];
    let inp = Inputs { speed: 30.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let iy: Vec<usize> = (0..asm.wheelsets.len()).map(|k| asm.wheelsets[k].iy).collect();
    let t_end = 6.0;
    let steady = |tol: Tolerance, restart: bool| {
        let mut x = vec![0.0; m.n_states()];
        let mut earlier = Vec::new();
        run(&m, &inp, &mut x, t_end, tol, restart, |t, x| {
            if (t - (t_end - 1.0)).abs() < 0.5 * H {
                earlier = iy.iter().flat_map(|&i| [x[i], x[i + 1]]).collect();
            }
        });
        let now: Vec<f64> = iy.iter().flat_map(|&i| [x[i], x[i + 1]]).collect();
        (now, earlier)
    };
    let (fast, fast_before) = steady(FAST, false);
    let (reference, ref_before) = steady(REFERENCE, true);
    for (k, ((f, r), (fb, rb))) in fast.iter().zip(&reference).zip(fast_before.iter().zip(&ref_before)).enumerate() {
        let what = if k % 2 == 0 { "y" } else { "psi" };
        eprintln!("wheelset {} {what}: tol 1e-6 {f:.6e} (1 s earlier {fb:.6e}), tol 1e-9 {r:.6e} (1 s earlier {rb:.6e})", k / 2 + 1);
        // Steady: the last second moved it by less than 0.1 %.
        assert!((r - rb).abs() <= 1e-3 * r.abs(), "reference not steady: {rb} then {r}");
        assert!((f - r).abs() <= 1e-3 * r.abs(), "wheelset {} {what}: {f} vs reference {r}", k / 2 + 1);
    }
    // The curve displaces the leading wheelset (by millimetres: not a
    // comparison of zeros).
    assert!(reference[0].abs() > 1e-4, "leading wheelset displaced in the curve: {} m", reference[0]);
}
