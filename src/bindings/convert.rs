//! Plain-data mirrors of the core's types and their conversions: inputs are read field by
//! field with `js_sys::Reflect` (hand-written readers are a fraction of the size of serde's
//! generic deserialisers in the wasm module); outputs are serialised with serde-wasm-bindgen.

use crate::aim::{AimRequest, AimResult, Bounds, Method, Range, Reason, Status, Termination};
use crate::court::{Area, Net, Region, ServiceBox, Side, Surface};
use crate::error::{Error, Result};
use crate::flight::{BallState, Comparison, FlightConfig, Integrator, Launch};
use crate::model::{AeroModel, Ball, Physics};
use crate::sim::{Call, Event, EventKind, OutReason, SimConfig};
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use glam::DVec3;
use serde::Serialize;
use wasm_bindgen::prelude::*;

pub fn js_error(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Reads a JS value into a conversion type; `what` names it in error messages.
pub fn from_js<T: FromJs>(v: JsValue, what: &str) -> core::result::Result<T, JsError> {
    let obj = Obj::root(&v).map_err(|e| JsError::new(&alloc::format!("invalid {what}: {e}")))?;
    T::from_js(&obj).map_err(|e| JsError::new(&alloc::format!("invalid {what}: {e}")))
}

/// A conversion type read field by field from a JS object (hand-written: much smaller in
/// the wasm module than serde's generic deserialisers).
pub trait FromJs: Sized {
    fn from_js(obj: &Obj) -> core::result::Result<Self, String>;
}

/// A JS object being read, with its dotted path for messages.
pub struct Obj {
    value: JsValue,
    path: String,
}

impl Obj {
    fn root(v: &JsValue) -> core::result::Result<Obj, String> {
        if !v.is_object() {
            return Err("expected an object".into());
        }
        Ok(Obj {
            value: v.clone(),
            path: String::new(),
        })
    }

    fn name(&self, key: &str) -> String {
        alloc::format!("{}{key}", self.path)
    }

    fn get(&self, key: &str) -> Option<JsValue> {
        let v = js_sys::Reflect::get(&self.value, &JsValue::from_str(key)).ok()?;
        (!v.is_undefined() && !v.is_null()).then_some(v)
    }

    fn opt_f64(&self, key: &str) -> core::result::Result<Option<f64>, String> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => v
                .as_f64()
                .map(Some)
                .ok_or_else(|| alloc::format!("`{}` must be a number", self.name(key))),
        }
    }

    fn f64(&self, key: &str) -> core::result::Result<f64, String> {
        self.opt_f64(key)?
            .ok_or_else(|| alloc::format!("missing field `{}`", self.name(key)))
    }

    fn opt_u32(&self, key: &str) -> core::result::Result<Option<u32>, String> {
        match self.opt_f64(key)? {
            None => Ok(None),
            Some(x) if x >= 0.0 && x <= u32::MAX as f64 && x == libm::trunc(x) => {
                Ok(Some(x as u32))
            }
            Some(_) => Err(alloc::format!(
                "`{}` must be a whole number >= 0",
                self.name(key)
            )),
        }
    }

    fn opt_str(&self, key: &str) -> core::result::Result<Option<String>, String> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => v
                .as_string()
                .map(Some)
                .ok_or_else(|| alloc::format!("`{}` must be a string", self.name(key))),
        }
    }

    fn array<const N: usize>(&self, key: &str) -> core::result::Result<[f64; N], String> {
        let bad = || alloc::format!("`{}` must be an array of {N} numbers", self.name(key));
        let v = self
            .get(key)
            .ok_or_else(|| alloc::format!("missing field `{}`", self.name(key)))?;
        if !js_sys::Array::is_array(&v) {
            return Err(bad());
        }
        let a = js_sys::Array::from(&v);
        if a.length() != N as u32 {
            return Err(bad());
        }
        let mut out = [0.0; N];
        for (i, o) in out.iter_mut().enumerate() {
            *o = a.get(i as u32).as_f64().ok_or_else(bad)?;
        }
        Ok(out)
    }

    fn opt_obj(&self, key: &str) -> core::result::Result<Option<Obj>, String> {
        match self.get(key) {
            None => Ok(None),
            Some(v) if v.is_object() => Ok(Some(Obj {
                value: v,
                path: alloc::format!("{}{key}.", self.path),
            })),
            Some(_) => Err(alloc::format!("`{}` must be an object", self.name(key))),
        }
    }

    fn obj(&self, key: &str) -> core::result::Result<Obj, String> {
        self.opt_obj(key)?
            .ok_or_else(|| alloc::format!("missing field `{}`", self.name(key)))
    }
}

