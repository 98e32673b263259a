//! Aim: the inverse problem of the paper's section 3. Given a contact point, a target on the
//! court and the player's bounds on speed, elevation and spin, find the launch that lands on
//! the target, clears the net and has the shortest flight time.
//!
//! The problem ([`FlightProblem`], behind the [`ShotProblem`] trait) is kept apart from the
//! three solvers, which are tested on problems with known answers too:
//! - [`Method::Fast`] (default): ours, exact and quick; see [`fast`].
//! - [`Method::Nested`]: the paper's 3.1, nested binary/ternary searches; see [`nested`].
//! - [`Method::Penalty`]: the paper's 3.2, penalty function minimised by gradient
//!   projection; see [`penalty`].
//!
//! Every solver flies its candidates with the very integrator and step the simulation uses,
//! so a returned shot, launched into a [`crate::sim::Simulation`] with the same
//! configuration, lands where the solver says. Each has a hard cap on flights.
//!
//! Beyond the paper, around the solvers: shots that curve (sidespin, a cross wind) with the
//! azimuth solved (`curve`), targets that are areas ([`area`]), points to pass above
//! ([`Obstacle`]), the odds of the executed shot for a skill ([`odds`]), and for an
//! unreachable target the closest net-clearing shot (`diagnose`).

pub mod area;
mod curve;
mod diagnose;
pub mod fast;
pub mod nested;
pub mod odds;
pub mod penalty;
mod problem;

pub use area::TargetArea;
use curve::Budget;
pub use odds::{perturb, Odds, Skill};
pub(crate) use problem::grid;
pub use problem::{
    Budgeted, Eval, FlightProblem, Geometry, Obstacle, OutOfBudget, Range, ShotProblem,
    MAX_OBSTACLES,
};

use crate::court::{Net, Side};
use crate::error::{finite, non_negative, positive, Error, Result};
use crate::flight::{FlightConfig, Launch};
use glam::DVec3;

/// Most force evaluations one [`aim`] call spends, the diagnosis of an unreachable target
/// included (the paper's methods take at most 0.63 million over the benchmark's requests).
pub const MAX_AIM_EVALUATIONS: u64 = 1_500_000;

/// Highest contact point an aim accepts, m above the court.
pub const MAX_CONTACT_HEIGHT: f64 = 10.0;

/// Largest distance of the contact point from the court centre along `x` or `z`, m.
pub const MAX_CONTACT_DISTANCE: f64 = 40.0;

/// Which solver to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Method {
    /// Ours: Newton/secant on the landing equation with warm starts, on the fastest-shot
    /// frontier, minimised over spin (see [`fast`]).
    #[default]
    Fast,
    /// The paper's 3.1 nested searches.
    Nested,
    /// The paper's 3.2 penalty function with gradient projection.
    Penalty,
}

crate::names::named!(Method {
    Method::Fast => "fast",
    Method::Nested => "nested",
    Method::Penalty => "penalty",
});

impl Method {
    /// The default cap on flights integrated by one aim with this method.
    pub fn default_max_flights(self) -> u32 {
        match self {
            Method::Fast => 600,
            Method::Nested => 20_000,
            Method::Penalty => 30_000,
        }
    }
}

/// The player's bounds on the launch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Launch speed, m/s, `0 ≤ min ≤ max ≤ 120`.
    pub speed: Range,
    /// Elevation above the horizontal, rad, within `(−π/2, π/2)`.
    pub elevation: Range,
    /// Spin, rad/s, topspin `> 0`, within `[−1500, 1500]`.
    pub spin: Range,
    /// Sidespin about the vertical, rad/s (`> 0` curves the ball to the hitter's left),
    /// within `[−1500, 1500]`; `[0, 0]` (the default): none.
    pub sidespin: Range,
}

impl Default for Bounds {
    fn default() -> Self {
        Bounds {
            speed: Range::new(10.0, 45.0),
            elevation: Range::new(-10f64.to_radians(), 35f64.to_radians()),
            spin: Range::new(-300.0, 500.0),
            sidespin: Range::new(0.0, 0.0),
        }
    }
}

