//! The nonlinear options (docs/nonlinear.md): tire lift-off, bump stops,
//! asymmetric dampers and dry friction, each defined relative to the static equilibrium so that
//! F_stat and the linear model (37) are unchanged when every option is off.
//!
//! Suspension i (1..6), deflection u_i = z_1i − z_i (compression > 0), dynamic force
//! S_i = k_i·u_i + D_i(u̇_i) + B_i(u_i) + R_i(u̇_i):
//! - D_i = c_i·u̇_i for u̇_i ≥ 0, c_reb_i·u̇_i for u̇_i < 0 (c_reb_i defaults to c_i);
//! - B_i = k_bs_i·(u_i − gap_c_i) above gap_c_i, k_bs_i·(u_i + gap_r_i) below −gap_r_i, else 0
//!   (gaps from the static position, default +∞ = off; k_bs_i default 5·10⁶ N/m);
//! - R_i = F_fr_i·tanh(u̇_i / v_fr) (F_fr_i default 0, v_fr default 0.01 m/s).
//!
//! Tire i with `tire_liftoff`: total contact force N_i = max(0, N0_i + k_1i·u_1i + c_1i·u̇_1i)
//! while the total deflection N0_i/k_1i + u_1i > 0, else 0; the dynamic part is T_i = N_i − N0_i.
//!
//! The integrator needs only the *residuals*, what each characteristic adds to the linear
//! force: r_i = S_i − (k_i·u_i + c_i·u̇_i) and τ_i = T_i − (k_1i·u_1i + c_1i·u̇_1i)
//! ([`Characteristics`]).
#![allow(non_snake_case)]

use super::params::{Kind, ParamError, Params, POSITIVE_MIN};
use super::NZETA;

/// Default bump-stop stiffness k_bs_i [N/m].
pub const K_BS_DEFAULT: f64 = 5e6;
/// Default friction regularization velocity v_fr [m/s].
pub const V_FR_DEFAULT: f64 = 0.01;

/// What an option is; decides its type and its validation rule ([`NlKind::check`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NlKind {
    /// A Boolean switch; where a number stands for it, 0 or 1.
    Switch,
    /// A gap from the static position: >= 0, +∞ = none (the default: the option is off).
    Gap,
    /// A stiffness: > 0 and finite.
    Stiffness,
    /// The rebound damping of a suspension: >= 0 and finite; not set, it is that suspension's
    /// c_i (and follows it).
    Rebound,
    /// A friction force amplitude: >= 0 and finite.
    Friction,
    /// A regularization velocity: > 0 and finite.
    Velocity,
}

impl NlKind {
    /// The one validation rule of a value of this kind; the error names the option.
    pub fn check(self, name: &'static str, value: f64) -> Result<(), ParamError> {
        match self {
            NlKind::Switch if value == 0.0 || value == 1.0 => Ok(()),
            NlKind::Switch => Err(ParamError::NotBoolean { name, value }),
            NlKind::Gap if value.is_nan() => Err(ParamError::NotFinite { name, value }),
            NlKind::Gap if value < 0.0 => Err(ParamError::Negative { name, value }),
            NlKind::Gap => Ok(()),
            NlKind::Stiffness | NlKind::Velocity => Kind::Positive.check(name, value),
            NlKind::Rebound | NlKind::Friction => Kind::Damping.check(name, value),
        }
    }

    /// The lower bound as FMI's inclusive `min` attribute, consistent with [`NlKind::check`]
    /// (as [`Kind::min`]); `None` for a switch.
    pub fn min(self) -> Option<f64> {
        match self {
            NlKind::Switch => None,
            NlKind::Gap | NlKind::Rebound | NlKind::Friction => Some(0.0),
            NlKind::Stiffness | NlKind::Velocity => Some(POSITIVE_MIN),
        }
    }

    /// +∞ is a value of this kind ("none"), not an error.
    pub fn admits_infinity(self) -> bool {
        self == NlKind::Gap
    }
}

/// An option's value with its type: what a writer of parameter sets needs (Boolean or Real).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NlValue {
    Bool(bool),
    Real(f64),
}

impl NlValue {
    /// The value as a number (a Boolean as 0 or 1), as the FMU and `Nonlinear::get` give it.
    pub fn as_f64(self) -> f64 {
        match self {
            NlValue::Bool(b) => b as u8 as f64,
            NlValue::Real(x) => x,
        }
    }
}

