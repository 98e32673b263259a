//! Shared test helpers. Every test is declared with `spin_test!`, which makes it a native
//! `#[test]` and, on wasm32, a `wasm_bindgen_test`, so `cargo test` and
//! `wasm-pack test --node` run the same suite.
#![allow(dead_code, unused_macros, unused_imports)]

macro_rules! spin_test {
    ($(#[$meta:meta])* fn $name:ident() $body:block) => {
        #[cfg_attr(not(target_arch = "wasm32"), test)]
        #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
        $(#[$meta])*
        fn $name() $body
    };
}

/// Parses a committed CSV file (header line, then numbers) into rows of f64.
pub fn csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("csv header")
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|c| c.trim().parse::<f64>().expect("csv number"))
                .collect()
        })
        .collect();
    (header, rows)
}

/// Index of `name` in a CSV header.
pub fn col(header: &[String], name: &str) -> usize {
    header.iter().position(|h| h == name).expect("csv column")
}

/// The launch of a reference CSV row (`ox, oy, oz, speed, elevation_deg, azimuth_deg, spin,
/// sidespin`), as `scripts/reference.py` writes it.
pub fn launch_of(header: &[String], row: &[f64]) -> spinshot::flight::Launch {
    let g = |n: &str| row[col(header, n)];
    spinshot::flight::Launch {
        origin: spinshot::DVec3::new(g("ox"), g("oy"), g("oz")),
        speed: g("speed"),
        elevation: spinshot::units::deg_to_rad(g("elevation_deg")),
        azimuth: spinshot::units::deg_to_rad(g("azimuth_deg")),
        spin: g("spin"),
        sidespin: g("sidespin"),
    }
}

/// FNV-1a, 64 bit, over the bits of a sequence of f64: the determinism digest.
#[derive(Clone, Copy)]
pub struct Digest(pub u64);

impl Digest {
    pub fn new() -> Digest {
        Digest(0xcbf2_9ce4_8422_2325)
    }
    pub fn add(&mut self, x: f64) {
        for b in x.to_bits().to_le_bytes() {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    pub fn add_vec(&mut self, v: spinshot::DVec3) {
        self.add(v.x);
        self.add(v.y);
        self.add(v.z);
    }
}

mod requests;
pub use requests::{aim_requests, Rng};
#[cfg(not(target_arch = "wasm32"))]
pub mod odds;

/// Flies `launch` in a simulation with `cfg`, `frames` frames of `dt` s at most: the first
/// bounce point and the last net-crossing clearance (NaN if none). Panics if the ball touches
/// the net or never bounces — the aim tests fly shots that must do neither.
pub fn first_bounce(
    cfg: &spinshot::sim::SimConfig,
    launch: &spinshot::flight::Launch,
    dt: f64,
    frames: usize,
) -> (spinshot::DVec3, f64) {
    use spinshot::sim::{EventKind, LaunchOptions, Simulation};
    let mut sim = Simulation::new(*cfg).unwrap();
    let id = sim
        .launch(
            launch.state(sim.flight().radius()).unwrap(),
            LaunchOptions::default(),
        )
        .unwrap();
    let mut clearance = f64::NAN;
    for _ in 0..frames {
        sim.step(dt).unwrap();
        for e in sim.events() {
            match e.kind {
                EventKind::NetCrossing { clearance: c } if e.ball == id => clearance = c,
                EventKind::NetHit | EventKind::NetCord { .. } => {
                    panic!("a returned shot touched the net: {launch:?}")
                }
                EventKind::Bounce { .. } => return (e.point, clearance),
                _ => {}
            }
        }
    }
    panic!("never bounced: {launch:?}");
}

/// Whether a net crossing `n` passes the cord (its top at `top`, m) with the aim's criterion:
/// the centre's path stays `margin` + the cord's radius + 1 mm from the cord's axis.
pub fn clears_cord(n: &spinshot::flight::NetPass, top: f64, margin: f64) -> bool {
    let c = spinshot::court::Net::CORD_RADIUS;
    let (vy, vz) = (n.velocity.y, n.velocity.z);
    (n.point.y - (top - c)) * vz.abs() / vy.hypot(vz) >= margin + c + 1e-3
}
