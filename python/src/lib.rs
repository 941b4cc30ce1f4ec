//! The extension module `kingpin._kingpin`: the commands of the `kingpin` CLI as functions over
//! NumPy arrays, wrapped by the pure-Python package `kingpin` (python/kingpin/).
//!
//! Every command's flags are parsed by the CLI's own parser (`kingpin_cli::Cli`), from the
//! argument list that the Python wrapper builds from its keyword arguments, so the names,
//! defaults, checks and error messages are the CLI's; the computation is the CLI library's
//! typed functions on the core crate. Each call releases the GIL while it computes. Every error
//! is a `ValueError` with the CLI's one-line message, `kingpin <command>: <what>: <why>`.
#![allow(non_snake_case)]

use clap::Parser;
use kingpin::fatigue::rainflow::{Cycle, Rainflow, RainflowOptions, RangeMeanMatrix};
use kingpin::fatigue::SnOptions;
use kingpin::io::rpc3::{self, ChannelInfo, DataType, WriteOptions};
use kingpin::model::{Preset, NZETA};
use kingpin::road::profile::{LongitudinalProfile, ProfileBuilder};
use kingpin_cli::args::ModelArgs;
use kingpin_cli::commands;
use kingpin_cli::commands::extremes::ExtremesTable;
use kingpin_cli::messages::{clap_error_line, error_line};
use kingpin_cli::messages::{fatigue_error, realize_error};
use kingpin_cli::numbers::{bytes_text, count_text};
use kingpin_cli::output::MAX_BYTES;
use kingpin_cli::vehicle::{self, Vehicle as CliVehicle};
use kingpin_cli::{Cli, Command};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use std::path::{Path, PathBuf};

/// The placeholder of `--vehicle` when a `Vehicle` object is given: the CLI's parser then
/// applies its rules (`--preset` conflicts with it), and the object is used instead of a file.
const VEHICLE_OBJECT: &str = "<Vehicle>";

/// The placeholder of `-o FILE` of the commands that write a time history: the arrays are
/// returned instead.
const NO_FILE: &str = "<arrays>";

fn value_error(message: String) -> PyErr {
    PyValueError::new_err(message)
}

/// The CLI's parse of `kingpin <command> <argv...>`, or its one-line usage error.
fn parse(command: &str, argv: &[String]) -> Result<Command, String> {
    let mut args = vec!["kingpin".to_string(), command.to_string()];
    args.extend(argv.iter().cloned());
    match Cli::try_parse_from(&args) {
        Ok(cli) => Ok(cli.command),
        Err(e) if !e.use_stderr() => Err(format!("kingpin {command}: {}", e.to_string().trim_end())),
        Err(e) => Err(clap_error_line(&e, Some(command))),
    }
}

/// The parameter set of a command: the `Vehicle` object (checked by the stability rule, as the
/// CLI checks a vehicle file), else the CLI's --preset/--vehicle.
fn vehicle_for(command: &str, model: &ModelArgs, given: Option<CliVehicle>) -> Result<CliVehicle, String> {
    match given {
        Some(v) => {
            v.check_stable()?;
            Ok(v)
        }
        None => model.params_for(command),
    }
}

/// Refuses arrays of more than 1 GB without `force=True` (the CLI's limit on a file).
fn check_arrays(force: bool, rows: u64, channels: usize, set_by: &str) -> Result<(), String> {
    let bytes = rows.saturating_mul(channels as u64 * 8);
    if bytes <= MAX_BYTES || force {
        return Ok(());
    }
    Err(format!(
        "the arrays would be {} ({} rows of {channels} channels; set by {set_by}); more than {} needs force=True",
        bytes_text(bytes),
        count_text(rows),
        bytes_text(MAX_BYTES)
    ))
}

/// `n` zeros, or an error instead of an abort when the memory cannot be had.
fn zeros(n: u64, what: &str) -> Result<Vec<f64>, String> {
    let n = usize::try_from(n).map_err(|_| format!("{what}: {n} rows do not fit in memory"))?;
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| {
        format!(
            "{what}: cannot allocate {} for {n} rows",
            bytes_text(n as u64 * 8)
        )
    })?;
    v.resize(n, 0.0);
    Ok(v)
}

/// A one-line error of `command` (the CLI's `kingpin <command>: ...`).
fn command_error(command: &str) -> impl Fn(String) -> String + '_ {
    move |m| error_line(command, &m)
}

// ------------------------------------------------------------------------------------------
// Vehicle
// ------------------------------------------------------------------------------------------

/// A complete parameter set: a preset with the FMU's parameters set by name.
///
/// ``Vehicle(preset="corrected", **overrides)``: the keys are the FMU's parameter names (the
/// vehicle file's keys without their table: ``m_S``, ``k_14``, ``S_d0``, ``f_max``,
/// ``tire_liftoff``, ``gap_c_4``, ...), the values in SI units (m, s, kg, N; f_max in Hz),
/// checked by the rules of a vehicle file.
#[pyclass(name = "Vehicle", module = "kingpin", frozen, from_py_object)]
#[derive(Clone)]
pub struct PyVehicle {
    inner: CliVehicle,
}

fn preset_of(name: &str) -> Result<Preset, String> {
    Preset::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = Preset::NAMES.iter().map(|(n, _)| *n).collect();
        format!("unknown preset {name:?} ({})", names.join(", "))
    })
}

