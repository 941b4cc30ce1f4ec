//! A measured profile through the time-domain model (`kingpin drive`, docs/roads.md).
//!
//! - The profile's least-squares line is removed first (a grade, a survey height; unless
//!   [`DriveOptions::keep_trend`]), and a profile whose spacing cannot resolve the vehicle's
//!   band is refused by the rule of `kingpin road` ([`profile::fit_bins`] with the default
//!   segment). [`DriveOptions::band`] band-limits it (mission's time-domain column).
//! - The footprint filter of eqs. (64)–(65) in the space domain: the tire sees the mean of the
//!   profile over [x − l_op, x + l_op], computed exactly for the linearly interpolated profile
//!   from its running integral (|H_op(Ω)| = |sin(Ωl_op)/(Ωl_op)| is this moving average).
//! - The run starts at t = 0 with axle 1 at x_s = x_first + l_op and the vehicle at rest in
//!   static equilibrium on a flat road at 0, the profile's level there: the road is
//!   z_f(x) − z_f(x_s), so an absolute elevation (an OpenCRG `reference_line_start_z`, a
//!   survey height) does not enter. It is ramped in by a raised cosine over its first
//!   [`RAMP_LENGTH`] = 10 m: ζ(x) = c(x)·(z_f(x) − z_f(x_s)), c = ½(1 − cos(π(x − x_s)/10 m))
//!   on [x_s, x_s + 10 m], 1 beyond, 0 before (where the axles behind axle 1 start).
//! - Axle k sees ζ(x_s + v·t − a_k), a_k = `Params::axle_offsets()` (eqs. 26–30 as lengths).
//! - [`crate::sim::Simulator`] follows that road itself ([`RoadSource::Generated`], as the FMU's
//!   road_source 3): each output step dt is split into equal substeps of at most
//!   1/(50·f_top), f_top = max(f_max, 20 Hz) ([`DriveOptions::new`]), each a chord of ζ, so dt only chooses where
//!   F is written, not how finely the road is followed. The run ends when axle 1 reaches
//!   x_last − l_op.
#![allow(non_snake_case)]

use crate::model::{Model, Nonlinear, Params, F_INDEX, NZETA};
use crate::road::profile::{self, LongitudinalProfile};
use crate::road::RoadSignal;
use crate::sim::{RoadSource, Simulator};
use num_complex::Complex;
use std::f64::consts::PI;

/// Length of the raised-cosine ramp at the start of the profile [m].
pub const RAMP_LENGTH: f64 = 10.0;

/// Columns of a drive row: t, zeta_1..zeta_6, F, F_total.
pub const COLUMNS: [&str; 9] = [
    "t", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6", "F", "F_total",
];

/// How a profile is driven.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveOptions {
    /// Output step [s]: a row every dt.
    pub dt: f64,
    /// The highest frequency of the road that matters [Hz]: the road is followed in substeps
    /// of at most 1/(50·f_top) ([`crate::sim::SUBSTEPS_PER_CYCLE`]).
    pub f_top: f64,
    /// Drive the profile as measured, its least-squares line (grade) included.
    pub keep_trend: bool,
    /// Band-limit the (detrended) profile to Ω ∈ band [rad/m] before driving it
    /// ([`band_limited`]).
    pub band: Option<(f64, f64)>,
}

/// The lowest f_top of a drive [Hz]: a profile is not band-limited to the vehicle's f_max, and
/// the chord error of F grows as (2π·f_n·δ)² with the wheel-hop modes f_n ≈ 11–12.3 Hz
/// (docs/roads.md: 0.16 % of σ_F at δ = 1 ms, 0.6 % at 2 ms, 2.4 % at 4 ms), so a smaller
/// analysis band must not coarsen the substeps beyond those of the default band (1 ms).
pub const MIN_TOP_FREQUENCY: f64 = 20.0;

impl DriveOptions {
    /// A row every dt, substeps for f_top = max(f_max, [`MIN_TOP_FREQUENCY`]), the trend
    /// removed, no band limit.
    pub fn new(dt: f64, f_max: f64) -> DriveOptions {
        DriveOptions {
            dt,
            f_top: f_max.max(MIN_TOP_FREQUENCY),
            keep_trend: false,
            band: None,
        }
    }
}

