//! Court, net and bounce behaviour (through the public simulation API).

#[macro_use]
mod common;

use spinshot::court::{bounce, Area, Net, Region, ServiceBox, Side, Surface, HALF_LENGTH};
use spinshot::flight::{BallState, Launch};
use spinshot::model::{Ball, BallPreset};
use spinshot::sim::{Event, EventKind, LaunchOptions, OutReason, SimConfig, Simulation};
use spinshot::units::deg_to_rad;
use spinshot::DVec3;
use spinshot::Named;

fn sim_on(surface: Surface) -> Simulation {
    Simulation::new(SimConfig {
        surface,
        ..SimConfig::default()
    })
    .unwrap()
}

/// Runs the simulation until the ball leaves play (or `max_steps`), collecting events.
fn run_ball(
    sim: &mut Simulation,
    state: BallState,
    options: LaunchOptions,
    max_steps: u32,
) -> Vec<Event> {
    let id = sim.launch(state, options).unwrap();
    let mut out = Vec::new();
    for _ in 0..max_steps {
        sim.tick();
        out.extend_from_slice(sim.events());
        if sim.state(id).is_none() {
            break;
        }
    }
    out
}

fn bounces(events: &[Event]) -> Vec<(Event, DVec3, DVec3)> {
    events
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::Bounce {
                vel_in, vel_out, ..
            } => Some((*e, vel_in, vel_out)),
            _ => None,
        })
        .collect()
}

/// The ITF court pace test (CS 01/02): `ball` at 30 m/s meeting the surface at exactly 16°,
/// no spin, through the simulation's bounce; CPR = 100·(1 − μ) + 150·(0.81 − e) from the
/// incident and rebound velocities.
fn court_pace_rating(surface: Surface, ball: Ball) -> f64 {
    let a = deg_to_rad(16.0);
    let at_contact = BallState {
        pos: DVec3::new(0.0, ball.radius, 0.5),
        vel: DVec3::new(0.0, -30.0 * a.sin(), 30.0 * a.cos()),
        spin: DVec3::ZERO,
    };
    let (vi, vf) = (at_contact.vel, bounce(&surface, &ball, &at_contact).vel);
    let e = vf.y / -vi.y;
    let mu = (vi.z - vf.z) / (-vi.y * (1.0 + e));
    100.0 * (1.0 - mu) + 150.0 * (0.81 - e)
}

/// The full-size balls: the ITF types and the high-altitude ball.
const FULL_SIZE: [BallPreset; 4] = [
    BallPreset::Type1,
    BallPreset::Type2,
    BallPreset::Type3,
    BallPreset::HighAltitude,
];

spin_test! {
    /// Presets land in their ITF pace category (ITF CS 01/02) with every full-size ball:
    /// clay category 1, slow (CPR 0–29); hard category 3, medium (35–39); grass category 5,
    /// fast (45 and above). Measured with the default Type 2 ball: clay 22.6, hard 37.1,
    /// grass 51.8 (high altitude: 24.6, 38.9, 54.3).
    fn surface_presets_reproduce_their_itf_pace() {
        for preset in FULL_SIZE {
            let ball = preset.ball();
            let clay = court_pace_rating(Surface::clay(), ball);
            let hard = court_pace_rating(Surface::hard(), ball);
            let grass = court_pace_rating(Surface::grass(), ball);
            eprintln!("CPR with {}: clay {clay:.1}, hard {hard:.1}, grass {grass:.1}", preset.name());
            assert!((0.0..30.0).contains(&clay), "clay {clay} with {preset:?}");
            assert!((35.0..40.0).contains(&hard), "hard {hard} with {preset:?}");
            assert!(grass >= 45.0, "grass {grass} with {preset:?}");
        }
        let ball = Ball::default();
        let cpr = [Surface::clay(), Surface::hard(), Surface::grass()].map(|s| court_pace_rating(s, ball));
        // The figures the README quotes, to the printed precision.
        assert_eq!(cpr.map(|c| (c * 10.0).round() / 10.0), [22.6, 37.1, 51.8]);
    }
}

/// The ITF drop test of `ball`: its bottom let go from 254 cm above the default hard court,
/// no spin; the rebound height of its bottom, m.
fn drop_test(ball: Ball) -> f64 {
    let mut config = SimConfig::default();
    config.flight.physics.ball = ball;
    spinshot::sim::drop_test(config, 2.54).unwrap()
}

