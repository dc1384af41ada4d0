//! Dense linear algebra. The only module that touches `faer` (pinned: its API changes between
//! minor versions), so an upgrade is a change here alone.

use faer::linalg::solvers::Solve;
use faer::Mat;

/// An LU factorisation with partial pivoting, `P A = L U`.
pub struct Lu {
    lu: faer::linalg::solvers::PartialPivLu<f64>,
    n: usize,
}

impl Lu {
    /// Factors the `n × n` matrix given in row-major order.
    pub fn factor(n: usize, row_major: &[f64]) -> Lu {
        assert_eq!(row_major.len(), n * n);
        let a = Mat::<f64>::from_fn(n, n, |i, j| row_major[i * n + j]);
        Lu {
            lu: a.partial_piv_lu(),
            n,
        }
    }

    /// Solves `A x = b` for each column `b` of `rhs` (given as a list of columns), in place.
    pub fn solve_in_place(&self, rhs: &mut [Vec<f64>]) {
        let m = rhs.len();
        let b = Mat::<f64>::from_fn(self.n, m, |i, j| rhs[j][i]);
        let x = self.lu.solve(&b);
        for (j, col) in rhs.iter_mut().enumerate() {
            for (i, v) in col.iter_mut().enumerate() {
                *v = x[(i, j)];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_small_system() {
        // [[4, 1], [2, 3]] x = [1, 2]  =>  x = [0.1, 0.6]
        let lu = Lu::factor(2, &[4.0, 1.0, 2.0, 3.0]);
        let mut rhs = vec![vec![1.0, 2.0]];
        lu.solve_in_place(&mut rhs);
        assert!((rhs[0][0] - 0.1).abs() < 1e-15 && (rhs[0][1] - 0.6).abs() < 1e-15);
    }
}
