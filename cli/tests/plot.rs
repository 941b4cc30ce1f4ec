//! `kingpin plot`: the figures of Figs. 7–16 as PNG and SVG, headless, on the documented layout
//! (docs/plots.md), with bad input refused by flag and nothing half-written.
use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const KINGPIN: &str = env!("CARGO_BIN_EXE_kingpin");

/// The figure names of docs/plots.md written without --mission.
const NAMES: [&str; 9] = [
    "fig07_iso_classes",
    "fig08_footprint",
    "fig09_S_df",
    "fig10_H_F",
    "fig11_S_F",
    "fig12_3sigma_speed",
    "fig13_F_t",
    "fig14_3sigma_check",
    "fig15_rainflow_matrix",
];
/// Written only with --mission.
const MISSION_FIGURE: &str = "fig16_mission_damage";

/// docs/plots.md: the first curve colours, in legend order.
const PALETTE: [[u8; 3]; 5] = [
    [0x1f, 0x77, 0xb4],
    [0xd6, 0x27, 0x28],
    [0x2c, 0xa0, 0x2c],
    [0xff, 0x7f, 0x0e],
    [0x94, 0x67, 0xbd],
];

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-plot-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `kingpin` where no font can be found: no fontconfig configuration, an empty HOME and XDG
/// directories, no other environment.
fn kingpin_without_fonts(args: &[&str], home: &Path) -> Output {
    Command::new(KINGPIN)
        .args(args)
        .env_clear()
        .env("FONTCONFIG_FILE", "/dev/null")
        .env("FONTCONFIG_PATH", home.join("no-fontconfig"))
        .env("HOME", home)
        .env("XDG_DATA_HOME", home.join("no-data"))
        .env("XDG_DATA_DIRS", home.join("no-data-dirs"))
        .env("XDG_CONFIG_HOME", home.join("no-config"))
        .output()
        .unwrap()
}

fn kingpin(args: &[&str]) -> Output {
    Command::new(KINGPIN).args(args).output().unwrap()
}

struct Image {
    width: u32,
    height: u32,
    rgb: Vec<[u8; 3]>,
}

impl Image {
    fn at(&self, x: u32, y: u32) -> [u8; 3] {
        self.rgb[(y * self.width + x) as usize]
    }
}

fn decode_png(path: &Path) -> Image {
    let mut decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder
        .read_info()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader
        .next_frame(&mut buf)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let channels = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("{}: colour type {other:?}", path.display()),
    };
    let rgb = buf[..info.buffer_size()]
        .chunks_exact(channels)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    Image {
        width: info.width,
        height: info.height,
        rgb,
    }
}

/// Parses the whole document as XML (end tags must match); the root element's attributes.
fn parse_svg(path: &Path) -> Vec<(String, String)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut reader = quick_xml::Reader::from_str(&text);
    let mut root = None;
    let mut depth = 0i64;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(e)) => {
                if root.is_none() {
                    assert_eq!(e.name().as_ref(), "svg", "{}", path.display());
                    root = Some(
                        e.attributes()
                            .map(|a| {
                                let a = a.unwrap();
                                (a.key.as_ref().to_string(), a.value.to_string())
                            })
                            .collect(),
                    );
                }
                depth += 1;
            }
            Ok(quick_xml::events::Event::End(_)) => depth -= 1,
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(_) => {}
            Err(e) => panic!("{}: not XML: {e}", path.display()),
        }
    }
    assert_eq!(depth, 0, "{}: unclosed elements", path.display());
    root.unwrap_or_else(|| panic!("{}: no root element", path.display()))
}

fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn every_figure_is_written_headless_with_no_fonts_as_a_full_png_and_an_svg() {
    let home = temp("headless");
    let out = home.join("figures");
    let o = kingpin_without_fonts(&["plot", "--out", out.to_str().unwrap()], &home);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    let mut expected: Vec<String> = NAMES
        .iter()
        .flat_map(|n| [format!("{n}.png"), format!("{n}.svg")])
        .collect();
    expected.sort();
    assert_eq!(listing(&out), expected, "no .partial file is left");
    for name in NAMES {
        assert!(
            stdout.contains(&format!("{name}.png, .svg (1000x700 px)")),
            "{stdout}"
        );
        let img = decode_png(&out.join(format!("{name}.png")));
        assert_eq!(
            (img.width, img.height),
            (1000, 700),
            "{name}: the documented size"
        );
        // Not blank: a white background with enough drawn pixels and colours, curves included.
        let white = [255, 255, 255];
        assert_eq!(img.at(0, 0), white, "{name}: background");
        let drawn = img.rgb.iter().filter(|p| **p != white).count();
        assert!(
            drawn > img.rgb.len() / 50,
            "{name}: only {drawn} non-background pixels"
        );
        let colours: HashSet<[u8; 3]> = img.rgb.iter().copied().collect();
        assert!(colours.len() >= 16, "{name}: only {} colours", colours.len());
        // Text is drawn: dark anti-aliased pixels in the title band above the plot area.
        let title_ink = (0..1000)
            .flat_map(|x| (0..55).map(move |y| (x, y)))
            .filter(|&(x, y)| img.at(x, y).iter().all(|&c| c < 100))
            .count();
        assert!(title_ink > 300, "{name}: no title text ({title_ink} dark pixels)");
        // Fig. 15 has no curve, its cells are probed by the_rainflow_matrix_... below.
        if name != "fig15_rainflow_matrix" {
            let first_curve = img.rgb.iter().filter(|p| **p == PALETTE[0]).count();
            assert!(
                first_curve > 100,
                "{name}: the first curve colour has {first_curve} pixels"
            );
        }

        let attrs = parse_svg(&out.join(format!("{name}.svg")));
        let get = |k: &str| attrs.iter().find(|a| a.0 == k).map(|a| a.1.as_str());
        assert_eq!(
            (get("width"), get("height")),
            (Some("1000"), Some("700")),
            "{name}.svg"
        );
    }
    // Every speed has its colour in the speed figures (Figs. 9-11, 13).
    for name in ["fig09_S_df", "fig10_H_F", "fig11_S_F", "fig13_F_t"] {
        let img = decode_png(&out.join(format!("{name}.png")));
        for (i, c) in PALETTE.iter().enumerate() {
            let n = img.rgb.iter().filter(|p| *p == c).count();
            assert!(n > 100, "{name}: speed {} ({c:?}) has {n} pixels", i + 1);
        }
    }
}

