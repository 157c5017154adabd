#!/usr/bin/env bash
# The install step of the Python package (scripts/install.sh: cmake --install, component
# python) puts `microdex` into a site-packages directory of Debian's python3, where
# `python3 -c "import microdex"` finds it. Installed under a DESTDIR, not into the system.
#     python_install_test.sh BUILD_DIR
set -euo pipefail
build=$1
staging=$(mktemp -d)
trap 'rm -rf "$staging"' EXIT
DESTDIR="$staging" cmake --install "$build" --component python > /dev/null
site=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
test -f "$staging$site/microdex/__init__.py" || { echo "microdex is not installed into $site"; exit 1; }
cd "$staging"
PYTHONPATH="$staging$site" /usr/bin/python3 -c \
  'import microdex, microdex.v1.microdex_pb2_grpc; print("import microdex:", microdex.__file__)'
