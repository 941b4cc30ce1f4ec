//! Time-domain integration of the LTI model (37) by exact discretization.
//!
//! The state is x = [q; p] of `model::state_space` (p = q̇ − M⁻¹Cζ·ζ, so the road-velocity
//! term Cζ·ζ̇ is kept). Over a step h the road is held as ζ(t_n + τ) = ζ_n + ζ̇_n·τ: the slopes
//! given with `set_input_derivatives` (first-order hold, FMI's extrapolation polynomial of
//! order 1), or ζ̇ = 0 (zero-order hold) when none are given. Then
//! x_{n+1} = Φ·x_n + Γ0·ζ_n + Γ1·ζ̇_n with Φ, Γ0, Γ1 from one matrix exponential
//! ([`discretize`]): exact for any h > 0 and exact for piecewise-linear roads, no internal
//! sub-steps. The step runs in modal coordinates z = T⁻¹x ([`basis`]), where Φ is block
//! diagonal (half the work of the dense 18×30 product, which remains as the fallback). The step
//! matrices of the last 4 step sizes are cached; a new h costs one 30×30 exponential in a
//! preallocated workspace (~0.1 ms, < 48 KB of stack), never a heap allocation. A step size
//! known before the run is prepared with [`Simulator::prepare_step_size`]: its matrices (and
//! the nonlinear step's substep sizes') are computed then and never evicted.
//!
//! Input conventions:
//! - Inputs and slopes are variables: they keep their values until set again. After a step the
//!   held polynomial is evaluated at the new time, ζ ← ζ + ζ̇·h (unchanged under ZOH), so the
//!   outputs at t_{n+1} are consistent with x_{n+1} until the importer sets new inputs (road
//!   source 2: axle 1 so; axles 2..6 show what they receive next, the road at t_{n+1} − θ_k).
//! - Before the first step the vehicle is at rest in static equilibrium on the current road
//!   heights: q = K⁻¹·Kζ·ζ, q̇ = 0 (x = 0 on a flat road at ζ = 0).
//! - Road source 2 ([`delay`]): axles 2..6 receive axle 1's value and slope from t − θ_k,
//!   interpolated in the preallocated history; the road is flat at ζ_1(t_start) before the start.
//! - Road source 3: the integrator knows the road at every instant, so it does not let the
//!   master's step size decide how finely the road is followed: a communication step h is
//!   split into ⌈h/δ_max⌉ equal substeps, δ_max = 1/([`SUBSTEPS_PER_CYCLE`]·f_top) with f_top
//!   the road signal's highest frequency (1 ms at 20 Hz). The road is sampled at both ends of
//!   every substep; the hold uses the chord slope (ζ(t + δ) − ζ(t))/δ, the outputs the road's
//!   own value and slope at t. Equal substeps keep one step-matrix entry per h in the cache.
#![allow(non_snake_case)]

pub mod basis;
pub mod builder;
pub mod delay;
pub mod discretize;
pub mod hold;
pub mod nonlinear;

use crate::model::nonlinear::Nonlinear;
use crate::model::{Model, F_INDEX, NQ, NX, NZETA};
use basis::Basis;
pub use builder::SimulatorBuilder;
use delay::DelayLine;
use discretize::{StepCache, NW};
pub use hold::Hold;
use nalgebra::SMatrix;
pub use nonlinear::NlStats;
use nonlinear::{Contact, NlCore};

/// Where the six road heights under the axles come from (FMU parameter `road_source`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoadSource {
    /// 1: six external inputs ζ_1..ζ_6 (set with `set_inputs`, slopes with `set_input_derivatives`).
    SixInputs,
    /// 2: the external front-axle input ζ_1 only; axles 2..6 see it delayed by θ_k, eqs. (26)–(30).
    FrontAxleDelayed,
    /// 3: the internal generated road, a `RoadSignal` (realize/: streaming or periodic).
    Generated,
}

impl RoadSource {
    /// The FMU parameter value `road_source`.
    pub fn code(self) -> u8 {
        match self {
            RoadSource::SixInputs => 1,
            RoadSource::FrontAxleDelayed => 2,
            RoadSource::Generated => 3,
        }
    }
}

/// The road the integrator samples itself (road_source 3); defined in `road/`.
pub use crate::road::RoadSignal;

/// Substeps per period of the road signal's highest frequency, at least (road source 3). The
/// chord of a sine over 1/50 of its period deviates from it by (2π/50)²/8 ≈ 0.2 % of its
/// amplitude, and F is far less sensitive than that (docs/sim.md).
pub const SUBSTEPS_PER_CYCLE: f64 = 50.0;

