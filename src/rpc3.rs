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
use std::collections::HashMap;
use std::fmt;
use std::io::Write;
use std::path::{Path, PathBuf};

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

/// A real number as header text: the shortest text that reads back to the same f64, always
/// with a decimal point (some readers take text without one for an integer), at most 24 bytes.
pub fn format_real(x: f64) -> String {
    let mut s = format!("{x}");
    if s.len() > 24 {
        s = format!("{x:e}");
    }
    if !s.contains('.') {
        match s.find('e') {
            Some(i) => s.insert_str(i, ".0"),
            None => s.push_str(".0"),
        }
    }
    s
}

fn check_text(file: &str, keyword: &str, value: &str) -> Result<(), Rpc3Error> {
    if value.len() > VALUE {
        return err(file, format!("{keyword}: {value:?} is longer than {VALUE} bytes"));
    }
    if !value.bytes().all(|b| (0x20..0x7f).contains(&b)) {
        return err(file, format!("{keyword}: {value:?} must be printable ASCII"));
    }
    Ok(())
}

/// The header records for `entries` (the first three are added).
fn header_bytes(file: &str, entries: &[(String, String)]) -> Result<Vec<u8>, Rpc3Error> {
    let n = entries.len() + 3;
    let blocks = n.div_ceil(4);
    let mut all: Vec<(String, String)> = vec![
        ("FORMAT".into(), "BINARY".into()),
        ("NUM_HEADER_BLOCKS".into(), blocks.to_string()),
        ("NUM_PARAMS".into(), n.to_string()),
    ];
    all.extend_from_slice(entries);
    let mut out = vec![0u8; blocks * RECORD];
    for (i, (k, v)) in all.iter().enumerate() {
        if k.is_empty() || k.len() > KEY || !k.bytes().all(|b| (0x21..0x7f).contains(&b)) {
            return err(
                file,
                format!("keyword {k:?} must be 1..{KEY} printable ASCII characters"),
            );
        }
        check_text(file, k, v)?;
        out[i * ENTRY..i * ENTRY + k.len()].copy_from_slice(k.as_bytes());
        out[i * ENTRY + KEY..i * ENTRY + KEY + v.len()].copy_from_slice(v.as_bytes());
    }
    Ok(out)
}

