//! Speed of the eigenmotion analysis (notes ch. 10-11): one full condition (both linear models,
//! eigen-decomposition, identification, characteristics; goal ≤ 2 µs), the same as the sweep
//! row `condition_summary`, its parts, and 100,000 conditions of a mass/cg sweep in parallel
//! with rayon (both routes).
//!
//! Run: `cargo bench -p phugoid --bench modes`.

use criterion::{Criterion, criterion_group, criterion_main};
use phugoid::aircraft::database;
use phugoid::linear;
use phugoid::modes::{self, eigen::EigenDecomposition, eigen::Spectrum};
use rayon::prelude::*;
use std::hint::black_box;

#[path = "support/sweep.rs"]
mod sweep;

fn one_condition(c: &mut Criterion) {
    let cruise = database::builtin("citation-500").unwrap().conditions[0].clone();
    let sym = linear::symmetric(&cruise).unwrap();
    let mut g = c.benchmark_group("modes");
    g.bench_function("full_condition_ce500_cruise", |b| {
        b.iter(|| modes::condition_modes(black_box(&cruise)).unwrap())
    });
    g.bench_function("summary_condition_ce500_cruise", |b| {
        b.iter(|| modes::condition_summary(black_box(&cruise)).unwrap())
    });
    g.bench_function("eigenvalues_4x4", |b| {
        b.iter(|| Spectrum::new(black_box(&sym.nondimensional.a)).unwrap())
    });
    g.bench_function("eigenvalues_4x4_schur", |b| {
        b.iter(|| Spectrum::via_schur(black_box(&sym.nondimensional.a)).unwrap())
    });
    g.bench_function("eigenpairs_4x4", |b| {
        b.iter(|| {
            EigenDecomposition::new(black_box(&sym.nondimensional.a))
                .unwrap()
                .eigenpairs(sym.time_scale_s)
        })
    });
    g.bench_function("linear_models", |b| {
        b.iter(|| {
            let c = black_box(&cruise);
            (linear::symmetric(c).unwrap(), linear::asymmetric(c).unwrap())
        })
    });
    g.finish();
}

fn sweep_100k(c: &mut Criterion) {
    let conditions = sweep::conditions(100_000);
    let mut g = c.benchmark_group("modes_sweep");
    g.sample_size(10);
    g.bench_function("100k_conditions_rayon", |b| {
        b.iter(|| {
            black_box(&conditions)
                .par_iter()
                .map(|c| modes::condition_modes(c).unwrap().symmetric.unwrap().modes.len())
                .sum::<usize>()
        })
    });
    g.bench_function("100k_conditions_rayon_summary", |b| {
        b.iter(|| {
            black_box(&conditions)
                .par_iter()
                .map(|c| modes::condition_summary(c).unwrap().symmetric.unwrap().groups().len())
                .sum::<usize>()
        })
    });
    g.finish();
}

criterion_group!(benches, one_condition, sweep_100k);
criterion_main!(benches);
