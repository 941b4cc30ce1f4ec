//! The one table of FMU variables: names, value references, causality, units, start values.
//!
//! Everything user-visible about a variable is derived from this table: the getters and
//! setters of the instance, `modelDescription.xml`, the value-reference constants of the C
//! header (`vr.rs`, then cbindgen) and `documentation/index.html`.
//!
//! Value references are stable by construction: each group has its own base, and inside a
//! group the order is the order of the core tables (`Params::FIELDS`, `Model::outputs`), which
//! only ever grow at the end. The committed XML and header make any change visible in review.
#![allow(non_snake_case, non_camel_case_types)]

use crate::model::{Model, Params, NQ, NZETA};
use std::borrow::Cow;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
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
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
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
    /// Frequency step of the spectral road generator [Hz] (reserved for the generator issue).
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
    /// Road input zeta_{k+1}.
    Input(usize),
    /// `Model::outputs[i]`.
    Output(usize),
    /// F_total = F_stat + F.
    F_total,
    Calculated(Calculated),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Borrowed in the compiled-in table, owned when built from the model.
    pub name: Cow<'static, str>,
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

/// Bases of the value-reference groups (documented in docs/fmu.md and index.html).
pub mod vr_base {
    /// zeta_1..zeta_6 = 1..6.
    pub const INPUT: u32 = 1;
    /// `Model::outputs` in order: F = 100, z_1 = 101, ...
    pub const OUTPUT: u32 = 100;
    /// Outputs the FMU adds: F_total = 200.
    pub const FMU_OUTPUT: u32 = 200;
    /// Calculated parameters: f_1..f_9 = 301..309, F_stat, sigma_F, F_max, F_min = 310..313,
    /// DEL_dirlik = 314.
    pub const CALCULATED: u32 = 300;
    /// `Params::FIELDS` in order: m_S = 1000, ...
    pub const PARAM: u32 = 1000;
    /// Real parameters the FMU adds: f_max = 1100, df = 1101, k_SN, N_ref, T_DEL = 1102..1104.
    pub const FMU_PARAM: u32 = 1100;
    /// Integer parameters: road_source = 2000, road_class, seed, mode, road_generator.
    pub const INTEGER: u32 = 2000;
}

/// Defaults of the FMU's own parameters.
pub mod defaults {
    pub const ROAD_SOURCE: i32 = 1;
    /// ISO 8608 class C.
    pub const ROAD_CLASS: i32 = 3;
    pub const SEED: i32 = 1;
    pub const MODE: i32 = 1;
    /// The streaming road that never repeats.
    pub const ROAD_GENERATOR: i32 = 1;
    /// The paper's analysis band: 0..20 Hz.
    pub const F_MAX: f64 = 20.0;
    /// 1025 spectral lines over 0..20 Hz.
    pub const DF: f64 = 20.0 / 1025.0;
    /// S-N exponent of DEL_dirlik (`crate::fatigue::DEFAULT_K`).
    pub const K_SN: f64 = crate::fatigue::DEFAULT_K;
    /// Reference cycle count of DEL_dirlik (`crate::fatigue::DEFAULT_N_REF`).
    pub const N_REF: f64 = crate::fatigue::DEFAULT_N_REF;
    /// DEL_dirlik counts the cycles of one hour.
    pub const T_DEL: f64 = crate::fatigue::spectral::DEFAULT_DURATION;
}

fn param(
    name: Cow<'static, str>,
    vr: u32,
    unit: &'static str,
    start: f64,
    min: Option<f64>,
    description: Cow<'static, str>,
    binding: Binding,
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        unit: Some(unit),
        display_unit: (unit == "m/s").then_some("km/h"),
        start: Some(start),
        min,
        max: None,
        description,
        binding,
    }
}

