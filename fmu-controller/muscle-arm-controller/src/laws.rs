//! The three control laws of Meller 2018 as pure functions of one sample
//! (docs/meller2018.md). No time, no FMI: the model calls `sample` at
//! every sampling instant.

/// The control law, as selected by the `mode` parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// 1: PI on the angle error.
    Pi,
    /// 2: PI plus model-based flow feedforward.
    PiFf,
    /// 3: outer PI on the angle giving a pressure reference, inner P on the
    /// pressure, feedforward added at the valve after the inner loop.
    PiPFf,
}

impl Mode {
    pub fn from_parameter(m: i32) -> Option<Mode> {
        match m {
            1 => Some(Mode::Pi),
            2 => Some(Mode::PiFf),
            3 => Some(Mode::PiPFf),
            _ => None,
        }
    }
    pub fn uses_feedforward(self) -> bool {
        self != Mode::Pi
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    pub kp: f64,
    pub ki: f64,
    pub kp_outer: f64,
    pub ki_outer: f64,
    pub kp_inner: f64,
    pub u_min: f64,
    pub u_max: f64,
    pub ts: f64,
    /// Supply pressure: upper clamp of the pressure reference.
    pub p_s: f64,
}

/// What the controller outputs for one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    pub u_v: f64,
    pub u_ff: f64,
    pub p_ref: f64,
}

/// One sample: error e = θd − θ (rad), measured pressure, feedforward
/// voltage (already 0 in mode 1) and the integrator value before the sample.
/// Returns the command and the integrator value after the sample
/// (backward Euler, clamping anti-windup).
pub fn sample(mode: Mode, g: &Gains, integrator: f64, e: f64, p_m: f64, u_ff: f64) -> (Command, f64) {
    match mode {
        Mode::Pi | Mode::PiFf => {
            let i_star = integrator + g.ki * g.ts * e;
            let v = g.kp * e + i_star + u_ff;
            let u = v.clamp(g.u_min, g.u_max);
            let hold = (v > g.u_max && e > 0.0) || (v < g.u_min && e < 0.0);
            (Command { u_v: u, u_ff, p_ref: 0.0 }, if hold { integrator } else { i_star })
        }
        Mode::PiPFf => {
            let i_star = integrator + g.ki_outer * g.ts * e;
            let p_star = g.kp_outer * e + i_star;
            let p_ref = p_star.clamp(0.0, g.p_s);
            let v = g.kp_inner * (p_ref - p_m) + u_ff;
            let u = v.clamp(g.u_min, g.u_max);
            let hold = ((p_star > g.p_s || v > g.u_max) && e > 0.0) || ((p_star < 0.0 || v < g.u_min) && e < 0.0);
            (Command { u_v: u, u_ff, p_ref }, if hold { integrator } else { i_star })
        }
    }
}

/// `count` samples with the same error, pressure and feedforward (inputs
/// held over a long communication step), in closed form: the integrator
/// ramps by Ki·Ts·e per sample until the anti-windup holds it, and once it
/// holds it holds for good (the hold condition is monotone in the
/// integrator along the ramp). Returns the command of the last sample and
/// the integrator after it. Equal to `count` calls of [`sample`] up to the
/// rounding of the ramp (one multiplication instead of `count` additions).
pub fn fast_forward(mode: Mode, g: &Gains, integrator: f64, e: f64, p_m: f64, u_ff: f64, count: u64) -> (Command, f64) {
    let ki = if mode == Mode::PiPFf { g.ki_outer } else { g.ki };
    let step = ki * g.ts * e;
    let before = |j: u64| integrator + j as f64 * step;
    let holds = |j: u64| {
        let i = before(j);
        sample(mode, g, i, e, p_m, u_ff).1 == i
    };
    if count == 0 {
        return sample(mode, g, integrator, e, p_m, u_ff);
    }
    // The first sample (0-based) at which the integrator holds, or `count`.
    let (mut lo, mut hi) = (0u64, count);
    if step != 0.0 && !holds(0) {
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            if holds(mid) { hi = mid } else { lo = mid }
        }
    } else {
        hi = 0;
    }
    let last = if hi < count { hi } else { count - 1 };
    sample(mode, g, before(last), e, p_m, u_ff)
}

