//! A vehicle as an SSP 1.0 parameter-values file (`.ssv`, `ssv:ParameterSet`): every FMU
//! parameter of the file with the FMU's variable name and unit, the nonlinear options the file
//! sets (`[nonlinear]`: `ssv:Boolean` for tire_liftoff, `ssv:Real` with unit for the others,
//! +∞ as `INF`), and the definitions of those units in SI base units (as in the FMU's
//! modelDescription.xml). Masters that read SSP apply it to the FMU unchanged;
//! `tests/python/test_vehicle_fmu.py` validates it against the standard's XSD.
use crate::vehicle::{self, Vehicle, F_MAX, F_MAX_UNIT, NONLINEAR_TABLE};
use kingpin::model::nonlinear::{NlValue, Nonlinear};

pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";

/// SI base-unit exponents (kg, m, s, rad) of every unit a vehicle file uses.
const UNITS: &[(&str, [i32; 4])] = &[
    ("1", [0, 0, 0, 0]),
    ("Hz", [0, 0, -1, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("kg", [1, 0, 0, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("m3/rad", [0, 3, 0, -1]),
    ("N", [1, 1, -2, 0]),
    ("rad/m", [0, -1, 0, 1]),
];

fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c if (c as u32) < 0x20 && !matches!(c, '\t' | '\n' | '\r') => o.push(' '),
            c => o.push(c),
        }
    }
    o
}

/// The value of one parameter, typed as the FMU declares it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real { value: f64, unit: &'static str },
    Boolean(bool),
}

/// (name, value) of every parameter: the vehicle file's keys in its order, then the nonlinear
/// options in [`Nonlinear::FIELDS`] order.
pub fn parameters(v: &Vehicle) -> Vec<(&'static str, Value)> {
    let real = |value, unit| Value::Real { value, unit };
    let mut p: Vec<_> = vehicle::top_fields()
        .chain(vehicle::road_fields())
        .map(|f| (f.name, real((f.get)(&v.params), f.unit)))
        .collect();
    p.push((F_MAX, real(v.f_max, F_MAX_UNIT)));
    p.extend(nonlinear_parameters(v));
    p
}

/// The nonlinear options that the file sets or that differ from their defaults (none for a
/// linear vehicle, whose .ssv is then the one of the linear keys alone).
fn nonlinear_parameters(v: &Vehicle) -> Vec<(&'static str, Value)> {
    let (nl, off) = (&v.nonlinear, Nonlinear::default());
    let in_file = |name| {
        v.set
            .iter()
            .any(|k| k.strip_prefix(NONLINEAR_TABLE).and_then(|k| k.strip_prefix('.')) == Some(name))
    };
    Nonlinear::FIELDS
        .iter()
        .filter(|f| {
            let (value, default) = (f.value(nl, &v.params), f.value(&off, &v.params));
            in_file(f.name) || value.as_f64().to_bits() != default.as_f64().to_bits()
        })
        .map(|f| {
            let value = match f.value(nl, &v.params) {
                NlValue::Bool(b) => Value::Boolean(b),
                NlValue::Real(value) => Value::Real { value, unit: f.unit },
            };
            (f.name, value)
        })
        .collect()
}

/// An xs:double: Rust's shortest round-trip form, which reads back to the same f64, and INF
/// for +∞ (a gap that is off).
fn xs_double(x: f64) -> String {
    if x == f64::INFINITY {
        "INF".to_string()
    } else {
        format!("{x:?}")
    }
}

/// The `.ssv` document; `name` is the parameter set's name.
pub fn to_ssv(v: &Vehicle, name: &str) -> String {
    let params = parameters(v);
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" xmlns:ssc=\"{NS_SSC}\" version=\"1.0\" name=\"{}\" \
         generationTool=\"kingpin {}\" description=\"Tractor-semitrailer parameters for the \
         TractorSemitrailer FMU (kingpin vehicle file)\">\n",
        escape(name),
        env!("CARGO_PKG_VERSION")
    ));
    s.push_str("  <ssv:Parameters>\n");
    for (n, value) in &params {
        let typed = match value {
            Value::Real { value, unit } => format!(
                "<ssv:Real value=\"{}\" unit=\"{}\"/>",
                xs_double(*value),
                escape(unit)
            ),
            Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        };
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{n}\">\n      {typed}\n    </ssv:Parameter>\n"
        ));
    }
    s.push_str("  </ssv:Parameters>\n  <ssv:Units>\n");
    let mut used: Vec<&str> = params
        .iter()
        .filter_map(|(_, v)| match v {
            Value::Real { unit, .. } => Some(*unit),
            Value::Boolean(_) => None,
        })
        .collect();
    used.sort_unstable();
    used.dedup();
    for unit in used {
        let (_, exps) = UNITS
            .iter()
            .find(|(u, _)| *u == unit)
            .unwrap_or_else(|| panic!("unit {unit:?} has no SI definition in ssv::UNITS"));
        let attrs: String = ["kg", "m", "s", "rad"]
            .iter()
            .zip(exps)
            .filter(|(_, e)| **e != 0)
            .map(|(b, e)| format!(" {b}=\"{e}\""))
            .collect();
        s.push_str(&format!(
            "    <ssc:Unit name=\"{}\">\n      <ssc:BaseUnit{attrs}/>\n    </ssc:Unit>\n",
            escape(unit)
        ));
    }
    s.push_str("  </ssv:Units>\n</ssv:ParameterSet>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_unit_has_a_definition() {
        let v = Vehicle::from_preset(kingpin::model::Preset::Corrected);
        let mut v = v;
        for name in Nonlinear::names() {
            v.set.push(format!("{NONLINEAR_TABLE}.{name}"));
        }
        for (n, value) in parameters(&v) {
            if let Value::Real { unit, .. } = value {
                assert!(UNITS.iter().any(|(u, _)| *u == unit), "{n}: {unit}");
            }
        }
        assert!(to_ssv(&v, "a\"<b>").contains("name=\"a&quot;&lt;b&gt;\""));
    }
}
