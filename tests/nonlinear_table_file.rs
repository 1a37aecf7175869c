//! `[contact] table = FILE`: a contact table file in place of the two
//! profiles, and the FMU that carries its tables instead of rebuilding them.
//! The independent reference is the model built from the profiles: the table
//! written out and read back must give bit-identical right-hand sides and
//! bit-identical time histories.

#[path = "data_common/mod.rs"]
mod data_common;

use railfmu::contact::table_file;
use railfmu::dynamics::integrate::{Dopri5, Tolerance};
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput};
use railfmu::vehicle::{self, Assembly, ContactSpec, Description, ModelKind, OneOrMany};
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railfmu-table-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn profiles() -> ContactSpec {
    ContactSpec {
        model: ModelKind::Nonlinear,
        wheel: Some("MBench_S1002_v3.prw".into()),
        rail: Some("MBench_UIC60_v3.prr".into()),
        ..ContactSpec::coned("shen-hedrick-elkins")
    }
}

fn coach() -> (Description, Assembly) {
    let d = vehicle::load("manchester-coach").unwrap();
    let a = Assembly::new(&d).unwrap();
    (d, a)
}

/// 0.5 s at 60 m/s from a 3 mm kick of every wheelset, sampled every 1 ms.
fn history(m: &NonlinearModel, asm: &Assembly) -> Vec<f64> {
    let ws = vec![WheelsetInput::default(); m.wheelset_count()];
    let inp = Inputs { speed: 60.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut x = vec![0.0; m.n_states()];
    for w in &asm.wheelsets {
        x[w.iy] = 0.003;
    }
    let mut s = Dopri5::new(x.len());
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx);
    let mut out = Vec::new();
    for k in 0..500 {
        let t = k as f64 * 1e-3;
        s.integrate(&mut rhs, t, t + 1e-3, &mut x, Tolerance { rel: 1e-8, abs: 1e-11 }).unwrap();
        out.extend_from_slice(&x);
    }
    out
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Writes wheelset 0's table of `m` to `dir/name`.
fn write_table(m: &NonlinearModel, dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(name);
    table_file::write_path(&p, m.table_of(0).unwrap(), None).unwrap();
    p
}

#[test]
fn a_table_written_and_read_back_runs_bit_identically() {
    let (_, asm) = coach();
    let from_profiles = NonlinearModel::new(&asm, &profiles(), &data_common::profiles_dir()).unwrap();
    let dir = scratch("roundtrip");
    write_table(&from_profiles, &dir, "coach.csv");
    let spec = ContactSpec { table: Some(OneOrMany::One("coach.csv".into())), ..ContactSpec { wheel: None, rail: None, ..profiles() } };
    let from_file = NonlinearModel::new(&asm, &spec, &dir).unwrap();
    assert_eq!(bits(&history(&from_profiles, &asm)), bits(&history(&from_file, &asm)));
    // The fingerprint the vehicle may state is checked.
    let fp = table_file::fingerprint(from_profiles.table_of(0).unwrap());
    let ok = ContactSpec { table_fingerprint: Some(OneOrMany::One(fp.clone())), ..spec.clone() };
    NonlinearModel::new(&asm, &ok, &dir).unwrap();
    let bad = ContactSpec { table_fingerprint: Some(OneOrMany::One(fp.replace(&fp[..4], "0000"))), ..spec.clone() };
    let e = NonlinearModel::new(&asm, &bad, &dir).unwrap_err().to_string();
    assert!(e.contains("contact.table_fingerprint[0]") && e.contains("coach.csv"), "{e}");
}

#[test]
fn a_table_for_another_wheel_radius_is_refused() {
    let (_, asm) = coach();
    let m = NonlinearModel::new(&asm, &profiles(), &data_common::profiles_dir()).unwrap();
    let dir = scratch("radius");
    write_table(&m, &dir, "coach.csv");
    let mut other = asm.clone();
    other.wheelsets[2].r0 = 0.425;
    let spec = ContactSpec { table: Some(OneOrMany::One("coach.csv".into())), ..ContactSpec { wheel: None, rail: None, ..profiles() } };
    let e = NonlinearModel::new(&other, &spec, &dir).unwrap_err().to_string();
    assert!(e.contains("wheelset[2]") && e.contains(".r0") && e.contains("central rolling radius"), "{e}");
    // Profiles and a table together, a list of the wrong length, a missing file.
    let both = ContactSpec { table: Some(OneOrMany::One("coach.csv".into())), ..profiles() };
    let e = NonlinearModel::new(&asm, &both, &dir).unwrap_err().to_string();
    assert!(e.contains("contact.table") && e.contains("not both"), "{e}");
    let two = ContactSpec { table: Some(OneOrMany::Many(vec!["coach.csv".into(); 2])), ..spec.clone() };
    let e = NonlinearModel::new(&asm, &two, &dir).unwrap_err().to_string();
    assert!(e.contains("2 files for 4 wheelsets"), "{e}");
    let missing = ContactSpec { table: Some(OneOrMany::One("nowhere.csv".into())), ..spec };
    let e = NonlinearModel::new(&asm, &missing, &dir).unwrap_err().to_string();
    assert!(e.starts_with("contact.table:") && e.contains("nowhere.csv"), "{e}");
}

/// Unequal wheels: one table per distinct radius, named per wheelset.
#[test]
fn unequal_wheels_take_one_table_each() {
    let (_, mut asm) = coach();
    asm.wheelsets[3].r0 = 0.43;
    let m = NonlinearModel::new(&asm, &profiles(), &data_common::profiles_dir()).unwrap();
    let dir = scratch("unequal");
    write_table(&m, &dir, "a.csv");
    table_file::write_path(&dir.join("b.csv"), m.table_of(3).unwrap(), None).unwrap();
    let list = vec!["a.csv".to_string(), "a.csv".into(), "a.csv".into(), "b.csv".into()];
    let spec = ContactSpec { table: Some(OneOrMany::Many(list)), ..ContactSpec { wheel: None, rail: None, ..profiles() } };
    let from_file = NonlinearModel::new(&asm, &spec, &dir).unwrap();
    assert_eq!(bits(&history(&m, &asm)), bits(&history(&from_file, &asm)));
}

/// The FMU's description names the tables written at export (with their
/// fingerprints), not the profiles; built from the FMU's resources the
/// model runs bit for bit as from the profiles.
#[test]
fn the_fmu_carries_its_tables() {
    let (mut desc, asm) = coach();
    desc.contact = Some(profiles());
    let (stored, files) = railfmu::export::bundle(&desc, &data_common::profiles_dir()).unwrap();
    let c = stored.contact.as_ref().unwrap();
    assert_eq!((c.wheel.as_deref(), c.rail.as_deref()), (None, None));
    assert_eq!(c.table, Some(OneOrMany::One("contact/table-1.csv".into())));
    let dir = scratch("fmu");
    for (name, data) in &files {
        let p = dir.join(name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, data).unwrap();
    }
    assert!(dir.join("resources/contact/table-1.csv").is_file());
    // The profiles travel along as the record of the table's source.
    assert!(files.iter().any(|(n, _)| n.starts_with("resources/profiles/")), "{:?}", files.iter().map(|f| &f.0).collect::<Vec<_>>());
    let from_fmu = NonlinearModel::new(&asm, c, &dir.join("resources")).unwrap();
    let from_profiles = NonlinearModel::new(&asm, &profiles(), &data_common::profiles_dir()).unwrap();
    assert_eq!(bits(&history(&from_profiles, &asm)), bits(&history(&from_fmu, &asm)));
    // Bundling the stored description again changes nothing (inspect --vehicle round trips).
    let (again, _) = railfmu::export::bundle(&stored, &dir.join("resources")).unwrap();
    assert_eq!(again.contact, stored.contact);
}