/// A typed field of [`Nonlinear`] as the table reads and writes it: a number, a Boolean (0/1),
/// or an optional number (`None`: not set).
trait Slot: Copy {
    fn read(self) -> Option<f64>;
    /// `x` has passed the kind's type check (a switch gets 0 or 1).
    fn write(&mut self, x: f64);
}

impl Slot for bool {
    fn read(self) -> Option<f64> {
        Some(self as u8 as f64)
    }
    fn write(&mut self, x: f64) {
        *self = x != 0.0;
    }
}

impl Slot for f64 {
    fn read(self) -> Option<f64> {
        Some(self)
    }
    fn write(&mut self, x: f64) {
        *self = x;
    }
}

impl Slot for Option<f64> {
    fn read(self) -> Option<f64> {
        self
    }
    fn write(&mut self, x: f64) {
        *self = Some(x);
    }
}

/// One row of the options table: one scalar option, or one axle's member of a per-axle family.
#[derive(Clone, Copy)]
pub struct NlField {
    /// The name: the FMU's variable and the vehicle file's key.
    pub name: &'static str,
    pub unit: &'static str,
    pub kind: NlKind,
    pub description: &'static str,
    /// What the FMU's model description says instead, if it says more (`{k}`: the axle).
    pub fmu_description: Option<&'static str>,
    /// The suspension or tire index 0..5 of a per-axle option; `None` for a scalar one.
    pub axle: Option<usize>,
    read: fn(&Nonlinear) -> Option<f64>,
    write: fn(&mut Nonlinear, f64),
}

impl std::fmt::Debug for NlField {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NlField").field("name", &self.name).finish()
    }
}

impl NlField {
    /// The value, typed; a rebound damping that was not set is c_i of `params`.
    pub fn value(&self, nl: &Nonlinear, params: &Params) -> NlValue {
        let x = (self.read)(nl).unwrap_or_else(|| self.unset_value(params));
        match self.kind {
            NlKind::Switch => NlValue::Bool(x != 0.0),
            _ => NlValue::Real(x),
        }
    }

    /// False for an option that was never set and so follows its default (c_reb_i: c_i).
    pub fn is_set(&self, nl: &Nonlinear) -> bool {
        (self.read)(nl).is_some()
    }

    /// Sets the value; only the type is checked here (a switch takes 0 or 1), the range by
    /// [`Nonlinear::validate`].
    pub fn set(&self, nl: &mut Nonlinear, x: f64) -> Result<(), ParamError> {
        if self.kind == NlKind::Switch {
            self.kind.check(self.name, x)?;
        }
        (self.write)(nl, x);
        Ok(())
    }

    /// Checks the value by its kind's rule (an option that is not set passes).
    fn validate(&self, nl: &Nonlinear) -> Result<(), ParamError> {
        match (self.read)(nl) {
            Some(x) => self.kind.check(self.name, x),
            None => Ok(()),
        }
    }

    /// Whether the option changes the model: a switch on, a gap finite, a friction force, a
    /// rebound damping set to another value than c_i. A stiffness or a velocity only shapes
    /// another option and is never "on" by itself.
    fn is_on(&self, nl: &Nonlinear, params: &Params) -> bool {
        let Some(x) = (self.read)(nl) else {
            return false;
        };
        match self.kind {
            NlKind::Switch => x != 0.0,
            NlKind::Gap => x != f64::INFINITY,
            NlKind::Friction => x != 0.0,
            NlKind::Rebound => x != self.unset_value(params),
            NlKind::Stiffness | NlKind::Velocity => false,
        }
    }

    /// The value of an option that is not set: a rebound damping is the suspension's c_i.
    fn unset_value(&self, params: &Params) -> f64 {
        let i = self.axle.expect("only a per-axle option (c_reb_i) can be unset");
        params.c_susp()[i]
    }
}

