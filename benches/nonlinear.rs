//! Issue 14 probe: where the nonlinear coach's time goes, on the rlib's
//! `Simulation` (the code the FMU runs), deterministic counts beside times.
//!
//! The B1 case: the Manchester coach, S1002/UIC60 profiles, Shen–Hedrick–
//! Elkins creep, 50 m/s, ERRI-low irregularity (seed 7) through `track.y0`,
//! 10 s at 1 ms communication steps, tolerance 1e-6.
//!
//! Printed once (one run, no criterion): construction + initialisation
//! time, the stepping's wall and CPU time (of this process, from
//! /proc/self/stat), integrator steps and right-hand sides per
//! communication step, and `wheelset[1].y` at 10 s. Then criterion medians
//! of one right-hand side at states of the running vehicle.
//!
//! `RAILFMU_PROBE_DUMP=FILE` also writes the state every 10 ms and the
//! right-hand side at 100 of those states (all digits, `{:e}`), for a
//! before/after comparison of the right-hand side (`scripts/` is not
//! needed: `paste` and awk compare two dumps).
//! `RAILFMU_PROBE_COMM` sets the communication step (s, default 1e-3).
//! `RAILFMU_PROBE_ONLY=counts` skips criterion; `RAILFMU_PROBE_TOL` sets the
//! tolerance (default 1e-6).

mod common;

use common::{coach_nonlinear, irregularity};
use criterion::{Criterion, criterion_group, criterion_main};
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput};
use railfmu::simulation::{Simulation, StepOutcome};
use std::hint::black_box;
use std::io::Write;
use std::time::{Duration, Instant};

const H: f64 = 1e-3;

/// CPU time (user + system) of this process, s (clock ticks of 10 ms).
fn cpu_time() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the command name (which is in parentheses).
    let rest = stat.rsplit_once(')').map_or("", |r| r.1);
    let f: Vec<f64> = rest.split_whitespace().map(|s| s.parse().unwrap_or(0.0)).collect();
    if f.len() < 13 { f64::NAN } else { (f[11] + f[12]) / 100.0 }
}

fn probe(c: &mut Criterion) {
    let desc = coach_nonlinear();
    let t0 = Instant::now();
    let mut sim = Simulation::new(desc.clone()).unwrap();
    let tol: f64 = std::env::var("RAILFMU_PROBE_TOL").ok().and_then(|v| v.parse().ok()).unwrap_or(1e-6);
    sim.setup_experiment(Some(tol), 0.0).unwrap();
    sim.initialize().unwrap();
    let init = t0.elapsed().as_secs_f64();
    let y0 = sim.vr("track.y0").unwrap();
    let out = sim.vr("wheelset[1].y").unwrap();
    let track = irregularity();
    let dump = std::env::var("RAILFMU_PROBE_DUMP").ok();
    let mut states: Vec<(f64, Vec<f64>)> = Vec::new();
    // Communication step: 1 ms unless RAILFMU_PROBE_COMM (s) says otherwise
    // (a longer one shows what landing on the points costs).
    let comm: f64 = std::env::var("RAILFMU_PROBE_COMM").ok().and_then(|v| v.parse().ok()).unwrap_or(H);
    let n_comm = (10.0 / comm).round() as usize;
    let every = ((0.01 / comm).round() as usize).max(1);
    let steps0 = sim.integrator_steps();
    let (w0, c0) = (Instant::now(), cpu_time());
    for k in 0..n_comm {
        let t = k as f64 * comm;
        sim.set_real(y0, track.eval(50.0 * t).0).unwrap();
        assert_eq!(sim.do_step(t, comm).unwrap(), StepOutcome::Completed, "step {k}");
        if (k + 1) % every == 0 {
            states.push((t + comm, sim.state().x.clone()));
        }
    }
    let (wall, cpu) = (w0.elapsed().as_secs_f64(), cpu_time() - c0);
    // Per millisecond simulated (= per communication step at 1 ms).
    let steps = (sim.integrator_steps() - steps0) as f64 / 10_000.0;
    let y = sim.get_real(out).unwrap();
    eprintln!(
        "probe B1 (Simulation, tol {tol:e}): new + initialise {init:.3} s; 10 s stepped in {wall:.3} s wall, {cpu:.2} s CPU (RTF {:.1} CPU); \
         {steps:.3} integrator steps per ms simulated, communication step {comm} s (≈ {:.1} right-hand sides per ms); wheelset[1].y(10 s) = {y:e} m",
        10.0 / cpu,
        6.0 * steps + 1e-3 / comm
    );

    let asm = railfmu::vehicle::Assembly::new(&desc).unwrap();
    let model = NonlinearModel::new(&asm, desc.contact.as_ref().unwrap(), std::path::Path::new(".")).unwrap();
    let ws: Vec<WheelsetInput> =
        (0..asm.wheelsets.len()).map(|k| WheelsetInput { y0: 1e-3 * (k as f64 - 1.5), ..Default::default() }).collect();
    let inputs = Inputs { speed: 50.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let picks: Vec<&(f64, Vec<f64>)> = states.iter().step_by(10).collect();
    if let Some(path) = dump {
        let mut f = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
        for (t, x) in &states {
            write!(f, "x {t:e}").unwrap();
            for v in x {
                write!(f, " {v:e}").unwrap();
            }
            writeln!(f).unwrap();
        }
        let mut dx = vec![0.0; model.n_states()];
        for (t, x) in &picks {
            model.rhs(x, &inputs, &mut dx);
            write!(f, "dx {t:e}").unwrap();
            for v in &dx {
                write!(f, " {v:e}").unwrap();
            }
            writeln!(f).unwrap();
        }
    }
    if std::env::var("RAILFMU_PROBE_ONLY").is_ok_and(|v| v == "counts") {
        return;
    }
    let mut dx = vec![0.0; model.n_states()];
    let mut g = c.benchmark_group("issue14 rhs");
    g.measurement_time(Duration::from_secs(5));
    g.bench_function("rhs at 100 states of the B1 run (mean per rhs = median / 100)", |b| {
        b.iter(|| {
            for (_, x) in &picks {
                model.rhs(black_box(x), &inputs, &mut dx);
            }
            black_box(dx[0])
        })
    });
    // What `simulate` spends formatting: 1000 rows of 193 numbers (its
    // column count for this coach), taken from the run's states.
    let rows: Vec<Vec<f64>> =
        states.iter().map(|(t, x)| std::iter::once(*t).chain(x.iter().cycle().copied().take(192)).collect()).collect();
    let rows = &rows[..1000.min(rows.len())];
    g.bench_function("csv 1000 rows x 193, format! + join per row (simulate today)", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(4 << 20);
            for r in rows {
                writeln!(out, "{}", r.iter().map(|v| format!("{v:e}")).collect::<Vec<_>>().join(",")).unwrap();
            }
            black_box(out.len())
        })
    });
    g.bench_function("csv 1000 rows x 193, simulation::csv::RowWriter", |b| {
        let mut w = railfmu::simulation::csv::RowWriter::default();
        b.iter(|| {
            let mut out = Vec::with_capacity(4 << 20);
            for r in rows {
                w.write(&mut out, r).unwrap();
            }
            black_box(out.len())
        })
    });
    g.finish();
}

criterion_group!(benches, probe);
criterion_main!(benches);