/// Writes an RPC III time history of `n_points` points of every channel to `w`. `source(j, row)`
/// fills row j (one value per channel); it is called twice for every j in order, first to find
/// each channel's peak and limits, then to write. `progress(done, total)` counts those calls
/// (total = 2·n_points) every 2^16 points and at the end. `file` names the target in errors.
#[allow(clippy::too_many_arguments)]
pub fn write<W: Write>(
    mut w: W,
    file: &str,
    delta_t: f64,
    channels: &[ChannelInfo],
    n_points: u64,
    opts: &WriteOptions,
    mut source: impl FnMut(u64, &mut [f64]),
    mut progress: impl FnMut(u64, u64),
) -> Result<(), Rpc3Error> {
    let c = channels.len();
    if c == 0 {
        return err(file, "CHANNELS: no channel to write");
    }
    if !(delta_t.is_finite() && delta_t > 0.0) {
        return err(file, format!("DELTA_T: {delta_t} s must be a finite number > 0"));
    }
    if n_points == 0 {
        return err(file, "FRAMES: no point to write");
    }
    if opts.pts_per_frame == 0 || opts.frames_per_group == 0 {
        return err(file, "PTS_PER_FRAME and frames per group must be >= 1");
    }
    let Some(pts_per_group) = opts.pts_per_frame.checked_mul(opts.frames_per_group) else {
        return err(file, "PTS_PER_GROUP: PTS_PER_FRAME × frames per group overflows");
    };
    for (i, ch) in channels.iter().enumerate() {
        check_text(file, &format!("DESC.CHAN_{}", i + 1), &ch.name)?;
        check_text(file, &format!("UNITS.CHAN_{}", i + 1), &ch.units)?;
    }
    let total = 2 * n_points;
    // Pass 1: limits and peaks; every value must be finite.
    let mut row = vec![0.0; c];
    let mut lo = vec![f64::INFINITY; c];
    let mut hi = vec![f64::NEG_INFINITY; c];
    for j in 0..n_points {
        source(j, &mut row);
        for (i, &x) in row.iter().enumerate() {
            if !x.is_finite() {
                return err(
                    file,
                    format!(
                        "channel {} ({}), point {j}: value {x} is not finite",
                        i + 1,
                        channels[i].name
                    ),
                );
            }
            if opts.data_type == DataType::FloatingPoint && x.abs() > f32::MAX as f64 {
                return err(
                    file,
                    format!(
                        "channel {} ({}), point {j}: value {x} is beyond the FLOATING_POINT (f32) range",
                        i + 1,
                        channels[i].name
                    ),
                );
            }
            lo[i] = lo[i].min(x);
            hi[i] = hi[i].max(x);
        }
        if (j + 1) % (1 << 16) == 0 {
            progress(j + 1, total);
        }
    }
    let scales: Vec<f64> = (0..c)
        .map(|i| match opts.data_type {
            DataType::FloatingPoint => 1.0,
            DataType::ShortInteger => {
                let peak = lo[i].abs().max(hi[i].abs());
                if peak > 0.0 {
                    peak / INT_FULL_SCALE as f64
                } else {
                    1.0
                }
            }
        })
        .collect();
    for (i, s) in scales.iter().enumerate() {
        if !(s.is_finite() && *s > 0.0) {
            return err(
                file,
                format!(
                    "SCALE.CHAN_{}: peak of {} gives scale {s}",
                    i + 1,
                    channels[i].name
                ),
            );
        }
    }
    let frames = n_points.div_ceil(opts.pts_per_frame as u64);
    let mut entries: Vec<(String, String)> = vec![
        ("FILE_TYPE".into(), "TIME_HISTORY".into()),
        ("TIME_TYPE".into(), opts.time_type.keyword().into()),
        ("DELTA_T".into(), format_real(delta_t)),
        ("CHANNELS".into(), c.to_string()),
        ("PTS_PER_FRAME".into(), opts.pts_per_frame.to_string()),
        ("PTS_PER_GROUP".into(), pts_per_group.to_string()),
        ("FRAMES".into(), frames.to_string()),
        ("SAMPLES".into(), n_points.to_string()),
        ("HALF_FRAMES".into(), "0".into()),
        ("REPEATS".into(), "1".into()),
        ("BYPASS_FILTER".into(), "0".into()),
        ("DATA_TYPE".into(), opts.data_type.keyword().into()),
        ("INT_FULL_SCALE".into(), INT_FULL_SCALE.to_string()),
        ("PARTITIONS".into(), "1".into()),
        ("PART.CHAN_1".into(), "1".into()),
        ("PART.NCHAN_1".into(), c.to_string()),
        (
            "OPERATION".into(),
            format!("kingpin {}", env!("CARGO_PKG_VERSION")),
        ),
    ];
    for (i, ch) in channels.iter().enumerate() {
        let n = i + 1;
        entries.push((format!("DESC.CHAN_{n}"), ch.name.clone()));
        entries.push((format!("UNITS.CHAN_{n}"), ch.units.clone()));
        entries.push((format!("SCALE.CHAN_{n}"), format_real(scales[i])));
        entries.push((format!("LOWER_LIMIT.CHAN_{n}"), format_real(lo[i])));
        entries.push((format!("UPPER_LIMIT.CHAN_{n}"), format_real(hi[i])));
        entries.push((format!("MAP.CHAN_{n}"), n.to_string()));
    }
    debug_assert_eq!(entries.len(), FIXED_ENTRIES + ENTRIES_PER_CHANNEL * c);
    let io = |e: std::io::Error| Rpc3Error {
        file: file.to_string(),
        message: format!("write failed: {e}"),
    };
    w.write_all(&header_bytes(file, &entries)?).map_err(io)?;

    // Pass 2: the data, group by group; points past n_points repeat each channel's last value.
    let g = pts_per_group;
    let groups = frames.div_ceil(opts.frames_per_group as u64);
    let mut block = vec![0.0; c * g]; // [channel][point in group]
    let mut bytes = Vec::with_capacity(c * g * opts.data_type.size());
    let mut j = 0u64;
    for _ in 0..groups {
        for k in 0..g {
            if j < n_points {
                source(j, &mut row);
                j += 1;
                if j % (1 << 16) == 0 {
                    progress(n_points + j, total);
                }
            }
            for i in 0..c {
                block[i * g + k] = row[i];
            }
        }
        bytes.clear();
        for i in 0..c {
            for &x in &block[i * g..(i + 1) * g] {
                match opts.data_type {
                    DataType::FloatingPoint => bytes.extend_from_slice(&(x as f32).to_le_bytes()),
                    DataType::ShortInteger => {
                        let q = (x / scales[i]).round();
                        if !(-32768.0..=32767.0).contains(&q) {
                            return err(
                                file,
                                format!(
                                    "channel {} ({}): count {q} out of the 16-bit range",
                                    i + 1,
                                    channels[i].name
                                ),
                            );
                        }
                        bytes.extend_from_slice(&(q as i16).to_le_bytes());
                    }
                }
            }
        }
        w.write_all(&bytes).map_err(io)?;
    }
    w.flush().map_err(io)?;
    progress(total, total);
    Ok(())
}

