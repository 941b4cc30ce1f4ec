//! Byte format of a serialized FMU state (fmi2SerializeFMUstate, fmi3SerializeFMUState),
//! little-endian:
//!
//! | field | type |
//! |---|---|
//! | magic `KPFMUST\0` | 8 bytes |
//! | format version | u32 (= [`FORMAT_VERSION`]) |
//! | hash of the GUID | u64 (FNV-1a): states of another model description are refused |
//! | state-machine state (the edition's own code), last step status | u32, i32 |
//! | parameters: count, then each value in variable-table order (Booleans 0/1; a c_reb_i that was never set, and so follows c_i, is NaN) | u32, f64 × n |
//! | zeta, dzeta/dt, startTime, time | f64 × 6, f64 × 6, f64, f64 |
//! | stopTime: defined flag, value (0 when undefined) | u8, f64 |
//! | integrator state: present flag, length, `Simulator::write_state` | u8, u32, f64 × n |
//! | checksum of everything before | u64 (FNV-1a) |
//!
//! Reading checks every field; truncated, corrupted or foreign data is an error, never a
//! partly restored instance.

use super::model_description::{fnv1a64, guid};
use super::slave::{Config, Snapshot, Status};
use super::variables::{self, Binding, Causality};
use crate::model::nonlinear::NlKind;
use crate::model::{Nonlinear, NZETA};

pub const MAGIC: &[u8; 8] = b"KPFMUST\0";
/// 3: the nonlinear options (tire_liftoff, gaps, k_bs, c_reb, F_fr, v_fr).
pub const FORMAT_VERSION: u32 = 3;
const FNV_BASIS: u64 = 0xcbf2_9ce4_8422_2325;

fn param_vars() -> impl Iterator<Item = &'static variables::Variable> {
    variables::table()
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
}

pub fn serialize(s: &Snapshot) -> Vec<u8> {
    let mut b = Vec::with_capacity(256 + 8 * s.sim.as_ref().map_or(0, |x| x.len()));
    b.extend_from_slice(MAGIC);
    b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    b.extend_from_slice(&fnv1a64(guid().as_bytes(), FNV_BASIS).to_le_bytes());
    b.extend_from_slice(&s.state.to_le_bytes());
    b.extend_from_slice(&(s.last_step as i32).to_le_bytes());
    let params: Vec<f64> = param_vars()
        .map(|v| match v.binding {
            Binding::Nonlinear(i) if !Nonlinear::FIELDS[i].is_set(&s.cfg.nl) => f64::NAN,
            _ => s.cfg.value(v).expect("a parameter"),
        })
        .collect();
    b.extend_from_slice(&(params.len() as u32).to_le_bytes());
    for x in params
        .iter()
        .chain(&s.zeta)
        .chain(&s.zeta_dot)
        .chain([&s.t_start, &s.time])
    {
        b.extend_from_slice(&x.to_le_bytes());
    }
    b.push(s.t_stop.is_some() as u8);
    b.extend_from_slice(&s.t_stop.unwrap_or(0.0).to_le_bytes());
    match &s.sim {
        Some(x) => {
            b.push(1);
            b.extend_from_slice(&(x.len() as u32).to_le_bytes());
            for v in x {
                b.extend_from_slice(&v.to_le_bytes());
            }
        }
        None => {
            b.push(0);
            b.extend_from_slice(&0u32.to_le_bytes());
        }
    }
    let sum = fnv1a64(&b, FNV_BASIS);
    b.extend_from_slice(&sum.to_le_bytes());
    b
}

/// An option that may be left unset (c_reb_i, which then follows c_i).
fn may_be_unset(b: Binding) -> bool {
    matches!(b, Binding::Nonlinear(i) if Nonlinear::FIELDS[i].kind == NlKind::Rebound)
}

struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.b.len())
            .ok_or_else(|| {
                format!(
                    "serialized FMU state is truncated: {what} needs {n} bytes at offset {}, size is {}",
                    self.pos,
                    self.b.len()
                )
            })?;
        let s = &self.b[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4, what)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8, what)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8, what)?.try_into().expect("8 bytes"),
        ))
    }
}

fn finite(what: &str, x: f64) -> Result<f64, String> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!(
            "serialized FMU state: {what} = {x} is not a finite number"
        ))
    }
}

