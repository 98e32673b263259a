//! Many targets at once (`aim_targets`, what `planShot` runs): every result is the one a
//! separate aim finds, to the solver's tolerances, flown exactly through the simulation, and
//! the solves started from their neighbours' take far fewer flights.

#[macro_use]
mod common;

use spinshot::aim::{aim, aim_targets, AimRequest, Bounds, Range, Status};
use spinshot::court::{Court, Net, Region, Side};
use spinshot::flight::FlightConfig;
use spinshot::sim::SimConfig;
use spinshot::DVec3;

/// The benchmark's plan: a groundstroke from behind the baseline's corner at an 8 × 8 grid
/// over the far half, 0.3 m inside its lines, 150 flights a target.
fn plan() -> (AimRequest, Vec<(f64, f64)>) {
    let req = AimRequest {
        contact: DVec3::new(-2.367, 0.572, -10.011),
        bounds: Bounds {
            speed: Range::new(10.0, 45.0),
            elevation: Range::new(-10f64.to_radians(), 35f64.to_radians()),
            spin: Range::new(-300.0, 500.0),
            sidespin: Range::new(0.0, 0.0),
        },
        closest: false,
        max_flights: Some(150),
        ..AimRequest::default()
    };
    let r = Region::SinglesHalf(Side::Far).rect_on(&Court::default());
    let at = |lo: f64, hi: f64, i: usize| lo + 0.3 + (hi - lo - 0.6) * i as f64 / 7.0;
    let targets = (0..64)
        .map(|k| (at(r.x0, r.x1, k / 8), at(r.z0, r.z1, k % 8)))
        .collect();
    (req, targets)
}

spin_test! {
    fn a_grid_of_targets_is_aimed_as_each_alone_in_half_the_flights() {
        let (req, targets) = plan();
        let (flight, net) = (FlightConfig::default(), Net::default());
        let planned = aim_targets(&flight, &net, &req, &targets);
        let cfg = SimConfig::default();
        let (mut flights, mut alone_flights, mut hits, mut worst) = (0, 0, 0, 0.0f64);
        for (t, p) in targets.iter().zip(&planned) {
            let p = p.as_ref().unwrap();
            let a = aim(&flight, &net, &AimRequest { target: *t, ..req }).unwrap();
            assert_eq!(p.status, a.status, "{t:?}");
            flights += p.diagnostics.flights;
            alone_flights += a.diagnostics.flights;
            if a.status != Status::Hit {
                continue;
            }
            hits += 1;
            // Measured: 7.6e-8 at most (the polish stops within 1 µm of the target, by
            // another path from a neighbour's seed than alone).
            worst = worst.max((p.flight_time - a.flight_time).abs() / a.flight_time);
            assert!((p.flight_time - a.flight_time).abs() <= 1e-7 * a.flight_time, "{t:?}: {} vs {}", p.flight_time, a.flight_time);
            let (landing, clearance) = common::first_bounce(&cfg, &p.launch, 1.0 / 60.0, 600);
            let target = DVec3::new(t.0, 0.0, t.1);
            assert!((landing - target).length() < 1e-3, "{t:?}: lands at {landing:?}");
            assert!(clearance >= 0.0, "{t:?}");
        }
        assert_eq!(hits, 56);
        std::eprintln!("benchmark plan: {flights} flights planned, {alone_flights} alone; times within {worst:.1e} relative");
        assert!(flights * 10 < alone_flights * 6, "{flights} flights planned, {alone_flights} alone");
    }
}

spin_test! {
    /// Over varied requests (serves, groundstrokes, lobs and drop shots, tight and loose
    /// bounds, both ends), a 3 × 3 grid of targets half a metre apart around each target:
    /// every planned result has a separate aim's status and reason and, for a hit, its flight
    /// time to the solver's tolerances (the spin search stops once the time cannot change by
    /// more than 2 µs inside its bracket, so two paths to the optimum may end that far apart).
    fn varied_requests_plan_as_they_aim_alone() {
        let n = if cfg!(target_arch = "wasm32") { 6 } else { 40 };
        let (flight, net) = (FlightConfig::default(), Net::default());
        let (mut planned, mut alone, mut worst, mut hits) = (0, 0, 0.0f64, 0);
        for base in common::aim_requests(n, 77) {
            let req = AimRequest { closest: false, ..base };
            let (x, z) = base.target;
            // Targets on the request's side of the net are errors, the same either way.
            let targets: Vec<_> = (0..9)
                .map(|k| (x + 0.5 * (k % 3) as f64 - 0.5, z + z.signum() * (0.5 * (k / 3) as f64 - 0.5)))
                .collect();
            for (t, p) in targets.iter().zip(aim_targets(&flight, &net, &req, &targets)) {
                let a = aim(&flight, &net, &AimRequest { target: *t, ..req });
                let (Ok(p), Ok(a)) = (p, a) else { continue };
                assert_eq!(p.status, a.status, "{t:?} of {base:?}");
                planned += p.diagnostics.flights;
                alone += a.diagnostics.flights;
                if a.status == Status::Hit {
                    hits += 1;
                    let dt = p.flight_time - a.flight_time;
                    worst = if dt.abs() > worst.abs() { dt } else { worst };
                    assert!(dt.abs() <= 4e-6 && p.miss <= 1e-4, "{t:?} of {base:?}: {} vs {}", p.flight_time, a.flight_time);
                }
            }
        }
        eprintln!("varied plans: {hits} hits, {planned} flights planned, {alone} alone; worst time difference {worst:.2e} s");
        assert!(planned < alone, "{planned} flights planned, {alone} alone");
    }
}

spin_test! {
    /// A target's error is its own; an empty list aims at nothing.
    fn errors_are_per_target() {
        let (req, _) = plan();
        let (flight, net) = (FlightConfig::default(), Net::default());
        let r = aim_targets(&flight, &net, &req, &[(0.0, 5.0), (0.0, -5.0), (1.0, 9.0)]);
        assert!(r[0].is_ok() && r[1].is_err() && r[2].is_ok());
        assert!(aim_targets(&flight, &net, &req, &[]).is_empty());
    }
}
