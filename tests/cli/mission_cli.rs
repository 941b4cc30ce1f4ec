//! `kingpin mission`: damage adds over segments (Miner), one segment reproduces `kingpin
//! fatigue`, the rig hours are the life damage over the rig segment's damage rate, and bad files
//! are refused by name with exit status 2.
use crate::cli_support;
use crate::close_support::assert_close_abs;
use crate::road_support;
use cli_support::{drive_ok, kingpin, run_ok, run_refused};
use std::path::PathBuf;

fn temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-mission-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Rows of a CSV whose fields may be quoted (RFC 4180, no embedded quotes here).
fn csv_rows(out: &str, header: &str) -> Vec<Vec<String>> {
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some(header));
    lines
        .map(|l| {
            let mut fields = vec![String::new()];
            let mut quoted = false;
            for ch in l.chars() {
                match ch {
                    '"' => quoted = !quoted,
                    ',' if !quoted => fields.push(String::new()),
                    c => fields.last_mut().unwrap().push(c),
                }
            }
            fields
        })
        .collect()
}

const MISSION: &str = r#"
life_km = 1000000
[[segment]]
road = "B"
speed = 25
share = 0.7
[[segment]]
road = "C"
speed = 20
share = 0.2
[[segment]]
psd = [6.4e-5, 2]
speed = 10
share = 0.1
vehicle = "laden.toml"
[rig]
segment = 2
scale = 1.2
"#;

#[test]
fn damage_adds_over_segments_and_the_rig_hours_follow() {
    temp("laden.toml", "m_T = 30000.0\n");
    let path = temp("mission.toml", MISSION);
    let summary = path.with_file_name("summary.csv");
    let (out, err) = run_ok("mission", &[&path, &"--csv", &"--summary-csv", &summary]);
    let rows = csv_rows(&out, "segment,road,v,vehicle,hours,DEL_dirlik,damage_share");
    assert_eq!(rows.len(), 3);
    let (k, n_ref) = (5.0f64, 1e6f64);
    // Independent: each segment's hours from its share, its DEL from `kingpin fatigue` over
    // those hours (the PSD segment through a vehicle file with its S_d0), Σ n ΔF^k = N_ref DEL^k.
    let segs = [
        ("B", 25.0, 0.7, None),
        ("C", 20.0, 0.2, None),
        ("D", 10.0, 0.1, Some("laden.toml")),
    ];
    let mut sums = Vec::new();
    for (row, (road, v, share, veh)) in rows.iter().zip(segs) {
        let hours = share * 1e6 / (3.6 * v);
        assert_eq!(row[4].parse::<f64>().unwrap(), hours);
        let duration = format!("{}", hours * 3600.0);
        let speeds = format!("{v}");
        let mut args = vec![
            "fatigue",
            "--road",
            road,
            "--speeds",
            &speeds,
            "--duration",
            &duration,
            "--csv",
        ];
        let veh_path = veh.map(|v| path.with_file_name(v));
        let vp;
        if let Some(p) = &veh_path {
            vp = p.to_str().unwrap().to_string();
            args.extend_from_slice(&["--vehicle", &vp]);
        }
        let (code, out, err) = kingpin(&args);
        assert_eq!(code, 0, "{err}");
        let f = &csv_rows(&out, "road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb")[0];
        // psd = [6.4e-5, 2] is class D (4^3·1e-6, w = 2): the same road.
        assert_eq!(row[5], f[7], "segment {road}: the mission's DEL is fatigue's");
        sums.push(n_ref * f[7].parse::<f64>().unwrap().powf(k));
    }
    let total: f64 = sums.iter().sum();
    for (row, s) in rows.iter().zip(&sums) {
        let share: f64 = row[6].parse().unwrap();
        assert_close_abs(format_args!("{share} vs {}", s / total), share, s / total, 1e-12);
    }
    let shares: f64 = rows.iter().map(|r| r[6].parse::<f64>().unwrap()).sum();
    assert_close_abs("sum of the damage shares", shares, 1.0, 1e-12);
    let text = std::fs::read_to_string(&summary).unwrap();
    let s = &csv_rows(&text, "life_km,DEL_life,rig_segment,rig_hours")[0];
    let del_life: f64 = s[1].parse().unwrap();
    assert_close_abs(
        "DEL_life against (Σ n ΔF^k / N_ref)^(1/k)",
        del_life / (total / n_ref).powf(1.0 / k),
        1.0,
        1e-12,
    );
    assert_eq!(s[2], "2");
    let rig_hours: f64 = s[3].parse().unwrap();
    let h2 = 0.2 * 1e6 / (3.6 * 20.0);
    let want = total / (1.2f64.powf(k) * sums[1] / h2);
    assert_close_abs(
        format_args!("{rig_hours} vs {want}"),
        rig_hours / want,
        1.0,
        1e-12,
    );
    assert!(
        err.contains("DEL_life") && err.contains("h give the life damage"),
        "{err}"
    );
}