#[pymethods]
impl PyVehicle {
    #[new]
    #[pyo3(signature = (preset = "corrected", **overrides))]
    fn new(preset: &str, overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let base = preset_of(preset).map_err(|e| value_error(format!("preset: {e}")))?;
        let mut values: Vec<(String, f64)> = Vec::new();
        if let Some(d) = overrides {
            for (k, v) in d.iter() {
                let name: String = k.extract()?;
                let x: f64 = if let Ok(b) = v.cast::<pyo3::types::PyBool>() {
                    b.is_true() as u8 as f64
                } else {
                    v.extract().map_err(|_| {
                        value_error(format!(
                            "{name}: {} is not a number",
                            v.repr().map_or("the value".into(), |r| r.to_string())
                        ))
                    })?
                };
                values.push((name, x));
            }
        }
        let refs: Vec<(&str, f64)> = values.iter().map(|(k, x)| (k.as_str(), *x)).collect();
        CliVehicle::with_parameters(base, &refs)
            .map(|inner| PyVehicle { inner })
            .map_err(value_error)
    }

    /// Reads a vehicle file (TOML, as ``kingpin params`` writes and ``--vehicle`` reads).
    #[staticmethod]
    fn from_toml(path: PathBuf) -> PyResult<Self> {
        vehicle::load(&path)
            .map(|inner| PyVehicle { inner })
            .map_err(|e| value_error(e.to_string()))
    }

    /// Reads a vehicle file's text; ``name`` names it in the errors.
    #[staticmethod]
    #[pyo3(signature = (text, name = "<string>"))]
    fn from_toml_str(text: &str, name: &str) -> PyResult<Self> {
        CliVehicle::parse(text, name)
            .map(|inner| PyVehicle { inner })
            .map_err(|e| value_error(e.to_string()))
    }

    /// The complete set as a vehicle file (the text of ``kingpin params``): every key with its
    /// unit, numbers that load back bit for bit.
    fn to_toml(&self) -> String {
        self.inner.to_toml()
    }

    /// Every parameter by its FMU name: the vehicle keys, the road keys and f_max, then the
    /// ``[nonlinear]`` options (``tire_liftoff`` a bool; an unset ``c_reb_i`` is ``c_i``).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, x) in self.inner.parameters() {
            if name == "tire_liftoff" {
                d.set_item(name, x != 0.0)?;
            } else {
                d.set_item(name, x)?;
            }
        }
        Ok(d)
    }

    /// The preset under the parameters (``corrected`` or ``paper-as-printed``).
    #[getter]
    fn preset(&self) -> &'static str {
        self.inner.base_name()
    }

    /// The keys set over the preset, as a vehicle file names them (``m_S``, ``road.S_d0``,
    /// ``nonlinear.gap_c_4``), in the order they were set.
    #[getter]
    fn overrides(&self) -> Vec<String> {
        self.inner.set.clone()
    }

    /// Raises ValueError with the CLI's message when the set breaks the stability rule (every
    /// pole of the model has Re < 0), which every command that computes a response enforces.
    fn check_stable(&self) -> PyResult<()> {
        self.inner.check_stable().map_err(value_error)
    }

    /// Equal when the preset and every parameter are (bit for bit), however they were set.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        let Ok(other) = other.cast::<PyVehicle>() else {
            return false;
        };
        let (a, b) = (&self.inner, &other.get().inner);
        let bits = |v: &CliVehicle| -> Vec<u64> { v.parameters().iter().map(|(_, x)| x.to_bits()).collect() };
        a.base == b.base && bits(a) == bits(b) && a.nonlinear.c_reb == b.nonlinear.c_reb
    }

    fn __getitem__(&self, name: &str) -> PyResult<f64> {
        self.inner
            .parameters()
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, x)| x)
            .ok_or_else(|| pyo3::exceptions::PyKeyError::new_err(name.to_string()))
    }

    fn __repr__(&self) -> String {
        let set: Vec<String> = self
            .inner
            .parameters()
            .into_iter()
            .filter(|(n, _)| self.inner.set.iter().any(|k| k.rsplit('.').next() == Some(*n)))
            .map(|(n, x)| match n {
                "tire_liftoff" => format!(", {n}={}", if x != 0.0 { "True" } else { "False" }),
                _ => format!(", {n}={x:?}"),
            })
            .collect();
        format!("Vehicle(preset={:?}{})", self.inner.base_name(), set.concat())
    }

    /// Pickles as its vehicle file (which loads back bit for bit).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let py = slf.py();
        let ctor = py.get_type::<PyVehicle>().getattr("from_toml_str")?;
        Ok((ctor, (slf.get().inner.to_toml(),)))
    }
}

fn given_vehicle(v: Option<&Bound<'_, PyVehicle>>) -> Option<CliVehicle> {
    v.map(|v| v.get().inner.clone())
}

// ------------------------------------------------------------------------------------------
// Tables: analyze, fatigue, extremes
// ------------------------------------------------------------------------------------------

/// One column of a table: the road labels or numbers.
enum Column {
    Text(Vec<String>),
    Number(Vec<f64>),
    Integer(Vec<i64>),
}

/// A table: its columns in the order of the CLI's --csv header, and the warnings.
struct Table {
    columns: Vec<(String, Column)>,
    warnings: Vec<String>,
}

impl Table {
    fn into_py<'py>(self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let names = PyList::empty(py);
        let values = PyList::empty(py);
        for (name, c) in self.columns {
            names.append(name)?;
            match c {
                Column::Text(v) => values.append(v)?,
                Column::Number(v) => values.append(v.into_pyarray(py))?,
                Column::Integer(v) => values.append(v.into_pyarray(py))?,
            }
        }
        PyTuple::new(
            py,
            [
                names.into_any(),
                values.into_any(),
                self.warnings.into_pyobject(py)?.into_any(),
            ],
        )
    }
}

