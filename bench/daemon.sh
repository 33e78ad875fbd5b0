# shellcheck shell=bash disable=SC2154  # $aerod: set by the sourcing benchmark
# Sourced by the HTTP benchmarks (http_bench.sh, http_cost.sh, soak.sh),
# after they set $aerod: installs wrk from Debian if it is missing, starts
# one daemon on a free loopback port ($pid, $port), writes a wrk script
# posting tests/data/alpha3.json ($lua), and names a file for wrk's output
# ($out). The daemon is stopped and the files removed when the benchmark
# exits, however it exits.
command -v wrk >/dev/null || { sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo; $sudo apt-get install -y -qq wrk >/dev/null; }

log=$(mktemp); lua=$(mktemp --suffix=.lua); out=$(mktemp)
"$aerod" serve --port 0 --quiet 2>"$log" &
pid=$!
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -f "$log" "$lua" "$out"' EXIT
for _ in $(seq 50); do grep -q "listening on" "$log" && break; sleep 0.1; done
port=$(sed -n 's/.*listening on [^ ]*:\([0-9]*\).*/\1/p' "$log" | head -1)
[ -n "$port" ] || { echo "daemon did not start" >&2; cat "$log" >&2; exit 1; }

body=$(tr -d '\n' < tests/data/alpha3.json | sed 's/\\/\\\\/g; s/"/\\"/g')
printf 'wrk.method = "POST"\nwrk.headers["Content-Type"] = "application/json"\nwrk.body = "%s"\n' "$body" > "$lua"
