#!/usr/bin/env bash
# The JavaScript side: builds the package and the playground, then runs the Node tests over
# the package, the TypeScript type test and the browser tests (Debian Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$PATH"

echo "--> npm package (wasm-pack --target web, release)"
bash scripts/build.sh
gz=$(gzip -9 -c pkg/spinshot_bg.wasm | wc -c)
echo "    pkg/spinshot_bg.wasm: $(wc -c < pkg/spinshot_bg.wasm) bytes raw, $gz bytes gzipped"

echo "--> Node tests over the package"
node --test tests/js/

echo "--> TypeScript declarations: a strict consumer type-checks, and no 'any' is exported"
tsc -p tests/ts/tsconfig.json
if grep -nwE 'any' src/js/index.d.ts src/js/worker.d.ts; then
  echo "error: 'any' on the public surface" >&2
  exit 1
fi

echo "--> playground bundle (vite build www)"
vite build www --logLevel warn

echo "--> browser tests (headless Chromium)"
node --test tests/browser/