pub fn to_js<T: Serialize>(v: &T) -> core::result::Result<JsValue, JsError> {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}

fn v3(a: [f64; 3]) -> DVec3 {
    DVec3::new(a[0], a[1], a[2])
}

fn a3(v: DVec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// `{ radius?, mass?, inertiaFactor? }` (m, kg, fraction of m·r²).
#[derive(Default)]
pub struct BallJs {
    radius: Option<f64>,
    mass: Option<f64>,
    inertia_factor: Option<f64>,
}

/// A surface: `{ preset: "hard" | "clay" | "grass" }` or
/// `{ restitution, friction, tangentialRestitution? }`. (The JS entry point turns a bare
/// preset name into the first form.)
pub struct SurfaceJs {
    preset: Option<String>,
    restitution: Option<f64>,
    friction: Option<f64>,
    tangential_restitution: Option<f64>,
}

impl SurfaceJs {
    pub fn into_core(self) -> Result<Surface> {
        let s = match (self.preset, self.restitution, self.friction) {
            (Some(name), None, None) => Surface::preset(&name).ok_or(Error::UnknownName {
                field: "surface",
                choices: "hard, clay, grass",
            })?,
            (None, Some(restitution), Some(friction)) => Surface {
                restitution,
                friction,
                tangential_restitution: self.tangential_restitution.unwrap_or(0.0),
            },
            _ => {
                return Err(Error::UnknownName {
                    field: "surface",
                    choices:
                        "hard, clay, grass, or { restitution, friction, tangentialRestitution }",
                })
            }
        };
        s.validate()?;
        Ok(s)
    }
}

/// Simulation and aim configuration; every field optional (ITF defaults).
#[derive(Default)]
pub struct ConfigJs {
    ball: Option<BallJs>,
    air_density: Option<f64>,
    gravity: Option<f64>,
    /// `"cross"` (default) or `"stepanek"`.
    aero: Option<String>,
    /// `"euler" | "midpoint" | "heun" | "rk4"`.
    integrator: Option<String>,
    /// Internal step, s.
    step: Option<f64>,
    max_time: Option<f64>,
    surface: Option<SurfaceJs>,
    /// `"singles"` (default), `"doubles"`.
    net: Option<String>,
    max_bounces: Option<u32>,
    rest_speed: Option<f64>,
    max_frame: Option<f64>,
}

impl ConfigJs {
    pub fn into_core(self) -> Result<SimConfig> {
        let mut c = SimConfig::default();
        let mut physics = Physics::default();
        if let Some(b) = self.ball {
            let d = Ball::default();
            physics.ball = Ball {
                radius: b.radius.unwrap_or(d.radius),
                mass: b.mass.unwrap_or(d.mass),
                inertia_factor: b.inertia_factor.unwrap_or(d.inertia_factor),
            };
        }
        if let Some(x) = self.air_density {
            physics.air_density = x;
        }
        if let Some(x) = self.gravity {
            physics.gravity = x;
        }
        if let Some(a) = self.aero {
            physics.aero = match a.as_str() {
                "cross" => AeroModel::Cross,
                "stepanek" => AeroModel::Stepanek,
                _ => {
                    return Err(Error::UnknownName {
                        field: "aero",
                        choices: "cross, stepanek",
                    })
                }
            };
        }
        let mut flight = FlightConfig {
            physics,
            ..FlightConfig::default()
        };
        if let Some(i) = self.integrator {
            flight.integrator = Integrator::from_name(&i).ok_or(Error::UnknownName {
                field: "integrator",
                choices: "euler, midpoint, heun, rk4",
            })?;
        }
        if let Some(x) = self.step {
            flight.step = x;
        }
        if let Some(x) = self.max_time {
            flight.max_time = x;
        }
        c.flight = flight;
        if let Some(s) = self.surface {
            c.surface = s.into_core()?;
        }
        if let Some(n) = self.net {
            c.net = match n.as_str() {
                "singles" => Net::singles(),
                "doubles" => Net::doubles(),
                _ => {
                    return Err(Error::UnknownName {
                        field: "net",
                        choices: "singles, doubles",
                    })
                }
            };
        }
        if let Some(x) = self.max_bounces {
            c.max_bounces = x;
        }
        if let Some(x) = self.rest_speed {
            c.rest_speed = x;
        }
        if let Some(x) = self.max_frame {
            c.max_frame = x;
        }
        // Validates everything once.
        crate::sim::Simulation::new(c)?;
        Ok(c)
    }
}

/// A ball's state: `{ position, velocity, spin }`, each `[x, y, z]` (m, m/s, rad/s).
#[derive(Serialize)]
pub struct StateJs {
    pub position: [f64; 3],
    pub velocity: [f64; 3],
    pub spin: [f64; 3],
}

impl From<&BallState> for StateJs {
    fn from(s: &BallState) -> Self {
        StateJs {
            position: a3(s.pos),
            velocity: a3(s.vel),
            spin: a3(s.spin),
        }
    }
}

impl StateJs {
    pub fn into_core(self) -> BallState {
        BallState {
            pos: v3(self.position),
            vel: v3(self.velocity),
            spin: v3(self.spin),
        }
    }
}

/// A launch: `{ origin: [x,y,z], speed, elevation, azimuth?, spin?, sidespin? }`.
#[derive(Serialize)]
pub struct LaunchJs {
    origin: [f64; 3],
    speed: f64,
    elevation: f64,
    azimuth: f64,
    spin: f64,
    sidespin: f64,
}

impl LaunchJs {
    fn core(&self) -> Launch {
        Launch {
            origin: v3(self.origin),
            speed: self.speed,
            elevation: self.elevation,
            azimuth: self.azimuth,
            spin: self.spin,
            sidespin: self.sidespin,
        }
    }

    pub fn state(&self, radius: f64) -> core::result::Result<BallState, JsError> {
        self.core().state(radius).map_err(js_error)
    }
}

impl From<&Launch> for LaunchJs {
    fn from(l: &Launch) -> Self {
        LaunchJs {
            origin: a3(l.origin),
            speed: l.speed,
            elevation: l.elevation,
            azimuth: l.azimuth,
            spin: l.spin,
            sidespin: l.sidespin,
        }
    }
}

/// Region names: `"near"|"far"` halves (singles), `"near-doubles"`, `"far-doubles"`,
/// `"far-deuce"`, `"far-ad"`, `"near-deuce"`, `"near-ad"`, `"singles"`, `"doubles"`.
pub fn region(name: &str) -> Result<Region> {
    use ServiceBox::*;
    use Side::*;
    Ok(match name {
        "near" => Region::SinglesHalf(Near),
        "far" => Region::SinglesHalf(Far),
        "near-doubles" => Region::DoublesHalf(Near),
        "far-doubles" => Region::DoublesHalf(Far),
        "near-deuce" => Region::Service(Near, Deuce),
        "near-ad" => Region::Service(Near, Ad),
        "far-deuce" => Region::Service(Far, Deuce),
        "far-ad" => Region::Service(Far, Ad),
        "singles" => Region::SinglesCourt,
        "doubles" => Region::DoublesCourt,
        _ => {
            return Err(Error::UnknownName {
                field: "region",
                choices: "near, far, near-doubles, far-doubles, near-deuce, near-ad, far-deuce, far-ad, singles, doubles",
            })
        }
    })
}

fn region_name(r: Region) -> &'static str {
    use ServiceBox::*;
    use Side::*;
    match r {
        Region::SinglesHalf(Near) => "near",
        Region::SinglesHalf(Far) => "far",
        Region::DoublesHalf(Near) => "near-doubles",
        Region::DoublesHalf(Far) => "far-doubles",
        Region::Service(Near, Deuce) => "near-deuce",
        Region::Service(Near, Ad) => "near-ad",
        Region::Service(Far, Deuce) => "far-deuce",
        Region::Service(Far, Ad) => "far-ad",
        Region::SinglesCourt => "singles",
        Region::DoublesCourt => "doubles",
    }
}

