//! RPC III files (src/io/rpc3/, src/io/drive_rpc3.rs): the byte layout decoded by hand, the
//! round trip of both data types over channel counts, frame and group sizes and a padded last
//! frame, the drive file's channels against the CSV drive file and the line sum, atomic
//! writing, truncated and corrupted files rejected by name, and a fuzz test of the reader.
//! The independent reader (PyPI rpc3-file) is in tests/python/test_rpc3.py.
#![allow(non_snake_case)]

use crate::close_support::assert_close_abs;
use crate::fuzz_support;
use fuzz_support::Rng;
use kingpin::io::drive_file::DriveFile;
use kingpin::io::drive_rpc3::{DriveRpc3, CHANNELS};
use kingpin::io::rpc3::{self, ChannelInfo, DataType, TimeType, WriteOptions, INT_FULL_SCALE};
use kingpin::model::Params;
use kingpin::realize::{Realization, RealizeOptions};
use kingpin::road::IsoClass;
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-rpc3-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Channel i, point j of the synthetic test signals: different peaks, signs and a constant.
fn signal(i: usize, j: u64) -> f64 {
    let t = j as f64 * 0.01;
    match i % 4 {
        0 => 0.05 * (2.0 * t).sin() + 0.01 * (13.0 * t).cos(),
        1 => -95_000.0 + 20_000.0 * (0.7 * t + 1.0).sin(),
        2 => 3.0e-7 * (5.0 * t).sin().powi(3),
        _ => 0.0,
    }
}

fn write_mem(channels: usize, n: u64, opts: &WriteOptions) -> Vec<u8> {
    let info: Vec<ChannelInfo> = (0..channels)
        .map(|i| ChannelInfo::new(&format!("ch_{}", i + 1), ["m", "N", "rad", "-"][i % 4]))
        .collect();
    let mut out = Vec::new();
    rpc3::write(
        &mut out,
        "mem.rsp",
        0.01,
        &info,
        n,
        opts,
        |j, row| {
            for (i, x) in row.iter_mut().enumerate() {
                *x = signal(i, j);
            }
        },
        |_, _| {},
    )
    .unwrap();
    out
}

fn text(b: &[u8]) -> String {
    let end = b.iter().position(|&c| c == 0).unwrap_or(b.len());
    String::from_utf8(b[..end].to_vec()).unwrap()
}

/// The header as (keyword, value) decoded straight from the bytes, and its size.
fn raw_header(bytes: &[u8]) -> (Vec<(String, String)>, usize) {
    let blocks: usize = text(&bytes[128 + 32..256]).parse().unwrap();
    let n: usize = text(&bytes[256 + 32..384]).parse().unwrap();
    let entries = (0..n)
        .map(|i| {
            (
                text(&bytes[i * 128..i * 128 + 32]),
                text(&bytes[i * 128 + 32..(i + 1) * 128]),
            )
        })
        .collect();
    (entries, blocks * 512)
}

