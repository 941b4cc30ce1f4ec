//! What advances an instance in time: the time-domain integrator (`mode` 1) or the playback of
//! the spectral realizations (`mode` 2). Both answer the same calls, so the instance does not
//! care which one it holds.
#![allow(non_snake_case)]

use crate::model::F_INDEX;
use crate::model::{Model, NZETA};
use crate::realize::Playback;
use crate::sim::{step_refusal, ContactForces, Hold, SimError, Simulator};

/// What mode 2 needs for the tire forces of the linear model: N_i = N0_i + k_1i·u_1i +
/// c_1i·u̇_1i from the played-back tire deflection u_1i and its slope.
pub struct LinearTires {
    /// Index of u_1i in `Model::outputs`.
    u1: [usize; NZETA],
    N0: [f64; NZETA],
    k: [f64; NZETA],
    c: [f64; NZETA],
}

impl LinearTires {
    pub fn new(model: &Model) -> LinearTires {
        LinearTires {
            u1: std::array::from_fn(|i| {
                let name = format!("u_1{}", i + 1);
                model
                    .outputs
                    .iter()
                    .position(|o| o.name == name)
                    .expect("the core has the tire deflections")
            }),
            N0: model.static_tire_loads(),
            k: model.params.k_tire(),
            c: model.params.c_tire(),
        }
    }
}

// The instance boxes its engine once (`Prepared::engine`), so the size difference of the
// variants costs nothing per step.
#[allow(clippy::large_enum_variant)]
pub enum Kind {
    /// mode 1: exact discretization of (37), any road source.
    TimeDomain(Simulator),
    /// mode 2: every output is the IDFT realization of its transmittance times the generated
    /// road's lines, evaluated at the current time (periodic with 1/df).
    Spectral {
        playback: Playback,
        t: f64,
        tires: LinearTires,
        /// The inputs as set: the playback has its own road and does not use them.
        inputs: Hold,
    },
}

pub struct Engine {
    kind: Kind,
    /// The period of a periodic road (mode 2, or mode 1 with road_generator 2) and the start
    /// time it counts from: past t_start + period the road repeats.
    period: Option<f64>,
    t_start: f64,
    /// The repetition was reported (once per run).
    wrap_reported: bool,
    /// F at the current time, evaluated once by `do_step` (its divergence check) for the
    /// master's get that follows; every other change of state or inputs clears it.
    F_now: Option<f64>,
}

impl Engine {
    pub fn time_domain(sim: Simulator, period: Option<f64>) -> Engine {
        let t_start = sim.time();
        Engine {
            kind: Kind::TimeDomain(sim),
            period,
            t_start,
            wrap_reported: false,
            F_now: None,
        }
    }

    pub fn spectral(playback: Playback, model: &Model, t_start: f64) -> Engine {
        Engine {
            period: Some(playback.period()),
            kind: Kind::Spectral {
                playback,
                t: t_start,
                tires: LinearTires::new(model),
                inputs: Hold::default(),
            },
            t_start,
            wrap_reported: false,
            F_now: None,
        }
    }

    /// The repeat period of the road, if it repeats.
    pub fn period(&self) -> Option<f64> {
        self.period
    }

    fn time(&self) -> f64 {
        match &self.kind {
            Kind::TimeDomain(sim) => sim.time(),
            Kind::Spectral { t, .. } => *t,
        }
    }

    /// Past t_start + period by more than the communication-point tolerance (a run that ends
    /// at stopTime = t_start + period, with the master's rounding, has not wrapped).
    fn past_period(&self) -> bool {
        let t = self.time();
        self.period
            .is_some_and(|p| t - self.t_start > p + super::slave::time_tolerance(t))
    }

    /// True exactly once: on the first call after the time passed t_start + period.
    pub fn take_wrap(&mut self) -> bool {
        if self.wrap_reported || !self.past_period() {
            return false;
        }
        self.wrap_reported = true;
        true
    }

    /// The inputs as set, held to the current time (mode 2 keeps them without using them).
    #[inline]
    pub fn inputs(&self) -> Hold {
        match &self.kind {
            Kind::TimeDomain(sim) => sim.inputs(),
            Kind::Spectral { inputs, .. } => *inputs,
        }
    }

    /// A non-finite value is refused with the input's name (`Simulator::set_inputs`).
    pub fn set_inputs(&mut self, zeta: &[f64; NZETA]) -> Result<(), SimError> {
        self.F_now = None;
        match &mut self.kind {
            Kind::TimeDomain(sim) => sim.set_inputs(zeta),
            Kind::Spectral { inputs, .. } => {
                Simulator::check_inputs(zeta, "input zeta")?;
                inputs.zeta = *zeta;
                Ok(())
            }
        }
    }

    pub fn set_input_derivatives(&mut self, zeta_dot: &[f64; NZETA]) -> Result<(), SimError> {
        self.F_now = None;
        match &mut self.kind {
            Kind::TimeDomain(sim) => sim.set_input_derivatives(zeta_dot),
            Kind::Spectral { inputs, .. } => {
                Simulator::check_inputs(zeta_dot, "derivative of input zeta")?;
                inputs.zeta_dot = *zeta_dot;
                Ok(())
            }
        }
    }

