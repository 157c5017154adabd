#!/usr/bin/env bash
# Installs what is missing, builds, runs every test (ctest prints the summary), then the
# ASan+UBSan stage (scripts/sanitize.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
MICRODEX_WERROR=ON bash scripts/build.sh  # CI: warnings are errors
# The fuzz targets (clang-15, build-fuzz/), whose corpora ctest replays.
bash scripts/fuzz.sh build
bash scripts/install.sh
ctest --test-dir build --output-on-failure -j2 --timeout 600
# Tests again under ASan+UBSan, in a build tree of their own (the script lists which).
bash scripts/sanitize.sh asan
