//! The interface of ReferenceSignals: four channels, each with its value
//! and two derivatives as outputs and the parameters of its signal. A
//! system's declaration says which channel drives which input; the
//! packager writes the channel parameters of each experiment as .ssv files.

use fmi2_slave::{Declaration, Unit, Variable, Vr, si};

pub const CHANNELS: usize = 4;
/// Variables per channel.
pub const PER_CHANNEL: usize = 13;

/// Offsets of a channel's variables in its block of [`PER_CHANNEL`].
pub const Y: u32 = 0;
pub const Y_DER: u32 = 1;
pub const Y_DER2: u32 = 2;
pub const KIND: u32 = 3;
pub const OFFSET: u32 = 4;
pub const AMPLITUDE: u32 = 5;
pub const T0: u32 = 6;
pub const TAU: u32 = 7;
pub const FREQUENCY: u32 = 8;
pub const PHASE: u32 = 9;
pub const F1: u32 = 10;
pub const DURATION: u32 = 11;
pub const TABLE: u32 = 12;

/// The value reference of variable `offset` of channel `k` (0-based).
pub const fn vr(k: usize, offset: u32) -> Vr {
    (k * PER_CHANNEL) as u32 + offset
}

/// The names of channel k's variables, in the order of the offsets above.
/// The parameter names without the channel number (`kind`, `offset`, ...)
/// are those of `signals::Shape::channel_parameters`.
const NAMES: [[&str; PER_CHANNEL]; CHANNELS] = [
    ["y1", "y1_der", "y1_der2", "kind1", "offset1", "amplitude1", "t0_1", "tau1", "frequency1", "phase1", "f1_1", "duration1", "table1"],
    ["y2", "y2_der", "y2_der2", "kind2", "offset2", "amplitude2", "t0_2", "tau2", "frequency2", "phase2", "f1_2", "duration2", "table2"],
    ["y3", "y3_der", "y3_der2", "kind3", "offset3", "amplitude3", "t0_3", "tau3", "frequency3", "phase3", "f1_3", "duration3", "table3"],
    ["y4", "y4_der", "y4_der2", "kind4", "offset4", "amplitude4", "t0_4", "tau4", "frequency4", "phase4", "f1_4", "duration4", "table4"],
];

/// The parameter name of `offset` without the channel number.
pub const fn base_name(offset: u32) -> &'static str {
    match offset {
        KIND => "kind",
        OFFSET => "offset",
        AMPLITUDE => "amplitude",
        T0 => "t0",
        TAU => "tau",
        FREQUENCY => "frequency",
        PHASE => "phase",
        F1 => "f1",
        DURATION => "duration",
        _ => "table",
    }
}

/// Channel parameters take the unit of the input they drive, which this
/// FMU does not know: values are dimensionless here, SI where the
/// connected input has a unit.
const fn real(k: usize, o: u32) -> Variable {
    Variable::real(vr(k, o), NAMES[k][o as usize])
}

const fn channel(k: usize) -> [Variable; PER_CHANNEL] {
    let n = NAMES[k];
    [
        real(k, Y).output().describe("Value of the channel's signal (SI, in the unit of the input it drives)"),
        real(k, Y_DER).output().describe("First time derivative of the channel's signal, per second"),
        real(k, Y_DER2).output().describe("Second time derivative of the channel's signal, per second squared"),
        Variable::enumeration(vr(k, KIND), n[KIND as usize], &signals::shape::KINDS).parameter(0.0).describe(
            "Signal kind: 0 constant (offset), 1 step, 2 smooth step (Eq. 9 of Meller 2018), 3 ramp, 4 sine, 5 chirp, \
                 6 table (CSV file); steps and ramps start at offset and rise by amplitude",
        ),
        // The bounds keep every value and both derivatives of every kind
        // finite (e.g. amplitude (2 pi f)^2 of a sine) with room to spare.
        real(k, OFFSET).parameter(0.0).range(-1e12, 1e12).describe("Start value (steps, ramps), centre (sine, chirp) or value (constant)"),
        real(k, AMPLITUDE).parameter(0.0).range(-1e12, 1e12).describe("Height of a step or ramp, amplitude of a sine or chirp"),
        real(k, T0).parameter(0.0).range(-1e12, 1e12).unit("s").describe("Time of a step, centre of a smooth step, start of a ramp"),
        real(k, TAU).parameter(1.0).range(1e-9, 1e12).unit("s").describe("Time scale of a smooth step: (1 + tanh((t - t0)/tau))/2"),
        real(k, FREQUENCY).parameter(1.0).range(0.0, 1e6).unit("Hz").describe("Frequency of a sine; start frequency of a chirp"),
        real(k, PHASE).parameter(0.0).range(-1e6, 1e6).unit("rad").display("deg").describe("Phase of a sine at t = 0"),
        real(k, F1).parameter(1.0).range(0.0, 1e6).unit("Hz").describe("End frequency of a chirp"),
        real(k, DURATION).parameter(1.0).range(1e-9, 1e12).unit("s").describe("Duration of a ramp or a chirp"),
        Variable::string_parameter(vr(k, TABLE), n[TABLE as usize], "")
            .describe("Table: a CSV file of time,value lines, relative to the FMU's resources folder or absolute"),
    ]
}

pub static VARIABLES: [Variable; CHANNELS * PER_CHANNEL] =
    Declaration::new().variables(&channel(0)).variables(&channel(1)).variables(&channel(2)).variables(&channel(3)).done();

pub const UNITS: &[Unit] = &[si::S, si::HZ, si::RAD];
