//! `--psd S_d0,w` wherever `--road CLASS` is: class C's S_d0 and w give class C's numbers to the
//! last digit in analyze, extremes, spectra and realize; other roads follow eq. (63) (σ_F ∝
//! √S_d0); errors name the flag. And the fitted line of a profile (`--use-fit`) is the same
//! road as `--psd` with the fitted S_d0, w printed by `kingpin road --csv`.
use crate::cli_support;
use crate::close_support::assert_close_abs;
use crate::road_support;
use cli_support::kingpin;
use road_support::{synthesize, tmp, write_profile};

fn ok(args: &[&str]) -> String {
    let (code, out, err) = kingpin(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    out
}

/// The CSV without its road column.
fn strip_road(csv: &str) -> Vec<String> {
    csv.lines()
        .skip(1)
        .map(|l| {
            let rest = if let Some(r) = l.strip_prefix('"') {
                &r[r.find('"').unwrap() + 2..]
            } else {
                &l[l.find(',').unwrap() + 1..]
            };
            rest.to_string()
        })
        .collect()
}

#[test]
fn psd_of_class_c_equals_class_c_in_every_command() {
    let speeds = "5,12.5,25";
    let a = ok(&[
        "analyze",
        "--road",
        "C",
        "--speeds",
        speeds,
        "--csv",
        "--full-precision",
    ]);
    let b = ok(&[
        "analyze",
        "--psd",
        "16e-6,2",
        "--speeds",
        speeds,
        "--csv",
        "--full-precision",
    ]);
    assert_eq!(strip_road(&a), strip_road(&b));
    assert!(
        b.lines().nth(1).unwrap().starts_with("\"psd(1.6e-5,2)\",5.0,"),
        "{b}"
    );
    let a = ok(&["extremes", "--road", "C", "--speeds", speeds, "--csv"]);
    let b = ok(&["extremes", "--psd", "1.6e-5,2.0", "--speeds", speeds, "--csv"]);
    assert_eq!(strip_road(&a), strip_road(&b));
    let a = ok(&[
        "spectra", "--road", "C", "--speed", "20", "--csv", "--points", "2001",
    ]);
    let b = ok(&[
        "spectra", "--psd", "16e-6,2", "--speed", "20", "--csv", "--points", "2001",
    ]);
    assert_eq!(a, b);
    let (fa, fb) = (tmp("c.rsp"), tmp("psd.rsp"));
    ok(&[
        "realize",
        "--road",
        "C",
        "--speed",
        "20",
        "--seed",
        "3",
        "--rpc-float",
        "-o",
        fa.to_str().unwrap(),
    ]);
    ok(&[
        "realize",
        "--psd",
        "16e-6,2",
        "--speed",
        "20",
        "--seed",
        "3",
        "--rpc-float",
        "-o",
        fb.to_str().unwrap(),
    ]);
    assert_eq!(std::fs::read(&fa).unwrap(), std::fs::read(&fb).unwrap());
}

#[test]
fn psd_scales_and_bends_as_eq_63() {
    let sigma = |psd: &str| -> f64 {
        let out = ok(&[
            "analyze",
            "--psd",
            psd,
            "--speeds",
            "20",
            "--csv",
            "--full-precision",
        ]);
        out.lines()
            .nth(1)
            .unwrap()
            .rsplit(',')
            .nth(4)
            .unwrap()
            .parse()
            .unwrap()
    };
    // σ_F ∝ √S_d0 for a fixed w.
    let (s1, s4) = (sigma("1e-5,2.5"), sigma("4e-5,2.5"));
    assert_close_abs(format_args!("{s1} {s4}"), s4 / s1, 2.0, 1e-12);
    // A steeper road with the same S_d0 at 1 rad/m has more long waves: more body motion.
    assert!(sigma("16e-6,3") > sigma("16e-6,2"));
}

#[test]
fn psd_errors_name_the_flag_and_exit_2() {
    for (args, want) in [
        (vec!["analyze", "--psd", "x,2"], "--psd"),
        (vec!["analyze", "--psd", "16e-6"], "--psd"),
        (vec!["analyze", "--psd", "-1e-6,2"], "--psd"),
        (vec!["analyze", "--psd", "1e-6,nan"], "--psd"),
        (vec!["analyze", "--psd", "1e-6,2,3"], "--psd"),
        (vec!["analyze", "--psd", "1e-6,2", "--road", "C"], "--psd"),
        (
            vec!["spectra", "--psd", "1e-6,0", "--speed", "20", "--csv"],
            "--psd",
        ),
        (
            vec![
                "realize", "--psd", "1e-6,2", "--road", "C", "--speed", "20", "--seed", "1", "-o", "x.csv",
            ],
            "--psd",
        ),
        (
            vec!["realize", "--speed", "20", "--seed", "1", "-o", "x.csv"],
            "--road",
        ),
        (vec!["analyze", "--use-fit"], "--profile"),
    ] {
        let (code, out, err) = kingpin(&args);
        assert_eq!(code, 2, "{args:?}: {out}{err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}

#[test]
fn use_fit_is_the_psd_road_of_the_fitted_line() {
    let dx = 0.05;
    let z = synthesize(64e-6, 2.2, 40_000, dx, 17);
    let path = write_profile("fit.csv", &z, dx);
    let p = path.to_str().unwrap();
    let row = ok(&["road", "--profile", p, "--csv"]);
    let f: Vec<&str> = row.lines().nth(1).unwrap().split(',').collect();
    let psd = format!("{},{}", f[0], f[1]);
    for cmd in ["analyze", "extremes"] {
        let a = ok(&[cmd, "--profile", p, "--use-fit", "--speeds", "10,20", "--csv"]);
        let b = ok(&[cmd, "--psd", &psd, "--speeds", "10,20", "--csv"]);
        assert_eq!(strip_road(&a), strip_road(&b), "{cmd}");
        assert!(a.lines().nth(1).unwrap().starts_with("fit(fit.csv),10,"), "{a}");
    }
    let a = ok(&[
        "spectra",
        "--profile",
        p,
        "--use-fit",
        "--speed",
        "20",
        "--csv",
        "--points",
        "501",
    ]);
    let b = ok(&[
        "spectra", "--psd", &psd, "--speed", "20", "--csv", "--points", "501",
    ]);
    assert_eq!(a, b);
    // The estimate itself in spectra: zero outside the band the profile resolves (Ω from bin 4
    // of 204.8 m segments, 0.1227 rad/m, i.e. ω = 2.454 rad/s at 20 m/s), positive inside.
    let s = ok(&[
        "spectra",
        "--profile",
        p,
        "--speed",
        "20",
        "--csv",
        "--points",
        "2001",
    ]);
    for l in s.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        if v[0] < 2.45 {
            assert_eq!(v[1], 0.0, "{l}");
        } else if v[0] > 2.46 {
            assert!(v[1] > 0.0, "{l}");
        }
    }
}
