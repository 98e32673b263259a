#[path = "../benches/aim_native.rs"]
#[allow(dead_code)]
mod bench;
use spinshot::aim::{aim, AimRequest, Method};
use spinshot::court::Net;
use spinshot::flight::FlightConfig;
fn main() {
    let i: usize = std::env::args().nth(1).unwrap().parse().unwrap();
    let r = bench::requests()[i];
    println!("{r:?}");
    let f = aim(&FlightConfig::default(), &Net::singles(), &AimRequest { method: Method::Fast, ..r }).unwrap();
    println!("{f:?}");
}