#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// Names the offending argument or variable, e.g. "communicationStepSize h = -1 must be > 0".
    BadArgument(String),
    /// Something that cannot work with this configuration (e.g. a delay buffer too small).
    Unsupported(String),
    /// A step refused before anything changed, the caller's to correct: h not > 0 or below
    /// the time resolution, or an input whose hold would not stay finite over the step.
    BadStep(String),
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimError::BadArgument(s) | SimError::Unsupported(s) | SimError::BadStep(s) => f.write_str(s),
        }
    }
}
impl std::error::Error for SimError {}

/// Why a step of h from t is refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum StepCheck {
    /// h is not a finite number > 0.
    NotPositive,
    /// t + h == t: the step would not advance time.
    BelowResolution,
}

/// Checks a step of h from t (h first, then the time resolution).
#[inline]
fn check_step(t: f64, h: f64) -> Result<(), StepCheck> {
    if !(h.is_finite() && h > 0.0) {
        Err(StepCheck::NotPositive)
    } else if t + h == t {
        Err(StepCheck::BelowResolution)
    } else {
        Ok(())
    }
}

/// The one set of step checks, with their one wording ([`SimError::BadStep`]): the simulator
/// and the FMU's playback engine ask it; the FMU edges add only their own time check.
#[inline]
pub fn step_refusal(t: f64, h: f64) -> Result<(), SimError> {
    match check_step(t, h) {
        Ok(()) => Ok(()),
        Err(why) => Err(refusal(why, t, h)),
    }
}

#[cold]
#[inline(never)]
fn refusal(why: StepCheck, t: f64, h: f64) -> SimError {
    SimError::BadStep(match why {
        StepCheck::NotPositive => format!("communicationStepSize = {h} must be a finite number > 0"),
        // The step would not advance time: a caller would loop at a constant time.
        StepCheck::BelowResolution => {
            format!("communicationStepSize = {h} is below the resolution of the time {t} (t + h == t)")
        }
    })
}

/// Coordinates of the step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepKernel {
    /// Modal coordinates when A has a well-conditioned block-diagonal form, else dense.
    Auto,
    /// Always x coordinates with the dense 18×30 step (the fallback; for comparisons).
    Dense,
}

/// Largest accepted ‖A‖₁·h: beyond it the exponential needs more than ~40 squarings and its
/// Γ blocks overflow anyway (‖A‖₁ ≈ 2e4/s for the default model: h up to 5e7 s is accepted).
const MAX_NORM_H: f64 = 1e12;

/// Layout tag of the flat state (bump when the layout changes).
const STATE_TAG: f64 = 20_261_214.0;
/// tag, source, fingerprint (2), t, t_start, started, z (the state in the integrator's
/// coordinates), ζ, ζ̇.
const HEADER: usize = 7 + NX + 2 * NZETA;

/// The integrator: state x = [q; p] of `model::state_space`, inputs, time, caches.
/// Every allocation happens in [`SimulatorBuilder::build`]; `do_step`, `output`, `set_*` never allocate.
///
/// A 1 cm step under all six wheels at once lifts the vehicle as a whole: the dynamic kingpin
/// force F rings while the suspensions settle, then returns to zero (a uniform lift changes no
/// spring force at the new equilibrium):
///
/// ```
/// use kingpin::model::{Model, Params, F_INDEX};
/// use kingpin::sim::{RoadSource, Simulator};
///
/// let model = Model::new(&Params::default())?;
/// let mut sim = Simulator::builder(&model, RoadSource::SixInputs).build()?;
/// sim.do_step(1e-3)?; // at rest on the flat road
/// sim.set_inputs(&[0.01; 6])?;
/// let mut peak = 0.0_f64;
/// for _ in 0..30_000 {
///     sim.do_step(1e-3)?;
///     peak = peak.max(sim.output(F_INDEX).abs());
/// }
/// assert!(peak > 1e3, "the step excites the body: {peak} N");
/// assert!(sim.output(F_INDEX).abs() < 1e-6 * peak, "settled after 30 s");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Simulator {
    model: Model,
    source: RoadSource,
    road: Option<Box<dyn RoadSignal>>,
    t: f64,
    t_start: f64,
    /// False until the first step: x then follows the rest position on the current road.
    started: bool,
    /// The state in the integrator's coordinates: z = T⁻¹·x (modal) or x itself (dense).
    z: [f64; NX],
    basis: Option<Basis>,
    /// Road heights applied under the axles at t, and their slopes (the hold slopes; for
    /// road source 3 the road signal's slope at t). Where the road source applies an input (1:
    /// all six, 2: ζ_1) this is that input as set: its one copy.
    zeta: [f64; NZETA],
    zeta_dot: [f64; NZETA],
    /// The inputs set that the road source does not apply (2: ζ_2..ζ_6; 3: all six), kept
    /// and held like the others so that they read back as set ([`Simulator::inputs`]).
    unapplied: Hold,
    cache: StepCache,
    /// Per output: [c·T; d; d_v], y = c·x + d·ζ + d_v·ζ̇ = (c·T)·z + d·ζ + d_v·ζ̇.
    out_rows: Vec<OutRow>,
    /// K⁻¹·Kζ: static deflection per unit road height.
    rest_q: SMatrix<f64, NQ, NZETA>,
    delay: Option<DelayLine>,
    /// Largest substep of road source 3 (∞: none).
    substep_max: f64,
    fingerprint: [f64; 2],
    /// ‖A‖₁, for the step-size bound.
    a_norm: f64,
    /// The nonlinear part (the options of docs/nonlinear.md); None: the linear model, stepped exactly as before.
    nl: Option<Box<NlCore>>,
    /// Monitored rows and static tire loads of a linear simulator (for its tire forces).
    contact_lin: Option<Box<Contact>>,
}