/// The footprint-filtered, ramped profile ζ(x) of [`drive`].
#[derive(Debug, Clone)]
pub struct FilteredProfile {
    p: LongitudinalProfile,
    /// I[i] = ∫ z dx from x0 to x_i (trapezoid, exact for the linear interpolant).
    integral: Vec<f64>,
    l_op: f64,
    pub x_start: f64,
    /// z_f(x_start): the road is taken relative to its level where the vehicle starts.
    pub level: f64,
}

impl FilteredProfile {
    pub fn new(p: LongitudinalProfile, l_op: f64) -> FilteredProfile {
        let mut integral = Vec::with_capacity(p.z.len());
        let mut acc = 0.0;
        integral.push(0.0);
        for w in p.z.windows(2) {
            acc += 0.5 * (w[0] + w[1]) * p.dx;
            integral.push(acc);
        }
        let x_start = p.x0 + l_op;
        let mut f = FilteredProfile {
            p,
            integral,
            l_op,
            x_start,
            level: 0.0,
        };
        f.level = f.filtered(f.x_start);
        f
    }

    /// Position → (segment index, fraction), clamped to the profile.
    fn locate(&self, x: f64) -> (usize, f64) {
        let n = self.p.z.len();
        let u = ((x - self.p.x0) / self.p.dx).clamp(0.0, (n - 1) as f64);
        let i = (u.floor() as usize).min(n - 2);
        (i, u - i as f64)
    }

    /// The linear interpolant of z at x.
    fn z(&self, x: f64) -> f64 {
        let (i, t) = self.locate(x);
        self.p.z[i] + t * (self.p.z[i + 1] - self.p.z[i])
    }

    /// ∫ z from x0 to x of the linear interpolant.
    fn integral_at(&self, x: f64) -> f64 {
        let (i, t) = self.locate(x);
        let (z0, z1) = (self.p.z[i], self.p.z[i + 1]);
        self.integral[i] + self.p.dx * t * (z0 + 0.5 * t * (z1 - z0))
    }

    /// z_f(x): the mean of z over [x − l_op, x + l_op] (z itself for l_op = 0).
    pub fn filtered(&self, x: f64) -> f64 {
        if self.l_op == 0.0 {
            return self.z(x);
        }
        (self.integral_at(x + self.l_op) - self.integral_at(x - self.l_op)) / (2.0 * self.l_op)
    }

    /// dz_f/dx: (z(x + l_op) − z(x − l_op))/(2 l_op), or the segment's slope for l_op = 0.
    fn filtered_slope(&self, x: f64) -> f64 {
        if self.l_op == 0.0 {
            let (i, _) = self.locate(x);
            return (self.p.z[i + 1] - self.p.z[i]) / self.p.dx;
        }
        (self.z(x + self.l_op) - self.z(x - self.l_op)) / (2.0 * self.l_op)
    }

    /// The ramp c(x) from x_start and its derivative dc/dx.
    fn ramp(&self, x: f64) -> (f64, f64) {
        let s = x - self.x_start;
        if s <= 0.0 {
            (0.0, 0.0)
        } else if s >= RAMP_LENGTH {
            (1.0, 0.0)
        } else {
            let a = PI * s / RAMP_LENGTH;
            (0.5 * (1.0 - a.cos()), 0.5 * PI / RAMP_LENGTH * a.sin())
        }
    }

    /// ζ(x) = c(x)·(z_f(x) − z_f(x_start)) with the raised-cosine ramp c from x_start.
    pub fn zeta(&self, x: f64) -> f64 {
        let (c, _) = self.ramp(x);
        if c == 0.0 {
            return 0.0;
        }
        c * (self.filtered(x) - self.level)
    }

    /// dζ/dx.
    pub fn zeta_slope(&self, x: f64) -> f64 {
        let (c, dc) = self.ramp(x);
        if c == 0.0 {
            return 0.0;
        }
        dc * (self.filtered(x) - self.level) + c * self.filtered_slope(x)
    }
}

/// The six axles' road as the integrator samples it: ζ(x_s + v·t − a_k).
struct AxleRoad {
    f: FilteredProfile,
    v: f64,
    a: [f64; NZETA],
    f_top: f64,
}

impl RoadSignal for AxleRoad {
    fn sample(&self, axle: usize, t: f64) -> (f64, f64) {
        let x = self.f.x_start + self.v * t - self.a[axle];
        (self.f.zeta(x), self.v * self.f.zeta_slope(x))
    }

