#!/usr/bin/env bash
# Builds the microdex images from one build tree (default build/): microdex-server,
# microdex-device, microdex-redis and, once its binary exists, microdex-dashboard, all
# tagged :latest, on the local base of make-base.sh. Root podman with runc (crun fails
# on this machine's hybrid cgroups), no network during the build.
# Usage: build-images.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../../build}" && pwd)"
podman image exists localhost/microdex-base:bookworm \
  || { echo "no base image: run deploy/containers/make-base.sh first" >&2; exit 1; }
context=$(mktemp -d)
trap 'rm -rf "$context"' EXIT
mkdir "$context/bin"
targets=(server device redis)
for binary in server/microdex-server device/daemon/microdex-device client/microdex; do
  [[ -x "$build/$binary" ]] || { echo "missing $build/$binary: build it first" >&2; exit 1; }
  cp "$build/$binary" "$context/bin/"
done
dashboard=$(find "$build" -name microdex-dashboard -type f -executable -print -quit)
if [[ -n "$dashboard" ]]; then
  cp "$dashboard" "$context/bin/"
  targets+=(dashboard)
fi
cp "$here/Containerfile" "$here/server.json" "$here/../dds/cyclonedds-loopback.xml" "$context/"
for target in "${targets[@]}"; do
  podman --runtime runc build --pull=never --network none --format docker \
    --ulimit nofile=4096:4096 --ulimit nproc=4096:4096 \
    --target "$target" -t "localhost/microdex-$target:latest" -f "$context/Containerfile" "$context"
done
echo "built: ${targets[*]/#/microdex-}"
