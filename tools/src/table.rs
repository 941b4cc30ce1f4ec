//! The builder of the variable table: every FMU variable, from the core's tables
//! (`Params::FIELDS`, `Model::outputs`, `Nonlinear::FIELDS`) and the FMU's own
//! (`kingpin::fmi::own`: its parameters, outputs and calculated parameters), without value
//! references. [`crate::frozen`] gives each its VR from `modelDescription/value_references.txt`;
//! the result is what `src/fmi/table_gen.rs` compiles into the library, and what every writer
//! (modelDescription.xml, the C header, the documentation) reads.
#![allow(non_snake_case)]

use kingpin::fmi::own::{self, numbered, FmuParams};
use kingpin::fmi::variables::{Binding, Causality, Initial, VarType, Variability, Variable};
use kingpin::model::nonlinear::{NlKind, Nonlinear};
use kingpin::model::{Model, Params, NZETA};
use std::borrow::Cow;

/// The VR of a variable before [`crate::frozen::assign`] (no shipped variable has it).
pub const UNASSIGNED: u32 = u32::MAX;

/// A value-reference group: a variable that is not yet in the frozen list gets the next VR of
/// its group (one past the largest the list holds in `first..end`, or `first`). Groups do
/// not overlap, so VRs are unique across types as well (FMI 3.0 requires that).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Group {
    pub name: &'static str,
    pub first: u32,
    pub end: u32,
}

impl Group {
    const fn new(name: &'static str, first: u32, end: u32) -> Group {
        Group { name, first, end }
    }
}

/// The groups (documented in docs/fmu.md and the FMU's index.html).
pub mod group {
    use super::Group;
    /// zeta_1..zeta_6 = 1..6.
    pub const INPUT: Group = Group::new("inputs", 1, 100);
    /// `Model::outputs`: F = 100, z_1 = 101, ...
    pub const OUTPUT: Group = Group::new("outputs of the core", 100, 200);
    /// Outputs the FMU adds, the rows of `fmi::own::OUTPUTS`: F_total = 200, N_1 = 201, ...
    /// (modelDescription/value_references.txt holds each).
    pub const FMU_OUTPUT: Group = Group::new("outputs of the FMU", 200, 300);
    /// Calculated parameters: f_1..f_9 = 301..309, F_stat, sigma_F, F_max, F_min = 310..313,
    /// DEL_dirlik = 314.
    pub const CALCULATED: Group = Group::new("calculated parameters", 301, 1000);
    /// `Params::FIELDS`: m_S = 1000, ...
    pub const PARAM: Group = Group::new("model parameters", 1000, 1100);
    /// Real parameters the FMU adds: f_max = 1100, df = 1101, k_SN, N_ref, T_DEL = 1102..1104;
    /// the nonlinear options gap_c_1..6, gap_r_1..6, k_bs_1..6, c_reb_1..6, F_fr_1..6 =
    /// 1105..1134, v_fr = 1135.
    pub const FMU_PARAM: Group = Group::new("FMU Real parameters", 1100, 2000);
    /// Integer parameters: road_source = 2000, road_class, seed, mode, road_generator.
    pub const INTEGER: Group = Group::new("Integer parameters", 2000, 3000);
    /// Boolean parameters: tire_liftoff = 3000.
    pub const BOOLEAN: Group = Group::new("Boolean parameters", 3000, 4000);
    /// Every group, in VR order.
    pub const ALL: [Group; 8] = [
        INPUT, OUTPUT, FMU_OUTPUT, CALCULATED, PARAM, FMU_PARAM, INTEGER, BOOLEAN,
    ];
}

/// A variable of the table and the group a new VR would come from.
#[derive(Debug, Clone, PartialEq)]
pub struct Draft {
    pub group: Group,
    pub var: Variable,
}