/// One aim request.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AimRequest {
    /// Ball centre at contact, m (height above the ball's radius).
    pub contact: DVec3,
    /// Target on the court, `(x, z)` m, across the net from the contact point.
    pub target: (f64, f64),
    /// The player's bounds.
    pub bounds: Bounds,
    /// Solver.
    pub method: Method,
    /// Required height of the ball's centre above the net's top where the shot crosses it,
    /// m, for a level path; a sloping path must clear the cord's round top by as much
    /// ([`crate::aim::Eval::clearance`]). `None`: the ball's radius (the whole ball clears
    /// the cord).
    pub margin: Option<f64>,
    /// A shot is on target when it lands within this distance, m (default 1e-4).
    pub tolerance: f64,
    /// Cap on flights integrated; `None`: [`Method::default_max_flights`].
    pub max_flights: Option<u32>,
    /// With the player's skill and the region the shot must land in: the result's
    /// [`AimResult::p_in`].
    pub odds: Option<Odds>,
    /// For an unreachable target, search beyond the diagnosis's grid for the closest
    /// net-clearing shot (default `true`; planning calls that only rank targets skip it, and
    /// then a planar aim skips the grid too: its reason and shot come from the solve's own
    /// flights, the nearest net-clearing one flown exactly; and an unreachable result carries
    /// no [`AimResult::p_in`]).
    pub closest: bool,
    /// With an area, the shot lands anywhere in it, the fastest such (see [`area`]);
    /// `target` is then unused.
    pub area: Option<TargetArea>,
    /// Points the ball must pass above besides the net (at most [`MAX_OBSTACLES`]; the
    /// length is written out: a named constant there trips the compiler in struct updates).
    pub over: [Option<Obstacle>; 4],
}

impl Default for AimRequest {
    fn default() -> Self {
        AimRequest {
            contact: DVec3::new(0.0, 1.0, -11.885),
            target: (0.0, 8.0),
            bounds: Bounds::default(),
            method: Method::Fast,
            margin: None,
            tolerance: 1e-4,
            max_flights: None,
            odds: None,
            closest: true,
            area: None,
            over: [None; MAX_OBSTACLES],
        }
    }
}

/// Why no shot in the bounds lands on the target and clears the net.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reason {
    /// Every shot that clears the net lands short of the target (e.g. `v_max` too low).
    TooShort,
    /// Every shot that clears the net lands beyond the target (e.g. `v_min` too high).
    TooLong,
    /// Shots that reach the target exist, but none of them clears the net.
    Net,
    /// Net-clearing shots land both short of and beyond the target, yet the solver found no
    /// shot on it within its budget (only the paper's methods are expected to do this).
    NotFound,
}

crate::names::named!(Reason {
    Reason::TooShort => "tooShort",
    Reason::TooLong => "tooLong",
    Reason::Net => "net",
    Reason::NotFound => "notFound",
});

/// Outcome of an aim.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// The shot lands on the target (within the tolerance) and clears the net.
    Hit,
    /// No such shot was found; the result holds the closest one that clears the net (or,
    /// if none does, the closest one).
    Unreachable(Reason),
}

/// Why a solver stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Termination {
    /// It met its convergence criteria.
    Converged,
    /// It established that no shot within the bounds is feasible.
    Infeasible,
    /// It used up its flight budget.
    FlightBudget,
    /// It reached its iteration limit.
    IterationLimit,
}

crate::names::named!(Termination {
    Termination::Converged => "converged",
    Termination::Infeasible => "infeasible",
    Termination::FlightBudget => "flightBudget",
    Termination::IterationLimit => "iterationLimit",
});

/// How the solver got there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Diagnostics {
    /// The solver.
    pub method: Method,
    /// Flights integrated.
    pub flights: u32,
    /// Force evaluations those flights took.
    pub evaluations: u64,
    /// Outer iterations of the solver.
    pub iterations: u32,
    /// Why it stopped.
    pub termination: Termination,
}

