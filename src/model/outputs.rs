//! Output maps: every reported quantity as y = c_q·q + c_v·q̇ + c_a·q̈ + d·ζ + d_v·ζ̇.
//!
//! The kingpin force F of eqs. (58)–(61) is one such row: m_T·z̈_T minus the three semitrailer
//! suspension forces F_4, F_5, F_6. F is the dynamic vertical force of the fifth wheel on the
//! semitrailer, positive upward (Fig. 6); the static part F_stat is added apart.
#![allow(non_snake_case)]

use super::kinematics::{q, Kinematics, Row, NZETA};
use super::params::Params;
use nalgebra::SVector;

pub type Row6 = SVector<f64, NZETA>;

/// A linear output in physical coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutputRow {
    pub c_q: Row,
    pub c_v: Row,
    pub c_a: Row,
    pub d: Row6,
    pub d_v: Row6,
}

impl OutputRow {
    fn zero() -> OutputRow {
        OutputRow {
            c_q: Row::zeros(),
            c_v: Row::zeros(),
            c_a: Row::zeros(),
            d: Row6::zeros(),
            d_v: Row6::zeros(),
        }
    }
    fn displacement(r: Row) -> OutputRow {
        OutputRow {
            c_q: r,
            ..Self::zero()
        }
    }
    fn velocity(r: Row) -> OutputRow {
        OutputRow {
            c_v: r,
            ..Self::zero()
        }
    }
    /// Evaluate from physical q, q̇, q̈, ζ, ζ̇ (used by the slow reference and the tests).
    pub fn eval(&self, q: &Row, qd: &Row, qdd: &Row, zeta: &Row6, zeta_dot: &Row6) -> f64 {
        self.c_q.dot(q) + self.c_v.dot(qd) + self.c_a.dot(qdd) + self.d.dot(zeta) + self.d_v.dot(zeta_dot)
    }
}

/// A named output.
#[derive(Debug, Clone)]
pub struct Output {
    pub name: String,
    pub unit: &'static str,
    pub description: String,
    pub row: OutputRow,
}

/// Index of F in [`output_table`].
pub const F_INDEX: usize = 0;

/// All outputs in a fixed order: F first, then q, q̇, the derived coordinates, body points,
/// suspension and tire deflections, and the applied road heights.
pub fn output_table(p: &Params, kin: &Kinematics) -> Vec<Output> {
    let mut out = Vec::with_capacity(64);
    let mut push = |name: String, unit: &'static str, description: String, row: OutputRow| {
        out.push(Output {
            name,
            unit,
            description,
            row,
        })
    };
    // F = m_T·z̈_T − F_4 − F_5 − F_6, F_i = k_i·(z_1i − z_i) + c_i·(ż_1i − ż_i), (58)–(61).
    let mut f = OutputRow {
        c_a: kin.z_T * p.m_T,
        ..OutputRow::zero()
    };
    let (k_s, c_s) = (p.k_susp(), p.c_susp());
    for i in 3..NZETA {
        let u = kin.u_susp(i);
        f.c_q -= u * k_s[i];
        f.c_v -= u * c_s[i];
    }
    push(
        "F".into(),
        "N",
        "Dynamic vertical force of the fifth wheel on the semitrailer, positive up, eq. (58)".into(),
        f,
    );
    let e = |i: usize| Row::from_fn(|r, _| if r == i { 1.0 } else { 0.0 });
    for (i, n) in q::NAMES.iter().enumerate() {
        push(
            (*n).into(),
            "m",
            format!(
                "Generalized coordinate q_{} = {n}, from static equilibrium",
                i + 1
            ),
            OutputRow::displacement(e(i)),
        );
    }
    for (i, n) in q::NAMES.iter().enumerate() {
        push(
            format!("der({n})"),
            "m/s",
            format!("Velocity of {n}"),
            OutputRow::velocity(e(i)),
        );
    }
    push(
        "z_S".into(),
        "m",
        "Vertical displacement of the tractor centre of mass S, eq. (3)".into(),
        OutputRow::displacement(kin.z_S),
    );
    push(
        "alpha_S".into(),
        "rad",
        "Tractor pitch angle, eq. (4)".into(),
        OutputRow::displacement(kin.alpha_S),
    );
    push(
        "alpha_T".into(),
        "rad",
        "Semitrailer pitch angle, eq. (5)".into(),
        OutputRow::displacement(kin.alpha_T),
    );
    push(
        "z_B".into(),
        "m",
        "Vertical displacement of the fifth wheel / kingpin B".into(),
        OutputRow::displacement(kin.z_B),
    );
    for i in 2..NZETA {
        push(
            format!("z_{}", i + 1),
            "m",
            format!("Body point above axle {}, eq. ({})", i + 1, i + 4),
            OutputRow::displacement(kin.z_body[i]),
        );
    }
    for i in 0..NZETA {
        push(
            format!("u_{}", i + 1),
            "m",
            format!(
                "Suspension deflection u_{} = z_1{} - z_{}, eq. ({})",
                i + 1,
                i + 1,
                i + 1,
                i + 14
            ),
            OutputRow::displacement(kin.u_susp(i)),
        );
    }
    for i in 0..NZETA {
        let mut r = OutputRow::displacement(-kin.z_axle[i]);
        r.d[i] = 1.0;
        push(
            format!("u_1{}", i + 1),
            "m",
            format!(
                "Tire deflection u_1{} = zeta_{} - z_1{}, eq. ({})",
                i + 1,
                i + 1,
                i + 1,
                i + 20
            ),
            r,
        );
    }
    for i in 0..NZETA {
        let mut r = OutputRow::zero();
        r.d[i] = 1.0;
        push(
            format!("road_{}", i + 1),
            "m",
            format!("Road height applied under axle {}", i + 1),
            r,
        );
    }
    debug_assert_eq!(out[F_INDEX].name, "F");
    out
}