fn area_name(a: Area) -> String {
    let side = |s: Side| if s == Side::Near { "near" } else { "far" };
    match a {
        Area::Service(s, ServiceBox::Deuce) => alloc::format!("{}-deuce", side(s)),
        Area::Service(s, ServiceBox::Ad) => alloc::format!("{}-ad", side(s)),
        Area::Backcourt(s) => alloc::format!("{}-backcourt", side(s)),
        Area::Alley(s) => alloc::format!("{}-alley", side(s)),
        Area::Outside(s) => alloc::format!("{}-outside", side(s)),
    }
}

/// One event as a plain object: `{ type, ball, time, point, … }`.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub struct EventJs {
    r#type: &'static str,
    ball: u32,
    time: f64,
    point: [f64; 3],
    #[serde(skip_serializing_if = "Option::is_none")]
    clearance: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    bounce: Option<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    call: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    region: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    area: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    first: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    velocity_in: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    velocity_out: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reason: Option<&'static str>,
}

impl From<&Event> for EventJs {
    fn from(e: &Event) -> Self {
        let mut out = EventJs {
            r#type: "",
            ball: e.ball.0,
            time: e.time,
            point: a3(e.point),
            clearance: None,
            bounce: None,
            call: None,
            region: None,
            area: None,
            first: None,
            velocity_in: None,
            velocity_out: None,
            reason: None,
        };
        match e.kind {
            EventKind::NetCrossing { clearance } => {
                out.r#type = "netCrossing";
                out.clearance = Some(clearance);
            }
            EventKind::NetHit => out.r#type = "netHit",
            EventKind::NetCord => out.r#type = "netCord",
            EventKind::Bounce {
                index,
                call:
                    Call {
                        region,
                        is_in,
                        area,
                        first,
                    },
                vel_in,
                vel_out,
            } => {
                out.r#type = "bounce";
                out.bounce = Some(index);
                out.call = Some(if is_in { "in" } else { "out" });
                out.region = Some(region_name(region));
                out.area = Some(area_name(area));
                out.first = Some(first);
                out.velocity_in = Some(a3(vel_in));
                out.velocity_out = Some(a3(vel_out));
            }
            EventKind::OutOfPlay { reason } => {
                out.r#type = "outOfPlay";
                out.reason = Some(match reason {
                    OutReason::AtRest => "atRest",
                    OutReason::MaxBounces => "maxBounces",
                    OutReason::LeftPlayArea => "leftPlayArea",
                    OutReason::TimeLimit => "timeLimit",
                });
            }
        }
        out
    }
}

