//! The nonlinear options of issue 12 (docs/nonlinear.md): tire lift-off, bump stops,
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

use super::params::{ParamError, Params};
use super::NZETA;

/// Default bump-stop stiffness k_bs_i [N/m].
pub const K_BS_DEFAULT: f64 = 5e6;
/// Default friction regularization velocity v_fr [m/s].
pub const V_FR_DEFAULT: f64 = 0.01;

/// Parameter names by suspension index 0..5 (the issue's names, also the vehicle-file keys).
pub const GAP_C: [&str; NZETA] = ["gap_c_1", "gap_c_2", "gap_c_3", "gap_c_4", "gap_c_5", "gap_c_6"];
pub const GAP_R: [&str; NZETA] = ["gap_r_1", "gap_r_2", "gap_r_3", "gap_r_4", "gap_r_5", "gap_r_6"];
pub const K_BS: [&str; NZETA] = ["k_bs_1", "k_bs_2", "k_bs_3", "k_bs_4", "k_bs_5", "k_bs_6"];
pub const C_REB: [&str; NZETA] = ["c_reb_1", "c_reb_2", "c_reb_3", "c_reb_4", "c_reb_5", "c_reb_6"];
pub const F_FR: [&str; NZETA] = ["F_fr_1", "F_fr_2", "F_fr_3", "F_fr_4", "F_fr_5", "F_fr_6"];

/// One scalar nonlinear parameter: name, unit, description.
#[derive(Debug, Clone, Copy)]
pub struct NlField {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
}

/// The nonlinear options. `Nonlinear::default()` is the linear model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nonlinear {
    /// Tires may lose contact (N_i ≥ 0); false: the tire force is linear.
    pub tire_liftoff: bool,
    /// Compression gap to the bump stop from the static position [m] (+∞: none).
    pub gap_c: [f64; NZETA],
    /// Rebound gap to the rebound stop from the static position [m] (+∞: none).
    pub gap_r: [f64; NZETA],
    /// Bump-stop stiffness [N/m].
    pub k_bs: [f64; NZETA],
    /// Rebound (u̇ < 0) damping [N·s/m]; None: c_i (symmetric damper).
    pub c_reb: [Option<f64>; NZETA],
    /// Dry friction force amplitude [N].
    pub F_fr: [f64; NZETA],
    /// Friction regularization velocity [m/s].
    pub v_fr: f64,
}

impl Default for Nonlinear {
    fn default() -> Self {
        Nonlinear {
            tire_liftoff: false,
            gap_c: [f64::INFINITY; NZETA],
            gap_r: [f64::INFINITY; NZETA],
            k_bs: [K_BS_DEFAULT; NZETA],
            c_reb: [None; NZETA],
            F_fr: [0.0; NZETA],
            v_fr: V_FR_DEFAULT,
        }
    }
}