/// Header entries [`write`] writes besides the three leading ones, and per channel.
const FIXED_ENTRIES: usize = 17;
const ENTRIES_PER_CHANNEL: usize = 6;

/// The exact size in bytes of the file [`write`] writes for `channels` channels of `n_points`
/// points (the header records and every group, the last one padded); None on overflow or for
/// options [`write`] refuses.
pub fn file_size(channels: usize, n_points: u64, opts: &WriteOptions) -> Option<u64> {
    if opts.pts_per_frame == 0 || opts.frames_per_group == 0 {
        return None;
    }
    let entries = 3 + FIXED_ENTRIES + ENTRIES_PER_CHANNEL * channels;
    let header = entries.div_ceil(4) as u64 * RECORD as u64;
    let frames = n_points.div_ceil(opts.pts_per_frame as u64);
    let groups = frames.div_ceil(opts.frames_per_group as u64);
    let per_group = (opts.pts_per_frame as u64)
        .checked_mul(opts.frames_per_group as u64)?
        .checked_mul(channels as u64)?
        .checked_mul(opts.data_type.size() as u64)?;
    groups.checked_mul(per_group)?.checked_add(header)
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

/// `path` with `.partial` appended: where [`write_file`] writes before the rename.
pub fn partial_path(path: &Path) -> PathBuf {
    let mut p = path.as_os_str().to_owned();
    p.push(".partial");
    PathBuf::from(p)
}

/// [`write`] to `path`, atomically: into `path.partial`, synced, then renamed. On any error the
/// partial file is removed and an existing `path` is left as it was.
#[allow(clippy::too_many_arguments)]
pub fn write_file(
    path: &Path,
    delta_t: f64,
    channels: &[ChannelInfo],
    n_points: u64,
    opts: &WriteOptions,
    source: impl FnMut(u64, &mut [f64]),
    progress: impl FnMut(u64, u64),
) -> Result<(), Rpc3Error> {
    let name = path.display().to_string();
    let partial = partial_path(path);
    let io = |e: std::io::Error| Rpc3Error {
        file: name.clone(),
        message: format!("cannot write {}: {e}", partial.display()),
    };
    let result = (|| {
        let f = std::fs::File::create(&partial).map_err(io)?;
        let mut w = std::io::BufWriter::with_capacity(1 << 20, f);
        write(&mut w, &name, delta_t, channels, n_points, opts, source, progress)?;
        let f = w.into_inner().map_err(|e| io(e.into_error()))?;
        f.sync_all().map_err(io)?;
        drop(f);
        std::fs::rename(&partial, path).map_err(|e| Rpc3Error {
            file: name.clone(),
            message: format!("cannot rename {} to it: {e}", partial.display()),
        })
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&partial);
    }
    result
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

/// Reads the file at `path`.
pub fn read_file(path: &Path) -> Result<Rpc3File, Rpc3Error> {
    let name = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| Rpc3Error {
        file: name.clone(),
        message: format!("cannot read: {e}"),
    })?;
    read_bytes(&bytes, &name)
}

/// The header of the file at `path`, its channels without values: what [`ChannelStream`]
/// needs to pick a channel, read without reading the data.
pub fn read_header(path: &Path) -> Result<Rpc3File, Rpc3Error> {
    let (_, layout) = open_layout(path)?;
    Ok(Rpc3File {
        delta_t: layout.delta_t,
        data_type: layout.data_type,
        big_endian: layout.big_endian,
        pts_per_frame: layout.pts_per_frame,
        pts_per_group: layout.pts_per_group,
        frames: layout.frames,
        header: layout.header,
        channels: layout.channels,
    })
}

fn open_layout(path: &Path) -> Result<(std::fs::File, Layout), Rpc3Error> {
    use std::io::Read;
    let name = path.display().to_string();
    let io = |e: std::io::Error| Rpc3Error {
        file: name.clone(),
        message: format!("cannot read: {e}"),
    };
    let mut f = std::fs::File::open(path).map_err(io)?;
    let len = f.metadata().map_err(io)?.len();
    let mut head = Vec::new();
    (&mut f).take(RECORD as u64).read_to_end(&mut head).map_err(io)?;
    let size = header_size(&head);
    (&mut f)
        .take((size - head.len().min(size)) as u64)
        .read_to_end(&mut head)
        .map_err(io)?;
    let layout = parse_header(&head, len, &name)?;
    Ok((f, layout))
}

/// One channel of a file on disk, read one group at a time: the memory is one group's points
/// whatever the length of the file (a rainflow count of hours at 1 kHz streams through it).
/// Yields the points in engineering units, as [`read_file`] would give them, or the error of
/// the first point that is not finite or cannot be read.
pub struct ChannelStream {
    file: std::fs::File,
    name: String,
    channel: usize,
    channel_name: String,
    scale: f64,
    data_type: DataType,
    big_endian: bool,
    channels: usize,
    pts_per_group: usize,
    samples: usize,
    data_start: usize,
    buf: Vec<u8>,
    /// Index of the next point, and of the group in `buf` (u64::MAX: none yet).
    point: usize,
    group: u64,
    failed: bool,
}

impl ChannelStream {
    /// Opens channel `channel` (0-based; [`read_header`] lists them) of the file at `path`.
    pub fn open(path: &Path, channel: usize) -> Result<ChannelStream, Rpc3Error> {
        let (file, layout) = open_layout(path)?;
        let name = path.display().to_string();
        let Some(ch) = layout.channels.get(channel) else {
            return err(
                &name,
                format!(
                    "channel {} does not exist: the file has CHANNELS = {}",
                    channel + 1,
                    layout.channels.len()
                ),
            );
        };
        Ok(ChannelStream {
            channel_name: ch.name.clone(),
            scale: ch.scale,
            file,
            name,
            channel,
            data_type: layout.data_type,
            big_endian: layout.big_endian,
            channels: layout.channels.len(),
            pts_per_group: layout.pts_per_group,
            samples: layout.samples,
            data_start: layout.data_start,
            buf: vec![0; layout.pts_per_group * layout.data_type.size()],
            point: 0,
            group: u64::MAX,
            failed: false,
        })
    }

    /// Points in the channel.
    pub fn len(&self) -> usize {
        self.samples
    }

    pub fn is_empty(&self) -> bool {
        self.samples == 0
    }

    /// Byte offset of the channel's block in group g.
    fn offset(&self, g: u64) -> u64 {
        let block = (self.pts_per_group * self.data_type.size()) as u64;
        self.data_start as u64 + (g * self.channels as u64 + self.channel as u64) * block
    }

    fn next_point(&mut self) -> Result<f64, Rpc3Error> {
        use std::io::{Read, Seek, SeekFrom};
        let g = (self.point / self.pts_per_group) as u64;
        let k = self.point % self.pts_per_group;
        let at = self.offset(g);
        if g != self.group {
            let read = self
                .file
                .seek(SeekFrom::Start(at))
                .and_then(|_| self.file.read_exact(&mut self.buf));
            if let Err(e) = read {
                return err(
                    &self.name,
                    format!("cannot read data record {}: {e}", at as usize / RECORD + 1),
                );
            }
            self.group = g;
        }
        let size = self.data_type.size();
        let x = decode(
            &self.buf[k * size..(k + 1) * size],
            self.data_type,
            self.big_endian,
            self.scale,
        );
        if !x.is_finite() {
            return Err(not_finite(
                &self.name,
                self.channel + 1,
                &self.channel_name,
                self.point,
                x,
                at as usize + k * size,
            ));
        }
        Ok(x)
    }
}

impl Iterator for ChannelStream {
    type Item = Result<f64, Rpc3Error>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.failed || self.point >= self.samples {
            return None;
        }
        let r = self.next_point();
        self.failed = r.is_err();
        self.point += 1;
        Some(r)
    }
}

