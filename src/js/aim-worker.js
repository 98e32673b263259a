// The module worker behind `spinshot/worker`: initialises wasm from the compiled module the
// page sends (no second compile) and answers aim requests, one at a time.
import { initSync, aim } from "./index.js";

self.onmessage = (event) => {
  const msg = event.data;
  if (msg.type === "init") {
    try {
      initSync(msg.module);
      self.postMessage({ type: "ready" });
    } catch (err) {
      self.postMessage({ type: "fatal", error: String(err?.message ?? err) });
    }
    return;
  }
  if (msg.type === "aim") {
    const t0 = performance.now();
    try {
      const result = aim(msg.request);
      self.postMessage({ type: "result", id: msg.id, result, ms: performance.now() - t0 });
    } catch (err) {
      self.postMessage({ type: "result", id: msg.id, error: String(err?.message ?? err) });
    }
  }
};
