//! Tracking: joint 2 alone over 10 deg (the joint-space loop), and the TCP
//! on circles and a line (the TCP loop), each under a declared variant:
//! the two mean-pressure choices and the three ways of putting a force
//! proportional to the pressure into the loop. Errors: the TCP's distance
//! from its reference (m), the joints' reference minus angle (rad).

use crate::Error;
use cosim::metrics;
use cosim::{Setup, Trace};
use two_link::{Elbow, Kinematics};

/// The TCP experiments of systems/hildebrandt2005.toml and the joint one
/// of systems/hildebrandt2005-joints.toml.
pub const TCP_EXPERIMENTS: [&str; 3] = ["circle_025", "circle_05", "line"];
pub const JOINT_EXPERIMENT: &str = "joint2";
/// The variants run on every experiment (both declarations have them).
pub const VARIANTS: [&str; 5] = ["max_stiffness", "fixed_mean", "plant_proportional", "controller_proportional", "both_proportional"];
/// The circles are judged once their speed has risen (t0 + duration of the declaration).
pub const CIRCLE_SPIN_UP: f64 = 1.0;

#[derive(Clone, Debug)]
pub struct TrackRun {
    pub experiment: String,
    pub variant: String,
    /// time, x_ref, y_ref, x_tcp, y_tcp, q1_ref, q2_ref, q1, q2, p1..p4, p1_d..p4_d, p_mean1, p_mean2.
    pub trace: Trace,
}

fn logged<'a>(run: cosim::Run<'a>) -> cosim::Run<'a> {
    let mut run = run.log("plant.x_tcp", "x_tcp").log("plant.y_tcp", "y_tcp").log("plant.q1", "q1").log("plant.q2", "q2");
    for i in 1..=4 {
        run = run.log(&format!("plant.p{i}"), &format!("p{i}")).log(&format!("controller.p{i}_d"), &format!("p{i}_d"));
    }
    run.log("controller.p_mean1", "p_mean1").log("controller.p_mean2", "p_mean2")
}

/// A TCP experiment under a variant.
pub fn tcp(setup: &Setup, experiment: &str, variant: &str) -> Result<TrackRun, Error> {
    let run = setup
        .run(experiment)?
        .variant(variant)?
        .log("path.x_ref", "x_ref")
        .log("path.y_ref", "y_ref")
        .log("path.q1_ref", "q1_ref")
        .log("path.q2_ref", "q2_ref");
    let trace = logged(run).execute()?;
    Ok(TrackRun { experiment: experiment.into(), variant: variant.into(), trace })
}

/// The joint experiment under a variant; its TCP reference is the forward
/// kinematics of the joint references.
pub fn joints(setup: &Setup, variant: &str) -> Result<TrackRun, Error> {
    let run = setup.run(JOINT_EXPERIMENT)?.variant(variant)?.log("q1_ref", "q1_ref").log("q2_ref", "q2_ref");
    let mut trace = logged(run).execute()?;
    let k = Kinematics::new(&crate::H.links, Elbow::Positive);
    let (x, y): (Vec<f64>, Vec<f64>) =
        trace.column("q1_ref").iter().zip(trace.column("q2_ref")).map(|(a, b)| k.tcp([*a, *b])).map(|p| (p[0], p[1])).unzip();
    trace.labels.extend(["x_ref".to_owned(), "y_ref".to_owned()]);
    trace.units.extend(["m".to_owned(), "m".to_owned()]);
    trace.columns.extend([x, y]);
    Ok(TrackRun { experiment: JOINT_EXPERIMENT.into(), variant: variant.into(), trace })
}

/// RMS and maximum of a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Errors {
    pub rms: f64,
    pub max: f64,
}

impl TrackRun {
    /// Where the errors are judged from: after a circle's spin-up, else from 0.
    pub fn from(&self) -> f64 {
        if self.experiment.starts_with("circle") { CIRCLE_SPIN_UP } else { 0.0 }
    }

    fn errors(&self, e: &[f64]) -> Errors {
        let (t, from) = (&self.trace.time, self.from());
        Errors { rms: metrics::rms_from(t, e, from), max: metrics::max_abs_from(t, e, from) }
    }

    /// The TCP's distance from its reference at every sample (m).
    pub fn tcp_error(&self) -> Vec<f64> {
        let c = |n| self.trace.column(n);
        (0..self.trace.time.len()).map(|k| (c("x_tcp")[k] - c("x_ref")[k]).hypot(c("y_tcp")[k] - c("y_ref")[k])).collect()
    }

    /// Joint j's reference minus angle at every sample (rad).
    pub fn joint_error(&self, j: usize) -> Vec<f64> {
        let (r, q) = (self.trace.column(&format!("q{j}_ref")), self.trace.column(&format!("q{j}")));
        r.iter().zip(q).map(|(a, b)| a - b).collect()
    }

    pub fn tcp_errors(&self) -> Errors {
        self.errors(&self.tcp_error())
    }

    pub fn joint_errors(&self, j: usize) -> Errors {
        self.errors(&self.joint_error(j))
    }

    /// The lowest and the highest pressure reference of the run (Pa).
    pub fn p_d_range(&self) -> (f64, f64) {
        (1..=4)
            .flat_map(|i| self.trace.column(&format!("p{i}_d")).iter().copied())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)))
    }
}
