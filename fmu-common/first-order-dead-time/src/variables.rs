//! The interface of FirstOrderDeadTime. Input, output, gain and operating
//! point carry no unit: the block does not know what it models (the
//! defaults are the FOPDT Takosoglu 2020 identified, whose units the paper
//! does not give).

use fmi2_slave::{Declaration, Unit, Variable, Vr, si};

pub const UNITS: &[Unit] = &[si::S];

pub const U: Vr = 0;
pub const Y: Vr = 1;
pub const K: Vr = 2;
pub const T: Vr = 3;
pub const T0: Vr = 4;
pub const U0: Vr = 5;
pub const Y0: Vr = 6;
pub const HISTORY_SIZE: Vr = 7;

pub static VARIABLES: [Variable; 8] = Declaration::new()
    .variables(&[
        Variable::real(U, "u").input(0.0).range(-1e12, 1e12).describe("Input, held over each communication step (the range of u0)"),
        Variable::real(Y, "y").output().describe("Output y = y0 + G(s) (u - u0), G(s) = k exp(-T0 s)/(T s + 1)"),
        Variable::real(K, "k")
            .parameter(0.021)
            .range(-1e9, 1e9)
            .describe("Static gain")
            .source("[T20 Sec. 3.1] k = 0.021 (unit not given)"),
        Variable::real(T, "T")
            .parameter(0.64)
            .range(0.0, 1e6)
            .unit("s")
            .describe("Time constant (0: no lag, the delayed input times k)")
            .source("[T20 Sec. 3.1]"),
        Variable::real(T0, "T0").parameter(0.11).range(0.0, 1e6).unit("s").display("ms").describe("Dead time").source("[T20 Sec. 3.1]"),
        Variable::real(U0, "u0").parameter(0.0).range(-1e12, 1e12).describe("Input at the operating point (the input before the start)"),
        Variable::real(Y0, "y0").parameter(0.0).range(-1e12, 1e12).describe("Output at the operating point (the output at the start)"),
        Variable::integer(HISTORY_SIZE, "history_size").parameter(65536.0).range(1.0, 1e6).describe(
            "Most changes of the input the block keeps while their dead time runs (16 bytes each, allocated at \
             initialization); a step that would need more is discarded",
        ),
    ])
    .done();
