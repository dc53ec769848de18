//! The proxy's interface: the plant's Real inputs and outputs, unchanged
//! (names, units, start values), followed by the proxy's own variables. The
//! packager builds it from the plant's declaration ([`proxy_info`]); the
//! proxy binary reads it back from the modelDescription.xml that comes with
//! it, so one binary serves every plant.

use fmi2_slave::variables::{Causality, Kind};
use fmi2_slave::{ModelInfo, Unit, Variable, si};

/// The proxy's own variables, after the plant's.
pub const LOST_PACKETS: &str = "lost_packets";
pub const BENCH_IP: [&str; 4] = ["bench_ip_a", "bench_ip_b", "bench_ip_c", "bench_ip_d"];
pub const BENCH_PORT: &str = "bench_port";
pub const TIMEOUT: &str = "timeout";
pub const MAX_LOST: &str = "max_lost";
pub const RETRIES: &str = "retries";
pub const STALE_REPLIES: &str = "stale_replies";

const fn octet(name: &'static str, v: f64) -> Variable {
    Variable::integer(0, name).parameter(v).range(0.0, 255.0).describe("Octet of the bench's IPv4 address (a.b.c.d)")
}

/// The proxy's own variables (value references are assigned when appended).
const OWN: [Variable; 10] = [
    Variable::integer(0, LOST_PACKETS)
        .output()
        .describe("Steps since initialization without a valid reply within timeout (their outputs held the last values)"),
    octet(BENCH_IP[0], 127.0),
    octet(BENCH_IP[1], 0.0),
    octet(BENCH_IP[2], 0.0),
    octet(BENCH_IP[3], 1.0),
    Variable::integer(0, BENCH_PORT).parameter(50400.0).range(1.0, 65535.0).describe("UDP port of the bench"),
    Variable::real(0, TIMEOUT)
        .parameter(0.1)
        .range(1e-4, 10.0)
        .unit("s")
        .display("ms")
        .describe("How long a step waits for the bench's reply, retransmissions included"),
    Variable::integer(0, MAX_LOST)
        .parameter(10.0)
        .range(1.0, 1e6)
        .describe("Lost steps in a row after which the step fails with fmi2Discard"),
    Variable::integer(0, RETRIES)
        .parameter(2.0)
        .range(0.0, 10.0)
        .describe("Retransmissions of a step's request within its timeout, at evenly spaced instants"),
    Variable::integer(0, STALE_REPLIES)
        .output()
        .describe("Replies discarded since initialization: of another session or step (duplicated, reordered, late)"),
];

fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// The interface of `<Plant>Proxy` for a plant: its Real inputs and outputs
/// numbered before its first other variable, with their attributes, then the
/// proxy's own variables, then the inputs and outputs the plant numbers
/// later (added after its parameters, such as `tau_load`): value references
/// are a contract, so a plant's new input never renumbers the proxy's own
/// variables. Fails if the
/// plant has an input or output of another type, or a variable with one of
/// the proxy's own names. Strings are leaked (called once per plant by the
/// packager).
pub fn proxy_info(plant: &ModelInfo) -> Result<&'static ModelInfo, String> {
    let mut vars: Vec<Variable> = Vec::new();
    let io = |v: &&Variable| matches!(v.causality, Causality::Input | Causality::Output);
    let first_other = plant.variables.iter().position(|v| !io(&v)).unwrap_or(plant.variables.len());
    let (leading, later): (Vec<&Variable>, Vec<&Variable>) = plant.variables.iter().filter(io).partition(|v| (v.vr as usize) < first_other);
    let plant_io = |vars: &mut Vec<Variable>, list: &[&Variable]| -> Result<(), String> {
        for v in list {
            if v.kind != Kind::Real {
                return Err(format!(
                    "{}: `{}` is a {} {}; the bench protocol carries Real values only",
                    plant.model_identifier,
                    v.name,
                    v.kind.name(),
                    v.causality.name()
                ));
            }
            if OWN.iter().any(|o| o.name == v.name) {
                return Err(format!("{}: `{}` is also a variable of the proxy", plant.model_identifier, v.name));
            }
            let mut p = **v;
            p.vr = vars.len() as u32;
            p.description = leak(format!("{} (from the bench)", v.description));
            vars.push(p);
        }
        Ok(())
    };
    plant_io(&mut vars, &leading)?;
    for o in OWN {
        let mut p = o;
        p.vr = vars.len() as u32;
        vars.push(p);
    }
    plant_io(&mut vars, &later)?;
    let mut units: Vec<Unit> = plant.units.to_vec();
    if !units.iter().any(|u| u.name == si::S.name) {
        units.push(si::S);
    }
    Ok(Box::leak(Box::new(ModelInfo {
        model_identifier: leak(format!("{}Proxy", plant.model_identifier)),
        description: leak(format!("The {} interface answered by a test bench over UDP (hardware in the loop)", plant.model_identifier)),
        author: plant.author,
        copyright: plant.copyright,
        license: plant.license,
        variables: Box::leak(vars.into_boxed_slice()),
        units: Box::leak(units.into_boxed_slice()),
        default_start_time: plant.default_start_time,
        default_stop_time: plant.default_stop_time,
        default_step_size: plant.default_step_size,
        can_interpolate_inputs: false,
        outputs_depend_on_inputs: false,
    })))
}

/// Where the proxy finds what it needs in an interface built by
/// [`proxy_info`] (the value references of the proxy's variables).
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    pub inputs: Vec<u32>,
    pub outputs: Vec<u32>,
    pub lost_packets: u32,
    pub bench_ip: [u32; 4],
    pub bench_port: u32,
    pub timeout: u32,
    pub max_lost: u32,
    pub retries: u32,
    pub stale_replies: u32,
}

impl Layout {
    pub fn of(info: &ModelInfo) -> Result<Layout, String> {
        let find = |name: &str| info.variable(name).map(|v| v.vr).ok_or(format!("the proxy's interface has no `{name}`"));
        let own = |v: &&Variable| OWN.iter().any(|o| o.name == v.name);
        let plant = || info.variables.iter().filter(|v| !own(v) && v.kind == Kind::Real);
        Ok(Layout {
            inputs: plant().filter(|v| v.causality == Causality::Input).map(|v| v.vr).collect(),
            outputs: plant().filter(|v| v.causality == Causality::Output).map(|v| v.vr).collect(),
            lost_packets: find(LOST_PACKETS)?,
            bench_ip: [find(BENCH_IP[0])?, find(BENCH_IP[1])?, find(BENCH_IP[2])?, find(BENCH_IP[3])?],
            bench_port: find(BENCH_PORT)?,
            timeout: find(TIMEOUT)?,
            max_lost: find(MAX_LOST)?,
            retries: find(RETRIES)?,
            stale_replies: find(STALE_REPLIES)?,
        })
    }
}
