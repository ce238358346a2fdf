//! Instruction-count harness for the eigenmotion analysis: runs one part of the Ce500 cruise
//! analysis `N` times so that `valgrind --tool=callgrind` (which counts instructions, the same on
//! every run, unlike timings on a shared machine) can attribute its cost.
//!
//! Usage: `cargo build --release -p phugoid --example modes_profile` then
//! `valgrind --tool=callgrind target/release/examples/modes_profile PART [N]`, PART one of
//! `full` (condition_modes), `summary` (condition_summary), `linear` (both linear models), `eigenpairs` (`EigenDecomposition::new(..).eigenpairs(..)`, symmetric),
//! `eigenvalues` (`Spectrum::new`, symmetric), or `sweep_eigenpairs` / `sweep_full` / `sweep_summary` (`EigenDecomposition` of the
//! dimensional A, resp. condition_modes or condition_summary, over the first 1000 conditions of the peer sweep, cycled). Divide the
//! instruction count by N (default 10,000).

use phugoid::aircraft::database;
use phugoid::linear;
use phugoid::modes::{self, eigen::EigenDecomposition, eigen::Spectrum};
use std::hint::black_box;

#[path = "../benches/support/sweep.rs"]
mod sweep;

fn main() {
    let mut args = std::env::args().skip(1);
    let part = args.next().unwrap_or_else(|| "full".into());
    let n: usize = args.next().map_or(10_000, |s| s.parse().expect("N must be a count"));
    let cruise = database::builtin("citation-500").unwrap().conditions[0].clone();
    let sym = linear::symmetric(&cruise).unwrap();
    let a = sym.nondimensional.a;
    let conditions = if part.starts_with("sweep") { sweep::conditions(1000) } else { Vec::new() };
    let sweep_a: Vec<_> =
        conditions.iter().map(|c| linear::symmetric(c).unwrap().dimensional.a).collect();
    let mut sink = 0.0;
    for k in 0..n {
        sink += match part.as_str() {
            "sweep_eigenpairs" => {
                EigenDecomposition::new(&sweep_a[k % 1000]).unwrap().eigenpairs(1.0)[0].lambda.re
            }
            "sweep_full" => {
                let m = modes::condition_modes(&conditions[k % 1000]).unwrap();
                modes_sink(&m)
            }
            "sweep_summary" => {
                let m = modes::condition_summary(&conditions[k % 1000]).unwrap();
                summary_sink(&m)
            }
            "summary" => {
                let m = modes::condition_summary(black_box(&cruise)).unwrap();
                summary_sink(&m)
            }
            "full" => {
                let m = modes::condition_modes(black_box(&cruise)).unwrap();
                modes_sink(&m)
            }
            "linear" => {
                let c = black_box(&cruise);
                linear::symmetric(c).unwrap().nondimensional.a[(0, 0)]
                    + linear::asymmetric(c).unwrap().nondimensional.a[(0, 0)]
            }
            "eigenpairs" => {
                EigenDecomposition::new(black_box(&a)).unwrap().eigenpairs(sym.time_scale_s)[0]
                    .lambda
                    .re
            }
            "eigenvalues" => Spectrum::new(black_box(&a)).unwrap().eigenvalues()[0].re,
            other => panic!("unknown part {other}: see the module documentation"),
        };
    }
    black_box(sink);
}

/// What a sweep row reads of `condition_modes`: every mode's first eigenvalue and period.
fn modes_sink(m: &modes::ConditionModes) -> f64 {
    let motions = m.symmetric.iter().chain(&m.asymmetric);
    motions
        .flat_map(|s| &s.modes)
        .map(|mode| mode.eigenvalues[0].re + mode.characteristics.period_s.unwrap_or(0.0))
        .sum()
}

/// The same of `condition_summary`.
fn summary_sink(m: &modes::ConditionSummary) -> f64 {
    let motions = m.symmetric.iter().chain(&m.asymmetric);
    motions
        .flat_map(|s| s.groups().iter().map(move |g| (s, g)))
        .map(|(s, g)| s.eigenvalues_of(g)[0].re + s.characteristics(g).period_s.unwrap_or(0.0))
        .sum()
}