    /// [`Engine::set_inputs`] for values the slave has checked finite where they were set
    /// (`Simulator::set_finite_inputs`): the rig step checks each value once.
    #[inline]
    pub fn set_finite_inputs(&mut self, zeta: &[f64; NZETA]) {
        self.F_now = None;
        match &mut self.kind {
            Kind::TimeDomain(sim) => sim.set_finite_inputs(zeta),
            Kind::Spectral { inputs, .. } => inputs.zeta = *zeta,
        }
    }

    /// [`Engine::set_input_derivatives`] for slopes the slave has checked finite.
    #[inline]
    pub fn set_finite_input_derivatives(&mut self, zeta_dot: &[f64; NZETA]) {
        self.F_now = None;
        match &mut self.kind {
            Kind::TimeDomain(sim) => sim.set_finite_input_derivatives(zeta_dot),
            Kind::Spectral { inputs, .. } => inputs.zeta_dot = *zeta_dot,
        }
    }

    /// One communication step of h; allocation-free in both modes. On error nothing changed;
    /// `SimError::BadStep` is the caller's to correct, any other error ends the run. The
    /// inputs move along their hold to the new time and their slopes expire (FMI: input
    /// derivatives are for one communication step).
    #[inline]
    pub fn do_step(&mut self, h: f64) -> Result<(), SimError> {
        self.F_now = None;
        match &mut self.kind {
            Kind::TimeDomain(sim) => {
                sim.do_step(h)?;
                sim.expire_slopes();
            }
            Kind::Spectral { t, inputs, .. } => {
                step_refusal(*t, h)?;
                inputs.zeta = inputs.ends(h)?;
                inputs.zeta_dot = [0.0; NZETA];
                *t += h;
            }
        }
        self.F_now = Some(self.evaluate(F_INDEX));
        Ok(())
    }

    /// Output `index` of `Model::outputs` at the current time.
    #[inline]
    pub fn output(&self, index: usize) -> f64 {
        match self.F_now {
            Some(F) if index == F_INDEX => F,
            _ => self.evaluate(index),
        }
    }

    #[inline]
    fn evaluate(&self, index: usize) -> f64 {
        match &self.kind {
            Kind::TimeDomain(sim) => sim.output(index),
            Kind::Spectral { playback, t, .. } => playback.output(index, *t),
        }
    }

    /// Tire forces N_i, bump-stop forces B_i and contact flags at the current time. A tire
    /// without lift-off is bilateral (linear): its contact flag is always true, and N_i < 0
    /// shows where the linear model pulls the wheel to the road. Mode 2 is the linear model
    /// (no nonlinear option): B_i = 0. Allocation-free.
    pub fn contact_forces(&self) -> ContactForces {
        match &self.kind {
            Kind::TimeDomain(sim) => {
                let mut c = sim.contact_forces();
                if !sim.tire_liftoff() {
                    c.contact = [true; NZETA];
                }
                c
            }
            Kind::Spectral {
                playback, t, tires, ..
            } => ContactForces {
                N: std::array::from_fn(|i| {
                    let (u, ud) = playback.output_with_slope(tires.u1[i], *t);
                    tires.N0[i] + tires.k[i] * u + tires.c[i] * ud
                }),
                B: [0.0; NZETA],
                contact: [true; NZETA],
            },
        }
    }

    /// Some tire is off the ground: a contact flag of [`Engine::contact_forces`] is false
    /// (with lift-off, some N_i <= 0). Never for the bilateral linear tire (lift-off off, or
    /// mode 2), whose N_i < 0 is a pull, not a lift-off. Allocation-free.
    pub fn lifted_any(&self) -> bool {
        self.contact_forces().contact.contains(&false)
    }

    pub fn state_len(&self) -> usize {
        match &self.kind {
            Kind::TimeDomain(sim) => sim.state_len(),
            Kind::Spectral { .. } => 1,
        }
    }

    /// The engine's state into `out` of `state_len()` values (an error names a wrong length).
    pub fn write_state(&self, out: &mut [f64]) -> Result<(), crate::sim::SimError> {
        match &self.kind {
            Kind::TimeDomain(sim) => sim.write_state(out),
            Kind::Spectral { t, .. } => {
                out[0] = *t;
                Ok(())
            }
        }
    }

    /// Restores the time and state; a restored time past the period counts as reported.
    pub fn read_state(&mut self, state: &[f64]) -> Result<(), SimError> {
        self.F_now = None;
        match &mut self.kind {
            Kind::TimeDomain(sim) => sim.read_state(state)?,
            Kind::Spectral { t, .. } => match state {
                [x] if x.is_finite() => *t = *x,
                _ => {
                    return Err(SimError::BadArgument(format!(
                        "spectral playback state has {} values, expected 1 finite time",
                        state.len()
                    )))
                }
            },
        }
        self.wrap_reported = self.past_period();
        Ok(())
    }
}
