//! TcpPath as an FMI model: after fmi2DoStep(t, h) the outputs are the path
//! at t + h mapped to joint space; during and right after initialization,
//! at the start time. No state: every output is a closed form of the time.

use crate::path::Path;
use crate::variables::*;
use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
use std::path::Path as FsPath;
use two_link::{Elbow, Kinematics, Reach};

pub static INFO: ModelInfo = ModelInfo {
    ..ModelInfo::new(
        "TcpPath",
        "Cartesian path of a two-link arm's tool centre point (hold, straight line, circle) mapped through the inverse \
         kinematics to joint references with exact first and second derivatives",
        &VARIABLES,
        UNITS,
    )
};

/// How close to stretched or folded the path may come: |cos θ2| ≤ 1 − 1e-6
/// (|sin θ2| ≥ 1.4e-3), so that the joint speeds stay finite.
const SINGULAR_MARGIN: f64 = 1e-6;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TcpPathModel {
    built: Option<(Path, Kinematics)>,
}

fn build(v: &Values) -> Result<(Path, Kinematics), ModelError> {
    let point = |x, y| [v.real(x), v.real(y)];
    let path = match v.integer(PATH) {
        HOLD => Path::Hold { a: point(X_A, Y_A) },
        LINE => Path::Line { a: point(X_A, Y_A), b: point(X_B, Y_B), t0: v.real(T0), duration: v.real(DURATION) },
        CIRCLE => Path::Circle {
            centre: point(X_C, Y_C),
            radius: v.real(RADIUS),
            frequency: v.real(FREQUENCY),
            phase: v.real(PHASE),
            t0: v.real(T0),
            duration: v.real(DURATION),
        },
        k => return Err(ModelError::parameter("path", f64::from(k), "must be 1 (hold), 2 (line) or 3 (circle)")),
    };
    let elbow = Elbow::from_parameter(v.integer(ELBOW))
        .ok_or_else(|| ModelError::parameter("elbow", f64::from(v.integer(ELBOW)), "must be +1 or -1"))?;
    let kin = Kinematics { l1: v.real(L1), l2: v.real(L2), q1_neutral: v.real(Q1_NEUTRAL), q2_neutral: v.real(Q2_NEUTRAL), elbow };
    // Every point within reach and away from the singular poses: check the
    // extreme distances from joint 1 (cos θ2 is monotone in the distance).
    let (lo, hi) = path.distances();
    let cos2 = |d: f64| (d * d - kin.l1 * kin.l1 - kin.l2 * kin.l2) / (2.0 * kin.l1 * kin.l2);
    for (d, what) in [(lo, "nearest"), (hi, "farthest")] {
        let c = cos2(d);
        if c.is_nan() || c.abs() > 1.0 - SINGULAR_MARGIN {
            let (min, max) = kin.reach();
            let name = match path {
                Path::Hold { .. } => "x_a",
                Path::Line { .. } => "x_b",
                Path::Circle { .. } => "radius",
            };
            let value = match path {
                Path::Hold { a } => a[0],
                Path::Line { b, .. } => b[0],
                Path::Circle { radius, .. } => radius,
            };
            return Err(ModelError::parameter(
                name,
                value,
                &format!(
                    "the path's {what} point lies {d} m from joint 1; the arm (l1 = {}, l2 = {}) reaches {min} to {max} m and \
                     is singular at both ends, so the path must stay strictly between them",
                    kin.l1, kin.l2
                ),
            ));
        }
    }
    Ok((path, kin))
}

fn write(v: &mut Values, path: &Path, kin: &Kinematics, t: f64) -> Result<(), Reach> {
    let p = path.at(t);
    let j = kin.path(&p)?;
    for i in 0..2 {
        v.set_real(Q_REF[i], j.q[i]);
        v.set_real(DQ_REF[i], j.dq[i]);
        v.set_real(DDQ_REF[i], j.ddq[i]);
    }
    v.set_real(X_REF, p.pos[0]);
    v.set_real(Y_REF, p.pos[1]);
    Ok(())
}

