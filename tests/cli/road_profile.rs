//! `kingpin road --profile`: profiles synthesized here (a sum of cosines with random phases on
//! the PSD of eq. (63), summed by an inverse FFT: independent of the crate's generator and of
//! its Welch code) are classified into their ISO 8608 class, with S_d0 and w recovered; bad
//! profiles exit with status 2 and name file:line; the profile as a road in analyze.
use crate::cli_support;
use crate::close_support::assert_close_abs;
use crate::road_support;
use cli_support::{analyze_sigma_f, on_profile, on_profile_ok, run_ok};
use road_support::{synthesize, tmp, write_profile};
use std::f64::consts::PI;
use std::path::Path;

/// `kingpin road --profile FILE --csv EXTRA...`: (S_d0, w, class, length, dx).
fn road_csv(path: &Path, extra: &str) -> (f64, f64, String, f64, f64) {
    let out = on_profile_ok("road", path, &format!("--csv {extra}"));
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 2, "{out}");
    assert_eq!(lines[0], "S_d0,w,iso_class,length_m,dx_m");
    let f: Vec<&str> = lines[1].split(',').collect();
    (
        f[0].parse().unwrap(),
        f[1].parse().unwrap(),
        f[2].to_string(),
        f[3].parse().unwrap(),
        f[4].parse().unwrap(),
    )
}

#[test]
fn classes_b_c_d_recovered_on_2_km_for_10_seeds() {
    let (n, dx) = (40_000, 0.05);
    // Class means 4^(k−1)·1e-6 (B = 4e-6, C = 16e-6, D = 64e-6), w = 2.
    for (class, s_d0) in [("B", 4e-6), ("C", 16e-6), ("D", 64e-6)] {
        for seed in 0..10u64 {
            let z = synthesize(s_d0, 2.0, n, dx, 1000 * seed + s_d0.to_bits() % 997);
            let path = write_profile(&format!("{class}{seed}.csv"), &z, dx);
            let (fit_s, fit_w, fit_class, length, fit_dx) = road_csv(&path, "");
            assert_close_abs(
                format_args!("class {class} seed {seed}: S_d0 = {fit_s:e}, true {s_d0:e}"),
                fit_s / s_d0,
                1.0,
                0.15,
            );
            assert_close_abs(
                format_args!("class {class} seed {seed}: w = {fit_w}"),
                fit_w,
                2.0,
                0.15,
            );
            assert_eq!(fit_class, class, "seed {seed}: S_d0 = {fit_s:e}");
            assert_close_abs(format_args!("{length}"), length, (n - 1) as f64 * dx, 1e-9);
            assert_close_abs(format_args!("{fit_dx}"), fit_dx, dx, 1e-12);
            std::fs::remove_file(&path).unwrap();
        }
    }
}

#[test]
fn another_exponent_and_the_class_between_means() {
    let (n, dx) = (40_000, 0.05);
    // w = 2.5 and 1.6: the fit follows the slope, not the ISO default.
    for (w, seed) in [(2.5, 7u64), (1.6, 8)] {
        let z = synthesize(16e-6, w, n, dx, seed);
        let path = write_profile(&format!("w{w}.csv"), &z, dx);
        let (s, fw, class, _, _) = road_csv(&path, "");
        assert_close_abs(format_args!("w {w}: S_d0 = {s:e}"), s / 16e-6, 1.0, 0.15);
        assert_close_abs(format_args!("w {w}: fitted {fw}"), fw, w, 0.15);
        assert_eq!(class, "C");
    }
    // C's upper bound is 4^1.5·1e-6 = 32e-6 (geometric, not the arithmetic midpoint 40e-6 of
    // the means 16e-6 and 64e-6): 28e-6 is C, 37e-6 is D.
    for (s_d0, want) in [(28e-6, "C"), (37e-6, "D")] {
        let z = synthesize(s_d0, 2.0, 200_000, dx, 3);
        let path = write_profile("between.csv", &z, dx);
        let (s, _, class, _, _) = road_csv(&path, "");
        assert_eq!(class, want, "S_d0 {s_d0:e}: fitted {s:e}");
    }
}

