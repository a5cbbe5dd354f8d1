//! Small dense f64 linear algebra for Newton steps and Krawczyk preconditioners. Plain floating
//! point: it only guides the search; every claim is decided by interval arithmetic afterwards.

use super::compiled::NV;

pub type Mat4 = [[f64; NV]; NV];

/// Inverse by Gauss-Jordan elimination with partial pivoting; None when (numerically) singular.
pub fn inverse(m: &Mat4) -> Option<Mat4> {
    let mut a = *m;
    let mut inv = [[0.0; NV]; NV];
    for i in 0..NV {
        inv[i][i] = 1.0;
    }
    let scale = m.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
    if !(scale > 0.0) || !scale.is_finite() {
        return None;
    }
    for col in 0..NV {
        let piv = (col..NV).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() <= 1e-14 * scale {
            return None;
        }
        a.swap(col, piv);
        inv.swap(col, piv);
        let p = a[col][col];
        for k in 0..NV {
            a[col][k] /= p;
            inv[col][k] /= p;
        }
        for r in 0..NV {
            if r != col {
                let f = a[r][col];
                if f != 0.0 {
                    for k in 0..NV {
                        a[r][k] -= f * a[col][k];
                        inv[r][k] -= f * inv[col][k];
                    }
                }
            }
        }
    }
    if inv.iter().flatten().all(|v| v.is_finite()) { Some(inv) } else { None }
}

pub fn mat_vec(m: &Mat4, v: &[f64; NV]) -> [f64; NV] {
    let mut r = [0.0; NV];
    for i in 0..NV {
        for k in 0..NV {
            r[i] += m[i][k] * v[k];
        }
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn inverse_of_a_known_matrix() {
        let m = [[2.0, 0.0, 0.0, 1.0], [0.0, 3.0, 0.0, 0.0], [0.0, 0.0, 4.0, 0.0], [1.0, 0.0, 0.0, 1.0]];
        let inv = inverse(&m).unwrap();
        for i in 0..4 {
            for j in 0..4 {
                let s: f64 = (0..4).map(|k| m[i][k] * inv[k][j]).sum();
                assert!((s - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
        }
        assert!(inverse(&[[1.0, 2.0, 0.0, 0.0], [2.0, 4.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]).is_none());
    }
}
