//! All 34 functions of an FMU's binary, callable with any argument a
//! careless or hostile master could pass (NULL arrays, wrong lengths of
//! nothing, foreign pointers, NaN), but only with arguments that are sound
//! to pass: a slice given is as long as the count, a pointer given points
//! to memory of the right size. For probing FMUs (the fuzzer); a master
//! uses [`super::Instance`].

use super::logger::{CollectedLog, collecting_callbacks};
use fmi2_schema::c_api::*;
use std::ffi::{CStr, CString, c_char};
use std::path::Path;

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type Io<T> = unsafe extern "C" fn(fmi2Component, *const u32, usize, T) -> fmi2Status;
type StatusQuery<T> = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut T) -> fmi2Status;
type Derivatives<T> = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const fmi2Integer, T) -> fmi2Status;

/// The function table of one loaded binary (all 34 functions; a master
/// uses it through [`super::Instance`], a prober through [`RawInstance`]).
pub struct RawApi {
    _lib: libloading::Library,
    pub(super) get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub(super) get_version: unsafe extern "C" fn() -> *const c_char,
    pub(super) set_debug_logging: unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    pub(super) instantiate: Instantiate,
    pub(super) free_instance: unsafe extern "C" fn(fmi2Component),
    pub(super) setup: unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status,
    pub(super) enter: Simple,
    pub(super) exit: Simple,
    pub(super) terminate: Simple,
    pub(super) reset: Simple,
    pub(super) cancel: Simple,
    pub(super) get_real: Io<*mut f64>,
    pub(super) get_integer: Io<*mut i32>,
    pub(super) get_boolean: Io<*mut i32>,
    pub(super) get_string: Io<*mut fmi2String>,
    pub(super) set_real: Io<*const f64>,
    pub(super) set_integer: Io<*const i32>,
    pub(super) set_boolean: Io<*const i32>,
    pub(super) set_string: Io<*const fmi2String>,
    pub(super) get_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub(super) set_state: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    pub(super) free_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub(super) state_size: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    pub(super) serialize: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    pub(super) deserialize: unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    pub(super) directional: unsafe extern "C" fn(fmi2Component, *const u32, usize, *const u32, usize, *const f64, *mut f64) -> fmi2Status,
    pub(super) set_input_derivatives: Derivatives<*const f64>,
    pub(super) get_output_derivatives: Derivatives<*mut f64>,
    pub(super) do_step: unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status,
    pub(super) status: StatusQuery<fmi2Status>,
    pub(super) real_status: StatusQuery<f64>,
    pub(super) integer_status: StatusQuery<i32>,
    pub(super) boolean_status: StatusQuery<i32>,
    pub(super) string_status: StatusQuery<fmi2String>,
}

/// Which instance a call goes to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The instance itself.
    Live,
    /// NULL.
    Null,
    /// A pointer to readable memory that is no instance.
    Foreign,
}

/// What a call passes for an array: NULL, or a slice (with its length as
/// the count).
#[derive(Clone, Copy, Debug)]
pub enum Array<'a, T> {
    /// NULL with a count of `n`.
    Null(usize),
    Of(&'a [T]),
}

/// A handle of an FMU state as the FMU gave it (or not).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StateHandle(pub usize);

/// 64 zeroed bytes handed out as a "foreign" instance or state pointer:
/// memory that is readable but none of the FMU's.
static FOREIGN: [u64; 8] = [0; 8];

fn foreign() -> *mut std::ffi::c_void {
    FOREIGN.as_ptr() as *mut std::ffi::c_void
}

fn ptr<T>(a: &Array<'_, T>) -> (*const T, usize) {
    match a {
        Array::Null(n) => (std::ptr::null(), *n),
        Array::Of(s) => (s.as_ptr(), s.len()),
    }
}

