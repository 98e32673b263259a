// The benchmark's peer: the same flight model (gravity, drag with Cross's spin-dependent
// coefficient, Magnus lift), the same integrator and the same internal step as spinshot's
// default (classic RK4 at 1/30 s; Heun for the other configuration the bench times), written the way a careful JavaScript programmer would: structure of arrays in
// Float64Arrays, scalar locals, no allocation per step, Math.sqrt and Math.pow, a fixed-step
// accumulator and an interpolated render buffer. Per internal step it also does the event
// work every game needs — ground contact and net-plane crossing — by sign changes of the
// step's end states. Not part of the package.

const R = 0.0335, M = 0.0577, RHO = 1.21, G = 9.81;
const K = (RHO * Math.PI * R * R) / (2 * M);
const KR = K * R;

/** The acceleration at velocity (vx, vy, vz) with spin w and surface speed |w|r, into `a`. */
function accel(vx, vy, vz, wx, wy, wz, surface, a, o) {
  const speed = Math.sqrt(vx * vx + vy * vy + vz * vz);
  let cd = 0.55;
  if (surface > 0 && speed > 0) {
    const s = surface / speed;
    cd += s * Math.pow(22.5 * s * s * Math.sqrt(s) + 4.2, -0.4);
  }
  const drag = -K * cd * speed;
  let ax = drag * vx, ay = drag * vy, az = drag * vz;
  const denom = 2 * surface + speed;
  if (surface > 0 && denom > 0) {
    const m = (KR * speed) / denom;
    ax += m * (wy * vz - wz * vy);
    ay += m * (wz * vx - wx * vz);
    az += m * (wx * vy - wy * vx);
  }
  a[o] = ax;
  a[o + 1] = ay - G;
  a[o + 2] = az;
}

export class PeerSimulation {
  /** `capacity` balls, `integrator` ("rk4" or "heun") at `step` s (the package's default: RK4 at 1/30). */
  constructor(capacity, step = 1 / 30, integrator = "rk4") {
    this.h = step;
    this.tick = integrator === "rk4" ? this.tickRk4 : this.tickHeun;
    this.n = 0;
    this.acc = 0;
    const f = () => new Float64Array(capacity);
    this.px = f(); this.py = f(); this.pz = f();
    this.vx = f(); this.vy = f(); this.vz = f();
    this.wx = f(); this.wy = f(); this.wz = f();
    this.surface = f();
    this.qx = f(); this.qy = f(); this.qz = f(); // previous positions, for interpolation
    this.contact = new Uint8Array(capacity);
    this.crossed = new Uint8Array(capacity);
    this.render = new Float32Array(capacity * 6);
    this.a = new Float64Array(12);
  }

  /** Adds a ball; returns its index. */
  launch(p, v, w) {
    const i = this.n++;
    this.set(i, p, v, w);
    return i;
  }

  /** Puts ball `i` back at a new state (relaunch). */
  set(i, p, v, w) {
    this.px[i] = this.qx[i] = p[0]; this.py[i] = this.qy[i] = p[1]; this.pz[i] = this.qz[i] = p[2];
    this.vx[i] = v[0]; this.vy[i] = v[1]; this.vz[i] = v[2];
    this.wx[i] = w[0]; this.wy[i] = w[1]; this.wz[i] = w[2];
    this.surface[i] = Math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * R;
    this.contact[i] = 0;
    this.crossed[i] = 0;
  }

  /** One Heun step of every ball. */
  tickHeun() {
    const { h, a, px, py, pz, vx, vy, vz, wx, wy, wz, surface, qx, qy, qz, contact, crossed } = this;
    const hh = 0.5 * h;
    for (let i = 0; i < this.n; i++) {
      const x = px[i], y = py[i], z = pz[i];
      const ux = vx[i], uy = vy[i], uz = vz[i];
      const sx = wx[i], sy = wy[i], sz = wz[i], sf = surface[i];
      accel(ux, uy, uz, sx, sy, sz, sf, a, 0);
      const ex = ux + a[0] * h, ey = uy + a[1] * h, ez = uz + a[2] * h;
      accel(ex, ey, ez, sx, sy, sz, sf, a, 3);
      qx[i] = x; qy[i] = y; qz[i] = z;
      const ny = y + (uy + ey) * hh, nz = z + (uz + ez) * hh;
      px[i] = x + (ux + ex) * hh; py[i] = ny; pz[i] = nz;
      vx[i] = ux + (a[0] + a[3]) * hh; vy[i] = uy + (a[1] + a[4]) * hh; vz[i] = uz + (a[2] + a[5]) * hh;
      if (ny <= R && y > R) contact[i] = 1;
      if ((z < 0) !== (nz < 0)) crossed[i] = 1;
    }
  }

