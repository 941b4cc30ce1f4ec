//! `kingpin simulate`: the header, the side-by-side summary, the agreement of a
//! linear set with `kingpin realize` (exact on realize's periodic road; statistical on the road
//! that never repeats), the `[nonlinear]` table of vehicle files, `drive --profile` with the
//! options, and errors that name the flag or key.
#![allow(non_snake_case)]
use crate::cli_support;
use crate::close_support::assert_close_abs;
use crate::road_support;
use cli_support::{analyze_sigma_f, run_ok, run_refused};
use road_support::tmp;

const HEADER: &str = "t,zeta_1,F,F_total,N_1,N_2,N_3,N_4,N_5,N_6";

fn read(path: &std::path::Path, header: &str) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(header), "{}", path.display());
    lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

fn summary_value(stderr: &str, name: &str) -> (f64, f64) {
    let line = stderr
        .lines()
        .find(|l| {
            l.starts_with("kingpin simulate: ")
                && l["kingpin simulate: ".len()..].trim_start().starts_with(name)
        })
        .unwrap_or_else(|| panic!("no {name:?} in\n{stderr}"));
    let v: Vec<f64> = line
        .split_whitespace()
        .rev()
        .take(2)
        .map(|x| x.parse().unwrap())
        .collect();
    (v[1], v[0])
}

/// For a linear set on realize's periodic road, simulate's F is realize's F once the start
/// transient has decayed: the integration error of the 1 ms chords (docs/sim.md: ≤ 0.2 % of
/// the top line's amplitude) is all that separates them.
#[test]
fn linear_simulate_on_the_periodic_road_equals_realize() {
    let (sim, real) = (tmp("periodic.csv"), tmp("realize.csv"));
    let (_, err) = run_ok(
        "simulate --road C --speed 20 --seed 5 --duration 51 --periodic -o",
        &[&sim],
    );
    assert!(err.contains("none (both columns are the linear model)"), "{err}");
    run_ok("realize --road C --speed 20 --seed 5 -o", &[&real]);
    let a = read(&sim, HEADER);
    let b = read(&real, "t,zeta_1,F,F_total");
    // From 20 s on (the body modes decay as e^{-1.5 t} or faster).
    let (mut num, mut den, mut dz) = (0.0, 0.0, 0.0f64);
    for j in 20_000..51_000 {
        assert_close_abs("time column", a[j][0], b[j][0], 1e-9);
        dz = dz.max((a[j][1] - b[j][1]).abs());
        num += (a[j][2] - b[j][2]).powi(2);
        den += b[j][2].powi(2);
    }
    let nrms = (num / den).sqrt();
    println!(
        "simulate --periodic vs realize, road C 20 m/s: NRMS(F) = {nrms:.2e}, max |dzeta_1| = {dz:.1e} m"
    );
    assert!(dz < 1e-9, "the same road: {dz:e}");
    assert!(nrms < 5e-3, "{nrms:e}");
}

/// On the road that never repeats, a linear set has the spectral sigma_F: over 600 s the
/// estimate scatters by about 1.5 %·√6 ≈ 4 % (the hour-to-hour SD of tests/realize_stream.rs),
/// so 3 SD = 12 %.
#[test]
fn linear_simulate_on_the_streaming_road_has_the_spectral_sigma() {
    let out = tmp("stream.csv");
    let (_, err) = run_ok("simulate --road C --speed 20 --seed 9 --duration 600 -o", &[&out]);
    let (lin, nl) = summary_value(&err, "sigma_F [N]");
    assert_eq!(lin, nl, "a linear set: both columns are the same");
    let (csv, _) = run_ok("analyze --road C --speeds 20 --csv", &[]);
    let sigma: f64 = analyze_sigma_f(&csv);
    println!(
        "streaming road C 20 m/s, 600 s: sigma_F {lin} N, spectral {sigma} N ({:+.2} %)",
        100.0 * (lin / sigma - 1.0)
    );
    assert_close_abs(format_args!("{lin} vs {sigma}"), lin / sigma, 1.0, 0.12);
    assert_eq!(read(&out, HEADER).len(), 600_001);
}

