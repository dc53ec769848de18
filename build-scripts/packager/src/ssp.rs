//! dist/MuscleArmClosedLoop.ssp (SSP 1.0): the three FMUs, their
//! connections, and the parameter sets.
//!
//! Masters read SSP files differently: libcosim rejects connectors at system
//! level and applies the ParameterBindings of components; fmpy applies no
//! binding (it takes one system-level parameter set as an argument) but
//! drives system-level input connectors from Python. The file therefore has
//! no system connectors: the reference comes from the MellerReference
//! component, and each component binds its parameter files (libcosim). The
//! same values are in system-level files with prefixed names (fmpy's
//! `parameter_set`). A second variant, MuscleArmClosedLoop.input.ssp, makes
//! the reference a system input, for masters that drive system inputs.

use crate::{FmuSpec, parameter_file_with_prefix};
use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Serialize)]
#[serde(rename = "ssd:SystemStructureDescription")]
struct Ssd<'a> {
    #[serde(rename = "@xmlns:ssd")]
    ns_ssd: &'a str,
    #[serde(rename = "@xmlns:ssc")]
    ns_ssc: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "ssd:System")]
    system: SystemXml<'a>,
    #[serde(rename = "ssd:DefaultExperiment")]
    default_experiment: DefaultExperimentXml,
}

#[derive(Serialize)]
struct SystemXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "ssd:Connectors", skip_serializing_if = "Option::is_none")]
    connectors: Option<ConnectorsXml>,
    #[serde(rename = "ssd:Elements")]
    elements: ElementsXml,
    #[serde(rename = "ssd:Connections")]
    connections: ConnectionsXml,
}

#[derive(Serialize)]
struct ElementsXml {
    #[serde(rename = "ssd:Component")]
    components: Vec<ComponentXml>,
}

#[derive(Serialize)]
struct ComponentXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors")]
    connectors: ConnectorsXml,
    #[serde(rename = "ssd:ParameterBindings", skip_serializing_if = "Option::is_none")]
    bindings: Option<BindingsXml>,
}

#[derive(Serialize)]
struct ConnectorsXml {
    #[serde(rename = "ssd:Connector")]
    connectors: Vec<ConnectorXml>,
}

#[derive(Serialize)]
struct ConnectorXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@kind")]
    kind: &'static str,
    #[serde(rename = "ssc:Real")]
    real: Empty,
}

#[derive(Serialize)]
struct Empty {}

#[derive(Serialize)]
struct BindingsXml {
    #[serde(rename = "ssd:ParameterBinding")]
    bindings: Vec<BindingXml>,
}

#[derive(Serialize)]
struct BindingXml {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "@source")]
    source: String,
}

#[derive(Serialize)]
struct ConnectionsXml {
    #[serde(rename = "ssd:Connection")]
    connections: Vec<ConnectionXml>,
}

#[derive(Serialize)]
struct ConnectionXml {
    #[serde(rename = "@startElement", skip_serializing_if = "Option::is_none")]
    start_element: Option<&'static str>,
    #[serde(rename = "@startConnector")]
    start_connector: &'static str,
    #[serde(rename = "@endElement", skip_serializing_if = "Option::is_none")]
    end_element: Option<&'static str>,
    #[serde(rename = "@endConnector")]
    end_connector: &'static str,
}

#[derive(Serialize)]
struct DefaultExperimentXml {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
}

const FMU: &str = "application/x-fmu-sharedlibrary";
const SSV: &str = "application/x-ssp-parameter-set";

