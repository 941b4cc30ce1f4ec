//! The version-neutral slave: one FMU instance's parameters, inputs, the prepared model and
//! engine, the calculated values, the snapshot and logging. Safe code, no FMI function names:
//! the edition adapters (`fmi2/`, `fmi3/`) hold the C ABI, their standard's state machine and
//! the names in messages, and call these methods. Errors are structured ([`Error`]: the
//! variable, the message, whether the instance can go on); the adapter puts its function name
//! in front.
#![allow(non_snake_case)]

pub mod config;
pub mod log;

pub use super::own::CalcValues;
pub use config::{build_engine, road_signal, Config, Experiment, MAX_PERIODIC_BYTES};
pub use log::{Error, Log, LogSink, PreparedMessage, Result, Status};

use super::engine::Engine;
use super::own;
use super::variables::{self, Binding, Causality, VarType, Variable};
use crate::model::{Model, Nonlinear, F_INDEX, NZETA};
use crate::prepared::PreparedModel;
use crate::sim::hold::all_finite;
use crate::sim::{step_refusal, Hold, SimError};
use config::wrap_warning;
use log::err;

/// The value reference of zeta_1; zeta_k is INPUT_VR + k - 1 (frozen value references; the
/// test below checks the mapping against the table).
const INPUT_VR: u32 = super::vr::KINGPIN_VR_zeta_1;
/// zeta_1..zeta_6 in order: the rig's contiguous run of input value references.
const ALL_INPUT_VRS: [u32; NZETA] = {
    let mut v = [0; NZETA];
    let mut k = 0;
    while k < NZETA {
        v[k] = INPUT_VR + k as u32;
        k += 1;
    }
    v
};

/// Every value reference is an input's (no branch per value).
#[inline]
fn input_slots_ok(vrs: &[u32; NZETA]) -> bool {
    vrs.iter()
        .fold(true, |ok, vr| ok & ((vr.wrapping_sub(INPUT_VR) as usize) < NZETA))
}

/// What an edition calls the things the slave's messages mention.
#[derive(Debug)]
pub struct Edition {
    /// "fmi2ExitInitializationMode" / "fmi3ExitInitializationMode".
    pub exit_initialization_mode: &'static str,
    /// The standard's name of a variable type: "Real" / "Float64", "Integer" / "Int32".
    pub type_name: fn(VarType) -> &'static str,
    /// Whether the edition has input derivatives (FMI 2: first-order hold; FMI 3: none, inputs
    /// are held constant over a step).
    pub input_derivatives: bool,
}

/// What depends on the parameters only: built on demand, dropped when a parameter changes.
struct Prepared {
    /// The model with its one Schur decomposition and modal form, shared by the calculated
    /// values, the generated road and the engine (`crate::prepared`).
    model: Box<PreparedModel>,
    calc: Option<CalcValues>,
    engine: Option<Box<Engine>>,
    /// Logged by the step when a periodic road starts to repeat.
    wrap_warning: Option<PreparedMessage>,
}

/// A copy of the complete instance state (GetFMUState).
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// The adapter's state-machine state (its own bit code; editions use disjoint codes, so a
    /// state of one edition is refused by the other).
    pub state: u32,
    pub cfg: Config,
    pub zeta: [f64; NZETA],
    pub zeta_dot: [f64; NZETA],
    pub t_start: f64,
    /// The stop time, if defined (it sets a periodic road's df).
    pub t_stop: Option<f64>,
    pub time: f64,
    pub last_step: Status,
    /// `Engine::write_state`, when the engine exists.
    pub sim: Option<Vec<f64>>,
}

/// Tolerance for matching currentCommunicationPoint with the FMU's time: masters accumulate
/// t += h with rounding noise.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

pub struct Slave {
    edition: &'static Edition,
    vars: variables::Lookup,
    pub log: Log,
    cfg: Config,
    /// The inputs as set while there is no engine; the engine holds them once it is built
    /// (their one copy, [`Slave::inputs`]) and hands them back here when it is dropped.
    pending: Hold,
    t_start: f64,
    t_stop: Option<f64>,
    time: f64,
    last_step: Status,
    prepared: Option<Prepared>,
}

