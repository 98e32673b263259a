//! Frame-rate independence and the cross-target golden digest.

#[macro_use]
mod common;

use spinshot::flight::{BallState, Launch};
use spinshot::sim::{EventKind, LaunchOptions, SimConfig, Simulation};
use spinshot::units::deg_to_rad;
use spinshot::DVec3;

fn shots() -> Vec<Launch> {
    let mut rng = common::Rng(2026);
    (0..12)
        .map(|_| Launch {
            origin: DVec3::new(
                rng.range(-3.0, 3.0),
                rng.range(0.5, 2.8),
                rng.range(-12.5, -9.0),
            ),
            speed: rng.range(12.0, 50.0),
            elevation: deg_to_rad(rng.range(-4.0, 30.0)),
            azimuth: deg_to_rad(rng.range(-10.0, 10.0)),
            spin: rng.range(-300.0, 600.0),
            sidespin: rng.range(-100.0, 100.0),
        })
        .collect()
}

/// Every internal state of every ball and every bounce point, stepping with `frames`.
fn run(frames: &mut dyn FnMut() -> f64) -> (Vec<(u64, u32, BallState)>, Vec<DVec3>) {
    let mut sim = Simulation::new(SimConfig::default()).unwrap();
    let r = sim.flight().radius();
    for l in shots() {
        sim.launch(l.state(r).unwrap(), LaunchOptions::default())
            .unwrap();
    }
    let mut states = Vec::new();
    let mut bounces = Vec::new();
    while sim.time() < 4.0 {
        sim.step(frames()).unwrap();
        for e in sim.events() {
            if let EventKind::Bounce { .. } = e.kind {
                bounces.push(e.point);
            }
        }
        for id in sim.ids().collect::<Vec<_>>() {
            states.push((sim.steps(), id.0, sim.state(id).unwrap()));
        }
    }
    // Keep one record per (step, ball): frames that took no step repeat the last one.
    states.dedup_by_key(|(s, id, _)| (*s, *id));
    (states, bounces)
}

/// Records keyed by internal step: compare at the steps both runs observed.
fn by_step(states: &[(u64, u32, BallState)]) -> std::collections::BTreeMap<(u64, u32), BallState> {
    states.iter().map(|(s, id, st)| ((*s, *id), *st)).collect()
}

spin_test! {
    /// 30, 60, 144 Hz and random-jitter frames give bit-identical internal states and
    /// bounce points.
    fn frame_pattern_does_not_change_the_simulation() {
        let mut f30 = || 1.0 / 30.0;
        let (s30, b30) = run(&mut f30);
        let mut f60 = || 1.0 / 60.0;
        let (s60, b60) = run(&mut f60);
        let mut f144 = || 1.0 / 144.0;
        let (s144, b144) = run(&mut f144);
        let mut rng = common::Rng(99);
        let mut jitter = move || rng.range(0.0005, 0.05);
        let (sj, bj) = run(&mut jitter);
        assert!(b30.len() > 12, "{} bounces", b30.len());
        for b in [&b60, &b144, &bj] {
            assert_eq!(&b30, b, "bounce points differ");
        }
        let fine = by_step(&s144);
        let mut compared = 0;
        for other in [&s30, &s60, &sj] {
            for (key, st) in by_step(other) {
                if let Some(f) = fine.get(&key) {
                    assert_eq!(f, &st, "state differs at {key:?}");
                    compared += 1;
                }
            }
        }
        assert!(compared > 500, "compared {compared}");
    }
}

