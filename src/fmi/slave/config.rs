//! Every parameter value as the user set it, what is built from it (the engine of the
//! configured mode and road source) and the calculated parameters. Version-neutral: the
//! messages name parameters, never an FMI function.
#![allow(non_snake_case)]

use super::log::{err, Error as FmiError, PreparedMessage, Result};
use crate::fatigue::{SnOptions, SpectralDel};
use crate::fmi::engine::Engine;
use crate::fmi::model_description::DEFAULT_STEP_SIZE;
use crate::fmi::own::{CalcValues, FmuParams, Mode, RoadGenerator};
use crate::fmi::variables::{Binding, VarType, Variable};
use crate::model::nonlinear::NlField;
use crate::model::params::Kind;
use crate::model::{Nonlinear, Params, NZETA};
use crate::prepared::PreparedModel;
use crate::realize::{
    Amplitudes, GeneratedRoad, Playback, Realization, RealizeError, RealizeOptions, StreamingRoad,
    SAMPLES_PER_CYCLE,
};
use crate::road::IsoClass;
use crate::sim::{RoadSignal, RoadSource, Simulator};
use crate::spectral::{Spectral, SpectralOptions, C64};

/// Every parameter value as the user set it.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// `road.S_d0` holds the FMU setting: 0 means "from road_class".
    pub params: Params,
    /// The FMU's own parameters (`own::FmuParams::FIELDS`).
    pub fmu: FmuParams,
    /// The nonlinear options (`c_reb` None: not set, it is c_i).
    pub nl: Nonlinear,
}

/// The parameters at their start values (S_d0 = 0: from road_class).
impl Default for Config {
    fn default() -> Self {
        let mut params = Params::default();
        params.road.S_d0 = 0.0;
        Config {
            params,
            fmu: FmuParams::default(),
            nl: Nonlinear::default(),
        }
    }
}

impl Config {
    /// The model parameters with S_d0 resolved; the error names the offending parameter.
    pub fn effective_params(&self) -> Result<Params> {
        let mut p = self.params;
        if p.road.S_d0 == 0.0 {
            let class = IsoClass::from_index(self.fmu.road_class as i64).ok_or_else(|| {
                FmiError::new(format!(
                    "parameter road_class = {} must be 1..8 (A..H)",
                    self.fmu.road_class
                ))
            })?;
            p.road.S_d0 = class.S_d0();
        }
        p.validate().map_err(|e| FmiError::new(e.to_string()))?;
        Ok(p)
    }

    /// The value of a parameter of any type as f64 (Booleans 0/1, Integers exact); None for a
    /// variable that is not a parameter.
    pub fn value(&self, v: &Variable) -> Option<f64> {
        Some(match v.binding {
            Binding::Param(i) => (Params::FIELDS[i].get)(&self.params),
            Binding::S_d0 => self.params.road.S_d0,
            Binding::FmuParam(i) => (FmuParams::FIELDS[i].get)(&self.fmu),
            Binding::Nonlinear(i) => Nonlinear::FIELDS[i].value(&self.nl, &self.params).as_f64(),
            _ => return None,
        })
    }

    /// Sets a nonlinear option after checking it (`Nonlinear::validate`, which names it: the
    /// other options were checked when they were set). A gap takes +inf ("no bump stop", its
    /// start value), never NaN; every other option must be finite.
    fn set_nonlinear(&mut self, f: &NlField, x: f64) -> Result<()> {
        let name = f.name;
        let gap = f.kind.admits_infinity();
        if !(x.is_finite() || (gap && x == f64::INFINITY)) {
            return err(if gap {
                format!("parameter {name} = {x} must be a number >= 0 (INF = no bump stop)")
            } else {
                format!("parameter {name} = {x} is not a finite number")
            });
        }
        let mut nl = self.nl;
        f.set(&mut nl, x)
            .and_then(|()| nl.validate())
            .map_err(|e| FmiError::new(e.to_string()))?;
        self.nl = nl;
        Ok(())
    }

