//! What both C ABIs share: reading the importer's pointers, choosing the component from the token,
//! and the panic fence around every call.

use std::ffi::{CStr, CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;

use crate::instance::{Core, Instance, Snapshot, Status};
use crate::{controller, plant};

/// A C string the importer passed, or `None` for a null pointer.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string that lives for the call (the FMI contract).
pub unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// A message as a C string (interior NULs replaced, so it can always be passed on).
pub fn c_message(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("no NUL left")
}

/// The array `p[0..n]`, `None` when `p` is null but `n > 0`.
///
/// # Safety
/// When non-null, `p` points to `n` valid elements for the call.
pub unsafe fn array<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null, `n` elements by the caller's contract.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// The writable array `p[0..n]`, `None` when `p` is null but `n > 0`.
///
/// # Safety
/// When non-null, `p` points to `n` writable elements, not aliased during the call.
pub unsafe fn array_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null, `n` writable elements by the caller's contract.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The component whose token is `token`, or an error that names both known tokens.
pub fn core_for_token(token: &str) -> Result<Box<dyn Core>, String> {
    let p = Arc::new(plant::Table::new());
    if p.component.token() == token {
        return Ok(Box::new(plant::PlantCore::new(p)));
    }
    let c = Arc::new(controller::Table::new());
    if c.component.token() == token {
        return Ok(Box::new(controller::ControllerCore::new(c)));
    }
    Err(format!(
        "instantiation token / GUID {token} is neither {}'s {} nor {}'s {}: the modelDescription.xml does not belong to this binary",
        plant::MODEL_IDENTIFIER,
        p.component.token(),
        controller::MODEL_IDENTIFIER,
        c.component.token()
    ))
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on the instance behind `ptr`; a null instance is an error, a panic is caught, logged,
/// and leaves the instance in the error state (a panic must never unwind into the importer).
///
/// # Safety
/// `ptr` is null or an instance made by this library's instantiate function and not yet freed.
pub unsafe fn with_instance(ptr: *mut c_void, function: &str, f: impl FnOnce(&mut Instance) -> Status) -> Status {
    // SAFETY: by the caller's contract `ptr` is null or a live `Box<Instance>` we handed out.
    let Some(instance) = (unsafe { ptr.cast::<Instance>().as_mut() }) else {
        return Status::Error;
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *instance))) {
        Ok(status) => status,
        Err(payload) => {
            let message = format!("internal error (a bug in EcoWalker, please report it): {}", panic_text(&*payload));
            catch_unwind(AssertUnwindSafe(|| instance.fail_hard(function, &message))).unwrap_or(Status::Error)
        }
    }
}

/// Runs `f`, turning a panic into `fallback` (for calls without an instance).
pub fn fenced<R>(fallback: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

/// Hands an instance to the importer.
pub fn into_handle(instance: Instance) -> *mut c_void {
    Box::into_raw(Box::new(instance)).cast()
}

/// Takes an instance back from the importer and drops it.
///
/// # Safety
/// `ptr` is null or an instance from [`into_handle`] that the importer will not use again.
pub unsafe fn free_handle(ptr: *mut c_void) {
    if !ptr.is_null() {
        // SAFETY: made by `into_handle` (Box::into_raw) and given back exactly once (freeInstance).
        let instance = unsafe { Box::from_raw(ptr.cast::<Instance>()) };
        let _ = catch_unwind(AssertUnwindSafe(move || drop(instance)));
    }
}

/// Stores a snapshot in the importer's state slot (reusing the slot's snapshot if it holds one).
///
/// # Safety
/// `slot` points to a writable pointer that is null or a snapshot made by this function.
pub unsafe fn put_snapshot(slot: *mut *mut c_void, snapshot: Snapshot) {
    // SAFETY: `slot` is valid for writes by the caller's contract; a non-null value in it is ours.
    unsafe {
        if let Some(existing) = (*slot).cast::<Snapshot>().as_mut() {
            *existing = snapshot;
        } else {
            *slot = Box::into_raw(Box::new(snapshot)).cast();
        }
    }
}

/// The snapshot behind a state pointer.
///
/// # Safety
/// `state` is null or a snapshot from [`put_snapshot`] not yet freed.
pub unsafe fn snapshot<'a>(state: *mut c_void) -> Option<&'a Snapshot> {
    // SAFETY: null or one of our live snapshots by the caller's contract.
    unsafe { state.cast::<Snapshot>().as_ref() }
}

/// Frees the snapshot in `slot` and nulls the slot.
///
/// # Safety
/// `slot` is null or points to a pointer that is null or one of our live snapshots.
pub unsafe fn free_snapshot(slot: *mut *mut c_void) {
    // SAFETY: as the contract above; the slot is nulled so it cannot be freed twice.
    unsafe {
        if let Some(slot) = slot.as_mut()
            && !slot.is_null()
        {
            drop(Box::from_raw(slot.cast::<Snapshot>()));
            *slot = std::ptr::null_mut();
        }
    }
}
