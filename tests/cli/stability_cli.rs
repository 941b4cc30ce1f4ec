//! The stability rule through the binary: a vehicle whose model has a pole with Re >= 0 (every
//! c_i = 0) is refused by every command that computes a response, with exit status 2, the
//! rule's message (the modes, the parameters changed from the base preset) and nothing written.
//! `frequencies` (eqs. 71-73: M and K only), `params` (the set itself) and `road` (the road
//! only) run, the first two with a note. A lightly damped set runs.
use crate::cli_support::{kingpin, run_ok, run_refused};
use std::ffi::OsStr;
use std::path::{Path, PathBuf};

/// The rule's message for the undamped corrected set: the paper's eq. (74) frequencies.
const UNDAMPED: &str = "the model is unstable (poles with Re >= 0: the 1.28, 1.62, 1.95, 11.01, \
     11.02, 11.04, 11.04, 11.05, 12.29 Hz modes are undamped, damping ratio < 1e-9); changed from \
     the corrected preset: c_1, c_2, c_3, c_4, c_5, c_6, c_11, c_12, c_13, c_14, c_15, c_16";

const DAMPERS: [&str; 12] = [
    "c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_11", "c_12", "c_13", "c_14", "c_15", "c_16",
];

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("kingpin-stability-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn vehicle(dir: &Path, name: &str, zero: &[&str]) -> String {
    let text: String = zero.iter().map(|c| format!("{c} = 0.0\n")).collect();
    let path = dir.join(name);
    std::fs::write(&path, format!("base = \"corrected\"\n{text}")).unwrap();
    path.to_str().unwrap().to_string()
}

/// A 200 m measured profile (x,z) for `drive` and `road`.
fn profile(dir: &Path) -> String {
    let mut s = String::from("x,z\n");
    for i in 0..8001 {
        let x = i as f64 * 0.025;
        s.push_str(&format!(
            "{x:?},{:?}\n",
            0.005 * (0.7 * x).sin() + 0.002 * (5.3 * x).sin()
        ));
    }
    let path = dir.join("profile.csv");
    std::fs::write(&path, s).unwrap();
    path.to_str().unwrap().to_string()
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn every_command_that_computes_a_response_refuses_an_undamped_vehicle_and_writes_nothing() {
    let d = dir("refused");
    let v = vehicle(&d, "undamped.toml", &DAMPERS);
    let p = profile(&d);
    std::fs::write(
        d.join("mission.toml"),
        "life_km = 1000\n[[segment]]\nroad = \"C\"\nspeed = 20\nshare = 1.0\nvehicle = \"undamped.toml\"\n",
    )
    .unwrap();
    let before = files_in(&d);
    let out = |name: &str| d.join(name).to_str().unwrap().to_string();
    let run_c = "--road C --speed 20 --seed 1";
    let drive = |file: &str| vec![p.clone(), "--speed".into(), "20".into(), "-o".into(), out(file)];
    let cases: Vec<(String, Vec<String>)> = vec![
        ("analyze".into(), vec![]),
        ("spectra --road C --speed 20 --csv".into(), vec![]),
        ("extremes".into(), vec![]),
        ("fatigue".into(), vec![]),
        (format!("realize {run_c} -o"), vec![out("r.csv")]),
        (format!("realize {run_c} -o"), vec![out("r.rsp")]),
        (format!("simulate {run_c} --duration 1 -o"), vec![out("s.csv")]),
        ("drive --profile".into(), drive("d.csv")),
        ("drive --profile".into(), drive("d.rsp")),
        ("plot --out".into(), vec![out("figures")]),
    ];
    let mission = vec![out("mission.toml"), "--summary-csv".into(), out("summary.csv")];
    let with_vehicle = cases.into_iter().map(|(line, mut tail)| {
        tail.extend(["--vehicle".into(), v.clone()]);
        (line, tail)
    });
    for (line, tail) in with_vehicle.chain([("mission".into(), mission)]) {
        let tail: Vec<&dyn AsRef<OsStr>> = tail.iter().map(|a| a as &dyn AsRef<OsStr>).collect();
        let (stdout, stderr) = run_refused(&line, &tail, &[UNDAMPED, "undamped.toml: "]);
        assert!(stdout.is_empty(), "{line}: {stdout}");
        assert_eq!(stderr.lines().count(), 1, "{line}: {stderr}");
        assert_eq!(files_in(&d), before, "{line} wrote a file");
    }
}

#[test]
fn frequencies_params_and_road_run_and_the_first_two_say_why() {
    let d = dir("notes");
    let v = vehicle(&d, "undamped.toml", &DAMPERS);
    // The undamped natural frequencies are those of M and K: the corrected set's.
    let (code, out, err) = kingpin(&["frequencies", "--vehicle", &v]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, kingpin(&["frequencies"]).1);
    assert!(err.contains("note: ") && err.contains(UNDAMPED), "{err}");
    let ssv = d.join("undamped.ssv");
    let (code, _, err) = kingpin(&["params", "--vehicle", &v, "--ssv", ssv.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(ssv.exists());
    assert!(
        err.contains(UNDAMPED) && err.contains("the FMU refuses this set"),
        "{err}"
    );
    let p = profile(&d);
    let (code, _, err) = kingpin(&["road", "--profile", &p, "--vehicle", &v]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_lightly_damped_vehicle_runs() {
    let d = dir("light");
    // Only the tire dampers off: every mode keeps its suspension damping (ratio 0.31).
    let v = vehicle(&d, "tires.toml", &DAMPERS[6..]);
    let out = d.join("r.csv");
    for (line, tail) in [
        ("analyze --vehicle", vec![&v as &dyn AsRef<OsStr>]),
        (
            "realize --road C --speed 20 --seed 1 --duration 2 -o",
            vec![&out, &"--vehicle", &v],
        ),
    ] {
        let (_, err) = run_ok(line, &tail);
        assert!(!err.contains("unstable"), "{err}");
    }
    assert!(out.exists());
}