/// One output's row of [`Simulator::output`].
struct OutRow {
    /// [c·T; d; d_v] (c alone in dense coordinates).
    w: [f64; NW],
    /// d or d_v has a nonzero entry: the road enters the output directly.
    direct: bool,
}

/// Tire and bump-stop forces at the current time ([`Simulator::contact_forces`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactForces {
    /// Total tire contact forces N_1..N_6 [N]. Linear model: N0_i + k_1i·u_1i + c_1i·u̇_1i,
    /// which may be negative (what the linear model cannot represent).
    pub N: [f64; NZETA],
    /// Bump-stop forces B_1..B_6 [N] (0 for a linear model).
    pub B: [f64; NZETA],
    /// Tire i is on the ground: N_i > 0.
    pub contact: [bool; NZETA],
}

pub(crate) fn overflow(h: f64) -> SimError {
    SimError::BadArgument(format!(
        "communicationStepSize h = {h} is too large: exp(A·h) overflows"
    ))
}

fn not_finite(name: &str, value: f64) -> SimError {
    SimError::BadArgument(format!("{name} = {value} is not a finite number"))
}

/// Road source 3 without its road signal.
fn no_road_signal() -> SimError {
    SimError::BadArgument("road_source 3 (generated road) needs a road profile".into())
}

/// Substep `i` of `count` substeps of `dt` from `t0` (the last ends at `t_next` exactly): the
/// road advanced to the substep's end and sampled there, ζ and ζ̇, and the chord slope from
/// `zeta` at its start.
#[allow(clippy::type_complexity)]
fn road_substep(
    road: &mut dyn RoadSignal,
    (t0, dt, t_next): (f64, f64, f64),
    (i, count): (u64, u64),
    zeta: &[f64; NZETA],
) -> Result<([f64; NZETA], [f64; NZETA], [f64; NZETA]), SimError> {
    let t_i = if i == count { t_next } else { t0 + i as f64 * dt };
    road.advance(t_i);
    let (z1, zd1) = sample_road(road, t_i)?;
    let slope = std::array::from_fn(|k| (z1[k] - zeta[k]) / dt);
    Ok((z1, zd1, slope))
}

/// ζ and ζ̇ of every axle at t from the road signal; Err naming the first non-finite one.
fn sample_road(p: &dyn RoadSignal, t: f64) -> Result<([f64; NZETA], [f64; NZETA]), SimError> {
    let (mut z, mut zd) = ([0.0; NZETA], [0.0; NZETA]);
    for k in 0..NZETA {
        (z[k], zd[k]) = p.sample(k, t);
        if !z[k].is_finite() {
            return Err(not_finite(&format!("road profile zeta_{}({t})", k + 1), z[k]));
        }
        if !zd[k].is_finite() {
            return Err(not_finite(
                &format!("road profile slope of zeta_{}({t})", k + 1),
                zd[k],
            ));
        }
    }
    Ok((z, zd))
}

/// Err naming `{what}_{k}` for the first non-finite value.
#[inline]
fn check_finite(values: &[f64], what: &str) -> Result<(), SimError> {
    if values.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    let k = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
    Err(not_finite(&format!("{what}_{}", k + 1), values[k]))
}

impl Simulator {
    /// Shorthand for [`Simulator::builder`] with a road signal (if any), a start time and the
    /// nonlinear options.
    pub fn new_nonlinear(
        model: &Model,
        source: RoadSource,
        road: Option<Box<dyn RoadSignal>>,
        t_start: f64,
        nl: &Nonlinear,
    ) -> Result<Simulator, SimError> {
        let b = Simulator::builder(model, source)
            .start_time(t_start)
            .nonlinear(nl);
        match road {
            Some(p) => b.road_signal(p),
            None => b,
        }
        .build()
    }