    /// Sets a parameter after checking the value on its own (cross-checks run at
    /// ExitInitializationMode); the error names the parameter.
    pub fn set(&mut self, v: &'static Variable, x: f64) -> Result<()> {
        let name: &'static str = &v.name;
        if let Binding::Nonlinear(i) = v.binding {
            if v.ty == VarType::Boolean && x != 0.0 && x != 1.0 {
                return err(format!("parameter {name} = {x} must be a Boolean (0 or 1)"));
            }
            return self.set_nonlinear(&Nonlinear::FIELDS[i], x);
        }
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
        let kind = |k: Kind| k.check(name, x).map_err(|e| FmiError::new(e.to_string()));
        match v.binding {
            Binding::Param(i) => {
                let f = &Params::FIELDS[i];
                kind(f.kind)?;
                (f.set)(&mut self.params, x);
            }
            Binding::S_d0 if x < 0.0 => {
                return err(format!(
                    "parameter S_d0 = {x} must be >= 0 (0 = take it from road_class)"
                ))
            }
            Binding::S_d0 => self.params.road.S_d0 = x,
            Binding::FmuParam(i) => {
                let f = &FmuParams::FIELDS[i];
                if let Some(k) = f.kind {
                    kind(k)?;
                }
                (f.set)(&mut self.fmu, x);
            }
            _ => return err(format!("{name} is not a parameter")),
        }
        Ok(())
    }
}

/// Largest memory a periodic realization may take (mode 2, road_generator 2): beyond it a run
/// that must not repeat belongs to the streaming road of mode 1.
pub const MAX_PERIODIC_BYTES: f64 = 1024.0 * 1024.0 * 1024.0;

/// The experiment's start and stop times (fmi2SetupExperiment, fmi3EnterInitializationMode).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub t_start: f64,
    pub t_stop: Option<f64>,
}

/// The realization options of the generator (road_source 3): one seeded set of lines serves
/// the road under every axle and every played-back output. A periodic realization takes the
/// line spacing df = 1/(stopTime − startTime) when the run is longer than 1/df, so that it
/// does not repeat within the run.
pub fn realize_options(cfg: &Config, exp: &Experiment) -> RealizeOptions {
    let df = match exp.t_stop {
        Some(stop) if (stop - exp.t_start) * cfg.fmu.df > 1.0 => 1.0 / (stop - exp.t_start),
        _ => cfg.fmu.df,
    };
    RealizeOptions {
        f_max: cfg.fmu.f_max,
        df,
        // `seed` is declared with min 0, so the cast keeps its value.
        seed: cfg.fmu.seed.max(0) as u64,
        amplitudes: Amplitudes::Deterministic,
    }
}

