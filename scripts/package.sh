#!/usr/bin/env bash
# Builds the Debian package from the release build: configures and builds
# the release preset (build/release) when needed, then `cpack -G DEB` there.
# Prints the path of build/release/aerod_VERSION_ARCH.deb on stdout.
#   bash scripts/package.sh
set -euo pipefail
cd "$(dirname "$0")/.."

cmake --preset release >/dev/null
cmake --build --preset release >&2
(cd build/release && cpack -G DEB >&2)
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' build/release/CMakeCache.txt)
deb=build/release/aerod_${version}_$(dpkg --print-architecture).deb
[ -f "$deb" ] || { echo "package: $deb was not made" >&2; exit 1; }
echo "$deb"
