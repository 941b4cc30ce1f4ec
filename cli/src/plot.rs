//! `kingpin plot`: the paper's Figs. 7–14 and the damage Figs. 15–16 (rainflow range–mean
//! matrix, mission damage shares) as PNG and SVG files, drawn with `plotters` in memory.
//!
//! Headless by construction: text is rendered with DejaVu Sans embedded in the binary
//! (`cli/fonts/`, registered with plotters' `ab_glyph` backend), so no system font, fontconfig
//! or external program is used. The output is deterministic: the same inputs give the same bytes
//! (no timestamps; the PNG has only the image chunks).
//!
//! Layout of every single-panel figure of W×H pixels (default 1000×700): the title above the
//! plot area; the plot area spans the columns [`PLOT_LEFT`, W − [`PLOT_RIGHT`]) and the rows
//! [`PLOT_TOP`, H − [`PLOT_BOTTOM`]); the axis ranges map linearly onto it (on a logarithmic axis,
//! log10 of the value does); the legend sits right of the plot area. Curve colours are
//! [`PALETTE`] in the order of the legend.
#![allow(non_snake_case)]

use kingpin::model::{Params, Road, F_INDEX};
use kingpin::realize::realization::Realization;
use kingpin::realize::RealizeOptions;
use kingpin::road::{footprint_gain, IsoClass};
use kingpin::spectral::{Spectral, SpectralOptions};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// DejaVu Sans 2.37 (Debian fonts-dejavu-core; Bitstream Vera licence, `cli/fonts/`).
static FONT: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");
/// The family name the figures use (plotters' `FontFamily::SansSerif`).
const FAMILY: &str = "sans-serif";

/// Default figure size in pixels.
pub const DEFAULT_SIZE: (u32, u32) = (1000, 700);
/// Smallest and largest figure sizes accepted by `--size`.
pub const MIN_SIZE: (u32, u32) = (600, 400);
pub const MAX_SIZE: u32 = 4000;
/// First column of the plot area.
pub const PLOT_LEFT: u32 = 100;
/// Columns right of the plot area (the legend).
pub const PLOT_RIGHT: u32 = 200;
/// First row of the plot area (the title above it).
pub const PLOT_TOP: u32 = 60;
/// Rows below the plot area (the x-axis labels).
pub const PLOT_BOTTOM: u32 = 70;
/// Curve colours, in legend order (speeds, road classes, series).
pub const PALETTE: [(u8, u8, u8); 10] = [
    (0x1f, 0x77, 0xb4),
    (0xd6, 0x27, 0x28),
    (0x2c, 0xa0, 0x2c),
    (0xff, 0x7f, 0x0e),
    (0x94, 0x67, 0xbd),
    (0x8c, 0x56, 0x4b),
    (0xe3, 0x77, 0xc2),
    (0x7f, 0x7f, 0x7f),
    (0xbc, 0xbd, 0x22),
    (0x17, 0xbe, 0xcf),
];
/// Most speeds one figure shows (one colour each).
pub const MAX_SPEEDS: usize = PALETTE.len();
/// Seconds of F(t) shown in Fig. 13.
pub const REALIZATION_SECONDS: f64 = 5.0;
/// Grid of the spectral curves (Figs. 9–11): nodes over 0..f_max (σ_F uses the default grid).
pub const CURVE_POINTS: usize = 1401;

/// B of the B×B rainflow range–mean matrix of Fig. 15.
pub const MATRIX_BINS: usize = 32;
/// The colour map of Fig. 15, from the fewest cycles (t = 0) to the most (t = 1), linear in
/// t = (log10 n − log10 n_min)/(log10 n_max − log10 n_min) between these stops (viridis, reversed).
pub const HEAT_STOPS: [(u8, u8, u8); 5] = [
    (0xfd, 0xe7, 0x25),
    (0x5e, 0xc9, 0x62),
    (0x21, 0x91, 0x8c),
    (0x3b, 0x52, 0x8b),
    (0x44, 0x01, 0x54),
];
/// The colour bar of Fig. 15, right of the plot area: the columns
/// [W − PLOT_RIGHT + COLOUR_BAR.0, W − PLOT_RIGHT + COLOUR_BAR.1) and the rows
/// [PLOT_TOP + 40, H − PLOT_BOTTOM − 20).
pub const COLOUR_BAR: (u32, u32) = (20, 44);
/// Half the width of a bar of Fig. 16, in units of the segment spacing.
pub const BAR_HALF_WIDTH: f64 = 0.35;

/// The file names (without extension) of the figures, in the paper's order; Figs. 15–16 are
/// the damage figures (rainflow matrix, and the mission's damage shares with `--mission` only).
pub const NAMES: [&str; 10] = [
    "fig07_iso_classes",
    "fig08_footprint",
    "fig09_S_df",
    "fig10_H_F",
    "fig11_S_F",
    "fig12_3sigma_speed",
    "fig13_F_t",
    "fig14_3sigma_check",
    "fig15_rainflow_matrix",
    "fig16_mission_damage",
];

/// What to draw: the parameter set and band, the road of Figs. 9, 11, 13, 14, the speeds, the
/// seed of the realization.
#[derive(Debug, Clone)]
pub struct PlotInput {
    pub params: Params,
    pub f_max: f64,
    pub road: IsoClass,
    pub speeds: Vec<f64>,
    pub seed: u64,
    /// Fig. 16 is drawn only with a mission.
    pub mission: Option<MissionPlot>,
}

/// What Fig. 16 shows of an evaluated mission (`crate::mission::evaluate`).
#[derive(Debug, Clone)]
pub struct MissionPlot {
    /// The file name, for the title.
    pub file: String,
    pub k: f64,
    /// The life DEL [N] at the N_ref of the evaluation.
    pub del_life: f64,
    /// Per segment: its label (road, speed) and its damage share.
    pub segments: Vec<(String, f64)>,
}

