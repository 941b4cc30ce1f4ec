//! The virtual 6-poster rig (`kingpin rig`, docs/rig.md): the vehicle stands with its six
//! axles on six servo-hydraulic posters; a drive (the commanded poster displacements) goes
//! through each poster's dynamics, and the posters' actual displacement and velocity are the
//! road ζ_k, ζ̇_k of the model.
//!
//! - **The poster** ([`Actuator`]): ÿ + 2ζω₀ẏ + ω₀²y = ω₀²u, ω₀ = 2π·f0 (unit DC gain; default
//!   f0 = 15 Hz, ζ = 0.7). u is the command, linear between the drive's samples (a first-order
//!   hold, as the FMU's input derivatives and scipy's `lsim`). Its state (y, ẏ) is propagated
//!   exactly: for u = u₀ + m·s the particular solution is x_p(s) = (u₀ + m·s − 2ζm/ω₀, m), and
//!   x(τ) = x_p(τ) + e^{Aτ}(x(0) − x_p(0)) with e^{Aτ} of the 2×2 companion matrix in closed
//!   form ([`Actuator::transition`]: cos/sin, cosh/sinh or their series near ζ = 1). No
//!   discretization error, at any time τ inside a drive step.
//! - **The coupling**: the posters are the road signal of [`RoadSource::Generated`]
//!   (road_source 3): the integrator samples (y_k, ẏ_k) at substeps of at most
//!   1/(50·f_top), f_top = max(f_max, 20 Hz, f0), and holds each substep's chord, exactly as
//!   it follows a generated road or a profile (`drive.rs`, docs/sim.md); the vehicle's step is
//!   the exact FOH step of (A, B), the nonlinear step with the vehicle's `[nonlinear]` options.
//!   With [`PosterDynamics::Ideal`] the posters follow the command exactly (the drive's
//!   piecewise-linear ζ is then applied as `kingpin drive` applies its chords).
//! - **The drive**: six channels, poster k commanded by channel k; or one channel with the
//!   axle delays of road_source 2, poster k commanded by u_1(t − θ_k), θ_k = a_k / v
//!   (eqs. 26–30), flat at u_1(0) before the start (as `sim/delay.rs`), here as the exact
//!   linear interpolant of the drive's samples.
//! - **Start**: at t = 0 the posters are at rest at the drive's first values and the vehicle at
//!   rest in static equilibrium on them; F is the dynamic part (F_total = F_stat + F), as in
//!   `kingpin simulate` and `kingpin drive`. Row j is at t_j = j·dt of the drive; the run has
//!   as many rows as the drive, each poster holding its last command after the drive ends.
#![allow(non_snake_case)]

use crate::model::{Model, Nonlinear, Params, F_INDEX, NZETA};
use crate::road::RoadSignal;
use crate::sim::{RoadSource, Simulator, SUBSTEPS_PER_CYCLE};
use crate::C64;
use std::f64::consts::PI;
use std::sync::Arc;

/// The lowest f_top of the substeps [Hz], as `drive::MIN_TOP_FREQUENCY`.
pub const MIN_TOP_FREQUENCY: f64 = crate::drive::MIN_TOP_FREQUENCY;

/// The most substeps of a run (some 20 minutes of computing): a stiffer poster or a longer
/// drive is refused before it starts.
pub const MAX_SUBSTEPS: f64 = 1e9;

/// A servo-hydraulic poster: second order with unit DC gain, natural frequency f0 [Hz] and
/// damping ratio zeta.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    pub f0: f64,
    pub zeta: f64,
}

impl Default for Actuator {
    fn default() -> Self {
        Actuator::DEFAULT
    }
}

impl Actuator {
    /// f0 = 15 Hz, ζ = 0.7.
    pub const DEFAULT: Actuator = Actuator { f0: 15.0, zeta: 0.7 };

