//! Flying a launch to its first ground contact.

use super::{Axis, BallState, Flight};
use crate::error::Result;
use glam::DVec3;

/// Where and when the ball's centre crossed the net plane `z = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NetPass {
    /// Time after launch, s.
    pub time: f64,
    /// Position of the ball's centre in the plane (its `y` is the paper's `ȳ_net`), m.
    pub point: DVec3,
    /// Velocity there, m/s.
    pub velocity: DVec3,
}

/// A vertical plane `dir · p = level` (`dir` a horizontal unit vector, m) a flight records
/// its height at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gate {
    /// Horizontal unit normal.
    pub dir: DVec3,
    /// Offset along it, m.
    pub level: f64,
}

/// The first ground contact of a flight: the ball touches the court when its centre is one
/// radius above it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Landing {
    /// Flight time to the contact (the paper's `τ̄`), s.
    pub time: f64,
    /// Contact point on the court (`y = 0`), m.
    pub point: DVec3,
    /// Ball state at the contact (centre at `y = radius`).
    pub state: BallState,
    /// First crossing of the net plane before the contact, if any.
    pub net: Option<NetPass>,
    /// Integration steps taken.
    pub steps: u32,
}

impl Landing {
    /// Horizontal distance from `origin` to the contact point, m (the paper's `x̄`).
    pub fn distance_from(&self, origin: DVec3) -> f64 {
        let d = self.point - origin;
        crate::math::sqrt(d.x * d.x + d.z * d.z)
    }
}

/// A margin, m, far above the rounding by which the end value of a step's cubic (what
/// [`super::Segment::crossing`] tests) can differ from the end position itself (a few ulp of
/// positions within 1000 m and of a step's velocity terms).
const QUIET: f64 = 1e-6;

/// Whether step `seg` certainly holds none of the events [`Flight::fly_to_ground_through`]
/// looks for: it starts and ends above the ground, stays on one side of the net plane (or
/// that crossing is recorded already), and crosses no gate still unrecorded — so skipping
/// the searches changes nothing. The ground and the net are judged on the end positions with
/// the margin [`QUIET`]; the gates' test is the searches' own.
#[inline(always)]
fn quiet(
    a: &DVec3,
    b: &DVec3,
    r: f64,
    net_open: bool,
    gates: &[Gate],
    heights: &[Option<f64>],
) -> bool {
    if a.y <= r || b.y <= r + QUIET {
        return false;
    }
    if net_open && !((a.z > 0.0 && b.z > QUIET) || (a.z < 0.0 && b.z < -QUIET)) {
        return false;
    }
    gates.iter().zip(heights).all(|(g, height)| {
        height.is_some() || {
            let (f0, f1) = (g.dir.dot(*a) - g.level, g.dir.dot(*b) - g.level);
            (f0 > 0.0 && f1 > 0.0) || (f0 < 0.0 && f1 < 0.0)
        }
    })
}

impl Flight {
    /// Flies `start` (no contacts: the net is not an obstacle here) until the centre comes
    /// down to one radius above the court. `None` if it is still in the air after the step
    /// limit ([`Flight::step_limit`]).
    ///
    /// Uses exactly the steps [`crate::sim::Simulation`] takes for a ball launched with the
    /// same state, so the landing is the one the simulation will produce, bit for bit.
    pub fn fly_to_ground(&self, start: &BallState) -> Result<Option<Landing>> {
        self.fly_to_ground_through(start, &[], &mut [])
    }

    /// [`Flight::fly_to_ground`], also recording in `heights[k]` the height of the centre
    /// (m) where it first crosses vertical plane `gates[k]` before the contact (`None` if it
    /// does not).
    pub fn fly_to_ground_through(
        &self,
        start: &BallState,
        gates: &[Gate],
        heights: &mut [Option<f64>],
    ) -> Result<Option<Landing>> {
        let h = self.step();
        let r = self.radius();
        let mut s = *start;
        let mut net = None;
        heights.iter_mut().for_each(|x| *x = None);
        for i in 0..self.step_limit() {
            // The step's end alone while no event can lie in it: the segment (and its
            // copies) only for the few steps that are searched.
            let end = self.config.integrator.step(&self.forces, &s, h);
            if !end.is_finite() {
                return Err(crate::error::Error::NonFiniteState {
                    time: i as f64 * h + h,
                });
            }
            if !quiet(&s.pos, &end.pos, r, net.is_none(), gates, heights) {
                let seg = super::Segment { start: s, end, h };
                if let Some(l) =
                    searched(&seg, i, r, &mut net, gates, heights, self.root_tolerance())
                {
                    return Ok(Some(l));
                }
            }
            s = end;
        }
        Ok(None)
    }