impl MissionPlot {
    pub fn new(
        file: &Path,
        sn: kingpin::fatigue::SnOptions,
        r: &crate::mission::MissionResult,
    ) -> MissionPlot {
        MissionPlot {
            file: file.file_name().map_or_else(
                || file.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            ),
            k: sn.k,
            del_life: r.del_life,
            segments: r
                .segments
                .iter()
                .enumerate()
                .map(|(i, g)| (format!("{}: {}, {} m/s", i + 1, g.label, g.v), g.damage_share))
                .collect(),
        }
    }
}

/// One curve.
#[derive(Debug, Clone)]
struct Series {
    label: String,
    color: RGBColor,
    points: Vec<(f64, f64)>,
    /// Draw a marker at each point (short series such as 3σ against speed).
    markers: bool,
    /// Crosses only, no line: a series drawn over another that it may hide (Fig. 14).
    crosses: bool,
}

/// One axis: label with unit, range (of the value, also on a logarithmic axis), scale.
#[derive(Debug, Clone)]
struct Axis {
    label: String,
    range: (f64, f64),
    log: bool,
}

#[derive(Debug, Clone)]
struct Panel {
    x: Axis,
    y: Axis,
    series: Vec<Series>,
    /// A note inside the panel (top left), e.g. the speed of a stacked panel.
    note: Option<String>,
    /// Cells coloured by count on a log scale, with a colour bar as the legend (Fig. 15).
    heatmap: Option<Heatmap>,
    /// One bar per category at x = 1, 2, .. from y = 0, labelled below the axis (Fig. 16).
    bars: Vec<Bar>,
}

/// A matrix of counts over a rectangle of the (linear) axes: `nx` × `ny` equal cells, x outer.
/// Empty cells (count 0) are not drawn.
#[derive(Debug, Clone)]
struct Heatmap {
    x: (f64, f64),
    y: (f64, f64),
    nx: usize,
    ny: usize,
    counts: Vec<f64>,
    /// The caption of the colour bar.
    label: String,
}

/// One bar: its label under the axis and its height.
#[derive(Debug, Clone)]
struct Bar {
    label: String,
    value: f64,
}

/// A figure: title and one or more panels stacked vertically.
#[derive(Debug, Clone)]
pub struct Figure {
    pub name: &'static str,
    pub title: String,
    panels: Vec<Panel>,
}

/// A written figure: its PNG and SVG bytes.
pub struct Rendered {
    pub name: &'static str,
    pub title: String,
    pub png: Vec<u8>,
    pub svg: String,
}

/// The colour of `t` in 0..=1 on [`HEAT_STOPS`].
pub fn heat_colour(t: f64) -> (u8, u8, u8) {
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 1.0 };
    let x = t * (HEAT_STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(HEAT_STOPS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (HEAT_STOPS[i], HEAT_STOPS[i + 1]);
    let mix = |p: u8, q: u8| (p as f64 + f * (q as f64 - p as f64)).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

fn color(i: usize) -> RGBColor {
    let (r, g, b) = PALETTE[i % PALETTE.len()];
    RGBColor(r, g, b)
}

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_err() {
            panic!("the embedded font cli/fonts/DejaVuSans.ttf does not parse");
        }
    });
}

/// `lo..hi` as whole decades around the positive values of `ys` (at most `max_decades` below the top).
fn decades(ys: impl Iterator<Item = f64>, max_decades: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for y in ys.filter(|y| *y > 0.0 && y.is_finite()) {
        lo = lo.min(y);
        hi = hi.max(y);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (1e-1, 1e1);
    }
    let top = hi.log10().ceil();
    let bottom = lo.log10().floor().max(top - max_decades).min(top - 1.0);
    (10f64.powf(bottom), 10f64.powf(top))
}

/// `0..` a round number above the largest of `ys`.
fn zero_to_round(ys: impl Iterator<Item = f64>) -> (f64, f64) {
    let hi = ys.fold(0.0f64, f64::max);
    if hi <= 0.0 {
        return (0.0, 1.0);
    }
    let step = 10f64.powf((hi * 1.1).log10().floor()) / 5.0;
    (0.0, ((hi * 1.1) / step).ceil() * step)
}

fn symmetric_round(ys: impl Iterator<Item = f64>) -> (f64, f64) {
    let (_, hi) = zero_to_round(ys.map(f64::abs));
    (-hi, hi)
}

fn speed_label(v: f64) -> String {
    format!("v = {v} m/s")
}

fn road_of(params: &Params, class: IsoClass) -> Road {
    Road {
        S_d0: class.S_d0(),
        ..params.road
    }
}

/// The figures for `input`, computed by the library (no drawing yet).
pub fn figures(input: &PlotInput) -> Result<Vec<Figure>, String> {
    let p = &input.params;
    let omegas = omega_grid(p);
    let mut figs = vec![iso_classes_figure(p, &omegas), footprint_figure(p, &omegas)];
    figs.extend(spectra_figures(input)?);
    let three_sigma = ThreeSigma::new(input)?;
    figs.push(three_sigma_figure(input, &three_sigma));
    let realizations = Realizations::new(input)?;
    figs.push(realization_figure(input, &realizations));
    figs.push(realization_check_figure(input, &three_sigma, &realizations));
    figs.push(rainflow_figure(
        &realizations.first_speed_F,
        input,
        input.road.letter(),
        realizations.period,
    )?);
    if let Some(m) = &input.mission {
        figs.push(mission_figure(m));
    }
    Ok(figs)
}

/// 401 angular road frequencies, log-spaced over the wavelength band of Figs. 7-8.
fn omega_grid(p: &Params) -> Vec<f64> {
    let (om_lo, om_hi) = p.road.omega_band();
    let n = 400;
    (0..=n)
        .map(|i| om_lo * (om_hi / om_lo).powf(i as f64 / n as f64))
        .collect()
}

impl Series {
    /// A plain curve (no markers).
    fn line(label: String, color: RGBColor, points: Vec<(f64, f64)>) -> Series {
        Series {
            label,
            color,
            points,
            markers: false,
            crosses: false,
        }
    }
}

impl Axis {
    fn linear(label: &str, range: (f64, f64)) -> Axis {
        Axis {
            label: label.into(),
            range,
            log: false,
        }
    }

    fn log(label: &str, range: (f64, f64)) -> Axis {
        Axis {
            label: label.into(),
            range,
            log: true,
        }
    }
}

