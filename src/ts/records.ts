// JS objects → the flat records the wasm layer takes, and flat records → JS objects. The
// layouts come from the wasm module (`layout(kind)`), so every index is looked up by name.

import { choice, number, numbers, object, onlyKeys, optNumber, optObject, prop, typeError } from "./read.js";
import type {
  AimResult, AreaName, ContactKind, InterceptReason, InterceptResult, BallState, LaunchRecord, OutOfPlayReason, RegionName,
  SimEvent, Vec3,
} from "./types.js";
import { ready, type Layout } from "./wasm.js";

const CONFIG_KEYS = [
  "ball", "airDensity", "air", "wind", "gravity", "aero", "integrator", "step", "maxTime",
  "surface", "net", "court", "maxBounces", "restSpeed", "maxFrame",
] as const;
const AIR_KEYS = ["altitude", "temperature", "humidity", "pressure"] as const;
const BALL_KEYS = ["radius", "mass", "inertiaFactor", "restitutionScale", "restitutionSlope"] as const;
const SURFACE_KEYS = ["restitution", "friction", "tangentialRestitution", "rollingResistance"] as const;
const AIM_KEYS = [
  "contact", "target", "bounds", "method", "margin", "tolerance", "maxFlights", "config", "skill", "region", "over", "closest",
] as const;
const SKILL_KEYS = ["speed", "elevation", "azimuth", "spin", "sidespin"] as const;

/** `skill.speed` … `skill.sidespin`: built once, not for every aim with a skill. */
const SKILL_FIELDS = SKILL_KEYS.map((k) => `skill.${k}`);

/** A skill object's standard deviations, in `SKILL_KEYS` order, written into `out` at `at`. */
export function skillNumbers(v: unknown, field: "skill", out: Float64Array, at: number): void {
  const s = object(v, field);
  onlyKeys(s, SKILL_KEYS, field);
  for (let i = 0; i < SKILL_KEYS.length; i++) {
    out[at + i] = optNumber(prop(s, SKILL_KEYS[i], SKILL_FIELDS[i]), SKILL_FIELDS[i], 0);
  }
}
const BOUNDS_KEYS = ["speed", "elevation", "spin", "sidespin"] as const;
const STATE_KEYS = ["position", "velocity", "spin"] as const;
const STATE_FIELDS = ["state.position", "state.velocity", "state.spin"] as const;
const LAUNCH_KEYS = ["origin", "speed", "elevation", "azimuth", "spin", "sidespin"] as const;

/**
 * Reusable record arrays by length: allocating a small typed array costs microseconds in
 * V8 (an ArrayBuffer each), more than the wasm call it feeds. A record is taken, filled,
 * passed to wasm (which copies it) and given back; a call nested inside a getter while a
 * record is being read takes another one, so records are never shared.
 */
const pool: Map<number, Float64Array[]> = new Map();

/** A record array of length `n` from the pool. */
export function takeRecord(n: number): Float64Array {
  return pool.get(n)?.pop() ?? new Float64Array(n);
}

/** Gives `r` back to the pool once wasm has copied it. */
export function giveRecord(r: Float64Array): void {
  const list = pool.get(r.length);
  if (!list) pool.set(r.length, [r]);
  else if (list.length < 8) list.push(r);
}

/** The dotted name of `key` under `prefix`. */
const at = (prefix: string, key: string): string => (prefix ? `${prefix}.${key}` : key);

