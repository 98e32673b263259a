// The playground imports spinshot exactly as a game would: through the package's entry
// points ("spinshot" and "spinshot/worker", the files package.json `exports` names).
import { defineConfig } from "vite";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("..", import.meta.url));

export default defineConfig({
  root: fileURLToPath(new URL(".", import.meta.url)),
  resolve: {
    alias: [
      { find: /^spinshot$/, replacement: `${root}src/js/index.js` },
      { find: /^spinshot\/worker$/, replacement: `${root}src/js/worker.js` },
    ],
  },
  server: { fs: { allow: [root] } },
  worker: { format: "es" },
  build: { outDir: "dist", emptyOutDir: true, target: "es2022" },
});
