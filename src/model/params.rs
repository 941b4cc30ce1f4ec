//! The parameter set of section 4.1, named after the paper's symbols, and its validation.
//!
//! One table ([`Params::FIELDS`]) describes every scalar parameter: its name (the paper's
//! symbol), unit, kind (which decides the validation rule), description and accessors. The FMI
//! variable table, the CLI and the docs read this table instead of repeating the names.
#![allow(non_snake_case)]

use std::fmt;

/// What a parameter is physically; decides its validation rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Mass or moment of inertia: must be > 0.
    Inertia,
    /// Stiffness: must be > 0.
    Stiffness,
    /// Viscous damping: must be >= 0.
    Damping,
    /// Signed horizontal distance: any finite value (singular combinations are checked apart).
    Length,
    /// Strictly positive physical quantity (speed, footprint half-length, gravity, band limits).
    Positive,
    /// Any finite value (e.g. the road waviness exponent w).
    Finite,
}

/// The declared minimum of a quantity that must be > 0 (see [`Kind::min`]).
pub const POSITIVE_MIN: f64 = f64::MIN_POSITIVE;

impl Kind {
    /// The lower bound of this kind, as FMI's (inclusive) `min` attribute, consistent with
    /// [`Kind::check`]: 0 for a kind that may be 0 (damping); for a kind that must be > 0, the
    /// smallest positive normal double, [`POSITIVE_MIN`] (FMI has no exclusive bound; this one
    /// excludes only 0 and subnormals, and C's strtod reads it without ERANGE); `None` for any
    /// finite value.
    pub const fn min(self) -> Option<f64> {
        match self {
            Kind::Damping => Some(0.0),
            Kind::Inertia | Kind::Stiffness | Kind::Positive => Some(POSITIVE_MIN),
            Kind::Length | Kind::Finite => None,
        }
    }

    /// The one validation rule of a value of this kind (used by [`Params::validate`], the FMU's
    /// parameter setters and, through [`Kind::min`], the variable table); the error names the
    /// parameter.
    pub fn check(self, name: &'static str, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotFinite { name, value });
        }
        match self {
            Kind::Inertia | Kind::Stiffness | Kind::Positive if value <= 0.0 => {
                Err(ParamError::NotPositive { name, value })
            }
            Kind::Damping if value < 0.0 => Err(ParamError::Negative { name, value }),
            _ => Ok(()),
        }
    }
}

/// One row of the parameter table.
#[derive(Clone, Copy)]
pub struct Field {
    pub name: &'static str,
    pub unit: &'static str,
    pub kind: Kind,
    pub description: &'static str,
    pub get: fn(&Params) -> f64,
    pub set: fn(&mut Params, f64),
}

impl fmt::Debug for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Field").field("name", &self.name).finish()
    }
}

/// A parameter that fails validation, with the parameter's name.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    NotFinite {
        name: &'static str,
        value: f64,
    },
    NotPositive {
        name: &'static str,
        value: f64,
    },
    Negative {
        name: &'static str,
        value: f64,
    },
    /// A switch (a Boolean option) given as a number other than 0 or 1.
    NotBoolean {
        name: &'static str,
        value: f64,
    },
    /// A derived length that the kinematics divide by is zero (or too small to be a length).
    SingularGeometry {
        name: &'static str,
        definition: &'static str,
        value: f64,
    },
    /// The road wavelength band is empty.
    EmptyBand {
        L_min: f64,
        L_max: f64,
    },
    UnknownParameter(String),
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::NotFinite { name, value } => {
                write!(f, "parameter {name} = {value} is not a finite number")
            }
            ParamError::NotPositive { name, value } => {
                write!(f, "parameter {name} = {value} must be > 0")
            }
            ParamError::Negative { name, value } => {
                write!(f, "parameter {name} = {value} must be >= 0")
            }
            ParamError::NotBoolean { name, value } => {
                write!(f, "parameter {name} = {value} must be a Boolean (0 or 1)")
            }
            ParamError::SingularGeometry {
                name,
                definition,
                value,
            } => write!(
                f,
                "geometry is singular: {name} = {definition} = {value} m, but the kinematics divide by it"
            ),
            ParamError::EmptyBand { L_min, L_max } => write!(
                f,
                "road wavelength band is empty: L_min = {L_min} m must be < L_max = {L_max} m"
            ),
            ParamError::UnknownParameter(name) => write!(f, "unknown parameter {name:?}"),
        }
    }
}

