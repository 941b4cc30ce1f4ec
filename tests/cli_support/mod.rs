//! Runs the `kingpin` binary of this build: (exit code, stdout, stderr).
//!
//! The binary belongs to the workspace member `cli/` (package kingpin-cli), so Cargo gives this
//! package no `CARGO_BIN_EXE_kingpin`. It lives in the same target directory and profile as this
//! test executable (`target/<profile>/deps/<test>` → `target/<profile>/kingpin`); the first call
//! brings it up to date with `cargo build` (a no-op check when `cargo test` built it already).
//! `run`, `run_ok` and `run_refused` take the fixed words of a command line as one string and
//! the run-time paths after it, and check the exit status the tests share.
#![allow(dead_code)]
use std::ffi::{OsStr, OsString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The path of the up-to-date `kingpin` binary of this build profile.
pub fn kingpin_exe() -> &'static Path {
    static EXE: OnceLock<PathBuf> = OnceLock::new();
    EXE.get_or_init(|| {
        let test = std::env::current_exe().unwrap();
        let profile_dir = test.parent().and_then(Path::parent).unwrap().to_path_buf();
        let target_dir = profile_dir.parent().unwrap();
        let profile = match profile_dir.file_name().unwrap().to_str().unwrap() {
            "debug" => "dev",
            other => other,
        };
        let status = Command::new(env!("CARGO"))
            .args([
                "build",
                "--quiet",
                "--locked",
                "-p",
                "kingpin-cli",
                "--bin",
                "kingpin",
            ])
            .args(["--profile", profile])
            .env("CARGO_TARGET_DIR", target_dir)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .status()
            .expect("cannot run cargo to build the kingpin binary");
        assert!(status.success(), "cargo build -p kingpin-cli failed");
        let exe = profile_dir.join(format!("kingpin{}", std::env::consts::EXE_SUFFIX));
        assert!(exe.exists(), "{} is missing after the build", exe.display());
        exe
    })
}

pub fn kingpin(args: &[&str]) -> (i32, String, String) {
    execute(args)
}

fn execute<S: AsRef<OsStr>>(args: &[S]) -> (i32, String, String) {
    let out = Command::new(kingpin_exe()).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// One argument list for `kingpin`: the words of `line` (split at whitespace: the subcommand and
/// its fixed flags), then `tail` (paths and values built at run time, which may hold spaces).
pub fn argv(line: &str, tail: &[&dyn AsRef<OsStr>]) -> Vec<OsString> {
    line.split_whitespace()
        .map(OsString::from)
        .chain(tail.iter().map(|a| a.as_ref().to_os_string()))
        .collect()
}

/// Runs `kingpin` with `argv(line, tail)`: (exit code, stdout, stderr).
pub fn run(line: &str, tail: &[&dyn AsRef<OsStr>]) -> (i32, String, String) {
    execute(&argv(line, tail))
}

/// Runs `kingpin` with `argv(line, tail)` and asserts exit status 0: (stdout, stderr).
pub fn run_ok(line: &str, tail: &[&dyn AsRef<OsStr>]) -> (String, String) {
    let (code, out, err) = run(line, tail);
    assert_eq!(code, 0, "{:?}: {err}", argv(line, tail));
    (out, err)
}

/// Runs `kingpin` with `argv(line, tail)` and asserts that it refuses the input: exit status 2
/// and every one of `needles` in stderr. Returns (stdout, stderr) for further checks.
pub fn run_refused(line: &str, tail: &[&dyn AsRef<OsStr>], needles: &[&str]) -> (String, String) {
    let (code, out, err) = run(line, tail);
    let args = argv(line, tail);
    assert_eq!(code, 2, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: want {n:?} in {err}");
    }
    (out, err)
}

/// `kingpin drive --profile PROFILE --speed SPEED EXTRA... -o OUT` (the words of `extra`):
/// (exit code, stdout, stderr).
pub fn drive(profile: &Path, speed: &str, extra: &str, out: &Path) -> (i32, String, String) {
    let mut args: Vec<OsString> = vec!["drive".into(), "--profile".into(), profile.into()];
    args.extend(["--speed".into(), speed.into()]);
    args.extend(extra.split_whitespace().map(OsString::from));
    args.extend(["-o".into(), out.into()]);
    execute(&args)
}

/// `drive(profile, speed, extra, out)` asserted to exit 0: (stdout, stderr).
pub fn drive_ok(profile: &Path, speed: &str, extra: &str, out: &Path) -> (String, String) {
    let (code, stdout, err) = drive(profile, speed, extra, out);
    assert_eq!(
        code,
        0,
        "drive --profile {} --speed {speed} {extra}: {err}",
        profile.display()
    );
    (stdout, err)
}

/// `kingpin CMD --profile PROFILE REST...` (the words of `rest`): (exit code, stdout, stderr).
pub fn on_profile(cmd: &str, profile: &Path, rest: &str) -> (i32, String, String) {
    let mut args: Vec<OsString> = vec![cmd.into(), "--profile".into(), profile.into()];
    args.extend(rest.split_whitespace().map(OsString::from));
    execute(&args)
}

/// `on_profile(cmd, profile, rest)` asserted to exit 0: its stdout.
pub fn on_profile_ok(cmd: &str, profile: &Path, rest: &str) -> String {
    let (code, out, err) = on_profile(cmd, profile, rest);
    assert_eq!(code, 0, "{cmd} --profile {} {rest}: {err}", profile.display());
    out
}

/// σ_F of the first row of an `analyze --csv` table: the fifth field from the end (the road's
/// label before it may hold commas), under the header that names it so.
pub fn analyze_sigma_f(csv: &str) -> f64 {
    let mut lines = csv.lines();
    let header = lines.next().unwrap_or_default();
    assert!(
        header.ends_with(",sigma_F,three_sigma_F,F_stat,F_max,F_min"),
        "{csv}"
    );
    let row = lines.next().unwrap_or_else(|| panic!("no row in {csv:?}"));
    row.rsplit(',').nth(4).unwrap().parse().unwrap()
}
