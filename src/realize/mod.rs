//! One seeded realization of the random road and of every model output, sections 3.2.13/4.7.
//!
//! # The road
//! The front-axle road height is a random-phase harmonic superposition on the lines
//! ω_k = k·Δω, Δω = 2π·df, k = 1..K, K = ⌊f_max/df⌋:
//!
//! ζ_1(t) = Σ_k A_k·cos(ω_k·t + φ_k) = Re Σ_k Z_k·e^{iω_k t},  Z_k = A_k·e^{iφ_k}.
//!
//! - A_k = √(2·S_df(ω_k)·Δω), with S_df the filtered, speed-transformed one-sided PSD of
//!   eqs. (65)–(66) ([`crate::road::Excitation::S_df`]); it vanishes outside the ISO wavelength
//!   band mapped by v, so the lines cover exactly the band of the spectral analysis ∩ (0, f_max].
//! - **Default: deterministic amplitudes.** Then σ² = Σ A_k²/2 = Σ S_df(ω_k)·Δω exactly, the
//!   line (Riemann) sum of the variance integral of the spectral analysis, for every seed.
//!   [`Amplitudes::Rayleigh`] multiplies A_k by √(−ln(1 − u′_k)) (E[A²] unchanged): Z_k is then
//!   complex Gaussian, the process Gaussian, and σ itself random.
//! - The spatial profile is ζ(x) = Σ_k A_k·cos(Ω_k·x + φ_k), Ω_k = ω_k/v, spacing
//!   ΔΩ = 2π·df/v. Axle i at road position v·t − d_i sees ζ_i(t) = ζ_1(t − θ_i), θ_i = d_i/v
//!   ([`crate::model::Params::delays`]); the delay is applied exactly as the phase factor
//!   e^{−iω_kθ_i}, never as a shift by whole samples.
//! - Everything is periodic with period T = 1/df (default df = 20 Hz/1025 lines: T = 51.25 s,
//!   the paper's realization length).
//!
//! # The outputs
//! Output y of [`crate::model::Model::outputs`] is the periodic steady state of the model under
//! that road: y(t) = Re Σ_k H_y(iω_k)·Z_k·e^{iω_k t}, with the six-input transmittance
//! H_y(iω) = Σ_i G_i(iω)·e^{−iωθ_i}, eq. (57). For F this is the paper's IDFT realization, now
//! consistent with the road; `road_i` reproduces ζ_i.
//!
//! # Seeding
//! [`prng::Xoshiro256StarStar`] seeded by SplitMix64 from the `seed`. For k = 1..K in order, two
//! uniforms u_k, u′_k ∈ [0, 1) with 53 bits each: φ_k = 2π·u_k, u′_k the Rayleigh factor (drawn
//! and unused for deterministic amplitudes, so that the phases depend on (seed, k) only and not
//! on the amplitude mode, road class or speed: roads C and D of one seed differ by a factor 2).
//! The draws are integer arithmetic, bit-identical on every platform; the realization is then
//! bit-identical for a given binary and CPU, and equal to rounding (~1e-15 relative) elsewhere
//! (sin/cos come from the platform's libm, the FFT kernels from runtime CPU detection).
//!
//! # Evaluation
//! Values and slopes on a grid of N = 2^m ≥ [`SAMPLES_PER_CYCLE`]·K samples per period are one
//! inverse FFT (rustfft) each; between grid points a cubic Hermite interpolant of value and
//! slope gives any t. Its error on a line of frequency ω is ≤ (ωh)⁴/384 of the line's
//! amplitude, (ωh ≤ 2π/12 at the top line: ≤ 2e-4), and far less relative to σ.
#![allow(non_snake_case)]

pub mod generated_road;
pub mod irfft;
pub mod lines;
pub mod periodic;
pub mod playback;
pub mod prng;
pub mod realization;
pub mod stream;

pub use generated_road::GeneratedRoad;
pub use lines::{Amplitudes, RealizeOptions, RoadLines, DEFAULT_DF, MAX_SEED};
pub use periodic::PeriodicSignal;
pub use playback::Playback;
pub use realization::Realization;
pub use stream::StreamingRoad;

use crate::model::ModelError;

/// Grid samples per period of the highest line, at least (the interpolation accuracy).
pub const SAMPLES_PER_CYCLE: usize = 12;

/// Why no realization could be made; names the offending option or parameter.
#[derive(Debug, Clone, PartialEq)]
pub enum RealizeError {
    Model(ModelError),
    Option {
        name: &'static str,
        message: String,
    },
    /// A transmittance is not finite on a line (an undamped mode exactly on it).
    Transmittance {
        output: String,
        omega: f64,
    },
}

impl std::fmt::Display for RealizeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RealizeError::Model(e) => e.fmt(f),
            RealizeError::Option { name, message } => write!(f, "{name}: {message}"),
            RealizeError::Transmittance { output, omega } => write!(
                f,
                "the transmittance of {output} is not finite at the line omega = {omega} rad/s (an undamped mode on the line)"
            ),
        }
    }
}

impl std::error::Error for RealizeError {}

impl From<ModelError> for RealizeError {
    fn from(e: ModelError) -> Self {
        RealizeError::Model(e)
    }
}

impl From<crate::model::ParamError> for RealizeError {
    fn from(e: crate::model::ParamError) -> Self {
        RealizeError::Model(ModelError::Param(e))
    }
}