impl RawApi {
    /// Loads a binary and every FMI 2.0 co-simulation symbol of it.
    pub fn load(path: &Path) -> crate::Result<RawApi> {
        // SAFETY: loading an FMU binary runs its initialisers, which is what
        // loading an FMU means; each symbol is read with its FMI 2.0
        // signature (fmi2FunctionTypes.h) and used only while `_lib` lives.
        unsafe {
            let lib = libloading::Library::new(path).map_err(|e| match std::error::Error::source(&e) {
                Some(cause) => crate::Error::Library { path: path.to_owned(), reason: format!("{e}: {cause}") },
                None => crate::Error::Library { path: path.to_owned(), reason: format!("{e:?}") },
            })?;
            macro_rules! sym {
                ($name:literal) => {
                    *lib.get($name).map_err(|source| crate::Error::Symbol { path: path.to_owned(), source })?
                };
            }
            Ok(RawApi {
                get_types_platform: sym!(b"fmi2GetTypesPlatform"),
                get_version: sym!(b"fmi2GetVersion"),
                set_debug_logging: sym!(b"fmi2SetDebugLogging"),
                instantiate: sym!(b"fmi2Instantiate"),
                free_instance: sym!(b"fmi2FreeInstance"),
                setup: sym!(b"fmi2SetupExperiment"),
                enter: sym!(b"fmi2EnterInitializationMode"),
                exit: sym!(b"fmi2ExitInitializationMode"),
                terminate: sym!(b"fmi2Terminate"),
                reset: sym!(b"fmi2Reset"),
                cancel: sym!(b"fmi2CancelStep"),
                get_real: sym!(b"fmi2GetReal"),
                get_integer: sym!(b"fmi2GetInteger"),
                get_boolean: sym!(b"fmi2GetBoolean"),
                get_string: sym!(b"fmi2GetString"),
                set_real: sym!(b"fmi2SetReal"),
                set_integer: sym!(b"fmi2SetInteger"),
                set_boolean: sym!(b"fmi2SetBoolean"),
                set_string: sym!(b"fmi2SetString"),
                get_state: sym!(b"fmi2GetFMUstate"),
                set_state: sym!(b"fmi2SetFMUstate"),
                free_state: sym!(b"fmi2FreeFMUstate"),
                state_size: sym!(b"fmi2SerializedFMUstateSize"),
                serialize: sym!(b"fmi2SerializeFMUstate"),
                deserialize: sym!(b"fmi2DeSerializeFMUstate"),
                directional: sym!(b"fmi2GetDirectionalDerivative"),
                set_input_derivatives: sym!(b"fmi2SetRealInputDerivatives"),
                get_output_derivatives: sym!(b"fmi2GetRealOutputDerivatives"),
                do_step: sym!(b"fmi2DoStep"),
                status: sym!(b"fmi2GetStatus"),
                real_status: sym!(b"fmi2GetRealStatus"),
                integer_status: sym!(b"fmi2GetIntegerStatus"),
                boolean_status: sym!(b"fmi2GetBooleanStatus"),
                string_status: sym!(b"fmi2GetStringStatus"),
                _lib: lib,
            })
        }
    }

    /// fmi2GetTypesPlatform and fmi2GetVersion.
    pub fn platform_and_version(&self) -> (String, String) {
        // SAFETY: both return static NUL-terminated strings (or NULL).
        unsafe {
            let text = |p: *const c_char| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
            (text((self.get_types_platform)()), text((self.get_version)()))
        }
    }
}

/// An instance created through the raw API, with its log. The caller frees
/// it with [`RawInstance::free`]; dropping it without frees it too.
pub struct RawInstance<'a> {
    api: &'a RawApi,
    c: fmi2Component,
    log: Box<CollectedLog>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

// SAFETY: an FMU instance may be used from any thread, one call at a time,
// which `&mut self` (and not being Sync) ensures.
unsafe impl Send for RawInstance<'_> {}

