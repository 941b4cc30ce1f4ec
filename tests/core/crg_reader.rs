//! The OpenCRG reader on the header and data forms of ASAM's own sample files
//! (tests/data/opencrg/crg-txt/handmade_*.crg), one test per form: a block keyword line with an
//! inline comment (`$KD_Definition     ! data definition block`), inline comments after the
//! `#:` and `U:` lines, the LRFI placeholders `*missing*` and `**unused**`, a `$ROAD_CRG` block
//! without `reference_line_start_u`, and a file without `$ROAD_CRG_MODS` (OpenCRG's default
//! modifiers). The expected heights are the numbers written into the file, combined by hand
//! (linear across the long sections); tests/python/test_crg.py compares the samples themselves
//! with the OpenCRG C library.
use crate::close_support::assert_close_abs;
use kingpin::io::crg::{from_crg_bytes, Track};
use kingpin::io::ProfileError;
use kingpin::road::profile::LongitudinalProfile;

/// Eight cross sections every 1 m, three long sections at v = -1, 0, 1 m, and an empty
/// `$ROAD_CRG_MODS` block (no modifiers: the heights as written).
const HEADER: &str = "$CT
regression file of the OpenCRG reader
$
$ROAD_CRG
REFERENCE_LINE_START_U = 0.0
REFERENCE_LINE_END_U = 7.0
REFERENCE_LINE_INCREMENT = 1.0
LONG_SECTION_V_RIGHT = -1.0
LONG_SECTION_V_LEFT = 1.0
LONG_SECTION_V_INCREMENT = 1.0
$
$KD_DEFINITION
#:LRFI
D:long section 1,m
D:long section 2,m
D:long section 3,m
$
$ROAD_CRG_MODS
$
";

const NU: usize = 8;

/// The height written for long section j (0: v = -1 m, 1: v = 0, 2: v = 1 m) at cross section i.
fn z(j: usize, i: usize) -> f64 {
    let i = i as f64;
    match j {
        0 => 0.001 * i,
        1 => 0.0024 + 0.002 * i,
        _ => 0.01 - 0.001 * i,
    }
}

/// `header` (lines replaced as `edits` say: each `from` must occur), then the `$$$$` line and
/// one LRFI line per record; `field(j, i)` replaces a value's 10 characters.
fn crg(edits: &[(&str, &str)], field: impl Fn(usize, usize) -> Option<&'static str>) -> Vec<u8> {
    let mut s = HEADER.to_string();
    for (from, to) in edits {
        assert!(s.contains(from), "{from:?} is not in the header");
        s = s.replacen(from, to, 1);
    }
    s.push_str(&"$".repeat(80));
    s.push('\n');
    for i in 0..NU {
        for j in 0..3 {
            match field(j, i) {
                Some(f) => {
                    assert_eq!(f.len(), 10);
                    s.push_str(f);
                }
                None => s.push_str(&format!("{:>10.7}", z(j, i))),
            }
        }
        s.push('\n');
    }
    s.into_bytes()
}

fn plain(j: usize, i: usize) -> Option<&'static str> {
    let _ = (j, i);
    None
}

fn read(bytes: &[u8], v: f64) -> Result<LongitudinalProfile, ProfileError> {
    from_crg_bytes(bytes, "road.crg", Track::Offset(v))
}

/// The line of record i (0-based) in a file of `crg(edits, ..)`.
fn record_line(edits: &[(&str, &str)], i: usize) -> usize {
    let mut s = HEADER.to_string();
    for (from, to) in edits {
        s = s.replacen(from, to, 1);
    }
    s.lines().count() + 2 + i
}

fn assert_heights(p: &LongitudinalProfile, want: impl Fn(usize) -> f64) {
    assert_eq!(p.z.len(), NU);
    for (i, &zi) in p.z.iter().enumerate() {
        let w = want(i);
        assert_close_abs(format_args!("cross section {i}: {zi}, want {w}"), zi, w, 1e-12);
    }
}

#[test]
fn the_plain_file_reads_as_written() {
    let b = crg(&[], plain);
    let p = read(&b, 0.0).unwrap();
    assert_eq!((p.x0, p.dx), (0.0, 1.0));
    assert_heights(&p, |i| z(1, i));
    assert_heights(&read(&b, 0.5).unwrap(), |i| (z(1, i) + z(2, i)) / 2.0);
    assert_heights(&read(&b, -1.0).unwrap(), |i| z(0, i));
}

/// The C library opens a block at a line that begins with its keyword, in any case: ASAM's
/// samples write `$KD_Definition` and `$ROAD_CRG` followed by blanks and an `!` comment.
#[test]
fn a_block_keyword_line_opens_its_block_whatever_follows_the_keyword_and_in_any_case() {
    for edits in [
        &[(
            "$KD_DEFINITION\n",
            "$KD_Definition                   ! data definition block\n",
        )][..],
        &[
            (
                "$ROAD_CRG\n",
                "$ROAD_CRG                                          ! crg road parameters\n",
            ),
            ("$KD_DEFINITION\n", "$KD_Definition\n"),
        ],
        &[
            ("$ROAD_CRG\n", "$road_crg\n"),
            ("$KD_DEFINITION\n", "$kd_definition ! data\n"),
        ],
    ] {
        let p = read(&crg(edits, plain), 0.5).unwrap_or_else(|e| panic!("{edits:?}: {e}"));
        assert_heights(&p, |i| (z(1, i) + z(2, i)) / 2.0);
    }
}

