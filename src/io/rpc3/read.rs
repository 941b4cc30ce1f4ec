//! The reader: a whole file from its bytes, or one channel of a file on disk streamed a group
//! at a time.

use super::header::{header_size, parse_header, Layout};
use super::{err, DataType, Rpc3Error, Rpc3File, RECORD};
use std::path::Path;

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
    Ok(layout.into_file())
}

impl Layout {
    /// The file of this header, with the channels as they are (their values read or not).
    fn into_file(self) -> Rpc3File {
        Rpc3File {
            delta_t: self.delta_t,
            data_type: self.data_type,
            big_endian: self.big_endian,
            pts_per_frame: self.pts_per_frame,
            pts_per_group: self.pts_per_group,
            frames: self.frames,
            header: self.header,
            channels: self.channels,
        }
    }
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
    let mut layout = parse_header(bytes, bytes.len() as u64, file)?;
    let &Layout {
        data_type,
        big_endian,
        pts_per_group,
        groups,
        samples,
        data_start,
        ..
    } = &layout;
    let chans = &mut layout.channels;
    for ch in chans.iter_mut() {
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
    Ok(layout.into_file())
}
