//! The paper's identification (§3.1, Fig. 6a): an open-loop step of the
//! valve voltage, the angle recorded, a first-order-plus-dead-time model
//! fitted by the tangent at the inflection point and by least squares
//! (`cosim::identify`), and the Ziegler–Nichols gains from it.
//!
//! The record comes from the plant FMU (a virtual experiment), from any
//! FMU with the plant's interface (its bench proxy: the rig itself), or
//! from a user's CSV (`time (s)`, `u (V)`, `phi (rad)` or `phi (deg)`).

use crate::Error;
use cosim::identify::{self, ControllerKind, Fopdt, LeastSquares, PidSettings, Tangent, TangentOptions, ZnForm};
use cosim::system::{Order, Value};
use cosim::{Fmu, System};
use signals::{Signal, Step};
use std::sync::Arc;

/// A step response: time (s), valve voltage (V), angle (rad).
#[derive(Clone, Debug)]
pub struct Record {
    pub t: Vec<f64>,
    pub u: Vec<f64>,
    pub y: Vec<f64>,
    /// Where it came from, for the report.
    pub source: String,
}

/// An open-loop valve step: at rest at `from` V, `to` V from `t_step` on,
/// recorded up to `t_end` at communication steps `h` [V, V, s, s, s].
#[derive(Clone, Copy, Debug)]
pub struct ValveStep {
    pub from: f64,
    pub to: f64,
    pub t_step: f64,
    pub t_end: f64,
    pub h: f64,
}

/// The open-loop step on one FMU with the plant's interface: at rest at
/// `from` V (`u_start`, where the FMU has it), `output` (the sensor's
/// `phi_m`) recorded at every communication step. `parameters` (name,
/// value) are set where the FMU has them (a proxy has none of the plant's).
pub fn valve_step(fmu: &Fmu, parameters: &[(String, Value)], output: &str, test: ValveStep) -> Result<Record, Error> {
    let ValveStep { from, to, t_step, t_end, h } = test;
    let mut sys = System::new();
    sys.add("plant", fmu)?;
    for (name, v) in parameters {
        if fmu.md.variable(name).is_some() {
            sys.set(&format!("plant.{name}"), v)?;
        }
    }
    if fmu.md.variable("u_start").is_some() {
        sys.set("plant.u_start", &Value::si(from))?;
    }
    let step: Arc<dyn Signal> = Arc::new(Step { from, to, t0: t_step });
    sys.drive("plant.u", Arc::clone(&step), Order::Value)?;
    sys.log(&format!("plant.{output}"), "y")?;
    sys.log_signal(step, "u", "V");
    let trace = sys.run(0.0, t_end, h)?;
    Ok(Record {
        u: trace.column("u").to_vec(),
        y: trace.column("y").to_vec(),
        t: trace.time,
        source: format!("{} ({}), {from} V -> {to} V at {t_step} s", fmu.model_identifier(), fmu.path.display()),
    })
}

/// The same experiment for the two pressure regulators (plant `valve` =
/// 2): at rest with both muscles at `p_mean` (gauge), the commands
/// p_mean ± dp/2 from `t_step` on, recorded up to `t_end` [Pa, Pa, s, s, s].
#[derive(Clone, Copy, Debug)]
pub struct RegulatorStep {
    pub p_mean: f64,
    pub dp: f64,
    pub t_step: f64,
    pub t_end: f64,
    pub h: f64,
}

