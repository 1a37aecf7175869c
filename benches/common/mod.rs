//! What the nonlinear benches share: the B1 vehicle and its irregularity.

/// The B1 vehicle: the built-in Manchester coach at 50 m/s with its
/// `[contact]` set to the nonlinear model on the project's S1002/UIC60
/// profiles (data/profiles, paths from the crate root) and
/// Shen–Hedrick–Elkins creep.
pub fn coach_nonlinear() -> railfmu::vehicle::Description {
    let mut d = railfmu::vehicle::load("manchester-coach").unwrap();
    d.speed = 50.0;
    let profiles = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    let contact = format!(
        "\n[contact]\nmodel = \"nonlinear\"\nwheel = \"{}\"\nrail = \"{}\"\ncreep_law = \"shen-hedrick-elkins\"\n",
        profiles.join("MBench_S1002_v3.prw").display(),
        profiles.join("MBench_UIC60_v3.prr").display()
    );
    railfmu::vehicle::Description::from_toml(&(d.to_toml() + &contact), "manchester-coach-nonlinear").unwrap()
}

/// The B1 irregularity: ERRI B176 low level, 3–70 m, seed 7.
pub fn irregularity() -> railfmu::track::GeneratedAlignment {
    railfmu::track::GeneratedAlignment::new(&railfmu::track::Spectrum::erri_low(), 7, &Default::default()).unwrap()
}
