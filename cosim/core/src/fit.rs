//! Nonlinear least squares, written once for every fit of the project:
//! Levenberg–Marquardt with box bounds ([`levenberg_marquardt`]), the
//! covariance σ²(JᵀJ)⁻¹ of the solution and 95 % confidence intervals from
//! it, and [`fit_system`], which fits parameters of any co-simulated
//! system to a recorded run ([`crate::recorded`]).
//!
//! Why hand-written: `argmin` has Gauss–Newton but no Levenberg–Marquardt,
//! and the `levenberg-marquardt` crate has no bounds and builds its own
//! nalgebra version (a second copy of the largest dependency on a 2-core
//! machine). The method below is the textbook one (Marquardt's scaling of
//! the damping by diag(JᵀJ), Nielsen's update of the damping factor),
//! about a hundred lines on nalgebra.

use crate::Error;
use crate::recorded::Recorded;
use crate::system::{System, Value};
use nalgebra::{DMatrix, DVector};
use std::sync::Arc;

/// When to stop, and how to difference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    pub max_iterations: usize,
    /// Stop when a step changes no parameter by more than this fraction of
    /// its value (plus the same absolute amount).
    pub x_tol: f64,
    /// Stop when an accepted step lowers the sum of squares by less than
    /// this fraction.
    pub f_tol: f64,
    /// Stop when the largest gradient component, scaled by the parameter
    /// and the sum of squares, is below this.
    pub g_tol: f64,
    /// Forward-difference step relative to max(|x|, the bound range·1e-3).
    pub relative_step: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options { max_iterations: 200, x_tol: 1e-10, f_tol: 1e-14, g_tol: 1e-12, relative_step: 1e-7 }
    }
}

/// The result of a fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub x: Vec<f64>,
    /// The residuals at `x`.
    pub residuals: Vec<f64>,
    /// Σ r², at `x`.
    pub sum_of_squares: f64,
    /// σ² = Σ r² / (m − n), the residual variance.
    pub sigma2: f64,
    /// σ²(JᵀJ)⁻¹ at `x` (NaN where JᵀJ is singular).
    pub covariance: DMatrix<f64>,
    /// Half-widths of the 95 % confidence intervals: t(0.975, m − n)·√cov_jj.
    pub ci95: Vec<f64>,
    /// Whether each parameter ended on one of its bounds (its interval
    /// then says little).
    pub at_bound: Vec<bool>,
    pub iterations: usize,
    /// Residual evaluations, the Jacobian's included.
    pub evaluations: usize,
    /// Why it stopped.
    pub stop: &'static str,
}

