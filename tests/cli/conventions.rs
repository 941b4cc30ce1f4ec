//! One language across commands (docs/cli.md, "Conventions"). Every subcommand that
//! `kingpin --help` lists is walked: its `--help` must state a unit for every flag that takes a
//! physical quantity, no option may be spelled two ways across commands, and its error paths (a
//! bad number, a missing file, a file with a bad line) must give exactly one stderr line
//! `kingpin <command>: <what>: <why>` with exit status 2, the file and its line where a file is
//! at fault, no internal field name, and no file written. Then one regression test per case of
//! the conventions; each fails on the code before they were made one (4f08e9a).
use crate::cli_reference::{commands, help};
use crate::cli_support::{drive_ok, kingpin, run_ok, run_refused};
use crate::road_support::{synthesize, tmp, write_profile};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// One option of a `--help`: its long name (without `--`), its value name and its help text
/// (the wrapped lines joined).
#[derive(Debug, Clone)]
struct Flag {
    long: String,
    value: Option<String>,
    help: String,
}

/// The options of `kingpin <cmd> --help`, in order.
fn flags(cmd: &str) -> Vec<Flag> {
    let text = help(&[cmd, "--help"]);
    let mut out: Vec<Flag> = Vec::new();
    let options = text
        .lines()
        .skip_while(|l| *l != "Options:")
        .skip(1)
        .take_while(|l| !l.is_empty());
    for line in options {
        let body = line.trim_start();
        let indent = line.len() - body.len();
        // An option starts at column 2 (`-o, --output`) or 6 (`--road`); a wrapped help line
        // further in.
        if (indent == 2 || indent == 6) && body.starts_with('-') {
            let body = match body.split_once(", ") {
                Some((short, rest)) if !short.starts_with("--") => rest,
                _ => body,
            };
            let (head, text) = body.split_once("  ").unwrap_or((body, ""));
            let mut words = head.split_whitespace();
            let long = words.next().unwrap().trim_start_matches("--").to_string();
            let value = words
                .next()
                .map(|v| v.trim_matches(|c| c == '<' || c == '>').to_string());
            out.push(Flag {
                long,
                value,
                help: text.trim().to_string(),
            });
        } else {
            let last = out
                .last_mut()
                .unwrap_or_else(|| panic!("{cmd}: a help line before any option: {line:?}"));
            last.help.push(' ');
            last.help.push_str(body);
        }
    }
    assert!(
        out.iter().any(|f| f.long == "help"),
        "{cmd}: no --help parsed in\n{text}"
    );
    out.retain(|f| f.long != "help");
    out
}

/// Every command of `kingpin --help` with its options.
fn all_flags() -> BTreeMap<String, Vec<Flag>> {
    let cmds = commands(&help(&["--help"]));
    assert!(cmds.len() >= 13, "{cmds:?}");
    cmds.into_iter().map(|c| (c.clone(), flags(&c))).collect()
}

/// The unit that each value name of a physical quantity stands for.
const UNIT_OF: &[(&str, &str)] = &[
    ("S", "s"),
    ("HZ", "Hz"),
    ("V", "m/s"),
    ("V,...", "m/s"),
    ("M", "m"),
    ("DX", "m"),
    ("W", "m"),
    ("C", "N^k"),
    ("S_d0,w", "m^3/rad"),
    ("WxH", "pixels"),
    ("f0,zeta", "Hz"),
    ("F1,F2", "Hz"),
];

/// Value names of what has no unit: counts, exponents, names and files.
const NO_UNIT: &[&str] = &[
    "N",
    "K",
    "B",
    "NAME",
    "FILE",
    "CLASS",
    "CLASSES",
    "KIND",
    "FORMAT",
    "DIR",
    "OUT.ssv",
    // the rig commands: an RMS in the channels' unit, channel names, a unit, the gain, the
    // regularization factor, a drive limit in its channel's unit
    "X",
    "NAMES",
    "UNIT",
    "G",
    "BETA",
    "CHANNEL=VALUE",
    // compress: the share of damage kept, lists of slopes and of channel names
    "FRACTION",
    "K,...",
    "NAME,...",
];

/// Numeric value names without a unit (a count, the S-N slope, a fraction).
const NUMBERS: &[&str] = &["N", "K", "K,...", "B", "FRACTION"];

fn unit_of(value: &str) -> Option<&'static str> {
    UNIT_OF.iter().find(|(v, _)| *v == value).map(|(_, u)| *u)
}

/// The help states `unit` in an approved form: `in UNIT` ("Time step in s") or `VALUE UNIT`
/// ("a uniform grid of DX m"), as a whole word (`in m` is not `in m/s`).
fn states_unit(help: &str, value: &str, unit: &str) -> bool {
    let word = |c: char| c.is_alphanumeric() || matches!(c, '_' | '/' | '^');
    [format!("in {unit}"), format!("{value} {unit}")]
        .iter()
        .any(|form| {
            help.match_indices(form.as_str()).any(|(i, m)| {
                let before = help[..i].chars().next_back();
                let after = help[i + m.len()..].chars().next();
                !before.is_some_and(word) && !after.is_some_and(word)
            })
        })
}