    fn top_frequency(&self) -> Option<f64> {
        Some(self.f_top)
    }
}

/// The profile band-limited to Ω ∈ band [rad/m] by an ideal filter: the Fourier lines of its
/// even extension z_0 … z_{n−1}, z_{n−2} … z_1 outside the band are set to 0. The even
/// extension is continuous where a periodic one would jump from z_{n−1} to z_0, so the ends
/// do not ring.
pub fn band_limited(p: &LongitudinalProfile, band: (f64, f64)) -> LongitudinalProfile {
    let n = p.z.len();
    if n < 2 {
        return p.clone();
    }
    let m = 2 * (n - 1);
    let mut buf: Vec<Complex<f64>> =
        p.z.iter()
            .chain(p.z[1..n - 1].iter().rev())
            .map(|&z| Complex::new(z, 0.0))
            .collect();
    let mut planner = rustfft::FftPlanner::<f64>::new();
    planner.plan_fft_forward(m).process(&mut buf);
    for (k, c) in buf.iter_mut().enumerate() {
        let omega = 2.0 * PI * k.min(m - k) as f64 / (m as f64 * p.dx);
        if !(band.0..=band.1).contains(&omega) {
            *c = Complex::new(0.0, 0.0);
        }
    }
    planner.plan_fft_inverse(m).process(&mut buf);
    LongitudinalProfile {
        x0: p.x0,
        dx: p.dx,
        z: buf[..n].iter().map(|c| c.re / m as f64).collect(),
    }
}

/// The drive: one row per time step.
#[derive(Debug, Clone)]
pub struct ProfileDrive {
    pub dt: f64,
    pub v: f64,
    pub F_stat: f64,
    pub rows: Vec<[f64; 9]>,
}

/// Runs the profile at speed v [m/s] (see the module documentation). Err names the offending
/// quantity (`v`, `dt`, `f_top`, the profile's length or spacing) or the model's error.
pub fn drive(
    profile: &LongitudinalProfile,
    params: &Params,
    v: f64,
    opts: &DriveOptions,
) -> Result<ProfileDrive, String> {
    drive_nonlinear(profile, params, &Nonlinear::default(), v, opts)
}

/// The profile as driven: detrended unless `keep_trend`, band-limited with `band`.
fn prepared(profile: &LongitudinalProfile, opts: &DriveOptions) -> LongitudinalProfile {
    let p = if opts.keep_trend {
        profile.clone()
    } else {
        profile.without_trend()
    };
    match opts.band {
        Some(band) => band_limited(&p, band),
        None => p,
    }
}

/// As [`drive`], with the nonlinear options (docs/nonlinear.md): the same
/// integrator as the FMU and `kingpin simulate`; all options off is exactly [`drive`].
/// Refuses a profile whose spacing cannot resolve the vehicle's band, by the rule of `kingpin
/// road` ([`profile::fit_bins`] at the default segment): a profile in the wrong units would
/// otherwise be driven into a huge, meaningless file.
pub fn check_band(profile: &LongitudinalProfile, params: &Params) -> Result<(), String> {
    let nperseg = profile::default_segment(profile.z.len());
    profile::fit_bins(nperseg, profile.dx, params.road.omega_band())
        .map_err(|e| {
            format!(
                "its spacing dx = {} m cannot resolve the vehicle's band (the rule of `kingpin road`): {e} \
             (is x in metres?)",
                profile.dx
            )
        })
        .map(|_| ())
}

