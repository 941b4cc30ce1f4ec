//! Mission profiles (`kingpin mission FILE.toml`): the life of the vehicle as segments of road,
//! speed and load state, their damage by the Dirlik method, the life DEL, and how long the rig
//! must replay one segment's drive file to do the life damage.
//!
//! ```toml
//! life_km = 1000000          # design life, km
//! [[segment]]                # one per road/speed/load state
//! road = "B"                 # an ISO class, or psd = [S_d0, w], or profile = "file.csv"
//! speed = 25                 # m/s
//! share = 0.7                # share of life_km; the shares sum to 1
//! vehicle = "laden.toml"     # optional vehicle file (default: --vehicle/--preset, else corrected)
//! [rig]                      # optional
//! segment = 2                # 1-based: the segment whose drive file the rig replays
//! scale = 1.0                # optional load scale factor s (damage ∝ s^k)
//! ```
//!
//! Damage adds linearly (Miner): segment i runs h_i = share_i·life_km/(3.6·v_i) hours and does
//! Σ n·ΔF^k = S_i (Dirlik over h_i); the life has S = Σ S_i, DEL_life = (S/N_ref)^(1/k), and the
//! rig, replaying segment r scaled by s, needs S / (s^k·S_r/h_r) hours.
//!
//! `--time-domain` adds the rainflow count of F in the time domain for every segment: a
//! seeded realization of the segment's road (an ISO class or psd; [`TimeDomain::seconds`] long,
//! one period of the line spectrum at df = 1/T, sampled at 1 kHz as `kingpin realize`), or, for a measured
//! profile, the profile itself driven through the time-domain model at 1 kHz
//! (`kingpin drive`), band-limited to what the Dirlik column integrates: the Ω its Welch
//! estimate covers (the band it resolves ∩ [L_min, L_max]) up to Ω = 2π·f_max/v. Both columns
//! then see one band, as a realization does. Its rainflow Σ n·ΔF^k per second, times the
//! segment's seconds, is the segment's time-domain damage sum; shares, the life DEL and the
//! rig hours follow as above.
#![allow(non_snake_case)]

use crate::roads::ProfileAnalysis;
use crate::vehicle::{self, line_col, Vehicle};
use kingpin::drive::DriveOptions;
use kingpin::fatigue::rainflow::count;
use kingpin::fatigue::spectral::{fatigue_table_psd, FatigueOptions};
use kingpin::fatigue::SnOptions;
use kingpin::io::drive_file::DriveFile;
use kingpin::model::{Params, Road};
use kingpin::realize::RealizeOptions;
use kingpin::road::IsoClass;
use kingpin::road::RoadPsd;
use kingpin::spectral::{Spectral, SpectralOptions};
use std::path::{Path, PathBuf};
use toml::de::{DeTable, DeValue};
use toml::Spanned;

/// The CSV header of the segment table.
pub const HEADER: &str = "segment,road,v,vehicle,hours,DEL_dirlik,damage_share";
/// The CSV header of `--summary-csv`.
pub const SUMMARY_HEADER: &str = "life_km,DEL_life,rig_segment,rig_hours";
/// The columns `--time-domain` appends to [`HEADER`].
pub const TIME_DOMAIN_COLUMNS: &str = "DEL_rainflow,damage_share_rainflow,rainflow_seconds";
/// The columns `--time-domain` appends to [`SUMMARY_HEADER`].
pub const TIME_DOMAIN_SUMMARY_COLUMNS: &str = "DEL_life_rainflow,rig_hours_rainflow";

/// Samples per second of the time-domain series (the peaks of the 20 Hz band to < 0.2 % of
/// their height).
pub const TIME_DOMAIN_RATE: f64 = 1000.0;

/// `--time-domain`: the realization length and seed of the generated roads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeDomain {
    /// Length of each generated road's realization [s] (one period: df = 1/seconds).
    pub seconds: f64,
    /// Segment n's road is realized with seed + n − 1.
    pub seed: u64,
}

/// The time-domain (rainflow) result of one segment.
#[derive(Debug, Clone, PartialEq)]
pub struct RainflowResult {
    /// Σ n·ΔF^k over the segment's hours (the counted rate times the hours).
    pub sum: f64,
    pub del: f64,
    /// Length of the counted series [s].
    pub seconds: f64,
    pub damage_share: f64,
}

