//! `fast`: our solver, exact and quick.
//!
//! **Exact**: the returned shot is a real flight with the simulation's own integrator and
//! step, on target to a hundredth of the tolerance, clearing the net by the margin.
//!
//! **Quick**: it searches on a cheap model of the same physics (RK4 at 1/5 s: a sixth of
//! the force evaluations of the default RK4 at 1/30 s, and within 2 cm of it),
//! then polishes the winner on the exact flight with Newton/secant steps that reuse the
//! coarse model's derivatives, which takes two or three exact flights.
//!
//! The search exploits the problem's structure. For a fixed spin `ω` the fastest shot on
//! target is on the *frontier* of feasibility (the paper's "maximal speed" idea, made exact
//! per spin), one of three kinds:
//! - [`Kind::SpeedMax`]: at `v_max`, the low root in elevation of `x̄(v, α, ω) = X` (secant
//!   or regula falsi from a warm start), when it clears the net;
//! - [`Kind::AlphaMin`]: when even `α_min` goes long at `v_max`, the speed at which `α_min`
//!   lands on the target;
//! - [`Kind::Net`]: when the net is in the way, the fastest point of the landing curve where
//!   the ball clears the net exactly (regula falsi along the curve).
//!
//! The frontier time `T(ω)` is then minimised over the spin bounds from its one-sided slopes
//! (by the implicit function theorem along the frontier's kind, from one four-lane flight:
//! `local_slope` in `spin`; a second frontier solve where that fails): if the slopes at the bounds both point
//! outwards the better bound wins; otherwise a bracket `T'(a) < 0 < T'(b)` is shrunk by secant
//! steps on `T'` where the frontier kind is the same at both ends, and by regula falsi on the
//! switching function (clearance, or long-at-`α_min`) where the kinds differ, which puts the
//! step right on the kink where the optimum usually sits.
//!
//! Files: `spin` (the outer search over spin and the kink solve), `frontier` (one spin's
//! fastest shot, including the net solve), `roots` (the 1-D roots and their bracket),
//! `polish` (the exact finish).

mod bracket;
mod frontier;
mod polish;
mod roots;
mod seeded;
mod spin;

use super::{
    keep_best, Budgeted, Eval, OutOfBudget, Range, ShotProblem, SolverOutput, Termination,
};

/// Exact-model root precision as a fraction of the request's tolerance.
const PRECISION: f64 = 0.01;
/// Coarse-model root precision, m.
const COARSE_EPS: f64 = 1e-5;
/// Net clearance aimed at when the net constraint is active, m (just above zero, so rounding
/// never leaves the ball under the required height).
const NET_EPS: f64 = 1e-5;
/// Most flights one net solve may take before it gives up on that spin.
const NET_SOLVE_FLIGHTS: u32 = 60;
/// Flights a seeded net solve takes at most before the regular solve takes over.
const SEED_STEPS: usize = 8;
/// Most frontier points remembered.
const CACHE: usize = 64;
/// Spin step of the frontier slope, rad/s.
const DW: f64 = 0.5;
/// Elevation step of the frontier slope's partials, rad.
const DA: f64 = 1e-4;
/// Speed step of the frontier slope's partials, m/s.
const DV: f64 = 1e-3;
/// Iterations of the spin bracket at most.
const OUTER_ITERS: u32 = 14;
/// Spin resolution of the bracket, rad/s.
const SPIN_TOL: f64 = 0.05;
/// The bracket stops once the frontier time cannot vary by more than this inside it, s.
const TIME_TOL: f64 = 2e-6;

/// Runs the solver on `p`, with landing tolerance `tol` (m).
pub fn solve<P: ShotProblem>(p: &mut Budgeted<P>, tol: f64) -> SolverOutput {
    solve_from(p, tol, &[], None)
}

/// A frontier point or kink of one solve, with the partials of its constraints: where a solve
/// of a neighbouring target starts its own (see [`solve_seeded`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seed {
    /// The frontier's kind there; for a kink, the kind it is solved as.
    kind: Kind,
    /// What it is.
    at: SeedAt,
    /// Spin, rad/s.
    w: f64,
    /// Speed (m/s) and elevation (rad).
    z: [f64; 2],
    /// Partials of the landing's miss (m) and the clearance (m) in speed, elevation and spin:
    /// `d[i][j]` of constraint `i` in variable `j`.
    d: [[f64; 3]; 2],
}