/// `[min, max]`.
type Pair = [f64; 2];

/// `{ speed: [min,max] m/s, elevation: [min,max] rad, spin: [min,max] rad/s }`.
pub struct BoundsJs {
    speed: Pair,
    elevation: Pair,
    spin: Pair,
}

/// The aim request.
pub struct AimRequestJs {
    contact: [f64; 3],
    target: [f64; 2],
    bounds: BoundsJs,
    method: Option<String>,
    margin: Option<f64>,
    tolerance: Option<f64>,
    max_flights: Option<u32>,
    config: Option<ConfigJs>,
}

impl AimRequestJs {
    pub fn into_core(self) -> core::result::Result<(SimConfig, AimRequest), JsError> {
        let config = self
            .config
            .unwrap_or_default()
            .into_core()
            .map_err(js_error)?;
        let method = match self.method.as_deref() {
            None => Method::Fast,
            Some(m) => Method::from_name(m).ok_or_else(|| {
                js_error(Error::UnknownName {
                    field: "method",
                    choices: "fast, nested, penalty",
                })
            })?,
        };
        let r = |p: Pair| Range::new(p[0], p[1]);
        Ok((
            config,
            AimRequest {
                contact: v3(self.contact),
                target: (self.target[0], self.target[1]),
                bounds: Bounds {
                    speed: r(self.bounds.speed),
                    elevation: r(self.bounds.elevation),
                    spin: r(self.bounds.spin),
                },
                method,
                margin: self.margin,
                tolerance: self.tolerance.unwrap_or(1e-4),
                max_flights: self.max_flights,
            },
        ))
    }
}

#[derive(Serialize)]
pub struct ShotJs {
    speed: f64,
    elevation: f64,
    azimuth: f64,
    spin: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub struct DiagnosticsJs {
    method: &'static str,
    flights: u32,
    iterations: u32,
    termination: &'static str,
}

/// The aim result.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub struct AimResultJs {
    status: &'static str,
    reason: Option<&'static str>,
    shot: ShotJs,
    launch: LaunchJs,
    flight_time: f64,
    landing: [f64; 3],
    miss: f64,
    net_clearance: Option<f64>,
    diagnostics: DiagnosticsJs,
}

