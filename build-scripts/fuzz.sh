#!/usr/bin/env bash
# The project's FMU fuzzers (cosim/fuzz, binary fmu-fuzz) over every FMU in
# dist/: random FMI call sequences checked against the standard's state
# table, mutated FMU states, random parameter sets. Then a subset under
# valgrind memcheck (zero errors, zero bytes definitely lost).
#
#   bash build-scripts/fuzz.sh               # CI: 30 s with seed 1, 30 s with a seed from the clock, valgrind
#   bash build-scripts/fuzz.sh --minutes 10  # a campaign: 10 minutes with a clock seed, then valgrind
#
# Every finding is printed with the command that replays its case alone;
# a call that hangs ends the run with that command. Needs dist/ (run
# build-scripts/build-fmus.sh first) and valgrind (setup-test-env.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
minutes=""
valgrind=1
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --no-valgrind) valgrind=0; shift ;;
    *) echo "fuzz.sh: unknown argument $1 (use --minutes N, --no-valgrind)" >&2; exit 2 ;;
  esac
done
# The workspace's default members, as build-fmus.sh builds them (a build of
# fmu-fuzz alone would compile its dependencies again with other features).
cargo build --release --locked -q
# The fuzzer instantiates without a logger on purpose; the FMUs then say
# so on stderr, once per try. Those lines are dropped, nothing else.
quiet() { grep -v "no logger callback given; refusing to instantiate" >&2 || true; }
fuzz=target/release/fmu-fuzz
if [ -n "$minutes" ]; then
  "$fuzz" --seconds "$((minutes * 60))" 2> >(quiet)
else
  "$fuzz" --seed 1 --seconds 30 2> >(quiet)
  "$fuzz" --seconds 30 2> >(quiet)
fi
if [ "$valgrind" = 1 ]; then
  echo "fuzz.sh: a subset under valgrind memcheck"
  # Calls run about 50 times slower under valgrind: generous call limits.
  valgrind -q --error-exitcode=99 --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite \
    "$fuzz" --seed 7 --cases 40 --steps 100 --max-calls 100 --call-limit 30 --hang 600 2> >(quiet)
fi
