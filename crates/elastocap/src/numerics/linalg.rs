//! Dense linear algebra. The only module that touches `faer` (pinned: its API changes between
//! minor versions), so an upgrade is a change here alone.

use faer::linalg::solvers::Solve;
use faer::Mat;

/// Clears the upper halves of the AVX registers after faer's kernels (`vzeroupper`).
///
/// faer dispatches to AVX2/AVX-512 kernels at run time while the rest of the crate is compiled
/// for the baseline (SSE2, non-VEX encoded). Measured on this machine (Xeon with AVX-512), in the
/// sphere-on-layer timing test (`tests/sphere_layer.rs`, `timing`): after a faer product the
/// scalar code that followed in the same thread (the Bessel table of the layer) ran 4× slower,
/// 138 ms instead of 31 ms, and the cached layered response 21 ms instead of 4.8 ms — the
/// penalty of legacy SSE instructions with a dirty upper register state. Clearing it where faer
/// returns restores the speed, as building with `-C target-cpu=native` (all VEX-encoded) does.
/// The CLI's commands and the criterion solves did not show the penalty (within their noise of
/// ±10–20 %). Changes no value: the upper halves hold nothing live between these calls.
#[inline]
fn clear_upper_state() {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx")]
        unsafe fn zero_upper() {
            // only reached when the CPU has AVX (checked below)
            std::arch::x86_64::_mm256_zeroupper()
        }
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: AVX is available
            unsafe { zero_upper() }
        }
    }
}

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
        let lu = a.partial_piv_lu();
        clear_upper_state();
        Lu { lu, n }
    }

    /// Solves `A x = b` for each column `b` of `rhs` (given as a list of columns), in place.
    pub fn solve_in_place(&self, rhs: &mut [Vec<f64>]) {
        let m = rhs.len();
        let b = Mat::<f64>::from_fn(self.n, m, |i, j| rhs[j][i]);
        let x = self.lu.solve(&b);
        clear_upper_state();
        for (j, col) in rhs.iter_mut().enumerate() {
            for (i, v) in col.iter_mut().enumerate() {
                *v = x[(i, j)];
            }
        }
    }
}

/// `C += A B` for `n × n` matrices in row-major order (sequential: bit-identical on every
/// machine and thread count).
pub fn matmul_add(n: usize, c: &mut [f64], a: &[f64], b: &[f64]) {
    assert!(a.len() == n * n && b.len() == n * n && c.len() == n * n);
    // row-major A B = (Bᵀ Aᵀ)ᵀ: view the buffers as column-major transposes
    let at = faer::MatRef::from_column_major_slice(a, n, n);
    let bt = faer::MatRef::from_column_major_slice(b, n, n);
    let ct = faer::MatMut::from_column_major_slice_mut(c, n, n);
    faer::linalg::matmul::matmul(ct, faer::Accum::Add, bt, at, 1.0, faer::Par::Seq);
    clear_upper_state();
}

/// `C += A B` for row-major blocks of larger matrices: `A` is `m × k` with rows `lda` apart,
/// `B` is `k × n` with rows `ldb` apart and `C` is `m × n` with rows `ldc` apart (sequential, as
/// [`matmul_add`]).
#[allow(clippy::too_many_arguments)]
pub fn matmul_add_block(
    (m, n, k): (usize, usize, usize),
    c: &mut [f64],
    ldc: usize,
    a: &[f64],
    lda: usize,
    b: &[f64],
    ldb: usize,
) {
    if m == 0 || n == 0 || k == 0 {
        return;
    }
    // the column-major views of the row-major blocks are their transposes: Cᵀ += Bᵀ Aᵀ
    let at = faer::MatRef::from_column_major_slice_with_stride(a, k, m, lda);
    let bt = faer::MatRef::from_column_major_slice_with_stride(b, n, k, ldb);
    let ct = faer::MatMut::from_column_major_slice_with_stride_mut(c, n, m, ldc);
    faer::linalg::matmul::matmul(ct, faer::Accum::Add, bt, at, 1.0, faer::Par::Seq);
    clear_upper_state();
}