fn param(
    name: Cow<'static, str>,
    group: Group,
    unit: &'static str,
    start: f64,
    min: Option<f64>,
    description: Cow<'static, str>,
    binding: Binding,
) -> Draft {
    let (causality, variability) = (Causality::Parameter, Variability::Fixed);
    let mut d = real(
        name,
        group,
        (causality, variability, Initial::Exact),
        unit,
        description,
        binding,
    );
    d.var.start = Some(start);
    d.var.min = min;
    d
}

fn computed(
    name: Cow<'static, str>,
    group: Group,
    causality: Causality,
    unit: &'static str,
    description: Cow<'static, str>,
    binding: Binding,
) -> Draft {
    let variability = match causality {
        Causality::Output => Variability::Continuous,
        _ => Variability::Fixed,
    };
    let kind = (causality, variability, Initial::Calculated);
    real(name, group, kind, unit, description, binding)
}

/// A Real variable with neither start nor bounds.
fn real(
    name: Cow<'static, str>,
    group: Group,
    (causality, variability, initial): (Causality, Variability, Initial),
    unit: &'static str,
    description: Cow<'static, str>,
    binding: Binding,
) -> Draft {
    Draft {
        group,
        var: Variable {
            name,
            vr: UNASSIGNED,
            ty: VarType::Real,
            causality,
            variability,
            initial: Some(initial),
            unit: Some(unit),
            display_unit: None,
            start: None,
            min: None,
            max: None,
            description,
            binding,
        },
    }
}

/// The declared `min` of a parameter that must be > 0 (the core's `Kind::min` rule).
///
/// The FMU refuses x <= 0 for these (`Kind::check`), and FMI's `min` is inclusive
/// (value >= min): `min="0"` would declare the refused 0 legal. FMI has no exclusive bound, so
/// the smallest positive normal double is declared: every value it admits is accepted.
pub use kingpin::model::params::POSITIVE_MIN;

/// Builds the table, without value references, from the core's tables and the FMU's own
/// (`kingpin::fmi::own`), in their order ([`crate::frozen`] gives every variable its VR).
pub fn build(model: &Model) -> Vec<Draft> {
    let mut v = Vec::new();
    inputs(&mut v);
    core_outputs(model, &mut v);
    fmu_outputs(&mut v);
    calculated(&mut v);
    model_params(&model.params, &mut v);
    fmu_params(VarType::Real, &mut v);
    nonlinear_params(&model.params, &mut v);
    fmu_params(VarType::Integer, &mut v);
    v
}

/// zeta_1..zeta_6.
fn inputs(v: &mut Vec<Draft>) {
    for k in 0..NZETA {
        v.push(Draft {
            group: group::INPUT,
            var: Variable {
                name: format!("zeta_{}", k + 1).into(),
                vr: UNASSIGNED,
                ty: VarType::Real,
                causality: Causality::Input,
                variability: Variability::Continuous,
                initial: None,
                unit: Some("m"),
                display_unit: None,
                start: Some(0.0),
                min: None,
                max: None,
                description: format!(
                    "Road height under axle {}, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)",
                    k + 1
                )
                .into(),
                binding: Binding::Input(k),
            },
        });
    }
}

/// `Model::outputs`.
fn core_outputs(model: &Model, v: &mut Vec<Draft>) {
    for (i, o) in model.outputs.iter().enumerate() {
        v.push(computed(
            o.name.clone().into(),
            group::OUTPUT,
            Causality::Output,
            o.unit,
            o.description.clone().into(),
            Binding::Output(i),
        ));
    }
}

/// `own::OUTPUTS`: a Real output is continuous, a Boolean one discrete (FMI allows
/// `continuous` for Reals only) and has no unit.
fn fmu_outputs(v: &mut Vec<Draft>) {
    for (row, o) in own::OUTPUTS.iter().enumerate() {
        for k in 0..o.count {
            let mut d = computed(
                numbered(o.name, k).into(),
                group::FMU_OUTPUT,
                Causality::Output,
                o.unit.unwrap_or("1"),
                numbered(o.description, k).into(),
                Binding::FmuOutput(row, k),
            );
            d.var.ty = o.ty;
            d.var.unit = o.unit;
            if o.ty != VarType::Real {
                d.var.variability = Variability::Discrete;
            }
            v.push(d);
        }
    }
}

