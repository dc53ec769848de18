//! The trait a model implements to become an FMU. The model sees values and
//! time; it never sees C pointers, the state machine or the master.

use crate::snapshot::{SnapshotError, StateReader, StateWriter};
use crate::units::Unit;
use crate::values::Values;
use crate::variables::Variable;
use std::path::Path;

/// The description of a model, from which modelDescription.xml and the GUID
/// are generated.
#[derive(Debug)]
pub struct ModelInfo {
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    /// The fmiModelDescription attributes `copyright` and `license` (empty:
    /// not written).
    pub copyright: &'static str,
    pub license: &'static str,
    pub variables: &'static [Variable],
    /// Every unit the variables use, with its display units. The layer
    /// writes those that are used, in the order of first use.
    pub units: &'static [Unit],
    /// DefaultExperiment: start, stop, communication step.
    pub default_start_time: f64,
    pub default_stop_time: f64,
    pub default_step_size: f64,
    /// Whether the model uses the input derivatives of
    /// fmi2SetRealInputDerivatives (capability canInterpolateInputs).
    pub can_interpolate_inputs: bool,
    /// Whether outputs react to inputs set at the same communication point
    /// (direct feedthrough). Written as the `dependencies` of the Outputs in
    /// ModelStructure.
    pub outputs_depend_on_inputs: bool,
}

impl ModelInfo {
    /// An interface with the project's defaults: a co-simulation from 0 to
    /// 10 s at 1 ms, no input interpolation, no direct feedthrough; author,
    /// copyright and license from the workspace's Cargo metadata (the
    /// packager ships the licence texts in documentation/licenses/). A
    /// model sets what differs with struct update syntax:
    /// `ModelInfo { default_stop_time: 20.0, ..ModelInfo::new(..) }`.
    pub const fn new(
        model_identifier: &'static str,
        description: &'static str,
        variables: &'static [Variable],
        units: &'static [Unit],
    ) -> ModelInfo {
        ModelInfo {
            model_identifier,
            description,
            author: env!("CARGO_PKG_AUTHORS"),
            copyright: concat!("Copyright (c) 2026 the ", env!("CARGO_PKG_AUTHORS"), " authors"),
            license: concat!(env!("CARGO_PKG_LICENSE"), " (the texts: documentation/licenses/ of this FMU)"),
            variables,
            units,
            default_start_time: 0.0,
            default_stop_time: 10.0,
            default_step_size: 1e-3,
            can_interpolate_inputs: false,
            outputs_depend_on_inputs: false,
        }
    }

    /// The variable named `name`.
    pub fn variable(&self, name: &str) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Reads variables by name from `values`, for physics crates that take
    /// their parameters by the names of the interface. An unknown name is
    /// an error that names it.
    pub fn lookup<'a>(&'static self, values: &'a Values) -> impl Fn(&str) -> Result<f64, String> + 'a {
        move |name| {
            self.variable(name).map(|v| values.number(v)).ok_or_else(|| format!("{} has no variable `{name}`", self.model_identifier))
        }
    }
}

/// Why a model call failed. The message names the variable, its value and
/// the violated limit where there is one.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// The step could not be completed; the master may retry with a smaller
    /// step or restore a saved state (fmi2Discard, state stepFailed).
    Discard(String),
    /// Invalid parameters or another unrecoverable condition (fmi2Error).
    Error(String),
    /// The call did its work but the master should know something
    /// (fmi2Warning), for example a value held because a measurement was
    /// missing.
    Warning(String),
}

impl ModelError {
    /// Standard message for a parameter outside its physical range.
    pub fn parameter(name: &str, value: f64, limit: &str) -> ModelError {
        ModelError::Error(format!("parameter `{name}` = {value} is invalid: {limit}"))
    }
}

impl From<parameters::Violation> for ModelError {
    fn from(e: parameters::Violation) -> ModelError {
        ModelError::parameter(e.name, e.value, &e.limit)
    }
}

/// What a model is told about a state being restored.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Restored {
    /// The instance time of the state.
    pub time: f64,
    /// Whether the state was saved after a successful initialization
    /// (stepComplete, stepFailed, stepCanceled or terminated).
    pub initialized: bool,
}

/// What the master said in fmi2SetupExperiment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Relative tolerance, if the master defined one.
    pub tolerance: Option<f64>,
}

