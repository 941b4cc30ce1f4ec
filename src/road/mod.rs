//! Road excitation, eqs. (63)–(66).
//!
//! Conventions (public tools differ by factors of 2 and 2π exactly here):
//! - S_d(Ω) is a **one-sided** PSD over the **angular** spatial frequency Ω = 2π/L [rad/m], in
//!   m³/rad, so that the profile variance is σ_z² = ∫ S_d(Ω) dΩ over Ω > 0 only.
//! - ISO 8608 class k (A = 1 … H = 8) uses the class's **geometric mean** value
//!   S_d(Ω_0) = 4^(k−1)·10⁻⁶ m³/rad at Ω_0 = 1 rad/m, w = 2 (ISO gives 16·10⁻⁶ m³ for class A
//!   at n_0 = 0.1 cycle/m; converted to Ω_0 = 1 rad/m this is 1.01·10⁻⁶ m³/rad, which the
//!   paper rounds to 1·10⁻⁶ and so do we).
//! - The wavelength band [L_min, L_max] bounds the PSD: S_d = 0 outside Ω ∈ [2π/L_max, 2π/L_min].
//! - The speed transform (66) maps Ω to ω = Ω·v [rad/s] and divides the PSD by v, so the
//!   variance is unchanged.
#![allow(non_snake_case)]

pub mod profile;
pub mod signal;

use std::f64::consts::PI;

pub use signal::RoadSignal;

/// Road description of eq. (63): S_d(Ω) = S_d0·(Ω/Ω_0)^(−w) over the wavelength band
/// [L_min, L_max]. One-sided PSD in angular spatial frequency Ω [rad/m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Road {
    /// S_d(Ω_0) [m³/rad].
    pub S_d0: f64,
    /// Reference angular spatial frequency Ω_0 [rad/m].
    pub Omega_0: f64,
    /// Waviness exponent w [-].
    pub w: f64,
    /// Shortest wavelength [m].
    pub L_min: f64,
    /// Longest wavelength [m].
    pub L_max: f64,
}

/// ISO 8608 road class A..H.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct IsoClass(u8);

impl IsoClass {
    /// k = 1..8 for A..H.
    pub fn from_index(k: i64) -> Option<IsoClass> {
        (1..=8).contains(&k).then_some(IsoClass(k as u8))
    }
    pub fn from_letter(s: &str) -> Option<IsoClass> {
        let mut chars = s.trim().chars();
        let c = chars.next()?.to_ascii_uppercase();
        if chars.next().is_some() || !('A'..='H').contains(&c) {
            return None;
        }
        Some(IsoClass(c as u8 - b'A' + 1))
    }
    pub fn index(self) -> u8 {
        self.0
    }
    pub fn letter(self) -> char {
        (b'A' + self.0 - 1) as char
    }
    /// S_d(Ω_0 = 1 rad/m) = 4^(k−1)·10⁻⁶ m³/rad.
    pub fn S_d0(self) -> f64 {
        4f64.powi(self.0 as i32 - 1) * 1e-6
    }
    /// The class's road description with the paper's defaults (w = 2, L in [0.1, 100] m).
    pub fn road(self) -> Road {
        Road {
            S_d0: self.S_d0(),
            Omega_0: 1.0,
            w: 2.0,
            L_min: 0.1,
            L_max: 100.0,
        }
    }
}

impl Road {
    /// [Ω_min, Ω_max] = [2π/L_max, 2π/L_min] [rad/m].
    pub fn omega_band(&self) -> (f64, f64) {
        (2.0 * PI / self.L_max, 2.0 * PI / self.L_min)
    }

    /// Eq. (63), without the band limits.
    pub fn S_d(&self, Omega: f64) -> f64 {
        let x = self.Omega_0 / Omega;
        // w = 2 (every ISO class) is the hot case; powf is several times slower than a square.
        let shape = if self.w == 2.0 { x * x } else { x.powf(self.w) };
        self.S_d0 * shape
    }
}

/// |H_op(Ω)| of the fixed-footprint tire, eq. (64): the mean of the profile over 2·l_op.
pub fn footprint_gain(Omega: f64, l_op: f64) -> f64 {
    let x = Omega * l_op;
    if x.abs() < 1e-8 {
        1.0 - x * x / 6.0
    } else {
        (x.sin() / x).abs()
    }
}

/// The filtered, band-limited road PSD seen by the point-contact tire model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excitation {
    pub road: Road,
    pub l_op: f64,
    pub v: f64,
}

