//! The spectral path against an independent slow reference and against physical limits.
#![allow(non_snake_case)]

use crate::close_support::{assert_close, assert_close_abs};
use kingpin::model::{Model, Params, Road};
use kingpin::road::{footprint_gain, Excitation, IsoClass};
use kingpin::spectral::{reference, six_input, Spectral, SpectralOptions, C64};

fn rel_err(a: C64, b: C64) -> f64 {
    (a - b).norm() / b.norm().max(f64::MIN_POSITIVE)
}

#[test]
fn modal_transfer_equals_dense_solve_for_every_output() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    assert!(
        spectral.is_modal(),
        "the default model must take the fast modal path"
    );
    let model = &spectral.model;
    let freqs = [0.0, 0.3, 1.0, 5.0, 8.04, 12.0, 30.0, 69.3, 77.0, 125.66, 400.0];
    for (index, out) in model.outputs.iter().enumerate() {
        let transfer = spectral.transfer(index);
        // Scale: the largest |H| of this output over the test frequencies (some entries are
        // exactly zero at ω = 0, e.g. velocities, so a pointwise relative error is meaningless).
        let slow_all: Vec<_> = freqs
            .iter()
            .map(|&w| reference::transmittance(&model.mats, &out.row, w).unwrap())
            .collect();
        let scale = slow_all.iter().flatten().map(|x| x.norm()).fold(0.0, f64::max);
        assert!(scale > 0.0, "{}", out.name);
        for (&w, slow) in freqs.iter().zip(&slow_all) {
            let fast = transfer.eval(w);
            for k in 0..6 {
                let err = (fast[k] - slow[k]).norm();
                assert!(
                    err <= 1e-10 * scale,
                    "{} input {k} at w = {w}: {} vs {}",
                    out.name,
                    fast[k],
                    slow[k]
                );
            }
        }
    }
}

#[test]
fn six_input_force_transmittance_on_the_grid_equals_reference() {
    let opts = SpectralOptions {
        f_max: 20.0,
        n_points: 2001,
    };
    let spectral = Spectral::new(&Params::default(), opts).unwrap();
    let m = &spectral.model;
    for v in [5.0, 25.0] {
        let theta = Params {
            v,
            ..Params::default()
        }
        .delays();
        let grid = spectral.h_F_grid(v);
        let scale = grid.iter().map(|h| h.norm()).fold(0.0, f64::max);
        for n in (0..opts.n_points).step_by(37) {
            let w = spectral.omega()[n];
            let slow = reference::six_input(&m.mats, &m.outputs[0].row, w, &theta).unwrap();
            assert!(
                (grid[n] - slow).norm() < 1e-10 * scale,
                "v = {v}, w = {w}: {} vs {slow}",
                grid[n]
            );
            assert!((spectral.h_F(w, v) - slow).norm() < 1e-10 * scale);
        }
    }
}

#[test]
fn dense_fallback_agrees_with_modal_path() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    let model = &spectral.model;
    let out = model.ss.output(&model.outputs[0].row);
    let dense = kingpin::model::modal::Transfer::new(None, &model.ss.A, &model.ss.B, &out);
    assert!(!dense.is_modal());
    for w in [0.0, 2.0, 10.0, 70.0] {
        let (a, b) = (dense.eval(w), spectral.transfer_F().eval(w));
        for k in 0..6 {
            assert!(rel_err(a[k], b[k]) < 1e-9, "w = {w}");
        }
    }
}

#[test]
fn uniform_lift_gives_rigid_body_motion_and_no_dynamic_force() {
    // All ζ_i equal and ω → 0: the whole vehicle rises with the road, every spring keeps its
    // length, so every coordinate follows ζ and the kingpin force vanishes.
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    let model = &spectral.model;
    let uniform = |index: usize, w: f64| -> C64 { spectral.transfer(index).eval(w).iter().sum() };
    for w in [0.0, 1e-4] {
        for name in ["z_1", "z_2", "z_T", "z_11", "z_16", "z_S", "z_B", "z_4", "z_6"] {
            let h = uniform(model.output_index(name).unwrap(), w);
            assert!((h - 1.0).norm() < 1e-6, "{name} at w = {w}: {h}");
        }
        for name in ["alpha_S", "alpha_T", "u_1", "u_5", "u_12", "u_16"] {
            let h = uniform(model.output_index(name).unwrap(), w);
            assert!(h.norm() < 1e-6, "{name} at w = {w}: {h}");
        }
        // Scale: a stiffness of the tractor-semitrailer, ~1e6 N/m; F must be ~0 against it.
        let f = uniform(0, w);
        assert!(f.norm() < 1e-6 * model.params.k_14, "F at w = {w}: {f}");
    }
    // At a non-zero frequency the force is not zero (the check above can fail).
    assert!(uniform(0, 10.0).norm() > 1e3);
}

