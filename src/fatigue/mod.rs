//! From load to damage: rainflow counting in the time domain ([`rainflow`]) and
//! spectral fatigue from S_F in the frequency domain ([`spectral`]), with one convention:
//!
//! - **ranges, not amplitudes** (a cycle from −a to +a has the range ΔF = 2a);
//! - the **S-N line** N·ΔF^k = C (N cycles of the constant range ΔF to failure);
//! - linear damage (Palmgren–Miner) D = Σ n_i·ΔF_i^k / C;
//! - the **damage-equivalent load** DEL = (Σ n_i·ΔF_i^k / N_ref)^(1/k): the constant range that
//!   does the same damage in N_ref cycles (independent of C);
//! - defaults k = 5, N_ref = 10⁶.
//!
//! Definitions and references: docs/fatigue.md.

pub mod gamma;
pub mod rainflow;
pub mod spectral;

pub use rainflow::{Cycle, RainflowCounter, RainflowOptions, RainflowSummary, RangeMeanMatrix};
pub use spectral::{FatigueMoments, FatigueOptions, FatigueRow, SpectralDel};

use crate::spectral::SpectralError;

/// Default S-N exponent k.
pub const DEFAULT_K: f64 = 5.0;
/// Default reference cycle count N_ref of the DEL.
pub const DEFAULT_N_REF: f64 = 1e6;

/// Why no count, DEL or damage could be given; the Display names the parameter, the sample
/// or the line.
#[derive(Debug, Clone, PartialEq)]
pub enum FatigueError {
    /// A parameter that must be a finite number > 0 (k, N_ref, the duration, C, the bins).
    NotPositive {
        name: &'static str,
        value: f64,
    },
    /// Any other unusable option, named.
    Invalid {
        name: &'static str,
        message: String,
    },
    /// A sample that is NaN or infinite (0-based index in the stream).
    BadSample {
        index: u64,
        value: f64,
    },
    /// A line of a CSV input (1-based, the header is line 1).
    Csv {
        line: u64,
        message: String,
    },
    /// The requested column is not in the header.
    MissingColumn {
        column: String,
        header: String,
    },
    Io(String),
    Spectral(SpectralError),
}

impl std::fmt::Display for FatigueError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FatigueError::NotPositive { name, value } => {
                write!(f, "{name} = {value} must be a finite number > 0")
            }
            FatigueError::Invalid { name, message } => write!(f, "{name}: {message}"),
            FatigueError::BadSample { index, value } => write!(
                f,
                "sample {index} (0-based) is {value}: the signal must be finite numbers"
            ),
            FatigueError::Csv { line, message } => write!(f, "line {line}: {message}"),
            FatigueError::MissingColumn { column, header } => {
                write!(f, "column {column:?} is not in the header {header:?}")
            }
            FatigueError::Io(e) => write!(f, "{e}"),
            FatigueError::Spectral(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for FatigueError {}

impl From<SpectralError> for FatigueError {
    fn from(e: SpectralError) -> Self {
        FatigueError::Spectral(e)
    }
}

/// A finite number > 0, or the error naming the parameter.
pub fn check_positive(name: &'static str, value: f64) -> Result<f64, FatigueError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(FatigueError::NotPositive { name, value })
    }
}

/// The S-N exponent and the reference cycle count of the DEL.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SnOptions {
    /// S-N exponent k of N·ΔF^k = C.
    pub k: f64,
    /// Reference cycle count N_ref of the DEL.
    pub n_ref: f64,
}

impl Default for SnOptions {
    fn default() -> Self {
        SnOptions {
            k: DEFAULT_K,
            n_ref: DEFAULT_N_REF,
        }
    }
}

impl SnOptions {
    pub fn validate(&self) -> Result<(), FatigueError> {
        check_positive("k", self.k)?;
        check_positive("N_ref", self.n_ref)?;
        Ok(())
    }

    /// ΔF^k, with an exact integer power for integer k (the usual 3, 5, 8).
    #[inline]
    pub fn pow(&self, range: f64) -> f64 {
        pow_k(range, self.k)
    }

    /// DEL = (Σ n·ΔF^k / N_ref)^(1/k); 0 for no cycles.
    pub fn del(&self, sum_n_sk: f64) -> f64 {
        if sum_n_sk > 0.0 {
            (sum_n_sk / self.n_ref).powf(1.0 / self.k)
        } else {
            0.0
        }
    }
}

/// x^k, exact integer powers for integer k up to 64.
#[inline]
pub fn pow_k(x: f64, k: f64) -> f64 {
    if k.fract() == 0.0 && (1.0..=64.0).contains(&k) {
        x.powi(k as i32)
    } else {
        x.powf(k)
    }
}

/// Miner damage Σ n·ΔF^k / C of the S-N line N·ΔF^k = C.
pub fn damage(sum_n_sk: f64, c: f64) -> Result<f64, FatigueError> {
    check_positive("C", c)?;
    Ok(sum_n_sk / c)
}
