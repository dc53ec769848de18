//! The FMU under test: unpacked, its binary loaded with all 34 functions,
//! its variables read from its model description. A `<Plant>Proxy` FMU
//! gets a bench emulator (the plant FMU beside it in the same folder) in a
//! thread, and the parameters that connect the two are pinned: the
//! fuzzers never change them, so the proxy always has a bench to talk to.

use crate::error::Error;
use fmi2_host::Fmu;
use fmi2_host::ffi::raw::{Array, Callbacks, InstantiateArgs, RawApi, RawInstance, Target};
use fmi2_schema::c_api::fmi2CoSimulation;
use fmi2_schema::model_description::Type;
use std::ffi::CString;
use std::net::UdpSocket;
use std::path::Path;
use std::time::Duration;

#[derive(Clone, Debug)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub kind: Type,
    pub causality: String,
    pub variability: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Var {
    /// Whether the standard lets this variable be set in `state`
    /// (FMI 2.0 §4.2.4 and the variability table of §2.2.7): parameters
    /// and inputs before and during initialization, afterwards inputs and
    /// tunable parameters only.
    pub fn settable(&self, initialized: bool) -> bool {
        match self.causality.as_str() {
            "input" => true,
            "parameter" => !initialized || self.variability == "tunable",
            _ => false,
        }
    }
}

/// The value the harness keeps a pinned parameter at.
#[derive(Clone, Copy, Debug)]
pub enum Pinned {
    Integer(i32),
    Real(f64),
}

pub struct Subject {
    pub name: String,
    /// The .fmu as given on the command line (for replay commands).
    pub path: std::path::PathBuf,
    /// Keeps the unpacked folder (resources) alive while instances run.
    _unpacked: Fmu,
    /// The binary's function table (the one the unpacked FMU loaded).
    pub api: std::sync::Arc<RawApi>,
    pub guid: CString,
    pub resources: CString,
    pub vars: Vec<Var>,
    pub categories: Vec<CString>,
    pub pinned: Vec<(u32, Pinned)>,
    /// Calls may wait this long on purpose (a proxy waiting for its bench).
    pub designed_wait: Duration,
    /// Whether a restored state steps to the same values (not for a proxy,
    /// whose values come from a bench that is not restored).
    pub deterministic: bool,
    pub interpolates: bool,
    pub max_output_derivative_order: i32,
    pub directional: bool,
    pub step: f64,
}

impl Subject {
    pub fn load(path: &Path) -> Result<Subject, Error> {
        let fmu = Fmu::load(path)?;
        let cs = fmu.md.co_simulation.clone().ok_or_else(|| Error::Invalid(format!("{}: not a co-simulation FMU", path.display())))?;
        let api = std::sync::Arc::clone(fmu.api());
        let vars = fmu
            .md
            .variables()
            .iter()
            .map(|v| Var {
                name: v.name.clone(),
                vr: v.value_reference,
                kind: v.kind(),
                causality: v.causality.clone(),
                variability: v.variability.clone(),
                min: v.real.as_ref().and_then(|r| r.min).or(v.integer.as_ref().and_then(|i| i.min.map(f64::from))),
                max: v.real.as_ref().and_then(|r| r.max).or(v.integer.as_ref().and_then(|i| i.max.map(f64::from))),
            })
            .collect::<Vec<_>>();
        let categories =
            fmu.md.log_categories.iter().flat_map(|c| c.categories.iter()).filter_map(|c| CString::new(c.name.as_str()).ok()).collect();
        let text = |s: &str| CString::new(s);
        let mut subject = Subject {
            name: cs.model_identifier.clone(),
            path: path.to_path_buf(),
            guid: text(&fmu.md.guid)?,
            resources: text(&fmu.resource_uri())?,
            pinned: Vec::new(),
            designed_wait: Duration::ZERO,
            deterministic: true,
            interpolates: cs.can_interpolate_inputs,
            max_output_derivative_order: cs.max_output_derivative_order as i32,
            directional: cs.provides_directional_derivative,
            step: fmu.md.default_experiment.as_ref().and_then(|d| d.step_size).unwrap_or(1e-3),
            vars,
            categories,
            api,
            _unpacked: fmu,
        };
        if let Some(port) = subject.var("bench_port").map(|v| v.vr) {
            subject.attach_bench(path, port)?;
        }
        Ok(subject)
    }