impl From<&AimResult> for AimResultJs {
    fn from(r: &AimResult) -> Self {
        let (status, reason) = match r.status {
            Status::Hit => ("hit", None),
            Status::Unreachable(reason) => (
                "unreachable",
                Some(match reason {
                    Reason::TooShort => "tooShort",
                    Reason::TooLong => "tooLong",
                    Reason::Net => "net",
                    Reason::NotFound => "notFound",
                }),
            ),
        };
        AimResultJs {
            status,
            reason,
            shot: ShotJs {
                speed: r.shot.speed,
                elevation: r.shot.elevation,
                azimuth: r.shot.azimuth,
                spin: r.shot.spin,
            },
            launch: LaunchJs::from(&r.launch),
            flight_time: r.flight_time,
            landing: a3(r.landing),
            miss: r.miss,
            net_clearance: r.net_clearance,
            diagnostics: DiagnosticsJs {
                method: r.diagnostics.method.name(),
                flights: r.diagnostics.flights,
                iterations: r.diagnostics.iterations,
                termination: match r.diagnostics.termination {
                    Termination::Converged => "converged",
                    Termination::Infeasible => "infeasible",
                    Termination::FlightBudget => "flightBudget",
                    Termination::IterationLimit => "iterationLimit",
                },
            },
        }
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MethodJs {
    integrator: &'static str,
    points: Vec<f64>,
    max_deviation: f64,
}

/// `{ step, reference: [x,y,z,…], methods: [{ integrator, points, maxDeviation }] }`.
#[derive(Serialize)]
pub struct CompareJs {
    step: f64,
    reference: Vec<f64>,
    methods: Vec<MethodJs>,
}

fn flat(points: &[DVec3]) -> Vec<f64> {
    points.iter().flat_map(|p| [p.x, p.y, p.z]).collect()
}

impl From<&Comparison> for CompareJs {
    fn from(c: &Comparison) -> Self {
        CompareJs {
            step: c.step,
            reference: flat(&c.reference),
            methods: c
                .methods
                .iter()
                .map(|m| MethodJs {
                    integrator: m.integrator.name(),
                    points: flat(&m.points),
                    max_deviation: m.max_deviation,
                })
                .collect(),
        }
    }
}

impl FromJs for BallJs {
    fn from_js(o: &Obj) -> core::result::Result<Self, String> {
        Ok(BallJs {
            radius: o.opt_f64("radius")?,
            mass: o.opt_f64("mass")?,
            inertia_factor: o.opt_f64("inertiaFactor")?,
        })
    }
}

impl FromJs for SurfaceJs {
    fn from_js(o: &Obj) -> core::result::Result<Self, String> {
        Ok(SurfaceJs {
            preset: o.opt_str("preset")?,
            restitution: o.opt_f64("restitution")?,
            friction: o.opt_f64("friction")?,
            tangential_restitution: o.opt_f64("tangentialRestitution")?,
        })
    }
}

impl FromJs for ConfigJs {
    fn from_js(o: &Obj) -> core::result::Result<Self, String> {
        Ok(ConfigJs {
            ball: o
                .opt_obj("ball")?
                .map(|b| BallJs::from_js(&b))
                .transpose()?,
            air_density: o.opt_f64("airDensity")?,
            gravity: o.opt_f64("gravity")?,
            aero: o.opt_str("aero")?,
            integrator: o.opt_str("integrator")?,
            step: o.opt_f64("step")?,
            max_time: o.opt_f64("maxTime")?,
            surface: o
                .opt_obj("surface")?
                .map(|b| SurfaceJs::from_js(&b))
                .transpose()?,
            net: o.opt_str("net")?,
            max_bounces: o.opt_u32("maxBounces")?,
            rest_speed: o.opt_f64("restSpeed")?,
            max_frame: o.opt_f64("maxFrame")?,
        })
    }
}

impl FromJs for StateJs {
    fn from_js(o: &Obj) -> core::result::Result<Self, String> {
        Ok(StateJs {
            position: o.array("position")?,
            velocity: o.array("velocity")?,
            spin: o.array("spin")?,
        })
    }
}

impl FromJs for LaunchJs {
    fn from_js(o: &Obj) -> core::result::Result<Self, String> {
        Ok(LaunchJs {
            origin: o.array("origin")?,
            speed: o.f64("speed")?,
            elevation: o.f64("elevation")?,
            azimuth: o.opt_f64("azimuth")?.unwrap_or(0.0),
            spin: o.opt_f64("spin")?.unwrap_or(0.0),
            sidespin: o.opt_f64("sidespin")?.unwrap_or(0.0),
        })
    }
}

impl FromJs for AimRequestJs {
    fn from_js(o: &Obj) -> core::result::Result<Self, String> {
        let b = o.obj("bounds")?;
        Ok(AimRequestJs {
            contact: o.array("contact")?,
            target: o.array("target")?,
            bounds: BoundsJs {
                speed: b.array("speed")?,
                elevation: b.array("elevation")?,
                spin: b.array("spin")?,
            },
            method: o.opt_str("method")?,
            margin: o.opt_f64("margin")?,
            tolerance: o.opt_f64("tolerance")?,
            max_flights: o.opt_u32("maxFlights")?,
            config: o
                .opt_obj("config")?
                .map(|c| ConfigJs::from_js(&c))
                .transpose()?,
        })
    }
}
