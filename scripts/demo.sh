#!/usr/bin/env bash
# The main job: install what is missing, build, start microdex-server on loopback with
# its embedded disk cache, plan the default rotation of the default built-in object
# (the paper's Fig. 7 scenario: 132 degrees, sticky fingers) through the client, print
# the plan and write its storyboard and animation, stop the server; then compute and
# draw the object's maps. Everything goes into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh

mkdir -p out
rm -f out/server.ready
build/server/microdex-server --listen 127.0.0.1:0 --metrics off --cache-dir out/cache \
  --ready-file out/server.ready &
server=$!
trap 'kill -TERM "$server" 2>/dev/null || true' EXIT
for _ in $(seq 200); do [[ -s out/server.ready ]] && break; sleep 0.05; done
port=$(sed -n 's/.*grpc=\([0-9]*\).*/\1/p' out/server.ready)
build/client/microdex plan --server "127.0.0.1:$port" --out out
kill -TERM "$server" && wait "$server" || true
trap - EXIT

build/client/microdex maps --out out
