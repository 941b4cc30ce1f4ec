//! The `kingpin` command line: output formats, defaults and error reporting.
use crate::cli_support;
use crate::close_support::{assert_close, assert_close_abs};
use cli_support::{analyze_sigma_f, kingpin, run_ok};

#[test]
fn frequencies_csv() {
    let (code, out, _) = kingpin(&["frequencies", "--csv"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "mode,f_hz");
    assert_eq!(lines.len(), 10);
    let f1: f64 = lines[1].split(',').nth(1).unwrap().parse().unwrap();
    assert_close_abs("first natural frequency [Hz]", f1, 1.28, 0.005);
}

#[test]
fn analyze_defaults_to_the_papers_roads_and_speeds() {
    let (code, out, _) = kingpin(&["analyze", "--csv"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "road,v,sigma_F,three_sigma_F,F_stat,F_max,F_min");
    assert_eq!(lines.len(), 16);
    let keys: Vec<String> = lines[1..]
        .iter()
        .map(|l| l.split(',').take(2).collect::<Vec<_>>().join(","))
        .collect();
    let expect: Vec<String> = ["B", "C", "D"]
        .iter()
        .flat_map(|r| [5, 10, 15, 20, 25].map(|v| format!("{r},{v}")))
        .collect();
    assert_eq!(keys, expect);
    for l in &lines[1..] {
        let x: Vec<f64> = l.split(',').skip(2).map(|s| s.parse().unwrap()).collect();
        let [sigma, three, stat, max, min] = x[..] else {
            panic!()
        };
        assert_close_abs("3 sigma_F", three, 3.0 * sigma, 1e-5);
        assert_close_abs("F_max - F_stat", max - stat, three, 1e-5);
        assert_close_abs("F_stat - F_min", stat - min, three, 1e-5);
    }
}

#[test]
fn analyze_with_preset_changes_the_result() {
    let (_, a, _) = kingpin(&["analyze", "--road", "C", "--speeds", "20", "--csv"]);
    let (b, _) = run_ok(
        "analyze --road C --speeds 20 --preset paper-as-printed --csv",
        &[],
    );
    assert_ne!(a.lines().nth(1), b.lines().nth(1));
}

#[test]
fn spectra_csv_has_the_figure_series() {
    let (code, out, _) = kingpin(&["spectra", "--road", "C", "--speed", "20", "--csv"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "omega,S_df,H_F_abs,S_F");
    assert_eq!(lines.len(), 20002);
    let last: Vec<f64> = lines[20001].split(',').map(|s| s.parse().unwrap()).collect();
    assert_close_abs(
        "last omega = 2π 20 Hz",
        last[0],
        2.0 * std::f64::consts::PI * 20.0,
        1e-6,
    );
}

#[test]
fn bad_arguments_fail_with_a_message_naming_them() {
    for (args, needle) in [
        (vec!["analyze", "--road", "Q"], "--road"),
        (vec!["analyze", "--speeds", "5,-3"], "--speeds"),
        (vec!["analyze", "--speeds", "nan"], "--speeds"),
        (vec!["analyze", "--preset", "nope"], "--preset"),
        (vec!["analyze", "--points", "2"], "--points"),
        (vec!["analyze", "--f-max", "0"], "--f-max"),
        (vec!["analyze", "--bogus"], "--bogus"),
        (vec!["spectra", "--road", "C", "--csv"], "--speed"),
        (vec!["frobnicate"], "frobnicate"),
        (vec![], "a command is required"),
    ] {
        let (code, out, err) = kingpin(&args);
        assert_ne!(code, 0, "{args:?} succeeded");
        assert!(out.is_empty(), "{args:?} printed to stdout");
        assert!(err.contains(needle), "{args:?}: stderr {err:?} lacks {needle:?}");
    }
}

#[test]
fn extremes_csv_and_duration_errors() {
    let (out, _) = run_ok("extremes --road C --speeds 20,25 --duration 3600 --csv", &[]);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines[0],
        "road,v,sigma_F,nu_0,nu_p,alpha_2,upcrossings_3sigma_per_h,duration,expected_max_F,max_F_1pct,F_total_max,F_total_min"
    );
    assert_eq!(lines.len(), 3);
    let row: Vec<f64> = lines[1].split(',').skip(1).map(|x| x.parse().unwrap()).collect();
    // sigma_F is the analyze value; the largest value of an hour lies well above 3 sigma_F.
    let (a, _) = run_ok("analyze --road C --speeds 20 --csv", &[]);
    let sigma: f64 = analyze_sigma_f(&a);
    assert_close("sigma_F", row[1], sigma, 1e-6, 0.0);
    assert!(row[7] > 4.0 * sigma && row[8] > row[7], "{row:?}");
    for (d, needle) in [
        ("0", "--duration"),
        ("-5", "--duration"),
        ("nan", "--duration"),
        ("0.05", "up-crossings"),
    ] {
        let (code, _, err) = kingpin(&["extremes", "--road", "C", "--speeds", "20", "--duration", d]);
        assert_eq!(code, 2, "{d}");
        assert!(err.contains(needle) && err.contains("--duration"), "{d}: {err}");
    }
}