/// What an aim returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AimResult {
    /// Hit, or why not.
    pub status: Status,
    /// The full launch, ready for [`crate::sim::Simulation::launch`] via
    /// [`Launch::state`].
    pub launch: Launch,
    /// Flight time to the landing, s.
    pub flight_time: f64,
    /// Landing point on the court, m.
    pub landing: DVec3,
    /// Distance from the landing point to the target, m.
    pub miss: f64,
    /// Height of the ball's centre above the net's top where it crosses the net plane, m;
    /// `None` if it lands short of the net.
    pub net_clearance: Option<f64>,
    /// Solver diagnostics.
    pub diagnostics: Diagnostics,
    /// With [`AimRequest::odds`]: the probability that the shot, executed with that skill,
    /// lands in the region (touching a line counts) and clears the cord (see [`odds`]);
    /// `None` for an unreachable target aimed without the closest shot's search
    /// ([`AimRequest::closest`] `false`: its shot is no shot a player would choose).
    pub p_in: Option<f64>,
    /// With [`AimRequest::over`]: how far the ball's centre passes above the lowest-cleared
    /// obstacle's height, m (`None` without obstacles, or when it passes none).
    pub over_clearance: Option<f64>,
}

/// What a solver hands back to [`aim`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverOutput {
    /// The best on-target, net-clearing shot found.
    pub best: Option<Eval>,
    /// Outer iterations.
    pub iterations: u32,
    /// Why it stopped.
    pub termination: Termination,
}

impl Termination {
    /// [`Termination::Converged`] when a solver found a shot, else
    /// [`Termination::Infeasible`].
    pub fn found(best: &Option<Eval>) -> Termination {
        if best.is_some() {
            Termination::Converged
        } else {
            Termination::Infeasible
        }
    }
}

impl SolverOutput {
    /// How every solver ends: its run's termination, or [`Termination::FlightBudget`] when
    /// the budget ran out first; with the best hit so far either way.
    pub fn finish(
        run: core::result::Result<Termination, OutOfBudget>,
        best: Option<Eval>,
        iterations: u32,
    ) -> SolverOutput {
        SolverOutput {
            best,
            iterations,
            termination: run.unwrap_or(Termination::FlightBudget),
        }
    }
}

/// Whether `e` is on target within `tol` (m) and clears the net.
pub fn is_hit(e: &Eval, target: f64, tol: f64) -> bool {
    e.clears() && crate::math::abs(e.miss(target)) <= tol
}

/// Keeps the faster of two hits.
pub(crate) fn keep_best(best: &mut Option<Eval>, e: Eval) {
    if best.is_none_or(|b| e.time < b.time) {
        *best = Some(e);
    }
}

fn check_range(field: &'static str, r: Range, lo: f64, hi: f64) -> Result<()> {
    finite(field, r.min)?;
    finite(field, r.max)?;
    if r.min > r.max {
        return Err(Error::InvertedBounds {
            field,
            min: r.min,
            max: r.max,
        });
    }
    crate::error::between(field, r.min, lo, hi)?;
    crate::error::between(field, r.max, lo, hi)?;
    Ok(())
}

impl AimRequest {
    /// Checks the request: finite numbers, ordered bounds within physical limits, the
    /// contact above the court by more than `radius`, at most [`MAX_CONTACT_HEIGHT`] high
    /// and within [`MAX_CONTACT_DISTANCE`] of the centre, the target across the net,
    /// tolerance `> 0`, margin `>= 0`.
    pub fn validate(&self, radius: f64) -> Result<()> {
        let (d, h) = (MAX_CONTACT_DISTANCE, MAX_CONTACT_HEIGHT);
        use crate::error::Expected::{Between, Finite};
        crate::error::check_all(&[
            ("contact.x", self.contact.x, Between(-d, d)),
            ("contact.y", self.contact.y, Between(0.0, h)),
            ("contact.z", self.contact.z, Between(-d, d)),
            ("target.x", self.target.0, Finite),
            ("target.z", self.target.1, Finite),
        ])?;
        check_range("bounds.speed", self.bounds.speed, 0.0, 120.0)?;
        let half_pi = core::f64::consts::FRAC_PI_2 - 1e-6;
        check_range("bounds.elevation", self.bounds.elevation, -half_pi, half_pi)?;
        check_range("bounds.spin", self.bounds.spin, -1500.0, 1500.0)?;
        check_range("bounds.sidespin", self.bounds.sidespin, -1500.0, 1500.0)?;
        positive("tolerance", self.tolerance)?;
        if let Some(m) = self.margin {
            non_negative("margin", m)?;
        }
        if self.contact.y <= radius {
            return Err(Error::Geometry {
                field: "contact.y",
                reason: "the contact point must be above the court by more than the ball's radius",
            });
        }
        if self.contact.z == 0.0
            || self.target.1 == 0.0
            || Side::of(self.contact.z) == Side::of(self.target.1)
        {
            return Err(Error::Geometry {
                field: "target",
                reason: "the target must be on the other side of the net from the contact point",
            });
        }
        if let Some(o) = &self.odds {
            o.validate()?;
        }
        for o in self.over.iter().flatten() {
            crate::error::check_all(&[
                ("over.point.x", o.point.0, Finite),
                ("over.point.z", o.point.1, Finite),
                ("over.height", o.height, Between(0.0, MAX_CONTACT_HEIGHT)),
            ])?;
        }
        if let Some(0) = self.max_flights {
            return Err(Error::Invalid {
                field: "max_flights",
                value: 0.0,
                expected: crate::Expected::AtLeastOne,
            });
        }
        Ok(())
    }
}