/// A named set of parameter values that masters can apply as a whole (the
/// packager writes each as an SSP parameter file, .ssv).
#[derive(Debug)]
pub struct ParameterSet {
    pub name: &'static str,
    /// What the name means, in a phrase that names the paper (no full stop): every
    /// page, report and model description that names the set explains it
    /// with this. The .ssv's description is the gloss, then `description`.
    pub gloss: &'static str,
    pub description: &'static str,
    /// The physical parameters of the set, from their declaration
    /// (`parameters::Declared::values` of the set's constant), or
    /// `Vec::new` for none.
    pub physics: fn() -> Vec<(&'static str, f64)>,
    /// The FMU's own parameters the set gives (an integrator, say).
    pub more: &'static [(&'static str, f64)],
}

impl ParameterSet {
    /// The set's description as its .ssv carries it: the gloss, then the
    /// details ("the calibrated set ... . Calibrated nominal set ...").
    pub fn explained(&self) -> String {
        format!("{}. {}", self.gloss, self.description)
    }

    /// (variable name, value) of every parameter of the set; Integer
    /// parameters take integral values.
    pub fn values(&self) -> Vec<(&'static str, f64)> {
        let mut v = (self.physics)();
        v.extend_from_slice(self.more);
        v
    }
}

pub trait Model: Sized + Send + 'static {
    /// The interface, looked up when an instance is created. A model with a
    /// fixed interface returns its constant and ignores `resources`; a model
    /// whose interface comes with the FMU (the bench proxy) reads it from
    /// the FMU's folder, next to its `resources`.
    fn info(resources: Option<&Path>) -> Result<&'static ModelInfo, String>;

    /// A fresh model, as after fmi2Instantiate or fmi2Reset; `resources` is
    /// the FMU's resource folder, if the master gave one.
    fn new(info: &'static ModelInfo, resources: Option<&Path>) -> Self;

    /// Checks the parameter values as a whole (relations between parameters,
    /// physical feasibility). Called when initialization ends, after
    /// tunable parameters change, when a state is restored, and before
    /// anything is computed from the parameters in initialization mode; a
    /// failure rejects the change.
    fn validate(&self, values: &Values) -> Result<(), ModelError>;

    /// Called after tunable parameters changed between steps (and passed
    /// `validate`), so that a model can refresh what it derives from them.
    fn parameters_changed(&mut self, _values: &Values) {}

    /// Updates calculated values during initialization mode so that the
    /// master can read consistent outputs before initialization ends.
    /// Called only with parameters that passed `validate`.
    fn update_initial(&mut self, values: &mut Values, time: f64);

    /// fmi2ExitInitializationMode: set internal states from parameters and
    /// inputs and compute the outputs at the start time.
    fn initialize(&mut self, values: &mut Values, experiment: &Experiment) -> Result<(), ModelError>;

    /// Advance from `time` to `time + h`; update the outputs. The layer has
    /// checked the communication point and `h > 0`. Must not allocate.
    fn do_step(&mut self, values: &mut Values, time: f64, h: f64) -> Result<(), ModelError>;

    /// Writes the internal state (everything not in `Values`) for FMU-state
    /// snapshots.
    fn save(&self, w: &mut StateWriter<'_>);

    /// Writes, into a writer that only checks, the part of the internal
    /// state that a step can make NaN or infinite: the layer runs it after
    /// initialization and every step. By default everything `save` writes;
    /// a model whose state also holds values that were checked when they
    /// came in (a history of inputs) may leave those out, so that the audit
    /// costs the same however long the history.
    fn audit(&self, w: &mut StateWriter<'_>) {
        self.save(w);
    }
    /// Restores what `save` wrote. `values` are the restored variable
    /// values (checked by the layer as strictly as a set: parameters and
    /// inputs in range, and when `restored.initialized` also every value
    /// finite and the model's `validate`). When initialized, a model checks
    /// its own fields as strictly (finite, consistent with `restored.time`),
    /// refusing with [`SnapshotError::Rejected`] naming the first bad one,
    /// and rebuilds what it derives from its parameters. Otherwise the
    /// state was saved before initialization or in the error state: the
    /// fields are read but not used (initialization sets them again), and
    /// must not be judged, since restoring must give back what was saved.
    fn restore(&mut self, r: &mut StateReader<'_>, values: &Values, restored: Restored) -> Result<(), SnapshotError>;
}
