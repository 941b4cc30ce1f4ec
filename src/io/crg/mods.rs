//! Step 5: the modifiers (`$ROAD_CRG_MODS`) and the options (`$ROAD_CRG_OPTS`) that change
//! z(u, v), as the C library applies them (pycrg's `DataSet.open`: `crgCheckMods`, then
//! `crgDataSetModifiersApply`).
//!
//! Without a `$ROAD_CRG_MODS` block OpenCRG's defaults apply: GRID_NAN_MODE = 2 (a NaN takes the
//! last valid value of its cross section) and the reference point at u_start, v = 0 moved to
//! z = 0 (also x = y = 0, heading 0, which a pitch-plane profile does not see). An empty block
//! applies none. Honoured: the scalings (SCALE_Z_GRID, SCALE_SLOPE, SCALE_BANKING, SCALE_LENGTH,
//! SCALE_WIDTH), GRID_NAN_MODE / GRID_NAN_OFFSET, the z of the re-positioning (REFPOINT_* or
//! REFLINE_OFFSET_Z), and of the options BORDER_MODE_U/V with BORDER_OFFSET_U/V (where an
//! evaluation lies beyond the road: "keep last" only) and BORDER_SMOOTH_UBEG/UEND. The rest move
//! x, y only, or steer messages and the x, y search. An unknown modifier and
//! REFLINE_CONTINUATION = 1 (a closed track) are refused.

use super::load::{real, Mods, Setting};
use super::surface::Surface;
use super::{trunc, At};
use crate::io::ProfileError;
use std::collections::BTreeMap;

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Int,
    Real,
}

const MODIFIERS: [(&str, Kind); 24] = [
    ("scale_z_grid", Kind::Real),
    ("scale_slope", Kind::Real),
    ("scale_banking", Kind::Real),
    ("scale_length", Kind::Real),
    ("scale_width", Kind::Real),
    ("scale_curvature", Kind::Real),
    ("grid_nan_mode", Kind::Int),
    ("grid_nan_offset", Kind::Real),
    ("refline_rotcenter_x", Kind::Real),
    ("refline_rotcenter_y", Kind::Real),
    ("refline_offset_phi", Kind::Real),
    ("refline_offset_x", Kind::Real),
    ("refline_offset_y", Kind::Real),
    ("refline_offset_z", Kind::Real),
    ("refpoint_u_fraction", Kind::Real),
    ("refpoint_u_offset", Kind::Real),
    ("refpoint_u", Kind::Real),
    ("refpoint_v_fraction", Kind::Real),
    ("refpoint_v_offset", Kind::Real),
    ("refpoint_v", Kind::Real),
    ("refpoint_x", Kind::Real),
    ("refpoint_y", Kind::Real),
    ("refpoint_z", Kind::Real),
    ("refpoint_phi", Kind::Real),
];

/// The modifiers in force, by name, with where each was set (None: OpenCRG's defaults).
pub(super) struct Modifiers {
    set: BTreeMap<&'static str, (f64, Option<At>)>,
    /// What to name in an error about the defaults: the file without a $ROAD_CRG_MODS block.
    origin: Option<At>,
}

impl Modifiers {
    pub fn parse(mods: &Mods, data_at: &At) -> Result<Modifiers, ProfileError> {
        let mut set = BTreeMap::new();
        let list = match mods {
            Mods::Default => {
                set.insert("grid_nan_mode", (2.0, None));
                for k in ["refpoint_x", "refpoint_y", "refpoint_z", "refpoint_phi"] {
                    set.insert(k, (0.0, None));
                }
                let origin = At::new(&data_at.file, None);
                return Ok(Modifiers {
                    set,
                    origin: Some(origin),
                });
            }
            Mods::Block(list) => list,
        };
        for s in list {
            let Some(&(name, kind)) = MODIFIERS.iter().find(|(n, _)| *n == s.key) else {
                return Err(s.at.err(format!(
                    "unknown modifier {:?} (the OpenCRG C library would ignore it; kingpin refuses it rather than give other heights)",
                    trunc(&s.key)
                )));
            };
            let value = match kind {
                Kind::Int => int(s)? as f64,
                Kind::Real => real(s)?,
            };
            set.insert(name, (value, Some(s.at.clone())));
        }
        Ok(Modifiers { set, origin: None })
    }

