//! `fast`: our solver, exact and quick.
//!
//! **Exact**: the returned shot is a real flight with the simulation's own integrator and
//! step, on target to a hundredth of the tolerance, clearing the net by the margin.
//!
//! **Quick**: it searches on a cheap model of the same physics (RK4 at 1/15 s: a quarter of
//! the force evaluations of Heun at 1/120 s, and within a fraction of a millimetre of it),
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
//! (finite differences of the frontier, warm-started): if the slopes at the bounds both point
//! outwards the better bound wins; otherwise a bracket `T'(a) < 0 < T'(b)` is shrunk by secant
//! steps on `T'` where the frontier kind is the same at both ends, and by regula falsi on the
//! switching function (clearance, or long-at-`α_min`) where the kinds differ, which puts the
//! step right on the kink where the optimum usually sits.

use super::{keep_best, Eval, OutOfBudget, Range, ShotProblem, SolverOutput, Termination};
use crate::math;

/// Exact-model root precision as a fraction of the request's tolerance.
const PRECISION: f64 = 0.01;
/// Coarse-model root precision, m.
const COARSE_EPS: f64 = 1e-5;
/// Net clearance aimed at when the net constraint is active, m (just above zero, so rounding
/// never leaves the ball under the required height).
const NET_EPS: f64 = 1e-5;
/// Most flights one net solve may take before it gives up on that spin.
const NET_SOLVE_FLIGHTS: u32 = 60;
/// Most frontier points remembered.
const CACHE: usize = 64;
/// Spin step of the frontier slope, rad/s.
const DW: f64 = 0.5;
/// Iterations of the spin bracket at most.
const OUTER_ITERS: u32 = 14;
/// Spin resolution of the bracket, rad/s.
const SPIN_TOL: f64 = 0.05;
/// The bracket stops once the frontier time cannot vary by more than this inside it, s.
const TIME_TOL: f64 = 2e-6;

