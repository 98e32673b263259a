//! The `Simulation` class.

use super::convert::{
    from_js, js_error, region, to_js, ConfigJs, EventJs, LaunchJs, StateJs, SurfaceJs,
};
use crate::sim::{self, BallId, EventKind, LaunchOptions};
use alloc::string::String;
use alloc::vec::Vec;
use wasm_bindgen::prelude::*;

/// Any number of balls over one court, stepped with `step(dt)` each animation frame.
#[wasm_bindgen]
pub struct Simulation {
    inner: sim::Simulation,
    render: Vec<f32>,
    ids: Vec<u32>,
}

impl Simulation {
    fn refresh(&mut self) {
        self.render.clear();
        self.ids.clear();
        let (render, ids) = (&mut self.render, &mut self.ids);
        self.inner.for_each_interpolated(|id, s| {
            ids.push(id.0);
            render.extend_from_slice(&[
                s.pos.x as f32,
                s.pos.y as f32,
                s.pos.z as f32,
                s.spin.x as f32,
                s.spin.y as f32,
                s.spin.z as f32,
            ]);
        });
    }

    fn options(region_name: Option<String>) -> Result<LaunchOptions, JsError> {
        Ok(LaunchOptions {
            region: match region_name {
                Some(r) => Some(region(&r).map_err(js_error)?),
                None => None,
            },
        })
    }
}

#[wasm_bindgen]
impl Simulation {
    /// A simulation with the given configuration (all fields optional).
    #[wasm_bindgen(constructor)]
    pub fn new(config: JsValue) -> Result<Simulation, JsError> {
        let config: ConfigJs = if config.is_undefined() || config.is_null() {
            ConfigJs::default()
        } else {
            from_js(config, "config")?
        };
        let inner =
            sim::Simulation::new(config.into_core().map_err(js_error)?).map_err(js_error)?;
        Ok(Simulation {
            inner,
            render: Vec::new(),
            ids: Vec::new(),
        })
    }

    /// Launches a ball from `{ position, velocity, spin }`; returns its id.
    pub fn launch(&mut self, state: JsValue, region: Option<String>) -> Result<u32, JsError> {
        let s: StateJs = from_js(state, "state")?;
        let opts = Self::options(region)?;
        let id = self.inner.launch(s.into_core(), opts).map_err(js_error)?;
        self.refresh();
        Ok(id.0)
    }

    /// Launches a ball from a shot `{ origin, speed, elevation, azimuth, spin, sidespin }`
    /// (an aim result's `launch`); returns its id.
    #[wasm_bindgen(js_name = launchShot)]
    pub fn launch_shot(&mut self, launch: JsValue, region: Option<String>) -> Result<u32, JsError> {
        let l: LaunchJs = from_js(launch, "launch")?;
        let state = l.state(self.inner.flight().radius())?;
        let opts = Self::options(region)?;
        let id = self.inner.launch(state, opts).map_err(js_error)?;
        self.refresh();
        Ok(id.0)
    }

    /// Removes a ball; `false` if there was none with this id.
    pub fn remove(&mut self, id: u32) -> bool {
        let removed = self.inner.remove(BallId(id));
        self.refresh();
        removed
    }

    /// Removes every ball.
    pub fn clear(&mut self) {
        self.inner.clear();
        self.refresh();
    }

    /// Advances by a frame of `dt` seconds; returns the number of internal steps taken.
    pub fn step(&mut self, dt: f64) -> Result<u32, JsError> {
        let r = self.inner.step(dt).map_err(js_error);
        self.refresh();
        r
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
    pub fn render_ptr(&self) -> usize {
        self.render.as_ptr() as usize
    }

    /// Floats in the render buffer: 6 per ball (position m, spin rad/s), in `ids` order.
    #[wasm_bindgen(js_name = renderLength)]
    pub fn render_length(&self) -> usize {
        self.render.len()
    }

    /// Ids of the balls in play, in render-buffer order.
    pub fn ids(&self) -> Vec<u32> {
        self.ids.clone()
    }

    /// Events of the internal steps of the last `step` call, in order.
    pub fn events(&self) -> Result<JsValue, JsError> {
        let v: Vec<EventJs> = self.inner.events().iter().map(EventJs::from).collect();
        to_js(&v)
    }

    /// The last internal state of a ball, or `null`.
    pub fn state(&self, id: u32) -> Result<JsValue, JsError> {
        match self.inner.state(BallId(id)) {
            Some(s) => to_js(&StateJs::from(&s)),
            None => Ok(JsValue::NULL),
        }
    }

    /// The interpolated (render-time) state of a ball, or `null`.
    pub fn interpolated(&self, id: u32) -> Result<JsValue, JsError> {
        match self.inner.interpolated(BallId(id)) {
            Some(s) => to_js(&StateJs::from(&s)),
            None => Ok(JsValue::NULL),
        }
    }

    /// The future path of a ball as `[x, y, z, …]` (m), until its `bounces`-th bounce (0: until
    /// it leaves play) or `horizon` s.
    pub fn predict(&self, id: u32, bounces: u32, horizon: f64) -> Result<Vec<f32>, JsError> {
        let (points, _) = self
            .inner
            .predict(BallId(id), bounces, horizon)
            .map_err(js_error)?;
        Ok(points
            .iter()
            .flat_map(|p| [p.x as f32, p.y as f32, p.z as f32])
            .collect())
    }

    /// The predicted next bounce of a ball within `horizon` s: `{ point, time, call }` or
    /// `null`.
    #[wasm_bindgen(js_name = nextBounce)]
    pub fn next_bounce(&self, id: u32, horizon: f64) -> Result<JsValue, JsError> {
        let (_, events) = self
            .inner
            .predict(BallId(id), 1, horizon)
            .map_err(js_error)?;
        match events
            .iter()
            .find(|e| matches!(e.kind, EventKind::Bounce { .. }))
        {
            Some(e) => to_js(&EventJs::from(e)),
            None => Ok(JsValue::NULL),
        }
    }

    /// Replaces the court surface: `"hard" | "clay" | "grass"` or
    /// `{ restitution, friction, tangentialRestitution? }`.
    #[wasm_bindgen(js_name = setSurface)]
    pub fn set_surface(&mut self, surface: JsValue) -> Result<(), JsError> {
        let s: SurfaceJs = from_js(surface, "surface")?;
        self.inner
            .set_surface(s.into_core().map_err(js_error)?)
            .map_err(js_error)
    }
}
