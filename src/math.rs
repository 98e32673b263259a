//! The one place that chooses how transcendental functions are computed.
//!
//! Every `exp`, `pow`, `sin`… in the crate goes through here, and here always calls the
//! [`libm`] crate, on every target. `std`'s versions call the platform's C library natively
//! but a Rust port on wasm, and the two may differ in the last bit; using `libm` everywhere
//! keeps native and wasm trajectories bit-identical. (`+ − × ÷ sqrt` are exactly rounded under
//! IEEE 754 on both, so they need no shim; no fused multiply-add is ever used.)

/// Square root (exactly rounded, IEEE 754).
#[inline]
pub fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

/// `x` raised to the power `y`.
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// `e^x`.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// Natural logarithm.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// Sine of `x` (radians).
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// Cosine of `x` (radians).
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// Four-quadrant arc tangent of `y / x`, in radians in `[-π, π]`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// Absolute value.
#[inline]
pub fn abs(x: f64) -> f64 {
    libm::fabs(x)
}

/// Cube root.
#[inline]
pub fn cbrt(x: f64) -> f64 {
    libm::cbrt(x)
}

/// Arc cosine of `x`, in radians in `[0, π]`.
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}
