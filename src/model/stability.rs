//! The stability rule that every command and the FMU apply before they compute a response:
//! every pole of the linear model (an eigenvalue λ of A) must have Re λ < 0.
//!
//! For parameters that pass [`Params::validate`] (masses and stiffnesses > 0, dampings ≥ 0),
//! M and K are positive definite and C is positive semi-definite, so Re λ ≤ 0 always: the
//! rule fails where some mode moves no damper, Re λ = 0 exactly. Every c_i = 0 is the plain
//! case; only c_1 > 0 still leaves the semitrailer axles' antiphase hop at 11.04 Hz undamped.
//! Such a model rings for ever: its variance is unbounded and a realization grows with its
//! length (std(F) of hundreds of kN in place of ~10 kN).
//!
//! Computed in floating point, an undamped pole has Re λ of rounding size, of either sign
//! (±3·10⁻¹³ s⁻¹, |Re λ|/|λ| < 3·10⁻¹⁴ for the paper's vehicle). A pole counts as damped when
//!
//! −Re λ > max([`MIN_DAMPING_RATIO`]·|λ|, [`ROUNDING_FACTOR`]·ε·‖A‖_F)
//!
//! - The damping-ratio term: ζ = −Re λ/|λ| ≤ 10⁻⁹ decays by 1/e only after 1/(2πζ) ≈ 1.6·10⁸
//!   periods (four years at 1.28 Hz). It is 10⁵ times the rounding of the undamped vehicle's
//!   poles, and 10⁷ below any real damper: the corrected set's lightest mode has ζ = 0.31;
//!   without the tire dampers (c_11..c_16 = 0) still 0.31; without the suspension dampers
//!   2.6·10⁻⁴; every c_i = 1 N·s/m 7.5·10⁻⁶ (all pass).
//! - The rounding term: the Schur decomposition is backward stable (the poles of A + E with
//!   ‖E‖ ~ ε‖A‖), so no computed Re λ is trusted below a multiple of ε‖A‖_F. At the paper's
//!   scale it is 2.8·10⁻¹⁰ s⁻¹ and never decides; it does for stiffnesses many orders of
//!   magnitude off, whose low modes' Re λ would otherwise be noise read as damping.
//!
//! A real pole at or right of 0 (no spring, not possible for valid parameters) fails the same
//! way.
#![allow(non_snake_case)]

use super::params::{Kind, Params};
use crate::C64;
use std::f64::consts::PI;
use std::fmt;

/// The smallest damping ratio −Re λ/|λ| that counts as damped.
pub const MIN_DAMPING_RATIO: f64 = 1e-9;
/// The multiple of ε·‖A‖_F below which a computed Re λ is rounding.
pub const ROUNDING_FACTOR: f64 = 100.0;

/// A mode that breaks the rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnstableMode {
    /// |λ|/2π [Hz]: for an undamped mode, its natural frequency of eqs. (71)–(73).
    pub f_hz: f64,
    /// Re λ clearly > 0: the mode grows (impossible for valid parameters); else it is undamped.
    pub growing: bool,
}

/// A parameter set that breaks the stability rule.
#[derive(Debug, Clone, PartialEq)]
pub struct Unstable {
    /// The offending modes (a conjugate pair once), ascending in frequency.
    pub modes: Vec<UnstableMode>,
    /// The base set the message compares with, e.g. "the corrected preset" (None: no base).
    pub base: Option<String>,
    /// The parameters of M, C and K that differ from the base set, in [`Params::FIELDS`] order.
    pub changed: Vec<&'static str>,
}

/// Checks the rule on the eigenvalues `poles` of a state matrix of Frobenius norm `a_norm`.
// The negated comparisons are deliberate: a NaN pole must fail the rule, not pass it.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn check(poles: &[C64], a_norm: f64) -> Result<(), Unstable> {
    let floor = ROUNDING_FACTOR * f64::EPSILON * a_norm;
    let mut modes: Vec<UnstableMode> = poles
        .iter()
        // One of each conjugate pair; a real pole (im = 0) is its own mode.
        .filter(|l| !(l.im < 0.0))
        // Written so that a NaN pole fails too.
        .filter(|l| !(-l.re > (MIN_DAMPING_RATIO * l.norm()).max(floor)))
        .map(|l| UnstableMode {
            f_hz: l.norm() / (2.0 * PI),
            growing: !(l.re <= (MIN_DAMPING_RATIO * l.norm()).max(floor)),
        })
        .collect();
    if modes.is_empty() {
        return Ok(());
    }
    modes.sort_by(|a, b| a.f_hz.total_cmp(&b.f_hz));
    Err(Unstable {
        modes,
        base: None,
        changed: Vec::new(),
    })
}

/// The parameters that define M, C and K (masses, inertias, stiffnesses, dampings, lengths)
/// and differ between `params` and `base`, in [`Params::FIELDS`] order.
pub fn changed_model_parameters(params: &Params, base: &Params) -> Vec<&'static str> {
    Params::FIELDS
        .iter()
        .filter(|f| {
            matches!(
                f.kind,
                Kind::Inertia | Kind::Stiffness | Kind::Damping | Kind::Length
            )
        })
        .filter(|f| (f.get)(params).to_bits() != (f.get)(base).to_bits())
        .map(|f| f.name)
        .collect()
}

impl fmt::Display for Unstable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = |growing: bool| -> Vec<String> {
            self.modes
                .iter()
                .filter(|m| m.growing == growing)
                .map(|m| format!("{:.2}", m.f_hz))
                .collect()
        };
        let mut what = Vec::new();
        for (growing, verb) in [(false, "undamped"), (true, "growing")] {
            let hz = list(growing);
            match hz.len() {
                0 => {}
                1 => what.push(format!("the {} Hz mode is {verb}", hz[0])),
                _ => what.push(format!("the {} Hz modes are {verb}", hz.join(", "))),
            }
        }
        let poles = if self.modes.len() == 1 { "a pole" } else { "poles" };
        write!(
            f,
            "the model is unstable ({poles} with Re >= 0: {}, damping ratio < {MIN_DAMPING_RATIO:e})",
            what.join(", ")
        )?;
        if let Some(base) = &self.base {
            if self.changed.is_empty() {
                write!(f, "; unchanged from {base}")?;
            } else {
                write!(f, "; changed from {base}: {}", self.changed.join(", "))?;
            }
        }
        Ok(())
    }
}

impl std::error::Error for Unstable {}
