#!/usr/bin/env bash
# Dredd (the pinned dredd 14) against a real aerod: every operation of
# openapi.yaml, once per documented status, through tests/contract/dredd_hooks.js
# (which turns each example request into one that earns its status, or skips
# it with the reason). Passes with 0 failing and 0 errors.
#   bash tests/contract/dredd_check.sh AEROD DREDD
set -u
AEROD=$1
DREDD=$2
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
TMP=$(mktemp -d)
trap 'kill "$PID" 2>/dev/null; wait "$PID" 2>/dev/null; rm -rf "$TMP"' EXIT

"$AEROD" serve --port 0 --quiet --cors-origin https://calc.example 2>"$TMP/aerod.err" &
PID=$!
for _ in $(seq 50); do
    PORT=$(sed -n 's/^aerod: listening on 127\.0\.0\.1:\([0-9]*\)$/\1/p' "$TMP/aerod.err")
    [ -n "$PORT" ] && break
    sleep 0.1
done
[ -n "$PORT" ] || { echo "aerod did not start: $(cat "$TMP/aerod.err")"; exit 1; }

cd "$ROOT" || exit 1
timeout 300 "$DREDD" openapi.yaml "http://127.0.0.1:$PORT" --hookfiles=tests/contract/dredd_hooks.js \
    --no-color >"$TMP/dredd.log" 2>&1
status=$?
summary=$(grep '^complete: .* total$' "$TMP/dredd.log")
echo "${summary:-no summary}"
grep '^hook: skipped' "$TMP/dredd.log" | sed 's/^hook: skipped [^:]*: /  skipped: /' | sort | uniq -c
if [ "$status" -ne 0 ] || ! grep -q '^complete: [0-9]* passing, 0 failing, 0 errors' <<<"$summary"; then
    grep -E '^(fail|error):' "$TMP/dredd.log" | head -n 40
    exit 1
fi
