//! `kingpin rainflow` and `kingpin fatigue`: the CLI gives the library's cycles and DEL exactly,
//! reads RPC III as it reads CSV, and refuses bad input with exit status 2 naming the flag.
use crate::cli_support;
use crate::close_support::assert_close_abs;
use crate::road_support;
use cli_support::{kingpin, on_profile_ok, run_ok};
use kingpin::fatigue::spectral::{fatigue_table, FatigueOptions};
use kingpin::fatigue::{rainflow, SnOptions};
use kingpin::io::rpc3::{self, ChannelInfo, WriteOptions};
use kingpin::model::Params;
use kingpin::road::IsoClass;
use kingpin::spectral::{Spectral, SpectralOptions};
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-fatigue-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// A random-walk-like load with plateaus, written by the test itself.
fn signal(n: usize) -> Vec<f64> {
    let mut x = 0.0f64;
    let mut state = 12345u64;
    (0..n)
        .map(|i| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            if i % 17 != 0 {
                x += 2000.0 * (u - 0.5);
            }
            (x * 8.0).round() / 8.0
        })
        .collect()
}

fn rows_of(out: &str) -> Vec<(f64, f64, f64)> {
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("range,mean,count"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (v[0], v[1], v[2])
        })
        .collect()
}

#[test]
fn rainflow_csv_and_rpc3_give_the_library_cycles_exactly() {
    let x = signal(20_000);
    let csv = temp("load.csv");
    let text: String = std::iter::once("t,F\n".to_string())
        .chain(
            x.iter()
                .enumerate()
                .map(|(i, v)| format!("{},{v}\n", i as f64 * 1e-3)),
        )
        .collect();
    std::fs::write(&csv, text).unwrap();
    let rsp = temp("load.rsp");
    let wopts = WriteOptions {
        data_type: rpc3::DataType::FloatingPoint,
        ..WriteOptions::default()
    };
    // f32 on disk: the expected cycles are those of the f32-rounded series.
    let x32: Vec<f64> = x.iter().map(|&v| v as f32 as f64).collect();
    rpc3::write_file(
        &rsp,
        1e-3,
        &[ChannelInfo::new("F", "N")],
        x.len() as u64,
        &wopts,
        |j, row| row[0] = x[j as usize],
        |_, _| {},
    )
    .unwrap();
    for (path, series) in [(&csv, &x), (&rsp, &x32)] {
        let sn = SnOptions { k: 3.0, n_ref: 1e6 };
        let (cycles, summary) = rainflow::count(series, sn).unwrap();
        let (code, out, err) = kingpin(&["rainflow", path.to_str().unwrap(), "--k", "3", "--csv"]);
        assert_eq!(code, 0, "{err}");
        let want: Vec<(f64, f64, f64)> = cycles.iter().map(|c| (c.range, c.mean, c.count)).collect();
        assert_eq!(rows_of(&out), want, "{}", path.display());
        assert!(err.contains(&format!("del={}", summary.del())), "{err}");
        assert!(err.contains("DEL = "), "{err}");
    }
}