/// How far the shares may be from summing to 1 (decimal shares like 0.7 + 0.2 + 0.1 round).
const SHARE_TOLERANCE: f64 = 1e-9;

#[derive(Debug, Clone, PartialEq)]
pub enum SegmentRoad {
    Iso(IsoClass),
    /// S_d0 [m³/rad] at Ω0 = 1 rad/m and the exponent w.
    Psd(f64, f64),
    /// A measured profile (CSV `x,z` or OpenCRG), as written and resolved against the mission
    /// file's directory: its Welch estimate is the road, as `--profile` of the other commands.
    Profile(String, PathBuf),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub road: SegmentRoad,
    pub speed: f64,
    pub share: f64,
    /// As written in the file, and resolved against the mission file's directory.
    pub vehicle: Option<(String, PathBuf)>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Rig {
    /// 1-based.
    pub segment: usize,
    pub scale: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    pub life_km: f64,
    pub segments: Vec<Segment>,
    pub rig: Option<Rig>,
}

/// The parameter set of the segments that name no vehicle file of their own (`--vehicle` or
/// `--preset`, else the corrected set), and its name in the vehicle column.
#[derive(Debug, Clone, PartialEq)]
pub struct DefaultVehicle {
    /// The vehicle file as given, or the preset's name.
    pub name: String,
    pub vehicle: Vehicle,
}

impl DefaultVehicle {
    /// The corrected set, named `corrected`.
    pub fn corrected() -> DefaultVehicle {
        DefaultVehicle::preset(kingpin::model::Preset::Corrected)
    }

    /// A preset, named by its name.
    pub fn preset(p: kingpin::model::Preset) -> DefaultVehicle {
        DefaultVehicle {
            name: vehicle::preset_name(p).to_string(),
            vehicle: Vehicle::from_preset(p),
        }
    }
}

/// One row of the result.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentResult {
    pub label: String,
    pub v: f64,
    pub vehicle: String,
    pub hours: f64,
    pub del_dirlik: f64,
    /// Σ n·ΔF^k over the segment's hours.
    pub sum: f64,
    pub damage_share: f64,
    /// With `--time-domain`.
    pub rainflow: Option<RainflowResult>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MissionResult {
    pub segments: Vec<SegmentResult>,
    pub life_sum: f64,
    pub del_life: f64,
    /// (1-based segment, hours) when the file has a [rig] table.
    pub rig: Option<(usize, f64)>,
    /// With `--time-domain`: the life DEL and the rig hours from the rainflow sums.
    pub rainflow: Option<(f64, Option<f64>)>,
}

struct Reader<'a> {
    file: &'a str,
    text: &'a str,
}

impl Reader<'_> {
    fn err(&self, offset: usize, message: String) -> String {
        let (line, col) = line_col(self.text, offset);
        format!("{}:{line}:{col}: {message}", self.file)
    }

    fn number(&self, key: &str, v: &Spanned<DeValue<'_>>) -> Result<f64, String> {
        let at = v.span().start;
        let x = match v.get_ref() {
            DeValue::Float(f) => f.as_str().parse::<f64>().ok(),
            DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix()).ok().map(|n| n as f64),
            _ => None,
        };
        match x {
            Some(x) if x.is_finite() => Ok(x),
            _ => Err(self.err(at, format!("{key} must be a finite number"))),
        }
    }

    fn positive(&self, key: &str, v: &Spanned<DeValue<'_>>) -> Result<f64, String> {
        let x = self.number(key, v)?;
        if x > 0.0 {
            Ok(x)
        } else {
            Err(self.err(v.span().start, format!("{key} = {x} must be > 0")))
        }
    }

    fn unknown(&self, key: &Spanned<std::borrow::Cow<'_, str>>, table: &str, known: &[&str]) -> String {
        let name: &str = key.get_ref();
        let closest = known
            .iter()
            .min_by_key(|k| strsim::levenshtein(name, k))
            .copied()
            .unwrap_or("");
        self.err(
            key.span().start,
            format!(
                "unknown key {name} in {table}: did you mean {closest}? (keys: {})",
                known.join(", ")
            ),
        )
    }
}

