//! The road's line spectrum: Z_k = A_k·e^{iφ_k} on ω_k = k·2π·df (see the `realize` module docs).
#![allow(non_snake_case)]

use super::prng::Xoshiro256StarStar;
use super::RealizeError;
use crate::model::Params;
use crate::road::Excitation;
use crate::C64;
use std::f64::consts::PI;

/// The largest seed: 2³¹ − 1, so that every seed of the CLI is also a seed of the FMU (an FMI
/// Integer, 32-bit signed in FMI 2.0 and Int32 in FMI 3.0; declared min 0, max this).
pub const MAX_SEED: u64 = i32::MAX as u64;

/// 20 Hz over 1025 lines: the paper's 51.25 s realization.
pub const DEFAULT_DF: f64 = 20.0 / 1025.0;

/// Most lines a realization may have (58 h at f_max = 20 Hz; the grid then has 2^26 samples).
pub const MAX_LINES: usize = 1 << 22;

/// How the line amplitudes are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Amplitudes {
    /// A_k = √(2·S_df(ω_k)·Δω): σ reproduced exactly. The default.
    #[default]
    Deterministic,
    /// A_k·√(−ln(1 − u′_k)): Rayleigh-distributed with the same mean square.
    Rayleigh,
}

/// What fixes a realization besides the model parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RealizeOptions {
    /// Upper end of the band [Hz], as in the spectral analysis (the paper: 20 Hz).
    pub f_max: f64,
    /// Line spacing [Hz]; the realization repeats after 1/df.
    pub df: f64,
    pub seed: u64,
    pub amplitudes: Amplitudes,
}

impl Default for RealizeOptions {
    fn default() -> Self {
        RealizeOptions {
            f_max: 20.0,
            df: DEFAULT_DF,
            seed: 0,
            amplitudes: Amplitudes::Deterministic,
        }
    }
}

impl RealizeOptions {
    /// K = ⌊f_max/df⌋ (a line that lands on f_max up to rounding counts), checked.
    pub fn line_count(&self) -> Result<usize, RealizeError> {
        let bad = |name, message: String| Err(RealizeError::Option { name, message });
        if !(self.f_max.is_finite() && self.f_max > 0.0) {
            return bad("f_max", format!("{} Hz must be a finite number > 0", self.f_max));
        }
        if !(self.df.is_finite() && self.df > 0.0) {
            return bad("df", format!("{} Hz must be a finite number > 0", self.df));
        }
        let k = (self.f_max / self.df * (1.0 + 1e-12)).floor();
        if k < 1.0 {
            return bad(
                "df",
                format!(
                    "{} Hz is larger than f_max = {} Hz: no line in the band",
                    self.df, self.f_max
                ),
            );
        }
        if k > MAX_LINES as f64 {
            return bad(
                "df",
                format!(
                    "{} Hz gives {k} lines up to f_max = {} Hz, more than the {MAX_LINES} supported (period 1/df = {} s)",
                    self.df,
                    self.f_max,
                    1.0 / self.df
                ),
            );
        }
        Ok(k as usize)
    }
}

/// The seeded line spectrum of the front-axle road ζ_1.
#[derive(Debug, Clone)]
pub struct RoadLines {
    pub excitation: Excitation,
    pub opts: RealizeOptions,
    /// Z_k for k = 0..=K; Z_0 = 0 (no mean), zero outside the band.
    coeffs: Vec<C64>,
}

impl RoadLines {
    /// Draws the lines for the road, footprint and speed of `params`.
    pub fn new(params: &Params, opts: &RealizeOptions) -> Result<RoadLines, RealizeError> {
        params.validate()?;
        let k_max = opts.line_count()?;
        let excitation = Excitation {
            road: params.road,
            l_op: params.l_op,
            v: params.v,
        };
        let d_omega = 2.0 * PI * opts.df;
        let mut rng = Xoshiro256StarStar::seed_from_u64(opts.seed);
        let mut coeffs = Vec::with_capacity(k_max + 1);
        coeffs.push(C64::new(0.0, 0.0));
        for k in 1..=k_max {
            let u_phase = rng.next_f64();
            let u_amp = rng.next_f64();
            let mut a = (2.0 * excitation.S_df(k as f64 * d_omega) * d_omega).sqrt();
            if opts.amplitudes == Amplitudes::Rayleigh {
                a *= (-(1.0 - u_amp).ln()).sqrt();
            }
            coeffs.push(C64::from_polar(a, 2.0 * PI * u_phase));
        }
        if coeffs.iter().all(|z| z.norm_sqr() == 0.0) {
            let (lo, hi) = excitation.omega_band();
            let (f_lo, f_hi) = (lo / (2.0 * PI), hi / (2.0 * PI));
            let band = format!(
                "the road band {f_lo:.6}..{f_hi:.6} Hz (wavelengths {}..{} m at v = {} m/s)",
                params.road.L_min, params.road.L_max, params.v
            );
            return Err(if f_lo > opts.f_max {
                RealizeError::Option {
                    name: "v",
                    message: format!("{band} lies above f_max = {} Hz", opts.f_max),
                }
            } else {
                RealizeError::Option {
                    name: "df",
                    message: format!("{band} holds no line k·df, df = {} Hz", opts.df),
                }
            });
        }
        Ok(RoadLines {
            excitation,
            opts: *opts,
            coeffs,
        })
    }

    /// K, the highest line index.
    pub fn k_max(&self) -> usize {
        self.coeffs.len() - 1
    }

    /// Δω = 2π·df [rad/s].
    pub fn d_omega(&self) -> f64 {
        2.0 * PI * self.opts.df
    }

    /// ω_k [rad/s].
    pub fn omega(&self, k: usize) -> f64 {
        k as f64 * self.d_omega()
    }

    /// T = 1/df [s].
    pub fn period(&self) -> f64 {
        1.0 / self.opts.df
    }

    /// Z_k, k = 0..=K, of ζ_1(t) = Re Σ Z_k·e^{iω_k t} [m].
    pub fn coeffs(&self) -> &[C64] {
        &self.coeffs
    }

    /// σ of ζ_1 over a period, Σ |Z_k|²/2 [m].
    pub fn sigma(&self) -> f64 {
        (self.coeffs.iter().map(|z| z.norm_sqr()).sum::<f64>() / 2.0).sqrt()
    }
}
