//! Published numbers of Takosoglu 2020 (docs/takosoglu2020.md) and the
//! reference of the black-box loop, to print and test against.

use cosim::identify::Fopdt;

/// The paper's identified model of its rig (§3.1). k has no unit in the
/// paper; the black-box loop reads it as 0.021 deg per mV, 21 per V (see
/// systems/takosoglu2020-blackbox.toml): only k·kp matters there.
pub const FOPDT: Fopdt = Fopdt { k: 0.021, t: 0.64, t0: 0.11 };
/// The same model in the black-box loop's units.
pub const FOPDT_LOOP: Fopdt = Fopdt { k: 21.0, t: 0.64, t0: 0.11 };

/// The range of T0/T in which the paper applies the Ziegler–Nichols rule.
pub const RATIO_RANGE: (f64, f64) = (0.15, 0.6);

/// The black-box loop's reference (unit step, Ts = 1 ms, PID with the
/// derivative on the measurement, filter Td/10), computed independently
/// when the model was specified: overshoot [%], decay ratio, settling
/// time (5 %) (s), IAE, ISE, ITSE.
pub const BLACKBOX: [f64; 6] = [69.0, 0.36, 0.78, 0.303, 0.197, 0.0285];
/// The overshoot of the same loop with the derivative on the error [%].
pub const BLACKBOX_ERROR_OVERSHOOT: f64 = 92.0;

/// Table 4 of the paper: t_R (s), e_st, IAE, ISE, ITSE, ISC, which cannot
/// be compared (see [`TABLE4_WHY`]).
pub const TABLE4: [f64; 6] = [8.5, 5.129, 0.1927, 0.0055, -0.0716, 1.181];

/// Why Table 4 is not a target.
pub const TABLE4_WHY: &str = "The paper's Table 4 cannot serve as a target: its ITSE is negative, which an integral of t e^2 cannot be \
     (it was probably the integral of t e); its steady-state error of 5.129 fits its IAE of 0.19 in no single unit; and its ramp \
     test is not described numerically. This report defines its own ramp (0 to 20 deg in 10 s, then 10 s held) and computes the \
     indices with the definitions of the paper's Table 3.";
