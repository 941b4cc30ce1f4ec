//! `kingpin drive --profile`: the axles see the footprint-averaged profile delayed by their
//! distance behind axle 1, the run starts at rest, std(F) on 20 km of class C equals the
//! spectral σ_F of the same PSD, bad input exits 2 with nothing written.
use crate::cli_support;
use crate::road_support;
use cli_support::kingpin;
use kingpin::model::Preset;
use road_support::{synthesize_band, tmp, write_profile};
use std::f64::consts::PI;

const HEADER: &str = "t,zeta_1,zeta_2,zeta_3,zeta_4,zeta_5,zeta_6,F,F_total";

fn read_csv(path: &std::path::Path) -> Vec<[f64; 9]> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(HEADER));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            v.try_into().unwrap()
        })
        .collect()
}

#[test]
fn axles_see_the_footprint_mean_of_a_sine_delayed_by_their_offsets() {
    // z = A sin(Ω x) on 400 m: the mean over [x − l_op, x + l_op] is A sin(Ω x)·sin(Ω l_op)/(Ω l_op),
    // taken relative to its value at x_s and ramped in over 10 m.
    let (dx, amp, om) = (0.01, 0.01, 2.0 * PI / 3.0);
    let n = 40_001;
    // Plus 300 m of absolute elevation, which the drive must not see.
    let z: Vec<f64> = (0..n).map(|i| 300.0 + amp * (om * i as f64 * dx).sin()).collect();
    let path = write_profile("sine.csv", &z, dx);
    let out = tmp("sine_drive.csv");
    let v = 15.0;
    let (code, stdout, err) = kingpin(&[
        "drive",
        "--profile",
        path.to_str().unwrap(),
        "--speed",
        "15",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(stdout.starts_with("wrote "), "{stdout}");
    let rows = read_csv(&out);
    let p = Preset::Corrected.params();
    let a = p.axle_offsets();
    let l_op = p.l_op;
    let gain = (om * l_op).sin() / (om * l_op);
    let x_s = l_op;
    // The run ends when axle 1 reaches x_last − l_op.
    let t_end = (400.0 - l_op - x_s) / v;
    let last = rows.last().unwrap()[0];
    assert!(last <= t_end + 1e-9 && last > t_end - 0.001, "{last} vs {t_end}");
    // At rest at t = 0: every input and F are 0, F_total = F_stat.
    assert!(rows[0][1..8].iter().all(|&x| x == 0.0), "{:?}", rows[0]);
    for r in rows.iter().step_by(97) {
        let t = r[0];
        for k in 0..6 {
            let x = x_s + v * t - a[k];
            let s = x - x_s;
            let ramp = if s <= 0.0 {
                0.0
            } else if s >= 10.0 {
                1.0
            } else {
                0.5 * (1.0 - (PI * s / 10.0).cos())
            };
            // Relative to the level where axle 1 starts, z_f(x_s).
            let want = ramp * amp * gain * ((om * x).sin() - (om * x_s).sin());
            // Linear interpolation of the sampled sine: error ≤ A (Ω dx)²/8 ≈ 5.5e-7 m.
            assert!(
                (r[1 + k] - want).abs() < 6e-7,
                "t {t} axle {}: {} vs {want}",
                k + 1,
                r[1 + k]
            );
        }
        assert_eq!(r[8], r[7] + rows[0][8], "F_total = F_stat + F");
    }
}

#[test]
fn std_f_on_20_km_of_class_c_equals_the_spectral_sigma_f() {
    // 20 km of class C (S_d0 = 16e-6, w = 2) at 0.05 m, band-limited to [L_min, L_max] =
    // [0.1, 100] m as the spectral road is; drive at 25 m/s, RPC III floating point.
    let dx = 0.05;
    let n = 400_000;
    let band = (2.0 * PI / 100.0, 2.0 * PI / 0.1);
    let z = synthesize_band(16e-6, 2.0, n, dx, 2024, band);
    let path = write_profile("c20km_drive.csv", &z, dx);
    let out = tmp("c20km_drive.rsp");
    let (code, _, err) = kingpin(&[
        "drive",
        "--profile",
        path.to_str().unwrap(),
        "--speed",
        "25",
        "--rpc-float",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let file = kingpin::rpc3::read_file(&out).unwrap();
    let f = &file.channel("F").unwrap().values;
    // Past the ramp of the last axle (a_6 + 10 m at 25 m/s < 1.2 s) and its transient: t > 10 s.
    let skip = (10.0 / file.delta_t) as usize;
    let tail = &f[skip..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let std = (tail.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / tail.len() as f64).sqrt();
    // The spectral σ_F of the same PSD over every frequency the road holds at 25 m/s
    // (Ω ≤ 62.8 rad/m → 250 Hz).
    let (code, csv, err) = kingpin(&[
        "analyze",
        "--psd",
        "16e-6,2",
        "--speeds",
        "25",
        "--f-max",
        "260",
        "--points",
        "260001",
        "--csv",
        "--full-precision",
    ]);
    assert_eq!(code, 0, "{err}");
    let sigma: f64 = csv
        .lines()
        .nth(1)
        .unwrap()
        .rsplit(',')
        .nth(4)
        .unwrap()
        .parse()
        .unwrap();
    eprintln!("std(F) = {std}, spectral sigma_F = {sigma}");
    assert!(
        (std / sigma - 1.0).abs() < 0.03,
        "std(F) = {std}, spectral sigma_F = {sigma}"
    );
    assert!(mean.abs() < 0.05 * sigma, "mean {mean}");
}

#[test]
fn bad_drives_exit_2_and_write_nothing() {
    let dx = 0.05;
    let z: Vec<f64> = (0..200).map(|i| 1e-3 * (i as f64 * 0.3).sin()).collect();
    let short = write_profile("short.csv", &z, dx);
    let long: Vec<f64> = (0..4000).map(|i| 1e-3 * (i as f64 * 0.3).sin()).collect();
    let good = write_profile("good.csv", &long, dx);
    let nan = tmp("nan.csv");
    std::fs::write(&nan, "x,z\n0,0\n0.05,0\n0.1,nan\n").unwrap();
    let out = tmp("bad_out.csv");
    let o = out.to_str().unwrap();
    for (args, want) in [
        (
            vec!["--profile", short.to_str().unwrap(), "--speed", "20"],
            "a drive needs more than",
        ),
        (
            vec!["--profile", nan.to_str().unwrap(), "--speed", "20"],
            "nan.csv:4:",
        ),
        (
            vec!["--profile", good.to_str().unwrap(), "--speed", "0"],
            "--speed",
        ),
        (
            vec!["--profile", good.to_str().unwrap(), "--speed", "20", "--dt", "-1"],
            "--dt",
        ),
        (
            vec![
                "--profile",
                good.to_str().unwrap(),
                "--speed",
                "20",
                "--rpc-float",
            ],
            "--rpc-float",
        ),
        (
            vec!["--profile", "/nonexistent/p.csv", "--speed", "20"],
            "/nonexistent/p.csv",
        ),
    ] {
        let mut a = vec!["drive"];
        a.extend(args.iter().copied());
        a.extend(["-o", o]);
        let (code, stdout, err) = kingpin(&a);
        assert_eq!(code, 2, "{a:?}: {stdout}{err}");
        assert!(err.contains(want), "{a:?}: {err:?} lacks {want:?}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists(), "{a:?} wrote {o}");
        assert!(!tmp("bad_out.csv.partial").exists());
    }
}

#[test]
fn rpc3_drive_holds_the_csv_channels() {
    let dx = 0.05;
    let z = synthesize_band(16e-6, 2.0, 8000, dx, 5, (0.06, 62.9));
    let path = write_profile("rpc.csv", &z, dx);
    let p = path.to_str().unwrap();
    let (csv, rsp, tim) = (tmp("rpc_drive.csv"), tmp("rpc_drive.rsp"), tmp("rpc_drive.tim"));
    for (out, extra) in [(&csv, None), (&rsp, Some("--rpc-float")), (&tim, None)] {
        let mut a = vec![
            "drive",
            "--profile",
            p,
            "--speed",
            "20",
            "-o",
            out.to_str().unwrap(),
        ];
        a.extend(extra);
        let (code, _, err) = kingpin(&a);
        assert_eq!(code, 0, "{err}");
    }
    let rows = read_csv(&csv);
    let float = kingpin::rpc3::read_file(&rsp).unwrap();
    let short = kingpin::rpc3::read_file(&tim).unwrap();
    assert_eq!(float.len(), rows.len());
    assert_eq!(float.delta_t, 0.001);
    let names = [
        "zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6", "F", "F_total",
    ];
    for (c, name) in names.iter().enumerate() {
        let f = &float.channel(name).unwrap().values;
        let s = short.channel(name).unwrap();
        let peak = rows.iter().map(|r| r[1 + c].abs()).fold(0.0, f64::max);
        for (j, r) in rows.iter().enumerate() {
            assert_eq!(f[j], r[1 + c] as f32 as f64, "{name} row {j}");
            // 16-bit integers, SCALE = peak/32752 (INT_FULL_SCALE): within half a step.
            assert!(
                (s.values[j] - r[1 + c]).abs() <= 0.5 * peak / 32752.0 * 1.000001,
                "{name} row {j}"
            );
        }
    }
}
