//! An FMU on disk: unpacked into a temporary folder, its model description
//! read, its binary loaded. Instances are created from it (see `ffi`).

use crate::ffi::Api;
use crate::model_description::ModelDescription;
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

fn platform() -> &'static str {
    if cfg!(all(target_os = "linux", target_pointer_width = "64")) { "linux64" } else { "linux32" }
}

impl Fmu {
    /// Unzips `path`, reads modelDescription.xml and loads the co-simulation
    /// binary for this platform.
    pub fn load(path: &Path) -> Result<Fmu, String> {
        let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: not an FMU archive: {e}", path.display()))?;
        let dir = std::env::temp_dir().join(format!(
            "cosim-{}-{}",
            std::process::id(),
            UNPACKED.fetch_add(1, Ordering::Relaxed)
        ));
        zip.extract(&dir).map_err(|e| format!("{}: cannot unpack: {e}", path.display()))?;
        let mut xml = String::new();
        std::fs::File::open(dir.join("modelDescription.xml"))
            .and_then(|mut f| f.read_to_string(&mut xml))
            .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
        let md = ModelDescription::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))?;
        if md.fmi_version != "2.0" {
            return Err(format!("{}: fmiVersion {} is not 2.0", path.display(), md.fmi_version));
        }
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or(format!("{}: not a co-simulation FMU", path.display()))?;
        let binary = dir.join("binaries").join(platform()).join(format!("{}.so", cs.model_identifier));
        let api = Api::load(&binary)?;
        Ok(Fmu { path: path.to_owned(), dir, md, api: Arc::new(api) })
    }

    pub fn model_identifier(&self) -> &str {
        self.md.co_simulation.as_ref().map_or("", |c| c.model_identifier.as_str())
    }

    /// file:// URI of the resources folder.
    pub fn resource_uri(&self) -> String {
        format!("file://{}/resources", self.dir.display())
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}
