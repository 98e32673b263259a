//! Events located inside a step, not at its ends.
//!
//! Between two step states the position is the cubic Hermite interpolant of the end positions
//! and velocities. A crossing (ground contact, net plane) is the root of one coordinate of
//! that cubic, solved to machine precision. Because the root moves smoothly with the launch
//! parameters (and the interpolant is C¹ across step boundaries), the landing distance,
//! height at the net and flight time are smooth functions of the launch: the aim solvers
//! differentiate them. Quantising them to whole steps would make them staircases.

use super::BallState;
use glam::DVec3;

/// The motion over one step of length `h`, as a cubic Hermite curve.
#[derive(Clone, Copy, Debug)]
pub struct Segment {
    /// State at the start of the step.
    pub start: BallState,
    /// State at the end of the step.
    pub end: BallState,
    /// Step length, s.
    pub h: f64,
}

/// Which coordinate a crossing is sought on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// Height.
    Y,
    /// Along the court.
    Z,
}

impl Segment {
    fn coeffs(&self, axis: Axis) -> [f64; 4] {
        let pick = |v: DVec3| match axis {
            Axis::Y => v.y,
            Axis::Z => v.z,
        };
        let (p0, p1) = (pick(self.start.pos), pick(self.end.pos));
        let (m0, m1) = (pick(self.start.vel) * self.h, pick(self.end.vel) * self.h);
        // Power basis of the Hermite cubic p(θ), θ ∈ [0, 1].
        [
            p0,
            m0,
            3.0 * (p1 - p0) - 2.0 * m0 - m1,
            2.0 * (p0 - p1) + m0 + m1,
        ]
    }

    /// Position at fraction `theta` ∈ [0, 1] of the step.
    pub fn position(&self, theta: f64) -> DVec3 {
        let t = theta;
        let t2 = t * t;
        let t3 = t2 * t;
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        self.start.pos * h00
            + self.start.vel * (h10 * self.h)
            + self.end.pos * h01
            + self.end.vel * (h11 * self.h)
    }

    /// Velocity (derivative of the cubic) at fraction `theta` of the step, m/s.
    pub fn velocity(&self, theta: f64) -> DVec3 {
        let t = theta;
        let t2 = t * t;
        let d00 = 6.0 * t2 - 6.0 * t;
        let d10 = 3.0 * t2 - 4.0 * t + 1.0;
        let d01 = -6.0 * t2 + 6.0 * t;
        let d11 = 3.0 * t2 - 2.0 * t;
        (self.start.pos * d00 + self.end.pos * d01) / self.h
            + self.start.vel * d10
            + self.end.vel * d11
    }

    /// The greatest height of the centre over the step, m: the higher end, or the cubic's
    /// maximum inside the step (where its vertical velocity changes sign) — the apex of a
    /// bounce, say, which fixed steps straddle.
    pub fn highest(&self) -> f64 {
        let c = self.coeffs(Axis::Y);
        let at = |t: f64| c[0] + t * (c[1] + t * (c[2] + t * c[3]));
        let mut best = c[0].max(at(1.0));
        // p'(θ) = c1 + 2·c2·θ + 3·c3·θ².
        let (a, b, k) = (3.0 * c[3], 2.0 * c[2], c[1]);
        let disc = b * b - 4.0 * a * k;
        let roots = if a == 0.0 {
            [-k / b, f64::NAN]
        } else if disc >= 0.0 {
            let q = crate::math::sqrt(disc);
            [(-b - q) / (2.0 * a), (-b + q) / (2.0 * a)]
        } else {
            [f64::NAN; 2]
        };
        for t in roots {
            if t > 0.0 && t < 1.0 {
                best = best.max(at(t));
            }
        }
        best
    }

    /// A lower bound on the centre's height over the step, m: the least of the cubic's four
    /// Bézier control heights (the curve lies in their convex hull). Exact to rounding.
    #[inline]
    pub fn lowest_bound(&self) -> f64 {
        let (p0, p1) = (self.start.pos.y, self.end.pos.y);
        let (m0, m1) = (self.start.vel.y * self.h, self.end.vel.y * self.h);
        p0.min(p1).min(p0 + m0 / 3.0).min(p1 - m1 / 3.0)
    }

