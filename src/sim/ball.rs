//! One ball in a [`super::Simulation`] and its internal step with in-step events.

use super::events::{Call, Event, EventKind, OutReason};
use super::SimConfig;
use crate::court::{bounce, Area, Net, Region, Side};
use crate::error::Result;
use crate::flight::{Axis, BallState, Flight};
use alloc::vec::Vec;
use glam::DVec3;

/// Identifies a ball in a [`super::Simulation`]; never reused while the ball is in play.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BallId(pub u32);

/// Per-ball options at launch.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LaunchOptions {
    /// The region the ball must land in, for line calls. `None`: the singles half across the
    /// net from the launch point.
    pub region: Option<Region>,
}

/// A ball rolling without slipping at centre `pos` with velocity `vel` (vertical part
/// dropped): spin `(ŷ × v)/r`, the topspin of rolling forward.
fn rolling_state(pos: DVec3, vel: DVec3, r: f64) -> BallState {
    let v = DVec3::new(vel.x, 0.0, vel.z);
    BallState {
        pos,
        vel: v,
        spin: DVec3::Y.cross(v) * (1.0 / r),
    }
}

/// Most state-changing events (bounce, net) handled within one internal step.
const MAX_CONTACTS_PER_STEP: usize = 4;
/// Fraction of its speed along the net plane a ball keeps after running into the net.
const NET_KEEP: f64 = 0.2;
/// Fraction of its speed towards the net a ball keeps, reversed, after running into it.
const NET_REBOUND: f64 = 0.1;

#[derive(Clone, Debug)]
pub(crate) struct Slot {
    pub id: BallId,
    pub prev: BallState,
    pub state: BallState,
    pub region: Region,
    pub bounces: u32,
    pub steps: u32,
    /// Rolling on the court (its bounce became too small): centre at one radius, no vertical
    /// velocity, decelerated by rolling resistance, spin that of rolling without slipping.
    pub rolling: bool,
    /// The first contact (bounce, net, cord) of the last step: the fraction of the step at
    /// which it happened, in `[0, 1]`, and the centre there. Rendering passes through it, so
    /// a ball drawn between two step states touches the court at a bounce even when the step
    /// is long (a straight blend would cut the corner by centimetres at 1/30 s).
    pub kink: Option<(f64, DVec3)>,
}

impl Slot {
    pub fn new(id: BallId, state: BallState, options: LaunchOptions) -> Slot {
        let region = options
            .region
            .unwrap_or(Region::SinglesHalf(Side::of(state.pos.z).opposite()));
        Slot {
            id,
            prev: state,
            state,
            region,
            bounces: 0,
            steps: 0,
            rolling: false,
            kink: None,
        }
    }

    /// The state to draw `a ∈ [0, 1]` of the way from the previous step state to the last:
    /// a blend of the two, its position through the step's first contact if it had one.
    pub fn blended(&self, a: f64) -> BallState {
        let (pos, spin) = self.drawn(a);
        BallState {
            pos,
            vel: self.prev.vel.lerp(self.state.vel, a),
            spin,
        }
    }

    /// The position and spin of [`Slot::blended`] (what a renderer draws), without the
    /// velocity.
    #[inline]
    pub fn drawn(&self, a: f64) -> (DVec3, DVec3) {
        let spin = self.prev.spin.lerp(self.state.spin, a);
        let pos = match self.kink {
            None => self.prev.pos.lerp(self.state.pos, a),
            Some((th, p)) if a < th => self.prev.pos.lerp(p, a / th),
            Some((th, p)) if th < 1.0 => p.lerp(self.state.pos, (a - th) / (1.0 - th)),
            Some((_, p)) => p,
        };
        (pos, spin)
    }

