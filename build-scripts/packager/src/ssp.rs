//! `<System>.ssp` (SSP 1.0) from a system declaration: the components'
//! FMUs, their connectors and connections, the reference signals as a
//! ReferenceSignals component, and parameter files.
//!
//! Masters read SSP files differently: libcosim rejects connectors at system
//! level and applies only the first ParameterBinding of a component; fmpy
//! applies no binding (it takes one system-level parameter set) but drives
//! system-level input connectors. So the main file has no system
//! connectors, each component binds one complete file (its default set with
//! the default experiment), and every set is also written at system level
//! with prefixed names. A second variant, `<System>.input.ssp`, makes the
//! signals system inputs instead, for masters that drive system inputs.
//!
//! Parameter files in resources/:
//! - `<component>.<set>.ssv`, `<component>.<set>.<experiment>.ssv` (a
//!   component with parameter sets), `<component>.<experiment>.ssv` (one
//!   without), `reference.<experiment>.ssv` (the channels of the signals);
//! - the same as `<System>.<component>....ssv` with names prefixed by
//!   `<component>.`, and `<System>.variant.<key>.ssv` for each variant.

use crate::Error;
use crate::ssv::Collected;
use crate::{FmuSpec, parameter_file};
use fmi2_schema::ssd::{self, Component, Connection, Connector, ParameterBinding, ParameterBindings};
use fmi2_slave::ModelInfo;
use fmi2_slave::variables::{Causality, Kind};
use signals::shape::ParameterValue as ChannelValue;
use std::path::{Path, PathBuf};
use system_spec::{REFERENCE_COMPONENT, SystemSpec, Value, split};

fn info_of<'a>(fmus: &'a [FmuSpec], id: &str) -> Result<&'a FmuSpec, Error> {
    fmus.iter().find(|f| f.info.model_identifier == id).ok_or_else(|| Error::Invalid(format!("no FMU {id} in the registry")))
}

/// Checks `instance.variable` against the FMU of the instance.
fn check_path(spec: &SystemSpec, fmus: &[FmuSpec], path: &str, causality: Causality) -> Result<(), Error> {
    let (inst, var) = split(path)?;
    let c = spec.component(inst).ok_or_else(|| Error::Invalid(format!("`{path}`: no component `{inst}`")))?;
    let f = info_of(fmus, &c.fmu)?;
    let v = f.info.variable(var).ok_or_else(|| Error::Invalid(format!("`{path}`: {} has no variable `{var}`", c.fmu)))?;
    if v.causality != causality {
        return Err(Error::Invalid(format!("`{path}` is {} {}, not {}", v.variability.name(), v.causality.name(), causality.name())));
    }
    Ok(())
}

/// Checks the declaration against the FMUs' declarations.
pub fn check(spec: &SystemSpec, fmus: &[FmuSpec]) -> Result<(), Error> {
    let e = |x: Error| x.within(spec.name.clone());
    for c in &spec.components {
        let f = info_of(fmus, &c.fmu).map_err(e)?;
        for s in &c.parameter_sets {
            if !f.parameter_sets.iter().any(|p| p.name == s) {
                return Err(e(Error::Invalid(format!("component `{}`: {} has no parameter set `{s}`", c.name, c.fmu))));
            }
        }
    }
    for k in &spec.connections {
        check_path(spec, fmus, &k.from, Causality::Output).map_err(e)?;
        check_path(spec, fmus, &k.to, Causality::Input).map_err(e)?;
    }
    for s in &spec.signals {
        for t in [Some(&s.value), s.derivative.as_ref(), s.second_derivative.as_ref()].into_iter().flatten() {
            check_path(spec, fmus, t, Causality::Input).map_err(e)?;
        }
    }
    let reference = info_of(fmus, &spec.reference_fmu).map_err(e)?;
    if spec.signals.len() > channels(reference.info) {
        return Err(e(Error::Invalid(format!(
            "{} signals, but {} has {} channels",
            spec.signals.len(),
            spec.reference_fmu,
            channels(reference.info)
        ))));
    }
    Ok(())
}

/// The channels of the reference FMU: its outputs y1, y2, ...
fn channels(info: &ModelInfo) -> usize {
    (1..).take_while(|k| info.variable(&format!("y{k}")).is_some()).count()
}

/// The reference FMU's parameter name of a channel parameter.
fn channel_parameter(k: usize, base: &str) -> String {
    match base {
        "t0" | "f1" => format!("{base}_{k}"),
        _ => format!("{base}{k}"),
    }
}

/// A component's connectors: its Real outputs, and those of its Real inputs
/// that something drives. An input nothing drives (a disturbance such as
/// `tau_load`) is left out, so that every master keeps it at its start
/// value: fmpy 0.3 would otherwise wire an unconnected input to the previous
/// connection's source.
fn connectors(info: &ModelInfo, driven: impl Fn(&str) -> bool) -> ssd::Connectors {
    ssd::Connectors {
        connectors: info
            .variables
            .iter()
            .filter(|v| v.kind == Kind::Real)
            .filter(|v| v.causality == Causality::Output || (v.causality == Causality::Input && driven(v.name)))
            .map(|v| Connector::real(v.name, v.causality.name()))
            .collect(),
    }
}