/// The columns of `header` (comma-separated) from rows, one getter per column after `road`.
fn numeric_columns<R>(
    header: &str,
    rows: &[R],
    road: impl Fn(&R) -> String,
    values: impl Fn(&R) -> Vec<f64>,
) -> Vec<(String, Column)> {
    let names: Vec<&str> = header.split(',').collect();
    let mut columns: Vec<(String, Column)> = vec![(
        names[0].to_string(),
        Column::Text(rows.iter().map(&road).collect()),
    )];
    let table: Vec<Vec<f64>> = rows.iter().map(values).collect();
    for (j, name) in names.iter().enumerate().skip(1) {
        columns.push((
            name.to_string(),
            Column::Number(table.iter().map(|r| r[j - 1]).collect()),
        ));
    }
    columns
}

fn analyze_table(argv: &[String], given: Option<CliVehicle>) -> Result<Table, String> {
    let Command::Analyze(o) = parse("analyze", argv)? else {
        unreachable!()
    };
    let err = command_error("analyze");
    let vehicle = vehicle_for("analyze", &o.model, given).map_err(&err)?;
    let mut warnings = Vec::new();
    let rows = commands::analyze::analyze_rows(&o, &vehicle, &mut |w| warnings.push(w)).map_err(&err)?;
    let columns = numeric_columns(
        commands::analyze::ANALYZE_HEADER,
        &rows,
        |(label, _)| label.clone(),
        |(_, r)| commands::analyze::analyze_values(r).to_vec(),
    );
    Ok(Table { columns, warnings })
}

fn fatigue_table(argv: &[String], given: Option<CliVehicle>) -> Result<Table, String> {
    let Command::Fatigue(o) = parse("fatigue", argv)? else {
        unreachable!()
    };
    let err = command_error("fatigue");
    let vehicle = vehicle_for("fatigue", &o.model, given).map_err(&err)?;
    let (opts, rows) = commands::fatigue::fatigue_rows(&o, &vehicle).map_err(&err)?;
    let header = kingpin::fatigue::spectral::FatigueRow::header(&opts);
    let columns = numeric_columns(
        &header,
        &rows,
        |r| r.road.clone(),
        kingpin::fatigue::spectral::FatigueRow::values,
    );
    Ok(Table {
        columns,
        warnings: Vec::new(),
    })
}

fn extremes_table(argv: &[String], given: Option<CliVehicle>) -> Result<Table, String> {
    let Command::Extremes(o) = parse("extremes", argv)? else {
        unreachable!()
    };
    let err = command_error("extremes");
    if !(o.duration.is_finite() && o.duration > 0.0) {
        return Err(err(format!(
            "--duration: {} is not a duration > 0 in s",
            o.duration
        )));
    }
    let vehicle = vehicle_for("extremes", &o.model, given).map_err(&err)?;
    let mut warnings = Vec::new();
    let table = commands::extremes::extremes_rows(&o, &vehicle, &mut |w| warnings.push(w)).map_err(&err)?;
    let columns = match table {
        ExtremesTable::Extremes(rows) => numeric_columns(
            commands::extremes::EXTREMES_HEADER,
            &rows,
            |r| r.road.clone(),
            |r| r.values().to_vec(),
        ),
        ExtremesTable::Liftoff(rows) => {
            let mut columns = numeric_columns(
                commands::extremes::LIFTOFF_HEADER,
                &rows,
                |r| r.road.clone(),
                |r| r.values().to_vec(),
            );
            columns[2].1 = Column::Integer(rows.iter().map(|r| r.axle as i64).collect());
            columns
        }
    };
    Ok(Table { columns, warnings })
}

fn frequencies_table(argv: &[String], given: Option<CliVehicle>) -> Result<Table, String> {
    let Command::Frequencies(o) = parse("frequencies", argv)? else {
        unreachable!()
    };
    let err = command_error("frequencies");
    // As the CLI: M and K alone, so the stability rule does not apply.
    let vehicle = match given {
        Some(v) => v,
        None => o.model.vehicle().map_err(&err)?,
    };
    let f = commands::frequencies::natural_frequencies(&vehicle).map_err(&err)?;
    let columns = vec![
        (
            "mode".to_string(),
            Column::Integer((1..=f.len() as i64).collect()),
        ),
        ("f_hz".to_string(), Column::Number(f)),
    ];
    Ok(Table {
        columns,
        warnings: Vec::new(),
    })
}

fn spectra_table(argv: &[String], given: Option<CliVehicle>) -> Result<Table, String> {
    let Command::Spectra(o) = parse("spectra", argv)? else {
        unreachable!()
    };
    let err = command_error("spectra");
    let vehicle = vehicle_for("spectra", &o.model, given).map_err(&err)?;
    let rows = commands::spectra::spectra_rows(&o, &vehicle).map_err(&err)?;
    let columns = commands::spectra::SPECTRA_HEADER
        .split(',')
        .enumerate()
        .map(|(j, name)| {
            (
                name.to_string(),
                Column::Number(rows.iter().map(|r| r[j]).collect()),
            )
        })
        .collect();
    Ok(Table {
        columns,
        warnings: Vec::new(),
    })
}

/// `kingpin frequencies` as a table: (column names, column values, warnings).
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None))]
fn frequencies<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<Bound<'py, PyTuple>> {
    let given = given_vehicle(vehicle);
    py.detach(|| frequencies_table(&argv, given))
        .map_err(value_error)?
        .into_py(py)
}

/// `kingpin spectra` as a table: (column names, column values, warnings).
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None))]
fn spectra<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<Bound<'py, PyTuple>> {
    let given = given_vehicle(vehicle);
    py.detach(|| spectra_table(&argv, given))
        .map_err(value_error)?
        .into_py(py)
}

/// `kingpin analyze` as a table: (column names, column values, warnings).
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None))]
fn analyze<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<Bound<'py, PyTuple>> {
    let given = given_vehicle(vehicle);
    py.detach(|| analyze_table(&argv, given))
        .map_err(value_error)?
        .into_py(py)
}

