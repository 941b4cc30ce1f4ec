//! Vehicle files through the binary: `kingpin params` prints the complete set and loads back
//! bit for bit, every computing command takes `--vehicle`, a file sets only some keys on top of
//! its base, and every error exits with 2, names the file:line:column and the key, and writes
//! nothing.
#![allow(non_snake_case)]

use crate::cli_support;
use cli_support::{kingpin, run_ok, run_refused};
use kingpin::model::Params;
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-vehicle-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn write(name: &str, text: &str) -> PathBuf {
    let p = temp(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn ok(args: &[&str]) -> String {
    let (code, out, err) = kingpin(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    out
}

/// `key = value` pairs of a vehicle file, parsed by hand (not by the reader under test):
/// (table, key, value text).
fn pairs(toml: &str) -> Vec<(String, String, String)> {
    let mut table = String::new();
    let mut v = Vec::new();
    for line in toml.lines() {
        let line = line.split('#').next().unwrap().trim();
        if line.is_empty() {
            continue;
        }
        if let Some(t) = line.strip_prefix('[') {
            table = t.trim_end_matches(']').to_string();
            continue;
        }
        let (k, x) = line.split_once('=').unwrap();
        v.push((table.clone(), k.trim().to_string(), x.trim().to_string()));
    }
    v
}

const ROAD: [&str; 7] = ["S_d0", "Omega_0", "w", "L_min", "L_max", "l_op", "f_max"];

#[test]
fn params_prints_every_fmu_parameter_name_with_unit_and_meaning() {
    let out = ok(&["params"]);
    let p = pairs(&out);
    assert_eq!(p[0], ("".into(), "base".into(), "\"corrected\"".into()));
    let mut names: Vec<&str> = p[1..].iter().map(|(_, k, _)| k.as_str()).collect();
    // One key per parameter of the model (the FMU's names, Params::FIELDS) plus f_max.
    let mut want: Vec<&str> = Params::FIELDS.iter().map(|f| f.name).collect();
    want.push("f_max");
    names.sort_unstable();
    want.sort_unstable();
    assert_eq!(names, want);
    for (table, key, _) in &p[1..] {
        assert_eq!(
            table == "road",
            ROAD.contains(&key.as_str()),
            "{key} in [{table}]"
        );
    }
    // Each key's line carries its unit and meaning.
    for f in Params::FIELDS {
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("{} = ", f.name)))
            .unwrap();
        assert!(
            line.contains(&format!("[{}] {}", f.unit, f.description)),
            "{line}"
        );
    }
    // The values are those of the corrected set (k_14 = 2.5e6 N/m; the paper prints 250 000).
    let value = |key: &str| -> f64 { p.iter().find(|(_, k, _)| k == key).unwrap().2.parse().unwrap() };
    assert_eq!(value("k_14"), 2.5e6);
    assert_eq!(value("m_T"), 25035.0);
    assert_eq!(value("S_d0"), 16e-6);
    assert_eq!(value("f_max"), 20.0);
    let printed = ok(&["params", "--preset", "paper-as-printed"]);
    assert!(printed.contains("base = \"paper-as-printed\""));
    assert!(printed.contains("k_14 = 250000.0 "));
}

/// A deterministic stream of f64 bit patterns (SplitMix64).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// A positive double with a random mantissa, exponent within ±`span` decades of `x`.
    fn around(&mut self, x: f64, span: f64) -> f64 {
        let u = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        let y = x.abs().max(1e-3) * 10f64.powf(span * (2.0 * u - 1.0));
        // Random low mantissa bits, so that short decimal forms are rare.
        f64::from_bits(y.to_bits() ^ (self.next() & 0xF_FFFF_FFFF))
    }
}

