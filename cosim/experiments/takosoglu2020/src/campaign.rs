//! The whole study of the report, its runs in parallel: the identification
//! of both parameter sets, the Ziegler–Nichols gains, the black-box loop,
//! the physical loops, the limit cycles and their detuning, the valve's
//! characteristic.

use crate::Error;
use crate::identification::{self, Identification};
use crate::loops::{self, Detuning, LoopRun};
use crate::{characteristic, paper};
use cosim::Setup;
use cosim::identify::{ControllerKind, PidSettings, ZnForm, ziegler_nichols};
use cosim::system::Value;
use system_spec::SystemSpec;

/// The identification step the project uses: 5.0 -> 4.9 V at 1 s, 11 s.
pub const STEP_FROM: f64 = 5.0;
pub const STEP_TO: f64 = 4.9;
pub const STEP_AT: f64 = 1.0;
pub const STEP_END: f64 = 11.0;

/// The project's identification step from `from` to `to` V at steps `h`.
pub fn valve_step(from: f64, to: f64, h: f64) -> identification::ValveStep {
    identification::ValveStep { from, to, t_step: STEP_AT, t_end: STEP_END, h }
}

/// The regulators' identification step: 0 -> 0.2 bar of pressure
/// difference around the controller's default mean of 2.5 bar (gauge),
/// about as far in angle (2-3 deg) as a small valve step.
pub const REGULATOR_P_MEAN: f64 = 2.5e5;
pub const REGULATOR_DP: f64 = 2e4;

/// The parameter sets compared.
pub const SETS: [&str; 2] = ["P-CAL", "P-NOM"];

/// The P, PI and PID variants and their Ziegler–Nichols kinds.
pub const VARIANTS: [(&str, ControllerKind); 3] = [("p", ControllerKind::P), ("pi", ControllerKind::Pi), ("pid", ControllerKind::Pid)];

pub struct Study {
    /// One per set of [`SETS`], in order.
    pub identification: Vec<Identification>,
    /// The paper-form Ziegler–Nichols gains of each set's tangent model,
    /// per variant of [`VARIANTS`].
    pub gains: Vec<Vec<PidSettings>>,
    /// The black-box loop: derivative on the measurement, on the error.
    pub blackbox: Vec<LoopRun>,
    pub blackbox_gains: PidSettings,
    /// P-CAL's regulator step (input: the pressure difference (Pa)) and
    /// the Ziegler–Nichols PID of its tangent model (kp in Pa/rad).
    pub regulators: Identification,
    pub regulator_gains: PidSettings,
    /// P-CAL with its Ziegler–Nichols gains (the step and the ramp for P,
    /// PI, PID) and the two-regulator variant with the rule's gains of its
    /// own step, detuned like the others where they cycle.
    pub physical: Vec<LoopRun>,
    /// Per set and variant: the limit cycle at the Ziegler–Nichols gains
    /// on the step (and for the regulators on the ramp too), and the
    /// detuning that removes it.
    pub detuning: Vec<(String, String, Detuning)>,
    /// Per set: the blocked-port pressures over 0–10 V.
    pub characteristic: Vec<(String, characteristic::Pressures)>,
    pub setups: Vec<Setup>,
}

/// The lower of the factors the regulators' detunings found on the step
/// and on the ramp (None: one of them ended no cycle).
fn regulator_factor(detuning: &[(String, String, Detuning)]) -> Option<f64> {
    let found: Option<Vec<f64>> = detuning.iter().filter(|(_, v, _)| v == "regulators").map(|(_, _, d)| d.factor).collect();
    found.map(|f| f.into_iter().fold(1.0, f64::min))
}

/// The plant's parameter set of a setup, as values to set.
fn set_values(s: &Setup) -> Vec<(String, Value)> {
    s.set("plant").map(|(_, v)| v.iter().map(|(n, x)| (n.clone(), cosim::setup::value_of_ssv(x))).collect()).unwrap_or_default()
}

