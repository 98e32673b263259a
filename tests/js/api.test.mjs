// Node tests over the built package (pkg/ and dist/js/ from `npm run build`), through its
// public entry.
import { test } from "node:test";
import assert from "node:assert/strict";
import * as spinshot from "../../dist/js/index.js";
import * as glue from "../../pkg/spinshot.js";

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
    [() => aim({ ...request, contact: [0, 0.01, -11] }), /`contact\[1\]`: the contact point must be above/],
    [() => aim({ ...request, method: "magic" }), /method.*fast, nested, penalty/],
    [() => aim({ ...request, tolerance: -1 }), /tolerance.*> 0/],
    [() => aim({ contact: [0, 1, -11] }), /`target` must be an array of 2 numbers \(got undefined\)/],
    [() => new Simulation({ step: 0 }), /step.*> 0/],
    [() => new Simulation({ integrator: "rk5" }), /integrator.*euler, midpoint, heun, rk4/],
    [() => new Simulation({ surface: "ice" }), /surface.*hard, clay, grass/],
    [() => new Simulation({ ball: { radius: -1 } }), /ball\.radius.*> 0/],
    [() => new Simulation({ airDensity: Number.NaN }), /^`airDensity` must be a finite number >= 0 \(got NaN\)$/],
    [() => new Simulation({ maxFrame: -1 }), /^`maxFrame` must be a finite number > 0/],
    [() => aim({ ...request, config: { airDensity: -1 } }), /^`config\.airDensity` must be/],
    [() => aim({ ...request, bounds: { ...request.bounds, speed: [10, 200] } }), /^`bounds\.speed` must be a finite number in \[0, 120\]/],
    [() => new Simulation({ airdensity: 1 }), /unknown field `airdensity`/],
    [() => new Simulation().step(Number.NaN), /dt/],
    [() => new Simulation().launch({ position: [0, 0.01, 0], velocity: [0, 0, 1], spin: [0, 0, 0] }), /`state\.position\[1\]`/],
    [() => new Simulation().launchShot({ origin: [0, 1, -11], speed: -3, elevation: 0 }), /`launch\.speed` must be a finite number >= 0 \(got -3\)/],
    [() => new Simulation().launch({ position: [0, 1, 0], velocity: [0, 0, 1], spin: [0, 0, 0] }, "nowhere"), /`region` must be one of: near, far/],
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
  assert.ok(growth, "the test must actually grow memory");
  assert.notEqual(again.buffer.byteLength, 0);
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

test("a negative frame (timer skew) advances nothing; NaN and non-numbers throw", () => {
  const sim = new Simulation();
  sim.launch({ position: [0, 1, -10], velocity: [0, 3, 20], spin: [0, 0, 0] });
  assert.equal(sim.step(-0.0039), 0);
  assert.equal(sim.time, 0);
  assert.equal(sim.step(1 / 15), 2); // two steps of the default 1/30 s
  for (const bad of [Number.NaN, Infinity, -Infinity, "0.016", true, null, undefined, 1n]) {
    assert.throws(() => sim.step(bad), (e) => e instanceof Error && /`dt`/.test(e.message), String(bad));
  }
  sim.free();
});

test("step(dt, until) holds the simulation at a step and keeps the frame; bad `until` throws", () => {
  // Steps of 1/120 s, so that the counts below are large.
  const fine = { integrator: "heun", step: 1 / 120 };
  const sim = new Simulation(fine);
  sim.launch({ position: [0, 1, -10], velocity: [0, 3, 20], spin: [0, 0, 0] });
  assert.equal(sim.steps, 0);
  assert.equal(sim.step(0.1, 5), 5);
  assert.equal(sim.steps, 5);
  // Held: the frames pile up (at most maxFrame, 0.25 s) and are spent once released.
  assert.equal(sim.step(0.1, 5), 0);
  assert.equal(sim.step(0), 19); // 0.2 s given, 5 steps (1/24 s) taken: 19 more
  assert.equal(sim.time, sim.steps * sim.internalStep);
  // However long the hold, at most maxFrame (0.25 s: 30 steps) is kept.
  for (let i = 0; i < 50; i++) sim.step(0.1, sim.steps);
  assert.equal(sim.step(0), 30);
  // The same states as plain stepping.
  const plain = new Simulation(fine);
  plain.launch({ position: [0, 1, -10], velocity: [0, 3, 20], spin: [0, 0, 0] });
  while (plain.steps < sim.steps) plain.step(1 / 120);
  assert.equal(plain.steps, sim.steps);
  assert.deepEqual(plain.state(plain.ids()[0]), sim.state(sim.ids()[0]));
  for (const bad of [-1, 1.5, Number.NaN, Infinity, "3", null, 3n, Symbol("u")]) {
    assert.throws(() => sim.step(1 / 60, bad), (e) => e instanceof TypeError && /`until` must be a whole number of steps/.test(e.message), String(bad));
  }
  sim.free();
  plain.free();
});

