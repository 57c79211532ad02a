//! Identifiability at the optimum: how much each target moves with each parameter. Each parameter
//! is moved by `h` of its box (unit scale, clamped inside it) up and down, the base configurations
//! walked with the search's protocol, and the sensitivity is
//! `S_ij = (r_i(u + h e_j) - r_i(u - h e_j)) / (2 h)`, with `r_i` the residual of term `i` (its
//! value less its target, over its tolerance): the change of the target, in tolerances, per width
//! of the parameter's box. Its singular values say how well the targets pin the parameters down:
//! along a right singular vector with singular value `s`, moving the parameters by the whole box
//! changes the targets by `s` tolerances (root sum square); below 1 the targets do not pin that
//! combination down.

use nalgebra::DMatrix;
use rayon::prelude::*;
use serde::Serialize;

use super::spec::Calibration;
use super::targets::{self, Loaded};
use super::walks;

/// The relative move of each parameter, in units of its box.
pub const STEP: f64 = 0.05;

/// Below this singular value a combination is not pinned down (one tolerance per box width).
pub const PINNED: f64 = 1.0;

#[derive(Debug, Clone, Serialize)]
pub struct Identifiability {
    pub step: f64,
    pub parameters: Vec<String>,
    pub terms: Vec<String>,
    /// `sensitivity[i][j]`: term i, parameter j (None: a walk at the move failed).
    pub sensitivity: Vec<Vec<Option<f64>>>,
    /// Largest first.
    pub singular_values: Vec<f64>,
    /// Each singular value's parameter combination (unit vector over the parameters, box units).
    pub combinations: Vec<Vec<f64>>,
    /// The combinations whose singular value is below [`PINNED`], in words.
    pub not_pinned: Vec<String>,
    /// Parameters whose moves failed (the sensitivities of those are missing from the SVD).
    pub failed_moves: Vec<String>,
}

/// Each target's sensitivity to each parameter (a central difference of `STEP` in the unit box; None
/// where a move broke a constraint or a figure is missing), and the parameters whose moves failed.
fn sensitivities(
    cal: &Calibration,
    loaded: &Loaded,
    unit: &[f64],
    threads: usize,
) -> (Vec<Vec<Option<f64>>>, Vec<String>) {
    let params = &cal.spec.parameters;
    let terms = &loaded.terms;
    let n = params.len();
    let moves: Vec<(usize, f64)> = (0..n).flat_map(|j| [(j, 1.0), (j, -1.0)]).collect();
    let run = || {
        moves
            .par_iter()
            .with_max_len(1)
            .map(|&(j, sign)| {
                let mut u = unit.to_vec();
                u[j] = (u[j] + sign * STEP).clamp(0.0, 1.0);
                let values: Vec<f64> = params.iter().zip(&u).map(|(p, x)| p.value(*x)).collect();
                let out = walks::walk(cal, loaded, Some(&values), Some(cal.spec.protocol), false);
                let r = if out.failed.is_none() { Some(targets::residuals(terms, &out.values)) } else { None };
                (u[j], r)
            })
            .collect::<Vec<_>>()
    };
    let walked = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool.install(run),
        Err(_) => run(),
    };
    let mut sensitivity = vec![vec![None; n]; terms.len()];
    let mut failed_moves = Vec::new();
    for j in 0..n {
        let ((up_u, up), (down_u, down)) = (&walked[2 * j], &walked[2 * j + 1]);
        match (up, down) {
            (Some(a), Some(b)) if up_u > down_u => {
                for i in 0..terms.len() {
                    sensitivity[i][j] = match (a[i], b[i]) {
                        (Some(x), Some(y)) => Some((x - y) / (up_u - down_u)),
                        _ => None,
                    };
                }
            }
            _ => failed_moves.push(params[j].key.clone()),
        }
    }
    (sensitivity, failed_moves)
}

pub fn identifiability(cal: &Calibration, loaded: &Loaded, unit: &[f64], threads: usize) -> Identifiability {
    let params = &cal.spec.parameters;
    let terms = &loaded.terms;
    let n = params.len();
    let (sensitivity, failed_moves) = sensitivities(cal, loaded, unit, threads);
    // The SVD over the parameters whose every sensitivity is there.
    let cols: Vec<usize> = (0..n).filter(|&j| sensitivity.iter().all(|row| row[j].is_some())).collect();
    let (mut singular_values, mut combinations, mut not_pinned) = (Vec::new(), Vec::new(), Vec::new());
    if !cols.is_empty() {
        let m = DMatrix::from_fn(terms.len(), cols.len(), |i, k| sensitivity[i][cols[k]].unwrap_or(0.0));
        let svd = m.svd(false, true);
        if let Some(vt) = svd.v_t {
            let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
            order.sort_by(|a, b| svd.singular_values[*b].total_cmp(&svd.singular_values[*a]));
            for k in order {
                let s = svd.singular_values[k];
                let mut v = vec![0.0; n];
                for (c, &j) in cols.iter().enumerate() {
                    v[j] = vt[(k, c)];
                }
                if s < PINNED {
                    not_pinned.push(in_words(&v, cal, s));
                }
                singular_values.push(s);
                combinations.push(v);
            }
            // Fewer targets than parameters: the rest of the parameter space moves no target.
            if cols.len() > terms.len() {
                not_pinned.push(format!(
                    "{} more combination(s): there are {} targets for {} parameters",
                    cols.len() - terms.len(),
                    terms.len(),
                    cols.len()
                ));
            }
        }
    }
    Identifiability {
        step: STEP,
        parameters: params.iter().map(|p| p.key.clone()).collect(),
        terms: terms.iter().map(|t| t.name.clone()).collect(),
        sensitivity,
        singular_values,
        combinations,
        not_pinned,
        failed_moves,
    }
}

/// "0.71 body.trunk_pitch_deg - 0.70 contact.stiffness_n_per_m (singular value 0.02)": the
/// components of at least a fifth of the largest.
fn in_words(v: &[f64], cal: &Calibration, s: f64) -> String {
    let big = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut parts: Vec<(f64, &str)> = v
        .iter()
        .zip(&cal.spec.parameters)
        .filter(|(x, _)| x.abs() >= 0.2 * big)
        .map(|(x, p)| (*x, p.key.as_str()))
        .collect();
    parts.sort_by(|a, b| b.0.abs().total_cmp(&a.0.abs()));
    // The sign of a singular vector is arbitrary: lead with a positive component.
    let flip = if parts.first().is_some_and(|p| p.0 < 0.0) { -1.0 } else { 1.0 };
    let mut text = String::new();
    for (k, (x, key)) in parts.iter().enumerate() {
        let x = x * flip;
        if k == 0 {
            text.push_str(&format!("{x:.2} {key}"));
        } else {
            text.push_str(&format!(" {} {:.2} {key}", if x < 0.0 { "-" } else { "+" }, x.abs()));
        }
    }
    format!("{text} (singular value {s:.3})")
}
