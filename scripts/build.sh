#!/usr/bin/env bash
# Builds the npm package's wasm into pkg/ (wasm-pack --target web, wasm-opt from npm's
# binaryen). Usage: scripts/build.sh [--dev]
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$PATH"
profile=--release
[ "${1:-}" = "--dev" ] && profile=--dev
wasm-pack build $profile --target web --out-dir pkg --out-name spinshot --no-pack
