// Readers for every JS value the package is given. Each reads a property at most once,
// turns an exception thrown while reading (a throwing getter, a Proxy trap) into an Error
// that names the field, and never coerces: a boolean, a string or a BigInt is not a number.
// Ranges are not checked here: the Rust core validates them and the message names the field.

/** A short description of a value for error messages, safe for every JS value. */
export function describe(v: unknown): string {
  switch (typeof v) {
    case "number":
      return Object.is(v, -0) ? "-0" : String(v);
    case "string":
      return v.length > 40 ? `a string "${v.slice(0, 40)}…"` : `the string "${v}"`;
    case "bigint":
      return "a BigInt";
    case "symbol":
      return "a Symbol";
    case "boolean":
      return String(v);
    case "undefined":
      return "undefined";
    case "function":
      return "a function";
    default:
      if (v === null) return "null";
      try {
        return Array.isArray(v) ? `an array of length ${v.length}` : "an object";
      } catch {
        return "an object";
      }
  }
}

/** The Error thrown for a value of the wrong type. */
export function typeError(field: string, expected: string, got: unknown): Error {
  return new TypeError(`\`${field}\` must be ${expected} (got ${describe(got)})`);
}

/** `obj[key]`, with an exception thrown while reading it reported against `field`. */
export function prop(obj: object, key: string | number, field: string): unknown {
  try {
    return (obj as Record<string | number, unknown>)[key];
  } catch (e) {
    throw new Error(`\`${field}\` could not be read: ${e instanceof Error ? e.message : describe(e)}`);
  }
}

/** An object (not null, not an array); `what` names it. */
export function object(v: unknown, field: string): object {
  if (typeof v !== "object" || v === null || Array.isArray(v)) throw typeError(field, "an object", v);
  return v;
}

/** An optional object: `undefined` (or null) is absent. */
export function optObject(v: unknown, field: string): object | undefined {
  return v === undefined || v === null ? undefined : object(v, field);
}

/**
 * Rejects enumerable keys of `obj` (its own and inherited ones) outside `allowed` (a misspelt
 * option would otherwise be silently ignored). Symbol keys are ignored. A `for…in` loop, not
 * `Object.keys`: no array per call (a launch per landed ball is on a game's hot path).
 */
export function onlyKeys(obj: object, allowed: readonly string[], field: string): void {
  let unknown: string | undefined;
  try {
    for (const k in obj) {
      if (!allowed.includes(k)) {
        unknown = k;
        break;
      }
    }
  } catch (e) {
    throw new Error(`\`${field}\` could not be read: ${e instanceof Error ? e.message : describe(e)}`);
  }
  if (unknown !== undefined) {
    const where = field ? `${field}.${unknown}` : unknown;
    throw new TypeError(`unknown field \`${where}\` (expected one of: ${allowed.join(", ")})`);
  }
}

/** A number (any, NaN and infinities included: the core checks the range). */
export function number(v: unknown, field: string): number {
  if (typeof v !== "number") throw typeError(field, "a number", v);
  return v;
}

/** An optional number: `undefined` (or null) gives `fallback`. */
export function optNumber(v: unknown, field: string, fallback: number): number {
  return v === undefined || v === null ? fallback : number(v, field);
}

/** A whole number in [0, 2³² − 1] (a ball id, a count). */
export function u32(v: unknown, field: string): number {
  if (typeof v !== "number" || !Number.isInteger(v) || v < 0 || v > 0xffffffff) {
    throw typeError(field, "a whole number in [0, 4294967295]", v);
  }
  return v;
}

/** A string. */
export function string(v: unknown, field: string): string {
  if (typeof v !== "string") throw typeError(field, "a string", v);
  return v;
}

/** An array-like of exactly `n` numbers (arrays and typed arrays), written into `out` at `at`. */
export function numbers(v: unknown, n: number, field: string, out: Float64Array, at: number): void {
  if (typeof v !== "object" || v === null) throw typeError(field, `an array of ${n} numbers`, v);
  const a = v as ArrayLike<unknown>;
  // One guarded pass; the field names are only built for an error.
  let len: unknown;
  let i = 0;
  let x: unknown;
  try {
    len = a.length;
    if (len === n) {
      for (; i < n; i++) {
        x = a[i];
        if (typeof x !== "number") break;
        out[at + i] = x;
      }
    }
  } catch (e) {
    const where = len === n ? `${field}[${i}]` : field;
    throw new Error(`\`${where}\` could not be read: ${e instanceof Error ? e.message : describe(e)}`);
  }
  if (len !== n) throw typeError(field, `an array of ${n} numbers`, v);
  if (i < n) throw typeError(`${field}[${i}]`, "a number", x);
}

/** The index of `name` in `table`, or an Error listing the choices. */
export function choice(v: unknown, table: readonly string[], field: string): number {
  const i = typeof v === "string" ? table.indexOf(v) : -1;
  if (i < 0) throw typeError(field, `one of: ${table.join(", ")}`, v);
  return i;
}
