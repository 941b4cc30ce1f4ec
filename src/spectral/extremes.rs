//! Extremes of F over a test duration, from the spectral moments of S_F (beyond the paper).
//!
//! The paper's extremes F_stat ± 3σ_F, eq. (70), do not depend on how long the load acts. A
//! durability test or a drive file does: at ν_0 ≈ 6–8 crossings per second (the paper's model,
//! road C at 5–25 m/s), F passes 3σ_F some 250–330 times an hour. For a stationary Gaussian F
//! (a linear model under a Gaussian road) Rice's formula gives the rate of up-crossings of a
//! level a, and the Poisson approximation of high up-crossings the distribution of the largest
//! value over a duration T:
//!
//! - ν_0 = √(m_2/m_0)/2π, zero up-crossings per second; ν_p = √(m_4/m_2)/2π, peaks per second;
//!   α_2 = m_2/√(m_0·m_4) = ν_0/ν_p, the irregularity factor (1 = narrow band);
//! - ν_a = ν_0·exp(−a²/2σ²), up-crossings of F = a per second;
//! - P(max over T ≤ a) = exp(−ν_a·T), hence the level exceeded with probability p in T,
//!   a_p = σ·√(2·ln(ν_0·T / −ln(1 − p))), and Davenport's expected largest value
//!   E[max] ≈ σ·(√(2·ln ν_0T) + γ/√(2·ln ν_0T)), γ = 0.5772 (Euler), for ν_0T ≫ 1.
//!
//! m_j = ∫ ω^j·S_F(ω) dω over the analysis band 0..f_max, the band the realization and the FMU's
//! generator use too, so the rates describe the drive file exactly; a wider f_max adds
//! high-frequency content and raises ν_p most.
#![allow(non_snake_case)]

use super::response::{check_speed, Spectral, SpectralError};
use crate::model::params::Road;
use crate::road::RoadPsd;
use std::f64::consts::PI;

/// Euler–Mascheroni constant.
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// m_0, m_2, m_4 of the one-sided S_F over ω [rad/s]: N², N²/s², N²/s⁴.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralMoments {
    pub m0: f64,
    pub m2: f64,
    pub m4: f64,
}

impl SpectralMoments {
    pub fn sigma(&self) -> f64 {
        self.m0.sqrt()
    }

    /// Zero up-crossings per second (Rice), ν_0 [Hz].
    pub fn nu_0(&self) -> f64 {
        (self.m2 / self.m0).sqrt() / (2.0 * PI)
    }

    /// Peaks (local maxima) per second, ν_p [Hz].
    pub fn nu_p(&self) -> f64 {
        (self.m4 / self.m2).sqrt() / (2.0 * PI)
    }

    /// Irregularity factor α_2 = ν_0/ν_p ∈ (0, 1].
    pub fn alpha_2(&self) -> f64 {
        self.m2 / (self.m0 * self.m4).sqrt()
    }

    /// Up-crossings of the dynamic force level `a` [N] per second.
    pub fn upcrossing_rate(&self, a: f64) -> f64 {
        self.nu_0() * (-0.5 * a * a / self.m0).exp()
    }

    /// The level of F that the largest value over `duration` [s] exceeds with probability p.
    /// None where ν_0·T is too short for the Poisson approximation to give a level above 0.
    pub fn level_exceeded(&self, duration: f64, p: f64) -> Option<f64> {
        let arg = self.nu_0() * duration / -(1.0 - p).ln();
        (arg > 1.0).then(|| self.sigma() * (2.0 * arg.ln()).sqrt())
    }

    /// Davenport's expected largest value of F over `duration` [s]; None for ν_0·T ≤ e
    /// (the asymptotic formula needs many crossings).
    pub fn expected_max(&self, duration: f64) -> Option<f64> {
        let n = self.nu_0() * duration;
        (n > std::f64::consts::E).then(|| {
            let r = (2.0 * n.ln()).sqrt();
            self.sigma() * (r + EULER_GAMMA / r)
        })
    }
}

/// The linear-validity check of one tire: how often the linear dynamic tire force
/// T_i would pull more than the static load N0_i, i.e. the total force N0_i + T_i < 0, which
/// the linear model cannot represent (the wheel would lift off).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TireLiftOff {
    /// Static tire load N0_i [N].
    pub N0: f64,
    /// Spectral moments of T_i = k_1i·u_1i + c_1i·u̇_1i.
    pub moments: SpectralMoments,
    /// P(T_i < −N0_i) = Φ(−N0_i/σ_T) for the Gaussian T_i: the share of time off the ground.
    pub probability: f64,
    /// Rice's rate of down-crossings of T_i = −N0_i, ν_0·exp(−N0²/2σ_T²) [1/s]: lift-offs per
    /// second.
    pub rate: f64,
}

