//! Compile-time proof that the exported FMI functions have exactly the C
//! signatures that `fmi-sys` generates with bindgen from the official FMI 2.0
//! headers (fmi2FunctionTypes.h). If a C type of `fmi2-schema` or a shim of
//! the export macro drifted, this crate would not compile.
//!
//! Every FMU of the project exports itself with the same macro, whose
//! signatures do not depend on the model; so the check exports a minimal
//! model here and checks its 34 functions, which are every FMU's.
#![forbid(unsafe_code)]
#![allow(non_snake_case)]

use fmi_sys::fmi2 as std_abi;

macro_rules! same_signature {
    ($fmu:ident: $($f:ident => $ty:ident),* $(,)?) => {
        $(
            #[allow(dead_code)]
            const _: std_abi::$ty = Some($fmu::$f);
        )*
    };
}

/// Also the plain types must agree, since the shims are written with them.
const _: () = {
    let _: fn(fmi2_slave::ffi::fmi2Status) -> std_abi::fmi2Status = |s| s;
    let _: fn(fmi2_slave::ffi::fmi2Type) -> std_abi::fmi2Type = |s| s;
    let _: fn(fmi2_slave::ffi::fmi2StatusKind) -> std_abi::fmi2StatusKind = |s| s;
    let _: fn(fmi2_slave::ffi::fmi2Byte) -> std_abi::fmi2Byte = |s| s;
    let _: fn(fmi2_slave::ffi::fmi2Boolean) -> std_abi::fmi2Boolean = |s| s;
    let _: fn(fmi2_slave::ffi::fmi2ValueReference) -> std_abi::fmi2ValueReference = |s| s;
    let _: fn(fmi2_slave::ffi::fmi2CallbackLogger) -> std_abi::fmi2CallbackLogger = |s| s;
};

/// The status constants are the standard's.
pub const STATUS_CODES_MATCH: bool = fmi2_slave::ffi::fmi2OK == std_abi::fmi2Status_fmi2OK
    && fmi2_slave::ffi::fmi2Warning == std_abi::fmi2Status_fmi2Warning
    && fmi2_slave::ffi::fmi2Discard == std_abi::fmi2Status_fmi2Discard
    && fmi2_slave::ffi::fmi2Error == std_abi::fmi2Status_fmi2Error
    && fmi2_slave::ffi::fmi2Fatal == std_abi::fmi2Status_fmi2Fatal
    && fmi2_slave::ffi::fmi2Pending == std_abi::fmi2Status_fmi2Pending
    && fmi2_slave::ffi::fmi2CoSimulation == std_abi::fmi2Type_fmi2CoSimulation
    && fmi2_slave::ffi::fmi2LastSuccessfulTime == std_abi::fmi2StatusKind_fmi2LastSuccessfulTime
    && fmi2_slave::ffi::fmi2Terminated == std_abi::fmi2StatusKind_fmi2Terminated;
const _: () = assert!(STATUS_CODES_MATCH);

/// The callback struct has the standard's layout.
const _: () = {
    assert!(size_of::<fmi2_slave::ffi::fmi2CallbackFunctions>() == size_of::<std_abi::fmi2CallbackFunctions>());
    assert!(align_of::<fmi2_slave::ffi::fmi2CallbackFunctions>() == align_of::<std_abi::fmi2CallbackFunctions>());
    assert!(
        std::mem::offset_of!(fmi2_slave::ffi::fmi2CallbackFunctions, componentEnvironment)
            == std::mem::offset_of!(std_abi::fmi2CallbackFunctions, componentEnvironment)
    );
};

/// Every field of the callback struct sits where the standard header puts it.
const _: () = {
    use fmi2_slave::ffi::fmi2CallbackFunctions as Ours;
    use std::mem::offset_of;
    use std_abi::fmi2CallbackFunctions as Theirs;
    assert!(offset_of!(Ours, logger) == offset_of!(Theirs, logger));
    assert!(offset_of!(Ours, allocateMemory) == offset_of!(Theirs, allocateMemory));
    assert!(offset_of!(Ours, freeMemory) == offset_of!(Theirs, freeMemory));
    assert!(offset_of!(Ours, stepFinished) == offset_of!(Theirs, stepFinished));
};

