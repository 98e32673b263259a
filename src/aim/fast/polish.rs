//! The exact polish of the coarse winner.

use super::{Fast, Model, Point, NET_EPS, R};
use crate::aim::{Eval, ShotProblem};
use crate::math;

impl<P: ShotProblem> Fast<'_, P> {
    /// Solves the coarse winner's active constraints on the exact flight: Newton on the
    /// free variables with the coarse model's Jacobian, updated by Broyden on exact flights.
    pub(super) fn polish(&mut self, p: &Point) -> R<Option<Eval>> {
        let b = self.bounds();
        let target = self.p.target();
        let vars = p.free.vars();
        let n = vars.len();
        let resid = |e: &Eval| -> Option<[f64; 2]> {
            match n {
                1 => Some([e.miss(target), 0.0]),
                _ => e.clearance.map(|c| [e.miss(target), c - NET_EPS]),
            }
        };
        let Some(fc) = resid(&p.e) else {
            return Ok(None);
        };
        let mut jac = [[1.0, 0.0], [0.0, 1.0]];
        let known = self.partials_at(p);
        for (j, &i) in vars.iter().enumerate() {
            if let Some(d) = known {
                jac[0][j] = d[0][i];
                jac[1][j] = if n == 2 { d[1][i] } else { 0.0 };
                continue;
            }
            let r = b[i];
            let mag = [1e-5 * (1.0 + p.e.z[0]), 1e-6, 1e-3][i];
            let h = if p.e.z[i] + mag <= r.max { mag } else { -mag };
            let mut z = p.e.z;
            z[i] += h;
            let Some(ep) = self.eval(Model::Coarse, z)? else {
                return Ok(None);
            };
            let Some(fp) = resid(&ep) else {
                return Ok(None);
            };
            jac[0][j] = (fp[0] - fc[0]) / h;
            jac[1][j] = if n == 2 { (fp[1] - fc[1]) / h } else { 0.0 };
        }
        // A plan's first exact flight: the coarse winner moved as the neighbour's polish moved
        // its own (the coarse model's offset from the exact flight changes little between
        // neighbours), so the Newton step from there is short and lands within the tolerance
        // where from the winner itself a third or fourth flight was needed (benchmark plan:
        // 166 → 114 exact flights). That first flight is not taken even when it lands within
        // the tolerance: the step from it makes the solution the one the winner's own path
        // converges to (landing within 1 µm, the clearance off by 2 µm, a steep shot's time
        // differed by 1.2 µs).
        let mut z = p.e.z;
        let mut moved = false;
        if let Some(s) = self.polish_seed(p) {
            let by = [s.z[0], s.z[1], s.d[0][2]];
            if vars
                .iter()
                .all(|&i| (b[i].min..=b[i].max).contains(&(z[i] + by[i])))
            {
                for &i in vars {
                    z[i] += by[i];
                }
                moved = true;
            }
        }
        let Some(mut e) = self.eval(Model::Exact, z)? else {
            return Ok(None);
        };
        let Some(mut f) = resid(&e) else {
            return Ok(None);
        };
        for it in 0..8 {
            let converged = math::abs(f[0]) <= self.eps && e.clears();
            if converged && (it > 0 || !moved) {
                self.seed_polish(p, &e);
                return Ok(Some(e));
            }
            let dx = if n == 1 {
                if jac[0][0] == 0.0 {
                    return Ok(None);
                }
                [-f[0] / jac[0][0], 0.0]
            } else {
                let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
                if det == 0.0 || !det.is_finite() {
                    return Ok(None);
                }
                [
                    -(jac[1][1] * f[0] - jac[0][1] * f[1]) / det,
                    -(-jac[1][0] * f[0] + jac[0][0] * f[1]) / det,
                ]
            };
            let mut zn = z;
            for (j, &i) in vars.iter().enumerate() {
                if !b[i].contains_slack(z[i] + dx[j]) {
                    return Ok(None);
                }
                zn[i] = b[i].clamp(z[i] + dx[j]);
            }
            let Some(en) = self.eval(Model::Exact, zn)? else {
                return Ok(None);
            };
            let Some(fnew) = resid(&en) else {
                return Ok(None);
            };
            let s: [f64; 2] =
                core::array::from_fn(|j| if j < n { zn[vars[j]] - z[vars[j]] } else { 0.0 });
            let ss = s[0] * s[0] + s[1] * s[1];
            if ss == 0.0 {
                return Ok(None);
            }
            let y = [fnew[0] - f[0], fnew[1] - f[1]];
            for r in 0..n {
                let js = jac[r][0] * s[0] + jac[r][1] * s[1];
                for c in 0..n {
                    jac[r][c] += (y[r] - js) * s[c] / ss;
                }
            }
            z = zn;
            f = fnew;
            e = en;
        }
        Ok(None)
    }
}