/// `C += A Bᵀ` for row-major `A` (`m × k`), `B` (`n × k`) and `C` (`m × n`): the product of two
/// tables whose rows are the points (sequential, as [`matmul_add`]).
pub fn matmul_transpose_add(m: usize, n: usize, k: usize, c: &mut [f64], a: &[f64], b: &[f64]) {
    assert!(a.len() == m * k && b.len() == n * k && c.len() == m * n);
    // the column-major views of the row-major buffers are Aᵀ (k × m), Bᵀ (k × n), Cᵀ (n × m),
    // and Cᵀ = B Aᵀ = (Bᵀ)ᵀ Aᵀ
    let at = faer::MatRef::from_column_major_slice(a, k, m);
    let bt = faer::MatRef::from_column_major_slice(b, k, n);
    let ct = faer::MatMut::from_column_major_slice_mut(c, n, m);
    faer::linalg::matmul::matmul(
        ct,
        faer::Accum::Add,
        bt.transpose(),
        at,
        1.0,
        faer::Par::Seq,
    );
    clear_upper_state();
}

/// `C += A Aᵀ`-like symmetric products: `C[j, l] += Σ_i A[j, i] B[l, i]` for `l ≥ j` only (the
/// upper triangle of the row-major `n × n` `C`, diagonal included), for row-major `A`, `B`
/// (`n × k`) whose product is symmetric, `A = B D` with `D` diagonal. Half the multiply-adds of
/// [`matmul_transpose_add`]; the caller mirrors the triangle (sequential, as [`matmul_add`]).
pub fn matmul_transpose_upper_add(n: usize, k: usize, c: &mut [f64], a: &[f64], b: &[f64]) {
    assert!(a.len() == n * k && b.len() == n * k && c.len() == n * n);
    // column-major views: Aᵀ (k × n), Bᵀ (k × n), Cᵀ (n × n) with Cᵀ = B Aᵀ; the row-major upper
    // triangle (l ≥ j) is the column-major lower one
    let at = faer::MatRef::from_column_major_slice(a, k, n);
    let bt = faer::MatRef::from_column_major_slice(b, k, n);
    let ct = faer::MatMut::from_column_major_slice_mut(c, n, n);
    use faer::linalg::matmul::triangular::{matmul, BlockStructure};
    matmul(
        ct,
        BlockStructure::TriangularLower,
        faer::Accum::Add,
        bt.transpose(),
        BlockStructure::Rectangular,
        at,
        BlockStructure::Rectangular,
        1.0,
        faer::Par::Seq,
    );
    clear_upper_state();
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

    #[test]
    fn multiplies_row_major() {
        // [[1, 2], [3, 4]] [[5, 6], [7, 8]] = [[19, 22], [43, 50]], added to [[1, 1], [1, 1]]
        let mut c = vec![1.0; 4];
        matmul_add(2, &mut c, &[1.0, 2.0, 3.0, 4.0], &[5.0, 6.0, 7.0, 8.0]);
        assert_eq!(c, vec![20.0, 23.0, 44.0, 51.0]);
    }

    #[test]
    fn multiplies_the_upper_triangle() {
        // A = [[1, 2], [3, 4], [5, 6]] (3 × 2), B = [[1, 1], [0, 2], [1, 0]]: A Bᵀ =
        // [[3, 4, 1], [7, 8, 3], [11, 12, 5]]; only l ≥ j is written
        let mut c = vec![0.0; 9];
        matmul_transpose_upper_add(
            3,
            2,
            &mut c,
            &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            &[1.0, 1.0, 0.0, 2.0, 1.0, 0.0],
        );
        assert_eq!(c, vec![3.0, 4.0, 1.0, 0.0, 8.0, 3.0, 0.0, 0.0, 5.0]);
    }

    #[test]
    fn multiplies_blocks() {
        // the block rows 0..2, columns 1..3 of A = [[1, 2, 3], [4, 5, 6], [7, 8, 9]] times rows
        // 1..3 of B = I (3 × 3), added to the rows 0..2 of C = 0 (3 × 3)
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0];
        let b = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let mut c = vec![0.0; 9];
        matmul_add_block((2, 3, 2), &mut c, 3, &a[1..], 3, &b[3..], 3);
        assert_eq!(c, vec![0.0, 2.0, 3.0, 0.0, 5.0, 6.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn multiplies_by_a_transpose() {
        // A = [[1, 2, 3], [4, 5, 6]] (2 × 3), B = [[1, 0, 1], [0, 1, 0], [2, 2, 2]] (3 × 3):
        // A Bᵀ = [[4, 2, 12], [10, 5, 30]]
        let mut c = vec![0.0; 6];
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let b = [1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 2.0, 2.0, 2.0];
        matmul_transpose_add(2, 3, 3, &mut c, &a, &b);
        assert_eq!(c, vec![4.0, 2.0, 12.0, 10.0, 5.0, 30.0]);
    }
}
