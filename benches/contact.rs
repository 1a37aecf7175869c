//! Benchmarks of the contact layer (`railfmu::contact`):
//!
//! * `contact/table build S1002-UIC60`: the contact-function table of the
//!   Manchester benchmark pair (±10 mm, 0.05 mm steps, 401 rows; rayon over
//!   the rows) from the placed profiles, and with the placing
//!   (`WheelsetGeometry::symmetric`: smoothing splines of both profiles);
//! * `contact/table eval`: one `ContactTable::eval` (interpolation);
//! * `contact/hertz`: the full Hertz solution from curvatures and load
//!   (elliptic integrals) and the per-call path of the nonlinear model
//!   (`HertzShape::load` of a tabulated shape), and Kalker's coefficient
//!   look-up (`ContactPatch::new`);
//! * `contact/creep`: one force evaluation of each law on a 6 × 4 mm patch
//!   at ξx = 1e-3, ξy = 5e-4, ω = 0.5 rad/m, N = 50 kN, μ = 0.3 — linear,
//!   Shen–Hedrick–Elkins, Polach, FASTSIM on its default 30 × 30 grid and at
//!   twice the resolution (60 × 60).
//!
//! Profiles are read from `data/profiles` (relative to the crate
//! root; `RAILFMU_DATA` overrides the data directory). Run:
//! `cargo bench --bench contact` (`-- creep` etc. to filter).

use criterion::{BenchmarkId, Criterion, criterion_group};
use railfmu::contact::creep::{CreepInput, CreepLaw, FastsimGrid, PolachParams};
use railfmu::contact::geometry::WheelsetGeometry;
use railfmu::contact::hertz;
use railfmu::contact::kalker::ContactPatch;
use railfmu::contact::profile::Profile;
use railfmu::contact::read::read_profile;
use railfmu::contact::setup::ContactSetup;
use railfmu::contact::table::{ContactTable, TableOptions};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

fn profile(name: &str) -> Profile {
    let dir = std::env::var("RAILFMU_DATA").map(PathBuf::from).unwrap_or_else(|_| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data"));
    read_profile(&dir.join("profiles").join(name), None).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// S1002 on UIC60 as in the Manchester benchmark: the rail file is already
/// inclined 1:40, gauge 1435 mm at 14 mm, back-to-back 1360 mm, r = 0.46 m.
fn s1002_uic60(wheel: &Profile, rail: &Profile) -> WheelsetGeometry {
    let setup = ContactSetup { rail_rotation: 0.0, ..ContactSetup::default() };
    WheelsetGeometry::symmetric(wheel, rail, &setup).expect("benchmark pair places")
}

fn table_benches(c: &mut Criterion) {
    let wheel = profile("MBench_S1002_v3.prw");
    let rail = profile("MBench_UIC60_v3.prr");
    let geometry = s1002_uic60(&wheel, &rail);
    let options = TableOptions::default();
    let mut g = c.benchmark_group("contact/table build S1002-UIC60");
    g.sample_size(20).measurement_time(Duration::from_secs(8));
    g.bench_function("table from placed profiles", |b| b.iter(|| ContactTable::build(black_box(&geometry), &options).unwrap()));
    g.bench_function("placing + table", |b| b.iter(|| ContactTable::build(&s1002_uic60(black_box(&wheel), &rail), &options).unwrap()));
    g.finish();

    let table = ContactTable::build(&geometry, &options).unwrap();
    let mut g = c.benchmark_group("contact/table eval");
    // Displacements spread over the table so that no single cell stays hot.
    let ys: Vec<f64> = (0..1024).map(|i| -0.0095 + 0.019 * ((i * 397) % 1024) as f64 / 1024.0).collect();
    let mut k = 0usize;
    g.bench_function("one eval", |b| {
        b.iter(|| {
            k = (k + 1) & 1023;
            table.eval(black_box(ys[k]))
        })
    });
    g.finish();

    // Hertz: the central contact's curvatures of the benchmark pair.
    let row = table.eval(0.0).row;
    let shape = row.hertz_left;
    let e_star = hertz::contact_modulus_from_shear(82e9, 0.28);
    let mut g = c.benchmark_group("contact/hertz");
    // Rolling-direction curvature 1/r of the wheel; lateral: wheel + rail.
    let (kx, ky) = (1.0 / row.r_left, (row.curvature_wheel_left + row.curvature_rail_left).max(1e-3));
    g.bench_function("hertz from curvatures", |b| {
        b.iter(|| hertz::hertz(black_box(kx), black_box(ky), black_box(50e3), 210e9, 0.28).unwrap())
    });
    g.bench_function("tabulated shape, load", |b| b.iter(|| black_box(&shape).load(black_box(50e3), e_star)));
    g.bench_function("Kalker coefficients (ContactPatch::new)", |b| {
        b.iter(|| ContactPatch::new(black_box(6e-3), black_box(4e-3), 82e9, 0.28).unwrap())
    });
    g.finish();
}

fn creep_benches(c: &mut Criterion) {
    let patch = ContactPatch::new(6e-3, 4e-3, 82e9, 0.28).unwrap();
    let input = CreepInput { xi_x: 1e-3, xi_y: 5e-4, spin: 0.5, normal_force: 50e3, mu: 0.3, speed: 30.0 };
    let d = FastsimGrid::default();
    let laws = [
        ("linear".to_string(), CreepLaw::Linear),
        ("shen-hedrick-elkins".to_string(), CreepLaw::ShenHedrickElkins),
        ("polach".to_string(), CreepLaw::Polach(PolachParams::default())),
        (format!("fastsim {}x{}", d.nx, d.ny), CreepLaw::Fastsim(d)),
        (format!("fastsim {}x{}", 2 * d.nx, 2 * d.ny), CreepLaw::Fastsim(FastsimGrid { nx: 2 * d.nx, ny: 2 * d.ny })),
    ];
    let mut g = c.benchmark_group("contact/creep");
    g.measurement_time(Duration::from_secs(4));
    for (name, law) in &laws {
        g.bench_with_input(BenchmarkId::from_parameter(name), law, |b, law| b.iter(|| law.forces(black_box(&patch), black_box(&input))));
    }
    g.finish();
}

criterion_group!(benches, table_benches, creep_benches);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
}
