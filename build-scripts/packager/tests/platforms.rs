//! `--target` builds: the packager puts each build's library under its FMI
//! platform folder, beside the host's, in one FMU; refuses two builds for
//! one folder; and names the missing file and folder when a build lacks a
//! library. This machine has no cross toolchain, so the libraries here are
//! stand-in files: what is tested is where each build's bytes go.

#![forbid(unsafe_code)]

use fmu_packager::{Build, Platform, Selectors, all_fmus, package};
use std::io::Read;
use std::path::Path;

fn stand_in(dir: &Path, platform: Platform, library: &str, bytes: &[u8]) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join(platform.cargo_file(library)), bytes).unwrap();
}

fn read(fmu: &Path, entry: &str) -> Option<Vec<u8>> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut f = zip.by_name(entry).ok()?;
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes).unwrap();
    Some(bytes)
}

#[test]
fn each_build_goes_under_its_platform_folder_in_one_fmu() {
    let tmp = std::env::temp_dir().join(format!("packager-platforms-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let host_dir = tmp.join("target").join("release");
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs");
    let fmus = all_fmus().unwrap();
    let spec = fmus.iter().find(|f| f.info.model_identifier == "MuscleArmController").unwrap();
    let host = Build::host(&host_dir);
    let windows = Build::for_target("x86_64-pc-windows-gnu", &host_dir).unwrap();
    assert_eq!(windows.lib_dir, tmp.join("target").join("x86_64-pc-windows-gnu").join("release"));
    stand_in(&host.lib_dir, host.platform, spec.library, b"host library");
    stand_in(&windows.lib_dir, windows.platform, spec.library, b"windows library");

    let out = tmp.join("dist");
    let fmu = package(spec, &[host.clone(), windows.clone()], &docs, &out, Selectors::Enumeration).unwrap();
    let id = spec.info.model_identifier;
    assert_eq!(read(&fmu, &Platform::host().path_in_fmu(id)).as_deref(), Some(&b"host library"[..]));
    assert_eq!(read(&fmu, &format!("binaries/win64/{id}.dll")).as_deref(), Some(&b"windows library"[..]));
    assert!(read(&fmu, "modelDescription.xml").is_some());

    // Two builds for one folder: refused, naming both.
    let musl = Build::for_target("x86_64-unknown-linux-musl", &host_dir).unwrap();
    let e = package(spec, &[host.clone(), musl], &docs, &out, Selectors::Enumeration).unwrap_err().to_string();
    assert!(e.contains("both builds for binaries/linux64"), "{e}");

    // A build without the library: the path and the folder are named.
    let mac = Build::for_target("aarch64-apple-darwin", &host_dir).unwrap();
    let e = package(spec, &[host, mac], &docs, &out, Selectors::Enumeration).unwrap_err().to_string();
    assert!(e.contains("aarch64-apple-darwin/release/libmuscle_arm_controller.dylib") && e.contains("binaries/darwin64"), "{e}");

    // A target FMI 2.0 has no folder for.
    assert!(Build::for_target("aarch64-unknown-linux-gnu", &host_dir).is_err());
    std::fs::remove_dir_all(&tmp).unwrap();
}
