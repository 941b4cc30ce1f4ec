//! Force PSD and extremes, eqs. (62)–(70), on a frequency grid, for many speeds and roads.
//!
//! The modal transfer of an output is evaluated once per grid frequency as the six per-input
//! transmittances G_k(iω) (speed-independent), and each speed only combines them with its
//! delays: h(iω) = Σ_k G_k(iω)·e^{−iωθ_k}, eq. (57), with the phasors advanced by recurrence.
#![allow(non_snake_case)]

use super::C64;
use crate::model::modal::{Modal, Transfer};
use crate::model::params::Road;
use crate::model::{Model, ModelError, Params, F_INDEX, NZETA};
use crate::road::{footprint_gain, Excitation, RoadPsd, TabulatedPsd};
use std::f64::consts::PI;

/// Options of the spectral analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralOptions {
    /// Upper frequency of the analysis band [Hz] (the paper: 20 Hz).
    pub f_max: f64,
    /// Number of grid points over [0, f_max], both ends included.
    pub n_points: usize,
}

impl Default for SpectralOptions {
    fn default() -> Self {
        SpectralOptions {
            f_max: 20.0,
            n_points: 20001,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum SpectralError {
    Model(ModelError),
    Option {
        name: &'static str,
        message: String,
    },
    /// The quadrature of a variance or moment overflowed (an undamped mode is refused before,
    /// by the stability rule).
    Unbounded {
        output: String,
    },
}

impl std::fmt::Display for SpectralError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SpectralError::Model(e) => e.fmt(f),
            SpectralError::Option { name, message } => write!(f, "{name}: {message}"),
            SpectralError::Unbounded { output } => write!(
                f,
                "the variance of {output} is not a finite number (beyond the floating-point range: a parameter or the road many orders of magnitude off?)"
            ),
        }
    }
}

impl std::error::Error for SpectralError {}

impl From<ModelError> for SpectralError {
    fn from(e: ModelError) -> Self {
        SpectralError::Model(e)
    }
}

impl SpectralOptions {
    pub fn validate(&self) -> Result<(), SpectralError> {
        if !(self.f_max.is_finite() && self.f_max > 0.0) {
            return Err(SpectralError::Option {
                name: "f_max",
                message: format!("{} must be a finite number > 0", self.f_max),
            });
        }
        if self.n_points < 3 {
            return Err(SpectralError::Option {
                name: "n_points",
                message: format!("{} must be >= 3", self.n_points),
            });
        }
        Ok(())
    }
    pub fn omega_max(&self) -> f64 {
        2.0 * PI * self.f_max
    }
}

/// One line of the extremes table, eq. (70).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisRow {
    pub road: Road,
    pub v: f64,
    pub sigma_F: f64,
    pub F_stat: f64,
}

impl AnalysisRow {
    pub fn three_sigma_F(&self) -> f64 {
        3.0 * self.sigma_F
    }
    pub fn F_max(&self) -> f64 {
        self.F_stat + 3.0 * self.sigma_F
    }
    pub fn F_min(&self) -> f64 {
        self.F_stat - 3.0 * self.sigma_F
    }
}

/// A model prepared for spectral work on one frequency grid.
///
/// σ_F of eq. (69) for ISO 8608 roads: each class up multiplies S_d0 by 4, so σ_F doubles
/// exactly (the model is linear), and it grows with speed (the paper's Fig. 12):
///
/// ```
/// use kingpin::model::Params;
/// use kingpin::road::IsoClass;
/// use kingpin::spectral::{Spectral, SpectralOptions};
///
/// let spectral = Spectral::new(&Params::default(), SpectralOptions::default())?;
/// let road = |c: &str| IsoClass::from_letter(c).unwrap().road();
/// let (c20, d20) = (spectral.sigma_F(&road("C"), 20.0)?, spectral.sigma_F(&road("D"), 20.0)?);
/// assert!((d20 / c20 - 2.0).abs() < 1e-12);
/// assert!(spectral.sigma_F(&road("C"), 25.0)? > c20);
/// # Ok::<(), kingpin::spectral::SpectralError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Spectral {
    pub model: Model,
    pub opts: SpectralOptions,
    modal: Option<Modal>,
    /// Grid frequencies ω_n = n·Δω [rad/s].
    omega: Vec<f64>,
    /// G_k(iω_n) of F, per grid point.
    g_F: Vec<[C64; NZETA]>,
    transfer_F: Transfer,
}

