// Node tests over the built package (pkg/ from `npm run build`), through its public entry.
import { test } from "node:test";
import assert from "node:assert/strict";
import * as spinshot from "../../src/js/index.js";

const { init, Simulation, aim, compareIntegrators, memory } = spinshot;
await init();

const request = {
  contact: [0, 1, -11.885],
  target: [1.5, 8],
  bounds: { speed: [10, 45], elevation: [spinshot.degToRad(-10), spinshot.degToRad(35)], spin: [-300, 500] },
};

function firstBounce(sim, dt) {
  for (let i = 0; i < 10000; i++) {
    sim.step(typeof dt === "function" ? dt(i) : dt);
    const b = sim.events().find((e) => e.type === "bounce");
    if (b) return b;
  }
  throw new Error("no bounce");
}

test("aim, launch and play a shot end to end", () => {
  const r = aim(request);
  assert.equal(r.status, "hit");
  assert.equal(r.reason, null);
  assert.ok(r.miss < 1e-4 && r.netClearance >= 0.0335 - 1e-9);
  assert.ok(r.diagnostics.flights > 0 && r.diagnostics.method === "fast");
  const sim = new Simulation();
  const id = sim.launchShot(r.launch, "far");
  assert.equal(sim.count, 1);
  const b = firstBounce(sim, 1 / 60);
  assert.equal(b.ball, id);
  assert.equal(b.call, "in");
  assert.equal(b.first, true);
  assert.ok(Math.hypot(b.point[0] - 1.5, b.point[2] - 8) < 1e-3);
  assert.ok(Math.abs(sim.time - Math.round(sim.time / sim.internalStep) * sim.internalStep) < 1e-9);
  sim.free();
});

test("every method and the unreachable outcome", () => {
  for (const method of ["fast", "nested", "penalty"]) {
    assert.equal(aim({ ...request, method }).status, "hit", method);
  }
  const far = aim({ ...request, target: [0, 11], bounds: { speed: [10, 18], elevation: [0.09, 0.35], spin: [0, 200] } });
  assert.equal(far.status, "unreachable");
  assert.equal(far.reason, "tooShort");
});

test("bad input throws an Error naming the field and the constraint", () => {
  const cases = [
    [() => aim({ ...request, bounds: { ...request.bounds, speed: [40, 10] } }), /bounds\.speed.*inverted/],
    [() => aim({ ...request, target: [0, -3] }), /target.*other side of the net/],
    [() => aim({ ...request, contact: [0, 0.01, -11] }), /contact\.y/],
    [() => aim({ ...request, method: "magic" }), /method.*fast, nested, penalty/],
    [() => aim({ ...request, tolerance: -1 }), /tolerance.*> 0/],
    [() => aim({ contact: [0, 1, -11] }), /invalid aim request/],
    [() => new Simulation({ step: 0 }), /step.*> 0/],
    [() => new Simulation({ integrator: "rk5" }), /integrator.*euler, midpoint, heun, rk4/],
    [() => new Simulation({ surface: "ice" }), /surface.*hard, clay, grass/],
    [() => new Simulation({ ball: { radius: -1 } }), /ball\.radius.*> 0/],
    [() => new Simulation({ airDensity: Number.NaN }), /air_density/],
    [() => new Simulation().step(-1), /dt.*>= 0/],
    [() => new Simulation().step(Number.NaN), /dt/],
    [() => new Simulation().launch({ position: [0, 0.01, 0], velocity: [0, 0, 1], spin: [0, 0, 0] }), /state\.pos\.y/],
    [() => new Simulation().launchShot({ origin: [0, 1, -11], speed: -3, elevation: 0 }), /launch\.speed/],
    [() => new Simulation().launch({ position: [0, 1, 0], velocity: [0, 0, 1], spin: [0, 0, 0] }, "nowhere"), /region/],
    [() => new Simulation().predict(99, 1, 5), /no ball with id 99/],
    [() => new Simulation().setSurface({ restitution: 2, friction: 0.5 }), /surface\.restitution/],
  ];
  for (const [f, re] of cases) {
    assert.throws(f, (e) => e instanceof Error && re.test(e.message), String(re));
  }
  // The instance survives all of that.
  assert.equal(aim(request).status, "hit");
});

