#!/usr/bin/env bash
# Throughput of the daemon: POST /v1/analyze (alpha3.json: 5 Mach numbers,
# 6 angles, every method) against GET /healthz (a fixed reply) on the same
# daemon, measured in one run with wrk on loopback at CONNECTIONS (default
# 64); prints both rates, the ratio and analyze's p99 latency.
#   bench/http_bench.sh [AEROD] [SECONDS] [CONNECTIONS]
# Bounded: each load runs SECONDS (default 5) and the daemon is stopped after.
set -euo pipefail
cd "$(dirname "$0")/.."
aerod=${1:-build/release/server/aerod}
secs=${2:-5}
conns=${3:-64}
# shellcheck source=bench/daemon.sh
. bench/daemon.sh

rate() { sed -n 's/^Requests\/sec: *\([0-9.]*\).*/\1/p' "$1"; }
wrk -t2 -c"$conns" -d"${secs}s" "http://127.0.0.1:$port/healthz" >"$out"
health=$(rate "$out")
wrk -t2 -c"$conns" -d"${secs}s" --latency -s "$lua" "http://127.0.0.1:$port/v1/analyze" >"$out"
analyze=$(rate "$out")
p99=$(awk '$1 == "99%" {print $2}' "$out")
echo "GET /healthz:      $health requests/s ($conns connections)"
echo "POST /v1/analyze:  $analyze requests/s, p99 $p99"
awk -v a="$analyze" -v h="$health" 'BEGIN { printf "analyze / healthz: %.3f\n", a / h }'
