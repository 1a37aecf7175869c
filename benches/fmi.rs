//! B3: FMI overhead through the release cdylib, loaded with libloading as
//! a host would (the test harness of tests/fmi_common is reused).
//!
//! * `fmi2DoStep` "with nothing to integrate": the vehicle at rest
//!   (all coordinates zero, zero track inputs). The linear model still runs
//!   its integrator over the 1 ms step (Dormand–Prince stages on a zero
//!   state, one accepted step at least): this is the floor of a step, the
//!   FMI call overhead plus one minimal integration. A step with motion
//!   (3 mm start offset) is measured beside it.
//! * `fmi2GetReal` of 100 variables in one call (ns per variable).
//! * the real-time factor of the linear three-axle vehicle: 10 s simulated
//!   at 1 ms steps, tolerance 1e-6 (the linear counterpart of B1).
//!
//! * B1: the nonlinear Manchester coach (S1002/UIC60 profiles, Shen–Hedrick–
//!   Elkins creep) at 50 m/s on tangent track with a generated lateral
//!   irregularity (ERRI low spectrum, seed 7) fed through `track.y0`, 10 s
//!   simulated through the FMU at 1 ms steps, tolerance 1e-6: the real-time
//!   factor.
//! * B2: one evaluation of the nonlinear right-hand side (ns), and heap
//!   allocations per `do_step` of the simulation layer (a counting global
//!   allocator; the FMU's own allocator is not this one, so this is measured
//!   on the rlib's `Simulation`, the same code the FMU runs).
//!
//! Build the cdylib first: `cargo build --release && cargo bench --bench fmi`.
//! `RAILFMU_BENCH_VEHICLE` chooses the vehicle of B3 (default
//! wickens-three-axle); `RAILFMU_BENCH_ONLY=fmi` or `=nonlinear` runs one
//! of the two groups (B3, or B1 + B2).

#[path = "../tests/fmi_common/mod.rs"]
mod fmi_common;

mod common;

use common::{coach_nonlinear, irregularity};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use fmi_common::*;
use std::hint::black_box;
use std::time::Duration;

const H: f64 = 1e-3;

/// Counts allocations (calls of alloc/realloc) of this process.
struct Counting;

static ALLOCATIONS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