impl Panel {
    /// A panel of curves only (no note, heatmap or bars).
    fn curves(x: Axis, y: Axis, series: Vec<Series>) -> Panel {
        Panel {
            x,
            y,
            series,
            note: None,
            heatmap: None,
            bars: Vec::new(),
        }
    }
}

/// One panel of curves for the figures of other commands (`kingpin iterate --plot`): axis labels
/// with units, ranges (None: fitted to the curves, whole decades on a logarithmic axis), scales,
/// and (label, points) per curve in the colours of [`PALETTE`].
#[derive(Debug, Clone)]
pub struct CurvePanel {
    pub x_label: String,
    pub x_range: (f64, f64),
    pub x_log: bool,
    pub y_label: String,
    pub y_range: Option<(f64, f64)>,
    pub y_log: bool,
    pub curves: Vec<(String, Vec<(f64, f64)>)>,
    pub note: Option<String>,
}

/// A figure of [`CurvePanel`]s stacked vertically.
pub fn curves_figure(name: &'static str, title: String, panels: Vec<CurvePanel>) -> Figure {
    let panels = panels
        .into_iter()
        .map(|p| {
            let series: Vec<Series> = p
                .curves
                .into_iter()
                .enumerate()
                .map(|(i, (label, points))| Series::line(label, color(i), points))
                .collect();
            let y = p.y_range.unwrap_or_else(|| {
                if p.y_log {
                    decades(all_ys(&series), 8.0)
                } else {
                    let (lo, hi) = all_ys(&series)
                        .filter(|v| v.is_finite())
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                            (a.min(v), b.max(v))
                        });
                    if lo.is_finite() && hi > lo {
                        let pad = 0.05 * (hi - lo);
                        (lo - pad, hi + pad)
                    } else if lo.is_finite() {
                        (lo - 1.0, lo + 1.0)
                    } else {
                        (0.0, 1.0)
                    }
                }
            });
            let axis = |label: String, range, log| Axis { label, range, log };
            Panel {
                note: p.note,
                ..Panel::curves(
                    axis(p.x_label, p.x_range, p.x_log),
                    axis(p.y_label, y, p.y_log),
                    series,
                )
            }
        })
        .collect();
    Figure { name, title, panels }
}

/// The y values of every point of `series`.
fn all_ys(series: &[Series]) -> impl Iterator<Item = f64> + '_ {
    series.iter().flat_map(|s| s.points.iter().map(|q| q.1))
}

/// Fig. 7: ISO 8608 classes, S_d(Ω) over the wavelength band, log-log.
fn iso_classes_figure(p: &Params, omegas: &[f64]) -> Figure {
    let classes: Vec<Series> = (1..=8)
        .map(|k| {
            let c = IsoClass::from_index(k).unwrap();
            let r = road_of(p, c);
            Series::line(
                format!("class {}", c.letter()),
                color(k as usize - 1),
                omegas.iter().map(|&w| (w, r.S_d(w))).collect(),
            )
        })
        .collect();
    let y = decades(all_ys(&classes), 14.0);
    Figure {
        name: NAMES[0],
        title: format!(
            "Fig. 7: ISO 8608 road classes A-H, S_d(Ω) = S_d(Ω₀)·(Ω/Ω₀)^-{}, L = {}-{} m",
            p.road.w, p.road.L_min, p.road.L_max
        ),
        panels: vec![Panel::curves(
            Axis::log("angular road frequency Ω = 2π/L [rad/m]", p.road.omega_band()),
            Axis::log("road PSD S_d(Ω) [m³/rad]", y),
            classes,
        )],
    }
}

/// Fig. 8: the footprint filter |H_op(Ω)|², log Ω.
fn footprint_figure(p: &Params, omegas: &[f64]) -> Figure {
    let footprint = Series::line(
        format!("l_op = {} m", p.l_op),
        color(0),
        omegas
            .iter()
            .map(|&w| (w, footprint_gain(w, p.l_op).powi(2)))
            .collect(),
    );
    Figure {
        name: NAMES[1],
        title: "Fig. 8: fixed-footprint tire filter |H_op(Ω)|² = (sin(Ω·l_op)/(Ω·l_op))², eq. (64)".into(),
        panels: vec![Panel::curves(
            Axis::log("angular road frequency Ω [rad/m]", p.road.omega_band()),
            Axis::linear("|H_op(Ω)|² [-]", (0.0, 1.05)),
            vec![footprint],
        )],
    }
}

/// Figs. 9–11: S_df(ω), |H_F(iω)|, S_F(ω) against f = ω/2π for each speed.
fn spectra_figures(input: &PlotInput) -> Result<[Figure; 3], String> {
    let p = &input.params;
    let road = road_of(p, input.road);
    let letter = input.road.letter();
    let curves = Spectral::new(
        p,
        SpectralOptions {
            f_max: input.f_max,
            n_points: CURVE_POINTS,
        },
    )
    .map_err(|e| e.to_string())?;
    let mut s_df = Vec::new();
    let mut h_f = Vec::new();
    let mut s_f = Vec::new();
    for (i, &v) in input.speeds.iter().enumerate() {
        let rows = curves.spectra(&road, v).map_err(|e| e.to_string())?;
        let mk = |col: usize| {
            Series::line(
                speed_label(v),
                color(i),
                rows.iter().map(|r| (r[0] / (2.0 * PI), r[col])).collect(),
            )
        };
        s_df.push(mk(1));
        let mut h = mk(2);
        h.points.iter_mut().for_each(|q| q.1 /= 1e6);
        h_f.push(h);
        s_f.push(mk(3));
    }
    let f_axis = || Axis::linear("frequency f = ω/2π [Hz]", (0.0, input.f_max));
    let y9 = decades(all_ys(&s_df), 8.0);
    let y10 = zero_to_round(all_ys(&h_f));
    let y11 = decades(all_ys(&s_f), 8.0);
    Ok([
        Figure {
            name: NAMES[2],
            title: format!("Fig. 9: road excitation S_df(ω) after the tire filter, road {letter}"),
            panels: vec![Panel::curves(f_axis(), Axis::log("S_df(ω) [m²·s/rad]", y9), s_df)],
        },
        Figure {
            name: NAMES[3],
            title: "Fig. 10: kingpin force transmittance |H_F(iω)|, eq. (62)".into(),
            panels: vec![Panel::curves(
                f_axis(),
                Axis::linear("|H_F(iω)| [MN/m]", y10),
                h_f,
            )],
        },
        Figure {
            name: NAMES[4],
            title: format!("Fig. 11: kingpin force PSD S_F(ω) = |H_F|²·S_df, eq. (67), road {letter}"),
            panels: vec![Panel::curves(f_axis(), Axis::log("S_F(ω) [N²·s/rad]", y11), s_f)],
        },
    ])
}

