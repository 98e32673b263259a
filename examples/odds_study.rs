//! Measures `pIn` against Monte Carlo over many varied requests (the set of
//! `tests/aim_odds.rs`'s first test, from other seeds): how the odds' model and lattice were
//! chosen. `cargo run --release --example odds_study -- --samples 40000 --seeds 7,99,5`
//! prints one JSON line: the requests compared and the mean, 90th percentile and worst
//! absolute difference in percentage points (Monte Carlo's own noise at 40 000 shots: at most
//! 0.25 points, one standard deviation).
use spinshot::aim::{aim, Odds, Status};
use spinshot::sim::SimConfig;

mod cli;

#[allow(dead_code)]
#[path = "../tests/common/odds.rs"]
mod odds;
#[allow(dead_code)]
#[path = "../tests/common/requests.rs"]
mod requests;

/// `odds.rs` reaches the request generator as its parent's `Rng`.
use requests::Rng;

fn run(args: &[String]) -> Result<String, String> {
    let samples = cli::num(args, "--samples", 40_000.0)? as u32;
    let per_seed = cli::num(args, "--requests", 80.0)? as usize;
    let seeds = cli::list(args, "--seeds", 3)?.unwrap_or(vec![7.0, 99.0, 5.0]);
    let cfg = SimConfig::default();
    let mut diffs = Vec::new();
    for seed in seeds {
        let seed = seed as u64;
        let mut rng = Rng(seed * 31 + 1);
        for (i, req) in requests::aim_requests(per_seed, seed)
            .into_iter()
            .enumerate()
        {
            let (mut req, skill, region) = odds::varied(i, req, &mut rng);
            req.odds = Some(Odds {
                skill,
                region: region.rect_on(&cfg.court),
            });
            let r = aim(&cfg.flight, &cfg.net, &req).map_err(|e| e.to_string())?;
            let (Status::Hit, Some(p)) = (r.status, r.p_in) else {
                continue;
            };
            let mc = odds::monte_carlo(&cfg, &r.launch, &skill, region, samples);
            diffs.push(100.0 * (p - mc).abs());
        }
    }
    if diffs.is_empty() {
        return Err("no request hit".into());
    }
    diffs.sort_by(f64::total_cmp);
    let n = diffs.len();
    let mean = diffs.iter().sum::<f64>() / n as f64;
    Ok(format!(
        "{{\"requests\":{n},\"samples\":{samples},\"mean_points\":{mean:.3},\"p90_points\":{:.3},\"worst_points\":{:.3}}}",
        diffs[n * 9 / 10],
        diffs[n - 1]
    ))
}

fn main() -> std::process::ExitCode {
    cli::main(run)
}
