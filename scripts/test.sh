#!/usr/bin/env bash
# Installs what is missing, builds, runs every test (ctest prints the summary), then the
# sanitizer stages (scripts/sanitize.sh): ASan+UBSan, then TSan.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
MICRODEX_WERROR=ON bash scripts/build.sh  # CI: warnings are errors
# The fuzz targets (clang-15, build-fuzz/), whose corpora ctest replays.
bash scripts/fuzz.sh build
bash scripts/install.sh
ctest --test-dir build --output-on-failure -j2 --timeout 600
# Tests again under ASan+UBSan and under TSan, each in a build tree of its own (the
# script lists which tests); each stage prints its build and test times.
bash scripts/sanitize.sh asan tsan