/// A game that hits every ball back on a scheduled step, holding the simulation there with
/// `step_until`: the hits' states and the final states, stepping with `frames`.
fn scheduled_hits(frames: &mut dyn FnMut() -> f64) -> Vec<BallState> {
    let mut sim = Simulation::new(SimConfig::default()).unwrap();
    let r = sim.flight().radius();
    let ids: Vec<_> = shots()
        .iter()
        .map(|l| {
            sim.launch(l.state(r).unwrap(), LaunchOptions::default())
                .unwrap()
        })
        .collect();
    let mut seen = Vec::new();
    // Hits every 0.4 s or so (13 steps at 1/30 s): the first ball is sent back the way it
    // came.
    let h = sim.flight().step();
    let every = (0.4 / h).round() as u64;
    let mut next_hit = every;
    // 3 s, ended on a step of its own so every pattern stops at the same state.
    let end = (3.0 / h).round() as u64;
    while sim.steps() < end {
        sim.step_until(frames(), next_hit.min(end)).unwrap();
        assert!(sim.steps() <= next_hit.min(end), "stepped past the hold");
        assert!((0.0..=1.0).contains(&sim.alpha()), "alpha {}", sim.alpha());
        if sim.steps() == next_hit {
            if let Some(id) = ids.iter().copied().find(|&id| sim.state(id).is_some()) {
                let mut s = sim.state(id).unwrap();
                seen.push(s);
                s.vel = DVec3::new(-s.vel.x, s.vel.y.abs() + 3.0, -s.vel.z);
                assert!(sim.relaunch(id, s, LaunchOptions::default()).unwrap());
            }
            next_hit += every;
        }
    }
    seen.extend(ids.iter().filter_map(|&id| sim.state(id)));
    seen
}

spin_test! {
    /// Scheduled hits at 30, 60, 144 Hz and random-jitter frames: the same states, bit for
    /// bit, and the held frame time is spent afterwards (3 s simulated in every pattern).
    fn held_steps_do_not_depend_on_the_frame_pattern() {
        let a = scheduled_hits(&mut || 1.0 / 30.0);
        assert!(a.len() > 12, "{} states", a.len());
        let b = scheduled_hits(&mut || 1.0 / 144.0);
        let mut rng = common::Rng(5);
        let c = scheduled_hits(&mut move || rng.range(0.0005, 0.05));
        assert_eq!(a, b);
        assert_eq!(a, c);
        // A hold keeps the frame: 0.1 s held at step 0, then one step(0) spends it (steps of
        // 1/120 s here, so the counts are large).
        let mut config = SimConfig::default();
        config.flight.step = 1.0 / 120.0;
        let mut sim = Simulation::new(config).unwrap();
        assert_eq!(sim.step_until(0.1, 0).unwrap(), 0);
        assert_eq!(sim.alpha(), 1.0);
        assert_eq!(sim.step(0.0).unwrap(), 12);
        // At most `max_frame` is kept, however long the hold.
        for _ in 0..100 {
            sim.step_until(0.1, sim.steps()).unwrap();
        }
        assert_eq!(sim.step(0.0).unwrap(), 30);
    }
}

spin_test! {
    /// Golden digest of every internal state of a set of trajectories with bounces: the same
    /// constant natively and on wasm (libm everywhere, no fused multiply-add).
    fn golden_digest() {
        let mut sim = Simulation::new(SimConfig::default()).unwrap();
        let r = sim.flight().radius();
        // In launch order, whatever order the simulation stores its balls in.
        let launched: Vec<_> = shots()
            .iter()
            .map(|l| sim.launch(l.state(r).unwrap(), LaunchOptions::default()).unwrap())
            .collect();
        let order = |id| launched.iter().position(|l| *l == id).unwrap();
        let mut d = common::Digest::new();
        for _ in 0..480 {
            sim.tick();
            for &id in &launched {
                if let Some(s) = sim.state(id) {
                    d.add_vec(s.pos);
                    d.add_vec(s.vel);
                    d.add_vec(s.spin);
                }
            }
            let mut events = sim.events().to_vec();
            events.sort_by_key(|e| order(e.ball));
            for e in events {
                d.add(e.time);
                d.add_vec(e.point);
            }
        }
        assert_eq!(d.0, GOLDEN, "digest {:#018x}", d.0);
    }
}

/// Regenerate only when the physics changes on purpose (the failing test prints the new value).
/// Last change: `q^(-2/5)` of the drag law by a polynomial guess and one division-free Newton
/// step (within 4 ulp of the exact power, as before within 6 ulp), and the force terms added
/// unconditionally (a lift of +0 without spin), from 0xfe74da5b3266d38c to 0x8f9d471e239819e0;
/// then balls rolling after their last bounce instead of leaving play (0xa1fcc3ae907e0f6f);
/// then the launch angles' sin and cos by our own code (within 2 ulp of libm's)
/// (0x73b033e5cf7f1fa3); then the restitution falling with impact speed, the hard court's
/// friction 0.71, and the net cord's deflection (0x24b0b5e81bdf360d); then the default
/// configuration RK4 at 1/30 s instead of Heun at 1/120 s (the same 480 ticks: 16 s)
/// (0x6634809a369e2106); then `q^(-2/5)` by the polynomial guess alone, without the Newton
/// step (relative error below 3.4e-9 instead of 4 ulp).
const GOLDEN: u64 = 0xb8bbf16e661984d5;

