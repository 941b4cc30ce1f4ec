//! The clap front end: `--flag=value` and `--flag value` are the same, and every error (clap's
//! usage errors and our own validation) goes to stderr, names the flag, and exits with 2.
use crate::cli_support;
use cli_support::{kingpin, run_ok, run_refused};

/// Runs `args` in both spellings: `--flag value` as given, and `--flag=value` for every flag
/// followed by a value.
fn both_spellings(args: &[&str]) -> (String, String) {
    let (code, spaced, err) = kingpin(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    let mut joined = Vec::new();
    let mut i = 0;
    while i < args.len() {
        let a = args[i];
        if a.starts_with("--") && i + 1 < args.len() && !args[i + 1].starts_with("--") {
            joined.push(format!("{a}={}", args[i + 1]));
            i += 2;
        } else {
            joined.push(a.to_string());
            i += 1;
        }
    }
    assert_ne!(joined.len(), args.len(), "{args:?} has no valued flag");
    let refs: Vec<&str> = joined.iter().map(String::as_str).collect();
    let (code, equals, err) = kingpin(&refs);
    assert_eq!(code, 0, "{refs:?}: {err}");
    (spaced, equals)
}

#[test]
fn flag_equals_value_is_flag_space_value() {
    for line in [
        "frequencies --preset paper-as-printed --csv",
        "analyze --road B,D --speeds 7.5,30 --f-max 15 --points 4001 --csv",
        "spectra --road C --speed 20 --points 101 --csv",
        "extremes --road C --speeds 20 --duration 600 --csv",
    ] {
        let args: Vec<&str> = line.split_whitespace().collect();
        let (spaced, equals) = both_spellings(&args);
        assert!(spaced.lines().count() > 1, "{args:?}: {spaced}");
        assert_eq!(spaced, equals, "{args:?}");
    }
}

#[test]
fn realize_takes_both_spellings_and_the_long_output_flag() {
    let dir = std::env::temp_dir().join(format!("kingpin-cli-parser-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (a, b) = (dir.join("a.csv"), dir.join("b.csv"));
    let common = "--road C --speed 20 --seed 9 --duration 2 --dt 0.01";
    run_ok(&format!("realize {common} -o"), &[&a]);
    let common: Vec<&str> = common.split_whitespace().collect();
    let out_flag = format!("--output={}", b.display());
    let joined: Vec<String> = common
        .chunks(2)
        .map(|p| format!("{}={}", p[0], p[1]))
        .chain([out_flag])
        .collect();
    let joined: Vec<&dyn AsRef<std::ffi::OsStr>> = joined.iter().map(|a| a as _).collect();
    run_ok("realize", &joined);
    let (ta, tb) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert_eq!(ta.len(), tb.len());
    assert!(ta == tb, "the two spellings wrote different files");
    assert_eq!(String::from_utf8(ta).unwrap().lines().count(), 201);
}

#[test]
fn every_error_exits_2_on_stderr_and_names_the_flag() {
    for (line, needle) in [
        // clap: unknown flag, missing value, bad value, missing required flag, bad command
        ("analyze --bogus", "--bogus"),
        ("analyze --road", "--road"),
        ("analyze --road=Q", "--road"),
        ("analyze --points=many", "--points"),
        ("analyze --f-max fast", "--f-max"),
        ("frequencies --csv=yes", "--csv"),
        ("spectra --road C --csv", "--speed"),
        ("spectra --road C --speed -20 --csv", "--speed"),
        ("spectra --road C,D --speed 20 --csv", "--road"),
        ("realize --road C --speed 20 --seed 1.5 -o x.csv", "--seed"),
        // 2^31: beyond the FMU's seed range (an FMI Integer), so beyond the CLI's.
        ("realize --road C --speed 20 --seed 2147483648 -o x.csv", "--seed"),
        (
            "realize --road C --speed 20 --seed 1 --amplitudes=uniform -o x.csv",
            "--amplitudes",
        ),
        ("extremes --duration soon", "--duration"),
        ("analyze --preset corrected --preset paper-as-printed", "--preset"),
        // our own validation after parsing
        ("analyze --points 2", "--points"),
        ("analyze --f-max -1", "--f-max"),
        ("extremes --duration=-5", "--duration"),
        ("extremes --f-max nan", "--f-max"),
    ] {
        let (out, _) = run_refused(line, &[], &[needle]);
        assert!(out.is_empty(), "{line} printed to stdout: {out}");
    }
}

#[test]
fn help_and_version_go_to_stdout_with_status_0() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["--version"],
        &["analyze", "--help"],
        &["help", "realize"],
    ] {
        let (code, out, err) = kingpin(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        assert!(err.is_empty() && !out.is_empty(), "{args:?}");
    }
    let (_, out, _) = kingpin(&["--version"]);
    assert_eq!(out, format!("kingpin {}\n", env!("CARGO_PKG_VERSION")));
}