/** Writes a surface (a preset name or custom constants) into a record at `layout`'s slots. */
export function writeSurface(v: unknown, field: string, out: Float64Array, l: Layout): void {
  const { names } = ready();
  if (typeof v === "string") {
    out[l.surface] = choice(v, names.surface, field);
    return;
  }
  if (typeof v !== "object" || v === null || Array.isArray(v)) {
    throw new TypeError(
      `\`${field}\` must be one of: ${names.surface.join(", ")}, or { restitution, friction, tangentialRestitution? }`,
    );
  }
  onlyKeys(v, SURFACE_KEYS, field);
  out[l.surface] = -1;
  const get = (k: string) => prop(v, k, at(field, k));
  const required = (k: string) => {
    const x = get(k);
    if (x === undefined || x === null) throw new TypeError(`\`${at(field, k)}\` is required`);
    return optNumber(x, at(field, k), 0);
  };
  out[l.restitution] = required("restitution");
  out[l.friction] = required("friction");
  out[l.tangentialRestitution] = optNumber(get("tangentialRestitution"), at(field, "tangentialRestitution"), 0);
  out[l.rollingResistance] = optNumber(get("rollingResistance"), at(field, "rollingResistance"), ready().defaults.config[l.rollingResistance]);
}

/** The optional numbers `keys` of sub-object `obj` (named `field`) into `out`, over its defaults. */
function optFields(obj: object, keys: readonly string[], field: string, out: Float64Array, l: Layout): void {
  onlyKeys(obj, keys, field);
  for (const k of keys) {
    const f = at(field, k);
    out[l[k]] = optNumber(prop(obj, k, f), f, out[l[k]]);
  }
}

/** The `layout("config")` record of a configuration (undefined or null: the defaults). */
export function configRecord(v: unknown, field = ""): Float64Array {
  const { layouts, names, defaults } = ready();
  const l = layouts.config;
  const out = Float64Array.from(defaults.config);
  const cfg = optObject(v, field || "config");
  if (!cfg) return out;
  onlyKeys(cfg, CONFIG_KEYS, field);
  const get = (k: string) => prop(cfg, k, at(field, k));
  const ball = get("ball");
  if (typeof ball === "string") out[l.ball] = choice(ball, names.ball, at(field, "ball"));
  else {
    const custom = optObject(ball, at(field, "ball"));
    if (custom) {
      out[l.ball] = -1;
      optFields(custom, BALL_KEYS, at(field, "ball"), out, l);
    }
  }
  for (const k of ["airDensity", "gravity", "step", "maxTime", "maxBounces", "restSpeed", "maxFrame"]) {
    out[l[k]] = optNumber(get(k), at(field, k), out[l[k]]);
  }
  for (const [k, table] of [["aero", "aero"], ["integrator", "integrator"], ["net", "net"], ["court", "court"]] as const) {
    const x = get(k);
    if (x !== undefined && x !== null) out[l[k]] = choice(x, names[table], at(field, k));
  }
  const surface = get("surface");
  if (surface !== undefined && surface !== null) writeSurface(surface, at(field, "surface"), out, l);
  const wind = get("wind");
  if (wind !== undefined && wind !== null) numbers(wind, 3, at(field, "wind"), out, l.windX);
  const air = optObject(get("air"), at(field, "air"));
  // `airDensity` given explicitly overrides the conditions.
  if (air) {
    optFields(air, AIR_KEYS, at(field, "air"), out, l);
    const explicit = get("airDensity");
    out[l.airSet] = explicit === undefined || explicit === null ? 1 : 0;
  }
  return out;
}

/** The `layout("state")` record of `{ position, velocity, spin }`. */
export function stateRecord(v: unknown, field: string): Float64Array {
  const s = object(v, field);
  onlyKeys(s, STATE_KEYS, field);
  const out = takeRecord(9);
  try {
    for (let i = 0; i < 3; i++) {
      const k = STATE_KEYS[i];
      const name = field === "state" ? STATE_FIELDS[i] : at(field, k);
      numbers(prop(s, k, name), 3, name, out, 3 * i);
    }
  } catch (e) {
    giveRecord(out);
    throw e;
  }
  return out;
}