test("30, 60, 144 Hz and jittery frames give the same landing point, to the bit", () => {
  const r = aim(request);
  const landings = [];
  let seed = 7;
  const jitter = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return 0.001 + (seed / 2147483648) * 0.05;
  };
  for (const dt of [1 / 30, 1 / 60, 1 / 144, jitter]) {
    const sim = new Simulation();
    sim.launchShot(r.launch);
    const b = firstBounce(sim, dt);
    landings.push([...b.point, b.time]);
    sim.free();
  }
  for (const l of landings.slice(1)) assert.deepEqual(l, landings[0]);
});

test("render buffer views survive wasm memory growth", () => {
  const sim = new Simulation();
  sim.launch({ position: [0, 1, -10], velocity: [0, 3, 20], spin: [100, 0, 0] });
  sim.step(1 / 60);
  const view = sim.renderBuffer();
  const before = Array.from(view);
  const buffer = memory().buffer;
  // Grow memory: many balls and a big prediction.
  const extra = new Simulation();
  for (let i = 0; i < 20000; i++) extra.launch({ position: [0, 1 + (i % 10) * 0.1, -10], velocity: [0, 1, 10], spin: [0, 0, 0] });
  const growth = memory().buffer !== buffer;
  const again = sim.renderBuffer();
  assert.equal(again.length, 6);
  assert.deepEqual(Array.from(again), before);
  if (growth) assert.notEqual(again.buffer.byteLength, 0);
  assert.ok(growth, "the test must actually grow memory");
  extra.free();
  sim.free();
});

test("prediction and next bounce agree with the simulation", () => {
  const sim = new Simulation();
  const id = sim.launchShot(aim(request).launch);
  const path = sim.predict(id, 2, 10);
  assert.ok(path instanceof Float32Array && path.length > 30 && path.length % 3 === 0);
  const nb = sim.nextBounce(id);
  assert.equal(nb.type, "bounce");
  const b = firstBounce(sim, 1 / 60);
  assert.deepEqual(nb.point, b.point);
  assert.equal(nb.time, b.time);
  sim.free();
});

test("integrator comparison reproduces the paper's picture", () => {
  const c = compareIntegrators({ origin: [0, 1, -11.885], speed: 35, elevation: 0.1, spin: 400 }, 1 / 30);
  const dev = Object.fromEntries(c.methods.map((m) => [m.integrator, m.maxDeviation]));
  assert.ok(dev.euler > 0.1 && dev.heun < 0.1 && dev.midpoint < 0.1 && dev.rk4 < dev.heun);
  assert.equal(c.reference.length, c.methods[0].points.length);
});

test("creating and freeing 100,000 objects does not grow memory", () => {
  const warm = () => {
    for (let i = 0; i < 1000; i++) {
      const s = new Simulation();
      s.launch({ position: [0, 1, -10], velocity: [0, 2, 15], spin: [50, 0, 0] });
      s.step(1 / 60);
      s.events();
      s.free();
    }
  };
  warm();
  const size = memory().buffer.byteLength;
  for (let k = 0; k < 100; k++) warm();
  assert.equal(memory().buffer.byteLength, size);
});

test("unit helpers", () => {
  assert.ok(Math.abs(spinshot.rpmToRadPerS(1000) - 104.72) < 0.01);
  assert.ok(Math.abs(spinshot.radPerSToRpm(spinshot.rpmToRadPerS(2500)) - 2500) < 1e-9);
  assert.equal(spinshot.mPerSToKmh(10), 36);
  assert.equal(spinshot.kmhToMPerS(36), 10);
  assert.ok(Math.abs(spinshot.radToDeg(spinshot.degToRad(17)) - 17) < 1e-12);
  assert.match(spinshot.version(), /^\d+\.\d+\.\d+$/);
});