/// Declares the options, as `params!` declares the paper's symbols: the struct [`Nonlinear`]
/// with its typed fields and defaults, the per-axle name arrays ([`GAP_C`], ...) and the table
/// [`Nonlinear::FIELDS`] that the FMU, the vehicle files and the docs read by name.
macro_rules! nonlinear_options {
    (
        scalar { $( $name:ident : $ty:ty = $default:expr, $kind:ident, $unit:literal, $desc:literal
                    $(, fmu $fmu:literal)?; )* }
        per_axle { $( $aname:ident ($NAMES:ident) : $aty:ty = $adefault:expr, $akind:ident,
                      $aunit:literal, $adesc:literal $(, fmu $afmu:literal)?; )* }
    ) => {
        /// The nonlinear options. `Nonlinear::default()` is the linear model.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Nonlinear {
            $( #[doc = $desc] #[doc = concat!(" [", $unit, "]")] pub $name: $ty, )*
            $( #[doc = $adesc] #[doc = concat!(" [", $aunit, "], by suspension 0..5")]
               pub $aname: [$aty; NZETA], )*
        }

        impl Default for Nonlinear {
            fn default() -> Self {
                Nonlinear { $( $name: $default, )* $( $aname: [$adefault; NZETA], )* }
            }
        }

        $(
            #[doc = concat!("The names of ", stringify!($aname), "_1..6, by suspension index 0..5 (also the vehicle-file keys).")]
            pub const $NAMES: [&str; NZETA] = [
                concat!(stringify!($aname), "_1"), concat!(stringify!($aname), "_2"),
                concat!(stringify!($aname), "_3"), concat!(stringify!($aname), "_4"),
                concat!(stringify!($aname), "_5"), concat!(stringify!($aname), "_6"),
            ];
        )*

        impl Nonlinear {
            /// Every option, in a fixed order: the scalar ones, then each per-axle family for
            /// axles 1..6.
            pub const FIELDS: &'static [NlField] = &[
                $( NlField {
                    name: stringify!($name), unit: $unit, kind: NlKind::$kind, description: $desc,
                    fmu_description: fmu_text!($($fmu)?), axle: None,
                    read: |n| Slot::read(n.$name), write: |n, x| Slot::write(&mut n.$name, x),
                }, )*
                $(
                    axle_field!($aname, $akind, $aunit, $adesc, fmu_text!($($afmu)?), 0, "_1"),
                    axle_field!($aname, $akind, $aunit, $adesc, fmu_text!($($afmu)?), 1, "_2"),
                    axle_field!($aname, $akind, $aunit, $adesc, fmu_text!($($afmu)?), 2, "_3"),
                    axle_field!($aname, $akind, $aunit, $adesc, fmu_text!($($afmu)?), 3, "_4"),
                    axle_field!($aname, $akind, $aunit, $adesc, fmu_text!($($afmu)?), 4, "_5"),
                    axle_field!($aname, $akind, $aunit, $adesc, fmu_text!($($afmu)?), 5, "_6"),
                )*
            ];
        }
    };
}

/// The row of one axle's member of a per-axle family (`nonlinear_options!`).
macro_rules! axle_field {
    ($name:ident, $kind:ident, $unit:literal, $desc:literal, $fmu:expr, $i:tt, $suffix:literal) => {
        NlField {
            name: concat!(stringify!($name), $suffix),
            unit: $unit,
            kind: NlKind::$kind,
            description: $desc,
            fmu_description: $fmu,
            axle: Some($i),
            read: |n| Slot::read(n.$name[$i]),
            write: |n, x| Slot::write(&mut n.$name[$i], x),
        }
    };
}

macro_rules! fmu_text {
    () => {
        None
    };
    ($text:literal) => {
        Some($text)
    };
}

// `nonlinear_options!` writes out the six axles.
const _: () = assert!(NZETA == 6);

nonlinear_options! {
    scalar {
        tire_liftoff: bool = false, Switch, "1",
            "Tires may lift off (contact force N_i >= 0); 0 = linear tires",
            fmu "Tires may lift off: N_i = max(0, N0_i + k_1i u_1i + c_1i du_1i/dt) while in contact (docs/nonlinear.md); false = linear tires";
        v_fr: f64 = V_FR_DEFAULT, Velocity, "m/s",
            "Dry-friction regularization velocity: R_i = F_fr_i tanh(du_i/dt / v_fr)";
    }
    per_axle {
        gap_c (GAP_C): f64 = f64::INFINITY, Gap, "m",
            "Compression gap to the bump stop from the static position (inf: none)",
            fmu "Compression gap to the bump stop from the static position (INF, the default: none), suspension {k}";
        gap_r (GAP_R): f64 = f64::INFINITY, Gap, "m",
            "Rebound gap to the rebound stop from the static position (inf: none)",
            fmu "Rebound gap to the rebound stop from the static position (INF, the default: none), suspension {k}";
        k_bs (K_BS): f64 = K_BS_DEFAULT, Stiffness, "N/m", "Bump-stop stiffness";
        c_reb (C_REB): Option<f64> = None, Rebound, "N.s/m",
            "Rebound damping (du/dt < 0); default: the suspension damping c_i",
            fmu "Rebound damping (du_{k}/dt < 0) of suspension {k}; not set, it is c_{k} (and follows a change of c_{k}); set, it is kept";
        F_fr (F_FR): f64 = 0.0, Friction, "N", "Dry friction force amplitude of the suspension";
    }
}

