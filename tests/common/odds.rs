//! The odds' Monte Carlo reference, shared by `tests/aim_odds.rs` and the study
//! `examples/odds_study.rs`.

use spinshot::aim::{perturb, AimRequest, Range, Skill};
use spinshot::court::{Region, ServiceBox, Side};
use spinshot::sim::{EventKind, LaunchOptions, SimConfig, Simulation};
use std::collections::HashMap;

/// The fraction of `n` executed shots of `launch` that land in `region` without touching the net.
pub fn monte_carlo(
    cfg: &SimConfig,
    launch: &spinshot::flight::Launch,
    skill: &Skill,
    region: Region,
    n: u32,
) -> f64 {
    let mut sim = Simulation::new(*cfg).unwrap();
    let r = sim.flight().radius();
    let opts = LaunchOptions {
        region: Some(region),
    };
    let mut pending = HashMap::new();
    for seed in 0..n {
        let l = perturb(launch, skill, seed as u64);
        let id = sim.launch(l.state(r).unwrap(), opts).unwrap();
        pending.insert(id, ());
    }
    let mut good = 0;
    for _ in 0..1200 {
        if pending.is_empty() {
            break;
        }
        sim.step(1.0 / 60.0).unwrap();
        for e in sim.events() {
            if !pending.contains_key(&e.ball) {
                continue;
            }
            match e.kind {
                EventKind::NetHit | EventKind::NetCord { .. } | EventKind::OutOfPlay { .. } => {
                    pending.remove(&e.ball);
                }
                EventKind::Bounce { call, .. } => {
                    good += call.is_in as u32;
                    pending.remove(&e.ball);
                }
                _ => {}
            }
        }
    }
    good as f64 / n as f64
}

/// The `i`-th request of a varied odds set from `req`: a serve (every fourth, into the service
/// box on the target's side) or a groundstroke (into the target's singles half), a skill of
/// 0.3–2 m/s, 0.3–2°, 0.3–2°, 5–40 rad/s (and 5–30 rad/s of sidespin every third), sidespin
/// bounds of ±100 rad/s every fifth.
pub fn varied(i: usize, mut req: AimRequest, rng: &mut super::Rng) -> (AimRequest, Skill, Region) {
    let region = if i % 4 == 0 {
        let side = if req.target.0 > 0.0 {
            ServiceBox::Deuce
        } else {
            ServiceBox::Ad
        };
        Region::Service(Side::Far, side)
    } else {
        Region::SinglesHalf(Side::of(req.target.1))
    };
    let skill = Skill {
        speed: rng.range(0.3, 2.0),
        elevation: rng.range(0.3, 2.0).to_radians(),
        azimuth: rng.range(0.3, 2.0).to_radians(),
        spin: rng.range(5.0, 40.0),
        sidespin: if i % 3 == 0 {
            rng.range(5.0, 30.0)
        } else {
            0.0
        },
    };
    if i % 5 == 2 {
        req.bounds.sidespin = Range::new(-100.0, 100.0);
    }
    (req, skill, region)
}