    pub fn var(&self, name: &str) -> Option<&Var> {
        self.vars.iter().find(|v| v.name == name)
    }

    pub fn is_pinned(&self, vr: u32) -> bool {
        self.pinned.iter().any(|(p, _)| *p == vr)
    }

    /// Starts the bench emulator of a proxy and pins the proxy to it.
    fn attach_bench(&mut self, path: &Path, port_vr: u32) -> Result<(), Error> {
        let plant_name = self
            .name
            .strip_suffix("Proxy")
            .ok_or_else(|| Error::Invalid(format!("{}: has bench_port but is no <Plant>Proxy", self.name)))?;
        let plant_path = path.with_file_name(format!("{plant_name}.fmu"));
        let plant = Fmu::load(&plant_path).map_err(|e| Error::from(e).within(format!("the bench of {}", self.name)))?;
        let socket = UdpSocket::bind("127.0.0.1:0").map_err(|e| Error::Invalid(format!("bench socket: {e}")))?;
        let port = socket.local_addr().map_err(|e| Error::Invalid(e.to_string()))?.port();
        std::thread::spawn(move || {
            let options = cosim::bench::BenchOptions { idle_exit: Duration::from_secs(24 * 3600), ..Default::default() };
            // The plant may refuse what the fuzzer sends through the proxy;
            // the bench then starts over with a fresh plant instance.
            while cosim::bench::serve(&plant, &[], &socket, &options).is_err() {}
        });
        self.pinned.push((port_vr, Pinned::Integer(i32::from(port))));
        for (name, octet) in ["bench_ip_a", "bench_ip_b", "bench_ip_c", "bench_ip_d"].into_iter().zip([127, 0, 0, 1]) {
            if let Some(v) = self.var(name) {
                self.pinned.push((v.vr, Pinned::Integer(octet)));
            }
        }
        // The proxy waits for a lost reply as long as its timeout says, by
        // design: pinned at 0.02 s where the fuzzers set parameters; a
        // mutated state may hold any timeout in range, so the states fuzzer
        // allows that much longer calls.
        if let Some((vr, max)) = self.var("timeout").map(|v| (v.vr, v.max)) {
            self.pinned.push((vr, Pinned::Real(0.02)));
            self.designed_wait = Duration::from_secs_f64(max.unwrap_or(10.0));
        }
        self.deterministic = false;
        Ok(())
    }

    /// The arguments of a valid fmi2Instantiate.
    pub fn valid_args(&self) -> InstantiateArgs<'_> {
        InstantiateArgs {
            name: Some(c"fuzz"),
            fmu_type: fmi2CoSimulation,
            guid: Some(&self.guid),
            resources: Some(&self.resources),
            callbacks: Callbacks::Collecting,
            logging: false,
        }
    }

    /// Sets the pinned parameters (after instantiation and reset).
    pub fn pin(&self, inst: &mut RawInstance<'_>) -> Result<(), Error> {
        for (vr, value) in &self.pinned {
            let st = match value {
                Pinned::Integer(v) => inst.set_integer(Target::Live, Array::Of(&[*vr]), Array::Of(&[*v])),
                Pinned::Real(v) => inst.set_real(Target::Live, Array::Of(&[*vr]), Array::Of(&[*v])),
            };
            if st != 0 {
                return Err(Error::Invalid(format!(
                    "{}: pinning value reference {vr} to {value:?} returned {st}: {:?}",
                    self.name,
                    inst.take_log()
                )));
            }
        }
        Ok(())
    }

    /// A valid instance, pinned.
    pub fn instance(&self) -> Result<RawInstance<'_>, Error> {
        let (inst, log) = RawInstance::instantiate(&self.api, &self.valid_args());
        let mut inst = inst.ok_or_else(|| Error::Invalid(format!("{}: fmi2Instantiate failed: {log:?}", self.name)))?;
        self.pin(&mut inst)?;
        Ok(inst)
    }

    /// The variables read and written with the accessor of `kind`
    /// (an Enumeration's is fmi2Get/SetInteger).
    pub fn of_kind(&self, kind: Type) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(move |v| accessor(v.kind) == kind)
    }
}

/// The type whose fmi2Get/SetXXX reads and writes a variable of `kind`:
/// an Enumeration is an Integer to the API (FMI 2.0 §2.2.7).
pub fn accessor(kind: Type) -> Type {
    if kind == Type::Enumeration { Type::Integer } else { kind }
}