    /// One internal step from simulation time `t0`; pushes this step's events in order.
    /// Returns whether the ball is still in play.
    pub fn advance(
        &mut self,
        flight: &Flight,
        config: &SimConfig,
        t0: f64,
        mut first: Option<BallState>,
        events: &mut Vec<Event>,
    ) -> Result<bool> {
        self.prev = self.state;
        self.kink = None;
        let h = flight.step();
        let r = flight.radius();
        let net = &config.net;
        let mut s = self.state;
        let mut elapsed = 0.0;
        if self.rolling {
            // (`prev` is already the last state, for the render interpolation.)
            return Ok(self.roll(h, flight, config, t0, events));
        }
        if let Some(end) = first {
            if let Some(alive) = self.step_without_events(end, flight, config, t0, events) {
                return Ok(alive);
            }
        }
        let mut push = |time: f64, point: DVec3, kind: EventKind| {
            events.push(Event {
                ball: self.id,
                time,
                point,
                kind,
            })
        };
        for _ in 0..MAX_CONTACTS_PER_STEP {
            let rem = h - elapsed;
            if rem <= 0.0 {
                break;
            }
            // The first segment, a whole step from the last state, may come precomputed
            // (stepped together with another ball: the same bits).
            let seg = match first.take() {
                Some(end) => Flight::checked(&s, end, rem, t0)?,
                None => flight.segment(&s, rem, t0 + elapsed)?,
            };
            let at = |th: f64| t0 + elapsed + th * rem;
            let ground = if s.pos.y > r {
                seg.crossing(Axis::Y, r)
            } else {
                None
            };
            // The whole step a radius above the net's top (more, by far, than rounding):
            // the mesh and cord searches below would find nothing, so they are skipped.
            let above_net = seg.lowest_bound() > net.top() + r + 1e-9;
            // The ball's front reaches the net plane: centre one radius short of it.
            let touch_level = if above_net {
                None
            } else if s.pos.z < -r {
                Some(-r)
            } else if s.pos.z > r {
                Some(r)
            } else {
                None
            };
            let touch = touch_level.and_then(|lv| seg.crossing(Axis::Z, lv).map(|th| (th, lv)));
            let limit = ground.unwrap_or(f64::INFINITY);
            let rc = Net::CORD_RADIUS;
            let within = |p: DVec3| crate::math::abs(p.x) <= net.post_x;
            // The front reaches the net plane below the cord: the mesh.
            let mut net_hit = touch.and_then(|(th, lv)| {
                let p = seg.position(th);
                (th <= limit && within(p) && p.y < net.height_at(p.x) - rc)
                    .then_some((th, Some(lv)))
            });
            // The cord: the centre within a radius of its surface.
            if let Some(th) = (!above_net)
                .then(|| seg.cord_contact(r + rc, net))
                .flatten()
            {
                if th <= limit && within(seg.position(th)) && net_hit.is_none_or(|m| th < m.0) {
                    net_hit = Some((th, None));
                }
            }
            let contact = match (ground, net_hit) {
                (Some(g), Some((n, lv))) if n < g => Some((n, Some(lv))),
                (Some(g), _) => Some((g, None)),
                (None, Some((n, lv))) => Some((n, Some(lv))),
                (None, None) => None,
            };
            let limit = contact.map_or(f64::INFINITY, |c| c.0);
            if let Some(th) = seg.crossing(Axis::Z, 0.0) {
                if th <= limit {
                    let p = seg.position(th);
                    push(
                        at(th),
                        p,
                        EventKind::NetCrossing {
                            clearance: p.y - net.height_at(p.x),
                        },
                    );
                }
            }
            let Some((th, net_level)) = contact else {
                s = seg.end;
                break;
            };
            let mut c = BallState {
                pos: seg.position(th),
                vel: seg.velocity(th),
                spin: s.spin,
            };
            let when = at(th);
            elapsed += th * rem;
            if self.kink.is_none() {
                self.kink = Some(((elapsed / h).clamp(0.0, 1.0), c.pos));
            }
            if let Some(mesh) = net_level {
                let below = c.pos.y < net.height_at(c.pos.x) - rc;
                if mesh.is_none() && !below {
                    let out = net.deflect(&c);
                    push(
                        when,
                        c.pos,
                        EventKind::NetCord {
                            over: out.vel.z * c.vel.z > 0.0,
                            vel_in: c.vel,
                            vel_out: out.vel,
                        },
                    );
                    s = out;
                    continue;
                }
                if let Some(lv) = mesh {
                    c.pos.z = lv;
                }
                c.vel = DVec3::new(
                    c.vel.x * NET_KEEP,
                    c.vel.y.min(0.0) * NET_KEEP,
                    -c.vel.z * NET_REBOUND,
                );
                c.spin *= NET_KEEP;
                push(when, c.pos, EventKind::NetHit);
                s = c;
                continue;
            }
            c.pos.y = r;
            let out = bounce(&config.surface, &config.flight.physics.ball, &c);
            self.bounces += 1;
            let point = DVec3::new(c.pos.x, 0.0, c.pos.z);
            let call = Call {
                region: self.region,
                is_in: self.region.call_on(&config.court, point.x, point.z, r),
                area: Area::on(&config.court, point.x, point.z),
                first: self.bounces == 1,
            };
            push(
                when,
                point,
                EventKind::Bounce {
                    index: self.bounces,
                    call,
                    vel_in: c.vel,
                    vel_out: out.vel,
                },
            );
            s = out;
            if self.bounces >= config.max_bounces {
                push(
                    when,
                    point,
                    EventKind::OutOfPlay {
                        reason: OutReason::MaxBounces,
                    },
                );
                self.state = s;
                return Ok(false);
            }
            if out.vel.y < config.rest_speed {
                // Too small a bounce to fly: the ball rolls for the rest of the step.
                self.rolling = true;
                self.state = rolling_state(DVec3::new(point.x, r, point.z), out.vel, r);
                let rest = h - elapsed;
                return Ok(self.roll(rest, flight, config, when, events));
            }
        }
        Ok(self.finish(s, flight, config, t0 + h, events))
    }