/// erfc(x) for x ≥ 0 (Numerical Recipes' Chebyshev fit, relative error < 1.2e-7).
pub fn erfc(x: f64) -> f64 {
    if x < 0.0 {
        return 2.0 - erfc(-x);
    }
    let t = 1.0 / (1.0 + 0.5 * x);
    let poly = -x * x - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    t * poly.exp()
}

impl Spectral {
    /// Per axle, the lift-off check of the linear model for any road PSD at speed v.
    pub fn tire_liftoff_psd(
        &self,
        psd: &RoadPsd,
        v: f64,
    ) -> Result<[TireLiftOff; crate::model::NZETA], SpectralError> {
        use crate::model::{OutputRow, NZETA};
        let model = &self.model;
        let N0 = model.static_tire_loads();
        let (k, c) = (model.params.k_tire(), model.params.c_tire());
        let mut out = [TireLiftOff {
            N0: 0.0,
            moments: SpectralMoments {
                m0: 0.0,
                m2: 0.0,
                m4: 0.0,
            },
            probability: 0.0,
            rate: 0.0,
        }; NZETA];
        for i in 0..NZETA {
            let e = model.kin.z_axle[i];
            let mut row = OutputRow {
                c_q: -e * k[i],
                c_v: -e * c[i],
                c_a: e * 0.0,
                d: Default::default(),
                d_v: Default::default(),
            };
            row.d[i] = k[i];
            row.d_v[i] = c[i];
            let h = self.h_grid_of(&self.transfer_of_row(&row), v);
            let [m0, m2, m4] = self.even_moments_of_grid(psd, v, &h)?;
            let moments = Self::checked_moments(m0, m2, m4, v)?;
            let s = moments.sigma();
            out[i] = TireLiftOff {
                N0: N0[i],
                moments,
                probability: 0.5 * erfc(N0[i] / (s * std::f64::consts::SQRT_2)),
                rate: moments.upcrossing_rate(N0[i]),
            };
        }
        Ok(out)
    }

    /// m_0, m_2, m_4 of S_F for `road` at speed v [m/s] (the same quadrature as σ_F).
    pub fn moments(&self, road: &Road, v: f64) -> Result<SpectralMoments, SpectralError> {
        check_speed(v)?;
        let [m0, m2, m4] = self.moments_from_grid::<3>(road, v, &self.h_F_grid(v))?;
        Self::checked_moments(m0, m2, m4, v)
    }

    /// [`Self::moments`] for any road PSD (the formula road takes exactly that path).
    pub fn moments_psd(&self, psd: &RoadPsd, v: f64) -> Result<SpectralMoments, SpectralError> {
        if let RoadPsd::Formula(road) = psd {
            return self.moments(road, v);
        }
        let [m0, m2, m4] = self.moments_psd_grid::<3>(psd, v)?;
        Self::checked_moments(m0, m2, m4, v)
    }

    fn checked_moments(m0: f64, m2: f64, m4: f64, v: f64) -> Result<SpectralMoments, SpectralError> {
        if !(m0 > 0.0 && m2 > 0.0 && m4 > 0.0) {
            return Err(SpectralError::Option {
                name: "road",
                message: format!(
                    "the road gives no excitation in the analysis band at v = {v} m/s (sigma_F = 0), so crossing rates are undefined"
                ),
            });
        }
        Ok(SpectralMoments { m0, m2, m4 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;
    use crate::spectral::SpectralOptions;

    /// Tabulated erfc (Abramowitz & Stegun table 7.1).
    #[test]
    fn erfc_matches_the_table() {
        for (x, want) in [
            (0.0, 1.0),
            (0.5, 0.479_500_122_186_953_5),
            (1.0, 0.157_299_207_050_285_1),
            (2.0, 4.677_734_981_047_266e-3),
            (3.0, 2.209_049_699_858_544e-5),
            (5.0, 1.537_459_794_428_035e-12),
        ] {
            let got = erfc(x);
            assert!(
                (got / want - 1.0).abs() < 2e-7,
                "erfc({x}) = {got:e}, want {want:e}"
            );
        }
        assert!((erfc(-1.0) - (2.0 - 0.157_299_207_050_285_1)).abs() < 1e-7);
    }

    /// The static loads carry the weight; probabilities and rates are in range.
    #[test]
    fn tire_check_is_consistent() {
        let p = Params::default();
        let s = Spectral::new(&p, SpectralOptions::default()).unwrap();
        let psd = RoadPsd::Formula(crate::road::IsoClass::from_letter("D").unwrap().road());
        let checks = s.tire_liftoff_psd(&psd, 25.0).unwrap();
        let weight = p.g * (p.m_S + p.m_T + p.m_axle().iter().sum::<f64>());
        let total: f64 = checks.iter().map(|c| c.N0).sum();
        assert!((total / weight - 1.0).abs() < 1e-12);
        for c in &checks {
            assert!(c.probability > 0.0 && c.probability < 0.5);
            assert!(c.rate > 0.0 && c.rate < c.moments.nu_0());
        }
    }
}