#[test]
fn one_segment_reproduces_fatigue() {
    let path = temp(
        "one.toml",
        "life_km = 72000\n[[segment]]\nroad = \"C\"\nspeed = 20\nshare = 1\n",
    );
    let (out, _) = run_ok("mission", &[&path, &"--csv", &"--k", &"8"]);
    let row = &csv_rows(&out, "segment,road,v,vehicle,hours,DEL_dirlik,damage_share")[0];
    assert_eq!(row[4], "1000"); // 72 000 km at 72 km/h
    let (f, _) = run_ok("fatigue --road C --speeds 20 --duration 3600000 --k 8 --csv", &[]);
    let f = &csv_rows(&f, "road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb")[0];
    assert_eq!(row[5], f[7]);
    assert_eq!(row[6], "1");
}

#[test]
fn bad_missions_exit_2_naming_the_problem() {
    let base = "life_km = 1000\n[[segment]]\nroad = \"C\"\nspeed = 20\nshare = 0.5\n[[segment]]\nroad = \"B\"\nspeed = 25\nshare = 0.5\n";
    let cases: Vec<(String, &str)> = vec![
        (base.replace("share = 0.5\n[[", "share = 0.6\n[["), "sum to 1.1"),
        (
            base.replace("speed = 25", "sped = 25"),
            "unknown key sped in segment 2: did you mean speed?",
        ),
        (base.replace("life_km = 1000\n", ""), "life_km is missing"),
        (format!("{base}[rig]\nsegment = 3\n"), "rig.segment = 3"),
        (
            base.replace("road = \"B\"", "profile = \"p.csv\""),
            "p.csv: cannot read",
        ),
        (base.replace("road = \"B\"", "road = \"Q\""), "segment 2: road"),
        (
            base.replace("speed = 25", "speed = -25"),
            "speed = -25 must be > 0",
        ),
        (
            base.replace("life_km = 1000", "life_km = \"far\""),
            "life_km must be a finite number",
        ),
        (format!("{base}colour = 1\n"), "unknown key colour"),
        (base.to_string(), ""), // valid: the control
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let p = temp(&format!("bad{i}.toml"), text);
        let (code, _, err) = kingpin(&["mission", p.to_str().unwrap()]);
        if needle.is_empty() {
            assert_eq!(code, 0, "control: {err}");
            continue;
        }
        assert_eq!(code, 2, "{text}: {err}");
        assert!(err.contains(needle), "expected {needle:?} in: {err}");
    }
    let p = temp("good.toml", base);
    run_refused("mission", &[&p, &"--k", &"0"], &["--k"]);
}

/// A measured-profile segment is the profile's Welch estimate, as `kingpin fatigue --profile`.
#[test]
fn a_profile_segment_is_fatigue_of_the_profile() {
    let z = road_support::synthesize(16e-6, 2.0, 1 << 15, 0.05, 5);
    let profile = road_support::write_profile("mission_profile.csv", &z, 0.05);
    let path = temp(
        "profile_mission.toml",
        &format!(
            "life_km = 36000\n[[segment]]\nprofile = {:?}\nspeed = 20\nshare = 1\n",
            profile.to_str().unwrap()
        ),
    );
    let (out, _) = run_ok("mission", &[&path, &"--csv"]);
    let row = &csv_rows(&out, "segment,road,v,vehicle,hours,DEL_dirlik,damage_share")[0];
    assert_eq!(row[1], "profile(mission_profile.csv)");
    assert_eq!(row[4], "500");
    let (f, _) = run_ok(
        "fatigue --profile",
        &[&profile, &"--speeds", &"20", &"--duration", &"1800000", &"--csv"],
    );
    let f = &csv_rows(&f, "road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb")[0];
    assert_eq!(row[5], f[7]);
}

