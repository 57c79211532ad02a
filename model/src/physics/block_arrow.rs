//! The block-arrow matrices of this robot: the trunk's (x, z) couple to each leg, the legs never to
//! each other. Mass, stiffness and damping all have this shape (`BlockArrow`, symmetric), and so has
//! the step's linear system (`Arrow`, unsymmetric through friction), which is solved with two 4x4
//! eliminations and a 2x2 Schur complement instead of a dense 10x10.

use nalgebra::{Matrix2, Matrix2x4, Matrix4, Vector2, Vector4};

use crate::conventions::{NQ, VecN};

/// `now + w (now - before)`: a quantity extrapolated one step ahead when this step is `w` times as
/// long as the previous one. `w = 1` is computed as `2 now - before`, what every step of a constant
/// length takes, so that those results do not depend on the general form.
#[inline(always)]
pub fn ahead<T>(now: T, before: T, w: f64) -> T
where
    T: Copy + std::ops::Add<Output = T> + std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T>,
{
    if w == 1.0 { now * 2.0 - before } else { now + (now - before) * w }
}

/// `[[c, b0, b1], [b0^T, l0, 0], [b1^T, 0, l1]]` over (x, z | left leg | right leg).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BlockArrow {
    pub c: Matrix2<f64>,
    pub b: [Matrix2x4<f64>; 2],
    pub l: [Matrix4<f64>; 2],
}

impl BlockArrow {
    pub fn zeros() -> Self {
        BlockArrow { c: Matrix2::zeros(), b: [Matrix2x4::zeros(); 2], l: [Matrix4::zeros(); 2] }
    }

    /// `self + w (self - previous)`: the linear extrapolation one step ahead when this step is `w`
    /// times as long as the previous one ([`ahead`], block by block).
    #[inline(always)]
    pub fn extrapolate(&self, previous: &BlockArrow, w: f64) -> BlockArrow {
        // [`ahead`]'s two forms with one test of `w` for the whole matrix and each block written
        // out: the step's hottest copy. A test per block, or `ahead` on BlockArrow operators (a pass
        // over the matrix per operator), is measurably slower here.
        let (b, l) = (&self.b, &self.l);
        let (pb, pl) = (&previous.b, &previous.l);
        if w == 1.0 {
            BlockArrow {
                c: self.c * 2.0 - previous.c,
                b: [b[0] * 2.0 - pb[0], b[1] * 2.0 - pb[1]],
                l: [l[0] * 2.0 - pl[0], l[1] * 2.0 - pl[1]],
            }
        } else {
            BlockArrow {
                c: self.c + (self.c - previous.c) * w,
                b: [b[0] + (b[0] - pb[0]) * w, b[1] + (b[1] - pb[1]) * w],
                l: [l[0] + (l[0] - pl[0]) * w, l[1] + (l[1] - pl[1]) * w],
            }
        }
    }

    /// Matrix-vector product.
    #[inline(always)]
    pub fn mul(&self, v: &VecN) -> VecN {
        let v0 = Vector2::new(v[0], v[1]);
        let legs = [leg(v, 0), leg(v, 1)];
        let top = self.c * v0 + self.b[0] * legs[0] + self.b[1] * legs[1];
        let mut out = VecN::zeros();
        out[0] = top.x;
        out[1] = top.y;
        for s in 0..2 {
            let r = self.b[s].transpose() * v0 + self.l[s] * legs[s];
            for i in 0..4 {
                out[2 + 4 * s + i] = r[i];
            }
        }
        out
    }

    /// The dense matrix (for tests and diagnostics).
    pub fn to_dense(&self) -> nalgebra::SMatrix<f64, NQ, NQ> {
        let mut m = nalgebra::SMatrix::<f64, NQ, NQ>::zeros();
        m.fixed_view_mut::<2, 2>(0, 0).copy_from(&self.c);
        for s in 0..2 {
            let o = 2 + 4 * s;
            m.fixed_view_mut::<2, 4>(0, o).copy_from(&self.b[s]);
            m.fixed_view_mut::<4, 2>(o, 0).copy_from(&self.b[s].transpose());
            m.fixed_view_mut::<4, 4>(o, o).copy_from(&self.l[s]);
        }
        m
    }
}

