// aimMany and planShot over the built package.
import { test } from "node:test";
import assert from "node:assert/strict";
import { init, aim, aimMany, planShot, candidatePoints, degToRad, MAX_BATCH, PLAN_FLIGHTS } from "../../dist/js/index.js";

await init();
const base = {
  contact: [0, 1, -11.885],
  bounds: { speed: [10, 40], elevation: [degToRad(-10), degToRad(35)], spin: [-300, 500] },
};
const skill = { speed: 1, elevation: degToRad(1), azimuth: degToRad(1), spin: 20 };

test("aimMany is aim over each request, errors name the index", () => {
  const reqs = [[1, 8], [-2, 10], [0, 5]].map((target) => ({ ...base, target }));
  assert.deepEqual(aimMany(reqs), reqs.map((r) => aim(r)));
  assert.throws(() => aimMany([{ ...base, target: [0, 5] }, { ...base, target: [0, -5] }]), /requests\[1\]: /);
  assert.throws(() => aimMany({}), TypeError);
  assert.throws(() => aimMany(Array(MAX_BATCH + 1).fill(reqs[0])), /at most 1024/);
});

test("planShot ranks a grid over a region by the documented score; every hit lands on its candidate", () => {
  const points = candidatePoints({ region: "far", nx: 4, nz: 4, lineMargin: 0.5 });
  assert.equal(points.length, 16);
  for (const [x, z] of points) assert.ok(Math.abs(x) <= 4.115 - 0.5 + 1e-9 && z >= 0.5 - 1e-9 && z <= 11.885 - 0.5 + 1e-9, `${x}, ${z}`);
  assert.deepEqual([points[0], points[15]].map((p) => p.map((v) => Math.round(v * 1000) / 1000)), [[-3.615, 0.5], [3.615, 11.385]]);
  const ranked = planShot({ ...base, skill, candidates: { region: "far", nx: 4, nz: 4, lineMargin: 0.5 }, opponent: [2, 11], weights: { pIn: 1, time: 1, opponent: 0.1 } });
  assert.equal(ranked.length, 16);
  for (let i = 1; i < ranked.length; i++) assert.ok(ranked[i - 1].score >= ranked[i].score);
  for (const r of ranked) {
    if (r.result.status !== "hit") {
      assert.equal(r.score, -Infinity);
      continue;
    }
    assert.ok(r.result.miss < 1e-4);
    const expected = r.result.pIn - r.result.flightTime + 0.1 * Math.hypot(r.target[0] - 2, r.target[1] - 11);
    assert.ok(Math.abs(r.score - expected) < 1e-12, `${r.score} vs ${expected}`);
  }
  // A heavy opponent weight sends the ball away from the opponent.
  const away = planShot({ ...base, candidates: { region: "far", nx: 4, nz: 4 }, opponent: [3, 11], weights: { opponent: 10 } });
  assert.ok(away[0].target[0] < 0, `best ${away[0].target}`);
  // A list of candidates, one unreachable (too short for these speeds): last.
  const list = planShot({ ...base, bounds: { ...base.bounds, speed: [30, 40] }, candidates: [[0, 0.5], [1, 9]] });
  assert.deepEqual(list.map((r) => r.target), [[1, 9], [0, 0.5]]);
  assert.equal(list[1].score, -Infinity);
});

test("planShot's candidates are the aims a request per candidate gives, to the solver's tolerances", () => {
  // The plan reads its request once; each candidate's solve starts from its nearest aimed
  // neighbour's frontier (Newton from its points): the same shots to the solves' tolerances,
  // in fewer flights.
  const plan = { ...base, skill, candidates: { region: "far", nx: 4, nz: 4 }, config: { airDensity: 1.1 }, margin: 0.05 };
  const ranked = planShot(plan);
  const { candidates, ...request } = plan;
  assert.equal(ranked.length, 16);
  let [planned, alone] = [0, 0];
  for (const r of ranked) {
    const a = aim({ closest: false, maxFlights: PLAN_FLIGHTS, ...request, target: r.target });
    assert.equal(r.result.status, a.status, `${r.target}`);
    planned += r.result.diagnostics.flights;
    alone += a.diagnostics.flights;
    if (a.status !== "hit") continue;
    const t = `${r.target}: ${r.result.flightTime} vs ${a.flightTime}`;
    assert.ok(Math.abs(r.result.flightTime - a.flightTime) <= 1e-6 * a.flightTime, t);
    assert.ok(r.result.miss < 1e-4 && r.result.netClearance >= 0.05 - 1e-9, t);
    for (const k of ["speed", "elevation", "spin"]) assert.ok(Math.abs(r.result.launch[k] - a.launch[k]) <= 1e-4 * (1 + Math.abs(a.launch[k])), `${t} ${k}`);
    // A shot that moved by a hair may move a lattice point across a line.
    assert.ok(Math.abs(r.result.pIn - a.pIn) <= 3 / 768, `${t}: pIn ${r.result.pIn} vs ${a.pIn}`);
  }
  assert.ok(planned < 0.8 * alone, `${planned} flights planned, ${alone} alone`);
  assert.ok(ranked.some((r) => r.result.status === "hit" && r.result.pIn > 0), "hits with odds");
  // A request error names the candidate; an empty list plans nothing.
  assert.throws(() => planShot({ ...base, candidates: [[0, 5], [0, -5]] }), /candidates\[1\]: /);
  assert.deepEqual(planShot({ ...base, candidates: [] }), []);
});

test("planShot rejects bad plans with typed errors", () => {
  assert.throws(() => planShot({ ...base, candidates: { region: "moon" } }), /candidates\.region/);
  assert.throws(() => planShot({ ...base, candidates: { region: "far", nx: 0 } }), /candidates\.nx/);
  assert.throws(() => planShot({ ...base, candidates: { region: "far", lineMargin: 5 } }), /lineMargin/);
  assert.throws(() => planShot({ ...base, candidates: { region: "far", spacing: 1 } }), /candidates\.spacing/);
  assert.throws(() => planShot({ ...base, candidates: [[0]] }), /candidates\[0\]/);
  assert.throws(() => planShot({ ...base, candidates: [[0, 5]], weights: { luck: 1 } }), /weights\.luck/);
  assert.throws(() => planShot({ ...base, candidates: [[0, 5]], opponent: "net" }), /opponent/);
});

test("planShot gives each candidate PLAN_FLIGHTS unless the plan sets maxFlights", () => {
  const plan = { ...base, candidates: { region: "far", nx: 3, nz: 3, lineMargin: 0.3 } };
  for (const r of planShot(plan)) assert.ok(r.result.diagnostics.flights <= PLAN_FLIGHTS, `${r.result.diagnostics.flights}`);
  const wide = planShot({ ...plan, maxFlights: 600 });
  assert.ok(wide.some((r) => r.result.diagnostics.flights > 0));
  for (const r of planShot({ ...plan, maxFlights: 40 })) assert.ok(r.result.diagnostics.flights <= 40);
});
