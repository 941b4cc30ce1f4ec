//! The FMU's own variables: what the FMU adds to the core's tables (`Params::FIELDS`,
//! `Model::outputs`, `Nonlinear::FIELDS`), one row each, as `params!` declares the paper's
//! symbols. Three tables:
//!
//! - [`FmuParams::FIELDS`]: the FMU's own parameters (f_max, df, ..., road_source, mode), with
//!   the struct of their values that `slave::Config` holds (typed: `mode` is a [`Mode`]);
//! - [`OUTPUTS`]: the outputs the FMU adds (F_total, N_i, B_i, contact_i, lifted_any), each
//!   with the function that reads it from the engine;
//! - [`CALCULATED`]: the calculated parameters (f_i, F_stat, sigma_F, ...), each with the
//!   function that reads it from [`CalcValues`].
//!
//! The generator `fmu-gen` (tools/) builds the variable table from these rows (the variable's
//! `Binding` is its row), the slave reads the values through them. A name with `{k}` is a
//! family of `count` variables, k = 1..count ([`numbered`]).
#![allow(non_snake_case)]

use super::engine::Engine;
use super::variable::VarType;
use crate::model::params::Kind;
use crate::model::{Model, F_INDEX, NQ, NZETA};
use crate::sim::RoadSource;

/// The name or description of member `k` (0-based) of a family: `{k}` becomes k + 1.
pub fn numbered(template: &str, k: usize) -> String {
    template.replace("{k}", &(k + 1).to_string())
}

/// What a parameter feeds among the calculated values: the dependencies a calculated
/// parameter declares in the model description ([`Calculated::from`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feeds {
    /// M and K: masses, moments of inertia, stiffnesses, lengths (the undamped modes).
    Body,
    /// The gravitational acceleration g: the static loads only.
    Gravity,
    /// What the spectral analysis reads besides M and K: damping, speed, footprint, the road
    /// (S_d0, road_class, Omega_0, w, L_min, L_max) and the band f_max.
    Spectrum,
    /// The S-N settings of the damage-equivalent load (k_SN, N_ref, T_DEL).
    Fatigue,
    /// Only the time-domain run (the road source, the generator, the mode, the nonlinear
    /// options): no calculated parameter.
    Run,
}

/// An Integer parameter's value: an i32, or an enum of FMU codes (`mode` 1 or 2, ...).
pub trait IntegerValue: Copy {
    fn code(self) -> i32;
    /// None for a code that names no value (the declared min..=max keeps such codes out).
    fn from_code(code: i32) -> Option<Self>;
}

impl IntegerValue for i32 {
    fn code(self) -> i32 {
        self
    }
    fn from_code(code: i32) -> Option<i32> {
        Some(code)
    }
}