/// σ_F of eq. (68) on the default grid for roads B, C, D (and --road) at every speed: Figs. 12, 14.
struct ThreeSigma {
    classes: Vec<IsoClass>,
    /// One row per class and speed, classes outer.
    rows: Vec<kingpin::spectral::AnalysisRow>,
    F_stat: f64,
}

impl ThreeSigma {
    fn new(input: &PlotInput) -> Result<ThreeSigma, String> {
        let p = &input.params;
        let spectral = Spectral::new(
            p,
            SpectralOptions {
                f_max: input.f_max,
                ..SpectralOptions::default()
            },
        )
        .map_err(|e| e.to_string())?;
        let mut classes: Vec<IsoClass> = ["B", "C", "D"]
            .iter()
            .map(|l| IsoClass::from_letter(l).unwrap())
            .collect();
        if !classes.contains(&input.road) {
            classes.push(input.road);
            classes.sort_by_key(|c| c.index());
        }
        let roads: Vec<Road> = classes.iter().map(|&c| road_of(p, c)).collect();
        let rows = spectral
            .analyze(&roads, &input.speeds)
            .map_err(|e| e.to_string())?;
        Ok(ThreeSigma {
            classes,
            rows,
            F_stat: spectral.model.statics.F_stat,
        })
    }

    /// 3σ_F [kN] of `class` at each speed.
    fn of(&self, class: IsoClass, ns: usize) -> Vec<(f64, f64)> {
        let i = self.classes.iter().position(|&c| c == class).unwrap();
        self.rows[i * ns..(i + 1) * ns]
            .iter()
            .map(|r| (r.v, r.three_sigma_F() / 1e3))
            .collect()
    }
}

/// The speed axis of Figs. 12 and 14.
fn speed_axis(input: &PlotInput) -> Axis {
    let v_max = input.speeds.iter().cloned().fold(0.0, f64::max);
    Axis::linear("speed v [m/s]", zero_to_round(std::iter::once(v_max)))
}

/// Fig. 12: 3σ_F against speed, roads B, C, D (and --road), on the default grid.
fn three_sigma_figure(input: &PlotInput, t: &ThreeSigma) -> Figure {
    let ns = input.speeds.len();
    let three_sigma: Vec<Series> = t
        .classes
        .iter()
        .enumerate()
        .map(|(i, &c)| Series {
            markers: true,
            ..Series::line(format!("road {}", c.letter()), color(i), t.of(c, ns))
        })
        .collect();
    let y = zero_to_round(all_ys(&three_sigma));
    Figure {
        name: NAMES[5],
        title: format!(
            "Fig. 12: 3σ_F of the dynamic kingpin force against speed (F_stat = {:.1} kN)",
            t.F_stat / 1e3
        ),
        panels: vec![Panel::curves(
            speed_axis(input),
            Axis::linear("3σ_F [kN]", y),
            three_sigma,
        )],
    }
}

/// The IDFT realization of F (one period 1/df, on its FFT grid) per speed: Figs. 13-15.
struct Realizations {
    /// Per speed: the first REALIZATION_SECONDS of F [kN] against t [s].
    shown: Vec<Vec<(f64, f64)>>,
    /// Per speed: 3σ of the whole realization [kN].
    three_sigma: Vec<(f64, f64)>,
    /// The whole period of F [N] at the first speed (Fig. 15).
    first_speed_F: Vec<f64>,
    /// The period 1/df [s].
    period: f64,
}