pub fn drive_nonlinear(
    profile: &LongitudinalProfile,
    params: &Params,
    nl: &Nonlinear,
    v: f64,
    opts: &DriveOptions,
) -> Result<ProfileDrive, String> {
    let dt = opts.dt;
    if !(v.is_finite() && v > 0.0) {
        return Err(format!("v = {v}: must be a speed > 0 in m/s"));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!("dt = {dt}: must be a time step > 0 in s"));
    }
    if !(opts.f_top.is_finite() && opts.f_top > 0.0) {
        return Err(format!("f_top = {}: must be a frequency > 0 in Hz", opts.f_top));
    }
    let params = Params { v, ..*params };
    check_band(profile, &params)?;
    let model = Model::new(&params).map_err(|e| e.to_string())?;
    let a = params.axle_offsets();
    let x_end = profile.x0 + profile.length() - params.l_op;
    let needed = 2.0 * params.l_op + a[NZETA - 1] + RAMP_LENGTH;
    if profile.length() <= needed {
        return Err(format!(
            "the profile is {} m long; a drive needs more than 2 l_op + a_6 + {RAMP_LENGTH} m ramp = {needed} m",
            profile.length()
        ));
    }
    let f = FilteredProfile::new(prepared(profile, opts), params.l_op);
    let t_end = (x_end - f.x_start) / v;
    let n = (t_end / dt * (1.0 + 1e-12)).floor() as usize + 1;
    if n > 1 << 28 {
        return Err(format!("dt = {dt}: {n} rows over {t_end} s: too many"));
    }
    let road = AxleRoad {
        f,
        v,
        a,
        f_top: opts.f_top,
    };
    let mut sim = Simulator::new_nonlinear(&model, RoadSource::Generated, Some(Box::new(road)), 0.0, nl)
        .map_err(|e| e.to_string())?;
    let F_stat = model.statics.F_stat;
    let mut rows = Vec::with_capacity(n);
    for j in 0..n {
        let t = j as f64 * dt;
        let F = sim.output(F_INDEX);
        if !F.is_finite() {
            return Err(format!("F is not finite at t = {t} s"));
        }
        let mut row = [0.0; 9];
        row[0] = t;
        row[1..7].copy_from_slice(&sim.applied_road());
        row[7] = F;
        row[8] = F_stat + F;
        rows.push(row);
        if j + 1 < n {
            sim.do_step(dt).map_err(|e| e.to_string())?;
        }
    }
    Ok(ProfileDrive { dt, v, F_stat, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// cos(π·j·i/(n − 1)) is line j of the even extension (Ω_j = π·j/((n − 1)·dx)): the lines
    /// inside the band stay as they were, the others go, to rounding.
    #[test]
    fn band_limited_keeps_the_lines_inside_the_band_and_only_those() {
        let (n, dx) = (1001, 0.05);
        let line = |j: f64, i: usize| (PI * j * i as f64 / (n - 1) as f64).cos();
        let omega = |j: f64| PI * j / ((n - 1) as f64 * dx);
        let (inside, outside) = (
            [(7.0, 0.01), (40.0, 2e-3)],
            [(0.0, 0.5), (2.0, 0.05), (300.0, 1e-3)],
        );
        let z: Vec<f64> = (0..n)
            .map(|i| inside.iter().chain(&outside).map(|&(j, a)| a * line(j, i)).sum())
            .collect();
        let p = LongitudinalProfile { x0: 3.0, dx, z };
        let band = (omega(5.0), omega(100.0));
        let f = band_limited(&p, band);
        assert_eq!((f.x0, f.dx, f.z.len()), (3.0, dx, n));
        for (i, &zi) in f.z.iter().enumerate() {
            let want: f64 = inside.iter().map(|&(j, a)| a * line(j, i)).sum();
            assert!((zi - want).abs() < 1e-14, "i {i}: {zi} against {want}");
        }
    }

    /// The least-squares line goes: a line becomes 0, and a line plus a cosine the cosine
    /// less its own (small) least-squares line.
    #[test]
    fn without_trend_removes_the_least_squares_line() {
        let p = LongitudinalProfile {
            x0: 0.0,
            dx: 0.1,
            z: (0..500).map(|i| 300.0 + 0.03 * i as f64 * 0.1).collect(),
        };
        assert!(p.without_trend().z.iter().all(|z| z.abs() < 1e-12));
        let q = LongitudinalProfile {
            z: p.z
                .iter()
                .enumerate()
                .map(|(i, z)| z + (0.7 * i as f64).cos())
                .collect(),
            ..p
        };
        let d = q.without_trend();
        let cosine: Vec<f64> = (0..500).map(|i| (0.7 * i as f64).cos()).collect();
        let (mc, sc) = profile::linear_trend(&cosine);
        for (i, (z, c)) in d.z.iter().zip(&cosine).enumerate() {
            let want = c - mc - sc * (i as f64 - 249.5);
            assert!((z - want).abs() < 1e-11, "i {i}: {z} against {want}");
        }
    }
}
