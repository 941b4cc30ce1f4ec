//! Step 4: the road surface (elevation grid, the reference line's slope and banking) and its
//! evaluation z(u, v), as the C library's `crgEvaluv2z` computes it: the grid interpolated
//! bilinearly, plus the reference line's z, plus banking·v, plus the border offsets outside the
//! road (only the "keep last" border mode, the default, is honoured there), smoothed toward the
//! reference line near the ends where the options say so.

use super::channels::{Channels, Lateral};
use super::data::Records;
use super::load::Keywords;
use super::mods::Options;
use super::{At, Track};
use crate::io::ProfileError;
use crate::road::profile::{LongitudinalProfile, MAX_ABS, MIN_SAMPLES};

/// The cross sections: u_i = u0 + i·du.
pub(super) struct UGrid {
    u0: f64,
    du: f64,
}

impl UGrid {
    /// `reference_line_start_u` (default 0, as the specification and the C library have it)
    /// and `reference_line_increment` (required by the specification).
    pub fn new(road: &Keywords, data_at: &At) -> Result<UGrid, ProfileError> {
        let (u0, u0_at) = road
            .get("reference_line_start_u")?
            .unwrap_or((0.0, At::new(&data_at.file, None)));
        let Some((du, du_at)) = road.get("reference_line_increment")? else {
            return Err(At::new(&data_at.file, None).err(
                "reference_line_increment is missing in $ROAD_CRG: the specification requires it (the spacing of the cross sections)",
            ));
        };
        if !(du > 0.0 && du <= MAX_ABS) {
            return Err(du_at.err(format!("reference_line_increment = {du}: must be > 0")));
        }
        if u0.abs() > MAX_ABS {
            return Err(u0_at.err(format!(
                "reference_line_start_u = {u0}: |u| must be <= {MAX_ABS:e} m"
            )));
        }
        Ok(UGrid { u0, du })
    }

    /// The number of records that `reference_line_end_u` gives (rounded as the C library
    /// does), if the file sets it.
    pub fn records(&self, road: &Keywords) -> Result<Option<(usize, At)>, ProfileError> {
        let Some((end, at)) = road.get("reference_line_end_u")? else {
            return Ok(None);
        };
        let n = (end - self.u0) / self.du + 0.5;
        if !(0.5..1e12).contains(&n) {
            return Err(at.err(format!(
                "reference_line_end_u = {end}: gives no number of records from reference_line_start_u = {} every {} m",
                self.u0, self.du
            )));
        }
        Ok(Some((n as usize + 1, at)))
    }
}

pub(super) struct Surface {
    file: String,
    /// The first line of each record (text data), for errors.
    lines: Vec<usize>,
    pub u0: f64,
    pub du: f64,
    /// The last u of the road, as the C library keeps it.
    pub u_last: f64,
    /// Long section positions [m], increasing; the C library's range (see `Lateral`).
    pub v: Vec<f64>,
    pub c_range: (f64, f64),
    /// z[j][i]: long section j at cross section i (NaN where the file has none).
    pub z: Vec<Vec<f64>>,
    /// Added to the grid (the C library's channel mean: a z shift lands here when the
    /// reference line has no z of its own).
    pub mean: f64,
    pub slope: Option<Vec<f64>>,
    pub slope_start: f64,
    pub bank: Option<Vec<f64>>,
    pub bank_start: f64,
    has_bank: bool,
    /// The reference line's z at its start and end (`reference_line_start_z`, `_end_z`) and
    /// whether the header sets them (the end only counts while no modifier scales u or slope).
    pub z_start: f64,
    pub z_start_set: bool,
    pub z_end: f64,
    pub z_end_set: bool,
    /// The reference line's z at each cross section, where a slope defines it.
    pub refz: Option<Vec<f64>>,
    /// GRID_NAN_MODE as applied (for the message about a NaN at the track).
    pub nan_mode: Option<i64>,
}

/// Where (u, v) lies: the cells and whether it is beyond the road in u, or in v as the C
/// library sees it.
struct Cell {
    iu: usize,
    fu: f64,
    j: usize,
    fv: f64,
    outside_u: bool,
    outside_v: bool,
}

