//! A continuous plant as an FMI model, the integrator glue written once.
//!
//! A plant FMU supplies what is its own, through [`ContinuousPlant`]: its
//! physics derived from the parameters, its start state, one integration
//! over a communication step (which solver, which inputs), its outputs,
//! and its checks of parameters and states. [`Continuous`] turns that into
//! an [`fmi2_slave::Model`] and holds everything the plants share:
//!
//! - the integration state (the ODE state, the step proposal carried from
//!   one communication step to the next, the master's tolerance);
//! - the tolerance: the plant's `rtol`, lowered to the master's tolerance
//!   when fmi2SetupExperiment gives one, and `atol` = the state nominals ×
//!   rtol (infinite for the states a configuration holds constant);
//! - the start step of the adaptive solvers, at initialization;
//! - a failed step leaves the state at the start of the step and returns
//!   fmi2Discard, so that the master can retry with a shorter step;
//! - FMU-state snapshots of the integration state, checked on restore;
//! - sensor noise and resolution on the measured outputs ([`sensors`]);
//! - the supply pressure as an input beside the parameter ([`supply`]).
#![forbid(unsafe_code)]

pub mod sensors;
pub mod supply;

use fmi2_slave::{Experiment, Integration, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
use ode::{IntegrationError, Tolerance};
use std::fmt::Debug;
use std::marker::PhantomData;
use std::path::Path;

/// What a plant brings: its ODE with N states, outputs, events and checks.
/// Implemented by a marker type; the FMU exports `Continuous<ThatType, N>`.
pub trait ContinuousPlant<const N: usize>: Send + 'static {
    /// The plant's physics, derived from the parameters at initialization
    /// and after a restore.
    type Physics: Clone + Debug + PartialEq + Send;

    /// The FMU's interface.
    const INFO: &'static ModelInfo;
    /// Scales of the states: the absolute tolerance is these times rtol.
    const NOMINAL: [f64; N];
    /// The first step proposal of an adaptive solver.
    const H_START: f64;
    /// The states' names, for the messages of a rejected snapshot.
    const STATE_NAMES: [&'static str; N];
    /// Appended to the message when the solver gives up (too many steps or
    /// too small a step): what the user can change, with its separator.
    const ADVICE: &'static str;

    /// The plant's relative tolerance parameter.
    fn rtol(v: &Values) -> f64;
    /// The physics from parameters that passed [`ContinuousPlant::validate`].
    fn derive(v: &Values) -> Self::Physics;
    /// Checks the parameters as a whole (see [`Model::validate`]).
    fn validate(v: &Values) -> Result<(), ModelError>;
    /// The state at the start time.
    fn start(physics: &Self::Physics, v: &Values) -> Result<[f64; N], ModelError>;
    /// Refuses a communication step before any work (a fixed-step solver
    /// that would need too many substeps); by default every step is taken.
    fn refuse_step(_v: &Values, _h: f64) -> Result<(), ModelError> {
        Ok(())
    }
    /// Integrates `y` over `h` with the inputs in `v`; an adaptive solver
    /// starts from and updates the step proposal `h_next`.
    fn integrate(
        physics: &Self::Physics,
        v: &Values,
        y: &mut [f64; N],
        h: f64,
        h_next: &mut f64,
        tolerance: &Tolerance<N>,
    ) -> Result<(), IntegrationError>;
    /// Writes every output from the state.
    fn write_outputs(physics: &Self::Physics, y: &[f64; N], v: &mut Values);
    /// The measured outputs that take noise and a resolution when the
    /// plant's `sensor_noise` is on (none by default).
    const SENSORS: Option<sensors::Sensors> = None;
    /// The states this configuration holds constant (an element switched
    /// off): they are left out of the solvers' error norm, so that the
    /// plant steps exactly as it would without them. None by default.
    fn idle(_physics: &Self::Physics) -> [bool; N] {
        [false; N]
    }
    /// Why a state lies outside the domain where the model holds, if it
    /// does: a step that ends there is discarded, a snapshot refused.
    fn outside(_physics: &Self::Physics, _y: &[f64; N]) -> Option<String> {
        None
    }
    /// Why a restored state cannot be integrated, beyond
    /// [`ContinuousPlant::outside`] and finiteness (a pressure that is not
    /// positive): checked on restore only.
    fn check_restored(_physics: &Self::Physics, _y: &[f64; N]) -> Option<String> {
        None
    }
}

/// A [`ContinuousPlant`] as an FMI model (see the crate's documentation).
pub struct Continuous<P: ContinuousPlant<N>, const N: usize> {
    /// The ODE state.
    pub y: [f64; N],
    /// The step proposal of the adaptive solvers, carried between steps.
    pub h: f64,
    physics: Option<P::Physics>,
    tolerance: Tolerance<N>,
    master_tolerance: Option<f64>,
    _plant: PhantomData<fn() -> P>,
}

impl<P: ContinuousPlant<N>, const N: usize> Clone for Continuous<P, N> {
    fn clone(&self) -> Self {
        Continuous {
            y: self.y,
            h: self.h,
            physics: self.physics.clone(),
            tolerance: self.tolerance,
            master_tolerance: self.master_tolerance,
            _plant: PhantomData,
        }
    }
}

impl<P: ContinuousPlant<N>, const N: usize> Debug for Continuous<P, N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Continuous")
            .field("y", &self.y)
            .field("h", &self.h)
            .field("physics", &self.physics)
            .field("tolerance", &self.tolerance)
            .field("master_tolerance", &self.master_tolerance)
            .finish()
    }
}

