// `npm run bench`, wasm part: the package's wasm under Node against the best plain-JS peer
// (bench/peer.js: the same model, integrator and internal step). Each comparison first checks
// that the peer computes the same thing, then times both in the same process, interleaved,
// over three rounds (medians). Prints tables and writes bench/results.json (merging
// bench/results-native.json from the native benchmark).
import { readFileSync, writeFileSync, existsSync } from "node:fs";
import os from "node:os";
import { init, Simulation, aim, planShot } from "../dist/js/index.js";
import { PeerSimulation, predictPath } from "./peer.js";

await init();
const here = (p) => new URL(p, import.meta.url);
const requests = JSON.parse(readFileSync(here("./requests.json"), "utf8"));
const now = () => performance.now();
// Nearest-rank quantile (the same definition as the native benchmark).
const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.max(0, Math.ceil(q * s.length) - 1)];
};
const median = (xs) => quantile(xs, 0.5);
const ROUNDS = 3;

/** A deterministic stream of launch states: groundstrokes and serves over the net. */
function launches(seed) {
  let s = seed;
  const rnd = () => ((s = (s * 16807) % 2147483647) / 2147483647);
  return () => {
    const dir = rnd() < 0.5 ? 1 : -1;
    return {
      position: [rnd() * 8 - 4, 0.6 + rnd() * 2, -dir * (10 + rnd() * 2)],
      velocity: [rnd() * 2 - 1, 2 + rnd() * 6, dir * (18 + rnd() * 22)],
      spin: [dir * (rnd() * 600 - 150), rnd() * 60 - 30, 0],
    };
  };
}

// --- the peer computes what spinshot computes ----------------------------------------------
function checkPeer(config = undefined, peerArgs = []) {
  const next = launches(3);
  const sim = new Simulation(config);
  const peer = new PeerSimulation(100, ...peerArgs);
  const ids = [];
  for (let i = 0; i < 100; i++) {
    const l = next();
    ids.push(sim.launch(l));
    peer.launch(l.position, l.velocity, l.spin);
  }
  // 0.25 s: every ball still in flight, before any contact.
  for (let f = 0; f < 15; f++) {
    sim.step(1 / 60);
    peer.step(1 / 60);
  }
  let worst = 0;
  ids.forEach((id, i) => {
    const s = sim.state(id);
    const mine = [...s.position, ...s.velocity];
    const theirs = [peer.px[i], peer.py[i], peer.pz[i], peer.vx[i], peer.vy[i], peer.vz[i]];
    mine.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - theirs[k]))));
  });
  sim.free();
  // The same model: spinshot's q^(-2/5) is within 3.4e-9 relative of the peer's Math.pow,
  // which shows as a few 1e-9 in these states; a different model would differ by far more.
  if (!(worst < 1e-7)) throw new Error(`the peer differs from spinshot by ${worst} (states after 0.25 s)`);
  return worst;
}

// --- per-frame cost at N balls in flight --------------------------------------------------
/**
 * One 60 Hz frame = step(1/60) + the render buffer, balls relaunched at their first contact
 * outside the timed part. With the default 1/30 s step every other frame takes the step, so
 * the figure is the mean frame (the cost of a second of play divided by 60); the frames that
 * take a step are reported too.
 */
function frames(n, { frames: count = 120, config, peerArgs = [] } = {}) {
  const next = launches(11 + n);
  const sim = new Simulation(config);
  const peer = new PeerSimulation(n, ...peerArgs);
  for (let i = 0; i < n; i++) {
    const l = next();
    sim.launch(l);
    peer.launch(l.position, l.velocity, l.spin);
  }
  const relaunchLanded = () => {
    for (const e of sim.eventsBuffer().length ? sim.events() : []) {
      if (e.type === "bounce" || e.type === "outOfPlay" || e.type === "netHit") {
        if (!sim.relaunch(e.ball, next())) sim.launch(next());
      }
    }
    for (let i = 0; i < peer.n; i++) if (peer.contact[i]) peer.set(i, ...Object.values(next()));
  };
  const tSim = [], tPeer = [], tSimStep = [];
  for (let f = 0; f < count; f++) {
    let t0 = now();
    const steps = sim.step(1 / 60);
    sim.renderBuffer();
    const t = now() - t0;
    tSim.push(t);
    if (steps > 0) tSimStep.push(t);
    t0 = now();
    peer.step(1 / 60);
    peer.renderBuffer();
    tPeer.push(now() - t0);
    relaunchLanded();
  }
  sim.free();
  const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
  return { sim: mean(tSim), peer: mean(tPeer), simStepFrame: median(tSimStep) };
}