spin_test! {
    /// The ITF ball rule (Appendix I): dropped from 254 cm (bottom of the ball), every ball
    /// preset rebounds inside its range — Types 1–3 135–147 cm (Type 1 also 138–151),
    /// high altitude 122–135, green 120–135, orange 105–120, red 85–105.
    fn every_ball_preset_rebounds_within_its_itf_range() {
        let ranges = [
            (BallPreset::Type1, 1.38, 1.47),
            (BallPreset::Type2, 1.35, 1.47),
            (BallPreset::Type3, 1.35, 1.47),
            (BallPreset::HighAltitude, 1.22, 1.35),
            (BallPreset::Green, 1.20, 1.35),
            (BallPreset::Orange, 1.05, 1.20),
            (BallPreset::Red, 0.85, 1.05),
        ];
        assert_eq!(ranges.len(), BallPreset::VALUES.len());
        for (preset, lo, hi) in ranges {
            let h = drop_test(preset.ball());
            eprintln!("rebound of {} from 254 cm: {:.1} cm", preset.name(), h * 100.0);
            assert!((lo..=hi).contains(&h), "{preset:?} rebounds {h} m, ITF {lo}–{hi}");
        }
        assert_eq!((drop_test(Ball::default()) * 1000.0).round() / 10.0, 139.6);
    }
}

/// The velocity just after the first bounce of a ball arriving with `vel` and spin `spin`
/// (rad/s, topspin > 0, heading +z) on `surface`.
fn one_bounce(surface: Surface, vel: DVec3, spin: f64) -> DVec3 {
    let mut sim = sim_on(surface);
    let r = sim.flight().radius();
    let s = BallState {
        pos: DVec3::new(0.0, r + 1e-3, 5.0),
        vel,
        spin: DVec3::new(spin, 0.0, 0.0),
    };
    let ev = run_ball(&mut sim, s, LaunchOptions::default(), 10);
    bounces(&ev)[0].2
}

spin_test! {
    /// Same incoming velocity: topspin leaves faster and lower than backspin; heavy backspin
    /// on a steep drop shot checks up (the ball nearly stops or comes back).
    fn topspin_kicks_forward_backspin_checks_up() {
        for surface in [Surface::hard(), Surface::clay(), Surface::grass()] {
            let vin = DVec3::new(0.0, -8.0, 18.0);
            let top = one_bounce(surface, vin, 300.0);
            let back = one_bounce(surface, vin, -300.0);
            assert!(top.z > back.z, "topspin {top:?} backspin {back:?}");
            let angle = |v: DVec3| v.y.atan2(v.z);
            assert!(angle(top) < angle(back));
            let drop = one_bounce(surface, DVec3::new(0.0, -6.0, 4.0), -400.0);
            assert!(drop.z < 0.3, "drop shot kept {drop:?}");
        }
    }
}

spin_test! {
    /// Energy (translation + rotation) never rises at a bounce, over many random contacts on
    /// every preset.
    fn bounce_never_adds_energy() {
        let ball = spinshot::model::Ball::default();
        let mut rng = common::Rng(5);
        for surface in [Surface::hard(), Surface::clay(), Surface::grass(), Surface { restitution: 1.0, friction: 2.0, tangential_restitution: 1.0, rolling_resistance: 0.0 }] {
            for _ in 0..2000 {
                let s = BallState {
                    pos: DVec3::new(0.0, ball.radius, 0.0),
                    vel: DVec3::new(rng.range(-30.0, 30.0), rng.range(-30.0, -0.1), rng.range(-30.0, 30.0)),
                    spin: DVec3::new(rng.range(-800.0, 800.0), rng.range(-800.0, 800.0), rng.range(-800.0, 800.0)),
                };
                let e = |s: &BallState| 0.5 * s.vel.length_squared() + 0.5 * ball.inertia_factor * ball.radius * ball.radius * s.spin.length_squared();
                let out = spinshot::court::bounce(&surface, &ball, &s);
                assert!(e(&out) <= e(&s) * (1.0 + 1e-12), "{} -> {}", e(&s), e(&out));
            }
        }
    }
}

spin_test! {
    /// Successive bounces get lower and slower, the flight continues through all of them,
    /// and the ball leaves play after a bounded number.
    fn successive_bounces_decrease_and_end() {
        for surface in [Surface::hard(), Surface::clay(), Surface::grass()] {
            let mut sim = sim_on(surface);
            let s = BallState { pos: DVec3::new(0.0, 1.5, -10.0), vel: DVec3::new(0.0, 2.0, 4.0), spin: DVec3::ZERO };
            let ev = run_ball(&mut sim, s, LaunchOptions::default(), 20_000);
            let b = bounces(&ev);
            assert!(b.len() >= 4, "{} bounces", b.len());
            assert!(b.len() <= 12);
            for w in b.windows(2) {
                assert!(w[1].2.y < w[0].2.y, "rebound speed must fall");
                assert!(w[1].2.length() < w[0].2.length());
                assert!(w[1].0.time > w[0].0.time);
            }
            assert!(matches!(ev.last().unwrap().kind, EventKind::OutOfPlay { reason: OutReason::AtRest | OutReason::MaxBounces }));
            assert!(sim.is_empty());
        }
    }
}

