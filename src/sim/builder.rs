//! How a [`Simulator`] is set up: one builder over the model, the road source and the options,
//! each option with its default (no road signal, start at t = 0, [`StepKernel::Auto`], the linear
//! model).
//!
//! ```
//! use kingpin::model::{Model, Params};
//! use kingpin::sim::{RoadSource, Simulator, StepKernel};
//!
//! let model = Model::new(&Params::default())?;
//! let sim = Simulator::builder(&model, RoadSource::FrontAxleDelayed)
//!     .start_time(2.0)
//!     .kernel(StepKernel::Dense)
//!     .build()?;
//! assert_eq!(sim.time(), 2.0);
//! assert!(!sim.is_modal());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use super::basis::Basis;
use super::delay::DelayLine;
use super::discretize::{StepCache, NW};
use super::nonlinear::Contact;
use super::{
    no_road_signal, not_finite, sample_road, Hold, OutRow, RoadSignal, RoadSource, SimError, Simulator,
    StepKernel, SUBSTEPS_PER_CYCLE,
};
use crate::model::nonlinear::Nonlinear;
use crate::model::{Model, NQ, NX, NZETA};
use crate::prepared::PreparedModel;
use nalgebra::SMatrix;

/// The model a simulator is built on.
#[derive(Clone, Copy)]
enum Origin<'a> {
    /// A model: the modal basis comes from its own eigen-decomposition.
    Model(&'a Model),
    /// A prepared model: the modal basis starts from its Schur eigenvalues.
    Prepared(&'a PreparedModel),
}

/// The set-up of a [`Simulator`] ([`Simulator::builder`], [`Simulator::builder_prepared`]).
#[must_use = "a builder does nothing until `build` is called"]
pub struct SimulatorBuilder<'a> {
    origin: Origin<'a>,
    source: RoadSource,
    road: Option<Box<dyn RoadSignal>>,
    t_start: f64,
    kernel: StepKernel,
    nonlinear: Option<&'a Nonlinear>,
    budget: u64,
    step_size: Option<f64>,
}

impl Simulator {
    /// A simulator of `model` on the road `source`.
    pub fn builder(model: &Model, source: RoadSource) -> SimulatorBuilder<'_> {
        SimulatorBuilder::new(Origin::Model(model), source)
    }

    /// As [`Simulator::builder`], on a prepared model: the modal basis starts from its Schur
    /// eigenvalues (none when they did not converge: the dense step).
    pub fn builder_prepared(prepared: &PreparedModel, source: RoadSource) -> SimulatorBuilder<'_> {
        SimulatorBuilder::new(Origin::Prepared(prepared), source)
    }
}

impl<'a> SimulatorBuilder<'a> {
    fn new(origin: Origin<'a>, source: RoadSource) -> SimulatorBuilder<'a> {
        SimulatorBuilder {
            origin,
            source,
            road: None,
            t_start: 0.0,
            kernel: StepKernel::Auto,
            nonlinear: None,
            budget: 0,
            step_size: None,
        }
    }

    /// The road the integrator samples itself: required for [`RoadSource::Generated`],
    /// ignored by the other sources.
    pub fn road_signal(mut self, road: Box<dyn RoadSignal>) -> Self {
        self.road = Some(road);
        self
    }

    /// The start time (default 0); for [`RoadSource::FrontAxleDelayed`] the road is flat at
    /// ζ_1(t_start) before it.
    pub fn start_time(mut self, t_start: f64) -> Self {
        self.t_start = t_start;
        self
    }

    /// The step coordinates (default [`StepKernel::Auto`]).
    pub fn kernel(mut self, kernel: StepKernel) -> Self {
        self.kernel = kernel;
        self
    }

    /// The nonlinear options (docs/nonlinear.md). Options that are all off
    /// (`Nonlinear::is_linear`) give exactly the linear simulator: the same code path.
    pub fn nonlinear(mut self, nl: &'a Nonlinear) -> Self {
        self.nonlinear = Some(nl);
        self
    }

    /// The work budget of a communication step of the nonlinear step (default 0: none;
    /// [`Simulator::set_nonlinear_step_budget`]).
    pub fn nonlinear_step_budget(mut self, budget: u64) -> Self {
        self.budget = budget;
        self
    }

    /// The communication step size the run will use (default: none known): `build` computes
    /// every step matrix a step of h can use and keeps it for the run
    /// ([`Simulator::prepare_step_size`]), so that no step of h computes an exponential.
    pub fn step_size(mut self, h: f64) -> Self {
        self.step_size = Some(h);
        self
    }

    /// Prepares everything for the road source: every allocation of the simulator happens
    /// here (for `FrontAxleDelayed` the delay line). Invalid nonlinear options are refused
    /// first, with an error naming the field.
    pub fn build(self) -> Result<Simulator, SimError> {
        if let Some(nl) = self.nonlinear {
            nl.validate().map_err(|e| SimError::BadArgument(e.to_string()))?;
        }
        let model = self.model();
        let basis = self.basis();
        let sim = linear(model, self.source, self.road, self.t_start, basis)?;
        let mut sim = match self.nonlinear {
            Some(nl) => sim.with_nonlinear(model, nl),
            None => sim,
        };
        sim.set_nonlinear_step_budget(self.budget);
        if let Some(h) = self.step_size {
            sim.prepare_step_size(h)?;
        }
        Ok(sim)
    }

    fn model(&self) -> &'a Model {
        match self.origin {
            Origin::Model(m) => m,
            Origin::Prepared(p) => &p.model,
        }
    }