spin_test! {
    /// Four flights flown together (`fly_to_ground_quad`: one SIMD step for all four on wasm)
    /// land exactly where each flown alone lands — time, point, state, net pass, gate
    /// heights, step count — on the search model and the default, with and without gates.
    fn four_flights_together_land_as_each_alone() {
        use spinshot::flight::{FlightConfig, Gate, Integrator};
        let search = FlightConfig {
            integrator: Integrator::Rk4,
            step: 0.1,
            ..FlightConfig::default()
        };
        let gates = [
            Gate { dir: DVec3::Z, level: -4.0 },
            Gate { dir: DVec3::new(0.6, 0.0, 0.8), level: 3.0 },
        ];
        let shots = shots();
        for config in [search, FlightConfig::default()] {
            let f = config.build().unwrap();
            let r = f.radius();
            for n in [0, 2] {
                for four in shots.chunks(4) {
                    let s: Vec<BallState> = four.iter().map(|l| l.state(r).unwrap()).collect();
                    let mut heights = [[None; 2]; 4];
                    let [h0, h1, h2, h3] = &mut heights;
                    let together = f.fly_to_ground_quad(
                        [&s[0], &s[1], &s[2], &s[3]],
                        &gates[..n],
                        [&mut h0[..n], &mut h1[..n], &mut h2[..n], &mut h3[..n]],
                    );
                    for k in 0..4 {
                        let mut alone_heights = [None; 2];
                        let alone = f
                            .fly_to_ground_through(&s[k], &gates[..n], &mut alone_heights[..n])
                            .unwrap()
                            .expect("lands");
                        let got = together[k].as_ref().unwrap().expect("lands");
                        assert_eq!(got, alone, "shot {k}, {n} gates");
                        assert_eq!(heights[k], alone_heights, "shot {k}, {n} gates");
                        assert!(n == 0 || heights[k][0].is_some(), "the net-side gate is crossed");
                    }
                }
            }
        }
    }
}

spin_test! {
    /// A prediction is the simulation's own future: every predicted point is, to the bit, a
    /// state the simulation reaches step by step (or, at a bounce, its contact point), and a
    /// path to the `n`-th bounce ends at that bounce (over the shots that get there).
    fn predictions_are_the_simulations_future_to_the_bounce() {
        let mut checked = 0;
        for (k, l) in shots().into_iter().enumerate() {
            let mut sim = Simulation::new(SimConfig::default()).unwrap();
            let r = sim.flight().radius();
            let id = sim.launch(l.state(r).unwrap(), LaunchOptions::default()).unwrap();
            let wanted = 1 + (k % 2) as u32;
            let (points, events) = sim.predict(id, wanted, 10.0).unwrap();
            let mut expected = vec![sim.state(id).unwrap().pos];
            let mut bounces = 0;
            'run: while sim.state(id).is_some() {
                sim.tick();
                for e in sim.events() {
                    if let EventKind::Bounce { .. } = e.kind {
                        expected.push(e.point + DVec3::Y * r);
                        bounces += 1;
                        if bounces == wanted {
                            break 'run;
                        }
                    }
                }
                match sim.state(id) {
                    Some(s) => expected.push(s.pos),
                    None => break,
                }
            }
            if bounces < wanted {
                continue;
            }
            checked += 1;
            assert_eq!(points, expected, "shot {k}");
            let predicted = events.iter().filter(|e| matches!(e.kind, EventKind::Bounce { .. })).count();
            assert_eq!(predicted as u32, wanted);
            assert!(!events.iter().any(|e| matches!(e.kind, EventKind::OutOfPlay { .. })), "shot {k}: the ball plays on");
        }
        assert!(checked >= 8, "only {checked} shots reached their bounce");
    }
}
