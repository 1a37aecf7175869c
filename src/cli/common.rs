//! Options shared by the commands that take a vehicle.

use railfmu::dynamics::LinearModel;
use railfmu::limits;
use railfmu::vehicle::{self, Assembly, Description, Direction, VehicleError};

/// `VEHICLE [--set NAME=VALUE]… [--reverse]`.
#[derive(Debug, clap::Args)]
pub struct VehicleArgs {
    /// A built-in vehicle name (see `railfmu vehicles`) or a TOML file.
    #[arg(default_value = vehicle::builtin::DEFAULT)]
    pub vehicle: String,
    /// Override a named parameter, e.g. --set kyd=0.1e6 (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Run the vehicle in reverse (Wickens §9.2).
    #[arg(long)]
    pub reverse: bool,
    /// Use the nonlinear model (Wickens §2.3, §3.5, §7.5–7.6); without `[contact]` in the
    /// vehicle: the wheelsets' coned geometry with a flange spring and the
    /// default creep law.
    #[arg(long)]
    pub nonlinear: bool,
    /// Wheel profile (.prw, .ban, .csv) for the nonlinear model (implies
    /// --nonlinear; needs --rail).
    #[arg(long, value_name = "FILE", requires = "rail")]
    pub wheel: Option<std::path::PathBuf>,
    /// Rail profile (.prr, .ban, .csv) for the nonlinear model.
    #[arg(long, value_name = "FILE", requires = "wheel")]
    pub rail: Option<std::path::PathBuf>,
    /// Creep law of the nonlinear model (implies --nonlinear).
    #[arg(long, value_name = "NAME", value_parser = ["linear", "shen-hedrick-elkins", "polach", "fastsim"])]
    pub creep_law: Option<String>,
    /// Height of the carried centre of mass above the rail top, m: wheel
    /// loads from roll equilibrium (weight transfer, wheel lift) in the
    /// nonlinear model (implies --nonlinear).
    #[arg(long, value_name = "M")]
    pub load_height: Option<f64>,
}

impl VehicleArgs {
    /// The description with the settings applied.
    pub fn load(&self) -> Result<Description, VehicleError> {
        let mut d = vehicle::load(&self.vehicle)?;
        if self.reverse {
            d.direction = match d.direction {
                Direction::Forward => Direction::Reverse,
                Direction::Reverse => Direction::Forward,
            };
        }
        if self.nonlinear || self.wheel.is_some() || self.creep_law.is_some() || self.load_height.is_some() {
            let mut c = match d.contact.take() {
                Some(c) => c,
                None => toml::from_str::<vehicle::ContactSpec>("").map_err(|e| VehicleError::field("contact", e.to_string()))?,
            };
            c.model = vehicle::ModelKind::Nonlinear;
            if let (Some(w), Some(r)) = (&self.wheel, &self.rail) {
                // Given on the command line: relative to the working folder,
                // whatever folder the vehicle file's own paths start from.
                let abs = |p: &std::path::Path, what: &str| {
                    std::fs::canonicalize(p)
                        .map(|p| p.to_string_lossy().into_owned())
                        .map_err(|e| VehicleError::field(format!("--{what} {}", p.display()), e.to_string()))
                };
                c.wheel = Some(abs(w, "wheel")?);
                c.rail = Some(abs(r, "rail")?);
            }
            if let Some(law) = &self.creep_law {
                c.creep_law = law.clone();
            }
            if let Some(h) = self.load_height {
                c.load_height = Some(h);
            }
            d.contact = Some(c);
        }
        d.apply_settings(&self.set)?;
        Ok(d)
    }

    /// The options of the nonlinear model given on the command line
    /// (`--nonlinear`, `--wheel`, `--rail`, `--creep-law`, `--load-height`).
    pub fn nonlinear_options(&self) -> Vec<&'static str> {
        let given = [
            (self.nonlinear, "--nonlinear"),
            (self.wheel.is_some(), "--wheel"),
            (self.rail.is_some(), "--rail"),
            (self.creep_law.is_some(), "--creep-law"),
            (self.load_height.is_some(), "--load-height"),
        ];
        given.iter().filter(|(on, _)| *on).map(|(_, name)| *name).collect()
    }

    /// Refuses the options of the nonlinear model for a command that
    /// analyses the linear model only (rather than accept and ignore them).
    /// `instead` says where the nonlinear model is analysed.
    pub fn refuse_nonlinear(&self, command: &str, instead: &str) -> Result<(), String> {
        let given = self.nonlinear_options();
        if given.is_empty() {
            return Ok(());
        }
        Err(format!(
            "{}: `railfmu {command}` analyses the linear model only and does not honour {}, options of the nonlinear model; {instead}",
            given.join(", "),
            if given.len() == 1 { "this option" } else { "these options" }
        ))
    }

    /// The vehicle arguments given, by name: a vehicle other than the
    /// default, `--set`, `--reverse` and the options of the nonlinear model
    /// (empty when none was given).
    pub fn any_given(&self) -> Vec<String> {
        let mut given = Vec::new();
        if self.vehicle != vehicle::builtin::DEFAULT {
            given.push(format!("VEHICLE {}", self.vehicle));
        }
        if !self.set.is_empty() {
            given.push("--set".to_string());
        }
        if self.reverse {
            given.push("--reverse".to_string());
        }
        given.extend(self.nonlinear_options().into_iter().map(String::from));
        given
    }

    /// The folder relative paths in the vehicle file start from.
    pub fn base_dir(&self) -> std::path::PathBuf {
        let p = std::path::Path::new(&self.vehicle);
        if vehicle::builtin::get(&self.vehicle).is_none() && p.is_file() {
            p.parent().map(|d| d.to_path_buf()).unwrap_or_default()
        } else {
            std::path::PathBuf::from(".")
        }
    }

    /// Description, assembly and linear model.
    pub fn model(&self) -> Result<(Description, Assembly, LinearModel), VehicleError> {
        let d = self.load()?;
        let asm = d.assemble()?;
        let m = LinearModel::new(&asm);
        Ok((d, asm, m))
    }
}

/// Checks a speed option: a finite speed within the range every analysis and
/// the FMU accept, [`limits::MIN_SPEED`] to [`limits::MAX_SPEED`] m/s.
pub fn check_speed(name: &str, v: f64) -> Result<f64, String> {
    let (lo, hi) = (limits::MIN_SPEED, limits::MAX_SPEED);
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        // Extreme values in exponent form (1e300 would print 301 digits).
        let shown = if v.is_finite() && v != 0.0 && !(1e-3..1e6).contains(&v.abs()) { format!("{v:e}") } else { format!("{v}") };
        Err(format!("{name} {shown}: must be a speed > 0 m/s, from {lo} to {hi} m/s (limits::MIN_SPEED, limits::MAX_SPEED)"))
    }
}