impl Realizations {
    fn new(input: &PlotInput) -> Result<Realizations, String> {
        let p = &input.params;
        let opts = RealizeOptions {
            f_max: input.f_max,
            seed: input.seed,
            ..RealizeOptions::default()
        };
        let mut out = Realizations {
            shown: Vec::new(),
            three_sigma: Vec::new(),
            first_speed_F: Vec::new(),
            period: 0.0,
        };
        for (i, &v) in input.speeds.iter().enumerate() {
            let mut pv = *p;
            pv.v = v;
            pv.road = road_of(p, input.road);
            let r = Realization::new(&pv, &opts).map_err(|e| e.to_string())?;
            let n = r.grid_size();
            let values = r.output_values(F_INDEX, n).map_err(|e| e.to_string())?;
            let dt = r.period() / n as f64;
            let mean = values.iter().sum::<f64>() / n as f64;
            let sigma = (values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
            out.three_sigma.push((v, 3.0 * sigma / 1e3));
            out.shown.push(
                values
                    .iter()
                    .enumerate()
                    .map(|(j, &x)| (j as f64 * dt, x / 1e3))
                    .take_while(|q| q.0 <= REALIZATION_SECONDS)
                    .collect(),
            );
            if i == 0 {
                out.period = r.period();
                out.first_speed_F = values;
            }
        }
        Ok(out)
    }
}

/// Fig. 13: the first seconds of F(t), one stacked panel per speed.
fn realization_figure(input: &PlotInput, r: &Realizations) -> Figure {
    let f_range = symmetric_round(r.shown.iter().flat_map(|s| s.iter().map(|q| q.1)));
    Figure {
        name: NAMES[6],
        title: format!(
            "Fig. 13: realization F(t), road {}, seed {}: first {REALIZATION_SECONDS} s of {:.2} s",
            input.road.letter(),
            input.seed,
            r.period
        ),
        panels: input
            .speeds
            .iter()
            .zip(&r.shown)
            .enumerate()
            .map(|(i, (&v, shown))| Panel {
                note: Some(speed_label(v)),
                ..Panel::curves(
                    Axis::linear("time t [s]", (0.0, REALIZATION_SECONDS)),
                    Axis::linear("F [kN]", f_range),
                    vec![Series::line(speed_label(v), color(i), shown.clone())],
                )
            })
            .collect(),
    }
}

/// Fig. 14: 3σ_F spectral against that of the realization of Fig. 13.
fn realization_check_figure(input: &PlotInput, t: &ThreeSigma, r: &Realizations) -> Figure {
    let spectral_3s = t.of(input.road, input.speeds.len());
    let y = zero_to_round(spectral_3s.iter().chain(&r.three_sigma).map(|q| q.1));
    Figure {
        name: NAMES[7],
        title: format!(
            "Fig. 14: 3σ_F spectral (eq. 68) against the realization of Fig. 13, road {}",
            input.road.letter()
        ),
        panels: vec![Panel::curves(
            speed_axis(input),
            Axis::linear("3σ_F [kN]", y),
            vec![
                Series {
                    markers: true,
                    ..Series::line("spectral".into(), color(0), spectral_3s)
                },
                Series {
                    crosses: true,
                    ..Series::line("realization".into(), color(1), r.three_sigma.clone())
                },
            ],
        )],
    }
}

/// Fig. 15 from the samples of F [N] over one period.
fn rainflow_figure(F: &[f64], input: &PlotInput, letter: char, period: f64) -> Result<Figure, String> {
    use kingpin::fatigue::rainflow::{Rainflow, RangeMeanMatrix};
    use kingpin::fatigue::SnOptions;
    let lo = F.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = F.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let matrix = RangeMeanMatrix::for_signal(MATRIX_BINS, lo, hi).map_err(|e| e.to_string())?;
    let mut rf = Rainflow::new(SnOptions::default(), Some(matrix)).map_err(|e| e.to_string())?;
    rf.push_slice(F, &mut |_| {}).map_err(|e| e.to_string())?;
    let (summary, matrix) = rf.finish(&mut |_| {});
    let matrix = matrix.expect("the matrix was given");
    // rows(): ranges outer, means inner, as the heatmap's x outer.
    let counts: Vec<f64> = matrix.rows().iter().map(|c| c.count).collect();
    let v = input.speeds.first().copied().unwrap_or(0.0);
    let range_max = (hi - lo) / 1e3;
    Ok(Figure {
        name: NAMES[8],
        title: format!(
            "Fig. 15: rainflow range-mean matrix of F, road {letter}, v = {v} m/s, seed {}, {period:.2} s",
            input.seed
        ),
        panels: vec![Panel {
            x: Axis {
                label: "range of F [kN]".into(),
                range: (0.0, if range_max > 0.0 { range_max } else { 1.0 }),
                log: false,
            },
            y: Axis {
                label: "mean of F [kN]".into(),
                range: if hi > lo {
                    (lo / 1e3, hi / 1e3)
                } else {
                    (lo / 1e3 - 1.0, lo / 1e3 + 1.0)
                },
                log: false,
            },
            series: Vec::new(),
            note: None,
            heatmap: Some(Heatmap {
                x: (0.0, range_max),
                y: (lo / 1e3, hi / 1e3),
                nx: MATRIX_BINS,
                ny: MATRIX_BINS,
                counts,
                label: format!("cycles (Σ {})", summary.cycles()),
            }),
            bars: Vec::new(),
        }],
    })
}

/// Fig. 16: one bar per segment, its damage share in %.
fn mission_figure(m: &MissionPlot) -> Figure {
    let n = m.segments.len();
    let y = zero_to_round(m.segments.iter().map(|s| s.1 * 100.0));
    Figure {
        name: NAMES[9],
        title: format!(
            "Fig. 16: damage shares of {}, Dirlik k = {}, DEL_life = {:.1} kN",
            m.file,
            m.k,
            m.del_life / 1e3
        ),
        panels: vec![Panel {
            x: Axis {
                label: "segment: road, speed".into(),
                range: (0.5, n as f64 + 0.5),
                log: false,
            },
            y: Axis {
                label: "damage share [%]".into(),
                range: y,
                log: false,
            },
            series: Vec::new(),
            note: None,
            heatmap: None,
            bars: m
                .segments
                .iter()
                .map(|(label, share)| Bar {
                    label: label.clone(),
                    value: share * 100.0,
                })
                .collect(),
        }],
    }
}

/// The value a coordinate of `axis` carries (log10 on a logarithmic axis).
fn coord(axis: &Axis, v: f64) -> Option<f64> {
    if axis.log {
        (v > 0.0 && v.is_finite()).then(|| v.log10())
    } else {
        v.is_finite().then_some(v)
    }
}

/// A tick label: on a logarithmic axis `c` is log10 of the value.
fn tick(axis: &Axis, c: f64) -> String {
    if !axis.log {
        let s = format!("{:.6}", c);
        let s = s.trim_end_matches('0').trim_end_matches('.');
        return if s == "-0" { "0".into() } else { s.into() };
    }
    let k = c.round();
    if (c - k).abs() > 1e-9 {
        return format!("{:.2e}", 10f64.powf(c));
    }
    let sup: String = format!("{}", k as i64)
        .chars()
        .map(|ch| match ch {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect();
    format!("10{sup}")
}

/// Number of tick labels: one per decade on a logarithmic axis (thinned to at most 12).
fn n_labels(axis: &Axis) -> usize {
    if axis.log {
        let d = (axis.range.1.log10() - axis.range.0.log10()).round() as usize;
        let mut step = 1;
        while d / step > 11 {
            step += 1;
        }
        d / step + 1
    } else {
        11
    }
}

/// Splits a curve into the runs of points that lie inside `y` (log axes have no zero).
fn runs(points: &[(f64, f64)], x: &Axis, y: &Axis) -> Vec<Vec<(f64, f64)>> {
    let (ylo, yhi) = (coord(y, y.range.0).unwrap(), coord(y, y.range.1).unwrap());
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for &(px, py) in points {
        match (coord(x, px), coord(y, py)) {
            (Some(cx), Some(cy)) if (ylo..=yhi).contains(&cy) => out.last_mut().unwrap().push((cx, cy)),
            _ => {
                if !out.last().unwrap().is_empty() {
                    out.push(Vec::new());
                }
            }
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

type DrawResult<DB, T> = Result<T, DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;
/// A plot area in pixels: (columns, rows), end exclusive.
pub type PixelArea = (std::ops::Range<i32>, std::ops::Range<i32>);

/// Draws `fig` on `root`; the plot area of each panel.
fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
) -> DrawResult<DB, Vec<PixelArea>> {
    root.fill(&WHITE)?;
    let (w, h) = root.dim_in_pixel();
    // 20 px, smaller on figures narrower than 770 px so that the longest title fits.
    let title_px = (w as f64 * 0.026).min(20.0);
    let title = TextStyle::from((FAMILY, title_px).into_font())
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    root.draw_text(&fig.title, &title, ((w / 2) as i32, (PLOT_TOP / 2) as i32))?;
    let n = fig.panels.len() as u32;
    // The stacked panels share the rows between the title and the x labels of the last one.
    let inner = h - PLOT_TOP - PLOT_BOTTOM;
    let mut areas = Vec::new();
    for (k, panel) in fig.panels.iter().enumerate() {
        let k = k as u32;
        let top = PLOT_TOP + k * inner / n;
        let bottom = PLOT_TOP + (k + 1) * inner / n;
        let last = k + 1 == n;
        let area = root.clone().shrink(
            (0, top as i32),
            (w, bottom - top + if last { PLOT_BOTTOM } else { 0 }),
        );
        areas.push(draw_panel(&area, panel, last, k == 0)?);
    }
    Ok(areas)
}

/// The chart of a panel: linear coordinates (log10 of the value on a logarithmic axis).
type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// One panel on `area` (whose top row is the panel's first plot row), with the x labels below
/// it when `x_labels`, the legend right of it when `legend`.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    x_labels: bool,
    legend: bool,
) -> DrawResult<DB, PixelArea> {
    let (w, _) = area.dim_in_pixel();
    let mut chart = draw_axes(area, panel, x_labels)?;
    let pixels = chart.plotting_area().get_pixel_range();
    let heat = panel.heatmap.as_ref().map(|hm| (hm, heat_scale(hm)));
    if let Some((hm, (lo, hi))) = heat {
        draw_heatmap_cells(&mut chart, hm, lo, hi)?;
    }
    draw_bars(area, &mut chart, &panel.bars, x_labels, pixels.1.end)?;
    draw_curves(&mut chart, panel)?;
    let plot_right = w as i32 - PLOT_RIGHT as i32;
    if let Some((hm, (lo, hi))) = heat {
        draw_colour_bar(area, &hm.label, lo, hi, plot_right, pixels.1.end - pixels.1.start)?;
    } else if let Some(note) = &panel.note {
        let style = label_style(HPos::Left, VPos::Top);
        area.draw_text(note, &style, (plot_right + 15, 8))?;
    } else if legend {
        draw_legend(area, &panel.series, plot_right + 15)?;
    }
    Ok(pixels)
}

/// The tick labels' text style, anchored at `h`, `v`.
fn label_style(h: HPos, v: VPos) -> TextStyle<'static> {
    TextStyle::from((FAMILY, 16).into_font())
        .color(&BLACK)
        .pos(Pos::new(h, v))
}

/// The panel's chart with its mesh, tick labels and axis descriptions drawn.
fn draw_axes<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    panel: &Panel,
    x_labels: bool,
) -> DrawResult<DB, Chart<'a, DB>> {
    let (x, y) = (&panel.x, &panel.y);
    let xr = coord(x, x.range.0).unwrap()..coord(x, x.range.1).unwrap();
    let yr = coord(y, y.range.0).unwrap()..coord(y, y.range.1).unwrap();
    let mut chart = ChartBuilder::on(area)
        .margin_right(PLOT_RIGHT)
        .margin_left(10)
        .margin_bottom(if x_labels { 10 } else { 0 })
        .x_label_area_size(if x_labels { PLOT_BOTTOM - 10 } else { 0 })
        .y_label_area_size(PLOT_LEFT - 10)
        .build_cartesian_2d(xr, yr)?;
    // A bar chart labels its bars itself (below the axis), not the x ticks.
    let x_fmt = |c: &f64| {
        if panel.bars.is_empty() {
            tick(x, *c)
        } else {
            String::new()
        }
    };
    let y_fmt = |c: &f64| tick(y, *c);
    let mut mesh = chart.configure_mesh();
    mesh.x_labels(n_labels(x))
        .y_labels(if panel.note.is_some() { 5 } else { n_labels(y) })
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style((FAMILY, 16).into_font())
        .axis_desc_style((FAMILY, 17).into_font())
        .light_line_style(RGBColor(0xf0, 0xf0, 0xf0))
        .bold_line_style(RGBColor(0xd8, 0xd8, 0xd8))
        .y_desc(y.label.as_str());
    if x_labels {
        mesh.x_desc(x.label.as_str());
    }
    mesh.draw()?;
    Ok(chart)
}

/// The non-empty cells of a heatmap, coloured by count between log10 counts `lo` and `hi`.
fn draw_heatmap_cells<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    hm: &Heatmap,
    lo: f64,
    hi: f64,
) -> DrawResult<DB, ()> {
    let (dx, dy) = ((hm.x.1 - hm.x.0) / hm.nx as f64, (hm.y.1 - hm.y.0) / hm.ny as f64);
    let cells = hm
        .counts
        .iter()
        .enumerate()
        .filter(|(_, &c)| c > 0.0)
        .map(|(ij, &c)| {
            let (i, j) = ((ij / hm.ny) as f64, (ij % hm.ny) as f64);
            let (r, g, b) = heat_colour(heat_t(c, lo, hi));
            Rectangle::new(
                [
                    (hm.x.0 + i * dx, hm.y.0 + j * dy),
                    (hm.x.0 + (i + 1.0) * dx, hm.y.0 + (j + 1.0) * dy),
                ],
                RGBColor(r, g, b).filled(),
            )
        });
    chart.draw_series(cells)?;
    Ok(())
}

