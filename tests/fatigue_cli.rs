//! `kingpin rainflow` and `kingpin fatigue`: the CLI gives the library's cycles and DEL exactly,
//! reads RPC III as it reads CSV, and refuses bad input with exit status 2 naming the flag.
use kingpin::fatigue::spectral::{fatigue_table, FatigueOptions};
use kingpin::fatigue::{rainflow, SnOptions};
use kingpin::model::Params;
use kingpin::road::IsoClass;
use kingpin::rpc3::{self, ChannelInfo, WriteOptions};
use kingpin::spectral::{Spectral, SpectralOptions};
use std::path::PathBuf;
mod cli_support;
use cli_support::kingpin;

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
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["rainflow".into(), p(&csv)], "line 3"),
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
        (vec!["fatigue".into(), "--C".into(), "nan".into()], "--C"),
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
