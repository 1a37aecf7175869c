//! Large yaw angles in the nonlinear model: the creepages follow the exact
//! kinematics of a yawed, spinning rigid wheelset, and the flange contact
//! point leads the axle (profiles).

use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput, WheelsetOutput};
use railfmu::vehicle::{self, Assembly, ContactSpec};

#[path = "data_common/mod.rs"]
mod data_common;

type M3 = [[f64; 3]; 3];

fn mul(a: &M3, b: &M3) -> M3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}
fn apply(a: &M3, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2])
}
fn rz(t: f64) -> M3 {
    let (s, c) = t.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}
fn ry(t: f64) -> M3 {
    let (s, c) = t.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Creepages of the wheel on side σ by rigid-body kinematics alone: the
/// material point of the wheel at the contact (lateral arm l along the
/// axle, `lead` ahead of the axle, on the circle of radius r) is moved with
/// the wheelset — centre at (V t, y + ẏ t, 0), yaw ψ + ψ̇ t, spin angle Ω t
/// about the axle — and its velocity found by central differences; the
/// angular velocity from Ṙ·Rᵀ. The contact plane is the rail's (normal
/// n = (0, −σ sin δ, cos δ)). Returned: v·x̂/V, v·ŷ/(V cos δ) (the model's
/// convention: the normal part of a lateral slip is taken up by the
/// contact constraint) and ω·n/V.
#[derive(Clone, Copy)]
struct WheelsetMotion {
    /// Forward speed V (m/s).
    v: f64,
    /// Lateral velocity ẏ (m/s).
    yd: f64,
    /// Yaw angle ψ (rad) and its rate ψ̇ (rad/s).
    psi: f64,
    psid: f64,
    /// Spin speed Ω about the axle (rad/s).
    omega: f64,
}

/// Where a wheel touches: side σ = ±1, lateral lever l (m), rolling radius
/// r (m), the lead of the point ahead of the axle (m) and contact angle δ (rad).
#[derive(Clone, Copy)]
struct WheelContact {
    sigma: f64,
    l: f64,
    r: f64,
    lead: f64,
    delta: f64,
}

fn kinematic_creepages(m: WheelsetMotion, c: WheelContact) -> (f64, f64, f64) {
    let WheelsetMotion { v, yd, psi, psid, omega } = m;
    let WheelContact { sigma, l, r, lead, delta } = c;
    let h = (r * r - lead * lead).sqrt();
    let rho = [lead, sigma * l, -h];
    let rot = |t: f64| mul(&rz(psi + psid * t), &ry(omega * t));
    let pos = |t: f64| {
        let p = apply(&rot(t), rho);
        [v * t + p[0], yd * t + p[1], p[2]]
    };
    let dt = 1e-6;
    let (a, b) = (pos(dt), pos(-dt));
    let vel = [0, 1, 2].map(|i| (a[i] - b[i]) / (2.0 * dt));
    let (ra, rb, r0) = (rot(dt), rot(-dt), rot(0.0));
    let mut rdot = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            rdot[i][j] = (ra[i][j] - rb[i][j]) / (2.0 * dt);
        }
    }
    let r0t = [[r0[0][0], r0[1][0], r0[2][0]], [r0[0][1], r0[1][1], r0[2][1]], [r0[0][2], r0[1][2], r0[2][2]]];
    let w = mul(&rdot, &r0t);
    let om = [w[2][1], w[0][2], w[1][0]];
    let n = [0.0, -sigma * delta.sin(), delta.cos()];
    (vel[0] / v, vel[1] / (v * delta.cos()), dot(om, n) / v)
}