/// A block-arrow matrix that need not be symmetric: the step's system once the ground's friction,
/// which depends on the normal force, couples a contact's vertical motion into its horizontal force.
/// `[[c, top0, top1], [left0, l0, 0], [left1, 0, l1]]`, in plain arrays (row-major): the step builds
/// and solves one or more of these every physics step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Arrow {
    pub c: [[f64; 2]; 2],
    pub top: [[[f64; 4]; 2]; 2],
    pub left: [[[f64; 2]; 4]; 2],
    pub l: [[[f64; 4]; 4]; 2],
}

// Index loops read as the linear algebra they are.
#[allow(clippy::needless_range_loop)]
impl Arrow {
    /// `m + s1 diag(d) + s2 k` of a symmetric block-arrow matrix, a diagonal and a leg-diagonal one
    /// (`k`: the legs' blocks; the springs couple no leg to the trunk).
    #[inline(always)]
    pub fn combine(m: &BlockArrow, d: &[f64; NQ], s1: f64, k: [&Matrix4<f64>; 2], s2: f64) -> Arrow {
        let mut out = Arrow {
            c: [[m.c[(0, 0)] + d[0] * s1, m.c[(0, 1)]], [m.c[(1, 0)], m.c[(1, 1)] + d[1] * s1]],
            ..Arrow::default()
        };
        for s in 0..2 {
            for r in 0..2 {
                for j in 0..4 {
                    let x = m.b[s][(r, j)];
                    out.top[s][r][j] = x;
                    out.left[s][j][r] = x;
                }
            }
            for i in 0..4 {
                for j in 0..4 {
                    out.l[s][i][j] = m.l[s][(i, j)] + k[s][(i, j)] * s2;
                }
                out.l[s][i][i] += d[2 + 4 * s + i] * s1;
            }
        }
        out
    }

    /// Adds `G C G^T` for one point of leg `side`: `G = [gx gz]` are the point's horizontal and
    /// vertical Jacobian rows over (x, z | leg), `(1, 0 | jac row 0)` and `(0, 1 | jac row 1)`, and
    /// `C` (2x2: row, column = x, z) couples them, e.g. `C[x][z]` adds `C[x][z] gx gz^T`.
    #[inline(always)]
    pub fn add_contact(&mut self, side: usize, jac: &Matrix2x4<f64>, cm: [[f64; 2]; 2]) {
        for i in 0..2 {
            for j in 0..2 {
                self.c[i][j] += cm[i][j];
            }
        }
        // H = G C over the leg's rows; the trunk's rows of G are the identity.
        let h: [[f64; 2]; 4] = std::array::from_fn(|r| {
            let (x, z) = (jac[(0, r)], jac[(1, r)]);
            [x * cm[0][0] + z * cm[1][0], x * cm[0][1] + z * cm[1][1]]
        });
        for j in 0..4 {
            let (x, z) = (jac[(0, j)], jac[(1, j)]);
            for r in 0..2 {
                self.top[side][r][j] += cm[r][0] * x + cm[r][1] * z;
            }
            for i in 0..4 {
                self.l[side][i][j] += h[i][0] * x + h[i][1] * z;
            }
        }
        for i in 0..4 {
            self.left[side][i] = [self.left[side][i][0] + h[i][0], self.left[side][i][1] + h[i][1]];
        }
    }

