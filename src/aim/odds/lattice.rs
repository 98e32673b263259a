//! The lattice rule of the odds: how many of the points of a rank-1 lattice over the five
//! launch errors a shot's quadratic outcome model sends into the region, clearing the cord.
//!
//! The judging runs in `f32`, four half-points to a wasm SIMD128 `f32x4` (one at a time
//! elsewhere, the same IEEE operations in the same order: the same count everywhere). Its
//! rounding (a few micrometres on a landing ten metres away) is far below anything the model
//! resolves; half the width of `f64` is twice the points per instruction.

use core::ops::{Add, Mul, Sub};

/// Points of the rank-1 lattice over the launch errors (a prime): as accurate against Monte
/// Carlo as 1 021 points, a quarter of the work fewer. Measured (`examples/odds_study.rs`,
/// 40 000 shots per request, seeds 7, 99, 5 then 11, 23, 42: 235 and 236 requests): mean
/// difference 0.30 and 0.32 points, worst 1.43 and 1.65, against 0.30 and 0.36, 1.75 and 1.85
/// at 1 021 points; on the first set 607 points gave 0.32 and 1.69, 509 gave 0.35 and 2.05,
/// 701 gave 0.37 and 2.03 (a lattice's quality here varies with its generator as much as with
/// its size).
const LATTICE: usize = 769;
/// Samples of the lattice rule per `p_in`: the lattice's points but its origin, which come in
/// antipodal pairs (the point of `s` and of `LATTICE − s`: errors `ε` and `−ε`).
pub const SAMPLES: usize = LATTICE - 1;
/// Generator of the Korobov lattice `(1, g, g², g³, g⁴) mod LATTICE`: the `g` with the least
/// `P₂` figure of merit for five dimensions at this size (searched over all `g`; 1.03, where
/// 1 021 points' best, 119, has 0.73).
const KOROBOV: usize = 135;
/// Half-points (the points `s = 1 … SAMPLES / 2`; their antipodes are the other half).
const HALF: usize = SAMPLES / 2;
/// Entries of the features table: four half-points each (the last one padded where `HALF`
/// is not a multiple of four).
const ENTRIES: usize = HALF.div_ceil(4);

/// What judges a sample: the aimed shot's landing and clearance, the azimuth deviation, the
/// region, in `f32`.
pub(super) struct Sample {
    /// The landing `x`, `z` from the contact point, and the clearance.
    y0: [f32; 3],
    turn: f32,
    /// The region from the contact point.
    rect: [f32; 4],
    r2: f32,
}

impl Sample {
    /// From the aimed shot's landing `x`, `z` and clearance `y0` (m), the azimuth's deviation
    /// `turn` (rad), the contact point `origin` (`x`, `z`, m), the region `rect` (`x0, x1, z0,
    /// z1`, m) and the ball's `radius` (m).
    pub(super) fn new(
        y0: [f64; 3],
        turn: f64,
        origin: [f64; 2],
        rect: [f64; 4],
        radius: f64,
    ) -> Sample {
        // Both from the contact point: the azimuth turns the landing about it.
        let [ox, oz] = origin;
        Sample {
            y0: [y0[0] - ox, y0[1] - oz, y0[2]].map(|v| v as f32),
            turn: turn as f32,
            rect: [rect[0] - ox, rect[1] - ox, rect[2] - oz, rect[3] - oz].map(|v| v as f32),
            r2: (radius * radius) as f32,
        }
    }

    /// The lanes (a bit each) of the samples at the half-points with features `f` (one per
    /// lane; see [`features`]) and, in the high nibble, at their antipodes that clear the
    /// cord and land in the region. The antipode's errors are `−ε`: its odd (linear) terms
    /// change sign, its even ones (squares, products) do not, so both come from one set of
    /// dot products.
    #[inline(always)]
    fn good<L: Judge>(&self, rows: &[[L; 13]; 3], f: &[L; 13]) -> u32 {
        let parts = rows.map(|c| parts(&c, f));
        let c = L::splat;
        // The azimuth's turn, and its antipode's (sin is odd, cos even: exactly).
        let turn = (self.turn > 0.0).then(|| small_sin_cos(c(self.turn) * f[2]));
        let flip = turn.map(|(sin, cos)| (sin * c(-1.0), cos));
        self.judge(parts.map(|(odd, even)| even + odd), turn)
            | self.judge(parts.map(|(odd, even)| even - odd), flip) << 4
    }

