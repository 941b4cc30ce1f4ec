//! Real block-diagonal (modal) coordinates for the step: x = T·z with T⁻¹·A·T block diagonal
//! with 2×2 blocks, one per complex-conjugate pole pair (or per pair of real poles).
//!
//! In these coordinates Φ = exp(A·h) is block diagonal as well, so a step costs 36 + 18·12
//! multiply-adds instead of 18·30: it halves the step time. T is built once per parameter set
//! from eigenvectors (shifted inverse iteration) and accepted only if T⁻¹·A·T is block
//! diagonal to rounding level and T is well conditioned; otherwise (defective or nearly
//! defective A) the integrator keeps x coordinates and the dense step.
#![allow(non_snake_case)]

use crate::model::modal::schur_poles;
use crate::model::state_space::MatA;
use crate::model::NX;
use nalgebra::{SMatrix, SVector};

use crate::C64;

/// Off-block residual of T⁻¹·A·T relative to ‖A‖ accepted as block diagonal.
const MAX_OFF_BLOCK: f64 = 1e-13;
/// Largest accepted condition number estimate ‖T‖·‖T⁻¹‖ (Frobenius).
const MAX_CONDITION: f64 = 1e8;
const INVERSE_ITERATIONS: usize = 6;

#[derive(Debug, Clone)]
pub struct Basis {
    pub T: MatA,
    pub T_inv: MatA,
}

impl Basis {
    /// None when A has no well-conditioned real block-diagonal form.
    pub fn new(a: &MatA) -> Option<Basis> {
        if !(a.norm().is_finite() && a.norm() > 0.0) {
            return None;
        }
        Self::from_poles(a, &schur_poles(a)?)
    }

    /// As [`Basis::new`], from A's eigenvalues computed elsewhere (`crate::prepared`).
    pub fn from_poles(a: &MatA, poles: &[C64]) -> Option<Basis> {
        let scale = a.norm();
        if !(scale.is_finite() && scale > 0.0) {
            return None;
        }
        let ac: SMatrix<C64, NX, NX> = a.map(|v| C64::new(v, 0.0));
        let mut t = MatA::zeros();
        let mut col = 0;
        let mut real_vectors: Vec<SVector<f64, NX>> = Vec::new();
        for &lambda in poles.iter() {
            if lambda.im < 0.0 {
                continue; // the conjugate of a pole already handled
            }
            let v = eigenvector(&ac, lambda, scale)?;
            if lambda.im == 0.0 {
                real_vectors.push(v.map(|c| c.re));
            } else {
                if col + 2 > NX {
                    return None;
                }
                // A·(a + ib) = (σ + iω)(a + ib) ⇒ A·[a b] = [a b]·[[σ, ω], [−ω, σ]].
                for i in 0..NX {
                    t[(i, col)] = v[i].re;
                    t[(i, col + 1)] = v[i].im;
                }
                col += 2;
            }
        }
        for r in &real_vectors {
            if col >= NX {
                return None;
            }
            t.set_column(col, &(r / r.norm()));
            col += 1;
        }
        if col != NX {
            return None;
        }
        let t_inv = t.try_inverse()?;
        let cond = t.norm() * t_inv.norm();
        let blocks = t_inv * a * t;
        let off = (0..NX)
            .flat_map(|i| (0..NX).map(move |j| (i, j)))
            .filter(|(i, j)| i / 2 != j / 2)
            .fold(0.0_f64, |m, (i, j)| m.max(blocks[(i, j)].abs()));
        (cond <= MAX_CONDITION && off <= MAX_OFF_BLOCK * scale).then_some(Basis { T: t, T_inv: t_inv })
    }
}

/// Unit eigenvector of λ by inverse iteration with a shift just off λ (keeps the LU regular).
/// Converges to the eigenvector of the pole nearest the shift whatever the error in λ.
fn eigenvector(ac: &SMatrix<C64, NX, NX>, lambda: C64, scale: f64) -> Option<SVector<C64, NX>> {
    let mut shifted = *ac;
    let shift = lambda + C64::new(1e-10, 1e-10) * scale;
    for i in 0..NX {
        shifted[(i, i)] -= shift;
    }
    let lu = shifted.lu();
    // A start vector with no structure, so that no mode is (nearly) orthogonal to it.
    let mut x = SVector::<C64, NX>::from_fn(|i, _| {
        C64::new(
            (0.7 + i as f64 * 0.618).fract() - 0.5,
            (0.3 + i as f64 * 0.414).fract() - 0.5,
        )
    });
    for _ in 0..INVERSE_ITERATIONS {
        x = lu.solve(&x)?;
        let n = x.norm();
        if !(n.is_finite() && n > 0.0) {
            return None;
        }
        x /= C64::new(n, 0.0);
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Model, Params};

    #[test]
    fn default_and_printed_parameters_have_a_modal_basis() {
        for p in [Params::default(), Params::paper_as_printed()] {
            let m = Model::new(&p).unwrap();
            let b = Basis::new(&m.ss.A).expect("well-separated, damped modes");
            let back = b.T * (b.T_inv * m.ss.A * b.T) * b.T_inv;
            assert!((back - m.ss.A).norm() <= 1e-12 * m.ss.A.norm());
        }
    }

    #[test]
    fn defective_matrix_has_none() {
        // A Jordan block: one eigenvector only.
        let mut a = MatA::identity() * -2.0;
        for i in 0..NX - 1 {
            a[(i, i + 1)] = 1.0;
        }
        assert!(Basis::new(&a).is_none());
    }
}