/// The text of a keyword or value field: up to the first NUL, Latin-1, surrounding spaces
/// trimmed.
fn field(bytes: &[u8]) -> String {
    let end = bytes.iter().position(|&b| b == 0).unwrap_or(bytes.len());
    let s: String = bytes[..end].iter().map(|&b| b as char).collect();
    s.trim_matches(|c: char| c == ' ' || c == '\t' || c == '\r' || c == '\n')
        .to_string()
}

fn entry(bytes: &[u8], i: usize) -> (String, String) {
    let e = &bytes[i * ENTRY..(i + 1) * ENTRY];
    (field(&e[..KEY]), field(&e[KEY..]))
}

struct Header<'a> {
    file: &'a str,
    map: HashMap<String, String>,
}

impl Header<'_> {
    fn text(&self, key: &str) -> Option<&str> {
        self.map.get(key).map(|s| s.as_str())
    }

    fn required(&self, key: &str) -> Result<&str, Rpc3Error> {
        match self.text(key) {
            Some(v) => Ok(v),
            None => err(self.file, format!("{key}: required keyword is missing")),
        }
    }

    fn int(&self, key: &str, min: u64, max: u64) -> Result<u64, Rpc3Error> {
        let v = self.required(key)?;
        parse_int(self.file, key, v, min, max)
    }

    fn real(&self, key: &str) -> Result<Option<f64>, Rpc3Error> {
        match self.text(key) {
            None => Ok(None),
            Some(v) => match v.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(Some(x)),
                _ => err(self.file, format!("{key}: {v:?} is not a finite number")),
            },
        }
    }
}