/// The integrator value that makes the start bumpless (docs/meller2018.md): the PI
/// integrator carries the valve null offset (0 for a critically centred
/// valve without leakage), the cascade's outer integrator the measured
/// holding pressure.
pub fn bumpless_integrator(mode: Mode, p_m: f64, p_s: f64) -> f64 {
    match mode {
        Mode::Pi | Mode::PiFf => 0.0,
        Mode::PiPFf => p_m.clamp(0.0, p_s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: Gains = Gains {
        kp: 2.984,
        ki: 3.598,
        kp_outer: 1.109e6,
        ki_outer: 1.532e6,
        kp_inner: 2e-5,
        u_min: -10.0,
        u_max: 10.0,
        ts: 1e-3,
        p_s: 7.6e5,
    };

    #[test]
    fn pi_by_hand() {
        // e = 0.01 rad, I = 0.2 V: I* = 0.2 + 3.598e-3*0.01 = 0.20003598,
        // v = 0.02984 + 0.20003598 = 0.22987598.
        let (c, i) = sample(Mode::Pi, &G, 0.2, 0.01, 0.0, 0.0);
        assert!((i - 0.200_035_98).abs() < 1e-15);
        assert!((c.u_v - 0.229_875_98).abs() < 1e-15);
        assert_eq!((c.u_ff, c.p_ref), (0.0, 0.0));
    }

    #[test]
    fn pi_ff_adds_feedforward_inside_the_clamp() {
        let (c, _) = sample(Mode::PiFf, &G, 0.0, 0.0, 0.0, 1.15);
        assert_eq!(c.u_v, 1.15);
        assert_eq!(c.u_ff, 1.15);
        let (c, i) = sample(Mode::PiFf, &G, 0.0, 0.0, 0.0, 12.0);
        assert_eq!(c.u_v, 10.0);
        assert_eq!(i, 0.0); // e = 0: nothing to integrate either way
    }

    #[test]
    fn anti_windup_holds_only_when_driving_further_into_saturation() {
        // Saturated high with positive error: integrator held.
        let (c, i) = sample(Mode::Pi, &G, 9.0, 1.0, 0.0, 0.0);
        assert_eq!(c.u_v, 10.0);
        assert_eq!(i, 9.0);
        // Saturated high but error negative: integrator moves (unwinds).
        let (c, i) = sample(Mode::PiFf, &G, 9.0, -0.1, 0.0, 12.0);
        assert_eq!(c.u_v, 10.0);
        assert!((i - (9.0 - 3.598e-4)).abs() < 1e-15);
        // Saturated low with negative error: held.
        let (c, i) = sample(Mode::Pi, &G, -9.0, -1.0, 0.0, 0.0);
        assert_eq!(c.u_v, -10.0);
        assert_eq!(i, -9.0);
        // Asymmetric limits are honoured.
        let g = Gains { u_min: -1.0, u_max: 2.0, ..G };
        assert_eq!(sample(Mode::Pi, &g, 0.0, 1.0, 0.0, 0.0).0.u_v, 2.0);
        assert_eq!(sample(Mode::Pi, &g, 0.0, -1.0, 0.0, 0.0).0.u_v, -1.0);
    }

    #[test]
    fn cascade_by_hand() {
        // e = 0.001 rad, I = 2e5 Pa, p_m = 2.1e5 Pa, u_ff = 0.5 V.
        // I* = 2e5 + 1.532e6*1e-3*1e-3 = 200001.532; p* = 1109 + I* = 201110.532
        // v = 2e-5*(201110.532 - 210000) + 0.5 = 0.32221064
        let (c, i) = sample(Mode::PiPFf, &G, 2e5, 1e-3, 2.1e5, 0.5);
        assert!((i - 200_001.532).abs() < 1e-9);
        assert!((c.p_ref - 201_110.532).abs() < 1e-9);
        assert!((c.u_v - 0.322_210_64).abs() < 1e-12);
        assert_eq!(c.u_ff, 0.5);
    }

    #[test]
    fn cascade_clamps_pressure_reference_and_holds_integrator() {
        // p* above p_s with e > 0: p_ref = p_s, integrator held.
        let (c, i) = sample(Mode::PiPFf, &G, 7.5e5, 0.1, 3e5, 0.0);
        assert_eq!(c.p_ref, 7.6e5);
        assert_eq!(i, 7.5e5);
        // p* below 0 with e < 0: p_ref = 0, held.
        let (c, i) = sample(Mode::PiPFf, &G, 1e4, -0.1, 3e5, 0.0);
        assert_eq!(c.p_ref, 0.0);
        assert_eq!(i, 1e4);
        // Valve saturation alone also holds: v > u_max with e > 0.
        let (c, i) = sample(Mode::PiPFf, &G, 3e5, 1e-3, 0.0, 5.0);
        assert_eq!(c.u_v, 10.0);
        assert_eq!(i, 3e5);
    }

    #[test]
    fn fast_forward_equals_the_samples_one_by_one() {
        let cases =
            [(Mode::Pi, 0.01, 0.0, 0.0), (Mode::PiFf, -0.02, 0.0, 0.4), (Mode::PiPFf, 0.003, 2.2e5, 0.1), (Mode::PiPFf, -0.01, 2.0e5, 0.0)];
        for (mode, e, p_m, u_ff) in cases {
            for count in [1u64, 2, 17, 5000, 40_000] {
                let i0 = bumpless_integrator(mode, 2.13e5, G.p_s);
                let (mut c, mut i) = (sample(mode, &G, i0, e, p_m, u_ff).0, i0);
                for _ in 0..count {
                    (c, i) = sample(mode, &G, i, e, p_m, u_ff);
                }
                let (cf, fi) = fast_forward(mode, &G, i0, e, p_m, u_ff, count);
                let scale = i.abs().max(1.0);
                assert!((fi - i).abs() <= 1e-9 * scale, "{mode:?} {count}: {fi} vs {i}");
                assert!((cf.u_v - c.u_v).abs() <= 1e-9 && (cf.p_ref - c.p_ref).abs() <= 1e-9 * scale, "{mode:?} {count}");
            }
        }
    }

    #[test]
    fn bumpless_start_gives_zero_command_at_equilibrium() {
        for mode in [Mode::Pi, Mode::PiFf, Mode::PiPFf] {
            let p_hold = 2.13e5;
            let i0 = bumpless_integrator(mode, p_hold, G.p_s);
            let (c, i1) = sample(mode, &G, i0, 0.0, p_hold, 0.0);
            assert_eq!(c.u_v, 0.0, "{mode:?}");
            assert_eq!(i1, i0);
        }
    }
}