    /// The modal basis of the step, if the kernel and the model give one.
    fn basis(&self) -> Option<Basis> {
        match (self.kernel, self.origin) {
            (StepKernel::Dense, _) => None,
            (StepKernel::Auto, Origin::Model(m)) => Basis::new(&m.ss.A),
            (StepKernel::Auto, Origin::Prepared(p)) => p
                .poles
                .as_deref()
                .and_then(|poles| Basis::from_poles(&p.model.ss.A, poles)),
        }
    }
}

/// The linear simulator, at rest on the road at t_start.
fn linear(
    model: &Model,
    source: RoadSource,
    road: Option<Box<dyn RoadSignal>>,
    t_start: f64,
    basis: Option<Basis>,
) -> Result<Simulator, SimError> {
    if !t_start.is_finite() {
        return Err(not_finite("start time t_start", t_start));
    }
    let rest_q = rest_deflection(model)?;
    let out_rows = output_rows(model, basis.as_ref());
    let (delay, road) = road_parts(model, source, road, t_start)?;
    let mut sim = Simulator {
        model: model.clone(),
        source,
        road,
        t: t_start,
        t_start,
        started: false,
        z: [0.0; NX],
        basis,
        zeta: [0.0; NZETA],
        zeta_dot: [0.0; NZETA],
        unapplied: Hold::default(),
        cache: StepCache::default(),
        out_rows,
        rest_q,
        delay,
        substep_max: f64::INFINITY,
        fingerprint: [0.0; 2],
        nl: None,
        contact_lin: None,
        a_norm: model
            .ss
            .A
            .column_iter()
            .map(|c| c.abs().sum())
            .fold(0.0, f64::max),
    };
    sim.contact_lin = Some(Box::new(Contact::new(
        model,
        &Nonlinear::default(),
        sim.basis.as_ref(),
    )));
    sim.fingerprint = sim.compute_fingerprint();
    start_road(&mut sim)?;
    sim.rest_on_current_road(); // not started yet
    Ok(sim)
}

/// What the road source needs: the delay line of road source 2 (allocated here), the road
/// signal of road source 3 (required); nothing for road source 1.
type RoadParts = (Option<DelayLine>, Option<Box<dyn RoadSignal>>);

fn road_parts(
    model: &Model,
    source: RoadSource,
    road: Option<Box<dyn RoadSignal>>,
    t_start: f64,
) -> Result<RoadParts, SimError> {
    Ok(match source {
        RoadSource::SixInputs => (None, None),
        RoadSource::FrontAxleDelayed => (
            Some(DelayLine::new(
                model.params.delays(),
                model.params.axle_offsets(),
                t_start,
            )?),
            None,
        ),
        RoadSource::Generated => (None, Some(road.ok_or_else(no_road_signal)?)),
    })
}

/// K⁻¹·Kζ: the static deflection per unit road height.
fn rest_deflection(model: &Model) -> Result<SMatrix<f64, NQ, NZETA>, SimError> {
    model
        .mats
        .K
        .cholesky()
        .map(|c| c.solve(&model.mats.K_zeta))
        .ok_or_else(|| {
            SimError::Unsupported("stiffness matrix K is not positive definite: no static equilibrium".into())
        })
}

/// Per output: [c·T; d; d_v] (c alone in dense coordinates).
fn output_rows(model: &Model, basis: Option<&Basis>) -> Vec<OutRow> {
    model
        .outputs
        .iter()
        .map(|o| {
            let so = model.ss.output(&o.row);
            let c = match basis {
                Some(b) => (so.c.transpose() * b.T).transpose(),
                None => so.c,
            };
            let mut w = [0.0; NW];
            w[..NX].copy_from_slice(c.as_slice());
            w[NX..NX + NZETA].copy_from_slice(so.d.as_slice());
            w[NX + NZETA..].copy_from_slice(so.d_v.as_slice());
            OutRow {
                direct: w[NX..].iter().any(|&d| d != 0.0),
                w,
            }
        })
        .collect()
}

/// Road source 3: the substep bound from the road signal's highest frequency, and the road at
/// the start time.
fn start_road(sim: &mut Simulator) -> Result<(), SimError> {
    let t_start = sim.t_start;
    let Some(p) = &mut sim.road else {
        return Ok(());
    };
    if let Some(f) = p.top_frequency() {
        if !(f.is_finite() && f > 0.0) {
            return Err(SimError::BadArgument(format!(
                "road profile: highest frequency {f} Hz must be a finite number > 0"
            )));
        }
        sim.substep_max = 1.0 / (SUBSTEPS_PER_CYCLE * f);
    }
    p.seek(t_start);
    let (z, zd) = sample_road(p.as_ref(), t_start)?;
    sim.zeta = z;
    sim.zeta_dot = zd;
    Ok(())
}