/** Medians over three rounds of `frames` (`config` and the peer's matching arguments). */
function frameTable(n, config = undefined, peerArgs = [], stepsPerFrame = 0.5) {
  const rounds = [];
  for (let r = 0; r < ROUNDS; r++) rounds.push(frames(n, { config, peerArgs }));
  const sim = median(rounds.map((x) => x.sim)), peer = median(rounds.map((x) => x.peer));
  return {
    balls: n,
    config: config ? `${config.integrator}, 1/${Math.round(1 / config.step)} s` : "default (rk4, 1/30 s)",
    spinshot_mean_frame_ms: sim,
    spinshot_step_frame_ms: median(rounds.map((x) => x.simStepFrame)),
    peer_mean_frame_ms: peer,
    peer_over_spinshot: peer / sim,
    spinshot_ns_per_ball_step: (sim * 1e6) / (stepsPerFrame * n),
    spread_spinshot_ms: [Math.min(...rounds.map((x) => x.sim)), Math.max(...rounds.map((x) => x.sim))],
  };
}

/**
 * Relaunching 2 % of the balls per frame (remove + launch of a new ball), in one simulation:
 * frames alternate between relaunching inside the timed part and outside it, so both kinds
 * see the same balls and the same machine.
 */
function churnTable(n) {
  const next = launches(17);
  const sim = new Simulation();
  const ids = [];
  for (let i = 0; i < n; i++) ids.push(sim.launch(next()));
  const k = Math.floor(n * 0.02);
  let cursor = 0;
  // The new states are made before the timed part (a game has them at hand; making them is
  // not the library's cost).
  let batch = [];
  const prepare = () => (batch = Array.from({ length: k }, next));
  const relaunch = () => {
    for (let j = 0; j < k; j++) {
      const slot = (cursor + j) % n;
      sim.remove(ids[slot]);
      ids[slot] = sim.launch(batch[j]);
    }
    cursor += k;
  };
  // In pairs of frames (one 1/30 s step each), alternating: the relaunches of both frames of
  // a pair inside the timed part, or outside it.
  const plain = [], churned = [];
  for (let p = 0; p < 120; p++) {
    const inside = p % 2 === 0;
    let t = 0;
    for (let f = 0; f < 2; f++) {
      prepare();
      if (!inside) relaunch();
      const t0 = now();
      if (inside) relaunch();
      sim.step(1 / 60);
      sim.renderBuffer();
      t += now() - t0;
    }
    (inside ? churned : plain).push(t / 2);
  }
  sim.free();
  const base = median(plain), with_ = median(churned);
  return { balls: n, relaunched_per_frame: k, frame_ms: base, frame_with_relaunch_ms: with_, added_fraction: with_ / base - 1 };
}

// --- events() at 10 000 balls ------------------------------------------------------------
function eventsCost(n) {
  const next = launches(5);
  const sim = new Simulation();
  for (let i = 0; i < n; i++) sim.launch(next());
  const tObj = [], tFlat = [];
  let count = 0;
  for (let f = 0; f < 60; f++) {
    sim.step(1 / 60);
    let t0 = now();
    const e = sim.events();
    tObj.push(now() - t0);
    t0 = now();
    sim.eventsBuffer();
    tFlat.push(now() - t0);
    count += e.length;
  }
  sim.free();
  return { balls: n, events_per_frame: count / 60, events_ms: median(tObj), events_buffer_ms: median(tFlat) };
}

// --- path prediction to the first bounce -----------------------------------------------------
function prediction() {
  const state = { position: [0, 1, -11.885], velocity: [0, 4.2, 29.5], spin: [300, 0, 0] };
  const sim = new Simulation();
  const id = sim.launch(state);
  const out = new Float64Array(3 * 4000);
  // Same path: spinshot's points to the contact vs the peer's.
  const mine = sim.predict(id, 1, 10);
  const into = new Float32Array(3 * 4000);
  const n = predictPath(state.position, state.velocity, state.spin, out);
  let worst = 0;
  for (let i = 0; i < 3 * (n - 1); i++) worst = Math.max(worst, Math.abs(mine[i] - out[i]));
  if (!(worst < 1e-4)) throw new Error(`the peer's path differs by ${worst} m`);
  // Short calls: more rounds than elsewhere, each timing both in turn, and the ratio taken
  // per round (a slow spell of the machine then falls on both sides of one ratio).
  const reps = 2000;
  const rounds = [];
  for (let r = 0; r < 3 * ROUNDS; r++) {
    let t0 = now();
    for (let i = 0; i < reps; i++) sim.predictInto(id, into, 1, 10);
    const w = ((now() - t0) * 1000) / reps;
    t0 = now();
    for (let i = 0; i < reps; i++) predictPath(state.position, state.velocity, state.spin, out);
    const j = ((now() - t0) * 1000) / reps;
    rounds.push([w, j]);
  }
  sim.free();
  const w = median(rounds.map((x) => x[0])), j = median(rounds.map((x) => x[1]));
  const ratio = median(rounds.map((x) => x[1] / x[0]));
  return { spinshot_us: w, peer_us: j, peer_over_spinshot: ratio, points: mine.length / 3, peer_points: n, max_difference_m: worst };
}