/// The rainflow DEL of a segment over its hours from a series of `seconds`, computed here
/// from `kingpin rainflow`'s stderr summary (Σ n·ΔF^k = N_ref·DEL^k of the series).
fn rainflow_del_over(file: &std::path::Path, seconds: f64, hours: f64, k: f64) -> f64 {
    let (_, err) = run_ok("rainflow", &[&file, &"--column", &"F", &"--k", &k.to_string()]);
    // The full-precision line "kingpin rainflow: totals: sum_n_sk=... del=<x> ...".
    let del: f64 = err
        .split(" del=")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .unwrap_or_else(|| panic!("no del= in {err}"))
        .parse()
        .unwrap();
    let sum = 1e6 * del.powf(k) * hours * 3600.0 / seconds;
    (sum / 1e6).powf(1.0 / k)
}

const TD_COLUMNS: &str =
    "segment,road,v,vehicle,hours,DEL_dirlik,damage_share,DEL_rainflow,damage_share_rainflow,rainflow_seconds";

/// `--time-domain`: each generated segment's rainflow DEL is `kingpin realize` (the same seed,
/// one period of df = 1/T at 1 kHz) counted by `kingpin rainflow`, scaled to the
/// segment's hours; the rainflow sums add over segments and give the rig hours as the Dirlik
/// ones do; and rainflow agrees with Dirlik within the literature's few percent.
#[test]
fn time_domain_column_is_realize_then_rainflow_and_adds_over_segments() {
    let path = temp(
        "td_mission.toml",
        "life_km = 500000\n[[segment]]\nroad = \"C\"\nspeed = 20\nshare = 0.75\n\
         [[segment]]\nroad = \"D\"\nspeed = 10\nshare = 0.25\n[rig]\nsegment = 2\nscale = 1.1\n",
    );
    let summary = std::env::temp_dir().join(format!("kingpin-td-summary-{}.csv", std::process::id()));
    let (out, _) = run_ok(
        "mission",
        &[
            &path,
            &"--csv",
            &"--time-domain",
            &"--td-duration",
            &"900",
            &"--seed",
            &"40",
            &"--summary-csv",
            &summary,
        ],
    );
    let rows = csv_rows(&out, TD_COLUMNS);
    let num = |r: &Vec<String>, i: usize| r[i].parse::<f64>().unwrap();
    let seconds = 900.0;
    for (n, (road, v)) in [("C", "20"), ("D", "10")].iter().enumerate() {
        let row = &rows[n];
        assert_eq!(num(row, 9), seconds);
        let dt = 0.001;
        let file = std::env::temp_dir().join(format!("kingpin-td-{}-{n}.csv", std::process::id()));
        let (code, _, err) = kingpin(&[
            "realize",
            "--road",
            road,
            "--speed",
            v,
            "--seed",
            &(40 + n).to_string(),
            "--df",
            &format!("{:?}", 1.0 / seconds),
            "--duration",
            &format!("{seconds:?}"),
            "--dt",
            &format!("{dt:?}"),
            "-o",
            file.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        let expected = rainflow_del_over(&file, seconds, num(row, 4), 5.0);
        let got = num(row, 7);
        // realize writes 10 significant digits: ranges to ~1e-10, the DEL to ~1e-9.
        assert_close_abs(
            format_args!(
                "segment {}: mission {got} against realize + rainflow {expected}",
                n + 1
            ),
            got / expected,
            1.0,
            1e-8,
        );
        // Dirlik within a few percent of rainflow (Dirlik 1985; the ±5 % of the fatigue tests).
        let ratio = num(row, 5) / got;
        assert!(
            (0.95..1.05).contains(&ratio),
            "segment {}: Dirlik/rainflow = {ratio}",
            n + 1
        );
    }
    // Miner over the rainflow sums: Σ N_ref·DEL_i^k = N_ref·DEL_life^k, shares are the parts.
    let k = 5.0;
    let sums: Vec<f64> = rows.iter().map(|r| 1e6 * num(r, 7).powf(k)).collect();
    let life: f64 = sums.iter().sum();
    for (r, s) in rows.iter().zip(&sums) {
        assert_close_abs("damage share", num(r, 8), s / life, 1e-12);
    }
    let text = std::fs::read_to_string(&summary).unwrap();
    let srow = &csv_rows(
        &text,
        "life_km,DEL_life,rig_segment,rig_hours,DEL_life_rainflow,rig_hours_rainflow",
    )[0];
    let del_life: f64 = srow[4].parse().unwrap();
    assert_close_abs(
        "DEL_life^k N_ref against the life damage",
        (1e6 * del_life.powf(k)) / life,
        1.0,
        1e-12,
    );
    // The rig replays segment 2 scaled by 1.1: hours = life damage / its damage rate.
    let rate = 1.1f64.powf(k) * sums[1] / num(&rows[1], 4);
    let rig: f64 = srow[5].parse().unwrap();
    assert_close_abs(
        format_args!("{rig} against {}", life / rate),
        rig / (life / rate),
        1.0,
        1e-12,
    );
}

/// `z` with its least-squares line removed and band-limited to Ω ∈ [lo, hi] by an ideal filter
/// on its even extension (written here, with rustfft, after the definition in docs/roads.md).
fn detrended_band(z: &[f64], dx: f64, (lo, hi): (f64, f64)) -> Vec<f64> {
    use rustfft::num_complex::Complex;
    let n = z.len();
    let c = (n as f64 - 1.0) / 2.0;
    let mean = z.iter().sum::<f64>() / n as f64;
    let slope = z.iter().enumerate().map(|(i, v)| (i as f64 - c) * v).sum::<f64>()
        / (0..n).map(|i| (i as f64 - c).powi(2)).sum::<f64>();
    let line: Vec<f64> = z
        .iter()
        .enumerate()
        .map(|(i, v)| v - mean - slope * (i as f64 - c))
        .collect();
    let m = 2 * (n - 1);
    let mut buf: Vec<Complex<f64>> = (0..m)
        .map(|i| Complex::new(line[if i < n { i } else { m - i }], 0.0))
        .collect();
    let mut planner = rustfft::FftPlanner::<f64>::new();
    planner.plan_fft_forward(m).process(&mut buf);
    for (k, b) in buf.iter_mut().enumerate() {
        let omega = 2.0 * std::f64::consts::PI * k.min(m - k) as f64 / (m as f64 * dx);
        if omega < lo || omega > hi {
            *b = Complex::new(0.0, 0.0);
        }
    }
    planner.plan_fft_inverse(m).process(&mut buf);
    buf[..n].iter().map(|b| b.re / m as f64).collect()
}

/// A measured profile's time-domain column is the profile driven at 1 kHz (`kingpin drive`),
/// band-limited to what the Dirlik column integrates: the band its Welch estimate covers
/// (bin 4 of 4096 samples = 0.123 rad/m .. 2π/L_min, here up to 0.8 of Nyquist), and ω ≤
/// 2π·f_max, i.e. Ω ≤ 2π·f_max/v. Counted by `kingpin rainflow` and scaled to the hours.
#[test]
fn time_domain_of_a_profile_segment_is_its_drive_in_the_dirlik_band() {
    let dx = 0.05;
    let z = road_support::synthesize(16e-6, 2.0, 1 << 13, dx, 6);
    let profile = road_support::write_profile("td_profile.csv", &z, dx);
    let path = temp(
        "td_profile_mission.toml",
        &format!(
            "life_km = 36000\n[[segment]]\nprofile = {:?}\nspeed = 20\nshare = 1\n",
            profile.to_str().unwrap()
        ),
    );
    for f_max in [15.0, 20.0] {
        let (code, out, err) = kingpin(&[
            "mission",
            path.to_str().unwrap(),
            "--csv",
            "--time-domain",
            "--k",
            "3",
            "--f-max",
            &f_max.to_string(),
        ]);
        assert_eq!(code, 0, "{err}");
        let row = &csv_rows(&out, TD_COLUMNS)[0];
        let two_pi = 2.0 * std::f64::consts::PI;
        let band = (
            two_pi * 4.0 / (4096.0 * dx),
            (two_pi * f_max / 20.0).min(0.8 * std::f64::consts::PI / dx),
        );
        let limited = road_support::write_profile("td_band.csv", &detrended_band(&z, dx, band), dx);
        let drive = std::env::temp_dir().join(format!("kingpin-td-drive-{}.csv", std::process::id()));
        drive_ok(&limited, "20", "--dt 0.001 --keep-trend", &drive);
        let rows = std::fs::read_to_string(&drive).unwrap().lines().count() - 1;
        let seconds: f64 = row[9].parse().unwrap();
        assert_close_abs(
            format_args!("{seconds} s against {rows} rows"),
            seconds,
            rows as f64 * 0.001,
            1e-9,
        );
        let expected = rainflow_del_over(&drive, seconds, 500.0, 3.0);
        let got: f64 = row[7].parse().unwrap();
        // The same filter to rounding, then every value in full precision.
        assert_close_abs(
            format_args!("f_max {f_max}: {got} against {expected}"),
            got / expected,
            1.0,
            1e-9,
        );
    }
}

/// With both columns in one band, Dirlik agrees with rainflow on a profile segment as on an
/// ISO one (within 5 %, as `time_domain_column_is_realize_then_rainflow_and_adds_over_segments`):
/// 10 km of class C at 20 m/s beside an ISO C segment, the rig on the profile, at f_max = 15 Hz
/// and the default 20 Hz. Before, the drive held every frequency while Dirlik stopped at f_max:
/// at 15 Hz Dirlik was 8.9 % below rainflow on such a profile and the rig hours 11.7 % apart.
#[test]
fn dirlik_agrees_with_rainflow_on_a_profile_segment_at_any_f_max() {
    let dx = 0.05;
    let band = (
        2.0 * std::f64::consts::PI / 100.0,
        2.0 * std::f64::consts::PI / 0.1,
    );
    let z = road_support::synthesize_band(16e-6, 2.0, 200_000, dx, 3, band);
    let profile = road_support::write_profile("td_c10km.csv", &z, dx);
    let path = temp(
        "td_agree.toml",
        &format!(
            "life_km = 100000\n[[segment]]\nprofile = {:?}\nspeed = 20\nshare = 0.5\n\
             [[segment]]\nroad = \"C\"\nspeed = 20\nshare = 0.5\n[rig]\nsegment = 1\n",
            profile.to_str().unwrap()
        ),
    );
    let summary = std::env::temp_dir().join(format!("kingpin-td-agree-{}.csv", std::process::id()));
    for f_max in [Some("15"), None] {
        let mut args = vec![
            "mission",
            path.to_str().unwrap(),
            "--csv",
            "--time-domain",
            "--td-hours",
            "0.1",
            "--summary-csv",
            summary.to_str().unwrap(),
        ];
        if let Some(f) = f_max {
            args.extend(["--f-max", f]);
        }
        let (code, out, err) = kingpin(&args);
        assert_eq!(code, 0, "{err}");
        for row in csv_rows(&out, TD_COLUMNS) {
            let (dirlik, rainflow): (f64, f64) = (row[5].parse().unwrap(), row[7].parse().unwrap());
            eprintln!(
                "f_max {f_max:?}: {}: Dirlik {dirlik}, rainflow {rainflow}",
                row[1]
            );
            assert!(
                (0.95..1.05).contains(&(dirlik / rainflow)),
                "f_max {f_max:?}: {}: Dirlik {dirlik}, rainflow {rainflow}",
                row[1]
            );
        }
        let text = std::fs::read_to_string(&summary).unwrap();
        let s = &csv_rows(
            &text,
            "life_km,DEL_life,rig_segment,rig_hours,DEL_life_rainflow,rig_hours_rainflow",
        )[0];
        let (rig, rig_rf): (f64, f64) = (s[3].parse().unwrap(), s[5].parse().unwrap());
        eprintln!("f_max {f_max:?}: rig hours {rig}, from rainflow {rig_rf}");
        // Both segments' Dirlik/rainflow ratios nearly cancel in the rig hours.
        assert_close_abs(
            format_args!("f_max {f_max:?}: rig hours {rig} against {rig_rf}"),
            rig / rig_rf,
            1.0,
            0.1,
        );
    }
}

#[test]
fn time_domain_options_are_checked_by_name() {
    let p = temp(
        "td_bad.toml",
        "life_km = 1000\n[[segment]]\nroad = \"C\"\nspeed = 20\nshare = 1\n",
    );
    for flag in ["--td-duration", "--td-hours"] {
        let (_, err) = run_refused("mission", &[&p, &"--time-domain", &flag, &"0"], &[]);
        assert!(err.starts_with(&format!("kingpin mission: {flag}: 0 ")), "{err}");
    }
    run_refused("mission", &[&p, &"--td-hours", &"1"], &["--time-domain"]);
}

/// `kingpin mission` in `dir` (relative paths as typed there): (exit code, stdout, stderr).
fn mission_in(dir: &std::path::Path, args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(cli_support::kingpin_exe())
        .arg("mission")
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// Three segments; the third names `flag_own.toml`, the first two `vehicle` (none when empty).
fn flag_mission(vehicle: &str) -> String {
    let v = if vehicle.is_empty() {
        String::new()
    } else {
        format!("vehicle = \"{vehicle}\"\n")
    };
    format!(
        "life_km = 500000\n[[segment]]\nroad = \"B\"\nspeed = 25\nshare = 0.6\n{v}\
         [[segment]]\nroad = \"C\"\nspeed = 20\nshare = 0.3\n{v}\
         [[segment]]\npsd = [6.4e-5, 2]\nspeed = 10\nshare = 0.1\nvehicle = \"flag_own.toml\"\n\
         [rig]\nsegment = 2\n"
    )
}

const SEGMENT_HEADER: &str = "segment,road,v,vehicle,hours,DEL_dirlik,damage_share";

/// --vehicle is the set of the segments that name none: the same table as the mission with
/// `vehicle = "FILE"` written into those segments (the segment-vehicle route); a segment's own
/// file wins.
#[test]
fn vehicle_flag_is_the_set_of_the_segments_without_their_own() {
    let laden = temp("flag_laden.toml", "m_T = 30000.0\nm_S = 25000.0\n");
    temp("flag_own.toml", "m_T = 12000.0\n");
    let free = temp("flag_free.toml", &flag_mission(""));
    temp("flag_named.toml", &flag_mission("flag_laden.toml"));
    let dir = free.parent().unwrap();
    let (code, by_flag, err_flag) =
        mission_in(dir, &["flag_free.toml", "--csv", "--vehicle", "flag_laden.toml"]);
    assert_eq!(code, 0, "{err_flag}");
    let (code, by_file, err_file) = mission_in(dir, &["flag_named.toml", "--csv"]);
    assert_eq!(code, 0, "{err_file}");
    // The vehicle column names the file as typed: relative here, as the segments name it.
    assert_eq!(by_flag, by_file);
    assert_eq!(err_flag, err_file, "the life DEL and the rig hours");
    let rows = csv_rows(&by_flag, SEGMENT_HEADER);
    let vehicles: Vec<&str> = rows.iter().map(|r| r[3].as_str()).collect();
    assert_eq!(vehicles, ["flag_laden.toml", "flag_laden.toml", "flag_own.toml"]);
    // The flag changes the segments without a vehicle, not the one with its own.
    let (code, plain, err) = mission_in(dir, &["flag_free.toml", "--csv"]);
    assert_eq!(code, 0, "{err}");
    let plain = csv_rows(&plain, SEGMENT_HEADER);
    assert_eq!(plain[0][3], "corrected");
    for i in 0..2 {
        let (a, b): (f64, f64) = (rows[i][5].parse().unwrap(), plain[i][5].parse().unwrap());
        assert!((a / b - 1.0).abs() > 1e-3, "segment {}: {a} vs {b}", i + 1);
    }
    assert_eq!(rows[2][5], plain[2][5], "segment 3 keeps its own vehicle");
    // An absolute path is shown as typed too, with the same numbers.
    let typed = laden.to_str().unwrap();
    let (code, out, err) = kingpin(&["mission", free.to_str().unwrap(), "--csv", "--vehicle", typed]);
    assert_eq!(code, 0, "{err}");
    let abs = csv_rows(&out, SEGMENT_HEADER);
    for (a, r) in abs.iter().zip(&rows) {
        assert_eq!(a[4..], r[4..]);
    }
    assert_eq!(abs[0][3], typed);
    assert_eq!(abs[2][3], "flag_own.toml");
    // --vehicle and --preset exclude each other, as in the other commands.
    let (code, _, err) = kingpin(&[
        "mission",
        free.to_str().unwrap(),
        "--vehicle",
        typed,
        "--preset",
        "corrected",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--preset") && err.contains("--vehicle"), "{err}");
}

/// --preset paper-as-printed is a vehicle file that sets only that preset, written into every
/// segment without a vehicle; the column names the preset. --preset corrected is the default.
#[test]
fn preset_flag_is_a_vehicle_file_of_that_preset() {
    temp("flag_own.toml", "m_T = 12000.0\n");
    temp("flag_paper.toml", "base = \"paper-as-printed\"\n");
    let free = temp("preset_free.toml", &flag_mission(""));
    let named = temp("preset_named.toml", &flag_mission("flag_paper.toml"));
    let free = free.to_str().unwrap();
    let (code, by_flag, err) = kingpin(&["mission", free, "--csv", "--preset", "paper-as-printed"]);
    assert_eq!(code, 0, "{err}");
    let (code, by_file, err) = kingpin(&["mission", named.to_str().unwrap(), "--csv"]);
    assert_eq!(code, 0, "{err}");
    let (flag_rows, file_rows) = (
        csv_rows(&by_flag, SEGMENT_HEADER),
        csv_rows(&by_file, SEGMENT_HEADER),
    );
    for (a, b) in flag_rows.iter().zip(&file_rows) {
        assert_eq!(a[..3], b[..3]);
        assert_eq!(a[4..], b[4..], "hours, DEL_dirlik, damage_share");
    }
    let vehicles: Vec<&str> = flag_rows.iter().map(|r| r[3].as_str()).collect();
    assert_eq!(
        vehicles,
        ["paper-as-printed", "paper-as-printed", "flag_own.toml"]
    );
    // The printed k_14..k_16 change the damage of the segments without a vehicle.
    let (code, plain, err) = kingpin(&["mission", free, "--csv"]);
    assert_eq!(code, 0, "{err}");
    assert_ne!(csv_rows(&plain, SEGMENT_HEADER)[0][5], flag_rows[0][5]);
    let (code, corrected, err) = kingpin(&["mission", free, "--csv", "--preset", "corrected"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(corrected, plain, "--preset corrected is the default");
}

/// A bad --vehicle file is named with the flag and its file:line; an undamped set is refused
/// by the stability rule naming --vehicle, before the mission runs.
#[test]
fn a_bad_or_unstable_vehicle_flag_is_refused_naming_it() {
    let mission = temp("bad_flag_mission.toml", &flag_mission(""));
    temp("flag_own.toml", "m_T = 12000.0\n");
    let bad = temp("flag_bad.toml", "# a vehicle\nm_S = \"heavy\"\n");
    let (code, out, err) = kingpin(&[
        "mission",
        mission.to_str().unwrap(),
        "--vehicle",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty(), "{out}");
    let want = format!("kingpin mission: --vehicle: {}:2:", bad.display());
    assert!(err.starts_with(&want) && err.lines().count() == 1, "{err}");
    let dampers: String = [
        "c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_11", "c_12", "c_13", "c_14", "c_15", "c_16",
    ]
    .iter()
    .map(|c| format!("{c} = 0.0\n"))
    .collect();
    let undamped = temp("flag_undamped.toml", &dampers);
    let summary = mission.with_file_name("flag_undamped_summary.csv");
    let (code, out, err) = kingpin(&[
        "mission",
        mission.to_str().unwrap(),
        "--vehicle",
        undamped.to_str().unwrap(),
        "--summary-csv",
        summary.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty(), "{out}");
    let want = format!(
        "kingpin mission: --vehicle: {}: the model is unstable (poles with Re >= 0",
        undamped.display()
    );
    assert!(err.starts_with(&want) && err.lines().count() == 1, "{err}");
    assert!(!summary.exists(), "wrote {}", summary.display());
}