/// The model of `cfg`, built once per parameter set (ExitInitializationMode builds it, so
/// that is where a set that breaks the stability rule of `crate::model::stability` is refused; the
/// message names what changed from the FMU's default start values).
fn prepare(cfg: &Config) -> Result<PreparedModel> {
    let model = PreparedModel::new(&cfg.effective_params()?).map_err(|e| Error::new(e.to_string()))?;
    let defaults = Config::default().params;
    model
        .check_stable(Some((&defaults, "the FMU's default start values")))
        .map_err(|e| Error::new(e.to_string()))?;
    Ok(model)
}

impl Slave {
    pub fn new(edition: &'static Edition, log: Log) -> Slave {
        Slave {
            edition,
            vars: variables::Lookup::get(),
            log,
            cfg: Config::default(),
            pending: Hold::default(),
            t_start: 0.0,
            t_stop: None,
            time: 0.0,
            last_step: Status::Ok,
            prepared: None,
        }
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        if !start_time.is_finite() {
            return err(format!("startTime = {start_time} is not a finite number"));
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return err(format!(
                    "stopTime = {stop} must be a finite number >= startTime = {start_time}"
                ));
            }
        }
        self.t_start = start_time;
        self.t_stop = stop_time;
        self.time = start_time;
        Ok(())
    }

    /// Builds the model, the calculated parameters and the engine; on error nothing is
    /// entered, so that the adapter can stay in Initialization Mode and the parameter can be
    /// corrected.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.calc()?;
        self.engine()?;
        self.time = self.t_start;
        Ok(())
    }

    /// Back to the state after instantiation (parameters at their defaults).
    pub fn reset(&mut self) {
        self.cfg = Config::default();
        self.pending = Hold::default();
        self.t_start = 0.0;
        self.t_stop = None;
        self.time = 0.0;
        self.last_step = Status::Ok;
        self.prepared = None;
    }

    // The builders are out of line and cold: Model and Simulator are large, and inlined into
    // the accessors their stack frames (tens of KB, probed page by page) would be paid on
    // every get.
    fn prepared(&mut self) -> Result<&mut Prepared> {
        if self.prepared.is_none() {
            self.build_prepared()?;
        }
        Ok(self.prepared.as_mut().expect("built above"))
    }

    #[cold]
    #[inline(never)]
    fn build_prepared(&mut self) -> Result<()> {
        let model = prepare(&self.cfg)?;
        self.prepared = Some(Prepared {
            model: Box::new(model),
            calc: None,
            engine: None,
            wrap_warning: None,
        });
        Ok(())
    }

    fn calc(&mut self) -> Result<CalcValues> {
        if let Some(c) = self.prepared.as_ref().and_then(|p| p.calc) {
            return Ok(c);
        }
        self.build_calc()
    }

    #[cold]
    #[inline(never)]
    fn build_calc(&mut self) -> Result<CalcValues> {
        self.prepared()?;
        let p = self.prepared.as_mut().expect("prepared above");
        let c = CalcValues::compute(&self.cfg, &p.model)?;
        p.calc = Some(c);
        Ok(c)
    }

    /// The engine (integrator or playback), built on first use.
    fn engine(&mut self) -> Result<&mut Engine> {
        if self.prepared.as_ref().map_or(true, |p| p.engine.is_none()) {
            self.build_engine()?;
        }
        Ok(self
            .prepared
            .as_mut()
            .and_then(|p| p.engine.as_deref_mut())
            .expect("built above"))
    }

    #[cold]
    #[inline(never)]
    fn build_engine(&mut self) -> Result<()> {
        self.prepared()?;
        let exp = self.experiment();
        let p = self.prepared.as_mut().expect("prepared above");
        let mut sim = build_engine(&self.cfg, &p.model, &exp)?;
        sim.set_inputs(&self.pending.zeta)
            .map_err(|e| Error::new(e.to_string()))?;
        sim.set_input_derivatives(&self.pending.zeta_dot)
            .map_err(|e| Error::new(e.to_string()))?;
        p.wrap_warning = wrap_warning(&sim, &self.cfg);
        p.engine = Some(Box::new(sim));
        Ok(())
    }

    /// The engine if it is built (no build: the rig's sets must not build one).
    #[inline]
    fn built_engine(&mut self) -> Option<&mut Engine> {
        self.prepared.as_mut().and_then(|p| p.engine.as_deref_mut())
    }

    #[inline]
    fn engine_if_built(&self) -> Option<&Engine> {
        self.prepared.as_ref().and_then(|p| p.engine.as_deref())
    }

    /// The inputs as set: the engine's, or the pending ones before it is built.
    #[inline]
    fn inputs(&self) -> Hold {
        match self.engine_if_built() {
            Some(e) => e.inputs(),
            None => self.pending,
        }
    }

    /// Checked inputs (and slopes) into their one copy.
    #[inline]
    fn store_inputs(&mut self, zeta: &[f64; NZETA]) {
        match self.built_engine() {
            Some(e) => e.set_finite_inputs(zeta),
            None => self.pending.zeta = *zeta,
        }
    }

    #[inline]
    fn store_input_derivatives(&mut self, zeta_dot: &[f64; NZETA]) {
        match self.built_engine() {
            Some(e) => e.set_finite_input_derivatives(zeta_dot),
            None => self.pending.zeta_dot = *zeta_dot,
        }
    }

    /// Drops what depends on the parameters; the inputs stay as set.
    fn drop_prepared(&mut self) {
        self.pending = self.inputs();
        self.prepared = None;
    }

    fn experiment(&self) -> Experiment {
        Experiment {
            t_start: self.t_start,
            t_stop: self.t_stop,
        }
    }

    #[inline]
    fn lookup(&self, ty: VarType, vr: u32) -> Result<&'static Variable> {
        match self.vars.find(ty, vr) {
            Some(v) => Ok(v),
            None => Err(self.not_found(ty, vr)),
        }
    }

    /// The message of a failed [`Slave::lookup`] (out of line: the getters' path stays short).
    #[cold]
    #[inline(never)]
    fn not_found(&self, ty: VarType, vr: u32) -> Error {
        {
            let other = variables::table().iter().find(|v| v.vr == vr);
            let name = self.edition.type_name;
            Error::new(match other {
                Some(v) => format!(
                    "value reference {vr} is {} of type {}, not {}",
                    v.name,
                    name(v.ty),
                    name(ty)
                ),
                None => format!("unknown value reference {vr}"),
            })
        }
    }

    /// The value of `v`; never NaN or infinite (an error names the reason instead), except a
    /// bump-stop gap, whose +inf is its value "no stop" (the start value `INF`).
    fn value(&mut self, v: &Variable) -> Result<f64> {
        let x = self.raw_value(v)?;
        let inf_ok =
            matches!(v.binding, Binding::Nonlinear(i) if Nonlinear::FIELDS[i].kind.admits_infinity());
        if !(x.is_finite() || (inf_ok && x == f64::INFINITY)) {
            return err(format!(
                "{} = {x} is not finite: the parameters are numerically out of range",
                v.name
            ));
        }
        Ok(x)
    }

    fn raw_value(&mut self, v: &Variable) -> Result<f64> {
        Ok(match v.binding {
            Binding::Input(k) => self.inputs().zeta[k],
            Binding::Output(i) => self.engine()?.output(i),
            Binding::FmuOutput(row, k) => {
                let (engine, model) = self.engine_and_model()?;
                (own::OUTPUTS[row].get)(engine, model, k)
            }
            Binding::Calculated(row, k) => (own::CALCULATED[row].get)(&self.calc()?, k),
            _ => self.cfg.value(v).expect("a parameter binding"),
        })
    }

    /// The engine (built on first use) and the model it runs.
    fn engine_and_model(&mut self) -> Result<(&Engine, &Model)> {
        self.engine()?;
        let p = self.prepared.as_ref().expect("built with the engine");
        Ok((p.engine.as_deref().expect("built above"), &p.model.model))
    }

    /// Boolean values; an error names the variable it failed on.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<()> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(VarType::Boolean, *vr)?;
            *o = self.value(v).map_err(|e| Error {
                variable: Some(&v.name),
                ..e
            })? != 0.0;
        }
        Ok(())
    }

    /// Sets Boolean values in order; on error the values before it stay set.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool], locked: Option<&str>) -> Result<()> {
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(VarType::Boolean, *vr)?;
            self.set_value(v, *x as u8 as f64, locked)?;
        }
        Ok(())
    }

    /// Real (Float64) values; an error names the variable it failed on.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(VarType::Real, *vr)?;
            // The rig's get: an output of a built engine, finite. Anything else (a build, an
            // error to name) takes the general path.
            if let (Binding::Output(i), Some(e)) = (v.binding, self.engine_if_built()) {
                let x = e.output(i);
                if x.is_finite() {
                    *o = x;
                    continue;
                }
            }
            *o = self.value(v).map_err(|e| Error {
                variable: Some(&v.name),
                ..e
            })?;
        }
        Ok(())
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(VarType::Integer, *vr)?;
            *o = self.value(v)? as i32;
        }
        Ok(())
    }

    /// `locked`: None while fixed parameters may be set, else the adapter's state name.
    fn set_value(&mut self, v: &'static Variable, x: f64, locked: Option<&str>) -> Result<()> {
        match v.causality {
            Causality::Input => {
                let Binding::Input(k) = v.binding else {
                    unreachable!("inputs bind to Input")
                };
                if !x.is_finite() {
                    return err(format!("input {} = {x} is not a finite number", v.name));
                }
                let mut zeta = self.inputs().zeta;
                zeta[k] = x;
                self.store_inputs(&zeta);
                Ok(())
            }
            Causality::Parameter => {
                if let Some(state) = locked {
                    return err(format!(
                        "parameter {} has variability fixed: it can only be set before {} (state is {state})",
                        v.name, self.edition.exit_initialization_mode
                    ));
                }
                self.cfg.set(v, x)?;
                self.drop_prepared();
                Ok(())
            }
            c => err(format!(
                "{} has causality {} and cannot be set",
                v.name,
                c.as_str()
            )),
        }
    }

    /// Sets Real (Float64) values in order; on error the values before it stay set.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64], locked: Option<&str>) -> Result<()> {
        if self.set_input_batch(vrs, values) {
            return Ok(());
        }
        self.set_real_each(vrs, values, locked)
    }

    /// The general path of [`Slave::set_real`]: one value at a time, each error named.
    #[inline(never)]
    fn set_real_each(&mut self, vrs: &[u32], values: &[f64], locked: Option<&str>) -> Result<()> {
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(VarType::Real, *vr)?;
            self.set_value(v, *x, locked)?;
        }
        Ok(())
    }

    /// The rig step's set: when every value reference is an input (zeta_k = INPUT_VR + k - 1)
    /// and every value finite, checked once for the batch without a branch per value, the
    /// values are stored in one pass and handed to the engine as checked values (true): the
    /// one check of each value. Otherwise nothing is stored (false) and the general path,
    /// which names what is wrong, runs instead: the same checks, the same result. Any state
    /// may set inputs, so the adapter can try this before it works out its `locked` state.
    #[inline(always)]
    pub fn set_input_batch(&mut self, vrs: &[u32], values: &[f64]) -> bool {
        if let (Ok(v), Ok(x)) = (<&[u32; NZETA]>::try_from(vrs), <&[f64; NZETA]>::try_from(values)) {
            // The rig's call: all six, usually the contiguous run zeta_1..zeta_6.
            if !(input_slots_ok(v) & all_finite(x)) {
                return false;
            }
            if *v == ALL_INPUT_VRS {
                self.store_inputs(x);
            } else {
                let mut zeta = self.inputs().zeta;
                for (vr, x) in v.iter().zip(x) {
                    zeta[(vr - INPUT_VR) as usize] = *x;
                }
                self.store_inputs(&zeta);
            }
        } else {
            let n = vrs.len().min(values.len());
            let (vrs, values) = (&vrs[..n], &values[..n]);
            let mut ok = n > 0;
            for (vr, x) in vrs.iter().zip(values) {
                ok &= (vr.wrapping_sub(INPUT_VR) as usize) < NZETA;
                ok &= x.is_finite();
            }
            if !ok {
                return false;
            }
            let mut zeta = self.inputs().zeta;
            for (vr, x) in vrs.iter().zip(values) {
                zeta[(vr - INPUT_VR) as usize] = *x;
            }
            self.store_inputs(&zeta);
        }
        true
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32], locked: Option<&str>) -> Result<()> {
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(VarType::Integer, *vr)?;
            self.set_value(v, *x as f64, locked)?;
        }
        Ok(())
    }

    /// First-order hold: dζ/dt of inputs for the next communication step (order 1 only).
    #[inline]
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<()> {
        if self.edition.input_derivatives && self.set_input_derivative_batch(vrs, orders, values) {
            return Ok(());
        }
        self.set_real_input_derivatives_each(vrs, orders, values)
    }

    /// The rig step's derivatives: all six inputs, order 1, finite, checked once for the batch
    /// and handed to the engine as checked values (true); otherwise nothing is stored (false)
    /// and the general path names what is wrong.
    #[inline]
    fn set_input_derivative_batch(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> bool {
        let (Ok(v), Ok(o), Ok(x)) = (
            <&[u32; NZETA]>::try_from(vrs),
            <&[i32; NZETA]>::try_from(orders),
            <&[f64; NZETA]>::try_from(values),
        ) else {
            return false;
        };
        if !(input_slots_ok(v) & (*o == [1; NZETA]) & all_finite(x)) {
            return false;
        }
        if *v == ALL_INPUT_VRS {
            self.store_input_derivatives(x);
        } else {
            let mut zeta_dot = self.inputs().zeta_dot;
            for (vr, x) in v.iter().zip(x) {
                zeta_dot[(vr - INPUT_VR) as usize] = *x;
            }
            self.store_input_derivatives(&zeta_dot);
        }
        true
    }

    #[inline(never)]
    fn set_real_input_derivatives_each(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<()> {
        if !self.edition.input_derivatives {
            return err("this FMI edition has no input derivatives (inputs are held over a step)".into());
        }
        // As set_real: on error the derivatives before it stay set.
        for ((vr, order), x) in vrs.iter().zip(orders).zip(values) {
            self.set_derivative(*vr, *order, *x)?;
        }
        Ok(())
    }

    /// One derivative of [`Slave::set_real_input_derivatives`], checked and stored.
    fn set_derivative(&mut self, vr: u32, order: i32, x: f64) -> Result<()> {
        let v = self.lookup(VarType::Real, vr)?;
        let Binding::Input(k) = v.binding else {
            return err(format!(
                "{} has causality {}; only inputs take derivatives",
                v.name,
                v.causality.as_str()
            ));
        };
        if order != 1 {
            return err(format!(
                "order {order} for {}: only first derivatives (order 1) are supported",
                v.name
            ));
        }
        if !x.is_finite() {
            return err(format!("derivative of {} = {x} is not a finite number", v.name));
        }
        let mut zeta_dot = self.inputs().zeta_dot;
        zeta_dot[k] = x;
        self.store_input_derivatives(&zeta_dot);
        Ok(())
    }

    /// Co-Simulation's step from the master's communication point t_c over h: t_c must be the
    /// FMU's time ([`Slave::check_communication_point`]), the engine advances by h, and the
    /// FMU's time becomes t_c + h (the master's clock). Allocates nothing on success. Warning:
    /// a periodic road started to repeat in this step (logged once). An error with `failed`
    /// set means the integration failed and the instance cannot go on.
    pub fn do_step(&mut self, t_c: f64, h: f64) -> Result<Status> {
        self.check_communication_point(t_c, h)?;
        let Some(p) = self.prepared.as_mut() else {
            return err("no integrator (internal error)".into());
        };
        let Some(sim) = p.engine.as_mut() else {
            return err("no integrator (internal error)".into());
        };
        // The engine checks h on its own time and the inputs' hold, steps, holds the inputs to
        // the new time and lets their slopes expire (FMI 2.0: derivatives are for one step).
        match sim.do_step(h) {
            Ok(()) => {}
            Err(SimError::BadStep(m)) => return err(m),
            Err(e) => {
                self.last_step = Status::Error;
                return Err(Error::failed(e.to_string()));
            }
        }
        // A diverged integration (numerically absurd parameters or step size) ends the run
        // here instead of returning NaN outputs later. One output evaluation, no allocation.
        let F = sim.output(F_INDEX);
        if !F.is_finite() {
            self.last_step = Status::Error;
            return Err(Error::failed(format!(
                "the integration from t = {t_c} over h = {h} s gave F = {F}: the parameters or the step size are numerically out of range"
            )));
        }
        let mut status = Status::Ok;
        if sim.take_wrap() {
            status = Status::Warning;
            if let Some(m) = p.wrap_warning.as_ref() {
                self.log.warning_prepared(m);
            }
        }
        self.time = t_c + h;
        self.last_step = status;
        Ok(status)
    }

    /// Co-Simulation's rule for a step: t_c is the FMU's time (within the rounding of a master
    /// that accumulates t += h), and the step is one the engine can take from t_c. The checks
    /// are on the master's communication point: the FMU's time becomes t_c + h, which must
    /// move even where the integrator's own time (within the tolerance) would.
    #[inline]
    fn check_communication_point(&self, t_c: f64, h: f64) -> Result<()> {
        let tol = time_tolerance(self.time);
        if !t_c.is_finite() || (t_c - self.time).abs() > tol {
            return err(format!(
                "currentCommunicationPoint = {t_c} does not match the FMU time {} (tolerance {tol:e} s)",
                self.time
            ));
        }
        step_refusal(t_c, h).or_else(|e| err(e.to_string()))
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The stop time of the experiment, if defined.
    pub fn stop_time(&self) -> Option<f64> {
        self.t_stop
    }

    pub fn last_step_status(&self) -> Status {
        self.last_step
    }

    /// GetFMUState into a new snapshot, with the adapter's `state`.
    pub fn snapshot(&self, state: u32) -> Snapshot {
        self.snapshot_reusing(state, Vec::new())
    }

    /// GetFMUState into an earlier snapshot, overwritten in place: its engine buffer is reused.
    pub fn snapshot_into(&self, state: u32, into: &mut Snapshot) {
        let buf = into.sim.take().unwrap_or_default();
        *into = self.snapshot_reusing(state, buf);
    }

    /// The snapshot, with the engine's state (if the engine exists) written into `buf`.
    fn snapshot_reusing(&self, state: u32, buf: Vec<f64>) -> Snapshot {
        let inputs = self.inputs();
        Snapshot {
            state,
            cfg: self.cfg.clone(),
            zeta: inputs.zeta,
            zeta_dot: inputs.zeta_dot,
            t_start: self.t_start,
            t_stop: self.t_stop,
            time: self.time,
            last_step: self.last_step,
            sim: self.engine_if_built().map(|sim| engine_state(sim, buf)),
        }
    }

    /// SetFMUState: the instance continues exactly where the snapshot was taken (the adapter
    /// takes `s.state` on success). Whatever can fail is checked or built on the side first:
    /// a refused snapshot leaves the instance as it was, never partly restored (an error with
    /// `failed` set is the one unreachable exception).
    pub fn restore(&mut self, s: &Snapshot) -> Result<()> {
        let same_setup = s.cfg == self.cfg && s.t_start == self.t_start && s.t_stop == self.t_stop;
        match (&s.sim, same_setup) {
            (Some(x), true) if self.engine_if_built().is_some() => self.restore_engine_in_place(s, x)?,
            (Some(x), true) => self.restore_engine_on_prepared(s, x)?,
            (Some(x), false) => self.restore_engine_on_new_model(s, x)?,
            // The snapshot was taken before the engine was built.
            (None, true) => {
                if let Some(p) = self.prepared.as_mut() {
                    p.engine = None;
                }
            }
            (None, false) => self.prepared = None,
        }
        self.adopt_setup_and_time(s);
        Ok(())
    }

    /// The same setup and a built engine: the engine reads the state (it checks everything
    /// first and changes nothing on error), then takes the snapshot's inputs.
    fn restore_engine_in_place(&mut self, s: &Snapshot, x: &[f64]) -> Result<()> {
        let sim = self
            .built_engine()
            .expect("restore checked that the engine is built");
        fits(sim, x)?;
        sim.read_state(x).map_err(|e| misfit(e.to_string()))?;
        let r = sim
            .set_inputs(&s.zeta)
            .and_then(|_| sim.set_input_derivatives(&s.zeta_dot));
        if let Err(e) = r {
            // Not reachable (the inputs were checked when set or deserialized); the
            // integrator is half restored, so the instance must not go on.
            return Err(Error {
                failed: true,
                ..misfit(e.to_string())
            });
        }
        Ok(())
    }

    /// The same setup, no engine yet: the engine is built on the prepared model (prepared
    /// first if need be; it stays prepared when the engine is refused).
    fn restore_engine_on_prepared(&mut self, s: &Snapshot, x: &[f64]) -> Result<()> {
        let p = self.prepared()?;
        let sim = engine_from_snapshot(&p.model, s, x)?;
        p.wrap_warning = wrap_warning(&sim, &s.cfg);
        p.engine = Some(Box::new(sim));
        Ok(())
    }

    /// Another setup: the snapshot's model and engine are built on the side and replace the
    /// prepared ones only when both succeed.
    fn restore_engine_on_new_model(&mut self, s: &Snapshot, x: &[f64]) -> Result<()> {
        let model = Box::new(prepare(&s.cfg)?);
        let sim = engine_from_snapshot(&model, s, x)?;
        self.prepared = Some(Prepared {
            model,
            calc: None,
            wrap_warning: wrap_warning(&sim, &s.cfg),
            engine: Some(Box::new(sim)),
        });
        Ok(())
    }

    /// The snapshot's parameters, experiment, inputs, time and last step status (the last,
    /// infallible part of a restore).
    fn adopt_setup_and_time(&mut self, s: &Snapshot) {
        self.cfg = s.cfg.clone();
        self.t_start = s.t_start;
        self.t_stop = s.t_stop;
        // A restored engine was given s's inputs; without one they wait here.
        self.pending = Hold {
            zeta: s.zeta,
            zeta_dot: s.zeta_dot,
        };
        self.time = s.time;
        self.last_step = s.last_step;
    }
}

/// The engine's state in `buf`, resized to its `state_len()` first, so that `write_state`
/// cannot fail; if it ever did, the panic reaches the adapter's guard and the call returns an
/// error (never a silently empty state).
fn engine_state(sim: &Engine, mut buf: Vec<f64>) -> Vec<f64> {
    buf.resize(sim.state_len(), 0.0);
    sim.write_state(&mut buf)
        .expect("the engine state buffer has state_len() values");
    buf
}

/// A snapshot's engine: built for its setup on `model`, with its state and inputs.
fn engine_from_snapshot(model: &PreparedModel, s: &Snapshot, x: &[f64]) -> Result<Engine> {
    let exp = Experiment {
        t_start: s.t_start,
        t_stop: s.t_stop,
    };
    let mut sim = build_engine(&s.cfg, model, &exp)?;
    fits(&sim, x)?;
    sim.read_state(x)
        .and_then(|_| sim.set_inputs(&s.zeta))
        .and_then(|_| sim.set_input_derivatives(&s.zeta_dot))
        .map_err(|e| misfit(e.to_string()))?;
    Ok(sim)
}

/// A snapshot that does not fit the instance's configuration.
fn misfit(e: String) -> Error {
    Error::new(format!("FMU state does not fit this configuration: {e}"))
}

/// The snapshot's engine state `x` has as many values as `sim` needs.
fn fits(sim: &Engine, x: &[f64]) -> Result<()> {
    if x.len() == sim.state_len() {
        Ok(())
    } else {
        Err(misfit(format!(
            "integrator state has {} values, the integrator needs {}",
            x.len(),
            sim.state_len()
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_input_batch_maps_value_references_as_the_table_does() {
        for v in variables::table() {
            let batch = (v.vr.wrapping_sub(INPUT_VR) as usize) < NZETA;
            assert_eq!(batch, v.causality == Causality::Input, "{}", v.name);
            if let Binding::Input(k) = v.binding {
                assert_eq!((v.vr - INPUT_VR) as usize, k, "{}", v.name);
            }
        }
    }
}
