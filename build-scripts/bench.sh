#!/usr/bin/env bash
# Benchmarks through the C ABI. The benches load target/release/lib*.so,
# which `cargo bench` alone does not refresh, so build it first.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo build --release --locked -p fmu-controller -p fmu-plant
cargo bench --locked -p fmu-controller -p fmu-plant --bench do_step "$@"
