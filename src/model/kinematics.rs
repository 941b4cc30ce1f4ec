//! Kinematic relations (3)–(25): every coordinate the energies need, written as a linear
//! row over the generalized coordinates q = [z_1, z_2, z_T, z_11..z_16] (eq. 32).
//!
//! Because all relations are linear, a coordinate is just its row r with value r·q; the same
//! rows give velocities (r·q̇) and accelerations (r·q̈). M, C, K are then sums of outer products
//! of these rows, so no matrix entry is typed in by hand.
#![allow(non_snake_case)]

use super::params::Params;
use nalgebra::SVector;

pub const NQ: usize = 9;
pub const NZETA: usize = 6;

/// A linear function of q.
pub type Row = SVector<f64, NQ>;

/// Index of each generalized coordinate in q, eq. (32).
pub mod q {
    pub const Z_1: usize = 0;
    pub const Z_2: usize = 1;
    pub const Z_T: usize = 2;
    /// z_11..z_16 are at AXLE + i, i = 0..5.
    pub const AXLE: usize = 3;
    pub const NAMES: [&str; 9] = [
        "z_1", "z_2", "z_T", "z_11", "z_12", "z_13", "z_14", "z_15", "z_16",
    ];
}

/// Rows of the derived coordinates.
#[derive(Debug, Clone)]
pub struct Kinematics {
    pub z_S: Row,
    pub alpha_S: Row,
    pub z_B: Row,
    pub z_T: Row,
    pub alpha_T: Row,
    /// Body points above the axles, z_1..z_6, eqs. (3)–(9).
    pub z_body: [Row; NZETA],
    /// Axle (unsprung mass) coordinates z_11..z_16.
    pub z_axle: [Row; NZETA],
}

impl Kinematics {
    pub fn new(p: &Params) -> Kinematics {
        let e = |i: usize| Row::from_fn(|r, _| if r == i { 1.0 } else { 0.0 });
        let (z_1, z_2, z_T) = (e(q::Z_1), e(q::Z_2), e(q::Z_T));
        let L_12 = p.L_12();
        let L_BT = p.L_BT();
        let z_S = (z_1 * p.L_S2 + z_2 * p.L_1S) / L_12; // (3)
        let alpha_S = (z_2 - z_1) / L_12; // (4)
        let z_B = z_S + alpha_S * p.L_SB; // the B term of (5)
        let alpha_T = (z_T - z_B) / L_BT; // (5)
        let z_3 = z_S + alpha_S * p.L_S3(); // (6)
        let z_4 = z_T - alpha_T * p.L_4T; // (7)
        let z_5 = z_T + alpha_T * p.L_T5; // (8)
        let z_6 = z_T + alpha_T * p.L_T6(); // (9)

        // z_1 and z_2 are generalized coordinates; (14) and (15) confirm z_1 = z_S − α_S·L_1S
        // and z_2 = z_S + α_S·L_S2, which the rows above reproduce exactly.
        Kinematics {
            z_S,
            alpha_S,
            z_B,
            z_T,
            alpha_T,
            z_body: [z_1, z_2, z_3, z_4, z_5, z_6],
            z_axle: core::array::from_fn(|i| e(q::AXLE + i)),
        }
    }

    /// Suspension deflection u_i = z_1i − z_i (i = 1..6), eqs. (14)–(19).
    pub fn u_susp(&self, i: usize) -> Row {
        self.z_axle[i] - self.z_body[i]
    }
}