/// The bars at x = 1, 2, .., each with its value above it and (with `x_labels`) its label
/// below the plot area, whose last row is `plot_bottom` (absolute pixels).
fn draw_bars<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &mut Chart<'_, DB>,
    bars: &[Bar],
    x_labels: bool,
    plot_bottom: i32,
) -> DrawResult<DB, ()> {
    for (i, bar) in bars.iter().enumerate() {
        let c = (i + 1) as f64;
        chart.draw_series(std::iter::once(Rectangle::new(
            [(c - BAR_HALF_WIDTH, 0.0), (c + BAR_HALF_WIDTH, bar.value)],
            color(0).filled(),
        )))?;
        // backend_coord and the plotting area are absolute pixels, text on `area` is relative.
        let (px, top) = chart.backend_coord(&(c, bar.value));
        let (bx, by) = area.get_base_pixel();
        let above = label_style(HPos::Center, VPos::Bottom);
        area.draw_text(&format!("{:.2} %", bar.value), &above, (px - bx, top - by - 4))?;
        if x_labels {
            let below = label_style(HPos::Center, VPos::Top);
            area.draw_text(&bar.label, &below, (px - bx, plot_bottom - by + 14))?;
        }
    }
    Ok(())
}

/// Every series of the panel: lines (with markers), or crosses only.
fn draw_curves<DB: DrawingBackend>(chart: &mut Chart<'_, DB>, panel: &Panel) -> DrawResult<DB, ()> {
    for s in &panel.series {
        let style = s.color.stroke_width(2);
        for run in runs(&s.points, &panel.x, &panel.y) {
            if s.crosses {
                chart.draw_series(run.iter().map(|&q| Cross::new(q, 8, s.color.stroke_width(3))))?;
                continue;
            }
            if s.markers {
                chart.draw_series(run.iter().map(|&q| Circle::new(q, 5, s.color.filled())))?;
            }
            chart.draw_series(LineSeries::new(run, style))?;
        }
    }
    Ok(())
}

