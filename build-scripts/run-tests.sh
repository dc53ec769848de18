#!/usr/bin/env bash
# The project's test command: installs the test environment, builds the
# FMUs into dist/, checks the layout (rustfmt), clippy and the API docs, runs the Rust tests (all
# crates, including the ABI check against fmi-sys), the fuzzers over every
# FMU (deterministic: the regression corpus and the committed seeds, with a
# valgrind subset) and the Python tests that drive the packaged FMUs.
#
#   bash build-scripts/run-tests.sh                  # every stage
#   bash build-scripts/run-tests.sh --stage fuzz     # one stage (env, fmus, fmt, clippy, docs, rust, fuzz, python)
#   bash build-scripts/run-tests.sh -k hil           # arguments after the options go to pytest
#
# Nothing in it is drawn by chance: the same tree gives the same verdict.
# Each stage says how long it took, and the whole run at the end; a stage
# that fails is named on the last line with the command that reruns only
# it. A single stage assumes the ones before it have run once (the
# environment, dist/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
only=""
if [ "${1:-}" = "--stage" ]; then
  only="${2:?--stage needs a name: env, fmus, fmt, clippy, docs, rust, fuzz or python}"
  shift 2
fi
start=$SECONDS
ran=0
stage() {
  local name="$1" what="$2"
  shift 2
  [ -n "$only" ] && [ "$only" != "$name" ] && return 0
  ran=1
  local t=$SECONDS
  echo "== $what"
  if ! "$@"; then
    echo "== FAILED: stage '$name' ($what) after $((SECONDS - t)) s; rerun only it with: bash build-scripts/run-tests.sh --stage $name"
    exit 1
  fi
  echo "== done in $((SECONDS - t)) s"
}
if [ -z "$only" ]; then
  # The environment (apt, pip: mostly waiting for downloads) installs while
  # the FMUs build; its stage reports when both are done.
  mkdir -p target
  bash build-scripts/setup-test-env.sh > target/setup-test-env.out 2>&1 &
  env_pid=$!
  env_wait() {
    local rc=0
    wait "$env_pid" || rc=$?
    cat target/setup-test-env.out
    return "$rc"
  }
  stage fmus "FMUs into dist/ (the test environment installs meanwhile)" bash build-scripts/build-fmus.sh
  stage env "test environment (apt, pip; log in target/setup-test-env.log)" env_wait
else
  stage env "test environment (apt, pip; log in target/setup-test-env.log)" bash build-scripts/setup-test-env.sh
  stage fmus "FMUs into dist/" bash build-scripts/build-fmus.sh
fi
stage fmt "rustfmt (rustfmt.toml)" cargo fmt --all --check
stage clippy "clippy" cargo clippy --workspace --all-targets --locked -- -D warnings
stage docs "API docs" env RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --workspace --locked
stage rust "Rust tests" cargo test --workspace --locked
stage fuzz "fuzzers (regression corpus, committed seeds, a valgrind subset)" bash build-scripts/fuzz.sh
stage python "Python tests (two workers)" .venv/bin/python -m pytest -q -n 2 --dist loadfile tests "$@"
if [ "$ran" = 0 ]; then
  echo "run-tests.sh: no stage named '$only' (env, fmus, fmt, clippy, docs, rust, fuzz, python)" >&2
  exit 2
fi
what="all tests passed"
[ -n "$only" ] && what="stage '$only' passed"
echo "== $what in $(( (SECONDS - start) / 60 )) min $(( (SECONDS - start) % 60 )) s"
