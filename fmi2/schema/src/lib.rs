//! The standard's data definitions, written once and used by both sides:
//! the slave layer writes modelDescription.xml with these types, the master
//! reads it with the same ones; the packager writes SSP files, the master
//! reads them.
//!
//! - [`c_api`], the C types of `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`
//! - [`model_description`], modelDescription.xml (FMI 2.0, co-simulation part)
//! - [`ssd`], SystemStructure.ssd of an .ssp archive (SSP 1.0)
//! - [`ssv`], SSP parameter value files (.ssv)
//! - [`units`], units as models declare them, a catalogue of SI units, and
//!   quantities with units (`-15 deg`)
//!
//! Element names carry the SSP namespace prefixes when written; quick-xml
//! matches element names by their local part when reading, so the readers
//! accept any prefix (or none).
#![forbid(unsafe_code)]

pub mod c_api;
pub mod model_description;
pub mod ssd;
pub mod ssv;
pub mod units;
mod xml;

pub use model_description::ModelDescription;
pub use xml::{from_xml, to_xml};

/// The exponents of the SI base units of a unit (FMI 2.0 `BaseUnit`, SSP
/// `ssc:BaseUnit`): kg, m, s, A, K, mol, cd, rad. Zero exponents are left
/// out when written (their default).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct BaseUnit {
    #[serde(rename = "@kg", default, skip_serializing_if = "is_zero")]
    pub kg: i32,
    #[serde(rename = "@m", default, skip_serializing_if = "is_zero")]
    pub m: i32,
    #[serde(rename = "@s", default, skip_serializing_if = "is_zero")]
    pub s: i32,
    #[serde(rename = "@A", default, skip_serializing_if = "is_zero")]
    pub a: i32,
    #[serde(rename = "@K", default, skip_serializing_if = "is_zero")]
    pub k: i32,
    #[serde(rename = "@mol", default, skip_serializing_if = "is_zero")]
    pub mol: i32,
    #[serde(rename = "@cd", default, skip_serializing_if = "is_zero")]
    pub cd: i32,
    #[serde(rename = "@rad", default, skip_serializing_if = "is_zero")]
    pub rad: i32,
}

impl BaseUnit {
    /// From exponents in the order kg, m, s, A, K, mol, cd, rad.
    pub const fn of(e: [i32; 8]) -> BaseUnit {
        BaseUnit { kg: e[0], m: e[1], s: e[2], a: e[3], k: e[4], mol: e[5], cd: e[6], rad: e[7] }
    }
}

fn is_zero(v: &i32) -> bool {
    *v == 0
}

/// Where an FMU keeps each platform's binary:
/// `binaries/<folder>/<modelIdentifier>.<ext>` (FMI 2.0 §2.4).
pub mod binaries {
    /// Where a platform's shared library goes in an FMU, and what cargo
    /// names it.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Platform {
        /// The FMI 2.0 platform folder: win32, win64, linux32, linux64,
        /// darwin64.
        pub folder: &'static str,
        /// What cargo puts before and after a library's name (`lib`, `.so`).
        pub prefix: &'static str,
        pub suffix: &'static str,
    }

    const fn platform(folder: &'static str, prefix: &'static str, suffix: &'static str) -> Platform {
        Platform { folder, prefix, suffix }
    }

    impl Platform {
        /// The platform this program was built for.
        pub fn host() -> Platform {
            let (prefix, suffix) = (std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX);
            let folder = match (std::env::consts::OS, std::env::consts::ARCH) {
                ("linux", "x86") => "linux32",
                ("windows", "x86_64") => "win64",
                ("windows", "x86") => "win32",
                ("macos", _) => "darwin64",
                _ => "linux64",
            };
            platform(folder, prefix, suffix)
        }

        /// The platform of a Rust target triple (`x86_64-pc-windows-gnu`),
        /// or why FMI 2.0 has no folder for it.
        pub fn of_target(triple: &str) -> Result<Platform, String> {
            let arch = triple.split('-').next().unwrap_or("");
            let bits64 = matches!(arch, "x86_64" | "aarch64");
            let bits32 = matches!(arch, "i686" | "i586" | "i386");
            Ok(match () {
                _ if triple.contains("-windows") && arch == "x86_64" => platform("win64", "", ".dll"),
                _ if triple.contains("-windows") && bits32 => platform("win32", "", ".dll"),
                _ if triple.contains("-linux") && arch == "x86_64" => platform("linux64", "lib", ".so"),
                _ if triple.contains("-linux") && bits32 => platform("linux32", "lib", ".so"),
                // FMI 2.0 has one folder for 64-bit macOS; an FMU that
                // needs both Intel and Apple silicon carries a universal
                // binary there.
                _ if triple.contains("-apple-darwin") && bits64 => platform("darwin64", "lib", ".dylib"),
                _ => {
                    return Err(format!(
                        "FMI 2.0 defines no platform folder for `{triple}` (only win32, win64, linux32, linux64 and darwin64: \
                         x86 Windows and Linux, 64-bit macOS)"
                    ));
                }
            })
        }

        /// `<modelIdentifier>.so`, `.dll` or `.dylib`.
        pub fn file_name(&self, model_identifier: &str) -> String {
            format!("{model_identifier}{}", self.suffix)
        }

        /// The path of the binary inside the FMU archive.
        pub fn path_in_fmu(&self, model_identifier: &str) -> String {
            format!("binaries/{}/{}", self.folder, self.file_name(model_identifier))
        }

        /// The file cargo writes for library crate `lib_name`.
        pub fn cargo_file(&self, lib_name: &str) -> String {
            format!("{}{lib_name}{}", self.prefix, self.suffix)
        }
    }

    /// The platform folder of FMI 2.0 for this build.
    pub fn platform_folder() -> &'static str {
        Platform::host().folder
    }

    /// The path of this build's binary inside the FMU archive.
    pub fn path_in_fmu(model_identifier: &str) -> String {
        Platform::host().path_in_fmu(model_identifier)
    }

    #[cfg(test)]
    mod tests {
        use super::Platform;

        #[test]
        fn target_triples_map_to_their_fmi_folders_and_file_names() {
            let cases = [
                ("x86_64-pc-windows-gnu", "binaries/win64/M.dll", "lib.dll"),
                ("x86_64-pc-windows-msvc", "binaries/win64/M.dll", "lib.dll"),
                ("i686-pc-windows-msvc", "binaries/win32/M.dll", "lib.dll"),
                ("x86_64-unknown-linux-gnu", "binaries/linux64/M.so", "liblib.so"),
                ("x86_64-unknown-linux-musl", "binaries/linux64/M.so", "liblib.so"),
                ("i686-unknown-linux-gnu", "binaries/linux32/M.so", "liblib.so"),
                ("aarch64-apple-darwin", "binaries/darwin64/M.dylib", "liblib.dylib"),
                ("x86_64-apple-darwin", "binaries/darwin64/M.dylib", "liblib.dylib"),
            ];
            for (triple, in_fmu, cargo) in cases {
                let p = Platform::of_target(triple).unwrap();
                assert_eq!((p.path_in_fmu("M").as_str(), p.cargo_file("lib").as_str()), (in_fmu, cargo), "{triple}");
            }
            for triple in ["aarch64-unknown-linux-gnu", "wasm32-unknown-unknown", "thumbv7em-none-eabihf"] {
                assert!(Platform::of_target(triple).unwrap_err().contains("no platform folder"), "{triple}");
            }
            assert_eq!(Platform::of_target("x86_64-unknown-linux-gnu").unwrap(), Platform::host());
        }
    }
}