test("unknown ids read as absent everywhere", () => {
  const sim = new Simulation();
  assert.equal(sim.state(99), null);
  assert.equal(sim.interpolated(99), null);
  assert.equal(sim.predict(99), null);
  assert.equal(sim.nextBounce(99), null);
  assert.equal(sim.remove(99), false);
  assert.equal(sim.has(99), false);
  const id = sim.launch({ position: [0, 1, -10], velocity: [0, 3, 20], spin: [0, 0, 0] });
  for (const bad of [2 ** 32 + id, id + 0.5, -1, "1", Number.NaN]) {
    assert.throws(() => sim.state(bad), /`id` must be a whole number/, String(bad));
    assert.throws(() => sim.remove(bad), /`id` must be a whole number/, String(bad));
  }
  assert.equal(sim.count, 1);
  sim.free();
  assert.throws(() => sim.step(1 / 60), /this Simulation was freed/);
  sim.free();
});

test("the court and the net profile come from the core", () => {
  const red = spinshot.court("red");
  assert.deepEqual([red.halfLength * 2, red.singlesHalfWidth * 2, red.netCentreHeight], [10.97, 5.49, 0.8]);
  assert.equal(spinshot.court("orange").serviceLine, 5.49);
  assert.equal(spinshot.netHeight(0, "singles", "orange"), 0.914);
  assert.equal(spinshot.netHeight(2, "singles", "red"), 0.8);
  assert.throws(() => spinshot.court("mini"), /`court` must be one of: full, orange, red/);
  const c = spinshot.court();
  assert.equal(c.halfLength * 2, 23.77);
  assert.ok(Math.abs(c.singlesHalfWidth * 2 - 8.23) < 1e-12 && Math.abs(c.doublesHalfWidth * 2 - 10.97) < 1e-12);
  assert.equal(spinshot.netHeight(0), 0.914);
  assert.equal(spinshot.netHeight(5.2), 1.07);
  assert.ok(spinshot.netHeight(2) > 0.914 && spinshot.netHeight(2) < 1.07);
  assert.ok(spinshot.netHeight(5.2, "doubles") < 1.07);
  assert.equal(spinshot.netHeight(7), 0);
});

test("every enumeration of the types equals the core's table", () => {
  const pairs = {
    INTEGRATORS: "integrator", AERO_MODELS: "aero", SURFACES: "surface", NETS: "net", REGIONS: "region",
    AREAS: "area", METHODS: "method", REASONS: "reason", TERMINATIONS: "termination",
    OUT_REASONS: "outReason", EVENT_TYPES: "event", BALLS: "ball", COURTS: "court",
    PREFERENCES: "prefer", CONTACT_KINDS: "contactKind", UNREACHABLE_REASONS: "unreachable",
  };
  for (const [k, kind] of Object.entries(pairs)) assert.deepEqual([...spinshot[k]], glue.names(kind).split(","), k);
});

test("typed arrays are accepted wherever a vector is; the flat event buffer matches events()", () => {
  const sim = new Simulation();
  const r = aim({ ...request, contact: new Float64Array([0, 1, -11.885]), target: Float32Array.of(1.5, 8) });
  assert.equal(r.status, "hit");
  sim.launch({ position: new Float64Array([0, 1, -11]), velocity: [0, 3, 25], spin: new Float32Array(3) });
  let found = false;
  for (let i = 0; i < 200 && !found; i++) {
    sim.step(1 / 60);
    const events = sim.events();
    const flat = sim.eventsBuffer();
    const l = spinshot.eventLayout();
    const stride = Object.keys(l).length;
    assert.equal(flat.length, events.length * stride);
    events.forEach((e, k) => assert.equal(flat[k * stride + l.time], e.time));
    found = events.some((e) => e.type === "bounce");
  }
  assert.ok(found);
  const out = new Float32Array(12);
  assert.equal(sim.renderInto(out), sim.renderBuffer().length);
  sim.free();
});

