#!/usr/bin/env bash
# The lab on loopback: microdex-device (simulated stage, Cyclone DDS on `lo` only, a DDS
# domain of its own), microdex-server with the device and microdex-dashboard; prints
# the dashboard's URL and serves until Ctrl-C (or SIGTERM), then stops all three.
#
#   scripts/lab.sh [--build DIR] [--dir DIR] [--http-port N] [--tokens-file FILE] [--domain N]
#
# --build   the build tree with the binaries (default build/; scripts/build.sh makes it)
# --dir     state: logs, the map cache, the jobs and the device's execution recordings
#           (DIR/recordings; default out/lab)
# --http-port  the dashboard's port on 127.0.0.1 (default 8080; 0 picks a free one)
# --tokens-file  require these bearer tokens at the server; the dashboard reads with
#           the first one, viewers enter theirs for control actions
# --domain  the DDS domain id (default 43)
# MICRODEX_LAB_READY_FILE=FILE: written once everything serves, "url=... server=...".
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="$repo/build" dir="$repo/out/lab" http_port=8080 tokens="" domain=43
while (($#)); do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift 2 ;;
    --dir) dir="$2"; shift 2 ;;
    --http-port) http_port="$2"; shift 2 ;;
    --tokens-file) tokens="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "lab.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for binary in device/daemon/microdex-device server/microdex-server client/dashboard/microdex-dashboard; do
  [[ -x "$build/$binary" ]] || { echo "lab.sh: $build/$binary is missing: run scripts/build.sh" >&2; exit 1; }
done
mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
rm -f "$dir"/*.ready
export CYCLONEDDS_URI="file://$repo/deploy/dds/cyclonedds-loopback.xml"

pids=()
stop() {
  trap - EXIT INT TERM
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop EXIT
trap 'exit 0' INT TERM

# Waits for a ready file, or fails naming the log of the process that did not come up.
wait_ready() {
  for _ in $(seq 1200); do [[ -s "$1" ]] && return 0; sleep 0.05; done
  echo "lab.sh: $2 did not start; see $3" >&2
  exit 1
}

"$build/device/daemon/microdex-device" --domain "$domain" --stage sim \
  --recordings "$dir/recordings" --ready-file "$dir/device.ready" > "$dir/device.log" 2>&1 &
pids+=($!)
server_args=(--listen 127.0.0.1:0 --metrics off --cache-dir "$dir/cache" --device-domain "$domain"
             --ready-file "$dir/server.ready")
[[ -n "$tokens" ]] && server_args+=(--tokens-file "$tokens")
"$build/server/microdex-server" "${server_args[@]}" > "$dir/server.log" 2>&1 &
pids+=($!)
wait_ready "$dir/device.ready" microdex-device "$dir/device.log"
wait_ready "$dir/server.ready" microdex-server "$dir/server.log"
grpc_port=$(sed -n 's/.*grpc=\([0-9]*\).*/\1/p' "$dir/server.ready")

dashboard_args=(--server "127.0.0.1:$grpc_port" --http "127.0.0.1:$http_port" --ready-file "$dir/dashboard.ready")
[[ -n "$tokens" ]] && dashboard_args+=(--token-file "$tokens")
"$build/client/dashboard/microdex-dashboard" "${dashboard_args[@]}" > "$dir/dashboard.log" 2>&1 &
pids+=($!)
wait_ready "$dir/dashboard.ready" microdex-dashboard "$dir/dashboard.log"
port=$(sed -n 's/.*http=\([0-9]*\).*/\1/p' "$dir/dashboard.ready")

url="http://127.0.0.1:$port/"
echo "microdex lab: dashboard at $url (server 127.0.0.1:$grpc_port, simulated device on DDS domain $domain; logs in $dir)"
echo "press Ctrl-C to stop"
if [[ -n "${MICRODEX_LAB_READY_FILE:-}" ]]; then
  echo "url=$url server=127.0.0.1:$grpc_port domain=$domain" > "$MICRODEX_LAB_READY_FILE.tmp"
  mv "$MICRODEX_LAB_READY_FILE.tmp" "$MICRODEX_LAB_READY_FILE"
fi
# Serve until a signal, or until one of the three exits.
wait -n "${pids[@]}"
echo "lab.sh: a process of the lab exited; stopping" >&2
exit 1
