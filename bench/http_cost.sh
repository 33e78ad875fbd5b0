#!/usr/bin/env bash
# Where a request's time goes: the daemon's own CPU per request (user and
# kernel, from /proc/PID/stat) and the machine's (the cores over the rate),
# under wrk load on loopback, for GET /healthz (a fixed 15-byte reply), GET
# /form.js (a static 10 kB file) and POST /v1/analyze of alpha3.json (a
# 12 kB reply), one after the other on one daemon.
#   bench/http_cost.sh [AEROD] [SECONDS] [CONNECTIONS]
# Bounded: each load runs SECONDS (default 5) and the daemon is stopped after.
set -euo pipefail
cd "$(dirname "$0")/.."
aerod=${1:-build/release/server/aerod}
secs=${2:-5}
conns=${3:-64}
# shellcheck source=bench/daemon.sh
. bench/daemon.sh

tick=$(getconf CLK_TCK)
cores=$(nproc)
# utime and stime, fields 14 and 15 of /proc/PID/stat (the name, field 2,
# has no space: "(aerod)")
cpu() { awk '{print $14, $15}' "/proc/$pid/stat"; }
printf '%-18s %12s %10s %22s %22s\n' route requests/s p99 "aerod user+kernel" "machine per request"
for route in /healthz /form.js /v1/analyze; do
    args=("http://127.0.0.1:$port$route")
    [ "$route" = /v1/analyze ] && args=(-s "$lua" "${args[@]}")
    read -r u0 s0 < <(cpu)
    wrk -t2 -c"$conns" -d"${secs}s" --latency "${args[@]}" >"$out"
    read -r u1 s1 < <(cpu)
    n=$(awk '/requests in/ {print $1}' "$out")
    rate=$(sed -n 's/^Requests\/sec: *\([0-9.]*\).*/\1/p' "$out")
    p99=$(awk '$1 == "99%" {print $2}' "$out")
    awk -v r="$route" -v n="$n" -v u=$((u1 - u0)) -v s=$((s1 - s0)) -v t="$tick" -v rate="$rate" \
        -v p="$p99" -v c="$cores" 'BEGIN {
            printf "%-18s %12.0f %10s %9.1f + %5.1f us %19.1f us\n", r, rate, p,
                   u / t / n * 1e6, s / t / n * 1e6, c / rate * 1e6 }'
done
