//! For a target no solver reached: why, and the closest shot that clears the net.

use super::{Eval, FlightProblem, Reason, ShotProblem};

/// Grid of the diagnosis over (speed, elevation, spin).
const GRID: [usize; 3] = [5, 9, 3];

/// Classifies an unreachable request from a coarse grid of flights over the bounds (at most
/// 135 flights beyond the solver's budget) and returns the closest net-clearing shot (or the
/// closest shot if none clears).
pub(crate) fn closest(p: &mut FlightProblem) -> (Reason, Option<Eval>) {
    p.extend_budget((GRID[0] * GRID[1] * GRID[2]) as u32);
    let b = p.bounds();
    let target = p.target();
    let (mut short, mut long, mut reaching_blocked) = (false, false, false);
    let mut best_clear: Option<Eval> = None;
    let mut best_any: Option<Eval> = None;
    let closer = |best: &Option<Eval>, e: &Eval| {
        best.is_none_or(|b| e.miss(target).abs() < b.miss(target).abs())
    };
    for i in 0..GRID[0] {
        for j in 0..GRID[1] {
            for k in 0..GRID[2] {
                let at = |r: super::Range, n: usize, i: usize| {
                    if n == 1 {
                        r.min
                    } else {
                        r.at(i as f64 / (n - 1) as f64)
                    }
                };
                let z = [
                    at(b[0], GRID[0], i),
                    at(b[1], GRID[1], j),
                    at(b[2], GRID[2], k),
                ];
                let Ok(Some(e)) = p.evaluate(z) else { continue };
                if closer(&best_any, &e) {
                    best_any = Some(e);
                }
                if e.clears() {
                    if e.miss(target) < 0.0 {
                        short = true
                    } else {
                        long = true
                    }
                    if closer(&best_clear, &e) {
                        best_clear = Some(e);
                    }
                } else if e.miss(target) >= 0.0 {
                    reaching_blocked = true;
                }
            }
        }
    }
    let reason = match (short, long) {
        (true, false) => Reason::TooShort,
        (false, true) => Reason::TooLong,
        (true, true) => Reason::NotFound,
        (false, false) if reaching_blocked => Reason::Net,
        (false, false) => Reason::TooShort,
    };
    (reason, best_clear.or(best_any))
}
