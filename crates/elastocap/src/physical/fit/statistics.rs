//! The statistics of the fit: the covariance of the estimates from the whitened residuals and
//! Jacobian (classical, HC3 sandwich, or the error bars taken as known), the χ² tail probability,
//! and a test for a scatter that grows with the load.

use nalgebra::{DMatrix, DVector};

/// `(JᵀJ)⁻¹` of a whitened Jacobian, or `None` if `JᵀJ` is singular (or not finite).
pub(crate) fn bread(j: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let jtj = j.transpose() * j;
    let inverse = jtj.try_inverse()?;
    inverse.iter().all(|v| v.is_finite()).then_some(inverse)
}

/// The classical covariance `s² (JᵀJ)⁻¹`, `s² = |r|²/(m − p)`.
pub(crate) fn classical(bread: &DMatrix<f64>, r: &DVector<f64>) -> DMatrix<f64> {
    let dof = (r.len() - bread.nrows()) as f64;
    bread.scale(r.norm_squared() / dof)
}

/// The HC3 sandwich `B (Σ_k J_kᵀ J_k r_k²/(1 − h_k)²) B` with `B = (JᵀJ)⁻¹` and the leverages
/// `h_k = J_k B J_kᵀ` (MacKinnon & White 1985; Long & Ervin 2000). A row of leverage 1 (a
/// parameter fixed by one point alone) has no HC3 estimate: `None`.
pub(crate) fn hc3(
    bread: &DMatrix<f64>,
    j: &DMatrix<f64>,
    r: &DVector<f64>,
) -> Option<DMatrix<f64>> {
    let p = bread.nrows();
    let mut meat = DMatrix::zeros(p, p);
    for k in 0..j.nrows() {
        let row = j.row(k);
        if row.iter().all(|&v| v == 0.0) {
            continue;
        }
        let h = (row * bread * row.transpose())[(0, 0)];
        let one_minus = 1.0 - h;
        if one_minus.is_nan() || one_minus <= 1e-10 {
            return None;
        }
        let w = (r[k] / one_minus).powi(2);
        meat += row.transpose() * row * w;
    }
    Some(bread * meat * bread)
}

/// Whether the least-squares gradient `Jᵀr` vanishes: `|Jᵀr|_k ≤ 1e-8 |J_k| |r|` for every
/// parameter `k` (the cosine between the residual and each column of the Jacobian is below
/// 1e-8), or the residual is zero. The standard errors are only computed where this holds.
pub(crate) fn stationary(r: &DVector<f64>, j: &DMatrix<f64>) -> bool {
    let rn = r.norm();
    if rn == 0.0 {
        return true;
    }
    (0..j.ncols()).all(|k| {
        let col = j.column(k);
        col.dot(r).abs() <= 1e-8 * col.norm() * rn
    })
}

/// What the data do not determine: the parameters whose relative standard error exceeds
/// [`super::UNDETERMINED_RELATIVE_ERROR`] (each with a warning; above 0.5, a warning that it is
/// poorly determined) and the pairs whose correlation exceeds
/// [`super::UNDETERMINED_CORRELATION`] in magnitude (each with a warning ending in `hint`).
/// `relative[k]` is the standard error of parameter `k` relative to `reference[k]` (its value,
/// or a scale for a parameter near zero such as a contact point; NaN if the variance is
/// negative).
pub(crate) struct Identifiability {
    /// The undetermined parameters.
    pub(crate) undetermined: Vec<&'static str>,
    /// The strongly correlated pairs, with their correlation.
    pub(crate) strong_correlations: Vec<(&'static str, &'static str, f64)>,
    /// The warnings, in the order: parameters, then pairs.
    pub(crate) warnings: Vec<String>,
}

/// [`Identifiability`] of the estimates (module docs of [`super`]).
pub(crate) fn identifiability(
    estimates: &[super::Estimate],
    reference: &[f64],
    relative: &[f64],
    correlation: &[Vec<f64>],
    hint: &str,
) -> Identifiability {
    let mut out = Identifiability {
        undetermined: Vec::new(),
        strong_correlations: Vec::new(),
        warnings: Vec::new(),
    };
    for (k, e) in estimates.iter().enumerate() {
        let relative = relative[k];
        if relative.is_nan() || relative > super::UNDETERMINED_RELATIVE_ERROR {
            out.undetermined.push(e.name);
            out.warnings.push(format!(
                "{} is not determined by these data (standard error {:.2e} of {:.2e}, {} %)",
                e.name,
                e.standard_error,
                reference[k],
                crate::format::significant(100.0 * relative, 3)
            ));
        } else if e.standard_error > 0.5 * reference[k].abs() {
            out.warnings.push(format!(
                "{} is poorly determined by these data (standard error {:.2e} of {:.2e})",
                e.name, e.standard_error, reference[k]
            ));
        }
    }
    let np = estimates.len();
    for a in 0..np {
        for b in a + 1..np {
            let rho = correlation[a][b];
            if rho.is_nan() || rho.abs() > super::UNDETERMINED_CORRELATION {
                let (na, nb) = (estimates[a].name, estimates[b].name);
                out.strong_correlations.push((na, nb, rho));
                let pct = |k: usize| crate::format::significant(100.0 * relative[k].max(0.0), 3);
                out.warnings.push(format!(
                    "{na} and {nb} are strongly correlated ({rho:.4}): the data determine mainly \
                     a combination of them; their standard errors ({} %, {} %) are the \
                     marginal ones{hint}",
                    pct(a),
                    pct(b),
                ));
            }
        }
    }
    out
}

