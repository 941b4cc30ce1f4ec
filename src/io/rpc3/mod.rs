//! RPC III time-history files (MTS RPC, and the tools around servo-hydraulic rigs): a writer and
//! a reader. The layout and every choice are in docs/rpc3.md; in short:
//!
//! - The header is `NUM_HEADER_BLOCKS` records of 512 bytes, each four 128-byte entries: a
//!   32-byte keyword and a 96-byte value, ASCII, NUL-padded (the reader also strips spaces).
//!   The first three entries are `FORMAT`, `NUM_HEADER_BLOCKS`, `NUM_PARAMS`, in that order.
//! - The data follow the header: frames of `PTS_PER_FRAME` points, grouped `PTS_PER_GROUP`
//!   points at a time; a group holds, for each channel in turn, its `PTS_PER_GROUP` points.
//!   Every group is complete: the writer pads the last one with each channel's last value.
//! - `DATA_TYPE SHORT_INTEGER`: little-endian i16 counts, value = count × `SCALE.CHAN_n`; the
//!   writer sets SCALE = peak / `INT_FULL_SCALE` (32 752), so the peak uses the 16-bit range.
//!   `FLOATING_POINT`: little-endian IEEE f32 values as they are.
//!
//! Errors name the file and the keyword, channel or record; the reader never panics on any
//! input (a fuzz test runs it on mutated files) and never allocates more than the file's size
//! warrants.
//!
//! `header.rs` holds the header records; the reader and the writer have their own files.

mod header;
mod read;
mod write;

pub use header::format_real;
pub use read::{read_bytes, read_file, read_header, ChannelStream};
pub use write::{file_size, write, write_file, write_file_with_entries, write_with_entries};

use std::fmt;
use std::path::Path;

/// Bytes of a header record.
pub const RECORD: usize = 512;
/// Bytes of a keyword/value entry, of its keyword and of its value.
pub const ENTRY: usize = 128;
pub const KEY: usize = 32;
pub const VALUE: usize = 96;
/// The integer full scale written (MTS's default; 16 counts of headroom below i16::MAX).
pub const INT_FULL_SCALE: i32 = 32752;
/// Points per frame (and per group) written by default.
pub const DEFAULT_PTS_PER_FRAME: usize = 1024;

/// How the data points are stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DataType {
    /// `SHORT_INTEGER`: i16 counts times the channel's SCALE.
    ShortInteger,
    /// `FLOATING_POINT`: IEEE f32.
    FloatingPoint,
}

impl DataType {
    pub fn keyword(self) -> &'static str {
        match self {
            DataType::ShortInteger => "SHORT_INTEGER",
            DataType::FloatingPoint => "FLOATING_POINT",
        }
    }

    /// Bytes per point.
    pub fn size(self) -> usize {
        match self {
            DataType::ShortInteger => 2,
            DataType::FloatingPoint => 4,
        }
    }
}

/// `TIME_TYPE`: what the time history is to the rig software.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TimeType {
    /// `RESPONSE`: a (desired) response, the target a rig iterates towards. The default.
    Response,
    /// `DRIVE`: an actuator drive signal.
    Drive,
}

impl TimeType {
    pub fn keyword(self) -> &'static str {
        match self {
            TimeType::Response => "RESPONSE",
            TimeType::Drive => "DRIVE",
        }
    }
}

/// How a file is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WriteOptions {
    pub data_type: DataType,
    pub time_type: TimeType,
    /// Points per frame, ≥ 1.
    pub pts_per_frame: usize,
    /// Frames per group, ≥ 1 (PTS_PER_GROUP = frames_per_group × PTS_PER_FRAME).
    pub frames_per_group: usize,
}

impl Default for WriteOptions {
    fn default() -> Self {
        WriteOptions {
            data_type: DataType::ShortInteger,
            time_type: TimeType::Response,
            pts_per_frame: DEFAULT_PTS_PER_FRAME,
            frames_per_group: 1,
        }
    }
}

/// The name and unit of a channel to write (`DESC.CHAN_n`, `UNITS.CHAN_n`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChannelInfo {
    pub name: String,
    pub units: String,
}

impl ChannelInfo {
    pub fn new(name: &str, units: &str) -> ChannelInfo {
        ChannelInfo {
            name: name.to_string(),
            units: units.to_string(),
        }
    }
}

/// Why a file could not be written or read: the file and what is wrong with it, naming the
/// keyword, channel or record.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rpc3Error {
    pub file: String,
    pub message: String,
}

impl fmt::Display for Rpc3Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.file, self.message)
    }
}

impl std::error::Error for Rpc3Error {}

fn err<T>(file: &str, message: impl Into<String>) -> Result<T, Rpc3Error> {
    Err(Rpc3Error {
        file: file.to_string(),
        message: message.into(),
    })
}

/// File-name extensions that mean RPC III (case-insensitive): `.rsp` (response), `.tim` (time
/// history), `.drv` (drive).
pub const EXTENSIONS: [&str; 3] = ["rsp", "tim", "drv"];

/// Whether `path` names an RPC III file by its extension ([`EXTENSIONS`]).
pub fn is_rpc3_path(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| EXTENSIONS.iter().any(|x| e.eq_ignore_ascii_case(x)))
}

/// The `TIME_TYPE` a file name implies: `DRIVE` for `.drv`, `RESPONSE` otherwise.
pub fn time_type_for_path(path: &Path) -> TimeType {
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("drv") => TimeType::Drive,
        _ => TimeType::Response,
    }
}

/// One channel of a file read.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// `DESC.CHAN_n` ("" when absent).
    pub name: String,
    /// `UNITS.CHAN_n` ("" when absent).
    pub units: String,
    /// `SCALE.CHAN_n` (1 when absent from a FLOATING_POINT file).
    pub scale: f64,
    pub lower_limit: Option<f64>,
    pub upper_limit: Option<f64>,
    /// The points in engineering units.
    pub values: Vec<f64>,
}

/// A time-history file read.
#[derive(Debug, Clone, PartialEq)]
pub struct Rpc3File {
    pub delta_t: f64,
    pub data_type: DataType,
    pub big_endian: bool,
    pub pts_per_frame: usize,
    pub pts_per_group: usize,
    pub frames: u64,
    /// Every header entry, in file order (the three leading ones included).
    pub header: Vec<(String, String)>,
    pub channels: Vec<Channel>,
}

impl Rpc3File {
    /// The value of a header keyword.
    pub fn get(&self, keyword: &str) -> Option<&str> {
        self.header
            .iter()
            .find(|(k, _)| k == keyword)
            .map(|(_, v)| v.as_str())
    }

    /// The channel named `name` (`DESC.CHAN_n`).
    pub fn channel(&self, name: &str) -> Option<&Channel> {
        self.channels.iter().find(|c| c.name == name)
    }

    /// Points per channel.
    pub fn len(&self) -> usize {
        self.channels.first().map_or(0, |c| c.values.len())
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}
