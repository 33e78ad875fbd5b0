#!/usr/bin/env bash
# Soak: POST /v1/analyze of alpha3.json at 64 connections for SECONDS
# (default 600) with wrk, the daemon's RSS sampled every 10 s. Prints the
# non-2xx count (wrk's "Non-2xx or 3xx responses", and socket errors) and
# the RSS at the first sample after warm-up, the last and the largest.
#   bench/soak.sh [AEROD] [SECONDS]
# Bounded: wrk stops after SECONDS and the daemon is stopped after.
set -euo pipefail
cd "$(dirname "$0")/.."
aerod=${1:-build/release/server/aerod}
secs=${2:-600}
# shellcheck source=bench/daemon.sh
. bench/daemon.sh

wrk -t2 -c64 -d"${secs}s" --timeout 5s -s "$lua" "http://127.0.0.1:$port/v1/analyze" >"$out" &
load=$!
rss=()
while kill -0 $load 2>/dev/null; do
  sleep 10
  rss+=("$(awk '/VmRSS/{print $2}' /proc/$pid/status)")
done
wait $load
cat "$out"
non2xx=$(sed -n 's/.*Non-2xx or 3xx responses: *\([0-9]*\).*/\1/p' "$out"); non2xx=${non2xx:-0}
errors=$(sed -n 's/.*Socket errors: \(.*\)/\1/p' "$out"); errors=${errors:-none}
first=${rss[1]:-${rss[0]}}; last=${rss[-1]}; max=$first
for r in "${rss[@]:1}"; do [ "$r" -gt "$max" ] && max=$r; done
echo "non-2xx: $non2xx; socket errors: $errors"
awk -v f="$first" -v l="$last" -v m="$max" 'BEGIN {
  printf "RSS after 20 s: %d kB; at the end: %d kB; largest: %d kB (%+.1f %% over the first)\n", f, l, m, 100 * (m - f) / f }'