test("wind and the conditions of play, from JS", () => {
  const shot = { origin: [0, 1, -11.885], speed: 30, elevation: 0.14, spin: 200 };
  const land = (config, setup) => {
    const sim = new Simulation(config);
    setup?.(sim);
    sim.launchShot(shot);
    const b = firstBounce(sim, 1 / 60);
    sim.free();
    return b.point;
  };
  const still = land();
  assert.ok(land({ wind: [0, 0, -5] })[2] < still[2] - 0.1, "a head wind shortens the shot");
  assert.ok(land({ wind: new Float64Array([4, 0, 0]) })[0] > 0.05, "a cross wind drifts it");
  assert.ok(land(undefined, (s) => s.setWind([4, 0, 0]))[0] > 0.05);
  assert.deepEqual(land({ wind: [0, 0, 0] }), still);
  // Thin air at altitude: a longer flight; an explicit airDensity overrides the conditions.
  assert.ok(land({ air: { altitude: 2000, temperature: 2 } })[2] > still[2] + 0.05);
  assert.deepEqual(land({ air: { altitude: 2000 }, airDensity: 1.21 }), still);
  assert.throws(() => new Simulation({ air: { humidity: 150 } }), /`air\.humidity` must be a finite number in \[0, 100\] \(got 150\)$/);
  assert.throws(() => new Simulation({ wind: [0, 0, 80] }), /`wind\[2\]` must be a finite number in \[-50, 50\] \(got 80\)$/);
  assert.throws(() => new Simulation().setWind([Number.NaN, 0, 0]), /`wind\[0\]`/);
  assert.throws(() => new Simulation().setWind("west"), /`wind` must be an array of 3 numbers/);
  // Aiming in a head wind: the shot lands on the target in the simulation.
  const config = { wind: [0, 0, -6] };
  const r = aim({ ...request, target: [0, 8], config });
  assert.equal(r.status, "hit");
  const sim = new Simulation(config);
  sim.launchShot(r.launch);
  const b = firstBounce(sim, 1 / 60);
  assert.ok(Math.hypot(b.point[0], b.point[2] - 8) < 1e-3);
  sim.free();
});

test("ball presets, stage courts and the net cord, from JS", () => {
  const drop = (ball) => {
    const sim = new Simulation({ ball });
    const r = ball === "red" ? 0.0375 : 0.0335;
    const id = sim.launch({ position: [0, 2.54 + r, 3], velocity: [0, 0, 0], spin: [0, 0, 0] });
    let bounced = false;
    let apex = 0;
    for (let i = 0; i < 400; i++) {
      sim.step(1 / 120);
      bounced ||= sim.events().some((e) => e.type === "bounce");
      const s = sim.state(id);
      if (bounced) {
        apex = Math.max(apex, s.position[1] - r);
        if (s.velocity[1] < 0) break;
      }
    }
    sim.free();
    return apex;
  };
  // The same figures the Rust drop test gives (ITF: 135–147 cm, 85–105 cm).
  assert.ok(Math.abs(drop("type2") - 1.3955) < 1e-3, `${drop("type2")}`);
  assert.ok(drop("red") > 0.85 && drop("red") < 1.05);
  // A custom ball over the Type 2 defaults.
  assert.ok(drop({ restitutionScale: 0.9 }) < drop("type2") - 0.1);
  assert.throws(() => new Simulation({ ball: "purple" }), /`ball` must be one of: type1, type2, type3, high-altitude, green, orange, red/);
  assert.throws(() => new Simulation({ ball: { restitutionSlope: 1 } }), /`ball\.restitutionSlope` must be a finite number in \[0, 0\.05\]/);
  // A ball at the red court's net height touches its cord: a netCord event with its velocities.
  const sim = new Simulation({ court: "red" });
  sim.launch({ position: [0, 0.8 + 0.02, -1], velocity: [0, 0.3, 10], spin: [0, 0, 0] });
  const events = [];
  for (let i = 0; i < 120; i++) {
    sim.step(1 / 60);
    events.push(...sim.events());
  }
  const cord = events.find((e) => e.type === "netCord");
  assert.ok(cord, JSON.stringify(events.map((e) => e.type)));
  assert.equal(typeof cord.over, "boolean");
  assert.equal(cord.velocityIn.length, 3);
  assert.ok(Math.hypot(...cord.velocityOut) < Math.hypot(...cord.velocityIn));
  const bounce = events.find((e) => e.type === "bounce");
  assert.equal(bounce.point[2] > 0, cord.over);
  // The red court's lines: 5.4 m from the net is in (its baseline is 5.485 m out).
  assert.equal(bounce.region, "far");
  sim.free();
  // Aim on the red court with the red ball lands on the target there.
  const config = { court: "red", ball: "red" };
  const r = aim({ contact: [0, 0.8, -5.4], target: [1, 4], bounds: { speed: [3, 20], elevation: [0, 0.9], spin: [-100, 100] }, config });
  assert.equal(r.status, "hit");
  const s2 = new Simulation(config);
  s2.launchShot(r.launch);
  const b = firstBounce(s2, 1 / 60);
  assert.ok(Math.hypot(b.point[0] - 1, b.point[2] - 4) < 1e-3);
  s2.free();
});