/// `own::CALCULATED`.
fn calculated(v: &mut Vec<Draft>) {
    for (row, c) in own::CALCULATED.iter().enumerate() {
        for k in 0..c.count {
            v.push(computed(
                numbered(c.name, k).into(),
                group::CALCULATED,
                Causality::CalculatedParameter,
                c.unit,
                numbered(c.description, k).into(),
                Binding::Calculated(row, k),
            ));
        }
    }
}

/// `Params::FIELDS`, start values from `params`; S_d0 starts at 0, "from road_class".
fn model_params(p: &Params, v: &mut Vec<Draft>) {
    for (i, f) in Params::FIELDS.iter().enumerate() {
        if f.name == "S_d0" {
            v.push(param(
                f.name.into(),
                group::PARAM,
                f.unit,
                0.0,
                Some(0.0),
                format!(
                    "{}; 0 = take it from road_class (4^(k-1)e-6 m3/rad)",
                    f.description
                )
                .into(),
                Binding::S_d0,
            ));
        } else {
            let mut d = param(
                f.name.into(),
                group::PARAM,
                f.unit,
                (f.get)(p),
                f.kind.min(),
                f.description.into(),
                Binding::Param(i),
            );
            // Only the forward speed is shown in km/h; vertical velocities (der(z_1), ...)
            // share the unit m/s but keep it.
            if f.name == "v" {
                d.var.display_unit = Some("km/h");
            }
            v.push(d);
        }
    }
}

/// The rows of `own::FmuParams::FIELDS` of type `ty` (Real: `Kind::min`; Integer: the declared
/// range).
fn fmu_params(ty: VarType, v: &mut Vec<Draft>) {
    for (i, f) in FmuParams::FIELDS.iter().enumerate().filter(|(_, f)| f.ty == ty) {
        let group = match ty {
            VarType::Real => group::FMU_PARAM,
            _ => group::INTEGER,
        };
        let mut d = param(
            f.name.into(),
            group,
            f.unit.unwrap_or("1"),
            f.start(),
            f.min,
            f.description.into(),
            Binding::FmuParam(i),
        );
        d.var.ty = f.ty;
        d.var.unit = f.unit;
        d.var.max = f.max;
        v.push(d);
    }
}

/// `Nonlinear::FIELDS` (docs/nonlinear.md): a switch is a Boolean parameter, every other option
/// a Real one. Start values are the defaults (a gap's +inf, "no bump stop", is written `INF`;
/// c_reb_i starts at the default c_i and, until it is set, follows c_i; docs/fmu.md); the
/// description is the row's FMU text, or its description with the suspension's number.
fn nonlinear_params(p: &Params, v: &mut Vec<Draft>) {
    let defaults = Nonlinear::default();
    for (i, f) in Nonlinear::FIELDS.iter().enumerate() {
        let k = f.axle.unwrap_or(0);
        let description: Cow<'static, str> = match (f.fmu_description, f.axle) {
            (Some(text), _) => numbered(text, k).into(),
            (None, Some(_)) => format!("{}, suspension {}", f.description, k + 1).into(),
            (None, None) => f.description.into(),
        };
        let switch = f.kind == NlKind::Switch;
        let mut d = param(
            f.name.into(),
            if switch { group::BOOLEAN } else { group::FMU_PARAM },
            f.unit,
            f.value(&defaults, p).as_f64(),
            f.kind.min(),
            description,
            Binding::Nonlinear(i),
        );
        if switch {
            d.var.ty = VarType::Boolean;
            d.var.unit = None;
        }
        v.push(d);
    }
}
