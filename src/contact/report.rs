//! The standard summary of a profile pair: its contact-function table and
//! the derived parameters a rail engineer reads first (equivalent conicity at
//! 2, 3, 4 mm and over amplitude, Klingel conicity, flangeway clearance,
//! linear-model parameters). Serialises to the JSON of `railfmu geometry`.

use super::conicity::{self, ConicityPoint, FlangewayClearance, LinearParameters};
use super::error::{ConicityError, GeometryError};
use super::geometry::WheelsetGeometry;
use super::table::{ContactTable, TableOptions};

/// Amplitudes at which EN 15302 conicities are usually quoted, m.
pub const STANDARD_AMPLITUDES: [f64; 3] = [0.002, 0.003, 0.004];

/// Contact functions and derived parameters of one wheelset on one track.
#[derive(Debug, Clone, serde::Serialize)]
pub struct GeometryReport {
    /// The contact-function table rows (SI units).
    pub table: Vec<super::table::TableRow>,
    /// Contact jumps (two-point contacts).
    pub jumps: Vec<super::table::Jump>,
    /// Equivalent conicity (harmonic linearisation) at 2, 3, 4 mm.
    pub equivalent_conicity: Vec<ConicityPoint>,
    /// Equivalent conicity (harmonic) over amplitude, every 0.5 mm.
    pub conicity_curve: Vec<ConicityPoint>,
    /// Equivalent conicity from the Klingel wavelength at 2, 3, 4 mm
    /// (amplitudes where no oscillation exists are left out).
    pub klingel_conicity: Vec<ConicityPoint>,
    /// Flangeway clearance at the given contact-angle threshold.
    pub flangeway_clearance: FlangewayClearance,
    /// Linear-model parameters (central differences over ±0.5 mm).
    pub linear: LinearParameters,
    /// Height of the axle above the rail tops when central, m.
    pub axle_height: f64,
    /// Grid step of the table, m.
    pub step: f64,
}

/// Errors of a report: geometry or conicity.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ReportError {
    /// The contact search failed.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// A conicity could not be evaluated.
    #[error(transparent)]
    Conicity(#[from] ConicityError),
}

impl GeometryReport {
    /// Builds the table and evaluates everything. `flange_angle` is the
    /// contact-angle threshold of the flangeway clearance, rad.
    pub fn compute(geometry: &WheelsetGeometry, options: &TableOptions, flange_angle: f64) -> Result<(Self, ContactTable), ReportError> {
        let table = ContactTable::build(geometry, options)?;
        let ymax = table.ymax();
        let amps: Vec<f64> = STANDARD_AMPLITUDES.iter().copied().filter(|a| *a <= ymax + 1e-12).collect();
        let equivalent_conicity = conicity::conicity_curve(&table, &amps)?;
        let n = (ymax / 5e-4).floor() as usize;
        let curve_amps: Vec<f64> = (1..=n).map(|i| i as f64 * 5e-4).collect();
        let conicity_curve = conicity::conicity_curve(&table, &curve_amps)?;
        let linear = conicity::linear_parameters(&table, 5e-4_f64.min(ymax))?;
        let klingel_conicity = amps
            .iter()
            .filter_map(|&a| {
                conicity::klingel_conicity(&table, a, linear.r0, linear.l).ok().map(|v| ConicityPoint { amplitude: a, value: v })
            })
            .collect();
        let flangeway_clearance = conicity::flangeway_clearance(&table, flange_angle);
        let report = Self {
            table: table.rows.clone(),
            jumps: table.jumps.clone(),
            equivalent_conicity,
            conicity_curve,
            klingel_conicity,
            flangeway_clearance,
            linear,
            axle_height: table.axle_height,
            step: table.step,
        };
        Ok((report, table))
    }
}
