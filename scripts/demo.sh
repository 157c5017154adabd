#!/usr/bin/env bash
# The main job: install what is missing, build, and plan the default rotation of the
# default built-in object (the paper's Fig. 7 scenario), writing the figures to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build/client/microdex maps --out out
