//! Unreachable targets, bounded work on adversarial bounds, and invalid requests.

#[macro_use]
mod common;

use spinshot::aim::{aim, AimRequest, Bounds, Method, Range, Reason, Status};
use spinshot::court::Net;
use spinshot::flight::FlightConfig;
use spinshot::{DVec3, Error};

const METHODS: [Method; 3] = [Method::Fast, Method::Nested, Method::Penalty];

fn run(req: AimRequest) -> spinshot::aim::AimResult {
    aim(&FlightConfig::default(), &Net::singles(), &req).unwrap()
}

fn deg(a: f64, b: f64) -> Range {
    Range::new(a.to_radians(), b.to_radians())
}

spin_test! {
    /// Out of range for v_max: too short.
    fn too_short_when_v_max_is_too_low() {
        for method in METHODS {
            let req = AimRequest {
                target: (0.0, 11.0),
                bounds: Bounds { speed: Range::new(10.0, 18.0), elevation: deg(5.0, 20.0), spin: Range::new(0.0, 200.0), sidespin: Range::new(0.0, 0.0) },
                method,
                ..AimRequest::default()
            };
            let r = run(req);
            assert_eq!(r.status, Status::Unreachable(Reason::TooShort), "{method:?}");
            // The closest shot that clears the net lands short of the target.
            assert!(r.net_clearance.is_some_and(|c| c >= 0.0335 - 1e-9));
            assert!(r.landing.z < 11.0);
        }
    }
}

spin_test! {
    /// Tight angle bounds put the net in the way.
    fn net_in_the_way_for_tight_angles() {
        for method in METHODS {
            let req = AimRequest {
                target: (0.0, 4.0),
                bounds: Bounds { speed: Range::new(20.0, 45.0), elevation: deg(-2.0, 0.5), spin: Range::new(0.0, 300.0), sidespin: Range::new(0.0, 0.0) },
                method,
                ..AimRequest::default()
            };
            assert_eq!(run(req).status, Status::Unreachable(Reason::Net), "{method:?}");
        }
    }
}

spin_test! {
    /// A v_min too high for a short target: everything goes long.
    fn too_long_when_v_min_is_too_high() {
        for method in METHODS {
            let req = AimRequest {
                target: (0.0, 1.0),
                bounds: Bounds { speed: Range::new(35.0, 45.0), elevation: deg(0.0, 10.0), spin: Range::new(-100.0, 100.0), sidespin: Range::new(0.0, 0.0) },
                method,
                ..AimRequest::default()
            };
            let r = run(req);
            assert_eq!(r.status, Status::Unreachable(Reason::TooLong), "{method:?}");
            assert!(r.landing.z > 1.0);
        }
    }
}

spin_test! {
    /// Without the closest shot's search (`closest: false`, as a plan aims), a target 30 cm
    /// past the net — where no shot in the bounds drops steeply enough — is found infeasible
    /// from a few flights per spin: every spin's landing curve passes below the cord even at
    /// its top, which proves the reason `net`. The diagnosis reads the solve's own flights:
    /// its nearest net-clearing one, flown exactly, which the simulation flies to the same
    /// landing.
    fn a_planning_aim_just_past_the_net_is_unreachable_in_few_flights() {
        let req = AimRequest {
            contact: DVec3::new(-2.37, 0.57, -10.01),
            target: (0.54, 0.3),
            closest: false,
            ..AimRequest::default()
        };
        let r = run(req);
        assert_eq!(r.status, Status::Unreachable(Reason::Net));
        assert_eq!(r.diagnostics.termination, spinshot::aim::Termination::Infeasible);
        // 150 flights before the curve tops were looked at first (and the grid flown).
        assert!(r.diagnostics.flights <= 60, "{} flights", r.diagnostics.flights);
        assert!(r.net_clearance.is_some_and(|c| c >= 0.0335) && r.landing.z > 0.3);
        let cfg = spinshot::sim::SimConfig::default();
        let (landing, _) = common::first_bounce(&cfg, &r.launch, 1.0 / 60.0, 600);
        assert!((landing - r.landing).length() < 1e-3, "{landing:?} vs {:?}", r.landing);
        // The search with the closest shot gives the same reason (its grid's flights, lobs
        // landing long, would say `tooLong`: the proof outranks them).
        assert_eq!(run(AimRequest { closest: true, ..req }).status, r.status);
        // With a skill, only the searched closest shot carries odds (the plan's shot is no
        // shot a player would choose).
        let odds = Some(spinshot::aim::Odds {
            skill: spinshot::aim::Skill { speed: 1.0, elevation: 0.01, azimuth: 0.01, spin: 10.0, sidespin: 5.0 },
            region: spinshot::court::Region::SinglesHalf(spinshot::court::Side::Far).rect_on(&spinshot::court::Court::default()),
        });
        assert_eq!(run(AimRequest { odds, ..req }).p_in, None);
        assert!(run(AimRequest { odds, closest: true, ..req }).p_in.is_some());
    }
}

