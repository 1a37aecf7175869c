//! `railfmu creep`: creep forces of one contact under a chosen creep law.
//!
//! The contact is given by its Hertz semi-axes `--a` (rolling direction)
//! and `--b` (lateral), normal force and creepages; Kalker's coefficients
//! are looked up for a/b and ν. Forces follow docs/EQUATIONS.md §2's sign convention
//! (they act on the wheel and oppose the creepages).

use super::CliResult;
use railfmu::contact::creep::{CreepInput, CreepLaw, FastsimGrid, LAW_NAMES};
use railfmu::contact::kalker::ContactPatch;

/// Arguments of `railfmu creep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Creep law: linear, shen-hedrick-elkins, polach or fastsim.
    #[arg(long)]
    pub law: String,
    /// Normal force, N.
    #[arg(long)]
    pub normal: f64,
    /// Contact semi-axis in the rolling direction, m.
    #[arg(long)]
    pub a: f64,
    /// Lateral contact semi-axis, m.
    #[arg(long)]
    pub b: f64,
    /// Longitudinal creepage ξx.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub xi: f64,
    /// Lateral creepage ξy.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub eta: f64,
    /// Spin creepage, rad/m.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub spin: f64,
    /// Coefficient of friction.
    #[arg(long, default_value_t = 0.3)]
    pub mu: f64,
    /// Shear modulus, Pa.
    #[arg(long, default_value_t = 82e9)]
    pub shear_modulus: f64,
    /// Poisson's ratio (0 … 0.5).
    #[arg(long, default_value_t = 0.28)]
    pub poisson: f64,
    /// FASTSIM grid (--law fastsim only): elements per strip and strips,
    /// e.g. 50x50 [default: 50x50].
    #[arg(long, value_name = "NXxNY")]
    pub grid: Option<String>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    let mut law: CreepLaw = args.law.parse().map_err(|e| format!("--law: {e}"))?;
    match (&mut law, &args.grid) {
        (CreepLaw::Fastsim(g), grid) => *g = parse_grid(grid.as_deref().unwrap_or("50x50"))?,
        (_, Some(grid)) => return Err(format!("--grid {grid}: only used with --law fastsim (now --law {})", args.law).into()),
        (_, None) => {}
    }
    let pos = |name: &str, v: f64| -> Result<(), String> {
        if v.is_finite() && v > 0.0 { Ok(()) } else { Err(format!("{name} {v}: must be a positive number")) }
    };
    pos("--normal", args.normal)?;
    pos("--a", args.a)?;
    pos("--b", args.b)?;
    pos("--shear-modulus", args.shear_modulus)?;
    for (name, v) in [("--xi", args.xi), ("--eta", args.eta), ("--spin", args.spin)] {
        if !v.is_finite() {
            return Err(format!("{name} {v}: must be a finite number").into());
        }
    }
    if !(args.mu.is_finite() && args.mu >= 0.0) {
        return Err(format!("--mu {}: must be ≥ 0", args.mu).into());
    }
    let patch = ContactPatch::new(args.a, args.b, args.shear_modulus, args.poisson).map_err(|e| format!("--a/--b/--poisson: {e}"))?;
    let input = CreepInput { xi_x: args.xi, xi_y: args.eta, spin: args.spin, normal_force: args.normal, mu: args.mu, speed: 0.0 };
    let f = law.forces(&patch, &input);
    if args.json {
        let out = serde_json::json!({
            "law": law.to_string(),
            "input": input,
            "patch": patch,
            "f11": patch.f11(), "f22": patch.f22(), "f23": patch.f23(), "f33": patch.f33(),
            "fx": f.fx, "fy": f.fy, "mz": f.mz, "utilisation": f.utilisation,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        let c = patch.coefficients;
        println!("law: {law}   (allowed: {})", LAW_NAMES.join(", "));
        println!(
            "patch a = {:.3} mm, b = {:.3} mm, G = {:.3e} Pa, ν = {}: C11 = {:.3}, C22 = {:.3}, C23 = {:.3}, C33 = {:.3}",
            args.a * 1e3,
            args.b * 1e3,
            args.shear_modulus,
            args.poisson,
            c.c11,
            c.c22,
            c.c23,
            c.c33
        );
        println!("f11 = {:.4e} N, f22 = {:.4e} N, f23 = {:.4e} N·m, f33 = {:.4e} N·m²", patch.f11(), patch.f22(), patch.f23(), patch.f33());
        println!("creepages ξx = {}, ξy = {}, spin = {} rad/m; N = {} N, μ = {}", args.xi, args.eta, args.spin, args.normal, args.mu);
        println!("Fx = {:.2} N, Fy = {:.2} N, Mz = {:.4} N·m, adhesion utilisation = {:.4}", f.fx, f.fy, f.mz, f.utilisation);
    }
    Ok(())
}

fn parse_grid(s: &str) -> Result<FastsimGrid, String> {
    let bad = || format!("--grid {s}: allowed NXxNY with 1 ≤ NX, NY ≤ 1000, e.g. 50x50");
    let (x, y) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let nx: usize = x.trim().parse().map_err(|_| bad())?;
    let ny: usize = y.trim().parse().map_err(|_| bad())?;
    if !(1..=1000).contains(&nx) || !(1..=1000).contains(&ny) {
        return Err(bad());
    }
    Ok(FastsimGrid { nx, ny })
}
