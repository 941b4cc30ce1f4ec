//! One FMU instance: parameters as set, inputs, the prepared model and integrator, the state
//! machine and logging. Safe code; the C ABI in `exports.rs` only converts pointers and calls
//! these methods.
#![allow(non_snake_case)]

use super::engine::Engine;
use super::model_description::LOG_CATEGORIES;
use super::state_machine::{describe, State};
use super::variables::{self, defaults, Binding, Calculated, Causality, VarType, Variable};
use crate::fatigue::{SnOptions, SpectralDel};
use crate::model::params::Kind;
use crate::model::{Model, Params, F_INDEX, NQ, NZETA};
use crate::realize::{
    Amplitudes, GeneratedRoad, Playback, RealizeError, RealizeOptions, StreamingRoad, SAMPLES_PER_CYCLE,
};
use crate::road::IsoClass;
use crate::sim::{RoadProfile, RoadSource, Simulator};
use crate::spectral::{Spectral, SpectralOptions, C64};

/// fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    pub fn from_i32(x: i32) -> Option<Status> {
        [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ]
        .get(x as usize)
        .copied()
        .filter(|_| x >= 0)
    }
}

/// Where log messages go (the importer's callback, or a recorder in tests).
pub trait LogSink {
    fn emit(&self, status: Status, category: &str, message: &str);

    /// A message made ahead, for calls that must not allocate (fmi2DoStep).
    fn emit_prepared(&self, status: Status, message: &PreparedMessage) {
        self.emit(status, &message.category, &message.text);
    }
}

/// A log message with its C strings made ahead ('%' escaped for the importer's printf), so that
/// emitting it allocates nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedMessage {
    pub category: String,
    pub text: String,
    pub c_category: std::ffi::CString,
    pub c_text: std::ffi::CString,
}

impl PreparedMessage {
    pub fn new(category: &str, text: String) -> PreparedMessage {
        let c = |s: &str| std::ffi::CString::new(s.replace('\0', "\\0")).expect("NULs removed");
        PreparedMessage {
            category: category.to_string(),
            c_category: c(category),
            c_text: c(&text.replace('%', "%%")),
            text,
        }
    }
}

/// An error message; the export layer prefixes the function name and logs it.
#[derive(Debug, Clone, PartialEq)]
pub struct FmiError(pub String);

impl From<String> for FmiError {
    fn from(s: String) -> Self {
        FmiError(s)
    }
}

pub type Result<T> = std::result::Result<T, FmiError>;

fn err<T>(msg: String) -> Result<T> {
    Err(FmiError(msg))
}

/// Every parameter value as the user set it.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// `road.S_d0` holds the FMU setting: 0 means "from road_class".
    pub params: Params,
    pub f_max: f64,
    pub df: f64,
    /// S-N exponent, reference cycle count and duration of DEL_dirlik.
    pub k_SN: f64,
    pub N_ref: f64,
    pub T_DEL: f64,
    pub road_source: i32,
    pub road_class: i32,
    pub seed: i32,
    pub mode: i32,
    pub road_generator: i32,
}

impl Default for Config {
    fn default() -> Self {
        let mut params = Params::default();
        params.road.S_d0 = 0.0;
        Config {
            params,
            f_max: defaults::F_MAX,
            df: defaults::DF,
            k_SN: defaults::K_SN,
            N_ref: defaults::N_REF,
            T_DEL: defaults::T_DEL,
            road_source: defaults::ROAD_SOURCE,
            road_class: defaults::ROAD_CLASS,
            seed: defaults::SEED,
            mode: defaults::MODE,
            road_generator: defaults::ROAD_GENERATOR,
        }
    }
}

impl Config {
    /// The model parameters with S_d0 resolved; the error names the offending parameter.
    pub fn effective_params(&self) -> Result<Params> {
        let mut p = self.params;
        if p.road.S_d0 == 0.0 {
            let class = IsoClass::from_index(self.road_class as i64).ok_or_else(|| {
                FmiError(format!(
                    "parameter road_class = {} must be 1..8 (A..H)",
                    self.road_class
                ))
            })?;
            p.road.S_d0 = class.S_d0();
        }
        p.validate().map_err(|e| FmiError(e.to_string()))?;
        Ok(p)
    }

    pub fn real(&self, b: Binding) -> Option<f64> {
        Some(match b {
            Binding::Param(i) => (Params::FIELDS[i].get)(&self.params),
            Binding::S_d0 => self.params.road.S_d0,
            Binding::f_max => self.f_max,
            Binding::df => self.df,
            Binding::k_SN => self.k_SN,
            Binding::N_ref => self.N_ref,
            Binding::T_DEL => self.T_DEL,
            _ => return None,
        })
    }

    pub fn integer(&self, b: Binding) -> Option<i32> {
        Some(match b {
            Binding::RoadSource => self.road_source,
            Binding::RoadClass => self.road_class,
            Binding::Seed => self.seed,
            Binding::Mode => self.mode,
            Binding::RoadGenerator => self.road_generator,
            _ => return None,
        })
    }

