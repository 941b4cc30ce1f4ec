//! Spectral response, eqs. (40)–(70): transmittances, PSDs, σ and ±3σ extremes; crossing
//! rates and extremes over a duration from the spectral moments (`extremes`).
//!
//! Units: ω in rad/s; one-sided PSDs per rad/s (S_F in N²·s/rad), so σ² = ∫₀^ω_max S dω.

pub mod extremes;
pub mod reference;
pub mod response;

pub use extremes::SpectralMoments;
pub use response::{six_input, AnalysisRow, Spectral, SpectralError, SpectralOptions};

pub use crate::C64;
