// The public shapes of the spinshot package. Units are SI everywhere: m, s, kg, rad, rad/s,
// m/s. Vectors are [x, y, z] (any array-like of three numbers, typed arrays included, is
// accepted as input); court points are [x, z]; y is up; the court lies in the x-z plane,
// centred on the origin, with the net in the plane z = 0.

/** [x, y, z] in metres (positions), m/s (velocities) or rad/s (spins). y is up. */
export type Vec3 = [number, number, number];
/** Any array-like of three numbers accepted as a `Vec3` input (arrays, Float64Array…). */
export type Vec3Like = Vec3 | ArrayLike<number>;
/** A point on the court, [x, z] in metres. */
export type CourtPoint = [number, number];
/** Any array-like of two numbers accepted as a `CourtPoint` input. */
export type CourtPointLike = CourtPoint | ArrayLike<number>;
/** A closed interval [min, max]. */
export type Interval = [number, number];
/** Any array-like of two numbers accepted as an `Interval` input. */
export type IntervalLike = Interval | ArrayLike<number>;

/** The names the core accepts; `names.test` checks them against the wasm module's tables. */
export const INTEGRATORS = ["euler", "midpoint", "heun", "rk4"] as const;
export const AERO_MODELS = ["cross", "stepanek"] as const;
export const SURFACES = ["hard", "clay", "grass"] as const;
export const NETS = ["singles", "doubles"] as const;
export const REGIONS = [
  "near", "far", "near-doubles", "far-doubles",
  "near-deuce", "near-ad", "far-deuce", "far-ad",
  "singles", "doubles",
] as const;
export const AREAS = [
  "near-deuce", "near-ad", "far-deuce", "far-ad",
  "near-backcourt", "far-backcourt", "near-alley", "far-alley",
  "near-outside", "far-outside",
] as const;
export const METHODS = ["fast", "nested", "penalty"] as const;
export const REASONS = ["tooShort", "tooLong", "net", "notFound"] as const;
export const TERMINATIONS = ["converged", "infeasible", "flightBudget", "iterationLimit"] as const;
export const OUT_REASONS = ["atRest", "maxBounces", "leftPlayArea", "timeLimit", "nonFinite"] as const;
export const EVENT_TYPES = ["netCrossing", "netHit", "netCord", "bounce", "outOfPlay"] as const;
export const BALLS = ["type1", "type2", "type3", "high-altitude", "green", "orange", "red"] as const;
export const COURTS = ["full", "orange", "red"] as const;
export const PREFERENCES = ["earliest", "comfortable"] as const;
export const CONTACT_KINDS = ["volley", "halfVolley", "groundstroke"] as const;
export const UNREACHABLE_REASONS = ["tooFar", "tooHigh", "tooLow", "bouncesTwice", "outOfPlay"] as const;

export type Integrator = (typeof INTEGRATORS)[number];
export type AeroModel = (typeof AERO_MODELS)[number];
export type SurfacePreset = (typeof SURFACES)[number];
export type NetName = (typeof NETS)[number];
/** A region a ball must land in, for line calls (service boxes named for the receiver). */
export type RegionName = (typeof REGIONS)[number];
/** Where a ball landed. */
export type AreaName = (typeof AREAS)[number];
export type AimMethod = (typeof METHODS)[number];
export type UnreachableReason = (typeof REASONS)[number];
export type Termination = (typeof TERMINATIONS)[number];
export type OutOfPlayReason = (typeof OUT_REASONS)[number];
/** An ITF ball: the three types and high altitude (full size), and the stage balls. */
export type BallName = (typeof BALLS)[number];
/** A court: the full court or an ITF stage court. */
export type CourtName = (typeof COURTS)[number];

/** How a player meets the ball. */
export type ContactKind = (typeof CONTACT_KINDS)[number];
/** Why a player cannot meet the ball. */
export type InterceptReason = (typeof UNREACHABLE_REASONS)[number];

