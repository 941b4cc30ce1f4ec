//! `kingpin drive --profile`: the axles see the footprint-averaged profile delayed by their
//! distance behind axle 1, the run starts at rest, std(F) on 20 km of class C equals the
//! spectral σ_F of the same PSD, bad input exits 2 with nothing written.
use crate::cli_support;
use crate::close_support::assert_close_abs;
use crate::road_support;
use cli_support::{analyze_sigma_f, drive, drive_ok, kingpin, run_ok};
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
    // Plus 300 m of absolute elevation and a grade of 0.2 %, which the drive must not see;
    // --keep-trend keeps the grade (the elevation is still taken relative to x_s).
    let grade = 0.002;
    let z: Vec<f64> = (0..n)
        .map(|i| 300.0 + grade * i as f64 * dx + amp * (om * i as f64 * dx).sin())
        .collect();
    // The least-squares line of the samples: what the drive removes (with the grade in it,
    // and the small slope of 133⅓ periods of the sine).
    let xs: Vec<f64> = (0..n).map(|i| i as f64 * dx).collect();
    let (mx, mz) = (
        xs.iter().sum::<f64>() / n as f64,
        z.iter().sum::<f64>() / n as f64,
    );
    let slope = xs.iter().zip(&z).map(|(x, z)| (x - mx) * (z - mz)).sum::<f64>()
        / xs.iter().map(|x| (x - mx).powi(2)).sum::<f64>();
    let path = write_profile("sine.csv", &z, dx);
    let p = Preset::Corrected.params();
    let a = p.axle_offsets();
    let l_op = p.l_op;
    let gain = (om * l_op).sin() / (om * l_op);
    let x_s = l_op;
    let v = 15.0;
    for (keep_trend, removed) in [(false, slope), (true, 0.0)] {
        let out = tmp("sine_drive.csv");
        let extra = if keep_trend { "--keep-trend" } else { "" };
        let (stdout, _) = drive_ok(&path, "15", extra, &out);
        assert!(stdout.starts_with("wrote "), "{stdout}");
        let rows = read_csv(&out);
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
                // Relative to the level where axle 1 starts, z_f(x_s); the footprint mean of
                // a line is the line.
                let want =
                    ramp * (amp * gain * ((om * x).sin() - (om * x_s).sin()) + (grade - removed) * (x - x_s));
                // Linear interpolation of the sampled sine: error ≤ A (Ω dx)²/8 ≈ 5.5e-7 m.
                assert_close_abs(
                    format_args!(
                        "keep_trend {keep_trend}: t {t} axle {}: {} vs {want}",
                        k + 1,
                        r[1 + k]
                    ),
                    r[1 + k],
                    want,
                    6e-7,
                );
            }
            assert_eq!(r[8], r[7] + rows[0][8], "F_total = F_stat + F");
        }
    }
}

/// std and max |F − F_ref| of F at the output points of `--dt dt` against the run at
/// `--dt 0.25 ms` (every output time of dt is one of the reference's).
fn f_against_the_fine_run(profile: &std::path::Path, dts: &[f64]) -> Vec<(f64, f64, f64)> {
    let run = |dt: f64| {
        let out = tmp(&format!("dt_{dt}.csv"));
        drive_ok(profile, "20", &format!("--dt {dt}"), &out);
        let rows = read_csv(&out);
        std::fs::remove_file(&out).unwrap();
        rows
    };
    let fine = 0.00025;
    let reference = run(fine);
    let std = |f: &[f64]| {
        let m = f.iter().sum::<f64>() / f.len() as f64;
        (f.iter().map(|x| (x - m).powi(2)).sum::<f64>() / f.len() as f64).sqrt()
    };
    let f_ref: Vec<f64> = reference.iter().map(|r| r[7]).collect();
    let sigma = std(&f_ref);
    dts.iter()
        .map(|&dt| {
            let rows = run(dt);
            let mut worst = 0.0f64;
            for r in &rows {
                let j = (r[0] / fine).round() as usize;
                assert_close_abs(
                    format_args!("t {} against {}", r[0], reference[j][0]),
                    reference[j][0],
                    r[0],
                    1e-9,
                );
                worst = worst.max((r[7] - reference[j][7]).abs());
            }
            let f: Vec<f64> = rows.iter().map(|r| r[7]).collect();
            (dt, std(&f) / sigma, worst / sigma)
        })
        .collect()
}

