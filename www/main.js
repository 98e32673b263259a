// The spinshot playground: a game's-eye view of the package. Steps the simulation with
// step(dt) in requestAnimationFrame and aims in the Web Worker, through the package's own
// entry points. Test hook: window.__spinshot (see README, "Playground test hook").
import {
  init, Simulation, compareIntegrators, aim as aimOnMainThread,
  degToRad, radToDeg, rpmToRadPerS, radPerSToRpm, kmhToMPerS, mPerSToKmh,
} from "spinshot";
import { AimWorker } from "spinshot/worker";

const HALF = 11.885, SINGLES = 4.115, DOUBLES = 5.485, SERVICE = 6.4;
const NET_CENTRE = 0.914, NET_POST = 1.07, STICKS = 5.029;
const VIEW_Z = 14.5, VIEW_X = 8.0;
const COLORS = { euler: "#ff7b72", midpoint: "#d2a8ff", heun: "#79c0ff", rk4: "#ffa657", reference: "#ffffff" };

const hook = (window.__spinshot = {
  ready: false, aims: 0, results: 0, frames: [], lastTarget: null, lastResult: null,
  lastLanding: null, lastCall: null, drawnPaths: 0, overlay: null, errors: [],
});

const $ = (id) => document.getElementById(id);
const top = $("top"), side = $("side");
const topCtx = top.getContext("2d"), sideCtx = side.getContext("2d");

await init();
const worker = new AimWorker();
await worker.ready();

let sim = new Simulation({ surface: $("surface").value });
let shot = null; // { result, target, path: Float32Array, trail: [], bounces: [], id }
let overlay = null;

// --- inputs ---------------------------------------------------------------------------
const num = (id) => Number($(id).value);
function speedToSi(v) {
  return $("speedUnit").value === "kmh" ? kmhToMPerS(v) : v;
}
$("speedUnit").addEventListener("change", () => {
  const toKmh = $("speedUnit").value === "kmh";
  for (const id of ["vMin", "vMax"]) {
    const v = num(id);
    $(id).value = (toKmh ? mPerSToKmh(v) : kmhToMPerS(v)).toFixed(1);
  }
});
$("surface").addEventListener("change", () => sim.setSurface($("surface").value));
$("overlay").addEventListener("change", () => updateOverlay());

function contact() {
  return [num("cx"), num("cy"), num("cz")];
}

function request(target, method = $("method").value) {
  return {
    contact: contact(),
    target,
    bounds: {
      speed: [speedToSi(num("vMin")), speedToSi(num("vMax"))],
      elevation: [degToRad(num("aMin")), degToRad(num("aMax"))],
      spin: [rpmToRadPerS(num("wMin")), rpmToRadPerS(num("wMax"))],
    },
    method,
  };
}

// --- canvas geometry --------------------------------------------------------------------
function fit(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return { w: canvas.clientWidth, h: canvas.clientHeight, dpr };
}

/** Top view: z runs left to right, x bottom to top. */
function courtToTop(x, z) {
  const { clientWidth: w, clientHeight: h } = top;
  return [((z + VIEW_Z) / (2 * VIEW_Z)) * w, ((VIEW_X - x) / (2 * VIEW_X)) * h];
}
function topToCourt(px, py) {
  const { clientWidth: w, clientHeight: h } = top;
  return [VIEW_X - (py / h) * 2 * VIEW_X, (px / w) * 2 * VIEW_Z - VIEW_Z];
}

hook.courtToClient = (x, z) => {
  const r = top.getBoundingClientRect();
  const [px, py] = courtToTop(x, z);
  return { x: r.left + px, y: r.top + py };
};

function netHeight(x) {
  const ax = Math.abs(x);
  if (ax > 6.399) return 0;
  if (ax >= STICKS) return NET_POST;
  return NET_CENTRE + (NET_POST - NET_CENTRE) * (ax / STICKS) ** 2;
}