// SAFETY: forwards every call to the system allocator unchanged.
unsafe impl std::alloc::GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        // SAFETY: the caller's contract is passed on.
        unsafe { std::alloc::System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        // SAFETY: as above.
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { std::alloc::System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.load(std::sync::atomic::Ordering::Relaxed)
}

/// Allocations per `do_step` of `sim` over `n` steps after a warm-up (so
/// that the history and work buffers have reached their size), with the
/// alignment input changing every step.
fn allocations_per_step(sim: &mut railfmu::simulation::Simulation, n: usize) -> f64 {
    let y0 = sim.vr("track.y0").unwrap();
    let v = sim.get_real(sim.vr("V").unwrap()).unwrap();
    let track = irregularity();
    let mut k = 0usize;
    let mut step = |sim: &mut railfmu::simulation::Simulation| {
        let t = k as f64 * H;
        sim.set_real(y0, track.eval(v * t).0).unwrap();
        let r = sim.do_step(t, H).unwrap();
        assert_eq!(r, railfmu::simulation::StepOutcome::Completed);
        k += 1;
    };
    for _ in 0..2000 {
        step(sim);
    }
    let before = allocations();
    for _ in 0..n {
        step(sim);
    }
    (allocations() - before) as f64 / n as f64
}

fn bench_nonlinear(c: &mut Criterion) {
    use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput};
    let desc = coach_nonlinear();
    // B2: allocations per step of the simulation layer.
    for (name, d) in [
        ("linear wickens-three-axle", railfmu::vehicle::load("wickens-three-axle").unwrap()),
        ("linear manchester-coach", railfmu::vehicle::load("manchester-coach").unwrap()),
        ("nonlinear manchester-coach S1002/UIC60", desc.clone()),
    ] {
        let mut sim = railfmu::simulation::Simulation::new(d).unwrap();
        sim.setup_experiment(Some(1e-6), 0.0).unwrap();
        sim.initialize().unwrap();
        eprintln!("B2 allocations per do_step, {name}: {}", allocations_per_step(&mut sim, 2000));
    }
    // B2: one right-hand side at a state of a running vehicle.
    let asm = railfmu::vehicle::Assembly::new(&desc).unwrap();
    let model = NonlinearModel::new(&asm, desc.contact.as_ref().unwrap(), std::path::Path::new(".")).unwrap();
    let mut sim = railfmu::simulation::Simulation::new(desc.clone()).unwrap();
    sim.initialize().unwrap();
    allocations_per_step(&mut sim, 1);
    let x = sim.state().x.clone();
    let mut dx = vec![0.0; x.len()];
    let ws: Vec<WheelsetInput> = (0..asm.wheelsets.len()).map(|k| WheelsetInput { y0: 1e-3 * k as f64, ..Default::default() }).collect();
    let before = allocations();
    model.rhs(&x, &Inputs { speed: 50.0, mu: 0.3, wheelsets: &ws, actuators: &[] }, &mut dx);
    eprintln!("B2 allocations per rhs: {}", allocations() - before);
    let mut g = c.benchmark_group("B2 nonlinear");
    g.measurement_time(Duration::from_secs(5));
    g.bench_function("rhs, manchester-coach S1002/UIC60, 50 m/s", |b| {
        b.iter(|| {
            model.rhs(black_box(&x), &Inputs { speed: 50.0, mu: 0.3, wheelsets: &ws, actuators: &[] }, &mut dx);
            black_box(dx[0])
        })
    });
    g.finish();

    // B1 through the FMU, which carries its contact tables in resources/ as
    // the export writes them (no table build at instantiation).
    let (bundled, files) = railfmu::export::bundle_tables(&desc, std::path::Path::new(env!("CARGO_MANIFEST_DIR"))).unwrap();
    let mut fmu = Fmu::with_resource("coach-nl", Some(&bundled.to_toml()), bundled.clone());
    // The host's variable look-up builds a Simulation in this process: from
    // the profiles (the GUID stays the bundled description's).
    fmu.desc = desc.clone();
    for (name, bytes) in &files {
        let path = fmu.dir.join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, bytes).unwrap();
    }
    let y0 = fmu.vr("track.y0");
    let out = fmu.vr("wheelset[1].y");
    let track = irregularity();
    let start = || {
        let r = Slave::new(&fmu, "b1");
        assert_eq!(r.setup(Some(1e-6), 0.0, Some(10.0)), OK);
        assert_eq!((r.enter(), r.exit()), (OK, OK));
        r
    };
    let steps = |r: &Slave| {
        for k in 0..10_000 {
            let t = k as f64 * H;
            r.set_real(&[y0], &[track.eval(50.0 * t).0]);
            let st = r.do_step(t, H);
            assert_eq!(st, OK, "step {k}");
        }
        r.reals(&[out])
    };
    let t0 = std::time::Instant::now();
    let r = start();
    let t1 = std::time::Instant::now();
    let y = steps(&r);
    let (init, wall) = ((t1 - t0).as_secs_f64(), t1.elapsed().as_secs_f64());
    eprintln!(
        "B1 one run: instantiation to end of initialisation {init:.3} s (contact tables read from resources/), then 10 s simulated in {wall:.3} s wall: real-time factor {:.0} ({:.0} with instantiation); wheelset[1].y(10 s) = {:.3e} m",
        10.0 / wall,
        10.0 / (wall + init),
        y[0]
    );
    drop(r);
    let mut g = c.benchmark_group("B1 nonlinear coach");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.bench_function("instantiate + initialise (contact tables from resources/)", |b| b.iter(|| black_box(start())));
    g.bench_function("10 s simulated, 1 ms steps, tol 1e-6, 50 m/s, ERRI-low irregularity", |b| {
        b.iter_batched(start, |r| black_box(steps(&r)), criterion::BatchSize::PerIteration)
    });
    g.finish();
}

fn vehicle() -> String {
    std::env::var("RAILFMU_BENCH_VEHICLE").unwrap_or_else(|_| "wickens-three-axle".into())
}

fn real_vrs(fmu: &Fmu) -> Vec<Vr> {
    railfmu::simulation::Simulation::new(fmu.desc.clone())
        .unwrap()
        .variables()
        .iter()
        .filter(|v| v.var_type == railfmu::simulation::VarType::Real)
        .map(|v| v.vr)
        .collect()
}

