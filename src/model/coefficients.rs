//! Drag and lift coefficients as functions of the spin parameter `S = |ω|·r / v`.
//!
//! The paper (after R. Cross) gives the lift coefficient, eq. (3): `C_l = 1 / (2 + v/(|ω| r))`.
//! Its printed eq. (4) for the spin-dependent drag is garbled: read literally,
//! `0.55 · 1/(22.5 + 4.2 (v/|ω|r)^2.5)` would make drag vanish as spin goes to zero, against
//! the paper's own text ("C_d can rise by about 50%") and `C_d = 0.55` at `ω = 0`. We
//! implement the additive form used across the literature (Cross's rounding of Stepanek 1988),
//! with the `-0.4` power over the whole bracket:
//!
//! `C_d = 0.55 + [22.5 + 4.2 · (v/(|ω| r))^2.5]^(-0.4)`,
//!
//! continuous at `ω = 0` (the bracket term vanishes) and tending to 0.838 (+52 %) at very high
//! spin. [`AeroModel::Stepanek`] offers the unrounded fit.

use super::lanes::{pow_neg_two_fifths, Lane};

/// Which fit of the drag and lift coefficients to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AeroModel {
    /// The paper's coefficients (Cross's rounding): `C_d = 0.55 + [22.5 + 4.2 x^2.5]^(-0.4)`,
    /// `C_l = 1/(2 + x)`, with `x = v/(|ω| r)`.
    #[default]
    Cross,
    /// Stepanek's unrounded fit (Cross, Sports Engineering 3, 2000, appendix):
    /// `C_d = 0.508 + [22.503 + 4.196 x^2.5]^(-0.4)`, `C_l = 1/(2.022 + 0.981 x)`.
    Stepanek,
}

crate::names::named!(AeroModel {
    AeroModel::Cross => "cross",
    AeroModel::Stepanek => "stepanek",
});

/// The constants of one fit: `C_d = d0 + [d1 + d2·x^2.5]^(-0.4)`, `C_l = 1/(l0 + l1·x)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Fit {
    pub d0: f64,
    pub d1: f64,
    pub d2: f64,
    pub l0: f64,
    pub l1: f64,
    /// `C_d` at no speed, `d0 + d1^-0.4` (the limit x → 0): computed once, not per
    /// evaluation.
    pub rest: f64,
}

impl Fit {
    fn new(d0: f64, d1: f64, d2: f64, l0: f64, l1: f64) -> Fit {
        Fit {
            d0,
            d1,
            d2,
            l0,
            l1,
            rest: d0 + pow_neg_two_fifths(d1),
        }
    }
}

impl AeroModel {
    pub(crate) fn fit(self) -> Fit {
        match self {
            AeroModel::Cross => Fit::new(0.55, 22.5, 4.2, 2.0, 1.0),
            AeroModel::Stepanek => Fit::new(0.508, 22.503, 4.196, 2.022, 0.981),
        }
    }

    /// Drag coefficient for speed `v` (m/s) and surface speed `|ω|·r` (m/s), both `>= 0`.
    pub fn drag_coefficient(self, v: f64, surface_speed: f64) -> f64 {
        self.fit().drag(v, surface_speed)
    }

    /// Lift (Magnus) coefficient for speed `v` (m/s) and surface speed `|ω|·r` (m/s).
    pub fn lift_coefficient(self, v: f64, surface_speed: f64) -> f64 {
        if surface_speed == 0.0 {
            return 0.0;
        }
        surface_speed / self.fit().lift_denominator(v, surface_speed)
    }
}

impl Fit {
    /// `l0·|ω|r + l1·v`: `C_l = |ω|r / (l0·|ω|r + l1·v)` (eq. 3 with `x = v/(|ω|r)`).
    #[inline]
    pub fn lift_denominator(&self, v: f64, surface_speed: f64) -> f64 {
        self.l0 * surface_speed + self.l1 * v
    }

    /// `C_d(v, |ω|r)`. Written in `s = |ω|r/v = 1/x` so that it is finite and continuous at
    /// zero spin: `[d1 + d2·s^-2.5]^-0.4 = s·[d1·s^2.5 + d2]^-0.4`.
    #[inline]
    pub fn drag(&self, v: f64, surface_speed: f64) -> f64 {
        self.drag_lanes(v, surface_speed)
    }

    /// [`Fit::drag`] over lanes (one ball, or several at once).
    #[inline(always)]
    pub(crate) fn drag_lanes<L: Lane>(&self, v: L, surface_speed: L) -> L {
        let c = L::splat;
        let s = surface_speed.div(v);
        // s^2.5 = s²·√s: exact operations, no second pow; q ≥ d2 > 1, so the specialised
        // power applies (lanes without spin or speed compute garbage and are replaced).
        let s25 = s * s * s.sqrt();
        let moving = c(self.d0) + s * pow_neg_two_fifths(c(self.d1) * s25 + c(self.d2));
        // No speed: the limit x → 0 (`rest`). No spin: the bracket term is exactly 0.
        let at_rest = c(self.rest);
        surface_speed.pick_zero(c(self.d0), v.pick_zero(at_rest, moving))
    }
}
