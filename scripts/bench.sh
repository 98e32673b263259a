#!/usr/bin/env bash
# `npm run bench`: native aim benchmark (cargo bench), then the wasm benchmarks under Node.
set -euo pipefail
cd "$(dirname "$0")/.."
SPINSHOT_SKIP_BROWSER=1 bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$PATH"
bash scripts/build.sh
cargo bench --bench aim_native
node bench/bench.mjs