#[test]
fn layout_decoded_by_hand_matches_the_rpc_iii_description() {
    let opts = WriteOptions {
        pts_per_frame: 4,
        frames_per_group: 2,
        ..Default::default()
    };
    let n = 19; // 5 frames of 4 (the last padded), 3 groups of 8 points (the last one half empty)
    let bytes = write_mem(3, n, &opts);
    let (h, data_start) = raw_header(&bytes);
    let get = |k: &str| {
        h.iter()
            .find(|(key, _)| key == k)
            .map(|(_, v)| v.as_str())
            .unwrap()
    };
    // Fixed first three entries, then the keywords of the issue.
    assert_eq!(h[0], ("FORMAT".into(), "BINARY".into()));
    assert_eq!(h[1].0, "NUM_HEADER_BLOCKS");
    assert_eq!(h[2], ("NUM_PARAMS".into(), h.len().to_string()));
    assert_eq!(data_start, h.len().div_ceil(4) * 512);
    for (k, v) in [
        ("FILE_TYPE", "TIME_HISTORY"),
        ("TIME_TYPE", "RESPONSE"),
        ("DELTA_T", "0.01"),
        ("CHANNELS", "3"),
        ("PTS_PER_FRAME", "4"),
        ("PTS_PER_GROUP", "8"),
        ("FRAMES", "5"),
        ("SAMPLES", "19"),
        ("DATA_TYPE", "SHORT_INTEGER"),
        ("INT_FULL_SCALE", "32752"),
        ("DESC.CHAN_2", "ch_2"),
        ("UNITS.CHAN_2", "N"),
    ] {
        assert_eq!(get(k), v, "{k}");
    }
    // Every entry is 32 + 96 bytes, NUL-padded; unused entries of the last record are all NUL.
    for i in 0..data_start / 128 {
        let e = &bytes[i * 128..(i + 1) * 128];
        let kl = text(&e[..32]).len();
        assert!(e[kl..32].iter().all(|&b| b == 0) && e[32 + text(&e[32..]).len()..].iter().all(|&b| b == 0));
        if i >= h.len() {
            assert!(e.iter().all(|&b| b == 0));
        }
    }
    // Data: 3 full groups × 3 channels × 8 points of i16; group g, channel c, point k at
    // ((g·3 + c)·8 + k)·2; value = count · SCALE, SCALE = peak / 32752.
    assert_eq!(bytes.len(), data_start + 3 * 3 * 8 * 2);
    for c in 0..3 {
        let peak = (0..n).map(|j| signal(c, j).abs()).fold(0.0, f64::max);
        let scale: f64 = get(&format!("SCALE.CHAN_{}", c + 1)).parse().unwrap();
        assert_eq!(scale, peak / 32752.0);
        let lo: f64 = get(&format!("LOWER_LIMIT.CHAN_{}", c + 1)).parse().unwrap();
        let hi: f64 = get(&format!("UPPER_LIMIT.CHAN_{}", c + 1)).parse().unwrap();
        assert_eq!(lo, (0..n).map(|j| signal(c, j)).fold(f64::INFINITY, f64::min));
        assert_eq!(hi, (0..n).map(|j| signal(c, j)).fold(f64::NEG_INFINITY, f64::max));
        let mut max_count = 0;
        for j in 0..24u64 {
            let (g, k) = (j / 8, j % 8);
            let at = data_start + (((g * 3 + c as u64) * 8 + k) * 2) as usize;
            let count = i16::from_le_bytes([bytes[at], bytes[at + 1]]);
            max_count = max_count.max(count.unsigned_abs());
            // Points past the last one hold the last value (no step to 0 at the end of a drive).
            let x = signal(c, j.min(n - 1));
            assert_close_abs(
                format_args!("c {c} j {j}"),
                count as f64 * scale,
                x,
                0.5 * scale * (1.0 + 1e-9),
            );
        }
        assert_eq!(max_count, 32752, "the peak uses the 16-bit range (channel {c})");
    }
}

#[test]
fn round_trip_both_data_types_any_channel_count_frame_and_group_size() {
    for data_type in [DataType::ShortInteger, DataType::FloatingPoint] {
        for (channels, n, ppf, fpg) in [
            (1, 1, 1, 1),
            (3, 1000, 7, 3),
            (8, 4096, 1024, 1),
            (5, 2049, 1024, 2),
        ] {
            let opts = WriteOptions {
                data_type,
                time_type: TimeType::Drive,
                pts_per_frame: ppf,
                frames_per_group: fpg,
            };
            let bytes = write_mem(channels, n, &opts);
            // The size the CLI's 1 GB guard estimates is the size written, to the byte.
            assert_eq!(rpc3::file_size(channels, n, &opts), Some(bytes.len() as u64));
            let f = rpc3::read_bytes(&bytes, "mem.rsp").unwrap();
            assert_eq!(f.data_type, data_type);
            assert_eq!((f.pts_per_frame, f.pts_per_group), (ppf, ppf * fpg));
            assert_eq!(f.frames, n.div_ceil(ppf as u64));
            assert_eq!(f.get("TIME_TYPE"), Some("DRIVE"));
            assert_eq!(f.delta_t, 0.01);
            assert_eq!(f.channels.len(), channels);
            assert_eq!(f.len() as u64, n);
            for (i, ch) in f.channels.iter().enumerate() {
                assert_eq!(ch.name, format!("ch_{}", i + 1));
                assert_eq!(ch.units, ["m", "N", "rad", "-"][i % 4]);
                for (j, &got) in ch.values.iter().enumerate() {
                    let x = signal(i, j as u64);
                    match data_type {
                        DataType::FloatingPoint => assert_eq!(got, x as f32 as f64),
                        DataType::ShortInteger => assert_close_abs(
                            format_args!("{i} {j}: {got} {x}"),
                            got,
                            x,
                            0.5 * ch.scale * (1.0 + 1e-9),
                        ),
                    }
                }
            }
        }
    }
}

