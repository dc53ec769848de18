//! Command line of the packager:
//!
//! ```text
//! fmu-packager [--lib-dir DIR] [--out DIR] [--docs DIR] [--systems DIR] [--model-descriptions DIR]
//!              [--integer-selectors] [--target TRIPLE]...
//! ```
//! Packs every FMU of the registry and a proxy for each plant from the
//! libraries in `--lib-dir` (default target/release) into `--out` (default
//! dist), with their pages of `--docs` (default docs), then every system
//! declared in `--systems` (default systems, one .toml each) as an .ssp.
//! `--model-descriptions DIR` also writes `DIR/<modelIdentifier>.xml`, the
//! committed copies the drift test compares against. `--integer-selectors`
//! declares the selectors as Integers instead of Enumerations, for masters
//! that ignore Enumeration variables (the same binaries; see
//! [`fmu_packager::Selectors`]). Each `--target TRIPLE` adds the libraries
//! of `cargo build --release --target TRIPLE` (in `<lib-dir>/../TRIPLE/release`)
//! under that platform's folder, beside the host's: one FMU for several
//! platforms.
#![forbid(unsafe_code)]

use fmu_packager::{Build, Error, Selectors, all_fmus, model_description, package, ssp};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use system_spec::SystemSpec;

fn systems(dir: &Path) -> Result<Vec<SystemSpec>, Error> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files
        .iter()
        .map(|f| {
            let text = std::fs::read_to_string(f).map_err(|e| Error::io(f, e))?;
            Ok(SystemSpec::parse(&text, &f.display().to_string())?)
        })
        .collect()
}

fn main() -> ExitCode {
    let (mut lib_dir, mut out, mut docs, mut system_dir) =
        (PathBuf::from("target/release"), PathBuf::from("dist"), PathBuf::from("docs"), PathBuf::from("systems"));
    let mut descriptions: Option<PathBuf> = None;
    let mut selectors = Selectors::Enumeration;
    let mut targets: Vec<String> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |flag: &str| args.next().map(PathBuf::from).ok_or_else(|| Error::Invalid(format!("{flag} needs a value")));
        let r = match a.as_str() {
            "--lib-dir" => value("--lib-dir").map(|v| lib_dir = v),
            "--out" => value("--out").map(|v| out = v),
            "--docs" => value("--docs").map(|v| docs = v),
            "--systems" => value("--systems").map(|v| system_dir = v),
            "--model-descriptions" => value("--model-descriptions").map(|v| descriptions = Some(v)),
            "--target" => value("--target").map(|v| targets.push(v.display().to_string())),
            "--integer-selectors" => {
                selectors = Selectors::Integer;
                Ok(())
            }
            "-h" | "--help" => {
                println!(
                    "usage: fmu-packager [--lib-dir DIR] [--out DIR] [--docs DIR] [--systems DIR] [--model-descriptions DIR] \
                     [--integer-selectors] [--target TRIPLE]..."
                );
                return ExitCode::SUCCESS;
            }
            _ => Err(Error::Invalid(format!("unknown argument {a}"))),
        };
        if let Err(e) = r {
            eprintln!("fmu-packager: {e}");
            return ExitCode::from(2);
        }
    }
    let result = (|| -> Result<(), Error> {
        let mut builds = vec![Build::host(&lib_dir)];
        for t in &targets {
            builds.push(Build::for_target(t, &lib_dir)?);
        }
        fmu_packager::check_builds(&builds)?;
        let fmus = all_fmus()?;
        for spec in &fmus {
            let id = spec.info.model_identifier;
            if let Some(dir) = &descriptions {
                let xml = model_description(spec).map_err(|e| e.within(id))?;
                std::fs::create_dir_all(dir)
                    .and_then(|_| std::fs::write(dir.join(format!("{id}.xml")), xml))
                    .map_err(|e| Error::Invalid(format!("{id}: {e}")))?;
            }
            println!("wrote {}", package(spec, &builds, &docs, &out, selectors).map_err(|e| e.within(id))?.display());
        }
        for system in systems(&system_dir)? {
            for p in ssp::package(&system, &fmus, &out).map_err(|e| e.within(system.name.clone()))? {
                println!("wrote {}", p.display());
            }
        }
        Ok(())
    })();
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-packager: {e}");
            ExitCode::FAILURE
        }
    }
}
