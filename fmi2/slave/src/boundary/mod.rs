//! The C boundary: the only module of the layer with `unsafe` code (the
//! crate denies `unsafe_code` everywhere else).
//!
//! Each exported FMI function is a thin `extern "C"` shim, generated per
//! model by [`export_fmu!`](crate::export_fmu) (in `export`), that calls one
//! generic function here. These decode the C arguments (null checks,
//! slices, strings), find the instance, and hand over to the safe
//! [`Instance`] methods inside `catch_unwind`, so that no panic unwinds into
//! the master. `testing` (feature `testing`) drives models in process
//! through the same functions.

mod export;
pub mod kept;
#[cfg(feature = "testing")]
pub mod testing;

use crate::instance::{Fail, Instance, LogSink, Status, StatusKind};
use crate::model::Model;
use crate::resource::resource_path;
use crate::state::Call;
use fmi2_schema::c_api::*;
use std::ffi::{CStr, CString, c_char};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Marks memory that this layer allocated as an instance or FMU state, so
/// that a wrong pointer from the master is refused instead of used.
const INSTANCE_TAG: u64 = u64::from_le_bytes(*b"FMI2INST");
const STATE_TAG: u64 = u64::from_le_bytes(*b"FMI2STAT");

/// What an `fmi2Component` points to. `repr(C)` with the tag first, so
/// that checking a foreign pointer reads only its first eight bytes.
#[repr(C)]
struct Component<M: Model> {
    tag: u64,
    instance: Instance<M>,
    /// The FMU states this instance handed out and that are not freed yet:
    /// only these are accepted as its states (a foreign pointer is refused
    /// without being read), and fmi2FreeInstance frees those left over.
    states: Vec<*mut StateBox>,
}

/// What an `fmi2FMUstate` points to: a state in its sealed byte form.
#[repr(C)]
struct StateBox {
    tag: u64,
    bytes: Vec<u8>,
}

fn to_c(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2OK,
        Status::Warning => fmi2Warning,
        Status::Discard => fmi2Discard,
        Status::Error => fmi2Error,
        Status::Fatal => fmi2Fatal,
    }
}

