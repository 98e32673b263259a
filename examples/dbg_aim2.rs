#[path = "../tests/common/mod.rs"]
#[allow(dead_code, unused_macros)]
mod common;
use spinshot::aim::{aim, AimRequest, Method, Status};
use spinshot::sim::SimConfig;
fn main() {
    let cfg = SimConfig::default();
    for (i, r) in common::aim_requests(208, 41).iter().enumerate() {
        let f = aim(&cfg.flight, &cfg.net, &AimRequest { method: Method::Fast, ..*r }).unwrap();
        let n = aim(&cfg.flight, &cfg.net, &AimRequest { method: Method::Nested, ..*r }).unwrap();
        if (f.status != Status::Hit && n.status == Status::Hit) || (n.status == Status::Hit && n.flight_time < f.flight_time * 0.999) {
            println!("#{i} fast {:?} t={:.4} fl={} | nested {:?} t={:.4} v={:.2} a={:.2} w={:.1}", f.status, f.flight_time, f.diagnostics.flights, n.status, n.flight_time, n.shot.speed, n.shot.elevation.to_degrees(), n.shot.spin);
            println!("   {r:?}");
        }
    }
}
