//! CMA-ES (Hansen's covariance matrix adaptation evolution strategy, the (mu/mu_w, lambda) variant of
//! "The CMA Evolution Strategy: A Tutorial", 2016), ask/tell, minimising. Seeded: the same seed and
//! the same fitness values give the same candidates.

use nalgebra::{DMatrix, DVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// Why a run of the strategy should stop (and, with restarts, start again larger).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// The step size shrank below the tolerance: converged.
    Converged,
    /// The best value did not improve for many generations.
    Stagnated,
    /// The covariance became ill-conditioned.
    Conditioning,
}

#[derive(Debug, Clone)]
pub struct Cmaes {
    n: usize,
    pub lambda: usize,
    mu: usize,
    weights: Vec<f64>,
    mueff: f64,
    cc: f64,
    cs: f64,
    c1: f64,
    cmu: f64,
    damps: f64,
    chi_n: f64,
    pub mean: DVector<f64>,
    pub sigma: f64,
    c: DMatrix<f64>,
    b: DMatrix<f64>,
    d: DVector<f64>,
    pc: DVector<f64>,
    ps: DVector<f64>,
    pub generation: usize,
    rng: ChaCha8Rng,
    /// The last generation's standard normal draws.
    z: Vec<DVector<f64>>,
    best_history: Vec<f64>,
    pub tol_sigma: f64,
}

