//! Flies one shot from the centre of the near baseline (of `--court`) straight down the court and prints one
//! JSON object. With `--bounces N` it also follows the ball through N bounces and prints
//! each contact with its line call.
//!
//! cargo run --example fly -- --speed 30 --angle 7 --spin 300 --height 1
//!     [--integrator heun|euler|midpoint|rk4] [--dt 0.008333] [--surface hard|clay|grass]
//!     [--bounces N] [--wind x,y,z] [--air-density RHO]
//!     [--altitude M] [--temperature C] [--humidity PCT]
//!     [--ball type1|type2|type3|high-altitude|green|orange|red] [--court full|orange|red]
//!     [--drop H]  (the drop test: prints the rebound height of the ball's bottom, m)
//!     [--incoming SPEED,ANGLE_DEG,SPIN]  (fired at the surface: e, mu, cpr, velocities)
//! Units: m/s, degrees, rad/s, metres, seconds, kg/m³, °C, %. `landing` is `[x, y, z]`, so a
//! cross wind's drift shows in `x`; `air_density` is printed.

use spinshot::court::{CourtKind, NetKind, Surface, SurfacePreset};
use spinshot::flight::{BallState, FlightConfig, Integrator, Launch};
use spinshot::model::{Air, BallPreset};
use spinshot::sim::{EventKind, LaunchOptions, SimConfig, Simulation};
use spinshot::units::deg_to_rad;
use spinshot::{DVec3, Named};
use std::process::ExitCode;

mod cli;

fn run(args: &[String]) -> Result<String, String> {
    let speed = cli::num(args, "--speed", 30.0)?;
    let angle = cli::num(args, "--angle", 7.0)?;
    let spin = cli::num(args, "--spin", 0.0)?;
    let height = cli::num(args, "--height", 1.0)?;
    let mut flight = FlightConfig::default();
    flight.step = cli::num(args, "--dt", flight.step)?;
    if let Some(name) = cli::arg(args, "--ball") {
        flight.physics.ball = BallPreset::parse("--ball", name)
            .map_err(|e| e.to_string())?
            .ball();
    }
    let court = match cli::arg(args, "--court") {
        None => CourtKind::Full,
        Some(name) => CourtKind::parse("--court", name).map_err(|e| e.to_string())?,
    };
    if let Some(w) = cli::list(args, "--wind", 3)? {
        flight.physics.wind = DVec3::new(w[0], w[1], w[2]);
    }
    // The conditions give the density unless --air-density says it.
    let conditions = ["--altitude", "--temperature", "--humidity"]
        .iter()
        .any(|f| cli::arg(args, f).is_some());
    if conditions {
        let d = Air::default();
        let air = Air {
            altitude: cli::num(args, "--altitude", d.altitude)?,
            temperature: cli::num(args, "--temperature", d.temperature)?,
            humidity: cli::num(args, "--humidity", d.humidity)?,
            pressure: None,
        };
        flight.physics.air_density = air.density().map_err(|e| e.to_string())?;
    }
    flight.physics.air_density = cli::num(args, "--air-density", flight.physics.air_density)?;
    if let Some(name) = cli::arg(args, "--integrator") {
        flight.integrator = Integrator::parse("--integrator", name).map_err(|e| e.to_string())?;
    }
    let surface = match cli::arg(args, "--surface") {
        None => Surface::hard(),
        Some(name) => SurfacePreset::parse("--surface", name)
            .map_err(|e| e.to_string())?
            .surface(),
    };
    if let Some(h) = cli::arg(args, "--drop") {
        let h: f64 = h
            .parse()
            .map_err(|_| format!("--drop expects a height, got {h:?}"))?;
        return drop_test(flight, surface, h);
    }
    if let Some(v) = cli::list(args, "--incoming", 3)? {
        return incoming(flight, surface, v[0], v[1], v[2]);
    }
    let bounces = cli::num(args, "--bounces", 0.0)? as u32;
    let launch = Launch {
        origin: DVec3::new(0.0, height, -court.court().half_length),
        speed,
        elevation: deg_to_rad(angle),
        azimuth: 0.0,
        spin,
        sidespin: 0.0,
    };
    let fl = flight.build().map_err(|e| e.to_string())?;
    let start = launch.state(fl.radius()).map_err(|e| e.to_string())?;
    let landing = fl.fly_to_ground(&start).map_err(|e| e.to_string())?;
    let mut out = String::from("{");
    match landing {
        Some(l) => {
            let net = l.net.map(|n| n.point.y).unwrap_or(f64::NAN);
            out += &format!(
                "\"air_density\":{},\"distance\":{},\"flight_time\":{},\"net_height\":{},\"landing\":[{},{},{}]",
                flight.physics.air_density,
                cli::json(l.distance_from(launch.origin)),
                cli::json(l.time),
                cli::json(net),
                l.point.x,
                l.point.y,
                l.point.z
            );
        }
        None => {
            out += "\"distance\":null,\"flight_time\":null,\"net_height\":null,\"landing\":null"
        }
    }
    if bounces > 0 {
        let mut sim = Simulation::new(SimConfig {
            flight,
            surface,
            court: court.court(),
            net: court.net(NetKind::Singles),
            ..SimConfig::default()
        })
        .map_err(|e| e.to_string())?;
        let id = sim
            .launch(start, LaunchOptions::default())
            .map_err(|e| e.to_string())?;
        let (_, events) = sim.predict(id, bounces, 60.0).map_err(|e| e.to_string())?;
        let contacts: Vec<String> = events
            .iter()
            .filter_map(|e| match e.kind {
                EventKind::Bounce {
                    index,
                    call,
                    vel_out,
                    ..
                } => Some(format!(
                    "{{\"bounce\":{index},\"time\":{},\"point\":[{},0,{}],\"in\":{},\"area\":\"{:?}\",\"speed_after\":{}}}",
                    e.time, e.point.x, e.point.z, call.is_in, call.area, vel_out.length()
                )),
                EventKind::NetHit => Some(format!(
                    "{{\"net_hit\":true,\"time\":{},\"point\":[{},{},{}]}}",
                    e.time, e.point.x, e.point.y, e.point.z
                )),
                EventKind::NetCord { over, .. } => Some(format!(
                    "{{\"net_cord\":true,\"over\":{over},\"time\":{},\"point\":[{},{},{}]}}",
                    e.time, e.point.x, e.point.y, e.point.z
                )),
                _ => None,
            })
            .collect();
        out += &format!(",\"contacts\":[{}]", contacts.join(","));
    }
    out += "}";
    Ok(out)
}