fn params(letter: &str, v: f64) -> Params {
    let mut p = Params::default();
    p.road.S_d0 = IsoClass::from_letter(letter).unwrap().S_d0();
    p.v = v;
    p
}

fn opts(seed: u64) -> RealizeOptions {
    RealizeOptions {
        seed,
        ..Default::default()
    }
}

#[test]
fn drive_channels_are_the_csv_columns_and_the_delayed_line_sums() {
    let p = params("C", 20.0);
    let (duration, dt) = (Some(12.0), 0.002);
    let rpc = DriveRpc3::new(&p, &opts(7), duration, dt).unwrap();
    let csv = DriveFile::new(&p, &opts(7), duration, dt).unwrap();
    assert_eq!(rpc.rows(), csv.rows());
    assert_eq!(rpc.rows(), 6000);
    assert_eq!(
        CHANNELS.map(|c| c.0),
        ["zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6", "F", "F_total"]
    );
    assert_eq!(CHANNELS.map(|c| c.1), ["m", "m", "m", "m", "m", "m", "N", "N"]);
    for j in 0..rpc.rows() {
        let a = rpc.row(j);
        let b = csv.row(j);
        assert_eq!([a[0], a[6], a[7]], [b[1], b[2], b[3]], "row {j}");
    }
    // ζ_i(t) = Re Σ_k Z_k e^{iω_k (t − θ_i)} summed directly over the lines, at a few rows; the
    // file's values are Hermite-interpolated, within Σ_k |Z_k|·(ω_k h)⁴/384.
    let r = Realization::new(&p, &opts(7)).unwrap();
    let theta = p.delays();
    let lines = r.lines();
    let h = r.period() / r.grid_size() as f64;
    let bound: f64 = (0..lines.coeffs().len())
        .map(|k| lines.coeffs()[k].norm() * (lines.omega(k) * h).powi(4) / 384.0)
        .sum();
    assert!(bound < 1e-4 * lines.sigma(), "{bound}");
    for j in (0..rpc.rows()).step_by(577) {
        let t = j as f64 * dt;
        let row = rpc.row(j);
        for i in 0..6 {
            let direct: f64 = (0..lines.coeffs().len())
                .map(|k| {
                    let z = lines.coeffs()[k];
                    let ph = lines.omega(k) * (t - theta[i]);
                    z.re * ph.cos() - z.im * ph.sin()
                })
                .sum();
            assert_close_abs(
                format_args!("row {j} zeta_{}: {} vs {direct}", i + 1, row[i]),
                row[i],
                direct,
                bound,
            );
        }
    }
}

/// The CSV drive file's text, parsed.
fn csv_rows(file: &DriveFile) -> Vec<[f64; 4]> {
    let mut text = Vec::new();
    file.write_csv(&mut text, |_, _| {}).unwrap();
    String::from_utf8(text)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect()
}

