//! The `Simulation` class: a [`sim::Simulation`] with its render buffer.

use super::{records, Failure};
use crate::court::{Region, Surface, SurfacePreset};
use crate::names::Named;
use crate::sim::{self, BallId, EventKind, LaunchOptions};
use alloc::vec::Vec;
use wasm_bindgen::prelude::*;

/// Any number of balls over one court, stepped with `step(dt)` each animation frame.
#[wasm_bindgen]
pub struct Simulation {
    inner: sim::Simulation,
    render: Vec<f32>,
    ids: Vec<u32>,
    /// The render buffer is rebuilt only when read after a change (a burst of launches or
    /// removals costs one rebuild, not one each).
    dirty: bool,
    /// The last prediction's path.
    path: Vec<f32>,
    /// A prediction's points and events, kept for the next (no allocation per call).
    scratch: (Vec<glam::DVec3>, Vec<sim::Event>),
}

fn options(region: f64) -> Result<LaunchOptions, Failure> {
    Ok(LaunchOptions {
        region: if region == -1.0 {
            None
        } else {
            Some(Region::from_code("region", region)?)
        },
    })
}

impl Simulation {
    fn refresh(&mut self) {
        if !self.dirty {
            return;
        }
        self.dirty = false;
        // Sized once, then written in place (no growth checks per ball).
        let n = self.inner.len();
        self.render.resize(6 * n, 0.0);
        self.ids.resize(n, 0);
        let slots = self.render.chunks_exact_mut(6).zip(self.ids.iter_mut());
        for ((out, id_out), (id, pos, spin)) in slots.zip(self.inner.drawn()) {
            *id_out = id.0;
            out.copy_from_slice(&[
                pos.x as f32,
                pos.y as f32,
                pos.z as f32,
                spin.x as f32,
                spin.y as f32,
                spin.z as f32,
            ]);
        }
    }

    fn add(&mut self, state: crate::flight::BallState, region: f64) -> Result<u32, Failure> {
        let id = self.inner.launch(state, options(region)?)?;
        self.dirty = true;
        Ok(id.0)
    }
}

#[wasm_bindgen]
impl Simulation {
    /// A simulation configured by a `layout("config")` record.
    #[wasm_bindgen(constructor)]
    pub fn new(config: &[f64]) -> Result<Simulation, Failure> {
        let inner = sim::Simulation::new(super::config::sim_config(config)?)?;
        Ok(Simulation {
            inner,
            render: Vec::new(),
            ids: Vec::new(),
            dirty: true,
            path: Vec::new(),
            scratch: (Vec::new(), Vec::new()),
        })
    }

    /// Launches a ball at position `p` (m), velocity `v` (m/s) and spin `w` (rad/s) into
    /// region `region` (a `names("region")` code, −1: the singles half across the net);
    /// returns its id. (Nine numbers, not a record: a relaunch per landed ball is on a game's
    /// hot path, and an array argument costs an allocation in wasm memory.)
    #[allow(clippy::too_many_arguments)]
    pub fn launch(
        &mut self,
        px: f64,
        py: f64,
        pz: f64,
        vx: f64,
        vy: f64,
        vz: f64,
        wx: f64,
        wy: f64,
        wz: f64,
        region: f64,
    ) -> Result<u32, Failure> {
        let s = records::state(&[px, py, pz, vx, vy, vz, wx, wy, wz])?;
        self.add(s, region)
    }

    /// Launches a ball from a `layout("launch")` record; returns its id.
    #[wasm_bindgen(js_name = launchShot)]
    pub fn launch_shot(&mut self, launch: &[f64], region: f64) -> Result<u32, Failure> {
        let s = records::launch(launch)?.state(self.inner.flight().radius())?;
        self.add(s, region)
    }