    /// Solves `self x = rhs` (per leg Gaussian elimination, then the 2x2 Schur complement of the
    /// trunk); `None` if the matrix is singular.
    #[inline(always)]
    pub fn solve(&self, rhs: &VecN) -> Option<VecN> {
        let mut schur = self.c;
        let mut top = [rhs[0], rhs[1]];
        let mut sol = [[[0.0; 3]; 4]; 2];
        for s in 0..2 {
            let mut cols = [[0.0; 3]; 4];
            for i in 0..4 {
                cols[i] = [rhs[2 + 4 * s + i], self.left[s][i][0], self.left[s][i][1]];
            }
            sol[s] = match lu4_solve::<false>(&self.l[s], cols) {
                Some(x) => x,
                None => lu4_solve::<true>(&self.l[s], cols)?,
            };
            for i in 0..4 {
                let [y, m0, m1] = sol[s][i];
                for r in 0..2 {
                    let t = self.top[s][r][i];
                    top[r] -= t * y;
                    schur[r][0] -= t * m0;
                    schur[r][1] -= t * m1;
                }
            }
        }
        let det = schur[0][0] * schur[1][1] - schur[0][1] * schur[1][0];
        let scale = schur[0][0].abs().max(schur[1][1].abs());
        if det.is_nan() || det.abs() <= 1e-14 * scale * scale {
            return None;
        }
        let x0 = (schur[1][1] * top[0] - schur[0][1] * top[1]) / det;
        let x1 = (schur[0][0] * top[1] - schur[1][0] * top[0]) / det;
        let mut out = VecN::zeros();
        out[0] = x0;
        out[1] = x1;
        for s in 0..2 {
            for i in 0..4 {
                let [y, m0, m1] = sol[s][i];
                out[2 + 4 * s + i] = y - m0 * x0 - m1 * x1;
            }
        }
        Some(out)
    }

    /// The dense matrix (for tests and diagnostics).
    pub fn to_dense(&self) -> nalgebra::SMatrix<f64, NQ, NQ> {
        let mut m = nalgebra::SMatrix::<f64, NQ, NQ>::zeros();
        for i in 0..2 {
            for j in 0..2 {
                m[(i, j)] = self.c[i][j];
            }
        }
        for s in 0..2 {
            let o = 2 + 4 * s;
            for i in 0..4 {
                for r in 0..2 {
                    m[(r, o + i)] = self.top[s][r][i];
                    m[(o + i, r)] = self.left[s][i][r];
                }
                for j in 0..4 {
                    m[(o + i, o + j)] = self.l[s][i][j];
                }
            }
        }
        m
    }
}

/// Gaussian elimination of a 4x4 matrix for three right-hand sides (rows of `rhs` are the unknowns'
/// rows), then back substitution. Without `PIVOT` (the step's leg blocks are dominated by their
/// symmetric positive definite part) it gives up when a pivot is small against its row, so that the
/// caller can try again with partial pivoting; with it, only when a pivot vanishes.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn lu4_solve<const PIVOT: bool>(a: &[[f64; 4]; 4], mut rhs: [[f64; 3]; 4]) -> Option<[[f64; 3]; 4]> {
    let mut m = *a;
    let norm = if PIVOT { m.iter().flatten().fold(0.0f64, |x, v| x.max(v.abs())) } else { 0.0 };
    let mut inv = [0.0; 4];
    for k in 0..4 {
        let small = if PIVOT {
            let mut p = k;
            for i in k + 1..4 {
                if m[i][k].abs() > m[p][k].abs() {
                    p = i;
                }
            }
            m.swap(k, p);
            rhs.swap(k, p);
            1e-14 * norm
        } else {
            1e-3 * (m[k][0].abs() + m[k][1].abs() + m[k][2].abs() + m[k][3].abs())
        };
        if m[k][k].is_nan() || m[k][k].abs() <= small {
            return None;
        }
        inv[k] = 1.0 / m[k][k];
        for i in k + 1..4 {
            let f = m[i][k] * inv[k];
            for j in k + 1..4 {
                m[i][j] -= f * m[k][j];
            }
            for c in 0..3 {
                rhs[i][c] -= f * rhs[k][c];
            }
        }
    }
    // Back substitution through the upper triangle.
    for i in (0..4).rev() {
        for k in i + 1..4 {
            let f = m[i][k];
            for c in 0..3 {
                rhs[i][c] -= f * rhs[k][c];
            }
        }
        for c in 0..3 {
            rhs[i][c] *= inv[i];
        }
    }
    Some(rhs)
}

