#!/usr/bin/env bash
# Checks the C++ sources against .clang-format and .clang-tidy (both version 14, Debian
# 12). Usage: scripts/lint.sh [format|tidy]... (default: both).
#   format  clang-format --dry-run --Werror over every tracked .cc and .h
#   tidy    clang-tidy over every tracked .cc in build/compile_commands.json (configure
#           and build first: the generated protobuf and DDS headers must exist), two
#           files at a time (MICRODEX_LINT_JOBS to change)
# Exits non-zero, listing the findings, when either is not clean.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=("$@")
((${#steps[@]})) || steps=(format tidy)
status=0
for step in "${steps[@]}"; do
  case "$step" in
    format)
      echo "lint: clang-format"
      git ls-files -z '*.cc' '*.h' | xargs -0 clang-format-14 --dry-run --Werror || status=1
      ;;
    tidy)
      echo "lint: clang-tidy"
      if [[ ! -f build/compile_commands.json ]]; then
        echo "lint: build/compile_commands.json is missing: configure and build first" >&2
        exit 2
      fi
      # Only the tree's own sources and headers: not the generated ones under build/.
      # Not tests/bench/baseline/: the previous search, frozen as the benchmarks' baseline.
      mapfile -t sources < <(git ls-files '*.cc' ':!tests/bench/baseline/*' | sed "s|^|$PWD/|")
      root=$(printf '%s' "$PWD" | sed 's/[].[^$*+?(){}|\\]/\\&/g')
      run-clang-tidy-14 -p build -j "${MICRODEX_LINT_JOBS:-2}" -quiet \
        -header-filter "^$root/(planner|server|client|device|vision|identity|proto|tests|tools|flags|common)/" \
        "${sources[@]}" || status=1
      ;;
    *)
      echo "lint: unknown step '$step' (format or tidy)" >&2
      exit 2
      ;;
  esac
done
exit "$status"
