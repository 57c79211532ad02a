//! The FMU-state calls, once for both standards: get, set, free, size, serialise and deserialise.
//! The C entry points of `fmi2.rs` and `fmi3.rs` only pass their pointers, their function's name (for
//! the messages) and their FMI major version (which the serialised bytes carry and check).

use std::ffi::c_void;

use crate::ffi::{self, array, array_mut};
use crate::instance::{Instance, Status};

/// Saves the instance's state into the importer's slot.
///
/// # Safety
/// `slot` is null or a writable slot (FMI contract).
pub unsafe fn get(i: &mut Instance, function: &str, slot: *mut *mut c_void) -> Status {
    if slot.is_null() {
        return i.fail(function, "the state pointer is null");
    }
    // SAFETY: `slot` is a writable slot, checked non-null.
    unsafe { ffi::put_snapshot(slot, i.snapshot()) };
    Status::Ok
}

/// Restores a saved state.
///
/// # Safety
/// `state` is null or one of this FMU's saved states.
pub unsafe fn set(i: &mut Instance, function: &str, state: *mut c_void) -> Status {
    // SAFETY: the caller's contract.
    match unsafe { ffi::snapshot(state) } {
        Some(s) => {
            i.restore(s);
            Status::Ok
        }
        None => i.fail(function, "the state is null"),
    }
}

/// Frees a saved state and nulls the slot.
///
/// # Safety
/// `slot` is null or a slot holding null or one of this FMU's saved states.
pub unsafe fn free(slot: *mut *mut c_void) -> Status {
    // SAFETY: the caller's contract.
    unsafe { ffi::free_snapshot(slot) };
    Status::Ok
}

/// The size of a saved state's serialised bytes.
///
/// # Safety
/// `state` is null or one of this FMU's saved states; `size` is null or writable.
pub unsafe fn size(i: &mut Instance, function: &str, state: *mut c_void, size: *mut usize, version: u8) -> Status {
    // SAFETY: the caller's contract.
    match unsafe { (ffi::snapshot(state), size.as_mut()) } {
        (Some(s), Some(size)) => {
            *size = Instance::serialize(s, version).len();
            Status::Ok
        }
        _ => i.fail(function, "the state or the size pointer is null"),
    }
}

/// Writes a saved state's serialised bytes into the importer's buffer of `len` bytes.
///
/// # Safety
/// `state` is null or one of this FMU's saved states; `out` is null or holds `len` writable bytes.
pub unsafe fn serialize(
    i: &mut Instance,
    function: &str,
    state: *mut c_void,
    out: *mut u8,
    len: usize,
    version: u8,
) -> Status {
    // SAFETY: the caller's contract.
    let Some(s) = (unsafe { ffi::snapshot(state) }) else {
        return i.fail(function, "the state is null");
    };
    let data = Instance::serialize(s, version);
    // SAFETY: the caller's contract.
    match unsafe { array_mut(out, len) } {
        Some(out) if out.len() >= data.len() => {
            out[..data.len()].copy_from_slice(&data);
            Status::Ok
        }
        _ => i.fail(function, &format!("buffer of {len} bytes is null or smaller than {}", data.len())),
    }
}

/// Reads serialised bytes (checked: component, version, checksum) into a new saved state in `slot`.
///
/// # Safety
/// `bytes` is null or holds `len` readable bytes; `slot` is null or a writable slot.
pub unsafe fn deserialize(
    i: &mut Instance,
    function: &str,
    bytes: *const u8,
    len: usize,
    slot: *mut *mut c_void,
    version: u8,
) -> Status {
    // SAFETY: the caller's contract.
    let Some(data) = (unsafe { array(bytes, len) }) else {
        return i.fail(function, "the serialised state is null");
    };
    if slot.is_null() {
        return i.fail(function, "the state pointer is null");
    }
    match i.deserialize(data, version) {
        Ok(s) => {
            // SAFETY: `slot` is a writable slot, checked non-null.
            unsafe { ffi::put_snapshot(slot, s) };
            Status::Ok
        }
        Err(e) => i.fail(function, &e),
    }
}
