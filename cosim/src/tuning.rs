//! The paper's tuning procedure (MODEL_SPEC.md §2.2, §2.4): the ultimate
//! gain and period, then Tyreus–Luyben gains Kp = Ku/3.2, Ti = 2.2·tu.
//!
//! (a) Linearisation: the plant's equations at −10° without Coulomb
//! friction (crate muscle-physics, with the parameter values the plant FMU
//! declares and the chosen set overrides), a half-sample ZOH delay
//! e^(−jωTs/2), and the frequency where the loop phase is −180°.
//! (b) The paper's experiment on the nonlinear co-simulation of the two
//! FMUs: P-only control, a set-point step of 1°, τ_c = 0, and the gain at
//! which the oscillation neither grows nor decays.

use crate::experiments::{Controller, Setup};
use crate::model_description::ModelDescription;
use crate::signals::{Signal, Step};
use crate::ssv::ParameterValue;
use crate::system::System;
use muscle_physics::kinematics::MuscleArmGeometry;
use muscle_physics::plant::{HydraulicArm, PlantParameters};
use muscle_physics::valve::Valve;
use std::f64::consts::PI;
use std::sync::Arc;

/// Ultimate gain and period, and the Tyreus–Luyben gains from them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tuning {
    /// Ultimate gain (controller units per rad).
    pub ku: f64,
    /// Ultimate period, s.
    pub tu: f64,
    pub kp: f64,
    pub ki: f64,
}

impl Tuning {
    pub fn tyreus_luyben(ku: f64, tu: f64) -> Tuning {
        let kp = ku / 3.2;
        Tuning { ku, tu, kp, ki: kp / (2.2 * tu) }
    }
}

/// The plant's parameters as the FMU declares them, with overrides by name.
pub fn plant_parameters(md: &ModelDescription, overrides: &[(String, ParameterValue)]) -> Result<PlantParameters, String> {
    let get = |name: &str| -> Result<f64, String> {
        if let Some((_, v)) = overrides.iter().find(|(n, _)| n == name) {
            return Ok(match v {
                ParameterValue::Real(x) => *x,
                ParameterValue::Integer(i) => *i as f64,
            });
        }
        let v = md.variable(name).ok_or(format!("the plant has no parameter `{name}`"))?;
        match (&v.real, name) {
            (Some(r), _) => r.start.ok_or(format!("`{name}` has no start value")),
            (None, "N") => Ok(6.0),
            _ => Err(format!("`{name}` is not Real")),
        }
    };
    Ok(PlantParameters {
        geometry: MuscleArmGeometry {
            n: get("N")?,
            l0: get("l0")?,
            r0: get("r0")?,
            alpha0: get("alpha0")?,
            r: get("R")?,
            theta0: get("theta0")?,
        },
        theta_max: get("theta_max")?,
        m_load: get("m_load")?,
        m_arm: get("m_arm")?,
        length: get("L")?,
        g: get("g")?,
        b_v: get("b_v")?,
        tau_c: 0.0, // left out of the linearisation (spec 1.5)
        w_eps: get("w_eps")?,
        k_stop: get("k_stop")?,
        c_stop: get("c_stop")?,
        valve: Valve {
            p_s: get("p_s")?,
            p_t: get("p_t")?,
            c_v: get("c_v")?,
            tau_v: get("tau_v")?,
            q_sat: get("q_sat")?,
            g_l: get("G_L")?,
            dp_reg: get("dp_reg")?,
            u_max: 10.0,
        },
        beta_e: get("beta_e")?,
        v_h: get("V_h")?,
        p_floor: get("p_floor")?,
    })
}

type M4 = [[f64; 4]; 4];

/// Central-difference linearisation of (θ, ω, p_m, x_v) at equilibrium.
pub fn linearise(p: &PlantParameters, theta: f64) -> M4 {
    let arm = HydraulicArm::new(p);
    let y0 = arm.equilibrium(theta);
    let steps = [1e-6, 1e-6, 1.0, 1e-4];
    let mut a = [[0.0; 4]; 4];
    for k in 0..4 {
        let (mut yp, mut ym) = (y0, y0);
        yp[k] += steps[k];
        ym[k] -= steps[k];
        let (fp, fm) = (arm.rhs(&yp, 0.0), arm.rhs(&ym, 0.0));
        for (i, row) in a.iter_mut().enumerate() {
            row[k] = (fp[i] - fm[i]) / (2.0 * steps[k]);
        }
    }
    a
}

