//! The simulation a game steps every frame: any number of balls, advanced with a fixed
//! internal step and an accumulator, so that the sequence of internal states is the same,
//! bit for bit, whatever the frame pattern; rendering reads an interpolated state.
//!
//! Each internal step locates its events inside the step (net, bounce), applies them at their
//! exact instant and finishes the step from there, so the ball stays on the step grid.

mod ball;
mod drop;
mod events;
mod path;
mod set;
mod snapshot;

pub use ball::{BallId, LaunchOptions};
pub use drop::drop_test;
pub use events::{Call, Event, EventKind, EventType, OutReason};
pub use path::{Knot, PathEnd};
pub use snapshot::VERSION as SNAPSHOT_VERSION;

use crate::court::{Court, Net, Surface};
use crate::error::{between, finite, non_negative, Error, Result};
use crate::flight::{BallState, Flight, FlightConfig};
use alloc::vec::Vec;
use ball::Slot;
use set::BallSet;

/// Smallest internal step a simulation (or an aim) accepts, s: 10 kHz.
pub const MIN_STEP: f64 = 1e-4;
/// Largest `max_frame` a simulation accepts, s.
pub const MAX_FRAME: f64 = 1.0;
/// Most balls one simulation holds.
pub const MAX_BALLS: usize = 100_000;
/// Most force evaluations one [`Simulation::step`] call spends (about a second of work in
/// wasm); the rest of the frame is dropped, as a frame longer than `max_frame` is.
pub const MAX_STEP_EVALUATIONS: u64 = 10_000_000;

/// Everything a [`Simulation`] is configured with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimConfig {
    /// Ball, air, integrator, internal step, flight limits.
    pub flight: FlightConfig,
    /// Court surface for the bounce.
    pub surface: Surface,
    /// The net.
    pub net: Net,
    /// The court's lines, for line calls (default the full court; see
    /// [`crate::court::CourtKind`], whose `net` gives a stage court's net).
    pub court: Court,
    /// A ball is removed after this many bounces (default 12).
    pub max_bounces: u32,
    /// A ball whose rebound is slower than this vertically (m/s) stops bouncing and rolls,
    /// decelerated by the surface's rolling resistance, until it is at rest (default 0.3).
    pub rest_speed: f64,
    /// Longest frame `dt` (s) one [`Simulation::step`] call simulates; the excess is dropped
    /// so a paused tab does not make the next frame simulate minutes (default 0.25).
    pub max_frame: f64,
    /// A ball further than this from the court centre, horizontally (m), is removed
    /// (default 40).
    pub play_radius: f64,
}

impl SimConfig {
    /// Checks every field: the flight ([`FlightConfig::build`]) with a step in
    /// `[MIN_STEP, 0.1]`, the surface, the net, `rest_speed >= 0`, `max_frame` in
    /// `(0, MAX_FRAME]` and `play_radius > 0`.
    pub fn validate(&self) -> Result<()> {
        self.flight.build()?;
        between("step", self.flight.step, MIN_STEP, 0.1)?;
        self.surface.validate()?;
        self.net.validate()?;
        self.court.validate()?;
        use crate::error::Expected::{Between, NonNegative, Positive};
        crate::error::check_all(&[
            ("rest_speed", self.rest_speed, NonNegative),
            ("max_frame", self.max_frame, Positive),
            ("max_frame", self.max_frame, Between(0.0, MAX_FRAME)),
            ("play_radius", self.play_radius, Positive),
        ])
    }
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            flight: FlightConfig::default(),
            surface: Surface::hard(),
            net: Net::singles(),
            court: Court::default(),
            max_bounces: 12,
            rest_speed: 0.3,
            max_frame: 0.25,
            play_radius: 40.0,
        }
    }
}

/// One ball's step when it may hold an event (see [`Slot::advance`]); a ball whose state
/// stops being finite leaves play alone, with an `outOfPlay` event of reason `NonFinite`.
fn step_with_events(
    b: &mut Slot,
    flight: &Flight,
    config: &SimConfig,
    t0: f64,
    end: BallState,
    events: &mut Vec<Event>,
) -> bool {
    let start = b.state;
    match b.advance(flight, config, t0, Some(end), events) {
        Ok(alive) => alive,
        Err(_) => {
            events.push(Event {
                ball: b.id,
                time: t0,
                point: start.pos,
                kind: EventKind::OutOfPlay {
                    reason: OutReason::NonFinite,
                },
            });
            false
        }
    }
}

