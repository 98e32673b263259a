// A plain JavaScript implementation of the same flight model (gravity, drag with the
// spin-dependent coefficient, Magnus lift; Cross's coefficients) and Heun's step, written for
// the benchmark: wasm versus JS for predicting a path. Not part of the package.
const R = 0.0335, M = 0.0577, RHO = 1.21, G = 9.81;
const K = (RHO * Math.PI * R * R) / (2 * M);

function accel(v, w, out) {
  const speed = Math.hypot(v[0], v[1], v[2]);
  const surface = Math.hypot(w[0], w[1], w[2]) * R;
  let cd = 0.55;
  if (surface > 0 && speed > 0) {
    const s = surface / speed;
    cd += s * Math.pow(22.5 * s * s * Math.sqrt(s) + 4.2, -0.4);
  }
  const drag = -K * cd * speed;
  out[0] = drag * v[0];
  out[1] = drag * v[1] - G;
  out[2] = drag * v[2];
  const denom = 2 * surface + speed;
  if (surface > 0 && denom > 0) {
    const m = (K * R * speed) / denom;
    out[0] += m * (w[1] * v[2] - w[2] * v[1]);
    out[1] += m * (w[2] * v[0] - w[0] * v[2]);
    out[2] += m * (w[0] * v[1] - w[1] * v[0]);
  }
}

/** Path of the centre every `h` s until it comes down to one radius: flat [x, y, z, …]. */
export function predictPath(pos, vel, spin, h = 1 / 120, maxSteps = 100000) {
  const p = pos.slice(), v = vel.slice();
  const a1 = [0, 0, 0], a2 = [0, 0, 0], vp = [0, 0, 0];
  const out = [p[0], p[1], p[2]];
  for (let i = 0; i < maxSteps && p[1] > R; i++) {
    accel(v, spin, a1);
    for (let k = 0; k < 3; k++) vp[k] = v[k] + a1[k] * h;
    accel(vp, spin, a2);
    for (let k = 0; k < 3; k++) {
      p[k] += (v[k] + vp[k]) * 0.5 * h;
      v[k] += (a1[k] + a2[k]) * 0.5 * h;
    }
    out.push(p[0], p[1], p[2]);
  }
  return new Float32Array(out);
}