fn link(a: Option<&str>, ac: &str, b: Option<&str>, bc: &str) -> Connection {
    Connection { start_element: a.map(Into::into), start_connector: ac.into(), end_element: b.map(Into::into), end_connector: bc.into() }
}

fn bind(file: &str) -> Option<ParameterBindings> {
    Some(ParameterBindings {
        bindings: vec![ParameterBinding { kind: Some(ssd::SSV_TYPE.into()), source: format!("resources/{file}"), prefix: None }],
    })
}

/// A parameter file to write: (file name without .ssv, set name, description, values).
type File = (String, String, String, Vec<(String, Value)>);

/// The values of one experiment for one component (names without prefix).
fn experiment_values(experiment: &system_spec::ExperimentSpec, component: &str) -> Vec<(String, Value)> {
    experiment
        .parameters
        .iter()
        .filter_map(|(p, v)| split(p).ok().filter(|(c, _)| *c == component).map(|(_, n)| (n.to_owned(), v.clone())))
        .collect()
}

/// The reference component's channel values for an experiment.
fn reference_values(spec: &SystemSpec, experiment: &system_spec::ExperimentSpec) -> Vec<(String, Value)> {
    let mut out = Vec::new();
    for (k, s) in spec.signals.iter().enumerate() {
        let Some((_, shape)) = experiment.signals.iter().find(|(n, _)| *n == s.name) else { continue };
        for (name, v) in shape.channel_parameters() {
            let value = match v {
                ChannelValue::Integer(i) => Value::Number(f64::from(i)),
                ChannelValue::Real(x) => Value::Number(x),
                ChannelValue::Text(t) => Value::Text(t),
            };
            out.push((channel_parameter(k + 1, name), value));
        }
    }
    out
}

/// Every component-level file of the system.
fn files(spec: &SystemSpec, fmus: &[FmuSpec]) -> Result<Vec<(String, File)>, Error> {
    let mut out = Vec::new();
    for c in &spec.components {
        let f = info_of(fmus, &c.fmu)?;
        for set_name in &c.parameter_sets {
            let set = f.parameter_sets.iter().find(|s| s.name == set_name).ok_or_else(|| Error::Invalid(format!("no set {set_name}")))?;
            let base: Vec<(String, Value)> = set.values().into_iter().map(|(n, v)| (n.to_owned(), Value::Number(v))).collect();
            out.push((c.name.clone(), (format!("{}.{set_name}", c.name), set_name.clone(), set.explained(), base.clone())));
            for e in &spec.experiments {
                let mut v = base.clone();
                v.extend(experiment_values(e, &c.name));
                out.push((
                    c.name.clone(),
                    (
                        format!("{}.{set_name}.{}", c.name, e.name),
                        format!("{set_name}.{}", e.name),
                        format!("{} {}", set.explained(), e.description),
                        v,
                    ),
                ));
            }
        }
        if c.parameter_sets.is_empty() {
            for e in &spec.experiments {
                let v = experiment_values(e, &c.name);
                if !v.is_empty() {
                    out.push((c.name.clone(), (format!("{}.{}", c.name, e.name), e.name.clone(), e.description.clone(), v)));
                }
            }
        }
    }
    if !spec.signals.is_empty() {
        for e in &spec.experiments {
            out.push((
                REFERENCE_COMPONENT.into(),
                (format!("{REFERENCE_COMPONENT}.{}", e.name), e.name.clone(), e.description.clone(), reference_values(spec, e)),
            ));
        }
    }
    Ok(out)
}

/// The FMU behind a component name (the reference included).
fn component_fmu<'a>(spec: &SystemSpec, fmus: &'a [FmuSpec], component: &str) -> Result<&'a FmuSpec, Error> {
    if component == REFERENCE_COMPONENT {
        return info_of(fmus, &spec.reference_fmu);
    }
    info_of(fmus, &spec.component(component).ok_or_else(|| Error::Invalid(format!("no component {component}")))?.fmu)
}