#[test]
fn fatigue_csv_is_the_library_table_with_the_exact_header() {
    let (code, out, err) = kingpin(&[
        "fatigue", "--road", "B,D", "--speeds", "10,25", "--k", "8", "--csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let p = Params::default();
    let spectral = Spectral::new(&p, SpectralOptions::default()).unwrap();
    let roads: Vec<(String, kingpin::model::Road)> = ["B", "D"]
        .iter()
        .map(|l| (l.to_string(), IsoClass::from_letter(l).unwrap().road()))
        .map(|(l, r)| {
            (
                l,
                kingpin::model::Road {
                    S_d0: r.S_d0,
                    ..p.road
                },
            )
        })
        .collect();
    let opts = FatigueOptions {
        sn: SnOptions { k: 8.0, n_ref: 1e6 },
        ..FatigueOptions::default()
    };
    let rows = fatigue_table(&spectral, &roads, &[10.0, 25.0], &opts).unwrap();
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb")
    );
    let got: Vec<&str> = lines.collect();
    let want: Vec<String> = rows.iter().map(|r| r.csv_row()).collect();
    assert_eq!(got, want);
    let (_, out, _) = kingpin(&["fatigue", "--road", "C", "--speeds", "20", "--C", "1e20", "--csv"]);
    assert_eq!(
        out.lines().next(),
        Some("road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb,D_nb,D_dirlik,D_tb")
    );
}

#[test]
fn bad_input_exits_2_and_names_the_flag_line_or_column() {
    let csv = temp("bad.csv");
    std::fs::write(&csv, "t,F\n0,1\n0.001,nan\n0.002,3\n").unwrap();
    let constant = temp("constant.csv");
    std::fs::write(&constant, "F\n5\n5\n5\n").unwrap();
    let good = temp("good.csv");
    std::fs::write(&good, "F\n1\n-1\n2\n").unwrap();
    let p = |x: &PathBuf| x.to_str().unwrap().to_string();
    let at_line_3 = format!("{}:3: ", csv.display());
    let cases: Vec<(Vec<String>, &str)> = vec![
        // The file and the line, as every file error does.
        (vec!["rainflow".into(), p(&csv)], &at_line_3),
        (
            vec!["rainflow".into(), p(&good), "--column".into(), "G".into()],
            "--column",
        ),
        (vec!["rainflow".into(), p(&good), "--k".into(), "0".into()], "--k"),
        (
            vec!["rainflow".into(), p(&good), "--n-ref".into(), "-1".into()],
            "--n-ref",
        ),
        (vec!["rainflow".into(), p(&temp("missing.csv"))], "missing.csv"),
        (vec!["fatigue".into(), "--k".into(), "-2".into()], "--k"),
        (
            vec!["fatigue".into(), "--duration".into(), "0".into()],
            "--duration",
        ),
        (vec!["fatigue".into(), "--c".into(), "nan".into()], "--c"),
        (vec!["fatigue".into(), "--C".into(), "nan".into()], "--c"),
    ];
    for (args, needle) in cases {
        let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        let (code, _, err) = kingpin(&a);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // A constant signal has no cycles: DEL 0 and a message, not NaN.
    let (code, _, err) = kingpin(&["rainflow", &p(&constant)]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("del=0 "), "{err}");
}

fn csv_fields(line: &str) -> Vec<String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    for ch in line.chars() {
        match ch {
            '"' => quoted = !quoted,
            ',' if !quoted => fields.push(String::new()),
            c => fields.last_mut().unwrap().push(c),
        }
    }
    fields
}

/// `--psd` of class C's S_d0 and w is class C; a measured profile goes through the same moments
/// as `analyze`/`extremes --profile`: its narrow-band DEL at k = 2, 2√2·σ_F·√(ν_0·T/N_ref)
/// (ν_0 T Rayleigh ranges of mean square 8σ², Γ(2) = 1), follows from their σ_F and ν_0.
#[test]
fn fatigue_takes_psd_and_profile_roads() {
    // The rows of a CSV table on stdout, split into fields.
    let rows = |out: String| out.lines().skip(1).map(csv_fields).collect::<Vec<_>>();
    let c = rows(run_ok("fatigue --road C --speeds 10,20 --csv", &[]).0);
    let psd = rows(run_ok("fatigue --psd 16e-6,2 --speeds 10,20 --csv", &[]).0);
    for (a, b) in c.iter().zip(&psd) {
        assert_eq!(b[0], "psd(1.6e-5,2)");
        assert_eq!(a[1..], b[1..]);
    }
    let z = road_support::synthesize(64e-6, 2.0, 1 << 15, 0.05, 3);
    let profile = road_support::write_profile("profile_D.csv", &z, 0.05);
    let f = rows(on_profile_ok("fatigue", &profile, "--speeds 20 --k 2 --csv"));
    let a = rows(on_profile_ok(
        "analyze",
        &profile,
        "--speeds 20 --csv --full-precision",
    ));
    let e = rows(on_profile_ok("extremes", &profile, "--speeds 20 --csv"));
    let sigma: f64 = a[0][2].parse().unwrap();
    let (nu_p_f, nu_p_e): (f64, f64) = (f[0][5].parse().unwrap(), e[0][4].parse().unwrap());
    assert_close_abs(
        format_args!("nu_p {nu_p_f} vs {nu_p_e}"),
        nu_p_f / nu_p_e,
        1.0,
        1e-6,
    );
    let del_nb: f64 = f[0][6].parse().unwrap();
    let nu_0: f64 = e[0][3].parse().unwrap(); // 6 decimals
    let want = 2.0 * 2f64.sqrt() * sigma * (nu_0 * 3600.0 / 1e6).sqrt();
    assert_close_abs(
        format_args!("DEL_nb {del_nb} vs {want}"),
        del_nb / want,
        1.0,
        1e-6,
    );
    assert!(f[0][0].starts_with("profile("), "{:?}", f[0][0]);
}
