//! Floquet multipliers: the eigenvalues of the return map's Jacobian at its fixed point, by
//! central differences over every coordinate, in the units of [`Clocked::scales`] (a similarity
//! transform: the eigenvalues are the same in any units, the eigenvectors compare like with like).

use nalgebra::{Complex, DMatrix, DVector};

use super::clocked::Clocked;
use super::return_map::{NoReturn, map};

/// The Jacobian of the return map at `fixed` (on the section `phase`), each coordinate moved by
/// `step` of its scale up and down: `J[i][j] = (P(y + d e_j) - P(y - d e_j))_i / (2 d)`, in scaled
/// units. `2 n` returns.
pub fn jacobian<S: Clocked>(fixed: &S, phase: f64, step: f64) -> Result<DMatrix<f64>, NoReturn> {
    let y = fixed.coordinates();
    let scales = fixed.scales();
    let n = y.len();
    let mut j = DMatrix::zeros(n, n);
    for col in 0..n {
        let d = step * scales[col];
        let moved = |sign: f64| {
            let mut z = y.clone();
            z[col] += sign * d;
            map(fixed, phase, &z)
        };
        let (up, down) = (moved(1.0)?, moved(-1.0)?);
        for row in 0..n {
            j[(row, col)] = (up[row] - down[row]) / (2.0 * step) / scales[row];
        }
    }
    Ok(j)
}

/// The eigenvalues of `j`, largest modulus first.
pub fn multipliers(j: &DMatrix<f64>) -> Vec<Complex<f64>> {
    let mut m: Vec<Complex<f64>> = j.complex_eigenvalues().iter().copied().collect();
    m.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    m
}

/// The eigenvector of `j` for its eigenvalue `lambda`, by inverse iteration with a shift a hair off
/// `lambda` (so that the shifted matrix is invertible); unit length, its largest component real
/// and positive.
pub fn eigenvector(j: &DMatrix<f64>, lambda: Complex<f64>) -> Vec<Complex<f64>> {
    let n = j.nrows();
    let shift = lambda + Complex::new(1e-10 * lambda.norm().max(1e-12), 1e-10 * lambda.norm().max(1e-12));
    let a = DMatrix::from_fn(n, n, |r, c| {
        Complex::new(j[(r, c)], 0.0) - if r == c { shift } else { Complex::new(0.0, 0.0) }
    });
    let lu = a.lu();
    let mut x = DVector::from_fn(n, |i, _| Complex::new(1.0 + 0.1 * i as f64, 0.0));
    for _ in 0..8 {
        let Some(next) = lu.solve(&x) else { break };
        let norm = next.norm();
        if !(norm.is_finite() && norm > 0.0) {
            break;
        }
        x = next / Complex::new(norm, 0.0);
    }
    let big = x.iter().copied().max_by(|a, b| a.norm().total_cmp(&b.norm())).unwrap_or(Complex::new(1.0, 0.0));
    let phase = if big.norm() > 0.0 { big.conj() / big.norm() } else { Complex::new(1.0, 0.0) };
    x.iter().map(|c| c * phase).collect()
}

/// The eigenvector's main components, in words: the coordinates whose modulus is at least half the
/// largest, largest first (at most `most`), e.g. "left ankle rate (0.71), trunk forward speed (0.42)".
pub fn in_words(vector: &[Complex<f64>], names: &[String], most: usize) -> Vec<(String, f64)> {
    let big = vector.iter().map(|c| c.norm()).fold(0.0, f64::max);
    let mut parts: Vec<(String, f64)> =
        vector.iter().zip(names).filter(|(c, _)| c.norm() >= 0.5 * big).map(|(c, n)| (n.clone(), c.norm())).collect();
    parts.sort_by(|a, b| b.1.total_cmp(&a.1));
    parts.truncate(most);
    parts
}

/// The largest Lyapunov multiplier of the return map along the gait from `start` (on the section
/// `phase`): a tangent vector carried through `returns` returns by central differences of the map
/// in its own direction (`P(y + d v) - P(y - d v)) / 2 d`, scaled units), renormalised each time;
/// the geometric mean of its growth after the first `warm_up` returns. For a periodic gait it tends
/// to the largest multiplier's modulus (the check of the Jacobian's eigenvalues); for one that is
/// not periodic it says whether neighbouring strides draw together (below 1) or apart (above 1).
pub fn lyapunov_multiplier<S: Clocked>(
    start: &S,
    phase: f64,
    step: f64,
    returns: usize,
    warm_up: usize,
) -> Result<f64, NoReturn> {
    let scales = start.scales();
    let n = scales.len();
    let mut v = vec![1.0 / (n as f64).sqrt(); n];
    let mut s = start.clone();
    let mut sum_log = 0.0;
    let mut counted = 0;
    for k in 0..returns {
        let y = s.coordinates();
        let moved = |sign: f64| {
            let z: Vec<f64> = y.iter().zip(&v).zip(&scales).map(|((y, v), sc)| y + sign * step * v * sc).collect();
            map(&s, phase, &z)
        };
        let (up, down) = (moved(1.0)?, moved(-1.0)?);
        let w: Vec<f64> = up.iter().zip(&down).zip(&scales).map(|((a, b), sc)| (a - b) / (2.0 * step) / sc).collect();
        let growth = w.iter().map(|x| x * x).sum::<f64>().sqrt();
        if k >= warm_up {
            sum_log += growth.ln();
            counted += 1;
        }
        v = w.iter().map(|x| x / growth).collect();
        s = super::return_map::next_crossing(&s, phase)?.state;
    }
    Ok((sum_log / counted.max(1) as f64).exp())
}