    /// The fraction of the step at which coordinate `axis` first reaches `level` moving in
    /// the direction `end − start`, if the ends lie on opposite sides (the end may touch).
    pub fn crossing(&self, axis: Axis, level: f64) -> Option<f64> {
        self.crossing_within(axis, level, EXACT)
    }

    /// [`Segment::crossing`], its root search ending once a Newton step moves it by at most
    /// `tol` (a fraction of the step; [`EXACT`] for machine precision).
    pub(crate) fn crossing_within(&self, axis: Axis, level: f64, tol: f64) -> Option<f64> {
        let c = self.coeffs(axis);
        let f0 = c[0] - level;
        let f1 = c[0] + c[1] + c[2] + c[3] - level;
        if f0 == 0.0 || !((f0 > 0.0 && f1 <= 0.0) || (f0 < 0.0 && f1 >= 0.0)) {
            return None;
        }
        Some(bracketed_root([f0, c[1], c[2], c[3]], f0 > 0.0, tol))
    }

    /// The fraction of the step at which the centre crosses the vertical plane
    /// `dir · p = level` (`dir` horizontal), or `None`.
    pub fn plane_crossing(&self, dir: DVec3, level: f64) -> Option<f64> {
        self.plane_crossing_within(dir, level, EXACT)
    }

    /// [`Segment::plane_crossing`] to `tol` (as [`Segment::crossing_within`]).
    pub(crate) fn plane_crossing_within(&self, dir: DVec3, level: f64, tol: f64) -> Option<f64> {
        let (p0, p1) = (dir.dot(self.start.pos), dir.dot(self.end.pos));
        let (m0, m1) = (
            dir.dot(self.start.vel) * self.h,
            dir.dot(self.end.vel) * self.h,
        );
        let (f0, f1) = (p0 - level, p1 - level);
        if f0 == 0.0 || !((f0 > 0.0 && f1 <= 0.0) || (f0 < 0.0 && f1 >= 0.0)) {
            return None;
        }
        let c = [
            f0,
            m0,
            3.0 * (p1 - p0) - 2.0 * m0 - m1,
            2.0 * (p0 - p1) + m0 + m1,
        ];
        Some(bracketed_root(c, f0 > 0.0, tol))
    }