// --- intercept: a drive, met about 1 s after the shot ------------------------------------------
function interceptBench() {
  const sim = new Simulation();
  const id = sim.launchShot({ origin: [0, 1, -11.885], speed: 30, elevation: 0.14, spin: 300 });
  const player = { position: [0.5, 12.5], height: [0.2, 1.6] };
  const options = { volleys: false };
  const first = sim.intercept(id, player, options);
  if (first.status !== "reachable" || !(first.time > 0.8)) throw new Error(`intercept: ${JSON.stringify(first)}`);
  const times = [];
  for (let r = 0; r < 2000; r++) {
    const t0 = now();
    sim.intercept(id, player, options);
    times.push((now() - t0) * 1000);
  }
  sim.free();
  return { contact_after_s: first.time, intercept_median_us: median(times), intercept_p99_us: quantile(times, 0.99) };
}

// --- aim per method -------------------------------------------------------------------------
function aimBench(method, reps, curving = null, label = null) {
  const times = [];
  let flights = 0, hits = 0;
  for (const [i, r] of requests.entries()) {
    let best = Infinity, out;
    const req = curving ? { ...curving(r, i), method } : { ...r, method };
    for (let k = 0; k < reps; k++) {
      const t0 = now();
      out = aim(req);
      best = Math.min(best, now() - t0);
    }
    times.push(best);
    flights += out.diagnostics.flights;
    hits += out.status === "hit";
  }
  return { method: label ? `${method}, ${label}` : method, aim_median_ms: median(times), aim_p99_ms: quantile(times, 0.99), flights_per_aim: flights / requests.length, hits, requests: requests.length };
}

/**
 * The request set made three-dimensional: sidespin bounds of ±200 rad/s and, for every other
 * request, a 5 m/s wind across the court (+x), so the azimuth is solved.
 */
const curving = (r, i) => ({
  ...r,
  bounds: { ...r.bounds, sidespin: [-200, 200] },
  ...(i % 2 ? { config: { wind: [5, 0, 0] } } : {}),
});

