//! The discrete Fourier transform of a power-of-two length, in place: the iterative radix-2
//! Cooley–Tukey algorithm (bit-reversal permutation, then log2 n passes of butterflies).
//!
//! Hand-written rather than taken from rustfft for the page's size budget (docs/architecture.md,
//! "What the page's wasm may cost"): rustfft's radix-4 transform, the smallest of its
//! algorithms that serves here, brought 26 KB of code (its butterflies for each size, twice)
//! into the page, 7.2 KB of the gzipped wasm (246 991 -> 239 790 bytes, `make dist`); the spectrum needs one forward transform of a
//! power-of-two length now and then, which this does in some 40 lines. The twiddle factors are
//! computed directly with `sin_cos` (not by recurrence), so the rounding error grows like
//! log n; [`tests`] check it against a direct sum.

use num_complex::Complex64;
use std::f64::consts::PI;

/// Replaces `data` by its forward transform X_k = Σ_j x_j e^(−2πi jk/n). `n = data.len()`
/// must be a power of two (or 0 or 1, which are left as they are); other lengths are refused
/// with `false` and `data` untouched.
pub fn forward(data: &mut [Complex64]) -> bool {
    let n = data.len();
    if n <= 1 {
        return true;
    }
    if !n.is_power_of_two() {
        return false;
    }
    bit_reverse(data);
    // e^(−2πi k/n) for k < n/2: each pass of length m reads every (n/m)-th.
    let twiddles: Vec<Complex64> = (0..n / 2)
        .map(|k| {
            let (s, c) = (-2.0 * PI * k as f64 / n as f64).sin_cos();
            Complex64::new(c, s)
        })
        .collect();
    let mut m = 2;
    while m <= n {
        let (half, stride) = (m / 2, n / m);
        for block in data.chunks_exact_mut(m) {
            let (lo, hi) = block.split_at_mut(half);
            for (k, (a, b)) in lo.iter_mut().zip(hi.iter_mut()).enumerate() {
                let t = twiddles[k * stride] * *b;
                *b = *a - t;
                *a += t;
            }
        }
        m *= 2;
    }
    true
}

/// Puts element j at the index whose bits are j's reversed (n a power of two, at least 2).
fn bit_reverse(data: &mut [Complex64]) {
    let bits = data.len().trailing_zeros();
    for i in 0..data.len() {
        let j = i.reverse_bits() >> (usize::BITS - bits);
        if i < j {
            data.swap(i, j);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The transform by its definition, summed in the obvious O(n²) way.
    fn direct(x: &[Complex64]) -> Vec<Complex64> {
        let n = x.len();
        (0..n)
            .map(|k| {
                x.iter()
                    .enumerate()
                    .map(|(j, &xj)| {
                        let angle = -2.0 * PI * ((j * k) % n) as f64 / n as f64;
                        xj * Complex64::from_polar(1.0, angle)
                    })
                    .sum()
            })
            .collect()
    }

    /// A deterministic, irregular signal (no symmetry a wrong transform could hide behind).
    fn signal(n: usize) -> Vec<Complex64> {
        (0..n)
            .map(|j| {
                let t = j as f64;
                Complex64::new((0.37 * t * t).sin() + 0.1 * t.sqrt(), (1.3 * t).cos() - 0.2)
            })
            .collect()
    }

    #[test]
    fn agrees_with_the_direct_sum_at_every_power_of_two_up_to_1024() {
        for bits in 0..=10 {
            let n = 1 << bits;
            let x = signal(n);
            let mut fast = x.clone();
            assert!(forward(&mut fast));
            let exact = direct(&x);
            let scale: f64 = x.iter().map(|c| c.norm()).sum::<f64>().max(1.0);
            for (k, (f, e)) in fast.iter().zip(&exact).enumerate() {
                assert!(
                    (f - e).norm() < 1e-13 * scale,
                    "n = {n}, bin {k}: {f} against {e}"
                );
            }
        }
    }

    #[test]
    fn keeps_parseval_and_finds_a_pure_tone_in_its_bin() {
        let n = 1 << 14;
        let x = signal(n);
        let mut y = x.clone();
        assert!(forward(&mut y));
        let time: f64 = x.iter().map(|c| c.norm_sqr()).sum();
        let freq: f64 = y.iter().map(|c| c.norm_sqr()).sum::<f64>() / n as f64;
        assert!((time - freq).abs() < 1e-11 * time, "{time} against {freq}");
        // e^(2πi 5j/n) transforms to n at bin 5 and zero elsewhere.
        let mut tone: Vec<Complex64> = (0..n)
            .map(|j| Complex64::from_polar(1.0, 2.0 * PI * (5 * j) as f64 / n as f64))
            .collect();
        assert!(forward(&mut tone));
        for (k, c) in tone.iter().enumerate() {
            let expected = if k == 5 { n as f64 } else { 0.0 };
            assert!(
                (c.re - expected).abs() < 1e-8 && c.im.abs() < 1e-8,
                "bin {k}: {c}"
            );
        }
    }

    #[test]
    fn refuses_other_lengths_and_leaves_tiny_ones_alone() {
        let mut three = signal(3);
        let before = three.clone();
        assert!(!forward(&mut three));
        assert_eq!(three, before);
        let mut one = signal(1);
        assert!(forward(&mut one));
        assert_eq!(one, signal(1));
        assert!(forward(&mut []));
    }
}