/// `ln Γ(x)` for `x > 0` (Lanczos, g = 7, 9 terms; relative error ~1e-15).
fn ln_gamma(x: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // reflection
        let pi = std::f64::consts::PI;
        return (pi / (pi * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = G[0];
    let t = x + 7.5;
    for (i, &g) in G.iter().enumerate().skip(1) {
        a += g / (x + i as f64);
    }
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularised upper incomplete gamma function `Q(a, x) = Γ(a, x)/Γ(a)`, `a > 0`, `x ≥ 0`
/// (series below `a + 1`, continued fraction above; Numerical Recipes §6.2).
fn gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let prefactor = (-x + a * x.ln() - ln_gamma(a)).exp();
    if x < a + 1.0 {
        // P(a, x) by the series
        let (mut sum, mut term, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..10_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        (1.0 - sum * prefactor).clamp(0.0, 1.0)
    } else {
        // Q(a, x) by the continued fraction (modified Lentz)
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (prefactor * h).clamp(0.0, 1.0)
    }
}

/// The probability that a χ² variable of `dof` degrees of freedom exceeds `chi2`.
pub(crate) fn chi2_survival(chi2: f64, dof: usize) -> f64 {
    if dof == 0 || !chi2.is_finite() {
        return f64::NAN;
    }
    gamma_q(0.5 * dof as f64, 0.5 * chi2.max(0.0))
}

/// Glejser's test of a scatter that grows with `z`: `n R²` of the regression of `|e_i|` on
/// `(1, z_i)` (the Lagrange-multiplier form), against χ² with one degree of freedom, one-sided
/// (a slope `≤ 0` gives 1). Returns the p-value (`None` if the `z_i` or the `|e_i|` do not
/// vary). With `z = |f|` it has more power against a relative scatter than the Breusch–Pagan
/// regression of `e_i²` (measured on the synthetic data of `tests/fit_coverage.rs`).
pub(crate) fn glejser(e: &[f64], z: &[f64]) -> Option<f64> {
    let n = e.len() as f64;
    let u: Vec<f64> = e.iter().map(|v| v.abs()).collect();
    let (mu, mz) = (u.iter().sum::<f64>() / n, z.iter().sum::<f64>() / n);
    let (mut suz, mut szz, mut suu) = (0.0, 0.0, 0.0);
    for (&ui, &zi) in u.iter().zip(z) {
        suz += (ui - mu) * (zi - mz);
        szz += (zi - mz) * (zi - mz);
        suu += (ui - mu) * (ui - mu);
    }
    if !(szz > 0.0 && suu > 0.0) {
        return None;
    }
    let r2 = suz * suz / (szz * suu);
    // only a scatter that grows with z is of interest (one-sided in the sign of the slope)
    if suz <= 0.0 {
        return Some(1.0);
    }
    Some(chi2_survival(n * r2, 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chi2_tail_probabilities() {
        // χ²_1: P(X > 1) = 0.3173105078629141, P(X > 3.841458820694124) = 0.05
        assert!((chi2_survival(1.0, 1) - 0.317_310_507_862_914_1).abs() < 1e-13);
        assert!((chi2_survival(3.841_458_820_694_124, 1) - 0.05).abs() < 1e-12);
        // χ²_10 at 18.307038053275146: 0.05; at 2.5582121601872045: 0.99 (closed form for even dof)
        assert!((chi2_survival(18.307_038_053_275_146, 10) - 0.05).abs() < 1e-12);
        assert!((chi2_survival(2.558_212_160_187_204_5, 10) - 0.99).abs() < 1e-13);
        // χ²_2: exp(−x/2)
        for x in [0.1, 1.0, 7.0, 40.0] {
            let q = chi2_survival(x, 2);
            assert!((q - (-x / 2.0f64).exp()).abs() < 1e-14 * q.max(1e-300) + 1e-16);
        }
        assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-14);
        assert!((ln_gamma(10.0) - 362_880f64.ln()).abs() < 1e-12);
    }

    #[test]
    fn hc3_of_a_line_matches_the_textbook_formula() {
        // y = a + b x with heteroscedastic residuals: HC3 by hand for the slope
        let x = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let r = DVector::from_vec(vec![0.1, -0.2, 0.05, 0.4, -0.6, 0.3]);
        let j = DMatrix::from_fn(6, 2, |i, k| if k == 0 { 1.0 } else { x[i] });
        let b = bread(&j).unwrap();
        let cov = hc3(&b, &j, &r).unwrap();
        let mx = x.iter().sum::<f64>() / 6.0;
        let sxx: f64 = x.iter().map(|v| (v - mx) * (v - mx)).sum();
        let mut v = 0.0;
        for i in 0..6 {
            let h = 1.0 / 6.0 + (x[i] - mx) * (x[i] - mx) / sxx;
            v += ((x[i] - mx) / sxx).powi(2) * (r[i] / (1.0 - h)).powi(2);
        }
        assert!((cov[(1, 1)] - v).abs() < 1e-14 * v, "{} {v}", cov[(1, 1)]);
        // the classical one: s² / Sxx
        let s2 = r.norm_squared() / 4.0;
        assert!((classical(&b, &r)[(1, 1)] - s2 / sxx).abs() < 1e-14);
    }

    #[test]
    fn glejser_sees_a_growing_scatter() {
        let z: Vec<f64> = (1..=30).map(|i| i as f64).collect();
        let grow: Vec<f64> = z
            .iter()
            .enumerate()
            .map(|(i, v)| v * if i % 2 == 0 { 1.0 } else { -1.0 })
            .collect();
        assert!(glejser(&grow, &z).unwrap() < 1e-3);
        let flat: Vec<f64> = (0..30)
            .map(|i| if i % 3 == 0 { 1.0 } else { -0.7 })
            .collect();
        assert!(glejser(&flat, &z).unwrap() > 0.05);
    }
}