/// The controller's mode-4 parameters for a PID setting: kp_p first.
fn regulator_controller_gains(s: &PidSettings) -> Vec<(String, f64)> {
    let mut g = vec![("kp_p".to_owned(), s.kp)];
    g.extend(s.ti.map(|ti| ("Ti".to_owned(), ti)));
    g.extend(s.td.map(|td| ("Td".to_owned(), td)));
    g
}

fn settings(kind: ControllerKind, m: &cosim::identify::Fopdt) -> Result<PidSettings, Error> {
    ziegler_nichols(m, kind, ZnForm::AstromHagglund)
        .ok_or_else(|| Error::Invalid(format!("no Ziegler-Nichols setting for {kind:?} of {m:?}")))
}

enum Job {
    Physical { set: usize, experiment: &'static str, variant: &'static str, gains: Vec<(String, f64)> },
    Detune { set: usize, experiment: &'static str, variant: &'static str, gains: Vec<(String, f64)> },
    Blackbox { variant: &'static str, gains: Vec<(String, f64)> },
    Characteristic { set: usize },
}

enum Done {
    Run(Box<LoopRun>),
    Detuned(String, String, Box<Detuning>),
    Characteristic(String, characteristic::Pressures),
}

/// Runs the study on `threads` threads; `progress(n, total, name)` after each job.
pub fn run(dist: &std::path::Path, threads: usize, progress: &(dyn Fn(usize, usize, &str) + Sync)) -> Result<Study, Error> {
    let setups: Vec<Setup> = SETS.iter().map(|s| crate::setup(dist, s)).collect::<Result<_, _>>()?;
    let blackbox_setup = crate::blackbox_setup(dist)?;
    // 1. The open-loop step on each set, and the regulators' step on P-CAL.
    let p_cal = &setups[0];
    let steps: Vec<Option<&Setup>> = setups.iter().map(Some).chain([None]).collect();
    let records = cosim::parallel::map(
        &steps,
        threads,
        &|s: &Option<&Setup>| -> Result<Identification, Error> {
            let r = match s {
                Some(s) => {
                    identification::valve_step(s.fmu("plant")?, &set_values(s), "phi_m", valve_step(STEP_FROM, STEP_TO, s.step_size))?
                }
                None => identification::regulator_step(
                    p_cal.fmu("plant")?,
                    &set_values(p_cal),
                    identification::RegulatorStep {
                        p_mean: REGULATOR_P_MEAN,
                        dp: REGULATOR_DP,
                        t_step: STEP_AT,
                        t_end: STEP_END,
                        h: p_cal.step_size,
                    },
                )?,
            };
            identification::identify(r)
        },
        &|_, _, _| {},
    );
    let mut identification: Vec<Identification> = records.into_iter().collect::<Result<_, _>>()?;
    let regulators = identification.pop().ok_or_else(|| Error::Invalid("no regulator step".into()))?;
    // 2. Their Ziegler–Nichols gains.
    let gains: Vec<Vec<PidSettings>> = identification
        .iter()
        .map(|i| VARIANTS.iter().map(|(_, k)| settings(*k, &i.tangent.model)).collect::<Result<Vec<_>, _>>())
        .collect::<Result<_, _>>()?;
    let blackbox_gains = settings(ControllerKind::Pid, &paper::FOPDT_LOOP)?;
    let regulator_gains = settings(ControllerKind::Pid, &regulators.tangent.model)?;
    let regulator_set = regulator_controller_gains(&regulator_gains);
    // 3. Everything else. The regulators are tuned like a practitioner
    // tunes the valve where it cycles: the rule's PID, kp_p lowered by 10 %
    // at a time until the step and, separately, the ramp's hold are free of
    // a limit cycle; their loops then run at the lower factor (phase 4).
    // The longest jobs first (the regulators' ramp takes six 20 s runs),
    // so that the threads finish together.
    let mut jobs: Vec<Job> =
        ["ramp", "step"].map(|experiment| Job::Detune { set: 0, experiment, variant: "regulators", gains: regulator_set.clone() }).into();
    for (v, (variant, _)) in VARIANTS.iter().enumerate() {
        let g = identification::controller_gains(&gains[0][v]);
        for experiment in ["step", "ramp"] {
            jobs.push(Job::Physical { set: 0, experiment, variant, gains: g.clone() });
        }
        for (set, set_gains) in gains.iter().enumerate() {
            jobs.push(Job::Detune { set, experiment: "step", variant, gains: identification::controller_gains(&set_gains[v]) });
        }
    }
    for variant in ["pid", "pid_error"] {
        jobs.push(Job::Blackbox { variant, gains: identification::controller_gains(&blackbox_gains) });
    }
    for set in 0..SETS.len() {
        jobs.push(Job::Characteristic { set });
    }
    let total = jobs.len() + 2; // and the two regulator runs after the detuning
    let name = |j: &Job| match j {
        Job::Physical { set, experiment, variant, .. } => format!("{} {variant} {experiment}", SETS[*set]),
        Job::Detune { set, experiment, variant, .. } => format!("{} {variant} {experiment} limit cycle", SETS[*set]),
        Job::Blackbox { variant, .. } => format!("black box {variant}"),
        Job::Characteristic { set } => format!("{} valve characteristic", SETS[*set]),
    };
    let execute = |j: &Job| -> Result<Done, Error> {
        Ok(match j {
            Job::Physical { set, experiment, variant, gains } => {
                Done::Run(Box::new(loops::physical(&setups[*set], experiment, variant, gains)?))
            }
            Job::Detune { set, experiment, variant, gains } => {
                Done::Detuned(SETS[*set].into(), (*variant).into(), Box::new(loops::detune(&setups[*set], experiment, variant, gains)?))
            }
            Job::Blackbox { variant, gains } => Done::Run(Box::new(loops::blackbox(&blackbox_setup, variant, gains)?)),
            Job::Characteristic { set } => {
                Done::Characteristic(SETS[*set].into(), characteristic::blocked_port_pressures(&setups[*set], &characteristic::voltages())?)
            }
        })
    };
    let done = cosim::parallel::map(&jobs, threads, &execute, &|n, j, _| progress(n, total, &name(j)));
    let (mut physical, mut blackbox, mut detuning, mut characteristic) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (j, d) in jobs.iter().zip(done) {
        match (j, d?) {
            (Job::Blackbox { .. }, Done::Run(r)) => blackbox.push(*r),
            (_, Done::Run(r)) => physical.push(*r),
            (_, Done::Detuned(s, v, d)) => detuning.push((s, v, *d)),
            (_, Done::Characteristic(s, c)) => characteristic.push((s, c)),
        }
    }
    // 4. The regulators' loops at the factor found (where none ended the
    // cycle, at the last one tried).
    let mut tuned = regulator_set;
    tuned[0].1 *= regulator_factor(&detuning).unwrap_or(0.9f64.powi(40));
    let last: Vec<&str> = vec!["step", "ramp"];
    let n_first = jobs.len();
    let runs = cosim::parallel::map(&last, threads, &|e: &&str| loops::physical(&setups[0], e, "regulators", &tuned), &|n, e, _| {
        progress(n_first + n, total, &format!("{} regulators {e}", SETS[0]))
    });
    for r in runs {
        physical.push(r?);
    }
    Ok(Study { identification, gains, blackbox, blackbox_gains, regulators, regulator_gains, physical, detuning, characteristic, setups })
}

impl Study {
    pub fn physical_run(&self, variant: &str, experiment: &str) -> Option<&LoopRun> {
        self.physical.iter().find(|r| r.variant == variant && r.experiment == experiment)
    }
    /// The identification of parameter set `set` (one of [`SETS`]).
    pub fn identification_of(&self, set: &str) -> Option<&Identification> {
        SETS.iter().zip(&self.identification).find(|(s, _)| **s == set).map(|(_, i)| i)
    }
    /// The factor on the regulators' kp_p their loops run with: the lower
    /// of those found on the step and on the ramp (None: one of them ended
    /// no cycle).
    pub fn regulator_factor(&self) -> Option<f64> {
        regulator_factor(&self.detuning)
    }
    pub fn spec(&self) -> &SystemSpec {
        &self.setups[0].spec
    }
}