/// Runs the solver on `p`, with landing tolerance `tol` (m).
pub fn solve<P: ShotProblem>(p: &mut P, tol: f64) -> SolverOutput {
    let mut s = Fast {
        p,
        eps: tol * PRECISION,
        iterations: 0,
        warm: None,
        warm_kind: None,
        cache: alloc::vec::Vec::new(),
        best: None,
    };
    let termination = match s.run() {
        Ok(t) => t,
        Err(OutOfBudget) => Termination::FlightBudget,
    };
    SolverOutput {
        best: s.best,
        iterations: s.iterations,
        termination,
    }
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
    /// One-sided slope dT/dω (s per rad/s).
    slope: f64,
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
    p: &'a mut P,
    eps: f64,
    iterations: u32,
    /// Last frontier solution `(v, α)`: the warm start for the next spin.
    warm: Option<(f64, f64)>,
    /// Last frontier solution with its kind and spin.
    warm_kind: Option<(f64, f64, Kind, f64)>,
    /// Frontier points with slopes already computed: `(ω, slope step, point)`.
    cache: alloc::vec::Vec<(f64, f64, Option<Point>)>,
    best: Option<Eval>,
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
        let Some(point) = self.search()? else {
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
        Ok(if self.best.is_some() {
            Termination::Converged
        } else {
            Termination::Infeasible
        })
    }

    /// The coarse-model minimiser of the frontier time over spin.
    ///
    /// Zero spin is a breakpoint: the spin-dependent drag grows like `|ω|` near zero, so the
    /// frontier time has a kink there; each side is searched on its own.
    fn search(&mut self) -> R<Option<Point>> {
        let wb = self.bounds()[2];
        if wb.width() == 0.0 {
            self.iterations += 1;
            return self.frontier(Model::Coarse, wb.min);
        }
        let mut best: Option<Point> = None;
        if wb.min < 0.0 && wb.max > 0.0 {
            self.search_piece(Range::new(0.0, wb.max), &mut best)?;
            self.search_piece(Range::new(wb.min, 0.0), &mut best)?;
        } else {
            self.search_piece(wb, &mut best)?;
        }
        Ok(best)
    }

    /// Minimises the frontier time over spins in `piece`, recording the best point.
    ///
    /// `T` is taken to be unimodal over a piece (the optimality tests check this against a
    /// brute-force search), so an end whose slope points out of the piece is its minimum,
    /// and the end at zero spin, shared by both pieces, is looked at first.
    fn search_piece(&mut self, piece: Range, best: &mut Option<Point>) -> R<()> {
        let zero_first = piece.max == 0.0;
        let first = if zero_first { piece.max } else { piece.min };
        let second = if zero_first { piece.min } else { piece.max };
        let p1 = self.sloped(first, piece, best)?;
        let outwards = |p: &Point, at_max: bool| if at_max { p.slope < 0.0 } else { p.slope > 0.0 };
        if let Some(p) = &p1 {
            if outwards(p, zero_first) {
                return Ok(());
            }
        }
        let p2 = self.sloped(second, piece, best)?;
        if let Some(p) = &p2 {
            if outwards(p, !zero_first) {
                return Ok(());
            }
        }
        let (mut a, mut b) = if zero_first { (p2, p1) } else { (p1, p2) };
        if a.is_none() || b.is_none() {
            // Find the feasible part of the piece from a feasible point.
            let inner = match (a, b) {
                (Some(p), _) | (_, Some(p)) => Some(p),
                _ => {
                    let mut found = None;
                    for u in [0.5, 0.25, 0.75] {
                        if let Some(p) = self.sloped(piece.at(u), piece, best)? {
                            found = Some(p);
                            break;
                        }
                    }
                    found
                }
            };
            let Some(inner) = inner else {
                return Ok(());
            };
            if a.is_none() {
                a = self.feasible_edge(piece.min, inner, piece, best)?;
            }
            if b.is_none() {
                b = self.feasible_edge(piece.max, inner, piece, best)?;
            }
        }
        let (Some(mut a), Some(mut b)) = (a, b) else {
            return Ok(());
        };
        if !(a.slope < 0.0 && b.slope > 0.0) {
            // Slopes point outwards (or T is monotone): the better end, already recorded.
            return Ok(());
        }
        let mut side = 0i8;
        let (mut ga, mut gb) = (a.slope, b.slope);
        for _ in 0..OUTER_ITERS {
            // Stop when the time cannot vary by more than TIME_TOL inside the bracket.
            if b.w - a.w <= SPIN_TOL || (b.w - a.w) * a.slope.abs().max(b.slope.abs()) < TIME_TOL {
                break;
            }
            self.iterations += 1;
            if a.kind != b.kind {
                // The minimum sits on the kink where the limiting constraint changes.
                return self.kink(&a, &b, best);
            }
            let span = b.w - a.w;
            let w = if ga != gb {
                a.w - ga * span / (gb - ga)
            } else {
                a.w + 0.5 * span
            }
            .max(a.w + 0.02 * span)
            .min(b.w - 0.02 * span);
            let Some(m) = self.sloped(w, piece, best)? else {
                break;
            };
            if m.slope < 0.0 {
                a = m;
                ga = m.slope;
                if side == -1 {
                    gb *= 0.5;
                }
                side = -1;
            } else {
                b = m;
                gb = m.slope;
                if side == 1 {
                    ga *= 0.5;
                }
                side = 1;
            }
        }
        Ok(())
    }

    /// Between an infeasible spin `from` and a feasible point `inner`: bisection for the
    /// feasible point nearest to `from`.
    fn feasible_edge(
        &mut self,
        from: f64,
        inner: Point,
        piece: Range,
        best: &mut Option<Point>,
    ) -> R<Option<Point>> {
        let (mut bad, mut good) = (from, inner);
        for _ in 0..8 {
            let w = 0.5 * (bad + good.w);
            match self.sloped(w, piece, best)? {
                Some(p) => good = p,
                None => bad = w,
            }
        }
        Ok(Some(good))
    }

    /// Frontier point at `w` with its slope on the side inside `piece`; records the best.
    fn sloped(&mut self, w: f64, piece: Range, best: &mut Option<Point>) -> R<Option<Point>> {
        let step = if w + DW <= piece.max { DW } else { -DW };
        if let Some(&(_, _, p)) = self.cache.iter().find(|c| c.0 == w && c.1 == step) {
            return Ok(p);
        }
        let p = self.sloped_uncached(w, step, best)?;
        if self.cache.len() < CACHE {
            self.cache.push((w, step, p));
        }
        Ok(p)
    }

    fn sloped_uncached(&mut self, w: f64, step: f64, best: &mut Option<Point>) -> R<Option<Point>> {
        let cached = self.cache.iter().find(|c| c.0 == w).and_then(|c| c.2);
        let mut p = match cached {
            Some(p) => p,
            None => match self.frontier(Model::Coarse, w)? {
                Some(p) => p,
                None => return Ok(None),
            },
        };
        self.warm = Some((p.e.z[0], p.e.z[1]));
        self.warm_kind = Some((p.e.z[0], p.e.z[1], p.kind, w));
        let q = self.frontier(Model::Coarse, w + step)?;
        self.warm = Some((p.e.z[0], p.e.z[1]));
        p.slope = match q {
            Some(q) => {
                if best.is_none_or(|b| q.e.time < b.e.time) {
                    *best = Some(q);
                }
                (q.e.time - p.e.time) / step
            }
            // The neighbour is infeasible: treat the slope as pointing away from it.
            None => -step,
        };
        if best.is_none_or(|b| p.e.time < b.e.time) {
            *best = Some(p);
        }
        Ok(Some(p))
    }

    /// The fastest on-target, net-clearing shot with spin `w`, if any.
    fn frontier(&mut self, m: Model, w: f64) -> R<Option<Point>> {
        let [vb, ab, _] = self.bounds();
        // Next to a net-limited spin the frontier is most likely net-limited too: go straight
        // to the net solve from the neighbour's solution; it is the frontier if it needs no
        // more than full speed.
        let near = 0.02 * self.bounds()[2].width() + 1.0;
        if let Some((v, a, Kind::Net, _)) = self.warm_kind.filter(|k| math::abs(k.3 - w) <= near) {
            if let Some(e) = self.net_solve(m, w, None, (a, v))? {
                if e.z[0] < vb.max && e.z[1] > ab.min {
                    let p = Point {
                        w,
                        e,
                        kind: Kind::Net,
                        slope: f64::NAN,
                        free: Free::SpeedAlpha,
                    };
                    self.warm = Some((e.z[0], e.z[1]));
                    self.warm_kind = Some((e.z[0], e.z[1], Kind::Net, w));
                    return Ok(Some(p));
                }
            }
        }
        let guess = match self.warm {
            Some((_, a)) => a,
            None => self.vacuum_guess(vb.max),
        };
        let root = self.low_root(m, vb.max, w, guess)?;
        let point = |e: Eval, kind| Point {
            w,
            e,
            kind,
            slope: f64::NAN,
            free: Free::of(kind),
        };
        // The lowest elevation with a speed in bounds (full speed, or α_min), then up the
        // landing curve to the net if the net is in the way.
        let start = match root {
            LowRoot::Root(e) => Some((e, Kind::SpeedMax)),
            LowRoot::LongAtMin => {
                let warm_v = self.warm.map(|(v, _)| v);
                self.speed_root(m, ab.min, w, warm_v)?
                    .map(|e| (e, Kind::AlphaMin))
            }
            LowRoot::Short => None,
        };
        let found = match start {
            Some((e, kind)) if e.clears() => Some(point(e, kind)),
            Some((e, _)) => {
                let lo = e.clearance.map(|c| (e.z[1], c - NET_EPS, e.z[0]));
                let guess = self
                    .parabola_guess(&e)
                    .map(|(v, a)| (a, v))
                    .unwrap_or((e.z[1] + 0.05, e.z[0]));
                self.net_solve(m, w, lo, guess)?
                    .map(|n| point(n, Kind::Net))
            }
            None => None,
        };
        if let Some(p) = found {
            self.warm = Some((p.e.z[0], p.e.z[1]));
            self.warm_kind = Some((p.e.z[0], p.e.z[1], p.kind, w));
        }
        Ok(found)
    }

    /// Drag-free low-trajectory elevation for speed `v` as a first guess (rad).
    fn vacuum_guess(&self, v: f64) -> f64 {
        let ab = self.bounds()[1];
        let x = self.p.target();
        let g = 9.81;
        // A typical 1 m contact height: the guess only has to start the secant iteration.
        let h = 1.0;
        let v2 = v * v;
        let disc = v2 * v2 - g * (g * x * x - 2.0 * h * v2);
        let a = if disc >= 0.0 && x > 0.0 {
            libm::atan((v2 - math::sqrt(disc)) / (g * x))
        } else {
            0.5
        };
        ab.clamp(a + 0.01)
    }

    /// The lowest elevation at which `(v, ·, w)` lands on the target.
    fn low_root(&mut self, m: Model, v: f64, w: f64, guess: f64) -> R<LowRoot> {
        let ab = self.bounds()[1];
        let target = self.p.target();
        let eps = self.eps_of(m);
        let Some(e0) = self.eval(m, [v, ab.min, w])? else {
            return Ok(LowRoot::LongAtMin);
        };
        let m0 = e0.miss(target);
        if math::abs(m0) <= eps {
            return Ok(LowRoot::Root(e0));
        }
        if m0 > 0.0 {
            return Ok(LowRoot::LongAtMin);
        }
        if ab.width() == 0.0 {
            return Ok(LowRoot::Short);
        }
        // Walk up from α_min with secant predictions until the target is bracketed.
        let (mut lo, mut flo) = (ab.min, m0);
        let mut x = if guess > ab.min { guess } else { ab.at(0.1) };
        for _ in 0..30 {
            let Some(e) = self.eval(m, [v, x, w])? else {
                let r =
                    self.regula_falsi(m, lo, flo, x, f64::INFINITY, |s, a| s.eval(m, [v, a, w]))?;
                return Ok(r.map_or(LowRoot::Short, LowRoot::Root));
            };
            let mx = e.miss(target);
            if math::abs(mx) <= eps {
                return Ok(LowRoot::Root(e));
            }
            if mx > 0.0 {
                let r = self.regula_falsi(m, lo, flo, x, mx, |s, a| s.eval(m, [v, a, w]))?;
                return Ok(r.map_or(LowRoot::Short, LowRoot::Root));
            }
            if mx <= flo {
                // Past the peak of range: the peak lies in [lo, x].
                let r = match self.peak(m, v, w, lo, x)? {
                    Some((xp, ep)) => {
                        let mp = ep.miss(target);
                        Some(
                            self.regula_falsi(m, lo, flo, xp, mp, |s, a| s.eval(m, [v, a, w]))?
                                .unwrap_or(ep),
                        )
                    }
                    None => None,
                };
                return Ok(r.map_or(LowRoot::Short, LowRoot::Root));
            }
            if x >= ab.max {
                return Ok(LowRoot::Short);
            }
            let slope = (mx - flo) / (x - lo);
            let step = (-mx / slope).min(0.35);
            lo = x;
            flo = mx;
            x = (x + step * 1.1).min(ab.max);
        }
        Ok(LowRoot::Short)
    }

    /// Golden-section search for the elevation of longest range in `[a, b]`; returns a point
    /// whose range passes the target, if the peak does.
    fn peak(&mut self, m: Model, v: f64, w: f64, mut a: f64, mut b: f64) -> R<Option<(f64, Eval)>> {
        const G: f64 = 0.381_966_011_250_105_1;
        let target = self.p.target();
        let f = |s: &mut Self, x: f64| -> R<(f64, Option<Eval>)> {
            Ok(match s.eval(m, [v, x, w])? {
                Some(e) => (e.miss(target), Some(e)),
                None => (f64::INFINITY, None),
            })
        };
        let mut x1 = a + G * (b - a);
        let mut x2 = b - G * (b - a);
        let (mut f1, mut e1) = f(self, x1)?;
        let (mut f2, mut e2) = f(self, x2)?;
        for _ in 0..12 {
            if f1 > 0.0 {
                return Ok(e1.map(|e| (x1, e)));
            }
            if f2 > 0.0 {
                return Ok(e2.map(|e| (x2, e)));
            }
            if b - a < 1e-4 {
                break;
            }
            if f1 >= f2 {
                b = x2;
                x2 = x1;
                f2 = f1;
                e2 = e1;
                x1 = a + G * (b - a);
                (f1, e1) = f(self, x1)?;
            } else {
                a = x1;
                x1 = x2;
                f1 = f2;
                e1 = e2;
                x2 = b - G * (b - a);
                (f2, e2) = f(self, x2)?;
            }
        }
        Ok(None)
    }

    /// The speed at which elevation `a` lands on the target with spin `w`, if one in the
    /// speed bounds does (range grows with speed).
    fn speed_root(&mut self, m: Model, a: f64, w: f64, warm: Option<f64>) -> R<Option<Eval>> {
        let vb = self.bounds()[0];
        let target = self.p.target();
        let eps = self.eps_of(m);
        // A warm start that already brackets saves the evaluation of one end.
        if let Some(v) = warm.filter(|v| *v > vb.min && *v < vb.max) {
            if let Some(e) = self.eval(m, [v, a, w])? {
                let mv = e.miss(target);
                if math::abs(mv) <= eps {
                    return Ok(Some(e));
                }
                if mv > 0.0 {
                    if let Some(e_lo) = self.eval(m, [vb.min, a, w])? {
                        let m_lo = e_lo.miss(target);
                        if m_lo > 0.0 {
                            return Ok(None);
                        }
                        return self
                            .regula_falsi(m, vb.min, m_lo, v, mv, |s, x| s.eval(m, [x, a, w]));
                    }
                    return Ok(None);
                }
                let m_hi = self
                    .eval(m, [vb.max, a, w])?
                    .map_or(f64::INFINITY, |e| e.miss(target));
                return self.regula_falsi(m, v, mv, vb.max, m_hi, |s, x| s.eval(m, [x, a, w]));
            }
        }
        let Some(e_lo) = self.eval(m, [vb.min, a, w])? else {
            return Ok(None);
        };
        let m_lo = e_lo.miss(target);
        if math::abs(m_lo) <= eps {
            return Ok(Some(e_lo));
        }
        if m_lo > 0.0 {
            return Ok(None);
        }
        let m_hi = self
            .eval(m, [vb.max, a, w])?
            .map_or(f64::INFINITY, |e| e.miss(target));
        self.regula_falsi(m, vb.min, m_lo, vb.max, m_hi, |s, v| s.eval(m, [v, a, w]))
    }

    /// Illinois regula falsi for `miss(x) = 0` on `[lo, hi]` with `f(lo) < 0 < f(hi)`.
    #[allow(clippy::too_many_arguments)]
    fn regula_falsi(
        &mut self,
        m: Model,
        lo: f64,
        flo: f64,
        hi: f64,
        fhi: f64,
        mut eval: impl FnMut(&mut Self, f64) -> R<Option<Eval>>,
    ) -> R<Option<Eval>> {
        let target = self.p.target();
        let eps = self.eps_of(m);
        let mut b = Bracket::new(lo, flo, hi, fhi);
        for _ in 0..60 {
            let x = b.next();
            let mx = match eval(self, x)? {
                Some(e) => {
                    let mx = e.miss(target);
                    if math::abs(mx) <= eps {
                        return Ok(Some(e));
                    }
                    mx
                }
                None => f64::INFINITY,
            };
            b.update(x, mx);
            if b.hi - b.lo <= 1e-14 * (1.0 + math::abs(b.hi)) {
                break;
            }
        }
        Ok(None)
    }

    /// `(v, α)` of the drag-free parabola from the contact point through the required height
    /// over the net and the target, with gravity replaced by the effective downward
    /// acceleration (gravity, drag, Magnus lumped) that makes such a parabola land where the
    /// flight `e` did.
    fn parabola_guess(&self, e: &Eval) -> Option<(f64, f64)> {
        let geo = self.p.geometry()?;
        let (h0, dn, hn) = (geo.height, geo.net_distance, geo.net_height + NET_EPS);
        let x = self.p.target();
        let [v, a, _] = e.z;
        let c = v * math::cos(a);
        if !(c > 0.0 && e.distance > 0.0 && dn > 0.0 && dn < x) {
            return None;
        }
        let t = e.distance / c;
        let g_eff = 2.0 * (h0 + v * math::sin(a) * t) / (t * t);
        let kk = (-h0 - x * (hn - h0) / dn) / (x * (dn - x));
        let tt = (hn - h0 + kk * dn * dn) / dn;
        if !(g_eff > 0.0 && kk > 0.0) {
            return None;
        }
        let v2 = g_eff * (1.0 + tt * tt) / (2.0 * kk);
        Some((math::sqrt(v2), libm::atan(tt)))
    }

    /// The speed that lands elevation `a` on the target at spin `w`: secant steps from the
    /// guess `v0` (with slope `k` m per m/s when known), falling back to the bracketing
    /// [`Fast::speed_root`]. Range grows with speed, so the root is unique.
    fn speed_root_near(
        &mut self,
        m: Model,
        a: f64,
        w: f64,
        v0: f64,
        k: Option<f64>,
    ) -> R<Option<(Eval, f64)>> {
        let vb = self.bounds()[0];
        let target = self.p.target();
        let eps = self.eps_of(m);
        let v0 = vb.clamp(v0);
        if let Some(mut e) = self.eval(m, [v0, a, w])? {
            let (mut x, mut f) = (v0, e.miss(target));
            let mut k = k
                .filter(|k| *k > 0.0)
                .unwrap_or_else(|| 2.0 * e.distance / v0.max(1.0));
            for _ in 0..6 {
                if math::abs(f) <= eps {
                    return Ok(Some((e, k)));
                }
                let xn = vb.clamp(x - f / k);
                if xn == x {
                    // Pinned on a speed bound that the root lies beyond.
                    return Ok(None);
                }
                let Some(en) = self.eval(m, [xn, a, w])? else {
                    break;
                };
                let fnew = en.miss(target);
                let kn = (fnew - f) / (xn - x);
                if kn.is_nan() || kn <= 0.0 {
                    break;
                }
                (x, f, k, e) = (xn, fnew, kn, en);
            }
        }
        Ok(self
            .speed_root(m, a, w, None)?
            .map(|e| (e, 2.0 * e.distance / e.z[0].max(1.0))))
    }

    /// The fastest point of the landing curve at spin `w` that clears the net exactly.
    ///
    /// Along the landing curve parameterised by elevation (each elevation has one landing
    /// speed), both the clearance at the net and the flight time grow with elevation, on the
    /// low and the high (lob) side of the peak alike, so the fastest net-clearing shot is
    /// the lowest elevation whose clearance is `NET_EPS`: regula falsi on it. `lo` is a known
    /// elevation below it (with its clearance and speed), `guess` a first elevation and speed.
    fn net_solve(
        &mut self,
        m: Model,
        w: f64,
        lo: Option<(f64, f64, f64)>,
        guess: (f64, f64),
    ) -> R<Option<Eval>> {
        let ab = self.bounds()[1];
        let g = |e: &Eval| e.clearance.map(|c| c - NET_EPS);
        let budget_start = self.p.flights();
        let mut lo = lo;
        let mut hi: Option<(f64, f64, f64, Eval)> = None;
        let mut prev: Option<(f64, f64)> = lo.map(|l| (l.0, l.1));
        let mut x = match lo {
            Some(l) if guess.0 <= l.0 => ab.clamp(l.0 + 0.05),
            _ => ab.clamp(guess.0),
        };
        let mut vg = guess.1;
        let mut k = None;
        let mut side = 0i8;
        for _ in 0..16 {
            if self.p.flights() - budget_start > NET_SOLVE_FLIGHTS {
                return Ok(None);
            }
            let Some((e, kn)) = self.speed_root_near(m, x, w, vg, k)? else {
                // No speed in the bounds lands this elevation on the target: look lower.
                match lo {
                    Some(l) if x - l.0 > 1e-9 => {
                        x = 0.5 * (l.0 + x);
                        continue;
                    }
                    _ => return Ok(None),
                }
            };
            k = Some(kn);
            vg = e.z[0];
            let Some(gx) = g(&e) else { return Ok(None) };
            if math::abs(gx) <= 0.5 * NET_EPS {
                return Ok(Some(e));
            }
            if gx < 0.0 {
                if x >= ab.max {
                    return Ok(None);
                }
                lo = Some((x, gx, e.z[0]));
                if side == -1 {
                    if let Some(h) = hi.as_mut() {
                        h.1 *= 0.5;
                    }
                }
                side = -1;
            } else {
                if x <= ab.min {
                    // Clears already at the lowest elevation.
                    return Ok(Some(e));
                }
                hi = Some((x, gx, e.z[0], e));
                if side == 1 {
                    if let Some(l) = lo.as_mut() {
                        l.1 *= 0.5;
                    }
                }
                side = 1;
            }
            let next = match (lo, hi) {
                (Some((xl, gl, _)), Some((xh, gh, _, _))) => {
                    let span = xh - xl;
                    if span < 1e-12 {
                        return Ok(hi.map(|h| h.3));
                    }
                    (xl - gl * span / (gh - gl))
                        .max(xl + 1e-3 * span)
                        .min(xh - 1e-3 * span)
                }
                _ => {
                    let slope = match prev {
                        Some((xp, gp)) if xp != x && gp != gx => (gx - gp) / (x - xp),
                        _ => 5.0,
                    };
                    let step = -gx / slope.max(0.5);
                    ab.clamp(x + step.clamp(-0.3, 0.3))
                }
            };
            prev = Some((x, gx));
            x = next;
        }
        Ok(hi.map(|h| h.3))
    }

    /// Solves the coarse winner's active constraints on the exact flight: Newton on the
    /// free variables with the coarse model's Jacobian, updated by Broyden on exact flights.
    fn polish(&mut self, p: &Point) -> R<Option<Eval>> {
        let b = self.bounds();
        let target = self.p.target();
        let vars = p.free.vars();
        let n = vars.len();
        let resid = |e: &Eval| -> Option<[f64; 2]> {
            match n {
                1 => Some([e.miss(target), 0.0]),
                _ => e.clearance.map(|c| [e.miss(target), c - NET_EPS]),
            }
        };
        let Some(fc) = resid(&p.e) else {
            return Ok(None);
        };
        let mut jac = [[1.0, 0.0], [0.0, 1.0]];
        for (j, &i) in vars.iter().enumerate() {
            let r = b[i];
            let mag = [1e-5 * (1.0 + p.e.z[0]), 1e-6, 1e-3][i];
            let h = if p.e.z[i] + mag <= r.max { mag } else { -mag };
            let mut z = p.e.z;
            z[i] += h;
            let Some(ep) = self.eval(Model::Coarse, z)? else {
                return Ok(None);
            };
            let Some(fp) = resid(&ep) else {
                return Ok(None);
            };
            jac[0][j] = (fp[0] - fc[0]) / h;
            jac[1][j] = if n == 2 { (fp[1] - fc[1]) / h } else { 0.0 };
        }
        let mut z = p.e.z;
        let Some(mut e) = self.eval(Model::Exact, z)? else {
            return Ok(None);
        };
        let Some(mut f) = resid(&e) else {
            return Ok(None);
        };
        for _ in 0..8 {
            if math::abs(f[0]) <= self.eps && e.clears() {
                return Ok(Some(e));
            }
            let dx = if n == 1 {
                if jac[0][0] == 0.0 {
                    return Ok(None);
                }
                [-f[0] / jac[0][0], 0.0]
            } else {
                let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
                if det == 0.0 || !det.is_finite() {
                    return Ok(None);
                }
                [
                    -(jac[1][1] * f[0] - jac[0][1] * f[1]) / det,
                    -(-jac[1][0] * f[0] + jac[0][0] * f[1]) / det,
                ]
            };
            let mut zn = z;
            for (j, &i) in vars.iter().enumerate() {
                if !b[i].contains_slack(z[i] + dx[j]) {
                    return Ok(None);
                }
                zn[i] = b[i].clamp(z[i] + dx[j]);
            }
            let Some(en) = self.eval(Model::Exact, zn)? else {
                return Ok(None);
            };
            let Some(fnew) = resid(&en) else {
                return Ok(None);
            };
            let s: [f64; 2] =
                core::array::from_fn(|j| if j < n { zn[vars[j]] - z[vars[j]] } else { 0.0 });
            let ss = s[0] * s[0] + s[1] * s[1];
            if ss == 0.0 {
                return Ok(None);
            }
            let y = [fnew[0] - f[0], fnew[1] - f[1]];
            for r in 0..n {
                let js = jac[r][0] * s[0] + jac[r][1] * s[1];
                for c in 0..n {
                    jac[r][c] += (y[r] - js) * s[c] / ss;
                }
            }
            z = zn;
            f = fnew;
            e = en;
        }
        Ok(None)
    }

    /// The frontier on the kink between `a` and `b` (different kinds): regula falsi in spin
    /// on the switching function, whose zero is where both limiting constraints hold.
    fn kink(&mut self, a: &Point, b: &Point, best: &mut Option<Point>) -> R<()> {
        use Kind::*;
        let [vb, ab, _] = self.bounds();
        let (kind, free) = match (a.kind, b.kind) {
            (SpeedMax, AlphaMin) | (AlphaMin, SpeedMax) => (SpeedMax, Free::Spin),
            (SpeedMax, Net) | (Net, SpeedMax) => (SpeedMax, Free::AlphaSpin),
            _ => (AlphaMin, Free::SpeedSpin),
        };
        let pair = (a.kind, b.kind);
        // Switching value at w (sign: which side) and the frontier-candidate shot there.
        let switch = |s: &mut Self, w: f64, guess: f64| -> R<Option<(f64, Eval)>> {
            Ok(match pair {
                (SpeedMax, AlphaMin) | (AlphaMin, SpeedMax) => s
                    .eval(Model::Coarse, [vb.max, ab.min, w])?
                    .map(|e| (-e.miss(s.p.target()), e)),
                (SpeedMax, Net) | (Net, SpeedMax) => {
                    match s.low_root(Model::Coarse, vb.max, w, guess)? {
                        LowRoot::Root(e) => e.clearance.map(|c| (c - NET_EPS, e)),
                        _ => None,
                    }
                }
                _ => s
                    .speed_root(Model::Coarse, ab.min, w, Some(guess))?
                    .and_then(|e| e.clearance.map(|c| (c - NET_EPS, e))),
            })
        };
        let mut ends = [(a.w, a.e.z[1]), (b.w, b.e.z[1])];
        if kind == AlphaMin {
            ends = [(a.w, a.e.z[0]), (b.w, b.e.z[0])];
        }
        let (Some((sa, _)), Some((sb, _))) = (
            switch(self, ends[0].0, ends[0].1)?,
            switch(self, ends[1].0, ends[1].1)?,
        ) else {
            return Ok(());
        };
        if sa * sb > 0.0 {
            return Ok(());
        }
        let mut br = Bracket::new(a.w, sa, b.w, sb);
        let tol = if free == Free::Spin {
            COARSE_EPS
        } else {
            0.5 * NET_EPS
        };
        let mut guess = ends[0].1;
        for _ in 0..16 {
            let span = br.hi - br.lo;
            let w = br.next();
            let Some((sw, e)) = switch(self, w, guess)? else {
                return Ok(());
            };
            guess = if kind == AlphaMin { e.z[0] } else { e.z[1] };
            if math::abs(sw) <= tol || span < 1e-9 {
                if e.clears() && best.is_none_or(|b| e.time < b.e.time) {
                    *best = Some(Point {
                        w,
                        e,
                        kind,
                        slope: f64::NAN,
                        free,
                    });
                }
                return Ok(());
            }
            br.update(w, sw);
        }
        Ok(())
    }
}

