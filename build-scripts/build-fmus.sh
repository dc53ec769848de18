#!/usr/bin/env bash
# Builds every FMU of the project in release mode and packs it into dist/:
# the registry's FMUs, a bench proxy for each plant, and an .ssp for each
# system declared in systems/. Needs only the Rust toolchain. Also refreshes
# the committed copies in modelDescription/ (the drift test fails if they
# differ from the build).
#
#   bash build-scripts/build-fmus.sh [--target TRIPLE]...
#
# Each --target also builds the libraries for that Rust target (its standard
# library and a linker must be installed, e.g. `rustup target add
# x86_64-pc-windows-gnu` and mingw-w64) and puts them into the same FMUs
# under that platform's folder (binaries/win64, ...), beside the host's.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
target="${CARGO_TARGET_DIR:-$root/target}"
triples=()
while [ $# -gt 0 ]; do
  case "$1" in
    --target)
      [ $# -ge 2 ] || { echo "build-fmus.sh: --target needs a Rust target triple" >&2; exit 2; }
      triples+=("$2")
      shift 2
      ;;
    *) echo "build-fmus.sh: unknown argument $1 (usage: build-fmus.sh [--target TRIPLE]...)" >&2; exit 2 ;;
  esac
done
# The workspace's default members: every FMU crate, the packager and the
# master (the FMU crates are cdylibs; nothing here lists them).
cargo build --release --locked
targets=()
for triple in "${triples[@]}"; do
  # Only the FMU libraries (each FMU crate's folder is its crate name):
  # the master and the packager run here.
  packages=()
  for manifest in $(grep -l cdylib fmu-*/*/Cargo.toml); do
    packages+=(-p "$(basename "$(dirname "$manifest")")")
  done
  cargo build --release --locked --target "$triple" --lib "${packages[@]}"
  targets+=(--target "$triple")
done
"$target/release/fmu-packager" --lib-dir "$target/release" --out "$root/dist" --docs "$root/docs" \
  --systems "$root/systems" --model-descriptions "$root/modelDescription" "${targets[@]}"
# The same FMUs and systems with the selectors declared as Integers, for
# masters that skip FMI 2.0 Enumeration variables (libcosim, ecos).
"$target/release/fmu-packager" --lib-dir "$target/release" --out "$root/dist/integer-selectors" --docs "$root/docs" \
  --systems "$root/systems" --integer-selectors "${targets[@]}"
