#!/usr/bin/env bash
# Throughput of the daemon: POST /v1/analyze (alpha3.json, default sweeps:
# 20 Mach numbers, 6 angles) against GET /healthz (a fixed reply) on the same
# daemon, measured in one run with wrk on loopback; prints both and the ratio.
#   bench/http_bench.sh [AEROD] [SECONDS]
# Bounded: each load runs SECONDS (default 5) and the daemon is stopped after.
set -euo pipefail
cd "$(dirname "$0")/.."
aerod=${1:-build/release/server/aerod}
secs=${2:-5}
command -v wrk >/dev/null || { sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo; $sudo apt-get install -y -qq wrk >/dev/null; }

log=$(mktemp)
"$aerod" serve --port 0 --quiet 2>"$log" &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -f "$log" "$lua"' EXIT
for _ in $(seq 50); do grep -q "listening on" "$log" && break; sleep 0.1; done
port=$(sed -n 's/.*listening on [^ ]*:\([0-9]*\).*/\1/p' "$log" | head -1)
[ -n "$port" ] || { echo "daemon did not start" >&2; cat "$log" >&2; exit 1; }

lua=$(mktemp --suffix=.lua)
body=$(tr -d '\n' < tests/data/alpha3.json | sed 's/\\/\\\\/g; s/"/\\"/g')
printf 'wrk.method = "POST"\nwrk.headers["Content-Type"] = "application/json"\nwrk.body = "%s"\n' "$body" > "$lua"

rate() { sed -n 's/^Requests\/sec: *\([0-9.]*\).*/\1/p'; }
health=$(wrk -t2 -c16 -d"${secs}s" "http://127.0.0.1:$port/healthz" | rate)
analyze=$(wrk -t2 -c16 -d"${secs}s" -s "$lua" "http://127.0.0.1:$port/v1/analyze" | rate)
echo "GET /healthz:      $health requests/s"
echo "POST /v1/analyze:  $analyze requests/s"
awk -v a="$analyze" -v h="$health" 'BEGIN { printf "analyze / healthz: %.3f\n", a / h }'
