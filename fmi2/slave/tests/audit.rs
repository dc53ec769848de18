//! The layer's audit after initialization and every step: a model whose
//! state overflows from finite, in-range inputs is stopped with fmi2Error
//! naming what overflowed and the inputs, instead of stepping on with
//! fmi2OK and handing out a state that no restore accepts. Warnings reach
//! the logger with debug logging off.

#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::Slave;
use fmi2_slave::ffi::*;
use fmi2_slave::{Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values, Variable, si};
use std::path::Path;

/// Integrates `gain * u` into an internal accumulator; `y` is a local
/// that shows `u * gain` (so it can overflow too, with `show`).
#[derive(Default)]
struct Accumulator {
    acc: f64,
}

static VARS: [Variable; 4] = [
    Variable::real(0, "u").input(0.0).range(-1e300, 1e300).unit("V").describe("input"),
    Variable::real(1, "gain").parameter(1.0).tunable().range(-1e300, 1e300).unit("1").describe("gain"),
    Variable::real(2, "y").output().unit("V").describe("the accumulator, or u * gain when u > 1e299"),
    Variable::real(3, "warn").parameter(0.0).tunable().range(0.0, 1.0).unit("1").describe("1: every step warns"),
];

static INFO: ModelInfo = ModelInfo {
    model_identifier: "Accumulator",
    description: "test model",
    author: "tests",
    copyright: "",
    license: "",
    variables: &VARS,
    units: &[si::V, si::ONE],
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_step_size: 1e-3,
    can_interpolate_inputs: false,
    outputs_depend_on_inputs: false,
};

impl Model for Accumulator {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }
    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
        Accumulator::default()
    }
    fn validate(&self, _: &Values) -> Result<(), ModelError> {
        Ok(())
    }
    fn update_initial(&mut self, _: &mut Values, _: f64) {}
    fn initialize(&mut self, _: &mut Values, _: &fmi2_slave::Experiment) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _: f64, h: f64) -> Result<(), ModelError> {
        // Deliberately unguarded: the layer must catch what a model misses.
        self.acc += v.real(1) * v.real(0) * h * 1e10;
        v.set_real(2, if v.real(0) > 1e299 { v.real(0) * v.real(1) } else { self.acc.clamp(-1.0, 1.0) });
        if v.real(3) == 1.0 {
            return Err(ModelError::Warning("a warning of this step".into()));
        }
        Ok(())
    }
    fn save(&self, w: &mut StateWriter<'_>) {
        w.f64(self.acc);
    }
    fn restore(&mut self, r: &mut StateReader<'_>, _: &Values, restored: Restored) -> Result<(), SnapshotError> {
        self.acc = r.f64()?;
        if restored.initialized && !self.acc.is_finite() {
            return Err(SnapshotError::Rejected(format!("acc = {} is not a finite number", self.acc)));
        }
        Ok(())
    }
}

#[test]
fn an_internal_overflow_is_an_error_that_names_the_inputs_and_keeps_restorable_states() {
    let s = Slave::<Accumulator>::new();
    s.init();
    assert_eq!(s.set_real(&[0], &[1e299]), fmi2OK);
    assert_eq!(s.do_step(0.0, 1e-3), fmi2OK); // 1e306: large but finite
    let good = s.save();
    assert_eq!(s.restore(&good), fmi2OK);
    // The next steps overflow the accumulator (the output shows u, so only
    // the model's own state shows it).
    assert_eq!(s.set_real(&[0], &[1e300]), fmi2OK);
    let mut t = 1e-3;
    let mut status = fmi2OK;
    for _ in 0..100 {
        status = s.do_step(t, 1e-3);
        if status != fmi2OK {
            break;
        }
        t += 1e-3;
    }
    assert_eq!(status, fmi2Error, "{:?}", s.log());
    let log = s.log().join("\n");
    assert!(log.contains("internal state overflowed (its Real #0 = inf)"), "{log}");
    assert!(log.contains("`u` = 1e300"), "{log}");
    // A state saved before is restored, and the instance steps on from it.
    assert_eq!(s.restore(&good), fmi2OK);
    assert_eq!(s.set_real(&[0], &[0.0]), fmi2OK);
    assert_eq!(s.do_step(1e-3, 1e-3), fmi2OK);
}

#[test]
fn a_non_finite_output_after_a_step_is_an_error_naming_it() {
    let s = Slave::<Accumulator>::new();
    s.init();
    assert_eq!(s.set_real(&[0, 1], &[1e300, 1e300]), fmi2OK);
    assert_eq!(s.do_step(0.0, 1e-3), fmi2Error);
    let log = s.log().join("\n");
    assert!(log.contains("`y` = inf is not a finite number after the step to 0.001"), "{log}");
}

#[test]
fn warnings_reach_the_logger_with_debug_logging_off() {
    let s = Slave::<Accumulator>::with_logging(false);
    s.init();
    assert_eq!(s.set_real(&[3], &[1.0]), fmi2OK);
    assert_eq!(s.do_step(0.0, 1e-3), fmi2Warning);
    let log = s.log();
    assert!(log.iter().any(|l| l.contains("logStatusWarning") && l.contains("a warning of this step")), "{log:?}");
    // The calls themselves are debug information: not logged.
    assert!(!log.iter().any(|l| l.contains("logCalls")), "{log:?}");
}
