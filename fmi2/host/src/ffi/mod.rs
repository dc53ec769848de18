//! The master's C boundary: the FMI 2.0 functions of a loaded binary and
//! one instance of it. The only unsafe code of the host side.

pub mod logger;
pub mod raw;

use fmi2_schema::c_api::*;
use std::ffi::CString;
use std::fmt;
use std::path::Path;
use std::sync::Arc;

/// The functions a co-simulation master calls, from one loaded binary: the
/// one function table of [`raw`], which [`Instance`] calls with checked
/// arguments.
pub use raw::RawApi as Api;

/// The shared library of crate `lib_name` in the workspace's release build (benchmarks load it after
/// build-scripts/bench.sh has built it).
pub fn release_library(lib_name: &str) -> std::path::PathBuf {
    let dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target"));
    dir.join("release").join(shared_library_file(lib_name))
}

/// The file name cargo gives the shared library of crate `lib_name` on this
/// platform.
pub fn shared_library_file(lib_name: &str) -> String {
    format!("{}{lib_name}{}", std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX)
}

/// A message an FMU logged.
pub use logger::LogRecord as LogMessage;
use logger::{CollectedLog as Log, collecting_callbacks as callbacks};

/// An FMI call that returned fmi2Error or worse, with what the FMU logged.
#[derive(Debug, Clone)]
pub struct FmiError {
    pub instance: String,
    pub function: &'static str,
    pub status: fmi2Status,
    pub messages: Vec<LogMessage>,
}

impl fmt::Display for FmiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let label = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"].get(self.status as usize).unwrap_or(&"?");
        write!(f, "{}: {} returned fmi2{label}", self.instance, self.function)?;
        for m in &self.messages {
            write!(f, "\n  [{}] {}", m.category, m.message)?;
        }
        Ok(())
    }
}

impl std::error::Error for FmiError {}

/// One FMU instance. FMI lets an instance be used from any thread, one
/// call at a time, which `&mut self` ensures.
pub struct Instance {
    api: Arc<Api>,
    c: fmi2Component,
    pub name: String,
    log: Box<Log>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

// SAFETY: see the type's documentation; the component pointer is only used
// through `&mut self` or `&self` calls of the FMI functions, never shared
// between threads at the same time (Instance is not Sync).
unsafe impl Send for Instance {}

impl Instance {
    pub fn new(api: Arc<Api>, name: &str, guid: &str, resources: &str, logging: bool) -> crate::Result<Instance> {
        let log: Box<Log> = Box::default();
        let cb = Box::new(callbacks(&log));
        let (cname, cguid, cres) = (CString::new(name)?, CString::new(guid)?, CString::new(resources)?);
        // SAFETY: valid C strings for the call; callbacks and log are boxed
        // and live as long as the instance.
        let c = unsafe { (api.instantiate)(cname.as_ptr(), fmi2CoSimulation, cguid.as_ptr(), cres.as_ptr(), &*cb, 0, logging as i32) };
        if c.is_null() {
            let messages = log.lock().map(|l| l.iter().map(|m| m.message.clone()).collect()).unwrap_or_default();
            return Err(crate::Error::Instantiate { instance: name.to_owned(), messages });
        }
        Ok(Instance { api, c, name: name.to_owned(), log, _callbacks: cb })
    }

    /// A new instance of a loaded FMU.
    pub fn create(fmu: &crate::fmu::Fmu, name: &str) -> crate::Result<Instance> {
        Instance::new(Arc::clone(&fmu.api), name, &fmu.md.guid, &fmu.resource_uri(), false)
    }

    /// Messages logged since the last call, removed from the buffer.
    pub fn take_messages(&self) -> Vec<LogMessage> {
        self.log.lock().map(|mut l| std::mem::take(&mut *l)).unwrap_or_default()
    }

    fn check(&self, function: &'static str, status: fmi2Status) -> Result<fmi2Status, FmiError> {
        if status >= fmi2Error || status == fmi2Discard {
            Err(FmiError { instance: self.name.clone(), function, status, messages: self.take_messages() })
        } else {
            Ok(status)
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        // SAFETY: live instance.
        let st = unsafe { (self.api.setup)(self.c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) };
        self.check("fmi2SetupExperiment", st).map(|_| ())
    }
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        // SAFETY: live instance.
        let st = unsafe { (self.api.enter)(self.c) };
        self.check("fmi2EnterInitializationMode", st).map(|_| ())
    }
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        // SAFETY: live instance.
        let st = unsafe { (self.api.exit)(self.c) };
        self.check("fmi2ExitInitializationMode", st).map(|_| ())
    }
    pub fn terminate(&mut self) -> Result<(), FmiError> {
        // SAFETY: live instance.
        let st = unsafe { (self.api.terminate)(self.c) };
        self.check("fmi2Terminate", st).map(|_| ())
    }
    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), FmiError> {
        let n = vr.len().min(out.len());
        // SAFETY: live instance; both arrays hold n elements.
        let st = unsafe { (self.api.get_real)(self.c, vr.as_ptr(), n, out.as_mut_ptr()) };
        self.check("fmi2GetReal", st).map(|_| ())
    }
    pub fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), FmiError> {
        let n = vr.len().min(v.len());
        // SAFETY: live instance; both arrays hold n elements.
        let st = unsafe { (self.api.set_real)(self.c, vr.as_ptr(), n, v.as_ptr()) };
        self.check("fmi2SetReal", st).map(|_| ())
    }
    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        let n = vr.len().min(out.len());
        // SAFETY: live instance; both arrays hold n elements.
        let st = unsafe { (self.api.get_integer)(self.c, vr.as_ptr(), n, out.as_mut_ptr()) };
        self.check("fmi2GetInteger", st).map(|_| ())
    }
    pub fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<(), FmiError> {
        let n = vr.len().min(v.len());
        // SAFETY: live instance; both arrays hold n elements.
        let st = unsafe { (self.api.set_integer)(self.c, vr.as_ptr(), n, v.as_ptr()) };
        self.check("fmi2SetInteger", st).map(|_| ())
    }
    pub fn set_boolean(&mut self, vr: &[u32], v: &[bool]) -> Result<(), FmiError> {
        let b: Vec<i32> = v.iter().map(|&x| x as i32).collect();
        let n = vr.len().min(b.len());
        // SAFETY: live instance; both arrays hold n elements.
        let st = unsafe { (self.api.set_boolean)(self.c, vr.as_ptr(), n, b.as_ptr()) };
        self.check("fmi2SetBoolean", st).map(|_| ())
    }
    pub fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<(), FmiError> {
        let texts: Vec<CString> = v.iter().map(|s| CString::new(s.as_str()).unwrap_or_default()).collect();
        let ptrs: Vec<fmi2String> = texts.iter().map(|c| c.as_ptr()).collect();
        let n = vr.len().min(ptrs.len());
        // SAFETY: live instance; both arrays hold n elements; the strings
        // live until the call returns (the FMU copies them).
        let st = unsafe { (self.api.set_string)(self.c, vr.as_ptr(), n, ptrs.as_ptr()) };
        self.check("fmi2SetString", st).map(|_| ())
    }
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        // SAFETY: live instance.
        let st = unsafe { (self.api.do_step)(self.c, t, h, 1) };
        self.check("fmi2DoStep", st).map(|_| ())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used afterwards.
        unsafe { (self.api.free_instance)(self.c) }
    }
}