test("intercept from JS: where a player meets the ball, and typed errors", () => {
  const sim = new Simulation();
  const id = sim.launchShot({ origin: [0, 1, -11.885], speed: 30, elevation: 0.14, spin: 300 });
  const player = { position: [0.5, 12.5], height: [0.2, 1.6] };
  const r = sim.intercept(id, player, { volleys: false });
  assert.equal(r.status, "reachable");
  assert.equal(r.reason, null);
  assert.equal(r.kind, "groundstroke");
  assert.equal(r.bouncesBefore, 1);
  assert.ok(r.time > 0.8 && r.time < 1.0 && r.slack >= 0 && r.point[2] > 0);
  // Stepping the simulation to that moment puts the ball there (interpolating its steps).
  const h = sim.internalStep;
  while (sim.time + h <= r.time) sim.step(h);
  const a = sim.state(id);
  sim.step(h);
  const b = sim.state(id);
  const u = (r.time - (sim.time - h)) / h;
  const p = a.position.map((x, i) => x + (b.position[i] - x) * u);
  assert.ok(Math.hypot(...p.map((x, i) => x - r.point[i])) < 2e-3, `${p} vs ${r.point}`);
  // A ball state instead of an id, comfortable, and the reasons.
  const s = new Simulation();
  const far = s.intercept({ position: [0, 1, -11.885], velocity: [0, 4.2, 29.5], spin: [300, 0, 0] }, { position: [-5, 3], runSpeed: 1 });
  assert.equal(far.status, "unreachable");
  assert.ok(["tooFar", "bouncesTwice", "tooHigh"].includes(far.reason), far.reason);
  const comfy = s.intercept({ position: [0, 1, -11.885], velocity: [0, 4.2, 29.5], spin: [300, 0, 0] }, player, { prefer: "comfortable", volleys: false });
  assert.equal(comfy.status, "reachable");
  assert.throws(() => sim.intercept(id, { position: [0, 5], runSpeed: 0 }), /`player\.runSpeed` must be a finite number > 0 \(got 0\)/);
  assert.throws(() => sim.intercept(id, { position: [0, 5], height: [2, 1] }), /`player\.height` is inverted/);
  assert.throws(() => sim.intercept(id, { position: [0] }), /`player\.position`/);
  assert.throws(() => sim.intercept(id, player, { prefer: "latest" }), /`options\.prefer` must be one of: earliest, comfortable/);
  assert.throws(() => sim.intercept(9999, player), /no ball with id 9999/);
  sim.free();
  s.free();
});

