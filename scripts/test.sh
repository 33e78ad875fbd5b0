#!/usr/bin/env bash
# Installs what is missing, builds the release and the sanitizer builds, and
# runs every test in both. This is the README's test command and what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh

for preset in release asan; do
  echo "== $preset build ==" >&2
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
