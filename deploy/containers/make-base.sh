#!/usr/bin/env bash
# Makes the local base image of the microdex images, microdex-base:bookworm, since no
# container registry is reachable: a Debian 12 root made by debootstrap (minbase, with
# the runtime packages of runtime-packages.txt) and `podman import`ed. Needs root,
# debootstrap and podman, and reaches the Debian mirror (like apt-get); run it once,
# before build-images.sh. Usage: make-base.sh [MIRROR] (default deb.debian.org).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
mirror="${1:-http://deb.debian.org/debian}"
image=microdex-base:bookworm
if podman image exists "$image"; then
  echo "$image exists (podman rmi $image to make it again)"
  exit 0
fi
packages=$(grep -v '^#' "$here/runtime-packages.txt" | paste -sd, -)
root=$(mktemp -d /var/tmp/microdex-base.XXXXXX)
trap 'rm -rf "$root"' EXIT
debootstrap --variant=minbase --include="$packages" bookworm "$root" "$mirror"
# Nothing of the package manager's caches in the image.
rm -rf "$root"/var/cache/apt/archives/*.deb "$root"/var/lib/apt/lists/*
tar -C "$root" -c . | podman import --change 'CMD ["/bin/bash"]' - "$image"
echo "made $image"