/// Writes `<dist>/<System>.ssp` and `<System>.input.ssp` from the FMUs in `dist`.
pub fn package(spec: &SystemSpec, fmus: &[FmuSpec], dist: &Path) -> Result<Vec<PathBuf>, Error> {
    check(spec, fmus)?;
    let name = spec.name.as_str();
    let component_files = files(spec, fmus)?;
    let default = spec.default_experiment().map(|e| e.name.clone());
    let mut written = Vec::new();
    for with_input in [false, true] {
        let mut entries: Vec<(String, Vec<u8>)> = Vec::new();
        let mut ids: Vec<&str> = spec.components.iter().map(|c| c.fmu.as_str()).collect();
        if !with_input && !spec.signals.is_empty() {
            ids.push(&spec.reference_fmu);
        }
        ids.dedup();
        for id in &ids {
            let bytes = std::fs::read(dist.join(format!("{id}.fmu"))).map_err(|e| Error::Invalid(format!("{id}.fmu: {e}")))?;
            if !entries.iter().any(|(n, _)| *n == format!("resources/{id}.fmu")) {
                entries.push((format!("resources/{id}.fmu"), bytes));
            }
        }
        for (component, (file, set_name, description, values)) in &component_files {
            if with_input && component == REFERENCE_COMPONENT {
                continue;
            }
            let f = component_fmu(spec, fmus, component)?;
            entries.push((format!("resources/{file}.ssv"), parameter_file(f.info, set_name, description, values, "")?.into_bytes()));
            entries.push((
                format!("resources/{name}.{file}.ssv"),
                parameter_file(f.info, &format!("{component}.{set_name}"), description, values, &format!("{component}."))?.into_bytes(),
            ));
        }
        for v in &spec.variants {
            let mut set = Collected::default();
            for (path, value) in &v.parameters {
                let (c, n) = split(path)?;
                let f = component_fmu(spec, fmus, c)?;
                set.add(f.info, &[(n.to_owned(), value.clone())], &format!("{c}."), &v.key)?;
            }
            let text = set.into_file(&format!("variant.{}", v.key), &v.description)?;
            entries.push((format!("resources/{name}.variant.{}.ssv", v.key), text.into_bytes()));
        }
        let binding = |component: &str| -> Option<ParameterBindings> {
            let c = spec.component(component);
            let file = match (c.and_then(|c| c.parameter_sets.first()), &default) {
                (Some(set), Some(e)) => format!("{component}.{set}.{e}.ssv"),
                (Some(set), None) => format!("{component}.{set}.ssv"),
                (None, Some(e)) => format!("{component}.{e}.ssv"),
                (None, None) => return None,
            };
            let stem = file.trim_end_matches(".ssv");
            component_files.iter().any(|(_, (f, ..))| f == stem).then(|| bind(&file)).flatten()
        };
        let mut connections: Vec<Connection> = spec
            .connections
            .iter()
            .map(|k| {
                let (a, ac) = split(&k.from)?;
                let (b, bc) = split(&k.to)?;
                Ok(link(Some(a), ac, Some(b), bc))
            })
            .collect::<Result<_, Error>>()?;
        let mut system_connectors = Vec::new();
        for (k, s) in spec.signals.iter().enumerate() {
            let outputs = [
                (Some(&s.value), format!("y{}", k + 1), s.name.clone()),
                (s.derivative.as_ref(), format!("y{}_der", k + 1), format!("{}_der", s.name)),
                (s.second_derivative.as_ref(), format!("y{}_der2", k + 1), format!("{}_der2", s.name)),
            ];
            for (target, channel, connector) in outputs {
                let Some(target) = target else { continue };
                let (b, bc) = split(target)?;
                if with_input {
                    system_connectors.push(Connector::real(&connector, "input"));
                    connections.push(link(None, &connector, Some(b), bc));
                } else {
                    connections.push(link(Some(REFERENCE_COMPONENT), &channel, Some(b), bc));
                }
            }
        }
        let mut components = Vec::new();
        for c in &spec.components {
            let f = info_of(fmus, &c.fmu)?;
            let driven =
                |input: &str| connections.iter().any(|k| k.end_element.as_deref() == Some(c.name.as_str()) && k.end_connector == input);
            components.push(Component {
                name: c.name.clone(),
                kind: Some(ssd::FMU_TYPE.into()),
                source: format!("resources/{}.fmu", c.fmu),
                connectors: connectors(f.info, driven),
                bindings: binding(&c.name),
            });
        }
        if !with_input && !spec.signals.is_empty() {
            let used: Vec<Connector> = connections
                .iter()
                .filter(|k| k.start_element.as_deref() == Some(REFERENCE_COMPONENT))
                .map(|k| Connector::real(&k.start_connector, "output"))
                .collect();
            // Last in execution order: a Gauss-Seidel master then gives the
            // components the reference at t at the step from t.
            components.push(Component {
                name: REFERENCE_COMPONENT.into(),
                kind: Some(ssd::FMU_TYPE.into()),
                source: format!("resources/{}.fmu", spec.reference_fmu),
                connectors: ssd::Connectors { connectors: used },
                bindings: binding(REFERENCE_COMPONENT),
            });
        }
        let ssd = ssd::SystemStructureDescription {
            ns_ssd: ssd::NAMESPACE.into(),
            ns_ssc: fmi2_schema::ssv::COMMON_NAMESPACE.into(),
            version: "1.0".into(),
            name: name.into(),
            system: ssd::System {
                name: name.into(),
                connectors: (!system_connectors.is_empty()).then_some(ssd::Connectors { connectors: system_connectors }),
                elements: ssd::Elements { components },
                connections: ssd::Connections { connections },
            },
            default_experiment: Some(ssd::DefaultExperiment {
                start_time: Some(0.0),
                stop_time: spec.default_experiment().map(|e| e.stop_time),
            }),
        };
        entries.insert(0, ("SystemStructure.ssd".into(), fmi2_schema::to_xml(&ssd).map_err(Error::Invalid)?.into_bytes()));
        let file = if with_input { format!("{name}.input.ssp") } else { format!("{name}.ssp") };
        let path = dist.join(file);
        crate::write_zip(&path, &entries)?;
        written.push(path);
    }
    Ok(written)
}
