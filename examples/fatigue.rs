//! Fatigue from the library for the Python tests (tests/python/test_fatigue.py and
//! test_fmu_fatigue.py; `spectral --set NAME=VALUE` sets any model parameter). Users run
//! `kingpin rainflow` and `kingpin fatigue` (see docs/fatigue.md):
//!
//!   fatigue rainflow FILE [--column NAME] [--k K] [--n-ref N] [--bins B]
//!       stdout: `range,mean,count`, one row per cycle (with --bins the B×B matrix);
//!       stderr: the summary, then `totals: sum_n_sk=… del=… cycles=… max_range=…`
//!   fatigue spectral --road C --speed 20 [--k K] [--n-ref N] [--duration S] [--C C]
//!                    [--f-max HZ] [--set NAME=VALUE]...
//!       stdout: `road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb` (+ `D_…` with --C)
//!   Errors go to stderr with exit status 2.
use kingpin::fatigue::spectral::{fatigue_table, write_csv, FatigueOptions};
use kingpin::fatigue::{RainflowOptions, SnOptions};
use kingpin::io::column::{rainflow_file, DEFAULT_COLUMN};
use kingpin::model::Params;
use kingpin::road::IsoClass;
use kingpin::spectral::{Spectral, SpectralOptions};
use std::path::Path;
use std::process::ExitCode;

fn value<'a>(args: &'a [String], flag: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1))
        .map(|s| s.as_str())
}

fn number(args: &[String], flag: &str) -> Result<Option<f64>, String> {
    value(args, flag)
        .map(|s| {
            s.parse::<f64>()
                .map_err(|_| format!("{flag}: {s:?} is not a number"))
        })
        .transpose()
}

fn sn(args: &[String]) -> Result<SnOptions, String> {
    let d = SnOptions::default();
    Ok(SnOptions {
        k: number(args, "--k")?.unwrap_or(d.k),
        n_ref: number(args, "--n-ref")?.unwrap_or(d.n_ref),
    })
}

fn rainflow(args: &[String]) -> Result<(), String> {
    let file = args.first().ok_or("rainflow: FILE is required")?;
    let bins = value(args, "--bins")
        .map(|s| {
            s.parse::<usize>()
                .map_err(|_| format!("--bins: {s:?} is not a count"))
        })
        .transpose()?;
    let opts = RainflowOptions { sn: sn(args)?, bins };
    let column = value(args, "--column").unwrap_or(DEFAULT_COLUMN);
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let s = rainflow_file(Path::new(file), column, &opts, Some(&mut out)).map_err(|e| e.to_string())?;
    drop(out);
    eprintln!("{s}");
    eprintln!(
        "totals: sum_n_sk={} del={} cycles={} max_range={} max_residue={}",
        s.sum_n_sk,
        s.del(),
        s.cycles(),
        s.max_range,
        s.max_residue
    );
    Ok(())
}

fn spectral(args: &[String]) -> Result<(), String> {
    let letter = value(args, "--road").ok_or("--road is required")?;
    let road = IsoClass::from_letter(letter)
        .ok_or(format!("--road: unknown class {letter:?}"))?
        .road();
    let v = number(args, "--speed")?.ok_or("--speed is required")?;
    let mut params = Params {
        road,
        v,
        ..Params::default()
    };
    for (i, a) in args.iter().enumerate() {
        if a == "--set" {
            let kv = args.get(i + 1).ok_or("--set NAME=VALUE")?;
            let (name, x) = kv
                .split_once('=')
                .ok_or(format!("--set: {kv:?} is not NAME=VALUE"))?;
            let x: f64 = x
                .parse()
                .map_err(|_| format!("--set {name}: {x:?} is not a number"))?;
            let f = Params::FIELDS
                .iter()
                .find(|f| f.name == name)
                .ok_or(format!("--set: unknown parameter {name:?}"))?;
            (f.set)(&mut params, x);
        }
    }
    let d = FatigueOptions::default();
    let opts = FatigueOptions {
        sn: sn(args)?,
        duration: number(args, "--duration")?.unwrap_or(d.duration),
        c: number(args, "--C")?,
    };
    let sopts = SpectralOptions {
        f_max: number(args, "--f-max")?.unwrap_or(SpectralOptions::default().f_max),
        ..SpectralOptions::default()
    };
    let spectral = Spectral::new(&params, sopts).map_err(|e| e.to_string())?;
    let rows =
        fatigue_table(&spectral, &[(letter.to_string(), road)], &[v], &opts).map_err(|e| e.to_string())?;
    write_csv(std::io::stdout().lock(), &rows, &opts).map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(|s| s.as_str()) {
        Some("rainflow") => rainflow(&args[1..]),
        Some("spectral") => spectral(&args[1..]),
        _ => Err("usage: fatigue rainflow FILE [...] | fatigue spectral --road C --speed V [...]".into()),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fatigue: {e}");
            ExitCode::from(2)
        }
    }
}