  /** One classic RK4 step of every ball. */
  tickRk4() {
    const { h, a, px, py, pz, vx, vy, vz, wx, wy, wz, surface, qx, qy, qz, contact, crossed } = this;
    const hh = 0.5 * h, h6 = h / 6;
    for (let i = 0; i < this.n; i++) {
      const x = px[i], y = py[i], z = pz[i];
      const ux = vx[i], uy = vy[i], uz = vz[i];
      const sx = wx[i], sy = wy[i], sz = wz[i], sf = surface[i];
      accel(ux, uy, uz, sx, sy, sz, sf, a, 0);
      const bx = ux + a[0] * hh, by = uy + a[1] * hh, bz = uz + a[2] * hh;
      accel(bx, by, bz, sx, sy, sz, sf, a, 3);
      const cx = ux + a[3] * hh, cy = uy + a[4] * hh, cz = uz + a[5] * hh;
      accel(cx, cy, cz, sx, sy, sz, sf, a, 6);
      const dx = ux + a[6] * h, dy = uy + a[7] * h, dz = uz + a[8] * h;
      accel(dx, dy, dz, sx, sy, sz, sf, a, 9);
      qx[i] = x; qy[i] = y; qz[i] = z;
      const ny = y + (uy + (by + cy) * 2 + dy) * h6, nz = z + (uz + (bz + cz) * 2 + dz) * h6;
      px[i] = x + (ux + (bx + cx) * 2 + dx) * h6; py[i] = ny; pz[i] = nz;
      vx[i] = ux + (a[0] + (a[3] + a[6]) * 2 + a[9]) * h6;
      vy[i] = uy + (a[1] + (a[4] + a[7]) * 2 + a[10]) * h6;
      vz[i] = uz + (a[2] + (a[5] + a[8]) * 2 + a[11]) * h6;
      if (ny <= R && y > R) contact[i] = 1;
      if ((z < 0) !== (nz < 0)) crossed[i] = 1;
    }
  }

  /** Advances by a frame of `dt` s in fixed steps; returns the steps taken. */
  step(dt) {
    this.acc += Math.max(0, dt);
    let n = 0;
    while (this.acc >= this.h) {
      this.acc -= this.h;
      this.tick();
      n++;
    }
    return n;
  }

  /** The interpolated positions and spins, 6 floats a ball, as spinshot's render buffer. */
  renderBuffer() {
    const t = this.acc / this.h;
    const { px, py, pz, qx, qy, qz, wx, wy, wz, render } = this;
    for (let i = 0, o = 0; i < this.n; i++, o += 6) {
      render[o] = qx[i] + (px[i] - qx[i]) * t;
      render[o + 1] = qy[i] + (py[i] - qy[i]) * t;
      render[o + 2] = qz[i] + (pz[i] - qz[i]) * t;
      render[o + 3] = wx[i]; render[o + 4] = wy[i]; render[o + 5] = wz[i];
    }
    return render.subarray(0, this.n * 6);
  }
}

/**
 * The best plain-JS path prediction of one ball to its first contact, RK4 at `h` s: scalar
 * locals and a preallocated output (flat [x, y, z, …]); returns the number of points written.
 */
const scratch = new Float64Array(12);
export function predictPath(p, v, w, out, h = 1 / 30, maxSteps = 900) {
  const a = scratch;
  let x = p[0], y = p[1], z = p[2], ux = v[0], uy = v[1], uz = v[2];
  const [sx, sy, sz] = w;
  const sf = Math.sqrt(sx * sx + sy * sy + sz * sz) * R;
  const hh = 0.5 * h, h6 = h / 6;
  let k = 0;
  out[k++] = x; out[k++] = y; out[k++] = z;
  for (let i = 0; i < maxSteps && y > R; i++) {
    accel(ux, uy, uz, sx, sy, sz, sf, a, 0);
    const bx = ux + a[0] * hh, by = uy + a[1] * hh, bz = uz + a[2] * hh;
    accel(bx, by, bz, sx, sy, sz, sf, a, 3);
    const cx = ux + a[3] * hh, cy = uy + a[4] * hh, cz = uz + a[5] * hh;
    accel(cx, cy, cz, sx, sy, sz, sf, a, 6);
    const dx = ux + a[6] * h, dy = uy + a[7] * h, dz = uz + a[8] * h;
    accel(dx, dy, dz, sx, sy, sz, sf, a, 9);
    x += (ux + (bx + cx) * 2 + dx) * h6;
    y += (uy + (by + cy) * 2 + dy) * h6;
    z += (uz + (bz + cz) * 2 + dz) * h6;
    ux += (a[0] + (a[3] + a[6]) * 2 + a[9]) * h6;
    uy += (a[1] + (a[4] + a[7]) * 2 + a[10]) * h6;
    uz += (a[2] + (a[5] + a[8]) * 2 + a[11]) * h6;
    out[k++] = x; out[k++] = y; out[k++] = z;
  }
  return k / 3;
}
