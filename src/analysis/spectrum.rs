//! Power spectrum of a uniformly sampled position, and its peak frequency.
//!
//! The mean is removed, a Hann window applied and the record zero-padded to a power of two
//! before the FFT ([`super::fft`]), so the peak of a steady oscillation is a smooth bump a few bins
//! wide whose top is refined by a parabola through the logarithm of the three highest bins
//! (Gaussian interpolation).
//!
//! Accuracy of [`Spectrum::peak`] on a pure sinusoid, measured over many frequencies,
//! phases and sampling rates: the interpolation bias is at most 8e-4 of a bin (with the
//! 4x padding a bin is 1 / (4 record length)); leakage from the negative-frequency image
//! adds to it on short records. Worst relative errors: 1.2e-3 with 3 cycles in the record,
//! 1.6e-4 with 5, 2.3e-5 with 10, 8.5e-6 with 20, 1.6e-6 with 100, 4.4e-7 with 400.

use super::fft;
use num_complex::Complex64 as Complex;
use std::f64::consts::PI;

/// Fewest samples [`spectrum`] accepts; shorter records give an empty spectrum.
pub const MIN_SAMPLES: usize = 4;

/// Most samples [`spectrum`] reads (the first ones); longer records are truncated so the
/// padded transform stays below a few hundred megabytes.
pub const MAX_SAMPLES: usize = 1 << 22;

/// The FFT length is the next power of two at or above `PADDING` times the record length.
pub const PADDING: usize = 4;

/// One-sided power spectrum: `power[k]` at frequency `freq[k]` (cycles per unit tau).
///
/// Normalised so that a sinusoid of amplitude A centred on a bin shows a peak of A^2 / 2,
/// its mean square (the Hann window's coherent gain is divided out).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Spectrum {
    /// Frequencies k / (n_fft dt), k = 0 ..= n_fft / 2, in cycles per unit tau.
    pub freq: Vec<f64>,
    /// Power at each frequency (mean-square units of x).
    pub power: Vec<f64>,
}

/// Power spectrum of samples `x` taken every `dt`.
///
/// Returns an empty spectrum (whose [`Spectrum::peak`] is NaN) when `dt` is not finite
/// and positive, when fewer than [`MIN_SAMPLES`] samples are given, or when any sample is
/// not finite.
pub fn spectrum(x: &[f64], dt: f64) -> Spectrum {
    let x = &x[..x.len().min(MAX_SAMPLES)];
    let n = x.len();
    if !(dt.is_finite() && dt > 0.0) || n < MIN_SAMPLES || !x.iter().all(|v| v.is_finite()) {
        return Spectrum::default();
    }
    let window: Vec<f64> = (0..n)
        .map(|j| 0.5 - 0.5 * (2.0 * PI * j as f64 / (n - 1) as f64).cos())
        .collect();
    let window_sum: f64 = window.iter().sum();
    // The window-weighted mean, so the zero-frequency bin comes out exactly empty.
    let mean = x.iter().zip(&window).map(|(xj, w)| xj * w).sum::<f64>() / window_sum;
    let n_fft = (PADDING * n).next_power_of_two();
    let mut buffer = vec![Complex::new(0.0, 0.0); n_fft];
    for ((slot, &xj), &w) in buffer.iter_mut().zip(x).zip(&window) {
        *slot = Complex::new((xj - mean) * w, 0.0);
    }
    // n_fft is a power of two: the only length the transform could refuse is not asked.
    let transformed = fft::forward(&mut buffer);
    debug_assert!(transformed);
    let half = n_fft / 2;
    let scale = 1.0 / (window_sum * window_sum);
    let power = buffer[..=half]
        .iter()
        .enumerate()
        .map(|(k, c)| {
            // Interior bins carry both the positive and the negative frequency.
            let fold = if k == 0 || k == half { 1.0 } else { 2.0 };
            fold * c.norm_sqr() * scale
        })
        .collect();
    let df = 1.0 / (n_fft as f64 * dt);
    let freq = (0..=half).map(|k| k as f64 * df).collect();
    Spectrum { freq, power }
}

impl Spectrum {
    /// True when the spectrum has no bins (invalid or too short input).
    pub fn is_empty(&self) -> bool {
        self.freq.is_empty() || self.power.is_empty()
    }

    /// Index of the highest bin above zero frequency, if any has positive power.
    pub fn peak_index(&self) -> Option<usize> {
        let n = self.freq.len().min(self.power.len());
        (1..n)
            .filter(|&k| self.power[k].is_finite())
            .max_by(|&a, &b| self.power[a].total_cmp(&self.power[b]))
            .filter(|&k| self.power[k] > 0.0)
    }