    fn get(&self, name: &str) -> Option<f64> {
        self.set.get(name).map(|v| v.0)
    }

    fn is_set(&self, name: &str) -> bool {
        self.set.contains_key(name)
    }

    /// Where `name` was set, or the file whose default modifiers are meant.
    fn at(&self, name: &str) -> At {
        self.set
            .get(name)
            .and_then(|v| v.1.clone())
            .or_else(|| self.origin.clone())
            .unwrap_or_else(|| At::new("", None))
    }

    fn err(&self, name: &str, message: String) -> ProfileError {
        let prefix = if self.origin.is_some() {
            "OpenCRG's default modifiers (no $ROAD_CRG_MODS block): "
        } else {
            ""
        };
        self.at(name).err(format!("{prefix}{message}"))
    }

    /// The C library's `crgCheckMods`: the checks, and the defaults it completes.
    fn check(&mut self) -> Result<(), ProfileError> {
        for name in ["scale_length", "scale_width"] {
            if let Some(s) = self.get(name).filter(|&s| s <= 0.0) {
                return Err(self.err(name, format!("{} = {s}: must be > 0", name.to_uppercase())));
            }
        }
        if let Some(m) = self.get("grid_nan_mode").filter(|m| !(0.0..=2.0).contains(m)) {
            return Err(self.err("grid_nan_mode", format!("GRID_NAN_MODE = {m}: must be 0 (keep NaN), 1 (set to GRID_NAN_OFFSET) or 2 (keep the last value)")));
        }
        if self.is_set("grid_nan_offset") {
            match self.get("grid_nan_mode").map(|m| m == 0.0) {
                None => self.complete("grid_nan_mode", 2.0),
                Some(true) => {
                    return Err(self.err(
                        "grid_nan_offset",
                        "GRID_NAN_OFFSET with GRID_NAN_MODE = 0 (NaNs kept) contradict each other".into(),
                    ))
                }
                Some(false) => {}
            }
        }
        let by_offset = [
            "refline_offset_phi",
            "refline_offset_x",
            "refline_offset_y",
            "refline_offset_z",
        ];
        let by_point = [
            "refpoint_u_fraction",
            "refpoint_u",
            "refpoint_v_fraction",
            "refpoint_v",
            "refpoint_x",
            "refpoint_y",
            "refpoint_z",
            "refpoint_phi",
        ];
        let (off, point) = (
            by_offset.iter().any(|k| self.is_set(k)),
            by_point.iter().any(|k| self.is_set(k)),
        );
        if off && point {
            let k = by_offset.iter().find(|k| self.is_set(k)).unwrap();
            return Err(self.err(
                k,
                "REFLINE_OFFSET_* and REFPOINT_* both re-position the road: give one".into(),
            ));
        }
        if point {
            for (a, b) in [
                ("refpoint_u_fraction", "refpoint_u"),
                ("refpoint_v_fraction", "refpoint_v"),
            ] {
                if self.is_set(a) && self.is_set(b) {
                    return Err(self.err(
                        b,
                        format!("{} and {}: give one", a.to_uppercase(), b.to_uppercase()),
                    ));
                }
            }
            if !self.is_set("refpoint_u") {
                self.complete("refpoint_u_fraction", 0.0);
            }
            // C API 2.0.1 (pycrg) and the MATLAB reader: absolute v = 0 (C API 1.2: fraction 0).
            if !self.is_set("refpoint_v_fraction") {
                self.complete("refpoint_v", 0.0);
            }
        }
        Ok(())
    }

    fn complete(&mut self, name: &'static str, value: f64) {
        let at = self.set.values().find_map(|v| v.1.clone());
        self.set.entry(name).or_insert((value, at));
    }