/// The regulators' open-loop step on the plant FMU; the record's input is
/// the pressure difference p1_cmd − p2_cmd (Pa).
pub fn regulator_step(fmu: &Fmu, parameters: &[(String, Value)], test: RegulatorStep) -> Result<Record, Error> {
    let RegulatorStep { p_mean, dp, t_step, t_end, h } = test;
    let mut sys = System::new();
    sys.add("plant", fmu)?;
    for (name, v) in parameters {
        sys.set(&format!("plant.{name}"), v)?;
    }
    sys.set("plant.valve", &Value::si(2.0))?;
    // At rest at the mean pressure, so the record before the step is flat.
    sys.set("plant.p_start", &Value::si(p_mean))?;
    let p1: Arc<dyn Signal> = Arc::new(Step { from: p_mean, to: p_mean + 0.5 * dp, t0: t_step });
    let p2: Arc<dyn Signal> = Arc::new(Step { from: p_mean, to: p_mean - 0.5 * dp, t0: t_step });
    sys.drive("plant.p1_cmd", p1, Order::Value)?;
    sys.drive("plant.p2_cmd", p2, Order::Value)?;
    sys.log("plant.phi_m", "y")?;
    sys.log_signal(Arc::new(Step { from: 0.0, to: dp, t0: t_step }), "dp", "Pa");
    let trace = sys.run(0.0, t_end, h)?;
    Ok(Record {
        u: trace.column("dp").to_vec(),
        y: trace.column("y").to_vec(),
        t: trace.time,
        source: format!(
            "{} (two regulators), dp 0 -> {} bar around {} bar at {t_step} s",
            fmu.model_identifier(),
            dp * 1e-5,
            p_mean * 1e-5
        ),
    })
}

/// A step response a user recorded: columns `time [s]`, `u [V]` and
/// `phi [rad]` or `phi [deg]` (checked by `cosim::recorded`).
pub fn from_csv(path: &std::path::Path) -> Result<Record, Error> {
    let r = cosim::recorded::Recorded::read(path, Some(("time", "s")))?;
    let u = r.column("u")?.to_vec();
    if r.unit("u") != Some("V") {
        return Err(Error::Invalid(format!("{}: the column `u` must be in V, not `{}`", r.source, r.unit("u").unwrap_or(""))));
    }
    let scale = match r.unit("phi") {
        Some("rad") => 1.0,
        Some("deg") => std::f64::consts::PI / 180.0,
        other => {
            return Err(Error::Invalid(format!("{}: the column `phi` must be in rad or deg, not `{}`", r.source, other.unwrap_or(""))));
        }
    };
    let y = r.column("phi")?.iter().map(|x| x * scale).collect();
    Ok(Record { t: r.time.clone(), u, y, source: r.source.clone() })
}

/// Both fits of one record.
#[derive(Clone, Debug)]
pub struct Identification {
    pub record: Record,
    pub step: identify::Step,
    pub tangent: Tangent,
    pub least_squares: LeastSquares,
}

impl Identification {
    /// T0/T of the tangent fit, the ratio the paper's validity range is about.
    pub fn ratio(&self) -> f64 {
        self.tangent.model.t0 / self.tangent.model.t
    }
}

pub fn identify(record: Record) -> Result<Identification, Error> {
    let what = |e: identify::IdentifyError| cosim::Error::from(e).within(record.source.clone());
    let step = identify::detect_step(&record.t, &record.u).map_err(what)?;
    let tangent = identify::tangent(&record.t, &record.u, &record.y, step, TangentOptions::default()).map_err(what)?;
    let least_squares = identify::least_squares(&record.t, &record.u, &record.y, step, tangent.model).map_err(what)?;
    Ok(Identification { record, step, tangent, least_squares })
}

pub const KINDS: [(ControllerKind, &str); 3] = [(ControllerKind::P, "P"), (ControllerKind::Pi, "PI"), (ControllerKind::Pid, "PID")];
pub const FORMS: [(ZnForm, &str); 2] = [(ZnForm::AstromHagglund, "paper (Ti = 3 T0)"), (ZnForm::Original1942, "1942 (Ti = 3.33 T0)")];

/// The Ziegler–Nichols settings of `m` for P, PI, PID in both forms.
pub fn tables(m: &Fopdt) -> Vec<(&'static str, &'static str, PidSettings)> {
    let mut out = Vec::new();
    for (form, form_label) in FORMS {
        for (kind, label) in KINDS {
            if let Some(s) = identify::ziegler_nichols(m, kind, form) {
                out.push((label, form_label, s));
            }
        }
    }
    out
}

/// The controller FMU's parameters for one setting (gains it does not use
/// are left at their defaults).
pub fn controller_gains(s: &PidSettings) -> Vec<(String, f64)> {
    let mut g = vec![("kp".to_owned(), s.kp)];
    if let Some(ti) = s.ti {
        g.push(("Ti".to_owned(), ti));
    }
    if let Some(td) = s.td {
        g.push(("Td".to_owned(), td));
    }
    g
}
