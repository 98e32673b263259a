//! Flight: the state, the integrators, in-step events, and flying a launch to its first
//! ground contact (the paper's implicit functions `x̄`, `ȳ_net`, `τ̄`).

mod compare;
mod events;
mod integrator;
mod landing;
mod launch;
mod state;

pub use compare::{compare_integrators, Comparison, MethodPath};
pub use events::{Axis, Segment};
pub use integrator::Integrator;
pub use landing::{Gate, Landing, NetPass};
pub use launch::Launch;
pub use state::{BallState, MAX_POSITION, MAX_SPEED, MAX_SPIN};

use crate::error::{Error, Expected, Result};
use crate::model::{Forces, Physics};

/// Default internal step: 1/30 s. Classic RK4 at this step lands within a few micrometres of
/// a high-accuracy reference over a rally shot (see the tests against SciPy), closer than the
/// paper's Heun at 1/120 s for half its force evaluations.
pub const DEFAULT_STEP: f64 = 1.0 / 30.0;

/// How a flight is integrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightConfig {
    /// Ball, air and gravity.
    pub physics: Physics,
    /// The one-step method (default classic RK4; the paper uses Heun).
    pub integrator: Integrator,
    /// Fixed internal step in s, in `(0, 0.1]` (default [`DEFAULT_STEP`]).
    pub step: f64,
    /// Longest flight integrated, in s, in `(0, 600]` (default 30).
    pub max_time: f64,
    /// Most steps taken by one flight, `>= 1` (default 100 000).
    pub max_steps: u32,
}

impl Default for FlightConfig {
    fn default() -> Self {
        FlightConfig {
            physics: Physics::default(),
            integrator: Integrator::Rk4,
            step: DEFAULT_STEP,
            max_time: 30.0,
            max_steps: 100_000,
        }
    }
}

impl FlightConfig {
    /// The configuration as numbers, in this order: ball radius, mass and inertia factor, air
    /// density, gravity, the aero fit's and the integrator's [`crate::Named`] codes, step,
    /// maximum time, wind x, y, z, the ball's restitution scale and slope (the bindings' and
    /// the snapshots' shared flat form;
    /// `max_steps` apart).
    pub fn numbers(&self) -> [f64; 14] {
        use crate::names::Named;
        let p = &self.physics;
        [
            p.ball.radius,
            p.ball.mass,
            p.ball.inertia_factor,
            p.air_density,
            p.gravity,
            p.aero.code() as f64,
            self.integrator.code() as f64,
            self.step,
            self.max_time,
            p.wind.x,
            p.wind.y,
            p.wind.z,
            p.ball.restitution_scale,
            p.ball.restitution_slope,
        ]
    }

    /// The configuration [`FlightConfig::numbers`] wrote, with `max_steps`; an unknown code
    /// is an [`Error::UnknownName`]. Not validated (see [`FlightConfig::build`]).
    pub fn from_numbers(n: &[f64; 14], max_steps: u32) -> Result<FlightConfig> {
        use crate::names::Named;
        Ok(FlightConfig {
            physics: Physics {
                ball: crate::model::Ball {
                    radius: n[0],
                    mass: n[1],
                    inertia_factor: n[2],
                    restitution_scale: n[12],
                    restitution_slope: n[13],
                },
                air_density: n[3],
                gravity: n[4],
                aero: crate::model::AeroModel::from_code("aero", n[5])?,
                wind: glam::DVec3::new(n[9], n[10], n[11]),
            },
            integrator: Integrator::from_code("integrator", n[6])?,
            step: n[7],
            max_time: n[8],
            max_steps,
        })
    }

    /// Validates the configuration and returns the ready-to-run [`Flight`].
    pub fn build(&self) -> Result<Flight> {
        let forces = self.physics.forces()?;
        crate::error::check_all(&[
            ("step", self.step, Expected::Positive),
            ("step", self.step, Expected::Between(0.0, 0.1)),
            ("max_time", self.max_time, Expected::Positive),
            ("max_time", self.max_time, Expected::Between(0.0, 600.0)),
        ])?;
        if self.max_steps == 0 {
            return Err(Error::Invalid {
                field: "max_steps",
                value: 0.0,
                expected: Expected::AtLeastOne,
            });
        }
        Ok(Flight::of(forces, *self))
    }
}

