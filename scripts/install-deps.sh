#!/usr/bin/env bash
# Installs the Debian 12 packages microdex builds with, when any is missing.
set -euo pipefail
packages=(cmake g++ make pkg-config libgtest-dev libgmock-dev libbenchmark-dev libglpk-dev
          nlohmann-json3-dev libfmt-dev libpng-dev zlib1g-dev libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler prometheus-cpp-dev libssl-dev openssl python3-grpcio python3-protobuf
          cyclonedds-dev cyclonedds-tools libopencv-dev redis-server libhiredis-dev
          libpugixml-dev libcpp-httplib-dev chromium chromium-driver python3-selenium)
# deploy/'s tests read the manifests (YAML).
packages+=(python3-yaml)
# The libFuzzer targets (fuzz/, scripts/fuzz.sh): clang and its fuzzer runtime.
packages+=(clang-15 libfuzzer-15-dev)
# scripts/lint.sh: clang-format 14 and clang-tidy 14 (run-clang-tidy-14), pinned to Debian 12's.
packages+=(clang-format-14 clang-tidy-14)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