#[test]
fn params_output_loads_back_bit_for_bit() {
    let mut rng = Rng(20261215);
    for round in 0..12 {
        // A complete file with random values, written by the test in its own format.
        let mut values: Vec<(String, f64)> = Vec::new();
        let mut top = String::from("base = \"paper-as-printed\"\n");
        let mut road = String::from("[road]\n");
        for f in Params::FIELDS {
            let x0 = (f.get)(&Params::default());
            let mut x = rng.around(x0, 2.0);
            if f.name == "L_4T" && round % 2 == 0 {
                x = -x;
            }
            if f.name == "L_max" {
                x = x.max(values.iter().find(|(k, _)| k == "L_min").unwrap().1 * 10.0);
            }
            let line = format!("{} = {x:e}\n", f.name);
            if ROAD.contains(&f.name) {
                road.push_str(&line);
            } else {
                top.push_str(&line);
            }
            values.push((f.name.to_string(), x));
        }
        let f_max = rng.around(20.0, 1.0);
        road.push_str(&format!("f_max = {f_max:e}\n"));
        values.push(("f_max".into(), f_max));
        let path = write("random.toml", &format!("{top}\n{road}"));
        let once = ok(&["params", "--vehicle", path.to_str().unwrap()]);
        for (key, x) in &values {
            let (_, _, text) = pairs(&once).into_iter().find(|(_, k, _)| k == key).unwrap();
            let y: f64 = text.parse().unwrap();
            assert_eq!(y.to_bits(), x.to_bits(), "{key}: wrote {x:e}, printed {text}");
        }
        // ...and the printed file reads back to itself.
        let again_path = write("again.toml", &once);
        assert_eq!(ok(&["params", "--vehicle", again_path.to_str().unwrap()]), once);
    }
}

#[test]
fn a_file_sets_some_keys_on_top_of_its_base() {
    // No keys: exactly the base preset, in every command's output.
    let paper = write("paper.toml", "base = \"paper-as-printed\"\n");
    let corrected_on_paper = write(
        "fixed.toml",
        "base = \"paper-as-printed\"\nk_14 = 2.5e6\nk_15 = 2500000\nk_16 = 2_500_000.0\n",
    );
    let empty = write("empty.toml", "# nothing\n");
    for (file, same_as) in [
        (&paper, &["--preset", "paper-as-printed"][..]),
        (&corrected_on_paper, &[][..]),
        (&empty, &[][..]),
    ] {
        for line in [
            "frequencies --csv",
            "analyze --road C --speeds 20 --csv",
            "extremes --road D --speeds 15 --csv",
            "spectra --road B --speed 10 --points 201 --csv",
        ] {
            let cmd: Vec<&str> = line.split_whitespace().collect();
            let mut a = cmd.clone();
            a.extend_from_slice(&["--vehicle", file.to_str().unwrap()]);
            let mut b = cmd.to_vec();
            b.extend_from_slice(same_as);
            assert_eq!(ok(&a), ok(&b), "{a:?} vs {b:?}");
        }
    }
    // One key changes the results of every computing command, and nothing else.
    let heavy = write("heavy.toml", "base = \"corrected\"\nm_T = 30000.0\n");
    let h = heavy.to_str().unwrap();
    for line in [
        "frequencies --csv",
        "analyze --road C --speeds 20 --csv",
        "extremes --road C --speeds 20 --csv",
        "spectra --road C --speed 20 --points 201 --csv",
    ] {
        let cmd: Vec<&str> = line.split_whitespace().collect();
        let mut a = cmd.clone();
        a.extend_from_slice(&["--vehicle", h]);
        let (x, y) = (ok(&a), ok(&cmd));
        assert_eq!(x.lines().next(), y.lines().next(), "header of {cmd:?}");
        assert_ne!(x, y, "{cmd:?} ignores --vehicle");
    }
    let printed = ok(&["params", "--vehicle", h]);
    let default = ok(&["params"]);
    let diff: Vec<_> = printed
        .lines()
        .zip(default.lines())
        .filter(|(a, b)| a != b)
        .collect();
    assert_eq!(diff.len(), 1, "{diff:?}");
    assert!(diff[0].0.starts_with("m_T = 30000.0 "), "{diff:?}");
    // realize: F_stat of the drive file is the heavier truck's (analyze's F_stat).
    let out = temp("heavy.csv");
    let (msg, _) = run_ok(
        "realize --road C --speed 20 --seed 1 --duration 1 --vehicle",
        &[&h, &"-o", &out],
    );
    let (row, _) = run_ok("analyze --road C --speeds 20 --csv --vehicle", &[&h]);
    let F_stat: f64 = row
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(4)
        .unwrap()
        .parse()
        .unwrap();
    assert!(F_stat > 100_000.0, "{F_stat}");
    assert!(
        msg.contains(&format!("F_stat = {F_stat:.1} N")),
        "{msg} vs {F_stat}"
    );
}

#[test]
fn road_f_max_of_the_file_is_the_default_of_f_max() {
    let f = write("band.toml", "[road]\nf_max = 12.0\n");
    let f = f.to_str().unwrap();
    let analyze_d15 =
        |tail: &[&dyn AsRef<std::ffi::OsStr>]| run_ok("analyze --road D --speeds 15 --csv", tail).0;
    assert_eq!(
        analyze_d15(&[&"--vehicle", &f]),
        analyze_d15(&[&"--f-max", &"12"])
    );
    // The flag wins over the file.
    assert_eq!(
        analyze_d15(&[&"--vehicle", &f, &"--f-max", &"20"]),
        analyze_d15(&[])
    );
}