impl<P: ContinuousPlant<N>, const N: usize> PartialEq for Continuous<P, N> {
    fn eq(&self, o: &Self) -> bool {
        self.y == o.y
            && self.h == o.h
            && self.physics == o.physics
            && self.tolerance == o.tolerance
            && self.master_tolerance == o.master_tolerance
    }
}

impl<P: ContinuousPlant<N>, const N: usize> Default for Continuous<P, N> {
    fn default() -> Self {
        Continuous {
            y: [0.0; N],
            h: P::H_START,
            physics: None,
            tolerance: Tolerance { rtol: 1e-8, atol: P::NOMINAL },
            master_tolerance: None,
            _plant: PhantomData,
        }
    }
}

impl<P: ContinuousPlant<N>, const N: usize> Continuous<P, N> {
    /// The physics, once derived (after initialization or a restore).
    pub fn physics(&self) -> Option<&P::Physics> {
        self.physics.as_ref()
    }

    /// The tolerance the solvers use.
    pub fn tolerance(&self) -> &Tolerance<N> {
        &self.tolerance
    }

    fn derive(&mut self, v: &Values) {
        self.physics = Some(P::derive(v));
        let rtol = self.master_tolerance.map_or(P::rtol(v), |t| t.min(P::rtol(v)));
        let mut atol = P::NOMINAL;
        let idle = P::idle(self.physics.as_ref().expect("derived above"));
        for (a, idle) in atol.iter_mut().zip(idle) {
            *a = if idle { f64::INFINITY } else { *a * rtol };
        }
        self.tolerance = Tolerance { rtol, atol };
    }

    fn start(&mut self, v: &mut Values, t: f64) -> Result<(), ModelError> {
        self.derive(v);
        let physics = self.physics.as_ref().expect("derived above");
        self.y = P::start(physics, v)?;
        self.h = P::H_START;
        Self::outputs(physics, &self.y, v, t);
        Ok(())
    }

    /// The outputs of state `y` at communication point `t`, measured.
    fn outputs(physics: &P::Physics, y: &[f64; N], v: &mut Values, t: f64) {
        P::write_outputs(physics, y, v);
        if let Some(s) = &P::SENSORS {
            s.measure(v, t);
        }
    }
}

impl<P: ContinuousPlant<N>, const N: usize> Model for Continuous<P, N> {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(P::INFO)
    }

    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
        Self::default()
    }

    fn validate(&self, v: &Values) -> Result<(), ModelError> {
        P::validate(v)
    }

    fn update_initial(&mut self, v: &mut Values, time: f64) {
        // Called only with parameters that passed `validate`, which checks
        // that a start state exists.
        let _ = self.start(v, time);
    }

    fn initialize(&mut self, v: &mut Values, experiment: &Experiment) -> Result<(), ModelError> {
        self.master_tolerance = experiment.tolerance;
        self.start(v, experiment.start_time)
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let Some(physics) = &self.physics else {
            return Err(ModelError::Error("plant stepped before initialization".into()));
        };
        P::refuse_step(v, h)?;
        let (mut y, mut h_next) = (self.y, self.h);
        // On any failure the state stays at the start of the step, so the
        // master can retry.
        match P::integrate(physics, v, &mut y, h, &mut h_next, &self.tolerance) {
            Ok(()) => {
                if let Some(why) = P::outside(physics, &y) {
                    return Err(ModelError::Discard(why));
                }
                self.y = y;
                self.h = h_next;
                Self::outputs(physics, &self.y, v, t + h);
                Ok(())
            }
            Err(e @ (IntegrationError::TooManySteps { .. } | IntegrationError::StepTooSmall { .. })) => {
                Err(ModelError::Discard(format!("{e}{}", P::ADVICE)))
            }
            Err(e) => Err(ModelError::Discard(format!("{e}"))),
        }
    }

    fn save(&self, w: &mut StateWriter<'_>) {
        Integration { y: self.y, h: self.h, master_tolerance: self.master_tolerance }.save(w);
    }

    fn restore(&mut self, r: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        let i = Integration::read(r, &P::STATE_NAMES, restored.initialized)?;
        (self.y, self.h, self.master_tolerance) = (i.y, i.h, i.master_tolerance);
        if !restored.initialized {
            return Ok(()); // initialization sets all of it again
        }
        self.derive(v);
        let physics = self.physics.as_ref().expect("derived above");
        match P::outside(physics, &self.y).or_else(|| P::check_restored(physics, &self.y)) {
            Some(why) => Err(SnapshotError::Rejected(why)),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests;