/** A player, for `Simulation.intercept`. */
export interface Player {
  /** Court position [x, z], m; the player's half is the side of the net it lies on. */
  position: readonly [number, number] | ArrayLike<number>;
  /** Top run speed, m/s, in (0, 15]; default 6. */
  runSpeed?: number;
  /** Reaction time before running, s, in [0, 5]; default 0.25. */
  reaction?: number;
  /** Horizontal reach from the body to the ball's centre, m, in [0, 5]; default 1.2. */
  reach?: number;
  /** Heights of the ball's centre the player can hit, [min, max] m within [0, 5]; default [0.3, 2]. */
  height?: readonly [number, number] | ArrayLike<number>;
}

/** Options of `Simulation.intercept`. */
export interface InterceptOptions {
  /** "earliest" (default) or "comfortable" (height nearest the middle of the window). */
  prefer?: (typeof PREFERENCES)[number];
  /** Whether the ball may be hit before it bounces (default true). */
  volleys?: boolean;
  /** Most bounces before the hit, a whole number in [0, 10] (default 1). */
  maxBounces?: number;
  /** How far ahead to look, s, in (0, 30] (default 5). */
  horizon?: number;
}

/** Where and when a player meets the ball (for "unreachable": the playable moment nearest to reachable, NaN where there is none). */
export interface InterceptResult {
  status: "reachable" | "unreachable";
  /** Why not, for "unreachable"; null otherwise. */
  reason: InterceptReason | null;
  /** Simulation time of the contact, s. */
  time: number;
  /** The ball's centre then, m. */
  point: Vec3;
  /** Its velocity then, m/s. */
  velocity: Vec3;
  kind: ContactKind;
  bouncesBefore: number;
  /** How far the player runs, m (distance to the ball less the reach). */
  runDistance: number;
  /** Time to spare, s. */
  slack: number;
}

/** A ball's constants; each optional over the Type 2 ball's. */
export interface CustomBall {
  /** m, default 0.0335. */
  radius?: number;
  /** kg, default 0.0577. */
  mass?: number;
  /** Moment of inertia / (m r²), default 0.55. */
  inertiaFactor?: number;
  /** Normal restitution as a fraction of the Type 2 ball's, in [0, 1.5]; default 1. */
  restitutionScale?: number;
  /** Fractional fall of the normal restitution per m/s of normal impact speed above 7.06 m/s, in [0, 0.05]; default 0.01. */
  restitutionSlope?: number;
}

export interface CustomSurface {
  /** Normal coefficient of restitution in [0, 1] of the Type 2 ball at a 7.06 m/s normal impact (the ITF drop test's); it falls with impact speed as the ball's `restitutionSlope` says. */
  restitution: number;
  /** Coulomb friction coefficient in [0, 2]. */
  friction: number;
  /** Tangential restitution of the contact slip in [0, 1] (default 0). */
  tangentialRestitution?: number;
  /** Rolling resistance coefficient in [0, 1]: a rolling ball decelerates at this × g (default 0.025, as `hard`). */
  rollingResistance?: number;
}
export type Surface = SurfacePreset | CustomSurface;