fn bench_fmi(c: &mut Criterion) {
    let fmu = Fmu::new(&vehicle());
    let mut g = c.benchmark_group("B3 fmi");
    g.measurement_time(Duration::from_secs(5));

    // doStep at rest.
    let s = Slave::new(&fmu, "rest");
    s.init(&[], None);
    let mut t = 0.0;
    g.bench_function("fmi2DoStep 1 ms at rest, zero inputs", |b| {
        b.iter(|| {
            let st = s.do_step(t, H);
            debug_assert_eq!(st, OK);
            t += H;
            black_box(st)
        })
    });
    // The outputs are computed when read: a step followed by one output.
    let r = Slave::new(&fmu, "rest-read");
    r.init(&[], None);
    let y1 = [fmu.vr("wheelset[1].y")];
    let mut tr = 0.0;
    g.bench_function("fmi2DoStep 1 ms at rest + fmi2GetReal of 1 output", |b| {
        b.iter(|| {
            let st = r.do_step(tr, H);
            tr += H;
            let mut v = [0.0];
            // SAFETY: arrays of 1 element, a live instance.
            let st2 = unsafe { (r.api.GetReal)(r.c, y1.as_ptr(), 1, v.as_mut_ptr()) };
            black_box((st, st2, v[0]))
        })
    });
    // doStep with motion (decaying: stays well inside the model).
    let m = Slave::new(&fmu, "moving");
    m.init(&[(fmu.vr("wheelset[1].y_start"), 0.003)], None);
    let mut tm = 0.0;
    g.bench_function("fmi2DoStep 1 ms, 3 mm start offset", |b| {
        b.iter(|| {
            // Start again every 10 s: the motion decays, and a long run
            // would measure a vehicle at rest.
            if tm >= 10.0 {
                assert_eq!(m.reset(), OK);
                m.init(&[(fmu.vr("wheelset[1].y_start"), 0.003)], None);
                tm = 0.0;
            }
            let st = m.do_step(tm, H);
            tm += H;
            black_box(st)
        })
    });

    // GetReal of 100 variables (the Real table repeated to 100 references).
    let all = real_vrs(&fmu);
    let vrs: Vec<Vr> = all.iter().cycle().take(100).copied().collect();
    let mut values = vec![0.0f64; vrs.len()];
    g.throughput(Throughput::Elements(vrs.len() as u64));
    g.bench_function("fmi2GetReal of 100 variables", |b| {
        b.iter(|| {
            // SAFETY: arrays of 100 elements, a live instance.
            let st = unsafe { (s.api.GetReal)(s.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
            black_box((st, values[0]))
        })
    });
    g.throughput(Throughput::Elements(1));
    let one = [all[0]];
    g.bench_function("fmi2GetReal of 1 variable", |b| {
        b.iter(|| {
            let mut v = [0.0];
            // SAFETY: arrays of 1 element.
            let st = unsafe { (s.api.GetReal)(s.c, one.as_ptr(), 1, v.as_mut_ptr()) };
            black_box((st, v[0]))
        })
    });
    let y0 = fmu.vr("track.y0");
    g.bench_function("fmi2SetReal of 1 input", |b| b.iter(|| black_box(s.set_real(&[y0], &[black_box(1e-4)]))));
    g.finish();

    // Real-time factor: 10 s simulated, 1 ms steps, tolerance 1e-6.
    let mut g = c.benchmark_group("B1-standin rtf");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    g.bench_function("10 s simulated, 1 ms steps, tol 1e-6, 3 mm offset", |b| {
        b.iter(|| {
            let r = Slave::new(&fmu, "rtf");
            assert_eq!(r.setup(Some(1e-6), 0.0, Some(10.0)), OK);
            assert_eq!(r.set_real(&[fmu.vr("wheelset[1].y_start")], &[0.003]), OK);
            assert_eq!((r.enter(), r.exit()), (OK, OK));
            for k in 0..10_000 {
                let st = r.do_step(k as f64 * H, H);
                debug_assert_eq!(st, OK);
            }
            black_box(r.reals(&[fmu.vr("wheelset[1].y")]))
        })
    });
    g.finish();
}

fn only(name: &str) -> bool {
    std::env::var("RAILFMU_BENCH_ONLY").map_or(true, |v| v == name)
}

fn bench_all(c: &mut Criterion) {
    if only("fmi") {
        bench_fmi(c);
    }
    if only("nonlinear") {
        bench_nonlinear(c);
    }
}

criterion_group!(benches, bench_all);
criterion_main!(benches);
