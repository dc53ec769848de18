//! The layer with a deliberately faulty model: a panic inside the model
//! becomes fmi2Fatal with a logged message, never an unwind into the master;
//! afterwards only fmi2FreeInstance is accepted. Also: a Discard from the
//! model moves the instance to stepFailed, where Terminate is allowed.

#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::Slave;
use fmi2_slave::ffi::*;
use fmi2_slave::state::Call;
use fmi2_slave::{Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values, Variable, si};
use std::path::Path;

struct Faulty;

static VARS: [Variable; 2] = [
    Variable::real(0, "u").input(0.0).unit("V").describe("input; 1 panics, 2 discards the step"),
    Variable::real(1, "y").output().unit("V").describe("output"),
];

static INFO: ModelInfo = ModelInfo {
    model_identifier: "Faulty",
    description: "test model",
    author: "tests",
    copyright: "",
    license: "",
    variables: &VARS,
    units: &[si::V],
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_step_size: 1e-3,
    can_interpolate_inputs: false,
    outputs_depend_on_inputs: false,
};

impl Model for Faulty {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }
    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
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
    fn restore(&mut self, _: &mut StateReader<'_>, _: &Values, _: Restored) -> Result<(), SnapshotError> {
        Ok(())
    }
}

fn instance() -> Slave<Faulty> {
    let s = Slave::<Faulty>::with_logging(true);
    s.init();
    s
}

fn set_u(s: &Slave<Faulty>, u: f64) {
    assert_eq!(s.set_real(&[0], &[u]), fmi2OK);
}

#[test]
fn panic_becomes_fatal_and_only_free_is_allowed() {
    let s = instance();
    set_u(&s, 1.0);
    assert_eq!(s.do_step(0.0, 1e-3), fmi2Fatal);
    let lines = s.log();
    assert!(lines.iter().any(|l| l.contains("logStatusFatal") && l.contains("panic: model bug")), "{lines:?}");
    assert_eq!(s.call(Call::Reset), fmi2Error);
    assert_eq!(s.do_step(0.0, 1e-3), fmi2Error);
    assert!(s.log().iter().any(|l| l.contains("fmi2Reset: illegal call sequence in state fatal")));
    // Freed when dropped: fmi2FreeInstance is accepted after fmi2Fatal.
}

#[test]
fn discard_enters_step_failed_where_terminate_is_allowed() {
    let s = instance();
    set_u(&s, 2.0);
    assert_eq!(s.do_step(0.0, 1e-3), fmi2Discard);
    assert_eq!(s.last_successful_time(), (fmi2OK, 0.0));
    // stepFailed: no further step, but terminate is allowed.
    assert_eq!(s.call(Call::Terminate), fmi2OK);
    assert_eq!(s.do_step(0.0, 1e-3), fmi2Error);
    let lines = s.log();
    assert!(lines.iter().any(|l| l.contains("logStatusDiscard") && l.contains("cannot reach the end")), "{lines:?}");
    assert!(lines.iter().any(|l| l.contains("fmi2DoStep: illegal call sequence in state terminated")), "{lines:?}");
}

#[test]
fn model_description_of_a_second_model_uses_the_same_layer() {
    let xml = fmi2_slave::description::model_description(&INFO).unwrap();
    assert!(xml.contains(r#"modelIdentifier="Faulty""#));
    assert!(xml.contains(r#"<Unknown index="2" dependencies=""/>"#));
}
