//! Spectral fatigue from the one-sided force PSD S_F: the expected
//! Σ n·ΔF^k over a duration T, hence the DEL and the damage, by three methods that all start
//! from the spectral moments m_j = ∫ ω^j·S_F(ω) dω (ω in rad/s, the band and trapezoid rule of
//! σ_F, [`crate::spectral::Spectral::moments_0_to_4`]):
//!
//! - ν_0 = √(m2/m0)/2π (zero up-crossings per second), ν_p = √(m4/m2)/2π (peaks per second),
//!   α_1 = m1/√(m0·m2), α_2 = m2/√(m0·m4) = ν_0/ν_p, x_m = (m1/m0)·√(m2/m4);
//! - **narrow band** (Rayleigh ranges, one cycle per zero up-crossing; Miles 1954, Bendat 1964):
//!   E[ΔF^k] = (2√(2·m0))^k·Γ(1 + k/2), n = ν_0·T;
//! - **Dirlik** (1985): ranges from an exponential and two Rayleigh densities, one cycle per peak,
//!   with Z = ΔF/(2√m0),
//!   D1 = 2(x_m − α2²)/(1 + α2²), R = (α2 − x_m − D1²)/(1 − α2 − D1 + D1²),
//!   D2 = (1 − α2 − D1 + D1²)/(1 − R), D3 = 1 − D1 − D2, Q = 1.25(α2 − D3 − D2·R)/D1,
//!   p(Z) = D1/Q·e^{−Z/Q} + D2·Z/R²·e^{−Z²/2R²} + D3·Z·e^{−Z²/2},
//!   E[ΔF^k] = (2√m0)^k·[D1·Q^k·Γ(1 + k) + (√2)^k·Γ(1 + k/2)·(D2·|R|^k + D3)], n = ν_p·T;
//! - **Tovo–Benasciutti** (Benasciutti & Tovo 2005, the "improved" b weight of their eq. (26),
//!   not the α_0.75 variant): D_TB = [b + (1 − b)·α2^{k−1}]·D_NB with
//!   b = (α1 − α2)·[1.112·(1 + α1·α2 − (α1 + α2))·e^{2.11·α2} + (α1 − α2)] / (α2 − 1)²,
//!   clamped to [0, 1] (a convex combination of the narrow-band damage and the range-counting
//!   damage α2^{k−1}·D_NB, the bounds that rainflow lies between).
//!
//! DEL = (n·E[ΔF^k]/N_ref)^(1/k), damage D = n·E[ΔF^k]/C (S-N line N·ΔF^k = C).
#![allow(non_snake_case)]

use super::gamma::ln_gamma;
use super::{check_positive, FatigueError, SnOptions};
use crate::model::params::Road;
use crate::road::RoadPsd;
use crate::spectral::Spectral;
use std::f64::consts::PI;

/// m0, m1, m2, m4 of the one-sided S_F over ω [rad/s]: N², N²/s, N²/s², N²/s⁴.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FatigueMoments {
    pub m0: f64,
    pub m1: f64,
    pub m2: f64,
    pub m4: f64,
}

impl FatigueMoments {
    /// Zero up-crossings per second, ν_0 [Hz].
    pub fn nu_0(&self) -> f64 {
        (self.m2 / self.m0).sqrt() / (2.0 * PI)
    }
    /// Peaks per second, ν_p [Hz].
    pub fn nu_p(&self) -> f64 {
        (self.m4 / self.m2).sqrt() / (2.0 * PI)
    }
    pub fn alpha_1(&self) -> f64 {
        self.m1 / (self.m0 * self.m2).sqrt()
    }
    pub fn alpha_2(&self) -> f64 {
        self.m2 / (self.m0 * self.m4).sqrt()
    }
    /// Dirlik's mean frequency x_m = (m1/m0)·√(m2/m4).
    pub fn x_m(&self) -> f64 {
        self.m1 / self.m0 * (self.m2 / self.m4).sqrt()
    }
    /// True when there is nothing to count (no excitation in the band).
    pub fn is_zero(&self) -> bool {
        !(self.m0 > 0.0 && self.m2 > 0.0 && self.m4 > 0.0)
    }