    /// Applies the modifiers in the C library's order: scalings, NaNs, the reference line's z,
    /// then the re-positioning in z.
    pub fn apply(mut self, s: &mut Surface, opts: &Options) -> Result<(), ProfileError> {
        self.check()?;
        if let Some(f) = self.get("scale_z_grid") {
            s.z.iter_mut().flatten().for_each(|z| *z *= f);
            s.mean *= f;
        }
        if let Some(f) = self.get("scale_slope") {
            s.slope.iter_mut().flatten().for_each(|x| *x *= f);
            s.slope_start *= f;
            s.z_end_set = false;
        }
        if let Some(f) = self.get("scale_banking") {
            s.bank.iter_mut().flatten().for_each(|x| *x *= f);
            s.bank_start *= f;
        }
        if let Some(f) = self.get("scale_length") {
            s.u_last = s.u0 + f * (s.u_last - s.u0);
            s.du *= f;
            s.z_end_set = false;
        }
        if let Some(f) = self.get("scale_width") {
            s.v.iter_mut().for_each(|v| *v *= f);
            s.c_range = (s.c_range.0 * f, s.c_range.1 * f);
        }
        if let Some(mode) = self.get("grid_nan_mode") {
            let offset = if mode != 0.0 {
                self.get("grid_nan_offset").unwrap_or(0.0)
            } else {
                0.0
            };
            s.fill_nans(mode as i64, offset);
            s.nan_mode = Some(mode as i64);
        }
        s.prepare_refz();
        let dz = self.z_shift(s, opts)?;
        s.shift_z(dz);
        Ok(())
    }

    /// The z of the re-positioning: REFPOINT_Z minus z at the reference point, or
    /// REFLINE_OFFSET_Z.
    fn z_shift(&self, s: &Surface, opts: &Options) -> Result<f64, ProfileError> {
        if !["refpoint_u_fraction", "refpoint_u"]
            .iter()
            .any(|k| self.is_set(k))
        {
            return Ok(self.get("refline_offset_z").unwrap_or(0.0));
        }
        let u = match self.get("refpoint_u") {
            Some(u) => u,
            None => {
                s.u0 + self.get("refpoint_u_fraction").unwrap_or(0.0) * (s.u_last - s.u0)
                    + self.get("refpoint_u_offset").unwrap_or(0.0)
            }
        };
        let (c0, c1) = s.c_range;
        let (p0, p1) = (s.v[0], s.v[s.v.len() - 1]);
        let v = match self.get("refpoint_v") {
            Some(v) => v,
            None if (c0, c1) != (p0, p1) => {
                return Err(self.err("refpoint_v_fraction", format!("REFPOINT_V_FRACTION: the OpenCRG C library takes it of [{c0}, {c1}] m (long_section_v_right/left, 0 where missing), not of the long sections' [{p0}, {p1}] m; set long_section_v_right and long_section_v_left")));
            }
            None => {
                c0 + self.get("refpoint_v_fraction").unwrap_or(0.0) * (c1 - c0)
                    + self.get("refpoint_v_offset").unwrap_or(0.0)
            }
        };
        let key = if self.is_set("refpoint_u") {
            "refpoint_u"
        } else {
            "refpoint_u_fraction"
        };
        let (outside_u, outside_v) = s.borders(u, v);
        for (outside, (mode, at), name) in [(outside_u, &opts.mode_u, "U"), (outside_v, &opts.mode_v, "V")] {
            if outside && *mode != 2 {
                let option = at.as_ref().map_or(String::new(), |a| {
                    format!(" ({}:{})", a.file, a.line.unwrap_or(0))
                });
                return Err(self.err(key, format!("the reference point (u = {u} m, v = {v} m) lies beyond the road, where BORDER_MODE_{name} = {mode}{option} applies: kingpin extends the road only by its last value (BORDER_MODE_{name} = 2)")));
            }
        }
        s.guard(v, opts)
            .map_err(|m| self.err(key, format!("the reference point at {m}")))?;
        let z = s.z_at(u, v, opts);
        if !z.is_finite() {
            return Err(self.err(key, format!("the reference point (u = {u} m, v = {v} m) falls on a NaN of the grid, so every height would be NaN (the OpenCRG C library gives NaN)")));
        }
        Ok(self.get("refpoint_z").unwrap_or(0.0) - z)
    }
}