/// The master's logger callback.
struct CLogger {
    logger: unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

// SAFETY: the environment pointer is opaque to us and only handed back to
// the master's own logger. FMI 2.0 lets instances be used from any thread as
// long as one instance is not used concurrently, which `&mut` access ensures.
unsafe impl Send for CLogger {}

impl LogSink for CLogger {
    fn log(&self, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: `logger` is the non-null function the master registered;
        // every string is NUL-terminated and outlives the call. The message
        // goes through "%s" so that '%' in it is never read as a format.
        unsafe {
            (self.logger)(self.environment, self.instance_name.as_ptr(), to_c(status), category.as_ptr(), c"%s".as_ptr(), message.as_ptr())
        }
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> &str {
    payload.downcast_ref::<&str>().copied().or_else(|| payload.downcast_ref::<String>().map(String::as_str)).unwrap_or("unknown")
}

/// A C string argument, `None` for NULL or invalid UTF-8.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string valid for the call.
unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// A C array argument as a slice: `Some(&[])` when `n == 0` (the pointer may
/// then be NULL), `None` when the pointer is NULL or `n` is impossibly large.
///
/// # Safety
/// If non-null, `p` points to `n` initialised elements valid for the call.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-null, aligned and `n` elements long by the caller's contract.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// As [`slice`], for writable memory not aliased during the call.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-null, aligned, `n` elements, exclusively ours for the call.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// Finds the instance behind `c` and runs `body` under the state machine,
/// catching panics.
///
/// # Safety
/// `c` is NULL or a pointer returned by [`instantiate`] for the same model
/// and not yet freed.
unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    call: Call,
    args: fmt::Arguments<'_>,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, Fail>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { with_component::<M>(c, call, args, |i, _| body(i)) }
}

/// As [`with_instance`], with the instance's list of FMU states.
///
/// # Safety
/// As for [`with_instance`].
unsafe fn with_component<M: Model>(
    c: fmi2Component,
    call: Call,
    args: fmt::Arguments<'_>,
    body: impl FnOnce(&mut Instance<M>, &mut Vec<*mut StateBox>) -> Result<Status, Fail>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: by the contract, `c` came from `Box::into_raw` of a
    // `Component<M>` in `instantiate`. The tag is the first field
    // (`repr(C)`), so the check reads only the first eight bytes of a
    // foreign pointer before refusing it.
    if unsafe { (c as *const u64).read() } != INSTANCE_TAG {
        return fmi2Error;
    }
    // SAFETY: the tag says it is one of our components (see above).
    let component = unsafe { &mut *(c as *mut Component<M>) };
    let (instance, states) = (&mut component.instance, &mut component.states);
    match catch_unwind(AssertUnwindSafe(|| instance.run(call, args, |i| body(i, states)))) {
        Ok(status) => to_c(status),
        Err(payload) => {
            let text = panic_text(payload.as_ref()).to_owned();
            let _ = catch_unwind(AssertUnwindSafe(|| instance.enter_fatal(call, &text)));
            fmi2Fatal
        }
    }
}

fn null_argument<M: Model>(i: &mut Instance<M>, call: Call, name: &str) -> Result<Status, Fail> {
    Err(i.fail(call, format_args!("argument `{name}` is NULL")))
}

// ------------------------------------------------------------------------
// The functions behind the exported symbols. All are `unsafe` because the
// master's pointers must satisfy the FMI 2.0 contract; each checks what can
// be checked (NULL, the instance tag, sizes).

pub fn get_types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> *const c_char {
    VERSION.as_ptr()
}

/// # Safety
/// FMI 2.0 contract of fmi2Instantiate.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    kept::busy();
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `functions` is NULL or points to the master's callbacks.
        let callbacks = unsafe { functions.as_ref() };
        let Some(logger) = callbacks.and_then(|f| f.logger) else {
            eprintln!("fmi2Instantiate: no logger callback given; refusing to instantiate");
            return std::ptr::null_mut();
        };
        let environment = callbacks.map_or(std::ptr::null_mut(), |f| f.componentEnvironment);
        // SAFETY: strings from the master are NULL or NUL-terminated.
        let name = unsafe { c_str(instance_name) };
        let sink = CLogger { logger, environment, instance_name: CString::new(name.unwrap_or("")).unwrap_or_default() };
        let refuse = |why: fmt::Arguments<'_>| {
            let mut buf = crate::log::MessageBuffer::new();
            sink.log(Status::Error, c"logStatusError", buf.format(format_args!("fmi2Instantiate: {why}")));
            std::ptr::null_mut()
        };
        if name.is_none_or(|n| n.trim().is_empty()) {
            return refuse(format_args!("instanceName is NULL, empty, blank or not UTF-8"));
        }
        if fmu_type != fmi2CoSimulation {
            return refuse(format_args!("fmuType = {fmu_type}: this FMU supports only co-simulation (fmi2CoSimulation = 1)"));
        }
        // SAFETY: as above.
        let location = unsafe { c_str(resource_location) };
        let resource_dir = resource_path(location);
        let info = match M::info(resource_dir.as_deref()) {
            Ok(info) => info,
            Err(why) => return refuse(format_args!("{why}")),
        };
        let expected = crate::guid::guid(info);
        // SAFETY: as above.
        match unsafe { c_str(guid) } {
            Some(g) if g == expected => {}
            Some(g) => return refuse(format_args!("GUID {g} does not match this FMU's GUID {expected}")),
            None => return refuse(format_args!("fmuGUID is NULL or not UTF-8")),
        }
        let shown = format!("{resource_dir:?}");
        let mut instance = Instance::<M>::new(info, Box::new(sink), logging_on != fmi2False, resource_dir);
        instance.log(Status::Ok, crate::log::Category::Calls, format_args!("fmi2Instantiate: resources at {shown} (from {location:?})"));
        Box::into_raw(Box::new(Component { tag: INSTANCE_TAG, instance, states: Vec::new() })) as fmi2Component
    }));
    let c = result.unwrap_or(std::ptr::null_mut());
    if c.is_null() {
        kept::idle();
    }
    c
}