/// A set of balls in flight over one court.
#[derive(Clone, Debug)]
pub struct Simulation {
    config: SimConfig,
    flight: Flight,
    steps: u64,
    accumulator: f64,
    balls: BallSet,
    events: Vec<Event>,
    /// Scratch: positions of the balls leaving play in the step in progress.
    dead: Vec<usize>,
}

impl Simulation {
    /// A simulation with a validated `config` (see [`SimConfig::validate`]).
    pub fn new(config: SimConfig) -> Result<Simulation> {
        config.validate()?;
        let flight = config.flight.build()?;
        Ok(Simulation {
            config,
            flight,
            steps: 0,
            accumulator: 0.0,
            balls: BallSet::default(),
            events: Vec::new(),
            dead: Vec::new(),
        })
    }

    /// The configuration.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The validated flight (forces, integrator, step).
    pub fn flight(&self) -> &Flight {
        &self.flight
    }

    /// Replaces the court surface (takes effect at the next contact).
    pub fn set_surface(&mut self, surface: Surface) -> Result<()> {
        surface.validate()?;
        self.config.surface = surface;
        Ok(())
    }

    /// Replaces the wind (m/s; each component within ±50), from the next internal step on.
    pub fn set_wind(&mut self, wind: glam::DVec3) -> Result<()> {
        let mut flight = self.config.flight;
        flight.physics.wind = wind;
        self.flight = flight.build()?;
        self.config.flight = flight;
        Ok(())
    }

