//! ASAM OpenCRG 1.x road files (`.crg`): the elevation along the reference line at a lateral
//! offset, as a [`Profile`] over u (docs/roads.md).
//!
//! Read: the `$ROAD_CRG` keywords (`reference_line_start_u`, `_end_u`, `_increment`,
//! `long_section_v_right`, `_left`, `_increment`, `reference_line_start_z`, `_start_s`,
//! `_start_b`), the `$KD_DEFINITION` channels (`U:` with start and increment, i.e. implicit
//! u; `D:` long sections, `reference line slope`, `reference line banking`, and
//! `reference line phi`, which only steers x, y and is skipped) and the data in the four forms
//! OpenCRG 1.x writes: `LRFI` (text, 10 characters per value, at most 8 per line), `LDFI` (text, 20
//! per value, at most 4 per line; each record starts a new line; `*` fills a NaN), `KRBI` and
//! `KDBI` (big-endian float32 / float64 from the byte after the `$$$$` line, one record after
//! the other, NaN padding at the end).
//!
//! Elevation at (u, v) = z_ref(u) + banking(u)·v + grid(u, v), z_ref integrated from
//! `reference_line_start_z` with the slope (record i's slope is that of the segment ending
//! there), the grid interpolated linearly across the long sections.
#![allow(non_snake_case)]

use super::profile::{Profile, ProfileError, MAX_ABS, MIN_SAMPLES};

/// Where the profile is taken across the road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Track {
    /// One lateral offset v [m] (positive to the left).
    Offset(f64),
    /// The mean of the two wheel tracks at v = ±width/2 [m].
    Width(f64),
}

/// Data formats of `#:` in `$KD_DEFINITION`.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Form {
    Text(usize),
    Binary(usize),
}

struct Chan {
    kind: ChanKind,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum ChanKind {
    U,
    Long(Option<f64>),
    Slope,
    Banking,
    Other,
}

/// Reads a `.crg` file (see the module documentation).
pub fn read_crg(path: &std::path::Path, track: Track) -> Result<Profile, ProfileError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ProfileError {
        file: file.clone(),
        line: None,
        message: format!("cannot read: {e}"),
    })?;
    from_crg_bytes(&bytes, &file, track)
}