/// A validated [`FlightConfig`] with its precomputed force constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flight {
    forces: Forces,
    config: FlightConfig,
    step_limit: u32,
    /// Precision of the landing and net roots, a fraction of the step (see
    /// [`events::EXACT`]).
    root_tol: f64,
}

impl Flight {
    /// The flight of a configuration whose physics built `forces` (its step positive and
    /// finite; internal search models may step longer than a configuration may).
    fn of(forces: Forces, config: FlightConfig) -> Flight {
        let by_time = crate::math::ceil(config.max_time / config.step);
        let step_limit = if by_time < config.max_steps as f64 {
            by_time as u32
        } else {
            config.max_steps
        };
        Flight {
            forces,
            config,
            step_limit,
            root_tol: events::EXACT,
        }
    }

    /// This flight with its landing and net roots (in [`Flight::fly_to_ground_quad`] and
    /// [`Flight::fly_to_ground_through`]) ending once a Newton step moves them by at most
    /// `tol` of a step: a model whose flights are compared, not taken as they are (the
    /// odds' differences).
    pub(crate) fn with_root_tolerance(mut self, tol: f64) -> Flight {
        self.root_tol = tol;
        self
    }

    /// The precision of this flight's landing and net roots, a fraction of its step.
    pub(crate) fn root_tolerance(&self) -> f64 {
        self.root_tol
    }

    /// This flight's physics under `integrator` at `step` s (positive, finite; not bounded
    /// by [`FlightConfig::build`]'s 0.1 s): the aim's search model.
    pub(crate) fn restepped(&self, integrator: Integrator, step: f64) -> Flight {
        Flight::of(
            self.forces,
            FlightConfig {
                integrator,
                step,
                ..self.config
            },
        )
    }

    /// The acceleration (m/s²) in state `s`: [`Forces::accel`] through the shared scalar
    /// step (an Euler step of 1 s, less the velocity: within rounding of the velocity, a few
    /// 1e-15 m/s²), which on wasm keeps a second copy of the force law out of the module.
    pub(crate) fn acceleration(&self, s: &BallState) -> glam::DVec3 {
        Integrator::Euler.step(&self.forces, s, 1.0).vel - s.vel
    }

    /// The configuration this flight was built from.
    pub fn config(&self) -> &FlightConfig {
        &self.config
    }

    /// The force constants.
    pub fn forces(&self) -> &Forces {
        &self.forces
    }

    /// Internal step, s.
    pub fn step(&self) -> f64 {
        self.config.step
    }

    /// Ball radius, m.
    pub fn radius(&self) -> f64 {
        self.forces.radius()
    }

    /// Most steps one flight may take: the smaller of `max_steps` and `max_time / step`
    /// (rounded up).
    #[inline]
    pub fn step_limit(&self) -> u32 {
        self.step_limit
    }

    /// One step of length `h` from `s`, as a [`Segment`] for event location.
    ///
    /// Returns [`Error::NonFiniteState`] (with `time` = `t + h`) if the result is not finite.
    // One shared copy on wasm (every integrator with its force evaluations inlined is large;
    // the simulation's hot path steps through `step_quad` instead).
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    #[cfg_attr(not(target_arch = "wasm32"), inline)]
    pub fn segment(&self, s: &BallState, h: f64, t: f64) -> Result<Segment> {
        let end = self.config.integrator.step(&self.forces, s, h);
        Self::checked(s, end, h, t)
    }

    /// The segment from `s` to an `end` already stepped (by [`Flight::step_quad`]).
    pub(crate) fn checked(s: &BallState, end: BallState, h: f64, t: f64) -> Result<Segment> {
        if !end.is_finite() {
            return Err(Error::NonFiniteState { time: t + h });
        }
        Ok(Segment { start: *s, end, h })
    }

