//! The generator and the model agree in the time domain: integrating ẋ = A·x + B·ζ(t) (RK4,
//! h = 1 ms) with the generated road under the six axles gives, once the start transient has
//! decayed, the spectral realizations of F, z_T and road_i played back. This checks the signs
//! of the phases and delays, the transmittances and the generator against each other without
//! the FMU (the FMU-level test of mode 1 against mode 2 uses the same objects).
#![allow(non_snake_case)]

use crate::case_support::on_road;
use kingpin::model::state_space::RowX;
use kingpin::model::NZETA;
use kingpin::realize::{GeneratedRoad, Playback, Realization, RealizeOptions};
use kingpin::sim::RoadSignal;
use nalgebra::SVector;

#[test]
fn integrated_response_equals_the_played_back_realization() {
    let p = on_road("C", 20.0);
    // A short period (df = 0.25 Hz, T = 4 s) keeps the run short; 6 periods let the slowest
    // mode (1.3 Hz) decay from the zero start, the last period is compared.
    let opts = RealizeOptions {
        seed: 7,
        df: 0.25,
        ..Default::default()
    };
    let r = Realization::new(&p, &opts).unwrap();
    let road = GeneratedRoad::from_realization(&r).unwrap();
    let playback = Playback::from_realization(&r).unwrap();
    let model = r.model();
    let ss = &model.ss;
    let zeta = |t: f64| SVector::<f64, NZETA>::from_fn(|i, _| road.sample(i, t).0);
    let zeta_dot = |t: f64| SVector::<f64, NZETA>::from_fn(|i, _| road.sample(i, t).1);
    let names = ["F", "z_T", "road_1", "road_4", "road_6", "u_14"];
    let rows: Vec<_> = names
        .iter()
        .map(|n| {
            let i = model.output_index(n).unwrap();
            (i, ss.output(&model.outputs[i].row))
        })
        .collect();
    let h = 1e-3;
    let steps_per_period = (r.period() / h).round() as usize;
    let periods = 6;
    let mut x = RowX::zeros();
    let mut sq_diff = vec![0.0; names.len()];
    let mut sq_ref = vec![0.0; names.len()];
    let f = |t: f64, x: &RowX| ss.A * x + ss.B * zeta(t);
    for step in 0..periods * steps_per_period {
        let t = step as f64 * h;
        if step >= (periods - 1) * steps_per_period {
            let (z, zd) = (zeta(t), zeta_dot(t));
            for (j, (index, out)) in rows.iter().enumerate() {
                let y = out.c.dot(&x) + out.d.dot(&z) + out.d_v.dot(&zd);
                let y_ref = playback.output(*index, t);
                sq_diff[j] += (y - y_ref).powi(2);
                sq_ref[j] += y_ref.powi(2);
            }
        }
        let k1 = f(t, &x);
        let k2 = f(t + h / 2.0, &(x + k1 * (h / 2.0)));
        let k3 = f(t + h / 2.0, &(x + k2 * (h / 2.0)));
        let k4 = f(t + h, &(x + k3 * h));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    for (j, name) in names.iter().enumerate() {
        let nrms = (sq_diff[j] / sq_ref[j]).sqrt();
        println!(
            "{name}: normalized RMS difference time domain vs playback over the last period = {nrms:.2e}"
        );
        assert!(nrms < 1e-3, "{name}: {nrms}");
    }
}