    /// Sets a parameter after checking the value on its own (cross-checks run at
    /// fmi2ExitInitializationMode); the error names the parameter.
    pub fn set(&mut self, v: &Variable, x: f64) -> Result<()> {
        let name = &v.name;
        if !x.is_finite() {
            return err(format!("parameter {name} = {x} is not a finite number"));
        }
        if v.ty == VarType::Integer {
            let lo = v.min.unwrap_or(f64::NEG_INFINITY);
            let hi = v.max.unwrap_or(f64::INFINITY);
            if x < lo || x > hi || x.fract() != 0.0 {
                return err(match v.max {
                    Some(_) => format!("parameter {name} = {x} must be an integer in {lo}..={hi}"),
                    None => format!("parameter {name} = {x} must be an integer >= {lo}"),
                });
            }
        }
        match v.binding {
            Binding::Param(i) => {
                let f = &Params::FIELDS[i];
                match f.kind {
                    Kind::Inertia | Kind::Stiffness | Kind::Positive if x <= 0.0 => {
                        return err(format!("parameter {name} = {x} must be > 0"))
                    }
                    Kind::Damping if x < 0.0 => return err(format!("parameter {name} = {x} must be >= 0")),
                    _ => {}
                }
                (f.set)(&mut self.params, x);
            }
            Binding::S_d0 if x < 0.0 => {
                return err(format!(
                    "parameter S_d0 = {x} must be >= 0 (0 = take it from road_class)"
                ))
            }
            Binding::S_d0 => self.params.road.S_d0 = x,
            Binding::f_max | Binding::df | Binding::k_SN | Binding::N_ref | Binding::T_DEL if x <= 0.0 => {
                return err(format!("parameter {name} = {x} must be > 0"))
            }
            Binding::f_max => self.f_max = x,
            Binding::df => self.df = x,
            Binding::k_SN => self.k_SN = x,
            Binding::N_ref => self.N_ref = x,
            Binding::T_DEL => self.T_DEL = x,
            Binding::RoadSource => self.road_source = x as i32,
            Binding::RoadClass => self.road_class = x as i32,
            Binding::Seed => self.seed = x as i32,
            Binding::Mode => self.mode = x as i32,
            Binding::RoadGenerator => self.road_generator = x as i32,
            _ => return err(format!("{name} is not a parameter")),
        }
        Ok(())
    }
}

/// Largest memory a periodic realization may take (mode 2, road_generator 2): beyond it a run
/// that must not repeat belongs to the streaming road of mode 1.
pub const MAX_PERIODIC_BYTES: f64 = 1024.0 * 1024.0 * 1024.0;

/// fmi2SetupExperiment's times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub t_start: f64,
    pub t_stop: Option<f64>,
}

/// The realization options of the generator (road_source 3): one seeded set of lines serves
/// the road under every axle and every played-back output. A periodic realization takes the
/// line spacing df = 1/(stopTime − startTime) when the run is longer than 1/df, so that it
/// does not repeat within the run.
fn realize_options(cfg: &Config, exp: &Experiment) -> RealizeOptions {
    let df = match exp.t_stop {
        Some(stop) if (stop - exp.t_start) * cfg.df > 1.0 => 1.0 / (stop - exp.t_start),
        _ => cfg.df,
    };
    RealizeOptions {
        f_max: cfg.f_max,
        df,
        // `seed` is declared with min 0, so the cast keeps its value.
        seed: cfg.seed.max(0) as u64,
        amplitudes: Amplitudes::Deterministic,
    }
}

/// Refuses a periodic realization of `signals` grids that would not fit in memory, naming
/// what sets its size.
fn check_periodic_memory(what: &str, signals: usize, opts: &RealizeOptions, exp: &Experiment) -> Result<()> {
    let lines = opts
        .line_count()
        .map_err(|e| FmiError(format!("road generator: {e}")))?;
    let n = (SAMPLES_PER_CYCLE * lines).max(64).next_power_of_two();
    let bytes = (signals * n * std::mem::size_of::<C64>()) as f64;
    if bytes > MAX_PERIODIC_BYTES {
        let span = exp.t_stop.map_or(String::new(), |stop| {
            format!(" over stopTime - startTime = {} s", stop - exp.t_start)
        });
        return err(format!(
            "{what}: a periodic realization{span} with df = {} Hz needs {:.0} MB ({signals} signals x {n} samples), more than the {:.0} MB allowed; use mode = 1 with road_generator = 1 (streaming road, never repeats, bounded memory)",
            opts.df,
            bytes / 1e6,
            MAX_PERIODIC_BYTES / 1e6
        ));
    }
    Ok(())
}

/// The internal ISO 8608 road of road_source 3 in mode 1, and its period if it repeats.
pub fn road_profile(
    cfg: &Config,
    model: &Model,
    exp: &Experiment,
) -> Result<(Box<dyn RoadProfile>, Option<f64>)> {
    let opts = realize_options(cfg, exp);
    let gen = |e: RealizeError| FmiError(format!("road generator: {e}"));
    match cfg.road_generator {
        1 => Ok((
            Box::new(StreamingRoad::new(&model.params, &opts).map_err(gen)?),
            None,
        )),
        2 => {
            check_periodic_memory("road_generator = 2", NZETA, &opts, exp)?;
            let road = GeneratedRoad::new(&model.params, &opts).map_err(gen)?;
            let period = road.period();
            Ok((Box::new(road), Some(period)))
        }
        other => err(format!("parameter road_generator = {other} must be 1 or 2")),
    }
}