const TOP_KEYS: [&str; 3] = ["life_km", "segment", "rig"];
const SEGMENT_KEYS: [&str; 6] = ["road", "psd", "profile", "speed", "share", "vehicle"];
const RIG_KEYS: [&str; 2] = ["segment", "scale"];

impl Mission {
    /// Reads a mission file's text; `path` names it in the errors and anchors relative vehicle
    /// paths.
    pub fn parse(text: &str, path: &Path) -> Result<Mission, String> {
        let file = path.display().to_string();
        let r = Reader { file: &file, text };
        let doc = DeTable::parse(text).map_err(|e| {
            r.err(
                e.span().map_or(0, |s| s.start),
                format!("TOML syntax error: {}", e.message().trim_end()),
            )
        })?;
        let doc = doc.get_ref();
        let dir = path.parent().unwrap_or(Path::new(""));
        let (mut life_km, mut segments, mut rig) = (None, Vec::new(), None);
        let mut rig_at = 0;
        for (key, value) in doc.iter() {
            match key.get_ref().as_ref() {
                "life_km" => life_km = Some(r.positive("life_km", value)?),
                "segment" => {
                    let DeValue::Array(items) = value.get_ref() else {
                        return Err(r.err(
                            value.span().start,
                            "segment must be an array of tables ([[segment]])".into(),
                        ));
                    };
                    for item in items.iter() {
                        let DeValue::Table(t) = item.get_ref() else {
                            return Err(r.err(item.span().start, "each [[segment]] must be a table".into()));
                        };
                        segments.push(r.segment(t, item.span().start, segments.len() + 1, dir)?);
                    }
                }
                "rig" => {
                    let DeValue::Table(t) = value.get_ref() else {
                        return Err(r.err(value.span().start, "rig must be a table ([rig])".into()));
                    };
                    rig_at = value.span().start;
                    rig = Some(r.rig(t, rig_at)?);
                }
                _ => return Err(r.unknown(key, "the mission", &TOP_KEYS)),
            }
        }
        let life_km = life_km.ok_or_else(|| format!("{file}: life_km is missing (the design life in km)"))?;
        if segments.is_empty() {
            return Err(format!("{file}: no [[segment]]: a mission needs at least one"));
        }
        let sum: f64 = segments.iter().map(|s| s.share).sum();
        if (sum - 1.0).abs() > SHARE_TOLERANCE {
            return Err(format!(
                "{file}: the shares of the {} segments sum to {sum}, not 1",
                segments.len()
            ));
        }
        if let Some(rg) = &rig {
            if rg.segment > segments.len() {
                return Err(r.err(
                    rig_at,
                    format!(
                        "rig.segment = {} but the mission has {} segments (1-based)",
                        rg.segment,
                        segments.len()
                    ),
                ));
            }
        }
        Ok(Mission {
            life_km,
            segments,
            rig,
        })
    }

    /// Reads and parses a mission file.
    pub fn load(path: &Path) -> Result<Mission, String> {
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
        Mission::parse(&text, path)
    }
}