fn int_param(
    name: &'static str,
    vr: u32,
    start: i32,
    min: i32,
    max: Option<i32>,
    description: &'static str,
    binding: Binding,
) -> Variable {
    Variable {
        name: Cow::Borrowed(name),
        vr,
        ty: VarType::Integer,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        unit: None,
        display_unit: None,
        start: Some(start as f64),
        min: Some(min as f64),
        max: max.map(|m| m as f64),
        description: Cow::Borrowed(description),
        binding,
    }
}

fn computed(
    name: Cow<'static, str>,
    vr: u32,
    causality: Causality,
    unit: &'static str,
    description: Cow<'static, str>,
    binding: Binding,
) -> Variable {
    let variability = match causality {
        Causality::Output => Variability::Continuous,
        _ => Variability::Fixed,
    };
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality,
        variability,
        initial: Some(Initial::Calculated),
        unit: Some(unit),
        display_unit: (unit == "m/s").then_some("km/h"),
        start: None,
        min: None,
        max: None,
        description,
        binding,
    }
}

/// Builds the table from the core's parameter and output tables.
pub fn build(model: &Model) -> Vec<Variable> {
    let p = &model.params;
    let mut v = Vec::new();
    for k in 0..NZETA {
        v.push(Variable {
            name: format!("zeta_{}", k + 1).into(),
            vr: vr_base::INPUT + k as u32,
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
        });
    }
    for (i, o) in model.outputs.iter().enumerate() {
        v.push(computed(
            o.name.clone().into(),
            vr_base::OUTPUT + i as u32,
            Causality::Output,
            o.unit,
            o.description.clone().into(),
            Binding::Output(i),
        ));
    }
    v.push(computed(
        "F_total".into(),
        vr_base::FMU_OUTPUT,
        Causality::Output,
        "N",
        "Total vertical force of the fifth wheel on the semitrailer, F_stat + F, positive up".into(),
        Binding::F_total,
    ));
    for i in 0..NQ {
        v.push(computed(
            format!("f_{}", i + 1).into(),
            vr_base::CALCULATED + 1 + i as u32,
            Causality::CalculatedParameter,
            "Hz",
            format!(
                "Undamped natural frequency number {} (ascending), eqs. (71)-(73)",
                i + 1
            )
            .into(),
            Binding::Calculated(Calculated::NaturalFrequency(i)),
        ));
    }
    let calc = [
        (
            "F_stat",
            "Static load of the fifth wheel on the semitrailer, positive up",
            Calculated::F_stat,
        ),
        (
            "sigma_F",
            "Standard deviation of F from the spectral analysis for the current v and road, eq. (68)",
            Calculated::sigma_F,
        ),
        ("F_max", "F_stat + 3 sigma_F, eq. (70)", Calculated::F_max),
        ("F_min", "F_stat - 3 sigma_F, eq. (70)", Calculated::F_min),
        (
            "DEL_dirlik",
            "Damage-equivalent load range (Dirlik 1985) of F for the current v and road: (sum n dF^k / N_ref)^(1/k) with k = k_SN over the cycles of T_DEL (docs/fatigue.md)",
            Calculated::DEL_dirlik,
        ),
    ];
    for (j, (name, desc, c)) in calc.into_iter().enumerate() {
        v.push(computed(
            name.into(),
            vr_base::CALCULATED + 1 + NQ as u32 + j as u32,
            Causality::CalculatedParameter,
            "N",
            desc.into(),
            Binding::Calculated(c),
        ));
    }
    for (i, f) in Params::FIELDS.iter().enumerate() {
        let vr = vr_base::PARAM + i as u32;
        if f.name == "S_d0" {
            v.push(param(
                f.name.into(),
                vr,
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
            v.push(param(
                f.name.into(),
                vr,
                f.unit,
                (f.get)(p),
                f.kind.min(),
                f.description.into(),
                Binding::Param(i),
            ));
        }
    }
    v.push(param(
        "f_max".into(),
        vr_base::FMU_PARAM,
        "Hz",
        defaults::F_MAX,
        Some(0.0),
        "Upper frequency of the spectral band for sigma_F and the road generator".into(),
        Binding::f_max,
    ));
    v.push(param(
        "df".into(),
        vr_base::FMU_PARAM + 1,
        "Hz",
        defaults::DF,
        Some(0.0),
        "Line spacing of the periodic road realization (road_source 3 with mode 2 or road_generator 2); it repeats after 1/df, refined to 1/(stopTime - startTime) when that is longer".into(),
        Binding::df,
    ));
    v.push(param(
        "k_SN".into(),
        vr_base::FMU_PARAM + 2,
        "1",
        defaults::K_SN,
        Some(0.0),
        "S-N exponent k of N dF^k = C (ranges) for DEL_dirlik".into(),
        Binding::k_SN,
    ));
    v.push(param(
        "N_ref".into(),
        vr_base::FMU_PARAM + 3,
        "1",
        defaults::N_REF,
        Some(0.0),
        "Reference cycle count of DEL_dirlik (the DEL does that damage in N_ref cycles)".into(),
        Binding::N_ref,
    ));
    v.push(param(
        "T_DEL".into(),
        vr_base::FMU_PARAM + 4,
        "s",
        defaults::T_DEL,
        Some(0.0),
        "Duration whose cycles DEL_dirlik counts".into(),
        Binding::T_DEL,
    ));
    v.push(int_param(
        "road_source",
        vr_base::INTEGER,
        defaults::ROAD_SOURCE,
        1,
        Some(3),
        "1 = six inputs zeta_1..zeta_6; 2 = zeta_1 only, delayed to axles 2-6 by eqs. (26)-(30); 3 = internal seeded ISO 8608 generator",
        Binding::RoadSource,
    ));
    v.push(int_param(
        "road_class",
        vr_base::INTEGER + 1,
        defaults::ROAD_CLASS,
        1,
        Some(8),
        "ISO 8608 road class 1..8 = A..H (used when S_d0 = 0)",
        Binding::RoadClass,
    ));
    v.push(int_param(
        "seed",
        vr_base::INTEGER + 2,
        defaults::SEED,
        0,
        None,
        "Seed of the road generator (road_source 3, mode 2)",
        Binding::Seed,
    ));
    v.push(int_param(
        "mode",
        vr_base::INTEGER + 3,
        defaults::MODE,
        1,
        Some(2),
        "1 = time-domain integration; 2 = spectral IDFT playback",
        Binding::Mode,
    ));
    v.push(int_param(
        "road_generator",
        vr_base::INTEGER + 4,
        defaults::ROAD_GENERATOR,
        1,
        Some(2),
        "Generated road of mode 1 (road_source 3): 1 = streaming overlap-add of independent seeded blocks, never repeats; 2 = the periodic line spectrum of mode 2 (period 1/df)",
        Binding::RoadGenerator,
    ));
    v
}

/// The table for the default parameter set (names and references never depend on values):
/// [`build`] of the default model, compiled in as `table_gen::TABLE` so that the library holds
/// no heap memory of its own (nothing is left behind when a host unloads it). A test checks
/// that the compiled-in table is what `build` gives.
pub fn table() -> &'static [Variable] {
    &super::table_gen::TABLE
}

/// [`build`] for the default parameter set: the source of `table_gen.rs`.
pub fn build_default() -> Vec<Variable> {
    build(&default_model())
}

pub fn default_model() -> Model {
    Model::new(&Params::default()).expect("the default parameter set is valid")
}

/// Looks a variable up by value reference and type.
pub fn find(ty: VarType, vr: u32) -> Option<&'static Variable> {
    Lookup::get().find(ty, vr)
}

