//! The aim problem, apart from any solver: the paper's implicit functions `x̄`, `ȳ_net`, `τ̄`
//! of the launch `(v, α, ω)`, with a hard cap on how many flights may be integrated.

use crate::court::Net;
use crate::flight::{BallState, Flight, Gate, Launch, NetPass};
use glam::DVec3;

/// A closed interval `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Lower end.
    pub min: f64,
    /// Upper end.
    pub max: f64,
}

impl Range {
    /// `[min, max]`.
    pub const fn new(min: f64, max: f64) -> Range {
        Range { min, max }
    }

    /// `max − min`.
    pub fn width(&self) -> f64 {
        self.max - self.min
    }

    /// `x` clamped into the range.
    pub fn clamp(&self, x: f64) -> f64 {
        x.max(self.min).min(self.max)
    }

    /// Whether `x` lies in the range widened by a thousandth of its width on each side.
    pub fn contains_slack(&self, x: f64) -> bool {
        let slack = 1e-3 * self.width();
        x >= self.min - slack && x <= self.max + slack
    }

    /// The point a fraction `u` ∈ [0, 1] of the way from `min` to `max`.
    pub fn at(&self, u: f64) -> f64 {
        self.min + (self.max - self.min) * u
    }
}

/// One evaluated launch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Eval {
    /// Launch `(v m/s, α rad, ω rad/s)`.
    pub z: [f64; 3],
    /// Signed landing distance along the shot's heading from the contact point, m (`x̄`).
    pub distance: f64,
    /// Flight time to the landing, s (`τ̄`).
    pub time: f64,
    /// How far the ball clears the cord beyond the margin, m: the nearest approach of the
    /// centre's path (its tangent at the net plane) to the cord's axis, less the margin and
    /// the cord's radius, less 1 mm to spare. For a level crossing this is
    /// `ȳ_net − (h_net + margin) − 0.001`; a path
    /// at `α` from level passes `(ȳ_net − h_net + c)·cos α` from the axis (`c` =
    /// [`crate::court::Net::CORD_RADIUS`]). `None` when the ball lands before the plane.
    pub clearance: Option<f64>,
    /// Height of the centre above the net's top where it crosses the plane, m (`None`: it
    /// lands before the plane).
    pub net_height: Option<f64>,
    /// The lowest pass over the request's obstacles beyond their required height, m (`None`:
    /// no obstacle passed). [`Eval::clearance`] is at most this.
    pub over: Option<f64>,
    /// Landing point on the court, m.
    pub landing: DVec3,
}

/// Where a flight lands and how it clears, as the odds read it: landing `x` and `z` (m) and
/// [`Eval::clearance`] (m; `None` when it lands before the net).
pub(crate) type Outcome = [Option<f64>; 3];

impl Eval {
    /// Landing minus target distance, m (`> 0`: long).
    pub fn miss(&self, target: f64) -> f64 {
        self.distance - target
    }

    /// Whether the ball crosses the net plane with the required clearance.
    pub fn clears(&self) -> bool {
        matches!(self.clearance, Some(c) if c >= 0.0)
    }
}

/// Heights and distances of the shot's vertical plane, m, measured from the contact point
/// along the heading and from the height of the ball's centre at landing (one radius).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Height of the contact point.
    pub height: f64,
    /// Horizontal distance to the net plane.
    pub net_distance: f64,
    /// Height the centre must clear at the net (net top plus margin).
    pub net_height: f64,
    /// Gravitational acceleration, m/s².
    pub gravity: f64,
}

/// The flight budget ran out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutOfBudget;

/// What a solver needs to know of an aim problem: its bounds, its target and its flights.
/// Implemented by the real problem ([`FlightProblem`]) and, in tests, by problems with known
/// answers. The budget is not the problem's business: solvers see it through [`Budgeted`].
pub trait ShotProblem {
    /// Bounds on speed (m/s), elevation (rad) and spin (rad/s).
    fn bounds(&self) -> [Range; 3];
    /// Horizontal distance from the contact point to the target, m (`X_target`).
    fn target(&self) -> f64;
    /// Flies `(v, α, ω)`; `None`: it never lands within the flight limits.
    fn fly(&self, z: [f64; 3]) -> Option<Eval>;
    /// Flies `(v, α, ω)` with a cheaper model of the same physics, close to
    /// [`ShotProblem::fly`] (millimetres), for searching. Defaults to [`ShotProblem::fly`].
    fn fly_coarse(&self, z: [f64; 3]) -> Option<Eval> {
        self.fly(z)
    }
    /// [`ShotProblem::fly_coarse`] of four shots: the same four results, flown together where
    /// the problem can (four at a time cost about half of four one after another).
    fn fly_coarse_quad(&self, zs: [[f64; 3]; 4]) -> [Option<Eval>; 4] {
        zs.map(|z| self.fly_coarse(z))
    }
    /// The shot's plane and gravity: solvers use them for first guesses.
    fn geometry(&self) -> Geometry;
    /// Force evaluations one flight cost (`coarse`: by [`ShotProblem::fly_coarse`]), given
    /// its outcome; counted against [`Budgeted`]'s evaluation cap. Default 1.
    fn cost(&self, _outcome: Option<&Eval>, _coarse: bool) -> u64 {
        1
    }
}