/// The ITF drop test: the ball's bottom let go from `h` m above the court (3 m from the net),
/// no spin; the top of its first bounce (the ball's bottom, m).
fn drop_test(flight: FlightConfig, surface: Surface, h: f64) -> Result<String, String> {
    let config = SimConfig {
        flight,
        surface,
        ..SimConfig::default()
    };
    let apex = spinshot::sim::drop_test(config, h).map_err(|e| e.to_string())?;
    Ok(format!(
        "{{\"drop\":{h},\"rebound_height\":{}}}",
        cli::json(apex)
    ))
}

/// The ball fired at the surface at `speed` m/s, `angle` degrees to it, with topspin `spin`
/// rad/s, travelling towards +z (the ITF court pace test: 30 m/s at 16°): the bounce's
/// coefficients and the court pace rating.
fn incoming(
    flight: FlightConfig,
    surface: Surface,
    speed: f64,
    angle: f64,
    spin: f64,
) -> Result<String, String> {
    let ball = flight.physics.ball;
    let a = deg_to_rad(angle);
    let at_contact = BallState {
        pos: DVec3::new(0.0, ball.radius, 0.0),
        vel: DVec3::new(0.0, -speed * a.sin(), speed * a.cos()),
        spin: DVec3::new(spin, 0.0, 0.0),
    };
    let out = spinshot::court::bounce(&surface, &ball, &at_contact);
    let (vi, vf) = (at_contact.vel, out.vel);
    let e = vf.y / -vi.y;
    let mu = (vi.z - vf.z) / (-vi.y * (1.0 + e));
    let cpr = 100.0 * (1.0 - mu) + 150.0 * (0.81 - e);
    let v = |x: DVec3| format!("[{},{},{}]", x.x, x.y, x.z);
    Ok(format!(
        "{{\"e\":{},\"mu\":{},\"cpr\":{},\"velocity_in\":{},\"velocity_out\":{},\"spin_out\":{}}}",
        cli::json(e),
        cli::json(mu),
        cli::json(cpr),
        v(vi),
        v(vf),
        v(out.spin)
    ))
}

fn main() -> ExitCode {
    cli::main(run)
}
