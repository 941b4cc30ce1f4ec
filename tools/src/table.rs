//! The builder of the variable table: every FMU variable, from the core's tables
//! (`Params::FIELDS`, `Model::outputs`) and the FMU's own parameters, without value
//! references. [`crate::frozen`] gives each its VR from `modelDescription/value_references.txt`;
//! the result is what `src/fmi/table_gen.rs` compiles into the library, and what every writer
//! (modelDescription.xml, the C header, the documentation) reads.
#![allow(non_snake_case)]

use kingpin::fmi::variables::{
    defaults, Binding, Calculated, Causality, Initial, VarType, Variability, Variable,
};
use kingpin::model::nonlinear::{Nonlinear, C_REB, F_FR, GAP_C, GAP_R, K_BS};
use kingpin::model::{Model, Params, NQ, NZETA};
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

/// The groups (documented in docs/fmu.md and the FMU's index.html).
pub mod group {
    use super::Group;
    /// zeta_1..zeta_6 = 1..6.
    pub const INPUT: Group = Group {
        name: "inputs",
        first: 1,
        end: 100,
    };
    /// `Model::outputs`: F = 100, z_1 = 101, ...
    pub const OUTPUT: Group = Group {
        name: "outputs of the core",
        first: 100,
        end: 200,
    };
    /// Outputs the FMU adds: F_total = 200; N_1..N_6 = 201..206, B_1..B_6 = 207..212 (Real),
    /// contact_1..contact_6 = 213..218 (Boolean).
    pub const FMU_OUTPUT: Group = Group {
        name: "outputs of the FMU",
        first: 200,
        end: 300,
    };
    /// Calculated parameters: f_1..f_9 = 301..309, F_stat, sigma_F, F_max, F_min = 310..313,
    /// DEL_dirlik = 314.
    pub const CALCULATED: Group = Group {
        name: "calculated parameters",
        first: 301,
        end: 1000,
    };
    /// `Params::FIELDS`: m_S = 1000, ...
    pub const PARAM: Group = Group {
        name: "model parameters",
        first: 1000,
        end: 1100,
    };
    /// Real parameters the FMU adds: f_max = 1100, df = 1101, k_SN, N_ref, T_DEL = 1102..1104;
    /// the nonlinear options gap_c_1..6, gap_r_1..6, k_bs_1..6, c_reb_1..6, F_fr_1..6 =
    /// 1105..1134, v_fr = 1135.
    pub const FMU_PARAM: Group = Group {
        name: "FMU Real parameters",
        first: 1100,
        end: 2000,
    };
    /// Integer parameters: road_source = 2000, road_class, seed, mode, road_generator.
    pub const INTEGER: Group = Group {
        name: "Integer parameters",
        first: 2000,
        end: 3000,
    };
    /// Boolean parameters: tire_liftoff = 3000.
    pub const BOOLEAN: Group = Group {
        name: "Boolean parameters",
        first: 3000,
        end: 4000,
    };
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
    Draft {
        group,
        var: Variable {
            name,
            vr: UNASSIGNED,
            ty: VarType::Real,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            unit: Some(unit),
            display_unit: None,
            start: Some(start),
            min,
            max: None,
            description,
            binding,
        },
    }
}