fn connectors(names: &[(&str, &'static str)]) -> ConnectorsXml {
    ConnectorsXml { connectors: names.iter().map(|&(n, k)| ConnectorXml { name: n.into(), kind: k, real: Empty {} }).collect() }
}

fn link(a: Option<&'static str>, ac: &'static str, b: Option<&'static str>, bc: &'static str) -> ConnectionXml {
    ConnectionXml { start_element: a, start_connector: ac, end_element: b, end_connector: bc }
}

/// The plant starts at rest at -15 deg, where the Eq. 9 step starts.
const START_STEP: (&str, f64) = ("theta_start", -15.0 * std::f64::consts::PI / 180.0);

/// A parameter set as (file name, set name, description, values), owned.
type Set = (String, String, String, Vec<(&'static str, f64)>);

/// The sets of one component: its own, each also with the start angle of
/// the default experiment where it is a plant set (libcosim applies only
/// the first binding of a component, so every bound file is complete).
fn sets_of(spec: &FmuSpec, plant: bool) -> Vec<Set> {
    let id = spec.info.model_identifier;
    let mut out = Vec::new();
    for set in spec.parameter_sets {
        out.push((format!("{id}.{}", set.name), set.name.to_string(), set.description.to_string(), set.values.to_vec()));
        if plant {
            let mut v = set.values.to_vec();
            v.push(START_STEP);
            out.push((
                format!("{id}.{}.step", set.name),
                format!("{}.step", set.name),
                format!("{} Starts at rest at -15 deg, where the Eq. 9 step starts.", set.description),
                v,
            ));
        }
    }
    out
}

/// Writes dist/MuscleArmClosedLoop.ssp and its system-input variant.
pub fn package(specs: &[&FmuSpec], dist: &Path) -> Result<Vec<PathBuf>, String> {
    let find = |id: &str| specs.iter().copied().find(|s| s.info.model_identifier == id).ok_or(format!("no FMU {id}"));
    let (reference, controller, plant) = (find("MellerReference")?, find("MuscleArmController")?, find("HydraulicMuscleArm")?);
    let mut written = Vec::new();
    for with_input in [false, true] {
        let name = "MuscleArmClosedLoop";
        let file = if with_input { format!("{name}.input.ssp") } else { format!("{name}.ssp") };
        let mut files: Vec<(String, Vec<u8>)> = Vec::new();
        for spec in [controller, plant] {
            let id = spec.info.model_identifier;
            files.push((format!("resources/{id}.fmu"), std::fs::read(dist.join(format!("{id}.fmu"))).map_err(|e| format!("{id}.fmu: {e}"))?));
        }
        if !with_input {
            files.push((
                "resources/MellerReference.fmu".into(),
                std::fs::read(dist.join("MellerReference.fmu")).map_err(|e| format!("MellerReference.fmu: {e}"))?,
            ));
        }
        // Component-level parameter files (for the bindings) and system-level
        // ones with prefixed names (for masters that take one set).
        for (spec, component) in [(plant, "plant"), (reference, "reference")] {
            if with_input && component == "reference" {
                continue;
            }
            for (file, set_name, description, values) in sets_of(spec, component == "plant") {
                files.push((
                    format!("resources/{file}.ssv"),
                    parameter_file_with_prefix(spec.info, &set_name, &description, &values, "")?.into_bytes(),
                ));
                files.push((
                    format!("resources/{name}.{component}.{set_name}.ssv"),
                    parameter_file_with_prefix(spec.info, &format!("{component}.{set_name}"), &description, &values, &format!("{component}."))?
                        .into_bytes(),
                ));
            }
        }
        let ctl_in = [("theta_ref", "input"), ("theta_ref_der", "input"), ("theta", "input"), ("p_m", "input"), ("u_v", "output"), ("u_ff", "output"), ("p_ref", "output")];
        let plant_conn = [("u_v", "input"), ("theta", "output"), ("theta_enc", "output"), ("p_m", "output"), ("q_v", "output"), ("x_v", "output")];
        let bind = |srcs: &[String]| {
            Some(BindingsXml { bindings: srcs.iter().map(|s| BindingXml { kind: SSV, source: s.clone() }).collect() })
        };
        let mut components = vec![
            ComponentXml {
                name: "controller".into(),
                kind: FMU,
                source: "resources/MuscleArmController.fmu".into(),
                connectors: connectors(&ctl_in),
                bindings: None,
            },
            ComponentXml {
                name: "plant".into(),
                kind: FMU,
                source: "resources/HydraulicMuscleArm.fmu".into(),
                connectors: connectors(&plant_conn),
                bindings: bind(&["resources/HydraulicMuscleArm.M-CAL.step.ssv".into()]),
            },
        ];
        let mut connections = vec![
            link(Some("plant"), "theta_enc", Some("controller"), "theta"),
            link(Some("plant"), "p_m", Some("controller"), "p_m"),
            link(Some("controller"), "u_v", Some("plant"), "u_v"),
        ];
        let system_connectors = if with_input {
            connections.push(link(None, "theta_ref", Some("controller"), "theta_ref"));
            connections.push(link(None, "theta_ref_der", Some("controller"), "theta_ref_der"));
            Some(connectors(&[("theta_ref", "input"), ("theta_ref_der", "input")]))
        } else {
            components.insert(
                0,
                ComponentXml {
                    name: "reference".into(),
                    kind: FMU,
                    source: "resources/MellerReference.fmu".into(),
                    connectors: connectors(&[("theta_ref", "output"), ("theta_ref_der", "output")]),
                    bindings: bind(&["resources/MellerReference.step.ssv".into()]),
                },
            );
            connections.push(link(Some("reference"), "theta_ref", Some("controller"), "theta_ref"));
            connections.push(link(Some("reference"), "theta_ref_der", Some("controller"), "theta_ref_der"));
            None
        };
        let ssd = Ssd {
            ns_ssd: "http://ssp-standard.org/SSP1/SystemStructureDescription",
            ns_ssc: "http://ssp-standard.org/SSP1/SystemStructureCommon",
            version: "1.0",
            name,
            system: SystemXml {
                name,
                connectors: system_connectors,
                elements: ElementsXml { components },
                connections: ConnectionsXml { connections },
            },
            default_experiment: DefaultExperimentXml { start_time: 0.0, stop_time: 20.0 },
        };
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        ssd.serialize(ser).map_err(|e| e.to_string())?;
        files.insert(0, ("SystemStructure.ssd".into(), format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n").into_bytes()));
        let path = dist.join(&file);
        let out = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut zip = zip::ZipWriter::new(out);
        let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        for (n, data) in &files {
            zip.start_file(n.as_str(), options).map_err(|e| format!("{n}: {e}"))?;
            zip.write_all(data).map_err(|e| format!("{n}: {e}"))?;
        }
        zip.finish().map_err(|e| e.to_string())?;
        written.push(path);
    }
    Ok(written)
}
