//! The valve's pressure characteristic (the paper's Fig. 5): the
//! blocked-port pressures over 0–10 V. At rest no volume changes and no
//! air flows, so the pressures the pair rests at when initialization ends
//! at `u_start` = u are the blocked-port pressures at u.

use crate::Error;
use cosim::Setup;
use cosim::system::Value;

/// (u (V), p1 [Pa gauge], p2 [Pa gauge]) at each u; a voltage at which the
/// pair has no state of rest (the arm against its end) is left out.
/// (u (V), p1 (Pa), p2 (Pa)) at each voltage.
pub type Pressures = Vec<(f64, f64, f64)>;

pub fn blocked_port_pressures(setup: &Setup, voltages: &[f64]) -> Result<Pressures, Error> {
    let mut out = Vec::new();
    for &u in voltages {
        let mut sys = setup.alone("plant")?;
        sys.set("plant.u_start", &Value::si(u))?;
        sys.drive("plant.u", std::sync::Arc::new(signals::Constant(u)), cosim::Order::Value)?;
        sys.log("plant.p1", "p1")?;
        sys.log("plant.p2", "p2")?;
        // One step is enough: the state of rest is reported from the start.
        match sys.run(0.0, setup.step_size, setup.step_size) {
            Ok(trace) => out.push((u, trace.column("p1")[0], trace.column("p2")[0])),
            Err(e) if e.to_string().contains("u_start") => continue,
            Err(e) => return Err(e),
        }
    }
    Ok(out)
}

/// 0, 0.05, ... 10 V.
pub fn voltages() -> Vec<f64> {
    (0..=200).map(|k| k as f64 * 0.05).collect()
}
