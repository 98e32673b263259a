//! The wasm-bindgen layer: converts JS values to the core's types and forwards. No physics
//! lives here; every JS name does. Compiled only for wasm32 with the `bindings` feature.
//!
//! Conventions at the boundary: SI units (m, s, rad, rad/s, m/s); vectors as `[x, y, z]`
//! arrays; court points as `[x, z]`; every invalid input is a thrown `Error` whose message
//! names the field and the constraint.

mod convert;
mod simulation;

use crate::aim;
use convert::{from_js, to_js, AimRequestJs, AimResultJs, CompareJs, ConfigJs, LaunchJs};
use wasm_bindgen::prelude::*;

/// Aims one shot (see the README for the request and result shapes). Throws on invalid
/// input; an unreachable target is a result with `status: "unreachable"`.
#[wasm_bindgen(js_name = aim)]
pub fn aim_js(request: JsValue) -> Result<JsValue, JsError> {
    let req: AimRequestJs = from_js(request, "aim request")?;
    let (config, core) = req.into_core()?;
    let result = aim::aim(&config.flight, &config.net, &core).map_err(convert::js_error)?;
    to_js(&AimResultJs::from(&result))
}

/// Flies `launch` with Euler, midpoint, Heun and RK4 at `step` s against an RK4 reference
/// 64 times finer; returns each path (flat `[x, y, z, …]`) and its maximum deviation (m).
#[wasm_bindgen(js_name = compareIntegrators)]
pub fn compare_integrators_js(
    launch: JsValue,
    step: f64,
    config: JsValue,
) -> Result<JsValue, JsError> {
    let launch: LaunchJs = from_js(launch, "launch")?;
    let config: ConfigJs = if config.is_undefined() || config.is_null() {
        ConfigJs::default()
    } else {
        from_js(config, "config")?
    };
    let cfg = config.into_core()?;
    let start = launch.state(cfg.flight.physics.ball.radius)?;
    crate::error::between("step", step, 1e-4, 0.1).map_err(convert::js_error)?;
    let c =
        crate::flight::compare_integrators(&cfg.flight, &start, step).map_err(convert::js_error)?;
    to_js(&CompareJs::from(&c))
}

/// The crate version.
#[wasm_bindgen(js_name = version)]
pub fn version() -> alloc::string::String {
    env!("CARGO_PKG_VERSION").into()
}
