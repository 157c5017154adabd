#!/usr/bin/env bash
# Builds and runs the sanitized test stages, each in a build tree of its own (two jobs,
# ccache when installed), and fails on any sanitizer report, including one of a server,
# daemon or CLI process that a test started:
#   asan  ASan+UBSan, build-asan/: the unit and integration tests (below)
#   tsan  TSan, build-tsan/: the server, cache and device tests (below)
# Usage: scripts/sanitize.sh [asan|tsan]...   (both stages when none is named)
# Tests pick their stage by the label of their executable (gtest_discover_tests LABELS);
# MICRODEX_TIMEOUT_SCALE stretches the test helpers' waits for the slower binaries.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

# The test executables of each stage; ctest runs the tests labelled with their names.
# Each list holds what has passed under its sanitizer (CI runs both stages). To add,
# each once it has passed (the plan, one tree per sanitizer):
#   asan: planner_tests server_tests integration_tests cli_integration_tests
#         shared_cache_tests device_integration_tests (the unit and integration tests);
#   tsan: integration_tests shared_cache_tests device_integration_tests
#         (the server, cache and device tests, where the threads are).
# Left out on purpose: vision_tests (OpenCV image code), client_tests (their long
# report runs; cli_integration_tests run the same CLI), device_day_tests (25
# executions), the soak and the benchmarks: too slow under the sanitizers for CI.
asan_tests=(device_tests flags_tests)
tsan_tests=(device_tests server_tests)
# How many times slower each stage's processes run: the factor of the helpers' waits
# (MICRODEX_TIMEOUT_SCALE) and of the integration tests' ctest timeouts.
asan_scale=3
tsan_scale=10
# -O1 keeps the sanitized tests fast enough; -g1 gives the reports file:line.
common_flags="-O1 -g1 -fno-omit-frame-pointer"
asan_flags="-fsanitize=address,undefined -fno-sanitize-recover=all"
tsan_flags="-fsanitize=thread"
# UBSan linked statically: only then does it write to UBSAN_OPTIONS' log_path (GCC 12).
asan_link_flags="$asan_flags -static-libubsan"
tsan_link_flags=$tsan_flags

# Runs "$@" and prints its wall and CPU seconds, labelled $1 (CI's stage costs).
timed() {
  local TIMEFORMAT="sanitize.sh: $1: %R s wall, %U s user + %S s sys CPU"
  shift
  time "$@"
  echo "sanitize.sh: load $(cut -d' ' -f1-3 /proc/loadavg)"
}

# Configures and builds stage $1's tree with its sanitizer flags, only the stage's tests.
build_stage() {
  local stage=$1
  local -n targets="${stage}_tests" flags="${stage}_flags" link_flags="${stage}_link_flags"
  local -n scale="${stage}_scale"
  local launcher=()
  if command -v ccache > /dev/null; then
    launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B "build-$stage" -DCMAKE_BUILD_TYPE=None "${launcher[@]}" \
    "-DCMAKE_C_FLAGS=$common_flags $flags" "-DCMAKE_CXX_FLAGS=$common_flags $flags" \
    "-DCMAKE_EXE_LINKER_FLAGS=$link_flags" "-DCMAKE_SHARED_LINKER_FLAGS=$link_flags" \
    "-DMICRODEX_TEST_TIMEOUT_SCALE=$scale" > /dev/null
  cmake --build "build-$stage" -j2 --target "${targets[@]}"
}

# Runs stage $1's tests; the sanitizers write their reports under build-$stage/reports/.
test_stage() {
  local stage=$1
  local -n targets="${stage}_tests" scale="${stage}_scale"
  local reports="$root/build-$stage/reports"
  rm -rf "$reports" && mkdir -p "$reports"
  local labels
  labels="^($(IFS='|'; echo "${targets[*]}"))\$"
  local supp="$root/tests/sanitizers"
  # Without address randomization: GCC 12's sanitizers refuse the memory layout that
  # kernels with more ASLR bits (vm.mmap_rnd_bits 32) give; children inherit it.
  local ctest=(setarch "$(uname -m)" --addr-no-randomize ctest --test-dir "build-$stage"
               -L "$labels" -j2 --output-on-failure)
  local status=0
  if [[ $stage == asan ]]; then
    ASAN_OPTIONS="log_path=$reports/asan" \
    UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1" \
    MICRODEX_TIMEOUT_SCALE=$scale \
      "${ctest[@]}" || status=$?
  else
    TSAN_OPTIONS="log_path=$reports/tsan:suppressions=$supp/tsan.supp:halt_on_error=1:second_deadlock_stack=1" \
    MICRODEX_TIMEOUT_SCALE=$scale \
      "${ctest[@]}" || status=$?
  fi
  if compgen -G "$reports/*" > /dev/null; then
    echo "sanitizer reports of stage $stage:" >&2
    cat "$reports"/* >&2
    status=1
  fi
  return "$status"
}

stages=("$@")
((${#stages[@]})) || stages=(asan tsan)
for stage in "${stages[@]}"; do
  case $stage in
    asan | tsan) ;;
    *) echo "unknown stage '$stage' (asan or tsan)" >&2; exit 2 ;;
  esac
  timed "$stage build" build_stage "$stage"
  timed "$stage tests" test_stage "$stage"
done