impl Cmaes {
    /// A strategy around `mean` with step `sigma`; `lambda` 0 = the default `4 + 3 ln n`.
    pub fn new(mean: DVector<f64>, sigma: f64, lambda: usize, seed: u64) -> Self {
        let n = mean.len();
        let lambda = if lambda == 0 { 4 + (3.0 * (n as f64).ln()).floor() as usize } else { lambda.max(2) };
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=mu).map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - (i as f64).ln()).collect();
        let sum: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
        let mueff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let nf = n as f64;
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = 2.0 / ((nf + 1.3).powi(2) + mueff);
        let cmu = (1.0 - c1).min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0).powi(2) + mueff));
        let damps = 1.0 + 2.0 * (((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        Cmaes {
            n,
            lambda,
            mu,
            weights,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chi_n,
            mean,
            sigma,
            c: DMatrix::identity(n, n),
            b: DMatrix::identity(n, n),
            d: DVector::from_element(n, 1.0),
            pc: DVector::zeros(n),
            ps: DVector::zeros(n),
            generation: 0,
            rng: ChaCha8Rng::seed_from_u64(seed),
            z: Vec::new(),
            best_history: Vec::new(),
            tol_sigma: 1e-6,
        }
    }

    /// The next generation's candidates.
    pub fn ask(&mut self) -> Vec<DVector<f64>> {
        let n = self.n;
        self.z = (0..self.lambda)
            .map(|_| DVector::from_iterator(n, (0..n).map(|_| StandardNormal.sample(&mut self.rng))))
            .collect();
        self.z.iter().map(|z| &self.mean + (&self.b * z.component_mul(&self.d)) * self.sigma).collect()
    }

    /// The fitness of the candidates of the last [`Cmaes::ask`], same order; returns why to stop, if so.
    pub fn tell(&mut self, fitness: &[f64]) -> Option<Stop> {
        assert_eq!(fitness.len(), self.lambda, "one fitness per candidate");
        let mut order: Vec<usize> = (0..self.lambda).collect();
        order.sort_by(|&a, &b| fitness[a].total_cmp(&fitness[b]));
        let n = self.n;
        // y_i = B D z_i; the mean moves by sigma * sum w_i y_i.
        let ys: Vec<DVector<f64>> =
            order[..self.mu].iter().map(|&i| &self.b * self.z[i].component_mul(&self.d)).collect();
        let zw =
            order[..self.mu].iter().zip(&self.weights).fold(DVector::zeros(n), |acc, (&i, w)| acc + &self.z[i] * *w);
        let yw = ys.iter().zip(&self.weights).fold(DVector::zeros(n), |acc, (y, w)| acc + y * *w);
        self.mean += &yw * self.sigma;
        // Step-size path uses C^-1/2 y_w = B z_w.
        self.ps = &self.ps * (1.0 - self.cs) + (&self.b * zw) * (self.cs * (2.0 - self.cs) * self.mueff).sqrt();
        let g = (self.generation + 1) as f64;
        let ps_norm = self.ps.norm();
        let hsig = ps_norm / (1.0 - (1.0 - self.cs).powf(2.0 * g)).sqrt() / self.chi_n < 1.4 + 2.0 / (n as f64 + 1.0);
        let h = if hsig { 1.0 } else { 0.0 };
        self.pc = &self.pc * (1.0 - self.cc) + &yw * (h * (self.cc * (2.0 - self.cc) * self.mueff).sqrt());
        let rank_mu =
            ys.iter().zip(&self.weights).fold(DMatrix::zeros(n, n), |acc, (y, w)| acc + y * y.transpose() * *w);
        let old = self.c.clone();
        self.c = &old * (1.0 - self.c1 - self.cmu)
            + (&self.pc * self.pc.transpose() + &old * ((1.0 - h) * self.cc * (2.0 - self.cc))) * self.c1
            + rank_mu * self.cmu;
        self.sigma *= ((self.cs / self.damps) * (ps_norm / self.chi_n - 1.0)).exp();
        // Keep C symmetric, then its eigen-decomposition C = B D^2 B^T.
        self.c = (&self.c + self.c.transpose()) * 0.5;
        let eig = self.c.clone().symmetric_eigen();
        self.b = eig.eigenvectors;
        self.d = eig.eigenvalues.map(|e| e.max(1e-300).sqrt());
        self.generation += 1;

        self.best_history.push(fitness[order[0]]);
        let max_d = self.d.max();
        let min_d = self.d.min();
        if self.sigma * max_d < self.tol_sigma {
            return Some(Stop::Converged);
        }
        if max_d / min_d > 1e7 {
            return Some(Stop::Conditioning);
        }
        // No improvement of the generation's best over the last 10 + 30 n / lambda generations.
        let window = 10 + (30.0 * n as f64 / self.lambda as f64).ceil() as usize;
        if self.best_history.len() > window {
            let recent = &self.best_history[self.best_history.len() - window..];
            let before =
                self.best_history[..self.best_history.len() - window].iter().copied().fold(f64::INFINITY, f64::min);
            if recent.iter().copied().fold(f64::INFINITY, f64::min) >= before {
                return Some(Stop::Stagnated);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn minimise(f: impl Fn(&DVector<f64>) -> f64, start: DVector<f64>, seed: u64, evals: usize) -> (f64, DVector<f64>) {
        let mut es = Cmaes::new(start, 0.5, 0, seed);
        es.tol_sigma = 1e-12;
        let mut best = (f64::INFINITY, es.mean.clone());
        let mut used = 0;
        while used < evals {
            let xs = es.ask();
            let fs: Vec<f64> = xs.iter().map(&f).collect();
            used += xs.len();
            for (x, &v) in xs.iter().zip(&fs) {
                if v < best.0 {
                    best = (v, x.clone());
                }
            }
            if es.tell(&fs).is_some() {
                break;
            }
        }
        best
    }

    #[test]
    fn finds_the_minimum_of_a_shifted_ellipsoid() {
        let target = DVector::from_vec(vec![0.3, -0.2, 0.7, 0.1, 0.5]);
        let f =
            |x: &DVector<f64>| (x - &target).iter().enumerate().map(|(i, d)| 10f64.powi(i as i32) * d * d).sum::<f64>();
        let (v, x) = minimise(f, DVector::zeros(5), 1, 20_000);
        assert!(v < 1e-10, "value {v}");
        assert!((x - target).norm() < 1e-4);
    }

    #[test]
    fn rosenbrock_in_eight_dimensions() {
        let f = |x: &DVector<f64>| {
            (0..x.len() - 1).map(|i| 100.0 * (x[i + 1] - x[i] * x[i]).powi(2) + (1.0 - x[i]).powi(2)).sum::<f64>()
        };
        let (v, _) = minimise(f, DVector::zeros(8), 3, 60_000);
        assert!(v < 1e-8, "value {v}");
    }

    #[test]
    fn seeded() {
        let mut a = Cmaes::new(DVector::zeros(3), 0.3, 0, 9);
        let mut b = Cmaes::new(DVector::zeros(3), 0.3, 0, 9);
        assert_eq!(a.ask(), b.ask());
    }
}