/// A problem with hard caps on the flights flown through it and on their force evaluations
/// (as argmin's `Problem` counts calls): every solver evaluates through this, so no solver
/// can exceed either cap.
#[derive(Clone, Debug)]
pub struct Budgeted<P> {
    problem: P,
    flights: u32,
    cap: u32,
    evaluations: u64,
    max_evaluations: u64,
    /// What the flights so far showed (exact and coarse alike).
    seen: super::diagnose::Seen,
}

impl<P: ShotProblem> Budgeted<P> {
    /// `problem` with room for `cap` flights (and no cap on their force evaluations).
    pub fn new(problem: P, cap: u32) -> Budgeted<P> {
        Budgeted {
            problem,
            flights: 0,
            cap,
            evaluations: 0,
            max_evaluations: u64::MAX,
            seen: super::diagnose::Seen::default(),
        }
    }

    /// The net-clearing flight (exact or on the search model) whose landing distance came
    /// nearest the target's of all flown so far: for an unreachable target, where the closest
    /// shot's search starts (a failed solve has flown hundreds of flights near it).
    pub fn nearest(&self) -> Option<Eval> {
        self.seen.nearest_clear
    }

    /// Records that the solver found the net in the way of every spin it tried: shots reach
    /// the target, none of them clears ([`Reason::Net`](super::Reason::Net)).
    pub fn prove_net_blocks(&mut self) {
        self.seen.net_proven = true;
    }

    /// What the flights so far showed: the diagnosis of an unreachable target from them.
    pub(crate) fn seen(&self) -> &super::diagnose::Seen {
        &self.seen
    }

    /// Caps the force evaluations at `max` (never below those already spent); the flight
    /// that crosses the cap is the last one.
    pub fn set_max_evaluations(&mut self, max: u64) {
        self.max_evaluations = max.max(self.evaluations);
    }

    /// Force evaluations spent so far.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// The problem.
    pub fn problem(&self) -> &P {
        &self.problem
    }

    /// Flights flown so far (exact and coarse alike).
    pub fn flights(&self) -> u32 {
        self.flights
    }

    /// The cap on flights.
    pub fn cap(&self) -> u32 {
        self.cap
    }

    /// Sets the cap to `cap` (never below the flights already flown).
    pub fn set_cap(&mut self, cap: u32) {
        self.cap = cap.max(self.flights);
    }

    /// [`ShotProblem::bounds`].
    pub fn bounds(&self) -> [Range; 3] {
        self.problem.bounds()
    }

    /// [`ShotProblem::target`].
    pub fn target(&self) -> f64 {
        self.problem.target()
    }

    /// [`ShotProblem::geometry`].
    pub fn geometry(&self) -> Geometry {
        self.problem.geometry()
    }

    /// [`ShotProblem::fly`], counted; [`OutOfBudget`] once a cap is reached.
    pub fn evaluate(&mut self, z: [f64; 3]) -> Result<Option<Eval>, OutOfBudget> {
        self.counted(z, false)
    }

    /// [`ShotProblem::fly_coarse`], counted against the same caps.
    pub fn evaluate_coarse(&mut self, z: [f64; 3]) -> Result<Option<Eval>, OutOfBudget> {
        self.counted(z, true)
    }

    /// The first `n` (at most 4) of `zs` by [`ShotProblem::fly_coarse_quad`], counted as `n`
    /// flights. Without room for `n` flights, or for `n` that run to the step limit within the
    /// evaluation cap, they are flown one at a time instead (so the caps hold exactly as for
    /// [`Budgeted::evaluate_coarse`]).
    pub fn evaluate_coarse_quad(
        &mut self,
        zs: [[f64; 3]; 4],
        n: usize,
    ) -> Result<[Option<Eval>; 4], OutOfBudget> {
        let n = n.min(4);
        let mut out = [None; 4];
        let longest = self.problem.cost(None, true).saturating_mul(n as u64);
        if self.flights as usize + n > self.cap as usize
            || self.evaluations.saturating_add(longest) > self.max_evaluations
        {
            for k in 0..n {
                out[k] = self.evaluate_coarse(zs[k])?;
            }
            return Ok(out);
        }
        let flown = self.problem.fly_coarse_quad(zs);
        for k in 0..n {
            self.flights += 1;
            self.record(flown[k], true);
            out[k] = flown[k];
        }
        Ok(out)
    }

    fn counted(&mut self, z: [f64; 3], coarse: bool) -> Result<Option<Eval>, OutOfBudget> {
        if self.flights >= self.cap || self.evaluations >= self.max_evaluations {
            return Err(OutOfBudget);
        }
        self.flights += 1;
        let e = if coarse {
            self.problem.fly_coarse(z)
        } else {
            self.problem.fly(z)
        };
        self.record(e, coarse);
        Ok(e)
    }

    /// Counts flight outcome `e` (its force evaluations; what it shows of the target).
    fn record(&mut self, e: Option<Eval>, coarse: bool) {
        self.evaluations = self
            .evaluations
            .saturating_add(self.problem.cost(e.as_ref(), coarse));
        if let Some(e) = e {
            self.seen.note(&e, self.problem.target());
        }
    }
}