    /// Puts ball `id` back into play at position `p`, velocity `v` and spin `w` (as
    /// `launch`), keeping its id; `false` if there is no ball with this id.
    #[allow(clippy::too_many_arguments)]
    pub fn relaunch(
        &mut self,
        id: u32,
        px: f64,
        py: f64,
        pz: f64,
        vx: f64,
        vy: f64,
        vz: f64,
        wx: f64,
        wy: f64,
        wz: f64,
        region: f64,
    ) -> Result<bool, Failure> {
        let s = records::state(&[px, py, pz, vx, vy, vz, wx, wy, wz])?;
        let done = self.inner.relaunch(BallId(id), s, options(region)?)?;
        self.dirty = true;
        Ok(done)
    }

    /// Where a player meets ball `id` (or, with a `layout("state")` record in `state`, a ball
    /// in that state now): `request` in `layout("intercept")` order; the result in
    /// `layout("interceptResult")` order.
    pub fn intercept(&self, id: u32, state: &[f64], request: &[f64]) -> Result<Vec<f64>, Failure> {
        let (player, options) = records::intercept_request(request)?;
        let r = if state.is_empty() {
            self.inner.intercept(BallId(id), &player, &options)?
        } else {
            self.inner
                .intercept_state(records::state(state)?, &player, &options)?
        };
        Ok(records::intercept_result(&r))
    }

    /// Removes a ball; `false` if there was none with this id.
    pub fn remove(&mut self, id: u32) -> bool {
        let removed = self.inner.remove(BallId(id));
        self.dirty = true;
        removed
    }

    /// Whether a ball with this id is in play.
    pub fn has(&self, id: u32) -> bool {
        self.inner.state(BallId(id)).is_some()
    }

    /// Removes every ball.
    pub fn clear(&mut self) {
        self.inner.clear();
        self.dirty = true;
    }

    /// Advances by a frame of `dt` seconds; returns the number of internal steps taken.
    pub fn step(&mut self, dt: f64) -> Result<u32, Failure> {
        let r = self.inner.step(dt);
        self.dirty = true;
        Ok(r?)
    }

    /// As `step`, taking no internal step past step number `until` (a whole number ≥ 0,
    /// checked by the TypeScript layer; beyond 2^53 means no limit).
    #[wasm_bindgen(js_name = stepUntil)]
    pub fn step_until(&mut self, dt: f64, until: f64) -> Result<u32, Failure> {
        // `as` saturates: NaN → 0, +∞ → u64::MAX.
        let r = self.inner.step_until(dt, until as u64);
        self.dirty = true;
        Ok(r?)
    }

    /// Internal steps taken since creation.
    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> f64 {
        self.inner.steps() as f64
    }

    /// Number of balls in play.
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> u32 {
        self.inner.len() as u32
    }

    /// Simulated time, s.
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Internal step, s.
    #[wasm_bindgen(getter, js_name = internalStep)]
    pub fn internal_step(&self) -> f64 {
        self.inner.flight().step()
    }

    /// Address of the render buffer in wasm memory (see `renderLength`).
    #[wasm_bindgen(js_name = renderPtr)]
    pub fn render_ptr(&mut self) -> usize {
        self.refresh();
        self.render.as_ptr() as usize
    }

    /// Floats in the render buffer: 6 per ball (position m, spin rad/s), in `ids` order.
    #[wasm_bindgen(js_name = renderLength)]
    pub fn render_length(&mut self) -> usize {
        self.refresh();
        self.render.len()
    }

    /// Copies the render buffer into `out` (as many floats as fit); returns the number of
    /// floats the whole buffer holds.
    #[wasm_bindgen(js_name = renderInto)]
    pub fn render_into(&mut self, out: &mut [f32]) -> usize {
        self.refresh();
        let n = out.len().min(self.render.len());
        out[..n].copy_from_slice(&self.render[..n]);
        self.render.len()
    }

    /// Ids of the balls in play, in render-buffer order.
    pub fn ids(&mut self) -> Vec<u32> {
        self.refresh();
        self.ids.clone()
    }

