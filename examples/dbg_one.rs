#[path = "../tests/common/mod.rs"]
#[allow(dead_code, unused_macros)]
mod common;
#[path = "../benches/aim_native.rs"]
#[allow(dead_code)]
mod bench;
use spinshot::aim::{aim, AimRequest, Method};
use spinshot::court::Net;
use spinshot::flight::FlightConfig;
fn main() {
    let a = std::env::args().nth(1).unwrap();
    let r = if let Some(t) = a.strip_prefix('t') { common::aim_requests(208, 41)[t.parse::<usize>().unwrap()] } else { bench::requests()[a.parse::<usize>().unwrap()] };
    println!("{r:?}");
    let f = aim(&FlightConfig::default(), &Net::singles(), &AimRequest { method: Method::Fast, ..r }).unwrap();
    println!("{f:?}");
}
