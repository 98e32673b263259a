//! Solves started from a neighbouring target's solution (a plan's): its frontier points and
//! kinks, with the partials of their constraints, as Newton's first guess and Jacobian.
//!
//! A plan's targets lie close together, so their frontiers at one spin differ by a little:
//! Newton's method from the neighbour's point converges in three to five flights where the
//! regular solves, bracketing from nothing, take ten to thirty. What it finds is the same
//! point (each constraint's root is unique where the regular solve looks for it: see each
//! function), to the same tolerances; where it does not converge quickly the regular solve
//! runs as without a seed.

use super::{Fast, Kind, Model, Point, Seed, SeedAt, NET_EPS, R, SEED_STEPS};
use crate::aim::{Eval, ShotProblem};
use crate::math;

/// Elevation (rad) and spin (rad/s) steps of a kink's partials: small, as the polish's own,
/// since the partials are the kink polish's Jacobian, whose error sets how far its first
/// Newton step lands from the target (with the frontier slope's steps, 1e-4 and 0.5, most
/// kink polishes of the benchmark plan took four exact flights; with these, two or three).
const KINK_DA: f64 = 1e-6;
const KINK_DW: f64 = 1e-3;

/// Solves `jac · dx = −f`; `None` if singular.
fn newton_step(jac: &[[f64; 2]; 2], f: [f64; 2]) -> Option<[f64; 2]> {
    let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
    let dx = [
        -(jac[1][1] * f[0] - jac[0][1] * f[1]) / det,
        -(-jac[1][0] * f[0] + jac[0][0] * f[1]) / det,
    ];
    (dx[0].is_finite() && dx[1].is_finite()).then_some(dx)
}

/// Broyden's update of `jac` after a step `sx` changed the residuals by `y`.
fn broyden(jac: &mut [[f64; 2]; 2], sx: [f64; 2], y: [f64; 2]) {
    let ss = sx[0] * sx[0] + sx[1] * sx[1];
    if ss > 0.0 {
        for r in 0..2 {
            let js = jac[r][0] * sx[0] + jac[r][1] * sx[1];
            for c in 0..2 {
                jac[r][c] += (y[r] - js) * sx[c] / ss;
            }
        }
    }
}

