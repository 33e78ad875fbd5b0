#!/usr/bin/env bash
# Installs what is missing, builds the release and starts the daemon on its
# default port (127.0.0.1:8080; pass any `aerod serve` options through).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target aerod
exec build/release/server/aerod serve "$@"