#[test]
fn psd_csv_prints_the_estimate_and_the_fit_per_bin() {
    let dx = 0.05;
    let z = synthesize(16e-6, 2.0, 40_000, dx, 11);
    let path = write_profile("psd.csv", &z, dx);
    let out = on_profile_ok("road", &path, "--psd --csv --segment 51.2");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "Omega,S_d,S_d_fit");
    // 51.2 m = 1024 samples: bins 1 … 512 of ΔΩ = 2π/51.2 rad/m.
    assert_eq!(lines.len(), 1 + 512);
    let (s_d0, w, ..) = road_csv(&path, "--segment 51.2");
    // Parseval on the estimate: Σ S_d ΔΩ over every bin ≈ the sample variance, which is
    // ∫ S_d dΩ of the synthesis (the long waves beyond a segment are partly removed with the
    // segment mean, so only the resolved bins are compared with the formula below).
    for l in &lines[1..] {
        let f: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        assert!(f[1] >= 0.0 && f[1].is_finite());
        let fit = s_d0 * f[0].powf(-w);
        assert_close_abs(format_args!("{l}"), f[2] / fit, 1.0, 1e-12);
        // Inside the resolved band the estimate follows the synthesis within its noise.
        let omega = f[0];
        if omega > 4.0 * 2.0 * PI / 51.2 && omega < 0.8 * PI / dx {
            let truth = 16e-6 * omega.powf(-2.0);
            assert_close_abs(
                format_args!("{l}: truth {truth:e}"),
                (f[1] / truth).ln(),
                0.0,
                0.6,
            );
        }
    }
}

#[test]
fn the_text_report_names_class_band_and_segments() {
    let dx = 0.05;
    let z = synthesize(64e-6, 2.0, 40_000, dx, 5);
    let path = write_profile("text.csv", &z, dx);
    let out = on_profile_ok("road", &path, "");
    assert!(out.contains("ISO 8608 D"), "{out}");
    assert!(out.contains("18 segments of 4096 samples (204.8 m)"), "{out}");
}

/// `kingpin road --profile FILE --csv` of a file holding `text` exits 2 with every one of
/// `want` in stderr, and so does the file as the road of `analyze`.
fn expect_error(name: &str, text: &str, want: &[&str]) {
    let path = tmp(name);
    std::fs::write(&path, text).unwrap();
    let (code, out, err) = on_profile("road", &path, "--csv");
    assert_eq!(code, 2, "{name}: {out}{err}");
    assert!(out.is_empty(), "{name}: {out}");
    assert!(!err.contains("panicked"), "{err}");
    for w in want {
        assert!(err.contains(w), "{name}: {err:?} lacks {w:?}");
    }
    // The same profile as the road of analyze: the same error, exit 2.
    let (code, _, err2) = on_profile("analyze", &path, "--speeds 20 --csv");
    assert_eq!(code, 2, "{err2}");
    assert!(err2.contains(want[0]), "{err2}");
}

fn rows(n: usize, dx: f64) -> String {
    let mut s = String::from("x,z\n");
    for i in 0..n {
        s.push_str(&format!("{},{}\n", i as f64 * dx, (i as f64 * 0.37).sin() * 1e-3));
    }
    s
}

