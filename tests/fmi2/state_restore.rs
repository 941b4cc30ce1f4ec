//! FMU state: fmi2GetFMUstate/SetFMUstate and (de)serialization continue bit for bit;
//! truncated, corrupted, foreign or inconsistent serialized states are refused with an error and
//! leave the instance exactly as it was.
//!
//! Blob layout (documented in src/fmi/fmu_state.rs): magic[8] | version u32 | GUID hash u64 |
//! state u32 | status i32 | n u32 | parameters f64×n | ζ f64×6 | ζ̇ f64×6 | t_start f64 |
//! time f64 | flag u8 | len u32 | integrator f64×len | FNV-1a 64 checksum. The tests re-seal
//! edited blobs with their own FNV-1a so that the field checks, not only the checksum, are hit.

use crate::fmu_harness::*;
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::fmi2::state_machine::State;
use std::ptr;

const H: f64 = 1e-3;

fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn reseal(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 8;
    let sum = fnv1a64(&b[..n]);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

struct Layout {
    n_params: usize,
    params: usize,
    zeta: usize,
    t_start: usize,
    time: usize,
    stop_flag: usize,
    flag: usize,
    sim_len: usize,
    sim: usize,
}

fn layout(b: &[u8]) -> Layout {
    let n_params = u32::from_le_bytes(b[28..32].try_into().unwrap()) as usize;
    let params = 32;
    let zeta = params + 8 * n_params;
    let t_start = zeta + 8 * 12;
    let time = t_start + 8;
    let stop_flag = time + 8;
    let flag = stop_flag + 1 + 8;
    let sim_len = flag + 1;
    let sim = sim_len + 4;
    Layout {
        n_params,
        params,
        zeta,
        t_start,
        time,
        stop_flag,
        flag,
        sim_len,
        sim,
    }
}

fn param_index(name: &str) -> usize {
    use kingpin::fmi::variables::{table, Causality};
    table()
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .position(|v| v.name == name)
        .unwrap()
}

fn put_f64(b: &mut [u8], at: usize, x: f64) {
    b[at..at + 8].copy_from_slice(&x.to_le_bytes());
}

fn serialize(fmu: &Fmu2, st: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0usize;
    unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, st, &mut n), OK);
        let mut b = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(fmu.c, st, b.as_mut_ptr() as *mut fmi2Byte, n),
            OK
        );
        b
    }
}

fn deserialize(fmu: &Fmu2, b: &[u8]) -> Result<fmi2FMUstate, String> {
    let mut st: fmi2FMUstate = ptr::null_mut();
    match unsafe { fmi2DeSerializeFMUstate(fmu.c, b.as_ptr() as *const fmi2Byte, b.len(), &mut st) } {
        OK => Ok(st),
        s => {
            assert!(st.is_null(), "a refused blob produced a state");
            Err(format!("{s}: {}", fmu.log.last_error()))
        }
    }
}

fn set_state(fmu: &Fmu2, st: fmi2FMUstate) -> fmi2Status {
    unsafe { fmi2SetFMUstate(fmu.c, st) }
}

fn free_state(fmu: &Fmu2, mut st: fmi2FMUstate) {
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut st) }, OK);
}

/// An instance driven for `n` steps of road_source `source`, plus the serialized state.
fn driven(source: i32, v: f64, n: usize) -> (Fmu2, Vec<u8>) {
    let fmu = Fmu2::new("state");
    fmu.initialize(source, v);
    drive(&fmu, source, 0, n, H);
    let st = fmu.get_state();
    let blob = serialize(&fmu, st);
    free_state(&fmu, st);
    (fmu, blob)
}