    /// Peak frequency (cycles per unit tau), refined between bins by a parabola through
    /// the logarithms of the highest bin and its two neighbours; NaN if there is no peak.
    pub fn peak(&self) -> f64 {
        let Some(k) = self.peak_index() else {
            return f64::NAN;
        };
        let df = self.freq[1] - self.freq[0];
        let n = self.freq.len().min(self.power.len());
        if k + 1 >= n {
            return self.freq[k];
        }
        let (l, c, r) = (
            self.power[k - 1].ln(),
            self.power[k].ln(),
            self.power[k + 1].ln(),
        );
        let curvature = l - 2.0 * c + r;
        if !(l.is_finite() && r.is_finite() && curvature < 0.0) {
            return self.freq[k];
        }
        let offset = 0.5 * (l - r) / curvature;
        self.freq[k] + offset.clamp(-0.5, 0.5) * df
    }

    /// Peak angular frequency, 2 pi [`Spectrum::peak`].
    pub fn peak_angular(&self) -> f64 {
        2.0 * PI * self.peak()
    }

    /// Width of one frequency bin (NaN for an empty spectrum).
    pub fn bin_width(&self) -> f64 {
        match self.freq.get(1) {
            Some(f1) => f1 - self.freq[0],
            None => f64::NAN,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::SQRT_2;

    fn cosine(amp: f64, w: f64, dt: f64, n: usize) -> Vec<f64> {
        (0..n).map(|j| amp * (w * j as f64 * dt).cos()).collect()
    }

    #[test]
    fn delayed_model_frequency_from_a_synthetic_run() {
        // Small-amplitude delayed model: x = cos(sqrt(2) tau), dt = 0.005, tau up to 175.
        let (dt, n) = (0.005, 35_000);
        let s = spectrum(&cosine(0.01, SQRT_2, dt, n), dt);
        let want = SQRT_2 / (2.0 * PI);
        assert!((want - 0.22508).abs() < 5e-6);
        let err = (s.peak() - want).abs();
        // 39 cycles in the record: the bound is the interpolation bias, 1e-3 of a bin.
        assert!(
            err < 1e-3 * s.bin_width(),
            "error {err}, bin {}",
            s.bin_width()
        );
        assert!(err < 1e-6);
    }

    #[test]
    fn pure_cosine_recovers_its_frequency() {
        // Bounds from the module doc's table, by the number of cycles in the record.
        for w in [0.37, 1.0, SQRT_2, 2.9, 7.5] {
            for (dt, n) in [
                (0.01, 10_000),
                (0.05, 4_000),
                (0.002, 100_000),
                (0.01, 200_000),
            ] {
                let s = spectrum(&cosine(1.0, w, dt, n), dt);
                let rel = (s.peak_angular() - w).abs() / w;
                let cycles = w * dt * n as f64 / (2.0 * PI);
                let bound = if cycles >= 100.0 {
                    2e-6
                } else if cycles >= 20.0 {
                    1e-5
                } else {
                    3e-4
                };
                assert!(
                    cycles >= 5.0 && rel < bound,
                    "w = {w}, {cycles} cycles: rel {rel}"
                );
            }
        }
    }

    #[test]
    fn power_normalisation_and_mean_removal() {
        // A sinusoid of amplitude 2 on a bin centre: peak power 2^2 / 2 = 2, offset removed.
        let (dt, n) = (0.1, 1000);
        let n_fft = (PADDING * n).next_power_of_two();
        let f0 = 200.0 / (n_fft as f64 * dt);
        let x: Vec<f64> = (0..n)
            .map(|j| 5.0 + 2.0 * (2.0 * PI * f0 * j as f64 * dt).cos())
            .collect();
        let s = spectrum(&x, dt);
        assert_eq!(s.freq.len(), n_fft / 2 + 1);
        let k = s.peak_index().unwrap_or(0);
        assert_eq!(k, 200);
        assert!((s.power[k] - 2.0).abs() < 0.01, "peak power {}", s.power[k]);
        assert!(s.power[0] < 1e-20, "mean left in: {}", s.power[0]);
    }

    #[test]
    fn invalid_inputs_give_an_empty_spectrum() {
        let x = cosine(1.0, 1.0, 0.1, 100);
        for dt in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            assert!(spectrum(&x, dt).is_empty());
        }
        assert!(spectrum(&x[..3], 0.1).is_empty());
        let mut bad = x.clone();
        bad[50] = f64::NAN;
        assert!(spectrum(&bad, 0.1).is_empty());
        assert!(spectrum(&[], 0.1).peak().is_nan());
        assert!(
            spectrum(&[1.0; 16], 0.1).peak().is_nan(),
            "a constant has no peak"
        );
        assert!(Spectrum::default().bin_width().is_nan());
    }
}
