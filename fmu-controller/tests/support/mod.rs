//! Drives the controller through its exported C functions, in process.
#![allow(dead_code)]

use fmi2_slave::ffi::*;
use muscle_arm_controller as fmu;
use std::ffi::{CStr, CString, c_char};
use std::sync::Mutex;

/// Collected log lines of one instance: "status category: message".
pub type Log = Mutex<Vec<String>>;

unsafe extern "C" fn collect(env: fmi2ComponentEnvironment, _name: fmi2String, status: fmi2Status, category: fmi2String, message: fmi2String, arg: *const c_char) {
    // SAFETY: env is the &Log we registered; the layer always calls the
    // logger with the format "%s" and one string argument.
    unsafe {
        let log = &*(env as *const Log);
        let fmt = CStr::from_ptr(message).to_string_lossy();
        let text = if fmt == "%s" { CStr::from_ptr(arg).to_string_lossy().into_owned() } else { fmt.into_owned() };
        let cat = CStr::from_ptr(category).to_string_lossy();
        log.lock().unwrap().push(format!("{status} {cat}: {text}"));
    }
}

/// The master's logger is variadic in C. Rust cannot define a variadic
/// function on stable, so the test logger takes exactly the arguments the
/// layer passes (format "%s" plus one string); on the x86-64 and AArch64
/// System V ABIs such a call is compatible, which is also how fmpy's
/// ctypes logger works.
pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);
    type Variadic = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    // SAFETY: see above; both are plain function pointers of the same size.
    let logger: Variadic = unsafe { std::mem::transmute::<Fixed, Variadic>(collect) };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut _,
    }
}

pub fn guid() -> CString {
    CString::new(fmi2_slave::guid::guid(&fmu::model::INFO)).unwrap()
}

pub struct Slave {
    pub c: fmi2Component,
    // Keeps the callbacks struct alive as long as the instance.
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Slave {
    pub fn new(log: &Log) -> Slave {
        let cb = Box::new(callbacks(log));
        let guid = guid();
        // SAFETY: valid C strings and callbacks that outlive the instance.
        let c = unsafe {
            fmu::fmi2Instantiate(c"ctl".as_ptr(), fmi2CoSimulation, guid.as_ptr(), c"file:///tmp".as_ptr(), &*cb, 0, 0)
        };
        assert!(!c.is_null());
        Slave { c, _callbacks: cb }
    }

    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> fmi2Status {
        // SAFETY: arrays of equal length, live instance.
        unsafe { fmu::fmi2SetReal(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_real(&self, vr: &[u32], v: &mut [f64]) -> fmi2Status {
        // SAFETY: arrays of equal length, live instance.
        unsafe { fmu::fmi2GetReal(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) }
    }
    pub fn set_integer(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        // SAFETY: arrays of equal length, live instance.
        unsafe { fmu::fmi2SetInteger(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn init(&self) {
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmu::fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmu::fmi2EnterInitializationMode(self.c), fmi2OK);
            assert_eq!(fmu::fmi2ExitInitializationMode(self.c), fmi2OK);
        }
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmu::fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used afterwards.
        unsafe { fmu::fmi2FreeInstance(self.c) }
    }
}
