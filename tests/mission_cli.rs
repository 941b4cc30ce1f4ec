//! `kingpin mission`: damage adds over segments (Miner), one segment reproduces `kingpin
//! fatigue`, the rig hours are the life damage over the rig segment's damage rate, and bad files
//! are refused by name with exit status 2.
use std::path::PathBuf;
mod cli_support;
mod road_support;
use cli_support::kingpin;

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