/// # Safety
/// `c` is NULL or a live instance of this model; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    // SAFETY: forwarded contract; the body only checks the state.
    let status = unsafe { with_instance::<M>(c, Call::FreeInstance, format_args!(""), |_| Ok(Status::Ok)) };
    if status == fmi2OK {
        // SAFETY: `c` is a live `Component<M>` (checked by `with_instance`)
        // created by `Box::into_raw`; the master must not use it again.
        let component = unsafe { Box::from_raw(c as *mut Component<M>) };
        let _ = catch_unwind(AssertUnwindSafe(move || {
            let mut component = component;
            component.tag = 0;
            // The FMU states the master did not free (the standard: free
            // all memory of the instance).
            for s in component.states.drain(..) {
                // SAFETY: every pointer in the list came from
                // `Box::into_raw` and is removed from it when freed.
                drop(unsafe { Box::from_raw(s) });
            }
            drop(component);
        }));
        kept::idle();
    }
}

/// # Safety
/// FMI 2.0 contract of fmi2SetDebugLogging.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let call = Call::SetDebugLogging;
    // SAFETY: `c` per contract; `categories` holds `n` C strings.
    unsafe {
        with_instance::<M>(c, call, format_args!("loggingOn={logging_on}, nCategories={n}"), |i| {
            let Some(ptrs) = slice(categories, n) else { return null_argument(i, call, "categories[]") };
            let mut names = Vec::with_capacity(n);
            for (k, &p) in ptrs.iter().enumerate() {
                match c_str(p) {
                    Some(s) => names.push(s),
                    None => return Err(i.fail(call, format_args!("categories[{k}] is NULL or not UTF-8"))),
                }
            }
            i.set_debug_logging(logging_on != fmi2False, &names)
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    let args = format_args!(
        "toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start}, stopTimeDefined={stop_defined}, stopTime={stop}"
    );
    // SAFETY: `c` per contract; no other pointers.
    unsafe {
        with_instance::<M>(c, Call::SetupExperiment, args, |i| {
            i.setup_experiment((tolerance_defined != fmi2False).then_some(tolerance), start, (stop_defined != fmi2False).then_some(stop))
        })
    }
}

/// # Safety
/// `c` is NULL or a live instance of this model.
pub unsafe fn simple<M: Model>(c: fmi2Component, call: Call) -> fmi2Status {
    // SAFETY: `c` per contract; no other pointers.
    unsafe {
        with_instance::<M>(c, call, format_args!(""), |i| match call {
            Call::EnterInitializationMode => i.enter_initialization_mode(),
            Call::ExitInitializationMode => i.exit_initialization_mode(),
            Call::Terminate => i.terminate(),
            Call::Reset => i.reset(),
            // CancelStep is only legal in stepInProgress, which this
            // synchronous layer never enters; the state check refuses it.
            _ => Err(i.fail(call, format_args!("not callable"))),
        })
    }
}

/// The safe reader behind fmi2GetReal/Integer/Boolean.
pub type Getter<M, T> = fn(&mut Instance<M>, &[u32], &mut [T]) -> Result<Status, Fail>;
/// The safe writer behind fmi2SetReal/Integer/Boolean.
pub type Setter<M, T> = fn(&mut Instance<M>, &[u32], &[T]) -> Result<Status, Fail>;

/// # Safety
/// FMI 2.0 contract of fmi2GetReal/Integer/Boolean.
pub unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: Getter<M, T>,
) -> fmi2Status {
    // SAFETY: `c` per contract; `vr` and `value` hold `nvr` elements.
    unsafe {
        with_instance::<M>(c, call, format_args!("nvr={nvr}"), |i| {
            let Some(vrs) = slice(vr, nvr) else { return null_argument(i, call, "vr[]") };
            let Some(out) = slice_mut(value, nvr) else { return null_argument(i, call, "value[]") };
            get(i, vrs, out)
        })
    }
}

/// # Safety
/// FMI 2.0 contract of fmi2SetReal/Integer/Boolean.
pub unsafe fn set_values<M: Model, T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    set: Setter<M, T>,
) -> fmi2Status {
    // SAFETY: `c` per contract; `vr` and `value` hold `nvr` elements.
    unsafe {
        with_instance::<M>(c, call, format_args!("nvr={nvr}"), |i| {
            let Some(vrs) = slice(vr, nvr) else { return null_argument(i, call, "vr[]") };
            let Some(vals) = slice(value, nvr) else { return null_argument(i, call, "value[]") };
            set(i, vrs, vals)
        })
    }
}

