//! Every file format of the crate, read and written here and nowhere else: the numerics take
//! and give values, never files.
//!
//! - [`rpc3`]: RPC III time histories (MTS), writer and reader, whole or one channel streamed;
//! - [`crg`]: ASAM OpenCRG 1.x road files → a longitudinal profile at a track;
//! - [`profile_csv`]: the `x,z` CSV road profile;
//! - [`column`]: one column of a CSV (or one channel of an RPC III file) counted by rainflow;
//! - [`drive_file`], [`drive_rpc3`]: the rig drive file of a realization, as CSV and RPC III;
//! - [`atomic`]: every file is written as `NAME.partial`, synced and renamed when complete.

pub mod atomic;
pub mod column;
pub mod crg;
pub mod drive_file;
pub mod drive_rpc3;
pub mod profile_csv;
pub mod rpc3;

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
