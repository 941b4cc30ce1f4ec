//! The writer: two passes over the rows (peaks and limits, then the data, group by group).

use super::format_real;
use super::header::{check_text, header_bytes};
use super::{err, ChannelInfo, DataType, Rpc3Error, WriteOptions, INT_FULL_SCALE, RECORD};
use crate::io::atomic::{atomic_write, partial_path, AtomicError};
use std::io::Write;
use std::path::Path;

/// Writes an RPC III time history of `n_points` points of every channel to `w`. `source(j, row)`
/// fills row j (one value per channel); it is called twice for every j in order, first to find
/// each channel's peak and limits, then to write. `progress(done, total)` counts those calls
/// (total = 2·n_points) every 2^16 points and at the end. `file` names the target in errors.
#[allow(clippy::too_many_arguments)]
pub fn write<W: Write>(
    w: W,
    file: &str,
    delta_t: f64,
    channels: &[ChannelInfo],
    n_points: u64,
    opts: &WriteOptions,
    source: impl FnMut(u64, &mut [f64]),
    progress: impl FnMut(u64, u64),
) -> Result<(), Rpc3Error> {
    write_with_entries(w, file, delta_t, channels, n_points, opts, &[], source, progress)
}

/// [`write`] with `extra` header entries (keyword, value) after the fixed ones, e.g. a
/// `COMMENT` that records how the file was made. Keywords of the layout are refused.
#[allow(clippy::too_many_arguments)]
pub fn write_with_entries<W: Write>(
    mut w: W,
    file: &str,
    delta_t: f64,
    channels: &[ChannelInfo],
    n_points: u64,
    opts: &WriteOptions,
    extra: &[(String, String)],
    mut source: impl FnMut(u64, &mut [f64]),
    mut progress: impl FnMut(u64, u64),
) -> Result<(), Rpc3Error> {
    let mut plan = Plan::new(file, delta_t, channels, n_points, opts)?;
    for (k, v) in extra {
        if k.is_empty() || k.len() > super::KEY || !k.bytes().all(|b| b.is_ascii_graphic()) {
            return err(
                file,
                format!("{k:?}: a keyword is 1..{} printable ASCII bytes", super::KEY),
            );
        }
        if plan.fixed_keyword(k) {
            return err(
                file,
                format!("{k}: a keyword of the layout cannot be an extra entry"),
            );
        }
        check_text(file, k, v)?;
    }
    plan.extra = extra;
    let limits = plan.limits(&mut source, &mut progress)?;
    let scales = plan.scales(&limits)?;
    let io = |e: std::io::Error| Rpc3Error {
        file: file.to_string(),
        message: format!("write failed: {e}"),
    };
    w.write_all(&header_bytes(file, &plan.entries(&limits, &scales))?)
        .map_err(io)?;
    plan.write_groups(&mut w, &scales, &mut source, &mut progress)?;
    w.flush().map_err(io)?;
    let total = 2 * n_points;
    progress(total, total);
    Ok(())
}

/// What [`write`] writes, its arguments checked.
struct Plan<'a> {
    file: &'a str,
    delta_t: f64,
    channels: &'a [ChannelInfo],
    n_points: u64,
    opts: &'a WriteOptions,
    pts_per_group: usize,
    frames: u64,
    extra: &'a [(String, String)],
}