impl Nonlinear {
    /// Every name `set`/`get` accept, in the order of [`Nonlinear::FIELDS`].
    pub fn names() -> impl Iterator<Item = &'static str> {
        Self::FIELDS.iter().map(|f| f.name)
    }

    /// The row of a name of [`Nonlinear::names`].
    pub fn field(name: &str) -> Option<&'static NlField> {
        Self::FIELDS.iter().find(|f| f.name == name)
    }

    fn known(name: &str) -> Result<&'static NlField, ParamError> {
        Self::field(name).ok_or_else(|| ParamError::UnknownParameter(name.to_string()))
    }

    /// The value of a named option as a number (tire_liftoff as 0/1; c_reb_i as c_i of
    /// `params` when unset).
    pub fn get(&self, name: &str, params: &Params) -> Result<f64, ParamError> {
        Ok(Self::known(name)?.value(self, params).as_f64())
    }

    /// Sets a named option (a switch such as tire_liftoff: 0 or 1, else
    /// [`ParamError::NotBoolean`]). The range is checked by [`Nonlinear::validate`].
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        Self::known(name)?.set(self, value)
    }

    /// Checks every option by its kind's rule; the error names the first offending one
    /// (suspension by suspension, then the scalar options). Gaps must be ≥ 0 (+∞ is "none"),
    /// k_bs > 0 and finite, c_reb and F_fr ≥ 0 and finite, v_fr > 0 and finite; NaN is refused
    /// everywhere.
    pub fn validate(&self) -> Result<(), ParamError> {
        Self::axle_major().try_for_each(|f| f.validate(self))
    }

    /// True when no option changes the model: it is then exactly the linear model (37).
    pub fn is_linear(&self, params: &Params) -> bool {
        !Self::FIELDS.iter().any(|f| f.is_on(self, params))
    }

    /// The names of the options that are on (for messages such as "mode 2 refuses ..."): the
    /// scalar ones, then suspension by suspension.
    pub fn active_options(&self, params: &Params) -> Vec<String> {
        let scalar = Self::FIELDS.iter().filter(|f| f.axle.is_none());
        scalar
            .chain(Self::axle_major().filter(|f| f.axle.is_some()))
            .filter(|f| f.is_on(self, params))
            .map(|f| f.name.to_string())
            .collect()
    }

    /// The per-axle options suspension by suspension (each in the families' order), then the
    /// scalar ones.
    fn axle_major() -> impl Iterator<Item = &'static NlField> {
        let axle = |i| Self::FIELDS.iter().filter(move |f| f.axle == Some(i));
        (0..NZETA)
            .flat_map(axle)
            .chain(Self::FIELDS.iter().filter(|f| f.axle.is_none()))
    }
}

/// Residual channel j: 0..5 the suspensions (r_i), 6..11 the tires (τ_i).
pub const CHANNELS: usize = 2 * NZETA;

/// The characteristics of every channel with the model's constants, ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub struct Characteristics {
    pub tire_liftoff: bool,
    pub gap_c: [f64; NZETA],
    pub gap_r: [f64; NZETA],
    pub k_bs: [f64; NZETA],
    /// c_reb_i − c_i.
    pub dc_reb: [f64; NZETA],
    pub F_fr: [f64; NZETA],
    pub v_fr: f64,
    pub k_tire: [f64; NZETA],
    pub c_tire: [f64; NZETA],
    /// Static tire loads N0_i [N].
    pub N0: [f64; NZETA],
}

