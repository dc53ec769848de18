#!/usr/bin/env bash
# Benchmarks through the C ABI. The benches load the release libraries in
# target/release, which `cargo bench` alone does not refresh, so build first.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo build --release --locked
cargo bench --locked -p muscle-arm-controller -p hydraulic-muscle-arm -p pneumatic-pair-controller -p pneumatic-muscle-pair \
  -p first-order-dead-time -p pneumatic-robot-controller -p pneumatic-robot-arm --bench do_step "$@"
# Each system's whole report (`cosim <system>`), wall time of the process:
# the median of five runs.
for system in meller takosoglu hildebrandt; do
  runs=()
  for _ in 1 2 3 4 5; do
    start=$(date +%s%N)
    target/release/cosim "$system" --out "target/bench-report/$system" > /dev/null 2>&1
    runs+=($(( ($(date +%s%N) - start) / 1000000 )))
  done
  median=$(printf '%s\n' "${runs[@]}" | sort -n | sed -n 3p)
  echo "report cosim $system: median ${median} ms of 5 runs (${runs[*]} ms)"
done
# The master against the bare FMU calls (wall time and callgrind), and a
# Meller sweep against its bare bound (docs/master-overhead.md).
bash build-scripts/bench-master.sh
cargo bench --locked -p meller2018 --bench sweep