/// `kingpin fatigue` as a table: (column names, column values, warnings).
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None))]
fn fatigue<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<Bound<'py, PyTuple>> {
    let given = given_vehicle(vehicle);
    py.detach(|| fatigue_table(&argv, given))
        .map_err(value_error)?
        .into_py(py)
}

/// `kingpin extremes` as a table: (column names, column values, warnings).
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None))]
fn extremes<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<Bound<'py, PyTuple>> {
    let given = given_vehicle(vehicle);
    py.detach(|| extremes_table(&argv, given))
        .map_err(value_error)?
        .into_py(py)
}

// ------------------------------------------------------------------------------------------
// Mission: the segments' table and the one-row summary
// ------------------------------------------------------------------------------------------

/// A value of the summary of `kingpin mission --summary-csv` (an empty field is `None`).
enum SummaryValue {
    Number(Option<f64>),
    Integer(Option<usize>),
}

/// `kingpin mission`: the table of `--csv` (segment, road, v, vehicle, hours, DEL_dirlik,
/// damage_share, and the rainflow columns of `--time-domain`) and the row of `--summary-csv`
/// by the names of its header. `given` is the set of the segments without a vehicle file of
/// their own in place of --vehicle/--preset, named VEHICLE_OBJECT in the vehicle column.
fn mission_tables(
    argv: &[String],
    given: Option<CliVehicle>,
) -> Result<(Table, Vec<(String, SummaryValue)>), String> {
    use kingpin_cli::mission::{HEADER, SUMMARY_HEADER, TIME_DOMAIN_COLUMNS, TIME_DOMAIN_SUMMARY_COLUMNS};
    let Command::Mission(o) = parse("mission", argv)? else {
        unreachable!()
    };
    let err = command_error("mission");
    let given = given.map(|vehicle| kingpin_cli::mission::DefaultVehicle {
        name: VEHICLE_OBJECT.to_string(),
        vehicle,
    });
    let (m, r) = commands::mission::mission_result(&o, given).map_err(&err)?;
    let mut header = HEADER.to_string();
    if o.time_domain {
        header = format!("{header},{TIME_DOMAIN_COLUMNS}");
    }
    let segs = &r.segments;
    let number = |f: &dyn Fn(&kingpin_cli::mission::SegmentResult) -> f64| {
        Column::Number(segs.iter().map(f).collect())
    };
    // With --time-domain every segment has its rainflow result (the columns are asked only then).
    let rainflow = |f: &dyn Fn(&kingpin_cli::mission::RainflowResult) -> f64| {
        Column::Number(segs.iter().filter_map(|g| g.rainflow.as_ref().map(f)).collect())
    };
    let columns = header
        .split(',')
        .map(|name| {
            let c = match name {
                "segment" => Column::Integer((1..=segs.len() as i64).collect()),
                "road" => Column::Text(segs.iter().map(|g| g.label.clone()).collect()),
                "v" => number(&|g| g.v),
                "vehicle" => Column::Text(segs.iter().map(|g| g.vehicle.clone()).collect()),
                "hours" => number(&|g| g.hours),
                "DEL_dirlik" => number(&|g| g.del_dirlik),
                "damage_share" => number(&|g| g.damage_share),
                "DEL_rainflow" => rainflow(&|x| x.del),
                "damage_share_rainflow" => rainflow(&|x| x.damage_share),
                "rainflow_seconds" => rainflow(&|x| x.seconds),
                other => unreachable!("mission column {other}"),
            };
            (name.to_string(), c)
        })
        .collect();
    let mut names = SUMMARY_HEADER.to_string();
    if o.time_domain {
        names = format!("{names},{TIME_DOMAIN_SUMMARY_COLUMNS}");
    }
    let summary = names
        .split(',')
        .map(|name| {
            let v = match name {
                "life_km" => SummaryValue::Number(Some(m.life_km)),
                "DEL_life" => SummaryValue::Number(Some(r.del_life)),
                "rig_segment" => SummaryValue::Integer(r.rig.map(|(seg, _)| seg)),
                "rig_hours" => SummaryValue::Number(r.rig.map(|(_, h)| h)),
                "DEL_life_rainflow" => SummaryValue::Number(r.rainflow.map(|(del, _)| del)),
                "rig_hours_rainflow" => SummaryValue::Number(r.rainflow.and_then(|(_, h)| h)),
                other => unreachable!("mission summary column {other}"),
            };
            (name.to_string(), v)
        })
        .collect();
    Ok((
        Table {
            columns,
            warnings: Vec::new(),
        },
        summary,
    ))
}

/// `kingpin mission` as ((column names, column values, warnings), summary): the table of
/// `--csv` and the row of `--summary-csv` as {name: value}, None for an empty field.
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None))]
fn mission<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<(Bound<'py, PyTuple>, Bound<'py, PyDict>)> {
    let given = given_vehicle(vehicle);
    let (table, summary) = py.detach(|| mission_tables(&argv, given)).map_err(value_error)?;
    let d = PyDict::new(py);
    for (name, v) in summary {
        match v {
            SummaryValue::Number(x) => d.set_item(name, x)?,
            SummaryValue::Integer(n) => d.set_item(name, n)?,
        }
    }
    Ok((table.into_py(py)?, d))
}

// ------------------------------------------------------------------------------------------
// Time histories: realize, simulate, drive
// ------------------------------------------------------------------------------------------

/// Named channels of one length, with the step and extra numbers of the run.
struct Series {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
    dt: f64,
    /// Scalars of the run (F_stat, ...).
    scalars: Vec<(String, f64)>,
}