impl Spectral {
    pub fn new(params: &Params, opts: SpectralOptions) -> Result<Spectral, SpectralError> {
        opts.validate()?;
        Self::from_prepared(&crate::prepared::PreparedModel::new(params)?, opts)
    }

    /// As [`Spectral::new`], on a prepared model (its Schur eigenvalues and modal form are
    /// reused, not computed again).
    pub fn from_prepared(
        prepared: &crate::prepared::PreparedModel,
        opts: SpectralOptions,
    ) -> Result<Spectral, SpectralError> {
        opts.validate()?;
        let model = prepared.model.clone();
        // An undamped mode makes σ² = ∫|H|²S dω diverge at its frequency: refuse by the one
        // stability rule (the CLI and the FMU check it first, naming the changed parameters).
        prepared.check_stable(None)?;
        let modal = prepared.modal.clone();
        let transfer_F = Self::make_transfer(&model, modal.as_ref(), F_INDEX);
        let d_omega = opts.omega_max() / (opts.n_points - 1) as f64;
        let omega: Vec<f64> = (0..opts.n_points).map(|n| n as f64 * d_omega).collect();
        let g_F = omega.iter().map(|&w| transfer_F.eval(w)).collect();
        Ok(Spectral {
            model,
            opts,
            modal,
            omega,
            g_F,
            transfer_F,
        })
    }

    fn make_transfer(model: &Model, modal: Option<&Modal>, output: usize) -> Transfer {
        let out = model.ss.output(&model.outputs[output].row);
        Transfer::new(modal, &model.ss.A, &model.ss.B, &out)
    }

    /// Transfer of any output of [`Model::outputs`].
    pub fn transfer(&self, output: usize) -> Transfer {
        Self::make_transfer(&self.model, self.modal.as_ref(), output)
    }

    /// Transfer of any physical output row (e.g. a tire force, which is no table output).
    pub fn transfer_of_row(&self, row: &crate::model::OutputRow) -> Transfer {
        let out = self.model.ss.output(row);
        Transfer::new(self.modal.as_ref(), &self.model.ss.A, &self.model.ss.B, &out)
    }

    /// The six-input transmittance h(iω_n) of `transfer` on the grid at speed v (what
    /// [`Self::h_F_grid`] is for F, evaluated point by point).
    pub fn h_grid_of(&self, transfer: &Transfer, v: f64) -> Vec<C64> {
        let theta = self.delays(v);
        self.omega
            .iter()
            .map(|&w| six_input(&transfer.eval(w), w, &theta))
            .collect()
    }

    /// m_0, m_2, m_4 of an output with transmittance `h_grid` for any road PSD, by the
    /// quadrature of σ_F.
    pub(crate) fn even_moments_of_grid(
        &self,
        psd: &RoadPsd,
        v: f64,
        h_grid: &[C64],
    ) -> Result<[f64; 3], SpectralError> {
        check_speed(v)?;
        match psd {
            RoadPsd::Formula(road) => self.moments_from_grid::<3>(road, v, h_grid),
            RoadPsd::Tabulated(t) => {
                let l_op = self.model.params.l_op;
                let (lo, hi) = t.band();
                self.weighted_with::<3>(
                    |w| tabulated_S_df(t, l_op, v, w),
                    (lo * v, hi * v),
                    v,
                    h_grid,
                    even_powers::<3>,
                )
            }
        }
    }

    pub fn transfer_F(&self) -> &Transfer {
        &self.transfer_F
    }

    /// True when the fast pole–residue path is in use (false: dense fallback).
    pub fn is_modal(&self) -> bool {
        self.modal.is_some()
    }

    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    fn delays(&self, v: f64) -> [f64; NZETA] {
        Params {
            v,
            ..self.model.params
        }
        .delays()
    }

