//! Unit conversions for the units players and commentators use. The crate itself is SI
//! throughout: metres, seconds, kilograms, radians, rad/s.

use core::f64::consts::PI;

/// Converts revolutions per minute to rad/s (1000 rpm = 104.72 rad/s).
#[inline]
pub fn rpm_to_rad_per_s(rpm: f64) -> f64 {
    rpm * (2.0 * PI / 60.0)
}

/// Converts rad/s to revolutions per minute.
#[inline]
pub fn rad_per_s_to_rpm(rad_per_s: f64) -> f64 {
    rad_per_s * (60.0 / (2.0 * PI))
}

/// Converts km/h to m/s.
#[inline]
pub fn kmh_to_m_per_s(kmh: f64) -> f64 {
    kmh / 3.6
}

/// Converts m/s to km/h.
#[inline]
pub fn m_per_s_to_kmh(m_per_s: f64) -> f64 {
    m_per_s * 3.6
}

/// Converts degrees to radians.
#[inline]
pub fn deg_to_rad(deg: f64) -> f64 {
    deg * (PI / 180.0)
}

/// Converts radians to degrees.
#[inline]
pub fn rad_to_deg(rad: f64) -> f64 {
    rad * (180.0 / PI)
}
