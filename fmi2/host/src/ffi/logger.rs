//! A master's side of logging: the logger callback that collects every
//! message an FMU logs, formatted with its arguments, for masters and tests
//! that load FMUs. The callback itself is C (c/logger.c: a variadic
//! function formats with vsnprintf) and calls [`fmi2_host_record`].

use fmi2_schema::c_api::*;
use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::Mutex;

/// One logged message.
#[derive(Clone, Debug, PartialEq)]
pub struct LogRecord {
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

pub type CollectedLog = Mutex<Vec<LogRecord>>;

unsafe extern "C" {
    /// c/logger.c: formats the message and calls `fmi2_host_record`. The
    /// signature is fmi2CallbackLogger's (the C file spells the status, a C
    /// enum, as an int).
    fn fmi2_host_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// Called by the C logger with the formatted message.
///
/// # Safety
/// `env` is the `CollectedLog` of `collecting_callbacks`, alive; the strings
/// are NULL or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2_host_record(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: see the function's contract.
    unsafe {
        let text = |p: *const c_char| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
        if env.is_null() {
            return;
        }
        if let Ok(mut log) = (*(env as *const CollectedLog)).lock() {
            log.push(LogRecord { status: status as fmi2Status, category: text(category), message: text(message) });
        }
    }
}

/// Callbacks whose logger appends to `log`, which must outlive the instance.
pub fn collecting_callbacks(log: &CollectedLog) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(fmi2_host_logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const CollectedLog as *mut _,
    }
}
