//! The roads of a command: ISO 8608 classes (`--road`), a formula PSD (`--psd S_d0,w`), or a
//! measured profile (`--profile FILE`, its Welch estimate or with `--use-fit` its fitted line);
//! and the estimate and fit of a profile's PSD that the `road` command prints (docs/roads.md).
#![allow(non_snake_case)]

use crate::args::{CrgTrackArgs, GeneratedRoadArgs, MeasuredProfileArgs, PsdProfileArgs, RoadArgs};
use kingpin::model::{Params, Road};
use kingpin::road::profile::{self, LongitudinalProfile, PsdEstimate, PsdFit};
use kingpin::road::{IsoClass, RoadPsd, TabulatedPsd};
use std::path::Path;

/// `--psd S_d0,w`: a road of eq. (63) with S_d0 [m³/rad] at Ω_0 = 1 rad/m and exponent w.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PsdSpec {
    pub S_d0: f64,
    pub w: f64,
}

impl PsdSpec {
    /// The row label of such a road, e.g. `psd(1.6e-5,2)`.
    pub fn label(&self) -> String {
        format!("psd({:e},{})", self.S_d0, self.w)
    }
}

pub fn parse_psd(s: &str) -> Result<PsdSpec, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [a, b] = parts[..] else {
        return Err(format!("{s:?} is not S_d0,w (two numbers, e.g. 16e-6,2)"));
    };
    let S_d0: f64 = a
        .parse()
        .map_err(|_| format!("S_d0 = {a:?} is not a number (m^3/rad at Omega_0 = 1 rad/m)"))?;
    let w: f64 = b.parse().map_err(|_| format!("w = {b:?} is not a number"))?;
    if !(S_d0.is_finite() && S_d0 > 0.0) {
        return Err(format!("S_d0 = {S_d0} must be a finite number > 0 (m^3/rad)"));
    }
    if !(w.is_finite() && w > 0.0 && w < 10.0) {
        return Err(format!("w = {w} must be a finite number in (0, 10)"));
    }
    Ok(PsdSpec { S_d0, w })
}

/// A road of a command, with the label of its table rows.
#[derive(Debug, Clone)]
pub struct NamedRoad {
    pub label: String,
    pub psd: RoadPsd,
    /// The class letter (the default roads), for the messages that name it.
    pub class: Option<IsoClass>,
}

/// The label quoted for a CSV field when it holds a comma or a quote (RFC 4180).
pub fn csv_field(label: &str) -> String {
    if label.contains([',', '"']) {
        format!("\"{}\"", label.replace('"', "\"\""))
    } else {
        label.to_string()
    }
}

/// A measured profile and what the `road` command derives from it.
pub struct ProfileAnalysis {
    pub file: String,
    pub profile: LongitudinalProfile,
    pub est: PsdEstimate,
    pub fit: PsdFit,
}

/// Reads the profile, estimates its PSD and fits eq. (63) over the band it resolves ∩
/// [L_min, L_max] of `road` (the vehicle's band). `segment` in m (None: the default).
/// The file formats of a measured profile, by the file's extension (any case).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProfileFormat {
    /// OpenCRG, `.crg`.
    Crg,
    /// Plain text `x z` in columns separated by spaces or tabs: `.txt`, `.dat`, `.asc`.
    Ascii,
    /// CSV `x,z`: any other extension (`.csv`).
    Csv,
}