#[test]
fn an_inline_comment_after_the_format_line_or_the_u_line_is_not_part_of_it() {
    for edits in [
        &[(
            "#:LRFI\n",
            "#:LRFI                           ! one of the men readable IPLOS formats\n",
        )][..],
        &[(
            "#:LRFI\n",
            "#:LRFI\nU:reference line u,m,0,1.0     ! virtual channel, only for IPLOS viewing\n",
        )],
        &[(
            "D:long section 2,m\n",
            "D:long section 2,m                        !            on reference line\n",
        )],
    ] {
        let p = read(&crg(edits, plain), 0.0).unwrap_or_else(|e| panic!("{edits:?}: {e}"));
        assert_heights(&p, |i| z(1, i));
    }
}

/// `*missing*` (any field that starts with `*`) is NaN; with no modifiers it stays NaN, so a
/// track next to it is refused at the record's line, and a track away from it is read.
#[test]
fn the_lrfi_placeholder_missing_is_nan() {
    let b = crg(&[], |j, i| (j == 2 && i == 5).then_some(" *missing*"));
    assert_heights(&read(&b, -0.5).unwrap(), |i| (z(0, i) + z(1, i)) / 2.0);
    let e = read(&b, 0.5).unwrap_err().to_string();
    let line = record_line(&[], 5);
    assert!(e.starts_with(&format!("road.crg:{line}:")), "{e}");
    assert!(e.contains("NaN"), "{e}");
}

/// `**unused**` is 0, as the C library reads it (ASAM's samples write it for the slope and the
/// heading of the first cross section, which no segment ends at).
#[test]
fn the_lrfi_placeholder_unused_is_zero() {
    let b = crg(&[], |j, i| (j == 0 && i == 2).then_some("**unused**"));
    let at = |i: usize| if i == 2 { 0.0 } else { z(0, i) };
    assert_heights(&read(&b, -1.0).unwrap(), at);
    assert_heights(&read(&b, -0.5).unwrap(), |i| (at(i) + z(1, i)) / 2.0);
}

/// The specification's default of `reference_line_start_u` is 0 (ASAM's minimalist samples
/// leave it out); the increment has none.
#[test]
fn reference_line_start_u_defaults_to_zero() {
    for edits in [
        &[("REFERENCE_LINE_START_U = 0.0\n", "")][..],
        &[("REFERENCE_LINE_START_U = 0.0\nREFERENCE_LINE_END_U = 7.0\n", "")],
    ] {
        let p = read(&crg(edits, plain), 0.0).unwrap_or_else(|e| panic!("{edits:?}: {e}"));
        assert_eq!((p.x0, p.dx), (0.0, 1.0));
        assert_heights(&p, |i| z(1, i));
    }
    let moved = [
        ("REFERENCE_LINE_START_U = 0.0\n", "REFERENCE_LINE_START_U = 2.5\n"),
        ("REFERENCE_LINE_END_U = 7.0\n", "REFERENCE_LINE_END_U = 9.5\n"),
    ];
    assert_eq!(read(&crg(&moved, plain), 0.0).unwrap().x0, 2.5);
}

#[test]
fn a_missing_increment_is_named_alone() {
    let b = crg(&[("REFERENCE_LINE_INCREMENT = 1.0\n", "")], plain);
    let e = read(&b, 0.0).unwrap_err().to_string();
    assert!(e.starts_with("road.crg"), "{e}");
    assert!(e.contains("reference_line_increment"), "{e}");
    assert!(!e.contains("reference_line_start_u"), "{e}");
}

/// Without a `$ROAD_CRG_MODS` block the C library applies its default modifiers: the reference
/// point (u_start, v = 0) moves to z = 0, and a NaN takes the last valid value of its cross
/// section (from the right: here long section 2's). An empty block applies none.
#[test]
fn without_a_mods_block_the_default_modifiers_apply() {
    let start_z = (
        "LONG_SECTION_V_INCREMENT = 1.0\n",
        "LONG_SECTION_V_INCREMENT = 1.0\nREFERENCE_LINE_START_Z = 5.0\n",
    );
    let no_block = ("$ROAD_CRG_MODS\n$\n", "");
    let missing = |j: usize, i: usize| (j == 2 && i == 5).then_some(" *missing*");
    // z at (u_start, v = 0) as written: 5 m + long section 2's first value, 2.4 mm.
    let z00 = 5.0 + z(1, 0);
    let p = read(&crg(&[start_z, no_block], plain), 0.0).unwrap();
    assert_close_abs(format_args!("{}", p.z[0]), p.z[0], 0.0, 1e-12);
    assert_heights(&p, |i| 5.0 + z(1, i) - z00);
    let kept = read(&crg(&[start_z], plain), 0.0).unwrap();
    assert_heights(&kept, |i| 5.0 + z(1, i));
    let p = read(&crg(&[start_z, no_block], missing), 0.5).unwrap();
    let third = |i: usize| if i == 5 { z(1, i) } else { z(2, i) };
    assert_heights(&p, |i| 5.0 + (z(1, i) + third(i)) / 2.0 - z00);
}
