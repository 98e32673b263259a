// Each defect a fuzz of the earlier package found, as a test: no JS value crashes, hangs or
// corrupts an instance, and absence, messages and bounds are what the README says.
import { test } from "node:test";
import assert from "node:assert/strict";
import * as spinshot from "../../dist/js/index.js";

const { init, Simulation, aim } = spinshot;
await init();

const ball = { position: [0, 1, -10], velocity: [0, 3, 20], spin: [100, 0, 0] };
const request = { contact: [0, 1, -11.885], target: [1.5, 8], bounds: { speed: [10, 45], elevation: [-0.17, 0.61], spin: [-300, 500] } };
const isError = (re) => (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && re.test(e.message);
const throwing = new Proxy([], { get() { throw new Error("trap"); } });

test("a region that is not a string is an Error, not a panic", () => {
  const sim = new Simulation();
  for (const bad of [42, {}, true, NaN, 1n, Symbol("r"), [], null === 0]) {
    assert.throws(() => sim.launch(ball, bad), isError(/`region` must be one of: near, far/), String(typeof bad));
  }
  assert.equal(sim.count, 0);
  assert.equal(typeof sim.launch(ball, "far"), "number");
  sim.free();
});

test("an exception while reading input leaves the instance usable", () => {
  const sim = new Simulation();
  const getter = { ...ball, get position() { throw new Error("boom"); } };
  assert.throws(() => sim.launch(getter), isError(/`state\.position` could not be read: boom/));
  assert.throws(() => sim.launch({ ...ball, position: throwing }), isError(/`state\.position` could not be read: trap/));
  assert.throws(() => new Simulation({ get airDensity() { throw new Error("cfg"); } }), isError(/`airDensity` could not be read: cfg/));
  assert.throws(() => new Simulation(throwing), isError(/could not be read|must be an object/));
  sim.launch(ball);
  assert.equal(sim.step(1 / 15), 2);
  assert.equal(sim.count, 1);
  sim.free();
});

test("configurations that used to hang are rejected; every call is bounded", () => {
  assert.throws(() => new Simulation({ step: 1e-300 }), isError(/`step` must be a finite number in \[0.0001, 0.1\]/));
  assert.throws(() => new Simulation({ maxFrame: 1e9 }), isError(/`maxFrame` must be a finite number in \[0, 1\]/));
  assert.throws(() => aim({ ...request, config: { step: 1e-7 } }), isError(/`config\.step` must be/));
  assert.throws(() => aim({ ...request, contact: [0, 1e9, -11] }), isError(/`contact\[1\]` must be a finite number in \[0, 10\]/));
  // The worst allowed configuration still returns within its caps.
  const sim = new Simulation({ step: 1e-4, maxFrame: 1, integrator: "rk4" });
  for (let i = 0; i < 300; i++) sim.launch({ ...ball, position: [0, 1 + i * 1e-3, -10] });
  const steps = sim.step(1e9);
  assert.ok(steps >= 1 && steps * 300 * 4 <= 10_000_000, `${steps} steps`);
  sim.free();
  const r = aim({ ...request, config: { step: 1e-4 } });
  assert.ok(r.diagnostics.evaluations <= 1_500_000 + 600_000, `${r.diagnostics.evaluations} evaluations`);
});

test("no silent coercion: ids, frames and horizons are checked", () => {
  const sim = new Simulation();
  const id = sim.launch(ball);
  for (const bad of [2 ** 32 + id, id + 0.5, -id, `${id}`, true, 1n]) {
    assert.throws(() => sim.remove(bad), isError(/`id` must be a whole number in \[0, 4294967295\]/), String(bad));
    assert.throws(() => sim.state(bad), isError(/`id`/), String(bad));
  }
  assert.equal(sim.count, 1);
  for (const bad of [true, "0.016", 1n, null, {}]) assert.throws(() => sim.step(bad), isError(/`dt` must be a number/), String(bad));
  assert.equal(sim.time, 0);
  assert.throws(() => sim.predict(id, 1, NaN), isError(/`horizon` must be a finite number >= 0 \(got NaN\)/));
  assert.throws(() => sim.predict(id, 1, -1), isError(/`horizon` must be a finite number >= 0 \(got -1\)/));
  assert.throws(() => sim.predict(id, NaN), isError(/`bounces` must be a whole number/));
  sim.free();
});

test("one ball cannot stop everyone: an absurd launch is refused at launch time", () => {
  const sim = new Simulation();
  sim.launch(ball);
  assert.throws(() => sim.launch({ ...ball, velocity: [0, 0, 1e200] }), isError(/`state\.velocity\[2\]` must be a finite number in \[-150, 150\] \(got 1e\+200\)/));
  assert.throws(() => sim.launchShot({ origin: [0, 1, -11], speed: 1e200, elevation: 0 }), isError(/`state\.velocity/));
  assert.equal(sim.step(1 / 15), 2);
  sim.free();
});

test("a ball that becomes non-finite leaves play alone with reason nonFinite", () => {
  const sim = new Simulation({ ball: { mass: 1e-300 }, integrator: "euler", step: 0.1 });
  const wild = sim.launch({ position: [0, 5, -10], velocity: [0, 100, 0], spin: [0, 0, 0] });
  const reasons = [];
  for (let i = 0; i < 10; i++) {
    sim.step(0.1);
    for (const e of sim.events()) if (e.type === "outOfPlay" && e.ball === wild) reasons.push(e.reason);
  }
  assert.deepEqual(reasons, ["nonFinite"]);
  assert.equal(sim.state(wild), null);
  sim.free();
});

test("messages: freed instances, BigInt, infinities, absence, typed arrays", () => {
  const sim = new Simulation();
  assert.throws(() => sim.launch({ ...ball, position: [0, Infinity, 0] }), isError(/\(got Infinity\)/));
  assert.throws(() => sim.step(1n), isError(/`dt` must be a number \(got a BigInt\)/));
  assert.equal(sim.state(999), null);
  assert.equal(sim.nextBounce(999), null);
  assert.equal(typeof sim.launch({ position: new Float64Array([0, 1, -10]), velocity: Float32Array.of(0, 3, 20), spin: new Float64Array(3) }), "number");
  sim.free();
  for (const f of [() => sim.step(1 / 60), () => sim.count, () => sim.launch(ball), () => sim.renderBuffer(), () => sim.snapshot()]) {
    assert.throws(f, isError(/^this Simulation was freed$/));
  }
  sim.free(); // a second free does nothing
});

test("maxFlights is a hard cap, the diagnosis of an unreachable target included", () => {
  const far = { ...request, target: [0, 11], bounds: { speed: [10, 18], elevation: [0.09, 0.35], spin: [0, 200] } };
  for (const maxFlights of [1, 10, 50, 200, 600]) {
    const r = aim({ ...far, maxFlights });
    assert.equal(r.status, "unreachable");
    assert.ok(r.diagnostics.flights <= maxFlights, `${r.diagnostics.flights} > ${maxFlights}`);
  }
});

test("renderInto copies into a caller's Float32Array that never detaches", () => {
  const sim = new Simulation();
  sim.launch(ball);
  sim.step(1 / 60);
  const out = new Float32Array(6);
  assert.equal(sim.renderInto(out), 6);
  const copy = Array.from(out);
  const grow = new Simulation();
  for (let i = 0; i < 20000; i++) grow.launch({ ...ball, position: [0, 1 + (i % 10) * 0.1, -10] });
  assert.equal(out.length, 6);
  assert.deepEqual(Array.from(out), copy);
  assert.deepEqual(Array.from(sim.renderBuffer()), copy);
  assert.throws(() => sim.renderInto([0, 0]), isError(/`out` must be a Float32Array/));
  grow.free();
  sim.free();
});

test("snapshot round trip: 200 balls with bounces, restored mid-flight, 10 s of jittery frames, bit for bit", () => {
  let seed = 99;
  const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
  const original = new Simulation();
  for (let i = 0; i < 200; i++) {
    const dir = i % 2 ? -1 : 1;
    original.launch({
      position: [rnd() * 8 - 4, 0.4 + rnd() * 2.4, -dir * (6 + rnd() * 6)],
      velocity: [rnd() * 4 - 2, -2 + rnd() * 11, dir * (8 + rnd() * 37)],
      spin: [dir * (rnd() * 800 - 300), rnd() * 120 - 60, 0],
    });
  }
  const frames = (seed0) => {
    let s = seed0;
    return () => ((s = (s * 48271) % 2147483647), 0.002 + (s / 2147483647) * 0.038);
  };
  const jitter = frames(5);
  for (let i = 0; i < 37; i++) original.step(jitter());
  const bytes = original.snapshot();
  assert.ok(bytes instanceof Uint8Array && bytes.length > 200 * 22 * 8);
  const restored = Simulation.restore(bytes);
  const existing = new Simulation({ surface: "grass" });
  existing.restore(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length));
  const run = (sim, next) => {
    const out = [];
    let bounces = 0;
    for (let t = 0; t < 476; t++) {
      sim.step(next());
      bounces += sim.events().filter((e) => e.type === "bounce").length;
      for (const id of sim.ids()) out.push(id, ...Object.values(sim.state(id)).flat());
    }
    return { out, bounces };
  };
  const a = run(original, frames(6));
  const b = run(restored, frames(6));
  const c = run(existing, frames(6));
  assert.ok(a.bounces > 100, `${a.bounces} bounces`);
  assert.ok(a.out.length > 10_000);
  assert.deepEqual(b.out, a.out);
  assert.deepEqual(c.out, a.out);
  for (const s of [original, restored, existing]) s.free();
});

test("truncated, corrupted or foreign snapshot bytes are an Error and change nothing", () => {
  const sim = new Simulation();
  sim.launch(ball);
  sim.step(0.1);
  const bytes = sim.snapshot();
  const target = new Simulation();
  target.launch({ ...ball, position: [1, 2, -9] });
  const before = target.snapshot();
  const flipped = Uint8Array.from(bytes);
  flipped[40] ^= 4;
  for (const bad of [bytes.subarray(0, 20), flipped, new TextEncoder().encode("not a snapshot"), new Uint8Array(0)]) {
    assert.throws(() => target.restore(bad), isError(/^invalid snapshot: /));
  }
  for (const bad of [[1, 2, 3], "bytes", null, 1n]) assert.throws(() => target.restore(bad), isError(/`bytes` must be a Uint8Array/));
  assert.deepEqual(target.snapshot(), before);
  sim.free();
  target.free();
});