    /// Internal steps taken since creation.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Simulated time (s): internal steps × step.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.flight.step()
    }

    /// Fraction of an internal step (in `[0, 1]`) by which the frame time runs ahead of the
    /// last internal state: the blend for [`Simulation::interpolated`] (1 while
    /// [`Simulation::step_until`] holds the simulation with more than a step accumulated).
    pub fn alpha(&self) -> f64 {
        (self.accumulator / self.flight.step()).min(1.0)
    }

    /// Adds a ball with initial state `state`; it starts moving at the next internal step
    /// (launches are aligned to the step grid, so its flight is independent of the frame
    /// at which it was launched).
    pub fn launch(&mut self, state: BallState, options: LaunchOptions) -> Result<BallId> {
        self.check_launch(&state)?;
        if self.balls.len() >= MAX_BALLS {
            return Err(Error::Geometry {
                field: "state",
                reason: "the simulation is full (100000 balls)",
            });
        }
        Ok(self.balls.insert(|id| Slot::new(id, state, options)))
    }

    /// Puts ball `id` back into play from `state`, keeping its id (a game relaunching the
    /// same ball): as a [`Simulation::launch`], in O(1). `Ok(false)` if there is no ball with
    /// this id.
    pub fn relaunch(
        &mut self,
        id: BallId,
        state: BallState,
        options: LaunchOptions,
    ) -> Result<bool> {
        self.check_launch(&state)?;
        Ok(match self.balls.get_mut(id) {
            Some(b) => {
                *b = Slot::new(id, state, options);
                true
            }
            None => false,
        })
    }

    /// Removes a ball in O(1) (the last ball takes its place in [`Simulation::ids`] order);
    /// `false` if there was none with this id.
    pub fn remove(&mut self, id: BallId) -> bool {
        self.balls.remove(id)
    }

    fn check_launch(&self, state: &BallState) -> Result<()> {
        state.validate()?;
        if state.pos.y < self.flight.radius() {
            return Err(Error::Geometry {
                field: "state.pos.y",
                reason: "the ball's centre must be at least its radius above the court",
            });
        }
        Ok(())
    }

    /// Removes every ball.
    pub fn clear(&mut self) {
        self.balls.clear();
    }

    /// Ids of the balls in play, in stepping order (launch order until a removal moves the
    /// last ball into the removed one's place).
    pub fn ids(&self) -> impl Iterator<Item = BallId> + '_ {
        self.balls.slots().iter().map(|b| b.id)
    }

    /// Number of balls in play.
    pub fn len(&self) -> usize {
        self.balls.len()
    }

    /// Whether no ball is in play.
    pub fn is_empty(&self) -> bool {
        self.balls.len() == 0
    }

    /// The last internal state of ball `id`.
    pub fn state(&self, id: BallId) -> Option<BallState> {
        self.slot(id).map(|b| b.state)
    }

    /// The state of ball `id` blended [`Simulation::alpha`] of the way from the previous
    /// internal state to the last one, for rendering at frame time.
    pub fn interpolated(&self, id: BallId) -> Option<BallState> {
        let a = self.alpha();
        self.slot(id).map(|b| b.blended(a))
    }

    /// Each ball's id and the position (m) and spin (rad/s) it is drawn with (those of
    /// [`Simulation::interpolated`]), in launch order: what a render buffer needs.
    pub fn drawn(&self) -> impl Iterator<Item = (BallId, glam::DVec3, glam::DVec3)> + '_ {
        let a = self.alpha();
        self.balls.slots().iter().map(move |b| {
            let (pos, spin) = b.drawn(a);
            (b.id, pos, spin)
        })
    }

    /// Calls `f` with each ball's id and interpolated state, in launch order.
    pub fn for_each_interpolated(&self, mut f: impl FnMut(BallId, &BallState)) {
        let a = self.alpha();
        for b in self.balls.slots() {
            f(b.id, &b.blended(a));
        }
    }

    /// The events of the internal steps taken by the last [`Simulation::step`] (or
    /// [`Simulation::tick`]) call, in order.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Advances by a frame of `dt` seconds (finite; a negative `dt` counts as 0 and at most
    /// `max_frame` is used):
    /// takes as many fixed internal steps as the accumulated time allows. Returns the number
    /// of internal steps taken. Events of these steps replace the previous ones.
    pub fn step(&mut self, dt: f64) -> Result<u32> {
        self.step_until(dt, u64::MAX)
    }

    /// As [`Simulation::step`], but takes no internal step past step number `until` (see
    /// [`Simulation::steps`]): the rest of the frame stays accumulated (at most `max_frame`
    /// of it) for the next call. A game holds the ball at a moment it scheduled (a hit on a
    /// given step) this way, at any frame rate.
    pub fn step_until(&mut self, dt: f64, until: u64) -> Result<u32> {
        finite("dt", dt)?;
        // A negative frame (timer skew: the first requestAnimationFrame timestamp can precede
        // performance.now()) advances nothing.
        let dt = dt.max(0.0).min(self.config.max_frame);
        self.events.clear();
        self.accumulator += dt;
        let h = self.flight.step();
        let stages = self.flight.config().integrator.stages() as u64;
        let mut spent = 0u64;
        let mut n = 0;
        while self.accumulator >= h && self.steps < until {
            let cost = self.balls.len() as u64 * stages;
            if n > 0 && spent + cost > MAX_STEP_EVALUATIONS {
                // Out of this call's work: drop the rest of the frame.
                self.accumulator = 0.0;
                break;
            }
            spent += cost;
            self.accumulator -= h;
            self.advance();
            n += 1;
        }
        // Held before `until`: keep the frame time for later, bounded like one frame (a step
        // when that is longer). Without a hold it is below a step already.
        self.accumulator = self.accumulator.min(self.config.max_frame.max(h));
        Ok(n)
    }

    /// Takes exactly one internal step (events replace the previous ones).
    pub fn tick(&mut self) {
        self.events.clear();
        self.advance()
    }

    fn advance(&mut self) {
        let t0 = self.time();
        let h = self.flight.step();
        let (flight, config, events) = (&self.flight, &self.config, &mut self.events);
        let dead = &mut self.dead;
        dead.clear();
        let slots = self.balls.slots_mut();
        let n = slots.len();
        // Four balls at a time (two SIMD vectors on wasm), then the last two (a padded four),
        // then one: their whole-step ends.
        let mut i = 0;
        while i < n {
            let mut ends = [None; 4];
            let taken = if i + 4 <= n {
                let s = &slots[i..i + 4];
                let quad =
                    flight.step_quad([&s[0].state, &s[1].state, &s[2].state, &s[3].state], h);
                ends = quad.map(Some);
                4
            } else if i + 2 <= n {
                // Two left: a four-ball step with each twice (the same bits; no third copy of
                // the integrators for one vector in the module).
                let (a, b) = (&slots[i].state, &slots[i + 1].state);
                let [ea, eb, _, _] = flight.step_quad([a, b, a, b], h);
                (ends[0], ends[1]) = (Some(ea), Some(eb));
                2
            } else {
                let i_ = flight.config().integrator;
                ends[0] = Some(i_.step(flight.forces(), &slots[i].state, h));
                1
            };
            // Most steps hold no event; the others finish from the whole-step end. Balls
            // leaving play are removed after.
            for (j, end) in ends.into_iter().take(taken).enumerate() {
                let Some(end) = end else { continue };
                let k = i + j;
                let b = &mut slots[k];
                let alive = match b.step_without_events(end, flight, config, t0, events) {
                    Some(alive) => alive,
                    None => step_with_events(b, flight, config, t0, end, events),
                };
                if !alive {
                    dead.push(k);
                }
            }
            i += taken;
        }
        self.balls.remove_positions(dead);
        self.steps += 1;
    }

    /// Predicts ball `id`'s path without changing the simulation: its centre at every
    /// internal step (and at each contact) from its last internal state until its
    /// `bounces`-th bounce, where the path ends (0: until it leaves play), `horizon` seconds
    /// have passed, or it leaves play. Returns the points and the events on the way.
    pub fn predict(
        &self,
        id: BallId,
        bounces: u32,
        horizon: f64,
    ) -> Result<(Vec<glam::DVec3>, Vec<Event>)> {
        let (mut points, mut events) = (Vec::new(), Vec::new());
        self.predict_into(id, bounces, horizon, &mut points, &mut events)?;
        Ok((points, events))
    }

    /// [`Simulation::predict`] into `points` and `events` (cleared first): no allocation once
    /// they have grown to the path's size.
    pub fn predict_into(
        &self,
        id: BallId,
        bounces: u32,
        horizon: f64,
        points: &mut Vec<glam::DVec3>,
        events: &mut Vec<Event>,
    ) -> Result<()> {
        non_negative("horizon", horizon)?;
        points.clear();
        events.clear();
        let mut b = self.slot(id).cloned().ok_or(Error::UnknownId {
            kind: "ball",
            id: id.0,
        })?;
        let h = self.flight.step();
        let flight = &self.flight;
        // The path ends at the `bounces`-th bounce: the step holding it stops there, as a
        // step does at the simulation's own last bounce (that event is not the real ball's).
        let mut config = self.config;
        let stop = (bounces > 0).then(|| b.bounces.saturating_add(bounces));
        if let Some(stop) = stop {
            config.max_bounces = config.max_bounces.min(stop);
        }
        points.push(b.state.pos);
        let mut k = 0u32;
        while k < flight.step_limit() && (k as f64) * h < horizon {
            let t0 = self.time() + k as f64 * h;
            let before = events.len();
            // A state that stops being finite ends the prediction there.
            let Some(alive) = self.step_copy(&config, &mut b, t0, events) else {
                break;
            };
            for e in &events[before..] {
                if matches!(e.kind, EventKind::Bounce { .. }) {
                    points.push(e.point + glam::DVec3::Y * flight.radius());
                }
            }
            k += 1;
            if stop.is_some_and(|s| b.bounces >= s) {
                // Ended at the bounce (its point is the last); the real ball plays on.
                if b.bounces < self.config.max_bounces {
                    events.pop();
                }
                break;
            }
            points.push(b.state.pos);
            if !alive {
                break;
            }
        }
        Ok(())
    }

    /// One internal step from `t0` of `b`, a copy of a ball (predictions), under `config`,
    /// its events pushed onto `events`: whether it is still in play; `None` if its state
    /// stopped being finite.
    fn step_copy(
        &self,
        config: &SimConfig,
        b: &mut Slot,
        t0: f64,
        events: &mut Vec<Event>,
    ) -> Option<bool> {
        let flight = &self.flight;
        let end = flight
            .config()
            .integrator
            .step(flight.forces(), &b.state, flight.step());
        match b.step_without_events(end, flight, config, t0, events) {
            Some(alive) => Some(alive),
            None => b.advance(flight, config, t0, Some(end), events).ok(),
        }
    }

    fn slot(&self, id: BallId) -> Option<&Slot> {
        self.balls.get(id)
    }
}