/// # Safety
/// FMI 2.0 contract of fmi2GetString: `vr` holds `nvr` value references and
/// `value` room for `nvr` string pointers.
pub unsafe fn get_strings<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    let call = Call::GetString;
    // SAFETY: `c` per contract; `vr` and `value` hold `nvr` elements.
    unsafe {
        with_instance::<M>(c, call, format_args!("nvr={nvr}"), |i| {
            let Some(vrs) = slice(vr, nvr) else { return null_argument(i, call, "vr[]") };
            let Some(out) = slice_mut(value, nvr) else { return null_argument(i, call, "value[]") };
            // The pointers stay valid while the instance lives and the value
            // is not set again, as the standard asks of the FMU.
            i.get_string(vrs, |k, s| out[k] = s.as_ptr())
        })
    }
}

/// # Safety
/// FMI 2.0 contract of fmi2SetString: `vr` and `value` hold `nvr` elements,
/// each value a NUL-terminated string.
pub unsafe fn set_strings<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
    let call = Call::SetString;
    // SAFETY: `c` per contract; the arrays hold `nvr` elements; every string
    // is checked for NULL and UTF-8 before use.
    unsafe {
        with_instance::<M>(c, call, format_args!("nvr={nvr}"), |i| {
            let Some(vrs) = slice(vr, nvr) else { return null_argument(i, call, "vr[]") };
            let Some(ptrs) = slice(value, nvr) else { return null_argument(i, call, "value[]") };
            let mut texts = Vec::with_capacity(nvr);
            for (k, &p) in ptrs.iter().enumerate() {
                match c_str(p) {
                    Some(s) => texts.push(s),
                    None => return Err(i.fail(call, format_args!("value[{k}] is NULL or not UTF-8"))),
                }
            }
            i.set_string(vrs, &texts)
        })
    }
}

/// # Safety
/// FMI 2.0 contract of fmi2DoStep.
pub unsafe fn do_step<M: Model>(c: fmi2Component, t: fmi2Real, h: fmi2Real, _no_set_prior: fmi2Boolean) -> fmi2Status {
    // SAFETY: `c` per contract; no other pointers.
    unsafe { with_instance::<M>(c, Call::DoStep, format_args!("t={t}, h={h}"), |i| i.do_step(t, h)) }
}

/// # Safety
/// FMI 2.0 contract of fmi2SetRealInputDerivatives.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let call = Call::SetRealInputDerivatives;
    // SAFETY: `c` per contract; the arrays hold `nvr` elements.
    unsafe {
        with_instance::<M>(c, call, format_args!("nvr={nvr}"), |i| {
            let Some(vrs) = slice(vr, nvr) else { return null_argument(i, call, "vr[]") };
            let Some(orders) = slice(order, nvr) else { return null_argument(i, call, "order[]") };
            let Some(vals) = slice(value, nvr) else { return null_argument(i, call, "value[]") };
            i.set_real_input_derivatives(vrs, orders, vals)
        })
    }
}

