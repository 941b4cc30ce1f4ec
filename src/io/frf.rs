//! The `.frf` file: a rig's frequency response matrix as `kingpin frf` writes it (docs/rig.md,
//! "The .frf format"). Text, one keyword per header line, then one line per frequency; every
//! number in the shortest form that reads back to the same double, so a file read back is
//! the FRF written, bit for bit. Errors name the file and the line.

use crate::io::atomic::atomic_write;
use crate::rig::frf::{Frf, FrfChannel};
use crate::C64;
use nalgebra::DMatrix;
use std::io::Write;
use std::path::Path;

/// The first line of every `.frf` file.
pub const MAGIC: &str = "KINGPIN_FRF 1";

/// Writes `frf` to `path` atomically (as `path.partial`, renamed when complete).
pub fn write_frf(path: &Path, frf: &Frf) -> Result<(), String> {
    let file = path.display().to_string();
    for c in frf.drives.iter().chain(&frf.responses) {
        if c.name.trim().is_empty() || c.name.contains(['\n', '\r']) || c.name != c.name.trim() {
            return Err(format!(
                "{file}: channel name {:?} cannot be written (empty, a line break or outer spaces)",
                c.name
            ));
        }
        if c.units.chars().any(char::is_whitespace) {
            return Err(format!(
                "{file}: channel {}: the unit {:?} holds a space",
                c.name, c.units
            ));
        }
    }
    let unit = |u: &str| {
        if u.is_empty() {
            "-".to_string()
        } else {
            u.to_string()
        }
    };
    atomic_write(path, |w| -> std::io::Result<()> {
        writeln!(w, "{MAGIC}")?;
        writeln!(w, "DELTA_T {:?}", frf.dt)?;
        writeln!(w, "SEGMENT {}", frf.segment)?;
        writeln!(w, "AVERAGES {}", frf.averages)?;
        writeln!(w, "WINDOW hann")?;
        writeln!(w, "OVERLAP 0.5")?;
        writeln!(w, "BAND {:?} {:?}", frf.band.0, frf.band.1)?;
        writeln!(w, "DRIVES {}", frf.drives.len())?;
        for (j, c) in frf.drives.iter().enumerate() {
            writeln!(w, "DRIVE {} {} {}", j + 1, unit(&c.units), c.name)?;
        }
        writeln!(w, "RESPONSES {}", frf.responses.len())?;
        for (i, c) in frf.responses.iter().enumerate() {
            writeln!(w, "RESPONSE {} {} {}", i + 1, unit(&c.units), c.name)?;
        }
        writeln!(w, "FREQUENCIES {}", frf.freqs.len())?;
        writeln!(w, "COLUMNS f re(H[i,j]) im(H[i,j]) for i in responses for j in drives, then coh[i] for i in responses")?;
        writeln!(w, "DATA")?;
        for k in 0..frf.freqs.len() {
            write!(w, "{:?}", frf.freqs[k])?;
            for i in 0..frf.responses.len() {
                for j in 0..frf.drives.len() {
                    let z = frf.h[k][(i, j)];
                    write!(w, " {:?} {:?}", z.re, z.im)?;
                }
            }
            for g in &frf.coherence[k] {
                write!(w, " {g:?}")?;
            }
            writeln!(w)?;
        }
        Ok(())
    })
    .map_err(|e| format!("{file}: cannot write: {}", e.into_error(|e| e)))
}