impl Reader<'_> {
    fn segment(&self, t: &DeTable<'_>, at: usize, number: usize, dir: &Path) -> Result<Segment, String> {
        let name = |k: &str| format!("segment {number}: {k}");
        let (mut road, mut speed, mut share, mut vehicle) = (None, None, None, None);
        for (key, value) in t.iter() {
            let k: &str = key.get_ref();
            let v_at = value.span().start;
            match k {
                "road" | "psd" | "profile" if road.is_some() => {
                    return Err(self.err(v_at, format!("{}: give one of road, psd or profile", name(k))))
                }
                "road" => {
                    let letter = value.get_ref().as_str().unwrap_or("");
                    road = Some(SegmentRoad::Iso(IsoClass::from_letter(letter).ok_or_else(
                        || {
                            self.err(
                                v_at,
                                format!("{} must be an ISO 8608 class \"A\"..\"H\"", name(k)),
                            )
                        },
                    )?));
                }
                "psd" => {
                    let DeValue::Array(a) = value.get_ref() else {
                        return Err(self.err(v_at, format!("{} must be [S_d0, w]", name(k))));
                    };
                    let xs: Vec<&Spanned<DeValue<'_>>> = a.iter().collect();
                    let [s0, w] = xs[..] else {
                        return Err(self.err(v_at, format!("{} must be [S_d0, w]", name(k))));
                    };
                    road = Some(SegmentRoad::Psd(
                        self.positive(&name("psd S_d0"), s0)?,
                        self.positive(&name("psd w"), w)?,
                    ));
                }
                "profile" => {
                    let p = value.get_ref().as_str().ok_or_else(|| {
                        self.err(v_at, format!("{} must be a file name (a string)", name(k)))
                    })?;
                    road = Some(SegmentRoad::Profile(p.to_string(), dir.join(p)));
                }
                "speed" => speed = Some(self.positive(&name(k), value)?),
                "share" => {
                    let x = self.number(&name(k), value)?;
                    if !(0.0..=1.0).contains(&x) || x == 0.0 {
                        return Err(self.err(v_at, format!("{} = {x} must be in (0, 1]", name(k))));
                    }
                    share = Some(x);
                }
                "vehicle" => {
                    let p = value.get_ref().as_str().ok_or_else(|| {
                        self.err(v_at, format!("{} must be a file name (a string)", name(k)))
                    })?;
                    vehicle = Some((p.to_string(), dir.join(p)));
                }
                _ => return Err(self.unknown(key, &format!("segment {number}"), &SEGMENT_KEYS)),
            }
        }
        let missing = |k: &str| self.err(at, format!("segment {number}: {k} is missing"));
        Ok(Segment {
            road: road.ok_or_else(|| missing("road (or psd)"))?,
            speed: speed.ok_or_else(|| missing("speed"))?,
            share: share.ok_or_else(|| missing("share"))?,
            vehicle,
        })
    }

    fn rig(&self, t: &DeTable<'_>, at: usize) -> Result<Rig, String> {
        let (mut segment, mut scale) = (None, 1.0);
        for (key, value) in t.iter() {
            match key.get_ref().as_ref() {
                "segment" => {
                    let x = self.number("rig.segment", value)?;
                    if x < 1.0 || x.fract() != 0.0 {
                        return Err(self.err(
                            value.span().start,
                            format!("rig.segment = {x} must be a segment number 1, 2, ..."),
                        ));
                    }
                    segment = Some(x as usize);
                }
                "scale" => scale = self.positive("rig.scale", value)?,
                _ => return Err(self.unknown(key, "[rig]", &RIG_KEYS)),
            }
        }
        Ok(Rig {
            segment: segment.ok_or_else(|| self.err(at, "rig.segment is missing".into()))?,
            scale,
        })
    }
}

/// Rainflow Σ n·ΔF^k of F over the time-domain series of one segment (a measured profile's
/// analysis, else a realization of the road of `params`), and its length [s].
fn rainflow_series(
    measured: Option<&ProfileAnalysis>,
    params: &Params,
    f_max: f64,
    td: &TimeDomain,
    n: usize,
    sn: SnOptions,
) -> Result<(f64, f64), String> {
    let (f, seconds) = match measured {
        Some(a) => {
            let dt = 1.0 / TIME_DOMAIN_RATE;
            // The band of the Dirlik column: the estimate's, and ω ≤ 2π·f_max.
            let (lo, hi) = a.fit.band;
            let opts = DriveOptions {
                band: Some((lo, hi.min(2.0 * std::f64::consts::PI * f_max / params.v))),
                ..DriveOptions::new(dt, f_max)
            };
            let run = kingpin::drive::drive(&a.profile, params, params.v, &opts)
                .map_err(|e| format!("{}: {e}", a.file))?;
            let f: Vec<f64> = run.rows.iter().map(|r| r[7]).collect();
            let seconds = f.len() as f64 * dt;
            (f, seconds)
        }
        None => {
            // Exactly the series `kingpin realize --df 1/T --duration T --dt 0.001` writes.
            let seconds = td.seconds;
            let opts = RealizeOptions {
                f_max,
                df: 1.0 / seconds,
                seed: td.seed + n as u64 - 1,
                ..Default::default()
            };
            // The realization's df and duration are set by --td-duration.
            let file =
                DriveFile::new(params, &opts, Some(seconds), 1.0 / TIME_DOMAIN_RATE).map_err(
                    |e| match e {
                        kingpin::realize::RealizeError::Option {
                            name: "df" | "duration",
                            message,
                        } => format!("--td-duration: {seconds} s sets df = 1/duration: {message}"),
                        other => crate::messages::realize_error(other),
                    },
                )?;
            let f: Vec<f64> = (0..file.rows()).map(|j| file.row(j)[2]).collect();
            (f, seconds)
        }
    };
    let (_, summary) = count(&f, sn).map_err(|e| e.to_string())?;
    Ok((summary.sum_n_sk, seconds))
}