/** Simulation (and aim) configuration; every field is optional (ITF defaults). */
export interface SimulationConfig {
  /** An ITF ball by name, or custom constants; default "type2". */
  ball?: BallName | CustomBall;
  /** Default "full"; a stage court brings its own net (then `net` is unused). */
  court?: CourtName;
  /** kg/m³, default 1.21; overrides `air`. */
  airDensity?: number;
  /**
   * The conditions of play, from which the air density follows (ISA pressure at the
   * altitude unless `pressure` is given; moist air by Buck's vapour pressure). Each field
   * optional: sea level, 15 °C, 0 %.
   */
  air?: {
    /** m above sea level, in [−500, 9000]. */
    altitude?: number;
    /** °C, in [−40, 60]. */
    temperature?: number;
    /** Relative humidity, %, in [0, 100]. */
    humidity?: number;
    /** Station pressure, Pa, in [30 000, 120 000]. */
    pressure?: number;
  };
  /** A constant wind, m/s (each component within ±50); default none. */
  wind?: Vec3Like;
  /** m/s², default 9.81. */
  gravity?: number;
  /** Drag/lift fit, default "cross" (the paper's). */
  aero?: AeroModel;
  /** Default "rk4" (classic fourth order; the paper uses "heun"). */
  integrator?: Integrator;
  /** Internal step in s, in (0, 0.1]; default 1/30. */
  step?: number;
  /** Longest flight in s, in (0, 600]; default 30. */
  maxTime?: number;
  /** Default "hard". */
  surface?: Surface;
  /** Default "singles" (with singles sticks). */
  net?: NetName;
  /** Bounces before a ball is removed, a whole number in [0, 1000]; default 12. */
  maxBounces?: number;
  /** Vertical rebound speed (m/s) under which a ball stops bouncing and rolls to rest, default 0.3. */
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

/** A ball's state as an input: any array-likes of three numbers. */
export interface BallStateInput {
  /** m */
  position: Vec3Like;
  /** m/s */
  velocity: Vec3Like;
  /** rad/s */
  spin: Vec3Like;
}

/** A shot as a player makes it. */
export interface Launch {
  /** Ball centre at contact, m. */
  origin: Vec3Like;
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

/** A launch as the package returns it (every field present). */
export interface LaunchRecord {
  /** Ball centre at contact, m. */
  origin: Vec3;
  /** m/s */
  speed: number;
  /** rad */
  elevation: number;
  /** rad */
  azimuth: number;
  /** rad/s */
  spin: number;
  /** rad/s */
  sidespin: number;
}

interface EventBase {
  /** The ball's id. */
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
  /** Whether it goes on towards the other side; false: it comes back. */
  over: boolean;
  /** m/s, just before the cord. */
  velocityIn: Vec3;
  /** m/s, just after. */
  velocityOut: Vec3;
}
export interface BounceEvent extends EventBase {
  type: "bounce";
  /** 1 for the first contact after launch. */
  bounce: number;
  /** Line call against `region` (touching a line is in). */
  call: "in" | "out";
  region: RegionName;
  /** Where it landed. */
  area: AreaName;
  first: boolean;
  /** m/s */
  velocityIn: Vec3;
  /** m/s */
  velocityOut: Vec3;
}
export interface OutOfPlayEvent extends EventBase {
  type: "outOfPlay";
  reason: OutOfPlayReason;
}
/** Everything a step reports, discriminated by `type`. */
export type SimEvent = NetCrossingEvent | NetHitEvent | NetCordEvent | BounceEvent | OutOfPlayEvent;

export interface AimRequest {
  /** Ball centre at contact, m. */
  contact: Vec3Like;
  /**
   * Target on the court across the net: a point [x, z] m, or an area — the fastest shot
   * landing anywhere in it: `{point, radius}` (a disk), `{region, lineMargin?}` (a named
   * region, at least `lineMargin` m inside its lines) or `{rect: [x0, x1, z0, z1], lineMargin?}`.
   */
  target: CourtPointLike | TargetArea;
  bounds: {
    /** m/s, within [0, 120]. */
    speed: IntervalLike;
    /** rad above the horizontal, within (−π/2, π/2). */
    elevation: IntervalLike;
    /** rad/s, topspin > 0, within [−1500, 1500]. */
    spin: IntervalLike;
    /**
     * Sidespin about the vertical, rad/s (> 0 curves the ball to the hitter's left), within
     * [−1500, 1500]; default [0, 0] (none). With sidespin allowed, or a wind across the shot,
     * the azimuth is solved so the curving ball lands on the target.
     */
    sidespin?: IntervalLike;
  };
  /** Default "fast". */
  method?: AimMethod;
  /** Required clearance of the ball's centre over the net's top, m (default: the ball's radius). */
  margin?: number;
  /** On target within this distance, m (default 1e-4). */
  tolerance?: number;
  /** Cap on flights integrated (default per method: 600, 20 000, 30 000). */
  maxFlights?: number;
  /** The configuration of the simulation that will fly the shot. */
  config?: SimulationConfig;
  /** The player's imperfection: with it the result carries `pIn`. */
  skill?: Skill;
  /**
   * For an unreachable target, search for the closest net-clearing shot beyond the
   * diagnosis's grid (default true; `planShot` turns it off: it only ranks targets). Off, a
   * shot without sidespin or cross wind skips the grid too: the reason comes from the
   * solver's own flights, the shot is the nearest net-clearing one it flew. Off, an
   * unreachable result carries no `pIn`.
   */
  closest?: boolean;
  /** Where the shot must land for `pIn` (default: the singles half across the net). */
  region?: RegionName;
  /**
   * Up to 4 court points the ball must pass above (a player at the net): its centre passes
   * at least `height` + `margin` above each where its path crosses the vertical plane through
   * the point square to the line from the contact to the target (m). The net stays implicit.
   */
  over?: readonly Obstacle[];
}

/** An area target (see `AimRequest.target`), m. */
export type TargetArea =
  | { point: CourtPointLike; radius: number }
  | { region: RegionName; lineMargin?: number }
  | { rect: readonly [number, number, number, number] | ArrayLike<number>; lineMargin?: number };

/** A court point the ball must pass above. */
export interface Obstacle {
  /** [x, z], m. */
  point: CourtPointLike;
  /** m, in [0, 10]. */
  height: number;
}

/**
 * Standard deviations of the executed launch around the aimed one, each default 0: speed m/s,
 * elevation and azimuth rad, topspin and sidespin rad/s (at most 20, 0.5, 0.5, 500, 500).
 */
export interface Skill {
  speed?: number;
  elevation?: number;
  azimuth?: number;
  spin?: number;
  sidespin?: number;
}

export interface AimResult {
  status: "hit" | "unreachable";
  reason: UnreachableReason | null;
  /**
   * The shot found (for an unreachable target: the closest that clears the net), ready for
   * `Simulation.launchShot`.
   */
  launch: LaunchRecord;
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
    /** Flights integrated (at most `maxFlights`). */
    flights: number;
    /** Force evaluations they took (at most 1 500 000 per call). */
    evaluations: number;
    iterations: number;
    termination: Termination;
  };
  /**
   * With `skill`: the probability that the shot, executed with that skill, lands in `region`
   * (touching a line counts) and clears the net; null without, and for an unreachable target
   * aimed with `closest: false` (as `planShot` aims: its shot is no shot a player would choose).
   */
  pIn: number | null;
  /** With `over`: how far the centre passes above the lowest-cleared obstacle's height, m; null without. */
  overClearance: number | null;
}

export interface IntegratorComparison {
  /** s */
  step: number;
  /** Reference positions at t = k·step, flat [x, y, z, …], m. */
  reference: number[];
  methods: { integrator: Integrator; points: number[]; maxDeviation: number }[];
}

/** The court's dimensions (ITF), m. */
export interface Court {
  /** Net to baseline, m (full court 23.77 / 2). */
  halfLength: number;
  /** Centre line to singles sideline, m (full court 8.23 / 2). */
  singlesHalfWidth: number;
  /** Centre line to doubles sideline, m (full court 10.97 / 2; a stage court's singles). */
  doublesHalfWidth: number;
  /** Net to service line, m (the red court's boxes run to the baseline). */
  serviceLine: number;
  /** Centre line to each net post, m (0.914 outside the doubles sideline). */
  netPostX: number;
  /** Height of the net at the centre, m. */
  netCentreHeight: number;
  /** Height of the net at the posts (or singles sticks), m. */
  netPostHeight: number;
}

export type WasmSource = WebAssembly.Module | BufferSource | URL | string | Response | Promise<Response>;
