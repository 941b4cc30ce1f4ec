//! `kingpin realize`: the drive file's format, its agreement with the library and the spectral
//! σ, the refinement of df for long files, and the errors.
#![allow(non_snake_case)]

use crate::cli_support;
use crate::close_support::assert_close_abs;
use cli_support::{run, run_ok, run_refused};
use kingpin::realize::{GeneratedRoad, RealizeOptions};
use kingpin::sim::RoadSignal;
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-realize-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The columns of a drive file, after checking its header.
fn read_csv(path: &PathBuf) -> Vec<[f64; 4]> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,zeta_1,F,F_total"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect()
}

/// `kingpin realize` with the flags of `line` to the file `name`: its rows.
fn realize(line: &str, name: &str) -> Vec<[f64; 4]> {
    let path = temp(name);
    let (out, _) = run_ok(&format!("realize {line} -o"), &[&path]);
    assert!(out.contains("rows"), "{out}");
    read_csv(&path)
}

fn rms(x: impl Iterator<Item = f64>) -> f64 {
    let (mut s, mut n) = (0.0, 0.0);
    for v in x {
        s += v * v;
        n += 1.0;
    }
    (s / n).sqrt()
}

#[test]
fn drive_file_is_the_libraries_realization_with_the_spectral_sigma() {
    let rows = realize("--road C --speed 20 --seed 7", "default.csv");
    // Default: one period of 51.25 s at 1 ms, rows t_j = j·dt < 51.25 s.
    assert_eq!(rows.len(), 51250);
    for (j, r) in rows.iter().enumerate() {
        assert_close_abs(format_args!("row {j}: t = {}", r[0]), r[0], j as f64 * 1e-3, 1e-9);
    }
    // F_total − F is the static load that `kingpin analyze` prints; σ of F is its σ_F.
    let (table, _) = run_ok("analyze --road C --speeds 20 --csv", &[]);
    let cols: Vec<f64> = table
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    let (sigma_F, F_stat) = (cols[1], cols[3]);
    for r in &rows {
        assert_close_abs(format_args!("{r:?}"), r[3] - r[2], F_stat, 1e-4 * F_stat);
    }
    let sigma = rms(rows.iter().map(|r| r[2]));
    println!("drive file sigma_F = {sigma:.2} N, spectral sigma_F = {sigma_F:.2} N");
    assert_close_abs(
        "sigma of F against the spectral sigma_F",
        sigma / sigma_F,
        1.0,
        0.01,
    );
    // ζ_1 is the library's generated road of the same seed (to the 10 digits of the file).
    let p = crate::case_support::on_road("C", 20.0);
    let road = GeneratedRoad::new(
        &p,
        &RealizeOptions {
            seed: 7,
            ..Default::default()
        },
    )
    .unwrap();
    let sigma_z = rms(rows.iter().map(|r| r[1]));
    for r in rows.iter().step_by(997) {
        assert_close_abs(
            format_args!("t = {}", r[0]),
            road.sample(0, r[0]).0,
            r[1],
            1e-8 * sigma_z,
        );
    }
}

#[test]
fn a_duration_beyond_the_period_refines_df_so_the_load_does_not_repeat() {
    let args = "--road D --speed 15 --seed 3 --dt 0.004";
    let short = realize(&format!("{args} --duration 20"), "short.csv");
    let one = realize(args, "one.csv");
    let two = realize(&format!("{args} --duration 102.5"), "two.csv");
    assert_eq!((short.len(), one.len(), two.len()), (5000, 12813, 25625));
    // A shorter file is the beginning of the same period (same lines, same df).
    for (a, b) in short.iter().zip(&one) {
        assert_eq!(a, b);
    }
    // 102.5 s > 1/df: df = 1/102.5 Hz, so the second 51.25 s are not a copy of the first.
    let sigma = rms(two.iter().map(|r| r[2]));
    let half = 12812; // 51.248 s / 4 ms + 1 rows: row j and row j + half are 51.25 s apart
    let max_diff = (0..half)
        .map(|j| (two[j][2] - two[j + half][2]).abs())
        .fold(0.0, f64::max);
    assert!(
        max_diff > sigma,
        "max |F(t) - F(t + 51.25)| = {max_diff}, sigma {sigma}"
    );
    // ...and the whole file is one period of the refined spacing, with the spectral σ.
    let sigma_one = rms(one.iter().map(|r| r[2]));
    assert_close_abs(
        format_args!("{sigma} vs {sigma_one}"),
        sigma / sigma_one,
        1.0,
        0.01,
    );
}

#[test]
fn long_runs_report_progress_on_stderr() {
    let path = temp("long.csv");
    let (_, err) = run_ok(
        "realize --road B --speed 10 --seed 1 --duration 1100 -o",
        &[&path],
    );
    // Not a terminal: one line per 10 %, counted in the file's rows, no carriage return.
    assert!(!err.contains('\r'), "{err:?}");
    let progress: Vec<&str> = err.lines().filter(|l| l.contains(" % (")).collect();
    assert_eq!(progress.len(), 10, "{err}");
    assert_eq!(
        progress[9],
        "kingpin realize: 100 % (1 100 000 of 1 100 000 rows)"
    );
    let text = std::fs::read_to_string(&path).unwrap();
    assert_eq!(text.lines().count(), 1_100_001);
}