/// Builds the engine for the configured mode and road source.
pub fn build_engine(cfg: &Config, model: &Model, exp: &Experiment) -> Result<Engine> {
    match cfg.mode {
        1 => {}
        2 => {
            // The spectral realization is of the generated road: an external road has no
            // spectrum to play back.
            if cfg.road_source != 3 {
                return err(format!(
                    "parameter mode = 2 (spectral IDFT playback) needs road_source = 3 (internal generator), not {}",
                    cfg.road_source
                ));
            }
            let opts = realize_options(cfg, exp);
            check_periodic_memory("mode = 2", model.outputs.len(), &opts, exp)?;
            let playback =
                Playback::new(&model.params, &opts).map_err(|e| FmiError(format!("road generator: {e}")))?;
            return Ok(Engine::spectral(playback, exp.t_start));
        }
        other => return err(format!("parameter mode = {other} must be 1 or 2")),
    }
    let (source, profile, period) = match cfg.road_source {
        1 => (RoadSource::SixInputs, None, None),
        2 => (RoadSource::FrontAxleDelayed, None, None),
        3 => {
            let (profile, period) = road_profile(cfg, model, exp)?;
            (RoadSource::Generated, Some(profile), period)
        }
        other => return err(format!("parameter road_source = {other} must be 1, 2 or 3")),
    };
    Simulator::new(model, source, profile, exp.t_start)
        .map(|sim| Engine::time_domain(sim, period))
        .map_err(|e| FmiError(e.to_string()))
}

/// The warning logged once when a periodic road starts to repeat.
fn wrap_warning(engine: &Engine, cfg: &Config) -> Option<PreparedMessage> {
    let period = engine.period()?;
    let what = if cfg.mode == 2 {
        "mode 2 (spectral playback)"
    } else {
        "road_generator 2 (periodic road)"
    };
    Some(PreparedMessage::new(
        "logStatusWarning",
        format!(
            "{what}: the time passed startTime + 1/df = startTime + {period} s; from here the road and every output repeat. Define stopTime (df is then refined to 1/(stopTime - startTime)) or use mode = 1 with road_generator = 1 (never repeats)"
        ),
    ))
}

/// Calculated parameters from the core.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalcValues {
    pub f: [f64; NQ],
    pub F_stat: f64,
    pub sigma_F: f64,
    pub DEL_dirlik: f64,
}

impl CalcValues {
    pub fn compute(cfg: &Config, model: &Model) -> Result<CalcValues> {
        let p = &model.params;
        let opts = SpectralOptions {
            f_max: cfg.f_max,
            ..SpectralOptions::default()
        };
        let spectral = Spectral::new(p, opts).map_err(|e| FmiError(e.to_string()))?;
        let sigma_F = spectral
            .sigma_F(&p.road, p.v)
            .map_err(|e| FmiError(e.to_string()))?;
        let DEL_dirlik = Self::del_dirlik(cfg, &spectral);
        Ok(CalcValues {
            f: model.natural_frequencies(),
            F_stat: model.statics.F_stat,
            sigma_F,
            DEL_dirlik,
        })
    }

    /// Dirlik's DEL of F for the model's road and speed over T_DEL (`crate::fatigue`). NaN
    /// when it is out of the floating-point range (a huge k_SN): reading DEL_dirlik is then an
    /// error, but initialization, which does not need it, still succeeds.
    fn del_dirlik(cfg: &Config, spectral: &Spectral) -> f64 {
        let p = &spectral.model.params;
        let sn = SnOptions {
            k: cfg.k_SN,
            n_ref: cfg.N_ref,
        };
        spectral
            .fatigue_moments(&p.road, p.v)
            .and_then(|m| SpectralDel::new(&m, sn, cfg.T_DEL))
            .map_or(f64::NAN, |d| d.del_dirlik())
    }

    pub fn get(&self, c: Calculated) -> f64 {
        match c {
            Calculated::NaturalFrequency(i) => self.f[i],
            Calculated::F_stat => self.F_stat,
            Calculated::sigma_F => self.sigma_F,
            Calculated::F_max => self.F_stat + 3.0 * self.sigma_F,
            Calculated::F_min => self.F_stat - 3.0 * self.sigma_F,
            Calculated::DEL_dirlik => self.DEL_dirlik,
        }
    }
}

/// What depends on the parameters only: built on demand, dropped when a parameter changes.
struct Prepared {
    model: Box<Model>,
    calc: Option<CalcValues>,
    engine: Option<Box<Engine>>,
    /// Logged by fmi2DoStep when a periodic road starts to repeat.
    wrap_warning: Option<PreparedMessage>,
}