impl std::error::Error for ParamError {}

/// The road of eq. (63), part of the parameter set (defined in `road/`).
pub use crate::road::Road;

macro_rules! params {
    (body { $( $name:ident : $kind:ident, $unit:literal, $default:expr, $desc:literal; )* }
     road { $( $rname:ident : $rkind:ident, $runit:literal, $rdefault:expr, $rdesc:literal; )* }) => {
        /// Every scalar parameter of the model (section 4.1), plus v, l_op, g and the road.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Params {
            $( #[doc = $desc] #[doc = concat!(" [", $unit, "]")] pub $name: f64, )*
            /// Road roughness description, eq. (63).
            pub road: Road,
        }

        impl Params {
            /// Every scalar parameter, in a fixed order.
            pub const FIELDS: &'static [Field] = &[
                $( Field {
                    name: stringify!($name), unit: $unit, kind: Kind::$kind, description: $desc,
                    get: |p| p.$name, set: |p, x| p.$name = x,
                }, )*
                $( Field {
                    name: stringify!($rname), unit: $runit, kind: Kind::$rkind, description: $rdesc,
                    get: |p| p.road.$rname, set: |p, x| p.road.$rname = x,
                }, )*
            ];

            /// The set exactly as printed in section 4.1 of the paper (k_14..k_16 = 250 000 N/m).
            /// It contradicts eq. (74); see [`Params::corrected_paper`].
            pub fn paper_as_printed() -> Params {
                Params { $( $name: $default, )* road: Road { $( $rname: $rdefault, )* } }
            }
        }
    };
}

