//! A vehicle as an SSP 1.0 parameter-values file (`.ssv`, `ssv:ParameterSet`): every FMU
//! parameter of the file with the FMU's variable name and unit, and the definitions of those
//! units in SI base units (as in the FMU's modelDescription.xml). Masters that read SSP apply
//! it to the FMU unchanged; `tests/python/test_vehicle_fmu.py` validates it against the
//! standard's XSD.
use crate::vehicle::{self, Vehicle, F_MAX, F_MAX_UNIT};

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

/// (name, value, unit) of every parameter, in the vehicle file's order.
pub fn parameters(v: &Vehicle) -> Vec<(&'static str, f64, &'static str)> {
    let mut p: Vec<_> = vehicle::top_fields()
        .chain(vehicle::road_fields())
        .map(|f| (f.name, (f.get)(&v.params), f.unit))
        .collect();
    p.push((F_MAX, v.f_max, F_MAX_UNIT));
    p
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
    for (n, x, unit) in &params {
        // {:?} is the shortest form that reads back to the same f64 (a valid xs:double).
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{n}\">\n      <ssv:Real value=\"{x:?}\" unit=\"{}\"/>\n    </ssv:Parameter>\n",
            escape(unit)
        ));
    }
    s.push_str("  </ssv:Parameters>\n  <ssv:Units>\n");
    let mut used: Vec<&str> = params.iter().map(|p| p.2).collect();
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
        for (n, _, unit) in parameters(&v) {
            assert!(UNITS.iter().any(|(u, _)| *u == unit), "{n}: {unit}");
        }
        assert!(to_ssv(&v, "a\"<b>").contains("name=\"a&quot;&lt;b&gt;\""));
    }
}