/// The drive follows its profile in substeps of at most 1/(50·20 Hz) = 1 ms whatever --dt
/// is, as simulate and the FMU do: F at the output points stays within 0.5 % of σ_F of the
/// 0.25 ms run for every --dt up to 0.1 s (measured ≤ 0.17 %; before, the road was one chord
/// per --dt: 17 % at 10 ms, 257 % at 0.1 s, std(F) −2.1 % and −42 %). On two profiles
/// written here: a random walk (white slopes up to the Nyquist wavenumber, harsher than any
/// class) and a sum of cosines on class C (tests/road_support).
#[test]
fn f_does_not_depend_on_dt() {
    let dx = 0.05;
    let n = 16_000; // 800 m, 40 s at 20 m/s
                    // Random walk of uniform steps ±2.75 mm (variance 2.5e-6 m²: S_d ≈ 16e-6 Ω⁻² as class C),
                    // SplitMix64 uniforms.
    let mut state = 19u64;
    let mut acc = 0.0;
    let walk: Vec<f64> = (0..n)
        .map(|_| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut x = state;
            x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            x ^= x >> 31;
            acc += ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 5.5e-3;
            acc
        })
        .collect();
    let cosines = synthesize_band(16e-6, 2.0, n, dx, 31, (2.0 * PI / 100.0, 2.0 * PI / 0.1));
    let dts = [0.0005, 0.001, 0.0015, 0.01, 0.02, 0.05, 0.1];
    for (name, z) in [("walk", walk), ("cosines", cosines)] {
        let path = write_profile(&format!("{name}.csv"), &z, dx);
        for (dt, std_ratio, worst) in f_against_the_fine_run(&path, &dts) {
            eprintln!(
                "{name}: --dt {dt}: std(F) {:+.3} %, max |F - F_0.25ms| = {:.3} % of sigma_F",
                100.0 * (std_ratio - 1.0),
                100.0 * worst
            );
            assert!(
                worst < 0.005,
                "{name}: --dt {dt}: max |dF| = {:.3} % of sigma_F",
                100.0 * worst
            );
        }
    }
}

/// The profile's least-squares line is removed before the drive: a 3 % grade on 2 km of
/// class B changes std(F) over the whole run by less than 1 % and leaves the axles' road as
/// without it (before: +4.5 %, a start transient of 59 kN against 29 kN, and zeta_1 up to
/// 60 m). --keep-trend drives it as measured.
#[test]
fn a_grade_does_not_change_the_drive() {
    let dx = 0.05;
    let z = synthesize_band(4e-6, 2.0, 40_000, dx, 8, (2.0 * PI / 100.0, 2.0 * PI / 0.1));
    let grade = 0.03;
    let graded: Vec<f64> = z
        .iter()
        .enumerate()
        .map(|(i, zi)| zi + grade * i as f64 * dx)
        .collect();
    let run = |name: &str, z: &[f64], extra: &str| {
        let path = write_profile(&format!("{name}.csv"), z, dx);
        let out = tmp(&format!("{name}_drive.csv"));
        drive_ok(&path, "20", extra, &out);
        read_csv(&out)
    };
    let std = |rows: &[[f64; 9]]| {
        let m = rows.iter().map(|r| r[7]).sum::<f64>() / rows.len() as f64;
        (rows.iter().map(|r| (r[7] - m).powi(2)).sum::<f64>() / rows.len() as f64).sqrt()
    };
    let peak = |rows: &[[f64; 9]], c: usize| rows.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
    let flat = run("flat", &z, "");
    let sloped = run("sloped", &graded, "");
    assert_eq!(flat.len(), sloped.len());
    let (s0, s1) = (std(&flat), std(&sloped));
    eprintln!("std(F): flat {s0}, 3 % grade {s1}");
    assert_close_abs(
        format_args!("std(F) {s1} with the grade, {s0} without"),
        s1 / s0,
        1.0,
        0.01,
    );
    for c in 1..8 {
        let (p0, p1) = (peak(&flat, c), peak(&sloped, c));
        assert_close_abs(
            format_args!("column {c}: peak {p1} with the grade, {p0} without"),
            p1 / p0,
            1.0,
            0.01,
        );
    }
    // As measured: the axles climb the grade, 3 % of the distance from x_s (± the roughness).
    let kept = run("kept", &graded, "--keep-trend");
    let last = kept.last().unwrap();
    let climbed = grade * 20.0 * last[0];
    assert_close_abs(
        format_args!("zeta_1 = {} at the end, climbed {climbed}", last[1]),
        last[1],
        climbed,
        0.05 * climbed,
    );
}