#[test]
fn v_and_S_d0_of_a_file_are_named_when_a_flag_replaces_them() {
    let f = write("op.toml", "v = 25.0\n[road]\nS_d0 = 6.4e-5\n");
    let (out, err) = run_ok("analyze --road C --speeds 20 --csv --vehicle", &[&f]);
    assert_eq!(out, ok(&["analyze", "--road", "C", "--speeds", "20", "--csv"]));
    assert!(err.contains("v = 25.0") && err.contains("--speed"), "{err}");
    assert!(
        err.contains("road.S_d0 = 6.4e-5") && err.contains("--road"),
        "{err}"
    );
}

/// Runs `args` with `--vehicle FILE` (FILE holding `text`) and checks exit 2, nothing on stdout,
/// and that stderr holds every needle.
fn rejected(text: &str, args: &[&str], needles: &[&str]) {
    // A directory of its own per call: the tests run in parallel.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = temp(&format!("rejected-{n}"));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, text).unwrap();
    let mut a = args.to_vec();
    a.extend_from_slice(&["--vehicle", path.to_str().unwrap()]);
    let (code, out, err) = kingpin(&a);
    assert_eq!(code, 2, "{text:?}: {err}");
    assert!(out.is_empty(), "{text:?}: {out}");
    for n in needles {
        assert!(err.contains(n), "{text:?}: {err:?} lacks {n:?}");
    }
    assert!(err.contains("bad.toml:"), "{err}");
}

#[test]
fn unknown_keys_give_the_closest_known_key() {
    for (text, needles) in [
        (
            "m_TT = 30000.0\n",
            &["bad.toml:1:1:", "unknown key m_TT", "did you mean m_T?"][..],
        ),
        (
            "base = \"corrected\"\nk14 = 2.5e6\n",
            &["bad.toml:2:1:", "k14", "k_14"],
        ),
        ("M_S = 5000.0\n", &["M_S", "m_S"]),
        (
            "[road]\nL_mx = 50.0\n",
            &["bad.toml:2:1:", "road.L_mx", "road.L_max"],
        ),
        ("[road]\nOmega0 = 1.0\n", &["road.Omega0", "road.Omega_0"]),
        ("S_d0 = 1e-5\n", &["bad.toml:1:1:", "S_d0", "[road]", "road.S_d0"]),
        ("f_max = 15.0\n", &["f_max", "road.f_max"]),
        (
            "[road]\nm_S = 5000.0\n",
            &["bad.toml:2:1:", "road.m_S", "top-level"],
        ),
        (
            "[vehicle]\nm_S = 5000.0\n",
            &["bad.toml:1:2:", "unknown key vehicle"],
        ),
        ("seed = 7\n", &["unknown key seed"]),
    ] {
        rejected(text, &["frequencies"], needles);
    }
}

#[test]
fn wrong_types_name_the_key() {
    for (text, needles) in [
        (
            "m_T = \"heavy\"\n",
            &["bad.toml:1:7:", "m_T", "number", "string"][..],
        ),
        ("\n\nk_1 = true\n", &["bad.toml:3:7:", "k_1", "boolean"]),
        ("L_56 = [1.0, 2.0]\n", &["L_56", "array"]),
        ("g = 1979-05-27\n", &["g", "date-time"]),
        ("[road]\nw = { a = 1 }\n", &["bad.toml:2:5:", "road.w", "table"]),
        ("road = 3\n", &["road", "table", "integer"]),
        ("base = 1\n", &["bad.toml:1:8:", "base", "string"]),
        (
            "base = \"laden\"\n",
            &["base", "laden", "corrected, paper-as-printed"],
        ),
        ("m_T = 9007199254740993\n", &["m_T", "float"]),
    ] {
        rejected(text, &["frequencies"], needles);
    }
}