/// The 0.975 quantile of Student's t with `dof` degrees of freedom.
/// Exact values up to 30 degrees of freedom, then the Cornish–Fisher
/// expansion around the normal quantile (Abramowitz & Stegun 26.7.5),
/// good to 1e-5 there; a statistics crate for one number is not worth its
/// build.
pub fn t975(dof: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139, 2.200985, 2.178813, 2.160369,
        2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899, 2.059539, 2.055529,
        2.051831, 2.048407, 2.045230, 2.042272,
    ];
    if dof == 0 {
        return f64::NAN;
    }
    if dof <= 30 {
        return TABLE[dof - 1];
    }
    let z: f64 = 1.959_963_984_540_054;
    let n = dof as f64;
    let g1 = (z.powi(3) + z) / 4.0;
    let g2 = (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / 96.0;
    let g3 = (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / 384.0;
    let g4 = (79.0 * z.powi(9) + 776.0 * z.powi(7) + 1482.0 * z.powi(5) - 1920.0 * z.powi(3) - 945.0 * z) / 92160.0;
    z + g1 / n + g2 / (n * n) + g3 / n.powi(3) + g4 / n.powi(4)
}

fn check_problem(x0: &[f64], lower: &[f64], upper: &[f64]) -> Result<(), Error> {
    if x0.is_empty() {
        return Err(Error::Invalid("nothing to fit: no parameter".into()));
    }
    if lower.len() != x0.len() || upper.len() != x0.len() {
        return Err(Error::Invalid(format!("{} parameters but {} lower and {} upper bounds", x0.len(), lower.len(), upper.len())));
    }
    for (j, ((&x, &lo), &hi)) in x0.iter().zip(lower).zip(upper).enumerate() {
        if lo.is_nan() || hi.is_nan() || lo >= hi {
            return Err(Error::Invalid(format!("parameter {j}: the bounds {lo}..{hi} are not an interval")));
        }
        if !(x.is_finite() && lo <= x && x <= hi) {
            return Err(Error::Invalid(format!("parameter {j}: the start {x} is not within {lo}..{hi}")));
        }
    }
    Ok(())
}

fn sum_sq(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

/// Forward-difference Jacobian at x (residuals r there); a step that would
/// leave the box goes the other way.
fn jacobian<F>(residual: &mut F, x: &[f64], r: &[f64], lower: &[f64], upper: &[f64], rel: f64) -> Result<DMatrix<f64>, Error>
where
    F: FnMut(&[f64]) -> Result<Vec<f64>, Error>,
{
    let mut j = DMatrix::zeros(r.len(), x.len());
    let mut xp = x.to_vec();
    for k in 0..x.len() {
        let scale = x[k].abs().max(1e-3 * (upper[k] - lower[k]).min(1e300));
        let mut h = rel * scale;
        if x[k] + h > upper[k] {
            h = -h;
        }
        xp[k] = x[k] + h;
        let rp = residual(&xp)?;
        if rp.len() != r.len() {
            return Err(Error::Invalid(format!("the residual changed length from {} to {}", r.len(), rp.len())));
        }
        for i in 0..r.len() {
            j[(i, k)] = (rp[i] - r[i]) / h;
        }
        xp[k] = x[k];
    }
    Ok(j)
}

/// Minimises Σ rᵢ(x)² over lower ≤ x ≤ upper from `x0` by Levenberg–
/// Marquardt with a forward-difference Jacobian. Steps that would leave
/// the box are projected onto it. Afterwards the covariance σ²(JᵀJ)⁻¹ and
/// the 95 % intervals are computed with a fresh Jacobian at the solution.
/// An error of `residual` ends the fit with that error; every residual
/// must be finite.
pub fn levenberg_marquardt<F>(mut residual: F, x0: &[f64], lower: &[f64], upper: &[f64], options: &Options) -> Result<Solution, Error>
where
    F: FnMut(&[f64]) -> Result<Vec<f64>, Error>,
{
    check_problem(x0, lower, upper)?;
    let n = x0.len();
    let mut evaluations = 0usize;
    let mut eval = |x: &[f64]| -> Result<Vec<f64>, Error> {
        evaluations += 1;
        let r = residual(x)?;
        if let Some(i) = r.iter().position(|v| !v.is_finite()) {
            return Err(Error::Invalid(format!("residual {i} is {} at x = {x:?}", r[i])));
        }
        Ok(r)
    };
    let mut x = x0.to_vec();
    let mut r = eval(&x)?;
    if r.len() < n {
        return Err(Error::Invalid(format!("{} residuals cannot determine {n} parameters", r.len())));
    }
    let mut f = sum_sq(&r);
    let mut mu = -1.0;
    let mut nu = 2.0;
    let mut iterations = 0;
    let mut stop = "the most iterations";
    let scale = |k: usize, x: &[f64]| x[k].abs().max(1e-3 * (upper[k] - lower[k]).min(1e300));
    let mut jac = jacobian(&mut eval, &x, &r, lower, upper, options.relative_step)?;
    while iterations < options.max_iterations {
        iterations += 1;
        let a = jac.transpose() * &jac;
        let g = jac.transpose() * DVector::from_column_slice(&r);
        let g_scaled = (0..n).map(|k| (g[k] * scale(k, &x)).abs()).fold(0.0, f64::max);
        if f == 0.0 || g_scaled <= options.g_tol * f {
            stop = "the gradient vanished";
            break;
        }
        let diag: Vec<f64> = (0..n).map(|k| a[(k, k)]).collect();
        let dmax = diag.iter().cloned().fold(0.0, f64::max).max(1e-300);
        if mu < 0.0 {
            mu = 1e-3;
        }
        // A parameter on a bound that the descent direction −g pushes out
        // of the box takes no part in the step (the active set): projecting
        // a step that moves it would bend the others' part and stall the
        // iteration short of the constrained minimum.
        let held: Vec<bool> = (0..n).map(|k| (x[k] <= lower[k] && g[k] > 0.0) || (x[k] >= upper[k] && g[k] < 0.0)).collect();
        // Inner loop: raise the damping until a step lowers the sum of squares.
        let mut accepted = false;
        let mut small_step = false;
        for _ in 0..60 {
            let mut m = a.clone();
            for k in 0..n {
                m[(k, k)] += mu * diag[k].max(1e-12 * dmax);
            }
            let mut g = g.clone();
            for k in (0..n).filter(|&k| held[k]) {
                for j in 0..n {
                    m[(k, j)] = 0.0;
                    m[(j, k)] = 0.0;
                }
                m[(k, k)] = 1.0;
                g[k] = 0.0;
            }
            let Some(delta) = m.cholesky().map(|c| c.solve(&(-&g))) else {
                mu *= nu;
                nu *= 2.0;
                continue;
            };
            let x_new: Vec<f64> = (0..n).map(|k| (x[k] + delta[k]).clamp(lower[k], upper[k])).collect();
            let step: DVector<f64> = DVector::from_iterator(n, (0..n).map(|k| x_new[k] - x[k]));
            if (0..n).all(|k| step[k].abs() <= options.x_tol * (x[k].abs() + options.x_tol)) {
                small_step = true;
                break;
            }
            let r_new = eval(&x_new)?;
            let f_new = sum_sq(&r_new);
            // Predicted reduction of Σ r² by the linear model: −2 gᵀs − sᵀAs.
            let predicted = -2.0 * g.dot(&step) - (step.transpose() * &a * &step)[(0, 0)];
            let rho = if predicted > 0.0 { (f - f_new) / predicted } else { -1.0 };
            if f_new < f && rho > 0.0 {
                let relative = (f - f_new) / f;
                x = x_new;
                r = r_new;
                f = f_new;
                mu *= (1.0f64 / 3.0).max(1.0 - (2.0 * rho - 1.0).powi(3));
                nu = 2.0;
                accepted = true;
                if relative <= options.f_tol {
                    stop = "the sum of squares stopped falling";
                }
                break;
            }
            mu *= nu;
            nu *= 2.0;
        }
        if small_step {
            stop = "the step became negligible";
            break;
        }
        if !accepted {
            stop = "no step lowers the sum of squares";
            break;
        }
        if stop == "the sum of squares stopped falling" {
            break;
        }
        jac = jacobian(&mut eval, &x, &r, lower, upper, options.relative_step)?;
    }
    // The covariance from a fresh Jacobian at the solution.
    let jac = jacobian(&mut eval, &x, &r, lower, upper, options.relative_step)?;
    let m = r.len();
    let sigma2 = if m > n { f / (m - n) as f64 } else { f64::NAN };
    let covariance = (jac.transpose() * &jac).try_inverse().map_or(DMatrix::from_element(n, n, f64::NAN), |inv| inv * sigma2);
    let t = t975(m.saturating_sub(n));
    let ci95 = (0..n).map(|k| t * covariance[(k, k)].max(0.0).sqrt()).collect();
    let at_bound = (0..n).map(|k| x[k] == lower[k] || x[k] == upper[k]).collect();
    Ok(Solution { x, residuals: r, sum_of_squares: f, sigma2, covariance, ci95, at_bound, iterations, evaluations, stop })
}

/// A parameter to fit: `instance.variable` (SI) between two bounds, from
/// a start value.
#[derive(Clone, Debug, PartialEq)]
pub struct FitParameter {
    pub path: String,
    pub lower: f64,
    pub upper: f64,
    pub start: f64,
}

/// What [`fit_system`] compares: which recorded columns drive inputs and
/// which outputs are matched against recorded columns of the same name.
#[derive(Clone, Debug, PartialEq)]
pub struct FitProblem {
    pub parameters: Vec<FitParameter>,
    /// `instance.variable` inputs driven from the recorded column of that name.
    pub drive: Vec<String>,
    /// `instance.variable` outputs matched to the recorded column of that name.
    pub outputs: Vec<String>,
    /// The communication step of the simulation.
    pub step: f64,
}

/// A fit of a system to a recorded run.
#[derive(Clone, Debug)]
pub struct SystemFit {
    pub solution: Solution,
    /// Per matched output: the simulated values at the recorded times.
    pub simulated: Vec<Vec<f64>>,
    /// Per matched output: the RMS of measured − simulated, in its unit.
    pub rms: Vec<f64>,
    /// Per matched output: the weight of its residuals (1 / the measured
    /// signal's standard deviation, so that outputs in different units
    /// count alike).
    pub weights: Vec<f64>,
}

/// Linear interpolation of (t, y) at `at` (t increasing, `at` within it).
fn interpolate(t: &[f64], y: &[f64], at: &[f64]) -> Vec<f64> {
    at.iter()
        .map(|&x| {
            let k = t.partition_point(|&v| v < x);
            if k == 0 {
                y[0]
            } else if k >= t.len() {
                y[t.len() - 1]
            } else {
                let w = (x - t[k - 1]) / (t[k] - t[k - 1]);
                y[k - 1] + w * (y[k] - y[k - 1])
            }
        })
        .collect()
}

/// Fits `problem.parameters` of the system that `build` makes (a fresh,
/// unparameterised [`System`] per call: from an .ssp, or from a declared
/// [`crate::Setup`]) so that its outputs match the recorded ones, by
/// [`levenberg_marquardt`]. Each run goes from the first to the last
/// recorded time at `problem.step`; the simulated outputs are interpolated
/// at the recorded times. Everything is checked before the first run.
pub fn fit_system(
    build: &dyn Fn() -> Result<System, Error>,
    recorded: &Recorded,
    problem: &FitProblem,
    options: &Options,
) -> Result<SystemFit, Error> {
    if problem.outputs.is_empty() {
        return Err(Error::Invalid("nothing to match: name at least one output".into()));
    }
    if !(problem.step > 0.0 && problem.step.is_finite()) {
        return Err(Error::Invalid(format!("the step {} s must be above 0", problem.step)));
    }
    let (t0, t1) = (recorded.time[0], recorded.time[recorded.time.len() - 1]);
    let measured: Vec<&[f64]> = problem.outputs.iter().map(|o| recorded.column(o)).collect::<Result<_, _>>()?;
    let drives: Vec<Arc<signals::Table>> = problem
        .drive
        .iter()
        .map(|d| Ok(Arc::new(signals::Table::new(recorded.time.clone(), recorded.column(d)?.to_vec()).map_err(Error::Invalid)?)))
        .collect::<Result<_, Error>>()?;
    let weights: Vec<f64> = measured
        .iter()
        .map(|y| {
            let mean = y.iter().sum::<f64>() / y.len() as f64;
            let sd = (y.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / y.len() as f64).sqrt();
            if sd > 0.0 { 1.0 / sd } else { 1.0 }
        })
        .collect();
    let simulate = |x: &[f64]| -> Result<Vec<Vec<f64>>, Error> {
        let mut sys = build()?;
        for (p, v) in problem.parameters.iter().zip(x) {
            sys.set(&p.path, &Value::si(*v)).map_err(|e| e.within(format!("parameter {}", p.path)))?;
        }
        for (d, table) in problem.drive.iter().zip(&drives) {
            sys.drive(d, Arc::clone(table) as Arc<dyn signals::Signal>, crate::Order::Value).map_err(|e| e.within(format!("input {d}")))?;
        }
        for o in &problem.outputs {
            sys.log(o, o)?;
        }
        let trace = sys.run(t0, t1, problem.step)?;
        Ok(problem.outputs.iter().map(|o| interpolate(&trace.time, trace.column(o), &recorded.time)).collect())
    };
    // One run with the start values, so that a wrong name or a refused
    // value is reported before the fit begins.
    let start: Vec<f64> = problem.parameters.iter().map(|p| p.start).collect();
    let lower: Vec<f64> = problem.parameters.iter().map(|p| p.lower).collect();
    let upper: Vec<f64> = problem.parameters.iter().map(|p| p.upper).collect();
    for p in &problem.parameters {
        check_problem(&[p.start], &[p.lower], &[p.upper])
            .map_err(|e| Error::Invalid(format!("{}: {}", p.path, e.to_string().trim_start_matches("parameter 0: "))))?;
    }
    simulate(&start)?;
    let residual = |x: &[f64]| -> Result<Vec<f64>, Error> {
        let sim = simulate(x)?;
        Ok(sim.iter().zip(&measured).zip(&weights).flat_map(|((s, m), w)| s.iter().zip(m.iter()).map(move |(a, b)| (a - b) * w)).collect())
    };
    let solution = levenberg_marquardt(residual, &start, &lower, &upper, options)?;
    let simulated = simulate(&solution.x)?;
    let rms = simulated
        .iter()
        .zip(&measured)
        .map(|(s, m)| (s.iter().zip(m.iter()).map(|(a, b)| (a - b) * (a - b)).sum::<f64>() / s.len() as f64).sqrt())
        .collect();
    Ok(SystemFit { solution, simulated, rms, weights })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An exponential decay y = a e^(−b t) + c with known parameters and a
    /// seeded pseudo-random noise: the fit finds them within its intervals.
    #[test]
    fn recovers_a_known_model_and_its_intervals_cover_the_truth() {
        let t: Vec<f64> = (0..200).map(|k| k as f64 * 0.05).collect();
        let truth = [2.5, 0.7, -0.3];
        let model = |p: &[f64], t: f64| p[0] * (-p[1] * t).exp() + p[2];
        // Exact data: recovered to the optimiser's precision.
        let exact: Vec<f64> = t.iter().map(|&x| model(&truth, x)).collect();
        let res = |p: &[f64]| Ok(t.iter().zip(&exact).map(|(&x, y)| model(p, x) - y).collect());
        let s = levenberg_marquardt(res, &[1.0, 2.0, 0.0], &[0.0, 0.01, -5.0], &[10.0, 10.0, 5.0], &Options::default()).unwrap();
        for (a, b) in s.x.iter().zip(&truth) {
            assert!((a - b).abs() < 1e-7, "{:?}", s.x);
        }
        // Noisy data (a fixed linear congruential sequence, σ ≈ 0.05).
        let mut state = 12345u64;
        let mut noise = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.05 * 12f64.sqrt()
        };
        let noisy: Vec<f64> = exact.iter().map(|y| y + noise()).collect();
        let res = |p: &[f64]| Ok(t.iter().zip(&noisy).map(|(&x, y)| model(p, x) - y).collect());
        let s = levenberg_marquardt(res, &[1.0, 2.0, 0.0], &[0.0, 0.01, -5.0], &[10.0, 10.0, 5.0], &Options::default()).unwrap();
        assert!((s.sigma2.sqrt() - 0.05).abs() < 0.01, "sigma {}", s.sigma2.sqrt());
        for (k, want) in truth.iter().enumerate() {
            assert!((s.x[k] - want).abs() < s.ci95[k], "parameter {k}: {} ± {} vs {want}", s.x[k], s.ci95[k]);
            assert!(s.ci95[k] > 0.0 && s.ci95[k] < 0.5);
        }
    }

    /// A straight line: the covariance equals the closed form of linear
    /// regression.
    #[test]
    fn the_covariance_of_a_straight_line_is_the_textbook_one() {
        let x: Vec<f64> = (0..10).map(f64::from).collect();
        let y: Vec<f64> = x.iter().enumerate().map(|(k, v)| 1.0 + 2.0 * v + if k % 2 == 0 { 0.1 } else { -0.1 }).collect();
        let res = |p: &[f64]| Ok(x.iter().zip(&y).map(|(a, b)| p[0] + p[1] * a - b).collect());
        let s = levenberg_marquardt(res, &[0.0, 0.0], &[-10.0, -10.0], &[10.0, 10.0], &Options::default()).unwrap();
        let n = x.len() as f64;
        let mx = x.iter().sum::<f64>() / n;
        let sxx: f64 = x.iter().map(|v| (v - mx) * (v - mx)).sum();
        let sse: f64 = x.iter().zip(&y).map(|(a, b)| (s.x[0] + s.x[1] * a - b).powi(2)).sum();
        let s2 = sse / (n - 2.0);
        assert!((s.covariance[(1, 1)] / (s2 / sxx) - 1.0).abs() < 1e-5);
        assert!((s.covariance[(0, 0)] / (s2 * (1.0 / n + mx * mx / sxx)) - 1.0).abs() < 1e-5);
        assert!((s.ci95[1] - t975(8) * (s2 / sxx).sqrt()).abs() < 1e-6);
    }

    #[test]
    fn bounds_hold_and_bad_problems_are_refused() {
        // The unconstrained minimum x = 3 lies above the bound 2.
        let s = levenberg_marquardt(|p: &[f64]| Ok(vec![p[0] - 3.0, 0.0]), &[0.0], &[-1.0], &[2.0], &Options::default()).unwrap();
        assert_eq!(s.x, vec![2.0]);
        assert_eq!(s.at_bound, vec![true]);
        let r = |p: &[f64]| Ok(vec![p[0]]);
        assert!(levenberg_marquardt(r, &[5.0], &[0.0], &[1.0], &Options::default()).unwrap_err().to_string().contains("not within"));
        assert!(levenberg_marquardt(r, &[0.5], &[1.0], &[0.0], &Options::default()).unwrap_err().to_string().contains("not an interval"));
        let nan = |_: &[f64]| Ok(vec![f64::NAN, 1.0]);
        assert!(levenberg_marquardt(nan, &[0.5], &[0.0], &[1.0], &Options::default()).unwrap_err().to_string().contains("NaN"));
    }

    #[test]
    fn student_t_quantiles() {
        assert!((t975(1) - 12.7062).abs() < 1e-3);
        assert!((t975(31) - 2.039513).abs() < 1e-5);
        assert!((t975(60) - 2.000298).abs() < 1e-5);
        assert!((t975(1000) - 1.962339).abs() < 1e-5);
    }
}
