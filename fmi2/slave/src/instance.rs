//! One FMU instance: the safe core behind the C functions. Every public
//! method here corresponds to one FMI function; `run` enforces the state
//! machine for all of them in one place. Nothing here touches a C pointer.

use crate::guid;
use crate::log::{Category, Enabled, MessageBuffer};
use crate::model::{Experiment, Model, ModelError, ModelInfo, Restored};
use crate::snapshot::{self, SnapshotError, StateReader, StateWriter};
use crate::state::{Call, State};
use crate::values::{Values, Vr};
use crate::variables::{Causality, Kind, Variable};
use std::ffi::CStr;
use std::fmt;
use std::path::PathBuf;

/// The result of an FMI call, as the layer sees it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// Receives log messages; implemented at the C boundary by the master's
/// logger callback, and by a collector in tests.
pub trait LogSink: Send {
    fn log(&self, status: Status, category: &CStr, message: &CStr);
}

/// An error that has been logged already; the call returns fmi2Error.
#[derive(Debug)]
pub struct Fail;

type Outcome = Result<Status, Fail>;

/// Kinds of fmi2StatusKind, decoded from the C value by `abi`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

pub struct Instance<M: Model> {
    info: &'static ModelInfo,
    guid: String,
    sink: Box<dyn LogSink>,
    enabled: Enabled,
    msg: MessageBuffer,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    last_successful_time: f64,
    values: Values,
    /// Copy of the Real values, taken before a tunable-parameter change so
    /// that a change the model rejects can be undone without allocating.
    backup: Box<[f64]>,
    /// Calculated values are stale after a set during initialization.
    dirty: bool,
    /// In initialization mode: why the calculated values could not be
    /// computed (parameters that fail the model's validation).
    not_computed: Option<String>,
    /// The value references of the Reals the model computes (outputs first,
    /// then calculated parameters and locals), audited after every step;
    /// parameters and inputs are checked when they are set.
    computed: Box<[Vr]>,
    model: M,
    resource_dir: Option<PathBuf>,
    /// Reused buffer for snapshot payloads.
    scratch: Vec<u8>,
}

impl<M: Model> Instance<M> {
    /// The part of fmi2Instantiate after the C arguments have been decoded.
    pub fn new(info: &'static ModelInfo, sink: Box<dyn LogSink>, logging_on: bool, resource_dir: Option<PathBuf>) -> Instance<M> {
        let values = Values::at_start(info.variables);
        let n = info.variables.len();
        Instance {
            info,
            guid: guid::guid(info),
            sink,
            enabled: Enabled::all(logging_on),
            msg: MessageBuffer::new(),
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            last_successful_time: 0.0,
            values,
            backup: vec![0.0; n].into_boxed_slice(),
            dirty: true,
            not_computed: None,
            computed: computed_reals(info),
            model: M::new(info, resource_dir.as_deref()),
            resource_dir,
            scratch: Vec::new(),
        }
    }