#[test]
fn get_and_set_continue_bit_for_bit() {
    for source in [1, 2] {
        let fmu = Fmu2::new("getset");
        fmu.initialize(source, 18.0);
        drive(&fmu, source, 0, 300, H);
        let mut st = fmu.get_state();
        let at_save = fmu.get_reals(&output_names()).unwrap();
        let first = drive(&fmu, source, 300, 200, H);
        for _ in 0..2 {
            assert_eq!(set_state(&fmu, st), OK, "{:?}", fmu.log.errors());
            assert_eq!(fmu.time(), 300.0 * H);
            // Read before any other call: nothing evaluated before the restore may show.
            assert_eq!(
                fmu.get_reals(&output_names()).unwrap(),
                at_save,
                "road_source {source}"
            );
            assert_eq!(drive(&fmu, source, 300, 200, H), first);
        }
        // fmi2GetFMUstate into an existing state overwrites it in place.
        let before = st;
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut st) }, OK);
        assert_eq!(st, before);
        let second = drive(&fmu, source, 500, 100, H);
        assert_eq!(set_state(&fmu, st), OK);
        assert_eq!(drive(&fmu, source, 500, 100, H), second);
        free_state(&fmu, st);
    }
}

#[test]
fn serialized_state_continues_bit_for_bit_in_another_instance() {
    for source in [1, 2] {
        let (a, blob) = driven(source, 17.0, 400);
        let first = drive(&a, source, 400, 200, H);
        // A fresh instance with other parameters, and one already stepping with other ones.
        for other_state in [State::Instantiated, State::StepComplete] {
            let b = Fmu2::new("other");
            if other_state == State::StepComplete {
                b.initialize(3 - source, 25.0);
                drive(&b, 3 - source, 0, 10, H);
            }
            let st = deserialize(&b, &blob).unwrap();
            assert_eq!(set_state(&b, st), OK, "{:?}", b.log.errors());
            assert_eq!(b.state(), State::StepComplete);
            assert_eq!(b.get_reals(&["v"]).unwrap(), [17.0]);
            assert_eq!(drive(&b, source, 400, 200, H), first);
            // Serializing the restored state gives the same bytes back.
            let st2 = b.get_state();
            assert_eq!(set_state(&b, st), OK);
            let again = b.get_state();
            assert_eq!(serialize(&b, again), blob);
            for s in [st, st2, again] {
                free_state(&b, s);
            }
        }
    }
}

#[test]
fn state_taken_before_initialization_restores_the_earlier_state() {
    let fmu = Fmu2::new("early");
    fmu.setup_and_enter();
    assert_eq!(fmu.set_reals(&["v"], &[12.0]), OK);
    let st = fmu.get_state();
    assert_eq!(fmu.set_ints(&["road_source"], &[1]), OK);
    assert_eq!(fmu.exit_init(), OK);
    drive(&fmu, 1, 0, 20, H);
    assert_eq!(set_state(&fmu, st), OK);
    assert_eq!(fmu.state(), State::InitializationMode);
    // Parameters may be set again, as in InitializationMode.
    assert_eq!(fmu.set_ints(&["road_source"], &[2]), OK);
    assert_eq!(fmu.exit_init(), OK, "{:?}", fmu.log.errors());
    let reference = Fmu2::new("reference");
    reference.initialize(2, 12.0);
    assert_eq!(drive(&fmu, 2, 0, 50, H), drive(&reference, 2, 0, 50, H));
    free_state(&fmu, st);
}

/// Positions to cut or corrupt: every byte up to the integrator data and 64 bytes into it,
/// then every 499th, and the last 16 (the checksum and what precedes it). The integrator state
/// of road_source 2 holds the delay line: about 200 kB of uniform f64 values.
fn positions(b: &[u8]) -> Vec<usize> {
    let dense = (layout(b).sim + 64).min(b.len());
    let mut p: Vec<usize> = (0..dense).chain((dense..b.len()).step_by(499)).collect();
    p.extend(b.len().saturating_sub(16)..b.len());
    p.sort_unstable();
    p.dedup();
    p
}

