//! The CSV road profile: a header `x,z`, then one `x,z` pair per line in metres, on a uniform
//! grid or resampled onto one (docs/roads.md). Errors name `file:line`.

use super::{parse_coordinate, read_profile_text, ProfileError};
use crate::road::profile::{LongitudinalProfile, ProfileBuilder};

/// Reads a CSV profile: a header `x,z`, then one `x,z` pair per line (metres), x strictly
/// increasing. Without `resample`, x must be uniformly spaced (every step within 1e-6
/// relative of the first); with `resample = Some(dx)`, the profile is interpolated
/// linearly onto x0, x0 + dx, … ≤ x_last instead. Blank lines and lines starting with `#`
/// are skipped. `file` names the source in errors.
pub fn from_csv(text: &str, file: &str, resample: Option<f64>) -> Result<LongitudinalProfile, ProfileError> {
    let err = |line: Option<usize>, message: String| ProfileError::new(file, line, message);
    let mut points = ProfileBuilder::new(resample).map_err(|m| err(None, m))?;
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((hl, header)) = lines.next() else {
        return Err(err(
            None,
            "empty file: expected the header `x,z` and at least 8 rows".into(),
        ));
    };
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    if cols != ["x", "z"] {
        return Err(err(
            Some(hl),
            format!("the header is {header:?}, expected exactly `x,z`"),
        ));
    }
    for (ln, line) in lines {
        // One comma, found bytewise (a line is short: an iterator per line costs more).
        let bytes = line.as_bytes();
        let comma = bytes.iter().position(|&c| c == b',');
        let (a, b) = match comma {
            Some(k) if !bytes[k + 1..].contains(&b',') => (&line[..k], &line[k + 1..]),
            _ => return Err(err(Some(ln), format!("expected two fields x,z, found {line:?}"))),
        };
        let (x, z) = (
            parse_coordinate(a, "x", file, ln)?,
            parse_coordinate(b, "z", file, ln)?,
        );
        points.push(x, z).map_err(|m| err(Some(ln), m))?;
    }
    points.finish().map_err(|m| err(None, m))
}

/// Reads a CSV profile file (see [`from_csv`]).
pub fn read_csv(path: &std::path::Path, resample: Option<f64>) -> Result<LongitudinalProfile, ProfileError> {
    let (file, text) = read_profile_text(path)?;
    from_csv(&text, &file, resample)
}