impl ProfileFormat {
    /// The extensions of the ASCII profile.
    pub const ASCII_EXTENSIONS: [&'static str; 3] = ["txt", "dat", "asc"];

    /// The format of the file at `path`, by its extension.
    pub fn of(path: &Path) -> ProfileFormat {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext.eq_ignore_ascii_case("crg") {
            ProfileFormat::Crg
        } else if Self::ASCII_EXTENSIONS.iter().any(|a| ext.eq_ignore_ascii_case(a)) {
            ProfileFormat::Ascii
        } else {
            ProfileFormat::Csv
        }
    }
}

/// Reads a profile: OpenCRG for a `.crg` file (at the track of `track_offset`/`track_width`),
/// ASCII columns for `.txt`, `.dat` and `.asc`, else CSV (`resample` applies to CSV and ASCII
/// only).
pub fn load_profile(
    path: &Path,
    resample: Option<f64>,
    track_offset: Option<f64>,
    track_width: Option<f64>,
) -> Result<LongitudinalProfile, String> {
    let file = path.display().to_string();
    let format = ProfileFormat::of(path);
    if format == ProfileFormat::Crg {
        if resample.is_some() {
            return Err(format!(
                "--resample: only for CSV and ASCII profiles; {file} is OpenCRG (equidistant in u)"
            ));
        }
        let track = match (track_offset, track_width) {
            (_, Some(w)) => {
                if !(w.is_finite() && w > 0.0) {
                    return Err(format!("--track-width: {w} is not a width > 0 in m"));
                }
                kingpin::io::crg::Track::Width(w)
            }
            (Some(v), None) => {
                if !v.is_finite() {
                    return Err(format!("--track-offset: {v} is not a finite offset in m"));
                }
                kingpin::io::crg::Track::Offset(v)
            }
            (None, None) => kingpin::io::crg::Track::Offset(0.0),
        };
        return kingpin::io::crg::read_crg(path, track).map_err(|e| {
            if e.message.starts_with("--track") {
                format!("{}: {}", e.message, e.file)
            } else {
                format!("--profile: {e}")
            }
        });
    }
    if track_offset.is_some() || track_width.is_some() {
        return Err(format!(
            "--track-{}: only for OpenCRG (.crg) profiles, not the {} file {file}",
            if track_width.is_some() { "width" } else { "offset" },
            if format == ProfileFormat::Ascii {
                "ASCII"
            } else {
                "CSV"
            }
        ));
    }
    let read = if format == ProfileFormat::Ascii {
        kingpin::io::profile_ascii::read_ascii(path, resample)
    } else {
        kingpin::io::profile_csv::read_csv(path, resample)
    };
    read.map_err(|e| {
        if e.message.starts_with("--resample") {
            e.message.clone()
        } else {
            format!("--profile: {e}")
        }
    })
}

/// Reads the profile, estimates its PSD and fits eq. (63) over the band it resolves ∩
/// [L_min, L_max] of `road` (the vehicle's band). `segment` in m (None: the default).
pub fn analyze_profile(
    path: &Path,
    profile: LongitudinalProfile,
    segment: Option<f64>,
    road: &Road,
) -> Result<ProfileAnalysis, String> {
    let file = path.display().to_string();
    {
        let n = profile.z.len();
        let nperseg = match segment {
            None => profile::default_segment(n),
            Some(m) => {
                if !(m.is_finite() && m > 0.0) {
                    return Err(format!("--segment: {m} is not a length > 0 in m"));
                }
                let k = (m / profile.dx / 2.0).round() as usize * 2;
                if k < 8 || k > n {
                    return Err(format!(
                        "--segment: {m} m is {k} samples at dx = {} m; it must hold 8 .. {n} samples (the profile is {} m long)",
                        profile.dx,
                        // (n - 1) dx as the multiple of dx it is, not its product in floating point.
                        crate::numbers::time_text(n.saturating_sub(1) as u64, profile.dx)
                    ));
                }
                k
            }
        };
        let est = profile::welch(&profile.z, profile.dx, nperseg).ok_or_else(|| {
            format!("--profile: {file}: {n} samples are too few for a Welch segment of {nperseg} samples")
        })?;
        let fit = profile::fit(&est, road.omega_band()).map_err(|e| format!("--profile: {file}: {e}"))?;
        Ok(ProfileAnalysis {
            file,
            profile,
            est,
            fit,
        })
    }
}

impl ProfileAnalysis {
    /// The estimate as a road PSD over the fitted band (or with `use_fit` the fitted line over
    /// the vehicle's [L_min, L_max]).
    pub fn road_psd(&self, road: &Road, use_fit: bool) -> Result<RoadPsd, String> {
        if use_fit {
            return Ok(RoadPsd::Formula(Road {
                S_d0: self.fit.S_d0,
                Omega_0: self.fit.Omega_0,
                w: self.fit.w,
                ..*road
            }));
        }
        let _ = road;
        // Bin 0 (Ω = 0) is no node of a log–log table.
        let t = TabulatedPsd::new(
            self.est.omega[1..].to_vec(),
            self.est.s[1..].to_vec(),
            self.fit.band,
        )
        .map_err(|e| format!("--profile: {}: {e}", self.file))?;
        Ok(RoadPsd::Tabulated(t))
    }

