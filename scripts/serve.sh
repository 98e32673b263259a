#!/usr/bin/env bash
# Installs what is missing, builds the package and serves the playground with Vite on
# localhost (it prints the URL).
set -euo pipefail
cd "$(dirname "$0")/.."
SPINSHOT_SKIP_BROWSER=1 bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$PATH"
bash scripts/build.sh
exec vite www --host 127.0.0.1 --port "${PORT:-5173}"