/// Aims one shot for a simulation configured with `flight` and `net`.
///
/// Invalid input is an [`Error`]; an unreachable target is an `Ok` result with
/// [`Status::Unreachable`].
pub fn aim(flight: &FlightConfig, net: &Net, req: &AimRequest) -> Result<AimResult> {
    match req.area {
        Some(a) => area::aim_area(flight, net, &AimRequest { area: None, ..*req }, &a),
        None => aim_point(flight, net, req),
    }
}

/// [`aim`] at each of `targets` (court points, m; `req.target` and `req.area` unused), in
/// turn: each result is the one [`aim`] finds for that target to the solver's tolerances
/// (the same status and reason; a hit's flight time within the spin search's 2 µs), but a
/// planar `fast` solve starts its frontier, kink and curve-top solves from those of the
/// nearest target already aimed (Newton's method from its points, with their partials):
/// 57 % fewer flights over the benchmark's 8 × 8 grid of the far half. The errors are
/// [`aim`]'s, per target.
pub fn aim_targets(
    flight: &FlightConfig,
    net: &Net,
    req: &AimRequest,
    targets: &[(f64, f64)],
) -> alloc::vec::Vec<Result<AimResult>> {
    let mut aimed = Neighbours::default();
    targets
        .iter()
        .map(|&t| {
            aimed.aim(
                flight,
                net,
                &AimRequest {
                    target: t,
                    area: None,
                    ..*req
                },
            )
        })
        .collect()
}

/// Point aims of one request at many targets, each started from the seeds of the nearest
/// target aimed before it.
#[derive(Default)]
pub(crate) struct Neighbours {
    /// Each target aimed so far with the seeds its solve left (none: unseeded).
    aimed: alloc::vec::Vec<((f64, f64), alloc::vec::Vec<fast::Seed>)>,
}

impl Neighbours {
    /// [`aim_point`] at `req`'s target, its solve seeded from the nearest target aimed so far
    /// that left seeds.
    pub(crate) fn aim(
        &mut self,
        flight: &FlightConfig,
        net: &Net,
        req: &AimRequest,
    ) -> Result<AimResult> {
        let t = req.target;
        let d2 = |u: (f64, f64)| (u.0 - t.0) * (u.0 - t.0) + (u.1 - t.1) * (u.1 - t.1);
        let from = self
            .aimed
            .iter()
            .filter(|a| !a.1.is_empty())
            .min_by(|a, b| d2(a.0).total_cmp(&d2(b.0)));
        // The neighbour's seeds moved for this target: its distance from the contact and the
        // net's height where the shot at it crosses.
        let o = req.contact;
        let reach = |u: (f64, f64)| {
            let (dx, dz) = (u.0 - o.x, u.1 - o.z);
            crate::math::sqrt(dx * dx + dz * dz)
        };
        let top = |u: (f64, f64)| net.height_at(o.x + (u.0 - o.x) * (-o.z / (u.1 - o.z)));
        let seeds: alloc::vec::Vec<fast::Seed> = from.map_or(alloc::vec::Vec::new(), |a| {
            let (shift, lift) = (reach(t) - reach(a.0), top(t) - top(a.0));
            a.1.iter().map(|s| s.retargeted(shift, lift)).collect()
        });
        let mut found = alloc::vec::Vec::new();
        let warm = Warm {
            from: &seeds,
            found: &mut found,
        };
        let r = aim_point_warm(flight, net, req, Some(warm));
        self.aimed.push((t, found));
        r
    }
}