    pub fn label(&self, use_fit: bool) -> String {
        let name = Path::new(&self.file)
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| self.file.clone());
        if use_fit {
            format!("fit({name})")
        } else {
            format!("profile({name})")
        }
    }
}

impl MeasuredProfileArgs {
    /// The profile, at the OpenCRG track of `track`.
    pub fn load(&self, track: &CrgTrackArgs) -> Result<LongitudinalProfile, String> {
        load_profile(
            &self.profile,
            self.resample,
            track.track_offset,
            track.track_width,
        )
    }
}

impl GeneratedRoadArgs {
    /// Sets the road (a class's S_d0, or S_d0 and w of --psd at Omega_0 = 1 rad/m) and the
    /// speed of `params`; the road's label.
    pub fn apply(&self, params: &mut Params, cmd: &str) -> Result<String, String> {
        let label = match (self.road, self.psd) {
            (_, Some(p)) => {
                params.road.S_d0 = p.S_d0;
                params.road.w = p.w;
                params.road.Omega_0 = 1.0;
                p.label()
            }
            (Some(c), None) => {
                params.road.S_d0 = c.S_d0();
                c.letter().to_string()
            }
            (None, None) => {
                return Err(format!(
                    "{cmd}: --road: one of --road CLASS or --psd S_d0,w is required"
                ))
            }
        };
        params.v = self.speed;
        Ok(label)
    }
}

impl RoadArgs {
    /// The roads of analyze and extremes (default: classes B, C, D).
    pub fn roads(&self, base: &Road) -> Result<Vec<NamedRoad>, String> {
        resolve(self.road.clone(), &self.psd_profile, base)
    }
}

/// The roads over the vehicle's band and Ω_0: the --psd road, the profile, or the classes
/// (default B, C, D).
pub fn resolve(
    classes: Option<Vec<IsoClass>>,
    pp: &PsdProfileArgs,
    base: &Road,
) -> Result<Vec<NamedRoad>, String> {
    if let Some(p) = pp.psd {
        let road = Road {
            S_d0: p.S_d0,
            w: p.w,
            Omega_0: 1.0,
            ..*base
        };
        return Ok(vec![NamedRoad {
            label: p.label(),
            psd: RoadPsd::Formula(road),
            class: None,
        }]);
    }
    let pa = &pp.profile;
    if let Some(path) = &pa.profile {
        let p = load_profile(path, pa.resample, pa.track.track_offset, pa.track.track_width)?;
        let a = analyze_profile(path, p, pa.segment, base)?;
        return Ok(vec![NamedRoad {
            label: a.label(pa.use_fit),
            psd: a.road_psd(base, pa.use_fit)?,
            class: None,
        }]);
    }
    let classes = classes.unwrap_or_else(|| {
        "BCD"
            .chars()
            .map(|c| IsoClass::from_letter(&c.to_string()).unwrap())
            .collect()
    });
    Ok(classes
        .into_iter()
        .map(|c| NamedRoad {
            label: c.letter().to_string(),
            psd: RoadPsd::Formula(Road {
                S_d0: c.S_d0(),
                ..*base
            }),
            class: Some(c),
        })
        .collect())
}
