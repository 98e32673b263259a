//! The odds of a shot: how likely the executed shot — its launch off by the player's
//! imperfect skill — lands in a region and clears the net; and drawing one executed shot.
//!
//! **Model.** The executed launch is the aimed one plus independent normal errors in speed,
//! elevation, azimuth, topspin and sidespin with the [`Skill`]'s standard deviations `σ_k`.
//! The landing point and the net clearance are modelled as
//! `y = y₀ + Σ_k (g_k·ε_k + c_k·ε_k²)` in the standardised errors `ε_k`: `y₀` the aimed shot's
//! exact landing and clearance, `g_k` and `c_k` the slope and half the curvature along error
//! `k` by central differences at `±σ_k` on a coarse model of the same physics (RK4 at
//! 1/2 s; two flights per skill component with a spread, but the azimuth's:
//! below), plus the interactions of speed, elevation and topspin (one flight per pair).
//! `p_in` is that model's probability of landing in the region
//! (touching a line counts, as a line call) with the ball clearing the cord, by a rank-1
//! lattice rule ([`SAMPLES`] points of a Korobov lattice over the five errors through the
//! inverse normal distribution): a deterministic number, the same natively and on wasm. The
//! other cross terms between errors are left out.
//!
//! **The azimuth** turns the whole flight about the vertical through the contact, exactly so in
//! still air: its landing is the rotated landing (in the lattice, sample by sample), its
//! clearance the centre flight's net pass turned to its new crossing (no flights; within
//! 2.7 µm of flying the turned launch per degree). In a wind (which does not turn with the
//! shot) and with obstacles its `±σ` pair is flown, the landings' difference from the
//! rotation becoming row terms; so is it for spreads whose turned crossing lies more than
//! 0.05 s from the pass (beyond ~15°). Measured against Monte Carlo: within 1.34 points up to
//! 8° in still air and a 6 m/s cross wind; at 20°, where a spread shot turns ±60°, the
//! clearance's quadratic in the azimuth error was 4.4 points off on a cross-court drive.

use super::problem::{Eval, FlightProblem, Outcome};
use crate::court::Rect;
use crate::flight::BallState;
use glam::DVec3;

mod lattice;
use crate::error::Result;
use crate::flight::Launch;
use crate::math;

pub use lattice::SAMPLES;

/// Step of the model the odds' differences are flown on, s: RK4 at 1/2 s. Its landings move
/// by up to a metre against the exact flight (17 cm at 1/3 s, 2 cm at the aim's 1/5 s, over
/// the search model's grid of 240 shots), their differences over a deviation by far less:
/// against Monte Carlo (on the 1 021-point lattice then) the worst of the 30 requests of
/// `tests/aim_odds.rs` was 0.92 points at 1/2 s, 0.96 at 1/3 s and 1.03 at 1/5 s, and over
/// twice 79 further requests (other seeds) the mean difference 0.41–0.44 points at 1/2 s and
/// 0.42–0.43 at 1/3 s, the worst 1.86 at both (1.01 over the 30 on the present 769 points).
/// `pIn` costs 10 % less than at 1/3 s.
pub(crate) const DIFFERENCE_STEP: f64 = 1.0 / 2.0;

/// Precision of the difference flights' landing and net roots, a fraction of their step:
/// Newton's method ends once its step is below this, which leaves the root within about its
/// square (1e-8 of the 1/2 s step: a fraction of a micrometre on a landing), not to the last
/// bit as a flight that is taken as it is. One or two of the root's four iterations fewer:
/// about 0.45 µs of each `pIn`, the same `pIn` digest.
pub(crate) const DIFFERENCE_ROOTS: f64 = 1e-4;

/// Largest standard deviation of each skill component (speed m/s, angles rad, spins rad/s).
pub const MAX_SKILL: [f64; 5] = [20.0, 0.5, 0.5, 500.0, 500.0];