    /// Attaches the nonlinear step unless every option is off.
    fn with_nonlinear(mut self, model: &Model, nl: &Nonlinear) -> Simulator {
        if !nl.is_linear(&model.params) {
            self.nl = Some(Box::new(NlCore::new(model, nl, self.basis.as_ref())));
            self.contact_lin = None;
            self.fingerprint = self.compute_fingerprint();
        }
        self
    }

    /// True when the nonlinear step is used (some nonlinear option is on).
    pub fn is_nonlinear(&self) -> bool {
        self.nl.is_some()
    }

    /// Work units a communication step of the nonlinear step may take at most; 0 (the
    /// default): no budget. A step that would take more ends in an error naming
    /// `nonlinear_step_budget`, with the state as before it (docs/nonlinear.md, "Work budget").
    /// No effect on a linear simulator.
    pub fn set_nonlinear_step_budget(&mut self, budget: u64) {
        if let Some(c) = &mut self.nl {
            c.set_budget(budget);
        }
    }

    /// The budget of [`Simulator::set_nonlinear_step_budget`] (0: none, and for a linear simulator).
    pub fn nonlinear_step_budget(&self) -> u64 {
        self.nl.as_ref().map_or(0, |c| c.budget())
    }

    /// Work units of the last communication step of the nonlinear step (0 for a linear
    /// simulator), also of a step that ended at the budget (the work before it).
    pub fn last_step_work(&self) -> u64 {
        self.nl.as_ref().map_or(0, |c| c.step_work())
    }

    /// Counters of the nonlinear step (all zero for a linear simulator).
    pub fn nonlinear_stats(&self) -> NlStats {
        self.nl.as_ref().map_or(NlStats::default(), |c| c.stats)
    }

    fn contact(&self) -> &Contact {
        match (&self.nl, &self.contact_lin) {
            (Some(c), _) => c.contact(),
            (None, Some(c)) => c,
            (None, None) => unreachable!("every simulator has its contact rows"),
        }
    }

    /// Whether the tires may lift off (the nonlinear option `tire_liftoff`).
    pub fn tire_liftoff(&self) -> bool {
        self.nl.as_ref().is_some_and(|c| c.contact().ch.tire_liftoff)
    }

    /// Static tire loads N0_1..N0_6 [N] (sum: the total weight).
    pub fn static_tire_loads(&self) -> [f64; NZETA] {
        self.contact().ch.N0
    }

    /// Total tire forces, bump-stop forces and contact flags at the current time.
    pub fn contact_forces(&self) -> ContactForces {
        let c = self.contact();
        let (z, zeta, zd) = (&self.z, &self.zeta, &self.zeta_dot);
        let ch = &c.ch;
        let mut out = ContactForces {
            N: [0.0; NZETA],
            B: [0.0; NZETA],
            contact: [true; NZETA],
        };
        for i in 0..NZETA {
            let j = NZETA + i;
            let (u1, u1d) = (c.row(2 * j, z, zeta, zd), c.row(2 * j + 1, z, zeta, zd));
            let lin = ch.N0[i] + ch.k_tire[i] * u1 + ch.c_tire[i] * u1d;
            out.N[i] = lin + ch.tire(i, u1, u1d).value;
            out.contact[i] = out.N[i] > 0.0;
            if self.nl.is_some() {
                out.B[i] = ch.bump(i, c.row(2 * i, z, zeta, zd));
            }
        }
        out
    }

    /// Σ_j d_F[j]·w_j: what the residual forces add to F at the current state.
    fn nonlinear_f(&self) -> f64 {
        let Some(core) = &self.nl else { return 0.0 };
        core.f_term(&self.z, &self.zeta, &self.zeta_dot)
    }

    pub fn model(&self) -> &Model {
        &self.model
    }
    pub fn source(&self) -> RoadSource {
        self.source
    }
    pub fn time(&self) -> f64 {
        self.t
    }
    /// The state x = [q; p] at the current time.
    pub fn state(&self) -> [f64; NX] {
        match &self.basis {
            Some(b) => (b.T * nalgebra::SVector::from(self.z)).into(),
            None => self.z,
        }
    }
    /// True when steps run in modal coordinates (block-diagonal Φ); false: dense fallback.
    pub fn is_modal(&self) -> bool {
        self.basis.is_some()
    }

    /// External road heights [m] at the current time. Every road source keeps all six as
    /// set ([`Simulator::inputs`]) and applies those it uses: SixInputs all six,
    /// FrontAxleDelayed ζ_1, Generated none. A non-finite value is rejected with the name of
    /// the input, used or not.
    pub fn set_inputs(&mut self, zeta: &[f64; NZETA]) -> Result<(), SimError> {
        check_finite(zeta, "input zeta")?;
        self.set_finite_inputs(zeta);
        Ok(())
    }

