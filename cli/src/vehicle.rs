//! Vehicle files: the model's parameter set as TOML, one key per paper symbol with exactly the
//! FMU's parameter names.
//!
//! ```toml
//! base = "corrected"        # or "paper-as-printed": the keys not set here
//! m_T = 30000.0             # top level: masses, inertias, stiffnesses, dampings, lengths, v, g
//! [road]                    # the road and band keys
//! S_d0 = 1.6e-5             # S_d0, Omega_0, w, L_min, L_max, l_op, f_max
//! ```
//!
//! The reader is [`Vehicle::parse`]: every error carries the file's line and column and names
//! the key (unknown keys get the closest known key). [`Vehicle::to_toml`] writes every key in
//! Rust's shortest round-trip form, so its output loads back bit for bit.
#![allow(non_snake_case)]

use kingpin::model::nonlinear::{self as nonlin, NlKind, NlValue, Nonlinear};
use kingpin::model::params::Field;
use kingpin::model::{ParamError, Params, Preset};
use kingpin::prepared::PreparedModel;
use std::fmt;
use toml::de::{DeTable, DeValue};
use toml::Spanned;

/// The name of the table of the road and band keys.
pub const ROAD_TABLE: &str = "road";
/// The table of the nonlinear options (docs/nonlinear.md): tire_liftoff (a
/// Boolean), v_fr, gap_c_i, gap_r_i, k_bs_i, c_reb_i, F_fr_i.
pub const NONLINEAR_TABLE: &str = "nonlinear";

/// `Params` fields that live in the `[road]` table (with [`F_MAX`]); all others are top-level.
pub const ROAD_KEYS: [&str; 6] = ["S_d0", "Omega_0", "w", "L_min", "L_max", "l_op"];

/// The band's upper frequency: not part of [`Params`] but an FMU parameter and the default of
/// every `--f-max`.
pub const F_MAX: &str = "f_max";
pub const F_MAX_UNIT: &str = "Hz";
pub const F_MAX_DESCRIPTION: &str =
    "Upper end of the analysis band (sigma_F, spectra) and of the road generator's lines";
/// The FMU's and the CLI's default f_max [Hz].
pub const F_MAX_DEFAULT: f64 = 20.0;

/// A complete parameter set read from (or to be written as) a vehicle file.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// The preset that supplies every key the file does not set.
    pub base: Preset,
    pub params: Params,
    /// Upper end of the analysis band [Hz].
    pub f_max: f64,
    /// Qualified keys (`m_T`, `road.S_d0`) that the file set, in file order.
    pub set: Vec<String>,
    /// The nonlinear options (`[nonlinear]`); the default is the linear model.
    pub nonlinear: Nonlinear,
}

/// An error in a vehicle file: `file:line:column: message`.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleError {
    pub file: String,
    /// 1-based line and column; `None` when the error has no place in the file.
    pub position: Option<(usize, usize)>,
    pub message: String,
}

impl fmt::Display for VehicleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.position {
            Some((line, col)) => write!(f, "{}:{line}:{col}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for VehicleError {}

/// Where a key goes.
#[derive(Clone, Copy)]
enum Target {
    Param(&'static Field),
    FMax,
}

/// The name of a preset, as `--preset` and a vehicle file's `base` take it.
pub fn preset_name(p: Preset) -> &'static str {
    Preset::NAMES.iter().find(|(_, q)| *q == p).unwrap().0
}

fn is_road_key(name: &str) -> bool {
    ROAD_KEYS.contains(&name) || name == F_MAX
}

/// Top-level parameter keys, in the order of [`Params::FIELDS`].
pub fn top_fields() -> impl Iterator<Item = &'static Field> {
    Params::FIELDS.iter().filter(|f| !is_road_key(f.name))
}

/// The `[road]` parameter keys (without f_max), in the order of [`ROAD_KEYS`].
pub fn road_fields() -> impl Iterator<Item = &'static Field> {
    ROAD_KEYS
        .iter()
        .map(|k| Params::field(k).expect("ROAD_KEYS are Params fields"))
}

