//! One-dimensional roots of the landing equation in elevation or speed.

use super::bracket::{Bracket, End};
use super::{Fast, LowRoot, Model, R};
use crate::aim::{Eval, ShotProblem};
use crate::math;

impl<P: ShotProblem> Fast<'_, P> {
    /// The lowest elevation at which `(v, ·, w)` lands on the target.
    pub(super) fn low_root(&mut self, m: Model, v: f64, w: f64, guess: f64) -> R<LowRoot> {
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
                let r = self.regula_falsi(m, lo, flo, x, f64::INFINITY, ([v, 0.0, w], 1))?;
                return Ok(r.map_or(LowRoot::Short, LowRoot::Root));
            };
            let mx = e.miss(target);
            if math::abs(mx) <= eps {
                return Ok(LowRoot::Root(e));
            }
            if mx > 0.0 {
                let r = self.regula_falsi(m, lo, flo, x, mx, ([v, 0.0, w], 1))?;
                return Ok(r.map_or(LowRoot::Short, LowRoot::Root));
            }
            if mx <= flo {
                // Past the peak of range: the peak lies in [lo, x].
                let r = match self.peak(m, v, w, lo, x)? {
                    Some((xp, ep)) => {
                        let mp = ep.miss(target);
                        Some(
                            self.regula_falsi(m, lo, flo, xp, mp, ([v, 0.0, w], 1))?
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
    pub(super) fn peak(
        &mut self,
        m: Model,
        v: f64,
        w: f64,
        mut a: f64,
        mut b: f64,
    ) -> R<Option<(f64, Eval)>> {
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
    pub(super) fn speed_root(
        &mut self,
        m: Model,
        a: f64,
        w: f64,
        warm: Option<f64>,
    ) -> R<Option<Eval>> {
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
                        return self.regula_falsi(m, vb.min, m_lo, v, mv, ([0.0, a, w], 0));
                    }
                    return Ok(None);
                }
                let m_hi = self
                    .eval(m, [vb.max, a, w])?
                    .map_or(f64::INFINITY, |e| e.miss(target));
                return self.regula_falsi(m, v, mv, vb.max, m_hi, ([0.0, a, w], 0));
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
        self.regula_falsi(m, vb.min, m_lo, vb.max, m_hi, ([0.0, a, w], 0))
    }

    /// The speed that lands elevation `a` on the target at spin `w`: secant steps from the
    /// guess `v0` (with slope `k` m per m/s when known), falling back to the bracketing
    /// [`Fast::speed_root`]. Range grows with speed, so the root is unique. With `below`
    /// (m, under the cord), a flight that lands long and clears the net by less than `below`
    /// ends the search early: the root, slower at the same elevation, crosses the net lower
    /// still. (The height at a fixed distance grows with speed: the drop to it is gravity's
    /// and the drag's over a shorter time, and the spin's, a force growing as the speed
    /// squared over a time shrinking as its inverse, about the same at every speed; checked
    /// near and under the cord by `the_net_clearance_grows_with_speed_at_a_fixed_elevation`.)
    pub(super) fn speed_root_near(
        &mut self,
        m: Model,
        a: f64,
        w: f64,
        v0: f64,
        k: Option<f64>,
        below: Option<f64>,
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
                let settled = below.is_some_and(|b| f > 0.0 && e.clearance.is_some_and(|c| c < b));
                if math::abs(f) <= eps || settled {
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

    /// Illinois regula falsi for `miss(x) = 0` on `[lo, hi]` with `f(lo) < 0 < f(hi)`, where
    /// `x` is launch coordinate `at` of `z` (one function for every use: a smaller module).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn regula_falsi(
        &mut self,
        m: Model,
        lo: f64,
        flo: f64,
        hi: f64,
        fhi: f64,
        (mut z, at): ([f64; 3], usize),
    ) -> R<Option<Eval>> {
        let target = self.p.target();
        let eps = self.eps_of(m);
        let end = |x, f| End { x, f, data: () };
        let mut b = Bracket::new(end(lo, flo), end(hi, fhi));
        for _ in 0..60 {
            let Some(x) = b.next(1e-3) else { break };
            z[at] = x;
            let mx = match self.eval(m, z)? {
                Some(e) => {
                    let mx = e.miss(target);
                    if math::abs(mx) <= eps {
                        return Ok(Some(e));
                    }
                    mx
                }
                None => f64::INFINITY,
            };
            b.update(end(x, mx));
            if b.width() <= 1e-14 * (1.0 + math::abs(b.hi().map_or(0.0, |h| h.x))) {
                break;
            }
        }
        Ok(None)
    }
}
