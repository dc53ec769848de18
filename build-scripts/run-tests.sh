#!/usr/bin/env bash
# The project's test command: installs the test environment, builds the
# FMUs into dist/, checks clippy and the API docs, runs the Rust tests (all
# crates, including the ABI check against fmi-sys), the fuzzers over every
# FMU (with a valgrind subset) and the Python tests that drive the packaged
# FMUs.
# Each stage says how long it took, and the whole run at the end (the
# README gives the figures on the 2-core CI machine; the first run also
# installs the environment and builds everything).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
start=$SECONDS
stage() {
  local t=$SECONDS
  echo "== $1"
  shift
  "$@"
  echo "== done in $((SECONDS - t)) s"
}
stage "test environment (apt, pip; log in target/setup-test-env.log)" bash build-scripts/setup-test-env.sh
stage "FMUs into dist/" bash build-scripts/build-fmus.sh
stage "clippy" cargo clippy --workspace --all-targets --locked -- -D warnings
stage "API docs" env RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --workspace --locked
stage "Rust tests" cargo test --workspace --locked
stage "fuzzers (60 s and a valgrind subset)" bash build-scripts/fuzz.sh
stage "Python tests" .venv/bin/python -m pytest -q tests "$@"
echo "== all tests passed in $(( (SECONDS - start) / 60 )) min $(( (SECONDS - start) % 60 )) s"