/// A copy of the complete instance state (fmi2GetFMUstate).
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub state: State,
    pub cfg: Config,
    pub zeta: [f64; NZETA],
    pub zeta_dot: [f64; NZETA],
    pub t_start: f64,
    /// fmi2SetupExperiment's stopTime, if defined (it sets a periodic road's df).
    pub t_stop: Option<f64>,
    pub time: f64,
    pub last_step: Status,
    /// `Simulator::write_state`, when the integrator exists.
    pub sim: Option<Vec<f64>>,
}

#[derive(Debug, Clone, Copy)]
struct LogFlags {
    errors: bool,
    warnings: bool,
    calls: bool,
}

pub struct Instance {
    pub name: String,
    vars: variables::Lookup,
    sink: Box<dyn LogSink>,
    log: LogFlags,
    state: State,
    cfg: Config,
    zeta: [f64; NZETA],
    zeta_dot: [f64; NZETA],
    t_start: f64,
    t_stop: Option<f64>,
    time: f64,
    last_step: Status,
    prepared: Option<Prepared>,
    /// The FMU states this instance handed out (fmi2GetFMUstate, fmi2DeSerializeFMUstate) and
    /// that were not freed yet. `exports.rs` hands out the boxes' addresses and accepts a
    /// pointer only if it is one of them, so freed, foreign or garbage pointers are refused
    /// without being dereferenced; fmi2FreeInstance frees whatever is left.
    pub fmu_states: Vec<Box<Snapshot>>,
    /// Test hook: the export of this name panics inside its guard, so that tests can show that
    /// a panic becomes fmi2Error and never unwinds into C. Only Rust code holding the instance
    /// can set it; through the C API it is always `None`, and then it costs one comparison per
    /// call (docs/robustness.md).
    #[doc(hidden)]
    pub panic_in: Option<&'static str>,
}

/// Tolerance for matching currentCommunicationPoint with the FMU's time: masters accumulate
/// t += h with rounding noise.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

impl Instance {
    pub fn new(name: &str, sink: Box<dyn LogSink>, logging_on: bool) -> Instance {
        Instance {
            name: name.to_string(),
            vars: variables::Lookup::get(),
            sink,
            log: LogFlags {
                errors: true,
                warnings: true,
                calls: logging_on,
            },
            state: State::Instantiated,
            cfg: Config::default(),
            zeta: [0.0; NZETA],
            zeta_dot: [0.0; NZETA],
            t_start: 0.0,
            t_stop: None,
            time: 0.0,
            last_step: Status::Ok,
            prepared: None,
            fmu_states: Vec::new(),
            panic_in: None,
        }
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn set_state(&mut self, s: State) {
        self.state = s;
    }

    pub fn log_calls(&self) -> bool {
        self.log.calls
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        let on = match category {
            "logStatusError" => self.log.errors,
            "logStatusWarning" => self.log.warnings,
            _ => self.log.calls,
        };
        if on {
            self.sink.emit(status, category, message);
        }
    }

    pub fn log_error(&self, message: &str) {
        self.log(Status::Error, "logStatusError", message);
    }

    /// `Illegal call sequence` unless the current state is in `allowed`.
    pub fn check_state(&self, func: &str, allowed: u32) -> Result<()> {
        if self.state.bit() & allowed != 0 {
            return Ok(());
        }
        err(format!(
            "{func}: Illegal call sequence: called in state {}, allowed in {}",
            self.state.name(),
            describe(allowed)
        ))
    }

    /// fmi2SetDebugLogging. `categories` holds None for a NULL entry.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Result<()> {
        if categories.is_empty() {
            // All categories (on) or all debug categories (off); errors and warnings are not
            // debug output and stay on.
            self.log.calls = on;
            if on {
                self.log.errors = true;
                self.log.warnings = true;
            }
            return Ok(());
        }
        // All names are checked before any is applied: a refused call changes nothing.
        let mut log = self.log;
        for (i, c) in categories.iter().enumerate() {
            let Some(c) = c else {
                return err(format!("categories[{i}] is NULL (or not UTF-8)"));
            };
            match *c {
                "logStatusError" => log.errors = on,
                "logStatusWarning" => log.warnings = on,
                "logCalls" => log.calls = on,
                other => {
                    let known: Vec<_> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return err(format!(
                        "categories[{i}] = {other:?} is not one of {}",
                        known.join(", ")
                    ));
                }
            }
        }
        self.log = log;
        Ok(())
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

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        self.state = State::InitializationMode;
        Ok(())
    }

    /// Builds the model, the calculated parameters and the integrator; stays in
    /// InitializationMode on error so that the parameter can be corrected.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.calc()?;
        self.engine()?;
        self.time = self.t_start;
        self.state = State::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        self.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<()> {
        self.state = State::Instantiated;
        self.cfg = Config::default();
        self.zeta = [0.0; NZETA];
        self.zeta_dot = [0.0; NZETA];
        self.t_start = 0.0;
        self.t_stop = None;
        self.time = 0.0;
        self.last_step = Status::Ok;
        self.prepared = None;
        Ok(())
    }

    // The builders are out of line and cold: Model and Simulator are large, and inlined into
    // the accessors their stack frames (tens of KB, probed page by page) would be paid on
    // every fmi2GetReal.
    fn prepared(&mut self) -> Result<&mut Prepared> {
        if self.prepared.is_none() {
            self.build_prepared()?;
        }
        Ok(self.prepared.as_mut().expect("built above"))
    }

