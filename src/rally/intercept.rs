//! Where and when a player can meet a ball: the earliest (or the most comfortable) moment on
//! its predicted path that the player can run to in time, at a height they can hit, after the
//! bounces the rules allow.

use crate::error::Result;
use crate::names::named;
use crate::sim::{Knot, PathEnd};
use glam::DVec3;

/// A player, for [`intercept`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Player {
    /// Court position `(x, z)`, m; the player's half is the side of the net it lies on.
    pub position: (f64, f64),
    /// Top run speed, m/s (`> 0`, at most 15).
    pub run_speed: f64,
    /// Reaction time before the player starts to run, s (`>= 0`, at most 5).
    pub reaction: f64,
    /// Horizontal reach from the body to the ball's centre, m (`>= 0`, at most 5).
    pub reach: f64,
    /// Heights of the ball's centre the player can hit, `(min, max)` m, within `[0, 5]`.
    pub height: (f64, f64),
}

impl Default for Player {
    fn default() -> Self {
        Player {
            position: (0.0, 11.885),
            run_speed: 6.0,
            reaction: 0.25,
            reach: 1.2,
            height: (0.3, 2.0),
        }
    }
}

/// Which reachable moment to pick.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Prefer {
    /// The first.
    #[default]
    Earliest,
    /// The one whose height is nearest the middle of the player's window (say, the top of
    /// the bounce).
    Comfortable,
}

named!(Prefer {
    Prefer::Earliest => "earliest",
    Prefer::Comfortable => "comfortable",
});

/// Options of [`intercept`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InterceptOptions {
    /// Which moment (default earliest).
    pub prefer: Prefer,
    /// Whether the player may hit the ball before it bounces (default true).
    pub volleys: bool,
    /// Most bounces before the hit, in `[0, 10]` (tennis: 1, the default).
    pub max_bounces: u32,
    /// How far ahead to look, s, in `(0, 30]` (default 5).
    pub horizon: f64,
}

impl Default for InterceptOptions {
    fn default() -> Self {
        InterceptOptions {
            prefer: Prefer::Earliest,
            volleys: true,
            max_bounces: 1,
            horizon: 5.0,
        }
    }
}

/// How the ball is met.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactKind {
    /// Before it bounces.
    Volley,
    /// Just after a bounce, low on the rise (within 0.1 s of it).
    HalfVolley,
    /// After a bounce.
    Groundstroke,
}

named!(ContactKind {
    ContactKind::Volley => "volley",
    ContactKind::HalfVolley => "halfVolley",
    ContactKind::Groundstroke => "groundstroke",
});

/// Why no moment is reachable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unreachable {
    /// The player cannot get there in time while the ball is playable.
    TooFar,
    /// Where the player can get to in time, the ball is above the height window.
    TooHigh,
    /// Where the player can get to in time, the ball is below the height window.
    TooLow,
    /// It bounces once more than allowed before the player can reach it.
    BouncesTwice,
    /// It never comes into play on the player's side (net, out of play, never crosses).
    OutOfPlay,
}

named!(Unreachable {
    Unreachable::TooFar => "tooFar",
    Unreachable::TooHigh => "tooHigh",
    Unreachable::TooLow => "tooLow",
    Unreachable::BouncesTwice => "bouncesTwice",
    Unreachable::OutOfPlay => "outOfPlay",
});

/// The outcome of [`intercept`]. For an unreachable ball, the fields describe the playable
/// moment nearest to reachable (NaN when there is none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intercept {
    /// `None`: reachable.
    pub unreachable: Option<Unreachable>,
    /// Simulation time of the contact, s.
    pub time: f64,
    /// The ball's centre then, m.
    pub point: DVec3,
    /// Its velocity then, m/s.
    pub velocity: DVec3,
    /// How it is met.
    pub kind: ContactKind,
    /// Bounces before the contact.
    pub bounces_before: u32,
    /// How far the player runs, m: the horizontal distance to the ball less the reach.
    pub run_distance: f64,
    /// Time to spare, s: the time to the contact less the reaction and the run.
    pub slack: f64,
}

/// The resolution of the search, s: each piece of the path (at most one internal step) is
/// sampled at least this finely (2.1 ms; 16 samples per piece at the default 1/30 s step),
/// whatever the step.
pub const RESOLUTION: f64 = 1.0 / 480.0;

/// One moment of the path, judged.
#[derive(Clone, Copy)]
struct Moment {
    t: f64,
    p: DVec3,
    /// The piece of the path it lies on.
    piece: usize,
    bounces: u32,
    /// Slack in time (run), s.
    slack: f64,
}

