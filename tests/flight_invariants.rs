//! Closed forms and invariants of the flight model.

#[macro_use]
mod common;

use spinshot::flight::{BallState, FlightConfig, Integrator, Launch};
use spinshot::model::{AeroModel, Physics};
use spinshot::units::deg_to_rad;
use spinshot::DVec3;

fn vacuum() -> FlightConfig {
    FlightConfig {
        physics: Physics {
            air_density: 0.0,
            ..Physics::default()
        },
        ..FlightConfig::default()
    }
}

spin_test! {
    /// No drag, no spin: every integrator of order >= 2 follows the parabola to 1e-9 m, and
    /// the in-step landing matches the closed-form landing time and point.
    fn vacuum_flight_is_a_parabola() {
        for integrator in [Integrator::Midpoint, Integrator::Heun, Integrator::Rk4] {
            let flight = FlightConfig { integrator, ..vacuum() }.build().unwrap();
            let g = 9.81;
            let (y0, v, el) = (1.2, 25.0, deg_to_rad(12.0));
            let launch = Launch {
                origin: DVec3::new(0.5, y0, -11.0),
                speed: v,
                elevation: el,
                azimuth: deg_to_rad(5.0),
                spin: 0.0,
                sidespin: 0.0,
            };
            let mut s = launch.state(flight.radius()).unwrap();
            let v0 = s.vel;
            let p0 = s.pos;
            for k in 1..=60 {
                s = flight.segment(&s, flight.step(), 0.0).unwrap().end;
                let t = k as f64 * flight.step();
                let want = p0 + v0 * t + DVec3::new(0.0, -0.5 * g * t * t, 0.0);
                assert!((s.pos - want).length() < 1e-9, "{integrator:?} at {t}: {:?} vs {want:?}", s.pos);
            }
            let land = flight.fly_to_ground(&launch.state(flight.radius()).unwrap()).unwrap().unwrap();
            let r = flight.radius();
            // y0 + vy t − g t²/2 = r
            let t_land = (v0.y + (v0.y * v0.y + 2.0 * g * (y0 - r)).sqrt()) / g;
            assert!((land.time - t_land).abs() < 1e-9, "{} vs {t_land}", land.time);
            let want = p0 + v0 * t_land;
            assert!((land.point.x - want.x).abs() < 1e-9 && (land.point.z - want.z).abs() < 1e-9);
        }
    }
}

spin_test! {
    /// Drag never adds energy and Magnus does no work: mechanical energy per unit mass never
    /// rises from one RK4 step to the next, over a spread of shots with spin.
    fn mechanical_energy_never_rises() {
        let mut rng = common::Rng(7);
        for aero in [AeroModel::Cross, AeroModel::Stepanek] {
            let cfg = FlightConfig {
                integrator: Integrator::Rk4,
                physics: Physics { aero, ..Physics::default() },
                ..FlightConfig::default()
            };
            let flight = cfg.build().unwrap();
            for _ in 0..40 {
                let launch = Launch {
                    origin: DVec3::new(0.0, rng.range(0.3, 3.0), -11.0),
                    speed: rng.range(5.0, 60.0),
                    elevation: deg_to_rad(rng.range(-10.0, 60.0)),
                    azimuth: deg_to_rad(rng.range(-20.0, 20.0)),
                    spin: rng.range(-600.0, 600.0),
                    sidespin: rng.range(-300.0, 300.0),
                };
                let mut s = launch.state(flight.radius()).unwrap();
                let mut e = s.specific_energy(9.81);
                for _ in 0..400 {
                    s = flight.segment(&s, cfg.step, 0.0).unwrap().end;
                    let e2 = s.specific_energy(9.81);
                    assert!(e2 <= e + 1e-12 * e.abs().max(1.0), "energy rose {e} -> {e2}");
                    e = e2;
                }
            }
        }
    }
}

spin_test! {
    /// The Magnus acceleration is perpendicular to the velocity, for any spin axis; drag is
    /// antiparallel to it. These are the very terms the integrators add: gravity + drag +
    /// Magnus equals `accel` to the bit.
    fn magnus_is_perpendicular_and_drag_opposes() {
        let f = Physics::default().forces().unwrap();
        let mut rng = common::Rng(11);
        for _ in 0..1000 {
            let v = DVec3::new(rng.range(-50.0, 50.0), rng.range(-30.0, 30.0), rng.range(-50.0, 50.0));
            let w = DVec3::new(rng.range(-600.0, 600.0), rng.range(-600.0, 600.0), rng.range(-600.0, 600.0));
            let mut sum = f.drag(v, w) + f.magnus(v, w);
            sum.y -= 9.81;
            assert_eq!(sum, f.accel(v, w));
            let m = f.magnus(v, w);
            assert!(m.dot(v).abs() <= 1e-12 * m.length() * v.length() + 1e-300);
            let d = f.drag(v, w);
            assert!(d.dot(v) < 0.0 && d.cross(v).length() <= 1e-12 * d.length() * v.length());
        }
    }
}

