#!/usr/bin/env bash
# The libFuzzer targets of fuzz/ (docs/fuzzing.md), built by the "fuzz"
# preset (clang, ASan, UBSan), one process at a time:
#   scripts/fuzz.sh [SECONDS]   replays every committed corpus fuzz/corpus/<target>/
#                               through its target, then fuzzes each target for
#                               SECONDS (default 75) from a copy of it: what CI runs
#   RUNS=N scripts/fuzz.sh      the long run: N executions per target instead, the
#                               corpus growing in build/fuzz/corpus/<target>/
# FUZZ_TARGETS="request http" limits either to those targets. A finding (crash,
# sanitizer report, leak, hang past 10 s, 2 GiB of memory) is written to
# build/fuzz/findings/<target>/ and makes the exit status non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-75}"
runs="${RUNS:-}"
read -r -a targets <<<"${FUZZ_TARGETS:-request import motor http}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null

bin=build/fuzz/fuzz
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
opts=(-rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1)

# The dictionary of the contract's keys helps the targets that read them.
dict_of() {
  case "$1" in request | http) echo "-dict=fuzz/aerod.dict" ;; esac
}

status=0
total=0
for t in "${targets[@]}"; do
  findings="build/fuzz/findings/$t"
  mkdir -p "$findings"
  echo "== fuzz_$t: replaying fuzz/corpus/$t ($(find "fuzz/corpus/$t" -type f | wc -l) inputs)" >&2
  if ! "$bin/fuzz_$t" -runs=0 "${opts[@]}" -artifact_prefix="$findings/" "fuzz/corpus/$t" \
      >"$work/replay.log" 2>&1; then
    tail -n 40 "$work/replay.log" >&2
    status=1
    continue
  fi
  if [ -n "$runs" ]; then
    corpus="build/fuzz/corpus/$t"
    mkdir -p "$corpus"
    bound=(-runs="$runs")
    echo "== fuzz_$t: $runs executions, corpus $corpus" >&2
  else
    corpus="$work/$t"
    mkdir -p "$corpus"
    bound=(-max_total_time="$seconds")
    echo "== fuzz_$t: $seconds s" >&2
  fi
  cp -n "fuzz/corpus/$t"/* "$corpus/"
  log="$work/$t.log"
  # shellcheck disable=SC2046 # the dictionary option is one word or none
  if ! "$bin/fuzz_$t" "${bound[@]}" "${opts[@]}" $(dict_of "$t") -artifact_prefix="$findings/" \
      "$corpus" >"$log" 2>&1; then
    grep -E "^==[0-9]+==|^SUMMARY|Test unit written" "$log" >&2 || tail -n 40 "$log" >&2
    status=1
  fi
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "fuzz_$t: ${n:-0} executions" >&2
  total=$((total + ${n:-0}))
done
echo "fuzz: $total executions in all, $([ $status -eq 0 ] && echo "no finding" || echo "FINDINGS in build/fuzz/findings/")" >&2
exit $status