    /// Checks f0 and ζ: the error names the one that is not a finite number > 0.
    pub fn new(f0: f64, zeta: f64) -> Result<Actuator, String> {
        if !(f0.is_finite() && f0 > 0.0) {
            return Err(format!("f0 = {f0}: must be a natural frequency > 0 in Hz"));
        }
        if !(zeta.is_finite() && zeta > 0.0) {
            return Err(format!("zeta = {zeta}: must be a damping ratio > 0"));
        }
        // ω₀ must stay finite with room for ω₀² (the input gain).
        if f0 > 1e12 {
            return Err(format!("f0 = {f0}: above 1e12 Hz (use the ideal poster)"));
        }
        if zeta > 1e6 {
            return Err(format!("zeta = {zeta}: above 1e6"));
        }
        Ok(Actuator { f0, zeta })
    }

    /// ω₀ = 2π·f0 [rad/s].
    pub fn omega(&self) -> f64 {
        2.0 * PI * self.f0
    }

    /// The frequency response y/u at f [Hz]: ω₀² / (ω₀² − ω² + 2iζω₀ω).
    pub fn response(&self, f: f64) -> C64 {
        let (w0, w) = (self.omega(), 2.0 * PI * f);
        C64::new(w0 * w0, 0.0) / C64::new(w0 * w0 - w * w, 2.0 * self.zeta * w0 * w)
    }

    /// e^{Aτ} of A = [[0, 1], [−ω₀², −2ζω₀]], τ ≥ 0, in closed form: with s = −ζω₀ and
    /// d² = ω₀²(ζ² − 1), e^{Aτ} = e^{sτ}·[c·I + S·(A − sI)], c = cosh(dτ), S = sinh(dτ)/d
    /// (cos and sin/|d| for d² < 0; their Taylor series for |d²τ²| < 0.01, which also covers
    /// ζ = 1). The overdamped case is written as e^{(s±d)τ} so nothing overflows.
    pub fn transition(&self, tau: f64) -> [[f64; 2]; 2] {
        let w = self.omega();
        let z = self.zeta;
        let s = -z * w;
        let d2 = w * w * (z * z - 1.0);
        let q = d2 * tau * tau;
        // (e^{sτ}·c, e^{sτ}·S)
        let (ec, es) = if q.abs() < 1e-2 {
            let c = 1.0 + q / 2.0 * (1.0 + q / 12.0 * (1.0 + q / 30.0 * (1.0 + q / 56.0)));
            let sh = tau * (1.0 + q / 6.0 * (1.0 + q / 20.0 * (1.0 + q / 42.0 * (1.0 + q / 72.0))));
            let e = (s * tau).exp();
            (e * c, e * sh)
        } else if d2 < 0.0 {
            let wd = (-d2).sqrt();
            let e = (s * tau).exp();
            (e * (wd * tau).cos(), e * (wd * tau).sin() / wd)
        } else {
            let d = d2.sqrt();
            // e^{sτ}cosh(dτ) = (e^{(s+d)τ} + e^{(s−d)τ})/2, e^{sτ}sinh(dτ)/d = e^{(s−d)τ}(e^{2dτ} − 1)/(2d).
            let lo = ((s - d) * tau).exp();
            let hi = ((s + d) * tau).exp();
            (0.5 * (hi + lo), 0.5 * lo * (2.0 * d * tau).exp_m1() / d)
        };
        // A − sI = [[ζω₀, 1], [−ω₀², −ζω₀]].
        [[ec + es * z * w, es], [-es * w * w, ec - es * z * w]]
    }

    /// The state (y, ẏ) τ after x under the command u₀ + m·s, exactly (module documentation).
    pub fn propagate(&self, x: [f64; 2], u0: f64, m: f64, tau: f64) -> [f64; 2] {
        let lag = 2.0 * self.zeta / self.omega() * m;
        let p0 = [u0 - lag, m];
        let e = [x[0] - p0[0], x[1] - p0[1]];
        let a = self.transition(tau);
        [
            u0 + m * tau - lag + a[0][0] * e[0] + a[0][1] * e[1],
            m + a[1][0] * e[0] + a[1][1] * e[1],
        ]
    }
}

/// What the posters do with the command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PosterDynamics {
    /// The servo-hydraulic second-order poster.
    Servo(Actuator),
    /// The poster is the command (no dynamics).
    Ideal,
}

