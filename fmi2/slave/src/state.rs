//! The co-simulation state machine of FMI 2.0 (specification §4.2.4), as one
//! table: for each API function, the set of states in which it may be called.
//!
//! `StepInProgress` exists in the standard only for asynchronous slaves; this
//! layer never runs asynchronously (canRunAsynchronuously = false), so the
//! state is listed for completeness and is never entered.

use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 3,
    StepInProgress = 4,
    StepFailed = 5,
    StepCanceled = 6,
    Terminated = 7,
    Error = 8,
    Fatal = 9,
}

impl State {
    const fn bit(self) -> u16 {
        1 << (self as u8)
    }

    pub fn from_u8(v: u8) -> Option<State> {
        use State::*;
        [Instantiated, InitializationMode, StepComplete, StepInProgress, StepFailed, StepCanceled, Terminated, Error, Fatal]
            .into_iter()
            .find(|s| *s as u8 == v)
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        };
        f.write_str(name)
    }
}

/// A set of states, as a bit mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct States(u16);

impl States {
    pub const fn of(states: &[State]) -> States {
        let mut mask = 0;
        let mut i = 0;
        while i < states.len() {
            mask |= states[i].bit();
            i += 1;
        }
        States(mask)
    }

    pub const fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }
}

/// Every FMI 2.0 co-simulation function that takes an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use State::*;

const ANY_LIVE: States = States::of(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
const READABLE: States = States::of(&[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
const STATUS: States = States::of(&[StepComplete, StepInProgress, StepFailed, Terminated]);

impl Call {
    /// The states in which the standard allows this call.
    pub const fn allowed(self) -> States {
        match self {
            Call::SetDebugLogging => {
                States::of(&[Instantiated, InitializationMode, StepComplete, StepInProgress, StepFailed, StepCanceled, Terminated, Error])
            }
            // FreeInstance is also accepted after fmi2Fatal: the standard lets
            // nothing else run, but refusing to free would leak the instance.
            Call::FreeInstance => {
                States::of(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error, Fatal])
            }
            Call::SetupExperiment | Call::EnterInitializationMode => States::of(&[Instantiated]),
            Call::ExitInitializationMode => States::of(&[InitializationMode]),
            Call::Terminate => States::of(&[StepComplete, StepFailed]),
            Call::Reset
            | Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => ANY_LIVE,
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => READABLE,
            Call::GetDirectionalDerivative => READABLE,
            Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => {
                States::of(&[Instantiated, InitializationMode, StepComplete])
            }
            Call::SetRealInputDerivatives => States::of(&[Instantiated, InitializationMode, StepComplete]),
            Call::GetRealOutputDerivatives => States::of(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
            Call::DoStep => States::of(&[StepComplete]),
            Call::CancelStep => States::of(&[StepInProgress]),
            Call::GetStatus | Call::GetRealStatus | Call::GetIntegerStatus | Call::GetBooleanStatus | Call::GetStringStatus => STATUS,
        }
    }

    /// The C name of the function, for log messages.
    pub const fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_when_step_complete() {
        for s in [Instantiated, InitializationMode, StepFailed, StepCanceled, Terminated, Error, Fatal] {
            assert!(!Call::DoStep.allowed().contains(s), "{s}");
        }
        assert!(Call::DoStep.allowed().contains(StepComplete));
    }

    #[test]
    fn after_fatal_only_free() {
        assert!(Call::FreeInstance.allowed().contains(Fatal));
        for c in [Call::Reset, Call::GetReal, Call::SetFMUstate, Call::SetDebugLogging] {
            assert!(!c.allowed().contains(Fatal), "{c:?}");
        }
    }

    #[test]
    fn error_state_allows_recovery_and_reads() {
        for c in [Call::Reset, Call::SetFMUstate, Call::GetReal, Call::FreeInstance] {
            assert!(c.allowed().contains(Error), "{c:?}");
        }
        for c in [Call::DoStep, Call::SetReal, Call::Terminate] {
            assert!(!c.allowed().contains(Error), "{c:?}");
        }
    }

    #[test]
    fn state_codes_round_trip() {
        for v in 1..=9 {
            assert_eq!(State::from_u8(v).unwrap() as u8, v);
        }
        assert!(State::from_u8(0).is_none());
        assert!(State::from_u8(10).is_none());
    }
}
