//! The flight equations over "lanes": one `f64` (every target), two balls at once in a
//! wasm SIMD128 `f64x2`, or four in a pair of them whose instructions interleave (wasm32
//! built with `+simd128`). The force and integrator code is written once, generic over
//! [`Lane`], so every instantiation performs the same IEEE operations in the same order
//! (lane-wise `+ − × ÷ √` are exactly rounded, no fused multiply-add): balls stepped together
//! get exactly the bits of each stepped alone.

use core::ops::{Add, Mul, Sub};

/// A number type the flight equations run on: `f64`, or a SIMD vector of them.
pub(crate) trait Lane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self>
{
    /// Every lane `x`.
    fn splat(x: f64) -> Self;
    /// Lane-wise `self / d`.
    fn div(self, d: Self) -> Self;
    /// Lane-wise square root.
    fn sqrt(self) -> Self;
    /// Lane-wise `if self == 0 { zero } else { other }`.
    fn pick_zero(self, zero: Self, other: Self) -> Self;
    /// Lane-wise `(m, 2^(−k)·2^(−j/5))` with `x = 2^(5k+j)·m`, `m ∈ [1, 2)`, for finite
    /// `x ≥ 1` (the range reduction of [`pow_neg_two_fifths`]).
    fn split_fifth(self) -> (Self, Self);
    /// [`Forces::accel_lanes`](crate::model::Forces): inlined for one lane, one shared copy
    /// for vectors (every integrator inlining it would cost the wasm module its size budget).
    fn accel(f: &crate::model::Forces, v: V3<Self>, w: V3<Self>, surface: Self) -> V3<Self>;
}

/// `2^(−j/5)`, `j = 0..4`.
const FIFTH: [f64; 5] = [
    1.0,
    0.870_550_563_296_124_1,
    0.757_858_283_255_199,
    0.659_753_955_386_447_1,
    0.574_349_177_498_517_4,
];

fn split_fifth_f64(x: f64) -> (f64, f64) {
    let bits = x.to_bits();
    let e = (bits >> 52) as i64 - 1023;
    let m = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
    let (k, j) = (e / 5, (e % 5) as usize);
    // 2^(−k) as an exact power of two (0 ≤ k ≤ 204 for finite x ≥ 1; garbage lanes of a
    // vector, outside that range, only need not trap).
    let scale = f64::from_bits(((1023 - k).clamp(1, 2046) as u64) << 52);
    (m, FIFTH[j.min(4)] * scale)
}

impl Lane for f64 {
    #[inline(always)]
    fn splat(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn div(self, d: f64) -> f64 {
        self / d
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        crate::math::sqrt(self)
    }
    #[inline(always)]
    fn pick_zero(self, zero: f64, other: f64) -> f64 {
        if self == 0.0 {
            zero
        } else {
            other
        }
    }
    #[inline(always)]
    fn split_fifth(self) -> (f64, f64) {
        split_fifth_f64(self)
    }
    #[inline(always)]
    fn accel(f: &crate::model::Forces, v: V3<f64>, w: V3<f64>, surface: f64) -> V3<f64> {
        f.accel_lanes(v, w, surface)
    }
}

/// `q^(−2/5)` for finite `q ≥ 1` (the power in the spin-dependent drag, eq. 4), from exact
/// IEEE operations only, so the same bits on every target, and no division:
///
/// 1. `q = 2^(5k+j)·f` with `f ∈ [1, 2)`: `q^(−1/5) = 2^(−k)·2^(−j/5)·f^(−1/5)`;
/// 2. `f^(−1/5)` by a degree-9 polynomial in `f − 1.5` (a Chebyshev fit, relative error
///    below 1.7e-9 on `[1, 2]`), evaluated by Estrin's scheme (short dependency chains);
/// 3. `q^(−2/5) = y²`.
///
/// Relative error below 3.4e-9 from 1 to 1e300 (the tests below: a grid over the whole
/// reduced range and 400 000 points against libm's `pow`): in the drag coefficient, below
/// 1e-9, a millionth of what the RK4 step itself leaves (2.7 µm over a rally shot against
/// SciPy). A Newton step used to take it to 4 ulp; it was a sixth of the chain of dependent
/// operations that each force evaluation — and so a prediction, one ball's steps in turn —
/// waits on.
#[inline(always)]
pub(crate) fn pow_neg_two_fifths<L: Lane>(q: L) -> L {
    let (f, scale) = q.split_fifth();
    let c = L::splat;
    let t = f - c(1.5);
    let (t2, t4) = (t * t, t * t * (t * t));
    let pair = |a: f64, b: f64| c(a) + c(b) * t;
    let p = pair(0.922_107_912_858_623_7, -0.122_947_726_326_893_57)
        + t2 * pair(0.049_178_816_226_469_295, -0.024_042_730_827_477_394)
        + t4 * (pair(0.012_831_567_511_760_292, -0.007_189_220_124_791_854)
            + t2 * pair(0.004_055_460_972_107_335, -0.002_375_760_781_427_204_4))
        + t4 * t4 * pair(0.001_874_876_608_771_621_6, -0.001_172_400_365_285_241_6);
    let y = p * scale;
    y * y
}

/// A 3-vector of lanes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct V3<L> {
    pub x: L,
    pub y: L,
    pub z: L,
}

