#!/usr/bin/env bash
# The main job: install what is missing, build, plan the default rotation of the
# default built-in object (the paper's Fig. 7 scenario: 132 degrees, sticky fingers)
# with its storyboard and animation, then compute and draw its maps, into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build/client/microdex plan --out out
build/client/microdex maps --out out
