//! The chain's exact motion, for tests: the chain is linear, M y'' = -K y, so its motion is a sum
//! of normal modes. Built here from the chain's matrices as docs/physics.md §Model C defines them
//! (masses 1 at the ends, beads of mass L^2/(N+1), N + 1 segments of stiffness N + 1) and a
//! Jacobi eigen-decomposition written for the tests, sharing no code with the core's stepper or
//! its frequency solver.

/// The normal modes of one chain: y(tau) = M^-1/2 Q (cos(omega tau) c + sin(omega tau)/omega d),
/// with A = M^-1/2 K M^-1/2 = Q diag(omega^2) Q^T, c = Q^T M^1/2 y(0), d = Q^T M^1/2 y'(0).
pub struct Modes {
    /// sqrt of each point's mass.
    root_mass: Vec<f64>,
    /// Eigenvectors of A, column k at q[j][k].
    q: Vec<Vec<f64>>,
    /// Angular frequency of each mode (0 for the chain moving as a whole).
    omega: Vec<f64>,
    /// Initial coordinates and rates of each mode.
    c: Vec<f64>,
    d: Vec<f64>,
}

impl Modes {
    /// The chain of rest length `length` with `beads` beads, started from positions `y0` and
    /// velocities `v0` of all N + 2 points (mass 1, the beads, mass 2).
    pub fn new(length: f64, beads: usize, y0: &[f64], v0: &[f64]) -> Modes {
        let n = beads + 2;
        let kappa = (beads + 1) as f64;
        let mu = length * length / kappa;
        let mass: Vec<f64> = (0..n)
            .map(|j| if j == 0 || j == n - 1 { 1.0 } else { mu })
            .collect();
        let root_mass: Vec<f64> = mass.iter().map(|m| m.sqrt()).collect();
        // K is kappa times the path graph's Laplacian: 1 on the end diagonals, 2 inside, -1 off.
        let mut a = vec![vec![0.0; n]; n];
        for j in 0..n {
            let springs = if j == 0 || j == n - 1 { 1.0 } else { 2.0 };
            a[j][j] = springs * kappa / mass[j];
            if j + 1 < n {
                let off = -kappa / (root_mass[j] * root_mass[j + 1]);
                a[j][j + 1] = off;
                a[j + 1][j] = off;
            }
        }
        let (lambda, q) = jacobi(a);
        let omega = lambda.iter().map(|l| l.max(0.0).sqrt()).collect();
        let project = |u: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|k| (0..n).map(|j| q[j][k] * root_mass[j] * u[j]).sum())
                .collect()
        };
        let (c, d) = (project(y0), project(v0));
        Modes {
            root_mass,
            q,
            omega,
            c,
            d,
        }
    }

    /// Displacement of point `j` at time `tau`.
    pub fn position(&self, j: usize, tau: f64) -> f64 {
        let mut sum = 0.0;
        for k in 0..self.omega.len() {
            let w = self.omega[k];
            // The zero mode (and any frequency too small to divide by) drifts uniformly.
            let rate = if w * tau > 1e-8 {
                (w * tau).sin() / w
            } else {
                tau
            };
            sum += self.q[j][k] * (self.c[k] * (w * tau).cos() + self.d[k] * rate);
        }
        sum / self.root_mass[j]
    }
}

/// Eigenvalues and eigenvectors (columns) of the symmetric matrix `a` by cyclic Jacobi rotations,
/// until the off-diagonal part is below 1e-15 of the whole (Golub and Van Loan, Matrix
/// Computations, section 8.5).
fn jacobi(mut a: Vec<Vec<f64>>) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = a.len();
    let mut v: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
        .collect();
    let norm: f64 = a.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum::<f64>()
            .sqrt();
        if off <= 1e-15 * norm {
            break;
        }
        for p in 0..n {
            for r in p + 1..n {
                if a[p][r] != 0.0 {
                    rotate(&mut a, &mut v, p, r);
                }
            }
        }
    }
    ((0..n).map(|i| a[i][i]).collect(), v)
}

/// One Jacobi rotation in the (p, r) plane that zeroes a[p][r], applied to a and accumulated in v.
#[allow(clippy::needless_range_loop)] // a Jacobi rotation reads clearest with both indices
fn rotate(a: &mut [Vec<f64>], v: &mut [Vec<f64>], p: usize, r: usize) {
    let theta = (a[r][r] - a[p][p]) / (2.0 * a[p][r]);
    // The smaller root of t^2 + 2 theta t - 1 = 0 (the smaller rotation); signum(0) = 1.
    let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
    let c = 1.0 / (t * t + 1.0).sqrt();
    let s = t * c;
    let n = a.len();
    for k in 0..n {
        let (akp, akr) = (a[k][p], a[k][r]);
        a[k][p] = c * akp - s * akr;
        a[k][r] = s * akp + c * akr;
    }
    for k in 0..n {
        let (apk, ark) = (a[p][k], a[r][k]);
        a[p][k] = c * apk - s * ark;
        a[r][k] = s * apk + c * ark;
    }
    for row in v.iter_mut() {
        let (vp, vr) = (row[p], row[r]);
        row[p] = c * vp - s * vr;
        row[r] = s * vp + c * vr;
    }
}
