//! The header records: keyword/value entries written from a file's layout, and read back into
//! the layout of its data, checked against the file's length before anything is allocated.

use super::{err, Channel, DataType, Rpc3Error, ENTRY, KEY, RECORD, VALUE};
use std::collections::HashMap;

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

pub(super) fn check_text(file: &str, keyword: &str, value: &str) -> Result<(), Rpc3Error> {
    if value.len() > VALUE {
        return err(file, format!("{keyword}: {value:?} is longer than {VALUE} bytes"));
    }
    if !value.bytes().all(|b| (0x20..0x7f).contains(&b)) {
        return err(file, format!("{keyword}: {value:?} must be printable ASCII"));
    }
    Ok(())
}

/// The header records for `entries` (the first three are added).
pub(super) fn header_bytes(file: &str, entries: &[(String, String)]) -> Result<Vec<u8>, Rpc3Error> {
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
pub(super) struct Layout {
    pub(super) delta_t: f64,
    pub(super) data_type: DataType,
    pub(super) big_endian: bool,
    pub(super) pts_per_frame: usize,
    pub(super) pts_per_group: usize,
    pub(super) frames: u64,
    pub(super) groups: u64,
    pub(super) samples: usize,
    pub(super) data_start: usize,
    pub(super) header: Vec<(String, String)>,
    pub(super) channels: Vec<Channel>,
}

/// The header records' size in bytes, from the first record: NUM_HEADER_BLOCKS when it reads
/// as such, else one record (then [`parse_header`] names what is wrong, in its own order).
pub(super) fn header_size(bytes: &[u8]) -> usize {
    let blocks = (bytes.len() >= RECORD)
        .then(|| entry(bytes, 1))
        .filter(|(k, _)| k == "NUM_HEADER_BLOCKS")
        .and_then(|(_, v)| v.parse::<usize>().ok())
        .filter(|b| (1..=1 << 16).contains(b));
    blocks.unwrap_or(1) * RECORD
}

/// Parses the header in `bytes` (the file's first bytes, at least its header records when the
/// file has them) of a file of `file_len` bytes. The checks come in the order of the file: the
/// leading entries, the keywords, the data's shape, its size against the file's, the channels.
pub(super) fn parse_header(bytes: &[u8], file_len: u64, file: &str) -> Result<Layout, Rpc3Error> {
    let Leading {
        entries,
        big_endian,
        n_params,
        data_start,
    } = Leading::parse(bytes, file_len, file)?;
    let (header, map) = keywords(bytes, file, entries, n_params)?;
    let h = Header { file, map };
    let shape = Shape::parse(&h)?;
    let (groups, samples) = shape.data_size(&h, file_len, data_start)?;
    let channels = channels(&h, shape.channels, shape.data_type)?;
    Ok(Layout {
        delta_t: shape.delta_t,
        data_type: shape.data_type,
        big_endian,
        pts_per_frame: shape.pts_per_frame,
        pts_per_group: shape.pts_per_group,
        frames: shape.frames,
        groups,
        samples,
        data_start,
        header,
        channels,
    })
}

/// The three entries that open record 1 (FORMAT, NUM_HEADER_BLOCKS, NUM_PARAMS), and where
/// they put the keywords and the data.
struct Leading {
    entries: Vec<(String, String)>,
    big_endian: bool,
    n_params: usize,
    data_start: usize,
}

impl Leading {
    /// Refuses a file that is not RPC III, a FORMAT this reader does not read, and header
    /// records shorter than NUM_HEADER_BLOCKS.
    fn parse(bytes: &[u8], file_len: u64, file: &str) -> Result<Leading, Rpc3Error> {
        if bytes.len() < RECORD {
            return err(
                file,
                format!("truncated: header record 1 has {} of {RECORD} bytes", bytes.len()),
            );
        }
        let fixed = ["FORMAT", "NUM_HEADER_BLOCKS", "NUM_PARAMS"];
        let mut entries = Vec::new();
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
            entries.push((k, v));
        }
        let big_endian = match entries[0].1.as_str() {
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
        let blocks = parse_int(file, "NUM_HEADER_BLOCKS", &entries[1].1, 1, 1 << 16)? as usize;
        let n_params = parse_int(file, "NUM_PARAMS", &entries[2].1, 4, 4 * blocks as u64)? as usize;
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
        Ok(Leading {
            entries,
            big_endian,
            n_params,
            data_start,
        })
    }
}

type Entries = (Vec<(String, String)>, HashMap<String, String>);

/// Every entry in file order (the leading three first) and by keyword: each of the NUM_PARAMS
/// entries has a printable keyword that appears once.
fn keywords(
    bytes: &[u8],
    file: &str,
    leading: Vec<(String, String)>,
    n_params: usize,
) -> Result<Entries, Rpc3Error> {
    let mut header = leading;
    let mut map: HashMap<String, String> = header.iter().cloned().collect();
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
    Ok((header, map))
}

/// The shape of the data as the keywords give it.
struct Shape {
    delta_t: f64,
    channels: usize,
    pts_per_frame: usize,
    pts_per_group: usize,
    frames: u64,
    data_type: DataType,
}

impl Shape {
    /// FILE_TYPE (a time history), DELTA_T, CHANNELS, PTS_PER_FRAME, PTS_PER_GROUP (a multiple
    /// of it), FRAMES, DATA_TYPE and INT_FULL_SCALE, each in range.
    fn parse(h: &Header) -> Result<Shape, Rpc3Error> {
        let file = h.file;
        let file_type = h.required("FILE_TYPE")?;
        if file_type != "TIME_HISTORY" {
            return err(
                file,
                format!("FILE_TYPE: {file_type:?} is not supported (TIME_HISTORY)"),
            );
        }
        let delta_t = match h.real("DELTA_T")? {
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
                format!(
                    "PTS_PER_GROUP: {pts_per_group} is not a multiple of PTS_PER_FRAME = {pts_per_frame}"
                ),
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
        Ok(Shape {
            delta_t,
            channels,
            pts_per_frame,
            pts_per_group,
            frames,
            data_type,
        })
    }

    /// The groups and the points per channel (SAMPLES), before anything is allocated: the data
    /// of FRAMES frames must fill the file after the header to less than one record.
    fn data_size(&self, h: &Header, file_len: u64, data_start: usize) -> Result<(u64, usize), Rpc3Error> {
        let (file, frames, channels) = (h.file, self.frames, self.channels);
        let (pts_per_frame, pts_per_group) = (self.pts_per_frame, self.pts_per_group);
        let groups = frames.div_ceil((pts_per_group / pts_per_frame) as u64);
        let need =
            (groups as u128) * (channels as u128) * (pts_per_group as u128) * (self.data_type.size() as u128);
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
        Ok((groups, samples))
    }
}

/// Channels 1..=n without values: name, unit, a usable SCALE (required for SHORT_INTEGER),
/// the limits.
fn channels(h: &Header, n: usize, data_type: DataType) -> Result<Vec<Channel>, Rpc3Error> {
    let mut chans = Vec::with_capacity(n);
    for n in 1..=n {
        let scale_key = format!("SCALE.CHAN_{n}");
        let scale = match (h.real(&scale_key)?, data_type) {
            (Some(s), _) => s,
            (None, DataType::FloatingPoint) => 1.0,
            (None, DataType::ShortInteger) => {
                return err(h.file, format!("{scale_key}: required keyword is missing"));
            }
        };
        if data_type == DataType::ShortInteger && (scale == 0.0 || !(scale * 32768.0).is_finite()) {
            return err(h.file, format!("{scale_key}: {scale} is not a usable scale"));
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
    Ok(chans)
}
