//! The nonlinear model's contract with the simulation layer (interface of the
//! brief): `rhs` and `outputs` allocate nothing, never panic, and give finite
//! values for finite (and even non-finite) input; `validity` names the reason.
//! Source of the allocation check: a counting global allocator in this test
//! binary (per thread, so other tests running in parallel do not count).

#[path = "data_common/mod.rs"]
mod data_common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::Path;

use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, Validity, WheelsetInput, WheelsetOutput};
use railfmu::vehicle::{self, Assembly, ContactSpec};

struct Counting;
thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCS.with(|c| c.get())
}

fn spec(law: &str, profiles: Option<(&str, &str)>) -> ContactSpec {
    ContactSpec {
        wheel: profiles.map(|p| p.0.to_string()),
        rail: profiles.map(|p| p.1.to_string()),
        inclination: profiles.map(|_| 0.0),
        flange_stiffness: 20e6,
        ..ContactSpec::coned(law)
    }
}

fn models() -> Vec<(String, NonlinearModel)> {
    let asm = Assembly::new(&vehicle::load("wickens-three-axle").unwrap()).unwrap();
    let mut out = Vec::new();
    for law in ["linear", "shen-hedrick-elkins", "polach", "fastsim"] {
        out.push((format!("coned/{law}"), NonlinearModel::new(&asm, &spec(law, None), Path::new(".")).unwrap()));
    }
    let dir = &data_common::profiles_dir();
    {
        let sp = spec("polach", Some(("MBench_S1002_v3.prw", "MBench_UIC60_v3.prr")));
        out.push(("S1002/polach".into(), NonlinearModel::new(&asm, &sp, dir).unwrap()));
        // Wheel loads from roll equilibrium (a wheel may lift under the fuzzed inputs).
        let sp = ContactSpec { load_height: Some(1.8), ..sp };
        out.push(("S1002/polach/load_height".into(), NonlinearModel::new(&asm, &sp, dir).unwrap()));
    }
    out
}

#[test]
fn rhs_and_outputs_allocate_nothing_and_stay_finite() {
    let b = allocations();
    std::hint::black_box(Vec::<u8>::with_capacity(8));
    assert!(allocations() > b, "the counting allocator counts");
    for (name, m) in models() {
        let ns = m.n_states();
        let ws = [WheelsetInput { y0: 1e-3, kappa: 1.0 / 500.0, cant: 0.05, torque: 3000.0, steer_torque: 100.0 }; 3];
        let inp = Inputs { speed: 40.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
        let mut x = vec![0.0; ns];
        for (i, v) in x.iter_mut().enumerate() {
            *v = 1e-3 * ((i as f64) * 0.7).sin();
        }
        let mut dx = vec![0.0; ns];
        let mut out = [WheelsetOutput::default(); 3];
        let before = allocations();
        for _ in 0..10 {
            m.rhs(&x, &inp, &mut dx);
            m.outputs(&x, &inp, &mut out);
        }
        assert_eq!(allocations() - before, 0, "{name}: rhs/outputs allocated");
        assert!(dx.iter().all(|v| v.is_finite()), "{name}: {dx:?}");
        assert!(m.validity(&x, &inp).is_ok(), "{name}");
        // Extreme but finite states: sliding, large spin, beyond the table.
        for (k, v) in x.iter_mut().enumerate() {
            *v = if k % 2 == 0 { 0.05 } else { -30.0 };
        }
        for speed in [0.0, 1e-9, 300.0] {
            let inp = Inputs { speed, mu: 0.3, wheelsets: &ws, actuators: &[] };
            m.rhs(&x, &inp, &mut dx);
            assert!(dx.iter().all(|v| v.is_finite()), "{name} at V = {speed}");
        }
        // Non-finite input must not panic; output stays finite.
        let inp = Inputs { speed: f64::NAN, mu: f64::INFINITY, wheelsets: &ws[..1], actuators: &[] };
        x[0] = f64::NAN;
        m.rhs(&x, &inp, &mut dx);
        assert!(dx.iter().all(|v| v.is_finite()), "{name}: NaN input");
        let err = m.validity(&x, &inp).unwrap_err();
        assert_eq!(err, Validity::NonFiniteState { index: 0 }, "{err}");
        // Wrong lengths: no panic.
        m.rhs(&x[..3], &inp, &mut dx);
        m.rhs(&x, &inp, &mut dx[..2]);
        m.outputs(&x[..1], &inp, &mut out);
    }
}

#[test]
fn construction_errors_name_the_field() {
    let asm = Assembly::new(&vehicle::load("wickens-three-axle").unwrap()).unwrap();
    let err = NonlinearModel::new(&asm, &spec("nonsense", None), Path::new(".")).unwrap_err().to_string();
    assert!(err.contains("contact.creep_law"), "{err}");
    let err = NonlinearModel::new(&asm, &spec("linear", Some(("missing.prw", "missing.prr"))), Path::new("/nonexistent"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("contact.wheel") && err.contains("missing.prw"), "{err}");
}