impl<L: Lane> V3<L> {
    #[inline(always)]
    pub fn add(self, o: V3<L>) -> V3<L> {
        V3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
    #[inline(always)]
    pub fn scale(self, k: L) -> V3<L> {
        V3 {
            x: self.x * k,
            y: self.y * k,
            z: self.z * k,
        }
    }
    #[inline(always)]
    pub fn dot(self, o: V3<L>) -> L {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    #[inline(always)]
    pub fn cross(self, o: V3<L>) -> V3<L> {
        V3 {
            x: self.y * o.z - o.y * self.z,
            y: self.z * o.x - o.z * self.x,
            z: self.x * o.y - o.x * self.y,
        }
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(crate) use simd::{F64x2, F64x4, Pair};

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    use super::Lane;
    use core::arch::wasm32::*;
    use core::ops::{Add, Mul, Sub};

    /// Two `f64` lanes of a wasm SIMD128 vector.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct F64x2(pub v128);

    impl F64x2 {
        /// `[a, b]`.
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> F64x2 {
            F64x2(f64x2(a, b))
        }
        /// Lane 0 and lane 1.
        #[inline(always)]
        pub fn lanes(self) -> (f64, f64) {
            (
                f64x2_extract_lane::<0>(self.0),
                f64x2_extract_lane::<1>(self.0),
            )
        }
    }

    impl Add for F64x2 {
        type Output = F64x2;
        #[inline(always)]
        fn add(self, o: F64x2) -> F64x2 {
            F64x2(f64x2_add(self.0, o.0))
        }
    }
    impl Sub for F64x2 {
        type Output = F64x2;
        #[inline(always)]
        fn sub(self, o: F64x2) -> F64x2 {
            F64x2(f64x2_sub(self.0, o.0))
        }
    }
    impl Mul for F64x2 {
        type Output = F64x2;
        #[inline(always)]
        fn mul(self, o: F64x2) -> F64x2 {
            F64x2(f64x2_mul(self.0, o.0))
        }
    }

    impl Lane for F64x2 {
        #[inline(always)]
        fn splat(x: f64) -> F64x2 {
            F64x2(f64x2_splat(x))
        }
        #[inline(always)]
        fn div(self, d: F64x2) -> F64x2 {
            F64x2(f64x2_div(self.0, d.0))
        }
        #[inline(always)]
        fn sqrt(self) -> F64x2 {
            F64x2(f64x2_sqrt(self.0))
        }
        #[inline(always)]
        fn pick_zero(self, zero: F64x2, other: F64x2) -> F64x2 {
            let m = f64x2_eq(self.0, f64x2_splat(0.0));
            F64x2(v128_bitselect(zero.0, other.0, m))
        }
        /// [`split_fifth_f64`] in both lanes at once. For lanes with finite `x ≥ 1` the
        /// results are the same bits (the same exact operations on the same values); other
        /// lanes get garbage, never a trap.
        #[inline(always)]
        fn split_fifth(self) -> (F64x2, F64x2) {
            const TWO52: f64 = 4_503_599_627_370_496.0;
            let bits = self.0;
            // The biased exponent, as the f64 integer e + 1023, then e.
            let biased = v128_or(u64x2_shr(bits, 52), u64x2_splat(TWO52.to_bits()));
            let e = f64x2_sub(biased, f64x2_splat(TWO52 + 1023.0));
            // e = 5k + j: e/5 is exact for multiples of 5, else at least 0.2 from an integer.
            // e·0.2 rather than e/5 (a multiplication, not a division): the f64 nearest 0.2
            // is above it, so a multiple of 5 never rounds below its quotient, and other e
            // stay at least 0.2 − 1e-13 above theirs: the same floor.
            let k = f64x2_floor(f64x2_mul(e, f64x2_splat(0.2)));
            let j = f64x2_sub(e, f64x2_mul(k, f64x2_splat(5.0)));
            // 2^(−k): the integer 1023 − k into the exponent field.
            let biased_k = f64x2_add(f64x2_sub(f64x2_splat(1023.0), k), f64x2_splat(TWO52));
            let two_k = i64x2_shl(biased_k, 52);
            let mut fifth = f64x2_splat(super::FIFTH[0]);
            for (i, f) in super::FIFTH.iter().enumerate().skip(1) {
                let m = f64x2_eq(j, f64x2_splat(i as f64));
                fifth = v128_bitselect(f64x2_splat(*f), fifth, m);
            }
            let mantissa = v128_or(
                v128_and(bits, u64x2_splat((1u64 << 52) - 1)),
                u64x2_splat(1023u64 << 52),
            );
            (F64x2(mantissa), F64x2(f64x2_mul(fifth, two_k)))
        }
        #[inline(never)]
        fn accel(
            f: &crate::model::Forces,
            v: super::V3<F64x2>,
            w: super::V3<F64x2>,
            surface: F64x2,
        ) -> super::V3<F64x2> {
            f.accel_lanes(v, w, surface)
        }
    }

    /// Two lane vectors, every operation applied to both in turn: the halves' instructions
    /// interleave, so the long dependency chains of the force law (two square roots, three
    /// divisions, the power) of one half overlap the other's. The same lane-wise operations
    /// as `L`, hence the same bits. `Pair<F64x2>` holds four balls.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct Pair<L>(pub L, pub L);

    /// Four balls in two SIMD128 vectors.
    pub(crate) type F64x4 = Pair<F64x2>;

    impl<L: Lane> Add for Pair<L> {
        type Output = Pair<L>;
        #[inline(always)]
        fn add(self, o: Pair<L>) -> Pair<L> {
            Pair(self.0 + o.0, self.1 + o.1)
        }
    }
    impl<L: Lane> Sub for Pair<L> {
        type Output = Pair<L>;
        #[inline(always)]
        fn sub(self, o: Pair<L>) -> Pair<L> {
            Pair(self.0 - o.0, self.1 - o.1)
        }
    }
    impl<L: Lane> Mul for Pair<L> {
        type Output = Pair<L>;
        #[inline(always)]
        fn mul(self, o: Pair<L>) -> Pair<L> {
            Pair(self.0 * o.0, self.1 * o.1)
        }
    }

    impl<L: Lane> Lane for Pair<L> {
        #[inline(always)]
        fn splat(x: f64) -> Pair<L> {
            Pair(L::splat(x), L::splat(x))
        }
        #[inline(always)]
        fn div(self, d: Pair<L>) -> Pair<L> {
            Pair(self.0.div(d.0), self.1.div(d.1))
        }
        #[inline(always)]
        fn sqrt(self) -> Pair<L> {
            Pair(self.0.sqrt(), self.1.sqrt())
        }
        #[inline(always)]
        fn pick_zero(self, zero: Pair<L>, other: Pair<L>) -> Pair<L> {
            Pair(
                self.0.pick_zero(zero.0, other.0),
                self.1.pick_zero(zero.1, other.1),
            )
        }
        #[inline(always)]
        fn split_fifth(self) -> (Pair<L>, Pair<L>) {
            let ((m0, s0), (m1, s1)) = (self.0.split_fifth(), self.1.split_fifth());
            (Pair(m0, m1), Pair(s0, s1))
        }
        #[inline(never)]
        fn accel(
            f: &crate::model::Forces,
            v: super::V3<Pair<L>>,
            w: super::V3<Pair<L>>,
            surface: Pair<L>,
        ) -> super::V3<Pair<L>> {
            f.accel_lanes(v, w, surface)
        }
    }
}

#[cfg(test)]
mod tests {
    /// `q^(-2/5)` exactly enough, for the reference: libm's `pow(q, -0.4)` times
    /// `q^(0.4 - 0.4f64) ≈ 1 + 2.22e-17·ln q`, which removes the error of the exponent's binary
    /// rounding (the `f64` nearest −0.4 is −0.4000000000000000222).
    fn reference(q: f64) -> f64 {
        let drift = -2.220_446_049_250_313e-17;
        libm::pow(q, -0.4) * (1.0 - drift * libm::log(q))
    }

    /// Over the whole reduced range: `q = f ∈ [1, 2)` on a grid of 2^20 points (every other
    /// `q` is one of these times an exactly rounded power, so this bounds them all). Between
    /// grid points (9.5e-7 apart) the error cannot exceed the grid's worst by more than 2e-13:
    /// it is the tail of a Chebyshev series decaying by 5.8 a term (the singularity at
    /// `f = 0`), whose slope is below 4.3e-7 (Markov's `k²` on each term).
    #[test]
    fn drag_power_error_bound_over_the_reduced_range() {
        let n = 1u32 << 20;
        let worst = (0..n)
            .map(|k| 1.0 + k as f64 / n as f64)
            .map(|q| crate::math::abs(super::pow_neg_two_fifths::<f64>(q) / reference(q) - 1.0))
            .fold(0.0f64, f64::max);
        assert!(worst < 3.4e-9 - 2e-13, "worst relative error {worst:e}");
    }

    /// The same bound from 1 to 1e300 (the model uses q ≥ 4.2), densely near the range play
    /// uses (4 to 200).
    #[test]
    fn drag_power_matches_pow() {
        // xorshift64*: a fixed, dependency-free sequence.
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut uniform = move || {
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst = 0.0f64;
        for i in 0..400_000 {
            let u = uniform();
            let q = match i % 4 {
                0 => 1.0 + u,
                1 => 4.0 + 196.0 * u,
                _ => libm::pow(10.0, 300.0 * u),
            };
            let (a, b) = (super::pow_neg_two_fifths::<f64>(q), reference(q));
            worst = worst.max(crate::math::abs((a - b) / b));
        }
        assert!(worst < 3.4e-9, "worst relative error {worst:e}");
    }
}