/// The options that change z(u, v), with the line that set each (None: the default).
pub(super) struct Options {
    pub mode_u: (i64, Option<At>),
    pub mode_v: (i64, Option<At>),
    pub offset_u: (f64, Option<At>),
    pub offset_v: (f64, Option<At>),
    pub smooth_begin: Option<(f64, At)>,
    pub smooth_end: Option<(f64, At)>,
}

impl Options {
    pub fn parse(opts: &[Setting]) -> Result<Options, ProfileError> {
        let mut o = Options {
            mode_u: (2, None),
            mode_v: (2, None),
            offset_u: (0.0, None),
            offset_v: (0.0, None),
            smooth_begin: None,
            smooth_end: None,
        };
        for s in opts {
            let at = Some(s.at.clone());
            match s.key.as_str() {
                "border_mode_u" => o.mode_u = (border_mode(s)?, at),
                "border_mode_v" => o.mode_v = (border_mode(s)?, at),
                "border_offset_u" => o.offset_u = (real(s)?, at),
                "border_offset_v" => o.offset_v = (real(s)?, at),
                "border_smooth_ubeg" => o.smooth_begin = Some((zone(s)?, s.at.clone())),
                "border_smooth_uend" => o.smooth_end = Some((zone(s)?, s.at.clone())),
                "refline_continuation" => match int(s)? {
                    0 => {}
                    1 => return Err(s.at.err(
                        "REFLINE_CONTINUATION = 1 (close the track): kingpin reads the road as open; set 0",
                    )),
                    n => return Err(s.at.err(format!("REFLINE_CONTINUATION = {n}: must be 0 or 1"))),
                },
                // The search for u, v from x, y, messages and checks: no effect on z(u, v).
                _ => {}
            }
        }
        Ok(o)
    }
}

fn border_mode(s: &Setting) -> Result<i64, ProfileError> {
    let m = int(s)?;
    if !(0..=4).contains(&m) {
        return Err(s.at.err(format!(
            "{} = {m}: must be 0 (none), 1 (zero), 2 (keep last), 3 (repeat) or 4 (reflect)",
            s.key.to_uppercase()
        )));
    }
    Ok(m)
}

fn zone(s: &Setting) -> Result<f64, ProfileError> {
    let z = real(s)?;
    if z <= 0.0 {
        return Err(s.at.err(format!(
            "{} = {z}: the smoothing zone must be > 0 m",
            s.key.to_uppercase()
        )));
    }
    Ok(z)
}

/// An integer setting: a number with an integer value, or else the leading integer as the C
/// library's `atoi` reads it (ASAM's handmade_platform.crg has `2.000000000+e00`).
fn int(s: &Setting) -> Result<i64, ProfileError> {
    if let Ok(x) = s.value.parse::<f64>() {
        if x.fract() == 0.0 && x.abs() < 1e9 {
            return Ok(x as i64);
        }
        return Err(s
            .at
            .err(format!("{} = {}: must be an integer", s.key, trunc(&s.value))));
    }
    let digits = s.value.strip_prefix(['+', '-']).unwrap_or(&s.value);
    let n: String = digits
        .chars()
        .take_while(|c| c.is_ascii_digit())
        .take(9)
        .collect();
    match n.parse::<i64>() {
        Ok(n) if s.value.starts_with('-') => Ok(-n),
        Ok(n) => Ok(n),
        Err(_) => Err(s
            .at
            .err(format!("{} = {:?} is not a number", s.key, trunc(&s.value)))),
    }
}