impl Series {
    fn new(names: &[&str], rows: u64, dt: f64, what: &str) -> Result<Series, String> {
        let columns = names
            .iter()
            .map(|_| zeros(rows, what))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Series {
            names: names.iter().map(|s| s.to_string()).collect(),
            columns,
            dt,
            scalars: Vec::new(),
        })
    }

    fn into_py<'py>(self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let data = PyDict::new(py);
        for (name, c) in self.names.into_iter().zip(self.columns) {
            data.set_item(name, c.into_pyarray(py))?;
        }
        let out = PyDict::new(py);
        out.set_item("data", data)?;
        out.set_item("dt", self.dt)?;
        for (k, x) in self.scalars {
            out.set_item(k, x)?;
        }
        Ok(out)
    }
}

/// The channel names t, zeta_1..zeta_6, F, F_total, and N_1..N_6 with `tires`.
fn time_history_names(tires: bool) -> Vec<&'static str> {
    let mut names = vec![
        "t", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "zeta_5", "zeta_6", "F", "F_total",
    ];
    if tires {
        names.extend(["N_1", "N_2", "N_3", "N_4", "N_5", "N_6"]);
    }
    names
}

fn realize_series(argv: &[String], given: Option<CliVehicle>) -> Result<Series, String> {
    let Command::Realize(o) = parse("realize", argv)? else {
        unreachable!()
    };
    let err = command_error("realize");
    let vehicle = vehicle_for("realize", &o.model, given).map_err(&err)?;
    let (params, opts) = commands::realize::realize_inputs(&o, &vehicle).map_err(&err)?;
    let (_, duration) = kingpin::io::drive_file::DriveFile::checked(&opts, o.duration, o.step.dt)
        .map_err(|e| err(realize_error(e)))?;
    let rows = kingpin::io::drive_file::DriveFile::row_count(duration, o.step.dt);
    let names = time_history_names(false);
    let set_by = match o.duration {
        Some(_) => format!("--duration {duration} s and --dt {} s", o.step.dt),
        None => format!("--dt {} s over one period 1/df = {duration} s", o.step.dt),
    };
    check_arrays(o.file.force, rows, names.len(), &set_by).map_err(&err)?;
    let file = kingpin::io::drive_rpc3::DriveRpc3::new(&params, &opts, o.duration, o.step.dt)
        .map_err(|e| err(realize_error(e)))?;
    let mut s = Series::new(&names, rows, o.step.dt, "realize").map_err(&err)?;
    for j in 0..rows {
        let row = file.row(j);
        let i = j as usize;
        s.columns[0][i] = j as f64 * o.step.dt;
        for (c, x) in row.iter().enumerate() {
            s.columns[c + 1][i] = *x;
        }
    }
    s.scalars.push(("F_stat".into(), file.F_stat));
    s.scalars.push(("df".into(), file.opts.df));
    Ok(s)
}

/// `kingpin simulate`'s runs: the nonlinear run's channels (with `arrays`) and both runs'
/// statistics.
fn simulate_series(
    argv: &[String],
    given: Option<CliVehicle>,
    arrays: bool,
) -> Result<(Option<Series>, kingpin_cli::commands::simulate::Run), String> {
    let Command::Simulate(o) = parse("simulate", argv)? else {
        unreachable!()
    };
    let err = command_error("simulate");
    let vehicle = vehicle_for("simulate", &o.model, given).map_err(&err)?;
    let names = time_history_names(true);
    let set_by = format!("--duration {} s and --dt {} s", o.duration, o.step.dt);
    let force = o.file.force;
    let mut run = kingpin_cli::commands::simulate::prepare(&o, &vehicle, &mut |rows| {
        if arrays {
            check_arrays(force, rows, names.len(), &set_by)
        } else {
            Ok(())
        }
    })
    .map_err(&err)?;
    let rows = run.rows();
    let mut s = if arrays {
        Some(Series::new(&names, rows, run.dt(), "simulate").map_err(&err)?)
    } else {
        None
    };
    for j in 0..rows {
        let r = run.step().map_err(&err)?;
        if let Some(s) = &mut s {
            let i = j as usize;
            s.columns[0][i] = j as f64 * o.step.dt;
            for k in 0..NZETA {
                s.columns[1 + k][i] = r.zeta[k];
                s.columns[9 + k][i] = r.N[k];
            }
            s.columns[7][i] = r.F;
            s.columns[8][i] = r.F_total;
        }
    }
    Ok((s, run))
}

fn run_summary<'py>(
    py: Python<'py>,
    s: &kingpin_cli::commands::simulate::RunSummary,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("sigma_F", s.sigma_F)?;
    d.set_item("F_total_min", s.F_total_min)?;
    d.set_item("F_total_max", s.F_total_max)?;
    d.set_item("F_total_negative_share", s.F_total_negative_share)?;
    for (i, x) in s.liftoff_share.iter().enumerate() {
        d.set_item(format!("liftoff_share_{}", i + 1), *x)?;
    }
    d.set_item("bump_stop_contacts", s.bump_stop_contacts)?;
    d.set_item("DEL_rainflow", s.DEL)?;
    Ok(d)
}

