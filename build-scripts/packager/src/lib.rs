//! Packs FMUs and systems. For each FMU of the registry: its generated
//! modelDescription.xml, the built shared library as
//! `binaries/<platform>/<modelIdentifier>.<ext>`, documentation/index.html
//! (its page of docs/ and tables of its variables), its icon `model.png`
//! and its parameter sets go into `<modelIdentifier>.fmu`; the packaged
//! modelDescription carries the build's generationDateAndTime. Each plant also gets `<Plant>Proxy.fmu` (the
//! bench proxy with the plant's interface). Each system declared in
//! systems/*.toml becomes `<System>.ssp` (and its .input.ssp variant).
//!
//! Adding an FMU to the project means one entry in [`registry`] (and its
//! line in Cargo.toml); adding a system means one file in systems/.
#![forbid(unsafe_code)]

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

pub mod docs_tables;
mod documentation;
mod error;
pub mod glossary;
pub mod icons;
pub mod registry;
pub mod ssp;
mod ssv;

pub use documentation::{display_value, documentation_html, markdown, short};
pub use error::{Error, Result};
pub use fmi2_schema::binaries::Platform;
pub use fmi2_slave::description::Selectors;
pub use registry::{FMUS, FmuSpec};
pub use ssv::parameter_file;

/// Every FMU to pack: the registry's, and a proxy for each plant.
pub fn all_fmus() -> Result<Vec<FmuSpec>> {
    let mut all = Vec::new();
    for f in FMUS {
        all.push(FmuSpec {
            info: f.info,
            library: f.library,
            docs: f.docs,
            parameter_sets: f.parameter_sets,
            plant: f.plant,
            icon: f.icon,
        });
        if f.plant {
            all.push(FmuSpec {
                info: bench_proxy::proxy_info(f.info).map_err(Error::Invalid)?,
                library: registry::PROXY_LIBRARY,
                docs: registry::PROXY_DOCS,
                parameter_sets: &[],
                plant: false,
                icon: icons::Icon::Proxy,
            });
        }
    }
    Ok(all)
}

/// The modelDescription.xml generated from the declaration: what
/// `modelDescription/` holds, without a generation time.
pub fn model_description(spec: &FmuSpec) -> Result<String> {
    fmi2_schema::to_xml(&described(spec, Selectors::Enumeration)?).map_err(Error::Invalid)
}

/// The declaration's modelDescription, its description extended by the
/// gloss of every parameter set it names (a variable's start value "at the
/// M-CAL holding pressure" says what M-CAL is in the same file).
fn described(spec: &FmuSpec, selectors: Selectors) -> Result<fmi2_schema::model_description::ModelDescription> {
    let mut md = fmi2_slave::description::describe_as(spec.info, selectors).map_err(Error::Invalid)?;
    let text = fmi2_schema::to_xml(&md).map_err(Error::Invalid)?;
    let named = glossary::named_in(&text, &glossary::sets()?);
    if !named.is_empty() {
        let each: Vec<String> = named.iter().map(|(n, g)| format!("{n}: {g}")).collect();
        let d = md.description.get_or_insert_with(String::new);
        if !d.is_empty() && !d.ends_with('.') {
            d.push('.');
        }
        d.push_str(&format!(" Parameter sets named here: {}.", each.join("; ")));
    }
    Ok(md)
}

/// The generation time of this build, ISO 8601 in UTC: the time given by
/// SOURCE_DATE_EPOCH (for reproducible builds) or now.
pub fn generation_time() -> Result<String> {
    let now = match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(s) => {
            let secs: u64 =
                s.trim().parse().map_err(|_| Error::Invalid(format!("SOURCE_DATE_EPOCH = `{s}` is not a number of seconds")))?;
            std::time::UNIX_EPOCH + std::time::Duration::from_secs(secs)
        }
        Err(_) => std::time::SystemTime::now(),
    };
    Ok(humantime::format_rfc3339_seconds(now).to_string())
}

/// The modelDescription.xml that goes into the .fmu: the declaration's,
/// with `generationDateAndTime`.
pub fn packaged_model_description(spec: &FmuSpec, generated: &str, selectors: Selectors) -> Result<String> {
    let mut md = described(spec, selectors)?;
    md.generation_date_and_time = Some(generated.to_owned());
    fmi2_schema::to_xml(&md).map_err(Error::Invalid)
}

/// One build of the libraries: the platform it is for and the folder cargo
/// wrote them to (`target/release`, or `target/<triple>/release` for a
/// `--target` build).
#[derive(Clone, Debug)]
pub struct Build {
    pub platform: Platform,
    pub lib_dir: PathBuf,
}

