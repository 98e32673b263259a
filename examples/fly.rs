//! Flies one shot from the centre of the near baseline straight down the court and prints one
//! JSON object. With `--bounces N` it also follows the ball through N bounces and prints
//! each contact with its line call.
//!
//! cargo run --example fly -- --speed 30 --angle 7 --spin 300 --height 1
//!     [--integrator heun|euler|midpoint|rk4] [--dt 0.008333] [--surface hard|clay|grass]
//!     [--bounces N]
//! Units: m/s, degrees, rad/s, metres, seconds.

use spinshot::court::{Surface, HALF_LENGTH};
use spinshot::flight::{FlightConfig, Integrator, Launch};
use spinshot::sim::{EventKind, LaunchOptions, SimConfig, Simulation};
use spinshot::units::deg_to_rad;
use spinshot::DVec3;
use std::process::ExitCode;

fn arg<'a>(args: &'a [String], name: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .map(String::as_str)
}

fn num(args: &[String], name: &str, default: f64) -> Result<f64, String> {
    match arg(args, name) {
        None => Ok(default),
        Some(s) => s
            .parse::<f64>()
            .map_err(|_| format!("{name} expects a number, got {s:?}")),
    }
}

fn json_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        "null".into()
    }
}

fn run(args: &[String]) -> Result<String, String> {
    let speed = num(args, "--speed", 30.0)?;
    let angle = num(args, "--angle", 7.0)?;
    let spin = num(args, "--spin", 0.0)?;
    let height = num(args, "--height", 1.0)?;
    let mut flight = FlightConfig::default();
    flight.step = num(args, "--dt", flight.step)?;
    if let Some(name) = arg(args, "--integrator") {
        flight.integrator =
            Integrator::from_name(name).ok_or(format!("unknown integrator {name:?}"))?;
    }
    let surface = match arg(args, "--surface") {
        None => Surface::hard(),
        Some(name) => Surface::preset(name).ok_or(format!("unknown surface {name:?}"))?,
    };
    let bounces = num(args, "--bounces", 0.0)? as u32;
    let launch = Launch {
        origin: DVec3::new(0.0, height, -HALF_LENGTH),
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
                "\"distance\":{},\"flight_time\":{},\"net_height\":{},\"landing\":[{},{},{}]",
                json_num(l.distance_from(launch.origin)),
                json_num(l.time),
                json_num(net),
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
                _ => None,
            })
            .collect();
        out += &format!(",\"contacts\":[{}]", contacts.join(","));
    }
    out += "}";
    Ok(out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(json) => {
            println!("{json}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
