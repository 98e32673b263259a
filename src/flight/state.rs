//! The state of a ball in flight.

use glam::DVec3;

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
