//! The ITF drop test (Rules of Tennis, Appendix I), flown through a [`Simulation`].

use super::{EventKind, LaunchOptions, SimConfig, Simulation};
use crate::error::{between, Result};
use crate::flight::{BallState, Segment};
use glam::DVec3;

/// The rebound height, m, of the ball's bottom when the ball of `config` is let go, without
/// spin, with its bottom `height` m (in `(0, 10]`) above `config`'s surface, 3 m from the
/// net: the top of the first bounce, read from the step segments after it (so a long step
/// does not hide the apex). The ITF test drops from 2.54 m onto a rigid surface; Type 2
/// balls must rebound 1.35–1.47 m.
///
/// Returns [`crate::Error::Invalid`] for a height outside `(0, 10]` and any error of
/// [`Simulation::new`]; 0 if the ball never bounces within the flight limits.
pub fn drop_test(config: SimConfig, height: f64) -> Result<f64> {
    between("height", height, f64::MIN_POSITIVE, 10.0)?;
    let mut sim = Simulation::new(config)?;
    let r = sim.flight().radius();
    let start = BallState {
        pos: DVec3::new(0.0, height + r, 3.0),
        vel: DVec3::ZERO,
        spin: DVec3::ZERO,
    };
    let id = sim.launch(start, LaunchOptions::default())?;
    let (mut bounced, mut apex) = (false, 0.0f64);
    let mut last = start;
    for _ in 0..sim.flight().step_limit() {
        sim.tick();
        let Some(s) = sim.state(id) else { break };
        let bounce_now = sim
            .events()
            .iter()
            .any(|e| matches!(e.kind, EventKind::Bounce { .. }));
        if bounced && !bounce_now {
            let seg = Segment {
                start: last,
                end: s,
                h: sim.flight().step(),
            };
            apex = apex.max(seg.highest() - r);
            if s.vel.y < 0.0 {
                break;
            }
        } else if bounce_now && bounced {
            break;
        }
        bounced |= bounce_now;
        last = s;
    }
    Ok(apex)
}