/// Declares an enum whose variants are FMU Integer codes.
macro_rules! coded {
    ($(#[$meta:meta])* pub enum $Name:ident { $( $(#[$vmeta:meta])* $Variant:ident = $code:literal, )+ }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum $Name {
            $( $(#[$vmeta])* $Variant, )+
        }

        impl IntegerValue for $Name {
            fn code(self) -> i32 {
                match self {
                    $( $Name::$Variant => $code, )+
                }
            }
            fn from_code(code: i32) -> Option<$Name> {
                match code {
                    $( $code => Some($Name::$Variant), )+
                    _ => None,
                }
            }
        }
    };
}

coded! {
    /// `mode`: what advances the instance.
    pub enum Mode {
        /// 1: time-domain integration of the model (linear or nonlinear), any road source.
        TimeDomain = 1,
        /// 2: playback of the spectral IDFT realizations of the generated road (linear).
        Spectral = 2,
    }
}

coded! {
    /// `road_generator`: mode 1's generated road (road_source 3).
    pub enum RoadGenerator {
        /// 1: overlap-add of independent seeded blocks; never repeats.
        Streaming = 1,
        /// 2: the periodic line spectrum of mode 2 (period 1/df).
        Periodic = 2,
    }
}

impl IntegerValue for RoadSource {
    fn code(self) -> i32 {
        RoadSource::code(self) as i32
    }
    fn from_code(code: i32) -> Option<RoadSource> {
        [
            RoadSource::SixInputs,
            RoadSource::FrontAxleDelayed,
            RoadSource::Generated,
        ]
        .into_iter()
        .find(|s| RoadSource::code(*s) as i32 == code)
    }
}

/// One FMU parameter of [`FmuParams::FIELDS`].
#[derive(Clone, Copy)]
pub struct Setting {
    pub name: &'static str,
    /// Real or Integer.
    pub ty: VarType,
    /// None for an Integer.
    pub unit: Option<&'static str>,
    /// A Real's validation rule (its `Kind::check`; the declared min is `Kind::min`).
    pub kind: Option<Kind>,
    /// An Integer's declared range.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub feeds: Feeds,
    pub description: &'static str,
    pub get: fn(&FmuParams) -> f64,
    /// `x` is finite and within the declared range (an Integer: a whole number in min..=max).
    pub set: fn(&mut FmuParams, f64),
}

impl Setting {
    /// The default value (the model description's start value).
    pub fn start(&self) -> f64 {
        (self.get)(&FmuParams::default())
    }
}

impl std::fmt::Debug for Setting {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Setting").field("name", &self.name).finish()
    }
}

/// The FMU's own parameters as a struct ([`FmuParams`]) and a table of rows.
macro_rules! fmu_params {
    (
        real { $( $name:ident = $default:expr, $kind:ident, $unit:literal, $feeds:ident, $desc:literal; )* }
        integer { $( $iname:ident : $ity:ty = $idefault:expr, $min:literal ..= $max:expr, $ifeeds:ident,
                     $idesc:literal; )* }
    ) => {
        /// The FMU's own parameters (the paper's symbols are `Params`, the nonlinear options
        /// `Nonlinear`).
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct FmuParams {
            $( #[doc = $desc] #[doc = concat!(" [", $unit, "]")] pub $name: f64, )*
            $( #[doc = $idesc] pub $iname: $ity, )*
        }

        impl Default for FmuParams {
            fn default() -> Self {
                FmuParams { $( $name: $default, )* $( $iname: $idefault, )* }
            }
        }

        impl FmuParams {
            /// Every FMU parameter: the Reals, then the Integers.
            pub const FIELDS: &'static [Setting] = &[
                $( Setting {
                    name: stringify!($name), ty: VarType::Real, unit: Some($unit),
                    kind: Some(Kind::$kind), min: Kind::$kind.min(), max: None,
                    feeds: Feeds::$feeds, description: $desc,
                    get: |s| s.$name, set: |s, x| s.$name = x,
                }, )*
                $( Setting {
                    name: stringify!($iname), ty: VarType::Integer, unit: None, kind: None,
                    min: Some($min as f64), max: Some($max as f64),
                    feeds: Feeds::$ifeeds, description: $idesc,
                    get: |s| IntegerValue::code(s.$iname) as f64,
                    set: |s, x| {
                        s.$iname = IntegerValue::from_code(x as i32)
                            .expect("a code within the declared range")
                    },
                }, )*
            ];
        }
    };
}

fmu_params! {
    real {
        f_max = 20.0, Positive, "Hz", Spectrum,
            "Upper frequency of the spectral band for sigma_F and the road generator";
        df = crate::realize::DEFAULT_DF, Positive, "Hz", Run,
            "Line spacing of the periodic road realization (road_source 3 with mode 2 or road_generator 2); it repeats after 1/df, refined to 1/(stopTime - startTime) when that is longer";
        k_SN = crate::fatigue::DEFAULT_K, Positive, "1", Fatigue,
            "S-N exponent k of N dF^k = C (ranges) for DEL_dirlik";
        N_ref = crate::fatigue::DEFAULT_N_REF, Positive, "1", Fatigue,
            "Reference cycle count of DEL_dirlik (the DEL does that damage in N_ref cycles)";
        T_DEL = crate::fatigue::spectral::DEFAULT_DURATION, Positive, "s", Fatigue,
            "Duration whose cycles DEL_dirlik counts";
    }
    integer {
        road_source: RoadSource = RoadSource::SixInputs, 1..=3, Run,
            "1 = six inputs zeta_1..zeta_6; 2 = zeta_1 only, delayed to axles 2-6 by eqs. (26)-(30); 3 = internal seeded ISO 8608 generator";
        // ISO 8608 class C.
        road_class: i32 = 3, 1..=8, Spectrum,
            "ISO 8608 road class 1..8 = A..H (used when S_d0 = 0)";
        // Declared, not implied by the type: the CLI's --seed has the same range (MAX_SEED).
        seed: i32 = 1, 0..=crate::realize::MAX_SEED, Run,
            "Seed of the road generator (road_source 3, mode 2): 0..2147483647, as the CLI's --seed";
        mode: Mode = Mode::TimeDomain, 1..=2, Run,
            "1 = time-domain integration; 2 = spectral IDFT playback";
        road_generator: RoadGenerator = RoadGenerator::Streaming, 1..=2, Run,
            "Generated road of mode 1 (road_source 3): 1 = streaming overlap-add of independent seeded blocks, never repeats; 2 = the periodic line spectrum of mode 2 (period 1/df)";
        nonlinear_step_budget: i32 = 0, 0..=i32::MAX, Run,
            "Work units one communication step (DoStep) of the nonlinear model (mode 1, some nonlinear option on) may take: evaluations of the characteristics + Jacobian factorizations + 256 per step-matrix exponential; a step that would take more returns an error naming this parameter instead of overrunning (docs/nonlinear.md, Work budget); 0 = no budget";
    }
}

/// Which inputs an output depends on directly at a communication point, as the row of a core
/// output (`Model::outputs`) that has the same direct terms.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedthrough {
    /// None: a function of positions only.
    None,
    /// The direct terms of the core output of this name (`{k}`: the member's number).
    Of(&'static str),
    /// The direct terms of every member k = 1..6 of this family of core outputs.
    OfEvery(&'static str),
}

/// One output (or family of outputs) the FMU adds to the core's.
#[derive(Clone, Copy)]
pub struct Output {
    /// `{k}` in a family of `count` members.
    pub name: &'static str,
    pub count: usize,
    /// Real (continuous) or Boolean (discrete: FMI allows `continuous` for Reals only).
    pub ty: VarType,
    pub unit: Option<&'static str>,
    pub description: &'static str,
    pub feedthrough: Feedthrough,
    /// The value of member k at the engine's current time (a Boolean as 0/1).
    pub get: fn(&Engine, &Model, usize) -> f64,
}

impl std::fmt::Debug for Output {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Output").field("name", &self.name).finish()
    }
}

/// The outputs the FMU adds to `Model::outputs`.
pub const OUTPUTS: &[Output] = &[
    Output {
        name: "F_total",
        count: 1,
        ty: VarType::Real,
        unit: Some("N"),
        description: "Total vertical force of the fifth wheel on the semitrailer, F_stat + F, positive up",
        feedthrough: Feedthrough::Of("F"),
        get: |e, m, _| m.statics.F_stat + e.output(F_INDEX),
    },
    Output {
        name: "N_{k}",
        count: NZETA,
        ty: VarType::Real,
        unit: Some("N"),
        description: "Total tire contact force of axle {k} (static load N0 + dynamic part), >= 0 with tire_liftoff; the linear tire may give < 0",
        // N_k has the direct terms of the tire deflection u_1k and its rate.
        feedthrough: Feedthrough::Of("u_1{k}"),
        get: |e, _, k| e.contact_forces().N[k],
    },
    Output {
        name: "B_{k}",
        count: NZETA,
        ty: VarType::Real,
        unit: Some("N"),
        description: "Bump-stop force of suspension {k} (compression > 0; 0 between the gaps gap_r_{k} and gap_c_{k})",
        // A function of the suspension deflection u_k, a position.
        feedthrough: Feedthrough::None,
        get: |e, _, k| e.contact_forces().B[k],
    },
    Output {
        name: "contact_{k}",
        count: NZETA,
        ty: VarType::Boolean,
        unit: None,
        description: "Tire {k} is on the ground (N_{k} > 0); always true without tire_liftoff (the linear tire cannot lift off)",
        // A function of N_k.
        feedthrough: Feedthrough::Of("u_1{k}"),
        get: |e, _, k| e.contact_forces().contact[k] as u8 as f64,
    },
    Output {
        name: "lifted_any",
        count: 1,
        ty: VarType::Boolean,
        unit: None,
        description: "Some tire is off the ground: not every contact_i is true (with tire_liftoff: some N_i <= 0); always false without tire_liftoff and in mode 2 (the linear tire cannot lift off)",
        // A function of every N_k.
        feedthrough: Feedthrough::OfEvery("u_1{k}"),
        get: |e, _, _| e.lifted_any() as u8 as f64,
    },
];

/// The calculated parameters, computed once per parameter set (`slave::config`), read by rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalcValues {
    /// Undamped natural frequencies f_1..f_9 [Hz], ascending.
    pub f: [f64; NQ],
    pub F_stat: f64,
    pub sigma_F: f64,
    /// NaN when it is out of the floating-point range (reading it is then an error).
    pub DEL_dirlik: f64,
}

/// One calculated parameter (or family) of [`CALCULATED`].
#[derive(Clone, Copy)]
pub struct Calculated {
    /// `{k}` in a family of `count` members.
    pub name: &'static str,
    pub count: usize,
    pub unit: &'static str,
    pub description: &'static str,
    /// The parameters it depends on, by what they feed.
    pub from: &'static [Feeds],
    pub get: fn(&CalcValues, usize) -> f64,
}

impl std::fmt::Debug for Calculated {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Calculated").field("name", &self.name).finish()
    }
}