    /// h_F(iω_n) on the grid at speed v, eq. (62) with (54)–(57).
    pub fn h_F_grid(&self, v: f64) -> Vec<C64> {
        let theta = self.delays(v);
        let d_omega = self.omega[1] - self.omega[0];
        // e^{−iω_nθ_k} = (e^{−iΔωθ_k})^n; re-anchored exactly every 256 points so the
        // recurrence's rounding never accumulates beyond ~1e-14.
        let step: [C64; NZETA] = theta.map(|t| C64::from_polar(1.0, -d_omega * t));
        let mut phasor = [C64::new(1.0, 0.0); NZETA];
        self.g_F
            .iter()
            .enumerate()
            .map(|(n, g)| {
                if n % 256 == 0 {
                    phasor = theta.map(|t| C64::from_polar(1.0, -self.omega[n] * t));
                }
                let mut h = C64::new(0.0, 0.0);
                for k in 0..NZETA {
                    h += g[k] * phasor[k];
                    phasor[k] *= step[k];
                }
                h
            })
            .collect()
    }

    /// h_F(iω) at any ω for speed v.
    pub fn h_F(&self, omega: f64, v: f64) -> C64 {
        six_input(&self.transfer_F.eval(omega), omega, &self.delays(v))
    }

    /// σ_F of eq. (68) for road `road` at speed v.
    ///
    /// S_df vanishes outside the wavelength band and jumps at its edges, so the trapezoid rule
    /// runs over the band ∩ [0, ω_max] with the two edges as extra nodes: the grid's interior
    /// points come from the cached transfer, the edges are evaluated directly.
    pub fn sigma_F(&self, road: &Road, v: f64) -> Result<f64, SpectralError> {
        check_speed(v)?;
        let h_grid = self.h_F_grid(v);
        Ok(self.variance_from_grid(road, v, &h_grid)?.sqrt())
    }

    fn variance_from_grid(&self, road: &Road, v: f64, h_grid: &[C64]) -> Result<f64, SpectralError> {
        Ok(self.moments_from_grid::<1>(road, v, h_grid)?[0])
    }

    /// The even spectral moments m_0, m_2, …, m_{2(N−1)} of S_F, m_j = ∫ ω^j·S_F(ω) dω, by one
    /// trapezoid pass over the band ∩ [0, ω_max] with its edges as extra nodes (S_df jumps
    /// there): the grid's interior points come from the cached transfer, the edges are
    /// evaluated directly. m_0 = σ_F².
    pub(crate) fn moments_from_grid<const N: usize>(
        &self,
        road: &Road,
        v: f64,
        h_grid: &[C64],
    ) -> Result<[f64; N], SpectralError> {
        self.weighted_from_grid(road, v, h_grid, even_powers::<N>)
    }

    /// m_0, m_1, m_2, m_3, m_4 of S_F (every power of ω up to 4) in the band and quadrature of
    /// σ_F: m_0, m_2 and m_4 are bit for bit those of [`Self::moments`]. m_1 enters
    /// spectral fatigue (Dirlik, Tovo–Benasciutti: `fatigue::spectral`).
    pub fn moments_0_to_4(&self, road: &Road, v: f64, h_grid: &[C64]) -> Result<[f64; 5], SpectralError> {
        check_speed(v)?;
        self.weighted_from_grid(road, v, h_grid, |w| {
            let w2 = w * w;
            [1.0, w, w2, w2 * w, w2 * w2]
        })
    }

    /// ∫ weights(ω)·S_F(ω) dω for every weight at once, by the trapezoid rule of σ_F.
    fn weighted_from_grid<const N: usize>(
        &self,
        road: &Road,
        v: f64,
        h_grid: &[C64],
        weights: impl Fn(f64) -> [f64; N],
    ) -> Result<[f64; N], SpectralError> {
        let exc = Excitation {
            road: *road,
            l_op: self.model.params.l_op,
            v,
        };
        self.weighted_with::<N>(|omega| exc.S_df(omega), exc.omega_band(), v, h_grid, weights)
    }