    /// The moments of a band-limited white S_F = s0 on [w1, w2] rad/s (exact), for tests and
    /// examples.
    pub fn band(s0: f64, w1: f64, w2: f64) -> FatigueMoments {
        let m = |j: i32| s0 * (w2.powi(j + 1) - w1.powi(j + 1)) / (j + 1) as f64;
        FatigueMoments {
            m0: m(0),
            m1: m(1),
            m2: m(2),
            m4: m(4),
        }
    }
}

/// Dirlik's coefficients D1, D2, D3, Q, R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dirlik {
    pub d1: f64,
    pub d2: f64,
    pub d3: f64,
    pub q: f64,
    pub r: f64,
}

impl Dirlik {
    pub fn new(m: &FatigueMoments) -> Dirlik {
        let (a2, xm) = (m.alpha_2(), m.x_m());
        let d1 = 2.0 * (xm - a2 * a2) / (1.0 + a2 * a2);
        let r = (a2 - xm - d1 * d1) / (1.0 - a2 - d1 + d1 * d1);
        let d2 = (1.0 - a2 - d1 + d1 * d1) / (1.0 - r);
        let d3 = 1.0 - d1 - d2;
        let q = 1.25 * (a2 - d3 - d2 * r) / d1;
        Dirlik { d1, d2, d3, q, r }
    }

    /// The density of the normalized range Z = ΔF/(2√m0).
    pub fn pdf_z(&self, z: f64) -> f64 {
        let r2 = self.r * self.r;
        self.d1 / self.q * (-z / self.q).exp()
            + self.d2 * z / r2 * (-z * z / (2.0 * r2)).exp()
            + self.d3 * z * (-z * z / 2.0).exp()
    }

    /// E[Z^k] in closed form.
    pub fn moment_z(&self, k: f64) -> f64 {
        self.d1 * (k * self.q.ln() + ln_gamma(1.0 + k)).exp()
            + (0.5 * k * 2f64.ln() + ln_gamma(1.0 + 0.5 * k)).exp()
                * (self.d2 * self.r.abs().powf(k) + self.d3)
    }
}

/// Tovo–Benasciutti's weight b (2005), clamped to [0, 1].
pub fn tb_weight(m: &FatigueMoments) -> f64 {
    let (a1, a2) = (m.alpha_1(), m.alpha_2());
    let b = (a1 - a2) * (1.112 * (1.0 + a1 * a2 - (a1 + a2)) * (2.11 * a2).exp() + (a1 - a2))
        / ((a2 - 1.0) * (a2 - 1.0));
    if b.is_finite() {
        b.clamp(0.0, 1.0)
    } else {
        // α2 = 1 exactly: narrow band, where the weight does not matter (α2^{k−1} = 1).
        1.0
    }
}

/// Σ n·ΔF^k per second of each method, and the rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralDel {
    pub sn: SnOptions,
    pub duration: f64,
    pub nu_0: f64,
    pub nu_p: f64,
    /// Σ n·ΔF^k over the duration: narrow band, Dirlik, Tovo–Benasciutti.
    pub sum_nb: f64,
    pub sum_dirlik: f64,
    pub sum_tb: f64,
}

impl SpectralDel {
    /// The three methods for moments `m` over `duration` [s]. No excitation (m0 = 0): all 0.
    pub fn new(m: &FatigueMoments, sn: SnOptions, duration: f64) -> Result<SpectralDel, FatigueError> {
        sn.validate()?;
        check_positive("duration", duration)?;
        if m.is_zero() {
            return Ok(SpectralDel {
                sn,
                duration,
                nu_0: 0.0,
                nu_p: 0.0,
                sum_nb: 0.0,
                sum_dirlik: 0.0,
                sum_tb: 0.0,
            });
        }
        let k = sn.k;
        let (nu_0, nu_p) = (m.nu_0(), m.nu_p());
        // ln of (2√(2 m0))^k Γ(1 + k/2): the Rayleigh range moment.
        let ln_nb = k * (2.0 * (2.0 * m.m0).sqrt()).ln() + ln_gamma(1.0 + 0.5 * k);
        let sum_nb = (nu_0 * duration).ln() + ln_nb;
        let dirlik = Dirlik::new(m);
        let sum_dirlik = (nu_p * duration).ln() + k * (2.0 * m.m0.sqrt()).ln() + dirlik.moment_z(k).ln();
        let b = tb_weight(m);
        let sum_tb = sum_nb + (b + (1.0 - b) * m.alpha_2().powf(k - 1.0)).ln();
        let out = SpectralDel {
            sn,
            duration,
            nu_0,
            nu_p,
            sum_nb: sum_nb.exp(),
            sum_dirlik: sum_dirlik.exp(),
            sum_tb: sum_tb.exp(),
        };
        for (name, x) in [
            ("narrow band", out.sum_nb),
            ("Dirlik", out.sum_dirlik),
            ("Tovo-Benasciutti", out.sum_tb),
        ] {
            if !x.is_finite() {
                return Err(FatigueError::Invalid {
                    name: "k",
                    message: format!(
                        "{k}: the {name} sum of n*dF^k over {duration} s is {x} (out of the floating-point range; use a smaller k)"
                    ),
                });
            }
        }
        Ok(out)
    }

