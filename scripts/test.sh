#!/usr/bin/env bash
# Installs what is missing; runs the static checks (scripts/lint.sh: format,
# cppcheck, gcc -fanalyzer); builds the release (gcc), the clang and the
# sanitizer builds, each with warnings as errors, and runs every test in
# each; checks the example vehicles' stability verdicts with the release
# build, and builds its Debian package, installs it and runs the installed
# aerod (scripts/test_package.sh); then replays the fuzz corpora and fuzzes
# each target for 75 s (scripts/fuzz.sh). This is the README's test
# command and what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh

echo "== static checks ==" >&2
cmake --preset release >/dev/null   # lint's analyzer reads the generated version.h
bash scripts/lint.sh

echo "== daemon build (scripts/run.sh's) ==" >&2
cmake --preset daemon >/dev/null
cmake --build --preset daemon --target aerod

for preset in release clang asan; do
  echo "== $preset build ==" >&2
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
  if [ "$preset" = release ]; then
    echo "== aerod check on the example vehicles ==" >&2
    build/release/server/aerod check tests/data/*.json
    echo "== the Debian package, installed ==" >&2
    bash scripts/test_package.sh
  fi
done

echo "== fuzzing: the committed corpora replayed, then 75 s per target ==" >&2
bash scripts/fuzz.sh