const peerDifference = Math.max(checkPeer(), checkPeer({ integrator: "heun", step: 1 / 120 }, [1 / 120, "heun"]));
for (let i = 0; i < 3; i++) frames(1000, { frames: 30 }); // warm up both
const perFrame = [frameTable(100), frameTable(10000)];
// The paper's configuration (Heun at 1/120 s, the default before RK4 at 1/30 s), both engines.
const heun = frameTable(10000, { integrator: "heun", step: 1 / 120 }, [1 / 120, "heun"], 2);
const churn = churnTable(10000);
const events = eventsCost(10000);
const predict = prediction();
const intercepts = interceptBench();
for (const r of requests.slice(0, 20)) aim(r);
// The odds of every request's shot for a club player (σ 1 m/s, 1°, 1°, 20 rad/s, 10 rad/s).
const skill = { speed: 1, elevation: Math.PI / 180, azimuth: Math.PI / 180, spin: 20, sidespin: 10 };
const withOdds = (r) => ({ ...r, skill });
const crossWind = (r) => ({ ...r, bounds: { ...r.bounds, sidespin: [-200, 200] }, config: { wind: [5, 0, 0] } });
const aims = [
  aimBench("fast", 20), aimBench("nested", 1), aimBench("penalty", 1),
  aimBench("fast", 20, curving, "sidespin ±200 rad/s, every other request in a 5 m/s cross wind"),
  aimBench("fast", 10, crossWind, "sidespin ±200 rad/s, 5 m/s cross wind"),
  aimBench("fast", 20, withOdds, "with pIn (skill σ 1 m/s, 1°, 1°, 20, 10 rad/s)"),
];
// Choosing a shot: planShot over an 8 × 8 grid of the far half, with the odds; and the fastest
// serve into a box (an area target). Medians of 5 runs.
const timed = (f, n = 5) => {
  const ts = [];
  let out;
  for (let k = 0; k < n; k++) {
    const t0 = now();
    out = f();
    ts.push(now() - t0);
  }
  return { ms: median(ts), out };
};
const plan = timed(() => planShot({ ...requests[1], target: undefined, skill, candidates: { region: "far", nx: 8, nz: 8 }, opponent: [0, 11] }));
const serveArea = timed(() => aim({ contact: [-0.5, 2.7, -11.885], target: { region: "far-deuce", lineMargin: 0.3 }, bounds: { speed: [25, 60], elevation: [-0.21, 0.17], spin: [-100, 400] } }));
const choosing = {
  plan_shot_64_candidates_ms: plan.ms,
  plan_shot_hits: plan.out.filter((r) => r.result.status === "hit").length,
  serve_into_box_area_ms: serveArea.ms,
  serve_into_box_point_aims: serveArea.out.diagnostics.iterations,
};
const ratio = aims[1].aim_median_ms / aims[0].aim_median_ms;
// What pIn adds, from `fast` with and without it timed in turn on each request (best of 20
// each): the rows above are measured apart, minutes apart, while the machine's speed drifts.
// In A B B A order: an aim right after the same request's runs faster (a request with pIn
// but none computed measured 4 % faster second and 15 % slower first), so each is timed in
// both places; also the median over requests of the difference of each one's bests.
function oddsCost(reps) {
  const [plain, odds, added] = [[], [], []];
  for (const r of requests) {
    const best = [Infinity, Infinity];
    const both = [r, withOdds(r)];
    for (let k = 0; k < reps; k++)
      for (const m of [0, 1, 1, 0]) {
        const t0 = now();
        aim(both[m]);
        best[m] = Math.min(best[m], now() - t0);
      }
    plain.push(best[0]);
    odds.push(best[1]);
    added.push(best[1] - best[0]);
  }
  return { plain: median(plain), odds: median(odds), added: median(added) };
}
const odds = oddsCost(10);
const oddsAdded = odds.odds / odds.plain - 1;
const machine = { node: process.version, cpu: os.cpus()[0]?.model ?? "?", cpus: os.cpus().length, platform: `${os.platform()} ${os.arch()}` };

console.log(`\nwasm under Node ${machine.node} on ${machine.cpus} × ${machine.cpu}`);
console.log(`peer check: 100 balls after 0.25 s (RK4 at 1/30 s and Heun at 1/120 s), positions (m) and velocities (m/s) within ${peerDifference.toExponential(2)} of spinshot's`);
console.log("one 60 Hz frame (step(1/60): one RK4 step at 1/30 s every other frame; plus the render buffer), mean frame, medians of 3 rounds:");
console.table(perFrame);
console.log("the same frame in the paper's configuration (two Heun steps at 1/120 s a frame):");
console.table([heun]);
console.log("relaunching 2 % of 10 000 balls per frame (remove + launch, inside the timed frame):");
console.table([churn]);
console.log("events() at 10 000 balls:");
console.table([events]);
console.log("path prediction to the first bounce (predictInto(id, out, 1) vs the peer's predictPath, both into a preallocated output; medians of 9 rounds, the ratio per round):");
console.table([predict]);
console.log("intercept (a drive met after its bounce, about 1 s out):");
console.table([intercepts]);
console.log(`aim over ${requests.length} fixed requests (fast: best of 20 or 10 runs each; nested, penalty: one run)`);
console.table(aims);
console.log("choosing a shot (planShot over 64 candidates with pIn; the fastest serve into a box, 30 cm in):");
console.table([choosing]);
console.log(`nested/fast median ratio: ${ratio.toFixed(1)}; pIn adds ${(100 * oddsAdded).toFixed(0)} % to the fast median (${odds.plain.toFixed(4)} → ${odds.odds.toFixed(4)} ms, timed in turn on each request, A B B A; median added ${(1000 * odds.added).toFixed(1)} µs)`);

const native = existsSync(here("./results-native.json")) ? JSON.parse(readFileSync(here("./results-native.json"), "utf8")) : null;
const results = {
  machine,
  wasm: {
    peer_check_max_difference_m: peerDifference,
    per_frame: perFrame,
    per_frame_heun_120: heun,
    relaunch: churn,
    events,
    path_prediction: predict,
    intercept: intercepts,
    aim: aims,
    nested_over_fast_median_ratio: ratio,
    odds_added_fraction: oddsAdded,
    odds_timed_in_turn_ms: odds,
    choosing,
  },
  native,
};
writeFileSync(here("./results.json"), JSON.stringify(results, null, 2) + "\n");
console.log("written bench/results.json");