/// The arguments of fmi2Instantiate.
#[derive(Clone, Debug)]
pub struct InstantiateArgs<'a> {
    pub name: Option<&'a CStr>,
    pub fmu_type: fmi2Type,
    pub guid: Option<&'a CStr>,
    pub resources: Option<&'a CStr>,
    /// No callbacks struct at all (NULL), or one without a logger.
    pub callbacks: Callbacks,
    pub logging: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Callbacks {
    Collecting,
    NoLogger,
    Null,
}

impl<'a> RawInstance<'a> {
    /// fmi2Instantiate: `None` if the FMU returned NULL (the log says why).
    pub fn instantiate(api: &'a RawApi, args: &InstantiateArgs<'_>) -> (Option<RawInstance<'a>>, Vec<super::LogMessage>) {
        let log: Box<CollectedLog> = Box::default();
        let mut cb = Box::new(collecting_callbacks(&log));
        if args.callbacks == Callbacks::NoLogger {
            cb.logger = None;
        }
        let cstr = |s: Option<&CStr>| s.map_or(std::ptr::null(), CStr::as_ptr);
        let callbacks: *const fmi2CallbackFunctions = if args.callbacks == Callbacks::Null { std::ptr::null() } else { &*cb };
        // SAFETY: the strings are NULL or NUL-terminated for the call; the
        // callbacks and the log are boxed and live as long as the instance.
        let c = unsafe {
            (api.instantiate)(cstr(args.name), args.fmu_type, cstr(args.guid), cstr(args.resources), callbacks, 0, args.logging as i32)
        };
        let messages = log.lock().map(|mut l| std::mem::take(&mut *l)).unwrap_or_default();
        if c.is_null() {
            return (None, messages);
        }
        (Some(RawInstance { api, c, log, _callbacks: cb }), messages)
    }

    fn target(&self, t: Target) -> fmi2Component {
        match t {
            Target::Live => self.c,
            Target::Null => std::ptr::null_mut(),
            Target::Foreign => foreign(),
        }
    }

    /// What the FMU logged since the last call of this.
    pub fn take_log(&self) -> Vec<super::LogMessage> {
        self.log.lock().map(|mut l| std::mem::take(&mut *l)).unwrap_or_default()
    }

    /// fmi2FreeInstance.
    pub fn free(mut self) {
        self.free_now();
    }

    fn free_now(&mut self) {
        if !self.c.is_null() {
            // SAFETY: the instance is live and not used afterwards.
            unsafe { (self.api.free_instance)(self.c) };
            self.c = std::ptr::null_mut();
        }
    }

    pub fn set_debug_logging(&mut self, t: Target, on: bool, categories: Array<'_, &CStr>) -> fmi2Status {
        let owned: Vec<fmi2String>;
        let (p, n) = match categories {
            Array::Null(n) => (std::ptr::null(), n),
            Array::Of(c) => {
                owned = c.iter().map(|s| s.as_ptr()).collect();
                (owned.as_ptr(), owned.len())
            }
        };
        // SAFETY: the target is live, NULL or readable; the array is NULL or
        // holds `n` C strings.
        unsafe { (self.api.set_debug_logging)(self.target(t), on as i32, n, p) }
    }