impl Excitation {
    /// S_df(Ω) = |H_op(Ω)|²·S_d(Ω) inside the band, 0 outside, eq. (65) [m³/rad].
    pub fn S_df_spatial(&self, Omega: f64) -> f64 {
        let (lo, hi) = self.road.omega_band();
        if Omega < lo || Omega > hi {
            return 0.0;
        }
        let h = footprint_gain(Omega, self.l_op);
        h * h * self.road.S_d(Omega)
    }

    /// S_df(ω) = S_df(Ω = ω/v)/v, eq. (66) [m²·s/rad].
    pub fn S_df(&self, omega: f64) -> f64 {
        self.S_df_spatial(omega / self.v) / self.v
    }

    /// The band in ω [rad/s] where S_df(ω) may be non-zero.
    pub fn omega_band(&self) -> (f64, f64) {
        let (lo, hi) = self.road.omega_band();
        (lo * self.v, hi * self.v)
    }
}

/// A road PSD given as a table, e.g. the Welch estimate of a measured profile: S_d(Ω) is
/// interpolated linearly in log–log between the nodes (linearly where a node is 0) and is 0
/// outside `band`, the Ω range the table resolves [rad/m].
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedPsd {
    omega: Vec<f64>,
    s: Vec<f64>,
    band: (f64, f64),
}

impl TabulatedPsd {
    /// Nodes Ω (strictly increasing, > 0) and S_d ≥ 0 [m³/rad]; `band` ⊆ [Ω_first, Ω_last].
    pub fn new(omega: Vec<f64>, s: Vec<f64>, band: (f64, f64)) -> Result<TabulatedPsd, String> {
        if omega.len() < 2 || omega.len() != s.len() {
            return Err(format!(
                "a tabulated PSD needs >= 2 nodes and one S_d per node ({} Omega, {} S_d)",
                omega.len(),
                s.len()
            ));
        }
        if !omega.windows(2).all(|p| p[0] < p[1])
            || omega[0].is_nan()
            || omega[0] <= 0.0
            || !omega[omega.len() - 1].is_finite()
        {
            return Err(
                "the Omega nodes of a tabulated PSD must be finite, > 0 and strictly increasing".into(),
            );
        }
        if let Some(x) = s.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
            return Err(format!("a tabulated PSD has S_d = {x}: must be finite and >= 0"));
        }
        let (lo, hi) = band;
        if !(lo >= omega[0] && hi <= omega[omega.len() - 1] && lo < hi) {
            return Err(format!(
                "the band [{lo}, {hi}] rad/m of a tabulated PSD must lie inside its nodes [{}, {}]",
                omega[0],
                omega[omega.len() - 1]
            ));
        }
        Ok(TabulatedPsd { omega, s, band })
    }

    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    pub fn values(&self) -> &[f64] {
        &self.s
    }

    /// The Ω band where S_d may be non-zero [rad/m].
    pub fn band(&self) -> (f64, f64) {
        self.band
    }

    /// S_d(Ω) [m³/rad]: log–log interpolation inside the band, 0 outside.
    pub fn S_d(&self, Omega: f64) -> f64 {
        if !(Omega >= self.band.0 && Omega <= self.band.1) {
            return 0.0;
        }
        let j = self
            .omega
            .partition_point(|&o| o <= Omega)
            .clamp(1, self.omega.len() - 1);
        let (o0, o1, s0, s1) = (self.omega[j - 1], self.omega[j], self.s[j - 1], self.s[j]);
        if s0 > 0.0 && s1 > 0.0 {
            let t = (Omega / o0).ln() / (o1 / o0).ln();
            (s0.ln() + t * (s1 / s0).ln()).exp()
        } else {
            s0 + (Omega - o0) / (o1 - o0) * (s1 - s0)
        }
    }
}

/// The road PSD of an analysis: the formula of eq. (63) over [L_min, L_max], or a table.
#[derive(Debug, Clone, PartialEq)]
pub enum RoadPsd {
    Formula(Road),
    Tabulated(TabulatedPsd),
}

impl RoadPsd {
    /// S_d(Ω) inside the band, 0 outside [m³/rad].
    pub fn S_d(&self, Omega: f64) -> f64 {
        match self {
            RoadPsd::Formula(r) => {
                let (lo, hi) = r.omega_band();
                if Omega < lo || Omega > hi {
                    0.0
                } else {
                    r.S_d(Omega)
                }
            }
            RoadPsd::Tabulated(t) => t.S_d(Omega),
        }
    }

    /// The Ω band where S_d may be non-zero [rad/m].
    pub fn omega_band(&self) -> (f64, f64) {
        match self {
            RoadPsd::Formula(r) => r.omega_band(),
            RoadPsd::Tabulated(t) => t.band(),
        }
    }
}
