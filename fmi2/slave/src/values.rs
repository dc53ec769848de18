//! The current values of an instance's variables, indexed by value reference.
//! Allocated once when the instance is created; reading and writing never
//! allocates.

use crate::variables::{Kind, Variable};
use std::ffi::{CStr, CString};

/// Value reference (the index of the variable in the model's declaration).
pub type Vr = u32;

#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    real: Box<[f64]>,
    integer: Box<[i32]>,
    boolean: Box<[bool]>,
    /// String values as C strings, so that fmi2GetString can hand out
    /// pointers to them (valid until the value changes). Setting a String
    /// allocates; only fixed String parameters exist, set before stepping.
    string: Box<[CString]>,
    /// Input derivatives of order 1 and 2 set by fmi2SetRealInputDerivatives,
    /// valid for the next communication step only.
    input_derivative: [Box<[f64]>; 2],
    /// Whether any input derivative is non-zero, so that clearing them after
    /// a step costs nothing when the master never sets them.
    derivatives_set: bool,
}

impl Values {
    /// All variables at their start values (zero where there is none).
    pub fn at_start(vars: &[Variable]) -> Values {
        let n = vars.len();
        let mut v = Values {
            real: vec![0.0; n].into_boxed_slice(),
            integer: vec![0; n].into_boxed_slice(),
            boolean: vec![false; n].into_boxed_slice(),
            string: vec![CString::default(); n].into_boxed_slice(),
            input_derivative: [vec![0.0; n].into_boxed_slice(), vec![0.0; n].into_boxed_slice()],
            derivatives_set: true,
        };
        v.reset_to_start(vars);
        v
    }

    /// Back to the start values, in place.
    pub fn reset_to_start(&mut self, vars: &[Variable]) {
        for var in vars {
            let i = var.vr as usize;
            let s = var.start.unwrap_or(0.0);
            match var.kind {
                Kind::Real => self.real[i] = s,
                Kind::Integer => self.integer[i] = s as i32,
                Kind::Boolean => self.boolean[i] = s != 0.0,
                Kind::String => self.string[i] = CString::new(var.start_text.unwrap_or("")).unwrap_or_default(),
            }
        }
        self.clear_input_derivatives();
    }

    pub fn real(&self, vr: Vr) -> f64 {
        self.real[vr as usize]
    }
    pub fn set_real(&mut self, vr: Vr, v: f64) {
        self.real[vr as usize] = v;
    }
    pub fn integer(&self, vr: Vr) -> i32 {
        self.integer[vr as usize]
    }
    pub fn set_integer(&mut self, vr: Vr, v: i32) {
        self.integer[vr as usize] = v;
    }
    pub fn boolean(&self, vr: Vr) -> bool {
        self.boolean[vr as usize]
    }
    pub fn set_boolean(&mut self, vr: Vr, v: bool) {
        self.boolean[vr as usize] = v;
    }
    /// The value of a Real, Integer or Boolean variable as a number (0/1
    /// for Booleans, NaN for Strings).
    /// Sets `var` from a number as a parameter set gives it (Integers and
    /// Booleans from integral values); a String is left alone.
    pub fn set_number(&mut self, var: &Variable, x: f64) {
        match var.kind {
            Kind::Real => self.set_real(var.vr, x),
            Kind::Integer => self.set_integer(var.vr, x as i32),
            Kind::Boolean => self.set_boolean(var.vr, x != 0.0),
            Kind::String => {}
        }
    }

    pub fn number(&self, var: &Variable) -> f64 {
        match var.kind {
            Kind::Real => self.real(var.vr),
            Kind::Integer => f64::from(self.integer(var.vr)),
            Kind::Boolean => f64::from(u8::from(self.boolean(var.vr))),
            Kind::String => f64::NAN,
        }
    }
    /// A String value (UTF-8: the layer accepts only UTF-8 strings).
    pub fn string(&self, vr: Vr) -> &str {
        self.string[vr as usize].to_str().unwrap_or("")
    }
    pub(crate) fn c_string(&self, vr: Vr) -> &CStr {
        &self.string[vr as usize]
    }
    pub fn set_string(&mut self, vr: Vr, v: &str) {
        // Interior NULs cannot come through the C API; a model's own value
        // with one is cut there.
        let bytes = v.split('\0').next().unwrap_or("");
        self.string[vr as usize] = CString::new(bytes).unwrap_or_default();
    }

    /// The input derivative of `order` (1 or 2) given by the master for the
    /// current communication step; 0 if it gave none.
    pub fn input_derivative(&self, vr: Vr, order: usize) -> f64 {
        self.input_derivative[order - 1][vr as usize]
    }
    pub(crate) fn set_input_derivative(&mut self, vr: Vr, order: usize, v: f64) {
        self.input_derivative[order - 1][vr as usize] = v;
        self.derivatives_set = true;
    }
    /// Whether the master gave input derivatives for this communication
    /// step (zero ones count as none).
    pub fn has_input_derivatives(&self) -> bool {
        self.derivatives_set && self.input_derivative.iter().any(|d| d.iter().any(|&x| x != 0.0))
    }
    /// Value of a Real input extrapolated from the communication point by
    /// `dt` with the derivatives the master gave (canInterpolateInputs).
    pub fn real_extrapolated(&self, vr: Vr, dt: f64) -> f64 {
        let i = vr as usize;
        if !self.derivatives_set {
            return self.real[i];
        }
        self.real[i] + self.input_derivative[0][i] * dt + 0.5 * self.input_derivative[1][i] * dt * dt
    }
    pub(crate) fn clear_input_derivatives(&mut self) {
        if self.derivatives_set {
            for d in &mut self.input_derivative {
                d.fill(0.0);
            }
            self.derivatives_set = false;
        }
    }

    pub(crate) fn reals(&self) -> &[f64] {
        &self.real
    }
    pub(crate) fn reals_mut(&mut self) -> &mut [f64] {
        &mut self.real
    }
    pub(crate) fn integers(&self) -> &[i32] {
        &self.integer
    }
    pub(crate) fn integers_mut(&mut self) -> &mut [i32] {
        &mut self.integer
    }
    pub(crate) fn booleans(&self) -> &[bool] {
        &self.boolean
    }
    pub(crate) fn booleans_mut(&mut self) -> &mut [bool] {
        &mut self.boolean
    }
    pub(crate) fn strings(&self) -> &[CString] {
        &self.string
    }
    pub(crate) fn strings_mut(&mut self) -> &mut [CString] {
        &mut self.string
    }
    pub(crate) fn input_derivatives(&self) -> &[Box<[f64]>; 2] {
        &self.input_derivative
    }
    pub(crate) fn input_derivatives_mut(&mut self) -> &mut [Box<[f64]>; 2] {
        self.derivatives_set = true;
        &mut self.input_derivative
    }
}
