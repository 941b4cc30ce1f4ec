//! Every file format of the crate, read and written here and nowhere else: the numerics take
//! and give values, never files.
//!
//! - [`rpc3`]: RPC III time histories (MTS), writer and reader, whole or one channel streamed;
//! - [`crg`]: ASAM OpenCRG 1.x road files → a longitudinal profile at a track;
//! - [`profile_csv`]: the `x,z` CSV road profile;
//! - [`profile_ascii`]: the `x z` plain-text road profile (whitespace-separated columns, as
//!   profilometers and MATLAB write it);
//! - [`column`]: one column of a CSV (or one channel of an RPC III file) counted by rainflow;
//! - [`drive_file`], [`drive_rpc3`]: the rig drive file of a realization, as CSV and RPC III;
//! - [`rig_drive`]: the drive of the virtual rig, every channel of a CSV or RPC III time history;
//! - [`signals`]: a multi-channel time history (RPC III or CSV) read whole, for the rig commands;
//! - [`frf`]: the `.frf` file of a rig's frequency response matrix (docs/rig.md);
//! - [`atomic`]: every file is written as `NAME.partial`, synced and renamed when complete.

pub mod atomic;
pub mod column;
pub mod crg;
pub mod drive_file;
pub mod drive_rpc3;
pub mod frf;
pub mod profile_ascii;
pub mod profile_csv;
pub mod rig_drive;
pub mod rpc3;
pub mod signals;

use std::fmt;

/// An error of a profile file, at `file:line` where a line is to blame.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileError {
    pub file: String,
    /// 1-based line number, or None for the file as a whole.
    pub line: Option<usize>,
    pub message: String,
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{l}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for ProfileError {}

impl ProfileError {
    /// An error of `file`, at `line` (1-based) or, with None, of the file as a whole.
    pub fn new(file: &str, line: Option<usize>, message: impl Into<String>) -> ProfileError {
        ProfileError {
            file: file.to_string(),
            line,
            message: message.into(),
        }
    }
}

/// The text of a profile file and its name for errors: the bytes as UTF-8, else the error
/// names the line of the first byte that is not (the text readers of a profile share it).
fn read_profile_text(path: &std::path::Path) -> Result<(String, String), ProfileError> {
    let file = path.display().to_string();
    let bytes =
        std::fs::read(path).map_err(|e| ProfileError::new(&file, None, format!("cannot read: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let line = 1 + e.as_bytes()[..e.utf8_error().valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        ProfileError::new(&file, Some(line), "not UTF-8 text")
    })?;
    Ok((file, text))
}

/// The coordinate `name` (x or z) of a profile's point on `line` of `file`, from its field
/// `s`: a number, finite and within +-1e9 m (`road::profile::check_coordinate`).
fn parse_coordinate(s: &str, name: &str, file: &str, line: usize) -> Result<f64, ProfileError> {
    let v: f64 = s.trim_ascii().parse().map_err(|_| {
        ProfileError::new(
            file,
            Some(line),
            format!("{name} = {:?} is not a number", s.trim()),
        )
    })?;
    crate::road::profile::check_coordinate(name, v).map_err(|m| ProfileError::new(file, Some(line), m))
}