spin_test! {
    /// Adversarial bounds: tiny, zero-width and huge ranges, and tiny budgets. Every method
    /// terminates within its cap (the diagnosis included) with a valid outcome.
    fn adversarial_bounds_terminate() {
        let cases = [
            Bounds { speed: Range::new(30.0, 30.0), elevation: deg(5.0, 5.0), spin: Range::new(0.0, 0.0), sidespin: Range::new(0.0, 0.0) },
            Bounds { speed: Range::new(30.0, 30.0 + 1e-9), elevation: deg(5.0, 5.0 + 1e-9), spin: Range::new(100.0, 100.0 + 1e-9), sidespin: Range::new(0.0, 0.0) },
            Bounds { speed: Range::new(0.0, 120.0), elevation: deg(-89.0, 89.0), spin: Range::new(-1500.0, 1500.0), sidespin: Range::new(0.0, 0.0) },
            Bounds { speed: Range::new(0.0, 0.0), elevation: deg(0.0, 0.0), spin: Range::new(0.0, 0.0), sidespin: Range::new(0.0, 0.0) },
            Bounds { speed: Range::new(25.0, 45.0), elevation: deg(-10.0, 35.0), spin: Range::new(-300.0, -300.0), sidespin: Range::new(0.0, 0.0) },
        ];
        for b in cases {
            for method in METHODS {
                for (max, closest) in [(None, true), (Some(3), true), (Some(40), true), (None, false), (Some(3), false)] {
                    let req = AimRequest { bounds: b, method, max_flights: max, target: (1.0, 7.0), closest, ..AimRequest::default() };
                    let r = run(req);
                    let cap = max.unwrap_or(method.default_max_flights());
                    assert!(r.diagnostics.flights <= cap, "{method:?} {b:?}: {} flights", r.diagnostics.flights);
                    match r.status {
                        Status::Hit => assert!(r.miss <= 1e-4 && r.net_clearance.unwrap() >= 0.0335 - 1e-9),
                        Status::Unreachable(_) => {}
                    }
                }
            }
        }
    }
}

spin_test! {
    fn invalid_requests_are_typed_errors() {
        let ok = AimRequest::default();
        let bad = |f: &dyn Fn(&mut AimRequest)| {
            let mut r = ok;
            f(&mut r);
            aim(&FlightConfig::default(), &Net::singles(), &r).unwrap_err()
        };
        assert!(matches!(bad(&|r| r.bounds.speed = Range::new(40.0, 20.0)), Error::InvertedBounds { field: "bounds.speed", .. }));
        assert!(matches!(bad(&|r| r.bounds.spin = Range::new(f64::NAN, 1.0)), Error::Invalid { field: "bounds.spin", .. }));
        assert!(matches!(bad(&|r| r.bounds.elevation = Range::new(-2.0, 0.0)), Error::Invalid { field: "bounds.elevation", .. }));
        assert!(matches!(bad(&|r| r.target = (0.0, -5.0)), Error::Geometry { field: "target", .. }));
        assert!(matches!(bad(&|r| r.contact = DVec3::new(0.0, 0.01, -11.0)), Error::Geometry { field: "contact.y", .. }));
        assert!(matches!(bad(&|r| r.contact.x = f64::INFINITY), Error::Invalid { field: "contact.x", .. }));
        assert!(matches!(bad(&|r| r.tolerance = 0.0), Error::Invalid { field: "tolerance", .. }));
        assert!(matches!(bad(&|r| r.margin = Some(-1.0)), Error::Invalid { field: "margin", .. }));
        assert!(matches!(bad(&|r| r.max_flights = Some(0)), Error::Invalid { field: "max_flights", .. }));
        let msg = bad(&|r| r.bounds.speed = Range::new(40.0, 20.0)).to_string();
        assert!(msg.contains("bounds.speed") && msg.contains("inverted"), "{msg}");
    }
}

spin_test! {
    /// The example's request (`cargo run --example aim -- --from 0,1,-11.885 --to 1.5,8 …`)
    /// is a hit for every method, and `fast` is the quickest shot.
    fn example_request() {
        let base = AimRequest {
            contact: DVec3::new(0.0, 1.0, -11.885),
            target: (1.5, 8.0),
            bounds: Bounds { speed: Range::new(10.0, 45.0), elevation: deg(-10.0, 35.0), spin: Range::new(-300.0, 500.0), sidespin: Range::new(0.0, 0.0) },
            ..AimRequest::default()
        };
        let times: Vec<f64> = METHODS.iter().map(|&m| {
            let r = run(AimRequest { method: m, ..base });
            assert_eq!(r.status, Status::Hit, "{m:?}");
            r.flight_time
        }).collect();
        assert!(times[0] <= times[1] + 1e-9 && times[0] <= times[2] + 1e-9, "{times:?}");
    }
}