#[test]
fn bad_profiles_exit_2_naming_file_and_line() {
    let good = rows(40_000, 0.05);
    let lines: Vec<String> = good.lines().map(str::to_string).collect();
    // Line numbers are 1-based and count the header: data row i is line i + 2.
    let with = |line: usize, text: &str| {
        let mut l = lines.clone();
        l[line - 1] = text.to_string();
        l.join("\n")
    };
    let nan = with(101, "4.95,NaN");
    let inf = with(102, "5,inf");
    let back = with(1000, "1.0,0.0");
    let gap = with(500, "24.93,0.0");
    let garbage = with(7, "0.25;0.1");
    let text = with(8, "0.3,abc");
    for (name, t, want) in [
        (
            "nan.csv",
            nan.as_str(),
            vec!["nan.csv:101:", "z = NaN is not finite"],
        ),
        ("inf.csv", inf.as_str(), vec!["inf.csv:102:", "not finite"]),
        (
            "back.csv",
            back.as_str(),
            vec!["back.csv:1000:", "does not increase"],
        ),
        (
            "gap.csv",
            gap.as_str(),
            vec!["gap.csv:500:", "1e-6 relative", "--resample"],
        ),
        (
            "garbage.csv",
            garbage.as_str(),
            vec!["garbage.csv:7:", "two fields"],
        ),
        ("text.csv", text.as_str(), vec!["text.csv:8:", "not a number"]),
        ("empty.csv", "", vec!["empty.csv: empty file"]),
        ("header.csv", "x,y\n0,0\n", vec!["header.csv:1:", "x,z"]),
        ("few.csv", "x,z\n0,0\n1,0\n", vec!["few.csv: only 2 data rows"]),
    ] {
        expect_error(name, t, &want);
    }
    // 40 m at 2 m spacing: one segment of 16 samples resolves Ω in [0.785, 1.257] rad/m only,
    // 3 Welch bins: too few for the band.
    expect_error(
        "short.csv",
        &rows(21, 2.0),
        &["short.csv:", "too short or too coarse for the band"],
    );
}

#[test]
fn resample_interpolates_an_irregular_profile() {
    // x with a varying step: refused without --resample, accepted with it.
    let dx = 0.05;
    let z = synthesize(16e-6, 2.0, 40_000, dx, 21);
    let mut s = String::from("x,z\n");
    for (i, zi) in z.iter().enumerate() {
        // Every other row dropped in the second half: the step doubles there.
        if i > 20_000 && i % 2 == 1 {
            continue;
        }
        s.push_str(&format!("{:?},{zi:?}\n", i as f64 * dx));
    }
    let path = tmp("irregular.csv");
    std::fs::write(&path, &s).unwrap();
    let (code, _, err) = on_profile("road", &path, "--csv");
    assert_eq!(code, 2);
    assert!(err.contains("irregular.csv:20003:"), "{err}");
    let (s_d0, w, class, _, rdx) = road_csv(&path, "--resample 0.05");
    assert_eq!(rdx, 0.05);
    assert_eq!(class, "C");
    // The coarse half loses its shortest waves to linear interpolation: w rises a little.
    assert_close_abs(format_args!("S_d0 {s_d0:e} / 16e-6"), s_d0 / 16e-6, 1.0, 0.15);
    assert_close_abs("w", w, 2.0, 0.15);
    for bad in ["0", "-1", "nan"] {
        let (code, _, err) = on_profile("road", &path, &format!("--resample {bad}"));
        assert_eq!(code, 2);
        assert!(err.contains("--resample"), "{err}");
    }
    let (code, _, err) = on_profile("road", &path, "--resample 0.05 --segment 0.1");
    assert_eq!(code, 2);
    assert!(err.contains("--segment"), "{err}");
}

