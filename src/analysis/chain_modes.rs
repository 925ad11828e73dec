//! The vibration frequencies of the chain (model C): computed from its mass and stiffness
//! matrices by Sturm-sequence bisection, and the continuum limit they approach.
//!
//! The chain has N beads of mass mu = L^2/(N+1) between two unit masses, joined by N + 1
//! segments of stiffness kappa = N + 1 (docs/physics.md §Model C). With the points numbered
//! 0 ..= N + 1 (mass 1, the beads, mass 2), the stiffness matrix is K = kappa D^T D, D the
//! (N+1) x (N+2) difference matrix (row j: e_j - e_{j+1}), and the frequencies are the
//! omega with K u = omega^2 M u, M = diag(1, mu, ..., mu, 1). Scaled by M^-1/2 the problem is
//! symmetric, M^-1/2 K M^-1/2 = B^T B with the bidiagonal B = sqrt(kappa) D M^-1/2, so the
//! frequencies are exactly the singular values of B (plus omega = 0, the chain moving as a
//! whole). Bisection on B's Golub–Kahan form (the zero-diagonal tridiagonal matrix with B's
//! entries beside the diagonal, eigenvalues +-sigma_i and 0) finds each singular value to
//! high relative accuracy (Demmel and Kahan 1990), even the lowest one, which is 10^6 times
//! smaller than the largest at N = 1024. O(N) work per bisection step, no allocation.

// The bounds on the number of beads, as literals so that the words below can be built from
// the same two numbers at compile time.
macro_rules! fewest_beads {
    () => {
        1
    };
}
macro_rules! most_beads {
    () => {
        1024
    };
}

/// Fewest and most beads a chain may have.
pub const BEADS: std::ops::RangeInclusive<usize> = fewest_beads!()..=most_beads!();

/// [`BEADS`] in words, for help texts and error messages.
pub const BEADS_ALLOWED: &str = concat!(
    "a whole number from ",
    fewest_beads!(),
    " to ",
    most_beads!()
);

/// Stiffness of one of the chain's N + 1 segments, kappa = N + 1: in series they are as stiff
/// as the one massless spring (docs/physics.md §Model C).
pub fn segment_stiffness(beads: usize) -> f64 {
    (beads + 1) as f64
}

/// Mass of one of the N beads, mu = L^2/(N + 1): with [`segment_stiffness`] long waves run at
/// light speed, and together the beads weigh N/(N + 1) of the rod's L^2.
pub fn bead_mass(length: f64, beads: usize) -> f64 {
    length * length / segment_stiffness(beads)
}

/// Squared off-diagonal entries of the Golub–Kahan form of B, in order: for segment j the
/// entries kappa/m_j and kappa/m_{j+1} (m = 1 at the ends, mu for the beads).
fn squared_entries(length: f64, beads: usize) -> impl Iterator<Item = f64> {
    let kappa = segment_stiffness(beads);
    let mu = bead_mass(length, beads);
    let mass = move |point: usize| {
        if point == 0 || point == beads + 1 {
            1.0
        } else {
            mu
        }
    };
    (0..=beads).flat_map(move |j| [kappa / mass(j), kappa / mass(j + 1)])
}

/// How many of the chain's frequencies (singular values of B) lie below `x > 0`: the Sturm
/// count of the Golub–Kahan form at x minus its N + 1 negative eigenvalues and its zero.
fn count_below(length: f64, beads: usize, x: f64) -> usize {
    // Sturm sequence of the zero-diagonal tridiagonal matrix: q_0 = -x,
    // q_k = -x - e_{k-1}^2 / q_{k-1}; the number of negative q_k is the number of
    // eigenvalues below x. A pivot that is exactly zero is nudged to a tiny negative number.
    let tiny = f64::MIN_POSITIVE / f64::EPSILON;
    let mut q = -x;
    let mut negative = usize::from(q < 0.0);
    for e2 in squared_entries(length, beads) {
        if q == 0.0 {
            q = -tiny;
        }
        q = -x - e2 / q;
        negative += usize::from(q < 0.0);
    }
    negative - (beads + 2)
}