/// The moment `t` on piece `i` of `path` for `player` at `now`. (Not inlined: one copy for
/// the scan and the bisection keeps the wasm module small.)
#[inline(never)]
fn moment(path: &[Knot], i: usize, t: f64, player: &Player, now: f64) -> Moment {
    let (a, b) = (&path[i], &path[i + 1]);
    let p = a.position_to(b, t);
    let (dx, dz) = (p.x - player.position.0, p.z - player.position.1);
    let run = (crate::math::sqrt(dx * dx + dz * dz) - player.reach).max(0.0);
    Moment {
        t,
        p,
        piece: i,
        bounces: a.bounces,
        slack: t - now - player.reaction - run / player.run_speed,
    }
}

/// Checks the player and options (ranges in their docs).
fn validate(player: &Player, o: &InterceptOptions) -> Result<()> {
    use crate::error::Expected::{Between, Finite, Positive};
    crate::error::check_all(&[
        ("player.x", player.position.0, Finite),
        ("player.z", player.position.1, Finite),
        ("player.run_speed", player.run_speed, Positive),
        ("player.run_speed", player.run_speed, Between(0.0, 15.0)),
        ("player.reaction", player.reaction, Between(0.0, 5.0)),
        ("player.reach", player.reach, Between(0.0, 5.0)),
        ("player.height.min", player.height.0, Between(0.0, 5.0)),
        ("player.height.max", player.height.1, Between(0.0, 5.0)),
        ("horizon", o.horizon, Positive),
        ("horizon", o.horizon, Between(0.0, 30.0)),
        ("max_bounces", o.max_bounces as f64, Between(0.0, 10.0)),
    ])?;
    if player.height.0 > player.height.1 {
        return Err(crate::error::Error::InvertedBounds {
            field: "player.height",
            min: player.height.0,
            max: player.height.1,
        });
    }
    Ok(())
}

/// Where `player` can meet the ball whose path from `now` is `path` (from
/// [`crate::sim::Simulation::path`], asked to stop at bounce `max_bounces + 1`) ending as
/// `end`.
///
/// A moment is reachable when the ball is on the player's side of the net (it has crossed),
/// has bounced at most `max_bounces` times (at least once without volleys), its centre is
/// within the height window, and `|ball − player| − reach ≤ run_speed·(t − now − reaction)`
/// horizontally. The path is sampled every [`RESOLUTION`] s or finer; the first reachable
/// sample is refined by bisection to the exact earliest moment (1e-9 s), so a reachable spell
/// shorter than that can be missed. `Comfortable` takes the reachable sample whose height is
/// nearest the window's middle (to the resolution).
pub fn intercept(
    path: &[Knot],
    end: PathEnd,
    now: f64,
    player: &Player,
    o: &InterceptOptions,
) -> Result<Intercept> {
    validate(player, o)?;
    let (lo, hi) = player.height;
    let mid = 0.5 * (lo + hi);
    let side = player.position.1 >= 0.0;
    // 0: not playable (wrong side, bounces); 1: playable, too late; 2: in time, wrong
    // height; 3: reachable.
    let grade = |m: &Moment| {
        let playable =
            (m.p.z >= 0.0) == side && m.bounces <= o.max_bounces && (o.volleys || m.bounces >= 1);
        if !playable {
            0
        } else if m.slack < 0.0 {
            1
        } else if m.p.y < lo || m.p.y > hi {
            2
        } else {
            3
        }
    };
    // The scan keeps: the chosen reachable sample (and the sample before it on its piece,
    // for the bisection), the in-time sample nearest the window, the latest-but-closest one.
    let mut chosen: Option<(Moment, f64)> = None;
    let mut near_height: Option<(f64, Moment)> = None;
    let mut best_slack: Option<Moment> = None;
    'scan: for i in 0..path.len().saturating_sub(1) {
        let (ta, tb) = (path[i].time, path[i + 1].time);
        if tb <= ta {
            continue;
        }
        let mut before = ta;
        // At most 0.1 s a piece (the largest step): at most 48 parts.
        let parts = crate::math::ceil((tb - ta) / RESOLUTION).clamp(1.0, 48.0) as usize;
        for k in 0..=parts {
            let t = ta + (tb - ta) * (k as f64 / parts as f64);
            let m = moment(path, i, t, player, now);
            match grade(&m) {
                3 => {
                    let score = crate::math::abs(m.p.y - mid);
                    let better = chosen.is_none_or(|(c, _)| score < crate::math::abs(c.p.y - mid));
                    if better {
                        chosen = Some((m, before));
                    }
                    if o.prefer == Prefer::Earliest {
                        break 'scan;
                    }
                }
                2 => {
                    let over = (m.p.y - hi).max(lo - m.p.y);
                    if near_height.is_none_or(|(v, _)| over < v) {
                        near_height = Some((over, m));
                    }
                }
                1 if best_slack.is_none_or(|b| m.slack > b.slack) => best_slack = Some(m),
                _ => {}
            }
            before = t;
        }
    }
    let Some((mut m, before)) = chosen else {
        let (reason, m) = match (near_height, best_slack) {
            (Some((_, m)), _) => (
                if m.p.y > hi {
                    Unreachable::TooHigh
                } else {
                    Unreachable::TooLow
                },
                m,
            ),
            (None, Some(m)) if end == PathEnd::Bounce => (Unreachable::BouncesTwice, m),
            (None, Some(m)) => (Unreachable::TooFar, m),
            (None, None) => {
                return Ok(Intercept {
                    unreachable: Some(Unreachable::OutOfPlay),
                    time: f64::NAN,
                    point: DVec3::NAN,
                    velocity: DVec3::NAN,
                    kind: ContactKind::Volley,
                    bounces_before: 0,
                    run_distance: f64::NAN,
                    slack: f64::NAN,
                })
            }
        };
        return Ok(result(Some(reason), &m, path, player));
    };
    if o.prefer == Prefer::Earliest && m.t > before {
        // The earliest reachable moment lies between the last unreachable sample (or the
        // piece's start, if that is unreachable) and this one: bisect to 1e-9 s.
        let (mut a, mut b) = (before, m.t);
        if grade(&moment(path, m.piece, a, player, now)) == 3 {
            b = a;
        }
        while b - a > 1e-9 {
            let c = 0.5 * (a + b);
            if grade(&moment(path, m.piece, c, player, now)) == 3 {
                b = c;
            } else {
                a = c;
            }
        }
        m = moment(path, m.piece, b, player, now);
    }
    Ok(result(None, &m, path, player))
}

