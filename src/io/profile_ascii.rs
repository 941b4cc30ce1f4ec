//! The plain-text (ASCII) road profile, as profilometers and MATLAB (`save -ascii`,
//! `writematrix`) or `numpy.savetxt` write it: two columns `x z` in metres per line, separated
//! by spaces or tabs, on a uniform grid or resampled onto one (docs/roads.md). The checks of the
//! points are the CSV reader's (`road::profile::ProfileBuilder`). Errors name `file:line`.

use super::{parse_coordinate, read_profile_text, ProfileError};
use crate::road::profile::{LongitudinalProfile, ProfileBuilder};

/// Reads an ASCII profile: one `x z` pair per line (metres, separated by spaces or tabs), x
/// strictly increasing. Blank lines and lines starting with `#` or `%` are skipped; the first
/// other line may be a header (`x z`, `Distance Elevation`), taken as one when none of its
/// fields is a number, and is skipped too. Line ends may be LF or CRLF. Without `resample`, x
/// must be uniformly spaced (as [`super::profile_csv::from_csv`]); with `resample = Some(dx)`,
/// the profile is interpolated linearly onto x0, x0 + dx, … ≤ x_last. `file` names the source
/// in errors.
pub fn from_ascii(
    text: &str,
    file: &str,
    resample: Option<f64>,
) -> Result<LongitudinalProfile, ProfileError> {
    let err = |line: Option<usize>, message: String| ProfileError::new(file, line, message);
    let mut points = ProfileBuilder::new(resample).map_err(|m| err(None, m))?;
    let lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#') && !l.starts_with('%'));
    for (k, (ln, line)) in lines.enumerate() {
        let mut fields = line.split_ascii_whitespace();
        if k == 0 && line.split_ascii_whitespace().all(|f| f.parse::<f64>().is_err()) {
            continue; // the header
        }
        let (Some(a), Some(b), None) = (fields.next(), fields.next(), fields.next()) else {
            let n = line.split_ascii_whitespace().count();
            let hint = if line.contains(',') {
                " (a comma: a CSV profile needs the extension .csv and the header x,z)"
            } else {
                ""
            };
            return Err(err(
                Some(ln),
                format!("expected two columns x z separated by spaces or tabs, found {n} in {line:?}{hint}"),
            ));
        };
        let (x, z) = (
            parse_coordinate(a, "x", file, ln)?,
            parse_coordinate(b, "z", file, ln)?,
        );
        points.push(x, z).map_err(|m| err(Some(ln), m))?;
    }
    points.finish().map_err(|m| err(None, m))
}

/// Reads an ASCII profile file (see [`from_ascii`]).
pub fn read_ascii(
    path: &std::path::Path,
    resample: Option<f64>,
) -> Result<LongitudinalProfile, ProfileError> {
    let (file, text) = read_profile_text(path)?;
    from_ascii(&text, &file, resample)
}