/// A player's imperfection: standard deviations of the executed launch around the aimed one.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Skill {
    /// Of the speed, m/s.
    pub speed: f64,
    /// Of the elevation, rad.
    pub elevation: f64,
    /// Of the azimuth, rad.
    pub azimuth: f64,
    /// Of the topspin, rad/s.
    pub spin: f64,
    /// Of the sidespin, rad/s.
    pub sidespin: f64,
}

impl Skill {
    /// The deviations in launch-parameter order: speed, elevation, azimuth, spin, sidespin.
    pub fn deviations(&self) -> [f64; 5] {
        [
            self.speed,
            self.elevation,
            self.azimuth,
            self.spin,
            self.sidespin,
        ]
    }

    /// Checks every deviation is finite, `>= 0` and at most [`MAX_SKILL`].
    pub fn validate(&self) -> Result<()> {
        const FIELDS: [&str; 5] = [
            "skill.speed",
            "skill.elevation",
            "skill.azimuth",
            "skill.spin",
            "skill.sidespin",
        ];
        for ((field, v), max) in FIELDS.into_iter().zip(self.deviations()).zip(MAX_SKILL) {
            crate::error::between(field, v, 0.0, max)?;
        }
        Ok(())
    }
}

/// What `p_in` counts as a good shot: landing in `region` (within the ball's radius of it,
/// as a line call) and clearing the cord.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Odds {
    /// The player's skill.
    pub skill: Skill,
    /// Where the ball must land, m (e.g. [`crate::court::Region::rect_on`]).
    pub region: Rect,
}

impl Odds {
    /// Checks the skill and that the region is a finite, ordered rectangle.
    pub fn validate(&self) -> Result<()> {
        self.skill.validate()?;
        self.region.check([
            "odds.region.x0",
            "odds.region.x1",
            "odds.region.z0",
            "odds.region.z1",
            "odds.region.x",
            "odds.region.z",
        ])
    }
}

/// Smallest difference steps of the launch parameters (m/s, rad, rad, rad/s, rad/s).
const STEPS: [f64; 5] = [0.05, 5e-4, 5e-4, 1.0, 1.0];

/// The launch with parameter `k` (speed, elevation, azimuth, spin, sidespin) moved by `d`.
fn moved(l: &Launch, k: usize, d: f64) -> Launch {
    let mut l = *l;
    match k {
        0 => l.speed = (l.speed + d).max(0.0),
        1 => l.elevation += d,
        2 => l.azimuth += d,
        3 => l.spin += d,
        _ => l.sidespin += d,
    }
    l
}

/// The aimed launch taken apart, so that the states of the launches moved from it by the
/// differences need no trigonometry or checks each: an elevation or azimuth moved by `±h`
/// turns by angle addition with `h`'s sine and cosine, computed once.
struct Spread {
    origin: DVec3,
    speed: f64,
    spin: f64,
    sidespin: f64,
    /// Sine and cosine of the elevation and of the azimuth.
    angles: [(f64, f64); 2],
    /// Sine and cosine of the elevation's and the azimuth's moves.
    moves: [(f64, f64); 2],
}

impl Spread {
    /// `aimed`, its elevation and azimuth to be moved by `moves` (rad).
    fn of(aimed: &Launch, moves: [f64; 2]) -> Spread {
        Spread {
            origin: aimed.origin,
            speed: aimed.speed,
            spin: aimed.spin,
            sidespin: aimed.sidespin,
            angles: [aimed.elevation, aimed.azimuth].map(math::sin_cos),
            moves: moves.map(math::sin_cos),
        }
    }