/// Road D at 25 m/s with lift-off: the nonlinear tire forces are never negative, the linear
/// ones are; the nonlinear column differs.
#[test]
fn liftoff_on_road_d_side_by_side() {
    let out = tmp("d25.csv");
    let (stdout, err) = run_ok(
        "simulate --road D --speed 25 --seed 1 --duration 30 --tire-liftoff -o",
        &[&out],
    );
    assert!(stdout.starts_with("wrote "), "{stdout}");
    assert!(err.contains("nonlinear options: tire_liftoff"), "{err}");
    let rows = read(&out, HEADER);
    assert_eq!(rows.len(), 30_001);
    assert!(
        rows.iter().all(|r| r[4..].iter().all(|&n| n >= 0.0)),
        "N_i >= 0 with lift-off"
    );
    let min_n = rows
        .iter()
        .flat_map(|r| r[4..].to_vec())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(min_n, 0.0, "some wheel must leave the ground on road D at 25 m/s");
    // The linear model's share of time with N_3 <= 0 is positive; F_total min of both printed.
    let (lin_off, nl_off) = summary_value(&err, "tire 3 off the ground");
    assert!(lin_off > 0.0 && nl_off > 0.0, "{err}");
    let (lin_min, _) = summary_value(&err, "F_total min [N]");
    assert!(
        lin_min < 0.0,
        "linear F_total goes negative on road D at 25 m/s: {err}"
    );
    for r in &rows {
        assert_close_abs("F_total = F_stat + F", r[3] - r[2], 95062.5, 0.1);
    }
}

#[test]
fn vehicle_file_nonlinear_table() {
    let file = tmp("nl.toml");
    std::fs::write(
        &file,
        "base = \"corrected\"\n[nonlinear]\ntire_liftoff = true\ngap_c_4 = 0.02\ngap_r_4 = inf\nF_fr_1 = 200\n",
    )
    .unwrap();
    let out = tmp("nl.csv");
    let (_, err) = run_ok(
        "simulate --road D --speed 25 --seed 2 --duration 5 --vehicle",
        &[&file, &"-o", &out],
    );
    assert!(
        err.contains("nonlinear options: tire_liftoff, F_fr_1, gap_c_4"),
        "{err}"
    );
    // params prints the table back; it loads again to the same options.
    let (toml, _) = run_ok("params --vehicle", &[&file]);
    assert!(
        toml.contains("[nonlinear]")
            && toml.contains("gap_c_4 = 0.02")
            && toml.contains("tire_liftoff = true"),
        "{toml}"
    );
    let again = tmp("again.toml");
    std::fs::write(&again, &toml).unwrap();
    let (toml2, _) = run_ok("params --vehicle", &[&again]);
    assert_eq!(toml, toml2);
    // Bad values are refused by name with their place.
    for (text, want) in [
        (
            "[nonlinear]\ngap_c_2 = -0.01\n",
            "nl_bad.toml:2:11: nonlinear.gap_c_2: parameter gap_c_2 = -0.01 must be >= 0",
        ),
        (
            "[nonlinear]\nk_bs_5 = 0\n",
            "nonlinear.k_bs_5: parameter k_bs_5 = 0 must be > 0",
        ),
        (
            "[nonlinear]\nv_fr = nan\n",
            "nonlinear.v_fr: parameter v_fr = NaN is not a finite number",
        ),
        (
            "[nonlinear]\ntire_liftoff = 1\n",
            "nonlinear.tire_liftoff must be a boolean",
        ),
        (
            "[nonlinear]\ngap_c7 = 1\n",
            "unknown key nonlinear.gap_c7: did you mean nonlinear.gap_c_",
        ),
    ] {
        let bad = tmp("nl_bad.toml");
        std::fs::write(&bad, text).unwrap();
        run_refused(
            "simulate --road D --speed 25 --seed 2 --vehicle",
            &[&bad, &"-o", &out],
            &[want],
        );
    }
}

