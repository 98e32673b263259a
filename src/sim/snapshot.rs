//! Snapshots: the whole state of a [`Simulation`] as bytes, and back, bit for bit — the basis
//! for rollback netcode, replays and save games.
//!
//! Layout (little-endian): the magic `SPSN`, a format version (`u16`), a reserved `u16`, the
//! payload's length in bytes (`u32`), the payload, then an FNV-1a 64-bit checksum of
//! everything before it. The payload is a sequence of `f64`s: the configuration (32), the step count, the accumulator, the counts of keys, free keys and balls, the
//! id slab (generation and position of each key), the free keys, then 27 per ball (id,
//! previous and current state, line-call region, bounces, steps, rolling, and the last
//! step's first contact for rendering: its fraction of the step, −1 if none, and centre). Events are not part of it:
//! a restored simulation reports no events until its next step.

use super::ball::Slot;
use super::set::{BallSet, Key};
use super::{BallId, SimConfig, Simulation};
use crate::court::{Court, Net, Region, Surface};
use crate::error::{Error, Result};
use crate::flight::{BallState, FlightConfig};
use crate::names::Named;
use alloc::vec::Vec;
use glam::DVec3;

const MAGIC: [u8; 4] = *b"SPSN";
/// The snapshot format this build writes and reads.
pub const VERSION: u16 = 5;
const HEADER: usize = 12;
const CHECKSUM: usize = 8;

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn bad(reason: &'static str) -> Error {
    Error::Snapshot { reason }
}

/// Numbers of the configuration, in order.
const CONFIG: usize = 32;
/// Numbers of the flight configuration at the start of it.
const FLIGHT: usize = 14;
/// Numbers per ball: id, previous state (9), state (9), region code, bounces, steps,
/// rolling (0/1), the last step's first contact (fraction or −1, centre x, y, z).
const BALL: usize = 27;
/// Numbers after the configuration: steps, accumulator, key count, free-key count, ball
/// count.
const CLOCK: usize = 5;

fn push_state(out: &mut Vec<f64>, s: &BallState) {
    for v in [s.pos, s.vel, s.spin] {
        out.extend_from_slice(&v.to_array());
    }
}

fn state_at(r: &[f64]) -> Result<BallState> {
    let v = |i: usize| DVec3::new(r[i], r[i + 1], r[i + 2]);
    let s = BallState {
        pos: v(0),
        vel: v(3),
        spin: v(6),
    };
    if !s.is_finite() {
        return Err(bad("a ball's state is not finite"));
    }
    Ok(s)
}

/// A whole number in `[0, max]` from its exact `f64`.
/// The last step's first contact from its four numbers (a fraction of −1: none).
fn kink_at(r: &[f64]) -> Result<Option<(f64, DVec3)>> {
    if r[0] == -1.0 {
        return Ok(None);
    }
    let p = DVec3::new(r[1], r[2], r[3]);
    if !(0.0..=1.0).contains(&r[0]) || !p.is_finite() {
        return Err(bad("a contact is out of range"));
    }
    Ok(Some((r[0], p)))
}

fn whole(x: f64, max: f64) -> Result<u64> {
    if x >= 0.0 && x <= max && x == crate::math::trunc(x) {
        Ok(x as u64)
    } else {
        Err(bad("an invalid count or id"))
    }
}

fn code<T: Named>(x: f64) -> Result<T> {
    T::from_code("snapshot", x).map_err(|_| bad("an unknown code"))
}

