//! Hostile inputs through the real cdylib, from a host in this process:
//! a vehicle.toml that used to overflow the stack in fmi2Instantiate (and so
//! kill the host), and input values that used to be taken with fmi2OK and
//! give NaN outputs for the following steps. The host must live, and every
//! refusal is logged with the variable and the range.
//!
//! Needs the release library: `cargo build --release` first.

mod data_common;
mod fmi_common;

use fmi_common::*;
use railfmu::limits;
use railfmu::vehicle::{self, ContactSpec};

/// 30 000 nested parentheses in a parameter of the FMU's vehicle.toml: NULL
/// with the parameter and the limit in the log; the host then instantiates
/// a good FMU as usual (it did not die).
#[test]
fn instantiate_refuses_a_deeply_nested_vehicle_and_the_host_lives() {
    let good = vehicle::load("wickens-wheelset").unwrap();
    let deep = format!("{}1{}", "(".repeat(30_000), ")".repeat(30_000));
    let text = good.to_toml().replace("[parameters.I]", &format!("[parameters.deep]\nvalue = \"{deep}\"\n\n[parameters.I]"));
    assert!(text.contains("[parameters.deep]"), "the parameter was not added");
    let fmu = Fmu::with_resource("deep", Some(&text), good.clone());
    let log = match instantiate(&Args::new(&fmu)) {
        Err(log) => log,
        Ok(_) => panic!("fmi2Instantiate accepted a vehicle nested 30 000 deep"),
    };
    let m = log.last().expect("the reason is logged");
    assert_eq!(m.status, ERROR);
    assert!(m.text.contains("parameter 'deep'.value") && m.text.contains("nested deeper than 256 levels"), "{}", m.text);
    // Still alive: a good FMU instantiates and steps.
    let ok = Fmu::new("wickens-wheelset");
    let s = Slave::new(&ok, "after");
    s.init(&[], None);
    assert_eq!(s.do_step(0.0, 1e-3), OK);
}

/// A vehicle.toml above the size limit is refused before it is read.
#[test]
fn instantiate_refuses_an_oversized_vehicle_file() {
    let good = vehicle::load("wickens-wheelset").unwrap();
    let mut text = good.to_toml();
    while text.len() as u64 <= limits::MAX_VEHICLE_FILE_BYTES {
        text.push_str("# padding padding padding padding padding padding padding\n");
    }
    let fmu = Fmu::with_resource("big", Some(&text), good);
    let log = instantiate(&Args::new(&fmu)).err().expect("an oversized vehicle file is refused");
    let m = log.last().unwrap();
    assert!(m.text.contains("MAX_VEHICLE_FILE_BYTES") && m.text.contains(&format!("{} bytes", text.len())), "{}", m.text);
}

/// The Manchester coach on S1002/UIC60 from data/profiles: the nonlinear
/// model with profiles.
fn coach() -> Fmu {
    let mut desc = vehicle::load("manchester-coach").unwrap();
    let mut c = ContactSpec::coned("shen-hedrick-elkins");
    c.wheel = Some(data_common::profile("MBench_S1002_v3.prw").to_string_lossy().into_owned());
    c.rail = Some(data_common::profile("MBench_UIC60_v3.prr").to_string_lossy().into_owned());
    desc.contact = Some(c);
    Fmu::with_resource("coach", Some(&desc.to_toml()), desc)
}

/// V = 1e300, 5e-324 and 1e-300 used to give fmi2OK, then ten steps of
/// fmi2OK with NaN outputs (on the coach: 2 s of them). fmi2SetReal now
/// returns fmi2Error naming V and its range (0.1 … 500 m/s, the min and max
/// of modelDescription.xml); after fmi2Reset the instance runs normally and
/// its outputs are finite.
#[test]
fn set_real_refuses_speeds_outside_the_range() {
    for fmu in [Fmu::new("wickens-wheelset"), coach()] {
        let s = Slave::new(&fmu, "speeds");
        s.init(&[], None);
        let v = fmu.vr("V");
        for bad in [1e300, 5e-324, 1e-300, 500.5, 0.099] {
            assert_eq!(s.set_real(&[v], &[bad]), ERROR, "V = {bad}");
            s.log.expect_last(ERROR, &["fmi2SetReal", "'V'", "outside the valid range 0.1 … 500 m/s"]);
            assert_eq!(s.reset(), OK);
            s.init(&[], None);
        }
        // The ends of the range are accepted and step with finite outputs.
        let y = fmu.vr("wheelset[1].y");
        for good in [limits::MIN_SPEED, 100.0] {
            assert_eq!(s.set_real(&[v], &[good]), OK);
            assert_eq!(s.do_step(0.0, 1e-3), OK, "V = {good}");
            let (st, out) = s.get_real(&[y]);
            assert_eq!(st, OK);
            assert!(out[0].is_finite());
            assert_eq!(s.reset(), OK);
            s.init(&[], None);
        }
    }
}

/// Curvature, cant and friction beyond their ranges are refused the same way.
#[test]
fn set_real_refuses_track_and_friction_inputs_outside_the_range() {
    let fmu = coach();
    let s = Slave::new(&fmu, "track");
    s.init(&[], None);
    for (name, bad, range) in
        [("track.curvature", 0.5, "-0.1 … 0.1 1/m"), ("track.cant", -1.0, "-0.25 … 0.25 rad"), ("mu", 0.0, "0.001 … 2")]
    {
        assert_eq!(s.set_real(&[fmu.vr(name)], &[bad]), ERROR, "{name} = {bad}");
        s.log.expect_last(ERROR, &[&format!("'{name}'"), range]);
        assert_eq!(s.reset(), OK);
        s.init(&[], None);
    }
}