/// The legend from column `x0` of `area`: one row per series, its line (or cross) and label.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    series: &[Series],
    x0: i32,
) -> DrawResult<DB, ()> {
    for (i, s) in series.iter().enumerate() {
        let yy = 20 + 26 * i as i32;
        if s.crosses {
            area.draw(&Cross::new((x0 + 15, yy), 8, s.color.stroke_width(3)))?;
        } else {
            area.draw(&PathElement::new(
                vec![(x0, yy), (x0 + 30, yy)],
                s.color.stroke_width(3),
            ))?;
        }
        if s.markers {
            area.draw(&Circle::new((x0 + 15, yy), 5, s.color.filled()))?;
        }
        area.draw_text(&s.label, &label_style(HPos::Left, VPos::Center), (x0 + 40, yy))?;
    }
    Ok(())
}

/// log10 of the smallest and the largest non-zero count of a heatmap ((0, 0) when all are empty).
fn heat_scale(hm: &Heatmap) -> (f64, f64) {
    let nonzero = hm.counts.iter().cloned().filter(|c| *c > 0.0);
    let lo = nonzero.clone().fold(f64::INFINITY, f64::min);
    let hi = nonzero.fold(0.0, f64::max);
    if lo.is_finite() {
        (lo.log10(), hi.log10())
    } else {
        (0.0, 0.0)
    }
}

/// The colour-map coordinate of `count` between log10 counts `lo` and `hi` (1 when they are equal).
fn heat_t(count: f64, lo: f64, hi: f64) -> f64 {
    if hi > lo {
        (count.log10() - lo) / (hi - lo)
    } else {
        1.0
    }
}

/// The colour bar right of the plot area (rows from the panel's top row): the colour map from
/// the fewest cycles (bottom) to the most (top), labelled at whole decades and at both ends.
fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    lo: f64,
    hi: f64,
    plot_right: i32,
    plot_rows: i32,
) -> DrawResult<DB, ()> {
    let (x0, x1) = (plot_right + COLOUR_BAR.0 as i32, plot_right + COLOUR_BAR.1 as i32);
    let (top, bottom) = (40, plot_rows - 20);
    let rows = bottom - top;
    for r in 0..rows {
        let t = 1.0 - (r as f64 + 0.5) / rows as f64;
        let (cr, cg, cb) = heat_colour(t);
        area.draw(&Rectangle::new(
            [(x0, top + r), (x1, top + r + 1)],
            RGBColor(cr, cg, cb).filled(),
        ))?;
    }
    area.draw(&Rectangle::new([(x0, top), (x1, bottom)], BLACK.stroke_width(1)))?;
    let font = (FAMILY, 16).into_font();
    let caption_style = TextStyle::from(font.clone())
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Top));
    area.draw_text(caption, &caption_style, (x0, 12))?;
    let style = TextStyle::from(font)
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let row_of = |c: f64| {
        let t = if hi > lo { (c - lo) / (hi - lo) } else { 1.0 };
        bottom - (t * rows as f64).round() as i32
    };
    let log_axis = Axis {
        label: String::new(),
        range: (1.0, 10.0),
        log: true,
    };
    let mut labels: Vec<(f64, String)> = Vec::new();
    let first = lo.ceil() as i64;
    let last = hi.floor() as i64;
    for k in first..=last {
        labels.push((k as f64, tick(&log_axis, k as f64)));
    }
    for end in [lo, hi] {
        if labels
            .iter()
            .all(|(c, _)| (c - end).abs() > 0.15 * (hi - lo).max(1e-9))
        {
            labels.push((end, format!("{}", 10f64.powf(end) as f32)));
        }
    }
    for (c, text) in labels {
        let y = row_of(c);
        area.draw(&PathElement::new(
            vec![(x1, y), (x1 + 5, y)],
            BLACK.stroke_width(1),
        ))?;
        area.draw_text(&text, &style, (x1 + 9, y))?;
    }
    Ok(())
}

