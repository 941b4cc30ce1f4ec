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

/// What a variable reads or writes in the instance: its row in one of the tables. Indices only,
/// so that the generated table writes a binding as its `Debug` text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// Road input zeta_{k+1}.
    Input(usize),
    /// `Model::outputs[i]`.
    Output(usize),
    /// Member k of `own::OUTPUTS[row]` (k = 0 for a single output).
    FmuOutput(usize, usize),
    /// Member k of `own::CALCULATED[row]`.
    Calculated(usize, usize),
    /// `Params::FIELDS[i]` (every scalar model parameter except S_d0).
    Param(usize),
    /// The FMU's S_d0 setting; 0 means "take it from road_class".
    S_d0,
    /// `own::FmuParams::FIELDS[i]`.
    FmuParam(usize),
    /// `Nonlinear::FIELDS[i]`.
    Nonlinear(usize),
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
