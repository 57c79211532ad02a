//! The points of a design, each a function of the design and its id alone (never of threads or
//! shards): grids by mixed-radix counting, Sobol by index, Latin hypercubes from seeded shuffles.
//! The spec (`spec`) resolves into a [`Design`]; this file knows nothing of specs.

use rand::Rng;
use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

use serde::{Deserialize, Serialize};

/// How a sample spreads its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SampleMethod {
    /// Owen-scrambled Sobol sequence (Burley 2020), seeded.
    Sobol,
    /// Latin hypercube: one point per stratum of every axis, strata shuffled per axis, seeded.
    LatinHypercube,
}

/// The design, resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Design {
    /// Axis values; point id = mixed-radix number, last axis fastest.
    Grid(Vec<Vec<f64>>),
    Sample {
        method: SampleMethod,
        points: usize,
        seed: u32,
        ranges: Vec<[f64; 2]>,
    },
}

/// Dimensions of `sobol_burley`'s direction numbers.
pub const SOBOL_MAX_DIMENSIONS: usize = sobol_burley::NUM_DIMENSIONS as usize;

/// `steps` evenly spaced values from `from` to `to`, both included.
pub fn linspace(from: f64, to: f64, steps: usize) -> Vec<f64> {
    if steps == 1 {
        return vec![from];
    }
    // Rounded to 15 significant digits, so that decimal steps come out as written (0.6, not
    // 0.6000000000000001, for 0.2..1.0 in 3); both ends exact.
    let n = (steps - 1) as f64;
    let round = |v: f64| format!("{v:.14e}").parse().unwrap_or(v);
    (0..steps).map(|i| if i + 1 == steps { to } else { round(from + (to - from) * i as f64 / n) }).collect()
}

/// Every point of the design, in id order.
pub fn points(design: &Design) -> Vec<Vec<f64>> {
    match design {
        Design::Grid(axes) => {
            let n: usize = axes.iter().map(Vec::len).product();
            (0..n as u64).map(|id| grid_point(axes, id)).collect()
        }
        Design::Sample { method: SampleMethod::Sobol, points, seed, ranges } => {
            (0..*points as u32).map(|i| sobol_point(*seed, ranges, i)).collect()
        }
        Design::Sample { method: SampleMethod::LatinHypercube, points, seed, ranges } => {
            latin_hypercube(*points, *seed, ranges)
        }
    }
}

/// Grid point `id`: the last axis varies fastest.
fn grid_point(axes: &[Vec<f64>], id: u64) -> Vec<f64> {
    let mut rest = id;
    let mut v = vec![0.0; axes.len()];
    for (k, axis) in axes.iter().enumerate().rev() {
        let n = axis.len() as u64;
        v[k] = axis[(rest % n) as usize];
        rest /= n;
    }
    v
}

fn scale(range: &[f64; 2], u: f64) -> f64 {
    range[0] + (range[1] - range[0]) * u
}

fn sobol_point(seed: u32, ranges: &[[f64; 2]], index: u32) -> Vec<f64> {
    ranges.iter().enumerate().map(|(d, r)| scale(r, sobol_burley::sample(index, d as u32, seed) as f64)).collect()
}

/// One point per stratum `[k/n, (k+1)/n)` of every axis; each axis' strata shuffled by its own stream.
fn latin_hypercube(n: usize, seed: u32, ranges: &[[f64; 2]]) -> Vec<Vec<f64>> {
    let mut out = vec![vec![0.0; ranges.len()]; n];
    for (d, r) in ranges.iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(((seed as u64) << 32) | d as u64);
        let mut strata: Vec<usize> = (0..n).collect();
        strata.shuffle(&mut rng);
        for (point, &k) in out.iter_mut().zip(&strata) {
            let u: f64 = rng.random();
            point[d] = scale(r, (k as f64 + u) / n as f64);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_counts_last_axis_fastest() {
        let axes = vec![vec![1.0, 2.0], vec![10.0, 20.0, 30.0]];
        let p = points(&Design::Grid(axes));
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], vec![1.0, 10.0]);
        assert_eq!(p[1], vec![1.0, 20.0]);
        assert_eq!(p[3], vec![2.0, 10.0]);
        assert_eq!(p[5], vec![2.0, 30.0]);
    }

    #[test]
    fn linspace_ends_exactly() {
        let v = linspace(0.1, 0.7, 7);
        assert_eq!(v[0], 0.1);
        assert_eq!(v[6], 0.7);
        assert_eq!(v[3], 0.4);
        assert_eq!(linspace(0.2, 1.0, 3)[1], 0.6);
    }

    #[test]
    fn latin_hypercube_fills_every_stratum_once() {
        let ranges = [[0.0, 1.0], [-2.0, 2.0]];
        let p = latin_hypercube(50, 7, &ranges);
        for (d, r) in ranges.iter().enumerate() {
            let mut hit = vec![0; 50];
            for x in &p {
                let u = (x[d] - r[0]) / (r[1] - r[0]);
                assert!((0.0..1.0).contains(&u));
                hit[(u * 50.0) as usize] += 1;
            }
            assert!(hit.iter().all(|&h| h == 1), "axis {d}: {hit:?}");
        }
        assert_eq!(p, latin_hypercube(50, 7, &ranges), "seeded");
        assert_ne!(p, latin_hypercube(50, 8, &ranges), "the seed matters");
    }

    #[test]
    fn sobol_is_seeded_and_in_range() {
        let ranges = [[1.0, 3.0], [0.0, 0.5], [10.0, 11.0]];
        let d = |seed| Design::Sample { method: SampleMethod::Sobol, points: 64, seed, ranges: ranges.to_vec() };
        let p = points(&d(3));
        assert_eq!(p, points(&d(3)));
        assert_ne!(p, points(&d(4)));
        for x in &p {
            for (v, r) in x.iter().zip(&ranges) {
                assert!(*v >= r[0] && *v <= r[1]);
            }
        }
        // Low discrepancy: each half of the first axis holds exactly half of 64 points.
        assert_eq!(p.iter().filter(|x| x[0] < 2.0).count(), 32);
    }
}