/// All 34 functions of one FMU crate. fmi2Instantiate takes the callback
/// struct, a distinct (layout-identical, checked above) Rust type in each
/// crate; every other parameter type of it is taken from fmi-sys.
macro_rules! check_fmu {
    ($fmu:ident) => {
        #[allow(dead_code)]
        const _: unsafe extern "C" fn(
            std_abi::fmi2String,
            std_abi::fmi2Type,
            std_abi::fmi2String,
            std_abi::fmi2String,
            *const fmi2_slave::ffi::fmi2CallbackFunctions,
            std_abi::fmi2Boolean,
            std_abi::fmi2Boolean,
        ) -> std_abi::fmi2Component = $fmu::fmi2Instantiate;
        same_signature!($fmu:
            fmi2GetTypesPlatform => fmi2GetTypesPlatformTYPE,
            fmi2GetVersion => fmi2GetVersionTYPE,
            fmi2SetDebugLogging => fmi2SetDebugLoggingTYPE,
            fmi2FreeInstance => fmi2FreeInstanceTYPE,
            fmi2SetupExperiment => fmi2SetupExperimentTYPE,
            fmi2EnterInitializationMode => fmi2EnterInitializationModeTYPE,
            fmi2ExitInitializationMode => fmi2ExitInitializationModeTYPE,
            fmi2Terminate => fmi2TerminateTYPE,
            fmi2Reset => fmi2ResetTYPE,
            fmi2GetReal => fmi2GetRealTYPE,
            fmi2GetInteger => fmi2GetIntegerTYPE,
            fmi2GetBoolean => fmi2GetBooleanTYPE,
            fmi2GetString => fmi2GetStringTYPE,
            fmi2SetReal => fmi2SetRealTYPE,
            fmi2SetInteger => fmi2SetIntegerTYPE,
            fmi2SetBoolean => fmi2SetBooleanTYPE,
            fmi2SetString => fmi2SetStringTYPE,
            fmi2GetFMUstate => fmi2GetFMUstateTYPE,
            fmi2SetFMUstate => fmi2SetFMUstateTYPE,
            fmi2FreeFMUstate => fmi2FreeFMUstateTYPE,
            fmi2SerializedFMUstateSize => fmi2SerializedFMUstateSizeTYPE,
            fmi2SerializeFMUstate => fmi2SerializeFMUstateTYPE,
            fmi2DeSerializeFMUstate => fmi2DeSerializeFMUstateTYPE,
            fmi2GetDirectionalDerivative => fmi2GetDirectionalDerivativeTYPE,
            fmi2SetRealInputDerivatives => fmi2SetRealInputDerivativesTYPE,
            fmi2GetRealOutputDerivatives => fmi2GetRealOutputDerivativesTYPE,
            fmi2DoStep => fmi2DoStepTYPE,
            fmi2CancelStep => fmi2CancelStepTYPE,
            fmi2GetStatus => fmi2GetStatusTYPE,
            fmi2GetRealStatus => fmi2GetRealStatusTYPE,
            fmi2GetIntegerStatus => fmi2GetIntegerStatusTYPE,
            fmi2GetBooleanStatus => fmi2GetBooleanStatusTYPE,
            fmi2GetStringStatus => fmi2GetStringStatusTYPE,
        );
    };
}

/// The smallest model: no variables, nothing to compute.
mod probe {
    use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
    use std::path::Path;

    static INFO: ModelInfo =
        ModelInfo { default_stop_time: 1.0, ..ModelInfo::new("Probe", "the export macro's output, for the signature check", &[], &[]) };

    pub struct Probe;

    impl Model for Probe {
        fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
            Ok(&INFO)
        }
        fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
            Probe
        }
        fn validate(&self, _: &Values) -> Result<(), ModelError> {
            Ok(())
        }
        fn update_initial(&mut self, _: &mut Values, _: f64) {}
        fn initialize(&mut self, _: &mut Values, _: &Experiment) -> Result<(), ModelError> {
            Ok(())
        }
        fn do_step(&mut self, _: &mut Values, _: f64, _: f64) -> Result<(), ModelError> {
            Ok(())
        }
        fn save(&self, _: &mut StateWriter<'_>) {}
        fn restore(&mut self, _: &mut StateReader<'_>, _: &Values, _: Restored) -> Result<(), SnapshotError> {
            Ok(())
        }
    }

    fmi2_slave::export_fmu!(Probe);
}

check_fmu!(probe);

#[cfg(test)]
mod tests {
    /// The proof is the compilation; this test also calls two of the
    /// exported functions: they hand out the standard's strings.
    #[test]
    fn the_exported_functions_answer_through_the_standard_types() {
        let version: fmi_sys::fmi2::fmi2GetVersionTYPE = Some(super::probe::fmi2GetVersion);
        let platform: fmi_sys::fmi2::fmi2GetTypesPlatformTYPE = Some(super::probe::fmi2GetTypesPlatform);
        assert!(version.is_some() && platform.is_some());
        assert_eq!(super::probe::fmi2GetVersion(), fmi2_slave::ffi::VERSION.as_ptr());
        assert_eq!(super::probe::fmi2GetTypesPlatform(), fmi2_slave::ffi::TYPES_PLATFORM.as_ptr());
        assert_eq!(fmi2_slave::ffi::VERSION, c"2.0");
        assert_eq!(fmi2_slave::ffi::TYPES_PLATFORM, c"default");
    }
}