/// Each channel's smallest and largest value (pass 1).
struct Limits {
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl<'a> Plan<'a> {
    /// Refuses what cannot be written: no channel or point, a step that is not a number > 0,
    /// frames or groups of no points, a name or unit that is no header text.
    fn new(
        file: &'a str,
        delta_t: f64,
        channels: &'a [ChannelInfo],
        n_points: u64,
        opts: &'a WriteOptions,
    ) -> Result<Plan<'a>, Rpc3Error> {
        if channels.is_empty() {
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
        Ok(Plan {
            file,
            delta_t,
            channels,
            n_points,
            opts,
            pts_per_group,
            frames: n_points.div_ceil(opts.pts_per_frame as u64),
            extra: &[],
        })
    }

    /// Whether `k` is one of the entries the writer writes itself.
    fn fixed_keyword(&self, k: &str) -> bool {
        let limits = Limits {
            lo: vec![0.0; self.channels.len()],
            hi: vec![0.0; self.channels.len()],
        };
        let scales = vec![1.0; self.channels.len()];
        ["FORMAT", "NUM_HEADER_BLOCKS", "NUM_PARAMS"].contains(&k)
            || self.entries(&limits, &scales).iter().any(|(f, _)| f == k)
    }

    /// The error of channel i (0-based) at point j.
    fn point_error<T>(&self, i: usize, j: u64, what: String) -> Result<T, Rpc3Error> {
        let name = &self.channels[i].name;
        err(
            self.file,
            format!("channel {} ({name}), point {j}: {what}", i + 1),
        )
    }

    /// Pass 1: every channel's limits; every value must be finite (and within f32 for
    /// FLOATING_POINT).
    fn limits(
        &self,
        source: &mut impl FnMut(u64, &mut [f64]),
        progress: &mut impl FnMut(u64, u64),
    ) -> Result<Limits, Rpc3Error> {
        let c = self.channels.len();
        let mut row = vec![0.0; c];
        let mut lo = vec![f64::INFINITY; c];
        let mut hi = vec![f64::NEG_INFINITY; c];
        for j in 0..self.n_points {
            source(j, &mut row);
            for (i, &x) in row.iter().enumerate() {
                if !x.is_finite() {
                    return self.point_error(i, j, format!("value {x} is not finite"));
                }
                if self.opts.data_type == DataType::FloatingPoint && x.abs() > f32::MAX as f64 {
                    let what = format!("value {x} is beyond the FLOATING_POINT (f32) range");
                    return self.point_error(i, j, what);
                }
                lo[i] = lo[i].min(x);
                hi[i] = hi[i].max(x);
            }
            if (j + 1) % (1 << 16) == 0 {
                progress(j + 1, 2 * self.n_points);
            }
        }
        Ok(Limits { lo, hi })
    }

    /// Each channel's SCALE: 1 for FLOATING_POINT; for SHORT_INTEGER peak / INT_FULL_SCALE, so
    /// the peak uses the 16-bit range (1 for a channel of zeros).
    fn scales(&self, limits: &Limits) -> Result<Vec<f64>, Rpc3Error> {
        let peak = |i: usize| limits.lo[i].abs().max(limits.hi[i].abs());
        let scales: Vec<f64> = (0..self.channels.len())
            .map(|i| match self.opts.data_type {
                DataType::FloatingPoint => 1.0,
                DataType::ShortInteger if peak(i) > 0.0 => peak(i) / INT_FULL_SCALE as f64,
                DataType::ShortInteger => 1.0,
            })
            .collect();
        for (i, s) in scales.iter().enumerate() {
            if !(s.is_finite() && *s > 0.0) {
                let name = &self.channels[i].name;
                return err(
                    self.file,
                    format!("SCALE.CHAN_{}: peak of {name} gives scale {s}", i + 1),
                );
            }
        }
        Ok(scales)
    }

    /// The header entries after the leading three, in the order written.
    fn entries(&self, limits: &Limits, scales: &[f64]) -> Vec<(String, String)> {
        let (opts, c) = (self.opts, self.channels.len());
        let mut entries: Vec<(String, String)> = vec![
            ("FILE_TYPE".into(), "TIME_HISTORY".into()),
            ("TIME_TYPE".into(), opts.time_type.keyword().into()),
            ("DELTA_T".into(), format_real(self.delta_t)),
            ("CHANNELS".into(), c.to_string()),
            ("PTS_PER_FRAME".into(), opts.pts_per_frame.to_string()),
            ("PTS_PER_GROUP".into(), self.pts_per_group.to_string()),
            ("FRAMES".into(), self.frames.to_string()),
            ("SAMPLES".into(), self.n_points.to_string()),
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
        for (i, ch) in self.channels.iter().enumerate() {
            let n = i + 1;
            entries.push((format!("DESC.CHAN_{n}"), ch.name.clone()));
            entries.push((format!("UNITS.CHAN_{n}"), ch.units.clone()));
            entries.push((format!("SCALE.CHAN_{n}"), format_real(scales[i])));
            entries.push((format!("LOWER_LIMIT.CHAN_{n}"), format_real(limits.lo[i])));
            entries.push((format!("UPPER_LIMIT.CHAN_{n}"), format_real(limits.hi[i])));
            entries.push((format!("MAP.CHAN_{n}"), n.to_string()));
        }
        debug_assert_eq!(entries.len(), FIXED_ENTRIES + ENTRIES_PER_CHANNEL * c);
        entries.extend(self.extra.iter().cloned());
        entries
    }

    /// Pass 2: the data, group by group; points past n_points repeat each channel's last value.
    fn write_groups(
        &self,
        w: &mut impl Write,
        scales: &[f64],
        source: &mut impl FnMut(u64, &mut [f64]),
        progress: &mut impl FnMut(u64, u64),
    ) -> Result<(), Rpc3Error> {
        let (c, g, n_points) = (self.channels.len(), self.pts_per_group, self.n_points);
        let groups = self.frames.div_ceil(self.opts.frames_per_group as u64);
        let mut row = vec![0.0; c];
        let mut block = vec![0.0; c * g]; // [channel][point in group]
        let mut bytes = Vec::with_capacity(c * g * self.opts.data_type.size());
        let mut j = 0u64;
        for _ in 0..groups {
            for k in 0..g {
                if j < n_points {
                    source(j, &mut row);
                    j += 1;
                    if j % (1 << 16) == 0 {
                        progress(n_points + j, 2 * n_points);
                    }
                }
                for i in 0..c {
                    block[i * g + k] = row[i];
                }
            }
            self.encode_group(&block, scales, &mut bytes)?;
            w.write_all(&bytes).map_err(|e| Rpc3Error {
                file: self.file.to_string(),
                message: format!("write failed: {e}"),
            })?;
        }
        Ok(())
    }

    /// One group's points, [channel][point], as the bytes of `DATA_TYPE` (little-endian).
    fn encode_group(&self, block: &[f64], scales: &[f64], bytes: &mut Vec<u8>) -> Result<(), Rpc3Error> {
        let g = self.pts_per_group;
        bytes.clear();
        for (i, points) in block.chunks_exact(g).enumerate() {
            for &x in points {
                match self.opts.data_type {
                    DataType::FloatingPoint => bytes.extend_from_slice(&(x as f32).to_le_bytes()),
                    DataType::ShortInteger => {
                        let q = (x / scales[i]).round();
                        if !(-32768.0..=32767.0).contains(&q) {
                            let name = &self.channels[i].name;
                            let what =
                                format!("channel {} ({name}): count {q} out of the 16-bit range", i + 1);
                            return err(self.file, what);
                        }
                        bytes.extend_from_slice(&(q as i16).to_le_bytes());
                    }
                }
            }
        }
        Ok(())
    }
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
    write_file_with_entries(path, delta_t, channels, n_points, opts, &[], source, progress)
}

/// [`write_file`] with `extra` header entries (see [`write_with_entries`]).
#[allow(clippy::too_many_arguments)]
pub fn write_file_with_entries(
    path: &Path,
    delta_t: f64,
    channels: &[ChannelInfo],
    n_points: u64,
    opts: &WriteOptions,
    extra: &[(String, String)],
    source: impl FnMut(u64, &mut [f64]),
    progress: impl FnMut(u64, u64),
) -> Result<(), Rpc3Error> {
    let name = path.display().to_string();
    let partial = partial_path(path).display().to_string();
    atomic_write(path, |w| {
        write_with_entries(
            w, &name, delta_t, channels, n_points, opts, extra, source, progress,
        )
    })
    .map_err(|e| match e {
        AtomicError::Content(e) => e,
        AtomicError::Write(e) => Rpc3Error {
            file: name.clone(),
            message: format!("cannot write {partial}: {e}"),
        },
        AtomicError::Rename(e) => Rpc3Error {
            file: name.clone(),
            message: format!("cannot rename {partial} to it: {e}"),
        },
    })
}