/** The `layout("launch")` record of a launch. */
export function launchRecord(v: unknown, field: string): Float64Array {
  const s = object(v, field);
  onlyKeys(s, LAUNCH_KEYS, field);
  const l = ready().layouts.launch;
  const out = takeRecord(8);
  try {
    numbers(prop(s, "origin", at(field, "origin")), 3, at(field, "origin"), out, l.originX);
    for (const k of ["speed", "elevation"]) {
      const x = prop(s, k, at(field, k));
      if (x === undefined || x === null) throw new TypeError(`\`${at(field, k)}\` is required`);
      out[l[k]] = optNumber(x, at(field, k), 0);
    }
    for (const k of ["azimuth", "spin", "sidespin"]) out[l[k]] = optNumber(prop(s, k, at(field, k)), at(field, k), 0);
  } catch (e) {
    giveRecord(out);
    throw e;
  }
  return out;
}

/**
 * The request's `target` into `out`: a court point [x, z], or an area — `{point, radius}` (a
 * disk), `{region, lineMargin?}` (a named region shrunk by the margin, m) or
 * `{rect: [x0, x1, z0, z1], lineMargin?}`.
 */
function areaTarget(t: unknown, out: Float64Array, l: Layout): void {
  const { names } = ready();
  if (t === null || typeof t !== "object" || Array.isArray(t) || ArrayBuffer.isView(t)) {
    numbers(t, 2, "target", out, l.targetX);
    return;
  }
  const o = t as object;
  const get = (k: string) => prop(o, k, `target.${k}`);
  if (get("point") !== undefined) {
    onlyKeys(o, ["point", "radius"], "target");
    numbers(get("point"), 2, "target.point", out, l.areaA);
    out[l.areaC] = number(get("radius"), "target.radius");
    out[l.areaKind] = 2;
  } else if (get("region") !== undefined) {
    onlyKeys(o, ["region", "lineMargin"], "target");
    out[l.areaA] = choice(get("region"), names.region, "target.region");
    out[l.areaB] = optNumber(get("lineMargin"), "target.lineMargin", 0);
    out[l.areaKind] = 3;
  } else if (get("rect") !== undefined) {
    onlyKeys(o, ["rect", "lineMargin"], "target");
    numbers(get("rect"), 4, "target.rect", out, l.areaA);
    const m = optNumber(get("lineMargin"), "target.lineMargin", 0);
    if (!(m >= 0)) throw typeError("target.lineMargin", "a number ≥ 0", m);
    out[l.areaA] += m;
    out[l.areaB] -= m;
    out[l.areaC] += m;
    out[l.areaD] -= m;
    out[l.areaKind] = 1;
  } else {
    throw typeError("target", "a court point [x, z] or an area ({point, radius}, {region, lineMargin?} or {rect, lineMargin?})", t);
  }
  // The point fields stay a valid point (the area's own centre is aimed at through the area).
  out[l.targetX] = 0;
  out[l.targetZ] = 1;
}

