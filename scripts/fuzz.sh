#!/usr/bin/env bash
# The libFuzzer targets of fuzz/ (fuzz/README.md), built with clang-15 under ASan and
# UBSan in build-fuzz/, apart from the main build.
#   scripts/fuzz.sh build              configure and build every target
#   scripts/fuzz.sh TARGET SECONDS     fuzz TARGET (e.g. object_svg) for SECONDS; new
#                                      inputs go to build-fuzz/corpus/TARGET, crashes to
#                                      build-fuzz/crashes/TARGET
#   scripts/fuzz.sh replay [TARGET...] run each target (all by default) once over every
#                                      input of its committed corpus: any crash fails
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${MICRODEX_FUZZ_BUILD:-$root/build-fuzz}
targets=(object_json object_svg object_dxf config map_entry experiment_merge proto_model
         dashboard_form)

usage() {
  sed -n '2,9s/^# \{0,1\}//p' "$0" >&2
  exit 2
}

build_all() {
  # ccache when there is one: the instrumented objects are rebuilt only when changed.
  local launcher=()
  if command -v ccache > /dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  # -O1 and line tables only: the usual fuzzing build, and the cheapest to compile.
  CC=clang-15 CXX=clang++-15 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" -DCMAKE_C_FLAGS="-O1" \
    -DMICRODEX_FUZZ=ON -DMICRODEX_BUILD_TESTS=OFF "${launcher[@]}" > /dev/null
  cmake --build "$build" -j2 --target microdex_fuzzers
}

binary() {
  local target=$1
  [[ " ${targets[*]} " == *" $target "* ]] || { echo "unknown fuzz target '$target' (${targets[*]})" >&2; exit 2; }
  local bin=$build/fuzz/${target}_fuzzer
  [[ -x $bin ]] || { echo "$bin is not built: run 'scripts/fuzz.sh build'" >&2; exit 1; }
  echo "$bin"
}

# The uploads of the dashboard_form target go under TMPDIR: one of our own.
export TMPDIR=${TMPDIR:-/tmp}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

case "${1:-}" in
  build)
    build_all
    ;;
  replay)
    shift
    (($#)) || set -- "${targets[@]}"
    failed=0
    for target in "$@"; do
      bin=$(binary "$target")
      inputs=("$root/fuzz/corpus/$target"/*)
      # -runs=0 runs the inputs once each and stops; -rss_limit_mb and -timeout make a
      # runaway input a failure as well; -dict fails on a dictionary libFuzzer cannot read.
      if "$bin" -runs=0 -rss_limit_mb=2048 -timeout=60 -dict="$root/fuzz/dict/$target.dict" \
          "${inputs[@]}" > "$build/replay-$target.log" 2>&1; then
        echo "$target: ${#inputs[@]} inputs passed"
      else
        echo "$target: FAILED (log: $build/replay-$target.log)"
        tail -n 40 "$build/replay-$target.log"
        failed=1
      fi
    done
    exit $failed
    ;;
  ''|-h|--help)
    usage
    ;;
  *)
    (($# == 2)) && [[ $2 =~ ^[0-9]+$ ]] || usage
    target=$1 seconds=$2
    bin=$(binary "$target")
    mkdir -p "$build/corpus/$target" "$build/crashes/$target"
    # Inputs of up to 16 KiB (a small study's shard files are about 4 KiB each).
    exec "$bin" -max_total_time="$seconds" -max_len=16384 -timeout=30 -rss_limit_mb=2048 \
      -dict="$root/fuzz/dict/$target.dict" -artifact_prefix="$build/crashes/$target/" \
      -print_final_stats=1 "$build/corpus/$target" "$root/fuzz/corpus/$target"
    ;;
esac
