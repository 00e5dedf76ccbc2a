//! The oracle's linear algebra: 2 × 2 blocks and the symmetric
//! block-tridiagonal solve (block Thomas algorithm).

/// A 2 × 2 block, row-major.
pub type M2 = [[f64; 2]; 2];

fn mul(a: &M2, b: &M2) -> M2 {
    let mut c = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
        }
    }
    c
}

fn inv(a: &M2) -> Option<M2> {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    (det.abs() > 1e-300).then(|| {
        [
            [a[1][1] / det, -a[0][1] / det],
            [-a[1][0] / det, a[0][0] / det],
        ]
    })
}

fn apply(a: &M2, v: [f64; 2]) -> [f64; 2] {
    [
        a[0][0] * v[0] + a[0][1] * v[1],
        a[1][0] * v[0] + a[1][1] * v[1],
    ]
}

fn transpose(a: &M2) -> M2 {
    [[a[0][0], a[1][0]], [a[0][1], a[1][1]]]
}

/// Solves the symmetric block-tridiagonal system (diagonal `d`, upper
/// `u[i]` between i and i + 1) for `b` (block Thomas algorithm).
pub fn tridiagonal(d: &[M2], u: &[M2], b: &[[f64; 2]]) -> Option<Vec<[f64; 2]>> {
    let n = d.len();
    let mut c: Vec<M2> = Vec::with_capacity(n);
    let mut y: Vec<[f64; 2]> = Vec::with_capacity(n);
    for i in 0..n {
        let (mut di, mut bi) = (d[i], b[i]);
        if i > 0 {
            let l = transpose(&u[i - 1]);
            let lc = mul(&l, &c[i - 1]);
            let ly = apply(&l, y[i - 1]);
            for r in 0..2 {
                bi[r] -= ly[r];
                for s in 0..2 {
                    di[r][s] -= lc[r][s];
                }
            }
        }
        let di_inv = inv(&di)?;
        c.push(if i + 1 < n {
            mul(&di_inv, &u[i])
        } else {
            [[0.0; 2]; 2]
        });
        y.push(apply(&di_inv, bi));
    }
    for i in (0..n.saturating_sub(1)).rev() {
        let cx = apply(&c[i], y[i + 1]);
        y[i] = [y[i][0] - cx[0], y[i][1] - cx[1]];
    }
    Some(y)
}