/// # Safety
/// FMI 2.0 contract of fmi2GetRealOutputDerivatives.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let call = Call::GetRealOutputDerivatives;
    // SAFETY: `c` per contract; the arrays hold `nvr` elements.
    unsafe {
        with_instance::<M>(c, call, format_args!("nvr={nvr}"), |i| {
            let Some(vrs) = slice(vr, nvr) else { return null_argument(i, call, "vr[]") };
            if slice(order, nvr).is_none() {
                return null_argument(i, call, "order[]");
            }
            if slice_mut(value, nvr).is_none() {
                return null_argument(i, call, "value[]");
            }
            i.get_real_output_derivatives(vrs)
        })
    }
}

/// # Safety
/// `c` is NULL or a live instance of this model.
pub unsafe fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` per contract; the arrays are not read.
    unsafe { with_instance::<M>(c, Call::GetDirectionalDerivative, format_args!(""), |i| i.get_directional_derivative()) }
}

#[allow(non_upper_case_globals)]
fn status_kind(kind: fmi2StatusKind) -> Option<StatusKind> {
    match kind {
        fmi2DoStepStatus => Some(StatusKind::DoStepStatus),
        fmi2PendingStatus => Some(StatusKind::PendingStatus),
        fmi2LastSuccessfulTime => Some(StatusKind::LastSuccessfulTime),
        fmi2Terminated => Some(StatusKind::Terminated),
        _ => None,
    }
}

/// The five fmi2GetXXXStatus functions. Only fmi2LastSuccessfulTime (Real)
/// and fmi2Terminated (Boolean) are available; anything else is fmi2Discard
/// as the standard prescribes for unavailable status information.
///
/// # Safety
/// `c` per contract; `value` is NULL or points to one writable `T`.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    call: Call,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: fn(&Instance<M>, StatusKind) -> Option<T>,
) -> fmi2Status {
    // SAFETY: `c` per contract; `value` checked for NULL before the write.
    unsafe {
        with_instance::<M>(c, call, format_args!("kind={kind}"), |i| {
            let Some(k) = status_kind(kind) else {
                return Err(i.fail(call, format_args!("{kind} is not an fmi2StatusKind")));
            };
            if value.is_null() {
                return null_argument(i, call, "value");
            }
            match answer(i, k) {
                Some(v) => {
                    value.write(v);
                    Ok(Status::Ok)
                }
                None => i.status_unavailable(call, k),
            }
        })
    }
}

pub fn real_status<M: Model>(i: &Instance<M>, k: StatusKind) -> Option<f64> {
    (k == StatusKind::LastSuccessfulTime).then(|| i.last_successful_time())
}
pub fn boolean_status<M: Model>(_: &Instance<M>, k: StatusKind) -> Option<fmi2Boolean> {
    // The slave never asks to terminate the simulation.
    (k == StatusKind::Terminated).then_some(fmi2False)
}
pub fn no_status<M: Model, T>(_: &Instance<M>, _: StatusKind) -> Option<T> {
    None
}

/// # Safety
/// `c` per contract; `state` is NULL or points to an `fmi2FMUstate` that is
/// NULL or was returned by this FMU and not freed.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let call = Call::GetFMUstate;
    // SAFETY: `c` per contract; `state` checked for NULL; `*state` is used
    // only if it is one of this instance's states.
    unsafe {
        with_component::<M>(c, call, format_args!(""), |i, states| {
            if state.is_null() {
                return null_argument(i, call, "FMUstate");
            }
            let existing = *state as *mut StateBox;
            if !existing.is_null() {
                // Standard: a non-NULL *FMUstate is a state returned earlier;
                // overwrite it in place.
                if !states.contains(&existing) {
                    return Err(i.fail(call, format_args!("*FMUstate is not an FMU state of this instance")));
                }
                i.save_state(&mut (*existing).bytes);
                return Ok(Status::Ok);
            }
            let mut bytes = Vec::new();
            i.save_state(&mut bytes);
            let b = Box::into_raw(Box::new(StateBox { tag: STATE_TAG, bytes }));
            states.push(b);
            *state = b as fmi2FMUstate;
            Ok(Status::Ok)
        })
    }
}

/// The state box behind `s`, if it is one of the instance's.
///
/// # Safety
/// `states` are the live states of the instance (from `Box::into_raw`).
unsafe fn state_box<'a>(states: &[*mut StateBox], s: fmi2FMUstate) -> Option<&'a mut StateBox> {
    let b = s as *mut StateBox;
    // SAFETY: `b` is one of the instance's live states.
    states.contains(&b).then(|| unsafe { &mut *b })
}

/// # Safety
/// `c` per contract; `state` any pointer (checked against the instance's).
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    let call = Call::SetFMUstate;
    // SAFETY: see `state_box`.
    unsafe {
        with_component::<M>(c, call, format_args!(""), |i, states| match state_box(states, state) {
            Some(b) => i.restore_state(&b.bytes),
            None => Err(i.fail(call, format_args!("FMUstate is NULL or not an FMU state of this instance"))),
        })
    }
}

/// # Safety
/// `c` per contract; `state` is NULL or points to a state pointer, which is
/// checked against the instance's states; that state is invalid afterwards.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let call = Call::FreeFMUstate;
    // SAFETY: see `state_box`; the box is dropped once, removed from the
    // list, and the master's pointer cleared.
    unsafe {
        with_component::<M>(c, call, format_args!(""), |i, states| {
            if state.is_null() || (*state).is_null() {
                return Ok(Status::Ok); // nothing to free
            }
            let b = *state as *mut StateBox;
            let Some(k) = states.iter().position(|&s| s == b) else {
                return Err(i.fail(call, format_args!("*FMUstate is not an FMU state of this instance")));
            };
            states.swap_remove(k);
            let mut b = Box::from_raw(b);
            b.tag = 0;
            drop(b);
            *state = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` per contract; `state` any pointer; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    let call = Call::SerializedFMUstateSize;
    // SAFETY: see `state_box`; `size` checked for NULL.
    unsafe {
        with_component::<M>(c, call, format_args!(""), |i, states| {
            if size.is_null() {
                return null_argument(i, call, "size");
            }
            match state_box(states, state) {
                Some(b) => {
                    size.write(b.bytes.len());
                    Ok(Status::Ok)
                }
                None => Err(i.fail(call, format_args!("FMUstate is NULL or not an FMU state of this instance"))),
            }
        })
    }
}

