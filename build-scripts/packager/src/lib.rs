//! Packs FMUs: for each model, its generated modelDescription.xml, the built
//! shared library as binaries/linux64/<modelIdentifier>.so and a generated
//! documentation/index.html go into <modelIdentifier>.fmu (a zip archive).
//!
//! Adding an FMU to the project means one more entry in [`FMUS`].

use fmi2_slave::{ModelInfo, ParameterSet};
use fmi2_slave::variables::{Kind, Variable};
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

mod documentation;
pub mod ssp;
mod ssv;
pub use documentation::documentation_html;
pub use ssv::{parameter_file, parameter_file_with_prefix};

/// One FMU of the project.
pub struct FmuSpec {
    pub info: &'static ModelInfo,
    /// The Cargo library name of the model crate (file lib<name>.so).
    pub lib_name: &'static str,
    /// The model's own part of documentation/index.html (equations, timing).
    pub documentation: &'static str,
    /// Named parameter sets, shipped as resources/<set>.ssv and as
    /// dist/<modelIdentifier>.<set>.ssv.
    pub parameter_sets: &'static [ParameterSet],
}

pub const FMUS: &[FmuSpec] = &[
    FmuSpec {
        info: &muscle_arm_controller::model::INFO,
        lib_name: "muscle_arm_controller",
        documentation: muscle_arm_controller::DOCUMENTATION,
        parameter_sets: &[],
    },
    FmuSpec {
        info: &hydraulic_muscle_arm::model::INFO,
        lib_name: "hydraulic_muscle_arm",
        documentation: hydraulic_muscle_arm::DOCUMENTATION,
        parameter_sets: hydraulic_muscle_arm::parameter_sets::SETS,
    },
    FmuSpec {
        info: &meller_reference::INFO,
        lib_name: "meller_reference",
        documentation: meller_reference::DOCUMENTATION,
        parameter_sets: meller_reference::SETS,
    },
    FmuSpec {
        info: &hydraulic_muscle_arm_proxy::INFO,
        lib_name: "hydraulic_muscle_arm_proxy",
        documentation: hydraulic_muscle_arm_proxy::DOCUMENTATION,
        parameter_sets: &[],
    },
];

pub fn find(model_identifier: &str) -> Option<&'static FmuSpec> {
    FMUS.iter().find(|f| f.info.model_identifier == model_identifier)
}

pub fn model_description(spec: &FmuSpec) -> Result<String, String> {
    fmi2_slave::xml::model_description(spec.info)
}

/// The platform folder of the FMI 2.0 standard for this build.
pub fn platform_folder() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => "linux64",
        ("linux", "x86") => "linux32",
        ("windows", "x86_64") => "win64",
        ("macos", _) => "darwin64",
        _ => "linux64",
    }
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` from the library in `lib_dir`.
pub fn package(spec: &FmuSpec, lib_dir: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let id = spec.info.model_identifier;
    let lib = lib_dir.join(format!("lib{}.so", spec.lib_name));
    let binary = std::fs::read(&lib).map_err(|e| format!("{}: {e} (build it with cargo build --release)", lib.display()))?;
    let xml = model_description(spec)?;
    let html = documentation_html(spec);
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{id}.fmu"));
    let file = File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut sets = Vec::new();
    for set in spec.parameter_sets {
        let text = parameter_file(spec.info, set)?;
        let loose = out_dir.join(format!("{id}.{}.ssv", set.name));
        std::fs::write(&loose, &text).map_err(|e| format!("{}: {e}", loose.display()))?;
        sets.push((format!("resources/{}.ssv", set.name), text));
    }
    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/{}/{id}.so", platform_folder()), &binary),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    entries.extend(sets.iter().map(|(n, t)| (n.clone(), t.as_bytes())));
    for (name, data) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(data).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// A variable's start value in its display unit, e.g. "-10 deg".
pub fn display_value(v: &Variable, x: f64) -> String {
    match (v.kind, v.display_unit, v.unit.and_then(fmi2_slave::units::find)) {
        (Kind::Real, Some(d), Some(u)) => {
            let du = u.display.iter().find(|x| x.name == d).expect("checked by the declaration");
            format!("{} {d}", round_sig(du.factor * x + du.offset))
        }
        (Kind::Real, None, Some(u)) => format!("{} {}", round_sig(x), u.name),
        _ => format!("{x}"),
    }
}

fn round_sig(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let s = format!("{:.6e}", x);
    let v: f64 = s.parse().unwrap_or(x);
    format!("{v}")
}
