//! The odds of a shot (`AimResult::p_in`) against Monte Carlo: 10 000 executed shots drawn
//! with `perturb`, flown together by one simulation, counted in when their first bounce is
//! called in for the region and they never touched the net.

#[macro_use]
mod common;

use spinshot::aim::{aim, perturb, Odds, Range, Skill};
use spinshot::court::{Region, ServiceBox, Side};
use spinshot::sim::SimConfig;
// The Monte Carlo comparison's (natively only: it flies 300 000 shots; the reference is
// `common::odds`).
#[cfg(not(target_arch = "wasm32"))]
use spinshot::aim::Status;

#[cfg(not(target_arch = "wasm32"))]
/// `req` aimed with the odds of `skill` in `region`: `None` unless it hits, else its `pIn` and
/// the Monte Carlo fraction of 10 000 executed shots, checked within two points.
fn odds_and_monte_carlo(
    cfg: &SimConfig,
    mut req: spinshot::aim::AimRequest,
    skill: Skill,
    region: Region,
) -> Option<(f64, f64)> {
    req.odds = Some(Odds {
        skill,
        region: region.rect_on(&cfg.court),
    });
    let r = aim(&cfg.flight, &cfg.net, &req).unwrap();
    if r.status != Status::Hit {
        return None;
    }
    let p = r.p_in.unwrap();
    let mc = common::odds::monte_carlo(cfg, &r.launch, &skill, region, 10_000);
    assert!(
        (p - mc).abs() <= 0.02,
        "p_in {p} vs Monte Carlo {mc}: {req:?}"
    );
    Some((p, mc))
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn p_in_agrees_with_monte_carlo_within_two_points() {
    let cfg = SimConfig::default();
    let mut rng = common::Rng(2718);
    let mut compared = 0;
    let mut worst: f64 = 0.0;
    let mut spread = Vec::new();
    for (i, req) in common::aim_requests(40, 5).into_iter().enumerate() {
        if compared >= 30 {
            break;
        }
        let (req, skill, region) = common::odds::varied(i, req, &mut rng);
        let Some((p, mc)) = odds_and_monte_carlo(&cfg, req, skill, region) else {
            continue;
        };
        compared += 1;
        worst = worst.max((p - mc).abs());
        spread.push(mc);
    }
    spread.sort_by(f64::total_cmp);
    eprintln!("p_in vs Monte Carlo over {compared} requests: worst difference {:.2} points; Monte Carlo from {:.3} to {:.3}", 100.0 * worst, spread[0], spread[spread.len() - 1]);
    assert!(compared >= 30, "only {compared} hits");
    assert!(
        spread[0] < 0.8 && spread[spread.len() - 1] > 0.95,
        "the requests do not spread the odds: {spread:?}"
    );
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn p_in_in_a_cross_wind_and_with_wide_azimuth_spreads_agrees_with_monte_carlo() {
    // Every other request in a 6 m/s wind across the court (the azimuth's pair is flown then:
    // the wind does not turn with the shot) and every third with an 8° azimuth spread; the
    // others as in still air with narrow spreads. Measured: worst 1.34 points over 22 (at a
    // 20° spread, 4.4 points on a cross-court drive in still air: see `odds`).
    let still = SimConfig::default();
    let mut windy = still;
    windy.flight.physics.wind = spinshot::DVec3::new(6.0, 0.0, 0.0);
    let mut rng = common::Rng(314);
    let (mut compared, mut worst) = (0, 0.0f64);
    for (i, mut req) in common::aim_requests(24, 21).into_iter().enumerate() {
        let cfg = if i % 2 == 0 { windy } else { still };
        let region = Region::SinglesHalf(Side::of(req.target.1));
        let wide = i % 3 == 0;
        let skill = Skill {
            speed: rng.range(0.3, 2.0),
            elevation: rng.range(0.3, 2.0).to_radians(),
            azimuth: if wide { 8f64 } else { rng.range(0.3, 2.0) }.to_radians(),
            spin: rng.range(5.0, 40.0),
            sidespin: if i % 4 < 2 { rng.range(5.0, 30.0) } else { 0.0 },
        };
        req.bounds.sidespin = Range::new(-100.0, 100.0);
        let Some((p, mc)) = odds_and_monte_carlo(&cfg, req, skill, region) else {
            continue;
        };
        compared += 1;
        worst = worst.max((p - mc).abs());
    }
    eprintln!(
        "cross winds and wide spreads: {compared} requests, worst difference {:.2} points",
        100.0 * worst
    );
    assert!(compared >= 20, "only {compared} hits");
}

spin_test! {
    /// `perturb` draws the same executed shot for the same seed natively and on wasm (a digest
    /// of 1 000 draws), never a negative speed, and its errors have the skill's spread.
    fn perturb_is_deterministic_and_spread_by_the_skill() {
        let aimed = spinshot::flight::Launch { origin: spinshot::DVec3::new(0.0, 1.0, -11.885), speed: 1.0, elevation: 0.1, azimuth: 0.05, spin: 200.0, sidespin: 0.0 };
        let skill = Skill { speed: 2.0, elevation: 0.02, azimuth: 0.01, spin: 30.0, sidespin: 10.0 };
        let mut d = common::Digest::new();
        let (mut m, mut v) = ([0.0; 5], [0.0; 5]);
        let n = 1000;
        for seed in 0..n {
            let l = perturb(&aimed, &skill, seed);
            assert_eq!(l, perturb(&aimed, &skill, seed));
            assert!(l.speed >= 0.0);
            let e = [l.speed - aimed.speed, l.elevation - aimed.elevation, l.azimuth - aimed.azimuth, l.spin - aimed.spin, l.sidespin - aimed.sidespin];
            for k in 0..5 {
                m[k] += e[k] / n as f64;
                v[k] += e[k] * e[k] / n as f64;
                d.add(e[k]);
            }
        }
        // Speed is clamped at 0 (aimed at 1 m/s with a 2 m/s spread): skip its moments.
        for k in 1..5 {
            let sd = skill.deviations()[k];
            assert!(m[k].abs() < 0.12 * sd && (v[k].sqrt() / sd - 1.0).abs() < 0.08, "error {k}: mean {} sd {}", m[k], v[k].sqrt());
        }
        assert_eq!(d.0, PERTURB_DIGEST, "digest {:#018x}", d.0);
    }
}

/// The digest of 1 000 `perturb` draws; the same on every target.
const PERTURB_DIGEST: u64 = 0xef16335d0add9885;

spin_test! {
    /// `pIn` is the same number natively and on wasm, where its lattice runs two half-points
    /// to a SIMD128 vector: a digest of its bits over 24 varied requests with skills (serves
    /// into boxes, rallies into halves, some with sidespin errors and bounds).
    fn p_in_is_the_same_on_every_target() {
        let cfg = SimConfig::default();
        let mut d = common::Digest::new();
        let mut counted = 0;
        for (i, mut req) in common::aim_requests(24, 9).into_iter().enumerate() {
            let region = if i % 4 == 0 {
                Region::Service(Side::Far, if req.target.0 > 0.0 { ServiceBox::Deuce } else { ServiceBox::Ad })
            } else {
                Region::SinglesHalf(Side::of(req.target.1))
            };
            if i % 5 == 2 {
                req.bounds.sidespin = Range::new(-100.0, 100.0);
            }
            let k = i as f64 / 24.0;
            let skill = Skill {
                speed: 0.3 + 1.7 * k,
                elevation: (0.3 + 1.7 * (1.0 - k)).to_radians(),
                azimuth: (0.3 + k).to_radians(),
                spin: 5.0 + 35.0 * k,
                sidespin: if i % 3 == 0 { 5.0 + 25.0 * k } else { 0.0 },
            };
            req.odds = Some(Odds { skill, region: region.rect_on(&cfg.court) });
            let r = aim(&cfg.flight, &cfg.net, &req).unwrap();
            if let Some(p) = r.p_in {
                d.add(p);
                counted += 1;
            }
        }
        assert!(counted >= 20, "only {counted} results carry p_in");
        assert_eq!(d.0, P_IN_DIGEST, "digest {:#018x}", d.0);
    }
}

/// The digest of `pIn` over the requests above; the same on every target (0x0fe547caa377bb81
/// while the differences were flown at 1/3 s, 0x4159e7890e330271 on the 1 021-point lattice).
const P_IN_DIGEST: u64 = 0x80d9d8d7894905b4;