#[test]
fn sigma_has_converged_on_the_default_grid() {
    let params = Params::default();
    let fine = SpectralOptions {
        n_points: 2 * 20001 - 1,
        ..SpectralOptions::default()
    };
    let a = Spectral::new(&params, SpectralOptions::default()).unwrap();
    let b = Spectral::new(&params, fine).unwrap();
    for road in ["B", "C", "D"] {
        let road = IsoClass::from_letter(road).unwrap().road();
        for v in [5.0, 10.0, 15.0, 20.0, 25.0] {
            let (sa, sb) = (a.sigma_F(&road, v).unwrap(), b.sigma_F(&road, v).unwrap());
            assert_close(format_args!("sigma_F at v = {v}"), sa, sb, 5e-4, 0.0);
        }
    }
}

/// σ_F by brute force: dense solve per point, fine uniform midpoint rule over the band.
fn sigma_slow(params: &Params, road: &Road, v: f64, f_max: f64, n: usize) -> f64 {
    let m = Model::new(params).unwrap();
    let theta = Params { v, ..*params }.delays();
    let exc = Excitation {
        road: *road,
        l_op: params.l_op,
        v,
    };
    let (lo, hi) = exc.omega_band();
    let (lo, hi) = (lo, hi.min(2.0 * std::f64::consts::PI * f_max));
    let dw = (hi - lo) / n as f64;
    let var: f64 = (0..n)
        .map(|i| {
            let w = lo + (i as f64 + 0.5) * dw;
            let h = reference::six_input(&m.mats, &m.outputs[0].row, w, &theta).unwrap();
            h.norm_sqr() * exc.S_df(w) * dw
        })
        .sum();
    var.sqrt()
}

#[test]
fn sigma_equals_brute_force_reference() {
    let params = Params::default();
    let spectral = Spectral::new(&params, SpectralOptions::default()).unwrap();
    let road = IsoClass::from_letter("C").unwrap().road();
    for v in [5.0, 20.0] {
        let fast = spectral.sigma_F(&road, v).unwrap();
        let slow = sigma_slow(&params, &road, v, 20.0, 40000);
        assert_close(format_args!("sigma_F at v = {v}"), fast, slow, 2e-4, 0.0);
    }
}

#[test]
fn analyze_table_equals_single_sigma_calls_and_scales_with_road_class() {
    let spectral = Spectral::new(&Params::default(), SpectralOptions::default()).unwrap();
    let roads: Vec<Road> = ["B", "C", "D"]
        .iter()
        .map(|c| IsoClass::from_letter(c).unwrap().road())
        .collect();
    let speeds = [5.0, 15.0, 25.0];
    let rows = spectral.analyze(&roads, &speeds).unwrap();
    for (i, r) in rows.iter().enumerate() {
        let direct = spectral.sigma_F(&roads[i / 3], speeds[i % 3]).unwrap();
        assert_close("sigma_F of the table", r.sigma_F, direct, 1e-12, 0.0);
        assert_close_abs(
            "F_max − F_stat against 3 sigma_F",
            r.F_max() - r.F_stat,
            3.0 * r.sigma_F,
            1e-9 * r.F_stat,
        );
        assert_close_abs(
            "F_stat − F_min against 3 sigma_F",
            r.F_stat - r.F_min(),
            3.0 * r.sigma_F,
            1e-9 * r.F_stat,
        );
    }
    // Each ISO class step multiplies S_d0 by 4, hence σ by exactly 2.
    assert_close_abs(
        "sigma_F ratio of one ISO class step",
        rows[3].sigma_F / rows[0].sigma_F,
        2.0,
        1e-12,
    );
    // The paper's Fig. 12: 3σ_F grows with speed.
    for r in 0..3 {
        assert!(
            rows[3 * r].sigma_F < rows[3 * r + 1].sigma_F
                && rows[3 * r + 1].sigma_F < rows[3 * r + 2].sigma_F
        );
    }
}