#[test]
fn written_drive_file_reads_back_within_half_a_step_of_the_csv_and_exactly_as_float() {
    let p = params("D", 15.0);
    let (duration, dt) = (Some(7.3), 0.001); // 7300 rows: the last frame of 1024 is padded
    let rpc = DriveRpc3::new(&p, &opts(3), duration, dt).unwrap();
    let csv = csv_rows(&DriveFile::new(&p, &opts(3), duration, dt).unwrap());
    for data_type in [DataType::ShortInteger, DataType::FloatingPoint] {
        let path = temp(&format!("drive_{data_type:?}.rsp"));
        let w = WriteOptions {
            data_type,
            ..Default::default()
        };
        let mut calls = 0;
        let mut last = (0, 0);
        rpc.write_file(&path, &w, |d, t| {
            calls += 1;
            last = (d, t);
        })
        .unwrap();
        assert!(calls >= 1 && last == (2 * 7300, 2 * 7300));
        assert!(!kingpin::io::atomic::partial_path(&path).exists());
        let f = rpc3::read_file(&path).unwrap();
        assert_eq!(f.len(), 7300);
        assert_eq!(f.delta_t, dt);
        assert_eq!(f.frames, 8);
        let names: Vec<&str> = f.channels.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, CHANNELS.map(|c| c.0));
        for (col, name) in [(1, "zeta_1"), (2, "F"), (3, "F_total")] {
            let ch = f.channel(name).unwrap();
            for (j, r) in csv.iter().enumerate() {
                let (got, want) = (ch.values[j], r[col]);
                // The CSV prints 10 significant digits: its own rounding is ≤ 5e-10 relative.
                let csv_round = 5e-10 * want.abs();
                let tol = match data_type {
                    DataType::ShortInteger => 0.5 * ch.scale * (1.0 + 1e-9) + csv_round,
                    // f32 rounds to within 2^-24 relative.
                    DataType::FloatingPoint => want.abs() * 2f64.powi(-24) + csv_round,
                };
                assert_close_abs(
                    format_args!("{data_type:?} {name} row {j}: {got} vs {want}"),
                    got,
                    want,
                    tol,
                );
            }
        }
        // Exactly: the float file holds the f32 of the realization, the integer file its counts.
        for j in (0..7300).step_by(13) {
            let row = rpc.row(j as u64);
            for (i, ch) in f.channels.iter().enumerate() {
                match data_type {
                    DataType::FloatingPoint => assert_eq!(ch.values[j], row[i] as f32 as f64),
                    DataType::ShortInteger => {
                        assert_eq!(ch.values[j], (row[i] / ch.scale).round() * ch.scale)
                    }
                }
            }
        }
        // Each SHORT_INTEGER channel's peak sits at ±INT_FULL_SCALE counts.
        if data_type == DataType::ShortInteger {
            for ch in &f.channels {
                let peak = ch.values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                assert_eq!((peak / ch.scale).round(), INT_FULL_SCALE as f64, "{}", ch.name);
            }
        }
    }
}

#[test]
fn writing_is_atomic_and_bad_input_is_named() {
    let info = [ChannelInfo::new("a", "m"), ChannelInfo::new("b", "N")];
    let ok = |j: u64, row: &mut [f64]| {
        row[0] = j as f64;
        row[1] = -(j as f64);
    };
    // An earlier file survives a failed write, and no .partial is left.
    let path = temp("atomic.rsp");
    std::fs::write(&path, b"earlier").unwrap();
    let nan = |j: u64, row: &mut [f64]| {
        row[0] = 1.0;
        row[1] = if j == 77 { f64::NAN } else { 0.0 };
    };
    let e = rpc3::write_file(&path, 0.001, &info, 100, &WriteOptions::default(), nan, |_, _| {}).unwrap_err();
    assert!(e.to_string().contains("channel 2 (b), point 77"), "{e}");
    assert!(e.to_string().contains("atomic.rsp"), "{e}");
    assert_eq!(std::fs::read(&path).unwrap(), b"earlier");
    assert!(!kingpin::io::atomic::partial_path(&path).exists());
    // Unwritable directory: named, nothing created.
    let bad = temp("no-such-dir").join("x.rsp");
    let e = rpc3::write_file(&bad, 0.001, &info, 10, &WriteOptions::default(), ok, |_, _| {}).unwrap_err();
    assert!(e.to_string().contains("no-such-dir/x.rsp.partial"), "{e}");
    assert!(!bad.exists());
    // Bad arguments, each by keyword; and values beyond f32 for FLOATING_POINT (no silent inf).
    let w = |dt: f64, info: &[ChannelInfo], n: u64, o: WriteOptions| {
        rpc3::write(Vec::new(), "x.rsp", dt, info, n, &o, ok, |_, _| {})
            .unwrap_err()
            .to_string()
    };
    let d = WriteOptions::default();
    assert!(w(0.0, &info, 10, d).contains("DELTA_T"));
    assert!(w(f64::NAN, &info, 10, d).contains("DELTA_T"));
    assert!(w(0.001, &[], 10, d).contains("CHANNELS"));
    assert!(w(0.001, &info, 0, d).contains("FRAMES"));
    assert!(w(0.001, &[ChannelInfo::new("a\u{e9}", "m")], 10, d).contains("DESC.CHAN_1"));
    assert!(w(0.001, &[ChannelInfo::new("a", &"m".repeat(97))], 10, d).contains("UNITS.CHAN_1"));
    let big = |_: u64, row: &mut [f64]| row[0] = 1e39;
    let e = rpc3::write(
        Vec::new(),
        "x.rsp",
        0.001,
        &info[..1],
        3,
        &WriteOptions {
            data_type: DataType::FloatingPoint,
            ..d
        },
        big,
        |_, _| {},
    )
    .unwrap_err();
    assert!(e.to_string().contains("FLOATING_POINT"), "{e}");
}