    /// [`Simulator::set_inputs`] for values the caller has already checked finite: the FMU
    /// slave checks every value once, where it is set, and hands the simulator the checked
    /// inputs (the rig step's `fmi2SetReal`), so that the six values are not checked twice.
    #[inline]
    pub fn set_finite_inputs(&mut self, zeta: &[f64; NZETA]) {
        debug_assert!(zeta.iter().all(|v| v.is_finite()), "set_finite_inputs: {zeta:?}");
        match self.source {
            RoadSource::SixInputs => self.zeta = *zeta,
            RoadSource::FrontAxleDelayed => {
                self.zeta[0] = zeta[0];
                self.unapplied.zeta[1..].copy_from_slice(&zeta[1..]);
                self.refresh_delayed();
            }
            RoadSource::Generated => {
                self.unapplied.zeta = *zeta;
                return;
            }
        }
        if !self.started {
            self.rest_on_current_road();
        }
    }

    /// First-order-hold slopes dζ_i/dt [m/s] valid from the current time until the next step.
    /// They stay in force for later steps until set again (set zeros for a zero-order hold;
    /// [`Simulator::expire_slopes`]). Kept and applied as the inputs are.
    pub fn set_input_derivatives(&mut self, zeta_dot: &[f64; NZETA]) -> Result<(), SimError> {
        check_finite(zeta_dot, "derivative of input zeta")?;
        self.set_finite_input_derivatives(zeta_dot);
        Ok(())
    }

    /// [`Simulator::set_input_derivatives`] for slopes the caller has already checked finite
    /// (as [`Simulator::set_finite_inputs`]).
    #[inline]
    pub fn set_finite_input_derivatives(&mut self, zeta_dot: &[f64; NZETA]) {
        debug_assert!(
            zeta_dot.iter().all(|v| v.is_finite()),
            "set_finite_input_derivatives: {zeta_dot:?}"
        );
        match self.source {
            RoadSource::SixInputs => self.zeta_dot = *zeta_dot,
            RoadSource::FrontAxleDelayed => {
                self.zeta_dot[0] = zeta_dot[0];
                self.unapplied.zeta_dot[1..].copy_from_slice(&zeta_dot[1..]);
                self.refresh_delayed();
            }
            RoadSource::Generated => self.unapplied.zeta_dot = *zeta_dot,
        }
    }

    /// Refuses a non-finite value, naming `{what}_{k}` (the check of [`Simulator::set_inputs`]).
    pub fn check_inputs(values: &[f64; NZETA], what: &str) -> Result<(), SimError> {
        check_finite(values, what)
    }

    /// The inputs and slopes as set (held to the current time), whether the road source
    /// applies them or not.
    #[inline]
    pub fn inputs(&self) -> Hold {
        match self.source {
            RoadSource::SixInputs => Hold {
                zeta: self.zeta,
                zeta_dot: self.zeta_dot,
            },
            RoadSource::FrontAxleDelayed => {
                let mut h = self.unapplied;
                h.zeta[0] = self.zeta[0];
                h.zeta_dot[0] = self.zeta_dot[0];
                h
            }
            RoadSource::Generated => self.unapplied,
        }
    }

    /// The slopes end (FMI: input derivatives are for the next communication step only): a
    /// zero-order hold until new slopes are set.
    #[inline]
    pub fn expire_slopes(&mut self) {
        if self.inputs().has_slopes() {
            self.set_finite_input_derivatives(&[0.0; NZETA]);
        }
    }

    /// Road source 2: axle 1's current input into the line, and the axles whose interpolation
    /// uses it (only those with θ_k shorter than about a step) updated.
    fn refresh_delayed(&mut self) {
        if let Some(d) = &mut self.delay {
            d.set_head(self.zeta[0], self.zeta_dot[0]);
            d.fill(&mut self.zeta, &mut self.zeta_dot, true);
        }
    }

    /// Before the first step x follows the rest position on the current road (out of line:
    /// the rig's sets run after the first step).
    #[cold]
    #[inline(never)]
    fn rest_on_current_road(&mut self) {
        let n = &self.model.ss.N;
        let mut x = [0.0; NX];
        for i in 0..NQ {
            for k in 0..NZETA {
                x[i] += self.rest_q[(i, k)] * self.zeta[k];
                x[NQ + i] -= n[(i, k)] * self.zeta[k];
            }
        }
        self.z = match &self.basis {
            Some(b) => (b.T_inv * nalgebra::SVector::from(x)).into(),
            None => x,
        };
        if let Some(c) = &mut self.nl {
            c.invalidate();
        }
    }