#[test]
fn every_flag_of_a_physical_quantity_states_its_unit() {
    let mut missing = Vec::new();
    for (cmd, flags) in all_flags() {
        for f in &flags {
            let Some(value) = &f.value else { continue };
            match unit_of(value) {
                Some(unit) => {
                    if !states_unit(&f.help, value, unit) {
                        missing.push(format!(
                            "{cmd} --{} <{value}>: no \"in {unit}\" or \"{value} {unit}\" in {:?}",
                            f.long, f.help
                        ));
                    }
                }
                None => assert!(
                    NO_UNIT.contains(&value.as_str()),
                    "{cmd} --{} <{value}>: a value name this test does not know; add it to UNIT_OF \
                     (with its unit) or NO_UNIT",
                    f.long
                ),
            }
            // Every duration and time step is in seconds.
            if f.long.contains("duration") || f.long == "dt" {
                assert_eq!(value, "S", "{cmd} --{}: a duration not in s", f.long);
            }
        }
        for f in &flags {
            let l = &f.long;
            let other_unit = l.contains("hour")
                || l.contains("minute")
                || ["-h", "-ms", "-min"].iter().any(|u| l.ends_with(u));
            assert!(!other_unit, "{cmd} --{l}: a duration in another unit than s");
        }
    }
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

/// `kingpin <cmd> <flag> <value> --help` parses: the flag is accepted (hidden or not).
fn accepts(cmd: &str, flag: &str, value: Option<&str>) -> bool {
    let mut args = vec![cmd, flag];
    args.extend(value);
    args.push("--help");
    let (code, _, err) = kingpin(&args);
    assert!(code == 0 || code == 2, "{args:?}: exit {code}: {err}");
    code == 0
}

/// The name without dashes and a plural s: `--lift-off` and `--liftoff`, `--speed` and
/// `--speeds` are one name.
fn normalized(long: &str) -> String {
    let s = long.to_lowercase().replace(['-', '_'], "");
    s.strip_suffix('s').map(str::to_string).unwrap_or(s)
}

/// A flag as one command shows it: (command, value name, help).
type Use<'a> = (&'a str, Option<&'a str>, &'a str);

#[test]
fn no_option_is_spelled_two_ways_across_commands() {
    let all = all_flags();
    // long name → (command, value name, help) of each use
    let mut by_name: BTreeMap<&str, Vec<Use>> = BTreeMap::new();
    for (cmd, flags) in &all {
        for f in flags {
            assert!(
                !f.long.chars().any(|c| c.is_uppercase()),
                "{cmd} --{}: flags are lower case",
                f.long
            );
            by_name.entry(f.long.as_str()).or_default().push((
                cmd.as_str(),
                f.value.as_deref(),
                f.help.as_str(),
            ));
        }
    }
    // Spellings of one name: only --speed (one speed) and --speeds (a list), and every command
    // that shows one accepts the other.
    let mut spellings: BTreeMap<String, BTreeSet<&str>> = BTreeMap::new();
    for name in by_name.keys() {
        spellings.entry(normalized(name)).or_default().insert(name);
    }
    // The one other pair: compress's --channel NAME,... (the criterion channels, by name) and
    // noise's --channels N (how many to make), two meanings that their value names tell apart.
    for (norm, names) in &spellings {
        if names.len() > 1 && norm == "channel" {
            let values: BTreeSet<_> = names
                .iter()
                .flat_map(|n| by_name[n].iter().map(|u| u.1))
                .collect();
            assert_eq!(values, BTreeSet::from([Some("NAME"), Some("N")]), "{names:?}");
        } else if names.len() > 1 {
            assert_eq!(norm, "speed", "one option spelled {names:?}");
        }
    }
    for (one, other, value) in [("speed", "--speeds", "20"), ("speeds", "--speed", "20")] {
        for (cmd, _, _) in &by_name[one] {
            assert!(
                accepts(cmd, other, Some(value)),
                "{cmd} shows --{one} but refuses {other}"
            );
        }
    }
    // Options known to have been spelled two ways: one spelling everywhere.
    for (concept, only) in [
        ("liftoff", &["tire-liftoff"][..]),
        ("seed", &["seed"]),
        ("speed", &["speed", "speeds"]),
        ("duration", &["duration", "td-duration"]),
    ] {
        for name in by_name.keys().filter(|n| normalized(n).contains(concept)) {
            assert!(
                only.contains(name),
                "--{name}: the {concept} option is spelled {only:?}"
            );
        }
    }
    // A name means one thing: the same value name (one class or a list of them for --road, one
    // slope k or a list of them for compress's --k)
    // and, for --seed, the same default everywhere.
    for (name, uses) in &by_name {
        let kinds: BTreeSet<Option<&str>> = uses
            .iter()
            .filter(|(cmd, _, _)| !(*name == "psd" && *cmd == "road"))
            .map(|(_, v, _)| match v {
                Some("CLASSES") => Some("CLASS"),
                Some("K,...") => Some("K"),
                v => *v,
            })
            .collect();
        assert!(kinds.len() <= 1, "--{name} takes {kinds:?} in {uses:?}");
    }
    let seeds: BTreeSet<&str> = by_name["seed"]
        .iter()
        .map(|(_, _, h)| &h[h.find("[default:").expect("--seed states its default")..])
        .collect();
    assert_eq!(seeds.len(), 1, "--seed defaults differ: {:?}", by_name["seed"]);
    assert!(by_name["seed"].len() >= 4, "{:?}", by_name["seed"]);
    // The old spellings stay accepted, hidden.
    assert!(accepts("extremes", "--lift-off", None));
    assert!(accepts("fatigue", "--C", Some("1e30")));
    assert!(accepts("mission", "--td-hours", Some("1")));
    assert!(accepts("spectra", "--csv", None));
    for hidden in ["lift-off", "C", "td-hours"] {
        assert!(!by_name.contains_key(hidden), "--{hidden} is shown");
    }
}