/// The calculated parameters.
pub const CALCULATED: &[Calculated] = &[
    Calculated {
        name: "f_{k}",
        count: NQ,
        unit: "Hz",
        description: "Undamped natural frequency number {k} (ascending), eqs. (71)-(73)",
        from: &[Feeds::Body],
        get: |c, k| c.f[k],
    },
    Calculated {
        name: "F_stat",
        count: 1,
        unit: "N",
        description: "Static load of the fifth wheel on the semitrailer, positive up",
        from: &[Feeds::Body, Feeds::Gravity],
        get: |c, _| c.F_stat,
    },
    Calculated {
        name: "sigma_F",
        count: 1,
        unit: "N",
        description: "Standard deviation of F from the spectral analysis for the current v and road, eq. (68)",
        from: &[Feeds::Body, Feeds::Spectrum],
        get: |c, _| c.sigma_F,
    },
    Calculated {
        name: "F_max",
        count: 1,
        unit: "N",
        description: "F_stat + 3 sigma_F, eq. (70)",
        from: &[Feeds::Body, Feeds::Gravity, Feeds::Spectrum],
        get: |c, _| c.F_stat + 3.0 * c.sigma_F,
    },
    Calculated {
        name: "F_min",
        count: 1,
        unit: "N",
        description: "F_stat - 3 sigma_F, eq. (70)",
        from: &[Feeds::Body, Feeds::Gravity, Feeds::Spectrum],
        get: |c, _| c.F_stat - 3.0 * c.sigma_F,
    },
    Calculated {
        name: "DEL_dirlik",
        count: 1,
        unit: "N",
        description: "Damage-equivalent load range (Dirlik 1985) of F for the current v and road: (sum n dF^k / N_ref)^(1/k) with k = k_SN over the cycles of T_DEL (docs/fatigue.md)",
        from: &[Feeds::Body, Feeds::Spectrum, Feeds::Fatigue],
        get: |c, _| c.DEL_dirlik,
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_code_in_the_declared_range_is_a_value_and_reads_back() {
        for f in FmuParams::FIELDS.iter().filter(|f| f.ty == VarType::Integer) {
            let (lo, hi) = (f.min.unwrap() as i32, f.max.unwrap() as i32);
            for code in [lo, lo + 1, hi - 1, hi] {
                let mut s = FmuParams::default();
                (f.set)(&mut s, code as f64);
                assert_eq!((f.get)(&s), code as f64, "{} = {code}", f.name);
            }
        }
        assert_eq!(Mode::from_code(3), None);
        assert_eq!(RoadSource::from_code(0), None);
        assert_eq!(RoadGenerator::from_code(2), Some(RoadGenerator::Periodic));
    }

    #[test]
    fn names_are_unique_and_families_are_numbered() {
        let mut names = std::collections::HashSet::new();
        for (name, count) in OUTPUTS
            .iter()
            .map(|o| (o.name, o.count))
            .chain(CALCULATED.iter().map(|c| (c.name, c.count)))
            .chain(FmuParams::FIELDS.iter().map(|f| (f.name, 1)))
        {
            assert_eq!(name.contains("{k}"), count > 1, "{name}");
            for k in 0..count {
                assert!(names.insert(numbered(name, k)), "{name} twice");
            }
        }
        assert_eq!(numbered("B_{k} of gap_c_{k}", 2), "B_3 of gap_c_3");
    }
}
