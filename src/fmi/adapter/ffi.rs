//! The C side shared by both editions' exports: the panic guard every export runs in, C
//! strings and arrays, NULL checks. Each export converts its own arguments with these and
//! calls its edition's [`Instance`].
//!
//! # The importer's contract
//!
//! Every `unsafe` block of the FMI edge rests on what the standard asks of the importer (FMI 2.0
//! §2.1, and FMI 3.0 in its description of each function) and on nothing else:
//! - an instance argument is NULL or a handle that this edition's instantiation returned and
//!   its FreeInstance has not freed, and one instance is not called from two threads at once;
//! - an array argument with a length `n` points to `n` values (it may be NULL when `n` = 0);
//!   an output array is writable and not read by the importer during the call;
//! - a string argument is NULL or NUL-terminated, and stays unchanged during the call;
//! - a single output argument (a status, a time, an FMU-state slot) is NULL or writable.
//!
//! The code checks what it can: NULL handles and pointers are refused (or, where the standard
//! allows them, ignored) before anything is read or written. What it cannot check (that a
//! non-NULL pointer is valid, that a length is right) is the contract, and each `SAFETY`
//! comment says which clause its block relies on.

use super::instance::Instance;
use super::Standard;
use crate::fmi::model_description::guid;
use crate::fmi::slave::{Error, Result, Status};
use std::borrow::Cow;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The status of a successful call (fmi2OK / fmi3OK).
const OK: c_int = Status::Ok as c_int;
/// The status of a refused or failed call (fmi2Error / fmi3Error).
const ERROR: c_int = Status::Error as c_int;

/// The instance behind an export's instance argument `$c` (`None` for NULL), for
/// [`Instance::guarded`]. Only for an export's own argument: its contract is the importer's.
macro_rules! instance {
    ($c:expr) => {
        // SAFETY: `$c` is the instance argument of the export this expands in: NULL or a live
        // instance of this edition that no other call uses at the same time (the importer's
        // contract, module docs of `adapter::ffi`).
        unsafe { $crate::fmi::adapter::instance::Instance::from_handle($c) }
    };
}
pub(crate) use instance;

impl<E: Standard> Instance<E> {
    /// The instance behind an importer's handle; `None` for NULL.
    ///
    /// # Safety
    /// `c` is NULL or a handle from [`Self::into_handle`] of this edition that [`Self::free`]
    /// has not freed, and no other reference to that instance is live for `'a`.
    #[inline(always)]
    pub unsafe fn from_handle<'a>(c: *mut c_void) -> Option<&'a mut Self> {
        // SAFETY: by the contract a non-NULL `c` is the address of the live `Box<Self>` that
        // `into_handle` leaked (so aligned and initialized), borrowed by no one else.
        unsafe { (c as *mut Self).as_mut() }
    }

    /// Runs `f` on the instance (`None`: a NULL handle, refused with fmi2Error / fmi3Error and
    /// nothing to log through) after the state check, inside a panic guard.
    #[inline(always)]
    pub fn guarded(
        inst: Option<&mut Self>,
        func: &'static str,
        allowed: u32,
        f: impl FnOnce(&mut Self) -> Result<()>,
    ) -> c_int {
        Self::guarded_status(inst, func, allowed, |i| f(i).map(|()| OK))
    }

    /// As [`Self::guarded`], for functions that may succeed with another status than OK.
    ///
    /// The success path is all that is inlined into each export: the NULL check, the panic
    /// guard, the state bit test and the call. Logging a call, the "Illegal call sequence"
    /// message, logging an error and reporting a panic are out of line and only run when
    /// needed.
    #[inline(always)]
    pub fn guarded_status(
        inst: Option<&mut Self>,
        func: &'static str,
        allowed: u32,
        f: impl FnOnce(&mut Self) -> Result<c_int>,
    ) -> c_int {
        let Some(inst) = inst else {
            return ERROR;
        };
        let r = catch_unwind(AssertUnwindSafe(|| {
            if inst.panic_in.is_some() && inst.panic_in == Some(func) {
                panic!("injected panic in {func}");
            }
            if inst.log_calls() {
                inst.log_call(func);
            }
            inst.check_state(allowed)?;
            f(inst)
        }));
        match r {
            Ok(Ok(status)) => status,
            Ok(Err(e)) => inst.report_error(func, e),
            Err(p) => inst.report_panic(func, p),
        }
    }

    #[cold]
    #[inline(never)]
    fn log_call(&self, func: &str) {
        self.log(Status::Ok, "logCalls", func);
    }

    #[cold]
    #[inline(never)]
    fn report_error(&mut self, func: &str, e: Error) -> c_int {
        if let Some(s) = E::AFTER_ERROR {
            self.set_state(s);
        }
        self.log_error(&e.render(func));
        ERROR
    }

    #[cold]
    #[inline(never)]
    fn report_panic(&mut self, func: &str, p: Box<dyn std::any::Any + Send>) -> c_int {
        let msg = format!(
            "{func}: internal error (panic: {}); {}",
            panic_text(p.as_ref()),
            E::AFTER_PANIC_TEXT
        );
        let _ = catch_unwind(AssertUnwindSafe(|| {
            self.set_state(E::AFTER_PANIC);
            self.log_error(&msg);
        }));
        ERROR
    }

