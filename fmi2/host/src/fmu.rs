//! An FMU on disk: unpacked into a temporary folder, its model description
//! read, its binary loaded. Instances are created from it (see `ffi`).

use crate::Error;
use crate::ffi::Api;
use fmi2_schema::ModelDescription;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

pub struct Fmu {
    pub path: PathBuf,
    pub dir: PathBuf,
    pub md: ModelDescription,
    pub(crate) api: Arc<Api>,
}

static UNPACKED: AtomicUsize = AtomicUsize::new(0);

impl Fmu {
    /// Unzips `path`, reads modelDescription.xml and loads the co-simulation
    /// binary for this platform.
    pub fn load(path: &Path) -> crate::Result<Fmu> {
        let at = || path.to_owned();
        let file = std::fs::File::open(path).map_err(|source| Error::Open { path: at(), source })?;
        let mut zip = zip::ZipArchive::new(file).map_err(|source| Error::NotAnArchive { path: at(), source })?;
        if zip.index_for_name("modelDescription.xml").is_none() {
            return Err(if zip.index_for_name("SystemStructure.ssd").is_some() {
                Error::IsSsp { path: at() }
            } else {
                Error::NoModelDescription { path: at() }
            });
        }
        let dir = std::env::temp_dir().join(format!("cosim-{}-{}", std::process::id(), UNPACKED.fetch_add(1, Ordering::Relaxed)));
        // Removes the folder again if anything below fails.
        let unpacked = Unpacked(dir);
        zip.extract(&unpacked.0).map_err(|source| Error::Unpack { path: at(), source })?;
        let mut xml = String::new();
        std::fs::File::open(unpacked.0.join("modelDescription.xml"))
            .and_then(|mut f| f.read_to_string(&mut xml))
            .map_err(|source| Error::ReadModelDescription { path: at(), source })?;
        let md = ModelDescription::parse(&xml).map_err(|reason| Error::ModelDescription { path: at(), reason })?;
        if md.fmi_version != "2.0" {
            return Err(Error::FmiVersion { path: at(), version: md.fmi_version });
        }
        let id = md.model_identifier().ok_or_else(|| Error::NotCoSimulation { path: at() })?;
        let binary = unpacked.0.join(fmi2_schema::binaries::path_in_fmu(id));
        let api = Api::load(&binary)?;
        let dir = std::mem::take(&mut { unpacked }.0);
        Ok(Fmu { path: path.to_owned(), dir, md, api: Arc::new(api) })
    }

    pub fn model_identifier(&self) -> &str {
        self.md.model_identifier().unwrap_or("")
    }

    /// The shared library, for creating instances (see [`Instance::create`](crate::Instance::create)).
    pub fn api(&self) -> &Arc<Api> {
        &self.api
    }

    /// file:// URI of the resources folder.
    pub fn resource_uri(&self) -> String {
        format!("file://{}/resources", self.dir.display())
    }
}

/// A temporary folder that is removed when dropped, unless taken.
struct Unpacked(PathBuf);

impl Drop for Unpacked {
    fn drop(&mut self) {
        if !self.0.as_os_str().is_empty() {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}
