//! The supply pressure as an input, declared alike on every plant.
//!
//! A plant's supply pressure is its parameter `p_s`: the named sets, sweeps
//! and robustness campaigns set it. The input `p_supply` lets a master drive
//! the supply over time instead (a drop when other consumers draw, a
//! regulator's ripple); the Boolean parameter `use_p_supply` chooses which
//! of the two the plant sees, as the `use_p_in` switches of Modelica's fluid
//! sources do. Off (the default), the input is ignored and nothing that
//! sets `p_s` is disconnected; on, the input is the supply at every step and
//! at initialization, and `p_s` is not used.

use fmi2_slave::{Variable, Vr};

/// `p_supply` at `vr` (gauge, start `start`, the plant's default `p_s`, and
/// the same range) and `use_p_supply` at `vr + 1`.
pub const fn variables(vr: Vr, start: f64, min: f64, max: f64) -> [Variable; 2] {
    [
        Variable::real(vr, "p_supply").input(start).range(min, max).unit("Pa").display("bar").nominal(1e5).describe(
            "Supply gauge pressure while use_p_supply is true (a supply disturbance); its start is the default of p_s. \
                 Ignored while use_p_supply is false",
        ),
        Variable::boolean(vr + 1, "use_p_supply")
            .parameter(0.0)
            .describe("true: the supply is the input p_supply, at every step and at initialization; false (default): the parameter p_s"),
    ]
}
