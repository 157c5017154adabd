#!/usr/bin/env bash
# The main job: install what is missing, build, start microdex-server on loopback with
# its embedded disk cache, plan the default rotation of the default built-in object
# (the paper's Fig. 7 scenario: 132 degrees, sticky fingers) through the client, print
# the plan and write its storyboard and animation; compare sticky and non-sticky
# fingers from a start where they differ (out/arbitrary_compare.png); execute it on
# the simulated stage (microdex-device over Cyclone DDS, loopback only, a DDS domain of
# the demo's own) and print the tracked error, with microdex-dashboard serving the lab's
# live pages of that server on loopback (its URL is printed); stop the three; then
# compute and draw
# the object's maps. Everything goes into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bash scripts/install.sh

mkdir -p out
rm -f out/server.ready out/device.ready out/dashboard.ready
export CYCLONEDDS_URI="file://$PWD/deploy/dds/cyclonedds-loopback.xml"
domain=42  # the demo's own DDS domain
build/device/daemon/microdex-device --domain "$domain" --stage sim \
  --ready-file out/device.ready > out/device.log 2>&1 &
device=$!
build/server/microdex-server --listen 127.0.0.1:0 --metrics off --cache-dir out/cache \
  --ready-file out/server.ready --device-domain "$domain" &
server=$!
trap 'kill -TERM "$server" "$device" 2>/dev/null || true' EXIT
for _ in $(seq 400); do [[ -s out/server.ready && -s out/device.ready ]] && break; sleep 0.05; done
port=$(sed -n 's/.*grpc=\([0-9]*\).*/\1/p' out/server.ready)
build/client/dashboard/microdex-dashboard --server "127.0.0.1:$port" --http 127.0.0.1:0 \
  --ready-file out/dashboard.ready > out/dashboard.log 2>&1 &
dashboard=$!
trap 'kill -TERM "$server" "$device" "$dashboard" 2>/dev/null || true' EXIT
for _ in $(seq 400); do [[ -s out/dashboard.ready ]] && break; sleep 0.05; done
http_port=$(sed -n 's/^http=\([0-9]*\)$/\1/p' out/dashboard.ready)
[[ -n "$http_port" ]] || { echo "demo: microdex-dashboard did not start; see out/dashboard.log" >&2; exit 1; }
echo "the live dashboard of this server: http://127.0.0.1:$http_port/ (open it in a browser while the demo runs;"
echo "  'bash scripts/lab.sh' starts a server, a simulated device and the dashboard that serve until Ctrl-C)"
build/client/microdex plan --server "127.0.0.1:$port" --out out
# The paper's effect (Fig. 7 against Fig. 9) from one start, fingers 0 and 2 at samples
# 286 and 58: with adhesion the two fingers roll the object the whole way; without it
# the grasp needs a third finger added first, a regrasp that costs 150 um more.
echo "sticky against non-sticky fingers from one start:"
build/client/microdex plan --server "127.0.0.1:$port" --compare sticky,non-sticky \
  --start 0:286,2:58 --out out
echo "executing the plan on the simulated stage (microdex-device, DDS domain $domain):"
build/client/microdex execute --server "127.0.0.1:$port"
kill -TERM "$server" "$device" "$dashboard" && wait "$server" "$device" "$dashboard" || true
trap - EXIT

build/client/microdex maps --out out
