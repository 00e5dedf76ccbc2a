//! Dense linear algebra shared by the layers above: one Gaussian
//! elimination (the wrap's Newton steps, the criterion QP's KKT systems).

/// Solves `a·x = b` (dense, row-major n×n) in place by Gaussian elimination
/// with partial pivoting.
///
/// Returns: `x`, or `None` if a pivot is not finite or at most
/// `max(1e-300, tiny_rel · max|a|)` (singular to that tolerance; 0 for
/// only the absolute floor).
///
/// # Example
/// ```
/// let (mut a, mut b) = (vec![2.0, 1.0, 1.0, 3.0], vec![3.0, 5.0]);
/// let x = neckload::core::linalg::solve_dense(&mut a, &mut b, 2, 0.0).expect("regular");
/// assert!((x[0] - 0.8).abs() < 1e-12 && (x[1] - 1.4).abs() < 1e-12);
/// ```
pub fn solve_dense(a: &mut [f64], b: &mut [f64], n: usize, tiny_rel: f64) -> Option<Vec<f64>> {
    let tiny = if tiny_rel > 0.0 {
        let big = a.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        1e-300f64.max(big * tiny_rel)
    } else {
        1e-300
    };
    for col in 0..n {
        let piv =
            (col..n).max_by(|&i, &j| a[i * n + col].abs().total_cmp(&a[j * n + col].abs()))?;
        if a[piv * n + col].abs() <= tiny || !a[piv * n + col].is_finite() {
            return None;
        }
        if piv != col {
            for k in 0..n {
                a.swap(piv * n + k, col * n + k);
            }
            b.swap(piv, col);
        }
        for row in col + 1..n {
            let f = a[row * n + col] / a[col * n + col];
            if f != 0.0 {
                for k in col..n {
                    a[row * n + k] -= f * a[col * n + k];
                }
                b[row] -= f * b[col];
            }
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let mut s = b[row];
        for k in row + 1..n {
            s -= a[row * n + k] * x[k];
        }
        x[row] = s / a[row * n + row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}
