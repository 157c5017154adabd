#!/usr/bin/env bash
# Configures and builds microdex (Release, one tree: build/, two jobs). MICRODEX_WERROR=ON
# makes warnings errors (scripts/test.sh sets it); unset, the tree keeps its setting.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${MICRODEX_WERROR:+-DMICRODEX_WERROR=$MICRODEX_WERROR} > /dev/null
cmake --build build -j2
