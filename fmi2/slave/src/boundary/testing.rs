//! Test support for FMUs built on this layer (feature `testing`): a
//! collecting logger, an in-process driver that goes through the same
//! functions as the exported symbols, and an allocation counter.

use super::*;
use crate::instance::Instance;
use crate::model::Model;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::marker::PhantomData;

pub use fmi2_host::logger::{CollectedLog as Log, collecting_callbacks as callbacks};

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
        Slave::with_logging(false)
    }

    /// An instance with debug logging on (every call is logged) or off.
    pub fn with_logging(on: bool) -> Slave<M> {
        let log = Box::new(Log::default());
        let callbacks = Box::new(callbacks(&log));
        let info = M::info(None).expect("a model with a fixed interface");
        let guid = CString::new(crate::guid::guid(info)).expect("no NUL");
        // SAFETY: valid strings; the callbacks and the log live as long
        // as the instance (freed first in Drop).
        let c = unsafe {
            instantiate::<M>(c"test".as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &*callbacks, 0, on as fmi2Boolean)
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", log.lock().map(|l| l.clone()));
        Slave { c, _callbacks: callbacks, log, _model: PhantomData }
    }
    /// The logged lines as "status category: message".
    pub fn log(&self) -> Vec<String> {
        self.log.lock().map(|l| l.iter().map(|r| format!("{} {}: {}", r.status, r.category, r.message)).collect()).unwrap_or_default()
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
    pub fn set_boolean(&self, vr: &[u32], v: &[bool]) -> fmi2Status {
        assert_eq!(vr.len(), v.len());
        let v: Vec<i32> = v.iter().map(|&b| i32::from(b)).collect();
        // SAFETY: live instance, arrays of equal length.
        unsafe { set_values::<M, i32>(self.c, Call::SetBoolean, vr.as_ptr(), vr.len(), v.as_ptr(), Instance::set_boolean) }
    }
    /// Sets every value of a named parameter set (Reals, Booleans, and
    /// Integers for the selectors), by the names of the model's declaration.
    pub fn apply(&self, set: &crate::ParameterSet) {
        let info = M::info(None).expect("a model with a fixed interface");
        for (name, value) in set.values() {
            let v = info.variable(name).unwrap_or_else(|| panic!("{}: no variable {name}", set.name));
            let status = match v.kind {
                crate::variables::Kind::Real => self.set_real(&[v.vr], &[value]),
                crate::variables::Kind::Boolean => self.set_boolean(&[v.vr], &[value != 0.0]),
                _ => self.set_integer(&[v.vr], &[value as i32]),
            };
            assert_eq!(status, fmi2OK, "{}: {name} = {value}: {:?}", set.name, self.log());
        }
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
    /// As `init`, but reports whether initialization ended with fmi2OK
    /// instead of asserting it.
    pub fn try_init(&self) -> bool {
        // SAFETY: live instance.
        unsafe {
            assert_eq!(setup_experiment::<M>(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(simple::<M>(self.c, Call::EnterInitializationMode), fmi2OK);
            simple::<M>(self.c, Call::ExitInitializationMode) == fmi2OK
        }
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { do_step::<M>(self.c, t, h, 1) }
    }
    /// fmi2EnterInitializationMode, fmi2ExitInitializationMode,
    /// fmi2Terminate, fmi2Reset or fmi2CancelStep.
    pub fn call(&self, call: Call) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { simple::<M>(self.c, call) }
    }
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        // SAFETY: live instance; `t` is writable.
        let st = unsafe { get_status::<M, f64>(self.c, Call::GetRealStatus, fmi2LastSuccessfulTime, &mut t, real_status) };
        (st, t)
    }
    /// Takes an FMU state and leaves it to the instance: fmi2FreeInstance
    /// frees it (when the Slave is dropped).
    pub fn keep_state(&self) -> fmi2Status {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instance; out-pointer to a local.
        unsafe { get_fmu_state::<M>(self.c, &mut state) }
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
    static LIVE_BYTES: Cell<isize> = const { Cell::new(0) };
}

/// A global allocator that counts allocations per thread. Install it in
/// a test binary with `#[global_allocator]`.
pub struct CountingAllocator;

// SAFETY: forwards to the system allocator; the counter is a const
// thread-local Cell, which never allocates itself.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        LIVE_BYTES.with(|c| c.set(c.get() + l.size() as isize));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE_BYTES.with(|c| c.set(c.get() - l.size() as isize));
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        LIVE_BYTES.with(|c| c.set(c.get() + n as isize - l.size() as isize));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(p, l, n) }
    }
}

/// Bytes allocated and not freed on this thread (with [`CountingAllocator`]).
pub fn live_bytes() -> isize {
    LIVE_BYTES.with(Cell::get)
}

/// Allocations made on this thread so far (with [`CountingAllocator`]).
pub fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// A fingerprint of a run, to show that a change of the code left every
/// output bit where it was: FNV-1a over the bits of every Real output of
/// the model's declaration after initialization and after each of `steps`
/// communication steps of `h`. Before each step `inputs(k, t, slave)` sets
/// what the model is driven with. Returns the fingerprint and the outputs
/// at the end.
pub fn output_fingerprint<M: Model>(s: &Slave<M>, steps: usize, h: f64, inputs: &dyn Fn(usize, f64, &Slave<M>)) -> (u64, Vec<f64>) {
    use crate::variables::{Causality, Kind};
    let info = M::info(None).expect("a model with a fixed interface");
    let outputs: Vec<u32> =
        info.variables.iter().filter(|v| v.causality == Causality::Output && v.kind == Kind::Real).map(|v| v.vr).collect();
    let mut values = vec![0.0; outputs.len()];
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut add = |values: &[f64]| {
        for x in values {
            for b in x.to_bits().to_le_bytes() {
                hash = (hash ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
            }
        }
    };
    assert_eq!(s.get_real(&outputs, &mut values), fmi2OK);
    add(&values);
    for k in 0..steps {
        let t = k as f64 * h;
        inputs(k, t, s);
        assert_eq!(s.do_step(t, h), fmi2OK, "step {k} at t = {t}: {:?}", s.log());
        assert_eq!(s.get_real(&outputs, &mut values), fmi2OK);
        add(&values);
    }
    (hash, values)
}
