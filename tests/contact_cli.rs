//! `railfmu geometry` and `railfmu creep`: JSON keys scripts rely on, and
//! errors that name the bad option.

use std::process::Command;

const WHEEL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/profiles/MBench_S1002_v3.prw");
const RAIL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/profiles/MBench_UIC60_v3.prr");

fn railfmu(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_railfmu")).args(args).output().unwrap()
}

#[test]
fn geometry_json_has_the_documented_keys_in_si_units() {
    let out = railfmu(&["geometry", "--wheel", WHEEL, "--rail", RAIL, "--step", "0.0002", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let table = v["table"].as_array().unwrap();
    assert_eq!(table.len(), 101);
    for key in ["y", "r_left", "r_right", "delta_left", "delta_right", "roll", "z"] {
        assert!(table[0][key].is_number(), "table key {key}");
    }
    // SI: radii in metres, y from −0.010 to 0.010 m.
    assert!((table[0]["y"].as_f64().unwrap() + 0.010).abs() < 1e-12);
    assert!((table[50]["r_left"].as_f64().unwrap() - 0.46).abs() < 1e-3);
    let cone: Vec<f64> = v["equivalent_conicity"].as_array().unwrap().iter().map(|p| p["amplitude"].as_f64().unwrap()).collect();
    assert_eq!(cone, vec![0.002, 0.003, 0.004]);
    assert!(v["equivalent_conicity"][1]["value"].is_number());
    assert!(v["flangeway_clearance"]["left"].is_number());
    // `auto` inclination detects the pre-inclined benchmark rail and applies none.
    assert_eq!(v["rail_inclination"]["applied"].as_f64(), Some(0.0));
}

#[test]
fn geometry_errors_name_the_option() {
    let out = railfmu(&["geometry", "--wheel", "/nonexistent.prw", "--rail", RAIL]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--wheel") && err.contains("/nonexistent.prw"), "{err}");
    let out = railfmu(&["geometry", "--wheel", WHEEL, "--rail", RAIL, "--inclination", "steep"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--inclination") && err.contains("auto"), "{err}");
    let out = railfmu(&["geometry", "--wheel", RAIL, "--rail", RAIL]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("rail profile"));
}

#[test]
fn geometry_plot_is_written() {
    let dir = std::env::temp_dir().join(format!("railfmu-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in ["g.png", "g.svg"] {
        let p = dir.join(name);
        let out = railfmu(&["geometry", "--wheel", WHEEL, "--rail", RAIL, "--step", "0.0005", "--plot", p.to_str().unwrap()]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let bytes = std::fs::read(&p).unwrap();
        if name.ends_with("png") {
            assert_eq!(&bytes[1..4], b"PNG");
        } else {
            assert!(String::from_utf8_lossy(&bytes).contains("<svg"));
        }
    }
}

#[test]
fn creep_json_and_law_errors() {
    let out = railfmu(&[
        "creep", "--law", "fastsim", "--normal", "50000", "--a", "0.006", "--b", "0.004", "--xi", "0.001", "--eta", "-0.0005", "--spin",
        "0.1", "--json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["fx", "fy", "mz", "utilisation", "f11", "f22", "f23", "f33"] {
        assert!(v[key].is_number(), "{key}");
    }
    assert!(v["fx"].as_f64().unwrap() < 0.0 && v["utilisation"].as_f64().unwrap() <= 1.0);
    let out = railfmu(&["creep", "--law", "magic", "--normal", "1", "--a", "0.006", "--b", "0.004"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--law") && err.contains("shen-hedrick-elkins") && err.contains("fastsim"), "{err}");
    let out = railfmu(&["creep", "--law", "linear", "--normal", "-5", "--a", "0.006", "--b", "0.004"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("--normal"));
}