    /// Rolls for `dt` s from time `t0`: constant deceleration `c_rr·g` against the horizontal
    /// velocity (air drag neglected at rolling speeds), exactly; at rest within the step it
    /// leaves play (`AtRest`, at the rest point); rolling into the net it stops there
    /// (`NetHit`, then `AtRest`). Returns whether it is still in play.
    fn roll(
        &mut self,
        dt: f64,
        flight: &Flight,
        config: &SimConfig,
        t0: f64,
        events: &mut Vec<Event>,
    ) -> bool {
        let r = flight.radius();
        let s = self.state;
        let v = DVec3::new(s.vel.x, 0.0, s.vel.z);
        let speed = crate::math::length(v);
        let decel = config.surface.rolling_resistance * config.flight.physics.gravity;
        // Time to rest, and the time actually rolled in this step.
        let t_rest = if decel > 0.0 {
            speed / decel
        } else {
            f64::INFINITY
        };
        let mut t = if speed > 0.0 { dt.min(t_rest) } else { 0.0 };
        let dir = if speed > 0.0 {
            v * (1.0 / speed)
        } else {
            DVec3::ZERO
        };
        let at = |t: f64| s.pos + v * t - dir * (0.5 * decel * t * t);
        // The net: the ball's front reaching the net plane within the posts stops it there.
        let net = &config.net;
        let level = if s.pos.z < -r {
            Some(-r)
        } else if s.pos.z > r {
            Some(r)
        } else {
            None
        };
        let mut blocked = false;
        if let (Some(lv), true) = (level, t > 0.0) {
            let end = at(t);
            if (s.pos.z < lv) != (end.z < lv) {
                // z(τ) = z0 + v_z τ − ½ a_z τ² = lv: the smaller positive root.
                let (vz, az) = (v.z, decel * dir.z);
                let (a, b, c) = (-0.5 * az, vz, s.pos.z - lv);
                let tau = if a.abs() < 1e-12 {
                    -c / b
                } else {
                    let disc = (b * b - 4.0 * a * c).max(0.0);
                    let q = -0.5 * (b + b.signum() * crate::math::sqrt(disc));
                    let (r1, r2) = (q / a, c / q);
                    let pick = |x: f64| if x > 0.0 && x <= t { x } else { f64::INFINITY };
                    pick(r1).min(pick(r2))
                };
                let hit = at(tau);
                if tau.is_finite() && crate::math::abs(hit.x) <= net.post_x {
                    t = tau;
                    blocked = true;
                }
            }
        }
        let p = at(t);
        let stopped = blocked || t >= t_rest || speed == 0.0;
        let vel = if stopped {
            DVec3::ZERO
        } else {
            v * (1.0 - decel * t / speed)
        };
        let end = rolling_state(DVec3::new(p.x, r, p.z), vel, r);
        if stopped {
            self.state = end;
            let time = t0 + t;
            let id = self.id;
            if blocked {
                events.push(Event {
                    ball: id,
                    time,
                    point: end.pos,
                    kind: EventKind::NetHit,
                });
            }
            events.push(Event {
                ball: id,
                time,
                point: end.pos,
                kind: EventKind::OutOfPlay {
                    reason: OutReason::AtRest,
                },
            });
            return false;
        }
        self.finish(end, flight, config, t0 + dt, events)
    }