/** The `layout("aim")` and `layout("config")` records of an aim request. */
export function aimRecords(v: unknown): { request: Float64Array; config: Float64Array } {
  const { layouts, names, defaults } = ready();
  const l = layouts.aim;
  const r = object(v, "request");
  onlyKeys(r, AIM_KEYS, "");
  const get = (k: string) => prop(r, k, k);
  const out = Float64Array.from(defaults.aim);
  numbers(get("contact"), 3, "contact", out, l.contactX);
  areaTarget(get("target"), out, l);
  const b = object(get("bounds"), "bounds");
  onlyKeys(b, BOUNDS_KEYS, "bounds");
  const pair = new Float64Array(2);
  for (const k of BOUNDS_KEYS) {
    const v = prop(b, k, `bounds.${k}`);
    // Sidespin is optional (none by default); the others are required.
    if (k === "sidespin" && (v === undefined || v === null)) continue;
    numbers(v, 2, `bounds.${k}`, pair, 0);
    out[l[`${k}Min`]] = pair[0];
    out[l[`${k}Max`]] = pair[1];
  }
  const method = get("method");
  if (method !== undefined && method !== null) out[l.method] = choice(method, names.method, "method");
  const margin = get("margin");
  if (margin !== undefined && margin !== null) {
    out[l.margin] = optNumber(margin, "margin", 0);
    out[l.marginSet] = 1;
  }
  out[l.tolerance] = optNumber(get("tolerance"), "tolerance", out[l.tolerance]);
  const maxFlights = get("maxFlights");
  if (maxFlights !== undefined && maxFlights !== null) {
    out[l.maxFlights] = optNumber(maxFlights, "maxFlights", 0);
    out[l.maxFlightsSet] = 1;
  }
  const skill = get("skill");
  if (skill !== undefined && skill !== null) {
    skillNumbers(skill, "skill", out, l.skillSpeed);
    out[l.skillSet] = 1;
  }
  out[l.oddsRegion] = regionCode(get("region"), "region");
  const closest = get("closest");
  if (closest !== undefined && closest !== null) {
    if (typeof closest !== "boolean") throw typeError("closest", "a boolean", closest);
    out[l.closest] = closest ? 1 : 0;
  }
  const over = get("over");
  if (over !== undefined && over !== null) {
    if (!Array.isArray(over)) throw typeError("over", "an array of {point, height}", over);
    if (over.length > 4) throw new RangeError(`\`over\` holds at most 4 obstacles (got ${over.length})`);
    over.forEach((o, k) => {
      const f = `over[${k}]`;
      const ob = object(o, f);
      onlyKeys(ob, ["point", "height"], f);
      numbers(prop(ob, "point", `${f}.point`), 2, `${f}.point`, out, l[`over${k}X`]);
      out[l[`over${k}Height`]] = number(prop(ob, "height", `${f}.height`), `${f}.height`);
    });
    out[l.overCount] = over.length;
  }
  return { request: out, config: configRecord(get("config"), "config") };
}

const vec = (r: Float64Array, i: number): Vec3 => [r[i], r[i + 1], r[i + 2]];

/** A `layout("state")` record as a state object. */
export function stateObject(r: Float64Array): BallState {
  return { position: vec(r, 0), velocity: vec(r, 3), spin: vec(r, 6) };
}

/** The events in `r` (`layout("event")` records end to end). */
export function eventObjects(r: Float64Array): SimEvent[] {
  const { layouts, names } = ready();
  const l = layouts.event;
  const stride = Object.keys(l).length;
  const out: SimEvent[] = [];
  for (let o = 0; o + stride <= r.length; o += stride) {
    const base = { ball: r[o + l.ball], time: r[o + l.time], point: vec(r, o + l.pointX) };
    switch (names.event[r[o + l.type]]) {
      case "netCrossing":
        out.push({ type: "netCrossing", ...base, clearance: r[o + l.clearance] });
        break;
      case "netHit":
        out.push({ type: "netHit", ...base });
        break;
      case "netCord":
        out.push({
          type: "netCord",
          ...base,
          over: r[o + l.over] === 1,
          velocityIn: vec(r, o + l.velocityInX),
          velocityOut: vec(r, o + l.velocityOutX),
        });
        break;
      case "bounce":
        out.push({
          type: "bounce",
          ...base,
          bounce: r[o + l.bounce],
          call: r[o + l.callIn] === 1 ? "in" : "out",
          region: names.region[r[o + l.region]] as RegionName,
          area: names.area[r[o + l.area]] as AreaName,
          first: r[o + l.first] === 1,
          velocityIn: vec(r, o + l.velocityInX),
          velocityOut: vec(r, o + l.velocityOutX),
        });
        break;
      default:
        out.push({ type: "outOfPlay", ...base, reason: names.outReason[r[o + l.reason]] as OutOfPlayReason });
    }
  }
  return out;
}

