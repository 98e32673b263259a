//! The paper's integrator comparison: the same launch flown with each one-step method at a
//! given step, against a reference (RK4 at a step 64 times finer), sampled at the same times.

use super::{BallState, FlightConfig, Integrator};
use crate::error::Result;
use alloc::vec::Vec;
use glam::DVec3;

/// One method's path and its worst deviation from the reference.
#[derive(Clone, Debug, PartialEq)]
pub struct MethodPath {
    /// The method.
    pub integrator: Integrator,
    /// Centre positions at `t = k·step`, from launch until just past the first contact, m.
    pub points: Vec<DVec3>,
    /// Largest per-coordinate distance from the reference at those times, m (the paper's
    /// criterion: at most 0.1 m).
    pub max_deviation: f64,
}

/// The comparison of all four methods.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Step the methods were compared at, s.
    pub step: f64,
    /// Reference positions at the same times, m.
    pub reference: Vec<DVec3>,
    /// Euler, midpoint, Heun, RK4, in that order.
    pub methods: Vec<MethodPath>,
}

/// Flies `start` with every [`Integrator`] at `step` (s) under `config`'s physics, until the
/// reference comes down to one radius above the court (at most `config`'s flight limits).
pub fn compare_integrators(
    config: &FlightConfig,
    start: &BallState,
    step: f64,
) -> Result<Comparison> {
    const FINE: u32 = 64;
    let reference_cfg = FlightConfig {
        integrator: Integrator::Rk4,
        step: step / FINE as f64,
        ..*config
    }
    .build()?;
    let coarse = FlightConfig { step, ..*config };
    coarse.build()?;
    let r = reference_cfg.radius();
    let mut reference = alloc::vec![start.pos];
    let mut s = *start;
    let limit = (reference_cfg.step_limit() / FINE).max(1);
    for k in 0..limit {
        for j in 0..FINE {
            let t = (k * FINE + j) as f64 * reference_cfg.step();
            s = reference_cfg.segment(&s, reference_cfg.step(), t)?.end;
        }
        reference.push(s.pos);
        if s.pos.y <= r {
            break;
        }
    }
    let mut methods = Vec::with_capacity(4);
    for integrator in Integrator::ALL {
        let fl = FlightConfig {
            integrator,
            ..coarse
        }
        .build()?;
        let mut s = *start;
        let mut points = alloc::vec![s.pos];
        let mut worst = 0.0f64;
        for (k, want) in reference.iter().enumerate().skip(1) {
            s = fl.segment(&s, step, (k - 1) as f64 * step)?.end;
            points.push(s.pos);
            worst = worst.max((s.pos - *want).abs().max_element());
        }
        methods.push(MethodPath {
            integrator,
            points,
            max_deviation: worst,
        });
    }
    Ok(Comparison {
        step,
        reference,
        methods,
    })
}
