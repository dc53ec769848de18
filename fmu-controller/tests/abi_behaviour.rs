//! Behaviour through the exported C functions that the Python tests cannot
//! observe as directly: bit-exact state restore, independence of instances
//! on several threads.

mod support;

use fmi2_slave::ffi::*;
use muscle_arm_controller as fmu;
use muscle_arm_controller::variables::*;
use support::{Log, Slave};

fn drive(s: &Slave, from: usize, to: usize) -> Vec<u64> {
    let mut trace = Vec::new();
    let mut out = [0.0; 3];
    for k in from..to {
        let t = k as f64 * 1e-3;
        let reference = -0.17 + 0.08 * (2.0 * std::f64::consts::PI * t).sin();
        let measured = -0.17 + 0.05 * (2.0 * std::f64::consts::PI * t - 0.3).sin();
        assert_eq!(s.set_real(&[THETA_REF, THETA_REF_DER, THETA, P_M], &[reference, 0.5, measured, 2.2e5]), 0);
        assert_eq!(s.do_step(t, 1e-3), 0);
        assert_eq!(s.get_real(&[U_V, U_FF, P_REF], &mut out), 0);
        trace.extend(out.iter().map(|x| x.to_bits()));
    }
    trace
}

#[test]
fn restoring_a_serialized_state_reproduces_the_run_bit_for_bit() {
    let log = Log::default();
    let s = Slave::new(&log);
    assert_eq!(s.set_integer(&[MODE], &[3]), 0);
    s.init();
    drive(&s, 0, 300);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: live instance, out-pointers to locals.
    let bytes = unsafe {
        assert_eq!(fmu::fmi2GetFMUstate(s.c, &mut state), fmi2OK);
        assert_eq!(fmu::fmi2SerializedFMUstateSize(s.c, state, &mut size), fmi2OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(fmu::fmi2SerializeFMUstate(s.c, state, buf.as_mut_ptr(), size), fmi2OK);
        assert_eq!(fmu::fmi2FreeFMUstate(s.c, &mut state), fmi2OK);
        assert!(state.is_null());
        buf
    };
    let first = drive(&s, 300, 700);

    // Restore into a different, fresh instance from the bytes alone.
    let s2 = Slave::new(&log);
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: live instance, buffer of `size` bytes.
    unsafe {
        assert_eq!(fmu::fmi2DeSerializeFMUstate(s2.c, bytes.as_ptr(), size, &mut restored), fmi2OK);
        assert_eq!(fmu::fmi2SetFMUstate(s2.c, restored), fmi2OK);
        assert_eq!(fmu::fmi2FreeFMUstate(s2.c, &mut restored), fmi2OK);
    }
    let second = drive(&s2, 300, 700);
    assert_eq!(first, second);
}

#[test]
fn instances_on_threads_are_independent() {
    let reference = {
        let log = Log::default();
        let s = Slave::new(&log);
        assert_eq!(s.set_integer(&[MODE], &[2]), 0);
        s.init();
        drive(&s, 0, 2000)
    };
    let handles: Vec<_> = (0..8)
        .map(|i| {
            std::thread::spawn(move || {
                let log = Log::default();
                let s = Slave::new(&log);
                // Odd threads run another mode at the same time.
                let mode = if i % 2 == 0 { 2 } else { 3 };
                assert_eq!(s.set_integer(&[MODE], &[mode]), 0);
                s.init();
                (mode, drive(&s, 0, 2000))
            })
        })
        .collect();
    for h in handles {
        let (mode, trace) = h.join().unwrap();
        if mode == 2 {
            assert_eq!(trace, reference);
        } else {
            assert_ne!(trace, reference);
        }
    }
}

#[test]
fn errors_are_logged_with_logging_off_and_name_the_variable() {
    let log = Log::default();
    let s = Slave::new(&log);
    s.init();
    assert_eq!(s.set_real(&[THETA], &[f64::NAN]), fmi2Error);
    let lines = log.lock().unwrap().clone();
    assert!(lines.iter().any(|l| l.contains("fmi2SetReal") && l.contains("`theta`") && l.contains("NaN")), "{lines:?}");
}
