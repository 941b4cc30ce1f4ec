//! Drive-signal iteration for a test rig (the paper's Fig. 1, variant 2: a measured or
//! simulated target response is reproduced on a rig by iterating its drive signals, as MTS RPC
//! does it). The numerics only; the files are io/ (RPC III, CSV, `.frf`), the commands the
//! CLI's `noise`, `frf` and `iterate` (docs/rig.md).
//!
//! - [`noise`]: the band-limited random drive of the identification, seeded, one independent
//!   random-phase multisine per channel, tapered at both ends;
//! - [`frf`]: the H1 estimate H = S_yx S_xx⁻¹ from Welch cross-spectra (Hann, 50 % overlap) and
//!   the multiple coherence of every response, for as many or more responses than drives;
//! - [`inverse`]: the coherence-weighted Tikhonov inverse (HᴴH + λI)⁻¹Hᴴ per frequency and
//!   its application to long signals by overlap-add FFT filtering;
//! - [`iteration`]: the drive update d_{k+1} = d_k + G·H⁺·(target − r_k) and the measures of
//!   an iteration (RMS error ratio, rainflow damage ratio, drive peaks).

pub mod frf;
pub mod inverse;
pub mod iteration;
pub mod noise;

use std::fmt;

/// Why a rig computation was refused: what is wrong, naming the option or channel.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RigError(pub String);

impl fmt::Display for RigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RigError {}

pub(crate) fn fail<T>(message: impl Into<String>) -> Result<T, RigError> {
    Err(RigError(message.into()))
}
