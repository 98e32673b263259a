//! The frontier at one spin: the fastest on-target shot that clears the net.

use super::bracket::{Bracket, End};
use super::{Fast, Free, Kind, LowRoot, Model, Point, Top, NET_EPS, NET_SOLVE_FLIGHTS, R};
use crate::aim::{Eval, ShotProblem};
use crate::math;

impl<P: ShotProblem> Fast<'_, P> {
    /// The fastest on-target, net-clearing shot with spin `w`, if any. Notes whether a spin
    /// without one was shown to have its curve top below the net or not.
    pub(super) fn frontier(&mut self, m: Model, w: f64) -> R<Option<Point>> {
        self.top_shown = false;
        let found = self.frontier_at(m, w)?;
        if found.is_none() && !self.top_shown {
            self.only_tops = false;
        }
        Ok(found)
    }

    /// [`Fast::frontier`]'s search.
    fn frontier_at(&mut self, m: Model, w: f64) -> R<Option<Point>> {
        let [vb, ab, _] = self.bounds();
        // While no spin has had a frontier because their curves' tops pass below the net
        // (a target just beyond the net, say), this one is most likely the same: look at its
        // top first — the speed that lands the highest elevation on the target.
        if let Top::Below { v, k } = self.top {
            // A neighbouring target's top at this spin is the better guess.
            let (v, k) = self.top_seed(w).unwrap_or((v, k));
            // Decided as soon as a flight lands long a centimetre or more under the cord.
            let below = Some(NET_EPS - 0.01);
            if let Some((e, k)) = self.speed_root_near(m, ab.max, w, v, Some(k), below)? {
                match e.clearance {
                    Some(c) if c - NET_EPS < -0.5 * NET_EPS => {
                        self.top = Top::Below { v: e.z[0], k };
                        self.seed_top(w, e.z[0], k);
                        self.top_shown = true;
                        return Ok(None);
                    }
                    _ => self.top = Top::Unknown,
                }
            }
        }
        // A neighbouring target's frontier point near this spin: Newton from it.
        let seed = self.seed_near(m, w);
        if let Some(e) = match seed {
            Some(s) if s.kind == Kind::Net => self.seeded_net(m, w, &s)?,
            _ => None,
        } {
            if e.z[0] < vb.max && e.z[1] > ab.min {
                self.warm = Some((e.z[0], e.z[1]));
                self.warm_kind = Some((e.z[0], e.z[1], Kind::Net, w));
                self.top = Top::Frontier;
                return Ok(Some(Point {
                    w,
                    e,
                    kind: Kind::Net,
                    slope: None,
                    free: Free::SpeedAlpha,
                }));
            }
        }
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
                        slope: None,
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
        let root = match seed {
            Some(s) if s.kind == Kind::SpeedMax => match self.seeded_low_root(m, w, &s)? {
                Some(e) => LowRoot::Root(e),
                None => self.low_root(m, vb.max, w, guess)?,
            },
            _ => self.low_root(m, vb.max, w, guess)?,
        };
        let point = |e: Eval, kind| Point {
            w,
            e,
            kind,
            slope: None,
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
            self.top = Top::Frontier;
            self.warm = Some((p.e.z[0], p.e.z[1]));
            self.warm_kind = Some((p.e.z[0], p.e.z[1], p.kind, w));
        }
        Ok(found)
    }

    /// Drag-free low-trajectory elevation for speed `v` as a first guess (rad).
    pub(super) fn vacuum_guess(&self, v: f64) -> f64 {
        let ab = self.bounds()[1];
        let x = self.p.target();
        let geo = self.p.geometry();
        let (g, h) = (geo.gravity, geo.height);
        let v2 = v * v;
        let disc = v2 * v2 - g * (g * x * x - 2.0 * h * v2);
        let a = if disc >= 0.0 && x > 0.0 {
            math::atan((v2 - math::sqrt(disc)) / (g * x))
        } else {
            0.5
        };
        ab.clamp(a + 0.01)
    }

    /// `(v, α)` of the drag-free parabola from the contact point through the required height
    /// over the net and the target, with gravity replaced by the effective downward
    /// acceleration (gravity, drag, Magnus lumped) that makes such a parabola land where the
    /// flight `e` did.
    pub(super) fn parabola_guess(&self, e: &Eval) -> Option<(f64, f64)> {
        let geo = self.p.geometry();
        let (h0, dn, hn) = (geo.height, geo.net_distance, geo.net_height + NET_EPS);
        let x = self.p.target();
        let [v, a, _] = e.z;
        let (sin_a, cos_a) = math::sin_cos(a);
        let c = v * cos_a;
        if !(c > 0.0 && e.distance > 0.0 && dn > 0.0 && dn < x) {
            return None;
        }
        let t = e.distance / c;
        let g_eff = 2.0 * (h0 + v * sin_a * t) / (t * t);
        let kk = (-h0 - x * (hn - h0) / dn) / (x * (dn - x));
        let tt = (hn - h0 + kk * dn * dn) / dn;
        if !(g_eff > 0.0 && kk > 0.0) {
            return None;
        }
        let v2 = g_eff * (1.0 + tt * tt) / (2.0 * kk);
        Some((math::sqrt(v2), math::atan(tt)))
    }

    /// The fastest point of the landing curve at spin `w` that clears the net exactly.
    ///
    /// Along the landing curve parameterised by elevation (each elevation has one landing
    /// speed), both the clearance at the net and the flight time grow with elevation, on the
    /// low and the high (lob) side of the peak alike, so the fastest net-clearing shot is
    /// the lowest elevation whose clearance is `NET_EPS`: regula falsi on it. `lo` is a known
    /// elevation below it (with its clearance and speed), `guess` a first elevation and speed.
    pub(super) fn net_solve(
        &mut self,
        m: Model,
        w: f64,
        lo: Option<(f64, f64, f64)>,
        guess: (f64, f64),
    ) -> R<Option<Eval>> {
        let ab = self.bounds()[1];
        let g = |e: &Eval| e.clearance.map(|c| c - NET_EPS);
        let budget_start = self.p.flights();
        // Clearance bracket over elevation; the clearing end carries its shot.
        let mut br: Bracket<Option<Eval>> = Bracket::open(lo.map(|l| End {
            x: l.0,
            f: l.1,
            data: None,
        }));
        let mut prev: Option<(f64, f64)> = lo.map(|l| (l.0, l.1));
        let mut x = match lo {
            Some(l) if guess.0 <= l.0 => ab.clamp(l.0 + 0.05),
            _ => ab.clamp(guess.0),
        };
        let mut vg = guess.1;
        let mut k = None;
        let shot = |br: &Bracket<Option<Eval>>| br.hi().and_then(|h| h.data);
        let mut curve_end_tried = false;
        for _ in 0..16 {
            if self.p.flights() - budget_start > NET_SOLVE_FLIGHTS {
                return Ok(None);
            }
            let Some((e, kn)) = self.speed_root_near(m, x, w, vg, k, None)? else {
                // No speed in the bounds lands this elevation on the target: the landing
                // curve ends below it, where the slowest speed lands on the target, and
                // that end clears the net most.
                let Some(l) = br.lo().map(|l| l.x).filter(|l| x - l > 1e-9) else {
                    return Ok(None);
                };
                if !curve_end_tried {
                    curve_end_tried = true;
                    if let Some(end) = self.slowest_on_target(m, w, l, x)? {
                        let Some(gb) = g(&end) else { return Ok(None) };
                        if math::abs(gb) <= 0.5 * NET_EPS {
                            return Ok(Some(end));
                        }
                        if gb < 0.0 {
                            // Even the end of the curve passes below the net.
                            return Ok(None);
                        }
                        let xb = end.z[1];
                        br.update(End {
                            x: xb,
                            f: gb,
                            data: Some(end),
                        });
                        match br.next(1e-3) {
                            Some(next) if br.width() >= 1e-12 => x = next,
                            _ => return Ok(shot(&br)),
                        }
                        vg = end.z[0];
                        continue;
                    }
                }
                // Look lower.
                x = 0.5 * (l + x);
                continue;
            };
            k = Some(kn);
            vg = e.z[0];
            let Some(gx) = g(&e) else { return Ok(None) };
            if math::abs(gx) <= 0.5 * NET_EPS {
                return Ok(Some(e));
            }
            if gx < 0.0 && x >= ab.max {
                if self.top != Top::Frontier {
                    self.top = Top::Below { v: vg, k: kn };
                    self.seed_top(w, vg, kn);
                }
                self.top_shown = true;
                return Ok(None);
            }
            if gx >= 0.0 && x <= ab.min {
                // Clears already at the lowest elevation.
                return Ok(Some(e));
            }
            br.update(End {
                x,
                f: gx,
                data: Some(e),
            });
            let next = match br.next(1e-3) {
                Some(_) if br.width() < 1e-12 => return Ok(shot(&br)),
                Some(next) => next,
                None => {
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
        Ok(shot(&br))
    }

    /// The shot at the slowest speed in bounds that lands on the target with spin `w`, its
    /// elevation between `lo` (where that speed lands short) and `hi` (long): the end of the
    /// landing curve within the speed bounds. `None` if the two do not bracket it.
    fn slowest_on_target(&mut self, m: Model, w: f64, lo: f64, hi: f64) -> R<Option<Eval>> {
        let (v, target) = (self.bounds()[0].min, self.p.target());
        let miss = |s: &mut Self, a: f64| -> R<Option<f64>> {
            Ok(s.eval(m, [v, a, w])?.map(|e| e.miss(target)))
        };
        match (miss(self, lo)?, miss(self, hi)?) {
            (Some(flo), Some(fhi)) if flo < 0.0 && fhi > 0.0 => {
                self.regula_falsi(m, lo, flo, hi, fhi, ([v, 0.0, w], 1))
            }
            _ => Ok(None),
        }
    }
}