impl PosterDynamics {
    /// The default servo poster ([`Actuator::DEFAULT`]).
    pub fn default_servo() -> PosterDynamics {
        PosterDynamics::Servo(Actuator::DEFAULT)
    }
}

/// How the drive's channels command the posters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Posters {
    /// Channel k commands poster k.
    Six,
    /// One channel: poster k is commanded with it delayed by θ_k = a_k / v (road_source 2).
    FrontDelayed { v: f64 },
}

/// A drive: one or six channels of commanded displacement [m] sampled every dt [s].
#[derive(Debug, Clone, PartialEq)]
pub struct RigDrive {
    pub dt: f64,
    /// One channel per poster (six), or the one channel of [`Posters::FrontDelayed`].
    pub channels: Vec<Vec<f64>>,
}

impl RigDrive {
    /// Checks dt, the channel count, the lengths (at least 2 samples, all equal) and that every
    /// sample is finite; the error names the channel (zeta_k) and the sample.
    pub fn new(dt: f64, channels: Vec<Vec<f64>>) -> Result<RigDrive, String> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(format!("dt = {dt}: must be a time step > 0 in s"));
        }
        if !(channels.len() == 1 || channels.len() == NZETA) {
            return Err(format!(
                "{} channels: the rig takes six (zeta_1..zeta_6) or one (zeta_1, delayed to the other axles)",
                channels.len()
            ));
        }
        let n = channels[0].len();
        for (k, c) in channels.iter().enumerate() {
            if c.len() != n {
                return Err(format!("zeta_{} has {} samples, zeta_1 {n}", k + 1, c.len()));
            }
            if let Some(j) = c.iter().position(|v| !v.is_finite()) {
                return Err(format!(
                    "zeta_{} sample {j} (t = {} s) is {}: not a finite number",
                    k + 1,
                    j as f64 * dt,
                    c[j]
                ));
            }
        }
        if n < 2 {
            return Err(format!("{n} samples: a drive needs at least 2"));
        }
        Ok(RigDrive { dt, channels })
    }

    /// Samples per channel.
    pub fn len(&self) -> usize {
        self.channels[0].len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The command of one poster: a channel from a knot time on (θ_k), linear between samples.
#[derive(Debug, Clone, Copy)]
struct Command {
    channel: usize,
    delay: f64,
}

/// The actual displacement of the six posters, as the road the integrator samples.
struct PosterRoad {
    drive: Arc<RigDrive>,
    command: [Command; NZETA],
    dynamics: PosterDynamics,
    f_top: f64,
    /// Per poster: the knot index j whose state (y, ẏ) at θ_k + j·dt is in `state`.
    knot: [usize; NZETA],
    state: [[f64; 2]; NZETA],
}

impl PosterRoad {
    fn new(
        drive: Arc<RigDrive>,
        command: [Command; NZETA],
        dynamics: PosterDynamics,
        f_top: f64,
    ) -> PosterRoad {
        let mut r = PosterRoad {
            drive,
            command,
            dynamics,
            f_top,
            knot: [0; NZETA],
            state: [[0.0; 2]; NZETA],
        };
        r.seek(0.0);
        r
    }

    fn knot_time(&self, k: usize, j: usize) -> f64 {
        self.command[k].delay + j as f64 * self.drive.dt
    }

    /// t has reached poster k's next knot: within 1e-9·dt of it counts (the integrator's time
    /// is a sum of steps, a rounding below a sample time), so that a row at a sample time sees
    /// the segment that starts there (its slope: the ideal poster's velocity).
    fn reached(&self, k: usize, t: f64) -> bool {
        t >= self.knot_time(k, self.knot[k] + 1) - 1e-9 * self.drive.dt
    }

    /// The command's segment from knot j: (u_j, slope); after the last knot the last value held.
    fn segment(&self, k: usize, j: usize) -> (f64, f64) {
        let c = &self.drive.channels[self.command[k].channel];
        if j + 1 < c.len() {
            (c[j], (c[j + 1] - c[j]) / self.drive.dt)
        } else {
            (c[c.len() - 1], 0.0)
        }
    }

    fn advance_poster(&mut self, k: usize, t: f64, act: &Actuator) {
        let n = self.drive.len();
        while self.knot[k] + 1 < n && self.reached(k, t) {
            let (u0, m) = self.segment(k, self.knot[k]);
            self.state[k] = act.propagate(self.state[k], u0, m, self.drive.dt);
            self.knot[k] += 1;
        }
    }
}

impl RoadSignal for PosterRoad {
    fn sample(&self, axle: usize, t: f64) -> (f64, f64) {
        let j = self.knot[axle];
        let first = self.drive.channels[self.command[axle].channel][0];
        let tau = t - self.knot_time(axle, j);
        if j == 0 && tau < 0.0 {
            // Before the poster's first knot (a delayed axle): at rest at the first command.
            return (first, 0.0);
        }
        let (u0, m) = self.segment(axle, j);
        match self.dynamics {
            PosterDynamics::Ideal => (u0 + m * tau, m),
            PosterDynamics::Servo(act) => {
                let x = act.propagate(self.state[axle], u0, m, tau);
                (x[0], x[1])
            }
        }
    }

    fn advance(&mut self, t: f64) {
        match self.dynamics {
            PosterDynamics::Servo(act) => {
                for k in 0..NZETA {
                    self.advance_poster(k, t, &act);
                }
            }
            PosterDynamics::Ideal => {
                let n = self.drive.len();
                for k in 0..NZETA {
                    while self.knot[k] + 1 < n && self.reached(k, t) {
                        self.knot[k] += 1;
                    }
                }
            }
        }
    }

    fn seek(&mut self, t: f64) {
        for k in 0..NZETA {
            let first = self.drive.channels[self.command[k].channel][0];
            self.knot[k] = 0;
            self.state[k] = [first, 0.0];
        }
        self.advance(t);
    }

    fn top_frequency(&self) -> Option<f64> {
        Some(self.f_top)
    }
}

/// One row of the rig's response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigRow {
    /// Dynamic kingpin force [N].
    pub F: f64,
    /// F_stat + F [N].
    pub F_total: f64,
    /// Total tire forces N_1..N_6 [N] (linear model: may be negative).
    pub N: [f64; NZETA],
    /// The posters' actual displacements ζ_1..ζ_6 [m].
    pub zeta: [f64; NZETA],
}