params! {
    body {
    m_S: Inertia, "kg", 5470.0, "Tractor body mass";
    m_T: Inertia, "kg", 25035.0, "Semitrailer body mass";
    I_S: Inertia, "kg.m2", 10500.0, "Tractor body pitch moment of inertia about S";
    I_T: Inertia, "kg.m2", 244800.0, "Semitrailer body pitch moment of inertia about T";
    m_11: Inertia, "kg", 430.0, "Unsprung mass of tractor axle 1";
    m_12: Inertia, "kg", 1100.0, "Unsprung mass of tractor axle 2";
    m_13: Inertia, "kg", 1100.0, "Unsprung mass of tractor axle 3";
    m_14: Inertia, "kg", 600.0, "Unsprung mass of semitrailer axle 4";
    m_15: Inertia, "kg", 600.0, "Unsprung mass of semitrailer axle 5";
    m_16: Inertia, "kg", 600.0, "Unsprung mass of semitrailer axle 6";
    k_1: Stiffness, "N/m", 411800.0, "Suspension stiffness, axle 1";
    k_2: Stiffness, "N/m", 715550.0, "Suspension stiffness, axle 2";
    k_3: Stiffness, "N/m", 715550.0, "Suspension stiffness, axle 3";
    k_4: Stiffness, "N/m", 385140.0, "Suspension stiffness, axle 4";
    k_5: Stiffness, "N/m", 385140.0, "Suspension stiffness, axle 5";
    k_6: Stiffness, "N/m", 385140.0, "Suspension stiffness, axle 6";
    k_11: Stiffness, "N/m", 2140000.0, "Tire radial stiffness, axle 1";
    k_12: Stiffness, "N/m", 4542000.0, "Tire radial stiffness, axle 2";
    k_13: Stiffness, "N/m", 4542000.0, "Tire radial stiffness, axle 3";
    k_14: Stiffness, "N/m", 250000.0, "Tire radial stiffness, axle 4";
    k_15: Stiffness, "N/m", 250000.0, "Tire radial stiffness, axle 5";
    k_16: Stiffness, "N/m", 250000.0, "Tire radial stiffness, axle 6";
    c_1: Damping, "N.s/m", 23225.0, "Suspension damping, axle 1";
    c_2: Damping, "N.s/m", 52560.0, "Suspension damping, axle 2";
    c_3: Damping, "N.s/m", 52560.0, "Suspension damping, axle 3";
    c_4: Damping, "N.s/m", 43440.0, "Suspension damping, axle 4";
    c_5: Damping, "N.s/m", 43440.0, "Suspension damping, axle 5";
    c_6: Damping, "N.s/m", 43440.0, "Suspension damping, axle 6";
    c_11: Damping, "N.s/m", 1000.0, "Tire radial damping, axle 1";
    c_12: Damping, "N.s/m", 1800.0, "Tire radial damping, axle 2";
    c_13: Damping, "N.s/m", 1800.0, "Tire radial damping, axle 3";
    c_14: Damping, "N.s/m", 1200.0, "Tire radial damping, axle 4";
    c_15: Damping, "N.s/m", 1200.0, "Tire radial damping, axle 5";
    c_16: Damping, "N.s/m", 1200.0, "Tire radial damping, axle 6";
    L_1S: Length, "m", 1.502, "Horizontal distance from point 1 (axle 1) to S";
    L_S2: Length, "m", 1.798, "Horizontal distance from S to point 2 (axle 2)";
    L_23: Length, "m", 1.35, "Horizontal distance from point 2 to point 3";
    L_SB: Length, "m", 2.473, "Horizontal distance from S to the kingpin B";
    L_B4: Length, "m", 4.89, "Horizontal distance from B to point 4 (axle 4)";
    L_4T: Length, "m", -1.047, "Horizontal distance from point 4 to T (negative: T is ahead of axle 4)";
    L_T5: Length, "m", 2.357, "Horizontal distance from T to point 5 (axle 5)";
    L_56: Length, "m", 1.31, "Horizontal distance from point 5 to point 6";
    v: Positive, "m/s", 20.0, "Forward speed";
    l_op: Positive, "m", 0.125, "Half-length of the tire footprint, eq. (64)";
    g: Positive, "m/s2", 9.81, "Gravitational acceleration (static load F_stat only)";
    }
    road {
        S_d0: Positive, "m3/rad", 16e-6, "Road PSD S_d(Omega_0), eq. (63); default ISO 8608 class C";
        Omega_0: Positive, "rad/m", 1.0, "Reference angular spatial frequency";
        w: Finite, "1", 2.0, "Road waviness exponent";
        L_min: Positive, "m", 0.1, "Shortest road wavelength";
        L_max: Positive, "m", 100.0, "Longest road wavelength";
    }
}

/// Named parameter presets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// Section 4.1 with the misprint corrected (k_14 = k_15 = k_16 = 2 500 000 N/m). Default.
    Corrected,
    /// Section 4.1 exactly as printed.
    PaperAsPrinted,
}

impl Preset {
    pub const NAMES: [(&'static str, Preset); 2] = [
        ("corrected", Preset::Corrected),
        ("paper-as-printed", Preset::PaperAsPrinted),
    ];

    pub fn from_name(name: &str) -> Option<Preset> {
        Self::NAMES.iter().find(|(n, _)| *n == name).map(|(_, p)| *p)
    }

    pub fn params(self) -> Params {
        match self {
            Preset::Corrected => Params::corrected_paper(),
            Preset::PaperAsPrinted => Params::paper_as_printed(),
        }
    }
}

/// The semitrailer tire stiffness the paper's eq. (74) requires. Section 4.1 prints 250 000 N/m
/// (one zero dropped): with that value the trailer wheel-hop modes fall at 5.2–5.3 Hz and f_1 at
/// 0.84 Hz, while (74) lists six unsprung modes at 11.01–12.29 Hz and f_1 = 1.28 Hz. With
/// 2 500 000 N/m all nine printed frequencies are reproduced to two decimals.
pub const K_TRAILER_TIRE_CORRECTED: f64 = 2_500_000.0;

impl Default for Params {
    fn default() -> Self {
        Params::corrected_paper()
    }
}

impl Params {
    /// Section 4.1 with the misprint in k_14, k_15, k_16 corrected. The project's default.
    pub fn corrected_paper() -> Params {
        let mut p = Params::paper_as_printed();
        p.k_14 = K_TRAILER_TIRE_CORRECTED;
        p.k_15 = K_TRAILER_TIRE_CORRECTED;
        p.k_16 = K_TRAILER_TIRE_CORRECTED;
        p
    }

