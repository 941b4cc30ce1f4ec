//! The brute-force reference of the spectral moments of F that the extremes and the fatigue
//! tests check the fast quadrature against.
use kingpin::model::{Model, Params, F_INDEX};
use kingpin::road::Excitation;
use kingpin::spectral::reference;

/// The moments m_k = ∫ ω^k S_F(ω) dω of F for each k of `powers`, over the road's band up to
/// `f_max` Hz: a dense solve of the six-input model at each of `n` points of a uniform midpoint
/// rule.
pub fn moments_slow(p: &Params, f_max: f64, n: usize, powers: &[i32]) -> Vec<f64> {
    let m = Model::new(p).unwrap();
    let theta = p.delays();
    let exc = Excitation {
        road: p.road,
        l_op: p.l_op,
        v: p.v,
    };
    let (lo, hi) = exc.omega_band();
    let hi = hi.min(2.0 * std::f64::consts::PI * f_max);
    let dw = (hi - lo) / n as f64;
    let mut out = vec![0.0; powers.len()];
    for i in 0..n {
        let w = lo + (i as f64 + 0.5) * dw;
        let h = reference::six_input(&m.mats, &m.outputs[F_INDEX].row, w, &theta).unwrap();
        let s = h.norm_sqr() * exc.S_df(w) * dw;
        for (m_k, &k) in out.iter_mut().zip(powers) {
            *m_k += w.powi(k) * s;
        }
    }
    out
}