/// The points of a `n[0] × n[1] × n[2]` grid over `ranges`, the last index fastest; an axis
/// with one point takes its range's minimum.
pub(crate) fn grid(ranges: [Range; 3], n: [usize; 3]) -> impl Iterator<Item = [f64; 3]> {
    let at = move |axis: usize, i: usize| {
        if n[axis] <= 1 {
            ranges[axis].min
        } else {
            ranges[axis].at(i as f64 / (n[axis] - 1) as f64)
        }
    };
    (0..n[0] * n[1] * n[2]).map(move |m| {
        let (i, j, k) = (m / (n[1] * n[2]), (m / n[2]) % n[1], m % n[2]);
        [at(0, i), at(1, j), at(2, k)]
    })
}

/// The real problem: flights with the simulation's own integrator and step, launched along
/// a heading (the vertical plane through the contact point and the target, or a heading
/// turned off it when the shot curves) with a fixed sidespin.
#[derive(Clone, Debug)]
pub struct FlightProblem {
    flight: Flight,
    coarse: Flight,
    origin: DVec3,
    azimuth: f64,
    heading: DVec3,
    sidespin: f64,
    /// The flight stays in its vertical plane: distances along the heading, the net's height
    /// where that plane crosses it. Otherwise the flight curves: horizontal distances from the
    /// contact (signed by the heading) and the net's height where each flight crosses it.
    planar: bool,
    net: Net,
    margin: f64,
    target: f64,
    bounds: [Range; 3],
    /// Required centre height at the net plane: net top there plus the margin, m.
    net_required: f64,
    net_top: f64,
    /// Vertical planes the ball must pass above, with the centre height required there (m).
    gates: [Option<(Gate, f64)>; MAX_OBSTACLES],
}

/// Most obstacles one aim takes.
pub const MAX_OBSTACLES: usize = 4;

/// A point of the court the ball must pass above (a player at the net, say).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Obstacle {
    /// The court point `(x, z)`, m.
    pub point: (f64, f64),
    /// The height the whole ball must pass above, m: its centre passes at least this plus
    /// the request's margin above it, where its path crosses the vertical plane through the
    /// point square to the line from the contact to the target.
    pub height: f64,
}

impl FlightProblem {
    /// The problem for a validated request (see [`super::AimRequest::validate`]).
    pub(crate) fn new(
        flight: Flight,
        origin: DVec3,
        target_xz: (f64, f64),
        bounds: [Range; 3],
        net: &Net,
        margin: f64,
    ) -> FlightProblem {
        let dx = target_xz.0 - origin.x;
        let dz = target_xz.1 - origin.z;
        let azimuth = crate::math::atan2(dx, dz);
        Self::with_heading(
            flight, origin, target_xz, bounds, net, margin, azimuth, 0.0, true,
        )
    }