impl Seed {
    /// This seed for a target `shift` m farther from the contact whose net is `lift` m
    /// higher where the shot crosses it (a neighbour's seed for this target): its point moved
    /// by its partials so that the landing moves by `shift` and the clearance by `lift`
    /// (Newton's first step on the change of target, which the seeded solves' spin moves
    /// leave out). Kinks stay: their spin is where they are looked up.
    pub(crate) fn retargeted(mut self, shift: f64, lift: f64) -> Seed {
        let d = self.d;
        let dz = match (self.at, self.kind) {
            (SeedAt::Frontier, Kind::Net) => {
                let det = d[0][0] * d[1][1] - d[0][1] * d[1][0];
                [
                    (d[1][1] * shift - d[0][1] * lift) / det,
                    (d[0][0] * lift - d[1][0] * shift) / det,
                ]
            }
            (SeedAt::Frontier, Kind::SpeedMax) => [0.0, shift / d[0][1]],
            (SeedAt::Frontier, Kind::AlphaMin) | (SeedAt::Top, _) => [shift / d[0][0], 0.0],
            (SeedAt::Kink | SeedAt::Polish(_), _) => [0.0, 0.0],
        };
        if dz[0].is_finite() && dz[1].is_finite() {
            self.z = [self.z[0] + dz[0], self.z[1] + dz[1]];
        }
        self
    }
}

/// What a [`Seed`] holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SeedAt {
    /// A frontier point.
    Frontier,
    /// A kink: full speed and the net both limiting.
    Kink,
    /// A spin without a frontier because the top of its landing curve (while no spin had a
    /// frontier) passes below the net: `z` the top's speed and elevation, `d[0][0]` its
    /// landing's slope in speed.
    Top,
    /// The exact polish of a winner freeing these variables: `z` the exact solution's speed
    /// and elevation less the coarse winner's, `d[0][2]` its spin's (the coarse model's
    /// offset from the exact flight there, which a neighbour's differs from by little).
    Polish(Free),
}

/// [`solve`], whose frontier and kink solves start from `seeds` (a neighbouring target's,
/// same contact and bounds) where one lies near in spin: Newton's method on the landing (and
/// the clearance, where the net limits) from the seed, its Jacobian the seed's partials
/// updated by Broyden's rule on each flight; the regular solves where that fails. The
/// frontier points and kinks this solve found, with their partials, are pushed onto `found`.
pub fn solve_seeded<P: ShotProblem>(
    p: &mut Budgeted<P>,
    tol: f64,
    seeds: &[Seed],
    found: &mut alloc::vec::Vec<Seed>,
) -> SolverOutput {
    solve_from(p, tol, seeds, Some(found))
}

/// The solver, with seeds to start from and, if `found`, collecting its own.
fn solve_from<P: ShotProblem>(
    p: &mut Budgeted<P>,
    tol: f64,
    seeds: &[Seed],
    found: Option<&mut alloc::vec::Vec<Seed>>,
) -> SolverOutput {
    let mut none = alloc::vec::Vec::new();
    let seeding = found.is_some();
    let mut s = Fast {
        p,
        seeds,
        seeding,
        found: found.unwrap_or(&mut none),
        eps: tol * PRECISION,
        iterations: 0,
        warm: None,
        warm_kind: None,
        cache: alloc::vec::Vec::new(),
        best: None,
        top: Top::Unknown,
        top_shown: false,
        only_tops: true,
    };
    let run = s.run();
    SolverOutput::finish(run, s.best, s.iterations)
}

/// Which constraint limits the fastest shot at a given spin.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Full speed; the net is not in the way.
    SpeedMax,
    /// The lowest elevation still goes long at full speed: speed is reduced.
    AlphaMin,
    /// The net limits speed: the ball clears it exactly.
    Net,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Model {
    Coarse,
    Exact,
}

/// A frontier point.
#[derive(Clone, Copy, Debug)]
struct Point {
    w: f64,
    e: Eval,
    kind: Kind,
    /// One-sided slope dT/dω (s per rad/s), once [`Fast::sloped`] has computed it.
    slope: Option<f64>,
    /// The variables the exact polish solves for (the rest stay at their coarse values).
    free: Free,
}