/// Dense index over 0..=max vr into `table`: `u16::MAX` where no variable has that reference.
pub fn index_of(table: &[Variable]) -> Vec<u16> {
    let max = table.iter().map(|v| v.vr).max().unwrap_or(0) as usize;
    let mut ix = vec![u16::MAX; max + 1];
    for (i, v) in table.iter().enumerate() {
        ix[v.vr as usize] = i as u16;
    }
    ix
}

/// O(1) value-reference lookup: a dense index over 0..=max vr into the table.
#[derive(Debug, Clone, Copy)]
pub struct Lookup {
    table: &'static [Variable],
    index: &'static [u16],
}

impl Lookup {
    pub fn get() -> Lookup {
        Lookup {
            table: table(),
            index: &super::table_gen::INDEX,
        }
    }

    #[inline]
    pub fn find(&self, ty: VarType, vr: u32) -> Option<&'static Variable> {
        let i = *self.index.get(vr as usize)?;
        self.table.get(i as usize).filter(|v| v.ty == ty)
    }
}

/// The C identifier of a variable's value reference: `KINGPIN_VR_` + the name with every
/// character outside [A-Za-z0-9_] dropped, e.g. `der(z_1)` -> `KINGPIN_VR_der_z_1`. Case is kept
/// (f_max and F_max are different variables).
pub fn c_name(name: &str) -> String {
    let mut s = String::from("KINGPIN_VR_");
    let mut last_us = true;
    for ch in name.chars() {
        if ch.is_ascii_alphanumeric() {
            s.push(ch);
            last_us = false;
        } else if !last_us {
            s.push('_');
            last_us = true;
        }
    }
    while s.ends_with('_') {
        s.pop();
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_references_and_c_names_are_unique() {
        let t = table();
        let names: HashSet<_> = t.iter().map(|v| &*v.name).collect();
        let vrs: HashSet<_> = t.iter().map(|v| v.vr).collect();
        let cnames: HashSet<_> = t.iter().map(|v| c_name(&v.name)).collect();
        assert_eq!(names.len(), t.len());
        assert_eq!(vrs.len(), t.len());
        assert_eq!(cnames.len(), t.len());
        assert_eq!(c_name("der(z_1)"), "KINGPIN_VR_der_z_1");
    }

    #[test]
    fn issue_variable_names_are_all_present() {
        let names: HashSet<_> = table().iter().map(|v| v.name.clone()).collect();
        let mut want: Vec<String> = "m_S m_T I_S I_T L_1S L_S2 L_23 L_SB L_B4 L_4T L_T5 L_56 l_op g v \
            road_source road_class S_d0 Omega_0 w L_min L_max f_max seed df mode F F_total \
            z_1 z_2 z_T z_S alpha_S alpha_T z_B F_stat sigma_F F_max F_min"
            .split_whitespace()
            .map(String::from)
            .collect();
        for i in 1..=6 {
            for pat in [
                "m_1{}",
                "k_{}",
                "k_1{}",
                "c_{}",
                "c_1{}",
                "zeta_{}",
                "road_{}",
                "u_{}",
                "u_1{}",
                "z_1{}",
                "der(z_1{})",
            ] {
                want.push(pat.replace("{}", &i.to_string()));
            }
        }
        for i in 1..=9 {
            want.push(format!("f_{i}"));
        }
        for n in ["der(z_1)", "der(z_2)", "der(z_T)"] {
            want.push(n.into());
        }
        for w in &want {
            assert!(names.contains(w.as_str()), "variable {w} is missing");
        }
    }

    #[test]
    fn references_follow_the_documented_bases() {
        let by_name = |n: &str| table().iter().find(|v| v.name == n).unwrap().vr;
        assert_eq!(by_name("zeta_1"), 1);
        assert_eq!(by_name("F"), 100);
        assert_eq!(by_name("F_total"), 200);
        assert_eq!(by_name("f_1"), 301);
        assert_eq!(by_name("F_min"), 313);
        assert_eq!(by_name("DEL_dirlik"), 314);
        assert_eq!(by_name("df"), 1101);
        assert_eq!(by_name("k_SN"), 1102);
        assert_eq!(by_name("N_ref"), 1103);
        assert_eq!(by_name("T_DEL"), 1104);
        assert_eq!(by_name("m_S"), 1000);
        assert_eq!(by_name("f_max"), 1100);
        assert_eq!(by_name("road_source"), 2000);
        assert_eq!(by_name("mode"), 2003);
    }
}
