//! Any SSP 1.0 system of FMU components, from its .ssp archive: the
//! components in the order of the SystemStructure.ssd (their execution
//! order here), their parameter bindings (.ssv files, with prefixes), and
//! the connections between components. Connections from system connectors
//! are left to the caller, who drives those inputs.

use crate::Error;
use crate::system::{System, Value};
use fmi2_host::Fmu;
use fmi2_schema::ssd::SystemStructureDescription;
use fmi2_schema::ssv::{ParameterSet, ParameterValue};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

static UNPACKED: AtomicUsize = AtomicUsize::new(0);

/// An unpacked .ssp with its FMUs loaded.
pub struct Ssp {
    pub path: PathBuf,
    dir: PathBuf,
    pub ssd: SystemStructureDescription,
    /// (component name, FMU), in the order of the SSD.
    pub components: Vec<(String, Fmu)>,
}

impl Ssp {
    pub fn load(path: &Path) -> Result<Ssp, Error> {
        let shown = path.display();
        let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| Error::Invalid(format!("{shown}: not an SSP archive: {e}")))?;
        let mut text = String::new();
        if zip.index_for_name("SystemStructure.ssd").is_none() {
            return Err(if zip.index_for_name("modelDescription.xml").is_some() {
                Error::Invalid(format!("{shown} is an FMU, not an SSP system: give it as --fmu NAME={shown}"))
            } else {
                Error::Invalid(format!("{shown}: no SystemStructure.ssd in the archive"))
            });
        }
        zip.by_name("SystemStructure.ssd")
            .map_err(|e| Error::Invalid(format!("{shown}: {e}")))?
            .read_to_string(&mut text)
            .map_err(|e| Error::Invalid(format!("{shown}: SystemStructure.ssd: {e}")))?;
        let ssd = SystemStructureDescription::parse(&text).map_err(|e| Error::Invalid(format!("{shown}: {e}")))?;
        let dir = std::env::temp_dir().join(format!("cosim-ssp-{}-{}", std::process::id(), UNPACKED.fetch_add(1, Ordering::Relaxed)));
        zip.extract(&dir).map_err(|e| Error::Invalid(format!("{shown}: cannot unpack: {e}")))?;
        let mut ssp = Ssp { path: path.to_owned(), dir, ssd, components: Vec::new() };
        for c in &ssp.ssd.system.elements.components {
            let fmu = Fmu::load(&ssp.dir.join(&c.source)).map_err(|e| Error::from(e).within(format!("{shown}: component `{}`", c.name)))?;
            ssp.components.push((c.name.clone(), fmu));
        }
        Ok(ssp)
    }

    /// The system: every component, its bindings applied in order, and the
    /// connections between components.
    pub fn system(&self) -> Result<System, Error> {
        let mut sys = System::new();
        for (name, fmu) in &self.components {
            sys.add(name, fmu)?;
        }
        for c in &self.ssd.system.elements.components {
            for b in c.bindings.iter().flat_map(|b| &b.bindings) {
                let file = self.dir.join(&b.source);
                let text = std::fs::read_to_string(&file).map_err(|e| Error::io(&b.source, e))?;
                let set = ParameterSet::parse(&text, &b.source).map_err(Error::Invalid)?;
                let prefix = b.prefix.as_deref().unwrap_or("");
                for (name, v) in set.values().map_err(Error::Invalid)? {
                    let value = match v {
                        ParameterValue::Real(x) => Value::si(x),
                        ParameterValue::Integer(i) => Value::si(f64::from(i)),
                        ParameterValue::Boolean(b) => Value::Boolean(b),
                        ParameterValue::String(s) => Value::Text(s),
                    };
                    let name = name.strip_prefix(prefix).unwrap_or(&name);
                    sys.set(&format!("{}.{name}", c.name), &value).map_err(|e| e.within(b.source.clone()))?;
                }
            }
        }
        for k in &self.ssd.system.connections.connections {
            if let (Some(a), Some(b)) = (&k.start_element, &k.end_element) {
                sys.connect(&format!("{a}.{}", k.start_connector), &format!("{b}.{}", k.end_connector))?;
            }
        }
        Ok(sys)
    }

    /// The system's input connectors that feed components: (connector,
    /// `component.variable`), for the caller to drive.
    pub fn system_inputs(&self) -> Vec<(String, String)> {
        self.ssd
            .system
            .connections
            .connections
            .iter()
            .filter(|k| k.start_element.is_none())
            .filter_map(|k| k.end_element.as_ref().map(|e| (k.start_connector.clone(), format!("{e}.{}", k.end_connector))))
            .collect()
    }

    /// The stop time of the DefaultExperiment, if there is one.
    pub fn stop_time(&self) -> Option<f64> {
        self.ssd.default_experiment.as_ref().and_then(|d| d.stop_time)
    }
}

impl Drop for Ssp {
    fn drop(&mut self) {
        // The FMUs (unpacked into folders of their own) are dropped first.
        self.components.clear();
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}
