//! Command line of the packager:
//!
//! ```text
//! fmu-packager [--lib-dir DIR] [--out DIR] [--model-descriptions DIR] [MODEL...]
//! ```
//! Packs every FMU of the project (or the named ones) from the libraries in
//! `--lib-dir` (default target/release) into `--out` (default dist).
//! `--model-descriptions DIR` also writes DIR/<modelIdentifier>.xml, the
//! committed copies the drift test compares against.

use fmu_packager::{FMUS, FmuSpec, find, model_description, package};
use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut lib_dir = PathBuf::from("target/release");
    let mut out = PathBuf::from("dist");
    let mut descriptions: Option<PathBuf> = None;
    let mut names = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |flag: &str| args.next().map(PathBuf::from).ok_or(format!("{flag} needs a value"));
        let r = match a.as_str() {
            "--lib-dir" => value("--lib-dir").map(|v| lib_dir = v),
            "--out" => value("--out").map(|v| out = v),
            "--model-descriptions" => value("--model-descriptions").map(|v| descriptions = Some(v)),
            "-h" | "--help" => {
                println!("usage: fmu-packager [--lib-dir DIR] [--out DIR] [--model-descriptions DIR] [MODEL...]");
                println!("models: {}", FMUS.iter().map(|f| f.info.model_identifier).collect::<Vec<_>>().join(", "));
                return ExitCode::SUCCESS;
            }
            _ if a.starts_with('-') => Err(format!("unknown option {a}")),
            _ => {
                names.push(a);
                Ok(())
            }
        };
        if let Err(e) = r {
            eprintln!("fmu-packager: {e}");
            return ExitCode::from(2);
        }
    }
    let selected: Vec<&FmuSpec> = if names.is_empty() {
        FMUS.iter().collect()
    } else {
        match names.iter().map(|n| find(n).ok_or(n)).collect::<Result<Vec<_>, _>>() {
            Ok(v) => v,
            Err(n) => {
                eprintln!("fmu-packager: no FMU named {n}");
                return ExitCode::from(2);
            }
        }
    };
    let all = names.is_empty();
    for spec in &selected {
        let id = spec.info.model_identifier;
        if let Some(dir) = &descriptions {
            let written = model_description(spec)
                .and_then(|xml| std::fs::create_dir_all(dir).and_then(|_| std::fs::write(dir.join(format!("{id}.xml")), xml)).map_err(|e| e.to_string()));
            if let Err(e) = written {
                eprintln!("fmu-packager: {id}: {e}");
                return ExitCode::FAILURE;
            }
        }
        match package(spec, &lib_dir, &out) {
            Ok(p) => println!("wrote {}", p.display()),
            Err(e) => {
                eprintln!("fmu-packager: {id}: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    // The closed-loop system of all three FMUs, when all were packed.
    if all {
        match fmu_packager::ssp::package(&selected, &out) {
            Ok(paths) => paths.iter().for_each(|p| println!("wrote {}", p.display())),
            Err(e) => {
                eprintln!("fmu-packager: MuscleArmClosedLoop.ssp: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}
