//! One step of the drive iteration and what it is measured by.
//!
//! d_{k+1} = d_k + G·H⁺·(target − r_k): the error of the last response, through the inverse of
//! the FRF ([`super::inverse`]), corrects the last drive by the gain G (0 < G ≤ 1, default 0.5).

use super::{fail, RigError};
use crate::fatigue::rainflow::Rainflow;
use crate::fatigue::SnOptions;

/// The default gain G.
pub const DEFAULT_GAIN: f64 = 0.5;

/// The RMS of the error r − t relative to the target's RMS about its mean (so that a static
/// load in the target does not hide the error).
pub fn rms_error_ratio(target: &[f64], response: &[f64]) -> Result<f64, RigError> {
    let n = target.len() as f64;
    let mean = target.iter().sum::<f64>() / n;
    let t = (target.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    if t.is_nan() || t <= 0.0 {
        return fail("the target is constant: no error ratio");
    }
    let e = (target
        .iter()
        .zip(response)
        .map(|(a, b)| (b - a).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    Ok(e / t)
}

/// The rainflow damage Σ n·ΔF^k of the response over that of the target (ASTM E1049-85,
/// the residue as half cycles).
pub fn damage_ratio(target: &[f64], response: &[f64], k: f64) -> Result<f64, RigError> {
    let sn = SnOptions {
        k,
        ..SnOptions::default()
    };
    // Streamed: the totals only, no list of cycles.
    let sum = |x: &[f64]| -> Result<f64, RigError> {
        let e = |e| RigError(format!("rainflow: {e}"));
        let mut rf = Rainflow::new(sn, None).map_err(e)?;
        rf.push_slice(x, &mut |_| {}).map_err(e)?;
        Ok(rf.finish(&mut |_| {}).0.sum_n_sk)
    };
    let t = sum(target)?;
    if t.is_nan() || t <= 0.0 {
        return fail("the target has no rainflow cycle: no damage ratio");
    }
    Ok(sum(response)? / t)
}

/// The largest |value|.
pub fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |a, v| a.max(v.abs()))
}

/// d + G·c, channel by channel.
pub fn update(drive: &[Vec<f64>], correction: &[Vec<f64>], gain: f64) -> Vec<Vec<f64>> {
    drive
        .iter()
        .zip(correction)
        .map(|(d, c)| d.iter().zip(c).map(|(a, b)| a + gain * b).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios() {
        let t = [1.0, 3.0, 1.0, 3.0];
        assert_eq!(rms_error_ratio(&t, &t).unwrap(), 0.0);
        let r = [1.5, 3.5, 1.5, 3.5];
        assert!((rms_error_ratio(&t, &r).unwrap() - 0.5).abs() < 1e-15);
        let r2 = [0.0, 4.0, 0.0, 4.0];
        // Ranges twice as large: 2^5.
        assert!((damage_ratio(&t, &r2, 5.0).unwrap() - 32.0).abs() < 1e-12);
        assert!(rms_error_ratio(&[2.0; 4], &t).is_err());
    }
}