fn parse_int(file: &str, key: &str, v: &str, min: u64, max: u64) -> Result<u64, Rpc3Error> {
    match v.parse::<u64>() {
        Ok(n) if (min..=max).contains(&n) => Ok(n),
        _ => err(file, format!("{key}: {v:?} is not an integer {min}..{max}")),
    }
}

/// Where the data of a file are, and its channels (without values): the header, checked
/// against the file's length before anything is read or allocated for the data.
struct Layout {
    delta_t: f64,
    data_type: DataType,
    big_endian: bool,
    pts_per_frame: usize,
    pts_per_group: usize,
    frames: u64,
    groups: u64,
    samples: usize,
    data_start: usize,
    header: Vec<(String, String)>,
    channels: Vec<Channel>,
}

/// The header records' size in bytes, from the first record: NUM_HEADER_BLOCKS when it reads
/// as such, else one record (then [`parse_header`] names what is wrong, in its own order).
fn header_size(bytes: &[u8]) -> usize {
    let blocks = (bytes.len() >= RECORD)
        .then(|| entry(bytes, 1))
        .filter(|(k, _)| k == "NUM_HEADER_BLOCKS")
        .and_then(|(_, v)| v.parse::<usize>().ok())
        .filter(|b| (1..=1 << 16).contains(b));
    blocks.unwrap_or(1) * RECORD
}

