//! The export macro: the 34 `extern "C"` functions of the FMI 2.0
//! co-simulation API for one model type. It lives in the boundary module
//! because it writes the only unsafe code a model crate contains; the model
//! crates themselves forbid `unsafe_code` (expansions of a macro from
//! another crate are not linted there).

/// Exports the 34 FMI 2.0 co-simulation functions (the 32 that take an
/// instance, and fmi2GetTypesPlatform and fmi2GetVersion) for one model
/// type. The shims only forward to the generic functions of the boundary
/// module; all logic and all checks live there and in the instance.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::boundary as abi;
            use $crate::ffi::*;
            use $crate::state::Call;
            type M = $model;

            /// Frees what the FMU kept for the process (see
            /// `boundary::kept`) when the master unloads the library: an
            /// ELF destructor (macOS: a module terminator). Kept in the
            /// library by the reference from fmi2Instantiate, not by
            /// `#[used]`, which would also pull these exports into every
            /// program that links two FMU crates (the packager).
            #[cfg_attr(target_os = "linux", unsafe(link_section = ".fini_array"))]
            #[cfg_attr(target_os = "macos", unsafe(link_section = "__DATA,__mod_term_func"))]
            static RELEASE_AT_UNLOAD: extern "C" fn() = abi::kept::release_at_unload;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                abi::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                abi::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                ::std::hint::black_box(&RELEASE_AT_UNLOAD);
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::instantiate::<M>(name, ty, guid, res, f, visible, logging) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::EnterInitializationMode) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::ExitInitializationMode) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::Terminate) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::Reset) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_values::<M, fmi2Real>(c, Call::GetReal, vr, n, v, $crate::Instance::get_real) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_values::<M, fmi2Integer>(c, Call::GetInteger, vr, n, v, $crate::Instance::get_integer) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_values::<M, fmi2Boolean>(c, Call::GetBoolean, vr, n, v, $crate::Instance::get_boolean) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_strings::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_values::<M, fmi2Real>(c, Call::SetReal, vr, n, v, $crate::Instance::set_real) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_values::<M, fmi2Integer>(c, Call::SetInteger, vr, n, v, $crate::Instance::set_integer) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_values::<M, fmi2Boolean>(c, Call::SetBoolean, vr, n, v, $crate::Instance::set_boolean) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_strings::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::free_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, s: fmi2FMUstate, size: *mut usize) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                buf: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::serialize_fmu_state::<M>(c, s, buf, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                buf: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::deserialize_fmu_state::<M>(c, buf, size, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _k: *const fmi2ValueReference,
                _nk: usize,
                _dk: *const fmi2Real,
                _du: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_directional_derivative::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::set_real_input_derivatives::<M>(c, vr, n, order, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_real_output_derivatives::<M>(c, vr, n, order, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_prior: fmi2Boolean) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::do_step::<M>(c, t, h, no_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::simple::<M>(c, Call::CancelStep) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Status) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2Status>(c, Call::GetStatus, k, v, abi::no_status) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Real) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2Real>(c, Call::GetRealStatus, k, v, abi::real_status) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Integer) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2Integer>(c, Call::GetIntegerStatus, k, v, abi::no_status) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Boolean) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2Boolean>(c, Call::GetBooleanStatus, k, v, abi::boolean_status) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2String) -> fmi2Status {
                // SAFETY: forwarded unchanged; the callee documents its contract.
                unsafe { abi::get_status::<M, fmi2String>(c, Call::GetStringStatus, k, v, abi::no_status) }
            }
        }
        pub use fmi2_exports::*;
    };
}