fn drive_series(argv: &[String], given: Option<CliVehicle>) -> Result<Series, String> {
    let Command::Drive(o) = parse("drive", argv)? else {
        unreachable!()
    };
    let err = command_error("drive");
    let vehicle = vehicle_for("drive", &o.model, given).map_err(&err)?;
    let names = time_history_names(false);
    let run = commands::drive::drive_run(&o, &vehicle, &mut |profile| {
        let rows = (profile.length() / o.speed / o.step.dt)
            .ceil()
            .min(u64::MAX as f64) as u64
            + 1;
        check_arrays(
            o.file.force,
            rows,
            names.len(),
            &format!(
                "the {} m of --profile at --speed {} m/s and --dt {} s",
                profile.length(),
                o.speed,
                o.step.dt
            ),
        )
    })
    .map_err(&err)?;
    let mut s = Series::new(&names, run.rows.len() as u64, run.dt, "drive").map_err(&err)?;
    for (i, row) in run.rows.iter().enumerate() {
        for (c, x) in row.iter().enumerate() {
            s.columns[c][i] = *x;
        }
    }
    s.scalars.push(("F_stat".into(), run.F_stat));
    Ok(s)
}

/// `kingpin realize` as arrays: {"data": {t, zeta_1..zeta_6, F, F_total}, "dt", "F_stat", "df"}.
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None))]
fn realize<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<Bound<'py, PyDict>> {
    let given = given_vehicle(vehicle);
    py.detach(|| realize_series(&argv, given))
        .map_err(value_error)?
        .into_py(py)
}

/// `kingpin simulate` as arrays: {"data": {t, zeta_1..zeta_6, F, F_total, N_1..N_6}, "dt",
/// "summary": {"linear": {...}, "nonlinear": {...}, "options": [...], "road": label}}.
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None, arrays = true))]
fn simulate<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
    arrays: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let given = given_vehicle(vehicle);
    let (series, run) = py
        .detach(|| simulate_series(&argv, given, arrays))
        .map_err(value_error)?;
    let out = match series {
        Some(s) => s.into_py(py)?,
        None => {
            let d = PyDict::new(py);
            d.set_item("data", PyDict::new(py))?;
            d.set_item("dt", run.dt())?;
            d
        }
    };
    let (lin, nl) = run.summary();
    let summary = PyDict::new(py);
    summary.set_item("road", run.label.clone())?;
    summary.set_item("options", run.active_options())?;
    summary.set_item("linear", run_summary(py, &lin)?)?;
    summary.set_item("nonlinear", run_summary(py, &nl)?)?;
    out.set_item("summary", summary)?;
    Ok(out)
}

/// `kingpin drive` as arrays: {"data": {t, zeta_1..zeta_6, F, F_total}, "dt", "F_stat"}.
#[pyfunction]
#[pyo3(signature = (argv, vehicle = None))]
fn drive<'py>(
    py: Python<'py>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<Bound<'py, PyDict>> {
    let given = given_vehicle(vehicle);
    py.detach(|| drive_series(&argv, given))
        .map_err(value_error)?
        .into_py(py)
}

// ------------------------------------------------------------------------------------------
// Signals: rainflow, damage, road_psd, profiles, RPC III
// ------------------------------------------------------------------------------------------

/// Two arrays (x and z of a profile).
type Pair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// Rainflow cycles as arrays (range, mean, count) and the totals.
type Cycles<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyDict>,
);

/// The S-N options of `kingpin rainflow` from its flags (`--k`, `--n-ref`, `--bins`).
fn rainflow_options(argv: &[String]) -> Result<RainflowOptions, String> {
    let mut args = vec![NO_FILE.to_string()];
    args.extend(argv.iter().cloned());
    let Command::Rainflow(o) = parse("rainflow", &args)? else {
        unreachable!()
    };
    let opts = RainflowOptions {
        sn: SnOptions {
            k: o.sn.k,
            n_ref: o.sn.n_ref,
        },
        bins: o.bins,
    };
    opts.validate()
        .map_err(|e| error_line("rainflow", &fatigue_error(e, None)))?;
    Ok(opts)
}

/// The count of `kingpin rainflow` on an in-memory signal: every cycle in counting order, or
/// with bins the B x B range-mean matrix over the signal's limits; and the totals.
fn count(
    x: &[f64],
    opts: &RainflowOptions,
) -> Result<(Vec<Cycle>, kingpin::fatigue::rainflow::RainflowSummary), String> {
    let err =
        |e: kingpin::fatigue::FatigueError| error_line("rainflow", &format!("x: {}", fatigue_error(e, None)));
    if x.is_empty() {
        return Err(error_line(
            "rainflow",
            "x: the signal is empty (no samples to count)",
        ));
    }
    match opts.bins {
        None => kingpin::fatigue::rainflow::count(x, opts.sn).map_err(err),
        Some(b) => {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for &v in x {
                lo = lo.min(v);
                hi = hi.max(v);
            }
            if let Some(i) = x.iter().position(|v| !v.is_finite()) {
                return Err(err(kingpin::fatigue::FatigueError::BadSample {
                    index: i as u64,
                    value: x[i],
                }));
            }
            let m = RangeMeanMatrix::for_signal(b, lo, hi).map_err(err)?;
            let mut rf = Rainflow::new(opts.sn, Some(m)).map_err(err)?;
            rf.push_slice(x, &mut |_| {}).map_err(err)?;
            let (s, m) = rf.finish(&mut |_| {});
            Ok((m.map(|m| m.rows()).unwrap_or_default(), s))
        }
    }
}

fn summary_dict<'py>(
    py: Python<'py>,
    s: &kingpin::fatigue::rainflow::RainflowSummary,
) -> PyResult<Bound<'py, PyDict>> {
    // The names of the CLI's `totals:` line, then the counts.
    let d = PyDict::new(py);
    d.set_item("sum_n_sk", s.sum_n_sk)?;
    d.set_item("del", s.del())?;
    d.set_item("cycles", s.cycles())?;
    d.set_item("max_range", s.max_range)?;
    d.set_item("max_residue", s.max_residue)?;
    d.set_item("full_cycles", s.full_cycles)?;
    d.set_item("half_cycles", s.half_cycles)?;
    d.set_item("samples", s.samples)?;
    d.set_item("turning_points", s.turning_points)?;
    d.set_item("k", s.sn.k)?;
    d.set_item("n_ref", s.sn.n_ref)?;
    Ok(d)
}

