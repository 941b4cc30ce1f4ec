//! The C side shared by both editions' exports: the panic guard every export runs in, C
//! strings and arrays, NULL checks. Each export converts its own arguments with these and
//! calls its edition's [`Instance`].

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

impl<E: Standard> Instance<E> {
    /// Runs `f` on the instance behind `c` after the state check, inside a panic guard.
    ///
    /// # Safety
    /// `c` is NULL or an instance of this edition that the importer has not freed.
    #[inline(always)]
    pub unsafe fn guarded(
        c: *mut c_void,
        func: &'static str,
        allowed: u32,
        f: impl FnOnce(&mut Self) -> Result<()>,
    ) -> c_int {
        Self::guarded_status(c, func, allowed, |i| f(i).map(|()| OK))
    }

    /// As [`Self::guarded`], for functions that may succeed with another status than OK.
    ///
    /// The success path is all that is inlined into each export: the NULL check, the panic
    /// guard, the state bit test and the call. Logging a call, the "Illegal call sequence"
    /// message, logging an error and reporting a panic are out of line and only run when
    /// needed.
    ///
    /// # Safety
    /// As [`Self::guarded`].
    #[inline(always)]
    pub unsafe fn guarded_status(
        c: *mut c_void,
        func: &'static str,
        allowed: u32,
        f: impl FnOnce(&mut Self) -> Result<c_int>,
    ) -> c_int {
        if c.is_null() {
            return ERROR;
        }
        let inst = &mut *(c as *mut Self);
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
    /// As [`Self::guarded`].
    pub unsafe fn free(c: *mut c_void, func: &'static str) {
        if c.is_null() {
            return;
        }
        let _ = catch_unwind(AssertUnwindSafe(|| {
            let inst = Box::from_raw(c as *mut Self);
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
            let loc = lossy(resources).unwrap_or(Cow::Borrowed("NULL"));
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
    match cstr(token) {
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
/// `p` is NULL or a NUL-terminated string.
pub unsafe fn cstr<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

/// A C string kept even if it is not UTF-8 (lossily); None when NULL.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
pub unsafe fn lossy<'a>(p: *const c_char) -> Option<Cow<'a, str>> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy())
    }
}

/// A slice from a C array, empty when n == 0 (the pointer may then be NULL).
///
/// # Safety
/// For n > 0, `p` points to n values.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if n == 0 {
        &[]
    } else {
        std::slice::from_raw_parts(p, n)
    }
}

/// As [`slice`], writable.
///
/// # Safety
/// For n > 0, `p` points to n writable values.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> &'a mut [T] {
    if n == 0 {
        &mut []
    } else {
        std::slice::from_raw_parts_mut(p, n)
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
