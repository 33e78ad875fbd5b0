#!/usr/bin/env bash
# Installs what is missing, builds the release and the sanitizer builds, runs
# every test in both, and checks the example vehicles' stability verdicts
# with the release build. This is the README's test command and what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh

for preset in release asan; do
  echo "== $preset build ==" >&2
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
  if [ "$preset" = release ]; then
    echo "== aerod check on the example vehicles ==" >&2
    build/release/server/aerod check tests/data/*.json
  fi
done