impl Surface {
    pub fn new(
        road: &Keywords,
        ch: &Channels,
        lateral: Lateral,
        grid: UGrid,
        rec: Records,
        data_at: &At,
    ) -> Result<Surface, ProfileError> {
        let nu = rec.count;
        let file = data_at.file.clone();
        if nu < MIN_SAMPLES {
            return Err(At::new(&file, None).err(format!(
                "only {nu} records: a profile needs at least {MIN_SAMPLES}"
            )));
        }
        let lines: Vec<usize> = (0..nu).filter_map(|i| rec.line(i)).collect();
        let column = |c: usize| (0..nu).map(|i| rec.value(i, c)).collect::<Vec<f64>>();
        let value = |key: &str| road.get(key).map(|k| k.map(|k| k.0));
        let (bank_start, bank_end) = (value("reference_line_start_b")?, value("reference_line_end_b")?);
        let z_end = value("reference_line_end_z")?;
        let z_start = value("reference_line_start_z")?;
        let s = Surface {
            u_last: grid.u0 + grid.du * (nu - 1) as f64,
            u0: grid.u0,
            du: grid.du,
            v: lateral.v,
            c_range: lateral.c_range,
            z: lateral.columns.iter().map(|&c| column(c)).collect(),
            mean: 0.0,
            slope: ch.slope.map(column),
            slope_start: value("reference_line_start_s")?.unwrap_or(0.0),
            bank: ch.bank.map(column),
            bank_start: bank_start.unwrap_or(0.0),
            has_bank: ch.bank.is_some() || bank_start.unwrap_or(0.0) != 0.0 || bank_end.unwrap_or(0.0) != 0.0,
            z_start: z_start.unwrap_or(0.0),
            z_start_set: z_start.is_some(),
            z_end: z_end.unwrap_or(0.0),
            z_end_set: z_end.is_some(),
            refz: None,
            nan_mode: None,
            file,
            lines,
        };
        s.check_values()?;
        Ok(s)
    }

    /// Values beyond ±1e9 m (garbage) are refused, and so is a NaN banking.
    fn check_values(&self) -> Result<(), ProfileError> {
        for (j, col) in self.z.iter().enumerate() {
            if let Some(i) = col.iter().position(|z| z.abs() > MAX_ABS) {
                return Err(self.at(i).err(format!(
                    "{}: long section {} (v = {} m) is {} (|z| must be <= {MAX_ABS:e} m)",
                    self.record(i),
                    j + 1,
                    self.v[j],
                    col[i]
                )));
            }
        }
        for (name, ch, first) in [("slope", &self.slope, 1), ("banking", &self.bank, 0)] {
            if let Some(i) = ch
                .iter()
                .flat_map(|c| c.iter().enumerate().skip(first))
                .find(|(_, x)| x.is_nan() || x.abs() > MAX_ABS)
                .map(|(i, _)| i)
            {
                return Err(self.at(i).err(format!(
                    "{}: the reference line {name} is {}",
                    self.record(i),
                    ch.as_ref().unwrap()[i]
                )));
            }
        }
        Ok(())
    }

    pub fn nu(&self) -> usize {
        self.z[0].len()
    }

    fn at(&self, record: usize) -> At {
        At::new(&self.file, self.lines.get(record).copied())
    }

    fn record(&self, i: usize) -> String {
        format!("record {} (u = {} m)", i + 1, self.u0 + i as f64 * self.du)
    }

    /// The reference line's z from the slope (the C library's `calcRefLineZ`): integrated
    /// forward from reference_line_start_z, or, with reference_line_end_z, backward from the
    /// end and blended with the forward integration (weight i/(n − 1) on the backward one).
    pub fn prepare_refz(&mut self) {
        let n = self.nu();
        if self.slope.is_none() && self.slope_start == 0.0 {
            self.refz = None;
            return;
        }
        let slope = |i: usize| self.slope.as_ref().map_or(self.slope_start, |s| s[i]);
        let mut r = vec![0.0; n];
        if self.z_end_set {
            r[n - 1] = self.z_end;
            for i in (1..n).rev() {
                r[i - 1] = r[i] - slope(i) * self.du;
            }
            r[0] = self.z_start;
            for i in 0..n - 2 {
                let f = i as f64 / (n - 1) as f64;
                r[i + 1] = (1.0 - f) * (r[i] + slope(i + 1) * self.du) + f * r[i + 1];
            }
        } else {
            r[0] = self.z_start;
            for i in 0..n - 1 {
                r[i + 1] = r[i] + slope(i + 1) * self.du;
            }
            self.z_end = r[n - 1];
        }
        self.refz = Some(r);
    }

    /// GRID_NAN_MODE 1 (set to `offset`) or 2 (keep the last valid value of the cross section,
    /// first from the right, then from the left for the NaNs left at the right edge), exactly
    /// as the C library's `crgLoaderHandleNaNs`: with mode 2 the offset is added once, to the
    /// first value filled, and its flag is reset only before the second pass of a cross section.
    pub fn fill_nans(&mut self, mode: i64, offset: f64) {
        let nv = self.v.len();
        let mut applied = false;
        for i in 0..self.nu() {
            for v in 1..nv {
                if self.z[v][i].is_nan() {
                    self.fill(v, v - 1, i, mode, offset, &mut applied);
                }
            }
            applied = false;
            for v in (1..nv).rev() {
                if self.z[v - 1][i].is_nan() && !self.z[v][i].is_nan() {
                    self.fill(v - 1, v, i, mode, offset, &mut applied);
                }
            }
        }
    }