    /// The lanes of the samples whose rows have the values `v` (landing `x`, `z`, clearance;
    /// less the aimed shot's) and whose azimuth error turns the shot by `turn` (its sine and
    /// cosine) that clear the cord and land in the region.
    #[inline(always)]
    fn judge<L: Judge>(&self, v: [L; 3], turn: Option<(L, L)>) -> u32 {
        let c = L::splat;
        let (mut x, mut z) = (c(self.y0[0]) + v[0], c(self.y0[1]) + v[1]);
        // The azimuth turns the whole shot about the vertical through the contact (exactly so
        // in still air): the landing's other deviations turn with it, which couples the
        // azimuth with every error that changes the length (a longer shot turned further
        // aside lands wider). Its row terms are the clearance's only.
        if let Some((sin, cos)) = turn {
            (x, z) = (x * cos + z * sin, z * cos - x * sin);
        }
        // In when within the ball's radius of the rectangle (as a line call).
        let r = self.rect;
        let (ox, oz) = (x.outside(r[0], r[1]), z.outside(r[2], r[3]));
        L::good(c(self.y0[2]) + v[2], ox * ox + oz * oz, self.r2)
    }
}

/// How many of the lattice's [`SAMPLES`] points the model with coefficients `rows` (landing
/// `x`, `z` and clearance, m, in the features of [`features`]) judges good for `sample`.
pub(super) fn count(rows: &[[f64; 13]; 3], sample: &Sample) -> usize {
    let rows = rows.map(|c| c.map(|v| v as f32));
    let table = features();
    let mut good = 0;
    // The last entry's padding lanes are not counted.
    let valid = |e: usize| {
        if 4 * (e + 1) <= HALF {
            0xff
        } else {
            0x11 * ((1u32 << (HALF % 4)) - 1)
        }
    };
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        let rows = rows.map(|c| c.map(F32x4::splat));
        for (e, entry) in table.iter().enumerate() {
            let f: [F32x4; 13] = core::array::from_fn(|k| F32x4::load(&entry[k]));
            good += (sample.good(&rows, &f) & valid(e)).count_ones() as usize;
        }
    }
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    for (e, entry) in table.iter().enumerate() {
        for lane in 0..4 {
            let bit = 1 << lane;
            if valid(e) & bit != 0 {
                let f = entry.map(|f| f[lane]);
                good += (sample.good(&rows, &f) & 0x11).count_ones() as usize;
            }
        }
    }
    good
}

/// The operations the lattice needs, lane-wise: selects, not branches (a branch on where a
/// spread shot lands is a coin toss for the predictor) and no calls.
trait Judge: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> {
    /// Every lane `x`.
    fn splat(x: f32) -> Self;
    /// How far `self` lies outside `[lo, hi]` (0 inside).
    fn outside(self, lo: f32, hi: f32) -> Self;
    /// A bit per lane (the low four) whose `clearance` is not negative and whose `d2 <= r2`.
    fn good(clearance: Self, d2: Self, r2: f32) -> u32;
}

