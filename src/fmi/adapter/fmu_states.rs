//! The FMU-state functions of both editions (Get, Set, Free, SerializedSize, Serialize,
//! Deserialize) on an instance, with the C arguments as the export received them. A handle is
//! the address of a box the instance keeps: it is only compared with those addresses, never
//! dereferenced, so a freed, foreign or garbage pointer is an error, not a crash.

use super::ffi::slice;
use super::instance::Instance;
use super::states::from_bit;
use super::Standard;
use crate::fmi::fmu_state;
use crate::fmi::slave::{Error, Result, Snapshot};
use std::ffi::c_void;
use std::ptr;

/// A handle as the importer holds it (fmi2FMUstate / fmi3FMUState).
pub type Handle = *mut c_void;

#[cold]
#[inline(never)]
fn null(what: &str) -> Error {
    Error::new(format!("{what} is NULL"))
}

/// Index in `i.fmu_states` of the state behind `s`.
fn own_state<E: Standard>(i: &Instance<E>, s: Handle) -> Result<usize> {
    if s.is_null() {
        return Err(null(E::FMU_STATE));
    }
    i.fmu_states
        .iter()
        .position(|b| ptr::eq(&**b, s as *const Snapshot))
        .ok_or_else(|| {
            Error::new(format!(
                "{} {s:p} was not handed out by this instance (already freed, from another instance, or not an FMU state)",
                E::FMU_STATE
            ))
        })
}

/// Hands out a new FMU state: the box stays in the instance, the importer gets its address.
fn keep_state<E: Standard>(i: &mut Instance<E>, snapshot: Snapshot) -> Handle {
    let b = Box::new(snapshot);
    let handle = &*b as *const Snapshot as Handle;
    i.fmu_states.push(b);
    handle
}

/// GetFMUState: a new state, or one from an earlier call overwritten in place (FMI 2.0
/// §2.1.8); that one is taken out while the instance writes into it and put back (no
/// allocation).
///
/// # Safety
/// `slot` is NULL or points to a readable and writable handle.
pub unsafe fn get<E: Standard>(i: &mut Instance<E>, slot: *mut Handle) -> Result<()> {
    if slot.is_null() {
        return Err(null(E::FMU_STATE));
    }
    // SAFETY: `slot` is not NULL, so by the contract it points to a handle we may read and
    // write; nothing else refers to it during the call.
    let slot = unsafe { &mut *slot };
    if slot.is_null() {
        let snapshot = i.snapshot();
        *slot = keep_state(i, snapshot);
    } else {
        let k = own_state(i, *slot)?;
        let mut b = i.fmu_states.swap_remove(k);
        i.snapshot_into(&mut b);
        i.fmu_states.push(b);
    }
    Ok(())
}

/// SetFMUState.
pub fn set<E: Standard>(i: &mut Instance<E>, handle: Handle) -> Result<()> {
    let k = own_state(i, handle)?;
    let b = i.fmu_states.swap_remove(k);
    let r = i.restore(&b);
    i.fmu_states.push(b);
    r
}

/// FreeFMUState: NULL, or a handle that is NULL, is nothing to free.
///
/// # Safety
/// As [`get`].
pub unsafe fn free<E: Standard>(i: &mut Instance<E>, slot: *mut Handle) -> Result<()> {
    if slot.is_null() {
        return Ok(());
    }
    // SAFETY: as in `get`.
    let slot = unsafe { &mut *slot };
    if slot.is_null() {
        return Ok(());
    }
    let k = own_state(i, *slot)?;
    drop(i.fmu_states.swap_remove(k));
    *slot = ptr::null_mut();
    Ok(())
}

/// SerializedFMUStateSize.
///
/// # Safety
/// `size` is NULL or writable.
pub unsafe fn serialized_size<E: Standard>(i: &Instance<E>, handle: Handle, size: *mut usize) -> Result<()> {
    if size.is_null() {
        return Err(null("size"));
    }
    let k = own_state(i, handle)?;
    let n = fmu_state::serialize(&i.fmu_states[k]).len();
    // SAFETY: `size` is not NULL, so by the contract it is writable.
    unsafe { *size = n };
    Ok(())
}

/// SerializeFMUState into the importer's `size` bytes.
///
/// # Safety
/// `out` is NULL or points to `size` writable bytes.
pub unsafe fn serialize<E: Standard>(
    i: &Instance<E>,
    handle: Handle,
    out: *mut u8,
    size: usize,
) -> Result<()> {
    let k = own_state(i, handle)?;
    let bytes = fmu_state::serialize(&i.fmu_states[k]);
    if out.is_null() {
        return Err(null("serializedState"));
    }
    if size != bytes.len() {
        return Err(Error::new(format!(
            "size = {size}, but the state needs {} bytes ({})",
            bytes.len(),
            E::SERIALIZED_SIZE_FUNCTION
        )));
    }
    // SAFETY: `out` is not NULL, so by the contract it points to `size` writable bytes, and
    // `size` is the length of `bytes`, a buffer of ours that cannot overlap the importer's.
    unsafe { ptr::copy_nonoverlapping(bytes.as_ptr(), out, size) };
    Ok(())
}

/// DeserializeFMUState: into a new state, or into the one `*slot` holds, which must be this
/// instance's (checked before the data is read).
///
/// # Safety
/// `slot` is NULL or points to a handle; `data` is NULL or points to `size` bytes.
pub unsafe fn deserialize<E: Standard>(
    i: &mut Instance<E>,
    data: *const u8,
    size: usize,
    slot: *mut Handle,
) -> Result<()> {
    if slot.is_null() {
        return Err(null(E::FMU_STATE));
    }
    if data.is_null() {
        return Err(null("serializedState"));
    }
    // SAFETY: as in `get`.
    let slot = unsafe { &mut *slot };
    let reuse = if slot.is_null() {
        None
    } else {
        Some(own_state(i, *slot)?)
    };
    // SAFETY: `data` is not NULL, so by the contract it points to `size` bytes, unchanged
    // during the call.
    let bytes = unsafe { slice(data, size) };
    let snapshot =
        fmu_state::deserialize(bytes, |b| from_bit::<E::State>(b).is_some()).map_err(Error::new)?;
    match reuse {
        None => *slot = keep_state(i, snapshot),
        Some(k) => *i.fmu_states[k] = snapshot,
    }
    Ok(())
}
