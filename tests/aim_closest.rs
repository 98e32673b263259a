//! Unreachable targets: the shot returned is the closest net-clearing one, within 1 cm of a
//! brute-force search (a dense grid over speed, elevation and spin, then two finer grids
//! around the best) that uses only the public flight API. Native only (≈ 25 000 flights each).
#![cfg(not(target_arch = "wasm32"))]

mod common;

use spinshot::aim::{aim, AimRequest, Range, Status};
use spinshot::court::Net;
use spinshot::flight::{Flight, Launch};
use spinshot::sim::SimConfig;
use spinshot::DVec3;

/// The landing's distance from the target of a net-clearing shot (by the aim's own criterion:
/// the whole ball clears the cord with a millimetre to spare), `None` otherwise.
fn miss(f: &Flight, net: &Net, req: &AimRequest, z: [f64; 3]) -> Option<f64> {
    let az = (req.target.0 - req.contact.x).atan2(req.target.1 - req.contact.z);
    let l = Launch {
        origin: req.contact,
        speed: z[0],
        elevation: z[1],
        azimuth: az,
        spin: z[2],
        sidespin: 0.0,
    };
    let land = f.fly_to_ground(&l.state(f.radius()).ok()?).ok()??;
    let n = land.net?;
    let clears = common::clears_cord(&n, net.height_at(n.point.x), f.radius());
    clears.then(|| (land.point - DVec3::new(req.target.0, 0.0, req.target.1)).length())
}

fn brute(f: &Flight, net: &Net, req: &AimRequest) -> f64 {
    let b = [req.bounds.speed, req.bounds.elevation, req.bounds.spin];
    let mut ranges = b.map(|r| (r.min, r.max));
    let mut best = (f64::INFINITY, [0.0; 3]);
    for (round, n) in [30usize, 11, 11].into_iter().enumerate() {
        let n = if round == 0 { [n, 40, 15] } else { [n, n, n] };
        let at = |k: usize, i: usize| {
            ranges[k].0 + (ranges[k].1 - ranges[k].0) * i as f64 / (n[k] - 1) as f64
        };
        for i in 0..n[0] {
            for j in 0..n[1] {
                for k in 0..n[2] {
                    let z = [at(0, i), at(1, j), at(2, k)];
                    if let Some(m) = miss(f, net, req, z) {
                        if m < best.0 {
                            best = (m, z);
                        }
                    }
                }
            }
        }
        let z = best.1;
        for k in 0..3 {
            let d = (ranges[k].1 - ranges[k].0) / (n[k] - 1) as f64;
            ranges[k] = ((z[k] - d).max(b[k].min), (z[k] + d).min(b[k].max));
        }
    }
    best.0
}

#[test]
fn the_closest_shot_is_within_a_centimetre_of_brute_force() {
    let cfg = SimConfig::default();
    let f = cfg.flight.build().unwrap();
    let d = |x: f64| x.to_radians();
    let base = AimRequest {
        contact: DVec3::new(0.0, 1.0, -11.885),
        ..AimRequest::default()
    };
    let mut reqs = Vec::new();
    // The playground's defaults (spin −2800…4700 rpm) just behind the net: the case the grid
    // diagnosis used to miss by 1.55 m.
    let mut r = base;
    r.bounds.spin = Range::new(-293.2, 492.2);
    r.target = (0.5, 0.9);
    reqs.push(r);
    for (vmax, t) in [
        (14.0, (0.0, 11.0)),
        (16.0, (2.0, 11.5)),
        (12.0, (-3.0, 9.0)),
    ] {
        let mut r = base;
        r.bounds.speed = Range::new(5.0, vmax);
        r.target = t;
        reqs.push(r);
    }
    for t in [(0.0, 2.0), (1.0, 4.0), (-2.0, 1.0)] {
        let mut r = base;
        r.bounds.speed = Range::new(35.0, 45.0);
        r.target = t;
        reqs.push(r);
    }
    for t in [(0.0, 6.0), (2.0, 9.0)] {
        let mut r = base;
        r.contact.y = 0.5;
        r.bounds.elevation = Range::new(d(-10.0), d(-2.0));
        r.target = t;
        reqs.push(r);
    }
    let mut worst: f64 = f64::NEG_INFINITY;
    // At the default cap (600 flights: a target just behind the net spends most of it on the
    // failed solve, whose nearest net-clearing flight is then where the search starts) and
    // with room for the whole search.
    for (req, cap) in reqs.iter().flat_map(|r| [(r, None), (r, Some(3000))]) {
        let req = &AimRequest {
            max_flights: cap,
            ..*req
        };
        let r = aim(&cfg.flight, &cfg.net, req).unwrap();
        assert!(
            matches!(r.status, Status::Unreachable(_)),
            "{req:?} is reachable"
        );
        let reference = brute(&f, &cfg.net, req);
        let gap = r.miss - reference;
        eprintln!(
            "solver z {:?}",
            [r.launch.speed, r.launch.elevation, r.launch.spin]
        );
        eprintln!(
            "target {:?}, cap {cap:?}: closest {:.4} m, brute force {:.4} m ({:?})",
            req.target, r.miss, reference, r.status
        );
        worst = worst.max(gap);
        if reference.is_finite() {
            assert!(
                gap <= 0.01,
                "closest shot {} m vs brute force {reference} m: {req:?}",
                r.miss
            );
            assert!(r.net_clearance.is_some());
        }
    }
    eprintln!(
        "closest vs brute force over {} unreachable requests, at the default cap and at 3000 flights: worst {:+.4} m",
        reqs.len(),
        worst
    );
}