#[test]
fn bad_flags_are_named() {
    let out = tmp("bad.csv");
    for (flag, value) in [("--duration", "0"), ("--dt", "-1")] {
        run_refused(
            "simulate --road C --speed 20 --seed 1 -o",
            &[&out, &flag, &value],
            &[flag],
        );
    }
    assert!(!out.exists(), "nothing written on error");
}

/// `drive --profile` honours the vehicle file's [nonlinear] table: a 15 cm bump lifts the
/// wheels off, which changes F; an all-default table is the linear drive bit for bit.
#[test]
fn drive_profile_honours_the_nonlinear_options() {
    let dx = 0.01;
    let z: Vec<f64> = (0..6001)
        .map(|i| {
            let x = i as f64 * dx;
            if (30.0..30.6).contains(&x) {
                0.075 * (1.0 - (2.0 * std::f64::consts::PI * (x - 30.0) / 0.6).cos())
            } else {
                0.0
            }
        })
        .collect();
    let profile = road_support::write_profile("bump.csv", &z, dx);
    let drive_with = |vehicle: &str, name: &str| {
        let file = tmp(&format!("{name}.toml"));
        std::fs::write(&file, vehicle).unwrap();
        let out = tmp(&format!("{name}.csv"));
        run_ok(
            "drive --profile",
            &[&profile, &"--speed", &"20", &"--vehicle", &file, &"-o", &out],
        );
        std::fs::read_to_string(out).unwrap()
    };
    let linear = drive_with("base = \"corrected\"\n", "lin");
    let idle = drive_with("[nonlinear]\ngap_c_1 = inf\n", "idle");
    let lifted = drive_with("[nonlinear]\ntire_liftoff = true\n", "lift");
    assert_eq!(linear, idle, "options at their defaults are the linear model");
    assert_ne!(linear, lifted, "lift-off must change the drive on a 15 cm bump");
}

/// `extremes --tire-liftoff` predicts the share of time the linear tire force is negative; the
/// linear column of `simulate` measures it on the road that never repeats (600 s of road D at
/// 25 m/s). Rare, clustered events: the estimate over 600 s scatters by some 10 %, so the
/// axles with P > 0.5 % must agree within 30 %. The CLI warns on that road.
#[test]
fn extremes_lift_off_predicts_the_linear_share_off_the_ground() {
    let (csv, err) = run_ok("extremes --road D --speeds 25 --tire-liftoff --csv", &[]);
    assert!(
        err.contains("kingpin extremes: warning: road D at 25 m/s") && err.contains("lift off"),
        "{err}"
    );
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("road,v,axle,N0,sigma_T,p_liftoff,liftoffs_per_h,liftoffs_in_duration")
    );
    let p: Vec<f64> = lines
        .map(|l| l.split(',').nth(5).unwrap().parse().unwrap())
        .collect();
    assert_eq!(p.len(), 6);
    let out = tmp("lift600.csv");
    let (_, err) = run_ok("simulate --road D --speed 25 --seed 4 --duration 600 -o", &[&out]);
    for (i, &pi) in p.iter().enumerate() {
        let (lin, _) = summary_value(&err, &format!("tire {} off the ground", i + 1));
        let share = lin / 100.0;
        println!(
            "axle {}: spectral P = {pi:.3e}, simulated linear share {share:.3e}",
            i + 1
        );
        if pi > 5e-3 {
            assert_close_abs(
                format_args!("axle {}: {share} vs {pi}", i + 1),
                share / pi,
                1.0,
                0.3,
            );
        }
    }
    // Road B at 10 m/s: no lift-off, no warning.
    let (_, err) = run_ok("extremes --road B --speeds 10 --lift-off", &[]);
    assert!(!err.contains("warning"), "{err}");
}
