#!/usr/bin/env bash
# The project's FMU fuzzers (cosim/fuzz, binary fmu-fuzz) over every FMU in
# dist/: random FMI call sequences checked against the standard's state
# table, mutated FMU states, random parameter sets. Then a subset under
# valgrind memcheck (zero errors, zero bytes definitely lost).
#
#   bash build-scripts/fuzz.sh               # the gate: deterministic (below)
#   bash build-scripts/fuzz.sh --minutes 10  # a campaign: a clock seed (printed), then valgrind
#
# The gate (what the test command runs) decides nothing by chance: it
# replays every case of the regression corpus (cosim/fuzz/corpus/
# regressions.txt), then runs each seed of cosim/fuzz/corpus/seeds.txt for
# a fixed number of cases per FMU and mode, then the valgrind subset with
# seed 7. A campaign explores new cases and never decides a submission;
# a finding it makes is fixed, and its seed and case go into the corpus.
#
# Every finding is printed with the command that replays its case alone
# (copy-paste it from the repository's root); a call that hangs ends the
# run with that command. Needs dist/ (build-scripts/build-fmus.sh) and
# valgrind (setup-test-env.sh).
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
corpus=cosim/fuzz/corpus
# A call over 5 s is a finding in the gate (calls take micro- to
# milliseconds; the proxies wait 20 ms for a lost reply): generous enough
# that a loaded machine cannot fail it.
limit=(--call-limit 5 --hang 60)
# The valgrind subset, single-threaded like the fuzzer, runs beside it on
# the second core; its output is printed when both are done.
valgrind_pid=""
if [ "$valgrind" = 1 ]; then
  mkdir -p target
  # Calls run about 50 times slower under valgrind: generous call limits.
  valgrind -q --error-exitcode=99 --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite \
    "$fuzz" --seed 7 --cases 30 --steps 100 --max-calls 100 --call-limit 30 --hang 600 \
    > target/fuzz-valgrind.log 2> >(quiet 2>> target/fuzz-valgrind.log) &
  valgrind_pid=$!
fi
status=0
if [ -n "$minutes" ]; then
  "$fuzz" --seconds "$((minutes * 60))" 2> >(quiet) || status=$?
else
  run() { "$fuzz" "$@" "${limit[@]}" 2> >(quiet) || status=$?; }
  run --replay "$corpus/regressions.txt"
  # The proxies in processes of their own: what their benches answer
  # depends on timing, and so does their heap, which would otherwise
  # change the memory layout, and with it the path of a sequence case
  # (freed state pointers reused), of every FMU fuzzed after them.
  plain=() proxies=()
  for f in dist/*.fmu; do
    case "$f" in
      *Proxy.fmu) proxies+=(--fmu "$f") ;;
      *) plain+=(--fmu "$f") ;;
    esac
  done
  for seed in $(sed 's/#.*//' "$corpus/seeds.txt"); do
    for group in plain proxies; do
      declare -n fmus="$group"
      run "${fmus[@]}" --seed "$seed" --mode sequence --cases 1500
      run "${fmus[@]}" --seed "$seed" --mode states --cases 1500
      run "${fmus[@]}" --seed "$seed" --mode parameters --cases 40 --steps 300
      unset -n fmus
    done
  done
fi
if [ -n "$valgrind_pid" ]; then
  vstatus=0
  wait "$valgrind_pid" || vstatus=$?
  echo "fuzz.sh: the subset under valgrind memcheck (seed 7, 30 cases a mode and FMU):"
  cat target/fuzz-valgrind.log
  if [ "$vstatus" != 0 ]; then
    echo "fuzz.sh: valgrind found errors or leaks (exit $vstatus); the log is above" >&2
    status=$vstatus
  fi
fi
exit "$status"