/// Parses the header in `bytes` (the file's first bytes, at least its header records when the
/// file has them) of a file of `file_len` bytes.
fn parse_header(bytes: &[u8], file_len: u64, file: &str) -> Result<Layout, Rpc3Error> {
    if bytes.len() < RECORD {
        return err(
            file,
            format!("truncated: header record 1 has {} of {RECORD} bytes", bytes.len()),
        );
    }
    let fixed = ["FORMAT", "NUM_HEADER_BLOCKS", "NUM_PARAMS"];
    let mut header = Vec::new();
    for (i, want) in fixed.iter().enumerate() {
        let (k, v) = entry(bytes, i);
        if k != *want {
            return err(
                file,
                format!(
                    "header record 1, entry {}: keyword {k:?} where {want} must be (not an RPC III file?)",
                    i + 1
                ),
            );
        }
        header.push((k, v));
    }
    let big_endian = match header[0].1.as_str() {
        "BINARY" | "BINARY_IEEE_LITTLE_END" => false,
        "BINARY_IEEE_BIG_END" => true,
        other => {
            return err(
                file,
                format!(
                "FORMAT: {other:?} is not supported (BINARY, BINARY_IEEE_LITTLE_END or BINARY_IEEE_BIG_END)"
            ),
            )
        }
    };
    let blocks = parse_int(file, "NUM_HEADER_BLOCKS", &header[1].1, 1, 1 << 16)? as usize;
    let n_params = parse_int(file, "NUM_PARAMS", &header[2].1, 4, 4 * blocks as u64)? as usize;
    let data_start = blocks * RECORD;
    if bytes.len() < data_start {
        return err(
            file,
            format!(
                "truncated: header record {} of NUM_HEADER_BLOCKS = {blocks} is incomplete (the file has {} bytes)",
                bytes.len() / RECORD + 1,
                file_len
            ),
        );
    }
    let mut map = HashMap::new();
    for (k, v) in &header {
        map.insert(k.clone(), v.clone());
    }
    for i in 3..n_params {
        let (k, v) = entry(bytes, i);
        let at = format!("header record {}, entry {}", i / 4 + 1, i % 4 + 1);
        if k.is_empty() {
            return err(
                file,
                format!("{at}: empty keyword within NUM_PARAMS = {n_params}"),
            );
        }
        if !k.bytes().all(|b| (0x21..0x7f).contains(&b)) {
            return err(file, format!("{at}: keyword {k:?} is not printable ASCII"));
        }
        if map.insert(k.clone(), v.clone()).is_some() {
            return err(file, format!("{k}: keyword appears twice ({at})"));
        }
        header.push((k, v));
    }
    let h = Header { file, map };
    let file_type = h.required("FILE_TYPE")?;
    if file_type != "TIME_HISTORY" {
        return err(
            file,
            format!("FILE_TYPE: {file_type:?} is not supported (TIME_HISTORY)"),
        );
    }
    let delta_t = h.real("DELTA_T")?;
    let delta_t = match delta_t {
        Some(x) if x > 0.0 => x,
        Some(x) => return err(file, format!("DELTA_T: {x} s must be > 0")),
        None => return err(file, "DELTA_T: required keyword is missing"),
    };
    let channels = h.int("CHANNELS", 1, 1 << 16)? as usize;
    let pts_per_frame = h.int("PTS_PER_FRAME", 1, 1 << 30)? as usize;
    let pts_per_group = h.int("PTS_PER_GROUP", 1, 1 << 30)? as usize;
    if pts_per_group % pts_per_frame != 0 {
        return err(
            file,
            format!("PTS_PER_GROUP: {pts_per_group} is not a multiple of PTS_PER_FRAME = {pts_per_frame}"),
        );
    }
    let frames = h.int("FRAMES", 0, 1 << 40)?;
    let data_type = match h.text("DATA_TYPE").unwrap_or("SHORT_INTEGER") {
        "SHORT_INTEGER" => DataType::ShortInteger,
        "FLOATING_POINT" => DataType::FloatingPoint,
        other => {
            return err(
                file,
                format!("DATA_TYPE: {other:?} is not supported (SHORT_INTEGER or FLOATING_POINT)"),
            )
        }
    };
    if let Some(v) = h.text("INT_FULL_SCALE") {
        parse_int(file, "INT_FULL_SCALE", v, 1, 32768)?;
    }
    // Sizes, before anything is allocated.
    let frames_per_group = (pts_per_group / pts_per_frame) as u64;
    let groups = frames.div_ceil(frames_per_group);
    let need = (groups as u128) * (channels as u128) * (pts_per_group as u128) * (data_type.size() as u128);
    let have = (file_len - data_start as u64) as u128;
    if have < need {
        return err(
            file,
            format!(
                "truncated: FRAMES = {frames} of {pts_per_frame} points in {groups} groups of {pts_per_group} points × CHANNELS = {channels} need {need} data bytes, the file has {have}: data record {} is incomplete",
                file_len as usize / RECORD + 1
            ),
        );
    }
    if have - need >= RECORD as u128 {
        return err(
            file,
            format!(
                "FRAMES = {frames}: the file has {} bytes after the data of FRAMES frames (a wrong header?)",
                have - need
            ),
        );
    }
    let sample_pts = frames * pts_per_frame as u64;
    let samples = match h.text("SAMPLES") {
        None => sample_pts,
        Some(v) => parse_int(file, "SAMPLES", v, 0, sample_pts)?,
    } as usize;
    let mut chans = Vec::with_capacity(channels);
    for n in 1..=channels {
        let scale_key = format!("SCALE.CHAN_{n}");
        let scale = match (h.real(&scale_key)?, data_type) {
            (Some(s), _) => s,
            (None, DataType::FloatingPoint) => 1.0,
            (None, DataType::ShortInteger) => {
                return err(file, format!("{scale_key}: required keyword is missing"));
            }
        };
        if data_type == DataType::ShortInteger && (scale == 0.0 || !(scale * 32768.0).is_finite()) {
            return err(file, format!("{scale_key}: {scale} is not a usable scale"));
        }
        chans.push(Channel {
            name: h.text(&format!("DESC.CHAN_{n}")).unwrap_or("").to_string(),
            units: h.text(&format!("UNITS.CHAN_{n}")).unwrap_or("").to_string(),
            scale,
            lower_limit: h.real(&format!("LOWER_LIMIT.CHAN_{n}"))?,
            upper_limit: h.real(&format!("UPPER_LIMIT.CHAN_{n}"))?,
            values: Vec::new(),
        });
    }
    Ok(Layout {
        delta_t,
        data_type,
        big_endian,
        pts_per_frame,
        pts_per_group,
        frames,
        groups,
        samples,
        data_start,
        header,
        channels: chans,
    })
}