/// At ψ = 0.1 rad (far beyond small angles) with lateral and yaw rates and
/// a spin deviation, the model's creepages on both wheels equal the
/// kinematic ones: the coned (linearised) geometry with its contact points
/// on the axle, and the S1002/UIC60 table with the contact point leading
/// by r·tan δ·tan ψ (the point where a yawed wheel's normal is the rail's).
/// The spin term takes the wheel's rolling speed as Ω·r = V (the model's
/// approximation, as in Wickens' linear theory), so the kinematic spin is
/// evaluated with Ω = V/r there.
#[test]
fn creepages_follow_the_rigid_body_kinematics_at_large_yaw() {
    let (v, y, yd, psi, psid) = (20.0, 2.0e-3, 0.3, 0.1, 0.4);
    for table in [false, true] {
        let desc = vehicle::load("wickens-wheelset").unwrap();
        let asm = Assembly::new(&desc).unwrap();
        let spec = if table {
            ContactSpec {
                wheel: Some("MBench_S1002_v3.prw".into()),
                rail: Some("MBench_UIC60_v3.prr".into()),
                inclination: Some(0.0),
                ..ContactSpec::coned("linear")
            }
        } else {
            ContactSpec { flange_clearance: 0.05, ..ContactSpec::coned("linear") }
        };
        let m = NonlinearModel::new(&asm, &spec, &data_common::profiles_dir()).unwrap();
        let n = m.n_coords();
        let mut x = vec![0.0; m.n_states()];
        let (iy, spin_dev) = (0, 0.5);
        x[iy] = y;
        x[iy + 1] = psi;
        x[n + iy] = yd;
        x[n + iy + 1] = psid;
        x[m.spin_index(0)] = spin_dev;
        let ws = [WheelsetInput::default()];
        let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
        let mut out = [WheelsetOutput::default()];
        m.outputs(&x, &inp, &mut out);
        let omega = v / m.reference_radius(0) + spin_dev;
        let w = &asm.wheelsets[0];
        for (sigma, o) in [(1.0, out[0].left), (-1.0, out[0].right)] {
            // The contact point: from the table (single point here) or the linearised geometry.
            let (r, delta, l, lead) = if table {
                let pts = m.table().unwrap().eval_points(y);
                let p = if sigma > 0.0 { pts[0] } else { pts[1] };
                // A single loaded point here: the rigid one (gap 0).
                assert!(o.flange_load == 0.0 || (o.flange_load - o.q).abs() < 1e-9 * o.q, "single contact at y = {y}");
                let t = if p.tread.gap == 0.0 { p.tread } else { p.flange };
                (t.r, t.delta, t.axle_y.abs(), sigma * t.r * t.delta.tan() * psi.tan())
            } else {
                (w.r0 + sigma * w.lambda * y, w.delta0 + sigma * w.epsilon * y / w.l, w.l, 0.0)
            };
            assert!((o.delta - delta).abs() < 1e-12);
            // The linearised geometry takes small angles in δ (cos δ = 1,
            // sin δ = δ) and the nominal radius r0 in the spin.
            let (kx, ky, _) = kinematic_creepages(
                WheelsetMotion { v, yd, psi, psid, omega },
                WheelContact { sigma, l, r, lead, delta: if table { delta } else { 0.0 } },
            );
            let spin_model = if table {
                kinematic_creepages(WheelsetMotion { v, yd, psi, psid, omega: v / r }, WheelContact { sigma, l, r, lead, delta }).2
            } else {
                psid / v - sigma * delta * psi.cos() / w.r0
            };
            eprintln!(
                "{} σ = {sigma}: ξx {:.6e} vs {kx:.6e}, ξy {:.6e} vs {ky:.6e}, spin {:.6e} vs {spin_model:.6e} (lead {:.2} mm)",
                if table { "S1002" } else { "coned" },
                o.xi_x,
                o.xi_y,
                o.spin,
                lead * 1e3
            );
            assert!((o.xi_x - kx).abs() < 1e-7 * kx.abs().max(1e-3), "ξx {} vs {kx}", o.xi_x);
            assert!((o.xi_y - ky).abs() < 1e-7 * ky.abs().max(1e-3), "ξy {} vs {ky}", o.xi_y);
            assert!((o.spin - spin_model).abs() < 1e-7 * spin_model.abs().max(1e-3), "spin {} vs {spin_model}", o.spin);
        }
    }
}

/// The spin equation is the creepages' conjugate (virtual work): the creep
/// forces' torque about the axle is V·Σ(∂ξx/∂Ω·Fx + ∂ξy/∂Ω·Fy), the
/// derivatives taken here by perturbing the spin state and re-reading the
/// creepage outputs (the forces held); at ψ = 0.05 rad with a lateral creep
/// force this differs from the small-angle −Σ r·Fx by the yaw term.
#[test]
fn spin_torque_is_conjugate_to_the_creepages_at_yaw() {
    let desc = vehicle::load("wickens-wheelset").unwrap();
    let asm = Assembly::new(&desc).unwrap();
    let spec = ContactSpec {
        wheel: Some("MBench_S1002_v3.prw".into()),
        rail: Some("MBench_UIC60_v3.prr".into()),
        inclination: Some(0.0),
        ..ContactSpec::coned("linear")
    };
    let m = NonlinearModel::new(&asm, &spec, &data_common::profiles_dir()).unwrap();
    let n = m.n_coords();
    let v = 20.0;
    let mut x = vec![0.0; m.n_states()];
    x[0] = 2.0e-3;
    x[1] = 0.05;
    x[n] = 0.2;
    x[m.spin_index(0)] = 0.3;
    let ws = [WheelsetInput::default()];
    let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut out = [WheelsetOutput::default()];
    m.outputs(&x, &inp, &mut out);
    let base = out[0];
    let ds = 1e-4;
    let mut xp = x.clone();
    xp[m.spin_index(0)] += ds;
    let mut outp = [WheelsetOutput::default()];
    m.outputs(&xp, &inp, &mut outp);
    let mut torque = 0.0;
    let mut small_angle = 0.0;
    for (w, wp) in [(base.left, outp[0].left), (base.right, outp[0].right)] {
        // Virtual power of the forces on the wheel: F · ∂(slip velocity)/∂Ω.
        torque += v * ((wp.xi_x - w.xi_x) / ds * w.fx + (wp.xi_y - w.xi_y) / ds * w.fy);
        small_angle -= w.fx * m.reference_radius(0);
    }
    let mut dx = vec![0.0; m.n_states()];
    m.rhs(&x, &inp, &mut dx);
    let iy = asm.wheelsets[0].spin_inertia;
    let model_torque = dx[m.spin_index(0)] * iy;
    eprintln!("spin torque: model {model_torque:.3} N·m, virtual work {torque:.3} N·m (−Σ r·Fx ≈ {small_angle:.3})");
    assert!((model_torque - torque).abs() < 1e-6 * torque.abs().max(1.0), "{model_torque} vs {torque}");
    assert!((model_torque - small_angle).abs() > 1e-3 * model_torque.abs(), "the yaw term matters here");
}
