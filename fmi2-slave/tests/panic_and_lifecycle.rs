//! The layer with a deliberately faulty model: a panic inside the model
//! becomes fmi2Fatal with a logged message, never an unwind into the master;
//! afterwards only fmi2FreeInstance is accepted. Also: a Discard from the
//! model moves the instance to stepFailed, where Terminate is allowed.

use fmi2_slave::abi::{self, testing};
use fmi2_slave::ffi::*;
use fmi2_slave::state::Call;
use fmi2_slave::{Model, ModelError, ModelInfo, SnapshotError, StateReader, StateWriter, Values, Variable};
use std::ffi::CString;

struct Faulty;

static VARS: [Variable; 2] = [
    Variable::real(0, "u").input(0.0).unit("V").describe("input; 1 panics, 2 discards the step"),
    Variable::real(1, "y").output().unit("V").describe("output"),
];

impl Model for Faulty {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Faulty",
        description: "test model",
        author: "tests",
        variables: &VARS,
        default_start_time: 0.0,
        default_stop_time: 1.0,
        default_step_size: 1e-3,
        can_interpolate_inputs: false,
        outputs_depend_on_inputs: false,
    };
    fn new() -> Self {
        Faulty
    }
    fn validate(&self, _: &Values) -> Result<(), ModelError> {
        Ok(())
    }
    fn update_initial(&mut self, _: &mut Values, _: f64) {}
    fn initialize(&mut self, _: &mut Values, _: &fmi2_slave::Experiment) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _: f64, _: f64) -> Result<(), ModelError> {
        match v.real(0) {
            1.0 => panic!("model bug"),
            2.0 => Err(ModelError::Discard("cannot reach the end of the step".into())),
            x => {
                v.set_real(1, x);
                Ok(())
            }
        }
    }
    fn save(&self, _: &mut StateWriter<'_>) {}
    fn restore(&mut self, _: &mut StateReader<'_>, _: &Values) -> Result<(), SnapshotError> {
        Ok(())
    }
}

fn instance(log: &testing::Log) -> (fmi2Component, Box<fmi2CallbackFunctions>) {
    let cb = Box::new(testing::callbacks(log));
    let guid = CString::new(fmi2_slave::guid::guid(&Faulty::INFO)).unwrap();
    // SAFETY: valid strings; callbacks outlive the instance.
    let c = unsafe {
        abi::instantiate::<Faulty>(c"f".as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &*cb, 0, 1)
    };
    assert!(!c.is_null());
    // SAFETY: live instance.
    unsafe {
        assert_eq!(abi::setup_experiment::<Faulty>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(abi::simple::<Faulty>(c, Call::EnterInitializationMode), fmi2OK);
        assert_eq!(abi::simple::<Faulty>(c, Call::ExitInitializationMode), fmi2OK);
    }
    (c, cb)
}

fn log_lines(log: &testing::Log) -> Vec<String> {
    log.lock().unwrap().iter().map(|r| format!("{} {}", r.category, r.message)).collect()
}

fn set_u(c: fmi2Component, u: f64) {
    // SAFETY: live instance, one-element arrays.
    let st = unsafe { abi::set_values::<Faulty, f64>(c, Call::SetReal, &0, 1, &u, fmi2_slave::Instance::set_real) };
    assert_eq!(st, fmi2OK);
}

#[test]
fn panic_becomes_fatal_and_only_free_is_allowed() {
    let log = testing::Log::default();
    let (c, _cb) = instance(&log);
    set_u(c, 1.0);
    // SAFETY: live instance.
    let st = unsafe { abi::do_step::<Faulty>(c, 0.0, 1e-3, 1) };
    assert_eq!(st, fmi2Fatal);
    let lines = log_lines(&log);
    assert!(lines.iter().any(|l| l.contains("logStatusFatal") && l.contains("panic: model bug")), "{lines:?}");
    // SAFETY: live (fatal) instance.
    unsafe {
        assert_eq!(abi::simple::<Faulty>(c, Call::Reset), fmi2Error);
        assert_eq!(abi::do_step::<Faulty>(c, 0.0, 1e-3, 1), fmi2Error);
        abi::free_instance::<Faulty>(c);
    }
    assert!(log_lines(&log).iter().any(|l| l.contains("fmi2Reset: illegal call sequence in state fatal")));
}

#[test]
fn discard_enters_step_failed_where_terminate_is_allowed() {
    let log = testing::Log::default();
    let (c, _cb) = instance(&log);
    set_u(c, 2.0);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(abi::do_step::<Faulty>(c, 0.0, 1e-3, 1), fmi2Discard);
        let mut t = -1.0;
        let st = abi::get_status::<Faulty, f64>(c, Call::GetRealStatus, fmi2LastSuccessfulTime, &mut t, abi::real_status);
        assert_eq!((st, t), (fmi2OK, 0.0));
        // stepFailed: no further step, but terminate is allowed.
        assert_eq!(abi::simple::<Faulty>(c, Call::Terminate), fmi2OK);
        assert_eq!(abi::do_step::<Faulty>(c, 0.0, 1e-3, 1), fmi2Error);
        abi::free_instance::<Faulty>(c);
    }
    let lines = log_lines(&log);
    assert!(lines.iter().any(|l| l.contains("logStatusDiscard") && l.contains("cannot reach the end")), "{lines:?}");
    assert!(lines.iter().any(|l| l.contains("fmi2DoStep: illegal call sequence in state terminated")), "{lines:?}");
}

#[test]
fn model_description_of_a_second_model_uses_the_same_layer() {
    let xml = fmi2_slave::xml::model_description(&Faulty::INFO).unwrap();
    assert!(xml.contains(r#"modelIdentifier="Faulty""#));
    assert!(xml.contains(r#"<Unknown index="2" dependencies=""/>"#));
}
