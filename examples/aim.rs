//! Aims one shot and prints one JSON object.
//!
//! cargo run --example aim -- --from 0,1,-11.885 --to 1.5,8 --speed 10,45 --angle -10,35
//!     --spin -300,500 --method fast
//! `--from` is the contact point x,y,z (m); `--to` the target x,z on the court (m); speed in
//! m/s, angle (elevation) in degrees, spin in rad/s (topspin > 0); method fast|nested|penalty.

use spinshot::aim::{aim, AimRequest, Bounds, Method, Range, Status};
use spinshot::court::Net;
use spinshot::flight::FlightConfig;
use spinshot::units::{deg_to_rad, rad_to_deg};
use spinshot::DVec3;
use std::process::ExitCode;

fn list(args: &[String], name: &str, n: usize) -> Result<Option<Vec<f64>>, String> {
    let Some(i) = args.iter().position(|a| a == name) else {
        return Ok(None);
    };
    let s = args.get(i + 1).ok_or(format!("{name} needs a value"))?;
    let v: Result<Vec<f64>, _> = s.split(',').map(|x| x.trim().parse::<f64>()).collect();
    match v {
        Ok(v) if v.len() == n => Ok(Some(v)),
        _ => Err(format!(
            "{name} expects {n} comma-separated numbers, got {s:?}"
        )),
    }
}

fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        "null".into()
    }
}

fn run(args: &[String]) -> Result<String, String> {
    let mut req = AimRequest::default();
    if let Some(v) = list(args, "--from", 3)? {
        req.contact = DVec3::new(v[0], v[1], v[2]);
    }
    if let Some(v) = list(args, "--to", 2)? {
        req.target = (v[0], v[1]);
    }
    let mut b = Bounds::default();
    if let Some(v) = list(args, "--speed", 2)? {
        b.speed = Range::new(v[0], v[1]);
    }
    if let Some(v) = list(args, "--angle", 2)? {
        b.elevation = Range::new(deg_to_rad(v[0]), deg_to_rad(v[1]));
    }
    if let Some(v) = list(args, "--spin", 2)? {
        b.spin = Range::new(v[0], v[1]);
    }
    req.bounds = b;
    if let Some(i) = args.iter().position(|a| a == "--method") {
        let name = args.get(i + 1).map(String::as_str).unwrap_or("");
        req.method = Method::from_name(name).ok_or(format!("unknown method {name:?}"))?;
    }
    let r = aim(&FlightConfig::default(), &Net::singles(), &req).map_err(|e| e.to_string())?;
    let status = match r.status {
        Status::Hit => "hit".to_string(),
        Status::Unreachable(reason) => format!("unreachable: {reason:?}"),
    };
    Ok(format!(
        "{{\"status\":\"{status}\",\"shot\":{{\"speed\":{},\"angle\":{},\"azimuth\":{},\"spin\":{}}},\"flight_time\":{},\"landing\":[{},{},{}],\"miss\":{},\"net_clearance\":{},\"evaluations\":{},\"iterations\":{},\"method\":\"{}\",\"termination\":\"{:?}\"}}",
        num(r.shot.speed),
        num(rad_to_deg(r.shot.elevation)),
        num(rad_to_deg(r.shot.azimuth)),
        num(r.shot.spin),
        num(r.flight_time),
        num(r.landing.x),
        num(r.landing.y),
        num(r.landing.z),
        num(r.miss),
        r.net_clearance.map_or("null".into(), num),
        r.diagnostics.flights,
        r.diagnostics.iterations,
        r.diagnostics.method.name(),
        r.diagnostics.termination,
    ))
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
