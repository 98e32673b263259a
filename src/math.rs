//! The one place that chooses how transcendental functions are computed.
//!
//! Every `exp`, `pow`, `sin`… in the crate goes through here, and here always calls the
//! [`libm`] crate, on every target. `std`'s versions call the platform's C library natively
//! but a Rust port on wasm, and the two may differ in the last bit; using `libm` everywhere
//! keeps native and wasm trajectories bit-identical. (`+ − × ÷ sqrt` are exactly rounded under
//! IEEE 754 on both, so they need no shim; no fused multiply-add is ever used.)

/// Square root (exactly rounded, IEEE 754, so the same bits everywhere).
///
/// With `std` this is `f64::sqrt`, the hardware instruction (`f64.sqrt` on wasm32);
/// `libm`'s portable version, used without `std`, is a software square root on wasm32
/// (its intrinsic needs a nightly feature), several times slower. Both are exactly rounded.
#[inline]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// Length of a vector, `√(x² + y² + z²)` through [`sqrt`] (glam's `length` would call
/// `libm::sqrt`, slow on wasm32).
#[inline]
pub fn length(v: glam::DVec3) -> f64 {
    sqrt(v.length_squared())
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

/// Absolute value (clears the sign bit).
#[inline]
pub fn abs(x: f64) -> f64 {
    f64::from_bits(x.to_bits() & !(1u64 << 63))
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

/// `q^(−2/5)` for `q ≥ 1` (the power in the spin-dependent drag, eq. 4), from IEEE
/// arithmetic only: the fifth root of `q` by Newton's method from a bit-level first guess,
/// then `1/t²`. Within 6 ulp of `pow(q, −0.4)` (tested) and, being exact operations only, the
/// same bits on every target; about three times faster than `pow` on wasm32.
#[inline]
pub fn pow_neg_two_fifths(q: f64) -> f64 {
    // Fifth root guess: divide the biased exponent (with the mantissa bits) by five.
    const BIAS: u64 = 1023 << 52;
    let bits = q.to_bits();
    let mut t = f64::from_bits(BIAS + (bits - BIAS) / 5);
    // Newton for t⁵ = q; the guess is within 13 %, so five steps reach full precision.
    for _ in 0..5 {
        let t2 = t * t;
        t = 0.8 * t + 0.2 * q / (t2 * t2);
    }
    1.0 / (t * t)
}