/// A serve from 2.7 m at the centre of the near baseline into the far deuce box, flat, at
/// 50 m/s; returns the first bounce's call.
fn serve(elevation_deg: f64) -> (spinshot::sim::Call, DVec3) {
    let mut sim = Simulation::new(SimConfig::default()).unwrap();
    let r = sim.flight().radius();
    let target = Region::Service(Side::Far, ServiceBox::Deuce).rect();
    let aim_x = 0.5 * (target.x0 + target.x1);
    let az = (aim_x / (HALF_LENGTH + 5.0)).atan();
    let launch = Launch {
        origin: DVec3::new(0.0, 2.7, -HALF_LENGTH),
        speed: 50.0,
        elevation: deg_to_rad(elevation_deg),
        azimuth: az,
        spin: 0.0,
        sidespin: 0.0,
    };
    let opts = LaunchOptions {
        region: Some(Region::Service(Side::Far, ServiceBox::Deuce)),
    };
    let ev = run_ball(&mut sim, launch.state(r).unwrap(), opts, 1000);
    assert!(
        !ev.iter().any(|e| matches!(e.kind, EventKind::NetHit)),
        "serve at {elevation_deg}° hit the net"
    );
    match bounces(&ev)[0].0.kind {
        EventKind::Bounce { call, .. } => (call, bounces(&ev)[0].0.point),
        _ => unreachable!(),
    }
}

spin_test! {
    /// A flat 50 m/s serve from 2.7 m at the baseline centre lands in the deuce box; the
    /// same serve 5° higher is called long.
    fn serve_in_and_five_degrees_higher_long() {
        let (good, p) = serve(-6.0);
        assert!(good.is_in && good.first, "{good:?} at {p:?}");
        assert_eq!(good.area, Area::Service(Side::Far, ServiceBox::Deuce));
        let (long, q) = serve(-1.0);
        assert!(!long.is_in, "{long:?} at {q:?}");
        assert!(q.z > spinshot::court::SERVICE_LINE);
    }
}

spin_test! {
    /// Line calls: a ball touching the line is in (contact within one radius of the region).
    fn touching_the_line_is_in() {
        let r = 0.0335;
        let half = Region::SinglesHalf(Side::Far);
        assert!(half.call(4.115 + r * 0.99, 5.0, r));
        assert!(!half.call(4.115 + r * 1.01, 5.0, r));
        assert!(half.call(0.0, HALF_LENGTH + r * 0.999, r));
        assert!(!half.call(0.0, HALF_LENGTH + r + 1e-6, r));
        assert_eq!(Area::of(4.5, 3.0), Area::Alley(Side::Far));
        assert_eq!(Area::of(2.0, -3.0), Area::Service(Side::Near, ServiceBox::Ad));
        assert_eq!(Area::of(-2.0, -3.0), Area::Service(Side::Near, ServiceBox::Deuce));
        assert_eq!(Area::of(0.0, -9.0), Area::Backcourt(Side::Near));
        assert_eq!(Area::of(7.0, 13.0), Area::Outside(Side::Far));
    }
}

spin_test! {
    /// The net: 0.914 m at the centre, 1.07 m at the posts (and at the singles sticks), sagging
    /// monotonically between; nothing beyond the posts.
    fn net_height_profile() {
        for net in [Net::doubles(), Net::singles()] {
            assert_eq!(net.height_at(0.0), 0.914);
            assert!((net.height_at(6.399) - 1.07).abs() < 1e-12);
            assert_eq!(net.height_at(6.5), 0.0);
            let mut last = 0.0;
            for k in 0..=63 {
                let h = net.height_at(k as f64 * 0.1);
                assert!(h >= last && h <= 1.07 + 1e-12);
                last = h;
            }
        }
        assert!((Net::singles().height_at(5.029) - 1.07).abs() < 1e-12);
        assert!(Net::singles().height_at(4.115) > Net::doubles().height_at(4.115));
    }
}