/// The hours the rig needs to do the damage sum `life_sum`, replaying the rig segment whose
/// damage sum over `hours` is `sum`, scaled by s.
fn rig_hours(rig: &Rig, sn: SnOptions, life_sum: f64, sum: f64, hours: f64) -> Result<f64, String> {
    let rate = rig.scale.powf(sn.k) * sum / hours;
    if rate.is_nan() || rate <= 0.0 {
        return Err(format!(
            "rig.segment = {}: its drive file does no damage, so no rig duration reproduces the life",
            rig.segment
        ));
    }
    Ok(life_sum / rate)
}

/// The damage of every segment, the life DEL and the rig hours; with `td`, also from the
/// rainflow count of the time-domain series. The segments that name no vehicle file have
/// `default` (checked for stability by the caller, who names where it came from).
pub fn evaluate(
    m: &Mission,
    default: &DefaultVehicle,
    sn: SnOptions,
    grid: &crate::args::GridArgs,
    td: Option<&TimeDomain>,
) -> Result<MissionResult, String> {
    if let Some(td) = td {
        check_time_domain(m, td)?;
    }
    let mut segments = Vec::new();
    for (i, s) in m.segments.iter().enumerate() {
        segments.push(evaluate_segment(s, i + 1, m.life_km, default, sn, grid, td)?);
    }
    let life_sum = set_damage_shares(&mut segments, |s| Some(s.sum), |s, d| s.damage_share = d);
    let rig = match &m.rig {
        Some(r) => {
            let seg = &segments[r.segment - 1];
            Some((r.segment, rig_hours(r, sn, life_sum, seg.sum, seg.hours)?))
        }
        None => None,
    };
    let rainflow = match td {
        Some(_) => {
            let sum_of = |s: &SegmentResult| s.rainflow.as_ref().map_or(0.0, |r| r.sum);
            let life_rf = set_damage_shares(
                &mut segments,
                |s| s.rainflow.as_ref().map(|r| r.sum),
                |s, d| {
                    if let Some(r) = &mut s.rainflow {
                        r.damage_share = d;
                    }
                },
            );
            let rig_rf = match &m.rig {
                Some(r) => {
                    let seg = &segments[r.segment - 1];
                    Some(rig_hours(r, sn, life_rf, sum_of(seg), seg.hours)?)
                }
                None => None,
            };
            Some((sn.del(life_rf), rig_rf))
        }
        None => None,
    };
    Ok(MissionResult {
        del_life: sn.del(life_sum),
        life_sum,
        segments,
        rig,
        rainflow,
    })
}

/// `--td-duration` is a duration, and the seeds of every segment (one a segment, from
/// `--seed` on) are in the generator's range.
fn check_time_domain(m: &Mission, td: &TimeDomain) -> Result<(), String> {
    if !(td.seconds.is_finite() && td.seconds > 0.0) {
        return Err(format!(
            "--td-duration: {} is not a duration > 0 in s",
            td.seconds
        ));
    }
    let last = td.seed + m.segments.len() as u64 - 1;
    if last > kingpin::realize::MAX_SEED {
        return Err(format!(
            "--seed = {}: segment {} would use seed {last}, beyond the seed range 0..{}",
            td.seed,
            m.segments.len(),
            kingpin::realize::MAX_SEED
        ));
    }
    Ok(())
}

/// The vehicle of segment `n`: its own file (checked for stability), else the default.
fn segment_vehicle(s: &Segment, n: usize, default: &DefaultVehicle) -> Result<Vehicle, String> {
    match &s.vehicle {
        Some((_, path)) => {
            let v = vehicle::load(path).map_err(|e| format!("segment {n}: vehicle: {e}"))?;
            v.check_stable()
                .map_err(|e| format!("segment {n}: vehicle: {}: {e}", path.display()))?;
            Ok(v)
        }
        None => Ok(default.vehicle.clone()),
    }
}