impl Build {
    /// The build for this machine, in `lib_dir`.
    pub fn host(lib_dir: &Path) -> Build {
        Build { platform: Platform::host(), lib_dir: lib_dir.to_owned() }
    }

    /// The build `cargo build --release --target <triple>` writes beside
    /// the host build in `host_lib_dir` (`target/release` gives
    /// `target/<triple>/release`).
    pub fn for_target(triple: &str, host_lib_dir: &Path) -> Result<Build> {
        let platform = Platform::of_target(triple).map_err(Error::Invalid)?;
        let root = host_lib_dir.parent().unwrap_or(Path::new("."));
        Ok(Build { platform, lib_dir: root.join(triple).join("release") })
    }
}

/// Refuses two builds for one platform folder: an FMU has one binary per
/// folder.
pub fn check_builds(builds: &[Build]) -> Result<()> {
    for (i, b) in builds.iter().enumerate() {
        if let Some(a) = builds[..i].iter().find(|a| a.platform.folder == b.platform.folder) {
            return Err(Error::Invalid(format!(
                "{} and {} are both builds for binaries/{}: give one of them",
                a.lib_dir.display(),
                b.lib_dir.display(),
                b.platform.folder
            )));
        }
    }
    Ok(())
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` with the library of each of
/// `builds` under its platform folder and the page in `docs_dir`, its
/// selectors declared as `selectors` says.
pub fn package(spec: &FmuSpec, builds: &[Build], docs_dir: &Path, out_dir: &Path, selectors: Selectors) -> Result<PathBuf> {
    let id = spec.info.model_identifier;
    check_builds(builds)?;
    let mut binaries = Vec::new();
    for b in builds {
        let lib = b.lib_dir.join(b.platform.cargo_file(spec.library));
        let binary = std::fs::read(&lib).map_err(|e| {
            Error::Invalid(format!("{}: {e} (build it with cargo build --release for binaries/{})", lib.display(), b.platform.folder))
        })?;
        binaries.push((b.platform.path_in_fmu(id), binary));
    }
    let xml = packaged_model_description(spec, &generation_time()?, selectors)?;
    let page_path = docs_dir.join(spec.docs);
    let page = std::fs::read_to_string(&page_path).map_err(|e| Error::io(&page_path, e))?;
    let platforms: Vec<Platform> = builds.iter().map(|b| b.platform).collect();
    let html = documentation_html(spec.info, &page, &platforms, &glossary::sets()?);
    std::fs::create_dir_all(out_dir).map_err(|e| Error::io(out_dir, e))?;
    let mut entries: Vec<(String, Vec<u8>)> = vec![("modelDescription.xml".into(), xml.into_bytes())];
    entries.extend(binaries);
    entries.push(("documentation/index.html".into(), html.into_bytes()));
    entries.push(("model.png".into(), icons::png(spec.icon)?));
    // The licence texts travel with the FMU (the folder FMI 3.0 names for
    // them; FMI 2.0 leaves documentation/ to the exporter).
    let root = docs_dir.parent().unwrap_or(docs_dir);
    for name in LICENCE_FILES {
        let file = root.join(name);
        let text = std::fs::read(&file).map_err(|e| Error::io(&file, e))?;
        entries.push((format!("documentation/licenses/{name}"), text));
    }
    for set in spec.parameter_sets {
        let text = parameter_file(spec.info, set.name, &set.explained(), &ssv::set_values(set), "")?;
        let loose = out_dir.join(format!("{id}.{}.ssv", set.name));
        std::fs::write(&loose, &text).map_err(|e| Error::io(&loose, e))?;
        entries.push((format!("resources/{}.ssv", set.name), text.into_bytes()));
    }
    let path = out_dir.join(format!("{id}.fmu"));
    write_zip(&path, &entries)?;
    Ok(path)
}

/// The licence texts at the root of the source, copied into every FMU.
pub const LICENCE_FILES: [&str; 3] = ["LICENSE", "LICENSE-MIT", "LICENSE-APACHE"];

/// A zip archive of (name, bytes), deflated.
pub fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<()> {
    let file = File::create(path).map_err(|e| Error::io(path, e))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    for (name, data) in entries {
        zip.start_file(name.as_str(), options).map_err(|source| Error::Zip { entry: name.clone(), source })?;
        zip.write_all(data).map_err(|e| Error::io(name, e))?;
    }
    zip.finish().map_err(|source| Error::Zip { entry: path.display().to_string(), source })?;
    Ok(())
}