/** A `layout("aimResult")` record as an aim result. */
export function aimObject(r: Float64Array): AimResult {
  const { layouts, names } = ready();
  const l = layouts.aimResult;
  const launch: LaunchRecord = {
    origin: vec(r, l.originX),
    speed: r[l.speed],
    elevation: r[l.elevation],
    azimuth: r[l.azimuth],
    spin: r[l.spin],
    sidespin: r[l.sidespin],
  };
  const clearance = r[l.netClearance];
  return {
    status: r[l.status] === 0 ? "hit" : "unreachable",
    reason: r[l.status] === 0 ? null : (names.reason[r[l.reason]] as AimResult["reason"]),
    launch,
    flightTime: r[l.flightTime],
    landing: vec(r, l.landingX),
    miss: r[l.miss],
    netClearance: Number.isNaN(clearance) ? null : clearance,
    diagnostics: {
      method: names.method[r[l.method]] as AimResult["diagnostics"]["method"],
      flights: r[l.flights],
      evaluations: r[l.evaluations],
      iterations: r[l.iterations],
      termination: names.termination[r[l.termination]] as AimResult["diagnostics"]["termination"],
    },
    pIn: Number.isNaN(r[l.pIn]) ? null : r[l.pIn],
    overClearance: Number.isNaN(r[l.overClearance]) ? null : r[l.overClearance],
  };
}

/** A region name as its code (undefined or null: −1, the default region). */
export function regionCode(v: unknown, field = "region"): number {
  return v === undefined || v === null ? -1 : choice(v, ready().names.region, field);
}


const PLAYER_KEYS = ["position", "runSpeed", "reaction", "reach", "height"] as const;
const INTERCEPT_KEYS = ["prefer", "volleys", "maxBounces", "horizon"] as const;

/** The `layout("intercept")` record of a player and intercept options. */
export function interceptRecord(player: unknown, options: unknown): Float64Array {
  const { layouts, names } = ready();
  const l = layouts.intercept;
  const out = takeRecord(Object.keys(l).length);
  try {
    const p = object(player, "player");
    onlyKeys(p, PLAYER_KEYS, "player");
    numbers(prop(p, "position", "player.position"), 2, "player.position", out, l.x);
    const d = ready().defaults.intercept;
    for (const k of ["runSpeed", "reaction", "reach"]) {
      out[l[k]] = optNumber(prop(p, k, `player.${k}`), `player.${k}`, d[l[k]]);
    }
    const h = prop(p, "height", "player.height");
    if (h === undefined || h === null) [out[l.heightMin], out[l.heightMax]] = [d[l.heightMin], d[l.heightMax]];
    else numbers(h, 2, "player.height", out, l.heightMin);
    const o = optObject(options, "options");
    const get = (k: string) => (o ? prop(o, k, `options.${k}`) : undefined);
    if (o) onlyKeys(o, INTERCEPT_KEYS, "options");
    const prefer = get("prefer");
    out[l.prefer] = prefer === undefined || prefer === null ? d[l.prefer] : choice(prefer, names.prefer, "options.prefer");
    const volleys = get("volleys");
    if (volleys !== undefined && volleys !== null && typeof volleys !== "boolean") {
      throw typeError("options.volleys", "a boolean", volleys);
    }
    out[l.volleys] = volleys === undefined || volleys === null ? d[l.volleys] : Number(volleys);
    out[l.maxBounces] = optNumber(get("maxBounces"), "options.maxBounces", d[l.maxBounces]);
    out[l.horizon] = optNumber(get("horizon"), "options.horizon", d[l.horizon]);
  } catch (e) {
    giveRecord(out);
    throw e;
  }
  return out;
}

/** An intercept result from its `layout("interceptResult")` record. */
export function interceptObject(r: Float64Array): InterceptResult {
  const { layouts, names } = ready();
  const l = layouts.interceptResult;
  const reachable = r[l.status] === 0;
  return {
    status: reachable ? "reachable" : "unreachable",
    reason: reachable ? null : (names.unreachable[r[l.reason]] as InterceptReason),
    time: r[l.time],
    point: vec(r, l.pointX),
    velocity: vec(r, l.velocityX),
    kind: names.contactKind[r[l.kind]] as ContactKind,
    bouncesBefore: r[l.bouncesBefore],
    runDistance: r[l.runDistance],
    slack: r[l.slack],
  };
}