/// The road of segment `n` as a PSD, its label, and, for a measured profile, its analysis
/// (which the time-domain run drives as measured).
fn segment_road(
    s: &Segment,
    n: usize,
    params: &Params,
) -> Result<(String, RoadPsd, Option<ProfileAnalysis>), String> {
    Ok(match &s.road {
        SegmentRoad::Iso(c) => (
            c.letter().to_string(),
            RoadPsd::Formula(Road {
                S_d0: c.S_d0(),
                ..params.road
            }),
            None,
        ),
        &SegmentRoad::Psd(S_d0, w) => (
            crate::roads::PsdSpec { S_d0, w }.label(),
            RoadPsd::Formula(Road {
                S_d0,
                w,
                Omega_0: 1.0,
                ..params.road
            }),
            None,
        ),
        SegmentRoad::Profile(_, path) => {
            let a = crate::roads::load_profile(path, None, None, None)
                .and_then(|p| crate::roads::analyze_profile(path, p, None, &params.road))
                .map_err(|e| format!("segment {n}: {e}"))?;
            let psd = a
                .road_psd(&params.road, false)
                .map_err(|e| format!("segment {n}: {e}"))?;
            (a.label(false), psd, Some(a))
        }
    })
}

/// Segment `n`: its hours of the life, its Dirlik damage over them and, with `td`, the
/// rainflow damage of a simulated run scaled to those hours (damage shares are set later).
fn evaluate_segment(
    s: &Segment,
    n: usize,
    life_km: f64,
    default: &DefaultVehicle,
    sn: SnOptions,
    grid: &crate::args::GridArgs,
    td: Option<&TimeDomain>,
) -> Result<SegmentResult, String> {
    let veh = segment_vehicle(s, n, default)?;
    let mut params = veh.params;
    params.v = s.speed;
    let (label, road, measured) = segment_road(s, n, &params)?;
    let opts: SpectralOptions = grid.spectral_options(&veh);
    let spectral = Spectral::new(&params, opts).map_err(|e| format!("segment {n}: {e}"))?;
    let hours = s.share * life_km / (3.6 * s.speed);
    let fopts = FatigueOptions {
        sn,
        duration: hours * 3600.0,
        c: None,
    };
    // The time-domain road is the segment's own (a profile is driven as measured).
    let road_params = match &road {
        RoadPsd::Formula(r) => Params { road: *r, ..params },
        RoadPsd::Tabulated(_) => params,
    };
    let row = fatigue_table_psd(&spectral, &[(label.clone(), road)], &[s.speed], &fopts)
        .map_err(|e| format!("segment {n}: {e}"))?
        .remove(0);
    let rainflow = match td {
        Some(td) => {
            let (sum, seconds) = rainflow_series(measured.as_ref(), &road_params, opts.f_max, td, n, sn)
                .map_err(|e| format!("segment {n}: --time-domain: {e}"))?;
            let sum = sum / seconds * hours * 3600.0;
            Some(RainflowResult {
                sum,
                del: sn.del(sum),
                seconds,
                damage_share: 0.0,
            })
        }
        None => None,
    };
    Ok(SegmentResult {
        label,
        v: s.speed,
        vehicle: s
            .vehicle
            .as_ref()
            .map_or_else(|| default.name.clone(), |(name, _)| name.clone()),
        hours,
        del_dirlik: row.del.del_dirlik(),
        sum: row.del.sum_dirlik,
        damage_share: 0.0,
        rainflow,
    })
}

/// Sets each segment's share of the life's damage sum (`sum` of a segment, None counting as
/// 0; a life without damage gives every share 0) and returns that life sum.
fn set_damage_shares(
    segments: &mut [SegmentResult],
    sum: impl Fn(&SegmentResult) -> Option<f64>,
    mut set: impl FnMut(&mut SegmentResult, f64),
) -> f64 {
    let life: f64 = segments.iter().map(|s| sum(s).unwrap_or(0.0)).sum();
    for s in segments.iter_mut() {
        let own = sum(s).unwrap_or(0.0);
        set(s, if life > 0.0 { own / life } else { 0.0 });
    }
    life
}