    /// FreeInstance (`func`): the instance with the FMU states it still holds (the standard:
    /// it frees all memory the instance allocated).
    ///
    /// # Safety
    /// As [`Self::from_handle`]; the importer does not use `c` afterwards.
    pub unsafe fn free(c: *mut c_void, func: &'static str) {
        if c.is_null() {
            return;
        }
        let _ = catch_unwind(AssertUnwindSafe(|| {
            // SAFETY: `c` is not NULL, so by the contract it is the pointer `into_handle` got
            // from `Box::into_raw`, not freed and not used again: the box is taken back once.
            let inst = unsafe { Box::from_raw(c as *mut Self) };
            if inst.panic_in == Some(func) {
                panic!("injected panic in {func}"); // unwinding drops `inst`
            }
            drop(inst)
        }));
    }

    /// The handle the importer gets for a new instance.
    pub fn into_handle(self) -> *mut c_void {
        Box::into_raw(Box::new(self)) as *mut c_void
    }

    /// Logs "`func`: `name`, resources at `resources`" when calls are logged (the resources
    /// are not needed: they may be NULL or anything).
    ///
    /// # Safety
    /// `resources` is NULL or a NUL-terminated string.
    pub unsafe fn log_instantiated(&self, func: &str, resources: *const c_char) {
        if self.log_calls() {
            // SAFETY: `resources` is NULL or NUL-terminated (this function's contract).
            let loc = unsafe { lossy(resources) }.unwrap_or(Cow::Borrowed("NULL"));
            let name = &self.name;
            self.log(
                Status::Ok,
                "logCalls",
                &format!("{func}: {name}, resources at {loc}"),
            );
        }
    }
}

/// "`arg` = ... does not match the `noun` of this binary ..." unless `token` is this build's
/// GUID.
///
/// # Safety
/// `token` is NULL or a NUL-terminated string.
pub unsafe fn check_guid(token: *const c_char, arg: &str, noun: &str) -> std::result::Result<(), String> {
    // SAFETY: `token` is NULL or NUL-terminated (this function's contract).
    match unsafe { cstr(token) } {
        Some(g) if g == guid() => Ok(()),
        g => Err(format!(
            "{arg} = {:?} does not match the {noun} {} of this binary (modelDescription.xml and binary from different builds?)",
            g.unwrap_or("NULL"),
            guid()
        )),
    }
}

/// A C string for the importer (a NUL inside is written as `\0`).
pub fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs removed")
}

/// A C string as UTF-8; None when NULL or not UTF-8.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string that stays unchanged for `'a`.
pub unsafe fn cstr<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: `p` is not NULL, so by the contract it is NUL-terminated and unchanged for
        // `'a`.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// A C string kept even if it is not UTF-8 (lossily); None when NULL.
///
/// # Safety
/// As [`cstr`].
pub unsafe fn lossy<'a>(p: *const c_char) -> Option<Cow<'a, str>> {
    if p.is_null() {
        None
    } else {
        // SAFETY: as in `cstr`.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy())
    }
}

/// A slice from a C array, empty when n == 0 (the pointer may then be NULL).
///
/// # Safety
/// For n > 0, `p` points to n initialized values that nothing writes for `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if n == 0 {
        &[]
    } else {
        // SAFETY: n > 0, so by the contract `p` is a C array of n values of T: not NULL,
        // aligned, one allocation (hence n·size_of::<T>() ≤ isize::MAX), unchanged for `'a`.
        unsafe { std::slice::from_raw_parts(p, n) }
    }
}

/// As [`slice`], writable: an importer's output array. `T` is a plain number type (`Copy`: no
/// drop runs when a value is overwritten), so a buffer the importer has not initialized is
/// only written through the slice, never read.
///
/// # Safety
/// For n > 0, `p` points to n writable values that nothing else reads or writes for `'a`.
pub unsafe fn slice_mut<'a, T: Copy>(p: *mut T, n: usize) -> &'a mut [T] {
    if n == 0 {
        &mut []
    } else {
        // SAFETY: as in `slice`, and the array is ours alone for `'a` (the importer does not
        // touch an output array before the call returns).
        unsafe { std::slice::from_raw_parts_mut(p, n) }
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> &str {
    p.downcast_ref::<&str>()
        .copied()
        .or_else(|| p.downcast_ref::<String>().map(|s| s.as_str()))
        .unwrap_or("(no message)")
}

/// Returns "`what` is NULL" from the enclosing closure when a pointer is NULL but needed (for
/// `n` > 0 values).
macro_rules! need {
    ($p:expr, $n:expr, $what:literal) => {
        if $n > 0 && $p.is_null() {
            return Err($crate::fmi::adapter::ffi::null_pointer(concat!(
                $what, " is NULL"
            )));
        }
    };
}
pub(crate) use need;

#[cold]
#[inline(never)]
pub fn null_pointer(message: &'static str) -> Error {
    Error::new(message)
}
