//! A ball's predicted path as knots of a piecewise Hermite curve, for searches along it
//! ([`crate::rally::intercept`]).

use super::ball::Slot;
use super::events::{Event, EventKind};
use super::{BallId, Simulation};
use crate::error::{Error, Result};
use crate::flight::{BallState, Segment};
use alloc::vec::Vec;
use glam::DVec3;

/// The ball's centre and velocity at `time`, after `bounces` bounces. Between two knots of
/// different times the path is the cubic Hermite curve through their positions and
/// velocities (as inside a step, [`Segment`]); an event (bounce, let cord) is two knots at its
/// time, with the velocities before and after.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Knot {
    /// Simulation time, s.
    pub time: f64,
    /// Centre, m.
    pub pos: DVec3,
    /// Velocity, m/s.
    pub vel: DVec3,
    /// Bounces since launch before this point.
    pub bounces: u32,
}

/// Why a predicted path ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathEnd {
    /// At the bounce that the caller asked to stop at.
    Bounce,
    /// The ball ran into the net.
    Net,
    /// It left play (rest, play area, time limit).
    OutOfPlay,
    /// The horizon was reached.
    Horizon,
}

impl Knot {
    /// The centre at time `t` on the piece from `self` to `next` (`self.time <= t <=
    /// next.time`, times distinct), m.
    pub fn position_to(&self, next: &Knot, t: f64) -> DVec3 {
        let h = next.time - self.time;
        let state = |k: &Knot| BallState {
            pos: k.pos,
            vel: k.vel,
            spin: DVec3::ZERO,
        };
        Segment {
            start: state(self),
            end: state(next),
            h,
        }
        .position(((t - self.time) / h).clamp(0.0, 1.0))
    }
}

impl Simulation {
    /// Ball `id`'s path from its last internal state: knots at every internal step and at
    /// every bounce and let cord, for at most `horizon` s, ending at its bounce number
    /// `stop_at` (counted from launch), at a net hit, or when it leaves play.
    pub fn path(&self, id: BallId, horizon: f64, stop_at: u32) -> Result<(Vec<Knot>, PathEnd)> {
        let slot = self.slot(id).cloned().ok_or(Error::UnknownId {
            kind: "ball",
            id: id.0,
        })?;
        Ok(self.path_of(slot, horizon, stop_at))
    }

    /// [`Simulation::path`] of a ball in state `state` now, launched with default options.
    pub fn path_of_state(
        &self,
        state: BallState,
        horizon: f64,
        stop_at: u32,
    ) -> Result<(Vec<Knot>, PathEnd)> {
        state.validate()?;
        let slot = Slot::new(BallId(u32::MAX), state, Default::default());
        Ok(self.path_of(slot, horizon, stop_at))
    }

    fn path_of(&self, mut b: Slot, horizon: f64, stop_at: u32) -> (Vec<Knot>, PathEnd) {
        let flight = &self.flight;
        let h = flight.step();
        let r = flight.radius();
        let knot = |time, pos, vel, bounces| Knot {
            time,
            pos,
            vel,
            bounces,
        };
        let mut out = Vec::with_capacity(128);
        let mut events: Vec<Event> = Vec::new();
        let t_start = self.time();
        out.push(knot(t_start, b.state.pos, b.state.vel, b.bounces));
        let steps =
            (crate::math::ceil(horizon.max(0.0) / h) as u64).min(flight.step_limit() as u64);
        for k in 0..steps {
            let t0 = t_start + k as f64 * h;
            events.clear();
            let bounces = b.bounces;
            let alive = self
                .step_copy(&self.config, &mut b, t0, &mut events)
                .unwrap_or(false);
            let mut n = bounces;
            for e in &events {
                match e.kind {
                    EventKind::Bounce {
                        vel_in, vel_out, ..
                    } => {
                        let p = e.point + DVec3::Y * r;
                        out.push(knot(e.time, p, vel_in, n));
                        if n + 1 >= stop_at {
                            return (out, PathEnd::Bounce);
                        }
                        n += 1;
                        out.push(knot(e.time, p, vel_out, n));
                    }
                    EventKind::NetCord {
                        vel_in, vel_out, ..
                    } => {
                        out.push(knot(e.time, e.point, vel_in, n));
                        out.push(knot(e.time, e.point, vel_out, n));
                    }
                    EventKind::NetHit => {
                        out.push(knot(e.time, e.point, DVec3::ZERO, n));
                        return (out, PathEnd::Net);
                    }
                    _ => {}
                }
            }
            if !alive {
                return (out, PathEnd::OutOfPlay);
            }
            out.push(knot(t0 + h, b.state.pos, b.state.vel, b.bounces));
        }
        (out, PathEnd::Horizon)
    }
}