    fn fill(&mut self, to: usize, from: usize, i: usize, mode: i64, offset: f64, applied: &mut bool) {
        match mode {
            1 => self.z[to][i] = offset,
            2 => {
                self.z[to][i] = self.z[from][i];
                if !self.z[to][i].is_nan() && !*applied {
                    self.z[to][i] += offset;
                    *applied = true;
                }
            }
            _ => {}
        }
    }

    /// Adds `dz` where the C library's re-positioning puts it: to the reference line's z if
    /// it has one, else to reference_line_start_z if the file sets it, else to the grid.
    pub fn shift_z(&mut self, dz: f64) {
        if let Some(r) = self.refz.as_mut() {
            r.iter_mut().for_each(|z| *z += dz);
            self.z_start += dz;
            self.z_end += dz;
        } else if self.z_start_set {
            self.z_start += dz;
            self.z_end += dz;
        } else {
            self.mean += dz;
        }
    }

    fn cell(&self, u: f64, v: f64) -> Cell {
        let (iu, fu) = self.u_cell(u);
        let n = self.v.len();
        let j = self.v.partition_point(|&x| x <= v).clamp(1, n - 1) - 1;
        let fv = ((v - self.v[j]) / (self.v[j + 1] - self.v[j])).clamp(0.0, 1.0);
        Cell {
            iu,
            fu,
            j,
            fv,
            outside_u: u < self.u0 || u > self.u_last,
            outside_v: v < self.c_range.0 || v > self.c_range.1,
        }
    }

    fn u_cell(&self, u: f64) -> (usize, f64) {
        let f = (u - self.u0) / self.du;
        if f.is_nan() || f <= 0.0 {
            return (0, 0.0);
        }
        let i = f as usize;
        if i >= self.nu() - 1 {
            (self.nu() - 2, 1.0)
        } else {
            (i, f - i as f64)
        }
    }

    /// Whether (u, v) lies beyond the road in u, and in v as the C library sees it.
    pub fn borders(&self, u: f64, v: f64) -> (bool, bool) {
        let c = self.cell(u, v);
        (c.outside_u, c.outside_v)
    }

    /// z(u, v) (for a point of the modifiers; `borders` says whether the options' border modes
    /// apply there).
    pub fn z_at(&self, u: f64, v: f64, opts: &Options) -> f64 {
        self.z_in(&self.cell(u, v), u, v, opts)
    }

    /// z at cross section i (the last one as the end of the last cell, as the C library has it).
    fn z_on_grid(&self, i: usize, v: f64, opts: &Options) -> f64 {
        let u = self.u0 + i as f64 * self.du;
        let mut c = self.cell(u, v);
        (c.iu, c.fu, c.outside_u) = if i + 1 < self.nu() {
            (i, 0.0, false)
        } else {
            (i - 1, 1.0, false)
        };
        self.z_in(&c, u, v, opts)
    }

    fn z_in(&self, c: &Cell, u: f64, v: f64, opts: &Options) -> f64 {
        let (a, b) = (&self.z[c.j], &self.z[c.j + 1]);
        let (iu, fu, fv) = (c.iu, c.fu, c.fv);
        // Bilinear, in the C library's form (a NaN of any corner gives NaN).
        let z00 = a[iu];
        let z10 = a[iu + 1] - z00;
        let z11 = b[iu + 1] - (z10 + b[iu]);
        let z01 = b[iu] - z00;
        let mut z = (z11 * fv + z10) * fu + z01 * fv + z00 + self.mean;
        let along = |x: &[f64]| x[iu] + fu * (x[iu + 1] - x[iu]);
        z += self.refz.as_deref().map_or(self.z_start, along);
        if self.has_bank {
            let bank = self.bank.as_deref().map_or(self.bank_start, along);
            let (c0, c1) = self.c_range;
            z += bank
                * if v < c0 {
                    c0
                } else if v > c1 {
                    c1
                } else {
                    v
                };
        }
        if c.outside_u || c.outside_v {
            z += if c.outside_u { opts.offset_u.0 } else { 0.0 }
                + if c.outside_v { opts.offset_v.0 } else { 0.0 };
        }
        match self.smoothing(u, c.outside_u, opts) {
            Some((base, scale)) => base + (z - base) * scale,
            None => z,
        }
    }

