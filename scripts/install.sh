#!/usr/bin/env bash
# Installs what the build made for users outside the build tree: the Python package
# `microdex` where Debian's python3 finds it (cmake --install, component python; needs
# root for /usr/local). Run after scripts/build.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --install build --component python