#[test]
fn road_psd_conventions() {
    // ISO 8608 geometric means at Ω_0 = 1 rad/m: A = 1e-6, C = 16e-6, H = 4^7·1e-6 m³/rad.
    assert_eq!(IsoClass::from_letter("A").unwrap().S_d0(), 1e-6);
    assert_eq!(IsoClass::from_letter("c").unwrap().S_d0(), 16e-6);
    assert_eq!(IsoClass::from_index(8).unwrap().S_d0(), 16384e-6);
    assert!(IsoClass::from_letter("I").is_none() && IsoClass::from_index(0).is_none());
    // Speed transform (66) preserves the variance over corresponding bands.
    let road = IsoClass::from_letter("C").unwrap().road();
    let exc = Excitation {
        road,
        l_op: 0.125,
        v: 17.0,
    };
    let (lo, hi) = road.omega_band();
    let n = 200000;
    let spatial: f64 = (0..n)
        .map(|i| {
            let d = (hi - lo) / n as f64;
            exc.S_df_spatial(lo + (i as f64 + 0.5) * d) * d
        })
        .sum();
    let temporal: f64 = (0..n)
        .map(|i| {
            let d = (hi - lo) * 17.0 / n as f64;
            exc.S_df(lo * 17.0 + (i as f64 + 0.5) * d) * d
        })
        .sum();
    assert_close("variance, temporal against spatial", temporal, spatial, 1e-9, 0.0);
    // Outside the wavelength band the PSD is zero; the footprint filter is sin(x)/x.
    assert_eq!(exc.S_df_spatial(lo * 0.99), 0.0);
    assert_eq!(exc.S_df_spatial(hi * 1.01), 0.0);
    assert_close_abs(
        "footprint gain at its first zero",
        footprint_gain(std::f64::consts::PI / 0.125, 0.125),
        0.0,
        1e-15,
    );
    assert_close_abs(
        "footprint gain sin(x)/x",
        footprint_gain(2.0, 0.125),
        (0.25f64).sin() / 0.25,
        1e-15,
    );
}

#[test]
fn spectra_series_are_consistent() {
    let spectral = Spectral::new(
        &Params::default(),
        SpectralOptions {
            f_max: 20.0,
            n_points: 501,
        },
    )
    .unwrap();
    let road = IsoClass::from_letter("C").unwrap().road();
    let rows = spectral.spectra(&road, 20.0).unwrap();
    assert_eq!(rows.len(), 501);
    let theta = Params {
        v: 20.0,
        ..Params::default()
    }
    .delays();
    for [w, s_df, h_abs, s_f] in rows.iter().copied().step_by(50) {
        let h = six_input(&spectral.transfer_F().eval(w), w, &theta);
        assert_close("|H_F|", h.norm(), h_abs, 1e-9, 1.0);
        assert_close_abs(
            "S_F = |H_F|² S_df",
            s_f,
            h_abs * h_abs * s_df,
            1e-12 * s_f.max(1e-300),
        );
    }
}

#[test]
fn undamped_model_is_an_error_not_a_nan() {
    let mut p = Params::default();
    for f in Params::FIELDS {
        if f.kind == kingpin::model::params::Kind::Damping {
            (f.set)(&mut p, 0.0);
        }
    }
    // Zero damping is a legal parameter value, but σ_F then diverges at the eigenfrequencies.
    let err = Spectral::new(&p, SpectralOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("the model is unstable") && err.contains("undamped"),
        "{err}"
    );
    // Damping only in the suspensions (tires undamped) still damps every mode.
    let mut p = Params::default();
    for name in ["c_11", "c_12", "c_13", "c_14", "c_15", "c_16"] {
        p.set(name, 0.0).unwrap();
    }
    assert!(Spectral::new(&p, SpectralOptions::default()).is_ok());
}