    /// Advances by h > 0 (any h, may change every step). Never allocates. On error nothing
    /// changes. The inputs as set move along their hold, ζ ← ζ + ζ̇·h, used or not.
    pub fn do_step(&mut self, h: f64) -> Result<(), SimError> {
        step_refusal(self.t, h)?;
        if h * self.a_norm > MAX_NORM_H {
            return Err(SimError::BadArgument(format!(
                "communicationStepSize h = {h} is too large for an exact step (at most {:e} s)",
                MAX_NORM_H / self.a_norm
            )));
        }
        let t_next = self.t + h;
        let ends = match self.source {
            // The rig's case without copies: the applied road is the inputs' one copy.
            RoadSource::SixInputs => hold::ends(&self.zeta, &self.zeta_dot, h)?,
            _ => self.inputs().ends(h)?,
        };
        if let Some(d) = &self.delay {
            d.check()?;
        }
        if self.source == RoadSource::Generated {
            self.step_generated(h, t_next)?;
            self.unapplied.zeta = ends;
            return Ok(());
        }
        // The hold over [t, t + h]: value and slope per axle (the inputs' own hold).
        let slope = self.zeta_dot;
        if let Some(core) = &mut self.nl {
            core.begin_step(self.t);
            let mut z = self.z;
            let r = core.step(
                &mut self.cache,
                &self.model.ss,
                self.basis.as_ref(),
                h,
                &mut z,
                &self.zeta,
                &slope,
                self.t,
            );
            if let Err(e) = r {
                core.invalidate();
                return Err(e);
            }
            self.z = z;
        } else {
            let Some(g) = self.cache.get(&self.model.ss, self.basis.as_ref(), h) else {
                return Err(overflow(h));
            };
            let foh = slope.iter().any(|&s| s != 0.0);
            discretize::advance(g, &mut self.z, &self.zeta, &slope, foh, self.basis.is_some());
        }
        self.t = t_next;
        self.started = true;
        // ζ + ζ̇·h (road source 2: axle 1's; the others are filled from the delay line next).
        self.zeta = ends;
        if let Some(d) = &mut self.delay {
            // Axle 1 continues its held polynomial; axles 2..6 get the road at t_next − θ_k.
            d.advance(h, t_next, self.zeta[0], self.zeta_dot[0]);
            d.fill(&mut self.zeta, &mut self.zeta_dot, false);
            self.unapplied.zeta[1..].copy_from_slice(&ends[1..]);
        }
        Ok(())
    }

    /// Road source 3: the number of equal road substeps of a communication step h and their
    /// length (⌈h/δ_max⌉, h/count).
    fn road_substeps(&self, h: f64) -> Result<(u64, f64), SimError> {
        // A tolerance so that h = δ_max (up to rounding) stays one substep.
        let count = (h / self.substep_max * (1.0 - 1e-9)).ceil().max(1.0);
        if count > u32::MAX as f64 {
            return Err(SimError::BadArgument(format!(
                "communicationStepSize h = {h} needs {count:e} internal road substeps of at most {} s",
                self.substep_max
            )));
        }
        let count = count as u64;
        Ok((count, h / count as f64))
    }