/// Truncations and single-byte corruptions are refused; the instance is untouched.
#[test]
fn truncated_and_corrupted_blobs_are_refused() {
    let (fmu, blob) = driven(2, 20.0, 50);
    let control = Fmu2::new("control");
    control.initialize(2, 20.0);
    drive(&control, 2, 0, 50, H);
    // An existing state passed in must survive a refused blob unchanged.
    let existing = fmu.get_state();
    let at = positions(&blob);
    assert!(at.len() > 800, "{} positions of {} bytes", at.len(), blob.len());
    for &n in &at {
        let e = deserialize(&fmu, &blob[..n]).unwrap_err();
        assert!(
            e.contains("serialized") || e.contains("FMU state"),
            "{n} bytes: {e}"
        );
    }
    for &i in &at {
        for flip in [0x01u8, 0x80, 0xff] {
            let mut c = blob.clone();
            c[i] ^= flip;
            let e = deserialize(&fmu, &c).unwrap_err();
            assert!(e.contains("fmi2DeSerializeFMUstate"), "byte {i}: {e}");
        }
    }
    let mut longer = blob.clone();
    longer.push(0);
    assert!(deserialize(&fmu, &longer).is_err());
    assert!(deserialize(&fmu, b"not an FMU state at all, just text").is_err());
    let mut st = existing;
    let garbage = vec![0x5au8; blob.len()];
    assert_eq!(
        unsafe {
            fmi2DeSerializeFMUstate(fmu.c, garbage.as_ptr() as *const fmi2Byte, garbage.len(), &mut st)
        },
        ERROR
    );
    assert_eq!(st, existing);
    drive(&fmu, 2, 50, 10, H);
    assert_eq!(set_state(&fmu, st), OK);
    assert_eq!(drive(&fmu, 2, 50, 100, H), drive(&control, 2, 50, 100, H));
    free_state(&fmu, st);
}