    /// The initial state (as [`Launch::state`] computes it) of the launch moved by
    /// `signs[k]·hs[k]` in speed (m/s, the speed kept `>= 0`), elevation, azimuth (`hs`
    /// there the moves this was built with), topspin and sidespin (rad/s).
    fn state(&self, signs: &[i8; 5], hs: &[f64; 5]) -> BallState {
        let [(se, ce), (sa, ca)] = self.angles;
        // sin(x ± m) = sin x cos m ± cos x sin m, cos(x ± m) = cos x cos m ∓ sin x sin m.
        let turn = |(s, c): (f64, f64), i: usize, sign: i8| match sign {
            0 => (s, c),
            _ => {
                let (sm, cm) = self.moves[i];
                let sm = if sign > 0 { sm } else { -sm };
                (s * cm + c * sm, c * cm - s * sm)
            }
        };
        let ((se, ce), (sa, ca)) = (turn((se, ce), 0, signs[1]), turn((sa, ca), 1, signs[2]));
        let by = |k: usize| f64::from(signs[k]) * hs[k];
        let speed = (self.speed + by(0)).max(0.0);
        let vel = DVec3::new(sa * ce, se, ca * ce) * speed;
        // ŷ × heading: the topspin axis.
        let axis = DVec3::new(ca, 0.0, -sa);
        BallState {
            pos: self.origin,
            vel,
            spin: axis * (self.spin + by(3)) + DVec3::Y * (self.sidespin + by(4)),
        }
    }
}

/// Outcome `o` with its landing turned back by `turn` (rad) about the vertical through
/// `origin`: where the flight would land if the azimuth only turned it.
fn unturned(o: Outcome, turn: f64, origin: DVec3) -> Outcome {
    let (Some(x), Some(z)) = (o[0], o[1]) else {
        return o;
    };
    let (s, c) = math::sin_cos(turn);
    let (dx, dz) = (x - origin.x, z - origin.z);
    [
        Some(origin.x + dx * c - dz * s),
        Some(origin.z + dx * s + dz * c),
        o[2],
    ]
}

/// Landing `x`, `z` and the clearance of the cord (m, beyond touching it) of `e`, or `None`
/// if it lands before the net.
fn outcome(e: &Eval, slack: f64) -> Option<[f64; 3]> {
    Some([e.landing.x, e.landing.z, e.clearance? + slack])
}