    /// [`Self::weighted_from_grid`] for any S_df(ω) [m²·s/rad] that vanishes outside `band`
    /// [rad/s].
    fn weighted_with<const N: usize>(
        &self,
        s_df: impl Fn(f64) -> f64,
        band: (f64, f64),
        v: f64,
        h_grid: &[C64],
        weights: impl Fn(f64) -> [f64; N],
    ) -> Result<[f64; N], SpectralError> {
        let (band_lo, band_hi) = band;
        let lo = band_lo.max(0.0);
        let hi = band_hi.min(self.opts.omega_max());
        let mut m = [0.0; N];
        if lo >= hi {
            return Ok(m);
        }
        let s_F = |omega: f64, h: C64| h.norm_sqr() * s_df(omega);
        // Trapezoid of weight_j(ω)·S_F for every j at once.
        let mut add = |w0: f64, s0: f64, w1: f64, s1: f64| {
            let (p0, p1) = (weights(w0), weights(w1));
            for (j, mj) in m.iter_mut().enumerate() {
                *mj += 0.5 * (p0[j] * s0 + p1[j] * s1) * (w1 - w0);
            }
        };
        let (mut w_prev, mut s_prev) = (lo, s_F(lo, self.h_F(lo, v)));
        for (&w, &h) in self.omega.iter().zip(h_grid) {
            if w <= lo || w >= hi {
                continue;
            }
            let s = s_F(w, h);
            add(w_prev, s_prev, w, s);
            (w_prev, s_prev) = (w, s);
        }
        add(w_prev, s_prev, hi, s_F(hi, self.h_F(hi, v)));
        if m.iter().any(|x| !x.is_finite()) {
            return Err(SpectralError::Unbounded { output: "F".into() });
        }
        Ok(m)
    }

    /// The table of eq. (70) for every road × speed, roads outer, speeds inner.
    pub fn analyze(&self, roads: &[Road], speeds: &[f64]) -> Result<Vec<AnalysisRow>, SpectralError> {
        for &v in speeds {
            check_speed(v)?;
        }
        for road in roads {
            Params {
                road: *road,
                ..self.model.params
            }
            .validate()
            .map_err(ModelError::from)?;
        }
        let F_stat = self.model.statics.F_stat;
        let mut rows: Vec<AnalysisRow> = roads
            .iter()
            .flat_map(|road| {
                speeds.iter().map(move |&v| AnalysisRow {
                    road: *road,
                    v,
                    sigma_F: 0.0,
                    F_stat,
                })
            })
            .collect();
        // h_F depends on v only, and S_df is proportional to S_d0: per speed, one variance
        // with S_d0 = 1 serves every road of the same shape (Ω_0, w, band).
        for (iv, &v) in speeds.iter().enumerate() {
            let h_grid = self.h_F_grid(v);
            let mut done: Vec<(Road, f64)> = Vec::new();
            for (ir, road) in roads.iter().enumerate() {
                let unit = Road { S_d0: 1.0, ..*road };
                let var_unit = match done.iter().find(|(r, _)| *r == unit) {
                    Some(&(_, var)) => var,
                    None => {
                        let var = self.variance_from_grid(&unit, v, &h_grid)?;
                        done.push((unit, var));
                        var
                    }
                };
                rows[ir * speeds.len() + iv].sigma_F = (road.S_d0 * var_unit).sqrt();
            }
        }
        Ok(rows)
    }

    /// The series behind Figs. 9–11 at speed v: (ω, S_df(ω), |H_F(iω)|, S_F(ω)) per grid point.
    pub fn spectra(&self, road: &Road, v: f64) -> Result<Vec<[f64; 4]>, SpectralError> {
        check_speed(v)?;
        let exc = Excitation {
            road: *road,
            l_op: self.model.params.l_op,
            v,
        };
        Ok(self
            .omega
            .iter()
            .zip(self.h_F_grid(v))
            .map(|(&w, h)| {
                let s = exc.S_df(w);
                [w, s, h.norm(), h.norm_sqr() * s]
            })
            .collect())
    }
}