impl Simulation {
    /// The whole state of the simulation as bytes (see the module documentation). Every
    /// number is stored as the bits of an `f64` (counts and ids are exact: below 2^53).
    pub fn snapshot(&self) -> Vec<u8> {
        let c = &self.config;
        let n = &c.net;
        let mut v: Vec<f64> = c.flight.numbers().to_vec();
        v.extend_from_slice(&[
            c.flight.max_steps as f64,
            c.surface.restitution,
            c.surface.friction,
            c.surface.tangential_restitution,
            c.surface.rolling_resistance,
            n.centre_height,
            n.post_height,
            n.post_x,
            n.singles_sticks.is_some() as u32 as f64,
            n.singles_sticks.unwrap_or(0.0),
            c.max_bounces as f64,
            c.rest_speed,
            c.max_frame,
            c.play_radius,
            c.court.half_length,
            c.court.singles_half_width,
            c.court.doubles_half_width,
            c.court.service_line,
            self.steps as f64,
            self.accumulator,
        ]);
        let (keys, free) = self.balls.parts();
        v.extend_from_slice(&[
            keys.len() as f64,
            free.len() as f64,
            self.balls.len() as f64,
        ]);
        for k in keys {
            v.extend_from_slice(&[k.generation as f64, k.pos as f64]);
        }
        v.extend(free.iter().map(|&f| f as f64));
        for b in self.balls.slots() {
            v.push(b.id.0 as f64);
            push_state(&mut v, &b.prev);
            push_state(&mut v, &b.state);
            v.extend_from_slice(&[
                b.region.code() as f64,
                b.bounces as f64,
                b.steps as f64,
                b.rolling as u32 as f64,
            ]);
            let (th, p) = b.kink.unwrap_or((-1.0, DVec3::ZERO));
            v.extend_from_slice(&[th, p.x, p.y, p.z]);
        }
        let mut out = Vec::with_capacity(HEADER + 8 * v.len() + CHECKSUM);
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&[0, 0]);
        out.extend_from_slice(&((8 * v.len()) as u32).to_le_bytes());
        for x in v {
            out.extend_from_slice(&x.to_bits().to_le_bytes());
        }
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// The simulation a [`Simulation::snapshot`] holds; stepping it gives the same states,
    /// bit for bit, as stepping the original. Truncated, corrupted, foreign or other-version
    /// bytes are an [`Error::Snapshot`].
    pub fn restore(bytes: &[u8]) -> Result<Simulation> {
        if bytes.len() < HEADER + CHECKSUM || bytes[..4] != MAGIC {
            return Err(bad("not a spinshot snapshot"));
        }
        if bytes[4..6] != VERSION.to_le_bytes() {
            return Err(bad("a snapshot of another format version"));
        }
        let mut len = [0u8; 4];
        len.copy_from_slice(&bytes[8..12]);
        let payload = u32::from_le_bytes(len) as usize;
        if bytes.len() != HEADER + payload + CHECKSUM || payload % 8 != 0 {
            return Err(bad("truncated or padded"));
        }
        let (body, sum) = bytes.split_at(HEADER + payload);
        let mut sum_bytes = [0u8; 8];
        sum_bytes.copy_from_slice(sum);
        if fnv1a(body) != u64::from_le_bytes(sum_bytes) {
            return Err(bad("checksum mismatch (corrupted)"));
        }
        let v: Vec<f64> = body[HEADER..]
            .chunks_exact(8)
            .map(|c| {
                let mut b = [0u8; 8];
                b.copy_from_slice(c);
                f64::from_bits(u64::from_le_bytes(b))
            })
            .collect();
        if v.len() < CONFIG + CLOCK {
            return Err(bad("truncated"));
        }
        let mut flight = [0.0; FLIGHT];
        flight.copy_from_slice(&v[..FLIGHT]);
        let c = &v[FLIGHT..CONFIG];
        let max_steps = whole(c[0], u32::MAX as f64)? as u32;
        let config = SimConfig {
            flight: FlightConfig::from_numbers(&flight, max_steps)
                .map_err(|_| bad("an unknown code"))?,
            surface: Surface {
                restitution: c[1],
                friction: c[2],
                tangential_restitution: c[3],
                rolling_resistance: c[4],
            },
            net: Net {
                centre_height: c[5],
                post_height: c[6],
                post_x: c[7],
                singles_sticks: (whole(c[8], 1.0)? == 1).then_some(c[9]),
            },
            max_bounces: whole(c[10], u32::MAX as f64)? as u32,
            rest_speed: c[11],
            max_frame: c[12],
            play_radius: c[13],
            court: Court {
                half_length: c[14],
                singles_half_width: c[15],
                doubles_half_width: c[16],
                service_line: c[17],
            },
        };
        let mut sim = Simulation::new(config).map_err(|_| bad("an invalid configuration"))?;
        let clock = &v[CONFIG..CONFIG + CLOCK];
        sim.steps = whole(clock[0], (1u64 << 53) as f64)?;
        sim.accumulator = clock[1];
        let held = sim.config.max_frame.max(sim.flight.step());
        if !(sim.accumulator >= 0.0 && sim.accumulator <= held) {
            return Err(bad("an invalid accumulator"));
        }
        let cap = super::MAX_BALLS as f64 * 2.0;
        let (nk, nf, n) = (
            whole(clock[2], cap)? as usize,
            whole(clock[3], cap)? as usize,
            whole(clock[4], super::MAX_BALLS as f64)? as usize,
        );
        let rest = &v[CONFIG + CLOCK..];
        if rest.len() != 2 * nk + nf + n * BALL {
            return Err(bad("the counts do not match"));
        }
        let (keys, rest) = rest.split_at(2 * nk);
        let (free, balls) = rest.split_at(nf);
        let mut key_list = Vec::with_capacity(nk);
        for k in keys.chunks_exact(2) {
            key_list.push(Key {
                generation: whole(k[0], u32::MAX as f64)? as u32,
                pos: whole(k[1], u32::MAX as f64)? as u32,
            });
        }
        let mut free_list = Vec::with_capacity(nf);
        for &f in free {
            free_list.push(whole(f, cap)? as u32);
        }
        let mut slots = Vec::with_capacity(n);
        for b in balls.chunks_exact(BALL) {
            slots.push(Slot {
                id: BallId(whole(b[0], u32::MAX as f64)? as u32),
                prev: state_at(&b[1..10])?,
                state: state_at(&b[10..19])?,
                region: code::<Region>(b[19])?,
                bounces: whole(b[20], u32::MAX as f64)? as u32,
                steps: whole(b[21], u32::MAX as f64)? as u32,
                rolling: whole(b[22], 1.0)? == 1,
                kink: kink_at(&b[23..27])?,
            });
        }
        sim.balls =
            BallSet::from_parts(slots, key_list, free_list).ok_or(bad("inconsistent ball ids"))?;
        Ok(sim)
    }

    /// Replaces this simulation's state with a snapshot's; on an error it is left unchanged.
    pub fn restore_from(&mut self, bytes: &[u8]) -> Result<()> {
        *self = Simulation::restore(bytes)?;
        Ok(())
    }
}
