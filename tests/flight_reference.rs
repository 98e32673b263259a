//! The flight against an independent high-accuracy solution (SciPy DOP853, rtol 1e-11;
//! `scripts/reference.py`, results committed in `tests/data`).

#[macro_use]
mod common;

use spinshot::flight::{FlightConfig, Integrator, Launch};
use spinshot::units::deg_to_rad;
use spinshot::DVec3;

const LANDINGS: &str = include_str!("data/landings.csv");
const CRITERION: &str = include_str!("data/criterion.csv");

spin_test! {
    /// Default configuration (RK4, 1/30 s) and the paper's (Heun, 1/120 s, the default before
    /// it): landing point within 1 mm and flight time within 0.5 ms of the reference, over 60
    /// serves, groundstrokes, lobs, drop shots and sidespin shots.
    fn default_config_matches_reference_landings() {
        let paper = FlightConfig { integrator: Integrator::Heun, step: 1.0 / 120.0, ..FlightConfig::default() };
        for config in [FlightConfig::default(), paper] {
            landings_match(config);
        }
    }
}

/// The landings of `config` against the reference: within 1 mm and 0.5 ms.
fn landings_match(config: FlightConfig) {
    let (h, rows) = common::csv(LANDINGS);
    assert!(rows.len() >= 50);
    let flight = config.build().unwrap();
    let (mut worst_d, mut worst_t) = (0.0f64, 0.0f64);
    for row in &rows {
        let g = |n: &str| row[common::col(&h, n)];
        let launch = common::launch_of(&h, row);
        let l = flight
            .fly_to_ground(&launch.state(flight.radius()).unwrap())
            .unwrap()
            .expect("lands");
        let d = ((l.point.x - g("land_x")).powi(2) + (l.point.z - g("land_z")).powi(2)).sqrt();
        worst_d = worst_d.max(d);
        worst_t = worst_t.max((l.time - g("time")).abs());
        let net_ref = g("net_y");
        match l.net {
            Some(n) => assert!(
                (n.point.y - net_ref).abs() < 1e-3,
                "net height {} vs {}",
                n.point.y,
                net_ref
            ),
            None => assert!(net_ref.is_nan()),
        }
    }
    eprintln!("reference landings ({:?}, {} s): worst distance {worst_d:.3e} m, worst time {worst_t:.3e} s", config.integrator, config.step);
    assert!(worst_d < 1e-3, "worst landing error {worst_d} m");
    assert!(worst_t < 5e-4, "worst time error {worst_t} s");
}

/// Worst per-coordinate deviation (m) of `integrator` at dt = 1/30 s from the reference
/// positions sampled every 1/30 s, over all 40 criterion shots.
fn criterion_error(integrator: Integrator) -> f64 {
    let (h, rows) = common::csv(CRITERION);
    let cfg = FlightConfig {
        integrator,
        step: 1.0 / 30.0,
        ..FlightConfig::default()
    };
    let flight = cfg.build().unwrap();
    let mut worst = 0.0f64;
    let mut i = 0;
    while i < rows.len() {
        let shot = rows[i][common::col(&h, "shot")];
        let g = |r: &Vec<f64>, n: &str| r[common::col(&h, n)];
        let r0 = &rows[i];
        let launch = Launch {
            origin: DVec3::new(g(r0, "ox"), g(r0, "oy"), g(r0, "oz")),
            speed: g(r0, "speed"),
            elevation: deg_to_rad(g(r0, "elevation_deg")),
            azimuth: 0.0,
            spin: g(r0, "spin"),
            sidespin: 0.0,
        };
        let mut s = launch.state(flight.radius()).unwrap();
        let mut k = 0usize;
        while i < rows.len() && rows[i][common::col(&h, "shot")] == shot {
            let r = &rows[i];
            let want = DVec3::new(g(r, "x"), g(r, "y"), g(r, "z"));
            let err = (s.pos - want).abs().max_element();
            worst = worst.max(err);
            s = flight
                .segment(&s, cfg.step, k as f64 * cfg.step)
                .unwrap()
                .end;
            k += 1;
            i += 1;
        }
    }
    worst
}

spin_test! {
    /// The paper's criterion at dt = 1/30 s, 20–50 m/s, −5°..25°, −200..600 rad/s: Heun and
    /// midpoint stay within 0.1 m per coordinate of the reference over the whole flight;
    /// Euler does not.
    fn paper_criterion_heun_midpoint_pass_euler_fails() {
        let heun = criterion_error(Integrator::Heun);
        let mid = criterion_error(Integrator::Midpoint);
        let euler = criterion_error(Integrator::Euler);
        let rk4 = criterion_error(Integrator::Rk4);
        eprintln!("criterion dt=1/30: euler {euler:.4} m, midpoint {mid:.4} m, heun {heun:.4} m, rk4 {rk4:.2e} m");
        assert!(heun < 0.1, "heun {heun}");
        assert!(mid < 0.1, "midpoint {mid}");
        assert!(rk4 < heun, "rk4 {rk4} heun {heun}");
        assert!(euler > 0.1, "euler {euler}");
    }
}