    /// The problem of a shot launched at `azimuth` (rad) with `sidespin` (rad/s), which may
    /// curve off its vertical plane (sidespin, a cross wind): [`FlightProblem::new`]'s with
    /// the landing measured as its horizontal distance from the contact point.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn curved(
        flight: Flight,
        origin: DVec3,
        target_xz: (f64, f64),
        bounds: [Range; 3],
        net: &Net,
        margin: f64,
        azimuth: f64,
        sidespin: f64,
    ) -> FlightProblem {
        Self::with_heading(
            flight, origin, target_xz, bounds, net, margin, azimuth, sidespin, false,
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn with_heading(
        flight: Flight,
        origin: DVec3,
        target_xz: (f64, f64),
        bounds: [Range; 3],
        net: &Net,
        margin: f64,
        azimuth: f64,
        sidespin: f64,
        planar: bool,
    ) -> FlightProblem {
        let dx = target_xz.0 - origin.x;
        let dz = target_xz.1 - origin.z;
        let target = crate::math::sqrt(dx * dx + dz * dz);
        let launch = Launch {
            origin,
            speed: 0.0,
            elevation: 0.0,
            azimuth,
            spin: 0.0,
            sidespin,
        };
        let heading = launch.heading();
        // The heading's plane crosses z = 0 at x = origin.x + h.x·(−origin.z / h.z) (for the
        // target's plane: origin.x + dx·(−origin.z / dz)).
        let net_x = if planar {
            origin.x + dx * (-origin.z / dz)
        } else {
            origin.x + heading.x * (-origin.z / heading.z)
        };
        let top = net.height_at(net_x);
        let net_required = if top > 0.0 { top + margin } else { 0.0 };
        let coarse = coarse_flight(&flight);
        FlightProblem {
            flight,
            coarse,
            origin,
            azimuth,
            heading,
            sidespin,
            planar,
            net: *net,
            margin,
            target,
            bounds,
            net_required,
            net_top: top,
            gates: [None; MAX_OBSTACLES],
        }
    }

    /// The problem with `obstacles` to pass above (their gates square to the line from the
    /// contact to `target_xz`), each by `height + margin` for the centre.
    pub(crate) fn with_obstacles(
        mut self,
        obstacles: &[Option<Obstacle>; MAX_OBSTACLES],
        target_xz: (f64, f64),
    ) -> FlightProblem {
        let (dx, dz) = (target_xz.0 - self.origin.x, target_xz.1 - self.origin.z);
        let len = crate::math::sqrt(dx * dx + dz * dz);
        let dir = DVec3::new(dx / len, 0.0, dz / len);
        for (gate, o) in self.gates.iter_mut().zip(obstacles) {
            *gate = o.map(|o| {
                let level = dir.x * o.point.0 + dir.z * o.point.1;
                (Gate { dir, level }, o.height + self.margin)
            });
        }
        self
    }

    /// The same problem with the target `distance` (m) from the contact along its heading.
    pub(crate) fn with_target(&self, distance: f64) -> FlightProblem {
        let mut p = self.clone();
        p.target = distance;
        p
    }

    /// Whether the flights stay in the heading's vertical plane (see the field).
    pub(crate) fn is_planar(&self) -> bool {
        self.planar
    }

    /// The gates of [`FlightProblem::with_obstacles`].
    pub(crate) fn gates(&self) -> [Option<(Gate, f64)>; MAX_OBSTACLES] {
        self.gates
    }

    /// The problem with these gates.
    pub(crate) fn with_gates(
        mut self,
        gates: [Option<(Gate, f64)>; MAX_OBSTACLES],
    ) -> FlightProblem {
        self.gates = gates;
        self
    }

    /// The exact flight (the simulation's integrator and step).
    pub fn flight(&self) -> &Flight {
        &self.flight
    }

    /// Sidespin of every launch, rad/s.
    pub fn sidespin(&self) -> f64 {
        self.sidespin
    }

    /// Heading of the shot, rad from `+z` towards `+x`.
    pub fn azimuth(&self) -> f64 {
        self.azimuth
    }

    /// Required centre height at the net plane (net top + margin), m.
    pub fn net_required(&self) -> f64 {
        self.net_required
    }

    /// Height of the net's top where the shot crosses it, m (0 outside the posts).
    pub fn net_top(&self) -> f64 {
        self.net_top
    }

    /// The launch for `(v, α, ω)`.
    pub fn launch(&self, z: [f64; 3]) -> Launch {
        Launch {
            origin: self.origin,
            speed: z[0],
            elevation: z[1],
            azimuth: self.azimuth,
            spin: z[2],
            sidespin: self.sidespin,
        }
    }
}

impl ShotProblem for FlightProblem {
    fn bounds(&self) -> [Range; 3] {
        self.bounds
    }

    fn target(&self) -> f64 {
        self.target
    }

    fn fly(&self, z: [f64; 3]) -> Option<Eval> {
        self.fly_with(&self.flight, z)
    }

    fn fly_coarse(&self, z: [f64; 3]) -> Option<Eval> {
        self.fly_with(&self.coarse, z)
    }

    fn fly_coarse_quad(&self, zs: [[f64; 3]; 4]) -> [Option<Eval>; 4] {
        let r = self.coarse.radius();
        self.fly_quad(&self.coarse, zs.map(|z| self.start(z, r)), zs, self.planar)
    }

    fn cost(&self, outcome: Option<&Eval>, coarse: bool) -> u64 {
        let flight = if coarse { &self.coarse } else { &self.flight };
        // A landing took its flight time in steps (and one more for the contact); a shot
        // that never lands ran to the flight's step limit.
        let steps = match outcome {
            Some(e) => crate::math::ceil(e.time / flight.step()) as u64 + 1,
            None => flight.step_limit() as u64,
        };
        steps * flight.config().integrator.stages() as u64
    }

    fn geometry(&self) -> Geometry {
        let r = self.flight.radius();
        Geometry {
            height: self.origin.y - r,
            net_distance: -self.origin.z / self.heading.z,
            net_height: self.net_required - r,
            gravity: self.flight.config().physics.gravity,
        }
    }
}

/// Step of the coarse search model: classic RK4 at 1/5 s, a sixth of the force evaluations
/// of the default RK4 at 1/30 s (20 against 120 per simulated second), longer than a
/// configuration may step (it is never simulated, only searched on). Its landings differ
/// from the default's by at most 2.0 cm and 0.66 ms over a grid of 240 shots up to 60 m/s,
/// 600 rad/s and 40° (the test below; 1.0 mm at 1/10 s, the step before, 5.3 cm at 1/4 s):
/// close enough to search on, and the polish on the exact flight removes it. 1/10 s cost
/// the aim a third more; 1/4 s saved another 9 % in the benchmark for 2.7 times the error.
const COARSE_STEP: f64 = 1.0 / 5.0;

/// Longest time, s, from a net pass to the turned path's crossing that
/// [`FlightProblem::turned_clearance`] follows by a Taylor expansion. Its error there is of
/// the order of the acceleration's change over that time (a few m/s³) times `τ³/6`: a
/// fraction of a millimetre at 0.05 s, where a 25 m/s shot's crossing moves by 1.2 m.
pub(crate) const MAX_TURN_TIME: f64 = 0.05;

/// The search model for `exact`: RK4 at [`COARSE_STEP`], unless `exact` is cheaper.
fn coarse_flight(exact: &Flight) -> Flight {
    use crate::flight::Integrator;
    let cfg = *exact.config();
    if cfg.integrator.stages() as f64 / cfg.step <= Integrator::Rk4.stages() as f64 / COARSE_STEP {
        return *exact;
    }
    exact.restepped(Integrator::Rk4, COARSE_STEP)
}

impl FlightProblem {
    /// The net's top and the required centre height where crossing `n` passes the net.
    fn net_at(&self, n: &NetPass, planar: bool) -> (f64, f64) {
        if planar {
            return (self.net_top, self.net_required);
        }
        let top = self.net.height_at(n.point.x);
        (top, if top > 0.0 { top + self.margin } else { 0.0 })
    }

    /// [`Eval::clearance`] of a net-plane crossing.
    fn cord_clearance(&self, n: &NetPass, planar: bool) -> f64 {
        let (net_top, net_required) = self.net_at(n, planar);
        if net_top <= 0.0 {
            return n.point.y - net_required;
        }
        let c = crate::court::Net::CORD_RADIUS;
        let above_axis = n.point.y - (net_top - c);
        let (vy, vz) = (n.velocity.y, n.velocity.z);
        let speed = crate::math::sqrt(vy * vy + vz * vz);
        let cos = if speed > 0.0 {
            crate::math::abs(vz) / speed
        } else {
            1.0
        };
        // A millimetre to spare: the path curves (gravity) across the few centimetres where
        // it passes the cord, so its tangent's nearest approach is not quite the path's.
        above_axis * cos - (net_required - net_top + c) - 1e-3
    }

    fn fly_with(&self, flight: &Flight, z: [f64; 3]) -> Option<Eval> {
        let start = self.start(z, flight.radius())?;
        self.fly_from(flight, &start, z, self.planar)
    }

    /// The initial state of shot `z`: bit for bit [`Launch::state`] of
    /// [`FlightProblem::launch`]`(z)`, with the heading computed once per problem and a
    /// valid shot checked by plain comparisons (the contact point and the sidespin were
    /// checked with the request; anything else goes through [`Launch::state`]'s checks).
    #[inline]
    fn start(&self, z: [f64; 3], radius: f64) -> Option<BallState> {
        let tau = 2.0 * core::f64::consts::PI;
        let [v, a, w] = z;
        let plain = (0.0..f64::INFINITY).contains(&v)
            && (-tau..=tau).contains(&a)
            && (-tau..=tau).contains(&self.azimuth)
            && w.is_finite()
            && self.sidespin.is_finite()
            && self.origin.is_finite()
            && self.origin.y > radius;
        if !plain {
            return self.launch(z).state(radius).ok();
        }
        // Launch::state's arithmetic, with its heading.
        let d = self.heading;
        let (se, ce) = crate::math::sin_cos(a);
        let vel = DVec3::new(d.x * ce, se, d.z * ce) * v;
        let axis = DVec3::new(d.z, 0.0, -d.x);
        Some(BallState {
            pos: self.origin,
            vel,
            spin: axis * w + DVec3::Y * self.sidespin,
        })
    }

    /// The [`Outcome`]s of four starts flown together on `flight` ([`Flight::fly_to_ground_quad`];
    /// from the contact point, on any heading and with any spin, their clearances taken where
    /// they cross the net; `None` for one that never lands), and the first one's net pass.
    pub(crate) fn outcomes_quad(
        &self,
        flight: &Flight,
        starts: [&BallState; 4],
    ) -> ([Option<Outcome>; 4], Option<NetPass>) {
        let (gates, n) = self.gate_planes();
        let mut heights = [[None; MAX_OBSTACLES]; 4];
        let [h0, h1, h2, h3] = &mut heights;
        let flown = flight.fly_to_ground_quad(
            starts,
            &gates[..n],
            [&mut h0[..n], &mut h1[..n], &mut h2[..n], &mut h3[..n]],
        );
        let mut out = [None; 4];
        for k in 0..4 {
            if let Ok(Some(l)) = &flown[k] {
                out[k] = Some(self.outcome_of(l, &heights[k]));
            }
        }
        let pass = match &flown[0] {
            Ok(Some(l)) => l.net,
            _ => None,
        };
        (out, pass)
    }

    /// The [`Outcome`] of landing `l`, its obstacle heights `heights`.
    fn outcome_of(&self, l: &crate::flight::Landing, heights: &[Option<f64>]) -> Outcome {
        let over = self.over(heights);
        [
            Some(l.point.x),
            Some(l.point.z),
            self.clearance(l.net.as_ref(), over, false),
        ]
    }

    /// The search model (see [`ShotProblem::fly_coarse`]).
    pub(crate) fn search_model(&self) -> &Flight {
        &self.coarse
    }

    /// The flight of shot `z` from `start`, evaluated.
    #[inline(never)]
    fn fly_from(
        &self,
        flight: &Flight,
        start: &BallState,
        z: [f64; 3],
        planar: bool,
    ) -> Option<Eval> {
        let (gates, n) = self.gate_planes();
        let mut heights = [None; MAX_OBSTACLES];
        let l = if n == 0 {
            flight.fly_to_ground(start).ok()??
        } else {
            flight
                .fly_to_ground_through(start, &gates[..n], &mut heights[..n])
                .ok()??
        };
        Some(self.eval_of(&l, heights, z, planar))
    }

    /// Four shots `zs` from their initial states `starts` (`None`: it cannot start) flown
    /// together, each as [`FlightProblem::fly_from`] flies it.
    #[inline(never)]
    fn fly_quad(
        &self,
        flight: &Flight,
        starts: [Option<BallState>; 4],
        zs: [[f64; 3]; 4],
        planar: bool,
    ) -> [Option<Eval>; 4] {
        // A shot that cannot start (it never does from an aim's own shot) flies as the first
        // one and is dropped.
        let Some(first) = starts.iter().flatten().next().copied() else {
            return [None; 4];
        };
        let s = starts.map(|b| b.unwrap_or(first));
        let (gates, n) = self.gate_planes();
        let mut heights = [[None; MAX_OBSTACLES]; 4];
        let [h0, h1, h2, h3] = &mut heights;
        let flown = flight.fly_to_ground_quad(
            [&s[0], &s[1], &s[2], &s[3]],
            &gates[..n],
            [&mut h0[..n], &mut h1[..n], &mut h2[..n], &mut h3[..n]],
        );
        let mut out = [None; 4];
        for k in 0..4 {
            if let (Some(_), Ok(Some(landing))) = (starts[k], &flown[k]) {
                out[k] = Some(self.eval_of(landing, heights[k], zs[k], planar));
            }
        }
        out
    }

    /// [`Eval::clearance`] (obstacles aside) of the flight with net pass `pass` and spin
    /// `spin` (rad/s, constant in flight) turned by `turn` (rad) about the vertical through
    /// the contact point: the flight of the same launch at an azimuth `turn` greater, exactly
    /// so in still air (the forces are symmetric about the vertical). The turned path is
    /// followed from the turned pass to its own crossing of the plane by its second-order
    /// Taylor expansion, its acceleration from `flight`'s forces. `None` if that crossing is
    /// more than [`MAX_TURN_TIME`] from the pass (the expansion's reach).
    pub(crate) fn turned_clearance(
        &self,
        flight: &Flight,
        pass: &NetPass,
        spin: DVec3,
        turn: f64,
    ) -> Option<f64> {
        let (s, c) = crate::math::sin_cos(turn);
        let turned = |v: DVec3| DVec3::new(v.x * c + v.z * s, v.y, v.z * c - v.x * s);
        let point = self.origin + turned(pass.point - self.origin);
        let (vel, spin) = (turned(pass.velocity), turned(spin));
        let acc = flight.acceleration(&BallState {
            pos: point,
            vel,
            spin,
        });
        // The root of z + vz·τ + az·τ²/2 nearest 0: Newton's method from the linear root (two
        // steps leave an error of order (az·τ/vz)⁴·τ).
        let mut tau = -point.z / vel.z;
        for _ in 0..2 {
            tau -= (point.z + tau * (vel.z + 0.5 * acc.z * tau)) / (vel.z + acc.z * tau);
        }
        // (A NaN, from a pass along the plane, fails too.)
        if tau.is_nan() || crate::math::abs(tau) > MAX_TURN_TIME {
            return None;
        }
        let crossing = NetPass {
            time: pass.time + tau,
            point: point + vel * tau + acc * (0.5 * tau * tau),
            velocity: vel + acc * tau,
        };
        Some(self.cord_clearance(&crossing, false))
    }

    /// Whether the request has obstacles besides the net.
    pub(crate) fn has_obstacles(&self) -> bool {
        self.gates.iter().any(Option::is_some)
    }

    /// The obstacles' planes, the first `n` of the array.
    fn gate_planes(&self) -> ([Gate; MAX_OBSTACLES], usize) {
        let mut gates = [Gate {
            dir: DVec3::Z,
            level: 0.0,
        }; MAX_OBSTACLES];
        let mut n = 0;
        for (g, o) in gates.iter_mut().zip(self.gates.iter().flatten()) {
            *g = o.0;
            n += 1;
        }
        (gates, n)
    }

    /// The lowest pass over an obstacle, beyond what it requires, of a flight that passed
    /// them at `heights` (m; a gate the ball lands before does not count).
    fn over(&self, heights: &[Option<f64>]) -> Option<f64> {
        let mut over: Option<f64> = None;
        for (g, h) in self.gates.iter().flatten().zip(heights) {
            if let Some(h) = h {
                let o = h - g.1;
                over = Some(over.map_or(o, |m| m.min(o)));
            }
        }
        over
    }

    /// [`Eval::clearance`] of a flight with net pass `net` and lowest obstacle pass `over`.
    fn clearance(&self, net: Option<&NetPass>, over: Option<f64>, planar: bool) -> Option<f64> {
        let c = self.cord_clearance(net?, planar);
        Some(over.map_or(c, |o| c.min(o)))
    }

    /// The evaluation of landing `l` of the shot `z`, its obstacle heights `heights`.
    fn eval_of(
        &self,
        l: &crate::flight::Landing,
        heights: [Option<f64>; MAX_OBSTACLES],
        z: [f64; 3],
        planar: bool,
    ) -> Eval {
        let over = self.over(&heights);
        let d = l.point - self.origin;
        let along = d.x * self.heading.x + d.z * self.heading.z;
        let distance = if planar {
            along
        } else {
            // A curving shot: its horizontal distance, negative when it lands behind.
            let r = crate::math::sqrt(d.x * d.x + d.z * d.z);
            if along < 0.0 {
                -r
            } else {
                r
            }
        };
        Eval {
            z,
            distance,
            time: l.time,
            clearance: self.clearance(l.net.as_ref(), over, planar),
            over,
            net_height: l.net.map(|n| n.point.y - self.net_at(&n, planar).0),
            landing: l.point,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::flight::{FlightConfig, Launch};
    use crate::units::deg_to_rad;
    use glam::DVec3;

    /// A curving problem on `launch`'s heading and sidespin at `target`, wide bounds.
    fn problem_of(
        flight: crate::flight::Flight,
        launch: &Launch,
        target: (f64, f64),
    ) -> super::FlightProblem {
        super::FlightProblem::curved(
            flight,
            launch.origin,
            target,
            [crate::aim::Range::new(0.0, 80.0); 3],
            &crate::court::Net::default(),
            0.0,
            launch.azimuth,
            launch.sidespin,
        )
    }

    /// What the curve-top check's early end rests on (`Fast::speed_root_near` with `below`):
    /// at a fixed elevation and spin, the net clearance grows with speed, on the search model
    /// as on the exact flight. Over contacts at the baseline and inside it, low and high, in
    /// still air and in a head and a tail wind, spins from −300 to 500 rad/s, elevations from
    /// −5° to 40°, speeds 10 to 60 m/s a metre per second apart.
    #[test]
    fn the_net_clearance_grows_with_speed_at_a_fixed_elevation() {
        use crate::aim::ShotProblem;
        let mut checked = 0;
        for wind in [
            DVec3::ZERO,
            DVec3::new(0.0, 0.0, 5.0),
            DVec3::new(1.0, 0.0, -5.0),
        ] {
            let mut cfg = FlightConfig::default();
            cfg.physics.wind = wind;
            let flight = cfg.build().unwrap();
            for origin in [
                DVec3::new(-2.4, 0.6, -10.0),
                DVec3::new(0.5, 2.6, -11.9),
                DVec3::new(3.0, 1.0, -6.0),
            ] {
                let p = super::FlightProblem::new(
                    flight,
                    origin,
                    (0.5, 0.3),
                    [
                        crate::aim::Range::new(0.0, 80.0),
                        crate::aim::Range::new(-1.0, 1.0),
                        crate::aim::Range::new(-500.0, 500.0),
                    ],
                    &crate::court::Net::default(),
                    0.0,
                );
                for w in (-3..=5).map(|k| 100.0 * k as f64) {
                    for deg in (-1..=8).map(|k| 5.0 * k as f64) {
                        let a = deg_to_rad(deg);
                        // The last speed's clearance on the search model and exactly.
                        let mut last: Option<[f64; 2]> = None;
                        for v in 10..=60 {
                            let z = [v as f64, a, w];
                            let c =
                                [p.fly_coarse(z), p.fly(z)].map(|e| e.and_then(|e| e.clearance));
                            let (Some(coarse), Some(exact)) = (c[0], c[1]) else {
                                last = None;
                                continue;
                            };
                            // Where the check decides: near the cord or under it (high
                            // over it, the clearance across a steep path may dip by a
                            // fraction of a millimetre: 6.4080 → 6.4076 m at 40° and
                            // backspin).
                            match last {
                                Some([lc, le]) if lc < 0.5 => {
                                    assert!(coarse >= lc && exact >= le, "spin {w}, {deg}°, {v} m/s: {coarse} after {lc}, {exact} after {le}");
                                    checked += 1;
                                }
                                _ => {}
                            }
                            last = Some([coarse, exact]);
                        }
                    }
                }
            }
        }
        std::eprintln!(
            "net clearance against speed: {checked} consecutive pairs near or under the cord"
        );
        assert!(checked > 5_000, "{checked}");
    }

    /// [`super::FlightProblem::turned_clearance`] against flying the turned launch on the
    /// odds' model (RK4 at its difference step), over drives, serves, lobs and slices from
    /// both sides, in still air and in a 6.3 m/s wind, turned 0.3° to 3°, per degree of turn:
    /// within 0.01 mm in still air (where the turn is exact: measured 2.7 µm at the 1/2 s
    /// step, 1.1 µm at 1/3 s) and 1 cm in the wind, which does not turn with the shot
    /// (measured 5.8 mm; the odds fly the azimuth's pair in a wind).
    #[test]
    fn a_turned_pass_clears_as_the_turned_flight() {
        let (mut worst_still, mut worst_wind, mut n) = (0.0f64, 0.0f64, 0);
        for wind in [DVec3::ZERO, DVec3::new(6.0, 0.0, -2.0)] {
            let mut cfg = FlightConfig::default();
            cfg.physics.wind = wind;
            let exact = cfg.build().unwrap();
            let model = exact.restepped(
                crate::flight::Integrator::Rk4,
                crate::aim::odds::DIFFERENCE_STEP,
            );
            for &(x, y, speed, deg, spin, sidespin) in &[
                (0.5, 1.0, 30.0, 6.0, 300.0, 0.0),
                (-3.0, 0.9, 25.0, 8.0, 150.0, 40.0),
                (-0.5, 2.7, 45.0, -4.0, 100.0, 0.0),
                (2.0, 1.1, 18.0, 25.0, -80.0, -60.0),
                (3.5, 0.8, 20.0, 10.0, -150.0, 0.0),
            ] {
                for &az in &[-0.15, 0.0, 0.12] {
                    let launch = Launch {
                        origin: DVec3::new(x, y, -11.885),
                        speed,
                        elevation: deg_to_rad(deg),
                        azimuth: az,
                        spin,
                        sidespin,
                    };
                    let problem = problem_of(exact, &launch, (0.0, 8.0));
                    let fly = |l: &Launch| {
                        let s = l.state(model.radius()).unwrap();
                        let (e, p) = problem.outcomes_quad(&model, [&s, &s, &s, &s]);
                        Some((e[0]?[2]?, p?))
                    };
                    let Some((_, pass)) = fly(&launch) else {
                        continue;
                    };
                    let spin = launch.state(model.radius()).unwrap().spin;
                    for turn_deg in [-3.0, -1.0, -0.3, 0.3, 1.0, 3.0] {
                        let turn = deg_to_rad(turn_deg);
                        let turned = Launch {
                            azimuth: az + turn,
                            ..launch
                        };
                        let Some((flown, _)) = fly(&turned) else {
                            continue;
                        };
                        let got = problem
                            .turned_clearance(&model, &pass, spin, turn)
                            .expect("within reach");
                        let worst = if wind == DVec3::ZERO {
                            &mut worst_still
                        } else {
                            &mut worst_wind
                        };
                        *worst = worst.max((got - flown).abs() / turn_deg.abs());
                        n += 1;
                    }
                }
            }
        }
        std::eprintln!(
            "turned passes vs turned flights over {n}, per degree: worst {worst_still:.2e} m in still air, {worst_wind:.2e} m in wind"
        );
        assert!(n >= 150, "{n}");
        // Turned 20°, a cross-court drive's crossing moves by metres: beyond the expansion's
        // reach (the odds fly such a spread's pair instead).
        let exact = FlightConfig::default().build().unwrap();
        let model = exact.restepped(
            crate::flight::Integrator::Rk4,
            crate::aim::odds::DIFFERENCE_STEP,
        );
        let drive = Launch {
            origin: DVec3::new(0.2, 0.9, -10.6),
            speed: 25.0,
            elevation: deg_to_rad(8.0),
            azimuth: 0.2,
            spin: 150.0,
            sidespin: 0.0,
        };
        let problem = problem_of(exact, &drive, (3.3, 4.9));
        let s = drive.state(model.radius()).unwrap();
        let pass = problem.outcomes_quad(&model, [&s; 4]).1.unwrap();
        assert!(problem
            .turned_clearance(&model, &pass, s.spin, deg_to_rad(20.0))
            .is_none());
        assert!(problem
            .turned_clearance(&model, &pass, s.spin, deg_to_rad(2.0))
            .is_some());
        assert!(
            worst_still < 1e-5 && worst_wind < 1e-2,
            "{worst_still} {worst_wind}"
        );
    }

    /// The search model lands within 3 cm and 1 ms of the default configuration over a
    /// grid of serves, drives, lobs and drop shots (speeds 10–60 m/s, elevations −8° to 40°,
    /// spins −400 to 600 rad/s, sidespin ±150 rad/s).
    #[test]
    fn search_model_lands_near_the_default() {
        let exact = FlightConfig::default().build().unwrap();
        let coarse = super::coarse_flight(&exact);
        assert!(coarse.step() > exact.step());
        let (mut worst_d, mut worst_t, mut n) = (0.0f64, 0.0f64, 0);
        for &speed in &[10.0, 20.0, 35.0, 60.0] {
            for &deg in &[-8.0, 0.0, 6.0, 15.0, 40.0] {
                for &spin in &[-400.0, 0.0, 250.0, 600.0] {
                    for &sidespin in &[-150.0, 0.0, 150.0] {
                        let launch = Launch {
                            origin: DVec3::new(0.5, if deg < 0.0 { 2.8 } else { 1.0 }, -11.9),
                            speed,
                            elevation: deg_to_rad(deg),
                            azimuth: 0.05,
                            spin,
                            sidespin,
                        };
                        let s = launch.state(exact.radius()).unwrap();
                        let (Some(a), Some(b)) = (
                            exact.fly_to_ground(&s).unwrap(),
                            coarse.fly_to_ground(&s).unwrap(),
                        ) else {
                            continue;
                        };
                        worst_d = worst_d.max((a.point - b.point).length());
                        worst_t = worst_t.max((a.time - b.time).abs());
                        n += 1;
                    }
                }
            }
        }
        std::eprintln!(
            "search model vs default over {n} shots: worst {worst_d:.2e} m, {worst_t:.2e} s"
        );
        assert!(n >= 200);
        assert!(worst_d < 0.03 && worst_t < 1e-3, "{worst_d} m, {worst_t} s");
    }
}
