#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest prints the summary).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bash scripts/install.sh
ctest --test-dir build --output-on-failure -j2 --timeout 600
