#[path = "../benches/aim_native.rs"]
#[allow(dead_code)]
mod bench;
use spinshot::aim::{aim, AimRequest, Method, Status};
use spinshot::court::Net;
use spinshot::flight::FlightConfig;
fn main() {
    let flight = FlightConfig::default();
    let net = Net::singles();
    let mut per_kind = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    for (i, r) in bench::requests().iter().enumerate() {
        let f = aim(&flight, &net, &AimRequest { method: Method::Fast, ..*r }).unwrap();
        per_kind[i % 4].push(f.diagnostics.flights);
        if std::env::args().nth(1).is_some() {
            let n = aim(&flight, &net, &AimRequest { method: Method::Nested, ..*r }).unwrap();
            if f.status != Status::Hit || (n.status == Status::Hit && n.flight_time < f.flight_time * 0.999) {
                println!("#{i} kind {} fast {:?} t={:.4} fl={} | nested {:?} t={:.4}", i % 4, f.status, f.flight_time, f.diagnostics.flights, n.status, n.flight_time);
            }
        }
    }
    for (k, v) in per_kind.iter().enumerate() { println!("kind {k}: {v:?}"); }
}