/// One point of the data in engineering units.
fn decode(p: &[u8], data_type: DataType, big_endian: bool, scale: f64) -> f64 {
    match (data_type, big_endian) {
        (DataType::ShortInteger, false) => i16::from_le_bytes([p[0], p[1]]) as f64 * scale,
        (DataType::ShortInteger, true) => i16::from_be_bytes([p[0], p[1]]) as f64 * scale,
        (DataType::FloatingPoint, false) => f32::from_le_bytes([p[0], p[1], p[2], p[3]]) as f64,
        (DataType::FloatingPoint, true) => f32::from_be_bytes([p[0], p[1], p[2], p[3]]) as f64,
    }
}

/// The error of a non-finite point: channel (1-based) and name, point (0-based), data record.
fn not_finite(file: &str, channel: usize, name: &str, point: usize, x: f64, offset: usize) -> Rpc3Error {
    Rpc3Error {
        file: file.to_string(),
        message: format!(
            "channel {channel} ({name}), point {point}: value {x} is not finite (data record {})",
            offset / RECORD + 1
        ),
    }
}

/// Reads a file from its bytes; `file` names it in errors.
pub fn read_bytes(bytes: &[u8], file: &str) -> Result<Rpc3File, Rpc3Error> {
    let Layout {
        delta_t,
        data_type,
        big_endian,
        pts_per_frame,
        pts_per_group,
        frames,
        groups,
        samples,
        data_start,
        header,
        channels: mut chans,
    } = parse_header(bytes, bytes.len() as u64, file)?;
    for ch in &mut chans {
        ch.values.reserve_exact(samples);
    }
    let size = data_type.size();
    let data = &bytes[data_start..];
    let mut j = 0usize; // point index of the current group's first point
    let mut at = 0usize; // byte offset into data
    'groups: for _ in 0..groups {
        for (i, ch) in chans.iter_mut().enumerate() {
            let points = &data[at..at + pts_per_group * size];
            at += pts_per_group * size;
            for (k, p) in points.chunks_exact(size).enumerate() {
                if j + k >= samples {
                    break;
                }
                let x = decode(p, data_type, big_endian, ch.scale);
                if !x.is_finite() {
                    return Err(not_finite(
                        file,
                        i + 1,
                        &ch.name,
                        j + k,
                        x,
                        data_start + at - pts_per_group * size + k * size,
                    ));
                }
                ch.values.push(x);
            }
        }
        j += pts_per_group;
        if j >= samples {
            break 'groups;
        }
    }
    Ok(Rpc3File {
        delta_t,
        data_type,
        big_endian,
        pts_per_frame,
        pts_per_group,
        frames,
        header,
        channels: chans,
    })
}