impl Model for TcpPathModel {
    fn info(_: Option<&FsPath>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }
    fn new(_: &'static ModelInfo, _: Option<&FsPath>) -> Self {
        TcpPathModel { built: None }
    }
    fn validate(&self, v: &Values) -> Result<(), ModelError> {
        build(v).map(|_| ())
    }
    fn update_initial(&mut self, v: &mut Values, time: f64) {
        if let Ok((path, kin)) = build(v) {
            self.built = Some((path, kin));
            // Validated: every point of the path is reachable.
            let _ = write(v, &path, &kin, time);
        }
    }
    fn initialize(&mut self, v: &mut Values, e: &Experiment) -> Result<(), ModelError> {
        let (path, kin) = build(v)?;
        self.built = Some((path, kin));
        write(v, &path, &kin, e.start_time).map_err(|r| ModelError::Error(format!("at t = {}: {r}", e.start_time)))
    }
    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let Some((path, kin)) = self.built else {
            return Err(ModelError::Error("stepped before initialization".into()));
        };
        write(v, &path, &kin, t + h).map_err(|r| ModelError::Discard(format!("at t = {}: {r}", t + h)))
    }
    fn save(&self, _: &mut StateWriter<'_>) {}
    fn restore(&mut self, _: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        if !restored.initialized {
            return Ok(()); // initialization builds the path
        }
        self.built = Some(build(v).map_err(|e| {
            SnapshotError::Rejected(match e {
                ModelError::Error(m) | ModelError::Discard(m) | ModelError::Warning(m) => m,
            })
        })?);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EXP: Experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None };

    #[test]
    fn declaration_follows_the_rules() {
        fmi2_slave::variables::check_declaration(&VARIABLES, UNITS).unwrap();
    }

    #[test]
    fn the_default_hold_is_the_neutral_pose() {
        let mut v = Values::at_start(&VARIABLES);
        let mut m = TcpPathModel::new(&INFO, None);
        m.initialize(&mut v, &EXP).unwrap();
        for vr in Q_REF.iter().chain(&DQ_REF).chain(&DDQ_REF) {
            assert!(v.real(*vr).abs() < 1e-12, "{vr}: {}", v.real(*vr));
        }
    }

    #[test]
    fn the_circle_maps_back_onto_itself() {
        let mut v = Values::at_start(&VARIABLES);
        v.set_integer(PATH, CIRCLE);
        let mut m = TcpPathModel::new(&INFO, None);
        m.initialize(&mut v, &EXP).unwrap();
        let (_, kin) = m.built.unwrap();
        for k in 0..3000 {
            m.do_step(&mut v, k as f64 * 1e-3, 1e-3).unwrap();
            let tcp = kin.tcp([v.real(Q_REF[0]), v.real(Q_REF[1])]);
            assert!((tcp[0] - v.real(X_REF)).abs() < 1e-12 && (tcp[1] - v.real(Y_REF)).abs() < 1e-12);
            let r = (v.real(X_REF) + 0.42).hypot(v.real(Y_REF) - 0.5);
            assert!((r - 0.02).abs() < 1e-12);
        }
    }

    #[test]
    fn a_path_out_of_reach_is_refused_by_name() {
        let mut v = Values::at_start(&VARIABLES);
        v.set_integer(PATH, LINE);
        v.set_real(X_B, 1.0);
        let e = build(&v).unwrap_err();
        assert!(matches!(&e, ModelError::Error(m) if m.contains("`x_b`") && m.contains("reaches")), "{e:?}");
        v.set_integer(PATH, CIRCLE);
        v.set_real(RADIUS, 0.5);
        assert!(matches!(build(&v), Err(ModelError::Error(m)) if m.contains("`radius`")));
        v.set_integer(ELBOW, 0);
        v.set_real(RADIUS, 0.02);
        assert!(matches!(build(&v), Err(ModelError::Error(m)) if m.contains("`elbow`")));
    }
}