/// Every qualified key a file may hold.
pub fn known_keys() -> Vec<String> {
    let mut keys = vec!["base".to_string()];
    keys.extend(top_fields().map(|f| f.name.to_string()));
    keys.extend(road_fields().map(|f| format!("{ROAD_TABLE}.{}", f.name)));
    keys.push(format!("{ROAD_TABLE}.{F_MAX}"));
    keys.extend(Nonlinear::names().map(|n| format!("{NONLINEAR_TABLE}.{n}")));
    keys
}

fn top_target(name: &str) -> Option<Target> {
    top_fields().find(|f| f.name == name).map(Target::Param)
}

fn road_target(name: &str) -> Option<Target> {
    if name == F_MAX {
        return Some(Target::FMax);
    }
    road_fields().find(|f| f.name == name).map(Target::Param)
}

/// The known key closest to the unknown `qualified` key: the smallest edit distance once case
/// and underscores are ignored (`k14`, `M_T`), then the smallest plain edit distance (of the key
/// or of its name without the table), then the shorter key.
pub fn closest_key(qualified: &str) -> String {
    let norm = |s: &str| -> String {
        s.chars()
            .filter(|c| *c != '_')
            .map(|c| c.to_ascii_lowercase())
            .collect()
    };
    let short = qualified.rsplit('.').next().unwrap_or(qualified);
    known_keys()
        .into_iter()
        .min_by_key(|k| {
            let ks = k.rsplit('.').next().unwrap();
            (
                strsim::levenshtein(&norm(qualified), &norm(k))
                    .min(strsim::levenshtein(&norm(short), &norm(ks)) + 1),
                strsim::levenshtein(qualified, k).min(strsim::levenshtein(short, ks) + 1),
                k.len(),
            )
        })
        .unwrap()
}

/// 1-based line and column of byte `offset` of `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let mut off = offset;
    while !text.is_char_boundary(off) {
        off -= 1;
    }
    let before = &text[..off];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[line_start..].chars().count() + 1)
}

/// A vehicle file being read: the vehicle so far and the offsets of the values the file set
/// (the nonlinear options' apart, blamed after the others), for the validation errors.
struct Parsed {
    vehicle: Vehicle,
    places: Vec<(String, usize)>,
    nl_places: Vec<(String, usize)>,
}

impl Parsed {
    /// Sets the number `value` of the key `qualified` (a parameter or f_max).
    fn apply(
        &mut self,
        r: &Reader,
        target: Target,
        qualified: String,
        value: &Spanned<DeValue<'_>>,
    ) -> Result<(), VehicleError> {
        let x = r.number(&qualified, value)?;
        match target {
            Target::Param(f) => (f.set)(&mut self.vehicle.params, x),
            Target::FMax => self.vehicle.f_max = x,
        }
        self.places.push((qualified.clone(), value.span().start));
        self.vehicle.set.push(qualified);
        Ok(())
    }

    /// The `[road]` table: the road and band keys.
    fn road_table(&mut self, r: &Reader, value: &Spanned<DeValue<'_>>) -> Result<(), VehicleError> {
        let road = r.table(ROAD_TABLE, value)?;
        for (rk, rv) in road.iter() {
            let target = road_target(rk.get_ref()).ok_or_else(|| r.unknown(rk, Some(ROAD_TABLE)))?;
            self.apply(r, target, format!("{ROAD_TABLE}.{}", rk.get_ref()), rv)?;
        }
        Ok(())
    }