    /// Events of the internal steps of the last `step` call, in order, as `layout("event")`
    /// records end to end.
    pub fn events(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.inner.events().len() * records::EVENT_STRIDE);
        for e in self.inner.events() {
            records::push_event(&mut out, e);
        }
        out
    }

    /// The last internal state of a ball as a `layout("state")` record, or `undefined`.
    pub fn state(&self, id: u32) -> Option<Vec<f64>> {
        self.inner.state(BallId(id)).map(|s| {
            let mut out = Vec::with_capacity(9);
            records::push_state(&mut out, &s);
            out
        })
    }

    /// The interpolated (render-time) state of a ball, or `undefined`.
    pub fn interpolated(&self, id: u32) -> Option<Vec<f64>> {
        self.inner.interpolated(BallId(id)).map(|s| {
            let mut out = Vec::with_capacity(9);
            records::push_state(&mut out, &s);
            out
        })
    }

    /// Predicts the future path of a ball, until its `bounces`-th bounce (0: until it leaves
    /// play) or `horizon` s, into the path buffer (`pathPtr`): `[x, y, z, …]` (m). Returns
    /// the number of points, −1 for a ball not in play (one call, no `has` first).
    pub fn predict(&mut self, id: u32, bounces: u32, horizon: f64) -> Result<i32, Failure> {
        let (points, events) = &mut self.scratch;
        match self
            .inner
            .predict_into(BallId(id), bounces, horizon, points, events)
        {
            Err(crate::error::Error::UnknownId { .. }) => return Ok(-1),
            r => r?,
        }
        self.path.clear();
        self.path.extend(
            points
                .iter()
                .flat_map(|p| [p.x as f32, p.y as f32, p.z as f32]),
        );
        Ok(points.len() as i32)
    }

    /// Address of the path buffer in wasm memory (see `predict`).
    #[wasm_bindgen(js_name = pathPtr)]
    pub fn path_ptr(&self) -> usize {
        self.path.as_ptr() as usize
    }

    /// The predicted next bounce of a ball within `horizon` s as a `layout("event")`
    /// record, or `undefined`.
    #[wasm_bindgen(js_name = nextBounce)]
    pub fn next_bounce(&self, id: u32, horizon: f64) -> Result<Option<Vec<f64>>, Failure> {
        let (_, events) = self.inner.predict(BallId(id), 1, horizon)?;
        Ok(events
            .iter()
            .find(|e| matches!(e.kind, EventKind::Bounce { .. }))
            .map(|e| {
                let mut out = Vec::new();
                records::push_event(&mut out, e);
                out
            }))
    }

    /// Replaces the wind, m/s.
    #[wasm_bindgen(js_name = setWind)]
    pub fn set_wind(&mut self, x: f64, y: f64, z: f64) -> Result<(), Failure> {
        Ok(self.inner.set_wind(glam::DVec3::new(x, y, z))?)
    }

    /// The whole state as bytes (versioned, with a checksum).
    pub fn snapshot(&self) -> Vec<u8> {
        self.inner.snapshot()
    }

    /// A simulation restored from `snapshot()` bytes.
    #[wasm_bindgen(js_name = fromSnapshot)]
    pub fn from_snapshot(bytes: &[u8]) -> Result<Simulation, Failure> {
        Ok(Simulation {
            inner: sim::Simulation::restore(bytes)?,
            render: Vec::new(),
            ids: Vec::new(),
            dirty: true,
            path: Vec::new(),
            scratch: (Vec::new(), Vec::new()),
        })
    }

    /// Replaces this simulation's state with a snapshot's; unchanged on an error.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), Failure> {
        self.inner.restore_from(bytes)?;
        self.dirty = true;
        Ok(())
    }

    /// Replaces the court surface: a preset code, or −1 and the custom constants.
    #[wasm_bindgen(js_name = setSurface)]
    pub fn set_surface(
        &mut self,
        preset: f64,
        restitution: f64,
        friction: f64,
        tangential_restitution: f64,
        rolling_resistance: f64,
    ) -> Result<(), Failure> {
        let s = if preset == -1.0 {
            Surface {
                restitution,
                friction,
                tangential_restitution,
                rolling_resistance,
            }
        } else {
            SurfacePreset::from_code("surface", preset)?.surface()
        };
        Ok(self.inner.set_surface(s)?)
    }
}