spin_test! {
    /// A ball driven into the net never passes through: it reports a net hit and lands on the
    /// hitter's side, at any frame rate and even with a coarse step.
    fn net_hits_never_tunnel() {
        for step in [1.0 / 120.0, 1.0 / 30.0, 0.1] {
            let cfg = SimConfig { flight: spinshot::flight::FlightConfig { step, ..Default::default() }, ..SimConfig::default() };
            let mut sim = Simulation::new(cfg).unwrap();
            let r = sim.flight().radius();
            let launch = Launch { origin: DVec3::new(1.0, 0.6, -3.0), speed: 40.0, elevation: 0.0, azimuth: 0.0, spin: 0.0, sidespin: 0.0 };
            let ev = run_ball(&mut sim, launch.state(r).unwrap(), LaunchOptions::default(), 10_000);
            assert!(ev.iter().any(|e| matches!(e.kind, EventKind::NetHit)), "step {step}");
            assert!(!ev.iter().any(|e| matches!(e.kind, EventKind::NetCrossing { .. })));
            for (b, _, _) in bounces(&ev) {
                assert!(b.point.z < 0.0, "bounced on the far side at {:?}", b.point);
            }
        }
    }
}

spin_test! {
    /// Clearing the net reports a crossing with the clearance over the cord; going around
    /// the post (beyond it) is not a net hit.
    fn net_crossings_report_clearance() {
        let mut sim = Simulation::new(SimConfig::default()).unwrap();
        let r = sim.flight().radius();
        let launch = Launch { origin: DVec3::new(0.0, 1.0, -11.885), speed: 30.0, elevation: deg_to_rad(9.0), azimuth: 0.0, spin: 300.0, sidespin: 0.0 };
        let ev = run_ball(&mut sim, launch.state(r).unwrap(), LaunchOptions::default(), 2000);
        let c = ev.iter().find_map(|e| match e.kind { EventKind::NetCrossing { clearance } => Some((clearance, e.point)), _ => None }).unwrap();
        assert!((c.0 - (c.1.y - 0.914)).abs() < 1e-12 && c.0 > 0.0);
        // Outside the posts, low: passes.
        let mut sim = Simulation::new(SimConfig::default()).unwrap();
        let around = BallState { pos: DVec3::new(7.0, 0.5, -2.0), vel: DVec3::new(0.0, 1.0, 20.0), spin: DVec3::ZERO };
        let ev = run_ball(&mut sim, around, LaunchOptions::default(), 2000);
        assert!(!ev.iter().any(|e| matches!(e.kind, EventKind::NetHit)));
        assert!(ev.iter().any(|e| matches!(e.kind, EventKind::NetCrossing { .. })));
    }
}

spin_test! {
    /// Bounces keep the frame-rate independence: 30/60/144 Hz and jittery frames give the
    /// same bounce points and times, to the bit.
    fn bounces_are_frame_rate_independent() {
        let launch = Launch { origin: DVec3::new(0.3, 1.0, -11.885), speed: 32.0, elevation: deg_to_rad(8.0), azimuth: deg_to_rad(3.0), spin: 350.0, sidespin: 40.0 };
        let mut runs = Vec::new();
        for pattern in 0..4 {
            let mut sim = Simulation::new(SimConfig { surface: Surface::clay(), ..SimConfig::default() }).unwrap();
            let r = sim.flight().radius();
            sim.launch(launch.state(r).unwrap(), LaunchOptions::default()).unwrap();
            let mut rng = common::Rng(3);
            let mut pts = Vec::new();
            while !sim.is_empty() && sim.time() < 20.0 {
                let dt = match pattern { 0 => 1.0 / 30.0, 1 => 1.0 / 60.0, 2 => 1.0 / 144.0, _ => rng.range(0.001, 0.06) };
                sim.step(dt).unwrap();
                for e in sim.events() {
                    if matches!(e.kind, EventKind::Bounce { .. }) {
                        pts.push((e.time.to_bits(), e.point.x.to_bits(), e.point.z.to_bits()));
                    }
                }
            }
            runs.push(pts);
        }
        assert!(runs[0].len() >= 3);
        for r in &runs[1..] {
            assert_eq!(&runs[0], r);
        }
    }
}

/// Flies `s` on `surface` until the ball leaves play; returns its events.
fn until_gone(surface: Surface, s: BallState) -> Vec<Event> {
    let mut sim = sim_on(surface);
    run_ball(&mut sim, s, LaunchOptions::default(), 20_000)
}