/// A residual force and its partial derivatives by the two monitored quantities of its
/// channel ((u, u̇) for a suspension, (u_1, u̇_1) for a tire), and the region code that changes
/// at every kink or jump (bump stop entered/left, damper direction, contact made/lost).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Residual {
    pub value: f64,
    pub d_a: f64,
    pub d_b: f64,
    pub region: u8,
}

impl Characteristics {
    pub fn new(params: &Params, nl: &Nonlinear, N0: [f64; NZETA]) -> Characteristics {
        let c = params.c_susp();
        Characteristics {
            tire_liftoff: nl.tire_liftoff,
            gap_c: nl.gap_c,
            gap_r: nl.gap_r,
            k_bs: nl.k_bs,
            dc_reb: std::array::from_fn(|i| nl.c_reb[i].map_or(0.0, |r| r - c[i])),
            F_fr: nl.F_fr,
            v_fr: nl.v_fr,
            k_tire: params.k_tire(),
            c_tire: params.c_tire(),
            N0,
        }
    }

    /// Whether channel j can ever be nonzero.
    pub fn channel_used(&self, j: usize) -> bool {
        if j < NZETA {
            self.gap_c[j] != f64::INFINITY
                || self.gap_r[j] != f64::INFINITY
                || self.dc_reb[j] != 0.0
                || self.F_fr[j] != 0.0
        } else {
            self.tire_liftoff
        }
    }

    /// r_i = S_i − k_i·u − c_i·u̇ of suspension i.
    #[inline]
    pub fn suspension(&self, i: usize, u: f64, ud: f64) -> Residual {
        let (mut value, mut d_a, mut d_b, mut region) = (0.0, 0.0, 0.0, 0u8);
        let dc = self.dc_reb[i];
        if dc != 0.0 && ud < 0.0 {
            value += dc * ud;
            d_b += dc;
            region |= 1;
        }
        let k = self.k_bs[i];
        if u > self.gap_c[i] {
            value += k * (u - self.gap_c[i]);
            d_a += k;
            region |= 2;
        } else if u < -self.gap_r[i] {
            value += k * (u + self.gap_r[i]);
            d_a += k;
            region |= 4;
        }
        let f = self.F_fr[i];
        if f != 0.0 {
            let th = (ud / self.v_fr).tanh();
            value += f * th;
            d_b += f / self.v_fr * (1.0 - th * th);
        }
        Residual {
            value,
            d_a,
            d_b,
            region,
        }
    }

    /// τ_i = T_i − k_1i·u_1 − c_1i·u̇_1 of tire i (0 without lift-off).
    #[inline]
    pub fn tire(&self, i: usize, u1: f64, u1d: f64) -> Residual {
        if !self.tire_liftoff {
            return Residual {
                value: 0.0,
                d_a: 0.0,
                d_b: 0.0,
                region: 0,
            };
        }
        let (k, c, n0) = (self.k_tire[i], self.c_tire[i], self.N0[i]);
        let total = n0 + k * u1 + c * u1d;
        if n0 / k + u1 > 0.0 && total > 0.0 {
            Residual {
                value: 0.0,
                d_a: 0.0,
                d_b: 0.0,
                region: 0,
            }
        } else {
            Residual {
                value: -total,
                d_a: -k,
                d_b: -c,
                region: 1,
            }
        }
    }

    /// Channel j (0..5 suspension, 6..11 tire) at its monitored pair (a, b).
    #[inline]
    pub fn channel(&self, j: usize, a: f64, b: f64) -> Residual {
        if j < NZETA {
            self.suspension(j, a, b)
        } else {
            self.tire(j - NZETA, a, b)
        }
    }