    /// The step from the last state to `end` (the whole step's integration) when it holds no
    /// event: above the ground at the end and wholly on one side of the net, more than a
    /// radius from its plane — most steps. Then the step is its segment's end, exactly as the
    /// event search of [`Slot::advance`] would conclude; `None` when it may hold an event.
    #[inline(always)]
    pub fn step_without_events(
        &mut self,
        end: BallState,
        flight: &Flight,
        config: &SimConfig,
        t0: f64,
        events: &mut Vec<Event>,
    ) -> Option<bool> {
        let r = flight.radius();
        let (z0, z1) = (self.state.pos.z, end.pos.z);
        let reach = r + crate::court::Net::CORD_RADIUS;
        let clear = (z0 < -reach && z1 < -reach) || (z0 > reach && z1 > reach);
        if !(end.pos.y > r && clear && end.is_finite()) {
            return None;
        }
        self.prev = self.state;
        self.kink = None;
        Some(self.finish(end, flight, config, t0 + flight.step(), events))
    }

    /// Ends a step at state `s` (time `t_end`): counts it, and takes the ball out of play if
    /// it sank, left the play area or ran out of time. Returns whether it is still in play.
    #[inline(always)]
    fn finish(
        &mut self,
        s: BallState,
        flight: &Flight,
        config: &SimConfig,
        t_end: f64,
        events: &mut Vec<Event>,
    ) -> bool {
        let r = flight.radius();
        // Sank below the surface within one step of a small bounce (a coarse step: the
        // contact went unseen): it no longer flies, it rolls from there.
        let s = if s.pos.y < r && !self.rolling {
            self.rolling = true;
            rolling_state(DVec3::new(s.pos.x, r, s.pos.z), s.vel, r)
        } else {
            s
        };
        self.state = s;
        self.steps = self.steps.saturating_add(1);
        let horizontal2 = s.pos.x * s.pos.x + s.pos.z * s.pos.z;
        let reason = if horizontal2 > config.play_radius * config.play_radius {
            Some(OutReason::LeftPlayArea)
        } else if self.steps >= flight.step_limit() {
            Some(OutReason::TimeLimit)
        } else {
            None
        };
        if let Some(reason) = reason {
            events.push(Event {
                ball: self.id,
                time: t_end,
                point: s.pos,
                kind: EventKind::OutOfPlay { reason },
            });
            return false;
        }
        true
    }
}
