#!/usr/bin/env bash
# Configures and builds microdex (Release, one tree: build/, two jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j2