/// Reads a `.frf` file.
pub fn read_frf(path: &Path) -> Result<Frf, String> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{file}: cannot read: {e}"))?;
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    let at = |n: usize, m: String| format!("{file}:{n}: {m}");
    match lines.next() {
        Some((_, l)) if l.trim() == MAGIC => {}
        _ => {
            return Err(format!(
                "{file}:1: not a .frf file (the first line must be {MAGIC:?})"
            ))
        }
    }
    let mut dt = None;
    let mut segment = None;
    let mut averages = 0usize;
    let mut band = None;
    let mut drives = Vec::new();
    let mut responses = Vec::new();
    let mut n_drives = None;
    let mut n_responses = None;
    let mut n_freqs = None;
    let mut data_line = 0;
    for (n, line) in lines.by_ref() {
        let line = line.trim_end();
        let (key, rest) = line.split_once(' ').unwrap_or((line, ""));
        let num = |s: &str| -> Result<f64, String> {
            s.trim()
                .parse::<f64>()
                .map_err(|_| at(n, format!("{key}: {s:?} is not a number")))
        };
        let int = |s: &str| -> Result<usize, String> {
            s.trim()
                .parse::<usize>()
                .map_err(|_| at(n, format!("{key}: {s:?} is not a count")))
        };
        match key {
            "DELTA_T" => dt = Some(num(rest)?),
            "SEGMENT" => segment = Some(int(rest)?),
            "AVERAGES" => averages = int(rest)?,
            "WINDOW" | "OVERLAP" | "COLUMNS" | "" => {}
            "BAND" => {
                let v: Vec<&str> = rest.split_whitespace().collect();
                if v.len() != 2 {
                    return Err(at(n, "BAND: two frequencies F1 F2 expected".into()));
                }
                band = Some((num(v[0])?, num(v[1])?));
            }
            "DRIVES" => n_drives = Some(int(rest)?),
            "RESPONSES" => n_responses = Some(int(rest)?),
            "FREQUENCIES" => n_freqs = Some(int(rest)?),
            "DRIVE" | "RESPONSE" => {
                let mut parts = rest.splitn(3, ' ');
                let (idx, units, name) = match (parts.next(), parts.next(), parts.next()) {
                    (Some(a), Some(b), Some(c)) if !c.trim().is_empty() => (a, b, c.trim()),
                    _ => return Err(at(n, format!("{key}: INDEX UNITS NAME expected"))),
                };
                let list = if key == "DRIVE" {
                    &mut drives
                } else {
                    &mut responses
                };
                if int(idx)? != list.len() + 1 {
                    return Err(at(n, format!("{key}: index {idx} out of order")));
                }
                list.push(FrfChannel {
                    name: name.to_string(),
                    units: if units == "-" {
                        String::new()
                    } else {
                        units.to_string()
                    },
                });
            }
            "DATA" => {
                data_line = n;
                break;
            }
            other => return Err(at(n, format!("unknown keyword {other:?}"))),
        }
    }
    if data_line == 0 {
        return Err(format!("{file}: no DATA line"));
    }
    let need = |v: Option<f64>, k: &str| v.ok_or_else(|| format!("{file}: no {k} line"));
    let dt = need(dt, "DELTA_T")?;
    let segment = segment.ok_or_else(|| format!("{file}: no SEGMENT line"))?;
    let band = band.ok_or_else(|| format!("{file}: no BAND line"))?;
    let (m, p) = (drives.len(), responses.len());
    if n_drives != Some(m) || n_responses != Some(p) {
        return Err(format!(
            "{file}: DRIVES/RESPONSES do not match the DRIVE/RESPONSE lines"
        ));
    }
    let bins = n_freqs.ok_or_else(|| format!("{file}: no FREQUENCIES line"))?;
    let mut freqs = Vec::with_capacity(bins);
    let mut h = Vec::with_capacity(bins);
    let mut coherence = Vec::with_capacity(bins);
    let width = 1 + 2 * p * m + p;
    for (n, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let v: Result<Vec<f64>, String> = line
            .split_whitespace()
            .map(|s| {
                s.parse::<f64>()
                    .map_err(|_| at(n, format!("{s:?} is not a number")))
            })
            .collect();
        let v = v?;
        if v.len() != width {
            return Err(at(
                n,
                format!("{} numbers, {width} expected (f, H, coherence)", v.len()),
            ));
        }
        if let Some(c) = v.iter().position(|x| !x.is_finite()) {
            let what = if c == 0 {
                "f".to_string()
            } else if c <= 2 * p * m {
                format!("H of response {}", responses[(c - 1) / (2 * m)].name)
            } else {
                format!("the coherence of {}", responses[c - 1 - 2 * p * m].name)
            };
            return Err(at(n, format!("{what} is not a number")));
        }
        freqs.push(v[0]);
        h.push(DMatrix::from_fn(p, m, |i, j| {
            C64::new(v[1 + 2 * (i * m + j)], v[2 + 2 * (i * m + j)])
        }));
        coherence.push(v[1 + 2 * p * m..].to_vec());
    }
    if freqs.len() != bins {
        return Err(format!(
            "{file}: {} frequency lines, FREQUENCIES says {bins}",
            freqs.len()
        ));
    }
    let frf = Frf {
        dt,
        segment,
        averages,
        band,
        drives,
        responses,
        freqs,
        h,
        coherence,
    };
    frf.validate().map_err(|e| format!("{file}: {e}"))?;
    Ok(frf)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_read_back_is_the_frf_written_bit_for_bit_and_bad_lines_are_named() {
        let chan = |n: &str, u: &str| FrfChannel {
            name: n.into(),
            units: u.into(),
        };
        let frf = Frf {
            dt: 0.001,
            segment: 4,
            averages: 7,
            band: (250.0, 500.0),
            drives: vec![chan("zeta_1", "m")],
            responses: vec![chan("Load cell front", "kN"), chan("F", "")],
            freqs: vec![0.0, 250.0, 500.0],
            h: (0..3)
                .map(|k| DMatrix::from_fn(2, 1, |i, _| C64::new(0.1 * k as f64 + i as f64, -1.0 / 3.0)))
                .collect(),
            coherence: vec![vec![0.0, 0.0], vec![0.999, 1.0 / 7.0], vec![0.5, 1.0]],
        };
        let dir = std::env::temp_dir().join(format!("kingpin_frf_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("rig.frf");
        write_frf(&path, &frf).unwrap();
        assert_eq!(read_frf(&path).unwrap(), frf);
        let text = std::fs::read_to_string(&path).unwrap();
        let bad = text.replace("RESPONSE 2 - F", "RESPONSE 3 - F");
        std::fs::write(&path, bad).unwrap();
        let e = read_frf(&path).unwrap_err();
        assert!(e.contains("rig.frf:12: RESPONSE: index 3 out of order"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
