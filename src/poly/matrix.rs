//! Determinants of small square matrices of polynomials.
use super::MPoly;

/// Exact determinant by fraction-free Gaussian elimination (Bareiss 1968): after step k every
/// entry is a k+1 by k+1 minor, so the division by the previous pivot is exact. Panics on an
/// empty or non-square matrix.
///
/// # Examples
///
/// Bareiss elimination against the cofactor expansion:
///
/// ```
/// use rps3::poly::{det, matrix::det_cofactor, parse_poly};
///
/// let v = ["x", "y"];
/// let e = |s: &str| parse_poly(s, &v).unwrap();
/// assert_eq!(det(&[vec![e("x"), e("y")], vec![e("y"), e("x")]]), e("x^2 - y^2"));
/// let m = vec![
///     vec![e("x"), e("1"), e("y^2")],
///     vec![e("2"), e("x*y"), e("0")],
///     vec![e("y"), e("x - 1"), e("3")],
/// ];
/// assert_eq!(det(&m), det_cofactor(&m));
/// ```
pub fn det(m: &[Vec<MPoly>]) -> MPoly {
    let n = m.len();
    assert!(n > 0, "det: empty matrix");
    assert!(m.iter().all(|row| row.len() == n), "det: matrix is not square");
    let nv = m[0][0].nvars();
    let mut a: Vec<Vec<MPoly>> = m.to_vec();
    let mut negative = false;
    let mut prev = MPoly::one(nv);
    for k in 0..n - 1 {
        if a[k][k].is_zero() {
            // Swap in the nonzero pivot with the fewest terms.
            let best = (k + 1..n).filter(|&i| !a[i][k].is_zero()).min_by_key(|&i| a[i][k].num_terms());
            match best {
                None => return MPoly::zero(nv),
                Some(i) => {
                    a.swap(i, k);
                    negative = !negative;
                }
            }
        }
        let (top, bottom) = a.split_at_mut(k + 1);
        let pivot_row = &top[k];
        let pivot = &pivot_row[k];
        for row in bottom.iter_mut() {
            for j in k + 1..n {
                let mut v = &row[j] * pivot;
                if !row[k].is_zero() && !pivot_row[j].is_zero() {
                    v -= &row[k] * &pivot_row[j];
                }
                row[j] = v
                    .div_exact(&prev)
                    .expect("Bareiss: division by the previous pivot was not exact (bug)");
            }
            row[k] = MPoly::zero(nv);
        }
        prev = a[k][k].clone();
    }
    let d = a[n - 1][n - 1].clone();
    if negative {
        -d
    } else {
        d
    }
}

/// Determinant by cofactor expansion along the first row: the slow obvious method, kept as the
/// reference for testing `det` (O(n!) work; for n <= 6 or so).
pub fn det_cofactor(m: &[Vec<MPoly>]) -> MPoly {
    let n = m.len();
    assert!(n > 0, "det: empty matrix");
    assert!(m.iter().all(|row| row.len() == n), "det: matrix is not square");
    if n == 1 {
        return m[0][0].clone();
    }
    let mut sum = MPoly::zero(m[0][0].nvars());
    for j in 0..n {
        if m[0][j].is_zero() {
            continue;
        }
        let minor: Vec<Vec<MPoly>> = m[1..]
            .iter()
            .map(|row| row.iter().enumerate().filter(|&(c, _)| c != j).map(|(_, x)| x.clone()).collect())
            .collect();
        let t = &m[0][j] * &det_cofactor(&minor);
        if j % 2 == 0 {
            sum += t;
        } else {
            sum -= t;
        }
    }
    sum
}

/// The Sylvester matrix of p and q in `var` (rows of p first, coefficients from the highest
/// power down); its determinant is the resultant. Empty when both are free of var.
pub fn sylvester_matrix(p: &MPoly, q: &MPoly, var: usize) -> Vec<Vec<MPoly>> {
    let nv = p.nvars();
    let a = p.coeffs_in(var);
    let b = q.coeffs_in(var);
    assert!(!a.is_empty() && !b.is_empty(), "sylvester_matrix: zero polynomial");
    let (da, db) = (a.len() - 1, b.len() - 1);
    let size = da + db;
    let mut m = vec![vec![MPoly::zero(nv); size]; size];
    for i in 0..db {
        for (k, c) in a.iter().enumerate() {
            m[i][i + da - k] = c.clone();
        }
    }
    for i in 0..da {
        for (k, c) in b.iter().enumerate() {
            m[db + i][i + db - k] = c.clone();
        }
    }
    m
}

/// Resultant as the determinant of the Sylvester matrix (the slow reference for the
/// subresultant PRS); 1 when both are free of var, 0 when one is zero.
pub fn resultant_sylvester(p: &MPoly, q: &MPoly, var: usize) -> MPoly {
    let nv = p.nvars();
    if p.is_zero() || q.is_zero() {
        return MPoly::zero(nv);
    }
    let m = sylvester_matrix(p, q, var);
    if m.is_empty() {
        MPoly::one(nv)
    } else {
        det(&m)
    }
}