/// The response channels of a row, in file order, with their units.
pub const CHANNELS: [(&str, &str); 2 + 2 * NZETA] = [
    ("F", "N"),
    ("F_total", "N"),
    ("N_1", "N"),
    ("N_2", "N"),
    ("N_3", "N"),
    ("N_4", "N"),
    ("N_5", "N"),
    ("N_6", "N"),
    ("zeta_1", "m"),
    ("zeta_2", "m"),
    ("zeta_3", "m"),
    ("zeta_4", "m"),
    ("zeta_5", "m"),
    ("zeta_6", "m"),
];

impl RigRow {
    /// The values in the order of [`CHANNELS`].
    pub fn values(&self) -> [f64; 2 + 2 * NZETA] {
        let mut v = [0.0; 2 + 2 * NZETA];
        v[0] = self.F;
        v[1] = self.F_total;
        v[2..2 + NZETA].copy_from_slice(&self.N);
        v[2 + NZETA..].copy_from_slice(&self.zeta);
        v
    }
}

/// The rig set up: the vehicle (with its nonlinear options) on the posters, read row by row
/// from t = 0 ([`Rig::rewind`] starts again).
pub struct Rig {
    model: Model,
    nl: Nonlinear,
    drive: Arc<RigDrive>,
    command: [Command; NZETA],
    dynamics: PosterDynamics,
    f_top: f64,
    sim: Simulator,
    j: usize,
}