    /// The `[nonlinear]` table: the options of the table in `model/nonlinear.rs` (a switch is
    /// a boolean, the others numbers), each checked as it is set.
    fn nonlinear_table(&mut self, r: &Reader, value: &Spanned<DeValue<'_>>) -> Result<(), VehicleError> {
        let table = r.table(NONLINEAR_TABLE, value)?;
        for (nk, nv) in table.iter() {
            let key: &str = nk.get_ref();
            let qualified = format!("{NONLINEAR_TABLE}.{key}");
            let Some(field) = Nonlinear::field(key) else {
                return Err(r.unknown(nk, Some(NONLINEAR_TABLE)));
            };
            let at = Some(nv.span().start);
            let x = if field.kind == NlKind::Switch {
                match nv.get_ref() {
                    DeValue::Boolean(b) => *b as u8 as f64,
                    other => {
                        return Err(r.err(
                            at,
                            format!(
                                "{qualified} must be a boolean (true or false), not {}",
                                describe(other)
                            ),
                        ))
                    }
                }
            } else {
                r.number(&qualified, nv)?
            };
            self.vehicle
                .nonlinear
                .set(key, x)
                .map_err(|e| r.err(at, format!("{qualified}: {e}")))?;
            self.nl_places.push((qualified.clone(), nv.span().start));
            self.vehicle.set.push(qualified);
        }
        Ok(())
    }

    /// The vehicle, if it keeps the model's own rules (else the error at the place of the
    /// offending key).
    fn finish(mut self, r: &Reader) -> Result<Vehicle, VehicleError> {
        self.places.extend(self.nl_places);
        let place = |names: &[&str]| {
            self.places
                .iter()
                .find(|(q, _)| names.iter().any(|n| q.rsplit('.').next() == Some(*n)))
                .map(|(_, at)| *at)
        };
        if let Some((names, message)) = self.vehicle.rule_error() {
            return Err(r.err(place(&names), message));
        }
        Ok(self.vehicle)
    }
}

struct Reader<'a> {
    file: &'a str,
    text: &'a str,
}

impl Reader<'_> {
    /// The value of the table `name` of the file, a table.
    fn table<'v, 'de>(
        &self,
        name: &str,
        value: &'v Spanned<DeValue<'de>>,
    ) -> Result<&'v DeTable<'de>, VehicleError> {
        match value.get_ref() {
            DeValue::Table(t) => Ok(t),
            other => Err(self.err(
                Some(value.span().start),
                format!("{name} must be a table ([{name}]), not {}", describe(other)),
            )),
        }
    }

    /// The preset of the file's `base` key (default: corrected).
    fn base(&self, doc: &DeTable<'_>) -> Result<Preset, VehicleError> {
        let Some((_, v)) = doc.iter().find(|(k, _)| k.get_ref() == "base") else {
            return Ok(Preset::Corrected);
        };
        let at = Some(v.span().start);
        let names: Vec<&str> = Preset::NAMES.iter().map(|(n, _)| *n).collect();
        let name = v.get_ref().as_str().ok_or_else(|| {
            self.err(
                at,
                format!(
                    "base must be a string ({}), not {}",
                    names.join(" or "),
                    describe(v.get_ref())
                ),
            )
        })?;
        Preset::from_name(name).ok_or_else(|| {
            self.err(
                at,
                format!("base = {name:?} is not a preset ({})", names.join(", ")),
            )
        })
    }

    fn err(&self, offset: Option<usize>, message: String) -> VehicleError {
        VehicleError {
            file: self.file.to_string(),
            position: offset.map(|o| line_col(self.text, o)),
            message,
        }
    }

    fn unknown(&self, key: &Spanned<std::borrow::Cow<'_, str>>, table: Option<&str>) -> VehicleError {
        let name: &str = key.get_ref();
        let qualified = match table {
            Some(t) => format!("{t}.{name}"),
            None => name.to_string(),
        };
        let hint = match table {
            None if is_road_key(name) => {
                format!("{name} belongs in the [{ROAD_TABLE}] table ({ROAD_TABLE}.{name})")
            }
            Some(_) if top_target(name).is_some() || name == "base" => {
                format!("{name} is a top-level key, not one of [{ROAD_TABLE}]")
            }
            _ => format!("did you mean {}?", closest_key(&qualified)),
        };
        self.err(Some(key.span().start), format!("unknown key {qualified}: {hint}"))
    }

    /// The number of a parameter key: a TOML float, or an integer that f64 holds exactly.
    fn number(&self, key: &str, value: &Spanned<DeValue<'_>>) -> Result<f64, VehicleError> {
        let at = Some(value.span().start);
        match value.get_ref() {
            DeValue::Float(f) => f
                .as_str()
                .parse::<f64>()
                .map_err(|_| self.err(at, format!("{key}: {:?} is not a number", f.as_str()))),
            DeValue::Integer(i) => {
                const EXACT: i64 = 1 << 53;
                match i64::from_str_radix(i.as_str(), i.radix()) {
                    Ok(n) if (-EXACT..=EXACT).contains(&n) => Ok(n as f64),
                    _ => Err(self.err(
                        at,
                        format!(
                            "{key}: the integer {i} is not exactly representable as a 64-bit float; write it as a float"
                        ),
                    )),
                }
            }
            other => Err(self.err(
                at,
                format!(
                    "{key} must be a number (float or integer), not {}",
                    describe(other)
                ),
            )),
        }
    }
}