/// The probability that `aimed` (the result of `problem`'s solve, with its exact evaluation
/// `eval`) executed with `odds.skill` lands in `odds.region` and clears the cord. `slack` (m)
/// turns the aim's clearance (which holds the margin and a millimetre) into the clearance of
/// touching the cord. `None` when a flight of the derivatives fails (it never lands).
pub(super) fn p_in(
    problem: &FlightProblem,
    aimed: &Launch,
    eval: &Eval,
    odds: &Odds,
    slack: f64,
    radius: f64,
) -> Option<f64> {
    let sd = odds.skill.deviations();
    let Some(y0) = outcome(eval, slack) else {
        // It lands before the net: the linear model cannot say how often a spread shot would
        // clear it; count none.
        return Some(0.0);
    };
    // Central differences on a coarse model at ± one deviation: the slope and the
    // curvature along each error over the spread that matters (a linear model's error over a
    // degree or two of elevation is a few points of probability; this one's is a fraction).
    // The differences are flown on a coarse model of the same physics (RK4 at
    // DIFFERENCE_STEP), their centre too: its offset from the exact flight cancels in the
    // differences, where as a centre it would bias every curvature. The exact flight (`y0`)
    // stays the outcome they spread around.
    let model = problem
        .search_model()
        .restepped(crate::flight::Integrator::Rk4, DIFFERENCE_STEP)
        .with_root_tolerance(DIFFERENCE_ROOTS);
    // The azimuth turns the whole flight about the vertical through the contact (exactly so
    // in still air): the landing by a rotation (in the lattice), the clearance as the centre
    // flight's net pass turned (`turned_clearance`), no flights. A wind does not turn with
    // the shot, and obstacles' crossings move too: with either its ±σ pair is flown, and the
    // landing rows take what the rotation misses.
    let still = model.config().physics.wind == DVec3::ZERO;
    let turn_flown = problem.has_obstacles() || !still;
    let flown_along = |k: usize| sd[k] > 0.0 && (k != 2 || turn_flown);
    // Every other difference flight is known before any is flown: the ±σ pairs of each error
    // and the interactions of speed, elevation and topspin (below), flown four at a time,
    // each a sign per error (`+1`: moved by `+h`).
    const PAIRS: [(usize, usize); 3] = [(0, 1), (0, 3), (1, 3)];
    let h = |k: usize| sd[k].max(STEPS[k]);
    let spread = Spread::of(aimed, [h(1), h(2)]);
    let mut design = [[0i8; 5]; 16];
    // design[0]: the centre.
    let mut n = 1;
    for k in (0..5).filter(|&k| flown_along(k)) {
        (design[n][k], design[n + 1][k]) = (1, -1);
        n += 2;
    }
    for &(i, j) in PAIRS.iter().filter(|&&(i, j)| sd[i] > 0.0 && sd[j] > 0.0) {
        (design[n][i], design[n][j]) = (1, 1);
        n += 1;
    }
    let hs: [f64; 5] = core::array::from_fn(h);
    let starts: [BallState; 16] = core::array::from_fn(|m| spread.state(&design[m], &hs));
    let mut flown = [None; 16];
    let mut pass = None;
    for q in (0..n).step_by(4) {
        let s = &starts;
        let (four, first) = problem.outcomes_quad(&model, [&s[q], &s[q + 1], &s[q + 2], &s[q + 3]]);
        flown[q..q + 4].copy_from_slice(&four);
        pass = pass.or(first);
    }
    // A flight off the design (rare: see below), as one lane of four, which keeps a second
    // flight routine out of the module.
    let fly = |s: &BallState| problem.outcomes_quad(&model, [s; 4]).0[0];
    let mut flown = flown[..n].iter();
    let base = (*flown.next()?)?;
    let mut slope = [[0.0; 5]; 3];
    let mut curve = [[0.0; 5]; 3];
    let origin = aimed.origin;
    let turned = |d: f64| {
        let c = problem.turned_clearance(&model, &pass?, starts[0].spin, d)?;
        Some([None, None, Some(c)])
    };
    for k in (0..5).filter(|&k| sd[k] > 0.0) {
        let h = h(k);
        // The state moved by `d` along error `k` alone.
        let along = |d: f64| {
            let mut hs = [0.0; 5];
            hs[k] = d;
            let at = Spread::of(aimed, [hs[1], hs[2]]);
            at.state(&[1; 5], &hs)
        };
        let ((u, d), turned_only) = if flown_along(k) {
            (((*flown.next()?)?, (*flown.next()?)?), false)
        } else if let (Some(u), Some(d)) = (turned(h), turned(-h)) {
            ((u, d), true)
        } else {
            // The turned crossing is beyond the expansion's reach (a wide spread): flown.
            ((fly(&along(h))?, fly(&along(-h))?), false)
        };
        // The azimuth moves the landing by a rotation (in the lattice), the clearance by a
        // row term; a flown turn's landings are turned back by it first, leaving as their
        // row terms what the rotation misses (nothing in still air).
        let (u, d) = if k == 2 && !turned_only {
            (unturned(u, h, origin), unturned(d, -h, origin))
        } else {
            (u, d)
        };
        for row in (if k == 2 && turned_only { 2 } else { 0 })..3 {
            if let (Some(u), Some(d), Some(b)) = (u[row], d[row], base[row]) {
                slope[row][k] = (u - d) / (2.0 * h) * sd[k];
                curve[row][k] = (u - 2.0 * b + d) / (2.0 * h * h) * sd[k] * sd[k];
            } else if let Some(b) = base[row] {
                // One side lands before the net plane (no clearance there): the slope at the
                // aimed shot, by a small step, without curvature.
                let e = fly(&along(STEPS[k]))?;
                if let Some(v) = e[row] {
                    slope[row][k] = (v - b) / STEPS[k] * sd[k];
                }
            }
        }
    }
    // The interactions of speed, elevation and topspin, which together set the length and the
    // clearance (one flight per pair at +σ, +σ).
    let mut cross = [[0.0; 3]; 3];
    for (p, &(i, j)) in PAIRS.iter().enumerate() {
        if sd[i] == 0.0 || sd[j] == 0.0 {
            continue;
        }
        let (hi, hj) = (h(i), h(j));
        let both = (*flown.next()?)?;
        for row in 0..3 {
            let (Some(v), Some(o)) = (both[row], base[row]) else {
                continue;
            };
            // f(+i, +j) − f(+i) − f(+j) + f(0), with f(+i) from the row's own model.
            let at = |k: usize, h: f64| {
                let t = h / sd[k];
                (slope[row][k] + curve[row][k] * t) * t
            };
            cross[row][p] = (v - o - at(i, hi) - at(j, hj)) / (hi / sd[i] * hj / sd[j]);
        }
    }
    let coefficients = |row: usize| {
        let (a, b, c) = (slope[row], curve[row], cross[row]);
        [
            a[0], a[1], a[2], a[3], a[4], b[0], b[1], b[2], b[3], b[4], c[0], c[1], c[2],
        ]
    };
    let rows = [coefficients(0), coefficients(1), coefficients(2)];
    let r = odds.region;
    let good = lattice::count(
        &rows,
        &lattice::Sample::new(
            y0,
            sd[2],
            [origin.x, origin.z],
            [r.x0, r.x1, r.z0, r.z1],
            radius,
        ),
    );
    Some(good as f64 / SAMPLES as f64)
}