    /// The first fraction of the step, after its start, at which the centre comes within
    /// `reach` (m) of the axis of `net`'s cord (`z = 0`, [`crate::court::Net::CORD_RADIUS`]
    /// below its top), or `None`. The search
    /// runs where `|z| ≤ reach` (between exact crossings), sampled in 16 parts and then
    /// bisected to 1e-12 of the step; a centre inside reach at the start (leaving a
    /// contact) is not a new contact.
    #[inline(never)]
    pub fn cord_contact(&self, reach: f64, net: &crate::court::Net) -> Option<f64> {
        let axis_y = |x: f64| net.height_at(x) - crate::court::Net::CORD_RADIUS;
        let (z0, z1) = (self.start.pos.z, self.end.pos.z);
        let side = |z: f64| if z < 0.0 { -reach } else { reach };
        let from = if crate::math::abs(z0) <= reach {
            0.0
        } else {
            self.crossing(Axis::Z, side(z0))?
        };
        let to = if crate::math::abs(z1) <= reach {
            1.0
        } else {
            self.crossing(Axis::Z, side(z1)).unwrap_or(1.0)
        };
        // The centre's height over the window stays within `M·(to − from)` of its height at
        // `from`, `M` the largest |dy/dθ| (the derivative's Bézier control values bound it):
        // wholly above the cord's reach there, no contact (exactly what the sampling below
        // would conclude, without it).
        let c = self.coeffs(Axis::Y);
        let d = [c[1], c[1] + c[2], c[1] + 2.0 * c[2] + 3.0 * c[3]];
        let m = d.iter().fold(0.0f64, |a, v| a.max(crate::math::abs(*v)));
        let y_from = c[0] + from * (c[1] + from * (c[2] + from * c[3]));
        let axis_top = net.top() - crate::court::Net::CORD_RADIUS;
        if y_from - m * (to - from) > axis_top + reach + 1e-9 {
            return None;
        }
        let g = |th: f64| {
            let p = self.position(th);
            let dy = p.y - axis_y(p.x);
            dy * dy + p.z * p.z - reach * reach
        };
        const PARTS: usize = 16;
        let mut lo = from;
        let mut outside = g(from) >= 0.0;
        for k in 1..=PARTS {
            let th = from + (to - from) * (k as f64 / PARTS as f64);
            let inside = g(th) < 0.0;
            if inside && outside {
                let mut hi = th;
                while hi - lo > 1e-12 {
                    let mid = 0.5 * (lo + hi);
                    if g(mid) < 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                return Some(lo);
            }
            outside = !inside;
            lo = th;
        }
        None
    }
}

/// Root precision of the crossings: machine precision (a Newton step of at most 1e-15 of the
/// step ends the search).
pub(crate) const EXACT: f64 = 1e-15;

/// Root in `[0, 1]` of `c0 + c1θ + c2θ² + c3θ³`, which is positive at 0 when `falling`
/// (negative otherwise) and has the other sign (or zero) at 1. Newton's method safeguarded by
/// bisection, until a step moves it by at most `tol` or the bracket is 1e-15 wide; at most 60
/// iterations.
fn bracketed_root(c: [f64; 4], falling: bool, tol: f64) -> f64 {
    let eval = |t: f64| {
        let f = c[0] + t * (c[1] + t * (c[2] + t * c[3]));
        let df = c[1] + t * (2.0 * c[2] + t * 3.0 * c[3]);
        (if falling { f } else { -f }, if falling { df } else { -df })
    };
    // Invariant: g(lo) > 0 >= g(hi), where g is the sign-normalised polynomial.
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let g0 = eval(0.0).0;
    let g1 = eval(1.0).0;
    let mut t = if g0 - g1 > 0.0 { g0 / (g0 - g1) } else { 0.5 };
    for _ in 0..60 {
        let (g, dg) = eval(t);
        if g == 0.0 {
            return t;
        }
        if g > 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        let newton = t - g / dg;
        let next = if dg != 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if crate::math::abs(next - t) <= tol || hi - lo <= 1e-15 {
            return next;
        }
        t = next;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::{Axis, Segment, EXACT};
    use crate::flight::{FlightConfig, Integrator, Launch};
    use glam::DVec3;

    /// A root to 1e-4 (the odds' difference flights) lands within 1e-8 of a step of the exact
    /// one: Newton's step below the tolerance leaves about its square. Over the landing and
    /// net-plane steps of drives, lobs, serves and slices on RK4 at 1/2 s.
    #[test]
    fn a_loose_root_is_within_the_square_of_its_tolerance() {
        let flight = FlightConfig::default()
            .build()
            .unwrap()
            .restepped(Integrator::Rk4, 0.5);
        let mut checked = 0;
        for (speed, deg, spin) in [
            (30.0, 6.0, 300.0),
            (18.0, 25.0, -80.0),
            (45.0, -4.0, 100.0),
            (20.0, 10.0, -150.0),
            (12.0, 40.0, 0.0),
        ] {
            let launch = Launch {
                origin: DVec3::new(0.3, 1.0, -11.885),
                speed,
                elevation: crate::units::deg_to_rad(deg),
                azimuth: 0.05,
                spin,
                sidespin: 0.0,
            };
            let mut s = launch.state(flight.radius()).unwrap();
            for _ in 0..20 {
                let seg = Segment {
                    start: s,
                    end: crate::flight::Integrator::Rk4.step(&flight.forces, &s, 0.5),
                    h: 0.5,
                };
                for (axis, level) in [(Axis::Y, flight.radius()), (Axis::Z, 0.0)] {
                    if let Some(exact) = seg.crossing(axis, level) {
                        let loose = seg.crossing_within(axis, level, 1e-4).unwrap();
                        assert!(
                            (loose - exact).abs() <= 1e-8,
                            "{axis:?}: {loose} vs {exact}"
                        );
                        assert_eq!(seg.crossing_within(axis, level, EXACT), Some(exact));
                        checked += 1;
                    }
                }
                if seg.end.pos.y < flight.radius() {
                    break;
                }
                s = seg.end;
            }
        }
        assert!(checked >= 10, "{checked}");
    }
}