/// Rainflow cycles of `x` (ASTM E1049-85, the residue as half cycles): (range, mean, count,
/// totals).
#[pyfunction]
#[pyo3(signature = (x, argv))]
fn rainflow<'py>(py: Python<'py>, x: PyReadonlyArray1<'py, f64>, argv: Vec<String>) -> PyResult<Cycles<'py>> {
    let x = x
        .as_slice()
        .map(<[f64]>::to_vec)
        .unwrap_or_else(|_| x.as_array().to_vec());
    let (cycles, s) = py
        .detach(|| rainflow_options(&argv).and_then(|o| count(&x, &o)))
        .map_err(value_error)?;
    let range: Vec<f64> = cycles.iter().map(|c| c.range).collect();
    let mean: Vec<f64> = cycles.iter().map(|c| c.mean).collect();
    let n: Vec<f64> = cycles.iter().map(|c| c.count).collect();
    Ok((
        range.into_pyarray(py),
        mean.into_pyarray(py),
        n.into_pyarray(py),
        summary_dict(py, &s)?,
    ))
}

/// The totals of the rainflow count of `x` (the CLI's `totals:` line): Σ n ΔF^k, DEL, cycles.
#[pyfunction]
#[pyo3(signature = (x, argv, c = None))]
fn damage<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    argv: Vec<String>,
    c: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let x = x
        .as_slice()
        .map(<[f64]>::to_vec)
        .unwrap_or_else(|_| x.as_array().to_vec());
    let s = py
        .detach(|| {
            let mut o = rainflow_options(&argv)?;
            o.bins = None;
            let mut rf =
                Rainflow::new(o.sn, None).map_err(|e| error_line("rainflow", &fatigue_error(e, None)))?;
            if x.is_empty() {
                return Err(error_line(
                    "rainflow",
                    "x: the signal is empty (no samples to count)",
                ));
            }
            rf.push_slice(&x, &mut |_| {})
                .map_err(|e| error_line("rainflow", &format!("x: {}", fatigue_error(e, None))))?;
            Ok(rf.finish(&mut |_| {}).0)
        })
        .map_err(value_error)?;
    let d = summary_dict(py, &s)?;
    if let Some(c) = c {
        let damage = s
            .damage(c)
            .map_err(|e| value_error(error_line("rainflow", &fatigue_error(e, None))))?;
        d.set_item("damage", damage)?;
    }
    Ok(d)
}

/// A profile from arrays, with the checks of a CSV profile; errors name the index.
fn profile_of(x: &[f64], z: &[f64], resample: Option<f64>) -> Result<LongitudinalProfile, String> {
    if x.len() != z.len() {
        return Err(format!(
            "x, z: {} and {} samples: the arrays must have one length",
            x.len(),
            z.len()
        ));
    }
    let mut b = ProfileBuilder::new(resample)?;
    for (i, (&xi, &zi)) in x.iter().zip(z).enumerate() {
        b.push(xi, zi).map_err(|m| format!("x, z: index {i}: {m}"))?;
    }
    b.finish().map_err(|m| format!("x, z: {m}"))
}

/// `kingpin road --csv` and `--psd` of a profile given as arrays: the fit and the estimate.
#[pyfunction]
#[pyo3(signature = (x, z, argv, vehicle = None))]
fn road_psd<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    z: PyReadonlyArray1<'py, f64>,
    argv: Vec<String>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
) -> PyResult<Bound<'py, PyDict>> {
    let x = x.as_array().to_vec();
    let z = z.as_array().to_vec();
    let given = given_vehicle(vehicle);
    let err = command_error("road");
    let result = py.detach(|| {
        let mut args = vec!["--profile".to_string(), NO_FILE.to_string()];
        args.extend(argv.iter().cloned());
        let Command::Road(o) = parse("road", &args)? else {
            unreachable!()
        };
        let v = match given {
            Some(v) => v,
            None => o.model.vehicle().map_err(&err)?,
        };
        let road = v.params.road;
        let p = profile_of(&x, &z, o.measured.resample).map_err(&err)?;
        let a = kingpin_cli::roads::analyze_profile(Path::new("x, z"), p, o.segment, &road).map_err(&err)?;
        Ok::<_, String>(a)
    });
    let a = result.map_err(value_error)?;
    let (class, inside) = a.fit.iso_class();
    let d = PyDict::new(py);
    d.set_item("S_d0", a.fit.S_d0)?;
    d.set_item("w", a.fit.w)?;
    d.set_item("iso_class", class.letter().to_string())?;
    d.set_item("length_m", a.profile.length())?;
    d.set_item("dx_m", a.profile.dx)?;
    d.set_item("iso_class_inside", inside)?;
    let omega: Vec<f64> = a.est.omega[1..].to_vec();
    let s_d: Vec<f64> = a.est.s[1..].to_vec();
    let fit: Vec<f64> = omega.iter().map(|&w| a.fit.S_d(w)).collect();
    d.set_item("Omega", omega.into_pyarray(py))?;
    d.set_item("S_d", s_d.into_pyarray(py))?;
    d.set_item("S_d_fit", fit.into_pyarray(py))?;
    d.set_item("band", a.fit.band)?;
    d.set_item("segments", a.est.segments)?;
    d.set_item("nperseg", a.est.nperseg)?;
    Ok(d)
}

