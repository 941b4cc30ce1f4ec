//! RPC III from the library, until the `kingpin` CLI writes it (tests/python/test_rpc3.py
//! uses this; see docs/rpc3.md):
//!
//!   rpc3 drive --road C --speed 20 --seed 7 [--duration S] [--dt S] [--float] [--drive] -o FILE
//!       writes zeta_1..zeta_6, F, F_total of the drive file of `kingpin realize` (same rows)
//!   rpc3 dump FILE
//!       prints DELTA_T, DATA_TYPE, then a CSV: channel names, units, SCALE, then every point
//!       (shortest round-trip text); errors go to stderr with exit status 2
use kingpin::model::Params;
use kingpin::realize::drive_rpc3::DriveRpc3;
use kingpin::realize::RealizeOptions;
use kingpin::road::IsoClass;
use kingpin::rpc3::{self, DataType, TimeType, WriteOptions};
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

fn drive(args: &[String]) -> Result<String, String> {
    let letter = value(args, "--road").ok_or("--road is required")?;
    let road = IsoClass::from_letter(letter).ok_or(format!("--road: unknown class {letter:?}"))?;
    let v = number(args, "--speed")?.ok_or("--speed is required")?;
    let seed: u64 = value(args, "--seed")
        .ok_or("--seed is required")?
        .parse()
        .map_err(|_| "--seed: not an integer")?;
    let out = value(args, "-o").ok_or("-o FILE is required")?;
    let mut params = Params::default();
    params.road.S_d0 = road.S_d0();
    params.v = v;
    let opts = RealizeOptions {
        seed,
        ..Default::default()
    };
    let dt = number(args, "--dt")?.unwrap_or(0.001);
    let file = DriveRpc3::new(&params, &opts, number(args, "--duration")?, dt).map_err(|e| e.to_string())?;
    let wopts = WriteOptions {
        data_type: if args.iter().any(|a| a == "--float") {
            DataType::FloatingPoint
        } else {
            DataType::ShortInteger
        },
        time_type: if args.iter().any(|a| a == "--drive") {
            TimeType::Drive
        } else {
            TimeType::Response
        },
        ..Default::default()
    };
    file.write_file(Path::new(out), &wopts, |_, _| {})
        .map_err(|e| e.to_string())?;
    Ok(format!(
        "wrote {out}: {} rows of {} channels\n",
        file.rows(),
        DriveRpc3::channel_info().len()
    ))
}

fn dump(args: &[String]) -> Result<String, String> {
    let path = args.first().ok_or("dump FILE")?;
    let f = rpc3::read_file(Path::new(path)).map_err(|e| e.to_string())?;
    let mut s = format!("DELTA_T,{:e}\nDATA_TYPE,{}\n", f.delta_t, f.data_type.keyword());
    let join = |g: &dyn Fn(&rpc3::Channel) -> String| f.channels.iter().map(g).collect::<Vec<_>>().join(",");
    s.push_str(&join(&|c| c.name.clone()));
    s.push('\n');
    s.push_str(&join(&|c| c.units.clone()));
    s.push('\n');
    s.push_str(&join(&|c| format!("{:e}", c.scale)));
    s.push('\n');
    for j in 0..f.len() {
        s.push_str(&join(&|c| format!("{:e}", c.values[j])));
        s.push('\n');
    }
    Ok(s)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(|s| s.as_str()) {
        Some("drive") => drive(&args[1..]),
        Some("dump") => dump(&args[1..]),
        _ => Err("usage: rpc3 drive ... -o FILE | rpc3 dump FILE".into()),
    };
    match result {
        Ok(s) => {
            use std::io::Write;
            let _ = std::io::stdout().lock().write_all(s.as_bytes());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("rpc3: {e}");
            ExitCode::from(2)
        }
    }
}
