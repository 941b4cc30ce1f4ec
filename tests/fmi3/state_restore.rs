//! FMU state through the FMI 3 functions, the twin of `tests/fmi2/state_restore.rs`:
//! truncated and corrupted serialized states are refused and change nothing (*FMUState stays as
//! it was, a state handed out keeps its content, the intact bytes still continue bit for bit);
//! pointers the instance did not hand out are refused without being dereferenced; a state taken
//! in Instantiated, Initialization Mode or Terminated restores that state; FMI 3 states are
//! refused by FMI 2. The byte format is shared (`src/fmi/fmu_state.rs`); its field-by-field checks
//! are in the FMI 2 module.

use crate::fmu_harness::*;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::state_machine::State;
use std::ptr;

const H: f64 = 1e-3;

#[test]
fn truncated_and_corrupted_states_are_refused_and_change_nothing() {
    let source = Fmu3::initialized("source", &[], &[], None);
    drive(&source, 1, 0, 20, H);
    let blob = source.serialize(source.get_state());
    let control = drive(&source, 1, 20, 30, H);
    let g = Fmu3::initialized("target", &[("road_source", 2)], &[("v", 31.0)], None);
    drive(&g, 2, 0, 10, H);
    let kept = g.get_state();
    let kept_blob = g.serialize(kept);
    let refuse = |bad: &[u8], what: &str| {
        for into in [ptr::null_mut(), kept] {
            let mut h = into;
            let s = unsafe { fmi3DeserializeFMUState(g.c, bad.as_ptr(), bad.len(), &mut h) };
            assert_eq!(s, ERROR, "{what} was accepted");
            assert_eq!(h, into, "{what}: a refused call changed *FMUState");
            let msg = g.log.last_error();
            assert!(msg.starts_with("fmi3DeserializeFMUState: "), "{what}: {msg}");
            g.log.take();
        }
    };
    for n in 0..blob.len() {
        refuse(&blob[..n], &format!("the state truncated to {n} bytes"));
    }
    for i in 0..blob.len() {
        for bit in [0, 3, 7] {
            let mut b = blob.clone();
            b[i] ^= 1 << bit;
            refuse(&b, &format!("bit {bit} of byte {i} flipped"));
        }
    }
    refuse(&[blob.as_slice(), &[0]].concat(), "a trailing byte");
    assert_eq!(
        g.serialize(kept),
        kept_blob,
        "a refused call changed the state handed out"
    );
    // The intact bytes continue as the instance they came from.
    let mut h = ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, blob.as_ptr(), blob.len(), &mut h) },
        OK
    );
    assert_eq!(unsafe { fmi3SetFMUState(g.c, h) }, OK);
    assert_eq!(g.inst().state(), State::StepMode);
    assert_eq!(drive(&g, 1, 20, 30, H), control);
}

/// FMU states belong to the instance that made them; a pointer it did not hand out (another
/// instance's state, a freed one, garbage) is refused by every FMU-state function and never
/// written through.
#[test]
fn foreign_state_pointers_are_refused_without_being_dereferenced() {
    let a = Fmu3::initialized("a", &[], &[], None);
    let b = Fmu3::initialized("b", &[], &[], None);
    let sa = a.get_state();
    let blob = b.serialize(b.get_state());
    let freed = {
        let mut s = a.get_state();
        let p = s;
        assert_eq!(unsafe { fmi3FreeFMUState(a.c, &mut s) }, OK);
        assert!(s.is_null());
        p
    };
    let mut junk = [0u64; 8];
    let junk_ptr = junk.as_mut_ptr() as fmi3FMUState;
    for p in [sa, freed, junk_ptr, 8 as fmi3FMUState, usize::MAX as fmi3FMUState] {
        unsafe {
            assert_eq!(fmi3SetFMUState(b.c, p), ERROR);
            assert!(b.log.last_error().contains("FMUState"), "{}", b.log.last_error());
            let mut n = 0;
            assert_eq!(fmi3SerializedFMUStateSize(b.c, p, &mut n), ERROR);
            let mut buf = [0u8; 64];
            assert_eq!(fmi3SerializeFMUState(b.c, p, buf.as_mut_ptr(), buf.len()), ERROR);
            assert_eq!(buf, [0u8; 64]);
            let mut q = p;
            assert_eq!(fmi3FreeFMUState(b.c, &mut q), ERROR);
            assert_eq!(q, p);
            // An existing-state argument the instance does not know is refused, not overwritten.
            assert_eq!(fmi3GetFMUState(b.c, &mut q), ERROR);
            assert_eq!(q, p);
            assert_eq!(
                fmi3DeserializeFMUState(b.c, blob.as_ptr(), blob.len(), &mut q),
                ERROR
            );
            assert_eq!(q, p);
        }
    }
    assert_eq!(junk, [0u64; 8], "the FMU wrote through a foreign pointer");
    // The owner still has its state.
    assert_eq!(unsafe { fmi3SetFMUState(a.c, sa) }, OK);
}

/// A state taken before (or after) the simulation restores that state of the state machine,
/// with its parameters, also in another instance.
#[test]
fn a_state_taken_in_any_reachable_state_restores_that_state() {
    let f = Fmu3::new("early");
    let instantiated = f.get_state();
    assert_eq!(f.enter_init(None), OK);
    assert_eq!(f.set("v", 31.0), OK);
    let init = f.get_state();
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, OK);
    drive(&f, 1, 0, 10, H);
    assert_eq!(unsafe { fmi3Terminate(f.c) }, OK);
    let terminated = f.get_state();
    let fresh31 = {
        let g = Fmu3::initialized("fresh", &[], &[("v", 31.0)], None);
        drive(&g, 1, 0, 10, H)
    };
    for (st, want, v) in [
        (init, State::InitializationMode, 31.0),
        (instantiated, State::Instantiated, 20.0),
        (terminated, State::Terminated, 31.0),
    ] {
        assert_eq!(unsafe { fmi3SetFMUState(f.c, st) }, OK);
        assert_eq!(f.inst().state(), want);
        assert_eq!(f.get("v"), v, "{want:?}");
    }
    // Initialization Mode restored: initialization goes on as if never left.
    assert_eq!(unsafe { fmi3SetFMUState(f.c, init) }, OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, OK);
    assert_eq!(drive(&f, 1, 0, 10, H), fresh31);
    // The same through the bytes, in another instance.
    let blob = f.serialize(init);
    let g = Fmu3::new("other");
    let mut h = ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, blob.as_ptr(), blob.len(), &mut h) },
        OK
    );
    assert_eq!(unsafe { fmi3SetFMUState(g.c, h) }, OK);
    assert_eq!(g.inst().state(), State::InitializationMode);
    assert_eq!(unsafe { fmi3ExitInitializationMode(g.c) }, OK);
    assert_eq!(drive(&g, 1, 0, 10, H), fresh31);
}

/// The other direction of robust.rs's FMI 2 state refused by FMI 3: the state code of one
/// edition is no state of the other.
#[test]
fn fmi3_states_are_refused_by_fmi2() {
    use kingpin::fmi::fmi2::exports::*;
    let f = Fmu3::initialized("three", &[], &[], None);
    let blob = f.serialize(f.get_state());
    let two = Fmu2::initialized("fmi2", &[], &[], None);
    let mut st: fmi2FMUstate = ptr::null_mut();
    let s = unsafe { fmi2DeSerializeFMUstate(two.c, blob.as_ptr() as *const fmi2Byte, blob.len(), &mut st) };
    assert_eq!(s, fmi2Error);
    assert!(st.is_null());
}
