//! Wheel–rail contact: profiles, contact-point search, contact functions,
//! Hertz and Kalker theory, creep force laws, flange and derailment limits.
//! Knows nothing of vehicles or FMI. All quantities SI (m, rad, N, Pa).
//!
//! The pipeline, one module per step:
//!
//! | module | job |
//! |---|---|
//! | [`read`] | SIMPACK `.prw`/`.prr`, MiniProf `.ban`, two-column CSV → [`profile::Profile`] |
//! | [`profile`] | profile points, analytic cones and flat rails, smoothing to a C² curve, cant estimate |
//! | [`spline`] | Reinsch cubic smoothing spline (continuous curvature) |
//! | [`setup`] | gauge, rail inclination, wheel spacing, nominal radius → placed profiles |
//! | [`geometry`] | rigid contact search at one lateral displacement (Wickens §2.3 eqs 1–11) |
//! | [`table`] | contact-function tables over y, allocation-free `eval(y)`, located contact jumps |
//! | [`conicity`] | equivalent conicity (EN 15302 harmonic, Klingel), r0, δ0, ε, σ, flangeway clearance |
//! | [`report`] | all of the above for one profile pair (what `railfmu geometry` prints) |
//! | [`hertz`] | Hertz semi-axes and approach from curvatures and load (elliptic integrals) |
//! | [`kalker`] | Kalker's C11, C22, C23, C33 and f11 … f33 (embedded table, Kalker 1990) |
//! | [`creep`] | creep laws `linear`, `shen-hedrick-elkins`, `polach`, `fastsim` |
//! | [`derailment`] | Nadal's Y/Q limit, Prud'homme's track-shift limit, flange spring for cones |
//!
//! The sources of every embedded table and coefficient, the published
//! results the tests compare with, and the origin of the test profiles are
//! listed in `docs/CONTACT.md`.
//!
//! Conventions (docs/EQUATIONS.md §1–2): track axes with `y` lateral, positive to the
//! left, and `z` down; the left wheel is at `+y`. The roll angle is positive
//! when the left wheel rises (so `φ ≈ +φ_y·y` for a coned wheelset); contact
//! angles are positive towards flange contact on each wheel; creep forces act
//! on the wheel, `Fx = −f11·ξx`, `Fy = −f22·ξy − f23·ω`, `Mz = f23·ξy − f33·ω`.
//!
//! # For the nonlinear vehicle model
//!
//! Build the table once, then per right-hand-side call interpolate it, load
//! the Hertz shape and call the creep law — none of these allocate:
//!
//! ```
//! use railfmu::contact::{creep::{CreepInput, CreepLaw}, geometry::WheelsetGeometry,
//!     hertz, kalker::ContactPatch, profile::Profile, setup::{ContactSetup, WheelSpacing},
//!     table::{ContactTable, TableOptions}};
//!
//! // Offline: a 1:20 cone on flat-topped rails (or profiles from `read::read_profile`).
//! let setup = ContactSetup { gauge: 1.5, gauge_depth: 0.005, rail_rotation: 0.0,
//!     wheel_spacing: WheelSpacing::TapeCircles { distance: 1.5 }, ..ContactSetup::default() };
//! let geometry = WheelsetGeometry::symmetric(&Profile::coned_wheel(0.05, 0.07)?,
//!     &Profile::flat_rail(0.06, 0.01)?, &setup)?;
//! let table = ContactTable::build(&geometry, &TableOptions { ymax: 0.008, step: 1e-4 })?;
//! let law: CreepLaw = "polach".parse()?;
//!
//! // Per call: contact functions at the wheelset's lateral displacement …
//! let s = table.eval(0.002);
//! let (r_left, delta_left, roll) = (s.row.r_left, s.row.delta_left, s.row.roll);
//! assert!(r_left > 0.45 && roll > 0.0);
//! // … the Hertz patch for the current normal force (E* of steel) …
//! let e_star = hertz::contact_modulus_from_shear(82e9, 0.28);
//! let patch_l = s.row.hertz_left.load(50e3, e_star);
//! let patch = ContactPatch::new(patch_l.a, patch_l.b, 82e9, 0.28)?;
//! // … and the creep forces for the creepages of docs/EQUATIONS.md §2.
//! let spin = -delta_left / r_left; // ω = ψ̇/V − δ/r on the left wheel, ψ̇ = 0
//! let f = law.forces(&patch, &CreepInput { xi_x: -1e-3, xi_y: 5e-4, spin,
//!     normal_force: 50e3, mu: 0.3, speed: 30.0 });
//! assert!(f.utilisation <= 1.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! [`kalker::ContactPatch::new`] looks up Kalker's table (a few hundred
//! flops); a model that wants even less per call can keep the patch of the
//! previous step when a/b has not changed. FASTSIM's cost grows with its grid
//! (`FastsimGrid { nx, ny }`, default 30 × 30).

// `!(x > 0.0)` is used on purpose throughout: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod conicity;
pub mod creep;
pub mod derailment;
pub mod elliptic;
pub mod error;
pub mod geometry;
pub mod hertz;
pub mod kalker;
pub mod numeric;
pub mod profile;
pub mod read;
pub mod report;
pub mod setup;
pub mod spline;
pub mod table;
pub mod table_file;