    pub fn info(&self) -> &'static ModelInfo {
        self.info
    }
    pub fn guid(&self) -> &str {
        &self.guid
    }
    pub fn state(&self) -> State {
        self.state
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn resource_dir(&self) -> Option<&std::path::Path> {
        self.resource_dir.as_deref()
    }
    pub fn model(&self) -> &M {
        &self.model
    }
    pub fn values(&self) -> &Values {
        &self.values
    }

    // ----------------------------------------------------------------- core

    pub fn log(&mut self, status: Status, category: Category, args: fmt::Arguments<'_>) {
        if self.enabled.logs(category) {
            let message = self.msg.format(args);
            self.sink.log(status, category.name(), message);
        }
    }

    /// Logs what [`Instance::audit`] found, with the inputs that led to it
    /// (borrowing the values while the message is formatted, so the message
    /// is built in place like every other).
    fn fail_audit(&mut self, call: Call, bad: Audit, when: fmt::Arguments<'_>, advice: &str) -> Fail {
        let inputs = Inputs(self.info, &self.values);
        let message = self.msg.format(format_args!("{}: {bad} {when} (inputs: {inputs}): {advice}", call.name()));
        self.sink.log(Status::Error, Category::StatusError.name(), message);
        Fail
    }

    /// Logs an error of `call` and returns the marker that makes it fmi2Error.
    pub fn fail(&mut self, call: Call, args: fmt::Arguments<'_>) -> Fail {
        self.log(Status::Error, Category::StatusError, format_args!("{}: {}", call.name(), args));
        Fail
    }

    /// Runs `body` if `call` is allowed in the current state. Any error moves
    /// the instance to the error state, where only what the standard allows
    /// after an error is accepted (reads, FMU state, reset, free).
    pub fn run(&mut self, call: Call, args: fmt::Arguments<'_>, body: impl FnOnce(&mut Self) -> Outcome) -> Status {
        self.log(Status::Ok, Category::Calls, format_args!("{}({})", call.name(), args));
        if !call.allowed().contains(self.state) {
            let state = self.state;
            self.log(Status::Error, Category::StatusError, format_args!("{}: illegal call sequence in state {}", call.name(), state));
            if self.state != State::Fatal {
                self.state = State::Error;
            }
            return Status::Error;
        }
        match body(self) {
            Ok(status) => status,
            Err(Fail) => {
                self.state = State::Error;
                Status::Error
            }
        }
    }

    /// After a panic was caught at the C boundary.
    pub fn enter_fatal(&mut self, call: Call, what: &str) {
        self.state = State::Fatal;
        self.log(
            Status::Fatal,
            Category::StatusFatal,
            format_args!("{}: internal error (panic: {what}); the instance can only be freed", call.name()),
        );
    }

    fn model_error(&mut self, call: Call, e: ModelError) -> Outcome {
        match e {
            ModelError::Error(m) => Err(self.fail(call, format_args!("{m}"))),
            ModelError::Discard(m) => {
                self.log(Status::Discard, Category::StatusDiscard, format_args!("{}: {m}", call.name()));
                Ok(Status::Discard)
            }
            ModelError::Warning(m) => {
                self.log(Status::Warning, Category::StatusWarning, format_args!("{}: {m}", call.name()));
                Ok(Status::Warning)
            }
        }
    }

    fn variable(&mut self, call: Call, vr: Vr, kind: Kind) -> Result<&'static Variable, Fail> {
        match self.info.variables.get(vr as usize) {
            None => Err(self.fail(call, format_args!("unknown value reference {vr}"))),
            Some(v) if v.kind != kind => {
                Err(self.fail(call, format_args!("value reference {vr} is `{}` of type {}, not {}", v.name, v.kind.name(), kind.name())))
            }
            Some(v) => Ok(v),
        }
    }

    /// In initialization mode, computes what the outputs show from the
    /// parameters and inputs set so far, but only with parameters that pass
    /// the model's validation: otherwise the values stay as they were and
    /// the getters say why (fmi2Warning).
    fn refresh_if_dirty(&mut self, call: Call) -> Status {
        if self.dirty && matches!(self.state, State::InitializationMode) {
            self.dirty = false;
            self.not_computed = match self.model.validate(&self.values) {
                Ok(()) => {
                    self.model.update_initial(&mut self.values, self.time);
                    None
                }
                Err(ModelError::Error(m) | ModelError::Discard(m) | ModelError::Warning(m)) => Some(m),
            };
        }
        match self.not_computed.take() {
            Some(m) => {
                self.log(
                    Status::Warning,
                    Category::StatusWarning,
                    format_args!("{}: the calculated values are not computed while {m}", call.name()),
                );
                self.not_computed = Some(m);
                Status::Warning
            }
            None => Status::Ok,
        }
    }

    /// After initialization and every step: whatever the instance keeps
    /// must be what a restore would accept, so that a value that is finite
    /// but absurd (an input of 1e308 whose derivative overflows) can never
    /// leave a non-finite state behind an fmi2OK. Checks every Real the
    /// model computes (outputs first, by name) and the model's own state
    /// (its `audit`, by default its `save`, run into a writer that keeps
    /// nothing). The message names the value and the inputs that led to it.
    fn audit(&self) -> Option<Audit> {
        if let Some((vr, x)) = self.computed.iter().map(|&vr| (vr, self.values.real(vr))).find(|(_, x)| !x.is_finite()) {
            return Some(Audit::Variable(self.info.variables[vr as usize].name, x));
        }
        let mut w = StateWriter::audit();
        self.model.audit(&mut w);
        w.first_non_finite().map(|(k, x)| Audit::Internal(k, x))
    }

    // ------------------------------------------------------------ lifecycle

    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> Outcome {
        if names.is_empty() {
            self.enabled = Enabled::all(on);
            return Ok(Status::Ok);
        }
        let mut e = self.enabled;
        match e.set(on, names.iter().copied()) {
            Ok(()) => {
                self.enabled = e;
                Ok(Status::Ok)
            }
            Err(bad) => {
                Err(self
                    .fail(Call::SetDebugLogging, format_args!("unknown log category `{bad}` (see LogCategories in modelDescription.xml)")))
            }
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Outcome {
        let call = Call::SetupExperiment;
        if !start.is_finite() {
            return Err(self.fail(call, format_args!("startTime = {start} is not a finite number")));
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return Err(self.fail(call, format_args!("tolerance = {t} must be a positive number")));
            }
        }
        if let Some(s) = stop {
            if !s.is_finite() || s < start {
                return Err(self.fail(call, format_args!("stopTime = {s} must be finite and >= startTime = {start}")));
            }
        }
        self.tolerance = tolerance;
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        self.last_successful_time = start;
        Ok(Status::Ok)
    }

    pub fn tolerance(&self) -> Option<f64> {
        self.tolerance
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.state = State::InitializationMode;
        self.dirty = true;
        self.not_computed = None;
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        let call = Call::ExitInitializationMode;
        if let Err(e) = self.model.validate(&self.values) {
            return self.model_error(call, e).and(Err(Fail));
        }
        let experiment = Experiment { start_time: self.time, stop_time: self.stop_time, tolerance: self.tolerance };
        let mut status = Status::Ok;
        match self.model.initialize(&mut self.values, &experiment) {
            Ok(()) => {}
            Err(ModelError::Warning(m)) => status = self.model_error(call, ModelError::Warning(m))?,
            Err(e) => return self.model_error(call, e).and(Err(Fail)),
        }
        if let Some(bad) = self.audit() {
            let t = self.time;
            return Err(self.fail_audit(
                call,
                bad,
                format_args!("at the start time {t}"),
                "the model cannot start from these parameters and inputs",
            ));
        }
        self.dirty = false;
        self.not_computed = None;
        self.state = State::StepComplete;
        Ok(status)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.state = State::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> Outcome {
        self.model = M::new(self.info, self.resource_dir.as_deref());
        self.values.reset_to_start(self.info.variables);
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.last_successful_time = 0.0;
        self.dirty = true;
        self.not_computed = None;
        self.state = State::Instantiated;
        Ok(Status::Ok)
    }

    // -------------------------------------------------------------- getters

    /// Reads variables of one kind; the first unknown or mistyped value
    /// reference stops the call with its name in the log.
    fn get<T>(&mut self, call: Call, kind: Kind, vrs: &[Vr], out: &mut [T], read: impl Fn(&Values, Vr) -> T) -> Outcome {
        let status = self.refresh_if_dirty(call);
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.variable(call, vr, kind)?;
            *o = read(&self.values, vr);
        }
        Ok(status)
    }

    /// Reals; a value that is not finite is never handed out with fmi2OK
    /// (fmi2Error, naming it).
    pub fn get_real(&mut self, vrs: &[Vr], out: &mut [f64]) -> Outcome {
        let status = self.get(Call::GetReal, Kind::Real, vrs, out, Values::real)?;
        if let Some((&vr, &x)) = vrs.iter().zip(out.iter()).find(|(_, x)| !x.is_finite()) {
            let name = self.info.variables[vr as usize].name;
            return Err(
                self.fail(Call::GetReal, format_args!("`{name}` (vr {vr}) = {x} is not a finite number: the model could not compute it"))
            );
        }
        Ok(status)
    }

    pub fn get_integer(&mut self, vrs: &[Vr], out: &mut [i32]) -> Outcome {
        self.get(Call::GetInteger, Kind::Integer, vrs, out, Values::integer)
    }

    /// Booleans as the C API wants them: fmi2True = 1, fmi2False = 0.
    pub fn get_boolean(&mut self, vrs: &[Vr], out: &mut [i32]) -> Outcome {
        self.get(Call::GetBoolean, Kind::Boolean, vrs, out, |v, vr| v.boolean(vr) as i32)
    }

    /// Reads String variables: `put(k, value)` receives the k-th value,
    /// which lives in the instance until that variable changes.
    pub fn get_string(&mut self, vrs: &[Vr], mut put: impl FnMut(usize, &CStr)) -> Outcome {
        let status = self.refresh_if_dirty(Call::GetString);
        for (k, &vr) in vrs.iter().enumerate() {
            self.variable(Call::GetString, vr, Kind::String)?;
            put(k, self.values.c_string(vr));
        }
        Ok(status)
    }

    // -------------------------------------------------------------- setters

    /// Checks that the master may set `v` now.
    fn check_settable(&mut self, call: Call, v: &'static Variable) -> Result<(), Fail> {
        if v.settable_in(self.state) {
            return Ok(());
        }
        let state = self.state;
        Err(self.fail(
            call,
            format_args!(
                "cannot set `{}` (vr {}, {} {}) in state {}: {}",
                v.name,
                v.vr,
                v.variability.name(),
                v.causality.name(),
                state,
                v.why_not_settable(state)
            ),
        ))
    }

    fn check_range(&mut self, call: Call, v: &'static Variable, x: f64) -> Result<(), Fail> {
        if let Some(why) = range_violation(v, x) {
            return Err(self.fail(call, format_args!("{why}")));
        }
        Ok(())
    }

    /// Shared tail of every setter: the values were written; in
    /// initialization they make calculated values stale, between steps a
    /// tunable parameter change must pass the model's validation.
    fn after_set(&mut self, call: Call, changed_parameter: bool) -> Outcome {
        match self.state {
            State::Instantiated | State::InitializationMode => self.dirty = true,
            _ if changed_parameter => {
                if let Err(e) = self.model.validate(&self.values) {
                    self.values.reals_mut().copy_from_slice(&self.backup);
                    let msg = match e {
                        ModelError::Error(m) | ModelError::Discard(m) | ModelError::Warning(m) => m,
                    };
                    return Err(self.fail(call, format_args!("{msg}; the previous values are kept")));
                }
                self.model.parameters_changed(&self.values);
            }
            _ => {}
        }
        Ok(Status::Ok)
    }

    pub fn set_real(&mut self, vrs: &[Vr], vals: &[f64]) -> Outcome {
        let call = Call::SetReal;
        let mut parameter = false;
        for (&vr, &x) in vrs.iter().zip(vals) {
            let v = self.variable(call, vr, Kind::Real)?;
            self.check_settable(call, v)?;
            self.check_range(call, v, x)?;
            parameter |= v.causality == Causality::Parameter;
        }
        let validate = parameter && self.state == State::StepComplete;
        if validate {
            self.backup.copy_from_slice(self.values.reals());
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.set_real(vr, x);
        }
        self.after_set(call, validate)
    }

    pub fn set_integer(&mut self, vrs: &[Vr], vals: &[i32]) -> Outcome {
        let call = Call::SetInteger;
        let mut parameter = false;
        for (&vr, &x) in vrs.iter().zip(vals) {
            let v = self.variable(call, vr, Kind::Integer)?;
            self.check_settable(call, v)?;
            self.check_range(call, v, x as f64)?;
            parameter |= v.causality == Causality::Parameter;
        }
        if parameter && self.state == State::StepComplete {
            // Integer parameters of our models are fixed; tunable Integer
            // parameters would need their own backup. Refuse rather than
            // half-support them.
            return Err(self.fail(call, format_args!("tunable Integer parameters are not supported by this layer")));
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.set_integer(vr, x);
        }
        self.after_set(call, false)
    }

    pub fn set_boolean(&mut self, vrs: &[Vr], vals: &[i32]) -> Outcome {
        let call = Call::SetBoolean;
        for (&vr, &x) in vrs.iter().zip(vals) {
            let v = self.variable(call, vr, Kind::Boolean)?;
            self.check_settable(call, v)?;
            if x != 0 && x != 1 {
                return Err(self.fail(call, format_args!("`{}` (vr {vr}) = {x} is not a Boolean (fmi2True = 1, fmi2False = 0)", v.name)));
            }
            if v.causality == Causality::Parameter && self.state == State::StepComplete {
                return Err(self.fail(call, format_args!("tunable Boolean parameters are not supported by this layer")));
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.set_boolean(vr, x == 1);
        }
        self.after_set(call, false)
    }

    /// Sets String variables (fixed parameters: before initialization
    /// ends). The boundary has decoded the C strings as UTF-8.
    pub fn set_string(&mut self, vrs: &[Vr], vals: &[&str]) -> Outcome {
        let call = Call::SetString;
        for &vr in vrs {
            let v = self.variable(call, vr, Kind::String)?;
            self.check_settable(call, v)?;
            if v.causality == Causality::Parameter && self.state == State::StepComplete {
                return Err(self.fail(call, format_args!("tunable String parameters are not supported by this layer")));
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.set_string(vr, x);
        }
        self.after_set(call, false)
    }

    pub fn set_real_input_derivatives(&mut self, vrs: &[Vr], orders: &[i32], vals: &[f64]) -> Outcome {
        let call = Call::SetRealInputDerivatives;
        if !self.info.can_interpolate_inputs {
            return Err(self.fail(call, format_args!("this FMU does not interpolate inputs (canInterpolateInputs = false)")));
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(vals) {
            let v = self.variable(call, vr, Kind::Real)?;
            if v.causality != Causality::Input {
                return Err(self.fail(call, format_args!("`{}` (vr {vr}) is not an input", v.name)));
            }
            if !(1..=2).contains(&order) {
                return Err(self.fail(call, format_args!("derivative order {order} of `{}` is not 1 or 2", v.name)));
            }
            if !x.is_finite() {
                return Err(self.fail(call, format_args!("derivative of `{}` (order {order}) = {x} is not finite", v.name)));
            }
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(vals) {
            self.values.set_input_derivative(vr, order as usize, x);
        }
        Ok(Status::Ok)
    }

    pub fn get_real_output_derivatives(&mut self, vrs: &[Vr]) -> Outcome {
        let call = Call::GetRealOutputDerivatives;
        if let Some(&vr) = vrs.first() {
            let v = self.variable(call, vr, Kind::Real)?;
            return Err(self.fail(call, format_args!("no derivatives of `{}`: this FMU has maxOutputDerivativeOrder = 0", v.name)));
        }
        Ok(Status::Ok)
    }

    pub fn get_directional_derivative(&mut self) -> Outcome {
        Err(self.fail(Call::GetDirectionalDerivative, format_args!("not provided by this FMU (providesDirectionalDerivative = false)")))
    }

    // ------------------------------------------------------------- stepping

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        let call = Call::DoStep;
        if !t.is_finite() || !h.is_finite() || h <= 0.0 || !(t + h).is_finite() {
            return Err(self.fail(
                call,
                format_args!(
                    "currentCommunicationPoint = {t} and communicationStepSize = {h}: need finite values, h > 0 and a finite end t + h"
                ),
            ));
        }
        // Masters accumulate time differently (t += h over millions of
        // steps): accept rounding of a millionth of the step (at most of
        // 1 s) plus 1e-9 of the time, not more: a wrong communication point
        // is refused however long the step.
        let tol = 1e-6 * h.min(1.0) + 1e-9 * t.abs().max(self.time.abs());
        if (t - self.time).abs() > tol {
            let now = self.time;
            return Err(
                self.fail(call, format_args!("currentCommunicationPoint = {t} does not match the instance time {now} (tolerance {tol:e})"))
            );
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + tol {
                return Err(self.fail(call, format_args!("step to {} would pass the stop time {stop}", t + h)));
            }
        }
        let done = match self.model.do_step(&mut self.values, t, h) {
            Ok(()) => Ok(Status::Ok),
            // The step was done; the master is told what to look at.
            Err(ModelError::Warning(m)) => Err(m),
            Err(e) => {
                let out = self.model_error(call, e);
                if matches!(out, Ok(Status::Discard)) {
                    self.state = State::StepFailed;
                }
                return out;
            }
        };
        self.time = t + h;
        self.last_successful_time = self.time;
        self.values.clear_input_derivatives();
        if let Some(bad) = self.audit() {
            let end = self.time;
            return Err(self.fail_audit(call, bad, format_args!("after the step to {end}"), "restore a saved state or reset"));
        }
        match done {
            Ok(s) => Ok(s),
            Err(m) => self.model_error(call, ModelError::Warning(m)),
        }
    }

    pub fn status_unavailable(&mut self, call: Call, kind: StatusKind) -> Outcome {
        self.log(
            Status::Discard,
            Category::StatusDiscard,
            format_args!("{}: status {kind:?} is not available (this FMU never runs asynchronously)", call.name()),
        );
        Ok(Status::Discard)
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    // ------------------------------------------------------------ FMU state

    /// Writes the complete instance state into `out` (sealed format).
    pub fn save_state(&mut self, out: &mut Vec<u8>) {
        let mut payload = std::mem::take(&mut self.scratch);
        payload.clear();
        {
            let mut w = StateWriter::new(&mut payload);
            w.u8(self.state as u8);
            w.f64(self.time);
            w.f64(self.start_time);
            w.bool(self.stop_time.is_some());
            w.f64(self.stop_time.unwrap_or(0.0));
            w.bool(self.tolerance.is_some());
            w.f64(self.tolerance.unwrap_or(0.0));
            w.f64(self.last_successful_time);
            w.bool(self.dirty);
            let n = self.info.variables.len();
            w.u32(n as u32);
            for &x in self.values.reals() {
                w.f64(x);
            }
            for &x in self.values.integers() {
                w.i32(x);
            }
            for &x in self.values.booleans() {
                w.bool(x);
            }
            // Only String variables have a String slot worth saving; models
            // without them keep the payload of format version 1 unchanged.
            for v in self.info.variables.iter().filter(|v| v.kind == Kind::String) {
                let bytes = self.values.strings()[v.vr as usize].as_bytes();
                w.u32(bytes.len() as u32);
                w.bytes(bytes);
            }
            for d in self.values.input_derivatives() {
                for &x in d.iter() {
                    w.f64(x);
                }
            }
            self.model.save(&mut w);
        }
        snapshot::seal(&self.guid, &payload, out);
        self.scratch = payload;
    }

    /// Decodes a sealed state completely without touching the instance.
    fn decode(&self, data: &[u8]) -> Result<Decoded<M>, SnapshotError> {
        let payload = snapshot::open(&self.guid, data)?;
        let mut r = StateReader::new(payload);
        let state = State::from_u8(r.u8()?).ok_or(SnapshotError::Invalid("machine state"))?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let has_stop = r.bool()?;
        let stop = r.f64()?;
        let has_tol = r.bool()?;
        let tol = r.f64()?;
        let last_successful_time = r.f64()?;
        let dirty = r.bool()?;
        let n = r.u32()? as usize;
        if n != self.info.variables.len() {
            return Err(SnapshotError::Invalid("variable count"));
        }
        let mut values = self.values.clone();
        for x in values.reals_mut() {
            *x = r.f64()?;
        }
        for x in values.integers_mut() {
            *x = r.i32()?;
        }
        for x in values.booleans_mut() {
            *x = r.bool()?;
        }
        for v in self.info.variables.iter().filter(|v| v.kind == Kind::String) {
            let len = r.u32()? as usize;
            let text = std::str::from_utf8(r.bytes(len)?).map_err(|_| SnapshotError::Invalid("String value"))?;
            if text.contains('\0') {
                return Err(SnapshotError::Invalid("String value"));
            }
            values.strings_mut()[v.vr as usize] = std::ffi::CString::new(text).map_err(|_| SnapshotError::Invalid("String value"))?;
        }
        for d in values.input_derivatives_mut() {
            for x in d.iter_mut() {
                *x = r.f64()?;
            }
        }
        let mut model = M::new(self.info, self.resource_dir.as_deref());
        self.check_restored(
            state,
            [time, start_time, last_successful_time],
            has_stop.then_some(stop),
            has_tol.then_some(tol),
            &values,
            &model,
        )?;
        let initialized = matches!(state, State::StepComplete | State::StepFailed | State::StepCanceled | State::Terminated);
        model.restore(&mut r, &values, Restored { time, initialized })?;
        r.finish()?;
        Ok(Decoded {
            state,
            time,
            start_time,
            stop_time: has_stop.then_some(stop),
            tolerance: has_tol.then_some(tol),
            last_successful_time,
            dirty,
            values,
            model,
        })
    }

    /// A restored state is checked as strictly as the calls that would
    /// have made it: a machine state in which fmi2GetFMUstate can be
    /// called, finite times, every value finite and parameters and inputs
    /// in their declared ranges, and past initialization the model's own
    /// validation. The first bad field is named.
    fn check_restored(
        &self,
        state: State,
        [time, start, last]: [f64; 3],
        stop: Option<f64>,
        tolerance: Option<f64>,
        values: &Values,
        model: &M,
    ) -> Result<(), SnapshotError> {
        let reject = |why: String| Err(SnapshotError::Rejected(why));
        use State::*;
        if !matches!(state, Instantiated | InitializationMode | StepComplete | StepFailed | StepCanceled | Terminated | Error) {
            return reject(format!("machine state `{state}` is not one in which a state can be saved"));
        }
        for (name, x) in [("time", time), ("startTime", start), ("lastSuccessfulTime", last)] {
            if !x.is_finite() {
                return reject(format!("{name} = {x} is not a finite number"));
            }
        }
        if time < start {
            return reject(format!("time = {time} is before startTime = {start}"));
        }
        if let Some(s) = stop {
            if !s.is_finite() || s < start {
                return reject(format!("stopTime = {s} must be finite and not before startTime = {start}"));
            }
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return reject(format!("tolerance = {t} must be a positive number"));
            }
        }
        // Parameters and inputs passed their range checks in every state;
        // the combination and the computed values only after a successful
        // initialization: a state saved before it, or in the error state
        // (after initialization or a step failed), may hold what was then
        // refused, and restoring it must give back exactly that.
        let validated = matches!(state, StepComplete | StepFailed | StepCanceled | Terminated);
        for v in self.info.variables {
            let x = match v.kind {
                Kind::Real => values.real(v.vr),
                Kind::Integer => f64::from(values.integer(v.vr)),
                Kind::Boolean | Kind::String => continue,
            };
            let why = if matches!(v.causality, Causality::Parameter | Causality::Input) {
                range_violation(v, x)
            } else if validated && !x.is_finite() {
                Some(format!("`{}` = {x} is not a finite number", v.name))
            } else {
                None
            };
            if let Some(why) = why {
                return reject(why);
            }
        }
        if values.input_derivatives().iter().flat_map(|d| d.iter()).any(|x| !x.is_finite()) {
            return reject("an input derivative is not a finite number".into());
        }
        if validated {
            if let Err(ModelError::Error(m) | ModelError::Discard(m) | ModelError::Warning(m)) = model.validate(values) {
                return reject(m);
            }
        }
        Ok(())
    }

    /// Checks a sealed state (for fmi2DeSerializeFMUstate).
    pub fn check_state(&mut self, call: Call, data: &[u8]) -> Outcome {
        match self.decode(data) {
            Ok(_) => Ok(Status::Ok),
            Err(e) => Err(self.fail(call, format_args!("{e}"))),
        }
    }

    /// Restores a sealed state; on any defect nothing changes.
    pub fn restore_state(&mut self, data: &[u8]) -> Outcome {
        match self.decode(data) {
            Ok(d) => {
                self.state = d.state;
                self.time = d.time;
                self.start_time = d.start_time;
                self.stop_time = d.stop_time;
                self.tolerance = d.tolerance;
                self.last_successful_time = d.last_successful_time;
                self.dirty = d.dirty;
                self.not_computed = None;
                self.values = d.values;
                self.model = d.model;
                Ok(Status::Ok)
            }
            Err(e) => Err(self.fail(Call::SetFMUstate, format_args!("{e}"))),
        }
    }
}

/// Why `x` may not be the value of `v`: not finite, outside the declared
/// range, or a subnormal parameter (no physical parameter is below
/// 2.2e-308, and subnormal arithmetic is a hundred times slower).
pub fn range_violation(v: &Variable, x: f64) -> Option<String> {
    let (name, vr) = (v.name, v.vr);
    let shown = Number(x);
    if !x.is_finite() {
        return Some(format!("`{name}` (vr {vr}) = {shown} is not a finite number"));
    }
    if let Some(lo) = v.min.filter(|&lo| x < lo) {
        return Some(format!("`{name}` (vr {vr}) = {shown} is below its minimum {}", Number(lo)));
    }
    if let Some(hi) = v.max.filter(|&hi| x > hi) {
        return Some(format!("`{name}` (vr {vr}) = {shown} is above its maximum {}", Number(hi)));
    }
    if let Some(c) = v.choices.filter(|c| c.by_value(x as i32).is_none()) {
        return Some(format!("`{name}` (vr {vr}) = {shown} is not one of its items: {}", c.listing()));
    }
    if v.causality == Causality::Parameter && x != 0.0 && x.abs() < f64::MIN_POSITIVE {
        return Some(format!("`{name}` (vr {vr}) = {x:e} is subnormal: use 0 or a value of at least {:e}", f64::MIN_POSITIVE));
    }
    None
}

/// A Real as a message shows it: plain where that is short, otherwise in
/// exponent form (Rust writes 1e300 with 301 digits).
pub struct Number(pub f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-5..1e15).contains(&a) { write!(f, "{}", self.0) } else { write!(f, "{:e}", self.0) }
    }
}

struct Decoded<M> {
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    last_successful_time: f64,
    dirty: bool,
    values: Values,
    model: M,
}

/// The Reals a model computes, outputs first (their names come first in an
/// audit's message).
fn computed_reals(info: &ModelInfo) -> Box<[Vr]> {
    let real = |c: Causality| info.variables.iter().filter(move |v| v.kind == Kind::Real && v.causality == c).map(|v| v.vr);
    real(Causality::Output).chain(real(Causality::CalculatedParameter)).chain(real(Causality::Local)).collect()
}

/// What [`Instance::audit`] found.
enum Audit {
    /// A Real variable (name, value).
    Variable(&'static str, f64),
    /// The k-th Real of the model's own state, and its value.
    Internal(usize, f64),
}

impl fmt::Display for Audit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Audit::Variable(name, x) => write!(f, "`{name}` = {x} is not a finite number"),
            Audit::Internal(k, x) => write!(f, "the model's internal state overflowed (its Real #{k} = {x})"),
        }
    }
}

/// The Real inputs and their values, for a message (formatted without
/// allocating: the layer's message buffer takes it as it is written).
struct Inputs<'a>(&'static ModelInfo, &'a Values);

impl fmt::Display for Inputs<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut first = true;
        for v in self.0.variables.iter().filter(|v| v.kind == Kind::Real && v.causality == Causality::Input) {
            write!(f, "{}`{}` = {}", if first { "" } else { ", " }, v.name, Number(self.1.real(v.vr)))?;
            first = false;
        }
        if first {
            write!(f, "none")?;
        }
        Ok(())
    }
}
