//! The state of a ball in flight.

use crate::error::Result;
use glam::DVec3;

/// Largest distance of a launched ball's centre from the court centre along any axis, m.
pub const MAX_POSITION: f64 = 1000.0;
/// Largest launch velocity component, m/s (the fastest recorded serve is about 73 m/s).
pub const MAX_SPEED: f64 = 150.0;
/// Largest launch spin component, rad/s (about 14 300 rpm; play rarely exceeds 600 rad/s).
pub const MAX_SPIN: f64 = 1500.0;

/// Position (m), velocity (m/s) and spin (rad/s, right-handed axis-angle rate) of a ball.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BallState {
    /// Centre of the ball, m.
    pub pos: DVec3,
    /// Velocity of the centre, m/s.
    pub vel: DVec3,
    /// Angular velocity, rad/s (constant in flight; changed only by contacts).
    pub spin: DVec3,
}

impl BallState {
    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.pos.is_finite() && self.vel.is_finite() && self.spin.is_finite()
    }

    /// Checks a launch state: every component finite, the position within
    /// [`MAX_POSITION`], the velocity within [`MAX_SPEED`] and the spin within [`MAX_SPIN`]
    /// per component. Fields are named `state.pos.x` … `state.spin.z`.
    pub fn validate(&self) -> Result<()> {
        const FIELDS: [[&str; 3]; 3] = [
            ["state.pos.x", "state.pos.y", "state.pos.z"],
            ["state.vel.x", "state.vel.y", "state.vel.z"],
            ["state.spin.x", "state.spin.y", "state.spin.z"],
        ];
        let limits = [MAX_POSITION, MAX_SPEED, MAX_SPIN];
        // The common case in plain comparisons (false for NaN too); the table of checks, which
        // names the first bad component, only for a bad state. (A launch per landed ball is
        // on a game's hot path: the table costs about 100 ns in wasm.)
        let fine = [self.pos, self.vel, self.spin]
            .iter()
            .zip(limits)
            .all(|(v, m)| v.to_array().iter().all(|x| crate::math::abs(*x) <= m));
        if fine {
            return Ok(());
        }
        let mut checks = [("", 0.0, crate::error::Expected::Finite); 9];
        for (k, v) in [self.pos, self.vel, self.spin].iter().enumerate() {
            for (i, x) in v.to_array().into_iter().enumerate() {
                checks[3 * k + i] = (
                    FIELDS[k][i],
                    x,
                    crate::error::Expected::Between(-limits[k], limits[k]),
                );
            }
        }
        crate::error::check_all(&checks)
    }

    /// Linear interpolation between `self` (at `t = 0`) and `next` (at `t = 1`), for rendering.
    pub fn lerp(&self, next: &BallState, t: f64) -> BallState {
        BallState {
            pos: self.pos.lerp(next.pos, t),
            vel: self.vel.lerp(next.vel, t),
            spin: self.spin.lerp(next.spin, t),
        }
    }

    /// Mechanical energy per unit mass (J/kg): kinetic + potential `g·y` (rotation excluded).
    pub fn specific_energy(&self, gravity: f64) -> f64 {
        0.5 * self.vel.length_squared() + gravity * self.pos.y
    }
}