test("aim in three dimensions from JS: sidespin bounds and a cross wind, the azimuth solved", () => {
  const wind = [6, 0, 0];
  const req = { ...request, bounds: { ...request.bounds, sidespin: [80, 250] }, config: { wind } };
  const r = aim(req);
  assert.equal(r.status, "hit");
  assert.equal(r.launch.sidespin, 80); // the sidespin nearest zero within the bounds
  const straight = Math.atan2(request.target[0] - request.contact[0], request.target[1] - request.contact[2]);
  assert.ok(Math.abs(r.launch.azimuth - straight) > 0.01, `azimuth ${r.launch.azimuth} vs ${straight}`);
  const sim = new Simulation({ wind });
  sim.launchShot(r.launch);
  const b = firstBounce(sim, 1 / 60);
  assert.ok(Math.hypot(b.point[0] - request.target[0], b.point[2] - request.target[1]) < 1e-3, JSON.stringify(b.point));
  sim.free();
  // Without sidespin bounds and wind: the planar aim, sidespin 0, azimuth straight at the target.
  const flat = aim(request);
  assert.equal(flat.launch.sidespin, 0);
  assert.equal(flat.launch.azimuth, straight);
  assert.deepEqual(aim({ ...request, bounds: { ...request.bounds, sidespin: [0, 0] } }), flat);
  assert.throws(() => aim({ ...request, bounds: { ...request.bounds, sidespin: [200, 100] } }), /bounds\.sidespin/);
  assert.throws(() => aim({ ...request, bounds: { ...request.bounds, sidespin: "both" } }), (e) => e instanceof TypeError && /bounds\.sidespin/.test(e.message));
});

test("the odds of a shot from JS: pIn with a skill, perturb deterministic, typed errors", () => {
  const skill = { speed: 1, elevation: spinshot.degToRad(1), azimuth: spinshot.degToRad(1), spin: 20 };
  const r = aim({ ...request, skill });
  assert.equal(r.status, "hit");
  assert.ok(r.pIn > 0 && r.pIn < 1, `pIn ${r.pIn}`);
  assert.equal(aim(request).pIn, null);
  // A target deep in the corner is riskier than one in the middle of the court.
  const corner = aim({ ...request, target: [3.9, 11.5], skill, region: "far" });
  const middle = aim({ ...request, target: [0, 7], skill, region: "far" });
  assert.ok(corner.pIn < middle.pIn, `corner ${corner.pIn} vs middle ${middle.pIn}`);
  // A worse player has worse odds.
  const worse = aim({ ...request, target: [0, 7], region: "far", skill: { speed: 3, elevation: 0.05, azimuth: 0.05, spin: 60 } });
  assert.ok(worse.pIn < middle.pIn, `${worse.pIn} vs ${middle.pIn}`);
  const a = spinshot.perturb(r.launch, skill, 42);
  assert.deepEqual(a, spinshot.perturb(r.launch, skill, 42));
  assert.notDeepEqual(a, spinshot.perturb(r.launch, skill, 43));
  assert.deepEqual(spinshot.perturb(r.launch, {}, 5), { ...r.launch, origin: [...r.launch.origin] });
  assert.throws(() => aim({ ...request, skill: { speed: -1 } }), /skill\.speed/);
  assert.throws(() => aim({ ...request, skill: { wobble: 1 } }), (e) => e instanceof TypeError && /skill\.wobble/.test(e.message));
  assert.throws(() => aim({ ...request, skill, region: "moon" }), /region/);
  assert.throws(() => spinshot.perturb(r.launch, skill, -1), /seed/);
  assert.throws(() => spinshot.perturb(r.launch, skill, 2 ** 33), /seed/);
  assert.throws(() => spinshot.perturb(r.launch, { spin: 1e6 }, 1), /skill\.spin/);
});

test("obstacles from JS: a lob over a player at the net, and typed errors", () => {
  const lobReq = { ...request, target: [0.5, 10], bounds: { ...request.bounds, elevation: [-0.17, 1.05] } };
  const drive = aim(lobReq);
  assert.equal(drive.overClearance, null);
  const lob = aim({ ...lobReq, over: [{ point: [0.4, 2], height: 2.8 }] });
  assert.equal(lob.status, "hit");
  assert.ok(lob.launch.elevation > drive.launch.elevation + 0.2, `${lob.launch.elevation}`);
  assert.ok(lob.overClearance >= 0.0335 - 1e-9, `${lob.overClearance}`);
  assert.throws(() => aim({ ...lobReq, over: { point: [0, 2], height: 2 } }), (e) => e instanceof TypeError && /`over`/.test(e.message));
  assert.throws(() => aim({ ...lobReq, over: Array(5).fill({ point: [0, 2], height: 2 }) }), /at most 4/);
  assert.throws(() => aim({ ...lobReq, over: [{ point: [0, 2], height: -1 }] }), /over\.height/);
  assert.throws(() => aim({ ...lobReq, over: [{ point: [0], height: 1 }] }), /over\[0\]\.point/);
  assert.throws(() => aim({ ...lobReq, over: [{ point: [0, 2], height: 1, width: 2 }] }), /over\[0\]\.width/);
});

