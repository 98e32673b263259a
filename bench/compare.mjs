// Compares builds of the package in one Node process, interleaved (the machine's speed drifts
// between runs, so separate `npm run bench` runs cannot rank small differences):
//   node bench/compare.mjs DIR_A DIR_B [...]
// each DIR a copy of the package's `dist/` and `pkg/` (e.g. `cp -r dist pkg /tmp/a`). Prints
// per build: the `fast` median over bench/requests.json and with `pIn` (best of 15 rounds of
// each request, interleaved request by request, with and without pIn in A B B A order),
// `planShot` over the benchmark's 64 candidates (best of 5), the 10 000-ball mean frame (best of 6 × 30 frames) and the
// benchmark's prediction, `predictInto` to the first bounce (best of 30 × 2000 calls).
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const dirs = process.argv.slice(2);
if (dirs.length === 0) {
  console.error("usage: node bench/compare.mjs DIR_A DIR_B [...] (each holding dist/ and pkg/)");
  process.exit(2);
}
const requests = JSON.parse(readFileSync(path.join(here, "requests.json"), "utf8"));
const skill = { speed: 1, elevation: Math.PI / 180, azimuth: Math.PI / 180, spin: 20, sidespin: 10 };
const libs = [];
for (const d of dirs) {
  const lib = await import(pathToFileURL(path.resolve(d, "dist/js/index.js")).href);
  await lib.init();
  libs.push(lib);
}
const now = () => performance.now();
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];

const best = libs.map(() => [requests.map(() => Infinity), requests.map(() => Infinity)]);
const withSkill = requests.map((r) => ({ ...r, skill }));
for (let round = 0; round < 15; round++)
  requests.forEach((r, i) =>
    libs.forEach((lib, j) =>
      [0, 1, 1, 0].forEach((m) => {
        // A B B A: an aim right after the same request's runs faster; each is timed in both places.
        const req = m ? withSkill[i] : r;
        const t = now();
        lib.aim(req);
        best[j][m][i] = Math.min(best[j][m][i], now() - t);
      }),
    ),
  );
const plans = libs.map(() => Infinity);
for (let round = 0; round < 5; round++)
  libs.forEach((lib, j) => {
    const t = now();
    lib.planShot({ ...requests[1], target: undefined, skill, candidates: { region: "far", nx: 8, nz: 8 }, opponent: [0, 11] });
    plans[j] = Math.min(plans[j], now() - t);
  });

function launches(seed) {
  let s = seed;
  const rnd = () => (s = (s * 16807) % 2147483647) / 2147483647;
  return () => {
    const dir = rnd() < 0.5 ? 1 : -1;
    return { position: [rnd() * 8 - 4, 0.6 + rnd() * 2, -dir * (10 + rnd() * 2)], velocity: [rnd() * 2 - 1, 2 + rnd() * 6, dir * (18 + rnd() * 22)], spin: [dir * (rnd() * 600 - 150), rnd() * 60 - 30, 0] };
  };
}
const frames = libs.map(() => Infinity);
for (let round = 0; round < 6; round++)
  libs.forEach((lib, j) => {
    const next = launches(7);
    const sim = new lib.Simulation();
    for (let i = 0; i < 10000; i++) sim.launch(next());
    for (let f = 0; f < 10; f++) {
      sim.step(1 / 60);
      sim.renderBuffer();
    }
    const t = now();
    for (let f = 0; f < 30; f++) {
      sim.step(1 / 60);
      sim.renderBuffer();
    }
    frames[j] = Math.min(frames[j], (now() - t) / 30);
    sim.free();
  });
// The benchmark's prediction (predictInto to the first bounce), best of 30 × 2000 calls.
const state = { position: [0, 1, -11.885], velocity: [0, 4.2, 29.5], spin: [300, 0, 0] };
const into = new Float32Array(3 * 4000);
const predicted = libs.map(() => Infinity);
for (let round = 0; round < 30; round++)
  libs.forEach((lib, j) => {
    const sim = new lib.Simulation();
    const id = sim.launch(state);
    const t = now();
    for (let k = 0; k < 2000; k++) sim.predictInto(id, into, 1, 10);
    predicted[j] = Math.min(predicted[j], ((now() - t) * 1000) / 2000);
    sim.free();
  });
dirs.forEach((d, j) => {
  const [a, b] = [median(best[j][0]), median(best[j][1])];
  console.log(`${d}: fast ${a.toFixed(4)} ms, with pIn ${b.toFixed(4)} ms (+${((b / a - 1) * 100).toFixed(1)} %), planShot ${plans[j].toFixed(1)} ms, 10 000-ball frame ${frames[j].toFixed(3)} ms, predictInto ${predicted[j].toFixed(2)} µs`);
});