    pub fn setup_experiment(&mut self, t: Target, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> fmi2Status {
        // SAFETY: as for every call here: target live, NULL or readable.
        unsafe {
            (self.api.setup)(
                self.target(t),
                tolerance.is_some() as i32,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }

    /// One of the calls that take only the instance.
    pub fn simple(&mut self, t: Target, call: SimpleCall) -> fmi2Status {
        let f = match call {
            SimpleCall::EnterInitializationMode => self.api.enter,
            SimpleCall::ExitInitializationMode => self.api.exit,
            SimpleCall::Terminate => self.api.terminate,
            SimpleCall::Reset => self.api.reset,
            SimpleCall::CancelStep => self.api.cancel,
        };
        // SAFETY: target live, NULL or readable.
        unsafe { f(self.target(t)) }
    }

    /// fmi2GetReal into `out` (NULL: `None`).
    pub fn get_real(&mut self, t: Target, vr: Array<'_, u32>, out: Option<&mut [f64]>) -> fmi2Status {
        let (p, n) = ptr(&vr);
        let o = out.map_or(std::ptr::null_mut(), |o| {
            assert!(o.len() >= n, "the output buffer must hold the count");
            o.as_mut_ptr()
        });
        // SAFETY: `vr` is NULL or holds n values; `out` NULL or n writable.
        unsafe { (self.api.get_real)(self.target(t), p, n, o) }
    }

    pub fn get_integer(&mut self, t: Target, vr: Array<'_, u32>, out: Option<&mut [i32]>) -> fmi2Status {
        let (p, n) = ptr(&vr);
        let o = out.map_or(std::ptr::null_mut(), |o| {
            assert!(o.len() >= n, "the output buffer must hold the count");
            o.as_mut_ptr()
        });
        // SAFETY: as for `get_real`.
        unsafe { (self.api.get_integer)(self.target(t), p, n, o) }
    }

    pub fn get_boolean(&mut self, t: Target, vr: Array<'_, u32>, out: Option<&mut [i32]>) -> fmi2Status {
        let (p, n) = ptr(&vr);
        let o = out.map_or(std::ptr::null_mut(), |o| {
            assert!(o.len() >= n, "the output buffer must hold the count");
            o.as_mut_ptr()
        });
        // SAFETY: as for `get_real`.
        unsafe { (self.api.get_boolean)(self.target(t), p, n, o) }
    }

    /// fmi2GetString; the strings are copied out at once (`None` for NULL).
    pub fn get_string(&mut self, t: Target, vr: Array<'_, u32>, out: bool) -> (fmi2Status, Vec<Option<String>>) {
        let (p, n) = ptr(&vr);
        let mut ptrs: Vec<fmi2String> = vec![std::ptr::null(); n];
        let o = if out { ptrs.as_mut_ptr() } else { std::ptr::null_mut() };
        // SAFETY: `vr` NULL or n values; `o` NULL or n writable pointers.
        let st = unsafe { (self.api.get_string)(self.target(t), p, n, o) };
        // SAFETY: the FMU wrote NULL or pointers to NUL-terminated strings it
        // keeps alive until the next call on the instance.
        let texts = ptrs.iter().map(|&s| (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())).collect();
        (st, texts)
    }

    pub fn set_real(&mut self, t: Target, vr: Array<'_, u32>, values: Array<'_, f64>) -> fmi2Status {
        let ((p, n), (v, m)) = (ptr(&vr), ptr(&values));
        assert!(v.is_null() || m >= n, "the values must hold the count");
        // SAFETY: both arrays NULL or holding n elements.
        unsafe { (self.api.set_real)(self.target(t), p, n, v) }
    }

    pub fn set_integer(&mut self, t: Target, vr: Array<'_, u32>, values: Array<'_, i32>) -> fmi2Status {
        let ((p, n), (v, m)) = (ptr(&vr), ptr(&values));
        assert!(v.is_null() || m >= n, "the values must hold the count");
        // SAFETY: as for `set_real`.
        unsafe { (self.api.set_integer)(self.target(t), p, n, v) }
    }

    pub fn set_boolean(&mut self, t: Target, vr: Array<'_, u32>, values: Array<'_, i32>) -> fmi2Status {
        let ((p, n), (v, m)) = (ptr(&vr), ptr(&values));
        assert!(v.is_null() || m >= n, "the values must hold the count");
        // SAFETY: as for `set_real`.
        unsafe { (self.api.set_boolean)(self.target(t), p, n, v) }
    }

    /// fmi2SetString; an entry `None` is a NULL string.
    pub fn set_string(&mut self, t: Target, vr: Array<'_, u32>, values: Option<&[Option<&str>]>) -> fmi2Status {
        let (p, n) = ptr(&vr);
        let owned: Vec<Option<CString>> =
            values.unwrap_or(&[]).iter().map(|s| s.map(|s| CString::new(s.replace('\0', "")).unwrap_or_default())).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ref().map_or(std::ptr::null(), |c| c.as_ptr())).collect();
        assert!(values.is_none() || ptrs.len() >= n, "the values must hold the count");
        let v = if values.is_some() { ptrs.as_ptr() } else { std::ptr::null() };
        // SAFETY: arrays NULL or holding n elements; strings NULL or valid.
        unsafe { (self.api.set_string)(self.target(t), p, n, v) }
    }

    /// fmi2GetFMUstate: `into` None passes a NULL pointer; Some(handle)
    /// passes a pointer to it (NULL handle: a new state).
    pub fn get_state(&mut self, t: Target, into: Option<&mut StateHandle>) -> fmi2Status {
        let mut s = into.as_ref().map_or(std::ptr::null_mut(), |h| h.0 as fmi2FMUstate);
        let p: *mut fmi2FMUstate = if into.is_some() { &mut s } else { std::ptr::null_mut() };
        // SAFETY: `p` NULL or pointing to a local; the handle is the FMU's
        // or one it checks.
        let st = unsafe { (self.api.get_state)(self.target(t), p) };
        if let Some(h) = into {
            h.0 = s as usize;
        }
        st
    }

    pub fn set_state(&mut self, t: Target, state: StateHandle) -> fmi2Status {
        // SAFETY: the FMU checks the handle before it uses it.
        unsafe { (self.api.set_state)(self.target(t), state.0 as fmi2FMUstate) }
    }

    /// fmi2FreeFMUstate: `state` None passes a NULL pointer.
    pub fn free_state(&mut self, t: Target, state: Option<&mut StateHandle>) -> fmi2Status {
        let mut s = state.as_ref().map_or(std::ptr::null_mut(), |h| h.0 as fmi2FMUstate);
        let p: *mut fmi2FMUstate = if state.is_some() { &mut s } else { std::ptr::null_mut() };
        // SAFETY: `p` NULL or pointing to a local.
        let st = unsafe { (self.api.free_state)(self.target(t), p) };
        if let Some(h) = state {
            h.0 = s as usize;
        }
        st
    }

    pub fn state_size(&mut self, t: Target, state: StateHandle, out: bool) -> (fmi2Status, usize) {
        let mut size = 0usize;
        let p: *mut usize = if out { &mut size } else { std::ptr::null_mut() };
        // SAFETY: `p` NULL or pointing to a local.
        let st = unsafe { (self.api.state_size)(self.target(t), state.0 as fmi2FMUstate, p) };
        (st, size)
    }

    /// fmi2SerializeFMUstate into a buffer of `size` bytes (None: NULL).
    pub fn serialize(&mut self, t: Target, state: StateHandle, buffer: Option<&mut [u8]>) -> fmi2Status {
        let (p, n) = buffer.map_or((std::ptr::null_mut(), 0), |b| (b.as_mut_ptr() as *mut fmi2Byte, b.len()));
        // SAFETY: `p` NULL or n writable bytes.
        unsafe { (self.api.serialize)(self.target(t), state.0 as fmi2FMUstate, p, n) }
    }

    /// fmi2DeSerializeFMUstate of `bytes` (None: NULL with `len`);
    /// `out` None passes a NULL state pointer.
    pub fn deserialize(&mut self, t: Target, bytes: Array<'_, u8>, out: Option<&mut StateHandle>) -> fmi2Status {
        let (p, n) = ptr(&bytes);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let o: *mut fmi2FMUstate = if out.is_some() { &mut s } else { std::ptr::null_mut() };
        // SAFETY: `p` NULL or n bytes; `o` NULL or a local.
        let st = unsafe { (self.api.deserialize)(self.target(t), p as *const fmi2Byte, n, o) };
        if let Some(h) = out {
            h.0 = s as usize;
        }
        st
    }

    /// fmi2GetDirectionalDerivative with NULL arrays of count `n`.
    pub fn directional_derivative(&mut self, t: Target, n: usize) -> fmi2Status {
        let null = std::ptr::null::<u32>();
        // SAFETY: NULL arrays; the FMU must not read them.
        unsafe { (self.api.directional)(self.target(t), null, n, null, n, std::ptr::null(), std::ptr::null_mut()) }
    }

    pub fn set_input_derivatives(&mut self, t: Target, vr: Array<'_, u32>, orders: Array<'_, i32>, values: Array<'_, f64>) -> fmi2Status {
        let ((p, n), (o, a), (v, b)) = (ptr(&vr), ptr(&orders), ptr(&values));
        assert!((o.is_null() || a >= n) && (v.is_null() || b >= n), "the arrays must hold the count");
        // SAFETY: each array NULL or holding n elements.
        unsafe { (self.api.set_input_derivatives)(self.target(t), p, n, o, v) }
    }

    pub fn get_output_derivatives(&mut self, t: Target, vr: Array<'_, u32>, orders: Array<'_, i32>, out: Option<&mut [f64]>) -> fmi2Status {
        let ((p, n), (o, a)) = (ptr(&vr), ptr(&orders));
        assert!(o.is_null() || a >= n, "the orders must hold the count");
        let v = out.map_or(std::ptr::null_mut(), |x| {
            assert!(x.len() >= n, "the output buffer must hold the count");
            x.as_mut_ptr()
        });
        // SAFETY: each array NULL or holding n elements.
        unsafe { (self.api.get_output_derivatives)(self.target(t), p, n, o, v) }
    }

    pub fn do_step(&mut self, t: Target, time: f64, h: f64) -> fmi2Status {
        // SAFETY: target live, NULL or readable.
        unsafe { (self.api.do_step)(self.target(t), time, h, 1) }
    }

    /// fmi2GetXXXStatus of `kind`; `out` false passes NULL.
    pub fn status(&mut self, t: Target, which: StatusCall, kind: fmi2StatusKind, out: bool) -> fmi2Status {
        let c = self.target(t);
        // SAFETY: each out-pointer is NULL or a local of the right type.
        unsafe {
            match which {
                StatusCall::Status => {
                    let mut v: fmi2Status = 0;
                    (self.api.status)(c, kind, if out { &mut v } else { std::ptr::null_mut() })
                }
                StatusCall::Real => {
                    let mut v = 0.0;
                    (self.api.real_status)(c, kind, if out { &mut v } else { std::ptr::null_mut() })
                }
                StatusCall::Integer => {
                    let mut v = 0;
                    (self.api.integer_status)(c, kind, if out { &mut v } else { std::ptr::null_mut() })
                }
                StatusCall::Boolean => {
                    let mut v = 0;
                    (self.api.boolean_status)(c, kind, if out { &mut v } else { std::ptr::null_mut() })
                }
                StatusCall::String => {
                    let mut v: fmi2String = std::ptr::null();
                    (self.api.string_status)(c, kind, if out { &mut v } else { std::ptr::null_mut() })
                }
            }
        }
    }
}

impl RawInstance<'_> {
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime) and the time it gives.
    pub fn last_successful_time(&mut self, t: Target) -> (fmi2Status, f64) {
        let mut v = f64::NAN;
        // SAFETY: the out-pointer is a local f64.
        let st = unsafe { (self.api.real_status)(self.target(t), fmi2LastSuccessfulTime, &mut v) };
        (st, v)
    }
}

impl Drop for RawInstance<'_> {
    fn drop(&mut self) {
        self.free_now();
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SimpleCall {
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    CancelStep,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusCall {
    Status,
    Real,
    Integer,
    Boolean,
    String,
}