/// The footprint-filtered, speed-transformed S_df(ω) of a tabulated road, eqs. (64)–(66).
fn tabulated_S_df(t: &TabulatedPsd, l_op: f64, v: f64, omega: f64) -> f64 {
    let Omega = omega / v;
    let h = footprint_gain(Omega, l_op);
    h * h * t.S_d(Omega) / v
}

/// Any road PSD ([`RoadPsd`]): the formula road takes exactly the paths above.
impl Spectral {
    /// m_0, m_2, … of S_F for `psd` at speed v.
    pub(crate) fn moments_psd_grid<const N: usize>(
        &self,
        psd: &RoadPsd,
        v: f64,
    ) -> Result<[f64; N], SpectralError> {
        check_speed(v)?;
        let h_grid = self.h_F_grid(v);
        match psd {
            RoadPsd::Formula(road) => self.moments_from_grid::<N>(road, v, &h_grid),
            RoadPsd::Tabulated(t) => {
                let l_op = self.model.params.l_op;
                let (lo, hi) = t.band();
                self.weighted_with::<N>(
                    |w| tabulated_S_df(t, l_op, v, w),
                    (lo * v, hi * v),
                    v,
                    &h_grid,
                    even_powers::<N>,
                )
            }
        }
    }

    /// [`Self::moments_0_to_4`] for any road PSD: the formula road takes exactly that path.
    pub fn moments_0_to_4_psd(
        &self,
        psd: &RoadPsd,
        v: f64,
        h_grid: &[C64],
    ) -> Result<[f64; 5], SpectralError> {
        check_speed(v)?;
        match psd {
            RoadPsd::Formula(road) => self.moments_0_to_4(road, v, h_grid),
            RoadPsd::Tabulated(t) => {
                let l_op = self.model.params.l_op;
                let (lo, hi) = t.band();
                self.weighted_with::<5>(
                    |w| tabulated_S_df(t, l_op, v, w),
                    (lo * v, hi * v),
                    v,
                    h_grid,
                    |w| {
                        let w2 = w * w;
                        [1.0, w, w2, w2 * w, w2 * w2]
                    },
                )
            }
        }
    }

    /// σ_F of eq. (68) for any road PSD at speed v.
    pub fn sigma_F_psd(&self, psd: &RoadPsd, v: f64) -> Result<f64, SpectralError> {
        match psd {
            RoadPsd::Formula(road) => self.sigma_F(road, v),
            RoadPsd::Tabulated(_) => Ok(self.moments_psd_grid::<1>(psd, v)?[0].sqrt()),
        }
    }

    /// [`Self::spectra`] for any road PSD.
    pub fn spectra_psd(&self, psd: &RoadPsd, v: f64) -> Result<Vec<[f64; 4]>, SpectralError> {
        let t = match psd {
            RoadPsd::Formula(road) => return self.spectra(road, v),
            RoadPsd::Tabulated(t) => t,
        };
        check_speed(v)?;
        let l_op = self.model.params.l_op;
        Ok(self
            .omega
            .iter()
            .zip(self.h_F_grid(v))
            .map(|(&w, h)| {
                let s = tabulated_S_df(t, l_op, v, w);
                [w, s, h.norm(), h.norm_sqr() * s]
            })
            .collect())
    }
}

pub(super) fn check_speed(v: f64) -> Result<(), SpectralError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(SpectralError::Model(ModelError::Param(
            crate::model::ParamError::NotPositive { name: "v", value: v },
        )))
    }
}

/// Σ_k G_k·e^{−iωθ_k}.
pub fn six_input(g: &[C64; NZETA], omega: f64, theta: &[f64; NZETA]) -> C64 {
    g.iter()
        .zip(theta)
        .map(|(gk, t)| gk * C64::from_polar(1.0, -omega * t))
        .sum()
}

/// 1, ω², ω⁴, …: the weights of the even moments m_0, m_2, m_4, ….
fn even_powers<const N: usize>(w: f64) -> [f64; N] {
    let mut p = [1.0; N];
    for j in 1..N {
        p[j] = p[j - 1] * (w * w);
    }
    p
}