/// A profile in the wrong units (x in units of 50 m) cannot resolve the band: drive refuses it
/// with the rule and the words of `kingpin road` (0 Welch bins in the band), exit 2 and
/// nothing written; before, it wrote 500 000 rows (10 km "at 50 m" at 20 m/s).
#[test]
fn a_profile_too_coarse_for_the_band_is_refused_as_road_refuses_it() {
    let dx = 50.0;
    let z: Vec<f64> = (0..200).map(|i| 1e-3 * (i as f64 * 0.7).sin()).collect();
    let path = write_profile("coarse.csv", &z, dx);
    let out = tmp("coarse_drive.csv");
    let (code, stdout, err) = drive(&path, "20", "", &out);
    assert_eq!(code, 2, "{stdout}{err}");
    assert!(
        !out.exists() && !tmp("coarse_drive.csv.partial").exists(),
        "drive wrote {}",
        out.display()
    );
    for want in [
        "coarse.csv",
        "dx = 50 m",
        "leaves 0 Welch bins in the band",
        "metres",
    ] {
        assert!(err.contains(want), "{err:?} lacks {want:?}");
    }
    let (code, _, road_err) = kingpin(&["road", "--profile", path.to_str().unwrap()]);
    assert_eq!(code, 2, "{road_err}");
    // One rule: the same sentence from both commands.
    let rule = |e: &str| {
        let start = e.find("the profile resolves").expect("the rule's sentence");
        let end = e[start..].find("for the band").unwrap() + start;
        e[start..end].to_string()
    };
    assert_eq!(rule(&err), rule(&road_err));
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
    drive_ok(&path, "25", "--rpc-float", &out);
    let file = kingpin::io::rpc3::read_file(&out).unwrap();
    let f = &file.channel("F").unwrap().values;
    // Past the ramp of the last axle (a_6 + 10 m at 25 m/s < 1.2 s) and its transient: t > 10 s.
    let skip = (10.0 / file.delta_t) as usize;
    let tail = &f[skip..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let std = (tail.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / tail.len() as f64).sqrt();
    // The spectral σ_F of the same PSD over every frequency the road holds at 25 m/s
    // (Ω ≤ 62.8 rad/m → 250 Hz).
    let (csv, _) = run_ok(
        "analyze --psd 16e-6,2 --speeds 25 --f-max 260 --points 260001 --csv --full-precision",
        &[],
    );
    let sigma: f64 = analyze_sigma_f(&csv);
    eprintln!("std(F) = {std}, spectral sigma_F = {sigma}");
    assert_close_abs(
        format_args!("std(F) = {std}, spectral sigma_F = {sigma}"),
        std / sigma,
        1.0,
        0.03,
    );
    assert_close_abs(format_args!("mean {mean}"), mean, 0.0, 0.05 * sigma);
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
    let missing = std::path::Path::new("/nonexistent/p.csv");
    for (profile, speed, extra, want) in [
        (short.as_path(), "20", "", "a drive needs more than"),
        (&nan, "20", "", "nan.csv:4:"),
        (&good, "0", "", "--speed"),
        (&good, "20", "--dt -1", "--dt"),
        (&good, "20", "--rpc-float", "--rpc-float"),
        (missing, "20", "", "/nonexistent/p.csv"),
    ] {
        let what = format!("drive --profile {} --speed {speed} {extra}", profile.display());
        let (code, stdout, err) = drive(profile, speed, extra, &out);
        assert_eq!(code, 2, "{what}: {stdout}{err}");
        assert!(err.contains(want), "{what}: {err:?} lacks {want:?}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists(), "{what} wrote {}", out.display());
        assert!(!tmp("bad_out.csv.partial").exists());
    }
}

#[test]
fn rpc3_drive_holds_the_csv_channels() {
    let dx = 0.05;
    let z = synthesize_band(16e-6, 2.0, 8000, dx, 5, (0.06, 62.9));
    let path = write_profile("rpc.csv", &z, dx);
    let (csv, rsp, tim) = (tmp("rpc_drive.csv"), tmp("rpc_drive.rsp"), tmp("rpc_drive.tim"));
    for (out, extra) in [(&csv, ""), (&rsp, "--rpc-float"), (&tim, "")] {
        drive_ok(&path, "20", extra, out);
    }
    let rows = read_csv(&csv);
    let float = kingpin::io::rpc3::read_file(&rsp).unwrap();
    let short = kingpin::io::rpc3::read_file(&tim).unwrap();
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
            assert_close_abs(
                format_args!("{name} row {j}"),
                s.values[j],
                r[1 + c],
                0.5 * peak / 32752.0 * 1.000001,
            );
        }
    }
}