#[test]
fn bad_values_are_named_and_leave_no_file() {
    let path = temp("bad.csv");
    let cases = [
        ("--dt 0", "--dt"),
        ("--dt -1", "--dt"),
        ("--dt nan", "--dt"),
        ("--dt 0.1", "--dt"),
        ("--dt abc", "--dt"),
        ("--duration 0", "--duration"),
        ("--duration inf", "--duration"),
        ("--df 0", "--df"),
        ("--df 50", "--df"),
        ("--df 1e-9", "--df"),
        ("--f-max -2", "--f-max"),
        ("--amplitudes uniform", "--amplitudes"),
        ("--preset nope", "--preset"),
        ("--seed -3", "--seed"),
        ("--bogus 1", "--bogus"),
        ("--speed 1e9", "--speed"),
    ];
    for (extra, flag) in cases {
        run_refused(
            &format!("realize --road C --speed 20 --seed 7 {extra} -o"),
            &[&path],
            &[flag],
        );
        assert!(!path.exists(), "{extra:?} left a file");
    }
    for (line, what) in [
        ("realize --speed 20 --seed 1 -o", "--road"),
        ("realize --road X --speed 20 --seed 1 -o", "--road"),
        ("realize --road C --seed 1 -o", "--speed"),
        ("realize --road C --speed 0 --seed 1 -o", "--speed"),
    ] {
        run_refused(line, &[&path], &[what]);
    }
    run_refused("realize --road C --speed 20 --seed 1", &[], &["-o"]);
}

/// `kingpin realize` of road C at 20 m/s, seed 1, to `path`.
fn realize_c20_to(path: &std::path::Path) -> (i32, String, String) {
    run("realize --road C --speed 20 --seed 1 -o", &[&path])
}

#[test]
fn a_failed_write_keeps_an_earlier_file_and_names_the_path() {
    let path = temp("kept.csv");
    std::fs::write(&path, "earlier contents\n").unwrap();
    // The temporary file of the write cannot be created: a directory is in its place.
    let blocker = PathBuf::from(format!("{}.partial", path.display()));
    std::fs::create_dir_all(&blocker).unwrap();
    let (code, _, err) = realize_c20_to(&path);
    assert_eq!(code, 2);
    assert!(err.contains("cannot write") && err.contains("kept.csv"), "{err}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "earlier contents\n");
    let missing = temp("no-such-dir").join("x.csv");
    let (code, _, err) = realize_c20_to(&missing);
    assert_eq!(code, 2);
    assert!(err.contains("x.csv"), "{err}");
}

/// RPC III output: chosen by the extension or --format, read back by the library's reader with
/// the channels, units and DELTA_T of docs/rpc3.md, and its F equal to the CSV's within half a
/// quantization step (the CSV prints 10 significant digits).
#[test]
fn rpc3_output_by_extension_or_format_flag() {
    use kingpin::io::rpc3;
    let road = "--road C --speed 20 --seed 7 --duration 4";
    let csv = realize(road, "rpc.csv");
    for (name, extra, time_type, data_type) in [
        ("rpc.rsp", "", "RESPONSE", "SHORT_INTEGER"),
        ("rpc.drv", "--rpc-float", "DRIVE", "FLOATING_POINT"),
        ("rpc.bin", "--format rpc3", "RESPONSE", "SHORT_INTEGER"),
    ] {
        let path = temp(name);
        let (out, _) = run_ok(&format!("realize {road} {extra} -o"), &[&path]);
        assert!(out.contains("RPC III"), "{out}");
        let f = rpc3::read_file(&path).unwrap();
        assert_eq!(f.get("TIME_TYPE"), Some(time_type), "{name}");
        assert_eq!(f.data_type.keyword(), data_type, "{name}");
        assert_eq!(f.delta_t, 0.001);
        let names: Vec<(&str, &str)> = f.channels.iter().map(|c| (&*c.name, &*c.units)).collect();
        assert_eq!(
            names,
            [
                ("zeta_1", "m"),
                ("zeta_2", "m"),
                ("zeta_3", "m"),
                ("zeta_4", "m"),
                ("zeta_5", "m"),
                ("zeta_6", "m"),
                ("F", "N"),
                ("F_total", "N")
            ]
        );
        let F = &f.channel("F").unwrap();
        assert_eq!(F.values.len(), csv.len());
        let half_step = 0.5 * F.scale;
        for (row, got) in csv.iter().zip(&F.values) {
            let tol = if data_type == "SHORT_INTEGER" {
                half_step * (1.0 + 1e-9)
            } else {
                row[2].abs() * 2f64.powi(-23)
            } + 1e-9 * row[2].abs();
            assert_close_abs(format_args!("{name}: {got} vs {}", row[2]), *got, row[2], tol);
        }
    }
    // --format csv wins over the extension.
    let path = temp("forced.rsp");
    run_ok(&format!("realize {road} --format csv -o"), &[&path]);
    assert_eq!(read_csv(&path).len(), csv.len());
}

#[test]
fn rpc3_bad_combinations_and_unwritable_places_are_refused_and_write_nothing() {
    let road = "--road C --speed 20 --seed 7 --duration 1";
    let dir = temp("unwritable-does-not-exist");
    let cases = [
        ("--rpc-float", "--rpc-float", temp("float.csv")),
        ("--format xyz", "--format", temp("xyz.rsp")),
        ("", "cannot write", dir.join("drive.rsp")),
        ("", "cannot write", dir.join("drive.csv")),
    ];
    for (extra, needle, path) in cases {
        run_refused(&format!("realize {road} {extra} -o"), &[&path], &[needle]);
        let p = path.display();
        assert!(!path.exists(), "{p} was written");
        assert!(
            !PathBuf::from(format!("{p}.partial")).exists(),
            "{p}.partial was left"
        );
    }
}
