// The Simulation class: any number of balls over one court, stepped once per animation frame.

import { call, thrown } from "./errors.js";
import { number, numbers, optNumber, u32, typeError } from "./read.js";
import {
  configRecord, eventObjects, giveRecord, interceptObject, interceptRecord, launchRecord,
  regionCode, stateObject, stateRecord, writeSurface,
} from "./records.js";
import type { InterceptOptions, InterceptResult, Player } from "./types.js";
import type { BallState, BallStateInput, BounceEvent, Launch, RegionName, SimEvent, SimulationConfig, Surface, Vec3Like } from "./types.js";
import { glue } from "./glue.js";
import { memory, ready } from "./wasm.js";

/**
 * Any number of balls over one court. Call `step(dt)` once per animation frame with the
 * frame's duration in seconds; the simulation advances in fixed internal steps (1/30 s by
 * default), so its states are the same at any frame rate.
 *
 * Unknown ids (never launched, or removed) read as absent everywhere: `state`,
 * `interpolated`, `predict` and `nextBounce` return `null`, `remove` returns `false`.
 * After `free()` every call throws "this Simulation was freed"; a second `free()` does
 * nothing.
 */
export class Simulation {
  #sim: glue.Simulation | null;
  #view: Float32Array | null = null;
  #pathCache: Float32Array | null = null;

  /** A simulation with the given configuration; every field is optional. */
  constructor(config?: SimulationConfig) {
    ready();
    const record = configRecord(config);
    this.#sim = call(() => new glue.Simulation(record));
  }

  #live(): glue.Simulation {
    if (!this.#sim) throw new Error("this Simulation was freed");
    return this.#sim;
  }

