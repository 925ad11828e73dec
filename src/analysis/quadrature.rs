//! Gauss–Legendre quadrature: an n-node rule exact for polynomials of degree 2n - 1.
//!
//! The rules here integrate smooth (analytic) integrands such as the period integral of
//! the relativistic oscillator, where the error falls geometrically with the node count.
//!
//! Why not the `gauss-quad` crate: its Gauss–Legendre rule (Bogaert's method) brings tables
//! and code that add about 44 KB to the gzipped wasm (measured with a release build through
//! wasm-opt, 6.4 KB -> 50.3 KB for one rule), which the page's 256 000-byte budget cannot take,
//! and it depends on nalgebra. The rules used here have at most a few dozen nodes (the period
//! integral, the adiabatic law's inner integral), where Newton's method on P_n is as accurate
//! (a few ulps, tested below) and costs nothing to carry.

use std::f64::consts::PI;

/// Largest node count a rule is built with; larger requests are clamped to it.
pub const MAX_NODES: usize = 1024;

/// A Gauss–Legendre rule on [-1, 1]: nodes in increasing order and their weights.
#[derive(Debug, Clone, PartialEq)]
pub struct GaussLegendre {
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

impl GaussLegendre {
    /// Builds the n-node rule (n is clamped to 1..=[`MAX_NODES`]).
    ///
    /// Nodes are found by Newton's method on the Legendre polynomial P_n, started from
    /// the asymptotic estimate cos(pi (i - 1/4) / (n + 1/2)); weights are
    /// 2 / ((1 - x^2) P_n'(x)^2). Both are accurate to a few ulps.
    pub fn new(n: usize) -> GaussLegendre {
        let n = n.clamp(1, MAX_NODES);
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n.div_ceil(2) {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (p, d) = legendre_with_derivative(n, x);
                dp = d;
                let step = p / d;
                x -= step;
                if step.abs() <= 1e-16 {
                    break;
                }
            }
            // The final derivative belongs to the last iterate: refresh it for the weight.
            let (_, d) = legendre_with_derivative(n, x);
            if d.is_finite() && d != 0.0 {
                dp = d;
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            nodes[i] = -x;
            weights[i] = w;
            nodes[n - 1 - i] = x;
            weights[n - 1 - i] = w;
        }
        if n % 2 == 1 {
            nodes[n / 2] = 0.0;
        }
        GaussLegendre { nodes, weights }
    }

    /// Number of nodes of the rule.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false: a rule has at least one node.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Nodes on [-1, 1], increasing.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// Weights matching [`GaussLegendre::nodes`]; they sum to 2.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Approximates the integral of `f` over [lo, hi] (either order; lo = hi gives 0).
    pub fn integrate<F: Fn(f64) -> f64>(&self, lo: f64, hi: f64, f: F) -> f64 {
        let half = 0.5 * (hi - lo);
        let mid = 0.5 * (hi + lo);
        let sum: f64 = self
            .nodes
            .iter()
            .zip(&self.weights)
            .map(|(&x, &w)| w * f(mid + half * x))
            .sum();
        half * sum
    }
}

/// P_n(x) and P_n'(x) by the three-term recurrence (valid for |x| < 1).
fn legendre_with_derivative(n: usize, x: f64) -> (f64, f64) {
    let mut p_prev = 1.0;
    let mut p = x;
    for k in 2..=n {
        let kf = k as f64;
        let next = ((2.0 * kf - 1.0) * x * p - (kf - 1.0) * p_prev) / kf;
        p_prev = p;
        p = next;
    }
    if n == 0 {
        return (1.0, 0.0);
    }
    let d = n as f64 * (x * p - p_prev) / (x * x - 1.0);
    (p, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_sum_to_two_and_nodes_are_symmetric() {
        for n in [1, 2, 3, 7, 20, 64, 200] {
            let rule = GaussLegendre::new(n);
            let sum: f64 = rule.weights().iter().sum();
            assert!((sum - 2.0).abs() < 1e-13, "n = {n}: sum {sum}");
            for i in 0..n {
                let (a, b) = (rule.nodes()[i], rule.nodes()[n - 1 - i]);
                assert!((a + b).abs() < 1e-15, "n = {n}");
            }
            assert!(rule.nodes().windows(2).all(|w| w[0] < w[1]));
        }
    }

    #[test]
    fn exact_for_polynomials_up_to_degree_2n_minus_1() {
        for n in 1..12usize {
            let rule = GaussLegendre::new(n);
            for deg in 0..(2 * n) as i32 {
                let got = rule.integrate(0.0, 1.0, |x| x.powi(deg));
                let want = 1.0 / (deg as f64 + 1.0);
                assert!((got - want).abs() < 1e-14, "n = {n}, degree {deg}");
            }
            // Degree 2n is not integrated exactly: the rule really has n nodes.
            // On [-1, 1] the miss is the integral of the squared monic P_n,
            // 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^2): 7e-7 at n = 11, far above rounding.
            let deg = 2 * n as i32;
            let miss = rule.integrate(-1.0, 1.0, |x| x.powi(deg)) - 2.0 / (deg as f64 + 1.0);
            assert!(miss.abs() > 1e-9, "n = {n}: degree 2n came out exact");
        }
    }

    #[test]
    fn known_five_node_rule() {
        // Abramowitz & Stegun 25.4.29: the largest node and its weight for n = 5.
        let rule = GaussLegendre::new(5);
        assert!((rule.nodes()[4] - 0.906_179_845_938_664).abs() < 1e-15);
        assert!((rule.weights()[4] - 0.236_926_885_056_189).abs() < 1e-15);
        assert!((rule.weights()[2] - 128.0 / 225.0).abs() < 1e-15);
    }

    #[test]
    fn geometric_convergence_on_an_analytic_integrand() {
        // Integral of 1/(1 + x^2) over [0, 1] is pi/4.
        let err = |n| {
            (GaussLegendre::new(n).integrate(0.0, 1.0, |x| 1.0 / (1.0 + x * x)) - PI / 4.0).abs()
        };
        assert!(err(4) < 1e-5);
        assert!(err(10) < 1e-12);
        assert!(err(20) < 1e-15);
    }

    #[test]
    fn clamps_node_count() {
        assert_eq!(GaussLegendre::new(0).len(), 1);
        assert_eq!(GaussLegendre::new(usize::MAX).len(), MAX_NODES);
        assert!(!GaussLegendre::new(3).is_empty());
    }
}
