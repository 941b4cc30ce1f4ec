//! The library's RPC III reader as a tool (tests/python/test_rpc3.py uses it on files other
//! writers made; see docs/rpc3.md). `kingpin realize -o FILE.rsp` writes RPC III.
//!
//!   rpc3 dump FILE
//!       prints DELTA_T, DATA_TYPE, then a CSV: channel names, units, SCALE, then every point
//!       (shortest round-trip text); errors go to stderr with exit status 2
use kingpin::io::rpc3;
use std::path::Path;
use std::process::ExitCode;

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
        Some("dump") => dump(&args[1..]),
        _ => Err("usage: rpc3 dump FILE".into()),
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