spin_test! {
    /// After its last bounce a ball rolls: it decelerates at `c_rr·g` and comes to rest
    /// `v²/(2·c_rr·g)` from where it started rolling (the closed form, to 1e-9 m), with an
    /// `atRest` event at the rest point; on clay (more resistance) it stops sooner.
    fn a_ball_rolls_to_rest_at_the_closed_form_point() {
        let mut distances = Vec::new();
        for surface in [Surface::hard(), Surface::clay(), Surface::grass()] {
            let s = BallState { pos: DVec3::new(0.3, 0.04, -10.0), vel: DVec3::new(0.3, 0.0, 2.0), spin: DVec3::ZERO };
            let ev = until_gone(surface, s);
            // The bounce that started the roll is the last one.
            let (last, _, out) = *bounces(&ev).last().expect("a bounce");
            let rest = ev.last().unwrap();
            assert!(matches!(rest.kind, EventKind::OutOfPlay { reason: OutReason::AtRest }), "{:?}", rest.kind);
            let v = DVec3::new(out.x, 0.0, out.z);
            let expected = v.length_squared() / (2.0 * surface.rolling_resistance * 9.81);
            let start = DVec3::new(last.point.x, 0.0, last.point.z);
            let got = DVec3::new(rest.point.x, 0.0, rest.point.z) - start;
            assert!((got.length() - expected).abs() < 1e-9, "rolled {} m, closed form {expected} m", got.length());
            // Straight along the velocity it rolled with, and the time it took is v / (c_rr g).
            assert!(got.normalize().dot(v.normalize()) > 1.0 - 1e-12);
            let t = v.length() / (surface.rolling_resistance * 9.81);
            assert!((rest.time - last.time - t).abs() < 1e-9);
            assert!((rest.point.y - 0.0335).abs() < 1e-12);
            distances.push(expected);
        }
        assert!(distances[1] < distances[2] && distances[2] < distances[0], "{distances:?}");
    }
}

spin_test! {
    /// A ball rolling towards the net stops against it (a net hit, then at rest, its front
    /// at the net), at any internal step; it never rolls through.
    fn a_rolling_ball_stops_at_the_net() {
        for step in [1.0 / 240.0, 1.0 / 120.0, 1.0 / 30.0, 0.1] {
            let mut sim = Simulation::new(SimConfig { flight: spinshot::flight::FlightConfig { step, ..Default::default() }, ..SimConfig::default() }).unwrap();
            let s = BallState { pos: DVec3::new(0.5, 0.04, -3.0), vel: DVec3::new(0.0, 0.0, 6.0), spin: DVec3::ZERO };
            let ev = run_ball(&mut sim, s, LaunchOptions::default(), 20_000);
            let hit = ev.iter().position(|e| matches!(e.kind, EventKind::NetHit)).expect("reaches the net");
            assert!(matches!(ev[hit + 1].kind, EventKind::OutOfPlay { reason: OutReason::AtRest }));
            let z = ev[hit + 1].point.z;
            assert!((z + 0.0335).abs() < 1e-9, "step {step}: rest at z = {z}");
            assert!(ev.iter().all(|e| e.point.z <= 0.0), "step {step}: through the net");
        }
    }
}

spin_test! {
    /// The drawn ball touches the court at a bounce although the step straddles it: the blend
    /// between the two step states passes through the contact (a straight blend over a 1/30 s
    /// step would keep it centimetres up). Read in frames of 1/3000 s over the bounce's step.
    fn rendering_passes_through_the_bounce() {
        let mut sim = Simulation::new(SimConfig::default()).unwrap();
        let r = sim.flight().radius();
        let shot = Launch { origin: DVec3::new(0.0, 1.0, -11.0), speed: 25.0, elevation: 0.15, azimuth: 0.0, spin: 200.0, sidespin: 0.0 };
        let id = sim.launch(shot.state(r).unwrap(), LaunchOptions::default()).unwrap();
        let frame = 1.0 / 3000.0;
        let (mut lowest, mut ends) = (f64::INFINITY, None);
        for _ in 0..30_000 {
            let last = sim.state(id).unwrap();
            if sim.step(frame).unwrap() > 0 {
                if ends.is_some() {
                    break;
                }
                if sim.events().iter().any(|e| matches!(e.kind, EventKind::Bounce { .. })) {
                    ends = Some((last, sim.state(id).unwrap()));
                }
            }
            if ends.is_some() {
                lowest = lowest.min(sim.interpolated(id).unwrap().pos.y);
            }
        }
        let (a, b) = ends.expect("a bounce");
        // A straight blend of the two step states is lowest at an end.
        let straight = a.pos.y.min(b.pos.y);
        eprintln!("over the bounce's step: drawn down to {lowest:.4} m, a straight blend {straight:.4} m (radius {r} m)");
        assert!(straight - r > 0.01, "this shot's step does not straddle its bounce by much: {straight}");
        assert!((lowest - r).abs() < 3e-3, "drawn {lowest} m at the bounce");
    }
}