/// Refuses a periodic realization of `signals` grids that would not fit in memory, naming
/// what sets its size.
fn check_periodic_memory(what: &str, signals: usize, opts: &RealizeOptions, exp: &Experiment) -> Result<()> {
    let lines = opts
        .line_count()
        .map_err(|e| FmiError::new(format!("road generator: {e}")))?;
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
pub fn road_signal(
    cfg: &Config,
    prepared: &PreparedModel,
    exp: &Experiment,
) -> Result<(Box<dyn RoadSignal>, Option<f64>)> {
    let model = &prepared.model;
    let opts = realize_options(cfg, exp);
    let gen = |e: RealizeError| FmiError::new(format!("road generator: {e}"));
    match cfg.fmu.road_generator {
        RoadGenerator::Streaming => Ok((
            Box::new(StreamingRoad::new(&model.params, &opts).map_err(gen)?),
            None,
        )),
        RoadGenerator::Periodic => {
            check_periodic_memory("road_generator = 2", NZETA, &opts, exp)?;
            let road = Realization::from_prepared(prepared, &opts)
                .and_then(|r| GeneratedRoad::from_realization(&r))
                .map_err(gen)?;
            let period = road.period();
            Ok((Box::new(road), Some(period)))
        }
    }
}

/// Builds the engine for the configured mode and road source.
pub fn build_engine(cfg: &Config, prepared: &PreparedModel, exp: &Experiment) -> Result<Engine> {
    match cfg.fmu.mode {
        Mode::TimeDomain => time_domain_engine(cfg, prepared, exp),
        Mode::Spectral => spectral_engine(cfg, prepared, exp),
    }
}

/// Mode 1: the integrator of the model (nonlinear when an option is on) on the road source,
/// with the step matrices of the announced step size ([`DEFAULT_STEP_SIZE`]) computed here,
/// before the first DoStep.
fn time_domain_engine(cfg: &Config, prepared: &PreparedModel, exp: &Experiment) -> Result<Engine> {
    let source = cfg.fmu.road_source;
    let sim = Simulator::builder_prepared(prepared, source)
        .start_time(exp.t_start)
        .nonlinear(&cfg.nl)
        .nonlinear_step_budget(cfg.fmu.nonlinear_step_budget as u64);
    let (sim, period) = match source {
        RoadSource::SixInputs | RoadSource::FrontAxleDelayed => (sim, None),
        RoadSource::Generated => {
            let (profile, period) = road_signal(cfg, prepared, exp)?;
            (sim.road_signal(profile), period)
        }
    };
    let mut sim = sim.build().map_err(|e| FmiError::new(e.to_string()))?;
    // A model whose exponential over the announced step overflows is not refused here: the
    // DoStep of such a size fails naming communicationStepSize, and another size may work
    // (what was pinned before the failure is exact, and the rest is computed on demand).
    let _ = sim.prepare_step_size(DEFAULT_STEP_SIZE);
    Ok(Engine::time_domain(sim, period))
}

/// Mode 2: the playback of the spectral realizations of the generated road.
fn spectral_engine(cfg: &Config, prepared: &PreparedModel, exp: &Experiment) -> Result<Engine> {
    let model = &prepared.model;
    // The playback is the linear model's: a nonlinear option cannot be played back.
    let active = cfg.nl.active_options(&model.params);
    if !active.is_empty() {
        return err(format!(
            "parameter mode = 2 (spectral IDFT playback) is the linear model and refuses the nonlinear option{} {} (use mode = 1, which integrates the nonlinear model, or switch the option off)",
            if active.len() > 1 { "s" } else { "" },
            active.join(", ")
        ));
    }
    // The spectral realization is of the generated road: an external road has no spectrum to
    // play back.
    if cfg.fmu.road_source != RoadSource::Generated {
        return err(format!(
            "parameter mode = 2 (spectral IDFT playback) needs road_source = 3 (internal generator), not {}",
            cfg.fmu.road_source.code()
        ));
    }
    let opts = realize_options(cfg, exp);
    check_periodic_memory("mode = 2", model.outputs.len(), &opts, exp)?;
    let playback = Realization::from_prepared(prepared, &opts)
        .and_then(|r| Playback::from_realization(&r))
        .map_err(|e| FmiError::new(format!("road generator: {e}")))?;
    Ok(Engine::spectral(playback, model, exp.t_start))
}

/// The warning logged once when a periodic road starts to repeat.
pub fn wrap_warning(engine: &Engine, cfg: &Config) -> Option<PreparedMessage> {
    let period = engine.period()?;
    let what = if cfg.fmu.mode == Mode::Spectral {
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

impl CalcValues {
    /// The calculated parameters of the parameter set (`own::CALCULATED` reads them).
    pub fn compute(cfg: &Config, prepared: &PreparedModel) -> Result<CalcValues> {
        let model = &prepared.model;
        let p = &model.params;
        let opts = SpectralOptions {
            f_max: cfg.fmu.f_max,
            ..SpectralOptions::default()
        };
        let spectral = Spectral::from_prepared(prepared, opts).map_err(|e| FmiError::new(e.to_string()))?;
        let sigma_F = spectral
            .sigma_F(&p.road, p.v)
            .map_err(|e| FmiError::new(e.to_string()))?;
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
            k: cfg.fmu.k_SN,
            n_ref: cfg.fmu.N_ref,
        };
        spectral
            .fatigue_moments(&p.road, p.v)
            .and_then(|m| SpectralDel::new(&m, sn, cfg.fmu.T_DEL))
            .map_or(f64::NAN, |d| d.del_dirlik())
    }
}
