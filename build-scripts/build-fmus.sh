#!/usr/bin/env bash
# Builds every FMU of the project in release mode and packs it into dist/:
# the registry's FMUs, a bench proxy for each plant, and an .ssp for each
# system declared in systems/. Needs only the Rust toolchain. Also refreshes
# the committed copies in modelDescription/ (the drift test fails if they
# differ from the build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
target="${CARGO_TARGET_DIR:-$root/target}"
# The workspace's default members: every FMU crate, the packager and the
# master (the FMU crates are cdylibs; nothing here lists them).
cargo build --release --locked
"$target/release/fmu-packager" --lib-dir "$target/release" --out "$root/dist" --docs "$root/docs" \
  --systems "$root/systems" --model-descriptions "$root/modelDescription"
# The same FMUs and systems with the selectors declared as Integers, for
# masters that skip FMI 2.0 Enumeration variables (libcosim, ecos).
"$target/release/fmu-packager" --lib-dir "$target/release" --out "$root/dist/integer-selectors" --docs "$root/docs" \
  --systems "$root/systems" --integer-selectors