/// A solve's seeds: a neighbouring target's frontier points to start from, and where this
/// solve's go.
pub(crate) struct Warm<'a> {
    /// The neighbour's.
    pub from: &'a [fast::Seed],
    /// This solve's.
    pub found: &'a mut alloc::vec::Vec<fast::Seed>,
}

/// [`aim`] at the request's target point.
fn aim_point(flight: &FlightConfig, net: &Net, req: &AimRequest) -> Result<AimResult> {
    aim_point_warm(flight, net, req, None)
}

/// [`aim_point`], its planar `fast` solve started from `warm`'s seeds.
fn aim_point_warm(
    flight: &FlightConfig,
    net: &Net,
    req: &AimRequest,
    warm: Option<Warm>,
) -> Result<AimResult> {
    let fl = flight.build()?;
    crate::error::between("step", flight.step, crate::sim::MIN_STEP, 0.1)?;
    net.validate()?;
    req.validate(fl.radius())?;
    let margin = req.margin.unwrap_or(fl.radius());
    let b = req.bounds;
    let bounds3 = [b.speed, b.elevation, b.spin];
    // One cap for the whole call: the solver gets all of it but the diagnosis's share (its
    // grid, at most a quarter of the cap), which an unreachable target then spends.
    let cap = req.max_flights.unwrap_or(req.method.default_max_flights());
    let planar = FlightProblem::new(fl, req.contact, req.target, bounds3, net, margin)
        .with_obstacles(&req.over, req.target);
    let cross_wind = curve::cross_wind(&planar, fl.config().physics.wind);
    let in_plane = !cross_wind && b.sidespin.min == 0.0 && b.sidespin.max == 0.0;
    // Without the closest shot's search, a planar aim's diagnosis reads the solve's own
    // flights and flies one: its nearest, exactly.
    let reserve = if in_plane && !req.closest {
        1
    } else {
        diagnose::FLIGHTS
    };
    let budget = Budget {
        flights: cap - reserve.min(cap / 4),
        evaluations: MAX_AIM_EVALUATIONS / 4 * 3,
    };
    let found = if in_plane {
        curve::planar(planar, req, budget, warm)
    } else {
        curve::solve(&planar, req, net, margin, budget)
    };
    let curve::Found {
        problem,
        best,
        hit,
        flights,
        evaluations,
        output: out,
        seen,
    } = found;
    let (status, eval, problem) = if hit {
        (Status::Hit, best, problem)
    } else {
        let mut p = Budgeted::new(problem, cap.saturating_sub(flights));
        p.set_max_evaluations(MAX_AIM_EVALUATIONS.saturating_sub(evaluations));
        if let (false, Some(seen)) = (req.closest, seen) {
            let closest = seen.closest().and_then(|n| p.evaluate(n.z).ok().flatten());
            return Ok(finish(
                req,
                b,
                margin,
                Status::Unreachable(seen.reason()),
                closest,
                p.problem(),
                flights + p.flights(),
                evaluations + p.evaluations(),
                out,
            ));
        }
        let nearest = seen.and_then(|s| s.nearest_clear);
        // The failed solve's nearest net-clearing flight, flown exactly (it may have been on
        // the search model), before the grid spends the rest.
        let from_solve = match nearest {
            Some(n) if req.closest => p.evaluate(n.z).ok().flatten().filter(|e| e.clears()),
            _ => None,
        };
        let (reason, grid) = diagnose::closest(&mut p);
        // The solver's proof that the net stops every shot reaching the target outranks
        // what the grid's flights suggest.
        let reason = match seen {
            Some(s) if s.net_proven => Reason::Net,
            _ => reason,
        };
        // From each net-clearing start — the grid's and the solve's, the nearer first (the
        // compass search is local: either can end nearer; the solve's, near already, with
        // smaller first steps) — to the nearest shot; the nearer.
        let target = DVec3::new(req.target.0, 0.0, req.target.1);
        let dist = |e: &Eval| crate::math::length(e.landing - target);
        let mut starts = [(grid.filter(|e| e.clears()), 1.0), (from_solve, 0.125)];
        if let [(Some(g), _), (Some(s), _)] = starts {
            if dist(&s) < dist(&g) {
                starts.swap(0, 1);
            }
        }
        let mut closest = grid.filter(|e| !e.clears());
        for (e, scale) in starts {
            let Some(e) = e else { continue };
            let e = if req.closest {
                diagnose::refine(&mut p, e, dist, scale)
            } else {
                e
            };
            if closest.is_none_or(|c| !c.clears() || dist(&e) < dist(&c)) {
                closest = Some(e);
            }
        }
        let mut spent = (p.flights(), p.evaluations());
        let mut problem = p.problem().clone();
        // In the shot's plane, the reachable landings nearest an unreachable target lie on the
        // line through it, beyond it (too long) or before it (too short): bisect for the
        // nearest reachable target there with the solver itself.
        if let (Some(c), true) = (closest, problem.is_planar() && req.closest) {
            let sign = match reason {
                Reason::TooLong => Some(1.0),
                Reason::TooShort => Some(-1.0),
                _ => None,
            };
            if let (Some(sign), true) = (sign, c.clears()) {
                let left = Budget {
                    flights: cap.saturating_sub(flights + spent.0),
                    evaluations: MAX_AIM_EVALUATIONS.saturating_sub(evaluations + spent.1),
                };
                let found = diagnose::on_line(
                    &problem,
                    req,
                    sign,
                    crate::math::length(c.landing - target),
                    left,
                );
                spent = (spent.0 + found.flights, spent.1 + found.evaluations);
                if let Some((pr, e)) = found.best {
                    if crate::math::length(e.landing - target)
                        < crate::math::length(c.landing - target)
                    {
                        (problem, closest) = (pr, Some(e));
                    }
                }
            }
        }
        // The diagnosis's flights count too.
        let status = Status::Unreachable(reason);
        return Ok(finish(
            req,
            b,
            margin,
            status,
            closest,
            &problem,
            flights + spent.0,
            evaluations + spent.1,
            out,
        ));
    };
    Ok(finish(
        req,
        b,
        margin,
        status,
        eval,
        &problem,
        flights,
        evaluations,
        out,
    ))
}

