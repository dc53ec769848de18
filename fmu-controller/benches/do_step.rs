//! Cost of the controller's 1 ms doStep through the C ABI: the built shared
//! library is loaded with libloading and called like a master would.
//! Run: cargo bench -p fmu-controller --bench do_step

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_slave::abi::testing;
use fmi2_slave::ffi::*;
use libloading::{Library, Symbol};
use muscle_arm_controller::variables::*;
use std::ffi::CString;
use std::hint::black_box;
use std::path::PathBuf;

type Instantiate = unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type Setup = unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type SetInt = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32) -> fmi2Status;
type RealIo = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);

fn library() -> Library {
    // cargo bench builds the cdylib next to the bench profile's output.
    let dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"));
    let path = dir.join("release/libmuscle_arm_controller.so");
    // SAFETY: loading our own FMU library; its initialisers are Rust's.
    unsafe { Library::new(&path) }.unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn bench(c: &mut Criterion) {
    let lib = library();
    let log = testing::Log::default();
    let cb = testing::callbacks(&log);
    let guid = CString::new(fmi2_slave::guid::guid(&muscle_arm_controller::model::INFO)).unwrap();
    // SAFETY: symbols with the FMI 2.0 signatures (checked by fmi2-abi-check).
    unsafe {
        let instantiate: Symbol<Instantiate> = lib.get(b"fmi2Instantiate").unwrap();
        let setup: Symbol<Setup> = lib.get(b"fmi2SetupExperiment").unwrap();
        let enter: Symbol<Simple> = lib.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: Symbol<Simple> = lib.get(b"fmi2ExitInitializationMode").unwrap();
        let set_int: Symbol<SetInt> = lib.get(b"fmi2SetInteger").unwrap();
        let set_real: Symbol<RealIo> = lib.get(b"fmi2SetReal").unwrap();
        let get_real: Symbol<RealIo> = lib.get(b"fmi2GetReal").unwrap();
        let do_step: Symbol<DoStep> = lib.get(b"fmi2DoStep").unwrap();
        let free: Symbol<Free> = lib.get(b"fmi2FreeInstance").unwrap();
        for mode in [1, 3] {
            let c_ = instantiate(c"bench".as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
            assert!(!c_.is_null());
            assert_eq!(set_int(c_, &MODE, 1, &mode), fmi2OK);
            assert_eq!(setup(c_, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(enter(c_), fmi2OK);
            assert_eq!(exit(c_), fmi2OK);
            let inputs = [THETA_REF, THETA_REF_DER, THETA, P_M];
            let outputs = [U_V, U_FF, P_REF];
            let mut t = 0.0;
            c.bench_function(&format!("controller mode {mode}: doStep 1 ms"), |b| {
                b.iter(|| {
                    let st = do_step(c_, black_box(t), black_box(1e-3), 1);
                    t += 1e-3;
                    st
                })
            });
            let mut vals = [-0.17, 0.3, -0.171, 2.1e5];
            let mut out = [0.0; 3];
            c.bench_function(&format!("controller mode {mode}: set 4 inputs + doStep + get 3 outputs"), |b| {
                b.iter(|| {
                    vals[0] += 1e-7;
                    set_real(c_, inputs.as_ptr(), 4, vals.as_mut_ptr());
                    let st = do_step(c_, black_box(t), black_box(1e-3), 1);
                    get_real(c_, outputs.as_ptr(), 3, out.as_mut_ptr());
                    t += 1e-3;
                    black_box(out[0]);
                    st
                })
            });
            free(c_);
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