#[derive(Clone, Copy, Debug)]
struct C64 {
    re: f64,
    im: f64,
}

impl C64 {
    fn mul(self, o: C64) -> C64 {
        C64 { re: self.re * o.re - self.im * o.im, im: self.re * o.im + self.im * o.re }
    }
    fn div(self, o: C64) -> C64 {
        let d = o.re * o.re + o.im * o.im;
        C64 { re: (self.re * o.re + self.im * o.im) / d, im: (self.im * o.re - self.re * o.im) / d }
    }
    fn sub(self, o: C64) -> C64 {
        C64 { re: self.re - o.re, im: self.im - o.im }
    }
}

/// c (jωI − A)⁻¹ b by Gaussian elimination in complex arithmetic.
fn transfer(a: &M4, b: [f64; 4], c: [f64; 4], w: f64) -> C64 {
    let mut m = [[C64 { re: 0.0, im: 0.0 }; 5]; 4];
    for i in 0..4 {
        for j in 0..4 {
            m[i][j] = C64 { re: -a[i][j], im: if i == j { w } else { 0.0 } };
        }
        m[i][4] = C64 { re: b[i], im: 0.0 };
    }
    for k in 0..4 {
        let p = (k..4).max_by(|&x, &y| (m[x][k].re.hypot(m[x][k].im)).total_cmp(&m[y][k].re.hypot(m[y][k].im))).unwrap_or(k);
        m.swap(k, p);
        for i in k + 1..4 {
            let f = m[i][k].div(m[k][k]);
            for j in k..5 {
                m[i][j] = m[i][j].sub(f.mul(m[k][j]));
            }
        }
    }
    let mut x = [C64 { re: 0.0, im: 0.0 }; 4];
    for k in (0..4).rev() {
        let mut s = m[k][4];
        for j in k + 1..4 {
            s = s.sub(m[k][j].mul(x[j]));
        }
        x[k] = s.div(m[k][k]);
    }
    (0..4).fold(C64 { re: 0.0, im: 0.0 }, |acc, i| C64 { re: acc.re + c[i] * x[i].re, im: acc.im + c[i] * x[i].im })
}

/// Frequency (rad/s) where the unwrapped phase of `g` first reaches −180°,
/// and |g| there.
fn phase_crossover(g: impl Fn(f64) -> C64) -> Result<(f64, f64), String> {
    let phase = |w: f64| {
        let v = g(w);
        v.im.atan2(v.re)
    };
    let mut unwrapped = phase(0.1);
    let mut w_prev = 0.1;
    let mut w = 0.1;
    while w < 1e4 {
        w *= 1.01;
        let mut p = phase(w);
        while p - unwrapped > PI {
            p -= 2.0 * PI;
        }
        while p - unwrapped < -PI {
            p += 2.0 * PI;
        }
        if p <= -PI {
            // Bisection on the unwrapped phase between w_prev and w.
            let offset = p - phase(w);
            let (mut lo, mut hi) = (w_prev, w);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let mut pm = phase(mid) + offset;
                while pm - unwrapped > PI {
                    pm -= 2.0 * PI;
                }
                if pm <= -PI { hi = mid } else { lo = mid }
            }
            let v = g(hi);
            return Ok((hi, v.re.hypot(v.im)));
        }
        unwrapped = p;
        w_prev = w;
    }
    Err("the loop phase never reaches -180 deg".into())
}

fn delay(w: f64, ts: f64) -> C64 {
    C64 { re: (w * ts / 2.0).cos(), im: -(w * ts / 2.0).sin() }
}

/// (a) for the angle PI: G(s) = θ/u_v with the half-sample delay.
pub fn linear_pi(p: &PlantParameters, theta: f64, ts: f64) -> Result<Tuning, String> {
    let a = linearise(p, theta);
    let b = [0.0, 0.0, 0.0, 1.0 / p.valve.tau_v];
    let (w, mag) = phase_crossover(|w| transfer(&a, b, [1.0, 0.0, 0.0, 0.0], w).mul(delay(w, ts)))?;
    Ok(Tuning::tyreus_luyben(1.0 / mag, 2.0 * PI / w))
}