impl Rig {
    /// The rig for `params` and the nonlinear options `nl` (all off: the linear model), the
    /// drive, how it commands the posters and their dynamics; `f_max` is the vehicle's band
    /// [Hz] (the substeps' f_top, with 20 Hz and f0). Errors name the quantity.
    pub fn new(
        params: &Params,
        nl: &Nonlinear,
        drive: RigDrive,
        posters: Posters,
        dynamics: PosterDynamics,
        f_max: f64,
    ) -> Result<Rig, String> {
        if !(f_max.is_finite() && f_max > 0.0) {
            return Err(format!("f_max = {f_max}: must be a frequency > 0 in Hz"));
        }
        let (params, command) = match posters {
            Posters::Six => {
                if drive.channels.len() != NZETA {
                    return Err(format!(
                        "six posters need six channels, the drive has {}",
                        drive.channels.len()
                    ));
                }
                (
                    *params,
                    std::array::from_fn(|k| Command {
                        channel: k,
                        delay: 0.0,
                    }),
                )
            }
            Posters::FrontDelayed { v } => {
                if !(v.is_finite() && v > 0.0) {
                    return Err(format!("v = {v}: must be a speed > 0 in m/s"));
                }
                if drive.channels.len() != 1 {
                    return Err(format!(
                        "the axle delays take one channel, the drive has {}",
                        drive.channels.len()
                    ));
                }
                let p = Params { v, ..*params };
                let theta = p.delays();
                (
                    p,
                    std::array::from_fn(|k| Command {
                        channel: 0,
                        delay: theta[k],
                    }),
                )
            }
        };
        let f_top = match dynamics {
            PosterDynamics::Servo(a) => {
                Actuator::new(a.f0, a.zeta)?;
                f_max.max(MIN_TOP_FREQUENCY).max(a.f0)
            }
            PosterDynamics::Ideal => f_max.max(MIN_TOP_FREQUENCY),
        };
        let span = (drive.len() - 1) as f64 * drive.dt;
        let substeps = span * SUBSTEPS_PER_CYCLE * f_top;
        if substeps > MAX_SUBSTEPS {
            return Err(format!(
                "f_top = {f_top} Hz: {substeps:.3e} substeps of 1/(50 f_top) over the drive's {span} s, more than \
                 {MAX_SUBSTEPS:e} (a poster that stiff is the ideal poster)"
            ));
        }
        let model = Model::new(&params).map_err(|e| e.to_string())?;
        let drive = Arc::new(drive);
        let sim = simulator(&model, nl, &drive, command, dynamics, f_top)?;
        Ok(Rig {
            model,
            nl: *nl,
            drive,
            command,
            dynamics,
            f_top,
            sim,
            j: 0,
        })
    }

    /// Rows of the response: one per sample of the drive.
    pub fn rows(&self) -> usize {
        self.drive.len()
    }

    /// The drive's time step [s].
    pub fn dt(&self) -> f64 {
        self.drive.dt
    }

    /// F_stat [N].
    pub fn F_stat(&self) -> f64 {
        self.model.statics.F_stat
    }

    /// The largest substep of the integrator [s]: 1/(50·f_top).
    pub fn substep(&self) -> f64 {
        1.0 / (SUBSTEPS_PER_CYCLE * self.f_top)
    }

    /// The nonlinear step is in use.
    pub fn is_nonlinear(&self) -> bool {
        self.sim.is_nonlinear()
    }

    /// The nonlinear options in force (empty: linear).
    pub fn active_options(&self) -> Vec<String> {
        self.nl.active_options(&self.model.params)
    }

    /// Back to t = 0, at rest.
    pub fn rewind(&mut self) -> Result<(), String> {
        self.sim = simulator(
            &self.model,
            &self.nl,
            &self.drive,
            self.command,
            self.dynamics,
            self.f_top,
        )?;
        self.j = 0;
        Ok(())
    }

    /// The next row (row j at t = j·dt); Err past the last row or when the step fails.
    pub fn next_row(&mut self) -> Result<RigRow, String> {
        if self.j >= self.rows() {
            return Err(format!("the rig has {} rows", self.rows()));
        }
        let dt = self.drive.dt;
        if self.j > 0 {
            self.sim
                .do_step(dt)
                .map_err(|e| format!("at t = {} s: {e}", (self.j - 1) as f64 * dt))?;
        }
        let F = self.sim.output(F_INDEX);
        if !F.is_finite() {
            return Err(format!("F is not finite at t = {} s", self.j as f64 * dt));
        }
        self.j += 1;
        Ok(RigRow {
            F,
            F_total: self.model.statics.F_stat + F,
            N: self.sim.contact_forces().N,
            zeta: self.sim.applied_road(),
        })
    }
}

