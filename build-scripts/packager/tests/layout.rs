//! The architecture as a test: unsafe code only at the two C boundaries,
//! and no generic crate depending on anything that names a system.
#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() && !name.starts_with('.') && name != "target" {
            rust_files(&p, out);
        } else if name.ends_with(".rs") {
            out.push(p);
        }
    }
}

/// Whether a line holds unsafe code: an unsafe block, function, impl or
/// attribute (not a function-pointer type, a lint name, a comment or text
/// in a string).
fn unsafe_code(line: &str) -> bool {
    let code = line.split("//").next().unwrap_or("");
    // Drop string literals.
    let code: String = code.split('"').step_by(2).collect::<Vec<_>>().join("\"\"");
    let words: Vec<&str> =
        code.split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '{' || c == '(')).filter(|w| !w.is_empty()).collect();
    words.windows(2).any(|w| w[0] == "unsafe" && (w[1].starts_with('{') || w[1] == "impl" || w[1] == "fn" || w[1].starts_with('(')))
        || code.contains("unsafe {")
        || code.contains("#[unsafe(")
        || (code.contains("unsafe extern") && code.contains(" fn ") && !code.contains("fn("))
}

/// The only places allowed to contain `unsafe`.
const BOUNDARIES: [&str; 2] = ["fmi2/slave/src/boundary", "fmi2/host/src/ffi"];

#[test]
fn unsafe_code_lives_only_at_the_two_c_boundaries() {
    let root = root();
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    assert!(files.len() > 50, "found only {} Rust files", files.len());
    let mut offenders = Vec::new();
    for f in &files {
        let rel = f.strip_prefix(&root).unwrap().to_string_lossy().replace('\\', "/");
        if BOUNDARIES.iter().any(|b| rel.starts_with(b)) {
            continue;
        }
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            if unsafe_code(line) {
                offenders.push(format!("{rel}:{}: {}", n + 1, line.trim()));
            }
        }
        // Every crate root outside the boundaries forbids unsafe code.
        if rel.ends_with("src/lib.rs") || rel.ends_with("src/main.rs") || rel.contains("/tests/") || rel.contains("/benches/") {
            let allowed = rel == "fmi2/slave/src/lib.rs" || rel == "fmi2/host/src/lib.rs";
            let forbids = text.contains("#![forbid(unsafe_code)]");
            let denies = text.contains("#![deny(unsafe_code)]");
            if !(forbids || (allowed && denies)) {
                offenders.push(format!("{rel}: does not forbid unsafe_code"));
            }
        }
    }
    assert!(offenders.is_empty(), "unsafe outside the C boundaries:\n{}", offenders.join("\n"));
}

fn dependencies(manifest: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(manifest).unwrap_or_else(|e| panic!("{}: {e}", manifest.display()));
    let doc: toml::Table = text.parse().unwrap();
    ["dependencies", "dev-dependencies"]
        .iter()
        .filter_map(|k| doc.get(*k).and_then(|d| d.as_table()))
        .flat_map(|t| t.keys().cloned())
        .collect()
}

#[test]
fn the_generic_layers_know_no_system() {
    let root = root();
    // The generic layers, by folder.
    let generic = [
        "fmi2/schema",
        "fmi2/slave",
        "fmi2/host",
        "fmi2/plant",
        "physics/ode",
        "physics/signals",
        "physics/parameters",
        "systems/spec",
        "cosim/core",
        "cosim/fuzz",
    ];
    // Crates that name a system, a muscle, a paper or an FMU, read from the
    // tree: every crate of physics/ that is not generic (muscles, valves,
    // bodies), every experiment crate, every FMU crate (a cdylib; the
    // libraries of fmu-common, such as the bench protocol, are generic),
    // the packager.
    let crate_names = |folder: &str| -> Vec<(String, String)> {
        std::fs::read_dir(root.join(folder))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.join("Cargo.toml").is_file())
            .map(|p| {
                let manifest: toml::Table = std::fs::read_to_string(p.join("Cargo.toml")).unwrap().parse().unwrap();
                let name = manifest["package"]["name"].as_str().unwrap().to_owned();
                (format!("{folder}/{}", p.file_name().unwrap().to_str().unwrap()), name)
            })
            .collect()
    };
    let mut specific_crates: Vec<String> = ["physics", "cosim/experiments", "fmu-plant", "fmu-controller", "fmu-common"]
        .iter()
        .flat_map(|f| crate_names(f))
        .filter(|(dir, _)| !generic.contains(&dir.as_str()))
        .filter(|(dir, _)| {
            !dir.starts_with("fmu-") || std::fs::read_to_string(root.join(dir).join("Cargo.toml")).is_ok_and(|m| m.contains("cdylib"))
        })
        .map(|(_, name)| name)
        .collect();
    specific_crates.push("fmu-packager".to_owned());
    for expected in ["hydraulics", "muscle-pair", "pneumatic-robot", "two-link", "meller2018", "hydraulic-muscle-arm"] {
        assert!(specific_crates.iter().any(|c| c == expected), "the scan misses {expected}");
    }
    let specific = |name: &str| specific_crates.iter().any(|c| c == name);
    for crate_dir in generic {
        for dep in dependencies(&root.join(crate_dir).join("Cargo.toml")) {
            assert!(!specific(&dep), "{crate_dir} depends on {dep}, which names a system");
        }
    }
}

#[test]
fn the_scan_sees_unsafe_code_and_only_that() {
    for yes in [
        "    unsafe { x() }",
        "pub unsafe fn f() {}",
        "unsafe impl Send for X {}",
        "#[unsafe(no_mangle)]",
        "pub unsafe extern \"C\" fn f(c: u8) {}",
    ] {
        assert!(unsafe_code(yes), "{yes}");
    }
    for no in ["type F = Option<unsafe extern \"C\" fn(u8)>;", "#![forbid(unsafe_code)]", "// unsafe { }", "let s = \"unsafe { }\";"] {
        assert!(!unsafe_code(no), "{no}");
    }
}
