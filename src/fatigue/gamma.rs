//! ln Γ and Γ by the Lanczos approximation (g = 7, nine coefficients; C. Lanczos, SIAM J.
//! Numer. Anal. B 1 (1964) 86–96, with the coefficient set of P. Godfrey used by many
//! libraries), relative error ≈ 1e-15 for x > 0, with the reflection formula below 1/2.
//! The closed forms of spectral fatigue need Γ(1 + k/2) and Γ(1 + k).

use std::f64::consts::PI;

const G: f64 = 7.0;
const COEFFS: [f64; 9] = [
    0.999_999_999_999_809_9,
    676.520_368_121_885_1,
    -1_259.139_216_722_402_8,
    771.323_428_777_653_1,
    -176.615_029_162_140_6,
    12.507_343_278_686_905,
    -0.138_571_095_265_720_12,
    9.984_369_578_019_572e-6,
    1.505_632_735_149_311_6e-7,
];

/// ln Γ(x) for x > 0 (NaN otherwise).
pub fn ln_gamma(x: f64) -> f64 {
    if x.is_nan() || x <= 0.0 {
        return f64::NAN;
    }
    if x < 0.5 {
        // Γ(x)·Γ(1 − x) = π / sin(πx), and sin(πx) > 0 on (0, 1/2).
        return (PI / (PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let z = x - 1.0;
    let mut a = COEFFS[0];
    for (i, c) in COEFFS.iter().enumerate().skip(1) {
        a += c / (z + i as f64);
    }
    let t = z + G + 0.5;
    0.5 * (2.0 * PI).ln() + (z + 0.5) * t.ln() - t + a.ln()
}

/// Γ(x) for x > 0 (overflows to +∞ above x ≈ 171.6).
pub fn gamma(x: f64) -> f64 {
    ln_gamma(x).exp()
}