impl<P: ShotProblem> Fast<'_, P> {
    /// How far in spin (rad/s) a neighbour's seed serves: a tenth of the spin bounds, and a
    /// little.
    fn seed_reach(&self) -> f64 {
        0.1 * self.bounds()[2].width() + 1.0
    }

    /// The frontier seed nearest spin `w` (within [`Fast::seed_reach`]), on the search model
    /// only (the seeds' partials are its own).
    pub(super) fn seed_near(&self, m: Model, w: f64) -> Option<Seed> {
        let reach = self.seed_reach();
        if m != Model::Coarse {
            return None;
        }
        self.seeds
            .iter()
            .filter(|s| s.at == SeedAt::Frontier && math::abs(s.w - w) <= reach)
            .min_by(|a, b| math::abs(a.w - w).total_cmp(&math::abs(b.w - w)))
            .copied()
    }

    /// Newton's method with Broyden's updates on two launch coordinates `u` (the launch
    /// `at(u)`, `None` outside the bounds) for the landing on the target and the clearance at
    /// `NET_EPS`, from `u` with Jacobian `jac` (rows: miss, clearance; columns: `u`'s). A step
    /// that does not shrink the residuals by 0.3 at least is not taken: its flight updates
    /// the Jacobian and the step is retried from the point before (twice at most: the seed
    /// is too far). `None` then, when a step leaves the bounds, a flight has no clearance, or
    /// after [`SEED_STEPS`] flights.
    fn newton_net(
        &mut self,
        m: Model,
        mut u: [f64; 2],
        mut jac: [[f64; 2]; 2],
        at: impl Fn([f64; 2]) -> Option<[f64; 3]>,
    ) -> R<Option<(Eval, [[f64; 2]; 2])>> {
        let target = self.p.target();
        let eps = self.eps_of(m);
        let size = |f: [f64; 2]| math::abs(f[0]) + math::abs(f[1]);
        // The last point taken and its residuals.
        let mut taken: Option<([f64; 2], [f64; 2])> = None;
        let mut retries = 0;
        for _ in 0..SEED_STEPS {
            let Some(z) = at(u) else { return Ok(None) };
            let Some(e) = self.eval(m, z)? else {
                return Ok(None);
            };
            let Some(c) = e.clearance else {
                return Ok(None);
            };
            let f = [e.miss(target), c - NET_EPS];
            if math::abs(f[0]) <= eps && math::abs(f[1]) <= 0.5 * NET_EPS {
                return Ok(Some((e, jac)));
            }
            let mut from = (u, f);
            if let Some((up, fp)) = taken {
                broyden(
                    &mut jac,
                    [u[0] - up[0], u[1] - up[1]],
                    [f[0] - fp[0], f[1] - fp[1]],
                );
                if size(f) > 0.7 * size(fp) {
                    if retries == 2 {
                        return Ok(None);
                    }
                    retries += 1;
                    from = (up, fp);
                }
            }
            let Some(dx) = newton_step(&jac, from.1) else {
                return Ok(None);
            };
            taken = Some(from);
            u = [from.0[0] + dx[0], from.0[1] + dx[1]];
        }
        Ok(None)
    }

    /// The shot at spin `w` on the target that clears the net exactly (speed and elevation
    /// free) from the net-limited seed `s`: [`Fast::newton_net`], its first guess following
    /// the seed's spin partials. The root is the net-limited frontier's (the caller checks
    /// its speed is below full): along the landing curve the clearance grows with elevation,
    /// so the curve has one point clearing the net exactly.
    pub(super) fn seeded_net(&mut self, m: Model, w: f64, s: &Seed) -> R<Option<Eval>> {
        let [vb, ab, _] = self.bounds();
        let mut jac = [[s.d[0][0], s.d[0][1]], [s.d[1][0], s.d[1][1]]];
        let dw = w - s.w;
        let Some(d0) = newton_step(&jac, [s.d[0][2] * dw, s.d[1][2] * dw]) else {
            return Ok(None);
        };
        let inside = |x: f64, r: crate::aim::Range| x >= r.min && x <= r.max;
        let at = |u: [f64; 2]| (inside(u[0], vb) && inside(u[1], ab)).then_some([u[0], u[1], w]);
        let mut u = [s.z[0] + d0[0], s.z[1] + d0[1]];
        // This target's net-limited point at another spin, solved already from the seed
        // there: the seed here is off by about as much (both were moved for this target
        // by the same linearisation), its partials too (they change with the target; the
        // neighbour's alone left Newton converging linearly, four or five flights).
        let done = self
            .found
            .iter()
            .find(|f| f.at == SeedAt::Frontier && f.kind == Kind::Net && f.w != w);
        if let Some(f) = done {
            if let Some(t) = self
                .seeds
                .iter()
                .find(|t| t.at == SeedAt::Frontier && t.kind == Kind::Net && t.w == f.w)
            {
                u = [u[0] + f.z[0] - t.z[0], u[1] + f.z[1] - t.z[1]];
                for (row, (fd, td)) in jac.iter_mut().zip(f.d.iter().zip(&t.d)) {
                    row[0] += fd[0] - td[0];
                    row[1] += fd[1] - td[1];
                }
            }
        }
        Ok(self.newton_net(m, u, jac, at)?.map(|r| r.0))
    }

    /// The lowest elevation landing `(v_max, ·, w)` on the target, by secant steps from the
    /// full-speed seed `s` (its slope in elevation, its first guess following its spin
    /// partial): a root where the range rises with elevation is the low one (the range rises
    /// from `α_min` to its peak). `None` when a step leaves the bounds, the slope is not
    /// positive or after [`SEED_STEPS`] flights.
    pub(super) fn seeded_low_root(&mut self, m: Model, w: f64, s: &Seed) -> R<Option<Eval>> {
        let [vb, ab, _] = self.bounds();
        let (target, eps) = (self.p.target(), self.eps_of(m));
        let mut k = s.d[0][1];
        if k.is_nan() || k <= 0.0 {
            return Ok(None);
        }
        let mut a = s.z[1] - s.d[0][2] * (w - s.w) / k;
        let mut last: Option<(f64, f64)> = None;
        for _ in 0..SEED_STEPS {
            if !(a >= ab.min && a <= ab.max) {
                return Ok(None);
            }
            let Some(e) = self.eval(m, [vb.max, a, w])? else {
                return Ok(None);
            };
            let f = e.miss(target);
            if let Some((ap, fp)) = last {
                k = (f - fp) / (a - ap);
                if k.is_nan() || k <= 0.0 || math::abs(f) > 0.7 * math::abs(fp) {
                    return Ok(None);
                }
            }
            if math::abs(f) <= eps {
                return Ok(Some(e));
            }
            last = Some((a, f));
            a -= f / k;
        }
        Ok(None)
    }

    /// The kink between full speed and the net in spins `[lo, hi]` (full speed, on the target,
    /// clearing the net exactly; elevation and spin free) from the kink seed nearest in spin:
    /// [`Fast::newton_net`], its Jacobian the seed's. The root is the regular kink solve's:
    /// the switching function (the clearance of the full-speed low root) has one zero in the
    /// bracket. Seeds the next target with the kink and its updated Jacobian.
    pub(super) fn seeded_kink(&mut self, m: Model, lo: f64, hi: f64) -> R<Option<Eval>> {
        let [vb, ab, _] = self.bounds();
        let (w0, w1) = if lo < hi { (lo, hi) } else { (hi, lo) };
        let Some(s) = self
            .seeds
            .iter()
            .filter(|s| s.at == SeedAt::Kink && s.w >= w0 && s.w <= w1)
            .min_by(|a, b| {
                let d = |s: &Seed| math::abs(s.w - 0.5 * (lo + hi));
                d(a).total_cmp(&d(b))
            })
            .copied()
        else {
            return Ok(None);
        };
        if m != Model::Coarse {
            return Ok(None);
        }
        let jac = [[s.d[0][1], s.d[0][2]], [s.d[1][1], s.d[1][2]]];
        let at = |u: [f64; 2]| {
            (u[0] >= ab.min && u[0] <= ab.max && u[1] >= w0 && u[1] <= w1)
                .then_some([vb.max, u[0], u[1]])
        };
        let Some((e, _)) = self.newton_net(m, [s.z[1], s.w], jac, at)? else {
            return Ok(None);
        };
        self.seed_kink(&e)?;
        Ok(Some(e))
    }

    /// Records the kink at `e` (full speed), solved without a seed, as a seed for the next
    /// target when this solve collects them: its partials in elevation and spin from one
    /// four-lane flight.
    pub(super) fn seed_kink(&mut self, e: &Eval) -> R<()> {
        if !self.seeding {
            return Ok(());
        }
        let [v, a, w] = e.z;
        let ab = self.bounds()[1];
        let da = if a + KINK_DA <= ab.max {
            KINK_DA
        } else {
            -KINK_DA
        };
        let dw = KINK_DW;
        let flown = self
            .p
            .evaluate_coarse_quad([[v, a + da, w], [v, a, w + dw], [v, a, w], [v, a, w]], 2)?;
        let (target, c0) = (self.p.target(), e.clearance);
        let part = |f: &Option<Eval>, h: f64| -> Option<[f64; 2]> {
            let f = f.as_ref()?;
            Some([
                (f.miss(target) - e.miss(target)) / h,
                (f.clearance? - c0?) / h,
            ])
        };
        if let (Some(pa), Some(pw)) = (part(&flown[0], da), part(&flown[1], dw)) {
            self.push_seed(*e, [[f64::NAN, pa[0], pw[0]], [f64::NAN, pa[1], pw[1]]]);
        }
        Ok(())
    }

    /// The neighbour's polish of a winner freeing the variables `p` frees, near in spin
    /// (within [`Fast::seed_reach`]).
    pub(super) fn polish_seed(&self, p: &Point) -> Option<Seed> {
        let reach = self.seed_reach();
        self.seeds
            .iter()
            .find(|s| s.at == SeedAt::Polish(p.free) && math::abs(s.w - p.w) <= reach)
            .copied()
    }

    /// Records how the polish moved the coarse winner `p` to the exact shot `e`.
    pub(super) fn seed_polish(&mut self, p: &Point, e: &Eval) {
        if self.seeding && self.found.len() < super::CACHE {
            let (c, x) = (p.e.z, e.z);
            self.found.push(Seed {
                kind: p.kind,
                at: SeedAt::Polish(p.free),
                w: p.w,
                z: [x[0] - c[0], x[1] - c[1]],
                d: [[0.0, 0.0, x[2] - c[2]], [0.0; 3]],
            });
        }
    }

    /// Records the kink at `e` with partials `d` as a seed.
    fn push_seed(&mut self, e: Eval, d: [[f64; 3]; 2]) {
        if self.seeding && self.found.len() < super::CACHE {
            self.found.push(Seed {
                kind: Kind::SpeedMax,
                at: SeedAt::Kink,
                w: e.z[2],
                z: [e.z[0], e.z[1]],
                d,
            });
        }
    }

    /// This solve's partials at point `p` (of the miss and the clearance, in speed, elevation
    /// and spin), when it collects seeds and has them: the polish's Jacobian then.
    pub(super) fn partials_at(&self, p: &Point) -> Option<[[f64; 3]; 2]> {
        if !self.seeding {
            return None;
        }
        let at = if p.free == super::Free::AlphaSpin {
            SeedAt::Kink
        } else {
            SeedAt::Frontier
        };
        self.found
            .iter()
            .find(|s| s.at == at && s.w == p.w && s.z == [p.e.z[0], p.e.z[1]])
            .map(|s| s.d)
    }

    /// The speed (m/s) landing the highest elevation on the target at spin `w` and the
    /// landing's slope in speed (m per m/s) of a neighbouring target whose curve top passed
    /// below the net there.
    pub(super) fn top_seed(&self, w: f64) -> Option<(f64, f64)> {
        self.seeds
            .iter()
            .find(|s| s.at == SeedAt::Top && s.w == w)
            .map(|s| (s.z[0], s.d[0][0]))
    }

    /// Records that spin `w`'s curve top, at speed `v` (m/s) and landing slope `k` (m per
    /// m/s), passes below the net.
    pub(super) fn seed_top(&mut self, w: f64, v: f64, k: f64) {
        if self.seeding && self.found.len() < super::CACHE {
            self.found.push(Seed {
                kind: Kind::Net,
                at: SeedAt::Top,
                w,
                z: [v, self.bounds()[1].max],
                d: [[k, 0.0, 0.0], [0.0; 3]],
            });
        }
    }
}