/// A sign-change bracket `[lo, hi]` (values `flo`, `fhi`) for Illinois regula falsi.
struct Bracket {
    lo: f64,
    flo: f64,
    hi: f64,
    fhi: f64,
    side: i8,
}

impl Bracket {
    fn new(lo: f64, flo: f64, hi: f64, fhi: f64) -> Bracket {
        Bracket {
            lo,
            flo,
            hi,
            fhi,
            side: 0,
        }
    }

    /// The false-position point, kept 0.1 % of the span from the ends so an unbalanced
    /// bracket still shrinks (the midpoint while an end value is infinite).
    fn next(&self) -> f64 {
        let span = self.hi - self.lo;
        if self.fhi.is_finite() && self.flo.is_finite() {
            (self.lo - self.flo * span / (self.fhi - self.flo))
                .max(self.lo + 1e-3 * span)
                .min(self.hi - 1e-3 * span)
        } else {
            self.lo + 0.5 * span
        }
    }

    /// Moves the end whose value has the sign of `f` to `x`; when the same end moves twice in
    /// a row, halves the other end's value (the Illinois modification).
    fn update(&mut self, x: f64, f: f64) {
        if (f < 0.0) == (self.flo < 0.0) {
            self.lo = x;
            self.flo = f;
            if self.side == -1 {
                self.fhi *= 0.5;
            }
            self.side = -1;
        } else {
            self.hi = x;
            self.fhi = f;
            if self.side == 1 {
                self.flo *= 0.5;
            }
            self.side = 1;
        }
    }
}