/// The k-th smallest nonzero frequency (k = 1 ..= N + 1) of the chain by bisection to a
/// relative width of a few ulps.
fn frequency(length: f64, beads: usize, k: usize) -> f64 {
    // Gershgorin: every eigenvalue of the Golub–Kahan form is below twice its largest entry.
    let largest = squared_entries(length, beads).fold(0.0, f64::max).sqrt();
    let (mut lo, mut hi) = (0.0_f64, 2.0 * largest);
    while hi - lo > 2.0 * f64::EPSILON * hi {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if count_below(length, beads, mid) >= k {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The lowest nonzero vibration frequency of a chain of rest length `length` > 0 with `beads`
/// beads: the mode that dominates the masses' motion. It tends to
/// [`continuum_frequency`] as the number of beads grows.
pub fn lowest_frequency(length: f64, beads: usize) -> f64 {
    frequency(length, beads, 1)
}

/// The highest vibration frequency of the chain, about 2 (N + 1) / L: it sets the explicit
/// schemes' step limit.
pub fn highest_frequency(length: f64, beads: usize) -> f64 {
    frequency(length, beads, beads + 1)
}

/// The largest step for which velocity Verlet (leapfrog) on the chain is stable:
/// dt < 2 / omega_max, about L / (N + 1) for light beads (L^2 << N + 1); heavy beads
/// (L^2 >> N + 1) leave the masses at the ends ringing against them, and the limit tends to
/// 2 / sqrt(N + 1) instead.
pub fn stability_limit(length: f64, beads: usize) -> f64 {
    2.0 / highest_frequency(length, beads)
}

/// The continuum limit of the lowest frequency: the root of omega tan(omega L / 2) = L with
/// omega L / 2 in (0, pi/2) (a uniform rod of mass L^2 between two unit masses; it tends to
/// sqrt 2 as L -> 0). Bisection on omega sin(omega L/2) - L cos(omega L/2), which increases
/// from -L to pi/L on (0, pi/L). `length` must be positive and finite.
pub fn continuum_frequency(length: f64) -> f64 {
    let f = |w: f64| {
        let (s, c) = (0.5 * w * length).sin_cos();
        w * s - length * c
    };
    let (mut lo, mut hi) = (0.0_f64, std::f64::consts::PI / length);
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return mid;
        }
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One bead (masses 1, mu, 1, two segments of stiffness kappa = 2) in closed form: the ends
    /// swinging against each other round a still bead, omega^2 = kappa, and the bead against
    /// both ends, omega^2 = kappa (1 + 2/mu).
    #[test]
    fn one_bead_has_its_closed_form_frequencies() {
        let length = 0.8;
        let mu = length * length / 2.0;
        let low = lowest_frequency(length, 1);
        let high = highest_frequency(length, 1);
        assert!((low - 2f64.sqrt()).abs() < 4.0 * f64::EPSILON, "{low}");
        let expected = (2.0 * (1.0 + 2.0 / mu)).sqrt();
        assert!(
            (high - expected).abs() < 4.0 * f64::EPSILON * expected,
            "{high}"
        );
    }

    /// Eigenvalues of the pencil K - lambda M below lambda, counted without the scaling or the
    /// Golub–Kahan form: the negative pivots of the LDL^T factorisation of K - lambda M
    /// (Sylvester's law of inertia, M positive definite).
    /// kappa and mu are restated from docs/physics.md §Model C, so that the count shares no
    /// code with what it checks.
    fn pencil_count(length: f64, beads: usize, lambda: f64) -> usize {
        let kappa = (beads + 1) as f64;
        let mu = length * length / kappa;
        let points = beads + 2;
        let mut negative = 0;
        let mut pivot = f64::NAN;
        for k in 0..points {
            let (mass, springs) = if k == 0 || k == points - 1 {
                (1.0, 1.0)
            } else {
                (mu, 2.0)
            };
            let diagonal = springs * kappa - lambda * mass;
            pivot = if k == 0 {
                diagonal
            } else {
                diagonal - kappa * kappa / pivot
            };
            negative += usize::from(pivot < 0.0);
        }
        negative
    }

    /// Each computed frequency sits where the pencil's count steps up: just below omega^2 the
    /// zero mode (and, for the highest, all other modes) is counted, just above one more.
    #[test]
    fn frequencies_are_where_the_pencil_count_steps() {
        for (length, beads) in [(0.5, 7usize), (1.0, 64), (0.2, 300), (0.5, 1024)] {
            let low = lowest_frequency(length, beads).powi(2);
            let high = highest_frequency(length, beads).powi(2);
            let d = 1e-10;
            let at = |lambda: f64| pencil_count(length, beads, lambda);
            assert_eq!(
                (at(low * (1.0 - d)), at(low * (1.0 + d))),
                (1, 2),
                "L {length} N {beads}"
            );
            let top = (at(high * (1.0 - d)), at(high * (1.0 + d)));
            assert_eq!(top, (beads + 1, beads + 2), "L {length} N {beads}");
        }
    }

    /// Values computed independently for docs/physics.md §Model C (eight digits for the
    /// chain, twelve and more for the continuum).
    #[test]
    fn reference_values() {
        let chain = [(64, 1.38668341), (256, 1.38573903)];
        for (beads, expected) in chain {
            let w = lowest_frequency(0.5, beads);
            assert!((w - expected).abs() < 6e-9, "N {beads}: {w}");
        }
        let continuum = [
            (0.2, 1.40951676373282),
            (0.5, 1.385416506815),
            (1.0, 1.30654237418881),
        ];
        for (length, expected) in continuum {
            let w = continuum_frequency(length);
            assert!((w - expected).abs() < 1e-12, "L {length}: {w}");
        }
    }

    /// The limit is about L/(N+1) only for light beads (L^2 << N+1). Heavy beads leave each end
    /// mass ringing against its neighbouring bead, omega_max^2 ~ kappa (1 + 1/mu), so the
    /// limit tends to 2/sqrt(N+1): at L = 20, N = 16 it is 0.4747, not L/(N+1) = 1.18.
    #[test]
    fn the_limit_is_about_l_over_n_plus_1_for_light_beads_only() {
        let light = stability_limit(1.0, 256);
        assert!((light * 257.0 - 1.0).abs() < 0.01, "{light}");
        let heavy = stability_limit(20.0, 16);
        let (kappa, mu): (f64, f64) = (17.0, 400.0 / 17.0);
        let end_mass = 2.0 / (kappa * (1.0 + 1.0 / mu)).sqrt();
        assert!(
            (heavy / end_mass - 1.0).abs() < 2e-3,
            "{heavy} vs {end_mass}"
        );
        assert!(heavy < 0.5 * 20.0 / 17.0, "{heavy}");
    }

    #[test]
    fn continuum_root_solves_its_equation_and_tends_to_sqrt2() {
        for length in [1e-6, 0.2, 0.5, 1.0, 3.0] {
            let w = continuum_frequency(length);
            let residual = w * (0.5 * w * length).tan() - length;
            assert!(
                residual.abs() < 1e-13 * (1.0 + length),
                "{length}: {residual}"
            );
        }
        assert!((continuum_frequency(1e-6) - 2f64.sqrt()).abs() < 1e-6);
    }
}
