// Types of the spinshot package. Units are SI: m, s, kg, rad, rad/s, m/s.

/** [x, y, z] in metres (positions), m/s (velocities) or rad/s (spins). y is up. */
export type Vec3 = [number, number, number];
/** A point on the court, [x, z] in metres. */
export type CourtPoint = [number, number];
/** A closed interval [min, max]. */
export type Interval = [number, number];

export type Integrator = "euler" | "midpoint" | "heun" | "rk4";
export type SurfacePreset = "hard" | "clay" | "grass";
export interface CustomSurface {
  /** Normal coefficient of restitution in [0, 1]. */
  restitution: number;
  /** Coulomb friction coefficient in [0, 2]. */
  friction: number;
  /** Tangential restitution of the contact slip in [0, 1] (default 0). */
  tangentialRestitution?: number;
}
export type Surface = SurfacePreset | CustomSurface;
export type RegionName =
  | "near" | "far" | "near-doubles" | "far-doubles"
  | "near-deuce" | "near-ad" | "far-deuce" | "far-ad"
  | "singles" | "doubles";

/** Simulation (and aim) configuration; every field is optional (ITF defaults). */
export interface SimulationConfig {
  ball?: {
    /** m, default 0.0335. */
    radius?: number;
    /** kg, default 0.0577. */
    mass?: number;
    /** Moment of inertia / (m r²), default 0.55. */
    inertiaFactor?: number;
  };
  /** kg/m³, default 1.21. */
  airDensity?: number;
  /** m/s², default 9.81. */
  gravity?: number;
  /** Drag/lift fit, default "cross" (the paper's). */
  aero?: "cross" | "stepanek";
  /** Default "heun" (the paper's). */
  integrator?: Integrator;
  /** Internal step in s, in (0, 0.1]; default 1/120. */
  step?: number;
  /** Longest flight in s, default 30. */
  maxTime?: number;
  /** Default "hard". */
  surface?: Surface;
  /** Default "singles" (with singles sticks). */
  net?: "singles" | "doubles";
  /** Bounces before a ball is removed, default 12. */
  maxBounces?: number;
  /** Vertical rebound speed (m/s) under which a ball is at rest and removed, default 0.3. */
  restSpeed?: number;
  /** Longest frame dt (s) one step simulates, default 0.25. */
  maxFrame?: number;
}

/** A ball's state. */
export interface BallState {
  /** m */
  position: Vec3;
  /** m/s */
  velocity: Vec3;
  /** rad/s */
  spin: Vec3;
}

/** A shot as a player makes it. */
export interface Launch {
  /** Ball centre at contact, m. */
  origin: Vec3;
  /** m/s */
  speed: number;
  /** Above the horizontal, rad. */
  elevation: number;
  /** In the horizontal plane from +z towards +x, rad (default 0). */
  azimuth?: number;
  /** Topspin > 0, backspin < 0, rad/s (default 0). */
  spin?: number;
  /** About +y, rad/s (default 0). */
  sidespin?: number;
}

interface EventBase {
  ball: number;
  /** Simulation time, s. */
  time: number;
  /** m: the ball's centre, or for a bounce the contact point on the court. */
  point: Vec3;
}
export interface NetCrossingEvent extends EventBase {
  type: "netCrossing";
  /** Height of the centre above the net's top, m. */
  clearance: number;
}
export interface NetHitEvent extends EventBase {
  type: "netHit";
}
export interface NetCordEvent extends EventBase {
  type: "netCord";
}
export interface BounceEvent extends EventBase {
  type: "bounce";
  /** 1 for the first contact after launch. */
  bounce: number;
  /** Line call against `region` (touching a line is in). */
  call: "in" | "out";
  region: RegionName;
  /** Where it landed, e.g. "far-deuce", "far-backcourt", "far-alley", "far-outside". */
  area: string;
  first: boolean;
  /** m/s */
  velocityIn: Vec3;
  /** m/s */
  velocityOut: Vec3;
}
export interface OutOfPlayEvent extends EventBase {
  type: "outOfPlay";
  reason: "atRest" | "maxBounces" | "leftPlayArea" | "timeLimit";
}
export type SimEvent = NetCrossingEvent | NetHitEvent | NetCordEvent | BounceEvent | OutOfPlayEvent;

export type AimMethod = "fast" | "nested" | "penalty";

export interface AimRequest {
  /** Ball centre at contact, m. */
  contact: Vec3;
  /** Target on the court across the net, [x, z] m. */
  target: CourtPoint;
  bounds: {
    /** m/s */
    speed: Interval;
    /** rad above the horizontal */
    elevation: Interval;
    /** rad/s, topspin > 0 */
    spin: Interval;
  };
  /** Default "fast". */
  method?: AimMethod;
  /** Required clearance of the ball's centre over the net's top, m (default: the ball's radius). */
  margin?: number;
  /** On target within this distance, m (default 1e-4). */
  tolerance?: number;
  /** Cap on flights integrated (default per method). */
  maxFlights?: number;
  /** The configuration of the simulation that will fly the shot. */
  config?: SimulationConfig;
}

export interface AimResult {
  status: "hit" | "unreachable";
  reason: null | "tooShort" | "tooLong" | "net" | "notFound";
  /** The shot found (for an unreachable target: the closest that clears the net). */
  shot: { speed: number; elevation: number; azimuth: number; spin: number };
  /** Ready for `Simulation.launchShot`. */
  launch: Required<Launch>;
  /** s */
  flightTime: number;
  /** m */
  landing: Vec3;
  /** Distance from the landing point to the target, m. */
  miss: number;
  /** Height of the centre over the net's top where it crosses, m; null if it lands short. */
  netClearance: number | null;
  diagnostics: {
    method: AimMethod;
    flights: number;
    iterations: number;
    termination: "converged" | "infeasible" | "flightBudget" | "iterationLimit";
  };
}

export interface IntegratorComparison {
  /** s */
  step: number;
  /** Reference positions at t = k·step, flat [x, y, z, …], m. */
  reference: number[];
  methods: { integrator: Integrator; points: number[]; maxDeviation: number }[];
}

export type WasmSource = WebAssembly.Module | BufferSource | URL | string | Response | Promise<Response>;

export function init(source?: WasmSource): Promise<WebAssembly.Module>;
export function initSync(source: WebAssembly.Module | BufferSource): WebAssembly.Module;
export function wasmModule(): WebAssembly.Module | null;
export function memory(): WebAssembly.Memory;

export class Simulation {
  constructor(config?: SimulationConfig);
  launch(state: BallState, region?: RegionName): number;
  launchShot(launch: Launch, region?: RegionName): number;
  remove(id: number): boolean;
  clear(): void;
  step(dt: number): number;
  readonly count: number;
  readonly time: number;
  readonly internalStep: number;
  ids(): Uint32Array;
  renderBuffer(): Float32Array;
  events(): SimEvent[];
  state(id: number): BallState | null;
  interpolated(id: number): BallState | null;
  predict(id: number, bounces?: number, horizon?: number): Float32Array;
  nextBounce(id: number, horizon?: number): BounceEvent | null;
  setSurface(surface: Surface): void;
  free(): void;
}

export function aim(request: AimRequest): AimResult;
export function compareIntegrators(launch: Launch, step?: number, config?: SimulationConfig): IntegratorComparison;
export function version(): string;
export function rpmToRadPerS(rpm: number): number;
export function radPerSToRpm(radPerS: number): number;
export function kmhToMPerS(kmh: number): number;
export function mPerSToKmh(mPerS: number): number;
export function degToRad(deg: number): number;
export function radToDeg(rad: number): number;
