//! `railfmu simulate --outputs`: the chosen columns, bit for bit those of
//! the full run, in the order of the full run; a pattern that matches
//! nothing is refused by name.

mod cli_common;

use cli_common::{ok, railfmu_in};

fn table(csv: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = csv.lines();
    let header = lines.next().unwrap().split(',').map(str::to_string).collect();
    (header, lines.map(|l| l.split(',').map(str::to_string).collect()).collect())
}

#[test]
fn chosen_columns_equal_those_of_the_full_run() {
    let dir = std::env::temp_dir();
    let base = ["simulate", "wickens-two-axle", "--stop-time", "0.5", "--radius", "600", "--start", "wheelset[1].y_start=0.003"];
    let (full_h, full) = table(&ok(&railfmu_in(&dir, &base), "full run"));
    let mut args = base.to_vec();
    args.extend(["--outputs", "wheelset[*].y,body.ay"]);
    let (h, rows) = table(&ok(&railfmu_in(&dir, &args), "--outputs run"));
    // time, s, V, then the matches in the full run's order.
    let expected: Vec<&String> = full_h
        .iter()
        .filter(|n| ["time", "s", "V", "body.ay"].contains(&n.as_str()) || (n.starts_with("wheelset[") && n.ends_with("].y")))
        .collect();
    assert_eq!(h.iter().collect::<Vec<_>>(), expected);
    assert!(h.len() == 3 + 2 + 1 && full_h.len() > 20, "{h:?}");
    assert_eq!(rows.len(), full.len());
    for (r, f) in rows.iter().zip(&full) {
        for (j, name) in h.iter().enumerate() {
            let k = full_h.iter().position(|n| n == name).unwrap();
            assert_eq!(r[j], f[k], "{name}");
        }
    }
}

#[test]
fn a_pattern_without_a_match_is_refused_by_name() {
    let out =
        railfmu_in(&std::env::temp_dir(), &["simulate", "wickens-two-axle", "--stop-time", "0.1", "--outputs", "wheelset[*].y,bogie.ay"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--outputs") && err.contains("'bogie.ay' matches no output"), "{err}");
}

/// `--start` on a calculated parameter (the coach's W = (mb + 2*mf + 4*m)*9.81/4)
/// is refused with its formula, not accepted and dropped; its source is taken.
#[test]
fn a_calculated_parameter_is_refused_at_start_and_its_source_is_taken() {
    let dir = std::env::temp_dir();
    let base = ["simulate", "manchester-coach", "--stop-time", "0.01"];
    let mut args = base.to_vec();
    args.extend(["--start", "W=150000"]);
    let out = railfmu_in(&dir, &args);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("'W'") || err.contains("W "), "{err}");
    assert!(err.contains("calculated parameter") && err.contains("(mb + 2*mf + 4*m)*9.81/4"), "{err}");
    let mut args = base.to_vec();
    args.extend(["--start", "mb=48000"]);
    ok(&railfmu_in(&dir, &args), "--start mb");
}