/// The plot area of a single-panel figure of `size`: (columns, rows) in pixels, end exclusive.
pub fn plot_area(size: (u32, u32)) -> (std::ops::Range<u32>, std::ops::Range<u32>) {
    (PLOT_LEFT..size.0 - PLOT_RIGHT, PLOT_TOP..size.1 - PLOT_BOTTOM)
}

/// The figure as PNG and SVG.
pub fn render(fig: &Figure, size: (u32, u32)) -> Result<Rendered, String> {
    register_font();
    let (w, h) = size;
    let mut rgb = vec![0u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
        draw_figure(&root, fig).map_err(|e| format!("{}: drawing failed: {e}", fig.name))?;
        root.present()
            .map_err(|e| format!("{}: drawing failed: {e}", fig.name))?;
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw_figure(&root, fig).map_err(|e| format!("{}: drawing failed: {e}", fig.name))?;
        root.present()
            .map_err(|e| format!("{}: drawing failed: {e}", fig.name))?;
    }
    Ok(Rendered {
        name: fig.name,
        title: fig.title.clone(),
        png: encode_png(&rgb, size)?,
        svg,
    })
}

/// PNG of an RGB buffer: indexed colour when it has at most 256 colours, else 8-bit RGB;
/// no ancillary chunks, so the bytes depend on the pixels only.
pub fn encode_png(rgb: &[u8], (w, h): (u32, u32)) -> Result<Vec<u8>, String> {
    let mut palette: Vec<[u8; 3]> = Vec::new();
    let mut index = std::collections::HashMap::new();
    let mut indexed = Vec::with_capacity((w * h) as usize);
    for px in rgb.chunks_exact(3) {
        let c = [px[0], px[1], px[2]];
        let i = *index.entry(c).or_insert_with(|| {
            palette.push(c);
            palette.len() - 1
        });
        if palette.len() > 256 {
            break;
        }
        indexed.push(i as u8);
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_compression(png::Compression::Best);
        enc.set_filter(png::FilterType::Paeth);
        enc.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
        let data: &[u8] = if palette.len() <= 256 {
            enc.set_color(png::ColorType::Indexed);
            enc.set_depth(png::BitDepth::Eight);
            enc.set_palette(palette.concat());
            enc.set_filter(png::FilterType::NoFilter);
            enc.set_adaptive_filter(png::AdaptiveFilterType::NonAdaptive);
            &indexed
        } else {
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            rgb
        };
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(data).map_err(|e| e.to_string())?;
        writer.finish().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// Checks `--out` before anything is computed: an existing directory, or a path whose parent
/// exists (it is then created). Returns whether it was created.
pub fn prepare_out_dir(dir: &Path) -> Result<bool, String> {
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => Ok(false),
        Ok(_) => Err(format!("--out: {} is not a directory", dir.display())),
        Err(_) => std::fs::create_dir(dir)
            .map(|()| true)
            .map_err(|e| format!("--out: cannot create the directory {}: {e}", dir.display())),
    }
}

/// Writes every file as NAME.partial, then renames them all; on any error removes the
/// partials (and the directory when this run created it) so nothing is half-written.
pub fn write_all(dir: &Path, files: &[(String, Vec<u8>)], created: bool) -> Result<Vec<PathBuf>, String> {
    use kingpin::io::atomic::stage;
    use std::io::Write;
    let cannot = |path: &Path, e: std::io::Error| format!("--out: cannot write {}: {e}", path.display());
    // The staged files not yet renamed are removed when `staged` is dropped, before the
    // directory is.
    let result = (|| -> Result<Vec<PathBuf>, String> {
        let mut staged = Vec::with_capacity(files.len());
        for (name, bytes) in files {
            let path = dir.join(name);
            let s = stage(&path, |w| w.write_all(bytes)).map_err(|e| cannot(&path, e.into_error(|e| e)))?;
            staged.push(s);
        }
        let mut written = Vec::with_capacity(staged.len());
        for s in staged {
            let path = s.path().to_path_buf();
            s.commit().map_err(|e| cannot(&path, e))?;
            written.push(path);
        }
        Ok(written)
    })();
    if result.is_err() && created {
        let _ = std::fs::remove_dir(dir);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_documented_plot_area_is_the_one_plotters_draws_on() {
        register_font();
        let axis = |log| Axis {
            label: "x [m]".into(),
            range: (1.0, 100.0),
            log,
        };
        for size in [DEFAULT_SIZE, (800, 500)] {
            let fig = Figure {
                name: "test",
                title: "title".into(),
                panels: vec![Panel {
                    x: axis(false),
                    y: axis(true),
                    series: vec![],
                    note: None,
                    heatmap: None,
                    bars: Vec::new(),
                }],
            };
            let mut rgb = vec![0u8; (size.0 * size.1 * 3) as usize];
            let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
            let areas = draw_figure(&root, &fig).unwrap();
            let (cols, rows) = plot_area(size);
            assert_eq!(areas.len(), 1);
            assert_eq!(
                (areas[0].0.start as u32, areas[0].0.end as u32),
                (cols.start, cols.end)
            );
            assert_eq!(
                (areas[0].1.start as u32, areas[0].1.end as u32),
                (rows.start, rows.end)
            );
        }
    }

    #[test]
    fn log_ticks_are_powers_of_ten() {
        let a = Axis {
            label: String::new(),
            range: (1e-3, 1e2),
            log: true,
        };
        assert_eq!(tick(&a, -3.0), "10⁻³");
        assert_eq!(tick(&a, 2.0), "10²");
        assert_eq!(n_labels(&a), 6);
    }

    #[test]
    fn runs_break_at_points_outside_a_log_axis() {
        let x = Axis {
            label: String::new(),
            range: (0.0, 10.0),
            log: false,
        };
        let y = Axis {
            label: String::new(),
            range: (1e-2, 1e2),
            log: true,
        };
        let r = runs(
            &[(1.0, 1.0), (2.0, 0.0), (3.0, 10.0), (4.0, 1e-5), (5.0, 1.0)],
            &x,
            &y,
        );
        assert_eq!(r, vec![vec![(1.0, 0.0)], vec![(3.0, 1.0)], vec![(5.0, 0.0)]]);
    }
}