fn simulator(
    model: &Model,
    nl: &Nonlinear,
    drive: &Arc<RigDrive>,
    command: [Command; NZETA],
    dynamics: PosterDynamics,
    f_top: f64,
) -> Result<Simulator, String> {
    let road = PosterRoad::new(Arc::clone(drive), command, dynamics, f_top);
    Simulator::builder(model, RoadSource::Generated)
        .road_signal(Box::new(road))
        .nonlinear(nl)
        .build()
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// e^{Aτ} against a Taylor series of the matrix exponential (many terms, small ‖Aτ‖),
    /// in the three regimes and at ζ = 1.
    #[test]
    #[allow(clippy::needless_range_loop)] // 2×2 matrices by their indices
    fn transition_is_the_matrix_exponential() {
        for (f0, z, tau) in [
            (15.0, 0.7, 1e-3),
            (15.0, 0.7, 0.01),
            (15.0, 1.0, 0.01),
            (15.0, 1.3, 0.008),
            (2.0, 0.999_999, 0.05),
            (1.0, 3.0, 0.02),
        ] {
            let act = Actuator { f0, zeta: z };
            let w = act.omega();
            let a = [[0.0, 1.0], [-w * w, -2.0 * z * w]];
            let mut term = [[1.0, 0.0], [0.0, 1.0]];
            let mut sum = term;
            for n in 1..60 {
                let mut next = [[0.0; 2]; 2];
                for i in 0..2 {
                    for j in 0..2 {
                        next[i][j] = (term[i][0] * a[0][j] + term[i][1] * a[1][j]) * tau / n as f64;
                    }
                }
                term = next;
                for i in 0..2 {
                    for j in 0..2 {
                        sum[i][j] += term[i][j];
                    }
                }
            }
            let e = act.transition(tau);
            for i in 0..2 {
                for j in 0..2 {
                    let scale = sum[i][j].abs().max(1.0) * if i > j { w * w } else { 1.0 };
                    assert!(
                        (e[i][j] - sum[i][j]).abs() < 1e-12 * scale.max(1.0),
                        "f0 {f0} zeta {z}: [{i}][{j}] {} vs {}",
                        e[i][j],
                        sum[i][j]
                    );
                }
            }
        }
    }

    /// The step response of y against its closed form for ζ < 1:
    /// y = 1 − e^{−ζω t}(cos ω_d t + ζω/ω_d sin ω_d t).
    #[test]
    fn step_response_is_the_closed_form() {
        let act = Actuator::DEFAULT;
        let (w, z) = (act.omega(), act.zeta);
        let wd = w * (1.0 - z * z).sqrt();
        let mut x = [0.0, 0.0];
        for i in 1..=200 {
            x = act.propagate(x, 1.0, 0.0, 1e-3);
            let t = i as f64 * 1e-3;
            let want = 1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
            assert!((x[0] - want).abs() < 1e-13, "t {t}: {} vs {want}", x[0]);
        }
    }

    /// The ramp response's steady state lags the ramp by 2ζ/ω₀ (the particular solution).
    #[test]
    fn ramp_lags_by_two_zeta_over_omega() {
        let act = Actuator { f0: 10.0, zeta: 0.5 };
        let x = act.propagate([0.0, 0.0], 0.0, 1.0, 5.0);
        assert!((x[0] - (5.0 - 2.0 * 0.5 / act.omega())).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn bad_actuators_are_named() {
        assert!(Actuator::new(0.0, 0.7).unwrap_err().starts_with("f0 = 0"));
        assert!(Actuator::new(f64::NAN, 0.7).unwrap_err().starts_with("f0 = NaN"));
        assert!(Actuator::new(15.0, -1.0).unwrap_err().starts_with("zeta = -1"));
        assert!(Actuator::new(15.0, f64::INFINITY)
            .unwrap_err()
            .starts_with("zeta = inf"));
    }

    fn drive_of(n: usize, dt: f64, f: impl Fn(usize, f64) -> f64, channels: usize) -> RigDrive {
        RigDrive::new(
            dt,
            (0..channels)
                .map(|k| (0..n).map(|j| f(k, j as f64 * dt)).collect())
                .collect(),
        )
        .unwrap()
    }

    /// One channel with the axle delays equals six channels that are its delayed copies, when
    /// each θ_k is a whole number of samples (the vehicle's θ_k at 10 m/s rounded to whole
    /// samples): the same rows to rounding.
    #[test]
    fn delayed_channel_equals_its_copies() {
        let p = Params::default();
        let dt = 1e-3;
        let theta = Params { v: 10.0, ..p }.delays();
        let shift = theta.map(|t| (t / dt).round() as usize);
        // The copies: channel k is channel 1 delayed by shift_k samples (flat before).
        let n: usize = 3000;
        let u = |t: f64| 0.01 * (2.0 * PI * 1.3 * t).sin() + 0.004 * (2.0 * PI * 7.0 * t).sin() + 0.002;
        let front: Vec<f64> = (0..n).map(|j| u(j as f64 * dt)).collect();
        // The delays of the commands: the whole samples (θ_k enters only through `Command`).
        let cmds: [Command; NZETA] = std::array::from_fn(|k| Command {
            channel: 0,
            delay: shift[k] as f64 * dt,
        });
        let six: Vec<Vec<f64>> = (0..NZETA)
            .map(|k| (0..n).map(|j| front[j.saturating_sub(shift[k])]).collect())
            .collect();
        let model = Model::new(&p).unwrap();
        for dynamics in [PosterDynamics::Servo(Actuator::DEFAULT), PosterDynamics::Ideal] {
            let d1 = Arc::new(RigDrive::new(dt, vec![front.clone()]).unwrap());
            let d6 = Arc::new(RigDrive::new(dt, six.clone()).unwrap());
            let six_cmd: [Command; NZETA] = std::array::from_fn(|k| Command {
                channel: k,
                delay: 0.0,
            });
            let nl = Nonlinear::default();
            let mut s1 = simulator(&model, &nl, &d1, cmds, dynamics, 20.0).unwrap();
            let mut s6 = simulator(&model, &nl, &d6, six_cmd, dynamics, 20.0).unwrap();
            let mut peak = 0.0_f64;
            for j in 0..n {
                if j > 0 {
                    s1.do_step(dt).unwrap();
                    s6.do_step(dt).unwrap();
                }
                let (f1, f6) = (s1.output(F_INDEX), s6.output(F_INDEX));
                peak = peak.max(f6.abs());
                assert!(
                    (f1 - f6).abs() <= 1e-9 * peak.max(1.0),
                    "{dynamics:?} row {j}: {f1} vs {f6}"
                );
            }
            assert!(peak > 100.0, "{peak}");
        }
    }

    /// A constant drive at the start value keeps everything at rest; a uniform lift of all
    /// posters settles to F = 0 (a uniform lift changes no spring force).
    #[test]
    fn uniform_lift_settles_to_zero() {
        let d = drive_of(20_001, 1e-3, |_, t| if t > 0.5 { 0.01 } else { 0.0 }, NZETA);
        let mut rig = Rig::new(
            &Params::default(),
            &Nonlinear::default(),
            d,
            Posters::Six,
            PosterDynamics::default_servo(),
            20.0,
        )
        .unwrap();
        let mut last = RigRow {
            F: 0.0,
            F_total: 0.0,
            N: [0.0; NZETA],
            zeta: [0.0; NZETA],
        };
        let mut peak = 0.0_f64;
        for _ in 0..rig.rows() {
            last = rig.next_row().unwrap();
            peak = peak.max(last.F.abs());
        }
        assert!(peak > 100.0 && last.F.abs() < 1e-6 * peak, "{peak} {}", last.F);
        assert!(
            last.zeta.iter().all(|z| (z - 0.01).abs() < 1e-12),
            "{:?}",
            last.zeta
        );
    }
}