/// The result of an aim from the chosen shot (`eval`) of `problem`.
#[allow(clippy::too_many_arguments)]
fn finish(
    req: &AimRequest,
    b: Bounds,
    margin: f64,
    status: Status,
    eval: Option<Eval>,
    problem: &FlightProblem,
    flights: u32,
    evaluations: u64,
    out: SolverOutput,
) -> AimResult {
    let eval = eval.unwrap_or(Eval {
        z: [b.speed.min, b.elevation.min, b.spin.min],
        distance: f64::NAN,
        time: f64::NAN,
        clearance: None,
        net_height: None,
        over: None,
        landing: DVec3::NAN,
    });
    let launch = problem.launch(eval.z);
    let target = DVec3::new(req.target.0, 0.0, req.target.1);
    let radius = problem.flight().radius();
    // The aim's clearance holds the margin and a millimetre; the odds count a ball that does
    // not touch the cord.
    let slack = margin + 1e-3 - radius;
    // An unreachable aim without the closest shot's search (a plan's) carries no odds: its
    // shot is only the nearest net-clearing flight of the solve's own, no shot a player would
    // choose (and a plan ranks it last whatever its odds).
    let odds = req.odds.filter(|_| status == Status::Hit || req.closest);
    let p_in = match odds {
        Some(o) if eval.time.is_finite() => {
            odds::p_in(problem, &launch, &eval, &o, slack, radius).or(Some(0.0))
        }
        _ => None,
    };
    AimResult {
        status,
        launch,
        flight_time: eval.time,
        landing: eval.landing,
        miss: crate::math::length(eval.landing - target),
        net_clearance: eval.net_height,
        diagnostics: Diagnostics {
            method: req.method,
            flights,
            evaluations,
            iterations: out.iterations,
            termination: out.termination,
        },
        p_in,
        // `Eval::over` is beyond height + margin; report it over the height alone.
        over_clearance: eval.over.map(|o| o + margin),
    }
}
