//! The whole study of the report, its runs in parallel on both loops.

use crate::Error;
use crate::stiffness::{self, Mean, Measure, Stiffness};
use crate::torque::{self, Condition, Sweep};
use crate::tracking::{self, TrackRun};
use cosim::metrics::FrequencyPoint;
use cosim::{Setup, Trace};

pub struct Study {
    /// Per joint and condition, in the order of Condition::ALL.
    pub sweeps: Vec<Sweep>,
    /// Every TCP experiment and the joint experiment under every variant.
    pub tracking: Vec<TrackRun>,
    /// Per joint, mode 1 and then mode 2 at each fixed mean.
    pub stiffness: Vec<Stiffness>,
    /// K_P of the controller's defaults (1/s^2).
    pub k_p: f64,
    /// The TCP loop and the joint-space loop.
    pub tcp: Setup,
    pub joints: Setup,
}

enum Job {
    Torque { joint: usize, condition: Condition, f: f64 },
    Tcp { experiment: &'static str, variant: &'static str },
    Joint { variant: &'static str },
    Stiffness { joint: usize, mean: Mean, measure: Measure },
}

enum Done {
    Point(FrequencyPoint),
    Track(TrackRun),
    Stiffness(Trace),
}

fn name(j: &Job) -> String {
    match j {
        Job::Torque { joint, condition, f } => format!("torque loop, joint {joint}, {}, {f} Hz", condition.label()),
        Job::Tcp { experiment, variant } => format!("{experiment}, {variant}"),
        Job::Joint { variant } => format!("joint 2 over 10 deg, {variant}"),
        Job::Stiffness { joint, mean, measure } => format!("stiffness, joint {joint}, {}, {measure:?}", mean.label()),
    }
}

/// Runs the study on `threads` threads; `progress(n, total, name)` after each job.
pub fn run(dist: &std::path::Path, threads: usize, progress: &(dyn Fn(usize, usize, &str) + Sync)) -> Result<Study, Error> {
    let tcp = crate::setup(dist)?;
    let joints = crate::joints_setup(dist)?;
    let mut jobs = Vec::new();
    // The longest runs first, so that the threads finish together.
    for variant in tracking::VARIANTS {
        for experiment in tracking::TCP_EXPERIMENTS {
            jobs.push(Job::Tcp { experiment, variant });
        }
        jobs.push(Job::Joint { variant });
    }
    for joint in [1, 2] {
        for mean in Mean::all() {
            for measure in Measure::ALL {
                jobs.push(Job::Stiffness { joint, mean, measure });
            }
        }
        for condition in Condition::ALL {
            for f in torque::FREQUENCIES {
                jobs.push(Job::Torque { joint, condition, f });
            }
        }
    }
    let total = jobs.len();
    let done = cosim::parallel::map(
        &jobs,
        threads,
        &|j: &Job| -> Result<Done, Error> {
            Ok(match j {
                Job::Torque { joint, condition, f } => Done::Point(torque::point(&joints, *joint, *condition, *f)?),
                Job::Tcp { experiment, variant } => Done::Track(tracking::tcp(&tcp, experiment, variant)?),
                Job::Joint { variant } => Done::Track(tracking::joints(&joints, variant)?),
                Job::Stiffness { joint, mean, measure } => Done::Stiffness(stiffness::run(&joints, *joint, *mean, *measure)?),
            })
        },
        &|n, j, _| progress(n, total, &name(j)),
    );
    let mut sweeps: Vec<Sweep> = Vec::new();
    let mut tracks = Vec::new();
    let mut stiff: Vec<(usize, Mean, stiffness::Runs)> = Vec::new();
    for (j, d) in jobs.iter().zip(done) {
        match (j, d.map_err(|e| Error::Invalid(format!("{}: {e}", name(j))))?) {
            (Job::Torque { joint, condition, .. }, Done::Point(p)) => {
                match sweeps.iter_mut().find(|s| s.joint == *joint && s.condition == *condition) {
                    Some(s) => s.points.push(p),
                    None => sweeps.push(Sweep { joint: *joint, condition: *condition, points: vec![p] }),
                }
            }
            (_, Done::Track(r)) => tracks.push(r),
            (Job::Stiffness { joint, mean, measure }, Done::Stiffness(t)) => {
                match stiff.iter_mut().find(|(a, b, _)| a == joint && b == mean) {
                    Some((_, _, v)) => v.push((*measure, t)),
                    None => stiff.push((*joint, *mean, vec![(*measure, t)])),
                }
            }
            _ => return Err(Error::Invalid("a job returned the wrong kind of result".into())),
        }
    }
    let stiffness = stiff.into_iter().map(|(j, m, t)| stiffness::measure(j, m, t)).collect::<Result<Vec<_>, _>>()?;
    let (k_p, _) = torque::gains(&joints)?;
    Ok(Study { sweeps, tracking: tracks, stiffness, k_p, tcp, joints })
}

impl Study {
    pub fn track(&self, experiment: &str, variant: &str) -> Option<&TrackRun> {
        self.tracking.iter().find(|r| r.experiment == experiment && r.variant == variant)
    }
    pub fn sweep(&self, joint: usize, condition: Condition) -> Option<&Sweep> {
        self.sweeps.iter().find(|s| s.joint == joint && s.condition == condition)
    }
    /// Whether mode 1 comes out stiffest of every choice on `joint` in all
    /// three measures.
    pub fn max_stiffness_is_stiffest(&self, joint: usize) -> bool {
        let of: Vec<&Stiffness> = self.stiffness.iter().filter(|s| s.joint == joint).collect();
        let Some(m1) = of.iter().find(|s| s.mean == Mean::MaxStiffness) else {
            return false;
        };
        of.iter()
            .filter(|s| s.mean != Mean::MaxStiffness)
            .all(|s| m1.k_early() > s.k_early() && m1.k_pulse() > s.k_pulse() && m1.k_static() > s.k_static())
    }
}