/// Free variables of the exact polish: one for the landing equation alone, two when the net
/// constraint is active too.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Free {
    /// Elevation (full speed, spin fixed).
    Alpha,
    /// Speed (lowest elevation, spin fixed).
    Speed,
    /// Spin (full speed and lowest elevation: the speed/elevation kink).
    Spin,
    /// Speed and elevation (net-limited, spin fixed).
    SpeedAlpha,
    /// Elevation and spin (full speed, net-limited: the speed/net kink).
    AlphaSpin,
    /// Speed and spin (lowest elevation, net-limited: the elevation/net kink).
    SpeedSpin,
}

impl Free {
    fn of(kind: Kind) -> Free {
        match kind {
            Kind::SpeedMax => Free::Alpha,
            Kind::AlphaMin => Free::Speed,
            Kind::Net => Free::SpeedAlpha,
        }
    }

    fn vars(self) -> &'static [usize] {
        match self {
            Free::Alpha => &[1],
            Free::Speed => &[0],
            Free::Spin => &[2],
            Free::SpeedAlpha => &[0, 1],
            Free::AlphaSpin => &[1, 2],
            Free::SpeedSpin => &[0, 2],
        }
    }
}

/// Outcome of the search for the low elevation root at fixed `(v, ω)`.
enum LowRoot {
    Root(Eval),
    LongAtMin,
    Short,
}

type R<T> = Result<T, OutOfBudget>;

struct Fast<'a, P: ShotProblem> {
    p: &'a mut Budgeted<P>,
    /// A neighbouring target's net-limited frontier points.
    seeds: &'a [Seed],
    /// Whether this solve collects its seeds (for a plan's next target).
    seeding: bool,
    /// This solve's, for the next target.
    found: &'a mut alloc::vec::Vec<Seed>,
    eps: f64,
    iterations: u32,
    /// Last frontier solution `(v, α)`: the warm start for the next spin.
    warm: Option<(f64, f64)>,
    /// Last frontier solution with its kind and spin.
    warm_kind: Option<(f64, f64, Kind, f64)>,
    /// Frontier points with slopes already computed: `(ω, slope step, point, whether taking
    /// it sets the warm start)`.
    cache: alloc::vec::Vec<(f64, f64, Option<Point>, bool)>,
    best: Option<Eval>,
    /// What the spins tried so far showed of the top of their landing curves.
    top: Top,
    /// Whether the last frontier solve found its spin's curve top below the net.
    top_shown: bool,
    /// Whether every spin without a frontier so far had its curve top below the net.
    only_tops: bool,
}

/// Whether the spins tried so far had a frontier, or none because the top of their landing
/// curve (the highest elevation, which clears the net most) passes below the net.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Top {
    /// No spin tried yet, or none whose curve top was looked at first.
    Unknown,
    /// Some spin had a frontier.
    Frontier,
    /// No spin had a frontier yet, and the last spin's curve top, at this speed `v` (m/s) and
    /// slope of the landing in speed `k` (m per m/s), passed below the net: the next spin
    /// looks there first.
    Below { v: f64, k: f64 },
}

impl<P: ShotProblem> Fast<'_, P> {
    fn bounds(&self) -> [Range; 3] {
        self.p.bounds()
    }

    fn eval(&mut self, m: Model, z: [f64; 3]) -> R<Option<Eval>> {
        match m {
            Model::Coarse => self.p.evaluate_coarse(z),
            Model::Exact => self.p.evaluate(z),
        }
    }

    fn eps_of(&self, m: Model) -> f64 {
        match m {
            Model::Coarse => COARSE_EPS.max(self.eps),
            Model::Exact => self.eps,
        }
    }

    fn run(&mut self) -> R<Termination> {
        // A neighbour whose curve tops all passed below the net: look at the tops first.
        if let Some(s) = self.seeds.iter().find(|s| s.at == SeedAt::Top) {
            self.top = Top::Below {
                v: s.z[0],
                k: s.d[0][0],
            };
        }
        let Some(point) = self.search()? else {
            if self.only_tops && matches!(self.top, Top::Below { .. }) {
                // Every spin tried has a landing curve whose top passes below the net.
                self.p.prove_net_blocks();
            }
            return Ok(Termination::Infeasible);
        };
        self.iterations += 1;
        if let Some(e) = self.polish(&point)? {
            keep_best(&mut self.best, e);
        } else {
            // The polish missed (a kink where the models disagree): solve the frontier at
            // this spin on the exact model.
            self.warm = Some((point.e.z[0], point.e.z[1]));
            self.warm_kind = None;
            if let Some(p) = self.frontier(Model::Exact, point.w)? {
                keep_best(&mut self.best, p.e);
            }
        }
        Ok(Termination::found(&self.best))
    }
}
