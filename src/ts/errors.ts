// Every error message of the package is written here, from the codes, numbers and core
// field names that the wasm layer throws (a `Failure`), with the field named as the JS user
// wrote it: `air_density` → `airDensity`, `state.pos.x` → `state.position[0]`.

import { glue } from "./glue.js";

const EXPECTED = [
  () => "a finite number",
  () => "a finite number > 0",
  () => "a finite number >= 0",
  (min: number, max: number) => `a finite number in [${min}, ${max}]`,
  () => "a whole number >= 1",
  (min: number, max: number) => `a whole number in [${min}, ${max}]`,
];

/** Core segment names that the JS API spells differently. */
const RENAMED: Record<string, string> = { pos: "position", vel: "velocity", compare: "" };
/** Vector-valued fields and the index of each axis name in their JS arrays. */
const AXES: Record<string, Record<string, number>> = {
  position: { x: 0, y: 1, z: 2 },
  velocity: { x: 0, y: 1, z: 2 },
  spin: { x: 0, y: 1, z: 2 },
  origin: { x: 0, y: 1, z: 2 },
  contact: { x: 0, y: 1, z: 2 },
  wind: { x: 0, y: 1, z: 2 },
  target: { x: 0, z: 1 },
};
/** Top-level core fields that belong to the configuration (prefixed `config.` in an aim). */
const CONFIG_ROOTS = new Set([
  "ball", "air_density", "gravity", "aero", "integrator", "step", "max_time", "surface", "net",
  "max_bounces", "rest_speed", "max_frame", "config", "wind", "air",
]);

const camel = (s: string): string => s.replace(/_([a-z])/g, (_, c: string) => c.toUpperCase());

/** The JS name of a core field; `configPrefix` is prepended to configuration fields. */
export function jsField(core: string, configPrefix = ""): string {
  const segs = core.split(".").filter((s) => s !== "");
  let out = "";
  let prev = "";
  for (const raw of segs) {
    const seg = raw in RENAMED ? RENAMED[raw] : camel(raw);
    if (seg === "") continue;
    const axis = AXES[prev]?.[seg];
    if (axis !== undefined) out += `[${axis}]`;
    else out += out === "" ? seg : `.${seg}`;
    prev = seg;
  }
  return CONFIG_ROOTS.has(segs[0] ?? "") ? configPrefix + out : out;
}

const num = (x: number): string => (Object.is(x, -0) ? "-0" : String(x));

/** The Error for a core failure. */
export function failureError(f: glue.Failure, configPrefix = ""): Error {
  const field = jsField(f.field, configPrefix);
  switch (f.kind) {
    case 0: {
      const expected = (EXPECTED[f.expected] ?? EXPECTED[0])(f.min, f.max);
      return new RangeError(`\`${field}\` must be ${expected} (got ${num(f.value)})`);
    }
    case 1:
      return new RangeError(`\`${field}\` is inverted: min ${num(f.min)} > max ${num(f.max)}`);
    case 2:
      return new RangeError(`\`${field}\`: ${f.detail}`);
    case 3:
      return new Error(`the flight state became non-finite at t = ${f.value} s`);
    case 4:
      return new RangeError(`no ${f.detail} with id ${f.value}`);
    case 6:
      return new RangeError(`invalid snapshot: ${f.detail}`);
    default:
      return new RangeError(`\`${field}\` must be one of: ${f.detail.split(",").join(", ")}`);
  }
}

/** Runs a wasm call, turning a thrown `Failure` into an Error (and freeing it). */
export function call<T>(f: () => T, configPrefix = ""): T {
  try {
    return f();
  } catch (e) {
    throw thrown(e, configPrefix);
  }
}

/** What `call` throws for `e`: a `Failure` as an Error (freed), anything else as it is. */
export function thrown(e: unknown, configPrefix = ""): unknown {
  if (e instanceof glue.Failure) {
    const err = failureError(e, configPrefix);
    e.free();
    return err;
  }
  return e;
}