    /// Bump-stop force B_i at deflection u.
    pub fn bump(&self, i: usize, u: f64) -> f64 {
        if u > self.gap_c[i] {
            self.k_bs[i] * (u - self.gap_c[i])
        } else if u < -self.gap_r[i] {
            self.k_bs[i] * (u + self.gap_r[i])
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_linear_and_valid() {
        let p = Params::default();
        let nl = Nonlinear::default();
        nl.validate().unwrap();
        assert!(nl.is_linear(&p));
        let mut n2 = nl;
        n2.c_reb[2] = Some(p.c_3);
        assert!(n2.is_linear(&p), "c_reb = c is the symmetric damper");
        n2.set("gap_c_4", 0.05).unwrap();
        assert!(!n2.is_linear(&p));
        assert_eq!(n2.active_options(&p), vec!["gap_c_4".to_string()]);
    }

    #[test]
    fn bad_values_are_refused_by_name() {
        let cases: [(&str, f64, &str); 8] = [
            ("gap_c_3", -0.01, "gap_c_3 = -0.01 must be >= 0"),
            ("gap_r_6", f64::NAN, "gap_r_6 = NaN is not a finite number"),
            ("k_bs_1", 0.0, "k_bs_1 = 0 must be > 0"),
            ("k_bs_2", -5.0, "k_bs_2 = -5 must be > 0"),
            ("v_fr", 0.0, "v_fr = 0 must be > 0"),
            ("v_fr", f64::NAN, "v_fr = NaN is not a finite number"),
            ("F_fr_5", f64::NAN, "F_fr_5 = NaN is not a finite number"),
            ("c_reb_4", -1.0, "c_reb_4 = -1 must be >= 0"),
        ];
        for (name, value, want) in cases {
            let mut nl = Nonlinear::default();
            nl.set(name, value).unwrap();
            let e = nl.validate().unwrap_err().to_string();
            assert!(e.contains(want), "{name} = {value}: {e}");
        }
        let mut nl = Nonlinear::default();
        assert!(nl.set("gap_c_7", 0.1).is_err());
        let e = nl.set("tire_liftoff", 0.5).unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter tire_liftoff = 0.5 must be a Boolean (0 or 1)"
        );
        assert!(matches!(
            e,
            ParamError::NotBoolean {
                name: "tire_liftoff",
                ..
            }
        ));
        assert!(!nl.tire_liftoff, "a refused value leaves the switch as it was");
        nl.set("gap_c_1", f64::INFINITY).unwrap();
        nl.validate().unwrap();
    }

    #[test]
    fn names_round_trip() {
        let p = Params::default();
        let mut nl = Nonlinear::default();
        for (k, name) in Nonlinear::names().enumerate() {
            let field = Nonlinear::field(name).unwrap_or_else(|| panic!("{name}"));
            let v = if field.kind == NlKind::Switch {
                1.0
            } else {
                0.5 + k as f64
            };
            nl.set(name, v).unwrap();
            assert_eq!(nl.get(name, &p).unwrap(), v, "{name}");
        }
        assert_eq!(Nonlinear::names().count(), 2 + 5 * NZETA);
        assert_eq!(Nonlinear::default().get("c_reb_2", &p).unwrap(), p.c_2);
    }

    #[test]
    fn characteristics_follow_the_issue() {
        let p = Params::default();
        let mut nl = Nonlinear {
            tire_liftoff: true,
            ..Nonlinear::default()
        };
        nl.gap_c[0] = 0.02;
        nl.gap_r[0] = 0.03;
        nl.c_reb[0] = Some(2.0 * p.c_1);
        nl.F_fr[0] = 100.0;
        let ch = Characteristics::new(&p, &nl, [1e4; NZETA]);
        // Bump stop: compression beyond 0.02 m, rebound beyond 0.03 m, nothing between.
        assert!((ch.bump(0, 0.025) - 5e6 * 0.005).abs() < 1e-6);
        assert!((ch.bump(0, -0.035) + 5e6 * 0.005).abs() < 1e-6);
        assert_eq!(ch.bump(0, 0.01), 0.0);
        // Rebound damping adds (c_reb − c)·u̇ only for u̇ < 0; friction F·tanh(u̇/v).
        let r = ch.suspension(0, 0.0, -0.1);
        let want = p.c_1 * -0.1 + 100.0 * (-0.1f64 / 0.01).tanh();
        assert!((r.value - want).abs() < 1e-9);
        let r = ch.suspension(0, 0.0, 0.1);
        assert!((r.value - 100.0 * 10f64.tanh()).abs() < 1e-9);
        // Tire: the residual cancels the linear force where the wheel is off the ground.
        let k = p.k_11;
        assert_eq!(ch.tire(0, 0.0, 0.0).value, 0.0);
        let u1 = -1e4 / k - 0.001; // total deflection negative
        assert!((ch.tire(0, u1, 0.0).value + (1e4 + k * u1)).abs() < 1e-9);
        // Deflected, but the damper pulls: N = max(0, ·) = 0.
        let r = ch.tire(0, -0.5e4 / k, -10.0);
        assert_eq!(r.region, 1);
    }
}