/// The analysis of the profile as the road: the Welch estimate (interpolated between bins)
/// and the fitted line give σ_F of the PSD it was synthesized from. 20 km of class C with
/// 1000 m segments, so the estimate resolves all of [L_min, L_max] = [0.1, 100] m.
#[test]
fn analyze_with_the_profile_gives_sigma_f_of_its_psd() {
    let dx = 0.05;
    let z = synthesize(16e-6, 2.0, 400_000, dx, 99);
    let path = write_profile("c20km.csv", &z, dx);
    let sigma = |out: String| analyze_sigma_f(&out);
    let analyze = |rest: &str| on_profile_ok("analyze", &path, &format!("--speeds 20 --csv {rest}"));
    let class_c = sigma(run_ok("analyze --speeds 20 --csv --full-precision --road C", &[]).0);
    let est = sigma(analyze("--full-precision --segment 1000"));
    let fit = sigma(analyze("--full-precision --segment 1000 --use-fit"));
    assert_close_abs(
        format_args!("estimate {est} vs class C {class_c}"),
        est / class_c,
        1.0,
        0.03,
    );
    assert_close_abs(
        format_args!("fit {fit} vs class C {class_c}"),
        fit / class_c,
        1.0,
        0.03,
    );
    // The label says which road it was.
    let out = analyze("--segment 1000");
    assert!(
        out.lines().nth(1).unwrap().starts_with("profile(c20km.csv),20,"),
        "{out}"
    );
    // With the default 204.8 m segments the wavelengths above 51.2 m are not resolved (the
    // estimate is 0 there), which at 20 m/s lies below the body modes: σ_F stays close.
    let short = sigma(analyze("--full-precision"));
    assert_close_abs(
        format_args!("default segment {short} vs class C {class_c}"),
        short / class_c,
        1.0,
        0.03,
    );
}

/// A constant grade is a line in every Welch segment, and each segment's least-squares line is
/// removed (as `scipy.signal.welch(detrend='linear')`): 1 % and 3 % added to 4 km of class B
/// leave the class, S_d0 (within 5 %) and σ_F of analyze, and the DELs of fatigue, with
/// `--profile` (within 1 %) as they were. (With each segment's mean removed only, 1 % added
/// 27 % to S_d0, 3 % made it class C and σ_F 6.6 % larger.)
#[test]
fn a_constant_grade_changes_neither_the_class_nor_s_d0_nor_sigma_f() {
    let (n, dx) = (80_000, 0.05);
    let z = synthesize(4e-6, 2.0, n, dx, 77);
    let graded = |g: f64| -> Vec<f64> {
        z.iter()
            .enumerate()
            .map(|(i, zi)| zi + g * i as f64 * dx)
            .collect()
    };
    // The `column` of the one row of the table that `cmd --profile p rest` prints.
    let cell = |cmd: &str, p: &Path, rest: &str, column: &str| -> f64 {
        let out = on_profile_ok(cmd, p, rest);
        let mut lines = out.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let row: Vec<&str> = lines.next().unwrap().split(',').collect();
        let k = header
            .iter()
            .position(|h| *h == column)
            .unwrap_or_else(|| panic!("{header:?}"));
        row[k].parse().unwrap()
    };
    let sigma = |p: &Path| cell("analyze", p, "--speeds 20 --csv --full-precision", "sigma_F");
    let del = |p: &Path| cell("fatigue", p, "--speeds 20 --csv", "DEL_dirlik");
    let flat = write_profile("grade0.csv", &graded(0.0), dx);
    let (s0, w0, class0, _, _) = road_csv(&flat, "");
    assert_eq!(class0, "B", "S_d0 = {s0:e}");
    let (sigma0, del0) = (sigma(&flat), del(&flat));
    for g in [0.01, 0.03] {
        let path = write_profile(&format!("grade{g}.csv"), &graded(g), dx);
        let (s, w, class, _, _) = road_csv(&path, "");
        eprintln!("grade {g}: S_d0 = {s:e} (flat {s0:e}), w = {w} (flat {w0})");
        assert_eq!(class, "B", "grade {g}: S_d0 = {s:e}");
        assert_close_abs(
            format_args!("grade {g}: S_d0 = {s:e}, flat {s0:e}"),
            s / s0,
            1.0,
            0.05,
        );
        let sg = sigma(&path);
        assert_close_abs(
            format_args!("grade {g}: sigma_F = {sg}, flat {sigma0}"),
            sg / sigma0,
            1.0,
            0.01,
        );
        let d = del(&path);
        assert_close_abs(
            format_args!("grade {g}: DEL = {d}, flat {del0}"),
            d / del0,
            1.0,
            0.01,
        );
    }
}