    /// The ends of one step of `h` s from each of four states: bit for bit what four
    /// [`Integrator::step`]s give, computed together (two SIMD128 vectors on wasm32 built
    /// with `+simd128`, their instructions interleaved).
    // Inlined into the simulation's stepping (a shared copy there cost 3–5 % of a frame)
    // and into the aim's four-at-a-time flights: two copies.
    #[inline(always)]
    pub fn step_quad(&self, s: [&BallState; 4], h: f64) -> [BallState; 4] {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            use crate::model::lanes::{F64x2, F64x4, Pair, V3};
            let pick = |f: fn(&BallState) -> glam::DVec3| {
                let [a, b, c, d] = s.map(f);
                V3 {
                    x: Pair(F64x2::new(a.x, b.x), F64x2::new(c.x, d.x)),
                    y: Pair(F64x2::new(a.y, b.y), F64x2::new(c.y, d.y)),
                    z: Pair(F64x2::new(a.z, b.z), F64x2::new(c.z, d.z)),
                }
            };
            let w = pick(|b| b.spin);
            let (p, v) = self.config.integrator.step_lanes(
                &self.forces,
                pick(|b| b.pos),
                pick(|b| b.vel),
                w,
                self.forces.surface(w),
                h,
            );
            let unpack = |v: V3<F64x4>| {
                let (x0, x1) = v.x.0.lanes();
                let (x2, x3) = v.x.1.lanes();
                let (y0, y1) = v.y.0.lanes();
                let (y2, y3) = v.y.1.lanes();
                let (z0, z1) = v.z.0.lanes();
                let (z2, z3) = v.z.1.lanes();
                [
                    glam::DVec3::new(x0, y0, z0),
                    glam::DVec3::new(x1, y1, z1),
                    glam::DVec3::new(x2, y2, z2),
                    glam::DVec3::new(x3, y3, z3),
                ]
            };
            let (ps, vs) = (unpack(p), unpack(v));
            core::array::from_fn(|k| BallState {
                pos: ps[k],
                vel: vs[k],
                spin: s[k].spin,
            })
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            let i = self.config.integrator;
            s.map(|b| i.step(&self.forces, b, h))
        }
    }

    /// The ends of one step of `h` s from `a` and from `b`: bit for bit what two
    /// [`Integrator::step`]s give, computed together (in one SIMD128 vector on wasm32 built
    /// with `+simd128`, two balls a lane each).
    #[inline]
    pub fn step_pair(&self, a: &BallState, b: &BallState, h: f64) -> (BallState, BallState) {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            use crate::model::lanes::{F64x2, V3};
            let pack = |x: glam::DVec3, y: glam::DVec3| V3 {
                x: F64x2::new(x.x, y.x),
                y: F64x2::new(x.y, y.y),
                z: F64x2::new(x.z, y.z),
            };
            let w = pack(a.spin, b.spin);
            let (p, v) = self.config.integrator.step_lanes(
                &self.forces,
                pack(a.pos, b.pos),
                pack(a.vel, b.vel),
                w,
                self.forces.surface(w),
                h,
            );
            let unpack = |v: V3<F64x2>| {
                let ((x0, x1), (y0, y1), (z0, z1)) = (v.x.lanes(), v.y.lanes(), v.z.lanes());
                (glam::DVec3::new(x0, y0, z0), glam::DVec3::new(x1, y1, z1))
            };
            let ((pa, pb), (va, vb)) = (unpack(p), unpack(v));
            (
                BallState {
                    pos: pa,
                    vel: va,
                    spin: a.spin,
                },
                BallState {
                    pos: pb,
                    vel: vb,
                    spin: b.spin,
                },
            )
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            let i = self.config.integrator;
            (i.step(&self.forces, a, h), i.step(&self.forces, b, h))
        }
    }
}