    /// [`Flight::fly_to_ground_through`] for four starts at once (`heights[k]` for start
    /// `k`): bit for bit the four flights one at a time, their steps taken together by
    /// [`Flight::step_quad`] (on wasm32 with SIMD128 about half the cost of four).
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    pub fn fly_to_ground_quad(
        &self,
        starts: [&BallState; 4],
        gates: &[Gate],
        heights: [&mut [Option<f64>]; 4],
    ) -> [Result<Option<Landing>>; 4] {
        let h = self.step();
        let r = self.radius();
        let mut s = starts.map(|b| *b);
        let mut net = [None; 4];
        let mut out = [Ok(None), Ok(None), Ok(None), Ok(None)];
        let mut done = [false; 4];
        let mut heights = heights;
        for lane in heights.iter_mut() {
            lane.iter_mut().for_each(|x| *x = None);
        }
        for i in 0..self.step_limit() {
            let ends = self.step_quad([&s[0], &s[1], &s[2], &s[3]], h);
            for k in 0..4 {
                if done[k] {
                    continue;
                }
                let end = ends[k];
                if !end.is_finite() {
                    let time = i as f64 * h + h;
                    (out[k], done[k]) = (Err(crate::error::Error::NonFiniteState { time }), true);
                    continue;
                }
                if !quiet(&s[k].pos, &end.pos, r, net[k].is_none(), gates, heights[k]) {
                    let seg = super::Segment {
                        start: s[k],
                        end,
                        h,
                    };
                    let tol = self.root_tolerance();
                    if let Some(l) = searched(&seg, i, r, &mut net[k], gates, heights[k], tol) {
                        (out[k], done[k]) = (Ok(Some(l)), true);
                        continue;
                    }
                }
                s[k] = end;
            }
            if done.iter().all(|&d| d) {
                break;
            }
        }
        out
    }
}

/// What step `i` (segment `seg`) of a flight holds, once [`quiet`] could not rule every
/// event out: the ground contact that ends the flight, if any; records the net pass and the
/// gates' heights before it on the way. One copy on wasm (a few steps of a flight get here).
#[cfg_attr(target_arch = "wasm32", inline(never))]
fn searched(
    seg: &super::Segment,
    i: u32,
    r: f64,
    net: &mut Option<NetPass>,
    gates: &[Gate],
    heights: &mut [Option<f64>],
    tol: f64,
) -> Option<Landing> {
    let (h, t) = (seg.h, i as f64 * seg.h);
    let ground = seg.crossing_within(Axis::Y, r, tol);
    for (g, height) in gates.iter().zip(heights.iter_mut()) {
        if height.is_none() {
            if let Some(th) = seg.plane_crossing_within(g.dir, g.level, tol) {
                if ground.is_none_or(|gr| th <= gr) {
                    *height = Some(seg.position(th).y);
                }
            }
        }
    }
    if net.is_none() {
        if let Some(th) = seg.crossing_within(Axis::Z, 0.0, tol) {
            // A net-plane crossing after the contact within this step does not count.
            if ground.is_none_or(|g| th <= g) {
                *net = Some(NetPass {
                    time: t + th * h,
                    point: seg.position(th),
                    velocity: seg.velocity(th),
                });
            }
        }
    }
    let th = ground?;
    let mut pos = seg.position(th);
    pos.y = r;
    let state = BallState {
        pos,
        vel: seg.velocity(th),
        spin: seg.start.spin,
    };
    Some(Landing {
        time: t + th * h,
        point: DVec3::new(pos.x, 0.0, pos.z),
        state,
        net: *net,
        steps: i + 1,
    })
}