/// Blobs whose checksum is right but whose content is not a state of this FMU.
#[test]
fn foreign_and_inconsistent_blobs_are_refused_by_field() {
    let (fmu, blob) = driven(1, 20.0, 30);
    let l = layout(&blob);
    assert_eq!(
        deserialize(&fmu, &reseal(blob.clone())).map(|s| free_state(&fmu, s)),
        Ok(())
    );
    let edit = |f: &dyn Fn(&mut Vec<u8>)| {
        let mut b = blob.clone();
        f(&mut b);
        reseal(b)
    };
    let mut cases: Vec<(&str, Vec<u8>, &[&str])> = vec![
        (
            "other format version",
            edit(&|b| b[8..12].copy_from_slice(&99u32.to_le_bytes())),
            &["version 99"],
        ),
        (
            "other model description",
            edit(&|b| b[12] ^= 1),
            &["another model description"],
        ),
        (
            "invalid state code",
            edit(&|b| b[20..24].copy_from_slice(&3u32.to_le_bytes())),
            &["state"],
        ),
        (
            "invalid status code",
            edit(&|b| b[24..28].copy_from_slice(&9i32.to_le_bytes())),
            &["status"],
        ),
        (
            "one parameter more (another parameter set)",
            edit(&|b| {
                b[28..32].copy_from_slice(&(l.n_params as u32 + 1).to_le_bytes());
                b.splice(l.zeta..l.zeta, 1.0f64.to_le_bytes());
            }),
            &["parameters"],
        ),
        (
            "one parameter less (another parameter set)",
            edit(&|b| {
                b[28..32].copy_from_slice(&(l.n_params as u32 - 1).to_le_bytes());
                b.drain(l.zeta - 8..l.zeta);
            }),
            &["parameters"],
        ),
        (
            "negative mass",
            edit(&|b| put_f64(b, l.params + 8 * param_index("m_S"), -1.0)),
            &["m_S"],
        ),
        (
            "NaN stiffness",
            edit(&|b| put_f64(b, l.params + 8 * param_index("k_14"), f64::NAN)),
            &["k_14"],
        ),
        (
            "road_source 7",
            edit(&|b| put_f64(b, l.params + 8 * param_index("road_source"), 7.0)),
            &["road_source"],
        ),
        (
            "fractional mode",
            edit(&|b| put_f64(b, l.params + 8 * param_index("mode"), 1.5)),
            &["mode"],
        ),
        (
            "NaN input",
            edit(&|b| put_f64(b, l.zeta + 8 * 2, f64::NAN)),
            &["zeta"],
        ),
        (
            "infinite input slope",
            edit(&|b| put_f64(b, l.zeta + 8 * 7, f64::INFINITY)),
            &["zeta"],
        ),
        ("NaN time", edit(&|b| put_f64(b, l.time, f64::NAN)), &["time"]),
        (
            "infinite start time",
            edit(&|b| put_f64(b, l.t_start, f64::NEG_INFINITY)),
            &["startTime"],
        ),
        ("stopTime flag 2", edit(&|b| b[l.stop_flag] = 2), &["stopTime"]),
        (
            "stopTime before startTime",
            edit(&|b| {
                b[l.stop_flag] = 1;
                put_f64(b, l.stop_flag + 1, -5.0)
            }),
            &["stopTime"],
        ),
        ("integrator flag 2", edit(&|b| b[l.flag] = 2), &["integrator"]),
        (
            "NaN in the integrator state",
            edit(&|b| put_f64(b, l.sim, f64::NAN)),
            &["integrator"],
        ),
        (
            "integrator length beyond the data",
            edit(&|b| b[l.sim_len..l.sim_len + 4].copy_from_slice(&u32::MAX.to_le_bytes())),
            &["truncated"],
        ),
        (
            "trailing bytes",
            {
                let mut b = blob.clone();
                b.splice(b.len() - 8..b.len() - 8, [0u8; 3]);
                reseal(b)
            },
            &["trailing"],
        ),
    ];
    let mut failures = Vec::new();
    for (what, b, words) in cases.drain(..) {
        match deserialize(&fmu, &b) {
            Ok(st) => {
                failures.push(format!("{what}: accepted"));
                free_state(&fmu, st);
            }
            Err(e) if !words.iter().all(|w| e.contains(w)) => {
                failures.push(format!("{what}: {e} (expected {words:?})"))
            }
            Err(_) => {}
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A structurally valid state whose integrator data does not fit the configuration is refused
/// by fmi2SetFMUstate, and the instance is not partly restored.
#[test]
fn set_state_that_does_not_fit_leaves_the_instance_unchanged() {
    let (fmu, blob_early) = driven(1, 20.0, 10);
    let l = layout(&blob_early);
    let len = u32::from_le_bytes(blob_early[l.sim_len..l.sim_len + 4].try_into().unwrap());
    assert!(len > 0);
    let mut short = blob_early.clone();
    short[l.sim_len..l.sim_len + 4].copy_from_slice(&(len - 1).to_le_bytes());
    short.drain(l.sim..l.sim + 8);
    let short = reseal(short);
    // A state with other parameters and other inputs, so that a partial restore would show.
    let other = Fmu2::new("other");
    other.initialize(1, 31.0);
    drive(&other, 1, 0, 70, H);
    let other_st = other.get_state();
    let other_blob = serialize(&other, other_st);
    free_state(&other, other_st);
    let ol = layout(&other_blob);
    let olen = u32::from_le_bytes(other_blob[ol.sim_len..ol.sim_len + 4].try_into().unwrap());
    let mut other_short = other_blob.clone();
    other_short[ol.sim_len..ol.sim_len + 4].copy_from_slice(&(olen - 1).to_le_bytes());
    other_short.drain(ol.sim..ol.sim + 8);
    let other_short = reseal(other_short);

    drive(&fmu, 1, 10, 40, H);
    let control = Fmu2::new("control");
    control.initialize(1, 20.0);
    drive(&control, 1, 0, 50, H);
    for bad in [short, other_short] {
        let st = match deserialize(&fmu, &bad) {
            Ok(st) => st,
            Err(_) => continue, // refused already at deserialization: even better
        };
        assert_eq!(set_state(&fmu, st), ERROR);
        assert!(
            fmu.log.last_error().contains("fmi2SetFMUstate"),
            "{:?}",
            fmu.log.errors()
        );
        free_state(&fmu, st);
        assert_eq!(fmu.state(), State::StepComplete);
        assert_eq!(
            fmu.get_reals(&["v", "zeta_1", "zeta_6"]).unwrap(),
            control.get_reals(&["v", "zeta_1", "zeta_6"]).unwrap()
        );
        assert_eq!(fmu.time(), control.time());
    }
    assert_eq!(drive(&fmu, 1, 50, 100, H), drive(&control, 1, 50, 100, H));
}

/// FMU states belong to the instance that made them; a pointer the instance did not hand out
/// (another instance's state, a freed one, garbage) is refused without being dereferenced.
#[test]
fn foreign_state_pointers_are_refused() {
    let a = Fmu2::new("a");
    let b = Fmu2::new("b");
    a.initialize(1, 20.0);
    b.initialize(1, 20.0);
    let sa = a.get_state();
    let mut junk = [0u64; 8];
    let junk_ptr = junk.as_mut_ptr() as fmi2FMUstate;
    for p in [sa, junk_ptr, 8 as fmi2FMUstate, usize::MAX as fmi2FMUstate] {
        assert_eq!(set_state(&b, p), ERROR);
        assert!(b.log.last_error().contains("FMUstate"), "{:?}", b.log.errors());
        let mut n = 0;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(b.c, p, &mut n) }, ERROR);
        let mut q = p;
        assert_eq!(unsafe { fmi2FreeFMUstate(b.c, &mut q) }, ERROR);
        assert_eq!(q, p);
        // An existing-state argument the instance does not know is refused, not overwritten.
        assert_eq!(unsafe { fmi2GetFMUstate(b.c, &mut q) }, ERROR);
        assert_eq!(q, p);
    }
    // After freeing, the pointer is unknown to the instance (fmi2FreeFMUstate set it to NULL;
    // a stale copy is refused).
    let stale = sa;
    free_state(&a, sa);
    assert_eq!(set_state(&a, stale), ERROR);
    assert_eq!(junk, [0u64; 8], "the FMU wrote through a foreign pointer");
}

/// F of the internal streaming road (road_source 3, road_generator 1, v = 20 m/s: a block every
/// 136.53 s, its refill spread over the hop before) for steps n0..n0 + n of h.
fn streaming_f(fmu: &Fmu2, n0: usize, n: usize) -> Vec<u64> {
    (n0..n0 + n)
        .map(|i| {
            assert_eq!(fmu.do_step(i as f64 * H, H), OK, "{:?}", fmu.log.errors());
            fmu.get_reals(&["F"]).unwrap()[0].to_bits()
        })
        .collect()
}

#[test]
fn streaming_road_restored_where_its_block_refill_is_half_done_continues_bit_for_bit() {
    let new = || {
        Fmu2::initialized(
            "stream",
            &[("road_source", 3), ("road_generator", 1), ("seed", 5)],
            &[("v", 20.0)],
            None,
        )
    };
    // The next block's refill runs through need ∈ [0, 32768) grid steps of 1/240 s (f_top =
    // 20 Hz), so at 68.3 s it is half done; the block is needed from 136.5 s on.
    let saved_at = 68_300;
    let a = new();
    streaming_f(&a, 0, saved_at);
    let st = a.get_state();
    let blob = serialize(&a, st);
    let uninterrupted = streaming_f(&a, saved_at, 70_000);
    // In the same instance after running on, and in a fresh instance from the serialized state.
    assert_eq!(set_state(&a, st), OK, "{:?}", a.log.errors());
    assert!(
        streaming_f(&a, saved_at, 70_000) == uninterrupted,
        "same instance"
    );
    free_state(&a, st);
    let b = new();
    streaming_f(&b, 0, 10);
    let st = deserialize(&b, &blob).unwrap();
    assert_eq!(set_state(&b, st), OK, "{:?}", b.log.errors());
    assert!(streaming_f(&b, saved_at, 70_000) == uninterrupted, "deserialized");
    free_state(&b, st);
}