/// An ASCII profile typed by hand (`.txt`: the columns reader): `%` and `#` comments, blank
/// lines, a header, tabs and runs of spaces, CRLF and LF mixed, exponents; `--print-profile`
/// gives its nine points as typed.
#[test]
fn an_ascii_profile_with_comments_blank_lines_a_header_and_crlf() {
    let text = "% exported by a profilometer\r\n\
                # track: left\r\n\
                \r\n\
                x\tz\r\n\
                0\t0.001\r\n\
                \x20 0.5   -0.002\r\n\
                1.0 3e-3\n\
                % a comment between rows\r\n\
                1.5\t\t0\r\n\
                \r\n\
                2.0 -1.5E-3\r\n\
                2.5 0.0005\r\n\
                3.0\t2e-4\n\
                3.5 -0.004\r\n\
                4.0 0.0025\r\n";
    let path = tmp("typed.txt");
    std::fs::write(&path, text).unwrap();
    let out = on_profile_ok("road", &path, "--print-profile");
    assert_eq!(
        out,
        "x,z\n0.0,0.001\n0.5,-0.002\n1.0,0.003\n1.5,0.0\n2.0,-0.0015\n2.5,0.0005\n3.0,0.0002\n\
         3.5,-0.004\n4.0,0.0025\n"
    );
    // .dat and .asc (any case) are the same reader; without the header too.
    for name in ["typed.dat", "typed.ASC"] {
        let path = tmp(name);
        std::fs::write(&path, text.replace("x\tz\r\n", "")).unwrap();
        assert_eq!(on_profile_ok("road", &path, "--print-profile"), out, "{name}");
    }
}

#[test]
fn bad_ascii_profiles_exit_2_naming_file_and_line() {
    // Line i + 2 holds point i (a header on line 1).
    let good: Vec<String> = std::iter::once("x z".to_string())
        .chain((0..40_000).map(|i| format!("{}\t{}", i as f64 * 0.05, (i as f64 * 0.37).sin() * 1e-3)))
        .collect();
    let with = |line: usize, text: &str| {
        let mut l = good.clone();
        l[line - 1] = text.to_string();
        l.join("\r\n")
    };
    for (name, t, want) in [
        (
            "word.txt",
            with(9, "0.35 abc"),
            vec!["word.txt:9:", "z = \"abc\" is not a number"],
        ),
        (
            "words.txt",
            with(10, "end of data"),
            vec!["words.txt:10:", "found 3 in"],
        ),
        (
            "three.dat",
            with(11, "0.45 0.0 0.1"),
            vec!["three.dat:11:", "two columns x z", "found 3"],
        ),
        (
            "back.asc",
            with(1000, "1.0 0.0"),
            vec!["back.asc:1000:", "does not increase"],
        ),
        (
            "gap.txt",
            with(500, "24.93 0.0"),
            vec!["gap.txt:500:", "1e-6 relative", "--resample"],
        ),
        (
            "nan.txt",
            with(101, "4.95 NaN"),
            vec!["nan.txt:101:", "z = NaN is not finite"],
        ),
        (
            "comma.txt",
            with(2, "0,0.001"),
            vec!["comma.txt:2:", "found 1", "extension .csv"],
        ),
        // A header is the first line only: a second one is a line without numbers.
        (
            "header2.txt",
            with(2, "x z"),
            vec!["header2.txt:2:", "x = \"x\" is not a number"],
        ),
        (
            "empty.txt",
            "% nothing\n\n".to_string(),
            vec!["empty.txt: only 0 data rows"],
        ),
    ] {
        expect_error(name, &t, &want);
    }
    // --track-* is for OpenCRG only, and names the format it was given.
    let path = tmp("track.txt");
    std::fs::write(&path, good.join("\n")).unwrap();
    let (code, _, err) = on_profile("road", &path, "--csv --track-offset 0.5");
    assert_eq!(code, 2);
    assert!(err.contains("not the ASCII file"), "{err}");
}