    /// BORDER_SMOOTH_UBEG / _UEND: (the reference line's z at that end, the scale) where u lies
    /// in the zone.
    fn smoothing(&self, u: f64, outside_u: bool, opts: &Options) -> Option<(f64, f64)> {
        let mut end = if outside_u && u > self.u_last { 2 } else { 1 };
        let mut scale = None;
        if let Some((zone, _)) = opts.smooth_begin {
            if u - self.u0 <= zone {
                scale = Some(if u < self.u0 { 0.0 } else { (u - self.u0) / zone });
                end = 1;
            }
        }
        if let Some((zone, _)) = opts.smooth_end {
            if self.u_last - u <= zone {
                scale = Some(if u > self.u_last {
                    0.0
                } else {
                    (self.u_last - u) / zone
                });
                end = 2;
            }
        }
        let base = match (&self.refz, end) {
            (Some(r), 1) => r[0],
            (Some(r), _) => r[r.len() - 1],
            (None, 1) => self.z_start,
            (None, _) => self.z_end,
        };
        scale.map(|s| (base, s))
    }

    /// Refuses a v where the C library's own v range (`c_range`) and the long sections'
    /// positions disagree in a way that changes z: the C library would clip the banking, add
    /// BORDER_OFFSET_V or apply BORDER_MODE_V inside the road.
    pub fn guard(&self, v: f64, opts: &Options) -> Result<(), String> {
        let (p0, p1) = (self.v[0], self.v[self.v.len() - 1]);
        let (c0, c1) = self.c_range;
        let clip_c = if v < c0 {
            c0
        } else if v > c1 {
            c1
        } else {
            v
        };
        let differs = (v >= p0 && v <= p1) != (v >= c0 && v <= c1) || clip_c != v.clamp(p0, p1);
        let effect = if self.has_bank {
            "clips the banking term there"
        } else if opts.offset_v.0 != 0.0 {
            "adds BORDER_OFFSET_V there"
        } else if opts.mode_v.0 != 2 {
            "applies BORDER_MODE_V there"
        } else {
            return Ok(());
        };
        if differs {
            return Err(format!(
                "v = {v} m: the OpenCRG C library takes the road's v range as [{c0}, {c1}] m (long_section_v_right/left, 0 where missing), not the long sections' [{p0}, {p1}] m, and {effect}; set long_section_v_right = {p0} and long_section_v_left = {p1}"
            ));
        }
        Ok(())
    }

    /// The profile at the track: z at every cross section (the mean of the two wheel tracks
    /// for a width).
    pub fn profile(&self, track: Track, opts: &Options) -> Result<LongitudinalProfile, ProfileError> {
        let whole = At::new(&self.file, None);
        let (flag, tracks) = match track {
            Track::Offset(v) => ("--track-offset", vec![v]),
            Track::Width(w) => ("--track-width", vec![-w / 2.0, w / 2.0]),
        };
        let (p0, p1) = (self.v[0], self.v[self.v.len() - 1]);
        for &v in &tracks {
            if !(v >= p0 && v <= p1) {
                return Err(whole.err(format!(
                    "{flag}: v = {v} m lies outside the road's long sections [{p0}, {p1}] m"
                )));
            }
            self.guard(v, opts)
                .map_err(|m| whole.err(format!("{flag}: {m}")))?;
        }
        let mut z = Vec::with_capacity(self.nu());
        for i in 0..self.nu() {
            let sum: f64 = tracks.iter().map(|&v| self.z_on_grid(i, v, opts)).sum();
            let zi = sum / tracks.len() as f64;
            if !zi.is_finite() || zi.abs() > MAX_ABS {
                return Err(self.nan_error(i, &tracks, zi));
            }
            z.push(zi);
        }
        Ok(LongitudinalProfile {
            x0: self.u0,
            dx: self.du,
            z,
        })
    }

    /// Names the grid value that makes z at cross section i NaN.
    fn nan_error(&self, i: usize, tracks: &[f64], zi: f64) -> ProfileError {
        let cells = if i + 1 < self.nu() { [i, i + 1] } else { [i - 1, i] };
        let nan = tracks.iter().find_map(|&v| {
            let j = self.cell(0.0, v).j;
            cells
                .iter()
                .flat_map(|&r| [(r, j), (r, j + 1)])
                .find(|&(r, j)| self.z[j][r].is_nan())
        });
        let Some((r, j)) = nan else {
            return self.at(i).err(format!(
                "{}: the elevation at the track is {zi} (|z| must be <= {MAX_ABS:e} m)",
                self.record(i)
            ));
        };
        let hint = match self.nan_mode {
            None | Some(0) => "the file's $ROAD_CRG_MODS block leaves NaNs as they are (GRID_NAN_MODE = 2, OpenCRG's default, fills them from the neighbouring long section)",
            _ => "no valid value in that cross section to fill it from",
        };
        self.at(r).err(format!(
            "{}: long section {} (v = {} m) is NaN next to the track; {hint}",
            self.record(r),
            j + 1,
            self.v[j]
        ))
    }
}
