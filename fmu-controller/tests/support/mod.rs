//! Drives the controller through its exported C functions, in process.
#![allow(dead_code)]

use fmi2_slave::ffi::*;
use muscle_arm_controller as fmu;
use std::ffi::CString;

pub use fmi2_slave::abi::testing::{Log, callbacks};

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