/// The result for moment `m` (the velocity from the path's derivative there).
fn result(
    unreachable: Option<Unreachable>,
    m: &Moment,
    path: &[Knot],
    player: &Player,
) -> Intercept {
    let i = m.piece;
    let (a, b) = (&path[i], &path[i + 1]);
    let dt = 1e-6 * (b.time - a.time);
    let (t0, t1) = ((m.t - dt).max(a.time), (m.t + dt).min(b.time));
    let velocity = (a.position_to(b, t1) - a.position_to(b, t0)) / (t1 - t0);
    // Time since the last bounce, for a half volley.
    let since_bounce = path[..=i]
        .iter()
        .rev()
        .find(|k| k.bounces < m.bounces)
        .map_or(f64::INFINITY, |k| m.t - k.time);
    let kind = if m.bounces == 0 {
        ContactKind::Volley
    } else if since_bounce <= 0.1 {
        ContactKind::HalfVolley
    } else {
        ContactKind::Groundstroke
    };
    let (dx, dz) = (m.p.x - player.position.0, m.p.z - player.position.1);
    Intercept {
        unreachable,
        time: m.t,
        point: m.p,
        velocity,
        kind,
        bounces_before: m.bounces,
        run_distance: (crate::math::sqrt(dx * dx + dz * dz) - player.reach).max(0.0),
        slack: m.slack,
    }
}

impl crate::sim::Simulation {
    /// [`intercept`] of ball `id` by `player`, from the simulation's time.
    pub fn intercept(
        &self,
        id: crate::sim::BallId,
        player: &Player,
        options: &InterceptOptions,
    ) -> Result<Intercept> {
        validate(player, options)?;
        let path = self.path(id, options.horizon, options.max_bounces + 1)?;
        self.intercept_on(path, player, options)
    }

    /// [`intercept`] of a ball in `state` now (not in the simulation) by `player`.
    pub fn intercept_state(
        &self,
        state: crate::flight::BallState,
        player: &Player,
        options: &InterceptOptions,
    ) -> Result<Intercept> {
        validate(player, options)?;
        let path = self.path_of_state(state, options.horizon, options.max_bounces + 1)?;
        self.intercept_on(path, player, options)
    }

    fn intercept_on(
        &self,
        (path, end): (alloc::vec::Vec<Knot>, PathEnd),
        player: &Player,
        options: &InterceptOptions,
    ) -> Result<Intercept> {
        intercept(&path, end, self.time(), player, options)
    }
}
