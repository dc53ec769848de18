#!/usr/bin/env bash
# Builds every FMU of the project in release mode and packs it into dist/.
# Needs only the Rust toolchain. Also refreshes the committed copies in
# modelDescription/ (the drift test fails if they differ from the build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
target="${CARGO_TARGET_DIR:-$root/target}"
cargo build --release --locked -p fmu-controller -p fmu-plant -p fmu-reference -p fmu-bench-proxy -p fmu-packager
"$target/release/fmu-packager" --lib-dir "$target/release" --out "$root/dist" --model-descriptions "$root/modelDescription"
