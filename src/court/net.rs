//! The net: 0.914 m at the centre strap, 1.07 m at the posts, with a parabolic sag between.

use crate::error::{positive, Error, Result};
use crate::flight::BallState;
use glam::DVec3;

/// The net's height profile across the court (`x`, m). Beyond the posts there is no net.
///
/// Sag: the cord hangs as a parabola from its supports (posts, or singles sticks) to the
/// centre strap, `h(x) = h_c + (h_s − h_c)·(x / x_s)²`, a good approximation of the shallow
/// catenary of a tensioned cord. With singles sticks the cord is held at post height from
/// each stick out to its post.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Net {
    /// Height at the centre strap, m (ITF: 0.914).
    pub centre_height: f64,
    /// Height at the posts (and singles sticks), m (ITF: 1.07).
    pub post_height: f64,
    /// Distance of each post from the centre line, m (ITF: 10.97/2 + 0.914 = 6.399).
    pub post_x: f64,
    /// `Some(x)`: singles sticks at `±x` (ITF: 8.23/2 + 0.914 = 5.029); `None`: doubles net.
    pub singles_sticks: Option<f64>,
}

/// The default is the singles net ([`Net::singles`]), as for [`crate::sim::SimConfig`].
impl Default for Net {
    fn default() -> Self {
        Net::singles()
    }
}

/// The named nets.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NetKind {
    /// [`Net::singles`] (with singles sticks).
    #[default]
    Singles,
    /// [`Net::doubles`].
    Doubles,
}

crate::names::named!(NetKind {
    NetKind::Singles => "singles",
    NetKind::Doubles => "doubles",
});

impl NetKind {
    /// The net's profile.
    pub fn net(self) -> Net {
        match self {
            NetKind::Singles => Net::singles(),
            NetKind::Doubles => Net::doubles(),
        }
    }
}

impl Net {
    /// Radius of the cord (or cable) along the top of the net, m: the ITF's largest, 0.8 cm
    /// across (rule 3). A ball whose centre comes within its radius plus this of the cord's
    /// axis touches it.
    pub const CORD_RADIUS: f64 = 0.004;
    /// Normal restitution of a ball on the taut, band-covered cord.
    pub const CORD_RESTITUTION: f64 = 0.3;
    /// Friction coefficient between ball and cord band.
    pub const CORD_FRICTION: f64 = 0.3;

    /// A doubles net: supported by the posts only.
    pub fn doubles() -> Net {
        Net {
            centre_height: 0.914,
            post_height: 1.07,
            post_x: 6.399,
            singles_sticks: None,
        }
    }

    /// A singles net: singles sticks 0.914 m outside the singles sidelines.
    pub fn singles() -> Net {
        Net {
            singles_sticks: Some(5.029),
            ..Net::doubles()
        }
    }

    /// A flat net of height `h` across the posts, as the paper's model has it.
    pub fn flat(h: f64) -> Net {
        Net {
            centre_height: h,
            post_height: h,
            ..Net::doubles()
        }
    }

    /// Checks heights and positions (positive, finite; sticks inside the posts).
    pub fn validate(&self) -> Result<()> {
        positive("net.centre_height", self.centre_height)?;
        positive("net.post_height", self.post_height)?;
        positive("net.post_x", self.post_x)?;
        if let Some(s) = self.singles_sticks {
            positive("net.singles_sticks", s)?;
            if s > self.post_x {
                return Err(Error::Geometry {
                    field: "net.singles_sticks",
                    reason: "the singles sticks must stand inside the posts",
                });
            }
        }
        Ok(())
    }

    /// The state just after a ball touching the cord at state `s` (centre at the ball's
    /// radius plus [`Net::CORD_RADIUS`] from the cord's axis, above it): an impulse along the
    /// normal from the axis to the centre, in the vertical plane across the net, returns
    /// [`Net::CORD_RESTITUTION`] of the approach speed; Coulomb friction
    /// ([`Net::CORD_FRICTION`]) slows the tangential velocity by at most as much as it
    /// takes, without reversing it; the spin is halved. Energy never rises.
    #[inline(never)]
    pub fn deflect(&self, s: &BallState) -> BallState {
        let axis_y = self.height_at(s.pos.x) - Net::CORD_RADIUS;
        let d = DVec3::new(0.0, s.pos.y - axis_y, s.pos.z);
        let len = crate::math::length(d);
        if len == 0.0 {
            return *s;
        }
        let n = d * (1.0 / len);
        let vn = s.vel.dot(n);
        if vn >= 0.0 {
            // Already leaving the cord.
            return *s;
        }
        let vt = s.vel - n * vn;
        let vt_len = crate::math::length(vt);
        let loss = Net::CORD_FRICTION * (1.0 + Net::CORD_RESTITUTION) * -vn;
        let keep = if vt_len > 0.0 {
            (1.0 - loss / vt_len).max(0.0)
        } else {
            0.0
        };
        BallState {
            pos: s.pos,
            vel: vt * keep - n * (Net::CORD_RESTITUTION * vn),
            spin: s.spin * 0.5,
        }
    }

    /// The greatest height of the top of the net, m: at the posts or at the centre strap.
    pub fn top(&self) -> f64 {
        self.post_height.max(self.centre_height)
    }

    /// Height of the top of the net (m) at `x` (m); 0 beyond the posts.
    pub fn height_at(&self, x: f64) -> f64 {
        let ax = crate::math::abs(x);
        if ax > self.post_x {
            return 0.0;
        }
        let span = self.singles_sticks.unwrap_or(self.post_x);
        if ax >= span {
            return self.post_height;
        }
        let u = ax / span;
        self.centre_height + (self.post_height - self.centre_height) * u * u
    }
}