/// A small valid file of each type for the corruption tests.
fn small(data_type: DataType) -> Vec<u8> {
    write_mem(
        3,
        300,
        &WriteOptions {
            data_type,
            pts_per_frame: 64,
            frames_per_group: 2,
            ..Default::default()
        },
    )
}

/// Replaces the value of `keyword` (or the keyword itself with `new_key`).
fn edit(bytes: &[u8], keyword: &str, new_key: Option<&str>, new_value: &str) -> Vec<u8> {
    let mut b = bytes.to_vec();
    let (h, _) = raw_header(bytes);
    let i = h.iter().position(|(k, _)| k == keyword).unwrap();
    if let Some(k) = new_key {
        b[i * 128..i * 128 + 32].fill(0);
        b[i * 128..i * 128 + k.len()].copy_from_slice(k.as_bytes());
    }
    b[i * 128 + 32..(i + 1) * 128].fill(0);
    b[i * 128 + 32..i * 128 + 32 + new_value.len()].copy_from_slice(new_value.as_bytes());
    b
}

fn read_err(bytes: &[u8]) -> String {
    rpc3::read_bytes(bytes, "bad.rsp").unwrap_err().to_string()
}

#[test]
fn truncated_files_are_rejected_naming_the_record() {
    for data_type in [DataType::ShortInteger, DataType::FloatingPoint] {
        let b = small(data_type);
        let (_, data_start) = raw_header(&b);
        for cut in [
            0,
            1,
            127,
            511,
            512,
            data_start - 1,
            data_start,
            data_start + 1,
            b.len() - 600,
            b.len() - 1,
        ] {
            let e = read_err(&b[..cut]);
            assert!(e.starts_with("bad.rsp: truncated"), "cut {cut}: {e}");
            assert!(e.contains(&format!("record {}", cut / 512 + 1)), "cut {cut}: {e}");
        }
        // Record padding after the data is accepted; a whole record more is not.
        let mut longer = b.clone();
        longer.extend_from_slice(&[0; 511]);
        assert!(rpc3::read_bytes(&longer, "ok.rsp").is_ok());
        longer.push(0);
        assert!(read_err(&longer).contains("after the data"));
    }
}

