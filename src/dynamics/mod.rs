//! Vehicle dynamics: the linear matrices, eigen-analysis and time integration.

pub mod curving;
pub mod curving_nonlinear;
pub mod eigen;
pub mod hunting;
pub mod integrate;
pub mod linear;
pub mod lowspeed;
pub mod nonlinear;
pub mod stability;
pub mod stiff;

pub use linear::LinearModel;
