//! The nonlinear vehicle model of docs/EQUATIONS.md §6 (Wickens §2.3, §3.5, §7.5–7.6):
//! the right-hand side of the equations of motion with real contact
//! functions, saturating creep laws, flange contact and wheelset spin.
//!
//! # State vector
//! `x = [q (n), q̇ (n), u (series internal coordinates), s_k (one per wheelset)]`
//! with `s_k = Ω_k − V/r_ref,k` the spin deviation (rad/s). `r_ref` is the
//! wheelset's `r0` for the linearised geometry and the table's central
//! rolling radius for profiles.
//!
//! # Physics, per wheelset (V > 0; d = +1 forward, −1 reverse)
//! * Contact functions at `y_rel = y − y0`: rolling radii r_j, contact
//!   angles δ_j, roll φ and lateral contact positions l_j, from the shared
//!   [`ContactTable`](crate::contact::table::ContactTable) or from the linearised (coned) geometry
//!   `r = r0 ± λ·y_rel`, `δ = δ0 ± ε·y_rel/l`, `φ = φ_y·y_rel`, `l_j = l`.
//!   The linearised geometry uses small-angle trigonometry (sin δ → δ,
//!   cos δ → 1) and the nominal radius in the spin creepage, so that for
//!   small motions with linear creep it reduces *exactly* to
//!   [`LinearModel`](crate::dynamics::LinearModel) (up to the f33 terms, which the linear model omits).
//!   Its flange is a dead-band [`FlangeSpring`](crate::contact::derailment::FlangeSpring) beyond ±`flange_clearance`.
//! * Normal forces: vertical wheel loads from the wheelset's vertical and
//!   roll equilibrium, `Q_L + Q_R = W`, `l_L·Q_L − l_R·Q_R = M`, and
//!   `N_j = Q_j/cos δ_j` (rigid contact, the vertical components of the creep
//!   forces neglected). The roll moment M is zero (equal loads `W/2`) unless
//!   `contact.load_height` h is given; then, from the quasi-static roll
//!   equilibrium of the wheelset and what it carries (m_c = W/g − m_w), the
//!   steady lateral force −m_c·a (a = V²κ − gφ0) acts at the carried centre
//!   of mass h above the rail, the wheelset's own −m_w·a at its axle height
//!   r, and what the suspension force F_s adds to it at the axle:
//!   `M = −(h·m_c + r·m_w)·a + r·(F_s + m_c·a)` (the moment of the wheelset's
//!   own ÿ is neglected; the levers l_j are the rigid contacts' positions). A wheel whose Q falls to zero or below carries no force and
//!   `validity` reports wheel lift (the FMU ends the step with fmi2Discard).
//! * Creepages (j = left σ = +1, right σ = −1), from the rigid-body
//!   kinematics of the yawed, spinning wheelset (no small-angle
//!   approximation in ψ; the contact angles are the table's at ψ = 0), in the
//!   rolling frame (σ' = dσ, ẏ' = dẏ, ψ̇_t = ψ̇ + dVκ the yaw rate against
//!   the rails): the contact point P lies σ'·l_j along the axle and x_j
//!   ahead of it on the wheel circle (h_j = √(r_j² − x_j²) below the axle),
//!   `ξx = (V − Ω h_j cos ψ − ψ̇_t (σ' l_j cos ψ + x_j sin ψ))/V`,
//!   `ξy' = (ẏ' − Ω h_j sin ψ + ψ̇_t (x_j cos ψ − σ' l_j sin ψ))/(V cos δ_j)`,
//!   `ω = ψ̇_t cos δ_j / V − σ' sin δ_j cos ψ / r_j` (the rolling speed Ω r_j
//!   taken as V in the spin term). For small angles these are Wickens'
//!   `(V(1 − σ l κ) − dσ l ψ̇ − Ω r)/V`, `d(ẏ/V − dψ)/cos δ`, `(ψ̇ + dVκ)/V − dσ sin δ/r`.
//!   With profiles the contact point leads: `x_j = σ' r_j tan δ_j tan ψ`,
//!   where the yawed wheel's surface normal lies in the rail's cross-section
//!   (the contact table itself is built at ψ = 0); the linearised geometry
//!   has `x_j = 0` and small angles in δ. V below 0.1 m/s is taken as 0.1 m/s;
//!   |ψ| beyond 0.3 rad (`MAX_YAW`) leaves the model's validity.
//! * Reverse running (d = −1, `direction = "reverse"`): the vehicle turned by
//!   180° about the vertical keeps its own coordinates and rolls towards −x;
//!   the rolling frame is its frame turned by 180° (x, y change sign, z
//!   does not), so the creep forces in the vehicle's axes are `Fx = d Fx'`,
//!   `Fy = d Fy'`, `Mz = Mz'`, and the gyroscopic couple changes sign. Ω, the
//!   torque input and the ξx/Fx outputs are along the running direction;
//!   ξy and Fy outputs are in the vehicle's axes. For small motions this is
//!   the linear model's reverse running (the y–ψ cross terms change sign).
//! * Creep forces from `contact.creep_law` with the patch from Hertz at N_j
//!   (table) or, for the linearised geometry, a fixed patch whose Kalker
//!   coefficients are scaled so that the linear law gives the wheelset's
//!   f11, f22, f23, f33 exactly.
//! * Forces on the wheelset in track axes (the contact plane is the rail's):
//!   lateral `F_j = Fy_j cos δ_j − σ N_j sin δ_j` summed (+ flange spring);
//!   yaw `Σ (X_j F_j − Y_j Fx_j + Mz_j cos δ_j) − Iy Ω φ̇ + steer_torque` with
//!   P at `X_j = x_j cos ψ − σ l_j sin ψ`, `Y_j = x_j sin ψ + σ l_j cos ψ`
//!   (for small angles the normal forces' part `ψ l N sin δ` is the
//!   gravitational yaw stiffness of the linear theory; the linearised
//!   geometry levers only that part, omitting the creep forces' second-order
//!   lever as Wickens' linear equations do); spin
//!   `Iy Ω̇ = −Σ h_j (Fx_j cos ψ + Fy'_j sin ψ / cos δ_j) + T`, the torque
//!   conjugate to the creepages' dependence on Ω (−Σ r_j Fx_j for small ψ).
//! * Independently rotating wheels: no longitudinal creep (ξx = 0, Fx = 0),
//!   the spin state is frozen (ṡ = 0) and the torque input is ignored.
//! * Suspension, inertia and body equations: those of [`LinearModel`](crate::dynamics::LinearModel)
//!   (E, D, series branches, curvature terms), plus what bump stops
//!   (`clearance`, `stop_stiffness`) and piecewise-linear characteristics
//!   (`force_table`, `damping_table`) of an element add beyond its linear
//!   k·e + c·ė (the linear model uses the tables' slopes at zero and no stops). The suspension's curvature
//!   and the bodies' centripetal/cant forcing use the mean of the wheelsets'
//!   κ and cant; each wheelset gets its own.
//! * Profiles: a [`ContactTable`](crate::contact::table::ContactTable) per
//!   wheelset (wheelsets of equal `r0` share one through an `Arc`), on the
//!   grid `contact.table_ymax`, `table_step`, with everything placed as the
//!   `[contact]` table says: gauge at `gauge_depth`, the wheels by
//!   `back_to_back` and the profile's `flange_back`, the rail by
//!   `inclination` (or automatic: an inclined rail file is used as it is, an
//!   upright one at 1:40). The wheelset's `r0` is its rolling radius in the
//!   central position: the tape-circle radius is chosen so that the table's
//!   central radius equals it. The wheelsets' λ, δ0, ε and f11…f33 are then
//!   unused: the geometry comes from the profiles, the patch from Hertz at N_j.
//! * Two-point contact (profiles): each wheel has the table's two candidate
//!   points, tread and flange side, with their vertical gaps (0 at the rigid
//!   contact). The wheel load Q is shared by their Hertzian compliance: a
//!   common vertical approach d, N_i = ((d − gap_i)·cos δ_i/k_i)^{3/2} with
//!   k_i the Hertz approach at 1 N, Σ N_i cos δ_i = Q (one point loaded: N =
//!   Q/cos δ exactly). Each loaded point has its own radius, contact angle,
//!   lever arm, creepages, patch and creep forces; the wheel's forces are
//!   their sums, so the load moves onto the flange over the band where the
//!   flange gap is below the Hertz approach instead of jumping (where the
//!   second point exists only between two table rows, as on S1002/UIC60's
//!   flange flank at 6.25 mm, that one 0.05 mm step is still interpolated).
//!   Nadal's angle and the flange flag count a point once it carries 1 % of
//!   the wheel load. A wheel is
//!   in flange contact when a loaded point has δ > 45°.
//!
//! # Outputs
//! `WheelOutput::y` is the lateral force of the wheel on the rail, positive
//! towards that rail's field side (Y of Y/Q); `WheelsetOutput::sum_y =
//! left.y − right.y` is the axle's force on the track in +y (Prud'homme);
//! `power = −V(Fx ξx + Fy ξy)`. With the `linear` creep law utilisation may
//! exceed 1 (the law is unbounded).
//!
//! # Not modelled
//! Body roll in the weight transfer (the carried mass is taken as rigid in
//! roll, its centre of mass at `load_height`), the elasticity of the
//! contact beyond sharing the load (the rigid table gives roll, z and the
//! gaps), more than two points per wheel, the change of the contact
//! geometry itself with yaw (the table is built at ψ = 0; only the lead of
//! the contact point follows ψ), the longitudinal freedom of the wheelset, the lateral velocity of
//! the rails (ẏ0) in the creepages, and the torque on independently
//! rotating wheels.
//!
//! ```no_run
//! use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput};
//! use railfmu::vehicle::{self, Assembly};
//! # fn f(contact: &railfmu::vehicle::ContactSpec) -> Result<(), Box<dyn std::error::Error>> {
//! let asm = Assembly::new(&vehicle::load("wickens-three-axle")?)?;
//! let model = NonlinearModel::new(&asm, contact, std::path::Path::new("."))?;
//! let ws = vec![WheelsetInput::default(); asm.wheelsets.len()];
//! let (x, mut dx) = (vec![0.0; model.n_states()], vec![0.0; model.n_states()]);
//! model.rhs(&x, &Inputs { speed: 40.0, mu: 0.3, wheelsets: &ws, actuators: &[] }, &mut dx);
//! # Ok(()) }
//! ```

pub mod linearise;
mod model;

pub use model::{
    Inputs, MAX_YAW, MIN_SPEED, NonlinearError, NonlinearModel, Validity, WheelOutput, WheelsetInput, WheelsetOutput, profile_table_keys,
};