fn describe(v: &DeValue<'_>) -> &'static str {
    match v {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a float",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a date-time",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

impl Vehicle {
    /// A preset as a vehicle (nothing set by a file).
    pub fn from_preset(base: Preset) -> Vehicle {
        Vehicle {
            base,
            params: base.params(),
            f_max: F_MAX_DEFAULT,
            set: Vec::new(),
            nonlinear: Nonlinear::default(),
        }
    }

    /// The stability rule of the core (`kingpin::model::stability`: every pole of the model has
    /// Re < 0), whose message names the parameters changed from the base preset. Every command
    /// that computes a response checks it before it writes anything.
    pub fn check_stable(&self) -> Result<(), String> {
        let base = format!("the {} preset", preset_name(self.base));
        PreparedModel::new(&self.params)
            .and_then(|m| m.check_stable(Some((&self.base.params(), &base))))
            .map_err(|e| e.to_string())
    }

    /// Reads a vehicle file's text; `file` names it in the errors.
    pub fn parse(text: &str, file: &str) -> Result<Vehicle, VehicleError> {
        let r = Reader { file, text };
        let doc = DeTable::parse(text).map_err(|e| {
            r.err(
                Some(e.span().map_or(0, |s| s.start)),
                format!("TOML syntax error: {}", e.message().trim_end()),
            )
        })?;
        let doc = doc.get_ref();
        let mut p = Parsed {
            vehicle: Vehicle::from_preset(r.base(doc)?),
            places: Vec::new(),
            nl_places: Vec::new(),
        };
        for (key, value) in doc.iter() {
            match key.get_ref().as_ref() {
                "base" => {}
                ROAD_TABLE => p.road_table(&r, value)?,
                NONLINEAR_TABLE => p.nonlinear_table(&r, value)?,
                name => {
                    let target = top_target(name).ok_or_else(|| r.unknown(key, None))?;
                    p.apply(&r, target, name.to_string(), value)?;
                }
            }
        }
        p.finish(&r)
    }

    /// The first rule of the model that the set breaks (the parameters' ranges and geometry,
    /// the nonlinear options', f_max > 0): the names of the keys to blame and the message.
    fn rule_error(&self) -> Option<(Vec<&'static str>, String)> {
        if let Err(e) = self.params.validate() {
            let (names, key): (Vec<&str>, String) = match &e {
                ParamError::NotFinite { name, .. }
                | ParamError::NotPositive { name, .. }
                | ParamError::Negative { name, .. }
                | ParamError::NotBoolean { name, .. } => (vec![*name], qualify(name)),
                ParamError::SingularGeometry { definition, name, .. } => (
                    definition.split(" + ").collect(),
                    format!("{name} = {definition}"),
                ),
                ParamError::EmptyBand { .. } => (
                    vec!["L_min", "L_max"],
                    format!("{ROAD_TABLE}.L_min, {ROAD_TABLE}.L_max"),
                ),
                ParamError::UnknownParameter(n) => (vec![], n.clone()),
            };
            return Some((names, format!("{key}: {e}")));
        }
        if let Err(e) = self.nonlinear.validate() {
            let name = match &e {
                ParamError::NotFinite { name, .. }
                | ParamError::NotPositive { name, .. }
                | ParamError::Negative { name, .. } => *name,
                _ => "",
            };
            return Some((vec![name], format!("{NONLINEAR_TABLE}.{name}: {e}")));
        }
        if !(self.f_max.is_finite() && self.f_max > 0.0) {
            return Some((
                vec![F_MAX],
                format!(
                    "{ROAD_TABLE}.{F_MAX}: parameter f_max = {} must be a finite number > 0",
                    self.f_max
                ),
            ));
        }
        None
    }

    /// `base` with the FMU parameters `values` set, by the FMU's names (`m_S`, `S_d0`, `f_max`,
    /// `tire_liftoff` as 0 or 1, `gap_c_1`: no table prefix), checked by the rules of a vehicle
    /// file. An error names the parameter (an unknown one with the closest known name).
    pub fn with_parameters(base: Preset, values: &[(&str, f64)]) -> Result<Vehicle, String> {
        let mut v = Vehicle::from_preset(base);
        for &(name, x) in values {
            if name == F_MAX {
                v.f_max = x;
                v.set.push(qualify(name));
            } else if let Some(f) = Params::field(name) {
                (f.set)(&mut v.params, x);
                v.set.push(qualify(name));
            } else if Nonlinear::field(name).is_some() {
                v.nonlinear
                    .set(name, x)
                    .map_err(|e| format!("{NONLINEAR_TABLE}.{name}: {e}"))?;
                v.set.push(format!("{NONLINEAR_TABLE}.{name}"));
            } else {
                let closest = closest_key(name);
                let closest = closest.rsplit('.').next().unwrap_or(&closest);
                return Err(format!(
                    "unknown parameter {name}: did you mean {closest}? (the FMU's parameter names)"
                ));
            }
        }
        match v.rule_error() {
            Some((_, message)) => Err(message),
            None => Ok(v),
        }
    }

    /// Every parameter of the set by its FMU name, in vehicle-file order: the top-level keys,
    /// the road keys, f_max, then the nonlinear options (tire_liftoff as 0 or 1; an unset
    /// c_reb_i as c_i, the value the FMU reports).
    pub fn parameters(&self) -> Vec<(&'static str, f64)> {
        let mut out: Vec<(&'static str, f64)> = top_fields()
            .chain(road_fields())
            .map(|f| (f.name, (f.get)(&self.params)))
            .collect();
        out.push((F_MAX, self.f_max));
        for name in Nonlinear::names() {
            let x = self
                .nonlinear
                .get(name, &self.params)
                .expect("Nonlinear::names are known names");
            out.push((name, x));
        }
        out
    }

    /// The name of the base preset (`corrected`, `paper-as-printed`).
    pub fn base_name(&self) -> &'static str {
        preset_name(self.base)
    }

    /// The complete parameter set as a vehicle file: every key, its unit and meaning in a
    /// comment, numbers in Rust's shortest round-trip form (they load back bit for bit).
    pub fn to_toml(&self) -> String {
        let base = preset_name(self.base);
        let mut s = String::new();
        s.push_str(
            "# kingpin vehicle file: the tractor-semitrailer's complete parameter set, one key per\n\
             # paper symbol with the FMU's parameter names. Units are SI; each key's unit and meaning\n\
             # follow it. A file may set only some keys: the others come from `base`.\n\
             # Use it with `kingpin <command> --vehicle FILE`; `kingpin params --vehicle FILE --ssv\n\
             # OUT.ssv` writes it as an SSP 1.0 parameter set for the FMU.\n",
        );
        s.push_str(&format!(
            "# v and road.S_d0 are the FMU's operating point; the commands take them from --speed(s)\n\
             # and --road.\n\
             base = \"{base}\"  # preset under the keys: corrected or paper-as-printed\n\n"
        ));
        let line = |s: &mut String, name: &str, x: f64, unit: &str, desc: &str| {
            let kv = format!("{name} = {x:?}");
            s.push_str(&format!("{kv:<22}  # [{unit}] {desc}\n"));
        };
        for f in top_fields() {
            line(&mut s, f.name, (f.get)(&self.params), f.unit, f.description);
        }
        s.push_str(&format!(
            "\n[{ROAD_TABLE}]  # road roughness, eq. (63), and the analysis band\n"
        ));
        for f in road_fields() {
            line(&mut s, f.name, (f.get)(&self.params), f.unit, f.description);
        }
        line(&mut s, F_MAX, self.f_max, F_MAX_UNIT, F_MAX_DESCRIPTION);
        s.push_str(&self.nonlinear_toml());
        s
    }

    /// The `[nonlinear]` table with the options that differ from their defaults (none: the
    /// linear model, and no table).
    pub fn nonlinear_toml(&self) -> String {
        let nl = &self.nonlinear;
        let d = Nonlinear::default();
        let mut keys: Vec<(String, String)> = Vec::new();
        let toml_num = |x: f64| {
            if x == f64::INFINITY {
                "inf".to_string()
            } else {
                format!("{x:?}")
            }
        };
        for f in Nonlinear::FIELDS.iter().filter(|f| f.axle.is_none()) {
            let value = f.value(nl, &self.params);
            if value != f.value(&d, &self.params) {
                let text = match value {
                    NlValue::Bool(b) => b.to_string(),
                    NlValue::Real(x) => toml_num(x),
                };
                keys.push((f.name.into(), text));
            }
        }
        for i in 0..kingpin::model::NZETA {
            for (names, value, default) in [
                (&nonlin::GAP_C, nl.gap_c[i], d.gap_c[i]),
                (&nonlin::GAP_R, nl.gap_r[i], d.gap_r[i]),
                (&nonlin::K_BS, nl.k_bs[i], d.k_bs[i]),
                (&nonlin::F_FR, nl.F_fr[i], d.F_fr[i]),
            ] {
                if value != default {
                    keys.push((names[i].into(), toml_num(value)));
                }
            }
            if let Some(c) = nl.c_reb[i] {
                keys.push((nonlin::C_REB[i].into(), toml_num(c)));
            }
        }
        if keys.is_empty() {
            return String::new();
        }
        let mut s =
            format!("\n[{NONLINEAR_TABLE}]  # nonlinear options (docs/nonlinear.md); unset keys are off\n");
        for (k, v) in keys {
            let kv = format!("{k} = {v}");
            let f = Nonlinear::field(&k).expect("a nonlinear name");
            s.push_str(&format!("{kv:<22}  # [{}] {}\n", f.unit, f.description));
        }
        s
    }
}

/// `name` as a file key (`road.S_d0` for a road key).
pub fn qualify(name: &str) -> String {
    if is_road_key(name) {
        format!("{ROAD_TABLE}.{name}")
    } else {
        name.to_string()
    }
}

/// Reads a vehicle file from disk.
pub fn load(path: &std::path::Path) -> Result<Vehicle, VehicleError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| VehicleError {
        file: file.clone(),
        position: None,
        message: format!("cannot read the vehicle file: {e}"),
    })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let text = String::from_utf8_lossy(valid);
        VehicleError {
            file: file.clone(),
            position: Some(line_col(&text, text.len())),
            message: "the file is not UTF-8 text".into(),
        }
    })?;
    Vehicle::parse(&text, &file)
}
