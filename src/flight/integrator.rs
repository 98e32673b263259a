//! Fixed-step one-step integrators (paper, section 2): Euler, the two-stage Runge–Kutta
//! methods (midpoint and Heun) and classic fourth-order Runge–Kutta.

use super::BallState;
use crate::model::lanes::{Lane, V3};
use crate::model::{dvec, v3, Forces};

/// A fixed-step one-step method for `ṗ = v`, `v̇ = a(v, ω)` (spin constant in flight).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Integrator {
    /// Explicit Euler, first order, 1 force evaluation per step.
    Euler,
    /// Explicit midpoint (RK2), second order, 2 evaluations.
    Midpoint,
    /// Heun's method (RK2, trapezoidal predictor–corrector), second order, 2 evaluations;
    /// the paper's choice.
    Heun,
    /// Classic Runge–Kutta, fourth order, 4 evaluations; the default (at 1/30 s).
    #[default]
    Rk4,
}

crate::names::named!(Integrator {
    Integrator::Euler => "euler",
    Integrator::Midpoint => "midpoint",
    Integrator::Heun => "heun",
    Integrator::Rk4 => "rk4",
});

impl Integrator {
    /// All methods, in order of accuracy.
    pub const ALL: [Integrator; 4] = [
        Integrator::Euler,
        Integrator::Midpoint,
        Integrator::Heun,
        Integrator::Rk4,
    ];

    /// Force evaluations per step: 1 (Euler), 2 (midpoint, Heun), 4 (RK4).
    pub fn stages(self) -> u32 {
        match self {
            Integrator::Euler => 1,
            Integrator::Midpoint | Integrator::Heun => 2,
            Integrator::Rk4 => 4,
        }
    }

    /// Advances `s` by `h` seconds. Position is integrated with the same stages as velocity.
    // One shared copy on wasm, for the module's size (see `Flight::segment`).
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    #[cfg_attr(not(target_arch = "wasm32"), inline)]
    pub fn step(self, f: &Forces, s: &BallState, h: f64) -> BallState {
        let w = v3(s.spin);
        let (pos, vel) = self.step_lanes(f, v3(s.pos), v3(s.vel), w, f.surface(w), h);
        BallState {
            pos: dvec(pos),
            vel: dvec(vel),
            spin: s.spin,
        }
    }

    /// [`Integrator::step`] over lanes: position and velocity after `h` s, with spin `w`
    /// (surface speed `surface`) constant.
    #[inline(always)]
    pub(crate) fn step_lanes<L: Lane>(
        self,
        f: &Forces,
        p: V3<L>,
        v: V3<L>,
        w: V3<L>,
        surface: L,
        h: f64,
    ) -> (V3<L>, V3<L>) {
        let a = |v: V3<L>| L::accel(f, v, w, surface);
        let c = L::splat;
        match self {
            Integrator::Euler => (p.add(v.scale(c(h))), v.add(a(v).scale(c(h)))),
            Integrator::Midpoint => {
                let vm = v.add(a(v).scale(c(0.5 * h)));
                (p.add(vm.scale(c(h))), v.add(a(vm).scale(c(h))))
            }
            Integrator::Heun => {
                let a1 = a(v);
                let vp = v.add(a1.scale(c(h)));
                let a2 = a(vp);
                (
                    p.add(v.add(vp).scale(c(0.5 * h))),
                    v.add(a1.add(a2).scale(c(0.5 * h))),
                )
            }
            Integrator::Rk4 => {
                let half = c(0.5 * h);
                let a1 = a(v);
                let v2 = v.add(a1.scale(half));
                let a2 = a(v2);
                let v3 = v.add(a2.scale(half));
                let a3 = a(v3);
                let v4 = v.add(a3.scale(c(h)));
                let a4 = a(v4);
                let sixth = c(h / 6.0);
                (
                    p.add(v.add(v2.add(v3).scale(c(2.0))).add(v4).scale(sixth)),
                    v.add(a1.add(a2.add(a3).scale(c(2.0))).add(a4).scale(sixth)),
                )
            }
        }
    }
}
