//! A panic inside any of the 70 FMI 3 exports that take an instance becomes fmi3Error, is logged
//! with the function's name, never unwinds into C (Rust aborts the process when an `extern "C"`
//! function unwinds, so a missing guard would kill this test binary), moves that instance to
//! Terminated as every fmi3Error does (§2.3.1) and leaves other instances alone; fmi3SetFMUState
//! or fmi3Reset continue bit for bit. The twin of `tests/fmi2/panic.rs`.
//!
//! The panic is injected through `Instance::panic_in`, which the C API cannot reach (see
//! docs/robustness.md).

use super::calls::valid_call;
use super::state_table::functions;
use crate::fmu_harness::*;
use crate::fuzz_support::fmi::quiet_injected_panics;
use kingpin::fmi::fmi3::exports::*;
use kingpin::fmi::fmi3::state_machine::State;

const H: f64 = 1e-3;

#[test]
fn a_panic_in_any_export_becomes_a_logged_error_of_that_instance_only() {
    quiet_injected_panics();
    let bystander = Fmu3::initialized("bystander", &[], &[], None);
    let reference = Fmu3::initialized("reference", &[], &[], None);
    let fresh = Fmu3::initialized("fresh", &[], &[], None);
    let after_five = {
        drive(&fresh, 1, 0, 5, H);
        drive(&fresh, 1, 5, 10, H)
    };
    let mut n0 = 0;
    for func in functions() {
        let f = Fmu3::initialized("victim", &[], &[], None);
        drive(&f, 1, 0, 5, H);
        let st = f.get_state();
        let blob = f.serialize(st);
        f.log.take();

        f.inst().panic_in = Some(func);
        let s = unsafe { valid_call(f.c, f.inst().time(), func, st, &blob) };
        f.inst().panic_in = None;
        assert_eq!(s, ERROR, "{func}: a panic returned {s}");
        let want = format!("{func}: internal error (panic: injected panic in {func})");
        assert!(
            f.log.last_error().starts_with(&want),
            "{func}: the panic was not logged: {:?}",
            f.log.take()
        );
        assert_eq!(f.inst().state(), State::Terminated, "{func}");
        // In Terminated getting is allowed, stepping is not.
        assert!(f.get("F").is_finite());
        assert_eq!(f.do_step(f.inst().time(), H), ERROR);
        // Back to the state taken before the panic: it continues as if nothing had happened.
        assert_eq!(
            unsafe { fmi3SetFMUState(f.c, st) },
            OK,
            "{func}: {}",
            f.log.last_error()
        );
        assert_eq!(f.inst().state(), State::StepMode);
        assert_eq!(drive(&f, 1, 5, 10, H), after_five, "{func}");
        // fmi3Reset: a fresh instance again.
        assert_eq!(unsafe { fmi3Reset(f.c) }, OK, "{func}: {}", f.log.last_error());
        assert_eq!(f.enter_init(None), OK);
        assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, OK);
        assert_eq!(
            drive(&f, 1, 0, 5, H),
            drive(&Fmu3::initialized("new", &[], &[], None), 1, 0, 5, H)
        );
        // Meanwhile another instance goes on undisturbed.
        assert_eq!(drive(&bystander, 1, n0, 5, H), drive(&reference, 1, n0, 5, H));
        n0 += 5;
    }
}

#[test]
fn a_panic_in_free_instance_does_not_unwind_into_c() {
    quiet_injected_panics();
    let mut f = Fmu3::initialized("free", &[], &[], None);
    let _left = f.get_state();
    f.inst().panic_in = Some("fmi3FreeInstance");
    unsafe { fmi3FreeInstance(f.c) };
    // Reaching this line is the test: an unwinding fmi3FreeInstance would have aborted.
    f.c = std::ptr::null_mut();
}