fn index_of(names: &[&'static str; NZETA], name: &str) -> Option<usize> {
    names.iter().position(|n| *n == name)
}

impl Nonlinear {
    /// Every name `set`/`get` accept, in a fixed order: tire_liftoff, v_fr, then the per-axle
    /// families gap_c, gap_r, k_bs, c_reb, F_fr.
    pub fn names() -> impl Iterator<Item = &'static str> {
        ["tire_liftoff", "v_fr"]
            .into_iter()
            .chain(GAP_C)
            .chain(GAP_R)
            .chain(K_BS)
            .chain(C_REB)
            .chain(F_FR)
    }

    /// Unit and description of a name of [`Nonlinear::names`].
    pub fn field(name: &str) -> Option<NlField> {
        let axle = |names: &[&'static str; NZETA]| index_of(names, name).map(|i| names[i]);
        let f = |name, unit, description| {
            Some(NlField {
                name,
                unit,
                description,
            })
        };
        if name == "tire_liftoff" {
            return f(
                "tire_liftoff",
                "1",
                "Tires may lift off (contact force N_i >= 0); 0 = linear tires",
            );
        }
        if name == "v_fr" {
            return f(
                "v_fr",
                "m/s",
                "Dry-friction regularization velocity: R_i = F_fr_i tanh(du_i/dt / v_fr)",
            );
        }
        if let Some(n) = axle(&GAP_C) {
            return f(
                n,
                "m",
                "Compression gap to the bump stop from the static position (inf: none)",
            );
        }
        if let Some(n) = axle(&GAP_R) {
            return f(
                n,
                "m",
                "Rebound gap to the rebound stop from the static position (inf: none)",
            );
        }
        if let Some(n) = axle(&K_BS) {
            return f(n, "N/m", "Bump-stop stiffness");
        }
        if let Some(n) = axle(&C_REB) {
            return f(
                n,
                "N.s/m",
                "Rebound damping (du/dt < 0); default: the suspension damping c_i",
            );
        }
        if let Some(n) = axle(&F_FR) {
            return f(n, "N", "Dry friction force amplitude of the suspension");
        }
        None
    }

    /// The value of a named option (tire_liftoff as 0/1; c_reb_i as c_i of `params` when unset).
    pub fn get(&self, name: &str, params: &Params) -> Result<f64, ParamError> {
        let unknown = || ParamError::UnknownParameter(name.to_string());
        if name == "tire_liftoff" {
            return Ok(self.tire_liftoff as u8 as f64);
        }
        if name == "v_fr" {
            return Ok(self.v_fr);
        }
        for (names, values) in [
            (&GAP_C, &self.gap_c),
            (&GAP_R, &self.gap_r),
            (&K_BS, &self.k_bs),
            (&F_FR, &self.F_fr),
        ] {
            if let Some(i) = index_of(names, name) {
                return Ok(values[i]);
            }
        }
        let i = index_of(&C_REB, name).ok_or_else(unknown)?;
        Ok(self.c_reb[i].unwrap_or(params.c_susp()[i]))
    }

    /// Sets a named option (tire_liftoff: 0 or 1). The value is checked by [`validate`]
    /// (`tire_liftoff` here: it must be 0 or 1).
    ///
    /// [`validate`]: Nonlinear::validate
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        if name == "tire_liftoff" {
            self.tire_liftoff = if value == 0.0 {
                false
            } else if value == 1.0 {
                true
            } else {
                return Err(ParamError::NotFinite {
                    name: "tire_liftoff (a Boolean: 0 or 1)",
                    value,
                });
            };
            return Ok(());
        }
        if name == "v_fr" {
            self.v_fr = value;
            return Ok(());
        }
        for (names, values) in [
            (&GAP_C, &mut self.gap_c),
            (&GAP_R, &mut self.gap_r),
            (&K_BS, &mut self.k_bs),
            (&F_FR, &mut self.F_fr),
        ] {
            if let Some(i) = index_of(names, name) {
                values[i] = value;
                return Ok(());
            }
        }
        let i = index_of(&C_REB, name).ok_or_else(|| ParamError::UnknownParameter(name.to_string()))?;
        self.c_reb[i] = Some(value);
        Ok(())
    }

    /// Checks every option; the error names the first offending one. Gaps must be ≥ 0 (+∞ is
    /// "none"), k_bs > 0 and finite, c_reb and F_fr ≥ 0 and finite, v_fr > 0 and finite; NaN is
    /// refused everywhere.
    pub fn validate(&self) -> Result<(), ParamError> {
        for i in 0..NZETA {
            for (name, g) in [(GAP_C[i], self.gap_c[i]), (GAP_R[i], self.gap_r[i])] {
                if g.is_nan() {
                    return Err(ParamError::NotFinite { name, value: g });
                }
                if g < 0.0 {
                    return Err(ParamError::Negative { name, value: g });
                }
            }
            let k = self.k_bs[i];
            if !k.is_finite() {
                return Err(ParamError::NotFinite {
                    name: K_BS[i],
                    value: k,
                });
            }
            if k <= 0.0 {
                return Err(ParamError::NotPositive {
                    name: K_BS[i],
                    value: k,
                });
            }
            for (name, x) in [(C_REB[i], self.c_reb[i]), (F_FR[i], Some(self.F_fr[i]))] {
                let Some(x) = x else { continue };
                if !x.is_finite() {
                    return Err(ParamError::NotFinite { name, value: x });
                }
                if x < 0.0 {
                    return Err(ParamError::Negative { name, value: x });
                }
            }
        }
        if !self.v_fr.is_finite() {
            return Err(ParamError::NotFinite {
                name: "v_fr",
                value: self.v_fr,
            });
        }
        if self.v_fr <= 0.0 {
            return Err(ParamError::NotPositive {
                name: "v_fr",
                value: self.v_fr,
            });
        }
        Ok(())
    }

    /// True when no option changes the model: it is then exactly the linear model (37).
    pub fn is_linear(&self, params: &Params) -> bool {
        let c = params.c_susp();
        !self.tire_liftoff
            && (0..NZETA).all(|i| {
                self.gap_c[i] == f64::INFINITY
                    && self.gap_r[i] == f64::INFINITY
                    && self.F_fr[i] == 0.0
                    && self.c_reb[i].map_or(true, |r| r == c[i])
            })
    }

    /// The names of the options that are on (for messages such as "mode 2 refuses ...").
    pub fn active_options(&self, params: &Params) -> Vec<String> {
        let c = params.c_susp();
        let mut out = Vec::new();
        if self.tire_liftoff {
            out.push("tire_liftoff".to_string());
        }
        for i in 0..NZETA {
            if self.gap_c[i] != f64::INFINITY {
                out.push(GAP_C[i].to_string());
            }
            if self.gap_r[i] != f64::INFINITY {
                out.push(GAP_R[i].to_string());
            }
            if self.c_reb[i].is_some_and(|r| r != c[i]) {
                out.push(C_REB[i].to_string());
            }
            if self.F_fr[i] != 0.0 {
                out.push(F_FR[i].to_string());
            }
        }
        out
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
        assert!(nl
            .set("tire_liftoff", 0.5)
            .unwrap_err()
            .to_string()
            .contains("tire_liftoff"));
        nl.set("gap_c_1", f64::INFINITY).unwrap();
        nl.validate().unwrap();
    }

    #[test]
    fn names_round_trip() {
        let p = Params::default();
        let mut nl = Nonlinear::default();
        for (k, name) in Nonlinear::names().enumerate() {
            assert!(Nonlinear::field(name).is_some(), "{name}");
            let v = if name == "tire_liftoff" {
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
