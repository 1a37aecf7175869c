//! railfmu: lateral dynamics of railway vehicles after A.H. Wickens,
//! *Fundamentals of Rail Vehicle Dynamics* (2003), packaged as FMI 2.0
//! co-simulation units.
//!
//! Layers, from the bottom up (nothing below knows what is above):
//!
//! | module | owns |
//! |---|---|
//! | [`contact`] | wheel and rail profiles, contact functions, Hertz, Kalker, creep laws |
//! | [`vehicle`] | the vehicle description (TOML), named parameters, built-in vehicles |
//! | [`track`] | curvature, cant and irregularities as functions of distance |
//! | [`dynamics`] | linear matrices, integrators, eigen-analysis |
//! | [`simulation`] | one running vehicle: state, inputs, outputs, value references |
//! | [`fmi`] | the FMI 2.0 co-simulation C ABI over a [`simulation::Simulation`] |
//! | [`export`] | modelDescription.xml, GUID, FMU packaging |
//!
//! [`limits`] holds the bounds on every input: file sizes, counts, depths,
//! physical ranges of a vehicle's numbers and of the FMU's inputs.
//!
//! All quantities are SI: m, rad, s, kg, N.

#![warn(missing_docs)]

pub mod contact;
pub mod dynamics;
pub mod export;
pub mod expr;
pub mod fmi;
pub mod limits;
pub mod simulation;
pub mod track;
pub mod vehicle;
