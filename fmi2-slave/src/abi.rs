//! The C boundary: the only module with `unsafe` code.
//!
//! Each exported FMI function is a thin `extern "C"` shim (generated per
//! model by [`export_fmu!`]) that calls one generic function here. These
//! decode the C arguments (null checks, slices, strings), find the instance,
//! and hand over to the safe [`Instance`] methods inside `catch_unwind`, so
//! that no panic unwinds into the master.

use crate::ffi::*;
use crate::instance::{Fail, Instance, LogSink, Status, StatusKind};
use crate::model::Model;
use crate::resource::resource_path;
use crate::state::Call;
use std::ffi::{CStr, CString, c_char};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Marks memory that this layer allocated as an instance or FMU state, so
/// that a wrong pointer from the master is refused instead of used.
const INSTANCE_TAG: u64 = u64::from_le_bytes(*b"FMI2INST");
const STATE_TAG: u64 = u64::from_le_bytes(*b"FMI2STAT");

/// What an `fmi2Component` points to.
struct Component<M: Model> {
    tag: u64,
    instance: Instance<M>,
}

/// What an `fmi2FMUstate` points to: a state in its sealed byte form.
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
            (self.logger)(
                self.environment,
                self.instance_name.as_ptr(),
                to_c(status),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("unknown")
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
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: by the contract, `c` came from `Box::into_raw` of a
    // `Component<M>` in `instantiate`; the tag check refuses most foreign
    // pointers before anything else is read.
    let component = unsafe { &mut *(c as *mut Component<M>) };
    if component.tag != INSTANCE_TAG {
        return fmi2Error;
    }
    let instance = &mut component.instance;
    match catch_unwind(AssertUnwindSafe(|| instance.run(call, args, body))) {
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
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `functions` is NULL or points to the master's callbacks.
        let callbacks = unsafe { functions.as_ref() };
        let Some(logger) = callbacks.and_then(|f| f.logger) else {
            eprintln!("fmi2Instantiate({}): no logger callback given; refusing to instantiate", M::INFO.model_identifier);
            return std::ptr::null_mut();
        };
        let environment = callbacks.map_or(std::ptr::null_mut(), |f| f.componentEnvironment);
        // SAFETY: strings from the master are NULL or NUL-terminated.
        let name = unsafe { c_str(instance_name) };
        let sink = CLogger {
            logger,
            environment,
            instance_name: CString::new(name.unwrap_or("")).unwrap_or_default(),
        };
        let refuse = |why: fmt::Arguments<'_>| {
            let mut buf = crate::log::MessageBuffer::new();
            sink.log(Status::Error, c"logStatusError", buf.format(format_args!("fmi2Instantiate: {why}")));
            std::ptr::null_mut()
        };
        if name.is_none_or(str::is_empty) {
            return refuse(format_args!("instanceName is NULL, empty or not UTF-8"));
        }
        if fmu_type != fmi2CoSimulation {
            return refuse(format_args!(
                "fmuType = {fmu_type}: {} supports only co-simulation (fmi2CoSimulation = 1)",
                M::INFO.model_identifier
            ));
        }
        let expected = crate::guid::guid(&M::INFO);
        // SAFETY: as above.
        match unsafe { c_str(guid) } {
            Some(g) if g == expected => {}
            Some(g) => return refuse(format_args!("GUID {g} does not match this FMU's GUID {expected}")),
            None => return refuse(format_args!("fmuGUID is NULL or not UTF-8")),
        }
        // SAFETY: as above.
        let location = unsafe { c_str(resource_location) };
        let resource_dir = resource_path(location);
        let shown = format!("{resource_dir:?}");
        let mut instance = Instance::<M>::new(Box::new(sink), logging_on != fmi2False, resource_dir);
        instance.log(
            Status::Ok,
            crate::log::Category::Calls,
            format_args!("fmi2Instantiate: resources at {shown} (from {location:?})"),
        );
        Box::into_raw(Box::new(Component { tag: INSTANCE_TAG, instance })) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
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
            drop(component);
        }));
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
    let args = format_args!("toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start}, stopTimeDefined={stop_defined}, stopTime={stop}");
    // SAFETY: `c` per contract; no other pointers.
    unsafe {
        with_instance::<M>(c, Call::SetupExperiment, args, |i| {
            i.setup_experiment(
                (tolerance_defined != fmi2False).then_some(tolerance),
                start,
                (stop_defined != fmi2False).then_some(stop),
            )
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

/// # Safety
/// FMI 2.0 contract of fmi2GetReal/Integer/Boolean.
pub unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: fn(&mut Instance<M>, &[u32], &mut [T]) -> Result<Status, Fail>,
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
    set: fn(&mut Instance<M>, &[u32], &[T]) -> Result<Status, Fail>,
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
/// FMI 2.0 contract of fmi2GetString/fmi2SetString.
pub unsafe fn strings<M: Model>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `c` per contract; `vr` and `value` hold `nvr` elements.
    unsafe {
        with_instance::<M>(c, call, format_args!("nvr={nvr}"), |i| {
            let Some(vrs) = slice(vr, nvr) else { return null_argument(i, call, "vr[]") };
            if slice(value, nvr).is_none() {
                return null_argument(i, call, "value[]");
            }
            i.get_or_set_string(call, vrs)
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
    // SAFETY: `c` per contract; `state` checked for NULL, `*state` tag-checked.
    unsafe {
        with_instance::<M>(c, call, format_args!(""), |i| {
            if state.is_null() {
                return null_argument(i, call, "FMUstate");
            }
            let existing = *state as *mut StateBox;
            if !existing.is_null() {
                // Standard: a non-NULL *FMUstate is a state returned earlier;
                // overwrite it in place.
                if (*existing).tag != STATE_TAG {
                    return Err(i.fail(call, format_args!("*FMUstate is not an FMU state of this FMU")));
                }
                i.save_state(&mut (*existing).bytes);
                return Ok(Status::Ok);
            }
            let mut bytes = Vec::new();
            i.save_state(&mut bytes);
            *state = Box::into_raw(Box::new(StateBox { tag: STATE_TAG, bytes })) as fmi2FMUstate;
            Ok(Status::Ok)
        })
    }
}

/// The state box behind `s`, if it is one of ours.
///
/// # Safety
/// `s` is NULL or a pointer returned as an `fmi2FMUstate` by this layer.
unsafe fn state_box<'a>(s: fmi2FMUstate) -> Option<&'a mut StateBox> {
    let b = s as *mut StateBox;
    // SAFETY: non-null pointers come from `Box::into_raw(StateBox)`.
    unsafe { b.as_mut() }.filter(|b| b.tag == STATE_TAG)
}

/// # Safety
/// `c` per contract; `state` as for [`state_box`].
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    let call = Call::SetFMUstate;
    // SAFETY: see `state_box`.
    unsafe {
        with_instance::<M>(c, call, format_args!(""), |i| match state_box(state) {
            Some(b) => i.restore_state(&b.bytes),
            None => Err(i.fail(call, format_args!("FMUstate is NULL or not an FMU state of this FMU"))),
        })
    }
}

/// # Safety
/// `c` per contract; `state` is NULL or points to a state pointer as for
/// [`state_box`]; that state is invalid afterwards.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let call = Call::FreeFMUstate;
    // SAFETY: see `state_box`; the box is dropped once and the master's
    // pointer cleared.
    unsafe {
        with_instance::<M>(c, call, format_args!(""), |i| {
            if state.is_null() || (*state).is_null() {
                return Ok(Status::Ok); // nothing to free
            }
            if state_box(*state).is_none() {
                return Err(i.fail(call, format_args!("*FMUstate is not an FMU state of this FMU")));
            }
            let mut b = Box::from_raw(*state as *mut StateBox);
            b.tag = 0;
            drop(b);
            *state = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` per contract; `state` as for [`state_box`]; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    let call = Call::SerializedFMUstateSize;
    // SAFETY: see `state_box`; `size` checked for NULL.
    unsafe {
        with_instance::<M>(c, call, format_args!(""), |i| {
            if size.is_null() {
                return null_argument(i, call, "size");
            }
            match state_box(state) {
                Some(b) => {
                    size.write(b.bytes.len());
                    Ok(Status::Ok)
                }
                None => Err(i.fail(call, format_args!("FMUstate is NULL or not an FMU state of this FMU"))),
            }
        })
    }
}

/// # Safety
/// `c` per contract; `state` as for [`state_box`]; `buffer` holds `size`
/// writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buffer: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let call = Call::SerializeFMUstate;
    // SAFETY: see `state_box` and `slice_mut`.
    unsafe {
        with_instance::<M>(c, call, format_args!("size={size}"), |i| {
            let Some(b) = state_box(state) else {
                return Err(i.fail(call, format_args!("FMUstate is NULL or not an FMU state of this FMU")));
            };
            if size != b.bytes.len() {
                let need = b.bytes.len();
                return Err(i.fail(call, format_args!("size = {size}, but the state needs exactly {need} bytes (fmi2SerializedFMUstateSize)")));
            }
            let Some(out) = slice_mut(buffer as *mut u8, size) else { return null_argument(i, call, "serializedState") };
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
        with_instance::<M>(c, call, format_args!("size={size}"), |i| {
            if state.is_null() {
                return null_argument(i, call, "FMUstate");
            }
            let Some(data) = slice(buffer as *const u8, size) else { return null_argument(i, call, "serializedState") };
            i.check_state(call, data)?;
            *state = Box::into_raw(Box::new(StateBox { tag: STATE_TAG, bytes: data.to_vec() })) as fmi2FMUstate;
            Ok(Status::Ok)
        })
    }
}

/// Exports the 31 FMI 2.0 co-simulation functions for one model type. The
/// shims only forward to the generic functions of [`crate::abi`]; all logic
/// and all checks live there and in [`crate::instance`].
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::abi;
            use $crate::ffi::*;
            use $crate::state::Call;
            type M = $model;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                abi::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                abi::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, on: fmi2Boolean, n: usize, cats: *const fmi2String) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(name: fmi2String, ty: fmi2Type, guid: fmi2String, res: fmi2String, f: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging: fmi2Boolean) -> fmi2Component {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::instantiate::<M>(name, ty, guid, res, f, visible, logging) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(c: fmi2Component, tol_defined: fmi2Boolean, tol: fmi2Real, start: fmi2Real, stop_defined: fmi2Boolean, stop: fmi2Real) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::EnterInitializationMode) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::ExitInitializationMode) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::Terminate) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::Reset) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Real) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_values::<M, fmi2Real>(c, Call::GetReal, vr, n, v, $crate::Instance::get_real) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Integer) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_values::<M, fmi2Integer>(c, Call::GetInteger, vr, n, v, $crate::Instance::get_integer) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2Boolean) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_values::<M, fmi2Boolean>(c, Call::GetBoolean, vr, n, v, $crate::Instance::get_boolean) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut fmi2String) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::strings::<M>(c, Call::GetString, vr, n, v as *const fmi2String) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Real) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_values::<M, fmi2Real>(c, Call::SetReal, vr, n, v, $crate::Instance::set_real) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Integer) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_values::<M, fmi2Integer>(c, Call::SetInteger, vr, n, v, $crate::Instance::set_integer) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2Boolean) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_values::<M, fmi2Boolean>(c, Call::SetBoolean, vr, n, v, $crate::Instance::set_boolean) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const fmi2String) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::strings::<M>(c, Call::SetString, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::free_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, s: fmi2FMUstate, size: *mut usize) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, s: fmi2FMUstate, buf: *mut fmi2Byte, size: usize) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::serialize_fmu_state::<M>(c, s, buf, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, buf: *const fmi2Byte, size: usize, s: *mut fmi2FMUstate) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::deserialize_fmu_state::<M>(c, buf, size, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(c: fmi2Component, _u: *const fmi2ValueReference, _nu: usize, _k: *const fmi2ValueReference, _nk: usize, _dk: *const fmi2Real, _du: *mut fmi2Real) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_directional_derivative::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, v: *const fmi2Real) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_real_input_derivatives::<M>(c, vr, n, order, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, v: *mut fmi2Real) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_real_output_derivatives::<M>(c, vr, n, order, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_prior: fmi2Boolean) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::do_step::<M>(c, t, h, no_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::CancelStep) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Status) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2Status>(c, Call::GetStatus, k, v, abi::no_status) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Real) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2Real>(c, Call::GetRealStatus, k, v, abi::real_status) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Integer) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2Integer>(c, Call::GetIntegerStatus, k, v, abi::no_status) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Boolean) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2Boolean>(c, Call::GetBooleanStatus, k, v, abi::boolean_status) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2String) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2String>(c, Call::GetStringStatus, k, v, abi::no_status) }
            }
        }
        pub use fmi2_exports::*;
    };
}

/// A master's side of logging, for masters and tests that load FMUs: a
/// logger callback that collects every message.
pub mod master {
    use super::*;
    use std::sync::Mutex;

    /// One logged message.
    #[derive(Clone, Debug, PartialEq)]
    pub struct LogRecord {
        pub status: fmi2Status,
        pub category: String,
        pub message: String,
    }

    pub type CollectedLog = Mutex<Vec<LogRecord>>;

    unsafe extern "C" fn collect(
        env: fmi2ComponentEnvironment,
        _name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        arg: *const c_char,
    ) {
        // SAFETY: `env` is the `CollectedLog` registered in
        // `collecting_callbacks`, which outlives the instance. Only the first
        // variadic argument is read (see `collecting_callbacks`), and only for
        // the format "%s"; other formats are kept as they are.
        unsafe {
            let text = |p: *const c_char| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
            let fmt = text(message);
            let message = if fmt == "%s" { text(arg) } else { fmt };
            if let Ok(mut log) = (*(env as *const CollectedLog)).lock() {
                log.push(LogRecord { status, category: text(category), message });
            }
        }
    }

    /// Callbacks whose logger appends to `log`, which must outlive the
    /// instance. The C logger is variadic; Rust cannot define a variadic
    /// function on stable, so this one reads the first variadic argument as
    /// an ordinary one. On the x86-64 and AArch64 System V ABIs that call is
    /// compatible (variadic arguments are passed like the fixed ones);
    /// fmpy's ctypes logger relies on the same.
    pub fn collecting_callbacks(log: &CollectedLog) -> fmi2CallbackFunctions {
        type Fixed =
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);
        type Variadic = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
        // SAFETY: both are plain function pointers of the same size; see above
        // for why the call is sound on the supported targets.
        let logger = unsafe { std::mem::transmute::<Fixed, Variadic>(collect) };
        fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: log as *const CollectedLog as *mut _,
        }
    }
}

/// Test support for FMUs built on this layer (feature `testing`): a
/// collecting logger, an in-process driver that goes through the same
/// functions as the exported symbols, and an allocation counter.
#[cfg(feature = "testing")]
pub mod testing {
    use super::*;
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;
    use std::marker::PhantomData;

    pub use super::master::{CollectedLog as Log, collecting_callbacks as callbacks};

    /// One instance of model `M`, driven in process through the functions
    /// behind the exported symbols.
    pub struct Slave<M: Model> {
        c: fmi2Component,
        // Boxed so that their addresses stay fixed for the instance.
        _callbacks: Box<fmi2CallbackFunctions>,
        log: Box<Log>,
        _model: PhantomData<M>,
    }

    impl<M: Model> Slave<M> {
        pub fn new() -> Slave<M> {
            let log = Box::new(Log::default());
            let callbacks = Box::new(callbacks(&log));
            let guid = CString::new(crate::guid::guid(&M::INFO)).expect("no NUL");
            // SAFETY: valid strings; the callbacks and the log live as long
            // as the instance (freed first in Drop).
            let c = unsafe {
                instantiate::<M>(c"test".as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &*callbacks, 0, 0)
            };
            assert!(!c.is_null(), "instantiate failed: {:?}", log.lock().map(|l| l.clone()));
            Slave { c, _callbacks: callbacks, log, _model: PhantomData }
        }
        /// The logged lines as "status category: message".
        pub fn log(&self) -> Vec<String> {
            self.log
                .lock()
                .map(|l| l.iter().map(|r| format!("{} {}: {}", r.status, r.category, r.message)).collect())
                .unwrap_or_default()
        }
        pub fn set_real(&self, vr: &[u32], v: &[f64]) -> fmi2Status {
            assert_eq!(vr.len(), v.len());
            // SAFETY: live instance, arrays of equal length.
            unsafe { set_values::<M, f64>(self.c, Call::SetReal, vr.as_ptr(), vr.len(), v.as_ptr(), Instance::set_real) }
        }
        pub fn set_integer(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
            assert_eq!(vr.len(), v.len());
            // SAFETY: live instance, arrays of equal length.
            unsafe { set_values::<M, i32>(self.c, Call::SetInteger, vr.as_ptr(), vr.len(), v.as_ptr(), Instance::set_integer) }
        }
        pub fn get_real(&self, vr: &[u32], v: &mut [f64]) -> fmi2Status {
            assert_eq!(vr.len(), v.len());
            // SAFETY: live instance, arrays of equal length.
            unsafe { get_values::<M, f64>(self.c, Call::GetReal, vr.as_ptr(), vr.len(), v.as_mut_ptr(), Instance::get_real) }
        }
        /// setupExperiment(start 0), enter and exit initialization mode.
        pub fn init(&self) {
            // SAFETY: live instance.
            unsafe {
                assert_eq!(setup_experiment::<M>(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                assert_eq!(simple::<M>(self.c, Call::EnterInitializationMode), fmi2OK);
                assert_eq!(simple::<M>(self.c, Call::ExitInitializationMode), fmi2OK, "{:?}", self.log());
            }
        }
        pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
            // SAFETY: live instance.
            unsafe { do_step::<M>(self.c, t, h, 1) }
        }
        /// The current FMU state, serialized.
        pub fn save(&self) -> Vec<u8> {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            let mut size = 0usize;
            // SAFETY: live instance; out-pointers to locals; the state is freed.
            unsafe {
                assert_eq!(get_fmu_state::<M>(self.c, &mut state), fmi2OK);
                assert_eq!(serialized_fmu_state_size::<M>(self.c, state, &mut size), fmi2OK);
                let mut buf = vec![0 as fmi2Byte; size];
                assert_eq!(serialize_fmu_state::<M>(self.c, state, buf.as_mut_ptr(), size), fmi2OK);
                assert_eq!(free_fmu_state::<M>(self.c, &mut state), fmi2OK);
                buf.into_iter().map(|b| b as u8).collect()
            }
        }
        /// Restores a serialized FMU state.
        pub fn restore(&self, bytes: &[u8]) -> fmi2Status {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            // SAFETY: live instance; buffer of bytes.len() bytes; state freed.
            unsafe {
                let st = deserialize_fmu_state::<M>(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut state);
                if st != fmi2OK {
                    return st;
                }
                let st = set_fmu_state::<M>(self.c, state);
                free_fmu_state::<M>(self.c, &mut state);
                st
            }
        }
    }

    impl<M: Model> Default for Slave<M> {
        fn default() -> Self {
            Self::new()
        }
    }

    impl<M: Model> Drop for Slave<M> {
        fn drop(&mut self) {
            // SAFETY: the instance is live and not used afterwards.
            unsafe { free_instance::<M>(self.c) }
        }
    }

    thread_local! {
        static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    }

    /// A global allocator that counts allocations per thread. Install it in
    /// a test binary with `#[global_allocator]`.
    pub struct CountingAllocator;

    // SAFETY: forwards to the system allocator; the counter is a const
    // thread-local Cell, which never allocates itself.
    unsafe impl GlobalAlloc for CountingAllocator {
        unsafe fn alloc(&self, l: Layout) -> *mut u8 {
            ALLOCATIONS.with(|c| c.set(c.get() + 1));
            // SAFETY: same contract as the caller's.
            unsafe { System.alloc(l) }
        }
        unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
            // SAFETY: same contract as the caller's.
            unsafe { System.dealloc(p, l) }
        }
        unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
            ALLOCATIONS.with(|c| c.set(c.get() + 1));
            // SAFETY: same contract as the caller's.
            unsafe { System.realloc(p, l, n) }
        }
    }

    /// Allocations made on this thread so far (with [`CountingAllocator`]).
    pub fn allocations() -> usize {
        ALLOCATIONS.with(Cell::get)
    }
}
