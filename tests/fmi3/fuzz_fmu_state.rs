//! The fuzzer's calls of the six FMU-state functions: random handles (its own, NULL, another
//! instance's, junk, wild) and serialized states (seen, mutated, random, FMI 2 ones), and the
//! bookkeeping of what each handle holds, with what a success implies.

use super::fuzz::{Fuzzer, Held, Outcome};
use crate::fmu_harness::*;
use crate::fuzz_support::fmi::*;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::state_machine::State;
use std::ptr;

impl Fuzzer {
    /// fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState, fmi3SerializedFMUStateSize,
    /// fmi3SerializeFMUState or fmi3DeserializeFMUState on `c` (the instance of `slot`, or
    /// NULL), called in state `before`.
    pub(super) unsafe fn fmu_state_call(
        &mut self,
        func: &'static str,
        slot: usize,
        c: fmi3Instance,
        before: State,
    ) -> Outcome {
        match func {
            "fmi3GetFMUState" => self.get_fmu_state(slot, c, before),
            "fmi3SetFMUState" => {
                let (st, own) = self.state_arg(slot);
                let target = held(&self.slots[slot].states, st);
                let s = fmi3SetFMUState(c, st);
                if s == OK {
                    assert!(own, "fmi3SetFMUState accepted a state it did not hand out");
                    let held = target.expect("own");
                    self.slots[slot].stop = held.stop;
                    return Outcome {
                        status: s,
                        next: Some(held.state),
                    };
                }
                Outcome::of(s)
            }
            "fmi3FreeFMUState" => {
                let (mut st, own) = self.state_arg(slot);
                let was = st;
                let outer_null = self.rng.chance(0.03);
                let s = if outer_null {
                    fmi3FreeFMUState(c, ptr::null_mut())
                } else {
                    fmi3FreeFMUState(c, &mut st)
                };
                let armed = !c.is_null() && self.slots[slot].fmu.inst().panic_in.is_some();
                // "If a NULL pointer is provided, the call is ignored."
                if !c.is_null() && !armed && (outer_null || was.is_null()) {
                    assert_eq!(s, OK, "fmi3FreeFMUState(NULL) was not ignored");
                }
                let states = &mut self.slots[slot].states;
                record_freed(states, func, s == OK, outer_null, (was, st, own));
                Outcome::of(s)
            }
            "fmi3SerializedFMUStateSize" => {
                let (st, own) = self.state_arg(slot);
                let mut n = 0usize;
                let p = out_or_null(&mut self.rng, std::slice::from_mut(&mut n));
                let s = fmi3SerializedFMUStateSize(c, st, p);
                assert!(
                    s != OK || (own && n > 0),
                    "fmi3SerializedFMUStateSize of {st:?}: {n}"
                );
                Outcome::of(s)
            }
            "fmi3SerializeFMUState" => self.serialize(slot, c),
            "fmi3DeserializeFMUState" => self.deserialize(slot, c),
            other => panic!("{other} is no FMU-state function"),
        }
    }

    unsafe fn get_fmu_state(&mut self, slot: usize, c: fmi3Instance, before: State) -> Outcome {
        let (mut st, own) = if self.rng.chance(0.5) {
            (ptr::null_mut(), false)
        } else {
            self.state_arg(slot)
        };
        let was = st;
        let s = if self.rng.chance(0.02) {
            fmi3GetFMUState(c, ptr::null_mut())
        } else {
            fmi3GetFMUState(c, &mut st)
        };
        assert!(
            s != OK || was.is_null() || own,
            "fmi3GetFMUState accepted a foreign state"
        );
        let sl = &mut self.slots[slot];
        let stop = sl.stop;
        let holds = || Held { state: before, stop };
        record_handed_out(&mut sl.states, "fmi3GetFMUState", s == OK, was, st, holds);
        Outcome::of(s)
    }

    unsafe fn serialize(&mut self, slot: usize, c: fmi3Instance) -> Outcome {
        let (st, own) = self.state_arg(slot);
        let target = held(&self.slots[slot].states, st);
        let mut n = 0usize;
        if !c.is_null() && own && self.slots[slot].fmu.inst().panic_in.is_none() {
            // FMU state functions are allowed in every state (§2.3.1).
            assert_eq!(fmi3SerializedFMUStateSize(c, st, &mut n), OK);
            self.slots[slot].fmu.log.take();
        }
        if self.rng.chance(0.1) {
            n = self.rng.below(1000);
        }
        let mut buf = vec![0u8; n];
        let p = out_or_null(&mut self.rng, &mut buf);
        let s = fmi3SerializeFMUState(c, st, p, n);
        if s == OK {
            let holds = target.expect("serialized a state the instance handed out");
            self.blobs.keep(&mut self.rng, buf, holds);
        }
        Outcome::of(s)
    }

    unsafe fn deserialize(&mut self, slot: usize, c: fmi3Instance) -> Outcome {
        let fmi2 = self.rng.chance(0.05);
        let (b, holds) = if fmi2 {
            (self.fmi2_blob.clone(), None)
        } else {
            self.blobs.pick(&mut self.rng)
        };
        let (mut st, _) = if self.rng.chance(0.6) {
            (ptr::null_mut(), false)
        } else {
            self.state_arg(slot)
        };
        let was = st;
        let p = if self.rng.chance(0.03) {
            ptr::null()
        } else {
            b.as_ptr()
        };
        let s = fmi3DeserializeFMUState(c, p, b.len(), &mut st);
        assert!(
            s != OK || !fmi2,
            "fmi3DeserializeFMUState accepted an FMI 2 state"
        );
        // A mutated blob that still passes every check holds what its header says.
        let holds = || {
            holds.unwrap_or_else(|| Held {
                state: State::from_bit(state_code(&b)).expect("an FMI 3 state code"),
                stop: None,
            })
        };
        let states = &mut self.slots[slot].states;
        record_handed_out(states, "fmi3DeserializeFMUState", s == OK, was, st, holds);
        Outcome::of(s)
    }
}