#[inline(always)]
fn leg(v: &VecN, s: usize) -> Vector4<f64> {
    let o = 2 + 4 * s;
    Vector4::new(v[o], v[o + 1], v[o + 2], v[o + 3])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric positive definite block-arrow matrix with every block filled.
    fn symmetric() -> BlockArrow {
        let mut a = BlockArrow::zeros();
        a.c = Matrix2::new(5.0, 0.3, 0.3, 4.0);
        for s in 0..2 {
            a.b[s] = Matrix2x4::from_fn(|i, j| 0.1 * (i as f64 + 1.0) - 0.05 * j as f64 + 0.02 * s as f64);
            let r = Matrix4::from_fn(|i, j| ((i * 4 + j + s) as f64 * 0.37).sin());
            a.l[s] = r * r.transpose() + Matrix4::identity() * 2.0;
        }
        a
    }

    #[test]
    fn block_product_and_extrapolation_equal_the_dense_ones() {
        let a = symmetric();
        let v = VecN::from_fn(|i, _| (i as f64 * 0.7).cos());
        assert!((a.mul(&v) - a.to_dense() * v).norm() < 1e-12);
        let mut b = a;
        b.c[(0, 1)] += 1.0;
        b.c[(1, 0)] += 1.0;
        b.l[1][(2, 2)] -= 0.5;
        assert!((a.extrapolate(&b, 1.0).to_dense() - (a.to_dense() * 2.0 - b.to_dense())).norm() < 1e-12);
        let w = 0.7;
        assert!((a.extrapolate(&b, w).to_dense() - (a.to_dense() * (1.0 + w) - b.to_dense() * w)).norm() < 1e-12);
    }

    #[test]
    fn general_arrow_solve_equals_dense_solve() {
        let zero = Matrix4::zeros();
        let mut a = Arrow::combine(&symmetric(), &[0.0; NQ], 0.0, [&zero, &zero], 0.0);
        // A contact's friction-like, non-symmetric term on each leg, against its dense form.
        let mut dense = a.to_dense();
        for s in 0..2 {
            let jac = Matrix2x4::new(0.3, -0.2, 0.1, 0.05 * s as f64, -0.1, 0.25, 0.2, -0.3);
            let cm = [[0.7, -1.5], [0.2 * s as f64, 3.0]];
            a.add_contact(s, &jac, cm);
            let mut g = nalgebra::SMatrix::<f64, NQ, 2>::zeros();
            g[(0, 0)] = 1.0;
            g[(1, 1)] = 1.0;
            for j in 0..4 {
                g[(2 + 4 * s + j, 0)] = jac[(0, j)];
                g[(2 + 4 * s + j, 1)] = jac[(1, j)];
            }
            dense += g * Matrix2::new(cm[0][0], cm[0][1], cm[1][0], cm[1][1]) * g.transpose();
        }
        assert!((a.to_dense() - dense).norm() < 1e-12, "add_contact differs from G C G^T");
        assert!((dense - dense.transpose()).norm() > 0.1, "the test matrix is not symmetric");
        let rhs = VecN::from_fn(|i, _| (i as f64 * 0.7).cos());
        let x = a.solve(&rhs).unwrap();
        let reference = dense.lu().solve(&rhs).unwrap();
        assert!((x - reference).norm() < 1e-12, "{}", (x - reference).norm());
        assert!(Arrow::default().solve(&rhs).is_none(), "a zero matrix is singular");
    }
}