/// (a) for the cascade's outer loop: θ/p_ref with the inner P loop closed
/// (u_v = Kp_inner (p_ref − p_m)), the half-sample delay in the outer loop.
pub fn linear_outer(p: &PlantParameters, theta: f64, ts: f64, kp_inner: f64) -> Result<Tuning, String> {
    let mut a = linearise(p, theta);
    let bu = 1.0 / p.valve.tau_v;
    a[3][2] -= bu * kp_inner;
    let b = [0.0, 0.0, 0.0, bu * kp_inner];
    let (w, mag) = phase_crossover(|w| transfer(&a, b, [1.0, 0.0, 0.0, 0.0], w).mul(delay(w, ts)))?;
    Ok(Tuning::tyreus_luyben(1.0 / mag, 2.0 * PI / w))
}

/// Growth of the oscillation after a 1° set-point step under P-only control
/// with gain `k` (per rad): the ratio of late to early peak-to-peak
/// amplitude per period (1 = sustained), and the mean period.
pub fn p_only_response(setup: &Setup, controller: Controller, k: f64) -> Result<(f64, f64), String> {
    let (t_step, t_end) = (1.0, 6.0);
    let reference: Arc<dyn Signal> = Arc::new(Step { from: -10f64.to_radians(), to: -9f64.to_radians(), t0: t_step });
    let mut sys = System::new();
    sys.add("controller", &setup.controller)?;
    sys.add("plant", &setup.plant)?;
    for (name, value) in &setup.plant_parameters {
        let v = match value {
            ParameterValue::Real(v) => *v,
            ParameterValue::Integer(v) => *v as f64,
        };
        sys.parameter(&format!("plant.{name}"), v, "")?;
    }
    sys.parameter("plant.tau_c", 0.0, "")?; // Coulomb friction kills small oscillations (spec 2.2 b)
    sys.parameter("plant.theta_start", -10f64.to_radians(), "")?;
    sys.parameter("controller.mode", controller.mode() as f64, "")?;
    match controller {
        Controller::PiPFf => {
            sys.parameter("controller.Kp_outer", k, "")?;
            sys.parameter("controller.Ki_outer", 0.0, "")?;
        }
        _ => {
            sys.parameter("controller.Kp", k, "")?;
            sys.parameter("controller.Ki", 0.0, "")?;
        }
    }
    sys.drive("controller.theta_ref", Arc::clone(&reference), false)?;
    sys.drive("controller.theta_ref_der", reference, true)?;
    sys.connect("plant.theta_enc", "controller.theta")?;
    sys.connect("plant.p_m", "controller.p_m")?;
    sys.connect("controller.u_v", "plant.u_v")?;
    sys.log("plant.theta", "theta")?;
    let trace = sys.run(0.0, t_end, setup.step_size)?;
    let (t, y) = (&trace.time, trace.column("theta"));
    // Extrema after the first second of the response.
    let from = t.partition_point(|&x| x < t_step + 0.5);
    let mut peaks = Vec::new();
    for i in from + 1..y.len() - 1 {
        if (y[i] > y[i - 1] && y[i] >= y[i + 1]) || (y[i] < y[i - 1] && y[i] <= y[i + 1]) {
            peaks.push((t[i], y[i]));
        }
    }
    if peaks.len() < 6 {
        return Ok((0.0, f64::NAN)); // no oscillation: well damped
    }
    let swings: Vec<f64> = peaks.windows(2).map(|w| (w[1].1 - w[0].1).abs()).collect();
    let n = swings.len();
    let periods = (n - 1) as f64 / 2.0;
    let ratio = (swings[n - 1] / swings[0]).powf(1.0 / periods);
    let period = 2.0 * (peaks[peaks.len() - 1].0 - peaks[0].0) / (peaks.len() - 1) as f64;
    Ok((ratio, period))
}

/// (b) bisection on the P gain for a sustained oscillation (growth ratio 1
/// per period), starting from a bracket around `guess`.
pub fn nonlinear(setup: &Setup, controller: Controller, guess: f64) -> Result<Tuning, String> {
    let (mut lo, mut hi) = (0.5 * guess, 2.0 * guess);
    let mut period = f64::NAN;
    for _ in 0..14 {
        let mid = (lo * hi).sqrt();
        let (ratio, p) = p_only_response(setup, controller, mid)?;
        if ratio >= 1.0 {
            hi = mid;
            period = p;
        } else {
            lo = mid;
            if p.is_finite() {
                period = p;
            }
        }
    }
    Ok(Tuning::tyreus_luyben((lo * hi).sqrt(), period))
}