test("area targets from JS: the fastest serve into a box, a disk, a rectangle; typed errors", () => {
  const serve = {
    contact: [-0.5, 2.7, -11.885],
    bounds: { speed: [25, 60], elevation: [-0.21, 0.17], spin: [-100, 400] },
  };
  const box = aim({ ...serve, target: { region: "far-deuce", lineMargin: 0.3 } });
  assert.equal(box.status, "hit");
  const [x, , z] = box.landing;
  assert.ok(x >= 0.3 - 1e-4 && x <= 4.115 - 0.3 + 1e-4 && z >= 0.3 - 1e-4 && z <= 6.4 - 0.3 + 1e-4, `${box.landing}`);
  assert.ok(box.miss < 1e-4, `${box.miss}`);
  // As fast as any point of the box it lands in (a few points checked).
  for (const p of [[1, 5], [2, 6], [3.5, 6], [2, 3]]) {
    const r = aim({ ...serve, target: p });
    if (r.status === "hit") assert.ok(box.flightTime <= r.flightTime * 1.005, `${p}: ${r.flightTime} < ${box.flightTime}`);
  }
  const disk = aim({ ...request, target: { point: [1, 8], radius: 0.5 } });
  assert.equal(disk.status, "hit");
  assert.ok(Math.hypot(disk.landing[0] - 1, disk.landing[2] - 8) <= 0.5 + 1e-4);
  const rect = aim({ ...request, target: { rect: [-2, 2, 9, 11], lineMargin: 0.5 } });
  assert.ok(rect.landing[2] >= 9.5 - 1e-4 && rect.landing[2] <= 10.5 + 1e-4, `${rect.landing}`);
  // The odds default to the named region.
  const odds = aim({ ...serve, target: { region: "far-deuce", lineMargin: 0.3 }, skill: { speed: 1, elevation: 0.01 } });
  assert.ok(odds.pIn > 0 && odds.pIn <= 1);
  assert.throws(() => aim({ ...request, target: { point: [1, 8], radius: 0 } }), /area\.radius/);
  assert.throws(() => aim({ ...request, target: { region: "far", lineMargin: 6 } }), /area\.x/);
  assert.throws(() => aim({ ...request, target: { region: "moon" } }), /target\.region/);
  assert.throws(() => aim({ ...request, target: { box: 1 } }), (e) => e instanceof TypeError && /`target`/.test(e.message));
});

test("closest: false skips the closest-shot search of an unreachable target", () => {
  const far = { ...request, bounds: { ...request.bounds, speed: [35, 45] }, target: [1, 4] };
  const searched = aim(far);
  const skipped = aim({ ...far, closest: false });
  assert.equal(searched.status, "unreachable");
  assert.equal(skipped.status, "unreachable");
  assert.equal(skipped.reason, searched.reason);
  assert.ok(skipped.diagnostics.flights < searched.diagnostics.flights, `${skipped.diagnostics.flights} vs ${searched.diagnostics.flights}`);
  assert.ok(searched.miss <= skipped.miss + 1e-12);
  // With a skill, the searched closest shot carries its odds; the skipped one none.
  const skill = { speed: 1, elevation: 0.01, azimuth: 0.01, spin: 10, sidespin: 5 };
  assert.equal(typeof aim({ ...far, skill }).pIn, "number");
  assert.equal(aim({ ...far, skill, closest: false }).pIn, null);
  // A reachable target is the same either way.
  assert.deepEqual(aim({ ...request, closest: false }), aim(request));
  assert.throws(() => aim({ ...request, closest: "no" }), (e) => e instanceof TypeError && /`closest`/.test(e.message));
});
