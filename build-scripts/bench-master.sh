#!/usr/bin/env bash
# The master's cost per closed-loop step against the raw sum of its FMUs'
# calls (cosim/core/benches/master.rs), for each system's default .ssp:
# wall time (medians of 7 runs in alternation), then instructions counted
# by callgrind in the measured functions alone, which no load changes.
# Needs dist/ (build-scripts/build-fmus.sh) and valgrind. A benchmark,
# never a test; docs/master-overhead.md says what the numbers mean.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo bench --locked -p cosim --bench master
bench=$(cargo bench --locked -p cosim --bench master --no-run --message-format=json 2>/dev/null |
  python3 -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == "master":
        print(m["executable"])')
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo
echo "instructions per closed-loop step (callgrind, the measured run alone)"
printf '%-16s %12s %12s %8s\n' system bare master ratio
for system in meller2018 takosoglu2020 hildebrandt2005; do
  declare -A ir=()
  for mode in bare master; do
    valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" --collect-atstart=no --toggle-collect='*measured_*' \
      "$bench" --system "$system" --only "$mode" --repeats 1 > "$tmp/out" 2> "$tmp/err"
    steps=$(sed -n 's/^steps //p' "$tmp/out")
    ir[$mode]=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$tmp/err")
  done
  python3 -c "b, m, s = ${ir[bare]}, ${ir[master]}, $steps; print(f'{\"$system\":<16} {b / s:>12.0f} {m / s:>12.0f} {m / b:>8.3f}')"
done