    pub fn del_nb(&self) -> f64 {
        self.sn.del(self.sum_nb)
    }
    pub fn del_dirlik(&self) -> f64 {
        self.sn.del(self.sum_dirlik)
    }
    pub fn del_tb(&self) -> f64 {
        self.sn.del(self.sum_tb)
    }
    /// Damage over the duration, [narrow band, Dirlik, Tovo–Benasciutti], for N·ΔF^k = C.
    pub fn damage(&self, c: f64) -> Result<[f64; 3], FatigueError> {
        check_positive("C", c)?;
        Ok([self.sum_nb / c, self.sum_dirlik / c, self.sum_tb / c])
    }
}

/// Options of a spectral fatigue table (`kingpin fatigue`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FatigueOptions {
    pub sn: SnOptions,
    /// Duration T [s] the cycle counts refer to (default 3600 s).
    pub duration: f64,
    /// C of N·ΔF^k = C; Some adds the damage columns.
    pub c: Option<f64>,
}

/// Default duration of the DEL: one hour.
pub const DEFAULT_DURATION: f64 = 3600.0;

impl Default for FatigueOptions {
    fn default() -> Self {
        FatigueOptions {
            sn: SnOptions::default(),
            duration: DEFAULT_DURATION,
            c: None,
        }
    }
}

impl FatigueOptions {
    pub fn validate(&self) -> Result<(), FatigueError> {
        self.sn.validate()?;
        check_positive("duration", self.duration)?;
        if let Some(c) = self.c {
            check_positive("C", c)?;
        }
        Ok(())
    }
}

/// The CSV header of `kingpin fatigue --csv`, exactly.
pub const HEADER: &str = "road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb";
/// The columns `--C` appends.
pub const HEADER_DAMAGE: &str = ",D_nb,D_dirlik,D_tb";

/// One row of the spectral fatigue table.
#[derive(Debug, Clone, PartialEq)]
pub struct FatigueRow {
    /// The road's label as given (e.g. the ISO class letter).
    pub road: String,
    pub v: f64,
    pub moments: FatigueMoments,
    pub del: SpectralDel,
    /// Damage [narrow band, Dirlik, TB] over the duration, when C was given.
    pub damage: Option<[f64; 3]>,
}

impl FatigueRow {
    /// The header for these options (with the damage columns when C is given).
    pub fn header(opts: &FatigueOptions) -> String {
        match opts.c {
            Some(_) => format!("{HEADER}{HEADER_DAMAGE}"),
            None => HEADER.to_string(),
        }
    }

    /// The numbers of the row after the road, in the order of [`HEADER`] (and
    /// [`HEADER_DAMAGE`] when the damage is computed).
    pub fn values(&self) -> Vec<f64> {
        let d = &self.del;
        let mut numbers = vec![
            self.v,
            d.sn.k,
            d.sn.n_ref,
            d.duration,
            d.nu_p,
            d.del_nb(),
            d.del_dirlik(),
            d.del_tb(),
        ];
        numbers.extend(self.damage.into_iter().flatten());
        numbers
    }