spin_test! {
    /// A pure top- or backspin shot reproduces the paper's eq. (5) term for term, in the
    /// shot's vertical plane, and never leaves that plane.
    fn topspin_shot_reproduces_equation_5_in_its_plane() {
        let p = Physics::default();
        let f = p.forces().unwrap();
        let (r, m, d) = (p.ball.radius, p.ball.mass, p.air_density);
        let km = d * core::f64::consts::PI * r * r / (2.0 * m);
        for &(vx, vy, w) in &[(30.0, 3.0, 300.0), (22.0, -4.0, -150.0), (45.0, 8.0, 520.0), (12.0, 6.0, -400.0)] {
            let speed = f64::sqrt(vx * vx + vy * vy);
            let x = speed / (f64::abs(w) * r);
            // Corrected eq. (4).
            let cd = 0.55 + (22.5 + 4.2 * x.powf(2.5)).powf(-0.4);
            let kd = cd * km;
            let mag = km * f64::abs(w) * r * speed / (2.0 * f64::abs(w) * r + speed);
            let ax = -kd * vx * speed + w.signum() * mag * vy;
            let ay = -9.81 - kd * vy * speed - w.signum() * mag * vx;
            // The same shot heading down the court at azimuth 30°.
            let az = deg_to_rad(30.0);
            let dir = DVec3::new(az.sin(), 0.0, az.cos());
            let launch = Launch { origin: DVec3::new(0.0, 1.0, -11.0), speed, elevation: vy.atan2(vx), azimuth: az, spin: w, sidespin: 0.0 };
            let s = launch.state(r).unwrap();
            let a = f.accel(s.vel, s.spin);
            let a_h = a.dot(dir);
            // The model's `q^(-2/5)` is within 3.4e-9 relative of `powf`'s, so its drag
            // coefficient within 1.2e-9 (the bracket term is at most 0.29 of C_d ≥ 0.55).
            let drag = 1.2e-9 * kd * speed * speed;
            assert!((a_h - ax).abs() <= drag + 1e-12 * ax.abs().max(1.0), "horizontal {a_h} vs {ax}");
            assert!((a.y - ay).abs() <= drag + 1e-12 * ay.abs().max(1.0), "vertical {} vs {ay}", a.y);
            let lateral = DVec3::Y.cross(dir);
            assert!(a.dot(lateral).abs() < 1e-12);
            // Fly it: the lateral offset from the vertical plane stays at rounding level.
            let flight = FlightConfig::default().build().unwrap();
            let land = flight.fly_to_ground(&s).unwrap().unwrap();
            let off = (land.point - launch.origin).dot(lateral);
            assert!(off.abs() < 1e-9, "left the plane by {off}");
        }
    }
}

spin_test! {
    /// The spin-dependent drag (corrected eq. 4) is 0.55 without spin, rises with spin, and
    /// tends to ~0.838 (+52 %) at very high spin; Stepanek's fit is close to it.
    fn drag_coefficient_shape() {
        let c = AeroModel::Cross;
        assert_eq!(c.drag_coefficient(30.0, 0.0), 0.55);
        let mut last = 0.55;
        for k in 1..50 {
            let cd = c.drag_coefficient(30.0, k as f64 * 2.0);
            assert!(cd > last);
            last = cd;
        }
        let high = c.drag_coefficient(1e-3, 1e3);
        assert!((high - (0.55 + 22.5f64.powf(-0.4))).abs() < 1e-9 && (high - 0.838).abs() < 1e-3);
        let s = AeroModel::Stepanek;
        for k in 0..20 {
            let sp = k as f64;
            assert!((s.drag_coefficient(25.0, sp) - c.drag_coefficient(25.0, sp)).abs() < 0.05);
            assert!((s.lift_coefficient(25.0, sp) - c.lift_coefficient(25.0, sp)).abs() < 0.02);
        }
    }
}

spin_test! {
    /// A state that stays where it is (zero speed) has no drag or lift and falls freely.
    fn zero_speed_is_free_fall() {
        let f = Physics::default().forces().unwrap();
        let a = f.accel(DVec3::ZERO, DVec3::new(100.0, 0.0, 0.0));
        assert_eq!(a, DVec3::new(0.0, -9.81, 0.0));
        let s = BallState { pos: DVec3::new(0.0, 2.0, 0.0), vel: DVec3::ZERO, spin: DVec3::ZERO };
        let l = FlightConfig::default().build().unwrap().fly_to_ground(&s).unwrap().unwrap();
        assert!(l.time > 0.6 && l.time < 0.7);
    }
}
