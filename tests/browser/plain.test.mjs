// The package works in the browser without a bundler: plain ES modules served as files.
import { test } from "node:test";
import assert from "node:assert/strict";
import { fileURLToPath } from "node:url";
import { serve } from "./serve.mjs";
import { launch } from "./chromium.mjs";

test("plain ES modules in Chromium: aim, simulate, aim in the worker", async () => {
  const root = fileURLToPath(new URL("../../", import.meta.url));
  const { server, url } = await serve(root);
  const browser = await launch();
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(`${url}tests/browser/plain.html`);
    await page.waitForFunction(() => window.__plain !== undefined, null, { timeout: 30000 });
    const r = await page.evaluate(() => window.__plain);
    assert.equal(r.status, "hit");
    assert.equal(r.call, "in");
    assert.ok(Math.hypot(r.bounce[0] - 1.5, r.bounce[2] - 8) < 1e-3);
    assert.equal(r.workerFlightTime, r.flightTime);
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    server.close();
  }
});