fn int_param(
    name: &'static str,
    group: Group,
    start: i32,
    min: i32,
    max: Option<i32>,
    description: &'static str,
    binding: Binding,
) -> Draft {
    Draft {
        group,
        var: Variable {
            name: Cow::Borrowed(name),
            vr: UNASSIGNED,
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
        },
    }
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
    Draft {
        group,
        var: Variable {
            name,
            vr: UNASSIGNED,
            ty: VarType::Real,
            causality,
            variability,
            initial: Some(Initial::Calculated),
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

/// Builds the table, without value references, from the core's parameter and output tables
/// (in their order; [`crate::frozen`] gives every variable its VR).
pub fn build(model: &Model) -> Vec<Draft> {
    let p = &model.params;
    let mut v = Vec::new();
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
    v.push(computed(
        "F_total".into(),
        group::FMU_OUTPUT,
        Causality::Output,
        "N",
        "Total vertical force of the fifth wheel on the semitrailer, F_stat + F, positive up".into(),
        Binding::F_total,
    ));
    for k in 0..NZETA {
        v.push(computed(
            format!("N_{}", k + 1).into(),
            group::FMU_OUTPUT,
            Causality::Output,
            "N",
            format!(
                "Total tire contact force of axle {} (static load N0 + dynamic part), >= 0 with tire_liftoff; the linear tire may give < 0",
                k + 1
            )
            .into(),
            Binding::TireForce(k),
        ));
    }
    for k in 0..NZETA {
        v.push(computed(
            format!("B_{}", k + 1).into(),
            group::FMU_OUTPUT,
            Causality::Output,
            "N",
            format!(
                "Bump-stop force of suspension {} (compression > 0; 0 between the gaps gap_r_{} and gap_c_{})",
                k + 1,
                k + 1,
                k + 1
            )
            .into(),
            Binding::BumpForce(k),
        ));
    }
    for k in 0..NZETA {
        let mut d = computed(
            format!("contact_{}", k + 1).into(),
            group::FMU_OUTPUT,
            Causality::Output,
            "1",
            format!(
                "Tire {} is on the ground (N_{} > 0); always true without tire_liftoff (the linear tire cannot lift off)",
                k + 1,
                k + 1
            )
            .into(),
            Binding::Contact(k),
        );
        d.var.ty = VarType::Boolean;
        d.var.unit = None;
        d.var.variability = Variability::Discrete;
        v.push(d);
    }
    for i in 0..NQ {
        v.push(computed(
            format!("f_{}", i + 1).into(),
            group::CALCULATED,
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
    for (name, desc, c) in calc {
        v.push(computed(
            name.into(),
            group::CALCULATED,
            Causality::CalculatedParameter,
            "N",
            desc.into(),
            Binding::Calculated(c),
        ));
    }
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
    v.push(param(
        "f_max".into(),
        group::FMU_PARAM,
        "Hz",
        defaults::F_MAX,
        Some(POSITIVE_MIN),
        "Upper frequency of the spectral band for sigma_F and the road generator".into(),
        Binding::f_max,
    ));
    v.push(param(
        "df".into(),
        group::FMU_PARAM,
        "Hz",
        defaults::DF,
        Some(POSITIVE_MIN),
        "Line spacing of the periodic road realization (road_source 3 with mode 2 or road_generator 2); it repeats after 1/df, refined to 1/(stopTime - startTime) when that is longer".into(),
        Binding::df,
    ));
    v.push(param(
        "k_SN".into(),
        group::FMU_PARAM,
        "1",
        defaults::K_SN,
        Some(POSITIVE_MIN),
        "S-N exponent k of N dF^k = C (ranges) for DEL_dirlik".into(),
        Binding::k_SN,
    ));
    v.push(param(
        "N_ref".into(),
        group::FMU_PARAM,
        "1",
        defaults::N_REF,
        Some(POSITIVE_MIN),
        "Reference cycle count of DEL_dirlik (the DEL does that damage in N_ref cycles)".into(),
        Binding::N_ref,
    ));
    v.push(param(
        "T_DEL".into(),
        group::FMU_PARAM,
        "s",
        defaults::T_DEL,
        Some(POSITIVE_MIN),
        "Duration whose cycles DEL_dirlik counts".into(),
        Binding::T_DEL,
    ));
    nonlinear_params(p, &mut v);
    v.push(int_param(
        "road_source",
        group::INTEGER,
        defaults::ROAD_SOURCE,
        1,
        Some(3),
        "1 = six inputs zeta_1..zeta_6; 2 = zeta_1 only, delayed to axles 2-6 by eqs. (26)-(30); 3 = internal seeded ISO 8608 generator",
        Binding::RoadSource,
    ));
    v.push(int_param(
        "road_class",
        group::INTEGER,
        defaults::ROAD_CLASS,
        1,
        Some(8),
        "ISO 8608 road class 1..8 = A..H (used when S_d0 = 0)",
        Binding::RoadClass,
    ));
    v.push(int_param(
        "seed",
        group::INTEGER,
        defaults::SEED,
        0,
        // Declared, not implied by the type: the CLI's --seed has the same range (MAX_SEED).
        Some(kingpin::realize::MAX_SEED as i32),
        "Seed of the road generator (road_source 3, mode 2): 0..2147483647, as the CLI's --seed",
        Binding::Seed,
    ));
    v.push(int_param(
        "mode",
        group::INTEGER,
        defaults::MODE,
        1,
        Some(2),
        "1 = time-domain integration; 2 = spectral IDFT playback",
        Binding::Mode,
    ));
    v.push(int_param(
        "road_generator",
        group::INTEGER,
        defaults::ROAD_GENERATOR,
        1,
        Some(2),
        "Generated road of mode 1 (road_source 3): 1 = streaming overlap-add of independent seeded blocks, never repeats; 2 = the periodic line spectrum of mode 2 (period 1/df)",
        Binding::RoadGenerator,
    ));
    let field = Nonlinear::field("tire_liftoff").expect("a nonlinear option");
    v.push(Draft {
        group: group::BOOLEAN,
        var: Variable {
            name: Cow::Borrowed(field.name),
            vr: UNASSIGNED,
            ty: VarType::Boolean,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            unit: None,
            display_unit: None,
            start: Some(0.0),
            min: None,
            max: None,
            description: Cow::Borrowed(
                "Tires may lift off: N_i = max(0, N0_i + k_1i u_1i + c_1i du_1i/dt) while in contact (docs/nonlinear.md); false = linear tires",
            ),
            binding: Binding::Nonlinear(field.name),
        },
    });
    v
}

/// The Real nonlinear options of issue 12 (docs/nonlinear.md), in the order: gap_c_i,
/// gap_r_i, k_bs_i, c_reb_i, F_fr_i, then v_fr; names, units and descriptions from the core's
/// `Nonlinear::field`. A gap's start is +inf ("no bump stop", written `INF`); c_reb_i starts at
/// the default c_i and, until it is set, follows c_i (docs/fmu.md).
fn nonlinear_params(p: &Params, v: &mut Vec<Draft>) {
    let c = p.c_susp();
    let families: [(&[&'static str; NZETA], Option<f64>); 5] = [
        (&GAP_C, Some(0.0)),
        (&GAP_R, Some(0.0)),
        (&K_BS, Some(POSITIVE_MIN)),
        (&C_REB, Some(0.0)),
        (&F_FR, Some(0.0)),
    ];
    let defaults = Nonlinear::default();
    for (names, min) in families {
        for (i, name) in names.iter().enumerate() {
            let f = Nonlinear::field(name).expect("a nonlinear option");
            let (start, description): (f64, Cow<'static, str>) = if names == &C_REB {
                (
                    c[i],
                    format!(
                        "Rebound damping (du_{n}/dt < 0) of suspension {n}; not set, it is c_{n} (and follows a change of c_{n}); set, it is kept",
                        n = i + 1
                    )
                    .into(),
                )
            } else {
                let x = defaults.get(name, p).expect("a nonlinear option");
                let d = f.description.replace("(inf: none)", "(INF, the default: none)");
                (x, format!("{d}, suspension {}", i + 1).into())
            };
            v.push(param(
                f.name.into(),
                group::FMU_PARAM,
                f.unit,
                start,
                min,
                description,
                Binding::Nonlinear(f.name),
            ));
        }
    }
    let f = Nonlinear::field("v_fr").expect("a nonlinear option");
    v.push(param(
        f.name.into(),
        group::FMU_PARAM,
        f.unit,
        defaults.v_fr,
        Some(POSITIVE_MIN),
        f.description.into(),
        Binding::Nonlinear(f.name),
    ));
}