    pub fn field(name: &str) -> Option<&'static Field> {
        Self::FIELDS.iter().find(|f| f.name == name)
    }

    pub fn get(&self, name: &str) -> Result<f64, ParamError> {
        Self::field(name)
            .map(|f| (f.get)(self))
            .ok_or_else(|| ParamError::UnknownParameter(name.to_string()))
    }

    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let f = Self::field(name).ok_or_else(|| ParamError::UnknownParameter(name.to_string()))?;
        (f.set)(self, value);
        Ok(())
    }

    /// Derived lengths, eqs. (10)–(13), and the distances from axle 1 used by the delays.
    pub fn L_12(&self) -> f64 {
        self.L_1S + self.L_S2
    }
    pub fn L_BT(&self) -> f64 {
        self.L_B4 + self.L_4T
    }
    pub fn L_S3(&self) -> f64 {
        self.L_S2 + self.L_23
    }
    pub fn L_T6(&self) -> f64 {
        self.L_T5 + self.L_56
    }

    /// Axle masses m_11..m_16, suspension k_1..k_6 / c_1..c_6, tire k_11..k_16 / c_11..c_16.
    pub fn m_axle(&self) -> [f64; 6] {
        [self.m_11, self.m_12, self.m_13, self.m_14, self.m_15, self.m_16]
    }
    pub fn k_susp(&self) -> [f64; 6] {
        [self.k_1, self.k_2, self.k_3, self.k_4, self.k_5, self.k_6]
    }
    pub fn c_susp(&self) -> [f64; 6] {
        [self.c_1, self.c_2, self.c_3, self.c_4, self.c_5, self.c_6]
    }
    pub fn k_tire(&self) -> [f64; 6] {
        [self.k_11, self.k_12, self.k_13, self.k_14, self.k_15, self.k_16]
    }
    pub fn c_tire(&self) -> [f64; 6] {
        [self.c_11, self.c_12, self.c_13, self.c_14, self.c_15, self.c_16]
    }

    /// Road distance of each axle behind axle 1 [m]: the numerators of (26)–(30), with d_1 = 0.
    pub fn axle_offsets(&self) -> [f64; 6] {
        let d4 = self.L_1S + self.L_SB + self.L_B4;
        [
            0.0,
            self.L_12(),
            self.L_12() + self.L_23,
            d4,
            d4 + self.L_4T + self.L_T5,
            d4 + self.L_4T + self.L_T5 + self.L_56,
        ]
    }

    /// Time delays θ_1..θ_6 of eqs. (26)–(30) at speed v [s]; θ_1 = 0.
    pub fn delays(&self) -> [f64; 6] {
        self.axle_offsets().map(|d| d / self.v)
    }

    /// Checks every parameter; the error names the first offending one.
    pub fn validate(&self) -> Result<(), ParamError> {
        for f in Self::FIELDS {
            f.kind.check(f.name, (f.get)(self))?;
        }
        // The kinematics (3)–(5) divide by L_12 and L_BT. A length below a micrometre is no
        // vehicle geometry and would make M and K numerically singular.
        const TINY: f64 = 1e-6;
        for (name, definition, value) in [
            ("L_12", "L_1S + L_S2", self.L_12()),
            ("L_BT", "L_B4 + L_4T", self.L_BT()),
        ] {
            if value.abs() < TINY {
                return Err(ParamError::SingularGeometry {
                    name,
                    definition,
                    value,
                });
            }
        }
        if self.road.L_min >= self.road.L_max {
            return Err(ParamError::EmptyBand {
                L_min: self.road.L_min,
                L_max: self.road.L_max,
            });
        }
        Ok(())
    }
}
