//! `--psd S_d0,w` wherever `--road CLASS` is: class C's S_d0 and w give class C's numbers to the
//! last digit in analyze, extremes, spectra and realize; other roads follow eq. (63) (σ_F ∝
//! √S_d0); errors name the flag. And the fitted line of a profile (`--use-fit`) is the same
//! road as `--psd` with the fitted S_d0, w printed by `kingpin road --csv`.
use crate::cli_support;
use crate::close_support::assert_close_abs;
use crate::road_support;
use cli_support::{analyze_sigma_f, on_profile_ok, run_ok, run_refused};
use road_support::{synthesize, tmp, write_profile};

/// The stdout of `kingpin` with the words of `line`, which must exit 0.
fn ok(line: &str) -> String {
    run_ok(line, &[]).0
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
    let a = ok(&format!(
        "analyze --road C --speeds {speeds} --csv --full-precision"
    ));
    let b = ok(&format!(
        "analyze --psd 16e-6,2 --speeds {speeds} --csv --full-precision"
    ));
    assert_eq!(strip_road(&a), strip_road(&b));
    assert!(
        b.lines().nth(1).unwrap().starts_with("\"psd(1.6e-5,2)\",5.0,"),
        "{b}"
    );
    let a = ok(&format!("extremes --road C --speeds {speeds} --csv"));
    let b = ok(&format!("extremes --psd 1.6e-5,2.0 --speeds {speeds} --csv"));
    assert_eq!(strip_road(&a), strip_road(&b));
    let a = ok("spectra --road C --speed 20 --csv --points 2001");
    let b = ok("spectra --psd 16e-6,2 --speed 20 --csv --points 2001");
    assert_eq!(a, b);
    let (fa, fb) = (tmp("c.rsp"), tmp("psd.rsp"));
    run_ok("realize --road C --speed 20 --seed 3 --rpc-float -o", &[&fa]);
    run_ok("realize --psd 16e-6,2 --speed 20 --seed 3 --rpc-float -o", &[&fb]);
    assert_eq!(std::fs::read(&fa).unwrap(), std::fs::read(&fb).unwrap());
}

#[test]
fn psd_scales_and_bends_as_eq_63() {
    let sigma = |psd: &str| {
        analyze_sigma_f(&ok(&format!(
            "analyze --psd {psd} --speeds 20 --csv --full-precision"
        )))
    };
    // σ_F ∝ √S_d0 for a fixed w.
    let (s1, s4) = (sigma("1e-5,2.5"), sigma("4e-5,2.5"));
    assert_close_abs(format_args!("{s1} {s4}"), s4 / s1, 2.0, 1e-12);
    // A steeper road with the same S_d0 at 1 rad/m has more long waves: more body motion.
    assert!(sigma("16e-6,3") > sigma("16e-6,2"));
}

#[test]
fn psd_errors_name_the_flag_and_exit_2() {
    for (line, want) in [
        ("analyze --psd x,2", "--psd"),
        ("analyze --psd 16e-6", "--psd"),
        ("analyze --psd -1e-6,2", "--psd"),
        ("analyze --psd 1e-6,nan", "--psd"),
        ("analyze --psd 1e-6,2,3", "--psd"),
        ("analyze --psd 1e-6,2 --road C", "--psd"),
        ("spectra --psd 1e-6,0 --speed 20 --csv", "--psd"),
        (
            "realize --psd 1e-6,2 --road C --speed 20 --seed 1 -o x.csv",
            "--psd",
        ),
        ("realize --speed 20 --seed 1 -o x.csv", "--road"),
        ("analyze --use-fit", "--profile"),
    ] {
        run_refused(line, &[], &[want]);
    }
}

#[test]
fn use_fit_is_the_psd_road_of_the_fitted_line() {
    let dx = 0.05;
    let z = synthesize(64e-6, 2.2, 40_000, dx, 17);
    let path = write_profile("fit.csv", &z, dx);
    let row = on_profile_ok("road", &path, "--csv");
    let f: Vec<&str> = row.lines().nth(1).unwrap().split(',').collect();
    let psd = format!("{},{}", f[0], f[1]);
    for cmd in ["analyze", "extremes"] {
        let a = on_profile_ok(cmd, &path, "--use-fit --speeds 10,20 --csv");
        let b = ok(&format!("{cmd} --psd {psd} --speeds 10,20 --csv"));
        assert_eq!(strip_road(&a), strip_road(&b), "{cmd}");
        assert!(a.lines().nth(1).unwrap().starts_with("fit(fit.csv),10,"), "{a}");
    }
    let a = on_profile_ok("spectra", &path, "--use-fit --speed 20 --csv --points 501");
    let b = ok(&format!("spectra --psd {psd} --speed 20 --csv --points 501"));
    assert_eq!(a, b);
    // The estimate itself in spectra: zero outside the band the profile resolves (Ω from bin 4
    // of 204.8 m segments, 0.1227 rad/m, i.e. ω = 2.454 rad/s at 20 m/s), positive inside.
    let s = on_profile_ok("spectra", &path, "--speed 20 --csv --points 2001");
    for l in s.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        if v[0] < 2.45 {
            assert_eq!(v[1], 0.0, "{l}");
        } else if v[0] > 2.46 {
            assert!(v[1] > 0.0, "{l}");
        }
    }
}