impl Judge for f32 {
    #[inline(always)]
    fn splat(x: f32) -> f32 {
        x
    }
    #[inline(always)]
    fn outside(self, lo: f32, hi: f32) -> f32 {
        let (below, above) = (lo - self, self - hi);
        let m = if below > above { below } else { above };
        if m > 0.0 {
            m
        } else {
            0.0
        }
    }
    #[inline(always)]
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // the vector lanes' `not(lt)`, exactly
    fn good(clearance: f32, d2: f32, r2: f32) -> u32 {
        (!(clearance < 0.0) & (d2 <= r2)) as u32
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use simd::F32x4;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    use super::Judge;
    use core::arch::wasm32::*;
    use core::ops::{Add, Mul, Sub};

    /// Four `f32` lanes.
    #[derive(Clone, Copy)]
    pub(super) struct F32x4(v128);

    impl F32x4 {
        /// The four lanes of `a`, in one load.
        #[inline(always)]
        pub(super) fn load(a: &[f32; 4]) -> F32x4 {
            // SAFETY: `a` is 16 readable bytes; wasm's `v128.load` takes any alignment.
            F32x4(unsafe { v128_load(a.as_ptr() as *const v128) })
        }
        #[inline(always)]
        pub(super) fn splat(x: f32) -> F32x4 {
            F32x4(f32x4_splat(x))
        }
    }

    impl Add for F32x4 {
        type Output = F32x4;
        #[inline(always)]
        fn add(self, o: F32x4) -> F32x4 {
            F32x4(f32x4_add(self.0, o.0))
        }
    }
    impl Sub for F32x4 {
        type Output = F32x4;
        #[inline(always)]
        fn sub(self, o: F32x4) -> F32x4 {
            F32x4(f32x4_sub(self.0, o.0))
        }
    }
    impl Mul for F32x4 {
        type Output = F32x4;
        #[inline(always)]
        fn mul(self, o: F32x4) -> F32x4 {
            F32x4(f32x4_mul(self.0, o.0))
        }
    }

    impl Judge for F32x4 {
        #[inline(always)]
        fn splat(x: f32) -> F32x4 {
            F32x4::splat(x)
        }
        #[inline(always)]
        fn outside(self, lo: f32, hi: f32) -> F32x4 {
            let (below, above) = (F32x4::splat(lo) - self, self - F32x4::splat(hi));
            // `pmax(a, b)` is `a < b ? b : a`, the scalar code's selects exactly (NaN
            // included), in one instruction each.
            let m = f32x4_pmax(above.0, below.0);
            F32x4(f32x4_pmax(f32x4_splat(0.0), m))
        }
        #[inline(always)]
        fn good(clearance: F32x4, d2: F32x4, r2: f32) -> u32 {
            let under = f32x4_lt(clearance.0, f32x4_splat(0.0));
            let near = f32x4_le(d2.0, f32x4_splat(r2));
            i32x4_bitmask(v128_andnot(near, under)) as u32
        }
    }
}

/// One row's value at a half-point with features `f`, in its odd part (the linear terms) and
/// its even part (half-curvatures and interactions): each a dot product of the row's
/// coefficients with the features, summed as a tree (independent partial sums instead of one
/// long chain).
#[inline(always)]
fn parts<L: Judge>(c: &[L; 13], f: &[L; 13]) -> (L, L) {
    let odd = (c[0] * f[0] + c[1] * f[1]) + (c[2] * f[2] + c[3] * f[3]) + c[4] * f[4];
    let even = (c[5] * f[5] + c[6] * f[6])
        + (c[7] * f[7] + c[8] * f[8])
        + ((c[9] * f[9] + c[10] * f[10]) + (c[11] * f[11] + c[12] * f[12]));
    (odd, even)
}

/// The thirteen features of every half-point of the lattice — the points `s = 1 … 384`, whose
/// antipodes `LATTICE − s` are the other half — its standardised errors `ε₀ … ε₄` (normal
/// quantiles at the point's coordinates `(s·gᵏ mod LATTICE)/LATTICE`, never 0 or 1: the
/// lattice is prime and the origin left out), their squares and the products
/// `ε₀ε₁, ε₀ε₃, ε₁ε₃`, in `f32` — four half-points to an entry, as a SIMD128 vector loads
/// them: entry `p` holds half-points `4p + 1 … 4p + 4` lane by lane (with another lattice
/// size the last entry's last lanes would be padding, zero, never counted).
type Features = [[[f32; 4]; 13]; ENTRIES];

/// The lattice's [`Features`]: they depend on the lattice alone, so they are computed once
/// per process (half a `p_in`'s lattice work otherwise) and kept; a call that finds another
/// one filling the cache computes its own.
fn features() -> Table {
    use core::sync::atomic::Ordering::{Acquire, Release};
    if CACHE.state.load(Acquire) == READY {
        // SAFETY: READY is stored (Release) only after the table was written, and it is never
        // written again.
        return Table::Shared(unsafe { &*CACHE.table.get() });
    }
    // q[i] = Φ⁻¹(i / LATTICE), antisymmetric exactly (q[LATTICE − i] = −q[i]).
    let mut q = [0.0; LATTICE];
    for i in 1..=LATTICE / 2 {
        q[i] = super::inverse_normal(i as f64 / LATTICE as f64);
        q[LATTICE - i] = -q[i];
    }
    let mut gen = [1usize; 5];
    for k in 1..5 {
        gen[k] = gen[k - 1] * KOROBOV % LATTICE;
    }
    let mut table = alloc::boxed::Box::new([[[0.0; 4]; 13]; ENTRIES]);
    for h in 0..HALF {
        let e: [f64; 5] = core::array::from_fn(|k| q[(h + 1) * gen[k] % LATTICE]);
        let f = [
            e[0],
            e[1],
            e[2],
            e[3],
            e[4],
            e[0] * e[0],
            e[1] * e[1],
            e[2] * e[2],
            e[3] * e[3],
            e[4] * e[4],
            e[0] * e[1],
            e[0] * e[3],
            e[1] * e[3],
        ];
        for (k, x) in f.into_iter().enumerate() {
            table[h / 4][k][h % 4] = x as f32;
        }
    }
    if CACHE
        .state
        .compare_exchange(EMPTY, FILLING, Acquire, Acquire)
        .is_ok()
    {
        // SAFETY: only the one caller that moved the state from EMPTY to FILLING writes, and
        // no reader looks before READY.
        unsafe { (*CACHE.table.get()).copy_from_slice(&table[..]) };
        CACHE.state.store(READY, Release);
    }
    Table::Own(table)
}

/// A features table: the process's, or a call's own.
enum Table {
    Shared(&'static Features),
    Own(alloc::boxed::Box<Features>),
}

impl core::ops::Deref for Table {
    type Target = Features;
    fn deref(&self) -> &Features {
        match self {
            Table::Shared(t) => t,
            Table::Own(t) => t,
        }
    }
}

const EMPTY: u8 = 0;
const FILLING: u8 = 1;
const READY: u8 = 2;

/// The process's features table, written once.
struct Cache {
    state: core::sync::atomic::AtomicU8,
    table: core::cell::UnsafeCell<Features>,
}

// SAFETY: the table is written once, before `state` becomes READY (Release), and only read
// after READY is seen (Acquire).
unsafe impl Sync for Cache {}

static CACHE: Cache = Cache {
    state: core::sync::atomic::AtomicU8::new(EMPTY),
    table: core::cell::UnsafeCell::new([[[0.0; 4]; 13]; ENTRIES]),
};

/// `(sin x, cos x)` by their Taylor series to x⁹ and x⁸ (within 1e-6 for |x| ≤ 1: the turns of an
/// azimuth error, whose deviation is at most 0.5 rad).
fn small_sin_cos<L: Judge>(x: L) -> (L, L) {
    let c = L::splat;
    let x2 = x * x;
    let sin = x
        * (c(1.0)
            - x2 * c(1.0 / 6.0)
                * (c(1.0)
                    - x2 * c(1.0 / 20.0)
                        * (c(1.0) - x2 * c(1.0 / 42.0) * (c(1.0) - x2 * c(1.0 / 72.0)))));
    let cos = c(1.0)
        - x2 * c(0.5)
            * (c(1.0)
                - x2 * c(1.0 / 12.0)
                    * (c(1.0) - x2 * c(1.0 / 30.0) * (c(1.0) - x2 * c(1.0 / 56.0))));
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_sin_cos_is_close_to_sin_cos() {
        for i in -100..=100 {
            let x = i as f32 * 0.01;
            let (s, c) = small_sin_cos(x);
            assert!(
                (s - x.sin()).abs() < 2e-6 && (c - x.cos()).abs() < 2e-6,
                "{x}"
            );
        }
    }

    /// Every half-point is judged once at `ε` and once at `−ε`, the padding never: a model
    /// with no spread counts all samples good or none.
    #[test]
    fn every_sample_is_counted_once() {
        let rows = [[0.0; 13]; 3];
        let inside = Sample::new(
            [0.0, 5.0, 0.1],
            0.0,
            [0.0, -11.0],
            [-4.0, 4.0, 0.0, 11.9],
            0.033,
        );
        assert_eq!(count(&rows, &inside), SAMPLES);
        let under = Sample::new(
            [0.0, 5.0, -0.1],
            0.0,
            [0.0, -11.0],
            [-4.0, 4.0, 0.0, 11.9],
            0.033,
        );
        assert_eq!(count(&rows, &under), 0);
    }
}
