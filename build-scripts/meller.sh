#!/usr/bin/env bash
# The main job: builds the FMUs if needed and runs the Meller 2018 suite
# through the Rust master (cosim). Options go to `cosim meller` (see --help),
# e.g. build-scripts/meller.sh --set M-STIFF --out out/stiff
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [ ! -f dist/MuscleArmController.fmu ] || [ ! -f dist/HydraulicMuscleArm.fmu ] \
   || [ -n "$(find fmi2-slave muscle-physics fmu-controller fmu-plant -newer dist/HydraulicMuscleArm.fmu -name '*.rs' 2>/dev/null | head -1)" ]; then
  bash build-scripts/build-fmus.sh
fi
cargo build --release --locked -q -p cosim
exec "${CARGO_TARGET_DIR:-$root/target}/release/cosim" meller "$@"
