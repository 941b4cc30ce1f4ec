//! The shape of one FMU variable: the types of the variable table (`variables::table()`,
//! compiled in as `table_gen.rs`). Data only: this module depends on nothing, so that the
//! generated table and the code that reads it form no cycle
//! (`variable` ← `table_gen` ← `variables`).
#![allow(non_snake_case, non_camel_case_types)]

use std::borrow::Cow;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    /// Stored as 0.0 / 1.0 in the f64 fields (`start`).
    Boolean,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    /// Changes at communication points only: FMI allows `continuous` for Real (Float)
    /// variables alone, so a Boolean output is `discrete`.
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// Calculated parameters, evaluated by the core for the current parameter set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Calculated {
    /// f_1..f_9, index 0..8.
    NaturalFrequency(usize),
    F_stat,
    sigma_F,
    F_max,
    F_min,
    /// Dirlik damage-equivalent load over T_DEL for k_SN and N_ref (`crate::fatigue`).
    DEL_dirlik,
}

/// What a variable reads or writes in the instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// `Params::FIELDS[i]` (every scalar model parameter except S_d0).
    Param(usize),
    /// The FMU's S_d0 setting; 0 means "take it from road_class".
    S_d0,
    /// Upper frequency of the spectral band [Hz].
    f_max,
    /// Line spacing [Hz] of the periodic road realization (road_source 3 with mode 2 or
    /// road_generator 2).
    df,
    /// S-N exponent k of N·ΔF^k = C for DEL_dirlik.
    k_SN,
    /// Reference cycle count of DEL_dirlik.
    N_ref,
    /// Duration [s] whose cycles DEL_dirlik counts.
    T_DEL,
    RoadSource,
    RoadClass,
    Seed,
    Mode,
    /// Mode 1's generated road: 1 streaming (never repeats), 2 periodic (period 1/df).
    RoadGenerator,
    /// A nonlinear option of issue 12 (`model::Nonlinear`), by its name there (tire_liftoff,
    /// gap_c_i, gap_r_i, k_bs_i, c_reb_i, F_fr_i, v_fr).
    Nonlinear(&'static str),
    /// Road input zeta_{k+1}.
    Input(usize),
    /// `Model::outputs[i]`.
    Output(usize),
    /// F_total = F_stat + F.
    F_total,
    /// Total tire contact force N_{k+1} [N] (`sim::ContactForces::N`).
    TireForce(usize),
    /// Bump-stop force B_{k+1} [N] (`sim::ContactForces::B`).
    BumpForce(usize),
    /// Tire k+1 on the ground (Boolean; always true without tire_liftoff).
    Contact(usize),
    Calculated(Calculated),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Borrowed in the compiled-in table, owned when kingpin-tools builds it from the model.
    pub name: Cow<'static, str>,
    /// Frozen: taken from `modelDescription/value_references.txt`, never from a position.
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// None: the attribute is not written (inputs).
    pub initial: Option<Initial>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    /// Integers are stored exactly as f64.
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: Cow<'static, str>,
    pub binding: Binding,
}