#[test]
fn corrupted_headers_and_data_are_rejected_naming_the_keyword() {
    let b = small(DataType::ShortInteger);
    let cases: Vec<(Vec<u8>, &str)> = vec![
        (edit(&b, "FORMAT", None, "ASCII"), "FORMAT"),
        (edit(&b, "FORMAT", Some("FORMA"), "BINARY"), "FORMAT"),
        (edit(&b, "NUM_HEADER_BLOCKS", None, "x"), "NUM_HEADER_BLOCKS"),
        (edit(&b, "NUM_HEADER_BLOCKS", None, "0"), "NUM_HEADER_BLOCKS"),
        (edit(&b, "NUM_PARAMS", None, "3"), "NUM_PARAMS"),
        (edit(&b, "NUM_PARAMS", None, "999"), "NUM_PARAMS"),
        (edit(&b, "FILE_TYPE", None, "FATIGUE"), "FILE_TYPE"),
        (
            edit(&b, "FILE_TYPE", Some("FILE_TYPO"), "TIME_HISTORY"),
            "FILE_TYPE",
        ),
        (edit(&b, "DELTA_T", None, "0.0x1"), "DELTA_T"),
        (edit(&b, "DELTA_T", None, "-0.01"), "DELTA_T"),
        (edit(&b, "DELTA_T", None, "inf"), "DELTA_T"),
        (edit(&b, "CHANNELS", None, "0"), "CHANNELS"),
        (edit(&b, "CHANNELS", None, "4"), "truncated"),
        (edit(&b, "CHANNELS", None, "2"), "after the data"),
        (edit(&b, "PTS_PER_FRAME", None, "100"), "PTS_PER_GROUP"),
        (edit(&b, "PTS_PER_GROUP", None, "-128"), "PTS_PER_GROUP"),
        (edit(&b, "FRAMES", None, "99999999999"), "truncated"),
        (edit(&b, "FRAMES", None, "1"), "after the data"),
        (edit(&b, "SAMPLES", None, "100000"), "SAMPLES"),
        (edit(&b, "DATA_TYPE", None, "DOUBLE"), "DATA_TYPE"),
        (edit(&b, "DATA_TYPE", None, "FLOATING_POINT"), "truncated"),
        (edit(&b, "INT_FULL_SCALE", None, "40000"), "INT_FULL_SCALE"),
        (edit(&b, "SCALE.CHAN_2", None, "abc"), "SCALE.CHAN_2"),
        (edit(&b, "SCALE.CHAN_2", None, "0"), "SCALE.CHAN_2"),
        (
            edit(&b, "SCALE.CHAN_3", Some("SCALE.CHAN_9"), "1.0"),
            "SCALE.CHAN_3",
        ),
        (edit(&b, "LOWER_LIMIT.CHAN_1", None, "nan"), "LOWER_LIMIT.CHAN_1"),
        (
            edit(&b, "DESC.CHAN_2", Some("UNITS.CHAN_2"), "x"),
            "UNITS.CHAN_2: keyword appears twice",
        ),
        (edit(&b, "OPERATION", Some(""), ""), "empty keyword"),
        (edit(&b, "OPERATION", Some("OP\u{1}"), "x"), "not printable ASCII"),
    ];
    for (bytes, name) in &cases {
        let e = read_err(bytes);
        assert!(e.starts_with("bad.rsp: "), "{e}");
        assert!(e.contains(name), "expected {name:?} in: {e}");
    }
    // A non-finite float in the data names the channel, point and data record.
    let f = small(DataType::FloatingPoint);
    let (_, data_start) = raw_header(&f);
    let mut bad = f.clone();
    // group 1, channel 2, point 5 of the group: point 128 + 5 of channel 2.
    let at = data_start + ((3 + 1) * 128 + 5) * 4;
    bad[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
    let e = read_err(&bad);
    assert!(
        e.contains("channel 2 (ch_2), point 133") && e.contains(&format!("record {}", at / 512 + 1)),
        "{e}"
    );
}

#[test]
fn files_of_other_writers_read_space_padding_big_endian_no_samples_keyword() {
    // Space-padded fields, keywords in another order, no SAMPLES (all frame points are data),
    // no DATA_TYPE (SHORT_INTEGER by default), big-endian data: written by hand here.
    let entries = [
        ("FORMAT", "BINARY_IEEE_BIG_END"),
        ("NUM_HEADER_BLOCKS", "3"),
        ("NUM_PARAMS", "12"),
        ("CHANNELS", "2"),
        ("DELTA_T", "2.5E-03"),
        ("FILE_TYPE", "TIME_HISTORY"),
        ("PTS_PER_GROUP", "4"),
        ("PTS_PER_FRAME", "2"),
        ("FRAMES", "3"),
        ("SCALE.CHAN_1", "0.5"),
        ("SCALE.CHAN_2", "2"),
        ("DESC.CHAN_2", "  Load cell  "),
    ];
    let mut b = vec![b' '; 3 * 512];
    for (i, (k, v)) in entries.iter().enumerate() {
        b[i * 128..i * 128 + k.len()].copy_from_slice(k.as_bytes());
        b[i * 128 + 32..i * 128 + 32 + v.len()].copy_from_slice(v.as_bytes());
    }
    // 2 groups (3 frames of 2 in groups of 2 frames: the last group holds a padding frame).
    let counts: [[i16; 4]; 4] = [[1, 2, 3, 4], [-1, -2, -3, -4], [5, 6, 7, 8], [-5, -6, -7, -8]];
    for g in counts {
        for c in g {
            b.extend_from_slice(&c.to_be_bytes());
        }
    }
    let f = rpc3::read_bytes(&b, "other.rsp").unwrap();
    assert!(f.big_endian);
    assert_eq!(f.delta_t, 2.5e-3);
    assert_eq!(f.channels[0].name, "");
    assert_eq!(f.channels[1].name, "Load cell");
    assert_eq!(f.channels[0].values, [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]);
    assert_eq!(f.channels[1].values, [-2.0, -4.0, -6.0, -8.0, -10.0, -12.0]);
}

/// Mutates a valid file: byte flips, truncation or extension, header values replaced by hostile
/// numbers, entries swapped or duplicated, data bytes set to NaN patterns.
fn mutate(rng: &mut Rng, base: &[u8]) -> Vec<u8> {
    const VALUES: [&str; 16] = [
        "0",
        "1",
        "-1",
        "3",
        "4",
        "65536",
        "4294967296",
        "18446744073709551615",
        "18446744073709551616",
        "1e308",
        "nan",
        "-0",
        "",
        "0.0000001",
        "1099511627776",
        "FLOATING_POINT",
    ];
    let mut b = base.to_vec();
    let (h, _) = raw_header(base);
    for _ in 0..1 + rng.below(4) {
        match rng.below(6) {
            0 if !b.is_empty() => {
                let i = rng.below(b.len());
                b[i] ^= 1 << rng.below(8);
            }
            1 if !b.is_empty() => {
                let i = rng.below(b.len());
                b[i] = rng.next() as u8;
            }
            0..=2 => b.truncate(rng.below(b.len() + 1)),
            3 => {
                let n = rng.below(2048);
                b.extend((0..n).map(|_| rng.next() as u8));
            }
            4 => {
                let i = rng.below(h.len());
                if (i + 1) * 128 <= b.len() {
                    let v = VALUES[rng.below(VALUES.len())];
                    b[i * 128 + 32..(i + 1) * 128].fill(0);
                    b[i * 128 + 32..i * 128 + 32 + v.len()].copy_from_slice(v.as_bytes());
                }
            }
            _ => {
                let (i, j) = (rng.below(h.len()), rng.below(h.len()));
                if (i.max(j) + 1) * 128 <= b.len() {
                    let src = b[j * 128..(j + 1) * 128].to_vec();
                    b[i * 128..(i + 1) * 128].copy_from_slice(&src);
                }
            }
        }
    }
    b
}

#[test]
fn fuzz_the_reader_never_panics_and_what_it_accepts_is_consistent() {
    let cases: u64 = fuzz_support::env_u64("KINGPIN_RPC3_FUZZ_CASES", 100_000);
    let seed: u64 = fuzz_support::env_u64("KINGPIN_RPC3_FUZZ_SEED", 1);
    let bases = [small(DataType::ShortInteger), small(DataType::FloatingPoint)];
    let mut rng = Rng::new(seed);
    let (mut accepted, mut rejected) = (0u64, 0u64);
    let started = std::time::Instant::now();
    for case in 0..cases {
        let b = mutate(&mut rng, &bases[(case % 2) as usize]);
        let result = std::panic::catch_unwind(|| rpc3::read_bytes(&b, "fuzz.rsp"));
        match result {
            Err(_) => panic!("the reader panicked on case {case} (seed {seed}); input: {b:?}"),
            Ok(Err(e)) => {
                assert!(e.file == "fuzz.rsp" && !e.message.is_empty());
                // The streaming reader rejects it too, with read_bytes' message (the header's,
                // or the first bad point's, in the channel that has it).
                if case % 50 == 0 {
                    match stream_all(&b, "fuzz_stream.rsp") {
                        Ok(_) => panic!(
                            "case {case}: read_bytes rejects ({}) but the stream accepts",
                            e.message
                        ),
                        Err(m) => assert!(m.contains(&e.message), "case {case}: {m:?} against {}", e.message),
                    }
                }
                rejected += 1;
            }
            Ok(Ok(f)) => {
                assert!(f.delta_t.is_finite() && f.delta_t > 0.0);
                assert!(!f.channels.is_empty());
                let n = f.len();
                assert!(n as u64 <= f.frames * f.pts_per_frame as u64);
                for ch in &f.channels {
                    assert_eq!(ch.values.len(), n);
                    assert!(ch.values.iter().all(|x| x.is_finite()));
                }
                if case % 50 == 0 {
                    let (h, values) = stream_all(&b, "fuzz_stream.rsp")
                        .unwrap_or_else(|m| panic!("case {case}: read_bytes accepts, the stream: {m:?}"));
                    assert_eq!(h.header, f.header);
                    for (ch, v) in f.channels.iter().zip(&values) {
                        assert_eq!(&ch.values, v, "case {case}");
                    }
                }
                accepted += 1;
            }
        }
    }
    println!(
        "{cases} mutated files (seed {seed}): {accepted} accepted, {rejected} rejected, {:.1} s",
        started.elapsed().as_secs_f64()
    );
    assert!(accepted > 0 && rejected > 0);
}

#[test]
fn rpc3_file_names_by_extension() {
    use std::path::Path;
    for (name, is, drive) in [
        ("a.rsp", true, false),
        ("dir/b.TIM", true, false),
        ("c.drv", true, true),
        ("c.DRV", true, true),
        ("drive.csv", false, false),
        ("rsp", false, false),
        ("x.rsp.partial", false, false),
    ] {
        assert_eq!(rpc3::is_rpc3_path(Path::new(name)), is, "{name}");
        let want = if drive {
            TimeType::Drive
        } else {
            TimeType::Response
        };
        assert_eq!(rpc3::time_type_for_path(Path::new(name)), want, "{name}");
    }
}

/// Every channel of `bytes` through the streaming reader (the file written to disk): the header
/// and each channel's points, or the first error.
fn stream_all(bytes: &[u8], name: &str) -> Result<(rpc3::Rpc3File, Vec<Vec<f64>>), Vec<String>> {
    let path = temp(name);
    std::fs::write(&path, bytes).unwrap();
    let header = rpc3::read_header(&path).map_err(|e| vec![e.message])?;
    let mut values = Vec::new();
    let mut errors = Vec::new();
    for c in 0..header.channels.len() {
        let s = rpc3::ChannelStream::open(&path, c).map_err(|e| vec![e.message])?;
        assert_eq!(s.len(), header_len(&header, bytes));
        match s.collect::<Result<Vec<f64>, _>>() {
            Ok(v) => values.push(v),
            Err(e) => errors.push(e.message),
        }
    }
    if errors.is_empty() {
        Ok((header, values))
    } else {
        Err(errors)
    }
}

/// The point count read_bytes gives, for the length check of the stream (0 when it rejects).
fn header_len(_h: &rpc3::Rpc3File, bytes: &[u8]) -> usize {
    rpc3::read_bytes(bytes, "x").map_or_else(|_| usize::MAX, |f| f.len())
}

/// The streaming reader (one group in memory) gives read_bytes' channels exactly.
#[test]
fn streamed_channels_equal_the_whole_file_reader() {
    for data_type in [DataType::ShortInteger, DataType::FloatingPoint] {
        for (channels, n, ppf, fpg) in [
            (1, 1, 1, 1),
            (3, 1000, 7, 3),
            (5, 2049, 1024, 2),
            (2, 5000, 64, 4),
        ] {
            let opts = WriteOptions {
                data_type,
                time_type: TimeType::Response,
                pts_per_frame: ppf,
                frames_per_group: fpg,
            };
            let bytes = write_mem(channels, n, &opts);
            let whole = rpc3::read_bytes(&bytes, "mem.rsp").unwrap();
            let (header, values) = stream_all(&bytes, "stream.rsp").unwrap();
            assert_eq!(header.header, whole.header);
            assert_eq!(header.delta_t, whole.delta_t);
            for (ch, v) in whole.channels.iter().zip(&values) {
                assert_eq!(&ch.values, v, "{data_type:?} {channels} {n} {ppf} {fpg}");
            }
        }
    }
}