// --- aiming ------------------------------------------------------------------------------
function aimAt(target, final) {
  const c = contact();
  if (Math.sign(target[1]) === Math.sign(c[2]) || target[1] === 0) {
    $("readout").textContent = "Aim across the net from the contact point.";
    return;
  }
  hook.aims++;
  const req = request(target);
  worker.aim(req).then(
    (result) => {
      hook.results++;
      play(result, target);
      if (final) compareMethods(req);
    },
    (err) => {
      if (err.name !== "AbortError") {
        hook.errors.push(err.message);
        $("readout").textContent = `Error: ${err.message}`;
      }
    },
  );
}

let compareToken = 0;
async function compareMethods(req) {
  const token = ++compareToken;
  const rows = [];
  for (const method of ["fast", "nested", "penalty"]) {
    try {
      const r = await worker.aim({ ...req, method }, { supersede: false });
      if (token !== compareToken) return;
      rows.push(`<tr><td>${method}</td><td>${r.solveMs.toFixed(2)} ms</td><td>${r.status === "hit" ? r.flightTime.toFixed(3) + " s" : r.reason}</td><td>${r.diagnostics.flights}</td></tr>`);
      $("methods").tBodies[0].innerHTML = rows.join("");
    } catch (err) {
      if (err.name === "AbortError") return;
      throw err;
    }
  }
}

function play(result, target) {
  sim.clear();
  const region = contact()[2] < 0 ? "far" : "near";
  const id = sim.launchShot(result.launch, region);
  shot = { result, target, id, path: sim.predict(id, 1, 10), trail: [], bounces: [] };
  hook.lastResult = result;
  hook.lastTarget = target;
  hook.lastLanding = null;
  hook.lastCall = null;
  $("call").textContent = "";
  $("call").className = "call";
  const s = result.shot;
  const status = result.status === "hit" ? "on target" : `unreachable (${result.reason}): closest shot`;
  $("readout").textContent =
    `${status}\n` +
    `speed ${s.speed.toFixed(2)} m/s (${mPerSToKmh(s.speed).toFixed(1)} km/h)\n` +
    `elevation ${radToDeg(s.elevation).toFixed(2)}°, azimuth ${radToDeg(s.azimuth).toFixed(2)}°\n` +
    `spin ${s.spin.toFixed(1)} rad/s (${radPerSToRpm(s.spin).toFixed(0)} rpm)\n` +
    `flight time ${result.flightTime.toFixed(3)} s\n` +
    `net clearance ${result.netClearance === null ? "—" : (result.netClearance * 100).toFixed(1) + " cm"}\n` +
    `solved in ${result.solveMs.toFixed(2)} ms (${result.diagnostics.method}, ${result.diagnostics.flights} flights)`;
  updateOverlay();
}

function updateOverlay() {
  overlay = null;
  hook.overlay = null;
  $("deviation").textContent = "";
  if (!$("overlay").checked || !shot) return;
  overlay = compareIntegrators(shot.result.launch, 1 / 30, { surface: $("surface").value });
  hook.overlay = overlay.methods.map((m) => ({ integrator: m.integrator, maxDeviation: m.maxDeviation }));
  $("deviation").textContent =
    "max deviation from the reference at 1/30 s:\n" +
    overlay.methods.map((m) => `${m.integrator.padEnd(9)} ${(m.maxDeviation * 100).toFixed(2)} cm`).join("\n");
}

let dragging = false;
top.addEventListener("pointerdown", (e) => {
  dragging = true;
  top.setPointerCapture(e.pointerId);
  aimAt(pointerTarget(e), false);
});
top.addEventListener("pointermove", (e) => {
  if (dragging) aimAt(pointerTarget(e), false);
});
top.addEventListener("pointerup", (e) => {
  if (!dragging) return;
  dragging = false;
  aimAt(pointerTarget(e), true);
});
function pointerTarget(e) {
  const r = top.getBoundingClientRect();
  return topToCourt(e.clientX - r.left, e.clientY - r.top);
}