    /// One CSV row (shortest round-trip numbers, [`csv_number`]).
    pub fn csv_row(&self) -> String {
        let mut s = self.road.clone();
        for x in self.values() {
            s.push(',');
            s.push_str(&csv_number(x));
        }
        s
    }
}

/// A number as a CSV field in the shortest text that reads back to the same double: plain
/// digits from 1e-4 to 1e16 (`20`, `23912.227370502154`), scientific notation outside
/// (`2.7993048277122085e-12`), never a run of zeros such as `0.0000000000027993`.
pub fn csv_number(x: f64) -> String {
    let s = format!("{x:?}");
    match s.strip_suffix(".0") {
        Some(whole) => whole.to_string(),
        None => s,
    }
}

impl Spectral {
    /// m0, m1, m2, m4 of S_F for `road` at v (the band and quadrature of σ_F).
    pub fn fatigue_moments(&self, road: &Road, v: f64) -> Result<FatigueMoments, FatigueError> {
        let [m0, m1, m2, _, m4] = self.moments_0_to_4(road, v, &self.h_F_grid(v))?;
        Ok(FatigueMoments { m0, m1, m2, m4 })
    }
}

/// The spectral fatigue table for every road × speed (roads outer, speeds inner), one
/// transfer evaluation per speed (S_F ∝ S_d0, so roads of one shape share it).
pub fn fatigue_table(
    spectral: &Spectral,
    roads: &[(String, Road)],
    speeds: &[f64],
    opts: &FatigueOptions,
) -> Result<Vec<FatigueRow>, FatigueError> {
    let roads: Vec<(String, RoadPsd)> = roads
        .iter()
        .map(|(label, road)| (label.clone(), RoadPsd::Formula(*road)))
        .collect();
    fatigue_table_psd(spectral, &roads, speeds, opts)
}

/// [`fatigue_table`] for any road PSD: formula roads as there, a tabulated one (a measured
/// profile's estimate) through the same quadrature.
pub fn fatigue_table_psd(
    spectral: &Spectral,
    roads: &[(String, RoadPsd)],
    speeds: &[f64],
    opts: &FatigueOptions,
) -> Result<Vec<FatigueRow>, FatigueError> {
    opts.validate()?;
    for &v in speeds {
        check_positive("v", v)?;
    }
    let mut rows: Vec<Option<FatigueRow>> = vec![None; roads.len() * speeds.len()];
    for (iv, &v) in speeds.iter().enumerate() {
        let h = spectral.h_F_grid(v);
        let mut done: Vec<(Road, [f64; 5])> = Vec::new();
        for (ir, (label, psd)) in roads.iter().enumerate() {
            let (s, mu) = match psd {
                RoadPsd::Formula(road) => {
                    let unit = Road { S_d0: 1.0, ..*road };
                    let mu = match done.iter().find(|(r, _)| *r == unit) {
                        Some(&(_, m)) => m,
                        None => {
                            let m = spectral.moments_0_to_4(&unit, v, &h)?;
                            done.push((unit, m));
                            m
                        }
                    };
                    (road.S_d0, mu)
                }
                tabulated => (1.0, spectral.moments_0_to_4_psd(tabulated, v, &h)?),
            };
            let moments = FatigueMoments {
                m0: s * mu[0],
                m1: s * mu[1],
                m2: s * mu[2],
                m4: s * mu[4],
            };
            let del = SpectralDel::new(&moments, opts.sn, opts.duration)?;
            let damage = opts.c.map(|c| del.damage(c)).transpose()?;
            rows[ir * speeds.len() + iv] = Some(FatigueRow {
                road: label.clone(),
                v,
                moments,
                del,
                damage,
            });
        }
    }
    Ok(rows.into_iter().map(|r| r.expect("every row filled")).collect())
}

/// Writes the header and the rows of [`fatigue_table`].
pub fn write_csv(
    mut w: impl std::io::Write,
    rows: &[FatigueRow],
    opts: &FatigueOptions,
) -> Result<(), FatigueError> {
    let io = |e: std::io::Error| FatigueError::Io(e.to_string());
    writeln!(w, "{}", FatigueRow::header(opts)).map_err(io)?;
    for r in rows {
        writeln!(w, "{}", r.csv_row()).map_err(io)?;
    }
    w.flush().map_err(io)
}