/// Reads the bytes of a `.crg` file; `file` names it in errors.
pub fn from_crg_bytes(bytes: &[u8], file: &str, track: Track) -> Result<Profile, ProfileError> {
    let err = |line: Option<usize>, message: String| ProfileError {
        file: file.to_string(),
        line,
        message,
    };
    // The header: text lines up to the one of `$$$$`.
    let mut pos = 0;
    let mut line_no = 0;
    let mut section = String::new();
    let mut keys: Vec<(String, f64, usize)> = Vec::new();
    let mut form: Option<(Form, usize)> = None;
    let mut chans: Vec<Chan> = Vec::new();
    let mut u_def: Option<(f64, f64)> = None;
    let data_start;
    loop {
        if pos >= bytes.len() {
            return Err(err(
                None,
                if line_no == 0 {
                    "empty file: not an OpenCRG file".into()
                } else {
                    format!("truncated: no `$$$$` line ends the header after {line_no} lines")
                },
            ));
        }
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |i| pos + i);
        line_no += 1;
        let raw = &bytes[pos..end];
        pos = (end + 1).min(bytes.len());
        let Ok(line) = std::str::from_utf8(raw) else {
            return Err(err(
                Some(line_no),
                "the header is not text (not an OpenCRG file?)".into(),
            ));
        };
        let line = line.trim_end_matches('\r').trim_end();
        if line_no == 1 && !line.starts_with('$') && !line.starts_with('*') {
            return Err(err(
                Some(1),
                format!(
                    "{:?} does not start an OpenCRG header (`$CT`, `$ROAD_CRG`, ...)",
                    trunc(line)
                ),
            ));
        }
        if line.starts_with("$$$$") {
            data_start = pos;
            break;
        }
        if line.starts_with('*') || line.is_empty() {
            continue;
        }
        if let Some(name) = line.strip_prefix('$') {
            section = name.trim().to_ascii_uppercase();
            continue;
        }
        match section.as_str() {
            "ROAD_CRG" => {
                let Some((k, v)) = line.split_once('=') else {
                    return Err(err(
                        Some(line_no),
                        format!("expected `keyword = value`, found {:?}", trunc(line)),
                    ));
                };
                let v: f64 = v.trim().parse().map_err(|_| {
                    err(
                        Some(line_no),
                        format!("{} = {:?} is not a number", k.trim(), trunc(v.trim())),
                    )
                })?;
                keys.push((k.trim().to_ascii_lowercase(), v, line_no));
            }
            "KD_DEFINITION" => {
                if let Some(f) = line.strip_prefix("#:") {
                    let f = match f.trim() {
                        "LRFI" => Form::Text(10),
                        "LDFI" => Form::Text(20),
                        "KRBI" => Form::Binary(4),
                        "KDBI" => Form::Binary(8),
                        other => {
                            return Err(err(
                                Some(line_no),
                                format!("data format {other:?} is not one of LRFI, LDFI, KRBI, KDBI"),
                            ))
                        }
                    };
                    form = Some((f, line_no));
                } else if let Some(def) = line.strip_prefix("U:") {
                    let parts: Vec<&str> = def.split(',').map(str::trim).collect();
                    if parts.len() >= 4 {
                        let p = |s: &str| s.parse::<f64>().ok().filter(|x| x.is_finite());
                        match (p(parts[2]), p(parts[3])) {
                            (Some(a), Some(b)) => u_def = Some((a, b)),
                            _ => {
                                return Err(err(
                                    Some(line_no),
                                    format!("U channel {def:?}: start and increment must be numbers"),
                                ))
                            }
                        }
                    } else {
                        chans.push(Chan { kind: ChanKind::U });
                    }
                } else if let Some(def) = line.strip_prefix("D:") {
                    let name = def.split(',').next().unwrap_or("").trim().to_ascii_lowercase();
                    let kind = if name.starts_with("long section") {
                        let v = name
                            .split_once("at v =")
                            .and_then(|(_, v)| v.trim().parse::<f64>().ok())
                            .filter(|v| v.is_finite());
                        ChanKind::Long(v)
                    } else if name == "reference line slope" {
                        ChanKind::Slope
                    } else if name == "reference line banking" {
                        ChanKind::Banking
                    } else {
                        ChanKind::Other
                    };
                    chans.push(Chan { kind });
                } else {
                    return Err(err(
                        Some(line_no),
                        format!("unexpected line {:?} in $KD_DEFINITION", trunc(line)),
                    ));
                }
            }
            _ => {}
        }
    }
    let key = |name: &str| keys.iter().find(|(k, _, _)| k == name).map(|&(_, v, l)| (v, l));
    let Some((form, _)) = form else {
        return Err(err(
            None,
            "no data format (`#:LRFI`, `#:LDFI`, `#:KRBI` or `#:KDBI`) in $KD_DEFINITION".into(),
        ));
    };
    let nlong = chans
        .iter()
        .filter(|c| matches!(c.kind, ChanKind::Long(_)))
        .count();
    if nlong == 0 {
        return Err(err(
            None,
            "no long section (`D:long section ...`) in $KD_DEFINITION".into(),
        ));
    }
    if chans.iter().any(|c| c.kind == ChanKind::U) {
        return Err(err(
            None,
            "an explicit U channel (u not equidistant) is not supported: resample the file to equidistant u"
                .into(),
        ));
    }
    let (u0, du) = match (
        u_def,
        key("reference_line_start_u"),
        key("reference_line_increment"),
    ) {
        (_, Some((a, _)), Some((b, _))) => (a, b),
        (Some(ud), _, _) => ud,
        _ => {
            return Err(err(
                None,
                "no u grid: reference_line_start_u and reference_line_increment are missing".into(),
            ))
        }
    };
    if !(du.is_finite() && du > 0.0 && u0.is_finite() && u0.abs() <= MAX_ABS) {
        return Err(err(
            key("reference_line_increment").map(|k| k.1),
            format!("reference_line_increment = {du}: must be > 0"),
        ));
    }
    // The lateral positions of the long sections.
    let mut vs: Vec<f64> = Vec::with_capacity(nlong);
    let named: Vec<Option<f64>> = chans
        .iter()
        .filter_map(|c| match c.kind {
            ChanKind::Long(v) => Some(v),
            _ => None,
        })
        .collect();
    if named.iter().all(Option::is_some) {
        vs.extend(named.iter().map(|v| v.unwrap()));
    } else {
        let (Some((right, _)), Some((left, _))) = (key("long_section_v_right"), key("long_section_v_left"))
        else {
            return Err(err(
                None,
                "no lateral positions: long_section_v_right and long_section_v_left are missing".into(),
            ));
        };
        if nlong == 1 {
            vs.push(right);
        } else {
            let inc = key("long_section_v_increment").map_or((left - right) / (nlong - 1) as f64, |k| k.0);
            vs.extend((0..nlong).map(|j| right + j as f64 * inc));
        }
    }
    if !vs.windows(2).all(|w| w[0] < w[1]) || vs.iter().any(|v| !v.is_finite()) {
        return Err(err(
            None,
            format!("the lateral positions {vs:?} of the long sections must increase"),
        ));
    }
    let nch = chans.len();
    // The data records.
    let mut values: Vec<f64> = Vec::new();
    let mut record_lines: Vec<usize> = Vec::new();
    match form {
        Form::Binary(size) => {
            let data = &bytes[data_start..];
            for chunk in data.chunks_exact(size) {
                values.push(if size == 4 {
                    f32::from_be_bytes(chunk.try_into().unwrap()) as f64
                } else {
                    f64::from_be_bytes(chunk.try_into().unwrap())
                });
            }
        }
        Form::Text(width) => {
            let mut lno = line_no;
            let mut rest = &bytes[data_start..];
            let mut in_record = 0;
            while !rest.is_empty() {
                lno += 1;
                let end = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len());
                let raw = &rest[..end];
                rest = &rest[(end + 1).min(rest.len())..];
                let Ok(line) = std::str::from_utf8(raw) else {
                    return Err(err(Some(lno), "data line is not text".into()));
                };
                let line = line.trim_end_matches('\r');
                if line.trim().is_empty() {
                    continue;
                }
                if in_record == 0 {
                    record_lines.push(lno);
                }
                let b = line.as_bytes();
                if b.len() % width != 0 && line.trim_end().len() % width != 0 {
                    return Err(err(
                        Some(lno),
                        format!("data line of {} characters is not fields of {width}", b.len()),
                    ));
                }
                for field in line.trim_end().as_bytes().chunks(width) {
                    let f = std::str::from_utf8(field).unwrap_or("").trim();
                    let v = if !f.is_empty() && f.bytes().all(|c| c == b'*') {
                        f64::NAN
                    } else {
                        f.parse::<f64>()
                            .map_err(|_| err(Some(lno), format!("{:?} is not a number", trunc(f))))?
                    };
                    values.push(v);
                    in_record = (in_record + 1) % nch;
                }
                if in_record != 0 && line.trim_end().len() / width != width_per_line(width) {
                    return Err(err(Some(lno), format!("a record of {nch} values ends early")));
                }
            }
        }
    }
    let nu_header = key("reference_line_end_u").map(|(end, _)| ((end - u0) / du).round() + 1.0);
    let available = values.len() / nch;
    let nu = match nu_header {
        Some(n) if n.is_finite() && n >= 1.0 => {
            let n = n.min(1e9) as usize;
            if n > available {
                return Err(err(
                    None,
                    format!(
                        "truncated: reference_line_end_u gives {n} records of {nch} values, the data holds {available}"
                    ),
                ));
            }
            n
        }
        _ => available,
    };
    if nu < MIN_SAMPLES {
        return Err(err(
            None,
            format!("only {nu} records: a profile needs at least {MIN_SAMPLES}"),
        ));
    }
    let long_idx: Vec<usize> = (0..nch)
        .filter(|&i| matches!(chans[i].kind, ChanKind::Long(_)))
        .collect();
    let slope_idx = (0..nch).find(|&i| chans[i].kind == ChanKind::Slope);
    let bank_idx = (0..nch).find(|&i| chans[i].kind == ChanKind::Banking);
    let slope_const = key("reference_line_start_s").map_or(0.0, |k| k.0);
    let bank_const = key("reference_line_start_b").map_or(0.0, |k| k.0);
    let z0 = key("reference_line_start_z").map_or(0.0, |k| k.0);
    // Interpolation weights across the long sections for each wheel track.
    let tracks: Vec<f64> = match track {
        Track::Offset(v) => vec![v],
        Track::Width(w) => vec![-w / 2.0, w / 2.0],
    };
    let (vmin, vmax) = (vs[0], vs[vs.len() - 1]);
    let mut weights = Vec::new();
    for &v in &tracks {
        if !(v >= vmin && v <= vmax) {
            let flag = match track {
                Track::Offset(_) => "--track-offset",
                Track::Width(_) => "--track-width",
            };
            return Err(err(
                None,
                format!("{flag}: v = {v} m lies outside the road's long sections [{vmin}, {vmax}] m"),
            ));
        }
        let j = if vs.len() == 1 {
            0
        } else {
            vs.partition_point(|&x| x <= v).clamp(1, vs.len() - 1) - 1
        };
        let t = if vs.len() == 1 {
            0.0
        } else {
            (v - vs[j]) / (vs[j + 1] - vs[j])
        };
        weights.push((v, j, t));
    }
    let mut z = Vec::with_capacity(nu);
    let mut zref = z0;
    for i in 0..nu {
        let rec = &values[i * nch..(i + 1) * nch];
        let where_ = |i: usize| record_lines.get(i).copied();
        if i > 0 {
            let s = slope_idx.map_or(slope_const, |k| rec[k]);
            if !s.is_finite() {
                return Err(err(where_(i), format!("record {}: the slope is {s}", i + 1)));
            }
            zref += s * du;
        }
        let bank = bank_idx.map_or(bank_const, |k| rec[k]);
        let mut sum = 0.0;
        for &(v, j, t) in &weights {
            let a = rec[long_idx[j]];
            let g = if t == 0.0 {
                a
            } else {
                let b = rec[long_idx[(j + 1).min(long_idx.len() - 1)]];
                a + t * (b - a)
            };
            sum += zref + bank * v + g;
        }
        let zi = sum / weights.len() as f64;
        if !zi.is_finite() || zi.abs() > MAX_ABS {
            return Err(err(
                where_(i),
                format!(
                    "record {} (u = {} m): the elevation at the track is {zi} (NaN or out of range)",
                    i + 1,
                    u0 + i as f64 * du
                ),
            ));
        }
        z.push(zi);
    }
    Ok(Profile { x0: u0, dx: du, z })
}

fn width_per_line(width: usize) -> usize {
    if width == 10 {
        8
    } else {
        4
    }
}

fn trunc(s: &str) -> String {
    s.chars().take(40).collect()
}