// Test hooks that exercise the package directly.
hook.setMethod = (m) => { $("method").value = m; };
hook.setOverlay = (on) => { $("overlay").checked = on; updateOverlay(); };
hook.workerVsMain = async (target) => {
  const req = request(target, "fast");
  const fromWorker = await worker.aim(req, { supersede: false });
  const { solveMs, ...w } = fromWorker;
  return { worker: JSON.stringify(w), main: JSON.stringify(aimOnMainThread(req)) };
};
hook.supersede = async (target) => {
  const req = request(target, "nested");
  const first = worker.aim(req).then(() => "resolved", (e) => e.name);
  const second = worker.aim({ ...req, method: "fast" }).then((r) => r.status, (e) => e.name);
  return { first: await first, second: await second };
};
/** Fraction of sampled points of the drawn trajectory whose pixel is not the background. */
hook.pathPixels = () => {
  if (!shot) return 0;
  const { dpr } = fit(side);
  const pts = sidePoints(shot.path);
  let hit = 0, n = 0;
  for (let i = 2; i < pts.length - 2; i += Math.max(1, Math.floor(pts.length / 40))) {
    const [x, y] = pts[i];
    const d = sideCtx.getImageData(Math.round(x * dpr), Math.round(y * dpr), 1, 1).data;
    n++;
    if (!(d[0] === 0x18 && d[1] === 0x22 && d[2] === 0x2e)) hit++;
  }
  return n ? hit / n : 0;
};

// --- drawing -----------------------------------------------------------------------------
/** Sizes `canvas` for the device pixel ratio and fills it; drawing is then in CSS pixels. */
function clear(canvas, ctx, color) {
  const size = fit(canvas);
  ctx.setTransform(size.dpr, 0, 0, size.dpr, 0, 0);
  ctx.fillStyle = color;
  ctx.fillRect(0, 0, size.w, size.h);
  return size;
}

/** Strokes a polyline through `pts` ([[x, y], …] in CSS pixels). */
function stroke(ctx, pts, color, width, dash) {
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.setLineDash(dash ?? []);
  ctx.beginPath();
  pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
  ctx.stroke();
  ctx.setLineDash([]);
  hook.drawnPaths++;
}

function drawCourt() {
  const ctx = topCtx;
  clear(top, ctx, "#1d5a3a");
  const [x0, y0] = courtToTop(DOUBLES, -HALF);
  const [x1, y1] = courtToTop(-DOUBLES, HALF);
  ctx.fillStyle = "#2f6fa8";
  ctx.fillRect(x0, y0, x1 - x0, y1 - y0);
  ctx.strokeStyle = "#fff";
  ctx.lineWidth = 1.5;
  const line = (xa, za, xb, zb) => {
    const [a, b] = courtToTop(xa, za), [c, d] = courtToTop(xb, zb);
    ctx.beginPath();
    ctx.moveTo(a, b);
    ctx.lineTo(c, d);
    ctx.stroke();
  };
  for (const x of [DOUBLES, -DOUBLES, SINGLES, -SINGLES]) line(x, -HALF, x, HALF);
  for (const z of [HALF, -HALF]) line(-DOUBLES, z, DOUBLES, z);
  for (const z of [SERVICE, -SERVICE]) line(-SINGLES, z, SINGLES, z);
  line(0, -SERVICE, 0, SERVICE);
  ctx.strokeStyle = "#ddd";
  ctx.lineWidth = 3;
  line(-6.399, 0, 6.399, 0);
}

/** A flat [x, y, z, …] path seen from above. */
function topPoints(path) {
  const out = [];
  for (let i = 0; i < path.length; i += 3) out.push(courtToTop(path[i], path[i + 2]));
  return out;
}

/** Side view geometry for the current shot: distance along the shot vs height. */
function sideFrame() {
  const { w, h } = { w: side.clientWidth, h: side.clientHeight };
  const c = contact();
  const t = shot?.target ?? [0, 8];
  const total = Math.hypot(t[0] - c[0], t[1] - c[2]) + 4;
  let top = 3;
  if (shot) for (let i = 1; i < shot.path.length; i += 3) top = Math.max(top, shot.path[i] + 0.5);
  // Horizontal and vertical scales are independent so the arc fills the view; the net is
  // drawn at its real height on the same vertical scale.
  return { c, t, s: (w - 20) / total, sy: (h - 16) / top, h, w };
}

