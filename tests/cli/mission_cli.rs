//! `kingpin mission`: damage adds over segments (Miner), one segment reproduces `kingpin
//! fatigue`, the rig hours are the life damage over the rig segment's damage rate, and bad files
//! are refused by name with exit status 2.
use crate::cli_support;
use crate::road_support;
use cli_support::kingpin;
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
    let (code, out, err) = kingpin(&[
        "mission",
        path.to_str().unwrap(),
        "--csv",
        "--summary-csv",
        summary.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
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
        assert!((share - s / total).abs() < 1e-12, "{share} vs {}", s / total);
    }
    let shares: f64 = rows.iter().map(|r| r[6].parse::<f64>().unwrap()).sum();
    assert!((shares - 1.0).abs() < 1e-12);
    let text = std::fs::read_to_string(&summary).unwrap();
    let s = &csv_rows(&text, "life_km,DEL_life,rig_segment,rig_hours")[0];
    let del_life: f64 = s[1].parse().unwrap();
    assert!((del_life / (total / n_ref).powf(1.0 / k) - 1.0).abs() < 1e-12);
    assert_eq!(s[2], "2");
    let rig_hours: f64 = s[3].parse().unwrap();
    let h2 = 0.2 * 1e6 / (3.6 * 20.0);
    let want = total / (1.2f64.powf(k) * sums[1] / h2);
    assert!((rig_hours / want - 1.0).abs() < 1e-12, "{rig_hours} vs {want}");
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
    let (code, out, err) = kingpin(&["mission", path.to_str().unwrap(), "--csv", "--k", "8"]);
    assert_eq!(code, 0, "{err}");
    let row = &csv_rows(&out, "segment,road,v,vehicle,hours,DEL_dirlik,damage_share")[0];
    assert_eq!(row[4], "1000"); // 72 000 km at 72 km/h
    let (_, f, _) = kingpin(&[
        "fatigue",
        "--road",
        "C",
        "--speeds",
        "20",
        "--duration",
        "3600000",
        "--k",
        "8",
        "--csv",
    ]);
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
    let (code, _, err) = kingpin(&["mission", p.to_str().unwrap(), "--k", "0"]);
    assert_eq!(code, 2);
    assert!(err.contains("--k"), "{err}");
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
    let (code, out, err) = kingpin(&["mission", path.to_str().unwrap(), "--csv"]);
    assert_eq!(code, 0, "{err}");
    let row = &csv_rows(&out, "segment,road,v,vehicle,hours,DEL_dirlik,damage_share")[0];
    assert_eq!(row[1], "profile(mission_profile.csv)");
    assert_eq!(row[4], "500");
    let (code, f, err) = kingpin(&[
        "fatigue",
        "--profile",
        profile.to_str().unwrap(),
        "--speeds",
        "20",
        "--duration",
        "1800000",
        "--csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let f = &csv_rows(&f, "road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb")[0];
    assert_eq!(row[5], f[7]);
}

/// The rainflow DEL of a segment over its hours from a series of `seconds`, computed here
/// from `kingpin rainflow`'s stderr summary (Σ n·ΔF^k = N_ref·DEL^k of the series).
fn rainflow_del_over(file: &std::path::Path, seconds: f64, hours: f64, k: f64) -> f64 {
    let (code, _, err) = kingpin(&[
        "rainflow",
        file.to_str().unwrap(),
        "--column",
        "F",
        "--k",
        &k.to_string(),
    ]);
    assert_eq!(code, 0, "{err}");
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
    let (code, out, err) = kingpin(&[
        "mission",
        path.to_str().unwrap(),
        "--csv",
        "--time-domain",
        "--td-duration",
        "900",
        "--seed",
        "40",
        "--summary-csv",
        summary.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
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
        assert!(
            (got / expected - 1.0).abs() < 1e-8,
            "segment {}: mission {got} against realize + rainflow {expected}",
            n + 1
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
        assert!((num(r, 8) - s / life).abs() < 1e-12);
    }
    let text = std::fs::read_to_string(&summary).unwrap();
    let srow = &csv_rows(
        &text,
        "life_km,DEL_life,rig_segment,rig_hours,DEL_life_rainflow,rig_hours_rainflow",
    )[0];
    let del_life: f64 = srow[4].parse().unwrap();
    assert!(((1e6 * del_life.powf(k)) / life - 1.0).abs() < 1e-12);
    // The rig replays segment 2 scaled by 1.1: hours = life damage / its damage rate.
    let rate = 1.1f64.powf(k) * sums[1] / num(&rows[1], 4);
    let rig: f64 = srow[5].parse().unwrap();
    assert!(
        (rig / (life / rate) - 1.0).abs() < 1e-12,
        "{rig} against {}",
        life / rate
    );
}

/// A measured profile's time-domain column is the profile driven at 1 kHz (`kingpin drive`),
/// counted by `kingpin rainflow` and scaled to the segment's hours.
#[test]
fn time_domain_of_a_profile_segment_is_its_drive() {
    let z = road_support::synthesize(16e-6, 2.0, 1 << 13, 0.05, 6);
    let profile = road_support::write_profile("td_profile.csv", &z, 0.05);
    let path = temp(
        "td_profile_mission.toml",
        &format!(
            "life_km = 36000\n[[segment]]\nprofile = {:?}\nspeed = 20\nshare = 1\n",
            profile.to_str().unwrap()
        ),
    );
    let (code, out, err) = kingpin(&[
        "mission",
        path.to_str().unwrap(),
        "--csv",
        "--time-domain",
        "--k",
        "3",
    ]);
    assert_eq!(code, 0, "{err}");
    let row = &csv_rows(&out, TD_COLUMNS)[0];
    let drive = std::env::temp_dir().join(format!("kingpin-td-drive-{}.csv", std::process::id()));
    let (code, _, err) = kingpin(&[
        "drive",
        "--profile",
        profile.to_str().unwrap(),
        "--speed",
        "20",
        "--dt",
        "0.001",
        "-o",
        drive.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let rows = std::fs::read_to_string(&drive).unwrap().lines().count() - 1;
    let seconds: f64 = row[9].parse().unwrap();
    assert!(
        (seconds - rows as f64 * 0.001).abs() < 1e-9,
        "{seconds} s against {rows} rows"
    );
    let expected = rainflow_del_over(&drive, seconds, 500.0, 3.0);
    let got: f64 = row[7].parse().unwrap();
    // drive writes every value in full (shortest round-trip) precision.
    assert!((got / expected - 1.0).abs() < 1e-12, "{got} against {expected}");
}

#[test]
fn time_domain_options_are_checked_by_name() {
    let p = temp(
        "td_bad.toml",
        "life_km = 1000\n[[segment]]\nroad = \"C\"\nspeed = 20\nshare = 1\n",
    );
    for flag in ["--td-duration", "--td-hours"] {
        let (code, _, err) = kingpin(&["mission", p.to_str().unwrap(), "--time-domain", flag, "0"]);
        assert_eq!(code, 2);
        assert!(err.starts_with(&format!("kingpin mission: {flag}: 0 ")), "{err}");
    }
    let (code, _, err) = kingpin(&["mission", p.to_str().unwrap(), "--td-hours", "1"]);
    assert_eq!(code, 2);
    assert!(err.contains("--time-domain"), "{err}");
}