/// The standard normal quantile of `p` ∈ (0, 1): Acklam's rational approximation (relative
/// error below 1.2e-9); ±∞ at 0 and 1.
pub(crate) fn inverse_normal(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    const LOW: f64 = 0.024_25;
    if p <= 0.0 {
        return f64::NEG_INFINITY;
    }
    if p >= 1.0 {
        return f64::INFINITY;
    }
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < LOW {
        tail(math::sqrt(-2.0 * math::ln(p)))
    } else if p > 1.0 - LOW {
        -tail(math::sqrt(-2.0 * math::ln(1.0 - p)))
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

/// One executed shot: `aimed` with normal errors of `skill`'s deviations, drawn from `seed`
/// (SplitMix64 through the inverse normal distribution): the same launch for the same seed, everywhere.
/// The speed stays `>= 0`.
pub fn perturb(aimed: &Launch, skill: &Skill, seed: u64) -> Launch {
    const GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;
    let mix = |mut z: u64| {
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    };
    // Each seed starts its own stream at a mixed point: consecutive seeds would otherwise
    // feed the mixer consecutive integers for the same draw, which it does not spread well
    // enough (a 4σ bias in one draw over seeds 0…9 999, found by the odds test).
    let mut state = mix(seed.wrapping_add(GAMMA));
    let mut uniform = || {
        state = state.wrapping_add(GAMMA);
        // 53 random bits, centred in their cell: never 0 or 1.
        ((mix(state) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let mut l = *aimed;
    for (k, sd) in skill.deviations().into_iter().enumerate() {
        let e = inverse_normal(uniform());
        l = moved(&l, k, sd * e);
    }
    l
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Quantiles against reference values (Python's `statistics.NormalDist().inv_cdf`, exact
    /// to double precision): within Acklam's 1.2e-9 relative error.
    #[test]
    fn inverse_normal_matches_reference_quantiles() {
        let reference = [
            (1e-6, -4.753_424_308_822_899),
            (0.001, -3.090_232_306_167_813_5),
            (0.02, -2.053_748_910_631_823),
            (0.1, -1.281_551_565_544_600_5),
            (0.3, -0.524_400_512_708_041),
            (0.5, 0.0),
            (0.8, 0.841_621_233_572_914_3),
            (0.99, 2.326_347_874_040_840_8),
        ];
        for (p, x) in reference {
            let got = inverse_normal(p);
            assert!(
                (got - x).abs() <= 1.2e-9 * x.abs().max(1e-300) + 1e-15,
                "p {p}: {got} vs {x}"
            );
        }
        assert_eq!(inverse_normal(0.0), f64::NEG_INFINITY);
        assert_eq!(inverse_normal(1.0), f64::INFINITY);
    }
}