#[test]
fn the_h_f_peak_sits_at_the_11_hz_column_of_the_documented_axis() {
    // docs/plots.md: a 1000x700 figure has its plot area at columns 100..800 and rows 60..630;
    // Fig. 10's x axis is f = 0..20 Hz (f_max), linear. The paper's eq. (74) puts the six
    // unsprung-mass modes at 11.01-11.05 Hz, where |H_F| of the default set peaks.
    let dir = temp("probe");
    let o = kingpin(&["plot", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = decode_png(&dir.join("fig10_H_F.png"));
    let (left, right, top, bottom) = (100u32, 800u32, 60u32, 630u32);
    let col_11 = left as f64 + 11.0 / 20.0 * (right - left) as f64;
    // The highest curve pixel of any speed inside the plot area.
    let mut best: Option<(u32, u32)> = None;
    for y in top..bottom {
        for x in left..right {
            if PALETTE.contains(&img.at(x, y)) {
                best = Some((x, y));
                break;
            }
        }
        if best.is_some() {
            break;
        }
    }
    let (x, y) = best.expect("no curve pixel in the plot area");
    let tolerance = 0.015 * (right - left) as f64; // 0.3 Hz
    assert!(
        (x as f64 - col_11).abs() <= tolerance,
        "the highest point of |H_F| is at column {x} ({:.2} Hz), not at 11 Hz (column {col_11})",
        (x - left) as f64 / (right - left) as f64 * 20.0
    );
    // And it is the top of the data: the y axis ends within 25 % above it.
    assert!(y < top + (bottom - top) / 4, "peak row {y}");
}

#[test]
fn the_readme_figures_are_what_docs_figures_sh_writes() {
    let dir = temp("docs");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let status = Command::new("bash")
        .arg(root.join("docs/figures.sh"))
        .arg(&dir)
        .env("KINGPIN", KINGPIN)
        .status()
        .unwrap();
    assert!(status.success());
    for name in ["fig10_H_F.png", "fig12_3sigma_speed.png"] {
        let fresh = std::fs::read(dir.join(name)).unwrap();
        let committed = std::fs::read(root.join("docs").join(name)).unwrap();
        assert!(
            fresh == committed,
            "docs/{name} is not current: run docs/figures.sh and commit it"
        );
        let img = decode_png(&root.join("docs").join(name));
        assert_eq!((img.width, img.height), (800, 500), "docs/{name}");
        assert!(
            committed.len() < 100_000,
            "docs/{name}: {} bytes",
            committed.len()
        );
    }
}

/// Exit status 2, a message naming `flag`, nothing new in `dir` (and no output directory made).
fn refused(args: &[&str], flag: &str, dir: &Path) {
    let before = listing(dir);
    let o = kingpin(args);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(stderr.contains(flag), "{args:?}: {stderr}");
    assert!(o.stdout.is_empty(), "{args:?}");
    assert_eq!(listing(dir), before, "{args:?} left files behind");
}

#[test]
fn bad_input_is_refused_by_flag_with_status_2_and_nothing_written() {
    let dir = temp("bad");
    let out = dir.join("figures");
    let out_s = out.to_str().unwrap();
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let missing_parent = dir.join("no/such/dir");
    for (args, flag) in [
        (vec!["plot", "--out", out_s, "--road", "Z"], "--road"),
        (vec!["plot", "--out", out_s, "--road", "C,D"], "--road"),
        (vec!["plot", "--out", out_s, "--speeds", "-5"], "--speeds"),
        (vec!["plot", "--out", out_s, "--speeds", "5,abc"], "--speeds"),
        (vec!["plot", "--out", out_s, "--speeds", "0"], "--speeds"),
        (
            vec!["plot", "--out", out_s, "--speeds", "1,2,3,4,5,6,7,8,9,10,11"],
            "--speeds",
        ),
        (vec!["plot", "--out", out_s, "--size", "10x10"], "--size"),
        (vec!["plot", "--out", out_s, "--size", "wide"], "--size"),
        (vec!["plot", "--out", file.to_str().unwrap()], "--out"),
        (vec!["plot", "--out", missing_parent.to_str().unwrap()], "--out"),
        (vec!["plot"], "--out"),
    ] {
        refused(&args, flag, &dir);
    }
    assert_eq!(std::fs::read(&file).unwrap(), b"x");
}

#[test]
fn a_failed_write_removes_every_partial_file_and_keeps_earlier_figures() {
    let dir = temp("partial");
    let dir_s = dir.to_str().unwrap();
    // An earlier figure stays untouched, and the write of a later one cannot succeed: its
    // .partial name is taken by a directory.
    std::fs::write(dir.join("fig07_iso_classes.png"), b"earlier").unwrap();
    std::fs::create_dir(dir.join("fig11_S_F.svg.partial")).unwrap();
    let o = kingpin(&["plot", "--out", dir_s]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--out") && stderr.contains("fig11_S_F.svg"),
        "{stderr}"
    );
    assert_eq!(
        listing(&dir),
        ["fig07_iso_classes.png", "fig11_S_F.svg.partial"],
        "only what was there before"
    );
    assert_eq!(
        std::fs::read(dir.join("fig07_iso_classes.png")).unwrap(),
        b"earlier"
    );
}

#[test]
fn an_unwritable_out_directory_is_refused() {
    let dir = temp("readonly");
    let ro = dir.join("ro");
    std::fs::create_dir(&ro).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    // Root ignores the mode bits; /proc refuses new files to everyone. Take whichever refuses.
    let probe = ro.join("probe");
    let target = if std::fs::write(&probe, b"").is_err() {
        ro.clone()
    } else {
        std::fs::remove_file(&probe).unwrap();
        PathBuf::from("/proc")
    };
    let o = kingpin(&["plot", "--out", target.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("--out: cannot write"), "{stderr}");
    if target == ro {
        assert!(listing(&ro).is_empty());
    }
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn the_parameter_set_and_the_road_reach_the_figures() {
    let dir = temp("inputs");
    let run = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let mut args = vec!["plot", "--out", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        let o = kingpin(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out
    };
    let default = run("default", &[]);
    let printed = run("printed", &["--preset", "paper-as-printed"]);
    let road_d = run("road-d", &["--road", "D"]);
    let read = |d: &Path, f: &str| std::fs::read(d.join(f)).unwrap();
    // The preset changes the model (|H_F|), not the road figures.
    assert_ne!(read(&default, "fig10_H_F.png"), read(&printed, "fig10_H_F.png"));
    assert_eq!(
        read(&default, "fig07_iso_classes.png"),
        read(&printed, "fig07_iso_classes.png")
    );
    // The road changes S_df and S_F, not |H_F|.
    assert_ne!(read(&default, "fig09_S_df.png"), read(&road_d, "fig09_S_df.png"));
    assert_ne!(read(&default, "fig11_S_F.png"), read(&road_d, "fig11_S_F.png"));
    assert_eq!(read(&default, "fig10_H_F.png"), read(&road_d, "fig10_H_F.png"));
    // Deterministic: the same call gives the same bytes.
    let again = run("again", &[]);
    for name in NAMES {
        for ext in ["png", "svg"] {
            let f = format!("{name}.{ext}");
            assert!(
                read(&default, &f) == read(&again, &f),
                "{f} differs between two runs"
            );
        }
    }
}

#[test]
fn the_binary_links_no_font_library() {
    // By construction: no fontconfig/freetype in the build (tests/lib_dependencies.rs), so the
    // executable names none of their libraries or configuration files.
    let exe = std::fs::read(KINGPIN).unwrap();
    for needle in [&b"libfontconfig"[..], b"libfreetype", b"fonts.conf"] {
        assert!(
            !exe.windows(needle.len()).any(|w| w == needle),
            "the kingpin binary mentions {}",
            String::from_utf8_lossy(needle)
        );
    }
    // The embedded font is in it (its first 64 bytes: the header and table directory).
    let font = std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("fonts/DejaVuSans.ttf")).unwrap();
    assert!(font.len() < 1_000_000);
    assert!(
        exe.windows(64).any(|w| w == &font[..64]),
        "DejaVuSans.ttf is not embedded"
    );
}

/// docs/plots.md: the stops of Fig. 15's colour map, from the fewest cycles to the most.
const HEAT_STOPS: [[u8; 3]; 5] = [
    [0xfd, 0xe7, 0x25],
    [0x5e, 0xc9, 0x62],
    [0x21, 0x91, 0x8c],
    [0x3b, 0x52, 0x8b],
    [0x44, 0x01, 0x54],
];
const HEAT_LOW: [u8; 3] = HEAT_STOPS[0];
const HEAT_HIGH: [u8; 3] = HEAT_STOPS[4];

/// docs/plots.md: the colour of t in 0..1, linear between the stops.
fn heat(t: f64) -> [f64; 3] {
    let x = t * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f64;
    let (a, b) = (HEAT_STOPS[i], HEAT_STOPS[i + 1]);
    [0, 1, 2].map(|k| a[k] as f64 + f * (b[k] as f64 - a[k] as f64))
}

/// A colour, not white, black or a grey (grid lines, text and its anti-aliasing are grey).
fn coloured(p: [u8; 3]) -> bool {
    let (lo, hi) = (p.iter().min().unwrap(), p.iter().max().unwrap());
    hi - lo > 30
}

#[test]
fn the_rainflow_matrix_cells_are_the_library_count_binned_in_the_test() {
    use kingpin::fatigue::rainflow::count;
    use kingpin::fatigue::SnOptions;
    use kingpin::model::{Params, F_INDEX};
    use kingpin::realize::realization::Realization;
    use kingpin::realize::RealizeOptions;
    use kingpin::road::IsoClass;

    let dir = temp("rainflow");
    let o = kingpin(&["plot", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = decode_png(&dir.join("fig15_rainflow_matrix.png"));
    assert_eq!((img.width, img.height), (1000, 700));

    // docs/plots.md: F of Fig. 13's realization at the first speed (5 m/s), road C, seed 1, over
    // the whole period, counted (ASTM E1049-85) and binned 32x32 here: ranges over [0, max - min]
    // (x axis), means over [min, max] (y axis), the upper edge in the last bin.
    let defaults = Params::default();
    let p = Params {
        v: 5.0,
        road: kingpin::model::Road {
            S_d0: IsoClass::from_letter("C").unwrap().S_d0(),
            ..defaults.road
        },
        ..defaults
    };
    let opts = RealizeOptions {
        f_max: 20.0,
        seed: 1,
        ..RealizeOptions::default()
    };
    let r = Realization::new(&p, &opts).unwrap();
    let f = r.output_values(F_INDEX, r.grid_size()).unwrap();
    let (cycles, _) = count(&f, SnOptions::default()).unwrap();
    let lo = f.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = f.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    const B: usize = 32;
    let bin = |x: f64, a: f64, b: f64| (((x - a) / (b - a) * B as f64) as usize).min(B - 1);
    let mut m = [[0.0f64; B]; B];
    for c in &cycles {
        m[bin(c.range, 0.0, hi - lo)][bin(c.mean, lo, hi)] += c.count;
    }
    let max = m.iter().flatten().cloned().fold(0.0, f64::max);
    let min = m
        .iter()
        .flatten()
        .cloned()
        .filter(|c| *c > 0.0)
        .fold(f64::INFINITY, f64::min);
    assert!(max > min, "the matrix has distinct counts");

    // Cell (i, j) has its centre at the documented axis mapping of the 1000x700 plot area.
    let (left, right, top, bottom) = (100.0, 800.0, 60.0, 630.0);
    let centre = |i: usize, j: usize| {
        let x = left + (i as f64 + 0.5) / B as f64 * (right - left);
        let y = bottom - (j as f64 + 0.5) / B as f64 * (bottom - top);
        img.at(x as u32, y as u32)
    };
    let mut highest = Vec::new();
    for (i, row) in m.iter().enumerate() {
        for (j, &n) in row.iter().enumerate() {
            let px = centre(i, j);
            assert_eq!(
                coloured(px),
                n > 0.0,
                "cell range bin {i}, mean bin {j} with {n} cycles has the pixel {px:?}"
            );
            if n > 0.0 {
                // Log scale between the fewest and the most cycles of the matrix.
                let t = (n.log10() - min.log10()) / (max.log10() - min.log10());
                let want = heat(t);
                assert!(
                    (0..3).all(|k| (px[k] as f64 - want[k]).abs() <= 1.0),
                    "bin {i},{j}: {n} cycles (t = {t:.3}) drawn as {px:?}, the colour map gives {want:?}"
                );
            }
            if n == max {
                assert_eq!(px, HEAT_HIGH, "the most cycles ({n}) at bin {i},{j}");
                highest.push(i);
            } else {
                assert_ne!(px, HEAT_HIGH, "bin {i},{j} has {n} < {max} cycles");
            }
            if n == min {
                assert_eq!(px, HEAT_LOW, "the fewest cycles ({n}) at bin {i},{j}");
            }
        }
    }
    // Most cycles are small: the highest cell lies in the first eighth of the ranges.
    assert!(
        highest.iter().all(|&i| i < B / 8),
        "highest-count cells at range bins {highest:?}"
    );
    // Every coloured pixel left of the legend lies inside the plot area.
    for y in 0..img.height {
        for x in 0..800 {
            if coloured(img.at(x, y)) {
                assert!(
                    (100..800).contains(&x) && (60..630).contains(&y),
                    "coloured pixel {:?} at ({x}, {y}) outside the plot area",
                    img.at(x, y)
                );
            }
        }
    }
    // The colour bar: columns 820..844, rows 100..610, the most cycles at the top.
    let near = |p: [u8; 3], q: [u8; 3]| p.iter().zip(q).all(|(a, b)| (*a as i32 - b as i32).abs() <= 4);
    assert!(near(img.at(832, 101), HEAT_HIGH), "{:?}", img.at(832, 101));
    assert!(near(img.at(832, 608), HEAT_LOW), "{:?}", img.at(832, 608));
}

const PLOT_MISSION: &str = r#"
life_km = 1000000
[[segment]]
road = "C"
speed = 25
share = 0.6
[[segment]]
road = "C"
speed = 15
share = 0.25
[[segment]]
road = "D"
speed = 10
share = 0.15
"#;

#[test]
fn the_mission_bars_are_as_tall_as_the_damage_shares() {
    let dir = temp("mission");
    let file = dir.join("mission.toml");
    std::fs::write(&file, PLOT_MISSION).unwrap();
    // Default k = 5, and --k 3 (the damage shares shift towards the smoother segments).
    let k5 = bar_heights_against_evaluate(&dir, &file, None);
    let k3 = bar_heights_against_evaluate(&dir, &file, Some(3.0));
    assert!(k5[0] < k3[0], "--k reaches Fig. 16: {k5:?} {k3:?}");
}

/// Runs `kingpin plot --mission FILE [--k K]`, checks Fig. 16's bars against
/// `mission::evaluate` and returns the shares.
fn bar_heights_against_evaluate(dir: &Path, file: &Path, k: Option<f64>) -> Vec<f64> {
    use kingpin_cli::mission::{evaluate, DefaultVehicle, Mission};
    let out = dir.join(format!("figures-{k:?}"));
    let k_text = k.map(|k| k.to_string());
    let mut args = vec![
        "plot",
        "--out",
        out.to_str().unwrap(),
        "--mission",
        file.to_str().unwrap(),
    ];
    if let Some(t) = &k_text {
        args.extend(["--k", t.as_str()]);
    }
    let o = kingpin(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(
        stdout.contains(&format!("{MISSION_FIGURE}.png, .svg (1000x700 px)")),
        "{stdout}"
    );
    assert_eq!(listing(&out).len(), 2 * (NAMES.len() + 1));
    let img = decode_png(&out.join(format!("{MISSION_FIGURE}.png")));
    assert_eq!((img.width, img.height), (1000, 700));
    let attrs = parse_svg(&out.join(format!("{MISSION_FIGURE}.svg")));
    assert!(attrs.iter().any(|a| a.0 == "width" && a.1 == "1000"));

    // The shares as `kingpin mission` computes them (k = 5, N_ref = 1e6, default grid).
    let m = Mission::load(file).unwrap();
    let grid = kingpin_cli::args::GridArgs {
        f_max: None,
        points: None,
    };
    let mut sn = kingpin::fatigue::SnOptions::default();
    if let Some(k) = k {
        sn.k = k;
    }
    let r = evaluate(&m, &DefaultVehicle::corrected(), sn, &grid, None).unwrap();
    let shares: Vec<f64> = r.segments.iter().map(|s| s.damage_share).collect();
    let n = shares.len();
    // docs/plots.md: bar i (1-based) is centred at column 100 + (i - 0.5)/n·700, in the first
    // curve colour, from value 0 at the bottom row of the plot area (629) up to its share.
    let (left, right, top, bottom) = (100.0, 800.0, 60u32, 630u32);
    let heights: Vec<f64> = (1..=n)
        .map(|i| {
            let x = (left + (i as f64 - 0.5) / n as f64 * (right - left)) as u32;
            let rows: Vec<u32> = (top..bottom).filter(|&y| img.at(x, y) == PALETTE[0]).collect();
            assert!(!rows.is_empty(), "bar {i}: no pixel in column {x}");
            let (first, last) = (rows[0], *rows.last().unwrap());
            // It stands on the x axis: value 0 is row 629, which the grid line at 0 keeps.
            assert!(last + 2 >= bottom, "bar {i} ends at row {last}");
            assert_eq!(rows.len() as u32, last - first + 1, "bar {i} is solid");
            // Its width: 0.7 of the spacing (inside at ±0.3, outside at ±0.45).
            let spacing = (right - left) / n as f64;
            for (d, inside) in [(0.3, true), (0.45, false)] {
                for xx in [x as f64 - d * spacing, x as f64 + d * spacing] {
                    assert_eq!(
                        img.at(xx as u32, last) == PALETTE[0],
                        inside,
                        "bar {i} at column {xx}"
                    );
                }
            }
            // Rows from the value's row down to value 0 (row 629).
            (bottom - 1 - first) as f64
        })
        .collect();
    let (h_max, s_max) = (
        heights.iter().cloned().fold(0.0, f64::max),
        shares.iter().cloned().fold(0.0, f64::max),
    );
    for (i, (h, s)) in heights.iter().zip(&shares).enumerate() {
        let expected = h_max * s / s_max;
        assert!(
            (h - expected).abs() <= 1.0,
            "bar {}: {h} px for share {s}, expected {expected:.2} px from the largest bar ({h_max} px, {s_max})",
            i + 1
        );
    }
    assert!(
        shares.iter().cloned().fold(1.0, f64::min) < 0.5 * s_max,
        "the mission has bars of different heights: {shares:?}"
    );
    shares
}

#[test]
fn a_bad_mission_file_is_refused_by_file_and_line_with_nothing_written() {
    let dir = temp("bad-mission");
    let out = dir.join("figures");
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        "life_km = 1000\n[[segment]]\nspeed = \"fast\"\nroad = \"C\"\nshare = 1\n",
    )
    .unwrap();
    let o = kingpin(&[
        "plot",
        "--out",
        out.to_str().unwrap(),
        "--mission",
        bad.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--mission") && stderr.contains(&format!("{}:3:", bad.display())),
        "{stderr}"
    );
    assert!(!out.exists(), "the output directory was created");
    assert_eq!(listing(&dir), ["bad.toml"]);
    // Into an existing directory: nothing added, earlier figures kept.
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("fig07_iso_classes.png"), b"earlier").unwrap();
    let missing = dir.join("missing.toml");
    for m in [&bad, &missing] {
        refused(
            &[
                "plot",
                "--out",
                out.to_str().unwrap(),
                "--mission",
                m.to_str().unwrap(),
            ],
            m.file_name().unwrap().to_str().unwrap(),
            &out,
        );
    }
    assert_eq!(
        std::fs::read(out.join("fig07_iso_classes.png")).unwrap(),
        b"earlier"
    );
    // The S-N flags: validated, and only with --mission.
    let good = dir.join("good.toml");
    std::fs::write(&good, PLOT_MISSION).unwrap();
    let (out_s, good_s) = (out.to_str().unwrap(), good.to_str().unwrap());
    for (args, flag) in [
        (
            vec!["plot", "--out", out_s, "--mission", good_s, "--k", "0"],
            "--k",
        ),
        (
            vec!["plot", "--out", out_s, "--mission", good_s, "--n-ref", "-1"],
            "--n-ref",
        ),
        (vec!["plot", "--out", out_s, "--k", "3"], "--mission"),
    ] {
        refused(&args, flag, &out);
    }
}
