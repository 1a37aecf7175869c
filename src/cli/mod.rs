//! The `railfmu` command line: one file per command.

pub mod common;
pub mod creep;
pub mod critical_speed;
pub mod curving;
pub mod eigen;
pub mod export;
pub mod geometry;
pub mod hunting;
pub mod inspect;
pub mod model_description;
pub mod plot;
pub mod progress;
pub mod root_locus;
pub mod simulate;
pub mod stability_map;
pub mod table_cache;
pub mod vehicles;

/// What every command returns: a message for the user on failure.
pub type CliResult = Result<(), Box<dyn std::error::Error>>;
