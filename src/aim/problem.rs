//! The aim problem, apart from any solver: the paper's implicit functions `x̄`, `ȳ_net`, `τ̄`
//! of the launch `(v, α, ω)`, with a hard cap on how many flights may be integrated.

use crate::court::Net;
use crate::flight::{Flight, Launch};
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
    /// Height of the centre above the required height at the net plane (net top plus
    /// margin), m: `ȳ_net − (h_net + margin)`. `None` when the ball lands before the plane.
    pub clearance: Option<f64>,
    /// Landing point on the court, m.
    pub landing: DVec3,
}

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
}

/// The flight budget ran out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutOfBudget;

/// What a solver needs to know of an aim problem. Implemented by the real problem
/// ([`FlightProblem`]) and, in tests, by problems with known answers.
pub trait ShotProblem {
    /// Bounds on speed (m/s), elevation (rad) and spin (rad/s).
    fn bounds(&self) -> [Range; 3];
    /// Horizontal distance from the contact point to the target, m (`X_target`).
    fn target(&self) -> f64;
    /// Flies `(v, α, ω)`. `Ok(None)`: it never lands within the flight limits.
    fn evaluate(&mut self, z: [f64; 3]) -> Result<Option<Eval>, OutOfBudget>;
    /// Flies `(v, α, ω)` with a cheaper model of the same physics, close to
    /// [`ShotProblem::evaluate`] (millimetres), for searching; counts against the same
    /// budget. Defaults to [`ShotProblem::evaluate`].
    fn evaluate_coarse(&mut self, z: [f64; 3]) -> Result<Option<Eval>, OutOfBudget> {
        self.evaluate(z)
    }
    /// The shot's plane, when known: solvers may use it for first guesses.
    fn geometry(&self) -> Option<Geometry> {
        None
    }
    /// Flights integrated so far.
    fn flights(&self) -> u32;
}

/// The real problem: flights with the simulation's own integrator and step, in the vertical
/// plane through the contact point and the target.
#[derive(Clone, Debug)]
pub struct FlightProblem {
    flight: Flight,
    coarse: Flight,
    origin: DVec3,
    azimuth: f64,
    heading: DVec3,
    target: f64,
    bounds: [Range; 3],
    /// Required centre height at the net plane: net top there plus the margin, m.
    net_required: f64,
    /// Where the shot's plane meets the net plane (`x`, m).
    net_x: f64,
    net_top: f64,
    flights: u32,
    max_flights: u32,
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
        max_flights: u32,
    ) -> FlightProblem {
        let dx = target_xz.0 - origin.x;
        let dz = target_xz.1 - origin.z;
        let azimuth = crate::math::atan2(dx, dz);
        let target = crate::math::sqrt(dx * dx + dz * dz);
        // The plane crosses z = 0 at x = origin.x + dx·(−origin.z / dz).
        let net_x = origin.x + dx * (-origin.z / dz);
        let top = net.height_at(net_x);
        let net_required = if top > 0.0 { top + margin } else { 0.0 };
        let launch = Launch {
            origin,
            speed: 0.0,
            elevation: 0.0,
            azimuth,
            spin: 0.0,
            sidespin: 0.0,
        };
        let coarse = coarse_flight(&flight);
        FlightProblem {
            flight,
            coarse,
            origin,
            azimuth,
            heading: launch.heading(),
            target,
            bounds,
            net_required,
            net_x,
            net_top: top,
            flights: 0,
            max_flights,
        }
    }

    /// Heading of the shot, rad from `+z` towards `+x`.
    pub fn azimuth(&self) -> f64 {
        self.azimuth
    }

    /// `x` (m) where the shot's plane crosses the net.
    pub fn net_x(&self) -> f64 {
        self.net_x
    }

    /// Required centre height at the net plane (net top + margin), m.
    pub fn net_required(&self) -> f64 {
        self.net_required
    }

    /// Allows `n` more flights (the diagnosis of an unreachable target has its own budget).
    pub(crate) fn extend_budget(&mut self, n: u32) {
        self.max_flights = self.flights.saturating_add(n);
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
            sidespin: 0.0,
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

    fn evaluate(&mut self, z: [f64; 3]) -> Result<Option<Eval>, OutOfBudget> {
        let flight = self.flight;
        self.fly(&flight, z)
    }

    fn evaluate_coarse(&mut self, z: [f64; 3]) -> Result<Option<Eval>, OutOfBudget> {
        let coarse = self.coarse;
        self.fly(&coarse, z)
    }

    fn geometry(&self) -> Option<Geometry> {
        let r = self.flight.radius();
        Some(Geometry {
            height: self.origin.y - r,
            net_distance: -self.origin.z / self.heading.z,
            net_height: self.net_required - r,
        })
    }

    fn flights(&self) -> u32 {
        self.flights
    }
}

/// Step of the coarse search model: classic RK4 at 1/10 s, a sixth of the force evaluations
/// of Heun at 1/120 s (40 against 240 per simulated second). Its landings differ from the
/// default exact model's by 0.07–0.41 mm over five typical shots (`examples/fly` with
/// `--integrator rk4 --dt 0.1`): close enough to search on, and the polish removes it.
const COARSE_STEP: f64 = 1.0 / 10.0;

/// The search model for `exact`: RK4 at [`COARSE_STEP`], unless `exact` is cheaper.
fn coarse_flight(exact: &Flight) -> Flight {
    use crate::flight::Integrator;
    let stages = |i: Integrator| match i {
        Integrator::Euler => 1.0,
        Integrator::Midpoint | Integrator::Heun => 2.0,
        Integrator::Rk4 => 4.0,
    };
    let cfg = *exact.config();
    if stages(cfg.integrator) / cfg.step <= 4.0 / COARSE_STEP {
        return *exact;
    }
    let coarse = crate::flight::FlightConfig {
        integrator: Integrator::Rk4,
        step: COARSE_STEP,
        ..cfg
    };
    coarse.build().unwrap_or(*exact)
}

impl FlightProblem {
    fn fly(&mut self, flight: &Flight, z: [f64; 3]) -> Result<Option<Eval>, OutOfBudget> {
        if self.flights >= self.max_flights {
            return Err(OutOfBudget);
        }
        self.flights += 1;
        let Ok(start) = self.launch(z).state(flight.radius()) else {
            return Ok(None);
        };
        let Ok(Some(l)) = flight.fly_to_ground(&start) else {
            return Ok(None);
        };
        let d = l.point - self.origin;
        Ok(Some(Eval {
            z,
            distance: d.x * self.heading.x + d.z * self.heading.z,
            time: l.time,
            clearance: l.net.map(|n| n.point.y - self.net_required),
            landing: l.point,
        }))
    }
}
