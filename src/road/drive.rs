//! A measured profile through the time-domain model (`kingpin drive`, docs/roads.md).
//!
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
//! - [`crate::sim::Simulator`] with [`RoadSource::SixInputs`] and a first-order hold: at each
//!   t_n the six heights and the chord slopes (ζ(t_{n+1}) − ζ(t_n))/dt; the run ends when axle 1
//!   reaches x_last − l_op.
#![allow(non_snake_case)]

use super::profile::Profile;
use crate::model::{Model, Nonlinear, Params, F_INDEX, NZETA};
use crate::sim::{RoadSource, Simulator};

/// Length of the raised-cosine ramp at the start of the profile [m].
pub const RAMP_LENGTH: f64 = 10.0;

/// Columns of a drive row: t, zeta_1..zeta_6, F, F_total.
pub const COLUMNS: [&str; 9] = [
    "t", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6", "F", "F_total",
];

/// The footprint-filtered, ramped profile ζ(x) of [`drive`].
#[derive(Debug, Clone)]
pub struct FilteredProfile<'a> {
    p: &'a Profile,
    /// I[i] = ∫ z dx from x0 to x_i (trapezoid, exact for the linear interpolant).
    integral: Vec<f64>,
    l_op: f64,
    pub x_start: f64,
    /// z_f(x_start): the road is taken relative to its level where the vehicle starts.
    pub level: f64,
}

impl<'a> FilteredProfile<'a> {
    pub fn new(p: &'a Profile, l_op: f64) -> FilteredProfile<'a> {
        let mut integral = Vec::with_capacity(p.z.len());
        let mut acc = 0.0;
        integral.push(0.0);
        for w in p.z.windows(2) {
            acc += 0.5 * (w[0] + w[1]) * p.dx;
            integral.push(acc);
        }
        let mut f = FilteredProfile {
            p,
            integral,
            l_op,
            x_start: p.x0 + l_op,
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

    /// ζ(x) = c(x)·(z_f(x) − z_f(x_start)) with the raised-cosine ramp c from x_start.
    pub fn zeta(&self, x: f64) -> f64 {
        let s = x - self.x_start;
        if s <= 0.0 {
            return 0.0;
        }
        let c = if s >= RAMP_LENGTH {
            1.0
        } else {
            0.5 * (1.0 - (std::f64::consts::PI * s / RAMP_LENGTH).cos())
        };
        c * (self.filtered(x) - self.level)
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

/// Runs the profile at speed v [m/s] with time step dt [s] (see the module documentation).
/// Err names the offending quantity (`v`, `dt`, the profile's length) or the model's error.
pub fn drive(profile: &Profile, params: &Params, v: f64, dt: f64) -> Result<ProfileDrive, String> {
    drive_nonlinear(profile, params, &Nonlinear::default(), v, dt)
}

/// As [`drive`], with the nonlinear options of issue 12 (docs/nonlinear.md): the same
/// integrator as the FMU and `kingpin simulate`; all options off is exactly [`drive`].
pub fn drive_nonlinear(
    profile: &Profile,
    params: &Params,
    nl: &Nonlinear,
    v: f64,
    dt: f64,
) -> Result<ProfileDrive, String> {
    if !(v.is_finite() && v > 0.0) {
        return Err(format!("v = {v}: must be a speed > 0 in m/s"));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!("dt = {dt}: must be a time step > 0 in s"));
    }
    let params = Params { v, ..*params };
    let model = Model::new(&params).map_err(|e| e.to_string())?;
    let a = params.axle_offsets();
    let f = FilteredProfile::new(profile, params.l_op);
    let x_end = profile.x0 + profile.length() - params.l_op;
    let needed = 2.0 * params.l_op + a[NZETA - 1] + RAMP_LENGTH;
    if profile.length() <= needed {
        return Err(format!(
            "the profile is {} m long; a drive needs more than 2 l_op + a_6 + {RAMP_LENGTH} m ramp = {needed} m",
            profile.length()
        ));
    }
    let t_end = (x_end - f.x_start) / v;
    let n = (t_end / dt * (1.0 + 1e-12)).floor() as usize + 1;
    if n > 1 << 28 {
        return Err(format!("dt = {dt}: {n} rows over {t_end} s: too many"));
    }
    let zeta_at = |t: f64| -> [f64; NZETA] { std::array::from_fn(|k| f.zeta(f.x_start + v * t - a[k])) };
    let mut sim =
        Simulator::new_nonlinear(&model, RoadSource::SixInputs, None, 0.0, nl).map_err(|e| e.to_string())?;
    let F_stat = model.statics.F_stat;
    let mut rows = Vec::with_capacity(n);
    let mut z_now = zeta_at(0.0);
    let mut slope = [0.0; NZETA];
    for j in 0..n {
        let t = j as f64 * dt;
        sim.set_inputs(&z_now).map_err(|e| e.to_string())?;
        let z_next = if j + 1 < n {
            Some(zeta_at((j + 1) as f64 * dt))
        } else {
            None
        };
        if let Some(zn) = &z_next {
            slope = std::array::from_fn(|k| (zn[k] - z_now[k]) / dt);
        }
        sim.set_input_derivatives(&slope).map_err(|e| e.to_string())?;
        let F = sim.output(F_INDEX);
        let mut row = [0.0; 9];
        row[0] = t;
        row[1..7].copy_from_slice(&z_now);
        row[7] = F;
        row[8] = F_stat + F;
        if !F.is_finite() {
            return Err(format!("F is not finite at t = {t} s"));
        }
        rows.push(row);
        if let Some(zn) = z_next {
            sim.do_step(dt).map_err(|e| e.to_string())?;
            z_now = zn;
        }
    }
    Ok(ProfileDrive { dt, v, F_stat, rows })
}