/// The inputs of the error paths, written for each test under its own tag.
struct Files {
    profile: PathBuf,
    load: PathBuf,
    mission: PathBuf,
    bad_vehicle: PathBuf,
    bad_profile: PathBuf,
    bad_load: PathBuf,
    bad_mission: PathBuf,
    /// The virtual rig's drive: six poster channels.
    drive: PathBuf,
    /// The rig commands' inputs: a drive, its response (the same signal, named F), the FRF.
    rig_drive: PathBuf,
    rig_response: PathBuf,
    rig_frf: PathBuf,
    /// A time history whose line 3 is bad, and a .frf whose line 4 is.
    bad_signals: PathBuf,
    bad_frf: PathBuf,
    missing: PathBuf,
    out_dir: PathBuf,
}

fn files(tag: &str) -> Files {
    let write = |name: &str, text: &str| {
        let p = tmp(&format!("{tag}_{name}"));
        std::fs::write(&p, text).unwrap();
        p
    };
    // 400 m of class C at dx = 0.05 m.
    let profile = write_profile(
        &format!("{tag}_road.csv"),
        &synthesize(16e-6, 2.0, 8000, 0.05, 3),
        0.05,
    );
    let load = write("load.csv", "t,F\n0,1\n0.001,-2\n0.002,3\n0.003,-1\n");
    let mission = write(
        "mission.toml",
        "life_km = 1000\n[[segment]]\nroad = \"C\"\nspeed = 20\nshare = 1\n",
    );
    let rig_drive = tmp(&format!("{tag}_rig_drive.csv"));
    let rig_response = tmp(&format!("{tag}_rig_response.csv"));
    let rig_frf = tmp(&format!("{tag}_rig.frf"));
    for (file, names) in [(&rig_drive, "zeta_1"), (&rig_response, "F")] {
        let (code, _, err) = kingpin(&[
            "noise",
            "--band",
            "1,40",
            "--rms",
            "0.01",
            "--duration",
            "4",
            "--names",
            names,
            "-o",
            file.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
    }
    let (code, _, err) = kingpin(&[
        "frf",
        "--drive",
        rig_drive.to_str().unwrap(),
        "--response",
        rig_response.to_str().unwrap(),
        "-o",
        rig_frf.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    Files {
        rig_drive,
        rig_response,
        rig_frf,
        bad_signals: write("bad_signals.csv", "t,zeta_1\n0,1\n0.001,abc\n0.002,3\n"),
        bad_frf: write(
            "bad.frf",
            "KINGPIN_FRF 1\nDELTA_T 0.001\nSEGMENT 4\nAVERAGES many\n",
        ),
        profile,
        load,
        mission,
        // Each bad file's fault is on one line: 3 (vehicle), 4 (profile), 3 (load), 4 (mission),
        // 3 (drive).
        bad_vehicle: write(
            "bad_vehicle.toml",
            "# a vehicle\nbase = \"corrected\"\nm_S = \"heavy\"\n",
        ),
        bad_profile: write("bad_road.csv", "x,z\n0,0\n0.05,0.001\n0.1,abc\n0.15,0\n"),
        bad_load: write("bad_load.csv", "t,F\n0,1\n0.001,abc\n0.002,3\n"),
        bad_mission: write(
            "bad_mission.toml",
            "life_km = 1000\n[[segment]]\nroad = \"C\"\nspeed = \"fast\"\nshare = 1\n",
        ),
        drive: write(
            "drive.csv",
            "t,zeta_1,zeta_2,zeta_3,zeta_4,zeta_5,zeta_6\n0,0,0,0,0,0,0\n0.001,1e-3,0,0,0,0,0\n",
        ),
        missing: tmp(&format!("{tag}_no_such_file.csv")),
        out_dir: tmp(&format!("{tag}_out")),
    }
}

impl Files {
    /// Arguments with which each command runs (the output goes into `out_dir`, which the error
    /// paths must leave empty).
    fn base(&self, cmd: &str) -> Vec<String> {
        let out = |name: &str| self.out_dir.join(name).to_str().unwrap().to_string();
        let p = |p: &Path| p.to_str().unwrap().to_string();
        let v = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<String>>();
        let mut args = match cmd {
            "frequencies" | "analyze" | "extremes" | "params" | "fatigue" => vec![],
            "spectra" => v(&["--road", "C", "--speed", "20"]),
            "realize" => v(&["--road", "C", "--speed", "20", "--duration", "1"]),
            "simulate" => v(&["--road", "C", "--speed", "20", "--duration", "1"]),
            "road" => vec!["--profile".into(), p(&self.profile)],
            "drive" => vec![
                "--profile".into(),
                p(&self.profile),
                "--speed".into(),
                "20".into(),
            ],
            "rainflow" => vec![p(&self.load)],
            "compress" => vec![p(&self.load), "-o".into(), out("compress.csv")],
            "mission" => vec![p(&self.mission)],
            "plot" => vec!["--out".into(), out("figures")],
            "noise" => v(&["--band", "1,40", "--rms", "0.01", "--duration", "2"]),
            "frf" => vec![
                "--drive".into(),
                p(&self.rig_drive),
                "--response".into(),
                p(&self.rig_response),
            ],
            "iterate" => vec![
                "--frf".into(),
                p(&self.rig_frf),
                "--target".into(),
                p(&self.rig_response),
                "--drive".into(),
                p(&self.rig_drive),
                "--response".into(),
                p(&self.rig_response),
            ],
            "rig" => vec!["--drive".into(), p(&self.drive)],
            other => panic!("{other}: a new command; give it arguments with which it runs here"),
        };
        if matches!(
            cmd,
            "realize" | "simulate" | "drive" | "noise" | "iterate" | "rig"
        ) {
            args.extend(["-o".to_string(), out(&format!("{cmd}.csv"))]);
        }
        if cmd == "frf" {
            args.extend(["-o".to_string(), out("rig.frf")]);
        }
        args
    }

    /// `base` with `--flag value` instead of any `--flag` it has (and without `--road` where
    /// `--profile` comes in), plus what the flag requires.
    fn with(&self, cmd: &str, flag: &str, value: &str) -> Vec<String> {
        let mut args = self.base(cmd);
        let drop = |args: &mut Vec<String>, f: &str| {
            if let Some(i) = args.iter().position(|a| a == f) {
                args.drain(i..i + 2);
            }
        };
        drop(&mut args, flag);
        if flag == "--output" {
            drop(&mut args, "-o");
        }
        if flag == "--speed" || flag == "--speeds" {
            drop(&mut args, "--speed");
        }
        let needs: &[&str] = match (cmd, flag) {
            (_, "--resample" | "--segment" | "--track-offset" | "--track-width" | "--use-fit")
                if !matches!(cmd, "road" | "drive") =>
            {
                &["--profile"]
            }
            ("mission", "--td-duration" | "--seed") => &["--time-domain"],
            ("plot", "--k" | "--n-ref") => &["--mission"],
            _ => &[],
        };
        if flag == "--profile" || flag == "--psd" || needs.contains(&"--profile") {
            drop(&mut args, "--road");
        }
        for n in needs {
            args.push(n.to_string());
            match *n {
                "--profile" => args.push(self.profile.to_str().unwrap().to_string()),
                "--mission" => args.push(self.mission.to_str().unwrap().to_string()),
                _ => {}
            }
        }
        args.extend([flag.to_string(), value.to_string()]);
        args
    }
}

/// Snake-case names of the parser's fields, which a message must never show in place of the
/// flag (`n_points` for --points). `f_max` and `tire_liftoff` are not among them: they are keys
/// of the vehicle file too.
fn internal_names(all: &BTreeMap<String, Vec<Flag>>) -> BTreeSet<String> {
    let mut names: BTreeSet<String> = all
        .values()
        .flatten()
        .filter(|f| f.long.contains('-'))
        .map(|f| f.long.replace('-', "_"))
        .collect();
    names.insert("n_points".into());
    names.remove("f_max");
    names.remove("tire_liftoff");
    names
}

/// Runs `kingpin <cmd> args` and checks the one error form: exit 2, nothing on stdout, one line
/// on stderr `kingpin <cmd>: <what>: <why>` where `<what>` is `what` (a flag, or a file as
/// given), containing every needle, no internal name, and nothing written to `out_dir`.
fn check_error(
    cmd: &str,
    args: &[String],
    what: &str,
    needles: &[&str],
    f: &Files,
    internal: &BTreeSet<String>,
) -> String {
    let mut all = vec![cmd];
    all.extend(args.iter().map(String::as_str));
    let (code, out, err) = kingpin(&all);
    let shown = format!("kingpin {}", all.join(" "));
    assert_eq!(code, 2, "{shown}: exit {code}\nstdout: {out}\nstderr: {err}");
    assert!(out.is_empty(), "{shown}: stdout {out:?}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{shown}: not one line:\n{err}");
    let line = lines[0];
    let prefix = format!("kingpin {cmd}: ");
    let rest = line
        .strip_prefix(&prefix)
        .unwrap_or_else(|| panic!("{shown}: {line:?} lacks {prefix:?}"));
    let (first, why) = rest
        .split_once(": ")
        .unwrap_or_else(|| panic!("{shown}: {line:?} is not <what>: <why>"));
    assert!(
        first == what || first.starts_with(&format!("{what} ")) || first.starts_with(&format!("{what}:")),
        "{shown}: {line:?} names {first:?}, not {what:?}"
    );
    assert!(!why.trim().is_empty(), "{shown}: {line:?} has no why");
    for n in needles {
        assert!(line.contains(n), "{shown}: {line:?} lacks {n:?}");
    }
    for word in line.split(|c: char| !(c.is_alphanumeric() || c == '_')) {
        assert!(
            !internal.contains(word),
            "{shown}: {line:?} shows the internal name {word:?}"
        );
    }
    for debug in ["Some(", "None", "Err(", "Ok(", "panicked"] {
        assert!(!line.contains(debug), "{shown}: {line:?}");
    }
    let left: Vec<_> = std::fs::read_dir(&f.out_dir)
        .map(|d| d.map(|e| e.unwrap().path()).collect())
        .unwrap_or_default();
    assert!(left.is_empty(), "{shown}: left {left:?}");
    line.to_string()
}

#[test]
fn every_command_s_error_paths_give_one_line_in_the_one_form() {
    let f = files("errors");
    std::fs::create_dir_all(&f.out_dir).unwrap();
    let all = all_flags();
    let internal = internal_names(&all);
    let p = |p: &Path| p.to_str().unwrap().to_string();
    let outputs = ["output", "ssv", "summary-csv", "out", "csv-out", "history"];
    let mut cases = 0;
    for (cmd, flags) in &all {
        // The base arguments run (they are checked by the modules of each command; here only
        // that they parse, with the help, so that the errors below are the flag's own).
        let mut base = f.base(cmd);
        base.push("--help".into());
        let b: Vec<&str> = std::iter::once(cmd.as_str())
            .chain(base.iter().map(String::as_str))
            .collect();
        assert_eq!(kingpin(&b).0, 0, "{b:?}");
        for fl in flags {
            let flag = format!("--{}", fl.long);
            let Some(value) = fl.value.as_deref() else {
                continue;
            };
            // A bad number, and one out of range: the flag is named, with the value.
            if unit_of(value).is_some() || NUMBERS.contains(&value) {
                check_error(
                    cmd,
                    &f.with(cmd, &flag, "abc"),
                    &flag,
                    &["\"abc\""],
                    &f,
                    &internal,
                );
                if fl.long != "track-offset" {
                    // (an offset to the right is negative)
                    check_error(cmd, &f.with(cmd, &flag, "-1"), &flag, &[], &f, &internal);
                }
                cases += 2;
            }
            if value == "FILE" && !outputs.contains(&fl.long.as_str()) {
                // A missing input file, and one with a bad line.
                let missing = p(&f.missing);
                check_error(
                    cmd,
                    &f.with(cmd, &flag, &missing),
                    &flag,
                    &[&format!("{missing}: cannot read")],
                    &f,
                    &internal,
                );
                let (bad, line) = match fl.long.as_str() {
                    "vehicle" => (&f.bad_vehicle, 3),
                    "profile" => (&f.bad_profile, 4),
                    "mission" => (&f.bad_mission, 4),
                    "drive" | "response" | "target" => (&f.bad_signals, 3),
                    "frf" => (&f.bad_frf, 4),
                    other => panic!("{cmd} --{other}: an input file this test has no bad file for"),
                };
                let at = format!("{}:{line}:", bad.display());
                check_error(cmd, &f.with(cmd, &flag, &p(bad)), &flag, &[&at], &f, &internal);
                cases += 2;
            }
            if outputs.contains(&fl.long.as_str()) {
                // An output that cannot be written names the file that was asked for.
                let target = p(&f.missing.join("x.csv"));
                let line = check_error(
                    cmd,
                    &f.with(cmd, &flag, &target),
                    if fl.long == "output" { &target } else { &flag },
                    &[&target],
                    &f,
                    &internal,
                );
                assert!(!line.contains(".partial"), "{line}");
                cases += 1;
            }
        }
        // The positional input of rainflow and mission: missing, and a bad line.
        if let Some(input) = match cmd.as_str() {
            "rainflow" => Some((&f.bad_load, 3)),
            "mission" => Some((&f.bad_mission, 4)),
            _ => None,
        } {
            let missing = p(&f.missing);
            check_error(
                cmd,
                std::slice::from_ref(&missing),
                &missing,
                &[&format!("{missing}: cannot read")],
                &f,
                &internal,
            );
            let (bad, line) = input;
            let at = format!("{}:{line}", bad.display());
            check_error(cmd, &[p(bad)], &at, &[], &f, &internal);
            cases += 2;
        }
    }
    eprintln!("{cases} error paths checked");
    assert!(cases > 100, "only {cases} error paths");
}

// ---------------------------------------------------------------------------------------------
// One regression test per case of the conventions.

/// Rainflow named the line but not the file ("line 3"); every file error is `FILE:LINE:`.
#[test]
fn a_bad_line_is_named_with_its_file() {
    let f = files("line");
    let (code, _, err) = kingpin(&["rainflow", f.bad_load.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert_eq!(
        err.trim_end(),
        format!(
            "kingpin rainflow: {}:3: column \"F\": \"abc\" is not a number",
            f.bad_load.display()
        )
    );
}

/// `--points: n_points: 2 must be >= 3` named the parser's field; the flag is the name, in every
/// command that takes it (mission named the segment and the field), and --f-max likewise.
#[test]
fn an_error_names_the_flag_not_the_internal_field() {
    let f = files("internal");
    for cmd in ["analyze", "extremes", "fatigue"] {
        let (code, _, err) = kingpin(&[cmd, "--points", "2"]);
        assert_eq!(code, 2);
        assert_eq!(err.trim_end(), format!("kingpin {cmd}: --points: 2 must be >= 3"));
    }
    let m = f.mission.to_str().unwrap();
    let (code, _, err) = kingpin(&["mission", m, "--points", "2"]);
    assert_eq!(
        (code, err.trim_end()),
        (2, "kingpin mission: --points: 2 must be >= 3")
    );
    let (code, _, err) = kingpin(&["mission", m, "--f-max", "-1"]);
    assert_eq!(
        (code, err.trim_end()),
        (2, "kingpin mission: --f-max: -1 must be a finite number > 0")
    );
    let out = tmp("internal_sim.csv");
    let (_, err) = run_refused(
        "simulate --road C --speed 20 --seed 1 --f-max -3 -o",
        &[&out],
        &[],
    );
    assert!(
        err.starts_with("kingpin simulate: --f-max: -3 Hz must be"),
        "{err}"
    );
    assert!(!out.exists());
}

/// `mission --td-hours` was the one duration in hours: --td-duration is in s, and the old flag
/// gives the same table.
#[test]
fn durations_are_in_seconds_and_the_hours_flag_is_an_alias() {
    let f = files("td");
    let m = f.mission.to_str().unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["mission", m, "--csv", "--time-domain"];
        args.extend_from_slice(extra);
        let (code, out, err) = kingpin(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        out
    };
    let seconds = run(&["--td-duration", "36"]);
    assert_eq!(seconds, run(&["--td-hours", "0.01"]));
    // The rainflow_seconds column is the realization's length.
    let row: Vec<&str> = seconds.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(row.last(), Some(&"36"), "{seconds}");
}

/// `--lift-off` (extremes) and `--tire-liftoff` (simulate) were one option: --tire-liftoff in
/// both, the old spelling hidden and the same.
#[test]
fn tire_liftoff_is_one_flag() {
    let run = |flag: &str| {
        let (code, out, err) = kingpin(&["extremes", "--road", "D", "--speeds", "25", flag, "--csv"]);
        assert_eq!(code, 0, "{flag}: {err}");
        out
    };
    assert_eq!(run("--tire-liftoff"), run("--lift-off"));
    for cmd in ["extremes", "simulate"] {
        let h = help(&[cmd, "--help"]);
        assert!(
            h.contains("--tire-liftoff") && !h.contains("--lift-off"),
            "{cmd}:\n{h}"
        );
    }
}

/// A user should not have to guess which command wants --speed and which --speeds.
#[test]
fn speed_and_speeds_are_accepted_by_every_command() {
    let same = |a: &[&str], b: &[&str]| {
        let (ca, oa, ea) = kingpin(a);
        let (cb, ob, eb) = kingpin(b);
        assert_eq!((ca, cb), (0, 0), "{a:?}: {ea}\n{b:?}: {eb}");
        assert_eq!(oa, ob, "{a:?} against {b:?}");
    };
    let spectra = ["spectra", "--road", "C", "--points", "101", "--csv"];
    same(
        &[&spectra[..], &["--speed", "20"]].concat(),
        &[&spectra[..], &["--speeds", "20"]].concat(),
    );
    for cmd in ["analyze", "extremes", "fatigue"] {
        same(
            &[cmd, "--road", "B", "--speeds", "10"],
            &[cmd, "--road", "B", "--speed", "10"],
        );
    }
    let (code, _, err) = kingpin(&["spectra", "--road", "C", "--speeds", "10,20", "--csv"]);
    assert_eq!(code, 2);
    assert!(
        err.starts_with("kingpin spectra: --speed") && err.contains("\"10,20\": takes exactly one value"),
        "{err}"
    );
}

/// The capitalised `--C` is `--c`, in the flag and in the help; `--C` stays for scripts.
#[test]
fn the_s_n_constant_is_lower_case() {
    let run = |flag: &str| {
        let (code, out, err) = kingpin(&["fatigue", "--road", "B", "--speeds", "10", flag, "1e30", "--csv"]);
        assert_eq!(code, 0, "{flag}: {err}");
        out
    };
    let lower = run("--c");
    assert!(lower.starts_with("road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb,D_nb,D_dirlik,D_tb\n"));
    assert_eq!(lower, run("--C"));
    assert!(!help(&["fatigue", "--help"]).contains("--C"));
}

/// `--segment` was documented in m with its default in samples: the default is a length too.
#[test]
fn the_segment_default_is_a_length() {
    for (cmd, flags) in all_flags() {
        if let Some(s) = flags.iter().find(|f| f.long == "segment") {
            assert_eq!(s.value.as_deref(), Some("M"), "{cmd}");
            let default = &s.help[s.help.find("[default: ").expect("a default")..];
            assert!(
                default.starts_with("[default: 4096 dx m (204.8 m at dx = 0.05 m)"),
                "{cmd}: {default}"
            );
        }
    }
}

/// `--seed` was required in realize and simulate but 1 in mission and plot: 1 everywhere.
#[test]
fn the_seed_defaults_to_one_everywhere() {
    for cmd in ["realize", "simulate"] {
        let file = |seed: bool| {
            let out = tmp(&format!("seed_{cmd}_{seed}.csv"));
            let mut args = vec![
                cmd,
                "--road",
                "C",
                "--speed",
                "20",
                "--duration",
                "2",
                "-o",
                out.to_str().unwrap(),
            ];
            if seed {
                args.extend(["--seed", "1"]);
            }
            let (code, _, err) = kingpin(&args);
            assert_eq!(code, 0, "{args:?}: {err}");
            std::fs::read(&out).unwrap()
        };
        assert_eq!(file(false), file(true), "{cmd} without --seed is not --seed 1");
    }
    for cmd in ["realize", "simulate", "mission", "plot"] {
        let seed = flags(cmd).into_iter().find(|f| f.long == "seed").expect(cmd);
        assert!(seed.help.ends_with("[default: 1]"), "{cmd}: {}", seed.help);
    }
}

/// `spectra --csv` and `road --psd --csv` were required and changed nothing: the output is the
/// same without, and the old spelling is still accepted.
#[test]
fn flags_that_change_nothing_are_not_required() {
    let f = files("nothing");
    let same = |a: &[&str], extra: &str| {
        let (ca, oa, ea) = kingpin(a);
        let b = [a, &[extra]].concat();
        let (cb, ob, eb) = kingpin(&b);
        assert_eq!((ca, cb), (0, 0), "{a:?}: {ea}\n{b:?}: {eb}");
        assert_eq!(oa, ob, "{a:?} against {b:?}");
        assert!(!oa.is_empty());
    };
    same(
        &["spectra", "--road", "C", "--speed", "20", "--points", "101"],
        "--csv",
    );
    same(
        &["road", "--profile", f.profile.to_str().unwrap(), "--psd"],
        "--csv",
    );
    let spectra: Vec<String> = flags("spectra").into_iter().map(|f| f.long).collect();
    assert!(!spectra.contains(&"csv".to_string()), "{spectra:?}");
}

/// `j·dt` as a decimal: `99.984` for j = 99984, dt = 0.001.
fn millis(j: u64) -> String {
    let s = format!("{}.{:03}", j / 1000, j % 1000);
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A decimal text without its trailing zeros (`1.500` → `1.5`, `2.0` → `2`).
fn plain(t: &str) -> String {
    assert!(!t.contains(['e', 'E']), "{t}");
    if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t.to_string()
    }
}

/// `kingpin CMD` to `out` with the words of `extra`: `realize` and `simulate` of road C at
/// 20 m/s, seed 1, with the words of `generated` (the duration), `drive` of `profile` at 20 m/s.
/// It must exit 0: (stdout, stderr).
fn time_history(cmd: &str, generated: &str, profile: &Path, extra: &str, out: &Path) -> (String, String) {
    if cmd == "drive" {
        drive_ok(profile, "20", extra, out)
    } else {
        let line = format!("{cmd} --road C --speed 20 --seed 1 {generated} {extra} -o");
        run_ok(&line, &[&out])
    }
}

/// Times printed as j·dt in floating point ("99.98400000000001"): every t of the CSV files and
/// of the "wrote" line is the multiple of dt that it is.
#[test]
fn times_are_the_multiples_of_dt_that_they_are() {
    let f = files("times");
    for cmd in ["simulate", "realize", "drive"] {
        let out = tmp(&format!("times_{cmd}.csv"));
        let (stdout, _) = time_history(cmd, "--duration 100", &f.profile, "", &out);
        let text = std::fs::read_to_string(&out).unwrap();
        let mut rows = 0;
        for (j, line) in text.lines().skip(1).enumerate() {
            let t = line.split(',').next().unwrap();
            assert_eq!(plain(t), millis(j as u64), "{cmd}: row {j}: t = {t}");
            rows += 1;
        }
        let last = millis(rows - 1);
        assert!(
            stdout.contains(&format!("t = 0 .. {last} s every 0.001 s")),
            "{cmd}: {stdout}"
        );
        if cmd != "drive" {
            assert!(rows > 99_984, "{cmd}: {rows} rows");
        }
    }
}

/// The shortest digits of `x` that read back to it, in scientific notation.
fn shortest_digits(x: f64) -> usize {
    (1..=17)
        .find(|&p| format!("{:.*e}", p - 1, x).parse::<f64>().unwrap() == x)
        .unwrap()
}

/// `fatigue --csv` printed a damage as `0.0000000000027993048277122085`: shortest round-trip
/// scientific notation, as analyze's --full-precision prints.
#[test]
fn fatigue_csv_prints_damage_in_shortest_round_trip_scientific_notation() {
    let (code, out, err) = kingpin(&[
        "fatigue", "--road", "B", "--speeds", "10", "--c", "1.4e37", "--csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    for name in ["D_nb", "D_dirlik", "D_tb"] {
        let text = row[header.iter().position(|h| *h == name).unwrap()];
        let x: f64 = text.parse().unwrap();
        assert!(x > 0.0 && x < 1e-10, "{name} = {text}");
        let (mantissa, exp) = text
            .split_once('e')
            .unwrap_or_else(|| panic!("{name} = {text}: not scientific"));
        assert!(exp.parse::<i32>().is_ok(), "{text}");
        let digits = mantissa.chars().filter(char::is_ascii_digit).count();
        assert_eq!(
            digits,
            shortest_digits(x),
            "{name} = {text}: not the shortest round trip"
        );
        assert!(!mantissa.starts_with('0'), "{text}");
    }
}

/// Every "wrote …" line of a time history names its format and, for RPC III, its data type.
#[test]
fn every_wrote_line_names_the_format_and_the_rpc_data_type() {
    let f = files("wrote");
    for cmd in ["realize", "simulate", "drive"] {
        for (name, extra, want) in [
            ("x.rsp", "", "(RPC III, SHORT_INTEGER, channels "),
            ("x.drv", "--rpc-float", "(RPC III, FLOATING_POINT, channels "),
            ("x.bin", "--format=rpc3", "(RPC III, SHORT_INTEGER, channels "),
            ("x.csv", "", "(CSV, columns t, "),
        ] {
            let out = tmp(&format!("wrote_{cmd}_{name}"));
            let (stdout, _) = time_history(cmd, "--duration 2", &f.profile, extra, &out);
            assert!(
                stdout.starts_with(&format!("wrote {} {want}", out.display())),
                "{cmd} {extra}: {stdout}"
            );
        }
    }
}

/// The end column of each title of a table's header line.
fn title_ends(header: &str, titles: &[&str]) -> Vec<usize> {
    titles
        .iter()
        .map(|t| header.find(t).unwrap_or_else(|| panic!("{t:?} in {header:?}")) + t.len())
        .collect()
}

/// The end column of each whitespace-separated field of a row.
fn field_ends(row: &str) -> Vec<usize> {
    let mut ends = Vec::new();
    let b = row.as_bytes();
    for i in 0..b.len() {
        if b[i] != b' ' && (i + 1 == b.len() || b[i + 1] == b' ') {
            ends.push(i + 1);
        }
    }
    ends
}

/// With a long row label such as `profile(NAME)` the columns stay under their titles.
#[test]
fn long_row_labels_keep_the_table_aligned() {
    let f = files("aligned");
    let long = tmp("a_measured_road_with_a_long_name.csv");
    std::fs::copy(&f.profile, &long).unwrap();
    let p = long.to_str().unwrap();
    let psd = ["--psd", "16e-6,2"];
    for (cmd, titles) in [
        (
            "analyze",
            &[
                "v [m/s]",
                "sigma_F [N]",
                "3sigma_F [N]",
                "F_stat [N]",
                "F_max [N]",
                "F_min [N]",
            ][..],
        ),
        (
            "fatigue",
            &[
                "v [m/s]",
                "nu_p [Hz]",
                "DEL_nb [N]",
                "DEL_dirlik [N]",
                "DEL_tb [N]",
            ],
        ),
        (
            "extremes",
            &["v [m/s]", "sigma_F [N]", "nu_0 [Hz]", "nu_p [Hz]", "alpha_2"],
        ),
    ] {
        for road in [&["--profile", p][..], &psd] {
            let mut args = vec![cmd, "--speeds", "10,25"];
            args.extend_from_slice(road);
            let (code, out, err) = kingpin(&args);
            assert_eq!(code, 0, "{args:?}: {err}");
            let lines: Vec<&str> = out.lines().collect();
            let want = title_ends(lines[0], titles);
            for row in &lines[1..] {
                let label_end = field_ends(row)[0];
                assert!(
                    label_end <= want[0] - titles[0].len(),
                    "{args:?}: the label runs into v:\n{out}"
                );
                let ends: Vec<usize> = field_ends(row)[1..=titles.len()].to_vec();
                assert_eq!(ends, want, "{args:?}:\n{out}");
            }
        }
    }
}

/// Progress on stderr outside a terminal: one line per 10 %, no carriage return, counted in
/// the job's unit; `simulate` for an hour showed none, and realize counted an RPC III file's
/// two passes as twice its points.
#[test]
fn progress_in_a_log_is_one_line_per_ten_percent_in_the_job_s_unit() {
    for (cmd, name, unit) in [("simulate", "p.csv", "rows"), ("realize", "p.rsp", "points")] {
        let out = tmp(&format!("progress_{cmd}_{name}"));
        let (_, err) = run_ok(
            &format!("{cmd} --road C --speed 20 --seed 1 --duration 1100 -o"),
            &[&out],
        );
        assert!(!err.contains('\r'), "{cmd}: {err:?}");
        let progress: Vec<&str> = err.lines().filter(|l| l.contains(" % (")).collect();
        assert_eq!(progress.len(), 10, "{cmd}:\n{err}");
        let rows = if cmd == "simulate" {
            "1 100 001"
        } else {
            "1 100 000"
        };
        for (i, l) in progress.iter().enumerate() {
            assert!(
                l.starts_with(&format!("kingpin {cmd}: {:3} % (", 10 * (i + 1))),
                "{l}"
            );
            assert!(l.ends_with(&format!(" of {rows} {unit})")), "{cmd}: {l}");
        }
        if unit == "points" {
            assert!(progress[0].contains("(pass 1 of 2: ") && progress[9].contains("(pass 2 of 2: "));
        }
        std::fs::remove_file(&out).unwrap();
    }
}

fn readme() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap()
}

/// The README said "The FMU does not take the options yet" (it does) and showed
/// `kingpin road --help` twice; the reference (docs/cli.md) shows each help once.
#[test]
fn the_readme_shows_each_help_once_and_no_stale_claim() {
    assert!(!readme().contains("does not take the options yet"));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("docs/cli.md")).expect("docs/cli.md");
    for cmd in commands(&help(&["--help"])) {
        let shown = text.matches(&format!("$ kingpin {cmd} --help\n")).count();
        assert_eq!(shown, 1, "`kingpin {cmd} --help` shown {shown} times");
    }
}

/// The conventions are documented in one place, which --help and the README name.
#[test]
fn the_conventions_are_documented_where_the_help_says() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(root.join("docs/cli.md")).expect("docs/cli.md");
    assert!(doc.contains("\n## Conventions\n"));
    assert!(help(&["--help"]).contains("the conventions are in docs/cli.md"));
    assert!(readme().contains("(docs/cli.md#conventions)"));
    // Every docs/ page a --help names exists.
    for cmd in std::iter::once(None).chain(commands(&help(&["--help"])).into_iter().map(Some)) {
        let text = match &cmd {
            Some(c) => help(&[c, "--help"]),
            None => help(&["--help"]),
        };
        for (i, _) in text.match_indices("docs/") {
            let name: String = text[i..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || matches!(c, '/' | '.' | '_'))
                .collect();
            let name = name.trim_end_matches('.');
            assert!(
                root.join(name).exists(),
                "{cmd:?} --help names {name}, which does not exist"
            );
        }
    }
    // Each hidden spelling the page lists is still accepted (checked above), and each one
    // accepted is listed.
    for old in ["--lift-off", "--C", "--td-hours", "spectra --csv", "--psd --csv"] {
        assert!(
            doc.contains(&format!("`{old}")),
            "docs/cli.md does not list {old}"
        );
    }
}
