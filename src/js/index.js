// spinshot: realistic tennis ball flight, bounce, line calls and a minimal-time aim solver.
// The JavaScript entry point over the wasm module. Units are SI everywhere: metres, seconds,
// kilograms, radians, rad/s, m/s. Vectors are [x, y, z] arrays, court points [x, z]; y is up,
// the court lies in the x-z plane centred on the origin with the net in the plane z = 0.

import initWasm, {
  initSync as initWasmSync,
  Simulation as WasmSimulation,
  aim as wasmAim,
  compareIntegrators as wasmCompare,
  version as wasmVersion,
} from "../../pkg/spinshot.js";

let exports_ = null;
let compiled = null;

// A bare surface preset name travels as { preset } (the wasm side takes one object shape).
const surface = (s) => (typeof s === "string" ? { preset: s } : s);
const config = (c) => (c && typeof c.surface === "string" ? { ...c, surface: surface(c.surface) } : c);

const wasmUrl = () => new URL("../../pkg/spinshot_bg.wasm", import.meta.url);
const isNode = () => typeof process !== "undefined" && !!process.versions?.node && typeof window === "undefined";

/**
 * Compiles and instantiates the wasm module once. In browsers it is fetched next to this
 * file (bundlers such as Vite rewrite the URL); in Node it is read from disk. Pass a
 * `WebAssembly.Module`, bytes, a URL or a Response to choose the source yourself.
 * Resolves to the compiled `WebAssembly.Module`, which a worker can reuse.
 */
export async function init(source) {
  if (exports_) return compiled;
  let module = source instanceof WebAssembly.Module ? source : null;
  if (!module) {
    let bytes = source;
    if (bytes === undefined) {
      if (isNode()) {
        const fs = await import(/* @vite-ignore */ "node:fs/promises");
        bytes = await fs.readFile(wasmUrl());
      } else {
        bytes = wasmUrl();
      }
    }
    if (bytes instanceof URL || typeof bytes === "string") bytes = fetch(bytes);
    if (bytes instanceof Promise) bytes = await bytes;
    if (typeof Response !== "undefined" && bytes instanceof Response) {
      module = await WebAssembly.compile(await bytes.arrayBuffer());
    } else {
      module = await WebAssembly.compile(bytes);
    }
  }
  compiled = module;
  exports_ = await initWasm({ module_or_path: module });
  return compiled;
}

/** Synchronous `init` from a compiled `WebAssembly.Module` or bytes (e.g. inside a worker). */
export function initSync(source) {
  if (exports_) return compiled;
  compiled = source instanceof WebAssembly.Module ? source : new WebAssembly.Module(source);
  exports_ = initWasmSync({ module: compiled });
  return compiled;
}

/** The compiled module, once `init` has resolved (to share with a worker). */
export function wasmModule() {
  return compiled;
}

function ready() {
  if (!exports_) throw new Error("spinshot: call `await init()` first");
  return exports_;
}

/** The wasm linear memory (its buffer is replaced when it grows). */
export function memory() {
  return ready().memory;
}

/**
 * Any number of balls over one court. Call `step(dt)` once per animation frame with the
 * frame's duration in seconds; the simulation advances in fixed internal steps (1/120 s by
 * default), so results are the same at any frame rate.
 */
export class Simulation {
  #sim;
  #view = null;
  #viewKey = "";

  /** @param {import("./index.js").SimulationConfig} [cfg] */
  constructor(cfg) {
    ready();
    this.#sim = new WasmSimulation(config(cfg) ?? null);
  }

  /** Launches a ball from `{ position, velocity, spin }`; returns its id. */
  launch(state, region) {
    return this.#sim.launch(state, region ?? undefined);
  }

  /** Launches a ball from a shot `{ origin, speed, elevation, azimuth, spin, sidespin }`, such as an aim result's `launch`. */
  launchShot(launch, region) {
    return this.#sim.launchShot(launch, region ?? undefined);
  }

  /** Removes a ball; `false` if there was none with this id. */
  remove(id) {
    return this.#sim.remove(id);
  }

  /** Removes every ball. */
  clear() {
    this.#sim.clear();
  }

  /** Advances by `dt` seconds (`>= 0`); returns the number of internal steps taken. */
  step(dt) {
    return this.#sim.step(dt);
  }

  /** Balls in play. */
  get count() {
    return this.#sim.count;
  }

  /** Simulated time, s. */
  get time() {
    return this.#sim.time;
  }

  /** Internal step, s. */
  get internalStep() {
    return this.#sim.internalStep;
  }

  /** Ids of the balls in play, in the order of `renderBuffer()`. */
  ids() {
    return this.#sim.ids();
  }

  /**
   * Interpolated positions and spins of all balls, 6 floats per ball
   * (x, y, z in m; ωx, ωy, ωz in rad/s), in `ids()` order, as a Float32Array over wasm
   * memory: no copy. Call it again after every `step`/`launch`/`remove`: the view is
   * re-created whenever the buffer moved or wasm memory grew, so it is never detached.
   */
  renderBuffer() {
    const mem = memory();
    const ptr = this.#sim.renderPtr();
    const len = this.#sim.renderLength();
    const key = `${ptr}:${len}`;
    if (!this.#view || this.#view.buffer !== mem.buffer || this.#viewKey !== key) {
      this.#view = new Float32Array(mem.buffer, ptr, len);
      this.#viewKey = key;
    }
    return this.#view;
  }

  /** Events of the last `step`: bounces with line calls, net crossings and hits, out of play. */
  events() {
    return this.#sim.events();
  }

  /** Last internal state `{ position, velocity, spin }` of a ball, or null. */
  state(id) {
    return this.#sim.state(id);
  }

  /** Interpolated (render-time) state of a ball, or null. */
  interpolated(id) {
    return this.#sim.interpolated(id);
  }

  /** Future path of a ball, flat [x, y, z, …] (m), until its `bounces`-th bounce (0: until it leaves play) or `horizon` s. */
  predict(id, bounces = 1, horizon = 10) {
    return this.#sim.predict(id, bounces, horizon);
  }

  /** The predicted next bounce of a ball (a bounce event) within `horizon` s, or null. */
  nextBounce(id, horizon = 10) {
    return this.#sim.nextBounce(id, horizon);
  }

  /** Court surface: "hard" | "clay" | "grass" | { restitution, friction, tangentialRestitution }. */
  setSurface(s) {
    this.#sim.setSurface(surface(s));
  }

  /** Frees the wasm memory held by this simulation. */
  free() {
    this.#sim.free();
    this.#view = null;
  }
}

/** Aims one shot; see the README for the request and the result. Throws on invalid input. */
export function aim(request) {
  ready();
  return wasmAim(request && request.config ? { ...request, config: config(request.config) } : request);
}

/** The paper's integrator comparison for one launch at `step` s (default 1/30). */
export function compareIntegrators(launch, step = 1 / 30, cfg) {
  ready();
  return wasmCompare(launch, step, config(cfg) ?? null);
}

/** Package version. */
export function version() {
  return ready() && wasmVersion();
}

/** rpm → rad/s. */
export const rpmToRadPerS = (rpm) => (rpm * 2 * Math.PI) / 60;
/** rad/s → rpm. */
export const radPerSToRpm = (w) => (w * 60) / (2 * Math.PI);
/** km/h → m/s. */
export const kmhToMPerS = (kmh) => kmh / 3.6;
/** m/s → km/h. */
export const mPerSToKmh = (v) => v * 3.6;
/** degrees → radians. */
export const degToRad = (d) => (d * Math.PI) / 180;
/** radians → degrees. */
export const radToDeg = (r) => (r * 180) / Math.PI;