/// `valid_state`: whether a state code is one of the reading edition's states (a state of
/// another edition is refused).
pub fn deserialize(bytes: &[u8], valid_state: fn(u32) -> bool) -> Result<Snapshot, String> {
    if bytes.len() < MAGIC.len() + 12 || &bytes[..8] != MAGIC {
        return Err("data is not a serialized state of this FMU (bad magic number or too short)".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader { b: bytes, pos: 8 };
    let version = r.u32("format version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    if fnv1a64(body, FNV_BASIS) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err("serialized FMU state is corrupted or truncated (checksum mismatch)".into());
    }
    if r.u64("GUID hash")? != fnv1a64(guid().as_bytes(), FNV_BASIS) {
        return Err(format!(
            "serialized FMU state belongs to another model description (GUID is not {})",
            guid()
        ));
    }
    let state = r.u32("state")?;
    if !valid_state(state) {
        return Err(format!("serialized FMU state has an invalid state code {state}"));
    }
    let code = r.u32("status")? as i32;
    let last_step = Status::from_i32(code)
        .ok_or_else(|| format!("serialized FMU state has an invalid status code {code}"))?;
    let n = r.u32("parameter count")? as usize;
    let vars: Vec<_> = param_vars().collect();
    if n != vars.len() {
        return Err(format!(
            "serialized FMU state has {n} parameters, this FMU has {}",
            vars.len()
        ));
    }
    let mut cfg = Config::default();
    for v in vars {
        let x = r.f64(&v.name)?;
        if x.is_nan() && may_be_unset(v.binding) {
            // Never set: it follows c_i (the default).
            continue;
        }
        cfg.set(v, x)
            .map_err(|e| format!("serialized FMU state: {}", e.message))?;
    }
    let mut zeta = [0.0; NZETA];
    let mut zeta_dot = [0.0; NZETA];
    for z in zeta.iter_mut().chain(zeta_dot.iter_mut()) {
        *z = r.f64("inputs")?;
    }
    // A restored instance must never compute with NaN: every number is checked, like a set.
    for (k, (z, dz)) in zeta.iter().zip(&zeta_dot).enumerate() {
        finite(&format!("input zeta_{}", k + 1), *z)?;
        finite(&format!("input derivative d(zeta_{})/dt", k + 1), *dz)?;
    }
    let t_start = finite("startTime", r.f64("startTime")?)?;
    let time = finite("time", r.f64("time")?)?;
    let stop_flag = r.take(1, "stopTime flag")?[0];
    let stop = finite("stopTime", r.f64("stopTime")?)?;
    let t_stop = match stop_flag {
        0 if stop == 0.0 => None,
        1 if stop >= t_start => Some(stop),
        _ => {
            return Err(format!(
                "serialized FMU state has an invalid stopTime {stop} (flag {stop_flag}, startTime {t_start})"
            ))
        }
    };
    let flag = r.take(1, "integrator flag")?[0];
    let len = r.u32("integrator state length")? as usize;
    let sim = match flag {
        0 if len == 0 => None,
        1 => {
            let mut x = Vec::with_capacity(len.min(bytes.len() / 8));
            for _ in 0..len {
                x.push(finite("integrator state value", r.f64("integrator state")?)?);
            }
            Some(x)
        }
        _ => {
            return Err(format!(
                "serialized FMU state has an invalid integrator flag {flag} / length {len}"
            ))
        }
    };
    if r.pos != body.len() {
        return Err(format!(
            "serialized FMU state has {} unexpected trailing bytes",
            body.len() - r.pos
        ));
    }
    Ok(Snapshot {
        state,
        cfg,
        zeta,
        zeta_dot,
        t_start,
        t_stop,
        time,
        last_step,
        sim,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::fmi2::state_machine::State;

    fn deserialize(b: &[u8]) -> Result<Snapshot, String> {
        super::deserialize(b, |s| State::from_bit(s).is_some())
    }

    fn sample() -> Snapshot {
        let mut cfg = Config::default();
        cfg.fmu.road_source = crate::sim::RoadSource::FrontAxleDelayed;
        cfg.params.v = 13.5;
        cfg.nl.tire_liftoff = true;
        cfg.nl.gap_c[2] = 0.03;
        cfg.nl.c_reb[4] = Some(2.5e4);
        cfg.nl.v_fr = 0.02;
        Snapshot {
            state: State::StepComplete.bit(),
            cfg,
            zeta: [0.01, 0.0, 0.0, 0.0, 0.0, -0.02],
            zeta_dot: [0.1; NZETA],
            t_start: 0.0,
            t_stop: Some(60.0),
            time: 1.25,
            last_step: Status::Ok,
            sim: Some((0..40).map(|i| i as f64 * 0.5).collect()),
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        assert_eq!(deserialize(&serialize(&s)).unwrap(), s);
    }

    #[test]
    fn an_unset_c_reb_stays_unset_and_a_set_one_set() {
        let s = sample();
        let back = deserialize(&serialize(&s)).unwrap();
        assert_eq!(back.cfg.nl.c_reb[0], None);
        assert_eq!(back.cfg.nl.c_reb[4], Some(2.5e4));
        assert_eq!(back.cfg.nl.gap_c[0], f64::INFINITY);
        assert_eq!(back.cfg.nl.gap_c[2], 0.03);
        assert!(back.cfg.nl.tire_liftoff);
    }

    #[test]
    fn truncated_corrupted_and_foreign_data_are_rejected() {
        let b = serialize(&sample());
        for n in [0, 7, 8, 20, b.len() / 2, b.len() - 1] {
            assert!(
                deserialize(&b[..n]).is_err(),
                "truncated to {n} bytes was accepted"
            );
        }
        for i in [9, 30, b.len() / 2, b.len() - 9] {
            let mut c = b.clone();
            c[i] ^= 0x40;
            assert!(deserialize(&c).is_err(), "flipped byte {i} was accepted");
        }
        let mut v2 = b.clone();
        v2[8] = FORMAT_VERSION as u8 + 1;
        assert!(deserialize(&v2).unwrap_err().contains("version"));
        let mut long = b.clone();
        long.push(0);
        assert!(deserialize(&long).is_err());
    }
}