    #[cold]
    #[inline(never)]
    fn build_prepared(&mut self) -> Result<()> {
        let model = Model::new(&self.cfg.effective_params()?).map_err(|e| FmiError(e.to_string()))?;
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
        sim.set_inputs(&self.zeta).map_err(|e| FmiError(e.to_string()))?;
        sim.set_input_derivatives(&self.zeta_dot)
            .map_err(|e| FmiError(e.to_string()))?;
        p.wrap_warning = wrap_warning(&sim, &self.cfg);
        p.engine = Some(Box::new(sim));
        Ok(())
    }

    fn experiment(&self) -> Experiment {
        Experiment {
            t_start: self.t_start,
            t_stop: self.t_stop,
        }
    }

    fn lookup(&self, ty: VarType, vr: u32, func: &str) -> Result<&'static Variable> {
        self.vars.find(ty, vr).ok_or_else(|| {
            let other = variables::table().iter().find(|v| v.vr == vr);
            FmiError(match other {
                Some(v) => format!(
                    "{func}: value reference {vr} is {} of type {:?}, not {ty:?}",
                    v.name, v.ty
                ),
                None => format!("{func}: unknown value reference {vr}"),
            })
        })
    }

    /// The value of `v`; never NaN or infinite (an error names the reason instead).
    fn value(&mut self, v: &Variable) -> Result<f64> {
        let x = self.raw_value(v)?;
        if !x.is_finite() {
            return err(format!(
                "{} = {x} is not finite: the parameters are numerically out of range",
                v.name
            ));
        }
        Ok(x)
    }

    fn raw_value(&mut self, v: &Variable) -> Result<f64> {
        Ok(match v.binding {
            Binding::Input(k) => self.zeta[k],
            Binding::Output(i) => self.engine()?.output(i),
            Binding::F_total => {
                let F = self.engine()?.output(F_INDEX);
                self.prepared()?.model.statics.F_stat + F
            }
            Binding::Calculated(c) => self.calc()?.get(c),
            b => match v.ty {
                VarType::Real => self.cfg.real(b).expect("a Real parameter binding"),
                VarType::Integer => self.cfg.integer(b).expect("an Integer parameter binding") as f64,
            },
        })
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(VarType::Real, *vr, "fmi2GetReal")?;
            *o = self
                .value(v)
                .map_err(|e| FmiError(format!("fmi2GetReal({}): {}", v.name, e.0)))?;
        }
        Ok(())
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(VarType::Integer, *vr, "fmi2GetInteger")?;
            *o = self.value(v)? as i32;
        }
        Ok(())
    }

    fn set_value(&mut self, func: &str, v: &Variable, x: f64) -> Result<()> {
        match v.causality {
            Causality::Input => {
                let Binding::Input(k) = v.binding else {
                    unreachable!("inputs bind to Input")
                };
                if !x.is_finite() {
                    return err(format!("{func}: input {} = {x} is not a finite number", v.name));
                }
                // The integrator gets the inputs once per fmi2SetReal call.
                self.zeta[k] = x;
                Ok(())
            }
            Causality::Parameter => {
                if !matches!(self.state, State::Instantiated | State::InitializationMode) {
                    return err(format!(
                        "{func}: parameter {} has variability fixed: it can only be set before fmi2ExitInitializationMode (state is {})",
                        v.name,
                        self.state.name()
                    ));
                }
                self.cfg
                    .set(v, x)
                    .map_err(|e| FmiError(format!("{func}: {}", e.0)))?;
                self.prepared = None;
                Ok(())
            }
            c => err(format!(
                "{func}: {} has causality {} and cannot be set",
                v.name,
                c.as_str()
            )),
        }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let mut inputs = false;
        let mut r = Ok(());
        for (vr, x) in vrs.iter().zip(values) {
            r = self.lookup(VarType::Real, *vr, "fmi2SetReal").and_then(|v| {
                inputs |= v.causality == Causality::Input;
                self.set_value("fmi2SetReal", v, *x)
            });
            if r.is_err() {
                break;
            }
        }
        if inputs {
            if let Some(sim) = self.prepared.as_mut().and_then(|p| p.engine.as_mut()) {
                sim.set_inputs(&self.zeta)
                    .map_err(|e| FmiError(format!("fmi2SetReal: {e}")))?;
            }
        }
        r
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(VarType::Integer, *vr, "fmi2SetInteger")?;
            self.set_value("fmi2SetInteger", v, *x as f64)?;
        }
        Ok(())
    }

    /// First-order hold: dζ/dt of inputs for the next communication step (order 1 only).
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<()> {
        const F: &str = "fmi2SetRealInputDerivatives";
        for ((vr, order), x) in vrs.iter().zip(orders).zip(values) {
            let v = self.lookup(VarType::Real, *vr, F)?;
            let Binding::Input(k) = v.binding else {
                return err(format!(
                    "{F}: {} has causality {}; only inputs take derivatives",
                    v.name,
                    v.causality.as_str()
                ));
            };
            if *order != 1 {
                return err(format!(
                    "{F}: order {order} for {}: only first derivatives (order 1) are supported",
                    v.name
                ));
            }
            if !x.is_finite() {
                return err(format!(
                    "{F}: derivative of {} = {x} is not a finite number",
                    v.name
                ));
            }
            self.zeta_dot[k] = *x;
        }
        if let Some(sim) = self.prepared.as_mut().and_then(|p| p.engine.as_mut()) {
            sim.set_input_derivatives(&self.zeta_dot)
                .map_err(|e| FmiError(format!("{F}: {e}")))?;
        }
        Ok(())
    }

    /// fmi2DoStep. Allocates nothing on success. Warning: a periodic road started to repeat
    /// in this step (logged once).
    pub fn do_step(&mut self, t_c: f64, h: f64) -> Result<Status> {
        if !(h.is_finite() && h > 0.0) {
            return err(format!(
                "fmi2DoStep: communicationStepSize = {h} must be a finite number > 0"
            ));
        }
        let tol = time_tolerance(self.time);
        if !t_c.is_finite() || (t_c - self.time).abs() > tol {
            return err(format!(
                "fmi2DoStep: currentCommunicationPoint = {t_c} does not match the FMU time {} (tolerance {tol:e} s)",
                self.time
            ));
        }
        if t_c + h == t_c {
            // The step would not advance time: a master would loop at a constant time.
            return err(format!(
                "fmi2DoStep: communicationStepSize = {h} is below the resolution of the time {t_c} (t + h == t)"
            ));
        }
        // The hold must not run the inputs out of range (a huge slope times the step).
        for k in 0..NZETA {
            let end = self.zeta[k] + self.zeta_dot[k] * h;
            if !end.is_finite() {
                return err(format!(
                    "fmi2DoStep: input zeta_{} would reach {end} at the end of the step (derivative {} m/s over h = {h} s)",
                    k + 1,
                    self.zeta_dot[k]
                ));
            }
        }
        let sim = match self.prepared.as_mut().and_then(|p| p.engine.as_mut()) {
            Some(sim) => sim,
            None => return err("fmi2DoStep: no integrator (internal error)".into()),
        };
        if let Err(e) = sim.do_step(h) {
            self.state = State::Error;
            self.last_step = Status::Error;
            return err(format!("fmi2DoStep: {e}"));
        }
        // A diverged integration (numerically absurd parameters or step size) ends the run
        // here instead of returning NaN outputs later. One output evaluation, no allocation.
        let F = sim.output(F_INDEX);
        if !F.is_finite() {
            self.state = State::Error;
            self.last_step = Status::Error;
            return err(format!(
                "fmi2DoStep: the integration from t = {t_c} over h = {h} s gave F = {F}: the parameters or the step size are numerically out of range"
            ));
        }
        // The hold ends at the new communication point: the inputs take their end values
        // (the integrator advanced its own copy the same way) and the slopes expire until the
        // master sets new ones (FMI 2.0: derivatives are for the next communication step).
        let held = self.zeta_dot.iter().any(|&d| d != 0.0);
        for k in 0..NZETA {
            self.zeta[k] += self.zeta_dot[k] * h;
            self.zeta_dot[k] = 0.0;
        }
        if held {
            if let Err(e) = sim.set_input_derivatives(&self.zeta_dot) {
                self.state = State::Error;
                return err(format!("fmi2DoStep: {e}"));
            }
        }
        let mut status = Status::Ok;
        if sim.take_wrap() {
            status = Status::Warning;
            if let Some(m) = self.prepared.as_ref().and_then(|p| p.wrap_warning.as_ref()) {
                if self.log.warnings {
                    self.sink.emit_prepared(Status::Warning, m);
                }
            }
        }
        self.time = t_c + h;
        self.last_step = status;
        Ok(status)
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn last_step_status(&self) -> Status {
        self.last_step
    }

    /// Writes the snapshot into `into` (reusing its buffers) or returns a new one.
    pub fn snapshot(&self, into: Option<&mut Snapshot>) -> Option<Snapshot> {
        let sim = self.prepared.as_ref().and_then(|p| p.engine.as_ref());
        match into {
            Some(s) => {
                s.state = self.state;
                s.cfg = self.cfg.clone();
                s.zeta = self.zeta;
                s.zeta_dot = self.zeta_dot;
                s.t_start = self.t_start;
                s.t_stop = self.t_stop;
                s.time = self.time;
                s.last_step = self.last_step;
                match (sim, &mut s.sim) {
                    (Some(sim), Some(buf)) => {
                        buf.resize(sim.state_len(), 0.0);
                        sim.write_state(buf);
                    }
                    (Some(sim), none) => {
                        let mut buf = vec![0.0; sim.state_len()];
                        sim.write_state(&mut buf);
                        *none = Some(buf);
                    }
                    (None, buf) => *buf = None,
                }
                None
            }
            None => Some(Snapshot {
                state: self.state,
                cfg: self.cfg.clone(),
                zeta: self.zeta,
                zeta_dot: self.zeta_dot,
                t_start: self.t_start,
                t_stop: self.t_stop,
                time: self.time,
                last_step: self.last_step,
                sim: sim.map(|sim| {
                    let mut buf = vec![0.0; sim.state_len()];
                    sim.write_state(&mut buf);
                    buf
                }),
            }),
        }
    }

    /// fmi2SetFMUstate: the instance continues exactly where the snapshot was taken. Whatever
    /// can fail is checked or built on the side first: a refused snapshot leaves the instance
    /// as it was, never partly restored.
    pub fn restore(&mut self, s: &Snapshot) -> Result<()> {
        let misfit = |e: String| FmiError(format!("FMU state does not fit this configuration: {e}"));
        let fits = |sim: &Engine, x: &[f64]| {
            if x.len() == sim.state_len() {
                Ok(())
            } else {
                Err(misfit(format!(
                    "integrator state has {} values, the integrator needs {}",
                    x.len(),
                    sim.state_len()
                )))
            }
        };
        let same_cfg = s.cfg == self.cfg && s.t_start == self.t_start && s.t_stop == self.t_stop;
        match &s.sim {
            Some(x) => {
                let reuse = same_cfg && self.prepared.as_ref().is_some_and(|p| p.engine.is_some());
                if reuse {
                    let sim = self
                        .prepared
                        .as_mut()
                        .and_then(|p| p.engine.as_mut())
                        .expect("checked");
                    fits(sim, x)?;
                    // read_state checks everything first and changes nothing on error.
                    sim.read_state(x).map_err(|e| misfit(e.to_string()))?;
                    let r = sim
                        .set_inputs(&s.zeta)
                        .and_then(|_| sim.set_input_derivatives(&s.zeta_dot));
                    if let Err(e) = r {
                        // Not reachable (the inputs were checked when set or deserialized); the
                        // integrator is half restored, so the instance must not go on.
                        self.state = State::Error;
                        return Err(misfit(e.to_string()));
                    }
                } else {
                    let (model, calc) = match self.prepared.take() {
                        Some(p) if same_cfg => (p.model, p.calc),
                        other => {
                            self.prepared = other;
                            let p = s.cfg.effective_params()?;
                            (
                                Box::new(Model::new(&p).map_err(|e| FmiError(e.to_string()))?),
                                None,
                            )
                        }
                    };
                    let exp = Experiment {
                        t_start: s.t_start,
                        t_stop: s.t_stop,
                    };
                    let built = build_engine(&s.cfg, &model, &exp).and_then(|mut sim| {
                        fits(&sim, x)?;
                        sim.read_state(x)
                            .and_then(|_| sim.set_inputs(&s.zeta))
                            .and_then(|_| sim.set_input_derivatives(&s.zeta_dot))
                            .map_err(|e| misfit(e.to_string()))?;
                        Ok(sim)
                    });
                    match built {
                        Ok(sim) => {
                            self.prepared = Some(Prepared {
                                model,
                                calc,
                                wrap_warning: wrap_warning(&sim, &s.cfg),
                                engine: Some(Box::new(sim)),
                            })
                        }
                        Err(e) => {
                            if same_cfg && self.prepared.is_none() {
                                // Put the prepared model back (it was taken above).
                                self.prepared = Some(Prepared {
                                    model,
                                    calc,
                                    engine: None,
                                    wrap_warning: None,
                                });
                            }
                            return Err(e);
                        }
                    }
                }
            }
            None if same_cfg => {
                if let Some(p) = self.prepared.as_mut() {
                    p.engine = None;
                }
            }
            None => self.prepared = None,
        }
        self.cfg = s.cfg.clone();
        self.t_start = s.t_start;
        self.t_stop = s.t_stop;
        self.zeta = s.zeta;
        self.zeta_dot = s.zeta_dot;
        self.time = s.time;
        self.last_step = s.last_step;
        self.state = s.state;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    #[derive(Clone, Default)]
    struct Rec(Rc<RefCell<Vec<(Status, String, String)>>>);
    impl LogSink for Rec {
        fn emit(&self, status: Status, category: &str, message: &str) {
            self.0
                .borrow_mut()
                .push((status, category.into(), message.into()));
        }
    }

    fn vr(name: &str) -> u32 {
        variables::table().iter().find(|v| v.name == name).unwrap().vr
    }

    fn initialized(source: i32) -> Instance {
        let mut i = Instance::new("t", Box::new(Rec::default()), false);
        i.set_integer(&[vr("road_source")], &[source]).unwrap();
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    #[test]
    fn table_is_sorted_by_value_reference() {
        let t = variables::table();
        assert!(t.windows(2).all(|w| w[0].vr < w[1].vr));
    }

    #[test]
    fn bad_parameter_values_are_rejected_with_their_name() {
        let mut i = Instance::new("t", Box::new(Rec::default()), false);
        let e = i.set_real(&[vr("m_S")], &[-1.0]).unwrap_err();
        assert!(e.0.contains("m_S") && e.0.contains("> 0"), "{}", e.0);
        let e = i.set_real(&[vr("c_1")], &[f64::NAN]).unwrap_err();
        assert!(e.0.contains("c_1"), "{}", e.0);
        let e = i.set_integer(&[vr("road_class")], &[9]).unwrap_err();
        assert!(e.0.contains("road_class"), "{}", e.0);
        let e = i.set_real(&[vr("F")], &[1.0]).unwrap_err();
        assert!(e.0.contains("causality output"), "{}", e.0);
        let e = i.set_real(&[vr("road_source")], &[1.0]).unwrap_err();
        assert!(e.0.contains("Integer"), "{}", e.0);
        // Cross-checks run at fmi2ExitInitializationMode, which stays in InitializationMode.
        i.set_real(&[vr("L_min"), vr("L_max")], &[5.0, 1.0]).unwrap();
        i.enter_initialization_mode().unwrap();
        let e = i.exit_initialization_mode().unwrap_err();
        assert!(e.0.contains("L_min"), "{}", e.0);
        assert_eq!(i.state(), State::InitializationMode);
    }

    #[test]
    fn generator_runs_in_both_modes_and_playback_needs_the_generator() {
        for mode in [1, 2] {
            let mut i = Instance::new("t", Box::new(Rec::default()), false);
            i.set_integer(&[vr("road_source"), vr("mode")], &[3, mode])
                .unwrap();
            i.enter_initialization_mode().unwrap();
            i.exit_initialization_mode().unwrap();
            i.do_step(0.0, 0.5).unwrap();
            let mut f = [0.0];
            i.get_real(&[vr("F")], &mut f).unwrap();
            assert!(f[0].is_finite() && f[0] != 0.0, "mode {mode}: F = {}", f[0]);
        }
        let mut i = Instance::new("t", Box::new(Rec::default()), false);
        i.set_integer(&[vr("mode")], &[2]).unwrap();
        i.enter_initialization_mode().unwrap();
        let e = i.exit_initialization_mode().unwrap_err();
        assert!(
            e.0.contains("mode = 2") && e.0.contains("road_source = 3"),
            "{}",
            e.0
        );
    }

    #[test]
    fn do_step_checks_time_and_step_size() {
        let mut i = initialized(1);
        assert!(i
            .do_step(0.0, 0.0)
            .unwrap_err()
            .0
            .contains("communicationStepSize"));
        assert!(i.do_step(0.0, -1e-3).is_err());
        assert!(i.do_step(0.0, f64::NAN).is_err());
        assert!(i
            .do_step(0.5, 1e-3)
            .unwrap_err()
            .0
            .contains("currentCommunicationPoint"));
        i.do_step(1e-12 * 0.5, 1e-3).unwrap(); // rounding noise is tolerated
        assert_eq!(i.time(), 1e-12 * 0.5 + 1e-3); // the master's clock is adopted
    }

    #[test]
    fn fixed_parameters_cannot_change_after_initialization() {
        let mut i = initialized(1);
        let e = i.set_real(&[vr("v")], &[10.0]).unwrap_err();
        assert!(e.0.contains("fixed"), "{}", e.0);
        i.set_real(&[vr("zeta_1")], &[0.01]).unwrap();
    }

    #[test]
    fn input_derivatives_only_for_inputs_and_order_1() {
        let mut i = initialized(1);
        assert!(i
            .set_real_input_derivatives(&[vr("zeta_2")], &[2], &[1.0])
            .unwrap_err()
            .0
            .contains("order 2"));
        assert!(i.set_real_input_derivatives(&[vr("F")], &[1], &[1.0]).is_err());
        i.set_real_input_derivatives(&[vr("zeta_2")], &[1], &[0.5])
            .unwrap();
        i.do_step(0.0, 0.1).unwrap();
        let mut z = [0.0];
        i.get_real(&[vr("zeta_2")], &mut z).unwrap();
        assert_eq!(z[0], 0.05); // the input at the end of the hold
    }

    #[test]
    fn debug_logging_categories() {
        let rec = Rec::default();
        let mut i = Instance::new("t", Box::new(rec.clone()), false);
        assert!(i
            .set_debug_logging(true, &[Some("logFoo")])
            .unwrap_err()
            .0
            .contains("logFoo"));
        assert!(i.set_debug_logging(true, &[None]).is_err());
        i.log(Status::Ok, "logCalls", "hidden");
        i.set_debug_logging(true, &[Some("logCalls")]).unwrap();
        i.log(Status::Ok, "logCalls", "shown");
        i.set_debug_logging(false, &[Some("logStatusError")]).unwrap();
        i.log_error("hidden error");
        let msgs: Vec<String> = rec.0.borrow().iter().map(|m| m.2.clone()).collect();
        assert_eq!(msgs, vec!["shown".to_string()]);
    }

    #[test]
    fn illegal_call_sequence_names_function_and_state() {
        let i = Instance::new("t", Box::new(Rec::default()), false);
        let e = i
            .check_state("fmi2DoStep", crate::fmi::state_machine::mask::DO_STEP)
            .unwrap_err();
        assert!(
            e.0.contains("fmi2DoStep")
                && e.0.contains("Illegal call sequence")
                && e.0.contains("Instantiated"),
            "{}",
            e.0
        );
    }
}