/// A measured profile (CSV `x,z`, ASCII columns `x z` in `.txt`, `.dat`, `.asc`, or OpenCRG
/// `.crg`), as `kingpin road --print-profile` reads it: (x, z).
#[pyfunction]
#[pyo3(signature = (path, resample = None, track_offset = None, track_width = None))]
fn read_profile<'py>(
    py: Python<'py>,
    path: PathBuf,
    resample: Option<f64>,
    track_offset: Option<f64>,
    track_width: Option<f64>,
) -> PyResult<Pair<'py>> {
    let p = py
        .detach(|| kingpin_cli::roads::load_profile(&path, resample, track_offset, track_width))
        .map_err(|e| value_error(error_line("road", &e)))?;
    let x: Vec<f64> = (0..p.z.len()).map(|i| p.x0 + i as f64 * p.dx).collect();
    Ok((x.into_pyarray(py), p.z.into_pyarray(py)))
}

/// Reads an RPC III file: {"data": {name: values}, "units": {name: unit}, "dt", "header"}.
#[pyfunction]
fn read_rpc3<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let f = py
        .detach(|| rpc3::read_file(&path))
        .map_err(|e| value_error(e.to_string()))?;
    let data = PyDict::new(py);
    let units = PyDict::new(py);
    for c in f.channels {
        units.set_item(&c.name, &c.units)?;
        data.set_item(&c.name, c.values.into_pyarray(py))?;
    }
    let out = PyDict::new(py);
    out.set_item("data", data)?;
    out.set_item("units", units)?;
    out.set_item("dt", f.delta_t)?;
    out.set_item("data_type", f.data_type.keyword())?;
    out.set_item("header", f.header)?;
    Ok(out)
}

/// Writes an RPC III file atomically (`path.partial`, renamed when complete): the channels in
/// order, with their units, SHORT_INTEGER (scaled to each channel's peak) or FLOATING_POINT.
#[pyfunction]
#[pyo3(signature = (path, names, units, columns, dt, floating_point = false))]
fn write_rpc3(
    py: Python<'_>,
    path: PathBuf,
    names: Vec<String>,
    units: Vec<String>,
    columns: Vec<PyReadonlyArray1<'_, f64>>,
    dt: f64,
    floating_point: bool,
) -> PyResult<()> {
    let columns: Vec<Vec<f64>> = columns.iter().map(|c| c.as_array().to_vec()).collect();
    let result = py.detach(|| {
        let file = path.display().to_string();
        if names.is_empty() {
            return Err(format!("{file}: no channels to write"));
        }
        let n = columns[0].len();
        if n == 0 {
            return Err(format!("{file}: channel {}: no points to write", names[0]));
        }
        for (name, c) in names.iter().zip(&columns) {
            if c.len() != n {
                return Err(format!(
                    "{file}: channel {name}: {} points, the first channel {} has {n}",
                    c.len(),
                    names[0]
                ));
            }
            if let Some(i) = c.iter().position(|x| !x.is_finite()) {
                return Err(format!(
                    "{file}: channel {name}: point {i} (0-based) is {}: the values must be finite",
                    c[i]
                ));
            }
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(format!("{file}: dt = {dt} s must be a finite number > 0"));
        }
        let channels: Vec<ChannelInfo> = names
            .iter()
            .zip(&units)
            .map(|(n, u)| ChannelInfo::new(n, u))
            .collect();
        let opts = WriteOptions {
            data_type: if floating_point {
                DataType::FloatingPoint
            } else {
                DataType::ShortInteger
            },
            time_type: rpc3::time_type_for_path(&path),
            ..WriteOptions::default()
        };
        rpc3::write_file(
            &path,
            dt,
            &channels,
            n as u64,
            &opts,
            |j, row| {
                for (x, c) in row.iter_mut().zip(&columns) {
                    *x = c[j as usize];
                }
            },
            |_, _| {},
        )
        .map_err(|e| e.to_string())
    });
    result.map_err(value_error)
}

/// The default values of a command's flags, from the CLI's parser: {flag id: default text}.
#[pyfunction]
fn cli_defaults(command: &str) -> PyResult<Vec<(String, String)>> {
    let cmd = <Cli as clap::CommandFactory>::command();
    let sub = cmd
        .find_subcommand(command)
        .ok_or_else(|| value_error(format!("no command {command}")))?;
    Ok(sub
        .get_arguments()
        .filter(|a| !a.get_default_values().is_empty())
        .map(|a| {
            let v: Vec<String> = a
                .get_default_values()
                .iter()
                .map(|v| v.to_string_lossy().into_owned())
                .collect();
            (a.get_id().to_string(), v.join(","))
        })
        .collect())
}

#[pymodule]
fn _kingpin(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("VEHICLE_OBJECT", VEHICLE_OBJECT)?;
    m.add("NO_FILE", NO_FILE)?;
    m.add_class::<PyVehicle>()?;
    m.add_function(wrap_pyfunction!(frequencies, m)?)?;
    m.add_function(wrap_pyfunction!(spectra, m)?)?;
    m.add_function(wrap_pyfunction!(analyze, m)?)?;
    m.add_function(wrap_pyfunction!(fatigue, m)?)?;
    m.add_function(wrap_pyfunction!(extremes, m)?)?;
    m.add_function(wrap_pyfunction!(mission, m)?)?;
    m.add_function(wrap_pyfunction!(realize, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(drive, m)?)?;
    m.add_function(wrap_pyfunction!(rainflow, m)?)?;
    m.add_function(wrap_pyfunction!(damage, m)?)?;
    m.add_function(wrap_pyfunction!(road_psd, m)?)?;
    m.add_function(wrap_pyfunction!(read_profile, m)?)?;
    m.add_function(wrap_pyfunction!(read_rpc3, m)?)?;
    m.add_function(wrap_pyfunction!(write_rpc3, m)?)?;
    m.add_function(wrap_pyfunction!(cli_defaults, m)?)?;
    Ok(())
}