function sidePoints(path) {
  const f = sideFrame();
  const az = shot ? shot.result.shot.azimuth : 0;
  const out = [];
  for (let i = 0; i < path.length; i += 3) {
    const d = (path[i] - f.c[0]) * Math.sin(az) + (path[i + 2] - f.c[2]) * Math.cos(az);
    out.push([10 + d * f.s, f.h - 8 - path[i + 1] * f.sy]);
  }
  return out;
}

function drawSide() {
  const ctx = sideCtx;
  const { w, h } = clear(side, ctx, "#18222e");
  const f = sideFrame();
  ctx.strokeStyle = "#3fb950";
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(0, h - 8);
  ctx.lineTo(w, h - 8);
  ctx.stroke();
  if (!shot) return;
  const az = shot.result.shot.azimuth;
  const dNet = -f.c[2] / Math.cos(az);
  const xNet = f.c[0] + dNet * Math.sin(az);
  const nx = 10 + dNet * f.s;
  ctx.strokeStyle = "#ddd";
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(nx, h - 8);
  ctx.lineTo(nx, h - 8 - netHeight(xNet) * f.sy);
  ctx.stroke();
  const line = (pts, color, width, dash) => stroke(ctx, pts, color, width, dash);
  if (overlay) {
    line(sidePoints(overlay.reference), COLORS.reference, 1, [4, 3]);
    for (const m of overlay.methods) line(sidePoints(m.points), COLORS[m.integrator], 1.5);
  }
  line(sidePoints(shot.path), "#f2cc60", 2.5);
  if (shot.trail.length) line(sidePoints(shot.trail.flat()), "#ffffff", 1.5);
}

function draw() {
  hook.drawnPaths = 0;
  drawCourt();
  const ctx = topCtx;
  if (shot) {
    const [tx, ty] = courtToTop(shot.target[0], shot.target[1]);
    ctx.strokeStyle = "#f85149";
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(tx, ty, 7, 0, 2 * Math.PI);
    ctx.stroke();
    stroke(ctx, topPoints(shot.path), "#f2cc60", 2, [6, 4]);
    if (shot.trail.length > 1) stroke(ctx, topPoints(shot.trail.flat()), "#ffffff", 2);
    for (const b of shot.bounces) {
      const [x, y] = courtToTop(b.point[0], b.point[2]);
      ctx.fillStyle = b.call === "in" ? "#7ee787" : "#ff7b72";
      ctx.beginPath();
      ctx.arc(x, y, 5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.font = "12px system-ui";
      ctx.fillText(b.call.toUpperCase(), x + 7, y - 7);
    }
  }
  const buf = sim.renderBuffer();
  for (let i = 0; i < buf.length; i += 6) {
    const [x, y] = courtToTop(buf[i], buf[i + 2]);
    const r = 4 + buf[i + 1] * 1.5;
    ctx.fillStyle = "#e3f75b";
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fill();
  }
  drawSide();
}

// --- frame loop --------------------------------------------------------------------------
let last = null;
function frame(now) {
  // rAF timestamps may precede the moment the loop was set up: never a negative dt.
  const dt = last === null ? 0 : Math.max(0, Math.min(0.1, (now - last) / 1000));
  last = now;
  hook.frames.push(now);
  if (hook.frames.length > 2000) hook.frames.splice(0, 1000);
  sim.step(dt * ($("slow").checked ? 0.25 : 1));
  for (const e of sim.events()) {
    if (e.type !== "bounce" || !shot || e.ball !== shot.id) continue;
    shot.bounces.push(e);
    if (e.first) {
      hook.lastLanding = e.point;
      hook.lastCall = e.call;
      $("call").textContent = `${e.call.toUpperCase()} · ${e.area}`;
      $("call").className = `call ${e.call}`;
    }
  }
  const buf = sim.renderBuffer();
  if (shot && buf.length >= 3) shot.trail.push([buf[0], buf[1], buf[2]]);
  draw();
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
window.addEventListener("resize", draw);
hook.ready = true;
document.body.dataset.ready = "true";