    /// Computes now, before the run, every step matrix a communication step of h can use, and
    /// keeps them for the whole run (never evicted): a step of h then computes no exponential.
    /// That is the matrices of the step's base size (h; road source 3: its road substep
    /// h/count), and for the nonlinear step those of all its event substeps and halvings
    /// ([`nonlinear::step_sizes`]: base·2⁻ᵏ, k = 0..=8). Bit for bit the matrices a step would
    /// compute on its own. Another h later works as before: its matrices are computed in the
    /// steps that need them, in the LRU slots. Replaces an earlier preparation. Allocates (the
    /// pinned slots): call it outside the stepping loop ([`SimulatorBuilder::step_size`]).
    pub fn prepare_step_size(&mut self, h: f64) -> Result<(), SimError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(SimError::BadArgument(format!(
                "step size h = {h} to prepare must be a finite number > 0"
            )));
        }
        if h * self.a_norm > MAX_NORM_H {
            return Err(SimError::BadArgument(format!(
                "step size h = {h} to prepare is too large for an exact step (at most {:e} s)",
                MAX_NORM_H / self.a_norm
            )));
        }
        let base = match self.source {
            RoadSource::Generated => self.road_substeps(h)?.1,
            _ => h,
        };
        let (sizes, n) = match self.nl {
            Some(_) => nonlinear::step_sizes(base),
            None => {
                let mut one = [0.0; nonlinear::STEP_SIZES_MAX];
                one[0] = base;
                (one, 1)
            }
        };
        let sizes = &sizes[..n];
        let basis = self.basis.as_ref();
        self.cache
            .pin(&self.model.ss, basis, sizes)
            .ok_or_else(|| overflow(h))?;
        if let Some(core) = &mut self.nl {
            core.pin(sizes, basis).ok_or_else(|| overflow(h))?;
        }
        Ok(())
    }

    /// Road source 3: ⌈h/δ_max⌉ equal substeps, each a chord of the road signal. Works on copies
    /// and commits at the end, so that on error nothing changes.
    fn step_generated(&mut self, h: f64, t_next: f64) -> Result<(), SimError> {
        let (count, dt) = self.road_substeps(h)?;
        if self.nl.is_some() {
            let r = self.step_generated_nl(count, dt, t_next);
            if r.is_err() {
                if let Some(c) = &mut self.nl {
                    c.invalidate();
                }
                // The road signal advanced through the substeps taken: back to t, so that
                // the state is the one before the step (a step may be retried).
                if let Some(p) = &mut self.road {
                    p.seek(self.t);
                }
            }
            return r;
        }
        let Some(g) = self.cache.get(&self.model.ss, self.basis.as_ref(), dt) else {
            return Err(overflow(dt));
        };
        let Some(road) = self.road.as_mut() else {
            return Err(no_road_signal());
        };
        let (mut z, mut zeta, mut zeta_dot) = (self.z, self.zeta, self.zeta_dot);
        let modal = self.basis.is_some();
        for i in 1..=count {
            let (z1, zd1, slope) = road_substep(road.as_mut(), (self.t, dt, t_next), (i, count), &zeta)?;
            let foh = slope.iter().any(|&s| s != 0.0);
            discretize::advance(g, &mut z, &zeta, &slope, foh, modal);
            zeta = z1;
            zeta_dot = zd1;
        }
        self.commit_generated(z, (zeta, zeta_dot), t_next);
        Ok(())
    }

    /// `step_generated` through the nonlinear step (the same substeps and chords).
    fn step_generated_nl(&mut self, count: u64, dt: f64, t_next: f64) -> Result<(), SimError> {
        let (Some(road), Some(core)) = (self.road.as_mut(), self.nl.as_mut()) else {
            return Err(no_road_signal());
        };
        let (mut z, mut zeta, mut zeta_dot) = (self.z, self.zeta, self.zeta_dot);
        core.begin_step(self.t);
        for i in 1..=count {
            let (z1, zd1, slope) = road_substep(road.as_mut(), (self.t, dt, t_next), (i, count), &zeta)?;
            let t_sub = self.t + (i - 1) as f64 * dt;
            core.step(
                &mut self.cache,
                &self.model.ss,
                self.basis.as_ref(),
                dt,
                &mut z,
                &zeta,
                &slope,
                t_sub,
            )?;
            zeta = z1;
            zeta_dot = zd1;
        }
        self.commit_generated(z, (zeta, zeta_dot), t_next);
        Ok(())
    }

    /// The end of a step of road source 3, worked on copies: its state, the road at `t_next`.
    fn commit_generated(&mut self, z: [f64; NX], road: ([f64; NZETA], [f64; NZETA]), t_next: f64) {
        self.z = z;
        (self.zeta, self.zeta_dot) = road;
        self.t = t_next;
        self.started = true;
    }

    /// Number of outputs (`model.outputs.len()`).
    pub fn output_count(&self) -> usize {
        self.out_rows.len()
    }

    /// Value of output `index` of `model.outputs` at the current time (F is index 0).
    /// NaN for an index ≥ `output_count()`; `try_output` names the error instead.
    pub fn output(&self, index: usize) -> f64 {
        match self.out_rows.get(index) {
            Some(r) if index == F_INDEX && self.nl.is_some() => self.eval_row(r) + self.nonlinear_f(),
            Some(r) => self.eval_row(r),
            None => f64::NAN,
        }
    }

    pub fn try_output(&self, index: usize) -> Result<f64, SimError> {
        if index < self.out_rows.len() {
            return Ok(self.output(index));
        }
        self.out_rows.get(index).map(|r| self.eval_row(r)).ok_or_else(|| {
            SimError::BadArgument(format!(
                "output index {index} out of range (there are {} outputs)",
                self.out_rows.len()
            ))
        })
    }

    /// c·z + d·ζ + d_v·ζ̇ with six independent partial sums: a single running sum would be a
    /// 30-long chain of dependent additions, latency-bound at ~4× the cost. The road terms are
    /// skipped where d and d_v are zero (F and the body outputs: no direct feedthrough).
    #[inline]
    fn eval_row(&self, r: &OutRow) -> f64 {
        let mut acc = [0.0; NZETA];
        let mut add = |coef: &[f64], vals: &[f64]| {
            for (l, a) in acc.iter_mut().enumerate() {
                *a += coef[l] * vals[l];
            }
        };
        for c in 0..NX / NZETA {
            add(&r.w[NZETA * c..], &self.z[NZETA * c..]);
        }
        if r.direct {
            add(&r.w[NX..], &self.zeta);
            add(&r.w[NX + NZETA..], &self.zeta_dot);
        }
        (acc[0] + acc[1]) + (acc[2] + acc[3]) + (acc[4] + acc[5])
    }

    /// Road heights actually applied under each axle at the current time.
    pub fn applied_road(&self) -> [f64; NZETA] {
        self.zeta
    }
    /// Their slopes dζ_k/dt [m/s] (the hold slopes; road source 3: the road signal's slopes).
    pub fn applied_road_slopes(&self) -> [f64; NZETA] {
        self.zeta_dot
    }
    /// Matrix exponentials of the linear step computed so far (one per step-size cache miss,
    /// and one per size of [`Simulator::prepare_step_size`]).
    pub fn discretizations_computed(&self) -> u64 {
        self.cache.misses()
    }

    /// Length of the flat state vector (x, time, inputs, delay-line history...).
    pub fn state_len(&self) -> usize {
        HEADER + self.delay.as_ref().map_or(0, |d| d.state_len())
    }

    /// Writes the complete mutable state into `out`, which must hold `state_len()` values;
    /// otherwise nothing is written and the error names the expected length.
    pub fn write_state(&self, out: &mut [f64]) -> Result<(), SimError> {
        if out.len() != self.state_len() {
            return Err(self.length_error(out.len()));
        }
        out[0] = STATE_TAG;
        out[1] = self.source.code() as f64;
        out[2] = self.fingerprint[0];
        out[3] = self.fingerprint[1];
        out[4] = self.t;
        out[5] = self.t_start;
        out[6] = self.started as u8 as f64;
        out[7..7 + NX].copy_from_slice(&self.z);
        out[7 + NX..7 + NX + NZETA].copy_from_slice(&self.zeta);
        out[7 + NX + NZETA..HEADER].copy_from_slice(&self.zeta_dot);
        if let Some(d) = &self.delay {
            d.write(&mut out[HEADER..]);
        }
        Ok(())
    }

    fn length_error(&self, len: usize) -> SimError {
        SimError::BadArgument(format!("state has {len} values, expected {}", self.state_len()))
    }

    /// Restores a state written by `write_state` of a simulator built with the same model and
    /// configuration. Err if the length does not match, the state comes from another
    /// configuration, or it is corrupt; on error nothing changes.
    pub fn read_state(&mut self, state: &[f64]) -> Result<(), SimError> {
        if state.len() != self.state_len() {
            return Err(self.length_error(state.len()));
        }
        if state[0] != STATE_TAG {
            return Err(SimError::BadArgument(
                "FMU state: not a kingpin simulator state".into(),
            ));
        }
        if state[1] != self.source.code() as f64 || state[2..4] != self.fingerprint {
            return Err(SimError::BadArgument(
                "FMU state was saved with other parameters or another road_source".into(),
            ));
        }
        if !state[4..HEADER].iter().all(|v| v.is_finite()) || !(state[6] == 0.0 || state[6] == 1.0) {
            return Err(SimError::BadArgument("FMU state: corrupt values".into()));
        }
        let (t, t_start) = (state[4], state[5]);
        if t < t_start {
            return Err(SimError::BadArgument("FMU state: time before start time".into()));
        }
        if let Some(d) = &mut self.delay {
            d.read(&state[HEADER..], t, t_start)?;
        }
        if let Some(p) = &mut self.road {
            p.seek(t);
        }
        self.t = t;
        self.t_start = t_start;
        self.started = state[6] == 1.0;
        self.z.copy_from_slice(&state[7..7 + NX]);
        self.zeta.copy_from_slice(&state[7 + NX..7 + NX + NZETA]);
        self.zeta_dot.copy_from_slice(&state[7 + NX + NZETA..HEADER]);
        if let Some(c) = &mut self.nl {
            c.invalidate();
        }
        Ok(())
    }

    /// FNV-1a over everything that must match for a state to be valid here.
    fn compute_fingerprint(&self) -> [f64; 2] {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |v: f64| {
            for b in v.to_bits().to_le_bytes() {
                h ^= b as u64;
                h = h.wrapping_mul(0x0100_0000_01b3);
            }
        };
        self.model.ss.A.iter().for_each(|&v| eat(v));
        self.model.ss.B.iter().for_each(|&v| eat(v));
        self.model.params.delays().iter().for_each(|&v| eat(v));
        eat(self.source.code() as f64);
        eat(self.basis.is_some() as u8 as f64);
        eat(self.state_len() as f64);
        if let Some(c) = &self.nl {
            let ch = &c.contact().ch;
            eat(ch.tire_liftoff as u8 as f64);
            for v in [ch.gap_c, ch.gap_r, ch.k_bs, ch.dc_reb, ch.F_fr].iter().flatten() {
                eat(*v);
            }
            eat(ch.v_fr);
        }
        [(h >> 32) as f64, (h & 0xffff_ffff) as f64]
    }
}