#[test]
fn values_the_model_rejects_name_the_key_and_the_rule() {
    for (text, needles) in [
        ("m_T = -30000.0\n", &["bad.toml:1:7:", "m_T", "must be > 0"][..]),
        ("\nk_14 = 0\n", &["bad.toml:2:8:", "k_14", "must be > 0"]),
        ("c_3 = -1.0\n", &["c_3", "must be >= 0"]),
        ("I_T = nan\n", &["I_T", "not a finite number"]),
        ("m_11 = inf\n", &["m_11", "not a finite number"]),
        (
            "L_1S = 1.0\nL_S2 = -1.0\n",
            &["bad.toml:", "L_12 = L_1S + L_S2", "singular"],
        ),
        (
            "[road]\nL_min = 200.0\n",
            &["bad.toml:2:9:", "L_min", "band is empty"],
        ),
        ("[road]\nf_max = 0.0\n", &["bad.toml:2:9:", "road.f_max", "> 0"]),
        ("[road]\nl_op = -0.1\n", &["road.l_op", "must be > 0"]),
    ] {
        rejected(text, &["frequencies"], needles);
    }
}

#[test]
fn toml_syntax_errors_give_line_and_column() {
    for (text, needles) in [
        ("m_T = \"30000\n", &["bad.toml:1:", "TOML syntax error"][..]),
        (
            "m_S = 5470.0\nm_T = 30000.0\nm_T = 31000.0\n",
            &["bad.toml:3:", "TOML syntax error"],
        ),
        (
            "m_S = 5470.0\n[road\nw = 2.0\n",
            &["bad.toml:2:", "TOML syntax error"],
        ),
        ("m_S 5470.0\n", &["bad.toml:1:", "TOML syntax error"]),
        ("m_S = 1.0.0\n", &["bad.toml:1:", "TOML syntax error"]),
    ] {
        rejected(text, &["frequencies"], needles);
    }
    let missing = temp("missing.toml");
    run_refused(
        "frequencies --vehicle",
        &[&missing],
        &["missing.toml", "cannot read"],
    );
    let bin = temp("binary.toml");
    std::fs::write(&bin, b"m_S = 1.0\n\xff\xfe").unwrap();
    run_refused("frequencies --vehicle", &[&bin], &["binary.toml:2:1", "UTF-8"]);
}

#[test]
fn every_computing_command_rejects_a_bad_file_and_writes_nothing() {
    let csv = temp("never.csv");
    let ssv = temp("never.ssv");
    let figures = temp("never-figures");
    let realize: Vec<&str> = "realize --road C --speed 20 --seed 1 -o"
        .split_whitespace()
        .chain([csv.to_str().unwrap()])
        .collect();
    for args in [
        &["frequencies"][..],
        &["analyze"],
        &["spectra", "--road", "C", "--speed", "20", "--csv"],
        &["extremes"],
        &realize,
        &["params"],
        &["params", "--ssv", ssv.to_str().unwrap()],
        &["plot", "--out", figures.to_str().unwrap()],
    ] {
        rejected("m_T = 0.0\n", args, &["bad.toml:1:7:", "m_T"]);
        rejected("m_TT = 1.0\n", args, &["m_TT", "m_T"]);
        assert!(!csv.exists() && !ssv.exists(), "{args:?} wrote a file");
        assert!(!figures.exists(), "{args:?} created the figure directory");
        assert!(!temp("never.csv.partial").exists() && !temp("never.ssv.partial").exists());
    }
    run_refused(
        "analyze --preset corrected --vehicle x.toml",
        &[],
        &["--vehicle", "--preset"],
    );
}

#[test]
fn ssv_is_written_atomically_and_names_every_parameter() {
    let f = write("truck.toml", "m_T = 30000.0\n[road]\nf_max = 15.0\n");
    let out = temp("truck.ssv");
    let (msg, _) = run_ok("params --vehicle", &[&f, &"--ssv", &out]);
    assert!(
        msg.contains("truck.ssv") && msg.contains("51 parameters"),
        "{msg}"
    );
    let xml = std::fs::read_to_string(&out).unwrap();
    assert!(xml.contains("<ssv:ParameterSet") && xml.contains("name=\"truck\""));
    for field in Params::FIELDS {
        assert!(
            xml.contains(&format!("<ssv:Parameter name=\"{}\">", field.name)),
            "{}",
            field.name
        );
    }
    assert!(xml.contains("<ssv:Real value=\"30000.0\" unit=\"kg\"/>"));
    assert!(xml.contains("<ssv:Real value=\"15.0\" unit=\"Hz\"/>"));
    assert!(!temp("truck.ssv.partial").exists());
    // A write that cannot happen leaves an earlier file as it was.
    let blocked = temp("blocked.ssv");
    std::fs::write(&blocked, "earlier\n").unwrap();
    std::fs::create_dir_all(temp("blocked.ssv.partial")).unwrap();
    run_refused("params --ssv", &[&blocked], &["--ssv", "blocked.ssv"]);
    assert_eq!(std::fs::read_to_string(&blocked).unwrap(), "earlier\n");
}