  /**
   * Launches a ball from `{ position, velocity, spin }` (m, m/s, rad/s); returns its id.
   * `region` names where it must land for line calls (default: the singles half across the
   * net). Each component must lie within ±1000 m, ±150 m/s and ±1500 rad/s.
   */
  launch(state: BallStateInput, region?: RegionName): number {
    const sim = this.#live();
    // No closures on this path (a launch per landed ball is a game's hot path).
    const r = stateRecord(state, "state");
    try {
      return sim.launch(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], regionCode(region));
    } catch (e) {
      throw thrown(e);
    } finally {
      giveRecord(r);
    }
  }

  /** Launches a ball from a shot `{ origin, speed, elevation, azimuth?, spin?, sidespin? }`, such as an aim result's `launch`. */
  launchShot(launch: Launch, region?: RegionName): number {
    const sim = this.#live();
    return withRecord(launchRecord(launch, "launch"), (r) => sim.launchShot(r, regionCode(region)));
  }

  /**
   * Puts ball `id` back into play from `{ position, velocity, spin }`, keeping its id (a
   * game relaunching the same ball), in O(1); `false` if there is no ball with this id.
   */
  relaunch(id: number, state: BallStateInput, region?: RegionName): boolean {
    const sim = this.#live();
    const i = u32(id, "id");
    const r = stateRecord(state, "state");
    try {
      return sim.relaunch(i, r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], regionCode(region));
    } catch (e) {
      throw thrown(e);
    } finally {
      giveRecord(r);
    }
  }

  /**
   * Where and when `player` can meet a ball: ball `id` of this simulation, or a ball in
   * `state` now (a `{position, velocity, spin}`). The earliest reachable moment on the
   * ball's predicted path (or the most comfortable, `prefer: "comfortable"`) on the player's
   * side, after at most `maxBounces` bounces (at least one without volleys), its centre in
   * the player's height window, and no further from the player than its reach plus its run
   * speed times the time after its reaction. The path is searched every 1/480 s (2.1 ms) or
   * finer and the earliest moment refined to 1e-9 s. Throws for an unknown id.
   */
  intercept(ball: number | BallStateInput, player: Player, options?: InterceptOptions): InterceptResult {
    const sim = this.#live();
    const request = interceptRecord(player, options);
    try {
      const out = typeof ball === "number"
        ? call(() => sim.intercept(u32(ball, "ball"), EMPTY, request))
        : withRecord(stateRecord(ball, "state"), (s) => sim.intercept(0, s, request));
      return interceptObject(out);
    } finally {
      giveRecord(request);
    }
  }

  /** Removes a ball in O(1) (the last ball takes its place in `ids()` order); `false` if there was none with this id. */
  remove(id: number): boolean {
    const sim = this.#live();
    return sim.remove(u32(id, "id"));
  }

  /** Whether a ball with this id is in play. */
  has(id: number): boolean {
    const sim = this.#live();
    return sim.has(u32(id, "id"));
  }

  /** Removes every ball. */
  clear(): void {
    this.#live().clear();
  }

  /**
   * Advances by a frame of `dt` seconds; returns the number of internal steps taken. A
   * negative `dt` (timer skew between `performance.now()` and a requestAnimationFrame
   * timestamp) advances nothing; at most `maxFrame` (0.25 s by default) is simulated.
   * NaN, infinities and non-numbers throw.
   *
   * With `until` (a whole number of internal steps, see `steps`), no internal step is taken
   * past step `until`: the rest of the frame stays accumulated (at most `maxFrame` of it) and
   * is spent by later calls. A game holds the ball at a moment it scheduled this way (a hit on
   * step `until`, whatever the frame rate) and calls `step(0)` once it has acted.
   */
  step(dt: number, until?: number): number {
    const sim = this.#live();
    const d = number(dt, "dt");
    if (until === undefined) return call(() => sim.step(d));
    if (typeof until !== "number" || !Number.isInteger(until) || until < 0) {
      throw typeError("until", "a whole number of steps ≥ 0", until);
    }
    return call(() => sim.stepUntil(d, until));
  }

  /** Internal steps taken since creation (`time` = `steps` × `internalStep`). */
  get steps(): number {
    return this.#live().steps;
  }

  /** Balls in play. */
  get count(): number {
    return this.#live().count;
  }

  /** Simulated time, s. */
  get time(): number {
    return this.#live().time;
  }

  /** Internal step, s. */
  get internalStep(): number {
    return this.#live().internalStep;
  }

  /** Ids of the balls in play, in the order of `renderBuffer()`. */
  ids(): Uint32Array {
    return this.#live().ids();
  }

  /**
   * Interpolated positions and spins of all balls, 6 floats per ball (x, y, z in m;
   * ωx, ωy, ωz in rad/s), in `ids()` order, as a Float32Array over wasm memory: no copy.
   * The view is valid until the next call into the package (wasm memory may grow and
   * detach it); call `renderBuffer()` again each frame, or use `renderInto`.
   */
  renderBuffer(): Float32Array {
    const sim = this.#live();
    const mem = memory();
    const ptr = sim.renderPtr();
    const len = sim.renderLength();
    const v = this.#view;
    if (!v || v.buffer !== mem.buffer || v.byteOffset !== ptr || v.length !== len) {
      this.#view = new Float32Array(mem.buffer, ptr, len);
    }
    return this.#view!;
  }

  /**
   * Copies the render buffer (see `renderBuffer`) into `out`, as many floats as fit; returns
   * the number of floats the whole buffer holds (6 per ball). `out` never detaches.
   */
  renderInto(out: Float32Array): number {
    const sim = this.#live();
    if (!(out instanceof Float32Array)) throw typeError("out", "a Float32Array", out);
    return sim.renderInto(out);
  }

  /** Events of the last `step`: bounces with line calls, net crossings and hits, out of play. */
  events(): SimEvent[] {
    return eventObjects(this.#live().events());
  }

  /**
   * The events of the last `step` as one flat Float64Array, `eventLayout()` numbers per
   * event (for bulk consumers: no object per event).
   */
  eventsBuffer(): Float64Array {
    return this.#live().events();
  }

  /** Last internal state `{ position, velocity, spin }` of a ball, or null. */
  state(id: number): BallState | null {
    const sim = this.#live();
    const r = sim.state(u32(id, "id"));
    return r ? stateObject(r) : null;
  }

  /** Interpolated (render-time) state of a ball, or null. */
  interpolated(id: number): BallState | null {
    const sim = this.#live();
    const r = sim.interpolated(u32(id, "id"));
    return r ? stateObject(r) : null;
  }

  /**
   * Future path of a ball, flat [x, y, z, …] (m): its centre at every internal step until its
   * `bounces`-th bounce, whose contact point ends the path (0: until it leaves play), or
   * `horizon` s (>= 0), as a new Float32Array; null for an unknown id.
   */
  predict(id: number, bounces = 1, horizon = 10): Float32Array | null {
    const n = this.#predict(id, bounces, horizon);
    return n === null ? null : this.#pathView(n).slice(0, 3 * n);
  }

  /**
   * `predict` into a caller's Float32Array (no allocation): writes as many floats as fit and
   * returns the number of points of the whole path (3 floats each); null for an unknown id.
   */
  predictInto(id: number, out: Float32Array, bounces = 1, horizon = 10): number | null {
    if (!(out instanceof Float32Array)) throw typeError("out", "a Float32Array", out);
    const n = this.#predict(id, bounces, horizon);
    if (n === null) return null;
    const path = this.#pathView(n);
    // A loop, not `set` over a subarray: a new typed array costs more than these few copies.
    const m = Math.min(3 * n, out.length);
    for (let k = 0; k < m; k++) out[k] = path[k];
    return n;
  }

  #predict(id: number, bounces: number, horizon: number): number | null {
    const sim = this.#live();
    const i = u32(id, "id");
    const n = u32(bounces, "bounces");
    const h = optNumber(horizon, "horizon", 10);
    const points = call(() => sim.predict(i, n, h));
    return points < 0 ? null : points;
  }

  /** A view of the path buffer holding at least `points` points (kept while it stays valid). */
  #pathView(points: number): Float32Array {
    const buffer = memory().buffer;
    const ptr = this.#live().pathPtr();
    let v = this.#pathCache;
    if (v === null || v.buffer !== buffer || v.byteOffset !== ptr || v.length < 3 * points) {
      v = this.#pathCache = new Float32Array(buffer, ptr, 3 * points);
    }
    return v;
  }

  /** The predicted next bounce of a ball within `horizon` s, or null (none, or an unknown id). */
  nextBounce(id: number, horizon = 10): BounceEvent | null {
    const sim = this.#live();
    const i = u32(id, "id");
    const h = optNumber(horizon, "horizon", 10);
    if (!sim.has(i)) return null;
    const r = call(() => sim.nextBounce(i, h));
    return r ? (eventObjects(r)[0] as BounceEvent) : null;
  }

  /** Replaces the wind, [x, y, z] m/s (each component within ±50), from the next internal step. */
  setWind(wind: Vec3Like): void {
    const sim = this.#live();
    const w = new Float64Array(3);
    numbers(wind, 3, "wind", w, 0);
    call(() => sim.setWind(w[0], w[1], w[2]));
  }

  /** Court surface: "hard" | "clay" | "grass" | { restitution, friction, tangentialRestitution? }. */
  setSurface(surface: Surface): void {
    const sim = this.#live();
    const l = ready().layouts.config;
    const r = new Float64Array(Object.keys(l).length);
    writeSurface(surface, "surface", r, l);
    call(() => sim.setSurface(r[l.surface], r[l.restitution], r[l.friction], r[l.tangentialRestitution], r[l.rollingResistance]));
  }

  /**
   * The whole state of the simulation (configuration, time, accumulator, every ball) as
   * bytes: versioned, with a checksum. Restoring them and stepping on gives states
   * bit-identical to stepping this simulation — for rollback netcode, replays and save
   * games. Events are not saved: a restored simulation reports none until its next step.
   */
  snapshot(): Uint8Array {
    return this.#live().snapshot();
  }

  /**
   * Replaces this simulation's state with a snapshot's. Truncated, corrupted or foreign
   * bytes throw an Error and leave it unchanged.
   */
  restore(bytes: Uint8Array | ArrayBuffer): void {
    const sim = this.#live();
    const b = snapshotBytes(bytes);
    call(() => sim.restore(b));
    this.#view = null;
  }

  /** A new simulation from `snapshot()` bytes (see `restore`). */
  static restore(bytes: Uint8Array | ArrayBuffer): Simulation {
    const b = snapshotBytes(bytes);
    const s = new Simulation();
    s.restore(b);
    return s;
  }

  /** Frees the wasm memory held by this simulation; later calls throw, a second free does nothing. */
  free(): void {
    if (this.#sim) {
      this.#sim.free();
      this.#sim = null;
      this.#view = null;
    }
  }
}

/** Runs a wasm call on a pooled record, then gives the record back. */
const EMPTY = new Float64Array(0);

function withRecord<T>(record: Float64Array, f: (r: Float64Array) => T): T {
  try {
    return call(() => f(record));
  } finally {
    giveRecord(record);
  }
}

function snapshotBytes(v: unknown): Uint8Array {
  if (v instanceof ArrayBuffer) return new Uint8Array(v);
  if (!(v instanceof Uint8Array)) throw typeError("bytes", "a Uint8Array", v);
  return v;
}

/** Numbers per event in `Simulation.eventsBuffer()`, and the index of each field. */
export function eventLayout(): Readonly<Record<string, number>> {
  return ready().layouts.event;
}