/// # Safety
/// `c` per contract; `state` any pointer; `buffer` holds `size` writable
/// bytes.
pub unsafe fn serialize_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate, buffer: *mut fmi2Byte, size: usize) -> fmi2Status {
    let call = Call::SerializeFMUstate;
    // SAFETY: see `state_box` and `slice_mut`.
    unsafe {
        with_component::<M>(c, call, format_args!("size={size}"), |i, states| {
            let Some(b) = state_box(states, state) else {
                return Err(i.fail(call, format_args!("FMUstate is NULL or not an FMU state of this instance")));
            };
            let need = b.bytes.len();
            if size < need {
                return Err(i.fail(call, format_args!("size = {size}, but the state needs {need} bytes (fmi2SerializedFMUstateSize)")));
            }
            // The buffer may be larger than needed: the state fills its start.
            let Some(out) = slice_mut(buffer as *mut u8, need) else { return null_argument(i, call, "serializedState") };
            out.copy_from_slice(&b.bytes);
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` per contract; `buffer` holds `size` bytes; `state` is NULL or
/// writable (its old content is not read).
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    buffer: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let call = Call::DeSerializeFMUstate;
    // SAFETY: see `slice`; `state` checked for NULL before the write.
    unsafe {
        with_component::<M>(c, call, format_args!("size={size}"), |i, states| {
            if state.is_null() {
                return null_argument(i, call, "FMUstate");
            }
            let Some(data) = slice(buffer as *const u8, size) else { return null_argument(i, call, "serializedState") };
            i.check_state(call, data)?;
            let b = Box::into_raw(Box::new(StateBox { tag: STATE_TAG, bytes: data.to_vec() }));
            states.push(b);
            *state = b as fmi2FMUstate;
            Ok(Status::Ok)
        })
    }
}
